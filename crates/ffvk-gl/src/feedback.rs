//! Primitives in SELECT and FEEDBACK mode (GL 2.1 §5.2–5.3), on the CPU: the vertex stage
//! (`cpu_vertex.rs`), primitive decomposition, clipping against the view volume and the
//! user clip planes, culling and polygon mode as real GL applies them, then hit depths
//! (selection) or feedback tokens. Nothing reaches the renderer.
//!
//! Decomposition and clipping follow Mesa's draw module (the reference's path): polygons
//! are fed back as triangles (POLYGON_TOKEN 3), a clipped triangle as the fan of its
//! clipped polygon; outlines (polygon mode LINE) start each polygon with a
//! LINE_RESET_TOKEN; colours are per vertex in flat shading too.

use glam::Vec4;

use crate::cmd::Vertex;
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::cpu_vertex::{CpuVertex, VertexStage};
use crate::enums::{Face, FrontFace, PolygonMode, PrimitiveMode};
use crate::select::RenderMode;

/// One fed-back vertex: window x, y, z and clip w, colour, unit 0's texture coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct FeedVertex {
    pub win: Vec4,
    pub color: Vec4,
    pub tex: Vec4,
}

impl Default for FeedVertex {
    fn default() -> Self {
        Self { win: Vec4::W, color: Vec4::ONE, tex: Vec4::W }
    }
}

/// A primitive after decomposition, by vertex index.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Piece {
    Point(usize),
    Line(usize, usize),
    /// A triangle, which of its edges (a→b, b→c, c→a) are edges of the GL primitive, and
    /// whether it starts a GL primitive (its first outline edge is a LINE_RESET_TOKEN).
    Tri([usize; 3], [bool; 3], bool),
}

/// Splits `n` vertices drawn with `mode` as Mesa's draw module does (last vertex
/// provoking; measured on llvmpipe: `tests/tests/select_feedback.rs`). Line primitives
/// get no LINE_RESET_TOKEN there; polygon outlines (polygon mode LINE) do.
fn decompose(mode: PrimitiveMode, n: usize, out: &mut Vec<Piece>) {
    use Piece::*;
    const ALL: [bool; 3] = [true; 3];
    match mode {
        PrimitiveMode::Points => out.extend((0..n).map(Point)),
        PrimitiveMode::Lines => out.extend((0..n / 2).map(|i| Line(2 * i, 2 * i + 1))),
        PrimitiveMode::LineStrip | PrimitiveMode::LineLoop => {
            if n < 2 {
                return;
            }
            out.extend((0..n - 1).map(|i| Line(i, i + 1)));
            if mode == PrimitiveMode::LineLoop {
                out.push(Line(n - 1, 0));
            }
        }
        PrimitiveMode::Triangles => out.extend((0..n / 3).map(|i| Tri([3 * i, 3 * i + 1, 3 * i + 2], ALL, true))),
        PrimitiveMode::TriangleStrip => out.extend((0..n.saturating_sub(2)).map(|i| {
            if i % 2 == 1 {
                Tri([i + 1, i, i + 2], ALL, true)
            } else {
                Tri([i, i + 1, i + 2], ALL, true)
            }
        })),
        PrimitiveMode::TriangleFan => out.extend((1..n.saturating_sub(1)).map(|i| Tri([0, i, i + 1], ALL, true))),
        PrimitiveMode::Quads => {
            for q in (0..n / 4).map(|i| 4 * i) {
                out.push(Tri([q, q + 1, q + 3], [true, false, true], true));
                out.push(Tri([q + 1, q + 2, q + 3], [true, true, false], false));
            }
        }
        PrimitiveMode::QuadStrip => {
            let mut i = 0;
            while i + 3 < n {
                out.push(Tri([i + 2, i, i + 3], [true, false, true], true));
                out.push(Tri([i, i + 1, i + 3], [true, true, false], false));
                i += 2;
            }
        }
        PrimitiveMode::Polygon => {
            let last = n.saturating_sub(3);
            out.extend((0..n.saturating_sub(2)).map(|i| Tri([i + 1, i + 2, 0], [true, i == last, i == 0], i == 0)));
        }
    }
}

