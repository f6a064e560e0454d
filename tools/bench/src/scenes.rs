//! The benchmark scenes, written once against the [`Gl`] trait so that ffvk and real GL
//! (llvmpipe, zink) run exactly the same calls.
//!
//! Each scene has a set-up (textures, lights: not timed) and a frame (timed); the caller
//! ends every frame with `finish()`, the flush point both sides honour the same way.

use ffvk::{gl, Gl};
use ffvk_scenes::{copy_passes, empty_cube_texture, face_camera, mirror_pass, six_cubes, SLIDE_FACES};

/// Final framebuffer width of every scene.
pub const W: u32 = 1024;
/// Final framebuffer height of every scene.
pub const H: u32 = 768;
/// Scene (a)'s cube-map face size.
pub const CM_SIZE: i32 = 512;
/// Scene (b)'s quads per frame.
pub const QUADS_B: u32 = 10_000;
/// Scene (e)'s small draws per frame.
pub const DRAWS_E: u32 = 2_000;

/// One of the scenes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SceneId {
    /// The lecture's 7-pass dynamic cube map (glCopyTexImage2D), literal slide code.
    A,
    /// 10,000 small textured, lit quads in immediate mode.
    B,
    /// Full-screen trilinear minification (a 2048² mip-mapped texture on a receding plane).
    C,
    /// glGenerateMipmap of a 2048² texture per frame.
    D,
    /// Redundant and real state changes between small draws.
    E,
    /// Scene (a) with the six faces captured by ffvk's layered rendering
    /// (`begin_cube_capture`/`end_cube_capture`), ffvk only.
    ANative,
    /// Scene (a) with the six faces rendered through a framebuffer object
    /// (`glFramebufferTexture2D` per face), the direct path every GL has.
    AFbo,
}

impl SceneId {
    /// All scenes, in order.
    pub const ALL: [SceneId; 7] =
        [SceneId::A, SceneId::ANative, SceneId::AFbo, SceneId::B, SceneId::C, SceneId::D, SceneId::E];

    /// The scene's name on the command line and in the table.
    pub fn letter(self) -> &'static str {
        match self {
            SceneId::A => "a",
            SceneId::B => "b",
            SceneId::C => "c",
            SceneId::D => "d",
            SceneId::E => "e",
            SceneId::ANative => "a-native",
            SceneId::AFbo => "a-fbo",
        }
    }

    /// Parses a name.
    pub fn parse(s: &str) -> Option<SceneId> {
        SceneId::ALL.into_iter().find(|id| s == id.letter())
    }

    /// Whether this is one of scene (a)'s variants (same picture, same floor).
    pub fn is_a(self) -> bool {
        matches!(self, SceneId::A | SceneId::ANative | SceneId::AFbo)
    }

    /// A few words on what the scene measures.
    pub fn describe(self) -> &'static str {
        match self {
            SceneId::A => "dynamic cube map, 6x(clear, env, CopyTexImage2D 512) + reflection pass 1024x768",
            SceneId::B => "10,000 textured lit quads, immediate mode",
            SceneId::C => "full-screen trilinear minification, 2048^2 mip-mapped plane",
            SceneId::D => "glGenerateMipmap 2048^2 per frame",
            SceneId::E => "2,000 small draws with redundant + real texgen/filter/env changes",
            SceneId::ANative => "(a) with ffvk's layered capture: 1 clear + env instanced x6 into the cube",
            SceneId::AFbo => "(a) through an FBO: 6x(FramebufferTexture2D face, clear, env) + pass 7",
        }
    }
}

/// A scene after set-up: what the frames need.
pub struct Scene {
    id: SceneId,
    tex: u32,
    fbo: u32,
    frame_no: u32,
}

impl Scene {
    /// Sets up `id` on `g` (a `W`×`H` framebuffer): textures, lights, fixed state.
    pub fn new(g: &mut dyn Gl, id: SceneId) -> Scene {
        let mut fbo = 0;
        let tex = match id {
            SceneId::A => {
                let t = g.gen_textures(1)[0];
                g.bind_texture(gl::TEXTURE_CUBE_MAP, t);
                t
            }
            SceneId::ANative => empty_cube_texture(g, CM_SIZE),
            SceneId::AFbo => {
                let t = empty_cube_texture(g, CM_SIZE);
                fbo = cube_fbo(g, CM_SIZE);
                t
            }
            SceneId::B => setup_b(g),
            SceneId::C => setup_c(g),
            SceneId::D => setup_d(g),
            SceneId::E => setup_e(g),
        };
        Scene { id, tex, fbo, frame_no: 0 }
    }

