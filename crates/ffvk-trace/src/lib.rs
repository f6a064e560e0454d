//! Streaming reader for [apitrace](https://github.com/apitrace/apitrace)'s
//! binary `.trace` format.
//!
//! A trace file is a compressed container ([`Compression`]) around a logical
//! stream: a header (format version, and from version 6 a semantic version
//! and `name = value` properties) followed by enter and leave events.  Every
//! integer is an unsigned LEB128 varint; functions, enums, bitmasks and
//! structures are described by signatures spelled out on first use and
//! referenced by id afterwards.
//!
//! [`TraceReader`] decompresses one chunk at a time and pairs enter/leave
//! events into [`Call`]s:
//!
//! ```no_run
//! let reader = ffvk_trace::TraceReader::open("app.trace")?;
//! for call in reader {
//!     let call = call?;
//!     if &*call.name == "glClearColor" {
//!         let red = call.arg_named("red").and_then(|v| v.as_f64());
//!         println!("{} clear red = {red:?}", call.no);
//!     }
//! }
//! # Ok::<(), ffvk_trace::Error>(())
//! ```
//!
//! Input is untrusted: lengths are checked against [`Limits`] and against
//! the data actually present before anything is allocated, nesting depth is
//! bounded, and every failure is an [`Error`] naming the call and offset.

#![warn(missing_docs)]

mod call;
mod container;
mod decode;
mod dump;
mod error;
mod parser;
mod reader;
mod sigs;
mod stream;
mod value;

pub use call::{Arg, Call, CallFlags};
pub use container::Compression;
pub use dump::DumpOptions;
pub use error::{Error, Location, Result, Space};
pub use reader::{TraceReader, MAX_VERSION};
pub use value::{BitmaskSig, EnumSig, FunctionSig, StackFrame, StructSig, Value};

/// Bounds on what a trace may ask the reader to allocate.
///
/// The defaults are far above anything apitrace writes (1 MiB chunks, a few
/// dozen arguments per call) yet small enough that a forged length fails
/// fast instead of exhausting memory.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limits {
    /// Largest compressed or decompressed container chunk, in bytes.
    pub max_chunk_size: u64,
    /// Largest string, blob or wide string, in bytes (or code units).
    pub max_blob_size: u64,
    /// Largest argument count / argument index / struct member count.
    pub max_args: u32,
    /// Deepest nesting of arrays, structures and reprs.
    pub max_depth: u32,
}

impl Default for Limits {
    fn default() -> Self {
        Limits { max_chunk_size: 64 << 20, max_blob_size: 256 << 20, max_args: 1 << 16, max_depth: 64 }
    }
}
