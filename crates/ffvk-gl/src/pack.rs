//! Packing RGBA8 texels (ffvk's texture storage) into a client image of any GL 2.1 colour
//! format and type (plain, signed and packed types), with the PACK_* layout including 3D
//! images — the pack side of glGetTexImage (GL 2.1 §4.3.2 and §6.1.4). The conversions
//! from 8-bit unsigned normalised values are Mesa's (exact bit replication for the wider
//! unsigned types, a multiply by 1/255 for FLOAT).

use crate::consts as gl;
use crate::GLenum;

/// The PACK_* values that place pixels in a client image.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PackLayout {
    /// PACK_ALIGNMENT (1, 2, 4 or 8).
    pub alignment: i32,
    /// PACK_ROW_LENGTH (0 = the image's width).
    pub row_length: i32,
    /// PACK_SKIP_ROWS.
    pub skip_rows: i32,
    /// PACK_SKIP_PIXELS.
    pub skip_pixels: i32,
    /// PACK_IMAGE_HEIGHT (0 = the image's height).
    pub image_height: i32,
    /// PACK_SKIP_IMAGES.
    pub skip_images: i32,
}

/// Components of a colour client format glGetTexImage packs.
fn components(format: GLenum) -> Option<usize> {
    crate::pixels::format_components(format)
}

/// Checks a colour format/type pair as Mesa's `_mesa_error_check_format_and_type` does
/// for the types ffvk packs: Err(INVALID_OPERATION) for a packed type whose component
/// count differs from the format's. Unknown enums are the caller's check.
pub fn check_packed_pair(format: GLenum, ty: GLenum) -> Result<(), GLenum> {
    match (crate::packed::layout(ty), components(format)) {
        (Some((_, fields, _)), Some(n))
            if fields.len() != n || !matches!(format, gl::RGB | gl::BGR | gl::RGBA | gl::BGRA) =>
        {
            Err(gl::INVALID_OPERATION)
        }
        // GL 2.1: 3_3_2 and 5_6_5 pack RGB only; the four-field types RGBA and BGRA.
        (Some((_, fields, _)), Some(_)) if fields.len() == 3 && format != gl::RGB => Err(gl::INVALID_OPERATION),
        _ => Ok(()),
    }
}

/// Bytes per pixel of `format`/`ty` (None: not a colour format/type ffvk packs).
pub fn pixel_bytes(format: GLenum, ty: GLenum) -> Option<usize> {
    let n = components(format)?;
    match crate::packed::layout(ty) {
        Some((bytes, ..)) => Some(bytes),
        None => Some(n * crate::pixels::type_size(ty)?),
    }
}

/// (row stride, image stride) in bytes for a `w`×`h` image of `px`-byte pixels; None
/// past the address space.
fn strides(l: &PackLayout, w: usize, h: usize, px: usize) -> Option<(usize, usize)> {
    let store = crate::pixels::PixelStore { alignment: l.alignment, row_length: l.row_length, ..Default::default() };
    let row = crate::pixels::row_stride(&store, w, 8 * px)?;
    let rows = if l.image_height > 0 { l.image_height as usize } else { h };
    Some((row, row.checked_mul(rows)?))
}

/// Bytes from the start of the client image to the end of its last pixel (what a
/// pack buffer must hold past the offset); None for an unknown format/type or overflow.
pub fn image_bytes(l: &PackLayout, w: usize, h: usize, d: usize, format: GLenum, ty: GLenum) -> Option<usize> {
    let px = pixel_bytes(format, ty)?;
    if w == 0 || h == 0 || d == 0 {
        return Some(0);
    }
    let (row, img) = strides(l, w, h, px)?;
    let skip = |v: i32| v.max(0) as usize;
    (skip(l.skip_images) + d - 1)
        .checked_mul(img)?
        .checked_add((skip(l.skip_rows) + h - 1).checked_mul(row)?)?
        .checked_add((skip(l.skip_pixels) + w).checked_mul(px)?)
}

