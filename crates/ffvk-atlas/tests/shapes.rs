//! Chart shapes that pack: long strips are cut so that no chart
//! dictates the layout's size, and few charts try several packing orders.

mod common;

use common::assert_valid;
use ffvk_atlas::{generate, io::RawMesh, mesh::Mesh, metrics::score, Options};
use std::collections::HashMap;

/// Welds a triangle soup by exact coordinates.
fn weld(soup: &[[[f64; 3]; 3]]) -> RawMesh {
    let mut idx: HashMap<[u64; 3], u32> = HashMap::new();
    let (mut positions, mut triangles) = (Vec::new(), Vec::new());
    for t in soup {
        triangles.push(t.map(|p| {
            *idx.entry(p.map(f64::to_bits)).or_insert_with(|| {
                positions.push(p);
                positions.len() as u32 - 1
            })
        }));
    }
    let n = triangles.len();
    RawMesh { positions, triangles, uvs: Vec::new(), uv_triangles: vec![None; n] }
}

/// An L-shaped prism: seven unit cells (an arm of four along x, one of three
/// more along y), `h` tall, two quads per cell side.  Its walls unfold
/// isometrically into one 32:1 strip.
fn l_prism(h: f64) -> RawMesh {
    let cells = [(0, 0), (1, 0), (2, 0), (3, 0), (0, 1), (0, 2), (0, 3)];
    let has = |x: i32, y: i32| cells.contains(&(x, y));
    let mut soup = Vec::new();
    let quad = |soup: &mut Vec<[[f64; 3]; 3]>, a: [f64; 3], b: [f64; 3], c: [f64; 3], d: [f64; 3]| {
        soup.push([a, b, c]);
        soup.push([a, c, d]);
    };
    for &(x, y) in &cells {
        for i in 0..2 {
            for j in 0..2 {
                let (x0, y0) = (x as f64 + i as f64 * 0.5, y as f64 + j as f64 * 0.5);
                let (x1, y1) = (x0 + 0.5, y0 + 0.5);
                quad(&mut soup, [x0, y0, h], [x1, y0, h], [x1, y1, h], [x0, y1, h]);
                quad(&mut soup, [x0, y0, 0.0], [x0, y1, 0.0], [x1, y1, 0.0], [x1, y0, 0.0]);
            }
        }
        let (fx, fy) = (x as f64, y as f64);
        let walls = [
            ((1, 0), [fx + 1.0, fy], [fx + 1.0, fy + 1.0]),
            ((-1, 0), [fx, fy + 1.0], [fx, fy]),
            ((0, 1), [fx + 1.0, fy + 1.0], [fx, fy + 1.0]),
            ((0, -1), [fx, fy], [fx + 1.0, fy]),
        ];
        for ((dx, dy), e0, e1) in walls {
            if has(x + dx, y + dy) {
                continue;
            }
            for i in 0..2 {
                let p = |s: f64| [e0[0] + (e1[0] - e0[0]) * s, e0[1] + (e1[1] - e0[1]) * s];
                let (p0, p1) = (p(i as f64 * 0.5), p((i + 1) as f64 * 0.5));
                quad(&mut soup, [p0[0], p0[1], 0.0], [p1[0], p1[1], 0.0], [p1[0], p1[1], h], [p0[0], p0[1], h]);
            }
        }
    }
    weld(&soup)
}

/// Torus with major radius 1 and minor radius `r`.
fn torus(r: f64, n: u32, m: u32) -> RawMesh {
    use std::f64::consts::TAU;
    let mut soup = Vec::new();
    let p = |i: u32, j: u32| {
        let (a, b) = (TAU * (i % n) as f64 / n as f64, TAU * (j % m) as f64 / m as f64);
        [(1.0 + r * b.cos()) * a.cos(), (1.0 + r * b.cos()) * a.sin(), r * b.sin()]
    };
    for i in 0..n {
        for j in 0..m {
            soup.push([p(i, j), p(i + 1, j), p(i + 1, j + 1)]);
            soup.push([p(i, j), p(i + 1, j + 1), p(i, j + 1)]);
        }
    }
    weld(&soup)
}

