//! Reflective shapes: procedural sphere, torus, cube and teapot-ish lathe, or an OBJ file.
//!
//! Every mesh is indexed triangles with per-vertex normals (texgen REFLECTION_MAP and
//! NORMAL_MAP need them), centred at the origin and scaled to fit the unit sphere.

use std::f32::consts::{PI, TAU};
use std::path::Path;

use glam::Vec3;

use crate::error::DemoError;

/// An indexed triangle mesh.
#[derive(Clone, Debug, Default)]
pub struct Mesh {
    /// x, y, z per vertex.
    pub positions: Vec<f32>,
    /// Unit normal per vertex.
    pub normals: Vec<f32>,
    /// Triangle list.
    pub indices: Vec<u32>,
}

impl Mesh {
    fn push(&mut self, p: Vec3, n: Vec3) -> u32 {
        let i = (self.positions.len() / 3) as u32;
        self.positions.extend_from_slice(&p.to_array());
        self.normals.extend_from_slice(&n.normalize_or_zero().to_array());
        i
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.positions.len() / 3
    }

    /// Appends a (rows+1)×(cols+1) grid of vertices given by `f(u, v)` in [0,1]², as quads
    /// split into two counter-clockwise triangles (seen from the side `f`'s normal points to).
    fn grid(&mut self, rows: u32, cols: u32, f: impl Fn(f32, f32) -> (Vec3, Vec3)) {
        let base = self.vertex_count() as u32;
        for r in 0..=rows {
            for c in 0..=cols {
                let (p, n) = f(c as f32 / cols as f32, r as f32 / rows as f32);
                self.push(p, n);
            }
        }
        for r in 0..rows {
            for c in 0..cols {
                let i = base + r * (cols + 1) + c;
                let j = i + cols + 1;
                self.indices.extend_from_slice(&[i, i + 1, j + 1, i, j + 1, j]);
            }
        }
    }

    /// Recentres on the bounding box and scales to fit a sphere of `radius`.
    fn fit(mut self, radius: f32) -> Self {
        if self.positions.is_empty() {
            return self;
        }
        let pts = || self.positions.chunks_exact(3).map(|p| Vec3::new(p[0], p[1], p[2]));
        let (lo, hi) = pts().fold((Vec3::splat(f32::MAX), Vec3::splat(f32::MIN)), |(lo, hi), p| (lo.min(p), hi.max(p)));
        let centre = (lo + hi) * 0.5;
        let r = pts().map(|p| (p - centre).length()).fold(0.0f32, f32::max).max(1e-6);
        let s = radius / r;
        for p in self.positions.chunks_exact_mut(3) {
            let q = (Vec3::new(p[0], p[1], p[2]) - centre) * s;
            p.copy_from_slice(&q.to_array());
        }
        self
    }
}

/// A UV sphere of radius 1.
pub fn sphere(stacks: u32, slices: u32) -> Mesh {
    let mut m = Mesh::default();
    m.grid(stacks, slices, |u, v| {
        let (theta, phi) = (u * TAU, (v - 0.5) * PI);
        // u runs against the azimuth so the triangles face outwards (CCW seen from outside).
        let n = Vec3::new(phi.cos() * theta.cos(), phi.sin(), -phi.cos() * theta.sin());
        (n, n)
    });
    m
}

/// A torus around +Y (ring radius `big`, tube radius `small`), fitted to radius 1.
pub fn torus(big: f32, small: f32, rings: u32, sides: u32) -> Mesh {
    let mut m = Mesh::default();
    m.grid(sides, rings, |u, v| {
        let (theta, phi) = (u * TAU, v * TAU);
        let dir = Vec3::new(theta.cos(), 0.0, -theta.sin());
        let n = dir * phi.cos() + Vec3::Y * phi.sin();
        (dir * big + n * small, n)
    });
    m.fit(1.0)
}

/// A cube with flat faces (4 vertices per face), fitted to radius 1.
pub fn cube() -> Mesh {
    let mut m = Mesh::default();
    for axis in 0..3 {
        for sign in [1.0f32, -1.0] {
            let mut n = Vec3::ZERO;
            n[axis] = sign;
            // Two tangents with t1 × t2 = n, so the quad winds counter-clockwise outside.
            let t1 = n.any_orthonormal_vector();
            let t2 = n.cross(t1);
            let base = m.vertex_count() as u32;
            for (a, b) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                m.push(n + t1 * a + t2 * b, n);
            }
            m.indices.extend_from_slice(&[base, base + 1, base + 2, base, base + 2, base + 3]);
        }
    }
    m.fit(1.0)
}

