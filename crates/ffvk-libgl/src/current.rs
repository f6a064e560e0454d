//! Per-thread EGL objects and the current context; the wrapper every GL export runs in.
//!
//! ffvk contexts hold Vulkan objects that stay on the thread that made them, so the
//! registry is thread-local: a context is usable on the thread that created it.

use std::cell::RefCell;
use std::collections::{HashMap, HashSet};
use std::hash::{BuildHasherDefault, Hasher};
use std::panic::{catch_unwind, AssertUnwindSafe};

use ffvk::{gl, Gl};
use ffvk_gl::pixels::PixelStore;

use crate::arrays::ClientArrays;

/// One live GL context: ffvk's context plus the C-side state the trait does not keep.
pub struct Ctx {
    /// The X window and swapchain of a GLX context (dropped before `gl`).
    pub window: Option<crate::window::Window>,
    /// ffvk's context (its own Vulkan device).
    pub gl: ffvk::Context,
    /// Client-array pointers, read at draw time.
    pub arrays: ClientArrays,
    /// GL_UNPACK_* state (to size the bytes behind a pixel pointer).
    pub unpack: PixelStore,
    /// GL_PACK_* state (to size glReadPixels' destination).
    pub pack: PixelStore,
    /// An error this layer recorded (stub, panic, NULL); returned before ffvk's own.
    pub error: u32,
    /// Live glMapBuffer copies per target (their addresses are the programs' mappings).
    pub maps: Vec<(u32, Vec<u8>)>,
    /// Default framebuffer size the context was created with.
    pub size: (u32, u32),
    /// The program's glSelectBuffer / glFeedbackBuffer memory.
    pub select: crate::exports::select::Pointers,
    messages: ffvk::MessageLog,
    /// This layer's client state saved by each glPushClientAttrib ffvk took.
    pub(crate) client_stack: Vec<crate::exports::SavedClient>,
    /// The GLX drawable the context was made for (0 for EGL).
    pub drawable: std::ffi::c_ulong,
    /// A GLX pixmap the context renders into: `(Display*, X pixmap)`; the framebuffer is
    /// written into it at glFlush, glFinish, glXWaitGL and when the context is released.
    pub pixmap: Option<(usize, std::ffi::c_ulong)>,
    /// Share groups: the context (handle) whose own state is live in `gl` and this layer.
    pub occupant: usize,
    /// The own state of the group's other contexts while they are not current.
    parked: Vec<(usize, Own)>,
}

/// A context's own state in a share group (GL's and this layer's C-side state).
struct Own {
    gl: ffvk_gl::share::PrivateState,
    arrays: ClientArrays,
    unpack: PixelStore,
    pack: PixelStore,
    error: u32,
    maps: Vec<(u32, Vec<u8>)>,
    select: crate::exports::select::Pointers,
    client_stack: Vec<crate::exports::SavedClient>,
}

impl Ctx {
    /// Creates a context with a default framebuffer of `w`×`h` (ffvk::Options from env).
    pub fn new(w: u32, h: u32) -> Result<Self, ffvk::Error> {
        Self::with_stencil(w, h, true)
    }

    /// As [`Ctx::new`], with a stencil buffer or without one (a config of no stencil bits).
    pub fn with_stencil(w: u32, h: u32, stencil: bool) -> Result<Self, ffvk::Error> {
        crate::logger::install();
        let opts = ffvk::Options { stencil, ..ffvk::Options::new(w, h) };
        Ok(Self::from_parts(ffvk::create(&opts)?, (w, h), None))
    }

    /// Wraps a made context (`size`: its default framebuffer's).
    pub fn from_parts(context: ffvk::Context, size: (u32, u32), window: Option<crate::window::Window>) -> Self {
        crate::logger::install();
        crate::report::size(size.0, size.1);
        let messages = ffvk::ContextExt::messages(&context);
        Self {
            window,
            gl: context,
            arrays: ClientArrays::default(),
            unpack: PixelStore::default(),
            pack: PixelStore::default(),
            error: gl::NO_ERROR,
            maps: Vec::new(),
            size,
            select: Default::default(),
            messages,
            client_stack: Vec::new(),
            drawable: 0,
            pixmap: None,
            occupant: 0,
            parked: Vec::new(),
        }
    }

