//! Learning that a plain X window is gone (XDestroyWindow), so that the framebuffers
//! contexts parked for it are freed then and not when the contexts go.
//!
//! GLX tells a library nothing when a program destroys a window it never wrapped in a
//! GLXWindow. Mesa's DRI drivers notice at the next use (an X error of their geometry
//! query at glXMakeCurrent or glXSwapBuffers). ffvk instead selects StructureNotify on each
//! window a context is made current on, through a connection of its own (event masks are
//! per client: the program's own selection is untouched), and reads the DestroyNotify
//! events already arrived — a non-blocking read, no round trip — when a context is made
//! current. A window destroyed while a context still draws into it is remembered until that
//! context has moved on (its framebuffer is parked then, and freed).

use std::cell::RefCell;
use std::collections::{HashMap, HashSet};
use std::ffi::{c_char, c_int, c_ulong, c_void, CString};

type Conn = *mut c_void;

/// `xcb_void_cookie_t`.
#[repr(C)]
#[derive(Clone, Copy)]
struct Cookie {
    _sequence: u32,
}

/// The XCB calls the watch makes, from the system's libxcb.
struct Xcb {
    connect: unsafe extern "C" fn(*const c_char, *mut c_int) -> Conn,
    has_error: unsafe extern "C" fn(Conn) -> c_int,
    change_window_attributes: unsafe extern "C" fn(Conn, u32, u32, *const u32) -> Cookie,
    poll_for_event: unsafe extern "C" fn(Conn) -> *mut u8,
    flush: unsafe extern "C" fn(Conn) -> c_int,
    _lib: libloading::Library,
}

extern "C" {
    fn free(p: *mut c_void);
}

/// XCB_CW_EVENT_MASK, XCB_EVENT_MASK_STRUCTURE_NOTIFY, XCB_DESTROY_NOTIFY.
const CW_EVENT_MASK: u32 = 1 << 11;
const STRUCTURE_NOTIFY: u32 = 1 << 17;
const DESTROY_NOTIFY: u8 = 17;
/// The X errors that say a window is not there (BadWindow, BadDrawable).
const BAD_WINDOW: u8 = 3;
const BAD_DRAWABLE: u8 = 9;

fn load() -> Option<Xcb> {
    // SAFETY: libxcb's initialisers are safe to run; the symbols are looked up with the
    // types of xcb.h (a void cookie is a struct of one unsigned int, passed by value).
    unsafe {
        let lib = libloading::Library::new("libxcb.so.1").ok()?;
        Some(Xcb {
            connect: *lib.get(b"xcb_connect\0").ok()?,
            has_error: *lib.get(b"xcb_connection_has_error\0").ok()?,
            change_window_attributes: *lib.get(b"xcb_change_window_attributes\0").ok()?,
            poll_for_event: *lib.get(b"xcb_poll_for_event\0").ok()?,
            flush: *lib.get(b"xcb_flush\0").ok()?,
            _lib: lib,
        })
    }
}

/// The watch of this thread (GLX's current-context state is per thread too).
#[derive(Default)]
struct Watch {
    x: Option<Xcb>,
    /// One connection per display name (never closed: the process's few displays).
    conns: HashMap<CString, Conn>,
    /// Windows whose destruction is watched.
    watched: HashSet<u32>,
    /// Windows destroyed while a context still drew into them.
    dead: HashSet<c_ulong>,
}

thread_local! {
    static WATCH: RefCell<Watch> = RefCell::new(Watch::default());
}

impl Watch {
    /// The connection to the display named `name` (None: libxcb or the display missing).
    fn conn(&mut self, name: CString) -> Option<(&Xcb, Conn)> {
        if self.x.is_none() {
            self.x = Some(load()?);
        }
        let x = self.x.as_ref()?;
        let conn = match self.conns.get(&name) {
            Some(&c) => c,
            None => {
                let mut screen = 0;
                // SAFETY: a NUL-terminated display name; the connection is checked and
                // kept for the thread's life.
                let c = unsafe { (x.connect)(name.as_ptr(), &mut screen) };
                // SAFETY: xcb_connect never returns NULL (an error connection instead).
                if c.is_null() || unsafe { (x.has_error)(c) } != 0 {
                    return None;
                }
                self.conns.insert(name, c);
                c
            }
        };
        Some((x, conn))
    }

    /// The windows destroyed since the last call, from the events already arrived.
    fn destroyed(&mut self) -> Vec<c_ulong> {
        let Some(x) = self.x.as_ref() else { return Vec::new() };
        let mut gone = Vec::new();
        for &conn in self.conns.values() {
            loop {
                // SAFETY: a live connection; the event (32 bytes, malloc'd by XCB) is read
                // at the offsets of xcb_destroy_notify_event_t / xcb_generic_error_t and freed.
                let e = unsafe { (x.poll_for_event)(conn) };
                if e.is_null() {
                    break;
                }
                // SAFETY: as above.
                let (kind, code, window) = unsafe {
                    let word = |at: usize| u32::from_ne_bytes(std::ptr::read_unaligned(e.add(at).cast::<[u8; 4]>()));
                    let r = (*e & 0x7f, *e.add(1), if *e == 0 { word(4) } else { word(8) });
                    free(e.cast());
                    r
                };
                let error_gone = kind == 0 && (code == BAD_WINDOW || code == BAD_DRAWABLE);
                if (kind == DESTROY_NOTIFY || error_gone) && self.watched.remove(&window) {
                    gone.push(window as c_ulong);
                }
            }
        }
        gone
    }
}

/// Watches plain window `window` of `dpy` for its destruction (a no-op when it is watched).
///
/// # Safety
/// `dpy` is a live `Display*`.
pub(crate) unsafe fn watch(dpy: *mut c_void, window: c_ulong) {
    let Ok(id) = u32::try_from(window) else { return };
    WATCH.with(|w| {
        let mut w = w.borrow_mut();
        w.dead.remove(&window);
        if w.watched.contains(&id) {
            return;
        }
        // SAFETY: the caller's contract.
        let Some(name) = (unsafe { super::x11::display_name(dpy) }) else { return };
        let Some((x, conn)) = w.conn(name) else { return };
        let mask = [STRUCTURE_NOTIFY];
        // SAFETY: a live connection; one value for the one bit of the value mask. An
        // error (the window already gone) arrives as an event, read by `destroyed`.
        unsafe {
            (x.change_window_attributes)(conn, id, CW_EVENT_MASK, mask.as_ptr());
            (x.flush)(conn);
        }
        w.watched.insert(id);
    });
}

/// Frees what contexts keep for destroyed windows: called when a context was made current
/// (on the thread whose registry holds them). `forget(w)` frees window `w`'s parked
/// framebuffers and says whether a context still draws into it (then `w` is forgotten
/// again at later calls, once that context has moved on).
pub(crate) fn collect(mut forget: impl FnMut(c_ulong) -> bool) {
    WATCH.with(|w| {
        let mut w = w.borrow_mut();
        let gone = w.destroyed();
        w.dead.extend(gone);
        let dead: Vec<c_ulong> = w.dead.iter().copied().collect();
        for d in dead {
            if !forget(d) {
                w.dead.remove(&d);
            }
        }
    });
}
