//! Construction of a polycube from a closed triangle mesh: coarse solid voxelization,
//! repair of vertex configurations the look-up cannot handle, genus check, and the
//! per-vertex 3D texture coordinates.

use crate::error::PolycubeError;
use crate::polycube::{Polycube, AXES};
use crate::project::Hit;
use glam::{IVec3, Vec3};
use std::collections::{HashMap, HashSet};

pub use crate::repair::repair;
pub use crate::voxel::voxelize;

/// Parameters of [`build`].
#[derive(Clone, Copy, Debug)]
pub struct BuildOptions {
    /// Cubes along the mesh's longest bounding-box side (1..=64; 3..=12 is the useful range).
    pub cells: u32,
}

impl Default for BuildOptions {
    fn default() -> Self {
        BuildOptions { cells: 8 }
    }
}

/// What [`build`] did, for reports.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct BuildReport {
    /// Cubes after voxelization, cavity filling and keeping the largest component.
    pub voxel_cubes: usize,
    /// Cubes in the final polycube.
    pub cubes: usize,
    /// Cubes the repair added.
    pub added: usize,
    /// Cubes the repair removed.
    pub removed: usize,
    /// Euler characteristic of mesh and polycube surface (equal).
    pub euler: i64,
    /// Vertices whose own cell had no usable projection, fitted through a neighbour cell
    /// or the nearest surface point.
    pub refitted_vertices: usize,
    /// Largest distance from a vertex (in texture space, i.e. cells) to its coordinate.
    pub max_distance: f32,
    /// Mean of that distance.
    pub mean_distance: f32,
    /// Largest distance from the surface of a triangle's interpolated coordinate (sampled
    /// at its centroid and edge midpoints); no hit counts as infinite.
    pub max_interior_distance: f32,
    /// Triangles with a sample farther than [`BAND`] from the surface or without a hit:
    /// where the projection's continuity is not guaranteed and a later step must split.
    pub triangles_outside_band: usize,
}

/// Distance from the polycube surface (in cells) within which the central projection is
/// continuous (Tarini et al.: about 0.2).
pub const BAND: f32 = 0.2;

/// A polycube fitted to a mesh.
#[derive(Clone, Debug)]
pub struct PolycubeFit {
    /// The polycube (validated: one solid, every vertex configuration supported).
    pub polycube: Polycube,
    /// Object-space position of polycube point 0 (corner of cube 0).
    pub origin: Vec3,
    /// Edge length of one cube in object space.
    pub cell_size: f32,
    /// Per mesh vertex: 3D texture coordinate on the polycube surface (texture space).
    pub texcoords: Vec<Vec3>,
    /// Statistics.
    pub report: BuildReport,
}

impl PolycubeFit {
    /// Texture-space coordinate of an object-space position (`tc = p + 0.5`, with `p` in
    /// polycube units).
    pub fn to_texture_space(&self, pos: Vec3) -> Vec3 {
        (pos - self.origin) / self.cell_size + Vec3::splat(0.5)
    }
}

/// Topology of a closed mesh.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MeshTopology {
    /// V − E + F over the referenced vertices.
    pub euler: i64,
    /// Connected components (by shared edges).
    pub components: usize,
}

