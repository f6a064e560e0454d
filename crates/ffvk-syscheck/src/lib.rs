//! Checks at build time that Debian's shaderc, glslang and SPIRV-Tools archives are
//! installed, with one error line naming the missing packages otherwise. Its own build
//! script runs the check early, before shaderc-sys's would try to build shaderc from
//! source (see `build.rs` for why that order is likely but not guaranteed); the library
//! gives the same check to ffvk-shadergen's build script, which runs it again.
//!
//! Why a user's crate needs no `SHADERC_LIB_DIR` (which this repository's
//! `.cargo/config.toml` sets): without it shaderc-sys asks pkg-config for `shaderc`
//! (Debian's `shaderc.pc` points at `/usr/lib/x86_64-linux-gnu`) and, with the
//! `prefer-static-linking` feature that `ffvk-shadergen` enables, links
//! `libshaderc_combined.a` from there; `ffvk-shadergen`'s build script links glslang and
//! SPIRV-Tools from the same directory by default. Only when the archives are missing does
//! shaderc-sys fall back to building shaderc from source (and fail without cmake).

include!("check.rs");

/// For a build script: prints `cargo:` lines (rerun triggers, and the error line naming
/// the missing Debian packages) and returns whether every archive is installed.
pub fn check() -> bool {
    run_check()
}

/// The directory holding the archives: `SHADERC_LIB_DIR`, else Debian's library directory.
pub fn library_dir() -> String {
    lib_dir()
}
