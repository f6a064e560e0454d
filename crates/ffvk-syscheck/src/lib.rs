//! Nothing to call: this crate's build script checks that Debian's shaderc, glslang and
//! SPIRV-Tools archives are installed (one error line naming the missing packages
//! otherwise) and links glslang and SPIRV-Tools, which Debian's `libshaderc_combined.a`
//! lacks. It has no dependencies, so cargo can run it early; `ffvk-shadergen` and the crates
//! above it depend on it.
#![no_std]
