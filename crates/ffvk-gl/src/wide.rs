//! Colour internal formats above 8 bits per component (RGBA16, RGB16, RGBA12, RGB12,
//! LUMINANCE16, LUMINANCE16_ALPHA16, INTENSITY16, ALPHA16, the 12-bit luminance/intensity/
//! alpha formats, R16, RG16): llvmpipe keeps them in 16-bit unsigned normalised formats, so
//! ffvk stores their chain at 16 bits per component too (the backend's
//! `R16G16B16A16_UNORM`, base format expanded as in `pixels.rs`). Uploads convert the client
//! image straight to 16 bits and glGetTexImage converts from them, with the integer
//! conversions Mesa's `_mesa_format_convert` uses (`_mesa_unorm_to_unorm`, bit replication
//! when widening, rounding when narrowing), so read-backs equal llvmpipe's bit for bit.
//!
//! Texel data of such a chain travels as 8 bytes a texel (four little-endian `u16`); the
//! paths that still produce 8-bit texels for it (3D slices, the imaging stages) are
//! widened by the backend (×257) and reported once.

use crate::consts as gl;
use crate::pixels::{self, BaseFormat, PixelStore};
use crate::GLenum;

/// Bytes a texel of a 16-bit chain takes in `Cmd::TexUpload` and `Backend::read_texture`.
pub const TEXEL_BYTES: usize = 8;

/// Whether `internal` is stored at 16 bits per component (as llvmpipe stores it).
pub fn is_wide(internal: i32) -> bool {
    matches!(
        internal as GLenum,
        gl::RGBA16
            | gl::RGB16
            | gl::RGBA12
            | gl::RGB12
            | gl::LUMINANCE16
            | gl::LUMINANCE12
            | gl::LUMINANCE16_ALPHA16
            | gl::LUMINANCE12_ALPHA12
            | gl::LUMINANCE12_ALPHA4
            | gl::INTENSITY16
            | gl::INTENSITY12
            | gl::ALPHA16
            | gl::ALPHA12
            | pixels::R16
            | pixels::RG16
    ) || packed_bits(internal).is_some()
}

/// The component widths of the formats llvmpipe keeps in a 10/10/10/2 word (RGB10_A2,
/// RGB10): ffvk stores them in the 16-bit chain with each value quantised to its width
/// (then widened by bit replication, so the 16 bits read back as llvmpipe's).
fn packed_bits(internal: i32) -> Option<[u32; 4]> {
    match internal as GLenum {
        gl::RGB10_A2 => Some([10, 10, 10, 2]),
        gl::RGB10 => Some([10, 10, 10, 16]),
        _ => None,
    }
}

/// Mesa's `_mesa_float_to_unorm(f, bits)` in f32: clamped, scaled, rounded to nearest even.
fn float_to_unorm(f: f32, bits: u32) -> u32 {
    let max = ((1u64 << bits) - 1) as f32;
    if f.is_nan() || f <= 0.0 {
        0
    } else if f >= 1.0 {
        ((1u64 << bits) - 1) as u32
    } else {
        ((f * max).round_ties_even() as u64).min((1u64 << bits) - 1) as u32
    }
}

/// Mesa's `_mesa_float_to_snorm(f, bits)` in f32 (the value is never negative here).
fn float_to_snorm(f: f32, bits: u32) -> u32 {
    float_to_unorm(f, bits - 1)
}

/// Mesa's `_mesa_unorm_to_float(v, bits)`.
fn unorm_to_float(v: u32, bits: u32) -> f32 {
    v as f32 * (1.0 / ((1u64 << bits) - 1) as f32)
}

/// Bit replication of an `src`-bit unsigned normalised value to `dst` > `src` bits
/// (Mesa's EXTEND_NORMALIZED_INT).
fn extend(x: u32, src: u32, dst: u32) -> u32 {
    let mut out = 0u64;
    let mut filled = 0;
    while filled < dst {
        let shift = dst as i32 - filled as i32 - src as i32;
        out |= if shift >= 0 { u64::from(x) << shift } else { u64::from(x) >> -shift };
        filled += src;
    }
    (out & ((1u64 << dst) - 1)) as u32
}

/// An `src`-bit unsigned normalised value rounded to `dst` < `src` bits (Mesa).
fn narrow(x: u32, src: u32, dst: u32) -> u32 {
    let max = |b: u32| (1u64 << b) - 1;
    ((u64::from(x) * max(dst) + (1u64 << (src - 1)) - 1) / max(src)) as u32
}

