"""Runs of the FMUs in co-simulation masters other than FMPy's own loop: libcosim (libcosimpy),
ecos (ecospy, with its proxyfmu), FMPy's container FMU and FMPy as the reference.

Every run happens in a fresh Python process (`python cosim_engines.py TASK ARGS OUT`), so a
crash of an engine or an FMU fails the one test that needs that run, with the child's exit
status and output in the failure message, instead of killing pytest. Runs start at once and
are collected later, so a test module can run its simulations in parallel.

The children check what the engines only report: libcosimpy's `real_initial_value` returns a
bool and `connect_real_variables` a C status (0 = success); ecos's `init(parameter_set=...)`
only warns on an unknown set name and `make_real_connection` returns nothing; libcosim's SSP
loader only warns when a parameter binding names no variable. So every initial value is
checked, every connection status is checked, and every parameter is read back after the
simulation started.
"""

from __future__ import annotations

import atexit
import functools
import json
import os
import pathlib
import shutil
import socket
import stat
import subprocess
import sys
import tempfile
import time
import zipfile

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
STEP = 1e-4
STOP = 1.0
N_STEPS = 10_000
STEP_NS = 100_000  # libcosim counts time in integer nanoseconds
TIMEOUT = float(os.environ.get("RP_SIM_TIMEOUT", "600"))

# Coupling of RPDrive and FlexibleArm (the contract fmu-build's cosim states, too).
DRIVE_ACCEL, ARM_ACCEL = "slider.a", "base.a"
ARM_FORCE, DRIVE_FORCE = "arm.F_base", "slider.F_arm"
ARM_RESIDUAL, DRIVE_PAYLOAD = "arm.m_residual", "slider.m_payload"

# Coupling of RPAxes and FlexibleArm (fmu-build's Coupling::robot): (from, to) on
# ("axes"|"arm", variable) pairs, and the arm's calculated parameters the drive carries.
ROBOT_COUPLING = [
    ("axes::rot.omega", "arm::base.omega"),
    ("arm::arm.F_base", "axes::slider.F_arm"),
    ("arm::arm.F_axial", "axes::slider.F_arm_y"),
    ("arm::arm.M_base", "axes::rot.M_arm"),
    ("arm::arm.I_xy", "axes::payload.I_xy"),
    ("arm::arm.I_yy", "axes::payload.I_yy"),
    ("arm::arm.I_xa", "axes::payload.I_xa"),
    ("arm::arm.I_ya", "axes::payload.I_ya"),
    ("arm::arm.I_aa", "axes::payload.I_aa"),
    ("axes::slider.a_x", "arm::base.a"),
    ("axes::slider.a_y", "arm::base.a_y"),
    ("axes::rot.alpha", "arm::base.alpha"),
]
ROBOT_PAYLOAD = [("arm.m_residual", "slider.m_payload"), ("arm.m", "payload.m"),
                 ("arm.s_residual", "payload.s"), ("arm.J_residual", "payload.J")]
# The robot's starts: (supply.mode, rot.supply.mode); 1 = direct, 4 = external (a shorted
# winding, the other axis at rest).
ROBOT_STARTS = {"rotation": (4, 1), "translation": (1, 4), "both": (1, 1)}


# ------------------------------------------------------------------------------ parent side

class Job:
    """One child run; `result()` waits for it and returns its arrays."""

    def __init__(self, task: str, kwargs: dict):
        self.task = task
        self.kwargs = kwargs
        self.dir = pathlib.Path(tempfile.mkdtemp(prefix=f"rp-{task}-"))
        self.out = self.dir / "result.npz"
        self.log = self.dir / "output.txt"
        env = dict(os.environ)
        env["PATH"] = os.pathsep.join([str(proxyfmu_dir()), ecos_binaries(), env.get("PATH", "")])
        env["PYTHONPATH"] = os.pathsep.join([str(HERE), env.get("PYTHONPATH", "")])
        # What the engines extract or leave behind (ecos: /tmp/ecos_*) goes into the job's
        # folder, which is removed with it.
        (self.dir / "tmp").mkdir()
        env["TMPDIR"] = str(self.dir / "tmp")
        self.started = time.monotonic()
        with open(self.log, "wb") as log:
            self.proc = subprocess.Popen(
                [sys.executable, str(HERE / "cosim_engines.py"), task, json.dumps(kwargs), str(self.out)],
                stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, env=env, cwd=self.dir,
            )
        self._result = None
        _ALL_JOBS.append(self)

    def discard(self) -> None:
        """Ends the child if it still runs and removes the job's folder."""
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()
        shutil.rmtree(self.dir, ignore_errors=True)

    def output(self) -> str:
        try:
            return self.log.read_text(errors="replace")
        except OSError:
            return ""

    def result(self) -> dict:
        if self._result is not None:
            return self._result
        try:
            rc = self.proc.wait(timeout=max(1.0, TIMEOUT - (time.monotonic() - self.started)))
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
            raise AssertionError(f"{self}: no result after {TIMEOUT} s\n{self.output()[-6000:]}")
        text = self.output()
        if rc != 0:
            self.discard()
            how = f"killed by signal {-rc} (a crash in the engine or the FMU)" if rc < 0 else f"exit status {rc}"
            raise AssertionError(f"{self}: the child process ended with {how}; its output:\n{text[-8000:]}")
        with np.load(self.out, allow_pickle=False) as data:
            result = {k: data[k] for k in data.files}
        result = {k: (v.item() if v.ndim == 0 else v) for k, v in result.items()}
        result["_output"] = text
        result["_seconds"] = time.monotonic() - self.started
        self._result = result
        self.discard()
        return result

    def __str__(self):
        return f"{self.task}({', '.join(f'{k}={v!r}' for k, v in self.kwargs.items())})"


