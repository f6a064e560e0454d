//! The stencil test (GL 2.1 §4.1.5) with GL 2.0's separate front and back state and the
//! stencil part of glClear: the calls, their state, glGet / glIsEnabled, PushAttrib
//! (STENCIL_BUFFER_BIT, ENABLE_BIT) and display-list ops, in one family module.
//!
//! With EXT_stencil_two_side and ATI_separate_stencil, in Mesa's model: a third face
//! (EXT_stencil_two_side's back face) is what glStencilFunc/Op/Mask set while
//! glActiveStencilFaceEXT(GL_BACK) is active, and back faces use it while
//! GL_STENCIL_TEST_TWO_SIDE_EXT is on (otherwise GL 2.0's back face); the
//! non-separate glGet values read the active face. glStencilFuncSeparateATI sets both
//! GL 2.0 faces' functions at once.
//!
//! The functions and operations are pipeline state (`cmd::RasterState::stencil`); the
//! masks and the reference are Vulkan dynamic state (`DrawState::stencil_dynamic`), so a
//! program that steps its reference value does not create pipelines.

use crate::cmd::{StencilFace, StencilOpState};
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::enums::{CompareFunc, StencilOp};
use crate::GLenum;

/// GL_INCR_WRAP (GL 1.4).
pub const INCR_WRAP: GLenum = 0x8507;
/// GL_DECR_WRAP (GL 1.4).
pub const DECR_WRAP: GLenum = 0x8508;
/// GL_STENCIL_BACK_FUNC (GL 2.0).
pub const STENCIL_BACK_FUNC: GLenum = 0x8800;
/// GL_STENCIL_BACK_FAIL.
pub const STENCIL_BACK_FAIL: GLenum = 0x8801;
/// GL_STENCIL_BACK_PASS_DEPTH_FAIL.
pub const STENCIL_BACK_PASS_DEPTH_FAIL: GLenum = 0x8802;
/// GL_STENCIL_BACK_PASS_DEPTH_PASS.
pub const STENCIL_BACK_PASS_DEPTH_PASS: GLenum = 0x8803;
/// GL_STENCIL_BACK_REF.
pub const STENCIL_BACK_REF: GLenum = 0x8CA3;
/// GL_STENCIL_BACK_VALUE_MASK.
pub const STENCIL_BACK_VALUE_MASK: GLenum = 0x8CA4;
/// GL_STENCIL_BACK_WRITEMASK.
pub const STENCIL_BACK_WRITEMASK: GLenum = 0x8CA5;
/// GL_STENCIL_INDEX1 (renderbuffer storage; stored with 8 bits).
pub const STENCIL_INDEX1: GLenum = 0x8D46;
/// GL_STENCIL_INDEX4.
pub const STENCIL_INDEX4: GLenum = 0x8D47;
/// GL_STENCIL_INDEX8.
pub const STENCIL_INDEX8: GLenum = 0x8D48;
/// GL_STENCIL_INDEX16 (stored with 8 bits, as llvmpipe does).
pub const STENCIL_INDEX16: GLenum = 0x8D49;

/// Bits of every stencil buffer ffvk makes (the default framebuffer's and renderbuffers').
pub const STENCIL_BITS: u32 = 8;

/// One face's stencil state (GL 2.1 table 6.21).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Face {
    /// glStencilFunc func.
    pub func: CompareFunc,
    /// Reference value as given (clamped to the buffer's range where it is used).
    pub reference: i32,
    /// glStencilFunc mask.
    pub value_mask: u32,
    /// glStencilOp sfail, dpfail, dppass.
    pub ops: [StencilOp; 3],
    /// glStencilMask.
    pub write_mask: u32,
}

impl Default for Face {
    fn default() -> Self {
        Self {
            func: CompareFunc::Always,
            reference: 0,
            // Mesa's initial masks: all ones of its 8-bit stencil buffers.
            value_mask: 0xFF,
            ops: [StencilOp::Keep; 3],
            write_mask: 0xFF,
        }
    }
}

