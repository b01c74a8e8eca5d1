//! The constrained local polish run after the swarm (docs/model.md §10): a deterministic
//! pattern search that also walks along active constraints.
//!
//! J₃'s optimum on the bundled walk is a vertex of four active constraints (LL₁ = 0.20 m,
//! the robot knee's θ₂ limit at the longest reach, R at its lower bound, θopt at its
//! upper bound), reached along a narrow curved ridge: the cost falls steeply toward the
//! infeasible side, and the feasible descent directions along the ridge span about 2.5°.
//! A pattern search over a fixed set of directions (every 15° in each plane) stalls on
//! that ridge. So each round also **restores** its infeasible axis moves: from a move
//! along axis `i` that leaves the feasible region, a bisection along each other axis `j`
//! (both ways) finds the nearest point back on the feasible side, which lies on the
//! constraint, whatever its slope. Sliding along a ridge then takes one round per step.

use crate::pso::{evaluate_rows, BatchObjective, Bounds, Fitness};

/// The result of [`polish`].
#[derive(Clone, Debug, PartialEq)]
pub struct Polished<S> {
    /// The best score found (the start's when nothing beat it).
    pub best: S,
    /// Its design (design units).
    pub x: Vec<f64>,
    /// Objective evaluations spent.
    pub evaluations: usize,
}

/// The first step, normalized coordinates.
pub const FIRST_STEP: f64 = 0.05;
/// The largest step (a success doubles the step up to this).
pub const MAX_STEP: f64 = 0.2;
/// The step down to which each basin is polished before the best is polished on.
pub const COARSE_STEP: f64 = 1e-3;
/// The polish stops when its step falls below this.
pub const LAST_STEP: f64 = 1e-7;
/// Directions per plane of two axes in the pattern (the axes and the diagonals among them).
const ANGLES: usize = 8;
/// A restoration looks this far along the other axis, in steps.
const REACH: f64 = 2.0;
/// Each section of a restoration scores this many points evenly inside its bracket (one
/// batch of the batched cost) and keeps the sub-interval where feasibility returns.
const POINTS: usize = crate::pso::CHUNK;
/// Sections per restoration: the point found is within `REACH · step / (POINTS + 1)^SECTIONS`
/// (3.4e-5 steps) of the constraint.
const SECTIONS: usize = 5;

/// A deterministic constrained pattern search from `x` (design units), scored `start`,
/// by Deb's rules, in normalized coordinates clipped to the box. Each round scores, in
/// parallel, the points one step away along each axis and along `ANGLES` (8) directions
/// evenly spread in each plane of two axes; then, for each axis move that is worse by
/// violation than the current point, the restorations along every other axis (see the
/// module's notes). It moves to the best point of the round if that beats the current
/// one (first in order on ties) and doubles the step (at most [`MAX_STEP`]); otherwise it
/// halves it. It stops when the next batch would exceed `budget` evaluations or when the step
/// falls below 1e-7.
pub fn polish<F: BatchObjective + ?Sized>(
    f: &F,
    bounds: &Bounds,
    x: &[f64],
    start: F::Score,
    budget: usize,
) -> Polished<F::Score> {
    polish_steps(f, bounds, x, start, budget, FIRST_STEP, LAST_STEP).0
}

/// [`polish`] from step `first` until the step falls below `last`; also returns the
/// step it ended with (to go on from there).
pub fn polish_steps<F: BatchObjective + ?Sized>(
    f: &F,
    bounds: &Bounds,
    x: &[f64],
    start: F::Score,
    budget: usize,
    first: f64,
    last: f64,
) -> (Polished<F::Score>, f64) {
    polish_reaching(f, bounds, x, start, budget, first, last, 0)
}

