//! Client pixel transfer: unpacking user images (format, type, UNPACK_* state) into
//! RGBA, base-format conversion, and packing for glReadPixels.
//!
//! Storage convention: every texture is stored as RGBA8 with the base format already
//! expanded (L → (L,L,L,1), A → (0,0,0,A), LA → (L,L,L,A), I → (I,I,I,I), RGB → (R,G,B,1)).
//! Sampling then needs no view swizzles (which would break custom border colours), and
//! the texture environment is lowered per base format on the CPU.

use crate::consts as gl;
use crate::GLenum;

/// GL_ABGR_EXT (EXT_abgr): a client format, components in A, B, G, R order.
pub const ABGR: GLenum = 0x8000;
/// GL_RG (ARB_texture_rg).
pub const RG: GLenum = 0x8227;
/// GL_R8.
pub const R8: GLenum = 0x8229;
/// GL_R16.
pub const R16: GLenum = 0x822A;
/// GL_RG8.
pub const RG8: GLenum = 0x822B;
/// GL_RG16.
pub const RG16: GLenum = 0x822C;

/// GL_COMPRESSED_RED (ARB_texture_rg's generic compressed formats, stored uncompressed
/// as Mesa may).
pub const COMPRESSED_RED: GLenum = 0x8225;
/// GL_COMPRESSED_RG.
pub const COMPRESSED_RG: GLenum = 0x8226;
/// GL_R16F (ARB_texture_rg with ARB_texture_float).
pub const R16F: GLenum = 0x822D;
/// GL_R32F.
pub const R32F: GLenum = 0x822E;
/// GL_RG16F.
pub const RG16F: GLenum = 0x822F;
/// GL_RG32F.
pub const RG32F: GLenum = 0x8230;
/// GL_RGBA32F (ARB_texture_float).
pub const RGBA32F: GLenum = 0x8814;
/// GL_RGB32F.
pub const RGB32F: GLenum = 0x8815;
/// GL_ALPHA32F.
pub const ALPHA32F: GLenum = 0x8816;
/// GL_INTENSITY32F.
pub const INTENSITY32F: GLenum = 0x8817;
/// GL_LUMINANCE32F.
pub const LUMINANCE32F: GLenum = 0x8818;
/// GL_LUMINANCE_ALPHA32F.
pub const LUMINANCE_ALPHA32F: GLenum = 0x8819;
/// GL_RGBA16F.
pub const RGBA16F: GLenum = 0x881A;
/// GL_RGB16F.
pub const RGB16F: GLenum = 0x881B;
/// GL_ALPHA16F.
pub const ALPHA16F: GLenum = 0x881C;
/// GL_INTENSITY16F.
pub const INTENSITY16F: GLenum = 0x881D;
/// GL_LUMINANCE16F.
pub const LUMINANCE16F: GLenum = 0x881E;
/// GL_LUMINANCE_ALPHA16F.
pub const LUMINANCE_ALPHA16F: GLenum = 0x881F;

/// A floating-point internal format (ARB_texture_float, ARB_texture_rg): ffvk stores it
/// as 8-bit unsigned normalised texels, so values leave [0, 1] clamped and lose precision
/// (reported at the call, `report_storage`).
pub fn is_float_internal(internal: i32) -> bool {
    matches!(internal as u32, R16F | R32F | RG16F | RG32F | RGBA32F..=LUMINANCE_ALPHA16F)
}

/// Reports once that a floating-point internal format is stored at 8 bits (no silent
/// loss of range); nothing for other formats.
pub(crate) fn report_storage<B: crate::context::Backend>(ctx: &mut crate::context::GlContext<B>, internal: i32) {
    if is_float_internal(internal) {
        ctx.report(format_args!(
            "internal format {} is stored at 8 bits per component (values clamped to [0, 1])",
            crate::debug::enum_label(internal as u32)
        ));
    }
}

/// Base internal format of a texture image (GL 2.1 table 3.15, plus ARB_texture_rg's).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum BaseFormat {
    /// ALPHA.
    Alpha,
    /// LUMINANCE.
    Luminance,
    /// LUMINANCE_ALPHA.
    LuminanceAlpha,
    /// INTENSITY.
    Intensity,
    /// RGB.
    Rgb,
    /// RED (ARB_texture_rg): (r, 0, 0, 1); the environments treat it as RGB (Mesa).
    Red,
    /// RG (ARB_texture_rg): (r, g, 0, 1); the environments treat it as RGB (Mesa).
    Rg,
    /// RGBA (the default: a unit that is off expands nothing).
    #[default]
    Rgba,
}

