"""Users' own files, end to end: whatever a lab's .osim/.mot/.sto/ExternalLoads file
holds, building a HumanModel or a Gait from it gives a result or a package exception
(ModelFileError, MotionFileError, LoadsFileError, GaitDataError, ...), never a crash, a
Rust panic or a bare numpy/XML exception.

The reader-level corpus and property tests live in test_storage.py, test_loads.py and
test_osim.py (the manifests in tests/data/bad/). Here the same corpus and random
mutations of it go through the *whole* pipeline: reader → canonical spec → the Rust
model builder; motion → coordinates by name → units → smoothing → phases → Rust.
Plus random model specs straight into the core, units heuristics, entity bombs, and a
few seconds of the atheris fuzz targets of fuzz/ (skipped when atheris is missing).
"""

from __future__ import annotations

import dataclasses
import importlib.util
import re
import runpy
import shutil
import subprocess
import sys
import tempfile
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
from hypothesis import event, given
from hypothesis import strategies as st

import robowalk as rw
from robowalk import datasets, errors
from robowalk.io.osim import read_osim
from robowalk.model_spec import ModelSpec
from strategies import BAD_NUMBERS, FUZZ, outcome

ROOT = Path(__file__).resolve().parents[1]
BAD = Path(__file__).parent / "data" / "bad"
STORAGE_CASES = runpy.run_path(str(BAD / "manifest_storage.py"))["CASES"]
OSIM_CASES = runpy.run_path(str(BAD / "manifest_osim.py"))["CASES"]


# -- the corpus through the whole pipeline ---------------------------------------------


@pytest.mark.parametrize(
    ("filename", "cls", "fragment"), OSIM_CASES, ids=[c[0] for c in OSIM_CASES]
)
def test_osim_corpus_builds_or_fails_cleanly(filename: str, cls: str | None, fragment: str):
    result = outcome(lambda: rw.HumanModel.from_osim(BAD / filename, joints="ideal"))
    if cls is None:
        assert isinstance(result, rw.HumanModel), result
        q = np.zeros(result.dof)
        tau = result.inverse_dynamics(q, q, q)
        assert np.all(np.isfinite(tau))
    else:
        assert isinstance(result, getattr(errors, cls)), result
        assert fragment in str(result)


STORAGE_FILES = [c for c in STORAGE_CASES if not c[0].endswith(".xml")]


@pytest.mark.parametrize(
    ("filename", "cls", "fragment"), STORAGE_FILES, ids=[c[0] for c in STORAGE_FILES]
)
def test_storage_corpus_as_a_motion(model, filename: str, cls: str | None, fragment: str):
    # None of the corpus files has the model's coordinates: the reader's own error, or
    # (for the files that read) a MotionFileError listing the missing coordinates.
    result = outcome(lambda: rw.Gait.from_opensim(BAD / filename, model=model))
    assert isinstance(result, errors.MotionFileError), result
    if cls is None:
        assert "missing coordinate column(s) pelvis_tilt" in str(result)
    else:
        assert fragment in str(result)


LOADS_FILES = [c for c in STORAGE_CASES if c[0].endswith(".xml")]


@pytest.mark.parametrize(
    ("filename", "cls", "fragment"), LOADS_FILES, ids=[c[0] for c in LOADS_FILES]
)
def test_loads_corpus_with_the_walk(model, filename: str, cls: str | None, fragment: str):
    result = outcome(
        lambda: rw.Gait.from_opensim(datasets.WALK_MOTION, BAD / filename, model=model)
    )
    if cls is None:
        # The corpus loads' data (loads_data.mot) cover 0–0.05 s of the 2.5 s walk, and
        # partial coverage is a warning, so these read; the loads name the feet.
        assert isinstance(result, rw.Gait), result
    else:
        assert isinstance(result, errors.RobowalkError), result
        assert fragment in str(result)


# -- random model specs straight into the core -----------------------------------------

_DEFAULT_SPEC = read_osim(datasets.DEFAULT_MODEL)


