//! ARAP refinement and quality-driven merging: known-answer cases.

mod common;

use common::sphere;
use ffvk_atlas::arap::{chart_l2, refine};
use ffvk_atlas::charts::ChartOptions;
use ffvk_atlas::io::RawMesh;
use ffvk_atlas::merge::merge_charts;
use ffvk_atlas::mesh::Mesh;
use ffvk_atlas::param::{flatten_faces, parametrize, valid, Mode};

#[test]
fn arap_lowers_stretch_on_a_hemisphere_cap_and_stays_flip_free() {
    let mesh = Mesh::new(&sphere(32, 16, true)).expect("mesh");
    let faces: Vec<u32> = (0..mesh.triangles.len() as u32).collect();
    let chart = flatten_faces(&mesh, &mesh.adj, &faces, Mode::Charts).expect("hemisphere is a disc");
    assert!(valid(&chart.topo, &chart.uv));
    // From the top-down projection (valid but very stretched at the rim),
    // ARAP must lower the stretch a lot and introduce no flip.
    let proj: Vec<[f64; 2]> = chart.topo.pos.iter().map(|p| [p[0], p[1]]).collect();
    assert!(valid(&chart.topo, &proj));
    let before = chart_l2(&chart.topo, &proj);
    let after = refine(&chart.topo, &proj, 8);
    assert!(valid(&chart.topo, &after), "ARAP introduced a flip");
    let after = chart_l2(&chart.topo, &after);
    assert!(after < before - 0.05, "L2 {before} -> {after}");
    // The library's own result (LSCM, then ARAP when it helps) is far below
    // the conformal map of a whole hemisphere (L2 ≈ 1.05).
    assert!(chart_l2(&chart.topo, &chart.uv) < 1.03, "{}", chart_l2(&chart.topo, &chart.uv));
}

/// Two unit squares (each two triangles) folded by 90° along their common
/// edge: a developable surface, so one chart can hold both at no stretch.
fn folded_squares() -> RawMesh {
    let positions =
        vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0], [0.0, 1.0, 1.0], [1.0, 1.0, 1.0]];
    let triangles = vec![[0, 1, 2], [0, 2, 3], [3, 2, 5], [3, 5, 4]];
    let n = triangles.len();
    RawMesh { positions, triangles, uvs: Vec::new(), uv_triangles: vec![None; n] }
}

#[test]
fn merging_removes_the_seam_of_a_developable_fold() {
    let mesh = Mesh::new(&folded_squares()).expect("mesh");
    // Start from one chart per square (what a 60° cone gives).
    let mut charts = parametrize(&mesh, &mesh.adj, vec![0, 1], Mode::Charts);
    charts.extend(parametrize(&mesh, &mesh.adj, vec![2, 3], Mode::Charts));
    assert_eq!(charts.len(), 2);
    let opt = ChartOptions { merge_max_chart_area: 1.0, ..ChartOptions::default() };
    let merged = merge_charts(&mesh, &mesh.adj, charts, Mode::Charts, &opt);
    assert_eq!(merged.len(), 1, "the fold should be unfolded into one chart");
    let c = &merged[0];
    assert!(valid(&c.topo, &c.uv));
    assert!((chart_l2(&c.topo, &c.uv) - 1.0).abs() < 1e-9, "unfolding is isometric");
}

#[test]
fn merging_respects_the_stretch_limit() {
    let mesh = Mesh::new(&folded_squares()).expect("mesh");
    let mut charts = parametrize(&mesh, &mesh.adj, vec![0, 1], Mode::Charts);
    charts.extend(parametrize(&mesh, &mesh.adj, vec![2, 3], Mode::Charts));
    // A limit below 1 forbids every merge.
    let opt = ChartOptions { merge_max_chart_area: 1.0, merge_max_l2: 0.5, ..ChartOptions::default() };
    assert_eq!(merge_charts(&mesh, &mesh.adj, charts, Mode::Charts, &opt).len(), 2);
}