_ALL_JOBS: list[Job] = []


@atexit.register
def _discard_all() -> None:
    for job in _ALL_JOBS:
        job.discard()


def start(task: str, **kwargs) -> Job:
    """Starts task `task` (a function `task_<name>` below) in a child process."""
    if f"task_{task}" not in globals():
        raise ValueError(f"no task {task}")
    return Job(task, kwargs)


def run(task: str, **kwargs) -> dict:
    return start(task, **kwargs).result()


_JOBS: dict[tuple[str, str], Job] = {}


def shared(task: str, **kwargs) -> Job:
    """`start(task, **kwargs)`, once per session for the same arguments (test modules that
    compare with the same run share it)."""
    key = (task, json.dumps(kwargs, sort_keys=True))
    if key not in _JOBS:
        _JOBS[key] = start(task, **kwargs)
    return _JOBS[key]


COUPLING = [(f"drive::{DRIVE_ACCEL}", f"arm::{ARM_ACCEL}"), (f"arm::{ARM_FORCE}", f"drive::{DRIVE_FORCE}")]
COUPLED_RECORD = ["drive::motor.speed", "arm::arm.w_tip"]
COUPLED_READBACK = ["drive::supply.f", f"drive::{DRIVE_PAYLOAD}"]


def system_job(fmu_dir, engine: str, f: float) -> Job:
    """RPSystem alone at supply.f = f in `engine` (libcosim or ecos)."""
    models = {"sys": f"{fmu_dir}/RPSystem.fmu"}
    record = ["sys::motor.speed", "sys::arm.w_tip"]
    if engine == "libcosim":
        return shared("libcosim", models=models, reals={"sys::supply.f": f}, record=record,
                      readback=["sys::supply.f"])
    return shared("ecos", models=models, parameters={"sys::supply.f": f}, record=record,
                  readback=["sys::supply.f"])


def coupled_job(fmu_dir, engine: str, f: float, m_residual: float, arm_uri: str | None = None,
                remote_arm: bool = False) -> Job:
    """RPDrive + FlexibleArm connected in `engine`, the drive carrying the arm's residual mass;
    `arm_uri` replaces the arm's FMU path (ecos: a proxyfmu URI)."""
    models = {"drive": f"{fmu_dir}/RPDrive.fmu", "arm": arm_uri or f"{fmu_dir}/FlexibleArm.fmu"}
    values = {"drive::supply.f": f, f"drive::{DRIVE_PAYLOAD}": m_residual}
    if engine == "libcosim":
        return shared("libcosim", models=models, reals=values, connections=COUPLING,
                      record=COUPLED_RECORD, readback=COUPLED_READBACK)
    extra = {"watch": "FlexibleArm"} if arm_uri else {}
    return shared("ecos", models=models, parameters=values, connections=COUPLING,
                  record=COUPLED_RECORD, readback=COUPLED_READBACK, remote_arm=remote_arm, **extra)


def fmu_build(*args, check: bool = True) -> subprocess.CompletedProcess:
    """Runs fmu-build ARGS and returns the finished process; with `check`, a failure is an
    AssertionError with its output. The binary is the one RP_FMU_BUILD names (tests/run_all.sh
    builds it in the test profile, whose crates cargo-test compiles anyway), else
    `cargo run --release -p fmu-build` in the workspace (a no-op build when it is current)."""
    exe = os.environ.get("RP_FMU_BUILD")
    base = [exe] if exe else ["cargo", "run", "--release", "--quiet", "-p", "fmu-build", "--"]
    cmd = [*base, *map(str, args)]
    proc = subprocess.run(cmd, cwd=HERE.parents[1], capture_output=True, text=True,
                          stdin=subprocess.DEVNULL, timeout=TIMEOUT)
    if check and proc.returncode != 0:
        raise AssertionError(f"{' '.join(cmd)} exited {proc.returncode}:\n{proc.stdout}{proc.stderr}")
    return proc


