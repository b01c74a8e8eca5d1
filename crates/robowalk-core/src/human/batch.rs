//! Whole-trial calls: one call evaluates every sample of a gait (row-major arrays,
//! one row per sample), in parallel over chunks of samples with one [`Data`] per
//! chunk ([`crate::samples`]). Results do not depend on the number of threads (each
//! sample is computed alone, in the same order of operations).

use super::contact::{solve_single_support, ContactPoint, ContactWrench};
use super::crba::mass_matrix;
use super::data::Data;
use super::kinematics::{body_kinematics, center_of_mass, update_kinematics, PointKinematics};
use super::model::HumanModel;
use super::rnea::{joint_reaction_in_ground, rnea, ExternalForces};
use crate::error::{Error, Result};
use crate::samples::{self, Rows};
use crate::spatial::{Force, Vec2};

/// Samples per parallel task: below this a trial is cheaper on one thread.
const CHUNK: usize = 64;

/// A trial's states: `n` rows of `dof` values each for `q`, `q̇`, `q̈` (SI, rad).
#[derive(Clone, Copy, Debug)]
pub struct States<'a> {
    /// Coordinates (rad, m), row-major `n × dof`.
    pub q: &'a [f64],
    /// Velocities, same layout.
    pub qd: &'a [f64],
    /// Accelerations, same layout.
    pub qdd: &'a [f64],
    /// Number of samples.
    pub n: usize,
}

impl<'a> States<'a> {
    /// Checks the three arrays hold `n × dof` finite values.
    pub fn new(model: &HumanModel, q: &'a [f64], qd: &'a [f64], qdd: &'a [f64]) -> Result<Self> {
        let dof = model.dof();
        if dof == 0 || q.len() % dof != 0 {
            return Err(Error::Gait(format!(
                "q has {} values, not a multiple of the model's {dof} coordinates",
                q.len()
            )));
        }
        let n = q.len() / dof;
        for (name, a) in [("qd", qd), ("qdd", qdd)] {
            if a.len() != q.len() {
                return Err(Error::Gait(format!(
                    "{name} has {} values but q has {} ({n} samples × {dof})",
                    a.len(),
                    q.len()
                )));
            }
        }
        for (name, a) in [("q", q), ("qd", qd), ("qdd", qdd)] {
            check_rows(model, name, a)?;
        }
        Ok(States { q, qd, qdd, n })
    }

    /// Sample `k` as `[q, q̇, q̈]` slices.
    #[inline]
    pub fn sample(&self, k: usize, dof: usize) -> [&'a [f64]; 3] {
        let r = k * dof..(k + 1) * dof;
        [&self.q[r.clone()], &self.qd[r.clone()], &self.qdd[r]]
    }
}

/// Checks that `values` (rows of `dof` coordinates) are finite, naming the first bad
/// entry by sample and coordinate.
pub fn check_rows(model: &HumanModel, name: &str, values: &[f64]) -> Result<()> {
    let dof = model.dof().max(1);
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(i) => Err(Error::Gait(format!(
            "{name}[{}, {}] = {} is not finite (sample {}, coordinate '{}')",
            i / dof,
            i % dof,
            crate::error::py_float(values[i]),
            i / dof,
            model.coordinates[i % dof]
        ))),
    }
}

/// Per-sample external loads: `n × body_count × 3` values `(n, fx, fy)`, ground
/// coordinates, moment about the ground origin.
pub fn loads_from_rows(model: &HumanModel, rows: &[f64], n: usize) -> Result<Vec<ExternalForces>> {
    let nb = model.body_count();
    if rows.len() != n * nb * 3 {
        return Err(Error::Gait(format!(
            "loads have {} values, expected {n} samples × {nb} bodies × 3",
            rows.len()
        )));
    }
    crate::error::ensure_finite("loads", rows)?;
    Ok(rows
        .chunks_exact(nb * 3)
        .map(|s| ExternalForces {
            per_body: s.chunks_exact(3).map(|w| Force::new(w[0], w[1], w[2])).collect(),
        })
        .collect())
}

/// Runs `per_sample(data, k, out_row)` for every sample, filling `out` (`n` rows of
/// `width`): [`crate::samples::for_each_sample`] with one [`Data`] per chunk, or the
/// caller's `lent` one.
fn for_each_sample_in<F>(
    model: &HumanModel,
    lent: Option<&mut Data>,
    n: usize,
    width: usize,
    out: &mut [f64],
    per_sample: F,
) where
    F: Fn(&mut Data, usize, &mut [f64]) + Sync,
{
    let rows = Rows {
        n,
        width,
        chunk: CHUNK,
    };
    let new_data = || Data::new(model);
    samples::for_each_sample(
        lent,
        new_data,
        rows,
        out,
        || (),
        |data, _, k, row| per_sample(data, k, row),
    );
}

