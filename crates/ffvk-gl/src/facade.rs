//! The GL-named facade: [`crate::Gl`] for [`GlContext`], validating every call exactly as
//! Mesa (the reference) does and recording GL errors; failing calls change nothing.

use glam::{DVec3, Mat4, Vec4};

use crate::cmd::{Cmd, Prim, Vertex};
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::enums::PolygonMode;
use crate::state::UNITS;
use crate::{GLbitfield, GLenum, Gl};

pub(crate) fn clamp01(v: f32) -> f32 {
    // NaN becomes 0, as in Mesa (no NaN reaches a Vulkan struct or a shader from here).
    if v.is_nan() {
        0.0
    } else {
        v.clamp(0.0, 1.0)
    }
}

/// [`clamp01`] of a double, as glDepthRange and glClearDepth take them.
pub(crate) fn clamp01_f64(v: f64) -> f32 {
    clamp01(v as f32)
}

/// GL_MAX_VIEWPORT_DIMS (both dimensions).
pub(crate) const MAX_VIEWPORT: i32 = crate::texture::MAX_TEXTURE_SIZE;

/// The viewport bounds range glViewport clamps the corner to (Mesa's, on llvmpipe; larger
/// than GL's minimum of [-2·max, 2·max - 1]).
pub(crate) const VIEWPORT_BOUNDS: [i32; 2] = [-32768, 32767];

impl<B: Backend> GlContext<B> {
    fn set_cap(&mut self, cap: GLenum, on: bool) {
        if self.in_begin() {
            return;
        }
        if self.record(|| crate::lists::ListOp::Enable(cap, on)) {
            return;
        }
        // Redundant enables keep the current draw state (and the batch) intact.
        if crate::query::is_enabled(self, cap) == Some(on)
            && !matches!(cap, gl::VERTEX_ARRAY | gl::NORMAL_ARRAY | gl::COLOR_ARRAY | gl::TEXTURE_COORD_ARRAY)
        {
            return;
        }
        let unit = self.textures.active;
        let r = &mut self.raster;
        let l = &mut self.lighting;
        match cap {
            gl::DEPTH_TEST => r.fixed.depth_test = on,
            gl::BLEND => r.blend_enabled = on,
            gl::CULL_FACE => r.cull_enabled = on,
            gl::ALPHA_TEST => r.alpha_test = on,
            gl::SCISSOR_TEST => r.scissor_test = on,
            gl::LIGHTING => l.enabled = on,
            c if (gl::LIGHT0..gl::LIGHT0 + 8).contains(&c) => l.light_enabled[(c - gl::LIGHT0) as usize] = on,
            gl::COLOR_MATERIAL => l.color_material = on,
            gl::NORMALIZE => l.normalize = on,
            gl::RESCALE_NORMAL => l.rescale_normal = on,
            gl::TEXTURE_2D => self.textures.units[unit].enabled_2d = on,
            gl::TEXTURE_CUBE_MAP => self.textures.units[unit].enabled_cube = on,
            gl::TEXTURE_GEN_S | gl::TEXTURE_GEN_T | gl::TEXTURE_GEN_R | gl::TEXTURE_GEN_Q => {
                self.textures.units[unit].texgen[(cap - gl::TEXTURE_GEN_S) as usize].enabled = on
            }
            gl::TEXTURE_CUBE_MAP_SEAMLESS => r.cube_seamless = on,
            gl::FOG => {
                r.fog.enabled = on;
                if on && r.fog.source == crate::enums::FogCoordSource::FogCoordinate {
                    crate::fog::report_fog_coordinate(self);
                }
            }
            // Mesa (compatibility profile) takes the client arrays as glEnable caps too.
            gl::VERTEX_ARRAY | gl::NORMAL_ARRAY | gl::COLOR_ARRAY | gl::TEXTURE_COORD_ARRAY => {
                return crate::vertex::client_state(self, cap, on)
            }
            // Accepted, no effect on ffvk's output (single-sampled, no dithering, no fog yet).
            gl::DITHER | gl::MULTISAMPLE => {}
            c if crate::lines::set_cap(&mut r.lines, c, on) => {}
            gl::POLYGON_STIPPLE => r.stipple.enabled = on,
            c if crate::points::set_cap(&mut r.points, c, on) => {
                if on && c == gl::POINT_SMOOTH {
                    self.report(format_args!(
                        "glEnable({}) is accepted but not implemented (no antialiasing)",
                        crate::debug::enum_label(c)
                    ))
                }
            }
            gl::POLYGON_SMOOTH => {
                if on {
                    self.report(format_args!(
                        "glEnable({}) is accepted but not implemented (no antialiasing)",
                        crate::debug::enum_label(cap)
                    ))
                }
            }
            gl::POLYGON_OFFSET_POINT | gl::POLYGON_OFFSET_LINE | gl::POLYGON_OFFSET_FILL => {
                crate::blend::set_cap(&mut r.blend_ext, cap, on);
            }
            gl::TEXTURE_1D | gl::STENCIL_TEST | gl::COLOR_SUM => {
                self.report(format_args!(
                    "{}({}) is accepted but not implemented (no effect)",
                    if on { "glEnable" } else { "glDisable" },
                    crate::debug::enum_label(cap)
                ));
            }
            _ => {
                return self.set_error_why(
                    gl::INVALID_ENUM,
                    format_args!("cap {} is not a capability", crate::debug::enum_label(cap)),
                )
            }
        }
        self.dirty();
    }