def ecos_binaries() -> str:
    """ecospy's folder of binaries (proxyfmu, ecos), without importing ecospy here."""
    import importlib.util

    spec = importlib.util.find_spec("ecospy")
    if spec is None or not spec.submodule_search_locations:
        raise AssertionError("ecospy is not installed (tests/requirements.txt pins it)")
    return str(pathlib.Path(list(spec.submodule_search_locations)[0]) / "binaries")


@functools.cache
def proxyfmu_dir() -> pathlib.Path:
    """A folder with an executable copy of ecospy's proxyfmu. The wheel installs the file
    without its execute bit (ecos then logs "proxyfmu: Permission denied"), and ecos starts it
    by name from PATH, so the children get this folder first on their PATH."""
    src = pathlib.Path(ecos_binaries()) / "proxyfmu"
    if not src.is_file():
        raise AssertionError(f"ecospy ships no {src}")
    d = pathlib.Path(tempfile.mkdtemp(prefix="rp-proxyfmu-"))
    atexit.register(shutil.rmtree, d, True)
    dst = d / "proxyfmu"
    shutil.copyfile(src, dst)
    dst.chmod(dst.stat().st_mode | stat.S_IXUSR | stat.S_IXGRP | stat.S_IXOTH)
    return d


@functools.cache
def reference(fmu_dir: str) -> dict:
    """FMPy's RPSystem runs at 30 and 50 Hz and the arm's residual mass, once per session."""
    jobs = {f: start("fmpy_system", fmu=f"{fmu_dir}/RPSystem.fmu", f=f) for f in (30.0, 50.0)}
    m = start("m_residual", fmu=f"{fmu_dir}/FlexibleArm.fmu")
    out = {f: j.result() for f, j in jobs.items()}
    out["m_residual"] = m.result()["m_residual"]
    return out


def peak(y) -> float:
    return float(np.max(np.abs(np.asarray(y))))


def speed_error(run_result: dict, key: str, ref: dict) -> float:
    """max |speed - speed_FMPy| / max |speed_FMPy| at the same time points (FMPy's row k is
    t = k h; an engine's row k is the state after step k + 1)."""
    t, y = np.asarray(run_result["time"]), np.asarray(run_result[key])
    t_ref, y_ref = np.asarray(ref["time"]), np.asarray(ref["motor.speed"])
    assert len(t) == N_STEPS, f"{len(t)} samples, expected {N_STEPS}"
    assert np.max(np.abs(t - t_ref[1:])) < 1e-9, "the engine's time points differ from FMPy's"
    return float(np.max(np.abs(y - y_ref[1:])) / np.max(np.abs(y_ref)))


# ------------------------------------------------------------------------------ child side

def task_m_residual(fmu: str) -> dict:
    """arm.m_residual of the FlexibleArm FMU: a calculated parameter, known in initialization
    mode (it has no start value in the model description), read through FMPy's low-level API."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipdir = extract(fmu)
    try:
        s = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="m_residual")
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        m = s.getReal([vr[ARM_RESIDUAL]])[0]
        s.exitInitializationMode()
        s.terminate()
        s.freeInstance()
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)
    print(f"{ARM_RESIDUAL} = {m!r} kg")
    return {"m_residual": m}


def task_payload(fmu: str) -> dict:
    """The FlexibleArm FMU's calculated parameters that RPAxes carries (ROBOT_PAYLOAD), read in
    initialization mode through FMPy's low-level API."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipdir = extract(fmu)
    try:
        s = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="payload")
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        values = {name: s.getReal([vr[name]])[0] for name, _ in ROBOT_PAYLOAD}
        s.exitInitializationMode()
        s.terminate()
        s.freeInstance()
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)
    print(values)
    return values


def task_fmpy_robot(fmu: str, start_values: dict) -> dict:
    """RPRobot in FMPy's co-simulation loop, 1 s at 1e-4 s, every step recorded."""
    from fmpy import simulate_fmu

    r = simulate_fmu(fmu, fmi_type="CoSimulation", start_time=0.0, stop_time=STOP, step_size=STEP,
                     output_interval=STEP, start_values=start_values,
                     output=["arm.w_tip", "rot.omega", "slider.v"])
    return {"time": r["time"], "arm.w_tip": r["arm.w_tip"], "rot.omega": r["rot.omega"],
            "slider.v": r["slider.v"]}


