//! A torus textured two ways, side by side, rendered through ffvk into a PNG:
//! left, a checkerboard through the torus's ffvk-atlas UVs (charts + LSCM + packing);
//! right, the same checkerboard on a cube map looked up with NORMAL_MAP texgen (no UVs).
//!
//! `cargo run -p ffvk-atlas --example atlas_vs_cube -- out.png`

use std::f64::consts::TAU;
use std::process::ExitCode;

use ffvk::{gl, Gl};
use ffvk_atlas::io::RawMesh;

const W: u32 = 800;
const H: u32 = 400;
const RES: u32 = 512;
const CHECKS: u32 = 16;

/// Positions, per-vertex normals, triangles.
type IndexedMesh = (Vec<[f64; 3]>, Vec<[f64; 3]>, Vec<[u32; 3]>);

/// A torus (major radius 0.75, minor 0.32).
fn torus(rings: u32, sides: u32) -> IndexedMesh {
    let (mut p, mut n, mut t) = (Vec::new(), Vec::new(), Vec::new());
    // No duplicated seam vertices: the atlas must cut the torus itself.
    for i in 0..rings {
        for j in 0..sides {
            let (u, v) = (i as f64 / rings as f64 * TAU, j as f64 / sides as f64 * TAU);
            let c = [u.cos() * v.cos(), v.sin(), u.sin() * v.cos()];
            p.push([0.75 * u.cos() + 0.32 * c[0], 0.32 * c[1], 0.75 * u.sin() + 0.32 * c[2]]);
            n.push(c);
        }
    }
    let id = |i: u32, j: u32| (i % rings) * sides + (j % sides);
    for i in 0..rings {
        for j in 0..sides {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            t.push([a, d, c]);
            t.push([a, c, b]);
        }
    }
    (p, n, t)
}

fn checker(n: u32, checks: u32) -> Vec<u8> {
    let cell = n / checks;
    (0..n * n)
        .flat_map(
            |i| if ((i % n) / cell + (i / n) / cell) & 1 == 0 { [235u8, 235, 225, 255] } else { [50, 90, 170, 255] },
        )
        .collect()
}

fn view(g: &mut dyn Gl, x: i32) {
    g.viewport(x, 0, (W / 2) as i32, H as i32);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.glu_perspective(40.0, f64::from(W / 2) / f64::from(H), 0.1, 20.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.glu_look_at(0.0, 1.6, 2.4, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

fn main() -> ExitCode {
    let Some(out) = std::env::args_os().nth(1) else {
        eprintln!("usage: atlas_vs_cube OUT.png");
        return ExitCode::from(2);
    };
    let (pos, nrm, tris) = torus(64, 24);
    let raw =
        RawMesh { positions: pos.clone(), uv_triangles: vec![None; tris.len()], triangles: tris, uvs: Vec::new() };
    let atlas = match ffvk_atlas::mesh::Mesh::new(&raw)
        .and_then(|m| ffvk_atlas::generate(&m, &ffvk_atlas::Options { resolution: RES, ..Default::default() }))
    {
        Ok(a) => a,
        Err(e) => {
            eprintln!("atlas: {e}");
            return ExitCode::FAILURE;
        }
    };
    println!("torus: {} triangles, {} charts", raw.triangles.len(), atlas.charts);
    // Un-indexed: the atlas gives each corner its own UV.
    let (mut cp, mut cn, mut cuv) = (Vec::new(), Vec::new(), Vec::new());
    for (t, uv) in raw.triangles.iter().zip(&atlas.corner_uv) {
        for k in 0..3 {
            cp.extend(pos[t[k] as usize].map(|c| c as f32));
            cn.extend(nrm[t[k] as usize].map(|c| c as f32));
            cuv.extend(uv[k].map(|c| c as f32));
        }
    }

    let mut ctx = match ffvk::create(&ffvk::Options::new(W, H)) {
        Ok(c) => c,
        Err(e) => {
            eprintln!("ffvk: {e}");
            return ExitCode::FAILURE;
        }
    };
    let g: &mut dyn Gl = &mut ctx;
    let tex = g.gen_textures(2);
    g.bind_texture(gl::TEXTURE_2D, tex[0]);
    let r = RES as i32;
    g.tex_image_2d(
        gl::TEXTURE_2D,
        0,
        gl::RGBA as i32,
        r,
        r,
        0,
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        Some(&checker(RES, CHECKS)),
    );
    g.generate_mipmap(gl::TEXTURE_2D);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR_MIPMAP_LINEAR as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
    g.bind_texture(gl::TEXTURE_CUBE_MAP, tex[1]);
    let face = checker(64, 8);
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
    g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);

    g.clear_color(0.1, 0.1, 0.12, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    g.enable(gl::DEPTH_TEST);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
    g.enable_client_state(gl::VERTEX_ARRAY);
    g.vertex_pointer(3, 0, &cp);
    let n = cp.len() as i32 / 3;

    // Left: atlas UVs.
    view(g, 0);
    g.bind_texture(gl::TEXTURE_2D, tex[0]);
    g.enable(gl::TEXTURE_2D);
    g.enable_client_state(gl::TEXTURE_COORD_ARRAY);
    g.tex_coord_pointer(2, 0, &cuv);
    g.draw_arrays(gl::TRIANGLES, 0, n);
    g.disable_client_state(gl::TEXTURE_COORD_ARRAY);
    g.disable(gl::TEXTURE_2D);

    // Right: NORMAL_MAP texgen into the checker cube map (eye-space normals; fine for a
    // single still view).
    view(g, (W / 2) as i32);
    g.bind_texture(gl::TEXTURE_CUBE_MAP, tex[1]);
    g.enable(gl::TEXTURE_CUBE_MAP);
    g.enable_client_state(gl::NORMAL_ARRAY);
    g.normal_pointer(0, &cn);
    for (c, cap) in [(gl::S, gl::TEXTURE_GEN_S), (gl::T, gl::TEXTURE_GEN_T), (gl::R, gl::TEXTURE_GEN_R)] {
        g.tex_gen_i(c, gl::TEXTURE_GEN_MODE, gl::NORMAL_MAP as i32);
        g.enable(cap);
    }
    g.draw_arrays(gl::TRIANGLES, 0, n);
    g.disable_client_state(gl::NORMAL_ARRAY);
    g.disable_client_state(gl::VERTEX_ARRAY);

    let img = ffvk::snapshot(g, W, H).expect("snapshot");
    if let Err(e) = img.save(&out) {
        eprintln!("cannot write {}: {e}", std::path::Path::new(&out).display());
        return ExitCode::FAILURE;
    }
    println!("wrote {}", std::path::Path::new(&out).display());
    ExitCode::SUCCESS
}
