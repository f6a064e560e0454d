//! A minimal writer of apitrace traces (version 6, Snappy container), so
//! tests can replay exact call sequences without a C compiler or apitrace.

#![allow(dead_code)]

use std::path::Path;

/// A traced value.
#[derive(Clone, Debug)]
pub enum V {
    Null,
    Int(i64),
    Float(f32),
    Blob(Vec<u8>),
    /// An array (e.g. the output values of a glGet*).
    Array(Vec<V>),
    /// A boolean (apitrace's GLboolean outputs).
    Bool(bool),
}

/// Trace builder: each `call` is an enter and a leave event.
pub struct Trace {
    bytes: Vec<u8>,
    sigs: Vec<String>,
    calls: u32,
}

impl Default for Trace {
    fn default() -> Self {
        let mut t = Trace { bytes: Vec::new(), sigs: Vec::new(), calls: 0 };
        // Version 6, semantic version 6, no properties.
        t.uint(6).uint(6).uint(0);
        t
    }
}

impl Trace {
    fn uint(&mut self, mut v: u64) -> &mut Self {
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

    fn string(&mut self, s: &[u8]) {
        self.uint(s.len() as u64);
        self.bytes.extend_from_slice(s);
    }

    fn value(&mut self, v: &V) {
        match v {
            V::Null => self.bytes.push(0x00),
            V::Int(i) if *i < 0 => {
                self.bytes.push(0x03);
                self.uint(i.unsigned_abs());
            }
            V::Int(i) => {
                self.bytes.push(0x04);
                self.uint(*i as u64);
            }
            V::Float(f) => {
                self.bytes.push(0x05);
                self.bytes.extend_from_slice(&f.to_le_bytes());
            }
            V::Blob(b) => {
                self.bytes.push(0x08);
                self.string(b);
            }
            V::Array(items) => {
                self.bytes.push(0x0b);
                self.uint(items.len() as u64);
                for v in items {
                    self.value(v);
                }
            }
            V::Bool(b) => self.bytes.push(if *b { 0x02 } else { 0x01 }),
        }
    }

    /// Records `name(args) = ret`; returns the call number.
    pub fn call(&mut self, name: &str, args: &[V], ret: Option<V>) -> u32 {
        let no = self.enter(name, &args.iter().cloned().enumerate().map(|(i, v)| (i as u64, v)).collect::<Vec<_>>());
        self.bytes.push(0x01);
        self.uint(u64::from(no));
        if let Some(r) = ret {
            self.bytes.push(0x02);
            self.value(&r);
        }
        self.bytes.push(0x00);
        no
    }

    /// An enter event only (the call never leaves), with arguments at the
    /// given indices; returns the call number. The signature gets as many
    /// argument names as the highest index needs.
    pub fn enter(&mut self, name: &str, args: &[(u64, V)]) -> u32 {
        let no = self.calls;
        self.calls += 1;
        self.bytes.push(0x00);
        self.uint(0);
        match self.sigs.iter().position(|s| s == name) {
            Some(id) => {
                self.uint(id as u64);
            }
            None => {
                self.sigs.push(name.to_string());
                self.uint(self.sigs.len() as u64 - 1);
                self.string(name.as_bytes());
                let count = args.iter().map(|(i, _)| i + 1).max().unwrap_or(0).min(16) as usize;
                self.uint(count as u64);
                for i in 0..count {
                    self.string(format!("a{i}").as_bytes());
                }
            }
        }
        for (i, a) in args {
            self.bytes.push(0x01);
            self.uint(*i);
            self.value(a);
        }
        self.bytes.push(0x00);
        no
    }

    /// `glGetError() = traced`.
    pub fn get_error(&mut self, traced: u32) -> u32 {
        self.call("glGetError", &[], Some(V::Int(i64::from(traced))))
    }

    /// Writes the Snappy container.
    pub fn write(&self, path: &Path) {
        let mut out = b"at".to_vec();
        for piece in self.bytes.chunks(1 << 20) {
            let c = snap::raw::Encoder::new().compress_vec(piece).expect("snappy");
            out.extend_from_slice(&(c.len() as u32).to_le_bytes());
            out.extend_from_slice(&c);
        }
        std::fs::write(path, out).expect("write trace");
    }
}

/// Integer argument.
pub fn int(v: i64) -> V {
    V::Int(v)
}
