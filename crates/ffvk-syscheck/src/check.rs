// The check itself, shared by this crate's build script (`include!`) and its library (for
// ffvk-shadergen's build script, which runs it again before linking the archives).

/// Debian package of each static archive ffvk links.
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
