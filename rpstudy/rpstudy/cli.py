"""``python -m rpstudy``: `sweep` (any study), `claim` (the README's start-angle study),
`bench` (samples per second), `control design` (the vibration controller).

    python -m rpstudy sweep --fmu FMU [--grid NAME=V1,V2,...]... [--vary NAME=uniform:LO:HI]...
        [--samples N] [--seed S] [--output VAR]... [--stop T] [--step H]
        [--set NAME=VALUE]... --scheduler ADDRESS|local:N --out FILE.csv|FILE.parquet [--resume]
    python -m rpstudy sweep --fmu FMU --design FILE.csv ...   (the samples of a table)
    python -m rpstudy control design --fmu RPSystem.fmu [--kind lqg|ppf] --out FILE.json
    python -m rpstudy control montecarlo --plant RPSystem.fmu --controller RPController.fmu
        [--samples N] [--seed S] [--scheduler ADDRESS|local:N] --out FILE.json [--csv FILE.csv]

Exit status 0 when the table is written (failed samples are rows with their status), 2 on bad
input (nothing written), 1 on anything else.
"""

from __future__ import annotations

import argparse
import os
import sys

from rpstudy.design import StudyError, check_names, parse_grid, parse_set, parse_vary, read_design, samples, workers_of


def _add_cluster(p: argparse.ArgumentParser, default: str | None) -> None:
    p.add_argument("--scheduler", required=default is None, default=default, metavar="ADDRESS|local:N",
                   help="a running scheduler (tcp://host:port) or local:N for a LocalCluster of N worker processes")
    p.add_argument("--connect-timeout", type=float, default=10.0, metavar="S",
                   help="seconds to wait for the scheduler (default 10)")
    p.add_argument("--batch", type=int, default=None, metavar="K",
                   help="samples per Dask task (default: equal tasks of at most 64, at least 4 per worker, a multiple of the workers)")


def parser() -> argparse.ArgumentParser:
    top = argparse.ArgumentParser(prog="python -m rpstudy", description=__doc__.split("\n\n")[0])
    sub = top.add_subparsers(dest="command", required=True)

    s = sub.add_parser("sweep", help="run a grid and/or Monte Carlo study of an FMU on Dask")
    s.add_argument("--fmu", required=True, help="the .fmu file (co-simulation)")
    s.add_argument("--grid", action="append", default=[], metavar="NAME=V1,V2,...", help="a grid axis (repeatable; Cartesian product)")
    s.add_argument("--vary", action="append", default=[], metavar="NAME=DIST", help="NAME=uniform:LO:HI or NAME=normal:MEAN:SD (repeatable)")
    s.add_argument("--design", default=None, metavar="FILE.csv",
                   help="the samples as a table, one row each, a column per parameter (a result table of fmu-build sweep or rpstudy will do); instead of --grid/--vary")
    s.add_argument("--samples", type=int, default=100, help="Monte Carlo draws, each run at every grid point (default 100)")
    s.add_argument("--seed", type=int, default=1, help="seed of the draws (default 1)")
    s.add_argument("--output", action="append", default=[], metavar="VAR", help="output to reduce to peak and final value (repeatable; default: every output)")
    s.add_argument("--stop", type=float, default=None, help="stop time [s] (default: the FMU's DefaultExperiment, else 1)")
    s.add_argument("--step", type=float, default=None, help="communication step [s] (default: the FMU's DefaultExperiment, else 1e-3)")
    s.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="a start value of every sample (repeatable)")
    s.add_argument("--out", required=True, metavar="FILE.csv|FILE.parquet", help="the table to write (Parquet when the name ends in .parquet)")
    s.add_argument("--resume", action="store_true", help="keep the rows already written to FILE(.partial), run the rest")
    _add_cluster(s, None)

    c = sub.add_parser("claim", help="direct against ideal start over every start angle at 30/40/50 Hz")
    c.add_argument("--fmu", required=True, help="RPSystem.fmu")
    c.add_argument("--samples", type=int, default=1000, help="samples per frequency and case (default 1000)")
    c.add_argument("--seed", type=int, default=2026)
    c.add_argument("--step", type=float, default=1e-3, help="communication step [s] (default 1e-3; the command checks it against 1e-4)")
    c.add_argument("--out", default="docs/figures/claim", metavar="DIR", help="folder of the tables, figures and summary.md")
    c.add_argument("--resume", action="store_true")
    _add_cluster(c, "local:2")

    k = sub.add_parser("control", help="active vibration control: the controller's design (python-control)")
    ksub = k.add_subparsers(dest="action", required=True)
    kd = ksub.add_parser("design", help="design the controller on fmu-build linearize's model and write its file")
    kd.add_argument("--fmu", required=True, help="RPSystem.fmu (fmu-build linearize reads its model)")
    kd.add_argument("--fmu-build", default="target/release/fmu-build", help="the fmu-build binary (default target/release/fmu-build)")
    kd.add_argument("--kind", choices=("lqg", "ppf"), default="lqg", help="LQG (default) or PPF on the strain")
    kd.add_argument("--ts", type=float, default=1e-3, help="the controller's sample time [s] (default 1e-3)")
    kd.add_argument("--no-robustness", action="store_true", help="skip the scans over payload and stiffness")
    kd.add_argument("--out", required=True, metavar="FILE.json", help="the controller file to write")
    km = ksub.add_parser("montecarlo", help="the closed loop over payload, arm E and screw K on Dask")
    km.add_argument("--plant", required=True, help="RPSystem.fmu (FMI 2.0)")
    km.add_argument("--controller", required=True, help="RPController.fmu (FMI 2.0)")
    km.add_argument("--samples", type=int, default=500, help="Monte Carlo draws (default 500)")
    km.add_argument("--seed", type=int, default=30, help="seed of the draws (default 30)")
    km.add_argument("--out", required=True, metavar="FILE.json", help="the summary to write")
    km.add_argument("--csv", default=None, metavar="FILE.csv", help="every sample's row")
    _add_cluster(km, "local:2")

    b = sub.add_parser("bench", help="samples per second: serial FMPy, fmu-build sweep, Dask with 1 and 2 workers")
    b.add_argument("--fmu", required=True, help="RPSystem.fmu")
    b.add_argument("--fmu-build", default="target/release/fmu-build", help="the fmu-build binary")
    b.add_argument("--samples", type=int, default=600, help="samples of the main table (default 600: the fixed costs are a few %% of it); the steady state is also timed on a quarter of them")
    b.add_argument("--step", type=float, default=1e-3)
    b.add_argument("--repeat", type=int, default=3, help="timed runs per row; the fastest counts")
    return top


