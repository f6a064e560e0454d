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

/// One mesh, one 3D signal (`ffvk_polycube::stripes`), three representations side by side:
/// the signal baked into an `ffvk-atlas` atlas, into a cube map by central projection from
/// the centroid, and into the polycube tiles at the mesh points (`SurfaceValues`).
mod one_signal {
    use super::*;
    use ffvk_atlas::{bake, generate, io::RawMesh, mesh::Mesh, Options};
    use ffvk_polycube::central::{bake_cube, ray_triangle, surface_centroid};
    use ffvk_polycube::{build, relax, split_out_of_band, stripes, BuildOptions, FittedMesh, SurfaceValues};

    /// Panel edge in pixels; the panels are atlas, cube map, polycube from left to right.
    const P: u32 = 128;
    /// Object units from the centre to a panel's edge.
    const HALF: f32 = 1.1;
    const GREY: [f32; 4] = [0.5, 0.5, 0.5, 1.0];
    const ATLAS: u32 = 512;
    const CUBE: u32 = 64;
    const PC: LayoutOptions = LayoutOptions { tile: 16, gutter: 2 };

    struct Baked {
        mesh: ffvk_polycube::shapes::TriMesh,
        uvs: Vec<[[f64; 2]; 3]>,
        atlas: Vec<u8>,
        centre: Vec3,
        cube: [Vec<u8>; 6],
        fitted: FittedMesh,
        layout: TileLayout,
        tiles: Vec<u8>,
    }

