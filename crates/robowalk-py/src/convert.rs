//! Conversions at the Python boundary: arrays, typed dicts, and errors.
//!
//! Every core call runs through [`run_detached`]: the GIL is released, a panic is
//! caught (and reported as a `RobowalkError`, never as a crash or a `PanicException`),
//! and core errors become the package's exception classes (`robowalk.errors`) through
//! the one conversion [`to_py_err`]. Dicts are read into typed structs declared with
//! [`dict_struct!`]: one list of fields gives the struct, its keys and its reader.

use std::panic::{catch_unwind, AssertUnwindSafe};

use numpy::{PyArray1, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::PyKeyboardInterrupt;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use robowalk_core::Error;

pyo3::import_exception!(robowalk.errors, RobowalkError);
pyo3::import_exception!(robowalk.errors, ModelError);
pyo3::import_exception!(robowalk.errors, GaitDataError);
pyo3::import_exception!(robowalk.errors, ConfigError);
pyo3::import_exception!(robowalk.errors, InfeasibleDesignError);

/// The Python exception of a core error: the one place that maps error kinds to the
/// package's exception classes.
pub fn to_py_err(e: Error) -> PyErr {
    let message = e.to_string();
    match e {
        Error::Model(_) => ModelError::new_err(message),
        Error::Gait(_) | Error::Singular(_) => GaitDataError::new_err(message),
        Error::Config(_) => ConfigError::new_err(message),
        Error::Infeasible(_) => InfeasibleDesignError::new_err(message),
        Error::Interrupted => PyKeyboardInterrupt::new_err("optimization interrupted"),
    }
}

/// A `ConfigError` with `message`.
pub fn config_error(message: impl Into<String>) -> PyErr {
    to_py_err(Error::Config(message.into()))
}

/// Runs `f` without the GIL, catching panics; maps its error to Python.
pub fn run_detached<T, F>(py: Python<'_>, f: F) -> PyResult<T>
where
    T: Send,
    F: FnOnce() -> Result<T, Error> + Send,
{
    match py.detach(|| catch_unwind(AssertUnwindSafe(f))) {
        Ok(Ok(v)) => Ok(v),
        Ok(Err(e)) => Err(to_py_err(e)),
        Err(panic) => {
            let what = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown".into());
            Err(RobowalkError::new_err(format!(
                "internal error in robowalk's core (please report it): {what}"
            )))
        }
    }
}

/// A float64 array as a flat slice (C order), with its shape.
pub fn flat<'a>(a: &'a PyReadonlyArrayDyn<'_, f64>, name: &str) -> PyResult<&'a [f64]> {
    a.as_slice()
        .map_err(|_| config_error(format!("{name} must be a C-contiguous float64 array")))
}

/// Checks an array's shape, naming it and what was expected.
pub fn expect_shape(a: &PyReadonlyArrayDyn<'_, f64>, name: &str, shape: &[Option<usize>]) -> PyResult<()> {
    let got = a.shape();
    let ok = got.len() == shape.len() && got.iter().zip(shape).all(|(g, s)| s.is_none_or(|s| s == *g));
    if ok {
        return Ok(());
    }
    let want: Vec<String> = shape
        .iter()
        .map(|s| s.map_or("n".into(), |v| v.to_string()))
        .collect();
    Err(config_error(format!(
        "{name} has shape {got:?}, expected ({})",
        want.join(", ")
    )))
}

/// The shape of a state array `q`, `q̇` or `q̈` of `dof` coordinates: a trial
/// `(n, dof)`, or one state `(dof,)` when all three are one-dimensional (read as a
/// one-row trial). Checks each array's shape, naming it.
pub fn state_shape(arrays: [(&PyReadonlyArrayDyn<'_, f64>, &str); 3], dof: usize) -> PyResult<StateShape> {
    let one = arrays.iter().all(|(a, _)| a.ndim() == 1);
    let expected: &[Option<usize>] = if one { &[Some(dof)] } else { &[None, Some(dof)] };
    for (a, name) in arrays {
        expect_shape(a, name, expected)?;
    }
    Ok(StateShape {
        n: if one { 1 } else { arrays[0].0.shape()[0] },
        one,
    })
}

/// What [`state_shape`] found.
#[derive(Clone, Copy, Debug)]
pub struct StateShape {
    /// Samples.
    pub n: usize,
    /// One state given as `(dof,)` arrays: results per state drop the sample axis.
    pub one: bool,
}

impl StateShape {
    /// The shape of a result with `per_state` values per state.
    pub fn of(&self, per_state: &[usize]) -> Vec<usize> {
        let mut shape = if self.one { vec![] } else { vec![self.n] };
        shape.extend_from_slice(per_state);
        shape
    }
}

/// A new numpy array of `shape` from a flat vector.
pub fn array<'py, T: numpy::Element>(
    py: Python<'py>,
    v: Vec<T>,
    shape: &[usize],
) -> PyResult<Bound<'py, PyAny>> {
    let a = PyArray1::from_vec(py, v);
    Ok(a.reshape(shape.to_vec())?.into_any())
}

// -- typed dicts ------------------------------------------------------------------------

/// What a [`dict_struct!`] field is when its key is absent: `Some(None)` for an
/// `Option` field, `None` (an error naming the key) for a required one.
pub trait Absent: Sized {
    fn absent() -> Option<Self>;
}

impl<T> Absent for Option<T> {
    fn absent() -> Option<Self> {
        Some(None)
    }
}

macro_rules! required {
    ($($t:ty),*) => { $(impl Absent for $t { fn absent() -> Option<Self> { None } })* };
}
required!(String, f64, i64, usize, u64, bool);
impl<T> Absent for Vec<T> {
    fn absent() -> Option<Self> {
        None
    }
}
impl<A, B> Absent for (A, B) {
    fn absent() -> Option<Self> {
        None
    }
}
impl<T, const N: usize> Absent for [T; N] {
    fn absent() -> Option<Self> {
        None
    }
}

/// `obj` as a dict, or an error of `kind` naming `what`.
pub fn as_dict<'py>(
    obj: &Bound<'py, PyAny>,
    what: &str,
    kind: fn(String) -> Error,
) -> PyResult<Bound<'py, PyDict>> {
    obj.cast::<PyDict>().cloned().map_err(|_| {
        to_py_err(kind(format!(
            "expected a dict of {what}s, got {}",
            type_name(obj)
        )))
    })
}

