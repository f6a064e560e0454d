//! Texture objects, images, parameters, environment and coordinate generation.
//!
//! Besides forwarding, this area records image sizes per (texture, face,
//! level) so snapshots of a framebuffer object get the attachment's size.

use ffvk_gl::{consts as gl, GLenum, Gl};

use super::{unit_index, unsupported_because, GlState, Outcome};
use crate::args::{Args, Result};

/// The binding point an image target belongs to (faces → cube map), or
/// `None` for proxies and targets ffvk does not know.
fn binding_of(target: GLenum) -> Option<GLenum> {
    match target {
        gl::TEXTURE_1D => Some(gl::TEXTURE_1D),
        gl::TEXTURE_2D => Some(gl::TEXTURE_2D),
        gl::TEXTURE_CUBE_MAP_POSITIVE_X..=gl::TEXTURE_CUBE_MAP_NEGATIVE_Z => Some(gl::TEXTURE_CUBE_MAP),
        _ => None,
    }
}

/// Remembers the size of the image at (bound texture, target, level).
fn note_size(st: &mut GlState, target: GLenum, level: i32, w: i32, h: i32) {
    if let Some(binding) = binding_of(target) {
        let tex = st.bound_textures.get(&(st.active_unit, binding)).copied().unwrap_or(0);
        st.tex_sizes.insert((tex, target, level), (w, h));
    }
}

/// Parameters whose values are real numbers (everything else is an enum or
/// integer, sent through the integer entry point so ffvk sees exact values).
fn is_real_param(pname: GLenum) -> bool {
    matches!(
        pname,
        gl::TEXTURE_MIN_LOD | gl::TEXTURE_MAX_LOD | gl::TEXTURE_LOD_BIAS | gl::TEXTURE_PRIORITY | gl::RGB_SCALE
    ) || pname == gl::ALPHA_SCALE
        || pname == 0x84FE // TEXTURE_MAX_ANISOTROPY
}

