//! Charting: greedy region growing on normal cones (xatlas / D-Charts
//! style) followed by merging of small charts, plus a two-seed splitter used
//! when a chart cannot be flattened without flips or overlaps.

use crate::mesh::Mesh;
use crate::vec3::*;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// Tuning knobs of the charter.
#[derive(Debug, Clone, Copy)]
pub struct ChartOptions {
    /// Hard limit: angle between a face normal and the chart normal.
    pub max_angle_deg: f64,
    /// Growth stops once the cheapest candidate costs more than this.
    pub max_cost: f64,
    /// Weight of normal deviation (1 - cos).
    pub w_normal: f64,
    /// Weight of boundary-length change (compactness, short seams).
    pub w_perimeter: f64,
    /// Weight of crossing a crease (dihedral 1 - cos of the crossed edge).
    pub w_crease: f64,
    /// Charts below this fraction of the mean chart area try to merge.
    pub merge_area_fraction: f64,
    /// Quality-driven merging ([`crate::merge`]): no merged chart may have
    /// an L2 stretch above this.
    pub merge_max_l2: f64,
    /// Quality-driven merging: largest rise of the global L2 stretch
    /// accepted per unit fall of the seam fraction.
    pub merge_l2_per_seam: f64,
    /// Quality-driven merging: a merged chart larger than `merge_max_area`
    /// must fill at least this fraction of its UV convex hull (packs well).
    pub merge_min_fill: f64,
    /// Quality-driven merging: fraction of the total area above which a
    /// merged chart must meet `merge_min_fill`.
    pub merge_max_area: f64,
    /// Quality-driven merging: the merged chart's convex hull may exceed the
    /// sum of the two hulls by at most this fraction.
    pub merge_hull_slack: f64,
    /// Quality-driven merging: no merged chart may cover more than this
    /// fraction of the total area (a few huge charts pack poorly).
    pub merge_max_chart_area: f64,
    /// Quality-driven merging: vertex rings around the seam that ARAP
    /// relaxes after gluing two charts.
    pub merge_rings: usize,
    /// Quality-driven merging: ARAP iterations after gluing.
    pub merge_arap_iters: usize,
    /// Quality-driven merging: unions up to this many faces whose glue is
    /// invalid are flattened from scratch.
    pub merge_reflatten: usize,
}

impl ChartOptions {
    /// Checks every real-valued option is finite and in its range (a NaN
    /// would silently disable the comparisons that use it).
    pub fn validate(&self) -> crate::Result<()> {
        let fields: [(&str, f64, f64, f64); 12] = [
            ("max chart angle", self.max_angle_deg, 0.0, 180.0),
            ("max cost", self.max_cost, 0.0, f64::MAX),
            ("normal weight", self.w_normal, 0.0, f64::MAX),
            ("perimeter weight", self.w_perimeter, 0.0, f64::MAX),
            ("crease weight", self.w_crease, 0.0, f64::MAX),
            ("merge area fraction", self.merge_area_fraction, 0.0, 1.0),
            ("merge max L2", self.merge_max_l2, 1.0, f64::MAX),
            ("merge L2 per seam", self.merge_l2_per_seam, 0.0, f64::MAX),
            ("merge min fill", self.merge_min_fill, 0.0, 1.0),
            ("merge max area", self.merge_max_area, 0.0, 1.0),
            ("merge hull slack", self.merge_hull_slack, 0.0, f64::MAX),
            ("merge max chart area", self.merge_max_chart_area, 0.0, 1.0),
        ];
        for (name, v, lo, hi) in fields {
            crate::check_real(name, v, lo, hi)?;
        }
        if self.max_angle_deg == 0.0 {
            return Err(crate::AtlasError::InvalidOption("max chart angle must be above 0".into()));
        }
        Ok(())
    }
}

