//! GLU helpers that need a context: gluBuild2DMipmaps, matching SGI GLU's images.
//!
//! The pure part ([`mipmap_chain`], [`nearest_power`], [`closest_fit`], [`scale_box`],
//! [`halve`]) reproduces the arithmetic of SGI GLU's `libutil/mipmap.c` (the code in
//! Mesa's libGLU, Debian's libglu1-mesa) so that the chain it builds is byte-identical to
//! real GLU for UNSIGNED_BYTE data; FLOAT data follows GLU's float routines bit for bit.
//! The reference hashes in the tests were produced by calling the real libGLU.so.1 on
//! Mesa llvmpipe and reading every level back with glGetTexImage.
//!
//! GLU quirks kept on purpose, because they are what real GLU produces: a resize that keeps
//! the height (a 1-high image, or a power-of-two height with another width) leaves the last
//! output row black, and a 1-high one entirely black (see [`scale_box`]); 1D halving
//! truncates while 2D halving rounds.
//!
//! The one deliberate difference: GLU uploads a resized level 0 under the caller's
//! UNPACK_ALIGNMENT although it packed that image tightly, so with rows that are not a
//! multiple of the alignment (e.g. a 1×8 RGB level at the default 4) GL reads garbage past
//! the rows. ffvk uploads the level GLU computed; levels 1.. are unaffected in both.

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::pixels::PixelStore;
use crate::{GLenum, Gl};

/// GLU_INVALID_ENUM.
const GLU_INVALID_ENUM: i32 = 100900;
/// GLU_INVALID_VALUE.
const GLU_INVALID_VALUE: i32 = 100901;

/// GLU's `nearestPower`: the power of two nearest to `v`, rounding up once `v` reaches
/// 1.5·2^k (96 → 128, 95 → 64, 3 → 4). GLU gets this by shifting until 1 or 3 is left, i.e.
/// it looks at the two leading bits; 0 (a GLU error, -1) maps to 0 here.
pub fn nearest_power(v: u32) -> u32 {
    if v == 0 {
        return 0;
    }
    let top = 31 - v.leading_zeros();
    // The bit below the leading one decides: set means v >= 1.5 * 2^top.
    let round_up = top > 0 && (v >> (top - 1)) & 1 == 1;
    if round_up {
        // 2^(top+1) overflows u32 only for v >= 3 * 2^30; saturate there (GLU overflows).
        1u32.checked_shl(top + 1).unwrap_or(1 << 31)
    } else {
        1 << top
    }
}

/// GLU's `closestFit` for a GL ≥ 1.1 context: both sides go to [`nearest_power`], then both
/// are halved together until a proxy texture of the level-1 size would be accepted by a
/// context whose GL_MAX_TEXTURE_SIZE is `max_size`. Real GLU asks the proxy
/// (PROXY_TEXTURE_2D at level 1, half size); a conforming proxy accepts level 1 exactly
/// when each side is at most `max_size >> 1`, so this is computed here instead of issuing
/// proxy calls. Should even 1×1 be refused (`max_size` < 2), GLU falls back to clamping
/// each side to `max_size` on its own, as done here.
pub fn closest_fit(w: u32, h: u32, max_size: u32) -> (u32, u32) {
    let (np_w, np_h) = (nearest_power(w), nearest_power(h));
    let (mut pw, mut ph) = (np_w, np_h);
    let level1_max = max_size >> 1;
    loop {
        // Level-1 size, each side clamped at 1 as GLU does.
        let w1 = if pw > 1 { pw >> 1 } else { pw };
        let h1 = if ph > 1 { ph >> 1 } else { ph };
        if w1 <= level1_max && h1 <= level1_max {
            return (pw, ph);
        }
        if pw <= 1 && ph <= 1 {
            return (np_w.min(max_size).max(1), np_h.min(max_size).max(1));
        }
        pw = w1;
        ph = h1;
    }
}

/// One component type GLU's 2D mipmap code handles: how it is read into the float box
/// filter, written back, and averaged by the 2×2 and 1D halving routines.
trait Texel: Copy + Default {
    /// Value as GLU feeds it to the float accumulators.
    fn to_f32(self) -> f32;
    /// `totals / area` stored back the way C's float → type conversion does.
    fn from_total(total: f32, area: f32) -> Self;
    /// halveImage's 2×2 average; `a, b` are the upper pair, `c, d` the lower pair.
    fn avg4(a: Self, b: Self, c: Self, d: Self) -> Self;
    /// halve1Dimage's pair average.
    fn avg2(a: Self, b: Self) -> Self;
}

impl Texel for u8 {
    fn to_f32(self) -> f32 {
        f32::from(self)
    }
    fn from_total(total: f32, area: f32) -> Self {
        // C converts float → unsigned char by truncation; on x86-64 GCC does it through a
        // 32-bit integer and keeps the low byte, which `as i32 as u8` mirrors.
        (total / area) as i32 as u8
    }
    fn avg4(a: Self, b: Self, c: Self, d: Self) -> Self {
        // halveImage_ubyte rounds: (a+b+c+d+2)/4.
        ((u32::from(a) + u32::from(b) + u32::from(c) + u32::from(d) + 2) / 4) as u8
    }
    fn avg2(a: Self, b: Self) -> Self {
        // halve1Dimage_ubyte truncates: (a+b)/2, no rounding term.
        ((u32::from(a) + u32::from(b)) / 2) as u8
    }
}

impl Texel for f32 {
    fn to_f32(self) -> f32 {
        self
    }
    fn from_total(total: f32, area: f32) -> Self {
        total / area
    }
    fn avg4(a: Self, b: Self, c: Self, d: Self) -> Self {
        // Same left-to-right summation order as halveImage_float.
        (((a + b) + c) + d) / 4.0
    }
    fn avg2(a: Self, b: Self) -> Self {
        (a + b) / 2.0
    }
}

