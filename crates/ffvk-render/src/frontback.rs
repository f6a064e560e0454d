//! The default framebuffer's front and back buffers (GL 2.1 §4.2.1, §4.3.2).
//!
//! The back buffer is `Target::color`: what a swap shows and the frame copies read. The
//! front buffer is a second image of the same format, made when a program first selects it
//! (`Cmd::DefaultBuffers`), so a program that never does has one image and no extra work.
//! A swap shows the back and leaves both images as they are: GL leaves the back undefined,
//! and llvmpipe on a GLX window (Mesa's software winsys: the front is a fake front beside
//! the window) keeps both, the front unchanged by the swap (measured:
//! `crates/ffvk-libgl/tests/x11_offscreen.rs` `glx_front_and_back_buffers`).
//!
//! FRONT_AND_BACK (and LEFT) draws each segment twice, once into each image, with the same
//! attachments otherwise: one pipeline (no key change), no per-draw cost. The depth and
//! stencil buffers must see each fragment once, so the second pass starts from a copy of
//! the depth-stencil image taken before the first: both passes then test against the same
//! values and leave the same result (the saved image becomes the live one). An occlusion
//! query counts the first pass alone.

use ffvk_gl::cmd::{Cmd, DefaultBuffers, RenderTarget};
use ffvk_vk::{Image, Range, Recorder, Usage};

use crate::{RenderError, Renderer, Target};

/// Which buffers the default framebuffer's draws and reads use.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct Selection {
    /// The program's choice.
    pub buffers: DefaultBuffers,
    /// During the front pass of a FRONT_AND_BACK segment.
    pub front_pass: bool,
    /// The framebuffer is single-buffered (a GLX pixmap's): FRONT and BACK name its one
    /// image, no front is made.
    pub single: bool,
}

impl Target {
    /// Whether this pass draws into the front buffer.
    fn draws_front(&self) -> bool {
        let b = self.buffers.buffers;
        self.front.is_some() && b.front && (!b.back || self.buffers.front_pass)
    }

    /// The colour image this pass draws into.
    pub(crate) fn drawn(&mut self) -> &mut Image {
        match (self.draws_front(), &mut self.front) {
            (true, Some(f)) => f,
            _ => &mut self.color,
        }
    }

    /// The drawn colour image and the depth-stencil image.
    pub(crate) fn attachments(&mut self) -> (&mut Image, &mut Image) {
        match (self.draws_front(), &mut self.front) {
            (true, Some(f)) => (f, &mut self.depth),
            _ => (&mut self.color, &mut self.depth),
        }
    }

    /// The colour image reads come from.
    pub(crate) fn read(&mut self) -> &mut Image {
        match (self.buffers.buffers.read_front, &mut self.front) {
            (true, Some(f)) => f,
            _ => &mut self.color,
        }
    }

    /// Draws write both buffers (two passes).
    pub(crate) fn both(&self) -> bool {
        let b = self.buffers.buffers;
        b.front && b.back && self.front.is_some()
    }

    /// Draws and reads use the back buffer alone (copy elision may then move a segment
    /// into a texture).
    pub(crate) fn back_only(&self) -> bool {
        let b = self.buffers.buffers;
        self.front.is_none() || (!b.front && !b.read_front)
    }
}

/// A second image described as `like` (the front beside the back, a depth save beside the
/// depth buffer).
fn twin(device: &std::sync::Arc<ffvk_vk::Device>, like: &Image, name: &str) -> Result<Image, RenderError> {
    Ok(Image::new(device, name, *like.desc())?)
}

impl Renderer {
    /// `Cmd::DefaultBuffers`: the front buffer is made on its first use.
    pub(crate) fn select_buffers(&mut self, b: DefaultBuffers) -> Result<(), RenderError> {
        let single = self.target.buffers.single;
        self.target.buffers = Selection { buffers: b, front_pass: false, single };
        // A read drawable's framebuffer reads the buffer GL selects (its front where it has one).
        crate::drawables::read_target(&mut self.target, &mut self.drawables).buffers.buffers = b;
        if (b.front || b.read_front) && self.target.front.is_none() && !single {
            self.target.front = Some(twin(&self.device, &self.target.color, "framebuffer front")?);
        }
        Ok(())
    }

    /// Makes the default framebuffer single-buffered (one image for FRONT and BACK: a GLX
    /// pixmap's) or double-buffered again; a front image made before is dropped.
    pub fn set_single_buffered(&mut self, single: bool) {
        self.target.buffers.single = single;
        if single {
            if let Some(f) = self.target.front.take() {
                self.frames.retire(f);
            }
        } else if let Err(e) = self.select_buffers(self.target.buffers.buffers) {
            log::error!("ffvk: {e}");
        }
    }

    /// Whether colour writes to the current target go to two images.
    pub(crate) fn draws_both(&self) -> bool {
        self.current == RenderTarget::Default && self.target.both()
    }

    /// Runs `f` once for each drawn buffer (back, then front) when drawing into both.
    pub(crate) fn each_drawn(
        &mut self,
        mut f: impl FnMut(&mut Self) -> Result<(), RenderError>,
    ) -> Result<(), RenderError> {
        if !self.draws_both() {
            return f(self);
        }
        let r = f(self);
        self.target.buffers.front_pass = true;
        let r2 = f(self);
        self.target.buffers.front_pass = false;
        r.and(r2)
    }

    /// A segment of clears and draws into both buffers: the back pass, then the front pass
    /// from the depth-stencil values the back pass started with.
    pub(crate) fn render_segment_both(&mut self, rec: &Recorder, cmds: &[Cmd], vbase: u64) -> Result<(), RenderError> {
        if self.target.depth_saved.is_none() {
            self.target.depth_saved = Some(twin(&self.device, &self.target.depth, "framebuffer depth save")?);
        }
        let t = &mut self.target;
        let Some(saved) = t.depth_saved.as_mut() else { return Ok(()) };
        let mut barriers = Vec::new();
        t.depth.transition(Range::one(0, 0), Usage::TransferSrc, &mut barriers);
        saved.transition(Range::one(0, 0), Usage::TransferDst, &mut barriers);
        rec.barriers(&barriers);
        let (w, h) = (t.depth.desc().width, t.depth.desc().height);
        rec.copy_image(&t.depth, 0, 0, (0, 0), saved, 0, 0, (0, 0), (w, h));
        let r = self.render_segment(rec, cmds, vbase);
        let t = &mut self.target;
        if let Some(saved) = t.depth_saved.as_mut() {
            std::mem::swap(&mut t.depth, saved);
        }
        t.buffers.front_pass = true;
        // The front pass repeats the back pass's fragments against the same depth-stencil
        // values: an active occlusion query has counted them once already (GL counts each
        // fragment once, whatever the draw buffers), so it gets no slot in this pass.
        let counting = self.queries.pause_counting();
        let r2 = self.render_segment(rec, cmds, vbase);
        self.queries.resume_counting(counting);
        self.target.buffers.front_pass = false;
        r.and(r2)
    }

    /// Whether the program draws into the front buffer (a window then shows it at glFlush
    /// and glFinish, as Mesa's GLX does).
    pub fn draws_front(&self) -> bool {
        self.target.buffers.buffers.front && self.target.front.is_some()
    }

    /// Exchanges the front and back images, so that the presents and frame copies, which
    /// show the back, show the front; the caller exchanges them again right after.
    pub fn exchange_front(&mut self) {
        if let Some(f) = self.target.front.as_mut() {
            std::mem::swap(&mut self.target.color, f);
        }
    }
}
