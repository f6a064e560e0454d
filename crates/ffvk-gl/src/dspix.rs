//! glDrawPixels of STENCIL_INDEX and DEPTH_STENCIL, glCopyPixels of DEPTH, STENCIL and
//! DEPTH_STENCIL (GL 2.1 §3.6.4, §4.3.3, EXT_packed_depth_stencil).
//!
//! Stencil indices are written into the stencil buffer, not tested: GL's fragments carry
//! them through pixel ownership and the scissor test to the stencil write mask (§4.1).
//! ffvk merges that on the CPU — the destination's old values read back, the write mask,
//! scissor and zoom applied (pixel centres in the zoomed image, `pixfrag::span`) — and
//! writes the rectangle with `Cmd::WriteDepthStencil`. The depth half of DEPTH_STENCIL is
//! written the same way (depth write mask and scissor), as llvmpipe writes both halves with
//! the depth and stencil tests set to ALWAYS. glCopyPixels(DEPTH) draws its depths as
//! glDrawPixels(DEPTH_COMPONENT) does, through the fragment path.

use crate::consts as gl;
use crate::context::{Backend, DepthStencilAspect, GlContext};
use crate::pixels::PixelStore;
use crate::readdepth::{depth_float, depth_u24, offset_of, stencil_transfer};
use crate::GLenum;

/// One client stencil index as Mesa's `extract_uint_indexes` reads it (signed types
/// sign-extended, FLOAT truncated).
fn index_at(data: &[u8], at: usize, ty: GLenum) -> u32 {
    let b = |n: usize| data.get(at..at + n);
    match ty {
        gl::UNSIGNED_BYTE => b(1).map_or(0, |v| u32::from(v[0])),
        gl::BYTE => b(1).map_or(0, |v| i32::from(v[0] as i8) as u32),
        gl::UNSIGNED_SHORT => b(2).map_or(0, |v| u32::from(u16::from_ne_bytes([v[0], v[1]]))),
        gl::SHORT => b(2).map_or(0, |v| i32::from(i16::from_ne_bytes([v[0], v[1]])) as u32),
        gl::UNSIGNED_INT | gl::INT => b(4).map_or(0, |v| u32::from_ne_bytes([v[0], v[1], v[2], v[3]])),
        gl::FLOAT => b(4).map_or(0, |v| f32::from_ne_bytes([v[0], v[1], v[2], v[3]]) as i64 as u32),
        _ => 0,
    }
}

/// A drawn stencil index as llvmpipe writes it: its low 8 bits. llvmpipe's glDrawPixels
/// of stencil (a textured quad exporting the stencil value) applies no INDEX_SHIFT,
/// INDEX_OFFSET or S_TO_S map, where GL 2.1 §3.6.5 would; ffvk writes what it writes
/// (`tests/tests/depth_pixels.rs` checks it).
fn unpack_transfer(_: &crate::pixelmap::PixelPath, v: u32) -> u32 {
    v & 0xFF
}

/// The stencil indices of a client image (STENCIL_INDEX, any type incl. BITMAP), rows
/// bottom-first, after the transfer.
fn unpack_stencil(
    p: &crate::pixelmap::PixelPath,
    store: &PixelStore,
    w: usize,
    h: usize,
    ty: GLenum,
    px: &[u8],
) -> Vec<u32> {
    let mut out = Vec::with_capacity(w * h);
    if ty == gl::BITMAP {
        let row_bytes = crate::pixels::row_stride(store, w, 1).unwrap_or(0);
        let (sr, sp) = (store.skip_rows.max(0) as usize, store.skip_pixels.max(0) as usize);
        let lsb = p.lsb_first[0];
        for y in 0..h {
            for x in 0..w {
                let bit = sp + x;
                let byte = px.get((sr + y) * row_bytes + bit / 8).copied().unwrap_or(0);
                let mask = if lsb { 1u8 << (bit % 8) } else { 0x80u8 >> (bit % 8) };
                out.push(unpack_transfer(p, u32::from(byte & mask != 0)));
            }
        }
        return out;
    }
    let at = offset_of(store, w, ty);
    for y in 0..h {
        for x in 0..w {
            out.push(unpack_transfer(p, index_at(px, at(x, y), ty)));
        }
    }
    out
}