/// Number of elements of a tight `w`×`h` image with `c` components, if it fits in usize.
fn elems(w: usize, h: usize, c: usize) -> Option<usize> {
    w.checked_mul(h)?.checked_mul(c)
}

/// Checks the arguments shared by the public image helpers.
fn check_image<T>(components: usize, w: u32, h: u32, src: &[T]) -> Option<usize> {
    if !(1..=4).contains(&components) || w == 0 || h == 0 {
        return None;
    }
    let n = elems(w as usize, h as usize, components)?;
    (src.len() >= n).then_some(n)
}

/// GLU's halveImage_* / halve1Dimage_* on a tightly packed image.
fn halve_generic<T: Texel>(c: usize, w: usize, h: usize, src: &[T]) -> Vec<T> {
    let at = |i: usize| src.get(i).copied().unwrap_or_default();
    if w == 1 && h == 1 {
        // GLU asserts against this; the only sensible half of 1×1 is itself.
        return (0..c).map(at).collect();
    }
    if w == 1 || h == 1 {
        // A single row or column: the tight layout steps by one pixel either way. GLU only
        // halves even lengths; an odd trailing texel is dropped.
        let n = w.max(h) / 2;
        let mut out = Vec::with_capacity(n * c);
        for j in 0..n {
            for k in 0..c {
                out.push(T::avg2(at(2 * j * c + k), at((2 * j + 1) * c + k)));
            }
        }
        return out;
    }
    let (nw, nh) = (w / 2, h / 2);
    let row = w * c;
    let mut out = Vec::with_capacity(nw * nh * c);
    for i in 0..nh {
        for j in 0..nw {
            let base = 2 * i * row + 2 * j * c;
            for k in 0..c {
                let t = base + k;
                out.push(T::avg4(at(t), at(t + c), at(t + row), at(t + row + c)));
            }
        }
    }
    out
}

/// GLU's scale_internal_* box filter, step for step (same float operations in the same
/// order), including its quirks: the output is truncated, not rounded; edge positions are
/// accumulated incrementally (`high_float` may reach exactly 1.0 without carrying); and
/// the left/right edge columns of boxes taller than two input rows drift one texel right
/// per row, because GLU advances those pointers inside its component loop. Reads GLU would
/// make past the end of the image (always with weight ~0) read 0 here instead.
fn scale_generic<T: Texel>(c: usize, win: usize, hin: usize, src: &[T], wout: usize, hout: usize) -> Vec<T> {
    if win == wout * 2 && hin == hout * 2 {
        return halve_generic(c, win, hin, src);
    }
    let g = c as i64; // group size in elements
    let ys = (win * c) as i64; // row size in elements (tight)
    let at = |i: i64| -> f32 { usize::try_from(i).ok().and_then(|i| src.get(i)).copied().unwrap_or_default().to_f32() };
    let add = |totals: &mut [f32; 4], base: i64, percent: f32| {
        for (k, t) in totals.iter_mut().enumerate().take(c) {
            *t += at(base + k as i64) * percent;
        }
    };

    let convy = hin as f32 / hout as f32;
    let convx = win as f32 / wout as f32;
    let convy_int = convy.floor() as i64;
    let convy_float = convy - convy_int as f32;
    let convx_int = convx.floor() as i64;
    let convx_float = convx - convx_int as f32;
    let area = convx * convy;

    let mut out = vec![T::default(); wout * hout * c];
    let (mut lowy_int, mut lowy_float) = (0i64, 0f32);
    let (mut highy_int, mut highy_float) = (convy_int, convy_float);
    for i in 0..hout {
        // GLU clamps the row here (not the column) to stay inside the input.
        if highy_int >= hin as i64 {
            highy_int = hin as i64 - 1;
        }
        let (mut lowx_int, mut lowx_float) = (0i64, 0f32);
        let (mut highx_int, mut highx_float) = (convx_int, convx_float);
        for j in 0..wout {
            let mut totals = [0f32; 4];
            let xindex = lowx_int * g;
            if highy_int > lowy_int && highx_int > lowx_int {
                // First row of the box.
                let y_percent = 1.0 - lowy_float;
                let mut temp = xindex + lowy_int * ys;
                add(&mut totals, temp, y_percent * (1.0 - lowx_float));
                let mut left = temp;
                for _ in lowx_int + 1..highx_int {
                    temp += g;
                    add(&mut totals, temp, y_percent);
                }
                temp += g;
                let mut right = temp;
                add(&mut totals, temp, y_percent * highx_float);
                // Last row of the box.
                let y_percent = highy_float;
                let mut temp = xindex + highy_int * ys;
                add(&mut totals, temp, y_percent * (1.0 - lowx_float));
                for _ in lowx_int + 1..highx_int {
                    temp += g;
                    add(&mut totals, temp, y_percent);
                }
                temp += g;
                add(&mut totals, temp, y_percent * highx_float);
                // First and last column; `left`/`right` keep their per-component advance
                // across rows, exactly like GLU's pointers.
                for _ in lowy_int + 1..highy_int {
                    left += ys;
                    right += ys;
                    for t in totals.iter_mut().take(c) {
                        *t += at(left) * (1.0 - lowx_float) + at(right) * highx_float;
                        left += 1;
                        right += 1;
                    }
                }
            } else if highy_int > lowy_int {
                // The box is inside one input column.
                let x_percent = highx_float - lowx_float;
                let mut temp = xindex + lowy_int * ys;
                add(&mut totals, temp, (1.0 - lowy_float) * x_percent);
                for _ in lowy_int + 1..highy_int {
                    temp += ys;
                    add(&mut totals, temp, x_percent);
                }
                temp += ys;
                add(&mut totals, temp, x_percent * highy_float);
            } else if highx_int > lowx_int {
                // The box is inside one input row.
                let y_percent = highy_float - lowy_float;
                let mut temp = xindex + lowy_int * ys;
                add(&mut totals, temp, (1.0 - lowx_float) * y_percent);
                for _ in lowx_int + 1..highx_int {
                    temp += g;
                    add(&mut totals, temp, y_percent);
                }
                temp += g;
                add(&mut totals, temp, y_percent * highx_float);
            } else {
                // The box is inside one input texel.
                let percent = (highy_float - lowy_float) * (highx_float - lowx_float);
                add(&mut totals, xindex + lowy_int * ys, percent);
            }
            // Texels wholly inside the box.
            let mut temp0 = xindex + g + (lowy_int + 1) * ys;
            for _ in lowy_int + 1..highy_int {
                let mut temp = temp0;
                for _ in lowx_int + 1..highx_int {
                    add(&mut totals, temp, 1.0);
                    temp += g;
                }
                temp0 += ys;
            }
            let o = (j + i * wout) * c;
            for (k, t) in totals.iter().enumerate().take(c) {
                if let Some(d) = out.get_mut(o + k) {
                    *d = T::from_total(*t, area);
                }
            }
            lowx_int = highx_int;
            lowx_float = highx_float;
            highx_int += convx_int;
            highx_float += convx_float;
            if highx_float > 1.0 {
                highx_float -= 1.0;
                highx_int += 1;
            }
        }
        lowy_int = highy_int;
        lowy_float = highy_float;
        highy_int += convy_int;
        highy_float += convy_float;
        if highy_float > 1.0 {
            highy_float -= 1.0;
            highy_int += 1;
        }
    }
    out
}

