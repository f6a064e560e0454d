//! As-rigid-as-possible refinement of a chart's UVs (Liu et al. 2008,
//! local/global), and the per-chart L2 stretch it is judged by.
//!
//! LSCM is conformal, so on doubly curved charts it spreads the area error
//! over the chart, which is what Sander's L2 stretch penalises.  ARAP pulls
//! every triangle towards a rotated copy of itself, trading a little angle
//! error for much less area error.  The caller keeps the result only when it
//! passes the same injectivity validation and lowers the stretch.

use crate::solver::pcg;
use crate::topo::ChartTopo;
use crate::vec3::*;

/// Triangle in its own plane: q0 = origin, q1 on +x, q2 above (CCW).
pub fn local_tri(topo: &ChartTopo, i: usize) -> [[f64; 2]; 3] {
    let [a, b, c] = topo.corners[i].map(|v| topo.pos[v as usize]);
    let e1 = sub(b, a);
    let e2 = sub(c, a);
    let l1 = norm(e1).max(1e-300);
    let x = scale(e1, 1.0 / l1);
    let nrm = cross(e1, e2);
    let y = normalize(cross(nrm, x));
    [[0.0, 0.0], [l1, 0.0], [dot(e2, x), dot(e2, y)]]
}

/// Normalised L2 stretch of one chart (Sander et al. 2001): 1.0 for an
/// isometry up to scale, infinite when a triangle is flipped or collapsed.
pub fn chart_l2(topo: &ChartTopo, uv: &[[f64; 2]]) -> f64 {
    let (mut e, mut a3s, mut a2s) = (0.0, 0.0, 0.0);
    for t in &topo.corners {
        let q = t.map(|v| topo.pos[v as usize]);
        let p = t.map(|v| uv[v as usize]);
        let a2 = area2(p[0], p[1], p[2]);
        let a3 = 0.5 * norm(cross(sub(q[1], q[0]), sub(q[2], q[0])));
        if a3 <= 0.0 {
            continue;
        }
        if a2 <= 0.0 {
            return f64::INFINITY;
        }
        let comb =
            |c1: f64, c2: f64, c3: f64| [0, 1, 2].map(|d| (q[0][d] * c1 + q[1][d] * c2 + q[2][d] * c3) / (2.0 * a2));
        let ss = comb(p[1][1] - p[2][1], p[2][1] - p[0][1], p[0][1] - p[1][1]);
        let st = comb(p[2][0] - p[1][0], p[0][0] - p[2][0], p[1][0] - p[0][0]);
        e += a3 * 0.5 * (dot(ss, ss) + dot(st, st));
        a3s += a3;
        a2s += a2;
    }
    if a3s > 0.0 {
        (e / a3s * a2s / a3s).sqrt()
    } else {
        1.0
    }
}

/// Runs up to `iters` local/global ARAP iterations from `init` (which
/// should already have UV area ≈ 3D area; ARAP is not scale invariant).
pub fn refine(topo: &ChartTopo, init: &[[f64; 2]], iters: usize) -> Vec<[f64; 2]> {
    refine_where(topo, init, &vec![true; topo.pos.len()], iters)
}

