//! The lecture's dynamic cube-map scene (slides' 7-pass program), written once against
//! [`ffvk_gl::Gl`] so the conformance tests, the soak run and the benchmarks issue the
//! same calls through ffvk and through real GL.  (`crates/ffvk/examples/dynamic_cube_map.rs`
//! keeps its own copy on purpose: it shows the slides' code line for line.)

use ffvk_gl::consts as gl;
use ffvk_gl::Gl;

/// The slides' face order, view directions and up vectors for the six cube-map passes,
/// with each face's target.
pub const SLIDE_FACES: [([f64; 3], [f64; 3], u32); 6] = [
    ([1.0, 0.0, 0.0], [0.0, -1.0, 0.0], gl::TEXTURE_CUBE_MAP_POSITIVE_X),
    ([-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], gl::TEXTURE_CUBE_MAP_NEGATIVE_X),
    ([0.0, 0.0, -1.0], [0.0, -1.0, 0.0], gl::TEXTURE_CUBE_MAP_NEGATIVE_Z),
    ([0.0, 0.0, 1.0], [0.0, -1.0, 0.0], gl::TEXTURE_CUBE_MAP_POSITIVE_Z),
    ([0.0, 1.0, 0.0], [0.0, 0.0, 1.0], gl::TEXTURE_CUBE_MAP_POSITIVE_Y),
    ([0.0, -1.0, 0.0], [0.0, 0.0, -1.0], gl::TEXTURE_CUBE_MAP_NEGATIVE_Y),
];

/// Tessellation (slices, stacks) of the mirror sphere of the 7th pass.
pub const SPHERE: (u32, u32) = (48, 24);