/// Checks that the mesh is closed and consistently oriented (each directed edge used once,
/// its reverse once) and returns its Euler characteristic and component count.
pub fn mesh_topology(positions: &[Vec3], triangles: &[[u32; 3]]) -> Result<MeshTopology, PolycubeError> {
    if triangles.is_empty() || positions.iter().any(|p| !p.is_finite()) {
        return Err(PolycubeError::BadMesh);
    }
    let n = positions.len() as u32;
    let mut directed: HashMap<(u32, u32), usize> = HashMap::new();
    for (i, t) in triangles.iter().enumerate() {
        if t.iter().any(|&v| v >= n) || t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
            return Err(PolycubeError::BadTriangle(i));
        }
        for k in 0..3 {
            *directed.entry((t[k], t[(k + 1) % 3])).or_insert(0) += 1;
        }
    }
    let mut sorted: Vec<_> = directed.iter().collect();
    sorted.sort();
    for (&(a, b), &c) in sorted {
        let back = directed.get(&(b, a)).copied().unwrap_or(0);
        if c != 1 {
            return Err(PolycubeError::OpenMesh(a, b, c));
        }
        if back != 1 {
            return Err(PolycubeError::OpenMesh(b, a, back));
        }
    }
    // Each vertex's triangles must form one fan: its wedges (b → c of triangle [v, b, c])
    // chain into a single cycle.
    let mut wedges: HashMap<u32, HashMap<u32, u32>> = HashMap::new();
    for t in triangles {
        for k in 0..3 {
            wedges.entry(t[k]).or_default().insert(t[(k + 1) % 3], t[(k + 2) % 3]);
        }
    }
    let mut vertices: Vec<_> = wedges.keys().copied().collect();
    vertices.sort_unstable();
    for v in vertices {
        let w = &wedges[&v];
        let mut seen: HashSet<u32> = HashSet::new();
        let mut fans = 0;
        let mut starts: Vec<u32> = w.keys().copied().collect();
        starts.sort_unstable();
        for s in starts {
            if seen.contains(&s) {
                continue;
            }
            fans += 1;
            let mut b = s;
            while seen.insert(b) {
                match w.get(&b) {
                    Some(&c) => b = c,
                    None => break,
                }
            }
        }
        if fans != 1 {
            return Err(PolycubeError::NonManifoldVertex(v, fans));
        }
    }
    // Union-find over vertices joined by edges.
    let mut parent: Vec<u32> = (0..n).collect();
    fn find(p: &mut [u32], mut x: u32) -> u32 {
        while p[x as usize] != x {
            p[x as usize] = p[p[x as usize] as usize];
            x = p[x as usize];
        }
        x
    }
    let mut used = vec![false; n as usize];
    for t in triangles {
        for k in 0..3 {
            used[t[k] as usize] = true;
            let (a, b) = (find(&mut parent, t[k]), find(&mut parent, t[(k + 1) % 3]));
            parent[a as usize] = b;
        }
    }
    let v = used.iter().filter(|&&u| u).count() as i64;
    let roots: HashSet<u32> = (0..n).filter(|&i| used[i as usize]).map(|i| find(&mut parent, i)).collect();
    let e = directed.len() as i64 / 2;
    Ok(MeshTopology { euler: v - e + triangles.len() as i64, components: roots.len() })
}

/// Builds a polycube for a closed mesh and assigns every vertex a 3D texture coordinate:
/// the look-up's projection of its position in texture space (falling back to a
/// neighbouring cell or the nearest surface point where its own cell has no surface).
pub fn build(positions: &[Vec3], triangles: &[[u32; 3]], opts: &BuildOptions) -> Result<PolycubeFit, PolycubeError> {
    let topo = mesh_topology(positions, triangles)?;
    if topo.components != 1 {
        return Err(PolycubeError::MeshComponents(topo.components));
    }
    let (mut pc, origin, cell_size) = voxelize(positions, triangles, opts.cells)?;
    let voxel_cubes = pc.len();
    if pc.is_empty() {
        return Err(PolycubeError::Empty);
    }
    let (mut added, mut removed) = (0, 0);
    // Removing cubes can split the solid; keep the largest part and repair again.
    for _ in 0..4 {
        let (a, r) = repair(&mut pc)?;
        added += a;
        removed += r;
        let comps = pc.components();
        if comps.len() <= 1 {
            break;
        }
        pc = Polycube::new(comps.into_iter().next().unwrap_or_default());
    }
    pc.validate()?;
    let euler = pc.euler_characteristic();
    if euler != topo.euler {
        return Err(PolycubeError::GenusMismatch { mesh: topo.euler, polycube: euler });
    }
    let mut fit = PolycubeFit {
        polycube: pc,
        origin,
        cell_size,
        texcoords: Vec::with_capacity(positions.len()),
        report: BuildReport { voxel_cubes, added, removed, euler, ..BuildReport::default() },
    };
    let faces = surface_faces(&fit.polycube);
    let mut sum = 0.0;
    for &p in positions {
        let tc = fit.to_texture_space(p);
        let hit = fit_vertex(&fit.polycube, &faces, tc, &mut fit.report.refitted_vertices);
        fit.report.max_distance = fit.report.max_distance.max(hit.distance);
        sum += hit.distance;
        fit.texcoords.push(hit.surface);
    }
    let (worst, outside) = band_check(&fit.polycube, triangles, &fit.texcoords)?;
    fit.report.max_interior_distance = worst;
    fit.report.triangles_outside_band = outside;
    fit.report.cubes = fit.polycube.len();
    fit.report.mean_distance = sum / positions.len().max(1) as f32;
    Ok(fit)
}

