//! Criterion benchmarks of `robowalk-core` on the bundled subject01 walk (151 samples,
//! 60 Hz, the default model with ideal knees) — see `benches/README.md`.
//!
//! The model and the gait are the core's fixture `robowalk_core::test_models::subject01`
//! (constants generated once from Python with the snippet in `benches/README.md`; the
//! `fixtures` feature, which the core's dev-dependency on itself enables), so the bench
//! needs no file and no Python. After the benchmarks, a summary prints the derived figures the targets
//! are stated in (ns per particle-sample, thread speed-up, HMIL per evaluation vs
//! strategy 2), read back from this run's criterion estimates.
//!
//! Run: `cargo bench` from the repository root (or `cargo bench -- cost/` for a group).

use std::hint::black_box;
use std::path::PathBuf;
use std::sync::{Mutex, OnceLock};
use std::time::{Duration, SystemTime};

use criterion::{BatchSize, BenchmarkId, Criterion, SamplingMode, Throughput};
use robowalk_core::augmented::{
    device_sample, slow_response, AugmentedSettings, DeviceSample, Phase, Precompute,
};
use robowalk_core::cost::{evaluate, CostSpec, Objective};
use robowalk_core::cost_batch::evaluate_many;
use robowalk_core::human::batch::{inverse_dynamics, States};
use robowalk_core::human::crba::mass_matrix;
use robowalk_core::human::newton_euler::newton_euler;
use robowalk_core::human::rnea::rnea;
use robowalk_core::human::{Data, HumanModel};
use robowalk_core::pso::{Bounds, PsoSettings, Score, Swarm};
use robowalk_core::robot::{Design, LegGeometry};
use robowalk_core::simd::LANES;
use robowalk_core::strategy::{objective, run, window_samples, Strategy};
use robowalk_core::test_models::Trial;

// ---------------------------------------------------------------------------------------
// The benchmark setting: model, trial, precompute, window, design, bounds.

/// The paper's PSO size (500 particles, 100 iterations, seed 0: `robowalk.optimize`'s defaults).
const PARTICLES: usize = 500;
/// Strategy 1's iterations per window sample (the paper's / library default).
const ITERS_PER_SAMPLE: usize = 20;
/// The sample used by the single-state human benches (mid left single support).
const STATE: usize = 20;

struct Setting {
    model: HumanModel,
    q: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
    pre: Precompute,
    /// Indices of the left-SSP samples (the paper's window).
    window: Vec<usize>,
    design: Design,
    /// Evaluation counts of the strategy runs (bench name, count), for the summary.
    evaluations: Mutex<Vec<(&'static str, usize)>>,
    /// The HMIL optimum on the global pool (the thread-count determinism check).
    hmil_x: OnceLock<Vec<f64>>,
}

impl Setting {
    fn new() -> Setting {
        let Trial {
            model,
            q,
            qd,
            qdd,
            phase,
            attach,
        } = Trial::subject01();
        let states = States::new(&model, &q, &qd, &qdd).expect("fixture states");
        let pre = Precompute::new(&model, &states, &phase, attach, AugmentedSettings::default())
            .expect("precompute");
        let window = (0..phase.len()).filter(|&k| phase[k] == Phase::SspL).collect();
        Setting {
            model,
            q,
            qd,
            qdd,
            pre,
            window,
            design: Design::intuitive(),
            evaluations: Mutex::new(Vec::new()),
            hmil_x: OnceLock::new(),
        }
    }

    fn states(&self) -> States<'_> {
        States::new(&self.model, &self.q, &self.qd, &self.qdd).expect("fixture states")
    }

    fn state(&self, k: usize) -> [&[f64]; 3] {
        let dof = self.model.dof();
        let r = k * dof..(k + 1) * dof;
        [&self.q[r.clone()], &self.qd[r.clone()], &self.qdd[r]]
    }

