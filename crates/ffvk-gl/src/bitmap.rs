//! glBitmap (GL 2.1 §3.7): a bitmap read under the unpack state (alignment, row length,
//! skips, UNPACK_LSB_FIRST) whose set bits become fragments with the raster colour, texture
//! coordinates and z, drawn through the per-fragment operations (`pixfrag.rs`); then the
//! raster position moves by (xmove, ymove). A NULL bitmap only moves it; an invalid raster
//! position ignores the call. Pixel zoom does not apply to bitmaps.

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::pixels::PixelStore;

/// The bitmap's bits as GL unpacked them (at the call, or when a list was compiled).
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Bits {
    /// NULL: move the raster position only.
    Null,
    /// One flag per pixel, rows bottom-first.
    Set(Vec<bool>),
    /// The client slice was shorter than the unpack state needs (bytes given, needed).
    Short(usize, usize),
}

/// A glBitmap call.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct BitmapOp {
    pub(crate) size: (i32, i32),
    pub(crate) orig: [f32; 2],
    pub(crate) moved: [f32; 2],
    pub(crate) bits: Bits,
}

/// Bit index of (0, 0) and bits per row of a `w`-wide bitmap under `s` (§3.6.4: rows of
/// ceil(l / 8) bytes padded to the alignment, SKIP_PIXELS counting bits).
fn layout(s: &PixelStore, w: usize) -> (usize, usize) {
    let row = crate::pixels::row_stride(s, w, 1).unwrap_or(0) * 8;
    (s.skip_rows.max(0) as usize * row + s.skip_pixels.max(0) as usize, row)
}

/// Bytes a `w`×`h` bitmap spans under `s` (usize::MAX where that overflows: no client
/// array is that long).
pub fn bitmap_bytes(s: &PixelStore, w: usize, h: usize) -> usize {
    if w == 0 || h == 0 {
        return 0;
    }
    crate::pixels::image_end_bits(s, w, h, 1).map_or(usize::MAX, |bits| bits.div_ceil(8))
}

/// Unpacks a bitmap (most significant bit first unless `lsb_first`).
pub(crate) fn unpack(s: &PixelStore, lsb_first: bool, w: usize, h: usize, data: &[u8]) -> Bits {
    let need = bitmap_bytes(s, w, h);
    if data.len() < need {
        return Bits::Short(data.len(), need);
    }
    let (first, row) = layout(s, w);
    let bit = |i: usize| {
        let m = if lsb_first { 1u8 << (i % 8) } else { 0x80u8 >> (i % 8) };
        data[i / 8] & m != 0
    };
    Bits::Set((0..h).flat_map(|y| (0..w).map(move |x| first + y * row + x)).map(bit).collect())
}

/// glBitmap.
#[allow(clippy::too_many_arguments)] // glBitmap's own parameters
pub(crate) fn bitmap<B: Backend>(
    ctx: &mut GlContext<B>,
    w: i32,
    h: i32,
    orig: [f32; 2],
    moved: [f32; 2],
    data: Option<&[u8]>,
) {
    let (store, lsb) = (ctx.textures.unpack, ctx.raster.pixel.lsb_first[0]);
    let bits = |w: i32, h: i32| match data {
        None => Bits::Null,
        Some(d) => unpack(&store, lsb, w.max(0) as usize, h.max(0) as usize, d),
    };
    let op = || BitmapOp { size: (w, h), orig, moved, bits: bits(w, h) };
    if ctx.record(|| crate::lists::ListOp::Pixel(crate::pixelmap::PixelOp::Bitmap(Box::new(op())))) {
        return;
    }
    execute(ctx, &op())
}

/// Executes a glBitmap (at the call or from a list).
pub(crate) fn execute<B: Backend>(ctx: &mut GlContext<B>, op: &BitmapOp) {
    if ctx.in_begin() {
        return;
    }
    let (w, h) = op.size;
    if w < 0 || h < 0 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    if !ctx.raster_pos.valid {
        return;
    }
    if let Bits::Short(have, need) = op.bits {
        return ctx.set_error_why(gl::INVALID_OPERATION, format_args!("bitmap has {have} bytes, {need} needed"));
    }
    if !ctx.framebuffer_complete() {
        return;
    }
    if let Bits::Set(bits) = &op.bits {
        // Mesa: the lower-left corner is floor(raster − origin + 0.0001).
        let [x, y, _] = ctx.raster_pos.window;
        let corner = [(x - op.orig[0] + 1e-4).floor(), (y - op.orig[1] + 1e-4).floor()];
        let src = crate::pixfrag::Source::Mask(bits);
        crate::pixfrag::emit(ctx, corner, [1.0, 1.0], w as usize, h as usize, src);
    }
    let rp = &mut ctx.raster_pos.window;
    rp[0] += op.moved[0];
    rp[1] += op.moved[1];
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bits_follow_the_unpack_state() {
        let s = PixelStore { alignment: 1, ..PixelStore::default() };
        // 10 wide: two bytes per row.
        assert_eq!(bitmap_bytes(&s, 10, 2), 4);
        let Bits::Set(b) = unpack(&s, false, 10, 1, &[0x80, 0x40]) else { panic!() };
        assert!(b[0] && b[9] && !b[1]);
        let Bits::Set(b) = unpack(&s, true, 10, 1, &[0x01, 0x02]) else { panic!() };
        assert!(b[0] && b[9] && !b[1]);
        let s = PixelStore { skip_pixels: 3, ..s };
        let Bits::Set(b) = unpack(&s, false, 2, 1, &[0x10]) else { panic!() };
        assert_eq!(b, vec![true, false]);
        assert_eq!(unpack(&s, false, 8, 2, &[0]), Bits::Short(1, 3));
    }
}
