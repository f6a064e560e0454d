//! A context that presents into the program's own X11 window: what glXSwapBuffers and
//! eglSwapBuffers on a window need.
//!
//! On a CPU device (lavapipe) frames are pipelined through the host (`crate::xpresent`):
//! the swap submits the frame with a copy of the framebuffer into a host ring buffer and
//! returns, a present thread puts the pixels on the window (MIT-SHM) when the copy lands.
//! Otherwise (GPUs, `FFVK_PRESENT=swapchain`, or a window the host path cannot write) the
//! frame is blitted into a Vulkan swapchain on the window (VK_KHR_xlib_surface).

use std::ffi::c_void;
use std::sync::Arc;

use ffvk_vk::swapchain::{required_extensions, PresentOutcome, PresentPreference, Surface, Swapchain, WindowHandles};

use crate::xpresent::XPresent;

/// The window a context draws into, and how frames reach it.
pub struct Window {
    /// The pipelined host present (dropped first: its thread may hold a frame copy).
    host: Option<Host>,
    /// The Vulkan swapchain (owns the surface) when frames do not go through the host.
    pub chain: Option<Swapchain>,
    /// The X drawable (Window XID).
    pub drawable: std::ffi::c_ulong,
}

/// The host path: the ring of framebuffer copies and the thread that shows them.
struct Host {
    present: XPresent,
    copies: ffvk_render::FrameCopies,
}

impl Host {
    /// The ring copies frames straight into MIT-SHM segments where the device can import
    /// them (`XPresent::host_memory`), else into buffers the present thread copies from.
    fn new(present: XPresent) -> Self {
        let copies = match present.host_memory() {
            Some(alloc) => ffvk_render::FrameCopies::with_host_memory(alloc),
            None => ffvk_render::FrameCopies::new(),
        };
        Self { present, copies }
    }
}

