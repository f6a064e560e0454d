//! Per-chart topology: chart-local vertices, boundary loops, disc test.
//!
//! Chart vertices are classes of face corners joined across the chart's
//! interior edges (union-find), so a vertex touched by two fans that are not
//! edge-connected inside the chart (a "bowtie") becomes two chart vertices,
//! and non-manifold / mis-oriented edges never glue faces together.

use crate::mesh::Mesh;

/// Topology of one chart.
#[derive(Debug, Clone)]
pub struct ChartTopo {
    /// Faces of the chart (mesh face ids).
    pub faces: Vec<u32>,
    /// Chart-local vertex of each corner, parallel to `faces`.
    pub corners: Vec<[u32; 3]>,
    /// 3D position of each chart vertex.
    pub pos: Vec<[f64; 3]>,
    /// Welded mesh vertex of each chart vertex.
    pub wv: Vec<u32>,
    /// Boundary loops as chart-vertex sequences (oriented like the faces).
    pub loops: Vec<Vec<u32>>,
    /// True when chart vertex lies on the boundary.
    pub on_boundary: Vec<bool>,
    /// Euler characteristic V - E + F.
    pub euler: i64,
}

impl ChartTopo {
    /// Builds the topology of `faces` using adjacency `adj` (normally
    /// `mesh.adj`; single-chart mode passes a cut version).
    pub fn new(mesh: &Mesh, adj: &[[Option<u32>; 3]], faces: &[u32]) -> ChartTopo {
        let mut scratch = Vec::new();
        Self::new_in(mesh, adj, faces, &mut scratch)
    }

    /// Like [`ChartTopo::new`], with a face → position map that the caller
    /// keeps between calls (all `u32::MAX` outside a call), so building many
    /// charts costs their size and not the mesh's.
    pub fn new_in(mesh: &Mesh, adj: &[[Option<u32>; 3]], faces: &[u32], scratch: &mut Vec<u32>) -> ChartTopo {
        if scratch.len() < mesh.triangles.len() {
            scratch.resize(mesh.triangles.len(), u32::MAX);
        }
        for (i, &f) in faces.iter().enumerate() {
            scratch[f as usize] = i as u32;
        }
        let t =
            Self::build(mesh, adj, faces, |g| Some(scratch[g as usize]).filter(|&i| i != u32::MAX).map(|i| i as usize));
        for &f in faces {
            scratch[f as usize] = u32::MAX;
        }
        t
    }

    fn build(
        mesh: &Mesh,
        adj: &[[Option<u32>; 3]],
        faces: &[u32],
        find_local: impl Fn(u32) -> Option<usize>,
    ) -> ChartTopo {
        let n = faces.len();
        let mut uf: Vec<u32> = (0..3 * n as u32).collect();
        let mut interior_edges = 0i64;
        let mut boundary_edges = 0i64;
        for (i, &f) in faces.iter().enumerate() {
            for (k, nb) in adj[f as usize].iter().enumerate() {
                let Some(j) = nb.and_then(&find_local) else {
                    boundary_edges += 1;
                    continue;
                };
                if j > i {
                    interior_edges += 1;
                }
                let g = faces[j] as usize;
                // Join corners of the same welded vertex on both sides.
                for kk in [k, (k + 1) % 3] {
                    let w = mesh.wv(f as usize, kk);
                    if let Some(m) = (0..3).find(|&m| mesh.wv(g, m) == w) {
                        union(&mut uf, (3 * i + kk) as u32, (3 * j + m) as u32);
                    }
                }
            }
        }
        let mut id = vec![u32::MAX; 3 * n];
        let mut pos = Vec::new();
        let mut wv = Vec::new();
        let mut corners = vec![[0u32; 3]; n];
        for c in 0..3 * n {
            let r = find(&mut uf, c as u32) as usize;
            if id[r] == u32::MAX {
                id[r] = pos.len() as u32;
                pos.push(mesh.corner(faces[c / 3] as usize, c % 3));
                wv.push(mesh.wv(faces[c / 3] as usize, c % 3));
            }
            corners[c / 3][c % 3] = id[r];
        }
        // Boundary half-edges: next[a] = b; each chart vertex has at most one
        // outgoing boundary half-edge because its fan is edge-connected.
        let mut next = vec![u32::MAX; pos.len()];
        let mut on_boundary = vec![false; pos.len()];
        let mut manifold = true;
        for (i, &f) in faces.iter().enumerate() {
            for k in 0..3 {
                if adj[f as usize][k].and_then(&find_local).is_some() {
                    continue;
                }
                let (a, b) = (corners[i][k], corners[i][(k + 1) % 3]);
                if next[a as usize] != u32::MAX {
                    manifold = false;
                }
                next[a as usize] = b;
                on_boundary[a as usize] = true;
                on_boundary[b as usize] = true;
            }
        }
        let mut loops = Vec::new();
        let mut seen = vec![false; pos.len()];
        for s in 0..pos.len() {
            if next[s] == u32::MAX || seen[s] {
                continue;
            }
            let mut lp = Vec::new();
            let mut v = s;
            while !seen[v] && next[v] != u32::MAX {
                seen[v] = true;
                lp.push(v as u32);
                v = next[v] as usize;
            }
            loops.push(lp);
        }
        if !manifold {
            loops.push(Vec::new()); // forces "not a disc"
        }
        let euler = pos.len() as i64 - (interior_edges + boundary_edges) + n as i64;
        ChartTopo { faces: faces.to_vec(), corners, pos, wv, loops, on_boundary, euler }
    }

    /// A topological disc: one boundary loop and Euler characteristic 1.
    pub fn is_disc(&self) -> bool {
        self.euler == 1 && self.loops.len() == 1
    }
}

fn find(uf: &mut [u32], mut x: u32) -> u32 {
    while uf[x as usize] != x {
        uf[x as usize] = uf[uf[x as usize] as usize];
        x = uf[x as usize];
    }
    x
}

fn union(uf: &mut [u32], a: u32, b: u32) {
    let (ra, rb) = (find(uf, a), find(uf, b));
    if ra != rb {
        // Smaller root wins: keeps the result independent of call order.
        let (lo, hi) = (ra.min(rb), ra.max(rb));
        uf[hi as usize] = lo;
    }
}
