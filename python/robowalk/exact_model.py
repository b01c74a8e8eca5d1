"""An OpenSim model in 3D with OpenSim's exact joints (docs/model.md §16).

>>> import robowalk, numpy as np
>>> model = robowalk.ExactModel.from_osim("subject01_simbody.osim")   # doctest: +SKIP
>>> tau = model.inverse_dynamics(q, qd, qdd, loads)                     # doctest: +SKIP

The model keeps every body and every joint as OpenSim builds them (CustomJoint's
SpatialTransform with its spline-coupled knees, offset frames with orientations,
locked and coupled coordinates), so its inverse dynamics, mass matrix and centre of
mass are OpenSim's to round-off. Arrays follow :attr:`ExactModel.coordinate_names`
(OpenSim's CoordinateSet order), SI units, radians; functions take one state
``(dof,)`` or a trial ``(n, dof)`` and answer in the same shape.
"""

from __future__ import annotations

import os
import re
from collections.abc import Sequence
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike

from robowalk import _core
from robowalk.errors import ConfigError, real_array
from robowalk.io.osim.exact import read_osim_exact
from robowalk.io.osim.sagittal import sagittal_spec
from robowalk.model import (
    HumanModel,
    PointLoad,
    Sides,
    _StateArrays,
    _straight_to_core,
    _vector,
    load_wrenches,
)
from robowalk.tree_spec import TreeSpec

__all__ = ["ExactModel"]