def task_fmpy_system(fmu: str, f: float) -> dict:
    from fmpy import simulate_fmu

    r = simulate_fmu(fmu, fmi_type="CoSimulation", start_time=0.0, stop_time=STOP, step_size=STEP,
                     output_interval=STEP, start_values={"supply.f": f},
                     output=["motor.speed", "arm.w_tip"])
    return {"time": r["time"], "motor.speed": r["motor.speed"], "arm.w_tip": r["arm.w_tip"]}


def _proxy_processes(name: str) -> list[str]:
    """Command lines of the proxyfmu processes below this one (its children, and their
    children: `proxyfmu boot` starts one per instance) that serve an FMU called `name`."""
    parent, argv = {}, {}
    for p in pathlib.Path("/proc").iterdir():
        if not p.name.isdigit():
            continue
        try:
            stat_line = (p / "stat").read_text()
            parent[int(p.name)] = int(stat_line[stat_line.rindex(")") + 2:].split()[1])
            argv[int(p.name)] = [a.decode(errors="replace") for a in (p / "cmdline").read_bytes().split(b"\0") if a]
        except (OSError, ValueError, IndexError):
            continue

    def below_me(pid: int) -> bool:
        seen = set()
        while pid in parent and pid not in seen:
            seen.add(pid)
            pid = parent[pid]
            if pid == os.getpid():
                return True
        return False

    return [" ".join(a) for pid, a in argv.items()
            if a and os.path.basename(a[0]) == "proxyfmu" and "--fmu" in a
            and name in a[a.index("--fmu") + 1] and below_me(pid)]


def _mapped(name: str) -> bool:
    """Whether a shared object called `name` is mapped into this process."""
    return any(line.rstrip().endswith("/" + name) for line in open("/proc/self/maps"))


