//! Whole-trial calls on the 3D model: every sample of a trial (row-major arrays, one row
//! per sample) in parallel over chunks of samples, one [`TreeData`] per worker; results
//! do not depend on the number of threads.

use rayon::prelude::*;

use super::crba::mass_matrix;
use super::data::TreeData;
use super::kinematics::{center_of_mass, update_kinematics};
use super::model::TreeModel;
use super::rnea::{rnea, BodyForces};
use crate::error::{py_float, Error, Result};
use crate::samples::{self, Rows};
use crate::spatial3::{Force, Vec3};

const CHUNK: usize = 32;

/// Checks that `values` hold `n` finite rows of `dof` coordinates.
pub fn check_states(model: &TreeModel, name: &str, values: &[f64]) -> Result<usize> {
    let dof = model.dof();
    if dof == 0 || values.len() % dof != 0 {
        return Err(Error::Gait(format!(
            "{name} has {} values, not a multiple of the model's {dof} coordinates",
            values.len()
        )));
    }
    if let Some(i) = values.iter().position(|v| !v.is_finite()) {
        return Err(Error::Gait(format!(
            "{name}[{}, {}] = {} is not finite (coordinate '{}')",
            i / dof,
            i % dof,
            py_float(values[i]),
            model.coordinates[i % dof]
        )));
    }
    Ok(values.len() / dof)
}

/// Per-sample loads from `n × body_count × 6` values `(nx, ny, nz, fx, fy, fz)`: ground
/// coordinates, moment about the ground origin.
pub fn loads_from_rows(model: &TreeModel, rows: &[f64], n: usize) -> Result<Vec<BodyForces>> {
    check_load_rows(model, rows, n)?;
    let nb = model.body_count();
    Ok(rows
        .chunks_exact(nb * 6)
        .map(|s| {
            let mut loads = BodyForces::zeros(nb);
            fill_loads(&mut loads, s);
            loads
        })
        .collect())
}

/// Checks `n × body_count × 6` finite load values.
fn check_load_rows(model: &TreeModel, rows: &[f64], n: usize) -> Result<()> {
    let nb = model.body_count();
    if rows.len() != n * nb * 6 {
        return Err(Error::Gait(format!(
            "loads have {} values, expected {n} samples × {nb} bodies × 6",
            rows.len()
        )));
    }
    crate::error::ensure_finite("loads", rows)
}

/// One sample's loads (`body_count × 6` values) into `loads`.
fn fill_loads(loads: &mut BodyForces, sample: &[f64]) {
    for (f, w) in loads.per_body.iter_mut().zip(sample.chunks_exact(6)) {
        *f = Force::new(Vec3::new(w[0], w[1], w[2]), Vec3::new(w[3], w[4], w[5]));
    }
}

/// [`crate::samples::for_each_sample`] over [`CHUNK`]-row chunks with one [`TreeData`]
/// per chunk, or the caller's own `data` (building a [`TreeData`] costs about an RNEA).
fn for_each_sample_with<S, I, F>(
    model: &TreeModel,
    data: Option<&mut TreeData>,
    n: usize,
    width: usize,
    out: &mut [f64],
    scratch: I,
    per_sample: F,
) where
    I: Fn() -> S + Sync,
    F: Fn(&mut TreeData, &mut S, usize, &mut [f64]) + Sync,
{
    let rows = Rows {
        n,
        width,
        chunk: CHUNK,
    };
    samples::for_each_sample(data, || TreeData::new(model), rows, out, scratch, per_sample);
}

fn for_each_sample<F>(model: &TreeModel, n: usize, width: usize, out: &mut [f64], per_sample: F)
where
    F: Fn(&mut TreeData, usize, &mut [f64]) + Sync,
{
    for_each_sample_with(
        model,
        None,
        n,
        width,
        out,
        || (),
        |data, _, k, row| per_sample(data, k, row),
    );
}

/// Checks a trial's states (and loads): `n` rows of `dof` finite values each.
fn check_trial(
    model: &TreeModel,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    loads: Option<&[BodyForces]>,
) -> Result<usize> {
    let n = check_states(model, "q", q)?;
    for (name, a) in [("qd", qd), ("qdd", qdd)] {
        if check_states(model, name, a)? != n {
            return Err(Error::Gait(format!(
                "{name} has {} values but q has {}",
                a.len(),
                q.len()
            )));
        }
    }
    if loads.is_some_and(|l| l.len() != n) {
        return Err(Error::Gait(format!(
            "loads are given for a different number of samples than q's {n}"
        )));
    }
    Ok(n)
}