impl BaseFormat {
    /// The base format of a glTexImage internal format; None = INVALID_VALUE/ENUM.
    pub fn from_internal(internal: i32) -> Option<Self> {
        use crate::srgb;
        use BaseFormat::*;
        Some(match internal as u32 {
            1
            | gl::LUMINANCE
            | gl::LUMINANCE4
            | gl::LUMINANCE8
            | gl::LUMINANCE12
            | gl::LUMINANCE16
            | gl::COMPRESSED_LUMINANCE
            | srgb::SLUMINANCE
            | srgb::SLUMINANCE8
            | srgb::COMPRESSED_SLUMINANCE => Luminance,
            2
            | gl::LUMINANCE_ALPHA
            | gl::LUMINANCE4_ALPHA4
            | gl::LUMINANCE6_ALPHA2
            | gl::LUMINANCE8_ALPHA8
            | gl::LUMINANCE12_ALPHA4
            | gl::LUMINANCE12_ALPHA12
            | gl::LUMINANCE16_ALPHA16
            | gl::COMPRESSED_LUMINANCE_ALPHA
            | srgb::SLUMINANCE_ALPHA
            | srgb::SLUMINANCE8_ALPHA8
            | srgb::COMPRESSED_SLUMINANCE_ALPHA => LuminanceAlpha,
            3
            | gl::RGB
            | gl::R3_G3_B2
            | gl::RGB4
            | gl::RGB5
            | gl::RGB8
            | gl::RGB10
            | gl::RGB12
            | gl::RGB16
            | gl::COMPRESSED_RGB
            | srgb::SRGB
            | srgb::SRGB8
            | srgb::COMPRESSED_SRGB => Rgb,
            4
            | gl::RGBA
            | gl::RGBA2
            | gl::RGBA4
            | gl::RGB5_A1
            | gl::RGBA8
            | gl::RGB10_A2
            | gl::RGBA12
            | gl::RGBA16
            | gl::COMPRESSED_RGBA
            | srgb::SRGB_ALPHA
            | srgb::SRGB8_ALPHA8
            | srgb::COMPRESSED_SRGB_ALPHA => Rgba,
            gl::ALPHA | gl::ALPHA4 | gl::ALPHA8 | gl::ALPHA12 | gl::ALPHA16 | gl::COMPRESSED_ALPHA => Alpha,
            gl::INTENSITY
            | gl::INTENSITY4
            | gl::INTENSITY8
            | gl::INTENSITY12
            | gl::INTENSITY16
            | gl::COMPRESSED_INTENSITY => Intensity,
            gl::RED | R8 | R16 | COMPRESSED_RED | R16F | R32F => Red,
            RG | RG8 | RG16 | COMPRESSED_RG | RG16F | RG32F => Rg,
            RGBA32F | RGBA16F => Rgba,
            RGB32F | RGB16F => Rgb,
            ALPHA32F | ALPHA16F => Alpha,
            INTENSITY32F | INTENSITY16F => Intensity,
            LUMINANCE32F | LUMINANCE16F => Luminance,
            LUMINANCE_ALPHA32F | LUMINANCE_ALPHA16F => LuminanceAlpha,
            _ => return None,
        })
    }

    /// The GL enum of this base format.
    pub fn gl_enum(self) -> GLenum {
        match self {
            BaseFormat::Alpha => gl::ALPHA,
            BaseFormat::Luminance => gl::LUMINANCE,
            BaseFormat::LuminanceAlpha => gl::LUMINANCE_ALPHA,
            BaseFormat::Intensity => gl::INTENSITY,
            BaseFormat::Rgb => gl::RGB,
            BaseFormat::Red => gl::RED,
            BaseFormat::Rg => RG,
            BaseFormat::Rgba => gl::RGBA,
        }
    }

    /// Converts an RGBA colour to this base format and expands it back to RGBA storage
    /// (used for texels and for the border colour, GL 2.1 §3.8.8).
    pub fn expand(self, c: [f32; 4]) -> [f32; 4] {
        let [r, g, b, a] = c;
        match self {
            BaseFormat::Alpha => [0.0, 0.0, 0.0, a],
            BaseFormat::Luminance => [r, r, r, 1.0],
            BaseFormat::LuminanceAlpha => [r, r, r, a],
            BaseFormat::Intensity => [r, r, r, r],
            BaseFormat::Rgb => [r, g, b, 1.0],
            BaseFormat::Red => [r, 0.0, 0.0, 1.0],
            BaseFormat::Rg => [r, g, 0.0, 1.0],
            BaseFormat::Rgba => [r, g, b, a],
        }
    }
}