/// [`for_each_sample_in`] with buffers of its own.
fn for_each_sample<F>(model: &HumanModel, n: usize, width: usize, out: &mut [f64], per_sample: F)
where
    F: Fn(&mut Data, usize, &mut [f64]) + Sync,
{
    for_each_sample_in(model, None, n, width, out, per_sample);
}

/// Inverse dynamics of a trial: generalized forces (`n × dof`) and, if asked, every
/// joint's reaction force in ground axes (`n × body_count × 2`).
pub fn inverse_dynamics(
    model: &HumanModel,
    states: &States<'_>,
    loads: Option<&[ExternalForces]>,
    with_reactions: bool,
) -> (Vec<f64>, Option<Vec<f64>>) {
    inverse_dynamics_with(model, None, states, loads, with_reactions)
}

/// [`inverse_dynamics`] on the calling thread in the caller's work buffers (built for
/// `model`), for one or a few states: building a [`Data`] costs about as much as an
/// RNEA. The same numbers, bit for bit.
pub fn inverse_dynamics_in(
    model: &HumanModel,
    data: &mut Data,
    states: &States<'_>,
    loads: Option<&[ExternalForces]>,
    with_reactions: bool,
) -> (Vec<f64>, Option<Vec<f64>>) {
    inverse_dynamics_with(model, Some(data), states, loads, with_reactions)
}

fn inverse_dynamics_with(
    model: &HumanModel,
    lent: Option<&mut Data>,
    states: &States<'_>,
    loads: Option<&[ExternalForces]>,
    with_reactions: bool,
) -> (Vec<f64>, Option<Vec<f64>>) {
    let dof = model.dof();
    let nb = model.body_count();
    let width = dof + if with_reactions { 2 * nb } else { 0 };
    let mut out = vec![0.0; states.n * width];
    for_each_sample_in(model, lent, states.n, width, &mut out, |data, k, row| {
        let [q, qd, qdd] = states.sample(k, dof);
        rnea(model, data, q, qd, qdd, loads.map(|l| &l[k]));
        row[..dof].copy_from_slice(&data.tau);
        if with_reactions {
            for b in 0..nb {
                let r = joint_reaction_in_ground(data, b);
                row[dof + 2 * b] = r.x;
                row[dof + 2 * b + 1] = r.y;
            }
        }
    });
    split_columns(out, states.n, width, dof)
}

fn split_columns(out: Vec<f64>, n: usize, width: usize, first: usize) -> (Vec<f64>, Option<Vec<f64>>) {
    if width == first {
        return (out, None);
    }
    let mut a = Vec::with_capacity(n * first);
    let mut b = Vec::with_capacity(n * (width - first));
    for row in out.chunks_exact(width) {
        a.extend_from_slice(&row[..first]);
        b.extend_from_slice(&row[first..]);
    }
    (a, Some(b))
}

/// `M(q)` for each sample: `n × dof × dof`.
pub fn mass_matrices(model: &HumanModel, q: &[f64], n: usize) -> Vec<f64> {
    let dof = model.dof();
    let mut out = vec![0.0; n * dof * dof];
    for_each_sample(model, n, dof * dof, &mut out, |data, k, row| {
        let m = mass_matrix(model, data, &q[k * dof..(k + 1) * dof]);
        // nalgebra is column-major; M is symmetric, so either order is the same.
        row.copy_from_slice(m.as_slice());
    });
    out
}

/// Whole-body COM position, velocity and acceleration per sample: `n × 6`.
pub fn centers_of_mass(model: &HumanModel, states: &States<'_>) -> Vec<f64> {
    let dof = model.dof();
    let mut out = vec![0.0; states.n * 6];
    for_each_sample(model, states.n, 6, &mut out, |data, k, row| {
        let [q, qd, qdd] = states.sample(k, dof);
        update_kinematics(model, data, q, qd, qdd);
        write_point(row, &center_of_mass(model, data));
    });
    out
}

/// Kinematics of a body-fixed point (`local`, body coordinates) per sample: `n × 6`
/// (position, velocity, acceleration, ground axes).
pub fn point_kinematics(model: &HumanModel, states: &States<'_>, body: usize, local: Vec2) -> Vec<f64> {
    let dof = model.dof();
    let mut out = vec![0.0; states.n * 6];
    for_each_sample(model, states.n, 6, &mut out, |data, k, row| {
        let [q, qd, qdd] = states.sample(k, dof);
        update_kinematics(model, data, q, qd, qdd);
        write_point(row, &body_kinematics(data, body).point(local));
    });
    out
}

