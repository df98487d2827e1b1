//! Packages the floor as `<DIR>/Passthrough.fmu` (linux64 binary only), for `make bench-fmu`:
//! ```text
//! cargo build --release -p passthrough-fmu --lib
//! cargo run --release -p passthrough-fmu --features tools --bin package-passthrough -- \
//!     DIR target/release/libpassthrough_fmu.so
//! ```

use std::path::PathBuf;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [out, so] = args.as_slice() else {
        eprintln!("usage: package-passthrough DIR LIBPASSTHROUGH_FMU.so");
        return ExitCode::FAILURE;
    };
    let (out, so) = (PathBuf::from(out), PathBuf::from(so));
    match fmi23_export::package::write_linux64_fmu(&passthrough_fmu::MODELS[0], &so, &out) {
        Ok(path) => {
            println!("{}", path.display());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("package-passthrough: {e}");
            ExitCode::FAILURE
        }
    }
}