    fn bounds() -> Bounds {
        Bounds::new(
            vec![0.25, 0.25, 0.15, 10f64.to_radians()],
            vec![0.65, 0.75, 0.55, 50f64.to_radians()],
        )
        .expect("default bounds")
    }

    fn settings() -> PsoSettings {
        PsoSettings {
            particles: PARTICLES,
            ..PsoSettings::default()
        }
    }

    fn run(&self, strategy: Strategy) -> robowalk_core::strategy::StrategyResult {
        run(
            &self.pre,
            &self.window,
            strategy,
            CostSpec::new(strategy.objective()),
            Setting::bounds(),
            Setting::settings(),
            &mut |_| true,
        )
        .expect("strategy runs")
    }
}

/// J₃ of `design` over the window by the slow path: the device per sample, then the full
/// RNEA and contact solve with the robot's loads (`augmented::slow_response`).
fn j3_slow(s: &Setting, states: &States<'_>, data: &mut Data, design: &Design) -> f64 {
    let pre = &s.pre;
    let geom = LegGeometry::new(design, &pre.settings.device);
    let knee_rows = pre
        .attach
        .knees
        .map(|c| pre.layout.torque(c).expect("knees are actuated"));
    let mut cost = 0.0;
    for &k in &s.window {
        let ctx = &pre.samples[k];
        let out = device_sample(ctx, &geom, design, &pre.attach, pre.gravity, pre.support_target());
        let DeviceSample::Reached { legs, loads } = out else {
            continue;
        };
        let y = slow_response(&s.model, data, states, pre, ctx, &loads).expect("slow path");
        let (tl, tr) = (legs[0].forces.tm, legs[1].forces.tm);
        cost += y[knee_rows[0]].powi(2) + y[knee_rows[1]].powi(2) + tl * tl + tr * tr;
    }
    cost
}

// ---------------------------------------------------------------------------------------
// Benchmarks.

fn human(c: &mut Criterion, s: &Setting) {
    let mut g = c.benchmark_group("human");
    g.warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    let m = &s.model;
    let [q, qd, qdd] = s.state(STATE);
    let mut data = Data::new(m);
    g.bench_function("rnea", |b| {
        b.iter(|| {
            rnea(m, &mut data, black_box(q), black_box(qd), black_box(qdd), None);
            black_box(data.tau[0])
        })
    });
    g.bench_function("newton_euler", |b| {
        b.iter(|| {
            newton_euler(m, &mut data, black_box(q), black_box(qd), black_box(qdd), None).expect("solves")
        })
    });
    g.bench_function("crba", |b| b.iter(|| mass_matrix(m, &mut data, black_box(q))));
    let states = s.states();
    g.throughput(Throughput::Elements(states.n as u64));
    g.bench_function("inverse_dynamics_trial", |b| {
        b.iter(|| inverse_dynamics(m, black_box(&states), None, false))
    });
    g.finish();
}

/// The 3D model (docs/model.md §16): RNEA and CRBA on gait2392 (23 coordinates, 27
/// nodes) and Rajagopal 2016 (39 coordinates, 51 nodes) at one random state.
fn tree3d(c: &mut Criterion) {
    use robowalk_core::test_models::trees;
    use robowalk_core::tree::{crba, rnea as tree_rnea, TreeData, TreeModel};
    let mut g = c.benchmark_group("tree3d");
    g.warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    for (name, spec) in [
        ("gait2392", trees::gait2392()),
        ("rajagopal2016", trees::rajagopal2016()),
    ] {
        let m = TreeModel::new(&spec).expect("valid fixture");
        let n = m.dof();
        let state = tree_state(n);
        let (q, rest) = state.split_at(n);
        let (qd, qdd) = rest.split_at(n);
        let mut data = TreeData::new(&m);
        g.bench_function(BenchmarkId::new("rnea", name), |b| {
            b.iter(|| {
                tree_rnea(&m, &mut data, black_box(q), black_box(qd), black_box(qdd), None);
                black_box(data.tau[0])
            })
        });
        let mut mm = vec![0.0; n * n];
        g.bench_function(BenchmarkId::new("crba", name), |b| {
            b.iter(|| crba::mass_matrix(&m, &mut data, black_box(q), &mut mm))
        });
    }
    g.finish();
}

