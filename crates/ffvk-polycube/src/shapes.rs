//! Closed test meshes (consistently oriented, outward normals): a UV sphere and a torus.

use glam::Vec3;
use std::f32::consts::TAU;

/// A triangle mesh: positions and counter-clockwise (seen from outside) index triples.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TriMesh {
    /// Vertex positions.
    pub positions: Vec<Vec3>,
    /// Triangles as vertex indices.
    pub triangles: Vec<[u32; 3]>,
}

/// A UV sphere of radius `r` with `rings` latitude bands and `segments` longitudes.
pub fn sphere(r: f32, rings: u32, segments: u32) -> TriMesh {
    let (rings, segments) = (rings.max(2), segments.max(3));
    let mut positions = vec![Vec3::new(0.0, 0.0, -r)];
    for i in 1..rings {
        let theta = std::f32::consts::PI * i as f32 / rings as f32;
        let (z, rho) = (-r * theta.cos(), r * theta.sin());
        for j in 0..segments {
            let phi = TAU * j as f32 / segments as f32;
            positions.push(Vec3::new(rho * phi.cos(), rho * phi.sin(), z));
        }
    }
    positions.push(Vec3::new(0.0, 0.0, r));
    let top = positions.len() as u32 - 1;
    let ring = |i: u32, j: u32| 1 + (i - 1) * segments + j % segments;
    let mut triangles = Vec::new();
    for j in 0..segments {
        triangles.push([0, ring(1, j + 1), ring(1, j)]);
        triangles.push([top, ring(rings - 1, j), ring(rings - 1, j + 1)]);
    }
    for i in 1..rings - 1 {
        for j in 0..segments {
            let (a, b, c, d) = (ring(i, j), ring(i, j + 1), ring(i + 1, j), ring(i + 1, j + 1));
            triangles.push([a, b, d]);
            triangles.push([a, d, c]);
        }
    }
    TriMesh { positions, triangles }
}

/// A torus around the z axis: tube centre radius `big`, tube radius `small`.
pub fn torus(big: f32, small: f32, rings: u32, segments: u32) -> TriMesh {
    let (rings, segments) = (rings.max(3), segments.max(3));
    let mut positions = Vec::new();
    for i in 0..rings {
        let phi = TAU * i as f32 / rings as f32;
        for j in 0..segments {
            let theta = TAU * j as f32 / segments as f32;
            let rho = big + small * theta.cos();
            positions.push(Vec3::new(rho * phi.cos(), rho * phi.sin(), small * theta.sin()));
        }
    }
    let id = |i: u32, j: u32| (i % rings) * segments + j % segments;
    let mut triangles = Vec::new();
    for i in 0..rings {
        for j in 0..segments {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i, j + 1), id(i + 1, j + 1));
            triangles.push([a, b, d]);
            triangles.push([a, d, c]);
        }
    }
    TriMesh { positions, triangles }
}
