//! Fixed-function state key → GLSL (templates in `glsl/`, specialised by `#define`s) →
//! SPIR-V through shaderc, with a module cache. Pure: knows nothing about Vulkan objects.
#![warn(missing_docs)]

mod compile;
mod key;

pub use compile::{source, ShaderCompiler, ShaderError, Stage};
pub use key::{EnvAlpha, EnvColor, LightKey, ShaderKey, Target, TexGen, UnitKey, MAX_LIGHTS, MAX_UNITS};