def task_libcosim(models: dict | None = None, ssp: str | None = None, reals: dict | None = None,
                  integers: dict | None = None, connections: list | None = None,
                  record: list | None = None, readback: list | None = None,
                  step_from_ssp: bool = False) -> dict:
    """Runs libcosim N_STEPS steps of STEP. Either `models` {instance: fmu path} with `reals` /
    `integers` {"inst::var": value} initial values and `connections` [("inst::out",
    "inst::in")], or an SSP package `ssp` (its DefaultExperiment annotation gives the step when
    `step_from_ssp`). Records `record` ["inst::var"] after every step and reads back `readback`
    at the end."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    if ssp is not None:
        ex = (CosimExecution.from_ssp_file(ssp) if step_from_ssp
              else CosimExecution.from_ssp_file(ssp, step_size=STEP_NS))
        index = {info.name.decode(): info.index for info in ex.slave_infos()}
    else:
        ex = CosimExecution.from_step_size(STEP_NS)
        index = {}
        for name, path in models.items():
            i = ex.add_local_slave(CosimLocalSlave(fmu_path=path, instance_name=name))
            if i is None or i < 0:
                raise RuntimeError(f"libcosim: add_local_slave({path}) returned {i}")
            index[name] = i
    variables = {name: {v.name.decode(): (v.reference, v.type) for v in ex.slave_variables(i)}
                 for name, i in index.items()}

    def var(ident: str, ty: int = CosimVariableType.REAL.value) -> tuple[int, int]:
        inst, name = ident.split("::", 1)
        if inst not in index:
            raise RuntimeError(f"libcosim has no instance {inst} (it has {sorted(index)})")
        if name not in variables[inst]:
            raise RuntimeError(f"libcosim does not see variable {name} of {inst}")
        ref, t = variables[inst][name]
        if t != ty:
            raise RuntimeError(f"libcosim sees {ident} as type {t}, not {ty}")
        return index[inst], ref

    for ident, value in (reals or {}).items():
        if not ex.real_initial_value(*var(ident), float(value)):
            raise RuntimeError(f"libcosim: real_initial_value({ident}, {value}) returned False")
    for ident, value in (integers or {}).items():
        if not ex.integer_initial_value(*var(ident, CosimVariableType.INTEGER.value), int(value)):
            raise RuntimeError(f"libcosim: integer_initial_value({ident}, {value}) returned False")
    for src, dst in connections or []:
        status = ex.connect_real_variables(*var(src), *var(dst))
        if status != 0:
            raise RuntimeError(f"libcosim: connect_real_variables({src} -> {dst}) returned {status}")

    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)
    rec = [var(r) for r in record or []]
    by_slave: dict[int, list[int]] = {}
    for s, ref in rec:
        by_slave.setdefault(s, []).append(ref)
    times = np.empty(N_STEPS)
    data = {r: np.empty(N_STEPS) for r in record or []}
    t0 = time.perf_counter()
    for k in range(N_STEPS):
        if not ex.step():
            raise RuntimeError(f"libcosim: step {k} failed")
        times[k] = ex.status().current_time * 1e-9
        values = {s: observer.last_real_values(s, refs) for s, refs in by_slave.items()}
        for r, (s, ref) in zip(record or [], rec):
            data[r][k] = values[s][by_slave[s].index(ref)]
    out = {"time": times, "wall": time.perf_counter() - t0, **data}
    for ident in readback or []:
        inst, name = ident.split("::", 1)
        ty = variables[inst][name][1] if inst in index and name in variables[inst] else None
        if ty == CosimVariableType.INTEGER.value:
            s, ref = var(ident, ty)
            out["readback:" + ident] = float(observer.last_integer_values(s, [ref])[0])
        elif ty == CosimVariableType.BOOLEAN.value:
            s, ref = var(ident, ty)
            out["readback:" + ident] = float(observer.last_boolean_values(s, [ref])[0])
        else:
            s, ref = var(ident)
            out["readback:" + ident] = observer.last_real_values(s, [ref])[0]
    out["current_time_ns"] = int(ex.status().current_time)
    return out


def task_ecos(models: dict | None = None, ssp: str | None = None, parameters: dict | None = None,
              parameter_set: str | None = None, connections: list | None = None,
              record: list | None = None, readback: list | None = None,
              remote_arm: bool = False, watch: str | None = None) -> dict:
    """Runs ecos N_STEPS steps of STEP. Either `models` {instance: fmu path or proxyfmu URI}
    with `parameters` {"inst::var": value} (added as a parameter set) and `connections`, or an
    SSP package `ssp` initialized with its parameter set `parameter_set`. `remote_arm` starts
    `proxyfmu boot` on a free loopback port and replaces the placeholder PORT in the models'
    URIs with it. `watch` names an FMU whose proxyfmu process is looked for after init."""
    from ecospy import EcosLib, EcosSimulation, EcosSimulationStructure

    EcosLib.set_log_level("warn")
    boot = None
    try:
        if remote_arm:
            with socket.socket() as s:
                s.bind(("127.0.0.1", 0))
                port = s.getsockname()[1]
            boot = subprocess.Popen([shutil.which("proxyfmu"), "boot", "--port", str(port)],
                                    stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
            line = boot.stdout.readline().decode(errors="replace")
            print(f"proxyfmu boot: {line.strip()}")
            if f"port {port}" not in line:
                raise RuntimeError(f"proxyfmu boot did not start: {line!r}")
            models = {k: v.replace("PORT", str(port)) for k, v in models.items()}
        if ssp is not None:
            sim = EcosSimulation(ssp_path=ssp, step_size=STEP)
            set_name = parameter_set
        else:
            ss = EcosSimulationStructure()
            for name, uri in models.items():
                ss.add_model(name, uri)
            for src, dst in connections or []:
                ss.make_real_connection(src, dst)  # returns nothing; a bad name fails below
            set_name = None
            if parameters:
                set_name = "initialValues"
                if not ss.add_parameter_set(set_name, dict(parameters)):
                    raise RuntimeError(f"ecos: add_parameter_set failed: {EcosLib.get_last_error()}")
            sim = EcosSimulation(structure=ss, step_size=STEP)
        out = {}
        with sim:
            ok = sim.init(parameter_set=set_name) if set_name else sim.init()
            if not ok:
                raise RuntimeError(f"ecos: init failed: {EcosLib.get_last_error()}")
            for ident, value in (parameters or {}).items():
                got = sim.get_integer(ident) if isinstance(value, int) else sim.get_real(ident)
                if got != value:
                    raise RuntimeError(f"ecos: {ident} is {got} after init, not {value}")
            if watch:
                out["proxy_processes"] = np.array(_proxy_processes(watch) or [""])
                mapped = [n for n in ("RPDrive", "FlexibleArm", "RPSystem", "RPRobot", "RPAxes")
                          if _mapped(f"{n}.so")]
                out["mapped_here"] = np.array(mapped or [""])
            times = np.empty(N_STEPS)
            data = {r: np.empty(N_STEPS) for r in record or []}
            t0 = time.perf_counter()
            for k in range(N_STEPS):
                times[k] = sim.step()
                for r in record or []:
                    data[r][k] = sim.get_real(r)
            out.update({"time": times, "wall": time.perf_counter() - t0, **data})
            for ident in readback or []:
                for get in (sim.get_real, sim.get_integer, sim.get_bool):
                    try:
                        out["readback:" + ident] = float(get(ident))
                        break
                    except Exception:
                        continue
                else:
                    raise RuntimeError(f"ecos: cannot read back {ident}")
            sim.terminate()
        return out
    finally:
        if boot is not None:
            # "Press any key to quit": a newline ends the boot service cleanly.
            try:
                boot.communicate(b"\n", timeout=10)
            except subprocess.TimeoutExpired:
                boot.kill()
                boot.wait()


INTERFACE_STEPS = 10


def settable(fmu: str) -> list[dict]:
    """The parameters and inputs of an FMU's model description, each with the value the
    interface check sets: an Integer (or Enumeration) parameter a value of its range other
    than its default (so that a read-back shows the master really set it), a Boolean the
    opposite of its default, a Real its start value, an input 0."""
    from fmpy import read_model_description

    out = []
    for v in read_model_description(fmu, validate=False).modelVariables:
        if v.causality not in ("parameter", "input"):
            continue
        real = v.type in ("Real", "Float64")
        if real:
            value = float(v.start)
        elif v.type == "Boolean":
            value = v.start not in (True, "true", "1", 1)
        else:
            start, lo, hi = int(v.start), int(v.min), int(v.max)
            value = start + 1 if start < hi else lo
        out.append({"name": v.name, "type": v.type, "causality": v.causality, "real": real, "value": value})
    return out


def task_libcosim_interfaces(models: dict) -> dict:
    """Loads every FMU of `models` {instance: path} into one libcosim execution, lists the
    variables libcosim sees against each description's parameters and inputs, sets each one it
    sees (real_initial_value / integer_initial_value), runs INTERFACE_STEPS steps of STEP and
    reads every one back. The report is JSON: per instance the declared names, the missing
    ones, the ones read back with another value, and how many variables libcosim lists."""
    from libcosimpy.CosimEnums import CosimVariableCausality, CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    causality = {"parameter": CosimVariableCausality.PARAMETER.value, "input": CosimVariableCausality.INPUT.value}
    ex = CosimExecution.from_step_size(STEP_NS)
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)
    report, plan = {}, []
    for inst, path in models.items():
        i = ex.add_local_slave(CosimLocalSlave(fmu_path=path, instance_name=inst))
        if i is None or i < 0:
            raise RuntimeError(f"libcosim: add_local_slave({path}) returned {i}")
        seen = {v.name.decode(): v for v in ex.slave_variables(i)}
        declared = settable(path)
        missing = []
        for d in declared:
            v = seen.get(d["name"])
            ty = {"Real": CosimVariableType.REAL, "Boolean": CosimVariableType.BOOLEAN}.get(
                d["type"], CosimVariableType.INTEGER).value
            if v is None or v.type != ty or v.causality != causality[d["causality"]]:
                missing.append(d["name"])
                continue
            initial = {"Real": ex.real_initial_value, "Boolean": ex.boolean_initial_value}.get(
                d["type"], ex.integer_initial_value)
            ok = initial(i, v.reference, d["value"])
            if not ok:
                raise RuntimeError(f"libcosim: the initial value of {inst}::{d['name']} was refused")
            plan.append((inst, i, v.reference, d))
        report[inst] = {"declared": [d["name"] for d in declared], "missing": missing, "listed": len(seen),
                        "differ": [], "enumerations": [d["name"] for d in declared if d["type"] == "Enumeration"]}
    for k in range(INTERFACE_STEPS):
        if not ex.step():
            raise RuntimeError(f"libcosim: step {k} failed")
    for inst, i, ref, d in plan:
        last = {"Real": observer.last_real_values, "Boolean": observer.last_boolean_values}.get(
            d["type"], observer.last_integer_values)
        got = last(i, [ref])[0]
        # An input is read back only if it is a parameter: its value is the master's own.
        if d["causality"] == "parameter" and got != d["value"]:
            report[inst]["differ"].append(f"{d['name']}: {got} (set {d['value']})")
    return {"report": json.dumps(report), "current_time_ns": int(ex.status().current_time)}


def task_ecos_interfaces(models: dict) -> dict:
    """Loads every FMU of `models` {instance: path} into one ecos simulation, sets every
    parameter and input of each description through one parameter set, initializes, asks ecos
    for each of them (get_real / get_integer: ecos raises for a name it does not have), runs
    INTERFACE_STEPS steps of STEP. The report is JSON, as task_libcosim_interfaces's."""
    from ecospy import EcosLib, EcosSimulation, EcosSimulationStructure

    EcosLib.set_log_level("warn")
    ss = EcosSimulationStructure()
    declared = {}
    values = {}
    for inst, path in models.items():
        ss.add_model(inst, path)
        declared[inst] = settable(path)
        for d in declared[inst]:
            values[f"{inst}::{d['name']}"] = d["value"]
    if not ss.add_parameter_set("all", values):
        raise RuntimeError(f"ecos: add_parameter_set failed: {EcosLib.get_last_error()}")
    report = {}
    with EcosSimulation(structure=ss, step_size=STEP) as sim:
        if not sim.init(parameter_set="all"):
            raise RuntimeError(f"ecos: init failed: {EcosLib.get_last_error()}")
        for inst, ds in declared.items():
            missing, differ = [], []
            for d in ds:
                ident = f"{inst}::{d['name']}"
                try:
                    get = {"Boolean": sim.get_bool}.get(d["type"], sim.get_real if d["real"] else sim.get_integer)
                    got = get(ident)
                except Exception as e:  # ecos has no such property
                    print(f"ecos: {ident}: {e}")
                    missing.append(d["name"])
                    continue
                if got != d["value"]:
                    differ.append(f"{d['name']}: {got} (set {d['value']})")
            report[inst] = {"declared": [d["name"] for d in ds], "missing": missing, "differ": differ,
                            "enumerations": [d["name"] for d in ds if d["type"] == "Enumeration"]}
        for _ in range(INTERFACE_STEPS):
            sim.step()
        t = sim.get_time()
        sim.terminate()
    return {"report": json.dumps(report), "time": t}


