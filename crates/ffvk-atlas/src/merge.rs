//! Quality-driven chart merging: adjacent charts are merged, longest shared
//! boundary first, whenever the union is a disc that flattens validly (no
//! flips or overlaps), the stretch it adds is worth the seam it removes, and
//! it still packs well (its convex hull is not much more than the two).
//!
//! This trades seams for stretch directly, on the measured result, instead of
//! through the grower's normal cone: two faces of a box folded along an edge
//! unfold isometrically, so they can share a chart at no stretch at all.

use crate::arap::chart_l2;
use crate::charts::ChartOptions;
use crate::glue::{boundary_uv, chart_hull, glue, Rigid};
use crate::hull::{convex_hull, polygon_area};
use crate::mesh::Mesh;
use crate::param::{ChartUv, Mode};
use std::collections::{BTreeMap, BinaryHeap};

/// Candidate merge: shared boundary length, the two chart ids and their
/// versions when it was queued (stale entries are skipped).
#[derive(PartialEq)]
struct Pair(f64, u32, u32, u32, u32);
impl Eq for Pair {}
impl PartialOrd for Pair {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Pair {
    // Longest boundary first; ties by ids (smaller first) for determinism.
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&o.0).then(o.1.cmp(&self.1)).then(o.2.cmp(&self.2))
    }
}

/// What the merge phase keeps per chart.
struct Slot {
    chart: ChartUv,
    /// 3D area (= UV area: charts are normalised).
    area: f64,
    /// area × L2 stretch: the chart's share of the global L2.
    cost: f64,
    hull: Vec<[f64; 2]>,
    hull_area: f64,
}

impl Slot {
    fn new(mesh: &Mesh, chart: ChartUv) -> Slot {
        let area = chart.topo.faces.iter().map(|&f| mesh.areas[f as usize]).sum::<f64>();
        let cost = area * chart_l2(&chart.topo, &chart.uv);
        let hull = chart_hull(&chart);
        let hull_area = polygon_area(&hull);
        Slot { chart, area, cost, hull, hull_area }
    }
}

/// Merges charts greedily; returns the surviving charts in a canonical order.
pub fn merge_charts(
    mesh: &Mesh,
    adj: &[[Option<u32>; 3]],
    charts: Vec<ChartUv>,
    mode: Mode,
    opt: &ChartOptions,
) -> Vec<ChartUv> {
    let nf = mesh.triangles.len();
    let mut owner = vec![u32::MAX; nf];
    for (c, ch) in charts.iter().enumerate() {
        for &f in &ch.topo.faces {
            owner[f as usize] = c as u32;
        }
    }
    // Every edge once: interior edges are seen from both faces.
    let total_len: f64 = (0..nf)
        .filter(|&f| !mesh.degenerate[f])
        .flat_map(|f| (0..3).map(move |k| (f, k)))
        .map(|(f, k)| mesh.edge_len(f, k) * if adj[f][k].is_some() { 0.5 } else { 1.0 })
        .sum();
    let mut slot: Vec<Option<Slot>> = charts.into_iter().map(|c| Some(Slot::new(mesh, c))).collect();
    let total_area: f64 = slot.iter().flatten().map(|s| s.area).sum();
    if total_area <= 0.0 || total_len <= 0.0 {
        return slot.into_iter().flatten().map(|s| s.chart).collect();
    }
    let mut version = vec![0u32; slot.len()];
    let mut scratch = Vec::new();
    let mut heap = BinaryHeap::new();
    for c in 0..slot.len() as u32 {
        for (o, len) in neighbours(mesh, adj, &owner, &slot, c) {
            if o > c {
                heap.push(Pair(len, c, o, 0, 0));
            }
        }
    }
    while let Some(Pair(len, a, b, va, vb)) = heap.pop() {
        if version[a as usize] != va || version[b as usize] != vb {
            continue;
        }
        let (Some(sa), Some(sb)) = (&slot[a as usize], &slot[b as usize]) else {
            continue;
        };
        let area = sa.area + sb.area;
        if area > opt.merge_max_chart_area * total_area {
            continue;
        }
        let packs = |hull_area: f64| {
            (area <= opt.merge_max_area * total_area || area >= opt.merge_min_fill * hull_area)
                && sa.hull_area + sb.hull_area >= (1.0 - opt.merge_hull_slack) * hull_area
        };
        // Cheap tests first: the union must be a disc and, aligned rigidly,
        // must already pack acceptably.
        let Some(shared) = shared_path(mesh, adj, &owner, (&sa.chart, a), (&sb.chart, b)) else {
            continue;
        };
        let (Some(pa), Some(pb)) = (boundary_uv(&sa.chart, &shared), boundary_uv(&sb.chart, &shared)) else {
            continue;
        };
        let pairs: Vec<([f64; 2], [f64; 2])> = pa.into_iter().zip(pb).collect();
        let Some(rigid) = Rigid::fit(&pairs) else {
            continue;
        };
        let union: Vec<[f64; 2]> = sa.hull.iter().copied().chain(sb.hull.iter().map(|&p| rigid.apply(p))).collect();
        let union_hull = convex_hull(&union);
        if !packs(polygon_area(&union_hull)) {
            continue;
        }
        let Some(m) = glue(
            mesh,
            adj,
            (&sa.chart, &sb.chart),
            mode,
            (opt.merge_rings, opt.merge_arap_iters, opt.merge_reflatten),
            &mut scratch,
        ) else {
            continue;
        };
        let m = Slot::new(mesh, m);
        let d_l2 = (m.cost - sa.cost - sb.cost) / total_area;
        if m.cost > opt.merge_max_l2 * m.area || d_l2 > opt.merge_l2_per_seam * len / total_len || !packs(m.hull_area) {
            continue;
        }
        for &f in &m.chart.topo.faces {
            owner[f as usize] = a;
        }
        slot[a as usize] = Some(m);
        slot[b as usize] = None;
        version[a as usize] += 1;
        version[b as usize] += 1;
        for (o, len) in neighbours(mesh, adj, &owner, &slot, a) {
            let (x, y) = (a.min(o), a.max(o));
            heap.push(Pair(len, x, y, version[x as usize], version[y as usize]));
        }
    }
    let mut out: Vec<ChartUv> = slot.into_iter().flatten().map(|s| s.chart).collect();
    out.sort_by(|x, y| x.topo.faces.iter().min().cmp(&y.topo.faces.iter().min()));
    out
}