/// One component of a plain client type at `at` as an `n`-bit unsigned normalised value,
/// converted as Mesa converts it straight into a format of that width (integers by
/// `_mesa_unorm_to_unorm`, floats rounded; missing bytes read as 0).
fn component_n(data: &[u8], at: usize, ty: GLenum, n: u32) -> u32 {
    let b = |k: usize| data.get(at..at + k);
    let ne = |k: usize| {
        b(k).map_or(0u32, |v| {
            if cfg!(target_endian = "little") {
                v.iter().rev().fold(0, |w, &x| (w << 8) | u32::from(x))
            } else {
                v.iter().fold(0, |w, &x| (w << 8) | u32::from(x))
            }
        })
    };
    // Signed normalised → unsigned: negative values are 0, the rest resized from the
    // magnitude's bits (Mesa's _mesa_snorm_to_unorm).
    let signed = |v: i64, bits: u32| if v <= 0 { 0 } else { resize(v as u32, bits - 1, n) };
    match ty {
        gl::UNSIGNED_BYTE => resize(ne(1), 8, n),
        gl::BYTE => signed(i64::from(ne(1) as u8 as i8), 8),
        gl::UNSIGNED_SHORT => resize(ne(2), 16, n),
        gl::SHORT => signed(i64::from(ne(2) as u16 as i16), 16),
        gl::UNSIGNED_INT => resize(ne(4), 32, n),
        gl::INT => signed(i64::from(ne(4) as i32), 32),
        gl::FLOAT => float_to_unorm(f32::from_bits(ne(4)), n),
        _ => 0,
    }
}

/// An unsigned normalised value of `bits` bits at `n` bits.
fn resize(x: u32, bits: u32, n: u32) -> u32 {
    match bits.cmp(&n) {
        std::cmp::Ordering::Less => extend(x, bits, n),
        std::cmp::Ordering::Equal => x,
        std::cmp::Ordering::Greater => narrow(x, bits, n),
    }
}

/// An `n`-bit stored value as the 16 bits ffvk keeps for it: itself at 16 bits, else what
/// llvmpipe's packed word reads back as (through floats); [`narrow`] to `n` recovers it.
fn stored16(v: u32, n: u32) -> u16 {
    if n >= 16 {
        v as u16
    } else {
        float_to_unorm(unorm_to_float(v, n), 16) as u16
    }
}

/// The base format's expansion of 16-bit components (`BaseFormat::expand` at 16 bits).
fn expand(base: BaseFormat, [r, g, b, a]: [u16; 4]) -> [u16; 4] {
    const ONE: u16 = u16::MAX;
    match base {
        BaseFormat::Alpha => [0, 0, 0, a],
        BaseFormat::Luminance => [r, r, r, ONE],
        BaseFormat::LuminanceAlpha => [r, r, r, a],
        BaseFormat::Intensity => [r, r, r, r],
        BaseFormat::Rgb => [r, g, b, ONE],
        BaseFormat::Red => [r, 0, 0, ONE],
        BaseFormat::Rg => [r, g, 0, ONE],
        BaseFormat::Rgba => [r, g, b, a],
    }
}

