//! The typed face of ffvk's GL: [`TypedGl`], an extension of [`Gl`] whose methods take
//! the closed enums of [`crate::enums`] (re-exported here), the same types the state holds.
//!
//! [`Gl`] keeps GL's raw `GLenum` arguments so legacy code ports line by line, and it
//! validates every call at run time (a wrong token records `INVALID_ENUM`, like
//! glGetError reports it). New code can use this module instead: each argument type here
//! admits only tokens the call accepts, so the enum class of GL errors cannot be written.
//! Combinations GL rejects are ruled out by the types too: sphere-map texgen exists only
//! for S and T ([`StCoord`]), reflection/normal maps only for S, T and R ([`StrCoord`]),
//! wrap modes only for S, T and R, lights and texture units only in range.
//!
//! The typed calls are thin: each forwards to the facade method with the matching GL
//! name, so state, display-list recording and the error model are exactly the facade's.
//! What types cannot express is still checked at run time by the facade: call order
//! (`INVALID_OPERATION` between `begin_mode` and `end`), image sizes and data length in
//! [`TypedGl::tex_image`], and a texture name already bound to the other target.
//!
//! Coverage: every [`Gl`] method that takes a `GLenum` or `GLbitfield` has a typed form
//! here, except glGetIntegerv/glGetFloatv (their query names are an open family with
//! per-name result shapes); `tests/typed_coverage.rs` fails when a new enum-taking `Gl`
//! method has none. Calls with one typed method per parameter split GL's `pname`
//! (glTexParameteri → [`TypedGl::set_min_filter`], [`TypedGl::set_wrap`], ...;
//! glLightModeli → [`TypedGl::light_model_two_side`], ...). Variants use GL's words in
//! Rust case (`GL_LINEAR_MIPMAP_LINEAR` → `LinearMipmapLinear`, `GL_COLOR_BUFFER_BIT` →
//! `ClearMask::COLOR_BUFFER_BIT`); where a name is spelt out, GL's spelling works too
//! ([`CompareFunc::Lequal`] is [`CompareFunc::LessEqual`]).
//!
//! ```
//! use ffvk_gl::consts as gl;
//! use ffvk_gl::typed::{Capability, Coord, MinFilter, PrimitiveMode, StCoord, TexGen, TextureTarget, TypedGl};
//! use ffvk_gl::Gl;
//!
//! // Legacy code, as ported onto the GL-named facade.
//! fn legacy(g: &mut dyn Gl) {
//!     g.enable(gl::TEXTURE_2D);
//!     g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR_MIPMAP_LINEAR as i32);
//!     g.tex_gen_i(gl::S, gl::TEXTURE_GEN_MODE, gl::SPHERE_MAP as i32);
//!     g.enable(gl::TEXTURE_GEN_S);
//!     g.begin(gl::TRIANGLES);
//! }
//!
//! // The same calls, typed: a misspelt token or `SPHERE_MAP` on R no longer compiles.
//! fn typed(g: &mut dyn Gl) {
//!     g.enable_cap(Capability::Texture2D);
//!     g.set_min_filter(TextureTarget::Tex2D, MinFilter::LinearMipmapLinear);
//!     g.set_tex_gen(TexGen::sphere_map(StCoord::S));
//!     g.enable_cap(Capability::TextureGen(Coord::S));
//!     g.begin_mode(PrimitiveMode::Triangles);
//! }
//! # let _ = (legacy as fn(&mut dyn Gl), typed as fn(&mut dyn Gl));
//! ```

pub use crate::enums::*;
/// The one model of a texture object's sampler state (GL 2.1 table 6.19), the same
/// struct the context stores: [`TexParams::new`] is GL's initial state.
pub use crate::texture::TexParams as SamplerParams;

use crate::consts as gl;
use crate::texture::TexParams;
use crate::{GLenum, Gl};

/// Every GL enum fits in an `i32` (they are all below 2³¹), and the integer forms of
/// glTexParameter/glTexEnv/glTexGen take their enum argument as `GLint`.
const fn int(e: GLenum) -> i32 {
    e as i32
}

/// Image sizes are `u32` here but `GLsizei` in glTexImage2D; saturating keeps an absurd
/// size an INVALID_VALUE from the facade instead of wrapping into a different size.
fn size_param(size: u32) -> i32 {
    i32::try_from(size).unwrap_or(i32::MAX)
}

/// The typed face of [`Gl`]: the same calls with enum arguments, for every `Gl`
/// (including `dyn Gl`) through a blanket implementation.
///
/// Each method forwards to the facade call named in its docs. With these argument types
/// the facade never records INVALID_ENUM; the run-time errors that remain are noted per
/// method (and every call records INVALID_OPERATION between `begin_mode` and `end`).
pub trait TypedGl: Gl {
    /// glBegin.
    fn begin_mode(&mut self, mode: PrimitiveMode) {
        self.begin(mode.gl());
    }

    /// glMatrixMode.
    fn set_matrix_mode(&mut self, mode: MatrixMode) {
        self.matrix_mode(mode.gl());
    }

    /// glEnable.
    fn enable_cap(&mut self, cap: Capability) {
        self.enable(cap.gl());
    }

    /// glDisable.
    fn disable_cap(&mut self, cap: Capability) {
        self.disable(cap.gl());
    }

    /// glIsEnabled.
    fn is_cap_enabled(&mut self, cap: Capability) -> bool {
        self.is_enabled(cap.gl())
    }

    /// glBindTexture. INVALID_OPERATION remains when `name` already names a texture of
    /// the other target.
    fn bind_tex(&mut self, target: TextureTarget, name: u32) {
        self.bind_texture(target.gl(), name);
    }

    /// glTexParameteri(target, GL_TEXTURE_MIN_FILTER, filter) on the bound object.
    fn set_min_filter(&mut self, target: TextureTarget, filter: MinFilter) {
        self.tex_parameter_i(target.gl(), gl::TEXTURE_MIN_FILTER, int(filter.gl()));
    }

    /// glTexParameteri(target, GL_TEXTURE_MAG_FILTER, filter) on the bound object.
    fn set_mag_filter(&mut self, target: TextureTarget, filter: MagFilter) {
        self.tex_parameter_i(target.gl(), gl::TEXTURE_MAG_FILTER, int(filter.gl()));
    }

    /// glTexParameteri(target, GL_TEXTURE_WRAP_S/T/R, wrap): Q has no wrap mode, so the
    /// coordinate is a [`StrCoord`].
    fn set_wrap(&mut self, target: TextureTarget, coord: StrCoord, wrap: Wrap) {
        self.tex_parameter_i(target.gl(), coord.wrap_pname(), int(wrap.gl()));
    }

    /// glTexParameterfv(target, GL_TEXTURE_BORDER_COLOR, rgba) (GL clamps it to [0, 1]).
    fn set_border_color(&mut self, target: TextureTarget, rgba: [f32; 4]) {
        self.tex_parameter_fv(target.gl(), gl::TEXTURE_BORDER_COLOR, &rgba);
    }

    /// Sets every sampler parameter of the object bound to `target` to `params`, one
    /// glTexParameter call each, so afterwards the object's sampler state is exactly
    /// `params` whatever it was before.
    fn apply_sampler_params(&mut self, target: TextureTarget, params: &TexParams) {
        let t = target.gl();
        self.set_min_filter(target, params.min_filter);
        self.set_mag_filter(target, params.mag_filter);
        for (coord, wrap) in StrCoord::ALL.iter().zip(params.wrap) {
            self.set_wrap(target, *coord, wrap);
        }
        self.set_border_color(target, params.border);
        self.tex_parameter_f(t, gl::TEXTURE_MIN_LOD, params.min_lod);
        self.tex_parameter_f(t, gl::TEXTURE_MAX_LOD, params.max_lod);
        self.tex_parameter_i(t, gl::TEXTURE_BASE_LEVEL, params.base_level);
        self.tex_parameter_i(t, gl::TEXTURE_MAX_LEVEL, params.max_level);
        self.tex_parameter_f(t, gl::TEXTURE_LOD_BIAS, params.lod_bias);
        self.tex_parameter_i(t, gl::GENERATE_MIPMAP, params.generate_mipmap as i32);
    }

    /// glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, on) on the active unit.
    fn set_coord_replace(&mut self, on: bool) {
        self.tex_env_i(crate::points::POINT_SPRITE, crate::points::COORD_REPLACE, on as i32);
    }

