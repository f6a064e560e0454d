//! Sampler objects (GL 3.3 / ARB_sampler_objects) with Mesa's validation: a sampler bound to
//! a unit replaces the sampling state of the texture bound there (filters, wraps, LOD
//! range and bias, border colour); base and max level, swizzle and GENERATE_MIPMAP stay the
//! texture's, and completeness follows from the merged parameters. The per-unit binding is
//! `TexUnit::sampler`; it is in no attribute group (llvmpipe keeps it across
//! glPopAttrib(TEXTURE_BIT), measured), so `attrib.rs` leaves it as it is.

use std::collections::HashMap;

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::enums::{MagFilter, MinFilter, Wrap};
use crate::query::Queried;
use crate::statemore::MoreOp;
use crate::texture::TexParams;
use crate::{GLenum, Gl};

/// GL_TEXTURE_COMPARE_MODE.
pub const TEXTURE_COMPARE_MODE: GLenum = 0x884C;
/// GL_TEXTURE_COMPARE_FUNC.
pub const TEXTURE_COMPARE_FUNC: GLenum = 0x884D;
/// GL_COMPARE_REF_TO_TEXTURE (= COMPARE_R_TO_TEXTURE).
pub const COMPARE_REF_TO_TEXTURE: GLenum = 0x884E;

/// One sampler object's state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Sampler {
    /// The sampling parameters (only the sampler part of [`TexParams`] is used).
    pub params: TexParams,
    /// The border colour as given (Mesa stores a sampler's unclamped).
    pub border: [f32; 4],
    /// GL_TEXTURE_COMPARE_MODE (stored; shadow comparison is not sampled by ffvk).
    pub compare_mode: GLenum,
    /// GL_TEXTURE_COMPARE_FUNC (stored).
    pub compare_func: GLenum,
}

impl Default for Sampler {
    fn default() -> Self {
        Self { params: TexParams::new(), border: [0.0; 4], compare_mode: gl::NONE, compare_func: gl::LEQUAL }
    }
}

/// The sampler objects of a context.
#[derive(Clone, Debug, Default)]
pub(crate) struct Samplers {
    objects: HashMap<u32, Sampler>,
    /// Lowest name glGenSamplers may try next.
    next_name: u32,
}

/// A glSamplerParameter argument as the call gave it.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Value {
    /// glSamplerParameteri / glSamplerParameteriv.
    Ints(Vec<i32>, bool),
    /// glSamplerParameterf / glSamplerParameterfv.
    Floats(Vec<f32>, bool),
}

/// The compiled sampler calls.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum SamplerOp {
    /// glBindSampler.
    Bind(u32, u32),
    /// glSamplerParameter* (sampler, pname, value).
    Parameter(u32, GLenum, Value),
}

impl From<SamplerOp> for crate::lists::ListOp {
    fn from(op: SamplerOp) -> Self {
        MoreOp::Sampler(op).into()
    }
}

/// Replays one compiled call.
pub(crate) fn replay<B: Backend>(ctx: &mut GlContext<B>, op: &SamplerOp) {
    match op {
        SamplerOp::Bind(u, s) => ctx.bind_sampler(*u, *s),
        SamplerOp::Parameter(s, p, v) => parameter(ctx, *s, *p, v.clone()),
    }
}

/// glGenSamplers: `n` new objects (names Mesa's way: the lowest free ones).
pub(crate) fn gen<B: Backend>(ctx: &mut GlContext<B>, n: i32) -> Vec<u32> {
    if n < 0 {
        ctx.set_error_why(gl::INVALID_VALUE, format_args!("n = {n}"));
        return Vec::new();
    }
    let s = &mut ctx.textures.samplers;
    let mut out = Vec::with_capacity(n as usize);
    let mut name = s.next_name.max(1);
    while out.len() < n as usize {
        if let std::collections::hash_map::Entry::Vacant(e) = s.objects.entry(name) {
            e.insert(Sampler::default());
            out.push(name);
        }
        name = name.wrapping_add(1).max(1);
    }
    s.next_name = name;
    out
}

/// glDeleteSamplers: names without an object (and 0) are skipped; a deleted sampler is
/// unbound from every unit.
pub(crate) fn delete<B: Backend>(ctx: &mut GlContext<B>, names: &[u32]) {
    let mut changed = false;
    for &name in names {
        if name == 0 || ctx.textures.samplers.objects.remove(&name).is_none() {
            continue;
        }
        for u in ctx.textures.units.iter_mut() {
            if u.sampler == name {
                u.sampler = 0;
                changed = true;
            }
        }
        ctx.textures.extra.unbind_sampler(name);
    }
    if changed {
        ctx.dirty();
    }
}