/// Distance from the surface of a triangle's interpolated coordinate at its centroid and
/// edge midpoints (the worst of them; infinite without a hit).
pub fn triangle_band_distance(pc: &Polycube, tri: [Vec3; 3]) -> f32 {
    let [a, b, c] = tri;
    [(a + b + c) / 3.0, (a + b) * 0.5, (b + c) * 0.5, (c + a) * 0.5]
        .iter()
        .map(|&p| pc.project(p).map_or(f32::INFINITY, |h| h.distance))
        .fold(0.0, f32::max)
}

/// Fails with `BadTriangle` if a triangle refers past `n` vertices.
pub fn check_indices(n: usize, triangles: &[[u32; 3]]) -> Result<(), PolycubeError> {
    match triangles.iter().position(|t| t.iter().any(|&i| i as usize >= n)) {
        Some(i) => Err(PolycubeError::BadTriangle(i)),
        None => Ok(()),
    }
}

/// (worst [`triangle_band_distance`], triangles beyond [`BAND`]).
pub fn band_check(pc: &Polycube, triangles: &[[u32; 3]], texcoords: &[Vec3]) -> Result<(f32, usize), PolycubeError> {
    check_indices(texcoords.len(), triangles)?;
    let mut worst: f32 = 0.0;
    let mut outside = 0;
    for t in triangles {
        let d = triangle_band_distance(pc, t.map(|i| texcoords[i as usize]));
        worst = worst.max(d);
        outside += usize::from(d > BAND);
    }
    Ok((worst, outside))
}

/// Surface faces as (texture-space centre, outward axis).
pub(crate) fn surface_faces(pc: &Polycube) -> Vec<(Vec3, IVec3)> {
    let mut out = Vec::new();
    for c in pc.cubes() {
        for a in AXES {
            if !pc.contains(c + a) {
                out.push((c.as_vec3() + Vec3::splat(1.0) + a.as_vec3() * 0.5, a));
            }
        }
    }
    out
}

pub(crate) fn fit_vertex(pc: &Polycube, faces: &[(Vec3, IVec3)], tc: Vec3, refitted: &mut usize) -> Hit {
    if let Some(h) = pc.project(tc).filter(|h| h.distance <= 0.5) {
        return h;
    }
    *refitted += 1;
    let cell = tc.floor().as_ivec3();
    let mut best: Option<Hit> = None;
    for z in -1..=1 {
        for y in -1..=1 {
            for x in -1..=1 {
                if let Some(h) = pc.project_in_cell(cell + IVec3::new(x, y, z), tc) {
                    if best.is_none_or_dist(h.distance) {
                        best = Some(h);
                    }
                }
            }
        }
    }
    if let Some(h) = best.filter(|h| h.distance <= 0.75) {
        return h;
    }
    // The nearest point on any surface face; it lies on the surface, so the look-up maps
    // it to itself.
    let mut nearest = (f32::MAX, tc);
    for &(centre, n) in faces {
        let mut q = tc;
        for a in 0..3 {
            q[a] = if n[a] != 0 { centre[a] } else { q[a].clamp(centre[a] - 0.5, centre[a] + 0.5) };
        }
        let d = q.distance(tc);
        if d < nearest.0 {
            nearest = (d, q);
        }
    }
    let q = nearest.1;
    // Nudge off cell borders, where the look-up is continuous anyway.
    let hit = pc.project(q).or_else(|| pc.project(q + Vec3::splat(1e-4)));
    match hit {
        Some(mut h) => {
            h.distance = h.surface.distance(tc);
            h
        }
        None => Hit {
            patch: crate::project::PatchPoint { cell: q.floor().as_ivec3(), uv: glam::Vec2::ZERO },
            surface: q,
            distance: nearest.0,
        },
    }
}

trait BestDist {
    fn is_none_or_dist(&self, d: f32) -> bool;
}

impl BestDist for Option<Hit> {
    fn is_none_or_dist(&self, d: f32) -> bool {
        !matches!(self, Some(h) if h.distance <= d)
    }
}

#[cfg(test)]
mod tests;
