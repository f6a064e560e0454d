//! Evaluators (GL 2.1 §5.1), state and specification: glMap1/glMap2, glMapGrid1/2,
//! glGetMap{f,i}v, the MAP1_x/MAP2_x/AUTO_NORMAL flags and the grid glGet values. The
//! evaluation itself (glEvalCoord, glEvalPoint, glEvalMesh) is in `evalcoord.rs`: it runs
//! on the CPU and feeds the immediate-mode vertex path, so everything after it applies
//! unchanged.
//!
//! Errors follow Mesa's `map1`/`map2` order: the domain, the order, the points, the
//! target, the strides, then INVALID_OPERATION when ACTIVE_TEXTURE is not TEXTURE0.

use std::sync::Arc;

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::enums::MapTarget;
use crate::GLenum;

/// GL_MAX_EVAL_ORDER (Mesa and llvmpipe: 30).
pub const MAX_EVAL_ORDER: i32 = 30;

/// One map: orders (u, v; v is 1 for a 1D map), domain (u1, u2, v1, v2) and the control
/// points, u-major, `components` floats each, as Mesa stores (and glGetMap returns) them.
#[derive(Clone, Debug, PartialEq)]
pub struct Map {
    /// Orders in u and v.
    pub order: [i32; 2],
    /// u1, u2, v1, v2.
    pub domain: [f32; 4],
    /// Control points.
    pub points: Vec<f32>,
}

/// glGetMap's query.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapQuery {
    /// GL_COEFF: the control points.
    Coeff,
    /// GL_ORDER.
    Order,
    /// GL_DOMAIN.
    Domain,
}

impl MapQuery {
    /// The GL value.
    pub const fn gl(self) -> GLenum {
        match self {
            Self::Coeff => gl::COEFF,
            Self::Order => gl::ORDER,
            Self::Domain => gl::DOMAIN,
        }
    }
}

/// Components of a map's control points (k of GL 2.1 table 5.1).
pub const fn components(t: MapTarget) -> usize {
    match t {
        MapTarget::Index | MapTarget::TextureCoord1 => 1,
        MapTarget::TextureCoord2 => 2,
        MapTarget::Normal | MapTarget::Vertex3 | MapTarget::TextureCoord3 => 3,
        MapTarget::Color4 | MapTarget::Vertex4 | MapTarget::TextureCoord4 => 4,
    }
}

/// GL's initial map of `t`: order 1, domain [0, 1], the attribute's initial value.
fn initial(t: MapTarget) -> Map {
    let points = match t {
        MapTarget::Index => vec![1.0],
        MapTarget::Color4 => vec![1.0; 4],
        MapTarget::Normal => vec![0.0, 0.0, 1.0],
        MapTarget::Vertex4 | MapTarget::TextureCoord4 => vec![0.0, 0.0, 0.0, 1.0],
        _ => vec![0.0; components(t)],
    };
    Map { order: [1, 1], domain: [0.0, 1.0, 0.0, 1.0], points }
}

/// The maps of both dimensions, by [`MapTarget::index`].
#[derive(Clone, Debug, PartialEq)]
pub struct Maps {
    /// glMap1's maps.
    pub map1: [Map; 9],
    /// glMap2's maps.
    pub map2: [Map; 9],
}

impl Default for Maps {
    fn default() -> Self {
        let all: [Map; 9] = std::array::from_fn(|i| initial(MapTarget::ALL[i]));
        Self { map1: all.clone(), map2: all }
    }
}

/// glMapGrid state (EVAL_BIT).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    /// MAP1_GRID_SEGMENTS.
    pub n1: i32,
    /// MAP1_GRID_DOMAIN.
    pub domain1: [f32; 2],
    /// MAP2_GRID_SEGMENTS.
    pub n2: [i32; 2],
    /// MAP2_GRID_DOMAIN (u1, u2, v1, v2).
    pub domain2: [f32; 4],
}

impl Default for Grid {
    fn default() -> Self {
        Self { n1: 1, domain1: [0.0, 1.0], n2: [1, 1], domain2: [0.0, 1.0, 0.0, 1.0] }
    }
}