/// glDrawPixels of STENCIL_INDEX or DEPTH_STENCIL after drawpix's checks of the size, the
/// framebuffer, format/type, the raster position and the slice length.
pub(crate) fn draw_pixels<B: Backend>(
    ctx: &mut GlContext<B>,
    w: usize,
    h: usize,
    format: GLenum,
    ty: GLenum,
    px: &[u8],
) {
    let [x, y] = [ctx.raster_pos.window[0].round(), ctx.raster_pos.window[1].round()];
    let zoom = ctx.raster.pixel.mode.zoom;
    let store = ctx.textures.unpack;
    let p = &ctx.raster.pixel;
    if format == gl::STENCIL_INDEX {
        let s = unpack_stencil(p, &store, w, h, ty, px);
        return write(ctx, [x, y], zoom, (w, h), None, Some(&s));
    }
    // DEPTH_STENCIL / UNSIGNED_INT_24_8: depth in the high 24 bits, stencil in the low 8.
    let at = offset_of(&store, w, gl::UNSIGNED_INT);
    let words: Vec<u32> = (0..h)
        .flat_map(|y| (0..w).map(move |x| (x, y)))
        .map(|(x, y)| index_at(px, at(x, y), gl::UNSIGNED_INT))
        .collect();
    let scaled = p.mode.depth != [1.0, 0.0];
    let d: Vec<u32> =
        words.iter().map(|v| if scaled { depth_u24(p.depth(depth_float(v >> 8))) } else { v >> 8 }).collect();
    let s: Vec<u32> = words.iter().map(|v| unpack_transfer(p, v & 0xFF)).collect();
    write(ctx, [x, y], zoom, (w, h), Some(&d), Some(&s))
}

/// Writes a `w`×`h` image of depth and/or stencil values at window `origin`, zoomed, through
/// the scissor and the write masks.
fn write<B: Backend>(
    ctx: &mut GlContext<B>,
    origin: [f32; 2],
    zoom: [f32; 2],
    size: (usize, usize),
    depth: Option<&[u32]>,
    stencil: Option<&[u32]>,
) {
    write_with(ctx, origin, zoom, size, depth, stencil, false)
}

/// [`write`], the depth values 24-bit unsigned normalised or (`float_depth`, a 32-bit
/// depth buffer's) f32 bits.
fn write_with<B: Backend>(
    ctx: &mut GlContext<B>,
    origin: [f32; 2],
    zoom: [f32; 2],
    (w, h): (usize, usize),
    depth: Option<&[u32]>,
    stencil: Option<&[u32]>,
    float_depth: bool,
) {
    let (tw, th) = ctx.target_size();
    let (fx, xs) = crate::pixfrag::span(origin[0], zoom[0], w, tw);
    let (fy, ys) = crate::pixfrag::span(origin[1], zoom[1], h, th);
    // The destination rectangle: covered pixels, inside the scissor box.
    let mut lo = [fx, fy];
    let mut hi = [fx + xs.len() as i64, fy + ys.len() as i64];
    if ctx.raster.scissor_test {
        let [sx, sy, sw, sh] = ctx.raster.scissor.map(i64::from);
        lo = [lo[0].max(sx), lo[1].max(sy)];
        hi = [hi[0].min(sx + sw), hi[1].min(sy + sh)];
    }
    if hi[0] <= lo[0] || hi[1] <= lo[1] || ctx.lost {
        return;
    }
    // Inside the framebuffer (span clamps to it): i32 is exact.
    let rect = [lo[0] as i32, lo[1] as i32, (hi[0] - lo[0]) as i32, (hi[1] - lo[1]) as i32];
    let (rw, rh) = (rect[2] as usize, rect[3] as usize);
    let src_of = |px: i64, py: i64| Some((ys[(py - fy) as usize]?, xs[(px - fx) as usize]?));
    let full = (0..rh).all(|r| ys[(lo[1] - fy) as usize + r].is_some())
        && (0..rw).all(|c| xs[(lo[0] - fx) as usize + c].is_some());
    let stencil_mask = ctx.raster.stencil.faces[0].write_mask & 0xFF;
    let (depth_aspect, depth_bits) =
        if float_depth { (DepthStencilAspect::DepthFloat, u32::MAX) } else { (DepthStencilAspect::Depth, 0x00FF_FFFF) };
    let parts = [
        (depth_aspect, depth.filter(|_| ctx.raster.fixed.depth_mask), depth_bits),
        (DepthStencilAspect::Stencil, stencil.filter(|_| stencil_mask != 0), stencil_mask),
    ];
    for (aspect, values, mask) in parts {
        let Some(values) = values else { continue };
        let full_mask = if aspect == DepthStencilAspect::Stencil { 0xFF } else { depth_bits };
        // Old values where a pixel is kept in part (write mask) or in whole (not covered).
        let mut data = if mask != full_mask || !full {
            match ctx.read_aspect(rect, aspect) {
                Some(v) => v,
                None => return,
            }
        } else {
            vec![0; rw * rh]
        };
        for r in 0..rh {
            for c in 0..rw {
                let Some((sy, sx)) = src_of(lo[0] + c as i64, lo[1] + r as i64) else { continue };
                let d = &mut data[r * rw + c];
                *d = (*d & !mask) | (values[sy * w + sx] & mask);
            }
        }
        ctx.sync_target();
        ctx.list.cmds.push(crate::cmd::Cmd::WriteDepthStencil {
            aspect,
            x: rect[0],
            y: rect[1],
            w: rw as u32,
            h: rh as u32,
            data,
        });
    }
}

