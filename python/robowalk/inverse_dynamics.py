"""Inverse dynamics of a whole gait, laid out like OpenSim's InverseDynamicsTool output.

>>> res = robowalk.inverse_dynamics(model, gait)          # doctest: +SKIP
>>> res.save_sto("inverse_dynamics.sto")                   # doctest: +SKIP

The first call applies the measured GRF; OpenSim opens the file the second writes.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from robowalk._arrays import read_only_fields
from robowalk.errors import ConfigError
from robowalk.gait import Gait, is_exact
from robowalk.io.storage import write_storage
from robowalk.model import HumanModel

if TYPE_CHECKING:
    from robowalk.exact_model import ExactModel

__all__ = ["InverseDynamics", "inverse_dynamics", "opensim_labels"]


def opensim_labels(model: HumanModel | ExactModel) -> tuple[str, ...]:
    """OpenSim's inverse-dynamics column names for a model's coordinates.

    Parameters
    ----------
    model : HumanModel or ExactModel
        The model.

    Returns
    -------
    tuple of str
        ``<coordinate>_moment`` for a rotational coordinate, ``<coordinate>_force``
        otherwise (a length, or a coupled coordinate, as OpenSim labels them), in the
        model's coordinate order.
    """
    return tuple(
        f"{name}_{'moment' if rot else 'force'}"
        for name, rot in zip(model.coordinate_names, model.is_rotational(), strict=True)
    )


@dataclass(frozen=True, eq=False)
class InverseDynamics:
    """Generalized forces over a gait (what :func:`~robowalk.inverse_dynamics` returns).

    Parameters
    ----------
    time : numpy.ndarray
        ``(n,)`` sample times (s).
    tau : numpy.ndarray
        ``(n, dof)`` generalized forces (N·m for angles, N for lengths), in the model's
        coordinate order; with measured loads the first three are the pelvis
        residuals, as in OpenSim.
    labels : tuple of str
        OpenSim's column names for ``tau`` (see :func:`~robowalk.inverse_dynamics.opensim_labels`).
    loads : {"measured", "none"}
        Which external loads were applied.
    """

    time: np.ndarray
    tau: np.ndarray
    labels: tuple[str, ...]
    loads: str

    def __post_init__(self) -> None:
        read_only_fields(self)

    def column(self, label: str) -> np.ndarray:
        """One column of ``tau``.

        Parameters
        ----------
        label : str
            An OpenSim column name (``"knee_angle_r_moment"``) or a coordinate name
            (``"knee_angle_r"``).

        Returns
        -------
        numpy.ndarray
            ``(n,)`` generalized force (N·m or N).

        Raises
        ------
        ConfigError
            If there is no such column (the message lists them).
        """
        for i, lab in enumerate(self.labels):
            if label in (lab, lab.rsplit("_", 1)[0]):
                return self.tau[:, i]
        raise ConfigError(f"no column {label!r}; columns: {', '.join(self.labels)}")

    def __repr__(self) -> str:
        return (
            f"InverseDynamics({self.time.size} samples, {round(float(self.time[0]), 3) + 0.0:.3f}–"
            f"{self.time[-1]:.3f} s, {len(self.labels)} columns, loads={self.loads!r})"
            if self.time.size
            else f"InverseDynamics(0 samples, loads={self.loads!r})"
        )

    def in_order(self, coordinates: Sequence[str]) -> InverseDynamics:
        """The same result with its columns in another order.

        Parameters
        ----------
        coordinates : sequence of str
            Every coordinate once, in the wanted order (for an
            :class:`~robowalk.ExactModel`, ``model.spec.output_order`` is the column
            order of OpenSim 4.6's InverseDynamicsTool output).

        Returns
        -------
        InverseDynamics
            The reordered result.

        Raises
        ------
        ConfigError
            If ``coordinates`` is not a permutation of the result's coordinates.
        """
        names = [lab.rsplit("_", 1)[0] for lab in self.labels]
        if sorted(coordinates) != sorted(names):
            raise ConfigError(
                f"in_order: expected each of {', '.join(names)} once, got {list(coordinates)}"
            )
        idx = [names.index(c) for c in coordinates]
        return InverseDynamics(
            time=self.time,
            tau=self.tau[:, idx],
            labels=tuple(self.labels[i] for i in idx),
            loads=self.loads,
        )

    def save_sto(self, path: str | os.PathLike[str]) -> None:
        """Write an OpenSim ``.sto`` with the same column names as OpenSim's ID output.

        The file is written atomically (see :func:`robowalk.io.storage.write_storage`).

        Parameters
        ----------
        path : str or os.PathLike
            The file to write (replaced if it exists).
        """
        write_storage(
            path, self.time, self.labels, self.tau, name="Inverse Dynamics Generalized Forces"
        )


def inverse_dynamics(
    model: HumanModel | ExactModel, gait: Gait, loads: str = "measured"
) -> InverseDynamics:
    """Inverse dynamics (RNEA) at every sample of a gait, as OpenSim's tool reports it.

    Parameters
    ----------
    model : HumanModel or ExactModel
        The model; its coordinates must be the gait's, in the same order.
    gait : Gait
        The walk (read with ``Gait.from_opensim(..., model=model)``).
    loads : {"measured", "none"}, optional
        ``"measured"`` (the default) applies the gait's ExternalLoads, as OpenSim's
        tool does; ``"none"`` applies nothing (then the pelvis rows carry the whole
        GRF).

    Returns
    -------
    InverseDynamics
        The generalized forces with OpenSim's column names.

    Raises
    ------
    ConfigError
        If the gait's coordinates are not the model's, ``loads`` is unknown, or
        ``"measured"`` is asked of a gait without loads.

    Examples
    --------
    >>> import robowalk
    >>> model = robowalk.HumanModel.default()
    >>> ids = robowalk.inverse_dynamics(model, robowalk.Gait.default(model))
    >>> ids.column("knee_angle_r").shape
    (151,)
    """
    if not isinstance(model, HumanModel) and not is_exact(model):
        raise ConfigError(f"model: expected a HumanModel or ExactModel, got {type(model).__name__}")
    if not isinstance(gait, Gait):
        raise ConfigError(f"gait: expected a Gait, got {type(gait).__name__}")
    if tuple(gait.coordinate_names) != model.coordinate_names:
        missing = [c for c in model.coordinate_names if c not in gait.coordinate_names]
        raise ConfigError(
            f"the gait's coordinates do not match model {model.name!r}"
            + (f" (missing {', '.join(missing)})" if missing else " (different order)")
            + "; read the gait with Gait.from_opensim(..., model=model)"
        )
    if not isinstance(loads, str) or loads not in ("measured", "none"):
        raise ConfigError(f"loads {loads!r}: expected 'measured' or 'none'")
    if loads == "measured" and not gait.loads:
        raise ConfigError("this gait has no measured loads (give Gait.from_opensim a grf= .xml)")
    tau = model.inverse_dynamics(
        gait.q, gait.qd, gait.qdd, gait.loads if loads == "measured" else None
    )
    return InverseDynamics(time=gait.time, tau=tau, labels=opensim_labels(model), loads=loads)