/// The stencil group of GL's state, with GL's initial values.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stencil {
    /// GL_STENCIL_TEST.
    pub enabled: bool,
    /// Front, GL 2.0's back, EXT_stencil_two_side's back (Mesa's three faces).
    pub faces: [Face; 3],
    /// glClearStencil.
    pub clear: i32,
    /// GL_STENCIL_TEST_TWO_SIDE_EXT: back faces use `faces[2]`.
    pub two_side: bool,
    /// GL_ACTIVE_STENCIL_FACE_EXT is GL_BACK: glStencilFunc/Op/Mask set `faces[2]`.
    pub active_back: bool,
}

impl Stencil {
    /// The faces a draw uses: front, and the back face two-sided stencil selects.
    fn drawn(&self) -> [Face; 2] {
        [self.faces[0], self.faces[if self.two_side { 2 } else { 1 }]]
    }

    /// The pipeline half of a draw's stencil state (None: test off or no stencil buffer).
    pub fn pipeline(&self, bits: u32) -> Option<StencilOpState> {
        (self.enabled && bits > 0).then(|| {
            self.drawn().map(|f| StencilFace { func: f.func, fail: f.ops[0], depth_fail: f.ops[1], pass: f.ops[2] })
        })
    }

    /// The dynamic half: (compare mask, write mask, reference) per face, the reference
    /// clamped to [0, 2^bits − 1] as GL specifies.
    pub fn dynamic(&self, bits: u32) -> [[u32; 3]; 2] {
        self.drawn().map(|f| [f.value_mask, f.write_mask, clamp_ref(f.reference, bits)])
    }

    /// The GL_STENCIL_BUFFER_BIT part of a glPopAttrib (everything).
    pub(crate) fn pop(&mut self, s: &Self) {
        *self = *s;
    }
}

fn clamp_ref(r: i32, bits: u32) -> u32 {
    r.clamp(0, ((1i64 << bits) - 1) as i32) as u32
}

/// The faces a call addresses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Faces {
    /// A GL 2.0 separate call's `face` argument.
    Arg(GLenum),
    /// glStencilFunc/Op/Mask: both GL 2.0 faces, or EXT_stencil_two_side's back face while
    /// glActiveStencilFaceEXT(GL_BACK) is active (decided when the call executes).
    Active,
}

/// The display-list ops of this module.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum StencilListOp {
    /// glStencilFunc(Separate).
    Func(Faces, GLenum, i32, u32),
    /// glStencilOp(Separate).
    Op(Faces, [GLenum; 3]),
    /// glStencilMask(Separate).
    Mask(Faces, u32),
    /// glClearStencil.
    Clear(i32),
    /// glActiveStencilFaceEXT.
    ActiveFace(GLenum),
    /// glStencilFuncSeparateATI(frontfunc, backfunc, ref, mask).
    FuncAti([GLenum; 2], i32, u32),
}

/// Replays one recorded op.
pub(crate) fn replay<B: Backend>(ctx: &mut GlContext<B>, op: &StencilListOp) {
    match *op {
        StencilListOp::Func(face, func, r, m) => func_faces(ctx, face, func, r, m),
        StencilListOp::Op(face, [a, b, c]) => op_faces(ctx, face, a, b, c),
        StencilListOp::Mask(face, m) => mask_faces(ctx, face, m),
        StencilListOp::Clear(s) => clear_stencil(ctx, s),
        StencilListOp::ActiveFace(face) => active_face(ctx, face),
        StencilListOp::FuncAti([front, back], r, m) => func_separate_ati(ctx, front, back, r, m),
    }
}

fn begin<B: Backend>(ctx: &mut GlContext<B>, op: impl FnOnce() -> StencilListOp) -> bool {
    ctx.record(|| crate::lists::ListOp::Stencil(op())) || ctx.in_begin()
}

/// The faces a call addresses now; None = INVALID_ENUM.
fn faces(s: &Stencil, face: Faces) -> Option<std::ops::RangeInclusive<usize>> {
    match face {
        Faces::Arg(gl::FRONT) => Some(0..=0),
        Faces::Arg(gl::BACK) => Some(1..=1),
        Faces::Arg(gl::FRONT_AND_BACK) => Some(0..=1),
        Faces::Arg(_) => None,
        Faces::Active if s.active_back => Some(2..=2),
        Faces::Active => Some(0..=1),
    }
}

