//! The scene, written only against the [`Gl`] trait so it renders the same on ffvk and on
//! real GL (ffvk-ref).
//!
//! A frame is the slides' dynamic environment map (slide 125): six 90° views from the
//! reflector's centre, each copied into its cube face with glCopyTexImage2D, then a 7th
//! pass from the camera that draws the reflector with texgen REFLECTION_MAP (or NORMAL_MAP)
//! and the cube map. The static and sphere environments skip the six passes.

use ffvk::gl;
use ffvk::Gl;
use glam::{Mat3, Mat4, Vec3};

use crate::envmap::CubeImages;
use crate::shapes::{self, Mesh};
use crate::state::{is_mipmap_filter, DemoState, EnvKind, MapMode, Shape};

/// The slides' cube faces: (target, look direction, up), in the slides' order.
pub const CUBE_FACES: [(u32, [f32; 3], [f32; 3]); 6] = [
    (gl::TEXTURE_CUBE_MAP_POSITIVE_X, [1.0, 0.0, 0.0], [0.0, -1.0, 0.0]),
    (gl::TEXTURE_CUBE_MAP_NEGATIVE_X, [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]),
    (gl::TEXTURE_CUBE_MAP_NEGATIVE_Z, [0.0, 0.0, -1.0], [0.0, -1.0, 0.0]),
    (gl::TEXTURE_CUBE_MAP_POSITIVE_Z, [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]),
    (gl::TEXTURE_CUBE_MAP_POSITIVE_Y, [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]),
    (gl::TEXTURE_CUBE_MAP_NEGATIVE_Y, [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]),
];

/// GL face targets in GL order (+X, −X, +Y, −Y, +Z, −Z), matching [`CubeImages::faces`].
const GL_ORDER: [u32; 6] = [
    gl::TEXTURE_CUBE_MAP_POSITIVE_X,
    gl::TEXTURE_CUBE_MAP_NEGATIVE_X,
    gl::TEXTURE_CUBE_MAP_POSITIVE_Y,
    gl::TEXTURE_CUBE_MAP_NEGATIVE_Y,
    gl::TEXTURE_CUBE_MAP_POSITIVE_Z,
    gl::TEXTURE_CUBE_MAP_NEGATIVE_Z,
];

/// The reflector's centre (where the six environment views are taken from).
pub const CENTER: Vec3 = Vec3::ZERO;
/// Camera distance from the reflector.
pub const CAMERA_DISTANCE: f32 = 6.0;
/// Far plane of every pass.
const FAR: f64 = 200.0;
/// Edge of the generated sphere map.
const SPHERE_MAP_SIZE: u32 = 256;
/// Ground height (below the reflector, which has radius 1).
const GROUND_Y: f32 = -1.6;

/// GL objects and meshes of one context (texture names are per context).
pub struct Scene {
    meshes: Vec<(Shape, Mesh)>,
    dynamic_cube: u32,
    static_cube: u32,
    sphere_map: u32,
}

/// The camera position for an orbit state.
pub fn camera_eye(state: &DemoState) -> Vec3 {
    let (yaw, pitch) = (state.yaw.to_radians(), state.pitch.to_radians());
    CENTER + CAMERA_DISTANCE * Vec3::new(pitch.cos() * yaw.sin(), pitch.sin(), pitch.cos() * yaw.cos())
}

/// The camera's view matrix (what gluLookAt(eye, centre, +Y) builds).
pub fn view_matrix(state: &DemoState) -> Mat4 {
    Mat4::look_at_rh(camera_eye(state), CENTER, Vec3::Y)
}