/// Resamples a tightly packed `win`×`hin` byte image with `components` (1–4) bytes per
/// texel to `wout`×`hout` with GLU's area-weighted box filter (scale_internal_ubyte):
/// each output texel averages the input area it covers, with fractional weights at the
/// edges, and the result is truncated. An exact 2:1 reduction is [`halve`], as in GLU.
/// Like GLU, when `hout == hin` the boxes of the last output row come out empty (0): GLU
/// clamps the box's bottom row index into the image before using it, which collapses that
/// row's boxes.
/// None when a size is 0, `components` is out of range or `src` is too short.
pub fn scale_box(components: usize, win: u32, hin: u32, src: &[u8], wout: u32, hout: u32) -> Option<Vec<u8>> {
    check_image(components, win, hin, src)?;
    elems(wout as usize, hout as usize, components).filter(|_| wout > 0 && hout > 0)?;
    Some(scale_generic(components, win as usize, hin as usize, src, wout as usize, hout as usize))
}

/// Halves a tightly packed `w`×`h` byte image as GLU's halveImage_ubyte does: 2×2 boxes
/// averaged with rounding, (a+b+c+d+2)/4; once a side is 1 it averages pairs along the
/// other side with truncation, (a+b)/2 (halve1Dimage_ubyte). Output is
/// max(w/2,1)×max(h/2,1). None when a size is 0, `components` is out of range or `src` is
/// too short.
pub fn halve(components: usize, w: u32, h: u32, src: &[u8]) -> Option<Vec<u8>> {
    check_image(components, w, h, src)?;
    Some(halve_generic(components, w as usize, h as usize, src))
}

/// The whole chain, given the resize and halve steps for one texel type: level 0 is the
/// input when it already has the target size (GLU uploads the caller's image unchanged
/// then), else the box-filtered resize; each further level halves the one above.
fn chain_with<T: Clone>(
    w: u32,
    h: u32,
    c: usize,
    src: &[T],
    max_size: u32,
    scale: impl Fn(&[T], u32, u32) -> Option<Vec<T>>,
    half: impl Fn(&[T], u32, u32) -> Option<Vec<T>>,
) -> Vec<(u32, u32, Vec<T>)> {
    let Some(n) = check_image(c, w, h, src) else { return Vec::new() };
    let (nw, nh) = closest_fit(w, h, max_size);
    let top = if (nw, nh) == (w, h) { Some(src[..n].to_vec()) } else { scale(src, nw, nh) };
    let Some(top) = top else { return Vec::new() };
    let mut levels = vec![(nw, nh, top)];
    let (mut cw, mut ch) = (nw, nh);
    while cw > 1 || ch > 1 {
        let Some(next) = levels.last().and_then(|(_, _, img)| half(img, cw, ch)) else { break };
        cw = (cw / 2).max(1);
        ch = (ch / 2).max(1);
        levels.push((cw, ch, next));
    }
    levels
}

/// gluBuild2DMipmaps's images for a tightly packed `w`×`h` byte image with `components`
/// (1–4) bytes per texel, top level first down to 1×1: level 0 has GLU's
/// [`closest_fit`] size for a GL_MAX_TEXTURE_SIZE of `max_size` (resized with
/// [`scale_box`] when that differs from w×h, else the input unchanged), and each further
/// level is the [`halve`] of the one above. Empty when a size is 0, `components` is out
/// of range or `tight_bytes` is shorter than w·h·components.
pub fn mipmap_chain(w: u32, h: u32, components: usize, tight_bytes: &[u8], max_size: u32) -> Vec<(u32, u32, Vec<u8>)> {
    chain_with(
        w,
        h,
        components,
        tight_bytes,
        max_size,
        |src, nw, nh| scale_box(components, w, h, src, nw, nh),
        |img, cw, ch| halve(components, cw, ch, img),
    )
}

