//! EGL 1.5 for headless programs: the surfaceless platform (and EGL_DEFAULT_DISPLAY),
//! one RGBA8/depth-24 config, pbuffer surfaces, desktop-GL contexts.
//!
//! Handles are small integers cast to pointers; objects live in the calling thread's
//! [`crate::current::Registry`]. Each context is one `ffvk::Context` with its own Vulkan
//! device, made at its first eglMakeCurrent (when the default framebuffer's size is known:
//! the draw surface's, or 1×1 for a surfaceless context, whose program renders to FBOs).

use std::ffi::{c_char, c_void};

use crate::current::{destroy, report_once, with_registry, Ctx, Registry, Slot, SurfaceInfo};

mod consts;
mod query;
mod window;

pub use consts::*;
pub use query::{context_refusal, procs as query_procs};

/// The one display (any native display maps to it).
pub const DISPLAY: usize = 1;
/// The config with an 8-bit stencil buffer.
pub const CONFIG: usize = 1;
/// The config without a stencil buffer (GL_STENCIL_BITS 0, a stencil-less depth buffer).
pub const CONFIG_NO_STENCIL: usize = 2;

/// Whether `config` is one of ffvk's EGLConfigs.
fn is_config(config: Handle) -> bool {
    matches!(config as usize, CONFIG | CONFIG_NO_STENCIL)
}

type Handle = *mut c_void;

fn h(v: usize) -> Handle {
    v as Handle
}

/// Sets the thread's EGL error and returns `ret`.
fn fail<T>(r: &mut Registry, e: i32, ret: T) -> T {
    r.egl_error = e;
    ret
}

/// Attribute list → (name, value) pairs up to EGL_NONE.
unsafe fn attribs<T: Copy + Into<i64>>(p: *const T) -> Vec<(i64, i64)> {
    let mut out = Vec::new();
    if p.is_null() {
        return out;
    }
    for i in (0..).step_by(2) {
        // SAFETY: EGL's contract: the list is terminated by EGL_NONE, so each pair read
        // before the terminator is inside it.
        let (k, v) = unsafe { ((*p.add(i)).into(), (*p.add(i + 1)).into()) };
        if k == i64::from(NONE) || out.len() > 256 {
            break;
        }
        out.push((k, v));
    }
    out
}

fn display_ok(r: &mut Registry, dpy: Handle) -> bool {
    if dpy as usize != DISPLAY {
        return fail(r, BAD_DISPLAY, false);
    }
    true
}

/// EGL entry point: a native display other than EGL_DEFAULT_DISPLAY is an Xlib
/// `Display*` (as in Mesa's X11 builds), kept for window surfaces.
#[no_mangle]
pub extern "C" fn eglGetDisplay(native: Handle) -> Handle {
    if !native.is_null() {
        with_registry(|r| r.egl_native_display = native as usize);
    }
    h(DISPLAY)
}

/// EGL entry point: the surfaceless (Mesa), X11 and default platforms.
#[no_mangle]
pub unsafe extern "C" fn eglGetPlatformDisplay(platform: u32, native: Handle, _attribs: *const isize) -> Handle {
    if platform == PLATFORM_SURFACELESS_MESA {
        return h(DISPLAY);
    }
    if platform == PLATFORM_X11 && !native.is_null() {
        return eglGetDisplay(native);
    }
    report_once(&format!("eglGetPlatformDisplay: platform 0x{platform:04X} is not supported (only surfaceless)"));
    with_registry(|r| fail(r, BAD_PARAMETER, std::ptr::null_mut()))
}

/// EGL entry point (EXT form).
#[no_mangle]
pub unsafe extern "C" fn eglGetPlatformDisplayEXT(platform: u32, native: Handle, _attribs: *const i32) -> Handle {
    // SAFETY: the attribute list is not read.
    unsafe { eglGetPlatformDisplay(platform, native, std::ptr::null()) }
}

/// EGL entry point.
#[no_mangle]
pub unsafe extern "C" fn eglInitialize(dpy: Handle, major: *mut i32, minor: *mut i32) -> u32 {
    with_registry(|r| {
        if !display_ok(r, dpy) {
            return FALSE;
        }
        // SAFETY: NULL or room for one EGLint each.
        unsafe {
            crate::ffi::write(major, &[1]);
            crate::ffi::write(minor, &[5]);
        }
        r.egl_error = SUCCESS;
        TRUE
    })
}

