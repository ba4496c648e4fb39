//! Compiles the C shim behind the FMI logger callback (see src/logger.c for why it is C).

fn main() {
    println!("cargo:rerun-if-changed=src/logger.c");
    cc::Build::new()
        .file("src/logger.c")
        .warnings(true)
        .extra_warnings(true)
        .compile("fmu_host_logger");
}
