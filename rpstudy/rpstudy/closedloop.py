"""The vibration controller's Monte Carlo on Dask (``python -m rpstudy control montecarlo``):
RPSystem with the servo and RPController in a plain FMPy loop (the Jacobi master of
`fmu-build loop`: the controller's inputs from the plant's outputs of their names, its outputs
to the plant's inputs, every T_s), one sample per plant drawn from payload 0-100 g, arm E +-15 %
and screw stiffness +-20 % (uniform), the controller the one in the FMU (designed without
knowing the sample).

Each sample runs two experiments:

- a tip hammer (arm.F_tip = 2 N for 2 ms at 50 ms) with the servo holding: the closed loop's
  poles identified from the tip's decay by the matrix-pencil method; the first mode's damping is
  the least damped identified pole between 3 and 45 Hz that carries at least 2 % of the decay;
  a sample is stable when no identified pole grows and the tip's last 50 ms stay below a
  quarter of its peak;
- the 100 mm move (trapezoid, 0.2 m/s, 2 m/s^2), unshaped: the residual vibration, the peak
  tip over 0.5 s after the command's end.

The plugin sends both FMUs' bytes to every worker, which extracts them once and keeps one pair
of FMPy instances (reset between samples)."""

from __future__ import annotations

import hashlib
import json
import math
import os
import shutil
import threading
import time
import zipfile
from dataclasses import dataclass

import numpy as np
from distributed.diagnostics.plugin import WorkerPlugin

T_S = 1e-3
HAMMER = (2.0, 0.05, 0.002)  # N, s, s
HAMMER_STOP = 0.6
MOVE = {"supply.mode": 5, "servo.distance": 0.1, "servo.v_max": 0.2, "servo.a_max": 2.0}
MOVE_STOP = 1.3
WINDOW = 0.5
ARM_E = 25.24e9
SCREW_K = 80.0
# The Monte Carlo's box: payload [kg], arm E and screw K as factors of their defaults.
BOX = {"arm.m_tip": (0.0, 0.1), "E_scale": (0.85, 1.15), "K_scale": (0.8, 1.2)}


