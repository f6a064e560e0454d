//! Display-list handling of every `Gl` method, and its reach outside ffvk-gl.
//!
//! [`CALLS`] classifies every method of the `Gl` trait (read from `src/api.rs`, so a new
//! method without a row fails [`every_gl_method_is_classified`]) as compiled into display
//! lists or executed at once (GL 2.1 §5.4 lists the commands that are not compiled: Gen*,
//! Delete*, Is*, Get*, client state and arrays, pixel store, ReadPixels, Flush, Finish;
//! GL 3.0 adds the framebuffer-object calls and GenerateMipmap), with a probe that makes
//! the call. [`compiled_calls_wait_for_glcalllist_and_the_others_run_at_once`] runs each
//! probe directly, and inside glNewList(GL_COMPILE) … glEndList, and compares what the
//! context shows afterwards (the commands sent to the backend by a draw, every queryable
//! value and capability): a compiled call changes nothing until glCallList, which then
//! has the direct call's effect; any other call has its effect at once.
//!
//! [`every_gl_method_reaches_the_replayer_and_libgl`] checks that each method is called by
//! the trace replayer's dispatch and by a libGL export, or is exempt with a reason.

use std::fmt::Write as _;

use ffvk_gl::cmd::CommandList;
use ffvk_gl::consts as gl;
use ffvk_gl::enums::Capability;
use ffvk_gl::{Backend, BackendError, GLenum, Gl, GlContext};

/// A backend that keeps a text log of every command list it is given.
#[derive(Default)]
struct Recorder(String);

impl Backend for Recorder {
    fn execute(&mut self, list: &mut CommandList) -> Result<(), BackendError> {
        // A list's draws reference its compiled geometry: compare them as the vertices they draw.
        list.inline_list_draws();
        let _ = write!(self.0, "{:?}{:?}", list.cmds, list.vertices);
        *list = CommandList::default();
        Ok(())
    }
    fn read_rgba8(&mut self, list: &mut CommandList, rect: [i32; 4]) -> Result<Vec<u8>, BackendError> {
        self.execute(list)?;
        Ok(vec![0; (rect[2].max(0) * rect[3].max(0) * 4) as usize])
    }
    fn finish(&mut self, list: &mut CommandList) -> Result<(), BackendError> {
        self.execute(list)
    }
    fn framebuffer_size(&self) -> (u32, u32) {
        (16, 16)
    }
}

type Ctx = GlContext<Recorder>;
type Step = fn(&mut Ctx) -> String;

/// How GL treats a call inside glNewList.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Mode {
    /// Compiled into the list: no effect until glCallList.
    Compiled,
    /// Executed at once, also while a list is being compiled.
    Immediate,
    /// Executed at once and shows nothing the probe can see (queries' results are
    /// compared still: they are what the probe returns).
    ImmediateUnseen,
    /// glNewList / glEndList themselves.
    ListControl,
}
use Mode::*;

/// The list the probes are compiled into (far from the names glGenLists hands out).
const LIST: u32 = 1000;
/// A list defined by [`with_list`] for the glCallList probe.
const INNER: u32 = 900;

fn none(_: &mut Ctx) -> String {
    String::new()
}

/// glEnable(`cap`).
fn on(g: &mut Ctx, cap: GLenum) -> String {
    g.enable(cap);
    String::new()
}

/// CONVOLUTION_2D on with a 3×3 filter of ones (for the parameter probes).
fn conv_3x3(g: &mut Ctx) -> String {
    g.convolution_filter_2d(gl::CONVOLUTION_2D, gl::LUMINANCE, 3, 3, gl::LUMINANCE, gl::UNSIGNED_BYTE, &[28; 12]);
    on(g, gl::CONVOLUTION_2D)
}

/// A 4×4 glDrawPixels whose pixels show the convolution state.
fn conv_drawn(g: &mut Ctx) -> String {
    let px: Vec<u8> = (0..64).map(|i| (i * 4) as u8).collect();
    g.draw_pixels(4, 4, gl::RGBA, gl::UNSIGNED_BYTE, &px);
    String::new()
}

/// A 4-texel glTexImage1D whose texels show the CONVOLUTION_1D state.
fn conv_tex_1d(g: &mut Ctx) -> String {
    let px: Vec<u8> = (0..16).map(|i| (i * 16) as u8).collect();
    g.tex_image_1d(gl::TEXTURE_1D, 0, gl::RGBA as i32, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&px));
    String::new()
}

/// A complete 2×2 texture bound to unit 0 and enabled, so that draws show its parameters.
fn textured(g: &mut Ctx) -> String {
    g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 2, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&[200; 16]));
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::CLAMP_TO_BORDER as i32);
    g.enable(gl::TEXTURE_2D);
    String::new()
}

fn texgen(g: &mut Ctx) -> String {
    textured(g);
    g.enable(gl::TEXTURE_GEN_S);
    String::new()
}

fn lit(g: &mut Ctx) -> String {
    g.enable(gl::LIGHTING);
    g.enable(gl::LIGHT0);
    String::new()
}

fn lit_color_material(g: &mut Ctx) -> String {
    lit(g);
    g.enable(gl::COLOR_MATERIAL);
    String::new()
}

fn arrays(g: &mut Ctx) -> String {
    g.vertex_pointer(2, 0, &[0.0, 0.0, 1.0, 0.0, 0.0, 1.0]);
    g.enable_client_state(gl::VERTEX_ARRAY);
    String::new()
}

