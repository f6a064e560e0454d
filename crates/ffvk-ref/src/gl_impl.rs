//! `impl ffvk_gl::Gl for RefGl`: each call goes straight to the real GL function.
//!
//! Calls with only scalar arguments go through [`call!`]; those that hand GL pointers
//! are delegated to the area modules (`draw`, `pixels`, `state`), which size or own the
//! memory GL touches.

use crate::client_arrays::ArrayKind;
use crate::RefGl;
use ffvk_gl::consts as c;
use ffvk_gl::{GLbitfield, GLenum, Gl};

/// Calls a GL entry point whose arguments are all plain values (no pointers).
macro_rules! call {
    ($self:ident.$f:ident($($arg:expr),* $(,)?)) => {{
        let g = $self.current();
        // SAFETY: the context is current (`current` ensures it) and the entry point was
        // loaded at creation; no argument is a pointer, and GL validates values itself,
        // recording errors such as INVALID_ENUM rather than misbehaving.
        unsafe { g.$f($($arg),*) }
    }};
}

/// How many values glGetLight/Material/TexGen return for `pname`.
fn get_count(pname: GLenum) -> usize {
    match pname {
        c::AMBIENT | c::DIFFUSE | c::SPECULAR | c::EMISSION | c::POSITION | c::OBJECT_PLANE | c::EYE_PLANE => 4,
        c::SPOT_DIRECTION | c::COLOR_INDEXES => 3,
        _ => 1,
    }
}

/// A GL getter's first `n` values: `fill` writes into 16 slots preset to NaN; none written
/// (GL recorded an error) gives an empty result.
fn query_floats(n: usize, fill: impl FnOnce(*mut f32)) -> Vec<f32> {
    let mut v = vec![f32::NAN; 16];
    fill(v.as_mut_ptr());
    if v[0].is_nan() {
        return Vec::new();
    }
    v.truncate(n);
    v
}

/// [`query_floats`] for integer getters (slots preset to `i32::MIN`).
fn query_ints(n: usize, fill: impl FnOnce(*mut i32)) -> Vec<i32> {
    let mut v = vec![i32::MIN; 16];
    fill(v.as_mut_ptr());
    if v[0] == i32::MIN {
        return Vec::new();
    }
    v.truncate(n);
    v
}

/// `params` copied into a fixed buffer, zero-filled, so GL may read the up to 4 values a
/// `gl*fv`/`gl*iv` pname takes even when the caller passed fewer.
fn padded<T: Copy + Default>(params: &[T]) -> [T; 16] {
    let mut out = [T::default(); 16];
    let n = params.len().min(out.len());
    out[..n].copy_from_slice(&params[..n]);
    out
}

/// Whether `glGen*(n)` must not be passed on to Mesa (n = 0): once name 2^32 - 1 is in use, Mesa looks for a block
/// of zero free names by walking the whole 32-bit name space (77 s measured for
/// glGenRenderbuffers(0) after glBindRenderbuffer(2^32 - 1)). GL defines n = 0 as
/// generating nothing and recording no error, which is what returning at once does.
fn gen_nothing(n: i32) -> bool {
    n == 0
}

/// GL booleans.
fn b(v: bool) -> u8 {
    u8::from(v)
}

impl Gl for RefGl {
    fn get_error(&mut self) -> GLenum {
        call!(self.GetError())
    }
    fn finish(&mut self) {
        call!(self.Finish())
    }
    fn flush(&mut self) {
        call!(self.Flush())
    }

    fn enable(&mut self, cap: GLenum) {
        call!(self.Enable(cap))
    }
    fn disable(&mut self, cap: GLenum) {
        call!(self.Disable(cap))
    }
    fn is_enabled(&mut self, cap: GLenum) -> bool {
        call!(self.IsEnabled(cap)) != 0
    }
    fn get_integer_v(&mut self, pname: GLenum) -> Vec<i32> {
        self.get_integer_v_impl(pname)
    }
    fn get_float_v(&mut self, pname: GLenum) -> Vec<f32> {
        self.get_float_v_impl(pname)
    }
    fn push_attrib(&mut self, mask: GLbitfield) {
        call!(self.PushAttrib(mask))
    }
    fn pop_attrib(&mut self) {
        call!(self.PopAttrib())
    }

    fn clear_color(&mut self, r: f32, g: f32, bl: f32, a: f32) {
        call!(self.ClearColor(r, g, bl, a))
    }
    fn clear_depth(&mut self, d: f64) {
        call!(self.ClearDepth(d))
    }
    fn clear(&mut self, mask: GLbitfield) {
        call!(self.Clear(mask))
    }
    fn viewport(&mut self, x: i32, y: i32, w: i32, h: i32) {
        call!(self.Viewport(x, y, w, h))
    }
    fn depth_range(&mut self, near: f64, far: f64) {
        call!(self.DepthRange(near, far))
    }
    fn scissor(&mut self, x: i32, y: i32, w: i32, h: i32) {
        call!(self.Scissor(x, y, w, h))
    }
    fn depth_func(&mut self, func: GLenum) {
        call!(self.DepthFunc(func))
    }
    fn depth_mask(&mut self, flag: bool) {
        call!(self.DepthMask(b(flag)))
    }
    fn color_mask(&mut self, r: bool, g: bool, bl: bool, a: bool) {
        call!(self.ColorMask(b(r), b(g), b(bl), b(a)))
    }
    fn cull_face(&mut self, mode: GLenum) {
        call!(self.CullFace(mode))
    }
    fn front_face(&mut self, mode: GLenum) {
        call!(self.FrontFace(mode))
    }
    fn shade_model(&mut self, mode: GLenum) {
        call!(self.ShadeModel(mode))
    }
    fn provoking_vertex(&mut self, mode: GLenum) {
        call!(self.ProvokingVertex(mode))
    }
    fn blend_func(&mut self, sfactor: GLenum, dfactor: GLenum) {
        call!(self.BlendFunc(sfactor, dfactor))
    }
    fn blend_func_separate(&mut self, src_rgb: GLenum, dst_rgb: GLenum, src_alpha: GLenum, dst_alpha: GLenum) {
        call!(self.BlendFuncSeparate(src_rgb, dst_rgb, src_alpha, dst_alpha))
    }
    fn blend_equation(&mut self, mode: GLenum) {
        call!(self.BlendEquation(mode))
    }
    fn blend_equation_separate(&mut self, mode_rgb: GLenum, mode_alpha: GLenum) {
        call!(self.BlendEquationSeparate(mode_rgb, mode_alpha))
    }
    fn blend_color(&mut self, r: f32, g: f32, b: f32, a: f32) {
        call!(self.BlendColor(r, g, b, a))
    }
    fn polygon_offset(&mut self, factor: f32, units: f32) {
        call!(self.PolygonOffset(factor, units))
    }
    fn stencil_func(&mut self, func: GLenum, reference: i32, mask: u32) {
        call!(self.StencilFunc(func, reference, mask))
    }
    fn stencil_func_separate(&mut self, face: GLenum, func: GLenum, reference: i32, mask: u32) {
        call!(self.StencilFuncSeparate(face, func, reference, mask))
    }
    fn active_stencil_face(&mut self, face: GLenum) {
        call!(self.ActiveStencilFaceEXT(face))
    }
    fn stencil_func_separate_ati(&mut self, front: GLenum, back: GLenum, reference: i32, mask: u32) {
        call!(self.StencilFuncSeparateATI(front, back, reference, mask))
    }
    fn stencil_op(&mut self, sfail: GLenum, dpfail: GLenum, dppass: GLenum) {
        call!(self.StencilOp(sfail, dpfail, dppass))
    }
    fn stencil_op_separate(&mut self, face: GLenum, sfail: GLenum, dpfail: GLenum, dppass: GLenum) {
        call!(self.StencilOpSeparate(face, sfail, dpfail, dppass))
    }
    fn stencil_mask(&mut self, mask: u32) {
        call!(self.StencilMask(mask))
    }
    fn stencil_mask_separate(&mut self, face: GLenum, mask: u32) {
        call!(self.StencilMaskSeparate(face, mask))
    }
    fn clear_stencil(&mut self, s: i32) {
        call!(self.ClearStencil(s))
    }
    fn clear_accum(&mut self, r: f32, g: f32, b: f32, a: f32) {
        call!(self.ClearAccum(r, g, b, a))
    }
    fn accum(&mut self, op: GLenum, value: f32) {
        call!(self.Accum(op, value))
    }
    fn gen_queries(&mut self, n: i32) -> Vec<u32> {
        let mut v = vec![0u32; n.max(0) as usize];
        let g = self.current();
        // SAFETY: context current; GL writes `n` names into `v` (nothing for n < 0).
        unsafe { g.GenQueries(n, v.as_mut_ptr()) };
        v
    }
    fn delete_queries(&mut self, names: &[u32]) {
        let g = self.current();
        // SAFETY: context current; pointer and count describe `names`.
        unsafe { g.DeleteQueries(names.len() as i32, names.as_ptr()) }
    }
    fn is_query(&mut self, name: u32) -> bool {
        call!(self.IsQuery(name)) != 0
    }
    fn begin_query(&mut self, target: GLenum, id: u32) {
        call!(self.BeginQuery(target, id))
    }
    fn end_query(&mut self, target: GLenum) {
        call!(self.EndQuery(target))
    }
    fn get_query_iv(&mut self, target: GLenum, pname: GLenum) -> i32 {
        let mut v = 0;
        let g = self.current();
        // SAFETY: context current; GL writes one value into the local.
        unsafe { g.GetQueryiv(target, pname, &mut v) };
        v
    }
    fn get_query_object_iv(&mut self, id: u32, pname: GLenum) -> i32 {
        let mut v = 0;
        let g = self.current();
        // SAFETY: context current; GL writes one value into the local.
        unsafe { g.GetQueryObjectiv(id, pname, &mut v) };
        v
    }
    fn get_query_object_uiv(&mut self, id: u32, pname: GLenum) -> u32 {
        let mut v = 0;
        let g = self.current();
        // SAFETY: context current; GL writes one value into the local.
        unsafe { g.GetQueryObjectuiv(id, pname, &mut v) };
        v
    }
    fn clip_plane(&mut self, plane: GLenum, equation: [f64; 4]) {
        let g = self.current();
        // SAFETY: the context is current; GL reads four doubles from the live local array.
        unsafe { g.ClipPlane(plane, equation.as_ptr()) }
    }
    fn get_clip_plane(&mut self, plane: GLenum) -> Vec<f64> {
        let mut out = [0.0f64; 4];
        let g = self.current();
        // SAFETY: the context is current; GL writes at most four doubles into the local.
        unsafe { g.GetClipPlane(plane, out.as_mut_ptr()) };
        // As ffvk: nothing for a plane GL rejects (MAX_CLIP_PLANES is 8 on both).
        let valid = plane.wrapping_sub(c::CLIP_PLANE0) < 8;
        if valid {
            out.to_vec()
        } else {
            Vec::new()
        }
    }
    fn logic_op(&mut self, op: GLenum) {
        call!(self.LogicOp(op))
    }
    /// Passed through as given: with the stand-in framebuffer object bound, real GL takes
    /// only NONE and COLOR_ATTACHMENTi (window-system buffers are INVALID_OPERATION).
    fn draw_buffer(&mut self, buf: GLenum) {
        call!(self.DrawBuffer(buf))
    }
    /// As `draw_buffer`.
    fn read_buffer(&mut self, buf: GLenum) {
        call!(self.ReadBuffer(buf))
    }
    fn alpha_func(&mut self, func: GLenum, reference: f32) {
        call!(self.AlphaFunc(func, reference))
    }
    fn point_size(&mut self, size: f32) {
        call!(self.PointSize(size))
    }
    fn line_width(&mut self, width: f32) {
        call!(self.LineWidth(width))
    }
    fn point_parameter_f(&mut self, pname: GLenum, param: f32) {
        call!(self.PointParameterf(pname, param))
    }
    fn point_parameter_i(&mut self, pname: GLenum, param: i32) {
        call!(self.PointParameteri(pname, param))
    }
    fn point_parameter_fv(&mut self, pname: GLenum, params: &[f32]) {
        let p = padded(params);
        let g = self.current();
        // SAFETY: context current; GL reads at most 3 floats, `p` holds 16.
        unsafe { g.PointParameterfv(pname, p.as_ptr()) }
    }
    fn point_parameter_iv(&mut self, pname: GLenum, params: &[i32]) {
        let p = padded(params);
        let g = self.current();
        // SAFETY: context current; GL reads at most 3 integers, `p` holds 16.
        unsafe { g.PointParameteriv(pname, p.as_ptr()) }
    }
    fn polygon_stipple(&mut self, mask: &[u8]) {
        // GL reads as much as the unpack state spans; a large zeroed copy keeps it inside.
        let mut p = vec![0u8; mask.len().max(1 << 16)];
        p[..mask.len()].copy_from_slice(mask);
        let g = self.current();
        // SAFETY: context current; the unpack state of the tests spans less than 64 KiB.
        unsafe { g.PolygonStipple(p.as_ptr()) }
    }
    fn get_polygon_stipple(&mut self, out: &mut [u8]) {
        let mut p = vec![0u8; out.len().max(1 << 16)];
        p[..out.len()].copy_from_slice(out);
        let g = self.current();
        // SAFETY: context current; the pack state of the tests spans less than 64 KiB.
        unsafe { g.GetPolygonStipple(p.as_mut_ptr()) };
        out.copy_from_slice(&p[..out.len()]);
    }
    fn edge_flag(&mut self, flag: bool) {
        call!(self.EdgeFlag(flag as u8))
    }
    fn line_stipple(&mut self, factor: i32, pattern: u16) {
        call!(self.LineStipple(factor, pattern))
    }
    fn polygon_mode(&mut self, face: GLenum, mode: GLenum) {
        call!(self.PolygonMode(face, mode))
    }
    fn hint(&mut self, target: GLenum, mode: GLenum) {
        call!(self.Hint(target, mode))
    }

