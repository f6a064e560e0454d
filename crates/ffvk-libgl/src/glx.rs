//! GLX 1.4 on X11: RGBA8/depth-24 double-buffered visuals with and without stencil 8
//! (`config`: 24-bit TrueColor visuals of the screen), contexts made at their first glXMakeCurrent on a window, and
//! glXSwapBuffers presenting through a Vulkan swapchain on the program's own window
//! (resizes rebuild the swapchain and the default framebuffer).
//!
//! Shared contexts are one ffvk context per share group (`current::Slot::Shared`): lists,
//! textures and buffers shared, each context's own state swapped in at make-current.
//! Pbuffers and pixmaps are offscreen framebuffers (a pixmap's is written into the X
//! pixmap at glFlush/glFinish/glXWaitGL and when the context is released).
//!
//! Every GLX drawable has a config (`Registry::glx_configs`): the one given to
//! glXCreateWindow / glXCreatePixmap / glXCreatePbuffer, or for a plain X window the
//! config of the first context made current on it (what the X server's GLX does). The
//! default framebuffer follows the drawable's config (stencil buffer or none), also when
//! contexts of one share group with different configs take turns (`rebind`).
//!
//! A read drawable other than the draw drawable (glXMakeContextCurrent,
//! glXMakeCurrentReadSGI) serves the context's reads from its framebuffer, kept since the
//! group last drew it (`rebind::bind_read`).
//!
//! Not implemented: colour index visuals, multisample visuals, swap intervals other than
//! vsync (requests are accepted and reported), a read drawable the group never drew
//! (refused, reported), a context on a GPU moving to another window. Contexts are per thread, as with EGL.

use std::ffi::{c_char, c_int, c_void};

use crate::current::{destroy, report_once, with_registry, Ctx, Slot};
use drawable::{context_config, known_config};

mod config;
mod drawable;
mod entry;
pub(crate) mod rebind;
mod watch;
pub(crate) mod x11;
mod xfont;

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
    /// Window, pixmap and pbuffer drawables.
    pub const ALL_DRAWABLES: i32 = 7;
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

/// A new pending context (made at its first glXMakeCurrent) of GLX config `config`, in
/// `share`'s share group when not NULL (display lists, texture and buffer objects shared).
fn new_context(share: *mut c_void, config: usize) -> *mut c_void {
    let made = with_registry(|r| {
        let id = r.new_context(share as usize)?;
        r.stencil.insert(id, config::has_stencil(config));
        Some(id)
    });
    match made {
        Some(id) => id as *mut c_void,
        None => {
            report_once("glXCreateContext: the share context is not a context (GLXBadContext)");
            std::ptr::null_mut()
        }
    }
}

/// GLX pbuffers and pixmaps: XIDs at or above this are ffvk's own (X server XIDs have
/// their top three bits clear), so they never collide with a window's.
const OFFSCREEN_BASE: std::ffi::c_ulong = 0x4000_0000;

/// An offscreen GLX drawable: a pbuffer, or a GLX pixmap on an X pixmap.
#[derive(Clone, Copy, Debug)]
pub struct Offscreen {
    /// Size.
    pub size: (u32, u32),
    /// The X pixmap (pixmaps only) the rendering is written into.
    pub pixmap: Option<std::ffi::c_ulong>,
}

/// A new offscreen drawable's XID, of GLX config `config`.
fn new_offscreen(o: Offscreen, config: usize) -> std::ffi::c_ulong {
    with_registry(|r| {
        let id = OFFSCREEN_BASE + r.handle() as std::ffi::c_ulong;
        r.glx_offscreen.insert(id as usize, o);
        r.glx_configs.insert(id as usize, known_config(config));
        id
    })
}

/// glXCreateGLXPixmap / glXCreatePixmap: rendering goes to an offscreen framebuffer of
/// the pixmap's size, written into the pixmap at glFlush, glFinish and glXWaitGL.
///
/// # Safety
/// `dpy` is a live `Display*`.
unsafe fn create_pixmap(dpy: *mut c_void, pixmap: std::ffi::c_ulong, config: usize) -> std::ffi::c_ulong {
    // SAFETY: the caller's contract.
    match unsafe { x11::size(dpy, pixmap) } {
        Some((w, h)) if w > 0 && h > 0 => new_offscreen(Offscreen { size: (w, h), pixmap: Some(pixmap) }, config),
        _ => {
            report_once("glXCreateGLXPixmap: not a pixmap (BadPixmap)");
            0
        }
    }
}

