//! Depth and depth-stencil texture images (ARB_depth_texture / EXT_packed_depth_stencil
//! formats in glTexImage2D), sampled and attached with glFramebufferTexture2D to
//! DEPTH_ATTACHMENT / STENCIL_ATTACHMENT.
//!
//! A texture whose chain is anchored by a depth level ([`crate::texture::TextureObject::chain_is_depth`])
//! lives in the backend's depth-stencil format: one image that an FBO renders depth (and
//! stencil) into at a level and that a unit samples as depth at full precision — piglit's
//! own `-fbo` framebuffer is a colour texture plus such a DEPTH_STENCIL texture. Data from
//! glTexImage/glTexSubImage is uploaded as depth floats (`shadow.rs`); the stencil half of
//! DEPTH_STENCIL data goes into the chain's stencil aspect ([`push_stencil`], for images
//! whose internal format has stencil), and glGetTexImage(DEPTH_STENCIL) reads it back
//! (`depthget.rs`). Units sample the depth (GL 2.1 has no stencil texturing).

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::fbo::Renderbuffer;
use crate::texture::TexTarget;
use crate::GLenum;

/// GL_DEPTH_STENCIL (EXT_packed_depth_stencil).
pub(crate) const DEPTH_STENCIL: GLenum = 0x84F9;
/// GL_UNSIGNED_INT_24_8 (EXT_packed_depth_stencil).
pub(crate) const UNSIGNED_INT_24_8: GLenum = 0x84FA;

/// GL_TEXTURE_STENCIL_SIZE (EXT_packed_depth_stencil), a glGetTexLevelParameter pname.
pub(crate) const TEXTURE_STENCIL_SIZE: GLenum = 0x88F1;

/// GL_DEPTH_COMPONENT32F (ARB_depth_buffer_float).
pub(crate) const DEPTH_COMPONENT32F: GLenum = 0x8CAC;
/// GL_DEPTH32F_STENCIL8 (ARB_depth_buffer_float).
pub(crate) const DEPTH32F_STENCIL8: GLenum = 0x8CAD;
/// GL_FLOAT_32_UNSIGNED_INT_24_8_REV (ARB_depth_buffer_float): an f32 depth, then a word
/// with the stencil index in its low 8 bits.
pub(crate) const FLOAT_32_UNSIGNED_INT_24_8_REV: GLenum = 0x8DAD;

/// Whether `ty` is one of the two depth-stencil types (DEPTH_STENCIL data).
pub(crate) fn is_ds_type(ty: GLenum) -> bool {
    matches!(ty, UNSIGNED_INT_24_8 | FLOAT_32_UNSIGNED_INT_24_8_REV)
}

/// Whether `internal` has a stencil half (DEPTH_STENCIL data's stencil indices).
pub(crate) fn has_stencil(internal: i32) -> bool {
    matches!(internal as GLenum, gl::DEPTH24_STENCIL8 | DEPTH_STENCIL | DEPTH32F_STENCIL8)
}

/// GL_TEXTURE_DEPTH_SIZE of a depth internal format: the bits ffvk keeps and reads back
/// (0 for other formats). DEPTH_COMPONENT16 keeps 16 as on llvmpipe; DEPTH_COMPONENT32
/// and DEPTH_COMPONENT32F 32 where the backend stores them so (`depth32`, D32_SFLOAT;
/// llvmpipe: Z32_UNORM / Z32_FLOAT), DEPTH32F_STENCIL8 32 where it has D32_SFLOAT_S8_UINT
/// (`depth32_stencil`; llvmpipe: Z32_FLOAT_S8X24_UINT), else 24; everything else 24, also DEPTH_COMPONENT
/// with UNSIGNED_INT data, which llvmpipe keeps at 32 (Z32_UNORM) and ffvk in the one
/// depth-stencil format of its other depth chains (`cmd::ChainStorage::DepthStencil`).
pub(crate) fn depth_bits(internal: i32, (depth32, depth32_stencil): (bool, bool)) -> i32 {
    match internal as GLenum {
        gl::DEPTH_COMPONENT16 => 16,
        _ if depth32 && is_depth32(internal) => 32,
        DEPTH32F_STENCIL8 if depth32_stencil => 32,
        _ if is_depth_internal(internal) => 24,
        _ => 0,
    }
}

/// Whether `internal` is a 32-bit depth format (DEPTH_COMPONENT32 or 32F): stored as
/// `cmd::ChainStorage::Depth32`.
pub(crate) fn is_depth32(internal: i32) -> bool {
    matches!(internal as GLenum, gl::DEPTH_COMPONENT32 | DEPTH_COMPONENT32F)
}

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
            | DEPTH_COMPONENT32F
            | DEPTH32F_STENCIL8
    )
}