/// Welded vertices of the edges shared by two charts (sorted), when those
/// edges form one simple path.  Two discs glued along one path give a disc;
/// along two or more (or a loop) they give an annulus or worse, which is
/// rejected here without building the union's topology.
fn shared_path(
    mesh: &Mesh,
    adj: &[[Option<u32>; 3]],
    owner: &[u32],
    (a, ia): (&ChartUv, u32),
    (b, ib): (&ChartUv, u32),
) -> Option<Vec<u32>> {
    let (small, other) = if a.topo.faces.len() <= b.topo.faces.len() { (a, ib) } else { (b, ia) };
    let mut edges: Vec<(u32, u32)> = Vec::new();
    for &f in &small.topo.faces {
        for (k, nb) in adj[f as usize].iter().enumerate() {
            if nb.is_some_and(|g| owner[g as usize] == other) {
                edges.push((mesh.wv(f as usize, k), mesh.wv(f as usize, (k + 1) % 3)));
            }
        }
    }
    let mut ends: Vec<u32> = edges.iter().flat_map(|&(x, y)| [x, y]).collect();
    ends.sort_unstable();
    let deg = |v: u32| ends.partition_point(|&x| x <= v) - ends.partition_point(|&x| x < v);
    let mut verts = ends.clone();
    verts.dedup();
    if edges.is_empty() || verts.len() != edges.len() + 1 || verts.iter().any(|&v| deg(v) > 2) {
        return None;
    }
    // Degrees ≤ 2 and V = E + 1: paths plus cycles; walking from an end
    // must then use every edge.
    let start = *verts.iter().find(|&&v| deg(v) == 1)?;
    let (mut v, mut prev, mut walked) = (start, u32::MAX, 0);
    while let Some(&(x, y)) = edges.iter().find(|&&(x, y)| (x == v && y != prev) || (y == v && x != prev)) {
        (prev, v) = (v, if x == v { y } else { x });
        walked += 1;
        if walked > edges.len() {
            return None;
        }
    }
    (walked == edges.len()).then_some(verts)
}

/// Charts adjacent to chart `c` with the length of the shared boundary.
fn neighbours(
    mesh: &Mesh,
    adj: &[[Option<u32>; 3]],
    owner: &[u32],
    slot: &[Option<Slot>],
    c: u32,
) -> BTreeMap<u32, f64> {
    let mut shared = BTreeMap::new();
    let Some(s) = &slot[c as usize] else {
        return shared;
    };
    for &f in &s.chart.topo.faces {
        for (k, nb) in adj[f as usize].iter().enumerate() {
            if let Some(g) = *nb {
                let o = owner[g as usize];
                if o != c && o != u32::MAX {
                    *shared.entry(o).or_default() += mesh.edge_len(f as usize, k);
                }
            }
        }
    }
    shared
}
