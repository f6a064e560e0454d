//! glFog* (GL 2.1 §3.10): the fog state, its validation (Mesa's, the reference), its glGet
//! values and the uniforms a draw packs from it.
//!
//! The fog coordinate is by default the absolute eye-space z of the vertex (FRAGMENT_DEPTH, as Mesa's
//! fixed-function vertex program computes it) or the vertex's own fog coordinate
//! (FOG_COORDINATE, `seccolor.rs`), interpolated per fragment; the factor and the blend
//! with the fog colour are computed in the fragment stage after the colour sum.
//! NV_fog_distance's GL_FOG_DISTANCE_MODE_NV picks how FRAGMENT_DEPTH's distance is
//! measured (radial, signed or absolute eye-plane distance).

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::enums::{FogCoordSource, FogDistanceMode, FogMode};
use crate::GLenum;

/// The fog group of GL's state (GL_FOG_BIT), with GL's initial values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fog {
    /// GL_FOG.
    pub enabled: bool,
    /// GL_FOG_MODE.
    pub mode: FogMode,
    /// GL_FOG_DENSITY (≥ 0).
    pub density: f32,
    /// GL_FOG_START.
    pub start: f32,
    /// GL_FOG_END.
    pub end: f32,
    /// GL_FOG_INDEX (colour-index mode only; stored for glGet).
    pub index: f32,
    /// GL_FOG_COLOR, clamped to [0, 1] (every ffvk colour buffer is fixed-point).
    pub color: [f32; 4],
    /// GL_FOG_COORDINATE_SOURCE.
    pub source: FogCoordSource,
    /// GL_FOG_HINT (part of GL_HINT_BIT; no effect: fog is computed per fragment).
    pub hint: GLenum,
    /// GL_FOG_DISTANCE_MODE_NV (NV_fog_distance; part of GL_FOG_BIT as in Mesa).
    pub distance: FogDistanceMode,
}

impl Default for Fog {
    fn default() -> Self {
        Self {
            enabled: false,
            mode: FogMode::Exp,
            density: 1.0,
            start: 0.0,
            end: 1.0,
            index: 0.0,
            color: [0.0; 4],
            source: FogCoordSource::FragmentDepth,
            hint: gl::DONT_CARE,
            distance: FogDistanceMode::EyePlaneAbsolute,
        }
    }
}

impl Fog {
    /// The uniform values: (fog colour, (density, start, end, 1 / (end − start))). As Mesa,
    /// end = start gives a scale of 1.
    pub fn uniforms(&self) -> ([f32; 4], [f32; 4]) {
        let d = self.end - self.start;
        let scale = if d == 0.0 { 1.0 } else { 1.0 / d };
        (self.color, [self.density, self.start, self.end, scale])
    }
}

/// glFogf/glFogi (Mesa: the scalar is the first of four, the rest 0, so a vector pname is
/// taken too).
pub(crate) fn fog_scalar<B: Backend>(ctx: &mut GlContext<B>, pname: GLenum, param: f32) {
    fog(ctx, pname, [param, 0.0, 0.0, 0.0])
}

/// glFogfv: `params` as given (missing values read as 0, no panic on a short slice).
pub(crate) fn fog_fv<B: Backend>(ctx: &mut GlContext<B>, pname: GLenum, params: &[f32]) {
    let mut p = [0.0; 4];
    for (d, s) in p.iter_mut().zip(params) {
        *d = *s;
    }
    fog(ctx, pname, p)
}

/// glFogiv: FOG_COLOR's integers are normalised ([-2³¹+1, 2³¹-1] onto [-1, 1]) as Mesa's
/// INT_TO_FLOAT does, every other value converts directly.
pub(crate) fn fog_iv<B: Backend>(ctx: &mut GlContext<B>, pname: GLenum, params: &[i32]) {
    let mut p = [0.0; 4];
    let n = if pname == gl::FOG_COLOR { 4 } else { 1 };
    for (d, &s) in p.iter_mut().zip(params).take(n) {
        *d = if pname == gl::FOG_COLOR { ((2.0 * s as f64 + 1.0) / 4294967295.0) as f32 } else { s as f32 };
    }
    fog(ctx, pname, p)
}

fn fog<B: Backend>(ctx: &mut GlContext<B>, pname: GLenum, p: [f32; 4]) {
    if ctx.record(|| crate::lists::ListOp::Fog(pname, p)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    let mut f = ctx.raster.fog;
    let token = p[0] as i32 as GLenum;
    match pname {
        gl::FOG_MODE => match FogMode::try_from(token) {
            Ok(m) => f.mode = m,
            Err(_) => return bad_value(ctx, "GL_FOG_MODE", token),
        },
        gl::FOG_DENSITY if p[0] < 0.0 => {
            return ctx.set_error_why(gl::INVALID_VALUE, format_args!("glFog: GL_FOG_DENSITY {} < 0", p[0]))
        }
        gl::FOG_DENSITY => f.density = p[0],
        gl::FOG_START => f.start = p[0],
        gl::FOG_END => f.end = p[0],
        gl::FOG_INDEX => f.index = p[0],
        gl::FOG_COLOR => f.color = p.map(crate::raster::clamp01),
        gl::FOG_COORDINATE_SOURCE => match FogCoordSource::try_from(token) {
            Ok(s) => f.source = s,
            Err(_) => return bad_value(ctx, "GL_FOG_COORDINATE_SOURCE", token),
        },
        gl::FOG_DISTANCE_MODE_NV => match FogDistanceMode::try_from(token) {
            Ok(m) => f.distance = m,
            Err(_) => return bad_value(ctx, "GL_FOG_DISTANCE_MODE_NV", token),
        },
        _ => {
            return ctx.set_error_why(
                gl::INVALID_ENUM,
                format_args!("glFog: pname {} is not a fog parameter", crate::debug::enum_label(pname)),
            )
        }
    }
    if f != ctx.raster.fog {
        ctx.raster.fog = f;
        ctx.dirty();
    }
}

fn bad_value<B: Backend>(ctx: &mut GlContext<B>, pname: &str, token: GLenum) {
    ctx.set_error_why(
        gl::INVALID_ENUM,
        format_args!("glFog: {} is not a value of {pname}", crate::debug::enum_label(token)),
    )
}

/// glGet of the fog state; None = not a fog pname.
pub(crate) fn get(f: &Fog, pname: GLenum) -> Option<Vec<f32>> {
    let one = |v: f32| Some(vec![v]);
    match pname {
        gl::FOG_MODE => one(f.mode.gl() as f32),
        gl::FOG_DENSITY => one(f.density),
        gl::FOG_START => one(f.start),
        gl::FOG_END => one(f.end),
        gl::FOG_INDEX => one(f.index),
        gl::FOG_COLOR => Some(f.color.to_vec()),
        gl::FOG_COORDINATE_SOURCE => one(f.source.gl() as f32),
        gl::FOG_HINT => one(f.hint as f32),
        gl::FOG_DISTANCE_MODE_NV => one(f.distance.gl() as f32),
        _ => None,
    }
}
