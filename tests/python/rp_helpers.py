"""Helpers of the acceptance tests: running FMPy in a child process, reading the model
description, and the signal analysis the tests share."""

from __future__ import annotations

import concurrent.futures
import multiprocessing
import os
import shutil
import xml.etree.ElementTree as ET
import zipfile

import numpy as np

MODELS = ("RPDrive", "FlexibleArm", "RPSystem", "RPRobot", "RPAxes")
# The vibration controller: packed by the build beside the plant models (test_control.py).
CONTROLLER = "RPController"
PACKAGED = (*MODELS, CONTROLLER)

# Seconds one child simulation may take before the test gives up on it.
SIM_TIMEOUT = float(os.environ.get("RP_SIM_TIMEOUT", "600"))


def _simulate(path: str, kwargs: dict) -> np.ndarray:
    """Runs in the child process."""
    from fmpy import simulate_fmu

    result = simulate_fmu(path, **kwargs)
    return np.asarray(result)


def start_simulation(path: str, **kwargs) -> concurrent.futures.Future:
    """Starts fmpy.simulate_fmu(path, **kwargs) in a fresh child process (spawned, so that a crash
    of the FMU fails one test instead of killing pytest). Returns a future of the result array."""
    ctx = multiprocessing.get_context("spawn")
    pool = concurrent.futures.ProcessPoolExecutor(max_workers=1, mp_context=ctx)
    future = pool.submit(_simulate, str(path), kwargs)
    pool.shutdown(wait=False)
    return future


def result_of(future: concurrent.futures.Future, what: str) -> np.ndarray:
    """The result of a start_simulation future, with a readable failure if the child crashed."""
    try:
        return future.result(timeout=SIM_TIMEOUT)
    except concurrent.futures.process.BrokenProcessPool as e:
        raise AssertionError(f"{what}: the simulation process died (crash in the FMU?): {e}") from e
    except concurrent.futures.TimeoutError as e:
        raise AssertionError(f"{what}: the simulation took longer than {SIM_TIMEOUT} s") from e


def simulate(path: str, **kwargs) -> np.ndarray:
    """fmpy.simulate_fmu(path, **kwargs) in a child process."""
    return result_of(start_simulation(path, **kwargs), f"simulate_fmu({os.path.basename(path)})")


def model_description_xml(path: str) -> ET.Element:
    """The root element of the FMU's modelDescription.xml."""
    with zipfile.ZipFile(path) as zf:
        return ET.fromstring(zf.read("modelDescription.xml"))


def value_references(path: str) -> dict[str, int]:
    """Variable name -> value reference, from the FMU's modelDescription.xml."""
    root = model_description_xml(path)
    return {
        v.get("name"): int(v.get("valueReference"))
        for v in root.iter("ScalarVariable")
    }


def window(result: np.ndarray, name: str, t0: float, t1: float = np.inf) -> tuple[np.ndarray, np.ndarray]:
    """(time, values) of variable `name` for t0 <= time <= t1."""
    t = result["time"]
    mask = (t >= t0 - 1e-12) & (t <= t1 + 1e-12)
    return t[mask], result[name][mask]


def zero_crossing_frequency(t: np.ndarray, y: np.ndarray) -> float:
    """Frequency (Hz) of an oscillation from its zero crossings, after removing a linear trend.
    Crossing times are interpolated linearly between samples."""
    y = y - np.polyval(np.polyfit(t, y, 1), t)
    s = np.signbit(y)
    idx = np.nonzero(s[1:] != s[:-1])[0]
    if len(idx) < 4:
        raise AssertionError(f"only {len(idx)} zero crossings: no oscillation to measure")
    tc = t[idx] - y[idx] * (t[idx + 1] - t[idx]) / (y[idx + 1] - y[idx])
    # n crossings span (n - 1) half periods.
    return (len(tc) - 1) / (2.0 * (tc[-1] - tc[0]))


def fft_peak_frequency(t: np.ndarray, y: np.ndarray, pad: int = 64) -> float:
    """Frequency (Hz) of the largest peak of the spectrum of the detrended, Hann-windowed signal
    (zero-padded `pad` times, peak refined by parabolic interpolation)."""
    y = y - np.polyval(np.polyfit(t, y, 1), t)
    dt = float(np.mean(np.diff(t)))
    n = len(y) * pad
    spec = np.abs(np.fft.rfft(y * np.hanning(len(y)), n=n))
    freqs = np.fft.rfftfreq(n, dt)
    k = int(np.argmax(spec[1:])) + 1
    if 0 < k < len(spec) - 1:
        a, b, c = np.log(spec[k - 1 : k + 2] + 1e-300)
        k = k + 0.5 * (a - c) / (a - 2 * b + c)
    return float(k * (freqs[1] - freqs[0]))


# ------------------------------------------------------------------------ logging (child process)

LOG_LABELS = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]


def _logged_simulation(path: str, stop_time: float) -> dict:
    """Runs in the child process: simulate_fmu with debug logging, an FMU logger and an FMI call
    logger; returns the result, the FMU's messages and the logged calls."""
    from fmpy import simulate_fmu

    messages: list[tuple[str, int, str, str]] = []
    calls: list[str] = []

    def logger(env, instance_name, status, category, message):
        messages.append((instance_name.decode(), int(status), category.decode(), message.decode()))

    result = simulate_fmu(
        path,
        fmi_type="CoSimulation",
        stop_time=stop_time,
        output_interval=1e-3,
        start_values={"supply.f": 30.0},
        output=["motor.speed"],
        debug_logging=True,
        logger=logger,
        fmi_call_logger=calls.append,
    )
    return {"result": np.asarray(result), "messages": messages, "calls": calls}


def _unknown_value_reference(path: str) -> dict:
    """Runs in the child process: instantiates the FMU through FMPy's low-level API with a Python
    logger, asks for value reference 99999 and returns what happened."""
    from ctypes import byref

    from fmpy import calloc, extract, free, read_model_description
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import (
        FMU2Slave,
        fmi2CallbackAllocateMemoryTYPE,
        fmi2CallbackFreeMemoryTYPE,
        fmi2CallbackFunctions,
        fmi2CallbackLoggerTYPE,
    )
    from fmpy.logging import addLoggerProxy

    messages: list[tuple[str, int, str, str]] = []

    def logger(env, instance_name, status, category, message):
        messages.append((instance_name.decode(), int(status), category.decode(), message.decode()))

    md = read_model_description(path)
    unzipdir = extract(path)
    fmu = FMU2Slave(
        guid=md.guid,
        unzipDirectory=unzipdir,
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName="bad_vr",
    )
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(logger)
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    addLoggerProxy(byref(callbacks))
    fmu.instantiate(callbacks=callbacks, loggingOn=True)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    n_before = len(messages)
    error = None
    try:
        fmu.getReal([99999])
    except FMICallException as e:
        error = str(e)
    fmu.freeInstance()
    shutil.rmtree(unzipdir, ignore_errors=True)
    return {"error": error, "messages": messages, "n_before": n_before}


def run_isolated(func, *args, what: str = ""):
    """func(*args) in a fresh spawned child process; func must be a module-level function."""
    ctx = multiprocessing.get_context("spawn")
    with concurrent.futures.ProcessPoolExecutor(max_workers=1, mp_context=ctx) as pool:
        return result_of(pool.submit(func, *args), what or func.__name__)
