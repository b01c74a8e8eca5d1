"""Expected outcome of every ``osim_*`` corpus file in this directory (``read_osim``).

Each case is ``(filename, exception class name, message fragment)``. A class of ``None``
means the file must read successfully (the fragment is then unused). The fragment is matched
against ``str(exception)``, which starts with the file's path and ``, line N`` where a line
applies. Most files are one edit of ``osim_valid_minimal.osim`` (a 5-body planar model:
pelvis, thigh, shank with a SimmSpline knee, foot, toes welded to the foot).
"""

CASES = [
    # ---- files that must read
    ("osim_valid_minimal.osim", None, ""),
    ("osim_valid_path_variants.osim", None, ""),  # '../../../bodyset/x', '/jointset/j/f'
    ("osim_valid_planarjoint.osim", None, ""),  # PlanarJoint as the floating base
    ("osim_valid_multiplier_natural.osim", None, ""),  # MultiplierFunction(NaturalCubicSpline)
    ("osim_constraint_disabled.osim", None, ""),  # <isEnforced>false
    # ---- not planar
    ("osim_3d_balljoint.osim", "ModelFileError", "joint 'ankle' is a BallJoint: only planar"),
    ("osim_3d_freejoint.osim", "ModelFileError", "joint 'ground_pelvis' is a FreeJoint"),
    ("osim_3d_pin_rotated_x.osim", "ModelFileError", "pelvis_offset' <orientation>"),
    ("osim_3d_custom_rotation_y.osim", "ModelFileError", "joint 'knee' rotation1 rotates about"),
    ("osim_rotation_not_identity.osim", "ModelFileError", "must be the identity of its coord"),
    ("osim_planar_translation_scaled.osim", "ModelFileError", "a planar base's translations"),
    ("osim_planar_not_from_ground.osim", "ModelFileError", "must connect ground to the base"),
    ("osim_collinear_axes.osim", "ModelFileError", "have collinear axes"),
    ("osim_unsupported_function.osim", "ModelFileError", "translation2 uses a PolynomialFunction"),
    ("osim_gravity_z.osim", "ModelFileError", "<gravity> has a z component"),
    ("osim_constraint.osim", "ModelFileError", "constraint 'ankle_follows_knee'"),
    ("osim_reversed_joint.osim", "ModelFileError", "joint 'ankle' has <reverse>true"),
    ("osim_weld_to_ground.osim", "ModelFileError", "welds body 'toes' to ground"),
    ("osim_joint_into_ground.osim", "ModelFileError", "joint 'hip': its child frame is on ground"),
    # ---- coordinates
    ("osim_missing_coordinate.osim", "ModelFileError", "joint 'hip' (PinJoint) declares 0"),
    ("osim_axis_without_coordinate.osim", "ModelFileError", "names no coordinate"),
    ("osim_unused_coordinate.osim", "ModelFileError", "'knee_extra' that its SpatialTransform"),
    ("osim_duplicate_coordinate.osim", "ModelFileError", "coordinate 'hip_flexion' of joint"),
    # ---- bodies and numbers
    ("osim_negative_mass.osim", "ModelFileError", "body 'shank' <mass> is -3.5"),
    ("osim_zero_izz.osim", "ModelFileError", "body 'thigh' <inertia>: Izz"),
    ("osim_nan.osim", "ModelFileError", "body 'shank' <mass_center>: NaN is not a finite"),
    ("osim_inf_translation.osim", "ModelFileError", "shank_offset' <translation>: -inf"),
    ("osim_overflow.osim", "ModelFileError", "body 'thigh' <mass>: 1e999 is out of range"),
    ("osim_inertia_count.osim", "ModelFileError", "body 'shank' <inertia> (Ixx Iyy Izz"),
    ("osim_text_in_number.osim", "ModelFileError", "body 'foot' <mass>: '1.2kg' is not a"),
    ("osim_missing_mass.osim", "ModelFileError", "body 'toes' has no <mass>"),
    ("osim_duplicate_body.osim", "ModelFileError", "two bodies are named 'foot'"),
    ("osim_gravity_count.osim", "ModelFileError", "<gravity>: expected 3 numbers, got 2"),
    ("osim_spline_decreasing.osim", "ModelFileError", "x values must be strictly increasing"),
    ("osim_spline_length_mismatch.osim", "ModelFileError", "7 x values but 6 y values"),
    # ---- structure
    ("osim_truncated.osim", "ModelFileError", "not well-formed XML"),
    ("osim_empty.osim", "ModelFileError", "the file is empty"),
    ("osim_not_xml.osim", "ModelFileError", "line 1: not well-formed XML"),
    ("osim_wrong_root.osim", "ModelFileError", "root element is <html>"),
    ("osim_not_a_model.osim", "ModelFileError", "contains no <Model> (found <ExternalLoads>)"),
    ("osim_v3_format.osim", "ModelFileError", "OpenSim 3.x format"),
    ("osim_doctype.osim", "ModelFileError", "DOCTYPE declarations are not allowed"),
    ("osim_missing_bodyset.osim", "ModelFileError", "the <Model> has no <BodySet>"),
    ("osim_unknown_frame.osim", "ModelFileError", "<socket_child_frame> 'heel_offset'"),
    ("osim_unknown_body.osim", "ModelFileError", "'/bodyset/calcaneus' does not name a body"),
    ("osim_body_without_joint.osim", "ModelFileError", "body 'patella' has no joint"),
    ("osim_two_parents.osim", "ModelFileError", "body 'toes' is the child of two joints"),
    ("osim_closed_loop.osim", "ModelFileError", "form a closed loop"),
]
