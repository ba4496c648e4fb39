"""Samples per second of the 30 Hz, 1 s direct start (start angle drawn uniformly), every row
measured in one run: a serial FMPy loop (one instance, reset between samples), `fmu-build
sweep --jobs 1/2` (native importer threads), Dask with 1 and 2 single-threaded worker processes
(cluster started and the FMU sent before timing; default batching, and one sample per task).

    python -m rpstudy bench --fmu target/fmus/RPSystem.fmu [--fmu-build target/release/fmu-build]

A benchmark, not a test: on a shared machine the numbers move; the ratios are what to read.
"""

from __future__ import annotations

import math
import os
import subprocess
import tempfile
import time

from rpstudy.design import StudyError, Vary, samples
from rpstudy.runner import Config, Runner


def _design(n: int, period: float):
    return samples([("supply.f", [30.0])], [Vary("motor.theta0", "uniform", 0.0, period)], n, 3)


def _serial(fmu: str, names, points, config, repeat: int) -> float:
    import fmpy

    runner = Runner(fmpy.extract(fmu))
    runner.run(config, points[0])  # instantiate outside the timing, as the workers do
    best = math.inf
    for _ in range(repeat):
        t = time.perf_counter()
        for p in points:
            r = runner.run(config, p)
            if r.status != "OK":
                raise StudyError(f"bench sample failed: {r.message}")
        best = min(best, time.perf_counter() - t)
    return best


def _fmu_build(binary: str, fmu: str, n: int, jobs: int, step: float, period: float, repeat: int) -> float:
    best = math.inf
    with tempfile.TemporaryDirectory() as d:
        cmd = [binary, "sweep", fmu, "--vary", f"motor.theta0=uniform:0:{period}", "--samples", str(n), "--seed", "3",
               "--set", "supply.f=30", "--stop", "1", "--step", str(step), "--jobs", str(jobs), "--out", d]
        for _ in range(repeat):
            t = time.perf_counter()
            subprocess.run(cmd, check=True, capture_output=True)
            best = min(best, time.perf_counter() - t)
    return best


def _dask(fmu: str, workers: int, names, points, config, batches, repeat: int) -> list[float]:
    from rpstudy.cluster import connect
    from rpstudy.study import run_study

    client, cluster = connect(f"local:{workers}", 30)
    try:
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "b.csv")
            # Warm-up: the plugin reaches the workers, each makes its instance.
            run_study(client, fmu, names, points[: 2 * workers], config, out, batch=1, progress=False)
            best = []
            for batch in batches:
                times = []
                for _ in range(repeat):
                    t = time.perf_counter()
                    run_study(client, fmu, names, points, config, out, batch=batch, progress=False)
                    times.append(time.perf_counter() - t)
                best.append(min(times))
            return best
    finally:
        client.close()
        cluster.close()


def main(a) -> int:
    if not os.path.isfile(a.fmu):
        raise StudyError(f"no FMU at {a.fmu}")
    if not os.path.isfile(a.fmu_build):
        raise StudyError(f"no fmu-build binary at {a.fmu_build} (cargo build --release -p fmu-build)")
    n, period = a.samples, 2 * math.pi / 4
    names, points = _design(n, period)
    config = Config(outputs=("arm.w_tip", "motor.speed"), stop=1.0, step=a.step)
    rows = []
    r = a.repeat
    t_serial = _serial(a.fmu, names, points, config, r)
    rows.append(("FMPy loop, serial (one instance, reset)", t_serial))
    for jobs in (1, 2):
        rows.append((f"fmu-build sweep --jobs {jobs}", _fmu_build(a.fmu_build, a.fmu, n, jobs, a.step, period, r)))
    t1, t1_b1 = _dask(a.fmu, 1, names, points, config, [None, 1], r)
    (t2,) = _dask(a.fmu, 2, names, points, config, [None], r)
    t_dask = {1: t1, 2: t2}
    rows.append(("Dask LocalCluster, 1 worker", t1))
    rows.append(("Dask LocalCluster, 2 workers", t2))
    t_dask1_b1 = t1_b1
    rows.append(("Dask LocalCluster, 1 worker, 1 sample per task", t_dask1_b1))
    load = os.getloadavg()[0]
    lines = [
        f"{n} samples of RPSystem, 30 Hz direct start, 1 s, step {a.step:g} s; fastest of {r} runs each; load average {load:.1f} at the end",
        "",
        "| runner | time [s] | samples/s | ms per sample |",
        "|---|---|---|---|",
    ]
    for what, t in rows:
        lines.append(f"| {what} | {t:.2f} | {n / t:.1f} | {1e3 * t / n:.2f} |")
    fb1, fb2 = rows[1][1], rows[2][1]
    lines += [
        "",
        f"- fmu-build sweep: 2 jobs give {fb1 / fb2:.2f} x the throughput of 1",
        f"- Dask: 2 workers give {t_dask[1] / t_dask[2]:.2f} x the throughput of 1",
        f"- Dask's overhead per sample: {1e3 * (t_dask[1] - t_serial) / n:+.2f} ms with default batching, "
        f"{1e3 * (t_dask1_b1 - t_serial) / n:+.2f} ms with one sample per task, next to {1e3 * t_serial / n:.2f} ms of simulation",
    ]
    print("\n".join(lines))
    return 0
