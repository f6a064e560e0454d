//! Nothing to call: this crate's build script checks that Debian's shaderc, glslang and
//! SPIRV-Tools archives are installed (one error line naming the missing packages
//! otherwise). It has no dependencies and the ffvk crates depend on it, so cargo runs it
//! early, before shaderc-sys's build script would try to build shaderc from source.
//!
//! Why a user's crate needs no `SHADERC_LIB_DIR` (which this repository's
//! `.cargo/config.toml` sets): without it shaderc-sys asks pkg-config for `shaderc`
//! (Debian's `shaderc.pc` points at `/usr/lib/x86_64-linux-gnu`) and, with the
//! `prefer-static-linking` feature that `ffvk-shadergen` enables, links
//! `libshaderc_combined.a` from there; `ffvk-shadergen`'s build script links glslang and
//! SPIRV-Tools from the same directory by default. Only when the archives are missing does
//! shaderc-sys fall back to building shaderc from source (and fail without cmake).
#![no_std]
