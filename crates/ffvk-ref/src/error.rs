//! Errors raised while setting up the reference GL context.

use thiserror::Error;

/// Debian packages that provide everything the reference backend loads at run time.
pub const REQUIRED_PACKAGES: &str = "libegl1 libegl-mesa0 libgl1-mesa-dri libglu1-mesa";

/// Why a [`crate::RefGl`] could not be created.
///
/// GL errors raised by scene calls are *not* reported here: they are recorded by GL and
/// read back through `Gl::get_error`, exactly as a GL program would see them.
#[derive(Debug, Error)]
pub enum RefError {
    /// `libEGL.so.1` could not be loaded, or lacks EGL 1.5 entry points.
    #[error(
        "cannot load libEGL.so.1 with EGL 1.5 ({0}); install the Debian packages libegl1 libegl-mesa0 libgl1-mesa-dri"
    )]
    EglLoad(String),
    /// An EGL call failed (usually: Mesa's EGL or DRI drivers are missing or too old).
    #[error(
        "EGL call {call} failed: {error}; make sure Mesa is installed (Debian packages libegl1 libegl-mesa0 libgl1-mesa-dri)"
    )]
    Egl {
        /// The EGL function that failed.
        call: &'static str,
        /// EGL's error.
        error: String,
    },
    /// A GL entry point the backend needs was not found through eglGetProcAddress.
    #[error("GL entry point {0} is unavailable; the Mesa driver (libgl1-mesa-dri) is missing or too old")]
    MissingGlFunction(&'static str),
    /// `libGLU.so.1` could not be loaded, or lacks a function we call.
    #[error("cannot load libGLU.so.1 ({0}); install the Debian package libglu1-mesa")]
    GluLoad(String),
    /// The off-screen framebuffer could not be completed.
    #[error("framebuffer setup failed: {0}")]
    Framebuffer(String),
    /// A width or height that is zero, negative or above GL_MAX_RENDERBUFFER_SIZE.
    #[error("invalid framebuffer size {width}x{height} ({reason})")]
    InvalidSize {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
        /// Why it was refused.
        reason: String,
    },
    /// The context came up on a different Mesa driver than the one requested.
    #[error(
        "requested the {wanted} driver but GL_RENDERER is \"{renderer}\" (driver environment variables are \
         process-global and read when the first EGL display is initialised: use one driver per process)"
    )]
    WrongDriver {
        /// Driver name that was requested.
        wanted: &'static str,
        /// GL_RENDERER that was obtained.
        renderer: String,
    },
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn missing_libraries_name_their_packages() {
        let egl = RefError::EglLoad("not found".into()).to_string();
        assert!(egl.contains("libegl1 libegl-mesa0 libgl1-mesa-dri"), "{egl}");
        let glu = RefError::GluLoad("not found".into()).to_string();
        assert!(glu.contains("libglu1-mesa"), "{glu}");
    }
}
