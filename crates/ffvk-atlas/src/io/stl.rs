//! STL reader (ASCII and binary).  STL stores unindexed triangles, so
//! vertices are welded by exact coordinate equality to recover topology;
//! this does not move any vertex.

use super::{num, plausible, RawMesh};
use crate::error::{AtlasError, Result};
use std::collections::HashMap;

/// True when the size matches the binary layout (80-byte header, count, 50
/// bytes per triangle).  Checked before the `solid` keyword because some
/// binary exporters start their header with "solid".
pub(super) fn looks_binary(bytes: &[u8]) -> bool {
    if bytes.len() < 84 {
        return false;
    }
    let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as u64;
    84 + 50 * n == bytes.len() as u64
}

struct Welder {
    ids: HashMap<[u64; 3], u32>,
    mesh: RawMesh,
}

impl Welder {
    fn vertex(&mut self, p: [f64; 3]) -> u32 {
        // -0.0 and 0.0 are the same point.
        let key = p.map(|c| if c == 0.0 { 0u64 } else { c.to_bits() });
        let next = self.mesh.positions.len() as u32;
        let id = *self.ids.entry(key).or_insert(next);
        if id == next {
            self.mesh.positions.push(p);
        }
        id
    }
}

pub(super) fn parse(bytes: &[u8]) -> Result<RawMesh> {
    let mut w = Welder { ids: HashMap::new(), mesh: RawMesh::default() };
    if looks_binary(bytes) {
        let n = (bytes.len() - 84) / 50;
        plausible("STL triangles", n as u64, 50, bytes.len())?;
        for t in 0..n {
            let rec = &bytes[84 + 50 * t..84 + 50 * t + 50];
            let mut tri = [0u32; 3];
            for (k, v) in tri.iter_mut().enumerate() {
                let f = |i: usize| {
                    let o = 12 + 12 * k + 4 * i;
                    f32::from_le_bytes([rec[o], rec[o + 1], rec[o + 2], rec[o + 3]]) as f64
                };
                *v = w.vertex([f(0), f(1), f(2)]);
            }
            w.mesh.triangles.push(tri);
        }
    } else if bytes.starts_with(b"solid") {
        let text = String::from_utf8_lossy(bytes);
        let mut corners: Vec<u32> = Vec::new();
        for (ln, raw) in text.lines().enumerate() {
            let line = ln + 1;
            let mut it = raw.split_whitespace();
            match it.next() {
                Some("vertex") => {
                    let p = [num(it.next(), line)?, num(it.next(), line)?, num(it.next(), line)?];
                    corners.push(w.vertex(p));
                }
                Some("endfacet") => {
                    if corners.len() != 3 {
                        return Err(AtlasError::parse(line, format!("facet with {} vertices", corners.len())));
                    }
                    w.mesh.triangles.push([corners[0], corners[1], corners[2]]);
                    corners.clear();
                }
                _ => {}
            }
            if w.mesh.triangles.len() as u64 > super::MAX_ELEMENTS {
                return Err(AtlasError::parse(line, "too many facets"));
            }
        }
    } else {
        return Err(AtlasError::UnsupportedFormat(
            "STL is neither ASCII ('solid') nor a consistent binary file".into(),
        ));
    }
    w.mesh.uv_triangles = vec![None; w.mesh.triangles.len()];
    Ok(w.mesh)
}
