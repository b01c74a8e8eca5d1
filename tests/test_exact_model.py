"""ExactModel and the exact reader: the API, the refusals, the checks on the data, the CLI.

The numbers against OpenSim are in ``test_exact_vs_opensim.py``; here: shapes, pickling,
errors that name what is wrong, coupled coordinates in radians, the weight and walking
direction warnings, ``robowalk id --setup``.
"""

from __future__ import annotations

import pickle
import re
import shutil
import warnings
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest

import robowalk
from robowalk import cli, datasets
from robowalk.io.storage import read_storage, write_storage

G2354 = datasets.DATA_DIR / "gait2354"
RAJAGOPAL = Path(__file__).parent / "data" / "opensim3d" / "Rajagopal2016.osim"


@pytest.fixture(scope="module")
def model() -> robowalk.ExactModel:
    return robowalk.ExactModel.from_osim(datasets.WALK3D_MODEL)


def test_shapes_follow_numpy_idiom(model):
    n = model.dof
    q = np.zeros((5, n))
    assert model.inverse_dynamics(q, q, q).shape == (5, n)
    assert model.inverse_dynamics(q[0], q[0], q[0]).shape == (n,)
    assert model.mass_matrix(q[0]).shape == (n, n)
    assert model.center_of_mass(q).shape == (5, 3)
    assert model.center_of_mass(q, q, q).shape == (5, 3, 3)
    assert model.point_kinematics("calcn_r", (0, 0, 0), q[0]).shape == (3, 3)
    assert model.point_jacobian("calcn_r", (0.1, 0, 0), q[0]).shape == (3, n)
    poses = model.body_poses(q[0])
    assert set(poses) == set(model.body_names) and poses["pelvis"].shape == (4, 4)
    assert model.sides.feet == ("calcn_l", "calcn_r")
    assert model.sides.knees == ("knee_angle_l", "knee_angle_r")


def test_one_state_gives_the_trials_numbers_whatever_its_form(model):
    rng = np.random.default_rng(3)
    q, qd, qdd = rng.uniform(-1.0, 1.0, (3, model.dof))
    trial = model.inverse_dynamics(q[None], qd[None], qdd[None])[0]
    loads = rng.uniform(-100.0, 100.0, (1, model._core.body_count, 6))
    loaded = model.inverse_dynamics(q[None], qd[None], qdd[None], loads)[0]
    strided = np.repeat(q, 2)[::2]  # not contiguous: the checked path
    for state in [(q, qd, qdd), (q.tolist(), qd, qdd), (strided, qd, qdd), (q, qd.tolist(), qdd)]:
        np.testing.assert_array_equal(model.inverse_dynamics(*state), trial)
        np.testing.assert_array_equal(model.inverse_dynamics(*state, loads), loaded)
    whole = np.round(q * 10)
    np.testing.assert_array_equal(
        model.inverse_dynamics(whole.astype(np.int64), qd, qdd),
        model.inverse_dynamics(whole, qd, qdd),
    )
    with pytest.raises(robowalk.ConfigError, match="23"):
        model.inverse_dynamics(q[:5], qd[:5], qdd[:5])
    bad = q.copy()
    bad[4] = np.inf
    with pytest.raises(robowalk.GaitDataError, match=model.coordinate_names[4]):
        model.inverse_dynamics(bad, qd, qdd)


def test_one_state_calls_from_many_threads_give_the_same_numbers(model):
    # A few states run in the model's own work buffers; a call that finds them taken by
    # another thread builds its own.
    rng = np.random.default_rng(4)
    states = rng.uniform(-1.0, 1.0, (16, 3, model.dof))
    expected = [model.inverse_dynamics(*s) for s in states]

    def run(k: int) -> bool:
        return all(
            np.array_equal(model.inverse_dynamics(*states[(k + i) % 16]), expected[(k + i) % 16])
            for i in range(200)
        )

    with ThreadPoolExecutor(max_workers=4) as pool:
        assert all(pool.map(run, range(8)))


def test_the_model_pickles_and_gives_the_same_numbers(model):
    again = pickle.loads(pickle.dumps(model))
    q = np.full(model.dof, 0.1)
    np.testing.assert_array_equal(again.inverse_dynamics(q, q, q), model.inverse_dynamics(q, q, q))


def test_static_pose_weight_lands_on_the_vertical_residual(model):
    q = np.zeros(model.dof)
    tau = model.inverse_dynamics(q, q, q)
    assert tau[model.coordinate_index("pelvis_ty")] == pytest.approx(model.weight, rel=1e-12)


