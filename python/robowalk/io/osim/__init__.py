"""Read an OpenSim 4.x ``.osim`` model and reduce it to the planar ``ModelSpec``.

This is the reduction of docs/model.md §1. What is read:

* ``<gravity>`` (x, y; a non-zero z component is refused: it is not planar);
* every ``<Body>`` of the ``<BodySet>``: ``<mass>``, ``<mass_center>`` and the third of the
  six ``<inertia>`` numbers (``Ixx Iyy Izz Ixy Ixz Iyz``, about the COM);
* every joint of the ``<JointSet>`` with its ``<frames>`` (``PhysicalOffsetFrame``) and, for a
  ``CustomJoint``, its ``<SpatialTransform>``;
* the ``<ConstraintSet>``, only to refuse enforced constraints (they change the dynamics).

Muscles and other forces, markers, geometry, contact geometry, probes and controllers are
ignored (a force that is not a muscle gets a line in ``ModelSpec.notes``, as do coordinates
marked locked or prescribed, which are read as free coordinates).

Supported joints (anything else is refused with a :class:`~robowalk.errors.ModelFileError`
that names the joint and why):

* ``PinJoint``: rotation about the common z axis of its two frames -> ``"revolute"``;
* ``CustomJoint`` with one coordinate that drives exactly one rotation about z as the identity
  (``LinearFunction`` slope 1; an intercept is a constant angle offset, kept in the joint
  angle) and translations that are constants or functions (``Constant``, ``LinearFunction``,
  ``SimmSpline``, ``NaturalCubicSpline``, ``MultiplierFunction`` of those) of that coordinate
  -> ``"revolute"``. The **ideal knee** (docs/model.md §1, ``knee="ideal"``): the translation is
  frozen at its value at coordinate 0. OpenSim's ``CustomJoint`` (Simbody's FunctionBased
  mobilizer, built in ``CustomJoint::extendAddToSystem``) places the child frame at
  ``X_PC = T(t(q)) * R(q)``: the translation ``t`` is expressed in the *parent* offset frame
  and applied before the rotation, so the child frame's origin (the joint centre) is at
  ``t(q)`` in the parent frame whatever the angle. That has been checked numerically against
  OpenSim 4.6 (tibia origin in the femur frame is ``t`` for every knee angle); translation and
  rotation axes are normalized, as OpenSim does.
* ``CustomJoint`` with three coordinates: one rotation about z and translations along the
  parent frame's x and y, all identities (``"planar"``, coordinates ``(rotation, tx, ty)``,
  ``X_PC = T(tx, ty) * R(rotation)``); ``PlanarJoint`` (same motion, coordinates
  ``rz, tx, ty``). Only between ground and a body (the floating base).
* ``WeldJoint``: the child body is merged into its parent (mass, COM and ``Izz`` by the
  parallel-axis theorem, in the parent's canonical frame).

Frames and conventions (see :mod:`robowalk.model_spec`): every canonical body frame is the
child frame of the joint that carries it. When that child frame is a ``PhysicalOffsetFrame``
away from the body origin, the body's COM and all its outgoing joints are re-expressed in it,
and ``frames`` records where the OpenSim body frame sits in the canonical body. A joint's
``(x, y, angle)`` is the pose of its parent frame (composed with the CustomJoint's constant
translation and angle offset) in the parent's canonical frame. Offset-frame orientations
(body-fixed x-y-z) must have zero x and y rotations (``|value| <= 1e-12``); a z rotation is
honoured.

Out-of-plane (z) offsets are dropped. They do not change the sagittal dynamics: every joint
axis is parallel to z, so z offsets of joint frames, COMs and translation axes move points
along z only, and the z moment and x/y forces do not depend on them (nor on ``Ixz``, ``Iyz``).
The bundled models have such offsets (hip frames at z = ±0.0835 m, subtalar and mtp frames).

Coordinates are listed in OpenSim's CoordinateSet order: joints in ``<JointSet>`` order, a
``CustomJoint``'s coordinates in order of first use by its SpatialTransform (rotation1..3, then
translation1..3), as OpenSim builds them.

Bodies and joints come in topological order: depth first from ground, children in
``<JointSet>`` order (for the bundled models that is the file order).

Not supported (refused): OpenSim 3.x files (joints nested in bodies), reversed joints
(``<reverse>true``), joints into ground, bodies welded to ground, closed loops (a body that is
the child of two joints), bodies without a joint, enforced constraints, DOCTYPE declarations.

Parsing: the XML is read with expat into an ``xml.etree.ElementTree`` tree (expat is the
parser ElementTree uses; calling it directly records each element's line for the error
messages). Frame references (``socket_parent_frame``, ``socket_child_frame``,
``socket_parent``) are OpenSim component paths, absolute (``/bodyset/pelvis``,
``/jointset/hip_r/pelvis_offset``) or relative to the component that owns the socket
(``pelvis_offset``, ``../../../bodyset/pelvis``); a bare body name is accepted as a legacy
spelling. Where OpenSim 4.6 picks one of several candidate elements (a TransformAxis, its
function), this reader picks the same one (see ``custom_joint._find_object``).

The package's modules, one job each: ``reader`` (:func:`read_osim`: the file, the
``<Model>``, gravity, constraints), ``xmltree`` (the hardened XML parse, numbers and
flags), ``bodies``, ``frames`` (component paths and offset frames), ``joints``,
``custom_joint`` (a SpatialTransform reduced to a revolute joint or the planar base),
``functions`` (OpenSim's functions), ``pose`` (planar transforms), ``assembly`` (welds,
topological order, canonical frames, the :class:`~robowalk.model_spec.ModelSpec`) and
``subset`` (what is supported).
"""

from __future__ import annotations

from robowalk.io.osim.functions import (
    Constant,
    LinearFunction,
    MultiplierFunction,
    NaturalCubicSpline,
    SimmSpline,
)
from robowalk.io.osim.reader import read_osim

__all__ = [
    "Constant",
    "LinearFunction",
    "MultiplierFunction",
    "NaturalCubicSpline",
    "SimmSpline",
    "read_osim",
    "read_osim_exact",
]


def __getattr__(name: str) -> object:
    """``read_osim_exact``, imported on first use: the 3D reader is not needed to read a
    planar model (PEP 562)."""
    if name == "read_osim_exact":
        from robowalk.io.osim.exact import read_osim_exact

        return read_osim_exact
    raise AttributeError(f"module 'robowalk.io.osim' has no attribute {name!r}")
