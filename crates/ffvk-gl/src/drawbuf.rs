//! Colour-buffer selection and the logic op: glDrawBuffer, glReadBuffer (GL 2.1 §4.2.1,
//! §4.3.2, Mesa's rules) and glLogicOp with GL_COLOR_LOGIC_OP (§4.1.10), with their
//! glGet / glIsEnabled / PushAttrib (COLOR_BUFFER_BIT, PIXEL_MODE_BIT) / list handling.
//!
//! ffvk's default framebuffer is double-buffered, not stereo, with no aux buffers. Its front
//! buffer is a second colour image the backend makes when a program first selects it
//! (`ffvk-render` frontback.rs); the choice reaches the backend as `Cmd::DefaultBuffers`
//! beside the render target (`fbo.rs` `send_target`), so a program that never names the
//! front pays one compare a draw. GL 2.1 §4.2.1's aliases on such a framebuffer: FRONT,
//! FRONT_LEFT and (for reads) LEFT/FRONT_AND_BACK name the front; BACK and BACK_LEFT the
//! back; LEFT and FRONT_AND_BACK draw into both. A framebuffer object has
//! COLOR_ATTACHMENT0…7 (`fbo.rs`); its draw and read buffers select which one draws and
//! reads write and read.

use crate::cmd::DefaultBuffers;
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::enums::LogicOp;
use crate::GLenum;

/// GL_BACK_RIGHT (missing from the generated token list).
pub const BACK_RIGHT: GLenum = 0x403;
/// GL_MAX_COLOR_ATTACHMENTS (llvmpipe: 8).
pub const MAX_COLOR_ATTACHMENTS: GLenum = 0x8CDF;
/// The COLOR_ATTACHMENTi tokens GL accepts.
const COLOR_ATTACHMENTS: u32 = crate::fbo::MAX_COLOR as u32;

/// Colour-buffer and logic-op state (logic op in COLOR_BUFFER_BIT, read buffer in
/// PIXEL_MODE_BIT).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Buffers {
    /// GL_COLOR_LOGIC_OP.
    pub logic_enabled: bool,
    /// GL_INDEX_LOGIC_OP (accepted as Mesa does; no effect in RGBA mode).
    pub index_logic: bool,
    /// glLogicOp.
    pub logic_op: LogicOp,
    /// glDrawBuffer of the default framebuffer.
    pub draw: GLenum,
    /// glReadBuffer of the default framebuffer.
    pub read: GLenum,
    /// glDrawBuffer of the bound draw framebuffer object (a copy of its own value: `fbo.rs`
    /// `load_fbo_buffers`/`store_fbo_buffers`).
    pub fbo_draw: GLenum,
    /// glReadBuffer of the bound read framebuffer object (a copy, as `fbo_draw`).
    pub fbo_read: GLenum,
}

impl Default for Buffers {
    fn default() -> Self {
        Self {
            logic_enabled: false,
            index_logic: false,
            logic_op: LogicOp::Copy,
            draw: gl::BACK,
            read: gl::BACK,
            fbo_draw: gl::COLOR_ATTACHMENT0,
            fbo_read: gl::COLOR_ATTACHMENT0,
        }
    }
}

impl Buffers {
    /// The COLOR_BUFFER_BIT part of a glPopAttrib.
    pub(crate) fn pop_color(&mut self, s: &Self) {
        (self.logic_enabled, self.index_logic, self.logic_op, self.draw, self.fbo_draw) =
            (s.logic_enabled, s.index_logic, s.logic_op, s.draw, s.fbo_draw);
    }

    /// The PIXEL_MODE_BIT part of a glPopAttrib.
    pub(crate) fn pop_pixel(&mut self, s: &Self) {
        (self.read, self.fbo_read) = (s.read, s.fbo_read);
    }

    /// Whether a buffer choice names a colour buffer at all (not NONE).
    pub fn names_color(buf: GLenum) -> bool {
        buf != gl::NONE
    }
}

