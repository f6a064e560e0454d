//! A live context made current on another drawable (glXMakeCurrent / glXMakeContextCurrent
//! / eglMakeCurrent with a drawable or surface other than the one it renders to): the default framebuffer follows the
//! new drawable — its size, its config's stencil buffer (or none), and where swaps,
//! glFlush (pixmaps) and glFinish deliver it.
//!
//! One default framebuffer per context (share group): the old drawable's back buffer is
//! not kept (GLX leaves it undefined after a swap; a program that draws each frame from
//! a clear sees no difference). A window needs the host present (CPU devices); a context
//! on a GPU keeps its first drawable (reported).

use std::ffi::{c_ulong, c_void};

use super::{x11, Offscreen};
use crate::current::Ctx;

/// Moves `c` to `drawable` (`offscreen`: a pbuffer or GLX pixmap; `stencil`: whether its
/// config has a stencil buffer). False when it cannot.
///
/// # Safety
/// `dpy` is a live `Display*` and `drawable` a drawable on it, outliving the context's use.
pub(crate) unsafe fn move_to(
    c: &mut Ctx,
    dpy: *mut c_void,
    drawable: c_ulong,
    offscreen: Option<Offscreen>,
    stencil: bool,
) -> bool {
    let (size, window, pixmap) = match offscreen {
        Some(o) => ((o.size.0.max(1), o.size.1.max(1)), None, o.pixmap.map(|p| (dpy as usize, p))),
        None => {
            // SAFETY: the caller's contract.
            let Some(size) = (unsafe { x11::size(dpy, drawable) }) else { return false };
            // SAFETY: the caller's contract.
            let Some(win) = (unsafe { crate::window::attach(&c.gl, dpy, drawable) }) else { return false };
            ((size.0.max(1), size.1.max(1)), Some(win), None)
        }
    };
    // What the old drawable is owed: a pixmap its rendering, a window its swapped frames.
    c.update_pixmap();
    c.settle_window();
    if let Err(e) = refit(c, size, stencil) {
        crate::current::report_once(&format!("make-current: a framebuffer for the new drawable: {e}"));
        return false;
    }
    c.window = window;
    c.pixmap = pixmap;
    c.gl.backend_mut().set_single_buffered(pixmap.is_some());
    c.drawable = drawable;
    c.size = size;
    true
}

/// Gives `c` a default framebuffer of `size` with a stencil buffer or without one (a new
/// drawable's or surface's config); nothing happens when it has that one already.
pub(crate) fn refit(c: &mut Ctx, size: (u32, u32), stencil: bool) -> Result<(), String> {
    // Commands recorded so far draw into the old framebuffer, before it is replaced.
    c.gl.flush_commands();
    c.gl.backend_mut().refit_framebuffer(size.0, size.1, stencil).map_err(|e| e.to_string())?;
    c.size = size;
    Ok(())
}