def draw(n: int, seed: int) -> list[dict[str, float]]:
    """`n` samples of the box, uniform, from `seed`."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        m = float(rng.uniform(*BOX["arm.m_tip"]))
        e = float(rng.uniform(*BOX["E_scale"]))
        k = float(rng.uniform(*BOX["K_scale"]))
        out.append({"arm.m_tip": m, "arm.E": ARM_E * e, "screw.K": SCREW_K * k})
    return out


def matrix_pencil(y: np.ndarray, dt: float, order: int) -> tuple[np.ndarray, np.ndarray]:
    """The continuous poles s = ln(z) / dt of `y` by the matrix-pencil method of `order`
    (Hua and Sarkar 1990) and each pole's share of the signal (the least-squares amplitudes of
    its exponential, normalised to sum 1)."""
    n = len(y)
    lag = n // 2
    y1 = np.array([y[i:i + lag] for i in range(n - lag)])
    y2 = np.array([y[i + 1:i + 1 + lag] for i in range(n - lag)])
    u, s, vt = np.linalg.svd(y1, full_matrices=False)
    m = min(order, lag)
    a = np.diag(1.0 / s[:m]) @ u[:, :m].T @ y2 @ vt[:m].T
    z = np.linalg.eigvals(a)
    v = np.vander(z, n, increasing=True).T
    amp, *_ = np.linalg.lstsq(v, y.astype(complex), rcond=None)
    share = np.abs(amp) / max(np.sum(np.abs(amp)), 1e-300)
    return np.log(z.astype(complex)) / dt, share


def first_mode(t: np.ndarray, w: np.ndarray, t0: float, length: float = 0.2) -> dict:
    """The first mode of the decay of `w` after `t0`: the least damped identified pole between
    3 and 45 Hz with at least 2 % of the signal, and whether any identified pole grows."""
    sel = (t >= t0) & (t < t0 + length)
    y = w[sel]
    scale = np.max(np.abs(y))
    if not scale > 0:
        return {"f_n": math.nan, "zeta": math.nan, "growing": False}
    poles, share = matrix_pencil(y / scale, T_S, 12)
    cand = [(abs(p) / (2 * np.pi), -p.real / abs(p), sh) for p, sh in zip(poles, share)
            if p.imag > 0 and 3.0 <= abs(p) / (2 * np.pi) <= 45.0 and sh >= 0.02]
    growing = any(p.real > 0 and sh >= 0.01 for p, sh in zip(poles, share) if abs(p) > 0)
    if not cand:
        return {"f_n": math.nan, "zeta": math.nan, "growing": growing}
    f, z, _ = min(cand, key=lambda c: c[1])
    return {"f_n": f, "zeta": z, "growing": growing}


class LoopRunner:
    """An extracted plant and controller and one FMPy instance of each, reset between samples."""

    def __init__(self, plant_dir: str, ctrl_dir: str):
        from fmpy import read_model_description

        self.dirs = {"plant": plant_dir, "ctrl": ctrl_dir}
        self.md = {k: read_model_description(d) for k, d in self.dirs.items()}
        self.vars = {k: {v.name: v for v in md.modelVariables} for k, md in self.md.items()}
        self.reads = [v.name for v in self.md["ctrl"].modelVariables if v.causality == "input"]
        self.drives = [v.name for v in self.md["ctrl"].modelVariables if v.causality == "output"]
        self.inst = {}

    def _instances(self):
        from fmpy.fmi2 import FMU2Slave

        if not self.inst:
            for k, md in self.md.items():
                s = FMU2Slave(guid=md.guid, unzipDirectory=self.dirs[k],
                              modelIdentifier=md.coSimulation.modelIdentifier, instanceName=k)
                s.instantiate()
                self.inst[k] = s
        else:
            for s in self.inst.values():
                s.reset()
        return self.inst

    def _vr(self, k: str, name: str) -> int:
        return self.vars[k][name].valueReference

    def loop(self, values: dict, stop: float, hammer: bool, record: list[str]) -> dict:
        """One closed-loop run of `stop` s with the plant's `values`; records `record` (plant
        outputs, or the controller's outputs by their names) at every T_s."""
        inst = self._instances()
        for s in inst.values():
            s.setupExperiment(startTime=0.0, stopTime=stop)
        plant, ctrl = inst["plant"], inst["ctrl"]
        for name, value in values.items():
            v = self.vars["plant"][name]
            if v.type == "Real":
                plant.setReal([v.valueReference], [float(value)])
            else:
                plant.setInteger([v.valueReference], [int(value)])
        for s in inst.values():
            s.enterInitializationMode()
            s.exitInitializationMode()
        reads = [(self._vr("plant", n), self._vr("ctrl", n)) for n in self.reads]
        drives = [(self._vr("ctrl", n), self._vr("plant", n)) for n in self.drives]
        rec = [(("ctrl", self._vr("ctrl", n)) if n in self.drives else ("plant", self._vr("plant", n)))
               for n in record]
        f_tip = self._vr("plant", "arm.F_tip")
        n = int(round(stop / T_S))
        out = np.empty((n + 1, len(record)))
        for k in range(n + 1):
            t = k * T_S
            for src, dst in reads:
                ctrl.setReal([dst], plant.getReal([src]))
            for src, dst in drives:
                plant.setReal([dst], ctrl.getReal([src]))
            if hammer:
                on = HAMMER[1] - 1e-9 <= t < HAMMER[1] + HAMMER[2] - 1e-9
                plant.setReal([f_tip], [HAMMER[0] if on else 0.0])
            for j, (who, vr) in enumerate(rec):
                out[k, j] = inst[who].getReal([vr])[0]
            if k < n:
                plant.doStep(currentCommunicationPoint=t, communicationStepSize=T_S)
                ctrl.doStep(currentCommunicationPoint=t, communicationStepSize=T_S)
        result = {"time": np.arange(n + 1) * T_S}
        result.update({name: out[:, j] for j, name in enumerate(record)})
        return result

    def sample(self, values: dict) -> dict:
        """The hammer and the move of one plant sample: the first mode's pole, stability,
        residual vibration, peak currents."""
        row = dict(values)
        t0 = time.perf_counter()
        try:
            h = self.loop({"supply.mode": 5, "servo.distance": 0.0, **values}, HAMMER_STOP, True,
                          ["arm.w_tip", "servo.i_q_ff", "motor.i_q"])
            mode = first_mode(h["time"], h["arm.w_tip"], HAMMER[1] + HAMMER[2] + 0.01)
            w = np.abs(h["arm.w_tip"])
            decayed = np.max(w[h["time"] > HAMMER_STOP - 0.05]) < 0.25 * np.max(w)
            mv = self.loop({**MOVE, **values}, MOVE_STOP, False,
                           ["arm.w_tip", "servo.x_cmd", "servo.i_q_ff", "motor.i_q"])
            x_cmd = mv["servo.x_cmd"]
            moving = np.nonzero(np.abs(x_cmd - x_cmd[-1]) > 1e-12)[0]
            end = mv["time"][moving[-1]] if len(moving) else 0.0
            win = (mv["time"] >= end) & (mv["time"] <= end + WINDOW)
            row.update({
                "status": "OK",
                "f_n": mode["f_n"],
                "zeta": mode["zeta"],
                "stable": bool(decayed and not mode["growing"] and np.all(np.isfinite(w))),
                "residual": float(np.max(np.abs(mv["arm.w_tip"][win]))),
                "i_ff_peak": float(max(np.max(np.abs(h["servo.i_q_ff"])), np.max(np.abs(mv["servo.i_q_ff"])))),
                "i_ff_hammer": float(np.max(np.abs(h["servo.i_q_ff"]))),
                "i_ff_move": float(np.max(np.abs(mv["servo.i_q_ff"]))),
                "i_peak": float(max(np.max(np.abs(h["motor.i_q"])), np.max(np.abs(mv["motor.i_q"])))),
            })
        except Exception as e:  # a failed sample is a row with its reason
            row.update({"status": f"{type(e).__name__}: {e}", "stable": False})
        row["seconds"] = time.perf_counter() - t0
        return row


