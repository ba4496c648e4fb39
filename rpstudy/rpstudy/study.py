"""Running a study on a Dask client and writing its table.

The table has one row per sample: `sample` (its index in the design), the parameters by
variable name, `peak:VAR` (max |value| over the run, the start included) and `final:VAR` per
output, `status` and `message`. Rows are appended to `FILE.csv.partial` as batches complete,
each batch written whole and flushed, so an interrupted study leaves only complete rows; at the
end the rows are sorted by sample and `FILE.csv` is written through a temporary file and a
rename, and the partial file removed. `--resume` reads the partial file (or a finished
`FILE.csv`), checks that its rows belong to this design, and runs only the missing samples.

`FILE.parquet` is the same table as Parquet (pyarrow): `sample` int64, the parameters and
`peak:`/`final:` columns float64 (null where a sample failed: the CSV's empty field),
`status` and `message` strings. Its partial file is the same appendable CSV
(`FILE.parquet.partial`), so an interrupted study resumes the same way; the Parquet file is
written whole at the end, through a temporary file and a rename.
"""

from __future__ import annotations

import csv
import io
import math
import os
import sys
import time
from dataclasses import dataclass

from distributed import Client, as_completed

from rpstudy.cluster import FMUPlugin, run_batch
from rpstudy.design import StudyError
from rpstudy.runner import Config, Result


@dataclass
class Outcome:
    """What a study did: rows written (sorted by sample), runs done now, skipped (resumed),
    seconds spent after the FMU reached the workers."""

    rows: list[dict[str, str]]
    ran: int
    skipped: int
    seconds: float


def header(names: list[str], outputs: tuple[str, ...]) -> list[str]:
    cols = ["sample", *names]
    for o in outputs:
        cols += [f"peak:{o}", f"final:{o}"]
    return [*cols, "status", "message"]


def fmt(x: float) -> str:
    """Shortest text that reads back as the same float."""
    return repr(float(x))


def row_of(index: int, names: list[str], values: dict[str, float], outputs: tuple[str, ...], r: Result) -> dict[str, str]:
    row = {"sample": str(index)}
    row.update({n: fmt(values[n]) for n in names})
    for k, o in enumerate(outputs):
        ok = r.status == "OK"
        row[f"peak:{o}"] = fmt(r.peaks[k]) if ok else ""
        row[f"final:{o}"] = fmt(r.finals[k]) if ok else ""
    row["status"] = r.status
    row["message"] = " ".join(r.message.split())  # one line per row, whatever the FMU said
    return row


def partial_path(out: str) -> str:
    return out + ".partial"


def is_parquet(path: str) -> bool:
    return path.lower().endswith(".parquet")


def _read_csv_rows(path: str) -> tuple[list[str] | None, list[dict[str, str]]]:
    with open(path, newline="") as f:
        text = f.read()
    if text and not text.endswith("\n"):
        text = text[: text.rfind("\n") + 1]  # a row cut by a crash of another writer
    reader = csv.DictReader(io.StringIO(text, newline=""))
    rows = list(reader)
    return reader.fieldnames, rows


def _read_parquet_rows(path: str) -> tuple[list[str], list[dict[str, str]]]:
    """A finished Parquet table as the CSV's text fields (the same `fmt` of each float64, so a
    resumed row compares and is written again exactly as it was)."""
    import pyarrow.parquet as pq

    table = pq.read_table(path)
    cols = table.column_names
    text = {
        c: [("" if x is None else str(x) if c in ("sample", "status", "message") else fmt(x)) for x in table.column(c).to_pylist()]
        for c in cols
    }
    return cols, [{c: text[c][k] for c in cols} for k in range(table.num_rows)]


def _read_done(path: str, cols: list[str], names: list[str], samples: list[dict[str, float]]) -> dict[int, dict[str, str]]:
    """Rows already written by this design, by sample index; anything else is refused."""
    fieldnames, rows = _read_parquet_rows(path) if is_parquet(path) else _read_csv_rows(path)
    if fieldnames != cols:
        raise StudyError(f"cannot resume: {path} has the columns {fieldnames}, this study writes {cols}")
    done = {}
    for row in rows:
        try:
            i = int(row["sample"])
        except (TypeError, ValueError):
            raise StudyError(f"cannot resume: {path} has a row without a sample index") from None
        if not 0 <= i < len(samples) or any(row[n] != fmt(samples[i][n]) for n in names):
            raise StudyError(f"cannot resume: sample {i} of {path} is not sample {i} of this study (other grid, seed or samples?)")
        done[i] = row
    return done


