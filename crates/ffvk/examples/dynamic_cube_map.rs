//! The lecture's dynamic cube environment map (slides 125–128), line for line:
//! six 90° views from the mirror's centre, each copied into its cube face with
//! glCopyTexImage2D, then a 7th pass with GL_REFLECTION_MAP.
//!
//! `cargo run --release -p ffvk --example dynamic_cube_map -- out.png`

use ffvk::{gl, Gl};

const CM_SIZE: i32 = 512;
const W: i32 = 1024;
const H: i32 = 768;

/// Face order, view directions and up vectors of the slides.
const CM_DIR: [[f64; 3]; 6] =
    [[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [0.0, -1.0, 0.0]];
const CM_UP: [[f64; 3]; 6] =
    [[0.0, -1.0, 0.0], [0.0, -1.0, 0.0], [0.0, -1.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, -1.0]];
const CM_FACE: [u32; 6] = [
    gl::TEXTURE_CUBE_MAP_POSITIVE_X,
    gl::TEXTURE_CUBE_MAP_NEGATIVE_X,
    gl::TEXTURE_CUBE_MAP_NEGATIVE_Z,
    gl::TEXTURE_CUBE_MAP_POSITIVE_Z,
    gl::TEXTURE_CUBE_MAP_POSITIVE_Y,
    gl::TEXTURE_CUBE_MAP_NEGATIVE_Y,
];

/// Six coloured cubes around the origin.
fn draw_scene(g: &mut dyn Gl) {
    let around =
        [(3.0, 0.0, 0.0), (-3.0, 0.0, 0.0), (0.0, 3.0, 0.0), (0.0, -3.0, 0.0), (0.0, 0.0, 3.0), (0.0, 0.0, -3.0)];
    let colors = [(1.0, 0.2, 0.2), (0.2, 1.0, 1.0), (0.2, 1.0, 0.2), (1.0, 0.2, 1.0), (0.2, 0.2, 1.0), (1.0, 1.0, 0.2)];
    for ((x, y, z), (r, gr, b)) in around.into_iter().zip(colors) {
        g.push_matrix();
        g.translate_f(x, y, z);
        g.color3f(r, gr, b);
        g.begin(gl::QUADS);
        let s = 0.7;
        for (axis, sign) in [(0, 1.0f32), (0, -1.0), (1, 1.0), (1, -1.0), (2, 1.0), (2, -1.0)] {
            let corners = [(-s, -s), (s, -s), (s, s), (-s, s)];
            for (u, v) in corners {
                let (u, v) = if sign > 0.0 { (u, v) } else { (v, u) };
                let p = match axis {
                    0 => [sign * s, u, v],
                    1 => [v, sign * s, u],
                    _ => [u, v, sign * s],
                };
                g.vertex3f(p[0], p[1], p[2]);
            }
        }
        g.end();
        g.pop_matrix();
    }
}

fn draw_sphere(g: &mut dyn Gl, r: f32) {
    use std::f32::consts::PI;
    let (slices, stacks) = (64, 32);
    for i in 0..stacks {
        let (t0, t1) = (PI * i as f32 / stacks as f32, PI * (i + 1) as f32 / stacks as f32);
        g.begin(gl::QUAD_STRIP);
        for j in 0..=slices {
            let p = 2.0 * PI * j as f32 / slices as f32;
            for t in [t0, t1] {
                let (x, y, z) = (t.sin() * p.cos(), t.cos(), t.sin() * p.sin());
                g.normal3f(x, y, z);
                g.vertex3f(r * x, r * y, r * z);
            }
        }
        g.end();
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args().nth(1).unwrap_or_else(|| "dynamic_cube_map.png".into());
    let mut ctx = ffvk::create(&ffvk::Options::new(W as u32, H as u32))?;
    let g: &mut dyn Gl = &mut ctx;
    let center = [0.0f64; 3];
    let tex = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_CUBE_MAP, tex);
    g.enable(gl::DEPTH_TEST);
    g.clear_color(0.15, 0.15, 0.2, 1.0);

    // Passes 1-6: one per cube face.
    for i in 0..6 {
        g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        g.viewport(0, 0, CM_SIZE, CM_SIZE);
        g.matrix_mode(gl::PROJECTION);
        g.load_identity();
        g.glu_perspective(90.0, 1.0, 0.1, 20.0);
        g.matrix_mode(gl::MODELVIEW);
        g.load_identity();
        let d = CM_DIR[i];
        let u = CM_UP[i];
        g.glu_look_at(
            center[0],
            center[1],
            center[2],
            center[0] + d[0],
            center[1] + d[1],
            center[2] + d[2],
            u[0],
            u[1],
            u[2],
        );
        draw_scene(g);
        g.copy_tex_image_2d(CM_FACE[i], 0, gl::RGB, 0, 0, CM_SIZE, CM_SIZE, 0);
    }

    // Pass 7: the viewer's image with the mirror.
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    g.viewport(0, 0, W, H);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.glu_perspective(50.0, W as f64 / H as f64, 0.5, 30.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.glu_look_at(4.0, 3.5, 7.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    draw_scene(g);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
    g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_WRAP_S, gl::CLAMP as i32);
    g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_WRAP_T, gl::CLAMP as i32);
    g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
    g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    g.tex_gen_i(gl::S, gl::TEXTURE_GEN_MODE, gl::REFLECTION_MAP as i32);
    g.tex_gen_i(gl::T, gl::TEXTURE_GEN_MODE, gl::REFLECTION_MAP as i32);
    g.tex_gen_i(gl::R, gl::TEXTURE_GEN_MODE, gl::REFLECTION_MAP as i32);
    g.enable(gl::TEXTURE_GEN_S);
    g.enable(gl::TEXTURE_GEN_T);
    g.enable(gl::TEXTURE_GEN_R);
    g.enable(gl::TEXTURE_CUBE_MAP);
    g.color3f(1.0, 1.0, 1.0);
    draw_sphere(g, 1.8);
    g.disable(gl::TEXTURE_GEN_S);
    g.disable(gl::TEXTURE_GEN_T);
    g.disable(gl::TEXTURE_GEN_R);
    g.disable(gl::TEXTURE_CUBE_MAP);

    let img = ffvk::snapshot(g, W as u32, H as u32).expect("snapshot");
    img.save(&out)?;
    let stats = ctx.backend().stats();
    println!("wrote {out}; glCopyTexImage2D calls rendered straight into faces: {}", stats.elided_copies);
    Ok(())
}
