//! The two level-of-detail variants of ffvk's polycube texture (`PolycubeIndex::implicit_lod`),
//! through ffvk on lavapipe under validation: a polycube (an L of three cubes) drawn as its
//! own surface mesh, its front face seen head-on (S = 64: about 2.4 texels per pixel, so
//! the LOD is ≈ 1.3 and uniform over the face).
//! - Same address: with NEAREST and one level, the 2004 variant (implicit derivatives)
//!   shows exactly the texels of the analytic variant, whose texels are checked against the
//!   CPU look-up in tests/tests/polycube.rs.
//! - Different LOD: with one constant grey per mip level (grey = level · 40) and
//!   LINEAR_MIPMAP_LINEAR the colour shows the level of detail. The analytic gradients keep
//!   it smooth across cell borders; the implicit derivatives jump where the 2D address
//!   jumps, so the 2004 variant shows lines of coarse levels along the cell borders.

use ffvk::{gl, ContextExt, Gl};
use ffvk_gl::polycube::PolycubeIndex;
use ffvk_polycube::{LayoutOptions, Polycube, TileLayout};
use glam::{IVec3, Mat4, Vec3};

const W: u32 = 96;
const OPTS: LayoutOptions = LayoutOptions { tile: 64, gutter: 8 };

fn scene() -> (Polycube, TileLayout, Vec<f32>, Vec<f32>) {
    let pc = Polycube::new([IVec3::ZERO, IVec3::X, IVec3::Y]);
    let layout = TileLayout::new(&pc, OPTS).expect("layout");
    let mesh = pc.surface_mesh();
    let corners: Vec<Vec3> = mesh.triangles.iter().flatten().map(|&v| mesh.positions[v as usize]).collect();
    let vp = corners.iter().flat_map(|p| p.to_array()).collect();
    // Lattice vertex v sits at the centre of cell v: tc = p + 0.5.
    let vt = corners.iter().flat_map(|p| (*p + Vec3::splat(0.5)).to_array()).collect();
    (pc, layout, vp, vt)
}

/// Renders the scene with `levels` (RGBA8 per level, level 0 first) and the given filter.
fn render(implicit_lod: bool, levels: &[Vec<u8>], min_filter: u32) -> (Vec<u8>, usize) {
    let (_, layout, vp, vt) = scene();
    let mut ctx = ffvk::create(&ffvk::Options::validated(W, W)).expect("context");
    let log = ctx.messages();
    let g: &mut dyn Gl = &mut ctx;
    let tex = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, tex);
    let mut size = layout.size;
    for (l, data) in levels.iter().enumerate() {
        let (w, h) = (size.x as i32, size.y as i32);
        g.tex_image_2d(gl::TEXTURE_2D, l as i32, gl::RGBA as i32, w, h, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(data));
        size = (size / 2).max(glam::UVec2::ONE);
    }
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAX_LEVEL, levels.len() as i32 - 1);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, min_filter as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
    let ix = &layout.index;
    g.polycube_image(Some(&PolycubeIndex {
        origin: ix.origin.to_array(),
        dims: ix.dims.to_array(),
        texels: &ix.texels,
        tile: OPTS.tile,
        gutter: OPTS.gutter,
        implicit_lod,
    }));
    let proj = Mat4::perspective_rh_gl(40f32.to_radians(), 1.0, 1.0, 20.0)
        * Mat4::look_at_rh(Vec3::new(0.9, 0.9, 6.0), Vec3::new(0.9, 0.9, 1.0), Vec3::Y);
    g.matrix_mode(gl::PROJECTION);
    g.load_matrix_f(&proj.to_cols_array());
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.clear_color(0.0, 0.0, 0.0, 0.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    g.enable(gl::DEPTH_TEST);
    g.enable(gl::TEXTURE_2D);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
    g.enable_client_state(gl::VERTEX_ARRAY);
    g.enable_client_state(gl::TEXTURE_COORD_ARRAY);
    g.vertex_pointer(3, 0, &vp);
    g.tex_coord_pointer(3, 0, &vt);
    g.draw_arrays(gl::TRIANGLES, 0, vp.len() as i32 / 3);
    let img = ffvk::snapshot(g, W, W).expect("snapshot").into_raw();
    assert_eq!(g.get_error(), gl::NO_ERROR);
    drop(ctx);
    let problems = log.problems();
    assert!(problems.is_empty(), "validation: {problems:#?}");
    let covered = img.chunks_exact(4).filter(|p| p[3] != 0).count();
    (img, covered)
}

#[test]
fn implicit_lod_variant_samples_the_same_texels() {
    let (_, layout, _, _) = scene();
    let (w, h) = (layout.size.x, layout.size.y);
    let atlas: Vec<u8> = (0..h).flat_map(|y| (0..w).flat_map(move |x| [x as u8, y as u8, 128, 255])).collect();
    let (a, covered) = render(false, std::slice::from_ref(&atlas), gl::NEAREST);
    let (b, _) = render(true, &[atlas], gl::NEAREST);
    assert!(covered > (W * W / 5) as usize, "only {covered} pixels drawn");
    let differ = a.chunks_exact(4).zip(b.chunks_exact(4)).filter(|(p, q)| p != q).count();
    assert_eq!(differ, 0, "{differ} of {covered} pixels differ between the two variants");
}

#[test]
fn implicit_lod_spikes_at_cell_borders_analytic_gradients_do_not() {
    let (_, layout, _, _) = scene();
    let mut levels = Vec::new();
    let mut size = layout.size;
    for l in 0.. {
        levels.push(vec![(40 * l).min(255) as u8; (size.x * size.y * 4) as usize]);
        if size.x == 1 && size.y == 1 {
            break;
        }
        size = (size / 2).max(glam::UVec2::ONE);
    }
    // Alpha carries the level too; keep the drawn pixels opaque for the coverage count.
    for (l, img) in levels.iter_mut().enumerate() {
        for p in img.chunks_exact_mut(4) {
            p[3] = 255;
            p[1] = (40 * l).min(255) as u8;
        }
    }
    let lod = |img: &[u8]| -> Vec<f32> {
        img.chunks_exact(4).filter(|p| p[3] != 0).map(|p| f32::from(p[0]) / 40.0).collect()
    };
    let (a, covered) = render(false, &levels, gl::LINEAR_MIPMAP_LINEAR);
    let (b, _) = render(true, &levels, gl::LINEAR_MIPMAP_LINEAR);
    let (la, lb) = (lod(&a), lod(&b));
    let median = |v: &[f32]| {
        let mut s = v.to_vec();
        s.sort_by(f32::total_cmp);
        s[s.len() / 2]
    };
    let (ma, mb) = (median(&la), median(&lb));
    // Away from the borders both variants agree (same isometric unrolling, same scale).
    assert!(ma > 0.5 && (ma - mb).abs() < 0.2, "median LOD analytic {ma} vs implicit {mb}");
    let spikes = |v: &[f32], m: f32| v.iter().filter(|&&l| l > m + 1.0).count();
    let (sa, sb) = (spikes(&la, ma), spikes(&lb, mb));
    assert_eq!(sa, 0, "analytic gradients: {sa} of {covered} pixels 1+ level above the median {ma}");
    assert!(sb * 100 > covered, "implicit derivatives: only {sb} of {covered} pixels spike (median {mb})");
    eprintln!("median LOD {ma:.2}; pixels 1+ level above it: analytic {sa}, implicit {sb} of {covered}");
}
