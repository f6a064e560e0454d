//! glTexParameter, glTexEnv and glTexGen with Mesa's validation.

use glam::Vec4;

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::enums::{Coord, EnvMode, MagFilter, MinFilter, TexGen, TexGenMode, Wrap};
use crate::query::Queried;
use crate::texcalls::active_object;
use crate::texture::TexTarget;
use crate::GLenum;

fn enum_param(p: &[f32], int: Option<i32>) -> GLenum {
    int.map(|i| i as u32).unwrap_or_else(|| p.first().copied().unwrap_or(-1.0) as i64 as u32)
}

/// glTexParameteri / glTexParameterf: a scalar pname only (errors name the caller's call).
#[track_caller]
pub(crate) fn tex_parameter_scalar<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    pname: GLenum,
    p: f32,
    int: Option<i32>,
) {
    if pname == gl::TEXTURE_BORDER_COLOR || pname == crate::texswizzle::TEXTURE_SWIZZLE_RGBA {
        // Compiled into a list, Mesa stores the scalar call as the vector one with
        // (param, 0, 0, 0) (its save_TexParameterf/i), which is then valid wherever it
        // runs (COMPILE_AND_EXECUTE included); GL 2.1 does not say otherwise.
        if ctx.compiling() {
            return tex_parameter(ctx, target, pname, &[p, 0.0, 0.0, 0.0], None);
        }
        // Mesa: "glTexParameteri(non-scalar pname)".
        if !ctx.in_begin() {
            ctx.set_error(gl::INVALID_ENUM);
        }
        return;
    }
    tex_parameter(ctx, target, pname, &[p], int)
}

