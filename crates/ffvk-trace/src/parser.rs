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
    /// Bytes the call being decoded may still take ([`Limits::max_call_bytes`]).
    pub(crate) call_budget: u64,
    /// Bytes the signature tables may still take ([`Limits::max_signature_bytes`]).
    pub(crate) sig_budget: u64,
}

/// Bookkeeping cost of one interned table entry (map slot, `Arc` header).
pub(crate) const ENTRY_COST: u64 = 64;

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
            call_budget: limits.max_call_bytes,
            sig_budget: limits.max_signature_bytes,
        }
    }

    /// Counts `n` bytes against the current call's memory budget.
    pub(crate) fn charge_call(&mut self, n: u64) -> crate::Result<()> {
        match self.call_budget.checked_sub(n) {
            Some(left) => {
                self.call_budget = left;
                Ok(())
            }
            None => {
                let limit = self.limits.max_call_bytes;
                Err(self.stream.too_large("decoded call", limit - self.call_budget + n.min(u64::MAX - limit), limit))
            }
        }
    }

    /// Counts `n` bytes against the signature tables' memory budget.
    pub(crate) fn charge_sig(&mut self, n: u64) -> crate::Result<()> {
        match self.sig_budget.checked_sub(n) {
            Some(left) => {
                self.sig_budget = left;
                Ok(())
            }
            None => {
                let limit = self.limits.max_signature_bytes;
                Err(self.stream.too_large("signature tables", limit - self.sig_budget + n.min(u64::MAX - limit), limit))
            }
        }
    }

    /// A length-prefixed byte string owned by the current call: its length
    /// is checked against the blob limit and the call's budget before any
    /// byte is read.
    pub(crate) fn call_bytes(&mut self, what: &'static str) -> crate::Result<Vec<u8>> {
        let len = self.stream.uint(what)?;
        let limit = self.limits.max_blob_size;
        if len > limit {
            return Err(self.stream.too_large(what, len, limit));
        }
        self.charge_call(len)?;
        self.stream.bytes(len, limit, what)
    }

    /// A length-prefixed string decoded lossily: names are ASCII in practice.
    /// Names are interned in the signature tables, so they count against
    /// the signature budget.
    pub(crate) fn name(&mut self, what: &'static str) -> crate::Result<Arc<str>> {
        let bytes = self.sig_bytes(what)?;
        Ok(Arc::from(String::from_utf8_lossy(&bytes)))
    }

    /// A length-prefixed byte string that lives as long as the reader
    /// (names, header properties), charged to the signature budget.
    pub(crate) fn sig_bytes(&mut self, what: &'static str) -> crate::Result<Vec<u8>> {
        let len = self.stream.uint(what)?;
        let limit = self.limits.max_blob_size;
        if len > limit {
            return Err(self.stream.too_large(what, len, limit));
        }
        self.charge_sig(len.saturating_add(ENTRY_COST))?;
        self.stream.bytes(len, limit, what)
    }
}

/// Initial capacity for a vector of `n` elements read from the trace:
/// counts are untrusted, so only a small amount is reserved up front and the
/// vector grows with the data actually decoded.
pub(crate) fn capped_capacity(n: u64) -> usize {
    n.min(256) as usize
}
