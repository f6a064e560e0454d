//! Long-chart splitting: a chart whose long side would span most of the
//! atlas (a box's walls unfolded into one strip, a thin torus's tube) sets
//! the layout's size by itself and leaves the rest of the square empty.
//! Such a chart is cut across its long axis into pieces no longer than half
//! the expected atlas side, keeping its flattening (a piece of an injective
//! map is injective, so nothing is re-solved and stretch is unchanged).

use crate::hull::{convex_hull, min_rect};
use crate::mesh::Mesh;
use crate::param::{normalized, ChartUv};
use crate::topo::ChartTopo;

/// Utilization the atlas side is estimated at: side = √(area / this).
const EXPECTED_FILL: f64 = 0.7;
/// A chart longer than the estimated side cannot fit at the expected fill
/// and is split; one longer than this fraction of the side is split ...
const MAX_LONG: f64 = 0.75;
/// ... when it is at least this elongated (long / short side) ...
const MIN_ASPECT: f64 = 3.0;
/// ... into pieces no longer than this fraction of the side.
const PIECE: f64 = 0.5;
/// A chart filling less than this fraction of its bounding rectangle (a
/// crescent, a hook, a ring cut open) ...
const MIN_FILL: f64 = 0.45;
/// ... and longer than this fraction of the side is cut in two (and the
/// halves are looked at again).
const MAX_LONG_SPARSE: f64 = 0.3;
/// Cuts per original chart, at most (bounds the work on pathological charts).
const MAX_PIECES: usize = 64;

/// Long side, short side and direction (unit vector) of a chart's
/// minimum-area bounding rectangle.
pub fn extent(uv: &[[f64; 2]]) -> (f64, f64, [f64; 2]) {
    let hull = convex_hull(uv);
    let (angle, _) = min_rect(&hull);
    // min_rect's angle rotates the chart so that the rectangle is axis
    // aligned: x' = c·x − s·y.
    let (c, s) = (angle.cos(), angle.sin());
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in &hull {
        let q = [c * p[0] - s * p[1], s * p[0] + c * p[1]];
        for d in 0..2 {
            lo[d] = lo[d].min(q[d]);
            hi[d] = hi[d].max(q[d]);
        }
    }
    let (w, h) = (hi[0] - lo[0], hi[1] - lo[1]);
    // Direction of the rectangle's x' axis in chart coordinates.
    let ax = [c, -s];
    if w >= h {
        (w, h, ax)
    } else {
        (h, w, [-ax[1], ax[0]])
    }
}

/// Splits every chart that would dictate the layout's size (see the module
/// comment); `adj` is the adjacency the charts were built on.
pub fn split_long(mesh: &Mesh, adj: &[[Option<u32>; 3]], charts: Vec<ChartUv>) -> Vec<ChartUv> {
    let area: f64 = charts.iter().flat_map(|c| &c.topo.faces).map(|&f| mesh.areas[f as usize]).sum();
    let side = (area / EXPECTED_FILL).sqrt();
    let mut out = Vec::with_capacity(charts.len());
    let mut scratch = Vec::new();
    let trace = std::env::var_os("FFVK_ATLAS_TRACE").is_some();
    for c in charts {
        let mut work = vec![c];
        let mut made = 1;
        while let Some(c) = work.pop() {
            let (long, short, dir) = extent(&c.uv);
            let fill = chart_area(&c) / (long * short).max(1e-300);
            let pieces = if long > side || (long > MAX_LONG * side && long >= MIN_ASPECT * short) {
                (long / (PIECE * side)).ceil().max(2.0) as usize
            } else if fill < MIN_FILL && long > MAX_LONG_SPARSE * side {
                2
            } else {
                1
            };
            if trace && pieces > 1 {
                eprintln!(
                    "  split {} faces: long {:.3} side, aspect {:.1}, fill {:.2} → {pieces}",
                    c.topo.faces.len(),
                    long / side,
                    long / short,
                    fill
                );
            }
            if pieces == 1 || c.topo.faces.len() < 4 || made + pieces > MAX_PIECES {
                out.push(c);
                continue;
            }
            let parts = cut(mesh, adj, &c, dir, pieces, &mut scratch);
            if parts.len() < 2 {
                out.push(c);
                continue;
            }
            made += parts.len() - 1;
            work.extend(parts);
        }
    }
    out
}

/// UV area of a chart.
fn chart_area(c: &ChartUv) -> f64 {
    c.topo
        .corners
        .iter()
        .map(|t| crate::vec3::area2(c.uv[t[0] as usize], c.uv[t[1] as usize], c.uv[t[2] as usize]))
        .sum()
}

/// Cuts chart `c` into `k` slabs across direction `dir` (each face goes by
/// its lowest vertex, so the two triangles of a quad stay together and cuts
/// run along vertex columns), then into edge-connected pieces, each keeping
/// its UVs from `c`.
fn cut(
    mesh: &Mesh,
    adj: &[[Option<u32>; 3]],
    c: &ChartUv,
    dir: [f64; 2],
    k: usize,
    scratch: &mut Vec<u32>,
) -> Vec<ChartUv> {
    let proj = |v: u32| c.uv[v as usize][0] * dir[0] + c.uv[v as usize][1] * dir[1];
    let key: Vec<f64> =
        c.topo.corners.iter().map(|t| t.iter().map(|&v| proj(v)).fold(f64::INFINITY, f64::min)).collect();
    let lo = c.uv.iter().enumerate().map(|(v, _)| proj(v as u32)).fold(f64::INFINITY, f64::min);
    let hi = c.uv.iter().enumerate().map(|(v, _)| proj(v as u32)).fold(f64::NEG_INFINITY, f64::max);
    let step = (hi - lo) / k as f64;
    let slab: Vec<usize> = key.iter().map(|&x| (((x - lo) / step) as usize).min(k - 1)).collect();
    // Edge-connected components within each slab.
    let local: std::collections::HashMap<u32, usize> = c.topo.faces.iter().enumerate().map(|(i, &f)| (f, i)).collect();
    let mut comp = vec![usize::MAX; c.topo.faces.len()];
    let mut groups: Vec<Vec<usize>> = Vec::new();
    for s in 0..comp.len() {
        if comp[s] != usize::MAX {
            continue;
        }
        let id = groups.len();
        comp[s] = id;
        let mut stack = vec![s];
        let mut g = Vec::new();
        while let Some(i) = stack.pop() {
            g.push(i);
            for n in adj[c.topo.faces[i] as usize].iter().flatten() {
                if let Some(&j) = local.get(n) {
                    if comp[j] == usize::MAX && slab[j] == slab[i] {
                        comp[j] = id;
                        stack.push(j);
                    }
                }
            }
        }
        groups.push(g);
    }
    if groups.len() < 2 {
        return Vec::new();
    }
    groups
        .into_iter()
        .map(|g| {
            let faces: Vec<u32> = g.iter().map(|&i| c.topo.faces[i]).collect();
            let topo = ChartTopo::new_in(mesh, adj, &faces, scratch);
            let mut uv = vec![[0.0; 2]; topo.pos.len()];
            for (j, &i) in g.iter().enumerate() {
                for q in 0..3 {
                    uv[topo.corners[j][q] as usize] = c.uv[c.topo.corners[i][q] as usize];
                }
            }
            normalized(ChartUv { topo, uv, method: c.method })
        })
        .collect()
}
