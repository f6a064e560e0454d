//! Display-list ops, glPopAttrib groups and glGet chain of the small state calls: colour
//! index (`index.rs`), glRasterPos4/glWindowPos3 (`rasterpos.rs`), texture priorities
//! (`residency.rs`), glDrawBuffers and glSampleCoverage (`drawbufs.rs`), the client
//! attribute stack (`clientattrib.rs`) and the imaging subset (`imaging.rs`).

use crate::context::{Backend, GlContext};
use crate::lists::ListOp;
use crate::state::Raster;
use crate::{GLbitfield, GLenum, Gl};

/// The compiled calls of these modules.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum MoreOp {
    /// glIndex*.
    Index(f32),
    /// glClearIndex.
    ClearIndex(f32),
    /// glIndexMask.
    IndexMask(u32),
    /// glRasterPos4* with w != 1.
    RasterPos4([f32; 4]),
    /// glWindowPos3*.
    WindowPos3([f32; 3]),
    /// glPrioritizeTextures (n as given, names and priorities).
    Prioritize(i32, Vec<u32>, Vec<f32>),
    /// glSampleCoverage.
    SampleCoverage(f32, bool),
    /// glDrawBuffers (n as given, buffers).
    DrawBuffers(i32, Vec<GLenum>),
    /// glBindSampler, glSamplerParameter* (`samplers.rs`).
    Sampler(crate::samplers::SamplerOp),
    /// glBlitFramebuffer (`blit.rs`).
    Blit(crate::blit::Blit),
    /// GL_ARB_imaging's compiled calls (`imaging/`).
    Imaging(crate::imaging::ImagingOp),
}

impl From<MoreOp> for ListOp {
    fn from(op: MoreOp) -> Self {
        ListOp::More(op)
    }
}

/// Replays one recorded op.
pub(crate) fn replay<B: Backend>(ctx: &mut GlContext<B>, op: &MoreOp) {
    match op {
        MoreOp::Index(c) => ctx.index_f(*c),
        MoreOp::ClearIndex(c) => ctx.clear_index(*c),
        MoreOp::IndexMask(m) => ctx.index_mask(*m),
        MoreOp::RasterPos4([x, y, z, w]) => ctx.raster_pos4f(*x, *y, *z, *w),
        MoreOp::WindowPos3([x, y, z]) => ctx.window_pos3f(*x, *y, *z),
        MoreOp::Prioritize(n, t, p) => ctx.prioritize_textures(*n, t, p),
        MoreOp::SampleCoverage(v, i) => ctx.sample_coverage(*v, *i),
        MoreOp::DrawBuffers(n, b) => ctx.draw_buffers(*n, b),
        MoreOp::Sampler(op) => crate::samplers::replay(ctx, op),
        MoreOp::Blit(b) => crate::blit::blit_framebuffer(ctx, *b),
        MoreOp::Imaging(op) => crate::imaging::replay(ctx, op),
    }
}

/// The glPopAttrib part of this state: the index clear value and write mask
/// (COLOR_BUFFER_BIT) and sample coverage (MULTISAMPLE_BIT); the raster position and the
/// current index come back with CURRENT_BIT in `attrib.rs`.
pub(crate) fn pop<B: Backend>(ctx: &mut GlContext<B>, mask: GLbitfield, s: &Raster) {
    use crate::consts as gl;
    if mask & gl::COLOR_BUFFER_BIT != 0 {
        ctx.raster.index = s.index;
    }
    if mask & gl::MULTISAMPLE_BIT != 0 {
        ctx.raster.coverage = s.coverage;
    }
    if mask & gl::PIXEL_MODE_BIT != 0 {
        ctx.raster.imaging.pop(&s.imaging);
    }
}

/// The glGet values of these modules (None: not one of them).
pub(crate) fn get<B: Backend>(ctx: &GlContext<B>, pname: GLenum) -> Option<Vec<f32>> {
    crate::index::get(ctx, pname)
        .or_else(|| crate::rasterpos::get(ctx, pname))
        .or_else(|| crate::drawbufs::get(ctx, pname))
        .or_else(|| crate::clientattrib::get(ctx, pname))
        .or_else(|| crate::samplers::get_state(ctx, pname))
        .or_else(|| crate::imaging::get(ctx, pname))
}
