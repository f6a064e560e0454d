//! Pixel fragments: the one path by which glDrawPixels, glCopyPixels and glBitmap put
//! fragments into the framebuffer (GL 2.1 §3.6.4 "Final conversion" onwards, §3.7).
//!
//! Each fragment is a one-pixel point at its pixel centre in window coordinates, drawn with
//! the current per-fragment state: texturing with the raster texture coordinates, fog (with
//! coordinate 0, as Mesa), then the alpha, stencil and depth tests, blending, logic op and
//! masks exactly as for geometry (the pipeline and fragment shader are the ordinary ones).
//! Vertex-stage state that GL does not apply to pixel fragments is turned off: lighting,
//! texgen and texture matrices (applied at glRasterPos), user clip planes, point size,
//! sprites and attenuation, polygon offset.
//!
//! Zoom (§3.6.4): source pixel (n, m) covers the rectangle from (xr + zx·n, yr + zy·m) to
//! (xr + zx·(n+1), yr + zy·(m+1)); a fragment is produced for every pixel whose centre lies
//! in the zoomed image (half-open: lower edges in, upper edges out) and takes the source
//! pixel its centre falls in.

use std::sync::Arc;

use glam::Mat4;

use crate::cmd::{Cmd, Prim, Vertex};
use crate::context::{Backend, GlContext};
use crate::state::UNITS;

