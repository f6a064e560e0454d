//! Splitting triangles whose interpolated 3D texture coordinate leaves the band in which the
//! central projection is continuous. The geometry is unchanged: new vertices lie on the
//! midpoints of existing edges; their coordinates are fitted like the original vertices.

use crate::build::{check_indices, fit_vertex, surface_faces, triangle_band_distance, PolycubeFit, BAND};
use crate::error::PolycubeError;
use glam::Vec3;
use std::collections::{HashMap, HashSet};

/// A mesh with a 3D texture coordinate per vertex.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FittedMesh {
    /// Vertex positions (object space).
    pub positions: Vec<Vec3>,
    /// Triangles (orientation kept from the input).
    pub triangles: Vec<[u32; 3]>,
    /// Per vertex: 3D texture coordinate on the polycube surface.
    pub texcoords: Vec<Vec3>,
}

/// What [`split_out_of_band`] did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SplitReport {
    /// Refinement rounds kept (each lowered the out-of-band count).
    pub rounds: usize,
    /// Vertices added (edge midpoints).
    pub added_vertices: usize,
    /// Triangles out of band before.
    pub outside_before: usize,
    /// Triangles still out of band after the last round (where the projection of the
    /// positions is itself discontinuous, splitting only makes them smaller).
    pub outside_after: usize,
}

fn edge(a: u32, b: u32) -> (u32, u32) {
    (a.min(b), a.max(b))
}

/// Splits, for up to `max_rounds` rounds (fewer when a round stops helping), every edge whose interpolated coordinate at its
/// midpoint is more than [`BAND`] from the surface (for a triangle out of band only at its
/// centroid, its longest edge in texture space). Edges are split globally, then each
/// triangle is re-triangulated by its split edges (1, 2 or 3 → 2, 3 or 4 triangles), so the
/// mesh stays closed without T-junctions.
pub fn split_out_of_band(
    fit: &PolycubeFit,
    positions: &[Vec3],
    triangles: &[[u32; 3]],
    max_rounds: usize,
) -> Result<(FittedMesh, SplitReport), PolycubeError> {
    check_indices(positions.len().min(fit.texcoords.len()), triangles)?;
    let pc = &fit.polycube;
    let faces = surface_faces(pc);
    let mut mesh =
        FittedMesh { positions: positions.to_vec(), triangles: triangles.to_vec(), texcoords: fit.texcoords.clone() };
    let mut report = SplitReport::default();
    let out_of_band = |m: &FittedMesh| {
        m.triangles.iter().filter(|t| triangle_band_distance(pc, t.map(|i| m.texcoords[i as usize])) > BAND).count()
    };
    report.outside_before = out_of_band(&mesh);
    // A round that does not lower the count (splitting across a discontinuity of the
    // projection doubles the straddling triangles) ends the refinement; the best mesh wins.
    let mut best = (report.outside_before, mesh.clone(), 0usize);
    for _ in 0..max_rounds {
        let mut marked: HashSet<(u32, u32)> = HashSet::new();
        for t in &mesh.triangles {
            let tc = t.map(|i| mesh.texcoords[i as usize]);
            if triangle_band_distance(pc, tc) <= BAND {
                continue;
            }
            let mut any = false;
            for k in 0..3 {
                let (a, b) = (k, (k + 1) % 3);
                let mid = (tc[a] + tc[b]) * 0.5;
                if pc.project(mid).is_none_or_far() {
                    marked.insert(edge(t[a], t[b]));
                    any = true;
                }
            }
            if !any {
                let k = (0..3)
                    .max_by(|&i, &j| {
                        let l = |k: usize| tc[k].distance(tc[(k + 1) % 3]);
                        l(i).total_cmp(&l(j))
                    })
                    .unwrap_or(0);
                marked.insert(edge(t[k], t[(k + 1) % 3]));
            }
        }
        if marked.is_empty() {
            break;
        }
        report.rounds += 1;
        let mut mid_of: HashMap<(u32, u32), u32> = HashMap::new();
        let mut sorted: Vec<_> = marked.into_iter().collect();
        sorted.sort_unstable();
        for e in sorted {
            let p = (mesh.positions[e.0 as usize] + mesh.positions[e.1 as usize]) * 0.5;
            let (ta, tb) = (mesh.texcoords[e.0 as usize], mesh.texcoords[e.1 as usize]);
            // Candidates: the fit of the new position, and the projection of the
            // interpolated coordinate; keep the one whose two half edges stay nearer the
            // surface (the position's fit can sit across a discontinuity of the projection).
            let mut refits = 0;
            let by_position = fit_vertex(pc, &faces, fit.to_texture_space(p), &mut refits).surface;
            let score = |c: Vec3| {
                [(ta + c) * 0.5, (c + tb) * 0.5]
                    .iter()
                    .map(|&q| pc.project(q).map_or(f32::INFINITY, |h| h.distance))
                    .fold(0.0, f32::max)
            };
            let tc = match pc.project((ta + tb) * 0.5) {
                Some(h) if score(h.surface) < score(by_position) => h.surface,
                _ => by_position,
            };
            mid_of.insert(e, mesh.positions.len() as u32);
            mesh.positions.push(p);
            mesh.texcoords.push(tc);
        }
        let mut tris = Vec::with_capacity(mesh.triangles.len() * 2);
        for t in &mesh.triangles {
            let m = |k: usize| mid_of.get(&edge(t[k], t[(k + 1) % 3])).copied();
            // Rotate so the split edges come first: a→b, then b→c, then c→a.
            let splits = [m(0), m(1), m(2)];
            let n = splits.iter().filter(|s| s.is_some()).count();
            let r = (0..3)
                .find(|&r| match n {
                    1 => splits[r].is_some(),
                    2 => splits[r].is_some() && splits[(r + 1) % 3].is_some(),
                    _ => true,
                })
                .unwrap_or(0);
            let [a, b, c] = [t[r], t[(r + 1) % 3], t[(r + 2) % 3]];
            let [ab, bc, ca] = [splits[r], splits[(r + 1) % 3], splits[(r + 2) % 3]];
            match (ab, bc, ca) {
                (Some(ab), Some(bc), Some(ca)) => {
                    tris.extend([[a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]]);
                }
                (Some(ab), Some(bc), None) => tris.extend([[ab, b, bc], [a, ab, bc], [a, bc, c]]),
                (Some(ab), None, None) => tris.extend([[a, ab, c], [ab, b, c]]),
                _ => tris.push(*t),
            }
        }
        mesh.triangles = tris;
        let now = out_of_band(&mesh);
        if now >= best.0 {
            break;
        }
        best = (now, mesh.clone(), report.rounds);
        if now == 0 {
            break;
        }
    }
    let (outside, mesh, rounds) = best;
    report.outside_after = outside;
    report.rounds = rounds;
    report.added_vertices = mesh.positions.len() - positions.len();
    Ok((mesh, report))
}

