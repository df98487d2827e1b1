//! The ModelStructure dependencies declared in the variable tables are the models' real ones,
//! checked by perturbation on the models themselves: over random valid parameter sets, inputs
//! and states, changing one known changes an unknown only if the unknown declares it
//! (soundness), and every declared dependency is seen to change its unknown at least once
//! (exactness).
//!
//! * `<Outputs>` (communication points): each input is perturbed at a communication point
//!   reached after 0 to 5 steps (0: the first, before any step), with the pose sometimes
//!   repeated bit for bit from the last step (a held measurement);
//! * `<InitialUnknowns>` (Initialization Mode): each input and parameter is perturbed before
//!   the first step, the outputs and calculated parameters read as in Initialization Mode
//!   (parameters applied, outputs updated), the scenario at a random start time.
//!
//! Values are compared up to rounding ([`Value::same`]). After a first set of trials that
//! perturb every known, further trials perturb only the knowns whose declared dependencies were
//! not all seen yet (some show only in a rare regime: the yaw torque depends on `x.pid.kp` only
//! with PID-PID, the TDs started at the reference, the allocation on and the yaw share of the
//! rotors exhausted), up to [`MAX_TRIALS`].

use std::collections::{BTreeMap, BTreeSet};

use quadrotor_fmu::fmi::model::{Access, Causality, Dependencies, Model, Variable};
use quadrotor_fmu::fmi::test_models::{Echo, Integrator};
use quadrotor_fmu::models::{Controller, Plant, Scenario, Sensor};

/// SplitMix64: a small deterministic generator (no dependency for a test).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

impl Value {
    /// Equal, Reals up to rounding: within 1e-10 of the larger magnitude (floor 1). A
    /// dependency is functional: an output that changes only in its last bits (the
    /// allocation's `t + r_i` sums, rounded differently for another thrust) does not depend on
    /// what moved them, while a perturbation of 1 % or more moves a real dependency far more.
    fn same(self, other: Value) -> bool {
        match (self, other) {
            (Value::Real(a), Value::Real(b)) => {
                a.to_bits() == b.to_bits() || (a - b).abs() <= 1e-10 * a.abs().max(b.abs()).max(1.0)
            }
            (a, b) => a == b,
        }
    }
}

fn get<M>(v: &Variable<M>, m: &M) -> Value {
    match v.access {
        Access::Real { get, .. } => Value::Real(get(m)),
        Access::Integer { get, .. } => Value::Integer(get(m)),
        Access::Boolean { get, .. } => Value::Boolean(get(m)),
    }
}

fn set<M>(v: &Variable<M>, m: &mut M, x: Value) {
    match (&v.access, x) {
        (Access::Real { set: Some(s), .. }, Value::Real(x)) => s(m, x),
        (Access::Integer { set: Some(s), .. }, Value::Integer(x)) => s(m, x),
        (Access::Boolean { set: Some(s), .. }, Value::Boolean(x)) => s(m, x),
        _ => panic!("cannot set {} to {x:?}", v.name),
    }
}

fn by_name<M: Model>(name: &str) -> &'static Variable<M> {
    M::variables()
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("{}: no variable {name}", M::MODEL_IDENTIFIER))
}

/// The valid sliding-mode exponent sets (odd, 1 < p/q < 2, m/n >= p/q, n, q <= 9).
fn exponent_sets() -> Vec<[i32; 4]> {
    let odd = |hi: i32| (1..=hi).step_by(2);
    let mut out = Vec::new();
    for p in odd(17) {
        for q in odd(9) {
            let pq = f64::from(p) / f64::from(q);
            if !(pq > 1.0 && pq < 2.0) {
                continue;
            }
            for m in odd(17) {
                for n in odd(9) {
                    if f64::from(m) / f64::from(n) >= pq {
                        out.push([m, n, p, q]);
                    }
                }
            }
        }
    }
    out
}

