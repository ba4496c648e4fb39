"""Samples per second of the 30 Hz, 1 s direct start (start angle drawn uniformly), every row
measured in one run: a serial FMPy loop (one instance, reset between samples), `fmu-build
sweep --jobs 1/2` (native importer threads, one process per study), Dask with 1 and 2
single-threaded worker processes (cluster started and the FMU sent before timing; default
batching, and one sample per task).

    python -m rpstudy bench --fmu target/fmus/RPSystem.fmu [--fmu-build target/release/fmu-build]

The first table is the time of a study of N samples, all costs in. The second separates them:
each runner also runs N/4 samples, and the line through the two times gives the steady-state
time per sample (its slope) and the fixed cost of a study (its intercept: the fmu-build
process's start and FMU load, a Dask study's plugin registration, task submission and the
last task's return, the table's write). The cluster's start and the FMU's first trip to the
workers (extraction and instantiation) come before any study and are timed on their own.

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


def _best(repeat: int, f) -> float:
    best = math.inf
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        best = min(best, time.perf_counter() - t)
    return best


def _serial(fmu: str, points, config, sizes, repeat: int) -> list[float]:
    import fmpy

    runner = Runner(fmpy.extract(fmu))
    runner.run(config, points[0])  # instantiate outside the timing, as the workers do

    def loop(pts):
        for p in pts:
            r = runner.run(config, p)
            if r.status != "OK":
                raise StudyError(f"bench sample failed: {r.message}")

    return [_best(repeat, lambda: loop(points[:n])) for n in sizes]


def _fmu_build(binary: str, fmu: str, sizes, jobs: int, step: float, period: float, repeat: int) -> list[float]:
    out = []
    with tempfile.TemporaryDirectory() as d:
        for n in sizes:
            cmd = [binary, "sweep", fmu, "--vary", f"motor.theta0=uniform:0:{period}", "--samples", str(n), "--seed", "3",
                   "--set", "supply.f=30", "--stop", "1", "--step", str(step), "--jobs", str(jobs), "--out", d]
            out.append(_best(repeat, lambda: subprocess.run(cmd, check=True, capture_output=True)))
    return out


def _dask(fmu: str, workers: int, names, points, config, runs, repeat: int) -> tuple[float, float, list[float]]:
    """(cluster start [s], FMU to the workers [s], best time of each (samples, batch) run)."""
    from rpstudy.cluster import connect
    from rpstudy.study import run_study

    t = time.perf_counter()
    client, cluster = connect(f"local:{workers}", 30)
    client.wait_for_workers(workers, timeout=30)
    t_start = time.perf_counter() - t
    try:
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "b.csv")
            # The plugin reaches the workers, each extracts the FMU and makes its instance.
            t = time.perf_counter()
            run_study(client, fmu, names, points[: 2 * workers], config, out, batch=1, progress=False)
            t_fmu = time.perf_counter() - t
            best = [_best(repeat, lambda: run_study(client, fmu, names, points[:n], config, out, batch=b, progress=False))
                    for n, b in runs]
            return t_start, t_fmu, best
    finally:
        client.close()
        cluster.close()


def main(a) -> int:
    if not os.path.isfile(a.fmu):
        raise StudyError(f"no FMU at {a.fmu}")
    if not os.path.isfile(a.fmu_build):
        raise StudyError(f"no fmu-build binary at {a.fmu_build} (cargo build --release -p fmu-build)")
    n, period = a.samples, 2 * math.pi / 4
    if n < 8:
        raise StudyError("--samples must be at least 8 (the steady state is timed on a quarter of them)")
    quarter = n // 4
    sizes = (n, quarter)
    names, points = _design(n, period)
    config = Config(outputs=("arm.w_tip", "motor.speed"), stop=1.0, step=a.step)
    r = a.repeat
    timed = {"FMPy loop, serial (one instance, reset)": _serial(a.fmu, points, config, sizes, r)}
    for jobs in (1, 2):
        timed[f"fmu-build sweep --jobs {jobs}"] = _fmu_build(a.fmu_build, a.fmu, sizes, jobs, a.step, period, r)
    start1, fmu1, (d1, d1q, d1_b1) = _dask(a.fmu, 1, names, points, config, [(n, None), (quarter, None), (n, 1)], r)
    start2, fmu2, (d2, d2q) = _dask(a.fmu, 2, names, points, config, [(n, None), (quarter, None)], r)
    timed["Dask LocalCluster, 1 worker"] = [d1, d1q]
    timed["Dask LocalCluster, 2 workers"] = [d2, d2q]
    load = os.getloadavg()[0]
    lines = [
        f"{n} samples of RPSystem, 30 Hz direct start, 1 s, step {a.step:g} s; fastest of {r} runs each; load average {load:.1f} at the end",
        "",
        "| runner | time [s] | samples/s | ms per sample |",
        "|---|---|---|---|",
    ]
    for what, (t, _) in timed.items():
        lines.append(f"| {what} | {t:.2f} | {n / t:.1f} | {1e3 * t / n:.2f} |")
    lines.append(f"| Dask LocalCluster, 1 worker, 1 sample per task | {d1_b1:.2f} | {n / d1_b1:.1f} | {1e3 * d1_b1 / n:.2f} |")
    steady = {}
    lines += ["", f"Steady state and fixed cost of a study (the line through the times of {n} and {quarter} samples):", "",
              "| runner | steady ms per sample | fixed cost of a study [s] |", "|---|---|---|"]
    for what, (t, tq) in timed.items():
        slope = (t - tq) / (n - quarter)
        steady[what] = slope
        lines.append(f"| {what} | {1e3 * slope:.2f} | {t - n * slope:.3f} |")
    serial = timed["FMPy loop, serial (one instance, reset)"][0]
    s_serial = steady["FMPy loop, serial (one instance, reset)"]
    fb1, fb2 = timed["fmu-build sweep --jobs 1"][0], timed["fmu-build sweep --jobs 2"][0]
    s1, s2 = steady["Dask LocalCluster, 1 worker"], steady["Dask LocalCluster, 2 workers"]
    lines += [
        "",
        f"- before any study: LocalCluster start {start1:.2f} s (1 worker), {start2:.2f} s (2 workers); the FMU to the "
        f"workers (plugin, extraction, first instance) {fmu1:.2f} s / {fmu2:.2f} s",
        f"- fmu-build sweep: 2 jobs give {fb1 / fb2:.2f} x the throughput of 1",
        f"- Dask: 2 workers give {d1 / d2:.2f} x the throughput of 1 ({s1 / s2:.2f} x in the steady state)",
        f"- Dask's overhead per sample: {1e3 * (d1 - serial) / n:+.2f} ms with default batching "
        f"({1e3 * (s1 - s_serial):+.2f} ms in the steady state), {1e3 * (d1_b1 - serial) / n:+.2f} ms with one sample "
        f"per task, next to {1e3 * serial / n:.2f} ms of simulation",
    ]
    print("\n".join(lines))
    return 0
