//! Framebuffer reads: glCopyTexImage2D, glCopyTexSubImage2D (recorded as GPU copies) and
//! glReadPixels. Source rectangles use GL's lower-left origin and are clipped to the
//! framebuffer; texels outside the source stay undefined as GL says (ffvk: unchanged).

use crate::cmd::Cmd;
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::pixels::{self, BaseFormat};
use crate::texcalls::{active_object, auto_mipmap, check_level, define_level};
use crate::texture::{image_target_of, Level, MAX_LEVELS};
use crate::GLenum;

/// The read framebuffer's `[x, y, w, h]` as RGBA floats in [0, 1], bottom row first; pixels
/// outside the framebuffer are 0. None after a backend error (recorded) — the CPU copies of
/// the imaging subset (glCopyColorTable, glCopyConvolutionFilter, convolved glCopyTexImage).
pub(crate) fn read_rect_rgba<B: Backend>(ctx: &mut GlContext<B>, [x, y, w, h]: [i32; 4]) -> Option<Vec<[f32; 4]>> {
    let (wu, hu) = (w.max(0) as usize, h.max(0) as usize);
    let mut out = vec![[0.0f32; 4]; wu * hu];
    ctx.sync_read_target();
    let Some(((dx, dy), src)) = clip(ctx.read_size(), [x, y, w, h]).filter(|_| !ctx.lost) else { return Some(out) };
    // A 16-bit colour buffer at its precision (`fbowide.rs`).
    if let Some((px, _)) = ctx.read_wide_rect(src) {
        let sw = src[2] as usize;
        for (i, p) in px.iter().enumerate() {
            out[(i / sw + dy as usize) * wu + i % sw + dx as usize] = p.map(|v| f32::from(v) / 65535.0);
        }
        return Some(out);
    }
    let read = ctx.backend.read_rgba8(&mut ctx.list, src);
    ctx.list.reset();
    match read {
        Ok(px) => {
            let sw = src[2] as usize;
            for (i, p) in px.chunks_exact(4).enumerate() {
                out[(i / sw + dy as usize) * wu + i % sw + dx as usize] = [0, 1, 2, 3].map(|j| f32::from(p[j]) / 255.0);
            }
            Some(out)
        }
        Err(e) => {
            ctx.backend_result(Err(e));
            None
        }
    }
}

/// Clips a source rect against the framebuffer; returns (dst offset delta, clipped rect).
/// In i64: a corner near 2^31 plus the size must not overflow.
pub(crate) fn clip(fb: (u32, u32), [x, y, w, h]: [i32; 4]) -> Option<((u32, u32), [i32; 4])> {
    let [x, y, w, h] = [x, y, w, h].map(i64::from);
    let (x0, y0) = (x.max(0), y.max(0));
    let (x1, y1) = ((x + w).min(i64::from(fb.0)), (y + h).min(i64::from(fb.1)));
    // Every value below is within [0, fb size] or a size below it, so the casts are exact.
    (x1 > x0 && y1 > y0)
        .then(|| (((x0 - x) as u32, (y0 - y) as u32), [x0 as i32, y0 as i32, (x1 - x0) as i32, (y1 - y0) as i32]))
}