def test_bad_states_name_the_coordinate(model):
    q = np.zeros(model.dof)
    q[9] = np.nan
    with pytest.raises(robowalk.GaitDataError, match="knee_angle_r"):
        model.inverse_dynamics(q, np.zeros(model.dof), np.zeros(model.dof))
    with pytest.raises(robowalk.ConfigError, match=r"expected \(23,\)"):
        model.mass_matrix(np.zeros(3))
    with pytest.raises(robowalk.ConfigError, match="not a body"):
        model.point_jacobian("femur", (0, 0, 0), np.zeros(model.dof))


def test_standing_still_the_feet_share_the_weight(model):
    # motionless in double support: the two vertical forces carry the weight (the
    # minimum-norm split); on one foot, that foot carries it all
    q = np.zeros(model.dof)
    tau, w = model.contact_solve(q, q, q, "DSP")
    assert w[:, 4].sum() == pytest.approx(model.weight, rel=1e-9)
    assert np.all(w[:, 4] > 0.2 * model.weight)
    base = [model.coordinate_index(c) for c in model.coordinate_names if c.startswith("pelvis")]
    assert np.abs(tau[base]).max() < 1e-9 * model.weight
    tau, w = model.contact_solve(
        np.stack([q, q]), np.stack([q, q]), np.stack([q, q]), ["SSP_L", "FLIGHT"]
    )
    assert w[0, 0, 4] == pytest.approx(model.weight, rel=1e-9) and not w[0, 1].any()
    assert not w[1].any()  # flight: the residuals stay
    assert tau[1, model.coordinate_index("pelvis_ty")] == pytest.approx(model.weight, rel=1e-12)


def test_bad_contact_input_is_named(model):
    q = np.zeros(model.dof)
    with pytest.raises(robowalk.ConfigError, match="phase labels"):
        model.contact_solve(q, q, q, "SSP")
    with pytest.raises(robowalk.ConfigError, match="not a body"):
        model.contact_solve(q, q, q, "DSP", feet=("calcn_l", "heel"))
    with pytest.raises(robowalk.ConfigError, match="expected"):
        model.contact_solve(q, q, q, ["DSP", "DSP"])


def _edit(tmp_path: Path, source: Path, old: str, new: str, count: int = 2) -> Path:
    text = source.read_text()
    assert old in text
    out = tmp_path / source.name
    out.write_text(text.replace(old, new, count))
    return out


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        ('<CustomJoint name="hip_r">', '<EllipsoidJoint name="hip_r">', "supported joints"),
        ('<CustomJoint name="hip_r">', '<ScapulothoracicJoint name="hip_r">', "supported joints"),
        ("SimmSpline", "PiecewiseLinearFunction", "PiecewiseLinearFunction"),
        (
            "<coordinates>knee_angle_r</coordinates>",
            "<coordinates>knee_angle_r hip_flexion_r</coordinates>",
            "2 coordinates",
        ),
    ],
)
def test_unsupported_models_are_refused_naming_the_joint(tmp_path, old, new, message):
    path = _edit(tmp_path, datasets.WALK3D_MODEL, old, new)
    if "Joint" in new:  # close the retagged joint with its new tag
        text = path.read_text()
        start = text.index(new)
        end = text.index("</CustomJoint>", start)
        tag = new[1:].split()[0]
        path.write_text(text[:end] + f"</{tag}>" + text[end + len("</CustomJoint>") :])
    with pytest.raises(robowalk.ModelFileError, match=message) as err:
        robowalk.ExactModel.from_osim(path)
    assert str(path) in str(err.value) and re.search(r"line \d+", str(err.value))


def test_couplers_are_noted_and_coupled_coordinates_kept_in_radians(tmp_path):
    model = robowalk.ExactModel.from_osim(RAJAGOPAL)
    assert any("patellofemoral_knee_angle_r_con" in n for n in model.notes)
    beta = model.coordinate_index("knee_angle_r_beta")
    assert model.coordinate_kinds[beta] == "coupled"
    # an IK file in degrees: the rotational columns converted, the coupled one not
    n = 30
    t = np.linspace(0, 0.5, n)
    values = np.zeros((n, model.dof))
    values[:, model.coordinate_index("knee_angle_r")] = 40.0  # degrees
    values[:, beta] = 0.7  # radians, as OpenSim writes it
    path = tmp_path / "ik.mot"
    write_storage(path, t, model.coordinate_names, values, in_degrees=True)
    gait = robowalk.Gait.from_opensim(path, model=model, lowpass_hz=-1)
    assert gait.q[0, model.coordinate_index("knee_angle_r")] == pytest.approx(np.deg2rad(40))
    assert gait.q[0, beta] == pytest.approx(0.7)


