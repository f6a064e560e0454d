//! Geometry of a chart merge: rigid 2D alignment of one chart onto another,
//! convex hulls (to predict how the union packs), and the glued, locally
//! relaxed UV map of the union.

use crate::arap;
use crate::hull::convex_hull;
use crate::mesh::Mesh;
use crate::param::{flatten_faces, normalized, valid, ChartUv, Method, Mode};
use crate::topo::ChartTopo;

/// A proper rigid motion of the plane (rotation about `from`, then
/// translation to `to`); never a reflection, so orientation is kept.
#[derive(Debug, Clone, Copy)]
pub struct Rigid {
    from: [f64; 2],
    to: [f64; 2],
    cs: f64,
    sn: f64,
}

impl Rigid {
    /// Least-squares fit (2D Procrustes) moving each `.1` onto its `.0`.
    pub fn fit(pairs: &[([f64; 2], [f64; 2])]) -> Option<Rigid> {
        if pairs.len() < 2 {
            return None;
        }
        let k = pairs.len() as f64;
        let to = pairs.iter().fold([0.0, 0.0], |s, p| [s[0] + p.0[0] / k, s[1] + p.0[1] / k]);
        let from = pairs.iter().fold([0.0, 0.0], |s, p| [s[0] + p.1[0] / k, s[1] + p.1[1] / k]);
        let (mut sd, mut sc) = (0.0, 0.0);
        for (pa, pb) in pairs {
            let (x, y) = ([pa[0] - to[0], pa[1] - to[1]], [pb[0] - from[0], pb[1] - from[1]]);
            sd += x[0] * y[0] + x[1] * y[1];
            sc += y[0] * x[1] - y[1] * x[0];
        }
        let (sn, cs) = sc.atan2(sd).sin_cos();
        Some(Rigid { from, to, cs, sn })
    }

    /// Applies the motion to a point.
    pub fn apply(&self, p: [f64; 2]) -> [f64; 2] {
        let d = [p[0] - self.from[0], p[1] - self.from[1]];
        [self.to[0] + self.cs * d[0] - self.sn * d[1], self.to[1] + self.sn * d[0] + self.cs * d[1]]
    }
}

/// Convex hull of a chart's UV boundary.
pub fn chart_hull(c: &ChartUv) -> Vec<[f64; 2]> {
    convex_hull(&c.topo.loops.iter().flatten().map(|&v| c.uv[v as usize]).collect::<Vec<_>>())
}

/// UV of the boundary vertices of `c` for the welded vertices `wv` (sorted,
/// deduplicated), in that order; None when one is missing.
pub fn boundary_uv(c: &ChartUv, wv: &[u32]) -> Option<Vec<[f64; 2]>> {
    let mut b: Vec<(u32, u32)> = c.topo.loops.iter().flatten().map(|&v| (c.topo.wv[v as usize], v)).collect();
    b.sort_unstable();
    wv.iter().map(|w| b.binary_search_by_key(w, |e| e.0).ok().map(|k| c.uv[b[k].1 as usize])).collect()
}

/// Flattens the union of charts `a` and `b` (faces `a` then `b`): `b` is
/// moved rigidly onto `a` over their shared vertices, the two copies of each
/// shared vertex are averaged, and ARAP relaxes a band of `rings` vertex
/// rings around the seam.  The cost does not grow with the charts' size, and
/// the result is exact when they meet isometrically (a fold of a hard
/// surface).  Unions of at most `reflatten` faces that still fail are
/// flattened from scratch.
pub fn glue(
    mesh: &Mesh,
    adj: &[[Option<u32>; 3]],
    (a, b): (&ChartUv, &ChartUv),
    mode: Mode,
    (rings, iters, reflatten): (usize, usize, usize),
    scratch: &mut Vec<u32>,
) -> Option<ChartUv> {
    let faces: Vec<u32> = a.topo.faces.iter().chain(&b.topo.faces).copied().collect();
    let topo = ChartTopo::new_in(mesh, adj, &faces, scratch);
    if !topo.is_disc() {
        return None;
    }
    let na = a.topo.faces.len();
    let nv = topo.pos.len();
    // Per merged vertex: sum and count of its UVs coming from a and from b.
    let mut from = [vec![([0.0f64; 2], 0u32); nv], vec![([0.0f64; 2], 0u32); nv]];
    for (i, t) in topo.corners.iter().enumerate() {
        let (s, c, ci) = if i < na { (0, a, i) } else { (1, b, i - na) };
        for k in 0..3 {
            let p = c.uv[c.topo.corners[ci][k] as usize];
            let e = &mut from[s][t[k] as usize];
            *e = ([e.0[0] + p[0], e.0[1] + p[1]], e.1 + 1);
        }
    }
    let mean = |e: ([f64; 2], u32)| [e.0[0] / e.1 as f64, e.0[1] / e.1 as f64];
    let shared: Vec<bool> = (0..nv).map(|v| from[0][v].1 > 0 && from[1][v].1 > 0).collect();
    let pairs: Vec<([f64; 2], [f64; 2])> =
        (0..nv).filter(|&v| shared[v]).map(|v| (mean(from[0][v]), mean(from[1][v]))).collect();
    let rigid = Rigid::fit(&pairs)?;
    let init: Vec<[f64; 2]> = (0..nv)
        .map(|v| match (from[0][v].1 > 0, from[1][v].1 > 0) {
            (true, true) => {
                let (p, q) = (mean(from[0][v]), rigid.apply(mean(from[1][v])));
                [0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1])]
            }
            (true, false) => mean(from[0][v]),
            _ => rigid.apply(mean(from[1][v])),
        })
        .collect();
    let reach = pairs.iter().map(|(p, _)| (p[0] - pairs[0].0[0]).hypot(p[1] - pairs[0].0[1])).fold(0.0, f64::max);
    let gap =
        pairs.iter().map(|(p, q)| (p[0] - rigid.apply(*q)[0]).hypot(p[1] - rigid.apply(*q)[1])).fold(0.0, f64::max);
    let uv = if gap <= 1e-9 * reach {
        init // already isometric along the seam
    } else {
        let mut free = shared;
        for _ in 0..rings {
            let grow: Vec<bool> = topo.corners.iter().map(|t| t.iter().any(|&v| free[v as usize])).collect();
            for (t, g) in topo.corners.iter().zip(grow) {
                if g {
                    t.iter().for_each(|&v| free[v as usize] = true);
                }
            }
        }
        arap::refine_where(&topo, &init, &free, iters)
    };
    if valid(&topo, &uv) {
        return Some(normalized(ChartUv { topo, uv, method: Method::Lscm }));
    }
    if faces.len() <= reflatten {
        return flatten_faces(mesh, adj, &faces, mode);
    }
    None
}
