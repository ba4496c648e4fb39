"""One FMPy co-simulation instance running samples one after another (FMPy's efficient loop:
instantiate once, `reset()` between runs, never load the FMU per sample).

The communication points are FMPy's own (`start + (n + 1) * step`, the last step cut at the stop
time), so a sample gives the same bits as `fmpy.simulate_fmu` with `output_interval=step`.
FMPy instances are not thread-safe: a Runner is used by one thread at a time (the worker
plugin holds a lock around it).

The loop over the communication points calls fmi2DoStep and fmi2GetReal of the instance's own
library through `ctypes.PyDLL`, with prebuilt arrays: the same C calls with the same arguments
as FMPy's `doStep`/`getReal` (so the same bits), but they keep the GIL. A call is a few
microseconds; releasing and retaking the GIL around each of the ~2000 calls of a sample made
every other thread of a Dask worker (its event loop, its profiler) wait for races it kept
losing. The price: a single doStep that takes long (a communication step of seconds on a
slow FMU) holds the worker's event loop for its duration.
"""

from __future__ import annotations

import ctypes
import functools
import math
from ctypes import POINTER, byref, c_double, c_int, c_size_t, c_uint, c_void_p
from dataclasses import dataclass, field
from math import isclose

from fmpy import calloc, free, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2True,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)

STATUS = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]
# The last messages of a failed sample kept for its row.
MESSAGES_KEPT = 3


@dataclass(frozen=True)
class Config:
    """What every sample of a study shares: outputs, stop time [s], communication step [s],
    tolerance (None: the FMU's DefaultExperiment) and fixed start values."""

    outputs: tuple[str, ...]
    stop: float
    step: float
    tolerance: float | None = None
    fixed: tuple[tuple[str, float], ...] = ()


@dataclass
class Result:
    """One sample's outcome: status ("OK", "Discard", "Error", "Fatal" or "Exception"), the FMU's
    or Python's message, and (peak |value|, final value) per output when the run finished."""

    status: str
    message: str = ""
    peaks: list[float] = field(default_factory=list)
    finals: list[float] = field(default_factory=list)


@functools.lru_cache(maxsize=8)
def communication_points(start: float, stop: float, step: float) -> tuple[tuple[float, float], ...]:
    """(time, step size) of each doStep, exactly as fmpy.simulation.simulateCS computes them
    (kept per grid: every sample of a study has the same, 0.25 ms to compute for 1000 steps)."""
    points = []
    time, n = start, 0
    while not (time > stop or isclose(time, stop)):
        nxt = start + (n + 1) * step
        if nxt > stop and not isclose(nxt, stop):
            nxt = stop
        points.append((time, nxt - time))
        time = nxt
        n += 1
    return tuple(points)


