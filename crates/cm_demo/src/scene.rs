//! The scene, written only against the [`Gl`] trait so it renders the same on ffvk and on
//! real GL (ffvk-ref).
//!
//! A frame is the slides' dynamic environment map (slide 125): six 90° views from the
//! reflector's centre, each copied into its cube face with glCopyTexImage2D, then a 7th
//! pass from the camera that draws the reflector with texgen REFLECTION_MAP (or NORMAL_MAP)
//! and the cube map. The static and sphere environments skip the six passes; the
//! dual-paraboloid one adds two passes that turn the fresh cube map into paraboloid maps.
//! The atlas mode draws the shape through its `ffvk-atlas` UVs instead ([`crate::atlas`]).

use std::cell::RefCell;

use ffvk::gl;
use ffvk::Gl;
use ffvk_gl::envmap as dp;
use glam::{Mat3, Mat4, Vec3};

use crate::atlas::{self, AtlasMesh};
use crate::envmap::CubeImages;
use crate::polycube::{self, PolycubeMesh};
use crate::shapes::{self, Mesh};
use crate::state::{is_mipmap_filter, AtlasBake, DemoState, EnvKind, MapMode, Shape};
use ffvk_gl::polycube::PolycubeIndex;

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
/// Largest paraboloid map edge (each map is min(this, cube size)²).
pub const MAX_PARABOLOID_SIZE: u32 = 256;
/// Tessellation of the square drawn to generate a paraboloid map: the look-up direction is
/// interpolated per vertex, so the grid bounds the generated map's angular error.
const PARABOLOID_GRID: u32 = 64;
/// Face edge of the checkerboard cube map (the contact sheet's atlas comparison).
const CHECKER_CUBE_SIZE: u32 = 64;
/// Checkerboard squares along a checker cube face.
const CHECKER_CUBE_CHECKS: u32 = 8;

/// One shape's atlas on this context: the CPU result and its two textures, or why it
/// failed (then the shape falls back to the environment map).
struct AtlasEntry {
    mesh: AtlasMesh,
    checker_tex: u32,
    normals_tex: u32,
    signal_tex: u32,
}

/// One shape's polycube on this context: the mesh and its tile-atlas texture (with the
/// index attached), or none when the shape has no polycube.
struct PolycubeEntry {
    mesh: PolycubeMesh,
    tex: u32,
    /// The same signal in a cube map by central projection (the sheet's cube-map cell).
    cube_tex: u32,
}

