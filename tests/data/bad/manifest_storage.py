"""Expected outcome of every storage/ExternalLoads corpus file in this directory.

Each case is ``(filename, exception class name, message fragment)``. ``*.xml`` files are
read with ``read_external_loads``, every other file with ``read_storage``. A class of
``None`` means the file must read successfully (the fragment is then unused). The
fragment is matched against ``str(exception)``, which starts with the file's path and
``, line N`` where a line applies.
"""

CASES = [
    # ---- storage files that must read (tolerated variants of mot_valid.mot)
    ("mot_valid.mot", None, ""),
    ("mot_bom.mot", None, ""),
    ("mot_crlf.mot", None, ""),
    ("mot_cr.mot", None, ""),
    ("mot_bom_crlf.mot", None, ""),
    ("mot_spaces.mot", None, ""),
    ("mot_time_uppercase.mot", None, ""),
    ("sto_opensim4_no_name.sto", None, ""),
    ("sto_no_counts.sto", None, ""),
    ("sto_indegrees_uppercase.sto", None, ""),
    ("loads_data.mot", None, ""),
    # ---- malformed storage files
    (
        "mot_truncated_last_row.mot",
        "MotionFileError",
        "line 12: row has 2 values but there are 3 column labels (truncated?",
    ),
    (
        "mot_truncated_mid_token.mot",
        "MotionFileError",
        "line 12: column 'b' (field 3): '-2.4e-' is not a number",
    ),
    (
        "mot_truncated_rows.mot",
        "MotionFileError",
        "truncated: header says nRows=8 but the file has 5 rows",
    ),
    (
        "mot_nrows_too_small.mot",
        "MotionFileError",
        "line 3: header says nRows=3 but the file has 5 rows",
    ),
    (
        "mot_nrows_not_number.mot",
        "MotionFileError",
        "line 3: header nRows='five'; expected a whole number",
    ),
    ("mot_missing_endheader.mot", "MotionFileError", "no 'endheader' line"),
    ("mot_garbage_header.mot", "MotionFileError", "no 'endheader' line"),
    ("mot_no_header.mot", "MotionFileError", "is the OpenSim header missing?"),
    ("mot_empty.mot", "MotionFileError", "the file is empty"),
    ("mot_whitespace_only.mot", "MotionFileError", "the file is empty"),
    (
        "mot_no_label_line.mot",
        "MotionFileError",
        "no column-label line after 'endheader'",
    ),
    (
        "mot_missing_label_line.mot",
        "MotionFileError",
        "line 7: first column label is '0.00'; expected 'time' (is the column-label line missing?)",
    ),
    (
        "mot_missing_time.mot",
        "MotionFileError",
        "line 7: first column label is 'a'; expected 'time'",
    ),
    (
        "mot_duplicate_columns.mot",
        "MotionFileError",
        "line 7: duplicate column label 'a' (columns 2 and 3)",
    ),
    (
        "mot_comma_labels.mot",
        "MotionFileError",
        "OpenSim storage files use tabs/spaces as separators and '.' as decimal mark",
    ),
    (
        "mot_commas_separator.mot",
        "MotionFileError",
        "line 8: ',' found in a data row; OpenSim storage files use tabs/spaces",
    ),
    (
        "mot_decimal_comma.mot",
        "MotionFileError",
        "line 8: ',' found in a data row; OpenSim storage files use tabs/spaces",
    ),
    (
        "mot_nan.mot",
        "MotionFileError",
        "line 10: column 'a' (field 2): value 'nan' is not finite",
    ),
    (
        "mot_inf.mot",
        "MotionFileError",
        "line 11: column 'b' (field 3): value '-inf' is not finite",
    ),
    (
        "mot_overflow.mot",
        "MotionFileError",
        "line 9: column 'a' (field 2): value '1e999' is not finite",
    ),
    (
        "mot_text_in_numbers.mot",
        "MotionFileError",
        "line 10: column 'a' (field 2): 'abc' is not a number",
    ),
    (
        "mot_underscore_number.mot",
        "MotionFileError",
        "line 10: column 'a' (field 2): '1_000' is not a number",
    ),
    (
        "mot_double_dot.mot",
        "MotionFileError",
        "line 10: column 'a' (field 2): '1.2.3' is not a number",
    ),
    (
        "mot_extra_value.mot",
        "MotionFileError",
        "line 11: row has 4 values but there are 3 column labels",
    ),
    (
        "mot_zero_rows.mot",
        "MotionFileError",
        "line 7: no data rows after the column labels",
    ),
    (
        "mot_ncolumns_mismatch.mot",
        "MotionFileError",
        "line 4: header says nColumns=4 but the column-label line (line 7) has 3 labels",
    ),
    (
        "mot_indegrees_maybe.mot",
        "MotionFileError",
        "line 5: header inDegrees='maybe'; expected 'yes' or 'no'",
    ),
    ("mot_binary.mot", "MotionFileError", "line 1: binary data (NUL byte)"),
    ("mot_latin1.mot", "MotionFileError", "line 2: byte 0xe9 is not UTF-8 text"),
    # ---- ExternalLoads files that must read
    ("loads_valid.xml", None, ""),
    ("loads_v4.xml", None, ""),
    ("loads_disabled_force.xml", None, ""),
    ("loads_applies_false.xml", None, ""),
    # ---- malformed ExternalLoads files
    ("loads_malformed.xml", "LoadsFileError", "line 7: malformed XML: mismatched tag"),
    ("loads_truncated.xml", "LoadsFileError", "line 18: malformed XML: unclosed token"),
    (
        "loads_unknown_encoding.xml",
        "LoadsFileError",
        "malformed XML: unknown encoding: klingon",
    ),
    (
        "loads_not_externalloads.xml",
        "LoadsFileError",
        "no <ExternalLoads> element (root is <OpenSimDocument>)",
    ),
    ("loads_no_forces.xml", "LoadsFileError", "no <ExternalForce> in <ExternalLoads>"),
    (
        "loads_all_disabled.xml",
        "LoadsFileError",
        "every ExternalForce is disabled (right)",
    ),
    (
        "loads_bad_flag.xml",
        "LoadsFileError",
        "ExternalForce 'right': <isDisabled>maybe</isDisabled>; expected 'true' or 'false'",
    ),
    (
        "loads_missing_body.xml",
        "LoadsFileError",
        "ExternalForce 'left': missing or empty <applied_to_body>",
    ),
    (
        "loads_missing_force_identifier.xml",
        "LoadsFileError",
        "ExternalForce 'right': missing or empty <force_identifier>",
    ),
    (
        "loads_duplicate_names.xml",
        "LoadsFileError",
        "duplicate ExternalForce names ['right']",
    ),
    (
        "loads_unnamed_force.xml",
        "LoadsFileError",
        "ExternalForce #2 has no name attribute",
    ),
    ("loads_no_datafile_element.xml", "LoadsFileError", "missing or empty <datafile>"),
    (
        "loads_missing_datafile.xml",
        "LoadsFileError",
        "(from <datafile>loads_does_not_exist.mot</datafile>) is missing or unreadable",
    ),
    (
        "loads_missing_columns.xml",
        "LoadsFileError",
        "'right': <force_identifier>r_force_v</force_identifier> needs columns r_force_vx",
    ),
    (
        "loads_missing_point_columns.xml",
        "LoadsFileError",
        "missing: 1_l_px, 1_l_py, 1_l_pz; close matches: l_px, l_py, l_pz",
    ),
    (
        "loads_bad_datafile_content.xml",
        "MotionFileError",
        "mot_text_in_numbers.mot, line 10: column 'a' (field 2): 'abc' is not a number",
    ),
]