class Runner:
    """An extracted FMU and one instance, created on first use and reset between samples."""

    def __init__(self, unzip_dir: str):
        self.dir = unzip_dir
        self.md = read_model_description(unzip_dir)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.fmu: FMU2Slave | None = None
        self.used = False
        # fmi2DoStep and fmi2GetReal of the instance's library, called with the GIL held.
        self._do_step = None
        self._get_real = None
        self.messages: list[str] = []
        # Kept alive as long as the instance: the FMU holds pointers to them.
        self._logger = fmi2CallbackLoggerTYPE(self._log)
        self._callbacks = fmi2CallbackFunctions()
        self._callbacks.logger = self._logger
        self._callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self._callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        try:
            from fmpy.logging import addLoggerProxy

            # Formats the FMU's printf-style message in C (ctypes cannot read varargs).
            addLoggerProxy(byref(self._callbacks))
        except Exception:  # pragma: no cover - FMPy ships the proxy for linux64
            pass

    def _log(self, component, instance_name, status, category, message):
        self.messages.append(f"[{STATUS[status] if 0 <= status < len(STATUS) else status}] {message.decode('utf-8', 'replace')}")

    def _instance(self) -> FMU2Slave:
        """The instance, ready for fmi2SetupExperiment: new, or reset after a run. An instance
        that refuses the reset (after a fatal error, say) is freed and made anew."""
        if self.fmu is not None and self.used:
            try:
                self.fmu.reset()
            except Exception:
                self._discard_instance()
        if self.fmu is None:
            self.fmu = FMU2Slave(
                guid=self.md.guid,
                unzipDirectory=self.dir,
                modelIdentifier=self.md.coSimulation.modelIdentifier,
                instanceName="rpstudy",
            )
            self.fmu.instantiate(callbacks=self._callbacks)
            # The handle FMPy opened (dlopen again would give the same one): no second load.
            lib = ctypes.PyDLL(None, handle=self.fmu.dll._handle)
            self._do_step, self._get_real = lib.fmi2DoStep, lib.fmi2GetReal
            self._do_step.argtypes = [c_void_p, c_double, c_double, c_int]
            self._get_real.argtypes = [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_double)]
            self._do_step.restype = self._get_real.restype = c_int
        self.used = True
        return self.fmu

    def _discard_instance(self) -> None:
        """Frees an instance that cannot be reused (FMPy unloads its library with it)."""
        self._do_step = self._get_real = None  # the library may be unloaded with the instance
        if self.fmu is not None:
            try:
                self.fmu.freeInstance()
            except Exception:
                pass
            self.fmu = None

    def _set(self, fmu: FMU2Slave, name: str, value: float) -> None:
        v = self.vars[name]
        if v.type == "Real":
            fmu.setReal([v.valueReference], [float(value)])
        elif v.type in ("Integer", "Enumeration"):
            if value != int(value):
                raise ValueError(f"{name} is an {v.type}: {value} is not a whole number")
            fmu.setInteger([v.valueReference], [int(value)])
        elif v.type == "Boolean":
            fmu.setBoolean([v.valueReference], [bool(value)])
        else:
            raise ValueError(f"cannot set {name}: a {v.type} variable")

    def run(self, config: Config, values: dict[str, float]) -> Result:
        """Runs one sample; a failure of the FMU or of Python becomes the Result's status."""
        self.messages = []
        try:
            return self._run(config, values)
        except FMICallException as e:
            if e.status >= 4:
                self._discard_instance()
            status = STATUS[e.status] if 0 <= e.status < len(STATUS) else str(e.status)
            return Result(status, self._message(str(e)))
        except Exception as e:
            return Result("Exception", self._message(f"{type(e).__name__}: {e}"))

    def _message(self, what: str) -> str:
        kept = [m for m in self.messages if not m.startswith("[OK]")][-MESSAGES_KEPT:]
        return " | ".join([what, *kept])

    def _run(self, config: Config, values: dict[str, float]) -> Result:
        fmu = self._instance()
        tolerance = config.tolerance
        if tolerance is None and self.md.defaultExperiment is not None and self.md.defaultExperiment.tolerance is not None:
            tolerance = float(self.md.defaultExperiment.tolerance)
        fmu.setupExperiment(tolerance=tolerance, startTime=0.0, stopTime=config.stop)
        for name, value in (*config.fixed, *values.items()):
            self._set(fmu, name, value)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        vrs = [self.vars[n].valueReference for n in config.outputs]
        types = {self.vars[n].type for n in config.outputs}
        if types - {"Real"}:
            raise ValueError("only Real outputs are recorded")
        n = len(vrs)
        vr = (c_uint * n)(*vrs)
        out = (c_double * n)()
        comp, do_step, get_real = fmu.component, self._do_step, self._get_real
        # FMPy's check: a status above fmi2Warning raises.
        status = get_real(comp, vr, n, out)
        if status > 1:
            raise FMICallException("fmi2GetReal", status)
        last = out[:]
        peaks = [abs(x) for x in last]
        for time, h in communication_points(0.0, config.stop, config.step):
            status = do_step(comp, time, h, fmi2True)
            if status > 1:
                raise FMICallException("fmi2DoStep", status)
            status = get_real(comp, vr, n, out)
            if status > 1:
                raise FMICallException("fmi2GetReal", status)
            last = out[:]
            peaks = [p if p >= abs(x) else abs(x) for p, x in zip(peaks, last)]
        fmu.terminate()
        if not all(math.isfinite(x) for x in last):
            return Result("Exception", "a non-finite output", peaks, list(last))
        return Result("OK", "", peaks, list(last))

    def close(self) -> None:
        if self.fmu is not None:
            try:
                self.fmu.freeInstance()
            finally:
                self.fmu = None
