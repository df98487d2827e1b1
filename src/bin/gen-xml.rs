//! Writes `modelDescription/<modelIdentifier>.xml` (FMI 2.0) and
//! `modelDescription/fmi3/<modelIdentifier>.xml` (FMI 3.0) for every exported model, and
//! `docs/interface.md` (every model's variable table in Markdown).
//!
//! Usage: `cargo run --features tools --bin gen-xml [-- --check] [DIR]` (or `make xml`); DIR
//! defaults to `modelDescription/` in the crate root (the FMI 3.0 files go to `DIR/fmi3/`). With
//! `--check`, writes nothing and exits 1 if a file differs.

use std::path::PathBuf;
use std::process::ExitCode;

fn main() -> ExitCode {
    let mut check = false;
    let mut dir = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription"));
    for a in std::env::args().skip(1) {
        if a == "--check" {
            check = true;
        } else {
            dir = PathBuf::from(a);
        }
    }
    let mut ok = true;
    let fmi3 = dir.join("fmi3");
    for entry in quadrotor_fmu::MODELS {
        for (dir, generate) in [
            (&dir, entry.model_description),
            (&fmi3, entry.model_description3),
        ] {
            let path = dir.join(format!("{}.xml", entry.model_identifier));
            let xml = match generate() {
                Ok(x) => x,
                Err(e) => {
                    eprintln!("gen-xml: {}: {e}", path.display());
                    return ExitCode::FAILURE;
                }
            };
            if check {
                if std::fs::read_to_string(&path).ok().as_deref() != Some(xml.as_str()) {
                    eprintln!("gen-xml: {} is out of date", path.display());
                    ok = false;
                }
            } else if let Err(e) =
                std::fs::create_dir_all(dir).and_then(|()| std::fs::write(&path, xml))
            {
                eprintln!("gen-xml: writing {}: {e}", path.display());
                return ExitCode::FAILURE;
            } else {
                println!("wrote {}", path.display());
            }
        }
    }
    let md = match quadrotor_fmu::interface_markdown() {
        Ok(m) => m,
        Err(e) => {
            eprintln!("gen-xml: interface table: {e}");
            return ExitCode::FAILURE;
        }
    };
    let md_path = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/interface.md"));
    if check {
        if std::fs::read_to_string(&md_path).ok().as_deref() != Some(md.as_str()) {
            eprintln!("gen-xml: {} is out of date", md_path.display());
            ok = false;
        }
    } else if let Err(e) = std::fs::create_dir_all(md_path.parent().unwrap_or(&dir))
        .and_then(|()| std::fs::write(&md_path, md))
    {
        eprintln!("gen-xml: writing {}: {e}", md_path.display());
        return ExitCode::FAILURE;
    } else {
        println!("wrote {}", md_path.display());
    }
    if ok {
        ExitCode::SUCCESS
    } else {
        eprintln!("gen-xml: run `make xml` to regenerate");
        ExitCode::FAILURE
    }
}
