//! Selection (GL 2.1 §5.2): glRenderMode, glSelectBuffer, the name stack and hit records,
//! plus the state glFeedbackBuffer sets (the tokens themselves are in `feedback.rs`).
//!
//! The buffers are the context's: a Rust program reads them with
//! [`crate::Gl::selection_buffer_data`] / [`crate::Gl::feedback_buffer_data`] after
//! glRenderMode; the C ABI copies them into the program's memory at that point.

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::GLenum;

/// GL_MAX_NAME_STACK_DEPTH (Mesa's, so llvmpipe's).
pub const MAX_NAME_STACK_DEPTH: usize = 64;

/// glRenderMode's modes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum RenderMode {
    /// GL_RENDER (GL's initial mode): primitives are rasterised.
    #[default]
    Render,
    /// GL_SELECT: primitives produce hit records, nothing is drawn.
    Select,
    /// GL_FEEDBACK: primitives produce feedback tokens, nothing is drawn.
    Feedback,
}

impl RenderMode {
    /// The mode for a GL token; None for any other value (INVALID_ENUM).
    pub fn from_gl(mode: GLenum) -> Option<Self> {
        match mode {
            gl::RENDER => Some(Self::Render),
            gl::SELECT => Some(Self::Select),
            gl::FEEDBACK => Some(Self::Feedback),
            _ => None,
        }
    }

    /// The GL token.
    pub fn gl(self) -> GLenum {
        match self {
            Self::Render => gl::RENDER,
            Self::Select => gl::SELECT,
            Self::Feedback => gl::FEEDBACK,
        }
    }
}

/// glFeedbackBuffer's types: which vertex values each token carries.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum FeedbackType {
    /// GL_2D: x, y.
    #[default]
    D2,
    /// GL_3D: x, y, z.
    D3,
    /// GL_3D_COLOR: x, y, z, RGBA.
    D3Color,
    /// GL_3D_COLOR_TEXTURE: x, y, z, RGBA, strq.
    D3ColorTexture,
    /// GL_4D_COLOR_TEXTURE: x, y, z, w, RGBA, strq.
    D4ColorTexture,
}

impl FeedbackType {
    /// The type for a GL token; None for any other value (INVALID_ENUM).
    pub fn from_gl(ty: GLenum) -> Option<Self> {
        match ty {
            gl::_2D => Some(Self::D2),
            gl::_3D => Some(Self::D3),
            gl::_3D_COLOR => Some(Self::D3Color),
            gl::_3D_COLOR_TEXTURE => Some(Self::D3ColorTexture),
            gl::_4D_COLOR_TEXTURE => Some(Self::D4ColorTexture),
            _ => None,
        }
    }

    /// The GL token.
    pub fn gl(self) -> GLenum {
        match self {
            Self::D2 => gl::_2D,
            Self::D3 => gl::_3D,
            Self::D3Color => gl::_3D_COLOR,
            Self::D3ColorTexture => gl::_3D_COLOR_TEXTURE,
            Self::D4ColorTexture => gl::_4D_COLOR_TEXTURE,
        }
    }

    /// (z, w, colour, texture coordinates) carried per vertex.
    pub(crate) fn parts(self) -> (bool, bool, bool, bool) {
        match self {
            Self::D2 => (false, false, false, false),
            Self::D3 => (true, false, false, false),
            Self::D3Color => (true, false, true, false),
            Self::D3ColorTexture => (true, false, true, true),
            Self::D4ColorTexture => (true, true, true, true),
        }
    }
}

/// A bounded output buffer: values past `size` are counted, not stored (overflow).
#[derive(Clone, Debug, Default)]
pub(crate) struct Output<T> {
    pub size: usize,
    pub values: Vec<T>,
    pub count: usize,
}

impl<T> Output<T> {
    fn reset(&mut self, size: usize) {
        self.size = size;
        self.values.clear();
        self.count = 0;
    }

    pub(crate) fn push(&mut self, v: T) {
        if self.count < self.size {
            self.values.push(v);
        }
        self.count += 1;
    }

    fn overflowed(&self) -> bool {
        self.count > self.size
    }
}

/// Selection and feedback state of a context.
#[derive(Clone, Debug, Default)]
pub struct SelectState {
    pub(crate) mode: RenderMode,
    pub(crate) select: Output<u32>,
    /// A glSelectBuffer call was accepted (GL_SELECT needs one).
    select_given: bool,
    pub(crate) names: Vec<u32>,
    hits: usize,
    hit: Option<(f32, f32)>,
    pub(crate) feedback: Output<f32>,
    feedback_given: bool,
    pub(crate) feedback_type: FeedbackType,
    /// SELECT / FEEDBACK periods ended so far (a C ABI copies the buffer when it grows).
    periods: u64,
    /// What the last SELECT / FEEDBACK period left in the buffers.
    select_result: Vec<u32>,
    feedback_result: Vec<f32>,
    /// The raster position's clip w, colour and texture coordinates (feedback tokens of
    /// the pixel calls carry them).
    pub(crate) raster: crate::feedback::FeedVertex,
}

