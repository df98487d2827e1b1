//! `fmi-import-check <fmu dir>`: loads `QuadrotorController`, `QuadrotorPlant`,
//! `QuadrotorScenario` and `QuadrotorSensor` from `<fmu dir>` (FMI 2.0) and `<fmu dir>/fmi3`
//! (FMI 3.0) with rust-fmi's importer, an implementation independent of ours and of fmpy, and
//! runs the four-FMU loop on each for 2 s (h = 1 ms) under a Jacobi master: every FMU gets its
//! inputs from the outputs read after the previous step, steps, then its outputs are read (the
//! order of tests/python/jacobi.py). Fails unless every connected value at every step is the same
//! bit for bit in both versions; prints the scenario's `ise.x ise.y ise.z` at the end as the bits
//! of each double (for tests/python/test_fmi_import.py, which compares them with fmpy's run of
//! the same master), and the final plant position.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation as _, Common as _, InstanceCS as Instance2};
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::instance::InstanceCS;
use fmi::fmi3::{CoSimulation as _, Common as _, Fmi3Model as _, GetSet as _};
use fmi::traits::FmiImport as _;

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

/// One co-simulation instance, of either FMI version, as the master uses it.
trait Slave {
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
    fn step(&mut self, t: f64) -> Result<(), String>;
}

struct Fmu2 {
    names: BTreeMap<String, u32>,
    inst: Instance2,
    _import: Box<Fmi2Import>,
}

impl Fmu2 {
    fn load(path: &Path, model: &str) -> Result<Self, String> {
        let import: Box<Fmi2Import> =
            Box::new(fmi::import::from_path(path).map_err(|e| format!("{}: {e}", path.display()))?);
        let names = import
            .model_description()
            .get_model_variables()
            .map(|v| (v.name.clone(), v.value_reference))
            .collect();
        let mut inst = import
            .instantiate_cs(model, false, false)
            .map_err(|e| format!("{model}: fmi2Instantiate: {e}"))?;
        inst.setup_experiment(None, 0.0, None)
            .map_err(|e| format!("{model}: {e:?}"))?;
        inst.enter_initialization_mode()
            .map_err(|e| format!("{model}: {e:?}"))?;
        inst.exit_initialization_mode()
            .map_err(|e| format!("{model}: {e:?}"))?;
        // The import (the unpacked FMU) is kept beside the instance, dropped after it.
        Ok(Fmu2 {
            names,
            inst,
            _import: import,
        })
    }
}

impl Slave for Fmu2 {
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
    fn step(&mut self, t: f64) -> Result<(), String> {
        self.inst
            .do_step(t, H, true)
            .map(|_| ())
            .map_err(|e| format!("fmi2DoStep at {t}: {e:?}"))
    }
}

struct Fmu3 {
    names: BTreeMap<String, u32>,
    inst: InstanceCS,
    _import: Box<Fmi3Import>,
}

impl Fmu3 {
    fn load(path: &Path, model: &str) -> Result<Self, String> {
        let import: Box<Fmi3Import> =
            Box::new(fmi::import::from_path(path).map_err(|e| format!("{}: {e}", path.display()))?);
        let names = import
            .model_description()
            .model_variables
            .iter_abstract()
            .map(|v| (v.name().to_owned(), v.value_reference()))
            .collect();
        let mut inst = import
            .instantiate_cs(model, false, false, false, false, &[])
            .map_err(|e| format!("{model}: fmi3InstantiateCoSimulation: {e}"))?;
        inst.enter_initialization_mode(None, 0.0, None)
            .map_err(|e| format!("{model}: {e:?}"))?;
        inst.exit_initialization_mode()
            .map_err(|e| format!("{model}: {e:?}"))?;
        Ok(Fmu3 {
            names,
            inst,
            _import: import,
        })
    }
}

impl Slave for Fmu3 {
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

/// The loop's log (every connected value after each step, in link order), the scenario's ISE
/// and the plant's final position.
type Run = (Vec<u64>, [f64; 3], [f64; 3]);

fn run(mut fmus: BTreeMap<&'static str, Box<dyn Slave>>) -> Result<Run, String> {
    let links = links();
    let mut wires = Vec::new();
    for (a, o, b, i) in &links {
        wires.push((*a, fmus[a].vr(o)?, *b, fmus[b].vr(i)?));
    }
    let read = |fmus: &mut BTreeMap<&str, Box<dyn Slave>>| -> Result<Vec<f64>, String> {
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

fn check(dir: &Path) -> Result<(), String> {
    let mut two: BTreeMap<&'static str, Box<dyn Slave>> = BTreeMap::new();
    let mut three: BTreeMap<&'static str, Box<dyn Slave>> = BTreeMap::new();
    for m in MODELS {
        two.insert(m, Box::new(Fmu2::load(&dir.join(format!("{m}.fmu")), m)?));
        three.insert(
            m,
            Box::new(Fmu3::load(&dir.join("fmi3").join(format!("{m}.fmu")), m)?),
        );
    }
    let (log2, ise2, pos2) = run(two)?;
    let (log3, ise3, pos3) = run(three)?;
    if let Some(k) = log2.iter().zip(&log3).position(|(a, b)| a != b) {
        let n = links().len();
        return Err(format!(
            "FMI 3.0 differs from FMI 2.0 at step {}, link {:?}",
            k / n,
            links()[k % n]
        ));
    }
    if log2.len() != log3.len() || ise2.map(f64::to_bits) != ise3.map(f64::to_bits) || pos2 != pos3
    {
        return Err("FMI 3.0 and FMI 2.0 runs differ in length or at the end".into());
    }
    println!("fmi-import-check: rust-fmi (fmi 0.8) ran the loop of the four FMUs, FMI 2.0 and FMI 3.0: {} values each, equal bit for bit", log2.len());
    println!(
        "ise {}",
        ise2.map(|v| format!("{:016x}", v.to_bits())).join(" ")
    );
    println!("final x y z {pos2:?}");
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