@st.composite
def _mutated_specs(draw: st.DrawFn) -> ModelSpec:
    spec = _DEFAULT_SPEC
    bodies, joints, frames = list(spec.bodies), list(spec.joints), list(spec.frames)
    coordinates, gravity = list(spec.coordinates), spec.gravity
    for _ in range(draw(st.integers(1, 4))):
        what = draw(
            st.sampled_from(
                [
                    "mass",
                    "izz",
                    "com",
                    "parent",
                    "child",
                    "kind",
                    "coords",
                    "gravity",
                    "frame",
                    "name",
                    "drop_joint",
                    "drop_body",
                    "placement",
                    "coordinate_list",
                ]
            )
        )
        if what in ("mass", "izz", "com", "name", "drop_body") and bodies:
            i = draw(st.integers(0, len(bodies) - 1))
            b = bodies[i]
            if what == "mass":
                bodies[i] = dataclasses.replace(b, mass=draw(BAD_NUMBERS))
            elif what == "izz":
                bodies[i] = dataclasses.replace(b, izz=draw(BAD_NUMBERS))
            elif what == "com":
                bodies[i] = dataclasses.replace(b, com=(draw(BAD_NUMBERS), b.com[1]))
            elif what == "name":
                bodies[i] = dataclasses.replace(
                    b, name=draw(st.sampled_from(["", bodies[0].name, "x:y"]))
                )
            else:
                del bodies[i]
        elif what in ("parent", "child", "kind", "coords", "drop_joint", "placement") and joints:
            i = draw(st.integers(0, len(joints) - 1))
            j = joints[i]
            if what == "parent":
                joints[i] = dataclasses.replace(j, parent=draw(st.integers(-3, len(bodies) + 2)))
            elif what == "child":
                joints[i] = dataclasses.replace(j, child=draw(st.integers(-2, len(bodies) + 2)))
            elif what == "kind":
                joints[i] = dataclasses.replace(
                    j, kind=draw(st.sampled_from(["revolute", "planar", "ball", ""]))
                )
            elif what == "coords":
                new = draw(st.lists(st.sampled_from([*coordinates, "nope", ""]), max_size=4))
                joints[i] = dataclasses.replace(j, coordinates=tuple(new))
            elif what == "placement":
                joints[i] = dataclasses.replace(j, x=draw(BAD_NUMBERS), angle=draw(BAD_NUMBERS))
            else:
                del joints[i]
        elif what == "gravity":
            gravity = (draw(BAD_NUMBERS), draw(BAD_NUMBERS))
        elif what == "frame" and frames:
            i = draw(st.integers(0, len(frames) - 1))
            frames[i] = dataclasses.replace(
                frames[i], body=draw(st.integers(-2, len(bodies) + 3)), x=draw(BAD_NUMBERS)
            )
        elif what == "coordinate_list":
            coordinates = draw(st.lists(st.sampled_from([*coordinates, "extra"]), max_size=12))
    return dataclasses.replace(
        spec,
        bodies=tuple(bodies),
        joints=tuple(joints),
        frames=tuple(frames),
        coordinates=tuple(coordinates),
        gravity=gravity,
    )


@FUZZ
@given(_mutated_specs())
def test_random_model_specs_build_or_raise_model_error(spec: ModelSpec) -> None:
    result = outcome(lambda: rw.HumanModel(spec))
    event(type(result).__name__)
    if isinstance(result, errors.RobowalkError):
        assert isinstance(result, errors.ModelError), repr(result)
        return
    q = np.zeros(result.dof)
    outcome(lambda: result.inverse_dynamics(q, q, q))
    outcome(lambda: result.mass_matrix(q))


def test_core_refuses_nonpositive_masses_and_inertias() -> None:
    body = _DEFAULT_SPEC.bodies[1]
    # (A massless body is accepted, as OpenSim does; see the report on Izz > 0 with m = 0.)
    for field, value, fragment in [
        ("mass", -3.0, "mass"),
        ("izz", 0.0, "izz"),
        ("izz", -0.1, "izz"),
        ("mass", float("nan"), "mass"),
    ]:
        bodies = list(_DEFAULT_SPEC.bodies)
        bodies[1] = dataclasses.replace(body, **{field: value})
        with pytest.raises(errors.ModelError) as info:
            rw.HumanModel(dataclasses.replace(_DEFAULT_SPEC, bodies=tuple(bodies)))
        message = str(info.value).lower()
        assert fragment in message and body.name in str(info.value), str(info.value)