impl SelectState {
    /// Whether primitives go to selection or feedback instead of the renderer.
    pub(crate) fn diverts(&self) -> bool {
        self.mode != RenderMode::Render
    }

    /// A primitive vertex at window depth `z` (in [0, 1]) hit in SELECT mode.
    pub(crate) fn note_hit(&mut self, z: f32) {
        let (lo, hi) = self.hit.unwrap_or((1.0, 0.0));
        self.hit = Some((lo.min(z), hi.max(z)));
    }

    /// Writes the pending hit record (if any): name count, min and max depth scaled to
    /// 2^32 − 1 (as Mesa's float product and truncation), the name stack.
    fn write_hit(&mut self) {
        let Some((lo, hi)) = self.hit.take() else { return };
        let scale = u32::MAX as f32;
        self.select.push(self.names.len() as u32);
        self.select.push((scale * lo) as u32);
        self.select.push((scale * hi) as u32);
        for i in 0..self.names.len() {
            let n = self.names[i];
            self.select.push(n);
        }
        self.hits += 1;
    }
}

/// Name-stack calls as display lists compile them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum NameOp {
    Init,
    Load(u32),
    Push(u32),
    Pop,
    PassThrough(f32),
}

/// Executes a compiled name-stack call.
pub(crate) fn replay<B: Backend>(ctx: &mut GlContext<B>, op: NameOp) {
    match op {
        NameOp::Init => init_names(ctx),
        NameOp::Load(n) => load_name(ctx, n),
        NameOp::Push(n) => push_name(ctx, n),
        NameOp::Pop => pop_name(ctx),
        NameOp::PassThrough(t) => pass_through(ctx, t),
    }
}

/// Records `op` into the list being compiled (true: GL_COMPILE, nothing else to do), and
/// checks glBegin/glEnd (true: refused).
fn listed_or_in_begin<B: Backend>(ctx: &mut GlContext<B>, op: NameOp) -> bool {
    ctx.record(|| crate::lists::ListOp::Select(op)) || ctx.in_begin()
}

/// glRenderMode.
pub(crate) fn render_mode<B: Backend>(ctx: &mut GlContext<B>, mode: GLenum) -> i32 {
    if ctx.in_begin() {
        return 0;
    }
    let Some(new) = RenderMode::from_gl(mode) else {
        ctx.set_error_why(
            gl::INVALID_ENUM,
            format_args!("mode {} is not a render mode", crate::debug::enum_label(mode)),
        );
        return 0;
    };
    let s = &mut ctx.select;
    if s.mode != RenderMode::Render {
        s.periods += 1;
    }
    let result = match s.mode {
        RenderMode::Render => 0,
        RenderMode::Select => {
            s.write_hit();
            let r = if s.select.overflowed() { -1 } else { s.hits as i32 };
            s.select_result = std::mem::take(&mut s.select.values);
            s.select.count = 0;
            s.hits = 0;
            s.names.clear();
            r
        }
        RenderMode::Feedback => {
            let r = if s.feedback.overflowed() { -1 } else { s.feedback.count as i32 };
            s.feedback_result = std::mem::take(&mut s.feedback.values);
            s.feedback.count = 0;
            r
        }
    };
    // Mesa enters the mode even when the buffer is missing (and reports it).
    let missing = match new {
        RenderMode::Render => false,
        RenderMode::Select => !s.select_given || s.select.size == 0,
        RenderMode::Feedback => !s.feedback_given || s.feedback.size == 0,
    };
    s.mode = new;
    if missing {
        ctx.set_error_why(gl::INVALID_OPERATION, format_args!("glRenderMode: no buffer was given for this mode"));
    }
    result
}

impl<B: Backend> GlContext<B> {
    /// The render mode and how many SELECT / FEEDBACK periods have ended: after a
    /// glRenderMode that ended one, the C ABI copies [`crate::Gl::selection_buffer_data`]
    /// or [`crate::Gl::feedback_buffer_data`] into the program's memory.
    pub fn render_mode_state(&self) -> (RenderMode, u64) {
        (self.select.mode, self.select.periods)
    }
}

