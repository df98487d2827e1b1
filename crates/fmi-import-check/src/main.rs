//! `fmi-import-check <fmu dir>`: loads `QuadrotorController`, `QuadrotorPlant`,
//! `QuadrotorScenario` and `QuadrotorSensor` from `<fmu dir>` (FMI 2.0) and `<fmu dir>/fmi3`
//! (FMI 3.0) with rust-fmi's importer, an implementation independent of ours and of fmpy, and
//! runs the four-FMU loop on each for 2 s (h = 1 ms) under a Jacobi master: every FMU gets its
//! inputs from the outputs read after the previous step, steps, then its outputs are read (the
//! order of tests/python/jacobi.py). It runs the loop twice more with the plant loaded as Model
//! Exchange, FMI 2.0 and FMI 3.0, integrated by the master: per 1 ms step, inputs held, one
//! classical RK4 step on `SetContinuousStates` / `GetDerivatives` (FMI 3.0:
//! `GetContinuousStateDerivatives`), the arithmetic the co-simulation plant's `DoStep` does, then
//! the new states set and `CompletedIntegratorStep`. Fails unless every connected value at every
//! step is the same bit for bit in all four runs; prints the scenario's `ise.x ise.y ise.z` at
//! the end as the bits of each double (for tests/python/test_fmi_import.py, which compares them
//! with fmpy's run of the same master), and the final plant position.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{
    CoSimulation as _, Common as _, Instance as Instance2, ModelExchange as _,
};
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::instance::Instance as Instance3;
use fmi::fmi3::{CoSimulation as _, Common as _, Fmi3Model as _, GetSet as _, ModelExchange as _};
use fmi::traits::{FmiImport as _, InstanceTag};
use fmi::{EventFlags, CS, ME};

const H: f64 = 1e-3;
const STEPS: usize = 2000;
const MODELS: [&str; 4] = [
    "QuadrotorSensor",
    "QuadrotorController",
    "QuadrotorScenario",
    "QuadrotorPlant",
];
const POSE: [&str; 6] = ["x", "y", "z", "phi", "theta", "psi"];
const RATES: [&str; 6] = ["vx", "vy", "vz", "phi_dot", "theta_dot", "psi_dot"];
const COMMAND: [&str; 4] = ["thrust", "tau_x", "tau_y", "tau_z"];
const REFERENCE: [&str; 4] = ["x_ref", "y_ref", "z_ref", "psi_ref"];
const DISTURBANCE: [&str; 6] = ["d_x", "d_y", "d_z", "d_phi", "d_theta", "d_psi"];

/// (from model, output, to model, input): the loop's connections, by the FMUs' names.
fn links() -> Vec<(&'static str, String, &'static str, String)> {
    let mut l = Vec::new();
    let mut add = |a: &'static str, o: String, b: &'static str, i: String| l.push((a, o, b, i));
    for n in REFERENCE {
        add(
            "QuadrotorScenario",
            n.into(),
            "QuadrotorController",
            n.into(),
        );
    }
    for n in DISTURBANCE {
        add("QuadrotorScenario", n.into(), "QuadrotorPlant", n.into());
    }
    for n in POSE.iter().chain(&RATES) {
        add(
            "QuadrotorPlant",
            n.to_string(),
            "QuadrotorSensor",
            n.to_string(),
        );
        add(
            "QuadrotorSensor",
            format!("measured.{n}"),
            "QuadrotorController",
            n.to_string(),
        );
    }
    for n in COMMAND {
        add("QuadrotorController", n.into(), "QuadrotorPlant", n.into());
        add(
            "QuadrotorController",
            n.into(),
            "QuadrotorScenario",
            n.into(),
        );
    }
    for n in POSE {
        add("QuadrotorPlant", n.into(), "QuadrotorScenario", n.into());
    }
    l
}