/// A dict key as a string, or an error of `kind` naming it.
pub fn key_of(key: &Bound<'_, PyAny>, what: &str, kind: fn(String) -> Error) -> PyResult<String> {
    key.extract::<String>()
        .map_err(|_| to_py_err(kind(format!("{what} {}: keys must be strings", repr(key)))))
}

/// The value of `what` `key`, converted; an error of `kind` naming the key and the value
/// (an error of a nested typed dict already names its own key and passes unchanged).
pub fn item<'py, T>(
    value: &Bound<'py, PyAny>,
    what: &str,
    key: &str,
    kind: fn(String) -> Error,
) -> PyResult<T>
where
    T: for<'a> FromPyObject<'a, 'py>,
{
    value.extract::<T>().map_err(|e| {
        let e: PyErr = e.into();
        if e.is_instance_of::<RobowalkError>(value.py()) {
            return e;
        }
        to_py_err(kind(format!(
            "{what} '{key}' = {}: {}",
            repr(value),
            e.value(value.py())
        )))
    })
}

/// The error for a key `what` does not have, listing the valid ones.
pub fn unknown_key(what: &str, key: &str, valid: &[&str], kind: fn(String) -> Error) -> PyErr {
    to_py_err(kind(format!(
        "unknown {what} '{key}'; valid: {}",
        valid.join(", ")
    )))
}

/// A field's value, or its absent value, or an error naming the missing key.
pub fn present<T: Absent>(value: Option<T>, what: &str, key: &str, kind: fn(String) -> Error) -> PyResult<T> {
    value
        .or_else(T::absent)
        .ok_or_else(|| to_py_err(kind(format!("missing {what} '{key}'"))))
}

fn repr(v: &Bound<'_, PyAny>) -> String {
    v.repr().map_or_else(|_| "?".into(), |r| r.to_string())
}

fn type_name(v: &Bound<'_, PyAny>) -> String {
    v.get_type().name().map_or_else(|_| "?".into(), |n| n.to_string())
}

/// Declares a struct read from a Python dict, its fields listed once: each field is a
/// key; an unknown key, a value of the wrong type, or a missing key of a non-`Option`
/// field is an error (of the given core error kind) naming the key.
///
/// ```ignore
/// dict_struct! { struct Weights ("weight", Error::Config) { fx: Option<f64>, knee: Option<f64> } }
/// ```
macro_rules! dict_struct {
    (
        $(#[$meta:meta])*
        struct $name:ident ($what:literal, $kind:path) {
            $($(#[$fmeta:meta])* $field:ident : $ty:ty),* $(,)?
        }
    ) => {
        $(#[$meta])*
        pub struct $name {
            $($(#[$fmeta])* pub $field: $ty,)*
        }

        impl $name {
            /// The dict's keys, in declaration order.
            pub const KEYS: &'static [&'static str] = &[$(stringify!($field)),*];
        }

        impl $crate::convert::Absent for $name {
            fn absent() -> Option<Self> {
                None
            }
        }

        impl<'a, 'py> pyo3::FromPyObject<'a, 'py> for $name {
            type Error = pyo3::PyErr;

            fn extract(obj: pyo3::Borrowed<'a, 'py, pyo3::PyAny>) -> pyo3::PyResult<Self> {
                use pyo3::types::PyDictMethods;
                let kind: fn(String) -> robowalk_core::Error = $kind;
                let dict = $crate::convert::as_dict(&obj, $what, kind)?;
                $(let mut $field: Option<$ty> = None;)*
                for (key, value) in dict.iter() {
                    let key = $crate::convert::key_of(&key, $what, kind)?;
                    match key.as_str() {
                        $(stringify!($field) => {
                            $field = Some($crate::convert::item(&value, $what, &key, kind)?)
                        })*
                        _ => return Err($crate::convert::unknown_key($what, &key, Self::KEYS, kind)),
                    }
                }
                Ok($name {
                    $($field: $crate::convert::present($field, $what, stringify!($field), kind)?,)*
                })
            }
        }
    };
}
pub(crate) use dict_struct;

/// Reads an optional dict argument as `T` (absent: every field absent).
pub fn read_dict<'py, T>(d: Option<&Bound<'py, PyAny>>) -> PyResult<Option<T>>
where
    T: for<'a> FromPyObject<'a, 'py, Error = PyErr>,
{
    d.filter(|d| !d.is_none()).map(|d| d.extract::<T>()).transpose()
}

/// Sets `target` to `value` when given.
pub fn set<T>(target: &mut T, value: Option<T>) {
    if let Some(v) = value {
        *target = v;
    }
}