def test_a_model_that_disagrees_with_the_force_plates_is_warned_about(tmp_path, model):
    for f in G2354.iterdir():
        shutil.copy(f, tmp_path)
    grf = read_storage(tmp_path / "subject01_walk1_grf.mot")
    values = np.array(grf.data[:, 1:])
    forces = [i for i, lab in enumerate(grf.labels[1:]) if "force_v" in lab]
    values[:, forces] *= 1.3
    write_storage(tmp_path / "subject01_walk1_grf.mot", grf.time, grf.labels[1:], values)
    with pytest.warns(UserWarning, match=r"force plates carry .* \(\+\d+ %\)"):
        robowalk.Gait.from_opensim(
            tmp_path / "subject01_walk1_ik.mot", tmp_path / "subject01_walk1_grf.xml", model=model
        )
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the bundled data agree (within 1 %)
        robowalk.Gait.from_opensim(datasets.WALK3D_MOTION, datasets.WALK3D_GRF, model=model)
        robowalk.Gait.default()


def test_walking_along_z_is_warned_about(tmp_path, model):
    ik = read_storage(datasets.WALK3D_MOTION)
    values = np.array(ik.data[:, 1:])
    values[:, list(ik.labels[1:]).index("pelvis_rotation")] += 90.0  # face ground z
    path = tmp_path / "ik.mot"
    write_storage(path, ik.time, ik.labels[1:], values, in_degrees=True)
    with pytest.warns(UserWarning, match="mainly along ground z"):
        robowalk.Gait.from_opensim(path, model=model)


def test_cli_id_runs_a_setup_and_writes_opensims_columns(tmp_path, capsys):
    out = tmp_path / "id"
    code = cli.main(["id", "--setup", str(datasets.WALK3D_ID_SETUP), "--out", str(out)])
    assert code == 0, capsys.readouterr().err
    sto = read_storage(out / "inverse_dynamics.sto")
    ref = read_storage(datasets.WALK3D_ID_REFERENCE)
    # OpenSim 4.6's column order (the stored file, older, is in coordinate order)
    order = robowalk.ExactModel.from_osim(datasets.WALK3D_MODEL).spec.output_order
    assert [lab.rsplit("_", 1)[0] for lab in sto.labels[1:]] == list(order)
    assert set(sto.labels) == set(ref.labels)
    for label in ref.labels[1:]:
        assert np.abs(sto.column(label) - ref.column(label)).max() < 1e-4


def test_cli_id_setup_refuses_other_input_options(tmp_path, capsys):
    code = cli.main(
        [
            "id",
            "--setup",
            str(datasets.WALK3D_ID_SETUP),
            "--lowpass",
            "8",
            "--out",
            str(tmp_path / "x"),
        ]
    )
    assert code == 2
    assert "--lowpass" in capsys.readouterr().err
    assert not (tmp_path / "x").exists()


def test_cli_warns_when_the_bundled_model_reads_another_motion(tmp_path, capsys):
    code = cli.main(
        ["id", "--motion", str(datasets.WALK3D_MOTION), "--grf", str(datasets.WALK3D_GRF),
         "--out", str(tmp_path / "x")]
    )  # fmt: skip
    err = capsys.readouterr().err
    assert code == 0, err
    assert "no --model given" in err and "bundled subject01 model" in err
    code = cli.main(["id", "--out", str(tmp_path / "y")])  # the bundled walk: no warning
    assert code == 0 and "warning" not in capsys.readouterr().err


# -- the sagittal reduction (docs/model.md §16.8) ---------------------------------------


def test_the_sagittal_reduction_of_a_planar_model_is_the_planar_readers_model():
    reduced = robowalk.ExactModel.from_osim(datasets.DEFAULT_MODEL).sagittal()
    planar = robowalk.HumanModel.from_osim(datasets.DEFAULT_MODEL, joints="ideal")
    assert reduced.coordinate_names == planar.coordinate_names
    gait = robowalk.Gait.default(planar)
    ours = reduced.inverse_dynamics(gait.q, gait.qd, gait.qdd, gait.loads)
    theirs = planar.inverse_dynamics(gait.q, gait.qd, gait.qdd, gait.loads)
    np.testing.assert_allclose(ours, theirs, rtol=0, atol=1e-10)
    np.testing.assert_allclose(
        reduced.mass_matrix(gait.q[7]), planar.mass_matrix(gait.q[7]), atol=1e-12
    )


