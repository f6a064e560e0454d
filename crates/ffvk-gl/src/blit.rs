//! glBlitFramebuffer (GL 3.0 §4.3.3, EXT_framebuffer_blit): copies a rectangle of the read
//! framebuffer into a rectangle of the draw framebuffer, scaled, mirrored and clipped.
//!
//! The pixels are read back and resampled on the CPU, then written raw into the draw
//! framebuffer (`Cmd::DrawPixels`, `Cmd::WriteDepthStencil`): the only fragment operations
//! that affect a blit are the pixel ownership and scissor tests (no colour or depth mask,
//! no blending), which a raw write of the scissored rectangle gives exactly.
//!
//! Sampling follows GL: the centre of destination pixel x maps to the source coordinate
//! `s0 + (x + 0.5 - d0) · (s1 - s0) / (d1 - d0)` (mirroring when the two rectangles run in
//! opposite directions); NEAREST takes the texel it falls in, LINEAR blends the four
//! nearest texel centres, clamped to the read framebuffer as CLAMP_TO_EDGE. A destination
//! pixel whose source lies outside the read framebuffer is not written (Mesa clips both
//! rectangles the same way).

use crate::cmd::{Cmd, RenderTarget};
use crate::consts as gl;
use crate::context::{Backend, DepthStencilAspect, GlContext};
use crate::statemore::MoreOp;
use crate::{GLbitfield, GLenum};

/// The arguments of one glBlitFramebuffer call.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Blit {
    /// srcX0, srcY0, srcX1, srcY1.
    pub(crate) src: [i32; 4],
    /// dstX0, dstY0, dstX1, dstY1.
    pub(crate) dst: [i32; 4],
    /// COLOR/DEPTH/STENCIL_BUFFER_BIT.
    pub(crate) mask: GLbitfield,
    /// NEAREST or LINEAR.
    pub(crate) filter: GLenum,
}

const ALL_BITS: GLbitfield = gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT;

/// glBlitFramebuffer: Mesa's checks in Mesa's order, compiled into display lists.
pub(crate) fn blit_framebuffer<B: Backend>(ctx: &mut GlContext<B>, b: Blit) {
    if ctx.record(|| MoreOp::Blit(b).into()) || ctx.in_begin() {
        return;
    }
    if !ctx.framebuffer_complete() || !ctx.read_framebuffer_complete() {
        return;
    }
    if !matches!(b.filter, gl::NEAREST | gl::LINEAR) {
        return ctx.set_error(gl::INVALID_ENUM);
    }
    if b.mask & !ALL_BITS != 0 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    if b.mask & (gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT) != 0 && b.filter != gl::NEAREST {
        return ctx.set_error_why(gl::INVALID_OPERATION, format_args!("depth and stencil blits filter NEAREST"));
    }
    let mut mask = b.mask;
    // A buffer that either framebuffer lacks is skipped, not an error.
    if !(ctx.reads_color() && ctx.draws_color() && has_color(ctx.read_target()) && has_color(ctx.render_target())) {
        mask &= !gl::COLOR_BUFFER_BIT;
    }
    for (bit, format) in [(gl::STENCIL_BUFFER_BIT, gl::STENCIL_INDEX), (gl::DEPTH_BUFFER_BIT, gl::DEPTH_COMPONENT)] {
        if mask & bit == 0 {
            continue;
        }
        if !(ctx.read_has_buffers_for(format) && ctx.has_buffers_for(format)) {
            mask &= !bit;
        } else if bit == gl::DEPTH_BUFFER_BIT && depth_bits(ctx, ctx.fbo.read_bound) != depth_bits(ctx, ctx.fbo.bound) {
            return ctx.set_error_why(gl::INVALID_OPERATION, format_args!("depth attachment format mismatch"));
        }
    }
    let [sx0, sy0, sx1, sy1] = b.src;
    let [dx0, dy0, dx1, dy1] = b.dst;
    if mask == 0 || sx0 == sx1 || sy0 == sy1 || dx0 == dx1 || dy0 == dy1 || ctx.lost {
        return;
    }
    let Some(plan) = Plan::new(ctx, b) else { return };
    if mask & gl::COLOR_BUFFER_BIT != 0 {
        blit_color(ctx, &plan, b.filter == gl::LINEAR);
    }
    for (bit, aspect) in
        [(gl::DEPTH_BUFFER_BIT, DepthStencilAspect::Depth), (gl::STENCIL_BUFFER_BIT, DepthStencilAspect::Stencil)]
    {
        if mask & bit != 0 {
            blit_aspect(ctx, &plan, aspect);
        }
    }
}

