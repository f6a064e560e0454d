//! Evaluation (GL 2.1 §5.1): glEvalCoord1/2, glEvalPoint1/2, glEvalMesh1/2, on the CPU.
//!
//! As Mesa's vbo evaluator: every enabled associated map (COLOR_4, NORMAL, the highest
//! enabled TEXTURE_COORD_n, for unit 0; INDEX has no effect in RGBA) is evaluated, then
//! the vertex map (VERTEX_4 before VERTEX_3) issues a vertex carrying those values; with
//! AUTO_NORMAL a 2D vertex map's normal is the normalised cross product of its partials
//! (the VERTEX_4 form corrected for w). The current values are not changed (GL: "the
//! resulting values are not stored as current values"). Without an enabled vertex map
//! nothing is issued. The vertices go through the immediate-mode path, so lighting,
//! texturing, texgen and display-list compilation apply unchanged. Bézier values and
//! partials come from de Casteljau's construction.

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::enums::MapTarget;
use crate::eval::{components, EvalOp, Map};
use crate::GLenum;

/// A Bézier curve of `order` points (`at(i)`) at `t`: the value and dC/dt.
fn curve(order: usize, at: impl Fn(usize) -> [f32; 4], t: f32) -> ([f32; 4], [f32; 4]) {
    let mut b: Vec<[f32; 4]> = (0..order).map(at).collect();
    let s = 1.0 - t;
    let mut deriv = [0.0; 4];
    for level in (1..order).rev() {
        if level == 1 {
            deriv = std::array::from_fn(|c| (order - 1) as f32 * (b[1][c] - b[0][c]));
        }
        for i in 0..level {
            b[i] = std::array::from_fn(|c| s * b[i][c] + t * b[i + 1][c]);
        }
    }
    (b[0], deriv)
}

/// Control point `i` of a map (components past k are 0).
fn point(m: &Map, k: usize, i: usize) -> [f32; 4] {
    std::array::from_fn(|c| if c < k { m.points[i * k + c] } else { 0.0 })
}

/// A 1D map at domain coordinate `u`.
fn eval1(m: &Map, k: usize, u: f32) -> [f32; 4] {
    let uu = (u - m.domain[0]) * (1.0 / (m.domain[1] - m.domain[0]));
    curve(m.order[0] as usize, |i| point(m, k, i), uu).0
}

/// A 2D map at (u, v): the value and (`partials`: else zero) the partials in u and v.
fn eval2(m: &Map, k: usize, u: f32, v: f32, partials: bool) -> ([f32; 4], [f32; 4], [f32; 4]) {
    let uu = (u - m.domain[0]) * (1.0 / (m.domain[1] - m.domain[0]));
    let vv = (v - m.domain[2]) * (1.0 / (m.domain[3] - m.domain[2]));
    let (uo, vo) = (m.order[0] as usize, m.order[1] as usize);
    // Rows (fixed i) evaluated in v, then the curve through them in u; and the columns.
    let rows: Vec<[f32; 4]> = (0..uo).map(|i| curve(vo, |j| point(m, k, i * vo + j), vv).0).collect();
    let (value, du) = curve(uo, |i| rows[i], uu);
    if !partials {
        return (value, [0.0; 4], [0.0; 4]);
    }
    let cols: Vec<[f32; 4]> = (0..vo).map(|j| curve(uo, |i| point(m, k, i * vo + j), uu).0).collect();
    let (_, dv) = curve(vo, |j| cols[j], vv);
    (value, du, dv)
}

/// `data` with the first `k` components evaluated and GL's defaults (0, 0, 0, 1) after.
fn padded(v: [f32; 4], k: usize) -> [f32; 4] {
    std::array::from_fn(|c| {
        if c < k {
            v[c]
        } else if c == 3 {
            1.0
        } else {
            0.0
        }
    })
}

/// The enabled map of each attribute in `on` (by [`MapTarget::index`]): vertex,
/// colour, normal, texture coordinates (highest n first).
struct Active {
    vertex: Option<MapTarget>,
    color: bool,
    normal: bool,
    tex: Option<MapTarget>,
}

fn active(on: &[bool; 9]) -> Active {
    let is = |t: MapTarget| on[t.index()];
    let first = |ts: &[MapTarget]| ts.iter().copied().find(|&t| is(t));
    use MapTarget as T;
    Active {
        vertex: first(&[T::Vertex4, T::Vertex3]),
        color: is(T::Color4),
        normal: is(T::Normal),
        tex: first(&[T::TextureCoord4, T::TextureCoord3, T::TextureCoord2, T::TextureCoord1]),
    }
}