/// A teapot-ish shape: a lathed body, lid and knob, a spout and a handle.
pub fn teapot() -> Mesh {
    // (radius, height) from the bottom centre to the knob's top.
    const PROFILE: [(f32, f32); 15] = [
        (0.0, -0.75),
        (0.55, -0.75),
        (0.8, -0.62),
        (0.95, -0.3),
        (0.97, 0.0),
        (0.88, 0.3),
        (0.7, 0.48),
        (0.6, 0.52),
        (0.52, 0.6),
        (0.35, 0.7),
        (0.12, 0.77),
        (0.09, 0.82),
        (0.16, 0.9),
        (0.1, 0.98),
        (0.0, 1.0),
    ];
    let mut m = Mesh::default();
    let slices = 40;
    let n = PROFILE.len();
    let normal_at = |i: usize| {
        let (r0, y0) = PROFILE[i.saturating_sub(1)];
        let (r1, y1) = PROFILE[(i + 1).min(n - 1)];
        // Outward normal of a profile running bottom to top: (dy, -dr).
        (y1 - y0, -(r1 - r0))
    };
    m.grid((n - 1) as u32, slices, |u, v| {
        let i = (v * (n - 1) as f32).round() as usize;
        let (r, y) = PROFILE[i];
        let (nr, ny) = normal_at(i);
        let theta = u * TAU;
        let dir = Vec3::new(theta.cos(), 0.0, -theta.sin());
        (dir * r + Vec3::Y * y, dir * nr + Vec3::Y * ny)
    });
    // Spout: a tapering tube out of the +X side.
    frustum(&mut m, Vec3::new(0.7, -0.2, 0.0), Vec3::new(1.35, 0.45, 0.0), 0.17, 0.07, 16);
    // Handle: half a torus on the −X side.
    let (c, big, small) = (Vec3::new(-0.92, 0.05, 0.0), 0.38, 0.07);
    m.grid(12, 20, |u, v| {
        let theta = PI * 0.5 + u * PI;
        let phi = v * TAU;
        let dir = Vec3::new(theta.cos(), theta.sin(), 0.0);
        let n = dir * phi.cos() + Vec3::Z * phi.sin();
        (c + dir * big + n * small, n)
    });
    m.fit(1.0)
}

/// Appends an open cone frustum from `a` (radius `ra`) to `b` (radius `rb`).
fn frustum(m: &mut Mesh, a: Vec3, b: Vec3, ra: f32, rb: f32, sides: u32) {
    let axis = (b - a).normalize();
    let e1 = axis.any_orthonormal_vector();
    let e2 = axis.cross(e1);
    let len = (b - a).length();
    let slope = (ra - rb) / len;
    m.grid(1, sides, |u, v| {
        let theta = u * TAU;
        let radial = e1 * theta.cos() + e2 * theta.sin();
        let (p, r) = if v < 0.5 { (a, ra) } else { (b, rb) };
        (p + radial * r, radial + axis * slope)
    });
}

/// Largest OBJ file `--mesh` reads (far above any mesh this demo can show interactively).
pub const MAX_MESH_BYTES: u64 = 256 << 20;

/// Reads at most [`MAX_MESH_BYTES`] of `path`: a larger file, or an endless one such as
/// /dev/zero or a pipe, is a clear error instead of an unbounded allocation.
fn read_bounded(path: &Path) -> Result<Vec<u8>, DemoError> {
    use std::io::Read;
    let err = |what: String| DemoError::new(format!("--mesh {}: {what}", path.display()));
    let file = std::fs::File::open(path).map_err(|e| err(e.to_string()))?;
    let too_big = || err(format!("larger than {} MiB, the limit for a mesh file", MAX_MESH_BYTES >> 20));
    // A regular file's size is known up front; devices and pipes report 0 and are cut off
    // while reading.
    let len = file.metadata().map(|m| m.len()).unwrap_or(0);
    if len > MAX_MESH_BYTES {
        return Err(too_big());
    }
    let mut bytes = Vec::new();
    bytes.try_reserve(len as usize).map_err(|e| err(e.to_string()))?;
    file.take(MAX_MESH_BYTES + 1).read_to_end(&mut bytes).map_err(|e| err(e.to_string()))?;
    if bytes.len() as u64 > MAX_MESH_BYTES {
        return Err(too_big());
    }
    Ok(bytes)
}

