//! Windowed contexts: a GL context whose default framebuffer is shown in a window.
//!
//! [`WindowContext`] works with any window that hands out `raw-window-handle` 0.6 handles
//! (a `winit` 0.30 `Window`, SDL's, a raw X11/Wayland window wrapped by the caller), on X11
//! (Xlib or XCB) and Wayland. It dereferences to [`crate::Context`], so every GL call works
//! on it as on a headless one; [`WindowContext::swap_buffers`] is `glXSwapBuffers`.
//!
//! ```no_run
//! # fn demo(window: std::sync::Arc<winit::window::Window>) -> Result<(), ffvk::Error> {
//! use ffvk::{gl, Gl};
//! let size = window.inner_size();
//! let mut ctx = ffvk::WindowContext::new(window.clone(), &ffvk::Options::new(size.width, size.height))?;
//! ctx.clear_color(0.0, 0.0, 0.3, 1.0);
//! ctx.clear(gl::COLOR_BUFFER_BIT);
//! ctx.swap_buffers()?;
//! // On winit's WindowEvent::Resized(s): ctx.resize(s.width, s.height)?, then glViewport.
//! # Ok(()) }
//! ```
//!
//! Presenting blits the framebuffer, flipped upright, into a swapchain image
//! (`ffvk_render::Renderer::present`), so what the window shows is exactly what
//! [`crate::snapshot`] reads back.

use std::ops::{Deref, DerefMut};
use std::sync::Arc;

use ffvk_vk::swapchain::{self, PresentOutcome, PresentPreference, Surface, Swapchain, WindowHandles};
use raw_window_handle::{HasDisplayHandle, HasWindowHandle};

use crate::{Context, Error, GlContext, Options, Renderer};

/// How frames reach the window (the Vulkan present mode; FIFO is always available, the
/// others fall back to it).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum PresentMode {
    /// Vsync: one frame per display refresh, no tearing (FIFO). `swap_buffers` blocks when
    /// frames queue up, like a GL swap interval of 1.
    #[default]
    Fifo,
    /// No tearing, no blocking: the newest frame replaces a waiting one (MAILBOX).
    Mailbox,
    /// No vsync: frames are shown at once and may tear (IMMEDIATE, else MAILBOX).
    Immediate,
}

impl PresentMode {
    fn preference(self) -> PresentPreference {
        match self {
            PresentMode::Fifo => PresentPreference::Vsync,
            PresentMode::Mailbox => PresentPreference::Mailbox,
            PresentMode::Immediate => PresentPreference::Immediate,
        }
    }
}

/// A GL context presenting into a window. Dereferences to [`crate::Context`].
pub struct WindowContext {
    // Field order is drop order: the swapchain (holding the surface and the window) goes
    // before the context; both hold the device, which goes last.
    chain: Swapchain,
    ctx: Context,
    /// The size the window was last said to have.
    window_size: (u32, u32),
    /// The framebuffer's size.
    size: (u32, u32),
    /// The swapchain no longer matches the surface (a present said so).
    stale: bool,
}

impl WindowContext {
    /// Creates a context drawing into `window`, whose drawable is `opts.width`×`opts.height`
    /// pixels (the window's inner size; the surface's own extent wins where it has one).
    /// The context keeps the window alive.
    pub fn new<W>(window: Arc<W>, opts: &Options) -> Result<Self, Error>
    where
        W: HasWindowHandle + HasDisplayHandle + Send + Sync + 'static,
    {
        let handles = WindowHandles::from_window(&*window)?;
        let instance = crate::instance(opts, swapchain::required_extensions(&handles))?;
        let surface = Surface::for_window(&instance, window)?;
        let device = ffvk_vk::Device::new_with_extensions(instance, &opts.device, &[c"VK_KHR_swapchain"])?;
        let size = (opts.width, opts.height);
        let chain = Swapchain::new(&device, surface, size, opts.present_mode.preference())?;
        let (w, h) = fb_size(chain.extent(), size);
        let renderer = Renderer::new(&device, w, h)?;
        log::info!("ffvk: window {w}x{h}, present mode {:?}, {} images", chain.present_mode(), chain.image_count());
        Ok(Self { chain, ctx: GlContext::new(renderer), window_size: (w, h), size: (w, h), stale: false })
    }

    /// Shows the frame drawn so far (like `glXSwapBuffers`/`glutSwapBuffers`): submits it and
    /// presents the framebuffer. The framebuffer keeps its contents (clear it each frame as
    /// GL programs do). A minimised window shows nothing; an out-of-date swapchain is
    /// rebuilt for the last size given to [`resize`](Self::resize).
    pub fn swap_buffers(&mut self) -> Result<(), Error> {
        if self.stale {
            self.chain.recreate(self.window_size)?;
            self.stale = false;
        }
        self.ctx.flush_commands();
        match self.ctx.backend_mut().present(&mut self.chain)? {
            PresentOutcome::Presented | PresentOutcome::Skipped => {}
            PresentOutcome::Suboptimal | PresentOutcome::OutOfDate => self.stale = true,
        }
        Ok(())
    }

    /// Follows a window resize (winit's `WindowEvent::Resized`): rebuilds the swapchain and
    /// gives the framebuffer the new size (its contents are undefined until drawn; set the
    /// viewport as a GL reshape callback does). A 0×0 size (minimised) keeps the
    /// framebuffer and skips presents until the next resize.
    pub fn resize(&mut self, width: u32, height: u32) -> Result<(), Error> {
        self.window_size = (width, height);
        self.chain.recreate(self.window_size)?;
        self.stale = false;
        if self.chain.extent().0 > 0 && self.chain.extent().1 > 0 {
            let (w, h) = fb_size(self.chain.extent(), self.window_size);
            self.ctx.backend_mut().resize_framebuffer(w, h)?;
            self.size = (w, h);
        }
        Ok(())
    }

    /// The framebuffer's size in pixels.
    pub fn size(&self) -> (u32, u32) {
        self.size
    }

    /// The Vulkan present mode in use (after fallbacks).
    pub fn vk_present_mode(&self) -> ffvk_vk::vk::PresentModeKHR {
        self.chain.present_mode()
    }

    /// The GL context (also reachable through `Deref`).
    pub fn context(&mut self) -> &mut Context {
        &mut self.ctx
    }
}

/// The framebuffer size for a swapchain extent: the extent, or `fallback` while the
/// surface has none (minimised); never 0.
fn fb_size(extent: (u32, u32), fallback: (u32, u32)) -> (u32, u32) {
    let (w, h) = if extent.0 > 0 && extent.1 > 0 { extent } else { fallback };
    (w.max(1), h.max(1))
}

impl Deref for WindowContext {
    type Target = Context;
    fn deref(&self) -> &Context {
        &self.ctx
    }
}

impl DerefMut for WindowContext {
    fn deref_mut(&mut self) -> &mut Context {
        &mut self.ctx
    }
}
