"""Type stubs of the Rust extension ``robowalk._core`` (crates/robowalk-py).

Low-level: arrays are float64 and C-contiguous, ``q`` rows in the model's coordinate
order, loads are ground-frame spatial forces ``(moment about the ground origin, fx, fy)``
per body of the *expanded* tree (the planar base adds two massless virtual bodies).
Use the documented Python API (:class:`robowalk.HumanModel`, :func:`robowalk.analyze`,
:func:`robowalk.optimize`) unless you need these directly.
"""

from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import NDArray

__version__: str

Array = NDArray[np.float64]

class Model:
    def __init__(self, spec: dict[str, Any]) -> None: ...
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
        self, q: Array, qd: Array, qdd: Array, loads: Array | None = None, reactions: bool = False
    ) -> tuple[Array, Array | None]: ...
    def newton_euler(
        self, q: Array, qd: Array, qdd: Array, loads: Array | None = None
    ) -> tuple[Array, Array]: ...
    def mass_matrix(self, q: Array) -> Array: ...
    def center_of_mass(self, q: Array, qd: Array, qdd: Array) -> Array: ...
    def point_kinematics(
        self, q: Array, qd: Array, qdd: Array, body: int, local: tuple[float, float]
    ) -> Array: ...
    def body_poses(self, q: Array) -> Array: ...
    def point_jacobian(self, q: Array, body: int, local: tuple[float, float]) -> Array: ...
    def single_support(
        self,
        q: Array,
        qd: Array,
        qdd: Array,
        stance: list[int],
        local: tuple[float, float] = (0.0, 0.0),
        loads: Array | None = None,
    ) -> Array: ...
    def contact_solve_full(
        self,
        q: Array,
        qd: Array,
        qdd: Array,
        feet: list[int],
        local: tuple[float, float] = (0.0, 0.0),
    ) -> tuple[Array, Array]: ...
    def bias_forces(self, q: Array, qd: Array) -> Array: ...
    def gravity_forces(self, q: Array) -> Array: ...

class Problem:
    def __init__(
        self,
        model: Model,
        q: Array,
        qd: Array,
        qdd: Array,
        phase: list[int],
        attachment: dict[str, Any],
        settings: dict[str, float] | None = None,
    ) -> None: ...
    @property
    def n_samples(self) -> int: ...
    @property
    def weight(self) -> float: ...
    @property
    def support_target(self) -> float: ...
    def reach(self) -> Array: ...
    def analyze(
        self,
        design: list[float],
        window: list[int],
        spec: dict[str, Any] | None = None,
        slow: bool = False,
    ) -> dict[str, Any]: ...
    def evaluate(
        self, designs: Array, window: list[int], spec: dict[str, Any] | None = None
    ) -> Array: ...
    def optimize(
        self,
        strategy: str,
        window: list[int],
        bounds: tuple[list[float], list[float]],
        spec: dict[str, Any] | None = None,
        pso: dict[str, Any] | None = None,
        iterations_per_sample: int = 20,
        progress: Callable[[int, int, float, float, int], bool | None] | None = None,
    ) -> dict[str, Any]: ...

def point_force_wrench(
    point: tuple[float, float], force: tuple[float, float], moment: float
) -> tuple[float, float, float]: ...
