//! Pixel buffer objects (GL 2.1 §3.6, §4.3.2): while GL_PIXEL_UNPACK_BUFFER is bound, an
//! image pointer the trace records as a number (not a blob) is an offset into that
//! buffer; the bytes from the offset to the buffer's end are read from ffvk's copy of the
//! buffer and handed to the call as client memory, as the libGL export does. While
//! GL_PIXEL_PACK_BUFFER is bound, glReadPixels writes its result into that buffer at the
//! offset (`Gl::read_pixels_to_pack_buffer`).

use ffvk_gl::{consts as gl, GLenum, Gl};

use crate::args::{Args, Result};

/// The buffer bound to `binding`, 0 when none.
fn bound(g: &mut dyn Gl, binding: GLenum) -> u32 {
    g.get_integer_v(binding).first().map_or(0, |&b| b as u32)
}

/// The offset argument `i` of an image call, when a buffer of `binding` is bound and the
/// argument is a number (a NULL pointer is offset 0).
fn offset(a: &Args, i: usize, g: &mut dyn Gl, binding: GLenum) -> Result<Option<usize>> {
    if bound(g, binding) == 0 {
        return Ok(None);
    }
    let v = a.value(i)?;
    if matches!(v, ffvk_trace::Value::Blob(_) | ffvk_trace::Value::String(_)) {
        return Ok(None);
    }
    Ok(v.as_pointer().or_else(|| v.as_u64()).map(|o| o as usize))
}

/// The image bytes of argument `i` from the bound unpack buffer; None when no unpack
/// buffer is bound or the argument is client memory.
pub fn unpack_bytes(a: &Args, i: usize, g: &mut dyn Gl) -> Result<Option<Vec<u8>>> {
    let Some(off) = offset(a, i, g, gl::PIXEL_UNPACK_BUFFER_BINDING)? else { return Ok(None) };
    let size = g.get_buffer_parameter_i(gl::PIXEL_UNPACK_BUFFER, gl::BUFFER_SIZE).max(0) as usize;
    let n = size.saturating_sub(off);
    Ok(Some(g.get_buffer_sub_data(gl::PIXEL_UNPACK_BUFFER, off as isize, n as isize)))
}

/// glReadPixels into the bound pack buffer at the offset of argument 6 (ffvk-gl checks
/// the buffer's size and writes it, as GL): true when done.
pub fn read_into_pack_buffer(
    a: &Args,
    g: &mut dyn Gl,
    rect: (i32, i32, i32, i32),
    format: GLenum,
    ty: GLenum,
) -> Result<bool> {
    let (x, y, w, h) = rect;
    let Some(off) = offset(a, 6, g, gl::PIXEL_PACK_BUFFER_BINDING)? else { return Ok(false) };
    g.read_pixels_to_pack_buffer(x, y, w, h, format, ty, off);
    Ok(true)
}