/// GL_UNPACK_* / GL_PACK_* state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelStore {
    /// Row alignment: 1, 2, 4 or 8.
    pub alignment: i32,
    /// Row length in pixels (0 = width).
    pub row_length: i32,
    /// Rows skipped.
    pub skip_rows: i32,
    /// Pixels skipped per row.
    pub skip_pixels: i32,
}

impl Default for PixelStore {
    fn default() -> Self {
        Self { alignment: 4, row_length: 0, skip_rows: 0, skip_pixels: 0 }
    }
}

/// Components of a client format; None = not a valid client format.
pub fn format_components(format: GLenum) -> Option<usize> {
    Some(match format {
        gl::RED | gl::GREEN | gl::BLUE | gl::ALPHA | gl::LUMINANCE => 1,
        gl::LUMINANCE_ALPHA | RG => 2,
        gl::RGB | gl::BGR => 3,
        gl::RGBA | gl::BGRA | ABGR => 4,
        _ => return None,
    })
}

/// Bytes per component of a client type; None = not supported.
pub fn type_size(ty: GLenum) -> Option<usize> {
    Some(match ty {
        gl::UNSIGNED_BYTE | gl::BYTE => 1,
        gl::UNSIGNED_SHORT | gl::SHORT => 2,
        gl::UNSIGNED_INT | gl::INT | gl::FLOAT => 4,
        _ => return None,
    })
}

/// Whether `ty` names a GL pixel type at all (else INVALID_ENUM).
pub fn is_pixel_type(ty: GLenum) -> bool {
    // Packed and half-float types are GL enums (so wrong pairings are INVALID_OPERATION, as
    // in Mesa); the packed ones are converted by `packed.rs`, half floats not.
    type_size(ty).is_some()
        || matches!(ty, gl::BITMAP | 0x140B /* HALF_FLOAT */)
        || (0x8032..=0x8036).contains(&ty) // UNSIGNED_BYTE_3_3_2 .. UNSIGNED_INT_10_10_10_2
        || (0x8362..=0x8368).contains(&ty) // UNSIGNED_BYTE_2_3_3_REV .. UNSIGNED_INT_2_10_10_10_REV
}

/// Bytes per pixel of a client image: the element of a packed type (`packed.rs`), else
/// components × component size; None for an unknown or forbidden pairing.
pub fn pixel_bytes(format: GLenum, ty: GLenum) -> Option<usize> {
    match crate::packed::element_size(format, ty) {
        Some(r) => r.ok(),
        None => Some(format_components(format)? * type_size(ty)?),
    }
}

/// Bytes a client image of w×h needs under `store` (for bounds checks).
pub fn image_size(store: &PixelStore, w: usize, h: usize, format: GLenum, ty: GLenum) -> Option<usize> {
    let px = pixel_bytes(format, ty)?;
    if w == 0 || h == 0 {
        return Some(0);
    }
    // Whole bytes per pixel: the end falls on a byte.
    image_end_bits(store, w, h, 8 * px).map(|bits| bits / 8)
}

/// Bytes from one row's start to the next of a client image `w` pixels wide of `bits`-bit
/// pixels (BITMAP: 1) under `store`'s ROW_LENGTH and ALIGNMENT; None past the address space
/// (sizes and pixel-store values come from the program).
pub fn row_stride(store: &PixelStore, w: usize, bits: usize) -> Option<usize> {
    let row_len = if store.row_length > 0 { store.row_length as usize } else { w };
    let align = store.alignment.max(1) as usize;
    row_len.checked_mul(bits)?.div_ceil(8).div_ceil(align).checked_mul(align)
}

/// Where a `w`×`h` client image of `bits`-bit pixels ends under `store`, in bits from its
/// pointer: the last row's start (SKIP_ROWS counted) plus SKIP_PIXELS and the row's `w`
/// pixels, the last row's alignment padding not included. Callers round to bytes: up for
/// the bytes a bitmap touches, down for Mesa's `_mesa_image_offset` (pack buffer checks).
pub fn image_end_bits(store: &PixelStore, w: usize, h: usize, bits: usize) -> Option<usize> {
    let row = row_stride(store, w, bits)?;
    let skip_rows = usize::try_from(store.skip_rows.max(0)).ok()?;
    let skip_pixels = usize::try_from(store.skip_pixels.max(0)).ok()?;
    let last_row = row.checked_mul(skip_rows.checked_add(h.saturating_sub(1))?)?;
    last_row.checked_mul(8)?.checked_add(skip_pixels.checked_add(w)?.checked_mul(bits)?)
}

