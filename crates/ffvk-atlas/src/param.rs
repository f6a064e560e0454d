//! Per-chart parametrization: LSCM (Lévy et al. 2002) solved with CG,
//! a Tutte / mean-value fallback for single-chart mode, validation (no flips,
//! no fold-overs, no boundary self-intersection) and recursive splitting of
//! charts that fail.

use crate::arap::{self, chart_l2, local_tri};
use crate::charts::split;
use crate::mesh::Mesh;
use crate::solver::pcg;
use crate::topo::ChartTopo;
use crate::vec3::*;

/// How a chart got its UVs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum Method {
    /// Least-squares conformal map.
    Lscm,
    /// Orthogonal projection onto the chart's mean plane.
    Planar,
    /// Convex-combination map onto a circle (always valid, high stretch).
    Tutte,
}

/// Which fallback to use when LSCM fails validation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// LSCM, else planar projection, else split.
    Charts,
    /// LSCM, else Tutte, else split (keeps one chart whenever possible).
    Single,
}

/// A parametrized chart.  UV area equals 3D area (unit texel density).
#[derive(Debug, Clone)]
pub struct ChartUv {
    /// Topology (faces, corners, chart vertices).
    pub topo: ChartTopo,
    /// UV per chart vertex.
    pub uv: Vec<[f64; 2]>,
    /// Method that produced `uv`.
    pub method: Method,
}

/// Parametrizes `faces`, splitting until every piece is valid.
pub fn parametrize(mesh: &Mesh, adj: &[[Option<u32>; 3]], faces: Vec<u32>, mode: Mode) -> Vec<ChartUv> {
    let mut out = Vec::new();
    let mut stack = vec![faces];
    while let Some(faces) = stack.pop() {
        let topo = ChartTopo::new(mesh, adj, &faces);
        if topo.is_disc() || faces.len() == 1 {
            if let Some(c) = flatten(mesh, topo, mode) {
                out.push(c);
                continue;
            }
        }
        match split(mesh, adj, &faces) {
            Some((a, b)) => {
                stack.push(b);
                stack.push(a);
            }
            None => {
                // One face always flattens; unreachable in practice, but keep
                // the face (projected) instead of dropping it.
                let topo = ChartTopo::new(mesh, adj, &faces);
                let uv = planar(&topo, mesh);
                out.push(normalized(ChartUv { topo, uv, method: Method::Planar }));
            }
        }
    }
    out
}

/// Flattens `faces` as one chart without splitting: None when they are not
/// a disc or no method gives a valid map (used to try chart merges).
pub fn flatten_faces(mesh: &Mesh, adj: &[[Option<u32>; 3]], faces: &[u32], mode: Mode) -> Option<ChartUv> {
    let topo = ChartTopo::new(mesh, adj, faces);
    if !topo.is_disc() && faces.len() > 1 {
        return None;
    }
    flatten(mesh, topo, mode)
}

fn flatten(mesh: &Mesh, topo: ChartTopo, mode: Mode) -> Option<ChartUv> {
    let proj = planar(&topo, mesh);
    if topo.faces.len() == 1 {
        return Some(normalized(ChartUv { topo, uv: proj, method: Method::Planar }));
    }
    let lscm = lscm(&topo, &proj);
    if valid(&topo, &lscm) {
        let c = normalized(ChartUv { topo, uv: lscm, method: Method::Lscm });
        return Some(refined(c));
    }
    let (uv, method) = match mode {
        Mode::Charts => (proj, Method::Planar),
        Mode::Single => (tutte(&topo), Method::Tutte),
    };
    valid(&topo, &uv).then(|| refined(normalized(ChartUv { topo, uv, method })))
}