/// The components `format` takes from an RGBA colour, in the format's order.
fn select(format: GLenum, c: [u8; 4]) -> ([u8; 4], usize) {
    let [r, g, b, a] = c;
    let l = r.saturating_add(g).saturating_add(b);
    match format {
        gl::RED => ([r, 0, 0, 0], 1),
        gl::GREEN => ([g, 0, 0, 0], 1),
        gl::BLUE => ([b, 0, 0, 0], 1),
        gl::ALPHA => ([a, 0, 0, 0], 1),
        gl::LUMINANCE => ([l, 0, 0, 0], 1),
        gl::LUMINANCE_ALPHA => ([l, a, 0, 0], 2),
        gl::RGB => ([r, g, b, 0], 3),
        gl::BGR => ([b, g, r, 0], 3),
        gl::BGRA => ([b, g, r, a], 4),
        _ => ([r, g, b, a], 4),
    }
}

/// An 8-bit unsigned normalised value as a `bits`-wide packed field (Mesa's
/// `_mesa_unorm_to_unorm`): rounded to nearest for narrower fields, bit replication for
/// wider ones.
fn unorm(v: u8, bits: u32) -> u32 {
    let v = u32::from(v);
    if bits > 8 {
        (v << (bits - 8)) | (v >> (16 - bits))
    } else {
        let max = (1u32 << bits) - 1;
        (v * max + 127) / 255
    }
}

/// Writes one component of a plain type at `dst` (native byte order).
fn put(dst: &mut [u8], ty: GLenum, v: u8) {
    // unorm8 → snorm: through float, round to nearest.
    let snorm = |max: f64| (f64::from(v) / 255.0 * max).round();
    match ty {
        gl::UNSIGNED_BYTE => dst[0] = v,
        gl::BYTE => dst[0] = snorm(127.0) as i8 as u8,
        gl::UNSIGNED_SHORT => dst.copy_from_slice(&(u16::from(v) * 257).to_ne_bytes()),
        gl::SHORT => dst.copy_from_slice(&(snorm(32767.0) as i16).to_ne_bytes()),
        gl::UNSIGNED_INT => dst.copy_from_slice(&(u32::from(v) * 0x0101_0101).to_ne_bytes()),
        gl::INT => dst.copy_from_slice(&(snorm(2147483647.0) as i32).to_ne_bytes()),
        _ => dst.copy_from_slice(&(f32::from(v) * (1.0 / 255.0)).to_ne_bytes()),
    }
}

/// Packs `w`×`h`×`d` texels (rows bottom-first, slices in order) into `out` at the
/// places `l` gives, touching no other byte. False when `out` is too small or the
/// format/type is not one ffvk packs (nothing is then written).
#[allow(clippy::too_many_arguments)]
pub fn pack_rgba(
    out: &mut [u8],
    l: &PackLayout,
    (w, h, d): (usize, usize, usize),
    format: GLenum,
    ty: GLenum,
    texels: &[[u8; 4]],
) -> bool {
    let (Some(px), Some(need)) = (pixel_bytes(format, ty), image_bytes(l, w, h, d, format, ty)) else { return false };
    if out.len() < need || texels.len() < w * h * d {
        return false;
    }
    // image_bytes computed the same strides without overflow.
    let Some((row, img)) = strides(l, w, h, px) else { return false };
    let base =
        l.skip_images.max(0) as usize * img + l.skip_rows.max(0) as usize * row + l.skip_pixels.max(0) as usize * px;
    let layout = crate::packed::layout(ty);
    for z in 0..d {
        for y in 0..h {
            for x in 0..w {
                let (vals, n) = select(format, texels[(z * h + y) * w + x]);
                let at = base + z * img + y * row + x * px;
                let dst = &mut out[at..at + px];
                match layout {
                    Some((bytes, fields, rev)) => {
                        let mut word = 0u32;
                        let total: u32 = fields.iter().sum();
                        let mut shift = if rev { 0 } else { total };
                        for i in 0..n {
                            // `layout` lists the widths first component first, _REV types too.
                            let s = fields[i];
                            let q = unorm(vals[i], s);
                            if rev {
                                word |= q << shift;
                                shift += s;
                            } else {
                                shift -= s;
                                word |= q << shift;
                            }
                        }
                        match bytes {
                            1 => dst[0] = word as u8,
                            2 => dst.copy_from_slice(&(word as u16).to_ne_bytes()),
                            _ => dst.copy_from_slice(&word.to_ne_bytes()),
                        }
                    }
                    None => {
                        let ts = px / n;
                        for (i, v) in vals[..n].iter().enumerate() {
                            put(&mut dst[i * ts..(i + 1) * ts], ty, *v);
                        }
                    }
                }
            }
        }
    }
    true
}
