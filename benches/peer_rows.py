"""The compiled peers' rows of the side-by-side table (issue 33), for benches/compare.py: the
model's own right-hand side under ode_solvers, diffsol and CVODE, and C fmusim on the FMU's
model exchange interface with CVODE, each timed next to row 1 in one process by the peers'
bench (benches/peers, `rp-peers`).

`rp-peers --json` ran every peer once at every step and tolerance (counters, series files of
little-endian (speed, tip) pairs); each of compare.py's passes runs `rp-peers --round`, whose
times (CPU time, the least of several runs) pair every peer with row 1 measured in the same
process at the same moment.

Equal accuracy (compare.py's rule): a peer is compared at the loosest rung of the tolerance
ladder that is as accurate as row 1 at tolerance 1e-6 in speed RMS and peak tip; a peer no rung
of which is that accurate is shown at its best (its tightest rung) against the loosest rung of
row 1 that is as accurate as that.
"""

import json
import os
import subprocess

import numpy as np

TOL = 1e-6
# The peers' table rows: "8" the in-process peers, "8'" those timed in the full run only, "9"
# C fmusim.
ROW, ROW_FULL, ROW_FMUSIM = "8", "8'", "9"
FMUSIM_NAME = "C fmusim ME + CVODE (BDF)"


def load(path):
    """The full run's JSON with each run's series read."""
    with open(path) as f:
        p = json.load(f)
    for r in p["runs"] + p["fmusim"].get("runs", []):
        s = np.fromfile(r["series"], dtype="<f8").reshape(-1, 2)
        r["speed"], r["w_tip"] = s[:, 0], s[:, 1]
    return p


def run_round(binary, fmu_dir, path):
    """One timing pass of rp-peers: {(name, h, tol): seconds}, rhs and jvp latencies."""
    env = dict(os.environ, RP_FMU_DIR=fmu_dir)
    subprocess.run([binary, "--round", path], check=True, env=env, stdout=subprocess.DEVNULL)
    with open(path) as f:
        r = json.load(f)
    return {(n, h, tol): t for n, h, tol, t in r["times"]}, r["rhs_time"], r["jvp_time"]


