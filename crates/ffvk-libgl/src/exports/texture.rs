//! Texture objects, images, parameters, environment and coordinate generation.

use std::ffi::c_void;

use ffvk::{gl, Gl};
use ffvk_gl::pixels::image_size;

use super::{exports, param_count};
use crate::{ffi, Ctx};

/// The imageSize bytes of a compressed image (NULL: undefined contents, given as zeros);
/// None for a negative imageSize (INVALID_VALUE).
fn compressed(size: i32, p: *const c_void) -> Option<Vec<u8>> {
    let n = usize::try_from(size).ok()?;
    if p.is_null() {
        return Some(vec![0; n]);
    }
    // SAFETY: GL's contract: a non-null `p` holds imageSize bytes.
    unsafe { ffi::bytes(p.cast(), n) }.map(<[u8]>::to_vec)
}

/// Parameters whose values are real numbers (the rest are enums or integers and go
/// through the integer entry point so ffvk sees exact values).
fn is_real(pname: u32) -> bool {
    matches!(
        pname,
        gl::TEXTURE_MIN_LOD | gl::TEXTURE_MAX_LOD | gl::TEXTURE_LOD_BIAS | gl::TEXTURE_PRIORITY | gl::RGB_SCALE
    ) || pname == gl::ALPHA_SCALE
        || pname == 0x84FE // TEXTURE_MAX_ANISOTROPY
}

/// Bytes behind a client image pointer under the unpack state (empty when the size is
/// undefined: ffvk then records GL's error for the bad arguments).
/// With a PIXEL_UNPACK_BUFFER bound, `p` is an offset and the bytes come from the buffer.
unsafe fn image<'a>(
    c: &mut Ctx,
    w: i32,
    h: i32,
    format: u32,
    ty: u32,
    p: *const c_void,
) -> Option<std::borrow::Cow<'a, [u8]>> {
    let n = match (usize::try_from(w), usize::try_from(h)) {
        (Ok(w), Ok(h)) => image_size(&c.unpack, w, h, format, ty).unwrap_or(0),
        _ => 0,
    };
    if let Some(v) = super::buffers::unpack_bytes(c, p, n) {
        return Some(v.into());
    }
    // SAFETY: GL's contract: a non-NULL image pointer holds the bytes the unpack state
    // says a w×h image of format/type occupies.
    unsafe { ffi::bytes(p.cast(), n) }.map(Into::into)
}

/// Bytes behind a client 3D image pointer: slice z starts (SKIP_IMAGES + z) images of
/// IMAGE_HEIGHT (or `h`) rows in, so the image spans (SKIP_IMAGES + d − 1)·rows + `h` rows
/// of a 2D image under the same unpack state.
unsafe fn image_3d<'a>(
    c: &mut Ctx,
    (w, h, d): (i32, i32, i32),
    format: u32,
    ty: u32,
    p: *const c_void,
) -> Option<std::borrow::Cow<'a, [u8]>> {
    let mut rows = 0;
    if w > 0 && h > 0 && d > 0 {
        let image_height = c.gl.get_integer_v(gl::UNPACK_IMAGE_HEIGHT).first().copied().unwrap_or(0);
        let skip = c.gl.get_integer_v(gl::UNPACK_SKIP_IMAGES).first().copied().unwrap_or(0).max(0);
        let per_image = if image_height > 0 { image_height } else { h };
        // Past i32 the size is undefined (-1: no bytes, ffvk records GL's error).
        rows = i32::try_from((i64::from(skip) + i64::from(d) - 1) * i64::from(per_image) + i64::from(h)).unwrap_or(-1);
    }
    // SAFETY: GL's contract, see `image`: the pointer holds the bytes of those rows.
    unsafe { image(c, w, rows, format, ty, p) }
}

/// glPixelStore: tracked here (to size client memory) and forwarded.
fn pixel_store(c: &mut Ctx, pname: u32, v: i32) {
    let store = match pname {
        0x0CF2..=0x0CF5 => Some(&mut c.unpack),
        0x0D02..=0x0D05 => Some(&mut c.pack),
        _ => None,
    };
    let ok = if matches!(pname, 0x0CF5 | 0x0D05) { matches!(v, 1 | 2 | 4 | 8) } else { v >= 0 };
    if let (Some(s), true) = (store, ok) {
        match pname & 0xF {
            5 => s.alignment = v,
            2 => s.row_length = v,
            3 => s.skip_rows = v,
            _ => s.skip_pixels = v,
        }
    }
    c.gl.pixel_store_i(pname, v);
}