def _write_parquet(path: str, cols: list[str], rows: list[dict[str, str]]) -> None:
    import pyarrow as pa
    import pyarrow.parquet as pq

    arrays = []
    for c in cols:
        text = [r[c] for r in rows]
        if c == "sample":
            arrays.append(pa.array([int(x) for x in text], pa.int64()))
        elif c in ("status", "message"):
            arrays.append(pa.array(text, pa.string()))
        else:
            arrays.append(pa.array([float(x) if x != "" else None for x in text], pa.float64()))
    pq.write_table(pa.Table.from_arrays(arrays, names=cols), path)


def _write_final(out: str, cols: list[str], rows: list[dict[str, str]]) -> None:
    tmp = out + ".tmp"
    if is_parquet(out):
        _write_parquet(tmp, cols, rows)
    else:
        with open(tmp, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=cols)
            w.writeheader()
            w.writerows(rows)
    os.replace(tmp, out)


# Most samples in one task: 64 samples of the 30 Hz 1 s run are about 0.4 s of work, so the
# progress bar moves and a killed worker's rescheduled tasks are short.
MAX_BATCH = 64


def auto_tasks(n: int, workers: int) -> int:
    """How many tasks `n` samples make by default: at least 4 per worker and each of at most
    MAX_BATCH samples, their number a multiple of the workers' (so that no worker is left with
    the last task while the others idle), never more than the samples. A task costs about
    1.5 ms of the worker's CPU and 2.5 ms of the client's and scheduler's (measured with one
    sample per task): the fewer the better, short of idling workers."""
    w = max(1, workers)
    tasks = max(4 * w, math.ceil(n / MAX_BATCH))
    return max(1, min(n, math.ceil(tasks / w) * w))


def split(todo: list[int], workers: int, batch: int | None = None) -> list[list[int]]:
    """The tasks of a study: `batch` samples each when given, else `auto_tasks` tasks whose
    sizes differ by one sample at most."""
    if batch:
        return [todo[k:k + batch] for k in range(0, len(todo), batch)]
    if not todo:
        return []
    q, r = divmod(len(todo), auto_tasks(len(todo), workers))
    tasks, k = [], 0
    while k < len(todo):
        m = q + (1 if len(tasks) < r else 0)
        tasks.append(todo[k:k + m])
        k += m
    return tasks


def run_study(
    client: Client,
    fmu_path: str,
    names: list[str],
    samples: list[dict[str, float]],
    config: Config,
    out: str,
    resume: bool = False,
    batch: int | None = None,
    progress: bool = True,
) -> Outcome:
    """Runs every sample not yet written to `out` on `client`'s workers and writes `out`."""
    cols = header(names, config.outputs)
    partial = partial_path(out)
    done: dict[int, dict[str, str]] = {}
    if resume:
        for path in (out, partial):
            if os.path.exists(path):
                done.update(_read_done(path, cols, names, samples))
    todo = [i for i in range(len(samples)) if i not in done]
    # Without --resume a new study starts from nothing; with it the partial file gets the union.
    with open(partial, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols)
        w.writeheader()
        w.writerows(done[i] for i in sorted(done))
    start = time.perf_counter()
    if todo:
        with open(fmu_path, "rb") as f:
            data = f.read()
        plugin = FMUPlugin(data)
        client.register_plugin(plugin)
        workers = max(1, len(client.scheduler_info(n_workers=-1).get("workers", {})))
        batches = [[(i, samples[i]) for i in task] for task in split(todo, workers, batch)]
        futures = client.map(run_batch, [plugin.digest] * len(batches), [config] * len(batches), batches, pure=False)
        bar = _progress_bar(len(todo), progress)
        try:
            # Unbuffered, one write per batch: a study killed at any moment leaves whole rows.
            with open(partial, "ab", buffering=0) as f:
                # with_results: the results come with the completion notices, not one request each.
                for _, results in as_completed(futures, with_results=True):
                    rows = [row_of(i, names, samples[i], config.outputs, r) for i, r in results]
                    text = io.StringIO()
                    csv.DictWriter(text, fieldnames=cols).writerows(rows)
                    f.write(text.getvalue().encode())
                    for row in rows:
                        done[int(row["sample"])] = row
                    bar.update(len(rows))
        finally:
            bar.close()
            for fut in futures:
                fut.release()
    seconds = time.perf_counter() - start
    rows = [done[i] for i in range(len(samples))]
    _write_final(out, cols, rows)
    os.remove(partial)
    return Outcome(rows, len(todo), len(samples) - len(todo), seconds)


def _progress_bar(total: int, on: bool):
    from tqdm import tqdm

    # disable=None: drawn only on a terminal, so logs and CI output stay clean.
    return tqdm(total=total, unit="sample", file=sys.stderr, disable=None if on else True)


def peaks_of(rows: list[dict[str, str]], column: str) -> list[float]:
    """The numbers of one column over the rows that finished (NaN where a sample failed)."""
    return [float(r[column]) if r[column] else math.nan for r in rows]