/// [`textured`] and sampler 1 (complete: NEAREST, not the texture's LINEAR) made, unbound.
fn sampler_made(g: &mut Ctx) -> String {
    textured(g);
    let s = g.gen_samplers(1)[0];
    g.sampler_parameter_i(s, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    String::new()
}

/// [`sampler_made`] with the sampler bound to unit 0.
fn sampled(g: &mut Ctx) -> String {
    sampler_made(g);
    g.bind_sampler(0, 1);
    String::new()
}

fn with_list(g: &mut Ctx) -> String {
    g.new_list(INNER, gl::COMPILE);
    g.color3f(0.25, 0.5, 0.75);
    g.end_list();
    String::new()
}

fn with_fbo(g: &mut Ctx) -> String {
    let fb = g.gen_framebuffers(1)[0];
    g.bind_framebuffer(gl::FRAMEBUFFER, fb);
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
    format!("{fb} {t}")
}

fn with_rb(g: &mut Ctx) -> String {
    let fb = g.gen_framebuffers(1)[0];
    g.bind_framebuffer(gl::FRAMEBUFFER, fb);
    let rb = g.gen_renderbuffers(1)[0];
    g.bind_renderbuffer(gl::RENDERBUFFER, rb);
    format!("{fb} {rb}")
}

fn tri(g: &mut Ctx) {
    g.vertex3f(-1.0, -1.0, 0.0);
    g.vertex3f(1.0, -1.0, 0.0);
    g.vertex3f(0.0, 1.0, 0.0);
}

fn f32_bytes(v: &[f32]) -> Vec<u8> {
    v.iter().flat_map(|f| f.to_ne_bytes()).collect()
}

/// A 1D texture of unit 0, complete and enabled.
/// A 4×4 DXT1 texture on unit 0, enabled.
fn dxt1(g: &mut Ctx) -> String {
    g.compressed_tex_image_2d(gl::TEXTURE_2D, 0, 0x83F1, 4, 4, 0, &[0x1f, 0, 0, 0xf8, 0xe4, 0, 0, 0]);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
    g.enable(gl::TEXTURE_2D);
    String::new()
}

fn tex1d(g: &mut Ctx) -> String {
    g.tex_parameter_i(gl::TEXTURE_1D, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
    g.enable(gl::TEXTURE_1D);
    g.tex_image_1d(gl::TEXTURE_1D, 0, gl::RGBA as i32, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&[200; 8]));
    String::new()
}

/// A 2×2×2 3D texture of unit 0, complete and enabled.
fn tex3d(g: &mut Ctx) -> String {
    g.tex_parameter_i(gl::TEXTURE_3D, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
    g.enable(gl::TEXTURE_3D);
    g.tex_image_3d(gl::TEXTURE_3D, 0, gl::RGBA as i32, 2, 2, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&[200; 32]));
    String::new()
}

fn unit_3d_on(g: &mut Ctx) -> String {
    g.tex_parameter_i(gl::TEXTURE_3D, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
    g.enable(gl::TEXTURE_3D);
    String::new()
}

fn unit_1d_on(g: &mut Ctx) -> String {
    g.tex_parameter_i(gl::TEXTURE_1D, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
    g.enable(gl::TEXTURE_1D);
    String::new()
}

/// Buffer 1 bound to ARRAY_BUFFER with 16 bytes.
fn with_buffer(g: &mut Ctx) -> String {
    let b = g.gen_buffers(1);
    g.bind_buffer(gl::ARRAY_BUFFER, b[0]);
    g.buffer_data(gl::ARRAY_BUFFER, 16, Some(&[7; 16]), gl::STATIC_DRAW);
    format!("{b:?}")
}

fn named_texture(g: &mut Ctx) -> String {
    let t = g.gen_textures(1);
    g.bind_texture(gl::TEXTURE_2D, t[0]);
    format!("{t:?}")
}

fn named_texture_1d(g: &mut Ctx) -> String {
    let t = g.gen_textures(1);
    g.bind_texture(gl::TEXTURE_1D, t[0]);
    format!("{t:?}")
}

fn named_texture_3d(g: &mut Ctx) -> String {
    let t = g.gen_textures(1);
    g.bind_texture(gl::TEXTURE_3D, t[0]);
    format!("{t:?}")
}

fn mapped(g: &mut Ctx) -> String {
    with_buffer(g);
    format!("{:?}", g.map_buffer(gl::ARRAY_BUFFER, gl::READ_WRITE).map(|v| v.len()))
}

fn vertex_array_on(g: &mut Ctx) -> String {
    g.enable_client_state(gl::VERTEX_ARRAY);
    String::new()
}

fn arrays_with(g: &mut Ctx, cap: GLenum) -> String {
    arrays(g);
    g.enable_client_state(cap);
    String::new()
}

fn buffer_size(g: &mut Ctx) -> String {
    format!("{:?}", g.get_buffer_parameter_i(gl::ARRAY_BUFFER, gl::BUFFER_SIZE))
}

const PIXELS: [u8; 16] = [10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150, 160];

/// (method, mode, setup before the list, probe).
#[rustfmt::skip]
const CALLS: &[(&str, Mode, Step, Step)] = &[
    ("get_error", ImmediateUnseen, none, |g| format!("{}", g.get_error())),
    ("finish", ImmediateUnseen, none, |g| { g.finish(); String::new() }),
    ("flush", ImmediateUnseen, none, |g| { g.flush(); String::new() }),
    ("framebuffer_size", ImmediateUnseen, none, |g| format!("{:?}", g.framebuffer_size())),
    ("enable", Compiled, none, |g| { g.enable(gl::DEPTH_TEST); String::new() }),
    ("disable", Compiled, none, |g| { g.disable(gl::DITHER); String::new() }),
    ("is_enabled", ImmediateUnseen, none, |g| format!("{}", g.is_enabled(gl::DITHER))),
    ("get_integer_v", ImmediateUnseen, none, |g| format!("{:?}", g.get_integer_v(gl::VIEWPORT))),
    ("get_float_v", ImmediateUnseen, none, |g| format!("{:?}", g.get_float_v(gl::CURRENT_COLOR))),
    ("push_attrib", Compiled, none, |g| { g.push_attrib(gl::ENABLE_BIT); String::new() }),
    ("pop_attrib", Compiled, |g| { g.push_attrib(gl::ENABLE_BIT); g.enable(gl::BLEND); String::new() }, |g| { g.pop_attrib(); String::new() }),
    ("clear_color", Compiled, none, |g| { g.clear_color(0.5, 0.0, 0.0, 1.0); String::new() }),
    ("clear_depth", Compiled, none, |g| { g.clear_depth(0.5); String::new() }),
    ("clear", Compiled, none, |g| { g.clear(gl::COLOR_BUFFER_BIT); String::new() }),
    ("viewport", Compiled, none, |g| { g.viewport(1, 2, 3, 4); String::new() }),
    ("depth_range", Compiled, none, |g| { g.depth_range(0.25, 0.5); String::new() }),
    ("scissor", Compiled, none, |g| { g.scissor(1, 2, 3, 4); String::new() }),
    ("depth_func", Compiled, none, |g| { g.depth_func(gl::GEQUAL); String::new() }),
    ("depth_mask", Compiled, none, |g| { g.depth_mask(false); String::new() }),
    ("color_mask", Compiled, none, |g| { g.color_mask(false, true, true, true); String::new() }),
    ("cull_face", Compiled, none, |g| { g.cull_face(gl::FRONT); String::new() }),
    ("front_face", Compiled, none, |g| { g.front_face(gl::CW); String::new() }),
    ("shade_model", Compiled, none, |g| { g.shade_model(gl::FLAT); String::new() }),
    ("provoking_vertex", Compiled, none, |g| { g.provoking_vertex(gl::FIRST_VERTEX_CONVENTION); String::new() }),
    ("blend_func", Compiled, none, |g| { g.blend_func(gl::SRC_ALPHA, gl::ONE); String::new() }),
    ("blend_func_separate", Compiled, none, |g| { g.blend_func_separate(gl::ONE, gl::ONE, gl::ZERO, gl::ONE); String::new() }),
    ("blend_equation", Compiled, none, |g| { g.blend_equation(gl::MAX); String::new() }),
    ("blend_equation_separate", Compiled, none, |g| { g.blend_equation_separate(gl::MIN, gl::FUNC_ADD); String::new() }),
    ("blend_color", Compiled, none, |g| { g.blend_color(0.5, 0.5, 0.5, 0.5); String::new() }),
    ("polygon_offset", Compiled, none, |g| { g.polygon_offset(1.0, 2.0); String::new() }),
    ("alpha_func", Compiled, none, |g| { g.alpha_func(gl::LESS, 0.5); String::new() }),
    ("point_size", Compiled, none, |g| { g.point_size(3.0); String::new() }),
    ("line_width", Compiled, none, |g| { g.line_width(2.0); String::new() }),
    ("polygon_mode", Compiled, none, |g| { g.polygon_mode(gl::FRONT_AND_BACK, gl::LINE); String::new() }),
    ("hint", Compiled, none, |g| { g.hint(gl::FOG_HINT, gl::NICEST); String::new() }),
    ("matrix_mode", Compiled, none, |g| { g.matrix_mode(gl::PROJECTION); String::new() }),
    ("load_identity", Compiled, |g| { g.translate_f(1.0, 0.0, 0.0); String::new() }, |g| { g.load_identity(); String::new() }),
    ("load_matrix_f", Compiled, none, |g| { g.load_matrix_f(&[2.0; 16]); String::new() }),
    ("load_matrix_d", Compiled, none, |g| { g.load_matrix_d(&[2.0; 16]); String::new() }),
    ("mult_matrix_f", Compiled, none, |g| { g.mult_matrix_f(&[2.0; 16]); String::new() }),
    ("mult_matrix_d", Compiled, none, |g| { g.mult_matrix_d(&[2.0; 16]); String::new() }),
    ("translate_f", Compiled, none, |g| { g.translate_f(1.0, 2.0, 3.0); String::new() }),
    ("rotate_f", Compiled, none, |g| { g.rotate_f(30.0, 0.0, 0.0, 1.0); String::new() }),
    ("scale_f", Compiled, none, |g| { g.scale_f(2.0, 3.0, 4.0); String::new() }),
    ("frustum", Compiled, none, |g| { g.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0); String::new() }),
    ("ortho", Compiled, none, |g| { g.ortho(-2.0, 2.0, -1.0, 1.0, -1.0, 1.0); String::new() }),
    ("push_matrix", Compiled, none, |g| { g.push_matrix(); String::new() }),
    ("pop_matrix", Compiled, |g| { g.push_matrix(); g.translate_f(1.0, 0.0, 0.0); String::new() }, |g| { g.pop_matrix(); String::new() }),
    ("glu_perspective", Compiled, none, |g| { g.glu_perspective(60.0, 1.5, 1.0, 10.0); String::new() }),
    ("glu_look_at", Compiled, none, |g| { g.glu_look_at(1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0); String::new() }),
    ("glu_ortho_2d", Compiled, none, |g| { g.glu_ortho_2d(0.0, 4.0, 0.0, 2.0); String::new() }),
    ("begin", Compiled, none, |g| { g.begin(gl::POINTS); g.vertex2f(0.5, 0.5); g.end(); String::new() }),
    ("end", Compiled, none, |g| { g.begin(gl::LINES); g.vertex2f(0.5, 0.5); g.vertex2f(0.0, 0.5); g.end(); String::new() }),
    ("vertex2f", Compiled, none, |g| { g.begin(gl::TRIANGLES); for (x, y) in [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)] { g.vertex2f(x, y) } g.end(); String::new() }),
    ("vertex3f", Compiled, none, |g| { g.begin(gl::TRIANGLES); tri(g); g.end(); String::new() }),
    ("vertex4f", Compiled, none, |g| { g.begin(gl::POINTS); g.vertex4f(0.0, 0.0, 0.0, 2.0); g.end(); String::new() }),
    ("normal3f", Compiled, none, |g| { g.normal3f(1.0, 0.0, 0.0); String::new() }),
    ("color3f", Compiled, none, |g| { g.color3f(0.5, 0.25, 0.125); String::new() }),
    ("color4f", Compiled, none, |g| { g.color4f(0.5, 0.25, 0.125, 0.5); String::new() }),
    ("color4ub", Compiled, none, |g| { g.color4ub(10, 20, 30, 40); String::new() }),
    ("tex_coord1f", Compiled, none, |g| { g.tex_coord1f(0.5); String::new() }),
    ("tex_coord2f", Compiled, none, |g| { g.tex_coord2f(0.5, 0.25); String::new() }),
    ("tex_coord3f", Compiled, none, |g| { g.tex_coord3f(0.5, 0.25, 0.125); String::new() }),
    ("tex_coord4f", Compiled, none, |g| { g.tex_coord4f(0.5, 0.25, 0.125, 2.0); String::new() }),
    ("multi_tex_coord4f", Compiled, none, |g| { g.multi_tex_coord4f(gl::TEXTURE1, 0.5, 0.25, 0.125, 2.0); String::new() }),
    ("enable_client_state", Immediate, none, |g| { g.enable_client_state(gl::COLOR_ARRAY); String::new() }),
    ("disable_client_state", Immediate, arrays, |g| { g.disable_client_state(gl::VERTEX_ARRAY); String::new() }),
    ("vertex_pointer", Immediate, arrays, |g| { g.vertex_pointer(2, 0, &[0.5, 0.0, 1.0, 0.5, 0.0, 1.0]); String::new() }),
    ("normal_pointer", Immediate, |g| { arrays(g); g.enable_client_state(gl::NORMAL_ARRAY); lit(g) }, |g| { g.normal_pointer(0, &[1.0, 0.0, 0.0].repeat(3)); String::new() }),
    ("color_pointer", Immediate, |g| { arrays(g); g.enable_client_state(gl::COLOR_ARRAY); String::new() }, |g| { g.color_pointer(3, 0, &[0.5; 9]); String::new() }),
    ("tex_coord_pointer", Immediate, |g| { arrays(g); g.enable_client_state(gl::TEXTURE_COORD_ARRAY); textured(g) }, |g| { g.tex_coord_pointer(2, 0, &[0.5; 6]); String::new() }),
    ("client_active_texture", Immediate, none, |g| { g.client_active_texture(gl::TEXTURE2); String::new() }),
    ("draw_arrays", Compiled, arrays, |g| { g.draw_arrays(gl::TRIANGLES, 0, 3); String::new() }),
    ("draw_elements_u32", Compiled, arrays, |g| { g.draw_elements_u32(gl::TRIANGLES, &[2, 1, 0]); String::new() }),
    ("draw_elements_u16", Compiled, arrays, |g| { g.draw_elements_u16(gl::TRIANGLES, &[1, 2, 0]); String::new() }),
    ("draw_elements_typed", Compiled, arrays, |g| { g.draw_elements_typed(gl::TRIANGLES, 3, gl::UNSIGNED_BYTE, &[0, 2, 1]); String::new() }),
    ("gen_lists", Immediate, none, |g| { let l = g.gen_lists(2); format!("{l} {}", g.is_list(l)) }),
    ("new_list", ListControl, none, none),
    ("end_list", ListControl, none, none),
    ("call_list", Compiled, with_list, |g| { g.call_list(INNER); String::new() }),
    ("delete_lists", Immediate, with_list, |g| { g.delete_lists(INNER, 1); String::new() }),
    ("is_list", ImmediateUnseen, with_list, |g| format!("{}", g.is_list(INNER))),
    ("light_fv", Compiled, lit, |g| { g.light_fv(gl::LIGHT0, gl::DIFFUSE, &[0.5, 0.25, 0.0, 1.0]); String::new() }),
    ("light_f", Compiled, lit, |g| { g.light_f(gl::LIGHT0, gl::LINEAR_ATTENUATION, 0.5); String::new() }),
    ("light_model_fv", Compiled, none, |g| { g.light_model_fv(gl::LIGHT_MODEL_AMBIENT, &[0.5, 0.5, 0.5, 1.0]); String::new() }),
    ("light_model_i", Compiled, none, |g| { g.light_model_i(gl::LIGHT_MODEL_TWO_SIDE, 1); String::new() }),
    ("material_fv", Compiled, lit, |g| { g.material_fv(gl::FRONT, gl::DIFFUSE, &[0.5, 0.25, 0.0, 1.0]); String::new() }),
    ("material_f", Compiled, lit, |g| { g.material_f(gl::FRONT, gl::SHININESS, 20.0); String::new() }),
    ("color_material", Compiled, lit_color_material, |g| { g.color_material(gl::FRONT, gl::EMISSION); String::new() }),
    ("fog_f", Compiled, none, |g| { g.fog_f(gl::FOG_DENSITY, 0.5); String::new() }),
    ("fog_i", Compiled, none, |g| { g.fog_i(gl::FOG_MODE, gl::LINEAR as i32); String::new() }),
    ("fog_fv", Compiled, none, |g| { g.fog_fv(gl::FOG_COLOR, &[0.5, 0.5, 0.5, 1.0]); String::new() }),
    ("fog_iv", Compiled, none, |g| { g.fog_iv(gl::FOG_MODE, &[gl::EXP2 as i32]); String::new() }),
    ("gen_textures", ImmediateUnseen, none, |g| format!("{:?} {:?}", g.gen_textures(2), g.gen_textures(1))),
    ("delete_textures", Immediate, |g| { g.bind_texture(gl::TEXTURE_2D, 3); String::new() }, |g| { g.delete_textures(&[3]); String::new() }),
    ("bind_texture", Compiled, none, |g| { g.bind_texture(gl::TEXTURE_2D, 5); String::new() }),
    ("is_texture", ImmediateUnseen, |g| { g.bind_texture(gl::TEXTURE_2D, 3); String::new() }, |g| format!("{}", g.is_texture(3))),
    ("active_texture", Compiled, none, |g| { g.active_texture(gl::TEXTURE3); String::new() }),
    ("pixel_store_i", Immediate, none, |g| { g.pixel_store_i(gl::UNPACK_ALIGNMENT, 1); String::new() }),
    ("tex_image_2d", Compiled, none, |g| { g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 2, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&PIXELS)); String::new() }),
    ("tex_sub_image_2d", Compiled, textured, |g| { g.tex_sub_image_2d(gl::TEXTURE_2D, 0, 0, 0, 2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &PIXELS); String::new() }),
    ("copy_tex_image_2d", Compiled, none, |g| { g.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA, 0, 0, 4, 4, 0); String::new() }),
    ("copy_tex_sub_image_2d", Compiled, textured, |g| { g.copy_tex_sub_image_2d(gl::TEXTURE_2D, 0, 0, 0, 1, 1, 2, 2); String::new() }),
    ("compressed_tex_image_2d", Compiled, none, |g| { g.compressed_tex_image_2d(gl::TEXTURE_2D, 0, 0x83F1, 4, 4, 0, &[0x1f, 0, 0, 0xf8, 0xe4, 0, 0, 0]); String::new() }),
    // No 1D/3D compressed form in GL 2.1: compiled, the error comes at glCallList.
    ("compressed_tex_image_1d", Compiled, none, |g| { g.compressed_tex_image_1d(gl::TEXTURE_1D, 0, 0x83F1, 4, 0, &[0; 8]); String::new() }),
    ("compressed_tex_sub_image_1d", Compiled, tex1d, |g| { g.compressed_tex_sub_image_1d(gl::TEXTURE_1D, 0, 0, 4, 0x83F1, &[0; 8]); String::new() }),
    ("compressed_tex_image_3d", Compiled, none, |g| { g.compressed_tex_image_3d(gl::TEXTURE_3D, 0, 0x83F1, (4, 4, 1), 0, &[0; 8]); String::new() }),
    ("compressed_tex_sub_image_3d", Compiled, tex3d, |g| { g.compressed_tex_sub_image_3d(gl::TEXTURE_3D, 0, (0, 0, 0), (4, 4, 1), 0x83F1, &[0; 8]); String::new() }),
    ("compressed_tex_sub_image_2d", Compiled, dxt1, |g| { g.compressed_tex_sub_image_2d(gl::TEXTURE_2D, 0, 0, 0, 4, 4, 0x83F1, &[0, 0xf8, 0x1f, 0, 0x1b, 0, 0, 0]); String::new() }),
    ("tex_parameter_i", Compiled, textured, |g| { g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32); String::new() }),
    ("tex_parameter_f", Compiled, textured, |g| { g.tex_parameter_f(gl::TEXTURE_2D, gl::TEXTURE_MAX_LOD, 0.5); String::new() }),
    ("tex_parameter_fv", Compiled, textured, |g| { g.tex_parameter_fv(gl::TEXTURE_2D, gl::TEXTURE_BORDER_COLOR, &[0.5; 4]); String::new() }),
    ("tex_env_i", Compiled, textured, |g| { g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32); String::new() }),
    ("tex_env_f", Compiled, textured, |g| { g.tex_env_f(gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS, 1.0); String::new() }),
    ("tex_env_fv", Compiled, textured, |g| { g.tex_env_fv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, &[0.5; 4]); String::new() }),
    ("tex_gen_i", Compiled, texgen, |g| { g.tex_gen_i(gl::S, gl::TEXTURE_GEN_MODE, gl::OBJECT_LINEAR as i32); String::new() }),
    ("tex_gen_fv", Compiled, texgen, |g| { g.tex_gen_fv(gl::S, gl::EYE_PLANE, &[0.0, 1.0, 0.0, 0.5]); String::new() }),
    ("generate_mipmap", Immediate, textured, |g| { g.generate_mipmap(gl::TEXTURE_2D); String::new() }),
    ("glu_build_2d_mipmaps", Compiled, none, |g| { g.glu_build_2d_mipmaps(gl::TEXTURE_2D, gl::RGBA as i32, 2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &PIXELS); String::new() }),
    ("read_pixels", ImmediateUnseen, none, |g| format!("{:?}", g.read_pixels(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE))),
    ("read_pixels_to_pack_buffer", ImmediateUnseen, none, |g| { g.read_pixels_to_pack_buffer(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, 0); String::new() }),
    ("raster_pos3f", Compiled, none, |g| { g.raster_pos3f(0.5, 0.5, 0.0); g.draw_pixels(2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &PIXELS); String::new() }),
    ("window_pos2i", Compiled, none, |g| { g.window_pos2i(3, 4); g.draw_pixels(2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &PIXELS); String::new() }),
    ("draw_pixels", Compiled, none, |g| { g.draw_pixels(2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &PIXELS); String::new() }),
    ("raster_pos4f", Compiled, none, |g| { g.raster_pos4f(1.0, 1.0, 0.0, 2.0); g.draw_pixels(2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &PIXELS); String::new() }),
    ("window_pos3f", Compiled, none, |g| { g.window_pos3f(3.0, 4.0, 0.5); g.draw_pixels(2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &PIXELS); String::new() }),
    ("bitmap", Compiled, none, |g| { g.bitmap(8, 2, 0.0, 0.0, 3.0, 1.0, Some(&[0xA5; 8])); g.draw_pixels(2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &PIXELS); String::new() }),
    ("pixel_zoom", Compiled, none, |g| { g.window_pos2i(4, 8); g.pixel_zoom(2.0, -1.5); g.draw_pixels(2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &PIXELS); String::new() }),
    ("pixel_transfer_f", Compiled, none, |g| { g.pixel_transfer_f(gl::RED_SCALE, 0.5); g.draw_pixels(2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &PIXELS); String::new() }),
    ("pixel_map_fv", Compiled, |g| { g.pixel_transfer_f(gl::MAP_COLOR, 1.0); String::new() }, |g| { g.pixel_map_fv(gl::PIXEL_MAP_R_TO_R, 2, &[0.5, 0.25]); g.draw_pixels(2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &PIXELS); String::new() }),
    ("pixel_map_uiv", Compiled, |g| { g.pixel_transfer_f(gl::MAP_COLOR, 1.0); String::new() }, |g| { g.pixel_map_uiv(gl::PIXEL_MAP_G_TO_G, 2, &[1 << 31, 7]); g.draw_pixels(2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &PIXELS); String::new() }),
    ("pixel_map_usv", Compiled, |g| { g.pixel_transfer_f(gl::MAP_COLOR, 1.0); String::new() }, |g| { g.pixel_map_usv(gl::PIXEL_MAP_B_TO_B, 1, &[9000]); g.draw_pixels(2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &PIXELS); String::new() }),
    ("get_pixel_map_fv", ImmediateUnseen, none, |g| format!("{:?}", g.get_pixel_map_fv(gl::PIXEL_MAP_I_TO_I))),
    ("get_pixel_map_uiv", ImmediateUnseen, none, |g| format!("{:?}", g.get_pixel_map_uiv(gl::PIXEL_MAP_S_TO_S))),
    ("get_pixel_map_usv", ImmediateUnseen, none, |g| format!("{:?}", g.get_pixel_map_usv(gl::PIXEL_MAP_A_TO_A))),
    ("copy_pixels", Compiled, none, |g| { g.window_pos2i(5, 6); g.copy_pixels(0, 0, 3, 2, gl::COLOR); String::new() }),
    ("gen_framebuffers", Immediate, none, |g| { let f = g.gen_framebuffers(1); g.bind_framebuffer(gl::FRAMEBUFFER, f[0]); format!("{f:?}") }),
    ("delete_framebuffers", Immediate, with_fbo, |g| { g.delete_framebuffers(&[1]); String::new() }),
    ("bind_framebuffer", Immediate, with_fbo, |g| { g.bind_framebuffer(gl::FRAMEBUFFER, 0); String::new() }),
    ("framebuffer_texture_2d", Immediate, with_fbo, |g| { g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, 1, 0); String::new() }),
    ("check_framebuffer_status", ImmediateUnseen, with_fbo, |g| format!("{}", g.check_framebuffer_status(gl::FRAMEBUFFER))),
    ("is_framebuffer", ImmediateUnseen, with_fbo, |g| format!("{}", g.is_framebuffer(1))),
    // Not in GL 3.0 §5.4's list of framebuffer calls executed at once: compiled, as Mesa.
    ("blit_framebuffer", Compiled, none, |g| { g.blit_framebuffer([0, 0, 2, 2], [4, 4, 0, 0], gl::COLOR_BUFFER_BIT, gl::NEAREST); String::new() }),
    ("gen_renderbuffers", Immediate, none, |g| { let r = g.gen_renderbuffers(1); g.bind_renderbuffer(gl::RENDERBUFFER, r[0]); format!("{r:?}") }),
    ("delete_renderbuffers", Immediate, with_rb, |g| { g.delete_renderbuffers(&[1]); String::new() }),
    ("bind_renderbuffer", Immediate, with_rb, |g| { g.bind_renderbuffer(gl::RENDERBUFFER, 0); String::new() }),
    ("renderbuffer_storage", Immediate, |g| { let s = with_rb(g); g.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::RENDERBUFFER, 1); s }, |g| { g.renderbuffer_storage(gl::RENDERBUFFER, gl::RGBA8, 4, 4); String::new() }),
    ("framebuffer_renderbuffer", Immediate, |g| { let s = with_rb(g); g.renderbuffer_storage(gl::RENDERBUFFER, gl::RGBA8, 4, 4); s }, |g| { g.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::RENDERBUFFER, 1); String::new() }),
    ("is_renderbuffer", ImmediateUnseen, with_rb, |g| format!("{}", g.is_renderbuffer(1))),
    ("get_light_fv", ImmediateUnseen, lit, |g| format!("{:?}", g.get_light_fv(gl::LIGHT0, gl::POSITION))),
    ("get_light_iv", ImmediateUnseen, lit, |g| format!("{:?}", g.get_light_iv(gl::LIGHT0, gl::DIFFUSE))),
    ("get_material_fv", ImmediateUnseen, lit, |g| format!("{:?}", g.get_material_fv(gl::FRONT, gl::DIFFUSE))),
    ("get_material_iv", ImmediateUnseen, lit, |g| format!("{:?}", g.get_material_iv(gl::BACK, gl::SHININESS))),
    ("get_framebuffer_attachment_parameter_i", ImmediateUnseen, with_fbo, |g| format!("{:?}", g.get_framebuffer_attachment_parameter_i(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, 0x8CD0))),
    ("get_tex_level_parameter_i", ImmediateUnseen, textured, |g| format!("{}", g.get_tex_level_parameter_i(gl::TEXTURE_2D, 0, gl::TEXTURE_WIDTH))),
    ("stencil_func", Compiled, none, |g| { g.stencil_func(gl::EQUAL, 3, 7); String::new() }),
    ("stencil_func_separate", Compiled, none, |g| { g.stencil_func_separate(gl::BACK, gl::LESS, 2, 5); String::new() }),
    ("stencil_op", Compiled, none, |g| { g.stencil_op(gl::INCR, gl::DECR, gl::INVERT); String::new() }),
    ("stencil_op_separate", Compiled, none, |g| { g.stencil_op_separate(gl::FRONT, gl::ZERO, gl::REPLACE, gl::INCR); String::new() }),
    ("stencil_mask", Compiled, none, |g| { g.stencil_mask(3); String::new() }),
    ("stencil_mask_separate", Compiled, none, |g| { g.stencil_mask_separate(gl::FRONT, 5); String::new() }),
    ("clear_stencil", Compiled, none, |g| { g.clear_stencil(4); String::new() }),
    ("active_stencil_face", Compiled, none, |g| { g.active_stencil_face(gl::BACK); g.stencil_func(gl::LESS, 1, 3); String::new() }),
    ("stencil_func_separate_ati", Compiled, none, |g| { g.stencil_func_separate_ati(gl::LESS, gl::GEQUAL, 2, 5); String::new() }),
    ("clear_accum", Compiled, none, |g| { g.clear_accum(0.5, -0.25, 1.0, 0.0); g.clear(gl::ACCUM_BUFFER_BIT); String::new() }),
    ("accum", Compiled, none, |g| { g.accum(gl::LOAD, 0.5); String::new() }),
    ("gen_queries", ImmediateUnseen, none, |g| format!("{:?}", g.gen_queries(2))),
    ("delete_queries", Immediate, |g| { g.begin_query(ffvk_gl::queries::SAMPLES_PASSED, 7); g.end_query(ffvk_gl::queries::SAMPLES_PASSED); String::new() }, |g| { g.delete_queries(&[7]); format!("{}", g.is_query(7)) }),
    ("is_query", ImmediateUnseen, none, |g| format!("{}", g.is_query(1))),
    ("begin_query", Compiled, none, |g| { g.begin_query(ffvk_gl::queries::SAMPLES_PASSED, 5); String::new() }),
    ("end_query", Compiled, |g| { g.begin_query(ffvk_gl::queries::SAMPLES_PASSED, 5); String::new() }, |g| { g.end_query(ffvk_gl::queries::SAMPLES_PASSED); String::new() }),
    ("get_query_iv", ImmediateUnseen, none, |g| format!("{}", g.get_query_iv(ffvk_gl::queries::SAMPLES_PASSED, ffvk_gl::queries::QUERY_COUNTER_BITS))),
    ("get_query_object_iv", ImmediateUnseen, |g| { g.begin_query(ffvk_gl::queries::SAMPLES_PASSED, 5); g.end_query(ffvk_gl::queries::SAMPLES_PASSED); String::new() }, |g| format!("{}", g.get_query_object_iv(5, ffvk_gl::queries::QUERY_RESULT))),
    ("get_query_object_uiv", ImmediateUnseen, |g| { g.begin_query(ffvk_gl::queries::SAMPLES_PASSED, 5); g.end_query(ffvk_gl::queries::SAMPLES_PASSED); String::new() }, |g| format!("{}", g.get_query_object_uiv(5, ffvk_gl::queries::QUERY_RESULT_AVAILABLE))),
    ("clip_plane", Compiled, |g| { g.enable(gl::CLIP_PLANE0); String::new() }, |g| { g.clip_plane(gl::CLIP_PLANE0, [1.0, 0.0, 0.0, 0.5]); String::new() }),
    ("get_clip_plane", ImmediateUnseen, none, |g| format!("{:?}", g.get_clip_plane(gl::CLIP_PLANE0))),
    ("logic_op", Compiled, none, |g| { g.logic_op(gl::XOR); String::new() }),
    ("draw_buffer", Compiled, none, |g| { g.draw_buffer(gl::NONE); String::new() }),
    ("read_buffer", Compiled, none, |g| { g.read_buffer(gl::FRONT); String::new() }),
    ("point_parameter_f", Compiled, none, |g| { g.point_parameter_f(ffvk_gl::points::POINT_SIZE_MIN, 2.0); String::new() }),
    ("point_parameter_fv", Compiled, none, |g| { g.point_parameter_fv(ffvk_gl::points::POINT_DISTANCE_ATTENUATION, &[1.0, 0.5, 0.25]); String::new() }),
    ("point_parameter_i", Compiled, none, |g| { g.point_parameter_i(ffvk_gl::points::POINT_SIZE_MAX, 8); String::new() }),
    ("point_parameter_iv", Compiled, none, |g| { g.point_parameter_iv(ffvk_gl::points::POINT_FADE_THRESHOLD_SIZE, &[2]); String::new() }),
    ("line_stipple", Compiled, none, |g| { g.line_stipple(3, 0x0f0f); String::new() }),
    ("polygon_stipple", Compiled, |g| { g.enable(gl::POLYGON_STIPPLE); String::new() }, |g| { g.polygon_stipple(&[0xA5; 128]); String::new() }),
    ("get_polygon_stipple", ImmediateUnseen, none, |g| { let mut v = [0u8; 128]; g.get_polygon_stipple(&mut v); format!("{:?}", &v[..8]) }),
    ("edge_flag", Compiled, none, |g| { g.edge_flag(false); String::new() }),
    ("tex_image_1d", Compiled, unit_1d_on, |g| { g.tex_image_1d(gl::TEXTURE_1D, 0, gl::RGBA as i32, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&[200; 8])); String::new() }),
    ("tex_sub_image_1d", Compiled, tex1d, |g| { g.tex_sub_image_1d(gl::TEXTURE_1D, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &[9; 4]); String::new() }),
    ("copy_tex_image_1d", Compiled, tex1d, |g| { g.copy_tex_image_1d(gl::TEXTURE_1D, 0, gl::RGBA, 0, 0, 4, 0); String::new() }),
    ("copy_tex_sub_image_1d", Compiled, tex1d, |g| { g.copy_tex_sub_image_1d(gl::TEXTURE_1D, 0, 0, 0, 0, 2); String::new() }),
    ("tex_image_3d", Compiled, unit_3d_on, |g| { g.tex_image_3d(gl::TEXTURE_3D, 0, gl::RGBA as i32, 2, 2, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&[200; 32])); String::new() }),
    ("tex_sub_image_3d", Compiled, tex3d, |g| { g.tex_sub_image_3d(gl::TEXTURE_3D, 0, 1, 1, 1, 1, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &[9; 4]); String::new() }),
    ("copy_tex_sub_image_3d", Compiled, tex3d, |g| { g.copy_tex_sub_image_3d(gl::TEXTURE_3D, 0, 0, 0, 1, 0, 0, 2, 2); String::new() }),
    // ffvk's own call (no GL entry point, so no display-list rule): executes at once.
    ("polycube_image", ImmediateUnseen, textured, |g| { g.polycube_image(None); format!("{}", g.get_error()) }),
    ("get_tex_env_fv", ImmediateUnseen, none, |g| format!("{:?}", g.get_tex_env_fv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR))),
    ("get_tex_env_iv", ImmediateUnseen, none, |g| format!("{:?}", g.get_tex_env_iv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE))),
    ("get_tex_parameter_fv", ImmediateUnseen, textured, |g| format!("{:?}", g.get_tex_parameter_fv(gl::TEXTURE_2D, gl::TEXTURE_BORDER_COLOR))),
    ("get_tex_parameter_iv", ImmediateUnseen, textured, |g| format!("{:?}", g.get_tex_parameter_iv(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER))),
    ("get_tex_gen_fv", ImmediateUnseen, none, |g| format!("{:?}", g.get_tex_gen_fv(gl::S, gl::OBJECT_PLANE))),
    ("get_tex_gen_iv", ImmediateUnseen, none, |g| format!("{:?}", g.get_tex_gen_iv(gl::T, gl::TEXTURE_GEN_MODE))),
    ("gen_buffers", ImmediateUnseen, none, |g| { let b = g.gen_buffers(2); format!("{b:?} {}", g.is_buffer(b[0])) }),
    ("delete_buffers", Immediate, with_buffer, |g| { g.delete_buffers(&[1]); String::new() }),
    ("is_buffer", ImmediateUnseen, with_buffer, |g| format!("{}", g.is_buffer(1))),
    ("bind_buffer", Immediate, |g| format!("{:?}", g.gen_buffers(1)), |g| { g.bind_buffer(gl::ARRAY_BUFFER, 1); String::new() }),
    ("buffer_data", ImmediateUnseen, with_buffer, |g| { g.buffer_data(gl::ARRAY_BUFFER, 32, None, gl::DYNAMIC_DRAW); buffer_size(g) }),
    ("buffer_sub_data", ImmediateUnseen, with_buffer, |g| { g.buffer_sub_data(gl::ARRAY_BUFFER, 4, &[1, 2, 3]); format!("{:?}", g.get_buffer_sub_data(gl::ARRAY_BUFFER, 0, 8)) }),
    ("get_buffer_sub_data", ImmediateUnseen, with_buffer, |g| format!("{:?}", g.get_buffer_sub_data(gl::ARRAY_BUFFER, 2, 4))),
    ("map_buffer", ImmediateUnseen, with_buffer, |g| { let m = g.map_buffer(gl::ARRAY_BUFFER, gl::READ_WRITE); format!("{m:?} {}", g.get_buffer_parameter_i(gl::ARRAY_BUFFER, gl::BUFFER_MAPPED)) }),
    ("unmap_buffer", ImmediateUnseen, mapped, |g| { let r = g.unmap_buffer(gl::ARRAY_BUFFER, Some(&[5; 16])); format!("{r} {:?}", g.get_buffer_sub_data(gl::ARRAY_BUFFER, 0, 4)) }),
    ("map_buffer_range", ImmediateUnseen, with_buffer, |g| { let m = g.map_buffer_range(gl::ARRAY_BUFFER, 4, 8, gl::MAP_READ_BIT | gl::MAP_WRITE_BIT); format!("{m:?} {}", g.get_buffer_parameter_i(gl::ARRAY_BUFFER, gl::BUFFER_MAP_OFFSET)) }),
    ("flush_mapped_buffer_range", ImmediateUnseen, with_buffer, |g| { let _ = g.map_buffer_range(gl::ARRAY_BUFFER, 4, 8, gl::MAP_WRITE_BIT | gl::MAP_FLUSH_EXPLICIT_BIT); g.flush_mapped_buffer_range(gl::ARRAY_BUFFER, 2, 2, Some(&[9; 8])); format!("{:?}", g.get_buffer_parameter_i(gl::ARRAY_BUFFER, gl::BUFFER_MAPPED)) }),
    ("get_tex_image", ImmediateUnseen, textured, |g| format!("{:?}", g.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, 0))),
    ("tex_storage_1d", Immediate, named_texture_1d, |g| { g.tex_storage_1d(gl::TEXTURE_1D, 2, gl::RGBA8, 4); String::new() }),
    ("tex_storage_2d", Immediate, named_texture, |g| { g.tex_storage_2d(gl::TEXTURE_2D, 3, gl::RGBA8, 4, 4); String::new() }),
    ("tex_storage_3d", Immediate, named_texture_3d, |g| { g.tex_storage_3d(gl::TEXTURE_3D, 2, gl::RGBA8, 4, 4, 2); String::new() }),
    ("get_buffer_parameter_i", ImmediateUnseen, with_buffer, buffer_size),
    ("vertex_pointer_data", Immediate, vertex_array_on, |g| { g.vertex_pointer_data(2, gl::FLOAT, 0, ffvk_gl::ArrayData::Client(&f32_bytes(&[0.0, 0.0, 1.0, 0.0, 0.0, 1.0]))); String::new() }),
    ("normal_pointer_data", Immediate, |g| arrays_with(g, gl::NORMAL_ARRAY), |g| { g.normal_pointer_data(gl::BYTE, 0, ffvk_gl::ArrayData::Client(&[0, 0, 127, 0, 127, 0, 127, 0, 0])); String::new() }),
    ("color_pointer_data", Immediate, |g| arrays_with(g, gl::COLOR_ARRAY), |g| { g.color_pointer_data(4, gl::UNSIGNED_BYTE, 0, ffvk_gl::ArrayData::Client(&[255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255])); String::new() }),
    ("tex_coord_pointer_data", Immediate, |g| arrays_with(g, gl::TEXTURE_COORD_ARRAY), |g| { g.tex_coord_pointer_data(2, gl::UNSIGNED_BYTE, 0, ffvk_gl::ArrayData::Client(&[0, 0, 1, 0, 0, 1])); String::new() }),
    ("interleaved_arrays", Immediate, none, |g| { g.interleaved_arrays(gl::V2F, 0, ffvk_gl::ArrayData::Client(&f32_bytes(&[0.0, 0.0, 1.0, 0.0, 0.0, 1.0]))); String::new() }),
    ("array_element", Compiled, arrays, |g| { g.begin(gl::TRIANGLES); for i in 0..3 { g.array_element(i) } g.end(); String::new() }),
    ("draw_elements_data", Compiled, arrays, |g| { g.draw_elements_data(gl::TRIANGLES, 3, gl::UNSIGNED_BYTE, ffvk_gl::ArrayData::Client(&[2, 1, 0])); String::new() }),
    ("draw_range_elements", Compiled, arrays, |g| { g.draw_range_elements(gl::TRIANGLES, 0, 2, 3, gl::UNSIGNED_BYTE, ffvk_gl::ArrayData::Client(&[1, 2, 0])); String::new() }),
    ("multi_draw_arrays", Compiled, arrays, |g| { g.multi_draw_arrays(gl::TRIANGLES, &[0], &[3]); String::new() }),
    ("multi_draw_elements", Compiled, arrays, |g| { g.multi_draw_elements(gl::TRIANGLES, &[3], gl::UNSIGNED_BYTE, &[ffvk_gl::ArrayData::Client(&[0, 2, 1])]); String::new() }),
    ("multi_mode_draw_arrays", Compiled, arrays, |g| { g.multi_mode_draw_arrays(&[gl::POINTS, gl::TRIANGLES], &[0, 0], &[0, 3]); String::new() }),
    ("multi_mode_draw_elements", Compiled, arrays, |g| { g.multi_mode_draw_elements(&[gl::TRIANGLES], &[3], gl::UNSIGNED_BYTE, &[ffvk_gl::ArrayData::Client(&[0, 2, 1])]); String::new() }),
    ("get_pointer_v", ImmediateUnseen, arrays, |g| format!("{:?}", g.get_pointer_v(gl::VERTEX_ARRAY_POINTER).is_some())),
    ("rect_f", Compiled, none, |g| { g.rect_f(0.0, 0.0, 0.5, 0.5); String::new() }),
    ("rect_d", Compiled, none, |g| { g.rect_d(-0.5, -0.5, 0.5, 0.25); String::new() }),
    ("call_lists", Compiled, with_list, |g| { g.call_lists(1, gl::UNSIGNED_INT, &INNER.to_ne_bytes()); String::new() }),
    ("list_base", Compiled, none, |g| { g.list_base(7); String::new() }),
    ("get_string", ImmediateUnseen, none, |g| format!("{:?}", g.get_string(gl::VENDOR))),
    ("get_boolean_v", ImmediateUnseen, none, |g| format!("{:?}", g.get_boolean_v(gl::DEPTH_WRITEMASK))),
    ("get_double_v", ImmediateUnseen, none, |g| format!("{:?}", g.get_double_v(gl::DEPTH_RANGE))),
    ("map1_f", Compiled, eval1, |g| { g.map1_f(gl::MAP1_VERTEX_3, 0.0, 1.0, 4, 2, &[0.0, 0.0, 0.0, 9.0, 1.0, 0.5, 0.0]); g.eval_mesh1(gl::LINE, 0, 1); String::new() }),
    ("map1_d", Compiled, eval1, |g| { g.map1_d(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 2, &[0.0, 0.0, 0.0, 1.0, 0.5, 0.0]); g.eval_mesh1(gl::LINE, 0, 1); String::new() }),
    ("map2_f", Compiled, eval2, |g| { g.map2_f(gl::MAP2_VERTEX_3, 0.0, 1.0, 3, 2, 0.0, 1.0, 6, 2, &[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0]); g.eval_mesh2(gl::FILL, 0, 1, 0, 1); String::new() }),
    ("map2_d", Compiled, eval2, |g| { g.map2_d(gl::MAP2_VERTEX_3, 0.0, 1.0, 3, 2, 0.0, 1.0, 6, 2, &[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0]); g.eval_mesh2(gl::FILL, 0, 1, 0, 1); String::new() }),
    ("map_grid1_f", Compiled, none, |g| { g.map_grid1_f(3, 0.5, 2.0); String::new() }),
    ("map_grid2_f", Compiled, none, |g| { g.map_grid2_f(3, 0.5, 2.0, 4, -1.0, 1.0); String::new() }),
    ("eval_coord1_f", Compiled, eval1, |g| { g.begin(gl::POINTS); g.eval_coord1_f(0.5); g.end(); String::new() }),
    ("eval_coord2_f", Compiled, eval2, |g| { g.begin(gl::POINTS); g.eval_coord2_f(0.5, 0.25); g.end(); String::new() }),
    ("eval_point1", Compiled, eval1, |g| { g.begin(gl::POINTS); g.eval_point1(1); g.end(); String::new() }),
    ("eval_point2", Compiled, eval2, |g| { g.begin(gl::POINTS); g.eval_point2(1, 0); g.end(); String::new() }),
    ("eval_mesh1", Compiled, eval1, |g| { g.eval_mesh1(gl::LINE, 0, 2); String::new() }),
    ("eval_mesh2", Compiled, eval2, |g| { g.eval_mesh2(gl::FILL, 0, 1, 0, 1); String::new() }),
    ("get_map_fv", ImmediateUnseen, eval1, |g| format!("{:?}", g.get_map_fv(gl::MAP1_VERTEX_3, gl::COEFF))),
    ("get_map_iv", ImmediateUnseen, eval1, |g| format!("{:?}", g.get_map_iv(gl::MAP2_VERTEX_3, gl::ORDER))),
    // Small state completeness: colour index, positions, residency, draw buffers, coverage,
    // the client attribute stack (never compiled), the imaging subset (an error at once).
    ("index_f", Compiled, none, |g| { g.index_f(2.5); String::new() }),
    ("clear_index", Compiled, none, |g| { g.clear_index(3.0); String::new() }),
    ("index_mask", Compiled, none, |g| { g.index_mask(0xF0); String::new() }),
    ("index_pointer", Immediate, none, |g| { g.index_pointer(gl::SHORT, 6, ffvk_gl::ArrayData::Client(&[0; 12])); String::new() }),
    ("prioritize_textures", Compiled, |g| { let t = g.gen_textures(1); g.bind_texture(gl::TEXTURE_2D, t[0]); String::new() }, |g| { g.prioritize_textures(1, &[1], &[0.25]); String::new() }),
    ("are_textures_resident", ImmediateUnseen, |g| { g.gen_textures(1); String::new() }, |g| format!("{}", g.are_textures_resident(1, &[1]))),
    ("sample_coverage", Compiled, none, |g| { g.sample_coverage(0.5, true); String::new() }),
    ("gen_samplers", ImmediateUnseen, none, |g| format!("{:?}", g.gen_samplers(2))),
    ("delete_samplers", Immediate, sampled, |g| { g.delete_samplers(&[1]); String::new() }),
    ("is_sampler", ImmediateUnseen, |g| { g.gen_samplers(1); String::new() }, |g| format!("{}", g.is_sampler(1))),
    ("bind_sampler", Compiled, sampler_made, |g| { g.bind_sampler(0, 1); String::new() }),
    ("sampler_parameter_i", Compiled, sampled, |g| { g.sampler_parameter_i(1, gl::TEXTURE_WRAP_T, gl::CLAMP_TO_EDGE as i32); String::new() }),
    ("sampler_parameter_f", Compiled, sampled, |g| { g.sampler_parameter_f(1, gl::TEXTURE_MAX_LOD, 0.5); String::new() }),
    ("sampler_parameter_iv", Compiled, sampled, |g| { g.sampler_parameter_iv(1, gl::TEXTURE_BORDER_COLOR, &[i32::MAX, 0, 0, i32::MAX]); String::new() }),
    ("sampler_parameter_fv", Compiled, sampled, |g| { g.sampler_parameter_fv(1, gl::TEXTURE_BORDER_COLOR, &[0.0, 1.0, 0.0, 1.0]); String::new() }),
    ("get_sampler_parameter_iv", ImmediateUnseen, sampled, |g| format!("{:?}", g.get_sampler_parameter_iv(1, gl::TEXTURE_MIN_FILTER))),
    ("get_sampler_parameter_fv", ImmediateUnseen, sampled, |g| format!("{:?}", g.get_sampler_parameter_fv(1, gl::TEXTURE_MIN_FILTER))),
    ("draw_buffers", Compiled, none, |g| { g.draw_buffers(1, &[gl::NONE]); String::new() }),
    ("push_client_attrib", Immediate, none, |g| { g.push_client_attrib(gl::CLIENT_PIXEL_STORE_BIT); String::new() }),
    ("pop_client_attrib", Immediate, |g| { g.pixel_store_i(gl::UNPACK_ALIGNMENT, 2); g.push_client_attrib(gl::CLIENT_PIXEL_STORE_BIT); g.pixel_store_i(gl::UNPACK_ALIGNMENT, 8); String::new() }, |g| { g.pop_client_attrib(); String::new() }),
    // ARB_imaging convolution: each filter or parameter shows in a compiled image after it.
    ("convolution_filter_1d", Compiled, |g| on(g, gl::CONVOLUTION_1D), |g| { g.convolution_filter_1d(gl::CONVOLUTION_1D, gl::RGBA, 3, gl::RGBA, gl::UNSIGNED_BYTE, &[255; 12]); conv_tex_1d(g) }),
    ("convolution_filter_2d", Compiled, |g| on(g, gl::CONVOLUTION_2D), |g| { g.convolution_filter_2d(gl::CONVOLUTION_2D, gl::RGBA, 2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &[64; 16]); conv_drawn(g) }),
    ("separable_filter_2d", Compiled, |g| on(g, gl::SEPARABLE_2D), |g| { g.separable_filter_2d(gl::SEPARABLE_2D, gl::RGBA, 2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &[128; 8], &[128; 8]); conv_drawn(g) }),
    ("copy_convolution_filter_1d", Compiled, |g| on(g, gl::CONVOLUTION_1D), |g| { g.copy_convolution_filter_1d(gl::CONVOLUTION_1D, gl::RGBA, 0, 0, 3); conv_tex_1d(g) }),
    ("copy_convolution_filter_2d", Compiled, |g| on(g, gl::CONVOLUTION_2D), |g| { g.copy_convolution_filter_2d(gl::CONVOLUTION_2D, gl::RGBA, 0, 0, 2, 2); conv_drawn(g) }),
    ("convolution_parameter_f", Compiled, conv_3x3, |g| { g.convolution_parameter_f(gl::CONVOLUTION_2D, gl::CONVOLUTION_BORDER_MODE, gl::REPLICATE_BORDER as f32); conv_drawn(g) }),
    ("convolution_parameter_fv", Compiled, |g| { conv_3x3(g); g.convolution_parameter_f(gl::CONVOLUTION_2D, gl::CONVOLUTION_BORDER_MODE, gl::CONSTANT_BORDER as f32); String::new() }, |g| { g.convolution_parameter_fv(gl::CONVOLUTION_2D, gl::CONVOLUTION_BORDER_COLOR, &[1.0, 0.0, 0.0, 1.0]); conv_drawn(g) }),
    ("get_convolution_filter", ImmediateUnseen, conv_3x3, |g| format!("{:?}", g.get_convolution_filter(gl::CONVOLUTION_2D, gl::RGBA, gl::FLOAT))),
    ("get_separable_filter", ImmediateUnseen, none, |g| format!("{:?}", g.get_separable_filter(gl::SEPARABLE_2D, gl::RGBA, gl::UNSIGNED_BYTE))),
    ("get_convolution_parameter_fv", ImmediateUnseen, none, |g| format!("{:?}", g.get_convolution_parameter_fv(gl::CONVOLUTION_1D, gl::MAX_CONVOLUTION_WIDTH))),
    // GL_ARB_imaging's tables, histogram and minmax (`imaging/`): the probes draw pixels
    // through the stage they change; the resets show through the error of a bad target.
    ("color_table", Compiled, table_on, |g| { g.color_table(gl::COLOR_TABLE, gl::RGB as i32, 2, gl::RGBA, gl::UNSIGNED_BYTE, &[9; 8]); g.draw_pixels(2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &PIXELS); String::new() }),
    ("color_sub_table", Compiled, table_defined, |g| { g.color_sub_table(gl::COLOR_TABLE, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &[7; 4]); g.draw_pixels(2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &PIXELS); String::new() }),
    ("copy_color_table", Compiled, table_on, |g| { g.copy_color_table(gl::COLOR_TABLE, gl::RGB as i32, 0, 0, 2); g.draw_pixels(2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &PIXELS); String::new() }),
    ("copy_color_sub_table", Compiled, table_defined, |g| { g.copy_color_sub_table(gl::COLOR_TABLE, 0, 0, 0, 2); g.draw_pixels(2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &PIXELS); String::new() }),
    ("color_table_parameter_fv", Compiled, table_on, |g| { g.color_table_parameter_fv(gl::COLOR_TABLE, gl::COLOR_TABLE_BIAS, &[0.5; 4]); g.color_table(gl::COLOR_TABLE, gl::RGB as i32, 2, gl::RGBA, gl::UNSIGNED_BYTE, &[9; 8]); g.draw_pixels(2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &PIXELS); String::new() }),
    ("color_table_parameter_iv", Compiled, table_on, |g| { g.color_table_parameter_iv(gl::COLOR_TABLE, gl::COLOR_TABLE_SCALE, &[0; 4]); g.color_table(gl::COLOR_TABLE, gl::RGB as i32, 2, gl::RGBA, gl::UNSIGNED_BYTE, &[9; 8]); g.draw_pixels(2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &PIXELS); String::new() }),
    ("get_color_table", ImmediateUnseen, table_defined, |g| format!("{:?}", g.get_color_table(gl::COLOR_TABLE, gl::RGBA, gl::UNSIGNED_BYTE))),
    ("get_color_table_parameter_fv", ImmediateUnseen, table_defined, |g| format!("{:?}", g.get_color_table_parameter_fv(gl::COLOR_TABLE, gl::COLOR_TABLE_WIDTH))),
    ("get_color_table_parameter_iv", ImmediateUnseen, table_defined, |g| format!("{:?}", g.get_color_table_parameter_iv(gl::COLOR_TABLE, gl::COLOR_TABLE_FORMAT))),
    ("histogram", Compiled, histogram_sink, |g| { g.histogram(gl::HISTOGRAM, 2, gl::RGB as i32, false); g.draw_pixels(2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &PIXELS); String::new() }),
    ("reset_histogram", Compiled, none, |g| { g.reset_histogram(gl::MINMAX); String::new() }),
    ("get_histogram", ImmediateUnseen, histogram_sink, |g| format!("{:?}", g.get_histogram(gl::HISTOGRAM, true, gl::RGBA, gl::FLOAT))),
    ("get_histogram_parameter_fv", ImmediateUnseen, histogram_sink, |g| format!("{:?}", g.get_histogram_parameter_fv(gl::HISTOGRAM, gl::HISTOGRAM_WIDTH))),
    ("get_histogram_parameter_iv", ImmediateUnseen, histogram_sink, |g| format!("{:?}", g.get_histogram_parameter_iv(gl::HISTOGRAM, gl::HISTOGRAM_SINK))),
    ("minmax", Compiled, minmax_sink, |g| { g.minmax(gl::MINMAX, gl::RGB as i32, false); g.draw_pixels(2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &PIXELS); String::new() }),
    ("reset_minmax", Compiled, none, |g| { g.reset_minmax(gl::HISTOGRAM); String::new() }),
    ("get_minmax", ImmediateUnseen, minmax_sink, |g| format!("{:?}", g.get_minmax(gl::MINMAX, true, gl::RGBA, gl::FLOAT))),
    ("get_minmax_parameter_fv", ImmediateUnseen, minmax_sink, |g| format!("{:?}", g.get_minmax_parameter_fv(gl::MINMAX, gl::MINMAX_FORMAT))),
    ("get_minmax_parameter_iv", ImmediateUnseen, minmax_sink, |g| format!("{:?}", g.get_minmax_parameter_iv(gl::MINMAX, gl::MINMAX_SINK))),
    ("render_mode", Immediate, |g| { g.select_buffer(16); String::new() }, |g| format!("{}", g.render_mode(gl::SELECT))),
    ("select_buffer", Immediate, none, |g| { g.select_buffer(16); String::new() }),
    ("feedback_buffer", Immediate, none, |g| { g.feedback_buffer(16, gl::_3D); String::new() }),
    ("init_names", Compiled, |g| { selecting(g); g.push_name(3); String::new() }, |g| { g.init_names(); String::new() }),
    ("load_name", Compiled, |g| { selecting(g); g.push_name(3); String::new() }, |g| { g.load_name(5); String::new() }),
    ("push_name", Compiled, selecting, |g| { g.push_name(1); String::new() }),
    ("pop_name", Compiled, |g| { selecting(g); g.push_name(3); String::new() }, |g| { g.pop_name(); String::new() }),
    ("pass_through", Compiled, |g| { g.feedback_buffer(64, gl::_2D); g.render_mode(gl::FEEDBACK); String::new() }, |g| { g.pass_through(2.0); String::new() }),
    ("selection_buffer_data", ImmediateUnseen, none, |g| format!("{:?}", g.selection_buffer_data())),
    ("feedback_buffer_data", ImmediateUnseen, none, |g| format!("{:?}", g.feedback_buffer_data())),
    // GL 1.4 secondary colour and fog coordinates (`seccolor.rs`).
    ("secondary_color3f", Compiled, none, |g| { g.secondary_color3f(0.5, 0.25, 0.125); String::new() }),
    ("fog_coord_f", Compiled, none, |g| { g.fog_coord_f(2.5); String::new() }),
    ("secondary_color_pointer_data", Immediate, |g| arrays_with(g, gl::SECONDARY_COLOR_ARRAY), |g| { g.secondary_color_pointer_data(3, gl::UNSIGNED_BYTE, 0, ffvk_gl::ArrayData::Client(&[255, 0, 0, 0, 255, 0, 0, 0, 255])); String::new() }),
    ("edge_flag_pointer_data", Immediate, |g| { g.polygon_mode(gl::FRONT_AND_BACK, gl::LINE); arrays_with(g, gl::EDGE_FLAG_ARRAY) }, |g| { g.edge_flag_pointer_data(0, ffvk_gl::ArrayData::Client(&[1, 0, 1])); String::new() }),
    ("fog_coord_pointer_data", Immediate, |g| arrays_with(g, gl::FOG_COORDINATE_ARRAY), |g| { g.fog_coord_pointer_data(gl::FLOAT, 0, ffvk_gl::ArrayData::Client(&f32_bytes(&[1.0, 2.0, 3.0]))); String::new() }),
];

