//! The GL-named facade: [`crate::Gl`] for [`GlContext`], validating every call exactly as
//! Mesa (the reference) does and recording GL errors; failing calls change nothing.

use glam::{DMat4, DVec3, Mat4, Vec3, Vec4};

use crate::assemble;
use crate::cmd::{Cmd, Prim, Vertex};
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::enums::{BlendFactor, CompareFunc, Face, FrontFace, MatrixMode, PolygonMode, ShadeModel};
use crate::matrix::{self, StackError};
use crate::state::{DEFAULT_CUBE, UNITS};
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
            // Mesa (compatibility profile) takes the client arrays as glEnable caps too.
            gl::VERTEX_ARRAY | gl::NORMAL_ARRAY | gl::COLOR_ARRAY | gl::TEXTURE_COORD_ARRAY => {
                return crate::vertex::client_state(self, cap, on)
            }
            // Accepted, no effect on ffvk's output (single-sampled, no dithering, no fog yet).
            gl::DITHER | gl::POINT_SMOOTH | gl::LINE_SMOOTH | gl::POLYGON_SMOOTH | gl::MULTISAMPLE => {}
            gl::TEXTURE_1D | gl::FOG | gl::STENCIL_TEST | gl::POLYGON_OFFSET_FILL | gl::COLOR_SUM => {
                log::warn!("ffvk: glEnable/glDisable(0x{cap:04X}) is accepted but not implemented");
            }
            _ => return self.set_error(gl::INVALID_ENUM),
        }
        self.dirty();
    }

    /// The colour part of glClear under a partial colour mask. Vulkan clears write every
    /// channel, so it is drawn instead: a quad over the whole target in the clear colour,
    /// honouring the mask and scissor, with every other fragment operation off.
    fn masked_color_clear(&mut self, c: [f32; 4]) {
        let mut s = self.build_draw_state();
        let (w, h) = self.target_size();
        s.uniforms.mvp = Mat4::IDENTITY.to_cols_array();
        s.units = [None; UNITS];
        s.lighting.enabled = false;
        s.alpha_func = None;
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

    fn mult(&mut self, m: Mat4) {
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
            self.set_error(gl::INVALID_ENUM);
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
                self.set_error(gl::INVALID_ENUM);
                Vec::new()
            }
        }
    }

    fn get_float_v(&mut self, pname: GLenum) -> Vec<f32> {
        if self.in_begin() {
            return Vec::new();
        }
        crate::query::get(self, pname).unwrap_or_else(|| {
            self.set_error(gl::INVALID_ENUM);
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
        if self.record(|| crate::lists::ListOp::ClearColor([r, g, b, a])) {
            return;
        }
        if self.in_begin() {
            return;
        }
        self.raster.clear_color = [r, g, b, a].map(clamp01);
    }

    fn clear_depth(&mut self, d: f64) {
        if self.record(|| crate::lists::ListOp::ClearDepth(d)) {
            return;
        }
        if self.in_begin() {
            return;
        }
        self.raster.clear_depth = clamp01_f64(d);
    }

    fn clear(&mut self, mask: GLbitfield) {
        if self.record(|| crate::lists::ListOp::Clear(mask)) {
            return;
        }
        if self.in_begin() {
            return;
        }
        let known = gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT | gl::ACCUM_BUFFER_BIT;
        if mask & !known != 0 {
            return self.set_error(gl::INVALID_VALUE);
        }
        // Checked before any part of the clear is recorded (the masked colour part too).
        if !self.framebuffer_complete() {
            return;
        }
        let r = &self.raster;
        let mut color =
            (mask & gl::COLOR_BUFFER_BIT != 0 && r.fixed.color_mask.iter().any(|&m| m)).then_some(r.clear_color);
        let depth = (mask & gl::DEPTH_BUFFER_BIT != 0 && r.fixed.depth_mask).then_some(r.clear_depth);
        if let Some(c) = color.filter(|_| !r.fixed.color_mask.iter().all(|&m| m)) {
            self.masked_color_clear(c);
            color = None;
        }
        if color.is_none() && depth.is_none() {
            return;
        }
        self.sync_target();
        let r = &self.raster;
        let cmd = crate::cmd::Cmd::Clear {
            color,
            depth,
            scissor: r.scissor_test.then_some(r.scissor),
            color_mask: r.fixed.color_mask,
        };
        self.list.cmds.push(cmd);
    }

    fn viewport(&mut self, x: i32, y: i32, w: i32, h: i32) {
        if self.record(|| crate::lists::ListOp::Viewport([x, y, w, h])) {
            return;
        }
        if self.in_begin() {
            return;
        }
        if w < 0 || h < 0 {
            return self.set_error(gl::INVALID_VALUE);
        }
        let [lo, hi] = VIEWPORT_BOUNDS;
        self.transform.viewport = [x.clamp(lo, hi), y.clamp(lo, hi), w.min(MAX_VIEWPORT), h.min(MAX_VIEWPORT)];
        self.dirty();
    }

    fn depth_range(&mut self, near: f64, far: f64) {
        if self.record(|| crate::lists::ListOp::DepthRange(near, far)) {
            return;
        }
        if self.in_begin() {
            return;
        }
        self.transform.depth_range = [clamp01_f64(near), clamp01_f64(far)];
        self.dirty();
    }

    fn scissor(&mut self, x: i32, y: i32, w: i32, h: i32) {
        if self.record(|| crate::lists::ListOp::Scissor([x, y, w, h])) {
            return;
        }
        if self.in_begin() {
            return;
        }
        if w < 0 || h < 0 {
            return self.set_error(gl::INVALID_VALUE);
        }
        self.raster.scissor = [x, y, w, h];
        self.dirty();
    }

    fn depth_func(&mut self, func: GLenum) {
        if self.record(|| crate::lists::ListOp::DepthFunc(func)) {
            return;
        }
        if self.in_begin() {
            return;
        }
        let Ok(func) = CompareFunc::try_from(func) else { return self.set_error(gl::INVALID_ENUM) };
        if self.raster.fixed.depth_func != func {
            self.raster.fixed.depth_func = func;
            self.dirty();
        }
    }

    fn depth_mask(&mut self, flag: bool) {
        if self.record(|| crate::lists::ListOp::DepthMask(flag)) {
            return;
        }
        if self.in_begin() {
            return;
        }
        if self.raster.fixed.depth_mask != flag {
            self.raster.fixed.depth_mask = flag;
            self.dirty();
        }
    }

    fn color_mask(&mut self, r: bool, g: bool, b: bool, a: bool) {
        if self.record(|| crate::lists::ListOp::ColorMask([r, g, b, a])) {
            return;
        }
        if self.in_begin() {
            return;
        }
        self.raster.fixed.color_mask = [r, g, b, a];
        self.dirty();
    }

    fn cull_face(&mut self, mode: GLenum) {
        if self.record(|| crate::lists::ListOp::CullFace(mode)) {
            return;
        }
        if self.in_begin() {
            return;
        }
        let Ok(mode) = Face::try_from(mode) else { return self.set_error(gl::INVALID_ENUM) };
        self.raster.cull_face = mode;
        self.dirty();
    }

    fn front_face(&mut self, mode: GLenum) {
        if self.record(|| crate::lists::ListOp::FrontFace(mode)) {
            return;
        }
        if self.in_begin() {
            return;
        }
        let Ok(mode) = FrontFace::try_from(mode) else { return self.set_error(gl::INVALID_ENUM) };
        self.raster.fixed.front_face = mode;
        self.dirty();
    }

    fn shade_model(&mut self, mode: GLenum) {
        if self.record(|| crate::lists::ListOp::ShadeModel(mode)) {
            return;
        }
        if self.in_begin() {
            return;
        }
        let Ok(mode) = ShadeModel::try_from(mode) else { return self.set_error(gl::INVALID_ENUM) };
        if self.raster.shade_model != mode {
            self.raster.shade_model = mode;
            self.dirty();
        }
    }

    fn blend_func(&mut self, sfactor: GLenum, dfactor: GLenum) {
        if self.record(|| crate::lists::ListOp::BlendFunc(sfactor, dfactor)) {
            return;
        }
        if self.in_begin() {
            return;
        }
        let (Ok(s), Ok(d)) = (BlendFactor::try_from(sfactor), BlendFactor::try_from(dfactor)) else {
            return self.set_error(gl::INVALID_ENUM);
        };
        self.raster.blend_func = (s, d);
        self.dirty();
    }

    fn alpha_func(&mut self, func: GLenum, reference: f32) {
        if self.record(|| crate::lists::ListOp::AlphaFunc(func, reference)) {
            return;
        }
        if self.in_begin() {
            return;
        }
        let Ok(func) = CompareFunc::try_from(func) else { return self.set_error(gl::INVALID_ENUM) };
        self.raster.alpha_func = func;
        self.raster.alpha_ref = clamp01(reference);
        self.dirty();
    }

    fn point_size(&mut self, size: f32) {
        if self.record(|| crate::lists::ListOp::PointSize(size)) {
            return;
        }
        if self.in_begin() {
            return;
        }
        if size <= 0.0 {
            return self.set_error(gl::INVALID_VALUE);
        }
        self.raster.point_size = size;
        self.dirty();
    }

    fn line_width(&mut self, width: f32) {
        if self.record(|| crate::lists::ListOp::LineWidth(width)) {
            return;
        }
        if self.in_begin() {
            return;
        }
        if width <= 0.0 {
            return self.set_error(gl::INVALID_VALUE);
        }
        self.raster.line_width = width;
    }

    fn polygon_mode(&mut self, face: GLenum, mode: GLenum) {
        if self.record(|| crate::lists::ListOp::PolygonMode(face, mode)) {
            return;
        }
        if self.in_begin() {
            return;
        }
        let (Ok(face), Ok(mode)) = (Face::try_from(face), PolygonMode::try_from(mode)) else {
            return self.set_error(gl::INVALID_ENUM);
        };
        let pm = &mut self.raster.fixed.polygon_mode;
        if face != Face::Back {
            pm[0] = mode;
        }
        if face != Face::Front {
            pm[1] = mode;
        }
        self.dirty();
    }

    fn hint(&mut self, target: GLenum, mode: GLenum) {
        if self.in_begin() {
            return;
        }
        let targets = [
            gl::PERSPECTIVE_CORRECTION_HINT,
            gl::POINT_SMOOTH_HINT,
            gl::LINE_SMOOTH_HINT,
            gl::POLYGON_SMOOTH_HINT,
            gl::FOG_HINT,
            gl::GENERATE_MIPMAP_HINT,
        ];
        if !targets.contains(&target) || !matches!(mode, gl::FASTEST | gl::NICEST | gl::DONT_CARE) {
            self.set_error(gl::INVALID_ENUM);
        }
    }

    fn matrix_mode(&mut self, mode: GLenum) {
        if self.record(|| crate::lists::ListOp::MatrixMode(mode)) {
            return;
        }
        if self.in_begin() {
            return;
        }
        let Ok(mode) = MatrixMode::try_from(mode) else { return self.set_error(gl::INVALID_ENUM) };
        self.transform.mode = mode;
    }

    fn load_identity(&mut self) {
        if self.record(|| crate::lists::ListOp::LoadMatrix(Mat4::IDENTITY)) {
            return;
        }
        if self.in_begin() {
            return;
        }
        self.stack().set(Mat4::IDENTITY);
        self.dirty();
    }

    fn load_matrix_f(&mut self, m: &[f32; 16]) {
        if self.record(|| crate::lists::ListOp::LoadMatrix(Mat4::from_cols_array(m))) {
            return;
        }
        if self.in_begin() {
            return;
        }
        self.stack().set(Mat4::from_cols_array(m));
        self.dirty();
    }

    fn load_matrix_d(&mut self, m: &[f64; 16]) {
        if self.record(|| crate::lists::ListOp::LoadMatrix(DMat4::from_cols_array(m).as_mat4())) {
            return;
        }
        if self.in_begin() {
            return;
        }
        self.stack().set(DMat4::from_cols_array(m).as_mat4());
        self.dirty();
    }

    fn mult_matrix_f(&mut self, m: &[f32; 16]) {
        self.mult(Mat4::from_cols_array(m))
    }

    fn mult_matrix_d(&mut self, m: &[f64; 16]) {
        self.mult(DMat4::from_cols_array(m).as_mat4())
    }

    fn translate_f(&mut self, x: f32, y: f32, z: f32) {
        self.mult(Mat4::from_translation(Vec3::new(x, y, z)))
    }

    fn rotate_f(&mut self, angle: f32, x: f32, y: f32, z: f32) {
        if angle == 0.0 {
            return if self.in_begin() {};
        }
        self.mult(matrix::rotate(angle, x, y, z))
    }

    fn scale_f(&mut self, x: f32, y: f32, z: f32) {
        self.mult(Mat4::from_scale(Vec3::new(x, y, z)))
    }

    fn frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        if self.in_begin() {
            return;
        }
        match matrix::frustum(l, r, b, t, n, f) {
            Some(m) => self.mult(m),
            None => self.set_error(gl::INVALID_VALUE),
        }
    }

    fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        if self.in_begin() {
            return;
        }
        match matrix::ortho(l, r, b, t, n, f) {
            Some(m) => self.mult(m),
            None => self.set_error(gl::INVALID_VALUE),
        }
    }

    fn push_matrix(&mut self) {
        if self.record(|| crate::lists::ListOp::PushMatrix) {
            return;
        }
        if self.in_begin() {
            return;
        }
        if let Err(StackError::Overflow) = self.stack().push() {
            self.set_error(gl::STACK_OVERFLOW);
        }
    }

    fn pop_matrix(&mut self) {
        if self.record(|| crate::lists::ListOp::PopMatrix) {
            return;
        }
        if self.in_begin() {
            return;
        }
        match self.stack().pop() {
            Err(_) => self.set_error(gl::STACK_UNDERFLOW),
            Ok(()) => self.dirty(),
        }
    }

    fn glu_perspective(&mut self, fovy: f64, aspect: f64, near: f64, far: f64) {
        if let Some(m) = matrix::glu_perspective(fovy, aspect, near, far) {
            self.mult(m);
        }
    }

    fn glu_look_at(&mut self, ex: f64, ey: f64, ez: f64, cx: f64, cy: f64, cz: f64, ux: f64, uy: f64, uz: f64) {
        self.mult(matrix::glu_look_at(DVec3::new(ex, ey, ez), DVec3::new(cx, cy, cz), DVec3::new(ux, uy, uz)))
    }

    fn glu_ortho_2d(&mut self, l: f64, r: f64, b: f64, t: f64) {
        self.ortho(l, r, b, t, -1.0, 1.0)
    }

    fn begin(&mut self, mode: GLenum) {
        if self.in_begin() {
            return;
        }
        if let Err(e) = assemble::check_mode(mode) {
            return self.set_error(e);
        }
        self.immediate.mode = Some(mode);
        self.immediate.vertices.clear();
    }

    fn end(&mut self) {
        let Some(mode) = self.immediate.mode.take() else {
            return self.set_error(gl::INVALID_OPERATION);
        };
        let verts = std::mem::take(&mut self.immediate.vertices);
        crate::vertex::draw_vertices(self, mode, &verts);
        self.immediate.vertices = verts;
    }

    fn vertex2f(&mut self, x: f32, y: f32) {
        self.vertex4f(x, y, 0.0, 1.0)
    }

    fn vertex3f(&mut self, x: f32, y: f32, z: f32) {
        self.vertex4f(x, y, z, 1.0)
    }

    fn vertex4f(&mut self, x: f32, y: f32, z: f32, w: f32) {
        // Outside Begin/End a vertex is ignored (GL leaves it undefined; Mesa drops it).
        if self.immediate.mode.is_some() {
            let v = self.vertex_at(Vec4::new(x, y, z, w));
            self.immediate.vertices.push(v);
        }
    }

    fn normal3f(&mut self, x: f32, y: f32, z: f32) {
        self.record(|| crate::lists::ListOp::Normal([x, y, z]));
        self.current.normal = [x, y, z];
    }

    fn color3f(&mut self, r: f32, g: f32, b: f32) {
        self.color4f(r, g, b, 1.0)
    }

    fn color4f(&mut self, r: f32, g: f32, b: f32, a: f32) {
        self.record(|| crate::lists::ListOp::Color([r, g, b, a]));
        self.current.color = [r, g, b, a];
    }

    fn color4ub(&mut self, r: u8, g: u8, b: u8, a: u8) {
        self.record(|| crate::lists::ListOp::Color([r, g, b, a].map(|c| c as f32 / 255.0)));
        self.current.color = [r, g, b, a].map(|c| c as f32 / 255.0);
    }

    fn tex_coord1f(&mut self, s: f32) {
        self.record(|| crate::lists::ListOp::TexCoord(0, [s, 0.0, 0.0, 1.0]));
        self.current.tex[0] = [s, 0.0, 0.0, 1.0];
    }

    fn tex_coord2f(&mut self, s: f32, t: f32) {
        self.record(|| crate::lists::ListOp::TexCoord(0, [s, t, 0.0, 1.0]));
        self.current.tex[0] = [s, t, 0.0, 1.0];
    }

    fn tex_coord3f(&mut self, s: f32, t: f32, r: f32) {
        self.record(|| crate::lists::ListOp::TexCoord(0, [s, t, r, 1.0]));
        self.current.tex[0] = [s, t, r, 1.0];
    }

    fn tex_coord4f(&mut self, s: f32, t: f32, r: f32, q: f32) {
        self.record(|| crate::lists::ListOp::TexCoord(0, [s, t, r, q]));
        self.current.tex[0] = [s, t, r, q];
    }

    fn multi_tex_coord4f(&mut self, unit: GLenum, s: f32, t: f32, r: f32, q: f32) {
        // Mesa takes the unit as `target & 7` and never raises an error here; units ffvk
        // lacks (4..8) are ignored.
        let i = (unit & 7) as usize;
        if i >= UNITS {
            return;
        }
        self.record(|| crate::lists::ListOp::TexCoord(i, [s, t, r, q]));
        self.current.tex[i] = [s, t, r, q];
    }

    fn enable_client_state(&mut self, array: GLenum) {
        crate::vertex::client_state(self, array, true)
    }

    fn disable_client_state(&mut self, array: GLenum) {
        crate::vertex::client_state(self, array, false)
    }

    fn vertex_pointer(&mut self, size: i32, stride: i32, data: &[f32]) {
        if self.in_begin() {
            return;
        }
        if !(2..=4).contains(&size) || stride < 0 {
            return self.set_error(gl::INVALID_VALUE);
        }
        crate::vertex::set_array(&mut self.client.vertex, size, stride, data);
    }

    fn normal_pointer(&mut self, stride: i32, data: &[f32]) {
        if self.in_begin() {
            return;
        }
        if stride < 0 {
            return self.set_error(gl::INVALID_VALUE);
        }
        crate::vertex::set_array(&mut self.client.normal, 3, stride, data);
    }

    fn color_pointer(&mut self, size: i32, stride: i32, data: &[f32]) {
        if self.in_begin() {
            return;
        }
        if !(3..=4).contains(&size) || stride < 0 {
            return self.set_error(gl::INVALID_VALUE);
        }
        crate::vertex::set_array(&mut self.client.color, size, stride, data);
    }

    fn tex_coord_pointer(&mut self, size: i32, stride: i32, data: &[f32]) {
        if self.in_begin() {
            return;
        }
        if !(1..=4).contains(&size) || stride < 0 {
            return self.set_error(gl::INVALID_VALUE);
        }
        let unit = self.client.active;
        crate::vertex::set_array(&mut self.client.tex[unit], size, stride, data);
    }

    fn client_active_texture(&mut self, unit: GLenum) {
        if self.in_begin() {
            return;
        }
        let i = unit.wrapping_sub(gl::TEXTURE0) as usize;
        if i >= UNITS {
            return self.set_error(gl::INVALID_ENUM);
        }
        self.client.active = i;
    }

    fn draw_arrays(&mut self, mode: GLenum, first: i32, count: i32) {
        if self.in_begin() {
            return;
        }
        if first < 0 || count < 0 {
            return self.set_error(gl::INVALID_VALUE);
        }
        if let Err(e) = assemble::check_mode(mode) {
            return self.set_error(e);
        }
        // Mesa checks the framebuffer for every valid draw, empty ones included.
        if !self.draw_framebuffer_ok() {
            return;
        }
        crate::vertex::draw_indexed(self, mode, first as u32..(first as u32).saturating_add(count as u32));
    }

    fn draw_elements_u32(&mut self, mode: GLenum, indices: &[u32]) {
        if self.in_begin() {
            return;
        }
        if let Err(e) = assemble::check_mode(mode) {
            return self.set_error(e);
        }
        if !self.draw_framebuffer_ok() {
            return;
        }
        crate::vertex::draw_indexed(self, mode, indices.iter().copied());
    }

    fn draw_elements_u16(&mut self, mode: GLenum, indices: &[u16]) {
        if self.in_begin() {
            return;
        }
        if let Err(e) = assemble::check_mode(mode) {
            return self.set_error(e);
        }
        if !self.draw_framebuffer_ok() {
            return;
        }
        crate::vertex::draw_indexed(self, mode, indices.iter().map(|&i| i as u32));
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
        if self.in_begin() {
            return false;
        }
        name != 0 && name != DEFAULT_CUBE && self.textures.objects.get(&name).is_some_and(|t| t.target.is_some())
    }

    fn active_texture(&mut self, unit: GLenum) {
        if self.record(|| crate::lists::ListOp::ActiveTexture(unit)) {
            return;
        }
        if self.in_begin() {
            return;
        }
        let i = unit.wrapping_sub(gl::TEXTURE0) as usize;
        if i >= UNITS {
            return self.set_error(gl::INVALID_ENUM);
        }
        self.textures.active = i;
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
