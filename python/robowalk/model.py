"""The planar human model: OpenSim's file in, numpy arrays in and out (docs/model.md §1–3).

>>> import robowalk, numpy as np
>>> model = robowalk.HumanModel.default()          # subject01.osim, ideal knees
>>> q = np.zeros(model.dof); q[2] = 0.95             # pelvis_ty = 0.95 m
>>> tau = model.inverse_dynamics(q, np.zeros(10), np.zeros(10))
>>> float(tau[2]) == model.weight                    # doctest: +SKIP

Every array follows the model's ``coordinate_names`` order (OpenSim's CoordinateSet
order), SI units, radians. Functions accept one state ``(dof,)`` or a trial
``(n, dof)`` and answer in the same shape. The heavy work runs in the Rust core
without the GIL.
"""

from __future__ import annotations

import os
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING, Any, Literal, overload

import numpy as np
from numpy.typing import ArrayLike

from robowalk import _core, datasets, scaling
from robowalk._arrays import read_only
from robowalk.errors import (
    ConfigError,
    GaitDataError,
    ModelFileError,
    RobowalkError,
    real_array,
    real_number,
)
from robowalk.io.osim import read_osim
from robowalk.model_spec import ModelSpec

if TYPE_CHECKING:
    from robowalk.exact_model import ExactModel

__all__ = ["HumanModel", "PointLoad", "Sides"]


@dataclass(frozen=True, eq=False)
class PointLoad:
    """An external load on a body, ground axes: a force at a point plus a free moment.

    Parameters
    ----------
    body : str
        The body, or any OpenSim body name of the model (``"calcn_r"``).
    point : array_like
        ``(n, 2)`` or ``(2,)`` application point in ground (m); ``(n, 3)`` or ``(3,)``
        for an :class:`~robowalk.ExactModel`.
    force : array_like
        ``(n, 2)`` or ``(2,)`` force in ground axes (N); 3 components for an
        ExactModel.
    torque : array_like, optional
        ``(n,)`` or scalar free moment about +z (N·m); ``(n, 3)`` or ``(3,)`` for an
        ExactModel; default 0.
    """

    body: str
    point: ArrayLike
    force: ArrayLike
    torque: ArrayLike = 0.0

    def __post_init__(self) -> None:
        # a private, read-only copy: the caller's arrays stay theirs, and an edit
        # cannot make the load disagree with what the core was given
        for name in ("point", "force", "torque"):
            value = getattr(self, name)
            if isinstance(value, (np.ndarray, list, tuple)):
                object.__setattr__(self, name, read_only(np.array(value, dtype=float)))


@dataclass(frozen=True)
class Sides:
    """The bodies and coordinates the device needs, per side ``(left, right)``.

    Parameters
    ----------
    pelvis : str
        The base body (the child of the planar ground joint).
    feet : tuple of (str, str)
        The bodies carried by the ankles.
    knees : tuple of (str, str)
        The knee coordinates (``knee_angle_l``, ``knee_angle_r``).
    knee_bodies : tuple of (str, str)
        The bodies carried by the knees (the tibias).
    heels : tuple of (str, str)
        The heel frames (``calcn_l``...), or the feet if the model has none.
    toes : tuple of (str, str)
        The toe frames (``toes_l``...), or the feet if the model has none.
    """

    pelvis: str
    feet: tuple[str, str]
    knees: tuple[str, str]
    knee_bodies: tuple[str, str]
    heels: tuple[str, str]
    toes: tuple[str, str]