/// GL objects and meshes of one context (texture names are per context).
pub struct Scene {
    meshes: Vec<(Shape, Mesh)>,
    dynamic_cube: u32,
    static_cube: u32,
    sphere_map: u32,
    paraboloid_front: u32,
    paraboloid_back: u32,
    checker_cube: u32,
    /// Atlases are made on first use, once per shape: charting a mesh takes far longer
    /// than a frame, and `draw_frame` only borrows the scene.
    atlases: RefCell<Vec<(Shape, Option<AtlasEntry>)>>,
    /// Polycubes, made on first use like the atlases.
    polycubes: RefCell<Vec<(Shape, Option<PolycubeEntry>)>>,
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
        let names = g.gen_textures(6);
        let (dynamic_cube, static_cube, sphere_map) = (names[0], names[1], names[2]);
        let (paraboloid_front, paraboloid_back, checker_cube) = (names[3], names[4], names[5]);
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
        // The same checkerboard on every face: NORMAL_MAP on it is the cube-map way of
        // texturing a shape without UVs, to compare with the atlas checker.
        let n = CHECKER_CUBE_SIZE;
        let cell = n / CHECKER_CUBE_CHECKS;
        let face: Vec<u8> = (0..n * n)
            .flat_map(|i| {
                let light = ((i % n) / cell + (i / n) / cell).is_multiple_of(2);
                if light {
                    [235u8, 235, 225]
                } else {
                    [50, 90, 170]
                }
            })
            .collect();
        g.bind_texture(gl::TEXTURE_CUBE_MAP, checker_cube);
        for target in GL_ORDER {
            let n = n as i32;
            g.tex_image_2d(target, 0, gl::RGB as i32, n, n, 0, gl::RGB, gl::UNSIGNED_BYTE, Some(&face));
        }
        g.generate_mipmap(gl::TEXTURE_CUBE_MAP);
        g.bind_texture(gl::TEXTURE_2D, 0);
        g.bind_texture(gl::TEXTURE_CUBE_MAP, 0);
        Self {
            meshes,
            dynamic_cube,
            static_cube,
            sphere_map,
            paraboloid_front,
            paraboloid_back,
            checker_cube,
            atlases: RefCell::new(Vec::new()),
            polycubes: RefCell::new(Vec::new()),
        }
    }

    fn mesh(&self, shape: Shape) -> &Mesh {
        self.meshes.iter().find(|(s, _)| *s == shape).map_or(&self.meshes[0].1, |(_, m)| m)
    }

    /// The shape's atlas textures, made (CPU atlas, bake, upload) on first use.
    fn with_atlas<R>(&self, g: &mut dyn Gl, shape: Shape, f: impl FnOnce(&mut dyn Gl, &AtlasEntry) -> R) -> Option<R> {
        let mut cache = self.atlases.borrow_mut();
        let i = match cache.iter().position(|(s, _)| *s == shape) {
            Some(i) => i,
            None => {
                let entry = match atlas::build(self.mesh(shape)) {
                    Ok(mesh) => {
                        log::info!("cm_demo: {} atlas: {} charts", shape.name(), mesh.charts);
                        let names = g.gen_textures(3);
                        let n = atlas::RESOLUTION as i32;
                        for (tex, data) in
                            [(names[0], &mesh.checker), (names[1], &mesh.normals), (names[2], &mesh.signal)]
                        {
                            g.bind_texture(gl::TEXTURE_2D, tex);
                            g.tex_image_2d(
                                gl::TEXTURE_2D,
                                0,
                                gl::RGBA as i32,
                                n,
                                n,
                                0,
                                gl::RGBA,
                                gl::UNSIGNED_BYTE,
                                Some(data),
                            );
                            // Box-filtered levels average charts with their neighbours and
                            // the background once a texel spans more than the gutter.
                            g.generate_mipmap(gl::TEXTURE_2D);
                        }
                        g.bind_texture(gl::TEXTURE_2D, 0);
                        Some(AtlasEntry { mesh, checker_tex: names[0], normals_tex: names[1], signal_tex: names[2] })
                    }
                    Err(e) => {
                        log::warn!("cm_demo: no atlas for the {}: {e}", shape.name());
                        None
                    }
                };
                cache.push((shape, entry));
                cache.len() - 1
            }
        };
        cache[i].1.as_ref().map(|e| f(g, e))
    }
}

impl Scene {
    /// The shape's polycube texture, made (CPU polycube, bake, upload) on first use.
    fn with_polycube<R>(
        &self,
        g: &mut dyn Gl,
        shape: Shape,
        f: impl FnOnce(&mut dyn Gl, &PolycubeEntry) -> R,
    ) -> Option<R> {
        let mut cache = self.polycubes.borrow_mut();
        let i = match cache.iter().position(|(s, _)| *s == shape) {
            Some(i) => i,
            None => {
                let entry = match polycube::build_mesh(self.mesh(shape)) {
                    Ok(mesh) => {
                        log::info!("cm_demo: {} polycube: {} cubes", shape.name(), mesh.cubes);
                        let tex = g.gen_textures(1)[0];
                        g.bind_texture(gl::TEXTURE_2D, tex);
                        for (l, (w, h, data)) in mesh.levels.iter().enumerate() {
                            let (w, h) = (*w as i32, *h as i32);
                            g.tex_image_2d(
                                gl::TEXTURE_2D,
                                l as i32,
                                gl::RGBA as i32,
                                w,
                                h,
                                0,
                                gl::RGBA,
                                gl::UNSIGNED_BYTE,
                                Some(data),
                            );
                        }
                        let ix = &mesh.index;
                        g.polycube_image(Some(&PolycubeIndex {
                            origin: ix.origin.to_array(),
                            dims: ix.dims.to_array(),
                            texels: &ix.texels,
                            tile: polycube::TILE,
                            gutter: polycube::GUTTER,
                            implicit_lod: false,
                        }));
                        g.bind_texture(gl::TEXTURE_2D, 0);
                        let cube_tex = g.gen_textures(1)[0];
                        g.bind_texture(gl::TEXTURE_CUBE_MAP, cube_tex);
                        let n = polycube::CUBE_SIZE as i32;
                        for (target, face) in GL_ORDER.into_iter().zip(&mesh.cube) {
                            g.tex_image_2d(
                                target,
                                0,
                                gl::RGBA as i32,
                                n,
                                n,
                                0,
                                gl::RGBA,
                                gl::UNSIGNED_BYTE,
                                Some(face),
                            );
                        }
                        g.generate_mipmap(gl::TEXTURE_CUBE_MAP);
                        g.bind_texture(gl::TEXTURE_CUBE_MAP, 0);
                        Some(PolycubeEntry { mesh, tex, cube_tex })
                    }
                    Err(e) => {
                        log::warn!("cm_demo: no polycube for the {}: {e}", shape.name());
                        None
                    }
                };
                cache.push((shape, entry));
                cache.len() - 1
            }
        };
        cache[i].1.as_ref().map(|e| f(g, e))
    }
}

