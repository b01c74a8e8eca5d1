"""The person and the device together on one walk (MODEL.md §8).

An :class:`AugmentedModel` holds, for every sample of a gait, everything that no design
changes (the core's *precompute*): the user's kinematics, the attachment points O and
E, the user's response without the robot and the linear map from the robot's loads to
it. Analyses and optimizations of any number of designs then run on it.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from robowalk import _core
from robowalk.design import Attachment, Design, Device
from robowalk.errors import ConfigError
from robowalk.gait import Gait
from robowalk.model import HumanModel

__all__ = ["AugmentedModel", "cost_spec"]

#: Weight names per objective, in the paper's order (w₁, w₂, ...).
WEIGHT_ORDER = {
    "force_torque": ("fx", "tm_stance"),
    "hmil": ("knee", "tm_left", "tm_right", "fx"),
}


def cost_spec(
    objective: str,
    weights: Mapping[str, float] | tuple[float, ...] | None = None,
    constraints: Mapping[str, Any] | None = None,
) -> dict[str, Any]:
    """The core's cost description.

    Args:
        objective: ``"hmil"`` (J₃) or ``"force_torque"`` (J₁/J₂).
        weights: by name (``fx``, ``tm_stance``, ``knee``, ``tm_left``, ``tm_right``) or in
            the paper's order: J₁/J₂ ``(w₁ Fx², w₂ Tm²)``, J₃ ``(w₁ τ²knee, w₂ Tm,L²,
            w₃ Tm,R², w₄ Fx²)``. Unnamed ones keep the defaults (ones; J₃'s Fx weight 0).
        constraints: overrides of the §9 constraints: ``reach``, ``ll1``, ``theta2``,
            ``seat`` (on/off), ``ll1_min`` (m), ``theta2_min_deg``, ``tm_min`` (N·m), and the
            scales ``reach_scale`` (m), ``ll1_scale`` (m), ``theta2_scale_deg``, ``tm_scale``.
    """
    if objective not in WEIGHT_ORDER:
        raise ConfigError(f"objective {objective!r}: expected 'hmil' or 'force_torque'")
    if weights is not None and not isinstance(weights, Mapping):
        values = tuple(float(w) for w in weights)
        names = WEIGHT_ORDER[objective]
        if len(values) > len(names):
            raise ConfigError(
                f"{objective} takes at most {len(names)} weights ({', '.join(names)})"
            )
        weights = dict(zip(names, values, strict=False))
    spec: dict[str, Any] = {"objective": objective, "weights": dict(weights or {})}
    spec["constraints"] = _constraints(constraints)
    return spec


def _constraints(constraints: Mapping[str, Any] | None) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in (constraints or {}).items():
        if key.endswith("_deg"):
            out[key[: -len("_deg")]] = float(np.radians(value))
        else:
            out[key] = value
    return out


class AugmentedModel:
    """A human model, a gait, and the device's settings: the augmented model's precompute.

    Args:
        model: the user.
        gait: the user's walk (its phases decide stance and swing legs).
        p: fraction of the user's weight the seat carries in single support (0.33).
        device: masses and bearing angle of the device.
        attachment: where O and E sit (default: O at the user's mean COM in the pelvis
            frame, E 5 cm in front of each ankle centre).
    """

    def __init__(
        self,
        model: HumanModel,
        gait: Gait,
        p: float = 0.33,
        device: Device | None = None,
        attachment: Attachment | None = None,
    ):
        if tuple(gait.coordinate_names) != tuple(model.coordinate_names):
            raise ConfigError(
                "the gait's coordinates do not match the model's: "
                f"{gait.coordinate_names} vs {model.coordinate_names}"
            )
        if not (np.isfinite(p) and 0.0 <= p <= 1.0):
            raise ConfigError(f"p = {p} must lie in [0, 1] (a fraction of body weight)")
        self.model = model
        self.gait = gait
        self.p = float(p)
        self.device = device or Device()
        attachment = attachment or Attachment()
        self.o_local = (
            np.array(attachment.o) if attachment.o is not None else self.mean_com_in_pelvis()
        )
        self.e_local = np.array(attachment.e, dtype=float)
        sides = model.sides
        core_attachment = {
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
            core_attachment,
            self.device.to_dict(self.p),
        )

    def mean_com_in_pelvis(self) -> np.ndarray:
        """The whole-body COM in the pelvis frame, averaged over every sample (m)."""
        com = self.model.center_of_mass(self.gait.q)
        pelvis = self.model.body_poses(self.gait.q)[self.model.sides.pelvis]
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

    def reach(self) -> np.ndarray:
        """``|E − O|`` per sample, ``(n, 2)`` (left, right), at the default attachments (m)."""
        return self._core.reach()

    def window(self, which: str | ArrayLike = "SSP_L") -> np.ndarray:
        return self.gait.window(which)

    def evaluate(
        self,
        designs: Design | ArrayLike,
        window: str | ArrayLike = "SSP_L",
        objective: str = "hmil",
        weights: Mapping[str, float] | tuple[float, ...] | None = None,
        constraints: Mapping[str, Any] | None = None,
    ) -> dict[str, np.ndarray]:
        """Scores designs on the fast path (vectorized over designs, parallel in Rust).

        Args:
            designs: a :class:`Design`, or ``(m, 4)``/``(m, 7)`` design vectors (θopt in rad).

        Returns:
            ``{"cost", "violation", "fx2", "tm_stance2", "knee2", "tm_left2", "tm_right2",
            "samples", "stance_samples"}``, each ``(m,)``.
        """
        if isinstance(designs, Design):
            x = designs.to_vector()[None, :]
        else:
            x = np.atleast_2d(np.asarray(designs, dtype=float))
        rows = self._core.evaluate(
            np.ascontiguousarray(x),
            self.window(window).tolist(),
            cost_spec(objective, weights, constraints),
        )
        names = ("cost", "violation", "fx2", "tm_stance2", "knee2", "tm_left2", "tm_right2")
        out = {n: rows[:, i] for i, n in enumerate(names)}
        out["samples"] = rows[:, 7].astype(int)
        out["stance_samples"] = rows[:, 8].astype(int)
        return out
