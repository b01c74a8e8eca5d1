"""robowalk: human-model-in-the-loop design of the RoboWalk exoskeleton.

The library takes a person's walk (an OpenSim model, motion and ground forces),
simulates the person and the RoboWalk bodyweight-support device together in the
sagittal plane, and searches the device's dimensions so that the user's knees work
less, the motor is small and the device does not push the user sideways.

Main entry points:

* :class:`HumanModel` — ``HumanModel.from_osim(path)``, ``HumanModel.default()``;
  inverse dynamics, mass matrix, COM, Jacobians (Rust core).
* :class:`Gait` — ``Gait.from_opensim(motion, grf)``, ``Gait.default()``; q, q̇, q̈
  through OpenSim's own InverseDynamicsTool pipeline, phases.
* :func:`inverse_dynamics` — OpenSim-comparable inverse dynamics of a gait.
* :class:`Design`, :func:`analyze` — what a device design does to the user.
* :func:`optimize`, :func:`compare` — the paper's three strategies and Table 6.
* :func:`population`, :func:`sweep` — scaled subjects (ANSUR II percentiles) and many
  independent runs in one table, locally or on a Dask cluster.
* ``optimize(subjects=...)``, :func:`adjustable` — one design for a population, and a
  shared frame with per-user link lengths within adjustment ranges.

Units are SI (m, kg, s, N, N·m, rad) everywhere except where a name says ``_deg``
or ``_rpm``. Errors are :class:`RobowalkError` subclasses (see :mod:`robowalk.errors`).
"""

from typing import TYPE_CHECKING

from robowalk import _startup

_startup.exit_quietly_on_ctrl_c()

from robowalk._core import __version__  # noqa: E402
from robowalk.analysis import Analysis, analyze  # noqa: E402
from robowalk.augmented import AugmentedModel  # noqa: E402
from robowalk.design import DEFAULT_BOUNDS, EXTENDED_BOUNDS, Attachment, Design, Device  # noqa: E402
from robowalk.errors import (  # noqa: E402
    ConfigError,
    GaitDataError,
    InfeasibleDesignError,
    LoadsFileError,
    ModelError,
    ModelFileError,
    MotionFileError,
    RobowalkError,
)
from robowalk.gait import PHASES, Gait  # noqa: E402
from robowalk.inverse_dynamics import InverseDynamics, inverse_dynamics  # noqa: E402
from robowalk.landscape import Landscape, landscape  # noqa: E402
from robowalk.model import HumanModel, PointLoad  # noqa: E402
from robowalk.optimize import Comparison, OptimizeResult, compare, optimize  # noqa: E402
from robowalk.pareto import ParetoResult, pareto  # noqa: E402
from robowalk.sensitivity import SensitivityResult, sensitivity  # noqa: E402
from robowalk.sweep import Task, sweep, sweep_tasks  # noqa: E402

if TYPE_CHECKING:  # the lazy members, for type checkers
    from robowalk.exact_model import ExactModel
    from robowalk.id_setup import InverseDynamicsSetup
    from robowalk.population_design import AdjustableResult, PopulationResult, adjustable
    from robowalk.scaling import Subject, population

#: What ``import robowalk`` does not import until first used (the 3D model's modules
#: take ~60 ms to import, and a ``robowalk compare`` needs none of them). A member
#: named like its own module (``sweep``, ``pareto``, ...) cannot be lazy: importing the
#: submodule would rebind the package's attribute to the module.
_LAZY = {
    "ExactModel": "robowalk.exact_model",
    "InverseDynamicsSetup": "robowalk.id_setup",
    "AdjustableResult": "robowalk.population_design",
    "PopulationResult": "robowalk.population_design",
    "adjustable": "robowalk.population_design",
    "Subject": "robowalk.scaling",
    "population": "robowalk.scaling",
}


def __getattr__(name: str) -> object:
    """The members of :data:`_LAZY`, imported on first access (PEP 562)."""
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'robowalk' has no attribute {name!r}")
    import importlib

    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_LAZY))


__all__ = [
    "DEFAULT_BOUNDS",
    "EXTENDED_BOUNDS",
    "PHASES",
    "AdjustableResult",
    "Analysis",
    "Attachment",
    "AugmentedModel",
    "Comparison",
    "ConfigError",
    "Design",
    "Device",
    "ExactModel",
    "Gait",
    "GaitDataError",
    "HumanModel",
    "InfeasibleDesignError",
    "InverseDynamics",
    "InverseDynamicsSetup",
    "Landscape",
    "LoadsFileError",
    "ModelError",
    "ModelFileError",
    "MotionFileError",
    "OptimizeResult",
    "ParetoResult",
    "PointLoad",
    "PopulationResult",
    "RobowalkError",
    "SensitivityResult",
    "Subject",
    "Task",
    "__version__",
    "adjustable",
    "analyze",
    "compare",
    "inverse_dynamics",
    "landscape",
    "optimize",
    "pareto",
    "population",
    "sensitivity",
    "sweep",
    "sweep_tasks",
]

_startup.restore_ctrl_c()
