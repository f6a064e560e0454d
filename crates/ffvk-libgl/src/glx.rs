//! GLX 1.4 on X11: one RGBA8/depth-24/stencil-8 double-buffered visual (the screen's 24-bit
//! TrueColor visual), contexts made at their first glXMakeCurrent on a window, and
//! glXSwapBuffers presenting through a Vulkan swapchain on the program's own window
//! (resizes rebuild the swapchain and the default framebuffer).
//!
//! Not implemented: shared display lists between contexts, pixmaps and pbuffers, colour
//! index visuals, multisample visuals, swap intervals other than
//! vsync (requests are accepted and reported). Contexts are per thread, as with EGL.

use std::ffi::{c_char, c_int, c_void};

use crate::current::{destroy, report_once, with_registry, Ctx, Slot};

mod entry;
mod x11;

pub use entry::procs;

/// GLX tokens (glx.h).
mod tok {
    pub const USE_GL: i32 = 1;
    pub const BUFFER_SIZE: i32 = 2;
    pub const LEVEL: i32 = 3;
    pub const RGBA: i32 = 4;
    pub const DOUBLEBUFFER: i32 = 5;
    pub const STEREO: i32 = 6;
    pub const AUX_BUFFERS: i32 = 7;
    pub const RED_SIZE: i32 = 8;
    pub const GREEN_SIZE: i32 = 9;
    pub const BLUE_SIZE: i32 = 10;
    pub const ALPHA_SIZE: i32 = 11;
    pub const DEPTH_SIZE: i32 = 12;
    pub const STENCIL_SIZE: i32 = 13;
    pub const ACCUM_RED_SIZE: i32 = 14;
    pub const ACCUM_ALPHA_SIZE: i32 = 17;
    pub const BAD_ATTRIBUTE: i32 = 2;
    pub const X_VISUAL_TYPE: i32 = 0x22;
    pub const TRUE_COLOR: i32 = 0x8002;
    pub const DRAWABLE_TYPE: i32 = 0x8010;
    pub const RENDER_TYPE: i32 = 0x8011;
    pub const X_RENDERABLE: i32 = 0x8012;
    pub const FBCONFIG_ID: i32 = 0x8013;
    pub const VISUAL_ID: i32 = 0x800B;
    pub const WINDOW_BIT: i32 = 1;
    pub const RGBA_BIT: i32 = 1;
    pub const SAMPLE_BUFFERS: i32 = 100000;
    pub const SAMPLES: i32 = 100001;
    pub const VENDOR: i32 = 1;
    pub const VERSION: i32 = 2;
    pub const EXTENSIONS: i32 = 3;
}

/// Attribute-list entries (`old_style`: glXChooseVisual's lists, where boolean tokens
/// have no value).
unsafe fn attribs(p: *const c_int, old_style: bool) -> Vec<(i32, i32)> {
    let mut out = Vec::new();
    let mut i = 0;
    while !p.is_null() && out.len() < 128 {
        // SAFETY: GLX's contract: the list ends with None (0); nothing past it is read.
        let k = unsafe { *p.add(i) };
        if k == 0 {
            break;
        }
        let boolean = old_style && matches!(k, tok::USE_GL | tok::RGBA | tok::DOUBLEBUFFER | tok::STEREO);
        // SAFETY: as above: a valued token is followed by its value.
        let v = if boolean { 1 } else { unsafe { *p.add(i + 1) } };
        i += if boolean { 1 } else { 2 };
        out.push((k, v));
    }
    out
}

/// The one configuration's value of `attrib`.
fn config_value(attrib: i32) -> Option<i32> {
    use tok::*;
    Some(match attrib {
        USE_GL | RGBA | DOUBLEBUFFER | X_RENDERABLE => 1,
        BUFFER_SIZE => 32,
        RED_SIZE | GREEN_SIZE | BLUE_SIZE | ALPHA_SIZE => 8,
        DEPTH_SIZE => 24,
        STENCIL_SIZE => 8,
        LEVEL | STEREO | AUX_BUFFERS | SAMPLE_BUFFERS | SAMPLES => 0,
        // 16 bits per channel, as Mesa's visuals with an accumulation buffer.
        ACCUM_RED_SIZE..=ACCUM_ALPHA_SIZE => ffvk_gl::accum::ACCUM_BITS as i32,
        X_VISUAL_TYPE => TRUE_COLOR,
        DRAWABLE_TYPE => WINDOW_BIT,
        RENDER_TYPE => RGBA_BIT,
        FBCONFIG_ID => 1,
        _ => return None,
    })
}

/// Whether the one configuration satisfies a request (minimum sizes, exact booleans).
fn satisfies(list: &[(i32, i32)], old_style: bool) -> bool {
    use tok::*;
    let rgba = !old_style || list.iter().any(|&(k, _)| k == RGBA);
    rgba && list.iter().all(|&(k, v)| match k {
        RED_SIZE | GREEN_SIZE | BLUE_SIZE | ALPHA_SIZE => v <= 8,
        DEPTH_SIZE => v <= 24,
        BUFFER_SIZE => v <= 32,
        STENCIL_SIZE => v <= 8,
        STEREO | SAMPLE_BUFFERS | SAMPLES | AUX_BUFFERS => v <= 0,
        ACCUM_RED_SIZE..=ACCUM_ALPHA_SIZE => v <= ffvk_gl::accum::ACCUM_BITS as i32,
        DRAWABLE_TYPE => v == -1 || v & !WINDOW_BIT == 0,
        RENDER_TYPE => v == -1 || v & RGBA_BIT != 0,
        DOUBLEBUFFER if !old_style => v != 0 || v == -1,
        _ => true,
    })
}