class ExactModel(_StateArrays):
    """A 3D multibody model of a person with OpenSim's exact joints.

    Build one with :meth:`from_osim`. Immutable and safe to share between threads; it
    pickles (through its plain-data spec).

    Parameters
    ----------
    spec : TreeSpec
        The 3D description (what :func:`robowalk.io.osim.read_osim_exact` makes of an
        ``.osim`` file).
    """

    #: Components of a load's point and force: 3 (ground x, y, z).
    load_dims = 3

    def __init__(self, spec: TreeSpec):
        if not isinstance(spec, TreeSpec):
            raise ConfigError(f"spec: expected a TreeSpec, got {type(spec).__name__}")
        self._spec = spec
        self._core = _core.Tree(spec.to_dict())

    def __reduce__(self) -> tuple[object, ...]:
        return (ExactModel, (self._spec,))

    @classmethod
    def from_osim(cls, path: str | os.PathLike[str]) -> ExactModel:
        """Loads an OpenSim 4 ``.osim`` model with its joints as OpenSim defines them.

        Parameters
        ----------
        path : str or os.PathLike
            The model file.

        Returns
        -------
        ExactModel
            The model.

        Raises
        ------
        ModelFileError
            If the file cannot be read or uses a joint or function robowalk does not
            support (the message names the file, line and joint).
        """
        return cls(read_osim_exact(path))

    # -- description ----------------------------------------------------------------

    @property
    def spec(self) -> TreeSpec:
        """The plain-data description the model was built from."""
        return self._spec

    @property
    def name(self) -> str:
        """The model's name."""
        return self._spec.name

    @property
    def coordinate_names(self) -> tuple[str, ...]:
        """The coordinates, in the order of every ``q``."""
        return self._spec.coordinates

    @property
    def coordinate_kinds(self) -> tuple[str, ...]:
        """``"rotational"``, ``"translational"`` or ``"coupled"`` per coordinate."""
        return self._spec.coordinate_kinds

    @property
    def body_names(self) -> tuple[str, ...]:
        """The OpenSim bodies."""
        return tuple(b.name for b in self._spec.bodies)

    @property
    def total_mass(self) -> float:
        """Sum of the body masses (kg)."""
        return float(self._core.total_mass)

    @property
    def gravity(self) -> np.ndarray:
        """Gravity in ground, ``(3,)`` (m/s²)."""
        return np.array(self._core.gravity)

    @property
    def weight(self) -> float:
        """Body weight ``m |g|`` (N)."""
        return self.total_mass * float(np.linalg.norm(self.gravity))

    @property
    def notes(self) -> tuple[str, ...]:
        """What the reader noted (constraints ignored, as OpenSim's ID ignores them)."""
        return self._spec.notes

    def is_rotational(self) -> np.ndarray:
        """Which coordinates are angles in a storage file's degrees.

        Returns
        -------
        numpy.ndarray
            ``(dof,)`` booleans: ``True`` for a rotational coordinate. Coupled
            coordinates (Rajagopal's ``knee_angle_r_beta``) are ``False``: OpenSim
            writes them unconverted, in radians, even under ``inDegrees=yes``.
        """
        return np.array([k == "rotational" for k in self.coordinate_kinds], dtype=bool)

    def body_index(self, name: str) -> int:
        """The index of an OpenSim body.

        Parameters
        ----------
        name : str
            A body name (``"calcn_r"``).

        Returns
        -------
        int
            Its index (the second axis of the loads array).

        Raises
        ------
        ConfigError
            If the model has no such body (the message lists them).
        """
        if isinstance(name, str) and name in self.body_names:
            return self.body_names.index(name)
        raise ConfigError(
            f"body {name!r} is not a body of model {self.name!r}; it has "
            f"{', '.join(self.body_names)}"
        )

    def joint_of(self, coordinate: str) -> tuple[int, str]:
        """The joint a coordinate drives and the body that joint moves.

        Parameters
        ----------
        coordinate : str
            A coordinate name (``"ankle_angle_l"``).

        Returns
        -------
        tuple of (int, str)
            The joint's index in the model's joints (OpenSim's order) and its child
            body's name (``"talus_l"``).

        Raises
        ------
        ConfigError
            If no joint axis is driven by that coordinate.
        """
        c = self.coordinate_index(coordinate)
        for j, joint in enumerate(self._spec.joints):
            if any(axis.coordinate == c for axis in joint.axes):
                return j, self._spec.bodies[joint.child].name
        raise ConfigError(f"coordinate {coordinate!r} drives no joint of model {self.name!r}")

    @cached_property
    def sides(self) -> Sides:
        """The pelvis, feet, knees, heels and toes, found by OpenSim's naming."""
        return _find_sides(self)

    def sagittal(self) -> HumanModel:
        """The model reduced to the paper's planar form (docs/model.md §16.8).

        Returns
        -------
        HumanModel
            The planar model: the base's rotation about z and translations along x and y,
            each joint's flexion about z (knees ideal), everything else frozen at 0 and
            welded, read off the default pose; ``notes`` lists the frozen coordinates.
        """
        return HumanModel(sagittal_spec(self._spec, self.body_poses(np.zeros(self.dof))))

    def __repr__(self) -> str:
        return (
            f"ExactModel({self.name!r}, {self.dof} coordinates, {len(self.body_names)} "
            f"bodies, {self.total_mass:.2f} kg)"
        )

    # -- algorithms -----------------------------------------------------------------

    def inverse_dynamics(
        self,
        q: ArrayLike,
        qd: ArrayLike,
        qdd: ArrayLike,
        loads: Sequence[PointLoad] | np.ndarray | None = None,
    ) -> np.ndarray:
        """Generalized forces by RNEA, as OpenSim's InverseDynamicsSolver (§16.4).

        Parameters
        ----------
        q : array_like
            ``(dof,)`` or ``(n, dof)`` coordinates (rad, m).
        qd : array_like
            Their velocities, same shape.
        qdd : array_like
            Their accelerations, same shape.
        loads : sequence of PointLoad or numpy.ndarray, optional
            External loads: :class:`~robowalk.PointLoad` objects with 3-D points and
            forces (torques ``(3,)`` or ``(n, 3)``), or an ``(n, n_bodies, 6)`` array of
            ground-frame spatial forces (moment about the ground origin, force).

        Returns
        -------
        numpy.ndarray
            Generalized forces, same shape as ``q`` (N·m, N); every coordinate —
            locked, coupled or free — has its own, as in OpenSim.

        Raises
        ------
        ConfigError
            If the shapes do not match the model.
        GaitDataError
            If a value is not finite.
        """
        fast = _straight_to_core(self._core.inverse_dynamics, q, qd, qdd, loads)
        if fast is not None:
            return fast
        (qa, qda, qdda), single = self._states(q, qd, qdd)
        tau = self._core.inverse_dynamics(qa, qda, qdda, self._wrenches(loads, len(qa)))
        return tau[0] if single else tau

    def joint_reactions(
        self,
        q: ArrayLike,
        qd: ArrayLike,
        qdd: ArrayLike,
        loads: Sequence[PointLoad] | np.ndarray | None = None,
    ) -> dict[str, np.ndarray]:
        """Each joint's reaction on its child body (docs/model.md §16.4).

        Parameters
        ----------
        q : array_like
            ``(dof,)`` or ``(n, dof)`` coordinates.
        qd : array_like
            Their speeds, same shape.
        qdd : array_like
            Their accelerations, same shape.
        loads : sequence of PointLoad or numpy.ndarray, optional
            External loads, as for :meth:`inverse_dynamics`.

        Returns
        -------
        dict of str to numpy.ndarray
            ``{joint: (6,) or (n, 6)}``: the moment about the child body frame's origin
            (N·m) and the force (N) the parent exerts on the child through the joint,
            ground axes (zeros for a weld).
        """
        (qa, qda, qdda), single = self._states(q, qd, qdd)
        out = self._core.joint_reactions(qa, qda, qdda, self._wrenches(loads, len(qa)))
        names = self._core.joint_names
        return {name: (out[0, j] if single else out[:, j]) for j, name in enumerate(names)}

    def contact_solve(
        self,
        q: ArrayLike,
        qd: ArrayLike,
        qdd: ArrayLike,
        phase: ArrayLike,
        *,
        feet: tuple[str, str] | None = None,
        loads: Sequence[PointLoad] | np.ndarray | None = None,
    ) -> tuple[np.ndarray, np.ndarray]:
        """The ground contact solved from the dynamics (docs/model.md §16.9).

        In single support the stance foot carries the full 6-D wrench that zeroes the
        six base residuals (the generalized forces of the ground joint); in double
        support the two feet share it by the minimum-norm split; in flight nothing
        touches the ground.

        Parameters
        ----------
        q, qd, qdd : array_like
            ``(n, dof)`` (or ``(dof,)``) coordinates, speeds and accelerations.
        phase : array_like
            ``(n,)`` (or a scalar) gait phase labels: ``"SSP_L"``, ``"SSP_R"``,
            ``"DSP"``, ``"FLIGHT"`` (as ``Gait.phase``).
        feet : tuple of (str, str), optional
            The (left, right) bodies that touch the ground; default ``self.sides.feet``
            (``calcn_l``, ``calcn_r``).
        loads : sequence of PointLoad or numpy.ndarray, optional
            Other external loads, as for :meth:`inverse_dynamics`.

        Returns
        -------
        tau : numpy.ndarray
            ``(n, dof)`` generalized forces with the contact applied (the base rows are
            zero to round-off wherever a foot is down).
        wrenches : numpy.ndarray
            ``(n, 2, 6)`` each foot's wrench, left then right: the moment about the
            foot body's origin (N·m) and the force (N), ground axes; zeros off the
            ground.

        Raises
        ------
        ConfigError
            For an unknown phase label or body, or a model whose ground joint does not
            have six coordinates.
        """
        (qa, qda, qdda), single = self._states(q, qd, qdd)
        labels = np.atleast_1d(np.asarray(phase))
        if labels.shape != (len(qa),):
            raise ConfigError(f"phase has shape {labels.shape}, expected ({len(qa)},)")
        bits = {"FLIGHT": 0, "SSP_L": 1, "SSP_R": 2, "DSP": 3}
        unknown = sorted({str(p) for p in labels} - set(bits))
        if unknown:
            raise ConfigError(f"phase labels {unknown}: expected {', '.join(bits)}")
        left, right = feet if feet is not None else self.sides.feet
        contact = [bits[str(p)] for p in labels]
        tau, wrenches = self._core.contact_solve(
            qa,
            qda,
            qdda,
            (self.body_index(left), self.body_index(right)),
            contact,
            self._wrenches(loads, len(qa)),
        )
        return (tau[0], wrenches[0]) if single else (tau, wrenches)

    def mass_matrix(self, q: ArrayLike) -> np.ndarray:
        """The mass matrix ``M(q)`` (CRBA).

        Parameters
        ----------
        q : array_like
            ``(dof,)`` or ``(n, dof)`` coordinates.

        Returns
        -------
        numpy.ndarray
            ``(dof, dof)`` or ``(n, dof, dof)``.
        """
        qa, single = self._configurations(q)
        m = self._core.mass_matrix(qa)
        return m[0] if single else m

    def center_of_mass(
        self, q: ArrayLike, qd: ArrayLike | None = None, qdd: ArrayLike | None = None
    ) -> np.ndarray:
        """The whole-body centre of mass in ground.

        Parameters
        ----------
        q : array_like
            ``(dof,)`` or ``(n, dof)`` coordinates.
        qd : array_like, optional
            Velocities (default zero).
        qdd : array_like, optional
            Accelerations (default zero).

        Returns
        -------
        numpy.ndarray
            Without ``qd``/``qdd``: ``(3,)`` or ``(n, 3)`` position (m); with either,
            ``(3, 3)`` or ``(n, 3, 3)``: rows position, velocity, acceleration.
        """
        qa, single = self._configurations(q)
        zeros = np.zeros_like(qa)
        qda = zeros if qd is None else self._configurations(qd, "qd")[0]
        qdda = zeros if qdd is None else self._configurations(qdd, "qdd")[0]
        out = self._core.center_of_mass(qa, qda, qdda)
        out = out if (qd is not None or qdd is not None) else out[:, 0]
        return out[0] if single else out

    def point_kinematics(
        self,
        body: str,
        point: ArrayLike,
        q: ArrayLike,
        qd: ArrayLike | None = None,
        qdd: ArrayLike | None = None,
    ) -> np.ndarray:
        """Position, velocity and acceleration in ground of a point fixed in a body.

        Parameters
        ----------
        body : str
            The body.
        point : array_like
            ``(3,)`` the point in the body frame (m).
        q : array_like
            ``(dof,)`` or ``(n, dof)`` coordinates.
        qd : array_like, optional
            Velocities (default zero).
        qdd : array_like, optional
            Accelerations (default zero).

        Returns
        -------
        numpy.ndarray
            ``(3, 3)`` or ``(n, 3, 3)``: rows position (m), velocity (m/s),
            acceleration (m/s²).
        """
        index = self.body_index(body)
        p = _vector(point, 3, "point")
        qa, single = self._configurations(q)
        zeros = np.zeros_like(qa)
        qda = zeros if qd is None else self._configurations(qd, "qd")[0]
        qdda = zeros if qdd is None else self._configurations(qdd, "qdd")[0]
        out = self._core.point_kinematics(qa, qda, qdda, index, _triple(p))
        return out[0] if single else out

    def point_jacobian(self, body: str, point: ArrayLike, q: ArrayLike) -> np.ndarray:
        """The Jacobian of a body-fixed point's ground velocity at one configuration.

        Parameters
        ----------
        body : str
            The body.
        point : array_like
            ``(3,)`` the point in the body frame (m).
        q : array_like
            ``(dof,)`` coordinates.

        Returns
        -------
        numpy.ndarray
            ``(3, dof)`` (m/s per unit ``q̇``).
        """
        index = self.body_index(body)
        p = _vector(point, 3, "point")
        qa = np.ascontiguousarray(real_array(q, "q", finite=False))
        if qa.shape != (self.dof,):
            raise ConfigError(f"q has shape {qa.shape}; expected ({self.dof},)")
        return self._core.point_jacobian(qa, index, _triple(p))

    def body_poses(self, q: ArrayLike) -> dict[str, np.ndarray]:
        """Each body's pose in ground as a homogeneous matrix.

        Parameters
        ----------
        q : array_like
            ``(dof,)`` or ``(n, dof)`` coordinates.

        Returns
        -------
        dict of str to numpy.ndarray
            ``{body: (4, 4) or (n, 4, 4)}``.
        """
        qa, single = self._configurations(q)
        poses = self._core.body_poses(qa)
        return {
            name: (poses[0, i] if single else poses[:, i]) for i, name in enumerate(self.body_names)
        }

    # -- helpers --------------------------------------------------------------------

    def _wrenches(
        self, loads: Sequence[PointLoad] | np.ndarray | None, n: int
    ) -> np.ndarray | None:
        """Loads as ``(n, n_bodies, 6)`` ground-frame spatial forces (moment, force)."""
        return load_wrenches(self, loads, n, len(self.body_names), dims=3)