/// glXCreatePbuffer: GLX_PBUFFER_WIDTH/HEIGHT (0x8041/0x8040), default 0×0.
fn create_pbuffer(list: &[(i32, i32)], config: usize) -> std::ffi::c_ulong {
    let get = |k: i32| list.iter().find(|a| a.0 == k).map_or(0, |a| a.1);
    let (w, h) = (get(0x8041), get(0x8040));
    if !(0..=16384).contains(&w) || !(0..=16384).contains(&h) {
        report_once("glXCreatePbuffer: size out of range (BadValue)");
        return 0;
    }
    new_offscreen(Offscreen { size: (w as u32, h as u32), pixmap: None }, config)
}

/// glXDestroyPbuffer / glXDestroyGLXPixmap / glXDestroyWindow: its framebuffers parked in
/// contexts go too.
fn destroy_drawable(drawable: std::ffi::c_ulong) {
    with_registry(|r| {
        r.glx_offscreen.remove(&(drawable as usize));
        r.glx_configs.remove(&(drawable as usize));
        r.forget_framebuffers(drawable);
    });
}

/// glXMakeCurrent / glXMakeContextCurrent's work (`name`): draws go to `drawable`, reads
/// come from `read` (GLX 1.3 §3.3.7).
unsafe fn make_current(
    name: &str,
    dpy: *mut c_void,
    drawable: std::ffi::c_ulong,
    read: std::ffi::c_ulong,
    ctx: *mut c_void,
) -> c_int {
    // SAFETY: the caller's contract.
    if unsafe { bind_draw(dpy, drawable, ctx) } == 0 {
        return 0;
    }
    if ctx.is_null() {
        return 1;
    }
    if !with_registry(|r| r.glx_offscreen.contains_key(&(drawable as usize))) {
        // SAFETY: the caller's contract: a live display.
        unsafe { watch::watch(dpy, drawable) };
    }
    // Windows the program destroyed since: their parked framebuffers go.
    with_registry(|r| {
        watch::collect(|w| {
            r.forget_framebuffers(w);
            r.glx_configs.remove(&(w as usize));
            r.draws_to(w)
        })
    });
    let read = if read == 0 { drawable } else { read };
    let bound = with_registry(|r| {
        r.glx_read = read;
        r.current_ctx().is_none_or(|c| rebind::bind_read(c, Some(read)))
    });
    if !bound {
        report_once(&format!(
            "{name}: the read drawable was never drawn by this context's share group, ffvk holds no \
             pixels of it (draw into it first; reads stay on the draw drawable)"
        ));
        with_registry(|r| r.glx_read = drawable);
        return 0;
    }
    1
}

/// Makes `ctx` current on draw drawable `drawable` (reads from it too).
unsafe fn bind_draw(dpy: *mut c_void, drawable: std::ffi::c_ulong, ctx: *mut c_void) -> c_int {
    // Releasing (or leaving) a context flushes it (GLX 1.4 §3.3.7): a pixmap gets its
    // rendering.
    if with_registry(|r| r.current) != Some(ctx as usize) || ctx.is_null() {
        crate::current::with_ctx_quiet(|c| c.update_pixmap());
    }
    with_registry(|r| {
        if ctx.is_null() {
            r.current = None;
            r.glx_drawable = (0, 0);
            r.glx_read = 0;
            return 1;
        }
        let id = ctx as usize;
        let host = r.root(id);
        let offscreen = r.glx_offscreen.get(&(drawable as usize)).copied();
        // The drawable's config decides its framebuffer; a plain X window takes the
        // config of the first context made current on it.
        let own = context_config(r, id);
        let stencil = config::has_stencil(if drawable == 0 {
            own
        } else {
            *r.glx_configs.entry(drawable as usize).or_insert(own)
        });
        match r.contexts.get_mut(&host) {
            None | Some(Slot::Shared(_)) => {
                report_once("glXMakeCurrent: unknown context");
                return 0;
            }
            Some(slot @ Slot::Pending) => {
                if drawable == 0 {
                    report_once("glXMakeCurrent: a context without a drawable is not supported");
                    return 0;
                }
                let made = if let Some(o) = offscreen {
                    let (w, h) = (o.size.0.max(1), o.size.1.max(1));
                    Ctx::with_stencil(w, h, stencil)
                        .map(|mut c| {
                            c.pixmap = o.pixmap.map(|p| (dpy as usize, p));
                            // A GLX pixmap is single-buffered: FRONT and BACK are its image.
                            c.gl.backend_mut().set_single_buffered(c.pixmap.is_some());
                            c
                        })
                        .map_err(|e| e.to_string())
                } else {
                    // SAFETY: GLX's contract: a live display and a window on it.
                    let (w, h) = unsafe { x11::size(dpy, drawable) }.unwrap_or((1, 1));
                    // SAFETY: as above; the window outlives its current context (GLX's rule).
                    unsafe { crate::window::create(dpy, drawable, (w.max(1), h.max(1)), stencil) }
                        .map(|(gl, win)| Ctx::from_parts(gl, (w, h), Some(win)))
                        .map_err(|e| e.to_string())
                };
                match made {
                    Ok(mut c) => {
                        c.drawable = drawable;
                        c.occupant = host;
                        *slot = Slot::Live(Box::new(c));
                    }
                    Err(e) => {
                        report_once(&format!("glXMakeCurrent: cannot create the Vulkan context: {e}"));
                        return 0;
                    }
                }
            }
            Some(Slot::Live(c)) => {
                let moves = c.drawable != drawable && drawable != 0;
                // SAFETY: GLX's contract: a live display and a drawable on it.
                if moves && !unsafe { rebind::move_to(c, dpy, drawable, offscreen, stencil) } {
                    report_once("glXMakeCurrent: a context on a GPU (share group) keeps rendering to its first window");
                }
            }
        }
        if let Some(Slot::Live(c)) = r.contexts.get_mut(&host) {
            c.switch_to(id);
        }
        r.current = Some(id);
        r.glx_drawable = (drawable, dpy as usize);
        1
    })
}

