//! Shared test helpers: procedural meshes and output checks.
#![allow(dead_code)]

use ffvk_atlas::io::RawMesh;
use ffvk_atlas::metrics::Metrics;
use std::f64::consts::{PI, TAU};

fn raw(positions: Vec<[f64; 3]>, triangles: Vec<[u32; 3]>) -> RawMesh {
    let n = triangles.len();
    RawMesh { positions, triangles, uvs: Vec::new(), uv_triangles: vec![None; n] }
}

/// Torus with major radius 1, minor 0.35 (closed, genus 1).
pub fn torus(n: u32, m: u32) -> RawMesh {
    let (big, small) = (1.0, 0.35);
    let mut p = Vec::new();
    for i in 0..n {
        for j in 0..m {
            let (a, b) = (TAU * i as f64 / n as f64, TAU * j as f64 / m as f64);
            p.push([(big + small * b.cos()) * a.cos(), (big + small * b.cos()) * a.sin(), small * b.sin()]);
        }
    }
    let mut t = Vec::new();
    for i in 0..n {
        for j in 0..m {
            let a = i * m + j;
            let b = ((i + 1) % n) * m + j;
            let c = ((i + 1) % n) * m + (j + 1) % m;
            let d = i * m + (j + 1) % m;
            t.push([a, b, c]);
            t.push([a, c, d]);
        }
    }
    raw(p, t)
}

/// UV sphere (closed) or its upper half (open disc), outward normals.
pub fn sphere(n: u32, m: u32, hemi: bool) -> RawMesh {
    let rows = if hemi { m / 2 } else { m - 1 };
    let mut p = vec![[0.0, 0.0, 1.0]];
    for j in 1..=rows {
        let th = PI * j as f64 / m as f64;
        for i in 0..n {
            let ph = TAU * i as f64 / n as f64;
            p.push([th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos()]);
        }
    }
    let mut t: Vec<[u32; 3]> = (0..n).map(|i| [0, 1 + i, 1 + (i + 1) % n]).collect();
    for j in 0..rows - 1 {
        for i in 0..n {
            let a = 1 + j * n + i;
            let b = 1 + j * n + (i + 1) % n;
            t.push([a, a + n, b + n]);
            t.push([a, b + n, b]);
        }
    }
    if !hemi {
        let s = p.len() as u32;
        p.push([0.0, 0.0, -1.0]);
        let base = 1 + (rows - 1) * n;
        for i in 0..n {
            t.push([base + i, s, base + (i + 1) % n]);
        }
    }
    raw(p, t)
}

/// Asserts the hard guarantees of an atlas.
pub fn assert_valid(m: &Metrics, what: &str) {
    assert_eq!(m.overlaps, 0, "{what}: overlaps {m:?}");
    assert_eq!(m.flips, 0, "{what}: flips {m:?}");
    assert_eq!(m.mirrored_charts, 0, "{what}: mirrored {m:?}");
    assert_eq!(m.out_of_range_triangles, 0, "{what}: out of range {m:?}");
    assert_eq!(m.collapsed_uv_triangles, 0, "{what}: collapsed {m:?}");
}
