//! Validated triangle mesh with per-face geometry and edge topology.
//!
//! Topology is built on vertices welded by exact position (so meshes whose
//! files duplicate vertices for normals/UVs are still connected), while the
//! original vertex indices are kept untouched for output.

use crate::error::{AtlasError, Result};
use crate::io::RawMesh;
use crate::vec3::*;

/// Degenerate-triangle rule, relative to the longest edge: a triangle whose
/// height is below this fraction of its longest edge is a sliver.
pub const SLIVER_RATIO: f64 = 1e-7;
/// Degenerate-triangle rule, relative to the bounding box diagonal squared.
pub const TINY_AREA: f64 = 1e-14;

/// A triangle mesh ready for charting.
#[derive(Debug, Clone)]
pub struct Mesh {
    /// Positions exactly as read.
    pub positions: Vec<[f64; 3]>,
    /// Triangles (original vertex indices).
    pub triangles: Vec<[u32; 3]>,
    /// Canonical (welded) vertex id per original vertex.
    pub weld: Vec<u32>,
    /// Unit face normals (zero for degenerate faces).
    pub normals: Vec<[f64; 3]>,
    /// Face areas.
    pub areas: Vec<f64>,
    /// Degenerate faces (zero-area, slivers, repeated vertices): not charted.
    pub degenerate: Vec<bool>,
    /// Neighbour across edge `k` (from corner k to k+1) when that edge is
    /// manifold, consistently oriented and joins two non-degenerate faces.
    pub adj: Vec<[Option<u32>; 3]>,
    /// Statistics about the input, for the report.
    pub stats: MeshStats,
}

/// Counts describing input quality.
#[derive(Debug, Clone, Default, serde::Serialize)]
pub struct MeshStats {
    /// Vertices in the file.
    pub vertices: usize,
    /// Triangles after triangulation.
    pub triangles: usize,
    /// Triangles classified degenerate.
    pub degenerate_triangles: usize,
    /// Edges with more than two incident faces (treated as seams).
    pub nonmanifold_edges: usize,
    /// Edges whose two faces disagree on orientation (treated as seams).
    pub inconsistent_edges: usize,
    /// Boundary edges (one incident face).
    pub boundary_edges: usize,
}

/// Largest coordinate magnitude accepted. Stretch and area terms multiply
/// up to four coordinates, and f64 overflows past 1.8e308: 1e30 keeps every
/// term finite with room to spare, and is far beyond any real mesh (f32
/// meshes in metres stay below 1e20).
pub const MAX_COORDINATE: f64 = 1e30;

/// Rejects non-finite or out-of-range coordinates (with the vertex index).
pub fn check_coordinates(positions: &[[f64; 3]]) -> Result<()> {
    for (i, p) in positions.iter().enumerate() {
        for &c in p {
            if !c.is_finite() {
                return Err(AtlasError::NonFinite(i));
            }
            if c.abs() > MAX_COORDINATE {
                return Err(AtlasError::CoordinateOutOfRange { vertex: i, value: c, limit: MAX_COORDINATE });
            }
        }
    }
    Ok(())
}

impl Mesh {
    /// Validates `raw` and builds topology.
    pub fn new(raw: &RawMesh) -> Result<Mesh> {
        let positions = raw.positions.clone();
        let triangles = raw.triangles.clone();
        if triangles.is_empty() {
            return Err(AtlasError::NoTriangles("no faces".into()));
        }
        let nv = positions.len();
        for (f, t) in triangles.iter().enumerate() {
            if let Some(&v) = t.iter().find(|&&v| v as usize >= nv) {
                return Err(AtlasError::IndexOutOfRange { face: f, index: v as i64, count: nv });
            }
        }
        check_coordinates(&positions)?;
        let weld = weld(&positions);
        let (lo, hi) = bbox(&positions);
        let diag2 = dot(sub(hi, lo), sub(hi, lo));
        let mut normals = Vec::with_capacity(triangles.len());
        let mut areas = Vec::with_capacity(triangles.len());
        let mut degenerate = Vec::with_capacity(triangles.len());
        for t in &triangles {
            let [a, b, c] = t.map(|v| positions[v as usize]);
            let n = cross(sub(b, a), sub(c, a));
            let len = norm(n);
            let longest = [sub(b, a), sub(c, b), sub(a, c)].iter().map(|e| dot(*e, *e)).fold(0.0, f64::max);
            let w = t.map(|v| weld[v as usize]);
            let deg = w[0] == w[1]
                || w[1] == w[2]
                || w[0] == w[2]
                || len <= SLIVER_RATIO * longest
                || 0.5 * len <= TINY_AREA * diag2
                || !len.is_finite();
            degenerate.push(deg);
            areas.push(if deg { 0.0 } else { 0.5 * len });
            normals.push(if deg { [0.0; 3] } else { scale(n, 1.0 / len) });
        }
        if degenerate.iter().all(|&d| d) {
            return Err(AtlasError::NoTriangles("all triangles are degenerate".into()));
        }
        let (adj, mut stats) = topology(&triangles, &weld, &degenerate);
        stats.vertices = nv;
        stats.triangles = triangles.len();
        stats.degenerate_triangles = degenerate.iter().filter(|&&d| d).count();
        Ok(Mesh { positions, triangles, weld, normals, areas, degenerate, adj, stats })
    }