    /// The scene's id.
    pub fn id(&self) -> SceneId {
        self.id
    }

    /// The scene's main texture (scene (a)'s variants: the cube map).
    pub fn texture(&self) -> u32 {
        self.tex
    }

    /// Renders one frame on ffvk (without the closing `finish()`), every scene included.
    pub fn frame_ffvk(&mut self, ctx: &mut ffvk::Context) -> Result<(), String> {
        if self.id == SceneId::ANative {
            native_cube_frame(ctx, self.tex)?;
            self.frame_no = self.frame_no.wrapping_add(1);
            Ok(())
        } else {
            self.frame(ctx);
            Ok(())
        }
    }

    /// Renders one frame (without the closing `finish()`). `ANative` needs ffvk: use
    /// [`native_cube_frame`] there; through `dyn Gl` it is refused.
    pub fn frame(&mut self, g: &mut dyn Gl) {
        match self.id {
            SceneId::A => dynamic_cube_frame(g, CM_SIZE),
            SceneId::AFbo => fbo_cube_frame(g, CM_SIZE, self.fbo, self.tex),
            SceneId::ANative => panic!("scene a-native runs on ffvk::Context only (native_cube_frame)"),
            SceneId::B => frame_b(g),
            SceneId::C => frame_c(g),
            SceneId::D => frame_d(g, self.tex),
            SceneId::E => frame_e(g, self.frame_no),
        }
        self.frame_no = self.frame_no.wrapping_add(1);
    }
}

// ---- (a) the slides' dynamic cube map ---------------------------------------------------

/// The slides' 7-pass dynamic cube map, with the cube map texture bound (`Scene::new`
/// generates and binds it once, as the slides' init does).
pub fn dynamic_cube_frame(g: &mut dyn Gl, cm: i32) {
    copy_passes(g, cm, 0.0);
    mirror_pass(g, W, H, 0.0);
}

/// A framebuffer object with a `cm`² depth renderbuffer (colour attached per face); leaves
/// framebuffer 0 bound.
pub fn cube_fbo(g: &mut dyn Gl, cm: i32) -> u32 {
    let fbo = g.gen_framebuffers(1)[0];
    let rb = g.gen_renderbuffers(1)[0];
    g.bind_renderbuffer(gl::RENDERBUFFER, rb);
    g.renderbuffer_storage(gl::RENDERBUFFER, gl::DEPTH_COMPONENT24, cm, cm);
    g.bind_framebuffer(gl::FRAMEBUFFER, fbo);
    g.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::RENDERBUFFER, rb);
    g.bind_framebuffer(gl::FRAMEBUFFER, 0);
    fbo
}

/// Scene (a) through a framebuffer object: each face attached in turn, cleared and drawn.
pub fn fbo_cube_frame(g: &mut dyn Gl, cm: i32, fbo: u32, tex: u32) {
    g.enable(gl::DEPTH_TEST);
    g.bind_framebuffer(gl::FRAMEBUFFER, fbo);
    for (dir, up, face) in SLIDE_FACES {
        g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, face, tex, 0);
        face_camera(g, cm, dir, up);
        six_cubes(g, 0.0);
    }
    g.bind_framebuffer(gl::FRAMEBUFFER, 0);
    mirror_pass(g, W, H, 0.0);
}

/// Scene (a) with ffvk's layered capture: one clear and one environment, rendered into
/// all six faces at once (instanced ×6, `gl_Layer`).
pub fn native_cube_frame(ctx: &mut ffvk::Context, tex: u32) -> Result<(), String> {
    ctx.enable(gl::DEPTH_TEST);
    ctx.clear_color(0.3, 0.3, 0.35, 1.0);
    ctx.begin_cube_capture(tex, 0, [0.0, 0.0, 0.0], 0.1, 20.0).map_err(|e| e.to_string())?;
    ctx.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    six_cubes(ctx, 0.0);
    ctx.end_cube_capture();
    mirror_pass(ctx, W, H, 0.0);
    Ok(())
}

// ---- helpers ------------------------------------------------------------------------------

