//! EGL window surfaces on X11 (EGL_KHR_platform_x11): the native display is the program's
//! Xlib `Display*` (eglGetDisplay or eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR)); a
//! context made current on a window surface presents through a Vulkan swapchain on that
//! window, as GLX does (`crate::window`).

use std::ffi::{c_ulong, c_void};

use super::*;

/// eglCreateWindowSurface / eglCreatePlatformWindowSurface's work.
pub fn create_surface(dpy: Handle, config: Handle, win: c_ulong) -> Handle {
    with_registry(|r| {
        if !display_ok(r, dpy) {
            return std::ptr::null_mut();
        }
        if !is_config(config) {
            return fail(r, BAD_CONFIG, std::ptr::null_mut());
        }
        if r.egl_native_display == 0 {
            report_once(
                "eglCreateWindowSurface: the display is not an X11 display (window surfaces need EGL_PLATFORM_X11)",
            );
            return fail(r, BAD_NATIVE_WINDOW, std::ptr::null_mut());
        }
        // SAFETY: EGL's contract: the native display is live and `win` a window on it.
        let Some(size) = (unsafe { crate::glx::x11::size(r.egl_native_display as *mut c_void, win) }) else {
            return fail(r, BAD_NATIVE_WINDOW, std::ptr::null_mut());
        };
        let id = r.handle();
        r.surfaces.insert(id, size);
        r.surface_info.insert(id, SurfaceInfo { config: config as usize, largest: None });
        r.egl_windows.insert(id, win);
        h(id)
    })
}

/// Makes the pending context in `slot` for window surface `win` (`size`): a device that
/// presents to it, with a stencil buffer or without (`stencil`: the context's config).
pub fn make_context(r: &Registry, win: c_ulong, size: (u32, u32), stencil: bool) -> Result<Ctx, String> {
    let dpy = r.egl_native_display as *mut c_void;
    // SAFETY: EGL's contract: the native display and the window outlive the surface.
    let (gl, window) = unsafe { crate::window::create(dpy, win, (size.0.max(1), size.1.max(1)), stencil) }
        .map_err(|e| e.to_string())?;
    let mut c = Ctx::from_parts(gl, size, Some(window));
    c.drawable = win;
    Ok(c)
}

/// eglSwapBuffers on a window surface: present (the window's size is asked on the way,
/// a resize rebuilds the swapchain and the default framebuffer).
pub fn swap(native: usize, win: c_ulong) {
    crate::current::with_ctx("eglSwapBuffers", (), |c| {
        let Some(w) = c.window.as_mut().filter(|w| w.drawable == win) else {
            return report_once("eglSwapBuffers: the surface is not the current context's window");
        };
        // SAFETY: EGL's contract: a live native display.
        let size = unsafe { crate::glx::x11::request_size(native as *mut c_void, win) };
        if let Err(e) = crate::window::present(&mut c.gl, w, || size.reply()) {
            report_once(&format!("eglSwapBuffers: present failed: {e}"));
        }
    });
}
