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
    // Signatures are keyed by the writer's ids.
    pub(crate) functions: SigTable<FunctionSig>,
    pub(crate) enums: SigTable<EnumSig>,
    pub(crate) bitmasks: SigTable<BitmaskSig>,
    pub(crate) structs: SigTable<StructSig>,
    /// Backtrace frames, which are interned like signatures.
    pub(crate) frames: SigTable<StackFrame>,
    /// Bytes the call being decoded may still take ([`Limits::max_call_bytes`]).
    pub(crate) call_budget: u64,
    /// Bytes the signature tables may still take ([`Limits::max_signature_bytes`]).
    pub(crate) sig_budget: u64,
}

/// Ids below this are looked up in a vector: apitrace numbers signatures
/// densely from 0, and every call and most values look one up, so this
/// keeps hashing out of the per-call path.  Larger (forged or exotic) ids go
/// to a map, so a forged id cannot force a huge allocation (the vector is
/// at most 128 KiB).
const DENSE_IDS: u64 = 1 << 14;

/// Interned signatures (or backtrace frames) by the writer's id.
pub(crate) struct SigTable<T> {
    dense: Vec<Option<Arc<T>>>,
    sparse: HashMap<u64, Arc<T>>,
}

impl<T> Default for SigTable<T> {
    fn default() -> Self {
        SigTable { dense: Vec::new(), sparse: HashMap::new() }
    }
}

impl<T> SigTable<T> {
    #[inline]
    pub(crate) fn get(&self, id: &u64) -> Option<&Arc<T>> {
        if *id < DENSE_IDS {
            self.dense.get(*id as usize)?.as_ref()
        } else {
            self.sparse.get(id)
        }
    }

    pub(crate) fn insert(&mut self, id: u64, sig: Arc<T>) {
        if id < DENSE_IDS {
            let i = id as usize;
            if self.dense.len() <= i {
                self.dense.resize(i + 1, None);
            }
            self.dense[i] = Some(sig);
        } else {
            self.sparse.insert(id, sig);
        }
    }
}

/// Bookkeeping cost of one interned table entry (map slot, `Arc` header).
pub(crate) const ENTRY_COST: u64 = 64;

impl Parser {
    pub(crate) fn new(stream: Stream, limits: Limits) -> Self {
        Parser {
            stream,
            version: 0,
            limits,
            functions: SigTable::default(),
            enums: SigTable::default(),
            bitmasks: SigTable::default(),
            structs: SigTable::default(),
            frames: SigTable::default(),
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