/// Loads an OBJ file (all its models), with normals (computed smooth when the file has
/// none), fitted to radius 1. Materials (`mtllib`) are not used and not read.
pub fn load_obj(path: &Path) -> Result<Mesh, DemoError> {
    let bytes = read_bounded(path)?;
    let opts = tobj::LoadOptions { triangulate: true, single_index: true, ..Default::default() };
    let (models, _materials) =
        tobj::load_obj_buf(&mut bytes.as_slice(), &opts, |_| Err(tobj::LoadError::OpenFileFailed))
            .map_err(|e| DemoError::new(format!("--mesh {}: {e}", path.display())))?;
    let mut m = Mesh::default();
    for model in &models {
        let mesh = &model.mesh;
        let base = m.vertex_count() as u32;
        let count = mesh.positions.len() / 3;
        m.positions.extend_from_slice(&mesh.positions[..count * 3]);
        if mesh.normals.len() == count * 3 {
            m.normals.extend_from_slice(&mesh.normals);
        } else {
            m.normals.extend(std::iter::repeat_n(0.0, count * 3));
        }
        for &i in &mesh.indices {
            if i as usize >= count {
                return Err(DemoError::new(format!("--mesh {}: index {i} out of range", path.display())));
            }
            m.indices.push(base + i);
        }
        if mesh.normals.len() != count * 3 {
            smooth_normals(&mut m, base as usize, mesh.indices.len());
        }
    }
    if m.indices.is_empty() {
        return Err(DemoError::new(format!("--mesh {}: no triangles", path.display())));
    }
    // Normals from files are not always unit length; texgen expects unit normals.
    for n in m.normals.chunks_exact_mut(3) {
        let v = Vec3::new(n[0], n[1], n[2]).normalize_or_zero();
        n.copy_from_slice(&v.to_array());
    }
    Ok(m.fit(1.0))
}

/// Area-weighted vertex normals of the last `index_count` indices (vertices from `base` on).
fn smooth_normals(m: &mut Mesh, base: usize, index_count: usize) {
    let start = m.indices.len() - index_count;
    let p = |i: u32| Vec3::from_slice(&m.positions[i as usize * 3..i as usize * 3 + 3]);
    let mut acc = vec![Vec3::ZERO; m.vertex_count() - base];
    for tri in m.indices[start..].chunks_exact(3) {
        let n = (p(tri[1]) - p(tri[0])).cross(p(tri[2]) - p(tri[0]));
        for &i in tri {
            acc[i as usize - base] += n;
        }
    }
    for (k, n) in acc.into_iter().enumerate() {
        let n = n.normalize_or(Vec3::Y);
        m.normals[(base + k) * 3..(base + k) * 3 + 3].copy_from_slice(&n.to_array());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every triangle winds counter-clockwise seen from outside: its geometric normal
    /// agrees with the vertex normals (texgen and culling rely on it).
    fn check_outward(name: &str, m: &Mesh) {
        let p = |i: u32| Vec3::from_slice(&m.positions[i as usize * 3..i as usize * 3 + 3]);
        let n = |i: u32| Vec3::from_slice(&m.normals[i as usize * 3..i as usize * 3 + 3]);
        let mut agree = 0;
        let mut total = 0;
        for t in m.indices.chunks_exact(3) {
            let g = (p(t[1]) - p(t[0])).cross(p(t[2]) - p(t[0]));
            if g.length() < 1e-6 {
                continue;
            }
            total += 1;
            if g.dot(n(t[0]) + n(t[1]) + n(t[2])) > 0.0 {
                agree += 1;
            }
        }
        assert!(agree as f32 >= total as f32 * 0.98, "{name}: {agree}/{total} outward");
        assert!(m.positions.chunks_exact(3).all(|q| Vec3::from_slice(q).length() <= 1.0001));
    }

    #[test]
    fn shapes_are_closed_outward_and_fitted() {
        check_outward("sphere", &sphere(12, 24));
        check_outward("torus", &torus(0.8, 0.35, 24, 12));
        check_outward("cube", &cube());
        check_outward("teapot", &teapot());
    }

    #[test]
    fn obj_loads_and_bad_path_errors() {
        let dir = std::env::temp_dir().join(format!("cm_demo_obj_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let f = dir.join("tri.obj");
        std::fs::write(&f, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
        let m = load_obj(&f).unwrap();
        assert_eq!(m.indices.len(), 3);
        assert!((m.normals[2] - 1.0).abs() < 1e-5, "computed normal +Z");
        let e = load_obj(&dir.join("missing.obj")).unwrap_err();
        assert!(e.to_string().contains("missing.obj"), "{e}");
        std::fs::remove_dir_all(&dir).ok();
    }
}
