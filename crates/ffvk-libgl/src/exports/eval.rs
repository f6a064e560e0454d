//! Evaluators: glMap1/2{f,d}, glMapGrid1/2{f,d}, glEvalCoord1/2{f,d}{,v}, glEvalPoint1/2,
//! glEvalMesh1/2, glGetMap{f,d,i}v. The double forms of the grid and coordinate calls
//! convert to float, as GL does; glGetMapdv widens glGetMapfv's floats (GL stores floats).

use ffvk::Gl;

use super::exports;
use crate::ffi;

/// How many values GL reads from glMap's `points` (None where the call fails before
/// reading them: an unknown target, an order outside 1..=MAX_EVAL_ORDER, a short stride).
fn map_len(target: u32, two: bool, stride: [i32; 2], order: [i32; 2]) -> Option<usize> {
    use ffvk_gl::enums::MapTarget;
    let t = if two { MapTarget::try_from_map2(target) } else { MapTarget::try_from(target) };
    let k = ffvk_gl::eval::components(t.ok()?);
    let dims = if two { 2 } else { 1 };
    let ok = (0..dims).all(|d| (1..=ffvk_gl::eval::MAX_EVAL_ORDER).contains(&order[d]) && stride[d] >= k as i32);
    ok.then(|| (0..dims).map(|d| (order[d] as usize - 1) * stride[d] as usize).sum::<usize>() + k)
}

/// The control points glMap reads: empty for NULL (INVALID_VALUE, as GL), one unread
/// value where the call fails before reading.
///
/// # Safety
/// `p` is NULL or holds what GL reads for these arguments.
unsafe fn points<T: Copy + Default>(p: *const T, len: Option<usize>) -> Vec<T> {
    match len {
        // SAFETY: GL's contract for a call that reads its points.
        Some(n) => unsafe { ffi::read(p, n) }.unwrap_or_default(),
        None if p.is_null() => Vec::new(),
        None => vec![T::default()],
    }
}

exports! { procs;
    glMap1f(target: u32, u1: f32, u2: f32, stride: i32, order: i32, p: *const f32) => |c| {
        // SAFETY: GL's contract (order and stride say how many floats `p` holds).
        let v = unsafe { points(p, map_len(target, false, [stride, 0], [order, 1])) };
        c.gl.map1_f(target, u1, u2, stride, order, &v)
    };
    glMap1d(target: u32, u1: f64, u2: f64, stride: i32, order: i32, p: *const f64) => |c| {
        // SAFETY: as glMap1f.
        let v = unsafe { points(p, map_len(target, false, [stride, 0], [order, 1])) };
        c.gl.map1_d(target, u1, u2, stride, order, &v)
    };
    glMap2f(target: u32, u1: f32, u2: f32, us: i32, uo: i32, v1: f32, v2: f32, vs: i32, vo: i32, p: *const f32) => |c| {
        // SAFETY: as glMap1f.
        let v = unsafe { points(p, map_len(target, true, [us, vs], [uo, vo])) };
        c.gl.map2_f(target, u1, u2, us, uo, v1, v2, vs, vo, &v)
    };
    glMap2d(target: u32, u1: f64, u2: f64, us: i32, uo: i32, v1: f64, v2: f64, vs: i32, vo: i32, p: *const f64) => |c| {
        // SAFETY: as glMap1f.
        let v = unsafe { points(p, map_len(target, true, [us, vs], [uo, vo])) };
        c.gl.map2_d(target, u1, u2, us, uo, v1, v2, vs, vo, &v)
    };
    glMapGrid1f(n: i32, u1: f32, u2: f32) => |c| c.gl.map_grid1_f(n, u1, u2);
    glMapGrid1d(n: i32, u1: f64, u2: f64) => |c| c.gl.map_grid1_f(n, u1 as f32, u2 as f32);
    glMapGrid2f(un: i32, u1: f32, u2: f32, vn: i32, v1: f32, v2: f32) => |c| c.gl.map_grid2_f(un, u1, u2, vn, v1, v2);
    glMapGrid2d(un: i32, u1: f64, u2: f64, vn: i32, v1: f64, v2: f64) => |c| {
        c.gl.map_grid2_f(un, u1 as f32, u2 as f32, vn, v1 as f32, v2 as f32)
    };
    glEvalCoord1f(u: f32) => |c| c.gl.eval_coord1_f(u);
    glEvalCoord1d(u: f64) => |c| c.gl.eval_coord1_f(u as f32);
    glEvalCoord2f(u: f32, v: f32) => |c| c.gl.eval_coord2_f(u, v);
    glEvalCoord2d(u: f64, v: f64) => |c| c.gl.eval_coord2_f(u as f32, v as f32);
    glEvalCoord1fv(p: *const f32) => |c| {
        // SAFETY: GL's contract: one float.
        if let Some(u) = unsafe { ffi::read(p, 1) } { c.gl.eval_coord1_f(u[0]) }
    };
    glEvalCoord1dv(p: *const f64) => |c| {
        // SAFETY: GL's contract: one double.
        if let Some(u) = unsafe { ffi::read(p, 1) } { c.gl.eval_coord1_f(u[0] as f32) }
    };
    glEvalCoord2fv(p: *const f32) => |c| {
        // SAFETY: GL's contract: two floats.
        if let Some(u) = unsafe { ffi::read(p, 2) } { c.gl.eval_coord2_f(u[0], u[1]) }
    };
    glEvalCoord2dv(p: *const f64) => |c| {
        // SAFETY: GL's contract: two doubles.
        if let Some(u) = unsafe { ffi::read(p, 2) } { c.gl.eval_coord2_f(u[0] as f32, u[1] as f32) }
    };
    glEvalPoint1(i: i32) => |c| c.gl.eval_point1(i);
    glEvalPoint2(i: i32, j: i32) => |c| c.gl.eval_point2(i, j);
    glEvalMesh1(mode: u32, i1: i32, i2: i32) => |c| c.gl.eval_mesh1(mode, i1, i2);
    glEvalMesh2(mode: u32, i1: i32, i2: i32, j1: i32, j2: i32) => |c| c.gl.eval_mesh2(mode, i1, i2, j1, j2);
    glGetMapfv(target: u32, query: u32, out: *mut f32) => |c| {
        let v = c.gl.get_map_fv(target, query);
        // SAFETY: GL's contract: `out` has room for what the query returns.
        unsafe { ffi::write(out, &v) }
    };
    glGetMapdv(target: u32, query: u32, out: *mut f64) => |c| {
        let v: Vec<f64> = c.gl.get_map_fv(target, query).into_iter().map(f64::from).collect();
        // SAFETY: as glGetMapfv.
        unsafe { ffi::write(out, &v) }
    };
    glGetMapiv(target: u32, query: u32, out: *mut i32) => |c| {
        let v = c.gl.get_map_iv(target, query);
        // SAFETY: as glGetMapfv.
        unsafe { ffi::write(out, &v) }
    };
}
