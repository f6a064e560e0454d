//! glRasterPos, glWindowPos and glDrawPixels.
//!
//! DrawPixels writes the converted image straight into the colour buffer at the raster
//! position (pixel zoom 1); fragment operations (depth test, texturing) are not applied
//! to its fragments, which covers how legacy programs put images on screen.

use glam::Vec4;

use crate::cmd::Cmd;
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::pixels::{self, BaseFormat};
use crate::GLenum;

/// glRasterPos4f: object → window coordinates through the current matrices.
pub(crate) fn raster_pos<B: Backend>(ctx: &mut GlContext<B>, p: Vec4) {
    if ctx.record(|| crate::rasterpos::list_op(p)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    let eye = ctx.transform.modelview.top() * p;
    let clip = ctx.transform.projection.top() * eye;
    // User clip planes clip the raster position too (GL 2.1 §2.13).
    let inside = clip.x.abs() <= clip.w
        && clip.y.abs() <= clip.w
        && clip.z.abs() <= clip.w
        && clip.w > 0.0
        && crate::clip::keeps(&ctx.raster.clip, eye);
    ctx.raster_pos.valid = inside;
    if !inside {
        // GL leaves the position undefined; Mesa (llvmpipe) keeps the previous one.
        return;
    }
    let ndc = clip.truncate() / clip.w;
    let [vx, vy, vw, vh] = ctx.transform.viewport;
    let [n, f] = ctx.transform.depth_range;
    ctx.raster_pos.window = [
        vx as f32 + (ndc.x + 1.0) * vw as f32 / 2.0,
        vy as f32 + (ndc.y + 1.0) * vh as f32 / 2.0,
        n + (ndc.z + 1.0) * (f - n) / 2.0,
    ];
    // GL 2.1 §2.13: w is the clip w; the distance is the eye coordinates' length.
    (ctx.raster_pos.clip_w, ctx.raster_pos.distance) = (clip.w, eye.truncate().length());
    crate::feedback::note_raster_pos(ctx, Some(p));
}

/// glWindowPos2i.
pub(crate) fn window_pos2i<B: Backend>(ctx: &mut GlContext<B>, x: i32, y: i32) {
    if ctx.record(|| crate::lists::ListOp::WindowPos(x, y)) {
        return;
    }
    window_pos(ctx, x as f32, y as f32)
}

/// glWindowPos2f.
pub(crate) fn window_pos<B: Backend>(ctx: &mut GlContext<B>, x: f32, y: f32) {
    if ctx.in_begin() {
        return;
    }
    crate::rasterpos::set_window(ctx, x, y, 0.0)
}

/// glDrawPixels.
pub(crate) fn draw_pixels<B: Backend>(ctx: &mut GlContext<B>, w: i32, h: i32, format: GLenum, ty: GLenum, px: &[u8]) {
    let unpack = ctx.textures.unpack;
    if ctx.record(|| {
        crate::lists::ListOp::DrawPixels(Box::new(crate::lists::TexImageOp {
            target: 0,
            level: 0,
            internal_or_x: 0,
            border_or_y: 0,
            size: (w, h),
            format,
            ty,
            pixels: Some(px.to_vec()),
            unpack,
        }))
    }) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    if w < 0 || h < 0 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    // Mesa finds no destination colour buffer in an incomplete framebuffer: INVALID_OPERATION
    // (not INVALID_FRAMEBUFFER_OPERATION), checked before format and type and before the
    // raster position.
    if ctx.fbo.bound != 0 && ctx.capture.is_none() && ctx.fbo_status() != gl::FRAMEBUFFER_COMPLETE {
        return ctx.set_error(gl::INVALID_OPERATION);
    }
    if let Err(e) = crate::texcalls::check_format_type(format, ty) {
        return ctx.set_error_why(e, format_args!("{}", crate::texcalls::format_type_reason(format, ty)));
    }
    // GL_SELECT / GL_FEEDBACK: a hit or DRAW_PIXEL_TOKEN at a valid raster position.
    if !ctx.raster_pos.valid || crate::feedback::pixel_token(ctx, gl::DRAW_PIXEL_TOKEN) || w == 0 || h == 0 {
        return;
    }
    let (wu, hu) = (w as usize, h as usize);
    let need = pixels::image_size(&ctx.textures.unpack, wu, hu, format, ty).unwrap_or(usize::MAX);
    if px.len() < need {
        return ctx
            .set_error_why(gl::INVALID_OPERATION, format_args!("pixel slice has {} bytes, {need} needed", px.len()));
    }
    let rgba = pixels::unpack_to_storage(&ctx.textures.unpack, wu, hu, format, ty, px, BaseFormat::Rgba);
    // The first pixel whose centre lies inside the image rectangle, rounded as Mesa's
    // IROUND does (floor would shift an image at x = 3.99998 by a whole pixel).
    let [x, y, _] = ctx.raster_pos.window;
    let (x, y) = ((x + 0.5).floor() as i32, (y + 0.5).floor() as i32);
    if !ctx.framebuffer_complete() || !ctx.draws_color() {
        return;
    }
    if ctx.raster.stencil.enabled || ctx.raster.buffers.logic_enabled {
        ctx.report(format_args!(
            "glDrawPixels: the stencil test and the logic op are not applied to its fragments (written as they are)"
        ));
    }
    ctx.sync_target();
    ctx.list.cmds.push(Cmd::DrawPixels { x, y, w: w as u32, h: h as u32, data: rgba });
}