/// ARAP refinement of a valid chart, kept only when it stays valid and
/// lowers the L2 stretch (nearly isometric charts are left alone).
fn refined(c: ChartUv) -> ChartUv {
    let before = chart_l2(&c.topo, &c.uv);
    if before < 1.0 + ARAP_MIN_EXCESS {
        return c;
    }
    let uv = arap::refine(&c.topo, &c.uv, ARAP_ITERS);
    if valid(&c.topo, &uv) && chart_l2(&c.topo, &uv) < before {
        return normalized(ChartUv { uv, ..c });
    }
    c
}

/// ARAP iterations per chart (most of the gain comes in the first few).
const ARAP_ITERS: usize = 4;

/// Charts whose LSCM stretch is below 1 + this are not refined.
const ARAP_MIN_EXCESS: f64 = 5e-4;

/// Orthogonal projection on the area-weighted mean plane, oriented so that
/// front-facing triangles stay counter-clockwise.
fn planar(topo: &ChartTopo, mesh: &Mesh) -> Vec<[f64; 2]> {
    let ns = topo.faces.iter().fold([0.0; 3], |s, &f| add(s, scale(mesh.normals[f as usize], mesh.areas[f as usize])));
    let n = normalize(ns);
    let n = if norm(n) == 0.0 { [0.0, 0.0, 1.0] } else { n };
    let helper = if n[0].abs() < 0.9 { [1.0, 0.0, 0.0] } else { [0.0, 1.0, 0.0] };
    let t1 = normalize(cross(helper, n));
    let t2 = cross(n, t1);
    topo.pos.iter().map(|p| [dot(*p, t1), dot(*p, t2)]).collect()
}

/// Work budget of one LSCM solve, in vertex-iterations of CG.
///
/// Jacobi-preconditioned CG needs O(√n) iterations of O(n) work on a chart of
/// n vertices, so an unbounded solve grows as n^1.5: a 100k-vertex height
/// field took ~14k iterations (84 s). The warm start (the planar projection)
/// is already valid on large near-planar charts and ARAP refinement follows,
/// so past a few hundred iterations the stretch does not change (measured on
/// a 200k-triangle grid: L2 1.0050 after 150 iterations, 1.0055 after 1500,
/// 1.0051 converged). Charts up to a few thousand vertices converge within
/// the budget, as before.
const LSCM_WORK: usize = 25_000_000;

/// CG iteration limit of the LSCM solve of a chart with `nv` vertices.
pub fn lscm_max_iterations(nv: usize) -> usize {
    (20 * nv + 200).min((LSCM_WORK / nv.max(1)).max(200))
}