/// [`polish_steps`] whose restorations look farther when they must: a restoration
/// whose far end (two steps away) is still on the infeasible side looks twice as far,
/// up to `doublings` times (so up to `2^(doublings+1)` steps), before it gives up. A
/// constraint along which the restoring axis changes more than twice as fast as the
/// axis moved along (normalized coordinates) is only reached so; `doublings = 0` is
/// [`polish_steps`], bit for bit.
#[allow(clippy::too_many_arguments)]
pub fn polish_reaching<F: BatchObjective + ?Sized>(
    f: &F,
    bounds: &Bounds,
    x: &[f64],
    start: F::Score,
    budget: usize,
    first: f64,
    last: f64,
    doublings: usize,
) -> (Polished<F::Score>, f64) {
    let dim = bounds.dim();
    let dirs = directions(dim);
    let m = dirs.len();
    let mut z = bounds.normalize(x);
    let mut best = start;
    let mut step = first;
    let mut spent = 0;
    let mut rows = vec![0.0; m * dim];
    let mut scores = vec![F::Score::WORST; m];
    'rounds: while spent + m <= budget && step >= last {
        for (row, d) in rows.chunks_exact_mut(dim).zip(&dirs) {
            for k in 0..dim {
                row[k] = (z[k] + step * d[k]).clamp(0.0, 1.0);
            }
        }
        evaluate_rows(bounds, &rows, dim, f, &mut scores);
        spent += m;
        let mut pick: Option<(F::Score, Vec<f64>)> = None;
        for (j, sc) in scores.iter().enumerate() {
            if sc.better_than(pick.as_ref().map_or(&best, |p| &p.0)) {
                pick = Some((*sc, rows[j * dim..(j + 1) * dim].to_vec()));
            }
        }
        // Restorations of the axis moves (the first 2·dim directions) that lose feasibility.
        let mut brackets = Vec::new();
        for a in 0..2 * dim {
            if scores[a].violation() <= best.violation() {
                continue;
            }
            let y = &rows[a * dim..(a + 1) * dim];
            for j in (0..dim).filter(|&j| j != a / 2) {
                for sign in [1.0, -1.0] {
                    let far = (y[j] + sign * REACH * step).clamp(0.0, 1.0);
                    if far != y[j] {
                        brackets.push(Bracket {
                            y: y.to_vec(),
                            axis: j,
                            bad: y[j],
                            good: far,
                            score: F::Score::WORST,
                        });
                    }
                }
            }
        }
        // The far ends; only those back on the feasible side (no worse by violation
        // than the current point) bracket the constraint. One still on the infeasible
        // side looks twice as far (its far end becomes its bad end), `doublings` times.
        let mut open: Vec<usize> = (0..brackets.len()).collect();
        for round in 0..=doublings {
            if open.is_empty() {
                break;
            }
            if spent + open.len() > budget {
                break 'rounds;
            }
            let ends = score_indexed(f, bounds, dim, &brackets, &open);
            spent += open.len();
            let mut next = Vec::new();
            for (&i, e) in open.iter().zip(ends) {
                let b = &mut brackets[i];
                b.score = e;
                if e.violation() > best.violation() && round < doublings {
                    let sign = (b.good - b.y[b.axis]).signum();
                    let far = (b.good + sign * (b.good - b.y[b.axis]).abs()).clamp(0.0, 1.0);
                    if far != b.good {
                        (b.bad, b.good) = (b.good, far);
                        next.push(i);
                    }
                }
            }
            open = next;
        }
        brackets.retain(|b| b.score.violation() <= best.violation());
        for _ in 0..SECTIONS {
            let cost = brackets.len() * POINTS;
            if brackets.is_empty() || spent + cost > budget {
                break;
            }
            let at = |b: &Bracket<F::Score>, k: usize| {
                b.bad + (b.good - b.bad) * (k + 1) as f64 / (POINTS + 1) as f64
            };
            let scores = score_points(f, bounds, dim, &brackets, POINTS, at);
            spent += cost;
            for (b, e) in brackets.iter_mut().zip(scores.chunks_exact(POINTS)) {
                // The first point back on the feasible side, counted from the bad end.
                let k = e.iter().position(|e| e.violation() <= best.violation());
                match k {
                    Some(k) => {
                        let bad = if k == 0 { b.bad } else { at(b, k - 1) };
                        (b.good, b.score) = (at(b, k), e[k]);
                        b.bad = bad;
                    }
                    None => b.bad = at(b, POINTS - 1),
                }
            }
        }
        for b in &brackets {
            if b.score.better_than(pick.as_ref().map_or(&best, |p| &p.0)) {
                let mut p = b.y.clone();
                p[b.axis] = b.good;
                pick = Some((b.score, p));
            }
        }
        match pick {
            Some((score, p)) => {
                best = score;
                z = p;
                step = (2.0 * step).min(MAX_STEP);
            }
            None => step *= 0.5,
        }
    }
    let mut out = vec![0.0; dim];
    bounds.denormalize(&z, &mut out);
    if spent == 0 || !best.better_than(&start) {
        // Nothing better: the start, exactly as given.
        out.copy_from_slice(x);
        best = start;
    }
    (
        Polished {
            best,
            x: out,
            evaluations: spent,
        },
        step,
    )
}

/// A restoration in progress: the point `y` with coordinate `axis` between `bad` (worse
/// by violation than the current point) and `good` (no worse; scored `score`).
struct Bracket<S> {
    y: Vec<f64>,
    axis: usize,
    bad: f64,
    good: f64,
    score: S,
}

/// Scores, in parallel, `points` points of each bracket: its `y` with coordinate `axis`
/// set to `at(bracket, k)`, `k < points` (bracket order, then `k`).
fn score_points<F: BatchObjective + ?Sized>(
    f: &F,
    bounds: &Bounds,
    dim: usize,
    brackets: &[Bracket<F::Score>],
    points: usize,
    at: impl Fn(&Bracket<F::Score>, usize) -> f64,
) -> Vec<F::Score> {
    let mut rows = Vec::with_capacity(brackets.len() * points * dim);
    for b in brackets {
        for k in 0..points {
            rows.extend_from_slice(&b.y);
            let i = rows.len() - dim + b.axis;
            rows[i] = at(b, k);
        }
    }
    let mut out = vec![F::Score::WORST; brackets.len() * points];
    evaluate_rows(bounds, &rows, dim, f, &mut out);
    out
}