/// Runs `call` 100 000 times in 50 blocks and prints the fastest block's time per call.
fn min_time_per_call(what: &str, mut call: impl FnMut()) {
    let mut best = f64::INFINITY;
    for _ in 0..50 {
        let start = std::time::Instant::now();
        for _ in 0..2000 {
            call();
        }
        best = best.min(start.elapsed().as_secs_f64() / 2000.0);
    }
    eprintln!(
        "{what}: {:.1} ns per call (fastest of 50 blocks of 2000)",
        best * 1e9
    );
}

/// The `tree3d` benches' state of an `n`-coordinate model: `(q, q̇, q̈)` spread over
/// [−1, 1).
fn tree_state(n: usize) -> Vec<f64> {
    (0..3 * n)
        .map(|i| ((i * 7919) % 200) as f64 / 100.0 - 1.0)
        .collect()
}

fn cost(c: &mut Criterion, s: &Setting) {
    let samples = window_samples(&s.pre, &s.window).expect("window");
    let (j3, j2) = (
        CostSpec::new(Objective::HumanInTheLoop),
        CostSpec::new(Objective::ForceAndTorque),
    );
    let states = s.states();
    let mut data = Data::new(&s.model);
    // The two paths must agree before either is timed (docs/model.md §8: 1e-9 relative).
    let fast = evaluate(&s.pre, &samples, &s.design, &j3);
    let slow = j3_slow(s, &states, &mut data, &s.design);
    assert!(
        (fast.cost - slow).abs() <= 1e-9 * slow.abs(),
        "J3 fast {} vs slow {slow}",
        fast.cost
    );
    println!(
        "cost: intuitive design over {} left-SSP samples: J3 = {:.6e} (fast) / {slow:.6e} (slow), violation {}",
        samples.len(),
        fast.cost,
        fast.violation
    );

    let mut g = c.benchmark_group("cost");
    g.warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
        .throughput(Throughput::Elements(samples.len() as u64));
    g.bench_function("j3_fast", |b| {
        b.iter(|| evaluate(&s.pre, &samples, black_box(&s.design), &j3))
    });
    g.bench_function("j2_fast", |b| {
        b.iter(|| evaluate(&s.pre, &samples, black_box(&s.design), &j2))
    });
    g.bench_function("j3_slow", |b| {
        b.iter(|| j3_slow(s, &states, &mut data, black_box(&s.design)))
    });
    g.finish();

    // The PSO's path: eight designs at once (cost_batch, SIMD), all reaching every sample.
    let designs = batch_designs(&s.design);
    let mut out = vec![evaluate(&s.pre, &samples, &s.design, &j3); LANES];
    let mut g = c.benchmark_group("cost");
    g.warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
        .throughput(Throughput::Elements((LANES * samples.len()) as u64));
    g.bench_function("j3_batch8", |b| {
        b.iter(|| evaluate_many(&s.pre, &samples, black_box(&designs), &j3, &mut out))
    });
    g.bench_function("j2_batch8", |b| {
        b.iter(|| evaluate_many(&s.pre, &samples, black_box(&designs), &j2, &mut out))
    });
    g.finish();
}

/// The `cost/j3_batch8` designs: eight variants of `design` (L + 5 mm steps), all
/// reaching every sample.
fn batch_designs(design: &Design) -> Vec<Design> {
    (0..LANES)
        .map(|i| Design {
            l: design.l + 0.005 * i as f64,
            ..*design
        })
        .collect()
}

