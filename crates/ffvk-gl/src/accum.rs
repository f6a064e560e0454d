//! The accumulation buffer (GL 2.1 §4.2.4): glClearAccum, glAccum, its part of glClear,
//! its queries (ACCUM_*_BITS, ACCUM_CLEAR_VALUE) and ACCUM_BUFFER_BIT of glPushAttrib.
//!
//! The default framebuffer has an accumulation buffer of 16 signed bits per channel, as
//! Mesa's visuals with one (llvmpipe keeps it as RGBA_SNORM16 and does the arithmetic of
//! `main/accum.c` on it); framebuffer objects have none. The operations are sent to the
//! renderer as [`AccumCmd`]s in Mesa's 16-bit units and done there on the GPU, restricted
//! to the scissor box as Mesa restricts them to the framebuffer's scissored bounds.

use crate::cmd::Cmd;
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::enums::AccumOp;
use crate::GLenum;

/// Bits per channel of the default framebuffer's accumulation buffer (Mesa's visuals:
/// 16 for red, green, blue and, with an alpha channel as ffvk's, alpha).
pub const ACCUM_BITS: u32 = 16;

/// The largest value of a channel: accumulation values are kept as multiples of 1/32767.
pub const ACCUM_ONE: f32 = 32767.0;

/// glClearAccum's value (ACCUM_BUFFER_BIT).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AccumState {
    /// The clear value, clamped to [-1, 1].
    pub clear: [f32; 4],
}

/// One operation on the accumulation buffer, values in Mesa's signed 16-bit units
/// (1.0 = [`ACCUM_ONE`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AccumCmd {
    /// Sets every channel (glClear with ACCUM_BUFFER_BIT).
    Clear([f32; 4]),
    /// `acc = trunc(colour × scale)` (GL_LOAD) or `acc += trunc(colour × scale)`
    /// (GL_ACCUM), `scale` = value × 32767; the colour is the read buffer's.
    Read {
        /// value × 32767.
        scale: f32,
        /// GL_ACCUM (adds) rather than GL_LOAD.
        add: bool,
    },
    /// `acc += incr` (GL_ADD; `incr` = trunc(value × 32767)).
    Add(f32),
    /// `acc *= value` (GL_MULT).
    Mult(f32),
    /// `colour = acc × scale` under the colour mask (GL_RETURN; `scale` = value / 32767).
    Return(f32),
}

/// Whether the current framebuffer has an accumulation buffer: the default one, and not
/// while ffvk's cube/paraboloid capture renders into a texture in its place.
fn has_accum<B: Backend>(ctx: &GlContext<B>) -> bool {
    ctx.fbo.bound == 0 && ctx.capture.is_none()
}

/// glClearAccum.
pub(crate) fn clear_accum<B: Backend>(ctx: &mut GlContext<B>, r: f32, g: f32, b: f32, a: f32) {
    if ctx.record(|| crate::lists::ListOp::ClearAccum([r, g, b, a])) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    // NaN clamps to -1 in Mesa's CLAMP; f32::clamp keeps NaN, so map it first.
    ctx.raster.accum.clear = [r, g, b, a].map(|v| if v.is_nan() { -1.0 } else { v.clamp(-1.0, 1.0) });
}

/// Mesa's FLOAT_TO_SHORT, the clear value's conversion.
fn float_to_short(x: f32) -> f32 {
    (((65535.0 * x) as i32 - 1) / 2) as f32
}

/// glAccum, with Mesa's checks in Mesa's order.
pub(crate) fn accum<B: Backend>(ctx: &mut GlContext<B>, op: GLenum, value: f32) {
    if ctx.record(|| crate::lists::ListOp::Accum(op, value)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    let Ok(op) = AccumOp::try_from(op) else {
        return ctx.set_error_why(
            gl::INVALID_ENUM,
            format_args!("op {} is not an accumulation operation", crate::debug::enum_label(op)),
        );
    };
    if ctx.capture.is_some() {
        return ctx.set_error_why(
            gl::INVALID_OPERATION,
            format_args!("inside a cube or paraboloid capture: its texture target has no accumulation buffer"),
        );
    }
    if !has_accum(ctx) {
        let fbo = ctx.fbo.bound;
        return ctx.set_error_why(
            gl::INVALID_OPERATION,
            format_args!("framebuffer {fbo} has no accumulation buffer (only the default framebuffer has one)"),
        );
    }
    if !ctx.framebuffer_complete() {
        return;
    }
    // Mesa skips the operations that change nothing (so no wrap-around either).
    let cmd = match op {
        AccumOp::Add if value == 0.0 => return,
        AccumOp::Add => AccumCmd::Add(((value * ACCUM_ONE) as i16).into()),
        AccumOp::Mult if value == 1.0 => return,
        AccumOp::Mult => AccumCmd::Mult(value),
        // No read buffer (glReadBuffer(NONE)): nothing to read, no error (Mesa).
        AccumOp::Accum | AccumOp::Load if !ctx.reads_color() => return,
        AccumOp::Accum if value == 0.0 => return,
        AccumOp::Accum => AccumCmd::Read { scale: value * ACCUM_ONE, add: true },
        AccumOp::Load => AccumCmd::Read { scale: value * ACCUM_ONE, add: false },
        AccumOp::Return if !ctx.draws_color() || !ctx.raster.fixed.color_mask.iter().any(|&m| m) => return,
        AccumOp::Return => AccumCmd::Return(value / ACCUM_ONE),
    };
    push(ctx, cmd);
}

/// The accumulation part of glClear (not masked by the colour mask, scissored).
pub(crate) fn clear<B: Backend>(ctx: &mut GlContext<B>) {
    if has_accum(ctx) {
        let v = ctx.raster.accum.clear.map(float_to_short);
        push(ctx, AccumCmd::Clear(v));
    }
}

fn push<B: Backend>(ctx: &mut GlContext<B>, op: AccumCmd) {
    ctx.sync_target();
    let r = &ctx.raster;
    let cmd = Cmd::Accum { op, scissor: r.scissor_test.then_some(r.scissor), color_mask: r.fixed.color_mask };
    ctx.list.cmds.push(cmd);
}

/// glGet of the accumulation values; None for other names.
pub(crate) fn get<B: Backend>(ctx: &GlContext<B>, pname: GLenum) -> Option<Vec<f32>> {
    let bits = if has_accum(ctx) { ACCUM_BITS as f32 } else { 0.0 };
    match pname {
        gl::ACCUM_RED_BITS | gl::ACCUM_GREEN_BITS | gl::ACCUM_BLUE_BITS | gl::ACCUM_ALPHA_BITS => Some(vec![bits]),
        gl::ACCUM_CLEAR_VALUE => Some(ctx.raster.accum.clear.to_vec()),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::float_to_short;

    /// Mesa's FLOAT_TO_SHORT at the ends and the middle of the range.
    #[test]
    fn clear_values_convert_as_mesa() {
        assert_eq!(float_to_short(1.0), 32767.0);
        assert_eq!(float_to_short(-1.0), -32768.0);
        assert_eq!(float_to_short(0.0), 0.0);
        assert_eq!(float_to_short(0.5), 16383.0);
    }
}
