"""The 3D model (ExactModel) against Pinocchio and OpenSim 4.6, in one run.

Run from the repository root with the test extras installed::

    RAYON_NUM_THREADS=1 python benches/compare3d.py

Prints, for gait2392 (23 coordinates) and Rajagopal 2016 (39):

(a) robowalk's RNEA per state inside one batched call (20 000 random states; with one
    rayon thread this is the Rust RNEA plus an amortized share of the call);
(b) one robowalk call from Python on one state;
(c) Pinocchio's ``rnea`` on the same tree exported node by node, one call from Python;

and on the gait2354 walk (73 IK states, measured GRF):

(d) OpenSim's ``InverseDynamicsSolver.solve`` per state against robowalk's per state;
(e) files to joint moments: robowalk (read the model, motion and loads, filter, solve;
    after the import, warm) against OpenSim's ``InverseDynamicsTool`` run from Python on
    the same setup (model load included).
"""

from __future__ import annotations

import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import robowalk
from robowalk import datasets

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
MODELS = {
    "gait2392 (23 DoF)": ROOT / "tests" / "data" / "opensim3d" / "gait2392_subject01.osim",
    "Rajagopal2016 (39 DoF)": ROOT / "tests" / "data" / "opensim3d" / "Rajagopal2016.osim",
}


def best(f, repeat: int = 7, number: int = 1) -> float:
    """The best of ``repeat`` timings of ``number`` calls, per call (s)."""
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(number):
            f()
        times.append((time.perf_counter() - t0) / number)
    return min(times)


def rnea_rows() -> None:
    for label, path in MODELS.items():
        rnea_row(label, path)


def rnea_row(label: str, path: Path) -> None:
    import pinocchio as pin

    from pinocchio_tree import pinocchio_tree

    model = robowalk.ExactModel.from_osim(path)
    rng = np.random.default_rng(0)
    n = 20000
    q, qd, qdd = (rng.uniform(-1, 1, (n, model.dof)) for _ in range(3))
    batched = best(lambda: model.inverse_dynamics(q, qd, qdd), repeat=5) / n
    one = best(lambda: model.inverse_dynamics(q[0], qd[0], qdd[0]), number=2000)
    pm, _ = pinocchio_tree(model)
    data = pm.createData()
    motion, _ = model._core.node_motion(q[:1], qd[:1], qdd[:1])
    d, dd, ddd = (np.ascontiguousarray(motion[0, :, k]) for k in range(3))
    pin_one = best(lambda: pin.rnea(pm, data, d, dd, ddd), number=2000)
    print(f"{label}: {model._core.node_count} nodes")
    print(f"  (a) robowalk RNEA per state, batched     {batched * 1e9:8.0f} ns")
    print(f"  (b) robowalk, one call from Python       {one * 1e6:8.2f} µs")
    print(f"  (c) pinocchio.rnea, one call from Python {pin_one * 1e6:8.2f} µs")
    print(f"      pinocchio one call / robowalk batched {pin_one / batched:6.1f}×")