# -- random mutations of the bundled files, end to end ---------------------------------

_SMALL_OSIM = (BAD / "osim_valid_minimal.osim").read_text()
_3D_OSIM = datasets.WALK3D_MODEL.read_text()
_SETUP_XML = datasets.WALK3D_ID_SETUP.read_text()
_BIG_OSIM = datasets.DEFAULT_MODEL.read_text()
_NUMBER = re.compile(r"-?\d+\.?\d*(?:[eE][-+]?\d+)?")
_REPLACEMENTS = st.sampled_from(
    [
        "nan",
        "NaN",
        "inf",
        "-inf",
        "1e400",
        "-1",
        "0",
        "1e-400",
        "abc",
        "",
        "1,5",
        "0x10",
        "1e308",
        "-0",
        "   ",
        "1 2",
    ]
)


def _mutate_text(text: str, data: st.DataObject) -> str:
    kind = data.draw(
        st.sampled_from(["numbers", "truncate", "delete_lines", "duplicate_lines", "bytes", "tags"])
    )
    if kind == "numbers":
        spans = [m.span() for m in _NUMBER.finditer(text)]
        for _ in range(data.draw(st.integers(1, 6))):
            a, b = spans[data.draw(st.integers(0, len(spans) - 1))]
            text = text[:a] + data.draw(_REPLACEMENTS) + text[b:]
            spans = [m.span() for m in _NUMBER.finditer(text)]
        return text
    if kind == "truncate":
        return text[: data.draw(st.integers(0, len(text)))]
    lines = text.splitlines(keepends=True)
    if kind == "delete_lines":
        for _ in range(data.draw(st.integers(1, 5))):
            if lines:
                del lines[data.draw(st.integers(0, len(lines) - 1))]
        return "".join(lines)
    if kind == "duplicate_lines":
        for _ in range(data.draw(st.integers(1, 5))):
            i = data.draw(st.integers(0, len(lines) - 1))
            lines.insert(data.draw(st.integers(0, len(lines))), lines[i])
        return "".join(lines)
    if kind == "tags":
        # Swap an element's name for another one of the file (CustomJoint → BallJoint...).
        names = sorted(set(re.findall(r"<([A-Za-z_]\w*)", text)))
        if not names:
            return text
        old = data.draw(st.sampled_from(names))
        new = data.draw(st.sampled_from([*names, "BallJoint", "FreeJoint", "WeldJoint", "x"]))
        return re.sub(rf"(</?){old}\b", rf"\g<1>{new}", text, count=data.draw(st.integers(1, 3)))
    raw = bytearray(text.encode())
    for _ in range(data.draw(st.integers(1, 8))):
        raw[data.draw(st.integers(0, len(raw) - 1))] = data.draw(st.integers(0, 255))
    return raw.decode("utf-8", "surrogateescape")


def _write(folder: Path, name: str, text: str) -> Path:
    path = folder / name
    path.write_bytes(text.encode("utf-8", "surrogateescape"))
    return path


@FUZZ
@given(st.sampled_from(["small", "big"]), st.data())
def test_mutated_osim_builds_or_fails_cleanly(which: str, data: st.DataObject) -> None:
    text = _mutate_text(_SMALL_OSIM if which == "small" else _BIG_OSIM, data)
    with tempfile.TemporaryDirectory() as folder:
        path = _write(Path(folder), "model.osim", text)
        result = outcome(lambda: rw.HumanModel.from_osim(path, joints="ideal"))
    event(type(result).__name__)
    if isinstance(result, errors.RobowalkError):
        assert isinstance(result, errors.ModelError), repr(result)
        assert str(path) in str(result) or "model:" in str(result)


