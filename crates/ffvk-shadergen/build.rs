//! Debian's static shaderc archive lacks glslang: link Debian's glslang and
//! SPIRV-Tools archives ourselves (see README, "Building").
//!
//! Without those packages shaderc-sys falls back to building shaderc from source and
//! panics ("couldn't find required command: cmake"). This script has no build
//! dependencies, so cargo runs it long before shaderc-sys's (which waits for the cmake,
//! cc, pkg-config and roxmltree crates), and a build that fails here stops before that
//! panic: the user sees one line naming the packages.
use std::path::Path;

/// Debian package of each archive we link (shaderc's own comes through shaderc-sys).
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
        return;
    }
    println!("cargo:rustc-link-search=native={dir}");
    for (lib, _) in &ARCHIVES[1..] {
        println!("cargo:rustc-link-lib=static={lib}");
    }
}
