//! Proxy textures (GL 2.1 §3.8.1) and glGetTexLevelParameteriv.
//!
//! glTexImage2D on PROXY_TEXTURE_2D / PROXY_TEXTURE_CUBE_MAP validates like the real
//! target (same errors for bad enums and levels) but allocates nothing: a request ffvk can
//! hold sets the proxy level's width, height and format, one it cannot sets them to 0,
//! without an error. Proxy calls execute immediately, also while a list is compiled.

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::pixels::BaseFormat;
use crate::texture::{Level, TexTarget, MAX_LEVELS};
use crate::GLenum;

/// The largest texture a proxy accepts, in bytes of its full mipmap chain laid out as
/// [`chain_bytes`] does: llvmpipe's limit (measured: a 8188² RGBA cube map fits, 8189² does
/// not, a 16384² 2D texture does).
pub const MAX_IMAGE_BYTES: u64 = 1 << 31;

/// Bytes of a full mipmap chain of `faces` faces from `w`×`h`, as llvmpipe lays it out:
/// 4-byte texels, rows padded to 16 bytes, heights to 4 rows.
pub fn chain_bytes(mut w: u64, mut h: u64, faces: u64) -> u64 {
    let mut total = 0;
    loop {
        total += (w * 4).div_ceil(16) * 16 * h.div_ceil(4) * 4 * faces;
        if w <= 1 && h <= 1 {
            return total;
        }
        (w, h) = ((w / 2).max(1), (h / 2).max(1));
    }
}

/// Proxy level state: `[2D, cube, 3D, rectangle][level]`.
pub type ProxyLevels = [[Option<Level>; MAX_LEVELS]; 4];

/// The slot of PROXY_TEXTURE_3D (set by glTexImage3D only, see `tex3d.rs`).
pub const PROXY_3D: usize = 2;

/// The proxy slot of a proxy target.
pub(crate) fn proxy_slot(target: GLenum) -> Option<usize> {
    match target {
        gl::PROXY_TEXTURE_2D => Some(0),
        gl::PROXY_TEXTURE_CUBE_MAP => Some(1),
        crate::texrect::PROXY_TEXTURE_RECTANGLE => Some(3),
        _ => None,
    }
}

/// glTexImage2D on a proxy target, after the enum, level and format checks: records
/// whether the level fits (checked the way the real target's call is).
pub(crate) fn tex_image_proxy<B: Backend>(
    ctx: &mut GlContext<B>,
    slot: usize,
    level: usize,
    internal: i32,
    base: BaseFormat,
    (w, h): (i32, i32),
    border: i32,
) {
    let real = match slot {
        0 => gl::TEXTURE_2D,
        3 => crate::enums::TEXTURE_RECTANGLE,
        _ => gl::TEXTURE_CUBE_MAP_POSITIVE_X,
    };
    // A 0×0 request fits (its format is reported, as Mesa does); one too big clears the level.
    let faces = if slot == 1 { 6 } else { 1 };
    let fits = crate::texcalls::check_level(real, level as i32, w, h, border).is_ok()
        && chain_bytes(w.max(0) as u64, h.max(0) as u64, faces) <= MAX_IMAGE_BYTES;
    ctx.textures.proxy[slot][level] =
        fits.then_some(Level { width: w as u32, height: h as u32, depth: 1, base, internal });
}

