"""The person and the device together on one walk (docs/model.md §8).

An :class:`AugmentedModel` holds, for every sample of a gait, everything that no design
changes (the core's *precompute*): the user's kinematics, the attachment points O and
E, the user's response without the robot and the linear map from the robot's loads to
it. Analyses and optimizations of any number of designs then run on it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, cast

import numpy as np
from numpy.typing import ArrayLike

from robowalk import _core
from robowalk._arrays import read_only
from robowalk.design import Attachment, Design, Device
from robowalk.errors import ConfigError, InfeasibleDesignError, real_array, real_number
from robowalk.gait import Gait, is_exact
from robowalk.model import HumanModel

if TYPE_CHECKING:
    from robowalk.exact_model import ExactModel

__all__ = ["CONTACTS", "AugmentedModel", "cost_spec"]

#: Where the baseline without the robot gets the user's ground contact (docs/model.md §8):
#: solved from the dynamics (the paper's way; the default) or the measured GRF.
CONTACTS = ("dynamics", "measured")

#: Every weight name the core knows.
WEIGHT_NAMES = tuple(_core.SETTINGS_KEYS["weights"])
#: The constraint switches (on/off) and numeric settings ``cost_spec`` accepts (the
#: core's constraint keys, and the angles also in degrees; tests/test_bindings.py checks).
CONSTRAINT_SWITCHES = ("reach", "ll1", "theta2", "seat")
CONSTRAINT_VALUES = {
    # name: (minimum, strictly above the minimum)
    "ll1_min": (None, False),
    "theta2_min_deg": (None, False),
    "theta2_min": (None, False),
    "tm_min": (None, False),
    "reach_scale": (0.0, True),
    "ll1_scale": (0.0, True),
    "theta2_scale_deg": (0.0, True),
    "theta2_scale": (0.0, True),
    "tm_scale": (0.0, True),
}

#: Weight names per objective, in the paper's order (w₁, w₂, ...).
WEIGHT_ORDER = {
    "force_torque": ("fx", "tm_stance"),
    "hmil": ("knee", "tm_left", "tm_right", "fx"),
}
#: The objectives as a user knows them (the strategies that use them).
OBJECTIVE_LABELS = {
    "force_torque": "whole-gait and per-sample (J₁/J₂: w1 Fx², w2 Tm,stance²)",
    "hmil": "hmil (J₃: w1 τ²knee, w2 Tm,L², w3 Tm,R², w4 Fx²)",
}
#: Largest weight accepted: weights are relative, and larger ones overflow the cost.
MAX_WEIGHT = 1e9


def cost_spec(
    objective: str,
    weights: Mapping[str, float] | tuple[float, ...] | None = None,
    constraints: Mapping[str, Any] | None = None,
) -> dict[str, Any]:
    """The core's cost description.

    Parameters
    ----------
    objective : {"hmil", "force_torque"}
        ``"hmil"`` (J₃) or ``"force_torque"`` (J₁/J₂).
    weights : mapping of str to float or tuple of float, optional
        By name (``fx``, ``tm_stance``, ``knee``, ``tm_left``, ``tm_right``) or in
        the paper's order: J₁/J₂ ``(w₁ Fx², w₂ Tm²)``, J₃ ``(w₁ τ²knee, w₂ Tm,L²,
        w₃ Tm,R², w₄ Fx²)``. Unnamed ones keep the defaults (ones; J₃'s Fx weight 0).
        Weights are relative, non-negative, at most 1e9, and not all 0.
    constraints : mapping of str to bool or float, optional
        Overrides of the §9 constraints: ``reach``, ``ll1``, ``theta2``,
        ``seat`` (on/off), ``ll1_min`` (m), ``theta2_min_deg`` (degrees), ``tm_min``
        (N·m), and the scales ``reach_scale`` (m), ``ll1_scale`` (m),
        ``theta2_scale_deg`` (degrees), ``tm_scale`` (N·m); the angles may also be given
        in rad (``theta2_min``, ``theta2_scale``).

    Returns
    -------
    dict of str to Any
        ``objective``, ``weights`` (by name) and ``constraints`` (angles in rad), as the
        core takes them.

    Raises
    ------
    ConfigError
        An unknown objective, weight or constraint, a value of the wrong type, a
        negative or too large weight, or weights that are all 0.
    """
    if not isinstance(objective, str) or objective not in WEIGHT_ORDER:
        raise ConfigError(f"objective {objective!r}: expected 'hmil' or 'force_torque'")
    names = WEIGHT_ORDER[objective]
    if weights is None:
        weights = {}
    elif isinstance(weights, Mapping):
        for key in weights:
            if key not in WEIGHT_NAMES:
                raise ConfigError(
                    f"unknown weight {key!r}; valid: {', '.join(WEIGHT_NAMES)} "
                    f"({objective} uses {', '.join(names)})"
                )
    elif isinstance(weights, (str, bytes)) or not isinstance(weights, (tuple, list, np.ndarray)):
        raise ConfigError(
            f"weights must be a dict by name or a tuple in the paper's order "
            f"({', '.join(names)}), got {type(weights).__name__}"
        )
    else:
        values = tuple(weights)
        if len(values) != len(names):
            raise ConfigError(
                f"{OBJECTIVE_LABELS[objective]} takes {len(names)} weights in this order, "
                f"got {len(values)}; name them (e.g. {{{names[0]!r}: 1.0}}) to set only some"
            )
        weights = dict(zip(names, values, strict=True))
    checked = {key: real_number(w, f"weights[{key!r}]", minimum=0.0) for key, w in weights.items()}
    _check_weight_sizes(objective, checked)
    spec: dict[str, Any] = {"objective": objective, "weights": checked}
    spec["constraints"] = _constraints(constraints)
    return spec


def _check_weight_sizes(objective: str, weights: Mapping[str, float]) -> None:
    """Refuses weights that make the objective vanish or overflow."""
    for key, w in weights.items():
        if w > MAX_WEIGHT:
            raise ConfigError(
                f"weights[{key!r}] = {w:g} is too large (at most {MAX_WEIGHT:g}): weights are "
                "relative, scale them all down"
            )
    defaults = {"fx": 0.0} if objective == "hmil" else {}
    used = {n: weights.get(n, defaults.get(n, 1.0)) for n in WEIGHT_ORDER[objective]}
    if not any(w > 0 for w in used.values()):
        raise ConfigError(
            f"every weight of {OBJECTIVE_LABELS[objective]} is 0, so any design is optimal; "
            "give at least one positive weight"
        )


def _constraints(constraints: Mapping[str, Any] | None) -> dict[str, Any]:
    if constraints is not None and not isinstance(constraints, Mapping):
        raise ConfigError(
            f"constraints must be a dict {{name: value}}, got {type(constraints).__name__}"
        )
    out: dict[str, Any] = {}
    for key, value in (constraints or {}).items():
        if key in CONSTRAINT_SWITCHES:
            if not isinstance(value, (bool, np.bool_)):
                raise ConfigError(f"constraints[{key!r}] = {value!r} must be True or False")
            out[key] = bool(value)
            continue
        if key not in CONSTRAINT_VALUES:
            valid = ", ".join((*CONSTRAINT_SWITCHES, *CONSTRAINT_VALUES))
            raise ConfigError(f"unknown constraint {key!r}; valid: {valid}")
        minimum, strict = CONSTRAINT_VALUES[key]
        x = real_number(value, f"constraints[{key!r}]", minimum=minimum, strict=strict)
        if key.endswith("_deg"):
            out[key[: -len("_deg")]] = math.radians(x)
        else:
            out[key] = x
    return out


class AugmentedModel:
    """A human model, a gait, and the device's settings: the augmented model's precompute.

    Parameters
    ----------
    model : HumanModel
        The user.
    gait : Gait
        The user's walk (its phases decide stance and swing legs); its coordinates must
        be the model's.
    p : float, default 0.33
        Fraction of the user's weight the seat carries in single support, in [0, 1].
    device : Device, optional
        Masses and bearing angle of the device (default: :class:`~robowalk.Device`).
    attachment : Attachment, optional
        Where O and E sit (default: O at the user's mean COM in the pelvis
        frame, E 5 cm in front of each ankle centre).
    contact : {"dynamics", "measured"}, default "dynamics"
        Where the baseline without the robot gets the user's ground contact (see
        :data:`~robowalk.augmented.CONTACTS`): solved from the dynamics (the paper's
        way) or the measured GRF (needs a gait read with its GRF).

    Attributes
    ----------
    model : HumanModel
        The user.
    gait : Gait
        The walk.
    p : float
        The seat's share of the user's weight in single support.
    device : Device
        The device settings.
    o_local : numpy.ndarray
        ``(2,)`` O in the pelvis frame (m).
    e_local : numpy.ndarray
        ``(2,)`` E in each foot frame, from the ankle centre (m).

    Raises
    ------
    ConfigError
        An argument of the wrong type, ``p`` outside [0, 1], a gait whose coordinates
        are not the model's, an unknown ``contact``, or ``contact="measured"`` without
        measured ground forces.
    """

    def __init__(
        self,
        model: HumanModel | ExactModel,
        gait: Gait,
        p: float = 0.33,
        device: Device | None = None,
        attachment: Attachment | None = None,
        contact: str = "dynamics",
    ):
        if not isinstance(model, HumanModel) and not is_exact(model):
            raise ConfigError(
                f"model: expected a HumanModel or ExactModel, got {type(model).__name__}"
            )
        if not isinstance(gait, Gait):
            raise ConfigError(f"gait: expected a Gait, got {type(gait).__name__}")
        if device is not None and not isinstance(device, Device):
            raise ConfigError(f"device: expected a Device, got {type(device).__name__}")
        if attachment is not None and not isinstance(attachment, Attachment):
            raise ConfigError(
                f"attachment: expected an Attachment, got {type(attachment).__name__}"
            )
        p = real_number(p, "p", finite=False)
        if tuple(gait.coordinate_names) != tuple(model.coordinate_names):
            raise ConfigError(
                "the gait's coordinates do not match the model's: "
                f"{gait.coordinate_names} vs {model.coordinate_names}"
            )
        if not (np.isfinite(p) and 0.0 <= p <= 1.0):
            raise ConfigError(f"p = {p} must lie in [0, 1] (a fraction of body weight)")
        if not isinstance(contact, str) or contact not in CONTACTS:
            raise ConfigError(
                f"contact {contact!r}: expected 'dynamics' (the stance contact solved from the "
                "dynamics, the paper's baseline) or 'measured' (the measured GRF, as "
                "robowalk id and OpenSim's InverseDynamicsTool)"
            )
        if contact == "measured" and is_exact(model):
            raise ConfigError(
                "contact='measured' is for the planar model; a 3D user's baseline takes "
                "its ground contact from the dynamics (contact='dynamics')"
            )
        if contact == "measured" and not gait.loads:
            raise ConfigError(
                "contact='measured' needs the measured ground forces: read the gait with "
                "Gait.from_opensim(..., grf=...)"
            )
        self.model = model
        self.gait = gait
        self.p = float(p)
        #: How the baseline without the robot gets the user's ground contact.
        self.contact = contact
        self.device = device or Device()
        attachment = attachment or Attachment()
        self.o_local = read_only(
            np.array(attachment.o, dtype=float)
            if attachment.o is not None
            else self.mean_com_in_pelvis()
        )
        self.e_local = read_only(np.array(attachment.e, dtype=float))
        #: What the core is given as the attachment (body and coordinate indices, O and E).
        self.core_attachment: dict[str, Any]
        settings: dict[str, float | str] = {**self.device.to_dict(self.p), "contact": contact}
        if is_exact(model):
            self._core = self._tree_problem(settings)
            return
        model = cast(HumanModel, model)
        sides = model.sides
        self.core_attachment = {
            "pelvis": model.body_index(sides.pelvis),
            "feet": tuple(model.body_index(f) for f in sides.feet),
            "knees": tuple(model.coordinate_index(k) for k in sides.knees),
            "knee_joints": tuple(model.body_index(b) for b in sides.knee_bodies),
            "o_local": tuple(self.o_local),
            "e_local": (tuple(self.e_local), tuple(self.e_local)),
        }
        self._core = _core.Problem(
            model._core,
            np.ascontiguousarray(gait.q),
            np.ascontiguousarray(gait.qd),
            np.ascontiguousarray(gait.qdd),
            gait.phase_codes.tolist(),
            self.core_attachment,
            settings,
            model._wrenches(gait.loads, gait.n_samples) if contact == "measured" else None,
        )

    def _tree_problem(self, settings: Mapping[str, Any]) -> Any:
        """The core problem on a 3D user (docs/model.md §16.10): O in the pelvis frame at
        ``(x, y, 0)``, E in each talus frame at ``(e_x, e_y, 0)`` (the bodies the ankles
        move), the calcanei (``sides.feet``) on the ground."""
        model, gait = self.model, self.gait
        assert is_exact(model)
        model = cast("ExactModel", model)
        sides = model.sides
        ankles = self._e_bodies
        o3 = (*map(float, self.o_local), 0.0)
        e3 = (*map(float, self.e_local), 0.0)
        self.core_attachment = {
            "pelvis": model.body_index(sides.pelvis),
            "feet": tuple(model.body_index(b) for b in ankles),
            "contacts": tuple(model.body_index(f) for f in sides.feet),
            "knees": tuple(model.coordinate_index(k) for k in sides.knees),
            "knee_joints": tuple(model.joint_of(k)[0] for k in sides.knees),
            "o_local": o3,
            "e_local": (e3, e3),
        }
        return _core.Problem.for_tree(
            model._core,
            np.ascontiguousarray(gait.q),
            np.ascontiguousarray(gait.qd),
            np.ascontiguousarray(gait.qdd),
            gait.phase_codes.tolist(),
            self.core_attachment,
            settings,
        )

    @property
    def is_3d(self) -> bool:
        """Whether the user is a 3D :class:`~robowalk.ExactModel` (docs/model.md §16.10)."""
        return is_exact(self.model)

    def attachment_points(
        self, samples: ArrayLike, design: Design | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        """O and E (as the feet carry them) in ground, projected onto x-y.

        Parameters
        ----------
        samples : array_like of int
            Gait sample indices.
        design : Design, optional
            A design whose attachment offsets (docs/model.md §12) to apply (planar users).

        Returns
        -------
        o : numpy.ndarray
            ``(n, 2)`` O (m).
        e : numpy.ndarray
            ``(n, 2, 2)`` E on the (left, right) foot (m).
        """
        q = self.gait.q[np.asarray(samples, dtype=np.int64)]
        o_local, e_local = np.array(self.o_local), np.array(self.e_local)
        if design is not None:
            o_local = o_local + np.array([design.o_dx, design.o_dy])
            e_local = e_local + np.array([design.e_dx, 0.0])
        o = self._point_xy(self.model.sides.pelvis, o_local, q)
        e = np.stack([self._point_xy(b, e_local, q) for b in self._e_bodies], axis=1)
        return o, e

    @property
    def _e_bodies(self) -> tuple[str, str]:
        """The bodies carrying E: the planar user's feet, a 3D user's tali."""
        if self.is_3d:
            model = cast("ExactModel", self.model)
            left, right = (model.joint_of(f"ankle_angle_{side}")[1] for side in ("l", "r"))
            return left, right
        return self.model.sides.feet

    def _point_xy(self, body: str, local: np.ndarray, q: np.ndarray) -> np.ndarray:
        """``(n, 2)``: a point fixed at ``local`` (x, y; z = 0 in a 3D body) in ground x-y."""
        if self.is_3d:
            return self.model.point_kinematics(body, (*local, 0.0), q)[:, 0, :2]
        return np.atleast_2d(self.model.point_kinematics(body, local, q)[..., :2])

    def _planar_poses(self, samples: ArrayLike, bodies: tuple[str, ...]) -> np.ndarray:
        """``(n, len(bodies), 3)``: each body's origin (x, y) and its angle about ground z
        (a 3D body's x axis projected onto x-y)."""
        poses = self.model.body_poses(self.gait.q[np.asarray(samples, dtype=np.int64)])
        if not self.is_3d:
            return np.stack([np.atleast_2d(poses[b]) for b in bodies], axis=1)
        return np.stack(
            [
                np.column_stack((p[:, 0, 3], p[:, 1, 3], np.arctan2(p[:, 1, 0], p[:, 0, 0])))
                for p in (poses[b] for b in bodies)
            ],
            axis=1,
        )

    def pelvis_angle(self, samples: ArrayLike) -> np.ndarray:
        """The pelvis's angle about ground z at the samples.

        Parameters
        ----------
        samples : array_like of int
            Gait sample indices.

        Returns
        -------
        numpy.ndarray
            ``(n,)`` (rad); for a 3D user, the angle of the pelvis's x axis projected
            onto x-y.
        """
        return self._planar_poses(samples, (self.model.sides.pelvis,))[:, 0, 2]

    def contact_origins(self, samples: ArrayLike) -> np.ndarray:
        """Where each foot's contact wrench acts (its ``mz`` is about this point).

        Parameters
        ----------
        samples : array_like of int
            Gait sample indices.

        Returns
        -------
        numpy.ndarray
            ``(n, 2, 2)``: per sample, the (left, right) points (x, y) in ground: the
            ankle centres (the feet's origins) of a planar user, the contact bodies'
            origins (the calcanei) of a 3D one.
        """
        return self._planar_poses(samples, self.model.sides.feet)[:, :, :2]

    @classmethod
    def build(
        cls,
        model: HumanModel | ExactModel,
        gait: Gait | None = None,
        p: float = 0.33,
        device: Device | None = None,
        attachment: Attachment | None = None,
        contact: str = "dynamics",
    ) -> AugmentedModel:
        """As the constructor, with the bundled walk when ``gait`` is None.

        Parameters
        ----------
        model : HumanModel
            The user.
        gait : Gait, optional
            The user's walk (default: the bundled walk, :meth:`Gait.default`).
        p : float, default 0.33
            Fraction of the user's weight the seat carries in single support.
        device : Device, optional
            Masses and bearing angle of the device.
        attachment : Attachment, optional
            Where O and E sit.
        contact : {"dynamics", "measured"}, default "dynamics"
            Where the baseline without the robot gets the user's ground contact.

        Returns
        -------
        AugmentedModel
            The augmented model.

        Raises
        ------
        ConfigError
            As the constructor.
        """
        if gait is not None and not isinstance(gait, Gait):
            raise ConfigError(f"gait: expected a Gait, got {type(gait).__name__}")
        if gait is None and not isinstance(model, HumanModel):
            raise ConfigError(
                "a 3D model needs its walk: pass gait=Gait.from_opensim(motion, grf, "
                "model=model) (the bundled walk is the planar subject's)"
            )
        walk = gait if gait is not None else Gait.default(cast(HumanModel, model))
        return cls(model, walk, p, device, attachment, contact)

    @classmethod
    def of(
        cls,
        model: HumanModel | ExactModel | AugmentedModel,
        gait: Gait | None = None,
        p: float = 0.33,
        device: Device | None = None,
        attachment: Attachment | None = None,
        contact: str = "dynamics",
    ) -> AugmentedModel:
        """What :func:`robowalk.analyze` and :func:`robowalk.optimize` accept as their ``model``.

        Parameters
        ----------
        model : HumanModel or AugmentedModel
            The user, or an augmented model to reuse (the other arguments are then
            ignored).
        gait : Gait, optional
            The user's walk (default: the bundled walk).
        p : float, default 0.33
            Fraction of the user's weight the seat carries in single support.
        device : Device, optional
            Masses and bearing angle of the device.
        attachment : Attachment, optional
            Where O and E sit.
        contact : {"dynamics", "measured"}, default "dynamics"
            Where the baseline without the robot gets the user's ground contact.

        Returns
        -------
        AugmentedModel
            ``model`` itself when it is an AugmentedModel, else :meth:`build` from the
            arguments.

        Raises
        ------
        ConfigError
            ``model`` is neither, or the arguments are invalid (see the constructor).
        """
        if isinstance(model, AugmentedModel):
            return model
        if not isinstance(model, HumanModel) and not is_exact(model):
            raise ConfigError(
                "model: expected a HumanModel, an ExactModel or an AugmentedModel, got "
                f"{type(model).__name__}"
            )
        return cls.build(model, gait, p, device, attachment, contact)

    def mean_com_in_pelvis(self) -> np.ndarray:
        """The whole-body COM in the pelvis frame, averaged over every sample.

        Returns
        -------
        numpy.ndarray
            ``(2,)`` the mean COM in the pelvis frame (m).
        """
        com = self.model.center_of_mass(self.gait.q)
        pelvis = self.model.body_poses(self.gait.q)[self.model.sides.pelvis]
        if is_exact(self.model):
            # pelvis axes: local = Rᵀ (com − origin); O keeps x and y (z is set to 0)
            local3 = np.einsum("nji,nj->ni", pelvis[:, :3, :3], com - pelvis[:, :3, 3])
            return local3[:, :2].mean(axis=0)
        d = com - pelvis[:, :2]
        c, s = np.cos(pelvis[:, 2]), np.sin(pelvis[:, 2])
        local = np.column_stack((c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]))
        return local.mean(axis=0)

    @property
    def weight(self) -> float:
        """The user's weight (N)."""
        return float(self._core.weight)

    @property
    def support_target(self) -> float:
        """The seat's single-support target ``p W`` (N)."""
        return float(self._core.support_target)

    def reach(self, design: Design | None = None) -> np.ndarray:
        """``|E − O|`` per sample.

        Parameters
        ----------
        design : Design, optional
            A design whose attachment offsets (docs/model.md §12) to apply, when it has
            any (default: the default attachments).

        Returns
        -------
        numpy.ndarray
            ``(n, 2)`` (left, right) (m), read-only.
        """
        vector = None if design is None or not design.extended else design.to_vector().tolist()
        return read_only(self._core.reach(vector))

    def unreachable_error(
        self, design: Design, samples: np.ndarray, context: str = ""
    ) -> InfeasibleDesignError:
        """The :class:`~robowalk.InfeasibleDesignError` for ``design`` reaching none of ``samples``.

        Parameters
        ----------
        design : Design
            The design.
        samples : numpy.ndarray
            The gait sample indices it reaches none of (at least one).
        context : str, optional
            Text to put before the message (e.g. ``"designs[3]: "``).

        Returns
        -------
        InfeasibleDesignError
            The error (not raised): it names the first sample (index, time) and why
            (which leg, which length bound).
        """
        samples = np.asarray(samples, dtype=np.int64)
        k = int(samples[0])
        reach = self.reach(design)[k]
        ll, r = design.L, design.r
        shortfall = _core.reach_shortfall(ll, r, np.ascontiguousarray(reach))
        reasons = []
        for leg, distance, miss in zip(("left", "right"), reach, shortfall, strict=True):
            if miss > 0:
                reasons.append(
                    f"|E − O| = {distance:.3f} m > L + r = {ll + r:.3f} m at the {leg} leg"
                )
            elif miss < 0:
                reasons.append(
                    f"|E − O| = {distance:.3f} m < |L − r| = {abs(ll - r):.3f} m at the {leg} leg"
                )
        reason = "; ".join(reasons) or (
            f"the leg's inverse kinematics fails (|E − O| = {reach[0]:.3f} m left, "
            f"{reach[1]:.3f} m right; L = {ll:.3f} m, r = {r:.3f} m)"
        )
        t = float(self.gait.time[k])
        hint = ""
        if max(ll, r) > 3.0:
            hint = " (lengths are in metres)"
        message = (
            f"{context}design ({design}) cannot reach the user's foot at any of the "
            f"{samples.size} window samples{hint}; first at sample {k} (t = {t:.4f} s): {reason}"
        )
        return InfeasibleDesignError(message, sample=k, time=t, reason=reason)

    def window(self, which: str | ArrayLike = "SSP_L") -> np.ndarray:
        """The gait's sample indices of a window: :meth:`Gait.window`.

        Parameters
        ----------
        which : str or array_like, default "SSP_L"
            A phase label, ``"SSP"`` (both single supports), ``"all"`` (every sample
            but FLIGHT), explicit sample indices, or an ``(n,)`` boolean mask.

        Returns
        -------
        numpy.ndarray
            The sample indices (int64).

        Raises
        ------
        ConfigError
            The label is unknown, an index is outside the gait, or the window has no
            samples.
        """
        return self.gait.window(which)

    def evaluate(
        self,
        designs: Design | ArrayLike,
        window: str | ArrayLike = "SSP_L",
        objective: str = "hmil",
        weights: Mapping[str, float] | tuple[float, ...] | None = None,
        constraints: Mapping[str, Any] | None = None,
        *,
        require_reachable: bool = False,
    ) -> dict[str, np.ndarray]:
        """Scores designs on the fast path (vectorized over designs, parallel in Rust).

        Parameters
        ----------
        designs : Design or array_like
            A :class:`~robowalk.Design`, or ``(m, 4)``/``(m, 7)`` design vectors (m; θopt
            in rad).
        window : str or array_like, default "SSP_L"
            The samples to score over (see :meth:`window`).
        objective : {"hmil", "force_torque"}, default "hmil"
            The cost (see :func:`~robowalk.augmented.cost_spec`).
        weights : mapping of str to float or tuple of float, optional
            The cost weights (see :func:`~robowalk.augmented.cost_spec`).
        constraints : mapping of str to bool or float, optional
            Overrides of the constraints (see :func:`~robowalk.augmented.cost_spec`).
        require_reachable : bool, default False
            Raise :class:`~robowalk.errors.InfeasibleDesignError` for a
            design that reaches none of the window's samples (default: score it; its
            violation is then the reach shortfall).

        Returns
        -------
        dict of str to numpy.ndarray
            ``{name: (m,) array}`` for each of ``_core.EVALUATION_FIELDS``: ``cost``,
            ``violation``, the sums of squares ``fx2``, ``tm_stance2``, ``knee2``,
            ``tm_left2``, ``tm_right2``, and the counts ``samples``, ``stance_samples``.

        Raises
        ------
        ConfigError
            Malformed design vectors (wrong shape, a non-positive length) or cost
            settings.
        InfeasibleDesignError
            With ``require_reachable``, a design reaches none of the window's samples.
        """
        if isinstance(designs, Design):
            x = designs.to_vector()[None, :]
        else:
            x = real_array(designs, "designs")
            x = x[None, :] if x.ndim == 1 else x
            if x.ndim != 2 or x.shape[1] not in (4, 7):
                raise ConfigError(
                    f"designs has shape {x.shape}; expected (4,), (7,), (m, 4) or (m, 7) "
                    "design vectors [L, r, R, θopt (rad)] (+ [o_dx, o_dy, e_dx])"
                )
            for i, row in enumerate(x):
                _check_design_row(row, i)
        idx = self.window(window)
        out: dict[str, np.ndarray] = self._core.evaluate(
            np.ascontiguousarray(x),
            idx.tolist(),
            cost_spec(objective, weights, constraints),
        )
        if require_reachable:
            # The core counts the samples a design reaches: none is an unreachable design.
            for k in np.flatnonzero(out["samples"] == 0):
                raise self.unreachable_error(Design.from_vector(x[k]), idx, f"designs[{k}]: ")
        return {name: read_only(column) for name, column in out.items()}


def _check_design_row(row: np.ndarray, i: int) -> None:
    """A design vector's lengths must be positive (θopt and the offsets may be anything)."""
    for j, name in enumerate(("L", "r", "R")):
        if row[j] <= 0:
            raise ConfigError(f"designs[{i}, {j}] ({name}) = {row[j]} m must be positive")
