//! Packages every exported model into `<out>/<modelIdentifier>.fmu` (deterministic zip).
//!
//! Usage: `package-fmu --linux64 <lib.so> --win64 <lib.dll> --out <dir>` (see `./build-fmu`);
//! `--bench-models` packages only the benchmark floor `Passthrough` instead (`make bench`).

use std::path::PathBuf;
use std::process::ExitCode;

fn run() -> Result<(), String> {
    let mut args = std::env::args().skip(1);
    let (mut so, mut dll, mut out) = (None, None, None);
    #[allow(unused_mut)]
    let mut models: Vec<&'static quadrotor_fmu::fmi::ModelEntry> =
        quadrotor_fmu::MODELS.iter().collect();
    while let Some(a) = args.next() {
        if a == "--bench-models" {
            // Only the benchmark floor (`make bench`); needs `--features bench-models`.
            #[cfg(feature = "bench-models")]
            {
                models = quadrotor_fmu::models::passthrough::BENCH_MODELS
                    .iter()
                    .collect();
                continue;
            }
            #[cfg(not(feature = "bench-models"))]
            return Err("--bench-models needs --features bench-models".to_owned());
        }
        if a == "--test-models" {
            // Only for checking the glue with fmpy; needs `--features test-models`.
            #[cfg(feature = "test-models")]
            models.extend(quadrotor_fmu::fmi::test_models::TEST_MODELS);
            #[cfg(not(feature = "test-models"))]
            return Err("--test-models needs --features test-models".to_owned());
            #[cfg(feature = "test-models")]
            continue;
        }
        let v = args.next().ok_or_else(|| format!("{a} needs a value"))?;
        match a.as_str() {
            "--linux64" => so = Some(PathBuf::from(v)),
            "--win64" => dll = Some(PathBuf::from(v)),
            "--out" => out = Some(PathBuf::from(v)),
            _ => return Err(format!("unknown argument {a}")),
        }
    }
    let usage = "usage: package-fmu --linux64 <lib.so> --win64 <lib.dll> --out <dir>";
    let (so, dll, out) = match (so, dll, out) {
        (Some(s), Some(d), Some(o)) => (s, d, o),
        _ => return Err(usage.to_owned()),
    };
    let read = |p: &PathBuf| std::fs::read(p).map_err(|e| format!("{}: {e}", p.display()));
    let (so_bytes, dll_bytes) = (read(&so)?, read(&dll)?);
    if models.is_empty() {
        return Err("no models registered in export_fmus! (src/lib.rs)".to_owned());
    }
    std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    for entry in models {
        for (path, bytes) in [(&so, &so_bytes), (&dll, &dll_bytes)] {
            let guid = entry.guid.as_bytes();
            if !bytes.windows(guid.len()).any(|w| w == guid) {
                return Err(format!(
                    "{} does not contain the GUID of {} (stale build?)",
                    path.display(),
                    entry.model_identifier
                ));
            }
        }
        let fmu = quadrotor_fmu::fmi::package::fmu_archive(entry, &so_bytes, &dll_bytes)
            .map_err(|e| format!("{}: {e}", entry.model_identifier))?;
        let path = out.join(format!("{}.fmu", entry.model_identifier));
        std::fs::write(&path, fmu).map_err(|e| format!("{}: {e}", path.display()))?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("package-fmu: {e}");
            ExitCode::FAILURE
        }
    }
}
