//! Error type shared by every stage of the atlas pipeline.

use std::path::PathBuf;

/// Everything that can go wrong between reading a mesh and writing an atlas.
///
/// Malformed user input always ends up here (never in a panic), so the CLI can
/// print one clear line and exit non-zero.
#[derive(Debug, thiserror::Error)]
pub enum AtlasError {
    /// The file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// File involved.
        path: PathBuf,
        /// Underlying OS error.
        source: std::io::Error,
    },
    /// The file extension / magic is not one of OBJ, STL, PLY, OFF.
    #[error("unsupported mesh format: {0}")]
    UnsupportedFormat(String),
    /// Syntax error in the mesh file.
    #[error("parse error at line {line}: {msg}")]
    Parse {
        /// 1-based line (0 for binary data).
        line: usize,
        /// What was wrong.
        msg: String,
    },
    /// A face refers to a vertex that does not exist.
    #[error("face {face} refers to vertex {index}, but there are only {count} vertices")]
    IndexOutOfRange {
        /// Face number (0-based, after triangulation of earlier faces).
        face: usize,
        /// Offending index as written in the file.
        index: i64,
        /// Number of vertices defined.
        count: usize,
    },
    /// A coordinate is NaN or infinite.
    #[error("vertex {0} has a non-finite coordinate")]
    NonFinite(usize),
    /// A coordinate is finite but so large that areas and stretch (products of
    /// several coordinates) would overflow.
    #[error("vertex {vertex} has coordinate {value:e}, out of the supported range ±{limit:e}")]
    CoordinateOutOfRange {
        /// Vertex index.
        vertex: usize,
        /// The coordinate.
        value: f64,
        /// [`crate::mesh::MAX_COORDINATE`].
        limit: f64,
    },
    /// Declared element counts exceed what the file (or memory) can hold.
    #[error("declared count {count} of {what} is implausible for a file of {bytes} bytes")]
    TooLarge {
        /// Which element.
        what: &'static str,
        /// Declared count.
        count: u64,
        /// File size.
        bytes: u64,
    },
    /// Nothing to parametrize: no (non-degenerate) triangles.
    #[error("mesh has no usable triangles ({0})")]
    NoTriangles(String),
    /// UV input for scoring is missing or inconsistent.
    #[error("cannot score UVs: {0}")]
    BadUv(String),
    /// The charts cannot be packed at the requested resolution/padding.
    #[error("cannot pack {charts} charts into {resolution}x{resolution} with padding {padding}")]
    PackFailed {
        /// Number of charts.
        charts: usize,
        /// Atlas resolution.
        resolution: u32,
        /// Gutter in texels.
        padding: u32,
    },
    /// Invalid option value.
    #[error("invalid option: {0}")]
    InvalidOption(String),
    /// Image encoding failed.
    #[error("image: {0}")]
    Image(String),
}

/// Convenience alias.
pub type Result<T> = std::result::Result<T, AtlasError>;

impl AtlasError {
    pub(crate) fn parse(line: usize, msg: impl Into<String>) -> Self {
        AtlasError::Parse { line, msg: msg.into() }
    }
}
