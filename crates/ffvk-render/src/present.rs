//! Presentation and resizing of the default framebuffer (for a windowing layer such as
//! cm_demo's): the framebuffer is blitted, flipped upright, into a swapchain image.
//!
//! On a CPU device (lavapipe) a blit is a textured draw, JIT fragment code per pixel
//! (measured: half of glxgears' frame on ffvk); there the framebuffer is instead copied to
//! a host buffer, flipped and swizzled to B8G8R8A8 by a plain loop and copied into the
//! swapchain image (two memcpys in the driver). `FFVK_PRESENT_BLIT=1` forces the blit.

use std::sync::OnceLock;

use ffvk_vk::swapchain::{PresentOutcome, Swapchain};
use ffvk_vk::{vk, Range, Usage};

use crate::{RenderError, Renderer, Target};

/// Whether presents use the host copy (CPU devices, B8G8R8A8 swapchains, no override).
fn host_copy(renderer: &Renderer, chain: &Swapchain) -> bool {
    static FORCE_BLIT: OnceLock<bool> = OnceLock::new();
    let force_blit = *FORCE_BLIT.get_or_init(|| std::env::var_os("FFVK_PRESENT_BLIT").is_some_and(|v| v != "0"));
    !force_blit && renderer.device.caps().cpu && chain.format() == vk::Format::B8G8R8A8_UNORM
}

/// Writes `src` (8-bit pixels of `format`, `sw`×`sh`, bottom row first) into `dst`
/// (B8G8R8A8, `dw`×`dh`, top row first), flipped; a size mismatch (mid-resize) is
/// stretched by nearest neighbour as the blit does. A B8G8R8A8 source (a window's
/// framebuffer, `target.rs`) is copied row by row; R8G8B8A8 is swizzled.
pub(crate) fn flip_to_bgra(src: &[u8], format: vk::Format, (sw, sh): (u32, u32), dst: &mut [u8], (dw, dh): (u32, u32)) {
    let (sw, sh, dw, dh) = (sw as usize, sh as usize, dw as usize, dh as usize);
    if sw == 0 || sh == 0 {
        dst.fill(0);
        return;
    }
    if format == vk::Format::B8G8R8A8_UNORM && (sw, sh) == (dw, dh) {
        // The X server's order already: only the rows reverse (one memcpy each).
        let row = sw * 4;
        for (d, s) in dst.chunks_exact_mut(row).zip(src.chunks_exact(row).take(sh).rev()) {
            d.copy_from_slice(s);
        }
        return;
    }
    let bgra = format == vk::Format::B8G8R8A8_UNORM;
    // RGBA and BGRA as little-endian words: swap bytes 0 and 2.
    let swz = |x: u32| if bgra { x } else { (x & 0xFF00_FF00) | ((x >> 16) & 0xFF) | ((x & 0xFF) << 16) };
    // Word views when both are 4-aligned (mapped memory is): the row loop vectorises.
    if let (Ok(src), Ok(dst)) = (bytemuck::try_cast_slice::<u8, u32>(src), bytemuck::try_cast_slice_mut::<u8, u32>(dst))
    {
        for (y, row) in dst.chunks_exact_mut(dw).take(dh).enumerate() {
            let sy = sh - 1 - (y * sh / dh).min(sh - 1);
            let srow = &src[sy * sw..(sy + 1) * sw];
            if sw == dw {
                for (q, p) in row.iter_mut().zip(srow) {
                    *q = swz(*p);
                }
            } else {
                for (x, q) in row.iter_mut().enumerate() {
                    *q = swz(srow[(x * sw / dw).min(sw - 1)]);
                }
            }
        }
        return;
    }
    for (y, row) in dst.chunks_exact_mut(dw * 4).take(dh).enumerate() {
        let sy = sh - 1 - (y * sh / dh).min(sh - 1);
        for (x, q) in row.chunks_exact_mut(4).enumerate() {
            let sx = (x * sw / dw).min(sw - 1) + sy * sw;
            let p = &src[sx * 4..sx * 4 + 4];
            q.copy_from_slice(&swz(u32::from_le_bytes([p[0], p[1], p[2], p[3]])).to_le_bytes());
        }
    }
}

impl Renderer {
    /// Submits the frame recorded so far, then presents the framebuffer through `chain`.
    /// The caller flushes its GL command list first (`GlContext::flush_commands`).
    pub fn present(&mut self, chain: &mut Swapchain) -> Result<PresentOutcome, RenderError> {
        if host_copy(self, chain) {
            return self.present_by_host(chain);
        }
        if self.frames.is_recording() {
            self.frames.submit(Default::default())?;
            self.stats.submits += 1;
        }
        // Same queue, later submission: the blit's barriers order it after the rendering.
        Ok(chain.present(&mut self.target.color)?)
    }

