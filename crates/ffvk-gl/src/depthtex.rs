//! Depth and depth-stencil texture images as framebuffer attachments
//! (ARB_depth_texture / EXT_packed_depth_stencil formats in glTexImage2D, attached with
//! glFramebufferTexture2D to DEPTH_ATTACHMENT / STENCIL_ATTACHMENT).
//!
//! Programs render depth (and stencil) into such a texture through an FBO — piglit's own
//! `-fbo` framebuffer is a colour texture plus a DEPTH_STENCIL texture. The image lives in
//! the backend's depth-stencil image kind, exactly like a depth renderbuffer. Such an image
//! is not sampled (reported at the draw, `shadow::report_unsampled`); depth images given
//! data (glTexImage) or copied from the depth buffer (glCopyTexImage) are sampled
//! textures instead (`shadow.rs`). DEPTH_STENCIL data is not uploaded (reported).

use crate::cmd::Cmd;
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::fbo::Renderbuffer;
use crate::texture::TexTarget;
use crate::GLenum;

/// GL_DEPTH_STENCIL (EXT_packed_depth_stencil).
pub(crate) const DEPTH_STENCIL: GLenum = 0x84F9;
/// GL_UNSIGNED_INT_24_8 (EXT_packed_depth_stencil).
pub(crate) const UNSIGNED_INT_24_8: GLenum = 0x84FA;

/// Whether `internal` is a depth or depth-stencil texture internal format.
pub(crate) fn is_depth_internal(internal: i32) -> bool {
    matches!(
        internal as GLenum,
        gl::DEPTH_COMPONENT
            | gl::DEPTH_COMPONENT16
            | gl::DEPTH_COMPONENT24
            | gl::DEPTH_COMPONENT32
            | gl::DEPTH24_STENCIL8
            | DEPTH_STENCIL
    )
}

/// Whether glTexImage2D goes through [`tex_image`]: a depth internal format, or the
/// packed depth-stencil format or type (which only a depth internal format accepts).
pub(crate) fn takes(internal: i32, format: GLenum, ty: GLenum) -> bool {
    is_depth_internal(internal) || format == DEPTH_STENCIL || ty == UNSIGNED_INT_24_8
}

/// glTexImage2D (or 1D) with a depth internal format, after the display-list, Begin/End,
/// target, level and border checks, with Mesa's errors.
#[allow(clippy::too_many_arguments)]
pub(crate) fn tex_image<B: Backend>(
    ctx: &mut GlContext<B>,
    t: TexTarget,
    target: GLenum,
    level: i32,
    internal: i32,
    (w, h): (i32, i32),
    border: i32,
    format: GLenum,
    ty: GLenum,
    has_pixels: bool,
) {
    if let Err(e) = check(t, target, level, internal, (w, h), border, format, ty) {
        return ctx.set_error(e);
    }
    if has_pixels {
        ctx.report(format_args!(
            "depth-stencil texture contents are not uploaded (the image is only usable as a framebuffer attachment)"
        ));
    }
    let name = crate::texcalls::bound_name(ctx, t);
    let key = (name, level);
    // A redefinition replaces the image; attachments follow the (name, level).
    if let Some(old) = ctx.fbo.depth_textures.remove(&key) {
        ctx.list.cmds.push(Cmd::DeleteTexture { id: old.id });
    }
    if w > 0 && h > 0 {
        let id = ctx.textures.next_id;
        ctx.textures.next_id += 1;
        let size = (w as u32, h as u32);
        ctx.list.cmds.push(Cmd::RenderbufferAlloc { id, size, depth: true });
        ctx.fbo.depth_textures.insert(key, Renderbuffer { id, internal: internal as GLenum, size });
    }
    ctx.dirty();
}

/// glTexImage's checks of a depth internal format, format or type, in Mesa's order.
#[allow(clippy::too_many_arguments)]
pub(crate) fn check(
    t: TexTarget,
    target: GLenum,
    level: i32,
    internal: i32,
    (w, h): (i32, i32),
    border: i32,
    format: GLenum,
    ty: GLenum,
) -> Result<(), GLenum> {
    // Mesa's order: the type, the packed type's format, the format's types, then
    // internal format against format.
    let known_format = crate::pixels::format_components(format).is_some()
        || matches!(format, gl::COLOR_INDEX | gl::DEPTH_COMPONENT | gl::STENCIL_INDEX | DEPTH_STENCIL);
    if !known_format || !crate::pixels::is_pixel_type(ty) && ty != UNSIGNED_INT_24_8 {
        return Err(gl::INVALID_ENUM);
    }
    if ty == UNSIGNED_INT_24_8 && format != DEPTH_STENCIL {
        return Err(gl::INVALID_OPERATION);
    }
    if format == DEPTH_STENCIL && ty != UNSIGNED_INT_24_8 || ty == gl::BITMAP {
        return Err(gl::INVALID_ENUM);
    }
    if !matches!(format, gl::DEPTH_COMPONENT | DEPTH_STENCIL) || !is_depth_internal(internal) {
        return Err(gl::INVALID_OPERATION);
    }
    if t == TexTarget::CubeMap {
        // GL 3.0 allows depth cube maps; GL 2.1 and Mesa's compatibility path do not.
        return Err(gl::INVALID_OPERATION);
    }
    crate::texcalls::check_level(target, level, w, h, border).map(|_| ())
}

/// Drops the attachment image of (name, level) that a sampled redefinition replaces.
pub(crate) fn forget<B: Backend>(ctx: &mut GlContext<B>, name: u32, level: i32) {
    if let Some(old) = ctx.fbo.depth_textures.remove(&(name, level)) {
        ctx.list.cmds.push(Cmd::DeleteTexture { id: old.id });
    }
}

/// Frees the depth images of a deleted texture.
pub(crate) fn delete<B: Backend>(ctx: &mut GlContext<B>, name: u32) {
    let keys: Vec<_> = ctx.fbo.depth_textures.keys().filter(|k| k.0 == name).copied().collect();
    for k in keys {
        if let Some(img) = ctx.fbo.depth_textures.remove(&k) {
            ctx.list.cmds.push(Cmd::DeleteTexture { id: img.id });
        }
    }
}
