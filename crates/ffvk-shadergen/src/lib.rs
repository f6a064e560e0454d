//! Fixed-function state key → GLSL (templates in `glsl/`, specialised by `#define`s) →
//! SPIR-V through shaderc, with a module cache per stage. Pure: knows nothing about Vulkan
//! objects. The key itself is derived from the draw state in [`ffvk_gl::key`].
#![warn(missing_docs)]

mod compile;
mod key;
mod uber;

pub use compile::{source, sources_hash, ShaderCompiler, ShaderError, Stage, GLSL_VERSION};
pub use key::{
    codes, fragment_defines, vertex_defines, CombineKey, EnvAlpha, EnvColor, FragmentKey, FragmentUnitKey, LightKey,
    ShaderKey, VertexKey, VertexUnitKey, MAX_LIGHTS, MAX_UNITS,
};
pub use uber::{
    uber_covers, uber_fragment_defines, uber_structure, uber_uses_attribute, uber_vertex_defines, uber_words,
    UberWords, UBER_WORDS,
};

/// Binding of the fragment stage's uniform block (`DrawFragment` in `glsl/common.glsl`):
/// after the vertex stage's block (0) and the units' textures and polycube indexes.
pub const FRAGMENT_UNIFORM_BINDING: u32 = 1 + 2 * MAX_UNITS as u32;
