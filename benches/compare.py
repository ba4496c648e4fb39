"""Side-by-side benchmark table: the native loop over the FMU's C ABI (from benches/native.rs),
FMPy co-simulation, FMPy model exchange with CVODE, and SciPy's solve_ivp on a Python port of
the equations (benches/rp_model.py). Run through `bash benches/run.sh`, which builds the FMUs,
runs the native side and then this script:

    python benches/compare.py --native target/bench/native.json --fmu target/bench/fmus/RPSystem.fmu

Every row's accuracy is measured against the reference run in native.json (the native FMU at
tolerance 1e-12 and step 1e-4), on the row's own output grid: the RMS error of motor.speed over
the run relative to the RMS speed, the error of the final speed, and the error of the peak
|arm.w_tip| over the grid.
"""

import argparse
import json
import math
import os
import shutil
import sys
import tempfile
import time

import numpy as np
import scipy
from scipy.integrate import solve_ivp

import fmpy
from fmpy import extract, read_model_description, simulate_fmu

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rp_model import RPSystem  # noqa: E402

STOP = 1.0
TOL = 1e-6
F = 50.0
OUTPUTS = ["motor.speed", "arm.w_tip"]


def timed(repeats, fn):
    """The fastest wall time of `repeats` runs of fn() (the run least disturbed by whatever
    else the machine does; native.rs does the same) and the last result."""
    times, result = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - t0)
    return min(times), result


def errors(ref, h, speed, w_tip):
    """Accuracy of a series on the grid k h against the reference sampled on the same grid."""
    stride = int(round(h / ref["h"]))
    r_speed = np.asarray(ref["speed"])[::stride]
    r_tip = np.asarray(ref["w_tip"])[::stride]
    speed, w_tip = np.asarray(speed), np.asarray(w_tip)
    if len(speed) != len(r_speed):
        raise SystemExit(f"grid mismatch: {len(speed)} samples against {len(r_speed)}")
    rms = math.sqrt(np.mean((speed - r_speed) ** 2)) / math.sqrt(np.mean(r_speed**2))
    final = abs(speed[-1] - r_speed[-1]) / abs(r_speed[-1])
    peak_ref = np.max(np.abs(r_tip))
    peak = abs(np.max(np.abs(w_tip)) - peak_ref) / peak_ref
    return {"rms": rms, "final": final, "peak": peak, "peak_mm": 1e3 * np.max(np.abs(w_tip))}


def fmpy_run(unzipdir, md, h, fmi_type):
    kwargs = dict(
        validate=False,
        model_description=md,
        fmi_type=fmi_type,
        stop_time=STOP,
        output_interval=h,
        relative_tolerance=TOL,
        start_values={"supply.f": F},
        output=OUTPUTS,
    )
    if fmi_type == "ModelExchange":
        kwargs["solver"] = "CVode"
    return simulate_fmu(unzipdir, **kwargs)


def scipy_run(model, method, h, rtol=TOL):
    grid = np.linspace(0.0, STOP, int(round(STOP / h)) + 1)
    atol = [rtol * n for n in model.nominals]
    fun = lambda t, y: model.rhs(t, y.tolist())  # noqa: E731
    sol = solve_ivp(
        fun, (0.0, STOP), model.initial_state(), method=method, rtol=rtol, atol=atol, t_eval=grid
    )
    if not sol.success:
        raise SystemExit(f"solve_ivp {method}: {sol.message}")
    speed = sol.y[3]
    w_tip = sum(sol.y[6 + i] * model.phi_tip[i] for i in range(model.n))
    return sol, speed, w_tip


