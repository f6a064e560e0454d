//! Polygon stipple: glPolygonStipple, glGetPolygonStipple and GL_POLYGON_STIPPLE — the
//! calls, their state, the POLYGON_STIPPLE_BIT / ENABLE_BIT groups and list ops.
//!
//! The 32×32 pattern is kept as 32 row words (bit x of row y set: the fragment at window
//! (x mod 32, y mod 32) is drawn) and reaches the fragment shader as a uniform; the shader
//! discards the others for filled polygons only (GL 2.1 §3.5.2).

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::pixels::PixelStore;

/// The pattern's row words, all bits set initially (GL's initial pattern is all ones).
pub type Pattern = [u32; 32];

/// Stipple state (kept in `Raster`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StippleState {
    /// GL_POLYGON_STIPPLE.
    pub enabled: bool,
    /// The pattern.
    pub pattern: Pattern,
}

impl Default for StippleState {
    fn default() -> Self {
        Self { enabled: false, pattern: [u32::MAX; 32] }
    }
}

/// Bytes per row and the offset of bit 0 of row 0 of a 32×32 bitmap under `s` (GL 2.1
/// §3.6.4 for GL_BITMAP: rows of ceil(l / 8) bytes rounded up to the alignment, l =
/// ROW_LENGTH or the width; SKIP_PIXELS counts bits).
fn layout(s: &PixelStore) -> (usize, usize) {
    // One-bit pixels of a 32-wide image: no overflow from i32 pixel-store values.
    let row = crate::pixels::row_stride(s, 32, 1).unwrap_or(0);
    (row, s.skip_rows.max(0) as usize * row * 8 + s.skip_pixels.max(0) as usize)
}

/// Bytes a 32×32 bitmap spans under `s` (usize::MAX where that overflows: no client
/// array is that long).
pub fn bitmap_len(s: &PixelStore) -> usize {
    crate::pixels::image_end_bits(s, 32, 32, 1).map_or(usize::MAX, |bits| bits.div_ceil(8))
}

/// Reads a pattern from client bytes (most significant bit first, as GL with
/// UNPACK_LSB_FIRST false).
pub fn unpack(mask: &[u8], s: &PixelStore) -> Option<Pattern> {
    if mask.len() < bitmap_len(s) {
        return None;
    }
    let (row, first) = layout(s);
    Some(std::array::from_fn(|y| {
        (0..32).fold(0u32, |w, x| {
            let bit = first + y * row * 8 + x;
            if mask[bit / 8] & (0x80 >> (bit % 8)) != 0 {
                w | 1 << x
            } else {
                w
            }
        })
    }))
}

/// Writes a pattern into client bytes under the pack state: the bytes each row touches are
/// written whole (the bits around the row are zero, as Mesa writes them), others are kept.
pub fn pack(p: &Pattern, out: &mut [u8], s: &PixelStore) -> bool {
    if out.len() < bitmap_len(s) {
        return false;
    }
    let (row, first) = layout(s);
    for (y, w) in p.iter().enumerate() {
        let start = first + y * row * 8;
        out[start / 8..=(start + 31) / 8].fill(0);
        for x in (0..32).filter(|x| w & (1 << x) != 0) {
            let bit = start + x;
            out[bit / 8] |= 0x80u8 >> (bit % 8);
        }
    }
    true
}

/// glPolygonStipple.
pub(crate) fn polygon_stipple<B: Backend>(ctx: &mut GlContext<B>, mask: &[u8]) {
    // Unpacked at the call, so a list keeps the pattern as the unpack state read it
    // when compiled (GL 2.1 §5.4).
    let store = ctx.textures.unpack;
    match unpack(mask, &store) {
        Some(p) => set_pattern(ctx, p),
        None if ctx.in_begin() => {}
        None => ctx.set_error_why(
            gl::INVALID_OPERATION,
            format_args!("mask has {} bytes, {} needed", mask.len(), bitmap_len(&store)),
        ),
    }
}

/// Replays a compiled glPolygonStipple.
pub(crate) fn set_pattern<B: Backend>(ctx: &mut GlContext<B>, p: Pattern) {
    if ctx.record(|| crate::lists::ListOp::PolygonStipple(p)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    if ctx.raster.stipple.pattern != p {
        ctx.raster.stipple.pattern = p;
        ctx.dirty();
    }
}

/// glGetPolygonStipple (not compiled into lists).
pub(crate) fn get_polygon_stipple<B: Backend>(ctx: &mut GlContext<B>, out: &mut [u8]) {
    if ctx.in_begin() {
        return;
    }
    let store = ctx.textures.pack;
    let p = ctx.raster.stipple.pattern;
    if !pack(&p, out, &store) {
        ctx.set_error_why(
            gl::INVALID_OPERATION,
            format_args!("buffer has {} bytes, {} needed", out.len(), bitmap_len(&store)),
        );
    }
}

/// The uniform form of the pattern: row y is word y % 4 of vector y / 4.
pub(crate) fn uniform(p: &Pattern) -> [[u32; 4]; 8] {
    std::array::from_fn(|i| std::array::from_fn(|j| p[i * 4 + j]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unpack_and_pack_round_trip_with_skips_and_alignment() {
        let s = PixelStore { alignment: 8, row_length: 40, skip_rows: 2, skip_pixels: 3 };
        let n = bitmap_len(&s);
        let bytes: Vec<u8> = (0..n).map(|i| (i * 37 + 11) as u8).collect();
        let p = unpack(&bytes, &s).unwrap();
        let mut out = vec![0u8; n];
        assert!(pack(&p, &mut out, &s));
        assert_eq!(unpack(&out, &s), Some(p));
        // Default store: 4 bytes per row, MSB = leftmost pixel.
        let mut m = [0u8; 128];
        m[0] = 0x80;
        m[4 * 31 + 3] = 0x01;
        let p = unpack(&m, &PixelStore::default()).unwrap();
        assert_eq!((p[0], p[31], p[1]), (1, 1 << 31, 0));
        assert_eq!(unpack(&m[..127], &PixelStore::default()), None);
    }
}
