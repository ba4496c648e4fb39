"""The points of a study: a Cartesian grid crossed with Monte Carlo draws.

Every sample is fixed before the first run: the draws come from one seeded generator
(numpy's PCG64), sample by sample and parameter by parameter, so a seed names the same samples
whatever the cluster, and more samples extend the list without changing the first ones. The
order is grid-major: the draws of sample k are the same at every grid point (so a grid over
`supply.mode` pairs each direct start with an ideal start of the same parameters).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np


class StudyError(Exception):
    """Bad input: an unknown variable, a bad spec, an unreachable scheduler. Nothing is written."""


@dataclass(frozen=True)
class Vary:
    """A Monte Carlo parameter: `kind` is "uniform" (a, b = LO, HI) or "normal" (a, b = MEAN, SD)."""

    name: str
    kind: str
    a: float
    b: float

    def draw(self, rng: np.random.Generator) -> float:
        if self.kind == "uniform":
            return float(rng.uniform(self.a, self.b))
        return float(rng.normal(self.a, self.b))


def _number(text: str, what: str, spec: str) -> float:
    try:
        x = float(text)
    except ValueError:
        raise StudyError(f'{what} "{text}" in "{spec}" is not a number') from None
    if not math.isfinite(x):
        raise StudyError(f'{what} in "{spec}" must be finite')
    return x


def _name_and_rest(spec: str, expected: str) -> tuple[str, str]:
    name, sep, rest = spec.partition("=")
    if not sep:
        raise StudyError(f'expected {expected}, got "{spec}"')
    name = name.strip()
    if not name:
        raise StudyError(f'no variable name in "{spec}"')
    return name, rest.strip()


def parse_vary(spec: str) -> Vary:
    """`NAME=uniform:LO:HI` (LO < HI) or `NAME=normal:MEAN:SD` (SD > 0)."""
    name, rest = _name_and_rest(spec, "NAME=uniform:LO:HI or NAME=normal:MEAN:SD")
    parts = rest.split(":")
    if len(parts) != 3 or parts[0] not in ("uniform", "normal"):
        raise StudyError(f'unknown distribution in "{spec}": expected uniform:LO:HI or normal:MEAN:SD')
    kind = parts[0]
    if kind == "uniform":
        lo, hi = _number(parts[1], "LO", spec), _number(parts[2], "HI", spec)
        if not lo < hi:
            raise StudyError(f'uniform:LO:HI needs LO < HI, got "{spec}"')
        return Vary(name, kind, lo, hi)
    mean, sd = _number(parts[1], "MEAN", spec), _number(parts[2], "SD", spec)
    if not sd > 0:
        raise StudyError(f'normal:MEAN:SD needs SD > 0, got "{spec}"')
    return Vary(name, kind, mean, sd)


def parse_grid(spec: str) -> tuple[str, list[float]]:
    """`NAME=V1,V2,...` -> (name, values)."""
    name, rest = _name_and_rest(spec, "NAME=V1,V2,...")
    values = [_number(v, "value", spec) for v in rest.split(",")]
    return name, values


def parse_set(spec: str) -> tuple[str, float]:
    """`NAME=VALUE` -> (name, value)."""
    name, rest = _name_and_rest(spec, "NAME=VALUE")
    return name, _number(rest, "VALUE", spec)


def draw(vary: list[Vary], samples: int, seed: int) -> list[list[float]]:
    """`samples` draws of `vary` from `seed`, in sample order."""
    rng = np.random.Generator(np.random.PCG64(seed))
    return [[v.draw(rng) for v in vary] for _ in range(samples)]


def samples(grid: list[tuple[str, list[float]]], vary: list[Vary], n: int, seed: int) -> tuple[list[str], list[dict[str, float]]]:
    """The study's column names (grid, then varied) and its samples, grid-major."""
    names = [g[0] for g in grid] + [v.name for v in vary]
    if not names:
        raise StudyError("nothing to study: give --grid or --vary")
    dup = sorted({n_ for n_ in names if names.count(n_) > 1})
    if dup:
        raise StudyError(f"{', '.join(dup)} given twice: give each parameter once")
    if vary and n < 1:
        raise StudyError("--vary needs --samples N with N >= 1")
    draws = draw(vary, n, seed) if vary else [[]]
    out = []
    for point in itertools.product(*(g[1] for g in grid)):
        for d in draws:
            out.append(dict(zip(names, [*point, *d])))
    return names, out


# Columns of a result table that are no parameters: rpstudy's and fmu-build sweep's.
_RESULT_COLUMNS = ("sample", "status", "message")


def _is_result_column(name: str) -> bool:
    return name in _RESULT_COLUMNS or name.startswith(("peak:", "final:")) or name.endswith((".peak", ".final"))


def read_design(path: str) -> tuple[list[str], list[dict[str, float]]]:
    """The samples of a parameter table: one sample per row, one parameter per column (by
    variable name), in the file's order. A result table of `fmu-build sweep` or of this package
    is one too: its result columns (`sample`, `status`, `message`, `peak:`/`final:` or
    `.peak`/`.final`) are left out. So a study drawn by one tool runs the same points in the
    other (the two draw from different generators: ChaCha8 and PCG64)."""
    import csv

    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            cols = [c for c in (reader.fieldnames or []) if not _is_result_column(c)]
            raw = list(reader)
    except OSError as e:
        raise StudyError(f"cannot read the design {path}: {e}") from None
    if not cols:
        raise StudyError(f"the design {path} has no parameter column")
    if not raw:
        raise StudyError(f"the design {path} has no rows")
    points = []
    for k, row in enumerate(raw):
        point = {}
        for c in cols:
            point[c] = _number(row[c] or "", f"row {k + 1}, {c}:", path)
        points.append(point)
    return cols, points


def check_names(model_description, settable: list[str], outputs: list[str]) -> None:
    """Every settable name must be a parameter or input of the model, every output a variable."""
    variables = {v.name: v for v in model_description.modelVariables}
    for name in settable:
        v = variables.get(name)
        if v is None:
            raise StudyError(f'no variable "{name}" in {model_description.modelName}')
        if v.causality not in ("parameter", "input"):
            raise StudyError(f"cannot set {name}: it is a {v.causality} variable (only parameters and inputs take a start value)")
        if v.type not in ("Real", "Integer", "Enumeration", "Boolean"):
            raise StudyError(f"cannot set {name}: a {v.type} variable")
    for name in outputs:
        v = variables.get(name)
        if v is None:
            raise StudyError(f'no variable "{name}" in {model_description.modelName}')
        if v.type not in ("Real", "Integer", "Enumeration"):
            raise StudyError(f"cannot record {name}: a {v.type} variable")


def workers_of(spec: str) -> int | None:
    """N of `local:N`, or None for a scheduler address."""
    if not spec.startswith("local:"):
        return None
    try:
        n = int(spec[len("local:"):])
    except ValueError:
        raise StudyError(f'--scheduler local:N needs a whole number N, got "{spec}"') from None
    if n < 1:
        raise StudyError(f"--scheduler local:N needs N >= 1, got {n}")
    return n
