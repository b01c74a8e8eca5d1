"""Subjects of other sizes: OpenSim's uniform scaling and the walk under dynamic similarity.

A model is scaled as OpenSim's ScaleTool does with one manual scale factor for every
body and ``preserve_mass_distribution`` on (docs/population.md §1): every length — segment
lengths, joint frame offsets, the knee's translation functions, the centres of mass and
the OpenSim body frames — by the length ratio ``λ = height / reference height``; every
mass by the mass ratio ``μ = mass / model mass`` (so the mass distribution is kept); every
``Izz`` by ``μ λ²``. Gravity is unchanged.

A walk is scaled under **dynamic similarity** (docs/population.md §2): the same Froude
number ``v² / (g l)`` with the same ``g``, so joint angles are kept as functions of the
scaled time ``t √λ``, the pelvis translations and the centre of pressure scale with
``λ``, speeds with ``√λ``, forces with ``μ`` and moments with ``μ λ``. The inverse
dynamics of the scaled walk on the scaled model is then exactly ``μ λ`` times the
original's joint moments.

>>> import robowalk
>>> model = robowalk.HumanModel.default()
>>> tall = model.scaled(height=1.90, mass=90.0)
>>> round(tall.height, 3), round(tall.total_mass, 3)
(1.9, 90.0)
"""

from __future__ import annotations

import csv
import dataclasses
import io
import math
import re
import xml.etree.ElementTree as ET
from collections.abc import Iterator, Sequence
from typing import TYPE_CHECKING

import numpy as np

from robowalk import datasets
from robowalk.errors import ConfigError, real_number
from robowalk.model_spec import BodySpec, ModelSpec

if TYPE_CHECKING:  # pragma: no cover
    from robowalk.gait import Gait
    from robowalk.model import HumanModel

__all__ = [
    "ANTHROPOMETRY",
    "HIP_HEIGHT_FRACTION",
    "Anthropometry",
    "HeadTop",
    "Subject",
    "anthropometry",
    "head_top_marker",
    "population",
    "scale_spec",
    "scaled_gait",
    "scaled_model",
    "standing_height",
]

#: Height of the hip joint (greater trochanter) above the floor as a fraction of stature
#: (Drillis & Contini 1966, as tabulated by Winter, *Biomechanics and Motor Control of
#: Human Movement*, Fig. 4.1): the fallback height estimate of models without a head
#: marker.
HIP_HEIGHT_FRACTION = 0.530

#: The shipped anthropometric table (ANSUR II stature and weight percentiles by sex; its
#: header cites the source and says how the rows were made).
ANTHROPOMETRY = datasets.DATA_DIR / "anthropometry.csv"

#: Marker names taken as the top of the head (case-insensitive).
_HEAD_MARKER = re.compile(r"^(top[._ ]?head|head[._ ]?top|vertex)$", re.IGNORECASE)


@dataclasses.dataclass(frozen=True)
class HeadTop:
    """A point at the top of the head, fixed in an OpenSim body frame (a model marker).

    Parameters
    ----------
    frame : str
        The OpenSim body the marker is fixed in (``"torso"``).
    x : float
        The marker's x in that frame (m).
    y : float
        The marker's y in that frame (m).
    marker : str
        The marker's name in the model file (``"Top.Head"``).
    """

    frame: str
    x: float
    y: float
    marker: str


def head_top_marker(path: str | None) -> HeadTop | None:
    """The model file's top-of-head marker (``Top.Head``, ``head_top`` or ``vertex``).

    Parameters
    ----------
    path : str or None
        The ``.osim`` file (already accepted by :func:`robowalk.io.osim.read_osim`).

    Returns
    -------
    HeadTop or None
        The first such marker of the file's MarkerSet, or ``None`` when the file has none
        (or cannot be read again).
    """
    if not path:
        return None
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError):
        return None
    for marker in root.iter("Marker"):
        name = marker.get("name", "")
        if not _HEAD_MARKER.match(name):
            continue
        frame = (marker.findtext("socket_parent_frame") or marker.findtext("body") or "").strip()
        location = (marker.findtext("location") or "").split()
        if not frame or len(location) < 2:
            continue
        try:
            x, y = float(location[0]), float(location[1])
        except ValueError:
            continue
        return HeadTop(frame.rsplit("/", 1)[-1], x, y, name)
    return None


