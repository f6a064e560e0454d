//! Compressed containers: turns a trace file into a sequence of decompressed
//! chunks of the logical trace stream.
//!
//! apitrace's default container is its own pre-"framing format" Snappy
//! layout: the magic `'a' 't'`, then chunks of a little-endian `u32`
//! compressed length followed by that many bytes of *raw* Snappy data.  The
//! writer compresses 1 MiB of stream per chunk, so decoding chunk by chunk
//! keeps memory bounded.  Older traces (and `apitrace repack --zlib`) use gzip.

use std::io::{self, Read};

use crate::error::{Error, Location, Result, Space};
use crate::Limits;

/// Compression of a trace file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Compression {
    /// apitrace's chunked raw Snappy container (the default since apitrace 2).
    Snappy,
    /// gzip (old traces, or `apitrace repack --zlib`).
    Gzip,
}

/// How much decompressed data is pulled from the gzip decoder at a time.
const GZIP_CHUNK: u64 = 1 << 20;

/// Reader that counts the bytes taken from the file, so errors can name a
/// file offset even when a decoder sits between us and the file.
struct Counting<R> {
    inner: R,
    count: u64,
}

impl<R: Read> Read for Counting<R> {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        let n = self.inner.read(buf)?;
        self.count += n as u64;
        Ok(n)
    }
}

type BoxRead = Box<dyn Read + Send>;

/// gzip decoder over the whole file (magic bytes put back in front).
type GzDecoder = flate2::read::MultiGzDecoder<Counting<io::Chain<io::Cursor<Vec<u8>>, BoxRead>>>;

enum Inner {
    Snappy { file: Counting<BoxRead>, decoder: snap::raw::Decoder, compressed: Vec<u8> },
    // Boxed: the inflate state is large and only old traces use it.
    Gzip(Box<GzDecoder>),
}

/// Source of decompressed chunks.
pub(crate) struct Container {
    inner: Inner,
    /// Total file size when known (regular files): lets a forged chunk
    /// length be rejected before reading anything.
    file_len: Option<u64>,
    max_chunk: u64,
}

fn file_loc(offset: u64) -> Location {
    Location { call: None, offset, space: Space::File }
}

/// Read until `buf` is full or EOF; returns how many bytes were read.
fn read_full(r: &mut impl Read, buf: &mut [u8]) -> io::Result<usize> {
    let mut n = 0;
    while n < buf.len() {
        match r.read(&mut buf[n..]) {
            Ok(0) => break,
            Ok(k) => n += k,
            Err(e) if e.kind() == io::ErrorKind::Interrupted => {}
            Err(e) => return Err(e),
        }
    }
    Ok(n)
}

impl Container {
    /// Sniff the container format from the first bytes of `file`.
    pub(crate) fn new(mut file: BoxRead, file_len: Option<u64>, limits: &Limits) -> Result<Self> {
        let mut magic = [0u8; 4];
        let n = read_full(&mut file, &mut magic).map_err(|source| Error::Io { at: file_loc(0), source })?;
        let magic = &magic[..n];
        let max_chunk = limits.max_chunk_size;
        if magic.starts_with(b"at") {
            // Hand back the two bytes that followed the magic (they begin the
            // first chunk length).
            let rest: BoxRead = Box::new(io::Cursor::new(magic[2..].to_vec()).chain(file));
            return Ok(Container {
                inner: Inner::Snappy {
                    file: Counting { inner: rest, count: 2 },
                    decoder: snap::raw::Decoder::new(),
                    compressed: Vec::new(),
                },
                file_len,
                max_chunk,
            });
        }
        if magic.starts_with(&[0x1f, 0x8b]) {
            let whole = io::Cursor::new(magic.to_vec()).chain(file);
            return Ok(Container {
                inner: Inner::Gzip(Box::new(GzDecoder::new(Counting { inner: whole, count: 0 }))),
                file_len,
                max_chunk,
            });
        }
        if magic == [0x28, 0xb5, 0x2f, 0xfd] {
            return Err(Error::UnsupportedCompression("zstd"));
        }
        // Brotli streams have no magic, so they land here too.
        Err(Error::BadMagic { found: magic.to_vec() })
    }

    /// Which compression the file uses.
    pub(crate) fn compression(&self) -> Compression {
        match self.inner {
            Inner::Snappy { .. } => Compression::Snappy,
            Inner::Gzip(_) => Compression::Gzip,
        }
    }

    /// Replace `out` with the next decompressed chunk.  Returns `false` at a
    /// clean end of file (between chunks).  A chunk may decompress to nothing.
    pub(crate) fn next_chunk(&mut self, out: &mut Vec<u8>) -> Result<bool> {
        out.clear();
        match &mut self.inner {
            Inner::Snappy { file, decoder, compressed } => {
                let start = file.count;
                let mut len_bytes = [0u8; 4];
                let n = read_full(file, &mut len_bytes).map_err(|source| Error::Io { at: file_loc(start), source })?;
                if n == 0 {
                    return Ok(false);
                }
                if n < 4 {
                    return Err(Error::Truncated { at: file_loc(start), what: "snappy chunk length" });
                }
                let len = u64::from(u32::from_le_bytes(len_bytes));
                let data_at = start + 4;
                if len > self.max_chunk {
                    return Err(Error::TooLarge {
                        at: file_loc(start),
                        what: "compressed chunk",
                        len,
                        limit: self.max_chunk,
                    });
                }
                if let Some(total) = self.file_len {
                    if len > total.saturating_sub(data_at) {
                        return Err(Error::Truncated {
                            at: file_loc(start),
                            what: "snappy chunk extends past the end of the file",
                        });
                    }
                }
                compressed.clear();
                // `take` + `read_to_end` grows the buffer as data arrives, so
                // an unknown-size input with a forged length cannot make us
                // allocate more than what is really there.
                let got = file
                    .by_ref()
                    .take(len)
                    .read_to_end(compressed)
                    .map_err(|source| Error::Io { at: file_loc(data_at), source })?;
                if (got as u64) < len {
                    return Err(Error::Truncated { at: file_loc(data_at + got as u64), what: "snappy chunk data" });
                }
                let corrupt =
                    |e: snap::Error| Error::Corrupt { at: file_loc(data_at), what: format!("bad snappy chunk: {e}") };
                let raw_len = snap::raw::decompress_len(compressed).map_err(corrupt)?;
                if raw_len as u64 > self.max_chunk {
                    return Err(Error::TooLarge {
                        at: file_loc(data_at),
                        what: "decompressed chunk",
                        len: raw_len as u64,
                        limit: self.max_chunk,
                    });
                }
                out.resize(raw_len, 0);
                let n = decoder.decompress(compressed, out).map_err(corrupt)?;
                out.truncate(n);
                Ok(true)
            }
            Inner::Gzip(dec) => {
                let at = file_loc(dec.get_ref().count);
                let got = dec.by_ref().take(GZIP_CHUNK).read_to_end(out).map_err(|source| match source.kind() {
                    io::ErrorKind::UnexpectedEof => Error::Truncated { at, what: "gzip stream" },
                    io::ErrorKind::InvalidData | io::ErrorKind::InvalidInput => {
                        Error::Corrupt { at, what: format!("bad gzip data: {source}") }
                    }
                    _ => Error::Io { at, source },
                })?;
                Ok(got > 0)
            }
        }
    }
}
