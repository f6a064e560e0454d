//! Primitive reads (bytes, varints, floats, strings) over the decompressed
//! logical stream, one chunk in memory at a time.

use crate::container::Container;
use crate::error::{Error, Location, Result, Space};

/// Longest valid varint for a `u64`: ceil(64 / 7) bytes.
const MAX_VARINT_BYTES: u32 = 10;

/// The logical trace stream.
pub(crate) struct Stream {
    container: Container,
    /// Current decompressed chunk.
    buf: Vec<u8>,
    pos: usize,
    /// Stream offset of `buf[0]`.
    base: u64,
    eof: bool,
    /// Call being decoded, for error locations; maintained by the parser.
    pub(crate) call: Option<u32>,
}

impl Stream {
    pub(crate) fn new(container: Container) -> Self {
        Stream { container, buf: Vec::new(), pos: 0, base: 0, eof: false, call: None }
    }

    pub(crate) fn container(&self) -> &Container {
        &self.container
    }

    /// Current stream offset.
    pub(crate) fn offset(&self) -> u64 {
        self.base + self.pos as u64
    }

    /// Location of the next byte to be read.
    pub(crate) fn loc(&self) -> Location {
        Location { call: self.call, offset: self.offset(), space: Space::Stream }
    }

    pub(crate) fn truncated(&self, what: &'static str) -> Error {
        Error::Truncated { at: self.loc(), what }
    }

    pub(crate) fn corrupt(&self, what: impl Into<String>) -> Error {
        Error::Corrupt { at: self.loc(), what: what.into() }
    }

    pub(crate) fn too_large(&self, what: &'static str, len: u64, limit: u64) -> Error {
        Error::TooLarge { at: self.loc(), what, len, limit }
    }

    /// Make sure at least one unread byte is buffered; `false` at end of stream.
    fn fill(&mut self) -> Result<bool> {
        // Each iteration either returns or consumes one container chunk, and
        // the container consumes file bytes per chunk, so this terminates.
        while self.pos >= self.buf.len() {
            if self.eof {
                return Ok(false);
            }
            self.base += self.buf.len() as u64;
            self.pos = 0;
            let call = self.call;
            if !self.container.next_chunk(&mut self.buf).map_err(|e| e.with_call(call))? {
                self.eof = true;
                return Ok(false);
            }
        }
        Ok(true)
    }

    /// Next byte, or `None` at a clean end of stream (only legal between events).
    #[inline]
    pub(crate) fn try_byte(&mut self) -> Result<Option<u8>> {
        // Fast path: the byte is in the current chunk (all but one byte per chunk).
        if let Some(&b) = self.buf.get(self.pos) {
            self.pos += 1;
            return Ok(Some(b));
        }
        self.try_byte_slow()
    }

    #[cold]
    fn try_byte_slow(&mut self) -> Result<Option<u8>> {
        if !self.fill()? {
            return Ok(None);
        }
        let b = self.buf[self.pos];
        self.pos += 1;
        Ok(Some(b))
    }

    /// Next byte; end of stream is an error.
    #[inline]
    pub(crate) fn byte(&mut self, what: &'static str) -> Result<u8> {
        self.try_byte()?.ok_or_else(|| self.truncated(what))
    }

    /// Unsigned LEB128 varint.
    #[inline]
    pub(crate) fn uint(&mut self, what: &'static str) -> Result<u64> {
        // Fast path: a varint of up to 9 bytes wholly inside the current chunk
        // (nearly all of them: call numbers, ids, lengths, small integers).
        let rest = self.buf.get(self.pos..).unwrap_or_default();
        let mut value = 0u64;
        for (i, &b) in rest.iter().take(9).enumerate() {
            value |= u64::from(b & 0x7f) << (7 * i);
            if b & 0x80 == 0 {
                self.pos += i + 1;
                return Ok(value);
            }
        }
        self.uint_slow(what)
    }

    /// [`uint`](Self::uint) across a chunk boundary, or 10-byte and bad varints.
    #[cold]
    fn uint_slow(&mut self, what: &'static str) -> Result<u64> {
        let start = self.loc();
        let mut value = 0u64;
        for i in 0..MAX_VARINT_BYTES {
            let b = self.byte(what)?;
            let bits = u64::from(b & 0x7f);
            let shift = 7 * i;
            // The tenth byte may only carry the single remaining bit.
            if shift == 63 && bits > 1 {
                return Err(Error::Corrupt { at: start, what: format!("varint overflows 64 bits ({what})") });
            }
            value |= bits << shift;
            if b & 0x80 == 0 {
                return Ok(value);
            }
        }
        Err(Error::Corrupt { at: start, what: format!("varint longer than {MAX_VARINT_BYTES} bytes ({what})") })
    }