/// The display-list ops of this module.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum BufferOp {
    /// glLogicOp.
    LogicOp(GLenum),
    /// glDrawBuffer.
    DrawBuffer(GLenum),
    /// glReadBuffer.
    ReadBuffer(GLenum),
}

/// Replays one recorded op.
pub(crate) fn replay<B: Backend>(ctx: &mut GlContext<B>, op: &BufferOp) {
    match *op {
        BufferOp::LogicOp(o) => logic_op(ctx, o),
        BufferOp::DrawBuffer(b) => draw_buffer(ctx, b),
        BufferOp::ReadBuffer(b) => read_buffer(ctx, b),
    }
}

fn begin<B: Backend>(ctx: &mut GlContext<B>, op: impl FnOnce() -> BufferOp) -> bool {
    ctx.record(|| crate::lists::ListOp::Buffers(op())) || ctx.in_begin()
}

/// glLogicOp.
pub(crate) fn logic_op<B: Backend>(ctx: &mut GlContext<B>, op: GLenum) {
    if begin(ctx, || BufferOp::LogicOp(op)) {
        return;
    }
    let Ok(op) = LogicOp::try_from(op) else { return ctx.set_error(gl::INVALID_ENUM) };
    if ctx.raster.buffers.logic_op != op {
        ctx.raster.buffers.logic_op = op;
        ctx.dirty();
    }
}

/// Whether `buf` is any token glDrawBuffer/glReadBuffer knows (else INVALID_ENUM).
fn known(buf: GLenum) -> bool {
    matches!(
        buf,
        gl::NONE
            | gl::FRONT_LEFT
            | gl::FRONT_RIGHT
            | gl::BACK_LEFT
            | BACK_RIGHT
            | gl::FRONT
            | gl::BACK
            | gl::LEFT
            | gl::RIGHT
            | gl::FRONT_AND_BACK
    ) || (gl::AUX0..gl::AUX0 + 4).contains(&buf)
        // COLOR_ATTACHMENT0…31: Mesa knows them all (those beyond MAX_COLOR_ATTACHMENTS
        // are INVALID_OPERATION).
        || (gl::COLOR_ATTACHMENT0..gl::COLOR_ATTACHMENT0 + 32).contains(&buf)
}

/// Whether the default framebuffer (double-buffered, mono, no aux) has a buffer `buf` names.
fn default_has(buf: GLenum) -> bool {
    matches!(buf, gl::NONE | gl::FRONT_LEFT | gl::BACK_LEFT | gl::FRONT | gl::BACK | gl::LEFT | gl::FRONT_AND_BACK)
}

/// Whether a framebuffer object has a buffer `buf` names.
fn fbo_has(buf: GLenum) -> bool {
    buf == gl::NONE || (gl::COLOR_ATTACHMENT0..gl::COLOR_ATTACHMENT0 + COLOR_ATTACHMENTS).contains(&buf)
}

/// The default framebuffer's buffers `draw` and `read` select (GL 2.1 §4.2.1, Table 4.4;
/// Mesa reads the front-left buffer for LEFT and FRONT_AND_BACK).
pub(crate) fn default_buffers(draw: GLenum, read: GLenum) -> DefaultBuffers {
    let front = matches!(draw, gl::FRONT | gl::FRONT_LEFT | gl::LEFT | gl::FRONT_AND_BACK);
    let back = matches!(draw, gl::BACK | gl::BACK_LEFT | gl::LEFT | gl::FRONT_AND_BACK);
    let read_front = matches!(read, gl::FRONT | gl::FRONT_LEFT | gl::LEFT | gl::FRONT_AND_BACK);
    DefaultBuffers { front, back, read_front }
}