fn tex_param_v(c: &mut Ctx, target: u32, pname: u32, v: Option<Vec<f32>>) {
    match v {
        None => c.record(gl::INVALID_VALUE),
        Some(v) if pname == gl::TEXTURE_BORDER_COLOR || pname == ffvk_gl::texswizzle::TEXTURE_SWIZZLE_RGBA => {
            c.gl.tex_parameter_fv(target, pname, &v)
        }
        Some(v) => tex_param(c, target, pname, f64::from(v[0])),
    }
}

fn tex_param(c: &mut Ctx, target: u32, pname: u32, v: f64) {
    if is_real(pname) {
        c.gl.tex_parameter_f(target, pname, v as f32)
    } else {
        c.gl.tex_parameter_i(target, pname, v as i32)
    }
}

fn tex_env_v(c: &mut Ctx, target: u32, pname: u32, v: Option<Vec<f32>>) {
    match v {
        None => c.record(gl::INVALID_VALUE),
        Some(v) if pname == gl::TEXTURE_ENV_COLOR => c.gl.tex_env_fv(target, pname, &v),
        Some(v) if is_real(pname) => c.gl.tex_env_f(target, pname, v[0]),
        Some(v) => c.gl.tex_env_i(target, pname, v[0] as i32),
    }
}

fn tex_gen_v(c: &mut Ctx, coord: u32, pname: u32, v: Option<Vec<f32>>) {
    match v {
        None => c.record(gl::INVALID_VALUE),
        Some(v) if pname == gl::OBJECT_PLANE || pname == gl::EYE_PLANE => c.gl.tex_gen_fv(coord, pname, &v),
        Some(v) => c.gl.tex_gen_i(coord, pname, v[0] as i32),
    }
}

/// A `…v` parameter array as f32 (`int_colour`: the iv form of a colour maps to [0, 1]).
unsafe fn params<T: Copy + Into<f64>>(pname: u32, p: *const T, int_colour: bool) -> Option<Vec<f32>> {
    // SAFETY: GL's contract: `p` holds param_count(pname) values.
    let v = unsafe { ffi::read(p, param_count(pname)) }?;
    let colour = int_colour
        && param_count(pname) == 4
        && !matches!(pname, gl::OBJECT_PLANE | gl::EYE_PLANE | ffvk_gl::texswizzle::TEXTURE_SWIZZLE_RGBA);
    Some(
        v.into_iter().map(|x| if colour { (x.into() / f64::from(i32::MAX)) as f32 } else { x.into() as f32 }).collect(),
    )
}

