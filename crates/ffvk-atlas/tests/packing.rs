//! Packing guarantees checked on the output UVs: chart footprints keep the
//! padding apart, the layout stretch stays within its limit (and is off when
//! asked), and the cube fills its square past the 2/3 bound of one texel
//! density.

mod common;

use common::{assert_valid, sphere, torus};
use ffvk_atlas::{generate, io, mesh::Mesh, metrics::score, raster::conservative, Atlas, Options};

/// Conservative footprint of every chart at resolution `n`; panics if two
/// charts come closer than `pad` texels (Chebyshev) or share a texel.
fn assert_gutters(atlas: &Atlas, n: u32, pad: i64, name: &str) {
    let n = n as i64;
    let mut label = vec![u32::MAX; (n * n) as usize];
    for (f, uv) in atlas.corner_uv.iter().enumerate() {
        let c = atlas.face_chart[f];
        if c == u32::MAX {
            continue;
        }
        conservative(uv.map(|p| [p[0] * n as f64, p[1] * n as f64]), n, n, |x, y| {
            let l = &mut label[(y * n + x) as usize];
            assert!(*l == u32::MAX || *l == c, "{name}: charts {} and {c} share texel ({x}, {y})", *l);
            *l = c;
        });
    }
    for y in 0..n {
        for x in 0..n {
            let a = label[(y * n + x) as usize];
            if a == u32::MAX {
                continue;
            }
            for ny in (y - pad).max(0)..=(y + pad).min(n - 1) {
                for nx in (x - pad).max(0)..=(x + pad).min(n - 1) {
                    let b = label[(ny * n + nx) as usize];
                    assert!(b == u32::MAX || b == a, "{name}: charts {a} and {b} closer than {pad} at ({x}, {y})");
                }
            }
        }
    }
}

fn cube() -> io::RawMesh {
    let text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n\
                f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
    io::parse_mesh(text.as_bytes(), "obj").expect("cube")
}

#[test]
fn footprints_keep_the_padding_apart() {
    for (name, raw, pad) in [
        ("torus p2", torus(48, 24), 2),
        ("sphere p4", sphere(32, 16, false), 4),
        ("torus p0", torus(32, 16), 0),
        ("cube p3", cube(), 3),
    ] {
        let mesh = Mesh::new(&raw).expect("mesh");
        let opt = Options { resolution: 256, padding: pad, ..Options::default() };
        let atlas = generate(&mesh, &opt).expect("atlas");
        assert_gutters(&atlas, 256, pad as i64, name);
    }
}

#[test]
fn layout_stretch_is_bounded_and_can_be_switched_off() {
    let mesh = Mesh::new(&cube()).expect("mesh");
    let stretched = generate(&mesh, &Options::default()).expect("atlas");
    assert!((1.0..=1.1 + 1e-12).contains(&stretched.aspect), "{}", stretched.aspect);
    let m = score(&mesh.positions, &mesh.triangles, &stretched.corner_uv, 1024).unwrap();
    assert_valid(&m, "cube");
    // One texel density caps six unit squares in a square at 2/3; the
    // stretch (≤ 10 %) gets past it at a small, bounded L2 cost:
    // √((k + 1/k) / 2) ≤ 1.0023 for k ≤ 1.1.
    assert!(m.utilization > 0.69, "{m:?}");
    assert!(m.stretch_l2 <= 1.0023 + 1e-4, "{m:?}");
    let square = generate(&mesh, &Options { max_aspect: 1.0, ..Options::default() }).expect("atlas");
    assert_eq!(square.aspect, 1.0);
    let m = score(&mesh.positions, &mesh.triangles, &square.corner_uv, 1024).unwrap();
    assert!(m.stretch_l2 < 1.0 + 1e-9, "{m:?}");
    assert!(m.utilization > 0.6, "{m:?}");
    assert!(generate(&mesh, &Options { max_aspect: 0.5, ..Options::default() }).is_err());
}

#[test]
fn a_long_thin_chart_packs_without_huge_allocations() {
    // 400 × 0.01 strip: at the area-based first guess its footprint would be
    // hundreds of thousands of texels long; the packer must back off to a
    // density where it fits instead of rasterizing it.
    let mut text = String::new();
    for i in 0..=400 {
        text += &format!("v {i} 0 0\nv {i} 0.01 0\n");
    }
    for i in 0..400 {
        let (a, b) = (2 * i + 1, 2 * i + 2);
        text += &format!("f {a} {} {} {b}\n", a + 2, b + 2);
    }
    let raw = io::parse_mesh(text.as_bytes(), "obj").expect("strip");
    let mesh = Mesh::new(&raw).expect("mesh");
    let atlas = generate(&mesh, &Options { resolution: 256, ..Options::default() }).expect("atlas");
    let m = score(&mesh.positions, &mesh.triangles, &atlas.corner_uv, 256).unwrap();
    assert_valid(&m, "strip");
    assert_gutters(&atlas, 256, 2, "strip");
}