/// An instance of either FMI version and either interface: its variables, as the master reads
/// and writes them.
trait Variables {
    /// The FMU's variables by name, as the importer read them from its modelDescription.xml.
    fn names(&self) -> &BTreeMap<String, u32>;
    fn vr(&self, name: &str) -> Result<u32, String> {
        self.names()
            .get(name)
            .copied()
            .ok_or_else(|| format!("no variable {name}"))
    }
    fn get(&mut self, vr: u32) -> Result<f64, String>;
    fn set(&mut self, vr: u32, v: f64) -> Result<(), String>;
}

/// One co-simulation instance, of either FMI version, as the master uses it.
trait Slave: Variables {
    fn step(&mut self, t: f64) -> Result<(), String>;
}

/// A Model Exchange instance, of either FMI version, in Continuous-Time Mode: what the master's
/// integrator calls.
trait Ode: Variables {
    fn set_time(&mut self, t: f64) -> Result<(), String>;
    fn set_states(&mut self, x: &[f64]) -> Result<(), String>;
    fn derivatives(&mut self, dx: &mut [f64]) -> Result<(), String>;
    /// `CompletedIntegratorStep`: an error if the FMU asks for Event Mode or to terminate.
    fn completed_step(&mut self) -> Result<(), String>;
}

/// A Model Exchange instance integrated by the master, stepping as a co-simulation slave does:
/// per step, inputs held (set before the step), one classical RK4 step over `H`, in the order
/// and association of the co-simulation plant's `DoStep` (one sub-step per 1 ms step), then the
/// new states set and the step completed.
struct Rk4<O> {
    ode: O,
    /// The states, the master's: the FMU's after initialization, then the integrator's.
    x: Vec<f64>,
}

impl<O: Ode> Variables for Rk4<O> {
    fn names(&self) -> &BTreeMap<String, u32> {
        self.ode.names()
    }
    fn get(&mut self, vr: u32) -> Result<f64, String> {
        self.ode.get(vr)
    }
    fn set(&mut self, vr: u32, v: f64) -> Result<(), String> {
        self.ode.set(vr, v)
    }
}

impl<O: Ode> Slave for Rk4<O> {
    fn step(&mut self, t: f64) -> Result<(), String> {
        let (x, ode) = (&mut self.x, &mut self.ode);
        let mut f = |t: f64, s: &[f64]| -> Result<Vec<f64>, String> {
            ode.set_time(t)?;
            ode.set_states(s)?;
            let mut dx = vec![f64::NAN; s.len()];
            ode.derivatives(&mut dx)?;
            Ok(dx)
        };
        let at =
            |k: &[f64], c: f64| -> Vec<f64> { x.iter().zip(k).map(|(x, k)| x + k * c).collect() };
        let k1 = f(t, x)?;
        let k2 = f(t + 0.5 * H, &at(&k1, 0.5 * H))?;
        let k3 = f(t + 0.5 * H, &at(&k2, 0.5 * H))?;
        let k4 = f(t + H, &at(&k3, H))?;
        for (i, x) in x.iter_mut().enumerate() {
            *x += (k1[i] + k2[i] * 2.0 + k3[i] * 2.0 + k4[i]) * (H / 6.0);
        }
        ode.set_states(x)?;
        ode.completed_step()
    }
}

/// An FMI 2.0 instance, co-simulation (`CS`) or Model Exchange (`ME`).
struct Fmu2<Tag> {
    names: BTreeMap<String, u32>,
    inst: Instance2<Tag>,
    // The import (the unpacked FMU) is kept beside the instance, dropped after it.
    _import: Box<Fmi2Import>,
}

/// Unpacks an FMI 2.0 FMU: the import and its variables by name.
fn import2(path: &Path) -> Result<(Box<Fmi2Import>, BTreeMap<String, u32>), String> {
    let import: Box<Fmi2Import> =
        Box::new(fmi::import::from_path(path).map_err(|e| format!("{}: {e}", path.display()))?);
    let names = import
        .model_description()
        .get_model_variables()
        .map(|v| (v.name.clone(), v.value_reference))
        .collect();
    Ok((import, names))
}

