//! Wavefront OBJ reader (positions, `vt`, polygonal faces) and writer.

use super::{decode_text, num, triangulate, RawMesh};
use crate::error::{AtlasError, Result};
use std::fmt::Write as _;

/// Resolves an OBJ index (1-based, or negative = relative to the end).
fn resolve(tok: &str, defined: usize, line: usize) -> Result<Option<i64>> {
    if tok.is_empty() {
        return Ok(None);
    }
    let i: i64 = tok.parse().map_err(|_| AtlasError::parse(line, format!("bad index '{tok}'")))?;
    match i {
        0 => Err(AtlasError::parse(line, "index 0 is invalid in OBJ")),
        i if i > 0 => Ok(Some(i - 1)),
        i => Ok(Some(defined as i64 + i)),
    }
}

pub(super) fn parse(bytes: &[u8]) -> Result<RawMesh> {
    let text = decode_text(bytes);
    let mut m = RawMesh::default();
    // Faces are kept as raw index lists until all vertices are known, since
    // some exporters reference vertices defined later in the file.
    let mut faces: Vec<(usize, Vec<i64>, Vec<Option<i64>>)> = Vec::new();
    for (ln, raw) in text.lines().enumerate() {
        let line = ln + 1;
        let mut it = raw.split_whitespace();
        match it.next() {
            Some("v") => {
                let p = [num(it.next(), line)?, num(it.next(), line)?, num(it.next(), line)?];
                m.positions.push(p);
                if m.positions.len() as u64 > super::MAX_ELEMENTS {
                    return Err(AtlasError::parse(line, "too many vertices"));
                }
            }
            Some("vt") => {
                let u = num(it.next(), line)?;
                let v = it.next().map(|t| num(Some(t), line)).transpose()?.unwrap_or(0.0);
                m.uvs.push([u, v]);
            }
            Some("f") => {
                let mut vs = Vec::new();
                let mut ts = Vec::new();
                for corner in it {
                    let mut parts = corner.split('/');
                    let v = resolve(parts.next().unwrap_or(""), m.positions.len(), line)?
                        .ok_or_else(|| AtlasError::parse(line, "face corner without vertex"))?;
                    vs.push(v);
                    ts.push(resolve(parts.next().unwrap_or(""), m.uvs.len(), line)?);
                }
                if vs.len() < 3 {
                    return Err(AtlasError::parse(line, format!("face with {} vertices (need at least 3)", vs.len())));
                }
                faces.push((line, vs, ts));
            }
            _ => {} // o, g, s, usemtl, mtllib, vn, l, p, comments: irrelevant here
        }
    }
    let nv = m.positions.len();
    let nt = m.uvs.len();
    for (_line, vs, ts) in faces {
        let face = m.triangles.len();
        let mut poly = Vec::with_capacity(vs.len());
        for &v in &vs {
            if v < 0 || v as usize >= nv {
                return Err(AtlasError::IndexOutOfRange { face, index: v + 1, count: nv });
            }
            poly.push(v as u32);
        }
        let tv: Option<Vec<u32>> =
            ts.iter().map(|t| t.filter(|&t| t >= 0 && (t as usize) < nt).map(|t| t as u32)).collect();
        let before = m.triangles.len();
        triangulate(&m.positions, &poly, &mut m.triangles);
        // Map each produced triangle's corners back to the polygon's vt.
        for tri in before..m.triangles.len() {
            let uv = tv.as_ref().and_then(|tv| {
                let t = m.triangles[tri];
                let mut out = [0u32; 3];
                for k in 0..3 {
                    let pos = poly.iter().position(|&p| p == t[k])?;
                    out[k] = tv[pos];
                }
                Some(out)
            });
            m.uv_triangles.push(uv);
        }
    }
    Ok(m)
}

/// Writes positions unchanged (shortest round-trip formatting), one `vt` per
/// distinct (vertex, UV) pair and `f v/vt` triangles in input order.
pub fn write_obj(positions: &[[f64; 3]], triangles: &[[u32; 3]], corner_uv: &[[[f64; 2]; 3]]) -> String {
    let mut s = String::with_capacity(positions.len() * 40 + triangles.len() * 60);
    s.push_str("# written by ffvk-atlas\n");
    for p in positions {
        let _ = writeln!(s, "v {} {} {}", p[0], p[1], p[2]);
    }
    // Deduplicate UVs per exact bit pattern; ids follow first use, so output order is deterministic.
    let mut ids = std::collections::HashMap::new();
    let mut order: Vec<[f64; 2]> = Vec::new();
    let mut faces = Vec::with_capacity(triangles.len());
    for (t, uv) in triangles.iter().zip(corner_uv) {
        let mut f = [0usize; 3];
        for k in 0..3 {
            let key = (uv[k][0].to_bits(), uv[k][1].to_bits());
            let next = order.len();
            let id = *ids.entry(key).or_insert(next);
            if id == next {
                order.push(uv[k]);
            }
            f[k] = id;
        }
        faces.push((t, f));
    }
    for uv in &order {
        let _ = writeln!(s, "vt {} {}", uv[0], uv[1]);
    }
    for (t, f) in faces {
        let _ = writeln!(s, "f {}/{} {}/{} {}/{}", t[0] + 1, f[0] + 1, t[1] + 1, f[1] + 1, t[2] + 1, f[2] + 1);
    }
    s
}