trait Far {
    fn is_none_or_far(&self) -> bool;
}

impl Far for Option<crate::project::Hit> {
    fn is_none_or_far(&self) -> bool {
        !matches!(self, Some(h) if h.distance <= BAND)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::build::{build, mesh_topology, BuildOptions};
    use crate::shapes::{sphere, torus};

    #[test]
    fn splitting_keeps_the_mesh_closed_and_shrinks_the_out_of_band_set() {
        for (m, cells) in [(sphere(1.0, 24, 32), 8), (torus(1.0, 0.4, 48, 24), 8)] {
            let fit = build(&m.positions, &m.triangles, &BuildOptions { cells }).unwrap();
            let (out, r) = split_out_of_band(&fit, &m.positions, &m.triangles, 4).unwrap();
            assert!(split_out_of_band(&fit, &m.positions, &[[0, 1, u32::MAX]], 1).is_err());
            let before = mesh_topology(&m.positions, &m.triangles).unwrap();
            let after = mesh_topology(&out.positions, &out.triangles).unwrap();
            assert_eq!(before, after, "topology changed");
            assert_eq!(out.positions.len(), out.texcoords.len());
            assert_eq!(r.added_vertices, out.positions.len() - m.positions.len());
            assert_eq!(r.outside_before, fit.report.triangles_outside_band);
            assert!(r.outside_after < r.outside_before.max(1), "{r:?}");
            // New vertices lie on the old surface (midpoints of edges): same volume.
            let vol = |p: &[Vec3], t: &[[u32; 3]]| -> f32 {
                t.iter()
                    .map(|t| {
                        let [a, b, c] = t.map(|i| p[i as usize]);
                        a.dot(b.cross(c)) / 6.0
                    })
                    .sum()
            };
            let (v0, v1) = (vol(&m.positions, &m.triangles), vol(&out.positions, &out.triangles));
            assert!((v0 - v1).abs() < 1e-4 * v0.abs(), "{v0} vs {v1}");
        }
    }
}