impl<Tag: InstanceTag> Fmu2<Tag> {
    /// Through Initialization Mode: a co-simulation instance is then in Step Mode, a Model
    /// Exchange one in Event Mode.
    fn initialize(&mut self, model: &str) -> Result<(), String> {
        self.inst
            .setup_experiment(None, 0.0, None)
            .map_err(|e| format!("{model}: {e:?}"))?;
        self.inst
            .enter_initialization_mode()
            .map_err(|e| format!("{model}: {e:?}"))?;
        self.inst
            .exit_initialization_mode()
            .map_err(|e| format!("{model}: {e:?}"))?;
        Ok(())
    }
}

impl Fmu2<CS> {
    fn load(path: &Path, model: &str) -> Result<Self, String> {
        let (import, names) = import2(path)?;
        let inst = import
            .instantiate_cs(model, false, false)
            .map_err(|e| format!("{model}: fmi2Instantiate: {e}"))?;
        let mut fmu = Fmu2 {
            names,
            inst,
            _import: import,
        };
        fmu.initialize(model)?;
        Ok(fmu)
    }
}

impl Fmu2<ME> {
    /// Loaded for the master's integrator: in Continuous-Time Mode, with its initial states.
    fn load(path: &Path, model: &str) -> Result<Rk4<Self>, String> {
        let (import, names) = import2(path)?;
        let md = import.model_description();
        let (n, events) = (md.num_states(), md.num_event_indicators());
        if events != 0 {
            return Err(format!(
                "{model}: {events} event indicators (the master has no event handling)"
            ));
        }
        let inst = import
            .instantiate_me(model, false, false)
            .map_err(|e| format!("{model}: fmi2Instantiate (Model Exchange): {e}"))?;
        let mut fmu = Fmu2 {
            names,
            inst,
            _import: import,
        };
        fmu.initialize(model)?;
        let mut flags = EventFlags::default();
        fmu.inst
            .new_discrete_states(&mut flags)
            .map_err(|e| format!("{model}: fmi2NewDiscreteStates: {e:?}"))?;
        if flags != EventFlags::default() {
            return Err(format!("{model}: fmi2NewDiscreteStates reports {flags:?}"));
        }
        fmu.inst
            .enter_continuous_time_mode()
            .map_err(|e| format!("{model}: fmi2EnterContinuousTimeMode: {e:?}"))?;
        let mut x = vec![f64::NAN; n];
        fmu.inst
            .get_continuous_states(&mut x)
            .map_err(|e| format!("{model}: fmi2GetContinuousStates: {e:?}"))?;
        Ok(Rk4 { ode: fmu, x })
    }
}

impl<Tag: InstanceTag> Variables for Fmu2<Tag> {
    fn names(&self) -> &BTreeMap<String, u32> {
        &self.names
    }
    fn get(&mut self, vr: u32) -> Result<f64, String> {
        let mut v = [0.0];
        self.inst
            .get_real(&[vr], &mut v)
            .map_err(|e| format!("fmi2GetReal {vr}: {e:?}"))?;
        Ok(v[0])
    }
    fn set(&mut self, vr: u32, v: f64) -> Result<(), String> {
        self.inst
            .set_real(&[vr], &[v])
            .map(|_| ())
            .map_err(|e| format!("fmi2SetReal {vr}: {e:?}"))
    }
}

impl Slave for Fmu2<CS> {
    fn step(&mut self, t: f64) -> Result<(), String> {
        self.inst
            .do_step(t, H, true)
            .map(|_| ())
            .map_err(|e| format!("fmi2DoStep at {t}: {e:?}"))
    }
}

impl Ode for Fmu2<ME> {
    fn set_time(&mut self, t: f64) -> Result<(), String> {
        self.inst
            .set_time(t)
            .map(|_| ())
            .map_err(|e| format!("fmi2SetTime {t}: {e:?}"))
    }
    fn set_states(&mut self, x: &[f64]) -> Result<(), String> {
        self.inst
            .set_continuous_states(x)
            .map(|_| ())
            .map_err(|e| format!("fmi2SetContinuousStates: {e:?}"))
    }
    fn derivatives(&mut self, dx: &mut [f64]) -> Result<(), String> {
        self.inst
            .get_derivatives(dx)
            .map(|_| ())
            .map_err(|e| format!("fmi2GetDerivatives: {e:?}"))
    }
    fn completed_step(&mut self) -> Result<(), String> {
        let (mut event, mut terminate) = (false, false);
        self.inst
            .completed_integrator_step(true, &mut event, &mut terminate)
            .map_err(|e| format!("fmi2CompletedIntegratorStep: {e:?}"))?;
        if event || terminate {
            return Err(format!(
                "fmi2CompletedIntegratorStep: enter event mode {event}, terminate {terminate}"
            ));
        }
        Ok(())
    }
}