    /// Position of corner `k` of face `f`.
    pub fn corner(&self, f: usize, k: usize) -> [f64; 3] {
        self.positions[self.triangles[f][k] as usize]
    }

    /// Length of edge `k` (corner k to k+1) of face `f`.
    pub fn edge_len(&self, f: usize, k: usize) -> f64 {
        norm(sub(self.corner(f, (k + 1) % 3), self.corner(f, k)))
    }

    /// Welded vertex of corner `k` of face `f`.
    pub fn wv(&self, f: usize, k: usize) -> u32 {
        self.weld[self.triangles[f][k] as usize]
    }
}

/// Bounding box of a point set.
pub fn bbox(p: &[[f64; 3]]) -> ([f64; 3], [f64; 3]) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for q in p {
        for k in 0..3 {
            lo[k] = lo[k].min(q[k]);
            hi[k] = hi[k].max(q[k]);
        }
    }
    if p.is_empty() {
        return ([0.0; 3], [0.0; 3]);
    }
    (lo, hi)
}

/// Canonical id per vertex: the first vertex with bit-identical position.
/// Sorting (not hashing) keeps this deterministic and allocation-light.
pub fn weld(positions: &[[f64; 3]]) -> Vec<u32> {
    let key = |p: &[f64; 3]| p.map(|c| if c == 0.0 { 0u64 } else { c.to_bits() });
    let mut order: Vec<u32> = (0..positions.len() as u32).collect();
    order.sort_by_key(|&i| (key(&positions[i as usize]), i));
    let mut weld = vec![0u32; positions.len()];
    let mut i = 0;
    while i < order.len() {
        let k = key(&positions[order[i] as usize]);
        let first = order[i];
        while i < order.len() && key(&positions[order[i] as usize]) == k {
            weld[order[i] as usize] = first;
            i += 1;
        }
    }
    weld
}

/// Builds face adjacency over chartable edges and counts edge classes.
fn topology(tris: &[[u32; 3]], weld: &[u32], deg: &[bool]) -> (Vec<[Option<u32>; 3]>, MeshStats) {
    // (lo, hi, face, corner, forward?) sorted groups half-edges of one edge.
    let mut he: Vec<(u32, u32, u32, u8, bool)> = Vec::with_capacity(tris.len() * 3);
    for (f, t) in tris.iter().enumerate() {
        for k in 0..3 {
            let a = weld[t[k] as usize];
            let b = weld[t[(k + 1) % 3] as usize];
            if a != b {
                he.push((a.min(b), a.max(b), f as u32, k as u8, a < b));
            }
        }
    }
    he.sort_unstable();
    let mut adj = vec![[None; 3]; tris.len()];
    let mut st = MeshStats::default();
    let mut i = 0;
    while i < he.len() {
        let mut j = i;
        while j < he.len() && he[j].0 == he[i].0 && he[j].1 == he[i].1 {
            j += 1;
        }
        match j - i {
            1 => st.boundary_edges += 1,
            2 => {
                let (x, y) = (he[i], he[i + 1]);
                if x.4 == y.4 {
                    st.inconsistent_edges += 1;
                } else if !deg[x.2 as usize] && !deg[y.2 as usize] && x.2 != y.2 {
                    adj[x.2 as usize][x.3 as usize] = Some(y.2);
                    adj[y.2 as usize][y.3 as usize] = Some(x.2);
                }
            }
            _ => st.nonmanifold_edges += 1,
        }
        i = j;
    }
    (adj, st)
}