    fn matrix_mode(&mut self, mode: GLenum) {
        call!(self.MatrixMode(mode))
    }
    fn load_identity(&mut self) {
        call!(self.LoadIdentity())
    }
    fn load_matrix_f(&mut self, m: &[f32; 16]) {
        let g = self.current();
        // SAFETY: context current; GL reads exactly the 16 values `m` holds.
        unsafe { g.LoadMatrixf(m.as_ptr()) }
    }
    fn load_matrix_d(&mut self, m: &[f64; 16]) {
        let g = self.current();
        // SAFETY: context current; GL reads exactly the 16 values `m` holds.
        unsafe { g.LoadMatrixd(m.as_ptr()) }
    }
    fn mult_matrix_f(&mut self, m: &[f32; 16]) {
        let g = self.current();
        // SAFETY: context current; GL reads exactly the 16 values `m` holds.
        unsafe { g.MultMatrixf(m.as_ptr()) }
    }
    fn mult_matrix_d(&mut self, m: &[f64; 16]) {
        let g = self.current();
        // SAFETY: context current; GL reads exactly the 16 values `m` holds.
        unsafe { g.MultMatrixd(m.as_ptr()) }
    }
    fn translate_f(&mut self, x: f32, y: f32, z: f32) {
        call!(self.Translatef(x, y, z))
    }
    fn rotate_f(&mut self, angle: f32, x: f32, y: f32, z: f32) {
        call!(self.Rotatef(angle, x, y, z))
    }
    fn scale_f(&mut self, x: f32, y: f32, z: f32) {
        call!(self.Scalef(x, y, z))
    }
    fn frustum(&mut self, l: f64, r: f64, bo: f64, t: f64, n: f64, f: f64) {
        call!(self.Frustum(l, r, bo, t, n, f))
    }
    fn ortho(&mut self, l: f64, r: f64, bo: f64, t: f64, n: f64, f: f64) {
        call!(self.Ortho(l, r, bo, t, n, f))
    }
    fn push_matrix(&mut self) {
        call!(self.PushMatrix())
    }
    fn pop_matrix(&mut self) {
        call!(self.PopMatrix())
    }
    fn glu_perspective(&mut self, fovy: f64, aspect: f64, near: f64, far: f64) {
        self.current();
        // SAFETY: our context is current, so libGLU's GL calls (through libglvnd) reach
        // it; the arguments are plain doubles.
        unsafe { (self.glu.perspective)(fovy, aspect, near, far) }
    }
    fn glu_look_at(&mut self, ex: f64, ey: f64, ez: f64, cx: f64, cy: f64, cz: f64, ux: f64, uy: f64, uz: f64) {
        self.current();
        // SAFETY: as for glu_perspective: context current, plain doubles.
        unsafe { (self.glu.look_at)(ex, ey, ez, cx, cy, cz, ux, uy, uz) }
    }
    fn glu_ortho_2d(&mut self, l: f64, r: f64, bo: f64, t: f64) {
        self.current();
        // SAFETY: as for glu_perspective: context current, plain doubles.
        unsafe { (self.glu.ortho_2d)(l, r, bo, t) }
    }

    fn begin(&mut self, mode: GLenum) {
        call!(self.Begin(mode));
        // Only valid primitive modes enter the glBegin/glEnd state.
        self.in_begin_end |= mode <= c::POLYGON;
    }
    fn end(&mut self) {
        call!(self.End());
        self.in_begin_end = false;
    }
    fn vertex2f(&mut self, x: f32, y: f32) {
        call!(self.Vertex2f(x, y))
    }
    fn vertex3f(&mut self, x: f32, y: f32, z: f32) {
        call!(self.Vertex3f(x, y, z))
    }
    fn vertex4f(&mut self, x: f32, y: f32, z: f32, w: f32) {
        call!(self.Vertex4f(x, y, z, w))
    }
    fn normal3f(&mut self, x: f32, y: f32, z: f32) {
        call!(self.Normal3f(x, y, z))
    }
    fn color3f(&mut self, r: f32, g: f32, bl: f32) {
        call!(self.Color3f(r, g, bl))
    }
    fn color4f(&mut self, r: f32, g: f32, bl: f32, a: f32) {
        call!(self.Color4f(r, g, bl, a))
    }
    fn color4ub(&mut self, r: u8, g: u8, bl: u8, a: u8) {
        call!(self.Color4ub(r, g, bl, a))
    }
    fn tex_coord1f(&mut self, s: f32) {
        call!(self.TexCoord1f(s))
    }
    fn tex_coord2f(&mut self, s: f32, t: f32) {
        call!(self.TexCoord2f(s, t))
    }
    fn tex_coord3f(&mut self, s: f32, t: f32, r: f32) {
        call!(self.TexCoord3f(s, t, r))
    }
    fn tex_coord4f(&mut self, s: f32, t: f32, r: f32, q: f32) {
        call!(self.TexCoord4f(s, t, r, q))
    }
    fn multi_tex_coord4f(&mut self, unit: GLenum, s: f32, t: f32, r: f32, q: f32) {
        call!(self.MultiTexCoord4f(unit, s, t, r, q))
    }