    /// glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode) on the active unit.
    fn set_env_mode(&mut self, mode: EnvMode) {
        self.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, int(mode.gl()));
    }

    /// glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, rgba) on the active unit (GL
    /// clamps it to [0, 1]).
    fn set_env_color(&mut self, rgba: [f32; 4]) {
        self.tex_env_fv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, &rgba);
    }

    /// glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, f) on the active unit (used when the mode
    /// is [`EnvMode::Combine`]).
    fn set_combine_rgb(&mut self, f: CombineFunc) {
        self.tex_env_i(gl::TEXTURE_ENV, gl::COMBINE_RGB, int(f.gl()));
    }

    /// glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, f) (a DOT3 function records
    /// INVALID_ENUM: they are RGB only).
    fn set_combine_alpha(&mut self, f: CombineFunc) {
        self.tex_env_i(gl::TEXTURE_ENV, gl::COMBINE_ALPHA, int(f.gl()));
    }

    /// glTexEnvi(GL_TEXTURE_ENV, GL_SOURCEn_RGB / GL_OPERANDn_RGB) of one RGB argument.
    fn set_combine_rgb_arg(&mut self, arg: CombineArg, source: CombineSource, operand: CombineOperand) {
        self.tex_env_i(gl::TEXTURE_ENV, gl::SOURCE0_RGB + arg.index(), int(source.gl()));
        self.tex_env_i(gl::TEXTURE_ENV, gl::OPERAND0_RGB + arg.index(), int(operand.gl()));
    }

    /// glTexEnvi(GL_TEXTURE_ENV, GL_SOURCEn_ALPHA / GL_OPERANDn_ALPHA) of one alpha
    /// argument (a COLOR operand records INVALID_ENUM).
    fn set_combine_alpha_arg(&mut self, arg: CombineArg, source: CombineSource, operand: CombineOperand) {
        self.tex_env_i(gl::TEXTURE_ENV, gl::SOURCE0_ALPHA + arg.index(), int(source.gl()));
        self.tex_env_i(gl::TEXTURE_ENV, gl::OPERAND0_ALPHA + arg.index(), int(operand.gl()));
    }

    /// glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE / GL_ALPHA_SCALE).
    fn set_combine_scale(&mut self, rgb: CombineScale, alpha: CombineScale) {
        self.tex_env_f(gl::TEXTURE_ENV, gl::RGB_SCALE, rgb.value());
        self.tex_env_f(gl::TEXTURE_ENV, gl::ALPHA_SCALE, alpha.value());
    }

    /// glGetTexParameterfv of the object bound to `target` on the active unit.
    fn tex_parameter_value(&mut self, target: TextureTarget, pname: TexParam) -> Vec<f32> {
        self.get_tex_parameter_fv(target.gl(), pname.gl())
    }

    /// glGetTexParameteriv of the object bound to `target` on the active unit.
    fn tex_parameter_ints(&mut self, target: TextureTarget, pname: TexParam) -> Vec<i32> {
        self.get_tex_parameter_iv(target.gl(), pname.gl())
    }

    /// glGetTexGenfv of the active unit.
    fn tex_gen_value(&mut self, coord: Coord, pname: TexGenParam) -> Vec<f32> {
        self.get_tex_gen_fv(coord.gl(), pname.gl())
    }

    /// glGetTexGeniv of the active unit.
    fn tex_gen_ints(&mut self, coord: Coord, pname: TexGenParam) -> Vec<i32> {
        self.get_tex_gen_iv(coord.gl(), pname.gl())
    }

    /// glGetTexEnvfv(GL_TEXTURE_ENV, pname) of the active unit.
    fn tex_env_value(&mut self, pname: TexEnvParam) -> Vec<f32> {
        self.get_tex_env_fv(gl::TEXTURE_ENV, pname.gl())
    }

    /// glGetTexEnviv(GL_TEXTURE_ENV, pname) of the active unit.
    fn tex_env_ints(&mut self, pname: TexEnvParam) -> Vec<i32> {
        self.get_tex_env_iv(gl::TEXTURE_ENV, pname.gl())
    }

    /// glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, bias): the active unit's
    /// LOD bias, added to each bound object's own.
    fn set_unit_lod_bias(&mut self, bias: f32) {
        self.tex_env_f(gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS, bias);
    }

    /// glGetTexGeniv(coord, GL_TEXTURE_GEN_MODE) of the active unit.
    fn tex_gen_mode_value(&mut self, coord: Coord) -> Option<TexGenMode> {
        let v = self.get_tex_gen_iv(coord.gl(), gl::TEXTURE_GEN_MODE);
        v.first().and_then(|&m| TexGenMode::try_from(m as GLenum).ok())
    }

    /// glTexGeni(coord, GL_TEXTURE_GEN_MODE, mode) on the active unit. Generation also
    /// needs [`Capability::TextureGen`] enabled.
    fn set_tex_gen(&mut self, gen: TexGen) {
        self.tex_gen_i(gen.coord().gl(), gl::TEXTURE_GEN_MODE, int(gen.mode().gl()));
    }

    /// glTexGenfv(coord, GL_EYE_PLANE, plane) on the active unit; GL transforms the plane
    /// by the inverse of the modelview current at this call.
    fn set_eye_plane(&mut self, coord: Coord, plane: [f32; 4]) {
        self.tex_gen_fv(coord.gl(), gl::EYE_PLANE, &plane);
    }

    /// glTexGenfv(coord, GL_OBJECT_PLANE, plane) on the active unit.
    fn set_object_plane(&mut self, coord: Coord, plane: [f32; 4]) {
        self.tex_gen_fv(coord.gl(), gl::OBJECT_PLANE, &plane);
    }

    /// glActiveTexture.
    fn active_unit(&mut self, unit: TextureUnit) {
        self.active_texture(unit.gl());
    }

    /// glTexImage2D with no border (`pixels` None = undefined contents). INVALID_VALUE
    /// remains for a level or size past ffvk's limits, or a cube face that is not square;
    /// INVALID_OPERATION for `pixels` shorter than the image under the unpack state.
    #[allow(clippy::too_many_arguments)]
    fn tex_image(
        &mut self,
        target: ImageTarget,
        level: u8,
        internal: InternalFormat,
        width: u32,
        height: u32,
        format: PixelFormat,
        ty: PixelType,
        pixels: Option<&[u8]>,
    ) {
        self.tex_image_2d(
            target.gl(),
            i32::from(level),
            int(internal.gl()),
            size_param(width),
            size_param(height),
            0,
            format.gl(),
            ty.gl(),
            pixels,
        );
    }

    /// glDepthFunc.
    fn depth(&mut self, func: CompareFunc) {
        self.depth_func(func.gl());
    }

    /// glBlendFunc.
    fn blend(&mut self, src: BlendFactor, dst: BlendFactor) {
        self.blend_func(src.gl(), dst.gl());
    }

    /// glBlendFuncSeparate.
    fn blend_separate(
        &mut self,
        src_rgb: BlendFactor,
        dst_rgb: BlendFactor,
        src_alpha: BlendFactor,
        dst_alpha: BlendFactor,
    ) {
        self.blend_func_separate(src_rgb.gl(), dst_rgb.gl(), src_alpha.gl(), dst_alpha.gl());
    }

    /// glBlendEquation.
    fn blend_eq(&mut self, mode: BlendEquation) {
        self.blend_equation(mode.gl());
    }

    /// glBlendEquationSeparate.
    fn blend_eq_separate(&mut self, rgb: BlendEquation, alpha: BlendEquation) {
        self.blend_equation_separate(rgb.gl(), alpha.gl());
    }

    /// glStencilFunc.
    fn stencil(&mut self, func: CompareFunc, reference: i32, mask: u32) {
        self.stencil_func(func.gl(), reference, mask);
    }

    /// glStencilFuncSeparate.
    fn stencil_separate(&mut self, face: Face, func: CompareFunc, reference: i32, mask: u32) {
        self.stencil_func_separate(face.gl(), func.gl(), reference, mask);
    }

    /// glStencilOp.
    fn stencil_ops(&mut self, sfail: StencilOp, dpfail: StencilOp, dppass: StencilOp) {
        self.stencil_op(sfail.gl(), dpfail.gl(), dppass.gl());
    }

    /// glStencilOpSeparate.
    fn stencil_ops_separate(&mut self, face: Face, sfail: StencilOp, dpfail: StencilOp, dppass: StencilOp) {
        self.stencil_op_separate(face.gl(), sfail.gl(), dpfail.gl(), dppass.gl());
    }

    /// glStencilMaskSeparate.
    fn stencil_mask_face(&mut self, face: Face, mask: u32) {
        self.stencil_mask_separate(face.gl(), mask);
    }

    /// glActiveStencilFaceEXT (FRONT or BACK; FRONT_AND_BACK is INVALID_ENUM).
    fn active_stencil_face_of(&mut self, face: Face) {
        self.active_stencil_face(face.gl());
    }

    /// glStencilFuncSeparateATI.
    fn stencil_separate_ati(&mut self, front: CompareFunc, back: CompareFunc, reference: i32, mask: u32) {
        self.stencil_func_separate_ati(front.gl(), back.gl(), reference, mask);
    }

    /// glClipPlane.
    fn set_clip_plane(&mut self, plane: crate::clip::ClipPlaneId, equation: [f64; 4]) {
        self.clip_plane(plane.gl(), equation);
    }

    /// glGetClipPlane.
    fn clip_plane_of(&mut self, plane: crate::clip::ClipPlaneId) -> Vec<f64> {
        self.get_clip_plane(plane.gl())
    }

    /// glAccum.
    fn accum_op(&mut self, op: crate::enums::AccumOp, value: f32) {
        self.accum(op.gl(), value);
    }
    /// glBeginQuery.
    fn begin_query_of(&mut self, target: crate::enums::QueryTarget, id: u32) {
        self.begin_query(target.gl(), id);
    }
    /// glEndQuery.
    fn end_query_of(&mut self, target: crate::enums::QueryTarget) {
        self.end_query(target.gl());
    }
    /// glGetQueryiv.
    fn query_param(&mut self, target: crate::enums::QueryTarget, pname: crate::enums::QueryParam) -> i32 {
        self.get_query_iv(target.gl(), pname.gl())
    }
    /// glGetQueryObjectiv.
    fn query_object_i(&mut self, id: u32, pname: crate::enums::QueryObjectParam) -> i32 {
        self.get_query_object_iv(id, pname.gl())
    }
    /// glGetQueryObjectuiv.
    fn query_object_u(&mut self, id: u32, pname: crate::enums::QueryObjectParam) -> u32 {
        self.get_query_object_uiv(id, pname.gl())
    }
    /// glLogicOp.
    fn logic(&mut self, op: LogicOp) {
        self.logic_op(op.gl());
    }

    /// glDrawBuffer.
    fn draw_to(&mut self, buf: ColorBuffer) {
        self.draw_buffer(buf.gl());
    }

    /// glReadBuffer.
    fn read_from(&mut self, buf: ColorBuffer) {
        self.read_buffer(buf.gl());
    }

    /// glCullFace.
    fn cull(&mut self, face: Face) {
        self.cull_face(face.gl());
    }

    /// glFrontFace.
    fn front(&mut self, winding: FrontFace) {
        self.front_face(winding.gl());
    }

    /// glShadeModel.
    fn shade(&mut self, model: ShadeModel) {
        self.shade_model(model.gl());
    }

    /// glProvokingVertex.
    fn provoking(&mut self, convention: ProvokingConvention) {
        self.provoking_vertex(convention.gl());
    }
    /// glAlphaFunc.
    fn alpha(&mut self, func: CompareFunc, reference: f32) {
        self.alpha_func(func.gl(), reference);
    }

    /// glPolygonMode.
    fn polygon(&mut self, face: Face, mode: PolygonMode) {
        self.polygon_mode(face.gl(), mode.gl());
    }

    /// glHint (accepted, no effect on output).
    fn set_hint(&mut self, target: HintTarget, mode: HintMode) {
        self.hint(target.gl(), mode.gl());
    }

    /// glClear. INVALID_FRAMEBUFFER_OPERATION remains for an incomplete framebuffer.
    fn clear_buffers(&mut self, mask: ClearMask) {
        self.clear(mask.gl());
    }

    /// glPushAttrib. STACK_OVERFLOW remains when the attribute stack is full.
    fn push_attribs(&mut self, mask: AttribMask) {
        self.push_attrib(mask.gl());
    }

    /// glMultiTexCoord4f.
    fn multi_tex_coord(&mut self, unit: TextureUnit, strq: [f32; 4]) {
        let [s, t, r, q] = strq;
        self.multi_tex_coord4f(unit.gl(), s, t, r, q);
    }

    /// glEnableClientState.
    fn enable_array(&mut self, array: ClientArray) {
        self.enable_client_state(array.gl());
    }

    /// glDisableClientState.
    fn disable_array(&mut self, array: ClientArray) {
        self.disable_client_state(array.gl());
    }

    /// glClientActiveTexture.
    fn client_active_unit(&mut self, unit: TextureUnit) {
        self.client_active_texture(unit.gl());
    }

    /// glDrawArrays. INVALID_VALUE remains for a negative `count`.
    fn draw_arrays_mode(&mut self, mode: PrimitiveMode, first: i32, count: i32) {
        self.draw_arrays(mode.gl(), first, count);
    }

    /// glDrawElements with UNSIGNED_INT indices.
    fn draw_elements_u32_mode(&mut self, mode: PrimitiveMode, indices: &[u32]) {
        self.draw_elements_u32(mode.gl(), indices);
    }

    /// glDrawElements with UNSIGNED_SHORT indices.
    fn draw_elements_u16_mode(&mut self, mode: PrimitiveMode, indices: &[u16]) {
        self.draw_elements_u16(mode.gl(), indices);
    }

    /// glDrawElements over raw native-endian index bytes of type `ty`.
    fn draw_elements_of(&mut self, mode: PrimitiveMode, count: i32, ty: IndexType, indices: &[u8]) {
        self.draw_elements_typed(mode.gl(), count, ty.gl(), indices);
    }

    /// glNewList. INVALID_VALUE remains for list 0, INVALID_OPERATION inside a list.
    fn new_list_mode(&mut self, list: u32, mode: ListMode) {
        self.new_list(list, mode.gl());
    }

    /// glLightfv for a four-component parameter.
    fn light_vec(&mut self, light: LightId, pname: LightVecParam, value: [f32; 4]) {
        self.light_fv(light.gl(), pname.gl(), &value);
    }

    /// glLightfv(light, GL_SPOT_DIRECTION, dir), transformed by the current modelview.
    fn light_spot_direction(&mut self, light: LightId, dir: [f32; 3]) {
        self.light_fv(light.gl(), gl::SPOT_DIRECTION, &dir);
    }

    /// glLightf. INVALID_VALUE remains for a value outside the parameter's range.
    fn light_scalar(&mut self, light: LightId, pname: LightScalarParam, value: f32) {
        self.light_f(light.gl(), pname.gl(), value);
    }

    /// glGetLightfv for a four-component parameter (POSITION in eye space).
    fn light_vec_value(&mut self, light: LightId, pname: LightVecParam) -> Vec<f32> {
        self.get_light_fv(light.gl(), pname.gl())
    }

    /// glGetLightiv for a four-component parameter (colours scaled to the integer range).
    fn light_vec_ints(&mut self, light: LightId, pname: LightVecParam) -> Vec<i32> {
        self.get_light_iv(light.gl(), pname.gl())
    }

    /// glGetLightfv(light, GL_SPOT_DIRECTION) in eye space.
    fn light_spot_direction_value(&mut self, light: LightId) -> Vec<f32> {
        self.get_light_fv(light.gl(), gl::SPOT_DIRECTION)
    }

    /// glGetLightfv for a scalar parameter (`None` after an error).
    fn light_scalar_value(&mut self, light: LightId, pname: LightScalarParam) -> Option<f32> {
        self.get_light_fv(light.gl(), pname.gl()).first().copied()
    }

    /// glLightModelfv(GL_LIGHT_MODEL_AMBIENT, rgba).
    fn light_model_ambient(&mut self, rgba: [f32; 4]) {
        self.light_model_fv(gl::LIGHT_MODEL_AMBIENT, &rgba);
    }

    /// glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, on).
    fn light_model_local_viewer(&mut self, on: bool) {
        self.light_model_i(gl::LIGHT_MODEL_LOCAL_VIEWER, i32::from(on));
    }

    /// glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, on).
    fn light_model_two_side(&mut self, on: bool) {
        self.light_model_i(gl::LIGHT_MODEL_TWO_SIDE, i32::from(on));
    }

    /// glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, control).
    fn light_model_color_control(&mut self, control: ColorControl) {
        self.light_model_i(gl::LIGHT_MODEL_COLOR_CONTROL, int(control.gl()));
    }

    /// glFogi(GL_FOG_MODE, mode).
    fn fog_mode(&mut self, mode: FogMode) {
        self.fog_i(gl::FOG_MODE, int(mode.gl()));
    }

    /// glFogi(GL_FOG_COORDINATE_SOURCE, source).
    fn fog_coord_source(&mut self, source: FogCoordSource) {
        self.fog_i(gl::FOG_COORDINATE_SOURCE, int(source.gl()));
    }

    /// glPointParameterf(GL_POINT_SIZE_MIN, min) and (GL_POINT_SIZE_MAX, max).
    fn point_size_clamp(&mut self, min: f32, max: f32) {
        self.point_parameter_f(crate::points::POINT_SIZE_MIN, min);
        self.point_parameter_f(crate::points::POINT_SIZE_MAX, max);
    }

    /// glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, [a, b, c]).
    fn point_attenuation(&mut self, abc: [f32; 3]) {
        self.point_parameter_fv(crate::points::POINT_DISTANCE_ATTENUATION, &abc);
    }

    /// glPointParameteriv(GL_POINT_DISTANCE_ATTENUATION, [a, b, c]).
    fn point_attenuation_i(&mut self, abc: [i32; 3]) {
        self.point_parameter_iv(crate::points::POINT_DISTANCE_ATTENUATION, &abc);
    }

    /// glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, origin).
    fn point_sprite_origin(&mut self, origin: SpriteOrigin) {
        self.point_parameter_i(crate::points::POINT_SPRITE_COORD_ORIGIN, int(origin.gl()));
    }

    /// glFogf(GL_FOG_DENSITY, density) (negative: INVALID_VALUE).
    fn fog_density(&mut self, density: f32) {
        self.fog_f(gl::FOG_DENSITY, density);
    }

    /// glFogf(GL_FOG_START, start) and glFogf(GL_FOG_END, end).
    fn fog_range(&mut self, start: f32, end: f32) {
        self.fog_f(gl::FOG_START, start);
        self.fog_f(gl::FOG_END, end);
    }

    /// glFogfv(GL_FOG_COLOR, rgba).
    fn fog_color(&mut self, rgba: [f32; 4]) {
        self.fog_fv(gl::FOG_COLOR, &rgba);
    }

    /// glFogiv(GL_FOG_COLOR, rgba) (integers normalised as GL does).
    fn fog_color_i(&mut self, rgba: [i32; 4]) {
        self.fog_iv(gl::FOG_COLOR, &rgba);
    }

    /// glMaterialfv for a colour parameter.
    fn material_color(&mut self, face: Face, pname: MaterialColor, rgba: [f32; 4]) {
        self.material_fv(face.gl(), pname.gl(), &rgba);
    }

    /// glMaterialf(face, GL_SHININESS, value). INVALID_VALUE remains outside 0–128.
    fn material_shininess(&mut self, face: Face, value: f32) {
        self.material_f(face.gl(), gl::SHININESS, value);
    }

    /// glGetMaterialfv for a colour parameter. `Face::FrontAndBack` and
    /// `AmbientAndDiffuse` remain INVALID_ENUM, as in GL.
    fn material_color_value(&mut self, face: Face, pname: MaterialColor) -> Vec<f32> {
        self.get_material_fv(face.gl(), pname.gl())
    }

    /// glGetMaterialiv for a colour parameter (scaled to the integer range).
    fn material_color_ints(&mut self, face: Face, pname: MaterialColor) -> Vec<i32> {
        self.get_material_iv(face.gl(), pname.gl())
    }

    /// glGetMaterialfv(face, GL_SHININESS) (`None` after an error).
    fn material_shininess_value(&mut self, face: Face) -> Option<f32> {
        self.get_material_fv(face.gl(), gl::SHININESS).first().copied()
    }

    /// glColorMaterial.
    fn color_material_mode(&mut self, face: Face, mode: ColorMaterialMode) {
        self.color_material(face.gl(), mode.gl());
    }

    /// glPixelStorei. INVALID_VALUE remains for a value the parameter rejects.
    fn pixel_store(&mut self, pname: PixelStoreParam, value: i32) {
        self.pixel_store_i(pname.gl(), value);
    }

    /// glTexSubImage2D. INVALID_VALUE remains for a region outside the image,
    /// INVALID_OPERATION for a short `pixels` or an undefined level.
    #[allow(clippy::too_many_arguments)]
    fn tex_sub_image(
        &mut self,
        target: ImageTarget,
        level: u8,
        offset: (i32, i32),
        width: u32,
        height: u32,
        format: PixelFormat,
        ty: PixelType,
        pixels: &[u8],
    ) {
        self.tex_sub_image_2d(
            target.gl(),
            i32::from(level),
            offset.0,
            offset.1,
            size_param(width),
            size_param(height),
            format.gl(),
            ty.gl(),
            pixels,
        );
    }

    /// glCopyTexImage2D with no border from the read framebuffer (lower-left origin).
    fn copy_tex_image(&mut self, target: ImageTarget, level: u8, internal: InternalFormat, rect: [i32; 4]) {
        let [x, y, w, h] = rect;
        self.copy_tex_image_2d(target.gl(), i32::from(level), internal.gl(), x, y, w, h, 0);
    }

    /// glCopyTexSubImage2D: `rect` of the read framebuffer to `offset` in the image.
    fn copy_tex_sub_image(&mut self, target: ImageTarget, level: u8, offset: (i32, i32), rect: [i32; 4]) {
        let [x, y, w, h] = rect;
        self.copy_tex_sub_image_2d(target.gl(), i32::from(level), offset.0, offset.1, x, y, w, h);
    }

    /// glCompressedTexImage2D with no border; `data.len()` is imageSize.
    fn compressed_tex_image_as(
        &mut self,
        target: ImageTarget,
        level: u8,
        format: crate::texdecode::BlockFormat,
        (width, height): (u32, u32),
        data: &[u8],
    ) {
        let (w, h) = (size_param(width), size_param(height));
        self.compressed_tex_image_2d(target.gl(), i32::from(level), format.gl(), w, h, 0, data);
    }

    /// glCompressedTexSubImage2D; `data.len()` is imageSize.
    fn compressed_tex_sub_image_as(
        &mut self,
        target: ImageTarget,
        level: u8,
        (x, y): (i32, i32),
        format: crate::texdecode::BlockFormat,
        (width, height): (u32, u32),
        data: &[u8],
    ) {
        let (w, h) = (size_param(width), size_param(height));
        self.compressed_tex_sub_image_2d(target.gl(), i32::from(level), x, y, w, h, format.gl(), data);
    }

    /// glTexImage1D(GL_TEXTURE_1D) with no border (`pixels` None = undefined contents).
    fn tex_image_1d_as(
        &mut self,
        level: u8,
        internal: InternalFormat,
        width: u32,
        format: PixelFormat,
        ty: PixelType,
        pixels: Option<&[u8]>,
    ) {
        let (l, w) = (i32::from(level), size_param(width));
        self.tex_image_1d(gl::TEXTURE_1D, l, int(internal.gl()), w, 0, format.gl(), ty.gl(), pixels);
    }

    /// glTexSubImage1D(GL_TEXTURE_1D).
    fn tex_sub_image_1d_as(
        &mut self,
        level: u8,
        xoffset: i32,
        width: u32,
        format: PixelFormat,
        ty: PixelType,
        pixels: &[u8],
    ) {
        self.tex_sub_image_1d(
            gl::TEXTURE_1D,
            i32::from(level),
            xoffset,
            size_param(width),
            format.gl(),
            ty.gl(),
            pixels,
        );
    }

    /// glCopyTexImage1D(GL_TEXTURE_1D) with no border: `width` pixels of the read
    /// framebuffer's row from `(x, y)`.
    fn copy_tex_image_1d_as(&mut self, level: u8, internal: InternalFormat, (x, y): (i32, i32), width: i32) {
        self.copy_tex_image_1d(gl::TEXTURE_1D, i32::from(level), internal.gl(), x, y, width, 0);
    }

    /// glCopyTexSubImage1D(GL_TEXTURE_1D).
    fn copy_tex_sub_image_1d_as(&mut self, level: u8, xoffset: i32, (x, y): (i32, i32), width: i32) {
        self.copy_tex_sub_image_1d(gl::TEXTURE_1D, i32::from(level), xoffset, x, y, width);
    }

    /// glTexImage3D(GL_TEXTURE_3D) with no border (`pixels` None = undefined contents).
    fn tex_image_3d_as(
        &mut self,
        level: u8,
        internal: InternalFormat,
        (width, height, depth): (u32, u32, u32),
        format: PixelFormat,
        ty: PixelType,
        pixels: Option<&[u8]>,
    ) {
        let (l, w, h, d) = (i32::from(level), size_param(width), size_param(height), size_param(depth));
        self.tex_image_3d(gl::TEXTURE_3D, l, int(internal.gl()), w, h, d, 0, format.gl(), ty.gl(), pixels);
    }

    /// glTexSubImage3D(GL_TEXTURE_3D).
    fn tex_sub_image_3d_as(
        &mut self,
        level: u8,
        (x, y, z): (i32, i32, i32),
        (width, height, depth): (u32, u32, u32),
        format: PixelFormat,
        ty: PixelType,
        pixels: &[u8],
    ) {
        let (l, w, h, d) = (i32::from(level), size_param(width), size_param(height), size_param(depth));
        self.tex_sub_image_3d(gl::TEXTURE_3D, l, x, y, z, w, h, d, format.gl(), ty.gl(), pixels);
    }

    /// glCopyTexSubImage3D(GL_TEXTURE_3D): `rect` of the read framebuffer to `offset`
    /// (x, y, slice) in the level.
    fn copy_tex_sub_image_3d_as(&mut self, level: u8, (xo, yo, zo): (i32, i32, i32), rect: [i32; 4]) {
        let [x, y, w, h] = rect;
        self.copy_tex_sub_image_3d(gl::TEXTURE_3D, i32::from(level), xo, yo, zo, x, y, w, h);
    }

    /// glTexParameterf(target, GL_TEXTURE_MIN_LOD, lod).
    fn set_min_lod(&mut self, target: TextureTarget, lod: f32) {
        self.tex_parameter_f(target.gl(), gl::TEXTURE_MIN_LOD, lod);
    }

    /// glTexParameterf(target, GL_TEXTURE_MAX_LOD, lod).
    fn set_max_lod(&mut self, target: TextureTarget, lod: f32) {
        self.tex_parameter_f(target.gl(), gl::TEXTURE_MAX_LOD, lod);
    }

    /// glTexParameterf(target, GL_TEXTURE_LOD_BIAS, bias): the object's own LOD bias.
    fn set_lod_bias(&mut self, target: TextureTarget, bias: f32) {
        self.tex_parameter_f(target.gl(), gl::TEXTURE_LOD_BIAS, bias);
    }

    /// glTexParameteri(target, GL_TEXTURE_BASE_LEVEL, level).
    fn set_base_level(&mut self, target: TextureTarget, level: u8) {
        self.tex_parameter_i(target.gl(), gl::TEXTURE_BASE_LEVEL, i32::from(level));
    }

    /// glTexParameteri(target, GL_TEXTURE_MAX_LEVEL, level).
    fn set_max_level(&mut self, target: TextureTarget, level: i32) {
        self.tex_parameter_i(target.gl(), gl::TEXTURE_MAX_LEVEL, level);
    }

    /// glTexParameteri(target, GL_GENERATE_MIPMAP, on) (GL 1.4 automatic mipmaps).
    fn set_generate_mipmap(&mut self, target: TextureTarget, on: bool) {
        self.tex_parameter_i(target.gl(), gl::GENERATE_MIPMAP, i32::from(on));
    }

    /// glGenerateMipmap. INVALID_OPERATION remains for an incomplete cube map.
    fn generate_mipmaps(&mut self, target: TextureTarget) {
        self.generate_mipmap(target.gl());
    }

    /// gluBuild2DMipmaps; returns GLU's error code (0 on success).
    #[allow(clippy::too_many_arguments)]
    fn glu_build_mipmaps(
        &mut self,
        target: ImageTarget,
        internal: InternalFormat,
        width: u32,
        height: u32,
        format: PixelFormat,
        ty: PixelType,
        data: &[u8],
    ) -> i32 {
        self.glu_build_2d_mipmaps(
            target.gl(),
            int(internal.gl()),
            size_param(width),
            size_param(height),
            format.gl(),
            ty.gl(),
            data,
        )
    }

    /// glReadPixels of `rect` (x, y, w, h; rows bottom-first) honouring PACK state.
    fn read_pixels_as(&mut self, rect: [i32; 4], format: PixelFormat, ty: PixelType) -> Vec<u8> {
        let [x, y, w, h] = rect;
        self.read_pixels(x, y, w, h, format.gl(), ty.gl())
    }

    /// glReadPixels of `rect` into the bound PIXEL_PACK_BUFFER at `offset`.
    fn read_pixels_to_pack_buffer_as(&mut self, rect: [i32; 4], format: PixelFormat, ty: PixelType, offset: usize) {
        let [x, y, w, h] = rect;
        self.read_pixels_to_pack_buffer(x, y, w, h, format.gl(), ty.gl(), offset)
    }

    /// glDrawPixels at the raster position. INVALID_OPERATION remains for a short `pixels`.
    fn draw_pixels_as(&mut self, width: u32, height: u32, format: PixelFormat, ty: PixelType, pixels: &[u8]) {
        self.draw_pixels(size_param(width), size_param(height), format.gl(), ty.gl(), pixels);
    }

    /// glPixelTransferf of a scale or bias.
    fn pixel_transfer(&mut self, pname: PixelTransferParam, value: f32) {
        self.pixel_transfer_f(pname.gl(), value);
    }

    /// glPixelTransferi of INDEX_SHIFT or INDEX_OFFSET.
    fn pixel_transfer_index(&mut self, pname: PixelTransferIndex, value: i32) {
        self.pixel_transfer_f(pname.gl(), value as f32);
    }

    /// glPixelTransferi of MAP_COLOR or MAP_STENCIL.
    fn pixel_transfer_flag(&mut self, pname: PixelTransferFlag, on: bool) {
        self.pixel_transfer_f(pname.gl(), if on { 1.0 } else { 0.0 });
    }

    /// glPixelMapfv with all of `values` (INVALID_VALUE remains for a size outside
    /// 1..=256 or, for S_TO_S and I_TO_R..I_TO_A, not a power of two).
    fn pixel_map(&mut self, map: PixelMapName, values: &[f32]) {
        self.pixel_map_fv(map.gl(), i32::try_from(values.len()).unwrap_or(i32::MAX), values);
    }

    /// glPixelMapuiv with all of `values`.
    fn pixel_map_u32(&mut self, map: PixelMapName, values: &[u32]) {
        self.pixel_map_uiv(map.gl(), i32::try_from(values.len()).unwrap_or(i32::MAX), values);
    }

    /// glPixelMapusv with all of `values`.
    fn pixel_map_u16(&mut self, map: PixelMapName, values: &[u16]) {
        self.pixel_map_usv(map.gl(), i32::try_from(values.len()).unwrap_or(i32::MAX), values);
    }

    /// glGetPixelMapfv.
    fn pixel_map_values(&mut self, map: PixelMapName) -> Vec<f32> {
        self.get_pixel_map_fv(map.gl())
    }

    /// glGetPixelMapuiv.
    fn pixel_map_values_u32(&mut self, map: PixelMapName) -> Vec<u32> {
        self.get_pixel_map_uiv(map.gl())
    }

    /// glGetPixelMapusv.
    fn pixel_map_values_u16(&mut self, map: PixelMapName) -> Vec<u16> {
        self.get_pixel_map_usv(map.gl())
    }

    /// glCopyPixels of `rect` (x, y, w, h) to the raster position.
    fn copy_pixels_of(&mut self, rect: [i32; 4], ty: CopyPixelsType) {
        let [x, y, w, h] = rect;
        self.copy_pixels(x, y, w, h, ty.gl());
    }

    /// glBindFramebuffer (0 = the default framebuffer).
    fn bind_fbo(&mut self, target: FramebufferTarget, fb: u32) {
        self.bind_framebuffer(target.gl(), fb);
    }

    /// glFramebufferTexture2D. INVALID_OPERATION remains with no framebuffer object
    /// bound or a texture of the other kind.
    fn framebuffer_texture(
        &mut self,
        target: FramebufferTarget,
        attachment: Attachment,
        image: ImageTarget,
        texture: u32,
        level: u8,
    ) {
        self.framebuffer_texture_2d(target.gl(), attachment.gl(), image.gl(), texture, i32::from(level));
    }

    /// glBlitFramebuffer. INVALID_OPERATION remains for depth or stencil with LINEAR and
    /// mismatched depth formats, INVALID_FRAMEBUFFER_OPERATION for an incomplete framebuffer.
    fn blit(&mut self, src: [i32; 4], dst: [i32; 4], mask: ClearMask, filter: MagFilter) {
        self.blit_framebuffer(src, dst, mask.gl(), filter.gl());
    }

    /// glCheckFramebufferStatus; None where GL returns 0 (the call recorded an error).
    fn framebuffer_status(&mut self, target: FramebufferTarget) -> Option<FramebufferStatus> {
        FramebufferStatus::try_from(self.check_framebuffer_status(target.gl())).ok()
    }

    /// glBindRenderbuffer.
    fn bind_rbo(&mut self, target: RenderbufferTarget, rb: u32) {
        self.bind_renderbuffer(target.gl(), rb);
    }

    /// glRenderbufferStorage. INVALID_OPERATION remains with no renderbuffer bound.
    fn renderbuffer_storage_as(&mut self, target: RenderbufferTarget, format: RenderbufferFormat, w: u32, h: u32) {
        self.renderbuffer_storage(target.gl(), format.gl(), size_param(w), size_param(h));
    }

    /// glFramebufferRenderbuffer.
    fn framebuffer_rbo(
        &mut self,
        target: FramebufferTarget,
        attachment: Attachment,
        rb_target: RenderbufferTarget,
        rb: u32,
    ) {
        self.framebuffer_renderbuffer(target.gl(), attachment.gl(), rb_target.gl(), rb);
    }

    /// glGetFramebufferAttachmentParameteriv for one value (None where GL records an
    /// error). INVALID_OPERATION remains for
    /// a texture pname of an empty attachment point, INVALID_ENUM for one of a
    /// renderbuffer.
    fn framebuffer_attachment_parameter(
        &mut self,
        target: FramebufferTarget,
        attachment: Attachment,
        pname: FramebufferAttachmentParam,
    ) -> Option<i32> {
        self.get_framebuffer_attachment_parameter_i(target.gl(), attachment.gl(), pname.gl())
    }

    /// glGetTexLevelParameteriv for one value of a texture image (proxy targets stay on
    /// the raw call: they exist only to ask about sizes before allocating).
    fn tex_level_parameter(&mut self, target: ImageTarget, level: u8, pname: TexLevelParam) -> i32 {
        self.get_tex_level_parameter_i(target.gl(), i32::from(level), pname.gl())
    }
    /// glBindBuffer.
    fn bind_buf(&mut self, target: BufferTarget, buffer: u32) {
        self.bind_buffer(target.gl(), buffer);
    }

    /// glBufferData (`data` None = undefined contents of `size` bytes).
    fn buffer_data_as(&mut self, target: BufferTarget, size: usize, data: Option<&[u8]>, usage: BufferUsage) {
        self.buffer_data(target.gl(), isize::try_from(size).unwrap_or(isize::MAX), data, usage.gl());
    }

    /// glBufferSubData.
    fn buffer_sub_data_as(&mut self, target: BufferTarget, offset: usize, data: &[u8]) {
        self.buffer_sub_data(target.gl(), isize::try_from(offset).unwrap_or(isize::MAX), data);
    }

    /// glGetBufferSubData.
    fn buffer_bytes(&mut self, target: BufferTarget, offset: usize, size: usize) -> Vec<u8> {
        let c = |v: usize| isize::try_from(v).unwrap_or(isize::MAX);
        self.get_buffer_sub_data(target.gl(), c(offset), c(size))
    }

    /// glMapBuffer (copy-in/copy-out, see [`Gl::map_buffer`]).
    fn map_buf(&mut self, target: BufferTarget, access: BufferAccess) -> Option<Vec<u8>> {
        self.map_buffer(target.gl(), access.gl())
    }

    /// glUnmapBuffer.
    fn unmap_buf(&mut self, target: BufferTarget, written: Option<&[u8]>) -> bool {
        self.unmap_buffer(target.gl(), written)
    }

    /// glGetBufferParameteriv.
    fn buffer_parameter(&mut self, target: BufferTarget, pname: BufferParam) -> i32 {
        self.get_buffer_parameter_i(target.gl(), pname.gl())
    }

    /// glVertexPointer of any type.
    fn vertex_array(&mut self, size: u8, ty: VertexType, stride: u32, data: crate::ArrayData<'_>) {
        self.vertex_pointer_data(i32::from(size), ty.gl(), size_param(stride), data);
    }

    /// glNormalPointer of any type.
    fn normal_array(&mut self, ty: NormalType, stride: u32, data: crate::ArrayData<'_>) {
        self.normal_pointer_data(ty.gl(), size_param(stride), data);
    }

    /// glColorPointer of any type.
    fn color_array(&mut self, size: u8, ty: ArrayType, stride: u32, data: crate::ArrayData<'_>) {
        self.color_pointer_data(i32::from(size), ty.gl(), size_param(stride), data);
    }

    /// glTexCoordPointer of any type.
    fn tex_coord_array(&mut self, size: u8, ty: VertexType, stride: u32, data: crate::ArrayData<'_>) {
        self.tex_coord_pointer_data(i32::from(size), ty.gl(), size_param(stride), data);
    }

    /// glSecondaryColorPointer of any type (integers normalised; size 3 or 4).
    fn secondary_color_array(&mut self, size: u8, ty: ArrayType, stride: u32, data: crate::ArrayData<'_>) {
        self.secondary_color_pointer_data(i32::from(size), ty.gl(), size_param(stride), data);
    }

    /// glFogCoordPointer.
    fn fog_coord_array(&mut self, ty: FogCoordType, stride: u32, data: crate::ArrayData<'_>) {
        self.fog_coord_pointer_data(ty.gl(), size_param(stride), data);
    }

    /// glInterleavedArrays.
    fn interleaved(&mut self, format: InterleavedFormat, stride: u32, data: crate::ArrayData<'_>) {
        self.interleaved_arrays(format.gl(), size_param(stride), data);
    }

    /// glDrawElements from client bytes or the element buffer.
    fn draw_elements_at(&mut self, mode: PrimitiveMode, count: u32, ty: IndexType, indices: crate::ArrayData<'_>) {
        self.draw_elements_data(mode.gl(), size_param(count), ty.gl(), indices);
    }

    /// glDrawRangeElements.
    fn draw_range_elements_at(
        &mut self,
        mode: PrimitiveMode,
        range: std::ops::RangeInclusive<u32>,
        count: u32,
        ty: IndexType,
        indices: crate::ArrayData<'_>,
    ) {
        self.draw_range_elements(mode.gl(), *range.start(), *range.end(), size_param(count), ty.gl(), indices);
    }

    /// glMultiDrawArrays.
    fn multi_draw_arrays_mode(&mut self, mode: PrimitiveMode, first: &[i32], count: &[i32]) {
        self.multi_draw_arrays(mode.gl(), first, count);
    }

    /// glMultiDrawElements.
    fn multi_draw_elements_mode(
        &mut self,
        mode: PrimitiveMode,
        count: &[i32],
        ty: IndexType,
        indices: &[crate::ArrayData<'_>],
    ) {
        self.multi_draw_elements(mode.gl(), count, ty.gl(), indices);
    }

    /// glMultiModeDrawArraysIBM.
    fn multi_mode_draw_arrays_of(&mut self, modes: &[PrimitiveMode], first: &[i32], count: &[i32]) {
        let modes: Vec<GLenum> = modes.iter().map(|m| m.gl()).collect();
        self.multi_mode_draw_arrays(&modes, first, count);
    }

    /// glMultiModeDrawElementsIBM.
    fn multi_mode_draw_elements_of(
        &mut self,
        modes: &[PrimitiveMode],
        count: &[i32],
        ty: IndexType,
        indices: &[crate::ArrayData<'_>],
    ) {
        let modes: Vec<GLenum> = modes.iter().map(|m| m.gl()).collect();
        self.multi_mode_draw_elements(&modes, count, ty.gl(), indices);
    }

    /// glCallLists.
    fn call_lists_of(&mut self, n: u32, ty: ListNameType, lists: &[u8]) {
        self.call_lists(size_param(n), ty.gl(), lists);
    }

    /// glGetString.
    fn string(&mut self, name: StringName) -> Option<String> {
        self.get_string(name.gl())
    }

    /// glRenderMode: the hit or value count of the mode left (-1 on overflow).
    fn set_render_mode(&mut self, mode: crate::select::RenderMode) -> i32 {
        self.render_mode(mode.gl())
    }
    /// glFeedbackBuffer.
    fn feedback_buffer_of(&mut self, size: i32, ty: crate::select::FeedbackType) {
        self.feedback_buffer(size, ty.gl());
    }

    /// glGetPointerv.
    fn array_pointer(&mut self, array: ClientArray) -> Option<usize> {
        let pname = match array {
            ClientArray::VertexArray => gl::VERTEX_ARRAY_POINTER,
            ClientArray::NormalArray => gl::NORMAL_ARRAY_POINTER,
            ClientArray::ColorArray => gl::COLOR_ARRAY_POINTER,
            ClientArray::TextureCoordArray => gl::TEXTURE_COORD_ARRAY_POINTER,
            _ => gl::INDEX_ARRAY_POINTER,
        };
        self.get_pointer_v(pname)
    }

    // Evaluators.
    /// glMap1f.
    fn map1(&mut self, target: MapTarget, u: [f32; 2], stride: i32, order: i32, points: &[f32]) {
        self.map1_f(target.gl(), u[0], u[1], stride, order, points);
    }

    /// glMap1d.
    fn map1_doubles(&mut self, target: MapTarget, u: [f64; 2], stride: i32, order: i32, points: &[f64]) {
        self.map1_d(target.gl(), u[0], u[1], stride, order, points);
    }

    /// glMap2f: domain `[u1, u2, v1, v2]`, strides and orders in u and v.
    fn map2(&mut self, target: MapTarget, domain: [f32; 4], stride: [i32; 2], order: [i32; 2], points: &[f32]) {
        let [u1, u2, v1, v2] = domain;
        self.map2_f(target.gl2(), u1, u2, stride[0], order[0], v1, v2, stride[1], order[1], points);
    }

    /// glMap2d.
    fn map2_doubles(&mut self, target: MapTarget, domain: [f64; 4], stride: [i32; 2], order: [i32; 2], points: &[f64]) {
        let [u1, u2, v1, v2] = domain;
        self.map2_d(target.gl2(), u1, u2, stride[0], order[0], v1, v2, stride[1], order[1], points);
    }

    /// glEvalMesh1 (POINT or LINE; FILL is INVALID_ENUM).
    fn eval_mesh1_mode(&mut self, mode: PolygonMode, i1: i32, i2: i32) {
        self.eval_mesh1(mode.gl(), i1, i2);
    }

    /// glEvalMesh2.
    fn eval_mesh2_mode(&mut self, mode: PolygonMode, i: [i32; 2], j: [i32; 2]) {
        self.eval_mesh2(mode.gl(), i[0], i[1], j[0], j[1]);
    }

    /// glGetMapfv of a MAP1 target.
    fn map1_values(&mut self, target: MapTarget, query: crate::eval::MapQuery) -> Vec<f32> {
        self.get_map_fv(target.gl(), query.gl())
    }

    /// glGetMapfv of a MAP2 target.
    fn map2_values(&mut self, target: MapTarget, query: crate::eval::MapQuery) -> Vec<f32> {
        self.get_map_fv(target.gl2(), query.gl())
    }

    /// glGetMapiv of a MAP1 target.
    fn map1_ints(&mut self, target: MapTarget, query: crate::eval::MapQuery) -> Vec<i32> {
        self.get_map_iv(target.gl(), query.gl())
    }

    /// glGetMapiv of a MAP2 target.
    fn map2_ints(&mut self, target: MapTarget, query: crate::eval::MapQuery) -> Vec<i32> {
        self.get_map_iv(target.gl2(), query.gl())
    }

    // ---- small state completeness ----------------------------------------------------
    /// glIndexPointer.
    fn index_array(&mut self, ty: IndexArrayType, stride: u32, data: crate::ArrayData<'_>) {
        self.index_pointer(ty.gl(), size_param(stride), data);
    }

    /// glDrawBuffers. INVALID_VALUE for more than MAX_DRAW_BUFFERS (1) buffers; the
    /// buffer rules of glDrawBuffers (INVALID_ENUM for FRONT, LEFT, FRONT_AND_BACK; a buffer
    /// the framebuffer lacks is INVALID_OPERATION) remain.
    fn draw_to_buffers(&mut self, bufs: &[ColorBuffer]) {
        let bufs: Vec<GLenum> = bufs.iter().map(|b| b.gl()).collect();
        self.draw_buffers(size_param(bufs.len() as u32), &bufs);
    }

    /// glPushClientAttrib. STACK_OVERFLOW remains when the client stack is full.
    fn push_client_attribs(&mut self, mask: ClientAttribMask) {
        self.push_client_attrib(mask.gl());
    }

    // ---- buffer ranges and texture images (texapi) -------------------------------------
    /// glMapBufferRange (copy-in/copy-out, see [`Gl::map_buffer_range`]). INVALID_VALUE /
    /// INVALID_OPERATION remain for a range outside the store or contradicting bits.
    fn map_range(&mut self, target: BufferTarget, offset: usize, length: usize, access: MapAccess) -> Option<Vec<u8>> {
        let p = |v: usize| isize::try_from(v).unwrap_or(isize::MAX);
        self.map_buffer_range(target.gl(), p(offset), p(length), access.gl())
    }

    /// glFlushMappedBufferRange of `[offset, offset + length)` of the mapping `mapping`.
    fn flush_range(&mut self, target: BufferTarget, offset: usize, length: usize, mapping: &[u8]) {
        let p = |v: usize| isize::try_from(v).unwrap_or(isize::MAX);
        self.flush_mapped_buffer_range(target.gl(), p(offset), p(length), Some(mapping))
    }

    /// glGetTexImage of `level` of the texture bound to `target` (for a cube map, of
    /// `face`; a cube map without a face is GL's INVALID_ENUM) into client memory.
    fn tex_image_of(
        &mut self,
        target: TextureTarget,
        face: Option<CubeFace>,
        level: u8,
        format: PixelFormat,
        ty: PixelType,
    ) -> Vec<u8> {
        let t = match (target, face) {
            (TextureTarget::CubeMap, Some(f)) => f.gl(),
            (t, _) => t.gl(),
        };
        self.get_tex_image(t, i32::from(level), format.gl(), ty.gl(), 0)
    }

    /// glTexStorage1D of TEXTURE_1D. INVALID_ENUM remains for an unsized `internal`.
    fn storage_1d(&mut self, levels: u8, internal: InternalFormat, width: u32) {
        self.tex_storage_1d(gl::TEXTURE_1D, i32::from(levels), internal.gl(), size_param(width))
    }

    /// glTexStorage2D of TEXTURE_2D or TEXTURE_CUBE_MAP (INVALID_ENUM for the others).
    fn storage_2d(&mut self, target: TextureTarget, levels: u8, internal: InternalFormat, width: u32, height: u32) {
        self.tex_storage_2d(target.gl(), i32::from(levels), internal.gl(), size_param(width), size_param(height))
    }

    /// glTexStorage3D of TEXTURE_3D.
    fn storage_3d(&mut self, levels: u8, internal: InternalFormat, size: (u32, u32, u32)) {
        let (w, h, d) = (size_param(size.0), size_param(size.1), size_param(size.2));
        self.tex_storage_3d(gl::TEXTURE_3D, i32::from(levels), internal.gl(), w, h, d)
    }

    // ---- sampler objects ---------------------------------------------------------------
    /// glSamplerParameteri(sampler, GL_TEXTURE_MIN_FILTER, filter).
    fn sampler_min_filter(&mut self, sampler: u32, filter: MinFilter) {
        self.sampler_parameter_i(sampler, gl::TEXTURE_MIN_FILTER, int(filter.gl()));
    }

    /// glSamplerParameteri(sampler, GL_TEXTURE_MAG_FILTER, filter).
    fn sampler_mag_filter(&mut self, sampler: u32, filter: MagFilter) {
        self.sampler_parameter_i(sampler, gl::TEXTURE_MAG_FILTER, int(filter.gl()));
    }

    /// glSamplerParameteri(sampler, GL_TEXTURE_WRAP_{S,T,R}, wrap).
    fn sampler_wrap(&mut self, sampler: u32, coord: StrCoord, wrap: Wrap) {
        self.sampler_parameter_i(sampler, coord.wrap_pname(), int(wrap.gl()));
    }

    /// glSamplerParameterf(sampler, GL_TEXTURE_MIN_LOD, lod).
    fn sampler_min_lod(&mut self, sampler: u32, lod: f32) {
        self.sampler_parameter_f(sampler, gl::TEXTURE_MIN_LOD, lod);
    }

    /// glSamplerParameterf(sampler, GL_TEXTURE_MAX_LOD, lod).
    fn sampler_max_lod(&mut self, sampler: u32, lod: f32) {
        self.sampler_parameter_f(sampler, gl::TEXTURE_MAX_LOD, lod);
    }

    /// glSamplerParameterf(sampler, GL_TEXTURE_LOD_BIAS, bias).
    fn sampler_lod_bias(&mut self, sampler: u32, bias: f32) {
        self.sampler_parameter_f(sampler, gl::TEXTURE_LOD_BIAS, bias);
    }

    /// glSamplerParameteriv(sampler, GL_TEXTURE_BORDER_COLOR, rgba) (integers map [-1, 1]).
    fn sampler_border_color_i(&mut self, sampler: u32, rgba: [i32; 4]) {
        self.sampler_parameter_iv(sampler, gl::TEXTURE_BORDER_COLOR, &rgba);
    }

    /// glSamplerParameterfv(sampler, GL_TEXTURE_BORDER_COLOR, rgba).
    fn sampler_border_color(&mut self, sampler: u32, rgba: [f32; 4]) {
        self.sampler_parameter_fv(sampler, gl::TEXTURE_BORDER_COLOR, &rgba);
    }

    /// glGetSamplerParameterfv.
    fn sampler_param_value(&mut self, sampler: u32, pname: TexParam) -> Vec<f32> {
        self.get_sampler_parameter_fv(sampler, pname.gl())
    }

    /// glGetSamplerParameteriv.
    fn sampler_param_ints(&mut self, sampler: u32, pname: TexParam) -> Vec<i32> {
        self.get_sampler_parameter_iv(sampler, pname.gl())
    }

    // ---- GL_ARB_imaging: colour tables, histogram, minmax -----------------------------
    /// glColorTable (`internal`: a symbolic internal format; INVALID_VALUE remains for a
    /// width that is not a power of two, TABLE_TOO_LARGE beyond 256).
    fn color_table_of(
        &mut self,
        target: ColorTableTarget,
        internal: GLenum,
        width: u32,
        format: PixelFormat,
        ty: PixelType,
        data: &[u8],
    ) {
        self.color_table(target.gl(), int(internal), size_param(width), format.gl(), ty.gl(), data);
    }

    /// glColorSubTable of entries `start..start + count` (INVALID_VALUE past the end).
    fn color_sub_table_of(
        &mut self,
        target: ColorTableTarget,
        start: u32,
        count: u32,
        format: PixelFormat,
        ty: PixelType,
        data: &[u8],
    ) {
        self.color_sub_table(target.gl(), size_param(start), size_param(count), format.gl(), ty.gl(), data);
    }

    /// glCopyColorTable of `width` pixels of the read buffer from (x, y).
    fn copy_color_table_of(&mut self, target: ColorTableTarget, internal: GLenum, x: i32, y: i32, width: u32) {
        self.copy_color_table(target.gl(), int(internal), x, y, size_param(width));
    }

    /// glCopyColorSubTable.
    fn copy_color_sub_table_of(&mut self, target: ColorTableTarget, start: u32, x: i32, y: i32, width: u32) {
        self.copy_color_sub_table(target.gl(), size_param(start), x, y, size_param(width));
    }

    /// glColorTableParameterfv (proxies remain INVALID_ENUM).
    fn color_table_param(&mut self, target: ColorTableTarget, pname: ColorTableParam, rgba: [f32; 4]) {
        self.color_table_parameter_fv(target.gl(), pname.gl(), &rgba);
    }

    /// glColorTableParameteriv.
    fn color_table_param_i(&mut self, target: ColorTableTarget, pname: ColorTableParam, rgba: [i32; 4]) {
        self.color_table_parameter_iv(target.gl(), pname.gl(), &rgba);
    }

    /// glGetColorTable.
    fn color_table_data(&mut self, target: ColorTableTarget, format: PixelFormat, ty: PixelType) -> Vec<u8> {
        self.get_color_table(target.gl(), format.gl(), ty.gl())
    }

    /// glGetColorTableParameterfv.
    fn color_table_value(&mut self, target: ColorTableTarget, pname: ColorTableQuery) -> Vec<f32> {
        self.get_color_table_parameter_fv(target.gl(), pname.gl())
    }

    /// glGetColorTableParameteriv.
    fn color_table_ints(&mut self, target: ColorTableTarget, pname: ColorTableQuery) -> Vec<i32> {
        self.get_color_table_parameter_iv(target.gl(), pname.gl())
    }

    /// glHistogram (`internal`: not INTENSITY).
    fn histogram_of(&mut self, target: HistogramTarget, width: u32, internal: GLenum, sink: bool) {
        self.histogram(target.gl(), size_param(width), int(internal), sink);
    }

    /// glResetHistogram(GL_HISTOGRAM).
    fn reset_histogram_counts(&mut self) {
        self.reset_histogram(gl::HISTOGRAM);
    }

    /// glGetHistogram(GL_HISTOGRAM, …).
    fn histogram_data(&mut self, reset: bool, format: PixelFormat, ty: PixelType) -> Vec<u8> {
        self.get_histogram(gl::HISTOGRAM, reset, format.gl(), ty.gl())
    }

    /// glGetHistogramParameterfv.
    fn histogram_value(&mut self, target: HistogramTarget, pname: HistogramQuery) -> Vec<f32> {
        self.get_histogram_parameter_fv(target.gl(), pname.gl())
    }

    /// glGetHistogramParameteriv.
    fn histogram_ints(&mut self, target: HistogramTarget, pname: HistogramQuery) -> Vec<i32> {
        self.get_histogram_parameter_iv(target.gl(), pname.gl())
    }

    /// glMinmax(GL_MINMAX, …) (`internal`: not INTENSITY).
    fn minmax_of(&mut self, internal: GLenum, sink: bool) {
        self.minmax(gl::MINMAX, int(internal), sink);
    }

    /// glResetMinmax(GL_MINMAX).
    fn reset_minmax_values(&mut self) {
        self.reset_minmax(gl::MINMAX);
    }

    /// glGetMinmax(GL_MINMAX, …): the minimum then the maximum.
    fn minmax_data(&mut self, reset: bool, format: PixelFormat, ty: PixelType) -> Vec<u8> {
        self.get_minmax(gl::MINMAX, reset, format.gl(), ty.gl())
    }

    /// glGetMinmaxParameterfv(GL_MINMAX, …).
    fn minmax_value(&mut self, pname: MinmaxQuery) -> Vec<f32> {
        self.get_minmax_parameter_fv(gl::MINMAX, pname.gl())
    }

    /// glGetMinmaxParameteriv(GL_MINMAX, …).
    fn minmax_ints(&mut self, pname: MinmaxQuery) -> Vec<i32> {
        self.get_minmax_parameter_iv(gl::MINMAX, pname.gl())
    }

    // ---- convolution (GL_ARB_imaging) -------------------------------------------------
    /// glConvolutionFilter1D of CONVOLUTION_1D (INVALID_ENUM remains for an internal
    /// format that is not a filter's).
    fn convolution_filter_1d_as(
        &mut self,
        internal: InternalFormat,
        width: u32,
        format: PixelFormat,
        ty: PixelType,
        data: &[u8],
    ) {
        self.convolution_filter_1d(gl::CONVOLUTION_1D, internal.gl(), size_param(width), format.gl(), ty.gl(), data);
    }

    /// glConvolutionFilter2D of CONVOLUTION_2D.
    fn convolution_filter_2d_as(
        &mut self,
        internal: InternalFormat,
        (width, height): (u32, u32),
        format: PixelFormat,
        ty: PixelType,
        data: &[u8],
    ) {
        let (w, h) = (size_param(width), size_param(height));
        self.convolution_filter_2d(gl::CONVOLUTION_2D, internal.gl(), w, h, format.gl(), ty.gl(), data);
    }

    /// glSeparableFilter2D of SEPARABLE_2D: `row` of `width` pixels, `column` of `height`.
    fn separable_filter_2d_as(
        &mut self,
        internal: InternalFormat,
        (width, height): (u32, u32),
        (format, ty): (PixelFormat, PixelType),
        row: &[u8],
        column: &[u8],
    ) {
        let (w, h) = (size_param(width), size_param(height));
        self.separable_filter_2d(gl::SEPARABLE_2D, internal.gl(), w, h, format.gl(), ty.gl(), row, column);
    }

    /// glCopyConvolutionFilter1D of CONVOLUTION_1D from the read buffer at (x, y).
    fn copy_convolution_filter_1d_as(&mut self, internal: InternalFormat, (x, y): (i32, i32), width: u32) {
        self.copy_convolution_filter_1d(gl::CONVOLUTION_1D, internal.gl(), x, y, size_param(width));
    }

    /// glCopyConvolutionFilter2D of CONVOLUTION_2D from `rect` (x, y, w, h) of the read buffer.
    fn copy_convolution_filter_2d_as(&mut self, internal: InternalFormat, rect: [i32; 4]) {
        let [x, y, w, h] = rect;
        self.copy_convolution_filter_2d(gl::CONVOLUTION_2D, internal.gl(), x, y, w, h);
    }

    /// glConvolutionParameteri of CONVOLUTION_BORDER_MODE.
    fn convolution_border_mode(&mut self, target: ConvolutionTarget, mode: ConvolutionBorderMode) {
        self.convolution_parameter_f(target.gl(), gl::CONVOLUTION_BORDER_MODE, mode.gl() as f32);
    }

    /// glConvolutionParameterfv of a border colour, filter scale or filter bias.
    fn convolution_vector(&mut self, target: ConvolutionTarget, pname: ConvolutionVectorParam, v: [f32; 4]) {
        self.convolution_parameter_fv(target.gl(), pname.gl(), &v);
    }

    /// glGetConvolutionFilter of CONVOLUTION_1D or CONVOLUTION_2D (INVALID_ENUM remains for
    /// SEPARABLE_2D).
    fn convolution_filter_image(&mut self, target: ConvolutionTarget, format: PixelFormat, ty: PixelType) -> Vec<u8> {
        self.get_convolution_filter(target.gl(), format.gl(), ty.gl())
    }

    /// glGetSeparableFilter of SEPARABLE_2D: (row, column).
    fn separable_filter_images(&mut self, format: PixelFormat, ty: PixelType) -> (Vec<u8>, Vec<u8>) {
        self.get_separable_filter(gl::SEPARABLE_2D, format.gl(), ty.gl())
    }

    /// glGetConvolutionParameterfv of one of the vector parameters.
    fn convolution_vector_value(&mut self, target: ConvolutionTarget, pname: ConvolutionVectorParam) -> Vec<f32> {
        self.get_convolution_parameter_fv(target.gl(), pname.gl())
    }
}

impl<G: Gl + ?Sized> TypedGl for G {}