/// The stencil indices of client DEPTH_STENCIL data (`w`×`h` under `store`, rows
/// bottom-first): the low 8 bits of each UNSIGNED_INT_24_8 word, or of the second word of
/// each FLOAT_32_UNSIGNED_INT_24_8_REV pixel, after UNPACK_SWAP_BYTES. As Mesa's
/// `_mesa_texstore_z24_s8` on its direct path (identity depth transfer), no INDEX_SHIFT,
/// INDEX_OFFSET or stencil map applies.
pub(crate) fn stencil_indices(
    store: &crate::pixels::PixelStore,
    swap: bool,
    (w, h): (usize, usize),
    ty: GLenum,
    p: &[u8],
) -> Vec<u8> {
    let swapped = crate::packed::swapped(swap, p, gl::UNSIGNED_INT);
    let p = swapped.as_deref().unwrap_or(p);
    let at = crate::readdepth::offset_of(store, w, ty);
    let word = if ty == FLOAT_32_UNSIGNED_INT_24_8_REV { 4 } else { 0 };
    let index = |x, y| {
        let o = at(x, y) + word;
        p.get(o..o + 4).map_or(0, |b| u32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as u8)
    };
    (0..h).flat_map(|y| (0..w).map(move |x| (x, y))).map(|(x, y)| index(x, y)).collect()
}

/// Records the upload of stencil indices into the region at `offset` of a level whose
/// internal format is `internal`: only a format with stencil keeps them (DEPTH_STENCIL
/// data into a depth-only image gives its depth alone, as Mesa).
pub(crate) fn push_stencil<B: Backend>(
    ctx: &mut GlContext<B>,
    (id, face, level): (u64, u32, u32),
    internal: i32,
    (offset, size): ((u32, u32), (u32, u32)),
    data: Vec<u8>,
) {
    if has_stencil(internal) && size.0 > 0 && size.1 > 0 {
        ctx.list.cmds.push(crate::cmd::Cmd::StencilUpload { id, face, level, offset, size, data });
    }
}

/// Whether glTexImage2D goes through [`tex_image`]: a depth internal format, or the
/// packed depth-stencil format or type (which only a depth internal format accepts).
pub(crate) fn takes(internal: i32, format: GLenum, ty: GLenum) -> bool {
    is_depth_internal(internal) || format == DEPTH_STENCIL || is_ds_type(ty)
}

/// glTexImage2D (or 1D) with a depth internal format and no data (data goes through
/// `shadow::tex_image`), after the display-list, Begin/End, target, level and border
/// checks, with Mesa's errors.
#[allow(clippy::too_many_arguments)]
pub(crate) fn tex_image<B: Backend>(
    ctx: &mut GlContext<B>,
    (t, face): (TexTarget, usize),
    target: GLenum,
    level: i32,
    internal: i32,
    (w, h): (i32, i32),
    border: i32,
    format: GLenum,
    ty: GLenum,
) {
    if let Err(e) = check(t, target, level, internal, (w, h), border, format, ty) {
        return ctx.set_error(e);
    }
    let level_def = (w > 0 && h > 0).then_some(crate::texture::Level {
        width: w as u32,
        height: h as u32,
        depth: 1,
        base: crate::pixels::BaseFormat::Intensity,
        internal,
    });
    // No data: GL leaves the texels undefined until something renders into them.
    if crate::texcalls::define_level(ctx, t, face, level as usize, level_def).is_some() {
        crate::texcalls::auto_mipmap(ctx, t, level as usize);
    }
}

/// The depth (or depth-stencil) texture image attached as (texture name, level, cube
/// face; 0 for other targets): the texture's backend chain, the image's internal format
/// and size, its level and face, when the chain is stored in a depth format (so the
/// backend can attach it).
pub(crate) fn attached<B: Backend>(
    ctx: &GlContext<B>,
    (name, level, face): (u32, i32, u32),
) -> Option<(Renderbuffer, u32, u32)> {
    let obj = ctx.textures.objects.get(&name)?;
    if !obj.chain_is_depth() || level < 0 {
        return None;
    }
    let l = obj.level(face as usize, level as usize)?;
    if !is_depth_internal(l.internal) {
        return None;
    }
    let rb = Renderbuffer { id: obj.id, internal: l.internal as GLenum, size: (l.width, l.height) };
    Some((rb, level as u32, face))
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
    check_format(internal, format, ty)?;
    if t == TexTarget::Tex3D {
        // Mesa: depth formats have no 3D images (cube maps they have, as GL 3.0).
        return Err(gl::INVALID_OPERATION);
    }
    crate::texcalls::check_level(target, level, w, h, border).map(|_| ())
}

/// The format/type checks of a depth internal format, format or type, in Mesa's order:
/// the type, the packed type's format, the format's types, then internal format against
/// format.
pub(crate) fn check_format(internal: i32, format: GLenum, ty: GLenum) -> Result<(), GLenum> {
    let known_format = crate::pixels::format_components(format).is_some()
        || matches!(format, gl::COLOR_INDEX | gl::DEPTH_COMPONENT | gl::STENCIL_INDEX | DEPTH_STENCIL);
    if !known_format || !crate::pixels::is_pixel_type(ty) && !is_ds_type(ty) {
        return Err(gl::INVALID_ENUM);
    }
    if is_ds_type(ty) && format != DEPTH_STENCIL {
        return Err(gl::INVALID_OPERATION);
    }
    if format == DEPTH_STENCIL && !is_ds_type(ty) || ty == gl::BITMAP {
        return Err(gl::INVALID_ENUM);
    }
    if !matches!(format, gl::DEPTH_COMPONENT | DEPTH_STENCIL) || !is_depth_internal(internal) {
        return Err(gl::INVALID_OPERATION);
    }
    Ok(())
}
