//! The polycube: a set of unit cubes on an integer grid, its surface and its vertex
//! configurations.

use crate::config::{classify, Config, VertexKind};
use crate::error::PolycubeError;
use crate::rotation::octant_sign;
use glam::IVec3;
use std::collections::{HashMap, HashSet};

/// Hasher for cube coordinates: the look-up queries 8 cubes per call, and SipHash's
/// flood protection buys nothing for integer grid points (multiply-rotate mixing).
#[derive(Clone, Copy, Default)]
pub struct CubeHasher(u64);

impl std::hash::Hasher for CubeHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(u64::from(b));
        }
    }
    fn write_u32(&mut self, v: u32) {
        self.write_u64(u64::from(v));
    }
    fn write_i32(&mut self, v: i32) {
        self.write_u64(u64::from(v as u32));
    }
    fn write_u64(&mut self, v: u64) {
        self.0 = (self.0.rotate_left(5) ^ v).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
}

type CubeSet = HashSet<IVec3, std::hash::BuildHasherDefault<CubeHasher>>;

/// A union of unit cubes; cube `c` occupies `[c, c + 1]³` of polycube space.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Polycube {
    cubes: CubeSet,
}

/// The 6 axis directions.
pub const AXES: [IVec3; 6] = [IVec3::X, IVec3::NEG_X, IVec3::Y, IVec3::NEG_Y, IVec3::Z, IVec3::NEG_Z];

impl Polycube {
    /// A polycube of the given cubes (duplicates are ignored).
    pub fn new(cubes: impl IntoIterator<Item = IVec3>) -> Polycube {
        Polycube { cubes: cubes.into_iter().collect() }
    }

    /// Whether cube `c` is inside.
    pub fn contains(&self, c: IVec3) -> bool {
        self.cubes.contains(&c)
    }

    /// Adds a cube; returns whether it was new.
    pub fn insert(&mut self, c: IVec3) -> bool {
        self.cubes.insert(c)
    }

    /// Removes a cube; returns whether it was there.
    pub fn remove(&mut self, c: IVec3) -> bool {
        self.cubes.remove(&c)
    }

    /// Number of cubes.
    pub fn len(&self) -> usize {
        self.cubes.len()
    }

    /// Whether there are no cubes.
    pub fn is_empty(&self) -> bool {
        self.cubes.is_empty()
    }