/// A UV sphere of radius `r` with normals, drawn as legacy code draws it (one quad strip
/// per stack).
pub fn sphere(g: &mut dyn Gl, r: f32, slices: u32, stacks: u32) {
    use std::f32::consts::PI;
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

/// The six cubes of the environment: centre (distance 3 from the origin) and colour.
pub const CUBES: [([f32; 3], [f32; 3]); 6] = [
    ([3.0, 0.0, 0.0], [1.0, 0.2, 0.2]),
    ([-3.0, 0.0, 0.0], [0.2, 1.0, 1.0]),
    ([0.0, 3.0, 0.0], [0.2, 1.0, 0.2]),
    ([0.0, -3.0, 0.0], [1.0, 0.2, 1.0]),
    ([0.0, 0.0, 3.0], [0.2, 0.2, 1.0]),
    ([0.0, 0.0, -3.0], [1.0, 1.0, 0.2]),
];

/// A unit cube's faces (corners ±1), counter-clockwise from outside; face i is shaded by
/// 0.6 + 0.08·i.
pub const CUBE_FACES: [[[f32; 3]; 4]; 6] = [
    [[1.0, -1.0, -1.0], [1.0, 1.0, -1.0], [1.0, 1.0, 1.0], [1.0, -1.0, 1.0]],
    [[-1.0, -1.0, 1.0], [-1.0, 1.0, 1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, -1.0]],
    [[-1.0, 1.0, -1.0], [-1.0, 1.0, 1.0], [1.0, 1.0, 1.0], [1.0, 1.0, -1.0]],
    [[-1.0, -1.0, -1.0], [1.0, -1.0, -1.0], [1.0, -1.0, 1.0], [-1.0, -1.0, 1.0]],
    [[-1.0, -1.0, 1.0], [1.0, -1.0, 1.0], [1.0, 1.0, 1.0], [-1.0, 1.0, 1.0]],
    [[1.0, -1.0, -1.0], [-1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [1.0, 1.0, -1.0]],
];

/// Half the edge of each environment cube.
pub const CUBE_HALF: f32 = 0.7;

/// The environment the cube map captures: the six [`CUBES`] (36 quads), each tilted by
/// 30° + `spin` about (1, 1, 0).
pub fn six_cubes(g: &mut dyn Gl, spin: f32) {
    for (p, c) in CUBES {
        g.push_matrix();
        g.translate_f(p[0], p[1], p[2]);
        g.rotate_f(30.0 + spin, 1.0, 1.0, 0.0);
        g.begin(gl::QUADS);
        for (i, f) in CUBE_FACES.iter().enumerate() {
            let k = 0.6 + 0.08 * i as f32;
            g.color3f(c[0] * k, c[1] * k, c[2] * k);
            for v in f {
                g.vertex3f(v[0] * CUBE_HALF, v[1] * CUBE_HALF, v[2] * CUBE_HALF);
            }
        }
        g.end();
        g.pop_matrix();
    }
}

/// A cube map with six `cm`² RGB faces and no data, bound: the target of the capture
/// passes.
pub fn empty_cube_texture(g: &mut dyn Gl, cm: i32) -> u32 {
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_CUBE_MAP, t);
    for f in 0..6 {
        g.tex_image_2d(
            gl::TEXTURE_CUBE_MAP_POSITIVE_X + f,
            0,
            gl::RGB as i32,
            cm,
            cm,
            0,
            gl::RGB,
            gl::UNSIGNED_BYTE,
            None,
        );
    }
    t
}

/// One capture pass's camera: clears to the slides' grey, sets a `cm`² viewport, a 90°
/// projection and a camera at the origin looking along `dir`.
pub fn face_camera(g: &mut dyn Gl, cm: i32, dir: [f64; 3], up: [f64; 3]) {
    g.clear_color(0.3, 0.3, 0.35, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    g.viewport(0, 0, cm, cm);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.glu_perspective(90.0, 1.0, 0.1, 20.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.glu_look_at(0.0, 0.0, 0.0, dir[0], dir[1], dir[2], up[0], up[1], up[2]);
}

/// The slides' six capture passes: each face of the bound cube map is rendered in the
/// framebuffer and copied with glCopyTexImage2D (`cm`² faces, environment turned by
/// `spin`).
pub fn copy_passes(g: &mut dyn Gl, cm: i32, spin: f32) {
    g.enable(gl::DEPTH_TEST);
    for (dir, up, face) in SLIDE_FACES {
        face_camera(g, cm, dir, up);
        six_cubes(g, spin);
        g.copy_tex_image_2d(face, 0, gl::RGB, 0, 0, cm, cm, 0);
    }
}

/// The 7th pass: the environment and a mirror sphere reflecting the bound cube map
/// (REFLECTION_MAP on S, T, R; legacy GL_CLAMP), seen from (0, 1, 7) in a `w`×`h`
/// viewport.
pub fn mirror_pass(g: &mut dyn Gl, w: u32, h: u32, spin: f32) {
    g.clear_color(0.0, 0.0, 0.0, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    g.viewport(0, 0, w as i32, h as i32);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.glu_perspective(50.0, w as f64 / h as f64, 0.5, 30.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.glu_look_at(0.0, 1.0, 7.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    six_cubes(g, spin);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
    g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_WRAP_S, gl::CLAMP as i32);
    g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_WRAP_T, gl::CLAMP as i32);
    g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
    g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    reflection_texgen(g);
    g.enable(gl::TEXTURE_CUBE_MAP);
    g.color3f(1.0, 1.0, 1.0);
    sphere(g, 1.8, SPHERE.0, SPHERE.1);
    g.disable(gl::TEXTURE_GEN_S);
    g.disable(gl::TEXTURE_GEN_T);
    g.disable(gl::TEXTURE_GEN_R);
    g.disable(gl::TEXTURE_CUBE_MAP);
}

/// Reflection-vector texture coordinates (REFLECTION_MAP on S, T and R), enabled.
pub fn reflection_texgen(g: &mut dyn Gl) {
    for c in [gl::S, gl::T, gl::R] {
        g.tex_gen_i(c, gl::TEXTURE_GEN_MODE, gl::REFLECTION_MAP as i32);
    }
    g.enable(gl::TEXTURE_GEN_S);
    g.enable(gl::TEXTURE_GEN_T);
    g.enable(gl::TEXTURE_GEN_R);
}