impl Default for ChartOptions {
    fn default() -> Self {
        ChartOptions {
            max_angle_deg: 60.0,
            max_cost: 2.0,
            w_normal: 4.0,
            w_perimeter: 0.5,
            w_crease: 2.0,
            merge_area_fraction: 0.5,
            merge_max_l2: 1.02,
            merge_l2_per_seam: 0.25,
            merge_min_fill: 0.7,
            merge_max_area: 0.03,
            merge_hull_slack: 0.05,
            merge_max_chart_area: 0.36,
            merge_rings: 2,
            merge_arap_iters: 4,
            merge_reflatten: 16,
        }
    }
}

#[derive(PartialEq)]
struct Cand(f64, u32);
impl Eq for Cand {}
impl PartialOrd for Cand {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Cand {
    // Min-heap on cost, ties broken by face id for determinism.
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.total_cmp(&self.0).then(o.1.cmp(&self.1))
    }
}

struct Grow {
    normal_sum: [f64; 3],
    area: f64,
    perimeter: f64,
}

/// Partitions the non-degenerate faces into charts (face lists).
pub fn build_charts(mesh: &Mesh, opt: &ChartOptions) -> Vec<Vec<u32>> {
    let nf = mesh.triangles.len();
    let cos_max = opt.max_angle_deg.to_radians().cos();
    let mut owner = vec![u32::MAX; nf];
    let mut charts: Vec<Vec<u32>> = Vec::new();
    // Seeds: largest faces first, so charts start in well-shaped regions.
    let mut seeds: Vec<u32> = (0..nf as u32).filter(|&f| !mesh.degenerate[f as usize]).collect();
    seeds.sort_by(|&a, &b| mesh.areas[b as usize].total_cmp(&mesh.areas[a as usize]).then(a.cmp(&b)));
    for &seed in &seeds {
        if owner[seed as usize] != u32::MAX {
            continue;
        }
        let id = charts.len() as u32;
        let mut faces = vec![seed];
        owner[seed as usize] = id;
        let mut g = Grow {
            normal_sum: scale(mesh.normals[seed as usize], mesh.areas[seed as usize]),
            area: mesh.areas[seed as usize],
            perimeter: (0..3).map(|k| mesh.edge_len(seed as usize, k)).sum(),
        };
        let mut heap = BinaryHeap::new();
        push_neighbours(mesh, &owner, seed, &g, opt, &mut heap);
        while let Some(Cand(c, f)) = heap.pop() {
            if owner[f as usize] != u32::MAX {
                continue;
            }
            let Some(now) = cost(mesh, &owner, id, f, &g, opt) else {
                continue;
            };
            if now > c + 1e-12 {
                heap.push(Cand(now, f)); // stale entry: chart normal moved
                continue;
            }
            let n = normalize(g.normal_sum);
            if now > opt.max_cost || dot(n, mesh.normals[f as usize]) < cos_max {
                continue;
            }
            let dp = perimeter_delta(mesh, &owner, id, f);
            owner[f as usize] = id;
            faces.push(f);
            g.normal_sum = add(g.normal_sum, scale(mesh.normals[f as usize], mesh.areas[f as usize]));
            g.area += mesh.areas[f as usize];
            g.perimeter += dp;
            push_neighbours(mesh, &owner, f, &g, opt, &mut heap);
        }
        charts.push(faces);
    }
    merge_small(mesh, &mut owner, &mut charts, opt);
    smooth_boundaries(mesh, &mut owner, &mut charts);
    charts.retain(|c| !c.is_empty());
    for c in &mut charts {
        c.sort_unstable();
    }
    charts.sort();
    charts
}

fn push_neighbours(mesh: &Mesh, owner: &[u32], f: u32, g: &Grow, opt: &ChartOptions, heap: &mut BinaryHeap<Cand>) {
    let id = owner[f as usize];
    for n in mesh.adj[f as usize].iter().flatten() {
        if owner[*n as usize] == u32::MAX {
            if let Some(c) = cost(mesh, owner, id, *n, g, opt) {
                heap.push(Cand(c, *n));
            }
        }
    }
}

/// Change in chart perimeter if `f` joins chart `id`.
fn perimeter_delta(mesh: &Mesh, owner: &[u32], id: u32, f: u32) -> f64 {
    (0..3)
        .map(|k| {
            let l = mesh.edge_len(f as usize, k);
            match mesh.adj[f as usize][k] {
                Some(n) if owner[n as usize] == id => -l,
                _ => l,
            }
        })
        .sum()
}