def _find_sides(model: ExactModel) -> Sides:
    """The bodies the device and the phase detection need, by OpenSim's naming."""
    spec = model.spec
    roots = [j for j in spec.joints if j.parent == -1]
    if not roots:
        raise ConfigError(f"model {model.name!r} has no joint to ground")
    pelvis = spec.bodies[roots[0].child].name
    names = set(model.body_names)

    def carried_by(pattern: str, side: str) -> tuple[str, str]:
        rx = re.compile(pattern + r".*_" + side + r"$")
        for j in spec.joints:
            for axis in j.axes:
                if axis.coordinate >= 0 and rx.search(spec.coordinates[axis.coordinate]):
                    return spec.coordinates[axis.coordinate], spec.bodies[j.child].name
        raise ConfigError(
            f"model {model.name!r}: no coordinate matching '{pattern}*_{side}' (robowalk "
            "finds knees and ankles by OpenSim's naming, e.g. knee_angle_l)"
        )

    out: dict[str, list[str]] = {k: [] for k in ("knees", "tibias", "feet", "heels", "toes")}
    for side in ("l", "r"):
        knee, tibia = carried_by("knee_angle", side)
        _, talus = carried_by("ankle", side)
        heel = f"calcn_{side}" if f"calcn_{side}" in names else talus
        out["knees"].append(knee)
        out["tibias"].append(tibia)
        out["feet"].append(heel)
        out["heels"].append(heel)
        out["toes"].append(f"toes_{side}" if f"toes_{side}" in names else heel)

    def pair(key: str) -> tuple[str, str]:
        left, right = out[key]
        return left, right

    return Sides(pelvis, pair("feet"), pair("knees"), pair("tibias"), pair("heels"), pair("toes"))


def _triple(p: np.ndarray) -> tuple[float, float, float]:
    return float(p[0]), float(p[1]), float(p[2])
