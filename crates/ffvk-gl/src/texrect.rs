//! ARB_texture_rectangle: GL_TEXTURE_RECTANGLE's tokens, initial parameters and the rules
//! that set it apart from GL_TEXTURE_2D (one level, no repeating wraps, no mipmap filters,
//! BASE_LEVEL 0). The images are 2D images (`TexTarget::Rect` through the same commands);
//! the generated GLSL divides the texel coordinates by the level's size
//! (`TARGET_RECT` in `glsl/texsample_unit.glsl`).

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::enums::{MinFilter, Wrap};
use crate::texture::{TexParams, TexTarget, MAX_TEXTURE_SIZE};
use crate::GLenum;

/// GL_TEXTURE_BINDING_RECTANGLE.
pub const TEXTURE_BINDING_RECTANGLE: GLenum = 0x84F6;
/// GL_PROXY_TEXTURE_RECTANGLE.
pub const PROXY_TEXTURE_RECTANGLE: GLenum = 0x84F7;
/// GL_MAX_RECTANGLE_TEXTURE_SIZE.
pub const MAX_RECTANGLE_TEXTURE_SIZE: GLenum = 0x84F8;
/// The default rectangle object's backend id (out of the name counter's way, beside the
/// default 3D object's).
pub const DEFAULT_ID: u64 = (1 << 62) + 1;
/// GL_MAX_RECTANGLE_TEXTURE_SIZE as llvmpipe reports it (its 2D limit).
pub const MAX_RECT_SIZE: i32 = MAX_TEXTURE_SIZE;

/// A rectangle object's initial parameters (ARB_texture_rectangle: wraps CLAMP_TO_EDGE,
/// minification LINEAR; the rest as GL_TEXTURE_2D's).
pub fn initial_params() -> TexParams {
    TexParams { min_filter: MinFilter::Linear, wrap: [Wrap::ClampToEdge; 3], ..TexParams::new() }
}

/// glTexParameter's extra rules on a rectangle (`e` the enum value, `first` the number):
/// the error Mesa records, checked before the pname's own validation.
pub(crate) fn param_error(pname: GLenum, e: GLenum, first: f32) -> Option<GLenum> {
    match pname {
        gl::TEXTURE_WRAP_S | gl::TEXTURE_WRAP_T | gl::TEXTURE_WRAP_R => {
            let ok = matches!(Wrap::try_from(e), Ok(Wrap::Clamp | Wrap::ClampToEdge | Wrap::ClampToBorder));
            (!ok).then_some(gl::INVALID_ENUM)
        }
        gl::TEXTURE_MIN_FILTER => {
            let ok = matches!(MinFilter::try_from(e), Ok(MinFilter::Nearest | MinFilter::Linear));
            (!ok).then_some(gl::INVALID_ENUM)
        }
        // Checked before the generic negative-level INVALID_VALUE (measured on llvmpipe).
        gl::TEXTURE_BASE_LEVEL if first as i32 != 0 => Some(gl::INVALID_OPERATION),
        _ => None,
    }
}

/// glGet of the rectangle values; None = not one of them.
pub(crate) fn get<B: Backend>(ctx: &GlContext<B>, pname: GLenum) -> Option<Vec<f32>> {
    let t = &ctx.textures;
    let v = match pname {
        TEXTURE_BINDING_RECTANGLE => crate::imageunits::binding(t, t.active, TexTarget::Rect) as f32,
        MAX_RECTANGLE_TEXTURE_SIZE => MAX_RECT_SIZE as f32,
        _ => return None,
    };
    Some(vec![v])
}

/// GL_TEXTURE_RECTANGLE or its proxy (glTexImage2D's level and border rules).
pub(crate) fn is_rect_image(target: GLenum) -> bool {
    matches!(target, crate::enums::TEXTURE_RECTANGLE | PROXY_TEXTURE_RECTANGLE)
}
