//! ffvk's polycube texture (`Gl::polycube_image`, an ffvk extension — no real GL has it, so
//! the reference is ffvk-polycube's CPU look-up): four hand-made polycubes in four
//! quadrants, each a 2D texture whose atlas texels encode their own address, sampled
//! NEAREST through texgen (object linear) and a shearing texture matrix; every pixel within
//! 0.3 cells of the surface must show the atlas texel the CPU look-up picks.

use ffvk::{gl, Gl};
use ffvk_gl::polycube::PolycubeIndex;
use ffvk_polycube::{LayoutOptions, Polycube, TileLayout};
use ffvk_tests::*;
use glam::{IVec3, Vec3};

const W: u32 = 128;
const Q: f32 = 64.0;
const OPTS: LayoutOptions = LayoutOptions { tile: 16, gutter: 2 };

fn shapes() -> [Polycube; 4] {
    [
        // Flat vertices (the middle of the 2×2 faces), creases, corners.
        Polycube::new([IVec3::ZERO, IVec3::X, IVec3::Y, IVec3::new(1, 1, 0)]),
        // Saddles.
        Polycube::new([IVec3::ZERO, IVec3::X, IVec3::Y]),
        Polycube::new([IVec3::ZERO, IVec3::X, IVec3::Y, IVec3::Z]),
        Polycube::new([IVec3::ZERO, IVec3::X, IVec3::new(1, 1, 0), IVec3::ONE]),
    ]
}

/// Texture matrix of quadrant `k` (column-major): window (x, y) → texture coordinate.
fn texture_matrix(pc: &Polycube, k: usize) -> [f32; 16] {
    let (lo, hi) = pc.bounds().expect("cubes");
    // Lattice vertices (cells with surface) span lo..=hi + 1; a margin of 0.2 cells.
    let (lo, ext) = (lo.as_vec3() - 0.2, (hi - lo).as_vec3() + 2.4);
    let (x0, y0) = ((k % 2) as f32 * Q, (k / 2) as f32 * Q);
    let (ds, dt) = (ext.x / Q, ext.y / Q);
    // r sweeps the volume obliquely (a shear), so each quadrant cuts many cells.
    let (drx, dry) = (0.37 * ext.z / Q, 0.61 * ext.z / Q);
    let (s0, t0, r0) = (lo.x - x0 * ds, lo.y - y0 * dt, lo.z + 0.013 - x0 * drx - y0 * dry);
    [ds, 0.0, drx, 0.0, 0.0, dt, dry, 0.0, 0.0, 0.0, 1.0, 0.0, s0, t0, r0, 1.0]
}

fn tc_at(m: &[f32; 16], x: f32, y: f32) -> Vec3 {
    Vec3::new(m[0] * x + m[4] * y + m[12], m[1] * x + m[5] * y + m[13], m[2] * x + m[6] * y + m[14])
}

/// An atlas whose texel (x, y) encodes x, y (8 low bits in R, G; high bits in B).
fn address_atlas(layout: &TileLayout) -> Vec<u8> {
    let (w, h) = (layout.size.x, layout.size.y);
    (0..h)
        .flat_map(|y| (0..w).map(move |x| [x as u8, y as u8, ((x >> 8) | (y >> 8) << 4) as u8, 255]))
        .flatten()
        .collect()
}

fn scene(g: &mut dyn Gl, layouts: &[(Polycube, TileLayout)]) {
    ortho_window(g, W, W);
    g.clear_color(0.0, 0.0, 0.0, 0.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    let names = g.gen_textures(layouts.len() as i32);
    g.enable(gl::TEXTURE_2D);
    for (c, plane) in [(gl::S, [1.0, 0.0, 0.0, 0.0]), (gl::T, [0.0, 1.0, 0.0, 0.0]), (gl::R, [0.0, 0.0, 0.0, 0.0])] {
        g.tex_gen_i(c, gl::TEXTURE_GEN_MODE, gl::OBJECT_LINEAR as i32);
        g.tex_gen_fv(c, gl::OBJECT_PLANE, &plane);
    }
    g.enable(gl::TEXTURE_GEN_S);
    g.enable(gl::TEXTURE_GEN_T);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
    for (k, ((pc, layout), name)) in layouts.iter().zip(names).enumerate() {
        g.bind_texture(gl::TEXTURE_2D, name);
        let (w, h) = (layout.size.x as i32, layout.size.y as i32);
        let atlas = address_atlas(layout);
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, w, h, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&atlas));
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
        let ix = &layout.index;
        g.polycube_image(Some(&PolycubeIndex {
            origin: ix.origin.to_array(),
            dims: ix.dims.to_array(),
            texels: &ix.texels,
            tile: OPTS.tile,
            gutter: OPTS.gutter,
            implicit_lod: false,
        }));
        g.matrix_mode(gl::TEXTURE);
        g.load_matrix_f(&texture_matrix(pc, k));
        g.matrix_mode(gl::MODELVIEW);
        // R comes from texgen only in the quadrants after the first: both paths are used
        // (the first quadrant's r is the texcoord's 0 sheared by the matrix).
        if k == 1 {
            g.enable(gl::TEXTURE_GEN_R);
        }
        let (x0, y0) = ((k % 2) as f32 * Q, (k / 2) as f32 * Q);
        window_quad(g, x0, y0, x0 + Q, y0 + Q);
    }
}

