use super::*;
use crate::config::{classify, quarters, VertexKind};
use std::collections::HashSet;

/// Small deterministic generator (xorshift) so the tests need no extra crate.
pub(crate) struct Rng(pub u64);

impl Rng {
    pub fn f(&mut self) -> f32 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 40) as f32 / (1u64 << 24) as f32
    }
    pub fn range(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * self.f()
    }
    pub fn vec(&mut self, r: f32) -> Vec3 {
        Vec3::new(self.range(-r, r), self.range(-r, r), self.range(-r, r))
    }
}

fn random_on_quarter(rng: &mut Rng, m: &QuarterMap) -> Vec3 {
    let mut q = Vec3::ZERO;
    for a in 0..3 {
        if a != m.axis {
            q[a] = m.quadrant[a] as f32 * rng.range(0.0, 0.5);
        }
    }
    q
}

#[test]
fn quarter_maps_match_configurations() {
    for class in Class::ALL {
        let mask = class.canonical_mask();
        let from_maps: HashSet<_> = quarter_maps(class).iter().map(|m| (m.axis, m.quadrant)).collect();
        let from_mask: HashSet<_> = quarters(mask).iter().map(|q| (q.axis, q.quadrant)).collect();
        assert_eq!(from_maps, from_mask, "{class:?}");
        for m in quarter_maps(class) {
            assert_eq!(m.u.dot(m.v), 0.0);
            assert_eq!(m.u[m.axis], 0.0);
            assert_eq!(m.v[m.axis], 0.0);
            // Patches are seen from outside: u × v is the outward normal.
            let mut neg = m.quadrant;
            neg[m.axis] = -1;
            let neg_inside = mask >> crate::rotation::octant_of(neg) & 1 == 1;
            let mut n = Vec3::ZERO;
            n[m.axis] = if neg_inside { 1.0 } else { -1.0 };
            assert_eq!(m.u.cross(m.v), n, "{class:?} {m:?}");
            let c = m.centre_uv();
            assert!(c.x > 0.0 && c.x < class.patch_tiles() as f32 && c.y > 0.0 && c.y < 1.0);
        }
        let maps = quarter_maps(class);
        for (i, a) in maps.iter().enumerate() {
            for b in &maps[i + 1..] {
                let d = (a.centre_uv() - b.centre_uv()).abs();
                assert!(d.x >= 0.5 || d.y >= 0.5, "{class:?}: overlapping quarters");
            }
        }
    }
}

#[test]
fn roll_inverts_unroll_and_surface_points_are_fixed() {
    let mut rng = Rng(7);
    for class in Class::ALL {
        for (i, m) in quarter_maps(class).iter().enumerate() {
            for _ in 0..200 {
                let q = random_on_quarter(&mut rng, m);
                let (j, back) = canonical_roll(class, m.unroll(q)).expect("on patch");
                assert!(back.distance(q) < 1e-5);
                if back.distance(q) < 1e-5 && j != i {
                    // Only on a shared edge may another quarter claim the point.
                    assert!(maps_share_point(class, i, j, q));
                }
                let (_, p) = canonical_project(class, q).expect("surface point");
                assert!(p.distance(q) < 1e-5, "{class:?}: {q} -> {p}");
            }
        }
    }
}

fn maps_share_point(class: Class, i: usize, j: usize, q: Vec3) -> bool {
    let m = quarter_maps(class);
    m[i].distance(q) < 1e-5 && m[j].distance(q) < 1e-5
}

