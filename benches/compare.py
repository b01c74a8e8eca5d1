"""robowalk against the same jobs done in plain numpy and in Pinocchio (see benches/README.md).

The numpy side is written the way a competent numpy user would write the HMIL job of
docs/model.md §6–10: the design-free per-sample data (O and E kinematics, the pelvis and foot
origins, the knee torques without the robot and their linear map from the robot's loads)
are computed ONCE from robowalk's public per-sample outputs, outside every timed region;
then the J₃ cost (robot IK by two circles, Θ̇/Θ̈, both legs' dynamics with the control law,
the knee torques through the map, the constraints of §9) is vectorized over particles ×
samples, and a global-best PSO with Deb's rules (§10) drives it.

Before anything is timed, the numpy J₃ (cost and violation) is checked against
``robowalk.AugmentedModel.evaluate`` on random designs, and robowalk's RNEA against
``pinocchio.rnea`` on every sample of the walk.

Run from the repository root, with robowalk built (``maturin develop --release``) and numpy
and Pinocchio installed::

    python benches/compare.py [--json results.json] [--quick]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

import robowalk
from robowalk import _core
from robowalk.optimize import PAPER_SWARM

# PSO defaults (docs/model.md §10) and the paper's problem size.
PARTICLES = 500
ITERATIONS = 100
# robowalk.optimize at the paper's size with the paper's PSO (one swarm, no polish; the
# library's default search is larger).
PAPER = dict(iterations=ITERATIONS, **PAPER_SWARM)
INERTIA = 0.7298
COGNITIVE = 1.49618
SOCIAL = 1.49618
V_CLAMP = 0.2
V_INIT = 0.1
LOWER = np.array([0.25, 0.25, 0.15, np.radians(10.0)])
UPPER = np.array([0.65, 0.75, 0.55, np.radians(50.0)])

# Device and constraints (docs/model.md §5, §7, §9 defaults).
THETA_R = np.radians(30.0)
M1, M2 = 3.0, 1.0
P_SUPPORT = 0.33
E_LOCAL = (0.05, 0.0)
REACH_SCALE = 0.01
LL1_MIN, LL1_SCALE = 0.20, 0.01
THETA2_MIN, THETA2_SCALE = np.radians(15.0), np.radians(1.0)
TM_MIN, TM_SCALE = 8.0, 1.0


# --------------------------------------------------------------------------------------
# Timing helpers


def best_of(fn: Callable[[], Any], repeats: int) -> float:
    """The fastest of ``repeats`` wall-clock runs of ``fn`` (s), after one warm-up call."""
    return best_run(fn, repeats)[0]


def best_run(fn: Callable[[], Any], repeats: int) -> tuple[float, Any]:
    """The fastest of ``repeats`` runs of ``fn`` (after one warm-up call): (seconds, its result).

    The minimum is the least disturbed run: this machine is shared, and interference only
    ever adds time.
    """
    fn()
    best: tuple[float, Any] = (np.inf, None)
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        t = time.perf_counter() - t0
        if t < best[0]:
            best = (t, out)
    return best


# --------------------------------------------------------------------------------------
# The numpy HMIL problem


@dataclass
class WindowData:
    """Design-free per-sample data of the window (each array's first axis: samples)."""

    o: np.ndarray  # (S, 6): O position, velocity, acceleration (ground)
    e: np.ndarray  # (2, S, 6): E_L, E_R likewise
    origins: np.ndarray  # (3, S, 2): pelvis, left-foot, right-foot body origins
    knee_tau0: np.ndarray  # (2, S): knee torques (left, right) without the robot
    knee_map: np.ndarray  # (2, S, 9): their linear map from the robot's three wrenches
    gravity: np.ndarray  # (2,)
    target: float  # p W (N)


def precompute(model: robowalk.HumanModel, gait: robowalk.Gait, o_local: np.ndarray) -> WindowData:
    """The per-sample data of the left-SSP window, from robowalk's public per-sample outputs.

    The knee-torque map is found by probing the SSP contact solve
    (``_core.Model.single_support``, docs/model.md §3.5) with one unit wrench at a time about each
    body origin (pelvis, left foot, right foot): the response is linear in the loads.
    """
    idx = gait.window("SSP_L")
    q, qd, qdd = (np.ascontiguousarray(a[idx]) for a in (gait.q, gait.qd, gait.qdd))
    sides = model.sides
    o = model.point_kinematics(sides.pelvis, o_local, q, qd, qdd)
    e = np.stack([model.point_kinematics(f, E_LOCAL, q, qd, qdd) for f in sides.feet])
    poses = model.body_poses(q)
    bodies = (sides.pelvis, *sides.feet)
    origins = np.stack([poses[b][:, :2] for b in bodies])
    core: _core.Model = model._core
    nb = int(core.body_count)
    body_index = [model.body_index(b) for b in bodies]
    stance = [model.body_index(sides.feet[0])] * len(idx)
    knees = [model.coordinate_index(k) for k in sides.knees]

    def knee_torques(loads: np.ndarray | None) -> np.ndarray:
        out = core.single_support(q, qd, qdd, stance, (0.0, 0.0), loads)
        return out[:, knees].T  # (2, S)

    tau0 = knee_torques(None)
    scale = 1000.0  # large probes: the subtraction below loses less to round-off
    knee_map = np.empty((2, len(idx), 9))
    for i in range(9):
        which, comp = divmod(i, 3)
        w = np.zeros((len(idx), 3))
        w[:, comp] = scale
        # A wrench (n about the body origin p, F) is (n + p × F, F) about the ground origin.
        p = origins[which]
        w[:, 0] += p[:, 0] * w[:, 2] - p[:, 1] * w[:, 1]
        loads = np.zeros((len(idx), nb, 3))
        loads[:, body_index[which], :] = w
        knee_map[:, :, i] = (knee_torques(loads) - tau0) / scale
    return WindowData(
        o=o,
        e=e,
        origins=origins,
        knee_tau0=tau0,
        knee_map=knee_map,
        gravity=model.gravity,
        target=P_SUPPORT * model.weight,
    )


def cross(ax, ay, bx, by):
    return ax * by - ay * bx


def leg_kinematics(lu, r, o, e):
    """Two-circle IK and rates of one leg for every (particle, sample) (docs/model.md §6).

    ``lu`` is the design's L (upper link, O→K) and ``r`` its lower link (K→E), each ``(P, 1)``.
    """
    dx, dy = e[None, :, 0] - o[None, :, 0], e[None, :, 1] - o[None, :, 1]
    p2 = dx * dx + dy * dy
    p = np.sqrt(p2)
    shortfall = np.maximum(p - (lu + r), 0.0) + np.maximum(np.abs(lu - r) - p, 0.0)
    inv_p = 1.0 / p
    a = (lu * lu - r * r + p2) * 0.5 * inv_p
    h = np.sqrt(np.maximum(lu * lu - a * a, 0.0))
    kx, ky = (dx * a - dy * h) * inv_p, (dy * a + dx * h) * inv_p
    e1x, e1y = kx / lu, ky / lu
    e2x, e2y = (dx - kx) / r, (dy - ky) / r
    s2 = cross(e1x, e1y, e2x, e2y)
    c2 = e1x * e2x + e1y * e2y
    inv_ls, inv_rs = 1.0 / (lu * s2), 1.0 / (r * s2)
    wx, wy = e[None, :, 2] - o[None, :, 2], e[None, :, 3] - o[None, :, 3]
    w1 = (wx * e2x + wy * e2y) * inv_ls
    w12 = -(wx * e1x + wy * e1y) * inv_rs
    zx = e[None, :, 4] - o[None, :, 4] + e1x * (lu * w1 * w1) + e2x * (r * w12 * w12)
    zy = e[None, :, 5] - o[None, :, 5] + e1y * (lu * w1 * w1) + e2y * (r * w12 * w12)
    a1 = (zx * e2x + zy * e2y) * inv_ls
    a12 = -(zx * e1x + zy * e1y) * inv_rs
    return dict(
        shortfall=shortfall, e1=(e1x, e1y), e2=(e2x, e2y), c2=c2, w1=w1, a1=a1, a12=a12, d=(dx, dy)
    )


def leg_geometry(x: np.ndarray) -> dict[str, np.ndarray]:
    """Per-design link geometry and mass model (docs/model.md §5), each ``(P, 1)``."""
    lu, r, big_r, th = (x[:, i : i + 1] for i in range(4))
    b1x, b1y = np.cos(th) * big_r, -np.sin(th) * big_r
    b2x, b2y = np.cos(th + THETA_R) * big_r, -np.sin(th + THETA_R) * big_r
    ll1 = np.sqrt(lu * lu + big_r * big_r - 2.0 * lu * big_r * np.cos(th))
    ll2 = np.sqrt(lu * lu + big_r * big_r - 2.0 * lu * big_r * np.cos(th + THETA_R))
    total = ll1 + ll2
    m_a, m_b = M1 * ll1 / total, M1 * ll2 / total
    mid_a = ((lu + b1x) * 0.5, b1y * 0.5)
    mid_b = ((lu + b2x) * 0.5, b2y * 0.5)
    gx = (m_a * mid_a[0] + m_b * mid_b[0]) / M1
    gy = (m_a * mid_a[1] + m_b * mid_b[1]) / M1
    i1 = m_a * (ll1 * ll1 / 12.0 + (mid_a[0] - gx) ** 2 + (mid_a[1] - gy) ** 2) + m_b * (
        ll2 * ll2 / 12.0 + (mid_b[0] - gx) ** 2 + (mid_b[1] - gy) ** 2
    )
    return dict(l=lu, r=r, ll1=ll1, g1x=gx, g1y=gy, i1=i1, i2=M2 * r * r / 12.0)


def leg_forces(geo, k, o, e, g, target=None):
    """One leg's knee force, motor torque, ankle force and seat force (docs/model.md §7).

    ``target`` None: free leg (Tm = 0); else the leg's vertical seat force on the user.
    """
    lu, r = geo["l"], geo["r"]
    e1x, e1y = k["e1"]
    e2x, e2y = k["e2"]
    e1px, e1py = -e1y, e1x
    w2 = k["w1"] * k["w1"]
    dd1x, dd1y = e1px * k["a1"] - e1x * w2, e1py * k["a1"] - e1y * w2
    dd1px, dd1py = -e1x * k["a1"] - e1px * w2, -e1y * k["a1"] - e1py * w2
    oax, oay = o[None, :, 4], o[None, :, 5]
    ag1x = oax + dd1x * geo["g1x"] + dd1px * geo["g1y"]
    ag1y = oay + dd1y * geo["g1x"] + dd1py * geo["g1y"]
    ag2x = (oax + dd1x * lu + e[None, :, 4]) * 0.5
    ag2y = (oay + dd1y * lu + e[None, :, 5]) * 0.5
    g1rx, g1ry = e1x * geo["g1x"] + e1px * geo["g1y"], e1y * geo["g1x"] + e1py * geo["g1y"]
    upx, upy = ag1x - g[0], ag1y - g[1]
    lox, loy = ag2x - g[0], ag2y - g[1]
    c1 = geo["i1"] * k["a1"] + M1 * cross(g1rx, g1ry, upx, upy)
    c2 = geo["i2"] * k["a12"] - 0.5 * r * M2 * cross(e2x, e2y, lox, loy)
    u1x, u1y = e1x * lu, e1y * lu
    if target is None:
        u2x, u2y = e2x * r, e2y * r
        det = cross(u1x, u1y, u2x, u2y)
        ax = (c1 * u2x - u1x * c2) / det
        ay = (u2y * c1 - u1y * c2) / det
        tm = np.zeros_like(ax)
    else:
        dx, dy = k["d"]
        ay = target + M1 * upy
        ax = (dx * ay - (c1 + c2)) / dy
        tm = c1 - cross(u1x, u1y, ax, ay)
    return dict(
        tm=tm,
        b=(ax + lox * M2, ay + loy * M2),
        seat=(ax - upx * M1, ay - upy * M1),
    )


def j3_numpy(x: np.ndarray, w: WindowData) -> tuple[np.ndarray, np.ndarray]:
    """J₃ and the violation of designs ``x`` ``(P, 4)`` over a left-SSP window: ``(P,), (P,)``."""
    geo = leg_geometry(x)
    g = w.gravity
    with np.errstate(invalid="ignore", divide="ignore"):
        kl = leg_kinematics(geo["l"], geo["r"], w.o, w.e[0])
        kr = leg_kinematics(geo["l"], geo["r"], w.o, w.e[1])
        reach = (kl["shortfall"] == 0.0) & (kr["shortfall"] == 0.0)
        # SSP_L: the right (swing) leg first with Tm = 0, then the left holds p W in total.
        free = leg_forces(geo, kr, w.o, w.e[1], g)
        held = leg_forces(geo, kl, w.o, w.e[0], g, target=w.target - free["seat"][1])
        sx, sy = held["seat"][0] + free["seat"][0], held["seat"][1] + free["seat"][1]
        flx, fly = -held["b"][0], -held["b"][1]
        frx, fry = -free["b"][0], -free["b"][1]
        (px, py), (lx, ly), (rx, ry) = (w.origins[i].T for i in range(3))
        wr = (
            cross(w.o[:, 0] - px, w.o[:, 1] - py, sx, sy),
            sx,
            sy,
            cross(w.e[0, :, 0] - lx, w.e[0, :, 1] - ly, flx, fly),
            flx,
            fly,
            cross(w.e[1, :, 0] - rx, w.e[1, :, 1] - ry, frx, fry),
            frx,
            fry,
        )
        knee_l = w.knee_tau0[0] + sum(w.knee_map[0, :, i] * wr[i] for i in range(9))
        knee_r = w.knee_tau0[1] + sum(w.knee_map[1, :, i] * wr[i] for i in range(9))
        tm_l, tm_r = held["tm"], free["tm"]
        per_sample = knee_l * knee_l + knee_r * knee_r + tm_l * tm_l + tm_r * tm_r
        cost = np.where(reach, per_sample, 0.0).sum(axis=1)
        cos_min = np.cos(THETA2_MIN)
        theta2 = sum(
            np.where(k["c2"] > cos_min, (THETA2_MIN - np.arccos(np.minimum(k["c2"], 1.0))), 0.0)
            for k in (kl, kr)
        )
        seat = np.maximum(TM_MIN - np.abs(tm_l), 0.0) / TM_SCALE
        per_viol = np.where(
            reach, theta2 / THETA2_SCALE + seat, (kl["shortfall"] + kr["shortfall"]) / REACH_SCALE
        )
        violation = per_viol.sum(axis=1) + np.maximum(LL1_MIN - geo["ll1"][:, 0], 0.0) / LL1_SCALE
        finite = np.where(reach, np.isfinite(sx) & np.isfinite(tm_l) & np.isfinite(tm_r), True)
        bad = ~finite.all(axis=1) | ~np.isfinite(cost) | np.isnan(violation)
    cost[bad] = np.inf
    violation[bad] = np.inf
    return cost, violation


def pso_numpy(w: WindowData, seed: int = 0) -> tuple[np.ndarray, float, float]:
    """Global-best PSO with Deb's rules on J₃ (docs/model.md §10): best design, cost, violation."""
    rng = np.random.default_rng(seed)
    span = UPPER - LOWER
    x = rng.random((PARTICLES, 4))
    v = V_INIT * (2.0 * rng.random((PARTICLES, 4)) - 1.0)
    cost, viol = j3_numpy(LOWER + x * span, w)
    pbest, pcost, pviol = x.copy(), cost, viol
    g = np.lexsort((pcost, pviol))[0]
    gbest, gcost, gviol = pbest[g].copy(), pcost[g], pviol[g]
    for _ in range(ITERATIONS):
        r1, r2 = rng.random((PARTICLES, 4)), rng.random((PARTICLES, 4))
        v = INERTIA * v + COGNITIVE * r1 * (pbest - x) + SOCIAL * r2 * (gbest - x)
        v = np.clip(v, -V_CLAMP, V_CLAMP)
        x = x + v
        out = (x < 0.0) | (x > 1.0)
        x = np.clip(x, 0.0, 1.0)
        v[out] = 0.0
        cost, viol = j3_numpy(LOWER + x * span, w)
        better = (viol < pviol) | ((viol == pviol) & (cost < pcost))
        pbest[better], pcost[better], pviol[better] = x[better], cost[better], viol[better]
        g = np.lexsort((pcost, pviol))[0]
        if pviol[g] < gviol or (pviol[g] == gviol and pcost[g] < gcost):
            gbest, gcost, gviol = pbest[g].copy(), pcost[g], pviol[g]
    return LOWER + gbest * span, float(gcost), float(gviol)


# --------------------------------------------------------------------------------------
# Pinocchio


def pinocchio_model(model: robowalk.HumanModel):
    """The same planar model in Pinocchio: PX, PY, RZ base chain, RZ revolutes.

    Returns the model and, for each robowalk coordinate, its index in Pinocchio's q.
    """
    import pinocchio as pin

    spec = model.spec
    pm = pin.Model()
    pm.gravity = pin.Motion(np.array([spec.gravity[0], spec.gravity[1], 0.0]), np.zeros(3))
    coord = {c: i for i, c in enumerate(spec.coordinates)}
    pin_index = np.empty(len(spec.coordinates), dtype=int)
    joint_of_body: dict[int, int] = {}

    def placement(j) -> Any:
        c, s = np.cos(j.angle), np.sin(j.angle)
        rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        return pin.SE3(rot, np.array([j.x, j.y, 0.0]))

    for j in spec.joints:
        parent = 0 if j.parent < 0 else joint_of_body[j.parent]
        if j.kind == "planar":
            rot, tx, ty = j.coordinates
            jx = pm.addJoint(parent, pin.JointModelPX(), placement(j), f"{j.name}_tx")
            jy = pm.addJoint(jx, pin.JointModelPY(), pin.SE3.Identity(), f"{j.name}_ty")
            jid = pm.addJoint(jy, pin.JointModelRZ(), pin.SE3.Identity(), j.name)
            pin_index[coord[tx]] = pm.joints[jx].idx_q
            pin_index[coord[ty]] = pm.joints[jy].idx_q
            pin_index[coord[rot]] = pm.joints[jid].idx_q
        else:
            jid = pm.addJoint(parent, pin.JointModelRZ(), placement(j), j.name)
            pin_index[coord[j.coordinates[0]]] = pm.joints[jid].idx_q
        b = spec.bodies[j.child]
        inertia = pin.Inertia(b.mass, np.array([b.com[0], b.com[1], 0.0]), np.eye(3) * b.izz)
        pm.appendBodyToJoint(jid, inertia, pin.SE3.Identity())
        joint_of_body[j.child] = jid
    return pm, pin_index


# --------------------------------------------------------------------------------------
# robowalk in a subprocess (the rayon pool's size is fixed per process)

CHILD = r"""
import json, sys, time
import numpy as np
import robowalk
from robowalk.optimize import PAPER_SWARM
PAPER = dict(iterations=100, **PAPER_SWARM)
model = robowalk.HumanModel.default()
gait = robowalk.Gait.default(model)
aug = robowalk.AugmentedModel(model, gait)
designs = np.load(sys.argv[1])
repeats = int(sys.argv[2])
def best(fn, n):
    fn()
    out = []
    for _ in range(n):
        t0 = time.perf_counter(); r = fn(); out.append((time.perf_counter() - t0, r))
    return min(out, key=lambda t: t[0])
t_eval, _ = best(lambda: aug.evaluate(designs, objective="hmil"), 10 * repeats)
t_opt, res = best(lambda: robowalk.optimize(aug, strategy="hmil", **PAPER, progress=False), repeats)
print(json.dumps({"evaluate_500": t_eval, "optimize": t_opt, "core_wall_time": res.wall_time,
                  "x": res.x.to_vector().tolist(), "cost": res.fun}))
"""


def run_child(threads: int, designs_path: str, repeats: int) -> dict[str, Any]:
    env = dict(os.environ, RAYON_NUM_THREADS=str(threads))
    out = subprocess.run(
        [sys.executable, "-c", CHILD, designs_path, str(repeats)],
        env=env,
        check=True,
        capture_output=True,
        text=True,
    )
    return json.loads(out.stdout.strip().splitlines()[-1])


# --------------------------------------------------------------------------------------


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--json", help="write the results table here as JSON")
    ap.add_argument("--quick", action="store_true", help="fewer repeats (a smoke test)")
    args = ap.parse_args()
    reps = 1 if args.quick else 5
    results: dict[str, Any] = {
        "machine": {
            "platform": platform.platform(),
            "processor": platform.processor(),
            "cpus": os.cpu_count(),
            "python": platform.python_version(),
            "numpy": np.__version__,
            "loadavg_start": os.getloadavg(),
        }
    }
    rows: list[tuple[str, float, str]] = []

    model = robowalk.HumanModel.default()
    gait = robowalk.Gait.default(model)
    aug = robowalk.AugmentedModel(model, gait)
    idx = gait.window("SSP_L")
    n_window = len(idx)
    w = precompute(model, gait, aug.o_local)
    print(f"window: {n_window} left-SSP samples; O = {aug.o_local} m in the pelvis frame")

    # -- validation before timing ------------------------------------------------------
    rng = np.random.default_rng(1)
    designs = LOWER + rng.random((PARTICLES, 4)) * (UPPER - LOWER)
    ours = aug.evaluate(designs, objective="hmil")
    cost, viol = j3_numpy(designs, w)
    finite = np.isfinite(ours["cost"])
    if not np.array_equal(finite, np.isfinite(cost)):
        raise SystemExit("numpy and robowalk disagree on which designs have a finite J3")
    rel_cost = np.abs(cost[finite] - ours["cost"][finite]) / np.maximum(
        np.abs(ours["cost"][finite]), 1e-300
    )
    rel_viol = np.abs(viol[finite] - ours["violation"][finite]) / np.maximum(
        ours["violation"][finite], 1.0
    )
    print(
        f"check J3 numpy vs robowalk on {PARTICLES} random designs "
        f"({int(np.sum(ours['violation'] == 0))} feasible): max relative difference "
        f"cost {rel_cost.max():.2e}, violation {rel_viol.max():.2e}"
    )
    results["check_j3_max_rel_cost"] = float(rel_cost.max())
    results["check_j3_max_rel_violation"] = float(rel_viol.max())
    if rel_cost.max() > 1e-9 or rel_viol.max() > 1e-9:
        raise SystemExit("numpy J3 does not reproduce robowalk's to 1e-9: refusing to time it")

    import pinocchio as pin

    pm, pin_index = pinocchio_model(model)
    pdata = pm.createData()
    n, dof = gait.q.shape

    def to_pin(a: np.ndarray) -> np.ndarray:
        out = np.empty((a.shape[0], dof))
        out[:, pin_index] = a
        return out

    pq, pv, pa = to_pin(gait.q), to_pin(gait.qd), to_pin(gait.qdd)
    tau_ours = model.inverse_dynamics(gait.q, gait.qd, gait.qdd)
    tau_pin = np.stack([pin.rnea(pm, pdata, pq[k], pv[k], pa[k]) for k in range(n)])[:, pin_index]
    rnea_diff = float(np.max(np.abs(tau_ours - tau_pin)) / max(1.0, np.max(np.abs(tau_ours))))
    print(
        f"check RNEA robowalk vs pinocchio on {n} samples: "
        f"max difference {rnea_diff:.2e} (relative to max |τ|)"
    )
    results["check_rnea_vs_pinocchio"] = rnea_diff
    if rnea_diff > 1e-8:
        raise SystemExit("robowalk's and pinocchio's RNEA disagree beyond 1e-8: not timing them")

    # -- (a), (b): one PSO iteration's evaluations ---------------------------------------
    ps = PARTICLES * n_window
    t_np = best_of(lambda: j3_numpy(designs, w), 10 * reps)
    t_rw = best_of(lambda: aug.evaluate(designs, objective="hmil"), 30 * reps)
    rows.append(
        ("(a) numpy J3, 500 designs", t_np, f"{t_np / ps * 1e9:.0f} ns per particle-sample")
    )
    rows.append(
        (
            "(b) robowalk evaluate, 500 designs",
            t_rw,
            f"{t_rw / ps * 1e9:.1f} ns per particle-sample (all threads)",
        )
    )
    results["numpy_j3_500"] = t_np
    results["robowalk_evaluate_500"] = t_rw

    # -- (c): the whole HMIL optimization ----------------------------------------------
    t_pso_np, (x_np, c_np, v_np) = best_run(lambda: pso_numpy(w), reps)
    t_opt, res = best_run(
        lambda: robowalk.optimize(aug, strategy="hmil", **PAPER, progress=False), 3 * reps
    )
    t_full = best_of(
        lambda: robowalk.optimize(model, gait, strategy="hmil", **PAPER, progress=False), reps
    )
    t_wg, wg = best_run(
        lambda: robowalk.optimize(aug, strategy="whole-gait", **PAPER, progress=False), 3 * reps
    )
    # The numpy optimum, scored by robowalk (a second check of the numpy cost).
    c_np_rw = float(aug.evaluate(x_np[None, :], objective="hmil")["cost"][0])
    rows.append(
        (
            "(c) numpy HMIL PSO 500×100",
            t_pso_np,
            f"J3 {c_np:.6g} (robowalk scores it {c_np_rw:.6g}), violation {v_np:g}",
        )
    )
    rows.append(
        (
            "(c) robowalk.optimize(aug, 'hmil')",
            t_opt,
            f"J3 {res.fun:.6g}, core PSO {res.wall_time * 1e3:.1f} ms",
        )
    )
    rows.append(("(c) robowalk.optimize(model, gait)", t_full, "including the precompute"))
    rows.append(
        (
            "(c) robowalk.optimize(aug, 'whole-gait')",
            t_wg,
            f"J2 {wg.fun:.6g}, core PSO {wg.wall_time * 1e3:.1f} ms",
        )
    )
    results["numpy_hmil"] = {
        "time": t_pso_np,
        "x": x_np.tolist(),
        "cost": c_np,
        "cost_by_robowalk": c_np_rw,
        "violation": v_np,
    }
    results["robowalk_hmil"] = {
        "time": t_opt,
        "time_with_precompute": t_full,
        "core_wall_time": res.wall_time,
        "x": res.x.to_vector().tolist(),
        "cost": res.fun,
        "violation": res.violation,
        "nfev": res.nfev,
    }
    results["robowalk_whole_gait"] = {"time": t_wg, "core_wall_time": wg.wall_time, "nfev": wg.nfev}

    # -- (d): threads ------------------------------------------------------------------
    tmp = os.environ.get("TMPDIR", "/tmp")
    designs_path = os.path.join(tmp, f"robowalk_bench_designs_{os.getpid()}.npy")
    np.save(designs_path, designs)
    try:
        # Alternate 1 and 2 threads and keep each one's fastest figures: this machine's
        # speed drifts over seconds, and interleaving exposes both to the same drift.
        child: dict[int, dict[str, Any]] = {}
        for _ in range(1 if args.quick else 3):
            for t in (1, 2):
                c = run_child(t, designs_path, reps)
                if t not in child or c["optimize"] < child[t]["optimize"]:
                    evaluate_500 = min(c["evaluate_500"], child.get(t, c)["evaluate_500"])
                    child[t] = dict(c, evaluate_500=evaluate_500)
                else:
                    child[t]["evaluate_500"] = min(child[t]["evaluate_500"], c["evaluate_500"])
    finally:
        os.remove(designs_path)
    for t in (1, 2):
        c = child[t]
        rows.append(
            (
                f"(d) robowalk HMIL, RAYON_NUM_THREADS={t}",
                c["optimize"],
                f"core PSO {c['core_wall_time'] * 1e3:.1f} ms",
            )
        )
        rows.append(
            (
                f"(d) robowalk evaluate 500, {t} thread(s)",
                c["evaluate_500"],
                f"{c['evaluate_500'] / ps * 1e9:.1f} ns per particle-sample",
            )
        )
    if child[1]["x"] != child[2]["x"]:
        print("WARNING: the HMIL optimum differs between 1 and 2 threads")
    results["threads"] = child

    # -- (e): RNEA ------------------------------------------------------------------------
    k = 20
    q1, qd1, qdd1 = gait.q[k].copy(), gait.qd[k].copy(), gait.qdd[k].copy()
    loops = 2000

    def ours_loop() -> None:
        for _ in range(loops):
            model.inverse_dynamics(q1, qd1, qdd1)

    def pin_loop() -> None:
        a, b, c = pq[k], pv[k], pa[k]
        for _ in range(loops):
            pin.rnea(pm, pdata, a, b, c)

    def pin_trial() -> None:
        for i in range(n):
            pin.rnea(pm, pdata, pq[i], pv[i], pa[i])

    t_ours1 = best_of(ours_loop, reps) / loops
    t_pin1 = best_of(pin_loop, reps) / loops
    t_ours_b = best_of(lambda: model.inverse_dynamics(gait.q, gait.qd, gait.qdd), 100 * reps)
    t_pin_b = best_of(pin_trial, 20 * reps)
    rows.append(
        (
            "(e) robowalk RNEA, one call from Python",
            t_ours1,
            "HumanModel.inverse_dynamics(q, qd, qdd)",
        )
    )
    rows.append(("(e) pinocchio.rnea, one call", t_pin1, ""))
    rows.append(
        (
            f"(e) robowalk RNEA, {n}-sample trial, batched",
            t_ours_b,
            f"{t_ours_b / n * 1e9:.0f} ns per sample",
        )
    )
    rows.append(
        (f"(e) pinocchio.rnea, {n}-sample loop", t_pin_b, f"{t_pin_b / n * 1e9:.0f} ns per sample")
    )
    results["rnea"] = {
        "robowalk_one_call": t_ours1,
        "pinocchio_one_call": t_pin1,
        "robowalk_trial": t_ours_b,
        "pinocchio_trial_loop": t_pin_b,
        "samples": n,
    }

    # -- ratios and targets -------------------------------------------------------------
    j3_1t = child[1]["evaluate_500"] / ps * 1e9
    ratios = {
        "numpy_over_robowalk_evaluate_500": t_np / t_rw,
        "numpy_over_robowalk_hmil": t_pso_np / t_opt,
        "numpy_over_robowalk_hmil_core": t_pso_np / res.wall_time,
        "hmil_speedup_1_to_2_threads": child[1]["optimize"] / child[2]["optimize"],
        "hmil_core_speedup_1_to_2_threads": child[1]["core_wall_time"] / child[2]["core_wall_time"],
        "hmil_over_whole_gait_per_evaluation": (t_opt / res.nfev) / (t_wg / wg.nfev),
        "rnea_pinocchio_over_robowalk_one_call": t_pin1 / t_ours1,
        "rnea_pinocchio_loop_over_robowalk_batched": t_pin_b / t_ours_b,
    }
    targets = {
        "hmil_paper_size_le_0.1s": (t_opt, t_opt <= 0.1),
        "hmil_ge_25x_faster_than_numpy": (
            ratios["numpy_over_robowalk_hmil"],
            ratios["numpy_over_robowalk_hmil"] >= 25,
        ),
        "j3_fast_le_30ns_per_particle_sample_1_thread": (j3_1t, j3_1t <= 30.0),
        "hmil_le_1.2x_whole_gait_per_evaluation": (
            ratios["hmil_over_whole_gait_per_evaluation"],
            ratios["hmil_over_whole_gait_per_evaluation"] <= 1.2,
        ),
        "speedup_1_to_2_threads_ge_1.8": (
            ratios["hmil_speedup_1_to_2_threads"],
            ratios["hmil_speedup_1_to_2_threads"] >= 1.8,
        ),
    }
    results["ratios"] = ratios
    results["targets"] = {k: {"value": v, "met": bool(m)} for k, (v, m) in targets.items()}
    results["table"] = [{"what": a, "seconds": t, "note": note} for a, t, note in rows]
    results["machine"]["loadavg_end"] = os.getloadavg()

    width = max(len(a) for a, _, _ in rows)
    print()
    print(f"{'what':<{width}}  {'time':>11}  note")
    for a, t, note in rows:
        shown = f"{t * 1e3:8.2f} ms" if t >= 1e-4 else f"{t * 1e6:8.2f} µs"
        print(f"{a:<{width}}  {shown:>11}  {note}")
    print()
    for name, value in ratios.items():
        print(f"{name:<45} {value:8.2f}×")
    print()
    for name, (value, met) in targets.items():
        print(f"target {name:<45} {value:10.4g}  {'met' if met else 'NOT met'}")
    load = results["machine"]
    print(f"load average start {load['loadavg_start']}, end {load['loadavg_end']}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=2)
        print(f"wrote {args.json}")


if __name__ == "__main__":
    main()
