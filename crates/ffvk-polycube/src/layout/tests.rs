use super::*;
use crate::config::Class;
use crate::rotation::Rotation;
use std::collections::HashSet;

fn l_shape() -> Polycube {
    Polycube::new([IVec3::ZERO, IVec3::X, IVec3::Y])
}

fn stairs() -> Polycube {
    Polycube::new((0..3).flat_map(|x| (0..2).flat_map(move |y| (0..=x).map(move |z| IVec3::new(x, y, z)))))
}

#[test]
fn one_cube_layout_and_index() {
    let pc = Polycube::new([IVec3::ZERO]);
    let l = TileLayout::new(&pc, LayoutOptions { tile: 8, gutter: 1 }).unwrap();
    assert_eq!(l.patches.len(), 8);
    assert_eq!(l.index.dims, UVec3::splat(2));
    assert_eq!(l.size, UVec2::new(3 * 10, 3 * 10));
    for t in &l.index.texels {
        assert_eq!(t[3], Class::Corner as u16 + 1);
        assert!(Rotation::from_code(t[2] as u8).is_some());
    }
}

#[test]
fn slots_are_disjoint_and_index_decodes() {
    for pc in [l_shape(), stairs()] {
        let l = TileLayout::new(&pc, LayoutOptions::default()).unwrap();
        let mut used = HashSet::new();
        let per_row = l.size.x / l.pitch();
        for p in &l.patches {
            for k in 0..p.config.class.patch_tiles() {
                assert!(used.insert(p.slot + UVec2::new(k, 0)), "slot reused");
                assert!(p.slot.x + k < per_row);
            }
            let c = (p.cell - l.index.origin).as_uvec3();
            let t = l.index.texels[(c.x + l.index.dims.x * (c.y + l.index.dims.y * c.z)) as usize];
            assert_eq!((t[0] as u32, t[1] as u32), (p.slot.x, p.slot.y));
            assert_eq!(Rotation::from_code(t[2] as u8), Some(p.config.rotation));
            assert_eq!(Class::from_index(t[3] as u8 - 1), Some(p.config.class));
        }
        assert!(l.patches.iter().any(|p| p.config.class == Class::Saddle) || pc.len() == 3);
    }
}

#[test]
fn texels_show_the_points_that_map_to_them() {
    let pc = stairs();
    let l = TileLayout::new(&pc, LayoutOptions { tile: 16, gutter: 2 }).unwrap();
    let s = 16.0;
    let mut rng = crate::project::tests::Rng(9);
    for _ in 0..2000 {
        let tc = Vec3::new(rng.range(0.0, 4.0), rng.range(0.0, 3.0), rng.range(0.0, 4.0));
        let Some(h) = pc.project(tc) else { continue };
        let t = l.texel_of(h.patch).unwrap();
        let uv = l.atlas_uv(h.patch).unwrap();
        assert!(uv.cmpge(Vec2::ZERO).all() && uv.cmple(Vec2::ONE).all());
        let texel = t.floor().as_uvec2();
        let p = l.texel_point(&pc, texel).expect("texel of a tile");
        assert!(p.distance(h.surface) < 1.5 / s, "{tc}: {} vs {p}", h.surface);
    }
}

/// Texels (in texels) from texel `t`'s centre to the nearest quarter facelet of its tile.
fn texels_off_surface(l: &TileLayout, t: UVec2) -> f32 {
    let (i, k, p) = l.texel_patch(t).unwrap();
    quarter_maps(l.patches[i].config.class)
        .iter()
        .filter(|m| m.centre_uv().x.floor() as u32 == k)
        .map(|m| {
            let d = ((p.uv - m.centre_uv()).abs() - Vec2::splat(0.25)).max(Vec2::ZERO);
            d.length() * l.options.tile as f32
        })
        .fold(f32::MAX, f32::min)
}