@pytest.mark.parametrize(
    ("filename", "cls", "fragment"), OSIM_CASES, ids=[c[0] for c in OSIM_CASES]
)
def test_osim_corpus_through_the_exact_reader_builds_or_fails_cleanly(filename, cls, fragment):
    result = outcome(lambda: rw.ExactModel.from_osim(BAD / filename))
    if isinstance(result, rw.ExactModel):
        q = np.zeros(result.dof)
        assert np.all(np.isfinite(result.inverse_dynamics(q, q, q)))
    else:
        assert isinstance(result, errors.ModelError), repr(result)


@FUZZ
@given(st.sampled_from(["small", "3d"]), st.data())
def test_mutated_osim_through_the_exact_reader_builds_or_fails_cleanly(which, data) -> None:
    text = _mutate_text(_SMALL_OSIM if which == "small" else _3D_OSIM, data)
    with tempfile.TemporaryDirectory() as folder:
        path = _write(Path(folder), "model.osim", text)
        result = outcome(lambda: rw.ExactModel.from_osim(path))
        if isinstance(result, rw.ExactModel):
            q = np.zeros(result.dof)
            result = outcome(lambda: result.inverse_dynamics(q, q, q))
    event(type(result).__name__)
    if isinstance(result, errors.RobowalkError):
        assert isinstance(result, errors.ModelError), repr(result)
        assert str(path) in str(result) or "model:" in str(result)


@FUZZ
@given(st.data())
def test_mutated_setup_files_are_read_or_refused_cleanly(data) -> None:
    with tempfile.TemporaryDirectory() as folder:
        for f in (datasets.DATA_DIR / "gait2354").iterdir():
            shutil.copy(f, folder)
        path = _write(Path(folder), "setup.xml", _mutate_text(_SETUP_XML, data))
        result = outcome(lambda: rw.InverseDynamicsSetup.from_xml(path))
    event(type(result).__name__)
    if isinstance(result, errors.RobowalkError):
        assert isinstance(result, errors.ModelError), repr(result)
        assert str(Path(folder)) in str(result)


_IK_TEXT = datasets.WALK_MOTION.read_text()
_GRF_XML = datasets.WALK_GRF.read_text()
_GRF_DATA_NAME = re.search(r"<datafile>\s*(.*?)\s*</datafile>", _GRF_XML).group(1)
_GRF_HEAD = "".join(datasets.WALK_GRF_DATA.read_text().splitlines(keepends=True)[:260])


def _grf_head_file() -> str:
    """The first 253 rows (0–0.42 s) of the GRF data, with nRows fixed."""
    lines = _GRF_HEAD.splitlines(keepends=True)
    rows = len(lines) - [ln.strip() for ln in lines].index("endheader") - 2
    return re.sub(r"nRows=\d+", f"nRows={rows}", _GRF_HEAD)


def _ik_head(rows: int) -> str:
    lines = _IK_TEXT.splitlines(keepends=True)
    end = [ln.strip() for ln in lines].index("endheader")
    body = lines[: end + 2 + rows]
    return re.sub(r"nRows=\d+", f"nRows={rows}", "".join(body))


@FUZZ
@given(st.integers(6, 25), st.sampled_from(["motion", "grf_xml", "grf_data"]), st.data())
def test_mutated_walk_files_give_a_gait_or_a_package_error(
    model, rows: int, target: str, data: st.DataObject
) -> None:
    motion, xml, grf = _ik_head(rows), _GRF_XML, _grf_head_file()
    if target == "motion":
        motion = _mutate_text(motion, data)
    elif target == "grf_xml":
        xml = _mutate_text(xml, data)
    else:
        grf = _mutate_text(grf, data)
    use_grf = data.draw(st.booleans())
    method = data.draw(st.sampled_from(["opensim", "scipy"]))
    with tempfile.TemporaryDirectory() as folder:
        folder = Path(folder)
        _write(folder, _GRF_DATA_NAME, grf)
        result = outcome(
            lambda: rw.Gait.from_opensim(
                _write(folder, "walk.mot", motion),
                _write(folder, "grf.xml", xml) if use_grf else None,
                model=model,
                method=method,
            )
        )
    event(type(result).__name__)
    if isinstance(result, rw.Gait):
        assert np.all(np.isfinite(result.q)) and np.all(np.isfinite(result.qdd))
        assert np.all(np.diff(result.time) > 0)
        # A gait that reads can be used.
        outcome(lambda: rw.inverse_dynamics(model, result, "none"))