/// Issues the vertex of an evaluation: `attr(t)` evaluates map `t`; `vertex` the vertex
/// map (value and, for AUTO_NORMAL, the normal). The current values are restored after.
fn issue<B: Backend>(
    ctx: &mut GlContext<B>,
    a: &Active,
    attr: impl Fn(MapTarget) -> [f32; 4],
    vertex: ([f32; 4], Option<[f32; 3]>),
) {
    if ctx.immediate.mode.is_none() {
        // A vertex outside glBegin/glEnd is dropped (as glVertex): nothing to do.
        return;
    }
    let saved = ctx.current;
    let mut set = 0;
    if a.color {
        set |= crate::lists::SET_COLOR;
        ctx.current.color = attr(MapTarget::Color4);
    }
    if a.normal {
        set |= crate::lists::SET_NORMAL;
        let n = attr(MapTarget::Normal);
        ctx.current.normal = [n[0], n[1], n[2]];
    }
    if let Some(t) = a.tex {
        set |= crate::lists::set_tex(0);
        ctx.current.tex[0] = padded(attr(t), components(t));
    }
    if let Some(n) = vertex.1 {
        set |= crate::lists::SET_NORMAL;
        ctx.current.normal = n;
    }
    let index = ctx.immediate.vertices.len();
    ctx.note_evaluated(index, set);
    let v = ctx.vertex_at(glam::Vec4::from_array(vertex.0));
    ctx.immediate.vertices.push(v);
    ctx.current = saved;
}

/// glEvalCoord1{f,d}.
pub(crate) fn eval_coord1<B: Backend>(ctx: &mut GlContext<B>, u: f32) {
    // Between glBegin and glEnd the vertex joins the primitive (a list being compiled
    // records it with the primitive); elsewhere the call is compiled as itself.
    if ctx.immediate.mode.is_none() && ctx.record(|| crate::lists::ListOp::Eval(EvalOp::Coord1(u))) {
        return;
    }
    noted(ctx, EvalOp::Coord1(u), |ctx| coord1(ctx, u))
}

/// glEvalCoord1 between glBegin and glEnd (or outside, where its vertex is dropped).
fn coord1<B: Backend>(ctx: &mut GlContext<B>, u: f32) {
    let e = &ctx.raster.eval;
    let a = active(&e.map1_on);
    let Some(vt) = a.vertex else { return };
    let maps = e.maps.clone();
    let m = |t: MapTarget| &maps.map1[t.index()];
    let pos = padded(eval1(m(vt), components(vt), u), components(vt));
    issue(ctx, &a, |t| eval1(m(t), components(t), u), (pos, None));
}

/// glEvalCoord2{f,d}.
pub(crate) fn eval_coord2<B: Backend>(ctx: &mut GlContext<B>, u: f32, v: f32) {
    if ctx.immediate.mode.is_none() && ctx.record(|| crate::lists::ListOp::Eval(EvalOp::Coord2(u, v))) {
        return;
    }
    noted(ctx, EvalOp::Coord2(u, v), |ctx| coord2(ctx, u, v))
}

/// glEvalCoord2 between glBegin and glEnd (or outside, where its vertex is dropped).
fn coord2<B: Backend>(ctx: &mut GlContext<B>, u: f32, v: f32) {
    let e = &ctx.raster.eval;
    let a = active(&e.map2_on);
    let Some(vt) = a.vertex else { return };
    let (maps, auto) = (e.maps.clone(), e.auto_normal);
    let m = |t: MapTarget| &maps.map2[t.index()];
    let k = components(vt);
    let (p, mut du, mut dv) = eval2(m(vt), k, u, v, auto);
    let pos = padded(p, k);
    let normal = auto.then(|| {
        if k == 4 {
            // The partials of x/w, y/w, z/w (times w²): Mesa's correction.
            for d in [&mut du, &mut dv] {
                *d = std::array::from_fn(|c| if c < 3 { d[c] * p[3] - d[3] * p[c] } else { 0.0 });
            }
        }
        let n = glam::Vec3::new(du[0], du[1], du[2]).cross(glam::Vec3::new(dv[0], dv[1], dv[2]));
        // Mesa's NORMALIZE_3FV leaves a zero vector as it is.
        let len2 = n.length_squared();
        (if len2 > 0.0 { n / len2.sqrt() } else { n }).to_array()
    });
    issue(ctx, &a, |t| eval2(m(t), components(t), u, v, false).0, (pos, normal));
}

/// Runs the evaluation `f` (the call `op`); between the glBegin and glEnd of a list being
/// compiled it is also compiled as the call, so that it is evaluated again, with the maps
/// of that moment, whenever the list executes (`lists::EvalItem`).
fn noted<B: Backend>(ctx: &mut GlContext<B>, op: EvalOp, f: impl FnOnce(&mut GlContext<B>)) {
    let at = ctx.immediate.vertices.len();
    let note = (ctx.immediate.mode.is_some() && ctx.compiling()).then(|| ctx.vertex_at(glam::Vec4::ZERO));
    f(ctx);
    if let Some(base) = note {
        let issued = ctx.immediate.vertices.len() > at;
        ctx.note_eval(at, issued, op, base);
    }
}

