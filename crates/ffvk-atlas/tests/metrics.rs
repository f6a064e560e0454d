//! Metrics on hand-made layouts with known answers.

use ffvk_atlas::metrics::{interiors_intersect, score};

/// Unit square in the z = 0 plane as two CCW triangles.
fn square() -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    (vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]], vec![[0, 1, 2], [0, 2, 3]])
}

fn map(p: &[[f64; 3]], t: &[[u32; 3]], f: impl Fn([f64; 3]) -> [f64; 2]) -> Vec<[[f64; 2]; 3]> {
    t.iter().map(|t| t.map(|v| f(p[v as usize]))).collect()
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-9
}

#[test]
fn isometric_unit_square_is_optimal() {
    let (p, t) = square();
    let m = score(&p, &t, &map(&p, &t, |q| [q[0], q[1]]), 64).unwrap();
    assert!(close(m.stretch_l2, 1.0) && close(m.stretch_linf, 1.0), "{m:?}");
    assert!(close(m.angle_distortion_deg, 0.0));
    assert!(close(m.utilization, 1.0), "{m:?}");
    assert_eq!((m.charts, m.overlaps, m.flips, m.mirrored_charts), (1, 0, 0, 0));
    assert!(close(m.seam_fraction, 0.0));
}

#[test]
fn uniform_scale_is_still_optimal_and_utilization_counts_centres() {
    let (p, t) = square();
    let m = score(&p, &t, &map(&p, &t, |q| [0.5 * q[0], 0.5 * q[1]]), 64).unwrap();
    assert!(close(m.stretch_l2, 1.0), "{m:?}");
    assert!(close(m.utilization, 0.25), "{m:?}");
}

#[test]
fn anisotropic_scale_has_known_stretch() {
    // u = x/2, v = y: the texture→surface Jacobian has singular values 2, 1;
    // L2 = sqrt((4+1)/2) · sqrt(A_uv/A_3d) = sqrt(5/4), L∞ = 2 · sqrt(1/2).
    let (p, t) = square();
    let m = score(&p, &t, &map(&p, &t, |q| [0.5 * q[0], q[1]]), 64).unwrap();
    assert!(close(m.stretch_l2, (1.25f64).sqrt()), "{m:?}");
    assert!(close(m.stretch_linf, 2.0f64.sqrt()), "{m:?}");
    assert!(m.angle_distortion_deg > 1.0);
}

#[test]
fn mirrored_chart_is_detected_not_counted_as_flips() {
    let (p, t) = square();
    let m = score(&p, &t, &map(&p, &t, |q| [1.0 - q[0], q[1]]), 64).unwrap();
    assert_eq!((m.mirrored_charts, m.flips), (1, 0), "{m:?}");
    assert!(close(m.stretch_l2, 1.0));
}

#[test]
fn flipped_triangle_is_detected() {
    let (p, t) = square();
    // Corner 2 of the first triangle moved across the shared diagonal.
    let mut uv = map(&p, &t, |q| [q[0], q[1]]);
    uv[0][2] = [-0.3, 0.8];
    uv[1][1] = [-0.3, 0.8];
    let m = score(&p, &t, &uv, 64).unwrap();
    assert_eq!(m.flips, 1, "{m:?}");
    assert_eq!(m.overlaps, 1, "{m:?}");
}

#[test]
fn overlapping_triangles_are_detected() {
    let (p, t) = square();
    // Both triangles mapped onto the same UV triangle: separate charts.
    let uv = vec![[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]], [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]]];
    let m = score(&p, &t, &uv, 64).unwrap();
    assert_eq!(m.overlaps, 1, "{m:?}");
    assert_eq!(m.charts, 2);
    // A seam along the diagonal: sqrt(2) / (4 + sqrt(2)).
    let diag = 2.0f64.sqrt();
    assert!(close(m.seam_fraction, diag / (4.0 + diag)), "{m:?}");
}

#[test]
fn touching_triangles_do_not_overlap() {
    let a = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]];
    let b = [[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
    assert!(!interiors_intersect(&a, &b, 1e-12));
    let c = [[0.5, 0.0], [1.0, 0.5], [0.2, 0.2]];
    assert!(interiors_intersect(&a, &c, 1e-12));
}

#[test]
fn degenerate_triangles_are_skipped() {
    let p = vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
    let t = vec![[0, 1, 3], [0, 1, 2]];
    let uv = vec![[[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]], [[0.0, 0.0], [0.0, 0.0], [0.0, 0.0]]];
    let m = score(&p, &t, &uv, 16).unwrap();
    assert_eq!(m.degenerate_triangles, 1);
    assert_eq!((m.flips, m.collapsed_uv_triangles, m.overlaps), (0, 0, 0));
    assert!(close(m.stretch_l2, 1.0));
}
