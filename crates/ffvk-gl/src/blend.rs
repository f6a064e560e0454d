//! Blend equations, the blend constant and separate blend factors (GL 1.4 / 2.0) and
//! polygon offset (GL 1.1): the calls, their state, glGet / glIsEnabled, PushAttrib
//! groups and display-list ops, in one family module.

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::enums::{BlendEquation, BlendFactor, PolygonMode};
use crate::GLenum;

/// GL_BLEND_DST_RGB (missing from the generated token list).
pub const BLEND_DST_RGB: GLenum = 0x80C8;
/// GL_BLEND_SRC_RGB.
pub const BLEND_SRC_RGB: GLenum = 0x80C9;
/// GL_BLEND_DST_ALPHA.
pub const BLEND_DST_ALPHA: GLenum = 0x80CA;
/// GL_BLEND_SRC_ALPHA.
pub const BLEND_SRC_ALPHA: GLenum = 0x80CB;
/// GL_BLEND_EQUATION_RGB (= GL_BLEND_EQUATION).
pub const BLEND_EQUATION_RGB: GLenum = gl::BLEND_EQUATION;
/// GL_BLEND_EQUATION_ALPHA.
pub const BLEND_EQUATION_ALPHA: GLenum = 0x883D;

/// Blend state of a draw as a pipeline bakes it (GL_BLEND on).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Blend {
    /// Source and destination factors of RGB.
    pub rgb: (BlendFactor, BlendFactor),
    /// Source and destination factors of alpha.
    pub alpha: (BlendFactor, BlendFactor),
    /// Equations of RGB and alpha.
    pub eq: [BlendEquation; 2],
    /// The blend constant's bits (`f32::to_bits`), zero when no factor reads it, so that
    /// glBlendColor alone does not make new pipelines.
    pub constant: [u32; 4],
}

/// The blend and offset state beyond glBlendFunc's RGB factors (kept in `Raster`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BlendExt {
    /// Alpha factors of glBlendFuncSeparate (glBlendFunc sets them too).
    pub alpha: (BlendFactor, BlendFactor),
    /// glBlendEquationSeparate: RGB, alpha.
    pub eq: [BlendEquation; 2],
    /// glBlendColor (clamped to [0, 1], as GL 2.1 does for fixed-point buffers).
    pub color: [f32; 4],
    /// glPolygonOffset factor.
    pub offset_factor: f32,
    /// glPolygonOffset units.
    pub offset_units: f32,
    /// GL_POLYGON_OFFSET_POINT, _LINE, _FILL (indexed like `PolygonMode` point, line, fill).
    pub offset_enabled: [bool; 3],
}

impl Default for BlendExt {
    fn default() -> Self {
        Self {
            alpha: (BlendFactor::One, BlendFactor::Zero),
            eq: [BlendEquation::Add; 2],
            color: [0.0; 4],
            offset_factor: 0.0,
            offset_units: 0.0,
            offset_enabled: [false; 3],
        }
    }
}

impl BlendExt {
    /// The pipeline blend state for RGB factors `rgb`.
    pub fn pipeline(&self, rgb: (BlendFactor, BlendFactor)) -> Blend {
        let f = [rgb.0, rgb.1, self.alpha.0, self.alpha.1];
        let constant = if f.iter().any(|f| f.uses_constant()) { self.color.map(f32::to_bits) } else { [0; 4] };
        Blend { rgb, alpha: self.alpha, eq: self.eq, constant }
    }

    /// Vulkan-style depth bias (constant = units, slope = factor) for polygons drawn in
    /// `mode`, when that mode's offset is enabled; bits of the two floats.
    pub fn depth_bias(&self, mode: PolygonMode) -> Option<[u32; 2]> {
        let i = match mode {
            PolygonMode::Point => 0,
            PolygonMode::Line => 1,
            PolygonMode::Fill => 2,
        };
        let zero = self.offset_factor == 0.0 && self.offset_units == 0.0;
        // GL leaves non-finite offsets undefined; Vulkan must never see NaN or infinity.
        let finite = |v: f32| if v.is_finite() { v } else { 0.0 };
        (self.offset_enabled[i] && !zero)
            .then_some([finite(self.offset_units).to_bits(), finite(self.offset_factor).to_bits()])
    }

    /// The GL_COLOR_BUFFER_BIT part of a glPopAttrib.
    pub(crate) fn pop_color(&mut self, s: &Self) {
        (self.alpha, self.eq, self.color) = (s.alpha, s.eq, s.color);
    }

    /// The GL_POLYGON_BIT part of a glPopAttrib (offset values and enables).
    pub(crate) fn pop_polygon(&mut self, s: &Self) {
        (self.offset_factor, self.offset_units, self.offset_enabled) =
            (s.offset_factor, s.offset_units, s.offset_enabled);
    }
}

