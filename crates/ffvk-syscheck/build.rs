//! Checks that the Debian archives ffvk links are installed (ffvk-shadergen's build
//! script links glslang and SPIRV-Tools; shaderc-sys links shaderc); the check is
//! `src/check.rs`.
//!
//! Without those packages shaderc-sys falls back to building shaderc from source and
//! panics ("couldn't find required command: cmake"). Cargo offers no way to run a build
//! script before another crate's: shaderc-sys's script waits only for its own build
//! dependencies (`cmake`, `roxmltree`), and nothing of ours can be one. This crate has no
//! dependencies and many dependents, so cargo's scheduler runs its script first (it needs
//! only this script compiled, shaderc-sys's needs two crates and its script), and a build
//! that fails here starts no new jobs: shaderc-sys's script does not run and the user sees
//! the one line naming the packages. docs/ARCHITECTURE.md ("Building without the system
//! packages") lists what the user sees in each case.

include!("src/check.rs");

fn main() {
    run_check();
}
