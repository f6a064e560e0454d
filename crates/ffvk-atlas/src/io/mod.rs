//! Mesh readers (OBJ, STL, PLY, OFF) and the OBJ writer.
//!
//! All readers produce a [`RawMesh`]: positions exactly as stored in the file
//! and triangles (polygons are ear-clipped).  Readers validate indices, counts
//! and finiteness so that later stages can assume a well-formed index buffer.

mod obj;
mod off;
mod ply;
mod stl;

pub use obj::write_obj;

use crate::error::{AtlasError, Result};
use std::path::Path;

/// Upper bound on vertices / faces accepted from a file.  Protects against
/// absurd declared counts (e.g. `OFF` headers claiming 10^12 vertices).
pub const MAX_ELEMENTS: u64 = 20_000_000;

/// A triangle mesh as read from disk.
#[derive(Debug, Clone, Default)]
pub struct RawMesh {
    /// Vertex positions, in file order.
    pub positions: Vec<[f64; 3]>,
    /// Triangles as indices into `positions`.
    pub triangles: Vec<[u32; 3]>,
    /// Texture coordinates (`vt` lines of an OBJ), if any.
    pub uvs: Vec<[f64; 2]>,
    /// Per-triangle indices into `uvs` (None for a face without `vt`).
    pub uv_triangles: Vec<Option<[u32; 3]>>,
}

/// Reads a mesh, choosing the parser from the file extension (falling back
/// to content sniffing).
pub fn read_mesh(path: &Path) -> Result<RawMesh> {
    let bytes = std::fs::read(path).map_err(|source| AtlasError::Io { path: path.to_path_buf(), source })?;
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
    let mesh = match ext.as_str() {
        "obj" => obj::parse(&bytes)?,
        "stl" => stl::parse(&bytes)?,
        "ply" => ply::parse(&bytes)?,
        "off" => off::parse(&bytes)?,
        _ => sniff(&bytes)?,
    };
    check(&mesh)?;
    Ok(mesh)
}

/// Parses from memory given a format name (`obj`, `stl`, `ply`, `off`).
pub fn parse_mesh(bytes: &[u8], format: &str) -> Result<RawMesh> {
    let mesh = match format {
        "obj" => obj::parse(bytes)?,
        "stl" => stl::parse(bytes)?,
        "ply" => ply::parse(bytes)?,
        "off" => off::parse(bytes)?,
        other => return Err(AtlasError::UnsupportedFormat(other.to_string())),
    };
    check(&mesh)?;
    Ok(mesh)
}

fn sniff(bytes: &[u8]) -> Result<RawMesh> {
    if bytes.starts_with(b"ply") {
        ply::parse(bytes)
    } else if bytes.starts_with(b"OFF") {
        off::parse(bytes)
    } else if bytes.starts_with(b"solid") || stl::looks_binary(bytes) {
        stl::parse(bytes)
    } else {
        Err(AtlasError::UnsupportedFormat("unknown extension and content".into()))
    }
}

/// Shared post-conditions: finite coordinates, at least one triangle.
fn check(mesh: &RawMesh) -> Result<()> {
    crate::mesh::check_coordinates(&mesh.positions)?;
    if mesh.triangles.is_empty() {
        return Err(AtlasError::NoTriangles(format!("{} vertices but no faces", mesh.positions.len())));
    }
    Ok(())
}

/// Rejects declared counts that cannot fit in a file of `bytes` bytes when
/// each element needs at least `min_bytes` bytes.
pub(crate) fn plausible(what: &'static str, count: u64, min_bytes: u64, bytes: usize) -> Result<()> {
    let bytes = bytes as u64;
    if count > MAX_ELEMENTS || count.saturating_mul(min_bytes) > bytes {
        return Err(AtlasError::TooLarge { what, count, bytes });
    }
    Ok(())
}

