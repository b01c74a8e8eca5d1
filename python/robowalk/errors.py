"""The exceptions robowalk raises.

Every error the package reports on purpose is a :class:`RobowalkError`. The
subclasses say which input was wrong; each message names the file, line, field or
parameter and what was expected. The file and configuration errors are also
``ValueError`` subclasses, so ``except ValueError`` keeps working for code that
does not know robowalk.
"""

from __future__ import annotations

from pathlib import Path

__all__ = [
    "ConfigError",
    "GaitDataError",
    "InfeasibleDesignError",
    "LoadsFileError",
    "ModelError",
    "ModelFileError",
    "MotionFileError",
    "RobowalkError",
]


class RobowalkError(Exception):
    """Base class of every error robowalk raises on purpose."""


class _FileError(RobowalkError, ValueError):
    """An input file that cannot be used; the message names the file (and line)."""

    def __init__(self, path: str | Path | None, message: str, line: int | None = None):
        self.path = None if path is None else str(path)
        self.line = line
        where = self.path or "<input>"
        if line is not None:
            where = f"{where}, line {line}"
        super().__init__(f"{where}: {message}")


class ModelError(RobowalkError, ValueError):
    """A model description that cannot be built (bad mass, unknown parent, unsupported joint...)."""


class ModelFileError(_FileError, ModelError):
    """An OpenSim ``.osim`` model that is malformed or outside the supported planar subset."""


class MotionFileError(_FileError):
    """A ``.mot``/``.sto`` storage file that is malformed, truncated or inconsistent."""


class LoadsFileError(_FileError):
    """An OpenSim ExternalLoads ``.xml`` file (or the data it points to) that cannot be used."""


class GaitDataError(RobowalkError, ValueError):
    """Gait arrays that cannot be used (NaN/Inf, time not increasing, too few samples...)."""


class ConfigError(RobowalkError, ValueError):
    """A parameter, bound, weight or setting outside its valid range."""


class InfeasibleDesignError(RobowalkError, ValueError):
    """A design the device cannot realize on this gait (e.g. unreachable at every sample)."""
