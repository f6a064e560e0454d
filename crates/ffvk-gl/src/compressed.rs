//! glCompressedTexImage2D / glCompressedTexSubImage2D (GL 1.3) for the block formats of
//! EXT_texture_compression_s3tc and the unsigned ones of ARB_texture_compression_rgtc.
//! The blocks are decoded on the CPU (`texdecode.rs`) into the RGBA8 storage every texture
//! has, so every sampler path works unchanged; the level keeps the compressed internal
//! format for TEXTURE_COMPRESSED / TEXTURE_COMPRESSED_IMAGE_SIZE. Errors in Mesa's order.

use crate::cmd::Cmd;
use crate::consts as gl;
use crate::context::GlContext;
use crate::pixels::BaseFormat;
use crate::texdecode::{decode, BlockFormat};
use crate::texture::{image_target, Level, TexTarget, MAX_LEVELS};
use crate::{Backend, GLenum};

/// GL_COMPRESSED_RGB_S3TC_DXT1_EXT.
pub const COMPRESSED_RGB_S3TC_DXT1: GLenum = 0x83F0;
/// GL_COMPRESSED_RGBA_S3TC_DXT1_EXT.
pub const COMPRESSED_RGBA_S3TC_DXT1: GLenum = 0x83F1;
/// GL_COMPRESSED_RGBA_S3TC_DXT3_EXT.
pub const COMPRESSED_RGBA_S3TC_DXT3: GLenum = 0x83F2;
/// GL_COMPRESSED_RGBA_S3TC_DXT5_EXT.
pub const COMPRESSED_RGBA_S3TC_DXT5: GLenum = 0x83F3;
/// GL_COMPRESSED_RED_RGTC1.
pub const COMPRESSED_RED_RGTC1: GLenum = 0x8DBB;
/// GL_COMPRESSED_RG_RGTC2.
pub const COMPRESSED_RG_RGTC2: GLenum = 0x8DBD;

/// The formats glGet(COMPRESSED_TEXTURE_FORMATS) lists, those of Mesa's list ffvk decodes:
/// no RGTC format (the RGTC spec keeps them out) and not RGBA_DXT1 (Mesa leaves it out
/// for its 1-bit alpha; llvmpipe lists FXT1 and ETC2 formats ffvk does not decode).
pub const LISTED_FORMATS: [GLenum; 3] =
    [COMPRESSED_RGB_S3TC_DXT1, COMPRESSED_RGBA_S3TC_DXT3, COMPRESSED_RGBA_S3TC_DXT5];

/// The block format and base format of a compressed internal format ffvk decodes.
/// RGTC's RED/RG are stored as RGB with the missing channels 0 (GL's expansion of RED/RG
/// texels: blue 0, alpha 1; texture environments treat them as RGB).
pub fn block_format(internal: GLenum) -> Option<(BlockFormat, BaseFormat)> {
    Some(match internal {
        COMPRESSED_RGB_S3TC_DXT1 => (BlockFormat::Dxt1Rgb, BaseFormat::Rgb),
        COMPRESSED_RGBA_S3TC_DXT1 => (BlockFormat::Dxt1Rgba, BaseFormat::Rgba),
        COMPRESSED_RGBA_S3TC_DXT3 => (BlockFormat::Dxt3, BaseFormat::Rgba),
        COMPRESSED_RGBA_S3TC_DXT5 => (BlockFormat::Dxt5, BaseFormat::Rgba),
        COMPRESSED_RED_RGTC1 => (BlockFormat::Red, BaseFormat::Rgb),
        COMPRESSED_RG_RGTC2 => (BlockFormat::Rg, BaseFormat::Rgb),
        _ => return None,
    })
}

/// Whether a level's internal format is a compressed one (TEXTURE_COMPRESSED).
pub fn is_compressed(internal: i32) -> bool {
    block_format(internal as GLenum).is_some()
}

/// TEXTURE_COMPRESSED_IMAGE_SIZE of a level, None when it is not compressed
/// (GL: INVALID_OPERATION).
pub fn image_size(l: &Level) -> Option<i32> {
    let (f, _) = block_format(l.internal as GLenum)?;
    Some((f.image_bytes(l.width as usize, l.height as usize) * l.depth as usize) as i32)
}