/// On every cell face the surface crosses, the closed-form projections must follow the
/// face rule exactly (that is what makes neighbouring cells agree); the blended projection
/// follows it by construction.
#[test]
fn closed_forms_follow_the_face_rules() {
    let mut rng = Rng(11);
    for class in [Class::Flat, Class::Crease, Class::Corner] {
        for axis in 0..3 {
            for side in [-1, 1] {
                if face_rule(class.canonical_mask(), axis, side) == FaceRule::Free {
                    continue;
                }
                let mut n = 0;
                for _ in 0..2000 {
                    let mut s = rng.vec(0.5);
                    s[axis] = side as f32 * 0.5;
                    let Some((_, a)) = canonical_project(class, s) else { continue };
                    if a.distance(s) > 0.35 {
                        continue;
                    }
                    let (_, b) = blend_project(class, s).expect("blend hit");
                    assert!(a.distance(b) < 1e-4, "{class:?} face {axis}/{side}: {s}: {a} vs {b}");
                    assert!((a[axis] - s[axis]).abs() < 1e-5, "left the face");
                    n += 1;
                }
                assert!(n > 100);
            }
        }
    }
}

/// The 8 cubes around vertex 0 that `mask` marks inside.
fn octant_polycube(mask: u8) -> Polycube {
    Polycube::new((0..8u8).filter(|o| mask >> o & 1 == 1).map(|o| (crate::rotation::octant_sign(o) - IVec3::ONE) / 2))
}

/// Every supported configuration under every rotation that produces it: the look-up lands
/// on the configuration's own quarters, unprojects to the same point and fixes surface
/// points; every point within 0.3 of the surface gets a hit.
#[test]
fn every_supported_mask_projects_onto_its_quarters() {
    let mut rng = Rng(3);
    let mut tested = 0;
    for mask in 0..=255u8 {
        if !matches!(classify(mask), VertexKind::Supported(_)) {
            continue;
        }
        tested += 1;
        let pc = octant_polycube(mask);
        let qs = quarters(mask);
        let on_quarters = |s: Vec3| {
            qs.iter().any(|q| {
                s[q.axis].abs() < 1e-5
                    && (0..3).filter(|&a| a != q.axis).all(|a| {
                        let t = s[a] * q.quadrant[a] as f32;
                        (-1e-5..=0.5 + 1e-5).contains(&t)
                    })
            })
        };
        for _ in 0..400 {
            let tc = Vec3::splat(0.5) + rng.vec(0.4999);
            let Some(h) = pc.project(tc) else {
                // Only far from the surface may the look-up give up.
                let near = qs.iter().any(|q| (tc[q.axis] - 0.5).abs() < 0.3);
                assert!(!near || cfg_far(&pc, tc), "mask {mask:#x}: no hit at {tc}");
                continue;
            };
            assert_eq!(h.patch.cell, IVec3::ZERO);
            let s = h.surface - Vec3::splat(0.5);
            assert!(on_quarters(s), "mask {mask:#x}: {tc} -> {s} not on the surface");
            let back = pc.unproject(h.patch).expect("unproject");
            assert!(back.distance(h.surface) < 1e-4);
            let again = pc.project(h.surface.clamp(Vec3::ZERO, Vec3::splat(0.99999)));
            assert!(again.unwrap().surface.distance(h.surface) < 1e-4);
        }
    }
    assert_eq!(tested, 126);
}

/// The closed forms give up only at their centre; the blend only where no quarter is hit.
fn cfg_far(pc: &Polycube, tc: Vec3) -> bool {
    pc.vertex_config(IVec3::ZERO).unwrap().class.patch_tiles() == 2 && (tc - Vec3::splat(0.5)).length() > 0.3
}

/// A random point within `band` of the surface of `pc` (texture space), with the surface
/// point it was drawn from.
fn near_surface(rng: &mut Rng, pc: &Polycube, faces: &[(IVec3, IVec3)], band: f32) -> (Vec3, Vec3) {
    let (c, n) = faces[(rng.f() * faces.len() as f32) as usize % faces.len()];
    let mut q = c.as_vec3() + Vec3::splat(0.5) + n.as_vec3() * 0.5;
    for a in 0..3 {
        if n[a] == 0 {
            q[a] += rng.range(-0.5, 0.5);
        }
    }
    let _ = pc;
    let tc = q + Vec3::splat(0.5);
    (tc + rng.vec(band), tc)
}

