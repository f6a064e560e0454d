//! Sampled depth textures (ARB_depth_texture, GL 1.4): glTexImage1D/2D of DEPTH_COMPONENT
//! with client data, and the depth parameters DEPTH_TEXTURE_MODE, TEXTURE_COMPARE_MODE and
//! TEXTURE_COMPARE_FUNC (ARB_shadow) of a texture object.
//!
//! A depth texture's chain is stored in the backend's depth-stencil format (`depthtex.rs`):
//! uploads carry f32 depth values, the backend samples the depth aspect as (d, d, d, d) at
//! the format's precision, and the draw's unit expands it as DEPTH_TEXTURE_MODE's base
//! format (LUMINANCE, INTENSITY, ALPHA) without a new upload when the mode changes
//! ([`mode_base`] in `resolve_unit`). The same image is what an FBO renders depth into.

use crate::cmd::Cmd;
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::enums::CompareFunc;
use crate::pixels::{self, BaseFormat};
use crate::query::Queried;
use crate::texture::{Level, TexTarget};
use crate::GLenum;

/// GL_DEPTH_TEXTURE_MODE.
pub const DEPTH_TEXTURE_MODE: GLenum = 0x884B;
/// GL_TEXTURE_COMPARE_MODE.
pub const TEXTURE_COMPARE_MODE: GLenum = 0x884C;
/// GL_TEXTURE_COMPARE_FUNC.
pub const TEXTURE_COMPARE_FUNC: GLenum = 0x884D;
/// GL_COMPARE_R_TO_TEXTURE.
pub const COMPARE_R_TO_TEXTURE: GLenum = 0x884E;

/// A texture object's depth-texture parameters (GL 2.1 table 6.16; initial LUMINANCE,
/// NONE, LEQUAL).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct DepthParams {
    /// GL_DEPTH_TEXTURE_MODE as a base format: Luminance, Intensity or Alpha.
    pub mode: BaseFormat,
    /// GL_TEXTURE_COMPARE_MODE is COMPARE_R_TO_TEXTURE.
    pub compare: bool,
    /// GL_TEXTURE_COMPARE_FUNC.
    pub func: CompareFunc,
}

impl DepthParams {
    /// GL's initial values.
    pub const fn new() -> Self {
        Self { mode: BaseFormat::Luminance, compare: false, func: CompareFunc::Lequal }
    }
}

impl Default for DepthParams {
    fn default() -> Self {
        Self::new()
    }
}

/// Whether `pname` is one of the depth parameters.
pub(crate) fn is_param(pname: GLenum) -> bool {
    matches!(pname, DEPTH_TEXTURE_MODE | TEXTURE_COMPARE_MODE | TEXTURE_COMPARE_FUNC)
}

/// glTexParameter of a depth parameter: Mesa's INVALID_ENUM for a value it does not take
/// (nothing changed), else None.
pub(crate) fn set(d: &mut DepthParams, pname: GLenum, e: GLenum) -> Option<GLenum> {
    match pname {
        DEPTH_TEXTURE_MODE => {
            d.mode = match e {
                gl::LUMINANCE => BaseFormat::Luminance,
                gl::INTENSITY => BaseFormat::Intensity,
                gl::ALPHA => BaseFormat::Alpha,
                _ => return Some(gl::INVALID_ENUM),
            }
        }
        TEXTURE_COMPARE_MODE => {
            d.compare = match e {
                gl::NONE => false,
                COMPARE_R_TO_TEXTURE => true,
                _ => return Some(gl::INVALID_ENUM),
            }
        }
        _ => match CompareFunc::try_from(e) {
            Ok(f) => d.func = f,
            Err(_) => return Some(gl::INVALID_ENUM),
        },
    }
    None
}