class Peers:
    """The peers' static data (counters, errors, matched rungs) and their per-pass figures."""

    def __init__(self, data, errors, ref, as_good, fmu_errors, steps):
        """`errors(ref, h, speed, tip)` and `as_good(a, b)` are compare.py's; `fmu_errors[h][tol]`
        row 1's errors on the tolerance ladder."""
        self.data = data
        self.steps = steps
        self.runs = {}  # (name, h, tol) -> run with its errors
        for r in data["runs"]:
            r["errors"] = errors(ref, r["h"], r["speed"], r["w_tip"])
            self.runs[(r["peer"], r["h"], r["tol"])] = r
        self.names = list(dict.fromkeys(r["peer"] for r in data["runs"]))
        self.ladder = sorted({r["tol"] for r in data["runs"]}, reverse=True)
        self.fmusim = data["fmusim"]
        for r in self.fmusim.get("runs", []):
            r["errors"] = errors(ref, r["h"], r["speed"], r["w_tip"])
        self.fmu_errors = fmu_errors
        # The matched rungs: (peer's tolerance, row 1's tolerance, how) per (name, h).
        self.match = {}
        for name in self.names:
            for h in steps:
                row1 = fmu_errors[h][TOL]
                good = [t for t in self.ladder if as_good(self.runs[(name, h, t)]["errors"], row1)]
                if good:
                    self.match[(name, h)] = (max(good), TOL, "as accurate as row 1")
                    continue
                best = min(self.ladder)
                mine = self.runs[(name, h, best)]["errors"]
                fmu = [t for t in self.ladder if as_good(fmu_errors[h][t], mine)]
                ftol = max(fmu) if fmu else best
                how = "at its best" + ("" if fmu else " (no row 1 rung as accurate)")
                self.match[(name, h)] = (best, ftol, how)

    def timed(self, times):
        """The peers the rounds time (the others are in the full run only)."""
        return [n for n in self.names if any(k[0] == n for k in times)]

    def figures(self, times, rhs_time, jvp_time, rhs_evals, fig):
        """One pass's figures into `fig`."""
        for h in self.steps:
            row1 = times[("row 1", h, TOL)]
            fig[("time", "P1", h)] = row1
            fig[("inside", h, "row 1")] = rhs_evals[h] * rhs_time / row1
            for name in self.timed(times):
                t = times[(name, h, TOL)]
                r = self.runs[(name, h, TOL)]
                fig[("time", ROW, h, name)] = t
                fig[("ratio", ROW, h, name)] = t / row1
                fig[("inside", h, name)] = (r["rhs"] * rhs_time + r["jvp"] * jvp_time) / t
                ptol, ftol, _ = self.match[(name, h)]
                if ptol != TOL:
                    label = at_tol(name, ptol)
                    fig[("time", ROW, h, label)] = times[(name, h, ptol)]
                    fig[("ratio", ROW, h, label)] = times[(name, h, ptol)] / row1
                fig[("peer", h, name)] = times[(name, h, ptol)] / times[("row 1", h, ftol)]
                fig[("peer row 1", h, name)] = times[("row 1", h, ftol)]
            if ("fmusim", h, TOL) in times:
                t = times[("fmusim", h, TOL)]
                fig[("time", ROW_FMUSIM, h, FMUSIM_NAME)] = t
                fig[("ratio", ROW_FMUSIM, h, FMUSIM_NAME)] = t / row1
        for r in self.data["runs"]:
            if r["tol"] == TOL and r["peer"] not in self.timed(times):
                # Timed once in the full run, against row 1 there.
                fig[("ratio", ROW_FULL, r["h"], r["peer"])] = r["time"] / r["row1"]
        fig[("peer rhs",)] = rhs_time
        fig[("peer jvp",)] = jvp_time

    def rows(self, med):
        """The table's rows: (number, name, h, seconds, errors, note, key)."""
        out = []
        timed = [n for n in self.names if ("time", ROW, self.steps[0], n) in med]
        for name in timed:
            for h in self.steps:
                r = self.runs[(name, h, TOL)]
                share = med[("inside", h, name)]
                out.append((ROW, name, h, med[("time", ROW, h, name)], r["errors"],
                            f"{counts(r)}; {100 * share:.0f} % in the rhs", (ROW, h, name)))
                ptol, _, how = self.match[(name, h)]
                if ptol != TOL:
                    label = at_tol(name, ptol)
                    rp = self.runs[(name, h, ptol)]
                    out.append((ROW, label, h, med[("time", ROW, h, label)], rp["errors"],
                                f"{counts(rp)}; {how}", (ROW, h, label)))
        for name in (n for n in self.names if n not in timed):
            for h in self.steps:
                r = self.runs[(name, h, TOL)]
                scale = med[("time", "P1", h)] / r["row1"]
                out.append((ROW_FULL, name, h, r["time"] * scale, r["errors"],
                            f"{counts(r)}; timed once in the full run", (ROW_FULL, h, name)))
        for r in self.fmusim.get("runs", []):
            key = ("time", ROW_FMUSIM, r["h"], FMUSIM_NAME)
            if key in med:
                out.append((ROW_FMUSIM, FMUSIM_NAME, r["h"], med[key], r["errors"],
                            f"{1e3 * self.fmusim['fixed']:.0f} ms of it at stop time 0 (unzip, "
                            "schema check, instantiate, CSV)", (ROW_FMUSIM, r["h"], FMUSIM_NAME)))
        return out

    def notes(self, med):
        """Lines under the table."""
        lines = [
            f"rows 8-9: in the peers' process (benches/peers), times in CPU time (the thread's; "
            f"fmusim's process's), each ratio to row 1 measured there in the same pass, the least of "
            f"3-25 runs; one rhs there {1e9 * med[('peer rhs',)]:.1f} ns, one Jacobian-vector "
            f"product (the rhs in dual numbers) {1e9 * med[('peer jvp',)]:.1f} ns; the peers "
            f"integrate the {self.data['active_states']} states the FMU's integrator moves; 8': "
            f"timed once in the full run, scaled by row 1's time there"
        ]
        shares = []
        for name in ["row 1"] + self.names:
            if ("inside", self.steps[0], name) in med:
                v = " / ".join(f"{100 * med[('inside', h, name)]:.0f}" for h in self.steps)
                shares.append(f"{name} {v}")
        steps = " / ".join(f"{h:.0e}" for h in self.steps)
        lines.append(f"share of the time in the rhs at {steps} s, in %: " + "; ".join(shares))
        if "skipped" in self.fmusim:
            lines.append(f"row 9 ({FMUSIM_NAME}) skipped: {self.fmusim['skipped']}")
        else:
            lines.append(f"row 9: {self.fmusim['bin']} ({self.fmusim['version']}), one process a run")
        return lines

    def targets(self, med, spread, ok, rhs_evals):
        """The peers' target lines and the rhs counts at equal accuracy."""
        lines = []
        want = {1e-3: 1.0, 1e-4: 1.0, 1e-5: 1 / 1.5}
        for h in self.steps:
            names = [n for n in self.names if ("peer", h, n) in med]
            if not names:
                continue
            fastest = min(names, key=lambda n: med[("peer", h, n)])
            r = med[("peer", h, fastest)]
            lo, hi = spread[("peer", h, fastest)]
            lines.append(
                f"  {ok(r >= want[h])} step {h:.0e}: the fastest peer at equal accuracy, {fastest} "
                f"({self.rungs(fastest, h)}), takes {r:.2f} x [{lo:.2f}-{hi:.2f}] row 1's time "
                f"(want >= {want[h]:.2f})"
            )
            others = ", ".join(
                f"{n} {med[('peer', h, n)]:.2f} x ({self.rungs(n, h)})" for n in names if n != fastest
            )
            lines.append(f"         the others: {others}")
        lines.append("  rhs evaluations at equal accuracy, row 1's / the peer's (at the rungs above):")
        lines.append("    " + f"{'':<20}" + "".join(f"{h:>26.0e}" for h in self.steps))
        for n in self.names:
            cells = []
            for h in self.steps:
                ptol, ftol, _ = self.match[(n, h)]
                r = self.runs[(n, h, ptol)]
                mine = rhs_evals[h] if ftol == TOL else self.fmu_rhs[h][ftol]
                theirs = f"{r['rhs']}" + (f"+{r['jvp']}jvp" if r["jvp"] else "")
                cells.append(f"{mine} / {theirs}")
            lines.append("    " + f"{n:<20}" + "".join(f"{c:>26}" for c in cells))
        return lines

    def rungs(self, name, h):
        """The matched tolerances in words."""
        ptol, ftol, how = self.match[(name, h)]
        s = f"{ptol:g}" + (f" against row 1's {ftol:g}" if ftol != TOL else "")
        return s + (", at its best" if how.startswith("at its best") else "")


def at_tol(name, tol):
    return f"  {name} at tolerance {tol:g}"


def counts(r):
    """A run's counters in words."""
    s = f"{r['rhs']} rhs"
    if r["rhs_for_jacobian"]:
        s += f" ({r['rhs_for_jacobian']} for Jacobians)"
    if r["jvp"]:
        s += f" + {r['jvp']} jvp"
    return s + f", {r['steps']}+{r['rejected']} steps"
