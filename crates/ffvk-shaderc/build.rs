//! Links Debian's libshaderc and the glslang / SPIRV-Tools archives it needs, or stops the
//! build with one error line naming the missing Debian packages.
//!
//! Why not the `shaderc` crate: its build script (shaderc-sys) falls back to building
//! shaderc from source when it finds no library, and then panics without cmake instead of
//! naming the packages; and Debian's `libshaderc.so` is under-linked (glslang's symbols are
//! undefined without a NEEDED entry), so only the static archives link. Doing both here, in
//! the one build script that links shaderc, leaves no other script to race.

/// Each static archive linked, in link order (dependents first), with its Debian package.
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

/// The directory searched: `SHADERC_LIB_DIR`, else Debian's multiarch library directory.
fn lib_dir() -> String {
    std::env::var("SHADERC_LIB_DIR").unwrap_or_else(|_| "/usr/lib/x86_64-linux-gnu".into())
}

/// Paths of the archives in `dir`.
fn archive_paths(dir: &str) -> Vec<std::path::PathBuf> {
    ARCHIVES.iter().map(|(lib, _)| std::path::Path::new(dir).join(format!("lib{lib}.a"))).collect()
}

/// The Debian packages whose archives are missing from `dir` (each named once).
fn missing_packages(dir: &str) -> Vec<&'static str> {
    let mut missing: Vec<&str> =
        ARCHIVES.iter().zip(archive_paths(dir)).filter(|(_, p)| !p.exists()).map(|((_, pkg), _)| *pkg).collect();
    missing.dedup();
    missing
}

/// The one line a build prints when packages are missing.
fn error_line(dir: &str, missing: &[&str]) -> String {
    format!(
        "ffvk needs shaderc and glslang: install the Debian packages {} \
         (apt-get install libshaderc-dev glslang-dev spirv-tools), or point SHADERC_LIB_DIR \
         at a directory with their static libraries (now: {dir})",
        missing.join(" ")
    )
}

/// Prints the build-script lines: rerun when the directory or an archive changes (a
/// missing path makes cargo run the check on every build), and the error when packages
/// are missing. Returns whether everything was found.
fn run_check() -> bool {
    let dir = lib_dir();
    println!("cargo:rerun-if-env-changed=SHADERC_LIB_DIR");
    for p in archive_paths(&dir) {
        println!("cargo:rerun-if-changed={}", p.display());
    }
    let missing = missing_packages(&dir);
    if !missing.is_empty() {
        println!("cargo::error={}", error_line(&dir, &missing));
    }
    missing.is_empty()
}

fn main() {
    if !run_check() {
        return;
    }
    println!("cargo:rustc-link-search=native={}", lib_dir());
    for (lib, _) in ARCHIVES {
        println!("cargo:rustc-link-lib=static={lib}");
    }
    // glslang and SPIRV-Tools are C++.
    println!("cargo:rustc-link-lib=dylib=stdc++");
}
