//! Selection and feedback on real GL: the buffers GL writes into are owned here and kept
//! alive while GL may still point at them.

use crate::RefGl;
use ffvk_gl::consts as c;

/// The memory handed to glSelectBuffer / glFeedbackBuffer and what the last glRenderMode
/// left in it.
#[derive(Default)]
pub(crate) struct SelectBuffers {
    select: Vec<u32>,
    feedback: Vec<f32>,
    /// Buffers GL was given before (a refused call may leave GL pointing at the old one).
    retired_select: Vec<Vec<u32>>,
    retired_feedback: Vec<Vec<f32>>,
    select_result: Vec<u32>,
    feedback_result: Vec<f32>,
}

/// How many values `hits` hit records occupy at the start of `buf`.
fn hit_records_len(buf: &[u32], hits: usize) -> usize {
    let mut at = 0;
    for _ in 0..hits {
        let Some(&names) = buf.get(at) else { return buf.len() };
        at = (at + 3 + names as usize).min(buf.len());
    }
    at
}

impl RefGl {
    pub(crate) fn select_buffer_impl(&mut self, size: i32) {
        let mut fresh = vec![0u32; size.max(0) as usize];
        let g = self.current();
        // SAFETY: context current; `fresh` holds `size` values (none when GL refuses a
        // negative size) and is kept alive (here or in the retired list) until the context
        // goes, so GL never writes through a dangling pointer.
        unsafe { g.SelectBuffer(size, fresh.as_mut_ptr()) };
        let old = std::mem::replace(&mut self.select.select, fresh);
        self.select.retired_select.push(old);
    }

    pub(crate) fn feedback_buffer_impl(&mut self, size: i32, ty: u32) {
        let mut fresh = vec![0f32; size.max(0) as usize];
        let g = self.current();
        // SAFETY: as select_buffer_impl: `fresh` has `size` floats and outlives GL's use.
        unsafe { g.FeedbackBuffer(size, ty, fresh.as_mut_ptr()) };
        let old = std::mem::replace(&mut self.select.feedback, fresh);
        self.select.retired_feedback.push(old);
    }

    pub(crate) fn render_mode_impl(&mut self, mode: u32) -> i32 {
        let before = if self.in_begin_end { 0 } else { self.get_int(c::RENDER_MODE) as u32 };
        let g = self.current();
        // SAFETY: context current; scalar argument.
        let r = unsafe { g.RenderMode(mode) };
        let b = &mut self.select;
        match before {
            c::SELECT => {
                let n = if r < 0 { b.select.len() } else { hit_records_len(&b.select, r as usize) };
                b.select_result = b.select[..n].to_vec();
            }
            c::FEEDBACK => {
                let n = if r < 0 { b.feedback.len() } else { (r as usize).min(b.feedback.len()) };
                b.feedback_result = b.feedback[..n].to_vec();
            }
            _ => {}
        }
        r
    }

    pub(crate) fn selection_data(&self) -> Vec<u32> {
        self.select.select_result.clone()
    }

    pub(crate) fn feedback_data(&self) -> Vec<f32> {
        self.select.feedback_result.clone()
    }
}
