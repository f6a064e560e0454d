//! The GL-named interface that legacy code (and every conformance scene) is written against.
//!
//! Two implementations exist: ffvk's own context (Vulkan underneath) and the real-GL
//! reference backend (`ffvk-ref`, Mesa llvmpipe through EGL). A scene written once as
//! `fn(&mut dyn Gl)` renders through both, which is how ffvk is judged against real GL.
//!
//! Names follow GL with the `gl` prefix dropped and snake case (`glTexImage2D` →
//! [`Gl::tex_image_2d`]); arguments keep GL's types and raw enum values ([`crate::consts`]),
//! so a port is mostly mechanical. GLU helpers carry a `glu_` prefix.
//!
//! Client memory: GL keeps the *pointer* given to `glVertexPointer` and reads it at draw
//! time. Rust slices cannot outlive the call safely, so the `*_pointer` calls here copy the
//! array they are given; code that rewrites an array between the pointer call and the draw
//! must call the pointer function again. Pixel data is passed as bytes (`&[u8]`) for every
//! `type`; FLOAT data is the native-endian bytes of the `f32`s.

/// GL enum value.
pub type GLenum = u32;

/// Where a vertex array, an index list or an interleaved block lives (GL 1.5).
///
/// GL takes one pointer that is an offset when a buffer object is bound
/// (ARRAY_BUFFER for arrays, ELEMENT_ARRAY_BUFFER for indices) and a client address
/// otherwise; Rust says which it means.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ArrayData<'a> {
    /// Client memory, copied at the call (see the module docs). The array's
    /// `*_ARRAY_BUFFER_BINDING` is 0.
    Client(&'a [u8]),
    /// A byte offset into the buffer bound to ARRAY_BUFFER (for pointer calls, captured
    /// with its binding at the call, as GL does) or ELEMENT_ARRAY_BUFFER (for indices, read
    /// at the draw). With no buffer bound GL would take it as an address; ffvk then draws
    /// nothing from that array and says so.
    Offset(usize),
}
/// GL bit mask.
pub type GLbitfield = u32;

/// The subset of OpenGL 1.x–2.1 (compatibility profile) that ffvk implements.
pub trait Gl {
    // ---- errors and sync -------------------------------------------------------------
    /// glGetError: returns and clears the first recorded error (NO_ERROR when none).
    fn get_error(&mut self) -> GLenum;
    /// glFinish: waits until all issued work is complete.
    fn finish(&mut self);
    /// glFlush.
    fn flush(&mut self);
    /// Size of the framebuffer that draws and reads go to (the bound FBO's or the default
    /// one), where the implementation knows it (ffvk does); no GL error either way.
    fn framebuffer_size(&mut self) -> Option<(u32, u32)> {
        None
    }

    // ---- enables and queries -----------------------------------------------------------
    /// glEnable.
    fn enable(&mut self, cap: GLenum);
    /// glDisable.
    fn disable(&mut self, cap: GLenum);
    /// glIsEnabled.
    fn is_enabled(&mut self, cap: GLenum) -> bool;
    /// glGetIntegerv (as many values as the query returns).
    fn get_integer_v(&mut self, pname: GLenum) -> Vec<i32>;
    /// glGetFloatv.
    fn get_float_v(&mut self, pname: GLenum) -> Vec<f32>;
    /// glPushAttrib.
    fn push_attrib(&mut self, mask: GLbitfield);
    /// glPopAttrib.
    fn pop_attrib(&mut self);

    // ---- framebuffer and raster state --------------------------------------------------
    /// glClearColor.
    fn clear_color(&mut self, r: f32, g: f32, b: f32, a: f32);
    /// glClearDepth.
    fn clear_depth(&mut self, d: f64);
    /// glClear.
    fn clear(&mut self, mask: GLbitfield);
    /// glViewport.
    fn viewport(&mut self, x: i32, y: i32, w: i32, h: i32);
    /// glDepthRange.
    fn depth_range(&mut self, near: f64, far: f64);
    /// glScissor.
    fn scissor(&mut self, x: i32, y: i32, w: i32, h: i32);
    /// glDepthFunc.
    fn depth_func(&mut self, func: GLenum);
    /// glDepthMask.
    fn depth_mask(&mut self, flag: bool);
    /// glColorMask.
    fn color_mask(&mut self, r: bool, g: bool, b: bool, a: bool);
    /// glCullFace.
    fn cull_face(&mut self, mode: GLenum);
    /// glFrontFace.
    fn front_face(&mut self, mode: GLenum);
    /// glShadeModel.
    fn shade_model(&mut self, mode: GLenum);
    /// glProvokingVertex (GL 3.2 / EXT_provoking_vertex). The default does nothing.
    fn provoking_vertex(&mut self, mode: GLenum) {
        let _ = mode;
    }
    /// glBlendFunc.
    fn blend_func(&mut self, sfactor: GLenum, dfactor: GLenum);
    /// glBlendFuncSeparate (GL 1.4). The default does nothing.
    fn blend_func_separate(&mut self, src_rgb: GLenum, dst_rgb: GLenum, src_alpha: GLenum, dst_alpha: GLenum) {
        let _ = (src_rgb, dst_rgb, src_alpha, dst_alpha);
    }
    /// glBlendEquation (GL 1.4). The default does nothing.
    fn blend_equation(&mut self, mode: GLenum) {
        let _ = mode;
    }
    /// glBlendEquationSeparate (GL 2.0). The default does nothing.
    fn blend_equation_separate(&mut self, mode_rgb: GLenum, mode_alpha: GLenum) {
        let _ = (mode_rgb, mode_alpha);
    }
    /// glBlendColor (GL 1.4). The default does nothing.
    fn blend_color(&mut self, r: f32, g: f32, b: f32, a: f32) {
        let _ = (r, g, b, a);
    }
    /// glPolygonOffset (GL 1.1). The default does nothing.
    fn polygon_offset(&mut self, factor: f32, units: f32) {
        let _ = (factor, units);
    }
    /// glStencilFunc. The default forwards to glStencilFuncSeparate(FRONT_AND_BACK, …).
    fn stencil_func(&mut self, func: GLenum, reference: i32, mask: u32) {
        self.stencil_func_separate(crate::consts::FRONT_AND_BACK, func, reference, mask)
    }
    /// glStencilFuncSeparate (GL 2.0). The default does nothing.
    fn stencil_func_separate(&mut self, face: GLenum, func: GLenum, reference: i32, mask: u32) {
        let _ = (face, func, reference, mask);
    }
    /// glStencilOp. The default forwards to glStencilOpSeparate(FRONT_AND_BACK, …).
    fn stencil_op(&mut self, sfail: GLenum, dpfail: GLenum, dppass: GLenum) {
        self.stencil_op_separate(crate::consts::FRONT_AND_BACK, sfail, dpfail, dppass)
    }
    /// glStencilOpSeparate (GL 2.0). The default does nothing.
    fn stencil_op_separate(&mut self, face: GLenum, sfail: GLenum, dpfail: GLenum, dppass: GLenum) {
        let _ = (face, sfail, dpfail, dppass);
    }
    /// glStencilMask. The default forwards to glStencilMaskSeparate(FRONT_AND_BACK, …).
    fn stencil_mask(&mut self, mask: u32) {
        self.stencil_mask_separate(crate::consts::FRONT_AND_BACK, mask)
    }
    /// glStencilMaskSeparate (GL 2.0). The default does nothing.
    fn stencil_mask_separate(&mut self, face: GLenum, mask: u32) {
        let _ = (face, mask);
    }
    /// glClearStencil. The default does nothing.
    fn clear_stencil(&mut self, s: i32) {
        let _ = s;
    }
    /// glActiveStencilFaceEXT (EXT_stencil_two_side): GL_FRONT or GL_BACK, the face
    /// glStencilFunc/Op/Mask set. The default does nothing.
    fn active_stencil_face(&mut self, face: GLenum) {
        let _ = face;
    }
    /// glStencilFuncSeparateATI (ATI_separate_stencil): front and back functions, one
    /// reference and mask for both faces. The default forwards to glStencilFuncSeparate
    /// per face (without the check of both functions first).
    fn stencil_func_separate_ati(&mut self, front: GLenum, back: GLenum, reference: i32, mask: u32) {
        self.stencil_func_separate(crate::consts::FRONT, front, reference, mask);
        self.stencil_func_separate(crate::consts::BACK, back, reference, mask);
    }
    /// glClearAccum. The default does nothing.
    fn clear_accum(&mut self, r: f32, g: f32, b: f32, a: f32) {
        let _ = (r, g, b, a);
    }
    /// glAccum. The default does nothing.
    fn accum(&mut self, op: GLenum, value: f32) {
        let _ = (op, value);
    }
    /// glGenQueries. The default returns nothing.
    fn gen_queries(&mut self, n: i32) -> Vec<u32> {
        let _ = n;
        Vec::new()
    }
    /// glDeleteQueries. The default does nothing.
    fn delete_queries(&mut self, names: &[u32]) {
        let _ = names;
    }
    /// glIsQuery. The default returns false.
    fn is_query(&mut self, name: u32) -> bool {
        let _ = name;
        false
    }
    /// glBeginQuery. The default does nothing.
    fn begin_query(&mut self, target: GLenum, id: u32) {
        let _ = (target, id);
    }
    /// glEndQuery. The default does nothing.
    fn end_query(&mut self, target: GLenum) {
        let _ = target;
    }
    /// glGetQueryiv (0 after an error). The default returns 0.
    fn get_query_iv(&mut self, target: GLenum, pname: GLenum) -> i32 {
        let _ = (target, pname);
        0
    }
    /// glGetQueryObjectiv (0 after an error; results clamped to i32::MAX). The default
    /// returns 0.
    fn get_query_object_iv(&mut self, id: u32, pname: GLenum) -> i32 {
        let _ = (id, pname);
        0
    }
    /// glGetQueryObjectuiv (0 after an error; results clamped to u32::MAX). The default
    /// returns 0.
    fn get_query_object_uiv(&mut self, id: u32, pname: GLenum) -> u32 {
        let _ = (id, pname);
        0
    }
    /// glClipPlane. The default does nothing.
    fn clip_plane(&mut self, plane: GLenum, equation: [f64; 4]) {
        let _ = (plane, equation);
    }
    /// glGetClipPlane. The default returns nothing.
    fn get_clip_plane(&mut self, plane: GLenum) -> Vec<f64> {
        let _ = plane;
        Vec::new()
    }
    /// glLogicOp. The default does nothing.
    fn logic_op(&mut self, op: GLenum) {
        let _ = op;
    }
    /// glDrawBuffer. The default does nothing.
    fn draw_buffer(&mut self, buf: GLenum) {
        let _ = buf;
    }
    /// glReadBuffer. The default does nothing.
    fn read_buffer(&mut self, buf: GLenum) {
        let _ = buf;
    }
    /// glAlphaFunc.
    fn alpha_func(&mut self, func: GLenum, reference: f32);
    /// glPointSize.
    fn point_size(&mut self, size: f32);
    /// glLineWidth.
    fn line_width(&mut self, width: f32);
    /// glPointParameterf (GL 1.4; GL 2.0's POINT_SPRITE_COORD_ORIGIN). The default does nothing.
    fn point_parameter_f(&mut self, pname: GLenum, param: f32) {
        let _ = (pname, param);
    }
    /// glPointParameterfv. The default does nothing.
    fn point_parameter_fv(&mut self, pname: GLenum, params: &[f32]) {
        let _ = (pname, params);
    }
    /// glPointParameteri. The default does nothing.
    fn point_parameter_i(&mut self, pname: GLenum, param: i32) {
        let _ = (pname, param);
    }
    /// glPointParameteriv. The default does nothing.
    fn point_parameter_iv(&mut self, pname: GLenum, params: &[i32]) {
        let _ = (pname, params);
    }
    /// glPolygonStipple: a 32×32 bitmap read under the unpack pixel store (a slice shorter
    /// than it spans is INVALID_OPERATION). The default does nothing.
    fn polygon_stipple(&mut self, mask: &[u8]) {
        let _ = mask;
    }
    /// glGetPolygonStipple: writes the pattern into `out` under the pack pixel store
    /// (bytes outside the bitmap are kept). The default does nothing.
    fn get_polygon_stipple(&mut self, out: &mut [u8]) {
        let _ = out;
    }
    /// glLineStipple (GL 1.0; `factor` is clamped to [1, 256]). The default does nothing.
    fn line_stipple(&mut self, factor: i32, pattern: u16) {
        let _ = (factor, pattern);
    }
    /// glPolygonMode.
    fn polygon_mode(&mut self, face: GLenum, mode: GLenum);
    /// glHint (accepted, no effect on output).
    fn hint(&mut self, target: GLenum, mode: GLenum);