/// EGL entry point: destroys every context and surface of this thread.
#[no_mangle]
pub extern "C" fn eglTerminate(dpy: Handle) -> u32 {
    let live = with_registry(|r| {
        if !display_ok(r, dpy) {
            return None;
        }
        r.current = None;
        r.surfaces.clear();
        r.egl_windows.clear();
        Some(std::mem::take(&mut r.contexts))
    });
    match live {
        None => FALSE,
        Some(all) => {
            for slot in all.into_values() {
                if let Slot::Live(c) = slot {
                    destroy(*c);
                }
            }
            TRUE
        }
    }
}

/// EGL entry point: two configs, RGBA8 + depth 24 without stencil and with stencil 8
/// (EGL's order: fewer stencil bits first), pbuffer and window, desktop GL.
#[no_mangle]
pub unsafe extern "C" fn eglChooseConfig(
    dpy: Handle,
    list: *const i32,
    out: *mut Handle,
    size: i32,
    n: *mut i32,
) -> u32 {
    // SAFETY: EGL's contract (EGL_NONE-terminated or NULL).
    let wanted = unsafe { attribs(list) };
    with_registry(|r| {
        if !display_ok(r, dpy) {
            return FALSE;
        }
        if n.is_null() {
            return fail(r, BAD_PARAMETER, FALSE);
        }
        let fits: Vec<Handle> = [CONFIG_NO_STENCIL, CONFIG]
            .into_iter()
            .filter(|&id| wanted.iter().all(|&(k, v)| query::config_satisfies(k as i32, v as i32, id)))
            .map(h)
            .collect();
        let found = fits.len() as i32;
        let written = if out.is_null() { found } else { found.min(size.max(0)) };
        // SAFETY: `n` has room for one EGLint; `out` (when not NULL) for `size` configs.
        unsafe {
            crate::ffi::write(n, &[written]);
            if !out.is_null() {
                crate::ffi::write(out, &fits[..written as usize]);
            }
        }
        TRUE
    })
}

/// EGL entry point.
#[no_mangle]
pub unsafe extern "C" fn eglGetConfigs(dpy: Handle, out: *mut Handle, size: i32, n: *mut i32) -> u32 {
    // SAFETY: forwarded with an empty attribute list.
    unsafe { eglChooseConfig(dpy, std::ptr::null(), out, size, n) }
}

/// EGL entry point: only desktop GL.
#[no_mangle]
pub extern "C" fn eglBindAPI(api: u32) -> u32 {
    with_registry(|r| {
        if api == OPENGL_API {
            r.api_gl = true;
            TRUE
        } else {
            report_once(&format!("eglBindAPI(0x{api:04X}): only EGL_OPENGL_API is supported"));
            fail(r, BAD_PARAMETER, FALSE)
        }
    })
}

/// EGL entry point.
#[no_mangle]
pub extern "C" fn eglQueryAPI() -> u32 {
    with_registry(|r| if r.api_gl { OPENGL_API } else { OPENGL_ES_API })
}

/// EGL entry point: a compatibility context of GL ≤ 2.1 (ffvk reports 1.3 in GL_VERSION).
#[no_mangle]
pub unsafe extern "C" fn eglCreateContext(dpy: Handle, config: Handle, share: Handle, list: *const i32) -> Handle {
    // SAFETY: EGL's contract (EGL_NONE-terminated or NULL).
    let asked = unsafe { attribs(list) };
    with_registry(|r| {
        let none = std::ptr::null_mut();
        if !display_ok(r, dpy) {
            return none;
        }
        if !is_config(config) {
            return fail(r, BAD_CONFIG, none);
        }
        if !r.api_gl {
            report_once("eglCreateContext: the bound API is OpenGL ES; ffvk is desktop GL only (call eglBindAPI(EGL_OPENGL_API))");
            return fail(r, BAD_MATCH, none);
        }
        if let Some(why) = context_refusal(&asked) {
            report_once(&format!("eglCreateContext: {why}"));
            return fail(r, BAD_MATCH, none);
        }
        let Some(id) = r.new_context(share as usize) else { return fail(r, BAD_CONTEXT, none) };
        r.stencil.insert(id, config as usize != CONFIG_NO_STENCIL);
        r.egl_error = SUCCESS;
        h(id)
    })
}