/// Whether a target has a colour image.
fn has_color(t: RenderTarget) -> bool {
    match t {
        RenderTarget::Fbo { color, color_rb, .. } => color.is_some() || color_rb.is_some(),
        _ => true,
    }
}

/// Depth bits of framebuffer `name`'s depth buffer as Mesa chooses formats (16, 24 or 32).
fn depth_bits<B: Backend>(ctx: &GlContext<B>, name: u32) -> u32 {
    let Some(Some(f)) = ctx.fbo.fbos.get(&name) else { return 24 };
    let rb = f.depth_rb.and_then(|n| ctx.fbo.rbs.get(&n).copied().flatten()).map(|r| r.internal);
    let tex = f.depth_tex.and_then(|k| crate::depthtex::attached(ctx, k)).map(|r| r.0.internal);
    match rb.or(tex) {
        Some(gl::DEPTH_COMPONENT16) => 16,
        Some(gl::DEPTH_COMPONENT32) => 32,
        _ => 24,
    }
}

/// One axis of a blit: destination pixels `lo..hi` (clipped) and their source coordinates.
#[derive(Clone, Copy, Debug)]
struct Axis {
    /// First source coordinate (at destination coordinate `d0`).
    s0: f64,
    /// Source units per destination pixel (negative when mirrored).
    scale: f64,
    /// The rectangle's destination origin.
    d0: f64,
    /// Destination pixels written.
    lo: i32,
    hi: i32,
    /// Source pixels read: `src_lo..src_hi`.
    src_lo: i32,
    src_hi: i32,
}

impl Axis {
    /// The axis from source `s0..s1`, destination `d0..d1`, bounded by the read size
    /// `src_size` and the destination window `[win_lo, win_hi)` (draw framebuffer ∩
    /// scissor). None when nothing is written.
    fn new(s: [i32; 2], d: [i32; 2], src_size: u32, win: [i64; 2]) -> Option<Axis> {
        // A reversed destination is the same mapping with both rectangles flipped.
        let (s, d) = if d[0] > d[1] { ([s[1], s[0]], [d[1], d[0]]) } else { (s, d) };
        let scale = (f64::from(s[1]) - f64::from(s[0])) / (f64::from(d[1]) - f64::from(d[0]));
        let mut a = Axis { s0: f64::from(s[0]), scale, d0: f64::from(d[0]), lo: 0, hi: 0, src_lo: 0, src_hi: 0 };
        let lo = i64::from(d[0]).max(win[0]);
        let hi = i64::from(d[1]).min(win[1]);
        // Destination pixels whose source centre lies inside the read framebuffer: the
        // mapping is monotone, so they form one range.
        let inside = |x: i64| (0.0..f64::from(src_size)).contains(&a.source(x as i32));
        let first = (lo..hi).find(|&x| inside(x))?;
        let last = (first..hi).rev().find(|&x| inside(x))?;
        a.lo = first as i32;
        a.hi = last as i32 + 1;
        let (p, q) = (a.source(a.lo), a.source(a.hi - 1));
        // One texel either side for LINEAR, clamped to the read framebuffer.
        a.src_lo = (p.min(q).floor() as i32 - 1).max(0);
        a.src_hi = (p.max(q).floor() as i32 + 2).min(src_size as i32);
        Some(a)
    }

    /// The source coordinate of destination pixel `x`'s centre.
    fn source(&self, x: i32) -> f64 {
        self.s0 + (f64::from(x) + 0.5 - self.d0) * self.scale
    }

    /// NEAREST: the source texel of destination pixel `x`, relative to `src_lo`.
    fn nearest(&self, x: i32) -> usize {
        let s = (self.source(x).floor() as i32).clamp(self.src_lo, self.src_hi - 1);
        (s - self.src_lo) as usize
    }

    /// LINEAR: the two texels (relative to `src_lo`) and the weight of the second.
    fn linear(&self, x: i32) -> (usize, usize, f32) {
        let u = self.source(x) - 0.5;
        let i = u.floor();
        let w = (u - i) as f32;
        let clamp = |v: i32| (v.clamp(self.src_lo, self.src_hi - 1) - self.src_lo) as usize;
        (clamp(i as i32), clamp(i as i32 + 1), w)
    }
}

/// Both axes of a blit.
struct Plan {
    x: Axis,
    y: Axis,
}