/// glTexParameter{i,f,fv}.
pub(crate) fn tex_parameter<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    pname: GLenum,
    p: &[f32],
    int: Option<i32>,
) {
    if ctx.record(|| crate::lists::ListOp::TexParameter(target, pname, p.to_vec(), int)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    let Some(t) = TexTarget::from_gl(target) else { return ctx.set_error(gl::INVALID_ENUM) };
    let Some(&first) = p.first() else { return ctx.set_error(gl::INVALID_VALUE) };
    let e = enum_param(p, int);
    if t == TexTarget::Rect {
        if let Some(err) = crate::texrect::param_error(pname, e, first) {
            return ctx.set_error_why(err, format_args!("pname {} on GL_TEXTURE_RECTANGLE", label(pname)));
        }
    }
    let Some(obj) = active_object(ctx, t) else { return };
    let before = obj.params;
    let prm = &mut obj.params;
    let err = match pname {
        gl::TEXTURE_MIN_FILTER => match MinFilter::try_from(e) {
            Ok(f) => {
                prm.min_filter = f;
                None
            }
            Err(_) => Some(gl::INVALID_ENUM),
        },
        gl::TEXTURE_MAG_FILTER => match MagFilter::try_from(e) {
            Ok(f) => {
                prm.mag_filter = f;
                None
            }
            Err(_) => Some(gl::INVALID_ENUM),
        },
        gl::TEXTURE_WRAP_S | gl::TEXTURE_WRAP_T | gl::TEXTURE_WRAP_R => match Wrap::try_from(e) {
            Ok(w) => {
                let i = match pname {
                    gl::TEXTURE_WRAP_S => 0,
                    gl::TEXTURE_WRAP_T => 1,
                    _ => 2,
                };
                prm.wrap[i] = w;
                None
            }
            Err(_) => Some(gl::INVALID_ENUM),
        },
        gl::TEXTURE_BORDER_COLOR => {
            if p.len() < 4 {
                Some(gl::INVALID_VALUE)
            } else {
                prm.border = [p[0], p[1], p[2], p[3]].map(crate::raster::clamp01);
                None
            }
        }
        gl::TEXTURE_MIN_LOD => {
            prm.min_lod = first;
            None
        }
        gl::TEXTURE_MAX_LOD => {
            prm.max_lod = first;
            None
        }
        gl::TEXTURE_BASE_LEVEL => {
            // NaN too: Mesa converts with a C cast, which gives NaN the most negative
            // int on x86 (llvmpipe answers INVALID_VALUE).
            if first.is_nan() || first < 0.0 {
                Some(gl::INVALID_VALUE)
            } else {
                prm.base_level = first as i32;
                None
            }
        }
        gl::TEXTURE_MAX_LEVEL => {
            // NaN too: Mesa converts with a C cast, which gives NaN the most negative
            // int on x86 (llvmpipe answers INVALID_VALUE).
            if first.is_nan() || first < 0.0 {
                Some(gl::INVALID_VALUE)
            } else {
                prm.max_level = first as i32;
                None
            }
        }
        gl::TEXTURE_LOD_BIAS => {
            prm.lod_bias = first;
            None
        }
        gl::GENERATE_MIPMAP => {
            prm.generate_mipmap = first != 0.0;
            None
        }
        crate::texswizzle::TEXTURE_SWIZZLE_R..=crate::texswizzle::TEXTURE_SWIZZLE_RGBA => {
            crate::texswizzle::set(&mut prm.swizzle, pname, p, int)
        }
        p if crate::shadow::is_param(p) => crate::shadow::set(&mut prm.depth, pname, e),
        gl::TEXTURE_PRIORITY => {
            // Clamped, integers taken as they are (Mesa; measured: 2^30 reads back as 1).
            obj.priority = crate::raster::clamp01(first);
            None
        }
        _ => Some(gl::INVALID_ENUM),
    };
    let changed = active_object(ctx, t).is_some_and(|o| o.params != before);
    match err {
        Some(e) => ctx.set_error_why(
            e,
            format_args!(
                "pname {} with param {}",
                crate::debug::enum_label(pname),
                crate::debug::enum_label(enum_param(p, int))
            ),
        ),
        // A redundant call must not cost a new draw state (nor break draw batching).
        None if changed => ctx.dirty(),
        None => {}
    }
}

/// glTexEnv{i,f,fv}.
pub(crate) fn tex_env<B: Backend>(ctx: &mut GlContext<B>, target: GLenum, pname: GLenum, p: &[f32], int: Option<i32>) {
    if ctx.record(|| crate::lists::ListOp::TexEnv(target, pname, p.to_vec(), int)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    let Some(&first) = p.first() else { return ctx.set_error(gl::INVALID_VALUE) };
    if target == crate::points::POINT_SPRITE {
        return crate::points::tex_env(ctx, pname, first);
    }
    if ctx.textures.active >= crate::imageunits::FIXED_UNITS {
        return crate::imageunits::tex_env(ctx, target, pname, first);
    }
    let before = ctx.textures.units[ctx.textures.active].clone();
    let unit = &mut ctx.textures.units[ctx.textures.active];
    // GL_COMBINE's pnames first; `None` = not a combiner pname.
    let combine = match target {
        gl::TEXTURE_ENV => crate::combine::set(&mut unit.combine, pname, enum_param(p, int), first),
        _ => None,
    };
    let err = match (target, pname) {
        _ if combine.is_some() => combine.flatten(),
        (gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE) => match EnvMode::try_from(enum_param(p, int)) {
            Ok(m) => {
                unit.env_mode = m;
                None
            }
            Err(_) => Some(gl::INVALID_ENUM),
        },
        (gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR) => {
            if p.len() < 4 {
                Some(gl::INVALID_VALUE)
            } else {
                unit.env_color = [p[0], p[1], p[2], p[3]].map(crate::raster::clamp01);
                None
            }
        }
        (gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS) => {
            unit.lod_bias = first;
            None
        }
        _ => Some(gl::INVALID_ENUM),
    };
    let changed = ctx.textures.units[ctx.textures.active] != before;
    match err {
        Some(e) => ctx.set_error_why(
            e,
            format_args!(
                "pname {} with param {}",
                crate::debug::enum_label(pname),
                crate::debug::enum_label(enum_param(p, int))
            ),
        ),
        None if changed => ctx.dirty(),
        None => {}
    }
}

/// glGetTexEnv{f,i}v of the active unit (INVALID_OPERATION inside glBegin/glEnd,
/// INVALID_ENUM for a target/pname pair GL does not have).
pub(crate) fn get_tex_env<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    pname: GLenum,
) -> Option<crate::combine::EnvValue> {
    if ctx.in_begin() {
        return None;
    }
    if (target, pname) == (crate::points::POINT_SPRITE, crate::points::COORD_REPLACE) {
        let unit = crate::imageunits::fixed_unit(ctx, "glGetTexEnv(GL_COORD_REPLACE)")?;
        return Some(crate::combine::EnvValue::Enum(ctx.raster.points.coord_replace[unit] as GLenum));
    }
    let Some(unit) = ctx.textures.units.get(ctx.textures.active) else {
        return crate::imageunits::get_tex_env(ctx, target, pname);
    };
    let v = crate::combine::get(unit, target, pname);
    if v.is_none() {
        ctx.set_error_why(
            gl::INVALID_ENUM,
            format_args!("target {} pname {}", crate::debug::enum_label(target), crate::debug::enum_label(pname)),
        );
    }
    v
}

/// glTexGen{i,fv}.
pub(crate) fn tex_gen<B: Backend>(ctx: &mut GlContext<B>, coord: GLenum, pname: GLenum, p: &[f32], int: Option<i32>) {
    if ctx.record(|| crate::lists::ListOp::TexGen(coord, pname, p.to_vec(), int)) {
        return;
    }
    if ctx.in_begin() || crate::imageunits::fixed_unit(ctx, "glTexGen").is_none() {
        return;
    }
    let c = match coord {
        gl::S => 0,
        gl::T => 1,
        gl::R => 2,
        gl::Q => 3,
        _ => return ctx.set_error(gl::INVALID_ENUM),
    };
    if p.is_empty() {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    // The inverse modelview is only needed for EYE_PLANE.
    let inv = if pname == gl::EYE_PLANE { ctx.modelview().inverse() } else { glam::Mat4::IDENTITY };
    let before = ctx.textures.units[ctx.textures.active].texgen[c];
    let g = &mut ctx.textures.units[ctx.textures.active].texgen[c];
    match pname {
        gl::TEXTURE_GEN_MODE => {
            // Which coordinates accept which mode is TexGen::new's rule (typed API and facade alike).
            let coord = [Coord::S, Coord::T, Coord::R, Coord::Q][c];
            let Some(gen) = TexGenMode::try_from(enum_param(p, int)).ok().and_then(|m| TexGen::new(coord, m)) else {
                return ctx.set_error(gl::INVALID_ENUM);
            };
            g.mode = gen.mode();
        }
        gl::OBJECT_PLANE | gl::EYE_PLANE => {
            if p.len() < 4 {
                return ctx.set_error(gl::INVALID_VALUE);
            }
            let v = Vec4::new(p[0], p[1], p[2], p[3]);
            if pname == gl::OBJECT_PLANE {
                g.object_plane = v;
            } else {
                // (p1..p4)·M⁻¹ of the modelview current now (GL 2.1 §2.11.4).
                g.eye_plane = inv.transpose() * v;
            }
        }
        _ => return ctx.set_error(gl::INVALID_ENUM),
    }
    if ctx.textures.units[ctx.textures.active].texgen[c] != before {
        ctx.dirty();
    }
}

/// glGetTexParameter{f,i}v of the object bound to `target` on the active unit
/// (INVALID_ENUM for an unknown target or pname, INVALID_OPERATION inside glBegin/glEnd).
pub(crate) fn get_tex_parameter<B: Backend>(ctx: &mut GlContext<B>, target: GLenum, pname: GLenum) -> Option<Queried> {
    if ctx.in_begin() {
        return None;
    }
    let obj = TexTarget::from_gl(target).and_then(|t| ctx.bound_object(ctx.textures.active, t));
    let Some((p, priority, immutable)) = obj.map(|o| (o.params, o.priority, o.immutable_levels)) else {
        ctx.set_error_why(gl::INVALID_ENUM, format_args!("target {} is not a texture target", label(target)));
        return None;
    };
    let int = |v: i32| Some(Queried::Ints(vec![v]));
    let e = |v: GLenum| int(v as i32);
    let p_depth = p.depth;
    let v = match pname {
        gl::TEXTURE_MIN_FILTER => e(p.min_filter.gl()),
        gl::TEXTURE_MAG_FILTER => e(p.mag_filter.gl()),
        gl::TEXTURE_WRAP_S => e(p.wrap[0].gl()),
        gl::TEXTURE_WRAP_T => e(p.wrap[1].gl()),
        gl::TEXTURE_WRAP_R => e(p.wrap[2].gl()),
        gl::TEXTURE_BORDER_COLOR => Some(Queried::Color(p.border.to_vec())),
        gl::TEXTURE_MIN_LOD => Some(Queried::Rounded(vec![p.min_lod])),
        gl::TEXTURE_MAX_LOD => Some(Queried::Rounded(vec![p.max_lod])),
        gl::TEXTURE_BASE_LEVEL => int(p.base_level),
        crate::texswizzle::TEXTURE_SWIZZLE_R..=crate::texswizzle::TEXTURE_SWIZZLE_RGBA => {
            Some(Queried::Ints(crate::texswizzle::get(&p.swizzle, pname)))
        }
        gl::TEXTURE_MAX_LEVEL => int(p.max_level),
        gl::TEXTURE_LOD_BIAS => Some(Queried::Rounded(vec![p.lod_bias])),
        gl::GENERATE_MIPMAP => int(i32::from(p.generate_mipmap)),
        gl::TEXTURE_PRIORITY => Some(Queried::Color(vec![priority])),
        p if crate::shadow::is_param(p) => Some(crate::shadow::get(&p_depth, pname)),
        gl::TEXTURE_RESIDENT => int(1),
        gl::TEXTURE_IMMUTABLE_FORMAT => int(i32::from(immutable > 0)),
        gl::TEXTURE_IMMUTABLE_LEVELS => int(immutable as i32),
        _ => None,
    };
    if v.is_none() {
        ctx.set_error_why(gl::INVALID_ENUM, format_args!("pname {} is not a texture parameter", label(pname)));
    }
    v
}

/// glGetTexGen{f,i}v of the active unit: TEXTURE_GEN_MODE, OBJECT_PLANE and EYE_PLANE (as
/// stored: in eye coordinates of its specification time).
pub(crate) fn get_tex_gen<B: Backend>(ctx: &mut GlContext<B>, coord: GLenum, pname: GLenum) -> Option<Queried> {
    if ctx.in_begin() {
        return None;
    }
    let unit = crate::imageunits::fixed_unit(ctx, "glGetTexGen")?;
    let c = match coord {
        gl::S => 0,
        gl::T => 1,
        gl::R => 2,
        gl::Q => 3,
        _ => {
            ctx.set_error_why(gl::INVALID_ENUM, format_args!("coord {} is not S, T, R or Q", label(coord)));
            return None;
        }
    };
    let g = ctx.textures.units[unit].texgen[c];
    let v = match pname {
        gl::TEXTURE_GEN_MODE => Some(Queried::Ints(vec![g.mode.gl() as i32])),
        gl::OBJECT_PLANE => Some(Queried::Floats(g.object_plane.to_array().to_vec())),
        gl::EYE_PLANE => Some(Queried::Floats(g.eye_plane.to_array().to_vec())),
        _ => None,
    };
    if v.is_none() {
        ctx.set_error_why(gl::INVALID_ENUM, format_args!("pname {} is not a texgen parameter", label(pname)));
    }
    v
}

fn label(v: GLenum) -> String {
    crate::debug::enum_label(v)
}