# -- Dask ----------------------------------------------------------------------------------

_RUNNERS: dict[str, tuple[threading.Lock, LoopRunner]] = {}


def _digest(*blobs: bytes) -> str:
    h = hashlib.sha256()
    for b in blobs:
        h.update(hashlib.sha256(b).digest())
    return h.hexdigest()[:16]


class LoopPlugin(WorkerPlugin):
    """Sends the plant's and the controller's bytes to every worker; extracts them once. (A
    module-level class: a class made inside a function would be pickled with a copy of this
    module's globals, and its setup would fill that copy's table.)"""

    idempotent = True

    def __init__(self, plant: bytes, ctrl: bytes):
        self.plant, self.ctrl = plant, ctrl
        self.digest = _digest(plant, ctrl)
        self.name = f"rpstudy-loop-{self.digest}"

    def setup(self, worker):
        if self.digest in _RUNNERS:
            return
        root = os.path.join(worker.local_directory, self.name)
        dirs = []
        for tag, data in (("plant", self.plant), ("ctrl", self.ctrl)):
            d = os.path.join(root, tag)
            os.makedirs(d, exist_ok=True)
            archive = os.path.join(root, f"{tag}.fmu")
            with open(archive, "wb") as f:
                f.write(data)
            with zipfile.ZipFile(archive) as z:
                z.extractall(d)
            dirs.append(d)
        _RUNNERS[self.digest] = (threading.Lock(), LoopRunner(*dirs))

    def teardown(self, worker):
        if _RUNNERS.pop(self.digest, None) is not None:
            shutil.rmtree(os.path.join(worker.local_directory, self.name), ignore_errors=True)


def run_batch(digest: str, batch: list[tuple[int, dict]]) -> list[tuple[int, dict]]:
    """The task: the samples of `batch` on this worker's runner, in order."""
    entry = _RUNNERS.get(digest)
    if entry is None:
        raise RuntimeError(f"this worker has no loop {digest}: the plugin did not run")
    lock, runner = entry
    with lock:
        return [(i, runner.sample(values)) for i, values in batch]


@dataclass
class Outcome:
    rows: list[dict]
    seconds: float