impl Plan {
    fn new<B: Backend>(ctx: &GlContext<B>, b: Blit) -> Option<Plan> {
        let (rw, rh) = ctx.read_size();
        let (dw, dh) = ctx.target_size();
        let mut wx = [0, i64::from(dw)];
        let mut wy = [0, i64::from(dh)];
        if ctx.raster.scissor_test {
            let [x, y, w, h] = ctx.raster.scissor.map(i64::from);
            wx = [wx[0].max(x), wx[1].min(x + w)];
            wy = [wy[0].max(y), wy[1].min(y + h)];
        }
        let [sx0, sy0, sx1, sy1] = b.src;
        let [dx0, dy0, dx1, dy1] = b.dst;
        let x = Axis::new([sx0, sx1], [dx0, dx1], rw, wx)?;
        let y = Axis::new([sy0, sy1], [dy0, dy1], rh, wy)?;
        Some(Plan { x, y })
    }

    /// LINEAR: destination pixel (`x`, `y`) filtered from the source's `texel`s (indices
    /// relative to the source rectangle), unrounded.
    fn bilinear(&self, x: i32, y: i32, texel: impl Fn(usize, usize) -> [f32; 4]) -> [f32; 4] {
        let (x0, x1, fx) = self.x.linear(x);
        let (y0, y1, fy) = self.y.linear(y);
        let lerp = |a: [f32; 4], b: [f32; 4], t: f32| [0, 1, 2, 3].map(|i| a[i] + (b[i] - a[i]) * t);
        let bottom = lerp(texel(x0, y0), texel(x1, y0), fx);
        let top = lerp(texel(x0, y1), texel(x1, y1), fx);
        lerp(bottom, top, fy)
    }

    /// The source rectangle read back.
    fn src_rect(&self) -> [i32; 4] {
        [self.x.src_lo, self.y.src_lo, self.x.src_hi - self.x.src_lo, self.y.src_hi - self.y.src_lo]
    }

    /// Destination size (w, h).
    fn size(&self) -> (usize, usize) {
        ((self.x.hi - self.x.lo) as usize, (self.y.hi - self.y.lo) as usize)
    }
}

/// Reads the plan's source rectangle of the read framebuffer's colour buffer (RGBA8).
fn read_color<B: Backend>(ctx: &mut GlContext<B>, src: [i32; 4]) -> Option<Vec<u8>> {
    ctx.sync_read_target();
    let r = ctx.backend.read_rgba8(&mut ctx.list, src);
    ctx.list.reset();
    match r {
        Ok(px) => Some(px),
        Err(e) => {
            ctx.backend_result(Err(e));
            None
        }
    }
}

fn blit_color<B: Backend>(ctx: &mut GlContext<B>, p: &Plan, linear: bool) {
    let wide = ctx.wide_draw_base();
    if wide.is_some() || ctx.wide_read() {
        return blit_wide(ctx, p, linear);
    }
    let src = p.src_rect();
    let Some(px) = read_color(ctx, src) else { return };
    let sw = src[2] as usize;
    let texel = |x: usize, y: usize| -> [f32; 4] {
        let i = (y * sw + x) * 4;
        [0, 1, 2, 3].map(|c| f32::from(px[i + c]))
    };
    let (w, h) = p.size();
    let mut out = Vec::with_capacity(w * h * 4);
    for y in p.y.lo..p.y.hi {
        for x in p.x.lo..p.x.hi {
            let c = if linear {
                p.bilinear(x, y, texel).map(|v| v.round().clamp(0.0, 255.0) as u8)
            } else {
                texel(p.x.nearest(x), p.y.nearest(y)).map(|v| v as u8)
            };
            // Into a 16-bit colour buffer as its texels keep the base format (`fbowide.rs`).
            let c = match wide {
                Some(base) => {
                    let e = crate::fbowide::expanded(base, c.map(|v| f32::from(v) / 255.0));
                    e.map(crate::pixels::to_unorm8)
                }
                None => c,
            };
            out.extend_from_slice(&c);
        }
    }
    ctx.sync_target();
    ctx.list.cmds.push(Cmd::DrawPixels { x: p.x.lo, y: p.y.lo, w: w as u32, h: h as u32, data: out });
}

