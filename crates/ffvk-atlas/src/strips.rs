//! Long-chart splitting: a chart whose long side would span most of the
//! atlas (a box's walls unfolded into one strip, a thin torus's tube) sets
//! the layout's size by itself and leaves the rest of the square empty.
//! Such a chart is cut across its long axis into pieces no longer than half
//! the expected atlas side, keeping its flattening (a piece of an injective
//! map is injective, so nothing is re-solved and stretch is unchanged).

use crate::hull::{convex_hull, min_rect};
use crate::mesh::Mesh;
use crate::param::{flatten_faces, normalized, ChartUv, Mode};
use crate::topo::ChartTopo;
use crate::vec3::dot;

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

/// Charts up to which [`split_few`] looks for a finer granularity.
pub const FEW_CHARTS: usize = 8;
/// Levels of halving [`split_few`] looks ahead.
const FEW_LEVELS: usize = 3;
/// Charts that already cover this fraction of the square (a height field's
/// one square chart) are left alone: cutting gains little there, and the
/// probes would rasterize every triangle many times.
pub const FEW_DENSE: f64 = 0.75;

/// A few charts of similar size (a capped cylinder's three side squares and
/// two caps, a ring cut into two crescents) cannot tile a square however
/// they are ordered or turned: the layout leaves a column or a band empty.
/// Cutting them finer can: this tries, for up to [`FEW_LEVELS`] levels,
/// halving the largest chart and halving every chart of at least half its
/// area (across the long axis, keeping UVs), follows the candidate that
/// covers more (`cover`, a packing probe) even when it is not yet better,
/// since a ring needs two levels before its pieces pack, and returns the
/// set that covers most, the uncut one unless a cut set covers more than
/// `min_gain` times as much (cuts cost seams).  Charts that already cover
/// `dense` are returned as they are.
pub fn split_few(
    mesh: &Mesh,
    adj: &[[Option<u32>; 3]],
    charts: Vec<ChartUv>,
    min_gain: f64,
    dense: f64,
    cover: impl Fn(&[ChartUv]) -> f64,
) -> Vec<ChartUv> {
    let trace = std::env::var_os("FFVK_ATLAS_TRACE").is_some();
    let mut best_cover = cover(&charts);
    if best_cover >= dense {
        return charts;
    }
    let mut best: Option<Vec<ChartUv>> = None;
    let mut cur = charts.clone();
    let mut scratch = Vec::new();
    for level in 0..FEW_LEVELS {
        let areas: Vec<f64> = cur.iter().map(chart_area).collect();
        let top = areas.iter().copied().fold(0.0, f64::max);
        let halve = |pick: &dyn Fn(usize) -> bool, scratch: &mut Vec<u32>| {
            let mut out = Vec::with_capacity(2 * cur.len());
            let mut cut_any = false;
            for (i, c) in cur.iter().enumerate() {
                if pick(i) && c.topo.faces.len() >= 4 {
                    let parts = cut(mesh, adj, c, extent(&c.uv).2, 2, scratch);
                    if parts.len() >= 2 {
                        out.extend(parts);
                        cut_any = true;
                        continue;
                    }
                }
                out.push(c.clone());
            }
            cut_any.then_some(out)
        };
        let largest = areas.iter().position(|&a| a == top);
        let one = halve(&|i| Some(i) == largest, &mut scratch);
        let all =
            halve(&|i| areas[i] >= 0.5 * top, &mut scratch).filter(|a| one.as_ref().is_none_or(|o| o.len() != a.len()));
        let Some((c, set)) =
            [one, all].into_iter().flatten().map(|s| (cover(&s), s)).max_by(|a, b| a.0.total_cmp(&b.0))
        else {
            break;
        };
        if trace {
            eprintln!("  split few, level {level}: {} charts cover {c:.4e} (best {best_cover:.4e})", set.len());
        }
        if c > min_gain * best_cover {
            best_cover = c;
            best = Some(set.clone());
        }
        cur = set;
    }
    best.unwrap_or(charts)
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
/// its UVs from `c`.  Each cut sits where the chart is narrowest (shortest
/// seam, in 3D) within [`CUT_WINDOW`] of a slab's length from its even
/// position: a crescent or a cap is cut at its waist, not across its widest
/// part.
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
    let cuts = cut_positions(mesh, adj, c, &key, lo, step, k);
    let slab: Vec<usize> = key.iter().map(|&x| cuts.iter().filter(|&&t| x >= t).count()).collect();
    let all: Vec<usize> = (0..c.topo.faces.len()).collect();
    let parts = components(mesh, adj, c, &all, |i| slab[i], scratch);
    if parts.len() < 2 {
        return Vec::new();
    }
    parts
}

/// A cut may move this fraction of a slab's length from its even position.
const CUT_WINDOW: f64 = 0.2;
/// ... and does only when its seam is this much shorter than there.
const CUT_GAIN: f64 = 0.9;

