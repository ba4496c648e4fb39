"""Side-by-side benchmark table: the native loop over the FMU's C ABI (from benches/native.rs),
FMPy co-simulation, FMPy model exchange with CVODE, and SciPy's solve_ivp on a Python port of
the equations (benches/rp_model.py). Run through `bash benches/run.sh`, which builds the FMUs,
runs the native side and then this script:

    python benches/compare.py --native target/bench/native.json --fmu target/bench/fmus/RPSystem.fmu

Every row's accuracy is measured against the reference run in native.json (the native FMU at
tolerance 1e-12 and step 1e-4), on the row's own output grid: the RMS error of motor.speed over
the run relative to the RMS speed, the error of the final speed, and the error of the peak
|arm.w_tip| over the grid.

Times are interleaved: a run is `--rounds` passes, each pass one quick native round (the bench
binary's `--round`: row 1, row 1", one rhs evaluation, one thread against two, the machine's
control, the ripple sources' cost, RPRobot beside RPSystem) followed at once by one run of every
Python row, so that each ratio pairs two measurements made at the same moment; a figure is the
median of its per-pass values, with their spread. Runs repeat until two in a row agree within `--agree` on
every figure (at most `--max-runs`); a figure that never settles is named with its values run by run.
"""

import argparse
import json
import math
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np
import scipy
from scipy.integrate import solve_ivp

import fmpy
from fmpy import extract, read_model_description, simulate_fmu

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import peer_rows  # noqa: E402
from rp_model import RPSystem  # noqa: E402

STOP = 1.0
TOL = 1e-6
# The figures whose steadiness decides when the runs stop: every ratio the table and the
# targets read (times alone move with the machine's clock and load).
STEADY = ("ratio", "outside", "threads", "ripple", "robot", "peer", "inside", "switches")
F = 50.0
OUTPUTS = ["motor.speed", "arm.w_tip"]


def timed(fn):
    """The wall time of one run of fn() and its result."""
    t0 = time.perf_counter()
    result = fn()
    return time.perf_counter() - t0, result


def native_round(binary, fmu_dir, path):
    """One quick native pass (native.rs --round): its timings."""
    env = dict(os.environ, RP_FMU_DIR=fmu_dir)
    subprocess.run([binary, "--round", path], check=True, env=env, stdout=subprocess.DEVNULL)
    with open(path) as f:
        r = json.load(f)
    return {
        "row1": {h: t for h, t in r["row1"]},
        "fmi3": {h: t for h, t in r["fmi3"]},
        "rhs": r["rhs_time"],
        "threads": 2 * r["alone"] / r["pair"],
        "machine": r["machine_scaling"],
        "ripple": r["ripple"],
        "robot": r["robot"],
        "switches": r["switches"],
        "switch_events": r["switch_events"],
    }


def median_spread(values):
    """The median of `values` and their (min, max)."""
    return statistics.median(values), (min(values), max(values))


def figure_name(k):
    """A figure's key in words."""
    if k[0] == "ratio":
        what = f"row {k[1]}" + (f" ({k[3]})" if len(k) > 3 else "")
        return f"{what} at step {k[2]:.0e}: time / row 1"
    if k[0] == "outside":
        return f"step {k[1]:.0e}: share of row 1 outside the rhs"
    if k[0] == "threads":
        return "two threads: throughput / one thread"
    if k[0] == "ripple":
        return f"ripple sources ({k[1]}): time / without"
    if k[0] == "robot":
        return f"RPRobot ({k[1]} start): time / RPSystem"
    if k[0] == "peer":
        return f"step {k[1]:.0e}: {k[2]} at equal accuracy: time / row 1"
    if k[0] == "inside":
        return f"step {k[1]:.0e}: share of {k[2]} in the rhs"
    if k[0] == "switches":
        return f"{k[1]}: time / smooth start"
    return " ".join(str(x) for x in k)


def agree(a, b, within):
    """Whether two runs' figures all agree within the relative `within`."""
    return all(abs(a[k] - b[k]) <= within * max(abs(a[k]), abs(b[k])) for k in a)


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


