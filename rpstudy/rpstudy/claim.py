"""The study's claim over every start angle: does the direct start ring more than the ideal
start (the base at full speed from t = 0)?

At 30, 40 and 50 Hz, RPSystem for 1 s:
- default parameters, `motor.theta0` uniform over one electrical period [0, 2 pi / p): N direct
  starts against the one ideal start (which does not depend on theta0; checked here);
- the estimated parameters also uniform over their stated ranges (`screw.K` 60-95 N m/rad,
  `slider.R_f` 5-50 N s/m, `arm.zeta` 0.005-0.02, `slider.m` 1-3 kg): N direct starts, each
  paired with an ideal start of its own parameters (a grid over `supply.mode` crossed with the
  draws, so sample k of both modes has the same values).

Writes, into the output folder, one CSV per frequency and case, a figure per frequency
(`claim_<f>Hz.svg`) and `summary.md`; the communication step is checked against 1e-4 s on a
few samples first.

    python -m rpstudy claim --fmu target/fmus/RPSystem.fmu [--scheduler tcp://host:port]
"""

from __future__ import annotations

import math
import os

import numpy as np

from rpstudy.design import StudyError, Vary, samples
from rpstudy.runner import Config
from rpstudy.study import peaks_of, run_study

FREQUENCIES = (30.0, 40.0, 50.0)
DIRECT, IDEAL = 1, 3  # supply.mode
TIP = "arm.w_tip"
STOP = 1.0
# The estimated parameters and their stated ranges (README, parameter table).
RANGES = (("screw.K", 60.0, 95.0), ("slider.R_f", 5.0, 50.0), ("arm.zeta", 0.005, 0.02), ("slider.m", 1.0, 3.0))
# Samples of the step check and the tolerated peak difference between 1e-3 and 1e-4 s.
STEP_CHECK_SAMPLES = 12
STEP_CHECK_LIMIT = 0.005


def _pole_pairs(fmu: str) -> int:
    from fmpy import read_model_description

    md = read_model_description(fmu)
    v = next((v for v in md.modelVariables if v.name == "motor.p"), None)
    if v is None or v.start is None:
        raise StudyError(f"{fmu} has no motor.p: the claim needs RPSystem.fmu")
    return int(float(v.start))


def _stats(x: np.ndarray) -> dict[str, float]:
    return {
        "mean": float(np.mean(x)),
        "q05": float(np.quantile(x, 0.05)),
        "q95": float(np.quantile(x, 0.95)),
        "min": float(np.min(x)),
        "max": float(np.max(x)),
    }


def _peaks(rows, what: str) -> np.ndarray:
    x = np.array(peaks_of(rows, f"peak:{TIP}"))
    bad = int(np.sum(~np.isfinite(x)))
    if bad:
        raise StudyError(f"{what}: {bad} samples failed; see their status in the table")
    return x


def _study(client, fmu, out, grid, vary, n, seed, step, resume):
    names, points = samples(grid, vary, n, seed)
    config = Config(outputs=(TIP,), stop=STOP, step=step)
    return run_study(client, fmu, names, points, config, out, resume=resume).rows


def step_check(client, fmu: str, period: float, folder: str, seed: int) -> list[tuple[float, float, float]]:
    """(f, max relative peak difference of 1e-3 against 1e-4 s, the same for the ideal start)."""
    theta = [Vary("motor.theta0", "uniform", 0.0, period)]
    out = []
    for f in FREQUENCIES:
        grid = [("supply.f", [f]), ("supply.mode", [DIRECT, IDEAL])]
        by_step = []
        for h in (1e-3, 1e-4):
            path = os.path.join(folder, f"step_check_{int(f)}Hz_{h:g}.csv")
            rows = _study(client, fmu, path, grid, theta, STEP_CHECK_SAMPLES, seed + 1, h, False)
            by_step.append(_peaks(rows, "step check"))
            os.remove(path)
        rel = np.abs(by_step[0] / by_step[1] - 1.0)
        n = STEP_CHECK_SAMPLES
        out.append((f, float(np.max(rel[:n])), float(np.max(rel[n:]))))
    return out


def main(a) -> int:
    from rpstudy.cluster import connect

    if not os.path.isfile(a.fmu):
        raise StudyError(f"no FMU at {a.fmu}")
    if a.samples < 10:
        raise StudyError("--samples must be at least 10 for quantiles")
    p = _pole_pairs(a.fmu)
    period = 2.0 * math.pi / p
    os.makedirs(a.out, exist_ok=True)
    client, cluster = connect(a.scheduler, a.connect_timeout)
    try:
        checks = step_check(client, a.fmu, period, a.out, a.seed)
        theta = [Vary("motor.theta0", "uniform", 0.0, period)]
        varied = theta + [Vary(n, "uniform", lo, hi) for n, lo, hi in RANGES]
        results = []
        for f in FREQUENCIES:
            tag = f"{int(f)}Hz"
            ideal = _study(client, a.fmu, os.path.join(a.out, f"claim_{tag}_ideal.csv"),
                           [("supply.f", [f]), ("supply.mode", [IDEAL]), ("motor.theta0", [0.0, period / 3, 2 * period / 3])],
                           [], 0, a.seed, a.step, a.resume)
            ideal_peaks = _peaks(ideal, "ideal start")
            direct = _peaks(_study(client, a.fmu, os.path.join(a.out, f"claim_{tag}_default.csv"),
                                   [("supply.f", [f]), ("supply.mode", [DIRECT])], theta, a.samples, a.seed, a.step, a.resume),
                            "default parameters")
            pair = _peaks(_study(client, a.fmu, os.path.join(a.out, f"claim_{tag}_varied.csv"),
                                 [("supply.f", [f]), ("supply.mode", [DIRECT, IDEAL])], varied, a.samples, a.seed, a.step, a.resume),
                          "varied parameters")
            vd, vi = pair[: a.samples], pair[a.samples:]
            results.append({
                "f": f,
                "ideal": float(ideal_peaks[0]),
                "ideal_spread": float(np.max(ideal_peaks) - np.min(ideal_peaks)),
                "direct": direct,
                "above": float(np.mean(direct > ideal_peaks[0])),
                "d": _stats(direct),
                "vd": vd,
                "vi": vi,
                "ratio": vd / vi,
                "v_above": float(np.mean(vd > vi)),
                "vds": _stats(vd),
                "vis": _stats(vi),
                "rs": _stats(vd / vi),
            })
            _figure(results[-1], a.out, a.samples)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    text = summary(results, checks, a)
    with open(os.path.join(a.out, "summary.md"), "w") as fh:
        fh.write(text)
    print(text)
    return 0