    /// Makes context `id` of this share group the one whose own state is live: the
    /// occupant's is parked, `id`'s taken from the park (or GL's initial state for a
    /// context current for the first time).
    pub fn switch_to(&mut self, id: usize) {
        if self.occupant == id {
            return;
        }
        let (w, h) = self.size;
        let mut own = match self.parked.iter().position(|p| p.0 == id) {
            Some(i) => self.parked.swap_remove(i).1,
            None => Own {
                gl: ffvk_gl::share::PrivateState::initial(w, h),
                arrays: ClientArrays::default(),
                unpack: PixelStore::default(),
                pack: PixelStore::default(),
                error: gl::NO_ERROR,
                maps: Vec::new(),
                select: Default::default(),
                client_stack: Vec::new(),
            },
        };
        self.gl.swap_private(&mut own.gl);
        std::mem::swap(&mut self.arrays, &mut own.arrays);
        std::mem::swap(&mut self.unpack, &mut own.unpack);
        std::mem::swap(&mut self.pack, &mut own.pack);
        std::mem::swap(&mut self.error, &mut own.error);
        std::mem::swap(&mut self.maps, &mut own.maps);
        std::mem::swap(&mut self.select, &mut own.select);
        std::mem::swap(&mut self.client_stack, &mut own.client_stack);
        let old = std::mem::replace(&mut self.occupant, id);
        // 0: the occupant was destroyed; its state goes with it.
        if old != 0 {
            self.parked.push((old, own));
        }
    }

    /// Forgets context `id` of the group (destroyed).
    fn forget(&mut self, id: usize) {
        self.parked.retain(|p| p.0 != id);
        if self.occupant == id {
            self.occupant = 0;
        }
    }

    /// Writes the framebuffer into the context's GLX pixmap, if it renders into one.
    pub fn update_pixmap(&mut self) {
        let Some((dpy, pixmap)) = self.pixmap else { return };
        let (w, h) = self.size;
        match self.gl.read_framebuffer_rgba8() {
            // SAFETY: GLX's contract: the display and the pixmap outlive the context's
            // use of them.
            Some(rgba) => unsafe { crate::glx::put_pixmap(dpy as *mut std::ffi::c_void, pixmap, w, h, &rgba) },
            None => report_once("GLX pixmap: reading the framebuffer back failed"),
        }
    }

    /// glFlush / glFinish: a window shows the front buffer where the program draws into it.
    pub fn show_front(&mut self) {
        if let Some(w) = &mut self.window {
            if let Err(e) = crate::window::show_front(&mut self.gl, w) {
                report_once(&format!("glFlush: showing the front buffer failed: {e}"));
            }
        }
    }

    /// Waits until the window shows every frame swapped so far (glFinish, glXWaitGL,
    /// eglWaitGL: the pipelined present has put them on the window).
    pub fn settle_window(&mut self) {
        if let Some(w) = &mut self.window {
            w.settle();
        }
    }

    /// Records `e` unless an error is already pending (GL's first error is sticky).
    pub fn record(&mut self, e: u32) {
        if self.error == gl::NO_ERROR {
            self.error = e;
        }
    }

    /// glGetError: this layer's error first, then ffvk's.
    pub fn take_error(&mut self) -> u32 {
        match std::mem::replace(&mut self.error, gl::NO_ERROR) {
            gl::NO_ERROR => self.gl.get_error(),
            e => e,
        }
    }
}

impl Drop for Ctx {
    fn drop(&mut self) {
        self.gl.finish();
    }
}

/// Drops `ctx` and reports the validation problems it left (leaks are reported at device
/// destruction, so the log is read after the drop).
pub fn destroy(ctx: Ctx) {
    let log = ctx.messages.clone();
    drop(ctx);
    let problems = log.problems();
    crate::report::context_destroyed(problems.iter().map(|m| format!("{}: {}", m.id_name, m.text)).collect());
    if !problems.is_empty() {
        eprintln!("ffvk-libgl: {} validation message(s) in this context", problems.len());
        for m in problems {
            eprintln!("ffvk-libgl: validation: {}: {}", m.id_name, m.text);
        }
    }
}

/// What an EGL context handle names.
pub enum Slot {
    /// Created, no ffvk context yet (it is made at the first eglMakeCurrent, when the
    /// default framebuffer's size is known).
    Pending,
    /// Live.
    Live(Box<Ctx>),
    /// A context sharing objects with the group of the context (handle) named: it lives
    /// in that context's `Ctx` (own state swapped in at make-current).
    Shared(usize),
}

/// Hashes a handle (a small integer) as itself: every GL call looks the current context up,
/// and SipHash was the largest part of that.
#[derive(Default)]
pub struct HandleHasher(u64);

impl Hasher for HandleHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0 << 8) | b as u64;
        }
    }
    fn write_usize(&mut self, n: usize) {
        self.0 = n as u64;
    }
}

/// A map keyed by handle.
pub type Handles<V> = HashMap<usize, V, BuildHasherDefault<HandleHasher>>;