fn pso(c: &mut Criterion, s: &Setting) {
    let samples = window_samples(&s.pre, &s.window).expect("window");
    let spec = CostSpec::new(Objective::HumanInTheLoop);
    let f = objective(&s.pre, &samples, &spec);
    let mut swarm = Swarm::new(Setting::bounds(), Setting::settings()).expect("swarm");
    swarm.evaluate(&f);
    let mut g = c.benchmark_group("pso");
    g.sample_size(30)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3))
        .throughput(Throughput::Elements((PARTICLES * samples.len()) as u64));
    g.bench_function("iteration_500", |b| {
        b.iter_batched_ref(|| swarm.clone(), |sw| sw.step(&f), BatchSize::LargeInput)
    });
    // The swarm's own work (moves with their random numbers, the design vectors,
    // personal and swarm bests, the guides) with an objective that costs next to
    // nothing: what a run spends beside J₃. On one thread (CPU time, no waiting for a
    // second one), UPDATE_STEPS iterations per call on one swarm flying on; the summary
    // compares it with `threads/hmil_paper/1`.
    let free = |x: &[f64]| Score {
        cost: x[0] + x[1] + x[2] + x[3],
        violation: 0.0,
    };
    let mut bare = Swarm::new(Setting::bounds(), Setting::settings()).expect("swarm");
    bare.evaluate(&free);
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("thread pool");
    g.bench_function(format!("update_500x{UPDATE_STEPS}"), |b| {
        b.iter(|| {
            one.install(|| {
                for _ in 0..UPDATE_STEPS {
                    bare.step(&free);
                }
            })
        })
    });
    g.finish();
}

/// Iterations per timed call of `pso/update_500x…`.
const UPDATE_STEPS: usize = 10;

fn strategies(c: &mut Criterion, s: &Setting) {
    let cases = [
        ("hmil_paper", Strategy::Hmil),
        ("whole_gait_paper", Strategy::WholeGait),
        (
            "per_sample_paper",
            Strategy::PerSample {
                iterations_per_sample: ITERS_PER_SAMPLE,
            },
        ),
    ];
    let mut g = c.benchmark_group("strategy");
    g.sample_size(10)
        .sampling_mode(SamplingMode::Flat)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(4));
    for (name, strategy) in cases {
        let mut first = true;
        g.bench_function(name, |b| {
            if first {
                // One untimed run (only when this bench is selected): what it found.
                first = false;
                let out = s.run(strategy);
                println!(
                    "strategy/{name}: x = [L {:.4}, r {:.4}, R {:.4}, θopt {:.2}°], cost {:.6e}, \
                     violation {}, {} evaluations",
                    out.x[0],
                    out.x[1],
                    out.x[2],
                    out.x[3].to_degrees(),
                    out.best.cost,
                    out.best.violation,
                    out.evaluations
                );
                s.evaluations
                    .lock()
                    .expect("no panic holds the lock")
                    .push((name, out.evaluations));
            }
            b.iter(|| s.run(black_box(strategy)))
        });
    }
    g.finish();
}