/// A `size`² RGBA8 checkerboard with a gradient (so mip levels differ).
pub fn checker(size: u32, cell: u32) -> Vec<u8> {
    let mut v = Vec::with_capacity((size * size * 4) as usize);
    for y in 0..size {
        for x in 0..size {
            let on = ((x / cell) + (y / cell)).is_multiple_of(2);
            let r = (x * 255 / size.max(1)) as u8;
            let px = if on { [r, 220, 40, 255] } else { [30, r, 220, 255] };
            v.extend_from_slice(&px);
        }
    }
    v
}

fn texture_2d(g: &mut dyn Gl, size: u32, cell: u32, min_filter: u32) -> u32 {
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    let v = checker(size, cell);
    g.tex_image_2d(
        gl::TEXTURE_2D,
        0,
        gl::RGBA as i32,
        size as i32,
        size as i32,
        0,
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        Some(&v),
    );
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, min_filter as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
    t
}

fn ortho_screen(g: &mut dyn Gl) {
    g.viewport(0, 0, W as i32, H as i32);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.ortho(0.0, W as f64, 0.0, H as f64, -1.0, 1.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
}

// ---- (b) 10,000 textured, lit quads ------------------------------------------------------

fn setup_b(g: &mut dyn Gl) -> u32 {
    let t = texture_2d(g, 64, 8, gl::LINEAR);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
    g.enable(gl::TEXTURE_2D);
    g.enable(gl::LIGHTING);
    g.enable(gl::LIGHT0);
    g.light_fv(gl::LIGHT0, gl::POSITION, &[0.3, 0.5, 1.0, 0.0]);
    g.light_fv(gl::LIGHT0, gl::DIFFUSE, &[0.9, 0.9, 0.8, 1.0]);
    g.material_fv(gl::FRONT_AND_BACK, gl::AMBIENT_AND_DIFFUSE, &[0.8, 0.8, 0.8, 1.0]);
    ortho_screen(g);
    t
}

fn frame_b(g: &mut dyn Gl) {
    g.clear_color(0.1, 0.1, 0.15, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    // A 125×80 grid of 8×8-pixel quads over the 1024×768 window, each its own glBegin/End.
    let (cols, rows) = (125u32, QUADS_B / 125);
    let (dx, dy) = (W as f32 / cols as f32, H as f32 / rows as f32);
    for i in 0..QUADS_B {
        let (x, y) = ((i % cols) as f32 * dx, (i / cols) as f32 * dy);
        let nz = 0.5 + 0.5 * ((i % 7) as f32 / 7.0);
        g.begin(gl::QUADS);
        g.normal3f(0.3, 0.2, nz);
        g.tex_coord2f(0.0, 0.0);
        g.vertex2f(x, y);
        g.tex_coord2f(1.0, 0.0);
        g.vertex2f(x + dx - 1.0, y);
        g.tex_coord2f(1.0, 1.0);
        g.vertex2f(x + dx - 1.0, y + dy - 1.0);
        g.tex_coord2f(0.0, 1.0);
        g.vertex2f(x, y + dy - 1.0);
        g.end();
    }
}

// ---- (c) full-screen trilinear minification ----------------------------------------------

fn setup_c(g: &mut dyn Gl) -> u32 {
    let t = texture_2d(g, 2048, 16, gl::LINEAR_MIPMAP_LINEAR);
    g.generate_mipmap(gl::TEXTURE_2D);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::REPEAT as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_T, gl::REPEAT as i32);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
    g.enable(gl::TEXTURE_2D);
    t
}

fn frame_c(g: &mut dyn Gl) {
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    g.viewport(0, 0, W as i32, H as i32);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.glu_perspective(60.0, W as f64 / H as f64, 0.1, 200.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.glu_look_at(0.0, 1.0, 0.0, 0.0, 0.9, -1.0, 0.0, 1.0, 0.0);
    // A floor and a ceiling receding to the horizon: every pixel is minified, the LOD
    // ranging from 0 near the camera to the smallest levels at the horizon.
    g.begin(gl::QUADS);
    for (y, flip) in [(0.0f32, false), (2.0, true)] {
        let corners: [(f32, f32); 4] = [(-100.0, 1.0), (100.0, 1.0), (100.0, -200.0), (-100.0, -200.0)];
        let order: [usize; 4] = if flip { [3, 2, 1, 0] } else { [0, 1, 2, 3] };
        for k in order {
            let (x, z) = corners[k];
            g.tex_coord2f(x / 4.0, z / 4.0);
            g.vertex3f(x, y, z);
        }
    }
    g.end();
}

// ---- (d) glGenerateMipmap per frame -------------------------------------------------------

fn setup_d(g: &mut dyn Gl) -> u32 {
    let t = texture_2d(g, 2048, 32, gl::LINEAR_MIPMAP_NEAREST);
    g.generate_mipmap(gl::TEXTURE_2D);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
    g.enable(gl::TEXTURE_2D);
    ortho_screen(g);
    t
}

fn frame_d(g: &mut dyn Gl, tex: u32) {
    g.clear(gl::COLOR_BUFFER_BIT);
    g.bind_texture(gl::TEXTURE_2D, tex);
    g.generate_mipmap(gl::TEXTURE_2D);
    // Use the chain (a 256² quad reads level 3), so no driver can drop the work.
    g.begin(gl::QUADS);
    for (s, t) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        g.tex_coord2f(s, t);
        g.vertex2f(16.0 + 256.0 * s, 16.0 + 256.0 * t);
    }
    g.end();
}

// ---- (e) state changes between small draws ------------------------------------------------

fn setup_e(g: &mut dyn Gl) -> u32 {
    let t = texture_2d(g, 64, 4, gl::LINEAR);
    g.enable(gl::TEXTURE_2D);
    g.tex_gen_fv(gl::S, gl::OBJECT_PLANE, &[1.0 / 64.0, 0.0, 0.0, 0.0]);
    g.tex_gen_fv(gl::T, gl::OBJECT_PLANE, &[0.0, 1.0 / 64.0, 0.0, 0.0]);
    g.tex_gen_fv(gl::S, gl::EYE_PLANE, &[0.0, 1.0 / 32.0, 0.0, 0.0]);
    g.tex_gen_fv(gl::T, gl::EYE_PLANE, &[1.0 / 32.0, 0.0, 0.0, 0.0]);
    g.enable(gl::TEXTURE_GEN_S);
    g.enable(gl::TEXTURE_GEN_T);
    ortho_screen(g);
    t
}

/// State values (texgen mode, min filter, env mode) that scene (e) cycles through.
const E_GEN: [u32; 2] = [gl::OBJECT_LINEAR, gl::EYE_LINEAR];
const E_FILTER: [u32; 2] = [gl::NEAREST, gl::LINEAR];
const E_ENV: [u32; 3] = [gl::MODULATE, gl::REPLACE, gl::DECAL];

fn frame_e(g: &mut dyn Gl, frame: u32) {
    g.clear(gl::COLOR_BUFFER_BIT);
    let cols = 50u32;
    for i in 0..DRAWS_E {
        // Every 4th draw changes one real state (so the set of keys stays small: 12
        // combinations); the others re-set all three to their current values.
        let k = (i + frame) / 4;
        let gen = E_GEN[(k % 2) as usize];
        let filter = E_FILTER[((k / 2) % 2) as usize];
        let env = E_ENV[((k / 4) % 3) as usize];
        g.tex_gen_i(gl::S, gl::TEXTURE_GEN_MODE, gen as i32);
        g.tex_gen_i(gl::T, gl::TEXTURE_GEN_MODE, gen as i32);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, filter as i32);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, env as i32);
        let (x, y) = ((i % cols) as f32 * 20.0, (i / cols) as f32 * 19.0);
        g.begin(gl::TRIANGLES);
        g.color3f(0.9, 0.6, 0.3);
        g.vertex2f(x, y);
        g.vertex2f(x + 18.0, y);
        g.vertex2f(x + 9.0, y + 17.0);
        g.end();
    }
}

/// Times `n` iterations of one redundant `tex_env_i` and one redundant `enable` and
/// returns the mean nanoseconds per call (2 calls per iteration).
pub fn redundant_state_ns(g: &mut dyn Gl, n: u32) -> f64 {
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
    g.enable(gl::TEXTURE_2D);
    g.finish();
    let t0 = std::time::Instant::now();
    for _ in 0..n {
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
        g.enable(gl::TEXTURE_2D);
    }
    let dt = t0.elapsed();
    g.finish();
    dt.as_nanos() as f64 / (2.0 * n as f64)
}
