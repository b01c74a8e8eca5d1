"""The 3D model (ExactModel, OpenSim's exact joints) against OpenSim 4.6 itself.

OpenSim's ``InverseDynamicsSolver`` (forces off, coordinates unlocked and unclamped so
that any state can be set; inverse dynamics ignores constraints either way) on random
states and on the IK states of gait2354 and gait2392, random states of Rajagopal 2016
(coupler-consistent and not) and Hamner 2010, with and without external point forces:
generalized forces, mass matrix and COM. Then OpenSim's ``InverseDynamicsTool`` run
inside the test on the gait2354 walk setup and on the planar subject01 with its spline
knee: every column to the tool's print precision, in the tool's column order.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

osim = pytest.importorskip("opensim")

import robowalk  # noqa: E402
from robowalk import datasets  # noqa: E402
from robowalk.io.storage import read_storage  # noqa: E402

SHARED = Path(__file__).resolve().parent / "data" / "opensim3d"
G2354 = datasets.DATA_DIR / "gait2354"
MODELS = {
    "gait2354": G2354 / "subject01_simbody.osim",
    "gait2392": SHARED / "gait2392_subject01.osim",
    "rajagopal2016": SHARED / "Rajagopal2016.osim",
    "hamner2010": SHARED / "FullBodyModel_Hamner2010_v2_0.osim",
}
#: A point force on these bodies (when the model has them): (body, point in ground, force).
LOADS = (
    ("calcn_r", (0.4, 0.02, 0.08), (30.0, 650.0, -12.0)),
    ("calcn_l", (0.9, 0.01, -0.09), (-25.0, 420.0, 8.0)),
    ("torso", (0.5, 1.3, 0.0), (5.0, -40.0, 60.0)),
)


class Rig:
    """An OpenSim model with every force off, driven in our coordinate order."""

    def __init__(self, path: Path):
        self.ours = robowalk.ExactModel.from_osim(path)
        self.model = osim.Model(str(path))
        for f in self.model.getForceSet():
            f.set_appliesForce(False)
        for c in self.model.getCoordinateSet():
            c.set_locked(False)
            c.set_clamped(False)
        self.state = self.model.initSystem()
        self.coords = self.model.getCoordinateSet()
        self.names = tuple(self.coords.get(i).getName() for i in range(self.coords.getSize()))
        self.n = len(self.names)
        self.solver = osim.InverseDynamicsSolver(self.model)
        self.bodies = {b.getName(): b for b in self.model.getBodySet()}
        self.n_mobod = self.model.getNumBodies() + 1
        self.u_index = self._probe_u_index()

    def _probe_u_index(self) -> list[int]:
        out = []
        for name in self.names:
            for other in self.names:
                self.coords.get(other).setSpeedValue(self.state, 0.0)
            self.coords.get(name).setSpeedValue(self.state, 1.0)
            u = np.array([self.state.getU().get(i) for i in range(self.state.getNU())])
            (hit,) = np.flatnonzero(u)
            out.append(int(hit))
        return out

    def set_state(self, q, qd) -> None:
        for j, name in enumerate(self.names):
            c = self.coords.get(name)
            c.setValue(self.state, float(q[j]), False)
            c.setSpeedValue(self.state, float(qd[j]))
        self.model.realizeVelocity(self.state)

    def _ours(self, v) -> np.ndarray:
        return np.array([v.get(self.u_index[j]) for j in range(self.n)])

    def body_forces(self, loads) -> object:
        acc = np.zeros((self.n_mobod, 6))
        for body, p, f, *torque in loads:
            b = self.bodies[body]
            origin = b.getPositionInGround(self.state)
            r = np.array(p) - np.array([origin.get(i) for i in range(3)])
            k = int(b.getMobilizedBodyIndex())
            acc[k, :3] += np.cross(r, f) + (torque[0] if torque else 0.0)
            acc[k, 3:] += f
        out = osim.VectorOfSpatialVec(self.n_mobod, osim.SpatialVec(osim.Vec3(0), osim.Vec3(0)))
        for k, row in enumerate(acc):
            out.set(k, osim.SpatialVec(osim.Vec3(*row[:3]), osim.Vec3(*row[3:])))
        return out

    def solve(self, q, qd, qdd, loads=()) -> np.ndarray:
        self.set_state(q, qd)
        udot = osim.Vector(self.n, 0.0)
        for j in range(self.n):
            udot.set(self.u_index[j], float(qdd[j]))
        tau = self._ours(self.solver.solve(self.state, udot))  # gravity, no loads
        if loads:  # the 4-argument solve applies only the forces it is given
            zero = osim.Vector(self.n, 0.0)
            with_f = self.solver.solve(self.state, udot, zero, self.body_forces(loads))
            without = self.solver.solve(self.state, udot, zero, self.body_forces([]))
            tau += self._ours(with_f) - self._ours(without)
        return tau

    def mass_matrix(self, q) -> np.ndarray:
        self.set_state(q, np.zeros(self.n))
        m = osim.Matrix()
        self.model.getMatterSubsystem().calcM(self.state, m)
        return np.array([[m.get(self.u_index[a], self.u_index[b]) for b in range(self.n)]
                         for a in range(self.n)])  # fmt: skip

    def com(self, q) -> np.ndarray:
        self.set_state(q, np.zeros(self.n))
        c = self.model.calcMassCenterPosition(self.state)
        return np.array([c.get(i) for i in range(3)])


def _ball_and_free_variant(path: Path) -> Path:
    """gait2354 with its ground-pelvis joint a FreeJoint and its right hip a BallJoint
    (OpenSim's speeds for them are angular velocities, docs/model.md §16.3)."""
    import re

    text = G2354.joinpath("subject01_simbody.osim").read_text()

    def retag(text: str, name: str, tag: str, order: list[str]) -> str:
        start = text.index(f'<CustomJoint name="{name}">')
        end = text.index("</CustomJoint>", start) + len("</CustomJoint>")
        block = re.sub(r"<SpatialTransform>.*?</SpatialTransform>", "", text[start:end], flags=re.S)
        found = dict(
            (m.group(2), m.group(1))
            for m in re.finditer(
                r'(<Coordinate name="([^"]+)">.*?</Coordinate>)', block, flags=re.S
            )
        )
        inner = "".join(found[c] for c in order)
        block = re.sub(
            r"<coordinates>.*</coordinates>",
            f"<coordinates>{inner}</coordinates>",
            block,
            flags=re.S,
        )
        block = block.replace("<CustomJoint", f"<{tag}", 1).replace("</CustomJoint>", f"</{tag}>")
        return text[:start] + block + text[end:]

    text = retag(
        text,
        "ground_pelvis",
        "FreeJoint",
        ["pelvis_list", "pelvis_rotation", "pelvis_tilt", "pelvis_tx", "pelvis_ty", "pelvis_tz"],
    )
    text = retag(text, "hip_r", "BallJoint", ["hip_adduction_r", "hip_rotation_r", "hip_flexion_r"])
    path.write_text(text)
    return path


def _gcv_knee_variant(path: Path) -> Path:
    """gait2354 with its right knee's translation splines as GCVSplines of degree 5 (and
    its left knee's of degree 3) through the same points."""
    text = G2354.joinpath("subject01_simbody.osim").read_text()
    for name, half in (("knee_r", 3), ("knee_l", 2)):
        start = text.index(f'<CustomJoint name="{name}">')
        end = text.index("</CustomJoint>", start)
        block = (
            text[start:end]
            .replace("<SimmSpline", "<GCVSpline")
            .replace("</SimmSpline>", f"<half_order>{half}</half_order></GCVSpline>")
        )
        text = text[:start] + block + text[end:]
    path.write_text(text)
    return path


VARIANTS = {"gait2354_free_ball": _ball_and_free_variant, "gait2354_gcv_knees": _gcv_knee_variant}


@pytest.fixture(scope="module", params=[*sorted(MODELS), *VARIANTS])
def rig(request, tmp_path_factory) -> Rig:
    if request.param in VARIANTS:
        folder = tmp_path_factory.mktemp(request.param)
        return Rig(VARIANTS[request.param](folder / "model.osim"))
    return Rig(MODELS[request.param])


def _states(rig: Rig, seed: int, n: int = 6):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        yield rng.uniform(-1, 1, rig.n), rng.uniform(-3, 3, rig.n), rng.uniform(-8, 8, rig.n)


def _point_loads(rig: Rig) -> list:
    return [ld for ld in LOADS if ld[0] in rig.bodies]


def _close(ours: np.ndarray, theirs: np.ndarray, tol: float = 1e-8) -> None:
    scale = 1.0 + np.abs(theirs).max()
    assert np.abs(ours - theirs).max() <= tol * scale, np.abs(ours - theirs).max()


def test_coordinates_come_in_opensims_order_with_its_motion_types(rig):
    assert rig.ours.coordinate_names == rig.names
    kinds = {1: "rotational", 2: "translational", 3: "coupled"}
    theirs = tuple(kinds[int(rig.coords.get(n).getMotionType())] for n in rig.names)
    assert rig.ours.coordinate_kinds == theirs


def test_generalized_forces_equal_opensim_solver_on_random_states(rig):
    for q, qd, qdd in _states(rig, 1):
        _close(rig.ours.inverse_dynamics(q, qd, qdd), rig.solve(q, qd, qdd))


def test_point_forces_enter_like_opensim_body_forces(rig):
    loads = _point_loads(rig)
    assert loads
    ours_loads = [robowalk.PointLoad(b, np.array(p), np.array(f), np.zeros(3)) for b, p, f in loads]
    for q, qd, qdd in _states(rig, 2, 4):
        _close(rig.ours.inverse_dynamics(q, qd, qdd, ours_loads), rig.solve(q, qd, qdd, loads))


def test_mass_matrix_and_com_equal_opensim(rig):
    for q, _, _ in _states(rig, 3, 4):
        _close(rig.ours.mass_matrix(q), rig.mass_matrix(q))
        _close(rig.ours.center_of_mass(q), rig.com(q))


def test_rajagopal_coupler_consistent_states_equal_opensim():
    rig = Rig(MODELS["rajagopal2016"])
    # OpenSim's own coupler function puts each patella where the knee angle says.
    names = rig.names
    con = osim.CoordinateCouplerConstraint.safeDownCast(
        rig.model.getConstraintSet().get("patellofemoral_knee_angle_r_con")
    )
    fn = con.getFunction()
    for q, qd, qdd in _states(rig, 4, 4):
        for side in ("r", "l"):
            knee, beta = names.index(f"knee_angle_{side}"), names.index(f"knee_angle_{side}_beta")
            x = osim.Vector(1, float(q[knee]))
            q[beta] = fn.calcValue(x)
            d1 = fn.calcDerivative(osim.StdVectorInt([0]), x)
            qd[beta] = d1 * qd[knee]
        _close(rig.ours.inverse_dynamics(q, qd, qdd), rig.solve(q, qd, qdd))


def test_walker_knee_needs_simbodys_axis_rate_term():
    """Rajagopal's walker knee (one coordinate, three rotations): OpenSim's velocity
    terms differ from exact rigid-body kinematics, and ours follow OpenSim's."""
    rig = Rig(MODELS["rajagopal2016"])
    knee = rig.names.index("knee_angle_l")
    q = np.zeros(rig.n)
    q[knee] = 1.0
    qd = np.zeros(rig.n)
    qd[knee] = 3.0
    theirs = rig.solve(q, qd, np.zeros(rig.n))
    _close(rig.ours.inverse_dynamics(q, qd, np.zeros(rig.n)), theirs)
    # the same knee with the velocity-product term dropped from its nodes moves the forces
    spec = rig.ours.spec
    exact = robowalk.ExactModel(
        type(spec)(**{**spec.__dict__, "joints": tuple(
            type(j)(**{**j.__dict__, "custom": False}) for j in spec.joints
        )})
    )  # fmt: skip
    assert np.abs(exact.inverse_dynamics(q, qd, np.zeros(rig.n)) - theirs).max() > 1e-3


def _gait2354_walk(name: str = "gait2354") -> tuple[robowalk.ExactModel, robowalk.Gait]:
    model = robowalk.ExactModel.from_osim(MODELS[name])
    gait = robowalk.Gait.from_opensim(
        G2354 / "subject01_walk1_ik.mot", G2354 / "subject01_walk1_grf.xml", model=model
    )
    return model, gait


@pytest.mark.parametrize("name", ["gait2354", "gait2392"])
def test_ik_states_with_measured_grf_equal_opensim_solver(name):
    # gait2392 is gait2354's skeleton with more muscles: the same walk drives it
    model, gait = _gait2354_walk(name)
    rig = Rig(MODELS[name])
    ours = robowalk.inverse_dynamics(model, gait).tau
    wrench = gait.load_wrenches(model)
    for k in range(0, gait.n_samples, 9):
        loads = []
        for b in range(len(model.body_names)):
            n, f = wrench[k, b, :3], wrench[k, b, 3:]
            if np.any(f) or np.any(n):
                # a force and its moment about the ground origin: a point force at the
                # least-norm p with p × f = n⊥, plus the free moment left over
                p = np.cross(f, n) / f.dot(f)
                loads.append((model.body_names[b], p, f, n - np.cross(p, f)))
        _close(ours[k], rig.solve(gait.q[k], gait.qd[k], gait.qdd[k], loads), 1e-8)


def test_contact_solved_from_the_dynamics_zeroes_opensims_base_residuals():
    # the stance foot's 6-D wrench (both feet's minimum-norm split in double support),
    # applied in OpenSim's own solver, leaves no residual on the six pelvis coordinates
    # and the same generalized forces as ours (docs/model.md §16.9)
    model, gait = _gait2354_walk()
    rig = Rig(MODELS["gait2354"])
    base = [model.coordinate_names.index(c) for c in model.coordinate_names if "pelvis" in c]
    assert len(base) == 6
    picks = [
        int(np.flatnonzero(gait.phase == p)[k]) for p in ("SSP_L", "SSP_R", "DSP") for k in (0, 5)
    ]
    tau, wrenches = model.contact_solve(
        gait.q[picks], gait.qd[picks], gait.qdd[picks], gait.phase[picks]
    )
    feet = model.sides.feet
    for row, k in enumerate(picks):
        origins = model.body_poses(gait.q[k])
        loads = []
        for side, foot in enumerate(feet):
            n, f = wrenches[row, side, :3], wrenches[row, side, 3:]
            if np.any(f):
                loads.append((foot, origins[foot][:3, 3], f, n))
        assert len(loads) == (2 if gait.phase[k] == "DSP" else 1)
        theirs = rig.solve(gait.q[k], gait.qd[k], gait.qdd[k], loads)
        scale = 1.0 + np.abs(theirs).max()
        assert np.abs(theirs[base]).max() < 1e-8 * scale, theirs[base]
        _close(tau[row], theirs, 1e-8)
        # the wrenches carry the body weight and more (this is walking, not standing)
        assert wrenches[row, :, 4].sum() > 0.5 * model.weight


def _run_tool(tmp_path: Path, files: list[Path], setup_xml: str, out: str, monkeypatch) -> object:
    for f in files:
        shutil.copy(f, tmp_path)
    monkeypatch.chdir(tmp_path)  # OpenSim reads the setup's paths from the working folder
    tool = osim.InverseDynamicsTool(str(tmp_path / setup_xml))
    tool.setResultsDir(str(tmp_path))
    tool.setOutputGenForceFileName(out)
    assert tool.run()
    return read_storage(tmp_path / out)


def _same_as_tool(result: robowalk.InverseDynamics, ref) -> None:
    assert result.labels == tuple(ref.labels[1:])  # same columns, same order
    assert np.abs(result.time - np.asarray(ref.time)).max() < 1e-7
    for i, label in enumerate(result.labels):
        # the tool prints 8 decimals
        np.testing.assert_allclose(result.tau[:, i], ref.column(label), rtol=0, atol=6e-9)


def test_setup_file_runs_like_opensims_inverse_dynamics_tool(tmp_path, monkeypatch):
    files = sorted(G2354.iterdir())
    ref = _run_tool(tmp_path, files, "subject01_Setup_InverseDynamics.xml", "osim.sto", monkeypatch)
    result = robowalk.InverseDynamicsSetup.from_xml(
        tmp_path / "subject01_Setup_InverseDynamics.xml"
    ).run()
    _same_as_tool(result, ref)
    stored = read_storage(G2354 / "subject01_walk1_ID_reference.sto")
    for i, label in enumerate(result.labels):
        assert np.abs(result.tau[:, i] - stored.column(label)).max() < 1e-4


def test_a_shorter_time_range_keeps_the_tools_frames(tmp_path, monkeypatch):
    files = sorted(G2354.iterdir())
    setup = (G2354 / "subject01_Setup_InverseDynamics.xml").read_text()
    setup = setup.replace("0.40000000       1.60000000", "0.52000000       1.30500000")
    (tmp_path / "short.xml").write_text(setup)
    ref = _run_tool(tmp_path, files, "short.xml", "osim.sto", monkeypatch)
    _same_as_tool(robowalk.InverseDynamicsSetup.from_xml(tmp_path / "short.xml").run(), ref)


def test_planar_subject01_with_its_spline_knee_equals_the_tool(tmp_path, monkeypatch):
    files = [
        datasets.DEFAULT_MODEL,
        datasets.WALK_MOTION,
        datasets.WALK_GRF,
        datasets.WALK_GRF_DATA,
    ]
    setup = f"""<?xml version="1.0" encoding="UTF-8"?>
<OpenSimDocument Version="40000"><InverseDynamicsTool name="walk">
<model_file>{datasets.DEFAULT_MODEL.name}</model_file>
<time_range>0 2.5</time_range><forces_to_exclude>Muscles</forces_to_exclude>
<external_loads_file>{datasets.WALK_GRF.name}</external_loads_file>
<coordinates_file>{datasets.WALK_MOTION.name}</coordinates_file>
<lowpass_cutoff_frequency_for_coordinates>6</lowpass_cutoff_frequency_for_coordinates>
</InverseDynamicsTool></OpenSimDocument>"""
    (tmp_path / "setup.xml").write_text(setup)
    ref = _run_tool(tmp_path, files, "setup.xml", "osim.sto", monkeypatch)
    _same_as_tool(robowalk.InverseDynamicsSetup.from_xml(tmp_path / "setup.xml").run(), ref)
    stored = read_storage(datasets.WALK_ID_REFERENCE)
    ours = robowalk.InverseDynamicsSetup.from_xml(tmp_path / "setup.xml").run()
    for i, label in enumerate(ours.labels):
        assert np.abs(ours.tau[:, i] - stored.column(label)).max() < 1.5e-4


def test_a_setup_keeping_muscles_in_is_refused(tmp_path):
    for f in G2354.iterdir():
        shutil.copy(f, tmp_path)
    xml = (tmp_path / "subject01_Setup_InverseDynamics.xml").read_text()
    (tmp_path / "keep.xml").write_text(xml.replace("> Muscles <", ">  <"))
    with pytest.raises(robowalk.ModelFileError, match="keeps force"):
        robowalk.InverseDynamicsSetup.from_xml(tmp_path / "keep.xml")