# -- units, names, coverage ------------------------------------------------------------


def _rewrite_ik(
    tmp: Path,
    header: Callable[[str], str] = lambda h: h,
    values: Callable[[np.ndarray], np.ndarray] = lambda v: v,
    labels: Callable[[list[str]], list[str]] = lambda x: x,
) -> Path:
    storage = rw.io.storage.read_storage(datasets.WALK_MOTION)
    lines = _IK_TEXT.splitlines()
    end = [ln.strip() for ln in lines].index("endheader")
    head = header("\n".join(lines[: end + 1]))
    table = values(np.array(storage.data))
    names = labels(list(storage.labels))
    body = ["\t".join(names)] + ["\t".join(repr(float(x)) for x in row) for row in table]
    path = tmp / "walk.mot"
    path.write_text(
        re.sub(r"nColumns=\d+", f"nColumns={len(names)}", head) + "\n" + "\n".join(body) + "\n"
    )
    return path


def test_degrees_marked_as_radians_warn(model, tmp_path: Path) -> None:
    path = _rewrite_ik(tmp_path, header=lambda h: h.replace("inDegrees=yes", "inDegrees=no"))
    with pytest.warns(UserWarning, match=r"knee_angle_\w reaches .* rad with inDegrees=no"):
        rw.Gait.from_opensim(path, model=model)


def test_radians_marked_as_degrees_warn(model, tmp_path: Path) -> None:
    rotational = np.concatenate(([False], model.is_rotational()))
    storage = rw.io.storage.read_storage(datasets.WALK_MOTION)
    order = [storage.labels.index(c) for c in ("time", *model.coordinate_names)]

    def to_radians(v: np.ndarray) -> np.ndarray:
        v = v[:, order]
        v[:, rotational] = np.deg2rad(v[:, rotational])
        return v

    path = _rewrite_ik(tmp_path, values=to_radians, labels=lambda x: [x[i] for i in order])
    with pytest.warns(UserWarning, match="suggest the file is in radians"):
        rw.Gait.from_opensim(path, model=model)


def test_coordinates_are_mapped_by_name(model, tmp_path: Path) -> None:
    reference = rw.Gait.from_opensim(datasets.WALK_MOTION, model=model)
    storage = rw.io.storage.read_storage(datasets.WALK_MOTION)
    order = [0, *range(len(storage.labels) - 1, 0, -1)]

    def shuffle(v: np.ndarray) -> np.ndarray:
        return np.column_stack([v[:, order], np.ones(len(v))])

    path = _rewrite_ik(
        tmp_path, values=shuffle, labels=lambda x: [x[i] for i in order] + ["subtalar_angle_r"]
    )
    gait = rw.Gait.from_opensim(path, model=model)
    np.testing.assert_allclose(gait.q, reference.q, rtol=0, atol=1e-12)


def test_missing_coordinates_are_all_named(model, tmp_path: Path) -> None:
    rename = {"knee_angle_r": "knee_r", "hip_flexion_l": "hip_l"}
    path = _rewrite_ik(tmp_path, labels=lambda x: [rename.get(c, c) for c in x])
    with pytest.raises(errors.MotionFileError) as info:
        rw.Gait.from_opensim(path, model=model)
    message = str(info.value)
    assert str(path) in message
    assert "missing coordinate column(s) hip_flexion_l, knee_angle_r" in message or (
        "missing coordinate column(s) knee_angle_r, hip_flexion_l" in message
    )


