//! Lines: glLineWidth, glLineStipple, GL_LINE_STIPPLE and GL_LINE_SMOOTH — the calls,
//! their state, glGet / glIsEnabled, the LINE_BIT / ENABLE_BIT groups and list ops.
//!
//! Wide aliased lines are drawn by the device's Bresenham line mode with a dynamic width:
//! on lavapipe that is llvmpipe's own line rasteriser, so pixels match GL's x/y-major
//! "pixel column" lines. Stippled lines use the same mode's stipple (the pattern restarts
//! at every GL_LINES segment and runs on along strips and loops, which are therefore drawn
//! as Vulkan line strips while stippling is on).

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::GLenum;

/// Largest line width (llvmpipe's and lavapipe's `lineWidthRange` [1, 255]).
pub const LINE_WIDTH_MAX: f32 = 255.0;
/// GL_LINE_WIDTH_GRANULARITY (llvmpipe's).
pub const LINE_WIDTH_GRANULARITY: f32 = 0.1;

/// Line state beyond the width (kept in `Raster`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineState {
    /// GL_LINE_STIPPLE.
    pub stipple: bool,
    /// glLineStipple factor, clamped to [1, 256] (GL_LINE_STIPPLE_REPEAT).
    pub factor: i32,
    /// glLineStipple pattern (GL_LINE_STIPPLE_PATTERN).
    pub pattern: u16,
    /// GL_LINE_SMOOTH.
    pub smooth: bool,
}

impl Default for LineState {
    fn default() -> Self {
        Self { stipple: false, factor: 1, pattern: 0xFFFF, smooth: false }
    }
}

impl LineState {
    /// Restores the LINE_BIT group (GL 2.1 table 6.11: width is restored by the caller).
    pub fn pop_line(&mut self, s: &LineState) {
        *self = *s;
    }

    /// Restores the enables of ENABLE_BIT.
    pub fn pop_enable(&mut self, s: &LineState) {
        self.stipple = s.stipple;
        self.smooth = s.smooth;
    }

    /// The stipple a draw applies (factor, pattern), when GL_LINE_STIPPLE is on.
    pub fn draw_stipple(&self) -> Option<(u32, u16)> {
        self.stipple.then_some((self.factor as u32, self.pattern))
    }
}

/// glLineWidth.
pub(crate) fn line_width<B: Backend>(ctx: &mut GlContext<B>, width: f32) {
    if ctx.record(|| crate::lists::ListOp::LineWidth(width)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    if width <= 0.0 {
        return ctx.set_error_why(gl::INVALID_VALUE, format_args!("width {width} is not positive"));
    }
    if ctx.raster.line_width != width {
        ctx.raster.line_width = width;
        ctx.dirty();
    }
}

/// glLineStipple.
pub(crate) fn line_stipple<B: Backend>(ctx: &mut GlContext<B>, factor: i32, pattern: u16) {
    if ctx.record(|| crate::lists::ListOp::LineStipple(factor, pattern)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    let l = &mut ctx.raster.lines;
    let factor = factor.clamp(1, 256);
    if (l.factor, l.pattern) != (factor, pattern) {
        (l.factor, l.pattern) = (factor, pattern);
        ctx.dirty();
    }
}

/// The width a draw rasterises with: GL clamps to the implementation's range (llvmpipe
/// does not round aliased widths; neither does lavapipe).
pub(crate) fn draw_width(width: f32) -> f32 {
    if width.is_nan() {
        1.0
    } else {
        width.clamp(1.0, LINE_WIDTH_MAX)
    }
}

/// glGet of line state and limits.
pub(crate) fn get(l: &LineState, width: f32, pname: GLenum) -> Option<Vec<f32>> {
    Some(match pname {
        gl::LINE_WIDTH => vec![width],
        gl::LINE_STIPPLE_PATTERN => vec![l.pattern as f32],
        gl::LINE_STIPPLE_REPEAT => vec![l.factor as f32],
        gl::ALIASED_LINE_WIDTH_RANGE | gl::SMOOTH_LINE_WIDTH_RANGE => vec![1.0, LINE_WIDTH_MAX],
        gl::SMOOTH_LINE_WIDTH_GRANULARITY => vec![LINE_WIDTH_GRANULARITY],
        _ => return None,
    })
}
