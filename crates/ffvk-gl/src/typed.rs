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

    /// glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode) on the active unit.
    fn set_env_mode(&mut self, mode: EnvMode) {
        self.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, int(mode.gl()));
    }

    /// glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, rgba) on the active unit (GL
    /// clamps it to [0, 1]).
    fn set_env_color(&mut self, rgba: [f32; 4]) {
        self.tex_env_fv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, &rgba);
    }

    /// glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, bias): the active unit's
    /// LOD bias, added to each bound object's own.
    fn set_unit_lod_bias(&mut self, bias: f32) {
        self.tex_env_f(gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS, bias);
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
}

impl<G: Gl + ?Sized> TypedGl for G {}
