//! Points: glPointSize, glPointParameter (GL 1.4 size clamp, distance attenuation, fade
//! threshold; GL 2.0 sprite coordinate origin), GL_POINT_SPRITE with per-unit
//! GL_COORD_REPLACE (glTexEnv target GL_POINT_SPRITE) and GL_POINT_SMOOTH — the calls, their
//! state, glGet / glIsEnabled, the POINT_BIT / ENABLE_BIT groups and list ops.
//!
//! Aliased points follow GL's (and llvmpipe's) rule: the size is rounded to an integer n
//! and the square is centred on the pixel centre (odd n) or pixel corner (even n) nearest
//! the vertex; the vertex shader snaps the position and rounds the size, so that the
//! device's square points cover exactly those pixels. Sprites are not snapped.

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::state::UNITS;
use crate::GLenum;

/// GL_POINT_SIZE_MIN.
pub const POINT_SIZE_MIN: GLenum = 0x8126;
/// GL_POINT_SIZE_MAX.
pub const POINT_SIZE_MAX: GLenum = 0x8127;
/// GL_POINT_FADE_THRESHOLD_SIZE.
pub const POINT_FADE_THRESHOLD_SIZE: GLenum = 0x8128;
/// GL_POINT_DISTANCE_ATTENUATION.
pub const POINT_DISTANCE_ATTENUATION: GLenum = 0x8129;
/// GL_POINT_SPRITE (enable cap and glTexEnv target).
pub const POINT_SPRITE: GLenum = 0x8861;
/// GL_COORD_REPLACE.
pub const COORD_REPLACE: GLenum = 0x8862;
/// GL_POINT_SPRITE_COORD_ORIGIN.
pub const POINT_SPRITE_COORD_ORIGIN: GLenum = 0x8CA0;
/// GL_LOWER_LEFT.
pub const LOWER_LEFT: GLenum = 0x8CA1;
/// GL_UPPER_LEFT.
pub const UPPER_LEFT: GLenum = 0x8CA2;

/// Largest point size (llvmpipe's; lavapipe's pointSizeRange is [0, 255]).
pub const SIZE_MAX: f32 = 255.0;

/// Point state beyond the size (kept in `Raster`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointState {
    /// GL_POINT_SMOOTH.
    pub smooth: bool,
    /// GL_POINT_SPRITE.
    pub sprite: bool,
    /// GL_POINT_SPRITE_COORD_ORIGIN is GL_LOWER_LEFT (initial: UPPER_LEFT).
    pub origin_lower: bool,
    /// GL_POINT_SIZE_MIN.
    pub size_min: f32,
    /// GL_POINT_SIZE_MAX.
    pub size_max: f32,
    /// GL_POINT_FADE_THRESHOLD_SIZE (only affects multisampled points; ffvk is
    /// single-sampled, so it is state only).
    pub fade_threshold: f32,
    /// GL_POINT_DISTANCE_ATTENUATION (a, b, c).
    pub attenuation: [f32; 3],
    /// GL_COORD_REPLACE per texture unit.
    pub coord_replace: [bool; UNITS],
}

impl Default for PointState {
    fn default() -> Self {
        Self {
            smooth: false,
            sprite: false,
            origin_lower: false,
            size_min: 0.0,
            size_max: SIZE_MAX,
            fade_threshold: 1.0,
            attenuation: [1.0, 0.0, 0.0],
            coord_replace: [false; UNITS],
        }
    }
}

impl PointState {
    /// Restores the POINT_BIT group (the size is restored by the caller).
    pub fn pop_point(&mut self, s: &PointState) {
        *self = *s;
    }

    /// Restores the enables of ENABLE_BIT.
    pub fn pop_enable(&mut self, s: &PointState) {
        self.smooth = s.smooth;
        self.sprite = s.sprite;
    }

    /// Distance attenuation is not GL's initial (1, 0, 0).
    pub fn attenuated(&self) -> bool {
        self.attenuation != [1.0, 0.0, 0.0]
    }
}

/// Which glPointParameter form was called (for list replay and the integer rules).
#[derive(Clone, Debug, PartialEq)]
pub enum PointParam {
    /// glPointParameterf[v].
    Float(GLenum, Vec<f32>),
    /// glPointParameteri[v].
    Int(GLenum, Vec<i32>),
}