fn threads(c: &mut Criterion, s: &Setting) {
    let mut g = c.benchmark_group("threads");
    g.sample_size(10)
        .sampling_mode(SamplingMode::Flat)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(6));
    for n in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .expect("thread pool");
        let mut first = true;
        g.bench_with_input(BenchmarkId::new("hmil_paper", n), &pool, |b, pool| {
            if first {
                // Deterministic PSO (docs/model.md §10): the same result bit for bit on any
                // thread count — checked against a run on the global pool.
                first = false;
                let reference = s.hmil_x.get_or_init(|| s.run(Strategy::Hmil).x);
                let out = pool.install(|| s.run(Strategy::Hmil));
                assert_eq!(&out.x, reference, "{n} threads changed the HMIL result");
            }
            b.iter(|| pool.install(|| s.run(Strategy::Hmil)))
        });
    }
    // Control: the machine's own two-core throughput on this work, without rayon — J₃ of
    // 2000 fixed designs on one thread, and split in halves over two plain OS threads that
    // share nothing but read-only data. If this ratio is far below 2, so is every parallel
    // speed-up measured here (a shared or overcommitted host), whatever the code does.
    let samples = window_samples(&s.pre, &s.window).expect("window");
    let spec = CostSpec::new(Objective::HumanInTheLoop);
    let designs: Vec<Design> = (0..2000)
        .map(|i| {
            let f = |k: usize| ((i * 7919 + k * 104_729) % 1000) as f64 / 1000.0;
            Design::new(
                0.25 + 0.4 * f(1),
                0.25 + 0.5 * f(2),
                0.15 + 0.4 * f(3),
                (10.0 + 40.0 * f(4)).to_radians(),
            )
        })
        .collect();
    let work = |ds: &[Design]| -> f64 {
        ds.iter()
            .map(|d| evaluate(&s.pre, &samples, d, &spec).violation)
            .sum()
    };
    g.sample_size(20).measurement_time(Duration::from_secs(2));
    g.bench_function(BenchmarkId::new("control_os_threads", 1), |b| {
        b.iter(|| work(black_box(&designs)))
    });
    g.bench_function(BenchmarkId::new("control_os_threads", 2), |b| {
        b.iter(|| {
            let (x, y) = black_box(&designs).split_at(designs.len() / 2);
            std::thread::scope(|sc| {
                let h = sc.spawn(|| work(x));
                work(y) + h.join().expect("worker")
            })
        })
    });
    g.finish();
}

// ---------------------------------------------------------------------------------------
// Summary: the targets' units, from this run's criterion estimates.

fn criterion_home() -> Option<PathBuf> {
    if let Some(home) = std::env::var_os("CRITERION_HOME") {
        return Some(PathBuf::from(home));
    }
    if let Some(target) = std::env::var_os("CARGO_TARGET_DIR") {
        return Some(PathBuf::from(target).join("criterion"));
    }
    // target/<profile>/deps/core-<hash>
    let exe = std::env::current_exe().ok()?;
    Some(exe.parent()?.parent()?.parent()?.join("criterion"))
}

/// The time per iteration (ns) of benchmark `id`, if it was measured by this process (its
/// estimates file is newer than `since`): the slope estimate when criterion fitted one (linear
/// sampling), else the mean (flat sampling) — the same figure criterion prints as `time`.
fn time_ns(id: &str, since: SystemTime) -> Option<f64> {
    let path = criterion_home()?.join(id).join("new").join("estimates.json");
    let modified = std::fs::metadata(&path).ok()?.modified().ok()?;
    if modified < since {
        return None;
    }
    let text = std::fs::read_to_string(path).ok()?;
    let point_estimate = |key: &str| -> Option<f64> {
        let rest = &text[text.find(&format!("\"{key}\":{{"))?..];
        let value = &rest[rest.find("\"point_estimate\":")? + "\"point_estimate\":".len()..];
        value[..value.find([',', '}'])?].trim().parse().ok()
    };
    point_estimate("slope").or_else(|| point_estimate("mean"))
}