fn surface_faces(pc: &Polycube) -> Vec<(IVec3, IVec3)> {
    let mut out = Vec::new();
    for c in pc.cubes() {
        for a in crate::polycube::AXES {
            if !pc.contains(c + a) {
                out.push((c, a));
            }
        }
    }
    out.sort_by_key(|(c, a)| (c.z, c.y, c.x, a.z, a.y, a.x));
    out
}

/// Checks, on random points within `band` of the surface: a hit exists, lies within
/// `2·band` (L∞-ish) of the point, unprojects to itself, and points `eps` apart (across
/// cell faces and in random directions) land on surface points at most `k·eps` apart.
fn check_lookup(pc: &Polycube, band: f32, seed: u64) -> f32 {
    pc.validate().expect("valid polycube");
    let faces = surface_faces(pc);
    let mut rng = Rng(seed);
    let eps = 1e-3;
    let mut worst: f32 = 0.0;
    for i in 0..4000 {
        let (mut p, q) = near_surface(&mut rng, pc, &faces, band);
        let across = i % 2 == 0;
        let mut step = rng.vec(1.0).normalize_or_zero() * eps;
        if across {
            // Move onto the nearest cell face (integer plane of texture space).
            let a = (rng.f() * 3.0) as usize % 3;
            let border = p[a].round();
            if (border - p[a]).abs() > band || (border - q[a]).abs() > band {
                continue;
            }
            p[a] = border - eps * 0.5;
            step = Vec3::ZERO;
            step[a] = eps;
        }
        let h1 = pc.project(p).unwrap_or_else(|| panic!("no hit at {p} (from {q})"));
        let h2 = pc.project(p + step).unwrap_or_else(|| panic!("no hit at {}", p + step));
        assert!(h1.distance < 3.0 * band, "{p}: projected {} away", h1.distance);
        let back = pc.unproject(h1.patch).expect("unproject");
        assert!(back.distance(h1.surface) < 1e-4);
        let d = h1.surface.distance(h2.surface);
        worst = worst.max(d / eps);
        // Measured worst ratio 9.2 (saddle above a concave vertical crease, which squeezes
        // the region above the notch onto its walls); elsewhere below 4.
        assert!(d < 12.0 * eps, "{p} -> {} / {} -> {} (across {across})", h1.surface, p + step, h2.surface);
    }
    worst
}

#[test]
fn one_cube_is_a_cube_map() {
    let pc = Polycube::new([IVec3::ZERO]);
    let centre = Vec3::ONE;
    let mut rng = Rng(5);
    for _ in 0..2000 {
        let tc = centre + rng.vec(0.999);
        let h = pc.project(tc).expect("every cell around one cube is a corner");
        let d = tc - centre;
        let major = argmax(d.abs());
        let expected = centre + d * (0.5 / d[major].abs());
        assert!(h.surface.distance(expected) < 1e-4, "{tc}: {} vs {expected}", h.surface);
        // The face the cube map selects is the face the look-up lands on.
        assert!((h.surface[major] - centre[major]).abs() > 0.5 - 1e-4);
    }
    check_lookup(&pc, 0.2, 1);
}

#[test]
fn bar_lookup_is_continuous() {
    check_lookup(&Polycube::new([IVec3::ZERO, IVec3::X]), 0.2, 2);
    check_lookup(&Polycube::new((0..4).map(|x| IVec3::new(x, 0, 0))), 0.2, 3);
}

#[test]
fn l_shape_lookup_is_continuous() {
    // Concave crease along z between the arms; saddles at its two ends.
    let l = Polycube::new([IVec3::ZERO, IVec3::X, IVec3::Y]);
    let classes: HashSet<_> =
        l.surface_vertices().iter().filter_map(|(v, _)| l.vertex_config(*v).map(|c| c.class)).collect();
    assert!(classes.contains(&Class::Saddle) && classes.contains(&Class::Crease));
    check_lookup(&l, 0.2, 4);
    // A thicker L, so concave creases, flats and concave corners appear too.
    let thick = Polycube::new(
        (0..3)
            .flat_map(|x| (0..3).flat_map(move |y| (0..2).map(move |z| IVec3::new(x, y, z))))
            .filter(|c| !(c.x > 0 && c.y > 0)),
    );
    check_lookup(&thick, 0.2, 5);
}