/// ARAP where only the vertices with `free[v]` move; the others keep their
/// `init` position.  The cost is proportional to the free region, so a
/// seam can be relaxed without touching the rest of a large chart.
pub fn refine_where(topo: &ChartTopo, init: &[[f64; 2]], free: &[bool], iters: usize) -> Vec<[f64; 2]> {
    let mut x = init.to_vec();
    // Free vertices get compact ids; triangles touching one are active.
    let mut id = vec![u32::MAX; x.len()];
    let mut nfree = 0usize;
    for (v, &f) in free.iter().enumerate() {
        if f {
            id[v] = nfree as u32;
            nfree += 1;
        }
    }
    let active: Vec<usize> =
        (0..topo.corners.len()).filter(|&i| topo.corners[i].iter().any(|&v| free[v as usize])).collect();
    if nfree == 0 || active.is_empty() {
        return x;
    }
    // Per active triangle: local coordinates and the half cotangent weight
    // of the edge opposite each corner (w[k] belongs to edge k+1 → k+2).
    let local: Vec<[[f64; 2]; 3]> = active.iter().map(|&i| local_tri(topo, i)).collect();
    let weights: Vec<[f64; 3]> = local
        .iter()
        .map(|q| {
            [0, 1, 2].map(|k| {
                let (a, b, c) = (q[k], q[(k + 1) % 3], q[(k + 2) % 3]);
                let (u, v) = ([b[0] - a[0], b[1] - a[1]], [c[0] - a[0], c[1] - a[1]]);
                let cr = (u[0] * v[1] - u[1] * v[0]).abs().max(1e-300);
                // Clamped at 0: a negative weight on a very obtuse triangle can
                // pull its edge the wrong way and fold a thin chart.
                (0.5 * (u[0] * v[0] + u[1] * v[1]) / cr).max(0.0)
            })
        })
        .collect();
    // Edges in compact ids (u32::MAX: a fixed end, which only adds to the
    // diagonal because the update of a fixed vertex is zero).
    let mut edges: Vec<(u32, u32, f64)> = Vec::with_capacity(3 * active.len());
    let mut diag = vec![0.0; 2 * nfree];
    for (&t, w) in active.iter().zip(&weights) {
        let c = topo.corners[t];
        for k in 0..3 {
            let (i, j) = (id[c[(k + 1) % 3] as usize], id[c[(k + 2) % 3] as usize]);
            if i == u32::MAX && j == u32::MAX {
                continue;
            }
            edges.push((i, j, w[k]));
            for v in [i, j] {
                if v != u32::MAX {
                    diag[2 * v as usize] += w[k];
                    diag[2 * v as usize + 1] += w[k];
                }
            }
        }
    }
    // With every vertex free the Laplacian has translations as null space;
    // that is harmless because the residual always sums to zero.
    let mut op = |p: &[f64], y: &mut [f64]| {
        y.iter_mut().for_each(|v| *v = 0.0);
        for &(i, j, w) in &edges {
            for d in 0..2 {
                let pi = if i == u32::MAX { 0.0 } else { p[2 * i as usize + d] };
                let pj = if j == u32::MAX { 0.0 } else { p[2 * j as usize + d] };
                let r = w * (pi - pj);
                if i != u32::MAX {
                    y[2 * i as usize + d] += r;
                }
                if j != u32::MAX {
                    y[2 * j as usize + d] -= r;
                }
            }
        }
    };
    let mut r = vec![0.0; 2 * nfree];
    let mut delta = vec![0.0; 2 * nfree];
    let mut first = 0.0;
    for it in 0..iters {
        // Local step: best proper rotation of each 3D triangle onto its UV
        // image (closed form in 2D, no SVD), giving the residual
        // r = b(R) - L x of the global step directly.
        r.iter_mut().for_each(|v| *v = 0.0);
        for ((&t, w), q) in active.iter().zip(&weights).zip(&local) {
            let c = topo.corners[t];
            let e = |k: usize| {
                let (i, j) = (c[(k + 1) % 3] as usize, c[(k + 2) % 3] as usize);
                let du = [x[i][0] - x[j][0], x[i][1] - x[j][1]];
                let dq = [q[(k + 1) % 3][0] - q[(k + 2) % 3][0], q[(k + 1) % 3][1] - q[(k + 2) % 3][1]];
                (i, j, du, dq)
            };
            let (mut s00, mut s01, mut s10, mut s11) = (0.0, 0.0, 0.0, 0.0);
            for (k, &wk) in w.iter().enumerate() {
                let (_, _, du, dq) = e(k);
                s00 += wk * du[0] * dq[0];
                s01 += wk * du[0] * dq[1];
                s10 += wk * du[1] * dq[0];
                s11 += wk * du[1] * dq[1];
            }
            let (sn, cs) = (s10 - s01).atan2(s00 + s11).sin_cos();
            for (k, &wk) in w.iter().enumerate() {
                let (i, j, du, dq) = e(k);
                let rot = [cs * dq[0] - sn * dq[1], sn * dq[0] + cs * dq[1]];
                for d in 0..2 {
                    let g = wk * (rot[d] - du[d]);
                    if id[i] != u32::MAX {
                        r[2 * id[i] as usize + d] += g;
                    }
                    if id[j] != u32::MAX {
                        r[2 * id[j] as usize + d] -= g;
                    }
                }
            }
        }
        let rn = r.iter().map(|v| v * v).sum::<f64>().sqrt();
        if it == 0 {
            first = rn;
        }
        // Converged (e.g. an isometric glue of two charts): stop early.
        if rn <= 1e-6 * first || rn == 0.0 {
            break;
        }
        // Global step in update form; a loose tolerance is enough because
        // the next local step corrects the rest.
        delta.iter_mut().for_each(|v| *v = 0.0);
        pcg(&mut op, &r, &diag, &mut delta, 1e-3, (4 * nfree + 50).min(MAX_CG));
        for (v, &i) in id.iter().enumerate() {
            if i != u32::MAX {
                x[v][0] += delta[2 * i as usize];
                x[v][1] += delta[2 * i as usize + 1];
            }
        }
    }
    x
}

/// CG iterations per global step: the next local step corrects what a
/// truncated solve leaves, and thin triangles otherwise make CG crawl.
const MAX_CG: usize = 30;
