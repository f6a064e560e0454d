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
//! the data actually present before anything is allocated, the memory a call
//! and the signature tables take is budgeted as they decode, argument indices
//! are checked against the signature, calls that never leave are handed out
//! instead of piling up, nesting depth is bounded, and every failure is an
//! [`Error`] naming the call and offset.

#![warn(missing_docs)]

mod call;
mod container;
mod decode;
mod dump;
mod error;
mod parser;
mod pending;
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
    /// Largest argument count of a function signature, or member count of a
    /// structure signature (an argument index must be below its signature's
    /// argument count).
    pub max_args: u32,
    /// Deepest nesting of arrays, structures and reprs.
    pub max_depth: u32,
    /// Most memory one decoded call may take (its values, strings and blobs,
    /// counted as decoded), so a small compressed trace cannot expand into an
    /// unbounded call.
    pub max_call_bytes: u64,
    /// Most memory the signature tables, interned backtrace frames and
    /// header properties may take together (they live as long as the reader).
    pub max_signature_bytes: u64,
    /// Most calls waiting for their leave event at once.  apitrace leaves
    /// every call it enters except the one a crash interrupts, so only a few
    /// threads' calls are ever open; when more are, the oldest is handed out
    /// as [`CallFlags::INCOMPLETE`] (with a log warning) instead of being
    /// kept to the end of the trace.
    pub max_pending_calls: u32,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_chunk_size: 64 << 20,
            max_blob_size: 256 << 20,
            // GL's widest entry points take about a dozen arguments.
            max_args: 1024,
            max_depth: 64,
            // One blob at the limit plus room for the rest of the call.
            max_call_bytes: 320 << 20,
            max_signature_bytes: 64 << 20,
            max_pending_calls: 64,
        }
    }
}