/// [`mipmap_chain`] for FLOAT components, with GLU's float routines (halveImage_float
/// averages without rounding; the box filter is the same as for bytes, not truncated).
fn mipmap_chain_f32(w: u32, h: u32, c: usize, src: &[f32], max_size: u32) -> Vec<(u32, u32, Vec<f32>)> {
    chain_with(
        w,
        h,
        c,
        src,
        max_size,
        |src, nw, nh| Some(scale_generic(c, w as usize, h as usize, src, nw as usize, nh as usize)),
        |img, cw, ch| Some(halve_generic(c, cw as usize, ch as usize, img)),
    )
}

/// Copies the client image out of `data` into a tight image, with GLU's own layout rules
/// (row stride = ROW_LENGTH or width groups, padded to ALIGNMENT; SKIP_ROWS rows and
/// SKIP_PIXELS groups skipped). None when `data` is too short.
fn unpack_tight(data: &[u8], w: usize, h: usize, group: usize, store: &PixelStore) -> Option<Vec<u8>> {
    // GL rejects negative values and alignments other than 1, 2, 4, 8; stay safe anyway.
    let nonneg = |v: i32| usize::try_from(v).unwrap_or(0);
    let alignment = nonneg(store.alignment).max(1);
    let groups_per_line = if store.row_length > 0 { nonneg(store.row_length) } else { w };
    let row = groups_per_line.checked_mul(group)?;
    let stride = row.div_ceil(alignment).checked_mul(alignment)?;
    let start =
        nonneg(store.skip_rows).checked_mul(stride)?.checked_add(nonneg(store.skip_pixels).checked_mul(group)?)?;
    let line = w.checked_mul(group)?;
    let mut out = Vec::with_capacity(line.checked_mul(h)?);
    for y in 0..h {
        let s = y.checked_mul(stride)?.checked_add(start)?;
        out.extend_from_slice(data.get(s..s.checked_add(line)?)?);
    }
    Some(out)
}