/// Utilization, metrics and the longest side of any chart's UV bounding box.
fn run(raw: &RawMesh, padding: u32) -> (ffvk_atlas::metrics::Metrics, f64) {
    let mesh = Mesh::new(raw).expect("valid mesh");
    let opt = Options { resolution: 512, padding, ..Options::default() };
    let atlas = generate(&mesh, &opt).expect("atlas");
    let m = score(&mesh.positions, &mesh.triangles, &atlas.corner_uv, 512).unwrap();
    let mut boxes: HashMap<u32, [f64; 4]> = HashMap::new();
    for (uv, &c) in atlas.corner_uv.iter().zip(&atlas.face_chart) {
        let b = boxes.entry(c).or_insert([f64::MAX, f64::MAX, f64::MIN, f64::MIN]);
        for p in uv {
            *b = [b[0].min(p[0]), b[1].min(p[1]), b[2].max(p[0]), b[3].max(p[1])];
        }
    }
    let long = boxes.values().map(|b| (b[2] - b[0]).max(b[3] - b[1])).fold(0.0, f64::max);
    (m, long)
}

#[test]
fn l_prism_walls_are_cut_and_the_square_is_used() {
    // Before: the walls were one 30:1 strip across the whole width, the
    // layout was sized to it, utilization 0.09 (xatlas 0.59 at padding 0).
    for pad in [0, 2] {
        let (m, long) = run(&l_prism(0.5), pad);
        assert_valid(&m, "L prism");
        assert!(m.utilization >= 0.65, "padding {pad}: {m:?}");
        assert!(long < 0.75, "padding {pad}: a chart spans {long} of the atlas");
        assert!(m.stretch_l2 < 1.005, "{m:?}");
    }
}

#[test]
fn thin_torus_tubes_are_split_into_pieces() {
    // The tube of a thin torus (r = 0.05) unrolls into rings and strips
    // longer than the atlas side: before, utilization 0.22 (xatlas 0.18).
    let (m, long) = run(&torus(0.05, 64, 32), 0);
    assert_valid(&m, "thin torus");
    assert!(m.utilization >= 0.5, "{m:?}");
    assert!(long < 0.75, "a chart spans {long} of the atlas");
}

#[test]
fn slivers_do_not_set_the_linf_stretch() {
    // regr01 and spider (assimp-testmodels) have thin triangles that the
    // flattening of their merged charts squeezed: L∞ 9.2 and 3.1 before
    // (xatlas: 2.0 and 1.5).  Such faces now leave their chart.
    let root = std::path::Path::new("/usr/share/assimp/models");
    for rel in ["OBJ/regr01.obj", "OBJ/spider.obj"] {
        let path = root.join(rel);
        if !path.exists() {
            eprintln!("note: {} missing (apt-get install assimp-testmodels); skipped", path.display());
            continue;
        }
        let raw = ffvk_atlas::io::read_mesh(&path).expect("readable");
        let (m, _) = run(&raw, 0);
        assert_valid(&m, rel);
        assert!(m.stretch_linf <= 2.0, "{rel}: {m:?}");
        assert!(m.stretch_l2 < 1.01, "{rel}: {m:?}");
    }
}

#[test]
fn a_single_triangle_is_turned_to_fit_the_square() {
    // assimp's STL/triangle.stl (base 2, height 2): only the minimum-
    // rectangle angle (+ k·90°) gave 0.367 (xatlas: 0.40); eight base
    // angles are tried.
    let raw = weld(&[[[1.0, 1.0, 0.0], [-1.0, 1.0, 0.0], [0.0, -1.0, 0.0]]]);
    let (m, _) = run(&raw, 0);
    assert_valid(&m, "triangle");
    assert!(m.utilization >= 0.42, "{m:?}");
}

