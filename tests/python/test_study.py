"""rpstudy (issue 12): studies on Dask distributed, for real.

A LocalCluster of 2 worker processes and a real `dask scheduler` with two `dask worker`
processes on 127.0.0.1 (free ports) each give, sample for sample, the bits of serial
fmpy.simulate_fmu runs; a worker killed in the middle loses no sample; failing samples are rows
with their status; bad input writes nothing; an interrupted study resumes without rerunning
what it wrote. Every process a test starts is stopped by its id; every wait is bounded.
"""

from __future__ import annotations

import concurrent.futures
import csv
import multiprocessing
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

PY = sys.executable
# The study of the equality tests: a grid crossed with draws of the start angle.
STUDY = [
    "--grid", "supply.f=30,50",
    "--vary", "motor.theta0=uniform:0:1.5707963",
    "--samples", "3",
    "--seed", "5",
    "--output", "arm.w_tip",
    "--output", "motor.speed",
    "--stop", "0.2",
    "--step", "1e-3",
]
OUTPUTS = ("arm.w_tip", "motor.speed")
# Bound of every wait for a process or a file [s].
WAIT = 60.0


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def rpstudy(*args: str, timeout: float = 120) -> subprocess.CompletedProcess:
    return subprocess.run([PY, "-m", "rpstudy", *args], capture_output=True, text=True, timeout=timeout)


def read(path) -> list[dict[str, str]]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _serial(fmu: str, runs: list[tuple[dict, float, float]]) -> list[dict[str, tuple[float, float]]]:
    """In a child process: fmpy.simulate_fmu per run -> {output: (peak |value|, final value)}."""
    import numpy as np
    from fmpy import simulate_fmu

    out = []
    for start_values, stop, step in runs:
        r = simulate_fmu(fmu, start_values=start_values, stop_time=stop, output_interval=step, output=list(OUTPUTS))
        out.append({o: (float(np.max(np.abs(r[o]))), float(r[o][-1])) for o in OUTPUTS})
    return out


def serial(fmu: str, runs) -> list[dict[str, tuple[float, float]]]:
    ctx = multiprocessing.get_context("spawn")
    with concurrent.futures.ProcessPoolExecutor(max_workers=1, mp_context=ctx) as pool:
        return pool.submit(_serial, fmu, runs).result(timeout=WAIT)


def assert_rows_equal_serial(fmu: str, rows, names, stop: float, step: float, fixed=None):
    runs = [({**(fixed or {}), **{n: float(r[n]) for n in names}}, stop, step) for r in rows]
    ref = serial(fmu, runs)
    for row, want in zip(rows, ref):
        assert row["status"] == "OK", row
        for o in OUTPUTS:
            # Bit for bit: the same FMU, the same communication points, the same start values.
            assert float(row[f"peak:{o}"]) == want[o][0], (row, o, want[o])
            assert float(row[f"final:{o}"]) == want[o][1], (row, o, want[o])


class Cluster:
    """`dask scheduler` and N `dask worker` processes on 127.0.0.1, each in its own session."""

    def __init__(self, n: int, tmp: Path):
        self.port = free_port()
        self.address = f"tcp://127.0.0.1:{self.port}"
        self.procs: list[subprocess.Popen] = []
        self.logs = []
        self._start("scheduler", ["scheduler", "--host", "127.0.0.1", "--port", str(self.port), "--no-dashboard"], tmp)
        self.workers = [
            self._start(f"worker{k}", ["worker", self.address, "--nthreads", "1", "--no-nanny", "--no-dashboard",
                                        "--host", "127.0.0.1", "--local-directory", str(tmp / f"w{k}")], tmp)
            for k in range(n)
        ]
        self.wait_for(n)

    def _start(self, name, args, tmp):
        log = open(tmp / f"{name}.log", "w")
        self.logs.append(log)
        # `python -m dask scheduler|worker ...` is the `dask` command of this interpreter.
        p = subprocess.Popen([PY, "-m", "dask", *args],
                             stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        self.procs.append(p)
        return p

    def wait_for(self, n: int):
        from distributed import Client

        deadline = time.monotonic() + WAIT
        while True:
            try:
                with Client(self.address, timeout=5) as c:
                    c.wait_for_workers(n, timeout=max(1.0, deadline - time.monotonic()))
                    return
            except OSError:
                if time.monotonic() > deadline:
                    raise
                time.sleep(0.2)

    def stop(self):
        for p in reversed(self.procs):
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGTERM)
        for p in self.procs:
            try:
                p.wait(timeout=3)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait(timeout=10)
        for log in self.logs:
            log.close()


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    c = Cluster(2, tmp_path_factory.mktemp("dask"))
    yield c
    c.stop()


