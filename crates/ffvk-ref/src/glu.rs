//! The system's real libGLU, so ffvk's own GLU helpers are judged against the real thing.
//!
//! libGLU calls GL through libGL.so.1 (libglvnd), whose dispatch follows the context that
//! EGL made current on the thread, so these functions act on the current [`crate::RefGl`].

use crate::error::RefError;
use std::ffi::c_void;
use std::sync::OnceLock;

type PerspectiveFn = unsafe extern "C" fn(f64, f64, f64, f64);
type LookAtFn = unsafe extern "C" fn(f64, f64, f64, f64, f64, f64, f64, f64, f64);
type Ortho2dFn = unsafe extern "C" fn(f64, f64, f64, f64);
type Build2dMipmapsFn = unsafe extern "C" fn(u32, i32, i32, i32, u32, u32, *const c_void) -> i32;

/// Entry points of `libGLU.so.1` that the [`ffvk_gl::Gl`] interface exposes.
pub(crate) struct Glu {
    /// Keeps the library mapped for as long as the pointers below are used (forever).
    _lib: libloading::Library,
    pub(crate) perspective: PerspectiveFn,
    pub(crate) look_at: LookAtFn,
    pub(crate) ortho_2d: Ortho2dFn,
    pub(crate) build_2d_mipmaps: Build2dMipmapsFn,
}

/// Loaded once per process and never unloaded (it pulls in libGL.so.1, which, like
/// libEGL, must not be dlclose'd while the process still runs GL).
static GLU: OnceLock<Result<Glu, String>> = OnceLock::new();

/// The loaded libGLU, loading it on first use.
pub(crate) fn glu() -> Result<&'static Glu, RefError> {
    GLU.get_or_init(load).as_ref().map_err(|e| RefError::GluLoad(e.clone()))
}

fn load() -> Result<Glu, String> {
    // SAFETY: libGLU's initialisers only set up its own tables.
    let lib = unsafe { libloading::Library::new("libGLU.so.1") }.map_err(|e| e.to_string())?;
    // SAFETY: each symbol is declared in GL/glu.h with exactly the signature given by the
    // corresponding function-pointer type (GLdouble = f64, GLenum = u32, GLint/GLsizei = i32).
    unsafe {
        let perspective = *lib.get::<PerspectiveFn>(b"gluPerspective\0").map_err(|e| e.to_string())?;
        let look_at = *lib.get::<LookAtFn>(b"gluLookAt\0").map_err(|e| e.to_string())?;
        let ortho_2d = *lib.get::<Ortho2dFn>(b"gluOrtho2D\0").map_err(|e| e.to_string())?;
        let build_2d_mipmaps = *lib.get::<Build2dMipmapsFn>(b"gluBuild2DMipmaps\0").map_err(|e| e.to_string())?;
        Ok(Glu { _lib: lib, perspective, look_at, ortho_2d, build_2d_mipmaps })
    }
}
