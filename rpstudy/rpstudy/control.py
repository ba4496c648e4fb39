"""Active vibration control designed on the linear model (``python -m rpstudy control design``).

The design model is `fmu-build linearize`'s state-space model of RPSystem with the servo holding
its position (supply.mode = servo, the standstill before and after a move is the same
equilibrium), from the q current the servo adds to its speed loop (`servo.i_q_ff`) and the tip
force (`arm.F_tip`, the disturbance) to the root strain (`arm.strain_root`, the sensor) and the
tip deflection (`arm.w_tip`, the performance output). The steps (physics.md, "Active vibration
control"):

1. reduce the model by balanced truncation (python-control's ``balred``, slycot);
2. discretize it by zero-order hold at the controller's sample time ``T_s``;
3. put the drive's computation delay (one sample: the current the controller computes from
   the sample at t_k acts from t_{k+1}) and a second-order low-pass (the controller's own
   roll-off, which keeps its gain off the higher arm modes, whose frequencies the payload moves
   too) in front of the plant's input;
4. LQR on that discrete model (weight on the tip deflection, on the current) and a steady-state
   Kalman filter from the strain (process noise on the current and the tip force, sensor noise
   on the strain), in the current-estimator form;
5. the controller from the strain to the current as one discrete state-space system
   x[k+1] = A x[k] + B y[k], u[k] = C x[k]: strictly proper, the delay and the filter inside it.

The payload moves the arm's first mode from 18.6 Hz (empty) to 9.4 Hz (100 g): a controller
designed on the empty arm's model loses the mode. The design model is therefore the arm with a
payload of ``design_payload`` (28 g, the middle of that range in frequency), and the weights are
those a robustness scan over payload, arm stiffness and screw stiffness chose (the file records
them); `report` states the closed loop's poles at the design point, at the empty arm, and over
the payload and stiffness ranges, and the loop's classical margins.

PPF (positive position feedback on the strain) is the simple alternative:
g'' + 2 zeta_f w_f g' + w_f^2 g = w_f^2 eps, u = G_f w_f^2 g, discretized by Tustin, with the
same delay.

The controller file is JSON (``write``): the matrices, the sample time, the signals it reads and
drives, and what the design computed. `fmu-build controller FILE --out DIR` packs it as the
RPController FMU; `fmu-build build` packs the repository's default, designs/lqg.json.
"""

from __future__ import annotations

import dataclasses
import json
import os
import subprocess
import tempfile
from dataclasses import dataclass

import numpy as np

FORMAT = "rp-fmu controller design 1"
# What the controller reads and drives, named as the plant's variables it connects to.
SENSOR = "arm.strain_root"
ACTUATOR = "servo.i_q_ff"
DISTURBANCE = "arm.F_tip"
PERFORMANCE = "arm.w_tip"
# The drive's current limit (RPSystem's servo.i_max).
I_MAX = 10.0


class DesignError(Exception):
    """A design that cannot be made or written (bad input, a failed linearization)."""


@dataclass(frozen=True)
class Spec:
    """What a design is made from. Units: s, kg, A, N, m."""

    kind: str = "lqg"
    T_s: float = 1e-3
    # The plant point the model is linearized at: the servo holding, with this payload.
    design_payload: float = 0.028
    # Balanced truncation of the 15-state model to this order (12 is its minimal order from the
    # current and the tip force to the strain and the tip: the d-current loop and the
    # controller's integrators the current does not reach drop out).
    order: int = 12
    # LQR: the tip deflection weighted per mm, the strain (which sees the second mode much more
    # than the tip does) per 100 microstrain with q_strain, the current per A^2 with rho.
    rho: float = 1e-2
    tip_scale: float = 1e-3
    q_strain: float = 0.1
    strain_scale: float = 1e-4
    # Kalman filter: process noise variances on the current [A^2] and the tip force [N^2],
    # the strain sensor's standard deviation [1].
    w_current: float = 1.0
    w_force: float = 1.0
    v_strain: float = 1e-6
    # The controller's roll-off: a second-order low-pass at f_lp [Hz], damping zeta_lp.
    f_lp: float = 80.0
    zeta_lp: float = 0.7
    # PPF: filter frequency [Hz], damping and gain [A].
    f_ppf: float = 20.0
    zeta_ppf: float = 1.0
    g_ppf: float = 1.0e5
    # The output limit of the controller [A] (the drive's current limit).
    u_max: float = I_MAX


