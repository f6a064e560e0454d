//! glDrawBuffers (GL 2.0 §4.2.1) and glSampleCoverage (GL 1.3 §4.1.3 with §3.2.1).
//!
//! ffvk draws one colour image, so GL_MAX_DRAW_BUFFERS is 1: glDrawBuffers(1, &b) selects
//! the buffer as glDrawBuffer(b) does, with glDrawBuffers' own rules (Mesa's): FRONT, LEFT,
//! RIGHT and FRONT_AND_BACK name several buffers and are INVALID_ENUM, BACK is taken on the
//! default framebuffer only, a buffer the framebuffer lacks is INVALID_OPERATION, and n
//! outside [0, MAX_DRAW_BUFFERS] is INVALID_VALUE.
//!
//! Sample coverage is state only: ffvk's framebuffers have no multisample buffers
//! (SAMPLE_BUFFERS 0), and without them GL applies no coverage (§3.2.1).

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::drawbuf::BACK_RIGHT;
use crate::statemore::MoreOp;
use crate::GLenum;

/// GL_MAX_DRAW_BUFFERS.
pub const MAX_DRAW_BUFFERS: GLenum = 0x8824;
/// GL_DRAW_BUFFER0 (DRAW_BUFFERi = DRAW_BUFFER0 + i).
pub const DRAW_BUFFER0: GLenum = 0x8825;
/// The number of colour outputs ffvk draws.
pub const DRAW_BUFFERS: usize = 1;

/// glSampleCoverage state (MULTISAMPLE_BIT).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SampleCoverage {
    /// GL_SAMPLE_COVERAGE_VALUE, clamped to [0, 1].
    pub value: f32,
    /// GL_SAMPLE_COVERAGE_INVERT.
    pub invert: bool,
}

impl Default for SampleCoverage {
    fn default() -> Self {
        Self { value: 1.0, invert: false }
    }
}

/// glSampleCoverage.
pub(crate) fn sample_coverage<B: Backend>(ctx: &mut GlContext<B>, value: f32, invert: bool) {
    if ctx.record(|| MoreOp::SampleCoverage(value, invert).into()) || ctx.in_begin() {
        return;
    }
    ctx.raster.coverage = SampleCoverage { value: crate::raster::clamp01(value), invert };
}

/// The error glDrawBuffers records for `buf` as one of `n` outputs, if any.
fn check(fbo: bool, n: usize, buf: GLenum) -> Option<GLenum> {
    let attachment = (gl::COLOR_ATTACHMENT0..gl::COLOR_ATTACHMENT0 + 32).contains(&buf);
    let aux = (gl::AUX0..gl::AUX0 + 4).contains(&buf);
    Some(match buf {
        gl::NONE => return None,
        gl::FRONT | gl::LEFT | gl::RIGHT | gl::FRONT_AND_BACK => gl::INVALID_ENUM,
        gl::BACK if fbo => gl::INVALID_ENUM,
        gl::BACK if n != 1 => gl::INVALID_OPERATION,
        gl::BACK | gl::FRONT_LEFT | gl::BACK_LEFT if !fbo => return None,
        gl::BACK_LEFT | gl::FRONT_LEFT | gl::FRONT_RIGHT | BACK_RIGHT => gl::INVALID_OPERATION,
        _ if attachment && fbo && buf < gl::COLOR_ATTACHMENT0 + 8 => return None,
        _ if attachment || aux => gl::INVALID_OPERATION,
        _ => gl::INVALID_ENUM,
    })
}

/// glDrawBuffers: the first `n` of `bufs` (n = 0 selects NONE).
pub(crate) fn draw_buffers<B: Backend>(ctx: &mut GlContext<B>, n: i32, bufs: &[GLenum]) {
    let given = &bufs[..bufs.len().min(n.max(0) as usize)];
    if ctx.record(|| MoreOp::DrawBuffers(n, given.to_vec()).into()) || ctx.in_begin() {
        return;
    }
    if n < 0 || n as usize > DRAW_BUFFERS {
        return ctx.set_error_why(
            gl::INVALID_VALUE,
            format_args!("n = {n}: MAX_DRAW_BUFFERS is {DRAW_BUFFERS} (ffvk draws one colour image)"),
        );
    }
    let fbo = ctx.fbo.bound != 0;
    for &b in given {
        if let Some(e) = check(fbo, given.len(), b) {
            return ctx.set_error_why(e, format_args!("buffer {}", crate::debug::enum_label(b)));
        }
    }
    let buf = given.first().copied().unwrap_or(gl::NONE);
    let b = &mut ctx.raster.buffers;
    let slot = if fbo { &mut b.fbo_draw } else { &mut b.draw };
    if *slot != buf {
        *slot = buf;
        ctx.dirty();
    }
    ctx.store_fbo_buffers();
}

/// The glGet values of this module (None: not one of them).
pub(crate) fn get<B: Backend>(ctx: &GlContext<B>, pname: GLenum) -> Option<Vec<f32>> {
    let c = &ctx.raster.coverage;
    match pname {
        MAX_DRAW_BUFFERS => Some(vec![DRAW_BUFFERS as f32]),
        DRAW_BUFFER0 => Some(vec![ctx.draw_buffer_value() as f32]),
        gl::SAMPLE_COVERAGE_VALUE => Some(vec![c.value]),
        gl::SAMPLE_COVERAGE_INVERT => Some(vec![c.invert as u32 as f32]),
        gl::SAMPLE_BUFFERS | gl::SAMPLES => Some(vec![0.0]),
        _ => None,
    }
}
