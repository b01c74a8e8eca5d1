"""OpenSim InverseDynamicsTool setup files, run as OpenSim runs them (docs/model.md §16.6).

>>> setup = robowalk.InverseDynamicsSetup.from_xml("Setup_ID.xml")  # doctest: +SKIP
>>> result = setup.run()                     # the model with exact joints  # doctest: +SKIP
>>> result.save_sto("inverse_dynamics.sto")  # OpenSim's columns and order  # doctest: +SKIP

What is read: ``model_file``, ``coordinates_file``, ``external_loads_file``,
``time_range``, ``lowpass_cutoff_frequency_for_coordinates`` (negative: no filter),
``forces_to_exclude``, ``results_directory`` and ``output_gen_force_file``. Paths are
relative to the setup file's folder (or to ``input_directory`` when it is set), as
OpenSim resolves them. The coordinates go through OpenSim's filter and spline
pipeline over the whole file, then the frames of ``time_range`` are kept the way the
tool picks them (from the last frame at or before the start to the last frame at or
before the end).

robowalk has no force models, so a setup must exclude every force of the model (the
``All`` group, or ``Muscles`` / ``Actuators`` when those are all the model has, or the
forces by name); one that keeps a force in is refused with its name.
"""

from __future__ import annotations

import math
import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from robowalk.errors import ConfigError, ModelFileError
from robowalk.exact_model import ExactModel
from robowalk.gait import Gait
from robowalk.inverse_dynamics import InverseDynamics, inverse_dynamics
from robowalk.io.osim.xmltree import _bool, _children, _floats, _objects, _parse_xml, _Reader, _text
from robowalk.model import HumanModel

__all__ = ["InverseDynamicsSetup"]

_ACTUATOR_TAGS = ("Actuator", "Muscle")


@dataclass(frozen=True)
class InverseDynamicsSetup:
    """An OpenSim ``InverseDynamicsTool`` setup.

    Parameters
    ----------
    path : pathlib.Path
        The setup file.
    model_file : pathlib.Path
        The ``.osim`` model.
    coordinates_file : pathlib.Path
        The motion (IK output).
    external_loads_file : pathlib.Path or None
        The ExternalLoads ``.xml``, if any.
    time_range : tuple of (float, float)
        First and last time to solve (s).
    lowpass_hz : float
        The coordinates' low-pass cut-off (Hz); negative: no filter.
    forces_to_exclude : tuple of str
        Force names or groups excluded from the dynamics.
    results_directory : str
        Where OpenSim would write (relative to the setup's folder).
    output_gen_force_file : str
        The output file's name.
    """

    path: Path
    model_file: Path
    coordinates_file: Path
    external_loads_file: Path | None
    time_range: tuple[float, float]
    lowpass_hz: float
    forces_to_exclude: tuple[str, ...]
    results_directory: str
    output_gen_force_file: str

    @classmethod
    def from_xml(cls, path: str | os.PathLike[str]) -> InverseDynamicsSetup:
        """Reads a setup file and checks that robowalk can run it.

        Parameters
        ----------
        path : str or os.PathLike
            The ``<InverseDynamicsTool>`` setup ``.xml``.

        Returns
        -------
        InverseDynamicsSetup
            The setup, its paths resolved.

        Raises
        ------
        ModelFileError
            If the file is not an InverseDynamicsTool setup, a required field is missing
            or malformed (the message names the field and line), or the setup keeps a
            force of the model in.
        """
        spath = os.fsdecode(os.fspath(path))
        r = _Reader(spath)
        try:
            data = Path(spath).read_bytes()
        except OSError as exc:
            raise ModelFileError(spath, f"cannot read the file: {exc.strerror or exc}") from None
        root = _parse_xml(data, r)
        tool = root.find("InverseDynamicsTool") if root.tag == "OpenSimDocument" else None
        if tool is None:
            raise r.error(
                "expected an <OpenSimDocument> holding an <InverseDynamicsTool> (an OpenSim "
                "inverse-dynamics setup file)",
                root,
            )
        base = Path(spath).resolve().parent
        input_dir = _text(tool.find("input_directory")).strip()
        folder = base / input_dir if input_dir else base

        def required(tag: str) -> Path:
            elem = tool.find(tag)
            text = _text(elem).strip()
            if not text or text.lower() == "unassigned":
                raise r.error(f"<{tag}> is missing or empty", elem if elem is not None else tool)
            return folder / text

        loads_text = _text(tool.find("external_loads_file")).strip()
        t_elem = tool.find("time_range")
        t0, t1 = (-math.inf, math.inf)
        if t_elem is not None and _text(t_elem).strip():
            t0, t1 = _floats(r, t_elem, 2, "<time_range>")
            if not t1 >= t0:
                raise r.error(f"<time_range> {t0} {t1}: the end is before the start", t_elem)
        cut_elem = tool.find("lowpass_cutoff_frequency_for_coordinates")
        cutoff = -1.0
        if cut_elem is not None and _text(cut_elem).strip():
            (cutoff,) = _floats(r, cut_elem, 1, "<lowpass_cutoff_frequency_for_coordinates>")
        setup = cls(
            path=Path(spath),
            model_file=required("model_file"),
            coordinates_file=required("coordinates_file"),
            external_loads_file=(
                None
                if not loads_text or loads_text.lower() == "unassigned"
                else folder / loads_text
            ),
            time_range=(t0, t1),
            lowpass_hz=cutoff,
            forces_to_exclude=tuple(_text(tool.find("forces_to_exclude")).split()),
            results_directory=_text(tool.find("results_directory")).strip() or ".",
            output_gen_force_file=(
                _text(tool.find("output_gen_force_file")).strip() or "inverse_dynamics.sto"
            ),
        )
        setup._check_forces(r, tool)
        return setup

    def _check_forces(self, r: _Reader, tool: ET.Element) -> None:
        """Refuses a setup that keeps one of the model's forces in (no force models here)."""
        kept = _kept_forces(self.model_file, self.forces_to_exclude)
        if kept:
            elem = tool.find("forces_to_exclude")
            listed = " ".join(self.forces_to_exclude) or "nothing"
            raise r.error(
                f"<forces_to_exclude> ({listed}) keeps force(s) {', '.join(kept[:5])}"
                f"{' ...' if len(kept) > 5 else ''} of the model in; robowalk has no force "
                "models (muscles, springs, actuators), so every force must be excluded "
                "(add 'All', or 'Muscles' when the model has only muscles)",
                elem if elem is not None else tool,
            )

    def run(self, *, joints: str = "exact") -> InverseDynamics:
        """Runs the setup: the model, the filtered coordinates, the loads, the time range.

        Parameters
        ----------
        joints : {"exact", "ideal"}, optional
            ``"exact"`` (the default) reads the model as OpenSim does
            (:class:`~robowalk.ExactModel`); ``"ideal"`` uses the paper's planar
            reduction (:class:`~robowalk.HumanModel`; for a 3D model its sagittal
            reduction, :meth:`~robowalk.ExactModel.sagittal`).

        Returns
        -------
        InverseDynamics
            The generalized forces at the tool's frames, with OpenSim's column names,
            in the column order of OpenSim 4.6's output file (for ``"exact"``).

        Raises
        ------
        ConfigError
            If ``joints`` is unknown or the time range holds no frame of the motion.
        """
        model = _model(self.model_file, joints)
        gait = Gait.from_opensim(
            self.coordinates_file, self.external_loads_file, model=model, lowpass_hz=self.lowpass_hz
        )
        loads = "measured" if gait.loads else "none"
        result = inverse_dynamics(model, gait, loads=loads)
        keep = _frames(gait.time, *self.time_range)
        if keep.size == 0:
            raise ConfigError(
                f"{self.path}: <time_range> {self.time_range[0]} {self.time_range[1]} holds no "
                f"frame of {self.coordinates_file.name} ({gait.time[0]:.4f}–{gait.time[-1]:.4f} s)"
            )
        result = InverseDynamics(
            time=result.time[keep], tau=result.tau[keep], labels=result.labels, loads=loads
        )
        if isinstance(model, ExactModel) and model.spec.output_order:
            result = result.in_order(model.spec.output_order)
        return result