impl Scene {
    /// Creates the textures and meshes. `env` is the static environment; the sphere map is
    /// made from it for the initial camera (sphere maps are view dependent, slide 117).
    pub fn new(g: &mut dyn Gl, state: &DemoState, env: &CubeImages, mesh: Option<Mesh>) -> Self {
        let mut meshes = vec![
            (Shape::Sphere, shapes::sphere(32, 64)),
            (Shape::Torus, shapes::torus(0.75, 0.32, 64, 24)),
            (Shape::Cube, shapes::cube()),
            (Shape::Teapot, shapes::teapot()),
        ];
        if let Some(m) = mesh {
            meshes.push((Shape::Mesh, m));
        }
        let names = g.gen_textures(3);
        let (dynamic_cube, static_cube, sphere_map) = (names[0], names[1], names[2]);
        // RGB rows are not 4-byte aligned in general.
        g.pixel_store_i(gl::UNPACK_ALIGNMENT, 1);
        g.bind_texture(gl::TEXTURE_CUBE_MAP, static_cube);
        for (face, img) in GL_ORDER.iter().zip(&env.faces) {
            let (w, h) = img.dimensions();
            g.tex_image_2d(
                *face,
                0,
                gl::RGB as i32,
                w as i32,
                h as i32,
                0,
                gl::RGB,
                gl::UNSIGNED_BYTE,
                Some(img.as_raw()),
            );
        }
        // A full chain up front, so every MIN filter of `f` is complete.
        g.generate_mipmap(gl::TEXTURE_CUBE_MAP);
        let eye_to_world = Mat3::from_mat4(view_matrix(state)).transpose();
        let sphere = env.sphere_map(SPHERE_MAP_SIZE, eye_to_world);
        g.bind_texture(gl::TEXTURE_2D, sphere_map);
        let n = SPHERE_MAP_SIZE as i32;
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGB as i32, n, n, 0, gl::RGB, gl::UNSIGNED_BYTE, Some(sphere.as_raw()));
        g.generate_mipmap(gl::TEXTURE_2D);
        g.bind_texture(gl::TEXTURE_2D, 0);
        g.bind_texture(gl::TEXTURE_CUBE_MAP, 0);
        Self { meshes, dynamic_cube, static_cube, sphere_map }
    }

    fn mesh(&self, shape: Shape) -> &Mesh {
        self.meshes.iter().find(|(s, _)| *s == shape).map_or(&self.meshes[0].1, |(_, m)| m)
    }
}