exports! { procs;
    // ---- sampler objects (GL 3.3 / ARB_sampler_objects) ----
    glGenSamplers(n: i32, out: *mut u32) => |c| {
        let names = c.gl.gen_samplers(n);
        // SAFETY: GL's contract: `out` has room for `n` names (ffvk returns n or none).
        unsafe { ffi::write(out, &names) }
    };
    glDeleteSamplers(n: i32, p: *const u32) => |c| {
        // SAFETY: `n` names.
        let read = unsafe { ffi::read(p, n.max(0) as usize) };
        match read {
            Some(v) if n >= 0 => c.gl.delete_samplers(&v),
            _ => c.record(gl::INVALID_VALUE),
        }
    };
    glIsSampler(name: u32) -> u8 = 0 => |c| u8::from(c.gl.is_sampler(name));
    glBindSampler(unit: u32, s: u32) => |c| c.gl.bind_sampler(unit, s);
    glSamplerParameteri(s: u32, pname: u32, v: i32) => |c| c.gl.sampler_parameter_i(s, pname, v);
    glSamplerParameterf(s: u32, pname: u32, v: f32) => |c| c.gl.sampler_parameter_f(s, pname, v);
    glSamplerParameteriv(s: u32, pname: u32, p: *const i32) => |c| {
        // SAFETY: GL's contract: `p` holds the pname's values (4 for the border colour).
        match unsafe { ffi::read(p, param_count(pname)) } {
            Some(v) => c.gl.sampler_parameter_iv(s, pname, &v),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glSamplerParameterfv(s: u32, pname: u32, p: *const f32) => |c| {
        // SAFETY: as glSamplerParameteriv.
        match unsafe { ffi::read(p, param_count(pname)) } {
            Some(v) => c.gl.sampler_parameter_fv(s, pname, &v),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glGetSamplerParameteriv(s: u32, pname: u32, out: *mut i32) => |c| {
        let v = c.gl.get_sampler_parameter_iv(s, pname);
        // SAFETY: GL's contract: `out` has room for every value of `pname` (4 at most).
        unsafe { crate::ffi::write(out, &v) }
    };
    glGetSamplerParameterfv(s: u32, pname: u32, out: *mut f32) => |c| {
        let v = c.gl.get_sampler_parameter_fv(s, pname);
        // SAFETY: as glGetSamplerParameteriv.
        unsafe { crate::ffi::write(out, &v) }
    };
    glTexStorage1D(target: u32, levels: i32, internal: u32, w: i32) => |c| c.gl.tex_storage_1d(target, levels, internal, w);
    glTexStorage2D(target: u32, levels: i32, internal: u32, w: i32, h: i32) => |c| c.gl.tex_storage_2d(target, levels, internal, w, h);
    glTexStorage3D(target: u32, levels: i32, internal: u32, w: i32, h: i32, d: i32) => |c| c.gl.tex_storage_3d(target, levels, internal, w, h, d);
    glGenTextures(n: i32, out: *mut u32) => |c| {
        let names = c.gl.gen_textures(n);
        // SAFETY: GL's contract: `out` has room for `n` names (ffvk returns n or none).
        unsafe { ffi::write(out, &names) }
    };
    glDeleteTextures(n: i32, p: *const u32) => |c| {
        // SAFETY: `n` names.
        let read = unsafe { ffi::read(p, n.max(0) as usize) };
        match read {
            Some(v) if n >= 0 => c.gl.delete_textures(&v),
            _ => c.record(gl::INVALID_VALUE),
        }
    };
    glBindTexture(target: u32, name: u32) => |c| c.gl.bind_texture(target, name);
    glIsTexture(name: u32) -> u8 = 0 => |c| u8::from(c.gl.is_texture(name));
    glActiveTexture(unit: u32) => |c| c.gl.active_texture(unit);
    glActiveTextureARB(unit: u32) => |c| c.gl.active_texture(unit);
    glPixelStorei(pname: u32, v: i32) => |c| pixel_store(c, pname, v);
    glPixelStoref(pname: u32, v: f32) => |c| pixel_store(c, pname, v.round() as i32); // Mesa rounds (IROUND)
    glTexImage2D(target: u32, level: i32, internal: i32, w: i32, h: i32, border: i32, format: u32, ty: u32, p: *const c_void) => |c| {
        // SAFETY: GL's contract, see `image`.
        let px = unsafe { image(c, w, h, format, ty, p) };
        c.gl.tex_image_2d(target, level, internal, w, h, border, format, ty, px.as_deref())
    };
    glTexSubImage2D(target: u32, level: i32, x: i32, y: i32, w: i32, h: i32, format: u32, ty: u32, p: *const c_void) => |c| {
        // SAFETY: GL's contract, see `image`.
        match unsafe { image(c, w, h, format, ty, p) } {
            Some(px) => c.gl.tex_sub_image_2d(target, level, x, y, w, h, format, ty, &px),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glCompressedTexImage2D(target: u32, level: i32, internal: u32, w: i32, h: i32, border: i32, size: i32, p: *const c_void) => |c| {
        match compressed(size, p) {
            Some(d) => c.gl.compressed_tex_image_2d(target, level, internal, w, h, border, &d),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glCompressedTexImage2DARB(target: u32, level: i32, internal: u32, w: i32, h: i32, border: i32, size: i32, p: *const c_void) => |c| {
        match compressed(size, p) {
            Some(d) => c.gl.compressed_tex_image_2d(target, level, internal, w, h, border, &d),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    // No 1D/3D compressed form in GL 2.1: GL's error; the data is not read.
    glCompressedTexImage1D(target: u32, level: i32, internal: u32, w: i32, border: i32, _size: i32, _p: *const c_void) => |c| c.gl.compressed_tex_image_1d(target, level, internal, w, border, &[]);
    glCompressedTexSubImage1D(target: u32, level: i32, x: i32, w: i32, format: u32, _size: i32, _p: *const c_void) => |c| c.gl.compressed_tex_sub_image_1d(target, level, x, w, format, &[]);
    glCompressedTexImage3D(target: u32, level: i32, internal: u32, w: i32, h: i32, d: i32, border: i32, _size: i32, _p: *const c_void) => |c| c.gl.compressed_tex_image_3d(target, level, internal, (w, h, d), border, &[]);
    glCompressedTexSubImage3D(target: u32, level: i32, x: i32, y: i32, z: i32, w: i32, h: i32, d: i32, format: u32, _size: i32, _p: *const c_void) => |c| c.gl.compressed_tex_sub_image_3d(target, level, (x, y, z), (w, h, d), format, &[]);
    glCompressedTexSubImage2D(target: u32, level: i32, x: i32, y: i32, w: i32, h: i32, format: u32, size: i32, p: *const c_void) => |c| {
        match compressed(size, p) {
            Some(d) => c.gl.compressed_tex_sub_image_2d(target, level, x, y, w, h, format, &d),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glCompressedTexSubImage2DARB(target: u32, level: i32, x: i32, y: i32, w: i32, h: i32, format: u32, size: i32, p: *const c_void) => |c| {
        match compressed(size, p) {
            Some(d) => c.gl.compressed_tex_sub_image_2d(target, level, x, y, w, h, format, &d),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glCopyTexImage2D(target: u32, level: i32, internal: u32, x: i32, y: i32, w: i32, h: i32, border: i32) => |c| c.gl.copy_tex_image_2d(target, level, internal, x, y, w, h, border);
    glCopyTexSubImage2D(target: u32, level: i32, xo: i32, yo: i32, x: i32, y: i32, w: i32, h: i32) => |c| c.gl.copy_tex_sub_image_2d(target, level, xo, yo, x, y, w, h);
    glTexImage1D(target: u32, level: i32, internal: i32, w: i32, border: i32, format: u32, ty: u32, p: *const c_void) => |c| {
        // SAFETY: GL's contract, see `image` (a 1D image is one row).
        let px = unsafe { image(c, w, 1, format, ty, p) };
        c.gl.tex_image_1d(target, level, internal, w, border, format, ty, px.as_deref())
    };
    glTexSubImage1D(target: u32, level: i32, x: i32, w: i32, format: u32, ty: u32, p: *const c_void) => |c| {
        // SAFETY: GL's contract, see `image`.
        match unsafe { image(c, w, 1, format, ty, p) } {
            Some(px) => c.gl.tex_sub_image_1d(target, level, x, w, format, ty, &px),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glCopyTexImage1D(target: u32, level: i32, internal: u32, x: i32, y: i32, w: i32, border: i32) => |c| c.gl.copy_tex_image_1d(target, level, internal, x, y, w, border);
    glCopyTexSubImage1D(target: u32, level: i32, xo: i32, x: i32, y: i32, w: i32) => |c| c.gl.copy_tex_sub_image_1d(target, level, xo, x, y, w);
    glTexImage3D(target: u32, level: i32, internal: i32, w: i32, h: i32, d: i32, border: i32, format: u32, ty: u32, p: *const c_void) => |c| {
        // SAFETY: GL's contract, see `image_3d`.
        let px = unsafe { image_3d(c, (w, h, d), format, ty, p) };
        c.gl.tex_image_3d(target, level, internal, w, h, d, border, format, ty, px.as_deref())
    };
    glTexSubImage3D(target: u32, level: i32, x: i32, y: i32, z: i32, w: i32, h: i32, d: i32, format: u32, ty: u32, p: *const c_void) => |c| {
        // SAFETY: GL's contract, see `image_3d`.
        match unsafe { image_3d(c, (w, h, d), format, ty, p) } {
            Some(px) => c.gl.tex_sub_image_3d(target, level, x, y, z, w, h, d, format, ty, &px),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glCopyTexSubImage3D(target: u32, level: i32, xo: i32, yo: i32, zo: i32, x: i32, y: i32, w: i32, h: i32) => |c| c.gl.copy_tex_sub_image_3d(target, level, xo, yo, zo, x, y, w, h);
    glGenerateMipmap(target: u32) => |c| c.gl.generate_mipmap(target);
    glGetTexLevelParameteriv(target: u32, level: i32, pname: u32, out: *mut i32) => |c| {
        let v = c.gl.get_tex_level_parameter_i(target, level, pname);
        // SAFETY: GL's contract: `out` has room for the one value these queries return.
        unsafe { crate::ffi::write(out, &[v]) }
    };
    glGetTexLevelParameterfv(target: u32, level: i32, pname: u32, out: *mut f32) => |c| {
        let v = c.gl.get_tex_level_parameter_i(target, level, pname) as f32;
        // SAFETY: as glGetTexLevelParameteriv.
        unsafe { crate::ffi::write(out, &[v]) }
    };
    glGenerateMipmapEXT(target: u32) => |c| c.gl.generate_mipmap(target);
    glTexParameteri(target: u32, pname: u32, v: i32) => |c| tex_param(c, target, pname, f64::from(v));
    glTexParameterf(target: u32, pname: u32, v: f32) => |c| tex_param(c, target, pname, f64::from(v));
    glTexParameteriv(target: u32, pname: u32, p: *const i32) => |c| {
        // SAFETY: GL's contract, see `params`.
        let read = unsafe { params(pname, p, true) };
        tex_param_v(c, target, pname, read)
    };
    glTexParameterfv(target: u32, pname: u32, p: *const f32) => |c| {
        // SAFETY: GL's contract, see `params`.
        let read = unsafe { params(pname, p, false) };
        tex_param_v(c, target, pname, read)
    };
    glTexEnvi(target: u32, pname: u32, v: i32) => |c| c.gl.tex_env_i(target, pname, v);
    glTexEnvf(target: u32, pname: u32, v: f32) => |c| if is_real(pname) { c.gl.tex_env_f(target, pname, v) } else { c.gl.tex_env_i(target, pname, v as i32) };
    glTexEnviv(target: u32, pname: u32, p: *const i32) => |c| {
        // SAFETY: GL's contract, see `params`.
        let read = unsafe { params(pname, p, true) };
        tex_env_v(c, target, pname, read)
    };
    glTexEnvfv(target: u32, pname: u32, p: *const f32) => |c| {
        // SAFETY: GL's contract, see `params`.
        let read = unsafe { params(pname, p, false) };
        tex_env_v(c, target, pname, read)
    };
    glGetTexParameterfv(target: u32, pname: u32, out: *mut f32) => |c| {
        let v = c.gl.get_tex_parameter_fv(target, pname);
        // SAFETY: GL's contract: `out` has room for every value of `pname` (4 at most).
        unsafe { crate::ffi::write(out, &v) }
    };
    glGetTexParameteriv(target: u32, pname: u32, out: *mut i32) => |c| {
        let v = c.gl.get_tex_parameter_iv(target, pname);
        // SAFETY: as glGetTexParameterfv.
        unsafe { crate::ffi::write(out, &v) }
    };
    glGetTexGenfv(coord: u32, pname: u32, out: *mut f32) => |c| {
        let v = c.gl.get_tex_gen_fv(coord, pname);
        // SAFETY: GL's contract: `out` has room for every value of `pname` (4 at most).
        unsafe { crate::ffi::write(out, &v) }
    };
    glGetTexGeniv(coord: u32, pname: u32, out: *mut i32) => |c| {
        let v = c.gl.get_tex_gen_iv(coord, pname);
        // SAFETY: as glGetTexGenfv.
        unsafe { crate::ffi::write(out, &v) }
    };
    glGetTexEnvfv(target: u32, pname: u32, out: *mut f32) => |c| {
        let v = c.gl.get_tex_env_fv(target, pname);
        // SAFETY: GL's contract: `out` has room for every value of `pname` (4 at most).
        unsafe { crate::ffi::write(out, &v) }
    };
    glGetTexEnviv(target: u32, pname: u32, out: *mut i32) => |c| {
        let v = c.gl.get_tex_env_iv(target, pname);
        // SAFETY: as glGetTexEnvfv.
        unsafe { crate::ffi::write(out, &v) }
    };
    glGetTexGendv(coord: u32, pname: u32, out: *mut f64) => |c| {
        // Planes are stored as floats; GL_TEXTURE_GEN_MODE is exact in either type.
        let v: Vec<f64> = c.gl.get_tex_gen_fv(coord, pname).into_iter().map(f64::from).collect();
        // SAFETY: as glGetTexGenfv.
        unsafe { crate::ffi::write(out, &v) }
    };
    glTexGeni(coord: u32, pname: u32, v: i32) => |c| c.gl.tex_gen_i(coord, pname, v);
    glTexGenf(coord: u32, pname: u32, v: f32) => |c| c.gl.tex_gen_i(coord, pname, v as i32);
    glTexGend(coord: u32, pname: u32, v: f64) => |c| c.gl.tex_gen_i(coord, pname, v as i32);
    glTexGeniv(coord: u32, pname: u32, p: *const i32) => |c| {
        // SAFETY: GL's contract, see `params`.
        let read = unsafe { params(pname, p, false) };
        tex_gen_v(c, coord, pname, read)
    };
    glTexGenfv(coord: u32, pname: u32, p: *const f32) => |c| {
        // SAFETY: GL's contract, see `params`.
        let read = unsafe { params(pname, p, false) };
        tex_gen_v(c, coord, pname, read)
    };
    glTexGendv(coord: u32, pname: u32, p: *const f64) => |c| {
        // SAFETY: GL's contract, see `params`.
        let read = unsafe { params(pname, p, false) };
        tex_gen_v(c, coord, pname, read)
    };
}