def planar_model(path: str | os.PathLike[str]) -> tuple[HumanModel, ExactModel | None]:
    """The paper's planar model of a file: the planar reader's (ideal knees), or, for a
    3D model it refuses, the exact model's sagittal reduction (docs/model.md §16.8).

    Parameters
    ----------
    path : str or os.PathLike
        The ``.osim`` file.

    Returns
    -------
    tuple of (HumanModel, ExactModel or None)
        The planar model, and the exact model it was reduced from (``None`` when the
        planar reader read the file).

    Raises
    ------
    ModelFileError
        The planar reader's error when neither reader takes the file.
    """
    try:
        return HumanModel.from_osim(path, joints="ideal"), None
    except ModelFileError as planar_error:
        try:
            exact = ExactModel.from_osim(path)
        except ModelFileError:
            raise planar_error from None
    return exact.sagittal(), exact


def _model(path: Path, joints: str) -> HumanModel | ExactModel:
    if joints == "exact":
        return ExactModel.from_osim(path)
    if joints == "ideal":
        return planar_model(path)[0]
    raise ConfigError(f"joints {joints!r}: expected 'exact' or 'ideal'")


def _frames(time: np.ndarray, start: float, end: float) -> np.ndarray:
    """The tool's frames: from the last frame at or before ``start`` (the first frame
    when ``start`` precedes the file) to the last at or before ``end``."""
    first = max(int(np.searchsorted(time, start, side="right")) - 1, 0)
    last = int(np.searchsorted(time, end, side="right")) - 1
    return np.arange(first, last + 1) if last >= first else np.arange(0)


def _kept_forces(model_file: Path, excluded: tuple[str, ...]) -> list[str]:
    """The model's applied forces that ``excluded`` leaves in."""
    r = _Reader(str(model_file))
    try:
        data = model_file.read_bytes()
    except OSError as exc:
        why = f"cannot read the file: {exc.strerror or exc}"
        raise ModelFileError(str(model_file), why) from None
    root = _parse_xml(data, r)
    model = root.find("Model")
    force_set = None if model is None else model.find("ForceSet")
    if force_set is None:
        return []
    groups: dict[str, set[str]] = {}
    for g in _children(force_set.find("groups")):
        groups[g.get("name", "")] = set(_text(g.find("members")).split())
    if "All" in excluded:
        return []
    out = []
    for f in _objects(force_set):
        name = f.get("name", "?")
        applies = _bool(r, f.find("appliesForce"), True, f"force '{name}' <appliesForce>")
        disabled = _bool(r, f.find("isDisabled"), False, f"force '{name}' <isDisabled>")
        if not applies or disabled:
            continue
        muscle = "Muscle" in f.tag
        actuator = muscle or any(t in f.tag for t in _ACTUATOR_TAGS)
        if (
            name in excluded
            or (muscle and "Muscles" in excluded)
            or (actuator and "Actuators" in excluded)
            or any(name in groups.get(g, ()) for g in excluded)
        ):
            continue
        out.append(f"{name} ({f.tag})")
    return out
