//! A 200k-triangle height field (one chart) took 87 s,
//! 84 s of it in the LSCM solve, whose unbounded CG grows as n^1.5. The
//! solve now has a work budget per chart; the atlas must take seconds and
//! keep its quality.

use std::time::Instant;

use ffvk_atlas::{generate, io::RawMesh, mesh::Mesh, metrics::score, param, Options};

/// A `n`×`n`-vertex height field over the unit square.
fn grid(n: u32) -> RawMesh {
    let mut positions = Vec::new();
    for j in 0..n {
        for i in 0..n {
            let (x, y) = (f64::from(i) / f64::from(n - 1), f64::from(j) / f64::from(n - 1));
            positions.push([x, y, 0.1 * (6.0 * x).sin() * (5.0 * y).cos() + 0.05 * (17.0 * x * y).sin()]);
        }
    }
    let mut triangles = Vec::new();
    for j in 0..n - 1 {
        for i in 0..n - 1 {
            let a = j * n + i;
            triangles.push([a, a + 1, a + n + 1]);
            triangles.push([a, a + n + 1, a + n]);
        }
    }
    let nt = triangles.len();
    RawMesh { positions, triangles, uvs: Vec::new(), uv_triangles: vec![None; nt] }
}

#[test]
fn large_height_field_takes_seconds() {
    // 199,712 triangles in optimised builds; a quarter of that in debug ones.
    let n = if cfg!(debug_assertions) { 160 } else { 317 };
    let mesh = Mesh::new(&grid(n)).unwrap();
    let t0 = Instant::now();
    let atlas = generate(&mesh, &Options::default()).unwrap();
    let secs = t0.elapsed().as_secs_f64();
    let m = score(&mesh.positions, &mesh.triangles, &atlas.corner_uv, 1024).unwrap();
    println!("{} triangles: {secs:.1} s, {} charts, L2 {:.4}", mesh.triangles.len(), m.charts, m.stretch_l2);
    assert_eq!((m.overlaps, m.flips), (0, 0), "{m:?}");
    assert!(m.stretch_l2 < 1.01, "{m:?}");
    // Measured 5 s here on a loaded 2-core machine (160 s before); the bound
    // leaves room for slow CI runners, far below the old cost.
    assert!(secs < 45.0, "{secs:.1} s");
}

#[test]
fn lscm_work_is_bounded_per_chart() {
    // Small charts keep the full iteration count; large ones a fixed budget.
    assert_eq!(param::lscm_max_iterations(10), 400);
    assert_eq!(param::lscm_max_iterations(1000), 20_200);
    for nv in [10_000usize, 100_489, 1_000_000, 10_000_000] {
        let it = param::lscm_max_iterations(nv);
        assert!(it >= 200 && (it * nv <= 25_000_000 || it == 200), "{nv}: {it}");
    }
}