/// glCopyPixels of DEPTH, STENCIL or DEPTH_STENCIL after copypix's checks of the size, the
/// type and the framebuffers.
pub(crate) fn copy_pixels<B: Backend>(ctx: &mut GlContext<B>, [x, y, w, h]: [i32; 4], ty: GLenum) {
    if !ctx.has_buffers_for(ty) || !ctx.read_has_buffers_for(ty) {
        return ctx.set_error_why(
            gl::INVALID_OPERATION,
            format_args!("no {} buffer to copy from and to", crate::debug::enum_label(ty)),
        );
    }
    if !ctx.raster_pos.valid || w == 0 || h == 0 {
        return;
    }
    let Some(((dx, dy), src)) = crate::texcopy::clip(ctx.read_size(), [x, y, w, h]).filter(|_| !ctx.lost) else {
        return;
    };
    let zoom = ctx.raster.pixel.mode.zoom;
    let [rx, ry, _] = ctx.raster_pos.window;
    // The clipped-off part of the source moves the image as it would have been drawn.
    let origin = [rx.round() + dx as f32 * zoom[0], ry.round() + dy as f32 * zoom[1]];
    let (sw, sh) = (src[2] as usize, src[3] as usize);
    if ty == gl::DEPTH {
        // As floats: a 32-bit depth buffer's at full precision (`read_depth_floats`).
        let Some(z) = ctx.read_depth_floats(src) else { return };
        let d: Vec<f32> = z.into_iter().map(|v| ctx.raster.pixel.depth(v)).collect();
        crate::pixfrag::emit(ctx, origin, zoom, sw, sh, crate::pixfrag::Source::Depth(&d));
        // The fragments carry depth through the vertex stage (f32 clip space: within
        // 2^-25 of the value). Where every fragment passes and writes its depth, the
        // values themselves are written over them, exactly (Mesa's copy writes fragment
        // depth from a fetch of the source).
        if every_fragment_writes_depth(ctx) && ctx.depth_buffer_bits() == 32 {
            let bits: Vec<u32> = d.iter().map(|v| v.to_bits()).collect();
            write_with(ctx, origin, zoom, (sw, sh), Some(&bits), None, true);
        }
        return;
    }
    let depth = if ty == gl::STENCIL { None } else { ctx.read_aspect(src, DepthStencilAspect::Depth) };
    let stencil = ctx.read_aspect(src, DepthStencilAspect::Stencil);
    let p = &ctx.raster.pixel;
    let stencil: Option<Vec<u32>> = stencil.map(|s| s.into_iter().map(|v| stencil_transfer(p, v)).collect());
    match ty {
        gl::STENCIL => write(ctx, origin, zoom, (sw, sh), None, stencil.as_deref()),
        _ => {
            let scaled = p.mode.depth != [1.0, 0.0];
            let d: Option<Vec<u32>> = depth
                .map(|v| v.into_iter().map(|z| if scaled { depth_u24(p.depth(depth_float(z))) } else { z }).collect());
            if let (Some(d), Some(s)) = (d, stencil) {
                write(ctx, origin, zoom, (sw, sh), Some(&d), Some(&s))
            }
        }
    }
}

/// Whether every fragment of a glCopyPixels(DEPTH) writes its depth value unchanged: the
/// depth test on with ALWAYS, depth writes on, no stencil or alpha test (which could
/// discard some), no capture target (the fragment path does not draw there).
fn every_fragment_writes_depth<B: Backend>(ctx: &GlContext<B>) -> bool {
    if ctx.capture.is_some() || ctx.lost {
        return false;
    }
    let s = ctx.build_draw_state();
    let r = &s.raster;
    r.depth_test
        && r.depth_func == crate::enums::CompareFunc::Always
        && r.depth_mask
        && r.stencil.is_none()
        && s.alpha_func.is_none()
}