/// GL_COLOR_TABLE enabled (no table yet).
fn table_on(g: &mut Ctx) -> String {
    g.enable(gl::COLOR_TABLE);
    String::new()
}

/// GL_COLOR_TABLE enabled with a 2-entry RGBA table.
fn table_defined(g: &mut Ctx) -> String {
    g.color_table(
        gl::COLOR_TABLE,
        gl::RGBA as i32,
        2,
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        &[40, 80, 120, 160, 200, 220, 240, 250],
    );
    table_on(g)
}

/// A histogram that sinks every pixel, enabled (a glDrawPixels then draws nothing).
fn histogram_sink(g: &mut Ctx) -> String {
    g.histogram(gl::HISTOGRAM, 4, gl::RGBA as i32, true);
    g.enable(gl::HISTOGRAM);
    String::new()
}

/// A minmax that sinks every pixel, enabled.
fn minmax_sink(g: &mut Ctx) -> String {
    g.minmax(gl::MINMAX, gl::RGBA as i32, true);
    g.enable(gl::MINMAX);
    String::new()
}

/// MAP1_VERTEX_3 enabled, a line as its map.
fn eval1(g: &mut Ctx) -> String {
    g.map1_f(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 2, &[-1.0, -1.0, 0.0, 1.0, 1.0, 0.0]);
    g.enable(gl::MAP1_VERTEX_3);
    String::new()
}