def _control():
    try:
        import control
    except ImportError as e:  # pragma: no cover - pinned in tests/requirements.txt
        raise DesignError(f"the design needs python-control (pip install control slycot): {e}") from None
    return control


# -- The plant ---------------------------------------------------------------------------------


def linearize(fmu_build: str, fmu: str, sets: dict[str, float]) -> dict[str, np.ndarray]:
    """`fmu-build linearize FMU --set supply.mode=5 --set NAME=VALUE... --out X.npz`, loaded."""
    if not os.path.isfile(fmu):
        raise DesignError(f"no FMU at {fmu}")
    with tempfile.TemporaryDirectory(prefix="rp-design-") as d:
        out = os.path.join(d, "lin.npz")
        args = [fmu_build, "linearize", fmu, "--set", "supply.mode=5"]
        for name, value in sets.items():
            args += ["--set", f"{name}={value!r}"]
        try:
            p = subprocess.run(args + ["--out", out], capture_output=True, text=True, timeout=300)
        except OSError as e:
            raise DesignError(f"cannot run {fmu_build}: {e}") from None
        if p.returncode != 0:
            raise DesignError(f"fmu-build linearize failed: {p.stderr.strip() or p.stdout.strip()}")
        with np.load(out) as z:
            return {k: z[k] for k in z.files}


def subsystem(z: dict, inputs: list[str], outputs: list[str]):
    """The linear model from `inputs` to `outputs` (by their public names)."""
    ct = _control()
    names_in, names_out = list(z["inputs"]), list(z["outputs"])
    try:
        i = [names_in.index(n) for n in inputs]
        o = [names_out.index(n) for n in outputs]
    except ValueError as e:
        raise DesignError(f"the linear model has no {e}") from None
    return ct.ss(z["A"], z["B"][:, i], z["C"][o, :], z["D"][np.ix_(o, i)])


def sampled_plant(z: dict, T_s: float):
    """The plant from the added current to the strain, sampled with a zero-order hold."""
    ct = _control()
    return ct.c2d(subsystem(z, [ACTUATOR], [SENSOR]), T_s, "zoh")


# -- The controllers ---------------------------------------------------------------------------


def _dss(T_s, A, B, C, D):
    ct = _control()
    return ct.ss(A, B, C, D, T_s)


def _input_chain(spec: Spec, with_filter: bool):
    """The low-pass (if `with_filter`) and the one-sample delay the controller's current passes
    through before it reaches the plant (both are inside the controller)."""
    ct = _control()
    delay = _dss(spec.T_s, np.zeros((1, 1)), np.eye(1), np.eye(1), np.zeros((1, 1)))
    if not with_filter:
        return delay
    w = 2 * np.pi * spec.f_lp
    lp = ct.c2d(ct.ss(ct.tf([w * w], [1.0, 2 * spec.zeta_lp * w, w * w])), spec.T_s, "zoh")
    return ct.series(lp, delay)


def lqg(spec: Spec, z: dict):
    """The LQG controller (strain -> current, the delay and the roll-off inside) for the linear
    model `z`."""
    from scipy.linalg import solve_discrete_are as dare

    ct = _control()
    full = subsystem(z, [ACTUATOR, DISTURBANCE], [SENSOR, PERFORMANCE])
    reduced = ct.balred(full, spec.order, method="truncate") if spec.order < full.nstates else full
    pd = ct.c2d(reduced, spec.T_s, "zoh")
    chain = _input_chain(spec, True)
    A, B, C, D = pd.A, pd.B, pd.C, pd.D
    Ach, Bch, Cch, Dch = chain.A, chain.B, chain.C, chain.D
    n, nch = A.shape[0], Ach.shape[0]
    # The design plant: the chain's output drives the current input; the tip force enters as
    # it is. States (plant, chain); inputs (the controller's current, the tip force).
    Aa = np.block([[A, B[:, :1] @ Cch], [np.zeros((nch, n)), Ach]])
    Bu = np.vstack([B[:, :1] @ Dch, Bch])
    Bw = np.vstack([B, np.zeros((nch, 2))])
    Ca = np.hstack([C, D[:, :1] @ Cch])
    Cy, Cz = Ca[:1], Ca[1:2]
    N = n + nch
    Q = (Cz.T @ Cz) / spec.tip_scale**2 + spec.q_strain * (Cy.T @ Cy) / spec.strain_scale**2 + 1e-9 * np.eye(N)
    R = np.array([[spec.rho]])
    P = dare(Aa, Bu, Q, R)
    K = np.linalg.solve(R + Bu.T @ P @ Bu, Bu.T @ P @ Aa)
    W = Bw @ np.diag([spec.w_current, spec.w_force]) @ Bw.T + 1e-24 * np.eye(N)
    V = np.array([[spec.v_strain**2]])
    S = dare(Aa.T, Cy.T, W, V)
    M = S @ Cy.T @ np.linalg.inv(Cy @ S @ Cy.T + V)
    eye = np.eye(N)
    # Current estimator: xhat[k|k] = xhat[k|k-1] + M (y - Cy xhat[k|k-1]), u_c = -K xhat[k|k].
    k_lqg = _dss(spec.T_s, (Aa - Bu @ K) @ (eye - M @ Cy), (Aa - Bu @ K) @ M, -K @ (eye - M @ Cy), -K @ M)
    return ct.series(k_lqg, chain)


