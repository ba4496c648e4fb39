"""The Dask side: the worker plugin that brings the FMU to each worker once, the task that runs
a batch of samples there, and connecting to a scheduler or starting a LocalCluster.

The plugin carries the FMU's bytes; the scheduler keeps it and hands it to every worker that
joins, also to one that replaces a killed worker, so no worker ever reads the FMU from a shared
disk. Each worker process extracts the archive once into its local directory and keeps one
Runner (one FMPy instance) for all its tasks, behind a lock because FMPy is not thread-safe.

The plugin also takes the worker's statistical profiler off while the FMU is there: every
10 ms it takes the GIL on the worker's event loop to walk the task thread's stack, which
runs about 2000 ctypes calls per sample (each one a GIL release); measured on one worker, it
cost about 0.4 of 8 ms CPU per sample. Nothing of a study needs Dask's profile.
"""

from __future__ import annotations

import hashlib
import logging
import os
import threading
import zipfile

from distributed import Client, LocalCluster, get_worker
from distributed.diagnostics.plugin import WorkerPlugin

from rpstudy.design import StudyError, workers_of
from rpstudy.runner import Config, Result, Runner

# Per worker process: FMU digest -> (lock, runner). Filled by FMUPlugin.setup.
_RUNNERS: dict[str, tuple[threading.Lock, Runner]] = {}


def fmu_digest(data: bytes) -> str:
    """The key of an FMU on the workers: the sha256 of its bytes (so two FMUs never mix)."""
    return hashlib.sha256(data).hexdigest()[:16]


class FMUPlugin(WorkerPlugin):
    """Sends an FMU's bytes to every worker and extracts it there once."""

    idempotent = True

    def __init__(self, data: bytes):
        self.data = data
        self.digest = fmu_digest(data)
        self.name = f"rpstudy-fmu-{self.digest}"

    def setup(self, worker):
        if self.digest in _RUNNERS:
            return
        root = os.path.join(worker.local_directory, self.name)
        os.makedirs(root, exist_ok=True)
        archive = os.path.join(root, "model.fmu")
        with open(archive, "wb") as f:
            f.write(self.data)
        unzip = os.path.join(root, "unzipped")
        with zipfile.ZipFile(archive) as z:
            z.extractall(unzip)
        _RUNNERS[self.digest] = (threading.Lock(), Runner(unzip))
        _profiler_off(worker)

    def teardown(self, worker):
        entry = _RUNNERS.pop(self.digest, None)
        if entry is not None:
            with entry[0]:
                entry[1].close()
        if not _RUNNERS:
            _profiler_on(worker)


# The worker's periodic callbacks of its statistical profiler (distributed.worker.profile).
_PROFILER = ("profile", "profile-cycle")
# Per worker process: the callbacks taken off, to put back at the last teardown.
_PARKED: dict = {}


def _profiler_off(worker) -> None:
    """Stops the profiler's callbacks and takes them out of the worker's table, so that a
    worker that joins later (the plugin runs before it starts its callbacks) does not start
    them either."""
    callbacks = getattr(worker, "periodic_callbacks", {})
    for name in _PROFILER:
        pc = callbacks.pop(name, None)
        if pc is not None:
            pc.stop()
            _PARKED[name] = pc


def _profiler_on(worker) -> None:
    for name, pc in list(_PARKED.items()):
        worker.periodic_callbacks[name] = pc
        pc.start()
        del _PARKED[name]


def run_batch(digest: str, config: Config, batch: list[tuple[int, dict[str, float]]]) -> list[tuple[int, Result]]:
    """The task: runs (index, values) samples on this worker's Runner, in order."""
    entry = _RUNNERS.get(digest)
    if entry is None:
        raise RuntimeError(f"worker {get_worker().address} has no FMU {digest}: the plugin did not run")
    lock, runner = entry
    with lock:
        return [(i, runner.run(config, values)) for i, values in batch]


def connect(spec: str, timeout: float) -> tuple[Client, LocalCluster | None]:
    """A client of `spec`: `local:N` starts a LocalCluster of N single-threaded worker processes
    (no dashboard); an address (tcp://host:port) connects to a running scheduler within
    `timeout` seconds or raises StudyError."""
    n = workers_of(spec)
    if n is not None:
        cluster = LocalCluster(
            n_workers=n,
            threads_per_worker=1,
            processes=True,
            dashboard_address=None,
            silence_logs=logging.ERROR,
        )
        return Client(cluster), cluster
    try:
        return Client(spec, timeout=timeout), None
    except (OSError, TimeoutError, ValueError) as e:
        raise StudyError(f"cannot reach the Dask scheduler at {spec} within {timeout:g} s: {e}") from None