/// Unpacks a client image into 16-bit storage of `base` (8 bytes a texel, little-endian),
/// rows bottom-first as given; the caller has checked `data` holds
/// [`pixels::image_size`] bytes. Plain types without a pixel transfer convert straight
/// from their integers (exact, as Mesa); packed types and the transfer's scale, bias and
/// maps go through floats.
#[allow(clippy::too_many_arguments)] // glTexImage's own parameters
pub fn unpack(
    store: &PixelStore,
    transfer: Option<crate::pixelmap::ColorTransfer<'_>>,
    w: usize,
    h: usize,
    format: GLenum,
    ty: GLenum,
    data: &[u8],
    base: BaseFormat,
    internal: i32,
) -> Vec<u8> {
    let mut out = Vec::with_capacity(w * h * TEXEL_BYTES);
    // The stored width of each channel (16, or RGB10_A2's 10/10/10/2).
    let bits = packed_bits(internal).unwrap_or([16; 4]);
    // Into the 10/10/10/2 formats llvmpipe converts RGBA integers directly, other
    // layouts (BGRA…) through floats (found by comparison).
    let layout_direct = packed_bits(internal).is_none() || format == gl::RGBA;
    let direct =
        transfer.is_none() && !crate::packed::is_packed(ty) && pixels::type_size(ty).is_some() && layout_direct;
    if !direct {
        for c in pixels::unpack_expanded(store, transfer, w, h, format, ty, data, base) {
            let t = [0, 1, 2, 3].map(|i| stored16(float_to_unorm(c[i], bits[i]), bits[i]));
            out.extend(t.iter().flat_map(|v| v.to_le_bytes()));
        }
        return out;
    }
    let comps = pixels::format_components(format).unwrap_or(4);
    let tsize = pixels::type_size(ty).unwrap_or(1);
    let pixel_at = pixels::pixel_at(store, w, comps, tsize);
    const ONE: u16 = u16::MAX;
    for y in 0..h {
        for x in 0..w {
            let at = pixel_at(x, y);
            // Client component `i` stored in channel `ch`.
            let c = |i: usize, ch: usize| stored16(component_n(data, at + i * tsize, ty, bits[ch]), bits[ch]);
            let rgba = match format {
                gl::RED => [c(0, 0), 0, 0, ONE],
                gl::GREEN => [0, c(0, 1), 0, ONE],
                gl::BLUE => [0, 0, c(0, 2), ONE],
                gl::ALPHA => [0, 0, 0, c(0, 3)],
                gl::LUMINANCE => [c(0, 0), c(0, 1), c(0, 2), ONE],
                gl::LUMINANCE_ALPHA => [c(0, 0), c(0, 1), c(0, 2), c(1, 3)],
                pixels::RG => [c(0, 0), c(1, 1), 0, ONE],
                pixels::ABGR => [c(3, 0), c(2, 1), c(1, 2), c(0, 3)],
                gl::RGB => [c(0, 0), c(1, 1), c(2, 2), ONE],
                gl::BGR => [c(2, 0), c(1, 1), c(0, 2), ONE],
                gl::BGRA => [c(2, 0), c(1, 1), c(0, 2), c(3, 3)],
                _ => [c(0, 0), c(1, 1), c(2, 2), c(3, 3)],
            };
            out.extend(expand(base, rgba).iter().flat_map(|v| v.to_le_bytes()));
        }
    }
    out
}

/// A 16-bit texel rounded to 8 bits a component (Mesa's 16 → 8 conversion).
pub fn narrow8(t: [u16; 4]) -> [u8; 4] {
    t.map(|v| narrow(u32::from(v), 16, 8) as u8)
}

/// Writes one 16-bit unsigned normalised component as plain type `ty` (native byte order),
/// as Mesa's `_mesa_swizzle_and_convert` converts it; false for a type ffvk packs through
/// 8 bits.
fn put16(dst: &mut [u8], ty: GLenum, k: u16) -> bool {
    let k32 = u32::from(k);
    match ty {
        gl::UNSIGNED_BYTE => dst[0] = narrow(k32, 16, 8) as u8,
        gl::BYTE => dst[0] = narrow(k32, 16, 7) as u8,
        gl::UNSIGNED_SHORT => dst.copy_from_slice(&k.to_ne_bytes()),
        gl::SHORT => dst.copy_from_slice(&(narrow(k32, 16, 15) as u16).to_ne_bytes()),
        gl::UNSIGNED_INT => dst.copy_from_slice(&extend(k32, 16, 32).to_ne_bytes()),
        gl::INT => dst.copy_from_slice(&extend(k32, 16, 31).to_ne_bytes()),
        gl::FLOAT => dst.copy_from_slice(&(k as f32 * (1.0 / 65535.0)).to_ne_bytes()),
        _ => return false,
    }
    true
}

/// Writes one component, given as a float, as plain type `ty` (Mesa's float → type
/// conversions, in f32).
fn put_float(dst: &mut [u8], ty: GLenum, f: f32) {
    let f = f.clamp(0.0, 1.0);
    match ty {
        gl::UNSIGNED_BYTE => dst[0] = float_to_unorm(f, 8) as u8,
        gl::BYTE => dst[0] = float_to_snorm(f, 8) as u8,
        gl::UNSIGNED_SHORT => dst.copy_from_slice(&(float_to_unorm(f, 16) as u16).to_ne_bytes()),
        gl::SHORT => dst.copy_from_slice(&(float_to_snorm(f, 16) as u16).to_ne_bytes()),
        // Mesa scales by the maximum as a float (2^32, 2^31) and casts the rounded value:
        // 1.0 wraps to 0 (UNSIGNED_INT) and to -2^31 (INT) on llvmpipe; so here.
        gl::UNSIGNED_INT => {
            dst.copy_from_slice(&(((f * 4_294_967_295.0).round_ties_even() as i64) as u32).to_ne_bytes())
        }
        gl::INT => dst.copy_from_slice(&(((f * 2_147_483_647.0).round_ties_even() as i64) as i32).to_ne_bytes()),
        _ => dst.copy_from_slice(&f.to_ne_bytes()),
    }
}