/// The display-list ops of this module.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum BlendOp {
    /// glBlendColor.
    Color([f32; 4]),
    /// glBlendEquationSeparate (glBlendEquation records both the same).
    Equation(GLenum, GLenum),
    /// glBlendFuncSeparate.
    FuncSeparate([GLenum; 4]),
    /// glPolygonOffset.
    PolygonOffset(f32, f32),
}

/// Replays one recorded op.
pub(crate) fn replay<B: Backend>(ctx: &mut GlContext<B>, op: &BlendOp) {
    match *op {
        BlendOp::Color([r, g, b, a]) => blend_color(ctx, r, g, b, a),
        BlendOp::Equation(rgb, a) => blend_equation_separate(ctx, rgb, a),
        BlendOp::FuncSeparate([a, b, c, d]) => blend_func_separate(ctx, a, b, c, d),
        BlendOp::PolygonOffset(f, u) => polygon_offset(ctx, f, u),
    }
}

fn begin<B: Backend>(ctx: &mut GlContext<B>, op: impl FnOnce() -> BlendOp) -> bool {
    ctx.record(|| crate::lists::ListOp::Blend(op())) || ctx.in_begin()
}

/// glBlendColor.
pub(crate) fn blend_color<B: Backend>(ctx: &mut GlContext<B>, r: f32, g: f32, b: f32, a: f32) {
    if begin(ctx, || BlendOp::Color([r, g, b, a])) {
        return;
    }
    let c = [r, g, b, a].map(crate::raster::clamp01);
    if ctx.raster.blend_ext.color != c {
        ctx.raster.blend_ext.color = c;
        ctx.dirty();
    }
}

/// glBlendEquationSeparate (and glBlendEquation with `rgb == alpha`).
pub(crate) fn blend_equation_separate<B: Backend>(ctx: &mut GlContext<B>, rgb: GLenum, alpha: GLenum) {
    if begin(ctx, || BlendOp::Equation(rgb, alpha)) {
        return;
    }
    let (Ok(c), Ok(a)) = (BlendEquation::try_from(rgb), BlendEquation::try_from(alpha)) else {
        return ctx.set_error(gl::INVALID_ENUM);
    };
    if ctx.raster.blend_ext.eq != [c, a] {
        ctx.raster.blend_ext.eq = [c, a];
        ctx.dirty();
    }
}

/// glBlendFuncSeparate.
pub(crate) fn blend_func_separate<B: Backend>(ctx: &mut GlContext<B>, sr: GLenum, dr: GLenum, sa: GLenum, da: GLenum) {
    if begin(ctx, || BlendOp::FuncSeparate([sr, dr, sa, da])) {
        return;
    }
    let f = |v| BlendFactor::try_from(v);
    let (Ok(sr), Ok(dr), Ok(sa), Ok(da)) = (f(sr), f(dr), f(sa), f(da)) else {
        return ctx.set_error(gl::INVALID_ENUM);
    };
    ctx.raster.blend_func = (sr, dr);
    ctx.raster.blend_ext.alpha = (sa, da);
    ctx.dirty();
}

/// glPolygonOffset.
pub(crate) fn polygon_offset<B: Backend>(ctx: &mut GlContext<B>, factor: f32, units: f32) {
    if begin(ctx, || BlendOp::PolygonOffset(factor, units)) {
        return;
    }
    let e = &mut ctx.raster.blend_ext;
    if (e.offset_factor, e.offset_units) != (factor, units) {
        (e.offset_factor, e.offset_units) = (factor, units);
        ctx.dirty();
    }
}

/// glGet of this module's state; None = not one of its pnames.
pub(crate) fn get(r: &crate::state::Raster, pname: GLenum) -> Option<Vec<f32>> {
    let e = &r.blend_ext;
    let one = |v: GLenum| Some(vec![v as f32]);
    match pname {
        BLEND_SRC_RGB => one(r.blend_func.0.gl()),
        BLEND_DST_RGB => one(r.blend_func.1.gl()),
        BLEND_SRC_ALPHA => one(e.alpha.0.gl()),
        BLEND_DST_ALPHA => one(e.alpha.1.gl()),
        BLEND_EQUATION_RGB => one(e.eq[0].gl()),
        BLEND_EQUATION_ALPHA => one(e.eq[1].gl()),
        gl::BLEND_COLOR => Some(e.color.to_vec()),
        gl::POLYGON_OFFSET_FACTOR => Some(vec![e.offset_factor]),
        gl::POLYGON_OFFSET_UNITS => Some(vec![e.offset_units]),
        _ => None,
    }
}