/// Renders one frame of `state` at animation time `t` (seconds) into the framebuffer.
/// Output depends only on the arguments (and the GL implementation).
pub fn draw_frame(g: &mut dyn Gl, scene: &Scene, state: &DemoState, t: f32) {
    g.enable(gl::DEPTH_TEST);
    g.disable(gl::LIGHTING);
    g.shade_model(gl::SMOOTH);
    let cm = state.cube_size as i32;

    if state.env == EnvKind::Dynamic {
        // Passes 1–6: the environment seen from the reflector's centre, one face each.
        g.bind_texture(gl::TEXTURE_CUBE_MAP, scene.dynamic_cube);
        for (face, dir, up) in CUBE_FACES {
            g.viewport(0, 0, cm, cm);
            g.matrix_mode(gl::PROJECTION);
            g.load_identity();
            g.glu_perspective(90.0, 1.0, 0.1, FAR);
            g.matrix_mode(gl::MODELVIEW);
            g.load_identity();
            let (c, d, u) = (CENTER.as_dvec3(), (CENTER + Vec3::from(dir)).as_dvec3(), Vec3::from(up).as_dvec3());
            g.glu_look_at(c.x, c.y, c.z, d.x, d.y, d.z, u.x, u.y, u.z);
            g.clear_color(0.0, 0.0, 0.0, 1.0);
            g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
            draw_environment(g, scene, CENTER, t);
            g.bind_texture(gl::TEXTURE_CUBE_MAP, scene.dynamic_cube);
            if state.cube_defined {
                g.copy_tex_sub_image_2d(face, 0, 0, 0, 0, 0, cm, cm);
            } else {
                g.copy_tex_image_2d(face, 0, gl::RGB, 0, 0, cm, cm, 0);
            }
        }
        if is_mipmap_filter(state.min_filter()) {
            // The copies replaced level 0 only; rebuild the chain the filter reads.
            g.generate_mipmap(gl::TEXTURE_CUBE_MAP);
        }
    }

    // Pass 7: the camera's view.
    let (w, h) = (state.width as i32, state.height as i32);
    g.viewport(0, 0, w, h);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.glu_perspective(45.0, f64::from(state.width) / f64::from(state.height.max(1)), 0.1, FAR);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    let eye = camera_eye(state);
    let (e, c) = (eye.as_dvec3(), CENTER.as_dvec3());
    g.glu_look_at(e.x, e.y, e.z, c.x, c.y, c.z, 0.0, 1.0, 0.0);
    g.clear_color(0.0, 0.0, 0.0, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    match state.env {
        EnvKind::Dynamic => draw_environment(g, scene, eye, t),
        // The static environments are the sky box alone (what the maps were made from).
        EnvKind::Static | EnvKind::Sphere => draw_sky(g, scene, eye),
    }
    draw_reflector(g, scene, state, t);
}

/// The reflective object with the environment map (the slides' 7th pass).
fn draw_reflector(g: &mut dyn Gl, scene: &Scene, state: &DemoState, t: f32) {
    let (target, tex) = match state.env {
        EnvKind::Dynamic => (gl::TEXTURE_CUBE_MAP, scene.dynamic_cube),
        EnvKind::Static => (gl::TEXTURE_CUBE_MAP, scene.static_cube),
        EnvKind::Sphere => (gl::TEXTURE_2D, scene.sphere_map),
    };
    g.bind_texture(target, tex);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
    let wrap = if state.repeat { gl::REPEAT } else { gl::CLAMP } as i32;
    g.tex_parameter_i(target, gl::TEXTURE_WRAP_S, wrap);
    g.tex_parameter_i(target, gl::TEXTURE_WRAP_T, wrap);
    g.tex_parameter_i(target, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
    g.tex_parameter_i(target, gl::TEXTURE_MIN_FILTER, state.min_filter() as i32);
    g.tex_env_f(gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS, state.lod_bias);

    let coords: &[(u32, u32)] = if target == gl::TEXTURE_2D {
        &[(gl::S, gl::TEXTURE_GEN_S), (gl::T, gl::TEXTURE_GEN_T)]
    } else {
        &[(gl::S, gl::TEXTURE_GEN_S), (gl::T, gl::TEXTURE_GEN_T), (gl::R, gl::TEXTURE_GEN_R)]
    };
    let mode = match (target, state.map_mode) {
        // A sphere map has one generation mode; `space` only affects cube maps.
        (gl::TEXTURE_2D, _) => gl::SPHERE_MAP,
        (_, MapMode::Reflection) => gl::REFLECTION_MAP,
        (_, MapMode::Normal) => gl::NORMAL_MAP,
    };
    for &(coord, cap) in coords {
        g.tex_gen_i(coord, gl::TEXTURE_GEN_MODE, mode as i32);
        g.enable(cap);
    }
    g.enable(target);

    // REFLECTION_MAP / NORMAL_MAP give eye-space vectors; the inverse view rotation turns
    // them back into world space so the map stays fixed while the camera orbits
    // (ARB_texture_cube_map's application note). Sphere maps are defined in eye space.
    g.matrix_mode(gl::TEXTURE);
    if target == gl::TEXTURE_CUBE_MAP {
        let inv = Mat4::from_mat3(Mat3::from_mat4(view_matrix(state)).transpose());
        g.load_matrix_f(&inv.to_cols_array());
    } else {
        g.load_identity();
    }
    if state.negate {
        g.scale_f(-1.0, -1.0, -1.0);
    }
    g.matrix_mode(gl::MODELVIEW);

    g.color3f(1.0, 1.0, 1.0);
    g.push_matrix();
    // A slow spin, so shapes other than the sphere show the map sliding over them.
    g.rotate_f(t * 20.0, 0.0, 1.0, 0.0);
    draw_mesh(g, scene.mesh(state.shape));
    g.pop_matrix();

    g.disable(target);
    for &(_, cap) in coords {
        g.disable(cap);
    }
    g.matrix_mode(gl::TEXTURE);
    g.load_identity();
    g.matrix_mode(gl::MODELVIEW);
}

fn draw_mesh(g: &mut dyn Gl, m: &Mesh) {
    g.enable_client_state(gl::VERTEX_ARRAY);
    g.enable_client_state(gl::NORMAL_ARRAY);
    g.vertex_pointer(3, 0, &m.positions);
    g.normal_pointer(0, &m.normals);
    g.draw_elements_u32(gl::TRIANGLES, &m.indices);
    g.disable_client_state(gl::NORMAL_ARRAY);
    g.disable_client_state(gl::VERTEX_ARRAY);
}

/// The dynamic environment as seen from `eye`: sky box, ground and six moving cubes.
fn draw_environment(g: &mut dyn Gl, scene: &Scene, eye: Vec3, t: f32) {
    draw_sky(g, scene, eye);
    draw_ground(g);
    const COLORS: [[f32; 3]; 6] =
        [[0.9, 0.15, 0.1], [0.1, 0.8, 0.2], [0.15, 0.3, 0.95], [0.95, 0.85, 0.1], [0.85, 0.2, 0.85], [0.1, 0.85, 0.9]];
    for (i, c) in COLORS.iter().enumerate() {
        let a = t * 0.6 + i as f32 * std::f32::consts::TAU / 6.0;
        let y = 0.6 * (t * 1.3 + i as f32).sin();
        g.push_matrix();
        g.translate_f(2.6 * a.cos(), y, 2.6 * a.sin());
        g.rotate_f(t * 50.0 + i as f32 * 30.0, 0.3, 1.0, 0.2);
        draw_colored_cube(g, 0.35, *c);
        g.pop_matrix();
    }
}

/// A box at infinity around `eye`, textured with the static cube map by direction.
fn draw_sky(g: &mut dyn Gl, scene: &Scene, eye: Vec3) {
    g.bind_texture(gl::TEXTURE_CUBE_MAP, scene.static_cube);
    g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_WRAP_S, gl::CLAMP_TO_EDGE as i32);
    g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_WRAP_T, gl::CLAMP_TO_EDGE as i32);
    g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
    g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
    g.enable(gl::TEXTURE_CUBE_MAP);
    // Drawn first without depth writes, so everything else is in front of it.
    g.depth_mask(false);
    g.push_matrix();
    g.translate_f(eye.x, eye.y, eye.z);
    let s = 50.0;
    g.begin(gl::QUADS);
    for axis in 0..3 {
        for sign in [1.0f32, -1.0] {
            let mut n = Vec3::ZERO;
            n[axis] = sign;
            let t1 = n.any_orthonormal_vector();
            let t2 = n.cross(t1);
            for (a, b) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                let d = n + t1 * a + t2 * b;
                g.tex_coord3f(d.x, d.y, d.z);
                g.vertex3f(d.x * s, d.y * s, d.z * s);
            }
        }
    }
    g.end();
    g.pop_matrix();
    g.depth_mask(true);
    g.disable(gl::TEXTURE_CUBE_MAP);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
}