/// glSelectBuffer.
pub(crate) fn select_buffer<B: Backend>(ctx: &mut GlContext<B>, size: i32) {
    if ctx.in_begin() {
        return;
    }
    if size < 0 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    if ctx.select.mode == RenderMode::Select {
        return ctx.set_error_why(gl::INVALID_OPERATION, format_args!("glSelectBuffer in GL_SELECT mode"));
    }
    let s = &mut ctx.select;
    s.select.reset(size as usize);
    s.select_given = true;
    s.hit = None;
    s.hits = 0;
}

/// glFeedbackBuffer.
pub(crate) fn feedback_buffer<B: Backend>(ctx: &mut GlContext<B>, size: i32, ty: GLenum) {
    if ctx.in_begin() {
        return;
    }
    if ctx.select.mode == RenderMode::Feedback {
        return ctx.set_error_why(gl::INVALID_OPERATION, format_args!("glFeedbackBuffer in GL_FEEDBACK mode"));
    }
    if size < 0 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    let Some(t) = FeedbackType::from_gl(ty) else {
        return ctx.set_error_why(
            gl::INVALID_ENUM,
            format_args!("type {} is not a feedback type", crate::debug::enum_label(ty)),
        );
    };
    let s = &mut ctx.select;
    s.feedback.reset(size as usize);
    s.feedback_given = true;
    s.feedback_type = t;
}

/// glInitNames.
pub(crate) fn init_names<B: Backend>(ctx: &mut GlContext<B>) {
    if listed_or_in_begin(ctx, NameOp::Init) || ctx.select.mode != RenderMode::Select {
        return;
    }
    let s = &mut ctx.select;
    s.write_hit();
    s.names.clear();
}

/// glLoadName.
pub(crate) fn load_name<B: Backend>(ctx: &mut GlContext<B>, name: u32) {
    if listed_or_in_begin(ctx, NameOp::Load(name)) || ctx.select.mode != RenderMode::Select {
        return;
    }
    if ctx.select.names.is_empty() {
        return ctx.set_error_why(gl::INVALID_OPERATION, format_args!("glLoadName with an empty name stack"));
    }
    let s = &mut ctx.select;
    s.write_hit();
    if let Some(top) = s.names.last_mut() {
        *top = name;
    }
}

/// glPushName.
pub(crate) fn push_name<B: Backend>(ctx: &mut GlContext<B>, name: u32) {
    if listed_or_in_begin(ctx, NameOp::Push(name)) || ctx.select.mode != RenderMode::Select {
        return;
    }
    ctx.select.write_hit();
    if ctx.select.names.len() >= MAX_NAME_STACK_DEPTH {
        return ctx.set_error(gl::STACK_OVERFLOW);
    }
    ctx.select.names.push(name);
}

/// glPopName.
pub(crate) fn pop_name<B: Backend>(ctx: &mut GlContext<B>) {
    if listed_or_in_begin(ctx, NameOp::Pop) || ctx.select.mode != RenderMode::Select {
        return;
    }
    ctx.select.write_hit();
    if ctx.select.names.pop().is_none() {
        ctx.set_error(gl::STACK_UNDERFLOW);
    }
}

/// glPassThrough: a PASS_THROUGH_TOKEN and the value, in FEEDBACK mode only.
pub(crate) fn pass_through<B: Backend>(ctx: &mut GlContext<B>, token: f32) {
    if listed_or_in_begin(ctx, NameOp::PassThrough(token)) || ctx.select.mode != RenderMode::Feedback {
        return;
    }
    ctx.select.feedback.push(gl::PASS_THROUGH_TOKEN as f32);
    ctx.select.feedback.push(token);
}

/// The values the last SELECT period wrote.
pub(crate) fn selection_data<B: Backend>(ctx: &GlContext<B>) -> Vec<u32> {
    ctx.select.select_result.clone()
}

/// The values the last FEEDBACK period wrote.
pub(crate) fn feedback_data<B: Backend>(ctx: &GlContext<B>) -> Vec<f32> {
    ctx.select.feedback_result.clone()
}

/// glGet of the selection and feedback state; None for other pnames.
pub(crate) fn get(s: &SelectState, pname: GLenum) -> Option<Vec<f32>> {
    let v = match pname {
        gl::RENDER_MODE => s.mode.gl() as f32,
        gl::SELECTION_BUFFER_SIZE => s.select.size as f32,
        gl::FEEDBACK_BUFFER_SIZE => s.feedback.size as f32,
        gl::FEEDBACK_BUFFER_TYPE => s.feedback_type.gl() as f32,
        gl::NAME_STACK_DEPTH => s.names.len() as f32,
        gl::MAX_NAME_STACK_DEPTH => MAX_NAME_STACK_DEPTH as f32,
        _ => return None,
    };
    Some(vec![v])
}
