//! glReadPixels into a pixel pack buffer (GL 2.1 §4.3.2, ARB_pixel_buffer_object): while
//! GL_PIXEL_PACK_BUFFER is bound, glReadPixels' pointer is an offset into that buffer's
//! store. The checks are Mesa's (`_mesa_validate_pbo_access`), after glReadPixels' own:
//! an offset that is not a multiple of the type's size, or an image whose last pixel ends
//! past the store, is INVALID_OPERATION, and so is a mapped buffer. Only the image's pixels
//! are written: the bytes PACK_SKIP_* and PACK_ALIGNMENT step over keep what they held.

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::pixels;
use crate::texcopy::{read_checked, read_checks};
use crate::GLenum;

/// glReadPixels with `offset` as its pointer argument. Without a pack buffer bound the
/// pointer is client memory this path cannot write: the read is glReadPixels' (its errors
/// recorded), its result dropped.
pub(crate) fn read_pixels<B: Backend>(
    ctx: &mut GlContext<B>,
    rect: [i32; 4],
    format: GLenum,
    ty: GLenum,
    offset: usize,
) {
    let pbo = ctx.buffers.pack;
    if pbo == 0 {
        let _ = crate::texcopy::read_pixels(ctx, rect, format, ty);
        return;
    }
    if !read_checks(ctx, rect, format, ty) {
        return;
    }
    let [_, _, w, h] = rect;
    if w == 0 || h == 0 {
        return;
    }
    let wu = w as usize;
    let store = ctx.textures.pack;
    let Some(px_bits) = pixel_bits(format, ty) else { return };
    // Mesa's `_mesa_image_offset` of the pixel just past the last one: a bitmap's end is
    // the byte holding the bit past the last (rounded down).
    let end = pixels::image_end_bits(&store, wu, h as usize, px_bits).and_then(|b| (b / 8).checked_add(offset));
    let size = ctx.buffers.data(pbo).map_or(0, <[u8]>::len);
    let aligned = ty == gl::BITMAP || offset.is_multiple_of(datum_size(ty));
    if !aligned || end.is_none_or(|e| e > size) || size == 0 {
        return ctx.set_error_why(
            gl::INVALID_OPERATION,
            format_args!("glReadPixels: the image does not fit the pixel pack buffer at offset {offset}"),
        );
    }
    if ctx.buffers.is_mapped(pbo) {
        return ctx.set_error_why(gl::INVALID_OPERATION, format_args!("glReadPixels: the pixel pack buffer is mapped"));
    }
    let image = read_checked(ctx, rect, format, ty);
    // Pixels outside the read framebuffer are not written (GL leaves them undefined;
    // llvmpipe keeps what the buffer held).
    let Some(((dx, dy), src)) = crate::texcopy::clip(ctx.read_size(), rect) else { return };
    let (dx, dy, sw, sh) = (dx as usize, dy as usize, src[2] as usize, src[3] as usize);
    let Some(dst) = ctx.buffers.data_mut(pbo) else { return };
    let Some(row) = pixels::row_stride(&store, wu, px_bits) else { return };
    let (sr, sp) = (store.skip_rows.max(0) as usize, store.skip_pixels.max(0) as usize);
    // Each row's pixels inside the framebuffer; a BITMAP row is written whole (its bits
    // start at the byte of SKIP_PIXELS, as Mesa packs it).
    let (first, len) =
        if px_bits == 1 { (sp / 8, wu.div_ceil(8)) } else { ((sp + dx) * px_bits / 8, sw * px_bits / 8) };
    for r in dy..dy + sh {
        let at = (sr + r) * row + first;
        if let (Some(s), Some(d)) = (image.get(at..at + len), dst.get_mut(offset + at..offset + at + len)) {
            d.copy_from_slice(s);
        }
    }
}

/// Bits of one client pixel of `format`/`ty` (checked valid by `read_checks`).
fn pixel_bits(format: GLenum, ty: GLenum) -> Option<usize> {
    if ty == gl::BITMAP {
        return Some(1);
    }
    if crate::readdepth::takes(format, ty) {
        return Some(8 * crate::readdepth::pixel_size(ty));
    }
    pixels::pixel_bytes(format, ty).map(|n| 8 * n)
}

/// Mesa's `_mesa_sizeof_packed_type`: the bytes of one datum of `ty`, which a pack buffer
/// offset must be a multiple of.
fn datum_size(ty: GLenum) -> usize {
    match ty {
        crate::depthtex::UNSIGNED_INT_24_8 => 4,
        crate::depthtex::FLOAT_32_UNSIGNED_INT_24_8_REV => 8,
        0x140B => 2, // HALF_FLOAT
        t => crate::packed::layout(t).map(|l| l.0).or_else(|| pixels::type_size(t)).unwrap_or(1),
    }
}