def summary(results, checks, a) -> str:
    mm = 1e3
    lines = [
        f"# Direct against ideal start over every start angle ({a.samples} samples per frequency and case, seed {a.seed})",
        "",
        f"RPSystem, 1 s, communication step {a.step:g} s, tolerance of the FMU's DefaultExperiment; peak |arm.w_tip| in mm.",
        "",
        "Default parameters, `motor.theta0` uniform over one electrical period:",
        "",
        "| supply | ideal start | direct: mean | 5 % | 95 % | min | max | direct > ideal |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for r in results:
        d = r["d"]
        lines.append(f"| {r['f']:.0f} Hz | {r['ideal'] * mm:.3f} | {d['mean'] * mm:.3f} | {d['q05'] * mm:.3f} | {d['q95'] * mm:.3f} | "
                     f"{d['min'] * mm:.3f} | {d['max'] * mm:.3f} | {100 * r['above']:.1f} % |")
    lines += [
        "",
        "Also `screw.K` 60-95, `slider.R_f` 5-50, `arm.zeta` 0.005-0.02, `slider.m` 1-3 uniform; each direct start against the ideal start of its own parameters:",
        "",
        "| supply | direct: mean | 5 % | 95 % | ideal: mean | 5 % | 95 % | direct / ideal: mean | 5 % | 95 % | direct > ideal |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in results:
        vd, vi, q = r["vds"], r["vis"], r["rs"]
        lines.append(f"| {r['f']:.0f} Hz | {vd['mean'] * mm:.3f} | {vd['q05'] * mm:.3f} | {vd['q95'] * mm:.3f} | "
                     f"{vi['mean'] * mm:.3f} | {vi['q05'] * mm:.3f} | {vi['q95'] * mm:.3f} | "
                     f"{q['mean']:.3f} | {q['q05']:.3f} | {q['q95']:.3f} | {100 * r['v_above']:.1f} % |")
    lines += ["", "Checks:", ""]
    for r in results:
        lines.append(f"- {r['f']:.0f} Hz: the ideal start at three start angles differs by {r['ideal_spread']:.1e} m (it does not depend on theta0)")
    for f, rd, ri in checks:
        ok = "within" if max(rd, ri) <= STEP_CHECK_LIMIT else "NOT within"
        lines.append(f"- {f:.0f} Hz: step 1e-3 against 1e-4 s on {STEP_CHECK_SAMPLES} angles: peak differs by at most "
                     f"{100 * rd:.3f} % (direct), {100 * ri:.3f} % (ideal): {ok} {100 * STEP_CHECK_LIMIT:.1f} %")
    lines.append("")
    return "\n".join(lines)


def _figure(r, folder: str, n: int) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.rcParams["svg.hashsalt"] = "rpstudy"  # reproducible SVG ids
    mm = 1e3
    fig, ax = plt.subplots(1, 3, figsize=(13, 3.8))
    ax[0].hist(r["direct"] * mm, bins=40, color="#1f77b4")
    ax[0].axvline(r["ideal"] * mm, color="#d62728", lw=2, label=f"ideal start {r['ideal'] * mm:.3f} mm")
    ax[0].set_title(f"default parameters: direct > ideal in {100 * r['above']:.1f} %")
    ax[0].set_xlabel("peak |tip deflection| [mm]")
    ax[0].set_ylabel(f"samples (of {n})")
    ax[0].legend(fontsize=8)
    bins = np.linspace(min(r["vd"].min(), r["vi"].min()) * mm, max(r["vd"].max(), r["vi"].max()) * mm, 41)
    ax[1].hist(r["vd"] * mm, bins=bins, color="#1f77b4", alpha=0.7, label="direct start")
    ax[1].hist(r["vi"] * mm, bins=bins, histtype="step", color="#d62728", lw=1.5, label="ideal start, same parameters")
    ax[1].set_title("parameters varied too")
    ax[1].set_xlabel("peak |tip deflection| [mm]")
    ax[1].legend(fontsize=8)
    ax[2].hist(r["ratio"], bins=40, color="#2ca02c")
    ax[2].axvline(1.0, color="#d62728", lw=2, label="direct = ideal")
    ax[2].set_title(f"varied: direct > its ideal in {100 * r['v_above']:.1f} %")
    ax[2].set_xlabel("direct / ideal peak")
    ax[2].legend(fontsize=8)
    fig.suptitle(f"RPSystem, {r['f']:.0f} Hz supply: start-up transient over every start angle")
    fig.tight_layout()
    fig.savefig(os.path.join(folder, f"claim_{int(r['f'])}Hz.svg"), metadata={"Date": None})
    plt.close(fig)