    /// The colour part of glClear under a partial colour mask. Vulkan clears write every
    /// channel, so it is drawn instead: a quad over the whole target in the clear colour,
    /// honouring the mask and scissor, with every other fragment operation off.
    pub(crate) fn masked_color_clear(&mut self, c: [f32; 4]) {
        let mut s = self.build_draw_state();
        let (w, h) = self.target_size();
        s.uniforms.mvp = Mat4::IDENTITY.to_cols_array();
        s.units = [None; UNITS];
        s.lighting.enabled = false;
        s.alpha_func = None;
        s.fog = None;
        s.flat = false;
        let r = &mut s.raster;
        (r.depth_test, r.depth_mask, r.blend, r.cull, r.polygon_mode) =
            (false, false, None, None, [PolygonMode::Fill; 2]);
        s.viewport = [0, 0, w as i32, h as i32];
        s.depth_range = [0.0, 1.0];
        let v = |x: f32, y: f32| Vertex { position: [x, y, 0.0, 1.0], color: c, ..Vertex::default() };
        let verts = [v(-1.0, -1.0), v(1.0, -1.0), v(1.0, 1.0), v(-1.0, -1.0), v(1.0, 1.0), v(-1.0, 1.0)];
        self.sync_target();
        let first = self.list.vertices.len() as u32;
        self.list.vertices.extend_from_slice(&verts);
        let state = std::sync::Arc::new(s);
        self.list.cmds.push(Cmd::Draw { prim: Prim::Triangles, first, count: verts.len() as u32, state });
    }

    pub(crate) fn mult(&mut self, m: Mat4) {
        if self.in_begin() {
            return;
        }
        if self.record(|| crate::lists::ListOp::MultMatrix(m)) {
            return;
        }
        self.stack().mult(m);
        self.dirty();
    }
}

impl<B: Backend> Gl for GlContext<B> {
    fn get_error(&mut self) -> GLenum {
        if self.immediate.mode.is_some() {
            // GL: GetError between Begin and End is itself an error and returns 0.
            self.set_error(gl::INVALID_OPERATION);
            return gl::NO_ERROR;
        }
        std::mem::replace(&mut self.error, gl::NO_ERROR)
    }

    fn finish(&mut self) {
        if self.in_begin() || self.lost {
            return;
        }
        let r = self.backend.finish(&mut self.list);
        self.list.reset();
        self.backend_result(r);
    }

    fn flush(&mut self) {
        if self.in_begin() {
            return;
        }
        self.flush_commands();
    }

    fn framebuffer_size(&mut self) -> Option<(u32, u32)> {
        Some(self.target_size())
    }