/// Dispatches the area's calls.
pub fn dispatch(name: &str, a: &Args, g: &mut dyn Gl, st: &mut GlState) -> Result<Option<Outcome>> {
    match name {
        // ---- sampler objects (GL 3.3 / ARB_sampler_objects), names mapped as textures' ----
        "glGenSamplers" => {
            let n = a.i(0)?;
            let traced = a.uints(1).unwrap_or_default();
            let ours = g.gen_samplers(n);
            for (t, o) in traced.iter().zip(&ours) {
                st.names.samplers.insert(*t, *o);
            }
        }
        "glDeleteSamplers" => {
            let n = a.i(0)?;
            let mut traced = a.uints(1).unwrap_or_default();
            traced.truncate(n.max(0) as usize);
            let ours: Vec<u32> = traced.iter().filter_map(|t| st.names.samplers.remove(*t)).collect();
            if n < 0 {
                let _ = g.gen_samplers(n);
            } else {
                g.delete_samplers(&ours);
            }
        }
        "glIsSampler" => {
            let s = st.names.samplers.lookup(a.u(0)?);
            let _ = g.is_sampler(s);
        }
        "glBindSampler" => g.bind_sampler(a.u(0)?, st.names.samplers.lookup(a.u(1)?)),
        "glSamplerParameteri" | "glSamplerParameterf" => {
            let (s, pname, v) = (st.names.samplers.lookup(a.u(0)?), a.u(1)?, a.d(2)?);
            if is_real_param(pname) {
                g.sampler_parameter_f(s, pname, v as f32)
            } else {
                g.sampler_parameter_i(s, pname, v as i32)
            }
        }
        "glSamplerParameteriv" => {
            let (s, pname) = (st.names.samplers.lookup(a.u(0)?), a.u(1)?);
            let v: Vec<i32> = a.doubles(2)?.into_iter().map(|x| x as i32).collect();
            g.sampler_parameter_iv(s, pname, &v)
        }
        "glSamplerParameterfv" => {
            let (s, pname) = (st.names.samplers.lookup(a.u(0)?), a.u(1)?);
            let v = a.floats(2, 1)?;
            g.sampler_parameter_fv(s, pname, &v)
        }
        "glGetSamplerParameteriv" => {
            let _ = g.get_sampler_parameter_iv(st.names.samplers.lookup(a.u(0)?), a.u(1)?);
        }
        "glGetSamplerParameterfv" => {
            let _ = g.get_sampler_parameter_fv(st.names.samplers.lookup(a.u(0)?), a.u(1)?);
        }
        "glGenTextures" => {
            let n = a.i(0)?;
            let traced = a.uints(1).unwrap_or_default();
            let ours = g.gen_textures(n);
            for (t, o) in traced.iter().zip(&ours) {
                st.names.textures.insert(*t, *o);
            }
        }
        "glDeleteTextures" => {
            let Some(traced) = delete_names(a, g)? else { return Ok(Some(Outcome::Done)) };
            let ours: Vec<u32> = traced.iter().filter_map(|t| st.names.textures.remove(*t)).collect();
            st.bound_textures.retain(|_, t| !traced.contains(t));
            g.delete_textures(&ours);
        }
        "glBindTexture" => {
            let (target, traced) = (a.u(0)?, a.u(1)?);
            let ours = st.names.textures.get_or_gen(traced, || g.gen_textures(1).first().copied().unwrap_or(0));
            st.bound_textures.insert((st.active_unit, target), traced);
            g.bind_texture(target, ours);
        }
        "glActiveTexture" => {
            let unit = a.u(0)?;
            st.active_unit = unit_index(unit);
            g.active_texture(unit);
        }
        "glTexStorage1D" => g.tex_storage_1d(a.u(0)?, a.i(1)?, a.u(2)?, a.i(3)?),
        "glTexStorage2D" => {
            let (target, levels, internal, w, h) = (a.u(0)?, a.i(1)?, a.u(2)?, a.i(3)?, a.i(4)?);
            // Framebuffer snapshots need the levels' sizes, as after glTexImage2D.
            let faces: Vec<GLenum> = if target == gl::TEXTURE_CUBE_MAP {
                (0..6).map(|f| gl::TEXTURE_CUBE_MAP_POSITIVE_X + f).collect()
            } else {
                vec![target]
            };
            for level in 0..levels.clamp(0, 16) {
                for &f in &faces {
                    note_size(st, f, level, (w >> level).max(1), (h >> level).max(1));
                }
            }
            g.tex_storage_2d(target, levels, internal, w, h)
        }
        "glTexStorage3D" => g.tex_storage_3d(a.u(0)?, a.i(1)?, a.u(2)?, a.i(3)?, a.i(4)?, a.i(5)?),
        "glPixelStorei" | "glPixelStoref" => {
            // Mesa's glPixelStoref rounds to the nearest integer (IROUND), not toward 0.
            let (pname, param) = (a.u(0)?, a.d(1)?.round() as i32);
            if (gl::PACK_SWAP_BYTES..=gl::PACK_ALIGNMENT).contains(&pname) {
                st.pack_store.insert(pname, param);
            }
            g.pixel_store_i(pname, param);
        }
        "glTexImage2D" => {
            let (target, level, internal) = (a.u(0)?, a.i(1)?, a.i(2)?);
            let (w, h, border, format, ty) = (a.i(3)?, a.i(4)?, a.i(5)?, a.u(6)?, a.u(7)?);
            note_size(st, target, level, w, h);
            if let Some(bytes) = super::pbo::unpack_bytes(a, 8, g)? {
                g.tex_image_2d(target, level, internal, w, h, border, format, ty, Some(&bytes));
                return Ok(Some(Outcome::Done));
            }
            let Ok(pixels) = a.blob(8) else { return Ok(Some(unsupported_because(a, "pixel buffer object"))) };
            g.tex_image_2d(target, level, internal, w, h, border, format, ty, pixels);
        }
        "glTexSubImage2D" => {
            let (target, level, x, y, w, h, format, ty) =
                (a.u(0)?, a.i(1)?, a.i(2)?, a.i(3)?, a.i(4)?, a.i(5)?, a.u(6)?, a.u(7)?);
            if let Some(bytes) = super::pbo::unpack_bytes(a, 8, g)? {
                g.tex_sub_image_2d(target, level, x, y, w, h, format, ty, &bytes);
                return Ok(Some(Outcome::Done));
            }
            let Ok(pixels) = a.blob(8) else { return Ok(Some(unsupported_because(a, "pixel buffer object"))) };
            match pixels {
                Some(pixels) => g.tex_sub_image_2d(target, level, x, y, w, h, format, ty, pixels),
                // NULL client memory with something to read: GL checks every
                // argument (Mesa then stores nothing). Two empty updates at
                // the rectangle's corners get exactly those checks, the far
                // one the bound x + w <= width, and change nothing.
                None if w > 0 && h > 0 => {
                    g.tex_sub_image_2d(target, level, x, y, 0, 0, format, ty, &[]);
                    let (x2, y2) = (x.saturating_add(w), y.saturating_add(h));
                    g.tex_sub_image_2d(target, level, x2, y2, 0, 0, format, ty, &[]);
                }
                // Nothing to read: GL's checks (a negative size) and no effect.
                None => g.tex_sub_image_2d(target, level, x, y, w, h, format, ty, &[]),
            }
        }
        // imageSize bytes; NULL data (undefined contents) or a blob of another length is
        // given as imageSize zero bytes, so GL's size check sees the traced imageSize.
        "glCompressedTexImage2D" => {
            let (target, level, internal) = (a.u(0)?, a.i(1)?, a.u(2)?);
            let (w, h, border, size) = (a.i(3)?, a.i(4)?, a.i(5)?, a.i(6)?);
            let Ok(data) = a.blob(7) else { return Ok(Some(unsupported_because(a, "pixel buffer object"))) };
            let zeros = vec![0; size.max(0) as usize];
            let data = data.filter(|d| d.len() == zeros.len()).unwrap_or(&zeros);
            note_size(st, target, level, w, h);
            g.compressed_tex_image_2d(target, level, internal, w, h, border, data);
        }
        "glCompressedTexSubImage2D" => {
            let (target, level, x, y) = (a.u(0)?, a.i(1)?, a.i(2)?, a.i(3)?);
            let (w, h, format, size) = (a.i(4)?, a.i(5)?, a.u(6)?, a.i(7)?);
            let Ok(data) = a.blob(8) else { return Ok(Some(unsupported_because(a, "pixel buffer object"))) };
            let zeros = vec![0; size.max(0) as usize];
            let data = data.filter(|d| d.len() == zeros.len()).unwrap_or(&zeros);
            g.compressed_tex_sub_image_2d(target, level, x, y, w, h, format, data);
        }
        // No 1D/3D compressed form in GL 2.1: the calls give GL's error; the data is not read.
        "glCompressedTexImage1D" => g.compressed_tex_image_1d(a.u(0)?, a.i(1)?, a.u(2)?, a.i(3)?, a.i(4)?, &[]),
        "glCompressedTexSubImage1D" => g.compressed_tex_sub_image_1d(a.u(0)?, a.i(1)?, a.i(2)?, a.i(3)?, a.u(4)?, &[]),
        "glCompressedTexImage3D" => {
            let size = (a.i(3)?, a.i(4)?, a.i(5)?);
            g.compressed_tex_image_3d(a.u(0)?, a.i(1)?, a.u(2)?, size, a.i(6)?, &[])
        }
        "glCompressedTexSubImage3D" => {
            let (offset, size) = ((a.i(2)?, a.i(3)?, a.i(4)?), (a.i(5)?, a.i(6)?, a.i(7)?));
            g.compressed_tex_sub_image_3d(a.u(0)?, a.i(1)?, offset, size, a.u(8)?, &[])
        }
        "glCopyTexImage2D" => {
            let (target, level, internal) = (a.u(0)?, a.i(1)?, a.u(2)?);
            let (x, y, w, h, border) = (a.i(3)?, a.i(4)?, a.i(5)?, a.i(6)?, a.i(7)?);
            note_size(st, target, level, w, h);
            g.copy_tex_image_2d(target, level, internal, x, y, w, h, border);
        }
        "glCopyTexSubImage2D" => {
            g.copy_tex_sub_image_2d(a.u(0)?, a.i(1)?, a.i(2)?, a.i(3)?, a.i(4)?, a.i(5)?, a.i(6)?, a.i(7)?)
        }
        "glTexImage1D" => {
            let (target, level, internal) = (a.u(0)?, a.i(1)?, a.i(2)?);
            let (w, border, format, ty) = (a.i(3)?, a.i(4)?, a.u(5)?, a.u(6)?);
            let Ok(pixels) = a.blob(7) else { return Ok(Some(unsupported_because(a, "pixel buffer object"))) };
            note_size(st, target, level, w, 1);
            g.tex_image_1d(target, level, internal, w, border, format, ty, pixels);
        }
        "glTexSubImage1D" => {
            let (target, level, x, w, format, ty) = (a.u(0)?, a.i(1)?, a.i(2)?, a.i(3)?, a.u(4)?, a.u(5)?);
            let Ok(pixels) = a.blob(6) else { return Ok(Some(unsupported_because(a, "pixel buffer object"))) };
            match pixels {
                Some(pixels) => g.tex_sub_image_1d(target, level, x, w, format, ty, pixels),
                // NULL client memory: GL's checks only, as glTexSubImage2D above.
                None if w > 0 => {
                    g.tex_sub_image_1d(target, level, x, 0, format, ty, &[]);
                    g.tex_sub_image_1d(target, level, x.saturating_add(w), 0, format, ty, &[]);
                }
                None => g.tex_sub_image_1d(target, level, x, w, format, ty, &[]),
            }
        }
        "glCopyTexImage1D" => {
            let (target, level, internal) = (a.u(0)?, a.i(1)?, a.u(2)?);
            let (x, y, w, border) = (a.i(3)?, a.i(4)?, a.i(5)?, a.i(6)?);
            note_size(st, target, level, w, 1);
            g.copy_tex_image_1d(target, level, internal, x, y, w, border);
        }
        "glCopyTexSubImage1D" => g.copy_tex_sub_image_1d(a.u(0)?, a.i(1)?, a.i(2)?, a.i(3)?, a.i(4)?, a.i(5)?),
        "glTexImage3D" => {
            let (target, level, internal) = (a.u(0)?, a.i(1)?, a.i(2)?);
            let (w, h, d, border, format, ty) = (a.i(3)?, a.i(4)?, a.i(5)?, a.i(6)?, a.u(7)?, a.u(8)?);
            let Ok(pixels) = a.blob(9) else { return Ok(Some(unsupported_because(a, "pixel buffer object"))) };
            g.tex_image_3d(target, level, internal, w, h, d, border, format, ty, pixels);
        }
        "glTexSubImage3D" => {
            let (target, level, x, y, z) = (a.u(0)?, a.i(1)?, a.i(2)?, a.i(3)?, a.i(4)?);
            let (w, h, d, format, ty) = (a.i(5)?, a.i(6)?, a.i(7)?, a.u(8)?, a.u(9)?);
            let Ok(pixels) = a.blob(10) else { return Ok(Some(unsupported_because(a, "pixel buffer object"))) };
            match pixels {
                Some(pixels) => g.tex_sub_image_3d(target, level, x, y, z, w, h, d, format, ty, pixels),
                // NULL client memory: GL's checks only, as glTexSubImage2D above.
                None if w > 0 && h > 0 && d > 0 => {
                    g.tex_sub_image_3d(target, level, x, y, z, 0, 0, 0, format, ty, &[]);
                    let (x2, y2, z2) = (x.saturating_add(w), y.saturating_add(h), z.saturating_add(d));
                    g.tex_sub_image_3d(target, level, x2, y2, z2, 0, 0, 0, format, ty, &[]);
                }
                None => g.tex_sub_image_3d(target, level, x, y, z, w, h, d, format, ty, &[]),
            }
        }
        "glCopyTexSubImage3D" => {
            let (target, level, xo, yo, zo) = (a.u(0)?, a.i(1)?, a.i(2)?, a.i(3)?, a.i(4)?);
            g.copy_tex_sub_image_3d(target, level, xo, yo, zo, a.i(5)?, a.i(6)?, a.i(7)?, a.i(8)?)
        }
        "glGenerateMipmap" => g.generate_mipmap(a.u(0)?),
        "glTexParameteri" | "glTexParameterf" => {
            let (target, pname, v) = (a.u(0)?, a.u(1)?, a.d(2)?);
            if is_real_param(pname) {
                g.tex_parameter_f(target, pname, v as f32)
            } else {
                g.tex_parameter_i(target, pname, v as i32)
            }
        }
        "glTexParameteriv" | "glTexParameterfv" => {
            let (target, pname) = (a.u(0)?, a.u(1)?);
            let v = a.floats(2, 1)?;
            if pname == gl::TEXTURE_BORDER_COLOR || pname == ffvk_gl::texswizzle::TEXTURE_SWIZZLE_RGBA {
                g.tex_parameter_fv(target, pname, &v)
            } else if is_real_param(pname) {
                g.tex_parameter_f(target, pname, v[0])
            } else {
                g.tex_parameter_i(target, pname, v[0] as i32)
            }
        }
        "glTexEnvi" | "glTexEnvf" => {
            let (target, pname, v) = (a.u(0)?, a.u(1)?, a.d(2)?);
            if is_real_param(pname) {
                g.tex_env_f(target, pname, v as f32)
            } else {
                g.tex_env_i(target, pname, v as i32)
            }
        }
        "glTexEnviv" | "glTexEnvfv" => {
            let (target, pname) = (a.u(0)?, a.u(1)?);
            let v = a.floats(2, 1)?;
            if pname == gl::TEXTURE_ENV_COLOR {
                let v = if name == "glTexEnviv" { v.iter().map(|x| x / i32::MAX as f32).collect() } else { v };
                g.tex_env_fv(target, pname, &v)
            } else if is_real_param(pname) {
                g.tex_env_f(target, pname, v[0])
            } else {
                g.tex_env_i(target, pname, v[0] as i32)
            }
        }
        "glTexGeni" | "glTexGenf" | "glTexGend" => g.tex_gen_i(a.u(0)?, a.u(1)?, a.d(2)? as i32),
        "glTexGeniv" | "glTexGenfv" | "glTexGendv" => {
            let (coord, pname) = (a.u(0)?, a.u(1)?);
            let v = a.floats(2, 1)?;
            if pname == gl::OBJECT_PLANE || pname == gl::EYE_PLANE {
                g.tex_gen_fv(coord, pname, &v)
            } else {
                g.tex_gen_i(coord, pname, v[0] as i32)
            }
        }
        _ => return Ok(None),
    }
    Ok(Some(Outcome::Done))
}

/// The names a glDelete*(n, names) call deletes: the first `n` recorded, or
/// `None` when GL rejects the call. A negative `n` is GL's INVALID_VALUE
/// (INVALID_OPERATION inside Begin/End), the same check glGen* makes, so
/// `glGenTextures(n)` raises it and creates nothing.
pub fn delete_names(a: &Args, g: &mut dyn Gl) -> Result<Option<Vec<u32>>> {
    let n = a.i(0)?;
    if n < 0 {
        let _ = g.gen_textures(n);
        return Ok(None);
    }
    let mut traced = a.uints(1)?;
    traced.truncate(n as usize);
    Ok(Some(traced))
}
