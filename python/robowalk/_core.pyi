"""Type stubs of the Rust extension ``robowalk._core`` (crates/robowalk-py).

Low-level: arrays are float64 and C-contiguous, ``q`` rows in the model's coordinate
order, loads are ground-frame spatial forces ``(moment about the ground origin, fx, fy)``
per body of the *expanded* tree (the planar base adds two massless virtual bodies).
Use the documented Python API (:class:`robowalk.HumanModel`, :func:`robowalk.analyze`,
:func:`robowalk.optimize`) unless you need these directly.
"""

from collections.abc import Callable, Mapping, Sequence
from typing import Any, final

import numpy as np
from numpy.typing import NDArray

__all__ = [
    "EVALUATION_FIELDS",
    "MAX_ITERATIONS",
    "MAX_PARTICLES",
    "SETTINGS_KEYS",
    "Model",
    "NaturalSpline",
    "Problem",
    "Tree",
    "__version__",
    "leg_links",
    "optimize_population",
    "point_force_wrench",
    "reach_shortfall",
]

__version__: str
#: The fields of every evaluation the module returns, in order.
EVALUATION_FIELDS: list[str]
#: The keys of each settings dict the core reads: attachment, device, cost, weights,
#: constraints, pso.
SETTINGS_KEYS: dict[str, list[str]]
#: The largest swarm and the most PSO iterations the core accepts.
MAX_PARTICLES: int
MAX_ITERATIONS: int

_Array = NDArray[np.float64]

@final
class Model:
    def __new__(cls, spec: Mapping[str, Any]) -> Model: ...
    @property
    def name(self) -> str: ...
    @property
    def coordinate_names(self) -> list[str]: ...
    @property
    def body_names(self) -> list[str]: ...
    @property
    def joint_names(self) -> list[str]: ...
    @property
    def dof(self) -> int: ...
    @property
    def body_count(self) -> int: ...
    @property
    def total_mass(self) -> float: ...
    @property
    def gravity(self) -> tuple[float, float]: ...
    @property
    def base_coordinates(self) -> tuple[int, int, int] | None: ...
    @property
    def inertias(self) -> list[tuple[float, float, float, float]]: ...
    @property
    def joint_placements(self) -> list[tuple[int, float, float, float]]: ...
    @property
    def joint_kinds(self) -> list[str]: ...
    @property
    def joint_coordinates(self) -> list[int]: ...
    def body_index(self, name: str) -> int: ...
    def frame(self, name: str) -> tuple[int, float, float, float] | None: ...
    def inverse_dynamics(
        self,
        q: _Array,
        qd: _Array,
        qdd: _Array,
        loads: _Array | None = None,
        reactions: bool = False,
    ) -> tuple[_Array, _Array | None]: ...
    def newton_euler(
        self, q: _Array, qd: _Array, qdd: _Array, loads: _Array | None = None
    ) -> tuple[_Array, _Array]: ...
    def mass_matrix(self, q: _Array) -> _Array: ...
    def center_of_mass(self, q: _Array, qd: _Array, qdd: _Array) -> _Array: ...
    def point_kinematics(
        self, q: _Array, qd: _Array, qdd: _Array, body: int, local: tuple[float, float]
    ) -> _Array: ...
    def body_poses(self, q: _Array) -> _Array: ...
    def point_jacobian(self, q: _Array, body: int, local: tuple[float, float]) -> _Array: ...
    def single_support(
        self,
        q: _Array,
        qd: _Array,
        qdd: _Array,
        stance: list[int],
        local: tuple[float, float] = ...,
        loads: _Array | None = None,
    ) -> _Array: ...
    def contact_solve_full(
        self,
        q: _Array,
        qd: _Array,
        qdd: _Array,
        feet: list[int],
        local: tuple[float, float] = ...,
    ) -> tuple[_Array, _Array]: ...
    def bias_forces(self, q: _Array, qd: _Array) -> _Array: ...
    def gravity_forces(self, q: _Array) -> _Array: ...

@final
class NaturalSpline:
    """The natural interpolating spline of degree ``2·half_order − 1`` through the
    columns of ``(x, y)`` (OpenSim's GCVSpline with zero error variance); outside the
    data, the Taylor polynomial of degree ``half_order − 1`` at the nearer end."""

    def __new__(cls, x: _Array, y: _Array, half_order: int) -> NaturalSpline: ...
    def __call__(self, t: _Array, nu: int = 0) -> _Array:
        """The ``nu``-th derivative at ``t`` (``(m,)``): an ``(m, cols)`` array."""
    @property
    def cols(self) -> int: ...
    @property
    def half_order(self) -> int: ...