/// Surface of revolution of a polyline of (radius, z) points around z with
/// `n` sides; points of radius 0 are poles (fans).
fn revolve(profile: &[(f64, f64)], n: u32) -> RawMesh {
    use std::f64::consts::TAU;
    // Exact welding needs the same bits for the same point: angle k of n
    // is computed one way only.
    let ring = |p: (f64, f64), i: u32| {
        let a = TAU * (i % n) as f64 / n as f64;
        if p.0 == 0.0 {
            [0.0, 0.0, p.1]
        } else {
            [p.0 * a.cos(), p.0 * a.sin(), p.1]
        }
    };
    let mut soup = Vec::new();
    for w in profile.windows(2) {
        let (p, q) = (w[0], w[1]);
        for i in 0..n {
            let (a, b, c, d) = (ring(p, i), ring(p, i + 1), ring(q, i + 1), ring(q, i));
            if p.0 > 0.0 {
                soup.push([a, b, c]);
            }
            if q.0 > 0.0 {
                soup.push([a, c, d]);
            }
        }
    }
    weld(&soup)
}

#[test]
fn few_similar_charts_are_cut_until_they_tile_the_square() {
    // A capped 16-gon cylinder (h 2: three 2.1 × 2 side squares and two
    // caps) left a quarter of the square empty in every order and
    // rotation: 0.56 (xatlas 0.70).  A flat ring was two crescents: 0.59
    // (xatlas 0.59, one ring).  Halving the largest charts, checked by a
    // packing probe, lets them tile.
    let mut cyl = vec![(0.0, 2.0)];
    cyl.extend((0..=5).map(|k| (1.0, 2.0 * (1.0 - k as f64 / 5.0))));
    cyl.push((0.0, 0.0));
    let ring: Vec<(f64, f64)> = (0..=4).map(|k| (0.5 + 0.5 * k as f64 / 4.0, 0.0)).collect();
    for (what, raw, min) in [("capped cylinder", revolve(&cyl, 16), 0.68), ("annulus", revolve(&ring, 64), 0.62)] {
        for pad in [0, 2] {
            let (m, _) = run(&raw, pad);
            assert_valid(&m, what);
            assert!(m.utilization >= min, "{what}, padding {pad}: {m:?}");
            assert!(m.stretch_l2 < 1.005, "{what}: {m:?}");
        }
    }
}

#[test]
fn two_small_charts_are_turned_too() {
    // assimp's STL/triangle_with_two_solids.stl: two triangles, 0.23 at
    // padding 2 (xatlas 0.243) when only a single chart tried eight base
    // angles.
    let raw = weld(&[
        [[1.0, 1.0, 0.0], [-1.0, 1.0, 0.0], [0.0, -1.0, 0.0]],
        [[3.0, 3.0, 0.0], [2.0, 3.0, 0.0], [0.0, 2.0, 0.0]],
    ]);
    for pad in [0, 2] {
        let (m, _) = run(&raw, pad);
        assert_valid(&m, "two triangles");
        assert!(m.utilization >= 0.3, "padding {pad}: {m:?}");
    }
}

#[test]
fn an_overflowing_stretch_is_retried_smaller() {
    // assimp's OBJ/empty_mat.obj at padding 2: the best layout leaves 9 %
    // of the rows empty and stretching it into them overflowed by 4 rows
    // (1,028 of 1,024), so no stretch was used: 0.620, xatlas 0.662.  A
    // smaller stretch is now tried after an overflow: 0.678.
    let path = std::path::Path::new("/usr/share/assimp/models/OBJ/empty_mat.obj");
    if !path.exists() {
        eprintln!("note: {} missing (apt-get install assimp-testmodels); skipped", path.display());
        return;
    }
    let raw = ffvk_atlas::io::read_mesh(path).expect("readable");
    let mesh = Mesh::new(&raw).expect("valid mesh");
    let opt = Options { resolution: 1024, padding: 2, ..Options::default() };
    let atlas = generate(&mesh, &opt).expect("atlas");
    let m = score(&mesh.positions, &mesh.triangles, &atlas.corner_uv, 1024).unwrap();
    assert_valid(&m, "empty_mat");
    assert!(atlas.aspect > 1.02 && atlas.aspect <= 1.1, "stretch {}", atlas.aspect);
    assert!(m.utilization >= 0.665, "{m:?}");
}