    // ---- transforms --------------------------------------------------------------------
    /// glMatrixMode.
    fn matrix_mode(&mut self, mode: GLenum);
    /// glLoadIdentity.
    fn load_identity(&mut self);
    /// glLoadMatrixf (column-major, as GL).
    fn load_matrix_f(&mut self, m: &[f32; 16]);
    /// glLoadMatrixd.
    fn load_matrix_d(&mut self, m: &[f64; 16]);
    /// glMultMatrixf.
    fn mult_matrix_f(&mut self, m: &[f32; 16]);
    /// glMultMatrixd.
    fn mult_matrix_d(&mut self, m: &[f64; 16]);
    /// glTranslatef.
    fn translate_f(&mut self, x: f32, y: f32, z: f32);
    /// glRotatef (degrees).
    fn rotate_f(&mut self, angle: f32, x: f32, y: f32, z: f32);
    /// glScalef.
    fn scale_f(&mut self, x: f32, y: f32, z: f32);
    /// glFrustum.
    fn frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64);
    /// glOrtho.
    fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64);
    /// glPushMatrix.
    fn push_matrix(&mut self);
    /// glPopMatrix.
    fn pop_matrix(&mut self);
    /// gluPerspective.
    fn glu_perspective(&mut self, fovy: f64, aspect: f64, near: f64, far: f64);
    /// gluLookAt.
    #[allow(clippy::too_many_arguments)]
    fn glu_look_at(&mut self, ex: f64, ey: f64, ez: f64, cx: f64, cy: f64, cz: f64, ux: f64, uy: f64, uz: f64);
    /// gluOrtho2D.
    fn glu_ortho_2d(&mut self, l: f64, r: f64, b: f64, t: f64);

    // ---- immediate mode ----------------------------------------------------------------
    /// glBegin.
    fn begin(&mut self, mode: GLenum);
    /// glEnd.
    fn end(&mut self);
    /// glVertex2f.
    fn vertex2f(&mut self, x: f32, y: f32);
    /// glVertex3f.
    fn vertex3f(&mut self, x: f32, y: f32, z: f32);
    /// glVertex4f.
    fn vertex4f(&mut self, x: f32, y: f32, z: f32, w: f32);
    /// glNormal3f.
    fn normal3f(&mut self, x: f32, y: f32, z: f32);
    /// glEdgeFlag (GL_FALSE hides the edges its vertex starts in polygon mode LINE/POINT).
    /// The default does nothing.
    fn edge_flag(&mut self, flag: bool) {
        let _ = flag;
    }
    /// glColor3f.
    fn color3f(&mut self, r: f32, g: f32, b: f32);
    /// glColor4f.
    fn color4f(&mut self, r: f32, g: f32, b: f32, a: f32);
    /// glColor4ub.
    fn color4ub(&mut self, r: u8, g: u8, b: u8, a: u8);
    /// glTexCoord1f.
    fn tex_coord1f(&mut self, s: f32);
    /// glTexCoord2f.
    fn tex_coord2f(&mut self, s: f32, t: f32);
    /// glTexCoord3f.
    fn tex_coord3f(&mut self, s: f32, t: f32, r: f32);
    /// glTexCoord4f.
    fn tex_coord4f(&mut self, s: f32, t: f32, r: f32, q: f32);
    /// glMultiTexCoord4f (use s,t,0,1 for the 2f form).
    fn multi_tex_coord4f(&mut self, unit: GLenum, s: f32, t: f32, r: f32, q: f32);

    // ---- vertex arrays -----------------------------------------------------------------
    /// glEnableClientState.
    fn enable_client_state(&mut self, array: GLenum);
    /// glDisableClientState.
    fn disable_client_state(&mut self, array: GLenum);
    /// glVertexPointer with FLOAT data (copied, see the module docs); `stride` in bytes.
    fn vertex_pointer(&mut self, size: i32, stride: i32, data: &[f32]);
    /// glNormalPointer with FLOAT data.
    fn normal_pointer(&mut self, stride: i32, data: &[f32]);
    /// glColorPointer with FLOAT data.
    fn color_pointer(&mut self, size: i32, stride: i32, data: &[f32]);
    /// glTexCoordPointer with FLOAT data, for the client-active texture unit.
    fn tex_coord_pointer(&mut self, size: i32, stride: i32, data: &[f32]);
    /// glClientActiveTexture.
    fn client_active_texture(&mut self, unit: GLenum);
    /// glDrawArrays.
    fn draw_arrays(&mut self, mode: GLenum, first: i32, count: i32);
    /// glDrawElements with UNSIGNED_INT indices.
    fn draw_elements_u32(&mut self, mode: GLenum, indices: &[u32]);
    /// glDrawElements with UNSIGNED_SHORT indices.
    fn draw_elements_u16(&mut self, mode: GLenum, indices: &[u16]);

    // ---- display lists -----------------------------------------------------------------
    /// glGenLists.
    fn gen_lists(&mut self, range: i32) -> u32;
    /// glNewList.
    fn new_list(&mut self, list: u32, mode: GLenum);
    /// glEndList.
    fn end_list(&mut self);
    /// glCallList.
    fn call_list(&mut self, list: u32);
    /// glDeleteLists.
    fn delete_lists(&mut self, list: u32, range: i32);
    /// glIsList.
    fn is_list(&mut self, list: u32) -> bool;

    // ---- lighting ----------------------------------------------------------------------
    /// glLightfv (GL_POSITION and GL_SPOT_DIRECTION are transformed by the current modelview).
    fn light_fv(&mut self, light: GLenum, pname: GLenum, params: &[f32]);
    /// glLightf.
    fn light_f(&mut self, light: GLenum, pname: GLenum, param: f32);
    /// glLightModelfv.
    fn light_model_fv(&mut self, pname: GLenum, params: &[f32]);
    /// glLightModeli.
    fn light_model_i(&mut self, pname: GLenum, param: i32);
    /// glMaterialfv.
    fn material_fv(&mut self, face: GLenum, pname: GLenum, params: &[f32]);
    /// glMaterialf.
    fn material_f(&mut self, face: GLenum, pname: GLenum, param: f32);
    /// glColorMaterial.
    fn color_material(&mut self, face: GLenum, mode: GLenum);

    // ---- fog -----------------------------------------------------------------------------
    /// glFogf (as Mesa: the value is the first of four, the others 0).
    fn fog_f(&mut self, pname: GLenum, param: f32) {
        self.fog_fv(pname, &[param, 0.0, 0.0, 0.0])
    }
    /// glFogi.
    fn fog_i(&mut self, pname: GLenum, param: i32) {
        self.fog_f(pname, param as f32)
    }
    /// glFogfv. The default ignores the call (for implementors without fog).
    fn fog_fv(&mut self, pname: GLenum, params: &[f32]) {
        let _ = (pname, params);
    }
    /// glFogiv (GL_FOG_COLOR's integers are normalised). The default converts each integer
    /// as glFogiv does and calls [`Gl::fog_fv`].
    fn fog_iv(&mut self, pname: GLenum, params: &[i32]) {
        let color = pname == crate::consts::FOG_COLOR;
        let p: Vec<f32> = params
            .iter()
            .map(|&i| if color { ((2.0 * i as f64 + 1.0) / 4294967295.0) as f32 } else { i as f32 })
            .collect();
        self.fog_fv(pname, &p)
    }

    // ---- textures ----------------------------------------------------------------------
    /// glGenTextures.
    fn gen_textures(&mut self, n: i32) -> Vec<u32>;
    /// glDeleteTextures.
    fn delete_textures(&mut self, names: &[u32]);
    /// glBindTexture.
    fn bind_texture(&mut self, target: GLenum, name: u32);
    /// glIsTexture.
    fn is_texture(&mut self, name: u32) -> bool;
    /// glActiveTexture.
    fn active_texture(&mut self, unit: GLenum);
    /// glPixelStorei.
    fn pixel_store_i(&mut self, pname: GLenum, param: i32);
    /// glTexImage2D; `pixels` None = undefined contents.
    #[allow(clippy::too_many_arguments)]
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
    );
    /// glTexSubImage2D.
    #[allow(clippy::too_many_arguments)]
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
    );
    /// glCopyTexImage2D from the read framebuffer (lower-left origin).
    #[allow(clippy::too_many_arguments)]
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
    );
    /// glCopyTexSubImage2D.
    #[allow(clippy::too_many_arguments)]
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
    );
    /// glTexImage1D: a GL_TEXTURE_1D level (UNPACK_ROW_LENGTH and UNPACK_SKIP_ROWS do not
    /// apply). The default does nothing.
    #[allow(clippy::too_many_arguments)]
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
        let _ = (target, level, internal_format, width, border, format, ty, pixels);
    }
    /// glTexSubImage1D. The default does nothing.
    #[allow(clippy::too_many_arguments)]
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
        let _ = (target, level, xoffset, width, format, ty, pixels);
    }
    /// glCopyTexImage1D: one row of the read framebuffer. The default does nothing.
    #[allow(clippy::too_many_arguments)]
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
        let _ = (target, level, internal_format, x, y, width, border);
    }
    /// glCopyTexSubImage1D. The default does nothing.
    fn copy_tex_sub_image_1d(&mut self, target: GLenum, level: i32, xoffset: i32, x: i32, y: i32, width: i32) {
        let _ = (target, level, xoffset, x, y, width);
    }
    /// glTexImage3D: a GL_TEXTURE_3D (or PROXY_TEXTURE_3D) level of `depth` images of
    /// `width`×`height`, read with UNPACK_IMAGE_HEIGHT and UNPACK_SKIP_IMAGES. The default
    /// does nothing.
    #[allow(clippy::too_many_arguments)]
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
        let _ = (target, level, internal_format, width, height, depth, border, format, ty, pixels);
    }
    /// glTexSubImage3D. The default does nothing.
    #[allow(clippy::too_many_arguments)]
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
        let _ = (target, level, xoffset, yoffset, zoffset, width, height, depth, format, ty, pixels);
    }
    /// glCopyTexSubImage3D: a rectangle of the read framebuffer into slice `zoffset`. The
    /// default does nothing.
    #[allow(clippy::too_many_arguments)]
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
        let _ = (target, level, xoffset, yoffset, zoffset, x, y, width, height);
    }
    /// glTexParameteri.
    fn tex_parameter_i(&mut self, target: GLenum, pname: GLenum, param: i32);
    /// glTexParameterf.
    fn tex_parameter_f(&mut self, target: GLenum, pname: GLenum, param: f32);
    /// glTexParameterfv (TEXTURE_BORDER_COLOR and scalars).
    fn tex_parameter_fv(&mut self, target: GLenum, pname: GLenum, params: &[f32]);
    /// glTexEnvi.
    fn tex_env_i(&mut self, target: GLenum, pname: GLenum, param: i32);
    /// glTexEnvf.
    fn tex_env_f(&mut self, target: GLenum, pname: GLenum, param: f32);
    /// glTexEnvfv (TEXTURE_ENV_COLOR).
    fn tex_env_fv(&mut self, target: GLenum, pname: GLenum, params: &[f32]);
    /// glTexGeni.
    fn tex_gen_i(&mut self, coord: GLenum, pname: GLenum, param: i32);
    /// glTexGenfv (OBJECT_PLANE, EYE_PLANE).
    fn tex_gen_fv(&mut self, coord: GLenum, pname: GLenum, params: &[f32]);
    /// glGenerateMipmap (GL 3.0 / ARB_framebuffer_object; on Mesa also in compatibility).
    fn generate_mipmap(&mut self, target: GLenum);
    /// gluBuild2DMipmaps; returns GLU's error code (0 on success).
    #[allow(clippy::too_many_arguments)]
    fn glu_build_2d_mipmaps(
        &mut self,
        target: GLenum,
        internal_format: i32,
        width: i32,
        height: i32,
        format: GLenum,
        ty: GLenum,
        data: &[u8],
    ) -> i32;

    // ---- pixels ------------------------------------------------------------------------
    /// glReadPixels into a new vector (rows bottom-first, as GL), honouring PACK_ALIGNMENT.
    #[allow(clippy::too_many_arguments)]
    fn read_pixels(&mut self, x: i32, y: i32, w: i32, h: i32, format: GLenum, ty: GLenum) -> Vec<u8>;
    /// glReadPixels with a PIXEL_PACK_BUFFER bound (GL 2.1 §4.3.2): `offset` is GL's
    /// pointer argument, an offset into the buffer, where the pixels are written (the bytes
    /// the pack layout skips keep their values). Errors as GL's, and INVALID_OPERATION when
    /// the image does not fit the buffer from `offset`, `offset` is not a multiple of the
    /// type's size, or the buffer is mapped. Without a pack buffer bound the pointer would
    /// be client memory: this is then [`Gl::read_pixels`] with its result dropped.
    #[allow(clippy::too_many_arguments)] // glReadPixels' own parameters
    fn read_pixels_to_pack_buffer(&mut self, x: i32, y: i32, w: i32, h: i32, format: GLenum, ty: GLenum, offset: usize);
    /// glRasterPos3f.
    fn raster_pos3f(&mut self, x: f32, y: f32, z: f32);
    /// glWindowPos2i.
    fn window_pos2i(&mut self, x: i32, y: i32);
    /// glDrawPixels.
    fn draw_pixels(&mut self, w: i32, h: i32, format: GLenum, ty: GLenum, pixels: &[u8]);
    /// glBitmap: `bitmap` read under the unpack pixel store (None = NULL: only the raster
    /// position moves; a slice shorter than the bitmap spans is INVALID_OPERATION). The
    /// default does nothing.
    #[allow(clippy::too_many_arguments)] // glBitmap's own parameters
    fn bitmap(&mut self, w: i32, h: i32, xorig: f32, yorig: f32, xmove: f32, ymove: f32, bitmap: Option<&[u8]>) {
        let _ = (w, h, xorig, yorig, xmove, ymove, bitmap);
    }
    /// glPixelZoom. The default does nothing.
    fn pixel_zoom(&mut self, x: f32, y: f32) {
        let _ = (x, y);
    }
    /// glPixelTransferf (glPixelTransferi passes its value as a float). The default does
    /// nothing.
    fn pixel_transfer_f(&mut self, pname: GLenum, param: f32) {
        let _ = (pname, param);
    }
    /// glPixelMapfv with `mapsize` entries of `values` (fewer values than `mapsize` is
    /// INVALID_OPERATION). The default does nothing.
    fn pixel_map_fv(&mut self, map: GLenum, mapsize: i32, values: &[f32]) {
        let _ = (map, mapsize, values);
    }
    /// glPixelMapuiv. The default converts as GL does and calls [`Gl::pixel_map_fv`].
    fn pixel_map_uiv(&mut self, map: GLenum, mapsize: i32, values: &[u32]) {
        self.pixel_map_fv(map, mapsize, &crate::pixelmap::map_from_uint(map, values));
    }
    /// glPixelMapusv. The default converts as GL does and calls [`Gl::pixel_map_fv`].
    fn pixel_map_usv(&mut self, map: GLenum, mapsize: i32, values: &[u16]) {
        self.pixel_map_fv(map, mapsize, &crate::pixelmap::map_from_ushort(map, values));
    }
    /// glGetPixelMapfv: the map's entries (its size is GL_PIXEL_MAP_x_SIZE). The default
    /// returns nothing.
    fn get_pixel_map_fv(&mut self, map: GLenum) -> Vec<f32> {
        let _ = map;
        Vec::new()
    }
    /// glGetPixelMapuiv. The default converts [`Gl::get_pixel_map_fv`] as Mesa does.
    fn get_pixel_map_uiv(&mut self, map: GLenum) -> Vec<u32> {
        crate::pixelmap::map_to_uint(map, &self.get_pixel_map_fv(map))
    }
    /// glGetPixelMapusv. The default converts [`Gl::get_pixel_map_fv`] as Mesa does.
    fn get_pixel_map_usv(&mut self, map: GLenum) -> Vec<u16> {
        crate::pixelmap::map_to_ushort(map, &self.get_pixel_map_fv(map))
    }
    /// glCopyPixels (`ty`: GL_COLOR, GL_DEPTH or GL_STENCIL). The default does nothing.
    fn copy_pixels(&mut self, x: i32, y: i32, w: i32, h: i32, ty: GLenum) {
        let _ = (x, y, w, h, ty);
    }

    // ---- framebuffer objects (ARB/EXT_framebuffer_object) -------------------------------
    /// glGenFramebuffers.
    fn gen_framebuffers(&mut self, n: i32) -> Vec<u32>;
    /// glDeleteFramebuffers.
    fn delete_framebuffers(&mut self, names: &[u32]);
    /// glBindFramebuffer (0 = the default framebuffer).
    fn bind_framebuffer(&mut self, target: GLenum, fb: u32);
    /// glFramebufferTexture2D (TEXTURE_2D or a cube face).
    fn framebuffer_texture_2d(
        &mut self,
        target: GLenum,
        attachment: GLenum,
        textarget: GLenum,
        texture: u32,
        level: i32,
    );
    /// glCheckFramebufferStatus.
    fn check_framebuffer_status(&mut self, target: GLenum) -> GLenum;
    /// glIsFramebuffer.
    fn is_framebuffer(&mut self, fb: u32) -> bool;
    /// glGenRenderbuffers.
    fn gen_renderbuffers(&mut self, n: i32) -> Vec<u32>;
    /// glDeleteRenderbuffers.
    fn delete_renderbuffers(&mut self, names: &[u32]);
    /// glBindRenderbuffer.
    fn bind_renderbuffer(&mut self, target: GLenum, rb: u32);
    /// glRenderbufferStorage.
    fn renderbuffer_storage(&mut self, target: GLenum, internal: GLenum, w: i32, h: i32);
    /// glFramebufferRenderbuffer.
    fn framebuffer_renderbuffer(&mut self, target: GLenum, attachment: GLenum, rbtarget: GLenum, rb: u32);
    /// glIsRenderbuffer.
    fn is_renderbuffer(&mut self, rb: u32) -> bool;
    /// glGetFramebufferAttachmentParameteriv for one value (OBJECT_TYPE, OBJECT_NAME,
    /// TEXTURE_LEVEL, TEXTURE_CUBE_MAP_FACE, TEXTURE_3D_ZOFFSET); None where GL records
    /// an error (it writes nothing then). The default returns None.
    fn get_framebuffer_attachment_parameter_i(
        &mut self,
        target: GLenum,
        attachment: GLenum,
        pname: GLenum,
    ) -> Option<i32> {
        let _ = (target, attachment, pname);
        None
    }
    /// glBlitFramebuffer (GL 3.0 / EXT_framebuffer_blit): `src` and `dst` are
    /// (x0, y0, x1, y1) of the read and draw framebuffers. The default does nothing.
    fn blit_framebuffer(&mut self, src: [i32; 4], dst: [i32; 4], mask: GLbitfield, filter: GLenum) {
        let _ = (src, dst, mask, filter);
    }

    // ---- ffvk extensions: not GL calls (no GL implementation has them) ----
    /// ffvk's PolyCube-Maps texture (not GL; `docs/POLYCUBE.md`): attaches the index
    /// volume `index` to the 2D texture bound to the active unit (`None` detaches it).
    /// While attached, a unit sampling that texture projects its (s, t, r) / q onto the
    /// polycube and samples the texture (the tile atlas) at the cell's tile, with
    /// `textureGrad` from the 3D coordinate's derivatives; texgen, texture matrix, filters
    /// and environment apply as for any 2D texture. ffvk records INVALID_VALUE for a
    /// malformed index, INVALID_OPERATION inside glBegin/glEnd. The default (other GL
    /// implementations) ignores the call.
    fn polycube_image(&mut self, index: Option<&crate::polycube::PolycubeIndex<'_>>) {
        let _ = index;
        static ONCE: std::sync::Once = std::sync::Once::new();
        ONCE.call_once(|| log::warn!("polycube_image: an ffvk extension this GL implementation lacks; ignored"));
    }

    // ---- later additions (default implementations keep older implementors building) ----
    /// glDrawElements with GL's own index `ty` (UNSIGNED_BYTE, UNSIGNED_SHORT or
    /// UNSIGNED_INT) over the raw native-endian index bytes, of which `count` indices are
    /// drawn. The default decodes the three valid types into [`Gl::draw_elements_u32`] and
    /// draws nothing for others; ffvk's context and the reference record GL's errors
    /// (INVALID_VALUE for `count` < 0, INVALID_ENUM for another `ty`).
    fn draw_elements_typed(&mut self, mode: GLenum, count: i32, ty: GLenum, indices: &[u8]) {
        let n = count.max(0) as usize;
        let decoded: Vec<u32> = match ty {
            crate::consts::UNSIGNED_BYTE => indices.iter().map(|&b| u32::from(b)).collect(),
            crate::consts::UNSIGNED_SHORT => {
                indices.chunks_exact(2).map(|c| u32::from(u16::from_ne_bytes([c[0], c[1]]))).collect()
            }
            crate::consts::UNSIGNED_INT => {
                indices.chunks_exact(4).map(|c| u32::from_ne_bytes([c[0], c[1], c[2], c[3]])).collect()
            }
            _ => return,
        };
        self.draw_elements_u32(mode, &decoded[..n.min(decoded.len())]);
    }
    /// glGetTexParameterfv of the object bound to `target` on the active unit: every
    /// sampler parameter (filters, wraps, border colour, LOD range and bias, base/max
    /// level, GENERATE_MIPMAP, PRIORITY, RESIDENT). Empty after an error. The default
    /// returns nothing.
    fn get_tex_parameter_fv(&mut self, target: GLenum, pname: GLenum) -> Vec<f32> {
        let _ = (target, pname);
        Vec::new()
    }
    /// glGetTexParameteriv: as [`Gl::get_tex_parameter_fv`] (reals truncated, the border
    /// colour converted as GL converts colours). The default returns nothing.
    fn get_tex_parameter_iv(&mut self, target: GLenum, pname: GLenum) -> Vec<i32> {
        let _ = (target, pname);
        Vec::new()
    }
    /// glGetTexGenfv of the active unit (TEXTURE_GEN_MODE, OBJECT_PLANE, EYE_PLANE). The
    /// default returns nothing.
    fn get_tex_gen_fv(&mut self, coord: GLenum, pname: GLenum) -> Vec<f32> {
        let _ = (coord, pname);
        Vec::new()
    }
    /// glGetTexGeniv (planes truncated). The default returns nothing.
    fn get_tex_gen_iv(&mut self, coord: GLenum, pname: GLenum) -> Vec<i32> {
        let _ = (coord, pname);
        Vec::new()
    }
    /// glGetTexEnvfv of the active unit: TEXTURE_ENV_MODE, TEXTURE_ENV_COLOR (4 values),
    /// COMBINE_RGB/ALPHA, SOURCEn_RGB/ALPHA, OPERANDn_RGB/ALPHA, RGB_SCALE, ALPHA_SCALE of
    /// TEXTURE_ENV, or TEXTURE_LOD_BIAS of TEXTURE_FILTER_CONTROL; enums as their value.
    /// Empty after an error. The default returns nothing.
    fn get_tex_env_fv(&mut self, target: GLenum, pname: GLenum) -> Vec<f32> {
        let _ = (target, pname);
        Vec::new()
    }
    /// glGetTexEnviv: as [`Gl::get_tex_env_fv`], the colour converted as GL converts
    /// colours to integers. The default returns nothing.
    fn get_tex_env_iv(&mut self, target: GLenum, pname: GLenum) -> Vec<i32> {
        let _ = (target, pname);
        Vec::new()
    }
    /// glGetLightfv: AMBIENT, DIFFUSE, SPECULAR, POSITION (eye space, 4 values),
    /// SPOT_DIRECTION (eye space, 3), SPOT_EXPONENT, SPOT_CUTOFF, the attenuations. Empty
    /// after an error. The default returns nothing.
    fn get_light_fv(&mut self, light: GLenum, pname: GLenum) -> Vec<f32> {
        let _ = (light, pname);
        Vec::new()
    }
    /// glGetLightiv: as [`Gl::get_light_fv`], colours converted as GL converts colours to
    /// integers. The default returns nothing.
    fn get_light_iv(&mut self, light: GLenum, pname: GLenum) -> Vec<i32> {
        let _ = (light, pname);
        Vec::new()
    }
    /// glGetMaterialfv of FRONT or BACK: AMBIENT, DIFFUSE, SPECULAR, EMISSION, SHININESS,
    /// COLOR_INDEXES. Empty after an error. The default returns nothing.
    fn get_material_fv(&mut self, face: GLenum, pname: GLenum) -> Vec<f32> {
        let _ = (face, pname);
        Vec::new()
    }
    /// glGetMaterialiv: as [`Gl::get_material_fv`] with GL's integer conversions. The
    /// default returns nothing.
    fn get_material_iv(&mut self, face: GLenum, pname: GLenum) -> Vec<i32> {
        let _ = (face, pname);
        Vec::new()
    }
    /// glGetTexLevelParameteriv for one value (TEXTURE_WIDTH, TEXTURE_HEIGHT,
    /// TEXTURE_INTERNAL_FORMAT, TEXTURE_BORDER), proxy targets included. The default
    /// returns 0.
    fn get_tex_level_parameter_i(&mut self, target: GLenum, level: i32, pname: GLenum) -> i32 {
        let _ = (target, level, pname);
        0
    }

    /// glCompressedTexImage2D: `data.len()` is imageSize (S3TC DXT1/3/5 and unsigned
    /// RGTC1/2, decoded into the texture's storage). The default does nothing.
    #[allow(clippy::too_many_arguments)]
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
        let _ = (target, level, internal_format, width, height, border, data);
    }
    /// glCompressedTexImage1D: `data.len()` is imageSize. No format ffvk decodes has a 1D
    /// form (nor has one on llvmpipe): GL's errors only. The default does nothing.
    fn compressed_tex_image_1d(
        &mut self,
        target: GLenum,
        level: i32,
        internal: GLenum,
        w: i32,
        border: i32,
        data: &[u8],
    ) {
        let _ = (target, level, internal, w, border, data);
    }
    /// glCompressedTexSubImage1D: `data.len()` is imageSize; GL's errors only. The default
    /// does nothing.
    fn compressed_tex_sub_image_1d(&mut self, target: GLenum, level: i32, x: i32, w: i32, format: GLenum, data: &[u8]) {
        let _ = (target, level, x, w, format, data);
    }
    /// glCompressedTexImage3D: `data.len()` is imageSize. S3TC and RGTC have no 3D form in
    /// a GL 2.1 context (as on llvmpipe): GL's errors only. The default does nothing.
    #[allow(clippy::too_many_arguments)]
    fn compressed_tex_image_3d(
        &mut self,
        target: GLenum,
        level: i32,
        internal: GLenum,
        size: (i32, i32, i32),
        border: i32,
        data: &[u8],
    ) {
        let _ = (target, level, internal, size, border, data);
    }
    /// glCompressedTexSubImage3D: `data.len()` is imageSize; GL's errors only. The default
    /// does nothing.
    #[allow(clippy::too_many_arguments)]
    fn compressed_tex_sub_image_3d(
        &mut self,
        target: GLenum,
        level: i32,
        offset: (i32, i32, i32),
        size: (i32, i32, i32),
        format: GLenum,
        data: &[u8],
    ) {
        let _ = (target, level, offset, size, format, data);
    }
    /// glCompressedTexSubImage2D: `data.len()` is imageSize. The default does nothing.
    #[allow(clippy::too_many_arguments)]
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
        let _ = (target, level, xoffset, yoffset, width, height, format, data);
    }
    // ---- GL 1.5 buffer objects (defaults: no buffers) -----------------------------------
    /// glGenBuffers.
    fn gen_buffers(&mut self, n: i32) -> Vec<u32> {
        let _ = n;
        Vec::new()
    }
    /// glDeleteBuffers (unbinds each from every binding point and vertex array).
    fn delete_buffers(&mut self, names: &[u32]) {
        let _ = names;
    }
    /// glIsBuffer (true once a name has been bound).
    fn is_buffer(&mut self, name: u32) -> bool {
        let _ = name;
        false
    }
    /// glBindBuffer (ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER, PIXEL_PACK_BUFFER,
    /// PIXEL_UNPACK_BUFFER).
    fn bind_buffer(&mut self, target: GLenum, buffer: u32) {
        let _ = (target, buffer);
    }
    /// glBufferData; `data` None = undefined contents; `size` bytes of `data` are used.
    fn buffer_data(&mut self, target: GLenum, size: isize, data: Option<&[u8]>, usage: GLenum) {
        let _ = (target, size, data, usage);
    }
    /// glBufferSubData.
    fn buffer_sub_data(&mut self, target: GLenum, offset: isize, data: &[u8]) {
        let _ = (target, offset, data);
    }
    /// glGetBufferSubData: `size` bytes from `offset` (empty on error).
    fn get_buffer_sub_data(&mut self, target: GLenum, offset: isize, size: isize) -> Vec<u8> {
        let _ = (target, offset, size);
        Vec::new()
    }
    /// glMapBuffer, copy-in/copy-out: the store's bytes as a copy (None on error); what the
    /// program changes in it reaches the buffer through [`Gl::unmap_buffer`].
    fn map_buffer(&mut self, target: GLenum, access: GLenum) -> Option<Vec<u8>> {
        let _ = (target, access);
        None
    }
    /// glUnmapBuffer: `written` = the mapping's bytes after the program's writes (ignored
    /// for READ_ONLY maps; None = nothing written). Returns GL's result.
    fn unmap_buffer(&mut self, target: GLenum, written: Option<&[u8]>) -> bool {
        let _ = (target, written);
        false
    }
    /// glGetBufferParameteriv (BUFFER_SIZE, BUFFER_USAGE, BUFFER_ACCESS, BUFFER_MAPPED).
    fn get_buffer_parameter_i(&mut self, target: GLenum, pname: GLenum) -> i32 {
        let _ = (target, pname);
        0
    }

    // ---- vertex arrays of every type (GL 1.1–1.5) --------------------------------------
    /// glVertexPointer of any GL type (SHORT, INT, FLOAT, DOUBLE), from client bytes or
    /// an ARRAY_BUFFER offset. The default takes FLOAT client arrays only.
    fn vertex_pointer_data(&mut self, size: i32, ty: GLenum, stride: i32, data: ArrayData<'_>) {
        if let (crate::consts::FLOAT, ArrayData::Client(b)) = (ty, data) {
            self.vertex_pointer(size, stride, &floats(b))
        }
    }
    /// glNormalPointer of any GL type (BYTE, SHORT, INT normalised; FLOAT, DOUBLE).
    fn normal_pointer_data(&mut self, ty: GLenum, stride: i32, data: ArrayData<'_>) {
        if let (crate::consts::FLOAT, ArrayData::Client(b)) = (ty, data) {
            self.normal_pointer(stride, &floats(b))
        }
    }
    /// glColorPointer of any GL type (integers normalised).
    fn color_pointer_data(&mut self, size: i32, ty: GLenum, stride: i32, data: ArrayData<'_>) {
        if let (crate::consts::FLOAT, ArrayData::Client(b)) = (ty, data) {
            self.color_pointer(size, stride, &floats(b))
        }
    }
    /// glTexCoordPointer of any GL type (SHORT, INT, FLOAT, DOUBLE), client-active unit.
    fn tex_coord_pointer_data(&mut self, size: i32, ty: GLenum, stride: i32, data: ArrayData<'_>) {
        if let (crate::consts::FLOAT, ArrayData::Client(b)) = (ty, data) {
            self.tex_coord_pointer(size, stride, &floats(b))
        }
    }
    /// glInterleavedArrays (the 14 formats of GL 2.1 table 2.5). The default does nothing.
    fn interleaved_arrays(&mut self, format: GLenum, stride: i32, data: ArrayData<'_>) {
        let _ = (format, stride, data);
    }
    /// glArrayElement: element `i` of every enabled array, vertex last (inside glBegin/glEnd).
    fn array_element(&mut self, i: i32) {
        let _ = i;
    }
    /// glDrawElements with indices from client bytes or an ELEMENT_ARRAY_BUFFER offset. The
    /// default handles client bytes through [`Gl::draw_elements_typed`].
    fn draw_elements_data(&mut self, mode: GLenum, count: i32, ty: GLenum, indices: ArrayData<'_>) {
        if let ArrayData::Client(b) = indices {
            self.draw_elements_typed(mode, count, ty, b)
        }
    }
    /// glDrawRangeElements (GL 1.2): INVALID_VALUE when `end` < `start`, then as
    /// glDrawElements.
    fn draw_range_elements(
        &mut self,
        mode: GLenum,
        start: u32,
        end: u32,
        count: i32,
        ty: GLenum,
        indices: ArrayData<'_>,
    ) {
        let _ = (start, end);
        self.draw_elements_data(mode, count, ty, indices)
    }
    /// glMultiDrawArrays (GL 1.4): `first.len().min(count.len())` draws.
    fn multi_draw_arrays(&mut self, mode: GLenum, first: &[i32], count: &[i32]) {
        for (&f, &c) in first.iter().zip(count) {
            self.draw_arrays(mode, f, c)
        }
    }
    /// glMultiDrawElements (GL 1.4): one draw per `count` / `indices` pair.
    fn multi_draw_elements(&mut self, mode: GLenum, count: &[i32], ty: GLenum, indices: &[ArrayData<'_>]) {
        for (&c, &i) in count.iter().zip(indices) {
            self.draw_elements_data(mode, c, ty, i)
        }
    }
    /// glMultiModeDrawArraysIBM (IBM_multimode_draw_arrays; `modes` already read with the
    /// call's mode stride): draw i is glDrawArrays(modes\[i\], first\[i\], count\[i\]),
    /// made only where count\[i\] > 0 (as Mesa: a non-positive count is no error), so
    /// display lists compile the draws themselves.
    fn multi_mode_draw_arrays(&mut self, modes: &[GLenum], first: &[i32], count: &[i32]) {
        for ((&m, &f), &c) in modes.iter().zip(first).zip(count) {
            if c > 0 {
                self.draw_arrays(m, f, c)
            }
        }
    }
    /// glMultiModeDrawElementsIBM: draw i is glDrawElements(modes\[i\], count\[i\], ty,
    /// indices\[i\]), made only where count\[i\] > 0 (as Mesa).
    fn multi_mode_draw_elements(&mut self, modes: &[GLenum], count: &[i32], ty: GLenum, indices: &[ArrayData<'_>]) {
        for ((&m, &c), &i) in modes.iter().zip(count).zip(indices) {
            if c > 0 {
                self.draw_elements_data(m, c, ty, i)
            }
        }
    }
    /// glGetPointerv for the `*_ARRAY_POINTER` pnames: the offset of an array that reads a
    /// buffer object (or 0 when never set); None for a copied client array (ffvk keeps no
    /// program address) or an unknown pname (INVALID_ENUM).
    fn get_pointer_v(&mut self, pname: GLenum) -> Option<usize> {
        let _ = pname;
        None
    }

    // ---- selection and feedback (GL 2.1 §5.2–5.3) -------------------------------------
    /// glRenderMode: switches between RENDER, SELECT and FEEDBACK; returns the hit records
    /// (SELECT) or values (FEEDBACK) written since the previous switch, -1 when the buffer
    /// overflowed, 0 when leaving RENDER (and on error). The default does nothing.
    fn render_mode(&mut self, mode: GLenum) -> i32 {
        let _ = mode;
        0
    }
    /// glSelectBuffer: the context owns the `size`-entry buffer; its contents after the
    /// next glRenderMode are [`Gl::selection_buffer_data`]. The default does nothing.
    fn select_buffer(&mut self, size: i32) {
        let _ = size;
    }
    /// glFeedbackBuffer (`ty`: GL_2D, 3D, 3D_COLOR, 3D_COLOR_TEXTURE, 4D_COLOR_TEXTURE): the
    /// context owns the buffer; see [`Gl::feedback_buffer_data`]. The default does nothing.
    fn feedback_buffer(&mut self, size: i32, ty: GLenum) {
        let _ = (size, ty);
    }
    /// glInitNames. The default does nothing.
    fn init_names(&mut self) {}
    /// glLoadName. The default does nothing.
    fn load_name(&mut self, name: u32) {
        let _ = name;
    }
    /// glPushName. The default does nothing.
    fn push_name(&mut self, name: u32) {
        let _ = name;
    }
    /// glPopName. The default does nothing.
    fn pop_name(&mut self) {}
    /// glPassThrough. The default does nothing.
    fn pass_through(&mut self, token: f32) {
        let _ = token;
    }
    /// The selection buffer's values written during the last SELECT period (what a C
    /// program finds in its glSelectBuffer memory after glRenderMode). The default: none.
    fn selection_buffer_data(&mut self) -> Vec<u32> {
        Vec::new()
    }
    /// The feedback buffer's values written during the last FEEDBACK period. The default:
    /// none.
    fn feedback_buffer_data(&mut self) -> Vec<f32> {
        Vec::new()
    }

    // ---- lists, rectangles, strings and queries ----------------------------------------
    /// glRectf: the polygon (x1,y1) (x2,y1) (x2,y2) (x1,y2) at z = 0 (GL 2.1 §2.11).
    fn rect_f(&mut self, x1: f32, y1: f32, x2: f32, y2: f32) {
        self.begin(crate::consts::POLYGON);
        self.vertex2f(x1, y1);
        self.vertex2f(x2, y1);
        self.vertex2f(x2, y2);
        self.vertex2f(x1, y2);
        self.end();
    }
    /// glRectd (glRects/glRecti convert exactly).
    fn rect_d(&mut self, x1: f64, y1: f64, x2: f64, y2: f64) {
        self.rect_f(x1 as f32, y1 as f32, x2 as f32, y2 as f32)
    }
    /// glCallLists: `n` names of type `ty` (BYTE … FLOAT, 2_BYTES, 3_BYTES, 4_BYTES) from
    /// `lists`, each offset by glListBase. The default calls [`Gl::call_list`] (base 0).
    fn call_lists(&mut self, n: i32, ty: GLenum, lists: &[u8]) {
        let Ok(t) = crate::enums::ListNameType::try_from(ty) else { return };
        for l in t.decode(n.max(0) as usize, lists) {
            self.call_list(l)
        }
    }
    /// glListBase. The default does nothing.
    fn list_base(&mut self, base: u32) {
        let _ = base;
    }
    /// glGetString (VENDOR, RENDERER, VERSION, EXTENSIONS, SHADING_LANGUAGE_VERSION);
    /// None on error.
    fn get_string(&mut self, name: GLenum) -> Option<String> {
        let _ = name;
        None
    }
    /// glGetBooleanv (GL 2.1 §6.1.2: a value is TRUE when non-zero). The default converts
    /// [`Gl::get_float_v`].
    fn get_boolean_v(&mut self, pname: GLenum) -> Vec<bool> {
        self.get_float_v(pname).into_iter().map(|v| v != 0.0).collect()
    }
    /// glGetDoublev. The default widens [`Gl::get_float_v`].
    fn get_double_v(&mut self, pname: GLenum) -> Vec<f64> {
        self.get_float_v(pname).into_iter().map(f64::from).collect()
    }

    // Evaluators (GL 2.1 §5.1; `eval.rs`, `evalcoord.rs`).
    /// glMap1f: `order` control points of `target`'s components, `stride` floats apart
    /// (an empty slice is GL's NULL). The default does nothing.
    fn map1_f(&mut self, target: GLenum, u1: f32, u2: f32, stride: i32, order: i32, points: &[f32]) {
        let _ = (target, u1, u2, stride, order, points);
    }
    /// glMap1d (GL converts the values to floats). The default converts and calls
    /// [`Gl::map1_f`].
    fn map1_d(&mut self, target: GLenum, u1: f64, u2: f64, stride: i32, order: i32, points: &[f64]) {
        let p: Vec<f32> = points.iter().map(|&v| v as f32).collect();
        self.map1_f(target, u1 as f32, u2 as f32, stride, order, &p)
    }
    /// glMap2f: `uorder`×`vorder` control points, point (i, j) at `i·ustride + j·vstride`.
    /// The default does nothing.
    #[allow(clippy::too_many_arguments)]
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
        let _ = (target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
    }
    /// glMap2d. The default converts and calls [`Gl::map2_f`].
    #[allow(clippy::too_many_arguments)]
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
        let p: Vec<f32> = points.iter().map(|&v| v as f32).collect();
        let (u1, u2, v1, v2) = (u1 as f32, u2 as f32, v1 as f32, v2 as f32);
        self.map2_f(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, &p)
    }
    /// glMapGrid1f (glMapGrid1d converts). The default does nothing.
    fn map_grid1_f(&mut self, un: i32, u1: f32, u2: f32) {
        let _ = (un, u1, u2);
    }
    /// glMapGrid2f (glMapGrid2d converts). The default does nothing.
    fn map_grid2_f(&mut self, un: i32, u1: f32, u2: f32, vn: i32, v1: f32, v2: f32) {
        let _ = (un, u1, u2, vn, v1, v2);
    }
    /// glEvalCoord1f (the d and v forms convert). The default does nothing.
    fn eval_coord1_f(&mut self, u: f32) {
        let _ = u;
    }
    /// glEvalCoord2f (the d and v forms convert). The default does nothing.
    fn eval_coord2_f(&mut self, u: f32, v: f32) {
        let _ = (u, v);
    }
    /// glEvalPoint1. The default does nothing.
    fn eval_point1(&mut self, i: i32) {
        let _ = i;
    }
    /// glEvalPoint2. The default does nothing.
    fn eval_point2(&mut self, i: i32, j: i32) {
        let _ = (i, j);
    }
    /// glEvalMesh1 (POINT, LINE). The default does nothing.
    fn eval_mesh1(&mut self, mode: GLenum, i1: i32, i2: i32) {
        let _ = (mode, i1, i2);
    }
    /// glEvalMesh2 (POINT, LINE, FILL). The default does nothing.
    fn eval_mesh2(&mut self, mode: GLenum, i1: i32, i2: i32, j1: i32, j2: i32) {
        let _ = (mode, i1, i2, j1, j2);
    }
    /// glGetMapfv (COEFF, ORDER, DOMAIN; glGetMapdv widens); empty on error. The default
    /// returns nothing.
    fn get_map_fv(&mut self, target: GLenum, query: GLenum) -> Vec<f32> {
        let _ = (target, query);
        Vec::new()
    }
    /// glGetMapiv (COEFF and DOMAIN rounded); empty on error. The default returns nothing.
    fn get_map_iv(&mut self, target: GLenum, query: GLenum) -> Vec<i32> {
        let _ = (target, query);
        Vec::new()
    }
    // ---- small state completeness (colour index, positions, residency, ...) ------------
    /// glIndexf (glIndexd/i/s/ub and the vector forms convert to float): CURRENT_INDEX.
    /// State only in an RGBA context. The default does nothing.
    fn index_f(&mut self, c: f32) {
        let _ = c;
    }
    /// glClearIndex: INDEX_CLEAR_VALUE (state only in RGBA). The default does nothing.
    fn clear_index(&mut self, c: f32) {
        let _ = c;
    }
    /// glIndexMask: INDEX_WRITEMASK (state only in RGBA). The default does nothing.
    fn index_mask(&mut self, mask: u32) {
        let _ = mask;
    }
    /// glIndexPointer (UNSIGNED_BYTE, SHORT, INT, FLOAT, DOUBLE): the INDEX_ARRAY's type,
    /// stride and data; nothing reads it in RGBA mode. The default does nothing.
    fn index_pointer(&mut self, ty: GLenum, stride: i32, data: ArrayData<'_>) {
        let _ = (ty, stride, data);
    }
    /// glRasterPos4f (the other glRasterPos4 forms convert). The default takes x/w, y/w,
    /// z/w through [`Gl::raster_pos3f`].
    fn raster_pos4f(&mut self, x: f32, y: f32, z: f32, w: f32) {
        self.raster_pos3f(x / w, y / w, z / w)
    }
    /// glWindowPos3f (the other glWindowPos3 forms convert): z is clamped to [0, 1] and
    /// mapped through the depth range. The default drops z.
    fn window_pos3f(&mut self, x: f32, y: f32, z: f32) {
        let _ = z;
        self.window_pos2i(x.round() as i32, y.round() as i32)
    }
    /// glPrioritizeTextures: the first `n` names' TEXTURE_PRIORITY. The default does nothing.
    fn prioritize_textures(&mut self, n: i32, textures: &[u32], priorities: &[f32]) {
        let _ = (n, textures, priorities);
    }
    /// glAreTexturesResident over the first `n` names: TRUE when all are resident (the
    /// residences array is then left as it is). The default answers TRUE.
    fn are_textures_resident(&mut self, n: i32, textures: &[u32]) -> bool {
        let _ = (n, textures);
        true
    }
    /// glSampleCoverage: SAMPLE_COVERAGE_VALUE (clamped) and SAMPLE_COVERAGE_INVERT. The
    /// default does nothing.
    fn sample_coverage(&mut self, value: f32, invert: bool) {
        let _ = (value, invert);
    }
    /// glDrawBuffers over the first `n` of `bufs`. The default takes n = 1 as glDrawBuffer.
    fn draw_buffers(&mut self, n: i32, bufs: &[GLenum]) {
        if let (1, Some(&b)) = (n, bufs.first()) {
            self.draw_buffer(b)
        }
    }
    /// glPushClientAttrib (CLIENT_PIXEL_STORE_BIT, CLIENT_VERTEX_ARRAY_BIT); executed at
    /// once, never compiled into lists. The default does nothing.
    fn push_client_attrib(&mut self, mask: GLbitfield) {
        let _ = mask;
    }
    /// glPopClientAttrib. The default does nothing.
    fn pop_client_attrib(&mut self) {}
    // ---- convolution (GL_ARB_imaging, GL 2.1 §3.6.3) ------------------------------------
    /// glConvolutionFilter1D: the CONVOLUTION_1D filter from `width` client pixels
    /// (unpacked by the unpack state). The default does nothing.
    fn convolution_filter_1d(
        &mut self,
        target: GLenum,
        internal: GLenum,
        width: i32,
        format: GLenum,
        ty: GLenum,
        data: &[u8],
    ) {
        let _ = (target, internal, width, format, ty, data);
    }
    /// glConvolutionFilter2D: the CONVOLUTION_2D filter from `width`×`height` client
    /// pixels. The default does nothing.
    #[allow(clippy::too_many_arguments)]
    fn convolution_filter_2d(
        &mut self,
        target: GLenum,
        internal: GLenum,
        width: i32,
        height: i32,
        format: GLenum,
        ty: GLenum,
        data: &[u8],
    ) {
        let _ = (target, internal, width, height, format, ty, data);
    }
    /// glSeparableFilter2D: the SEPARABLE_2D filter from a `width`-pixel row image and a
    /// `height`-pixel column image. The default does nothing.
    #[allow(clippy::too_many_arguments)]
    fn separable_filter_2d(
        &mut self,
        target: GLenum,
        internal: GLenum,
        width: i32,
        height: i32,
        format: GLenum,
        ty: GLenum,
        row: &[u8],
        column: &[u8],
    ) {
        let _ = (target, internal, width, height, format, ty, row, column);
    }
    /// glCopyConvolutionFilter1D: the CONVOLUTION_1D filter from the read buffer. The
    /// default does nothing.
    fn copy_convolution_filter_1d(&mut self, target: GLenum, internal: GLenum, x: i32, y: i32, width: i32) {
        let _ = (target, internal, x, y, width);
    }
    /// glCopyConvolutionFilter2D: the CONVOLUTION_2D filter from the read buffer. The
    /// default does nothing.
    fn copy_convolution_filter_2d(
        &mut self,
        target: GLenum,
        internal: GLenum,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
    ) {
        let _ = (target, internal, x, y, width, height);
    }
    /// glConvolutionParameterf (glConvolutionParameteri passes its value as a float):
    /// CONVOLUTION_BORDER_MODE. The default does nothing.
    fn convolution_parameter_f(&mut self, target: GLenum, pname: GLenum, param: f32) {
        let _ = (target, pname, param);
    }
    /// glConvolutionParameterfv (glConvolutionParameteriv converts with
    /// `imaging::convolution::params_from_int`). The default does nothing.
    fn convolution_parameter_fv(&mut self, target: GLenum, pname: GLenum, params: &[f32]) {
        let _ = (target, pname, params);
    }
    /// glGetConvolutionFilter: the CONVOLUTION_1D/2D filter packed by the pack state.
    /// The default returns nothing.
    fn get_convolution_filter(&mut self, target: GLenum, format: GLenum, ty: GLenum) -> Vec<u8> {
        let _ = (target, format, ty);
        Vec::new()
    }
    /// glGetSeparableFilter: the SEPARABLE_2D row and column images. The default returns
    /// nothing.
    fn get_separable_filter(&mut self, target: GLenum, format: GLenum, ty: GLenum) -> (Vec<u8>, Vec<u8>) {
        let _ = (target, format, ty);
        (Vec::new(), Vec::new())
    }
    /// glGetConvolutionParameterfv (glGetConvolutionParameteriv converts with
    /// `imaging::convolution::params_to_int`). The default returns nothing.
    fn get_convolution_parameter_fv(&mut self, target: GLenum, pname: GLenum) -> Vec<f32> {
        let _ = (target, pname);
        Vec::new()
    }
    // ---- GL_ARB_imaging: colour tables, histogram, minmax (`imaging/`) -----------------
    /// glColorTable: `width` entries of `table` (format/type/unpack state as glDrawPixels).
    /// The default does nothing.
    fn color_table(&mut self, target: GLenum, internal: i32, width: i32, format: GLenum, ty: GLenum, table: &[u8]) {
        let _ = (target, internal, width, format, ty, table);
    }
    /// glColorSubTable: entries `start..start + count`. The default does nothing.
    fn color_sub_table(&mut self, target: GLenum, start: i32, count: i32, format: GLenum, ty: GLenum, data: &[u8]) {
        let _ = (target, start, count, format, ty, data);
    }
    /// glCopyColorTable from the read buffer's row `y`. The default does nothing.
    fn copy_color_table(&mut self, target: GLenum, internal: i32, x: i32, y: i32, width: i32) {
        let _ = (target, internal, x, y, width);
    }
    /// glCopyColorSubTable. The default does nothing.
    fn copy_color_sub_table(&mut self, target: GLenum, start: i32, x: i32, y: i32, width: i32) {
        let _ = (target, start, x, y, width);
    }
    /// glColorTableParameterfv (COLOR_TABLE_SCALE, COLOR_TABLE_BIAS: 4 values). The default
    /// does nothing.
    fn color_table_parameter_fv(&mut self, target: GLenum, pname: GLenum, params: &[f32]) {
        let _ = (target, pname, params);
    }
    /// glColorTableParameteriv. The default converts each value to float and calls
    /// [`Gl::color_table_parameter_fv`].
    fn color_table_parameter_iv(&mut self, target: GLenum, pname: GLenum, params: &[i32]) {
        let v: Vec<f32> = params.iter().map(|&x| x as f32).collect();
        self.color_table_parameter_fv(target, pname, &v);
    }
    /// glGetColorTable: the table packed under the pack state. The default returns nothing.
    fn get_color_table(&mut self, target: GLenum, format: GLenum, ty: GLenum) -> Vec<u8> {
        let _ = (target, format, ty);
        Vec::new()
    }
    /// glGetColorTableParameterfv. The default returns nothing.
    fn get_color_table_parameter_fv(&mut self, target: GLenum, pname: GLenum) -> Vec<f32> {
        let _ = (target, pname);
        Vec::new()
    }
    /// glGetColorTableParameteriv. The default rounds [`Gl::get_color_table_parameter_fv`].
    fn get_color_table_parameter_iv(&mut self, target: GLenum, pname: GLenum) -> Vec<i32> {
        self.get_color_table_parameter_fv(target, pname).into_iter().map(|v| v.round() as i32).collect()
    }
    /// glHistogram. The default does nothing.
    fn histogram(&mut self, target: GLenum, width: i32, internal: i32, sink: bool) {
        let _ = (target, width, internal, sink);
    }
    /// glResetHistogram. The default does nothing.
    fn reset_histogram(&mut self, target: GLenum) {
        let _ = target;
    }
    /// glGetHistogram: the counters packed under the pack state (`reset` zeroes them
    /// afterwards). The default returns nothing.
    fn get_histogram(&mut self, target: GLenum, reset: bool, format: GLenum, ty: GLenum) -> Vec<u8> {
        let _ = (target, reset, format, ty);
        Vec::new()
    }
    /// glGetHistogramParameterfv. The default returns nothing.
    fn get_histogram_parameter_fv(&mut self, target: GLenum, pname: GLenum) -> Vec<f32> {
        let _ = (target, pname);
        Vec::new()
    }
    /// glGetHistogramParameteriv. The default rounds [`Gl::get_histogram_parameter_fv`].
    fn get_histogram_parameter_iv(&mut self, target: GLenum, pname: GLenum) -> Vec<i32> {
        self.get_histogram_parameter_fv(target, pname).into_iter().map(|v| v.round() as i32).collect()
    }
    /// glMinmax. The default does nothing.
    fn minmax(&mut self, target: GLenum, internal: i32, sink: bool) {
        let _ = (target, internal, sink);
    }
    /// glResetMinmax. The default does nothing.
    fn reset_minmax(&mut self, target: GLenum) {
        let _ = target;
    }
    /// glGetMinmax: the minimum and maximum groups packed under the pack state. The
    /// default returns nothing.
    fn get_minmax(&mut self, target: GLenum, reset: bool, format: GLenum, ty: GLenum) -> Vec<u8> {
        let _ = (target, reset, format, ty);
        Vec::new()
    }
    /// glGetMinmaxParameterfv. The default returns nothing.
    fn get_minmax_parameter_fv(&mut self, target: GLenum, pname: GLenum) -> Vec<f32> {
        let _ = (target, pname);
        Vec::new()
    }
    /// glGetMinmaxParameteriv. The default rounds [`Gl::get_minmax_parameter_fv`].
    fn get_minmax_parameter_iv(&mut self, target: GLenum, pname: GLenum) -> Vec<i32> {
        self.get_minmax_parameter_fv(target, pname).into_iter().map(|v| v.round() as i32).collect()
    }
    // ---- secondary colour and fog coordinates (GL 1.4) --------------------------------
    /// glSecondaryColor3f (CURRENT_SECONDARY_COLOR; integer forms normalise as glColor).
    /// The default does nothing.
    fn secondary_color3f(&mut self, r: f32, g: f32, b: f32) {
        let _ = (r, g, b);
    }
    /// glSecondaryColorPointer of any GL type (integers normalised), from client bytes or
    /// an ARRAY_BUFFER offset. The default does nothing.
    fn secondary_color_pointer_data(&mut self, size: i32, ty: GLenum, stride: i32, data: ArrayData<'_>) {
        let _ = (size, ty, stride, data);
    }
    /// glFogCoordf (CURRENT_FOG_COORDINATE). The default does nothing.
    fn fog_coord_f(&mut self, coord: f32) {
        let _ = coord;
    }
    /// glFogCoordPointer (FLOAT or DOUBLE), from client bytes or an ARRAY_BUFFER offset.
    /// The default does nothing.
    fn fog_coord_pointer_data(&mut self, ty: GLenum, stride: i32, data: ArrayData<'_>) {
        let _ = (ty, stride, data);
    }
    /// glEdgeFlagPointer (one GLboolean byte per element), from client bytes or an
    /// ARRAY_BUFFER offset. The default does nothing.
    fn edge_flag_pointer_data(&mut self, stride: i32, data: ArrayData<'_>) {
        let _ = (stride, data);
    }
    // ---- texture and buffer queries and maps (ARB_map_buffer_range, glGetTexImage) -----
    /// glMapBufferRange, copy-in/copy-out like [`Gl::map_buffer`]: a copy of the range's
    /// bytes (None on error); [`Gl::unmap_buffer`] writes the program's copy back at the
    /// range's offset when `access` has MAP_WRITE_BIT. The default maps nothing.
    fn map_buffer_range(
        &mut self,
        target: GLenum,
        offset: isize,
        length: isize,
        access: GLbitfield,
    ) -> Option<Vec<u8>> {
        let _ = (target, offset, length, access);
        None
    }
    /// glFlushMappedBufferRange: `[offset, offset + length)` of the mapping (relative to its
    /// start) reaches the store now; `mapping` = the program's copy of the whole mapping.
    /// The default does nothing.
    fn flush_mapped_buffer_range(&mut self, target: GLenum, offset: isize, length: isize, mapping: Option<&[u8]>) {
        let _ = (target, offset, length, mapping);
    }
    /// glGetTexImage: the level image of `target` (a 1D/2D/3D target or a cube face)
    /// packed with the PACK_* state into a new vector (empty on error or without an
    /// image), as glReadPixels returns it. With a PIXEL_PACK_BUFFER bound, `offset` is
    /// GL's pointer argument: the image is written into the buffer there and nothing is
    /// returned (`offset` is ignored otherwise). The default returns nothing.
    fn get_tex_image(&mut self, target: GLenum, level: i32, format: GLenum, ty: GLenum, offset: usize) -> Vec<u8> {
        let _ = (target, level, format, ty, offset);
        Vec::new()
    }
    /// glTexStorage1D (ARB_texture_storage): `levels` levels of `width`, immutable. The
    /// default does nothing.
    fn tex_storage_1d(&mut self, target: GLenum, levels: i32, internal_format: GLenum, width: i32) {
        let _ = (target, levels, internal_format, width);
    }
    /// glTexStorage2D (2D and cube-map targets). The default does nothing.
    fn tex_storage_2d(&mut self, target: GLenum, levels: i32, internal_format: GLenum, width: i32, height: i32) {
        let _ = (target, levels, internal_format, width, height);
    }
    /// glTexStorage3D. The default does nothing.
    fn tex_storage_3d(
        &mut self,
        target: GLenum,
        levels: i32,
        internal_format: GLenum,
        width: i32,
        height: i32,
        depth: i32,
    ) {
        let _ = (target, levels, internal_format, width, height, depth);
    }
    // ---- sampler objects (GL 3.3 / ARB_sampler_objects) --------------------------------
    /// glGenSamplers. The default returns no names.
    fn gen_samplers(&mut self, n: i32) -> Vec<u32> {
        let _ = n;
        Vec::new()
    }
    /// glDeleteSamplers. The default does nothing.
    fn delete_samplers(&mut self, names: &[u32]) {
        let _ = names;
    }
    /// glIsSampler. The default answers false.
    fn is_sampler(&mut self, name: u32) -> bool {
        let _ = name;
        false
    }
    /// glBindSampler: `sampler` (0 = none) on texture unit `unit`. The default does nothing.
    fn bind_sampler(&mut self, unit: u32, sampler: u32) {
        let _ = (unit, sampler);
    }
    /// glSamplerParameteri. The default does nothing.
    fn sampler_parameter_i(&mut self, sampler: u32, pname: GLenum, param: i32) {
        let _ = (sampler, pname, param);
    }
    /// glSamplerParameterf. The default does nothing.
    fn sampler_parameter_f(&mut self, sampler: u32, pname: GLenum, param: f32) {
        let _ = (sampler, pname, param);
    }
    /// glSamplerParameteriv. The default does nothing.
    fn sampler_parameter_iv(&mut self, sampler: u32, pname: GLenum, params: &[i32]) {
        let _ = (sampler, pname, params);
    }
    /// glSamplerParameterfv. The default does nothing.
    fn sampler_parameter_fv(&mut self, sampler: u32, pname: GLenum, params: &[f32]) {
        let _ = (sampler, pname, params);
    }
    /// glGetSamplerParameteriv. The default returns nothing.
    fn get_sampler_parameter_iv(&mut self, sampler: u32, pname: GLenum) -> Vec<i32> {
        let _ = (sampler, pname);
        Vec::new()
    }
    /// glGetSamplerParameterfv. The default returns nothing.
    fn get_sampler_parameter_fv(&mut self, sampler: u32, pname: GLenum) -> Vec<f32> {
        let _ = (sampler, pname);
        Vec::new()
    }
}

/// Native-endian bytes as floats (the default pointer bodies' FLOAT path).
fn floats(b: &[u8]) -> Vec<f32> {
    b.chunks_exact(4).map(|c| f32::from_ne_bytes([c[0], c[1], c[2], c[3]])).collect()
}