/// EGL entry point.
#[no_mangle]
pub unsafe extern "C" fn eglCreatePbufferSurface(dpy: Handle, config: Handle, list: *const i32) -> Handle {
    // SAFETY: EGL's contract (EGL_NONE-terminated or NULL).
    let asked = unsafe { attribs(list) };
    with_registry(|r| {
        if !display_ok(r, dpy) {
            return std::ptr::null_mut();
        }
        if !is_config(config) {
            return fail(r, BAD_CONFIG, std::ptr::null_mut());
        }
        let get = |k: i32| asked.iter().find(|a| a.0 == i64::from(k)).map_or(0, |a| a.1);
        let (w, hh) = (get(WIDTH), get(HEIGHT));
        if w < 0 || hh < 0 || w > 16384 || hh > 16384 {
            return fail(r, BAD_PARAMETER, std::ptr::null_mut());
        }
        let id = r.handle();
        r.surfaces.insert(id, (w as u32, hh as u32));
        r.surface_info.insert(id, SurfaceInfo { config: config as usize, largest: Some(get(LARGEST_PBUFFER) != 0) });
        h(id)
    })
}

/// EGL entry point: surfaceless (draw = EGL_NO_SURFACE), pbuffer or window surface.
#[no_mangle]
pub extern "C" fn eglMakeCurrent(dpy: Handle, draw: Handle, read: Handle, ctx: Handle) -> u32 {
    with_registry(|r| {
        if !display_ok(r, dpy) {
            return FALSE;
        }
        if ctx.is_null() {
            r.current = None;
            r.egl_current_surfaces = (0, 0);
            return TRUE;
        }
        // EGL 1.5 section 3.7.3: reads from `read`, draws to `draw`: both surfaces or neither.
        if draw.is_null() != read.is_null() {
            return fail(r, BAD_MATCH, FALSE);
        }
        if !read.is_null() && !r.surfaces.contains_key(&(read as usize)) {
            return fail(r, BAD_SURFACE, FALSE);
        }
        let surface = draw as usize;
        let size = if draw.is_null() { Some((1, 1)) } else { r.surfaces.get(&surface).copied() };
        let Some((w, hh)) = size else { return fail(r, BAD_SURFACE, FALSE) };
        let window = r.egl_windows.get(&surface).copied();
        let id = ctx as usize;
        let host = r.root(id);
        // The surface's config decides the framebuffer (surfaceless: the context's).
        let stencil = match r.surface_info.get(&surface) {
            Some(s) => s.config != CONFIG_NO_STENCIL,
            None => r.stencil.get(&id).copied().unwrap_or(true),
        };
        if matches!(r.contexts.get(&host), Some(Slot::Pending)) {
            let made = match window {
                Some(win) => window::make_context(r, win, (w, hh), stencil),
                None => Ctx::with_stencil(w.max(1), hh.max(1), stencil).map_err(|e| e.to_string()),
            };
            match made {
                Ok(mut c) => {
                    c.occupant = host;
                    // A pbuffer's framebuffer is known by its surface handle (windows by
                    // their XID; handles are far below X's client XID ranges).
                    if window.is_none() {
                        c.drawable = surface as std::ffi::c_ulong;
                    }
                    r.contexts.insert(host, Slot::Live(Box::new(c)));
                }
                Err(e) => {
                    report_once(&format!("eglMakeCurrent: cannot create the Vulkan context: {e}"));
                    return fail(r, BAD_ALLOC, FALSE);
                }
            }
        }
        let read_bound = match r.contexts.get_mut(&host) {
            Some(Slot::Live(c)) => {
                // The default framebuffer follows the surface (its size, its config's
                // stencil, where swaps go), as GLX's (`glx::rebind`).
                let native = r.egl_native_display as *mut c_void;
                let pbuffer = crate::glx::Offscreen { size: (w, hh), pixmap: None };
                let key = surface as std::ffi::c_ulong;
                let moved = match window {
                    Some(win) if c.drawable == win => true,
                    // SAFETY: EGL's contract: the native display and the window outlive the
                    // surface.
                    Some(win) => unsafe { crate::glx::rebind::move_to(c, native, win, None, stencil) },
                    None if draw.is_null() || c.drawable == key => true,
                    // SAFETY: a pbuffer: the display is not used.
                    None => unsafe { crate::glx::rebind::move_to(c, native, key, Some(pbuffer), stencil) },
                };
                if !moved {
                    report_once(
                        "eglMakeCurrent: a context on a GPU (share group) keeps presenting to its first window",
                    );
                }
                let read_key = r.egl_windows.get(&(read as usize)).copied().unwrap_or(read as std::ffi::c_ulong);
                let bound = crate::glx::rebind::bind_read(c, Some(read_key));
                c.switch_to(id);
                bound
            }
            _ => return fail(r, BAD_CONTEXT, FALSE),
        };
        r.current = Some(id);
        if !read_bound {
            report_once(
                "eglMakeCurrent: the read surface was never drawn by this context's share group, ffvk holds \
                 no pixels of it (draw into it first; reads stay on the draw surface)",
            );
            r.egl_current_surfaces = (surface, surface);
            return fail(r, BAD_MATCH, FALSE);
        }
        r.egl_current_surfaces = (surface, read as usize);
        r.egl_error = SUCCESS;
        TRUE
    })
}

