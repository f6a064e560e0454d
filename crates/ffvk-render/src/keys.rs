//! The pipeline key of a draw. The shader key halves are derived in [`ffvk_gl::key`];
//! derivation happens once per distinct `DrawState` (shared by `Arc` between draws), so
//! redundant GL calls cost a pointer comparison.

use ffvk_gl::cmd::{DrawState, Prim, RasterState};
use ffvk_gl::enums::FrontFace;
use ffvk_gl::key;
pub use ffvk_gl::key::lower_env;
use ffvk_shadergen::ShaderKey;
use ffvk_vk::vk;

use crate::conv;

/// A pipeline: program plus fixed raster state plus topology.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PipelineKey {
    /// Program.
    pub shader: ShaderKey,
    /// Raster state (`baked_raster`: cull mode and front face are dynamic).
    pub raster: RasterState,
    /// Primitive class.
    pub prim: Prim,
    /// The render target has a depth attachment.
    pub depth: bool,
    /// The render target has a stencil attachment.
    pub stencil: bool,
    /// Format of the colour attachment (a pipeline names it): R8G8B8A8, or B8G8R8A8 for
    /// a window's framebuffer (`target.rs`). One field for every colour format a target
    /// can have.
    pub color_format: vk::Format,
    /// Format of the target's depth/stencil image (`UNDEFINED` without one): depth-only
    /// renderbuffers are stencil-less (`Target::depth_only_format`), the others combined.
    pub ds_format: vk::Format,
}

/// The raster state a pipeline bakes: `r` without cull mode and front face, which every
/// pipeline takes as dynamic state (`Facing`, set per draw where it changes), so draws
/// that differ only in glCullFace / glFrontFace / GL_CULL_FACE share one pipeline.
pub(crate) fn baked_raster(mut r: RasterState) -> RasterState {
    r.cull = None;
    r.front_face = FrontFace::Ccw;
    r
}

/// Cull mode and front face of a draw, in Vulkan terms: the dynamic state a pipeline
/// leaves out of its key. `gl_FrontFacing` follows the front face set here, so two-sided
/// lighting keeps GL's meaning.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Facing {
    /// Cull mode (NONE for lines and points: GL culls polygons only).
    pub cull: vk::CullModeFlags,
    /// Front face.
    pub front: vk::FrontFace,
}

impl Facing {
    /// The facing of a draw of `prim` under `r`.
    pub(crate) fn of(r: &RasterState, prim: Prim) -> Facing {
        let cull = if prim == Prim::Triangles { conv::cull(r.cull) } else { vk::CullModeFlags::NONE };
        Facing { cull, front: conv::front_face(r.front_face) }
    }
}

/// The program key of a draw: both halves, derived in [`ffvk_gl::key`] beside the state.
pub fn shader_key(s: &DrawState, prim: Prim) -> ShaderKey {
    ShaderKey { vs: key::vertex_key(s, prim), fs: key::fragment_key_for(s, prim) }
}