/// MAP2_VERTEX_3 enabled, a square as its map.
fn eval2(g: &mut Ctx) -> String {
    g.map2_f(
        gl::MAP2_VERTEX_3,
        0.0,
        1.0,
        3,
        2,
        0.0,
        1.0,
        6,
        2,
        &[-1.0, -1.0, 0.0, 1.0, -1.0, 0.0, -1.0, 1.0, 0.0, 1.0, 1.0, 0.0],
    );
    g.enable(gl::MAP2_VERTEX_3);
    String::new()
}

/// GL_SELECT mode with a 64-entry buffer.
fn selecting(g: &mut Ctx) -> String {
    g.select_buffer(64);
    g.render_mode(gl::SELECT);
    String::new()
}

/// Values every observation reads (state the calls above change).
const PNAMES: &[GLenum] = &[
    gl::VIEWPORT,
    gl::DEPTH_RANGE,
    gl::MODELVIEW_MATRIX,
    gl::PROJECTION_MATRIX,
    gl::TEXTURE_MATRIX,
    gl::MATRIX_MODE,
    gl::MODELVIEW_STACK_DEPTH,
    gl::CURRENT_COLOR,
    gl::CURRENT_NORMAL,
    gl::CURRENT_TEXTURE_COORDS,
    gl::CURRENT_SECONDARY_COLOR,
    gl::CURRENT_FOG_COORDINATE,
    gl::COLOR_CLEAR_VALUE,
    gl::DEPTH_CLEAR_VALUE,
    gl::DEPTH_FUNC,
    gl::DEPTH_WRITEMASK,
    gl::COLOR_WRITEMASK,
    gl::SHADE_MODEL,
    gl::PROVOKING_VERTEX,
    gl::CULL_FACE_MODE,
    gl::FRONT_FACE,
    gl::BLEND_SRC,
    gl::BLEND_DST,
    gl::ALPHA_TEST_FUNC,
    gl::ALPHA_TEST_REF,
    gl::SCISSOR_BOX,
    gl::POINT_SIZE,
    gl::LINE_WIDTH,
    gl::TEXTURE_BINDING_2D,
    gl::ACTIVE_TEXTURE,
    gl::CLIENT_ACTIVE_TEXTURE,
    gl::UNPACK_ALIGNMENT,
    gl::LIGHT_MODEL_AMBIENT,
    gl::LIGHT_MODEL_TWO_SIDE,
    gl::FRAMEBUFFER_BINDING,
    gl::RENDERBUFFER_BINDING,
    gl::FOG_MODE,
    gl::FOG_DENSITY,
    gl::FOG_COLOR,
    gl::FOG_HINT,
    gl::BLEND_COLOR,
    gl::BLEND_EQUATION,
    gl::POLYGON_OFFSET_FACTOR,
    gl::LIST_INDEX,
    gl::ATTRIB_STACK_DEPTH,
    gl::STENCIL_FUNC,
    gl::STENCIL_REF,
    gl::STENCIL_VALUE_MASK,
    gl::STENCIL_FAIL,
    gl::STENCIL_PASS_DEPTH_PASS,
    gl::STENCIL_WRITEMASK,
    gl::STENCIL_CLEAR_VALUE,
    gl::LOGIC_OP_MODE,
    gl::DRAW_BUFFER,
    gl::CURRENT_INDEX,
    gl::INDEX_CLEAR_VALUE,
    gl::INDEX_WRITEMASK,
    gl::INDEX_ARRAY_TYPE,
    gl::INDEX_ARRAY_STRIDE,
    gl::CURRENT_RASTER_POSITION,
    gl::SAMPLE_COVERAGE_VALUE,
    gl::SAMPLE_COVERAGE_INVERT,
    gl::CLIENT_ATTRIB_STACK_DEPTH,
    gl::READ_BUFFER,
    gl::LINE_STIPPLE_PATTERN,
    gl::LINE_STIPPLE_REPEAT,
    ffvk_gl::points::POINT_SIZE_MIN,
    ffvk_gl::points::POINT_SIZE_MAX,
    ffvk_gl::points::POINT_FADE_THRESHOLD_SIZE,
    ffvk_gl::points::POINT_DISTANCE_ATTENUATION,
    gl::TEXTURE_BINDING_1D,
    gl::TEXTURE_BINDING_3D,
    gl::ARRAY_BUFFER_BINDING,
    gl::LIST_BASE,
    gl::EDGE_FLAG,
    gl::MAP1_GRID_DOMAIN,
    gl::MAP1_GRID_SEGMENTS,
    gl::MAP2_GRID_DOMAIN,
    gl::MAP2_GRID_SEGMENTS,
    gl::RENDER_MODE,
    gl::NAME_STACK_DEPTH,
    gl::SELECTION_BUFFER_SIZE,
    gl::FEEDBACK_BUFFER_SIZE,
    gl::FEEDBACK_BUFFER_TYPE,
];