    fn enable(&mut self, cap: GLenum) {
        self.set_cap(cap, true)
    }

    fn disable(&mut self, cap: GLenum) {
        self.set_cap(cap, false)
    }

    fn is_enabled(&mut self, cap: GLenum) -> bool {
        if self.in_begin() {
            return false;
        }
        crate::query::is_enabled(self, cap).unwrap_or_else(|| {
            self.set_error_why(
                gl::INVALID_ENUM,
                format_args!("cap {} is not a capability", crate::debug::enum_label(cap)),
            );
            false
        })
    }

    fn get_integer_v(&mut self, pname: GLenum) -> Vec<i32> {
        if self.in_begin() {
            return Vec::new();
        }
        match crate::query::get(self, pname) {
            // Normalised values (colours, normals, depths) map [-1, 1] onto the integer
            // range (GL 2.1 §6.1.2), truncating as Mesa's FLOAT_TO_INT does.
            Some(v) if crate::query::is_normalized(pname) => {
                v.iter().map(|&f| (2147483647.0 * f as f64) as i32).collect()
            }
            Some(v) => v.iter().map(|&f| f.round() as i32).collect(),
            None => {
                self.set_error_why(
                    gl::INVALID_ENUM,
                    format_args!("pname {} is not a state ffvk can query", crate::debug::enum_label(pname)),
                );
                Vec::new()
            }
        }
    }

    fn get_float_v(&mut self, pname: GLenum) -> Vec<f32> {
        if self.in_begin() {
            return Vec::new();
        }
        crate::query::get(self, pname).unwrap_or_else(|| {
            self.set_error_why(
                gl::INVALID_ENUM,
                format_args!("pname {} is not a state ffvk can query", crate::debug::enum_label(pname)),
            );
            Vec::new()
        })
    }

    fn push_attrib(&mut self, mask: GLbitfield) {
        if self.record(|| crate::lists::ListOp::PushAttrib(mask)) {
            return;
        }
        if self.in_begin() {
            return;
        }
        crate::attrib::push(self, mask);
    }

    fn pop_attrib(&mut self) {
        if self.record(|| crate::lists::ListOp::PopAttrib) {
            return;
        }
        if self.in_begin() {
            return;
        }
        crate::attrib::pop(self);
    }

    fn clear_color(&mut self, r: f32, g: f32, b: f32, a: f32) {
        crate::raster::clear_color(self, r, g, b, a)
    }

    fn clear_depth(&mut self, d: f64) {
        crate::raster::clear_depth(self, d)
    }

    fn clear(&mut self, mask: GLbitfield) {
        crate::raster::clear(self, mask)
    }

    fn viewport(&mut self, x: i32, y: i32, w: i32, h: i32) {
        crate::raster::viewport(self, x, y, w, h)
    }

    fn depth_range(&mut self, near: f64, far: f64) {
        crate::raster::depth_range(self, near, far)
    }

    fn scissor(&mut self, x: i32, y: i32, w: i32, h: i32) {
        crate::raster::scissor(self, x, y, w, h)
    }

    fn depth_func(&mut self, func: GLenum) {
        crate::raster::depth_func(self, func)
    }

    fn depth_mask(&mut self, flag: bool) {
        crate::raster::depth_mask(self, flag)
    }

    fn color_mask(&mut self, r: bool, g: bool, b: bool, a: bool) {
        crate::raster::color_mask(self, r, g, b, a)
    }

    fn cull_face(&mut self, mode: GLenum) {
        crate::raster::cull_face(self, mode)
    }

    fn front_face(&mut self, mode: GLenum) {
        crate::raster::front_face(self, mode)
    }

    fn shade_model(&mut self, mode: GLenum) {
        crate::raster::shade_model(self, mode)
    }