/// glIsSampler.
pub(crate) fn is<B: Backend>(ctx: &GlContext<B>, name: u32) -> bool {
    name != 0 && ctx.textures.samplers.objects.contains_key(&name)
}

/// glBindSampler.
pub(crate) fn bind<B: Backend>(ctx: &mut GlContext<B>, unit: u32, sampler: u32) {
    if ctx.record(|| SamplerOp::Bind(unit, sampler).into()) {
        return;
    }
    // Every image unit takes a sampler (`imageunits.rs`).
    let unit = unit as usize;
    if unit >= crate::imageunits::COMBINED_UNITS {
        return ctx.set_error_why(gl::INVALID_VALUE, format_args!("unit {unit}"));
    }
    if sampler != 0 && !is(ctx, sampler) {
        return ctx.set_error_why(gl::INVALID_OPERATION, format_args!("sampler {sampler} is not a sampler object"));
    }
    if crate::imageunits::sampler(&ctx.textures, unit) != sampler {
        crate::imageunits::set_sampler(&mut ctx.textures, unit, sampler);
        // Only the fixed-function units are drawn with.
        if unit < crate::imageunits::FIXED_UNITS {
            ctx.dirty();
        }
    }
}

/// Mesa's INT_TO_FLOAT: [-2^31, 2^31 - 1] onto [-1, 1] as (2i + 1) / (2^32 - 1).
fn int_to_float(i: i32) -> f32 {
    ((2.0 * f64::from(i) + 1.0) / 4294967295.0) as f32
}

fn enum_of(v: &Value) -> GLenum {
    match v {
        Value::Ints(i, _) => i.first().copied().unwrap_or(-1) as u32,
        Value::Floats(f, _) => f.first().map(|&f| f as i32).unwrap_or(-1) as u32,
    }
}

fn float_of(v: &Value) -> f32 {
    match v {
        Value::Ints(i, _) => i.first().map(|&i| i as f32).unwrap_or(0.0),
        Value::Floats(f, _) => f.first().copied().unwrap_or(0.0),
    }
}

/// glSamplerParameter{i,f,iv,fv}.
pub(crate) fn parameter<B: Backend>(ctx: &mut GlContext<B>, sampler: u32, pname: GLenum, v: Value) {
    if ctx.record(|| SamplerOp::Parameter(sampler, pname, v.clone()).into()) {
        return;
    }
    let Some(s) = ctx.textures.samplers.objects.get(&sampler).copied() else {
        return ctx.set_error_why(gl::INVALID_OPERATION, format_args!("sampler {sampler} is not a sampler object"));
    };
    let mut n = s;
    let e = enum_of(&v);
    let ok = match pname {
        gl::TEXTURE_MIN_FILTER => MinFilter::try_from(e).map(|f| n.params.min_filter = f).is_ok(),
        gl::TEXTURE_MAG_FILTER => MagFilter::try_from(e).map(|f| n.params.mag_filter = f).is_ok(),
        gl::TEXTURE_WRAP_S | gl::TEXTURE_WRAP_T | gl::TEXTURE_WRAP_R => {
            let i = match pname {
                gl::TEXTURE_WRAP_S => 0,
                gl::TEXTURE_WRAP_T => 1,
                _ => 2,
            };
            Wrap::try_from(e).map(|w| n.params.wrap[i] = w).is_ok()
        }
        gl::TEXTURE_MIN_LOD => {
            n.params.min_lod = float_of(&v);
            true
        }
        gl::TEXTURE_MAX_LOD => {
            n.params.max_lod = float_of(&v);
            true
        }
        gl::TEXTURE_LOD_BIAS => {
            n.params.lod_bias = float_of(&v);
            true
        }
        TEXTURE_COMPARE_MODE => {
            let ok = e == gl::NONE || e == COMPARE_REF_TO_TEXTURE;
            if ok {
                n.compare_mode = e;
            }
            ok
        }
        TEXTURE_COMPARE_FUNC => {
            let ok = (gl::NEVER..=gl::ALWAYS).contains(&e);
            if ok {
                n.compare_func = e;
            }
            ok
        }
        gl::TEXTURE_BORDER_COLOR => {
            // The scalar forms take no vector pname (Mesa: INVALID_ENUM).
            let c = match &v {
                Value::Ints(i, true) if i.len() >= 4 => [i[0], i[1], i[2], i[3]].map(int_to_float),
                Value::Floats(f, true) if f.len() >= 4 => [f[0], f[1], f[2], f[3]],
                _ => return ctx.set_error_why(gl::INVALID_ENUM, format_args!("pname GL_TEXTURE_BORDER_COLOR")),
            };
            n.border = c;
            n.params.border = c.map(crate::raster::clamp01);
            true
        }
        _ => {
            return ctx.set_error_why(
                gl::INVALID_ENUM,
                format_args!("pname {} is not a sampler parameter", crate::debug::enum_label(pname)),
            )
        }
    };
    if !ok {
        return ctx.set_error_why(gl::INVALID_ENUM, format_args!("param {}", crate::debug::enum_label(e)));
    }
    if n != s {
        ctx.textures.samplers.objects.insert(sampler, n);
        if ctx.textures.units.iter().any(|u| u.sampler == sampler) {
            ctx.dirty();
        }
    }
}

