//! A context that presents into the program's own X11 window through a Vulkan swapchain
//! (VK_KHR_xlib_surface): what glXSwapBuffers needs.

use std::ffi::c_void;
use std::sync::Arc;

use ffvk_vk::swapchain::{required_extensions, PresentOutcome, PresentPreference, Surface, Swapchain, WindowHandles};

/// The window a GLX context draws into, and its swapchain.
pub struct Window {
    /// The swapchain (owns the surface).
    pub chain: Swapchain,
    /// The X drawable (Window XID).
    pub drawable: std::ffi::c_ulong,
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

/// Creates an ffvk context of `w`×`h` whose device can present to `window` on `display`.
///
/// # Safety
/// `display` is a live Xlib `Display*` and `window` a window on it; both outlive the
/// context (GLX's contract for a current drawable).
pub unsafe fn create(
    display: *mut c_void,
    window: u64,
    w: u32,
    h: u32,
) -> Result<(ffvk::Context, Window), WindowError> {
    let handles = WindowHandles::Xlib { display, window };
    let validation = ffvk::Options::new(w, h).validation;
    let opts = ffvk_vk::InstanceOptions { validation, extensions: required_extensions(&handles) };
    let instance = Arc::new(ffvk_vk::Instance::new(&opts)?);
    // SAFETY: the caller guarantees live handles for the surface's lifetime.
    let surface = unsafe { Surface::new(&instance, handles) }?;
    let device =
        ffvk_vk::Device::new_with_extensions(instance, &ffvk::DeviceChoice::from_env(), &[c"VK_KHR_swapchain"])?;
    let chain = Swapchain::new(&device, surface, (w, h), PresentPreference::Vsync)?;
    let renderer = ffvk::Renderer::new(&device, w, h)?;
    Ok((ffvk::GlContext::new(renderer), Window { chain, drawable: window }))
}

/// glXSwapBuffers: submits the frame and presents it. A swapchain that no longer fits
/// the window (resize) is rebuilt for `size()` (the window's size, asked after the
/// present) and the default framebuffer resized with it.
pub fn present(
    gl: &mut ffvk::Context,
    win: &mut Window,
    size: impl FnOnce() -> Option<(u32, u32)>,
) -> Result<(), WindowError> {
    gl.flush_commands();
    let outcome = gl.backend_mut().present(&mut win.chain)?;
    let size = size();
    let resized = size.is_some_and(|s| s != win.chain.extent());
    if matches!(outcome, PresentOutcome::Suboptimal | PresentOutcome::OutOfDate) || resized {
        win.chain.recreate(size.unwrap_or(win.chain.extent()))?;
        let (w, h) = win.chain.extent();
        if w > 0 && h > 0 {
            gl.backend_mut().resize_framebuffer(w, h)?;
        }
    }
    Ok(())
}