def task_container(drive: str, arm: str, f: float, m_residual: float, workdir: str) -> dict:
    """Wraps RPDrive + FlexibleArm into one FMU with fmpy.container_fmu and simulates it with
    FMPy. The container exposes time (value reference 0, which the container's binary does not
    accept for a variable of its own), supply.f, slider.m_payload and four outputs."""
    from fmpy import read_model_description, simulate_fmu
    from fmpy.container_fmu.cli import create_container_fmu
    from fmpy.container_fmu.config import Component, Configuration, Connection
    from fmpy.model_description import CoSimulation, DefaultExperiment, ModelDescription, ModelVariable

    work = pathlib.Path(workdir)
    unzipdir = work / "container"
    unzipdir.mkdir(parents=True, exist_ok=True)
    mdd, mda = read_model_description(drive), read_model_description(arm)
    vd = {v.name: v for v in mdd.modelVariables}
    va = {v.name: v for v in mda.modelVariables}
    c_drive = Component(name="drive", filename=pathlib.Path(drive), modelDescription=mdd)
    c_arm = Component(name="arm", filename=pathlib.Path(arm), modelDescription=mda)
    v_time = ModelVariable(type="Real", variability="continuous", causality="independent", name="time")
    v_f = ModelVariable(type="Real", variability="tunable", causality="parameter", name="supply.f", start=repr(f))
    v_m = ModelVariable(type="Real", variability="fixed", causality="parameter", name=DRIVE_PAYLOAD,
                        start=repr(m_residual))
    outs = {n: ModelVariable(type="Real", variability="continuous", causality="output", initial="calculated", name=n)
            for n in ("motor.speed", "slider.a", "arm.w_tip", "arm.F_base")}
    md = ModelDescription(
        fmiVersion="2.0", modelName="RPDriveArm", instantiationToken="",
        description="RPDrive + FlexibleArm in an FMPy container FMU",
        defaultExperiment=DefaultExperiment(startTime="0", stopTime=repr(STOP), stepSize=repr(STEP)),
        coSimulation=CoSimulation(fixedInternalStepSize=STEP),
        modelVariables=[v_time, v_f, v_m, *outs.values()],
    )
    owner = {"motor.speed": (c_drive, vd), "slider.a": (c_drive, vd), "arm.w_tip": (c_arm, va), "arm.F_base": (c_arm, va)}
    # The mappings in the order of modelVariables after time: the container numbers its
    # variables by that order.
    mappings = {v_f: [(c_drive, vd["supply.f"])], v_m: [(c_drive, vd[DRIVE_PAYLOAD])]}
    for n, v in outs.items():
        comp, table = owner[n]
        mappings[v] = [(comp, table[n])]
    config = Configuration(
        parallelDoStep=False, modelDescription=md, components=[c_drive, c_arm],
        connections=[Connection(c_drive, [vd[DRIVE_ACCEL]], c_arm, [va[ARM_ACCEL]]),
                     Connection(c_arm, [va[ARM_FORCE]], c_drive, [vd[DRIVE_FORCE]])],
        variableMappings=mappings,
    )
    raw = work / "RPDriveArm_fmpy.fmu"
    create_container_fmu(config, unzipdir, raw)
    # FMPy 0.3.32 writes the connections' type as "Real" (its FMI 2 name) where the binary
    # expects "Float64" (the variables get "Float64"): patch container.json if that is so.
    fixed = work / "RPDriveArm.fmu"
    patched = []
    with zipfile.ZipFile(raw) as zi, zipfile.ZipFile(fixed, "w", zipfile.ZIP_DEFLATED) as zo:
        for info in zi.infolist():
            if info.filename == "Container.zip":  # FMPy zips the archive into itself
                continue
            data = zi.read(info.filename)
            if info.filename == "resources/container.json":
                cfg = json.loads(data)
                for c in cfg["connections"]:
                    if c["variableType"] == "Real":
                        c["variableType"] = "Float64"
                        patched.append(c["srcValueReferences"])
                data = json.dumps(cfg, indent=4).encode()
            zo.writestr(info, data)
    print(f"container.json: {len(patched)} connection types patched from Real to Float64")
    r = simulate_fmu(str(fixed), stop_time=STOP, step_size=STEP, output_interval=STEP,
                     output=["motor.speed", "arm.w_tip", "slider.a", "arm.F_base"])
    return {"time": r["time"], "motor.speed": r["motor.speed"], "arm.w_tip": r["arm.w_tip"],
            "patched_connections": len(patched), "fmu": str(fixed)}