/// glGetTexParameter of a depth parameter.
pub(crate) fn get(d: &DepthParams, pname: GLenum) -> Queried {
    let v = match pname {
        DEPTH_TEXTURE_MODE => match d.mode {
            BaseFormat::Intensity => gl::INTENSITY,
            BaseFormat::Alpha => gl::ALPHA,
            _ => gl::LUMINANCE,
        },
        TEXTURE_COMPARE_MODE if d.compare => COMPARE_R_TO_TEXTURE,
        TEXTURE_COMPARE_MODE => gl::NONE,
        _ => d.func.gl(),
    };
    Queried::Ints(vec![v as i32])
}

/// Whether glTexImage with these arguments uploads depth data here (DEPTH_COMPONENT data
/// into any depth format, DEPTH_STENCIL data's depth half).
pub(crate) fn uploads(internal: i32, format: GLenum) -> bool {
    matches!(format, gl::DEPTH_COMPONENT | crate::depthtex::DEPTH_STENCIL)
        && crate::depthtex::is_depth_internal(internal)
}

/// The base format a unit expands a depth (or depth-stencil: GL samples its depth)
/// texture's texel as: DEPTH_TEXTURE_MODE.
pub(crate) fn mode_base(levels_internal: i32, d: &DepthParams) -> Option<BaseFormat> {
    crate::depthtex::is_depth_internal(levels_internal).then_some(d.mode)
}

/// Client depth data (DEPTH_COMPONENT of any type, or DEPTH_STENCIL's UNSIGNED_INT_24_8
/// whose depth is the high 24 bits) through DEPTH_SCALE/BIAS, as the f32 bytes a depth
/// chain's upload carries.
fn depth_bytes<B: Backend>(
    ctx: &GlContext<B>,
    store: &crate::pixels::PixelStore,
    (w, h): (usize, usize),
    ty: GLenum,
    p: &[u8],
) -> Vec<u8> {
    if ty == crate::depthtex::FLOAT_32_UNSIGNED_INT_24_8_REV {
        // The f32 depth of each 8-byte pixel (the stencil word is not kept).
        let at = crate::readdepth::offset_of(store, w, ty);
        let value = |x, y| {
            let o: usize = at(x, y);
            p.get(o..o + 4).map_or(0.0, |b| f32::from_ne_bytes([b[0], b[1], b[2], b[3]]))
        };
        let depth = (0..h).flat_map(|y| (0..w).map(move |x| (x, y))).map(|(x, y)| value(x, y));
        return depth.flat_map(|d| ctx.raster.pixel.depth(d).clamp(0.0, 1.0).to_le_bytes()).collect();
    }
    if ty == crate::depthtex::UNSIGNED_INT_24_8 {
        // The high 24 bits of each word as the float of that 24-bit value, which the
        // backend's 24-bit depth takes back exactly (as Mesa copies the words).
        let swapped = crate::packed::swapped(ctx.raster.pixel.swap_bytes[0], p, gl::UNSIGNED_INT);
        let p = swapped.as_deref().unwrap_or(p);
        let at = crate::readdepth::offset_of(store, w, ty);
        let word = |x, y| {
            let o: usize = at(x, y);
            p.get(o..o + 4).map_or(0, |b| u32::from_ne_bytes([b[0], b[1], b[2], b[3]]))
        };
        let depth = (0..h).flat_map(|y| (0..w).map(move |x| (x, y))).map(|(x, y)| word(x, y) >> 8);
        let p = &ctx.raster.pixel;
        return depth.flat_map(|z| p.depth(crate::readdepth::depth_float(z)).clamp(0.0, 1.0).to_le_bytes()).collect();
    }
    let swapped = crate::packed::swapped(ctx.raster.pixel.swap_bytes[0], p, ty);
    let depth = pixels::unpack_components(store, w, h, ty, swapped.as_deref().unwrap_or(p));
    depth.iter().flat_map(|&d| ctx.raster.pixel.depth(d).clamp(0.0, 1.0).to_le_bytes()).collect()
}