    fn blend_func(&mut self, sfactor: GLenum, dfactor: GLenum) {
        crate::raster::blend_func(self, sfactor, dfactor)
    }
    fn blend_func_separate(&mut self, src_rgb: GLenum, dst_rgb: GLenum, src_alpha: GLenum, dst_alpha: GLenum) {
        crate::blend::blend_func_separate(self, src_rgb, dst_rgb, src_alpha, dst_alpha)
    }
    fn blend_equation(&mut self, mode: GLenum) {
        crate::blend::blend_equation_separate(self, mode, mode)
    }
    fn blend_equation_separate(&mut self, mode_rgb: GLenum, mode_alpha: GLenum) {
        crate::blend::blend_equation_separate(self, mode_rgb, mode_alpha)
    }
    fn blend_color(&mut self, r: f32, g: f32, b: f32, a: f32) {
        crate::blend::blend_color(self, r, g, b, a)
    }
    fn polygon_offset(&mut self, factor: f32, units: f32) {
        crate::blend::polygon_offset(self, factor, units)
    }

    fn alpha_func(&mut self, func: GLenum, reference: f32) {
        crate::raster::alpha_func(self, func, reference)
    }

    fn point_size(&mut self, size: f32) {
        crate::raster::point_size(self, size)
    }

    fn line_width(&mut self, width: f32) {
        crate::lines::line_width(self, width)
    }

    fn point_parameter_f(&mut self, pname: GLenum, param: f32) {
        crate::points::point_parameter(self, crate::points::PointParam::Float(pname, vec![param]))
    }

    fn point_parameter_fv(&mut self, pname: GLenum, params: &[f32]) {
        crate::points::point_parameter(self, crate::points::PointParam::Float(pname, params.to_vec()))
    }

    fn point_parameter_i(&mut self, pname: GLenum, param: i32) {
        crate::points::point_parameter(self, crate::points::PointParam::Int(pname, vec![param]))
    }

    fn point_parameter_iv(&mut self, pname: GLenum, params: &[i32]) {
        crate::points::point_parameter(self, crate::points::PointParam::Int(pname, params.to_vec()))
    }

    fn polygon_stipple(&mut self, mask: &[u8]) {
        crate::stipple::polygon_stipple(self, mask)
    }

    fn get_polygon_stipple(&mut self, out: &mut [u8]) {
        crate::stipple::get_polygon_stipple(self, out)
    }

    fn line_stipple(&mut self, factor: i32, pattern: u16) {
        crate::lines::line_stipple(self, factor, pattern)
    }

    fn polygon_mode(&mut self, face: GLenum, mode: GLenum) {
        crate::raster::polygon_mode(self, face, mode)
    }

    fn hint(&mut self, target: GLenum, mode: GLenum) {
        crate::raster::hint(self, target, mode)
    }

    fn matrix_mode(&mut self, mode: GLenum) {
        crate::transform::matrix_mode(self, mode)
    }

    fn load_identity(&mut self) {
        crate::transform::load_identity(self)
    }

    fn load_matrix_f(&mut self, m: &[f32; 16]) {
        crate::transform::load_matrix_f(self, m)
    }

    fn load_matrix_d(&mut self, m: &[f64; 16]) {
        crate::transform::load_matrix_d(self, m)
    }

    fn mult_matrix_f(&mut self, m: &[f32; 16]) {
        crate::transform::mult_matrix_f(self, m)
    }

    fn mult_matrix_d(&mut self, m: &[f64; 16]) {
        crate::transform::mult_matrix_d(self, m)
    }

    fn translate_f(&mut self, x: f32, y: f32, z: f32) {
        crate::transform::translate_f(self, x, y, z)
    }

    fn rotate_f(&mut self, angle: f32, x: f32, y: f32, z: f32) {
        crate::transform::rotate_f(self, angle, x, y, z)
    }

    fn scale_f(&mut self, x: f32, y: f32, z: f32) {
        crate::transform::scale_f(self, x, y, z)
    }

