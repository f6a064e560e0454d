//! `ffvk-ref`: the real-OpenGL judge for ffvk (development and test use only).
//!
//! [`RefGl`] implements [`ffvk_gl::Gl`] on a genuine OpenGL compatibility context — Mesa
//! (llvmpipe by default) through headless, surfaceless EGL — rendering into an off-screen
//! framebuffer. A scene written once against `&mut dyn Gl` is rendered through ffvk and
//! through `RefGl`, and the two images are compared. GLU calls go to the system's real
//! libGLU, so ffvk's own GLU is judged too.
//!
//! Run-time requirements (Debian): `libegl1 libegl-mesa0 libgl1-mesa-dri libglu1-mesa`.
//!
//! ```no_run
//! use ffvk_gl::{consts as c, Gl};
//! let mut gl = ffvk_ref::RefGl::new(64, 64)?;
//! gl.clear_color(1.0, 0.0, 0.0, 1.0);
//! gl.clear(c::COLOR_BUFFER_BIT);
//! let img = gl.snapshot_rgba();
//! assert_eq!(img.get_pixel(0, 0).0, [255, 0, 0, 255]);
//! # Ok::<(), ffvk_ref::RefError>(())
//! ```

mod bindings;
mod buffers;
mod client_arrays;
mod draw;
mod egl;
mod error;
mod fbo;
mod gl_impl;
mod glu;
mod pixel_layout;
mod pixels;
mod queries;
mod ref_gl;
mod select;
mod state;
mod statemore;
mod tex3d;
mod texapi;

pub use error::{RefError, REQUIRED_PACKAGES};
pub use ref_gl::{Driver, RefGl};
