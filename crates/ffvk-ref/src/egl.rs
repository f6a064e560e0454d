//! Headless EGL: a surfaceless Mesa display and a desktop-GL context made current with
//! no surface at all (rendering goes to an FBO, see [`crate::fbo`]).

use crate::error::RefError;
use khronos_egl as egl;
use std::ffi::c_void;
use std::sync::{Mutex, OnceLock};

/// EGL 1.5 loaded from `libEGL.so.1` at run time.
pub(crate) type EglInstance = egl::DynamicInstance<egl::EGL1_5>;

/// `EGL_PLATFORM_SURFACELESS_MESA` (EGL_MESA_platform_surfaceless).
const PLATFORM_SURFACELESS_MESA: egl::Enum = 0x31DD;

/// libEGL is loaded once and never unloaded: libglvnd and Mesa install thread-local
/// destructors and atexit handlers that crash if the library is dlclose'd under them.
static EGL: OnceLock<Result<EglInstance, String>> = OnceLock::new();

/// Live users of the (process-wide) surfaceless display. EGL initialisation is not
/// reference counted, and `eglGetPlatformDisplay` hands every caller the same display,
/// so the last [`EglContext`] to go terminates it; the lock also serialises
/// initialise/terminate between threads.
static DISPLAY_USERS: Mutex<usize> = Mutex::new(0);

/// The loaded EGL library, loading it on first use.
pub(crate) fn instance() -> Result<&'static EglInstance, RefError> {
    EGL.get_or_init(|| {
        // SAFETY: loading libEGL runs its initialisers; libglvnd/Mesa's are sound to run
        // in any process, and the symbols are checked against the EGL 1.5 signatures.
        unsafe { EglInstance::load_required() }.map_err(|e| e.to_string())
    })
    .as_ref()
    .map_err(|e| RefError::EglLoad(e.clone()))
}

fn egl_err(call: &'static str) -> impl Fn(egl::Error) -> RefError {
    move |e| RefError::Egl { call, error: e.to_string() }
}

/// One counted use of the surfaceless display; the last one to drop terminates it.
struct DisplayUse {
    egl: &'static EglInstance,
    display: egl::Display,
}

impl DisplayUse {
    /// `env` is applied (under the lock, so no other thread is initialising EGL and
    /// reading it) when this use is about to bring the display up.
    fn acquire(egl: &'static EglInstance, env: &[(&str, String)]) -> Result<Self, RefError> {
        let mut users = DISPLAY_USERS.lock().unwrap_or_else(|p| p.into_inner());
        if *users == 0 {
            for (key, value) in env {
                std::env::set_var(key, value);
            }
        }
        // SAFETY: the surfaceless platform takes EGL_DEFAULT_DISPLAY (null) as its native
        // display and the attribute list is the empty, ATTRIB_NONE-terminated list.
        let display =
            unsafe { egl.get_platform_display(PLATFORM_SURFACELESS_MESA, egl::DEFAULT_DISPLAY, &[egl::ATTRIB_NONE]) }
                .map_err(egl_err("eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA)"))?;
        egl.initialize(display).map_err(egl_err("eglInitialize"))?;
        *users += 1;
        Ok(DisplayUse { egl, display })
    }
}

impl Drop for DisplayUse {
    fn drop(&mut self) {
        let mut users = DISPLAY_USERS.lock().unwrap_or_else(|p| p.into_inner());
        *users = users.saturating_sub(1);
        if *users == 0 {
            if let Err(e) = self.egl.terminate(self.display) {
                log::warn!("eglTerminate failed: {e}");
            }
            // Frees this thread's EGL bookkeeping (bound API, error state).
            if let Err(e) = self.egl.release_thread() {
                log::warn!("eglReleaseThread failed: {e}");
            }
        }
    }
}