/// glActiveStencilFaceEXT: FRONT or BACK, else INVALID_ENUM.
pub(crate) fn active_face<B: Backend>(ctx: &mut GlContext<B>, face: GLenum) {
    if begin(ctx, || StencilListOp::ActiveFace(face)) {
        return;
    }
    let back = match face {
        gl::FRONT => false,
        gl::BACK => true,
        _ => return ctx.set_error(gl::INVALID_ENUM),
    };
    // Selects what later calls set; no draw reads it.
    ctx.raster.stencil.active_back = back;
}

/// glStencilFuncSeparateATI: both functions are checked before either face changes
/// (Mesa's order: frontfunc, then backfunc); the reference and mask go to both faces.
pub(crate) fn func_separate_ati<B: Backend>(ctx: &mut GlContext<B>, front: GLenum, back: GLenum, r: i32, mask: u32) {
    if begin(ctx, || StencilListOp::FuncAti([front, back], r, mask)) {
        return;
    }
    let (Ok(f), Ok(b)) = (CompareFunc::try_from(front), CompareFunc::try_from(back)) else {
        return ctx.set_error(gl::INVALID_ENUM);
    };
    let before = ctx.raster.stencil;
    for (face, func) in ctx.raster.stencil.faces.iter_mut().zip([f, b]) {
        (face.func, face.reference, face.value_mask) = (func, r, mask);
    }
    if ctx.raster.stencil != before {
        ctx.dirty();
    }
}

fn update<B: Backend>(ctx: &mut GlContext<B>, range: std::ops::RangeInclusive<usize>, f: impl Fn(&mut Face)) {
    let before = ctx.raster.stencil;
    for i in range {
        f(&mut ctx.raster.stencil.faces[i]);
    }
    if ctx.raster.stencil != before {
        ctx.dirty();
    }
}

/// glStencilFuncSeparate. Mesa checks the face, then the function.
pub(crate) fn func_separate<B: Backend>(ctx: &mut GlContext<B>, face: GLenum, func: GLenum, r: i32, mask: u32) {
    func_faces(ctx, Faces::Arg(face), func, r, mask)
}

/// glStencilFunc, glStencilFuncSeparate.
pub(crate) fn func_faces<B: Backend>(ctx: &mut GlContext<B>, face: Faces, func: GLenum, r: i32, mask: u32) {
    if begin(ctx, || StencilListOp::Func(face, func, r, mask)) {
        return;
    }
    let Some(range) = faces(&ctx.raster.stencil, face) else { return ctx.set_error(gl::INVALID_ENUM) };
    let Ok(func) = CompareFunc::try_from(func) else { return ctx.set_error(gl::INVALID_ENUM) };
    update(ctx, range, |f| (f.func, f.reference, f.value_mask) = (func, r, mask));
}

/// glStencilOpSeparate.
pub(crate) fn op_separate<B: Backend>(
    ctx: &mut GlContext<B>,
    face: GLenum,
    sfail: GLenum,
    dpfail: GLenum,
    dppass: GLenum,
) {
    op_faces(ctx, Faces::Arg(face), sfail, dpfail, dppass)
}

/// glStencilOp, glStencilOpSeparate.
pub(crate) fn op_faces<B: Backend>(ctx: &mut GlContext<B>, face: Faces, sfail: GLenum, dpfail: GLenum, dppass: GLenum) {
    if begin(ctx, || StencilListOp::Op(face, [sfail, dpfail, dppass])) {
        return;
    }
    let Some(range) = faces(&ctx.raster.stencil, face) else { return ctx.set_error(gl::INVALID_ENUM) };
    let o = StencilOp::try_from;
    let (Ok(a), Ok(b), Ok(c)) = (o(sfail), o(dpfail), o(dppass)) else { return ctx.set_error(gl::INVALID_ENUM) };
    update(ctx, range, |f| f.ops = [a, b, c]);
}

/// glStencilMaskSeparate.
pub(crate) fn mask_separate<B: Backend>(ctx: &mut GlContext<B>, face: GLenum, mask: u32) {
    mask_faces(ctx, Faces::Arg(face), mask)
}