fn summary(s: &Setting, since: SystemTime) {
    let n = s.window.len() as f64;
    let get = |id: &str| time_ns(id, since);
    let met = |ok: bool| if ok { "met" } else { "NOT met" };
    let mut lines = Vec::new();
    let mut line = |text: String| lines.push(text);
    for (id, what) in [
        ("cost/j3_fast", "J3 fast"),
        ("cost/j2_fast", "J2 fast"),
        ("cost/j3_slow", "J3 slow"),
    ] {
        if let Some(t) = get(id) {
            line(format!(
                "{what:<8} {:>10.1} ns per particle-sample (one evaluation {:.3} µs / {n} samples)",
                t / n,
                t / 1e3
            ));
        }
    }
    for (id, what) in [("cost/j3_batch8", "J3 batch"), ("cost/j2_batch8", "J2 batch")] {
        if let Some(t) = get(id) {
            line(format!(
                "{what:<8} {:>10.1} ns per particle-sample (8 designs at once, {:.3} µs)",
                t / (LANES as f64 * n),
                t / 1e3
            ));
        }
    }
    if let (Some(fast), Some(slow)) = (get("cost/j3_fast"), get("cost/j3_slow")) {
        line(format!("J3 slow path / fast path: {:.0}×", slow / fast));
    }
    if let Some(t) = get("pso/iteration_500") {
        line(format!(
            "PSO iteration (500 particles, J3): {:.3} ms, {:.1} ns per particle-sample (all threads)",
            t / 1e6,
            t / (PARTICLES as f64 * n)
        ));
    }
    let update = get(&format!("pso/update_500x{UPDATE_STEPS}")).map(|t| t / UPDATE_STEPS as f64);
    if let Some(u) = update {
        line(format!(
            "PSO swarm update alone (500 particles, free objective, one thread): {:.1} µs per \
             iteration",
            u / 1e3
        ));
    }
    if let (Some(u), Some(h)) = (update, get("threads/hmil_paper/1")) {
        let share = u * (Setting::settings().iterations + 1) as f64 / h;
        line(format!(
            "swarm update in an HMIL run on one thread: {:.1} % (target < 5 %: {})",
            100.0 * share,
            met(share < 0.05)
        ));
    }
    for id in [
        "strategy/hmil_paper",
        "strategy/whole_gait_paper",
        "strategy/per_sample_paper",
    ] {
        if let Some(t) = get(id) {
            line(format!("{id:<26} {:>9.1} ms", t / 1e6));
        }
    }
    let evaluations = |name: &str| {
        s.evaluations
            .lock()
            .expect("no panic holds the lock")
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, e)| *e as f64)
    };
    for name in ["hmil_paper", "whole_gait_paper", "per_sample_paper"] {
        if let (Some(t), Some(e)) = (get(&format!("strategy/{name}")), evaluations(name)) {
            line(format!(
                "{name:<17} {:>7.3} µs per evaluation ({e} evaluations)",
                t / e / 1e3
            ));
        }
    }
    let per_eval = |name: &str| Some(get(&format!("strategy/{name}"))? / evaluations(name)?);
    if let (Some(h), Some(w)) = (per_eval("hmil_paper"), per_eval("whole_gait_paper")) {
        line(format!(
            "HMIL / whole gait per evaluation: {:.2}× (target ≤ 1.2×: {})",
            h / w,
            met(h / w <= 1.2)
        ));
    }
    if let Some(h) = get("strategy/hmil_paper") {
        line(format!(
            "HMIL at paper size: {:.3} s (target ≤ 0.1 s: {})",
            h / 1e9,
            met(h <= 1e8)
        ));
    }
    if let (Some(t1), Some(t2)) = (get("threads/hmil_paper/1"), get("threads/hmil_paper/2")) {
        line(format!(
            "HMIL threads: 1 → {:.1} ms, 2 → {:.1} ms, speed-up {:.2}× (target ≥ 1.8×: {})",
            t1 / 1e6,
            t2 / 1e6,
            t1 / t2,
            met(t1 / t2 >= 1.8)
        ));
        line(format!(
            "HMIL on 2 threads ≤ 25 ms: {}; 1 → 2 threads ≥ 1.9×: {}",
            met(t2 <= 25e6),
            met(t1 / t2 >= 1.9)
        ));
    }
    if let (Some(t1), Some(t2)) = (
        get("threads/control_os_threads/1"),
        get("threads/control_os_threads/2"),
    ) {
        line(format!(
            "control, J3 of 2000 designs on 2 plain OS threads (no rayon): speed-up {:.2}× \
             (what this machine gave two independent threads during the run)",
            t1 / t2
        ));
    }
    if let Some(t) = get("cost/j3_batch8") {
        line(format!(
            "J3 fast path (as the PSO runs it, 8 designs at once) ≤ 30 ns per particle-sample on one thread: {}",
            met(t / (LANES as f64 * n) <= 30.0)
        ));
        line(format!(
            "J3 fast path ≤ 12 ns per particle-sample on one thread: {}",
            met(t / (LANES as f64 * n) <= 12.0)
        ));
    }
    if !lines.is_empty() {
        println!("\nSummary (this run's estimates, as criterion prints them):");
        for l in lines {
            println!("  {l}");
        }
    }
}