def _pythonfmu_models(kwargs: dict) -> list[str]:
    """The FMUs among the task's models that PythonFMU generated."""
    found = []
    for uri in (kwargs.get("models") or {}).values():
        try:
            with zipfile.ZipFile(uri) as z:
                head = z.read("modelDescription.xml")[:1000]
        except (OSError, KeyError, zipfile.BadZipFile):
            continue  # a proxyfmu URI, or not an FMU file
        if b'generationTool="PythonFMU' in head:
            found.append(uri)
    return found


def _main() -> None:
    task, kwargs, out = sys.argv[1], json.loads(sys.argv[2]), sys.argv[3]
    result = globals()[f"task_{task}"](**kwargs)
    np.savez(out, **{k: np.asarray(v) for k, v in result.items()})
    if _pythonfmu_models(kwargs):
        # PythonFMU 0.7.0's binary reads freed memory while the process exits: its
        # finalizePythonInterpreter, run by the loader's fini pass, reads a block the exit
        # handlers have already freed (valgrind: "Invalid read ... inside a block free'd", in
        # VfController.so, nothing in the RP FMU). Now and then glibc then aborts ("corrupted
        # double-linked list", signal 6) after the run is done and saved. The engine and its
        # instances went with the task function (ecos's `with sim`, libcosim's execution with
        # its last reference), so only the loader's teardown is left: skip it.
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(0)