/// Why a windowed context could not be made.
#[derive(Debug, thiserror::Error)]
pub enum WindowError {
    /// Vulkan set-up failed.
    #[error(transparent)]
    Vulkan(#[from] ffvk_vk::VkError),
    /// Renderer set-up failed.
    #[error(transparent)]
    Render(#[from] ffvk_render::RenderError),
}

/// Whether the user asked for the Vulkan swapchain on CPU devices too
/// (`FFVK_PRESENT=swapchain`: the present of earlier versions, for comparisons).
fn swapchain_forced() -> bool {
    std::env::var("FFVK_PRESENT").is_ok_and(|v| v == "swapchain")
}

/// Creates an ffvk context of `w`×`h` whose device can present to `window` on `display`,
/// with a stencil buffer or without one (`stencil`: the config's).
///
/// # Safety
/// `display` is a live Xlib `Display*` and `window` a window on it; both outlive the
/// context (GLX's contract for a current drawable).
pub unsafe fn create(
    display: *mut c_void,
    window: u64,
    (w, h): (u32, u32),
    stencil: bool,
) -> Result<(ffvk::Context, Window), WindowError> {
    let handles = WindowHandles::Xlib { display, window };
    let validation = ffvk::Options::new(w, h).validation;
    let opts = ffvk_vk::InstanceOptions { validation, extensions: required_extensions(&handles) };
    let instance = Arc::new(ffvk_vk::Instance::new(&opts)?);
    let device = ffvk_vk::Device::new_with_extensions(
        instance.clone(),
        &ffvk::DeviceChoice::from_env(),
        &[c"VK_KHR_swapchain"],
    )?;
    let host = if device.caps().cpu && !swapchain_forced() {
        // SAFETY: live display (caller).
        unsafe { host_present(display, window) }
    } else {
        None
    };
    let chain = match host {
        Some(_) => None,
        None => {
            // SAFETY: the caller guarantees live handles for the surface's lifetime.
            let surface = unsafe { Surface::new(&instance, handles) }?;
            Some(Swapchain::new(&device, surface, (w, h), PresentPreference::Vsync)?)
        }
    };
    // The host present's framebuffer is stored in the X server's BGRX order: each frame
    // reaches the window by row copies (`ffvk_render::Renderer::new_for_window`).
    let fb = ffvk_render::Framebuffer { window: host.is_some(), stencil };
    let renderer = ffvk::Renderer::with_framebuffer(&device, w, h, fb)?;
    let host = host.map(Host::new);
    Ok((ffvk::GlContext::new(renderer), Window { host, chain, drawable: window }))
}

/// The present thread for `window`, when the screen's 24-bit TrueColor visual stores
/// pixels as BGRX words (every little-endian server's) and the display can be reached.
///
/// # Safety
/// `display` is a live Xlib `Display*`.
unsafe fn host_present(display: *mut c_void, window: u64) -> Option<XPresent> {
    // SAFETY: the caller's contract.
    let vi = unsafe { crate::glx::x11::true_colour_visual(display, 0) }?;
    if (vi.red_mask, vi.green_mask, vi.blue_mask) != (0xFF_0000, 0xFF00, 0xFF) {
        return None;
    }
    // SAFETY: the caller's contract.
    let name = unsafe { crate::glx::x11::display_name(display) }?;
    let p = XPresent::start(&name, window)?;
    log::info!(
        "ffvk-libgl: window 0x{window:x}: pipelined host present ({})",
        if p.shm { "MIT-SHM" } else { "XPutImage" }
    );
    Some(p)
}

/// glXSwapBuffers: submits the frame and presents it. A window whose size changed
/// (`size()`: its size, asked before the present and collected after it) gets a new
/// default framebuffer of its size (and swapchain).
pub fn present(
    gl: &mut ffvk::Context,
    win: &mut Window,
    size: impl FnOnce() -> Option<(u32, u32)>,
) -> Result<(), WindowError> {
    gl.flush_commands();
    if let Some(host) = &mut win.host {
        let copy = host.copies.submit(gl.backend_mut())?;
        let shown = copy.size();
        host.present.frame(copy);
        if let Some((w, h)) = size().filter(|&s| s != shown) {
            if w > 0 && h > 0 {
                gl.backend_mut().resize_framebuffer(w, h)?;
            }
        }
        return Ok(());
    }
    let Some(chain) = win.chain.as_mut() else { return Ok(()) };
    let outcome = gl.backend_mut().present(chain)?;
    let size = size();
    let resized = size.is_some_and(|s| s != chain.extent());
    if matches!(outcome, PresentOutcome::Suboptimal | PresentOutcome::OutOfDate) || resized {
        chain.recreate(size.unwrap_or(chain.extent()))?;
        let (w, h) = chain.extent();
        if w > 0 && h > 0 {
            gl.backend_mut().resize_framebuffer(w, h)?;
        }
    }
    Ok(())
}

/// glFlush / glFinish while the program draws into the front buffer: the window shows the
/// front (Mesa's GLX writes its front buffer to the window then). Nothing otherwise.
pub fn show_front(gl: &mut ffvk::Context, win: &mut Window) -> Result<(), WindowError> {
    if !gl.backend().draws_front() {
        return Ok(());
    }
    gl.flush_commands();
    let r = gl.backend_mut();
    r.exchange_front();
    let shown = match (&mut win.host, win.chain.as_mut()) {
        (Some(host), _) => host.copies.submit(r).map(|copy| host.present.frame(copy)),
        (None, Some(chain)) => r.present(chain).map(|_| ()),
        (None, None) => Ok(()),
    };
    r.exchange_front();
    Ok(shown?)
}

impl Window {
    /// Waits until every frame swapped so far is on the window (glFinish, glXWaitGL,
    /// eglWaitGL: X requests after them see the last frame).
    pub fn settle(&mut self) {
        if let Some(h) = &mut self.host {
            h.present.sync();
        }
    }
}

/// A context moving to another window (glXMakeCurrent with a drawable other than its
/// first): a present for `window` on the context's own device, through the host (CPU
/// devices). None when that is not possible (a GPU context keeps its first drawable).
///
/// # Safety
/// `display` is a live Xlib `Display*` and `window` a window on it, both outliving the
/// context's use of it.
pub unsafe fn attach(gl: &ffvk::Context, display: *mut c_void, window: u64) -> Option<Window> {
    if !gl.backend().device().caps().cpu || swapchain_forced() {
        return None;
    }
    // SAFETY: the caller's contract.
    let present = unsafe { host_present(display, window) }?;
    Some(Window { host: Some(Host::new(present)), chain: None, drawable: window })
}