    /// The cubes, in no particular order.
    pub fn cubes(&self) -> impl Iterator<Item = IVec3> + '_ {
        self.cubes.iter().copied()
    }

    /// Inclusive bounds of the cube coordinates (`None` when empty).
    pub fn bounds(&self) -> Option<(IVec3, IVec3)> {
        let mut it = self.cubes.iter();
        let first = *it.next()?;
        Some(it.fold((first, first), |(lo, hi), &c| (lo.min(c), hi.max(c))))
    }

    /// The inside mask of lattice vertex `v` (bit `x + 2y + 4z`, set bit = octant on the
    /// positive side of that axis is inside).
    pub fn vertex_mask(&self, v: IVec3) -> u8 {
        (0..8u8).fold(0, |m, o| {
            let cube = v + (octant_sign(o) - IVec3::ONE) / 2;
            m | u8::from(self.contains(cube)) << o
        })
    }

    /// The configuration of lattice vertex `v`.
    pub fn vertex_kind(&self, v: IVec3) -> VertexKind {
        classify(self.vertex_mask(v))
    }

    /// The supported configuration of vertex `v`, if it has surface and is supported.
    pub fn vertex_config(&self, v: IVec3) -> Option<Config> {
        match self.vertex_kind(v) {
            VertexKind::Supported(c) => Some(c),
            _ => None,
        }
    }

    /// All lattice vertices touched by a cube, sorted.
    pub fn lattice_vertices(&self) -> Vec<IVec3> {
        let mut set = HashSet::new();
        for &c in &self.cubes {
            for o in 0..8u8 {
                set.insert(c + (octant_sign(o) + IVec3::ONE) / 2);
            }
        }
        let mut v: Vec<IVec3> = set.into_iter().collect();
        v.sort_by_key(|p| (p.z, p.y, p.x));
        v
    }

    /// Lattice vertices on the surface, with their configuration, sorted.
    pub fn surface_vertices(&self) -> Vec<(IVec3, VertexKind)> {
        self.lattice_vertices()
            .into_iter()
            .map(|v| (v, self.vertex_kind(v)))
            .filter(|(_, k)| *k != VertexKind::NoSurface)
            .collect()
    }

    /// Checks that the polycube is non-empty, one 6-connected solid and that every surface
    /// vertex has a configuration the look-up handles.
    pub fn validate(&self) -> Result<(), PolycubeError> {
        if self.is_empty() {
            return Err(PolycubeError::Empty);
        }
        let bad = self.unsupported_vertices();
        if !bad.is_empty() {
            return Err(PolycubeError::UnsupportedVertices(bad));
        }
        let n = self.components().len();
        if n != 1 {
            return Err(PolycubeError::Disconnected(n));
        }
        Ok(())
    }

    /// The surface vertices whose configuration is unsupported.
    pub fn unsupported_vertices(&self) -> Vec<(IVec3, crate::config::Unsupported)> {
        self.surface_vertices()
            .into_iter()
            .filter_map(|(v, k)| match k {
                VertexKind::Unsupported(u) => Some((v, u)),
                _ => None,
            })
            .collect()
    }

    /// 6-connected components of the cubes, largest first.
    pub fn components(&self) -> Vec<Vec<IVec3>> {
        let mut seen: HashSet<IVec3> = HashSet::new();
        let mut comps = Vec::new();
        let mut sorted: Vec<IVec3> = self.cubes.iter().copied().collect();
        sorted.sort_by_key(|p| (p.z, p.y, p.x));
        for start in sorted {
            if !seen.insert(start) {
                continue;
            }
            let mut comp = vec![start];
            let mut i = 0;
            while i < comp.len() {
                let c = comp[i];
                i += 1;
                for a in AXES {
                    let n = c + a;
                    if self.contains(n) && seen.insert(n) {
                        comp.push(n);
                    }
                }
            }
            comps.push(comp);
        }
        comps.sort_by_key(|c| std::cmp::Reverse(c.len()));
        comps
    }

    /// Number of unit faces on the surface (between a cube and a non-cube).
    pub fn surface_faces(&self) -> usize {
        self.cubes.iter().map(|&c| AXES.iter().filter(|&&a| !self.contains(c + a)).count()).sum()
    }

    /// The surface as a closed triangle mesh in polycube space (two triangles per unit
    /// face, counter-clockwise seen from outside, vertices shared at lattice points; for
    /// drawing the polycube and as a test input). Manifold only if the polycube validates.
    pub fn surface_mesh(&self) -> crate::shapes::TriMesh {
        let mut index: HashMap<IVec3, u32> = HashMap::new();
        let mut mesh = crate::shapes::TriMesh::default();
        let mut cubes: Vec<IVec3> = self.cubes().collect();
        cubes.sort_by_key(|p| (p.z, p.y, p.x));
        for c in cubes {
            for n in AXES {
                if self.contains(c + n) {
                    continue;
                }
                // The face's corners in counter-clockwise order seen along -n.
                let a = n.abs().to_array().iter().position(|&v| v != 0).unwrap_or(0);
                let (b, d) = ((a + 1) % 3, (a + 2) % 3);
                let base = c + (n + n.abs()) / 2;
                let (mut eb, mut ed) = (IVec3::ZERO, IVec3::ZERO);
                eb[b] = 1;
                ed[d] = 1;
                let mut quad = [base, base + eb, base + eb + ed, base + ed];
                if n[a] < 0 {
                    quad.reverse();
                }
                let ids = quad.map(|p| {
                    let next = index.len() as u32;
                    *index.entry(p).or_insert_with(|| {
                        mesh.positions.push(p.as_vec3());
                        next
                    })
                });
                mesh.triangles.push([ids[0], ids[1], ids[2]]);
                mesh.triangles.push([ids[0], ids[2], ids[3]]);
            }
        }
        mesh
    }

    /// Euler characteristic V − E + F of the surface's lattice complex (2 − 2g for one
    /// closed manifold surface of genus g).
    pub fn euler_characteristic(&self) -> i64 {
        let f = self.surface_faces() as i64;
        let v = self.surface_vertices().len() as i64;
        // Lattice edges from v to v + e_a carry surface when the 4 cubes around them are
        // not all equal.
        let mut edges: HashMap<(IVec3, usize), ()> = HashMap::new();
        for v0 in self.lattice_vertices() {
            for a in 0..3 {
                let (b, c) = ((a + 1) % 3, (a + 2) % 3);
                let mut states = [false; 4];
                for (k, st) in states.iter_mut().enumerate() {
                    let mut cube = v0;
                    cube[b] -= (k & 1) as i32;
                    cube[c] -= (k >> 1) as i32;
                    *st = self.contains(cube);
                }
                if states.iter().any(|&s| s != states[0]) {
                    edges.insert((v0, a), ());
                }
            }
        }
        // Edges whose start vertex has no cube around it are missed above only when all
        // four cubes are outside, which carries no surface.
        v - edges.len() as i64 + f
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::{Class, Unsupported};

    fn bar() -> Polycube {
        Polycube::new([IVec3::ZERO, IVec3::X])
    }

    #[test]
    fn single_cube_has_eight_corners() {
        let p = Polycube::new([IVec3::ZERO]);
        let sv = p.surface_vertices();
        assert_eq!(sv.len(), 8);
        for (_, k) in sv {
            match k {
                VertexKind::Supported(c) => assert_eq!(c.class, Class::Corner),
                _ => panic!("{k:?}"),
            }
        }
        assert_eq!(p.surface_faces(), 6);
        assert_eq!(p.euler_characteristic(), 2);
        assert!(p.validate().is_ok());
    }

    #[test]
    fn bar_and_torus_euler() {
        assert_eq!(bar().euler_characteristic(), 2);
        assert_eq!(bar().surface_faces(), 10);
        // A 3×3 ring of cubes with the middle missing: genus 1.
        let ring = Polycube::new(
            (0..3).flat_map(|x| (0..3).map(move |y| IVec3::new(x, y, 0))).filter(|c| *c != IVec3::new(1, 1, 0)),
        );
        assert!(ring.validate().is_ok());
        assert_eq!(ring.euler_characteristic(), 0);
    }

    #[test]
    fn surface_mesh_is_closed_and_rebuilds_the_polycube() {
        // A U: not star-shaped, concave creases, saddles and concave corners.
        let u = Polycube::new(
            (0..4)
                .flat_map(|x| (0..3).flat_map(move |y| (0..2).map(move |z| IVec3::new(x, y, z))))
                .filter(|c| !(c.x >= 1 && c.x <= 2 && c.y >= 1)),
        );
        u.validate().unwrap();
        let m = u.surface_mesh();
        let topo = crate::build::mesh_topology(&m.positions, &m.triangles).unwrap();
        assert_eq!(topo.euler, 2);
        assert_eq!(m.triangles.len(), 2 * u.surface_faces());
        let vol: f32 = m
            .triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| m.positions[i as usize]);
                a.dot(b.cross(c)) / 6.0
            })
            .sum();
        assert!((vol - u.len() as f32).abs() < 1e-4, "{vol}");
        // Voxelizing it at its own resolution gives it back (up to a shift).
        let fit = crate::build::build(&m.positions, &m.triangles, &crate::build::BuildOptions { cells: 4 }).unwrap();
        assert_eq!(fit.polycube.len(), u.len());
        assert_eq!(fit.report.max_distance, 0.0);
        let (lo, _) = fit.polycube.bounds().unwrap();
        for c in u.cubes() {
            assert!(fit.polycube.contains(c + lo));
        }
    }

    #[test]
    fn edge_touching_cubes_are_reported() {
        let p = Polycube::new([IVec3::ZERO, IVec3::new(1, 1, 0)]);
        match p.validate() {
            Err(PolycubeError::UnsupportedVertices(v)) => {
                assert_eq!(v.len(), 2);
                assert!(v.iter().all(|(_, u)| *u == Unsupported::NonManifold));
            }
            other => panic!("{other:?}"),
        }
        let q = Polycube::new([IVec3::ZERO, IVec3::new(2, 0, 0)]);
        assert_eq!(q.validate(), Err(PolycubeError::Disconnected(2)));
        assert_eq!(Polycube::default().validate(), Err(PolycubeError::Empty));
    }

    #[test]
    fn tripod_is_a_supported_six_quarter_vertex() {
        // A cube and its three positive neighbours meet at vertex (1,1,1) as a tripod.
        let p = Polycube::new([IVec3::ZERO, IVec3::X, IVec3::Y, IVec3::Z]);
        assert!(p.validate().is_ok());
        assert_eq!(p.vertex_config(IVec3::ONE).map(|c| c.class), Some(Class::Tripod));
    }
}