/// glPointParameter{f,fv,i,iv}.
pub(crate) fn point_parameter<B: Backend>(ctx: &mut GlContext<B>, op: PointParam) {
    if ctx.record(|| crate::lists::ListOp::PointParameter(op.clone())) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    let (pname, v): (GLenum, Vec<f32>) = match &op {
        PointParam::Float(p, v) => (*p, v.clone()),
        PointParam::Int(p, v) => (*p, v.iter().map(|&i| i as f32).collect()),
    };
    let Some(&first) = v.first() else { return ctx.set_error(gl::INVALID_VALUE) };
    let p = &mut ctx.raster.points;
    let before = *p;
    match pname {
        POINT_SIZE_MIN | POINT_SIZE_MAX | POINT_FADE_THRESHOLD_SIZE => {
            if first < 0.0 {
                return ctx.set_error_why(gl::INVALID_VALUE, format_args!("value {first} is negative"));
            }
            match pname {
                POINT_SIZE_MIN => p.size_min = first,
                POINT_SIZE_MAX => p.size_max = first,
                _ => p.fade_threshold = first,
            }
        }
        // The scalar forms set (param, 0, 0), as Mesa's glPointParameterf does.
        POINT_DISTANCE_ATTENUATION => p.attenuation = std::array::from_fn(|i| v.get(i).copied().unwrap_or(0.0)),
        POINT_SPRITE_COORD_ORIGIN => match first as GLenum {
            LOWER_LEFT => p.origin_lower = true,
            UPPER_LEFT => p.origin_lower = false,
            _ => {
                return ctx.set_error_why(
                    gl::INVALID_VALUE,
                    format_args!("origin {} is neither GL_LOWER_LEFT nor GL_UPPER_LEFT", first),
                )
            }
        },
        _ => {
            return ctx.set_error_why(
                gl::INVALID_ENUM,
                format_args!("pname {} is not a point parameter", crate::debug::enum_label(pname)),
            )
        }
    }
    if ctx.raster.points != before {
        ctx.dirty();
    }
}

/// glTexEnv with target GL_POINT_SPRITE (only GL_COORD_REPLACE, GL_TRUE or GL_FALSE).
pub(crate) fn tex_env<B: Backend>(ctx: &mut GlContext<B>, pname: GLenum, value: f32) {
    if pname != COORD_REPLACE {
        return ctx.set_error_why(
            gl::INVALID_ENUM,
            format_args!("pname {} with target GL_POINT_SPRITE", crate::debug::enum_label(pname)),
        );
    }
    // Coordinate replacement is per coordinate set (Mesa checks the unit first).
    let Some(unit) = crate::imageunits::fixed_unit(ctx, "glTexEnv(GL_COORD_REPLACE)") else { return };
    let on = match value {
        v if v == gl::TRUE as f32 => true,
        v if v == gl::FALSE as f32 => false,
        v => return ctx.set_error_why(gl::INVALID_VALUE, format_args!("GL_COORD_REPLACE {v} is not a boolean")),
    };
    if ctx.raster.points.coord_replace[unit] != on {
        ctx.raster.points.coord_replace[unit] = on;
        ctx.dirty();
    }
}

/// glGet of point state.
pub(crate) fn get(p: &PointState, pname: GLenum) -> Option<Vec<f32>> {
    Some(match pname {
        POINT_SIZE_MIN => vec![p.size_min],
        POINT_SIZE_MAX => vec![p.size_max],
        POINT_FADE_THRESHOLD_SIZE => vec![p.fade_threshold],
        POINT_DISTANCE_ATTENUATION => p.attenuation.to_vec(),
        POINT_SPRITE_COORD_ORIGIN => vec![if p.origin_lower { LOWER_LEFT } else { UPPER_LEFT } as f32],
        _ => return None,
    })
}

/// The uniforms of a draw's points: attenuation (a, b, c, 0) and the size clamp
/// (min, max, 0, 0), both within the implementation's range [1, 255].
pub(crate) fn uniforms(p: &PointState) -> ([f32; 4], [f32; 4]) {
    let [a, b, c] = p.attenuation;
    let fin = |v: f32, d: f32| if v.is_finite() { v } else { d };
    let lo = fin(p.size_min, 0.0).clamp(1.0, SIZE_MAX);
    let hi = fin(p.size_max, SIZE_MAX).clamp(1.0, SIZE_MAX);
    ([a, b, c, 0.0], [lo, hi, 0.0, 0.0])
}