/// A checkerboard floor under the reflector.
fn draw_ground(g: &mut dyn Gl) {
    let n = 10;
    g.begin(gl::QUADS);
    for i in -n..n {
        for j in -n..n {
            let c = if (i + j) & 1 == 0 { [0.75, 0.75, 0.72] } else { [0.25, 0.3, 0.35] };
            g.color3f(c[0], c[1], c[2]);
            let (x, z) = (i as f32, j as f32);
            g.vertex3f(x, GROUND_Y, z);
            g.vertex3f(x, GROUND_Y, z + 1.0);
            g.vertex3f(x + 1.0, GROUND_Y, z + 1.0);
            g.vertex3f(x + 1.0, GROUND_Y, z);
        }
    }
    g.end();
}

/// A cube of half-size `h`, one colour, each face a little darker or lighter so edges show
/// without lighting.
fn draw_colored_cube(g: &mut dyn Gl, h: f32, c: [f32; 3]) {
    g.begin(gl::QUADS);
    for axis in 0..3 {
        for sign in [1.0f32, -1.0] {
            let mut n = Vec3::ZERO;
            n[axis] = sign;
            let k = [1.0, 0.55, 0.8][axis] * if sign > 0.0 { 1.0 } else { 0.7 };
            g.color3f(c[0] * k, c[1] * k, c[2] * k);
            let t1 = n.any_orthonormal_vector();
            let t2 = n.cross(t1);
            for (a, b) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                let p = (n + t1 * a + t2 * b) * h;
                g.vertex3f(p.x, p.y, p.z);
            }
        }
    }
    g.end();
}