def _sweep(a: argparse.Namespace) -> int:
    from fmpy import read_model_description

    if not os.path.isfile(a.fmu):
        raise StudyError(f"no FMU at {a.fmu}")
    try:
        md = read_model_description(a.fmu)
    except Exception as e:
        raise StudyError(f"{a.fmu} is not a readable FMU: {e}") from None
    grid = [parse_grid(g) for g in a.grid]
    vary = [parse_vary(v) for v in a.vary]
    fixed = [parse_set(s) for s in a.set]
    if a.design is not None:
        if grid or vary:
            raise StudyError("--design gives the samples: no --grid or --vary with it")
        names, points = read_design(a.design)
    else:
        names, points = samples(grid, vary, a.samples, a.seed)
    fixed = [(n, v) for n, v in fixed if n not in names]
    # By default every output a sweep can record: the Booleans (slider.stuck) change at events only.
    outputs = a.output or [v.name for v in md.modelVariables if v.causality == "output" and v.type != "Boolean"]
    check_names(md, names + [n for n, _ in fixed], outputs)
    d = md.defaultExperiment
    stop = a.stop if a.stop is not None else (float(d.stopTime) if d and d.stopTime else 1.0)
    step = a.step if a.step is not None else (float(d.stepSize) if d and d.stepSize else 1e-3)
    if not (stop > 0 and step > 0):
        raise StudyError("--stop and --step must be > 0")
    workers_of(a.scheduler)  # a bad local:N is bad input, before anything starts
    # Dask is imported only now: bad input is answered without its import time.
    from rpstudy.cluster import connect
    from rpstudy.runner import Config
    from rpstudy.study import run_study

    out_dir = os.path.dirname(os.path.abspath(a.out))
    if not os.path.isdir(out_dir):
        raise StudyError(f"the folder of --out does not exist: {out_dir}")
    if a.out.lower().endswith(".parquet"):
        try:
            import pyarrow.parquet  # noqa: F401 - known to be there before the first sample runs
        except ImportError as e:
            raise StudyError(f"--out {a.out} needs pyarrow (pip install ./rpstudy): {e}") from None
    config = Config(outputs=tuple(outputs), stop=stop, step=step, fixed=tuple(fixed))
    client, cluster = connect(a.scheduler, a.connect_timeout)
    try:
        o = run_study(client, a.fmu, names, points, config, a.out, resume=a.resume, batch=a.batch)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    failed = sum(r["status"] != "OK" for r in o.rows)
    print(f"wrote {a.out}: {len(o.rows)} samples ({o.ran} run, {o.skipped} resumed, {failed} failed) in {o.seconds:.1f} s")
    return 0


def main(argv: list[str] | None = None) -> int:
    a = parser().parse_args(argv)
    try:
        if a.command == "sweep":
            return _sweep(a)
        if a.command == "control":
            from rpstudy.control import DesignError, main as control

            try:
                if a.action == "montecarlo":
                    from rpstudy.closedloop import main as montecarlo

                    if a.batch is None:
                        a.batch = 4
                    return montecarlo(a)
                return control(a)
            except DesignError as e:
                print(f"error: {e}", file=sys.stderr)
                return 2
        if a.command == "claim":
            from rpstudy.claim import main as claim

            return claim(a)
        from rpstudy.bench import main as bench

        return bench(a)
    except StudyError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