/// The clip distances of a vertex: the view volume's six planes, then the enabled user
/// planes (eye space).
fn distances<'a>(v: &CpuVertex, user: &'a [Vec4]) -> impl Iterator<Item = f32> + 'a {
    let (c, eye) = (v.clip, v.eye);
    let volume = [c.w + c.x, c.w - c.x, c.w + c.y, c.w - c.y, c.w + c.z, c.w - c.z];
    volume.into_iter().chain(user.iter().map(move |p| p.dot(eye)))
}

fn distance(v: &CpuVertex, user: &[Vec4], plane: usize) -> f32 {
    distances(v, user).nth(plane).unwrap_or(0.0)
}

/// Whether `v` is inside every plane.
fn inside(v: &CpuVertex, user: &[Vec4]) -> bool {
    distances(v, user).all(|d| d >= 0.0)
}

/// A polygon vertex and whether the edge from it to the next one is shown in LINE mode.
type PolyVertex = (CpuVertex, bool);

/// Clips a convex polygon against every plane in turn (Sutherland–Hodgman); edges along
/// a view-volume plane are hidden, those along a user plane shown (Mesa's rule).
fn clip_polygon(mut poly: Vec<PolyVertex>, user: &[Vec4]) -> Vec<PolyVertex> {
    for plane in 0..6 + user.len() {
        if poly.len() < 3 {
            return Vec::new();
        }
        if poly.iter().all(|(v, _)| distance(v, user, plane) >= 0.0) {
            continue;
        }
        let shown_new = plane >= 6;
        let mut out = Vec::with_capacity(poly.len() + 1);
        for i in 0..poly.len() {
            let (a, ea) = poly[i];
            let (b, _) = poly[(i + 1) % poly.len()];
            let (da, db) = (distance(&a, user, plane), distance(&b, user, plane));
            if da >= 0.0 {
                out.push((a, ea));
            }
            if (da >= 0.0) != (db >= 0.0) {
                if db < 0.0 {
                    // Going out: the new vertex starts the edge along the plane.
                    let t = da / (da - db);
                    out.push((a.lerp(&b, t), shown_new));
                } else {
                    // Coming back in: the new vertex continues the original edge.
                    let t = db / (db - da);
                    out.push((b.lerp(&a, t), ea));
                }
            }
        }
        poly = out;
    }
    if poly.len() < 3 {
        Vec::new()
    } else {
        poly
    }
}

/// Clips a segment; None when nothing is left.
fn clip_line(mut a: CpuVertex, mut b: CpuVertex, user: &[Vec4]) -> Option<(CpuVertex, CpuVertex)> {
    for plane in 0..6 + user.len() {
        let (da, db) = (distance(&a, user, plane), distance(&b, user, plane));
        match (da >= 0.0, db >= 0.0) {
            (true, true) => {}
            (false, false) => return None,
            (true, false) => b = a.lerp(&b, da / (da - db)),
            (false, true) => a = b.lerp(&a, db / (db - da)),
        }
    }
    Some((a, b))
}

/// Where the primitives of one draw go, with the state they are judged by.
struct Sink<'a> {
    viewport: [f32; 4],
    depth: [f32; 2],
    cull: Option<Face>,
    front_ccw: bool,
    polygon_mode: [PolygonMode; 2],
    two_side: bool,
    /// glPolygonOffset (units, factor) per polygon mode (POINT, LINE, FILL) where enabled.
    offset: [Option<(f32, f32)>; 3],
    /// The offset of the triangle being emitted, added to its window z.
    zoff: f32,
    /// The stipple counter was reset (a polygon outline started): the next segment is a
    /// LINE_RESET_TOKEN, whichever primitive it comes from (as the draw module's
    /// feedback stage keeps the flag).
    reset: bool,
    s: &'a mut crate::select::SelectState,
}