/// LSCM with two pinned boundary vertices (farthest pair), warm-started
/// from `init` (whose pinned coordinates are kept).
fn lscm(topo: &ChartTopo, init: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let nv = topo.pos.len();
    let bnd = &topo.loops[0];
    let far = |from: usize, set: &[u32]| {
        set.iter()
            .copied()
            .max_by(|&a, &b| {
                norm(sub(topo.pos[a as usize], topo.pos[from]))
                    .total_cmp(&norm(sub(topo.pos[b as usize], topo.pos[from])))
            })
            .unwrap_or(0) as usize
    };
    let p0 = far(bnd[0] as usize, bnd);
    let p1 = far(p0, bnd);
    // Rows: per triangle two CR residuals, coefficients on (u_i, v_i).
    let mut rows: Vec<[(usize, f64); 6]> = Vec::with_capacity(2 * topo.faces.len());
    for (i, c) in topo.corners.iter().enumerate() {
        let q = local_tri(topo, i);
        let a2 = (q[1][0] - q[0][0]) * (q[2][1] - q[0][1]) - (q[1][1] - q[0][1]) * (q[2][0] - q[0][0]);
        if a2.abs() < 1e-300 {
            continue;
        }
        let w = (0.5 * a2.abs()).sqrt();
        let mut g = [[0.0; 2]; 3];
        for j in 0..3 {
            let (s, t) = (q[(j + 1) % 3], q[(j + 2) % 3]);
            g[j] = [-(t[1] - s[1]) / a2, (t[0] - s[0]) / a2];
        }
        let u = |j: usize| 2 * c[j] as usize;
        // r1 = u_x - v_y ; r2 = u_y + v_x
        rows.push([
            (u(0), w * g[0][0]),
            (u(1), w * g[1][0]),
            (u(2), w * g[2][0]),
            (u(0) + 1, -w * g[0][1]),
            (u(1) + 1, -w * g[1][1]),
            (u(2) + 1, -w * g[2][1]),
        ]);
        rows.push([
            (u(0), w * g[0][1]),
            (u(1), w * g[1][1]),
            (u(2), w * g[2][1]),
            (u(0) + 1, w * g[0][0]),
            (u(1) + 1, w * g[1][0]),
            (u(2) + 1, w * g[2][0]),
        ]);
    }
    let mut pinned = vec![false; 2 * nv];
    for p in [p0, p1] {
        pinned[2 * p] = true;
        pinned[2 * p + 1] = true;
    }
    let apply = |x: &[f64], y: &mut [f64]| {
        y.iter_mut().for_each(|v| *v = 0.0);
        for r in &rows {
            let s: f64 = r.iter().map(|&(j, a)| a * x[j]).sum();
            for &(j, a) in r {
                y[j] += a * s;
            }
        }
    };
    let mut xp = vec![0.0; 2 * nv];
    let mut x = vec![0.0; 2 * nv];
    for v in 0..nv {
        x[2 * v] = init[v][0];
        x[2 * v + 1] = init[v][1];
        if pinned[2 * v] {
            xp[2 * v] = init[v][0];
            xp[2 * v + 1] = init[v][1];
            x[2 * v] = 0.0;
            x[2 * v + 1] = 0.0;
        }
    }
    let mut b = vec![0.0; 2 * nv];
    apply(&xp, &mut b);
    for (j, bj) in b.iter_mut().enumerate() {
        *bj = if pinned[j] { 0.0 } else { -*bj };
    }
    let mut diag = vec![0.0; 2 * nv];
    for r in &rows {
        for &(j, a) in r {
            diag[j] += a * a;
        }
    }
    let mut tmp = vec![0.0; 2 * nv];
    let mut op = |p: &[f64], y: &mut [f64]| {
        tmp.copy_from_slice(p);
        for (j, t) in tmp.iter_mut().enumerate() {
            if pinned[j] {
                *t = 0.0;
            }
        }
        apply(&tmp, y);
        for (j, yj) in y.iter_mut().enumerate() {
            if pinned[j] {
                *yj = 0.0;
            }
        }
    };
    let t0 = std::time::Instant::now();
    let it = pcg(&mut op, &b, &diag, &mut x, 1e-9, lscm_max_iterations(nv));
    if std::env::var_os("FFVK_ATLAS_TRACE").is_some() && nv > 1000 {
        eprintln!("lscm: {nv} vertices, {it} CG iterations, {:?}", t0.elapsed());
    }
    (0..nv).map(|v| [x[2 * v] + xp[2 * v], x[2 * v + 1] + xp[2 * v + 1]]).collect()
}

