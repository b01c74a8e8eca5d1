"""Tests of ``robowalk info FILE``: what a model, motion or GRF file holds, human-readable
and as JSON, on the bundled files and on files the readers refuse."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

import robowalk
from robowalk import cli, datasets

BAD = Path(__file__).parent / "data" / "bad"


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = cli.main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def info(capsys, *argv: str) -> dict:
    code, out, err = run(capsys, "info", *argv, "--json")
    assert code == 0, err
    return json.loads(out)


def test_model(capsys, model: robowalk.HumanModel) -> None:
    data = info(capsys, str(datasets.DEFAULT_MODEL))
    assert data["kind"] == "model" and data["accepted"] is True
    assert data["mass_kg"] == pytest.approx(72.6, abs=1e-9)
    assert data["weight_N"] == pytest.approx(model.weight)
    assert [c["name"] for c in data["coordinates"]] == list(model.coordinate_names)
    units = {c["name"]: c["unit"] for c in data["coordinates"]}
    assert units["pelvis_tx"] == "m" and units["knee_angle_r"] == "rad"
    assert [b["name"] for b in data["bodies"]] == list(model.body_names)
    assert sorted(data["welded_into_others"]) == ["calcn_l", "calcn_r", "toes_l", "toes_r"]
    assert data["declared"]["coordinates"] == list(model.coordinate_names)
    assert data["device_attachment"]["knees"] == ["knee_angle_l", "knee_angle_r"]
    assert any("ideal revolute" in n for n in data["notes"])
    code, out, _ = run(capsys, "info", str(datasets.DEFAULT_MODEL))
    assert code == 0
    assert "mass 72.600 kg" in out and "weight 712.0 N" in out
    assert "welded into their parents" in out and "knee_angle_r (rad)" in out


@pytest.mark.parametrize(
    "name", ["osim_3d_balljoint.osim", "osim_negative_mass.osim", "osim_not_xml.osim"]
)
def test_refused_model_says_why(capsys, name: str) -> None:
    path = BAD / name
    with pytest.raises(robowalk.RobowalkError) as refused:
        robowalk.HumanModel.from_osim(path, joints="ideal")
    code, out, err = run(capsys, "info", str(path))
    assert code == 2, "a file robowalk cannot use exits 2"
    assert err == ""
    assert "REFUSED" in out and str(refused.value) in out
    code, out, _ = run(capsys, "info", str(path), "--json")
    assert code == 2
    data = json.loads(out)
    assert data["accepted"] is False and data["refused"] == str(refused.value)


def test_motion_with_and_without_grf(capsys, gait: robowalk.Gait) -> None:
    data = info(capsys, str(datasets.WALK_MOTION))
    assert data["kind"] == "motion"
    assert data["samples"] == 151 and data["rate_hz"] == pytest.approx(60.0)
    assert data["start_s"] == pytest.approx(0.0, abs=1e-6) and data["end_s"] == pytest.approx(2.5)
    assert data["in_degrees"] is True
    assert data["model"]["coordinates_missing"] == []
    assert data["phases"]["from"].startswith("the kinematics")
    assert "grf_weight" not in data
    data = info(capsys, str(datasets.WALK_MOTION), "--grf", str(datasets.WALK_GRF))
    ph = data["phases"]
    assert ph["from"].startswith("the GRF")
    # the same phases as the Gait the rest of robowalk uses
    assert ph["samples"] == {p: int(np.sum(gait.phase == p)) for p in robowalk.PHASES}
    assert len(ph["periods"]["SSP_L"]) == 2
    t0, _ = ph["periods"]["SSP_L"][0]
    assert t0 == pytest.approx(gait.time[gait.window("SSP_L")[0]])
    assert data["grf_weight"]["body_weight_N"] == pytest.approx(712.0, rel=0.01)
    code, out, _ = run(capsys, "info", str(datasets.WALK_MOTION), "--grf", str(datasets.WALK_GRF))
    assert code == 0
    assert "151 samples at 60 Hz, 0.000–2.500 s" in out
    assert "holds every coordinate" in out and "SSP_L" in out


def test_motion_lacking_coordinates(capsys, tmp_path: Path) -> None:
    text = datasets.WALK_MOTION.read_text().replace("lumbar_extension", "lumbar_other")
    path = tmp_path / "walk.mot"
    path.write_text(text)
    data = info(capsys, str(path))
    assert data["model"]["coordinates_missing"] == ["lumbar_extension"]
    assert data["model"]["extra_columns"] == ["lumbar_other"]
    assert "phases" not in data


def test_grf_xml_and_its_data(capsys, model: robowalk.HumanModel) -> None:
    data = info(capsys, str(datasets.WALK_GRF))
    assert data["kind"] == "external loads"
    assert data["samples"] == 1501 and data["rate_hz"] == pytest.approx(600.0)
    forces = data["forces"]
    assert {f["applied_to_body"] for f in forces.values()} == {"calcn_l", "calcn_r"}
    assert {f["side"] for f in forces.values()} == {"left", "right"}
    w = data["weight"]
    # the GRF's body weight agrees with the subject's model (72.6 kg) to 1 %
    assert w["body_weight_N"] == pytest.approx(model.weight, rel=0.01)
    assert w["mass_kg"] == pytest.approx(w["body_weight_N"] / 9.80665)
    assert w["cycles"] >= 1
    a, b = w["over_s"]
    assert 1.0 < b - a < 1.4, "one whole gait cycle (heel strike to heel strike)"
    assert set(data["phases"]["periods"]) == {"DSP", "SSP_L", "SSP_R"}
    mot = info(capsys, str(datasets.WALK_GRF_DATA))
    assert mot["kind"] == "ground reaction force data"
    assert mot["weight"] == w
    assert "phases" not in mot and "xml" in mot["note"]
    code, out, _ = run(capsys, "info", str(datasets.WALK_GRF))
    assert code == 0
    assert "body weight 714.8 N" in out and "calcn_l (left)" in out


def test_inverse_dynamics_output(capsys) -> None:
    data = info(capsys, str(datasets.WALK_ID_REFERENCE))
    assert data["kind"].startswith("generalized forces")
    assert "knee_angle_r_moment" in data["columns"]


def test_unreadable_files_are_one_line_errors(capsys, tmp_path: Path) -> None:
    for path, words in (
        (BAD / "mot_truncated_rows.mot", "mot_truncated_rows.mot"),
        (BAD / "loads_missing_datafile.xml", "loads_missing_datafile.xml"),
        (tmp_path / "missing.osim", "does not exist"),
        (tmp_path, "not a file"),
    ):
        code, out, err = run(capsys, "info", str(path))
        assert code == 2, path
        assert out == ""
        assert err.startswith("robowalk: error:") and words in err and err.count("\n") == 1
    other = tmp_path / "notes.txt"
    shutil.copy(datasets.WALK_MOTION, other)
    code, _, err = run(capsys, "info", str(other))
    assert code == 2 and "unknown kind of file" in err