impl Sink<'_> {
    fn window(&self, v: &CpuVertex) -> Vec4 {
        let [vx, vy, vw, vh] = self.viewport;
        let [n, f] = self.depth;
        let ndc = v.clip.truncate() / v.clip.w;
        Vec4::new(
            vx + (ndc.x + 1.0) * vw / 2.0,
            vy + (ndc.y + 1.0) * vh / 2.0,
            n + (ndc.z + 1.0) * (f - n) / 2.0,
            v.clip.w,
        )
    }

    /// GL 2.1 §3.5.5's offset of a triangle with window coordinates `w`: the larger depth
    /// slope times the factor plus units times the minimum resolvable difference of a
    /// 24-bit depth buffer (the reference's and ffvk's).
    fn polygon_offset(w: &[Vec4; 3], (units, factor): (f32, f32)) -> f32 {
        let (e, f) = (w[0] - w[2], w[1] - w[2]);
        let det = e.x * f.y - e.y * f.x;
        if det == 0.0 {
            return units / 16_777_215.0;
        }
        let dzdx = ((e.y * f.z - e.z * f.y) / det).abs();
        let dzdy = ((e.z * f.x - e.x * f.z) / det).abs();
        units / 16_777_215.0 + dzdx.max(dzdy) * factor
    }

    fn vertex(&mut self, v: &CpuVertex, back: bool) {
        let mut win = self.window(v);
        if self.zoff != 0.0 {
            win.z = (win.z + self.zoff).clamp(0.0, 1.0);
        }
        match self.s.mode {
            RenderMode::Select => self.s.note_hit(win.z),
            RenderMode::Feedback => {
                let color = if back { v.back } else { v.front };
                write_vertex(self.s, &FeedVertex { win, color, tex: v.tex });
            }
            RenderMode::Render => {}
        }
    }

    fn token(&mut self, t: u32) {
        if self.s.mode == RenderMode::Feedback {
            self.s.feedback.push(t as f32);
        }
    }

    fn point(&mut self, v: &CpuVertex, back: bool) {
        self.token(gl::POINT_TOKEN);
        self.vertex(v, back);
    }

    fn line(&mut self, a: &CpuVertex, b: &CpuVertex, back: bool) {
        let reset = std::mem::take(&mut self.reset);
        self.token(if reset { gl::LINE_RESET_TOKEN } else { gl::LINE_TOKEN });
        self.vertex(a, back);
        self.vertex(b, back);
    }

    /// A clipped triangle: culling, facing and polygon mode (`first`: its outline starts
    /// with a LINE_RESET_TOKEN).
    fn triangle(&mut self, t: [&PolyVertex; 3], first: bool) {
        let w = t.map(|(v, _)| self.window(v));
        let area = (w[1].x - w[0].x) * (w[2].y - w[0].y) - (w[2].x - w[0].x) * (w[1].y - w[0].y);
        let front = (area > 0.0) == self.front_ccw;
        if let Some(face) = self.cull {
            let culled = match face {
                Face::Front => front,
                Face::Back => !front,
                Face::FrontAndBack => true,
            };
            if culled || area == 0.0 {
                return;
            }
        }
        let back = self.two_side && !front;
        let mode = self.polygon_mode[usize::from(!front)];
        let slot = match mode {
            PolygonMode::Point => 0,
            PolygonMode::Line => 1,
            PolygonMode::Fill => 2,
        };
        self.zoff = self.offset[slot].map_or(0.0, |o| Self::polygon_offset(&w, o));
        self.emit_triangle(t, mode, first, back);
        self.zoff = 0.0;
    }

    /// A visible triangle in its polygon mode.
    fn emit_triangle(&mut self, t: [&PolyVertex; 3], mode: PolygonMode, first: bool, back: bool) {
        match mode {
            PolygonMode::Fill => {
                self.token(gl::POLYGON_TOKEN);
                if self.s.mode == RenderMode::Feedback {
                    self.s.feedback.push(3.0);
                }
                for (v, _) in t {
                    self.vertex(v, back);
                }
            }
            PolygonMode::Line => {
                // The draw module's order: c→a, a→b, b→c.
                self.reset |= first;
                for i in [2, 0, 1] {
                    if t[i].1 {
                        self.line(&t[i].0, &t[(i + 1) % 3].0, back);
                    }
                }
            }
            PolygonMode::Point => {
                for (v, shown) in t {
                    if *shown {
                        self.point(v, back);
                    }
                }
            }
        }
    }
}

/// Appends one vertex in the buffer's type.
fn write_vertex(s: &mut crate::select::SelectState, v: &FeedVertex) {
    let (z, w, color, tex) = s.feedback_type.parts();
    let out = &mut s.feedback;
    out.push(v.win.x);
    out.push(v.win.y);
    if z {
        out.push(v.win.z);
    }
    if w {
        out.push(v.win.w);
    }
    if color {
        v.color.to_array().into_iter().for_each(|c| out.push(c));
    }
    if tex {
        v.tex.to_array().into_iter().for_each(|c| out.push(c));
    }
}