fn component(data: &[u8], at: usize, ty: GLenum) -> f32 {
    let b = |n: usize| data.get(at..at + n);
    match ty {
        gl::UNSIGNED_BYTE => b(1).map_or(0.0, |v| v[0] as f32 / 255.0),
        gl::BYTE => b(1).map_or(0.0, |v| ((v[0] as i8) as f32 / 127.0).max(-1.0)),
        gl::UNSIGNED_SHORT => b(2).map_or(0.0, |v| u16::from_ne_bytes([v[0], v[1]]) as f32 / 65535.0),
        gl::SHORT => b(2).map_or(0.0, |v| (i16::from_ne_bytes([v[0], v[1]]) as f32 / 32767.0).max(-1.0)),
        gl::UNSIGNED_INT => b(4).map_or(0.0, |v| u32::from_ne_bytes([v[0], v[1], v[2], v[3]]) as f32 / 4294967295.0),
        gl::INT => b(4).map_or(0.0, |v| (i32::from_ne_bytes([v[0], v[1], v[2], v[3]]) as f32 / 2147483647.0).max(-1.0)),
        gl::FLOAT => b(4).map_or(0.0, |v| f32::from_ne_bytes([v[0], v[1], v[2], v[3]])),
        _ => 0.0,
    }
}

/// GL 2.1 table 2.9: an integer component of type `ty` mapped to [0, 1] (unsigned) or
/// [−1, 1] (signed), as GL normalises integer colours and normals; other types unchanged.
pub fn normalize_int(ty: GLenum, x: f64) -> f64 {
    match ty {
        gl::UNSIGNED_BYTE => x / 255.0,
        gl::UNSIGNED_SHORT => x / 65535.0,
        gl::UNSIGNED_INT => x / f64::from(u32::MAX),
        gl::BYTE => (2.0 * x + 1.0) / 255.0,
        gl::SHORT => (2.0 * x + 1.0) / 65535.0,
        gl::INT => (2.0 * x + 1.0) / f64::from(u32::MAX),
        _ => x,
    }
}

/// Mesa's float → ubyte: clamp, scale, round to nearest.
pub fn to_unorm8(f: f32) -> u8 {
    (f.clamp(0.0, 1.0) * 255.0 + 0.5) as u8
}

/// Unpacks a client image into RGBA8 storage of `base`, rows bottom-first as given.
/// The caller has checked `data` holds [`image_size`] bytes.
pub fn unpack_to_storage(
    store: &PixelStore,
    w: usize,
    h: usize,
    format: GLenum,
    ty: GLenum,
    data: &[u8],
    base: BaseFormat,
) -> Vec<u8> {
    unpack_to_storage_with(store, None, w, h, format, ty, data, base)
}

/// [`unpack_to_storage`] with the colour part of the pixel transfer applied to the RGBA
/// values before the base-format conversion (GL 2.1 §3.6.5, §3.8.1).
#[allow(clippy::too_many_arguments)] // glTexImage's own parameters
pub fn unpack_to_storage_with(
    store: &PixelStore,
    transfer: Option<crate::pixelmap::ColorTransfer<'_>>,
    w: usize,
    h: usize,
    format: GLenum,
    ty: GLenum,
    data: &[u8],
    base: BaseFormat,
) -> Vec<u8> {
    let mut out = Vec::with_capacity(w * h * 4);
    for c in unpack_expanded(store, transfer, w, h, format, ty, data, base) {
        out.extend(c.map(to_unorm8));
    }
    out
}

/// A client image's RGBA values with the colour part of the pixel transfer applied, then
/// expanded to `base` (the float path of every texture upload, at any stored width).
#[allow(clippy::too_many_arguments)] // glTexImage's own parameters
pub(crate) fn unpack_expanded<'t>(
    store: &PixelStore,
    transfer: Option<crate::pixelmap::ColorTransfer<'t>>,
    w: usize,
    h: usize,
    format: GLenum,
    ty: GLenum,
    data: &[u8],
    base: BaseFormat,
) -> impl Iterator<Item = [f32; 4]> + 't {
    unpack_rgba(store, w, h, format, ty, data).into_iter().map(move |c| base.expand(transfer.map_or(c, |t| t.apply(c))))
}

