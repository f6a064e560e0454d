//! Presentation and resizing of the default framebuffer (for a windowing layer such as
//! cm_demo's): the framebuffer is blitted, flipped upright, into a swapchain image.

use ffvk_vk::swapchain::{PresentOutcome, Swapchain};

use crate::{RenderError, Renderer, Target};

impl Renderer {
    /// Submits the frame recorded so far, then presents the framebuffer through `chain`.
    /// The caller flushes its GL command list first (`GlContext::flush_commands`).
    pub fn present(&mut self, chain: &mut Swapchain) -> Result<PresentOutcome, RenderError> {
        if self.frames.is_recording() {
            self.frames.submit(Default::default())?;
            self.stats.submits += 1;
        }
        // Same queue, later submission: the blit's barriers order it after the rendering.
        Ok(chain.present(&mut self.target.color)?)
    }

    /// Replaces the framebuffer with one of `width`×`height` (contents undefined). The old
    /// images stay alive until the work recorded so far has completed.
    pub fn resize_framebuffer(&mut self, width: u32, height: u32) -> Result<(), RenderError> {
        let (width, height) = (width.max(1), height.max(1));
        if (width, height) == (self.target.width(), self.target.height()) {
            return Ok(());
        }
        let fresh = Target::new(&self.device, width, height)?;
        let old = std::mem::replace(&mut self.target, fresh);
        self.frames.retire(old);
        Ok(())
    }
}