/// Generalized forces of every sample (`n × dof`), under gravity and the optional loads.
pub fn inverse_dynamics(
    model: &TreeModel,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    loads: Option<&[BodyForces]>,
) -> Result<Vec<f64>> {
    let n = check_trial(model, q, qd, qdd, loads)?;
    let dof = model.dof();
    let mut out = vec![0.0; n * dof];
    for_each_sample(model, n, dof, &mut out, |data, k, row| {
        let r = k * dof..(k + 1) * dof;
        let f = loads.map(|l| &l[k]);
        rnea(model, data, &q[r.clone()], &qd[r.clone()], &qdd[r], f);
        row.copy_from_slice(&data.tau);
    });
    Ok(out)
}

/// [`inverse_dynamics`] with the loads as `n × body_count × 6` values `(nx, ny, nz, fx,
/// fy, fz)` (ground coordinates, moment about the ground origin; what
/// [`loads_from_rows`] reads), read into one buffer per worker instead of one
/// [`BodyForces`] allocated per sample.
pub fn inverse_dynamics_rows(
    model: &TreeModel,
    state: [&[f64]; 3],
    loads: Option<&[f64]>,
) -> Result<Vec<f64>> {
    rows_with(model, None, state, loads)
}

/// [`inverse_dynamics_rows`] on the calling thread with the caller's work buffers
/// (built for `model`), for one or a few states: building a [`TreeData`] costs about
/// as much as an RNEA.
pub fn inverse_dynamics_rows_in(
    model: &TreeModel,
    data: &mut TreeData,
    state: [&[f64]; 3],
    loads: Option<&[f64]>,
) -> Result<Vec<f64>> {
    rows_with(model, Some(data), state, loads)
}

/// [`inverse_dynamics_rows`] in `data` if given, else in the batch's buffers.
fn rows_with(
    model: &TreeModel,
    data: Option<&mut TreeData>,
    [q, qd, qdd]: [&[f64]; 3],
    loads: Option<&[f64]>,
) -> Result<Vec<f64>> {
    let n = check_trial(model, q, qd, qdd, None)?;
    if let Some(rows) = loads {
        check_load_rows(model, rows, n)?;
    }
    let (dof, nb) = (model.dof(), model.body_count());
    let mut out = vec![0.0; n * dof];
    // One load buffer per chunk, only when there are loads.
    let scratch = || BodyForces::zeros(if loads.is_some() { nb } else { 0 });
    for_each_sample_with(model, data, n, dof, &mut out, scratch, |data, buf, k, row| {
        let r = k * dof..(k + 1) * dof;
        let f = loads.map(|rows| {
            fill_loads(buf, &rows[k * nb * 6..(k + 1) * nb * 6]);
            &*buf
        });
        rnea(model, data, &q[r.clone()], &qd[r.clone()], &qdd[r], f);
        row.copy_from_slice(&data.tau);
    });
    Ok(out)
}

/// Mass matrices of every sample (`n × dof × dof`).
pub fn mass_matrices(model: &TreeModel, q: &[f64]) -> Result<Vec<f64>> {
    let n = check_states(model, "q", q)?;
    let dof = model.dof();
    let mut out = vec![0.0; n * dof * dof];
    for_each_sample(model, n, dof * dof, &mut out, |data, k, row| {
        mass_matrix(model, data, &q[k * dof..(k + 1) * dof], row);
    });
    Ok(out)
}

/// Centre of mass, its velocity and acceleration of every sample (`n × 9`).
pub fn centers_of_mass(model: &TreeModel, q: &[f64], qd: &[f64], qdd: &[f64]) -> Result<Vec<f64>> {
    let n = check_trial(model, q, qd, qdd, None)?;
    let dof = model.dof();
    let mut out = vec![0.0; n * 9];
    for_each_sample(model, n, 9, &mut out, |data, k, row| {
        let r = k * dof..(k + 1) * dof;
        update_kinematics(model, data, &q[r.clone()], &qd[r.clone()], &qdd[r]);
        let c = center_of_mass(model, data);
        for (i, v) in c.iter().enumerate() {
            row[3 * i..3 * i + 3].copy_from_slice(v.as_slice());
        }
    });
    Ok(out)
}

/// Every joint's reaction on its child at every sample (`n × joints × 6`: moment about
/// the child's origin, force; ground axes), under gravity and the optional loads.
pub fn reactions(
    model: &TreeModel,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    loads: Option<&[BodyForces]>,
) -> Result<Vec<f64>> {
    let n = check_trial(model, q, qd, qdd, loads)?;
    let dof = model.dof();
    let width = 6 * model.joints.len();
    let mut out = vec![0.0; n * width];
    for_each_sample(model, n, width, &mut out, |data, k, row| {
        let r = k * dof..(k + 1) * dof;
        let f = loads.map(|l| &l[k]);
        super::rnea::joint_reactions(model, data, [&q[r.clone()], &qd[r.clone()], &qdd[r]], f, row);
    });
    Ok(out)
}

