//! Packages the `minimal` example as `<DIR>/Gain.fmu` (linux64):
//! ```text
//! cargo build -p fmi23-export --example minimal
//! cargo run -p fmi23-export --features tools --example minimal_fmu -- DIR [path/to/libminimal.so]
//! ```
//! writes `modelDescription.xml`, `binaries/linux64/Gain.so` and `documentation/index.html`.

#[path = "minimal.rs"]
mod minimal;

use std::path::PathBuf;
use std::process::ExitCode;

fn main() -> ExitCode {
    let mut args = std::env::args().skip(1);
    let out = PathBuf::from(args.next().unwrap_or_else(|| "target/fmu".into()));
    let so = PathBuf::from(
        args.next()
            .unwrap_or_else(|| "target/debug/examples/libminimal.so".into()),
    );
    match fmi23_export::package::write_linux64_fmu(&minimal::MODELS[0], &so, &out) {
        Ok(path) => {
            println!("{}", path.display());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("minimal_fmu: {e}");
            ExitCode::FAILURE
        }
    }
}
