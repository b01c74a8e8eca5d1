//! The ground contact of the 3D model solved from the dynamics (docs/model.md §16.9).
//!
//! With the motion prescribed, RNEA leaves generalized forces on the base (the six
//! coordinates of the ground joint) that no muscle can supply: the residuals. The
//! ground supplies them. In single support the stance foot carries a full 6-D wrench
//! `W` (ground axes, moment about the foot body's origin) chosen so that the residuals
//! vanish; in double support the two feet's `(W_L, W_R)` is the minimum-norm split:
//!
//! ```text
//! τ(W) = τ₀ + G W,   G[:, c] = τ(q, 0, 0; unit wrench c on the foot; no gravity)
//! SSP:  G_b W = −τ₀,b               (6 × 6 solve)
//! DSP:  W = G_bᵀ (G_b G_bᵀ)⁻¹ (−τ₀,b) (6 × 12, minimum norm)
//! ```
//!
//! where `_b` keeps the base rows. A planar model's base (a rotation and two
//! translations) has three rows: the same minimum-norm formula then gives, in single
//! support too, the wrench whose out-of-plane parts (moments x, y, force z) vanish, since
//! they do no work on planar coordinates (their columns of `G_b` are zero). `G` is `−Jᵀ` of the foot's spatial velocity (the load
//! enters RNEA linearly), so the solve needs no Jacobian of its own. The final RNEA with
//! the contact applied leaves the joint forces (and reactions) consistent with it.

use nalgebra::{DMatrix, DVector};

use super::kinematics::body_pose;
use super::model::{AxisKind, TreeModel};
use super::rnea::{rnea_in_field, BodyForces};
use super::TreeData;
use crate::error::{Error, Result};
use crate::spatial3::{Force, Pose, Vec3};

/// A contact solve's outcome.
#[derive(Clone, Debug, PartialEq)]
pub struct ContactSolution {
    /// Generalized forces with the contact applied (base rows ≈ 0), coordinate order.
    pub tau: Vec<f64>,
    /// The wrench on each contact foot (in the order given): ground axes, moment about
    /// the foot body's origin.
    pub wrenches: Vec<Force>,
}

/// The base coordinates: those of the joint between ground and the first body, when it
/// has six (a CustomJoint with three rotations and three translations, or a FreeJoint),
/// or is planar: three, one rotation and two translations (docs/model.md §16.9).
pub fn base_coordinates(model: &TreeModel) -> Result<Vec<usize>> {
    let root = model
        .nodes
        .first()
        .map(|n| n.joint)
        .ok_or_else(|| Error::Model(format!("model '{}' has no moving body", model.name)))?;
    let root_nodes = || model.nodes.iter().filter(|n| n.joint == root);
    let mut coords: Vec<usize> = root_nodes().map(|n| n.coordinate).collect();
    coords.sort_unstable();
    coords.dedup();
    let rotations = root_nodes().filter(|n| n.kind == AxisKind::Rotation).count();
    let planar = coords.len() == 3 && rotations == 1 && root_nodes().count() == 3;
    if coords.len() != 6 && !planar {
        return Err(Error::Model(format!(
            "model '{}': joint '{}' between ground and the first body has {} coordinates \
             ({rotations} rotations); the contact solve needs a six-coordinate (floating) \
             base or a planar one (one rotation, two translations)",
            model.name,
            model.joints[root],
            coords.len()
        )));
    }
    Ok(coords)
}

/// Solves the ground contact at one state: RNEA with `loads`, then the wrench on each of
/// `feet` (one: single support; two: double support, minimum norm) that zeroes the
/// generalized forces of `base`, then RNEA again with the contact applied (so `data`
/// holds the joint forces with it). `feet` empty: RNEA with `loads` alone.
pub fn solve_contact(
    model: &TreeModel,
    data: &mut TreeData,
    state: [&[f64]; 3],
    loads: &BodyForces,
    feet: &[usize],
    base: &[usize],
) -> Result<ContactSolution> {
    solve_contact_in_field(model, data, state, -model.gravity, loads, feet, base)
}

