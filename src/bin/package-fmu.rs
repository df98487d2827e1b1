//! Packages every exported model into `<out>/<modelIdentifier>.fmu` (FMI 2.0) and, with
//! `--fmi3-out`, `<fmi3-out>/<modelIdentifier>.fmu` (FMI 3.0); deterministic zips.
//!
//! Usage: `package-fmu --linux64 <lib.so> [--win64 <lib.dll>] [--aarch64 <lib.so>]
//! [--revision <rev>] --out <dir> [--fmi3-out <dir>]` (see `./build-fmu`). Without `--win64` the
//! FMUs carry the linux64 (FMI 3.0: x86_64-linux) binary only. The FMI 3.0 FMUs carry the same
//! binaries (`--win64` as x86_64-windows) and the `--aarch64` library as aarch64-linux, which FMI
//! 2.0 has no platform for: `--aarch64` needs `--fmi3-out`. With `--revision` (`./build-fmu`
//! passes the git commit) the packaged modelDescription.xml's `version` and `generationTool` carry
//! it (`fmi23_export::package::stamp_revision`); the committed `modelDescription/*.xml` keep the
//! crate version only.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use quadrotor_fmu::fmi::package::{fmu3_archive, Platform3};
use quadrotor_fmu::fmi::ModelEntry;

fn run() -> Result<(), String> {
    let mut args = std::env::args().skip(1);
    let (mut so, mut dll, mut out, mut revision) = (None, None, None, None);
    let (mut arm, mut fmi3_out) = (None, None);
    #[allow(unused_mut)]
    let mut models: Vec<&'static ModelEntry> = quadrotor_fmu::MODELS.iter().collect();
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
            "--aarch64" => arm = Some(PathBuf::from(v)),
            "--out" => out = Some(PathBuf::from(v)),
            "--fmi3-out" => fmi3_out = Some(PathBuf::from(v)),
            "--revision" => revision = Some(v),
            _ => return Err(format!("unknown argument {a}")),
        }
    }
    let usage = "usage: package-fmu --linux64 <lib.so> [--win64 <lib.dll>] [--aarch64 <lib.so>] \
                 [--revision <rev>] --out <dir> [--fmi3-out <dir>]";
    let (so, out) = match (so, out) {
        (Some(s), Some(o)) => (s, o),
        _ => return Err(usage.to_owned()),
    };
    if arm.is_some() && fmi3_out.is_none() {
        return Err("--aarch64 needs --fmi3-out (FMI 2.0 has no aarch64 platform)".to_owned());
    }
    let read = |p: &PathBuf| std::fs::read(p).map_err(|e| format!("{}: {e}", p.display()));
    let so_bytes = read(&so)?;
    let dll_bytes = dll.as_ref().map(read).transpose()?;
    let arm_bytes = arm.as_ref().map(read).transpose()?;
    // Every binary with its FMI 3.0 platform; each must hold each model's GUID.
    let binaries: Vec<(&PathBuf, Platform3, &[u8])> =
        std::iter::once((&so, Platform3::X86_64Linux, so_bytes.as_slice()))
            .chain(
                dll.iter()
                    .zip(&dll_bytes)
                    .map(|(p, b)| (p, Platform3::X86_64Windows, &b[..])),
            )
            .chain(
                arm.iter()
                    .zip(&arm_bytes)
                    .map(|(p, b)| (p, Platform3::Aarch64Linux, &b[..])),
            )
            .collect();
    if models.is_empty() {
        return Err("no models registered in export_fmus! (src/lib.rs)".to_owned());
    }
    for dir in std::iter::once(&out).chain(&fmi3_out) {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    for entry in models {
        for &(path, _, bytes) in &binaries {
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
        let platforms = if dll.is_some() {
            "linux64, win64"
        } else {
            "linux64 only"
        };
        write_fmu(&out, entry, &fmu, platforms)?;
        if let Some(dir) = &fmi3_out {
            let platform_binaries: Vec<(Platform3, &[u8])> =
                binaries.iter().map(|&(_, p, b)| (p, b)).collect();
            let fmu = fmu3_archive(entry, &platform_binaries, revision.as_deref())
                .map_err(|e| format!("{}: {e}", entry.model_identifier))?;
            let tuples: Vec<&str> = binaries.iter().map(|(_, p, _)| p.tuple()).collect();
            write_fmu(dir, entry, &fmu, &format!("FMI 3.0: {}", tuples.join(", ")))?;
        }
    }
    Ok(())
}

/// Writes `fmu` to `<dir>/<modelIdentifier>.fmu` and says so, with `what` it carries.
fn write_fmu(dir: &Path, entry: &ModelEntry, fmu: &[u8], what: &str) -> Result<(), String> {
    let path = dir.join(format!("{}.fmu", entry.model_identifier));
    std::fs::write(&path, fmu).map_err(|e| format!("{}: {e}", path.display()))?;
    println!("wrote {} ({what})", path.display());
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
