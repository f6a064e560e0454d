//! The pipeline key of a draw. The shader key halves are derived in [`ffvk_gl::key`];
//! derivation happens once per distinct `DrawState` (shared by `Arc` between draws), so
//! redundant GL calls cost a pointer comparison.

use ffvk_gl::cmd::{DrawState, Prim, RasterState};
use ffvk_gl::key;
pub use ffvk_gl::key::lower_env;
use ffvk_shadergen::ShaderKey;

/// A pipeline: program plus fixed raster state plus topology.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PipelineKey {
    /// Program.
    pub shader: ShaderKey,
    /// Raster state.
    pub raster: RasterState,
    /// Primitive class.
    pub prim: Prim,
    /// The render target has a depth attachment.
    pub depth: bool,
    /// The render target has a stencil attachment.
    pub stencil: bool,
}

/// The program key of a draw: both halves, derived in [`ffvk_gl::key`] beside the state.
pub fn shader_key(s: &DrawState, prim: Prim) -> ShaderKey {
    ShaderKey { vs: key::vertex_key(s, prim), fs: key::fragment_key_for(s, prim) }
}