/// What a context shows: a draw's commands (with the state it captures), every value in
/// [`PNAMES`], every capability and client array, the framebuffer status, the error.
fn observe(g: &mut Ctx) -> String {
    let mut s = String::new();
    g.begin(gl::TRIANGLES);
    tri(g);
    g.end();
    if g.is_enabled(gl::VERTEX_ARRAY) {
        g.draw_arrays(gl::TRIANGLES, 0, 3);
    }
    g.finish();
    s.push_str(&std::mem::take(&mut g.backend_mut().0));
    for &p in PNAMES {
        let _ = write!(s, "|{:?}", g.get_float_v(p));
    }
    let arrays = [gl::VERTEX_ARRAY, gl::NORMAL_ARRAY, gl::COLOR_ARRAY, gl::TEXTURE_COORD_ARRAY];
    for cap in Capability::ALL.iter().map(|c| c.gl()).chain(arrays) {
        s.push(if g.is_enabled(cap) { '1' } else { '0' });
    }
    let _ = write!(s, "|{:?}", g.get_tex_parameter_fv(gl::TEXTURE_2D, gl::TEXTURE_PRIORITY));
    let _ = write!(s, "|{}|{}|{}", g.check_framebuffer_status(gl::FRAMEBUFFER), g.is_list(INNER), g.get_error());
    // In SELECT / FEEDBACK mode the draw above left hits or tokens: leaving the mode shows them.
    if g.get_integer_v(gl::RENDER_MODE) != [gl::RENDER as i32] {
        let n = g.render_mode(gl::RENDER);
        let _ = write!(s, "|{n} {:?} {:?}", g.selection_buffer_data(), g.feedback_buffer_data());
    }
    s
}