fn cost(mesh: &Mesh, owner: &[u32], id: u32, f: u32, g: &Grow, opt: &ChartOptions) -> Option<f64> {
    let nf = mesh.normals[f as usize];
    let n = normalize(g.normal_sum);
    let dev = 1.0 - dot(n, nf);
    // Crease: worst dihedral among the edges through which f touches the chart.
    let mut crease: f64 = 0.0;
    let mut touches = false;
    for nb in mesh.adj[f as usize].iter().flatten() {
        if owner[*nb as usize] == id {
            touches = true;
            crease = crease.max(1.0 - dot(nf, mesh.normals[*nb as usize]));
        }
    }
    if !touches {
        return None;
    }
    let dp = perimeter_delta(mesh, owner, id, f);
    // Normalised by the perimeter of a disc of the same area: scale free.
    let r = (g.area / std::f64::consts::PI).sqrt().max(1e-300);
    let shape = dp / (2.0 * std::f64::consts::PI * r);
    Some(opt.w_normal * dev + opt.w_perimeter * shape + opt.w_crease * crease)
}

/// Merges charts smaller than a fraction of the mean into the neighbour
/// sharing the longest boundary, when the merged normal cone stays legal.
fn merge_small(mesh: &Mesh, owner: &mut [u32], charts: &mut [Vec<u32>], opt: &ChartOptions) {
    let cos_max = opt.max_angle_deg.to_radians().cos();
    let total: f64 = mesh.areas.iter().sum();
    let mean = total / charts.len().max(1) as f64;
    let area = |c: &Vec<u32>| c.iter().map(|&f| mesh.areas[f as usize]).sum::<f64>();
    let mut order: Vec<usize> = (0..charts.len()).collect();
    order.sort_by(|&a, &b| area(&charts[a]).total_cmp(&area(&charts[b])).then(a.cmp(&b)));
    for &c in &order {
        if charts[c].is_empty() || area(&charts[c]) >= opt.merge_area_fraction * mean {
            continue;
        }
        // Shared boundary length per neighbour chart (sorted map: deterministic).
        let mut shared = std::collections::BTreeMap::<u32, f64>::new();
        for &f in &charts[c] {
            for k in 0..3 {
                if let Some(n) = mesh.adj[f as usize][k] {
                    let o = owner[n as usize];
                    if o != c as u32 {
                        *shared.entry(o).or_default() += mesh.edge_len(f as usize, k);
                    }
                }
            }
        }
        let mut best: Option<(f64, u32)> = None;
        for (&o, &len) in &shared {
            let merged: Vec<u32> = charts[c].iter().chain(charts[o as usize].iter()).copied().collect();
            let ns =
                merged.iter().fold([0.0; 3], |s, &f| add(s, scale(mesh.normals[f as usize], mesh.areas[f as usize])));
            let n = normalize(ns);
            if merged.iter().all(|&f| dot(n, mesh.normals[f as usize]) >= cos_max) && best.is_none_or(|(l, _)| len > l)
            {
                best = Some((len, o));
            }
        }
        if let Some((_, o)) = best {
            let moved = std::mem::take(&mut charts[c]);
            for &f in &moved {
                owner[f as usize] = o;
            }
            charts[o as usize].extend(moved);
        }
    }
}