/// A random value for input or parameter `v` (default `d`), by the rules of the shipped models.
fn draw<M>(v: &Variable<M>, d: Value, rng: &mut Rng) -> Value {
    let name = v.name;
    if name.starts_with("test.") {
        return d; // the test model's panic and NaN switches
    }
    match d {
        Value::Boolean(_) => Value::Boolean(rng.chance(0.5)),
        Value::Integer(d) => Value::Integer(match name {
            "controller" => 1 + rng.below(4) as i32,
            "eso_method" | "input_mode" | "mode" => 1 + rng.below(2) as i32,
            "scenario" => 1 + rng.below(6) as i32,
            _ => d, // exponents (drawn as sets), max_substeps
        }),
        Value::Real(d) => Value::Real(if v.causality == Causality::Input {
            // Small and large errors: limits and the allocation saturate on some, not all.
            rng.uniform(-1.0, 1.0) * 10f64.powf(rng.uniform(-2.0, 0.3))
        } else if name.starts_with("init.") {
            rng.uniform(-1.0, 1.0)
        } else if name == "omega_min" {
            rng.uniform(0.0, 700.0)
        } else if name == "motor_tau" {
            if rng.chance(0.5) {
                0.0
            } else {
                rng.uniform(0.005, 0.05)
            }
        } else if name == "limits.tilt_max" {
            rng.uniform(0.1, 1.4)
        } else if name.starts_with("limits.torque_max") {
            10f64.powf(rng.uniform(-1.0, 3.0))
        } else if name.ends_with("_start") {
            rng.uniform(0.0, 5.0)
        } else if name == "max_substep" || name == "k" && d == 0.0 {
            d
        } else if d == 0.0 {
            rng.uniform(0.0, 0.05)
        } else {
            d * 10f64.powf(rng.uniform(-0.7, 0.7))
        }),
    }
}

/// `M::default()` with random valid parameters and inputs; `None` if none was found.
fn random_model<M: Model>(rng: &mut Rng, sets: &[[i32; 4]]) -> Option<M> {
    let default = M::default();
    for _ in 0..200 {
        let mut m = default.clone();
        for v in M::variables() {
            if matches!(v.causality, Causality::Parameter | Causality::Input) {
                let x = draw(v, get(v, &default), rng);
                set(v, &mut m, x);
            }
        }
        // Exponents per channel, as a valid set.
        for v in M::variables() {
            if let Some(c) = v.name.strip_suffix(".p") {
                let s = sets[rng.below(sets.len())];
                for (suffix, x) in ["m", "n", "p", "q"].iter().zip(s) {
                    let e = by_name::<M>(&format!("{c}.{suffix}"));
                    set(e, &mut m, Value::Integer(x));
                }
            }
        }
        if m.apply_parameters().is_ok() {
            return Some(m);
        }
    }
    None
}

/// `m` with known `k` changed to another valid value (parameters applied); `None` if no other
/// value is valid.
fn perturb<M: Model>(m: &M, k: &Variable<M>, rng: &mut Rng) -> Option<M> {
    for attempt in 0..30 {
        let mut p = m.clone();
        let x = match get(k, m) {
            Value::Real(x) => {
                let scale = if attempt < 10 { 0.1 } else { 0.01 };
                let dx = (x.abs() * scale + scale) * rng.uniform(0.5, 1.0);
                Value::Real(if rng.chance(0.5) { x + dx } else { x - dx })
            }
            Value::Boolean(b) => Value::Boolean(!b),
            Value::Integer(i) => {
                let alternatives: Vec<i32> = match k.name {
                    "controller" => (1..=4).collect(),
                    "eso_method" | "input_mode" | "mode" => (1..=2).collect(),
                    "scenario" => (1..=6).collect(),
                    "max_substeps" => vec![i - 1, i + 1],
                    _ => (1..=17).step_by(2).collect(), // an exponent
                };
                let others: Vec<i32> = alternatives.into_iter().filter(|&a| a != i).collect();
                if others.is_empty() {
                    return None;
                }
                Value::Integer(others[rng.below(others.len())])
            }
        };
        set(k, &mut p, x);
        if k.causality != Causality::Parameter || p.apply_parameters().is_ok() {
            return Some(p);
        }
    }
    None
}