/// What the source pixels give their fragments.
pub(crate) enum Source<'a> {
    /// A colour per pixel (RGBA, clamped), depth = the raster z.
    Color(&'a [[f32; 4]]),
    /// A depth per pixel (clamped), colour = the raster colour.
    Depth(&'a [f32]),
    /// One flag per pixel: set pixels get the raster colour and z (glBitmap).
    Mask(&'a [bool]),
}

impl Source<'_> {
    /// (colour, z) of source pixel `i`, None where no fragment is produced.
    fn at(&self, i: usize, color: [f32; 4], z: f32) -> Option<([f32; 4], f32)> {
        match self {
            Source::Color(c) => Some((c[i], z)),
            Source::Depth(d) => Some((color, d[i])),
            Source::Mask(m) => m[i].then_some((color, z)),
        }
    }
}

/// The destination pixels of one axis: (first pixel, source index per pixel).
pub(crate) fn span(origin: f32, zoom: f32, n: usize, size: u32) -> (i64, Vec<Option<usize>>) {
    if zoom == 0.0 || n == 0 || !origin.is_finite() || !zoom.is_finite() {
        return (0, Vec::new());
    }
    let end = origin as f64 + zoom as f64 * n as f64;
    let (lo, hi) = if zoom > 0.0 { (origin as f64, end) } else { (end, origin as f64) };
    let first = (lo - 1.0).floor().max(0.0) as i64;
    let last = (hi + 1.0).ceil().min(f64::from(size)) as i64;
    // Coverage by the pixel centre in [lo, hi); the source index from the same centre,
    // clamped (a centre on the far edge of a mirrored image takes its last pixel, as
    // llvmpipe's textured quad does).
    let idx = (first..last.max(first))
        .map(|p| {
            let c = p as f64 + 0.5;
            let t = (c - origin as f64) / zoom as f64;
            (c >= lo && c < hi).then(|| t.floor().clamp(0.0, n as f64 - 1.0) as usize)
        })
        .collect();
    (first, idx)
}

/// Draws a `w`×`h` source image (rows bottom-first) with its lower-left corner at window
/// `origin`, zoomed by `zoom`, through the current fragment state.
pub(crate) fn emit<B: Backend>(
    ctx: &mut GlContext<B>,
    origin: [f32; 2],
    zoom: [f32; 2],
    w: usize,
    h: usize,
    src: Source,
) {
    if ctx.lost || !ctx.framebuffer_complete() {
        return;
    }
    if ctx.capture.is_some() {
        // The capture targets (cube faces, paraboloids) place vertices with their own
        // transforms, not window coordinates.
        return ctx.report(format_args!(
            "glDrawPixels/glCopyPixels/glBitmap: not drawn into a cube-map or paraboloid capture \
             (zoom, fragment operations or a bitmap need the fragment path)"
        ));
    }
    let (tw, th) = ctx.target_size();
    let (x0, xs) = span(origin[0], zoom[0], w, tw);
    let (y0, ys) = span(origin[1], zoom[1], h, th);
    let rp = ctx.raster_pos;
    let z = rp.window[2];
    ctx.sync_target();
    let first = ctx.list.vertices.len();
    for (dy, sy) in ys.iter().enumerate() {
        let Some(sy) = *sy else { continue };
        for (dx, sx) in xs.iter().enumerate() {
            let Some(sx) = *sx else { continue };
            let Some((color, z)) = src.at(sy * w + sx, rp.color, z) else { continue };
            let (px, py) = ((x0 + dx as i64) as f32 + 0.5, (y0 + dy as i64) as f32 + 0.5);
            ctx.list.vertices.push(Vertex {
                position: [px, py, z, 1.0],
                normal: [0.0, 0.0, 1.0],
                color,
                tex: rp.tex,
                secondary: [0.0; 3],
                fog_coord: 0.0,
                edge_flag: 1,
            });
        }
    }
    let count = ctx.list.vertices.len() - first;
    if count == 0 {
        return;
    }
    let state = Arc::new(fragment_state(ctx, (tw, th)));
    ctx.list.cmds.push(Cmd::Draw { prim: Prim::Points, first: first as u32, count: count as u32, state });
    if ctx.list.vertices.len() > 1 << 20 {
        ctx.flush_commands();
    }
}

/// The current draw state with the vertex-stage state GL does not apply to pixel
/// fragments turned off and window coordinates as positions.
fn fragment_state<B: Backend>(ctx: &GlContext<B>, (tw, th): (u32, u32)) -> crate::cmd::DrawState {
    let mut s = ctx.build_draw_state();
    let u = &mut s.uniforms;
    // Window (x, y, z) → clip: x, y over the whole target, z from [0, 1] to [−1, 1].
    u.mvp = Mat4::from_cols_array(&[
        2.0 / tw.max(1) as f32,
        0.0,
        0.0,
        0.0,
        0.0,
        2.0 / th.max(1) as f32,
        0.0,
        0.0,
        0.0,
        0.0,
        2.0,
        0.0,
        -1.0,
        -1.0,
        -1.0,
        1.0,
    ])
    .to_cols_array();
    // Eye z = 0: the fog stage reads |eye z|. GL 2.1 §3.10 fogs pixel fragments with the
    // raster distance, but Mesa (llvmpipe, the reference, and every Gallium driver) draws
    // them with fog coordinate 0 (measured: LINEAR fog from −10 to 10 gives f = 0.5 at any
    // distance); ffvk matches the reference.
    u.modelview =
        Mat4::from_cols_array(&[1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0])
            .to_cols_array();
    u.normal_matrix = Mat4::IDENTITY.to_cols_array();
    u.texmat = [Mat4::IDENTITY.to_cols_array(); UNITS];
    u.misc[2] = 1.0;
    u.point_clamp = [1.0, 1.0, 0.0, 0.0];
    u.viewport = [0.0, 0.0, tw as f32, th as f32];
    for unit in s.units.iter_mut().flatten() {
        unit.texgen = [None; 4];
        unit.texmat = false;
    }
    s.lighting.enabled = false;
    s.normalize = false;
    s.rescale_normal = false;
    s.clip_planes = 0;
    s.point_sprite = None;
    s.point_atten = false;
    s.polygon_stipple = false;
    s.raster.depth_bias = None;
    s.raster.cull = None;
    s.viewport = [0, 0, tw as i32, th as i32];
    s.depth_range = [0.0, 1.0];
    s
}

#[cfg(test)]
mod tests {
    use super::span;

    #[test]
    fn zoomed_spans_take_pixel_centres() {
        // Zoom 1 from 3.99998: pixels 4.. (not 3).
        let (first, idx) = span(3.99998, 1.0, 2, 100);
        let hit: Vec<i64> =
            idx.iter().enumerate().filter(|(_, k)| k.is_some()).map(|(i, _)| first + i as i64).collect();
        assert_eq!(hit, vec![4, 5]);
        // Zoom 2: each source pixel twice.
        let (first, idx) = span(10.0, 2.0, 2, 100);
        let got: Vec<(i64, usize)> =
            idx.iter().enumerate().filter_map(|(i, k)| Some((first + i as i64, (*k)?))).collect();
        assert_eq!(got, vec![(10, 0), (11, 0), (12, 1), (13, 1)]);
        // Zoom −1: mirrored to the left of the origin.
        let (first, idx) = span(10.0, -1.0, 2, 100);
        let got: Vec<(i64, usize)> =
            idx.iter().enumerate().filter_map(|(i, k)| Some((first + i as i64, (*k)?))).collect();
        assert_eq!(got, vec![(8, 1), (9, 0)]);
        // Zoom −1.5 from 40 over 9 pixels: [26.5, 40), pixel 26 (centre on the edge) takes
        // the last source pixel.
        let (first, idx) = span(40.0, -1.5, 9, 100);
        let got: Vec<(i64, usize)> =
            idx.iter().enumerate().filter_map(|(i, k)| Some((first + i as i64, (*k)?))).collect();
        assert_eq!(got.first(), Some(&(26, 8)));
        assert_eq!(got.last(), Some(&(39, 0)));
    }
}