/// glGetTexLevelParameteriv (one value).
pub(crate) fn get_tex_level_parameter<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    level: i32,
    pname: GLenum,
) -> i32 {
    if ctx.in_begin() {
        return 0;
    }
    // A 3D texture has fewer levels (MAX_3D_TEXTURE_SIZE is smaller).
    let three_d = matches!(target, gl::TEXTURE_3D | gl::PROXY_TEXTURE_3D);
    let levels = if three_d { crate::texture::MAX_3D_LEVELS } else { MAX_LEVELS };
    let level_ok = (0..levels as i32).contains(&level);
    let slot = proxy_slot(target).or((target == gl::PROXY_TEXTURE_3D).then_some(PROXY_3D));
    let image = if let Some(slot) = slot {
        if !level_ok {
            ctx.set_error(gl::INVALID_VALUE);
            return 0;
        }
        ctx.textures.proxy[slot][level as usize]
    } else if let Some((t, face)) =
        crate::texture::image_target_any(target).or((target == gl::TEXTURE_3D).then_some((TexTarget::Tex3D, 0)))
    {
        if !level_ok {
            ctx.set_error(gl::INVALID_VALUE);
            return 0;
        }
        let unit = ctx.textures.active;
        ctx.bound_object(unit, t).and_then(|o| o.level(face, level as usize)).copied()
    } else {
        ctx.set_error(gl::INVALID_ENUM);
        return 0;
    };
    let bits = |has: bool| if has { 8 } else { 0 };
    use BaseFormat::*;
    // A depth texture has depth bits only (its base format here is its sampling's).
    let internal = image.map_or(0, |l| l.internal);
    let depth = crate::depthtex::is_depth_internal(internal);
    let base = image.map(|l| l.base).filter(|_| !depth);
    let has = |fs: &[BaseFormat]| base.is_some_and(|b| fs.contains(&b));
    // Formats stored above 8 bits report llvmpipe's sizes (`wide.rs`).
    let wide = crate::wide::sizes(internal);
    let size_of = |i: usize| wide.map(|s| s[i]);
    match pname {
        gl::TEXTURE_RED_SIZE if wide.is_some() => size_of(0).unwrap_or(0),
        gl::TEXTURE_GREEN_SIZE if wide.is_some() => size_of(1).unwrap_or(0),
        gl::TEXTURE_BLUE_SIZE if wide.is_some() => size_of(2).unwrap_or(0),
        gl::TEXTURE_ALPHA_SIZE if wide.is_some() => size_of(3).unwrap_or(0),
        gl::TEXTURE_LUMINANCE_SIZE if wide.is_some() => size_of(4).unwrap_or(0),
        gl::TEXTURE_INTENSITY_SIZE if wide.is_some() => size_of(5).unwrap_or(0),
        gl::TEXTURE_WIDTH => image.map_or(0, |l| l.width as i32),
        gl::TEXTURE_HEIGHT => image.map_or(0, |l| l.height as i32),
        gl::TEXTURE_DEPTH => image.map_or(0, |l| l.depth as i32),
        gl::TEXTURE_BORDER => 0,
        // An undefined level reports RGBA, as Mesa does (GL 4.0's initial value; GL 2.1
        // said 1).
        gl::TEXTURE_INTERNAL_FORMAT => image.map_or(gl::RGBA as i32, |l| crate::srgb::reported_internal(l.internal)),
        gl::TEXTURE_RED_SIZE => bits(has(&[Rgb, Rgba, Red, Rg])),
        gl::TEXTURE_GREEN_SIZE => bits(has(&[Rgb, Rgba, Rg])),
        gl::TEXTURE_BLUE_SIZE => bits(has(&[Rgb, Rgba])),
        gl::TEXTURE_ALPHA_SIZE => bits(has(&[Alpha, LuminanceAlpha, Rgba])),
        gl::TEXTURE_LUMINANCE_SIZE => bits(has(&[Luminance, LuminanceAlpha])),
        gl::TEXTURE_INTENSITY_SIZE => bits(has(&[Intensity])),
        gl::TEXTURE_DEPTH_SIZE => {
            crate::depthtex::depth_bits(internal, (ctx.backend.depth32(), ctx.backend.depth32_stencil()))
        }
        // The stencil half of a DEPTH_STENCIL image: 8 bits as on llvmpipe (the storage's).
        crate::depthtex::TEXTURE_STENCIL_SIZE => bits(crate::depthtex::has_stencil(internal)),
        gl::TEXTURE_COMPRESSED => i32::from(image.is_some_and(|l| crate::compressed::is_compressed(l.internal))),
        // Mesa: INVALID_OPERATION for an image that is not compressed (or undefined).
        gl::TEXTURE_COMPRESSED_IMAGE_SIZE => match image.as_ref().and_then(crate::compressed::image_size) {
            Some(n) if slot.is_none() => n,
            _ => {
                ctx.set_error(gl::INVALID_OPERATION);
                0
            }
        },
        _ => {
            ctx.set_error(gl::INVALID_ENUM);
            0
        }
    }
}
