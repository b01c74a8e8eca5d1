//! `robowalk._core`: the thin PyO3 layer over `robowalk-core`. It converts arrays and
//! typed dicts, releases the GIL around the core's work, and maps errors to the
//! package's exception classes; all the physics lives in the core crate.

use pyo3::prelude::*;

mod convert;
mod model;
mod problem;
mod spline;
mod tree;

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<model::Model>()?;
    m.add_class::<problem::Problem>()?;
    m.add_class::<tree::Tree>()?;
    m.add_class::<spline::NaturalSpline>()?;
    m.add_function(wrap_pyfunction!(model::point_force_wrench, m)?)?;
    m.add_function(wrap_pyfunction!(problem::leg_links, m)?)?;
    m.add_function(wrap_pyfunction!(problem::optimize_population, m)?)?;
    m.add_function(wrap_pyfunction!(problem::reach_shortfall, m)?)?;
    m.add("EVALUATION_FIELDS", problem::evaluation_field_names())?;
    let keys = pyo3::types::PyDict::new(m.py());
    for (dict, names) in problem::settings_keys() {
        keys.set_item(dict, names.to_vec())?;
    }
    m.add("SETTINGS_KEYS", keys)?;
    m.add("MAX_PARTICLES", robowalk_core::pso::MAX_PARTICLES)?;
    m.add("MAX_ITERATIONS", robowalk_core::pso::MAX_ITERATIONS)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
