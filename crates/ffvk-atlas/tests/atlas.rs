//! End-to-end atlases on generated meshes: validity, quality, determinism.

mod common;

use common::{assert_valid, sphere, torus};
use ffvk_atlas::{generate, io, mesh::Mesh, metrics::score, Options};

fn opts(single: bool) -> Options {
    Options { resolution: 256, padding: 2, single_chart: single, ..Options::default() }
}

fn run(raw: &io::RawMesh, single: bool) -> (ffvk_atlas::Atlas, ffvk_atlas::metrics::Metrics, Mesh) {
    let mesh = Mesh::new(raw).expect("valid mesh");
    let atlas = generate(&mesh, &opts(single)).expect("atlas");
    let m = score(&mesh.positions, &mesh.triangles, &atlas.corner_uv, 256).unwrap();
    (atlas, m, mesh)
}

#[test]
fn generated_meshes_are_valid_and_low_stretch() {
    for (name, raw) in
        [("torus", torus(48, 24)), ("sphere", sphere(32, 16, false)), ("hemisphere", sphere(32, 16, true))]
    {
        let (atlas, m, _) = run(&raw, false);
        assert_valid(&m, name);
        assert_eq!(m.charts, atlas.charts, "{name}");
        assert!(m.stretch_l2 < 1.03, "{name}: {m:?}");
        assert!(m.utilization > 0.45, "{name}: {m:?}");
        assert!(m.seam_fraction < 0.15, "{name}: {m:?}");
    }
}

#[test]
fn single_chart_mode_cuts_into_one_disc() {
    // The hemisphere is already a disc; the torus needs a cut graph.
    let (_, m, _) = run(&sphere(32, 16, true), true);
    assert_valid(&m, "hemisphere single");
    assert_eq!(m.charts, 1);
    assert!(m.seam_fraction == 0.0, "{m:?}");
    let (_, m, _) = run(&torus(32, 16), true);
    assert_valid(&m, "torus single");
    assert!(m.charts <= 4, "{m:?}");
}

#[test]
fn output_is_deterministic() {
    let raw = torus(40, 20);
    let a = run(&raw, false);
    let b = run(&raw, false);
    let oa = io::write_obj(&a.2.positions, &a.2.triangles, &a.0.corner_uv);
    let ob = io::write_obj(&b.2.positions, &b.2.triangles, &b.0.corner_uv);
    assert_eq!(oa, ob);
}

#[test]
fn obj_round_trip_keeps_geometry_and_scores_the_same() {
    let raw = sphere(24, 12, false);
    let (atlas, m, mesh) = run(&raw, false);
    let text = io::write_obj(&mesh.positions, &mesh.triangles, &atlas.corner_uv);
    let back = io::parse_mesh(text.as_bytes(), "obj").expect("reparse");
    assert_eq!(back.positions, raw.positions);
    assert_eq!(back.triangles, raw.triangles);
    let uv: Vec<[[f64; 2]; 3]> =
        back.uv_triangles.iter().map(|t| t.expect("vt").map(|i| back.uvs[i as usize])).collect();
    assert_eq!(score(&back.positions, &back.triangles, &uv, 256).unwrap(), m);
}

#[test]
fn degenerate_and_nonmanifold_input_is_handled() {
    let mut raw = sphere(16, 8, true);
    // Zero-area triangle (repeated vertex), a collinear sliver, and a fin
    // making edge 0-1 non-manifold.
    let n = raw.positions.len() as u32;
    raw.positions.push([0.5, 0.5, 3.0]);
    raw.positions.push([0.0, 0.0, 2.0]);
    raw.triangles.push([0, 0, 1]);
    raw.triangles.push([0, 1, n + 1]);
    raw.triangles.push([0, 1, n]);
    raw.uv_triangles = vec![None; raw.triangles.len()];
    let (_, m, mesh) = run(&raw, false);
    assert!(mesh.stats.degenerate_triangles >= 1, "{:?}", mesh.stats);
    assert!(mesh.stats.nonmanifold_edges >= 1, "{:?}", mesh.stats);
    assert_valid(&m, "degenerate");
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    let nan = "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n";
    assert!(matches!(io::parse_mesh(nan.as_bytes(), "obj"), Err(ffvk_atlas::AtlasError::NonFinite(2))));
    assert!(io::parse_mesh(b"", "obj").is_err());
    assert!(io::parse_mesh(b"v 0 0 0\nf 1 2 3\n", "obj").is_err());
    assert!(io::parse_mesh(b"OFF\n999999999999 1 0\n0 0 0\n", "off").is_err());
    assert!(
        io::parse_mesh(b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n1 2", "ply").is_err()
    );
    let flat = "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n";
    let raw = io::parse_mesh(flat.as_bytes(), "obj").expect("parses");
    assert!(Mesh::new(&raw).is_err(), "all-degenerate mesh must be rejected");
    let mesh = Mesh::new(&torus(8, 4)).expect("mesh");
    assert!(generate(&mesh, &Options { resolution: 2, ..Options::default() }).is_err());
}