/// Boundary straightening: a face that shares two edges with one other
/// chart and one with its own is a notch in the seam; moving it across
/// shortens the seam by the difference.  Only done when the face bends no
/// more towards its new chart than towards its own, so creases stay seams.
fn smooth_boundaries(mesh: &Mesh, owner: &mut [u32], charts: &mut [Vec<u32>]) {
    let mut moved = false;
    for _pass in 0..SMOOTH_PASSES {
        for f in 0..owner.len() {
            let c = owner[f];
            if c == u32::MAX {
                continue;
            }
            let nb: Vec<(u32, f64, f64)> = (0..3)
                .filter_map(|k| {
                    mesh.adj[f][k].map(|g| {
                        (owner[g as usize], mesh.edge_len(f, k), 1.0 - dot(mesh.normals[f], mesh.normals[g as usize]))
                    })
                })
                .collect();
            let own: Vec<&(u32, f64, f64)> = nb.iter().filter(|e| e.0 == c).collect();
            if own.len() != 1 || nb.len() != 3 {
                continue;
            }
            let others: Vec<&(u32, f64, f64)> = nb.iter().filter(|e| e.0 != c).collect();
            let d = others[0].0;
            if others[1].0 != d || d == u32::MAX {
                continue;
            }
            let gain = others[0].1 + others[1].1 - own[0].1;
            let bend = others[0].2.max(others[1].2);
            if gain > 1e-9 * own[0].1 && bend <= own[0].2 + SMOOTH_BEND_SLACK && bend <= SMOOTH_MAX_BEND {
                owner[f] = d;
                moved = true;
            }
        }
    }
    if moved {
        charts.iter_mut().for_each(|c| c.clear());
        for (f, &o) in owner.iter().enumerate() {
            if o != u32::MAX {
                charts[o as usize].push(f as u32);
            }
        }
    }
}

/// Boundary straightening sweeps.
const SMOOTH_PASSES: usize = 2;
/// A moved face may bend (1 - cos of the dihedral) this much more towards
/// its new chart than towards its old one ...
const SMOOTH_BEND_SLACK: f64 = 0.01;
/// ... and at most this much (about 14°), so creases stay seams.
const SMOOTH_MAX_BEND: f64 = 0.03;

/// Splits a chart into two edge-connected parts grown from two far-apart
/// seeds (Dijkstra over face centroids).  Returns None for one face.
pub fn split(mesh: &Mesh, adj: &[[Option<u32>; 3]], faces: &[u32]) -> Option<(Vec<u32>, Vec<u32>)> {
    if faces.len() < 2 {
        return None;
    }
    let local: std::collections::HashMap<u32, usize> = faces.iter().enumerate().map(|(i, &f)| (f, i)).collect();
    let cen: Vec<[f64; 3]> = faces
        .iter()
        .map(|&f| {
            scale(
                add(add(mesh.corner(f as usize, 0), mesh.corner(f as usize, 1)), mesh.corner(f as usize, 2)),
                1.0 / 3.0,
            )
        })
        .collect();
    let mid = scale(cen.iter().fold([0.0; 3], |s, c| add(s, *c)), 1.0 / cen.len() as f64);
    let far = |from: [f64; 3]| {
        (0..cen.len())
            .max_by(|&a, &b| norm(sub(cen[a], from)).total_cmp(&norm(sub(cen[b], from))).then(b.cmp(&a)))
            .unwrap_or(0)
    };
    let a = far(mid);
    let mut b = far(cen[a]);
    if b == a {
        b = (a + 1) % faces.len();
    }
    let mut dist = vec![f64::INFINITY; faces.len()];
    let mut label = vec![u8::MAX; faces.len()];
    let mut heap = BinaryHeap::new();
    for (s, l) in [(a, 0u8), (b, 1u8)] {
        dist[s] = 0.0;
        label[s] = l;
        heap.push(Cand(0.0, s as u32));
    }
    let mut done = vec![false; faces.len()];
    while let Some(Cand(d, i)) = heap.pop() {
        let i = i as usize;
        if done[i] {
            continue;
        }
        done[i] = true;
        for n in adj[faces[i] as usize].iter().flatten() {
            if let Some(&j) = local.get(n) {
                let nd = d + norm(sub(cen[i], cen[j]));
                if nd < dist[j] {
                    dist[j] = nd;
                    label[j] = label[i];
                    heap.push(Cand(nd, j as u32));
                }
            }
        }
    }
    // Faces unreachable from both seeds (chart not edge-connected) go to
    // part 1 so that nothing is lost; the caller re-splits if needed.
    let (mut p0, mut p1) = (Vec::new(), Vec::new());
    for (i, &f) in faces.iter().enumerate() {
        if label[i] == 0 {
            p0.push(f)
        } else {
            p1.push(f)
        }
    }
    Some((p0, p1))
}
