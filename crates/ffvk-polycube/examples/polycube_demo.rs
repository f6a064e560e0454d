//! A non-star-shaped mesh (a banana bent by 195°, which a single cube map folds on)
//! textured with PolyCube-Maps through ffvk, rendered into a PNG: left, the baked 3D signal
//! through the polycube texture (trilinear, every mip level's gutters baked); right, the
//! polycube itself as a wireframe of cubes around the shaded mesh.
//!
//! `cargo run --release -p ffvk-polycube --example polycube_demo -- out.png [--time]`
//!
//! With `--time`: ms/frame of the textured banana filling a 400×400 view, the polycube
//! texture against the same mesh and atlas as a plain 2D texture (coordinates s, t) and
//! as a cube map (direction s, t, r), and the polycube with the 2004 program's implicit
//! LOD, 3 alternating rounds of 20 frames, medians.

use ffvk::{gl, Gl};
use ffvk_gl::polycube::PolycubeIndex;
use ffvk_polycube::shapes::sphere;
use ffvk_polycube::{build, relax, split_out_of_band, BuildOptions, LayoutOptions, TileLayout};
use glam::Vec3;
use std::process::ExitCode;

const W: u32 = 800;
const H: u32 = 400;

fn signal(p: Vec3) -> [f32; 4] {
    let w = |d: Vec3| 0.5 + 0.5 * (d.dot(p) * std::f32::consts::TAU).sin();
    [w(Vec3::new(2.0, 0.5, 0.0)), w(Vec3::new(0.0, 2.0, 0.7)), w(Vec3::new(0.6, 0.0, 2.0)), 1.0]
}