def ppf(spec: Spec):
    """The PPF controller on the strain (Tustin), with the drive's delay."""
    ct = _control()
    w = 2 * np.pi * spec.f_ppf
    c = ct.tf([spec.g_ppf * w * w], [1.0, 2 * spec.zeta_ppf * w, w * w])
    cd = ct.c2d(ct.ss(c), spec.T_s, "tustin")
    return ct.series(cd, _input_chain(spec, False))


def strictly_proper(ctrl) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(A, B, C) of a discrete controller whose D is zero (the delay makes it so)."""
    if np.max(np.abs(ctrl.D)) > 0:
        raise DesignError("the controller has a direct feedthrough: its realization lacks the delay")
    return np.asarray(ctrl.A), np.asarray(ctrl.B), np.asarray(ctrl.C)


# -- The closed loop ---------------------------------------------------------------------------


def closed_loop_poles(z: dict, ctrl, T_s: float) -> np.ndarray:
    """The closed loop's poles (z-plane) of the sampled plant `z` with the controller."""
    pd = sampled_plant(z, T_s)
    A, B, C = pd.A, pd.B, pd.C
    Ak, Bk, Ck = strictly_proper(ctrl)
    acl = np.block([[A, B @ Ck], [Bk @ C, Ak]])
    return np.linalg.eigvals(acl)


def to_s(poles_z: np.ndarray, T_s: float) -> np.ndarray:
    """z-plane poles as their continuous equivalents s = ln(z) / T_s."""
    return np.log(poles_z.astype(complex)) / T_s


def arm_mode(poles_z: np.ndarray, T_s: float, f_max: float = 45.0) -> dict | None:
    """The least damped oscillatory pole below `f_max` Hz (the arm's first mode in the closed
    loop): its natural frequency [Hz], damping ratio, damped frequency [Hz]."""
    s = to_s(poles_z, T_s)
    osc = [p for p in s if p.imag > 1e-6 and abs(p) / (2 * np.pi) <= f_max]
    if not osc:
        return None
    p = min(osc, key=lambda x: -x.real / abs(x))
    return {"f_n": abs(p) / (2 * np.pi), "zeta": -p.real / abs(p), "f_d": p.imag / (2 * np.pi),
            "s": [p.real, p.imag]}


def open_loop_modes(z: dict) -> list[float]:
    """The natural frequencies [Hz] of the plant's oscillatory modes, lowest first."""
    s = np.linalg.eigvals(z["A"])
    return sorted(abs(p) / (2 * np.pi) for p in s if p.imag > 1e-6)


def assess(z: dict, ctrl, T_s: float) -> dict:
    """Stability (the largest pole magnitude), the arm mode of the closed loop, and the damping
    of the closed-loop pole nearest the arm's second mode (which the controller must not take
    the damping from)."""
    poles = closed_loop_poles(z, ctrl, T_s)
    radius = float(np.max(np.abs(poles)))
    mode = arm_mode(poles, T_s)
    f2 = open_loop_modes(z)[1]
    s = [p for p in to_s(poles, T_s) if p.imag > 1e-6]
    p2 = min(s, key=lambda p: abs(abs(p) / (2 * np.pi) - f2))
    second = {"f_n": abs(p2) / (2 * np.pi), "zeta": -p2.real / abs(p2), "f_open": f2}
    return {"stable": radius < 1.0, "radius": radius, "arm": mode, "second_mode": second}