class _StateArrays:
    """What the planar and the 3D model share: coordinates by name, and the shape
    checks of states (one ``(dof,)`` or a trial ``(n, dof)``)."""

    @property
    def name(self) -> str:
        """The model's name."""
        raise NotImplementedError

    @property
    def coordinate_names(self) -> tuple[str, ...]:
        """The coordinates, in the order of every ``q``."""
        raise NotImplementedError

    @property
    def dof(self) -> int:
        """The number of generalized coordinates (the length of ``q``)."""
        return len(self.coordinate_names)

    def coordinate_index(self, name: str) -> int:
        """The index of a coordinate in ``q``.

        Parameters
        ----------
        name : str
            A coordinate name, e.g. ``"knee_angle_r"``.

        Returns
        -------
        int
            Its position in :attr:`coordinate_names`.

        Raises
        ------
        ConfigError
            If the model has no such coordinate (the message lists them).
        """
        try:
            return self.coordinate_names.index(name)
        except ValueError:
            raise ConfigError(
                f"model {self.name!r} has no coordinate {name!r}; "
                f"it has {', '.join(self.coordinate_names)}"
            ) from None

    def _configurations(self, q: ArrayLike, name: str = "q") -> tuple[np.ndarray, bool]:
        a = real_array(q, name, finite=False)
        if a.ndim == 1 and a.shape[0] == self.dof:
            single, a = True, a[None, :]
        elif a.ndim == 2 and a.shape[1] == self.dof:
            single = False
        else:
            raise ConfigError(
                f"{name} has shape {a.shape}; expected ({self.dof},) or (n, {self.dof})"
            )
        # Finiteness is checked by the core, which names the sample and coordinate.
        return np.ascontiguousarray(a), single

    def _states(
        self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike
    ) -> tuple[tuple[np.ndarray, np.ndarray, np.ndarray], bool]:
        qa, single = self._configurations(q, "q")
        qda, _ = self._configurations(qd, "qd")
        qdda, _ = self._configurations(qdd, "qdd")
        if not (qa.shape == qda.shape == qdda.shape):
            raise ConfigError(
                f"q, qd, qdd must have the same shape; got {qa.shape}, {qda.shape}, {qdda.shape}"
            )
        return (qa, qda, qdda), single