/// The unit's comparison for the shader key ([`crate::key::FragmentUnitKey::shadow`]).
/// `resolve_unit` clears `compare` for a texture that is not a depth texture (GL: the
/// comparison applies to depth textures only).
pub(crate) fn key(u: &crate::cmd::BoundUnit) -> u8 {
    let d = &u.params.depth;
    if !d.compare {
        return 0;
    }
    let func = (d.func.gl() - gl::NEVER) as u8 + 1;
    let bilinear = u.params.mag_filter == crate::enums::MagFilter::Linear
        && u.params.min_filter == crate::enums::MinFilter::Linear;
    func | if bilinear { 16 } else { 0 }
}

/// glTexImage1D/2D of DEPTH_COMPONENT (or DEPTH_STENCIL) data into a depth internal format, after the checks
/// `texcalls::tex_image_2d` makes before the depth branch.
#[allow(clippy::too_many_arguments)]
pub(crate) fn tex_image<B: Backend>(
    ctx: &mut GlContext<B>,
    (t, face): (TexTarget, usize),
    target: GLenum,
    level: i32,
    internal: i32,
    (w, h): (i32, i32),
    border: i32,
    (format, ty): (GLenum, GLenum),
    p: &[u8],
) {
    if let Err(e) = crate::depthtex::check(t, target, level, internal, (w, h), border, format, ty) {
        return ctx.set_error(e);
    }
    let one_d = t == TexTarget::Tex1D;
    let full = (w as usize, h as usize);
    // As for colour images: Mesa strips a border and keeps the inner image.
    let mut store = ctx.textures.unpack;
    let (w, h) = if border == 1 && w >= 2 && (one_d || h >= 2) {
        store.row_length = if store.row_length > 0 { store.row_length } else { w };
        store.skip_pixels += 1;
        store.skip_rows += i32::from(!one_d);
        (w - 2, if one_d { h } else { h - 2 })
    } else {
        (w, h)
    };
    let need = crate::readdepth::client_size(&ctx.textures.unpack, full.0, full.1, ty).unwrap_or(usize::MAX);
    if p.len() < need {
        return ctx
            .set_error_why(gl::INVALID_OPERATION, format_args!("pixel slice has {} bytes, {need} needed", p.len()));
    }
    let (wu, hu) = (w.max(0) as usize, h.max(0) as usize);
    let data = depth_bytes(ctx, &store, (wu, hu), ty, p);
    let swap = ctx.raster.pixel.swap_bytes[0];
    let stencil = (format == crate::depthtex::DEPTH_STENCIL)
        .then(|| crate::depthtex::stencil_indices(&store, swap, (wu, hu), ty, p));
    let lvl = (w > 0 && h > 0).then_some(Level {
        width: w as u32,
        height: h as u32,
        depth: 1,
        base: BaseFormat::Intensity,
        internal,
    });
    let Some(id) = crate::texcalls::define_level(ctx, t, face, level as usize, lvl) else { return };
    if lvl.is_some() {
        ctx.list.cmds.push(Cmd::TexUpload {
            id,
            face: face as u32,
            level: level as u32,
            offset: (0, 0),
            size: (w as u32, h as u32),
            data,
        });
        if let Some(s) = stencil {
            let region = ((0, 0), (w as u32, h as u32));
            crate::depthtex::push_stencil(ctx, (id, face as u32, level as u32), internal, region, s);
        }
    }
    crate::texcalls::auto_mipmap(ctx, t, level as usize);
}

