//! ARB_texture_storage: glTexStorage1D/2D/3D define every level of a texture at once and
//! make its format and level count immutable (TEXTURE_IMMUTABLE_FORMAT,
//! TEXTURE_IMMUTABLE_LEVELS); a later glTexImage*, glCopyTexImage* or
//! glCompressedTexImage* of that object is INVALID_OPERATION (`texcalls::define_level`,
//! the step every image-defining call ends in). Executed at once, never compiled into
//! display lists (as Mesa, which has no display-list form for them).

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::pixels::BaseFormat;
use crate::texture::{Level, TexTarget, MAX_3D_TEXTURE_SIZE, MAX_TEXTURE_SIZE};
use crate::GLenum;

/// The object kind of a glTexStorage target for `dims` dimensions, and whether it is a
/// proxy; None = INVALID_ENUM.
fn storage_target(dims: u8, target: GLenum) -> Option<(TexTarget, bool)> {
    Some(match (dims, target) {
        (1, gl::TEXTURE_1D) => (TexTarget::Tex1D, false),
        (1, gl::PROXY_TEXTURE_1D) => (TexTarget::Tex1D, true),
        (2, gl::TEXTURE_2D) => (TexTarget::Tex2D, false),
        (2, gl::PROXY_TEXTURE_2D) => (TexTarget::Tex2D, true),
        (2, gl::TEXTURE_CUBE_MAP) => (TexTarget::CubeMap, false),
        (2, gl::PROXY_TEXTURE_CUBE_MAP) => (TexTarget::CubeMap, true),
        (3, gl::TEXTURE_3D) => (TexTarget::Tex3D, false),
        (3, gl::PROXY_TEXTURE_3D) => (TexTarget::Tex3D, true),
        _ => return None,
    })
}

/// Whether `internal` is a sized format glTexStorage accepts (Mesa's
/// `_mesa_is_legal_tex_storage_format`: any format with a base format but the unsized
/// ones). `Some(None)` for a depth format (its images are the backend's depth kind).
fn storage_format(internal: GLenum) -> Option<Option<BaseFormat>> {
    let generic = matches!(
        internal,
        gl::ALPHA
            | gl::LUMINANCE
            | gl::LUMINANCE_ALPHA
            | gl::INTENSITY
            | gl::RGB
            | gl::RGBA
            | gl::DEPTH_COMPONENT
            | crate::depthtex::DEPTH_STENCIL
            | gl::COMPRESSED_ALPHA
            | gl::COMPRESSED_LUMINANCE
            | gl::COMPRESSED_LUMINANCE_ALPHA
            | gl::COMPRESSED_INTENSITY
            | gl::COMPRESSED_RGB
            | gl::COMPRESSED_RGBA
    );
    if generic || crate::srgb::is_unsized(internal) {
        return None;
    }
    if crate::depthtex::is_depth_internal(internal as i32) {
        return Some(None);
    }
    BaseFormat::from_internal(internal as i32).map(Some)
}

/// Levels a `w`×`h`×`d` chain can have (floor(log2(max)) + 1).
fn chain_levels(w: i32, h: i32, d: i32) -> i32 {
    let m = w.max(h).max(d).max(1) as u32;
    (32 - m.leading_zeros()) as i32
}