/// glXSwapBuffers' work (none for pbuffers and pixmaps: they are single-buffered).
fn swap(dpy: *mut c_void, drawable: std::ffi::c_ulong) {
    if with_registry(|r| r.glx_offscreen.contains_key(&(drawable as usize))) {
        return;
    }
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
    if with_registry(|r| r.current) == Some(ctx as usize) {
        crate::current::with_ctx_quiet(|c| c.update_pixmap());
    }
    if let Some(c) = with_registry(|r| r.remove_context(ctx as usize)) {
        destroy(*c);
    }
}

/// The size of a GLX drawable (offscreen ones from the registry).
///
/// # Safety
/// `dpy` is a live `Display*`.
unsafe fn drawable_size(dpy: *mut c_void, drawable: std::ffi::c_ulong) -> Option<(u32, u32)> {
    match with_registry(|r| r.glx_offscreen.get(&(drawable as usize)).copied()) {
        Some(o) => Some(o.size),
        // SAFETY: the caller's contract.
        None => unsafe { x11::size(dpy, drawable) },
    }
}

/// Writes bottom-first RGBA8 `rgba` of `w`×`h` into an X pixmap.
///
/// # Safety
/// `dpy` is a live `Display*` and `pixmap` a pixmap on it.
pub unsafe fn put_pixmap(dpy: *mut c_void, pixmap: std::ffi::c_ulong, w: u32, h: u32, rgba: &[u8]) {
    // SAFETY: the caller's contract.
    if !unsafe { x11::put_rgba(dpy, pixmap, w, h, rgba) } {
        report_once("GLX pixmap: XPutImage failed (the pixmap is not 24/32-bit TrueColor)");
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
        use config::{satisfies, value, STENCIL};
        let list = [tok::RGBA, tok::DEPTH_SIZE, 16, tok::DOUBLEBUFFER, 0];
        // SAFETY: a None-terminated list.
        let parsed = unsafe { attribs(list.as_ptr(), true) };
        assert_eq!(parsed, vec![(tok::RGBA, 1), (tok::DEPTH_SIZE, 16), (tok::DOUBLEBUFFER, 1)]);
        assert!(satisfies(&parsed, true, STENCIL));
        assert!(!satisfies(&[(tok::DEPTH_SIZE, 16)], true, STENCIL), "colour index visuals are not offered");
        assert!(satisfies(&[(tok::RGBA, 1), (tok::STENCIL_SIZE, 8)], true, STENCIL));
        assert!(!satisfies(&[(tok::RGBA, 1), (tok::STENCIL_SIZE, 16)], true, STENCIL));
        assert_eq!(value(tok::DEPTH_SIZE, STENCIL), Some(24));
        // The accumulation buffer of Mesa's visuals: 16 bits per channel.
        assert!(satisfies(&[(tok::RGBA, 1), (tok::ACCUM_RED_SIZE, 16), (tok::ACCUM_ALPHA_SIZE, 8)], true, STENCIL));
        assert!(!satisfies(&[(tok::RGBA, 1), (tok::ACCUM_RED_SIZE, 32)], true, STENCIL));
        assert_eq!(value(tok::ACCUM_RED_SIZE + 1, STENCIL), Some(16));
    }
}