fn view(g: &mut dyn Gl, x: i32) {
    g.viewport(x, 0, (W / 2) as i32, H as i32);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.glu_perspective(40.0, f64::from(W / 2) / f64::from(H), 0.1, 20.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.glu_look_at(0.4, -1.2, 2.6, 0.0, 0.2, 0.0, 0.0, 1.0, 0.0);
}

fn main() -> ExitCode {
    let Some(out) = std::env::args_os().nth(1) else {
        eprintln!("usage: polycube_demo OUT.png");
        return ExitCode::from(2);
    };
    let mut m = sphere(1.0, 32, 64);
    for p in &mut m.positions {
        let (x, y, z) = (p.x, 0.28 * p.y, 0.28 * p.z);
        *p = Vec3::new((0.7 + y) * (1.7 * x).sin(), (0.7 + y) * (1.7 * x).cos(), z);
    }
    let fitted = build(&m.positions, &m.triangles, &BuildOptions { cells: 8 }).and_then(|mut fit| {
        relax::relax(&fit.polycube, &m.positions, &m.triangles, &mut fit.texcoords, 5, 0.5)?;
        let (fm, _) = split_out_of_band(&fit, &m.positions, &m.triangles, 6)?;
        let layout = TileLayout::new(&fit.polycube, LayoutOptions { tile: 16, gutter: 2 })?;
        Ok((fit, fm, layout))
    });
    let (fit, fm, layout) = match fitted {
        Ok(f) => f,
        Err(e) => {
            eprintln!("polycube: {e}");
            return ExitCode::FAILURE;
        }
    };
    let to_object = |p: Vec3| fit.origin + (p - Vec3::splat(0.5)) * fit.cell_size;
    let levels = layout.bake_levels(&fit.polycube, |p| signal(to_object(p)), [0.0; 4]);
    // Un-indexed arrays, with area-weighted vertex normals.
    let mut normals = vec![Vec3::ZERO; fm.positions.len()];
    for t in &fm.triangles {
        let [a, b, c] = t.map(|v| fm.positions[v as usize]);
        for v in t {
            normals[*v as usize] += (b - a).cross(c - a);
        }
    }
    let (mut vp, mut vn, mut vt) = (Vec::new(), Vec::new(), Vec::new());
    for t in &fm.triangles {
        for &v in t {
            vp.extend(fm.positions[v as usize].to_array());
            vn.extend(normals[v as usize].normalize_or_zero().to_array());
            vt.extend(fm.texcoords[v as usize].to_array());
        }
    }
    let cube = fit.polycube.surface_mesh();
    let wire: Vec<f32> = cube
        .triangles
        .iter()
        .flat_map(|t| t.map(|v| fit.origin + cube.positions[v as usize] * fit.cell_size))
        .flat_map(|p| p.to_array())
        .collect();

    let mut ctx = match ffvk::create(&ffvk::Options::new(W, H)) {
        Ok(c) => c,
        Err(e) => {
            eprintln!("ffvk: {e}");
            return ExitCode::FAILURE;
        }
    };
    let g: &mut dyn Gl = &mut ctx;
    let tex = g.gen_textures(1);
    g.bind_texture(gl::TEXTURE_2D, tex[0]);
    for (l, (size, img)) in levels.iter().enumerate() {
        let bytes: Vec<u8> = img.iter().flatten().map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8).collect();
        let (w, h) = (size.x as i32, size.y as i32);
        g.tex_image_2d(gl::TEXTURE_2D, l as i32, gl::RGBA as i32, w, h, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&bytes));
    }
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR_MIPMAP_LINEAR as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::CLAMP_TO_EDGE as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_T, gl::CLAMP_TO_EDGE as i32);
    let ix = &layout.index;
    g.polycube_image(Some(&PolycubeIndex {
        origin: ix.origin.to_array(),
        dims: ix.dims.to_array(),
        texels: &ix.texels,
        tile: 16,
        gutter: 2,
        implicit_lod: false,
    }));

    g.clear_color(0.1, 0.1, 0.12, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    g.enable(gl::DEPTH_TEST);
    g.enable(gl::LIGHTING);
    g.enable(gl::LIGHT0);
    g.enable(gl::NORMALIZE);
    g.enable_client_state(gl::VERTEX_ARRAY);
    g.enable_client_state(gl::NORMAL_ARRAY);
    let n = vp.len() as i32 / 3;

    // Left: the polycube texture, modulated by the lighting.
    view(g, 0);
    g.light_fv(gl::LIGHT0, gl::POSITION, &[0.3, 0.5, 1.0, 0.0]);
    g.enable(gl::TEXTURE_2D);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
    g.enable_client_state(gl::TEXTURE_COORD_ARRAY);
    g.vertex_pointer(3, 0, &vp);
    g.normal_pointer(0, &vn);
    g.tex_coord_pointer(3, 0, &vt);
    g.draw_arrays(gl::TRIANGLES, 0, n);
    g.disable_client_state(gl::TEXTURE_COORD_ARRAY);
    g.disable(gl::TEXTURE_2D);

    // Right: the shaded mesh inside the polycube's wireframe.
    view(g, (W / 2) as i32);
    g.light_fv(gl::LIGHT0, gl::POSITION, &[0.3, 0.5, 1.0, 0.0]);
    g.draw_arrays(gl::TRIANGLES, 0, n);
    g.disable_client_state(gl::NORMAL_ARRAY);
    g.disable(gl::LIGHTING);
    g.color3f(1.0, 0.8, 0.2);
    g.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
    g.vertex_pointer(3, 0, &wire);
    g.draw_arrays(gl::TRIANGLES, 0, wire.len() as i32 / 3);
    g.polygon_mode(gl::FRONT_AND_BACK, gl::FILL);
    g.disable_client_state(gl::VERTEX_ARRAY);

    let img = ffvk::snapshot(g, W, H).expect("snapshot");
    if let Err(e) = img.save(&out) {
        eprintln!("cannot write {}: {e}", std::path::Path::new(&out).display());
        return ExitCode::FAILURE;
    }
    if std::env::args().any(|a| a == "--time") {
        time_targets(g, tex[0], &vp, &vt, &levels, &layout.index);
    }
    println!(
        "banana: {} triangles, {} cubes, atlas {}x{} with {} levels; wrote {}",
        fm.triangles.len(),
        fit.polycube.len(),
        layout.size.x,
        layout.size.y,
        levels.len(),
        std::path::Path::new(&out).display()
    );
    ExitCode::SUCCESS
}