def standing_height(model: HumanModel) -> float:
    """The model's standing height estimated from its geometry in its default pose.

    In the default pose (every coordinate 0: upright, legs straight, feet flat) the height
    is from the **floor**, the lowest of the heel and toe points (the origins of the
    ``calcn`` and ``toes`` frames, docs/model.md §2) to the **top of the head**. The planar
    model has no head body — the head, arms and trunk are one ``torso`` body — so the top
    of the head is the model file's top-of-head marker (``Top.Head`` in the bundled
    ``subject01.osim``) when it has one; otherwise it is estimated from the legs: the hip
    joint centre's height above the floor divided by :data:`HIP_HEIGHT_FRACTION` (0.530 of
    stature). A height stated by the user
    (``HumanModel.from_osim(..., joints="ideal", height=...)``) always wins over this
    estimate (:attr:`robowalk.HumanModel.height`).

    Parameters
    ----------
    model : HumanModel
        The model.

    Returns
    -------
    float
        The estimated standing height (m).
    """
    q = np.zeros(model.dof)
    sides = model.sides
    floor = min(
        float(model.point_kinematics(p, (0.0, 0.0), q)[1]) for p in (*sides.heels, *sides.toes)
    )
    head = getattr(model, "_head_top", None)
    if head is not None:
        top = float(model.point_kinematics(head.frame, (head.x, head.y), q)[1])
        return top - floor
    poses = model.body_poses(q)
    hip = max(float(poses[body][1]) for body in _hip_bodies(model))
    return (hip - floor) / HIP_HEIGHT_FRACTION


def _hip_bodies(model: HumanModel) -> list[str]:
    """The bodies carried by the hips (the pelvis's children on the way to each foot)."""
    spec = model.spec
    carrier = {j.child: j.parent for j in spec.joints}
    pelvis = next(i for i, b in enumerate(spec.bodies) if b.name == model.sides.pelvis)
    out = []
    for foot in model.sides.feet:
        body = next(i for i, b in enumerate(spec.bodies) if b.name == foot)
        while carrier.get(body, -1) not in (pelvis, -1):
            body = carrier[body]
        out.append(spec.bodies[body].name)
    return out


def scale_spec(spec: ModelSpec, length_ratio: float, mass_ratio: float) -> ModelSpec:
    """A model description scaled uniformly, as OpenSim's ScaleTool with mass distribution kept.

    Parameters
    ----------
    spec : ModelSpec
        The model description.
    length_ratio : float
        ``λ``: every length (offsets, centres of mass, frames) is multiplied by it.
    mass_ratio : float
        ``μ``: every mass is multiplied by it; ``Izz`` by ``μ λ²``.

    Returns
    -------
    ModelSpec
        The scaled description (angles and gravity unchanged; a note records the ratios).

    Raises
    ------
    ConfigError
        If a ratio is not a positive finite number.
    """
    lam = _ratio(length_ratio, "length_ratio")
    mu = _ratio(mass_ratio, "mass_ratio")
    bodies = tuple(
        BodySpec(b.name, b.mass * mu, (b.com[0] * lam, b.com[1] * lam), b.izz * mu * lam * lam)
        for b in spec.bodies
    )
    joints = tuple(dataclasses.replace(j, x=j.x * lam, y=j.y * lam) for j in spec.joints)
    frames = tuple(dataclasses.replace(f, x=f.x * lam, y=f.y * lam) for f in spec.frames)
    note = f"scaled uniformly: lengths × {lam:.12g}, masses × {mu:.12g} (docs/population.md §1)"
    return dataclasses.replace(
        spec, bodies=bodies, joints=joints, frames=frames, notes=(*spec.notes, note)
    )