    /// A varint that must fit a `u32` (call and thread numbers).
    #[inline]
    pub(crate) fn uint32(&mut self, what: &'static str) -> Result<u32> {
        let v = self.uint(what)?;
        match u32::try_from(v) {
            Ok(v) => Ok(v),
            Err(_) => Err(self.not_u32(what, v)),
        }
    }

    /// The error of [`uint32`](Self::uint32), located at the varint just read (its
    /// offset follows from its value: it was read in full). Out of line: the read
    /// itself runs twice per call.
    #[cold]
    fn not_u32(&self, what: &'static str, v: u64) -> Error {
        let len = u64::from((64 - v.leading_zeros()).div_ceil(7).max(1));
        let at = Location { call: self.call, offset: self.offset() - len, space: Space::Stream };
        Error::Corrupt { at, what: format!("{what} {v} does not fit 32 bits") }
    }

    /// Consumes the byte `tag` followed by the varint `value` when the current chunk holds
    /// exactly those next (a leave event of the call just entered); else consumes nothing.
    #[inline]
    pub(crate) fn take_tagged_uint(&mut self, tag: u8, value: u64) -> bool {
        let rest = self.buf.get(self.pos..).unwrap_or_default();
        if rest.first() != Some(&tag) {
            return false;
        }
        let mut v = 0u64;
        for (i, &b) in rest[1..].iter().take(9).enumerate() {
            v |= u64::from(b & 0x7f) << (7 * i);
            if b & 0x80 == 0 {
                if v != value {
                    return false;
                }
                self.pos += i + 2;
                return true;
            }
        }
        false
    }

    /// The next byte without consuming it, when it is in the current chunk.
    #[inline]
    pub(crate) fn peek(&self) -> Option<u8> {
        self.buf.get(self.pos).copied()
    }

    /// A float's four bytes right after the next byte (its tag), when the current chunk
    /// holds all five: consumes them.
    #[inline]
    pub(crate) fn tagged_f32(&mut self) -> Option<f32> {
        let b = self.buf.get(self.pos + 1..self.pos + 5)?;
        let f = f32::from_le_bytes([b[0], b[1], b[2], b[3]]);
        self.pos += 5;
        Some(f)
    }

    /// Fill `out` exactly.
    fn exact(&mut self, out: &mut [u8], what: &'static str) -> Result<()> {
        let mut n = 0;
        while n < out.len() {
            if !self.fill()? {
                return Err(self.truncated(what));
            }
            let k = (out.len() - n).min(self.buf.len() - self.pos);
            out[n..n + k].copy_from_slice(&self.buf[self.pos..self.pos + k]);
            self.pos += k;
            n += k;
        }
        Ok(())
    }

    #[inline]
    pub(crate) fn f32(&mut self, what: &'static str) -> Result<f32> {
        if let Some(b) = self.buf.get(self.pos..self.pos + 4) {
            self.pos += 4;
            return Ok(f32::from_le_bytes([b[0], b[1], b[2], b[3]]));
        }
        let mut b = [0u8; 4];
        self.exact(&mut b, what)?;
        Ok(f32::from_le_bytes(b))
    }

    pub(crate) fn f64(&mut self, what: &'static str) -> Result<f64> {
        let mut b = [0u8; 8];
        self.exact(&mut b, what)?;
        Ok(f64::from_le_bytes(b))
    }

    /// `len` raw bytes, refusing lengths over `limit`.
    ///
    /// The buffer grows with the data actually present (one chunk at a time),
    /// so a forged length that passes the limit still fails with `Truncated`
    /// at the end of the stream instead of allocating it up front.
    pub(crate) fn bytes(&mut self, len: u64, limit: u64, what: &'static str) -> Result<Vec<u8>> {
        if len > limit {
            return Err(self.too_large(what, len, limit));
        }
        // `len <= limit`, and limits are sized for memory, so this fits usize
        // on any platform that could hold the data.
        let len = usize::try_from(len).map_err(|_| self.too_large(what, len, limit))?;
        let mut out = Vec::new();
        while out.len() < len {
            if !self.fill()? {
                return Err(self.truncated(what));
            }
            let k = (len - out.len()).min(self.buf.len() - self.pos);
            // A failed allocation is an error, not an abort.
            out.try_reserve(k).map_err(|_| self.too_large(what, len as u64, limit))?;
            out.extend_from_slice(&self.buf[self.pos..self.pos + k]);
            self.pos += k;
        }
        Ok(out)
    }
}