/// glCopyTexImage1D/2D with a depth-only internal format: the read framebuffer's depth
/// buffer (through DEPTH_SCALE/BIAS) into a sampled depth image, after the target, level,
/// completeness and border checks `texcopy.rs` makes first.
pub(crate) fn copy_tex_image<B: Backend>(
    ctx: &mut GlContext<B>,
    one_d: bool,
    target: GLenum,
    level: i32,
    internal: i32,
    rect: [i32; 4],
    border: i32,
) {
    let Some((t, face)) = crate::texture::image_target_of(target, one_d) else {
        return ctx.set_error(gl::INVALID_ENUM);
    };
    // A copy needs a depth buffer to read, and into a depth-stencil format a stencil
    // buffer too (Mesa's copytexture_error_check).
    let stencil = crate::depthtex::has_stencil(internal);
    if !ctx.read_has_buffers_for(if stencil { crate::depthtex::DEPTH_STENCIL } else { gl::DEPTH_COMPONENT }) {
        return ctx.set_error(gl::INVALID_OPERATION);
    }
    let [x, y, w, h] = rect;
    if w < 2 * border || h < if one_d { 1 } else { 2 * border } {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    // Borders are stripped as for colour copies (`texcopy.rs`).
    let (b, bv) = (border, if one_d { 0 } else { border });
    let rect = [x + b, y + bv, w - 2 * b, h - 2 * bv];
    let (w, h) = (rect[2], rect[3]);
    if let Err(e) = crate::texcalls::check_level(target, level, w, h, 0) {
        return ctx.set_error(e);
    }
    let (wu, hu) = (w as usize, h as usize);
    // Texels outside the framebuffer stay 0 (GL leaves them undefined).
    let mut depth = vec![0.0f32; wu * hu];
    let mut indices = vec![0u8; if stencil { wu * hu } else { 0 }];
    if let Some(((dx, dy), src)) = crate::texcopy::clip(ctx.read_size(), rect).filter(|_| !ctx.lost) {
        let Some(z) = ctx.read_depth_floats(src) else { return };
        let sw = src[2] as usize;
        let to = |i: usize| (dy as usize + i / sw) * wu + dx as usize + i % sw;
        for (i, &v) in z.iter().enumerate() {
            depth[to(i)] = ctx.raster.pixel.depth(v);
        }
        if stencil {
            let Some(s) = ctx.read_aspect(src, crate::context::DepthStencilAspect::Stencil) else { return };
            s.iter().enumerate().for_each(|(i, &v)| indices[to(i)] = v as u8);
        }
    }
    let data: Vec<u8> = depth.iter().flat_map(|&d| d.clamp(0.0, 1.0).to_le_bytes()).collect();
    let lvl = (w > 0 && h > 0).then_some(Level {
        width: w as u32,
        height: h as u32,
        depth: 1,
        base: BaseFormat::Intensity,
        internal,
    });
    let Some(id) = crate::texcalls::define_level(ctx, t, face, level as usize, lvl) else { return };
    if lvl.is_some() {
        let size = (w as u32, h as u32);
        ctx.list.cmds.push(Cmd::TexUpload { id, face: face as u32, level: level as u32, offset: (0, 0), size, data });
        crate::depthtex::push_stencil(ctx, (id, face as u32, level as u32), internal, ((0, 0), size), indices);
    }
    crate::texcalls::auto_mipmap(ctx, t, level as usize);
}

/// Whether glTexSubImage's format/type select the depth path ([`tex_sub_image`]).
pub(crate) fn sub_takes(format: GLenum, ty: GLenum) -> bool {
    matches!(format, gl::DEPTH_COMPONENT | crate::depthtex::DEPTH_STENCIL) || crate::depthtex::is_ds_type(ty)
}

/// glTexSubImage1D/2D of DEPTH_COMPONENT (or DEPTH_STENCIL) data into level `l` of the
/// bound texture, after the target, level and image checks `texcalls` makes; Mesa's
/// order: format/type, the image's format against the data's, the region, the data size.
#[allow(clippy::too_many_arguments)]
pub(crate) fn tex_sub_image<B: Backend>(
    ctx: &mut GlContext<B>,
    (id, face, level): (u64, usize, u32),
    l: &Level,
    (x, y): (i32, i32),
    (w, h): (i32, i32),
    (format, ty): (GLenum, GLenum),
    p: &[u8],
) {
    use crate::depthtex::{is_ds_type, DEPTH_STENCIL};
    if !pixels::is_pixel_type(ty) && !is_ds_type(ty) || ty == gl::BITMAP {
        return ctx.set_error(gl::INVALID_ENUM);
    }
    if is_ds_type(ty) && format != DEPTH_STENCIL {
        return ctx.set_error(gl::INVALID_OPERATION);
    }
    // A GL 1.2 packed type with a depth format: Mesa's format/type check says
    // INVALID_OPERATION (the pairing), before DEPTH_STENCIL's own type rule (INVALID_ENUM).
    if crate::packed::is_packed(ty) {
        return ctx.set_error(gl::INVALID_OPERATION);
    }
    if format == DEPTH_STENCIL && !is_ds_type(ty) {
        return ctx.set_error(gl::INVALID_ENUM);
    }
    // DEPTH_STENCIL data goes into depth-only images too (Mesa takes its depth).
    if !crate::depthtex::is_depth_internal(l.internal) {
        return ctx.set_error_why(gl::INVALID_OPERATION, format_args!("the data's format does not match the image's"));
    }
    if x < 0 || y < 0 || x + w > l.width as i32 || y + h > l.height as i32 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    if w == 0 || h == 0 {
        return;
    }
    let store = ctx.textures.unpack;
    let (wu, hu) = (w as usize, h as usize);
    let need = crate::readdepth::client_size(&store, wu, hu, ty).unwrap_or(usize::MAX);
    if p.len() < need {
        return ctx
            .set_error_why(gl::INVALID_OPERATION, format_args!("pixel slice has {} bytes, {need} needed", p.len()));
    }
    let data = depth_bytes(ctx, &store, (wu, hu), ty, p);
    let (offset, size) = ((x as u32, y as u32), (w as u32, h as u32));
    ctx.list.cmds.push(Cmd::TexUpload { id, face: face as u32, level, offset, size, data });
    if format == DEPTH_STENCIL {
        let s = crate::depthtex::stencil_indices(&store, ctx.raster.pixel.swap_bytes[0], (wu, hu), ty, p);
        crate::depthtex::push_stencil(ctx, (id, face as u32, level), l.internal, (offset, size), s);
    }
}

/// glCopyTexSubImage1D/2D into a depth level of internal format `internal`: the read
/// framebuffer's depth buffer (through DEPTH_SCALE/BIAS), and into a depth-stencil level
/// its stencil buffer too, into the region at `(xo, yo)`, after `texcopy`'s checks.
pub(crate) fn copy_tex_sub_image<B: Backend>(
    ctx: &mut GlContext<B>,
    (id, face, level): (u64, usize, u32),
    internal: i32,
    (xo, yo): (u32, u32),
    rect: [i32; 4],
) {
    let stencil = crate::depthtex::has_stencil(internal);
    if !ctx.read_has_buffers_for(if stencil { crate::depthtex::DEPTH_STENCIL } else { gl::DEPTH_COMPONENT }) {
        return ctx.set_error(gl::INVALID_OPERATION);
    }
    let Some(((dx, dy), src)) = crate::texcopy::clip(ctx.read_size(), rect).filter(|_| !ctx.lost) else { return };
    let Some(z) = ctx.read_depth_floats(src) else { return };
    let indices = if stencil {
        let Some(s) = ctx.read_aspect(src, crate::context::DepthStencilAspect::Stencil) else { return };
        s.into_iter().map(|v| v as u8).collect()
    } else {
        Vec::new()
    };
    let data: Vec<u8> = z.iter().flat_map(|&v| ctx.raster.pixel.depth(v).clamp(0.0, 1.0).to_le_bytes()).collect();
    let (offset, size) = ((xo + dx, yo + dy), (src[2] as u32, src[3] as u32));
    ctx.list.cmds.push(Cmd::TexUpload { id, face: face as u32, level, offset, size, data });
    crate::depthtex::push_stencil(ctx, (id, face as u32, level), internal, (offset, size), indices);
}