/// Every gutter texel (within the gutter width of a quarter) and every texel of an unused
/// quadrant next to a quarter continues the surface: about one texel (in 3D) away from its
/// neighbours. Farther into an unused quadrant the cone's angle deficit (corner) or excess
/// (saddle, 6 quarters) must tear somewhere.
#[test]
fn gutters_continue_the_neighbouring_facelets() {
    let tripod = Polycube::new([IVec3::ZERO, IVec3::X, IVec3::Y, IVec3::Z]);
    let twist = Polycube::new([IVec3::ZERO, IVec3::X, IVec3::new(1, 1, 0), IVec3::ONE]);
    for pc in [Polycube::new([IVec3::ZERO]), l_shape(), stairs(), tripod, twist] {
        let opts = LayoutOptions { tile: 16, gutter: 3 };
        let l = TileLayout::new(&pc, opts).unwrap();
        let pts = l.texel_points(&pc);
        let at = |x: u32, y: u32| pts[(y * l.size.x + x) as usize];
        let mut checked = 0;
        let mut worst: f32 = 0.0;
        for y in 0..l.size.y {
            for x in 0..l.size.x {
                let Some(p) = at(x, y) else { continue };
                // Gutters must continue the surface over their whole width; inside a tile's
                // unused quadrant only the texel next to a quarter is read by bilinear
                // filtering at level 0 (deeper in, the cone's tear lies).
                let near = |x, y| {
                    let t = UVec2::new(x, y);
                    let (_, k, p) = l.texel_patch(t).unwrap();
                    let in_tile = p.uv.x >= k as f32 && p.uv.x <= (k + 1) as f32 && (0.0..=1.0).contains(&p.uv.y);
                    texels_off_surface(&l, t) <= if in_tile { 1.0 } else { opts.gutter as f32 }
                };
                assert!(pc.project(p).is_some_and(|h| h.surface.distance(p) < 1e-3), "{p} not on the surface");
                for (dx, dy) in [(1i32, 0i32), (0, 1)] {
                    let (nx, ny) = (x as i32 + dx, y as i32 + dy);
                    if nx as u32 >= l.size.x || ny as u32 >= l.size.y {
                        continue;
                    }
                    // Same tile only.
                    if (nx as u32 / l.pitch(), ny as u32 / l.pitch()) != (x / l.pitch(), y / l.pitch()) {
                        continue;
                    }
                    if !near(x, y) || !near(nx as u32, ny as u32) {
                        continue;
                    }
                    if let Some(q) = at(nx as u32, ny as u32) {
                        worst = worst.max(p.distance(q) * 16.0);
                        checked += 1;
                    }
                }
            }
        }
        assert!(checked > 1000);
        // Measured worst 2.1 texels (saddle and twist gutters at cell borders, where the
        // neighbouring facelet folds away).
        assert!(worst < 2.5, "worst neighbour distance {worst} texels");
    }
}

#[test]
fn bad_layout_options_are_rejected() {
    let pc = l_shape();
    assert!(matches!(TileLayout::new(&pc, LayoutOptions { tile: 0, gutter: 0 }), Err(PolycubeError::BadLayout { .. })));
    assert!(matches!(TileLayout::new(&pc, LayoutOptions { tile: 4, gutter: 5 }), Err(PolycubeError::BadLayout { .. })));
    let bad = Polycube::new([IVec3::ZERO, IVec3::ONE]);
    assert!(TileLayout::new(&bad, LayoutOptions::default()).is_err());
}

#[test]
fn baking_and_mip_levels() {
    let pc = stairs();
    let l = TileLayout::new(&pc, LayoutOptions { tile: 16, gutter: 2 }).unwrap();
    assert_eq!(l.gutter_protects_up_to_level(), Some(1));
    let l4 = TileLayout::new(&pc, LayoutOptions { tile: 16, gutter: 4 }).unwrap();
    assert_eq!(l4.gutter_protects_up_to_level(), Some(2));
    let l0 = TileLayout::new(&pc, LayoutOptions { tile: 16, gutter: 0 }).unwrap();
    assert_eq!(l0.gutter_protects_up_to_level(), None);
    // A smooth signal: the baked texel a surface point samples holds about its value.
    let f = |p: Vec3| [p.x / 4.0, p.y / 4.0, p.z / 4.0, 1.0];
    let img = l.bake(&pc, f, [0.0; 4]);
    assert_eq!(img.len() as u32, l.size.x * l.size.y);
    let mut rng = crate::project::tests::Rng(13);
    for _ in 0..500 {
        let tc = Vec3::new(rng.range(0.0, 4.0), rng.range(0.0, 3.0), rng.range(0.0, 4.0));
        let Some(h) = pc.project(tc) else { continue };
        let t = l.texel_of(h.patch).unwrap().floor().as_uvec2();
        let got = img[(t.y * l.size.x + t.x) as usize];
        let want = f(h.surface);
        for k in 0..3 {
            assert!((got[k] - want[k]).abs() < 1.5 / 16.0 / 4.0 + 1e-4, "{got:?} vs {want:?}");
        }
    }
    let chain = l.mip_chain(&img);
    assert_eq!(chain.last().unwrap().0, UVec2::ONE);
    assert_eq!(chain[1].0, l.size / 2);
    // Level 1 texels of a tile's interior are the mean of their four level-0 texels.
    let (s1, ref m1) = chain[1];
    let p = l.pitch();
    let (x, y) = (p / 2 + 2, p / 2 + 2);
    let mean: f32 = [(0, 0), (1, 0), (0, 1), (1, 1)]
        .iter()
        .map(|(dx, dy)| img[((2 * y + dy) * l.size.x + 2 * x + dx) as usize][0] * 0.25)
        .sum();
    assert!((m1[(y * s1.x + x) as usize][0] - mean).abs() < 1e-6);
}

