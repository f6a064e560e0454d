//! glCopyPixels (GL 2.1 §4.3.3): the source rectangle of the read buffer is read back to
//! the CPU first (so overlapping source and destination copy the pixels as they were),
//! converted as glReadPixels converts RGBA (the pixel transfer applied), and drawn as
//! glDrawPixels draws: at the raster position rounded as Mesa rounds it, zoomed, through
//! the per-fragment operations. Source pixels outside the framebuffer produce no fragments
//! (GL leaves them undefined). GL_DEPTH, GL_STENCIL and GL_DEPTH_STENCIL copies are
//! `dspix.rs`'s.

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::GLenum;

/// glCopyPixels.
pub(crate) fn copy_pixels<B: Backend>(ctx: &mut GlContext<B>, rect: [i32; 4], ty: GLenum) {
    if ctx.record(|| crate::lists::ListOp::Pixel(crate::pixelmap::PixelOp::CopyPixels(rect, ty))) || ctx.in_begin() {
        return;
    }
    let [x, y, w, h] = rect;
    // Mesa's order: size, type, framebuffers, source and destination buffers, raster position.
    if w < 0 || h < 0 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    const DEPTH_STENCIL: GLenum = 0x84F9;
    if !matches!(ty, gl::COLOR | gl::DEPTH | gl::STENCIL | DEPTH_STENCIL) {
        return ctx.set_error(gl::INVALID_ENUM);
    }
    if !ctx.framebuffer_complete() || !ctx.read_framebuffer_complete() {
        return;
    }
    if ty == gl::COLOR && !(ctx.reads_color() && ctx.draws_color()) {
        return ctx.set_error_why(gl::INVALID_OPERATION, format_args!("no colour read or draw buffer"));
    }
    // Depth, stencil, depth-stencil: `dspix.rs`.
    if ty != gl::COLOR {
        return crate::dspix::copy_pixels(ctx, rect, ty);
    }
    if !ctx.raster_pos.valid || w == 0 || h == 0 {
        return;
    }
    let (tw, th) = ctx.read_size();
    let clip = |v: i32, n: i32, size: u32| {
        let lo = i64::from(v).clamp(0, i64::from(size));
        let hi = (i64::from(v) + i64::from(n)).clamp(0, i64::from(size));
        (lo, hi)
    };
    let ((x0, x1), (y0, y1)) = (clip(x, w, tw), clip(y, h, th));
    if x1 <= x0 || y1 <= y0 || ctx.lost {
        return;
    }
    // Within the framebuffer: i32 and usize are exact.
    let src = [x0 as i32, y0 as i32, (x1 - x0) as i32, (y1 - y0) as i32];
    ctx.sync_read_target();
    let px = match ctx.backend.read_rgba8(&mut ctx.list, src) {
        Ok(px) => px,
        Err(e) => {
            ctx.list.reset();
            return ctx.backend_result(Err(e));
        }
    };
    ctx.list.reset();
    let transfer = ctx.raster.pixel.color_transfer();
    let imaging = crate::imaging::pipeline::active(ctx);
    let mut rgba: Vec<[f32; 4]> = px
        .chunks_exact(4)
        .map(|p| {
            let c = [0, 1, 2, 3].map(|i| f32::from(p[i]) / 255.0);
            let c = transfer.map_or(c, |t| t.apply(c));
            if imaging {
                c
            } else {
                c.map(|v| v.clamp(0.0, 1.0))
            }
        })
        .collect();
    // GL_ARB_imaging's stages (`imaging/pipeline.rs`); a sink draws nothing.
    let (mut sw, mut sh) = (src[2] as usize, src[3] as usize);
    if imaging {
        let Some((w, h, out)) = crate::imaging::pipeline::run(ctx, (sw, sh, rgba)) else { return };
        (sw, sh) = (w, h);
        rgba = out.into_iter().map(|c| c.map(|v| v.clamp(0.0, 1.0))).collect();
    }
    // Convolution's REDUCE may leave nothing to draw.
    if sw == 0 || sh == 0 {
        return;
    }
    let zoom = ctx.raster.pixel.mode.zoom;
    let [rx, ry, _] = ctx.raster_pos.window;
    // The clipped-off part of the source moves the image as it would have been drawn.
    let origin = [rx.round() + (x0 - i64::from(x)) as f32 * zoom[0], ry.round() + (y0 - i64::from(y)) as f32 * zoom[1]];
    crate::drawpix::draw_colors(ctx, origin, zoom, sw, sh, &rgba);
}
