//! Checks that the Debian archives ffvk links are installed (ffvk-shadergen's build
//! script links glslang and SPIRV-Tools; shaderc-sys links shaderc).
//!
//! Without those packages shaderc-sys falls back to building shaderc from source and
//! panics ("couldn't find required command: cmake"). Nothing can order
//! a build script before shaderc-sys's (it waits only for its own build dependencies), but
//! this crate has no dependencies and many dependents, so cargo schedules it early, and a
//! build that fails here starts no new jobs: shaderc-sys's script does not run and the user
//! sees one line naming the packages.
use std::path::Path;

/// Debian package of each archive ffvk links.
const ARCHIVES: &[(&str, &str)] = &[
    ("shaderc_combined", "libshaderc-dev"),
    ("glslang", "glslang-dev"),
    ("MachineIndependent", "glslang-dev"),
    ("GenericCodeGen", "glslang-dev"),
    ("OSDependent", "glslang-dev"),
    ("OGLCompiler", "glslang-dev"),
    ("SPIRV", "glslang-dev"),
    ("HLSL", "glslang-dev"),
    ("SPIRV-Tools-opt", "spirv-tools"),
    ("SPIRV-Tools", "spirv-tools"),
];

fn main() {
    println!("cargo:rerun-if-env-changed=SHADERC_LIB_DIR");
    let dir = std::env::var("SHADERC_LIB_DIR").unwrap_or_else(|_| "/usr/lib/x86_64-linux-gnu".into());
    let mut missing: Vec<&str> =
        ARCHIVES.iter().filter(|(lib, _)| !Path::new(&dir).join(format!("lib{lib}.a")).exists()).map(|a| a.1).collect();
    missing.dedup();
    if !missing.is_empty() {
        println!(
            "cargo::error=ffvk needs shaderc and glslang: install the Debian packages {} \
             (apt-get install libshaderc-dev glslang-dev spirv-tools), or point SHADERC_LIB_DIR \
             at a directory with their static libraries (now: {dir})",
            missing.join(" ")
        );
    }
}