class HumanModel(_StateArrays):
    """A planar (sagittal) multibody model of a person, from an OpenSim model file.

    Build one with :meth:`from_osim` or :meth:`default`. The model is immutable and
    safe to share between threads.

    Parameters
    ----------
    spec : ModelSpec
        The canonical planar description (what :func:`robowalk.io.osim.read_osim`
        makes of an ``.osim`` file).
    height : float, optional
        The subject's standing height (m), if known (see :attr:`height`).

    Examples
    --------
    >>> import numpy as np
    >>> import robowalk
    >>> model = robowalk.HumanModel.default()
    >>> model.dof, round(model.total_mass, 2)
    (10, 72.6)
    >>> q = np.zeros(model.dof)
    >>> model.inverse_dynamics(q, q, q).shape
    (10,)
    """

    def __init__(self, spec: ModelSpec, *, height: float | None = None):
        self._spec = spec
        self._core = _core.Model(spec.to_dict())
        #: The subject's standing height as stated (m), or None (then estimated).
        self._height = None if height is None else _positive(height, "height")
        #: The model file's top-of-head marker, if any (the height estimate's top).
        self._head_top: scaling.HeadTop | None = None

    def __reduce__(self) -> tuple[object, ...]:
        # Rebuilt from the plain-data spec: the core object itself does not pickle.
        return (_restore, (self._spec, self._height, self._head_top))

    # -- construction ---------------------------------------------------------------

    @overload
    @classmethod
    def from_osim(
        cls,
        path: str | os.PathLike[str],
        *,
        joints: Literal["exact"] = ...,
        height: None = None,
    ) -> ExactModel: ...

    @overload
    @classmethod
    def from_osim(
        cls,
        path: str | os.PathLike[str],
        *,
        joints: Literal["ideal"],
        height: float | None = None,
    ) -> HumanModel: ...

    @classmethod
    def from_osim(
        cls,
        path: str | os.PathLike[str],
        *,
        joints: str = "exact",
        height: float | None = None,
    ) -> HumanModel | ExactModel:
        """Loads an OpenSim ``.osim`` model, by default as OpenSim builds it.

        With ``joints="exact"`` (the default) the file is read as OpenSim sees it: an
        :class:`~robowalk.ExactModel` with every joint's SpatialTransform (spline-coupled
        knees, offset frames, 3D bodies; docs/model.md §14, §16), whose inverse dynamics
        is OpenSim's to round-off. It takes the device as the planar model does
        (:class:`~robowalk.AugmentedModel`, :func:`~robowalk.optimize`, ...; §16.10).

        With ``joints="ideal"`` it is reduced to the paper's planar form (docs/model.md
        §1): welded bodies (talus + calcn + toes) become one foot; a CustomJoint knee
        whose translations follow the knee angle becomes an ideal revolute knee at the
        translations' value at knee angle 0. :meth:`default` is that reduction of the
        bundled subject01.

        Parameters
        ----------
        path : str or os.PathLike
            The ``.osim`` file (OpenSim 4.x).
        joints : {"exact", "ideal"}, default "exact"
            How the joints are read (above).
        height : float, optional
            With ``joints="ideal"``: the subject's standing height (m), if known;
            otherwise :attr:`height` is estimated from the model's geometry
            (docs/population.md §1).

        Returns
        -------
        ExactModel or HumanModel
            ``ExactModel`` for ``joints="exact"``, ``HumanModel`` for ``"ideal"``.

        Raises
        ------
        ModelFileError
            For a file that cannot be read or a joint, function or body the reader does
            not support (outside the planar subset with ``"ideal"``); the message names
            the joint, body or field (and the line).
        ConfigError
            For an unknown ``joints``, or a ``height`` with exact joints.
        """
        if not isinstance(path, (str, os.PathLike)):
            raise ModelFileError(
                None, f"from_osim(path): expected a file path (str or os.PathLike), got {path!r}"
            )
        if joints == "exact":
            if height is not None:
                raise ConfigError(
                    "from_osim(height=...): a stated height applies to the paper's planar "
                    "model; pass joints='ideal' with it"
                )
            from robowalk.exact_model import ExactModel

            return ExactModel.from_osim(path)
        if joints != "ideal":
            raise ConfigError(f"from_osim(joints={joints!r}): expected 'exact' or 'ideal'")
        model = cls(read_osim(path), height=height)
        model._head_top = scaling.head_top_marker(model.spec.source)
        return model

    @classmethod
    def default(cls) -> HumanModel:
        """The paper's model: the bundled ``subject01.osim`` (gait10dof18musc scaled to
        the walk's subject) in the paper's planar form with ideal knees.

        Returns
        -------
        HumanModel
            ``from_osim(datasets.DEFAULT_MODEL, joints="ideal")`` (72.6 kg), the model of
            ``analyze``, ``optimize`` and ``compare`` when none is given.
        """
        return cls.from_osim(datasets.DEFAULT_MODEL, joints="ideal")

    # -- description ----------------------------------------------------------------

    @property
    def spec(self) -> ModelSpec:
        """The canonical planar description the model was built from."""
        return self._spec

    @property
    def name(self) -> str:
        """The model's name (the ``<Model name=...>`` of the file)."""
        return self._spec.name

    @cached_property
    def coordinate_names(self) -> tuple[str, ...]:
        """Generalized coordinates in ``q`` order (OpenSim's CoordinateSet order)."""
        return tuple(self._core.coordinate_names)

    @property
    def body_names(self) -> tuple[str, ...]:
        """The model's rigid bodies (welded groups named after their root, e.g. ``talus_r``)."""
        return tuple(b.name for b in self._spec.bodies)

    @property
    def total_mass(self) -> float:
        """The sum of the body masses (kg)."""
        return float(self._core.total_mass)

    @property
    def gravity(self) -> np.ndarray:
        """Gravity in ground axes (m/s²)."""
        return np.array(self._core.gravity)

    @property
    def weight(self) -> float:
        """Body weight ``m |g|`` (N)."""
        return self.total_mass * float(np.linalg.norm(self.gravity))

    @property
    def height(self) -> float:
        """The subject's standing height (m): as stated, else estimated from the geometry.

        Stated with ``HumanModel.from_osim(path, joints="ideal", height=...)`` or set by
        :meth:`scaled`;
        otherwise :func:`robowalk.scaling.standing_height`: floor (lowest heel/toe point)
        to the top of the head (the file's ``Top.Head`` marker, else the hip height /
        0.530) in the default pose (docs/population.md §1).
        """
        if self._height is not None:
            return self._height
        return scaling.standing_height(self)

    def scaled(
        self,
        height: float | None = None,
        mass: float | None = None,
        *,
        reference_height: float | None = None,
    ) -> HumanModel:
        """A subject of another height and mass, as OpenSim's ScaleTool scales uniformly.

        Lengths scale by ``height / reference_height``, masses by ``mass /
        total_mass`` (the mass distribution is kept) and ``Izz`` by ``m l²``
        (docs/population.md §1; :func:`robowalk.scaling.scaled_model`).

        Parameters
        ----------
        height : float, optional
            The new standing height (m); default: this model's.
        mass : float, optional
            The new mass (kg); default: this model's.
        reference_height : float, optional
            This model's subject's height (m), instead of :attr:`height`.

        Returns
        -------
        HumanModel
            The scaled model, whose :attr:`height` is ``height``.

        Raises
        ------
        ConfigError
            If a height or mass is not a positive finite number.
        """
        return scaling.scaled_model(self, height, mass, reference_height=reference_height)

    @property
    def notes(self) -> tuple[str, ...]:
        """What the reader simplified (e.g. the ideal knee centres used)."""
        return self._spec.notes

    def body_index(self, name: str) -> int:
        """The index of a body, in the core's expanded tree.

        Parameters
        ----------
        name : str
            A body name or any OpenSim body frame name of the model (``"calcn_r"``).

        Returns
        -------
        int
            The body's index (as in the second axis of :meth:`robowalk.Gait.load_wrenches`).

        Raises
        ------
        ConfigError
            If ``name`` is not a body or frame of the model.
        """
        if not isinstance(name, str):
            raise ConfigError(
                f"body {name!r}: expected a body or frame name (str) of model {self.name!r}"
            )
        return int(self._core.body_index(name))

    def is_rotational(self) -> np.ndarray:
        """Which coordinates are angles rather than lengths.

        Returns
        -------
        numpy.ndarray
            ``(dof,)`` booleans: ``True`` for an angle (rad), ``False`` for a length (m).
        """
        rotational = np.ones(self.dof, dtype=bool)
        for joint in self._spec.joints:
            if joint.kind == "planar":
                for name in joint.coordinates[1:]:
                    rotational[self.coordinate_index(name)] = False
        return rotational

    @cached_property
    def sides(self) -> Sides:
        """The pelvis, feet, knees, heels and toes, found by OpenSim's naming (``*_l``/``*_r``)."""
        return _find_sides(self)

    def __repr__(self) -> str:
        return (
            f"HumanModel({self.name!r}, {self.dof} coordinates, "
            f"{len(self._spec.bodies)} bodies, {self.total_mass:.2f} kg)"
        )

    # -- dynamics -------------------------------------------------------------------

    def inverse_dynamics(
        self,
        q: ArrayLike,
        qd: ArrayLike,
        qdd: ArrayLike,
        loads: Sequence[PointLoad] | np.ndarray | None = None,
    ) -> np.ndarray:
        """Generalized forces ``τ = M q̈ + C + G − Σ Jᵀ f_ext`` by RNEA (docs/model.md §3.1).

        Parameters
        ----------
        q : array_like
            ``(dof,)`` or ``(n, dof)`` coordinates (rad, m).
        qd : array_like
            Their velocities, same shape (rad/s, m/s).
        qdd : array_like
            Their accelerations, same shape (rad/s², m/s²).
        loads : sequence of PointLoad or numpy.ndarray, optional
            External loads: :class:`PointLoad` objects (each with ``(n, ...)`` or
            constant arrays), or a raw ``(n, n_core_bodies, 3)`` array of ground-frame
            spatial forces ``(moment about the ground origin (N·m), fx (N), fy (N))``.

        Returns
        -------
        numpy.ndarray
            Generalized forces, same shape as ``q`` (N·m for angles, N for the pelvis
            translations; the first three are the pelvis residuals, as OpenSim reports).

        Raises
        ------
        ConfigError
            If the shapes do not match the model.
        GaitDataError
            If a value is not finite (the message names the sample and coordinate).
        """
        fast = _straight_to_core(self._core.inverse_dynamics, q, qd, qdd, loads)
        if fast is not None:
            return fast[0]
        states, single = self._states(q, qd, qdd)
        tau, _ = self._core.inverse_dynamics(*states, self._wrenches(loads, len(states[0])), False)
        return tau[0] if single else tau

    def joint_reactions(
        self,
        q: ArrayLike,
        qd: ArrayLike,
        qdd: ArrayLike,
        loads: Sequence[PointLoad] | np.ndarray | None = None,
        frame: str = "ground",
    ) -> dict[str, np.ndarray]:
        """Each joint's reaction force (parent on child, N) by RNEA (docs/model.md §3.1).

        Parameters
        ----------
        q : array_like
            ``(dof,)`` or ``(n, dof)`` coordinates (rad, m).
        qd : array_like
            Their velocities, same shape (rad/s, m/s).
        qdd : array_like
            Their accelerations, same shape (rad/s², m/s²).
        loads : sequence of PointLoad or numpy.ndarray, optional
            External loads, as for :meth:`inverse_dynamics`.
        frame : {"ground", "child"}, optional
            The axes of the forces: ground's (default) or the child body's.

        Returns
        -------
        dict of str to numpy.ndarray
            ``{joint name: (n, 2) or (2,)}`` force (N) for every joint (the knee's is
            the paper's bone-on-bone force); the planar base's entry is the base
            residual force.

        Raises
        ------
        ConfigError
            If ``frame`` is not one of the two, or the shapes do not match the model.
        """
        if frame not in ("ground", "child"):
            raise ConfigError(f"frame {frame!r}: expected 'ground' or 'child'")
        states, single = self._states(q, qd, qdd)
        _, rx = self._core.inverse_dynamics(*states, self._wrenches(loads, len(states[0])), True)
        if frame == "child":
            angle = self._core.body_poses(states[0])[:, :, 2]
            c, s = np.cos(angle), np.sin(angle)
            rx = np.stack(
                (c * rx[..., 0] + s * rx[..., 1], -s * rx[..., 0] + c * rx[..., 1]), axis=-1
            )
        names = self._core.joint_names
        return {
            name: (rx[0, i] if single else rx[:, i])
            for i, name in enumerate(names)
            if ":" not in name
        }

    def newton_euler(
        self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike, loads: np.ndarray | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        """The non-recursive Newton–Euler solution at one state (docs/model.md §3.2).

        Parameters
        ----------
        q : array_like
            ``(dof,)`` coordinates (rad, m).
        qd : array_like
            ``(dof,)`` velocities (rad/s, m/s).
        qdd : array_like
            ``(dof,)`` accelerations (rad/s², m/s²).
        loads : numpy.ndarray, optional
            ``(n_core_bodies, 3)`` (or ``(1, n_core_bodies, 3)``) ground-frame spatial
            forces, as for :meth:`inverse_dynamics`.

        Returns
        -------
        tau : numpy.ndarray
            ``(dof,)`` generalized forces (N·m, N).
        wrench : numpy.ndarray
            ``(n_core_bodies, 3)``: each joint's wrench on its child at the joint
            centre, ground axes: moment (N·m), fx, fy (N).

        Raises
        ------
        ConfigError
            If ``q`` is a trial ``(n, dof)`` rather than one state.
        """
        states, single = self._states(q, qd, qdd)
        if not single:
            raise ConfigError("newton_euler takes one state: q, qd, qdd of shape (dof,)")
        if loads is not None:
            nb = int(self._core.body_count)
            if isinstance(loads, np.ndarray) and loads.shape == (nb, 3):
                loads = loads[None]
            loads = self._wrenches(loads, 1)[0]
        return self._core.newton_euler(*(s[0] for s in states), loads)

    def mass_matrix(self, q: ArrayLike) -> np.ndarray:
        """The joint-space mass matrix ``M(q)`` by CRBA.

        Parameters
        ----------
        q : array_like
            ``(dof,)`` or ``(n, dof)`` coordinates (rad, m).

        Returns
        -------
        numpy.ndarray
            ``(dof, dof)`` or ``(n, dof, dof)`` (kg·m², kg·m, kg).
        """
        qa, single = self._configurations(q)
        m = self._core.mass_matrix(qa)
        return m[0] if single else m

    def bias_forces(self, q: ArrayLike, qd: ArrayLike) -> np.ndarray:
        """The bias forces ``C(q, q̇) + G(q)`` at one state.

        Parameters
        ----------
        q : array_like
            ``(dof,)`` coordinates (rad, m).
        qd : array_like
            ``(dof,)`` velocities (rad/s, m/s).

        Returns
        -------
        numpy.ndarray
            ``(dof,)`` generalized forces (N·m for angles, N for lengths).
        """
        return self._core.bias_forces(self._state(q, "q"), self._state(qd, "qd"))

    def gravity_forces(self, q: ArrayLike) -> np.ndarray:
        """The gravity forces ``G(q)`` at one configuration.

        Parameters
        ----------
        q : array_like
            ``(dof,)`` coordinates (rad, m).

        Returns
        -------
        numpy.ndarray
            ``(dof,)`` generalized forces (N·m for angles, N for lengths).
        """
        return self._core.gravity_forces(self._state(q, "q"))

    # -- kinematics -----------------------------------------------------------------

    def center_of_mass(
        self, q: ArrayLike, qd: ArrayLike | None = None, qdd: ArrayLike | None = None
    ) -> np.ndarray:
        """The whole-body centre of mass in ground.

        Parameters
        ----------
        q : array_like
            ``(dof,)`` or ``(n, dof)`` coordinates (rad, m).
        qd : array_like, optional
            Velocities, same shape (rad/s, m/s); zero if only ``qdd`` is given.
        qdd : array_like, optional
            Accelerations, same shape (rad/s², m/s²); zero if only ``qd`` is given.

        Returns
        -------
        numpy.ndarray
            Without ``qd`` and ``qdd``: ``(2,)`` or ``(n, 2)`` position (m). With either:
            ``(6,)`` or ``(n, 6)`` = x, y (m), vx, vy (m/s), ax, ay (m/s²).
        """
        qa, single = self._configurations(q)
        full = qd is not None or qdd is not None
        zeros = np.zeros_like(qa)
        qda = zeros if qd is None else self._configurations(qd, "qd")[0]
        qdda = zeros if qdd is None else self._configurations(qdd, "qdd")[0]
        out = self._core.center_of_mass(qa, qda, qdda)
        out = out if full else out[:, :2]
        return out[0] if single else out

    def point_kinematics(
        self,
        body: str,
        point: ArrayLike,
        q: ArrayLike,
        qd: ArrayLike | None = None,
        qdd: ArrayLike | None = None,
    ) -> np.ndarray:
        """Position, velocity and acceleration (ground) of a point fixed in a body.

        Parameters
        ----------
        body : str
            A body or OpenSim body frame name (``"calcn_r"``).
        point : array_like
            ``(2,)`` the point in that frame (m).
        q : array_like
            ``(dof,)`` or ``(n, dof)`` coordinates (rad, m).
        qd : array_like, optional
            Velocities, same shape (rad/s, m/s); default zero.
        qdd : array_like, optional
            Accelerations, same shape (rad/s², m/s²); default zero.

        Returns
        -------
        numpy.ndarray
            ``(6,)`` or ``(n, 6)``: x, y (m), vx, vy (m/s), ax, ay (m/s²).
        """
        index, local = self._local_point(body, point)
        qa, single = self._configurations(q)
        zeros = np.zeros_like(qa)
        qda = zeros if qd is None else self._configurations(qd, "qd")[0]
        qdda = zeros if qdd is None else self._configurations(qdd, "qdd")[0]
        out = self._core.point_kinematics(qa, qda, qdda, index, local)
        return out[0] if single else out

    def point_jacobian(self, body: str, point: ArrayLike, q: ArrayLike) -> np.ndarray:
        """The Jacobian of a body-fixed point at one configuration.

        Parameters
        ----------
        body : str
            A body or OpenSim body frame name.
        point : array_like
            ``(2,)`` the point in that frame (m).
        q : array_like
            ``(dof,)`` coordinates (rad, m).

        Returns
        -------
        numpy.ndarray
            ``(2, dof)``: the point's ground velocity (m/s) per unit ``q̇``.
        """
        index, local = self._local_point(body, point)
        return self._core.point_jacobian(self._state(q, "q"), index, local)

    def body_poses(self, q: ArrayLike) -> dict[str, np.ndarray]:
        """Each body's pose in ground.

        Parameters
        ----------
        q : array_like
            ``(dof,)`` or ``(n, dof)`` coordinates (rad, m).

        Returns
        -------
        dict of str to numpy.ndarray
            ``{body name: (3,) or (n, 3)}`` = x, y (m), angle (rad).
        """
        qa, single = self._configurations(q)
        poses = self._core.body_poses(qa)
        names = self._core.body_names
        return {
            name: (poses[0, i] if single else poses[:, i])
            for i, name in enumerate(names)
            if ":" not in name
        }

    # -- helpers --------------------------------------------------------------------

    def _local_point(self, body: str, point: ArrayLike) -> tuple[int, tuple[float, float]]:
        """A point given in an OpenSim body frame, in its canonical body's frame."""
        p = _vector(point, 2, "point")
        if not isinstance(body, str):
            raise ConfigError(
                f"body {body!r}: expected a body or frame name (str) of model {self.name!r}"
            )
        frame = self._core.frame(body)
        if frame is None:
            return self.body_index(body), (float(p[0]), float(p[1]))
        index, x, y, angle = frame
        c, s = np.cos(angle), np.sin(angle)
        return int(index), (float(x + c * p[0] - s * p[1]), float(y + s * p[0] + c * p[1]))

    def _state(self, q: ArrayLike, name: str) -> np.ndarray:
        """One state ``(dof,)``, checked."""
        a = real_array(q, name, finite=False)
        if a.shape != (self.dof,):
            raise ConfigError(f"{name} has shape {a.shape}; expected ({self.dof},)")
        return np.ascontiguousarray(a)

    def _wrenches(
        self, loads: Sequence[PointLoad] | np.ndarray | None, n: int
    ) -> np.ndarray | None:
        """Loads as the core's ``(n, n_core_bodies, 3)`` ground-frame spatial forces."""
        return load_wrenches(self, loads, n, int(self._core.body_count), dims=2)


def _straight_to_core(
    call: Callable[..., Any], q: object, qd: object, qdd: object, loads: object
) -> Any:
    """``call(q, qd, qdd, loads)`` when the states (and loads) are numpy arrays, else
    ``None``. The core checks their shapes and values; arrays it does not take as they
    are (lists, other dtypes, views, wrong shapes) or values it refuses give ``None``,
    so that the caller's checked path converts them or names the problem."""
    if (
        type(q) is np.ndarray
        and type(qd) is np.ndarray
        and type(qdd) is np.ndarray
        and (loads is None or type(loads) is np.ndarray)
    ):
        try:
            return call(q, qd, qdd, loads)
        except (RobowalkError, TypeError):
            return None
    return None


def load_wrenches(
    model: object, loads: Sequence[PointLoad] | np.ndarray | None, n: int, nb: int, dims: int
) -> np.ndarray | None:
    """External loads as per-body ground-frame spatial forces about the ground origin.

    ``dims`` 2 (planar): ``(n, nb, 3)`` rows ``(mz, fx, fy)``; 3: ``(n, nb, 6)`` rows
    ``(n, f)``. ``model`` gives ``body_index``; a raw array of that shape passes checked.
    """
    if loads is None:
        return None
    width = 3 if dims == 2 else 6
    if isinstance(loads, np.ndarray):
        a = real_array(loads, "loads", finite=False)
        if a.shape != (n, nb, width):
            raise ConfigError(f"loads array has shape {a.shape}; expected ({n}, {nb}, {width})")
        if a.size:
            _check_finite(a.reshape(n, -1), "loads")
        return np.ascontiguousarray(a)
    if isinstance(loads, (str, bytes, PointLoad)) or not isinstance(loads, Sequence):
        raise ConfigError(
            f"loads: expected a list of PointLoad or an ({n}, {nb}, {width}) array, "
            f"got {type(loads).__name__}"
        )
    out = np.zeros((n, nb, width))
    for i, load in enumerate(loads):
        if not isinstance(load, PointLoad):
            raise ConfigError(f"loads[{i}]: expected a PointLoad, got {type(load).__name__}")
        body = model.body_index(load.body)  # type: ignore[attr-defined]
        p = _series(load.point, n, dims, f"loads[{i}].point")
        f = _series(load.force, n, dims, f"loads[{i}].force")
        if dims == 2:
            t = _series(load.torque, n, None, f"loads[{i}].torque")
            out[:, body, 0] += t + p[:, 0] * f[:, 1] - p[:, 1] * f[:, 0]
            out[:, body, 1:] += f
        else:
            torque = load.torque
            if isinstance(torque, (int, float)) and torque == 0.0:  # PointLoad's default
                torque = np.zeros(3)
            t = _series(torque, n, 3, f"loads[{i}].torque")
            out[:, body, :3] += t + np.cross(p, f)
            out[:, body, 3:] += f
    return out


def _restore(spec: ModelSpec, height: float | None, head_top: object) -> HumanModel:
    """Unpickles a :class:`HumanModel` (see ``HumanModel.__reduce__``)."""
    model = HumanModel(spec, height=height)
    model._head_top = head_top  # type: ignore[assignment]
    return model


def _positive(value: object, name: str) -> float:
    return real_number(value, name, minimum=0.0, strict=True)


def _vector(a: ArrayLike, n: int, name: str) -> np.ndarray:
    v = np.ascontiguousarray(real_array(a, name))
    if v.shape != (n,):
        raise ConfigError(f"{name} has shape {v.shape}; expected ({n},)")
    return v


def _series(a: ArrayLike, n: int, width: int | None, name: str) -> np.ndarray:
    """A per-sample series ``(n, width)`` (``(n,)`` when ``width`` is None), or one value
    for every sample; non-finite values are a :class:`GaitDataError` naming the sample."""
    v = real_array(a, name, finite=False)
    one, many = ((), (n,)) if width is None else ((width,), (n, width))
    if v.shape == one:
        v = np.broadcast_to(v, many)
    elif v.shape != many:
        expected = "a number" if width is None else f"({width},)"
        raise ConfigError(f"{name} has shape {v.shape}; expected {expected} or {many}")
    if v.size:
        _check_finite(v.reshape(n, -1), name)
    return v


def _check_finite(a: np.ndarray, name: str, columns: Sequence[str] | None = None) -> None:
    """Raises a :class:`GaitDataError` naming the first non-finite ``a[sample, column]``."""
    if a.size and not np.all(np.isfinite(a)):
        i, j = (int(v) for v in np.argwhere(~np.isfinite(a))[0])
        column = f"coordinate {columns[j]!r}" if columns is not None else f"column {j}"
        raise GaitDataError(f"{name}[{i}, {j}] = {a[i, j]} is not finite (sample {i}, {column})")


def _find_sides(model: HumanModel) -> Sides:
    """Finds the device's attachment bodies by OpenSim's naming conventions."""
    spec = model.spec
    base = [j for j in spec.joints if j.kind == "planar" and j.parent == -1]
    if not base:
        raise ConfigError(f"model {model.name!r} has no planar ground–pelvis joint")
    pelvis = spec.bodies[base[0].child].name

    def joint_for(pattern: str, side: str) -> tuple[str, str]:
        rx = re.compile(pattern + r".*_" + side + r"$")
        for j in spec.joints:
            if j.kind == "revolute" and rx.search(j.coordinates[0]):
                return j.coordinates[0], spec.bodies[j.child].name
        raise ConfigError(
            f"model {model.name!r}: no revolute coordinate matching '{pattern}*_{side}' "
            "(robowalk finds knees and ankles by OpenSim's naming, e.g. knee_angle_l)"
        )

    def frame_or_body(name: str, fallback: str) -> str:
        return name if any(f.name == name for f in spec.frames) else fallback

    knees, knee_bodies, feet, heels, toes = [], [], [], [], []
    for side in ("l", "r"):
        knee, tibia = joint_for("knee", side)
        _, foot = joint_for("ankle", side)
        knees.append(knee)
        knee_bodies.append(tibia)
        feet.append(foot)
        heels.append(frame_or_body(f"calcn_{side}", foot))
        toes.append(frame_or_body(f"toes_{side}", foot))
    pair = tuple  # (left, right)
    return Sides(pelvis, pair(feet), pair(knees), pair(knee_bodies), pair(heels), pair(toes))