/// What eglQuerySurface answers of a surface besides its size.
#[derive(Clone, Copy, Debug)]
pub struct SurfaceInfo {
    /// EGL config (1: stencil, 2: none).
    pub config: usize,
    /// EGL_LARGEST_PBUFFER as given (pbuffers); None for a window surface.
    pub largest: Option<bool>,
}

/// The thread's EGL objects.
#[derive(Default)]
pub struct Registry {
    /// Next handle value (handles are small integers cast to pointers).
    pub next: usize,
    /// Contexts by handle.
    pub contexts: Handles<Slot>,
    /// Pbuffer sizes by surface handle.
    pub surfaces: Handles<(u32, u32)>,
    /// The current context's handle.
    pub current: Option<usize>,
    /// eglBindAPI(EGL_OPENGL_API) was called (EGL's default API is OpenGL ES).
    pub api_gl: bool,
    /// The Xlib `Display*` EGL was given (eglGetDisplay / EGL_PLATFORM_X11), 0 if none.
    pub egl_native_display: usize,
    /// EGL window surfaces: their X window.
    pub egl_windows: Handles<std::ffi::c_ulong>,
    /// The current EGL draw and read surfaces.
    pub egl_current_surfaces: (usize, usize),
    /// GLX pbuffers and pixmaps by XID.
    pub glx_offscreen: Handles<crate::glx::Offscreen>,
    /// The current GLX drawable and display (0 when none).
    pub glx_drawable: (std::ffi::c_ulong, usize),
    /// The current GLX read drawable (0 when none).
    pub glx_read: std::ffi::c_ulong,
    /// Whether each context's config has a stencil buffer (absent: it has).
    pub stencil: Handles<bool>,
    /// Each GLX drawable's config (XID → GLX config): given to glXCreateWindow,
    /// glXCreatePixmap, glXCreatePbuffer, or, for a plain X window, the config of the first
    /// context made current on it (as the X server's GLX does). glXQueryDrawable answers
    /// GLX_FBCONFIG_ID from it and the default framebuffer follows it (stencil or none).
    pub glx_configs: Handles<usize>,
    /// Each EGL surface's config and attributes.
    pub surface_info: Handles<SurfaceInfo>,
    /// Last EGL error.
    pub egl_error: i32,
    /// Calls already reported (report once).
    reported: HashSet<String>,
}

impl Registry {
    /// A fresh handle.
    pub fn handle(&mut self) -> usize {
        self.next += 1;
        // Offset so that no handle equals EGL_NO_* (0).
        self.next + 0x1000
    }
    /// The current live context.
    pub fn current_ctx(&mut self) -> Option<&mut Ctx> {
        let id = self.root(self.current?);
        match self.contexts.get_mut(&id)? {
            Slot::Live(c) => Some(c),
            Slot::Pending | Slot::Shared(_) => None,
        }
    }

    /// Drops the framebuffers every live context parked for drawable (or surface) `key`.
    pub fn forget_framebuffers(&mut self, key: std::ffi::c_ulong) {
        for slot in self.contexts.values_mut() {
            if let Slot::Live(c) = slot {
                c.gl.backend_mut().forget_framebuffer(key);
            }
        }
    }

    /// Whether a live context draws into drawable `key` now.
    pub fn draws_to(&self, key: std::ffi::c_ulong) -> bool {
        self.contexts.values().any(|s| matches!(s, Slot::Live(c) if c.drawable == key))
    }

    /// The handle whose slot holds context `id`'s share group (`id` itself unless shared).
    pub fn root(&self, id: usize) -> usize {
        match self.contexts.get(&id) {
            Some(Slot::Shared(host)) => *host,
            _ => id,
        }
    }

    /// A new context, pending, in the share group of `share` (0: none). False when
    /// `share` is not a context.
    pub fn new_context(&mut self, share: usize) -> Option<usize> {
        let slot = match share {
            0 => Slot::Pending,
            s if self.contexts.contains_key(&s) => Slot::Shared(self.root(s)),
            _ => return None,
        };
        let id = self.handle();
        self.contexts.insert(id, slot);
        Some(id)
    }

    /// Removes context `id`; returns its `Ctx` when it was the last of its share group
    /// (the caller destroys it). A group outlives its first context: the `Ctx` moves to
    /// the next member's handle.
    pub fn remove_context(&mut self, id: usize) -> Option<Box<Ctx>> {
        if self.current == Some(id) {
            self.current = None;
        }
        self.stencil.remove(&id);
        let slot = self.contexts.remove(&id)?;
        let guests: Vec<usize> =
            self.contexts.iter().filter(|(_, s)| matches!(s, Slot::Shared(h) if *h == id)).map(|(&g, _)| g).collect();
        match slot {
            Slot::Shared(host) => {
                if let Some(Slot::Live(c)) = self.contexts.get_mut(&host) {
                    c.forget(id);
                }
                None
            }
            slot => {
                let Some(&heir) = guests.iter().min() else {
                    return match slot {
                        Slot::Live(c) => Some(c),
                        _ => None,
                    };
                };
                for g in guests.iter().filter(|&&g| g != heir) {
                    self.contexts.insert(*g, Slot::Shared(heir));
                }
                let slot = match slot {
                    Slot::Live(mut c) => {
                        c.forget(id);
                        Slot::Live(c)
                    }
                    other => other,
                };
                self.contexts.insert(heir, slot);
                None
            }
        }
    }
}