def scaled_model(
    model: HumanModel,
    height: float | None = None,
    mass: float | None = None,
    *,
    reference_height: float | None = None,
) -> HumanModel:
    """A subject of another height and mass, scaled uniformly from ``model``.

    Parameters
    ----------
    model : HumanModel
        The model to scale.
    height : float, optional
        The new subject's standing height (m); default: the model's (no length change).
    mass : float, optional
        The new subject's mass (kg); default: the model's.
    reference_height : float, optional
        The height of ``model``'s subject (m), overriding
        :attr:`robowalk.HumanModel.height` (the
        stated or estimated height) in the length ratio ``height / reference_height``.

    Returns
    -------
    HumanModel
        The scaled model; its :attr:`~robowalk.HumanModel.height` is ``height`` (stated).

    Raises
    ------
    ConfigError
        If a height or mass is not a positive finite number.
    """
    from robowalk.model import HumanModel

    base = (
        model.height
        if reference_height is None
        else real_number(reference_height, "reference_height", minimum=0.0, strict=True)
    )
    target_height = (
        base if height is None else real_number(height, "height", minimum=0.0, strict=True)
    )
    target_mass = (
        model.total_mass if mass is None else real_number(mass, "mass", minimum=0.0, strict=True)
    )
    lam = target_height / base
    mu = target_mass / model.total_mass
    return HumanModel(scale_spec(model.spec, lam, mu), height=target_height)


def scaled_gait(gait: Gait, length_ratio: float, mass_ratio: float, model: HumanModel) -> Gait:
    """The walk of a subject ``λ`` times as tall and ``μ`` times as heavy, dynamically similar.

    Joint angles are kept as functions of the scaled time ``t √λ``; lengths (the pelvis
    translations, the loads' points) scale with ``λ``; angular rates with ``1/√λ`` and
    angular accelerations with ``1/λ``; linear speeds with ``√λ`` and linear accelerations
    not at all (``g`` is the same); forces with ``μ``; free moments with ``μ λ``.

    Parameters
    ----------
    gait : Gait
        The walk.
    length_ratio : float
        ``λ``, the new subject's height over the walk's subject's.
    mass_ratio : float
        ``μ``, the new subject's mass over the walk's subject's.
    model : HumanModel
        A model with the gait's coordinates (it says which are translations).

    Returns
    -------
    Gait
        The scaled walk (same phases and sample count).

    Raises
    ------
    ConfigError
        If a ratio is not a positive finite number, or the model's coordinates are not
        the gait's.
    """
    from robowalk.gait import Gait
    from robowalk.model import PointLoad

    lam = _ratio(length_ratio, "length_ratio")
    mu = _ratio(mass_ratio, "mass_ratio")
    if tuple(model.coordinate_names) != tuple(gait.coordinate_names):
        raise ConfigError(
            "scaled_gait: the model's coordinates are not the gait's: "
            f"{model.coordinate_names} vs {gait.coordinate_names}"
        )
    root = math.sqrt(lam)
    rotational = model.is_rotational()
    q_factor = np.where(rotational, 1.0, lam)
    qd_factor = np.where(rotational, 1.0 / root, root)
    qdd_factor = np.where(rotational, 1.0 / lam, 1.0)
    loads = tuple(
        PointLoad(
            load.body,
            np.asarray(load.point) * lam,
            np.asarray(load.force) * mu,
            np.asarray(load.torque) * (mu * lam),
        )
        for load in gait.loads
    )
    source = {
        **gait.source,
        "scaled": f"dynamic similarity: lengths × {lam:.12g}, masses × {mu:.12g}, "
        f"time × {root:.12g}",
    }
    return Gait(
        time=gait.time * root,
        q=gait.q * q_factor,
        qd=gait.qd * qd_factor,
        qdd=gait.qdd * qdd_factor,
        phase=gait.phase,
        coordinate_names=gait.coordinate_names,
        loads=loads,
        source=source,
    )


def _ratio(value: float, name: str) -> float:
    return real_number(value, name, minimum=0.0, strict=True)


# -- a population -------------------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class Anthropometry:
    """One row of the anthropometric table: a sex and percentile, its stature and mass.

    Parameters
    ----------
    sex : str
        ``"female"`` or ``"male"``.
    percentile : float
        The percentile (%) of both stature and mass.
    height : float
        Stature (m).
    mass : float
        Body mass (kg).
    """

    sex: str
    percentile: float
    height: float
    mass: float

    @property
    def label(self) -> str:
        """A short name, e.g. ``"female_p05"``."""
        return f"{self.sex}_p{self.percentile:02.0f}"


