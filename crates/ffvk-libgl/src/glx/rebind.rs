//! A live context made current on another drawable (glXMakeCurrent / glXMakeContextCurrent
//! / eglMakeCurrent with a drawable or surface other than the one it renders to): the default framebuffer follows the
//! new drawable — its size, its config's stencil buffer (or none), and where swaps,
//! glFlush (pixmaps) and glFinish deliver it.
//!
//! The framebuffer of the drawable left is parked in the renderer (`switch_framebuffer`)
//! and taken back when the context returns, so each drawable keeps its pixels, as GLX
//! drawables keep their buffers; a parked framebuffer is also where reads come from while
//! it is the read drawable (`bind_read`). A window needs the host present (CPU devices); a
//! context on a GPU keeps its first drawable (reported).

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
    // Commands recorded so far draw into the old framebuffer, before it is parked.
    c.gl.flush_commands();
    let switched = c.gl.backend_mut().switch_framebuffer(c.drawable, drawable, size.0, size.1, stencil);
    if let Err(e) = switched {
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

/// Binds `read` as the drawable reads of the default framebuffer come from (None or the
/// draw drawable: the draw framebuffer; reads are clipped to the read drawable's size).
/// False when the context holds no framebuffer of `read` (its share group never drew it).
pub(crate) fn bind_read(c: &mut Ctx, read: Option<c_ulong>) -> bool {
    // Reads recorded so far come from the old read framebuffer.
    c.gl.flush_commands();
    let key = read.filter(|&r| r != c.drawable && r != 0);
    c.gl.backend_mut().read_from(key)
}