/// glEvalPoint1: glEvalCoord1 at grid point `i` (Mesa's arithmetic: i·Δu + u1).
pub(crate) fn eval_point1<B: Backend>(ctx: &mut GlContext<B>, i: i32) {
    if ctx.immediate.mode.is_none() && ctx.record(|| crate::lists::ListOp::Eval(EvalOp::Point1(i))) {
        return;
    }
    noted(ctx, EvalOp::Point1(i), |ctx| {
        let g = ctx.raster.eval.grid;
        let du = (g.domain1[1] - g.domain1[0]) / g.n1 as f32;
        coord1(ctx, i as f32 * du + g.domain1[0])
    })
}

/// glEvalPoint2.
pub(crate) fn eval_point2<B: Backend>(ctx: &mut GlContext<B>, i: i32, j: i32) {
    if ctx.immediate.mode.is_none() && ctx.record(|| crate::lists::ListOp::Eval(EvalOp::Point2(i, j))) {
        return;
    }
    noted(ctx, EvalOp::Point2(i, j), |ctx| {
        let g = ctx.raster.eval.grid;
        let du = (g.domain2[1] - g.domain2[0]) / g.n2[0] as f32;
        let dv = (g.domain2[3] - g.domain2[2]) / g.n2[1] as f32;
        coord2(ctx, i as f32 * du + g.domain2[0], j as f32 * dv + g.domain2[2])
    })
}

/// Runs `f` (glBegin … glEnd of a mesh) without compiling what it issues: the mesh is
/// compiled as itself, so a COMPILE_AND_EXECUTE list must not also get its primitives.
fn executing<B: Backend>(ctx: &mut GlContext<B>, f: impl FnOnce(&mut GlContext<B>)) {
    let compiling = ctx.lists.compiling.take();
    f(ctx);
    ctx.lists.compiling = compiling;
}

/// One strip of a mesh: glBegin(`mode`), glEvalCoord2 at each (u, v), glEnd.
fn strip<B: Backend>(ctx: &mut GlContext<B>, mode: GLenum, coords: impl IntoIterator<Item = (f32, f32)>) {
    crate::vertex::begin(ctx, mode);
    for (u, v) in coords {
        eval_coord2(ctx, u, v);
    }
    crate::vertex::end(ctx);
}

/// Most grid points one glEvalMesh evaluates. GL has no limit (nor an error): a hostile
/// range such as 0..=i32::MAX would run for hours and exhaust memory, so a larger mesh is
/// skipped and reported.
pub const MAX_MESH_POINTS: u64 = 1 << 22;

/// Whether a mesh of `points` grid points is within [`MAX_MESH_POINTS`] (else reported).
fn mesh_fits<B: Backend>(ctx: &mut GlContext<B>, call: &str, points: u64) -> bool {
    if points > MAX_MESH_POINTS {
        ctx.report(format_args!(
            "{call}: {points} grid points exceed ffvk's limit of {MAX_MESH_POINTS} per call; the mesh is skipped"
        ));
        return false;
    }
    true
}

/// Grid points from `a` to `b` inclusive (0 when `b < a`).
fn span(a: i32, b: i32) -> u64 {
    (i64::from(b) - i64::from(a) + 1).max(0) as u64
}

/// glEvalMesh1 (POINT: points, LINE: a line strip), Mesa's loop (u accumulated).
pub(crate) fn eval_mesh1<B: Backend>(ctx: &mut GlContext<B>, mode: GLenum, i1: i32, i2: i32) {
    if ctx.record(|| crate::lists::ListOp::Eval(EvalOp::Mesh1(mode, i1, i2))) || ctx.in_begin() {
        return;
    }
    let prim = match mode {
        gl::POINT => gl::POINTS,
        gl::LINE => gl::LINE_STRIP,
        _ => return mesh_mode_error(ctx, "glEvalMesh1", mode),
    };
    let e = &ctx.raster.eval;
    if active(&e.map1_on).vertex.is_none() || !mesh_fits(ctx, "glEvalMesh1", span(i1, i2)) {
        return;
    }
    let e = &ctx.raster.eval;
    let du = (e.grid.domain1[1] - e.grid.domain1[0]) / e.grid.n1 as f32;
    let u0 = e.grid.domain1[0] + i1 as f32 * du;
    executing(ctx, |ctx| {
        crate::vertex::begin(ctx, prim);
        let mut u = u0;
        for _ in i1..=i2 {
            eval_coord1(ctx, u);
            u += du;
        }
        crate::vertex::end(ctx);
    })
}