/// Renders one frame of `state` at animation time `t` (seconds) into the framebuffer.
/// Output depends only on the arguments (and the GL implementation).
pub fn draw_frame(g: &mut dyn Gl, scene: &Scene, state: &DemoState, t: f32) {
    g.enable(gl::DEPTH_TEST);
    g.disable(gl::LIGHTING);
    g.shade_model(gl::SMOOTH);
    let cm = state.cube_size as i32;

    if state.env.renders_cube() {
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
    if state.env == EnvKind::DualParaboloid {
        // Passes 7–8: the fresh cube map resampled into the two paraboloid maps.
        draw_paraboloid_maps(g, scene, state);
    }

    // Pass 7: the camera's view.
    let (w, h) = (state.width as i32, state.height as i32);
    g.viewport(0, 0, w, h);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.glu_perspective(
        45.0 / f64::from(state.zoom.max(0.01)),
        f64::from(state.width) / f64::from(state.height.max(1)),
        0.1,
        FAR,
    );
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    let eye = camera_eye(state);
    let (e, c) = (eye.as_dvec3(), CENTER.as_dvec3());
    g.glu_look_at(e.x, e.y, e.z, c.x, c.y, c.z, 0.0, 1.0, 0.0);
    g.clear_color(0.0, 0.0, 0.0, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    match state.env {
        EnvKind::Dynamic | EnvKind::DualParaboloid => draw_environment(g, scene, eye, t),
        // The static environments are the sky box alone (what the maps were made from).
        EnvKind::Static | EnvKind::Sphere => draw_sky(g, scene, eye),
    }
    draw_reflector(g, scene, state, t);
}

/// Renders the front and back paraboloid maps of the dynamic cube map into the paraboloid
/// textures, min([`MAX_PARABOLOID_SIZE`], cube size)² each.
fn draw_paraboloid_maps(g: &mut dyn Gl, scene: &Scene, state: &DemoState) {
    let n = state.cube_size.min(MAX_PARABOLOID_SIZE) as i32;
    // The generation reads level 0 per fragment; the `f` filter is about the reflector, and
    // a mipmap filter here would need a chain the copies just made stale.
    g.bind_texture(gl::TEXTURE_CUBE_MAP, scene.dynamic_cube);
    g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
    g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
    g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_WRAP_S, gl::CLAMP_TO_EDGE as i32);
    g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_WRAP_T, gl::CLAMP_TO_EDGE as i32);
    g.disable(gl::DEPTH_TEST);
    g.viewport(0, 0, n, n);
    for (tex, front) in [(scene.paraboloid_front, true), (scene.paraboloid_back, false)] {
        // Alpha 0 outside the disc is the mask the two-unit look-up blends with.
        g.clear_color(0.0, 0.0, 0.0, 0.0);
        g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        dp::draw_paraboloid_from_cube(g, scene.dynamic_cube, front, PARABOLOID_GRID);
        g.bind_texture(gl::TEXTURE_2D, tex);
        g.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA, 0, 0, n, n, 0);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
        // The default (0,0,0,0) border: look-ups past the disc get alpha 0 as well.
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::CLAMP_TO_BORDER as i32);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_T, gl::CLAMP_TO_BORDER as i32);
    }
    g.bind_texture(gl::TEXTURE_2D, 0);
    g.enable(gl::DEPTH_TEST);
    // The generation leaves the current colour's alpha at the rim's 0; the sky drawn next
    // (REPLACE on an RGB map keeps the primary alpha) would make the frame transparent.
    g.color4f(1.0, 1.0, 1.0, 1.0);
}