@pytest.fixture(scope="module")
def system(fmu_path) -> str:
    return fmu_path("RPSystem")


def test_local_cluster_of_two_processes_equals_serial_fmpy(system, tmp_path):
    out = tmp_path / "local.csv"
    r = rpstudy("sweep", "--fmu", system, *STUDY, "--scheduler", "local:2", "--out", str(out))
    assert r.returncode == 0, r.stderr
    rows = read(out)
    assert list(rows[0]) == ["sample", "supply.f", "motor.theta0", "peak:arm.w_tip", "final:arm.w_tip",
                             "peak:motor.speed", "final:motor.speed", "status", "message"]
    assert [int(x["sample"]) for x in rows] == list(range(6))
    assert [x["supply.f"] for x in rows] == ["30.0"] * 3 + ["50.0"] * 3
    assert [x["motor.theta0"] for x in rows[:3]] == [x["motor.theta0"] for x in rows[3:]]
    assert len({x["motor.theta0"] for x in rows}) == 3
    assert_rows_equal_serial(system, rows, ["supply.f", "motor.theta0"], 0.2, 1e-3)
    assert not os.path.exists(str(out) + ".partial")


def test_real_scheduler_with_two_workers_equals_serial_fmpy_and_local(system, cluster, tmp_path):
    out = tmp_path / "remote.csv"
    r = rpstudy("sweep", "--fmu", system, *STUDY, "--scheduler", cluster.address, "--out", str(out), "--batch", "1")
    assert r.returncode == 0, r.stderr
    rows = read(out)
    assert len(rows) == 6
    assert_rows_equal_serial(system, rows, ["supply.f", "motor.theta0"], 0.2, 1e-3)


def test_failing_samples_are_rows_with_their_status_and_the_study_goes_on(system, cluster, tmp_path):
    out = tmp_path / "faults.csv"
    # k_U = 1e200: the integrator meets a non-finite state (Discard); screw.K = -5 is refused at
    # the set (Error); the runs after them on the same worker instance must be as good as new.
    r = rpstudy("sweep", "--fmu", system, "--grid", "supply.k_U=1.2,1e200", "--grid", "screw.K=80,-5,70",
                "--output", "arm.w_tip", "--output", "motor.speed", "--stop", "0.2", "--step", "1e-3",
                "--scheduler", cluster.address, "--out", str(out), "--batch", "6")
    assert r.returncode == 0, r.stderr
    assert "6 samples (6 run, 0 resumed, 4 failed)" in r.stdout, r.stdout
    rows = read(out)
    assert [x["status"] for x in rows] == ["OK", "Error", "OK", "Discard", "Error", "Discard"]
    for x in rows:
        if x["status"] == "Error":
            assert "fmi2SetReal" in x["message"] and "screw.K" in x["message"] and "> 0" in x["message"], x
            assert x["peak:arm.w_tip"] == "" and x["final:arm.w_tip"] == ""
        if x["status"] == "Discard":
            assert "fmi2DoStep" in x["message"] and "last successful time" in x["message"], x
    ok = [x for x in rows if x["status"] == "OK"]
    assert_rows_equal_serial(system, ok, ["supply.k_U", "screw.K"], 0.2, 1e-3)