def task_control_libcosim(ssp: str, step: float, n_steps: int, record: list, readback: list) -> dict:
    """A plant + RPController SSP package (fmu-build ssp --controller) in libcosim: `n_steps`
    steps of `step` (the package's own fixed step must be the same), recording `record`
    ["inst::var"] after every step and reading back `readback` at the end."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_ssp_file(ssp)
    index = {info.name.decode(): info.index for info in ex.slave_infos()}
    variables = {name: {v.name.decode(): (v.reference, v.type) for v in ex.slave_variables(i)}
                 for name, i in index.items()}

    def var(ident: str) -> tuple[int, int]:
        inst, name = ident.split("::", 1)
        if inst not in index or name not in variables[inst]:
            raise RuntimeError(f"libcosim does not see {ident}")
        return index[inst], variables[inst][name][0]

    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)
    times = np.empty(n_steps)
    data = {r: np.empty(n_steps) for r in record}
    for k in range(n_steps):
        if not ex.step():
            raise RuntimeError(f"libcosim: step {k} failed")
        times[k] = ex.status().current_time * 1e-9
        for r in record:
            s, ref = var(r)
            data[r][k] = observer.last_real_values(s, [ref])[0]
    if abs(times[0] - step) > 1e-9:
        raise RuntimeError(f"libcosim stepped {times[0]} s, the package's step is not {step} s")
    out = {"time": times, **data}
    for ident in readback:
        inst, name = ident.split("::", 1)
        ref, ty = variables[inst][name]
        s = index[inst]
        if ty == 1:  # Integer
            out["readback:" + ident] = float(observer.last_integer_values(s, [ref])[0])
        else:
            out["readback:" + ident] = observer.last_real_values(s, [ref])[0]
    return out


if __name__ == "__main__":
    _main()