/// ms/frame of the banana drawn with unit 0 as polycube, 2D and cube map (see the header).
fn time_targets(
    g: &mut dyn Gl,
    polycube_tex: u32,
    vp: &[f32],
    vt: &[f32],
    levels: &[(glam::UVec2, Vec<[f32; 4]>)],
    ix: &ffvk_polycube::IndexVolume,
) {
    let names = g.gen_textures(3);
    g.bind_texture(gl::TEXTURE_2D, names[0]);
    for (l, (size, img)) in levels.iter().enumerate() {
        let bytes: Vec<u8> = img.iter().flatten().map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8).collect();
        let (w, h) = (size.x as i32, size.y as i32);
        g.tex_image_2d(gl::TEXTURE_2D, l as i32, gl::RGBA as i32, w, h, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&bytes));
    }
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR_MIPMAP_LINEAR as i32);
    // The same polycube sampled as the 2004 program does (implicit derivatives).
    g.bind_texture(gl::TEXTURE_2D, names[2]);
    for (l, (size, img)) in levels.iter().enumerate() {
        let bytes: Vec<u8> = img.iter().flatten().map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8).collect();
        let (w, h) = (size.x as i32, size.y as i32);
        g.tex_image_2d(gl::TEXTURE_2D, l as i32, gl::RGBA as i32, w, h, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&bytes));
    }
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR_MIPMAP_LINEAR as i32);
    g.polycube_image(Some(&PolycubeIndex {
        origin: ix.origin.to_array(),
        dims: ix.dims.to_array(),
        texels: &ix.texels,
        tile: 16,
        gutter: 2,
        implicit_lod: true,
    }));
    g.bind_texture(gl::TEXTURE_CUBE_MAP, names[1]);
    let face: Vec<u8> = (0..64 * 64).flat_map(|i| [(i % 256) as u8, 128, 64, 255]).collect();
    for f in 0..6 {
        g.tex_image_2d(
            gl::TEXTURE_CUBE_MAP_POSITIVE_X + f,
            0,
            gl::RGBA as i32,
            64,
            64,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&face),
        );
    }
    g.generate_mipmap(gl::TEXTURE_CUBE_MAP);
    g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MIN_FILTER, gl::LINEAR_MIPMAP_LINEAR as i32);
    g.viewport(0, 0, H as i32, H as i32);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.glu_perspective(40.0, 1.0, 0.1, 20.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.glu_look_at(0.0, -0.1, 1.5, 0.0, 0.4, 0.0, 0.0, 1.0, 0.0);
    g.disable(gl::LIGHTING);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
    g.enable_client_state(gl::VERTEX_ARRAY);
    g.enable_client_state(gl::TEXTURE_COORD_ARRAY);
    g.vertex_pointer(3, 0, vp);
    g.tex_coord_pointer(3, 0, vt);
    let n = vp.len() as i32 / 3;
    let mut times: [Vec<f64>; 4] = Default::default();
    for _round in 0..3 {
        for (k, t) in times.iter_mut().enumerate() {
            g.disable(gl::TEXTURE_2D);
            g.disable(gl::TEXTURE_CUBE_MAP);
            match k {
                0 => g.bind_texture(gl::TEXTURE_2D, polycube_tex),
                1 => g.bind_texture(gl::TEXTURE_2D, names[0]),
                2 => g.enable(gl::TEXTURE_CUBE_MAP),
                _ => g.bind_texture(gl::TEXTURE_2D, names[2]),
            }
            if k != 2 {
                g.enable(gl::TEXTURE_2D);
            }
            g.finish();
            let t0 = std::time::Instant::now();
            for _ in 0..20 {
                g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
                g.draw_arrays(gl::TRIANGLES, 0, n);
                g.finish();
            }
            t.push(t0.elapsed().as_secs_f64() * 1e3 / 20.0);
        }
    }
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let [mut a, mut b, mut c, mut d] = times;
    let (a, b, c, d) = (median(&mut a), median(&mut b), median(&mut c), median(&mut d));
    println!(
        "ms/frame (400x400, {} triangles): polycube {a:.2}, 2D {b:.2}, cube map {c:.2}, polycube with the 2004 \
         implicit LOD {d:.2}; polycube / 2D = {:.2}",
        n / 3,
        a / b
    );
}