thread_local! {
    static REGISTRY: RefCell<Registry> = RefCell::new(Registry::default());
}

/// Runs `f` on the thread's registry.
pub fn with_registry<R>(f: impl FnOnce(&mut Registry) -> R) -> R {
    REGISTRY.with(|r| f(&mut r.borrow_mut()))
}

/// Prints `what` to stderr the first time it is reported on this thread.
pub fn report_once(what: &str) {
    let first = REGISTRY.with(|r| match r.try_borrow_mut() {
        Ok(mut r) => r.reported.insert(what.to_string()),
        Err(_) => true,
    });
    if first {
        eprintln!("ffvk-libgl: {what}");
    }
}

/// Runs a GL call on the current context. Without one the call has no effect (GL leaves
/// it undefined) and `fallback` is returned; a panic is caught, reported naming the call
/// and recorded as GL_INVALID_OPERATION, so none crosses the C boundary.
pub fn with_ctx<R>(name: &str, fallback: R, f: impl FnOnce(&mut Ctx) -> R) -> R {
    let run = catch_unwind(AssertUnwindSafe(|| {
        with_registry(|r| {
            r.current_ctx().map(|c| {
                crate::report::call();
                f(c)
            })
        })
    }));
    match run {
        Ok(Some(v)) => v,
        Ok(None) => {
            report_once(&format!("{name} called without a current context (ignored)"));
            fallback
        }
        Err(_) => {
            report_once(&format!("{name}: internal error (panic caught), GL_INVALID_OPERATION recorded"));
            let _ = catch_unwind(AssertUnwindSafe(|| {
                with_registry(|r| r.current_ctx().map(|c| c.record(gl::INVALID_OPERATION)))
            }));
            fallback
        }
    }
}

/// Runs `f` on the current context if there is one (window-system work, not a GL call:
/// nothing is counted or reported; a panic is caught).
pub fn with_ctx_quiet(f: impl FnOnce(&mut Ctx)) {
    let _ = catch_unwind(AssertUnwindSafe(|| with_registry(|r| r.current_ctx().map(f))));
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Share groups outlive their first context: destroying it hands the group's slot to
    /// the next member; an unknown share context is refused.
    #[test]
    fn share_group_handles() {
        let mut r = Registry::default();
        let a = r.new_context(0).unwrap();
        let b = r.new_context(a).unwrap();
        let c = r.new_context(b).unwrap();
        assert_eq!((r.root(b), r.root(c)), (a, a), "a share context's group, not the context itself");
        assert!(r.new_context(0xdead).is_none());
        assert!(r.remove_context(a).is_none(), "b and c still use the group");
        assert!(matches!(r.contexts.get(&b), Some(Slot::Pending)));
        assert_eq!(r.root(c), b);
        assert!(r.remove_context(c).is_none() && r.remove_context(b).is_none());
        assert!(r.contexts.is_empty());
    }

    /// A panic inside a GL call is caught (it must never unwind into C), the call returns
    /// its fallback, GL_INVALID_OPERATION is recorded, and the context stays usable.
    #[test]
    fn a_panic_is_caught_and_recorded() {
        let ctx = Ctx::new(8, 8).expect("Vulkan (lavapipe)");
        let id = with_registry(|r| {
            let id = r.handle();
            r.contexts.insert(id, Slot::Live(Box::new(ctx)));
            r.current = Some(id);
            id
        });
        let got = with_ctx("glTestPanic", 7u32, |_| panic!("deliberate"));
        assert_eq!(got, 7);
        assert_eq!(with_ctx("glGetError", 0, |c| c.take_error()), gl::INVALID_OPERATION);
        assert_eq!(with_ctx("glGetError", 1, |c| c.take_error()), gl::NO_ERROR);
        // No context: the fallback, nothing run.
        with_registry(|r| r.current = None);
        assert_eq!(with_ctx("glGetError", 5, |_| unreachable!()), 5);
        let slot = with_registry(|r| r.contexts.remove(&id));
        if let Some(Slot::Live(c)) = slot {
            let log = c.messages.clone();
            destroy(*c);
            assert!(log.problems().is_empty(), "{:?}", log.problems());
        }
    }
}