    fn enable_client_state(&mut self, array: GLenum) {
        call!(self.EnableClientState(array))
    }
    fn disable_client_state(&mut self, array: GLenum) {
        call!(self.DisableClientState(array))
    }
    fn vertex_pointer(&mut self, size: i32, stride: i32, data: &[f32]) {
        self.set_array(ArrayKind::Vertex, size, stride, data)
    }
    fn normal_pointer(&mut self, stride: i32, data: &[f32]) {
        self.set_array(ArrayKind::Normal, 3, stride, data)
    }
    fn color_pointer(&mut self, size: i32, stride: i32, data: &[f32]) {
        self.set_array(ArrayKind::Color, size, stride, data)
    }
    fn tex_coord_pointer(&mut self, size: i32, stride: i32, data: &[f32]) {
        self.set_array(ArrayKind::TexCoord(self.client_unit_hint), size, stride, data)
    }
    fn client_active_texture(&mut self, unit: GLenum) {
        call!(self.ClientActiveTexture(unit));
        // Remembered for pointer calls made where GL cannot be queried (see set_array).
        if let Some(u) = unit.checked_sub(c::TEXTURE0).filter(|&u| u < self.max_tex_coords) {
            self.client_unit_hint = u as usize;
        }
    }
    fn draw_arrays(&mut self, mode: GLenum, first: i32, count: i32) {
        self.checked_draw_arrays(mode, first, count)
    }
    fn draw_elements_u32(&mut self, mode: GLenum, indices: &[u32]) {
        let max = indices.iter().max().map(|&i| u64::from(i));
        self.checked_draw_elements(mode, c::UNSIGNED_INT, indices.as_ptr().cast(), indices.len(), max)
    }
    fn draw_elements_typed(&mut self, mode: GLenum, count: i32, ty: GLenum, indices: &[u8]) {
        if count < 0 {
            // GL rejects the count before reading any index.
            let g = self.current();
            // SAFETY: context current; with a negative count GL records INVALID_VALUE
            // (or another error) and reads no index, so the null pointer is never used.
            return unsafe { g.DrawElements(mode, count, ty, std::ptr::null()) };
        }
        let size = match ty {
            c::UNSIGNED_BYTE => 1,
            c::UNSIGNED_SHORT => 2,
            c::UNSIGNED_INT => 4,
            // GL rejects the type before reading any index.
            _ => return self.checked_draw_elements(mode, ty, std::ptr::null(), count as usize, None),
        };
        let n = (count as usize).min(indices.len() / size);
        let max = indices
            .chunks_exact(size)
            .take(n)
            .map(|b| match size {
                1 => u64::from(b[0]),
                2 => u64::from(u16::from_ne_bytes([b[0], b[1]])),
                _ => u64::from(u32::from_ne_bytes([b[0], b[1], b[2], b[3]])),
            })
            .max();
        self.checked_draw_elements(mode, ty, indices.as_ptr().cast(), n, max)
    }
    fn get_tex_parameter_fv(&mut self, target: GLenum, pname: GLenum) -> Vec<f32> {
        let g = self.current();
        // SAFETY: context current; GL writes at most 4 floats for a texture parameter.
        query_floats(if pname == c::TEXTURE_BORDER_COLOR { 4 } else { 1 }, |out| unsafe {
            g.GetTexParameterfv(target, pname, out)
        })
    }
    fn get_tex_parameter_iv(&mut self, target: GLenum, pname: GLenum) -> Vec<i32> {
        let g = self.current();
        let n =
            if matches!(pname, c::TEXTURE_BORDER_COLOR | ffvk_gl::texswizzle::TEXTURE_SWIZZLE_RGBA) { 4 } else { 1 };
        // SAFETY: context current; GL writes at most 4 integers for a texture parameter.
        query_ints(n, |out| unsafe { g.GetTexParameteriv(target, pname, out) })
    }
    fn get_tex_gen_fv(&mut self, coord: GLenum, pname: GLenum) -> Vec<f32> {
        let g = self.current();
        // SAFETY: context current; GL writes at most 4 floats for a texgen parameter.
        query_floats(if pname == c::TEXTURE_GEN_MODE { 1 } else { 4 }, |out| unsafe {
            g.GetTexGenfv(coord, pname, out)
        })
    }
    fn get_tex_gen_iv(&mut self, coord: GLenum, pname: GLenum) -> Vec<i32> {
        let g = self.current();
        // SAFETY: context current; GL writes at most 4 integers for a texgen parameter.
        query_ints(if pname == c::TEXTURE_GEN_MODE { 1 } else { 4 }, |out| unsafe { g.GetTexGeniv(coord, pname, out) })
    }
    fn get_tex_env_fv(&mut self, target: GLenum, pname: GLenum) -> Vec<f32> {
        let g = self.current();
        // SAFETY: context current; GL writes at most 4 floats for a glGetTexEnvfv pname.
        query_floats(if pname == c::TEXTURE_ENV_COLOR { 4 } else { 1 }, |out| unsafe {
            g.GetTexEnvfv(target, pname, out)
        })
    }
    fn get_tex_env_iv(&mut self, target: GLenum, pname: GLenum) -> Vec<i32> {
        let g = self.current();
        // SAFETY: context current; GL writes at most 4 integers for a glGetTexEnviv pname.
        query_ints(if pname == c::TEXTURE_ENV_COLOR { 4 } else { 1 }, |out| unsafe {
            g.GetTexEnviv(target, pname, out)
        })
    }
    fn get_light_fv(&mut self, light: GLenum, pname: GLenum) -> Vec<f32> {
        let g = self.current();
        // SAFETY: context current; GL writes at most 4 values for a glGetLightfv pname.
        query_floats(get_count(pname), |out| unsafe { g.GetLightfv(light, pname, out) })
    }
    fn get_light_iv(&mut self, light: GLenum, pname: GLenum) -> Vec<i32> {
        let g = self.current();
        // SAFETY: context current; GL writes at most 4 values for a glGetLightiv pname.
        query_ints(get_count(pname), |out| unsafe { g.GetLightiv(light, pname, out) })
    }
    fn get_material_fv(&mut self, face: GLenum, pname: GLenum) -> Vec<f32> {
        let g = self.current();
        // SAFETY: context current; GL writes at most 4 values for a glGetMaterialfv pname.
        query_floats(get_count(pname), |out| unsafe { g.GetMaterialfv(face, pname, out) })
    }
    fn get_material_iv(&mut self, face: GLenum, pname: GLenum) -> Vec<i32> {
        let g = self.current();
        // SAFETY: context current; GL writes at most 4 values for a glGetMaterialiv pname.
        query_ints(get_count(pname), |out| unsafe { g.GetMaterialiv(face, pname, out) })
    }
    fn gen_buffers(&mut self, n: i32) -> Vec<u32> {
        self.gen_buffers_impl(n)
    }
    fn delete_buffers(&mut self, names: &[u32]) {
        self.delete_buffers_impl(names)
    }
    fn is_buffer(&mut self, name: u32) -> bool {
        call!(self.IsBuffer(name)) != 0
    }
    fn bind_buffer(&mut self, target: GLenum, buffer: u32) {
        call!(self.BindBuffer(target, buffer))
    }
    fn buffer_data(&mut self, target: GLenum, size: isize, data: Option<&[u8]>, usage: GLenum) {
        self.buffer_data_impl(target, size, data, usage)
    }
    fn buffer_sub_data(&mut self, target: GLenum, offset: isize, data: &[u8]) {
        self.buffer_sub_data_impl(target, offset, data)
    }
    fn get_buffer_sub_data(&mut self, target: GLenum, offset: isize, size: isize) -> Vec<u8> {
        self.get_buffer_sub_data_impl(target, offset, size)
    }
    fn map_buffer(&mut self, target: GLenum, access: GLenum) -> Option<Vec<u8>> {
        self.map_buffer_impl(target, access)
    }
    fn unmap_buffer(&mut self, target: GLenum, written: Option<&[u8]>) -> bool {
        self.unmap_buffer_impl(target, written)
    }
    fn map_buffer_range(
        &mut self,
        target: GLenum,
        offset: isize,
        length: isize,
        access: GLbitfield,
    ) -> Option<Vec<u8>> {
        self.map_buffer_range_impl(target, offset, length, access)
    }
    fn flush_mapped_buffer_range(&mut self, target: GLenum, offset: isize, length: isize, mapping: Option<&[u8]>) {
        self.flush_mapped_buffer_range_impl(target, offset, length, mapping)
    }
    fn get_tex_image(&mut self, target: GLenum, level: i32, format: GLenum, ty: GLenum, offset: usize) -> Vec<u8> {
        self.get_tex_image_impl(target, level, format, ty, offset)
    }
    fn tex_storage_1d(&mut self, target: GLenum, levels: i32, internal_format: GLenum, width: i32) {
        call!(self.TexStorage1D(target, levels, internal_format, width))
    }
    fn tex_storage_2d(&mut self, target: GLenum, levels: i32, internal_format: GLenum, width: i32, height: i32) {
        call!(self.TexStorage2D(target, levels, internal_format, width, height))
    }
    fn tex_storage_3d(&mut self, target: GLenum, levels: i32, internal: GLenum, width: i32, height: i32, depth: i32) {
        call!(self.TexStorage3D(target, levels, internal, width, height, depth))
    }
    // ---- sampler objects (GL_ARB_sampler_objects) ----
    fn gen_samplers(&mut self, n: i32) -> Vec<u32> {
        if n <= 0 || n > 1 << 16 {
            if n < 0 {
                let g = self.current();
                // SAFETY: context current; GL rejects a negative n and writes nothing.
                unsafe { g.GenSamplers(n, std::ptr::null_mut()) };
            }
            return Vec::new();
        }
        let mut names = vec![0; n.max(0) as usize];
        let g = self.current();
        // SAFETY: context current; `names` holds `n` names for GL to write.
        unsafe { g.GenSamplers(n, names.as_mut_ptr()) };
        names
    }
    fn delete_samplers(&mut self, names: &[u32]) {
        let n = i32::try_from(names.len()).unwrap_or(i32::MAX);
        let g = self.current();
        // SAFETY: context current; GL reads `n` <= names.len() names.
        unsafe { g.DeleteSamplers(n, names.as_ptr()) }
    }
    fn is_sampler(&mut self, name: u32) -> bool {
        call!(self.IsSampler(name)) != 0
    }
    fn bind_sampler(&mut self, unit: u32, sampler: u32) {
        call!(self.BindSampler(unit, sampler))
    }
    fn sampler_parameter_i(&mut self, sampler: u32, pname: GLenum, param: i32) {
        call!(self.SamplerParameteri(sampler, pname, param))
    }
    fn sampler_parameter_f(&mut self, sampler: u32, pname: GLenum, param: f32) {
        call!(self.SamplerParameterf(sampler, pname, param))
    }
    fn sampler_parameter_iv(&mut self, sampler: u32, pname: GLenum, params: &[i32]) {
        let p = padded(params);
        let g = self.current();
        // SAFETY: context current; GL reads at most 4 integers, `p` holds 16.
        unsafe { g.SamplerParameteriv(sampler, pname, p.as_ptr()) }
    }
    fn sampler_parameter_fv(&mut self, sampler: u32, pname: GLenum, params: &[f32]) {
        let p = padded(params);
        let g = self.current();
        // SAFETY: context current; GL reads at most 4 floats, `p` holds 16.
        unsafe { g.SamplerParameterfv(sampler, pname, p.as_ptr()) }
    }
    fn get_sampler_parameter_iv(&mut self, sampler: u32, pname: GLenum) -> Vec<i32> {
        let g = self.current();
        let n = if pname == c::TEXTURE_BORDER_COLOR { 4 } else { 1 };
        // SAFETY: context current; GL writes at most 4 integers for a sampler parameter.
        query_ints(n, |out| unsafe { g.GetSamplerParameteriv(sampler, pname, out) })
    }
    fn get_sampler_parameter_fv(&mut self, sampler: u32, pname: GLenum) -> Vec<f32> {
        let g = self.current();
        let n = if pname == c::TEXTURE_BORDER_COLOR { 4 } else { 1 };
        // SAFETY: context current; GL writes at most 4 floats for a sampler parameter.
        query_floats(n, |out| unsafe { g.GetSamplerParameterfv(sampler, pname, out) })
    }
    fn get_buffer_parameter_i(&mut self, target: GLenum, pname: GLenum) -> i32 {
        self.buffer_param(target, pname)
    }
    fn vertex_pointer_data(&mut self, size: i32, ty: GLenum, stride: i32, data: ffvk_gl::ArrayData<'_>) {
        self.set_array_data(ArrayKind::Vertex, size, ty, stride, data)
    }
    fn normal_pointer_data(&mut self, ty: GLenum, stride: i32, data: ffvk_gl::ArrayData<'_>) {
        self.set_array_data(ArrayKind::Normal, 3, ty, stride, data)
    }
    fn color_pointer_data(&mut self, size: i32, ty: GLenum, stride: i32, data: ffvk_gl::ArrayData<'_>) {
        self.set_array_data(ArrayKind::Color, size, ty, stride, data)
    }
    fn tex_coord_pointer_data(&mut self, size: i32, ty: GLenum, stride: i32, data: ffvk_gl::ArrayData<'_>) {
        self.set_array_data(ArrayKind::TexCoord(self.client_unit_hint), size, ty, stride, data)
    }
    fn interleaved_arrays(&mut self, format: GLenum, stride: i32, data: ffvk_gl::ArrayData<'_>) {
        self.interleaved_impl(format, stride, data)
    }
    fn secondary_color3f(&mut self, r: f32, g: f32, bl: f32) {
        call!(self.SecondaryColor3f(r, g, bl))
    }
    fn secondary_color_pointer_data(&mut self, size: i32, ty: GLenum, stride: i32, data: ffvk_gl::ArrayData<'_>) {
        self.set_array_data(ArrayKind::Secondary, size, ty, stride, data)
    }
    fn fog_coord_f(&mut self, coord: f32) {
        call!(self.FogCoordf(coord))
    }
    fn fog_coord_pointer_data(&mut self, ty: GLenum, stride: i32, data: ffvk_gl::ArrayData<'_>) {
        self.set_array_data(ArrayKind::FogCoord, 1, ty, stride, data)
    }
    fn edge_flag_pointer_data(&mut self, stride: i32, data: ffvk_gl::ArrayData<'_>) {
        self.set_array_data(ArrayKind::EdgeFlag, 1, c::UNSIGNED_BYTE, stride, data)
    }
    fn array_element(&mut self, i: i32) {
        // GL reads element `i` of each enabled array now: forwarded only when every copy
        // held covers it (GL cannot be asked which arrays are enabled inside glBegin/glEnd;
        // an enabled array never pointed at is not guarded).
        if i < 0 || self.arrays.all_cover(i as usize + 1) {
            call!(self.ArrayElement(i))
        }
    }
    fn draw_elements_data(&mut self, mode: GLenum, count: i32, ty: GLenum, indices: ffvk_gl::ArrayData<'_>) {
        match indices {
            ffvk_gl::ArrayData::Client(b) => self.draw_elements_typed(mode, count, ty, b),
            ffvk_gl::ArrayData::Offset(o) => self.draw_elements_offset(mode, count, ty, o),
        }
    }
    fn draw_range_elements(
        &mut self,
        mode: GLenum,
        start: u32,
        end: u32,
        count: i32,
        ty: GLenum,
        indices: ffvk_gl::ArrayData<'_>,
    ) {
        if end < start {
            // GL's first check; nothing is read.
            let g = self.current();
            // SAFETY: context current; GL records INVALID_VALUE before reading indices.
            return unsafe { g.DrawRangeElements(mode, start, end, count, ty, std::ptr::null()) };
        }
        self.draw_elements_data(mode, count, ty, indices)
    }
    fn multi_draw_arrays(&mut self, mode: GLenum, first: &[i32], count: &[i32]) {
        let n = first.len().min(count.len());
        if count[..n].iter().any(|&c| c < 0) {
            let g = self.current();
            // SAFETY: context current; GL checks the counts before drawing anything.
            return unsafe { g.MultiDrawArrays(mode, first.as_ptr(), count.as_ptr(), n as i32) };
        }
        for (&f, &c) in first.iter().zip(count) {
            self.draw_arrays(mode, f, c)
        }
    }
    fn multi_draw_elements(&mut self, mode: GLenum, count: &[i32], ty: GLenum, indices: &[ffvk_gl::ArrayData<'_>]) {
        let n = count.len().min(indices.len());
        if count[..n].iter().any(|&c| c < 0) {
            let nulls = vec![std::ptr::null::<std::ffi::c_void>(); n];
            let g = self.current();
            // SAFETY: context current; GL checks the counts before reading any index.
            return unsafe { g.MultiDrawElements(mode, count.as_ptr(), ty, nulls.as_ptr(), n as i32) };
        }
        for (&c, &i) in count.iter().zip(indices) {
            self.draw_elements_data(mode, c, ty, i)
        }
    }
    fn multi_mode_draw_arrays(&mut self, modes: &[GLenum], first: &[i32], count: &[i32]) {
        let n = modes.len().min(first.len()).min(count.len());
        let end = (0..n).filter(|&i| count[i] > 0).map(|i| i64::from(first[i]) + i64::from(count[i])).max();
        let safe = (0..n).all(|i| count[i] <= 0 || first[i] >= 0)
            && end.is_none_or(|e| self.checked_arrays_cover(usize::try_from(e).unwrap_or(usize::MAX)));
        if !safe {
            // Mesa would read outside the arrays: draw each primitive through the checks.
            for i in (0..n).filter(|&i| count[i] > 0) {
                self.draw_arrays(modes[i], first[i], count[i]);
            }
            return;
        }
        let g = self.current();
        // SAFETY: context current; every enabled array covers each drawn range (checked
        // above); the three arrays hold `n` values, the modes 4 bytes apart.
        unsafe { g.MultiModeDrawArraysIBM(modes.as_ptr(), first.as_ptr(), count.as_ptr(), n as i32, 4) };
    }
    fn multi_mode_draw_elements(
        &mut self,
        modes: &[GLenum],
        count: &[i32],
        ty: GLenum,
        indices: &[ffvk_gl::ArrayData<'_>],
    ) {
        // Mesa's own definition of the call (one glDrawElements per positive count); the
        // index reads go through the checked path.
        for ((&m, &c), &i) in modes.iter().zip(count).zip(indices) {
            if c > 0 {
                self.draw_elements_data(m, c, ty, i)
            }
        }
    }
    fn get_pointer_v(&mut self, pname: GLenum) -> Option<usize> {
        let binding = match pname {
            c::VERTEX_ARRAY_POINTER => c::VERTEX_ARRAY_BUFFER_BINDING,
            c::NORMAL_ARRAY_POINTER => c::NORMAL_ARRAY_BUFFER_BINDING,
            c::COLOR_ARRAY_POINTER => c::COLOR_ARRAY_BUFFER_BINDING,
            c::TEXTURE_COORD_ARRAY_POINTER => c::TEXTURE_COORD_ARRAY_BUFFER_BINDING,
            _ => 0,
        };
        self.get_pointer_impl(pname, binding)
    }
    fn render_mode(&mut self, mode: GLenum) -> i32 {
        self.render_mode_impl(mode)
    }
    fn select_buffer(&mut self, size: i32) {
        self.select_buffer_impl(size)
    }
    fn feedback_buffer(&mut self, size: i32, ty: GLenum) {
        self.feedback_buffer_impl(size, ty)
    }
    fn init_names(&mut self) {
        call!(self.InitNames())
    }
    fn load_name(&mut self, name: u32) {
        call!(self.LoadName(name))
    }
    fn push_name(&mut self, name: u32) {
        call!(self.PushName(name))
    }
    fn pop_name(&mut self) {
        call!(self.PopName())
    }
    fn pass_through(&mut self, token: f32) {
        call!(self.PassThrough(token))
    }
    fn selection_buffer_data(&mut self) -> Vec<u32> {
        self.selection_data()
    }
    fn feedback_buffer_data(&mut self) -> Vec<f32> {
        self.feedback_data()
    }
    fn rect_f(&mut self, x1: f32, y1: f32, x2: f32, y2: f32) {
        call!(self.Rectf(x1, y1, x2, y2))
    }
    fn rect_d(&mut self, x1: f64, y1: f64, x2: f64, y2: f64) {
        call!(self.Rectd(x1, y1, x2, y2))
    }
    fn call_lists(&mut self, n: i32, ty: GLenum, lists: &[u8]) {
        self.call_lists_impl(n, ty, lists)
    }
    fn list_base(&mut self, base: u32) {
        call!(self.ListBase(base))
    }
    fn get_string(&mut self, name: GLenum) -> Option<String> {
        self.get_string_impl(name)
    }
    fn get_boolean_v(&mut self, pname: GLenum) -> Vec<bool> {
        self.get_boolean_impl(pname)
    }
    fn get_double_v(&mut self, pname: GLenum) -> Vec<f64> {
        self.get_double_impl(pname)
    }
    fn get_tex_level_parameter_i(&mut self, target: GLenum, level: i32, pname: GLenum) -> i32 {
        let mut v = 0;
        let g = self.current();
        // SAFETY: context current; GL writes at most one integer for these pnames (and
        // nothing for an invalid one).
        unsafe { g.GetTexLevelParameteriv(target, level, pname, &mut v) };
        v
    }
    fn draw_elements_u16(&mut self, mode: GLenum, indices: &[u16]) {
        let max = indices.iter().max().map(|&i| u64::from(i));
        self.checked_draw_elements(mode, c::UNSIGNED_SHORT, indices.as_ptr().cast(), indices.len(), max)
    }

    fn gen_lists(&mut self, range: i32) -> u32 {
        call!(self.GenLists(range))
    }
    fn new_list(&mut self, list: u32, mode: GLenum) {
        call!(self.NewList(list, mode))
    }
    fn end_list(&mut self) {
        call!(self.EndList())
    }
    fn call_list(&mut self, list: u32) {
        call!(self.CallList(list))
    }
    fn delete_lists(&mut self, list: u32, range: i32) {
        call!(self.DeleteLists(list, range))
    }
    fn is_list(&mut self, list: u32) -> bool {
        call!(self.IsList(list)) != 0
    }

    fn light_fv(&mut self, light: GLenum, pname: GLenum, params: &[f32]) {
        let p = padded(params);
        let g = self.current();
        // SAFETY: context current; GL reads at most 4 floats, `p` holds 16.
        unsafe { g.Lightfv(light, pname, p.as_ptr()) }
    }
    fn light_f(&mut self, light: GLenum, pname: GLenum, param: f32) {
        call!(self.Lightf(light, pname, param))
    }
    fn light_model_fv(&mut self, pname: GLenum, params: &[f32]) {
        let p = padded(params);
        let g = self.current();
        // SAFETY: context current; GL reads at most 4 floats, `p` holds 16.
        unsafe { g.LightModelfv(pname, p.as_ptr()) }
    }
    fn light_model_i(&mut self, pname: GLenum, param: i32) {
        call!(self.LightModeli(pname, param))
    }
    fn fog_f(&mut self, pname: GLenum, param: f32) {
        call!(self.Fogf(pname, param))
    }
    fn fog_i(&mut self, pname: GLenum, param: i32) {
        call!(self.Fogi(pname, param))
    }
    fn fog_fv(&mut self, pname: GLenum, params: &[f32]) {
        let p = padded(params);
        let g = self.current();
        // SAFETY: context current; GL reads at most 4 floats, `p` holds 16.
        unsafe { g.Fogfv(pname, p.as_ptr()) }
    }
    fn fog_iv(&mut self, pname: GLenum, params: &[i32]) {
        let p = padded(params);
        let g = self.current();
        // SAFETY: context current; GL reads at most 4 integers, `p` holds 16.
        unsafe { g.Fogiv(pname, p.as_ptr()) }
    }
    fn material_fv(&mut self, face: GLenum, pname: GLenum, params: &[f32]) {
        let p = padded(params);
        let g = self.current();
        // SAFETY: context current; GL reads at most 4 floats, `p` holds 16.
        unsafe { g.Materialfv(face, pname, p.as_ptr()) }
    }
    fn material_f(&mut self, face: GLenum, pname: GLenum, param: f32) {
        call!(self.Materialf(face, pname, param))
    }
    fn color_material(&mut self, face: GLenum, mode: GLenum) {
        call!(self.ColorMaterial(face, mode))
    }

    fn gen_textures(&mut self, n: i32) -> Vec<u32> {
        let mut names = Vec::new();
        let len = usize::try_from(n).unwrap_or(0);
        if names.try_reserve_exact(len).is_err() {
            log::warn!("ffvk-ref: glGenTextures({n}) too large; skipped");
            return names;
        }
        if gen_nothing(n) {
            return names;
        }
        names.resize(len, 0);
        let g = self.current();
        // SAFETY: context current; GL writes `n` names (none when n < 0, which it rejects)
        // and `names` holds max(n, 0).
        unsafe { g.GenTextures(n, names.as_mut_ptr()) };
        names
    }
    fn delete_textures(&mut self, names: &[u32]) {
        let n = i32::try_from(names.len()).unwrap_or(i32::MAX);
        let g = self.current();
        // SAFETY: context current; GL reads `n` <= names.len() names.
        unsafe { g.DeleteTextures(n, names.as_ptr()) }
    }
    fn bind_texture(&mut self, target: GLenum, name: u32) {
        call!(self.BindTexture(target, name))
    }
    fn is_texture(&mut self, name: u32) -> bool {
        call!(self.IsTexture(name)) != 0
    }
    fn active_texture(&mut self, unit: GLenum) {
        call!(self.ActiveTexture(unit))
    }
    fn pixel_store_i(&mut self, pname: GLenum, param: i32) {
        call!(self.PixelStorei(pname, param))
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
        self.tex_image_2d_impl(target, level, internal_format, width, height, border, format, ty, pixels)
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
        self.tex_sub_image_2d_impl(target, level, xoffset, yoffset, width, height, format, ty, pixels)
    }
    fn compressed_tex_image_2d(
        &mut self,
        target: GLenum,
        level: i32,
        internal_format: GLenum,
        width: i32,
        height: i32,
        border: i32,
        data: &[u8],
    ) {
        let g = self.current();
        let n = i32::try_from(data.len()).unwrap_or(i32::MAX);
        // SAFETY: context current; GL reads imageSize = `data.len()` bytes of `data`.
        unsafe {
            g.CompressedTexImage2D(target, level, internal_format, width, height, border, n, data.as_ptr().cast())
        };
    }
    fn compressed_tex_image_1d(
        &mut self,
        target: GLenum,
        level: i32,
        internal: GLenum,
        w: i32,
        border: i32,
        data: &[u8],
    ) {
        let (g, n) = (self.current(), i32::try_from(data.len()).unwrap_or(i32::MAX));
        // SAFETY: context current; GL reads imageSize = `data.len()` bytes of `data`.
        unsafe { g.CompressedTexImage1D(target, level, internal, w, border, n, data.as_ptr().cast()) };
    }
    fn compressed_tex_sub_image_1d(&mut self, target: GLenum, level: i32, x: i32, w: i32, format: GLenum, data: &[u8]) {
        let (g, n) = (self.current(), i32::try_from(data.len()).unwrap_or(i32::MAX));
        // SAFETY: context current; GL reads imageSize = `data.len()` bytes of `data`.
        unsafe { g.CompressedTexSubImage1D(target, level, x, w, format, n, data.as_ptr().cast()) };
    }
    fn compressed_tex_image_3d(
        &mut self,
        target: GLenum,
        level: i32,
        internal: GLenum,
        (w, h, d): (i32, i32, i32),
        border: i32,
        data: &[u8],
    ) {
        let (g, n) = (self.current(), i32::try_from(data.len()).unwrap_or(i32::MAX));
        // SAFETY: context current; GL reads imageSize = `data.len()` bytes of `data`.
        unsafe { g.CompressedTexImage3D(target, level, internal, w, h, d, border, n, data.as_ptr().cast()) };
    }
    fn compressed_tex_sub_image_3d(
        &mut self,
        target: GLenum,
        level: i32,
        (x, y, z): (i32, i32, i32),
        (w, h, d): (i32, i32, i32),
        format: GLenum,
        data: &[u8],
    ) {
        let (g, n) = (self.current(), i32::try_from(data.len()).unwrap_or(i32::MAX));
        // SAFETY: context current; GL reads imageSize = `data.len()` bytes of `data`.
        unsafe { g.CompressedTexSubImage3D(target, level, x, y, z, w, h, d, format, n, data.as_ptr().cast()) };
    }
    fn compressed_tex_sub_image_2d(
        &mut self,
        target: GLenum,
        level: i32,
        xoffset: i32,
        yoffset: i32,
        width: i32,
        height: i32,
        format: GLenum,
        data: &[u8],
    ) {
        let g = self.current();
        let n = i32::try_from(data.len()).unwrap_or(i32::MAX);
        // SAFETY: context current; GL reads imageSize = `data.len()` bytes of `data`.
        unsafe {
            g.CompressedTexSubImage2D(target, level, xoffset, yoffset, width, height, format, n, data.as_ptr().cast())
        };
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
        call!(self.CopyTexImage2D(target, level, internal_format, x, y, width, height, border))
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
        call!(self.CopyTexSubImage2D(target, level, xoffset, yoffset, x, y, width, height))
    }
    fn tex_image_1d(
        &mut self,
        target: GLenum,
        level: i32,
        internal_format: i32,
        width: i32,
        border: i32,
        format: GLenum,
        ty: GLenum,
        pixels: Option<&[u8]>,
    ) {
        self.tex_image_1d_impl(target, level, internal_format, width, border, format, ty, pixels)
    }
    fn tex_sub_image_1d(
        &mut self,
        target: GLenum,
        level: i32,
        xoffset: i32,
        width: i32,
        format: GLenum,
        ty: GLenum,
        pixels: &[u8],
    ) {
        self.tex_sub_image_1d_impl(target, level, xoffset, width, format, ty, pixels)
    }
    fn copy_tex_image_1d(
        &mut self,
        target: GLenum,
        level: i32,
        internal_format: GLenum,
        x: i32,
        y: i32,
        width: i32,
        border: i32,
    ) {
        call!(self.CopyTexImage1D(target, level, internal_format, x, y, width, border))
    }
    fn copy_tex_sub_image_1d(&mut self, target: GLenum, level: i32, xoffset: i32, x: i32, y: i32, width: i32) {
        call!(self.CopyTexSubImage1D(target, level, xoffset, x, y, width))
    }
    fn tex_image_3d(
        &mut self,
        target: GLenum,
        level: i32,
        internal_format: i32,
        width: i32,
        height: i32,
        depth: i32,
        border: i32,
        format: GLenum,
        ty: GLenum,
        pixels: Option<&[u8]>,
    ) {
        let size = (width, height, depth);
        self.tex_image_3d_impl(target, level, internal_format, size, border, format, ty, pixels)
    }
    fn tex_sub_image_3d(
        &mut self,
        target: GLenum,
        level: i32,
        xoffset: i32,
        yoffset: i32,
        zoffset: i32,
        width: i32,
        height: i32,
        depth: i32,
        format: GLenum,
        ty: GLenum,
        pixels: &[u8],
    ) {
        let (offset, size) = ((xoffset, yoffset, zoffset), (width, height, depth));
        self.tex_sub_image_3d_impl(target, level, offset, size, format, ty, pixels)
    }
    fn copy_tex_sub_image_3d(
        &mut self,
        target: GLenum,
        level: i32,
        xoffset: i32,
        yoffset: i32,
        zoffset: i32,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
    ) {
        call!(self.CopyTexSubImage3D(target, level, xoffset, yoffset, zoffset, x, y, width, height))
    }
    fn tex_parameter_i(&mut self, target: GLenum, pname: GLenum, param: i32) {
        call!(self.TexParameteri(target, pname, param))
    }
    fn tex_parameter_f(&mut self, target: GLenum, pname: GLenum, param: f32) {
        call!(self.TexParameterf(target, pname, param))
    }
    fn tex_parameter_fv(&mut self, target: GLenum, pname: GLenum, params: &[f32]) {
        let p = padded(params);
        let g = self.current();
        // SAFETY: context current; GL reads at most 4 floats, `p` holds 16.
        unsafe { g.TexParameterfv(target, pname, p.as_ptr()) }
    }
    fn tex_env_i(&mut self, target: GLenum, pname: GLenum, param: i32) {
        call!(self.TexEnvi(target, pname, param))
    }
    fn tex_env_f(&mut self, target: GLenum, pname: GLenum, param: f32) {
        call!(self.TexEnvf(target, pname, param))
    }
    fn tex_env_fv(&mut self, target: GLenum, pname: GLenum, params: &[f32]) {
        let p = padded(params);
        let g = self.current();
        // SAFETY: context current; GL reads at most 4 floats, `p` holds 16.
        unsafe { g.TexEnvfv(target, pname, p.as_ptr()) }
    }
    fn tex_gen_i(&mut self, coord: GLenum, pname: GLenum, param: i32) {
        call!(self.TexGeni(coord, pname, param))
    }
    fn tex_gen_fv(&mut self, coord: GLenum, pname: GLenum, params: &[f32]) {
        let p = padded(params);
        let g = self.current();
        // SAFETY: context current; GL reads at most 4 floats, `p` holds 16.
        unsafe { g.TexGenfv(coord, pname, p.as_ptr()) }
    }
    fn generate_mipmap(&mut self, target: GLenum) {
        // gl_generator falls back to glGenerateMipmapEXT when the ARB/core name is absent.
        if self.gl.GenerateMipmap.is_loaded() {
            call!(self.GenerateMipmap(target))
        } else {
            log::warn!("ffvk-ref: glGenerateMipmap unavailable; ignored");
        }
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
        self.glu_build_2d_mipmaps_impl(target, internal_format, width, height, format, ty, data)
    }

    fn read_pixels(&mut self, x: i32, y: i32, w: i32, h: i32, format: GLenum, ty: GLenum) -> Vec<u8> {
        self.read_pixels_impl(x, y, w, h, format, ty)
    }
    fn read_pixels_to_pack_buffer(
        &mut self,
        x: i32,
        y: i32,
        w: i32,
        h: i32,
        format: GLenum,
        ty: GLenum,
        offset: usize,
    ) {
        self.read_pixels_to_pack_buffer_impl(x, y, w, h, format, ty, offset)
    }
    fn raster_pos3f(&mut self, x: f32, y: f32, z: f32) {
        call!(self.RasterPos3f(x, y, z))
    }
    fn window_pos2i(&mut self, x: i32, y: i32) {
        call!(self.WindowPos2i(x, y))
    }
    fn draw_pixels(&mut self, w: i32, h: i32, format: GLenum, ty: GLenum, pixels: &[u8]) {
        self.draw_pixels_impl(w, h, format, ty, pixels)
    }
    fn bitmap(&mut self, w: i32, h: i32, xorig: f32, yorig: f32, xmove: f32, ymove: f32, bitmap: Option<&[u8]>) {
        let s = self.unpack_store();
        let store = ffvk_gl::pixels::PixelStore {
            alignment: s.alignment,
            row_length: s.row_length,
            skip_rows: s.skip_rows,
            skip_pixels: s.skip_pixels,
        };
        let need = ffvk_gl::pixelmap::bitmap_bytes(&store, w.max(0) as usize, h.max(0) as usize);
        // GL reads what the unpack state spans: a zero-padded copy keeps it inside.
        let padded = bitmap.map(|b| {
            let mut p = vec![0u8; need.max(b.len()).max(1)];
            p[..b.len()].copy_from_slice(b);
            p
        });
        let ptr = padded.as_ref().map_or(std::ptr::null(), |p| p.as_ptr());
        let g = self.current();
        // SAFETY: context current; `ptr` is null (GL only moves the raster position) or
        // holds every byte the unpack state makes GL read.
        unsafe { g.Bitmap(w, h, xorig, yorig, xmove, ymove, ptr) }
    }
    fn raster_pos4f(&mut self, x: f32, y: f32, z: f32, w: f32) {
        call!(self.RasterPos4f(x, y, z, w))
    }
    fn window_pos3f(&mut self, x: f32, y: f32, z: f32) {
        call!(self.WindowPos3f(x, y, z))
    }
    fn pixel_zoom(&mut self, x: f32, y: f32) {
        call!(self.PixelZoom(x, y))
    }
    fn pixel_transfer_f(&mut self, pname: GLenum, param: f32) {
        call!(self.PixelTransferf(pname, param))
    }
    fn pixel_map_fv(&mut self, map: GLenum, mapsize: i32, values: &[f32]) {
        let mut v = values.to_vec();
        v.resize(v.len().max(mapsize.clamp(0, 256) as usize), 0.0);
        let g = self.current();
        // SAFETY: context current; GL reads at most min(mapsize, 256) values (larger sizes
        // are INVALID_VALUE before reading) and `v` holds that many.
        unsafe { g.PixelMapfv(map, mapsize, v.as_ptr()) }
    }
    fn pixel_map_uiv(&mut self, map: GLenum, mapsize: i32, values: &[u32]) {
        let mut v = values.to_vec();
        v.resize(v.len().max(mapsize.clamp(0, 256) as usize), 0);
        let g = self.current();
        // SAFETY: as pixel_map_fv.
        unsafe { g.PixelMapuiv(map, mapsize, v.as_ptr()) }
    }
    fn pixel_map_usv(&mut self, map: GLenum, mapsize: i32, values: &[u16]) {
        let mut v = values.to_vec();
        v.resize(v.len().max(mapsize.clamp(0, 256) as usize), 0);
        let g = self.current();
        // SAFETY: as pixel_map_fv.
        unsafe { g.PixelMapusv(map, mapsize, v.as_ptr()) }
    }
    fn get_pixel_map_fv(&mut self, map: GLenum) -> Vec<f32> {
        let mut out = vec![0f32; 256];
        let n = self.pixel_map_size(map);
        let g = self.current();
        // SAFETY: context current; a map has at most MAX_PIXEL_MAP_TABLE (256) entries.
        unsafe { g.GetPixelMapfv(map, out.as_mut_ptr()) };
        out.truncate(n);
        out
    }
    fn get_pixel_map_uiv(&mut self, map: GLenum) -> Vec<u32> {
        let mut out = vec![0u32; 256];
        let n = self.pixel_map_size(map);
        let g = self.current();
        // SAFETY: as get_pixel_map_fv.
        unsafe { g.GetPixelMapuiv(map, out.as_mut_ptr()) };
        out.truncate(n);
        out
    }
    fn get_pixel_map_usv(&mut self, map: GLenum) -> Vec<u16> {
        let mut out = vec![0u16; 256];
        let n = self.pixel_map_size(map);
        let g = self.current();
        // SAFETY: as get_pixel_map_fv.
        unsafe { g.GetPixelMapusv(map, out.as_mut_ptr()) };
        out.truncate(n);
        out
    }
    fn copy_pixels(&mut self, x: i32, y: i32, w: i32, h: i32, ty: GLenum) {
        call!(self.CopyPixels(x, y, w, h, ty))
    }

    fn gen_framebuffers(&mut self, n: i32) -> Vec<u32> {
        if gen_nothing(n) {
            return Vec::new();
        }
        let mut v = vec![0u32; n.max(0) as usize];
        let g = self.current();
        // SAFETY: context current; `v` holds n names (GL writes nothing for n < 0 and errors).
        unsafe { g.GenFramebuffers(n, v.as_mut_ptr()) };
        v
    }
    fn delete_framebuffers(&mut self, names: &[u32]) {
        // Never let the program delete the FBO that stands in for the default framebuffer.
        let own = self.fbo.name();
        let names: Vec<u32> = names.iter().copied().filter(|&n| n != own).collect();
        let g = self.current();
        // SAFETY: context current; pointer and count describe `names`.
        unsafe { g.DeleteFramebuffers(names.len() as i32, names.as_ptr()) };
    }
    fn bind_framebuffer(&mut self, target: GLenum, fb: u32) {
        // Framebuffer 0 is this backend's stand-in for the window.
        let fb = if fb == 0 { self.fbo.name() } else { fb };
        call!(self.BindFramebuffer(target, fb))
    }
    fn framebuffer_texture_2d(
        &mut self,
        target: GLenum,
        attachment: GLenum,
        textarget: GLenum,
        texture: u32,
        level: i32,
    ) {
        call!(self.FramebufferTexture2D(target, attachment, textarget, texture, level))
    }
    fn check_framebuffer_status(&mut self, target: GLenum) -> GLenum {
        call!(self.CheckFramebufferStatus(target))
    }
    fn is_framebuffer(&mut self, fb: u32) -> bool {
        call!(self.IsFramebuffer(fb)) != 0
    }
    fn gen_renderbuffers(&mut self, n: i32) -> Vec<u32> {
        if gen_nothing(n) {
            return Vec::new();
        }
        let mut v = vec![0u32; n.max(0) as usize];
        let g = self.current();
        // SAFETY: context current; `v` holds n names.
        unsafe { g.GenRenderbuffers(n, v.as_mut_ptr()) };
        v
    }
    fn delete_renderbuffers(&mut self, names: &[u32]) {
        let g = self.current();
        // SAFETY: context current; pointer and count describe `names`.
        unsafe { g.DeleteRenderbuffers(names.len() as i32, names.as_ptr()) };
    }
    fn bind_renderbuffer(&mut self, target: GLenum, rb: u32) {
        call!(self.BindRenderbuffer(target, rb))
    }
    fn renderbuffer_storage(&mut self, target: GLenum, internal: GLenum, w: i32, h: i32) {
        call!(self.RenderbufferStorage(target, internal, w, h))
    }
    fn framebuffer_renderbuffer(&mut self, target: GLenum, attachment: GLenum, rbtarget: GLenum, rb: u32) {
        call!(self.FramebufferRenderbuffer(target, attachment, rbtarget, rb))
    }
    fn is_renderbuffer(&mut self, rb: u32) -> bool {
        call!(self.IsRenderbuffer(rb)) != 0
    }
    fn get_framebuffer_attachment_parameter_i(
        &mut self,
        target: GLenum,
        attachment: GLenum,
        pname: GLenum,
    ) -> Option<i32> {
        // GL writes nothing where it records an error: a value no answer has tells.
        let mut v = i32::MIN;
        let g = self.current();
        // SAFETY: context current; GL writes at most one integer for these pnames.
        unsafe { g.GetFramebufferAttachmentParameteriv(target, attachment, pname, &mut v) };
        (v != i32::MIN).then_some(v)
    }
    fn blit_framebuffer(&mut self, s: [i32; 4], d: [i32; 4], mask: GLbitfield, filter: GLenum) {
        call!(self.BlitFramebuffer(s[0], s[1], s[2], s[3], d[0], d[1], d[2], d[3], mask, filter))
    }
    // Evaluators: the control points are passed through (GL reads what order and stride
    // say; an empty slice is passed as NULL, which GL refuses with INVALID_VALUE).
    fn map1_f(&mut self, target: GLenum, u1: f32, u2: f32, stride: i32, order: i32, points: &[f32]) {
        let p = map_points(points, map_len([stride, 0], [order, 1], target));
        let g = self.current();
        // SAFETY: context current; `p` is NULL or holds every value order and stride reach.
        unsafe { g.Map1f(target, u1, u2, stride, order, p.map_or(std::ptr::null(), |p| p.as_ptr())) }
    }
    fn map1_d(&mut self, target: GLenum, u1: f64, u2: f64, stride: i32, order: i32, points: &[f64]) {
        let p = map_points(points, map_len([stride, 0], [order, 1], target));
        let g = self.current();
        // SAFETY: as map1_f.
        unsafe { g.Map1d(target, u1, u2, stride, order, p.map_or(std::ptr::null(), |p| p.as_ptr())) }
    }
    fn map2_f(
        &mut self,
        target: GLenum,
        u1: f32,
        u2: f32,
        ustride: i32,
        uorder: i32,
        v1: f32,
        v2: f32,
        vstride: i32,
        vorder: i32,
        points: &[f32],
    ) {
        let p = map_points(points, map_len([ustride, vstride], [uorder, vorder], target));
        let ptr = p.map_or(std::ptr::null(), |p| p.as_ptr());
        let g = self.current();
        // SAFETY: as map1_f.
        unsafe { g.Map2f(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, ptr) }
    }
    fn map2_d(
        &mut self,
        target: GLenum,
        u1: f64,
        u2: f64,
        ustride: i32,
        uorder: i32,
        v1: f64,
        v2: f64,
        vstride: i32,
        vorder: i32,
        points: &[f64],
    ) {
        let p = map_points(points, map_len([ustride, vstride], [uorder, vorder], target));
        let ptr = p.map_or(std::ptr::null(), |p| p.as_ptr());
        let g = self.current();
        // SAFETY: as map1_f.
        unsafe { g.Map2d(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, ptr) }
    }
    fn map_grid1_f(&mut self, un: i32, u1: f32, u2: f32) {
        call!(self.MapGrid1f(un, u1, u2))
    }
    fn map_grid2_f(&mut self, un: i32, u1: f32, u2: f32, vn: i32, v1: f32, v2: f32) {
        call!(self.MapGrid2f(un, u1, u2, vn, v1, v2))
    }
    fn eval_coord1_f(&mut self, u: f32) {
        call!(self.EvalCoord1f(u))
    }
    fn eval_coord2_f(&mut self, u: f32, v: f32) {
        call!(self.EvalCoord2f(u, v))
    }
    fn eval_point1(&mut self, i: i32) {
        call!(self.EvalPoint1(i))
    }
    fn eval_point2(&mut self, i: i32, j: i32) {
        call!(self.EvalPoint2(i, j))
    }
    fn eval_mesh1(&mut self, mode: GLenum, i1: i32, i2: i32) {
        call!(self.EvalMesh1(mode, i1, i2))
    }
    fn eval_mesh2(&mut self, mode: GLenum, i1: i32, i2: i32, j1: i32, j2: i32) {
        call!(self.EvalMesh2(mode, i1, i2, j1, j2))
    }
    fn get_map_fv(&mut self, target: GLenum, query: GLenum) -> Vec<f32> {
        let n = self.map_count(target, query);
        let mut v = vec![f32::NAN; n.max(1)];
        let g = self.current();
        // SAFETY: context current; `v` has room for every value the query returns.
        unsafe { g.GetMapfv(target, query, v.as_mut_ptr()) };
        if v[0].is_nan() {
            return Vec::new();
        }
        v.truncate(n);
        v
    }
    fn get_map_iv(&mut self, target: GLenum, query: GLenum) -> Vec<i32> {
        let n = self.map_count(target, query);
        let mut v = vec![i32::MIN; n.max(1)];
        let g = self.current();
        // SAFETY: context current; `v` has room for every value the query returns.
        unsafe { g.GetMapiv(target, query, v.as_mut_ptr()) };
        if v[0] == i32::MIN {
            return Vec::new();
        }
        v.truncate(n);
        v
    }

    // ---- small state completeness (see statemore.rs) -----------------------------------
    fn index_f(&mut self, c: f32) {
        call!(self.Indexf(c))
    }
    fn clear_index(&mut self, c: f32) {
        call!(self.ClearIndex(c))
    }
    fn index_mask(&mut self, mask: u32) {
        call!(self.IndexMask(mask))
    }
    fn index_pointer(&mut self, ty: GLenum, stride: i32, data: ffvk_gl::ArrayData<'_>) {
        self.index_pointer_impl(ty, stride, data)
    }
    fn prioritize_textures(&mut self, n: i32, textures: &[u32], priorities: &[f32]) {
        self.prioritize_impl(n, textures, priorities)
    }
    fn are_textures_resident(&mut self, n: i32, textures: &[u32]) -> bool {
        self.resident_impl(n, textures)
    }
    fn sample_coverage(&mut self, value: f32, invert: bool) {
        call!(self.SampleCoverage(value, u8::from(invert)))
    }
    fn draw_buffers(&mut self, n: i32, bufs: &[GLenum]) {
        self.draw_buffers_impl(n, bufs)
    }
    fn push_client_attrib(&mut self, mask: GLbitfield) {
        self.push_client_impl(mask)
    }
    fn pop_client_attrib(&mut self) {
        self.pop_client_impl()
    }
    // GL_ARB_imaging's colour tables, histogram and minmax: llvmpipe has none (its
    // INVALID_OPERATION is what these record; the arguments do not matter to it).
    fn color_table(&mut self, _: GLenum, _: i32, _: i32, _: GLenum, _: GLenum, _: &[u8]) {
        self.imaging_table_impl("glColorTable")
    }
    fn color_sub_table(&mut self, _: GLenum, _: i32, _: i32, _: GLenum, _: GLenum, _: &[u8]) {
        self.imaging_table_impl("glColorSubTable")
    }
    fn copy_color_table(&mut self, _: GLenum, _: i32, _: i32, _: i32, _: i32) {
        self.imaging_table_impl("glCopyColorTable")
    }
    fn copy_color_sub_table(&mut self, _: GLenum, _: i32, _: i32, _: i32, _: i32) {
        self.imaging_table_impl("glCopyColorSubTable")
    }
    fn color_table_parameter_fv(&mut self, _: GLenum, _: GLenum, _: &[f32]) {
        self.imaging_table_impl("glColorTableParameterfv")
    }
    fn color_table_parameter_iv(&mut self, _: GLenum, _: GLenum, _: &[i32]) {
        self.imaging_table_impl("glColorTableParameteriv")
    }
    fn get_color_table(&mut self, _: GLenum, _: GLenum, _: GLenum) -> Vec<u8> {
        self.imaging_table_impl("glGetColorTable");
        Vec::new()
    }
    fn get_color_table_parameter_fv(&mut self, _: GLenum, _: GLenum) -> Vec<f32> {
        self.imaging_table_impl("glGetColorTableParameterfv");
        Vec::new()
    }
    fn get_color_table_parameter_iv(&mut self, _: GLenum, _: GLenum) -> Vec<i32> {
        self.imaging_table_impl("glGetColorTableParameteriv");
        Vec::new()
    }
    fn histogram(&mut self, _: GLenum, _: i32, _: i32, _: bool) {
        self.imaging_table_impl("glHistogram")
    }
    fn reset_histogram(&mut self, _: GLenum) {
        self.imaging_table_impl("glResetHistogram")
    }
    fn get_histogram(&mut self, _: GLenum, _: bool, _: GLenum, _: GLenum) -> Vec<u8> {
        self.imaging_table_impl("glGetHistogram");
        Vec::new()
    }
    fn get_histogram_parameter_fv(&mut self, _: GLenum, _: GLenum) -> Vec<f32> {
        self.imaging_table_impl("glGetHistogramParameterfv");
        Vec::new()
    }
    fn get_histogram_parameter_iv(&mut self, _: GLenum, _: GLenum) -> Vec<i32> {
        self.imaging_table_impl("glGetHistogramParameteriv");
        Vec::new()
    }
    fn minmax(&mut self, _: GLenum, _: i32, _: bool) {
        self.imaging_table_impl("glMinmax")
    }
    fn reset_minmax(&mut self, _: GLenum) {
        self.imaging_table_impl("glResetMinmax")
    }
    fn get_minmax(&mut self, _: GLenum, _: bool, _: GLenum, _: GLenum) -> Vec<u8> {
        self.imaging_table_impl("glGetMinmax");
        Vec::new()
    }
    fn get_minmax_parameter_fv(&mut self, _: GLenum, _: GLenum) -> Vec<f32> {
        self.imaging_table_impl("glGetMinmaxParameterfv");
        Vec::new()
    }
    fn get_minmax_parameter_iv(&mut self, _: GLenum, _: GLenum) -> Vec<i32> {
        self.imaging_table_impl("glGetMinmaxParameteriv");
        Vec::new()
    }
}

/// Components of a glMap target (0: not one).
fn map_components(target: GLenum) -> usize {
    let t = ffvk_gl::enums::MapTarget::try_from(target).or_else(|_| ffvk_gl::enums::MapTarget::try_from_map2(target));
    t.map_or(0, ffvk_gl::eval::components)
}

/// How many values GL reads for a map (0 where GL refuses the call before reading).
fn map_len(stride: [i32; 2], order: [i32; 2], target: GLenum) -> usize {
    let k = map_components(target);
    let valid = (1..=30).contains(&order[0]) && (1..=30).contains(&order[1]) && stride.iter().all(|&s| s >= 0);
    if k == 0 || !valid {
        return 0;
    }
    (order[0] as usize - 1) * stride[0] as usize + (order[1] as usize - 1) * stride[1] as usize + k
}

/// `points` when it holds `need` values, else None (passed as NULL: GL's INVALID_VALUE
/// where ffvk refuses a short slice the same way; no read past the caller's slice).
fn map_points<T>(points: &[T], need: usize) -> Option<&[T]> {
    (!points.is_empty() && points.len() >= need).then_some(points)
}

impl RefGl {
    /// How many values glGetMap returns for `target` and `query` (from GL's own ORDER).
    fn map_count(&mut self, target: GLenum, query: GLenum) -> usize {
        let mut order = [i32::MIN; 2];
        let g = self.current();
        // SAFETY: context current; ORDER returns at most two integers.
        unsafe { g.GetMapiv(target, c::ORDER, order.as_mut_ptr()) };
        let two = (c::MAP2_COLOR_4..=c::MAP2_VERTEX_4).contains(&target);
        let dims = if two { 2 } else { 1 };
        match query {
            c::ORDER => dims,
            c::DOMAIN => 2 * dims,
            c::COEFF if order[0] > 0 => {
                order[0] as usize * if two { order[1].max(0) as usize } else { 1 } * map_components(target)
            }
            _ => 0,
        }
    }
}
