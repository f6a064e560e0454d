//! glRasterPos4* and glWindowPos3* (GL 2.1 §2.13, §2.13.1; glRasterPos2/3 and glWindowPos2
//! are in `drawpix.rs`), and the raster-position glGet values.

use glam::Vec4;

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::lists::ListOp;
use crate::statemore::MoreOp;
use crate::GLenum;

/// The list op of a glRasterPos: the three-component form when w is 1.
pub(crate) fn list_op(p: Vec4) -> ListOp {
    if p.w == 1.0 {
        ListOp::RasterPos([p.x, p.y, p.z])
    } else {
        ListOp::More(MoreOp::RasterPos4(p.to_array()))
    }
}

/// glWindowPos3f: the window position as given, z mapped through the depth range after
/// clamping to [0, 1]; always valid; clip w 1 and distance 0 (Mesa; measured on llvmpipe).
pub(crate) fn window_pos3f<B: Backend>(ctx: &mut GlContext<B>, x: f32, y: f32, z: f32) {
    if ctx.record(|| ListOp::More(MoreOp::WindowPos3([x, y, z]))) || ctx.in_begin() {
        return;
    }
    set_window(ctx, x, y, z)
}

/// The state write of every glWindowPos form (outside glBegin/glEnd).
pub(crate) fn set_window<B: Backend>(ctx: &mut GlContext<B>, x: f32, y: f32, z: f32) {
    let [n, f] = ctx.transform.depth_range;
    let z = n + crate::raster::clamp01(z) * (f - n);
    let rp = &mut ctx.raster_pos;
    rp.window = [x, y, z];
    rp.w = 1.0;
    rp.valid = true;
    crate::drawpix::latch_current(ctx, 0.0);
    crate::feedback::note_raster_pos(ctx, None);
}

/// The raster-position glGet values (None: not one of them).
pub(crate) fn get<B: Backend>(ctx: &GlContext<B>, pname: GLenum) -> Option<Vec<f32>> {
    let rp = &ctx.raster_pos;
    match pname {
        gl::CURRENT_RASTER_POSITION => Some(vec![rp.window[0], rp.window[1], rp.window[2], rp.w]),
        gl::CURRENT_RASTER_POSITION_VALID => Some(vec![rp.valid as u32 as f32]),
        gl::CURRENT_RASTER_COLOR => Some(rp.color.to_vec()),
        gl::CURRENT_RASTER_TEXTURE_COORDS => rp.tex.get(ctx.textures.active).map(|c| c.to_vec()),
        gl::CURRENT_RASTER_DISTANCE => Some(vec![rp.distance]),
        // RGBA mode: Mesa never updates the raster index from its initial 1.
        gl::CURRENT_RASTER_INDEX => Some(vec![1.0]),
        _ => None,
    }
}