/// A colour blit from or into a 16-bit colour buffer (`fbowide.rs`), at 16 bits: the
/// source's stored texels (an 8-bit source's widened by bit replication), filtered in
/// 16-bit units; into a 16-bit texture level as an upload of the destination rectangle
/// (a blit bypasses the fragment operations but the scissor, which the plan applied),
/// into an 8-bit buffer rounded to 8 bits as the copy of one.
fn blit_wide<B: Backend>(ctx: &mut GlContext<B>, p: &Plan, linear: bool) {
    let src = p.src_rect();
    let texels: Vec<[u16; 4]> = if ctx.wide_read() {
        let Some(t) = ctx.read_wide_texels(src) else { return };
        t
    } else {
        let Some(px) = read_color(ctx, src) else { return };
        px.chunks_exact(4).map(|c| [0, 1, 2, 3].map(|i| u16::from(c[i]) * 257)).collect()
    };
    let sw = src[2] as usize;
    let texel = |x: usize, y: usize| -> [f32; 4] { texels[y * sw + x].map(f32::from) };
    let (w, h) = p.size();
    let dst = ctx.wide_draw_image();
    let mut out = Vec::with_capacity(w * h * if dst.is_some() { crate::wide::TEXEL_BYTES } else { 4 });
    for y in p.y.lo..p.y.hi {
        for x in p.x.lo..p.x.hi {
            let c = if linear {
                p.bilinear(x, y, texel).map(|v| v.round().clamp(0.0, 65535.0) as u16)
            } else {
                texels[p.y.nearest(y) * sw + p.x.nearest(x)]
            };
            match dst {
                // As the destination's texels keep its base format.
                Some((.., base)) => {
                    let e = crate::fbowide::expanded(base, c.map(|v| f32::from(v) / 65535.0));
                    out.extend(e.iter().flat_map(|&v| ((v * 65535.0).round() as u16).to_le_bytes()));
                }
                None => out.extend_from_slice(&crate::wide::narrow8(c)),
            }
        }
    }
    ctx.sync_target();
    let (x, y) = (p.x.lo, p.y.lo);
    match dst {
        Some((id, face, level, _)) => ctx.list.cmds.push(Cmd::TexUpload {
            id,
            face,
            level,
            offset: (x as u32, y as u32),
            size: (w as u32, h as u32),
            data: out,
        }),
        None => ctx.list.cmds.push(Cmd::DrawPixels { x, y, w: w as u32, h: h as u32, data: out }),
    }
}

fn blit_aspect<B: Backend>(ctx: &mut GlContext<B>, p: &Plan, aspect: DepthStencilAspect) {
    // A 32-bit depth buffer's values move as floats, at full precision (the destination
    // converts them to its own format).
    let aspect = match aspect {
        DepthStencilAspect::Depth if ctx.depth_buffer_bits() == 32 => DepthStencilAspect::DepthFloat,
        a => a,
    };
    let src = p.src_rect();
    // read_aspect reads the read framebuffer.
    let Some(v) = ctx.read_aspect(src, aspect) else { return };
    let sw = src[2] as usize;
    let (w, h) = p.size();
    let mut out = Vec::with_capacity(w * h);
    for y in p.y.lo..p.y.hi {
        for x in p.x.lo..p.x.hi {
            out.push(v[p.y.nearest(y) * sw + p.x.nearest(x)]);
        }
    }
    ctx.sync_target();
    ctx.list.cmds.push(Cmd::WriteDepthStencil { aspect, x: p.x.lo, y: p.y.lo, w: w as u32, h: h as u32, data: out });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_axis_scales_mirrors_and_clips() {
        // 2 source pixels onto 4: each twice.
        let a = Axis::new([0, 2], [0, 4], 8, [0, 100]).unwrap();
        assert_eq!((a.lo, a.hi), (0, 4));
        assert_eq!((0..4).map(|x| a.nearest(x) + a.src_lo as usize).collect::<Vec<_>>(), [0, 0, 1, 1]);
        // Mirrored: source 0..4 onto destination 4..0.
        let m = Axis::new([0, 4], [4, 0], 8, [0, 100]).unwrap();
        assert_eq!((0..4).map(|x| m.nearest(x) + m.src_lo as usize).collect::<Vec<_>>(), [3, 2, 1, 0]);
        // Source partly outside the read framebuffer (width 4): only pixels reading inside.
        let c = Axis::new([2, 6], [0, 4], 4, [0, 100]).unwrap();
        assert_eq!((c.lo, c.hi), (0, 2));
        // Destination window (scissor) 1..3.
        let s = Axis::new([0, 4], [0, 4], 8, [1, 3]).unwrap();
        assert_eq!((s.lo, s.hi), (1, 3));
        assert!(Axis::new([0, 4], [0, 4], 8, [5, 9]).is_none());
    }
}