@pytest.mark.parametrize(("rows", "method"), [(1, "opensim"), (5, "opensim"), (12, "scipy")])
def test_too_few_samples_to_differentiate(model, tmp_path: Path, rows: int, method: str) -> None:
    path = _write(tmp_path, "short.mot", _ik_head(rows))
    with pytest.raises(errors.GaitDataError, match=r"needs at least \d+ samples, got " + str(rows)):
        rw.Gait.from_opensim(path, model=model, method=method)


def test_time_not_increasing(model, tmp_path: Path) -> None:
    def swap(v: np.ndarray) -> np.ndarray:
        v[[10, 11], 0] = v[[11, 10], 0]
        return v

    with pytest.raises(errors.GaitDataError, match=r"strictly increasing.*sample 11"):
        rw.Gait.from_opensim(_rewrite_ik(tmp_path, values=swap), model=model)


def test_nan_in_motion_names_line_and_column(model, tmp_path: Path) -> None:
    def poke(v: np.ndarray) -> np.ndarray:
        v[20, 5] = np.nan
        return v

    with pytest.raises(errors.MotionFileError) as info:
        rw.Gait.from_opensim(_rewrite_ik(tmp_path, values=poke), model=model)
    label = rw.io.storage.read_storage(datasets.WALK_MOTION).labels[5]
    assert "line" in str(info.value) and label in str(info.value)


def test_grf_of_another_trial_is_refused(model, tmp_path: Path) -> None:
    def later(v: np.ndarray) -> np.ndarray:
        v[:, 0] += 100.0
        return v

    with pytest.raises(errors.LoadsFileError, match="no overlap"):
        rw.Gait.from_opensim(_rewrite_ik(tmp_path, values=later), datasets.WALK_GRF, model=model)


def test_grf_covering_part_of_the_motion_warns(model, tmp_path: Path) -> None:
    shutil.copy(datasets.WALK_GRF, tmp_path / "grf.xml")
    (tmp_path / _GRF_DATA_NAME).write_text(_grf_head_file())
    with pytest.warns(UserWarning, match="extrapolated"):
        rw.Gait.from_opensim(datasets.WALK_MOTION, tmp_path / "grf.xml", model=model)


# -- XML entity expansion (billion laughs) ---------------------------------------------

_BOMB = """<?xml version="1.0"?>
<!DOCTYPE lolz [
 <!ENTITY lol "lollollollollollollollollollol">
 <!ENTITY lol2 "&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;">
 <!ENTITY lol3 "&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;">
 <!ENTITY lol4 "&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;">
 <!ENTITY lol5 "&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;">
 <!ENTITY lol6 "&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;">
 <!ENTITY lol7 "&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;">
 <!ENTITY lol8 "&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;">
 <!ENTITY lol9 "&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;">
]>
<OpenSimDocument Version="40000">
<{root} name="x"><datafile>&lol9;</datafile></{root}>
</OpenSimDocument>
"""


@pytest.mark.parametrize(
    ("root", "read", "cls"),
    [
        ("Model", lambda p: rw.HumanModel.from_osim(p, joints="ideal"), errors.ModelFileError),
        ("ExternalLoads", lambda p: rw.io.loads.read_external_loads(p), errors.LoadsFileError),
    ],
)
def test_entity_expansion_is_refused(tmp_path: Path, root: str, read, cls) -> None:
    path = _write(tmp_path, "bomb.xml", _BOMB.format(root=root))
    with pytest.raises(cls):
        read(path)


# -- atheris: a few seconds of each fuzz target ----------------------------------------


@pytest.mark.skipif(importlib.util.find_spec("atheris") is None, reason="atheris not installed")
@pytest.mark.parametrize("target", ["storage", "loads", "osim", "osim_exact", "id_setup"])
def test_atheris_targets_find_nothing_in_a_few_seconds(target: str, tmp_path: Path) -> None:
    proc = subprocess.run(
        [
            sys.executable,
            str(ROOT / "fuzz" / "run.py"),
            "--target",
            target,
            "--seconds",
            "3",
            "--no-record",
            "--artifacts",
            str(tmp_path),
        ],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=ROOT,
    )
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert re.search(rf"{target}: \d+ executions", proc.stdout), proc.stdout
    assert "findings: 0" in proc.stdout, proc.stdout