fn run(setup: Step, body: impl FnOnce(&mut Ctx) -> String) -> String {
    let mut g = GlContext::new(Recorder::default());
    let set = setup(&mut g);
    let got = body(&mut g);
    format!("{set}|{got}|{}", observe(&mut g))
}

#[test]
fn compiled_calls_wait_for_glcalllist_and_the_others_run_at_once() {
    let mut bad = Vec::new();
    for &(name, mode, setup, probe) in CALLS {
        if mode == ListControl {
            continue;
        }
        let before = run(setup, |_| String::new());
        let direct = run(setup, probe);
        let compiling = |g: &mut Ctx| {
            g.new_list(LIST, gl::COMPILE);
            let r = probe(g);
            g.end_list();
            r
        };
        let compiled = run(setup, compiling);
        if mode != ImmediateUnseen && direct == before {
            bad.push(format!("{name}: the probe shows no effect (strengthen it)"));
        }
        match mode {
            Compiled => {
                if compiled != before {
                    bad.push(format!("{name}: compiled into a list, it acted at once (no ListOp?)"));
                }
                let called = run(setup, |g| {
                    compiling(g);
                    g.call_list(LIST);
                    String::new()
                });
                if called != direct {
                    bad.push(format!("{name}: glCallList does not reproduce the call (replay arm?)"));
                }
            }
            Immediate | ImmediateUnseen => {
                if compiled != direct {
                    bad.push(format!("{name}: GL executes it at once even while a list is compiled"));
                }
            }
            ListControl => {}
        }
    }
    assert!(bad.is_empty(), "display-list handling:\n{}", bad.join("\n"));
}