/// An FMI 3.0 instance, co-simulation (`CS`) or Model Exchange (`ME`).
struct Fmu3<Tag> {
    names: BTreeMap<String, u32>,
    inst: Instance3<Tag>,
    _import: Box<Fmi3Import>,
}

/// Unpacks an FMI 3.0 FMU: the import and its variables by name.
fn import3(path: &Path) -> Result<(Box<Fmi3Import>, BTreeMap<String, u32>), String> {
    let import: Box<Fmi3Import> =
        Box::new(fmi::import::from_path(path).map_err(|e| format!("{}: {e}", path.display()))?);
    let names = import
        .model_description()
        .model_variables
        .iter_abstract()
        .map(|v| (v.name().to_owned(), v.value_reference()))
        .collect();
    Ok((import, names))
}

impl<Tag> Fmu3<Tag> {
    /// Through Initialization Mode: a co-simulation instance is then in Step Mode, a Model
    /// Exchange one in Event Mode.
    fn initialize(&mut self, model: &str) -> Result<(), String> {
        self.inst
            .enter_initialization_mode(None, 0.0, None)
            .map_err(|e| format!("{model}: {e:?}"))?;
        self.inst
            .exit_initialization_mode()
            .map_err(|e| format!("{model}: {e:?}"))?;
        Ok(())
    }
}

impl Fmu3<CS> {
    fn load(path: &Path, model: &str) -> Result<Self, String> {
        let (import, names) = import3(path)?;
        let inst = import
            .instantiate_cs(model, false, false, false, false, &[])
            .map_err(|e| format!("{model}: fmi3InstantiateCoSimulation: {e}"))?;
        let mut fmu = Fmu3 {
            names,
            inst,
            _import: import,
        };
        fmu.initialize(model)?;
        Ok(fmu)
    }
}

impl Fmu3<ME> {
    /// Loaded for the master's integrator: in Continuous-Time Mode, with its initial states.
    fn load(path: &Path, model: &str) -> Result<Rk4<Self>, String> {
        let (import, names) = import3(path)?;
        let declared = import
            .model_description()
            .model_structure
            .continuous_state_derivatives()
            .count();
        let inst = import
            .instantiate_me(model, false, false)
            .map_err(|e| format!("{model}: fmi3InstantiateModelExchange: {e}"))?;
        let mut fmu = Fmu3 {
            names,
            inst,
            _import: import,
        };
        let n = fmu
            .inst
            .get_number_of_continuous_states()
            .map_err(|e| format!("{model}: fmi3GetNumberOfContinuousStates: {e:?}"))?;
        let events = fmu
            .inst
            .get_number_of_event_indicators()
            .map_err(|e| format!("{model}: fmi3GetNumberOfEventIndicators: {e:?}"))?;
        if n != declared {
            return Err(format!(
                "{model}: {n} continuous states, {declared} declared"
            ));
        }
        if events != 0 {
            return Err(format!(
                "{model}: {events} event indicators (the master has no event handling)"
            ));
        }
        fmu.initialize(model)?;
        let mut flags = EventFlags::default();
        fmu.inst
            .update_discrete_states(&mut flags)
            .map_err(|e| format!("{model}: fmi3UpdateDiscreteStates: {e:?}"))?;
        if flags != EventFlags::default() {
            return Err(format!(
                "{model}: fmi3UpdateDiscreteStates reports {flags:?}"
            ));
        }
        fmu.inst
            .enter_continuous_time_mode()
            .map_err(|e| format!("{model}: fmi3EnterContinuousTimeMode: {e:?}"))?;
        let mut x = vec![f64::NAN; n];
        fmu.inst
            .get_continuous_states(&mut x)
            .map_err(|e| format!("{model}: fmi3GetContinuousStates: {e:?}"))?;
        Ok(Rk4 { ode: fmu, x })
    }
}