/// Triangulates one polygon (indices already validated) by ear clipping in
/// the plane of its Newell normal; falls back to a fan for degenerate input.
/// Ear clipping rather than a fan because concave polygons (which real OBJ
/// files contain) would otherwise produce folded triangles.
pub(crate) fn triangulate(positions: &[[f64; 3]], poly: &[u32], out: &mut Vec<[u32; 3]>) {
    let n = poly.len();
    if n < 3 {
        return;
    }
    if n == 3 {
        out.push([poly[0], poly[1], poly[2]]);
        return;
    }
    let p = |i: usize| positions[poly[i] as usize];
    // Newell normal picks the projection plane.
    let mut nrm = [0.0f64; 3];
    for i in 0..n {
        let a = p(i);
        let b = p((i + 1) % n);
        nrm[0] += (a[1] - b[1]) * (a[2] + b[2]);
        nrm[1] += (a[2] - b[2]) * (a[0] + b[0]);
        nrm[2] += (a[0] - b[0]) * (a[1] + b[1]);
    }
    let ax = (0..3).max_by(|&a, &b| nrm[a].abs().total_cmp(&nrm[b].abs())).unwrap_or(2);
    let (u, v) = ((ax + 1) % 3, (ax + 2) % 3);
    let sign = if nrm[ax] >= 0.0 { 1.0 } else { -1.0 };
    let pts: Vec<[f64; 2]> = (0..n).map(|i| [p(i)[u], p(i)[v]]).collect();
    let cross =
        |a: [f64; 2], b: [f64; 2], c: [f64; 2]| sign * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
    let mut ring: Vec<usize> = (0..n).collect();
    if n > 64 || nrm.iter().all(|c| *c == 0.0) {
        fan(poly, out);
        return;
    }
    while ring.len() > 3 {
        let m = ring.len();
        let mut clipped = false;
        for k in 0..m {
            let (ia, ib, ic) = (ring[(k + m - 1) % m], ring[k], ring[(k + 1) % m]);
            let (a, b, c) = (pts[ia], pts[ib], pts[ic]);
            if cross(a, b, c) <= 0.0 {
                continue;
            }
            let inside = ring.iter().any(|&j| {
                j != ia
                    && j != ib
                    && j != ic
                    && cross(a, b, pts[j]) >= 0.0
                    && cross(b, c, pts[j]) >= 0.0
                    && cross(c, a, pts[j]) >= 0.0
            });
            if !inside {
                out.push([poly[ia], poly[ib], poly[ic]]);
                ring.remove(k);
                clipped = true;
                break;
            }
        }
        if !clipped {
            let rest: Vec<u32> = ring.iter().map(|&i| poly[i]).collect();
            fan(&rest, out);
            return;
        }
    }
    out.push([poly[ring[0]], poly[ring[1]], poly[ring[2]]]);
}

fn fan(poly: &[u32], out: &mut Vec<[u32; 3]>) {
    for i in 1..poly.len().saturating_sub(1) {
        out.push([poly[0], poly[i], poly[i + 1]]);
    }
}

/// Decodes text that may be UTF-16 (with BOM) or UTF-8 / Latin-1.
pub(crate) fn decode_text(bytes: &[u8]) -> String {
    let utf16 = |be: bool| {
        let units: Vec<u16> = bytes[2..]
            .chunks_exact(2)
            .map(|c| if be { u16::from_be_bytes([c[0], c[1]]) } else { u16::from_le_bytes([c[0], c[1]]) })
            .collect();
        String::from_utf16_lossy(&units)
    };
    if bytes.starts_with(&[0xFE, 0xFF]) {
        utf16(true)
    } else if bytes.starts_with(&[0xFF, 0xFE]) {
        utf16(false)
    } else {
        let b = bytes.strip_prefix(&[0xEF, 0xBB, 0xBF]).unwrap_or(bytes);
        String::from_utf8_lossy(b).into_owned()
    }
}

/// Parses a float token, naming the line on failure.  Like C `strtod`
/// (which assimp and most OBJ loaders use), a token with trailing junk such
/// as `3.1+e2` yields its longest numeric prefix (`3.1`); a token without
/// any numeric prefix is an error.
pub(crate) fn num(tok: Option<&str>, line: usize) -> Result<f64> {
    let t = tok.ok_or_else(|| AtlasError::parse(line, "missing number"))?;
    if let Ok(v) = t.parse::<f64>() {
        return Ok(v);
    }
    let b = t.as_bytes();
    let mut i = 0;
    let digits = |i: &mut usize| {
        let s = *i;
        while *i < b.len() && b[*i].is_ascii_digit() {
            *i += 1;
        }
        *i > s
    };
    if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
        i += 1;
    }
    let mut any = digits(&mut i);
    if i < b.len() && b[i] == b'.' {
        i += 1;
        any |= digits(&mut i);
    }
    if any && i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        let mut j = i + 1;
        if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
            j += 1;
        }
        if digits(&mut j) {
            i = j;
        }
    }
    match t[..i].parse::<f64>() {
        Ok(v) if any => Ok(v),
        _ => Err(AtlasError::parse(line, format!("bad number '{t}'"))),
    }
}