/// Draws the shape with its spin (so shapes other than the sphere show the map sliding
/// over them).
fn draw_spun(g: &mut dyn Gl, t: f32, draw: impl FnOnce(&mut dyn Gl)) {
    g.color3f(1.0, 1.0, 1.0);
    g.push_matrix();
    g.rotate_f(t * 20.0, 0.0, 1.0, 0.0);
    draw(g);
    g.pop_matrix();
}

/// The inverse of the view's rotation (times the `m` negation): turns the eye-space
/// vectors of REFLECTION_MAP / NORMAL_MAP back into world space, so the map stays fixed
/// while the camera orbits (ARB_texture_cube_map's application note).
fn eye_to_world(state: &DemoState) -> Mat4 {
    let inv = Mat4::from_mat3(Mat3::from_mat4(view_matrix(state)).transpose());
    if state.negate {
        inv * Mat4::from_scale(Vec3::splat(-1.0))
    } else {
        inv
    }
}

/// The shape through its atlas UVs: REPLACE, trilinear. False when it has no atlas.
fn draw_atlas_textured(g: &mut dyn Gl, scene: &Scene, state: &DemoState, t: f32) -> bool {
    scene
        .with_atlas(g, state.shape, |g, a| {
            let tex = match state.bake {
                _ if state.atlas_signal => a.signal_tex,
                AtlasBake::Checker => a.checker_tex,
                AtlasBake::Normals => a.normals_tex,
            };
            g.bind_texture(gl::TEXTURE_2D, tex);
            g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::CLAMP_TO_EDGE as i32);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_T, gl::CLAMP_TO_EDGE as i32);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR_MIPMAP_LINEAR as i32);
            // `a`/`z` push the look-up into the levels that bleed.
            g.tex_env_f(gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS, state.lod_bias);
            g.enable(gl::TEXTURE_2D);
            draw_spun(g, t, |g| {
                g.enable_client_state(gl::VERTEX_ARRAY);
                g.enable_client_state(gl::TEXTURE_COORD_ARRAY);
                g.vertex_pointer(3, 0, &a.mesh.positions);
                g.tex_coord_pointer(2, 0, &a.mesh.uvs);
                g.draw_arrays(gl::TRIANGLES, 0, a.mesh.corner_count() as i32);
                g.disable_client_state(gl::TEXTURE_COORD_ARRAY);
                g.disable_client_state(gl::VERTEX_ARRAY);
            });
            g.disable(gl::TEXTURE_2D);
            g.tex_env_f(gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS, 0.0);
            g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
        })
        .is_some()
}

/// The shape through its polycube texture (REPLACE, trilinear), inside the polycube drawn
/// as a wireframe of cubes. False when it has no polycube.
fn draw_polycube_textured(g: &mut dyn Gl, scene: &Scene, state: &DemoState, t: f32) -> bool {
    scene
        .with_polycube(g, state.shape, |g, p| {
            g.bind_texture(gl::TEXTURE_2D, p.tex);
            g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::CLAMP_TO_EDGE as i32);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_T, gl::CLAMP_TO_EDGE as i32);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR_MIPMAP_LINEAR as i32);
            g.tex_env_f(gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS, state.lod_bias);
            draw_spun(g, t, |g| {
                g.enable(gl::TEXTURE_2D);
                g.enable_client_state(gl::VERTEX_ARRAY);
                g.enable_client_state(gl::TEXTURE_COORD_ARRAY);
                g.vertex_pointer(3, 0, &p.mesh.positions);
                g.tex_coord_pointer(3, 0, &p.mesh.coords);
                g.draw_arrays(gl::TRIANGLES, 0, p.mesh.positions.len() as i32 / 3);
                g.disable_client_state(gl::TEXTURE_COORD_ARRAY);
                g.disable(gl::TEXTURE_2D);
                g.color3f(1.0, 0.8, 0.2);
                g.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
                g.vertex_pointer(3, 0, &p.mesh.wire);
                g.draw_arrays(gl::TRIANGLES, 0, p.mesh.wire.len() as i32 / 3);
                g.polygon_mode(gl::FRONT_AND_BACK, gl::FILL);
                g.disable_client_state(gl::VERTEX_ARRAY);
                g.color3f(1.0, 1.0, 1.0);
            });
            g.tex_env_f(gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS, 0.0);
            g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
        })
        .is_some()
}