/// Every body's pose in ground per sample: `n × body_count × 3` (x, y, angle).
pub fn body_poses(model: &HumanModel, q: &[f64], n: usize) -> Vec<f64> {
    let dof = model.dof();
    let nb = model.body_count();
    let mut out = vec![0.0; n * nb * 3];
    for_each_sample(model, n, nb * 3, &mut out, |data, k, row| {
        super::kinematics::update_poses(model, data, &q[k * dof..(k + 1) * dof]);
        for b in 0..nb {
            let p = data.pose[b];
            row[3 * b..3 * b + 3].copy_from_slice(&[p.pos.x, p.pos.y, p.angle()]);
        }
    });
    out
}

fn write_point(row: &mut [f64], p: &PointKinematics) {
    row.copy_from_slice(&[p.pos.x, p.pos.y, p.vel.x, p.vel.y, p.acc.x, p.acc.y]);
}

/// The SSP contact solve per sample, stance foot given per sample (`None` = skip the
/// sample: its row is NaN). Rows: `dof` torques then `(fx, fy, mz)` at the contact point
/// and the contact point `(x, y)`: width `dof + 5`.
pub fn single_support(
    model: &HumanModel,
    states: &States<'_>,
    loads: Option<&[ExternalForces]>,
    stance: &[Option<ContactPoint>],
) -> Result<Vec<f64>> {
    let dof = model.dof();
    let width = dof + 5;
    if stance.len() != states.n {
        return Err(Error::Gait(format!(
            "stance has {} entries for {} samples",
            stance.len(),
            states.n
        )));
    }
    let mut out = vec![f64::NAN; states.n * width];
    let failure = std::sync::Mutex::new(None);
    for_each_sample(model, states.n, width, &mut out, |data, k, row| {
        let Some(contact) = stance[k] else { return };
        match solve_single_support(model, data, states.sample(k, dof), loads.map(|l| &l[k]), contact) {
            Ok(sol) => {
                row[..dof].copy_from_slice(&sol.tau);
                write_contact(&mut row[dof..], &sol.contacts[0]);
            }
            Err(e) => {
                // Keep the earliest failing sample, whatever the thread timing.
                let mut slot = failure.lock().expect("no panic holds the lock");
                if slot.as_ref().is_none_or(|(j, _)| k < *j) {
                    *slot = Some((k, e));
                }
            }
        }
    });
    match failure.into_inner().expect("no panic holds the lock") {
        None => Ok(out),
        Some((k, e)) => Err(Error::Gait(format!("sample {k}: {e}"))),
    }
}

fn write_contact(row: &mut [f64], c: &ContactWrench) {
    row.copy_from_slice(&[c.force.x, c.force.y, c.moment, c.point.x, c.point.y]);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_models::gait_like;

    /// The caller's buffers, reused call after call, give the batch's numbers bit for
    /// bit, with and without loads and reactions, for one state and for a short trial.
    #[test]
    fn inverse_dynamics_in_the_callers_buffers_gives_the_batchs_bits() {
        let model = gait_like();
        let (dof, nb) = (model.dof(), model.body_count());
        let mut data = Data::new(&model);
        for n in [1, 3, 70] {
            let x = |i: usize| (((i * 7919 + n * 104_729) % 2000) as f64 / 1000.0 - 1.0) * 2.0;
            let values: Vec<f64> = (0..3 * n * dof).map(x).collect();
            let (q, rest) = values.split_at(n * dof);
            let (qd, qdd) = rest.split_at(n * dof);
            let states = States::new(&model, q, qd, qdd).unwrap();
            let rows: Vec<f64> = (0..n * nb * 3).map(|i| 50.0 * x(i + 11)).collect();
            let loads = loads_from_rows(&model, &rows, n).unwrap();
            for l in [None, Some(&loads[..])] {
                for reactions in [false, true] {
                    let bits = |(tau, rx): (Vec<f64>, Option<Vec<f64>>)| {
                        let all = tau.into_iter().chain(rx.into_iter().flatten());
                        all.map(f64::to_bits).collect::<Vec<_>>()
                    };
                    let batch = bits(inverse_dynamics(&model, &states, l, reactions));
                    let here = bits(inverse_dynamics_in(&model, &mut data, &states, l, reactions));
                    assert_eq!(
                        batch,
                        here,
                        "n = {n}, loads {}, reactions {reactions}",
                        l.is_some()
                    );
                }
            }
        }
    }
}