/// Byte offset of pixel (x, y) of a client image and the bytes per pixel.
pub(crate) fn pixel_at(store: &PixelStore, w: usize, comps: usize, tsize: usize) -> impl Fn(usize, usize) -> usize {
    let px = comps * tsize;
    // The callers checked the image against `image_size`, so the stride exists.
    let row_bytes = row_stride(store, w, 8 * px).unwrap_or(0);
    let (sr, sp) = (store.skip_rows.max(0) as usize, store.skip_pixels.max(0) as usize);
    move |x, y| (sr + y) * row_bytes + (sp + x) * px
}

/// Unpacks a client image into RGBA floats (GL 2.1 §3.6.4: components converted to
/// [0, 1] or [−1, 1], then expanded to RGBA), rows bottom-first as given. Missing bytes
/// read as 0.
pub fn unpack_rgba(store: &PixelStore, w: usize, h: usize, format: GLenum, ty: GLenum, data: &[u8]) -> Vec<[f32; 4]> {
    let comps = format_components(format).unwrap_or(4);
    let packed = crate::packed::is_packed(ty);
    let tsize = type_size(ty).unwrap_or(1);
    let at = match crate::packed::element_size(format, ty) {
        Some(bytes) => pixel_at(store, w, 1, bytes.unwrap_or(1)),
        None => pixel_at(store, w, comps, tsize),
    };
    let mut out = Vec::with_capacity(w * h);
    for y in 0..h {
        for x in 0..w {
            let at = at(x, y);
            let raw = if packed {
                crate::packed::unpack(data, at, ty)
            } else {
                [0, 1, 2, 3].map(|i| if i < comps { component(data, at + i * tsize, ty) } else { 0.0 })
            };
            let c = |i: usize| raw[i];
            out.push(match format {
                gl::RED => [c(0), 0.0, 0.0, 1.0],
                gl::GREEN => [0.0, c(0), 0.0, 1.0],
                gl::BLUE => [0.0, 0.0, c(0), 1.0],
                gl::ALPHA => [0.0, 0.0, 0.0, c(0)],
                gl::LUMINANCE => [c(0), c(0), c(0), 1.0],
                gl::LUMINANCE_ALPHA => [c(0), c(0), c(0), c(1)],
                RG => [c(0), c(1), 0.0, 1.0],
                ABGR => [c(3), c(2), c(1), c(0)],
                gl::RGB => [c(0), c(1), c(2), 1.0],
                gl::BGR => [c(2), c(1), c(0), 1.0],
                gl::BGRA => [c(2), c(1), c(0), c(3)],
                _ => [c(0), c(1), c(2), c(3)],
            });
        }
    }
    out
}

/// Unpacks a one-component client image (DEPTH_COMPONENT) into floats in [0, 1] (signed
/// types clamp at 0), rows bottom-first.
pub fn unpack_components(store: &PixelStore, w: usize, h: usize, ty: GLenum, data: &[u8]) -> Vec<f32> {
    let tsize = type_size(ty).unwrap_or(1);
    let at = pixel_at(store, w, 1, tsize);
    (0..h).flat_map(|y| (0..w).map(move |x| (x, y))).map(|(x, y)| component(data, at(x, y), ty)).collect()
}

/// Packs RGBA8 pixels (bottom-first rows) into the client format for glReadPixels.
/// LUMINANCE is R+G+B clamped, as GL 2.1 §4.3.2 says. None for an unknown format or type,
/// or when the packed image is too large to allocate.
pub fn pack_from_rgba8(
    store: &PixelStore,
    w: usize,
    h: usize,
    format: GLenum,
    ty: GLenum,
    rgba: &[u8],
) -> Option<Vec<u8>> {
    pack_from_rgba8_with(store, None, w, h, format, ty, rgba)
}