    fn rgba8(img: &[[f32; 4]]) -> Vec<u8> {
        img.iter().flatten().map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8).collect()
    }

    fn bake_all() -> Baked {
        let mesh = ffvk_polycube::shapes::sphere(1.0, 24, 48);
        let at = |t: &[u32; 3], b: Vec3, v: &[Vec3]| {
            v[t[0] as usize] * b.x + v[t[1] as usize] * b.y + v[t[2] as usize] * b.z
        };
        let raw = RawMesh {
            positions: mesh.positions.iter().map(|p| p.to_array().map(f64::from)).collect(),
            triangles: mesh.triangles.clone(),
            uvs: Vec::new(),
            uv_triangles: vec![None; mesh.triangles.len()],
        };
        let am = Mesh::new(&raw).expect("mesh");
        let atlas = generate(&am, &Options { resolution: ATLAS, padding: 4, ..Default::default() }).expect("atlas");
        let v3 = |p: [f64; 3]| Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32);
        let tex = bake::bake(&atlas, &raw.positions, &raw.triangles, ATLAS, 4, |p| stripes(v3(p)), GREY);
        let centre = surface_centroid(&mesh.positions, &mesh.triangles);
        let cube = bake_cube(
            &mesh.positions,
            &mesh.triangles,
            centre,
            CUBE,
            |t, b| stripes(at(&mesh.triangles[t], b, &mesh.positions)),
            GREY,
        );
        let mut fit = build(&mesh.positions, &mesh.triangles, &BuildOptions { cells: 8 }).expect("polycube");
        relax::relax(&fit.polycube, &mesh.positions, &mesh.triangles, &mut fit.texcoords, 5, 0.5).expect("relax");
        let (fitted, _) = split_out_of_band(&fit, &mesh.positions, &mesh.triangles, 6).expect("split");
        let layout = TileLayout::new(&fit.polycube, PC).expect("layout");
        let values = SurfaceValues::from_mesh(&fit.polycube, &layout, &fitted.texcoords, &fitted.triangles, |t, b| {
            stripes(at(&fitted.triangles[t], b, &fitted.positions))
        });
        let to_object = |p: Vec3| fit.origin + (p - Vec3::splat(0.5)) * fit.cell_size;
        let level0 =
            layout.bake(&fit.polycube, |p| values.at(&fit.polycube, &layout, p).unwrap_or(stripes(to_object(p))), GREY);
        Baked {
            uvs: atlas.corner_uv,
            atlas: rgba8(&tex.texels),
            centre,
            cube: cube.faces.map(|f| rgba8(&f)),
            tiles: rgba8(&level0),
            mesh,
            fitted,
            layout,
        }
    }

    fn linear(g: &mut dyn Gl, target: u32) {
        g.tex_parameter_i(target, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
        g.tex_parameter_i(target, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
        g.tex_parameter_i(target, gl::TEXTURE_WRAP_S, gl::CLAMP_TO_EDGE as i32);
        g.tex_parameter_i(target, gl::TEXTURE_WRAP_T, gl::CLAMP_TO_EDGE as i32);
    }

    /// The panels (`polycube`: also the third, ffvk-only); REPLACE, LINEAR, depth-tested,
    /// orthographic along −z.
    fn scene(g: &mut dyn Gl, b: &Baked, polycube: bool) {
        g.clear_color(0.0, 0.0, 0.0, 0.0);
        g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        g.enable(gl::DEPTH_TEST);
        g.matrix_mode(gl::PROJECTION);
        g.load_identity();
        let h = f64::from(HALF);
        g.ortho(-h, h, -h, h, -3.0, 3.0);
        g.matrix_mode(gl::MODELVIEW);
        g.load_identity();
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        let names = g.gen_textures(3);
        let (n, m) = (ATLAS as i32, &b.mesh);
        // Atlas: per-corner UVs.
        g.viewport(0, 0, P as i32, P as i32);
        g.bind_texture(gl::TEXTURE_2D, names[0]);
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, n, n, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&b.atlas));
        linear(g, gl::TEXTURE_2D);
        g.enable(gl::TEXTURE_2D);
        g.begin(gl::TRIANGLES);
        for (t, uv) in m.triangles.iter().zip(&b.uvs) {
            for k in 0..3 {
                g.tex_coord2f(uv[k][0] as f32, uv[k][1] as f32);
                let p = m.positions[t[k] as usize];
                g.vertex3f(p.x, p.y, p.z);
            }
        }
        g.end();
        g.disable(gl::TEXTURE_2D);
        // Cube map: the direction from the centroid.
        g.viewport(P as i32, 0, P as i32, P as i32);
        g.bind_texture(gl::TEXTURE_CUBE_MAP, names[1]);
        let c = CUBE as i32;
        for (f, face) in b.cube.iter().enumerate() {
            let target = gl::TEXTURE_CUBE_MAP_POSITIVE_X + f as u32;
            g.tex_image_2d(target, 0, gl::RGBA as i32, c, c, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(face));
        }
        linear(g, gl::TEXTURE_CUBE_MAP);
        g.enable(gl::TEXTURE_CUBE_MAP);
        g.begin(gl::TRIANGLES);
        for &v in m.triangles.iter().flatten() {
            let p = m.positions[v as usize];
            let d = p - b.centre;
            g.tex_coord3f(d.x, d.y, d.z);
            g.vertex3f(p.x, p.y, p.z);
        }
        g.end();
        g.disable(gl::TEXTURE_CUBE_MAP);
        if !polycube {
            return;
        }
        // Polycube: the 3D texture coordinates of the fitted (split) mesh.
        g.viewport(2 * P as i32, 0, P as i32, P as i32);
        g.bind_texture(gl::TEXTURE_2D, names[2]);
        let (w, hh) = (b.layout.size.x as i32, b.layout.size.y as i32);
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, w, hh, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&b.tiles));
        linear(g, gl::TEXTURE_2D);
        let ix = &b.layout.index;
        g.polycube_image(Some(&PolycubeIndex {
            origin: ix.origin.to_array(),
            dims: ix.dims.to_array(),
            texels: &ix.texels,
            tile: PC.tile,
            gutter: PC.gutter,
            implicit_lod: false,
        }));
        g.enable(gl::TEXTURE_2D);
        g.begin(gl::TRIANGLES);
        let fm = &b.fitted;
        for &v in fm.triangles.iter().flatten() {
            let (p, tc) = (fm.positions[v as usize], fm.texcoords[v as usize]);
            g.tex_coord3f(tc.x, tc.y, tc.z);
            g.vertex3f(p.x, p.y, p.z);
        }
        g.end();
    }

    /// The visible surface point of pixel (x, y) of a panel and its normal's z.
    fn surface_at(m: &ffvk_polycube::shapes::TriMesh, x: u32, y: u32) -> Option<(Vec3, f32)> {
        let ox = -HALF + 2.0 * HALF * (x as f32 + 0.5) / P as f32;
        let oy = -HALF + 2.0 * HALF * (y as f32 + 0.5) / P as f32;
        let origin = Vec3::new(ox, oy, 3.0);
        let mut best: Option<(f32, Vec3, f32)> = None;
        for t in &m.triangles {
            let tri = t.map(|v| m.positions[v as usize]);
            if let Some((d, _, _)) = ray_triangle(origin, Vec3::NEG_Z, tri) {
                if best.is_none_or(|(b, _, _)| d < b) {
                    let nz = (tri[1] - tri[0]).cross(tri[2] - tri[0]).normalize().z;
                    best = Some((d, origin - Vec3::Z * d, nz));
                }
            }
        }
        best.map(|(_, p, nz)| (p, nz))
    }

    #[test]
    fn atlas_cube_map_and_polycube_show_the_analytic_signal() {
        let b = bake_all();
        let img = render_ffvk(3 * P, P, &|g| scene(g, &b, true));
        let _ = img.save(out_dir("polycube_one_signal").join("ffvk.png"));
        // Atlas and cube map are plain GL: llvmpipe renders them too.
        let theirs = render_ref(3 * P, P, &|g| scene(g, &b, false));
        let left = |i: &image::RgbaImage| image::imageops::crop_imm(i, 0, 0, 2 * P, P).to_image();
        let (cmp, diff) = compare(&left(&img), &left(&theirs), &Tolerance::DEFAULT);
        if !within(&cmp, &Tolerance::DEFAULT) {
            let _ = diff.save(out_dir("polycube_one_signal").join("diff.png"));
        }
        assert!(within(&cmp, &Tolerance::DEFAULT), "atlas and cube map panels against llvmpipe: {cmp:?}");
        // Interior pixels: the surface faces the viewer (normal z ≥ 0.5, so a pixel covers
        // at most 2 pixels' worth of surface) and all 4 neighbours hit it too.
        let mut errors: [Vec<f32>; 3] = Default::default();
        for y in 1..P - 1 {
            for x in 1..P - 1 {
                let Some((p, nz)) = surface_at(&b.mesh, x, y) else { continue };
                let inside = [(x - 1, y), (x + 1, y), (x, y - 1), (x, y + 1)]
                    .iter()
                    .all(|&(i, j)| surface_at(&b.mesh, i, j).is_some_and(|(_, n)| n > 0.3));
                if nz < 0.5 || !inside {
                    continue;
                }
                let want = stripes(p);
                for (k, e) in errors.iter_mut().enumerate() {
                    let got = probe(&img, k as u32 * P + x, y);
                    e.push((0..3).map(|c| (got[c] as f32 / 255.0 - want[c]).abs()).fold(0.0, f32::max));
                }
            }
        }
        let names = ["atlas", "cube map", "polycube"];
        let mut stats = Vec::new();
        for (name, e) in names.iter().zip(errors.iter_mut()) {
            e.sort_by(f32::total_cmp);
            let mean = e.iter().sum::<f32>() / e.len() as f32;
            let p99 = e[e.len() * 99 / 100];
            eprintln!(
                "{name}: {} interior pixels, |error| mean {mean:.4}, 99th percentile {p99:.4}, max {:.4}",
                e.len(),
                e[e.len() - 1]
            );
            stats.push((mean, p99));
        }
        assert!(errors[0].len() > 6000, "{} interior pixels", errors[0].len());
        // Measured (sphere 24×48, atlas 512² padding 4, cube 64² faces, polycube 8 cells
        // S = 16 G = 2, LINEAR, 7928 pixels): |error| mean / 99th percentile / max: atlas
        // 0.0023 / 0.0047 / 0.021, cube map 0.0046 / 0.021 / 0.39, polycube 0.0050 / 0.032
        // / 0.23. The mean holds 8-bit texels and output (±0.002 each) and bilinear
        // interpolation of the stripes (curvature × texel² / 8 ≤ 0.003 at these texel sizes)
        // plus, for the polycube, the mesh sample kept per texel (≤ 0.2 texels off its
        // centre): bound 0.01. The tail is pixels whose footprint reaches across a chart
        // border, cube face edge (faces clamped, not seamless) or cell border, where a
        // neighbouring texel holds a copy from one texel away (gradient ≤ 6.5 per unit ×
        // 0.016 units ≈ 0.1 at worst, on ≤ 1 % of the pixels): 99th percentile bound 0.05.
        for ((mean, p99), name) in stats.iter().zip(names) {
            assert!(*mean < 0.01, "{name}: mean error {mean}");
            assert!(*p99 < 0.05, "{name}: 99th percentile {p99}");
        }
    }
}