/// A recorded glCompressedTexImage2D / glCompressedTexSubImage2D.
#[derive(Clone, Debug)]
pub(crate) struct CompressedOp {
    pub(crate) target: GLenum,
    pub(crate) level: i32,
    /// Internal format (image) or format (sub-image).
    pub(crate) format: GLenum,
    /// (0, 0) for the image; the offset for a sub-image.
    pub(crate) offset: (i32, i32),
    pub(crate) size: (i32, i32),
    /// Border (image; 0 for a sub-image).
    pub(crate) border: i32,
    pub(crate) data: Vec<u8>,
    /// Which call.
    pub(crate) call: Call,
}

/// The compressed-image calls.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Call {
    Image2D,
    SubImage2D,
    /// glCompressedTexImage1D / SubImage1D / Image3D: GL's error only (no format of a
    /// GL 2.1 context has a 1D or 3D form), so only the target is kept.
    Image1D,
    SubImage1D,
    Image3D,
    SubImage3D,
}

/// Replays a recorded call.
pub(crate) fn replay<B: Backend>(ctx: &mut GlContext<B>, o: &CompressedOp) {
    match o.call {
        Call::SubImage2D => tex_sub_image_2d(ctx, o.target, o.level, o.offset, o.size, o.format, &o.data),
        Call::Image2D => tex_image_2d(ctx, o.target, o.level, o.format, o.size, o.border, &o.data),
        other => no_1d_3d_form(ctx, other, o.target),
    }
}

/// glCompressedTexImage1D/3D and glCompressedTexSubImage1D/3D: as llvmpipe (Mesa 22.3)
/// answers them in a GL 2.1 context for every format, known or not: INVALID_ENUM, but
/// INVALID_OPERATION for a 3D sub-image of GL_TEXTURE_3D (the target is legal, and no
/// 3D image can be compressed). Compiled into display lists as GL says.
pub(crate) fn no_1d_3d_form<B: Backend>(ctx: &mut GlContext<B>, call: Call, target: GLenum) {
    let rec = || CompressedOp {
        target,
        level: 0,
        format: 0,
        offset: (0, 0),
        size: (0, 0),
        border: 0,
        data: Vec::new(),
        call,
    };
    if record(ctx, rec) || ctx.in_begin() {
        return;
    }
    let name = match call {
        Call::Image1D => "glCompressedTexImage1D",
        Call::SubImage1D => "glCompressedTexSubImage1D",
        Call::Image3D => "glCompressedTexImage3D",
        _ => "glCompressedTexSubImage3D",
    };
    let e = if call == Call::SubImage3D && target == gl::TEXTURE_3D { gl::INVALID_OPERATION } else { gl::INVALID_ENUM };
    ctx.set_error_why(e, format_args!("{name}: no compressed format has a 1D or 3D form in a GL 2.1 context"));
}

fn record<B: Backend>(ctx: &mut GlContext<B>, op: impl FnOnce() -> CompressedOp) -> bool {
    ctx.record(|| crate::lists::ListOp::Compressed(Box::new(op())))
}

fn unknown<B: Backend>(ctx: &mut GlContext<B>, call: &str, format: GLenum) {
    ctx.set_error_why(
        gl::INVALID_ENUM,
        format_args!(
            "{call}: 0x{format:04X} is not a compressed format ffvk decodes (S3TC DXT1/3/5, RGTC1/2 unsigned)"
        ),
    );
}