/// [`solve_contact`] with the ground accelerating at `a_ground` (zero with a
/// motionless state: the contact's share of the loads alone, the part linear in them).
pub fn solve_contact_in_field(
    model: &TreeModel,
    data: &mut TreeData,
    state: [&[f64]; 3],
    a_ground: Vec3,
    loads: &BodyForces,
    feet: &[usize],
    base: &[usize],
) -> Result<ContactSolution> {
    let map = ContactMap::new(model, data, state[0], feet);
    solve_contact_with(model, data, state, a_ground, loads, &map, base)
}

/// What the contact solve needs of a configuration alone: the feet on the ground, their
/// origins in ground and `G`. Built once, it serves every load and field at that `q`
/// (the augmented model's baseline and its map's nine inputs).
#[derive(Clone, Debug)]
pub struct ContactMap {
    feet: Vec<usize>,
    origins: Vec<Vec3>,
    g: DMatrix<f64>,
}

impl ContactMap {
    /// The map of `feet` (none, one or two bodies) at configuration `q`.
    pub fn new(model: &TreeModel, data: &mut TreeData, q: &[f64], feet: &[usize]) -> ContactMap {
        if feet.is_empty() {
            return ContactMap {
                feet: Vec::new(),
                origins: Vec::new(),
                g: DMatrix::zeros(model.dof(), 0),
            };
        }
        let zeros = vec![0.0; model.dof()];
        super::kinematics::update_kinematics(model, data, q, &zeros, &zeros);
        let origins: Vec<Vec3> = feet.iter().map(|&f| body_pose(model, data, f).p).collect();
        let g = wrench_map(model, data, q, feet, &origins);
        ContactMap {
            feet: feet.to_vec(),
            origins,
            g,
        }
    }
}

/// [`solve_contact_in_field`] with the configuration's [`ContactMap`] given (`state[0]`
/// must be the `q` it was built at).
pub fn solve_contact_with(
    model: &TreeModel,
    data: &mut TreeData,
    state: [&[f64]; 3],
    a_ground: Vec3,
    loads: &BodyForces,
    map: &ContactMap,
    base: &[usize],
) -> Result<ContactSolution> {
    rnea_in_field(model, data, state, a_ground, Some(loads));
    if map.feet.is_empty() {
        return Ok(ContactSolution {
            tau: data.tau.clone(),
            wrenches: Vec::new(),
        });
    }
    let wrench = base_solve(&map.g, &data.tau, base, map.feet.len())?;
    let wrenches: Vec<Force> = wrench
        .chunks_exact(6)
        .map(|w| Force::new(Vec3::new(w[0], w[1], w[2]), Vec3::new(w[3], w[4], w[5])))
        .collect();
    let mut applied = loads.clone();
    for ((&foot, origin), w) in map.feet.iter().zip(&map.origins).zip(&wrenches) {
        applied.per_body[foot] += Pose::translation(*origin).force_to_parent(w);
    }
    rnea_in_field(model, data, state, a_ground, Some(&applied));
    Ok(ContactSolution {
        tau: data.tau.clone(),
        wrenches,
    })
}

/// `G` (`dof × 6·feet`, column-major as nalgebra stores it): the generalized forces of a
/// unit wrench component (moment x, y, z, force x, y, z about the foot's origin, ground
/// axes) on each foot, from a motionless state (the part of RNEA linear in the loads).
fn wrench_map(
    model: &TreeModel,
    data: &mut TreeData,
    q: &[f64],
    feet: &[usize],
    origins: &[Vec3],
) -> DMatrix<f64> {
    let dof = model.dof();
    let zeros = vec![0.0; dof];
    let mut loads = BodyForces::zeros(model.body_count());
    let still_state = [q, &zeros[..], &zeros[..]];
    let mut g = DMatrix::zeros(dof, 6 * feet.len());
    for (k, (&foot, origin)) in feet.iter().zip(origins).enumerate() {
        for c in 0..6 {
            let mut w = [0.0; 6];
            w[c] = 1.0;
            let unit = Force::new(Vec3::new(w[0], w[1], w[2]), Vec3::new(w[3], w[4], w[5]));
            loads.per_body[foot] = Pose::translation(*origin).force_to_parent(&unit);
            rnea_in_field(model, data, still_state, Vec3::zeros(), Some(&loads));
            for (r, t) in data.tau.iter().enumerate() {
                g[(r, 6 * k + c)] = *t;
            }
        }
        loads.per_body[foot] = Force::ZERO;
    }
    g
}