/// Convex-combination map: boundary on a circle (arc length), interior by
/// symmetrised mean-value weights, all positive, so by Floater's theorem the
/// result is a valid embedding (up to solver tolerance).
fn tutte(topo: &ChartTopo) -> Vec<[f64; 2]> {
    let nv = topo.pos.len();
    let bnd = &topo.loops[0];
    let mut uv = vec![[0.0; 2]; nv];
    let lens: Vec<f64> = (0..bnd.len())
        .map(|i| norm(sub(topo.pos[bnd[(i + 1) % bnd.len()] as usize], topo.pos[bnd[i] as usize])).max(1e-300))
        .collect();
    let total: f64 = lens.iter().sum();
    let mut acc = 0.0;
    for (i, &v) in bnd.iter().enumerate() {
        let t = std::f64::consts::TAU * acc / total;
        uv[v as usize] = [t.cos(), t.sin()];
        acc += lens[i];
    }
    let mut edges: Vec<(usize, usize, f64)> = Vec::new();
    for c in &topo.corners {
        for k in 0..3 {
            let (i, j, o) = (c[k] as usize, c[(k + 1) % 3] as usize, c[(k + 2) % 3] as usize);
            let (pi, pj, po) = (topo.pos[i], topo.pos[j], topo.pos[o]);
            let ang = |a: [f64; 3], b: [f64; 3], c: [f64; 3]| {
                let (u, v) = (sub(b, a), sub(c, a));
                norm(cross(u, v)).atan2(dot(u, v))
            };
            let l = norm(sub(pj, pi)).max(1e-300);
            let w = ((ang(pi, pj, po) / 2.0).tan() + (ang(pj, pi, po) / 2.0).tan()) / (2.0 * l);
            edges.push((i, j, w.max(1e-12)));
        }
    }
    let fixed: Vec<bool> = (0..nv).map(|v| topo.on_boundary[v]).collect();
    let mut diag = vec![0.0; 2 * nv];
    let mut b = vec![0.0; 2 * nv];
    for &(i, j, w) in &edges {
        for (a, o) in [(i, j), (j, i)] {
            if fixed[a] {
                continue;
            }
            diag[2 * a] += w;
            diag[2 * a + 1] += w;
            if fixed[o] {
                b[2 * a] += w * uv[o][0];
                b[2 * a + 1] += w * uv[o][1];
            }
        }
    }
    let mut op = |x: &[f64], y: &mut [f64]| {
        y.iter_mut().for_each(|v| *v = 0.0);
        for &(i, j, w) in &edges {
            for (a, o) in [(i, j), (j, i)] {
                if fixed[a] {
                    continue;
                }
                for d in 0..2 {
                    y[2 * a + d] += w * x[2 * a + d];
                    if !fixed[o] {
                        y[2 * a + d] -= w * x[2 * o + d];
                    }
                }
            }
        }
    };
    for (j, d) in diag.iter_mut().enumerate() {
        if fixed[j / 2] {
            *d = 1.0;
        }
    }
    let mut x = vec![0.0; 2 * nv];
    pcg(&mut op, &b, &diag, &mut x, 1e-12, 20 * nv + 200);
    for v in 0..nv {
        if !fixed[v] {
            uv[v] = [x[2 * v], x[2 * v + 1]];
        }
    }
    uv
}

/// Rescales so that UV area equals 3D area and recentres at the origin.
pub(crate) fn normalized(mut c: ChartUv) -> ChartUv {
    let (mut a3, mut a2) = (0.0, 0.0);
    for t in &c.topo.corners {
        let [p, q, r] = t.map(|v| c.topo.pos[v as usize]);
        a3 += 0.5 * norm(cross(sub(q, p), sub(r, p)));
        let [x, y, z] = t.map(|v| c.uv[v as usize]);
        a2 += area2(x, y, z);
    }
    let s = if a2 > 0.0 && a3 > 0.0 { (a3 / a2).sqrt() } else { 1.0 };
    let n = c.uv.len().max(1) as f64;
    let m = c.uv.iter().fold([0.0, 0.0], |m, p| [m[0] + p[0] / n, m[1] + p[1] / n]);
    for p in &mut c.uv {
        *p = [(p[0] - m[0]) * s, (p[1] - m[1]) * s];
    }
    c
}