    fn frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        crate::transform::frustum(self, l, r, b, t, n, f)
    }

    fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        crate::transform::ortho(self, l, r, b, t, n, f)
    }

    fn push_matrix(&mut self) {
        crate::transform::push_matrix(self)
    }

    fn pop_matrix(&mut self) {
        crate::transform::pop_matrix(self)
    }

    fn glu_perspective(&mut self, fovy: f64, aspect: f64, near: f64, far: f64) {
        crate::transform::glu_perspective(self, fovy, aspect, near, far)
    }

    fn glu_look_at(&mut self, ex: f64, ey: f64, ez: f64, cx: f64, cy: f64, cz: f64, ux: f64, uy: f64, uz: f64) {
        crate::transform::glu_look_at(self, DVec3::new(ex, ey, ez), DVec3::new(cx, cy, cz), DVec3::new(ux, uy, uz))
    }

    fn glu_ortho_2d(&mut self, l: f64, r: f64, b: f64, t: f64) {
        crate::transform::glu_ortho_2d(self, l, r, b, t)
    }

    fn begin(&mut self, mode: GLenum) {
        crate::vertex::begin(self, mode)
    }

    fn end(&mut self) {
        crate::vertex::end(self)
    }

    fn vertex2f(&mut self, x: f32, y: f32) {
        crate::vertex::vertex2f(self, x, y)
    }

    fn vertex3f(&mut self, x: f32, y: f32, z: f32) {
        crate::vertex::vertex3f(self, x, y, z)
    }

    fn vertex4f(&mut self, x: f32, y: f32, z: f32, w: f32) {
        crate::vertex::vertex4f(self, x, y, z, w)
    }

    fn edge_flag(&mut self, flag: bool) {
        crate::edges::edge_flag(self, flag)
    }

    fn normal3f(&mut self, x: f32, y: f32, z: f32) {
        crate::vertex::normal3f(self, x, y, z)
    }

    fn color3f(&mut self, r: f32, g: f32, b: f32) {
        crate::vertex::color3f(self, r, g, b)
    }

    fn color4f(&mut self, r: f32, g: f32, b: f32, a: f32) {
        crate::vertex::color4f(self, r, g, b, a)
    }

    fn color4ub(&mut self, r: u8, g: u8, b: u8, a: u8) {
        crate::vertex::color4ub(self, r, g, b, a)
    }

    fn tex_coord1f(&mut self, s: f32) {
        crate::vertex::tex_coord1f(self, s)
    }

    fn tex_coord2f(&mut self, s: f32, t: f32) {
        crate::vertex::tex_coord2f(self, s, t)
    }

    fn tex_coord3f(&mut self, s: f32, t: f32, r: f32) {
        crate::vertex::tex_coord3f(self, s, t, r)
    }

    fn tex_coord4f(&mut self, s: f32, t: f32, r: f32, q: f32) {
        crate::vertex::tex_coord4f(self, s, t, r, q)
    }

    fn multi_tex_coord4f(&mut self, unit: GLenum, s: f32, t: f32, r: f32, q: f32) {
        crate::vertex::multi_tex_coord4f(self, unit, s, t, r, q)
    }

    fn enable_client_state(&mut self, array: GLenum) {
        crate::vertex::enable_client_state(self, array)
    }

    fn disable_client_state(&mut self, array: GLenum) {
        crate::vertex::disable_client_state(self, array)
    }

    fn vertex_pointer(&mut self, size: i32, stride: i32, data: &[f32]) {
        crate::vertex::vertex_pointer(self, size, stride, data)
    }

    fn normal_pointer(&mut self, stride: i32, data: &[f32]) {
        crate::vertex::normal_pointer(self, stride, data)
    }

    fn color_pointer(&mut self, size: i32, stride: i32, data: &[f32]) {
        crate::vertex::color_pointer(self, size, stride, data)
    }

    fn tex_coord_pointer(&mut self, size: i32, stride: i32, data: &[f32]) {
        crate::vertex::tex_coord_pointer(self, size, stride, data)
    }

    fn client_active_texture(&mut self, unit: GLenum) {
        crate::vertex::client_active_texture(self, unit)
    }

    fn draw_arrays(&mut self, mode: GLenum, first: i32, count: i32) {
        crate::vertex::draw_arrays(self, mode, first, count)
    }

    fn draw_elements_u32(&mut self, mode: GLenum, indices: &[u32]) {
        crate::vertex::draw_elements_u32(self, mode, indices)
    }

    fn draw_elements_u16(&mut self, mode: GLenum, indices: &[u16]) {
        crate::vertex::draw_elements_u16(self, mode, indices)
    }

    fn gen_lists(&mut self, range: i32) -> u32 {
        crate::lists::gen_lists(self, range)
    }

    fn new_list(&mut self, list: u32, mode: GLenum) {
        crate::lists::new_list(self, list, mode)
    }

    fn end_list(&mut self) {
        crate::lists::end_list(self)
    }

    fn call_list(&mut self, list: u32) {
        crate::lists::call_list(self, list)
    }

    fn delete_lists(&mut self, list: u32, range: i32) {
        crate::lists::delete_lists(self, list, range)
    }

    fn is_list(&mut self, list: u32) -> bool {
        crate::lists::is_list(self, list)
    }

    fn light_fv(&mut self, light: GLenum, pname: GLenum, params: &[f32]) {
        if self.record(|| crate::lists::ListOp::Light(light, pname, params.to_vec())) {
            return;
        }
        crate::lighting::light(self, light, pname, params)
    }

    fn light_f(&mut self, light: GLenum, pname: GLenum, param: f32) {
        if self.record(|| crate::lists::ListOp::Light(light, pname, vec![param, 0.0, 0.0, 0.0])) {
            return;
        }
        // As Mesa: glLightf is glLightfv of (param, 0, 0, 0), so a vector pname is accepted.
        crate::lighting::light(self, light, pname, &[param, 0.0, 0.0, 0.0])
    }

    fn light_model_fv(&mut self, pname: GLenum, params: &[f32]) {
        if self.record(|| crate::lists::ListOp::LightModel(pname, params.to_vec())) {
            return;
        }
        crate::lighting::light_model(self, pname, params)
    }

    fn light_model_i(&mut self, pname: GLenum, param: i32) {
        if self.record(|| crate::lists::ListOp::LightModel(pname, vec![param as f32, 0.0, 0.0, 0.0])) {
            return;
        }
        // As Mesa: glLightModeli is glLightModeliv of (param, 0, 0, 0).
        crate::lighting::light_model(self, pname, &[param as f32, 0.0, 0.0, 0.0])
    }

    fn fog_f(&mut self, pname: GLenum, param: f32) {
        crate::fog::fog_scalar(self, pname, param)
    }

    fn fog_i(&mut self, pname: GLenum, param: i32) {
        crate::fog::fog_scalar(self, pname, param as f32)
    }

    fn fog_fv(&mut self, pname: GLenum, params: &[f32]) {
        crate::fog::fog_fv(self, pname, params)
    }

    fn fog_iv(&mut self, pname: GLenum, params: &[i32]) {
        crate::fog::fog_iv(self, pname, params)
    }

    fn material_fv(&mut self, face: GLenum, pname: GLenum, params: &[f32]) {
        if self.record(|| crate::lists::ListOp::Material(face, pname, params.to_vec())) {
            return;
        }
        crate::lighting::material(self, face, pname, params)
    }

    fn material_f(&mut self, face: GLenum, pname: GLenum, param: f32) {
        if self.record(|| crate::lists::ListOp::Material(face, pname, vec![param, 0.0, 0.0, 0.0])) {
            return;
        }
        // As Mesa: glMaterialf is glMaterialfv of (param, 0, 0, 0).
        crate::lighting::material(self, face, pname, &[param, 0.0, 0.0, 0.0])
    }

    fn color_material(&mut self, face: GLenum, mode: GLenum) {
        if self.record(|| crate::lists::ListOp::ColorMaterial(face, mode)) {
            return;
        }
        crate::lighting::color_material(self, face, mode)
    }

    fn gen_textures(&mut self, n: i32) -> Vec<u32> {
        crate::texcalls::gen_textures(self, n)
    }

    fn delete_textures(&mut self, names: &[u32]) {
        crate::texcalls::delete_textures(self, names)
    }

    fn bind_texture(&mut self, target: GLenum, name: u32) {
        if self.record(|| crate::lists::ListOp::BindTexture(target, name)) {
            return;
        }
        crate::texcalls::bind_texture(self, target, name)
    }

    fn is_texture(&mut self, name: u32) -> bool {
        crate::texcalls::is_texture(self, name)
    }

    fn active_texture(&mut self, unit: GLenum) {
        crate::texcalls::active_texture(self, unit)
    }

    fn pixel_store_i(&mut self, pname: GLenum, param: i32) {
        crate::texcalls::pixel_store(self, pname, param)
    }

    fn tex_image_2d(
        &mut self,
        target: GLenum,
        level: i32,
        internal_format: i32,
        width: i32,
        height: i32,
        border: i32,
        format: GLenum,
        ty: GLenum,
        pixels: Option<&[u8]>,
    ) {
        crate::texcalls::tex_image_2d(self, target, level, internal_format, (width, height), border, format, ty, pixels)
    }

    fn tex_sub_image_2d(
        &mut self,
        target: GLenum,
        level: i32,
        xoffset: i32,
        yoffset: i32,
        width: i32,
        height: i32,
        format: GLenum,
        ty: GLenum,
        pixels: &[u8],
    ) {
        crate::texcalls::tex_sub_image_2d(self, target, level, (xoffset, yoffset), (width, height), format, ty, pixels)
    }

    fn copy_tex_image_2d(
        &mut self,
        target: GLenum,
        level: i32,
        internal_format: GLenum,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
        border: i32,
    ) {
        crate::texcopy::copy_tex_image_2d(self, target, level, internal_format, [x, y, width, height], border)
    }

    fn copy_tex_sub_image_2d(
        &mut self,
        target: GLenum,
        level: i32,
        xoffset: i32,
        yoffset: i32,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
    ) {
        crate::texcopy::copy_tex_sub_image_2d(self, target, level, (xoffset, yoffset), [x, y, width, height])
    }

    fn tex_parameter_i(&mut self, target: GLenum, pname: GLenum, param: i32) {
        if pname == gl::TEXTURE_BORDER_COLOR {
            // Mesa: "glTexParameteri(non-scalar pname)".
            if !self.in_begin() {
                self.set_error(gl::INVALID_ENUM);
            }
            return;
        }
        crate::texparams::tex_parameter(self, target, pname, &[param as f32], Some(param))
    }

    fn tex_parameter_f(&mut self, target: GLenum, pname: GLenum, param: f32) {
        if pname == gl::TEXTURE_BORDER_COLOR {
            if !self.in_begin() {
                self.set_error(gl::INVALID_ENUM);
            }
            return;
        }
        crate::texparams::tex_parameter(self, target, pname, &[param], None)
    }

    fn tex_parameter_fv(&mut self, target: GLenum, pname: GLenum, params: &[f32]) {
        crate::texparams::tex_parameter(self, target, pname, params, None)
    }

    fn tex_env_i(&mut self, target: GLenum, pname: GLenum, param: i32) {
        crate::texparams::tex_env(self, target, pname, &[param as f32, 0.0, 0.0, 0.0], Some(param))
    }

    fn tex_env_f(&mut self, target: GLenum, pname: GLenum, param: f32) {
        crate::texparams::tex_env(self, target, pname, &[param, 0.0, 0.0, 0.0], None)
    }

    fn tex_env_fv(&mut self, target: GLenum, pname: GLenum, params: &[f32]) {
        crate::texparams::tex_env(self, target, pname, params, None)
    }

    fn tex_gen_i(&mut self, coord: GLenum, pname: GLenum, param: i32) {
        crate::texparams::tex_gen(self, coord, pname, &[param as f32, 0.0, 0.0, 0.0], Some(param))
    }

    fn tex_gen_fv(&mut self, coord: GLenum, pname: GLenum, params: &[f32]) {
        crate::texparams::tex_gen(self, coord, pname, params, None)
    }

    fn generate_mipmap(&mut self, target: GLenum) {
        crate::texcalls::generate_mipmap(self, target)
    }

    fn glu_build_2d_mipmaps(
        &mut self,
        target: GLenum,
        internal_format: i32,
        width: i32,
        height: i32,
        format: GLenum,
        ty: GLenum,
        data: &[u8],
    ) -> i32 {
        crate::glu::build_2d_mipmaps(self, target, internal_format, width, height, format, ty, data)
    }

    fn read_pixels(&mut self, x: i32, y: i32, w: i32, h: i32, format: GLenum, ty: GLenum) -> Vec<u8> {
        crate::texcopy::read_pixels(self, [x, y, w, h], format, ty)
    }

    fn raster_pos3f(&mut self, x: f32, y: f32, z: f32) {
        if self.record(|| crate::lists::ListOp::RasterPos([x, y, z])) {
            return;
        }
        crate::drawpix::raster_pos(self, Vec4::new(x, y, z, 1.0))
    }

    fn window_pos2i(&mut self, x: i32, y: i32) {
        if self.record(|| crate::lists::ListOp::WindowPos(x, y)) {
            return;
        }
        crate::drawpix::window_pos(self, x as f32, y as f32)
    }

    fn draw_pixels(&mut self, w: i32, h: i32, format: GLenum, ty: GLenum, pixels: &[u8]) {
        crate::drawpix::draw_pixels(self, w, h, format, ty, pixels)
    }

    fn gen_framebuffers(&mut self, n: i32) -> Vec<u32> {
        crate::fbo::gen(self, n, false)
    }

    fn delete_framebuffers(&mut self, names: &[u32]) {
        crate::fbo::delete_framebuffers(self, names)
    }

    fn bind_framebuffer(&mut self, target: GLenum, fb: u32) {
        crate::fbo::bind_framebuffer(self, target, fb)
    }

    fn framebuffer_texture_2d(
        &mut self,
        target: GLenum,
        attachment: GLenum,
        textarget: GLenum,
        texture: u32,
        level: i32,
    ) {
        crate::fbo::framebuffer_texture_2d(self, target, attachment, textarget, texture, level)
    }

    fn draw_elements_typed(&mut self, mode: GLenum, count: i32, ty: GLenum, indices: &[u8]) {
        crate::vertex::draw_elements_typed(self, mode, count, ty, indices)
    }

    fn get_tex_level_parameter_i(&mut self, target: GLenum, level: i32, pname: GLenum) -> i32 {
        crate::proxy::get_tex_level_parameter(self, target, level, pname)
    }

    fn check_framebuffer_status(&mut self, target: GLenum) -> GLenum {
        if self.in_begin() {
            return 0;
        }
        if !matches!(target, gl::FRAMEBUFFER | gl::DRAW_FRAMEBUFFER | gl::READ_FRAMEBUFFER) {
            self.set_error(gl::INVALID_ENUM);
            return 0;
        }
        self.fbo_status()
    }

    fn is_framebuffer(&mut self, fb: u32) -> bool {
        matches!(self.fbo.fbos.get(&fb), Some(Some(_)))
    }

    fn gen_renderbuffers(&mut self, n: i32) -> Vec<u32> {
        crate::fbo::gen(self, n, true)
    }

    fn delete_renderbuffers(&mut self, names: &[u32]) {
        crate::fbo::delete_renderbuffers(self, names)
    }

    fn bind_renderbuffer(&mut self, target: GLenum, rb: u32) {
        crate::fbo::bind_renderbuffer(self, target, rb)
    }

    fn renderbuffer_storage(&mut self, target: GLenum, internal: GLenum, w: i32, h: i32) {
        crate::fbo::renderbuffer_storage(self, target, internal, w, h)
    }

    fn framebuffer_renderbuffer(&mut self, target: GLenum, attachment: GLenum, rbtarget: GLenum, rb: u32) {
        crate::fbo::framebuffer_renderbuffer(self, target, attachment, rbtarget, rb)
    }

    fn is_renderbuffer(&mut self, rb: u32) -> bool {
        matches!(self.fbo.rbs.get(&rb), Some(Some(_)))
    }
}