/// EGL entry point: presents a window surface; pbuffers are single-buffered, so this
/// flushes them.
#[no_mangle]
pub extern "C" fn eglSwapBuffers(dpy: Handle, surface: Handle) -> u32 {
    let (ok, window, native) =
        with_registry(|r| (display_ok(r, dpy), r.egl_windows.get(&(surface as usize)).copied(), r.egl_native_display));
    if ok {
        match window {
            Some(win) => window::swap(native, win),
            None => crate::current::with_ctx("eglSwapBuffers", (), |c| ffvk::Gl::flush(&mut c.gl)),
        }
        crate::report::frame();
    }
    u32::from(ok)
}

/// EGL entry point.
#[no_mangle]
pub extern "C" fn eglDestroyContext(dpy: Handle, ctx: Handle) -> u32 {
    let slot = with_registry(|r| {
        if !display_ok(r, dpy) {
            return Err(());
        }
        if !r.contexts.contains_key(&(ctx as usize)) {
            r.egl_error = BAD_CONTEXT;
            return Err(());
        }
        Ok(r.remove_context(ctx as usize))
    });
    match slot {
        Ok(Some(c)) => destroy(*c),
        Ok(None) => {}
        Err(()) => return FALSE,
    }
    TRUE
}

/// EGL entry point.
#[no_mangle]
pub extern "C" fn eglDestroySurface(dpy: Handle, surface: Handle) -> u32 {
    with_registry(|r| {
        if !display_ok(r, dpy) {
            return FALSE;
        }
        if let Some(win) = r.egl_windows.remove(&(surface as usize)) {
            r.forget_framebuffers(win);
        }
        r.forget_framebuffers(surface as std::ffi::c_ulong);
        r.surface_info.remove(&(surface as usize));
        match r.surfaces.remove(&(surface as *const () as usize)) {
            Some(_) => TRUE,
            None => fail(r, BAD_SURFACE, FALSE),
        }
    })
}

/// EGL entry point.
#[no_mangle]
pub extern "C" fn eglGetError() -> i32 {
    with_registry(|r| match std::mem::replace(&mut r.egl_error, SUCCESS) {
        0 => SUCCESS,
        e => e,
    })
}

/// EGL entry point: GL and EGL functions by name.
#[no_mangle]
pub unsafe extern "C" fn eglGetProcAddress(name: *const c_char) -> *const c_void {
    // SAFETY: EGL's contract: a NUL-terminated name.
    unsafe { crate::procs::lookup_c(name) }
}

/// This module's exports by name.
pub fn procs() -> Vec<(&'static str, usize)> {
    let own: Vec<(&'static str, usize)> = vec![
        ("eglGetDisplay", eglGetDisplay as *const () as usize),
        ("eglGetPlatformDisplay", eglGetPlatformDisplay as *const () as usize),
        ("eglGetPlatformDisplayEXT", eglGetPlatformDisplayEXT as *const () as usize),
        ("eglInitialize", eglInitialize as *const () as usize),
        ("eglTerminate", eglTerminate as *const () as usize),
        ("eglChooseConfig", eglChooseConfig as *const () as usize),
        ("eglGetConfigs", eglGetConfigs as *const () as usize),
        ("eglBindAPI", eglBindAPI as *const () as usize),
        ("eglQueryAPI", eglQueryAPI as *const () as usize),
        ("eglCreateContext", eglCreateContext as *const () as usize),
        ("eglCreatePbufferSurface", eglCreatePbufferSurface as *const () as usize),
        ("eglMakeCurrent", eglMakeCurrent as *const () as usize),
        ("eglSwapBuffers", eglSwapBuffers as *const () as usize),
        ("eglDestroyContext", eglDestroyContext as *const () as usize),
        ("eglDestroySurface", eglDestroySurface as *const () as usize),
        ("eglGetError", eglGetError as *const () as usize),
        ("eglGetProcAddress", eglGetProcAddress as *const () as usize),
    ];
    own.into_iter().chain(query_procs()).collect()
}
