//! Conversions at the Python boundary: arrays, dicts of settings, and errors.
//!
//! Every core call runs through [`run_detached`]: the GIL is released, a panic is
//! caught (and reported as a `RobowalkError`, never as a crash or a `PanicException`),
//! and core errors become the package's exception classes (`robowalk.errors`).

use std::panic::{catch_unwind, AssertUnwindSafe};

use numpy::{PyArray1, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::PyKeyboardInterrupt;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyType};
use robowalk_core::Error;

/// The `robowalk.errors` class for a core error kind.
fn class_name(e: &Error) -> &'static str {
    match e {
        Error::Model(_) => "ModelError",
        Error::Gait(_) => "GaitDataError",
        Error::Config(_) => "ConfigError",
        Error::Infeasible(_) => "InfeasibleDesignError",
        Error::Singular(_) => "GaitDataError",
        Error::Interrupted => "RobowalkError",
    }
}

/// Builds the Python exception of class `name` (from `robowalk.errors`) with `message`.
pub fn package_error(py: Python<'_>, name: &str, message: String) -> PyErr {
    let class = py
        .import("robowalk.errors")
        .and_then(|m| m.getattr(name))
        .and_then(|c| c.cast_into::<PyType>().map_err(PyErr::from));
    match class {
        Ok(class) => PyErr::from_type(class, message),
        Err(e) => e,
    }
}

/// Maps a core error to its Python exception.
pub fn to_py_err(py: Python<'_>, e: Error) -> PyErr {
    match e {
        Error::Interrupted => PyKeyboardInterrupt::new_err("optimization interrupted"),
        other => package_error(py, class_name(&other), other.to_string()),
    }
}

/// Runs `f` without the GIL, catching panics; maps its error to Python.
pub fn run_detached<T, F>(py: Python<'_>, f: F) -> PyResult<T>
where
    T: Send,
    F: FnOnce() -> Result<T, Error> + Send,
{
    match py.detach(|| catch_unwind(AssertUnwindSafe(f))) {
        Ok(Ok(v)) => Ok(v),
        Ok(Err(e)) => Err(to_py_err(py, e)),
        Err(panic) => {
            let what = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown".into());
            Err(package_error(
                py,
                "RobowalkError",
                format!("internal error in robowalk's core (please report it): {what}"),
            ))
        }
    }
}

/// A float64 array as a flat slice (C order), with its shape.
pub fn flat<'a>(py: Python<'_>, a: &'a PyReadonlyArrayDyn<'_, f64>, name: &str) -> PyResult<&'a [f64]> {
    a.as_slice().map_err(|_| {
        package_error(
            py,
            "ConfigError",
            format!("{name} must be a C-contiguous float64 array"),
        )
    })
}

/// Checks an array's shape, naming it and what was expected.
pub fn expect_shape(
    py: Python<'_>,
    a: &PyReadonlyArrayDyn<'_, f64>,
    name: &str,
    shape: &[Option<usize>],
) -> PyResult<()> {
    let got = a.shape();
    let ok = got.len() == shape.len() && got.iter().zip(shape).all(|(g, s)| s.is_none_or(|s| s == *g));
    if ok {
        return Ok(());
    }
    let want: Vec<String> = shape
        .iter()
        .map(|s| s.map_or("n".into(), |v| v.to_string()))
        .collect();
    Err(package_error(
        py,
        "ConfigError",
        format!("{name} has shape {got:?}, expected ({})", want.join(", ")),
    ))
}

/// A new numpy array of `shape` from a flat vector.
pub fn array<'py>(py: Python<'py>, v: Vec<f64>, shape: &[usize]) -> PyResult<Bound<'py, PyAny>> {
    let a = PyArray1::from_vec(py, v);
    Ok(a.reshape(shape.to_vec())?.into_any())
}

/// Reads settings from a dict: `apply(key, value)` for each entry; unknown keys raise a
/// `ConfigError` listing the valid ones.
pub fn for_each_setting<'py>(
    py: Python<'py>,
    dict: Option<&Bound<'py, PyDict>>,
    what: &str,
    valid: &[&str],
    mut apply: impl FnMut(&str, &Bound<'py, PyAny>) -> PyResult<()>,
) -> PyResult<()> {
    let Some(dict) = dict else { return Ok(()) };
    for (k, v) in dict.iter() {
        let key: String = k.extract()?;
        if !valid.contains(&key.as_str()) {
            return Err(package_error(
                py,
                "ConfigError",
                format!("unknown {what} setting '{key}'; valid: {}", valid.join(", ")),
            ));
        }
        apply(&key, &v).map_err(|e| {
            package_error(
                py,
                "ConfigError",
                format!("{what} setting '{key}': {}", e.value(py)),
            )
        })?;
    }
    Ok(())
}

/// A required field of a dict, converted, with an error naming `context.key`.
pub fn field<'py, T>(py: Python<'py>, d: &Bound<'py, PyDict>, key: &str, context: &str) -> PyResult<T>
where
    T: for<'a> FromPyObject<'a, 'py>,
{
    let item = d
        .get_item(key)?
        .ok_or_else(|| package_error(py, "ModelError", format!("{context}: missing field '{key}'")))?;
    item.extract::<T>().map_err(|_| {
        package_error(
            py,
            "ModelError",
            format!(
                "{context}.{key}: cannot use {} here",
                item.repr().map_or("?".into(), |r| r.to_string())
            ),
        )
    })
}