/// gluBuild2DMipmaps: returns 0 or a GLU error code (GLU_INVALID_VALUE = 100901,
/// GLU_INVALID_ENUM = 100900).
///
/// Formats: RED, GREEN, BLUE, ALPHA, LUMINANCE, LUMINANCE_ALPHA, RGB, BGR, RGBA, BGRA;
/// types UNSIGNED_BYTE (byte-identical to SGI GLU) and FLOAT (GLU's float path). Reads
/// the client image with the caller's UNPACK_ALIGNMENT/ROW_LENGTH/SKIP_ROWS/SKIP_PIXELS,
/// uploads every level of the chain (see [`mipmap_chain`]) with tight unpack state and
/// restores the caller's values. UNPACK_SWAP_BYTES is not consulted.
#[allow(clippy::too_many_arguments)]
pub(crate) fn build_2d_mipmaps<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    internal_format: i32,
    width: i32,
    height: i32,
    format: GLenum,
    ty: GLenum,
    data: &[u8],
) -> i32 {
    // GLU checks format and type (checkMipmapArgs) before the sizes.
    let Some(components) = crate::pixels::format_components(format) else { return GLU_INVALID_ENUM };
    let element_size = match ty {
        gl::UNSIGNED_BYTE => 1,
        gl::FLOAT => 4,
        _ => return GLU_INVALID_ENUM,
    };
    // GLU leaves the target to glTexImage2D, which would reject it with GL_INVALID_ENUM;
    // refusing up front keeps the proxy-free size choice below meaningful.
    let is_face = (gl::TEXTURE_CUBE_MAP_POSITIVE_X..=gl::TEXTURE_CUBE_MAP_NEGATIVE_Z).contains(&target);
    if target != gl::TEXTURE_2D && !is_face {
        return GLU_INVALID_ENUM;
    }
    if width < 1 || height < 1 {
        return GLU_INVALID_VALUE;
    }
    let (w, h) = (width as u32, height as u32);

    let mut get = |pname: GLenum| ctx.get_integer_v(pname).first().copied().unwrap_or(0);
    let saved = [
        (gl::UNPACK_ALIGNMENT, get(gl::UNPACK_ALIGNMENT)),
        (gl::UNPACK_ROW_LENGTH, get(gl::UNPACK_ROW_LENGTH)),
        (gl::UNPACK_SKIP_ROWS, get(gl::UNPACK_SKIP_ROWS)),
        (gl::UNPACK_SKIP_PIXELS, get(gl::UNPACK_SKIP_PIXELS)),
    ];
    let [alignment, row_length, skip_rows, skip_pixels] = saved.map(|(_, v)| v);
    let store = PixelStore { alignment, row_length, skip_rows, skip_pixels };

    // GLU itself would read past the end of a short buffer; refuse it instead.
    let group = components * element_size;
    let Some(tight) = unpack_tight(data, w as usize, h as usize, group, &store) else { return GLU_INVALID_VALUE };

    let max_size = crate::texture::MAX_TEXTURE_SIZE.max(1) as u32;
    let levels: Vec<(u32, u32, Vec<u8>)> = if ty == gl::FLOAT {
        let texels: Vec<f32> = tight.chunks_exact(4).map(|b| f32::from_ne_bytes([b[0], b[1], b[2], b[3]])).collect();
        mipmap_chain_f32(w, h, components, &texels, max_size)
            .into_iter()
            .map(|(lw, lh, img)| (lw, lh, img.iter().flat_map(|f| f.to_ne_bytes()).collect()))
            .collect()
    } else {
        mipmap_chain(w, h, components, &tight, max_size)
    };

    // Every level is tightly packed, so upload with neutral unpack state (GLU keeps the
    // caller's alignment and pads rows itself; the texels are the same).
    ctx.pixel_store_i(gl::UNPACK_ALIGNMENT, 1);
    ctx.pixel_store_i(gl::UNPACK_ROW_LENGTH, 0);
    ctx.pixel_store_i(gl::UNPACK_SKIP_ROWS, 0);
    ctx.pixel_store_i(gl::UNPACK_SKIP_PIXELS, 0);
    for (level, (lw, lh, img)) in levels.iter().enumerate() {
        ctx.tex_image_2d(target, level as i32, internal_format, *lw as i32, *lh as i32, 0, format, ty, Some(img));
    }
    for (pname, value) in saved {
        ctx.pixel_store_i(pname, value);
    }
    0
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::context::NullBackend;

    /// FNV-1a 64, the hash the reference program printed for every level.
    fn fnv1a(bytes: &[u8]) -> u64 {
        bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3))
    }

    /// Asserts that a chain has exactly the sizes and per-level hashes real GLU produced.
    fn assert_chain(name: &str, chain: &[(u32, u32, Vec<u8>)], expected: &[(u32, u32, u64)]) {
        let got: Vec<(u32, u32, u64)> = chain.iter().map(|(w, h, img)| (*w, *h, fnv1a(img))).collect();
        assert_eq!(got, expected, "{name}: (width, height, fnv1a) per level vs libGLU");
    }

    /// Reference images, generated exactly as in the C program that ran the real libGLU
    /// (Debian libglu1-mesa 9.0.2 on Mesa 22.3.6 llvmpipe, levels read with glGetTexImage).
    fn rgb_100x60() -> Vec<u8> {
        let mut v = Vec::with_capacity(100 * 60 * 3);
        for y in 0..60u32 {
            for x in 0..100u32 {
                v.extend([((x * 7 + y * 3) % 256) as u8, ((x * y) % 256) as u8, ((x ^ y) % 256) as u8]);
            }
        }
        v
    }

    fn la_5x3() -> Vec<u8> {
        let mut v = Vec::new();
        for y in 0..3i32 {
            for x in 0..5i32 {
                v.extend([((x * 50 + y * 17) % 256) as u8, ((255 - x * 31 - y * 40) & 255) as u8]);
            }
        }
        v
    }

    fn rgba_64() -> Vec<u8> {
        let mut v = Vec::new();
        for y in 0..64i32 {
            for x in 0..64i32 {
                v.extend([(x * 4 + y) as u8, (x * y * 3) as u8, (x ^ (y * 2)) as u8, (255 - x - y) as u8]);
            }
        }
        v
    }

    /// Knuth multiplicative hash bytes: a noisy image where every filter weight matters.
    fn noise(n: usize) -> Vec<u8> {
        (0..n as u32).map(|i| (i.wrapping_mul(2_654_435_761) >> 24) as u8).collect()
    }

    #[test]
    fn glu_nearest_power_rounds_up_from_one_and_a_half() {
        for (v, p) in [(1, 1), (2, 2), (3, 4), (4, 4), (5, 4), (6, 8), (7, 8), (60, 64), (80, 64), (95, 64), (96, 128)]
        {
            assert_eq!(nearest_power(v), p, "nearest_power({v})");
        }
        assert_eq!(nearest_power(100), 128);
        assert_eq!(nearest_power(0), 0);
        assert_eq!(nearest_power(u32::MAX), 1 << 31);
    }

    #[test]
    fn glu_closest_fit_per_axis_then_halves_both() {
        assert_eq!(closest_fit(100, 80, 8192), (128, 64));
        assert_eq!(closest_fit(100, 60, 8192), (128, 64));
        assert_eq!(closest_fit(8192, 3, 8192), (8192, 4));
        // Too big: both sides are halved together, as GLU's proxy loop does.
        assert_eq!(closest_fit(24576, 191, 16384), (16384, 64));
        assert_eq!(closest_fit(20000, 3, 8192), (8192, 2));
        assert_eq!(closest_fit(1, 40000, 8192), (1, 8192));
        // No level 1 at all: GLU's clamp fallback.
        assert_eq!(closest_fit(5, 3, 1), (1, 1));
    }

    #[test]
    fn glu_halve_rounding() {
        // 2×2 box: (a+b+c+d+2)/4.
        assert_eq!(halve(1, 2, 2, &[1, 2, 3, 5]), Some(vec![3]));
        assert_eq!(halve(1, 2, 2, &[0, 0, 0, 1]), Some(vec![0]));
        assert_eq!(halve(1, 2, 2, &[0, 0, 1, 1]), Some(vec![1]));
        assert_eq!(halve(1, 2, 2, &[255, 255, 255, 254]), Some(vec![255]));
        // Two components, 4×2 → 2×1: each component on its own.
        let src = [10, 200, 20, 100, 30, 0, 40, 1, 50, 7, 60, 8, 70, 9, 80, 11];
        assert_eq!(halve(2, 4, 2, &src), Some(vec![35, 79, 55, 5]));
        // One row or column: (a+b)/2, truncated.
        assert_eq!(halve(1, 4, 1, &[1, 2, 255, 254]), Some(vec![1, 254]));
        assert_eq!(halve(3, 1, 2, &[1, 2, 3, 2, 2, 2]), Some(vec![1, 2, 2]));
        assert_eq!(halve(1, 1, 1, &[9]), Some(vec![9]));
    }

    #[test]
    fn glu_bad_input_is_refused_not_panicking() {
        assert_eq!(halve(1, 2, 2, &[1, 2, 3]), None);
        assert_eq!(halve(0, 2, 2, &[0; 4]), None);
        assert_eq!(halve(5, 1, 1, &[0; 5]), None);
        assert_eq!(scale_box(3, 3, 3, &[0; 26], 4, 4), None);
        assert_eq!(scale_box(1, 3, 3, &[0; 9], 0, 4), None);
        assert!(mipmap_chain(100, 60, 3, &rgb_100x60()[1..], 8192).is_empty());
        assert!(mipmap_chain(0, 60, 3, &[], 8192).is_empty());
        assert!(mipmap_chain(u32::MAX, u32::MAX, 4, &[0; 16], 8192).is_empty());
        let store = PixelStore { alignment: 4, row_length: 0, skip_rows: 0, skip_pixels: 0 };
        // 3×2 RGB at alignment 4: 12 + 9 bytes.
        assert!(unpack_tight(&[0; 20], 3, 2, 3, &store).is_none());
        assert_eq!(unpack_tight(&[0; 21], 3, 2, 3, &store).map(|v| v.len()), Some(18));
    }

    #[test]
    fn glu_scale_box_is_an_area_average() {
        // 3 → 4 texels in one column: boxes of 0.75 input texels; the middle two straddle.
        assert_eq!(scale_box(1, 1, 3, &[0, 100, 200], 1, 4), Some(vec![0, 66, 133, 200]));
        // GLU quirk, reproduced on purpose: the row clamp in scale_internal_ubyte empties
        // the boxes of the last output row whenever the height is unchanged, so a 1-high
        // image comes out black and any other one gets a black last row (libGLU gives the
        // same: 13×1 ALPHA → 16×1 zeros; 100×64 of 100s → last row 0, gluScaleImage 100).
        assert_eq!(scale_box(1, 3, 1, &[0, 100, 200], 4, 1), Some(vec![0; 4]));
        let flat = scale_box(1, 100, 64, &[100; 6400], 128, 64).unwrap_or_default();
        assert!(flat[..128 * 63].iter().all(|&v| v == 100));
        assert!(flat[128 * 63..].iter().all(|&v| v == 0));
        // Constant stays constant (weights sum to the area); exact 2:1 is the halving.
        assert_eq!(scale_box(1, 3, 5, &[77; 15], 4, 4), Some(vec![77; 16]));
        assert_eq!(scale_box(1, 4, 2, &[0, 4, 8, 12, 1, 5, 9, 13], 2, 1), halve(1, 4, 2, &[0, 4, 8, 12, 1, 5, 9, 13]));
    }

    #[test]
    fn glu_chain_shape() {
        let chain = mipmap_chain(100, 60, 3, &rgb_100x60(), 8192);
        let sizes: Vec<(u32, u32)> = chain.iter().map(|(w, h, _)| (*w, *h)).collect();
        assert_eq!(sizes, [(128, 64), (64, 32), (32, 16), (16, 8), (8, 4), (4, 2), (2, 1), (1, 1)]);
        assert!(chain.iter().all(|(w, h, img)| img.len() == (w * h * 3) as usize));
        // A power-of-two image is level 0 unchanged.
        let img = rgba_64();
        let chain = mipmap_chain(64, 64, 4, &img, 8192);
        assert_eq!(chain.len(), 7);
        assert_eq!(chain[0].2, img);
        assert_eq!(chain.last().map(|l| (l.0, l.1)), Some((1, 1)));
        assert_eq!(mipmap_chain(1, 1, 1, &[5], 8192), vec![(1, 1, vec![5])]);
    }

    #[test]
    fn glu_matches_libglu_rgb_100x60() {
        let expected = [
            (128, 64, 0x9c2a715b8f5f5641),
            (64, 32, 0xc930cdc4bfa47a90),
            (32, 16, 0x24b777aea04405b2),
            (16, 8, 0xc93c3c2223e5b6a2),
            (8, 4, 0xa1cd2462bb83618c),
            (4, 2, 0xdc11ab6e3a6ecd2e),
            (2, 1, 0x3a9eaae14aa07257),
            (1, 1, 0x3f42421ae9c743e3),
        ];
        assert_chain("rgb 100x60", &mipmap_chain(100, 60, 3, &rgb_100x60(), 8192), &expected);
    }

    #[test]
    fn glu_matches_libglu_luminance_alpha_5x3() {
        let chain = mipmap_chain(5, 3, 2, &la_5x3(), 8192);
        let expected = [(4, 4, 0x48aa4967eb065345), (2, 2, 0xd91a27acbe80f981), (1, 1, 0x08c42307b566b26b)];
        assert_chain("la 5x3", &chain, &expected);
        // Small enough to spell out: level 1 and 2 as libGLU left them.
        assert_eq!(chain[1].2, [46, 216, 166, 142, 68, 163, 188, 89]);
        assert_eq!(chain[2].2, [117, 153]);
    }

    #[test]
    fn glu_matches_libglu_rgba_64_power_of_two() {
        let expected = [
            (64, 64, 0xe9d33f60a64fac25),
            (32, 32, 0xccc31f362dc89965),
            (16, 16, 0x3754e329fc87ac85),
            (8, 8, 0x8c45c6e1a9ec8455),
            (4, 4, 0xe74f4d6723d12db5),
            (2, 2, 0x577b54a4b09e0a8e),
            (1, 1, 0x533cdca99b6525b7),
        ];
        assert_chain("rgba 64x64", &mipmap_chain(64, 64, 4, &rgba_64(), 8192), &expected);
    }

    #[test]
    fn glu_matches_libglu_more_shapes() {
        let n = noise(1400 * 300);
        let bgra = [
            (32, 64, 0x678ff4dff492c3eb),
            (16, 32, 0x33bd3cf786b7d881),
            (8, 16, 0x18306b76d9a71961),
            (4, 8, 0x77d42b8423dbd049),
            (2, 4, 0x7000cadcc7efd572),
            (1, 2, 0xd57d04ba24f9cb3c),
            (1, 1, 0x9e040bad2ba57f6b),
        ];
        assert_chain("bgra 37x90", &mipmap_chain(37, 90, 4, &n, 8192), &bgra);
        let alpha = [
            (16, 1, 0x88201fb960ff6465),
            (8, 1, 0xa8c7f832281a39c5),
            (4, 1, 0x4d25767f9dce13f5),
            (2, 1, 0x08328807b4eb6fed),
            (1, 1, 0xaf63bd4c8601b7df),
        ];
        assert_chain("alpha 13x1", &mipmap_chain(13, 1, 1, &n, 8192), &alpha);
        let bgr = [
            (1, 8, 0x88cb7e877c240c20),
            (1, 4, 0xb6c2421225cdbe79),
            (1, 2, 0xb15ca28274ca5faa),
            (1, 1, 0x68f380194ec39ac3),
        ];
        assert_chain("bgr 1x6", &mipmap_chain(1, 6, 3, &n, 8192), &bgr);
        let rgb3 = [(4, 4, 0xe55747dcab7aa845), (2, 2, 0xaaa6ee25c20a2438), (1, 1, 0x13ebca1ad1390efb)];
        assert_chain("rgb 3x3", &mipmap_chain(3, 3, 3, &n, 8192), &rgb3);
        // Downscale: 700 → 512 and 23 → 16.
        let lum = [
            (512, 16, 0x1407afa5081fe83e),
            (256, 8, 0x85fbf70ed4eae610),
            (128, 4, 0xc3171aad37adf6a0),
            (64, 2, 0xfc5d142e857dea4c),
            (32, 1, 0xbf7d0fabdbca862b),
            (16, 1, 0x3f7788104fe28cb7),
            (8, 1, 0x05a1fe4ea0fe1e4c),
            (4, 1, 0x45887237adda2d51),
            (2, 1, 0x08e64907b583d963),
            (1, 1, 0xaf63f24c860211ee),
        ];
        assert_chain("luminance 700x23", &mipmap_chain(700, 23, 1, &n, 8192), &lum);
    }

    #[test]
    fn glu_matches_libglu_with_unpack_state() {
        // 10×7 RGB read with ALIGNMENT 4, ROW_LENGTH 13, SKIP_ROWS 2, SKIP_PIXELS 3.
        let store = PixelStore { alignment: 4, row_length: 13, skip_rows: 2, skip_pixels: 3 };
        let tight = unpack_tight(&noise(1000), 10, 7, 3, &store).unwrap_or_default();
        let expected = [
            (8, 8, 0x4355cb57f2cb331e),
            (4, 4, 0x19156ccc9a2c1037),
            (2, 2, 0x55c9da83c52b83c1),
            (1, 1, 0x5e82a1194858b4a2),
        ];
        assert_chain("rgb 10x7 row length", &mipmap_chain(10, 7, 3, &tight, 8192), &expected);
        // Power of two, ALIGNMENT 1, ROW_LENGTH 11, SKIP_ROWS 1, SKIP_PIXELS 2.
        let store = PixelStore { alignment: 1, row_length: 11, skip_rows: 1, skip_pixels: 2 };
        let tight = unpack_tight(&noise(1000), 8, 8, 3, &store).unwrap_or_default();
        let expected = [
            (8, 8, 0x54f5f7f4352d3af9),
            (4, 4, 0xa4f071b140220b50),
            (2, 2, 0xa7987a2ebc5d7277),
            (1, 1, 0x3daa8a1ae86cf173),
        ];
        assert_chain("rgb 8x8 row length", &mipmap_chain(8, 8, 3, &tight, 8192), &expected);
        // 1×6 BGR at ALIGNMENT 4: libGLU uploads its tight 1×8 level 0 under the caller's
        // alignment (reading padding that is not there), so only its levels 1.. are
        // comparable; they were computed from the level 0 built here.
        let store = PixelStore { alignment: 4, row_length: 0, skip_rows: 0, skip_pixels: 0 };
        let tight = unpack_tight(&noise(1000), 1, 6, 3, &store).unwrap_or_default();
        let chain = mipmap_chain(1, 6, 3, &tight, 8192);
        let expected = [(1, 4, 0xb72c4ff69dc405dc), (1, 2, 0x6af4798b002e9811), (1, 1, 0x3f20731ae9aab0c0)];
        assert_chain("bgr 1x6 align 4, levels 1..", chain.get(1..).unwrap_or_default(), &expected);
    }

    #[test]
    fn glu_matches_libglu_float() {
        let src: Vec<f32> = (0..30 * 20 * 4).map(|i| ((i * 37) % 101) as f32 / 7.0).collect();
        let chain: Vec<(u32, u32, Vec<u8>)> = mipmap_chain_f32(30, 20, 4, &src, 8192)
            .into_iter()
            .map(|(w, h, img)| (w, h, img.iter().flat_map(|f| f.to_ne_bytes()).collect()))
            .collect();
        let expected = [
            (32, 16, 0xc28b8d9c97de14da),
            (16, 8, 0xf5b4b08b1aad1677),
            (8, 4, 0xc621449a9a3206d3),
            (4, 2, 0x2454e2a76387e350),
            (2, 1, 0x25d3dc3acfabb99a),
            (1, 1, 0xeecd5cf3b52af0c0),
        ];
        // The hashes are of little-endian f32 bytes (x86-64).
        if cfg!(target_endian = "little") {
            assert_chain("float rgba 30x20", &chain, &expected);
        }
    }

    #[test]
    fn glu_matches_libglu_large_reduction() {
        // 24576×191 does not fit a 16384 limit: GLU halves both sides to 16384×64, so each
        // output texel covers 1.5×2.98 input texels, which exercises the drifting edge
        // columns of scale_internal_ubyte. (libGLU ran with GL_MAX_TEXTURE_SIZE 16384.)
        let chain = mipmap_chain(24576, 191, 1, &noise(24576 * 191), 16384);
        let expected = [
            (16384, 64, 0xfbec18debefd7477),
            (8192, 32, 0x8812dcb572547823),
            (4096, 16, 0x1c9411e35d9e26c8),
            (2048, 8, 0xeb4a5a3cdef00bbe),
            (1024, 4, 0xa26c591044edeaf7),
            (512, 2, 0x1749b473e4dae691),
            (256, 1, 0x62a8e5a63419f58c),
            (128, 1, 0x4a09908d1945eb0c),
            (64, 1, 0xdbd3437a1fcd3ef1),
            (32, 1, 0xf48db7b3e972c13b),
            (16, 1, 0xae307ea8118eff46),
            (8, 1, 0xf3bd292891fc54ee),
            (4, 1, 0x45887237adda2d51),
            (2, 1, 0x08e64907b583d963),
            (1, 1, 0xaf63f24c860211ee),
        ];
        assert_chain("luminance 24576x191", &chain, &expected);
    }

    fn unpack_state(ctx: &mut GlContext<NullBackend>) -> [i32; 4] {
        [gl::UNPACK_ALIGNMENT, gl::UNPACK_ROW_LENGTH, gl::UNPACK_SKIP_ROWS, gl::UNPACK_SKIP_PIXELS]
            .map(|p| ctx.get_integer_v(p).first().copied().unwrap_or(-1))
    }

    #[test]
    fn glu_build_2d_mipmaps_codes_and_unpack_state() {
        let mut ctx = GlContext::new(NullBackend);
        let img = rgb_100x60();
        let rgb = gl::RGB as i32;
        assert_eq!(build_2d_mipmaps(&mut ctx, gl::TEXTURE_2D, rgb, 100, 60, gl::RGB, gl::UNSIGNED_BYTE, &img), 0);
        assert_eq!(ctx.get_error(), gl::NO_ERROR);
        assert_eq!(unpack_state(&mut ctx), [4, 0, 0, 0]);

        // The caller's unpack state is honoured for reading and restored afterwards.
        ctx.pixel_store_i(gl::UNPACK_ALIGNMENT, 8);
        ctx.pixel_store_i(gl::UNPACK_ROW_LENGTH, 13);
        ctx.pixel_store_i(gl::UNPACK_SKIP_ROWS, 2);
        ctx.pixel_store_i(gl::UNPACK_SKIP_PIXELS, 3);
        let data = noise(13 * 4 * 12);
        assert_eq!(build_2d_mipmaps(&mut ctx, gl::TEXTURE_2D, rgb, 10, 7, gl::BGRA, gl::UNSIGNED_BYTE, &data), 0);
        assert_eq!(ctx.get_error(), gl::NO_ERROR);
        assert_eq!(unpack_state(&mut ctx), [8, 13, 2, 3]);
        // Needs (2 + 6) rows of 56 bytes + (3 + 10) pixels of 4 = 500 bytes.
        let short = &data[..499];
        assert_eq!(build_2d_mipmaps(&mut ctx, gl::TEXTURE_2D, rgb, 10, 7, gl::BGRA, gl::UNSIGNED_BYTE, short), 100901);
        assert_eq!(
            build_2d_mipmaps(&mut ctx, gl::TEXTURE_2D, rgb, 10, 7, gl::BGRA, gl::UNSIGNED_BYTE, &data[..500]),
            0
        );
        assert_eq!(unpack_state(&mut ctx), [8, 13, 2, 3]);

        let f = [0u8; 4 * 4 * 2];
        let face = gl::TEXTURE_CUBE_MAP_NEGATIVE_Y;
        ctx.pixel_store_i(gl::UNPACK_ROW_LENGTH, 0);
        ctx.pixel_store_i(gl::UNPACK_SKIP_ROWS, 0);
        ctx.pixel_store_i(gl::UNPACK_SKIP_PIXELS, 0);
        assert_eq!(build_2d_mipmaps(&mut ctx, face, rgb, 2, 2, gl::LUMINANCE_ALPHA, gl::FLOAT, &f), 0);
        assert_eq!(unpack_state(&mut ctx), [8, 0, 0, 0]);

        // Errors: GLU checks format and type before the sizes.
        let l = gl::LUMINANCE;
        let ub = gl::UNSIGNED_BYTE;
        assert_eq!(build_2d_mipmaps(&mut ctx, gl::TEXTURE_2D, rgb, 0, 4, l, ub, &img), 100901);
        assert_eq!(build_2d_mipmaps(&mut ctx, gl::TEXTURE_2D, rgb, 4, -1, l, ub, &img), 100901);
        assert_eq!(build_2d_mipmaps(&mut ctx, gl::TEXTURE_2D, rgb, 0, 4, 0x1234, ub, &img), 100900);
        assert_eq!(build_2d_mipmaps(&mut ctx, gl::TEXTURE_2D, rgb, 4, 4, l, 0x1234, &img), 100900);
        assert_eq!(build_2d_mipmaps(&mut ctx, gl::PROXY_TEXTURE_2D, rgb, 4, 4, l, ub, &img), 100900);
        assert_eq!(unpack_state(&mut ctx), [8, 0, 0, 0]);
    }
}