/// glStencilMask, glStencilMaskSeparate.
pub(crate) fn mask_faces<B: Backend>(ctx: &mut GlContext<B>, face: Faces, mask: u32) {
    if begin(ctx, || StencilListOp::Mask(face, mask)) {
        return;
    }
    let Some(range) = faces(&ctx.raster.stencil, face) else { return ctx.set_error(gl::INVALID_ENUM) };
    update(ctx, range, |f| f.write_mask = mask);
}

/// glClearStencil.
pub(crate) fn clear_stencil<B: Backend>(ctx: &mut GlContext<B>, s: i32) {
    if begin(ctx, || StencilListOp::Clear(s)) {
        return;
    }
    ctx.raster.stencil.clear = s;
}

/// The stencil part of glClear: the value and the write mask it is cleared under, both
/// within the buffer's bits; None when nothing would change (no buffer or a zero mask).
pub(crate) fn clear_value(s: &Stencil, bits: u32) -> Option<(u32, u32)> {
    let all = ((1u64 << bits) - 1) as u32;
    let mask = s.faces[0].write_mask & all;
    (bits > 0 && mask != 0).then_some((s.clear as u32 & all, mask))
}

/// The stencil part of glClear under a partial write mask: Vulkan clears write every bit,
/// so it is drawn (stencil REPLACE of `value` under `mask`, no colour or depth writes).
pub(crate) fn masked_clear<B: Backend>(ctx: &mut GlContext<B>, value: u32, mask: u32) {
    ctx.clear_quad([0.0; 4], |s| {
        s.raster.color_mask = [false; 4];
        let face = StencilFace {
            func: CompareFunc::Always,
            fail: StencilOp::Replace,
            depth_fail: StencilOp::Replace,
            pass: StencilOp::Replace,
        };
        s.raster.stencil = Some([face; 2]);
        s.stencil_dynamic = [[u32::MAX, mask, value]; 2];
    });
}

/// glGet of this module's state; None = not one of its pnames.
pub(crate) fn get(s: &Stencil, bits: u32, pname: GLenum) -> Option<Vec<f32>> {
    let one = |v: f32| Some(vec![v]);
    // Masks are GLuint; glGetIntegerv saturates them to INT_MAX as Mesa does.
    let mask = |m: u32| one(m as f32);
    // The non-separate values read the active face (Mesa: GL 2.0's back face reads as
    // STENCIL_BACK_*, EXT_stencil_two_side's only through the active face).
    let front = &s.faces[if s.active_back { 2 } else { 0 }];
    let back = &s.faces[1];
    match pname {
        gl::ACTIVE_STENCIL_FACE_EXT => one(if s.active_back { gl::BACK } else { gl::FRONT } as f32),
        gl::STENCIL_BITS => one(bits as f32),
        gl::STENCIL_CLEAR_VALUE => one(s.clear as f32),
        gl::STENCIL_FUNC => one(front.func.gl() as f32),
        gl::STENCIL_VALUE_MASK => mask(front.value_mask),
        gl::STENCIL_REF => one(clamp_ref(front.reference, bits) as f32),
        gl::STENCIL_FAIL => one(front.ops[0].gl() as f32),
        gl::STENCIL_PASS_DEPTH_FAIL => one(front.ops[1].gl() as f32),
        gl::STENCIL_PASS_DEPTH_PASS => one(front.ops[2].gl() as f32),
        gl::STENCIL_WRITEMASK => mask(front.write_mask),
        STENCIL_BACK_FUNC => one(back.func.gl() as f32),
        STENCIL_BACK_VALUE_MASK => mask(back.value_mask),
        STENCIL_BACK_REF => one(clamp_ref(back.reference, bits) as f32),
        STENCIL_BACK_FAIL => one(back.ops[0].gl() as f32),
        STENCIL_BACK_PASS_DEPTH_FAIL => one(back.ops[1].gl() as f32),
        STENCIL_BACK_PASS_DEPTH_PASS => one(back.ops[2].gl() as f32),
        STENCIL_BACK_WRITEMASK => mask(back.write_mask),
        _ => None,
    }
}

/// Whether a renderbuffer internal format is a stencil-only one.
pub(crate) fn is_stencil_format(internal: GLenum) -> bool {
    matches!(internal, gl::STENCIL_INDEX | STENCIL_INDEX1 | STENCIL_INDEX4 | STENCIL_INDEX8 | STENCIL_INDEX16)
}