/// Packs 16-bit texels (`w`×`h`×`d`, rows bottom-first, already in glGetTexImage's
/// RGBA of the base format) of a level of `internal` as `format`/`ty` under `l` into
/// `out`, touching no other byte. Plain types convert from the 16 bits as llvmpipe
/// converts from its 16-bit formats (integers; LUMINANCE and LUMINANCE_ALPHA through
/// floats, as Mesa's luminance packing) or from its 10/10/10/2 word (floats); packed types
/// go through 8 bits ([`crate::pack::pack_rgba`]). False when `out` is too small or the
/// pair is unknown.
#[allow(clippy::too_many_arguments)]
pub fn pack(
    out: &mut [u8],
    l: &crate::pack::PackLayout,
    (w, h, d): (usize, usize, usize),
    format: GLenum,
    ty: GLenum,
    texels: &[[u16; 4]],
    internal: i32,
) -> bool {
    let bits = packed_bits(internal);
    // llvmpipe converts through floats from its packed 10/10/10/2 word, and for
    // UNSIGNED_INT luminance reads (found by comparison; other luminance types convert
    // as integers).
    let through_float =
        bits.is_some() || matches!(format, gl::LUMINANCE | gl::LUMINANCE_ALPHA) && ty == gl::UNSIGNED_INT;
    let float_of = |k: u16, i: usize| match bits {
        Some(b) if b[i] < 16 => unorm_to_float(narrow(u32::from(k), 16, b[i]), b[i]),
        _ => unorm_to_float(u32::from(k), 16),
    };
    if crate::packed::is_packed(ty) || pixels::type_size(ty).is_none() {
        let t8: Vec<[u8; 4]> = texels.iter().map(|&t| narrow8(t)).collect();
        return crate::pack::pack_rgba(out, l, (w, h, d), format, ty, &t8);
    }
    let (Some(px), Some(need)) =
        (crate::pack::pixel_bytes(format, ty), crate::pack::image_bytes(l, w, h, d, format, ty))
    else {
        return false;
    };
    if out.len() < need || texels.len() < w * h * d {
        return false;
    }
    let tsize = pixels::type_size(ty).unwrap_or(1);
    let store = PixelStore { alignment: l.alignment, row_length: l.row_length, skip_rows: 0, skip_pixels: 0 };
    let Some(row) = pixels::row_stride(&store, w, 8 * px) else { return false };
    let img = row * if l.image_height > 0 { l.image_height as usize } else { h };
    let skip = |v: i32| v.max(0) as usize;
    let start = skip(l.skip_images) * img + skip(l.skip_rows) * row + skip(l.skip_pixels) * px;
    for z in 0..d {
        for y in 0..h {
            for x in 0..w {
                let [r, g, b, a] = texels[(z * h + y) * w + x];
                // glGetTexImage's L is R (the texels are already (L, 0, 0, A) for it).
                let (vals, n): ([u16; 4], usize) = match format {
                    gl::RED | gl::LUMINANCE => ([r, 0, 0, 0], 1),
                    gl::GREEN => ([g, 0, 0, 0], 1),
                    gl::BLUE => ([b, 0, 0, 0], 1),
                    gl::ALPHA => ([a, 0, 0, 0], 1),
                    gl::LUMINANCE_ALPHA => ([r, a, 0, 0], 2),
                    pixels::RG => ([r, g, 0, 0], 2),
                    gl::RGB => ([r, g, b, 0], 3),
                    gl::BGR => ([b, g, r, 0], 3),
                    gl::BGRA => ([b, g, r, a], 4),
                    pixels::ABGR => ([a, b, g, r], 4),
                    _ => ([r, g, b, a], 4),
                };
                let at = start + z * img + y * row + x * px;
                // The component each value came from (for its stored width).
                let from: [usize; 4] = match format {
                    gl::GREEN => [1, 0, 0, 0],
                    gl::BLUE => [2, 0, 0, 0],
                    gl::ALPHA => [3, 0, 0, 0],
                    gl::LUMINANCE_ALPHA => [0, 3, 0, 0],
                    gl::BGR | gl::BGRA => [2, 1, 0, 3],
                    pixels::ABGR => [3, 2, 1, 0],
                    _ => [0, 1, 2, 3],
                };
                for (i, &v) in vals[..n].iter().enumerate() {
                    let Some(dst) = out.get_mut(at + i * tsize..at + (i + 1) * tsize) else { return false };
                    if through_float {
                        put_float(dst, ty, float_of(v, from[i]));
                    } else if !put16(dst, ty, v) {
                        return false;
                    }
                }
            }
        }
    }
    true
}