def loop_margins(z: dict, ctrl, T_s: float) -> dict:
    """Gain and phase margins of the loop broken at the current (negative-feedback convention:
    the loop gain is -K G)."""
    ct = _control()
    pd = sampled_plant(z, T_s)
    loop = -ct.series(pd, ctrl)
    gm, pm, wcg, wcp = ct.stability_margins(loop)[:4]
    return {"gain_margin": float(gm), "gain_margin_dB": float(20 * np.log10(gm)) if gm > 0 and np.isfinite(gm) else None,
            "phase_margin_deg": float(pm), "f_gain_crossover_Hz": float(wcp / (2 * np.pi)),
            "f_phase_crossover_Hz": float(wcg / (2 * np.pi))}


# -- The design --------------------------------------------------------------------------------

# Payload [kg], arm Young's modulus and screw stiffness as factors of the defaults: the points of
# the robustness table (the Monte Carlo's box: 0-100 g, E +-15 %, K +-20 %).
ROBUSTNESS_GRID = [(m, e, k) for m in (0.0, 0.025, 0.05, 0.075, 0.1) for e in (0.85, 1.0, 1.15) for k in (0.8, 1.0, 1.2)]
ARM_E = 25.24e9
SCREW_K = 80.0


def plant_sets(m_tip: float, e_scale: float = 1.0, k_scale: float = 1.0) -> dict[str, float]:
    """The parameter values of a plant point, by name (only those that differ from the defaults)."""
    sets = {}
    if m_tip:
        sets["arm.m_tip"] = m_tip
    if e_scale != 1.0:
        sets["arm.E"] = ARM_E * e_scale
    if k_scale != 1.0:
        sets["screw.K"] = SCREW_K * k_scale
    return sets


def design(spec: Spec, fmu: str, fmu_build: str, robustness: bool = True) -> dict:
    """Designs the controller `spec.kind` and states its closed loop: the design file's content."""
    if spec.kind not in ("lqg", "ppf"):
        raise DesignError(f"unknown controller kind {spec.kind!r}: lqg or ppf")
    ct = _control()
    z_design = linearize(fmu_build, fmu, plant_sets(spec.design_payload))
    ctrl = lqg(spec, z_design) if spec.kind == "lqg" else ppf(spec)
    A, B, C = strictly_proper(ctrl)
    z_empty = linearize(fmu_build, fmu, {})
    nominal = assess(z_empty, ctrl, spec.T_s)
    out = {
        "format": FORMAT,
        "name": spec.kind,
        "description": ("LQG on the root strain with the drive's one-sample delay and an "
                        f"{spec.f_lp:g} Hz roll-off, designed at a {1000 * spec.design_payload:g} g payload"
                        if spec.kind == "lqg" else
                        f"positive position feedback on the root strain at {spec.f_ppf:g} Hz with the drive's one-sample delay"),
        "T_s": spec.T_s,
        "inputs": [{"name": SENSOR, "unit": "1"}],
        "outputs": [{"name": ACTUATOR, "unit": "A"}],
        "u_max": spec.u_max,
        "A": A.tolist(),
        "B": B.tolist(),
        "C": C.tolist(),
        "plant": {
            "model": "RPSystem",
            "operating_point": "supply.mode = servo, holding at standstill",
            "design_set": plant_sets(spec.design_payload),
            "reduced_order": spec.order if spec.kind == "lqg" else None,
        },
        "spec": dataclasses.asdict(spec),
        "closed_loop": {
            "empty_arm": nominal,
            "design_point": assess(z_design, ctrl, spec.T_s),
            "poles_empty_arm": [[p.real, p.imag] for p in closed_loop_poles(z_empty, ctrl, spec.T_s)],
        },
        "margins": loop_margins(z_empty, ctrl, spec.T_s),
        "generator": f"rpstudy control design (python-control {ct.__version__})",
    }
    if robustness:
        rows = []
        for m, e, k in ROBUSTNESS_GRID:
            a = assess(linearize(fmu_build, fmu, plant_sets(m, e, k)), ctrl, spec.T_s)
            rows.append({"m_tip": m, "E_scale": e, "K_scale": k, "stable": a["stable"], "radius": a["radius"],
                         "zeta": a["arm"]["zeta"] if a["arm"] else None,
                         "f_n": a["arm"]["f_n"] if a["arm"] else None,
                         "zeta_second": a["second_mode"]["zeta"]})
        out["robustness"] = {
            "grid": rows,
            "min_zeta": min((r["zeta"] for r in rows if r["zeta"] is not None), default=None),
            "min_zeta_second": min(r["zeta_second"] for r in rows),
            "all_stable": all(r["stable"] for r in rows),
            "payload_margin_kg": payload_margin(ctrl, spec, fmu, fmu_build),
            "stiffness_margin": stiffness_margin(ctrl, spec, fmu, fmu_build),
        }
    return out


