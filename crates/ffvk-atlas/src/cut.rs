//! Single-chart mode: cut each connected component into one topological
//! disc (Piponi & Borshukov 2000, "Seamless texture mapping of subdivision
//! surfaces by model pelting"): the complement of a dual spanning tree is a
//! cut graph; pruning its dangling edges leaves a minimal cut.

use crate::mesh::Mesh;
use crate::vec3::*;
use std::collections::VecDeque;

/// Returns (components as face lists, adjacency with the cut edges removed).
pub fn cut_to_discs(mesh: &Mesh) -> (Vec<Vec<u32>>, Vec<[Option<u32>; 3]>) {
    let nf = mesh.triangles.len();
    let mut adj = mesh.adj.clone();
    let mut comp = vec![u32::MAX; nf];
    let mut comps: Vec<Vec<u32>> = Vec::new();
    // in_tree[f][k]: edge k of f is crossed by the dual spanning tree.
    let mut in_tree = vec![[false; 3]; nf];
    for s in 0..nf {
        if comp[s] != u32::MAX || mesh.degenerate[s] {
            continue;
        }
        let id = comps.len() as u32;
        let mut faces = vec![s as u32];
        comp[s] = id;
        let mut q = VecDeque::from([s]);
        while let Some(f) = q.pop_front() {
            for k in 0..3 {
                if let Some(g) = adj[f][k] {
                    let g = g as usize;
                    if comp[g] == u32::MAX {
                        comp[g] = id;
                        in_tree[f][k] = true;
                        if let Some(m) = (0..3).find(|&m| adj[g][m] == Some(f as u32)) {
                            in_tree[g][m] = true;
                        }
                        faces.push(g as u32);
                        q.push_back(g);
                    }
                }
            }
        }
        comps.push(faces);
    }
    // Cut edges (one entry per primal edge) and vertex degrees in the cut graph.
    let nv = mesh.positions.len();
    let mut deg = vec![0u32; nv];
    let mut boundary = vec![false; nv];
    let mut cuts: Vec<(usize, usize)> = Vec::new();
    let mut vert_cuts: Vec<Vec<usize>> = vec![Vec::new(); nv];
    for f in 0..nf {
        if mesh.degenerate[f] {
            continue;
        }
        for k in 0..3 {
            let (a, b) = (mesh.wv(f, k) as usize, mesh.wv(f, (k + 1) % 3) as usize);
            match adj[f][k] {
                None => {
                    boundary[a] = true;
                    boundary[b] = true;
                }
                Some(g) if !in_tree[f][k] && (f as u32) < g => {
                    let e = cuts.len();
                    cuts.push((f, k));
                    for v in [a, b] {
                        deg[v] += 1;
                        vert_cuts[v].push(e);
                    }
                }
                _ => {}
            }
        }
    }
    // Closed components keep two far-apart anchor vertices, so the pruned
    // cut is a path between them rather than nothing (a closed surface is
    // not a disc).
    let mut anchor = vec![false; nv];
    for faces in &comps {
        let closed = faces.iter().all(|&f| (0..3).all(|k| !boundary[mesh.wv(f as usize, k) as usize]));
        if closed {
            let verts: Vec<usize> = faces
                .iter()
                .flat_map(|&f| (0..3).map(move |k| (f, k)))
                .map(|(f, k)| mesh.wv(f as usize, k) as usize)
                .collect();
            let key = |v: &usize| mesh.positions[*v];
            let (lo, hi) = crate::mesh::bbox(&verts.iter().map(key).collect::<Vec<_>>());
            let axis = sub(hi, lo);
            let proj = |v: &usize| dot(mesh.positions[*v], axis);
            let min = verts.iter().copied().min_by(|a, b| proj(a).total_cmp(&proj(b)).then(a.cmp(b)));
            let max = verts.iter().copied().max_by(|a, b| proj(a).total_cmp(&proj(b)).then(b.cmp(a)));
            for v in [min, max].into_iter().flatten() {
                anchor[v] = true;
            }
        }
    }
    let mut alive = vec![true; cuts.len()];
    let mut q: VecDeque<usize> = (0..nv).filter(|&v| deg[v] == 1 && !boundary[v] && !anchor[v]).collect();
    while let Some(v) = q.pop_front() {
        if deg[v] != 1 {
            continue;
        }
        let Some(&e) = vert_cuts[v].iter().find(|&&e| alive[e]) else {
            continue;
        };
        alive[e] = false;
        let (f, k) = cuts[e];
        for w in [mesh.wv(f, k) as usize, mesh.wv(f, (k + 1) % 3) as usize] {
            deg[w] -= 1;
            if deg[w] == 1 && !boundary[w] && !anchor[w] {
                q.push_back(w);
            }
        }
    }
    for (e, &(f, k)) in cuts.iter().enumerate() {
        if alive[e] {
            if let Some(g) = adj[f][k] {
                let g = g as usize;
                adj[f][k] = None;
                if let Some(m) = (0..3).find(|&m| adj[g][m] == Some(f as u32)) {
                    adj[g][m] = None;
                }
            }
        }
    }
    (comps, adj)
}