/// Evaluator state of a context: the flags and grid (EVAL_BIT) and the maps (in no
/// attribute group; shared so glPushAttrib's copy of the state does not copy them).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Eval {
    /// GL_MAP1_x enables.
    pub map1_on: [bool; 9],
    /// GL_MAP2_x enables.
    pub map2_on: [bool; 9],
    /// GL_AUTO_NORMAL.
    pub auto_normal: bool,
    /// glMapGrid.
    pub grid: Grid,
    /// Control points.
    pub maps: Arc<Maps>,
}

/// An evaluator call compiled into a display list. glMap copies the control points at
/// compile time, densely (strides k and k·vorder at execution, as Mesa's save_Map*, so a
/// stride error of the call is not one of the list), or keeps None where it could not
/// (Mesa's NULL: INVALID_VALUE at execution).
#[derive(Clone, Debug)]
pub(crate) enum EvalOp {
    Map1(GLenum, [f32; 2], i32, Option<Vec<f32>>),
    Map2(GLenum, [f32; 4], [i32; 2], Option<Vec<f32>>),
    Grid1(i32, [f32; 2]),
    Grid2([i32; 2], [f32; 4]),
    Coord1(f32),
    Coord2(f32, f32),
    Point1(i32),
    Point2(i32, i32),
    Mesh1(GLenum, i32, i32),
    Mesh2(GLenum, [i32; 4]),
}

/// Executes a compiled evaluator call.
pub(crate) fn replay<B: Backend>(ctx: &mut GlContext<B>, op: &EvalOp) {
    use crate::evalcoord as ec;
    match op {
        EvalOp::Map1(t, d, o, p) => {
            let k = MapTarget::try_from(*t).map_or(0, components) as i32;
            specify(ctx, false, *t, [d[0], d[1], 0.0, 1.0], [k, k], [*o, 1], p.as_deref().map(Points::F32))
        }
        EvalOp::Map2(t, d, o, p) => {
            let k = MapTarget::try_from_map2(*t).map_or(0, components) as i32;
            specify(ctx, true, *t, *d, [k * o[1], k], *o, p.as_deref().map(Points::F32))
        }
        EvalOp::Grid1(n, d) => map_grid1(ctx, *n, d[0], d[1]),
        EvalOp::Grid2(n, d) => map_grid2(ctx, n[0], d[0], d[1], n[1], d[2], d[3]),
        EvalOp::Coord1(u) => ec::eval_coord1(ctx, *u),
        EvalOp::Coord2(u, v) => ec::eval_coord2(ctx, *u, *v),
        EvalOp::Point1(i) => ec::eval_point1(ctx, *i),
        EvalOp::Point2(i, j) => ec::eval_point2(ctx, *i, *j),
        EvalOp::Mesh1(m, i1, i2) => ec::eval_mesh1(ctx, *m, *i1, *i2),
        EvalOp::Mesh2(m, r) => ec::eval_mesh2(ctx, *m, r[0], r[1], r[2], r[3]),
    }
}

/// Client control points of glMap*f or glMap*d (GL converts doubles to floats).
#[derive(Clone, Copy)]
pub(crate) enum Points<'a> {
    /// glMap*f.
    F32(&'a [f32]),
    /// glMap*d.
    F64(&'a [f64]),
}

impl Points<'_> {
    fn len(&self) -> usize {
        match self {
            Self::F32(p) => p.len(),
            Self::F64(p) => p.len(),
        }
    }

    fn at(&self, i: usize) -> f32 {
        match self {
            Self::F32(p) => p[i],
            Self::F64(p) => p[i] as f32,
        }
    }
}

/// The control points as Mesa copies them: u-major, `k` floats each; None when `p` is too
/// short for the orders and strides (the caller has checked them).
fn copy_points(p: Points<'_>, k: usize, order: [i32; 2], stride: [i32; 2]) -> Option<Vec<f32>> {
    let (uo, vo) = (order[0] as usize, order[1] as usize);
    let (us, vs) = (stride[0] as usize, stride[1] as usize);
    let last = (uo - 1) * us + (vo - 1) * vs + k;
    if p.len() < last {
        return None;
    }
    let mut out = Vec::with_capacity(uo * vo * k);
    for i in 0..uo {
        for j in 0..vo {
            out.extend((0..k).map(|c| p.at(i * us + j * vs + c)));
        }
    }
    Some(out)
}