/// One desktop-GL context on the surfaceless display.
pub(crate) struct EglContext {
    egl: &'static EglInstance,
    context: egl::Context,
    display: egl::Display,
    /// Dropped after the context is destroyed (field order), releasing the display.
    _display_use: DisplayUse,
}

impl EglContext {
    /// Opens (or joins) the surfaceless display and creates a compatibility-profile
    /// context; `env` (driver selection) is set first if the display is not up yet.
    pub(crate) fn new(env: &[(&str, String)]) -> Result<Self, RefError> {
        let egl = instance()?;
        let display_use = DisplayUse::acquire(egl, env)?;
        let display = display_use.display;

        egl.bind_api(egl::OPENGL_API).map_err(egl_err("eglBindAPI(EGL_OPENGL_API)"))?;
        // The surfaceless platform has no window configs and EGL_SURFACE_TYPE defaults to
        // WINDOW_BIT, so ask for pbuffer-capable ones; the config only fixes the context's
        // compatibility class since we never create a surface.
        let config_attribs = [
            egl::SURFACE_TYPE,
            egl::PBUFFER_BIT,
            egl::RENDERABLE_TYPE,
            egl::OPENGL_BIT,
            egl::RED_SIZE,
            8,
            egl::GREEN_SIZE,
            8,
            egl::BLUE_SIZE,
            8,
            egl::NONE,
        ];
        let config = egl.choose_first_config(display, &config_attribs).map_err(egl_err("eglChooseConfig"))?.ok_or(
            RefError::Egl {
                call: "eglChooseConfig",
                error: "no desktop-GL capable config on the surfaceless display".into(),
            },
        )?;
        // No EGL_CONTEXT_OPENGL_PROFILE_MASK: the default is the compatibility profile,
        // which is what the fixed-function judge needs. Asking for 2.1 lets Mesa return
        // its newest compatibility version.
        let context_attribs = [egl::CONTEXT_MAJOR_VERSION, 2, egl::CONTEXT_MINOR_VERSION, 1, egl::NONE];
        let context =
            egl.create_context(display, config, None, &context_attribs).map_err(egl_err("eglCreateContext"))?;
        let ctx = EglContext { egl, context, display, _display_use: display_use };
        ctx.make_current()?;
        Ok(ctx)
    }

    /// Makes this context current on the calling thread with no surface
    /// (EGL_KHR_surfaceless_context).
    pub(crate) fn make_current(&self) -> Result<(), RefError> {
        // The bound API is per thread and eglGetCurrentContext answers for it, so re-bind
        // desktop GL in case something on this thread switched to GLES since.
        self.egl.bind_api(egl::OPENGL_API).map_err(egl_err("eglBindAPI(EGL_OPENGL_API)"))?;
        self.egl.make_current(self.display, None, None, Some(self.context)).map_err(egl_err("eglMakeCurrent"))
    }

    /// Whether this context is the calling thread's current one.
    pub(crate) fn is_current(&self) -> bool {
        self.egl.get_current_context() == Some(self.context)
    }

    /// Makes this context current unless it already is (a thread-local compare, cheap).
    pub(crate) fn ensure_current(&self) -> Result<(), RefError> {
        if self.is_current() {
            Ok(())
        } else {
            self.make_current()
        }
    }

    /// Address of a GL entry point (null when unknown).
    pub(crate) fn get_proc_address(&self, name: &str) -> *const c_void {
        match self.egl.get_proc_address(name) {
            Some(f) => f as *const c_void,
            None => std::ptr::null(),
        }
    }
}

impl Drop for EglContext {
    fn drop(&mut self) {
        let egl = self.egl;
        if self.is_current() {
            // A current context is only marked for deletion; release it so it is freed now.
            if let Err(e) = egl.make_current(self.display, None, None, None) {
                log::warn!("eglMakeCurrent(EGL_NO_CONTEXT) failed: {e}");
            }
        }
        if let Err(e) = egl.destroy_context(self.display, self.context) {
            log::warn!("eglDestroyContext failed: {e}");
        }
    }
}