    /// The host-copy present: framebuffer → readback buffer (waited), flipped and swizzled
    /// into the swapchain's staging buffer, copied into the image.
    fn present_by_host(&mut self, chain: &mut Swapchain) -> Result<PresentOutcome, RenderError> {
        let (w, h) = (self.target.width(), self.target.height());
        let size = w as usize * h as usize * 4;
        self.ensure_readback(size)?;
        let rec = self.frames.recorder()?;
        let mut barriers = std::mem::take(&mut self.scratch_barriers);
        barriers.clear();
        self.target.color.transition(Range::one(0, 0), Usage::TransferSrc, &mut barriers);
        rec.barriers(&barriers);
        self.scratch_barriers = barriers;
        if let Some(buf) = &self.readback {
            rec.copy_image_to_buffer(&self.target.color, 0, 0, (0, 0), (w, h), buf, 0);
        }
        self.frames.finish()?;
        self.stats.submits += 1;
        let src = self.readback.as_ref().and_then(|b| b.mapped_ref()).unwrap_or(&[]);
        if src.len() < size {
            return Ok(PresentOutcome::Skipped);
        }
        let format = self.target.color_format();
        Ok(chain.present_pixels(&mut |dst, dw, dh| flip_to_bgra(src, format, (w, h), dst, (dw, dh)))?)
    }

    /// Replaces the framebuffer with one of `width`×`height` (contents undefined). The old
    /// images stay alive until the work recorded so far has completed.
    pub fn resize_framebuffer(&mut self, width: u32, height: u32) -> Result<(), RenderError> {
        self.refit_framebuffer(width, height, self.target.has_stencil())
    }

    /// As [`Self::resize_framebuffer`], with a stencil buffer or without one (a GLX
    /// drawable's or EGL surface's config: contexts of one share group take turns on
    /// drawables of different configs). Nothing happens when size and stencil are the same.
    pub fn refit_framebuffer(&mut self, width: u32, height: u32, stencil: bool) -> Result<(), RenderError> {
        let (width, height) = (width.max(1), height.max(1));
        if (width, height, stencil) == (self.target.width(), self.target.height(), self.target.has_stencil()) {
            return Ok(());
        }
        let format = self.target.color_format();
        let fresh = Target::with_formats(&self.device, width, height, format, stencil)?;
        let old = std::mem::replace(&mut self.target, fresh);
        let (buffers, single) = (old.buffers.buffers, old.buffers.single);
        self.frames.retire(old);
        self.target.buffers.single = single;
        // The front buffer comes back (contents undefined) where the program uses it.
        self.select_buffers(buffers)
    }
}

#[cfg(test)]
mod tests {
    use super::flip_to_bgra;
    use ffvk_vk::vk::Format;

    /// Rows flip (GL's bottom row becomes the window's bottom row), R and B swap, and a
    /// smaller destination samples the source by nearest neighbour.
    #[test]
    fn host_present_flips_and_swizzles() {
        // 2×2 RGBA, bottom row first: bottom = red, green; top = blue, white.
        let src = [255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 128];
        let mut dst = [0u8; 16];
        flip_to_bgra(&src, Format::R8G8B8A8_UNORM, (2, 2), &mut dst, (2, 2));
        // Top row first, BGRA: blue, white; then red, green.
        assert_eq!(dst, [255, 0, 0, 255, 255, 255, 255, 128, 0, 0, 255, 255, 0, 255, 0, 255]);
        let mut small = [0u8; 4];
        flip_to_bgra(&src, Format::R8G8B8A8_UNORM, (2, 2), &mut small, (1, 1));
        assert_eq!(small, [255, 0, 0, 255]);
    }

    /// A BGRA source (a window's framebuffer) only has its rows reversed, at its size and
    /// stretched.
    #[test]
    fn host_present_of_a_bgra_framebuffer_only_flips() {
        // 2×2 BGRA, bottom row first: bottom = red, green; top = blue, white.
        let src = [0, 0, 255, 255, 0, 255, 0, 255, 255, 0, 0, 255, 255, 255, 255, 128];
        let mut dst = [0u8; 16];
        flip_to_bgra(&src, Format::B8G8R8A8_UNORM, (2, 2), &mut dst, (2, 2));
        assert_eq!(dst, [255, 0, 0, 255, 255, 255, 255, 128, 0, 0, 255, 255, 0, 255, 0, 255]);
        let mut small = [0u8; 4];
        flip_to_bgra(&src, Format::B8G8R8A8_UNORM, (2, 2), &mut small, (1, 1));
        assert_eq!(small, [255, 0, 0, 255]);
    }
}