/// A draw in SELECT or FEEDBACK mode: `verts` with `mode` become hits or tokens.
pub(crate) fn primitive<B: Backend>(ctx: &mut GlContext<B>, mode: PrimitiveMode, verts: &[Vertex]) {
    let stage = VertexStage::new(ctx);
    let cv: Vec<CpuVertex> = verts.iter().map(|v| stage.run(v)).collect();
    let mut pieces = Vec::new();
    decompose(mode, cv.len(), &mut pieces);
    let r = &ctx.raster;
    let clip = &r.clip;
    let user: Vec<Vec4> = (0..clip.planes.len()).filter(|&i| clip.enabled[i]).map(|i| clip.planes[i]).collect();
    let mut sink = Sink {
        viewport: ctx.transform.viewport.map(|v| v as f32),
        depth: ctx.transform.depth_range,
        cull: r.cull_enabled.then_some(r.cull_face),
        front_ccw: r.fixed.front_face == FrontFace::Ccw,
        polygon_mode: r.fixed.polygon_mode,
        two_side: ctx.lighting.enabled && ctx.lighting.two_side,
        offset: [PolygonMode::Point, PolygonMode::Line, PolygonMode::Fill]
            .map(|m| r.blend_ext.depth_bias(m).map(|[u, f]| (f32::from_bits(u), f32::from_bits(f)))),
        zoff: 0.0,
        reset: false,
        s: &mut ctx.select,
    };
    for p in pieces {
        match p {
            Piece::Point(i) => {
                if inside(&cv[i], &user) {
                    sink.point(&cv[i], false);
                }
            }
            Piece::Line(a, b) => {
                if let Some((a, b)) = clip_line(cv[a], cv[b], &user) {
                    sink.line(&a, &b, false);
                }
            }
            Piece::Tri(ix, edges, starts) => {
                let t = ix.map(|i| cv[i]);
                if t.iter().all(|v| inside(v, &user)) {
                    // Unclipped triangles keep their vertex order.
                    let [a, b, c] = [0, 1, 2].map(|k| (t[k], edges[k]));
                    sink.triangle([&a, &b, &c], starts);
                    continue;
                }
                let poly = clip_polygon((0..3).map(|k| (t[k], edges[k])).collect(), &user);
                // The clipped polygon as a fan whose last vertex is the first one (the
                // provoking position of the draw module's fan); its first triangle
                // restarts the outline's stipple.
                let n = poly.len();
                for i in 2..n {
                    // Only the fan's outer edges are edges of the polygon.
                    let a = poly[i - 1];
                    let b = (poly[i].0, poly[i].1 && i == n - 1);
                    let c = (poly[0].0, poly[0].1 && i == 2);
                    sink.triangle([&a, &b, &c], i == 2);
                }
            }
        }
    }
}

/// The raster position's values a pixel token carries (glRasterPos: the vertex stage's
/// colour and coordinates for the position; glWindowPos: the current ones).
pub(crate) fn note_raster_pos<B: Backend>(ctx: &mut GlContext<B>, object: Option<Vec4>) {
    let cur = ctx.current;
    let v = match object {
        Some(p) => {
            let cv = VertexStage::new(ctx).run(&ctx.vertex_at(p));
            FeedVertex { win: Vec4::new(0.0, 0.0, 0.0, cv.clip.w), color: cv.front, tex: cv.tex }
        }
        None => FeedVertex { win: Vec4::W, color: Vec4::from_array(cur.color), tex: Vec4::from_array(cur.tex[0]) },
    };
    ctx.select.raster = v;
    // GL 2.1 §5.2: a raster position inside the clip volume is a selection hit.
    if ctx.select.mode == RenderMode::Select && ctx.raster_pos.valid {
        ctx.select.note_hit(ctx.raster_pos.window[2]);
    }
}

/// glBitmap / glDrawPixels / glCopyPixels outside GL_RENDER: the token of a valid raster
/// position in FEEDBACK mode (in SELECT mode the raster position made the hit already).
/// True when the call must draw nothing.
pub(crate) fn pixel_token<B: Backend>(ctx: &mut GlContext<B>, token: u32) -> bool {
    if !ctx.select.diverts() {
        return false;
    }
    if ctx.raster_pos.valid {
        let [x, y, z] = ctx.raster_pos.window;
        let s = &mut ctx.select;
        if s.mode == RenderMode::Feedback {
            s.feedback.push(token as f32);
            let v = FeedVertex { win: Vec4::new(x, y, z, s.raster.win.w), ..s.raster };
            write_vertex(s, &v);
        }
    }
    true
}