/// Thresholds (faces with key ≥ t go above cut t) for `k` slabs of length
/// `step` from `lo`: each at the shortest cut within the window around
/// lo + i·step.  A face pair sharing an edge is cut by t when their keys lie
/// on either side (min < t ≤ max), so the cut length is a sum of intervals,
/// swept once over the sorted keys.
fn cut_positions(
    mesh: &Mesh,
    adj: &[[Option<u32>; 3]],
    c: &ChartUv,
    key: &[f64],
    lo: f64,
    step: f64,
    k: usize,
) -> Vec<f64> {
    let even: Vec<f64> = (1..k).map(|i| lo + i as f64 * step).collect();
    let local: std::collections::HashMap<u32, usize> = c.topo.faces.iter().enumerate().map(|(i, &f)| (f, i)).collect();
    // (key where the pair starts being cut, where it stops, length).
    let mut open: Vec<(f64, f64)> = Vec::new();
    let mut close: Vec<(f64, f64)> = Vec::new();
    for (i, &f) in c.topo.faces.iter().enumerate() {
        for (e, nb) in adj[f as usize].iter().enumerate() {
            if let Some(&j) = nb.and_then(|n| local.get(&n)) {
                if j > i && key[i] != key[j] {
                    let len = mesh.edge_len(f as usize, e);
                    open.push((key[i].min(key[j]), len));
                    close.push((key[i].max(key[j]), len));
                }
            }
        }
    }
    open.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
    close.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
    // Candidate thresholds: the face keys (a threshold between two keys cuts
    // as the next key does), and the even positions.
    let mut cand: Vec<f64> = key.to_vec();
    cand.extend(&even);
    cand.sort_unstable_by(f64::total_cmp);
    cand.dedup();
    // Cut length at each candidate t: Σ over pairs with min < t ≤ max.
    let (mut io, mut ic, mut len) = (0, 0, 0.0);
    let mut at: Vec<(f64, f64)> = Vec::with_capacity(cand.len());
    for &t in &cand {
        while io < open.len() && open[io].0 < t {
            len += open[io].1;
            io += 1;
        }
        while ic < close.len() && close[ic].0 < t {
            len -= close[ic].1;
            ic += 1;
        }
        at.push((t, len));
    }
    even.iter()
        .map(|&e| {
            let here = at.iter().find(|p| p.0 == e).map_or(f64::INFINITY, |p| p.1);
            let w = CUT_WINDOW * step;
            at.iter()
                .filter(|p| (p.0 - e).abs() <= w)
                .min_by(|a, b| a.1.total_cmp(&b.1).then((a.0 - e).abs().total_cmp(&(b.0 - e).abs())))
                .filter(|p| p.1 < CUT_GAIN * here)
                .map_or(e, |p| p.0)
        })
        .collect()
}

/// The faces `subset` (indices into `c`'s faces) of chart `c`, as charts:
/// one per edge-connected part with equal `class`, each keeping its UVs
/// from `c`.
fn components(
    mesh: &Mesh,
    adj: &[[Option<u32>; 3]],
    c: &ChartUv,
    subset: &[usize],
    class: impl Fn(usize) -> usize,
    scratch: &mut Vec<u32>,
) -> Vec<ChartUv> {
    let local: std::collections::HashMap<u32, usize> = subset.iter().map(|&i| (c.topo.faces[i], i)).collect();
    let mut seen = vec![false; c.topo.faces.len()];
    let mut groups: Vec<Vec<usize>> = Vec::new();
    for &s in subset {
        if seen[s] {
            continue;
        }
        seen[s] = true;
        let mut stack = vec![s];
        let mut g = Vec::new();
        while let Some(i) = stack.pop() {
            g.push(i);
            for n in adj[c.topo.faces[i] as usize].iter().flatten() {
                if let Some(&j) = local.get(n) {
                    if !seen[j] && class(j) == class(i) {
                        seen[j] = true;
                        stack.push(j);
                    }
                }
            }
        }
        groups.push(g);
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

/// A face whose largest stretch (Sander's Γ, texture → surface, in the
/// chart's area-normalised UVs) exceeds this is taken out of its chart ...
const SLIVER_LINF: f64 = 1.8;

/// Sliver relief: a thin triangle inside a large chart can be squeezed
/// by the flattening (Γ of 9 where the rest of the chart is near 1) and
/// sets the atlas's L∞ stretch alone.  Such faces leave their chart and
/// become charts of their own (one triangle is flattened isometrically);
/// the rest keeps its UVs, split into its edge-connected parts.
pub fn split_slivers(mesh: &Mesh, adj: &[[Option<u32>; 3]], charts: Vec<ChartUv>, mode: Mode) -> Vec<ChartUv> {
    let mut out = Vec::with_capacity(charts.len());
    let mut scratch = Vec::new();
    for c in charts {
        let bad: Vec<bool> = (0..c.topo.faces.len()).map(|i| face_linf(&c, i) > SLIVER_LINF).collect();
        let nbad = bad.iter().filter(|&&b| b).count();
        if nbad == 0 || nbad == bad.len() {
            out.push(c);
            continue;
        }
        let keep: Vec<usize> = (0..bad.len()).filter(|&i| !bad[i]).collect();
        out.extend(components(mesh, adj, &c, &keep, |_| 0, &mut scratch));
        for i in (0..bad.len()).filter(|&i| bad[i]) {
            if let Some(one) = flatten_faces(mesh, adj, &[c.topo.faces[i]], mode) {
                out.push(one);
            }
        }
    }
    out
}

/// Γ of face `i` of chart `c` (1 for an isometric map of the face).
fn face_linf(c: &ChartUv, i: usize) -> f64 {
    let t = c.topo.corners[i];
    let q = t.map(|v| c.topo.pos[v as usize]);
    let [[s1, t1], [s2, t2], [s3, t3]] = t.map(|v| c.uv[v as usize]);
    let a = crate::vec3::area2([s1, t1], [s2, t2], [s3, t3]);
    if a <= 0.0 {
        return f64::INFINITY;
    }
    let comb = |c1: f64, c2: f64, c3: f64| [0, 1, 2].map(|d| (q[0][d] * c1 + q[1][d] * c2 + q[2][d] * c3) / (2.0 * a));
    let ss = comb(t2 - t3, t3 - t1, t1 - t2);
    let st = comb(s3 - s2, s1 - s3, s2 - s1);
    let (ea, eb, ec) = (dot(ss, ss), dot(ss, st), dot(st, st));
    (0.5 * (ea + ec + ((ea - ec).powi(2) + 4.0 * eb * eb).sqrt())).sqrt()
}