/// The `fn` names declared in `text` (after `from`, when given).
fn fn_names(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    for line in text.lines() {
        let t = line.trim_start();
        if let Some(rest) = t.strip_prefix("fn ") {
            let name: String = rest.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
            if !name.is_empty() {
                out.push(name);
            }
        }
    }
    out
}

fn gl_methods() -> Vec<String> {
    let api = include_str!("../src/api.rs");
    let start = api.find("pub trait Gl").expect("api.rs declares the Gl trait");
    let end = start + api[start..].find("\n}\n").expect("end of the trait");
    fn_names(&api[start..end])
}

#[test]
fn every_gl_method_is_classified() {
    let methods = gl_methods();
    assert!(methods.len() > 100, "parsed only {} methods", methods.len());
    let missing: Vec<_> = methods.iter().filter(|m| !CALLS.iter().any(|c| c.0 == m.as_str())).collect();
    let stale: Vec<_> = CALLS.iter().map(|c| c.0).filter(|c| !methods.iter().any(|m| m == c)).collect();
    assert!(
        missing.is_empty() && stale.is_empty(),
        "Gl methods without a row in CALLS (say whether GL compiles them into display lists, and \
         give a probe): {missing:?}; rows for no Gl method: {stale:?}"
    );
}

/// `Gl` methods the replayer's dispatch does not call, and why.
const NOT_REPLAYED: &[(&str, &str)] = &[
    ("framebuffer_size", "no GL entry point: ffvk's own query for its callers"),
    ("glu_perspective", "GLU: traces record the GL calls GLU makes"),
    ("glu_look_at", "GLU: as glu_perspective"),
    ("glu_ortho_2d", "GLU: as glu_perspective"),
    ("glu_build_2d_mipmaps", "GLU: as glu_perspective"),
    ("vertex_pointer", "the dispatcher passes every array type through vertex_pointer_data"),
    ("normal_pointer", "as vertex_pointer: normal_pointer_data"),
    ("color_pointer", "as vertex_pointer: color_pointer_data"),
    ("tex_coord_pointer", "as vertex_pointer: tex_coord_pointer_data"),
    ("rect_f", "every glRect* variant is replayed through rect_d"),
    ("call_lists", "list names are remapped: glCallLists is replayed as glCallList of each mapped name"),
    ("polycube_image", POLYCUBE),
    ("selection_buffer_data", SELECT_DATA),
    ("feedback_buffer_data", SELECT_DATA),
];
/// Why the selection / feedback accessors have no dispatch.
const SELECT_DATA: &str = "no GL entry point: ffvk's accessor of the buffer glRenderMode filled (a trace \
                           holds the program's memory; the replayer replays the mode switches)";