@final
class Tree:
    def __new__(cls, spec: Mapping[str, Any]) -> Tree: ...
    @property
    def name(self) -> str: ...
    @property
    def coordinate_names(self) -> list[str]: ...
    @property
    def body_names(self) -> list[str]: ...
    @property
    def joint_names(self) -> list[str]: ...
    @property
    def dof(self) -> int: ...
    @property
    def body_count(self) -> int: ...
    @property
    def node_count(self) -> int: ...
    @property
    def total_mass(self) -> float: ...
    def base_coordinates(self) -> list[int]: ...
    @property
    def gravity(self) -> tuple[float, float, float]: ...
    def inverse_dynamics(
        self, q: _Array, qd: _Array, qdd: _Array, loads: _Array | None = None
    ) -> _Array: ...
    def contact_solve(
        self,
        q: _Array,
        qd: _Array,
        qdd: _Array,
        feet: tuple[int, int],
        contact: Sequence[int],
        loads: _Array | None = None,
    ) -> tuple[_Array, _Array]: ...
    def mass_matrix(self, q: _Array) -> _Array: ...
    def center_of_mass(self, q: _Array, qd: _Array, qdd: _Array) -> _Array: ...
    def body_poses(self, q: _Array) -> _Array: ...
    def point_kinematics(
        self,
        q: _Array,
        qd: _Array,
        qdd: _Array,
        body: int,
        local: tuple[float, float, float],
    ) -> _Array: ...
    def point_jacobian(self, q: _Array, body: int, local: tuple[float, float, float]) -> _Array: ...
    def nodes(
        self,
    ) -> list[
        tuple[
            int, list[float], str, tuple[float, float, float], int, float, list[float], list[float]
        ]
    ]: ...
    def node_motion(self, q: _Array, qd: _Array, qdd: _Array) -> tuple[_Array, _Array]: ...
    def joint_reactions(
        self, q: _Array, qd: _Array, qdd: _Array, loads: _Array | None = None
    ) -> _Array: ...

@final
class Problem:
    def __new__(
        cls,
        model: Model,
        q: _Array,
        qd: _Array,
        qdd: _Array,
        phase: Sequence[int],
        attachment: Mapping[str, Any],
        settings: Mapping[str, float | str] | None = None,
        loads: _Array | None = None,
    ) -> Problem: ...
    @staticmethod
    def for_tree(
        tree: Tree,
        q: _Array,
        qd: _Array,
        qdd: _Array,
        phase: Sequence[int],
        attachment: Mapping[str, Any],
        settings: Mapping[str, float | str] | None = None,
    ) -> Problem:
        """The problem on a 3D user: ``attachment`` with ``pelvis``, ``feet`` (E's bodies),
        ``contacts`` (the bodies on the ground), ``knees``, ``knee_joints``, ``o_local``
        and ``e_local`` (3-vectors); the contact comes from the dynamics."""
    @property
    def n_samples(self) -> int: ...
    @property
    def weight(self) -> float: ...
    @property
    def support_target(self) -> float: ...
    def reach(self, design: Sequence[float] | None = None) -> _Array:
        """``|E − O|`` per sample and leg ``(n, 2)``, at the default attachment points or
        moved by ``design``'s offsets (a 4- or 7-entry design vector)."""
    def analyze(
        self,
        design: Sequence[float],
        window: Sequence[int],
        spec: Mapping[str, Any] | None = None,
        slow: bool = False,
    ) -> dict[str, Any]: ...
    def evaluate(
        self, designs: _Array, window: Sequence[int], spec: Mapping[str, Any] | None = None
    ) -> dict[str, NDArray[Any]]:
        """``{name: (m,) column}`` for each of :data:`EVALUATION_FIELDS` (counts int64)."""
    def optimize(
        self,
        strategy: str,
        window: Sequence[int],
        bounds: tuple[Sequence[float], Sequence[float]],
        spec: Mapping[str, Any] | None = None,
        pso: Mapping[str, Any] | None = None,
        iterations_per_sample: int = 20,
        progress: Callable[[dict[str, Any]], bool | None] | None = None,
    ) -> dict[str, Any]:
        """Runs a strategy; ``pso`` holds the swarm's settings (``particles``,
        ``iterations``, ``seed``, ``swarms``, ``topology``, ``polish``, ``merge_after``,
        ...). ``progress({"nit", "total", "fun", "violation", "nfev", "x"})`` is called
        after every iteration; returning False stops with the best so far (``stop`` =
        ``"callback"``). The result holds ``basins`` (``x``, ``evaluation``, ``swarms``)."""

def optimize_population(
    problems: Sequence[Problem],
    windows: Sequence[Sequence[int]],
    strategy: str,
    bounds: tuple[Sequence[float], Sequence[float]],
    spec: Mapping[str, Any] | None = None,
    pso: Mapping[str, Any] | None = None,
    aggregate: str = "mean",
    subject_weights: Sequence[float] | None = None,
    iterations_per_sample: int = 20,
    progress: Callable[[dict[str, Any]], bool | None] | None = None,
) -> dict[str, Any]:
    """One design for every problem (``windows[i]`` on ``problems[i]``): ``aggregate`` is
    ``"mean"``, ``"worst"`` or ``"weights"`` (with ``subject_weights``); the violation is
    the sum over subjects. :meth:`Problem.optimize`'s result with ``subjects``, each
    subject's evaluation of the best design (``{name: (n,) column}``)."""

def point_force_wrench(
    point: tuple[float, float], force: tuple[float, float], moment: float
) -> tuple[float, float, float]: ...
def leg_links(design: Sequence[float], theta_r: float) -> tuple[float, float]:
    """``(LL₁, LL₂)`` (m) of a design vector with the bearings ``theta_r`` (rad) apart."""

def reach_shortfall(l: float, r: float, distance: _Array) -> _Array:
    """Per distance ``|E − O|``: 0 where a leg ``(l, r)`` reaches, the shortfall (m)
    beyond ``l + r`` positive, inside ``|l − r|`` negative (same shape)."""