@pytest.mark.parametrize(
    "args, says",
    [
        (["--grid", "nope=1,2"], 'no variable "nope"'),
        (["--vary", "motor.theta0=gauss:0:1"], "unknown distribution"),
        (["--vary", "motor.theta0=uniform:1:0"], "LO < HI"),
        (["--vary", "screw.K=normal:80:-1"], "SD > 0"),
        (["--grid", "motor.speed=1,2"], "cannot set motor.speed"),
        (["--grid", "supply.f=30", "--output", "nope"], 'no variable "nope"'),
        (["--grid", "supply.f=30", "--set", "supply.f"], "expected NAME=VALUE"),
        (["--grid", "supply.f=30,x"], "not a number"),
        (["--grid", "supply.f=30", "--scheduler", "local:zero"], "local:N"),
    ],
)
def test_bad_input_is_named_and_writes_nothing(system, tmp_path, args, says):
    out = tmp_path / "bad.csv"
    cmd = ["sweep", "--fmu", system, *args, "--out", str(out)]
    if "--scheduler" not in args:
        cmd += ["--scheduler", "local:1"]
    r = rpstudy(*cmd, timeout=WAIT)
    assert r.returncode == 2, (r.stdout, r.stderr)
    assert r.stderr.startswith("error: ") and says in r.stderr, r.stderr
    assert list(tmp_path.iterdir()) == []


def test_an_unreachable_scheduler_is_named_within_the_timeout(system, tmp_path):
    out = tmp_path / "none.csv"
    address = f"tcp://127.0.0.1:{free_port()}"  # nothing listens there
    t0 = time.monotonic()
    r = rpstudy("sweep", "--fmu", system, *STUDY, "--scheduler", address, "--connect-timeout", "2", "--out", str(out), timeout=WAIT)
    assert r.returncode == 2, (r.stdout, r.stderr)
    assert f"cannot reach the Dask scheduler at {address} within 2 s" in r.stderr, r.stderr
    assert time.monotonic() - t0 < 30
    assert list(tmp_path.iterdir()) == []


def _wait_rows(path: str, n: int, proc=None) -> int:
    """Waits until `path` holds at least n data rows; returns how many it held."""
    deadline = time.monotonic() + WAIT
    while time.monotonic() < deadline:
        if os.path.exists(path):
            with open(path) as f:
                rows = f.read().count("\n") - 1
            if rows >= n:
                return rows
        if proc is not None and proc.poll() is not None:
            raise AssertionError(f"the study ended before {n} rows: {proc.communicate()}")
        time.sleep(0.02)
    raise AssertionError(f"{path} never reached {n} rows")


# The longer study of the kill and resume tests: 1e-4 s steps, one sample per task, 1 s each
# (~40 ms a sample with the Runner's direct loop): the study must still be running when the
# test has seen its first rows, polling every 20 ms (0.25 s runs let it finish in between).
LONG = ["--vary", "motor.theta0=uniform:0:1.5707963", "--vary", "screw.K=uniform:60:95", "--samples", "24",
        "--seed", "9", "--output", "arm.w_tip", "--output", "motor.speed", "--stop", "1.0", "--step", "1e-4", "--batch", "1"]