def fmt_err(e):
    return f"{e:8.1e}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--native", required=True, help="JSON written by benches/native.rs")
    ap.add_argument("--fmu", required=True, help="RPSystem.fmu")
    ap.add_argument("--repeats", type=int, default=3, help="timed runs per Python row (median)")
    args = ap.parse_args()

    with open(args.native) as f:
        nat = json.load(f)
    ref = nat["reference"]

    rows = []  # (number, name, h, seconds, errors, note)
    for r in nat["rows"]:
        e = errors(ref, r["h"], r["series"]["speed"], r["series"]["w_tip"])
        note = f"{r['rhs_evals']} rhs, {r['accepted']}+{r['rejected']} steps"
        rows.append(("1", "FMU CS, native loop over the C ABI", r["h"], r["time"], e, note))
    for r in nat.get("fmi3", []):
        e = errors(ref, r["h"], r["series"]["speed"], r["series"]["w_tip"])
        rows.append(("1\"", "FMU CS, FMI 3.0 (fmi3DoStep), native", r["h"], r["time"], e, "same results as row 1"))
    for r in nat["tighter"]:
        e = errors(ref, r["h"], r["series"]["speed"], r["series"]["w_tip"])
        name = f"  the same at tolerance {r['tol']:g}"
        rows.append(("1'", name, r["h"], r["time"], e, f"{r['rhs_evals']} rhs"))
    for r in nat.get("dopri5", []):
        e = errors(ref, r["h"], r["series"]["speed"], r["series"]["w_tip"])
        note = f"{r['rhs_evals']} rhs, {r['accepted']}+{r['rejected']} steps"
        rows.append(("1d", "  the same with solver.method = dopri5", r["h"], r["time"], e, note))

    tmp = tempfile.mkdtemp(prefix="rp-bench-py-")
    try:
        unzipdir = extract(args.fmu, unzipdir=os.path.join(tmp, "fmu"))
        md = read_model_description(unzipdir, validate=True)
        for h in [r["h"] for r in nat["rows"]]:
            t, res = timed(args.repeats, lambda: fmpy_run(unzipdir, md, h, "CoSimulation"))
            e = errors(ref, h, res["motor.speed"], res["arm.w_tip"])
            rows.append(("2", "FMU CS, FMPy simulate_fmu", h, t, e, ""))
        for h in [r["h"] for r in nat["rows"]]:
            t, res = timed(args.repeats, lambda: fmpy_run(unzipdir, md, h, "ModelExchange"))
            e = errors(ref, h, res["motor.speed"], res["arm.w_tip"])
            rows.append(("3", "FMU ME, FMPy + CVODE (BDF)", h, t, e, ""))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)

    model = RPSystem(f=F)
    for method in ["RK45", "DOP853", "LSODA"]:
        for h in [r["h"] for r in nat["rows"]]:
            t, (sol, speed, w_tip) = timed(args.repeats, lambda: scipy_run(model, method, h))
            e = errors(ref, h, speed, w_tip)
            rows.append(("4", f"Python port, SciPy solve_ivp {method}", h, t, e, f"{sol.nfev} rhs"))

    # How good the reference is: against the same run at a 10 x looser tolerance.
    ref_check = errors(ref, ref["h"], nat["reference_looser"]["speed"], nat["reference_looser"]["w_tip"])

    # The port reproduces the FMU: the same equations at tolerance 1e-12 against the reference.
    _, port_speed, port_tip = scipy_run(model, "DOP853", 1e-4, rtol=1e-12)
    port = errors(ref, 1e-4, port_speed, port_tip)
    y0 = model.initial_state()
    n_rhs = 2000
    t0 = time.perf_counter()
    for k in range(n_rhs):
        model.rhs(1e-4 * k, y0)
    py_rhs = (time.perf_counter() - t0) / n_rhs

    # ---- the table ------------------------------------------------------------------------
    row1 = {r[2]: r[3] for r in rows if r[0] == "1"}
    load = open("/proc/loadavg").read().split()[:3] if os.path.exists("/proc/loadavg") else ["?"]
    print()
    print(
        f"RPSystem, direct start at {F:g} Hz, {STOP:g} s simulated, tolerance {TOL:g}; "
        f"{nat['cores']} cores; every row measured in this run (fastest of the timed runs: "
        f"21 native, {args.repeats} Python); load average at the end {' '.join(load)} "
        f"(above ~0.2 other work shares the cores)."
    )
    print(
        f"Errors against the native FMU at tolerance 1e-12, step {ref['h']:g}, on each row's own output grid: "
        "speed RMS = RMS(speed - ref) / RMS(ref); final = final speed; peak = peak |arm.w_tip|."
    )
    print()
    head = (
        f"{'row':<4}{'what':<40}{'step':>7}{'time [ms]':>12}{'x row 1':>9}"
        f"{'speed RMS':>11}{'final':>10}{'peak tip':>10}{'peak [mm]':>11}  notes"
    )
    print(head)
    print("-" * len(head))
    for num, name, h, t, e, note in rows:
        ratio = t / row1[h]
        print(
            f"{num:<4}{name:<40}{h:>7.0e}{1e3 * t:>12.2f}{ratio:>9.1f}"
            f"{fmt_err(e['rms']):>11}{fmt_err(e['final']):>10}{fmt_err(e['peak']):>10}"
            f"{e['peak_mm']:>11.4f}  {note}"
        )
    rhs_t = nat["rhs_time"]
    for r in nat["rows"]:
        inside = r["rhs_evals"] * rhs_t
        print(
            f"{'5':<4}{'rhs evaluations in row 1':<40}{r['h']:>7.0e}{1e3 * inside:>12.2f}"
            f"{inside / r['time']:>9.2f}  {r['rhs_evals']} x {1e9 * rhs_t:.1f} ns; "
            f"outside the rhs: {100 * (1 - inside / r['time']):.1f} % of row 1"
        )
    indep = [
        100 * (1 - r["rhs_evals"] * nat["rhs_time_independent"] / r["time"]) for r in nat["rows"]
    ]
    print(
        f"    one rhs evaluation: {1e9 * rhs_t:.1f} ns timed one after another, each on the "
        f"previous result, as the integrator's stages are (cross-check: one more evaluation per "
        f"stage inside the integrator costs {1e9 * nat['rhs_time_marginal']:.1f} ns); "
        f"independent evaluations overlap in the processor and take {1e9 * nat['rhs_time_independent']:.1f} ns "
        f"(with that figure {' / '.join(f'{v:.0f}' for v in indep)} % of row 1 would be outside)"
    )
    print("-" * len(head))
    print(
        f"reference: the native FMU at tolerance 1e-12, step {ref['h']:g}; the same at 1e-11 differs from it by "
        f"speed RMS {ref_check['rms']:.1e}, peak tip {ref_check['peak']:.1e}"
    )
    print(
        f"Python port check (DOP853, rtol 1e-12, step 1e-4, against the reference): speed RMS "
        f"{port['rms']:.1e}, final {port['final']:.1e}, peak tip {port['peak']:.1e} "
        f"({port['peak_mm']:.4f} mm); one Python rhs {1e6 * py_rhs:.1f} us vs "
        f"{1e9 * rhs_t:.1f} ns native"
    )
    print(
        f"row 1 drives {os.path.basename(nat['so'])} unzipped from {nat['fmu']} (libloading, "
        f"no fmu-build importer); rows 2-3: FMPy {fmpy.__version__} on the same FMU, "
        f"unzipped and its modelDescription read once before timing; row 4: SciPy "
        f"{scipy.__version__}, numpy {np.__version__}, Python {sys.version.split()[0]}"
    )

    # ---- targets --------------------------------------------------------------------------
    print()
    print("targets")
    ok = lambda b: "met   " if b else "MISSED"  # noqa: E731
    # Accuracy = speed RMS error and peak-tip error; where row 1 at tolerance 1e-6 is less
    # accurate than the other row, the comparison is with the fastest row-1 run at a tighter
    # tolerance that is as accurate in both. "As accurate" allows each error EQUAL_WITHIN above
    # the other's: the finest rung of the tolerance ladder (1e-6 -> 7e-7) moves the errors by
    # about 30 %, so a few percent say nothing about which run is more accurate (two runs of the
    # same method, Hairer's DOP853, at the same tolerance differ by that much from their step
    # sequences alone); an error below RESOLVED times the reference's own (its difference from
    # the same run at a 10 x looser tolerance) counts as zero.
    EQUAL_WITHIN, RESOLVED = 1.10, 10.0
    as_good = lambda a, b: all(  # noqa: E731
        a[k] <= max(EQUAL_WITHIN * b[k], RESOLVED * ref_check[k]) for k in ("rms", "peak")
    )
    print(
        f"  (equal accuracy: speed RMS and peak-tip errors each at most {100 * (EQUAL_WITHIN - 1):.0f} % "
        f"above the other row's, or below {RESOLVED:g} x the reference's own: the tolerance ladder's "
        f"finest step moves them by about 30 %)"
    )
    for h in row1:
        native = sorted((r for r in rows if r[0] in ("1", "1'") and r[2] == h), key=lambda r: r[3])
        for num, want in (("4", 100.0), ("3", 30.0)):
            for other in (r for r in rows if r[0] == num and r[2] == h):
                r1 = next(r for r in rows if r[0] == "1" and r[2] == h)
                match = next((r for r in native if as_good(r[4], other[4])), None)
                ratio = other[3] / r1[3]
                if match is None:
                    verdict = ok(False)
                    how = "no native run here is as accurate"
                elif match is r1:
                    verdict = ok(ratio >= want)
                    how = "at equal or better accuracy"
                else:
                    eq = other[3] / match[3]
                    verdict = ok(eq >= want)
                    how = f"less accurate; {eq:.1f} x at equal accuracy ({match[1].strip()})"
                print(
                    f"  {verdict} step {h:.0e}: row 1 {ratio:6.1f} x faster than {other[1]} "
                    f"(want >= {want:g} x), {how}"
                )
    # Right-hand-side evaluations: the native run that is as accurate as SciPy's DOP853 (the
    # cheapest such among row 1 and its tighter tolerances) against SciPy's count.
    for h in row1:
        other = next(r for r in rows if r[0] == "4" and r[2] == h and r[1].endswith("DOP853"))
        native = [r for r in rows if r[0] in ("1", "1'") and r[2] == h and as_good(r[4], other[4])]
        nfev = int(other[5].split()[0])
        if not native:
            print(f"  {ok(False)} step {h:.0e}: no native run is as accurate as SciPy DOP853")
            continue
        best = min(native, key=lambda r: int(r[5].split()[0]))
        n = int(best[5].split()[0])
        print(
            f"  {ok(n <= nfev)} step {h:.0e}: {n} rhs evaluations in {best[1].strip()} against "
            f"{nfev} of SciPy DOP853 at equal or better accuracy (want at most as many)"
        )
    for r in nat["rows"]:
        outside = 1 - r["rhs_evals"] * rhs_t / r["time"]
        print(f"  {ok(outside < 0.2)} step {r['h']:.0e}: {100 * outside:.1f} % of row 1 outside the rhs (want < 20 %)")
    print(
        f"  {ok(nat['allocations'] == 0)} heap allocations in {nat['alloc_calls']} "
        f"fmi2DoStep + fmi2GetReal calls after init: {nat['allocations']} (also tests/alloc.rs)"
    )
    print(
        f"  {ok(nat['thread_scaling'] >= 1.8)} two threads with independent instances: "
        f"{nat['thread_scaling']:.2f} x the throughput of one (want >= 1.8; this machine's "
        f"control, a pure arithmetic loop: {nat['machine_scaling']:.2f} x)"
    )
    d = nat["do_step_overhead"]
    print(
        f"  {ok(d['over_bare_step'] < 1e-6)} step 1e-4: fmi2DoStep {1e9 * d['do_step']:.0f} ns = "
        f"Simulation::advance_to in process {1e9 * d['bare_step']:.0f} ns + "
        f"{1e9 * d['over_bare_step']:.0f} ns of C ABI and instance (want < 1000)"
    )


if __name__ == "__main__":
    main()