/// The unknowns of a list, with what they declare.
fn declared<M: Model>(
    unknown: impl Fn(&Variable<M>) -> bool,
    deps: impl Fn(&Dependencies) -> &'static [&'static [&'static str]],
) -> BTreeMap<&'static str, BTreeSet<&'static str>> {
    M::variables()
        .iter()
        .filter(|v| unknown(v))
        .map(|v| (v.name, Dependencies::names(deps(&v.dependencies)).collect()))
        .collect()
}

/// Compares what was observed with what is declared: every observed dependency is declared
/// (soundness) and every declared one was observed (exactness).
fn compare(
    model: &str,
    list: &str,
    declared: &BTreeMap<&'static str, BTreeSet<&'static str>>,
    observed: &BTreeMap<&'static str, BTreeSet<&'static str>>,
) {
    let mut problems = Vec::new();
    for (u, d) in declared {
        let o = observed.get(u).cloned().unwrap_or_default();
        let undeclared: Vec<_> = o.difference(d).collect();
        let unseen: Vec<_> = d.difference(&o).collect();
        if !undeclared.is_empty() {
            problems.push(format!("{u} depends on undeclared {undeclared:?}"));
        }
        if !unseen.is_empty() {
            problems.push(format!("{u}: declared {unseen:?} never changed it"));
        }
    }
    assert!(
        problems.is_empty(),
        "{model} <{list}>:\n{}",
        problems.join("\n")
    );
}

fn read<M: Model>(m: &M, names: &[&'static str]) -> Vec<Value> {
    names.iter().map(|n| get(by_name::<M>(n), m)).collect()
}

fn record<M: Model>(
    base: &M,
    other: &M,
    unknowns: &[&'static str],
    known: &'static str,
    observed: &mut BTreeMap<&'static str, BTreeSet<&'static str>>,
) {
    let (a, b) = (read(base, unknowns), read(other, unknowns));
    for ((u, x), y) in unknowns.iter().zip(a).zip(b) {
        if !x.same(y) {
            observed.entry(u).or_default().insert(known);
        }
    }
}

/// The knowns some unknown declares but was not yet seen to depend on.
fn unseen(declared: &Deps, observed: &Deps) -> BTreeSet<&'static str> {
    declared
        .iter()
        .flat_map(|(u, d)| {
            let o = observed.get(u).cloned().unwrap_or_default();
            d.difference(&o).copied().collect::<Vec<_>>()
        })
        .collect()
}

/// Trials after the first `trials` (in which every known is perturbed) perturb only the knowns
/// with a declared dependency not seen yet, until all are seen or this many trials were run.
const MAX_TRIALS: usize = 200_000;

/// The observers' sampling loop: `trials` trials of `trial` on random valid models of `M`, then,
/// while a dependency in `declared` is still unseen, more, up to `max_trials`. `trial` gets the
/// model, the generator, what it may skip (`wanted(name)`: every known in the first `trials`
/// trials, afterwards only those with an unseen dependency) and `observed` to record into; it
/// returns whether the trial counts (false: its model was unusable, draw another).
fn sample<M: Model>(
    declared: &Deps,
    trials: usize,
    max_trials: usize,
    seed: u64,
    mut trial: impl FnMut(M, &mut Rng, &dyn Fn(&str) -> bool, &mut Deps) -> bool,
) -> Deps {
    let sets = exponent_sets();
    let mut rng = Rng(seed);
    let mut observed = BTreeMap::new();
    let mut done = 0;
    loop {
        let targets = unseen(declared, &observed);
        if done >= max_trials || (done >= trials && targets.is_empty()) {
            break;
        }
        let Some(m) = random_model::<M>(&mut rng, &sets) else {
            continue;
        };
        let wanted = |name: &str| done < trials || targets.contains(name);
        if trial(m, &mut rng, &wanted, &mut observed) {
            done += 1;
        }
    }
    observed
}

/// As in Initialization Mode: parameters applied, outputs updated from the current inputs.
fn initialized<M: Model>(mut m: M) -> Option<M> {
    m.apply_parameters().ok()?;
    m.update_outputs().ok()?;
    Some(m)
}

type Deps = BTreeMap<&'static str, BTreeSet<&'static str>>;

/// (declared, observed) `<InitialUnknowns>` dependencies of `M`'s outputs and calculated
/// parameters.
fn observe_initial_unknowns<M: Model>(trials: usize, seed: u64) -> (Deps, Deps) {
    observe_initial_unknowns_of::<M>(
        |v| {
            matches!(
                v.causality,
                Causality::Output | Causality::CalculatedParameter
            )
        },
        trials,
        MAX_TRIALS,
        seed,
    )
}

/// Whether `v` is the derivative of one of `M`'s continuous states.
fn is_derivative<M: Model>(v: &Variable<M>) -> bool {
    M::CONTINUOUS_STATES.iter().any(|s| s.derivative == v.name)
}

/// (declared, observed) `<InitialUnknowns>` dependencies of the unknowns `unknown` picks, in
/// `trials` trials and then, while a declared dependency is unseen, up to `max_trials`.
fn observe_initial_unknowns_of<M: Model>(
    unknown: fn(&Variable<M>) -> bool,
    trials: usize,
    max_trials: usize,
    seed: u64,
) -> (Deps, Deps) {
    let vars = M::variables();
    let declared = declared::<M>(unknown, |d| d.init);
    let unknowns: Vec<&'static str> = declared.keys().copied().collect();
    let knowns: Vec<&'static Variable<M>> = vars
        .iter()
        .filter(|v| matches!(v.causality, Causality::Input | Causality::Parameter))
        .collect();
    let observed = sample::<M>(
        &declared,
        trials,
        max_trials,
        seed,
        |mut base, rng, wanted, observed| {
            base.setup_experiment(rng.uniform(0.0, 30.0));
            let Some(base_out) = initialized(base.clone()) else {
                return false;
            };
            for k in &knowns {
                if !wanted(k.name) {
                    continue;
                }
                let Some(p) = perturb(&base, k, rng) else {
                    continue;
                };
                if let Some(p) = initialized(p) {
                    record(&base_out, &p, &unknowns, k.name, observed);
                }
            }
            true
        },
    );
    (declared, observed)
}

fn check_initial_unknowns<M: Model>(trials: usize, seed: u64) {
    let (declared, observed) = observe_initial_unknowns::<M>(trials, seed);
    compare(M::MODEL_IDENTIFIER, "InitialUnknowns", &declared, &observed);
}

/// (declared, observed) `<Outputs>` dependencies of `M`.
fn observe_outputs<M: Model>(trials: usize, seed: u64) -> (Deps, Deps) {
    let vars = M::variables();
    let declared = declared::<M>(|v| v.causality == Causality::Output, |d| d.step);
    let outputs: Vec<&'static str> = declared.keys().copied().collect();
    let inputs: Vec<&'static Variable<M>> = vars
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .collect();
    let pose: BTreeSet<&str> = ["x", "y", "z", "phi", "theta", "psi"].into();
    let observed = sample::<M>(
        &declared,
        trials,
        MAX_TRIALS,
        seed,
        |mut m, rng, wanted, observed| {
            m.setup_experiment(0.0);
            let h = 1e-3;
            let steps = rng.below(6);
            let mut last = Vec::new();
            for k in 0..steps {
                last = inputs.iter().map(|v| draw(v, get(v, &m), rng)).collect();
                for (v, x) in inputs.iter().zip(&last) {
                    set(v, &mut m, *x);
                }
                if m.update_outputs().is_err() || m.do_step(k as f64 * h, h).is_err() {
                    return false;
                }
            }
            // The inputs at this communication point: new ones, or the pose held from the last step.
            let hold = steps > 0 && rng.chance(0.4);
            for (i, v) in inputs.iter().enumerate() {
                let x = if hold && pose.contains(v.name) {
                    last[i]
                } else {
                    draw(v, get(v, &m), rng)
                };
                set(v, &mut m, x);
            }
            let mut base = m.clone();
            if base.update_outputs().is_err() {
                return false;
            }
            for k in &inputs {
                if !wanted(k.name) {
                    continue;
                }
                let Some(mut p) = perturb(&m, k, rng) else {
                    continue;
                };
                if p.update_outputs().is_ok() {
                    record(&base, &p, &outputs, k.name, observed);
                }
            }
            true
        },
    );
    (declared, observed)
}

/// (declared, observed) `<Derivatives>` dependencies of `M` (Model Exchange): over random valid
/// parameters, inputs and states, changing one input or one state changes a derivative only if
/// it declares it, and every declared one is seen to.
fn observe_derivatives<M: Model>(trials: usize, seed: u64) -> (Deps, Deps) {
    let states = M::CONTINUOUS_STATES;
    let declared = declared::<M>(is_derivative::<M>, |d| d.step);
    let derivatives: Vec<&'static str> = states.iter().map(|s| s.derivative).collect();
    let inputs: Vec<&'static Variable<M>> = M::variables()
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .collect();
    let observed = sample::<M>(
        &declared,
        trials,
        MAX_TRIALS,
        seed,
        |mut base, rng, wanted, observed| {
            // Inputs over a wider range than the output checks draw (up to 1e3: rotor-speed
            // commands between the rotor limits, not only clamped at the lower one).
            for k in &inputs {
                if let Value::Real(_) = get(k, &base) {
                    let v = rng.uniform(-1.0, 1.0) * 10f64.powf(rng.uniform(-2.0, 3.0));
                    set(k, &mut base, Value::Real(v));
                }
            }
            let mut x = vec![0.0; states.len()];
            base.continuous_states(&mut x);
            for xi in x.iter_mut() {
                *xi += rng.uniform(-1.0, 1.0) * (xi.abs() * 0.2 + 0.5);
            }
            base.set_continuous_states(&x);
            for k in &inputs {
                if wanted(k.name) {
                    if let Some(p) = perturb(&base, k, rng) {
                        record(&base, &p, &derivatives, k.name, observed);
                    }
                }
            }
            for (i, s) in states.iter().enumerate() {
                if !wanted(s.state) {
                    continue;
                }
                let mut y = x.clone();
                y[i] += (y[i].abs() * 0.1 + 0.1) * rng.uniform(0.5, 1.0);
                let mut p = base.clone();
                p.set_continuous_states(&y);
                record(&base, &p, &derivatives, s.state, observed);
            }
            true
        },
    );
    (declared, observed)
}

fn check_outputs<M: Model>(trials: usize, seed: u64) {
    let (declared, observed) = observe_outputs::<M>(trials, seed);
    compare(M::MODEL_IDENTIFIER, "Outputs", &declared, &observed);
}

#[test]
fn controller_dependencies_are_exact() {
    check_outputs::<Controller>(600, 1);
    check_initial_unknowns::<Controller>(400, 2);
}

#[test]
fn plant_dependencies_are_exact() {
    check_outputs::<Plant>(100, 3);
    check_initial_unknowns::<Plant>(300, 4);
}

/// The plant's `<Derivatives>` (Model Exchange) are exact; its derivatives' `<InitialUnknowns>`
/// are declared as a superset (every parameter the equation or the initial rotor speed reads),
/// so there only soundness is checked: nothing undeclared moves a derivative.
#[test]
fn plant_derivative_dependencies_are_exact_and_their_initial_ones_sound() {
    let (declared, observed) = observe_derivatives::<Plant>(100, 15);
    assert_eq!(declared.len(), 16);
    compare("QuadrotorPlant", "Derivatives", &declared, &observed);
    let (declared, observed) =
        observe_initial_unknowns_of::<Plant>(is_derivative::<Plant>, 100, 100, 16);
    for (u, o) in &observed {
        let undeclared: Vec<_> = o.difference(&declared[u]).collect();
        assert!(
            undeclared.is_empty(),
            "{u} depends on undeclared {undeclared:?} in Initialization Mode"
        );
    }
    assert_eq!(observed.len(), 16, "every derivative moved in some trial");
}

#[test]
fn scenario_dependencies_are_exact() {
    check_outputs::<Scenario>(100, 5);
    check_initial_unknowns::<Scenario>(300, 6);
}

#[test]
fn sensor_dependencies_are_exact() {
    check_outputs::<Sensor>(100, 13);
    check_initial_unknowns::<Sensor>(100, 14);
}

#[test]
fn test_model_dependencies_are_exact() {
    check_outputs::<Integrator>(50, 7);
    check_initial_unknowns::<Integrator>(50, 8);
    check_outputs::<Echo>(50, 9);
    check_initial_unknowns::<Echo>(50, 10);
}

/// The check finds a wrong declaration: the controller's dependencies with one removed (its
/// thrust at a communication point without the measured `x`, its `u_z` in Initialization Mode
/// without the gravity feed-forward's `mass`) fail it.
#[test]
fn a_missing_dependency_is_found() {
    let (mut declared, observed) = observe_outputs::<Controller>(100, 11);
    declared.get_mut("thrust").map(|d| d.remove("x"));
    let r = std::panic::catch_unwind(|| compare("C", "Outputs", &declared, &observed));
    let e = r.expect_err("the check must fail");
    let msg = e.downcast_ref::<String>().cloned().unwrap_or_default();
    assert!(
        msg.contains("thrust depends on undeclared [\"x\"]"),
        "{msg}"
    );
    let (mut declared, observed) = observe_initial_unknowns::<Controller>(100, 12);
    declared.get_mut("u_z").map(|d| d.remove("mass"));
    let r = std::panic::catch_unwind(|| compare("C", "InitialUnknowns", &declared, &observed));
    let e = r.expect_err("the check must fail");
    let msg = e.downcast_ref::<String>().cloned().unwrap_or_default();
    assert!(
        msg.contains("u_z depends on undeclared [\"mass\"]"),
        "{msg}"
    );
}