/// The components glReadPixels of `format` packs from one RGBA colour (GL 2.1 §4.3.2:
/// LUMINANCE is R + G + B, clamped).
fn read_components(format: GLenum, [r, g, b, a]: [f32; 4]) -> ([f32; 4], usize) {
    let l = (r + g + b).min(1.0);
    match format {
        gl::RED => ([r, 0.0, 0.0, 0.0], 1),
        gl::GREEN => ([g, 0.0, 0.0, 0.0], 1),
        gl::BLUE => ([b, 0.0, 0.0, 0.0], 1),
        gl::ALPHA => ([a, 0.0, 0.0, 0.0], 1),
        gl::LUMINANCE => ([l, 0.0, 0.0, 0.0], 1),
        gl::LUMINANCE_ALPHA => ([l, a, 0.0, 0.0], 2),
        pixels::RG => ([r, g, 0.0, 0.0], 2),
        gl::RGB => ([r, g, b, 0.0], 3),
        gl::BGR => ([b, g, r, 0.0], 3),
        gl::BGRA => ([b, g, r, a], 4),
        pixels::ABGR => ([a, b, g, r], 4),
        _ => ([r, g, b, a], 4),
    }
}

/// A 16-bit component as Mesa's float read path sees it (`_mesa_unorm_to_float`).
pub fn to_float(k: u16) -> f32 {
    unorm_to_float(u32::from(k), 16)
}

/// Packs colours in [0, 1] (`w`×`h`, rows bottom-first) as glReadPixels' `format`/`ty`
/// under `l` into `out`, converted from floats as Mesa's read path converts them once a
/// pixel transfer or a LUMINANCE sum made them floats (`_mesa_format_convert` from
/// RGBA_FLOAT: rounded to nearest even; packed types through [`crate::packed::pack`]).
/// FLOAT values are stored as they are (the caller clamps others). `saturate`: the
/// transfer path (`_mesa_pack_rgba_span_float`), whose UNSIGNED_INT/INT conversions
/// saturate at 1.0 where the format conversion's wrap. False when `out` is too small or
/// the pair is unknown.
pub fn pack_floats(
    out: &mut [u8],
    l: &crate::pack::PackLayout,
    (w, h): (usize, usize),
    format: GLenum,
    ty: GLenum,
    colors: &[[f32; 4]],
    saturate: bool,
) -> bool {
    let packed = crate::packed::is_packed(ty);
    let (Some(px), Some(need)) =
        (crate::pack::pixel_bytes(format, ty), crate::pack::image_bytes(l, w, h, 1, format, ty))
    else {
        return false;
    };
    let Some(tsize) = (if packed { Some(1) } else { pixels::type_size(ty) }) else { return false };
    if out.len() < need || colors.len() < w * h {
        return false;
    }
    let store = PixelStore { alignment: l.alignment, row_length: l.row_length, skip_rows: 0, skip_pixels: 0 };
    let Some(row) = pixels::row_stride(&store, w, 8 * px) else { return false };
    let start = l.skip_rows.max(0) as usize * row + l.skip_pixels.max(0) as usize * px;
    for y in 0..h {
        for x in 0..w {
            let (vals, n) = read_components(format, colors[y * w + x]);
            let at = start + y * row + x * px;
            if packed {
                let Some(dst) = out.get_mut(at..at + px) else { return false };
                if !crate::packed::pack(&vals[..n], ty, dst) {
                    return false;
                }
                continue;
            }
            for (i, &v) in vals[..n].iter().enumerate() {
                let Some(dst) = out.get_mut(at + i * tsize..at + (i + 1) * tsize) else { return false };
                match ty {
                    gl::FLOAT => dst.copy_from_slice(&v.to_ne_bytes()),
                    // `as` saturates: 1.0 gives the maximum.
                    gl::UNSIGNED_INT if saturate => dst.copy_from_slice(
                        &((v.clamp(0.0, 1.0) * 4_294_967_295.0).round_ties_even() as u32).to_ne_bytes(),
                    ),
                    gl::INT if saturate => dst.copy_from_slice(
                        &((v.clamp(0.0, 1.0) * 2_147_483_647.0).round_ties_even() as i32).to_ne_bytes(),
                    ),
                    _ => put_float(dst, ty, v),
                }
            }
        }
    }
    true
}