def anthropometry() -> tuple[Anthropometry, ...]:
    """The shipped table :data:`ANTHROPOMETRY` (ANSUR II, Gordon et al. 2014).

    Returns
    -------
    tuple of Anthropometry
        Every row, women then men, by increasing percentile.
    """
    text = ANTHROPOMETRY.read_text(encoding="utf-8")
    lines = [line for line in text.splitlines() if line and not line.startswith("#")]
    return tuple(
        Anthropometry(
            row["sex"], float(row["percentile"]), float(row["stature_m"]), float(row["mass_kg"])
        )
        for row in csv.DictReader(io.StringIO("\n".join(lines)))
    )


@dataclasses.dataclass(frozen=True, eq=False)
class Subject:
    """A scaled subject of a population: who, the model and the dynamically similar walk.

    Unpacks as ``model, gait = subject``.

    Parameters
    ----------
    label : str
        A short name (``"male_p95"``).
    sex : str
        ``"female"`` or ``"male"``.
    percentile : float
        The stature and mass percentile (%).
    height : float
        Stature (m).
    mass : float
        Body mass (kg).
    model : HumanModel
        The scaled model.
    gait : Gait
        The walk scaled under dynamic similarity.
    """

    label: str
    sex: str
    percentile: float
    height: float
    mass: float
    model: HumanModel
    gait: Gait

    def __iter__(self) -> Iterator[HumanModel | Gait]:
        return iter((self.model, self.gait))

    def __repr__(self) -> str:
        return (
            f"Subject({self.label!r}, {self.height:.3f} m, {self.mass:.1f} kg, "
            f"{self.gait.n_samples} samples)"
        )


def population(
    percentiles: Sequence[float] = (5, 50, 95),
    sexes: Sequence[str] = ("female", "male"),
    *,
    model: HumanModel | None = None,
    gait: Gait | None = None,
    reference_height: float | None = None,
) -> list[Subject]:
    """Subjects scaled from one model and walk to the shipped anthropometric percentiles.

    Each subject is ``model.scaled(height, mass)`` (docs/population.md §1) with
    ``gait.scaled(λ, μ)`` (§2), for every sex and percentile of the table
    :data:`~robowalk.scaling.ANTHROPOMETRY` (ANSUR II; the default is the 5th, 50th and
    95th percentile of women and of men, from the 5th-percentile woman to the
    95th-percentile man).

    Parameters
    ----------
    percentiles : sequence of float, default (5, 50, 95)
        Percentiles (%) present in the table (5, 25, 50, 75, 95).
    sexes : sequence of str, default ("female", "male")
        Which sexes.
    model : HumanModel, optional
        The model to scale (default: the bundled subject01).
    gait : Gait, optional
        Its walk (default: the bundled walk).
    reference_height : float, optional
        The height of ``model``'s subject (m), instead of :attr:`robowalk.HumanModel.height`.

    Returns
    -------
    list of Subject
        One per (sex, percentile), in the order given.

    Raises
    ------
    ConfigError
        A sex or percentile that the table does not have.
    """
    from robowalk.gait import Gait
    from robowalk.model import HumanModel

    model = HumanModel.default() if model is None else model
    gait = Gait.default(model) if gait is None else gait
    base = model.height if reference_height is None else _ratio(reference_height, "height")
    rows = {(r.sex, r.percentile): r for r in anthropometry()}
    out = []
    for sex in sexes:
        for p in percentiles:
            row = rows.get((sex, float(p)))
            if row is None:
                have = sorted({f"{s} {q:g}" for s, q in rows})
                raise ConfigError(
                    f"population: no row for {sex!r} at percentile {p!r} in "
                    f"{ANTHROPOMETRY.name}; it has {', '.join(have)}"
                )
            lam, mu = row.height / base, row.mass / model.total_mass
            scaled = model.scaled(height=row.height, mass=row.mass, reference_height=base)
            walk = scaled_gait(gait, lam, mu, model)
            out.append(Subject(row.label, sex, row.percentile, row.height, row.mass, scaled, walk))
    return out