// ---------------------------------------------------------------------------------------
// Fixed workloads for `valgrind --tool=callgrind` and the bit-identity check (no criterion).

/// HMIL on a one-thread and a two-thread pool in 12 alternate blocks of ten runs: each
/// block's fastest run, and over the blocks the fastest and the median of each pool
/// and the median of the blocks' ratios.
fn thread_ratio(s: &Setting) {
    let pool = |n| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .expect("pool")
    };
    let fastest_of_ten = |p: &rayon::ThreadPool| {
        (0..10)
            .map(|_| {
                let t0 = std::time::Instant::now();
                p.install(|| black_box(s.run(Strategy::Hmil)));
                t0.elapsed().as_secs_f64() * 1e3
            })
            .fold(f64::INFINITY, f64::min)
    };
    let (one, two) = (pool(1), pool(2));
    let blocks: Vec<(f64, f64)> = (0..12)
        .map(|_| (fastest_of_ten(&one), fastest_of_ten(&two)))
        .collect();
    let sorted = |f: &dyn Fn(&(f64, f64)) -> f64| {
        let mut v: Vec<f64> = blocks.iter().map(f).collect();
        v.sort_by(f64::total_cmp);
        v
    };
    let (t1, t2, r) = (sorted(&|b| b.0), sorted(&|b| b.1), sorted(&|b| b.0 / b.1));
    println!(
        "HMIL 1 thread: fastest {:.2} ms, median {:.2}; 2 threads: fastest {:.2}, median {:.2}; \
         1 -> 2 threads: {:.3}x fastest / fastest, {:.3}x median ratio",
        t1[0],
        t1[6],
        t2[0],
        t2[6],
        t1[0] / t2[0],
        r[6]
    );
}

