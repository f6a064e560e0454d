use super::*;
use crate::shapes::{sphere, torus, TriMesh};

fn signed_volume(m: &TriMesh) -> f32 {
    m.triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| m.positions[i as usize]);
            a.dot(b.cross(c)) / 6.0
        })
        .sum()
}

#[test]
fn test_shapes_are_closed_and_outward() {
    let s = sphere(1.0, 16, 24);
    assert_eq!(mesh_topology(&s.positions, &s.triangles).unwrap().euler, 2);
    assert!((signed_volume(&s) - 4.0 / 3.0 * std::f32::consts::PI).abs() < 0.1);
    let t = torus(1.0, 0.4, 32, 16);
    let topo = mesh_topology(&t.positions, &t.triangles).unwrap();
    assert_eq!((topo.euler, topo.components), (0, 1));
    assert!(signed_volume(&t) > 0.0);
}

fn check_fit(m: &TriMesh, fit: &PolycubeFit) {
    assert!(fit.polycube.validate().is_ok());
    assert_eq!(fit.texcoords.len(), m.positions.len());
    for (&p, &tc) in m.positions.iter().zip(&fit.texcoords) {
        // The coordinate lies on the surface: the look-up maps it to itself.
        let h = fit.polycube.project(tc).expect("coordinate on the surface");
        assert!(h.surface.distance(tc) < 1e-3, "{tc} -> {}", h.surface);
        assert!(tc.distance(fit.to_texture_space(p)) <= fit.report.max_distance + 1e-4);
    }
    assert!(fit.report.max_distance < 1.0, "{:?}", fit.report);
}

#[test]
fn sphere_keeps_genus_zero_at_every_resolution() {
    let m = sphere(1.0, 24, 32);
    for cells in 3..=12 {
        let fit = build(&m.positions, &m.triangles, &BuildOptions { cells }).unwrap();
        assert_eq!(fit.report.euler, 2);
        check_fit(&m, &fit);
    }
}

#[test]
fn torus_keeps_genus_one_or_says_it_cannot() {
    let m = torus(1.0, 0.4, 48, 24);
    let mut kept = Vec::new();
    for cells in 3..=12 {
        match build(&m.positions, &m.triangles, &BuildOptions { cells }) {
            Ok(fit) => {
                assert_eq!(fit.report.euler, 0);
                check_fit(&m, &fit);
                kept.push(cells);
            }
            Err(PolycubeError::GenusMismatch { mesh: 0, polycube }) => {
                assert_ne!(polycube, 0);
                assert!(cells < 6, "fine grids must keep the hole ({cells})");
            }
            Err(e) => panic!("cells {cells}: {e}"),
        }
    }
    assert!(kept.contains(&8) && kept.contains(&12), "{kept:?}");
}

#[test]
fn bad_meshes_are_rejected() {
    let mut m = sphere(1.0, 8, 8);
    m.triangles.pop();
    assert!(matches!(build(&m.positions, &m.triangles, &BuildOptions::default()), Err(PolycubeError::OpenMesh(..))));
    // Two spheres: one mesh, two components.
    let a = sphere(1.0, 8, 8);
    let mut two = a.clone();
    let off = a.positions.len() as u32;
    two.positions.extend(a.positions.iter().map(|p| *p + Vec3::new(5.0, 0.0, 0.0)));
    two.triangles.extend(a.triangles.iter().map(|t| t.map(|i| i + off)));
    assert_eq!(
        build(&two.positions, &two.triangles, &BuildOptions::default()).unwrap_err(),
        PolycubeError::MeshComponents(2)
    );
    // Flipped triangle: inconsistent orientation.
    let mut f = sphere(1.0, 8, 8);
    f.triangles[3].swap(0, 1);
    assert!(matches!(mesh_topology(&f.positions, &f.triangles), Err(PolycubeError::OpenMesh(..))));
    let s = sphere(1.0, 8, 8);
    assert_eq!(
        build(&s.positions, &s.triangles, &BuildOptions { cells: 0 }).unwrap_err(),
        PolycubeError::BadResolution(0)
    );
    assert_eq!(mesh_topology(&s.positions, &[]).unwrap_err(), PolycubeError::BadMesh);
    assert_eq!(mesh_topology(&s.positions, &[[0, 0, 1]]).unwrap_err(), PolycubeError::BadTriangle(0));
    let mut nan = s.clone();
    nan.positions[0].x = f32::NAN;
    assert_eq!(build(&nan.positions, &nan.triangles, &BuildOptions::default()).unwrap_err(), PolycubeError::BadMesh);
}

#[test]
fn repair_fixes_edge_and_vertex_contacts() {
    // Two cubes touching along an edge, and a tripod.
    for cubes in [
        vec![IVec3::ZERO, IVec3::new(1, 1, 0)],
        vec![IVec3::ZERO, IVec3::X, IVec3::Y, IVec3::Z],
        vec![IVec3::ZERO, IVec3::ONE],
    ] {
        let mut pc = Polycube::new(cubes);
        repair(&mut pc).unwrap();
        assert!(pc.unsupported_vertices().is_empty());
    }
}

#[test]
fn surfaces_touching_at_a_vertex_are_rejected() {
    // Two octahedra sharing one apex.
    let oct = |c: Vec3, base: u32| {
        let p = [Vec3::X, Vec3::NEG_X, Vec3::Y, Vec3::NEG_Y, Vec3::Z, Vec3::NEG_Z].map(|d| c + d);
        let t = [[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]];
        (p.to_vec(), t.map(|t| t.map(|i| i + base)).to_vec())
    };
    let (mut p, mut t) = oct(Vec3::ZERO, 0);
    assert_eq!(mesh_topology(&p, &t).unwrap().euler, 2);
    let (p2, t2) = oct(Vec3::new(2.0, 0.0, 0.0), 6);
    p.extend(p2);
    // Glue: the second octahedron's -x vertex (index 7) is the first one's +x vertex (0).
    t.extend(t2.into_iter().map(|t| t.map(|i| if i == 7 { 0 } else { i })));
    assert_eq!(mesh_topology(&p, &t).unwrap_err(), PolycubeError::NonManifoldVertex(0, 2));
}
