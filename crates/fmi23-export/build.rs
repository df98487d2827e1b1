//! Build script: with the `test-models` feature only, compile the C variadic test logger.

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    #[cfg(feature = "test-models")]
    {
        println!("cargo:rerun-if-changed=src/test_logger.c");
        cc::Build::new()
            .file("src/test_logger.c")
            .compile("fmi23_export_test_logger");
    }
}