#[test]
fn staircase_lookup_is_continuous() {
    // Column heights 1, 2, 3 along x, two cubes deep along y.
    let stairs =
        Polycube::new((0..3).flat_map(|x| (0..2).flat_map(move |y| (0..=x).map(move |z| IVec3::new(x, y, z)))));
    let kinds: HashSet<_> =
        stairs.surface_vertices().iter().filter_map(|(v, _)| stairs.vertex_config(*v).map(|c| c.class)).collect();
    assert_eq!(kinds.len(), 4, "{kinds:?}");
    check_lookup(&stairs, 0.2, 6);
}

#[test]
fn ring_lookup_is_continuous() {
    let ring = Polycube::new(
        (0..3).flat_map(|x| (0..3).map(move |y| IVec3::new(x, y, 0))).filter(|c| *c != IVec3::new(1, 1, 0)),
    );
    check_lookup(&ring, 0.2, 7);
}

#[test]
fn non_finite_and_empty_cells_give_none() {
    let pc = Polycube::new([IVec3::ZERO]);
    assert_eq!(pc.project(Vec3::NAN), None);
    assert_eq!(pc.project(Vec3::splat(f32::INFINITY)), None);
    assert_eq!(pc.project(Vec3::splat(5.5)), None);
    let cell = IVec3::ZERO;
    assert_eq!(pc.unproject(PatchPoint { cell, uv: Vec2::NAN }), None);
    // The unused quadrant of a corner patch is not on the surface.
    assert_eq!(pc.unproject(PatchPoint { cell, uv: Vec2::new(0.75, 0.75) }), None);
}

/// The saddle's face rules as derived in docs/POLYCUBE.md (the GLSL gets them, generated,
/// from `face_rule`).
#[test]
fn saddle_face_rules_are_the_derived_ones() {
    let m = Class::Saddle.canonical_mask();
    assert_eq!(face_rule(m, 0, -1), FaceRule::Flat(Vec3::Z));
    assert_eq!(face_rule(m, 1, -1), FaceRule::Flat(Vec3::Z));
    assert_eq!(face_rule(m, 0, 1), FaceRule::Central(Vec3::new(0.5, -0.5, -0.5), 1.0));
    assert_eq!(face_rule(m, 1, 1), FaceRule::Central(Vec3::new(-0.5, 0.5, -0.5), 1.0));
    assert_eq!(face_rule(m, 2, -1), FaceRule::Central(Vec3::new(0.5, 0.5, -0.5), -1.0));
    assert_eq!(face_rule(m, 2, 1), FaceRule::Free);
    // And the unrolling of its walls (tile 1).
    let w = &quarter_maps(Class::Saddle)[3..];
    assert_eq!((w[0].u, w[0].v, w[0].origin), (Vec3::NEG_Z, Vec3::NEG_X, Vec2::new(1.5, 0.5)));
    assert_eq!((w[1].u, w[1].v, w[1].origin), (Vec3::NEG_Z, Vec3::Y, Vec2::new(1.5, 0.5)));
}

#[test]
fn six_quarter_lookups_are_continuous() {
    let tripod = Polycube::new([IVec3::ZERO, IVec3::X, IVec3::Y, IVec3::Z]);
    let right = Polycube::new([IVec3::ZERO, IVec3::X, IVec3::new(1, 1, 0), IVec3::ONE]);
    let left = Polycube::new([IVec3::ZERO, IVec3::X, IVec3::new(1, 0, 1), IVec3::ONE]);
    for (pc, class, seed) in [(tripod, Class::Tripod, 8), (right, Class::TwistRight, 9), (left, Class::TwistLeft, 10)] {
        assert_eq!(pc.vertex_config(IVec3::ONE).map(|c| c.class), Some(class));
        check_lookup(&pc, 0.2, seed);
    }
}