/// [`pack_from_rgba8`] with the colour part of the pixel transfer applied to each pixel
/// read (GL 2.1 §4.3.2), the result clamped to [0, 1].
pub fn pack_from_rgba8_with(
    store: &PixelStore,
    transfer: Option<crate::pixelmap::ColorTransfer<'_>>,
    w: usize,
    h: usize,
    format: GLenum,
    ty: GLenum,
    rgba: &[u8],
) -> Option<Vec<u8>> {
    let packed = crate::packed::is_packed(ty);
    let tsize = if packed { 1 } else { type_size(ty)? };
    let px = pixel_bytes(format, ty)?;
    let row_bytes = row_stride(store, w, 8 * px)?;
    let total = image_size(store, w, h, format, ty)?;
    let mut out = crate::alloc::try_zeroed(total)?;
    for y in 0..h {
        let row = (store.skip_rows as usize + y) * row_bytes + store.skip_pixels as usize * px;
        for x in 0..w {
            let s = rgba.get((y * w + x) * 4..(y * w + x) * 4 + 4)?;
            let c = [0, 1, 2, 3].map(|i| s[i] as f32 / 255.0);
            let c = transfer.map_or(c, |t| t.apply(c).map(|v| v.clamp(0.0, 1.0)));
            let f = |i: usize| c[i];
            let vals: Vec<f32> = match format {
                gl::RED => vec![f(0)],
                gl::GREEN => vec![f(1)],
                gl::BLUE => vec![f(2)],
                gl::ALPHA => vec![f(3)],
                gl::LUMINANCE => vec![(f(0) + f(1) + f(2)).min(1.0)],
                gl::LUMINANCE_ALPHA => vec![(f(0) + f(1) + f(2)).min(1.0), f(3)],
                RG => vec![f(0), f(1)],
                ABGR => vec![f(3), f(2), f(1), f(0)],
                gl::RGB => vec![f(0), f(1), f(2)],
                gl::BGR => vec![f(2), f(1), f(0)],
                gl::BGRA => vec![f(2), f(1), f(0), f(3)],
                _ => vec![f(0), f(1), f(2), f(3)],
            };
            if packed {
                let at = row + x * px;
                if !crate::packed::pack(&vals, ty, out.get_mut(at..at + px)?) {
                    return None;
                }
                continue;
            }
            for (i, v) in vals.iter().enumerate() {
                let at = row + x * px + i * tsize;
                let dst = out.get_mut(at..at + tsize)?;
                match ty {
                    gl::UNSIGNED_BYTE => dst[0] = to_unorm8(*v),
                    gl::FLOAT => dst.copy_from_slice(&v.to_ne_bytes()),
                    gl::UNSIGNED_SHORT => dst.copy_from_slice(&((v * 65535.0 + 0.5) as u16).to_ne_bytes()),
                    gl::UNSIGNED_INT => dst.copy_from_slice(&((*v as f64 * 4294967295.0 + 0.5) as u32).to_ne_bytes()),
                    _ => dst[0] = to_unorm8(*v),
                }
            }
        }
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unpack_alignment_and_skip() {
        // 3x2 RGB bytes with alignment 4: rows are 9 bytes padded to 12.
        let mut data = vec![0u8; 24];
        data[12..15].copy_from_slice(&[10, 20, 30]);
        let s = PixelStore::default();
        assert_eq!(image_size(&s, 3, 2, gl::RGB, gl::UNSIGNED_BYTE), Some(21));
        let out = unpack_to_storage(&s, 3, 2, gl::RGB, gl::UNSIGNED_BYTE, &data, BaseFormat::Rgb);
        assert_eq!(&out[12..16], &[10, 20, 30, 255]);
        let s = PixelStore { skip_pixels: 1, ..s };
        let out =
            unpack_to_storage(&s, 2, 1, gl::RGB, gl::UNSIGNED_BYTE, &[0, 0, 0, 1, 2, 3, 4, 5, 6], BaseFormat::Rgba);
        assert_eq!(&out[..4], &[1, 2, 3, 255]);
    }

    #[test]
    fn base_formats_expand() {
        let out = unpack_to_storage(
            &PixelStore::default(),
            1,
            1,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            &[200, 100, 50, 25],
            BaseFormat::Luminance,
        );
        assert_eq!(out, vec![200, 200, 200, 255]);
        let out = unpack_to_storage(
            &PixelStore::default(),
            1,
            1,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            &[200, 100, 50, 25],
            BaseFormat::Alpha,
        );
        assert_eq!(out, vec![0, 0, 0, 25]);
        let f: Vec<u8> = [0.5f32, 1.0, 0.0, 2.0].iter().flat_map(|v| v.to_ne_bytes()).collect();
        let out = unpack_to_storage(&PixelStore::default(), 1, 1, gl::RGBA, gl::FLOAT, &f, BaseFormat::Rgba);
        assert_eq!(out, vec![128, 255, 0, 255]);
    }
}
