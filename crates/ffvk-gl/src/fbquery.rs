//! glGetFramebufferAttachmentParameteriv (EXT/ARB_framebuffer_object): what is attached
//! where, with Mesa's errors (llvmpipe's GL 2.1 context has ARB_framebuffer_object, so the
//! default framebuffer is queryable too, by its own attachment names).

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::fbo::{color_index, fb_target};
use crate::texture::TexTarget;
use crate::GLenum;

/// GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE.
pub const OBJECT_TYPE: GLenum = 0x8CD0;
/// GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME.
pub const OBJECT_NAME: GLenum = 0x8CD1;
/// GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL.
pub const TEXTURE_LEVEL: GLenum = 0x8CD2;
/// GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE.
pub const TEXTURE_CUBE_MAP_FACE: GLenum = 0x8CD3;
/// GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_3D_ZOFFSET.
pub const TEXTURE_3D_ZOFFSET: GLenum = 0x8CD4;
/// GL_FRAMEBUFFER_DEFAULT: OBJECT_TYPE of a default-framebuffer buffer that exists.
const FRAMEBUFFER_DEFAULT: GLenum = 0x8218;

/// What one attachment point holds.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Att {
    None,
    /// A default-framebuffer buffer.
    Default,
    Renderbuffer(u32),
    /// Texture name, level, cube face target (0 unless a cube map).
    Texture(u32, i32, GLenum),
}

/// The attachment `attachment` of the default framebuffer (Mesa's names for it), or None
/// for a name that is none of them.
fn default_att<B: Backend>(ctx: &GlContext<B>, attachment: GLenum) -> Option<Att> {
    let some = |b: bool| Some(if b { Att::Default } else { Att::None });
    match attachment {
        gl::FRONT | gl::FRONT_LEFT | gl::BACK_LEFT => some(true),
        gl::FRONT_RIGHT | gl::BACK_RIGHT => some(false),
        gl::DEPTH => some(true),
        gl::STENCIL => some(ctx.backend.default_stencil_bits() > 0),
        _ => None,
    }
}

/// A texture attachment's record: the face target only where the texture is a cube map.
fn tex_att<B: Backend>(ctx: &GlContext<B>, texture: u32, level: i32, face: usize) -> Att {
    let cube = ctx.textures.objects.get(&texture).and_then(|t| t.target) == Some(TexTarget::CubeMap);
    Att::Texture(texture, level, if cube { gl::TEXTURE_CUBE_MAP_POSITIVE_X + face as u32 } else { 0 })
}

/// The attachment `attachment` of framebuffer object `name`; None (with Mesa's error
/// recorded) for a name that is not an attachment point.
fn fbo_att<B: Backend>(ctx: &mut GlContext<B>, name: u32, attachment: GLenum) -> Option<Att> {
    let Some(Some(f)) = ctx.fbo.fbos.get(&name).copied() else { return Some(Att::None) };
    let depth = || match (f.depth_rb, f.depth_tex) {
        (Some(rb), _) => Att::Renderbuffer(rb),
        (_, Some((t, l, face))) => tex_att(ctx, t, l, face as usize),
        _ => Att::None,
    };
    let stencil = || match (f.stencil_rb, f.stencil_tex) {
        (Some(rb), _) => Att::Renderbuffer(rb),
        (_, Some((t, l, face))) => tex_att(ctx, t, l, face as usize),
        _ => Att::None,
    };
    if let Some(i) = color_index(attachment) {
        return Some(match (f.color_rbs[i], f.colors[i]) {
            (Some(rb), _) => Att::Renderbuffer(rb),
            (_, Some(a)) => {
                let face = crate::texture::image_target(a.target).map_or(0, |(_, face)| face);
                tex_att(ctx, a.texture, a.level, face)
            }
            _ => Att::None,
        });
    }
    match attachment {
        gl::DEPTH_ATTACHMENT => Some(depth()),
        gl::STENCIL_ATTACHMENT => Some(stencil()),
        gl::DEPTH_STENCIL_ATTACHMENT => {
            let (d, s) = (depth(), stencil());
            if d != s {
                ctx.set_error_why(gl::INVALID_OPERATION, format_args!("DEPTH and STENCIL attachments differ"));
                return None;
            }
            Some(d)
        }
        _ if (gl::COLOR_ATTACHMENT0..gl::COLOR_ATTACHMENT0 + 16).contains(&attachment) => {
            ctx.set_error_why(
                gl::INVALID_OPERATION,
                format_args!("MAX_COLOR_ATTACHMENTS is {}", crate::fbo::MAX_COLOR),
            );
            None
        }
        _ => {
            ctx.set_error(gl::INVALID_ENUM);
            None
        }
    }
}

/// glGetFramebufferAttachmentParameteriv for one value; None (nothing written) where GL
/// records an error.
pub(crate) fn get<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    attachment: GLenum,
    pname: GLenum,
) -> Option<i32> {
    if ctx.in_begin() {
        return None;
    }
    if !fb_target(target) {
        ctx.set_error(gl::INVALID_ENUM);
        return None;
    }
    let bound = if target == gl::READ_FRAMEBUFFER { ctx.fbo.read_bound } else { ctx.fbo.bound };
    let att = if bound == 0 {
        match default_att(ctx, attachment) {
            Some(a) => a,
            None => {
                ctx.set_error(gl::INVALID_ENUM);
                return None;
            }
        }
    } else {
        fbo_att(ctx, bound, attachment)?
    };
    // Texture pnames of an empty point are INVALID_OPERATION (desktop GL), of a
    // renderbuffer or default buffer INVALID_ENUM, as any unknown pname.
    let texture_only = |ctx: &mut GlContext<B>, v: &dyn Fn(i32, GLenum) -> i32| match att {
        Att::Texture(_, l, face) => Some(v(l, face)),
        Att::None => {
            ctx.set_error(gl::INVALID_OPERATION);
            None
        }
        _ => {
            ctx.set_error(gl::INVALID_ENUM);
            None
        }
    };
    match pname {
        OBJECT_TYPE => Some(match att {
            Att::None => gl::NONE,
            Att::Default => FRAMEBUFFER_DEFAULT,
            Att::Renderbuffer(_) => gl::RENDERBUFFER,
            Att::Texture(..) => gl::TEXTURE,
        } as i32),
        OBJECT_NAME => match att {
            Att::Renderbuffer(n) | Att::Texture(n, ..) => Some(n as i32),
            // Mesa's window-system buffers are renderbuffers without a name.
            Att::Default | Att::None => Some(0),
        },
        TEXTURE_LEVEL => texture_only(ctx, &|l, _| l),
        TEXTURE_CUBE_MAP_FACE => texture_only(ctx, &|_, face| face as i32),
        // No 3D slice can be attached (glFramebufferTexture3D is not implemented): 0.
        TEXTURE_3D_ZOFFSET => texture_only(ctx, &|_, _| 0),
        _ => {
            ctx.set_error(gl::INVALID_ENUM);
            None
        }
    }
}
