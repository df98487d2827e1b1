//! Packages every exported model into `<out>/<modelIdentifier>.fmu` (deterministic zip).
//!
//! Usage: `package-fmu --linux64 <lib.so> [--win64 <lib.dll>] [--revision <rev>] --out <dir>`
//! (see `./build-fmu`). Without `--win64` the FMUs carry the linux64 binary only. With
//! `--revision` (`./build-fmu` passes the git commit) the packaged modelDescription.xml's
//! `version` and `generationTool` carry it (`fmi2_export::package::stamp_revision`); the
//! committed `modelDescription/*.xml` keep the crate version only.

use std::path::PathBuf;
use std::process::ExitCode;

fn run() -> Result<(), String> {
    let mut args = std::env::args().skip(1);
    let (mut so, mut dll, mut out, mut revision) = (None, None, None, None);
    #[allow(unused_mut)]
    let mut models: Vec<&'static quadrotor_fmu::fmi::ModelEntry> =
        quadrotor_fmu::MODELS.iter().collect();
    while let Some(a) = args.next() {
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
            "--revision" => revision = Some(v),
            _ => return Err(format!("unknown argument {a}")),
        }
    }
    let usage =
        "usage: package-fmu --linux64 <lib.so> [--win64 <lib.dll>] [--revision <rev>] --out <dir>";
    let (so, out) = match (so, out) {
        (Some(s), Some(o)) => (s, o),
        _ => return Err(usage.to_owned()),
    };
    let read = |p: &PathBuf| std::fs::read(p).map_err(|e| format!("{}: {e}", p.display()));
    let so_bytes = read(&so)?;
    let dll_bytes = match &dll {
        Some(d) => Some(read(d)?),
        None => None,
    };
    let binaries: Vec<(&PathBuf, &[u8])> = std::iter::once((&so, so_bytes.as_slice()))
        .chain(dll.iter().zip(dll_bytes.as_deref()))
        .collect();
    if models.is_empty() {
        return Err("no models registered in export_fmus! (src/lib.rs)".to_owned());
    }
    std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    for entry in models {
        for &(path, bytes) in &binaries {
            let guid = entry.guid.as_bytes();
            if !bytes.windows(guid.len()).any(|w| w == guid) {
                return Err(format!(
                    "{} does not contain the GUID of {} (stale build?)",
                    path.display(),
                    entry.model_identifier
                ));
            }
        }
        let fmu = quadrotor_fmu::fmi::package::fmu_archive_at_revision(
            entry,
            &so_bytes,
            dll_bytes.as_deref(),
            revision.as_deref(),
        )
        .map_err(|e| format!("{}: {e}", entry.model_identifier))?;
        let path = out.join(format!("{}.fmu", entry.model_identifier));
        std::fs::write(&path, fmu).map_err(|e| format!("{}: {e}", path.display()))?;
        let platforms = if dll.is_some() {
            "linux64, win64"
        } else {
            "linux64 only"
        };
        println!("wrote {} ({platforms})", path.display());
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