def test_a_worker_killed_in_the_middle_loses_no_sample(system, tmp_path):
    c = Cluster(2, tmp_path)
    try:
        out = tmp_path / "kill.csv"
        study = subprocess.Popen([PY, "-m", "rpstudy", "sweep", "--fmu", system, *LONG, "--scheduler", c.address, "--out", str(out)],
                                 stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
        try:
            before = _wait_rows(str(out) + ".partial", 4, study)
            victim = c.workers[0]
            os.killpg(victim.pid, signal.SIGKILL)
            assert victim.wait(timeout=10) == -signal.SIGKILL
            stdout, stderr = study.communicate(timeout=WAIT)
        finally:
            if study.poll() is None:
                os.killpg(study.pid, signal.SIGKILL)
                study.wait(timeout=10)
        assert study.returncode == 0, stderr
        assert before < 24, "the study was over before the kill"
        rows = read(out)
        assert [int(x["sample"]) for x in rows] == list(range(24))
        assert all(x["status"] == "OK" for x in rows)
        assert_rows_equal_serial(system, rows, ["motor.theta0", "screw.K"], 1.0, 1e-4)
    finally:
        c.stop()


def test_an_interrupted_study_resumes_without_rerunning_what_it_wrote(system, cluster, tmp_path):
    out = tmp_path / "resume.csv"
    partial = str(out) + ".partial"
    study = subprocess.Popen([PY, "-m", "rpstudy", "sweep", "--fmu", system, *LONG, "--scheduler", cluster.address, "--out", str(out)],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True)
    try:
        _wait_rows(partial, 5, study)
        os.killpg(study.pid, signal.SIGKILL)
        study.wait(timeout=10)
    finally:
        if study.poll() is None:
            os.killpg(study.pid, signal.SIGKILL)
            study.wait(timeout=10)
    assert not out.exists(), "an interrupted study must not leave its table"
    kept = read(partial)
    assert 5 <= len(kept) < 24
    # Another design refuses the rows; nothing is changed.
    other = [*LONG]
    other[other.index("--seed") + 1] = "10"
    r = rpstudy("sweep", "--fmu", system, *other, "--scheduler", cluster.address, "--out", str(out), "--resume")
    assert r.returncode == 2 and "cannot resume" in r.stderr, r.stderr
    assert read(partial) == kept
    r = rpstudy("sweep", "--fmu", system, *LONG, "--scheduler", cluster.address, "--out", str(out), "--resume")
    assert r.returncode == 0, r.stderr
    assert f"24 samples ({24 - len(kept)} run, {len(kept)} resumed, 0 failed)" in r.stdout, r.stdout
    rows = read(out)
    assert [int(x["sample"]) for x in rows] == list(range(24))
    by_sample = {x["sample"]: x for x in rows}
    assert all(by_sample[k["sample"]] == k for k in kept), "a written row changed on resume"
    assert not os.path.exists(partial)
    # Resuming a finished study runs nothing.
    r = rpstudy("sweep", "--fmu", system, *LONG, "--scheduler", cluster.address, "--out", str(out), "--resume")
    assert r.returncode == 0 and "(0 run, 24 resumed" in r.stdout, r.stdout
    assert_rows_equal_serial(system, rows[::8], ["motor.theta0", "screw.K"], 1.0, 1e-4)


def _parquet(path) -> tuple[dict[str, str], list[dict]]:
    import pyarrow.parquet as pq

    t = pq.read_table(path)
    return {f.name: str(f.type) for f in t.schema}, t.to_pylist()


def _assert_parquet_equals_csv(parquet, csv_rows):
    types, rows = _parquet(parquet)
    assert list(types) == list(csv_rows[0])
    for col, ty in types.items():
        want = "int64" if col == "sample" else "string" if col in ("status", "message") else "double"
        assert ty == want, (col, ty)
    assert len(rows) == len(csv_rows)
    for p, c in zip(rows, csv_rows):
        for col in types:
            if types[col] == "double":
                assert (p[col] is None and c[col] == "") or p[col] == float(c[col]), (col, p, c)
            else:
                assert str(p[col]) == c[col], (col, p, c)


# The fault grid (two OK samples, two Error, two Discard: nulls in the Parquet table).
FAULTS = ["--grid", "supply.k_U=1.2,1e200", "--grid", "screw.K=80,-5,70", "--output", "arm.w_tip",
          "--output", "motor.speed", "--stop", "0.2", "--step", "1e-3"]


def test_parquet_holds_the_csv_table_with_its_types_and_resumes_from_a_partial_csv(system, cluster, tmp_path):
    csv_out, pq_out = tmp_path / "t.csv", tmp_path / "t.parquet"
    for out in (csv_out, pq_out):
        r = rpstudy("sweep", "--fmu", system, *FAULTS, "--scheduler", cluster.address, "--out", str(out))
        assert r.returncode == 0, r.stderr
    rows = read(csv_out)
    assert [x["status"] for x in rows] == ["OK", "Error", "OK", "Discard", "Error", "Discard"]
    _assert_parquet_equals_csv(pq_out, rows)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["t.csv", "t.parquet"]
    # An interrupted Parquet study leaves the same partial CSV; --resume runs only the rest.
    pq_out.unlink()
    with open(csv_out) as f:
        lines = f.readlines()
    with open(str(pq_out) + ".partial", "w") as f:
        f.writelines(lines[:4])  # the header and samples 0-2
    r = rpstudy("sweep", "--fmu", system, *FAULTS, "--scheduler", cluster.address, "--out", str(pq_out), "--resume")
    assert r.returncode == 0, r.stderr
    assert "6 samples (3 run, 3 resumed, 4 failed)" in r.stdout, r.stdout
    _assert_parquet_equals_csv(pq_out, rows)
    assert not os.path.exists(str(pq_out) + ".partial")
    # Resuming the finished Parquet study reads it back and runs nothing.
    r = rpstudy("sweep", "--fmu", system, *FAULTS, "--scheduler", cluster.address, "--out", str(pq_out), "--resume")
    assert r.returncode == 0 and "(0 run, 6 resumed, 4 failed)" in r.stdout, r.stdout
    _assert_parquet_equals_csv(pq_out, rows)


def test_the_plugin_takes_the_workers_profiler_off_while_the_fmu_is_there(system, cluster, tmp_path):
    from distributed import Client

    def _worker_state(dask_worker):  # nested: cloudpickle sends it by value (the workers cannot import this file)
        from rpstudy.cluster import _RUNNERS

        return sorted(_RUNNERS), sorted(dask_worker.periodic_callbacks)

    r = rpstudy("sweep", "--fmu", system, *STUDY, "--scheduler", cluster.address, "--out", str(tmp_path / "p.csv"))
    assert r.returncode == 0, r.stderr
    with Client(cluster.address, timeout=WAIT) as client:
        state = client.run(_worker_state)
    assert len(state) == 2
    for runners, callbacks in state.values():
        assert runners, "the worker has no FMU"
        assert "heartbeat" in callbacks and "profile" not in callbacks and "profile-cycle" not in callbacks, callbacks


def test_a_design_drawn_by_fmu_build_sweep_runs_the_same_points_here(system, cluster, tmp_path):
    from cosim_engines import fmu_build

    sweep = tmp_path / "sweep"
    fmu_build("sweep", system, "--param", "supply.f=30,50", "--vary", "motor.theta0=uniform:0:1.5707963",
              "--vary", "screw.K=normal:80:5", "--samples", "3", "--seed", "11", "--stop", "0.2", "--step", "1e-3",
              "--jobs", "1", "--out", str(sweep))
    design = sweep / "sweep_supply_f__motor_theta0__screw_K.csv"
    theirs = read(design)
    out = tmp_path / "design.csv"
    r = rpstudy("sweep", "--fmu", system, "--design", str(design), "--output", "arm.w_tip", "--output", "motor.speed",
                "--stop", "0.2", "--step", "1e-3", "--scheduler", cluster.address, "--out", str(out))
    assert r.returncode == 0, r.stderr
    ours = read(out)
    names = ["supply.f", "motor.theta0", "screw.K"]
    assert list(ours[0])[1:4] == names
    assert len(ours) == len(theirs) == 6
    for a, b in zip(ours, theirs):
        assert all(float(a[n]) == float(b[n]) for n in names), (a, b)
        assert a["status"] == b["status"] == "OK"
        # The same points through FMPy and through fmu-build's importer: measured within a few
        # ulps (up to 3e-15 relative), not bit for bit (the cause was not traced).
        for o in OUTPUTS:
            assert float(a[f"peak:{o}"]) == pytest.approx(float(b[f"{o}.peak"]), rel=1e-9), (o, a, b)
    assert_rows_equal_serial(system, ours, names, 0.2, 1e-3)
    # --design with --grid, or a design with a non-number, is bad input.
    r = rpstudy("sweep", "--fmu", system, "--design", str(design), "--grid", "supply.f=30", "--scheduler", "local:1",
                "--out", str(tmp_path / "bad.csv"), timeout=WAIT)
    assert r.returncode == 2 and "no --grid or --vary" in r.stderr, r.stderr
    broken = tmp_path / "broken.csv"
    broken.write_text("supply.f,screw.K\n30,x\n")
    r = rpstudy("sweep", "--fmu", system, "--design", str(broken), "--scheduler", "local:1",
                "--out", str(tmp_path / "bad.csv"), timeout=WAIT)
    assert r.returncode == 2 and "not a number" in r.stderr, r.stderr
    assert not (tmp_path / "bad.csv").exists()