/// No flipped or degenerate triangle, no interior vertex whose fan wraps
/// around more than once, and no boundary self-intersection: together these
/// make the map injective on a disc.
pub fn valid(topo: &ChartTopo, uv: &[[f64; 2]]) -> bool {
    if uv.iter().any(|p| !p[0].is_finite() || !p[1].is_finite()) {
        return false;
    }
    let areas: Vec<f64> =
        topo.corners.iter().map(|t| area2(uv[t[0] as usize], uv[t[1] as usize], uv[t[2] as usize])).collect();
    let total: f64 = areas.iter().map(|a| a.abs()).sum();
    if total <= 0.0 || areas.iter().any(|&a| a <= 1e-12 * total) {
        return false;
    }
    // Every corner now turns counter-clockwise by less than π, so the fan of
    // an interior vertex winds around it exactly as many times as its
    // corners cross the ray pointing along +u from it: once, unless it is a
    // branch point.  (Counting crossings needs no trigonometry.)
    let mut winding = vec![0u32; uv.len()];
    for t in &topo.corners {
        for k in 0..3 {
            let (a, b, c) = (uv[t[k] as usize], uv[t[(k + 1) % 3] as usize], uv[t[(k + 2) % 3] as usize]);
            if b[1] < a[1] && c[1] >= a[1] {
                winding[t[k] as usize] += 1;
            }
        }
    }
    if (0..uv.len()).any(|v| !topo.on_boundary[v] && winding[v] != 1) {
        return false;
    }
    topo.loops.iter().all(|l| !self_intersects(l, uv))
}

/// Boundary polygon self-intersection test on a uniform grid.
fn self_intersects(lp: &[u32], uv: &[[f64; 2]]) -> bool {
    let n = lp.len();
    if n < 4 {
        return false;
    }
    let seg = |i: usize| (uv[lp[i] as usize], uv[lp[(i + 1) % n] as usize]);
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for &v in lp {
        for d in 0..2 {
            lo[d] = lo[d].min(uv[v as usize][d]);
            hi[d] = hi[d].max(uv[v as usize][d]);
        }
    }
    let g = (n as f64).sqrt().ceil().max(1.0) as usize;
    let cell = [((hi[0] - lo[0]) / g as f64).max(1e-300), ((hi[1] - lo[1]) / g as f64).max(1e-300)];
    let ci = |x: f64, d: usize| (((x - lo[d]) / cell[d]) as usize).min(g - 1);
    let mut grid: Vec<Vec<usize>> = vec![Vec::new(); g * g];
    for i in 0..n {
        let (a, b) = seg(i);
        for x in ci(a[0].min(b[0]), 0)..=ci(a[0].max(b[0]), 0) {
            for y in ci(a[1].min(b[1]), 1)..=ci(a[1].max(b[1]), 1) {
                grid[y * g + x].push(i);
            }
        }
    }
    for cell in &grid {
        for (x, &i) in cell.iter().enumerate() {
            for &j in &cell[x + 1..] {
                let adjacent = (i + 1) % n == j || (j + 1) % n == i;
                if !adjacent && segments_cross(seg(i), seg(j)) {
                    return true;
                }
            }
        }
    }
    false
}

fn segments_cross((a, b): ([f64; 2], [f64; 2]), (c, d): ([f64; 2], [f64; 2])) -> bool {
    let o = |p: [f64; 2], q: [f64; 2], r: [f64; 2]| (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
    let (d1, d2, d3, d4) = (o(c, d, a), o(c, d, b), o(a, b, c), o(a, b, d));
    // Touching counts as crossing: a pinched boundary is not injective either.
    (d1 * d2 <= 0.0)
        && (d3 * d4 <= 0.0)
        && !(d1 == 0.0 && d2 == 0.0 && d3 == 0.0 && d4 == 0.0 && !overlap1d(a, b, c, d))
}

fn overlap1d(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> bool {
    let k = if (b[0] - a[0]).abs() >= (b[1] - a[1]).abs() { 0 } else { 1 };
    let (l1, h1) = (a[k].min(b[k]), a[k].max(b[k]));
    let (l2, h2) = (c[k].min(d[k]), c[k].max(d[k]));
    l1 <= h2 && l2 <= h1
}