impl<Tag> Variables for Fmu3<Tag> {
    fn names(&self) -> &BTreeMap<String, u32> {
        &self.names
    }
    fn get(&mut self, vr: u32) -> Result<f64, String> {
        let mut v = [0.0];
        self.inst
            .get_float64(&[vr], &mut v)
            .map_err(|e| format!("fmi3GetFloat64 {vr}: {e:?}"))?;
        Ok(v[0])
    }
    fn set(&mut self, vr: u32, v: f64) -> Result<(), String> {
        self.inst
            .set_float64(&[vr], &[v])
            .map(|_| ())
            .map_err(|e| format!("fmi3SetFloat64 {vr}: {e:?}"))
    }
}

impl Slave for Fmu3<CS> {
    fn step(&mut self, t: f64) -> Result<(), String> {
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
        self.inst
            .do_step(
                t,
                H,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
            .map_err(|e| format!("fmi3DoStep at {t}: {e:?}"))?;
        if event || terminate || early || last != t + H {
            return Err(format!(
                "fmi3DoStep at {t}: flags {event} {terminate} {early}, last {last}"
            ));
        }
        Ok(())
    }
}

impl Ode for Fmu3<ME> {
    fn set_time(&mut self, t: f64) -> Result<(), String> {
        self.inst
            .set_time(t)
            .map(|_| ())
            .map_err(|e| format!("fmi3SetTime {t}: {e:?}"))
    }
    fn set_states(&mut self, x: &[f64]) -> Result<(), String> {
        self.inst
            .set_continuous_states(x)
            .map(|_| ())
            .map_err(|e| format!("fmi3SetContinuousStates: {e:?}"))
    }
    fn derivatives(&mut self, dx: &mut [f64]) -> Result<(), String> {
        self.inst
            .get_continuous_state_derivatives(dx)
            .map(|_| ())
            .map_err(|e| format!("fmi3GetContinuousStateDerivatives: {e:?}"))
    }
    fn completed_step(&mut self) -> Result<(), String> {
        let (mut event, mut terminate) = (false, false);
        self.inst
            .completed_integrator_step(true, &mut event, &mut terminate)
            .map_err(|e| format!("fmi3CompletedIntegratorStep: {e:?}"))?;
        if event || terminate {
            return Err(format!(
                "fmi3CompletedIntegratorStep: enter event mode {event}, terminate {terminate}"
            ));
        }
        Ok(())
    }
}

/// The loop's log (every connected value after each step, in link order), the scenario's ISE
/// and the plant's final position.
type Run = (Vec<u64>, [f64; 3], [f64; 3]);

/// The four FMUs of one run, by name.
type Fmus = BTreeMap<&'static str, Box<dyn Slave>>;

/// The four FMUs, FMI 2.0 from `dir` or FMI 3.0 from `dir/fmi3`, the plant as co-simulation or,
/// if `me_plant`, as Model Exchange integrated by the master.
fn load(dir: &Path, fmi3: bool, me_plant: bool) -> Result<Fmus, String> {
    let mut fmus = Fmus::new();
    for m in MODELS {
        let path = if fmi3 {
            dir.join("fmi3").join(format!("{m}.fmu"))
        } else {
            dir.join(format!("{m}.fmu"))
        };
        let fmu: Box<dyn Slave> = match (fmi3, me_plant && m == "QuadrotorPlant") {
            (false, false) => Box::new(Fmu2::<CS>::load(&path, m)?),
            (false, true) => Box::new(Fmu2::<ME>::load(&path, m)?),
            (true, false) => Box::new(Fmu3::<CS>::load(&path, m)?),
            (true, true) => Box::new(Fmu3::<ME>::load(&path, m)?),
        };
        fmus.insert(m, fmu);
    }
    Ok(fmus)
}

fn run(mut fmus: Fmus) -> Result<Run, String> {
    let links = links();
    let mut wires = Vec::new();
    for (a, o, b, i) in &links {
        wires.push((*a, fmus[a].vr(o)?, *b, fmus[b].vr(i)?));
    }
    let read = |fmus: &mut Fmus| -> Result<Vec<f64>, String> {
        wires
            .iter()
            .map(|(a, o, _, _)| fmus.get_mut(a).expect("loaded").get(*o))
            .collect()
    };
    let mut values = read(&mut fmus)?;
    let mut log = Vec::with_capacity(STEPS * values.len());
    let mut t = 0.0;
    for _ in 0..STEPS {
        for m in MODELS {
            let f = fmus.get_mut(m).expect("loaded");
            for ((_, _, b, i), v) in wires.iter().zip(&values) {
                if *b == m {
                    f.set(*i, *v)?;
                }
            }
            f.step(t)?;
        }
        values = read(&mut fmus)?;
        log.extend(values.iter().map(|v| v.to_bits()));
        t += H;
    }
    let s = fmus.get_mut("QuadrotorScenario").expect("loaded");
    let mut ise = [0.0; 3];
    for (k, a) in ["x", "y", "z"].iter().enumerate() {
        let vr = s.vr(&format!("ise.{a}"))?;
        ise[k] = s.get(vr)?;
    }
    let p = fmus.get_mut("QuadrotorPlant").expect("loaded");
    let mut pos = [0.0; 3];
    for (k, a) in ["x", "y", "z"].iter().enumerate() {
        let vr = p.vr(a)?;
        pos[k] = p.get(vr)?;
    }
    Ok((log, ise, pos))
}

/// Fails unless run `b` is run `a` bit for bit: every connected value at every step, the ISE and
/// the final position.
fn same((a, run_a): (&str, &Run), (b, run_b): (&str, &Run)) -> Result<(), String> {
    let ((log_a, ise_a, pos_a), (log_b, ise_b, pos_b)) = (run_a, run_b);
    if let Some(k) = log_a.iter().zip(log_b).position(|(u, v)| u != v) {
        let n = links().len();
        return Err(format!(
            "{b} differs from {a} at step {}, link {:?}",
            k / n,
            links()[k % n]
        ));
    }
    if log_a.len() != log_b.len()
        || ise_a.map(f64::to_bits) != ise_b.map(f64::to_bits)
        || pos_a.map(f64::to_bits) != pos_b.map(f64::to_bits)
    {
        return Err(format!("{b} and {a} runs differ in length or at the end"));
    }
    Ok(())
}

fn check(dir: &Path) -> Result<(), String> {
    let two = load(dir, false, false)?;
    let three = load(dir, true, false)?;
    let me2 = load(dir, false, true)?;
    let me3 = load(dir, true, true)?;
    let cs2 = ("FMI 2.0", &run(two)?);
    let cs3 = ("FMI 3.0", &run(three)?);
    same(cs2, cs3)?;
    same(cs2, ("FMI 2.0 with the Model Exchange plant", &run(me2)?))?;
    same(cs3, ("FMI 3.0 with the Model Exchange plant", &run(me3)?))?;
    let (log, ise, pos) = cs2.1;
    println!("fmi-import-check: rust-fmi (fmi 0.8) ran the loop of the four FMUs, FMI 2.0 and FMI 3.0: {} values each, equal bit for bit", log.len());
    println!("fmi-import-check: rust-fmi (fmi 0.8) ran the loop with the Model Exchange plant (RK4 by the master), FMI 2.0 and FMI 3.0: {} values each, equal bit for bit to co-simulation", log.len());
    println!(
        "ise {}",
        ise.map(|v| format!("{:016x}", v.to_bits())).join(" ")
    );
    println!("final x y z {pos:?}");
    Ok(())
}

fn main() -> ExitCode {
    let dir = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| "target/fmu".into());
    match check(&dir) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fmi-import-check: {e}");
            ExitCode::FAILURE
        }
    }
}
