//! Returning imaging values to client memory (GL 2.1 §6.1.7–6.1.10, §4.3.2): RGBA groups
//! packed into any colour format and type under the pack state. Colour values convert as
//! glReadPixels converts them (GL 2.1 table 4.7); histogram counts are not normalised —
//! each type takes the count itself (saturated to the type's range, or to a packed field).

use crate::consts as gl;
use crate::pixels::{self, PixelStore};
use crate::GLenum;

/// What the values are.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Values {
    /// Colour components (normalised conversion; FLOAT as is).
    Color,
    /// Histogram counts (no normalisation).
    Counts,
}

/// The components `format` takes from an RGBA group, in client order (LUMINANCE is
/// R + G + B clamped for colours, as glReadPixels; the red count for counts).
fn components(format: GLenum, c: [f32; 4], values: Values) -> Vec<f32> {
    let [r, g, b, a] = c;
    let l = match values {
        Values::Color => (r + g + b).min(1.0),
        Values::Counts => r,
    };
    match format {
        gl::RED => vec![r],
        gl::GREEN => vec![g],
        gl::BLUE => vec![b],
        gl::ALPHA => vec![a],
        gl::LUMINANCE => vec![l],
        gl::LUMINANCE_ALPHA => vec![l, a],
        pixels::RG => vec![r, g],
        pixels::ABGR => vec![a, b, g, r],
        gl::RGB => vec![r, g, b],
        gl::BGR => vec![b, g, r],
        gl::BGRA => vec![b, g, r, a],
        _ => vec![r, g, b, a],
    }
}

/// One component into `dst` (the type's size).
fn put(v: f32, ty: GLenum, values: Values, dst: &mut [u8]) {
    let counts = values == Values::Counts;
    let v64 = f64::from(v);
    // Colours: GL 2.1 table 4.7 (Mesa's FLOAT_TO_*: signed types (2^b − 1)c − 1) / 2).
    let unsigned = |max: f64| if counts { v64.clamp(0.0, max) } else { (v64.clamp(0.0, 1.0) * max + 0.5).floor() };
    let signed = |max: f64| {
        if counts {
            v64.clamp(0.0, max)
        } else {
            ((v64.clamp(0.0, 1.0) * (2.0 * max + 1.0) - 1.0) / 2.0).round()
        }
    };
    match ty {
        gl::UNSIGNED_BYTE => dst[0] = unsigned(255.0) as u8,
        gl::BYTE => dst[0] = (signed(127.0) as i8) as u8,
        gl::UNSIGNED_SHORT => dst.copy_from_slice(&(unsigned(65535.0) as u16).to_ne_bytes()),
        gl::SHORT => dst.copy_from_slice(&(signed(32767.0) as i16).to_ne_bytes()),
        gl::UNSIGNED_INT => dst.copy_from_slice(&(unsigned(4294967295.0) as u32).to_ne_bytes()),
        gl::INT => dst.copy_from_slice(&(signed(2147483647.0) as i32).to_ne_bytes()),
        _ => dst.copy_from_slice(&v.to_ne_bytes()),
    }
}

/// `w`×`h` RGBA groups (bottom row first) packed under `store`; empty when the format or
/// type is not one of the pixel path's (the caller checked) or nothing fits in memory.
pub(crate) fn pack_image(
    store: &PixelStore,
    (w, h): (usize, usize),
    format: GLenum,
    ty: GLenum,
    rgba: &[[f32; 4]],
    values: Values,
) -> Vec<u8> {
    let (Some(px), Some(total)) = (pixels::pixel_bytes(format, ty), pixels::image_size(store, w, h, format, ty)) else {
        return Vec::new();
    };
    let Some(row_bytes) = pixels::row_stride(store, w, 8 * px) else { return Vec::new() };
    let layout = crate::packed::layout(ty);
    let tsize = if layout.is_some() { px } else { pixels::type_size(ty).unwrap_or(1) };
    // Bounded by the program's sizes: fallible, as every client-sized allocation.
    let Some(mut out) = crate::alloc::try_zeroed(total) else { return Vec::new() };
    for y in 0..h {
        let row = (store.skip_rows.max(0) as usize + y) * row_bytes + store.skip_pixels.max(0) as usize * px;
        for x in 0..w {
            let Some(c) = rgba.get(y * w + x) else { continue };
            let vals = components(format, *c, values);
            let at = row + x * px;
            let Some(dst) = out.get_mut(at..at + px) else { continue };
            match layout {
                Some((_, fields, _)) => {
                    // A count fills its field up to the field's largest value.
                    let vals: Vec<f32> = match values {
                        Values::Color => vals,
                        Values::Counts => vals
                            .iter()
                            .zip(fields)
                            .map(|(v, &n)| {
                                let max = ((1u32 << n) - 1) as f32;
                                v.min(max) / max
                            })
                            .collect(),
                    };
                    crate::packed::pack(&vals, ty, dst);
                }
                None => {
                    for (i, v) in vals.iter().enumerate() {
                        put(*v, ty, values, &mut dst[i * tsize..(i + 1) * tsize]);
                    }
                }
            }
        }
    }
    out
}

/// One row of `n` groups (glGetColorTable, glGetHistogram, glGetMinmax).
pub(crate) fn pack(
    store: &PixelStore,
    n: usize,
    format: GLenum,
    ty: GLenum,
    rgba: &[[f32; 4]],
    values: Values,
) -> Vec<u8> {
    pack_image(store, (n, 1), format, ty, rgba, values)
}