/// glEvalMesh2 (POINT: one point primitive, LINE: strips along u then along v, FILL:
/// a triangle strip per row, as Mesa draws GL's quad strips).
pub(crate) fn eval_mesh2<B: Backend>(ctx: &mut GlContext<B>, mode: GLenum, i1: i32, i2: i32, j1: i32, j2: i32) {
    if ctx.record(|| crate::lists::ListOp::Eval(EvalOp::Mesh2(mode, [i1, i2, j1, j2]))) || ctx.in_begin() {
        return;
    }
    if !matches!(mode, gl::POINT | gl::LINE | gl::FILL) {
        return mesh_mode_error(ctx, "glEvalMesh2", mode);
    }
    let e = &ctx.raster.eval;
    if active(&e.map2_on).vertex.is_none() || !mesh_fits(ctx, "glEvalMesh2", span(i1, i2) * span(j1, j2)) {
        return;
    }
    let e = &ctx.raster.eval;
    let d = e.grid.domain2;
    let du = (d[1] - d[0]) / e.grid.n2[0] as f32;
    let dv = (d[3] - d[2]) / e.grid.n2[1] as f32;
    let (u1, v1) = (d[0] + i1 as f32 * du, d[2] + j1 as f32 * dv);
    // Mesa's accumulated coordinates along each axis.
    let us: Vec<f32> = (i1..=i2).scan(u1, |u, _| Some(std::mem::replace(u, *u + du))).collect();
    let vs: Vec<f32> = (j1..=j2).scan(v1, |v, _| Some(std::mem::replace(v, *v + dv))).collect();
    executing(ctx, |ctx| match mode {
        gl::POINT => strip(ctx, gl::POINTS, vs.iter().flat_map(|&v| us.iter().map(move |&u| (u, v)))),
        gl::LINE => {
            for &v in &vs {
                strip(ctx, gl::LINE_STRIP, us.iter().map(|&u| (u, v)));
            }
            for &u in &us {
                strip(ctx, gl::LINE_STRIP, vs.iter().map(|&v| (u, v)));
            }
        }
        _ => {
            for &v in vs.iter().take(vs.len().saturating_sub(1)) {
                strip(ctx, gl::TRIANGLE_STRIP, us.iter().flat_map(|&u| [(u, v), (u, v + dv)]));
            }
        }
    })
}

#[track_caller]
fn mesh_mode_error<B: Backend>(ctx: &mut GlContext<B>, call: &str, mode: GLenum) {
    let m = crate::debug::enum_label(mode);
    ctx.set_error_why(gl::INVALID_ENUM, format_args!("{call}: mode {m} is not POINT, LINE or FILL"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Gl, NullBackend};

    /// de Casteljau's value and derivative against the Bernstein form of a cubic.
    #[test]
    fn curve_matches_bernstein() {
        let p = [[0.0, 0.0, 0.0, 1.0], [1.0, 3.0, 0.0, 1.0], [2.0, -1.0, 0.5, 1.0], [4.0, 2.0, 1.0, 1.0]];
        for t in [0.0f32, 0.2, 0.5, 0.9, 1.0] {
            let s = 1.0 - t;
            let b = [s * s * s, 3.0 * s * s * t, 3.0 * s * t * t, t * t * t];
            let db = [-3.0 * s * s, 3.0 * s * s - 6.0 * s * t, 6.0 * s * t - 3.0 * t * t, 3.0 * t * t];
            let (v, d) = curve(4, |i| p[i], t);
            for c in 0..3 {
                let want: f32 = (0..4).map(|i| b[i] * p[i][c]).sum();
                let dwant: f32 = (0..4).map(|i| db[i] * p[i][c]).sum();
                assert!((v[c] - want).abs() < 1e-5 && (d[c] - dwant).abs() < 1e-4, "t {t} c {c}");
            }
        }
    }

    /// A hostile mesh range is skipped (reported), not run for hours.
    #[test]
    fn huge_mesh_is_skipped() {
        let mut g = GlContext::new(NullBackend);
        g.map2_f(gl::MAP2_VERTEX_3, 0.0, 1.0, 3, 1, 0.0, 1.0, 3, 1, &[0.0; 3]);
        g.enable(gl::MAP2_VERTEX_3);
        g.map1_f(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 1, &[0.0; 3]);
        g.enable(gl::MAP1_VERTEX_3);
        g.eval_mesh2(gl::FILL, 0, i32::MAX, i32::MIN, i32::MAX);
        g.eval_mesh1(gl::LINE, i32::MIN, i32::MAX);
        assert_eq!(g.get_error(), gl::NO_ERROR);
    }
}