/// glDrawBuffer.
pub(crate) fn draw_buffer<B: Backend>(ctx: &mut GlContext<B>, buf: GLenum) {
    if begin(ctx, || BufferOp::DrawBuffer(buf)) {
        return;
    }
    if !known(buf) {
        return ctx.set_error(gl::INVALID_ENUM);
    }
    let fbo = ctx.fbo.bound != 0;
    // Mesa: a buffer the framebuffer lacks is INVALID_OPERATION (FRONT_AND_BACK included
    // on framebuffer objects).
    if !(if fbo { fbo_has(buf) } else { default_has(buf) }) {
        return ctx.set_error(gl::INVALID_OPERATION);
    }
    let b = &mut ctx.raster.buffers;
    let slot = if fbo { &mut b.fbo_draw } else { &mut b.draw };
    if *slot != buf {
        *slot = buf;
        ctx.dirty();
    }
    ctx.store_fbo_buffers();
}

/// glReadBuffer (Mesa: FRONT_AND_BACK reads the front-left buffer).
pub(crate) fn read_buffer<B: Backend>(ctx: &mut GlContext<B>, buf: GLenum) {
    if begin(ctx, || BufferOp::ReadBuffer(buf)) {
        return;
    }
    if !known(buf) {
        return ctx.set_error(gl::INVALID_ENUM);
    }
    // glReadBuffer names a buffer of the read framebuffer.
    let fbo = ctx.fbo.read_bound != 0;
    if !(if fbo { fbo_has(buf) } else { default_has(buf) }) {
        return ctx.set_error(gl::INVALID_OPERATION);
    }
    let b = &mut ctx.raster.buffers;
    if fbo {
        b.fbo_read = buf;
    } else {
        b.read = buf;
    }
    ctx.store_fbo_buffers();
}

impl<B: Backend> GlContext<B> {
    /// The default framebuffer's buffer choice (whatever is bound: the backend applies it
    /// only while the default framebuffer is the target).
    pub(crate) fn default_buffers(&self) -> DefaultBuffers {
        default_buffers(self.raster.buffers.draw, self.raster.buffers.read)
    }

    /// The current framebuffer's draw buffer.
    pub(crate) fn draw_buffer_value(&self) -> GLenum {
        let b = &self.raster.buffers;
        if self.fbo.bound != 0 {
            b.fbo_draw
        } else {
            b.draw
        }
    }

    /// The read framebuffer's read buffer.
    pub(crate) fn read_buffer_value(&self) -> GLenum {
        let b = &self.raster.buffers;
        if self.fbo.read_bound != 0 {
            b.fbo_read
        } else {
            b.read
        }
    }

    /// Whether draws write colour at all: the draw buffer names a colour buffer the draw
    /// framebuffer has (a framebuffer object's attachment with an image).
    pub(crate) fn draws_color(&self) -> bool {
        Buffers::names_color(self.draw_buffer_value()) && self.fbo_has_image(self.fbo.bound, false)
    }

    /// Whether reads have a colour source (glReadPixels / glCopyTex* of colour).
    pub(crate) fn reads_color(&self) -> bool {
        Buffers::names_color(self.read_buffer_value()) && self.fbo_has_image(self.fbo.read_bound, true)
    }

    /// Whether framebuffer `name`'s draw (or `read`) buffer has an image attached (true for
    /// the window and a capture, whose buffers always exist).
    fn fbo_has_image(&self, name: u32, read: bool) -> bool {
        if name == 0 || self.capture.is_some() {
            return true;
        }
        let Some(Some(f)) = self.fbo.fbos.get(&name) else { return true };
        let index = if read { f.read_index() } else { f.draw_index() };
        index.is_some_and(|i| f.has_color(i))
    }
}

/// glGet of this module's state (the draw/read buffers need the binding: see query.rs).
pub(crate) fn get(b: &Buffers, pname: GLenum) -> Option<Vec<f32>> {
    match pname {
        gl::LOGIC_OP_MODE => Some(vec![b.logic_op.gl() as f32]),
        MAX_COLOR_ATTACHMENTS => Some(vec![COLOR_ATTACHMENTS as f32]),
        _ => None,
    }
}
