"""The vibration controller's Monte Carlo (issue 30) in CI: a small sample (20 plants) of
`python -m rpstudy control montecarlo` on a LocalCluster of 2 worker processes bound to
127.0.0.1, time-bounded. The 500-sample run is done by hand; its result is committed in
docs/figures/control_montecarlo.json (docs/control.md).

Every sample must stay stable with first-mode damping >= 0.1 and the controller's output within
the drive's current limit; a worker's sample is the same as the same sample run in this process
(the plugin ships the FMUs' bytes, nothing else)."""

from __future__ import annotations

import json
import math
import subprocess
import sys
import time

import pytest

PY = sys.executable
# Bound of the Dask run [s]: 20 samples of about 0.8 s each on two workers, plus start-up.
WAIT = 240.0
SAMPLES = 20


@pytest.fixture(scope="module")
def plant_and_controller(fmu_path):
    return fmu_path("RPSystem"), fmu_path("RPController")


def test_twenty_samples_on_two_local_workers_stay_stable_and_damped(plant_and_controller):
    from distributed import Client, LocalCluster

    from rpstudy import closedloop

    plant, ctrl = plant_and_controller
    samples = closedloop.draw(SAMPLES, 30)
    t0 = time.perf_counter()
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster, Client(cluster, timeout=30) as client:
        addr = cluster.scheduler_address
        assert addr.startswith("tcp://127.0.0.1:"), addr
        client.wait_for_workers(2, timeout=60)
        o = closedloop.run(client, plant, ctrl, samples, batch=2)
    seconds = time.perf_counter() - t0
    assert seconds < WAIT, f"the run took {seconds:.0f} s"
    s = closedloop.summarize(o.rows, 30, o.seconds, 2)
    print(json.dumps({k: v for k, v in s.items() if k not in ("worst_sample", "box")}, indent=1))
    assert s["samples"] == SAMPLES and s["failed"] == 0, [r["status"] for r in o.rows]
    assert s["stable"] == SAMPLES
    assert s["zeta_min"] >= 0.1, s["worst_sample"]
    # The controller clamps its output at u_max, the drive's current limit (10 A); the
    # current the motor draws stays within it too.
    with open(_design()) as f:
        limit = json.load(f)["u_max"]
    assert s["i_ff_peak_max"] <= limit * (1 + 1e-12) and s["i_peak_max"] <= limit
    # The samples are those of the draw, in order.
    for row, values in zip(o.rows, samples):
        for k, v in values.items():
            assert row[k] == v
    # One sample again in this process: the same numbers.
    import tempfile
    import zipfile

    with tempfile.TemporaryDirectory() as d:
        dirs = []
        for tag, path in (("plant", plant), ("ctrl", ctrl)):
            with zipfile.ZipFile(path) as z:
                z.extractall(f"{d}/{tag}")
            dirs.append(f"{d}/{tag}")
        here = closedloop.LoopRunner(*dirs).sample(samples[0])
    for k in ("zeta", "f_n", "residual", "i_ff_move"):
        assert math.isclose(here[k], o.rows[0][k], rel_tol=1e-12, abs_tol=1e-15), k


def _design() -> str:
    import pathlib

    return str(pathlib.Path(__file__).resolve().parents[2] / "designs" / "lqg.json")


def test_the_command_line_writes_the_summary_and_names_a_missing_fmu(plant_and_controller, tmp_path):
    plant, ctrl = plant_and_controller
    out, table = tmp_path / "mc.json", tmp_path / "mc.csv"
    p = subprocess.run(
        [PY, "-m", "rpstudy", "control", "montecarlo", "--plant", plant, "--controller", ctrl,
         "--samples", "4", "--seed", "7", "--scheduler", "local:2", "--out", str(out),
         "--csv", str(table)],
        capture_output=True, text=True, timeout=WAIT)
    assert p.returncode == 0, p.stdout + p.stderr
    s = json.loads(out.read_text())
    assert s["samples"] == 4 and s["stable"] == 4 and s["workers"] == 2
    assert len(table.read_text().splitlines()) == 5
    missing = tmp_path / "none.fmu"
    p = subprocess.run(
        [PY, "-m", "rpstudy", "control", "montecarlo", "--plant", str(missing), "--controller", ctrl,
         "--out", str(tmp_path / "no.json")],
        capture_output=True, text=True, timeout=60)
    assert p.returncode != 0 and str(missing) in p.stderr
    assert not (tmp_path / "no.json").exists()