#[test]
fn polycube_texture_samples_the_cpu_look_up_texel() {
    let layouts: Vec<(Polycube, TileLayout)> = shapes()
        .into_iter()
        .map(|pc| {
            let l = TileLayout::new(&pc, OPTS).expect("layout");
            (pc, l)
        })
        .collect();
    let img = render_ffvk(W, W, &|g| scene(g, &layouts));
    let (mut compared, mut exact, mut worst) = (0u32, 0u32, 0f32);
    for (k, (pc, layout)) in layouts.iter().enumerate() {
        let m = texture_matrix(pc, k);
        let (x0, y0) = ((k % 2) as u32 * Q as u32, (k / 2) as u32 * Q as u32);
        for py in y0..y0 + Q as u32 {
            for px in x0..x0 + Q as u32 {
                // Texgen S, T = window x, y; R = 0 (texcoord r) for quadrant 0, and texgen's
                // 0 plane for the others: the same r.
                let tc = tc_at(&m, px as f32 + 0.5, py as f32 + 0.5);
                if !pc.project(tc).is_some_and(|h| h.distance < 0.3) {
                    continue;
                }
                let want = layout.index.lookup(OPTS, layout.size, tc).expect("CPU hit") * layout.size.as_vec2();
                let (wx, wy) = (want.x.floor() as i64, want.y.floor() as i64);
                let [r, gch, b, a] = probe(&img, px, py);
                assert_eq!(a, 255, "quadrant {k} pixel ({px}, {py}) tc {tc}: polycube look-up missed");
                let (gx, gy) = (r as i64 | ((b as i64 & 15) << 8), gch as i64 | ((b as i64 >> 4) << 8));
                compared += 1;
                if (gx, gy) == (wx, wy) {
                    exact += 1;
                    continue;
                }
                // Off by rounding at a texel or cell border: the texel the GPU picked must
                // show (nearly) the same surface point, whichever patch it lies in.
                let at = |x: i64, y: i64| layout.texel_point(pc, glam::UVec2::new(x as u32, y as u32));
                let (Some(p_gpu), Some(p_cpu)) = (at(gx, gy), at(wx, wy)) else {
                    panic!("quadrant {k} pixel ({px}, {py}): texel ({gx}, {gy}) shows no surface (CPU: {wx}, {wy})")
                };
                worst = worst.max(p_gpu.distance(p_cpu) * OPTS.tile as f32);
            }
        }
    }
    eprintln!("{compared} pixels near the surface; {exact} exact texels; others at most {worst:.2} texels away in 3D");
    assert!(compared > 2000, "{compared} pixels compared");
    // A pixel whose coordinate falls within rounding of a texel border may pick the
    // neighbour (across a cell border: in another tile); nothing else.
    assert!(worst <= 1.5, "a pixel shows a surface point {worst} texels away");
    assert!(exact as f32 >= 0.99 * compared as f32, "{exact} of {compared} exact");
}

/// A malformed index records INVALID_VALUE and changes nothing (the quad samples the plain
/// 2D texture); inside glBegin/glEnd the call is INVALID_OPERATION.
#[test]
fn malformed_polycube_index_is_invalid_value() {
    let img = render_ffvk_expecting(8, 8, gl::INVALID_VALUE, &|g| {
        ortho_window(g, 8, 8);
        g.enable(gl::TEXTURE_2D);
        g.tex_image_2d(
            gl::TEXTURE_2D,
            0,
            gl::RGBA as i32,
            1,
            1,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&[0, 255, 0, 255]),
        );
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        let texels = [[0u16, 0, 0, 1]];
        g.polycube_image(Some(&PolycubeIndex {
            origin: [0; 3],
            dims: [1, 1, 2],
            texels: &texels,
            tile: 16,
            gutter: 2,
            implicit_lod: false,
        }));
        window_quad(g, 0.0, 0.0, 8.0, 8.0);
    });
    assert_color("plain 2D texture", probe(&img, 4, 4), [0, 255, 0, 255], 0);
    render_ffvk_expecting(8, 8, gl::INVALID_OPERATION, &|g| {
        g.begin(gl::TRIANGLES);
        g.polycube_image(None);
        g.end();
    });
}