/// Why ffvk's polycube call has no dispatch or export.
const POLYCUBE: &str = "ffvk's own call (the polycube target), not a GL entry point";
/// `Gl` methods no libGL export calls, and why.
const NOT_EXPORTED: &[(&str, &str)] = &[
    ("framebuffer_size", "no GL entry point: ffvk's own query for its callers"),
    ("glu_perspective", "GLU lives in libGLU, which runs on top of ffvk's libGL"),
    ("glu_look_at", "GLU: as glu_perspective"),
    ("glu_ortho_2d", "GLU: as glu_perspective"),
    ("glu_build_2d_mipmaps", "GLU: as glu_perspective"),
    ("fog_iv", "glFogiv normalises its integers while reading C memory, then calls fog_fv"),
    ("draw_elements_typed", "glDrawElements decodes the indices while reading C memory, then calls draw_elements_u32"),
    (
        "interleaved_arrays",
        "glInterleavedArrays reads C memory: the export sets the enables and one *_pointer_data per array",
    ),
    ("draw_range_elements", "glDrawRangeElements checks the range, then draws through the glDrawElements path"),
    ("multi_draw_arrays", "glMultiDrawArrays reads the C arrays, then calls draw_arrays per draw"),
    ("multi_draw_elements", "glMultiDrawElements reads the C arrays, then draws each through the glDrawElements path"),
    (
        "multi_mode_draw_arrays",
        "glMultiModeDrawArraysIBM reads the C arrays (with the mode stride), then calls draw_arrays per draw",
    ),
    (
        "multi_mode_draw_elements",
        "glMultiModeDrawElementsIBM reads the C arrays, then draws each through the glDrawElements path",
    ),
    ("rect_f", "glRect is exactly its polygon (GL 2.1 §2.10): the exports draw it with begin/vertex"),
    ("rect_d", "as rect_f"),
    ("polycube_image", POLYCUBE),
];

/// The text of every `.rs` file under `dir` (relative to this crate).
fn sources(dir: &str) -> String {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(dir);
    let mut out = String::new();
    let mut stack = vec![root];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap_or_else(|e| panic!("{}: {e}", d.display())).flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push_str(&std::fs::read_to_string(&p).unwrap_or_default());
            }
        }
    }
    out
}

#[test]
fn every_gl_method_reaches_the_replayer_and_libgl() {
    let replay = sources("../ffvk-replay/src/dispatch");
    let libgl = sources("../ffvk-libgl/src");
    let mut bad = Vec::new();
    for m in gl_methods() {
        let call = format!(".{m}(");
        for (what, text, exempt) in
            [("ffvk-replay dispatch", &replay, NOT_REPLAYED), ("ffvk-libgl", &libgl, NOT_EXPORTED)]
        {
            let is_exempt = exempt.iter().any(|(n, why)| *n == m && !why.is_empty());
            match (text.contains(&call), is_exempt) {
                (false, false) => bad.push(format!("{m}: not called by {what}")),
                (true, true) => bad.push(format!("{m}: called by {what} but listed as exempt")),
                _ => {}
            }
        }
    }
    assert!(bad.is_empty(), "add the dispatch/export, or an exemption with the reason:\n{}", bad.join("\n"));
}