/// glGetTexLevelParameter's component sizes (RED, GREEN, BLUE, ALPHA, LUMINANCE,
/// INTENSITY) of a 16-bit-stored internal format, as llvmpipe reports them; None for
/// other formats.
pub fn sizes(internal: i32) -> Option<[i32; 6]> {
    if !is_wide(internal) {
        return None;
    }
    if let Some([r, g, b, a]) = packed_bits(internal) {
        let a = if internal as GLenum == gl::RGB10 { 0 } else { a as i32 };
        return Some([r as i32, g as i32, b as i32, a, 0, 0]);
    }
    let base = BaseFormat::from_internal(internal)?;
    let s = 16;
    Some(match base {
        BaseFormat::Alpha => [0, 0, 0, s, 0, 0],
        BaseFormat::Luminance => [0, 0, 0, 0, s, 0],
        BaseFormat::LuminanceAlpha => [0, 0, 0, s, s, 0],
        BaseFormat::Intensity => [0, 0, 0, 0, 0, s],
        BaseFormat::Red => [s, 0, 0, 0, 0, 0],
        BaseFormat::Rg => [s, s, 0, 0, 0, 0],
        BaseFormat::Rgb => [s, s, s, 0, 0, 0],
        BaseFormat::Rgba => [s, s, s, s, 0, 0],
    })
}

/// glTexImage/glTexSubImage's unpacking into a level of internal format `internal`: at 16
/// bits for a wide format (the imaging subset's stages, when active, still produce 8-bit
/// texels: reported), else `imaging::pipeline::unpack_to_storage`'s RGBA8. None = consumed
/// by an imaging sink.
pub(crate) fn unpack_level<B: crate::context::Backend>(
    ctx: &mut crate::context::GlContext<B>,
    internal: i32,
    (store, w, h): (&PixelStore, usize, usize),
    (format, ty): (GLenum, GLenum),
    data: &[u8],
    base: BaseFormat,
) -> Option<Vec<u8>> {
    if !is_wide(internal) {
        return crate::imaging::pipeline::unpack_to_storage(ctx, store, w, h, format, ty, data, base);
    }
    if ctx.raster.imaging.active() {
        ctx.report(format_args!(
            "glTexImage: {} through the imaging subset's stages is stored from 8-bit values",
            crate::debug::enum_label(internal as u32)
        ));
        return crate::imaging::pipeline::unpack_to_storage(ctx, store, w, h, format, ty, data, base);
    }
    Some(unpack(store, ctx.raster.pixel.color_transfer(), w, h, format, ty, data, base, internal))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_are_mesas() {
        assert_eq!(extend(0xAB, 8, 16), 0xABAB);
        assert_eq!(extend(0x1234, 16, 32), 0x1234_1234);
        assert_eq!(extend(64, 7, 16), (64 << 9) | (64 << 2) | (64 >> 5));
        assert_eq!(narrow(0x8080, 16, 8), 0x80);
        assert_eq!(narrow(u32::MAX, 32, 16), 0xFFFF);
        assert_eq!(float_to_unorm(0.5, 16), 32768);
        assert_eq!(float_to_unorm(2.0, 16), 65535);
        let data: Vec<u8> = [1000u16, 2000, 3000, 4000].iter().flat_map(|v| v.to_ne_bytes()).collect();
        let s = PixelStore { alignment: 1, ..PixelStore::default() };
        let out = unpack(&s, None, 1, 1, gl::RGBA, gl::UNSIGNED_SHORT, &data, BaseFormat::Luminance, 0);
        let words: Vec<u16> = out.chunks_exact(2).map(|c| u16::from_le_bytes([c[0], c[1]])).collect();
        assert_eq!(words, vec![1000, 1000, 1000, 65535]);
    }
}