/// glMap1{f,d} (`two` false) and glMap2{f,d}: `domain` u1, u2, v1, v2; `stride` and
/// `order` in u and v (1D: v unused). `points` None is GL's NULL pointer.
#[allow(clippy::too_many_arguments)]
pub(crate) fn map<B: Backend>(
    ctx: &mut GlContext<B>,
    two: bool,
    target: GLenum,
    domain: [f32; 4],
    stride: [i32; 2],
    order: [i32; 2],
    points: Points<'_>,
) {
    if ctx.lists.compiling.is_some() {
        // Copied now, as Mesa's save_Map*: with the target's k, for a valid order.
        let t = if two { MapTarget::try_from_map2(target) } else { MapTarget::try_from(target) };
        let ok = |o: i32| (1..=MAX_EVAL_ORDER).contains(&o);
        let dims = if two { 2 } else { 1 };
        let copied = t.ok().filter(|_| order[..dims].iter().all(|&o| ok(o)) && points.len() > 0).and_then(|t| {
            let (k, o) = (components(t), if two { order } else { [order[0], 1] });
            let s = if two { stride } else { [stride[0], 0] };
            // Mesa copies with the given strides, unchecked (a stride below k overlaps
            // the points; a negative one is refused here rather than read).
            (s[..dims].iter().all(|&s| s >= 0)).then(|| copy_points(points, k, o, s)).flatten()
        });
        let op = if two {
            EvalOp::Map2(target, domain, order, copied)
        } else {
            EvalOp::Map1(target, [domain[0], domain[1]], order[0], copied)
        };
        if ctx.record(|| crate::lists::ListOp::Eval(op)) {
            return;
        }
    }
    let p = (points.len() > 0).then_some(points);
    specify(ctx, two, target, domain, stride, order, p)
}

/// Validates and stores a map (executed glMap* and its list replay).
#[allow(clippy::too_many_arguments)]
fn specify<B: Backend>(
    ctx: &mut GlContext<B>,
    two: bool,
    target: GLenum,
    domain: [f32; 4],
    stride: [i32; 2],
    order: [i32; 2],
    points: Option<Points<'_>>,
) {
    if ctx.in_begin() {
        return;
    }
    let dims = if two { 2 } else { 1 };
    let name = if two { "glMap2" } else { "glMap1" };
    for d in 0..dims {
        if domain[2 * d] == domain[2 * d + 1] {
            return ctx.set_error_why(gl::INVALID_VALUE, format_args!("{name}: the domain is empty"));
        }
    }
    for &o in &order[..dims] {
        if !(1..=MAX_EVAL_ORDER).contains(&o) {
            return ctx
                .set_error_why(gl::INVALID_VALUE, format_args!("{name}: order {o} is not in 1..={MAX_EVAL_ORDER}"));
        }
    }
    let Some(points) = points else {
        return ctx.set_error_why(gl::INVALID_VALUE, format_args!("{name}: no control points"));
    };
    let t = if two { MapTarget::try_from_map2(target) } else { MapTarget::try_from(target) };
    let Ok(t) = t else {
        let what = crate::debug::enum_label(target);
        return ctx.set_error_why(gl::INVALID_ENUM, format_args!("{name}: {what} is not a map target"));
    };
    let k = components(t);
    for &s in &stride[..dims] {
        if s < k as i32 {
            return ctx.set_error_why(gl::INVALID_VALUE, format_args!("{name}: stride {s} is less than {k}"));
        }
    }
    if ctx.textures.active != 0 {
        return ctx.set_error_why(gl::INVALID_OPERATION, format_args!("{name}: ACTIVE_TEXTURE is not TEXTURE0"));
    }
    let (order, stride) = if two { (order, stride) } else { ([order[0], 1], [stride[0], 0]) };
    let Some(pts) = copy_points(points, k, order, stride) else {
        // Real GL would read past the client's array; refuse it as a NULL pointer.
        return ctx
            .set_error_why(gl::INVALID_VALUE, format_args!("{name}: fewer control points than order and stride need"));
    };
    let domain = if two { domain } else { [domain[0], domain[1], 0.0, 1.0] };
    let maps = Arc::make_mut(&mut ctx.raster.eval.maps);
    let slot = if two { &mut maps.map2[t.index()] } else { &mut maps.map1[t.index()] };
    *slot = Map { order, domain, points: pts };
}