/// The ground contact solved from the dynamics at every sample (docs/model.md §16.9):
/// `contact[k]` says which of the two `feet` (body indices) touch the ground at sample
/// `k` (bit 0 the first, bit 1 the second; 0: none). Returns per sample the generalized
/// forces with the contact applied (`dof`) and each foot's wrench (`2 × 6`: moment
/// about the foot's origin, force; ground axes; zeros off the ground): rows of
/// `dof + 12`.
pub fn contacts(
    model: &TreeModel,
    state: [&[f64]; 3],
    loads: Option<&[BodyForces]>,
    feet: [usize; 2],
    contact: &[u8],
) -> Result<Vec<f64>> {
    let [q, qd, qdd] = state;
    let n = check_trial(model, q, qd, qdd, loads)?;
    if contact.len() != n {
        return Err(Error::Gait(format!(
            "{} contact labels for {n} samples",
            contact.len()
        )));
    }
    if let Some(&bad) = contact.iter().find(|&&c| c > 3) {
        return Err(Error::Config(format!(
            "contact label {bad}: expected 0 (none), 1, 2 or 3 (both feet)"
        )));
    }
    if feet.iter().any(|&f| f >= model.body_count()) || feet[0] == feet[1] {
        return Err(Error::Config(format!(
            "feet {feet:?}: expected two different bodies of the {}",
            model.body_count()
        )));
    }
    let base = super::contact::base_coordinates(model)?;
    let dof = model.dof();
    let width = dof + 12;
    let none = BodyForces::zeros(model.body_count());
    let rows: Vec<Result<Vec<f64>>> = (0..n)
        .into_par_iter()
        .with_min_len(CHUNK)
        .map_init(
            || TreeData::new(model),
            |data, k| {
                let r = k * dof..(k + 1) * dof;
                let on: Vec<usize> = (0..2).filter(|&i| contact[k] & (1 << i) != 0).collect();
                let stance: Vec<usize> = on.iter().map(|&i| feet[i]).collect();
                let load = loads.map_or(&none, |l| &l[k]);
                let sol = super::contact::solve_contact(
                    model,
                    data,
                    [&q[r.clone()], &qd[r.clone()], &qdd[r]],
                    load,
                    &stance,
                    &base,
                )
                .map_err(|e| Error::Gait(format!("sample {k}: {e}")))?;
                let mut row = vec![0.0; width];
                row[..dof].copy_from_slice(&sol.tau);
                for (&i, w) in on.iter().zip(&sol.wrenches) {
                    let at = dof + 6 * i;
                    row[at..at + 3].copy_from_slice(w.n.as_slice());
                    row[at + 3..at + 6].copy_from_slice(w.f.as_slice());
                }
                Ok(row)
            },
        )
        .collect();
    let mut out = Vec::with_capacity(n * width);
    for row in rows {
        out.extend(row?);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_models::trees;

    /// The calling-thread version with the caller's buffers gives the batch's bits, with
    /// and without loads, and leaves the buffers fit for the next call.
    #[test]
    fn inverse_dynamics_in_the_callers_buffers_gives_the_batchs_bits() {
        let model = TreeModel::new(&trees::gait2392()).expect("valid fixture");
        let (dof, nb) = (model.dof(), model.body_count());
        let mut data = TreeData::new(&model);
        for n in 1..4 {
            let x = |i: usize| ((i * 7919 + n * 104_729) % 2000) as f64 / 1000.0 - 1.0;
            let state: Vec<f64> = (0..3 * n * dof).map(x).collect();
            let (q, rest) = state.split_at(n * dof);
            let (qd, qdd) = rest.split_at(n * dof);
            let loads: Vec<f64> = (0..n * nb * 6).map(|i| 50.0 * x(i + 17)).collect();
            for l in [None, Some(&loads[..])] {
                let batch = inverse_dynamics_rows(&model, [q, qd, qdd], l).unwrap();
                let here = inverse_dynamics_rows_in(&model, &mut data, [q, qd, qdd], l).unwrap();
                assert_eq!(
                    batch.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
                    here.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
                );
            }
        }
        let bad = vec![f64::NAN; dof];
        assert!(inverse_dynamics_rows_in(&model, &mut data, [&bad, &bad, &bad], None).is_err());
    }
}