def run(client, plant: str, controller: str, samples: list[dict], batch: int = 4) -> Outcome:
    """Runs every sample on the cluster of `client`; rows in sample order."""
    with open(plant, "rb") as f:
        pb = f.read()
    with open(controller, "rb") as f:
        cb = f.read()
    plugin = LoopPlugin(pb, cb)
    client.register_plugin(plugin)
    t0 = time.perf_counter()
    tasks = [list(enumerate(samples))[i:i + batch] for i in range(0, len(samples), batch)]
    futures = client.map(run_batch, [plugin.digest] * len(tasks), tasks, pure=False)
    rows: list[dict | None] = [None] * len(samples)
    for fut in futures:
        for i, row in fut.result():
            rows[i] = row
    return Outcome([r for r in rows if r is not None], time.perf_counter() - t0)


def summarize(rows: list[dict], seed: int, seconds: float, workers: int) -> dict:
    """The Monte Carlo's numbers: stable count and fraction, first-mode damping, residual."""
    ok = [r for r in rows if r.get("status") == "OK"]
    stable = [r for r in ok if r["stable"]]
    zetas = np.array([r["zeta"] for r in ok if np.isfinite(r["zeta"])])
    res = np.array([r["residual"] for r in ok])
    worst = min(ok, key=lambda r: r["zeta"] if np.isfinite(r["zeta"]) else -1, default=None)
    return {
        "samples": len(rows),
        "failed": len(rows) - len(ok),
        "stable": len(stable),
        "stable_fraction": len(stable) / max(len(rows), 1),
        "zeta_min": float(zetas.min()) if len(zetas) else None,
        "zeta_median": float(np.median(zetas)) if len(zetas) else None,
        "zeta_max": float(zetas.max()) if len(zetas) else None,
        "residual_max": float(res.max()) if len(res) else None,
        "residual_median": float(np.median(res)) if len(res) else None,
        "i_ff_peak_max": float(max(r["i_ff_peak"] for r in ok)) if ok else None,
        "i_ff_hammer_max": float(max(r["i_ff_hammer"] for r in ok)) if ok else None,
        "i_ff_move_max": float(max(r["i_ff_move"] for r in ok)) if ok else None,
        "saturated_moves": sum(r["i_ff_move"] >= 0.999 * 10.0 for r in ok),
        "i_peak_max": float(max(r["i_peak"] for r in ok)) if ok else None,
        "worst_sample": worst,
        "box": BOX,
        "seed": seed,
        "workers": workers,
        "seconds": seconds,
    }


def main(a) -> int:
    """`python -m rpstudy control montecarlo` (see cli.py)."""
    from rpstudy.cluster import connect
    from rpstudy.design import workers_of

    for p in (a.plant, a.controller):
        if not os.path.isfile(p):
            raise SystemExit(f"error: no FMU at {p}")
    samples = draw(a.samples, a.seed)
    client, cluster = connect(a.scheduler, a.connect_timeout)
    try:
        workers = len(client.scheduler_info()["workers"])
        o = run(client, a.plant, a.controller, samples, a.batch)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    summary = summarize(o.rows, a.seed, o.seconds, workers or (workers_of(a.scheduler) or 0))
    with open(a.out, "w") as f:
        json.dump(summary, f, indent=1)
        f.write("\n")
    if a.csv:
        keys = ["arm.m_tip", "arm.E", "screw.K", "status", "stable", "f_n", "zeta", "residual",
                "i_ff_hammer", "i_ff_move", "i_peak", "seconds"]
        with open(a.csv, "w") as f:
            f.write(",".join(keys) + "\n")
            for r in o.rows:
                f.write(",".join(str(r.get(k, "")) for k in keys) + "\n")
    print(f"{summary['samples']} samples in {o.seconds:.1f} s on {summary['workers']} workers: "
          f"{summary['stable']} stable ({100 * summary['stable_fraction']:.1f} %), damping min "
          f"{summary['zeta_min']:.3f} median {summary['zeta_median']:.3f}, residual max "
          f"{1e6 * summary['residual_max']:.1f} um")
    print(f"wrote {a.out}")
    return 0