/// The contact wrenches that zero the base rows of `tau0 + G W` (six base rows in
/// single support: the unique solution; otherwise the minimum-norm one).
fn base_solve(g: &DMatrix<f64>, tau0: &[f64], base: &[usize], feet: usize) -> Result<Vec<f64>> {
    let a = DMatrix::from_fn(base.len(), 6 * feet, |r, c| g[(base[r], c)]);
    let b = DVector::from_iterator(base.len(), base.iter().map(|&r| -tau0[r]));
    let singular = || {
        Error::Singular(
            "the stance foot's wrench cannot balance the base residuals (the foot's \
             Jacobian on the base is singular)"
                .into(),
        )
    };
    let w = if a.is_square() {
        a.lu().solve(&b).ok_or_else(singular)?
    } else {
        let at = a.transpose();
        let lambda = (&a * &at).lu().solve(&b).ok_or_else(singular)?;
        at * lambda
    };
    if w.iter().any(|v| !v.is_finite()) {
        return Err(singular());
    }
    Ok(w.iter().copied().collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_models::gait_like_spec;
    use crate::test_models::trees::gait2392;
    use crate::tree::kinematics::{center_of_mass, update_kinematics};
    use crate::tree::rnea::rnea;

    fn state(model: &TreeModel, seed: u64) -> [Vec<f64>; 3] {
        let mut x = seed as f64;
        let mut next = || {
            x = (x * 1.618_033_988_749 + 0.31).fract();
            x - 0.5
        };
        let q: Vec<f64> = (0..model.dof()).map(|_| 0.6 * next()).collect();
        let qd: Vec<f64> = (0..model.dof()).map(|_| 2.0 * next()).collect();
        let qdd: Vec<f64> = (0..model.dof()).map(|_| 5.0 * next()).collect();
        [q, qd, qdd]
    }

    /// gait2392, its base coordinates and its heels (left, right).
    fn gait2392_with_feet() -> (TreeModel, Vec<usize>, [usize; 2]) {
        let model = TreeModel::new(&gait2392()).unwrap();
        let base = base_coordinates(&model).unwrap();
        let feet = ["calcn_l", "calcn_r"].map(|b| model.body_index(b).unwrap());
        (model, base, feet)
    }

    /// On random states, in each phase: the base rows vanish and the contact forces are
    /// the whole body's `m (a_com − g)` (Newton); each solution is handed to `also`.
    fn check_balance_and_newton(
        model: &TreeModel,
        base: &[usize],
        feet: [usize; 2],
        also: impl Fn(&ContactSolution, f64),
    ) {
        let mut data = TreeData::new(model);
        for seed in 1..6 {
            let [q, qd, qdd] = state(model, seed);
            let loads = BodyForces::zeros(model.body_count());
            for stance in [&feet[..1], &feet[1..], &feet[..]] {
                let sol = solve_contact(model, &mut data, [&q, &qd, &qdd], &loads, stance, base).unwrap();
                let scale = sol.tau.iter().fold(1.0f64, |m, t| m.max(t.abs()));
                for &b in base {
                    assert!(sol.tau[b].abs() < 1e-9 * scale, "base row {b}: {}", sol.tau[b]);
                }
                update_kinematics(model, &mut data, &q, &qd, &qdd);
                let [_, _, acc] = center_of_mass(model, &data);
                let need = (acc - model.gravity) * model.total_mass();
                let got = sol.wrenches.iter().fold(Vec3::zeros(), |s, w| s + w.f);
                assert!(
                    (got - need).norm() < 1e-8 * need.norm().max(1.0),
                    "{got} vs {need}"
                );
                also(&sol, scale);
            }
        }
    }

    #[test]
    fn the_contact_zeroes_the_base_and_obeys_newtons_law() {
        let (model, base, feet) = gait2392_with_feet();
        check_balance_and_newton(&model, &base, feet, |_, _| {});
    }

    #[test]
    fn double_support_is_the_minimum_norm_split() {
        let (model, base, feet) = gait2392_with_feet();
        let mut data = TreeData::new(&model);
        let [q, qd, qdd] = state(&model, 7);
        let loads = BodyForces::zeros(model.body_count());
        let sol = solve_contact(&model, &mut data, [&q, &qd, &qdd], &loads, &feet, &base).unwrap();
        // W = Aᵀ λ: orthogonal to the null space of A = G_b (a move along a null
        // direction keeps the base balanced and would only lengthen W).
        rnea(&model, &mut data, &q, &qd, &qdd, Some(&loads));
        let origins: Vec<Vec3> = feet.iter().map(|&f| body_pose(&model, &data, f).p).collect();
        let g = wrench_map(&model, &mut data, &q, &feet, &origins);
        let a = DMatrix::from_fn(6, 12, |r, c| g[(base[r], c)]);
        let w = DVector::from_iterator(
            12,
            sol.wrenches
                .iter()
                .flat_map(|f| f.n.iter().chain(f.f.iter()).copied().collect::<Vec<_>>()),
        );
        // the null space of A: the eigenvectors of AᵀA (12 × 12) beyond A's rank 6
        let eig = nalgebra::SymmetricEigen::new(a.transpose() * &a);
        let top = eig.eigenvalues.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let mut nulls = 0;
        for (k, lambda) in eig.eigenvalues.iter().enumerate() {
            if lambda.abs() < 1e-12 * top {
                let null = eig.eigenvectors.column(k);
                assert!(
                    null.dot(&w).abs() < 1e-9 * w.norm(),
                    "null direction {k}: {}",
                    null.dot(&w)
                );
                nulls += 1;
            }
        }
        assert_eq!(nulls, 6);
    }

    #[test]
    fn a_planar_base_gets_the_in_plane_wrench_that_zeroes_it() {
        let model = TreeModel::new(&crate::tree::planar::from_planar(&gait_like_spec()).unwrap()).unwrap();
        let base = base_coordinates(&model).unwrap();
        assert_eq!(base.len(), 3);
        let feet = ["talus_l", "talus_r"].map(|b| model.body_index(b).unwrap());
        check_balance_and_newton(&model, &base, feet, |sol, scale| {
            // nothing out of the plane: moments x, y and force z vanish
            for w in &sol.wrenches {
                assert!(w.n.x.abs() + w.n.y.abs() + w.f.z.abs() < 1e-12 * scale, "{w:?}");
            }
        });
    }

    #[test]
    fn a_model_without_a_floating_base_is_refused() {
        let mut spec = gait2392();
        // the pelvis's translations removed: three coordinates left on the ground joint
        spec.coordinates.drain(3..6);
        for joint in &mut spec.joints {
            for axis in &mut joint.axes {
                match axis.coordinate {
                    Some(c) if (3..6).contains(&c) => {
                        axis.coordinate = None;
                        axis.function = crate::tree::Function::Constant(0.0);
                    }
                    Some(c) if c >= 6 => axis.coordinate = Some(c - 3),
                    _ => {}
                }
            }
        }
        let model = TreeModel::new(&spec).unwrap();
        let err = base_coordinates(&model).unwrap_err().to_string();
        assert!(err.contains("has 3 coordinates"), "{err}");
    }
}