/// What the shader computes from the index volume alone equals the CPU look-up through the
/// polycube, for every class (the 6-quarter polycubes included) and the rotations they use.
#[test]
fn index_volume_lookup_matches_the_cpu_look_up() {
    let tripod = Polycube::new([IVec3::ZERO, IVec3::X, IVec3::Y, IVec3::Z]);
    let twist = Polycube::new([IVec3::ZERO, IVec3::X, IVec3::new(1, 0, 1), IVec3::ONE]);
    let mut rng = crate::project::tests::Rng(17);
    for pc in [Polycube::new([IVec3::ZERO]), l_shape(), stairs(), tripod, twist] {
        let l = TileLayout::new(&pc, LayoutOptions::default()).unwrap();
        let (lo, hi) = pc.bounds().unwrap();
        let (lo, hi) = (lo.as_vec3(), (hi + IVec3::splat(2)).as_vec3());
        let mut hits = 0;
        for _ in 0..3000 {
            let tc = lo + (hi - lo) * Vec3::new(rng.f(), rng.f(), rng.f());
            let cpu = pc.project(tc).and_then(|h| l.atlas_uv(h.patch));
            let gpu = l.index.lookup(l.options, l.size, tc);
            match (cpu, gpu) {
                (Some(a), Some(b)) => {
                    assert!(a.distance(b) < 1e-6, "{tc}: {a} vs {b}");
                    hits += 1;
                }
                (None, None) => {}
                other => panic!("{tc}: {other:?}"),
            }
        }
        assert!(hits > 500);
    }
}

/// Per level: mean |value − f(surface point of the texel centre, from its own tile)| over
/// texels inside tiles (the value a look-up wants there).
fn level_errors(pc: &Polycube, l: &TileLayout, levels: &[(UVec2, Vec<[f32; 4]>)], f: &dyn Fn(Vec3) -> f32) -> Vec<f32> {
    let pitch = l.pitch() as f32;
    levels
        .iter()
        .map(|(size, img)| {
            let scale = l.size.as_vec2() / size.as_vec2();
            let (mut sum, mut n) = (0.0, 0);
            for y in 0..size.y {
                for x in 0..size.x {
                    let centre = (UVec2::new(x, y).as_vec2() + 0.5) * scale;
                    let slot = (centre / pitch).floor().as_uvec2();
                    if let Some(p) = l.tile_point(pc, slot, centre - slot.as_vec2() * pitch) {
                        sum += (img[(y * size.x + x) as usize][0] - f(p)).abs();
                        n += 1;
                    }
                }
            }
            sum / n.max(1) as f32
        })
        .collect()
}

#[test]
fn per_level_baking_keeps_tiles_apart_past_the_protected_level() {
    let pc = stairs();
    let l = TileLayout::new(&pc, LayoutOptions { tile: 16, gutter: 2 }).unwrap();
    assert_eq!(l.gutter_protects_up_to_level(), Some(1));
    let f = |p: Vec3| 0.5 + 0.5 * (2.0 * p.x + 3.0 * p.y - 1.5 * p.z).sin();
    let rgba = |p: Vec3| [f(p), 0.0, 0.0, 1.0];
    let baked = l.bake_levels(&pc, rgba, [0.0; 4]);
    let boxed = l.mip_chain(&l.bake(&pc, rgba, [0.0; 4]));
    assert_eq!(baked.len(), boxed.len());
    assert!(baked.iter().zip(&boxed).all(|(a, b)| a.0 == b.0 && a.1.len() == b.1.len()));
    let (eb, ex) = (level_errors(&pc, &l, &baked, &f), level_errors(&pc, &l, &boxed, &f));
    // Level 0 is the same bake; at the protected level both average neighbouring facelets.
    assert!((eb[0] - ex[0]).abs() < 1e-6);
    assert!(eb[1] <= ex[1] + 0.01, "level 1: {} vs {}", eb[1], ex[1]);
    if std::env::var_os("PC_PRINT").is_some() {
        eprintln!("mean error per level: per-level bake {eb:?}, box filter {ex:?}");
    }
    // Level 2 footprints (4 texels) still tile the pitch (20); from level 3 on the box
    // filter mixes neighbouring tiles, per-level baking does not.
    assert!(eb[2] <= ex[2] + 1e-3);
    for lv in 3..=4 {
        assert!(eb[lv] < 0.5 * ex[lv], "level {lv}: per-level {} vs box {}", eb[lv], ex[lv]);
    }
}
