//! GL-facing half of ffvk, pure Rust (nothing here knows Vulkan):
//! - [`consts`]: GL tokens with real GL's values;
//! - [`Gl`]: the GL-named interface legacy code and every conformance scene use;
//! - [`GlContext`]: the fixed-function state machine and GL error model over a
//!   [`Backend`] that executes the recorded [`cmd::CommandList`];
//! - [`debug`]: debug messages (KHR_debug-style callback, [`error_name`]) for every
//!   recorded GL error and every call accepted without GL's effect;
//! - GLU helpers (matrices, gluBuild2DMipmaps) and pixel transfer.
#![warn(missing_docs)]

mod alloc;
pub mod api;
mod arrays;
mod assemble;
mod attrib;
pub mod blend;
mod buffers;
pub mod caps;
pub mod capture;
pub mod clip;
pub mod cmd;
pub mod combine;
pub mod consts;
mod context;
pub mod debug;
mod depthtex;
pub mod drawbuf;
mod drawpix;
mod edges;
pub mod enums;
pub mod envmap;
mod facade;
pub mod fbo;
pub mod fog;
mod glu;
pub mod key;
mod lighting;
pub mod lines;
mod lists;
pub mod matrix;
pub mod pixels;
pub mod points;
pub mod polycube;
pub mod proxy;
mod query;
mod raster;
pub mod state;
pub mod stencil;
pub mod stipple;
pub mod strings;
mod texcalls;
mod texcopy;
mod texparams;
pub mod texture;
mod transform;
pub mod typed;
mod vertex;

pub use api::{ArrayData, GLbitfield, GLenum, Gl};
pub use context::{Backend, BackendError, GlContext, NullBackend};
pub use debug::{enum_name, error_name, DebugMessage, DebugSeverity, DebugSource, DebugType};
pub use lists::MAX_LIST_COMMANDS;
