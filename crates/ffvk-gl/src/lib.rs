//! GL-facing half of ffvk, pure Rust (nothing here knows Vulkan):
//! - [`consts`]: GL tokens with real GL's values;
//! - [`Gl`]: the GL-named interface legacy code and every conformance scene use;
//! - [`GlContext`]: the fixed-function state machine and GL error model over a
//!   [`Backend`] that executes the recorded [`cmd::CommandList`];
//! - [`debug`]: debug messages (KHR_debug-style callback, [`error_name`]) for every
//!   recorded GL error and every call accepted without GL's effect;
//! - GLU helpers (matrices, gluBuild2DMipmaps) and pixel transfer.
#![warn(missing_docs)]

pub mod accum;
mod alloc;
pub mod api;
mod arrays;
mod assemble;
mod attrib;
mod bitmap;
pub mod blend;
mod blit;
mod buffers;
pub mod caps;
pub mod capture;
mod cindex;
pub mod clip;
pub mod cmd;
pub mod combine;
pub mod compressed;
pub mod consts;
mod context;
mod copypix;
mod cpu_vertex;
pub mod debug;
mod depthget;
mod depthtex;
pub mod drawbuf;
mod drawpix;
mod dspix;
mod edges;
pub mod enums;
pub mod envmap;
pub mod eval;
mod evalcoord;
mod facade;
pub mod fbo;
mod fbowide;
mod fbquery;
mod feedback;
pub mod fog;
mod glu;
pub mod key;
mod lighting;
pub mod lines;
mod lists;
mod lists_compiled;
mod matdraw;
pub mod matrix;
pub mod names;
mod noalpha;
mod packed;
pub mod pixelmap;
pub mod pixels;
mod pixfrag;
pub mod points;
pub mod polycube;
mod polymode;
pub mod proxy;
pub mod queries;
mod query;
mod raster;
mod readbase;
mod readdepth;
pub mod seccolor;
pub mod select;
pub mod shadow;
pub mod share;
pub mod srgb;
pub mod state;
pub mod stencil;
pub mod stipple;
pub mod strings;
pub mod tex3d;
mod texcalls;
mod texcopy;
pub mod texdecode;
mod texparams;
mod texrect;
pub mod texswizzle;
pub mod texture;
mod transform;
pub mod typed;
mod vertex;
pub mod wide;

// Small state completeness: colour index, raster/window positions, texture residency,
// glDrawBuffers and sample coverage, the client attribute stack, the imaging subset.
mod clientattrib;
mod drawbufs;
mod getteximage;
pub mod imaging;
mod index;
mod maprange;
pub mod pack;
mod packbuf;
mod provoking;
mod rasterpos;
mod residency;
pub mod samplers;
mod statemore;
mod texstorage;

// GL 2.0's limits and the texture image units beyond the fixed-function ones.
pub mod imageunits;
pub mod limits;

pub use api::{ArrayData, GLbitfield, GLenum, Gl};
pub use context::{Backend, BackendError, DepthStencilAspect, GlContext, NullBackend};
pub use debug::{enum_name, error_name, DebugMessage, DebugSeverity, DebugSource, DebugType};
pub use lists::MAX_LIST_COMMANDS;
