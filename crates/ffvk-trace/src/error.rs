//! Error type of the trace reader.

use std::fmt;

/// Which byte space an offset in a [`Location`] refers to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Space {
    /// Offset in the (compressed) file as stored on disk.
    File,
    /// Offset in the decompressed logical trace stream.
    Stream,
}

/// Where in the trace an error happened.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Location {
    /// Number of the call being decoded, if the error happened inside an
    /// event (`None` in the header, or between events).
    pub call: Option<u32>,
    /// Byte offset of the failing read.
    pub offset: u64,
    /// Whether `offset` counts compressed file bytes or decompressed stream bytes.
    pub space: Space,
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.call {
            Some(no) => write!(f, "call {no}, ")?,
            None => write!(f, "outside any call, ")?,
        }
        let space = match self.space {
            Space::File => "file",
            Space::Stream => "stream",
        };
        write!(f, "{space} offset {}", self.offset)
    }
}

/// Everything that can go wrong while reading a trace.
///
/// Every variant raised while decoding names the [`Location`] (call number and
/// byte offset), so a broken trace can be inspected with a hex editor or
/// `apitrace dump --calls=N`.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The underlying file could not be opened or read.
    #[error("I/O error ({at}): {source}")]
    Io {
        /// Where the read failed.
        at: Location,
        /// The OS error.
        #[source]
        source: std::io::Error,
    },
    /// The file does not start with any known trace container magic.
    #[error("not an apitrace trace: unrecognised magic bytes {found:02x?} (brotli-compressed traces have no magic and are not supported; `apitrace repack --snappy` converts them)")]
    BadMagic {
        /// The first bytes of the file (up to four).
        found: Vec<u8>,
    },
    /// The container is a known apitrace format this reader cannot decode.
    #[error("unsupported trace compression: {0}")]
    UnsupportedCompression(&'static str),
    /// The stream's version number is newer than this reader understands, or
    /// the semantic version is inconsistent with it.
    #[error(
        "unsupported trace format version {version} (semantic {semantic:?}); this reader handles versions 0 to {max}"
    )]
    UnknownVersion {
        /// Format version found in the header.
        version: u64,
        /// Semantic version found in the header (versions 6 and later).
        semantic: Option<u64>,
        /// Newest version this reader supports.
        max: u32,
    },
    /// The file or stream ended in the middle of a chunk, event or value.
    #[error("trace truncated ({at}): {what}")]
    Truncated {
        /// Where the data ran out.
        at: Location,
        /// What was being read.
        what: &'static str,
    },
    /// The data is inconsistent (unknown tag, bad compression data, overflow).
    #[error("corrupt trace ({at}): {what}")]
    Corrupt {
        /// Where the corruption was detected.
        at: Location,
        /// Description of the problem.
        what: String,
    },
    /// A length field exceeds one of the reader's [`Limits`](crate::Limits);
    /// reported instead of attempting a huge allocation.
    #[error("trace length field too large ({at}): {what} of {len} bytes exceeds the limit of {limit}")]
    TooLarge {
        /// Where the length was read.
        at: Location,
        /// Which kind of length it was.
        what: &'static str,
        /// The length found.
        len: u64,
        /// The configured limit.
        limit: u64,
    },
}

impl Error {
    /// The location of the error, when it happened while decoding.
    pub fn location(&self) -> Option<Location> {
        match self {
            Error::Io { at, .. }
            | Error::Truncated { at, .. }
            | Error::Corrupt { at, .. }
            | Error::TooLarge { at, .. } => Some(*at),
            Error::BadMagic { .. } | Error::UnsupportedCompression(_) | Error::UnknownVersion { .. } => None,
        }
    }

    /// Attach a call number to an error raised below the event parser (the
    /// container layer does not know which call it is decompressing for).
    pub(crate) fn with_call(mut self, call: Option<u32>) -> Self {
        match &mut self {
            Error::Io { at, .. }
            | Error::Truncated { at, .. }
            | Error::Corrupt { at, .. }
            | Error::TooLarge { at, .. } => {
                if at.call.is_none() {
                    at.call = call;
                }
            }
            Error::BadMagic { .. } | Error::UnsupportedCompression(_) | Error::UnknownVersion { .. } => {}
        }
        self
    }
}

/// Result alias of this crate.
pub type Result<T, E = Error> = std::result::Result<T, E>;