/// glCompressedTexImage2D; `data.len()` is imageSize.
pub(crate) fn tex_image_2d<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    level: i32,
    internal: GLenum,
    (w, h): (i32, i32),
    border: i32,
    data: &[u8],
) {
    let proxy = crate::proxy::proxy_slot(target);
    // Proxy requests execute immediately, also while compiling (GL 2.1 §5.4).
    if proxy.is_none()
        && record(ctx, || CompressedOp {
            target,
            level,
            format: internal,
            offset: (0, 0),
            size: (w, h),
            border,
            data: data.to_vec(),
            call: Call::Image2D,
        })
    {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    let face = match (image_target(target), proxy) {
        (Some((_, face)), _) => face,
        (None, Some(_)) => 0,
        (None, None) => return ctx.set_error(gl::INVALID_ENUM),
    };
    let Some((f, base)) = block_format(internal) else { return unknown(ctx, "glCompressedTexImage2D", internal) };
    if let Some(slot) = proxy {
        let l = level.max(0) as usize;
        if border != 0 {
            return ctx.set_error(gl::INVALID_OPERATION);
        }
        if level < 0 || l >= MAX_LEVELS || w < 0 || h < 0 {
            return ctx.set_error(gl::INVALID_VALUE);
        }
        return crate::proxy::tex_image_proxy(ctx, slot, l, internal as i32, base, (w, h), 0);
    }
    // Mesa on desktop GL: no compressed format has borders, INVALID_OPERATION.
    if border != 0 {
        return ctx.set_error_why(gl::INVALID_OPERATION, format_args!("glCompressedTexImage2D: border {border}"));
    }
    if let Err(e) = crate::texcalls::check_level(target, level, w, h, border) {
        return ctx.set_error(e);
    }
    let need = f.image_bytes(w as usize, h as usize);
    if data.len() != need {
        return ctx.set_error_why(
            gl::INVALID_VALUE,
            format_args!("glCompressedTexImage2D: imageSize {} for {w}x{h}, {need} expected", data.len()),
        );
    }
    let t = image_target(target).map_or(TexTarget::Tex2D, |(t, _)| t);
    let lvl = (w > 0 && h > 0).then_some(Level {
        width: w as u32,
        height: h as u32,
        depth: 1,
        base,
        internal: internal as i32,
    });
    let Some(id) = crate::texcalls::define_level(ctx, t, face, level as usize, lvl) else { return };
    if lvl.is_some() {
        let texels = decode(f, w as usize, h as usize, data);
        ctx.list.cmds.push(Cmd::TexUpload {
            id,
            face: face as u32,
            level: level as u32,
            offset: (0, 0),
            size: (w as u32, h as u32),
            data: texels,
        });
    }
    crate::texcalls::auto_mipmap(ctx, t, level as usize);
}

/// glCompressedTexSubImage2D; `data.len()` is imageSize.
pub(crate) fn tex_sub_image_2d<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    level: i32,
    (x, y): (i32, i32),
    (w, h): (i32, i32),
    format: GLenum,
    data: &[u8],
) {
    let rec = || CompressedOp {
        target,
        level,
        format,
        offset: (x, y),
        size: (w, h),
        border: 0,
        data: data.to_vec(),
        call: Call::SubImage2D,
    };
    if record(ctx, rec) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    let Some((t, face)) = image_target(target) else { return ctx.set_error(gl::INVALID_ENUM) };
    if level < 0 || level as usize >= MAX_LEVELS {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    let Some(obj) = crate::texcalls::active_object(ctx, t) else { return ctx.set_error(gl::INVALID_OPERATION) };
    let id = obj.id;
    let Some(l) = obj.level(face, level as usize).copied() else { return ctx.set_error(gl::INVALID_OPERATION) };
    if l.internal != format as i32 {
        return ctx.set_error_why(
            gl::INVALID_OPERATION,
            format_args!("glCompressedTexSubImage2D: format 0x{format:04X} is not the image's internal format"),
        );
    }
    // The image's format is one ffvk decoded, so `format` (equal to it) is too.
    let Some((f, _)) = block_format(format) else { return unknown(ctx, "glCompressedTexSubImage2D", format) };
    let (lw, lh) = (l.width as i32, l.height as i32);
    if w < 0 || h < 0 || x < 0 || y < 0 || x + w > lw || y + h > lh {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    // Whole blocks only: offsets on the 4×4 grid, sizes multiples of 4 unless at the edge.
    if x % 4 != 0 || y % 4 != 0 || (w % 4 != 0 && x + w != lw) || (h % 4 != 0 && y + h != lh) {
        return ctx.set_error_why(
            gl::INVALID_OPERATION,
            format_args!("glCompressedTexSubImage2D: region ({x}, {y}) {w}x{h} is not block aligned"),
        );
    }
    let need = f.image_bytes(w as usize, h as usize);
    if data.len() != need {
        return ctx.set_error_why(
            gl::INVALID_VALUE,
            format_args!("glCompressedTexSubImage2D: imageSize {} for {w}x{h}, {need} expected", data.len()),
        );
    }
    if w == 0 || h == 0 {
        return;
    }
    ctx.list.cmds.push(Cmd::TexUpload {
        id,
        face: face as u32,
        level: level as u32,
        offset: (x as u32, y as u32),
        size: (w as u32, h as u32),
        data: decode(f, w as usize, h as usize, data),
    });
    crate::texcalls::auto_mipmap(ctx, t, level as usize);
}

/// glGet of NUM_COMPRESSED_TEXTURE_FORMATS / COMPRESSED_TEXTURE_FORMATS.
pub(crate) fn get(pname: GLenum) -> Option<Vec<f32>> {
    match pname {
        gl::NUM_COMPRESSED_TEXTURE_FORMATS => Some(vec![LISTED_FORMATS.len() as f32]),
        gl::COMPRESSED_TEXTURE_FORMATS => Some(LISTED_FORMATS.iter().map(|&f| f as f32).collect()),
        _ => None,
    }
}
