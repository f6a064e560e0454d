//! **ffvk-libgl**: a drop-in `libGL.so.1` / `libEGL.so.1` for unmodified legacy programs.
//!
//! The `cdylib` built from this crate exports the GL 1.x fixed-function entry points that
//! [`ffvk_gl::Gl`] implements, with C semantics (client arrays are read at draw time), plus
//! EGL for headless programs (surfaceless and pbuffer). Point the dynamic linker at a
//! directory where `libGL.so.1` and `libEGL.so.1` are symlinks to `libffvk_libgl.so`
//! (see `docs/LIBGL.md`).
//!
//! Safety contract of every exported `unsafe extern "C"` function: the one GL/EGL give C
//! callers — pointer arguments point at as many elements as the call reads, or are NULL
//! where the call allows NULL (NULL is checked wherever GL allows it).
#![warn(missing_docs)]
// The exports are C functions with C names; their safety contract is the crate doc's.
#![allow(non_snake_case, clippy::missing_safety_doc)]

mod arrays;
mod current;
pub mod egl;
mod exports;
mod ffi;
pub mod glx;
mod logger;
pub mod procs;
pub mod report;
mod strings;
mod stubs;
mod window;
mod xpresent;

pub use current::Ctx;