/// Scores, in parallel, the far end (`good`) of the brackets `which` (in that order).
fn score_indexed<F: BatchObjective + ?Sized>(
    f: &F,
    bounds: &Bounds,
    dim: usize,
    brackets: &[Bracket<F::Score>],
    which: &[usize],
) -> Vec<F::Score> {
    let mut rows = Vec::with_capacity(which.len() * dim);
    for &i in which {
        let b = &brackets[i];
        rows.extend_from_slice(&b.y);
        let k = rows.len() - dim + b.axis;
        rows[k] = b.good;
    }
    let mut out = vec![F::Score::WORST; which.len()];
    evaluate_rows(bounds, &rows, dim, f, &mut out);
    out
}

/// The pattern's unit directions: ± each axis first, then, in each plane of two axes,
/// `ANGLES` directions evenly around the circle less the axes already in.
fn directions(dim: usize) -> Vec<Vec<f64>> {
    let mut dirs: Vec<Vec<f64>> = Vec::new();
    for i in 0..dim {
        for sign in [1.0, -1.0] {
            let mut d = vec![0.0; dim];
            d[i] = sign;
            dirs.push(d);
        }
    }
    for i in 0..dim {
        for j in i + 1..dim {
            for a in (0..ANGLES).filter(|a| a % (ANGLES / 4) != 0) {
                let phi = std::f64::consts::TAU * a as f64 / ANGLES as f64;
                let mut d = vec![0.0; dim];
                (d[i], d[j]) = (phi.cos(), phi.sin());
                dirs.push(d);
            }
        }
    }
    dirs
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pso::Score;

    #[test]
    fn polish_walks_a_narrow_ridge_to_its_vertex() {
        // J₃'s geometry near its optimum (docs/model.md §10): feasible where
        // y ≥ 1 − 0.95 x and x ≥ 0.2; the cost falls toward the infeasible side, within
        // 2.5° of the ridge's normal, so only directions within 2.5° of the ridge
        // descend. The optimum is the vertex (0.2, 0.81).
        let f = |p: &[f64]| Score {
            cost: 1.7 * p[0] + 1.64 * p[1],
            violation: (1.0 - 0.95 * p[0] - p[1]).max(0.0) + (0.2 - p[0]).max(0.0),
        };
        let bounds = Bounds::new(vec![0.0, 0.0], vec![1.0, 1.0]).unwrap();
        let start = [0.6, 1.0 - 0.95 * 0.6 + 1e-3];
        let p = polish(&f, &bounds, &start, f(&start), 20_000);
        assert!(p.best.is_feasible());
        assert!(
            (p.x[0] - 0.2).abs() < 1e-5 && (p.x[1] - 0.81).abs() < 1e-5,
            "{:?}",
            p
        );
        assert!(p.evaluations <= 20_000);
        // No budget: the start, as given.
        let q = polish(&f, &bounds, &start, f(&start), 0);
        assert_eq!((q.x, q.evaluations), (start.to_vec(), 0));
    }

    #[test]
    fn restorations_that_reach_farther_follow_a_shallow_constraint() {
        // Strategy 1's geometry at the representative's sample (docs/model.md §11):
        // feasible where 3.2 x + y ≥ 2.22, the cost falling steeply with x and rising
        // slowly with y, so the descent runs along the constraint toward the vertex with
        // y's upper bound, (0.38125, 1). Stepping −x leaves the feasible side and takes
        // 3.2 steps of +y to come back: beyond the plain polish's 2 steps, and no
        // diagonal of the pattern lies within the feasible descent cone (72°–89° from
        // −x), so it stalls at the start.
        let f = |p: &[f64]| Score {
            cost: p[0] + 0.014 * p[1],
            violation: (2.22 - 3.2 * p[0] - p[1]).max(0.0),
        };
        let bounds = Bounds::new(vec![0.0, 0.0], vec![1.0, 1.0]).unwrap();
        let start = [0.6, 2.22 - 3.2 * 0.6 + 1e-9];
        let vertex = [(2.22 - 1.0) / 3.2, 1.0];
        let plain = polish(&f, &bounds, &start, f(&start), 20_000);
        assert!((plain.x[0] - vertex[0]).abs() > 0.1, "{plain:?}");
        for doublings in [1, 2, 3] {
            let (p, _) = polish_reaching(
                &f,
                &bounds,
                &start,
                f(&start),
                20_000,
                FIRST_STEP,
                LAST_STEP,
                doublings,
            );
            assert!(p.best.is_feasible());
            assert!(
                (p.x[0] - vertex[0]).abs() < 1e-5 && (p.x[1] - vertex[1]).abs() < 1e-5,
                "{doublings} doublings: {p:?}"
            );
            assert!(p.evaluations <= 20_000);
        }
        // No doublings: the plain polish, bit for bit.
        let (q, _) = polish_reaching(&f, &bounds, &start, f(&start), 20_000, FIRST_STEP, LAST_STEP, 0);
        assert_eq!(q, plain);
    }
}