/// glGetSamplerParameter{i,f}v.
pub(crate) fn get<B: Backend>(ctx: &mut GlContext<B>, sampler: u32, pname: GLenum) -> Option<Queried> {
    let Some(s) = ctx.textures.samplers.objects.get(&sampler).copied() else {
        ctx.set_error_why(gl::INVALID_OPERATION, format_args!("sampler {sampler} is not a sampler object"));
        return None;
    };
    let p = &s.params;
    let e = |v: GLenum| Some(Queried::Ints(vec![v as i32]));
    let v = match pname {
        gl::TEXTURE_MIN_FILTER => e(p.min_filter.gl()),
        gl::TEXTURE_MAG_FILTER => e(p.mag_filter.gl()),
        gl::TEXTURE_WRAP_S => e(p.wrap[0].gl()),
        gl::TEXTURE_WRAP_T => e(p.wrap[1].gl()),
        gl::TEXTURE_WRAP_R => e(p.wrap[2].gl()),
        gl::TEXTURE_BORDER_COLOR => Some(Queried::Color(s.border.to_vec())),
        gl::TEXTURE_MIN_LOD => Some(Queried::Rounded(vec![p.min_lod])),
        gl::TEXTURE_MAX_LOD => Some(Queried::Rounded(vec![p.max_lod])),
        gl::TEXTURE_LOD_BIAS => Some(Queried::Rounded(vec![p.lod_bias])),
        TEXTURE_COMPARE_MODE => e(s.compare_mode),
        TEXTURE_COMPARE_FUNC => e(s.compare_func),
        _ => None,
    };
    if v.is_none() {
        ctx.set_error_why(
            gl::INVALID_ENUM,
            format_args!("pname {} is not a sampler parameter", crate::debug::enum_label(pname)),
        );
    }
    v
}

/// The parameters a draw samples unit `unit`'s texture with: the texture's own, or those of
/// the sampler bound to the unit (base/max level, swizzle and GENERATE_MIPMAP stay the
/// texture's).
pub(crate) fn merged<B: Backend>(ctx: &GlContext<B>, unit: usize, tex: &TexParams) -> TexParams {
    let name = crate::imageunits::sampler(&ctx.textures, unit);
    let Some(s) = (name != 0).then(|| ctx.textures.samplers.objects.get(&name)).flatten() else { return *tex };
    let p = &s.params;
    TexParams {
        min_filter: p.min_filter,
        mag_filter: p.mag_filter,
        wrap: p.wrap,
        border: p.border,
        min_lod: p.min_lod,
        max_lod: p.max_lod,
        lod_bias: p.lod_bias,
        // The comparison is sampler state too (GL 3.3 table 6.18); DEPTH_TEXTURE_MODE is not.
        depth: crate::shadow::DepthParams {
            compare: s.compare_mode == crate::shadow::COMPARE_R_TO_TEXTURE,
            func: crate::enums::CompareFunc::try_from(s.compare_func).unwrap_or(tex.depth.func),
            ..tex.depth
        },
        ..*tex
    }
}

/// glGet(SAMPLER_BINDING): the active unit's sampler.
pub(crate) fn get_state<B: Backend>(ctx: &GlContext<B>, pname: GLenum) -> Option<Vec<f32>> {
    (pname == gl::SAMPLER_BINDING).then(|| vec![crate::imageunits::sampler(&ctx.textures, ctx.textures.active) as f32])
}