/// `ROBOWALK_BENCH_FIXED=<what>`: runs one fixed workload and exits (instruction counts
/// under callgrind are repeatable on a loaded host, wall-clock times are not):
/// * `j3_batch8`: 1000 × `evaluate_many` of the `cost/j3_batch8` designs;
/// * `j3_fast`: 1000 × `cost::evaluate` of the intuitive design;
/// * `rnea`: 100 000 × `rnea` at the `human/rnea` state, printing the fastest of its
///   50 blocks of 2000 calls per call (a loaded host slows some blocks, rarely all);
/// * `rnea3d`: the same for the 3D `rnea` on gait2392 at the `tree3d/rnea` state;
/// * `hmil`: one HMIL run at the paper's size (the strategy's own instructions);
/// * `ratio`: [`thread_ratio`], HMIL on one and two threads in alternate blocks (a slow
///   spell of a shared host slows both alike);
/// * `bits`: prints an FNV hash of the bits of `cost::evaluate` and `evaluate_many` on
///   4000 random designs (both objectives, whole walk and window) and of the three
///   strategies' optima, to compare before and after a change.
fn fixed(s: &Setting, what: &str) {
    let samples = window_samples(&s.pre, &s.window).expect("window");
    let j3 = CostSpec::new(Objective::HumanInTheLoop);
    match what {
        "j3_batch8" => {
            let designs = batch_designs(&s.design);
            let mut out = vec![evaluate(&s.pre, &samples, &s.design, &j3); LANES];
            for _ in 0..1000 {
                evaluate_many(&s.pre, &samples, black_box(&designs), &j3, &mut out);
            }
            black_box(&out);
        }
        "j3_fast" => {
            for _ in 0..1000 {
                black_box(evaluate(&s.pre, &samples, black_box(&s.design), &j3));
            }
        }
        "rnea" => {
            let m = &s.model;
            let [q, qd, qdd] = s.state(STATE);
            let mut data = Data::new(m);
            min_time_per_call("rnea", || {
                rnea(m, &mut data, black_box(q), black_box(qd), black_box(qdd), None);
                black_box(data.tau[0]);
            });
        }
        "rnea3d" => {
            use robowalk_core::test_models::trees;
            use robowalk_core::tree::{rnea as tree_rnea, TreeData, TreeModel};
            let m = TreeModel::new(&trees::gait2392()).expect("valid fixture");
            let state = tree_state(m.dof());
            let (q, rest) = state.split_at(m.dof());
            let (qd, qdd) = rest.split_at(m.dof());
            let mut data = TreeData::new(&m);
            min_time_per_call("rnea3d", || {
                tree_rnea(&m, &mut data, black_box(q), black_box(qd), black_box(qdd), None);
                black_box(data.tau[0]);
            });
        }
        "hmil" => {
            black_box(s.run(Strategy::Hmil));
        }
        "ratio" => thread_ratio(s),
        "bits" => {
            let mut h: u64 = 0xcbf2_9ce4_8422_2325;
            let mut eat = |v: f64| {
                for b in v.to_bits().to_le_bytes() {
                    h = (h ^ b as u64).wrapping_mul(0x100_0000_01b3);
                }
            };
            let mut state: u64 = 0x9e37_79b9_7f4a_7c15;
            let mut rnd = || {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                (state >> 11) as f64 / (1u64 << 53) as f64
            };
            let designs: Vec<Design> = (0..4000)
                .map(|_| {
                    Design::new(
                        0.2 + 0.5 * rnd(),
                        0.2 + 0.6 * rnd(),
                        0.1 + 0.5 * rnd(),
                        (5.0 + 50.0 * rnd()).to_radians(),
                    )
                })
                .collect();
            for objective in [Objective::HumanInTheLoop, Objective::ForceAndTorque] {
                let mut spec = CostSpec::new(objective);
                spec.weights.fx = 0.3;
                for window in [&s.pre.samples[..], &samples[..]] {
                    let mut out = vec![evaluate(&s.pre, window, &s.design, &spec); designs.len()];
                    evaluate_many(&s.pre, window, &designs, &spec, &mut out);
                    for (d, b) in designs.iter().zip(&out) {
                        let e = evaluate(&s.pre, window, d, &spec);
                        assert_eq!(
                            (e.cost.to_bits(), e.violation.to_bits()),
                            (b.cost.to_bits(), b.violation.to_bits()),
                            "scalar and batch differ"
                        );
                        for v in [e.cost, e.violation, e.terms.knee2, e.terms.fx2, e.terms.tm_left2] {
                            eat(v);
                        }
                    }
                }
            }
            println!("cost bits: {h:016x}");
            for strategy in [
                Strategy::Hmil,
                Strategy::WholeGait,
                Strategy::PerSample {
                    iterations_per_sample: ITERS_PER_SAMPLE,
                },
            ] {
                let out = s.run(strategy);
                println!(
                    "{strategy:?}: x bits {:?}, cost {:e} ({:016x}), {} evaluations",
                    out.x
                        .iter()
                        .map(|v| format!("{:016x}", v.to_bits()))
                        .collect::<Vec<_>>(),
                    out.best.cost,
                    out.best.cost.to_bits(),
                    out.evaluations
                );
            }
        }
        other => panic!("ROBOWALK_BENCH_FIXED: unknown workload {other}"),
    }
}

fn main() {
    let since = SystemTime::now();
    let setting = Setting::new();
    if let Ok(what) = std::env::var("ROBOWALK_BENCH_FIXED") {
        fixed(&setting, &what);
        return;
    }
    let mut c = Criterion::default().configure_from_args();
    human(&mut c, &setting);
    tree3d(&mut c);
    cost(&mut c, &setting);
    pso(&mut c, &setting);
    strategies(&mut c, &setting);
    threads(&mut c, &setting);
    c.final_summary();
    summary(&setting, since);
}
