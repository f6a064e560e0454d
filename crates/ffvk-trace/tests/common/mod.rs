//! Test helpers: a minimal writer of apitrace logical streams and
//! containers, so tests can build exact (and exactly broken) traces.

#![allow(dead_code)]

use ffvk_trace::{Call, Error, TraceReader};

/// Builder of a logical trace stream.
#[derive(Default, Clone)]
pub struct Stream {
    pub bytes: Vec<u8>,
}

impl Stream {
    /// Stream with a header for `version` (semantic = version; properties
    /// for version 6).
    pub fn new(version: u64, properties: &[(&str, &str)]) -> Self {
        let mut s = Stream::default();
        s.uint(version);
        if version >= 6 {
            s.uint(version);
            for (n, v) in properties {
                s.string(n.as_bytes());
                s.string(v.as_bytes());
            }
            s.string(b"");
        }
        s
    }

    pub fn byte(&mut self, b: u8) -> &mut Self {
        self.bytes.push(b);
        self
    }

    pub fn uint(&mut self, mut v: u64) -> &mut Self {
        loop {
            let b = (v & 0x7f) as u8;
            v >>= 7;
            if v == 0 {
                self.bytes.push(b);
                return self;
            }
            self.bytes.push(b | 0x80);
        }
    }

    pub fn string(&mut self, s: &[u8]) -> &mut Self {
        self.uint(s.len() as u64);
        self.bytes.extend_from_slice(s);
        self
    }

    /// Enter event (version >= 4 layout) with a full signature on first use.
    pub fn enter(&mut self, thread: u64, sig_id: u64, sig: Option<(&str, &[&str])>) -> &mut Self {
        self.byte(0x00).uint(thread).uint(sig_id);
        if let Some((name, args)) = sig {
            self.string(name.as_bytes()).uint(args.len() as u64);
            for a in args {
                self.string(a.as_bytes());
            }
        }
        self
    }

    pub fn leave(&mut self, call_no: u64) -> &mut Self {
        self.byte(0x01).uint(call_no)
    }

    /// `CALL_ARG index`; follow with a value.
    pub fn arg(&mut self, index: u64) -> &mut Self {
        self.byte(0x01).uint(index)
    }

    /// `CALL_RET`; follow with a value.
    pub fn ret(&mut self) -> &mut Self {
        self.byte(0x02)
    }

    pub fn end(&mut self) -> &mut Self {
        self.byte(0x00)
    }

    pub fn v_uint(&mut self, v: u64) -> &mut Self {
        self.byte(0x04).uint(v)
    }

    pub fn v_sint(&mut self, v: i64) -> &mut Self {
        if v < 0 {
            self.byte(0x03).uint(v.unsigned_abs())
        } else {
            self.byte(0x04).uint(v as u64)
        }
    }

    pub fn v_float(&mut self, v: f32) -> &mut Self {
        self.byte(0x05);
        self.bytes.extend_from_slice(&v.to_le_bytes());
        self
    }

    pub fn v_double(&mut self, v: f64) -> &mut Self {
        self.byte(0x06);
        self.bytes.extend_from_slice(&v.to_le_bytes());
        self
    }

    pub fn v_string(&mut self, s: &[u8]) -> &mut Self {
        self.byte(0x07).string(s)
    }

    pub fn v_blob(&mut self, s: &[u8]) -> &mut Self {
        self.byte(0x08).string(s)
    }

    /// Enum (version >= 3 layout), with the full signature when `values` is given.
    pub fn v_enum(&mut self, id: u64, values: Option<&[(&str, i64)]>, v: i64) -> &mut Self {
        self.byte(0x09).uint(id);
        if let Some(values) = values {
            self.uint(values.len() as u64);
            for (n, val) in values {
                self.string(n.as_bytes()).v_sint(*val);
            }
        }
        self.v_sint(v)
    }

    pub fn v_bitmask(&mut self, id: u64, flags: Option<&[(&str, u64)]>, v: u64) -> &mut Self {
        self.byte(0x0a).uint(id);
        if let Some(flags) = flags {
            self.uint(flags.len() as u64);
            for (n, bits) in flags {
                self.string(n.as_bytes()).uint(*bits);
            }
        }
        self.uint(v)
    }

    /// Array header; follow with `len` values.
    pub fn v_array(&mut self, len: u64) -> &mut Self {
        self.byte(0x0b).uint(len)
    }

    /// Struct header; follow with one value per member.
    pub fn v_struct(&mut self, id: u64, sig: Option<(&str, &[&str])>) -> &mut Self {
        self.byte(0x0c).uint(id);
        if let Some((name, members)) = sig {
            self.string(name.as_bytes()).uint(members.len() as u64);
            for m in members {
                self.string(m.as_bytes());
            }
        }
        self
    }

    pub fn v_pointer(&mut self, p: u64) -> &mut Self {
        self.byte(0x0d).uint(p)
    }

    pub fn v_null(&mut self) -> &mut Self {
        self.byte(0x00)
    }

    pub fn v_bool(&mut self, b: bool) -> &mut Self {
        self.byte(if b { 0x02 } else { 0x01 })
    }

    pub fn v_wstring(&mut self, s: &str) -> &mut Self {
        let units: Vec<u32> = s.chars().map(u32::from).collect();
        self.byte(0x0f).uint(units.len() as u64);
        for u in units {
            self.uint(u64::from(u));
        }
        self
    }
}

/// Wrap a logical stream in apitrace's Snappy container, `chunk` stream
/// bytes per chunk.
pub fn snappy(stream: &[u8], chunk: usize) -> Vec<u8> {
    let mut out = b"at".to_vec();
    let mut enc = snap::raw::Encoder::new();
    for piece in stream.chunks(chunk.max(1)) {
        let c = enc.compress_vec(piece).expect("snappy compress");
        out.extend_from_slice(&(c.len() as u32).to_le_bytes());
        out.extend_from_slice(&c);
    }
    out
}

/// Decompress apitrace's Snappy container (trusted input: test fixtures).
pub fn unsnappy(file: &[u8]) -> Vec<u8> {
    assert_eq!(&file[..2], b"at");
    let mut pos = 2;
    let mut out = Vec::new();
    let mut dec = snap::raw::Decoder::new();
    while pos < file.len() {
        let len = u32::from_le_bytes(file[pos..pos + 4].try_into().unwrap()) as usize;
        pos += 4;
        out.extend(dec.decompress_vec(&file[pos..pos + len]).expect("snappy"));
        pos += len;
    }
    out
}

/// Read every call; returns the calls and the error that ended the trace, if any.
/// Also checks the iterator stays ended after it.
pub fn read_all(file: Vec<u8>) -> (Vec<Call>, Option<Error>) {
    let mut reader = match TraceReader::from_bytes(file) {
        Ok(r) => r,
        Err(e) => return (Vec::new(), Some(e)),
    };
    let mut calls = Vec::new();
    let mut err = None;
    for c in reader.by_ref() {
        match c {
            Ok(c) => {
                assert!(err.is_none(), "call yielded after an error");
                calls.push(c);
            }
            Err(e) => {
                assert!(err.is_none(), "two errors");
                err = Some(e);
            }
        }
    }
    assert!(reader.next().is_none(), "iterator must stay ended");
    (calls, err)
}

/// Tiny deterministic PRNG (xorshift64*), so fuzz-style tests are reproducible.
pub struct Rng(pub u64);

impl Rng {
    pub fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    pub fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}
