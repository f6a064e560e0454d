//! State shared by the decoding steps: the stream, the format version, the
//! limits and the signature tables.

use std::collections::HashMap;
use std::sync::Arc;

use crate::stream::Stream;
use crate::value::{BitmaskSig, EnumSig, FunctionSig, StackFrame, StructSig};
use crate::Limits;

/// Low-level decoder; [`crate::TraceReader`] drives it event by event.
pub(crate) struct Parser {
    pub(crate) stream: Stream,
    /// Format version from the header; decides the enum and enter-event layouts.
    pub(crate) version: u32,
    pub(crate) limits: Limits,
    // Signatures are keyed by the writer's ids.  A map rather than apitrace's
    // id-indexed vector, so a forged id cannot force a huge allocation.
    pub(crate) functions: HashMap<u64, Arc<FunctionSig>>,
    pub(crate) enums: HashMap<u64, Arc<EnumSig>>,
    pub(crate) bitmasks: HashMap<u64, Arc<BitmaskSig>>,
    pub(crate) structs: HashMap<u64, Arc<StructSig>>,
    /// Backtrace frames, which are interned like signatures.
    pub(crate) frames: HashMap<u64, Arc<StackFrame>>,
}

impl Parser {
    pub(crate) fn new(stream: Stream, limits: Limits) -> Self {
        Parser {
            stream,
            version: 0,
            limits,
            functions: HashMap::new(),
            enums: HashMap::new(),
            bitmasks: HashMap::new(),
            structs: HashMap::new(),
            frames: HashMap::new(),
        }
    }

    /// A length-prefixed string decoded lossily: names are ASCII in practice.
    pub(crate) fn name(&mut self, what: &'static str) -> crate::Result<Arc<str>> {
        let bytes = self.stream.string(self.limits.max_blob_size, what)?;
        Ok(Arc::from(String::from_utf8_lossy(&bytes)))
    }
}

/// Initial capacity for a vector of `n` elements read from the trace:
/// counts are untrusted, so only a small amount is reserved up front and the
/// vector grows with the data actually decoded.
pub(crate) fn capped_capacity(n: u64) -> usize {
    n.min(256) as usize
}