# Accuracy = speed RMS error and peak-tip error. "As accurate" allows each error EQUAL_WITHIN above
# the other's: the finest rung of the tolerance ladder (1e-6 -> 7e-7) moves the errors by about
# 30 %, so a few percent say nothing about which run is more accurate (two runs of the same method,
# Hairer's DOP853, at the same tolerance differ by that much from their step sequences alone); an
# error below RESOLVED times the reference's own (`ref_check`: its difference from the same run at a
# 10 x looser tolerance) counts as zero.
EQUAL_WITHIN, RESOLVED = 1.10, 10.0


def as_good(a, b, ref_check):
    """Whether errors `a` are as small as errors `b` (see EQUAL_WITHIN)."""
    return all(a[k] <= max(EQUAL_WITHIN * b[k], RESOLVED * ref_check[k]) for k in ("rms", "peak"))


def fmt_err(e):
    return f"{e:8.1e}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--native", required=True, help="JSON written by benches/native.rs")
    ap.add_argument("--native-bin", required=True, help="the bench binary (native.rs), for --round")
    ap.add_argument("--fmu", required=True, help="RPSystem.fmu")
    ap.add_argument("--rounds", type=int, default=5, help="interleaved passes per run (median)")
    ap.add_argument("--agree", type=float, default=0.10, help="relative agreement of two runs")
    ap.add_argument("--max-runs", type=int, default=4, help="runs at most, until two agree")
    ap.add_argument("--peers", help="JSON written by the peers' bench (rp-peers --json): rows 8-9")
    ap.add_argument("--peers-bin", help="the peers' bench binary, for --round")
    ap.add_argument("--no-python", action="store_true",
                    help="leave out the Python rows (2-4): the native and peer rows only")
    args = ap.parse_args()

    with open(args.native) as f:
        nat = json.load(f)
    ref = nat["reference"]
    steps = [r["h"] for r in nat["rows"]]
    rhs_evals = {r["h"]: r["rhs_evals"] for r in nat["rows"]}
    ref_check = errors(ref, ref["h"], nat["reference_looser"]["speed"], nat["reference_looser"]["w_tip"])
    # Row 1's errors and rhs counts on the tolerance ladder, per step.
    fmu_errors, fmu_rhs = {}, {}
    for r in nat["rows"] + nat["tighter"]:
        tol = r.get("tol", TOL)
        fmu_errors.setdefault(r["h"], {})[tol] = errors(ref, r["h"], r["series"]["speed"], r["series"]["w_tip"])
        fmu_rhs.setdefault(r["h"], {})[tol] = r["rhs_evals"]
    peers = None
    if args.peers:
        peers = peer_rows.Peers(peer_rows.load(args.peers), errors, ref,
                                lambda a, b: as_good(a, b, ref_check), fmu_errors, steps)
        peers.fmu_rhs = fmu_rhs

    # The Python rows: (number, name, h) and the function that runs each once.
    tmp = tempfile.mkdtemp(prefix="rp-bench-py-")
    try:
        unzipdir = extract(args.fmu, unzipdir=os.path.join(tmp, "fmu"))
        md = read_model_description(unzipdir, validate=True)
        model = RPSystem(f=F)
        py_rows = []
        for h in steps if not args.no_python else []:
            py_rows.append((("2", "FMU CS, FMPy simulate_fmu", h),
                            lambda h=h: fmpy_run(unzipdir, md, h, "CoSimulation")))
        for h in steps if not args.no_python else []:
            py_rows.append((("3", "FMU ME, FMPy + CVODE (BDF)", h),
                            lambda h=h: fmpy_run(unzipdir, md, h, "ModelExchange")))
        for method in ["RK45", "DOP853", "LSODA"] if not args.no_python else []:
            for h in steps:
                py_rows.append((("4", f"Python port, SciPy solve_ivp {method}", h),
                                lambda h=h, m=method: scipy_run(model, m, h)))

        # Runs of interleaved passes, until two in a row agree.
        round_json = os.path.join(tmp, "round.json")
        results, runs = {}, []
        while True:
            per_pass = {}
            for _ in range(args.rounds):
                nr = native_round(args.native_bin, os.path.dirname(args.fmu), round_json)
                fig = {}
                for h in steps:
                    fig[("time", "1", h)] = nr["row1"][h]
                    fig[("time", '1"', h)] = nr["fmi3"][h]
                    fig[("ratio", '1"', h)] = nr["fmi3"][h] / nr["row1"][h]
                    fig[("outside", h)] = 1 - rhs_evals[h] * nr["rhs"] / nr["row1"][h]
                fig[("rhs",)] = nr["rhs"]
                fig[("threads",)] = nr["threads"]
                fig[("machine",)] = nr["machine"]
                ideal, harmonics, servo, inverter, sampled = nr["ripple"]
                fig[("ripple", "harmonics")] = harmonics / ideal
                fig[("ripple", "inverter")] = inverter / servo
                fig[("ripple", "sampled")] = sampled / servo
                fig[("ripple time", "direct")] = ideal
                fig[("ripple time", "servo")] = servo
                system, robot, both = nr["robot"]
                fig[("robot", "translation")] = robot / system
                fig[("robot", "both axes")] = both / system
                fig[("robot time", "system")] = system
                if peers:
                    times, p_rhs, p_jvp = peer_rows.run_round(
                        args.peers_bin, os.path.dirname(args.fmu), os.path.join(tmp, "peers.json"))
                    peers.figures(times, p_rhs, p_jvp, rhs_evals, fig)
                smooth, friction, stops = nr["switches"]
                fig[("switches", "friction")] = friction / smooth
                fig[("switches", "friction + stop")] = stops / smooth
                fig[("switches time", "smooth")] = smooth
                switch_events = nr["switch_events"]
                for key, run in py_rows:
                    t, res = timed(run)
                    results.setdefault(key, res)
                    fig[("time",) + key[:1] + key[2:] + (key[1],)] = t
                    fig[("ratio",) + key[:1] + key[2:] + (key[1],)] = t / nr["row1"][key[2]]
                for k, v in fig.items():
                    per_pass.setdefault(k, []).append(v)
            runs.append({k: median_spread(v) for k, v in per_pass.items()})
            medians = [{k: m for k, (m, _) in r.items() if k[0] in STEADY} for r in runs]
            if len(runs) >= 2 and agree(medians[-2], medians[-1], args.agree):
                break
            if len(runs) >= args.max_runs:
                break
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    final = runs[-1]
    med = {k: m for k, (m, _) in final.items()}
    spread = {k: s for k, (_, s) in final.items()}
    unsteady = []
    if len(runs) >= 2:
        a, b = medians[-2], medians[-1]
        unsteady = [k for k in b if abs(a[k] - b[k]) > args.agree * max(abs(a[k]), abs(b[k]))]

    rows = []  # (number, name, h, seconds, errors, note, key of its figures or None)
    for r in nat["rows"]:
        e = errors(ref, r["h"], r["series"]["speed"], r["series"]["w_tip"])
        note = f"{r['rhs_evals']} rhs, {r['accepted']}+{r['rejected']} steps"
        rows.append(("1", "FMU CS, native loop over the C ABI", r["h"], med[("time", "1", r["h"])], e, note,
                     ("1", r["h"])))
    for r in nat.get("fmi3", []):
        e = errors(ref, r["h"], r["series"]["speed"], r["series"]["w_tip"])
        rows.append(("1\"", "FMU CS, FMI 3.0 (fmi3DoStep), native", r["h"], med[("time", '1"', r["h"])], e,
                     "same results as row 1", ('1"', r["h"])))
    # The tighter-tolerance and DOPRI5 rows are timed in native.rs's full run against its own row 1.
    full_row1 = {r["h"]: r["time"] for r in nat["rows"]}
    for r in nat["tighter"]:
        e = errors(ref, r["h"], r["series"]["speed"], r["series"]["w_tip"])
        name = f"  the same at tolerance {r['tol']:g}"
        rows.append(("1'", name, r["h"], r["time"] / full_row1[r["h"]] * med[("time", "1", r["h"])], e,
                     f"{r['rhs_evals']} rhs", None))
    for r in nat.get("dopri5", []):
        e = errors(ref, r["h"], r["series"]["speed"], r["series"]["w_tip"])
        note = f"{r['rhs_evals']} rhs, {r['accepted']}+{r['rejected']} steps"
        rows.append(("1d", "  the same with solver.method = dopri5", r["h"],
                     r["time"] / full_row1[r["h"]] * med[("time", "1", r["h"])], e, note, None))
    for (num, name, h), _ in py_rows:
        res = results[(num, name, h)]
        if num == "4":
            sol, speed, w_tip = res
            e, note = errors(ref, h, speed, w_tip), f"{sol.nfev} rhs"
        else:
            e, note = errors(ref, h, res["motor.speed"], res["arm.w_tip"]), ""
        rows.append((num, name, h, med[("time", num, h, name)], e, note, (num, h, name)))
    if peers:
        rows.extend(peers.rows(med))


    # The port reproduces the FMU: the same equations at tolerance 1e-12 against the reference.
    if not args.no_python:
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
        f"{nat['cores']} cores; times and ratios are medians over {args.rounds} interleaved passes "
        f"(each native figure the fastest of 3 in its pass; [min-max] over the passes), the last of "
        f"{len(runs)} runs; load average at the end {' '.join(load)} (above ~0.2 other work shares the cores)."
    )
    if len(runs) < 2:
        print("steadiness: one run only (--max-runs 1)")
    elif not unsteady:
        print(f"steadiness: the last two runs agree within {100 * args.agree:.0f} % on every ratio")
    else:
        print(
            f"steadiness: after {len(runs)} runs these figures still move by more than "
            f"{100 * args.agree:.0f} % from run to run (medians run by run):"
        )
        for k in unsteady:
            vals = " / ".join(f"{r[k][0]:.3g}" for r in runs)
            print(f"    {figure_name(k)}: {vals}")
    print(
        f"Errors against the native FMU at tolerance 1e-12, step {ref['h']:g}, on each row's own output grid: "
        "speed RMS = RMS(speed - ref) / RMS(ref); final = final speed; peak = peak |arm.w_tip|."
    )
    print()
    head = (
        f"{'row':<4}{'what':<40}{'step':>7}{'time [ms]':>12}{'x row 1':>9}{'[min-max]':>14}"
        f"{'speed RMS':>11}{'final':>10}{'peak tip':>10}{'peak [mm]':>11}  notes"
    )
    print(head)
    print("-" * len(head))

    def ratio_of(row):
        """A row's ratio to row 1 (the per-pass median where it was interleaved) and spread."""
        num, _, h, t, _, _, key = row
        if key is None or num == "1":
            return t / row1[h], ""
        k = ("ratio", num, h) + key[2:]
        lo, hi = spread[k]
        return med[k], f"[{lo:.1f}-{hi:.1f}]"

    for row in rows:
        num, name, h, t, e, note, _ = row
        ratio, sp = ratio_of(row)
        print(
            f"{num:<4}{name:<40}{h:>7.0e}{1e3 * t:>12.2f}{ratio:>9.1f}{sp:>14}"
            f"{fmt_err(e['rms']):>11}{fmt_err(e['final']):>10}{fmt_err(e['peak']):>10}"
            f"{e['peak_mm']:>11.4f}  {note}"
        )
    rhs_t = med[("rhs",)]
    for h in steps:
        inside = rhs_evals[h] * rhs_t
        out, (lo, hi) = med[("outside", h)], spread[("outside", h)]
        print(
            f"{'5':<4}{'rhs evaluations in row 1':<40}{h:>7.0e}{1e3 * inside:>12.2f}"
            f"{1 - out:>9.2f}{'':>14}  {rhs_evals[h]} x {1e9 * rhs_t:.1f} ns; "
            f"outside the rhs: {100 * out:.1f} % of row 1 [{100 * lo:.1f}-{100 * hi:.1f}]"
        )
    for name, what, base in (
        ("harmonics", "flux harmonics 3 %/1 % + cogging", "direct"),
        ("inverter", "dead time 2 us + sensor errors", "servo"),
        ("sampled", "servo sampled at 8 kHz", "servo"),
    ):
        k = ("ripple", name)
        lo, hi = spread[k]
        per_s = med[("ripple time", base)] / STOP
        print(
            f"{'6':<4}{what:<40}{1e-4:>7.0e}{1e3 * med[k] * per_s:>12.2f}{med[k]:>9.2f}"
            f"{f'[{lo:.2f}-{hi:.2f}]':>14}  x the {base} run without it ({1e3 * per_s:.2f} ms "
            f"per simulated second, in process)"
        )
    per_s = med[("robot time", "system")] / STOP
    for name, what in (
        ("translation", "RPRobot, translational start"),
        ("both axes", "RPRobot, both axes started"),
    ):
        k = ("robot", name)
        lo, hi = spread[k]
        print(
            f"{'7':<4}{what:<40}{1e-4:>7.0e}{1e3 * med[k] * per_s:>12.2f}{med[k]:>9.2f}"
            f"{f'[{lo:.2f}-{hi:.2f}]':>14}  x RPSystem's direct start ({1e3 * per_s:.2f} ms "
            f"per simulated second, in process)"
        )
    per_s = med[("switches time", "smooth")] / STOP
    for k_ev, (name, what) in enumerate((
        ("friction", "friction F_c 15 N, F_s 25 N"),
        ("friction + stop", "friction + an end stop at 20 mm"),
    ), start=1):
        k = ("switches", name)
        lo, hi = spread[k]
        print(
            f"{'10':<4}{what:<40}{1e-4:>7.0e}{1e3 * med[k] * per_s:>12.2f}{med[k]:>9.2f}"
            f"{f'[{lo:.2f}-{hi:.2f}]':>14}  x the smooth direct start ({1e3 * per_s:.2f} ms per "
            f"simulated second, in process); {switch_events[k_ev]} state events"
        )
    indep = [100 * (1 - rhs_evals[h] * nat["rhs_time_independent"] / row1[h]) for h in steps]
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
    if not args.no_python:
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
        + (" (rows 2-4 left out: --no-python)" if args.no_python else "")
    )
    if peers:
        for line in peers.notes(med):
            print(line)

    # ---- targets --------------------------------------------------------------------------
    print()
    print("targets")
    ok = lambda b: "met   " if b else "MISSED"  # noqa: E731
    # Where row 1 at tolerance 1e-6 is less accurate than the other row, the comparison is with
    # the fastest row-1 run at a tighter tolerance that is as accurate in both (as_good).
    as_good_here = lambda a, b: as_good(a, b, ref_check)  # noqa: E731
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
                match = next((r for r in native if as_good_here(r[4], other[4])), None)
                ratio = ratio_of(other)[0]
                if match is None:
                    verdict = ok(False)
                    how = "no native run here is as accurate"
                elif match is r1:
                    verdict = ok(ratio >= want)
                    how = "at equal or better accuracy"
                else:
                    eq = ratio * r1[3] / match[3]
                    verdict = ok(eq >= want)
                    how = f"less accurate; {eq:.1f} x at equal accuracy ({match[1].strip()})"
                print(
                    f"  {verdict} step {h:.0e}: row 1 {ratio:6.1f} x faster than {other[1]} "
                    f"(want >= {want:g} x), {how}"
                )
    # Right-hand-side evaluations: the native run that is as accurate as SciPy's DOP853 (the
    # cheapest such among row 1 and its tighter tolerances) against SciPy's count.
    for h in row1 if not args.no_python else []:
        other = next(r for r in rows if r[0] == "4" and r[2] == h and r[1].endswith("DOP853"))
        native = [r for r in rows if r[0] in ("1", "1'") and r[2] == h and as_good_here(r[4], other[4])]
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
    for h in steps:
        outside = med[("outside", h)]
        print(f"  {ok(outside < 0.2)} step {h:.0e}: {100 * outside:.1f} % of row 1 outside the rhs (want < 20 %)")
    print(
        f"  {ok(nat['allocations'] == 0)} heap allocations in {nat['alloc_calls']} "
        f"fmi2DoStep + fmi2GetReal calls after init: {nat['allocations']} (also tests/alloc.rs)"
    )
    print(
        f"  {ok(med[('threads',)] >= 1.8)} two threads with independent instances: "
        f"{med[('threads',)]:.2f} x [{spread[('threads',)][0]:.2f}-{spread[('threads',)][1]:.2f}] the "
        f"throughput of one (want >= 1.8; this machine's control, a pure arithmetic loop, in the "
        f"same passes: {med[('machine',)]:.2f} x [{spread[('machine',)][0]:.2f}-{spread[('machine',)][1]:.2f}])"
    )
    d = nat["do_step_overhead"]
    print(
        f"  {ok(d['over_bare_step'] < 1e-6)} step 1e-4: fmi2DoStep {1e9 * d['do_step']:.0f} ns = "
        f"Simulation::advance_to in process {1e9 * d['bare_step']:.0f} ns + "
        f"{1e9 * d['over_bare_step']:.0f} ns of C ABI and instance (want < 1000)"
    )
    if peers:
        for line in peers.targets(med, spread, ok, rhs_evals):
            print(line)


if __name__ == "__main__":
    main()
