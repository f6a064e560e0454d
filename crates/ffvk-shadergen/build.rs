//! Debian's static shaderc archive lacks glslang: link Debian's glslang and
//! SPIRV-Tools archives ourselves (see README, "Building").
fn main() {
    // Names the missing Debian packages (one error line) rather than a linker error.
    if !ffvk_syscheck::check() {
        return;
    }
    let dir = ffvk_syscheck::library_dir();
    println!("cargo:rustc-link-search=native={dir}");
    for lib in [
        "glslang",
        "MachineIndependent",
        "GenericCodeGen",
        "OSDependent",
        "OGLCompiler",
        "SPIRV",
        "HLSL",
        "SPIRV-Tools-opt",
        "SPIRV-Tools",
    ] {
        println!("cargo:rustc-link-lib=static={lib}");
    }
}