def test_the_sagittal_reduction_of_gait2354_keeps_the_papers_coordinates(model):
    reduced = model.sagittal()
    assert reduced.coordinate_names == robowalk.HumanModel.default().coordinate_names
    assert reduced.total_mass == pytest.approx(model.total_mass, rel=1e-12)
    assert "subtalar_angle_r" in reduced.notes[0] and "hip_adduction_l" in reduced.notes[0]
    exact_gait = robowalk.Gait.from_opensim(
        datasets.WALK3D_MOTION, datasets.WALK3D_GRF, model=model
    )
    gait = robowalk.Gait.from_opensim(datasets.WALK3D_MOTION, datasets.WALK3D_GRF, model=reduced)
    exact = robowalk.inverse_dynamics(model, exact_gait)
    planar = robowalk.inverse_dynamics(reduced, gait)
    for knee in ("knee_angle_r", "knee_angle_l"):
        diff = exact.column(knee) - planar.column(knee)
        rms = float(np.sqrt(np.mean(diff**2)))
        assert 0.5 < rms < 4.0  # the 3D knee is not the planar ideal knee (§16.8: 2.9, 2.7)


def test_the_command_line_runs_the_device_on_the_3d_user(tmp_path, capsys):
    import json

    out = tmp_path / "a"
    files = ["--model", str(datasets.WALK3D_MODEL), "--motion", str(datasets.WALK3D_MOTION)]
    argv = ["analyze", *files, "--grf", str(datasets.WALK3D_GRF), "--out", str(out)]
    assert cli.main(argv) == 0
    captured = capsys.readouterr()
    assert (
        "read with its exact joints (23 coordinates): the device acts on this user" in captured.err
    )
    assert "window SSP_R: the trial cuts the left single support" in captured.err
    assert "27 of 27 reachable" in captured.out
    summary = json.loads((out / "summary.json").read_text())
    # the same numbers as the Python API's analysis of the 3D user (docs/model.md §16.10)
    model = robowalk.ExactModel.from_osim(datasets.WALK3D_MODEL)
    gait = robowalk.Gait.from_opensim(datasets.WALK3D_MOTION, datasets.WALK3D_GRF, model=model)
    a = robowalk.analyze(
        robowalk.AugmentedModel(model, gait), robowalk.Design.intuitive(), window="SSP_R"
    )
    for key in ("mean_knee_torque_right", "mean_knee_torque_right_without", "rms_motor_torque"):
        assert summary[key] == pytest.approx(a.summary()[key], rel=1e-12), key
    # and its figures draw the 3D user (the stick figure projects its bodies onto x-y)
    assert (
        cli.main(
            [
                "animate",
                *files,
                "--grf",
                str(datasets.WALK3D_GRF),
                "--out",
                str(tmp_path / "m"),
                "-q",
            ]
        )
        == 0
    )
    assert (tmp_path / "m" / "stick_figure.png").stat().st_size > 10_000


def test_the_cores_3d_bench_fixtures_are_up_to_date():
    """crates/robowalk-core/src/test_models/trees.rs is generated from the test models."""
    import runpy

    root = Path(__file__).resolve().parents[1]
    gen = runpy.run_path(str(root / "benches" / "gen_tree_fixtures.py"))
    assert gen["OUT"].read_text() == gen["render"](), "run python benches/gen_tree_fixtures.py"


@pytest.mark.parametrize("path", [datasets.WALK3D_MODEL, RAJAGOPAL])
def test_joint_reactions_obey_newtons_law_for_each_subtree(path):
    """The force a joint transmits into its child's subtree is what the subtree's bodies'
    COM accelerations need, less gravity and the loads on them (a Newton–Euler check
    independent of RNEA's recursion: the accelerations come from the kinematics)."""
    model = robowalk.ExactModel.from_osim(path)
    spec = model.spec
    children: dict[int, list[int]] = {}
    for j in spec.joints:
        children.setdefault(j.parent, []).append(j.child)

    def subtree(body: int) -> list[int]:
        out = [body]
        for c in children.get(body, []):
            out += subtree(c)
        return out

    rng = np.random.default_rng(3)
    q, qd, qdd = (rng.uniform(-1, 1, model.dof) * s for s in (1.0, 2.0, 5.0))
    foot = model.body_index("calcn_r")
    load = robowalk.PointLoad("calcn_r", np.array([0.3, 0.0, 0.1]), np.array([20.0, 500.0, -30.0]))
    reactions = model.joint_reactions(q, qd, qdd, [load])
    g = model.gravity
    for j in spec.joints:
        need = np.zeros(3)
        for b in subtree(j.child):
            body = spec.bodies[b]
            acc = model.point_kinematics(body.name, body.com, q, qd, qdd)[2]
            need += body.mass * (acc - g)
            if b == foot:
                need -= load.force
        np.testing.assert_allclose(
            reactions[j.name][3:], need, atol=1e-9 * (1 + np.abs(need).max())
        )
