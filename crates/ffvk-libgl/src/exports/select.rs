//! Selection and feedback: the program's buffers are remembered at glSelectBuffer /
//! glFeedbackBuffer and filled at glRenderMode with what the context's buffer holds (GL's
//! values are the program's to read once glRenderMode has returned).

use std::ffi::c_void;

use ffvk::{gl, Gl};
use ffvk_gl::select::RenderMode;

use super::exports;
use crate::{ffi, Ctx};

/// The program's selection and feedback memory (addresses, as GL keeps them).
#[derive(Debug, Default)]
pub struct Pointers {
    select: usize,
    feedback: usize,
}

fn select_buffer(c: &mut Ctx, size: i32, p: *mut u32) {
    let (mode, _) = c.gl.render_mode_state();
    c.gl.select_buffer(size);
    if size >= 0 && mode != RenderMode::Select {
        c.select.select = p as usize;
    }
}

fn feedback_buffer(c: &mut Ctx, size: i32, ty: u32, p: *mut f32) {
    let (mode, _) = c.gl.render_mode_state();
    if size > 0 && p.is_null() && mode != RenderMode::Feedback {
        // GL 2.1 §5.3: a NULL buffer with a positive size is INVALID_VALUE.
        return c.record(gl::INVALID_VALUE);
    }
    c.gl.feedback_buffer(size, ty);
    if size >= 0 && mode != RenderMode::Feedback && ffvk_gl::select::FeedbackType::from_gl(ty).is_some() {
        c.select.feedback = p as usize;
    }
}

fn render_mode(c: &mut Ctx, mode: u32) -> i32 {
    let (before, periods) = c.gl.render_mode_state();
    let r = c.gl.render_mode(mode);
    if c.gl.render_mode_state().1 != periods {
        match before {
            RenderMode::Select => {
                let v = c.gl.selection_buffer_data();
                // SAFETY: GL's contract: the glSelectBuffer memory holds its `size` values,
                // and the context wrote at most that many.
                unsafe { ffi::write(c.select.select as *mut u32, &v) }
            }
            RenderMode::Feedback => {
                let v = c.gl.feedback_buffer_data();
                // SAFETY: as above, for the glFeedbackBuffer memory.
                unsafe { ffi::write(c.select.feedback as *mut f32, &v) }
            }
            RenderMode::Render => {}
        }
    }
    r
}

/// glGetPointerv of SELECTION_BUFFER_POINTER / FEEDBACK_BUFFER_POINTER; None otherwise.
pub(crate) fn pointer(c: &Ctx, pname: u32) -> Option<*mut c_void> {
    match pname {
        gl::SELECTION_BUFFER_POINTER => Some(c.select.select as *mut c_void),
        gl::FEEDBACK_BUFFER_POINTER => Some(c.select.feedback as *mut c_void),
        _ => None,
    }
}

exports! { procs;
    glRenderMode(mode: u32) -> i32 = 0 => |c| render_mode(c, mode);
    glSelectBuffer(size: i32, p: *mut u32) => |c| select_buffer(c, size, p);
    glFeedbackBuffer(size: i32, ty: u32, p: *mut f32) => |c| feedback_buffer(c, size, ty, p);
    glInitNames() => |c| c.gl.init_names();
    glLoadName(name: u32) => |c| c.gl.load_name(name);
    glPushName(name: u32) => |c| c.gl.push_name(name);
    glPopName() => |c| c.gl.pop_name();
    glPassThrough(token: f32) => |c| c.gl.pass_through(token);
}