/// glTexStorage1D/2D/3D (`dims`); `size` is (w, 1, 1) / (w, h, 1) / (w, h, d).
pub(crate) fn tex_storage<B: Backend>(
    ctx: &mut GlContext<B>,
    dims: u8,
    target: GLenum,
    levels: i32,
    internal: GLenum,
    (w, h, d): (i32, i32, i32),
) {
    if ctx.in_begin() {
        return;
    }
    // Mesa's order: target, format, sizes, levels, level count against the maximum and
    // the size, the object (not 0, not immutable), the format against the target, then
    // the dimensions' limits.
    let Some((t, proxy)) = storage_target(dims, target) else {
        return ctx.set_error_why(gl::INVALID_ENUM, format_args!("target {target:#x} takes no glTexStorage{dims}D"));
    };
    let Some(base) = storage_format(internal) else {
        return ctx
            .set_error_why(gl::INVALID_ENUM, format_args!("internal format {internal:#x} is not a sized format"));
    };
    if w < 1 || h < 1 || d < 1 {
        return ctx.set_error_why(gl::INVALID_VALUE, format_args!("width, height or depth < 1"));
    }
    if levels < 1 {
        return ctx.set_error_why(gl::INVALID_VALUE, format_args!("levels < 1"));
    }
    let dims_of = match t {
        TexTarget::Tex1D => (w, 1, 1),
        TexTarget::Tex2D | TexTarget::CubeMap | TexTarget::Rect => (w, h, 1),
        TexTarget::Tex3D => (w, h, d),
    };
    let max_levels = crate::getteximage::max_levels(t) as i32;
    if levels > max_levels || levels > chain_levels(dims_of.0, dims_of.1, dims_of.2) {
        return ctx.set_error_why(gl::INVALID_OPERATION, format_args!("{levels} levels are too many for the size"));
    }
    let name = crate::texcalls::bound_name(ctx, t);
    if !proxy && name == 0 {
        return ctx.set_error_why(gl::INVALID_OPERATION, format_args!("texture object 0 cannot be made immutable"));
    }
    if !proxy && immutable_levels(ctx, t) > 0 {
        return ctx.set_error_why(gl::INVALID_OPERATION, format_args!("the texture is already immutable"));
    }
    if base.is_none() && t == TexTarget::Tex3D {
        return ctx.set_error_why(gl::INVALID_OPERATION, format_args!("depth formats have no {target:#x} images"));
    }
    let max = if t == TexTarget::Tex3D { MAX_3D_TEXTURE_SIZE } else { MAX_TEXTURE_SIZE };
    let fits = dims_of.0 <= max && dims_of.1 <= max && dims_of.2 <= max && (t != TexTarget::CubeMap || w == h);
    if proxy {
        return storage_proxy(ctx, t, levels, internal, base, dims_of, fits);
    }
    if !fits {
        return ctx.set_error_why(gl::INVALID_VALUE, format_args!("invalid width, height or depth"));
    }
    let (w, h, d) = dims_of;
    // The object's old images go: only the storage's levels remain (Mesa clears it first).
    for face in 0..t.faces() {
        for level in levels as usize..crate::texture::MAX_LEVELS {
            let old = crate::texcalls::active_object(ctx, t).is_some_and(|o| o.level(face, level).is_some());
            if old {
                crate::texcalls::define_level(ctx, t, face, level, None);
            }
        }
    }
    for level in 0..levels {
        let lw = (w >> level).max(1);
        let lh = (h >> level).max(1);
        let ld = (d >> level).max(1);
        match base {
            Some(base) => {
                let lvl =
                    Level { width: lw as u32, height: lh as u32, depth: ld as u32, base, internal: internal as i32 };
                for face in 0..t.faces() {
                    crate::texcalls::define_level(ctx, t, face, level as usize, Some(lvl));
                }
            }
            None => {
                let (format, ty) = if matches!(internal, gl::DEPTH24_STENCIL8 | crate::depthtex::DEPTH_STENCIL) {
                    (crate::depthtex::DEPTH_STENCIL, crate::depthtex::UNSIGNED_INT_24_8)
                } else {
                    (gl::DEPTH_COMPONENT, gl::FLOAT)
                };
                for face in 0..t.faces() {
                    let image = match t {
                        TexTarget::Tex1D => gl::TEXTURE_1D,
                        TexTarget::CubeMap => gl::TEXTURE_CUBE_MAP_POSITIVE_X + face as GLenum,
                        _ => gl::TEXTURE_2D,
                    };
                    let at = (t, face);
                    crate::depthtex::tex_image(ctx, at, image, level, internal as i32, (lw, lh), 0, format, ty);
                }
            }
        }
    }
    if let Some(obj) = crate::texcalls::active_object(ctx, t) {
        obj.immutable_levels = levels as u32;
    }
    ctx.dirty();
}

/// glTexStorage on a proxy target: the proxy levels GL would define, or none when the
/// chain does not fit (no error, as for glTexImage's proxies).
fn storage_proxy<B: Backend>(
    ctx: &mut GlContext<B>,
    t: TexTarget,
    levels: i32,
    internal: GLenum,
    base: Option<BaseFormat>,
    (w, h, _): (i32, i32, i32),
    fits: bool,
) {
    let slot = match t {
        TexTarget::Tex2D => 0,
        TexTarget::CubeMap => 1,
        TexTarget::Tex1D | TexTarget::Tex3D | TexTarget::Rect => {
            return ctx
                .report(format_args!("glTexStorage of PROXY_TEXTURE_1D/3D/RECTANGLE defines no proxy levels in ffvk"));
        }
    };
    let Some(base) = base else {
        return ctx.report(format_args!("glTexStorage of a depth format on a proxy target defines no proxy levels"));
    };
    for level in 0..crate::texture::MAX_LEVELS {
        let defined = fits && (level as i32) < levels;
        let size = ((w >> level).max(1), (h >> level).max(1));
        if defined {
            crate::proxy::tex_image_proxy(ctx, slot, level, internal as i32, base, size, 0);
        } else {
            ctx.textures.proxy[slot][level] = None;
        }
    }
}

/// TEXTURE_IMMUTABLE_LEVELS of the object bound to `t` on the active unit (0: mutable).
pub(crate) fn immutable_levels<B: Backend>(ctx: &mut GlContext<B>, t: TexTarget) -> u32 {
    crate::texcalls::active_object(ctx, t).map_or(0, |o| o.immutable_levels)
}