/// glMapGrid1{f,d}.
pub(crate) fn map_grid1<B: Backend>(ctx: &mut GlContext<B>, n: i32, u1: f32, u2: f32) {
    if ctx.record(|| crate::lists::ListOp::Eval(EvalOp::Grid1(n, [u1, u2]))) || ctx.in_begin() {
        return;
    }
    if n < 1 {
        return ctx.set_error_why(gl::INVALID_VALUE, format_args!("glMapGrid1: {n} segments"));
    }
    let g = &mut ctx.raster.eval.grid;
    (g.n1, g.domain1) = (n, [u1, u2]);
}

/// glMapGrid2{f,d}.
pub(crate) fn map_grid2<B: Backend>(ctx: &mut GlContext<B>, un: i32, u1: f32, u2: f32, vn: i32, v1: f32, v2: f32) {
    if ctx.record(|| crate::lists::ListOp::Eval(EvalOp::Grid2([un, vn], [u1, u2, v1, v2]))) || ctx.in_begin() {
        return;
    }
    if un < 1 || vn < 1 {
        return ctx.set_error_why(gl::INVALID_VALUE, format_args!("glMapGrid2: {un}×{vn} segments"));
    }
    let g = &mut ctx.raster.eval.grid;
    (g.n2, g.domain2) = ([un, vn], [u1, u2, v1, v2]);
}

/// glGetMap{f,i}v values before the conversion: COEFF and DOMAIN are reals (Mesa rounds
/// them for the integer form), ORDER integers. Empty on error.
pub(crate) fn get_map<B: Backend>(ctx: &mut GlContext<B>, target: GLenum, query: GLenum) -> crate::query::Queried {
    use crate::query::Queried;
    if ctx.in_begin() {
        return Queried::Ints(Vec::new());
    }
    let (t, two) = match (MapTarget::try_from(target), MapTarget::try_from_map2(target)) {
        (Ok(t), _) => (t, false),
        (_, Ok(t)) => (t, true),
        _ => {
            ctx.set_error_why(
                gl::INVALID_ENUM,
                format_args!("{} is not a map target", crate::debug::enum_label(target)),
            );
            return Queried::Ints(Vec::new());
        }
    };
    let maps = &ctx.raster.eval.maps;
    let m = if two { &maps.map2[t.index()] } else { &maps.map1[t.index()] };
    let dims = if two { 2 } else { 1 };
    match query {
        gl::COEFF => Queried::Rounded(m.points.clone()),
        gl::ORDER => Queried::Ints(m.order[..dims].to_vec()),
        gl::DOMAIN => Queried::Rounded(m.domain[..2 * dims].to_vec()),
        _ => {
            ctx.set_error_why(
                gl::INVALID_ENUM,
                format_args!("{} is not COEFF, ORDER or DOMAIN", crate::debug::enum_label(query)),
            );
            Queried::Ints(Vec::new())
        }
    }
}

/// The evaluator glGet values (MAP1/2_GRID_DOMAIN, _SEGMENTS, MAX_EVAL_ORDER).
pub(crate) fn get(e: &Eval, pname: GLenum) -> Option<Vec<f32>> {
    let g = &e.grid;
    Some(match pname {
        gl::MAP1_GRID_DOMAIN => g.domain1.to_vec(),
        gl::MAP1_GRID_SEGMENTS => vec![g.n1 as f32],
        gl::MAP2_GRID_DOMAIN => g.domain2.to_vec(),
        gl::MAP2_GRID_SEGMENTS => g.n2.map(|n| n as f32).to_vec(),
        gl::MAX_EVAL_ORDER => vec![MAX_EVAL_ORDER as f32],
        _ => return None,
    })
}

/// glPopAttrib of EVAL_BIT: the grid and AUTO_NORMAL (the map enables come back through
/// `caps.rs`, which knows they are in EVAL_BIT too).
pub(crate) fn pop(e: &mut Eval, saved: &Eval) {
    e.grid = saved.grid;
    e.auto_normal = saved.auto_normal;
}