/// A new pending context (made at its first glXMakeCurrent).
fn new_context(share: *mut c_void) -> *mut c_void {
    if !share.is_null() {
        report_once("glXCreateContext: sharing display lists/textures between contexts is not supported");
        return std::ptr::null_mut();
    }
    with_registry(|r| {
        let id = r.handle();
        r.contexts.insert(id, Slot::Pending);
        id as *mut c_void
    })
}

/// glXMakeCurrent's work.
unsafe fn make_current(dpy: *mut c_void, drawable: std::ffi::c_ulong, ctx: *mut c_void) -> c_int {
    with_registry(|r| {
        if ctx.is_null() {
            r.current = None;
            r.glx_drawable = (0, 0);
            return 1;
        }
        let id = ctx as usize;
        match r.contexts.get_mut(&id) {
            None => {
                report_once("glXMakeCurrent: unknown context");
                return 0;
            }
            Some(slot @ Slot::Pending) => {
                if drawable == 0 {
                    report_once("glXMakeCurrent: a context without a drawable is not supported");
                    return 0;
                }
                // SAFETY: GLX's contract: a live display and a window on it.
                let (w, h) = unsafe { x11::size(dpy, drawable) }.unwrap_or((1, 1));
                // SAFETY: as above; the window outlives its current context (GLX's rule).
                match unsafe { crate::window::create(dpy, drawable, w.max(1), h.max(1)) } {
                    Ok((gl, win)) => *slot = Slot::Live(Box::new(Ctx::from_parts(gl, (w, h), Some(win)))),
                    Err(e) => {
                        report_once(&format!("glXMakeCurrent: cannot create the Vulkan context: {e}"));
                        return 0;
                    }
                }
            }
            Some(Slot::Live(c)) => {
                if c.window.as_ref().is_some_and(|w| w.drawable != drawable) {
                    report_once("glXMakeCurrent: a context keeps presenting to its first window");
                }
            }
        }
        r.current = Some(id);
        r.glx_drawable = (drawable, dpy as usize);
        1
    })
}

/// glXSwapBuffers' work.
fn swap(dpy: *mut c_void, drawable: std::ffi::c_ulong) {
    crate::current::with_ctx("glXSwapBuffers", (), |c| {
        let Some(win) = c.window.as_mut().filter(|w| w.drawable == drawable) else {
            return report_once("glXSwapBuffers: the drawable is not the current context's window");
        };
        // SAFETY: GLX's contract: a live display. The reply is collected after the
        // present (which waits for the GPU anyway), so the round trip costs no time.
        let size = unsafe { x11::request_size(dpy, drawable) };
        crate::report::frame();
        if let Err(e) = crate::window::present(&mut c.gl, win, || size.reply()) {
            report_once(&format!("glXSwapBuffers: present failed: {e}"));
        }
    });
}

fn destroy_context(ctx: *mut c_void) {
    let slot = with_registry(|r| {
        if r.current == Some(ctx as usize) {
            r.current = None;
        }
        r.contexts.remove(&(ctx as usize))
    });
    if let Some(Slot::Live(c)) = slot {
        destroy(*c);
    }
}

/// glXGetProcAddress' work.
unsafe fn proc_address(name: *const c_char) -> *const c_void {
    // SAFETY: GLX's contract: a NUL-terminated name.
    unsafe { crate::procs::lookup_c(name) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn visual_requests() {
        let list = [tok::RGBA, tok::DEPTH_SIZE, 16, tok::DOUBLEBUFFER, 0];
        // SAFETY: a None-terminated list.
        let parsed = unsafe { attribs(list.as_ptr(), true) };
        assert_eq!(parsed, vec![(tok::RGBA, 1), (tok::DEPTH_SIZE, 16), (tok::DOUBLEBUFFER, 1)]);
        assert!(satisfies(&parsed, true));
        assert!(!satisfies(&[(tok::DEPTH_SIZE, 16)], true), "colour index visuals are not offered");
        assert!(satisfies(&[(tok::RGBA, 1), (tok::STENCIL_SIZE, 8)], true));
        assert!(!satisfies(&[(tok::RGBA, 1), (tok::STENCIL_SIZE, 16)], true));
        assert_eq!(config_value(tok::DEPTH_SIZE), Some(24));
        // The accumulation buffer of Mesa's visuals: 16 bits per channel.
        assert!(satisfies(&[(tok::RGBA, 1), (tok::ACCUM_RED_SIZE, 16), (tok::ACCUM_ALPHA_SIZE, 8)], true));
        assert!(!satisfies(&[(tok::RGBA, 1), (tok::ACCUM_RED_SIZE, 32)], true));
        assert_eq!(config_value(tok::ACCUM_RED_SIZE + 1), Some(16));
    }
}