def opensim_rows() -> None:
    import opensim as osim

    model = robowalk.ExactModel.from_osim(datasets.WALK3D_MODEL)
    gait = robowalk.Gait.from_opensim(datasets.WALK3D_MOTION, datasets.WALK3D_GRF, model=model)
    loads = gait.load_wrenches(model)
    # Both sides timed over windows of about the same length (OpenSim's loop over the
    # walk takes ~100 robowalk calls), so that a loaded host interrupts both alike.
    walk = (gait.q, gait.qd, gait.qdd, loads)
    ours = best(lambda: model.inverse_dynamics(*walk), repeat=5, number=100)
    ours /= gait.n_samples
    om = osim.Model(str(datasets.WALK3D_MODEL))
    for f in om.getForceSet():
        f.set_appliesForce(False)
    state = om.initSystem()
    solver = osim.InverseDynamicsSolver(om)
    coords = om.getCoordinateSet()
    udot = osim.Vector(model.dof, 0.0)

    def opensim_walk() -> None:
        for k in range(gait.n_samples):
            for j in range(model.dof):
                c = coords.get(j)
                c.setValue(state, float(gait.q[k, j]), False)
                c.setSpeedValue(state, float(gait.qd[k, j]))
            om.realizeVelocity(state)
            for j in range(model.dof):
                udot.set(j, float(gait.qdd[k, j]))
            solver.solve(state, udot)

    theirs = best(opensim_walk, repeat=3) / gait.n_samples
    print(f"gait2354 walk, {gait.n_samples} IK states:")
    print(f"  (d) OpenSim InverseDynamicsSolver per state {theirs * 1e6:8.1f} µs")
    print(f"      robowalk per state (batched, loads) {ours * 1e6:8.2f} µs")
    print(f"      ratio {theirs / ours:6.0f}×")

    def ours_files() -> None:
        setup = robowalk.InverseDynamicsSetup.from_xml(datasets.WALK3D_ID_SETUP)
        setup.run()

    tmp = Path(tempfile.mkdtemp())
    for f in (datasets.DATA_DIR / "gait2354").iterdir():
        shutil.copy(f, tmp)
    cwd = os.getcwd()
    os.chdir(tmp)

    def opensim_files() -> None:
        tool = osim.InverseDynamicsTool("subject01_Setup_InverseDynamics.xml")
        tool.setResultsDir(str(tmp))
        tool.run()

    try:
        ours_f = best(ours_files, repeat=5)
        theirs_f = best(opensim_files, repeat=3)
    finally:
        os.chdir(cwd)
    print(f"  (e) files to moments: robowalk {ours_f * 1e3:6.1f} ms")
    print(f"      OpenSim InverseDynamicsTool {theirs_f * 1e3:6.1f} ms")
    print(f"      ratio {theirs_f / ours_f:5.1f}×")


def hmil_rows() -> None:
    """(f) HMIL per particle-sample: the planar walk against the 3D walk's sagittal
    reduction (the device's fast path is design-free, so the model's size must not show).

    The search is timed on an ``AugmentedModel`` built once, as ``compare.py`` times
    ``optimize(aug, 'hmil')``: building it (the walk's precompute, once per walk) is not a
    per-particle-sample cost. The whole ``optimize(model, gait, ...)`` call, which builds
    it each time, is printed too."""
    planar = robowalk.HumanModel.default()
    walk = robowalk.Gait.default(planar)
    reduced = robowalk.ExactModel.from_osim(datasets.WALK3D_MODEL).sagittal()
    walk3d = robowalk.Gait.from_opensim(datasets.WALK3D_MOTION, datasets.WALK3D_GRF, model=reduced)
    rows, whole_rows = [], []
    for label, model, gait, window in (
        ("planar walk, SSP_L", planar, walk, "SSP_L"),
        ("3D walk (sagittal), SSP_R", reduced, walk3d, "SSP_R"),
    ):
        samples = gait.window(window).size
        aug = robowalk.AugmentedModel(model, gait)

        def search(aug=aug, window=window) -> None:
            robowalk.optimize(aug, strategy="hmil", seed=0, window=window)

        def whole(model=model, gait=gait, window=window) -> None:
            robowalk.optimize(model, gait, strategy="hmil", seed=0, window=window)

        search()
        wall = best(search, repeat=5)
        wall_whole = best(whole, repeat=5)
        res = robowalk.optimize(aug, strategy="hmil", seed=0, window=window)
        per = wall / (res.nfev * samples)
        rows.append(per)
        whole_rows.append(wall_whole / (res.nfev * samples))
        print(
            f"  (f) HMIL {label}: {samples} samples, {res.nfev} evaluations, "
            f"{wall * 1e3:.1f} ms, {per * 1e9:.1f} ns per particle-sample "
            f"(with the model built in the call: {wall_whole * 1e3:.1f} ms)"
        )
    print(f"      3D / planar per particle-sample: {rows[1] / rows[0]:.2f}×")
    print(f"      (with the model built in each call: {whole_rows[1] / whole_rows[0]:.2f}×)")


if __name__ == "__main__":
    print(f"RAYON_NUM_THREADS={os.environ.get('RAYON_NUM_THREADS', '(all cores)')}")
    rnea_rows()
    opensim_rows()
    hmil_rows()
