//! Generated GL 2.1 compatibility-profile bindings (see `build.rs`).
//!
//! Function pointers are loaded per context through `eglGetProcAddress`; under libglvnd
//! these are dispatch stubs that route to whichever context is current on the thread.

#![allow(
    clippy::all,
    clippy::pedantic,
    clippy::undocumented_unsafe_blocks,
    missing_docs,
    non_camel_case_types,
    non_snake_case,
    non_upper_case_globals,
    unused,
    unsafe_op_in_unsafe_fn
)]

include!(concat!(env!("OUT_DIR"), "/gl_bindings.rs"));