/// The shape through the cube map of its polycube's signal, looked up by the direction
/// from the centroid (REPLACE, trilinear, seamless). False when it has no polycube.
fn draw_central_cube(g: &mut dyn Gl, scene: &Scene, state: &DemoState, t: f32) -> bool {
    scene
        .with_polycube(g, state.shape, |g, p| {
            g.bind_texture(gl::TEXTURE_CUBE_MAP, p.cube_tex);
            g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
            g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
            g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MIN_FILTER, gl::LINEAR_MIPMAP_LINEAR as i32);
            g.enable(gl::TEXTURE_CUBE_MAP_SEAMLESS);
            g.enable(gl::TEXTURE_CUBE_MAP);
            draw_spun(g, t, |g| {
                g.enable_client_state(gl::VERTEX_ARRAY);
                g.enable_client_state(gl::TEXTURE_COORD_ARRAY);
                g.vertex_pointer(3, 0, &p.mesh.positions);
                g.tex_coord_pointer(3, 0, &p.mesh.central);
                g.draw_arrays(gl::TRIANGLES, 0, p.mesh.positions.len() as i32 / 3);
                g.disable_client_state(gl::TEXTURE_COORD_ARRAY);
                g.disable_client_state(gl::VERTEX_ARRAY);
            });
            g.disable(gl::TEXTURE_CUBE_MAP);
            g.disable(gl::TEXTURE_CUBE_MAP_SEAMLESS);
            g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
        })
        .is_some()
}

/// The reflector with the dual-paraboloid look-up (one pass, two units).
fn draw_dual_paraboloid(g: &mut dyn Gl, scene: &Scene, state: &DemoState, t: f32) {
    dp::setup_dual_paraboloid(g, scene.paraboloid_front, scene.paraboloid_back, eye_to_world(state));
    if state.map_mode == MapMode::Normal {
        // The construction works for any unit vector: the normal gives the diffuse-like
        // look-up of `space`, as on the cube map.
        for unit in [gl::TEXTURE1, gl::TEXTURE0] {
            g.active_texture(unit);
            for c in [gl::S, gl::T, gl::R] {
                g.tex_gen_i(c, gl::TEXTURE_GEN_MODE, gl::NORMAL_MAP as i32);
            }
        }
    }
    // The look-up's alpha is the front disc mask: keep the framebuffer opaque.
    g.color_mask(true, true, true, false);
    draw_spun(g, t, |g| draw_mesh(g, scene.mesh(state.shape)));
    g.color_mask(true, true, true, true);
    dp::teardown_dual_paraboloid(g);
}

/// The reflective object with the environment map (the slides' 7th pass), or through its
/// atlas in atlas mode.
fn draw_reflector(g: &mut dyn Gl, scene: &Scene, state: &DemoState, t: f32) {
    if state.polycube && draw_polycube_textured(g, scene, state, t) {
        return;
    }
    if state.atlas && draw_atlas_textured(g, scene, state, t) {
        return;
    }
    if state.central_cube && draw_central_cube(g, scene, state, t) {
        return;
    }
    if state.env == EnvKind::DualParaboloid && !state.checker_cube {
        draw_dual_paraboloid(g, scene, state, t);
        return;
    }
    let (target, tex) = match state.env {
        _ if state.checker_cube => (gl::TEXTURE_CUBE_MAP, scene.checker_cube),
        EnvKind::Dynamic | EnvKind::DualParaboloid => (gl::TEXTURE_CUBE_MAP, scene.dynamic_cube),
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
    // Real GL (Mesa llvmpipe) samples each cube face clamped to its edges whatever the wrap
    // mode, so on a cube map `c` also switches what "repeat" means there: filtering that
    // runs on across the face edge into the neighbouring face (ARB_seamless_cube_map). The
    // clamped faces show their seams where the trilinear filter reads the coarse levels.
    let seamless = target == gl::TEXTURE_CUBE_MAP && state.repeat;
    if seamless {
        g.enable(gl::TEXTURE_CUBE_MAP_SEAMLESS);
    }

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

    // Cube maps are world-fixed (see `eye_to_world`); sphere maps are defined in eye space.
    g.matrix_mode(gl::TEXTURE);
    if target == gl::TEXTURE_CUBE_MAP {
        g.load_matrix_f(&eye_to_world(state).to_cols_array());
    } else {
        g.load_identity();
        if state.negate {
            g.scale_f(-1.0, -1.0, -1.0);
        }
    }
    g.matrix_mode(gl::MODELVIEW);

    draw_spun(g, t, |g| draw_mesh(g, scene.mesh(state.shape)));

    if seamless {
        g.disable(gl::TEXTURE_CUBE_MAP_SEAMLESS);
    }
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