def _scan(ctrl, spec: Spec, fmu: str, fmu_build: str, points, sets_of) -> float | None:
    """The last of `points` (in order) up to which the closed loop stays stable with a damping
    ratio of at least 0.1; None if the first fails."""
    last = None
    for p in points:
        a = assess(linearize(fmu_build, fmu, sets_of(p)), ctrl, spec.T_s)
        if not (a["stable"] and a["arm"] and a["arm"]["zeta"] >= 0.1):
            return last
        last = p
    return last


def payload_margin(ctrl, spec: Spec, fmu: str, fmu_build: str) -> float | None:
    """The largest payload [kg] (in 10 g steps to 300 g) up to which the empty-arm-stiffness
    loop keeps a damping ratio of at least 0.1."""
    return _scan(ctrl, spec, fmu, fmu_build, [i * 0.01 for i in range(31)], lambda m: plant_sets(m))


def stiffness_margin(ctrl, spec: Spec, fmu: str, fmu_build: str) -> dict:
    """The range of the arm's Young's modulus (factors, in 5 % steps from 1 to 0.5 and to 2) over
    which the empty arm's loop keeps a damping ratio of at least 0.1."""
    down = _scan(ctrl, spec, fmu, fmu_build, [1 - 0.05 * i for i in range(11)], lambda e: plant_sets(0.0, e))
    up = _scan(ctrl, spec, fmu, fmu_build, [1 + 0.05 * i for i in range(21)], lambda e: plant_sets(0.0, e))
    return {"E_scale_min": down, "E_scale_max": up}


def write(design_: dict, path: str) -> None:
    """Writes the design as JSON (every float as Python's repr, so the file reads back exactly)."""
    with open(path, "w") as f:
        json.dump(design_, f, indent=1)
        f.write("\n")


def read(path: str) -> dict:
    """Reads a design file and checks its shape."""
    with open(path) as f:
        d = json.load(f)
    if d.get("format") != FORMAT:
        raise DesignError(f"{path} is not a controller design ({FORMAT!r})")
    A, B, C = (np.asarray(d[k], dtype=float) for k in ("A", "B", "C"))
    n = A.shape[0]
    if A.shape != (n, n) or B.shape != (n, len(d["inputs"])) or C.shape != (len(d["outputs"]), n):
        raise DesignError(f"{path}: the matrices' shapes do not match the signals")
    return d


def summary(d: dict) -> str:
    """What a design states, as text."""
    lines = [f"{d['name']}: {d['description']}", f"  T_s = {d['T_s']} s, {len(d['A'])} states, "
             f"reads {', '.join(i['name'] for i in d['inputs'])}, drives {', '.join(o['name'] for o in d['outputs'])}"]
    for label, key in (("empty arm", "empty_arm"), ("design point", "design_point")):
        a = d["closed_loop"][key]
        arm = a["arm"]
        lines.append(f"  {label}: stable {a['stable']} (largest |z| {a['radius']:.4f}); arm mode "
                     f"{arm['f_n']:.2f} Hz, damping {arm['zeta']:.3f}; second mode {a['second_mode']['f_n']:.1f} Hz, "
                     f"damping {a['second_mode']['zeta']:.4f}" if arm else f"  {label}: no arm mode")
    m = d["margins"]
    lines.append(f"  margins (empty arm): gain {m['gain_margin_dB'] and round(m['gain_margin_dB'], 1)} dB at "
                 f"{m['f_phase_crossover_Hz']:.1f} Hz, phase {m['phase_margin_deg']:.1f} deg at {m['f_gain_crossover_Hz']:.1f} Hz")
    r = d.get("robustness")
    if r:
        lines.append(f"  robustness over payload 0-100 g, E x0.85-1.15, screw K x0.8-1.2: all stable {r['all_stable']}, "
                     f"least damping {r['min_zeta']:.3f} (second mode {r['min_zeta_second']:.4f}); damping >= 0.1 up to "
                     f"{r['payload_margin_kg']} kg payload and "
                     f"E x{r['stiffness_margin']['E_scale_min']}..x{r['stiffness_margin']['E_scale_max']}")
    return "\n".join(lines)


def main(a) -> int:
    """`python -m rpstudy control design` (see cli.py)."""
    spec = Spec(kind=a.kind, T_s=a.ts)
    d = design(spec, a.fmu, a.fmu_build, robustness=not a.no_robustness)
    write(d, a.out)
    print(summary(d))
    print(f"wrote {a.out}")
    return 0