/// glCopyTexImage2D, or glCopyTexImage1D (`one_d`, height 1).
pub(crate) fn copy_tex_image_2d<B: Backend>(
    ctx: &mut GlContext<B>,
    one_d: bool,
    target: GLenum,
    level: i32,
    internal: GLenum,
    rect: [i32; 4],
    border: i32,
) {
    let op = if one_d { crate::lists::ListOp::CopyTexImage1D } else { crate::lists::ListOp::CopyTexImage2D };
    if ctx.record(|| op(target, level, internal, rect, border)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    if image_target_of(target, one_d).is_none() {
        return ctx.set_error(gl::INVALID_ENUM);
    }
    let rect_target = crate::texrect::is_rect_image(target);
    if level < 0 || level as usize >= MAX_LEVELS || (rect_target && level != 0) {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    // Mesa's order: target, level, the read framebuffer's completeness, then the rest.
    if !ctx.read_framebuffer_complete() {
        return;
    }
    if !(0..=1).contains(&border) || (rect_target && border != 0) {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    if crate::depthtex::is_depth_internal(internal as i32) {
        return crate::shadow::copy_tex_image(ctx, one_d, target, level, internal as i32, rect, border);
    }
    // GL 2.1: internalformat may not be 1, 2, 3 or 4 here.
    let base = match internal {
        1..=4 => None,
        f => BaseFormat::from_internal(f as i32),
    };
    let Some(base) = base else { return ctx.set_error(gl::INVALID_ENUM) };
    if !ctx.reads_color() {
        // glReadBuffer(NONE): no colour source.
        return ctx.set_error(gl::INVALID_OPERATION);
    }
    let [_, _, w, h] = rect;
    // Mesa's size check counts the border.
    if w < 2 * border || h < if one_d { 1 } else { 2 * border } {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    // Mesa (gallium) keeps no texture borders: it strips them, copying the inner
    // rectangle into a border-less image (the border texels are dropped).
    let rect = if one_d {
        [rect[0] + border, rect[1], w - 2 * border, h]
    } else {
        [rect[0] + border, rect[1] + border, w - 2 * border, h - 2 * border]
    };
    let [_, _, w, h] = rect;
    // Convolution (ARB_imaging): the convolved (REDUCE: smaller) copy as a glTexImage.
    let again = |ctx: &mut GlContext<B>, size, px: &[u8]| {
        let f = (gl::RGBA, gl::FLOAT);
        crate::texcalls::tex_image_2d(ctx, one_d, target, level, internal as i32, size, 0, f.0, f.1, Some(px))
    };
    if crate::imaging::convolution_calls::copy_tex_image(ctx, one_d, rect, again) || transferred_copy(ctx, rect, again)
    {
        return;
    }
    let (t, face) = match check_level(target, level, w, h, 0) {
        Ok(v) => v,
        Err(e) => return ctx.set_error(e),
    };
    let lvl = (w > 0 && h > 0).then_some(Level {
        width: w as u32,
        height: h as u32,
        depth: 1,
        base,
        internal: internal as i32,
    });
    let Some(id) = define_level(ctx, t, face, level as usize, lvl) else { return };
    crate::pixels::report_storage(ctx, internal as i32);
    ctx.sync_read_target();
    if let Some((delta, src)) = clip(ctx.read_size(), rect) {
        ctx.list.cmds.push(Cmd::CopyTex { id, face: face as u32, level: level as u32, offset: delta, src, base });
    }
    auto_mipmap(ctx, t, level as usize);
}

/// glCopyTexSubImage2D, or glCopyTexSubImage1D (`one_d`, height 1).
pub(crate) fn copy_tex_sub_image_2d<B: Backend>(
    ctx: &mut GlContext<B>,
    one_d: bool,
    target: GLenum,
    level: i32,
    (xo, yo): (i32, i32),
    rect: [i32; 4],
) {
    let op = if one_d { crate::lists::ListOp::CopyTexSubImage1D } else { crate::lists::ListOp::CopyTexSubImage2D };
    if ctx.record(|| op(target, level, (xo, yo), rect)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    let Some((t, face)) = image_target_of(target, one_d) else { return ctx.set_error(gl::INVALID_ENUM) };
    let [_, _, w, h] = rect;
    // Mesa checks the read framebuffer right after the target.
    if !ctx.read_framebuffer_complete() {
        return;
    }
    if level < 0 || level as usize >= MAX_LEVELS {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    ctx.sync_read_target();
    let fb = ctx.read_size();
    let Some(obj) = active_object(ctx, t) else { return ctx.set_error(gl::INVALID_OPERATION) };
    let Some(l) = obj.level(face, level as usize).copied() else { return ctx.set_error(gl::INVALID_OPERATION) };
    if w < 0 || h < 0 || xo < 0 || yo < 0 || xo + w > l.width as i32 || yo + h > l.height as i32 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    let id = obj.id;
    if crate::depthtex::is_depth_internal(l.internal) {
        let at = (xo as u32, yo as u32);
        crate::shadow::copy_tex_sub_image(ctx, (id, face, level as u32), l.internal, at, rect);
        return auto_mipmap(ctx, t, level as usize);
    }
    if !ctx.reads_color() {
        return ctx.set_error(gl::INVALID_OPERATION);
    }
    // Convolution (ARB_imaging): the convolved (REDUCE: smaller) copy as a glTexSubImage.
    let again = |ctx: &mut GlContext<B>, size, px: &[u8]| {
        crate::texcalls::tex_sub_image_2d(ctx, one_d, target, level, (xo, yo), size, gl::RGBA, gl::FLOAT, px)
    };
    if crate::imaging::convolution_calls::copy_tex_image(ctx, one_d, rect, again) || transferred_copy(ctx, rect, again)
    {
        return;
    }
    if let Some(((dx, dy), src)) = clip(fb, rect) {
        let offset = (xo as u32 + dx, yo as u32 + dy);
        ctx.list.cmds.push(Cmd::CopyTex { id, face: face as u32, level: level as u32, offset, src, base: l.base });
    }
    auto_mipmap(ctx, t, level as usize);
}

/// glCopyTexImage*/glCopyTexSubImage* where the pixel transfer is not the identity
/// (scale and bias, MAP_COLOR, the imaging stages): GL takes the copy "exactly as if"
/// by glCopyPixels, through the transfer, then as glTexImage converts it (GL 2.1
/// §3.8.2), so `rect` of the read buffer is read back and handed to `call` (glTexImage
/// or glTexSubImage of RGBA floats, unpacked with the default store) whose unpack applies
/// the transfer once. False when the transfer is the identity (the GPU copies) or `rect`
/// is empty.
fn transferred_copy<B: Backend>(
    ctx: &mut GlContext<B>,
    rect: [i32; 4],
    call: impl FnOnce(&mut GlContext<B>, (i32, i32), &[u8]),
) -> bool {
    let identity = ctx.raster.pixel.color_transfer().is_none() && !crate::imaging::pipeline::active(ctx);
    let [_, _, w, h] = rect;
    if identity || w <= 0 || h <= 0 {
        return false;
    }
    let Some(img) = read_rect_rgba(ctx, rect) else { return true };
    let bytes: Vec<u8> = img.iter().flatten().flat_map(|v| v.to_ne_bytes()).collect();
    let store = ctx.textures.unpack;
    ctx.textures.unpack = pixels::PixelStore { alignment: 1, ..pixels::PixelStore::default() };
    ctx.unrecorded(|ctx| call(ctx, (w, h), &bytes));
    ctx.textures.unpack = store;
    true
}

/// glReadPixels.
pub(crate) fn read_pixels<B: Backend>(ctx: &mut GlContext<B>, rect: [i32; 4], format: GLenum, ty: GLenum) -> Vec<u8> {
    if !read_checks(ctx, rect, format, ty) {
        return Vec::new();
    }
    read_checked(ctx, rect, format, ty)
}

/// glReadPixels' checks before it reads, in Mesa's order: Begin/End, the size, the read
/// framebuffer, then the format and type and the buffer they need; false when one failed
/// (recorded).
pub(crate) fn read_checks<B: Backend>(ctx: &mut GlContext<B>, rect: [i32; 4], format: GLenum, ty: GLenum) -> bool {
    if ctx.in_begin() {
        return false;
    }
    let [_, _, w, h] = rect;
    if w < 0 || h < 0 {
        ctx.set_error(gl::INVALID_VALUE);
        return false;
    }
    // Mesa checks the read framebuffer before the format and type.
    if !ctx.read_framebuffer_complete() {
        return false;
    }
    // Depth, stencil and packed depth-stencil reads (`readdepth.rs`).
    if crate::readdepth::takes(format, ty) {
        return crate::readdepth::read_checks(ctx, format, ty);
    }
    if let Err(e) = crate::texcalls::check_format_type(format, ty) {
        ctx.set_error(e);
        return false;
    }
    if !ctx.reads_color() {
        ctx.set_error(gl::INVALID_OPERATION);
        return false;
    }
    true
}

/// glReadPixels after [`read_checks`] passed: the packed client image, each element's
/// bytes reversed under PACK_SWAP_BYTES (GL 2.1 §4.3.2).
pub(crate) fn read_checked<B: Backend>(ctx: &mut GlContext<B>, rect: [i32; 4], format: GLenum, ty: GLenum) -> Vec<u8> {
    let image = read_in_host_order(ctx, rect, format, ty);
    crate::packed::swapped(ctx.raster.pixel.swap_bytes[1], &image, ty).unwrap_or(image)
}

fn read_in_host_order<B: Backend>(ctx: &mut GlContext<B>, rect: [i32; 4], format: GLenum, ty: GLenum) -> Vec<u8> {
    if crate::readdepth::takes(format, ty) {
        return crate::readdepth::read_pixels(ctx, rect, format, ty);
    }
    let [_, _, w, h] = rect;
    let (wu, hu) = (w as usize, h as usize);
    // The result is the caller's buffer GL would write into: sized by the program, so
    // bounded and fallible (OUT_OF_MEMORY, no effect) like every such allocation.
    let packed = pixels::image_size(&ctx.textures.pack, wu, hu, format, ty);
    let fits = packed.is_some_and(|n| n <= crate::alloc::MAX_CLIENT_BYTES);
    let Some(mut rgba) =
        wu.checked_mul(hu).and_then(|n| n.checked_mul(4)).filter(|_| fits).and_then(crate::alloc::try_zeroed)
    else {
        ctx.set_error(gl::OUT_OF_MEMORY);
        return Vec::new();
    };
    ctx.sync_read_target();
    // A 16-bit colour buffer reads at 16 bits (`fbowide.rs`).
    if let Some(out) = crate::fbowide::read_pixels(ctx, rect, format, ty) {
        return out;
    }
    // After a device loss the backend is not called: the read returns zeros, silently.
    if let Some(((dx, dy), src)) = clip(ctx.read_size(), rect).filter(|_| !ctx.lost) {
        match ctx.backend.read_rgba8(&mut ctx.list, src) {
            Ok(px) => {
                let sw = src[2] as usize;
                for row in 0..src[3] as usize {
                    let from = row * sw * 4;
                    let to = ((row + dy as usize) * wu + dx as usize) * 4;
                    rgba[to..to + sw * 4].copy_from_slice(&px[from..from + sw * 4]);
                }
            }
            Err(e) => {
                ctx.list.reset();
                ctx.backend_result(Err(e));
            }
        }
        ctx.list.reset();
    }
    if let Some(base) = ctx.read_color_base() {
        crate::readbase::remap(base, &mut rgba);
    }
    // GL_ARB_imaging's stages (`imaging/pipeline.rs`); a sink returns nothing.
    if crate::imaging::pipeline::active(ctx) {
        return crate::imaging::pipeline::read_pixels(ctx, (wu, hu), format, ty, &rgba).unwrap_or_default();
    }
    pixels::pack_from_rgba8_with(&ctx.textures.pack, ctx.raster.pixel.color_transfer(), wu, hu, format, ty, &rgba)
        .unwrap_or_else(|| {
            ctx.set_error(gl::OUT_OF_MEMORY);
            Vec::new()
        })
}
