//! GL_COLOR_INDEX client images in RGBA mode (glDrawPixels, glTexImage1D/2D), GL 2.1
//! §3.6.4–3.6.5: each index (any integer type, FLOAT, or one bit per pixel for GL_BITMAP
//! under UNPACK_LSB_FIRST) is shifted by INDEX_SHIFT and offset by INDEX_OFFSET, then
//! converted through PIXEL_MAP_I_TO_R/G/B/A (index masked by each map's size − 1) whatever
//! MAP_COLOR says: in RGBA mode PIXEL_MAP_I_TO_I is not used, and the RGBA scale, bias
//! and RGBA maps come before this stage, so they do not apply (llvmpipe measured the same;
//! its glDrawPixels also ignores INDEX_SHIFT/OFFSET, which GL applies: kept on GL's side).
//!
//! The converted image re-enters the caller as a tightly packed RGBA/FLOAT image with
//! the colour transfer off, so the rest of each path is the RGBA one.

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::pixelmap::PixelPath;
use crate::pixels::{self, PixelStore};
use crate::GLenum;

/// Whether `ty` is a type a COLOR_INDEX image can have (Mesa: every integer type, FLOAT and
/// BITMAP; packed and half-float types are INVALID_OPERATION, others INVALID_ENUM).
pub(crate) fn index_type(ty: GLenum) -> bool {
    ty == gl::BITMAP || pixels::type_size(ty).is_some()
}

/// Bytes a `w`×`h` index image of `ty` needs under `store` (None: does not fit).
pub(crate) fn image_size(store: &PixelStore, w: usize, h: usize, ty: GLenum) -> Option<usize> {
    if ty != gl::BITMAP {
        return pixels::image_size(store, w, h, gl::LUMINANCE, ty);
    }
    if w == 0 || h == 0 {
        return Some(0);
    }
    // The bytes the bits touch: the end rounded up.
    pixels::image_end_bits(store, w, h, 1).map(|bits| bits.div_ceil(8))
}

/// The raw indices of the image, rows bottom-first. `data` holds [`image_size`] bytes.
fn indices(store: &PixelStore, lsb_first: bool, w: usize, h: usize, ty: GLenum, data: &[u8]) -> Vec<i64> {
    let mut out = Vec::with_capacity(w * h);
    if ty == gl::BITMAP {
        let row = pixels::row_stride(store, w, 1).unwrap_or(0);
        let (sr, sp) = (store.skip_rows.max(0) as usize, store.skip_pixels.max(0) as usize);
        for y in 0..h {
            for x in 0..w {
                let bit = sp + x;
                let byte = data.get((sr + y) * row + bit / 8).copied().unwrap_or(0);
                let shift = if lsb_first { bit % 8 } else { 7 - bit % 8 };
                out.push(i64::from(byte >> shift & 1));
            }
        }
        return out;
    }
    let size = pixels::type_size(ty).unwrap_or(1);
    let row = pixels::row_stride(store, w, 8 * size).unwrap_or(0);
    let (sr, sp) = (store.skip_rows.max(0) as usize, store.skip_pixels.max(0) as usize);
    for y in 0..h {
        for x in 0..w {
            let at = (sr + y) * row + (sp + x) * size;
            let b = |n: usize| -> [u8; 4] {
                let mut v = [0; 4];
                if let Some(s) = data.get(at..at + n) {
                    v[..n].copy_from_slice(s);
                }
                v
            };
            out.push(match ty {
                gl::UNSIGNED_BYTE => i64::from(b(1)[0]),
                gl::BYTE => i64::from(b(1)[0] as i8),
                gl::UNSIGNED_SHORT => i64::from(u16::from_ne_bytes([b(2)[0], b(2)[1]])),
                gl::SHORT => i64::from(i16::from_ne_bytes([b(2)[0], b(2)[1]])),
                gl::UNSIGNED_INT => i64::from(u32::from_ne_bytes(b(4))),
                gl::INT => i64::from(i32::from_ne_bytes(b(4))),
                // Mesa converts float indices to integers by truncation.
                _ => f32::from_ne_bytes(b(4)) as i64,
            });
        }
    }
    out
}

/// One index through shift, offset and the I_TO_RGBA maps.
fn to_rgba(path: &PixelPath, index: i64) -> [f32; 4] {
    let [shift, offset] = path.mode.index;
    let i = if shift >= 0 { index << shift.min(63) } else { index >> (-shift).min(63) };
    let i = i + i64::from(offset);
    let look = |map: &[f32], i: i64| map[(i & (map.len() as i64 - 1)) as usize];
    [look(&path.maps[2], i), look(&path.maps[3], i), look(&path.maps[4], i), look(&path.maps[5], i)]
        .map(|v| v.clamp(0.0, 1.0))
}

/// The image as tightly packed RGBA floats (native-endian bytes), rows bottom-first.
pub(crate) fn rgba_float_bytes<B: Backend>(ctx: &GlContext<B>, w: usize, h: usize, ty: GLenum, data: &[u8]) -> Vec<u8> {
    let path = &ctx.raster.pixel;
    let store = &ctx.textures.unpack;
    indices(store, path.lsb_first[0], w, h, ty, data)
        .into_iter()
        .flat_map(|i| to_rgba(path, i))
        .flat_map(f32::to_ne_bytes)
        .collect()
}

/// Runs `f` with the pixel store at its defaults and the colour transfer off (scale 1,
/// bias 0, MAP_COLOR off): the converted image is read as plain RGBA floats. Both are
/// restored afterwards, so no state change is visible.
pub(crate) fn as_plain_rgba<B: Backend>(ctx: &mut GlContext<B>, f: impl FnOnce(&mut GlContext<B>)) {
    let store = ctx.textures.unpack;
    let mode = ctx.raster.pixel.mode;
    ctx.textures.unpack = PixelStore { alignment: 1, ..PixelStore::default() };
    let m = &mut ctx.raster.pixel.mode;
    (m.scale, m.bias, m.map_color) = ([1.0; 4], [0.0; 4], false);
    f(ctx);
    ctx.textures.unpack = store;
    ctx.raster.pixel.mode = mode;
}
