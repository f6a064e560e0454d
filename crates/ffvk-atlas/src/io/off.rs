//! OFF reader (`OFF`, `COFF`, `NOFF`, ... headers; extra per-line fields
//! such as colours are ignored).

use super::{num, plausible, triangulate, RawMesh};
use crate::error::{AtlasError, Result};

pub(super) fn parse(bytes: &[u8]) -> Result<RawMesh> {
    let text = String::from_utf8_lossy(bytes);
    // Significant lines only, with their 1-based numbers, comments stripped.
    let mut lines = text.lines().enumerate().filter_map(|(i, l)| {
        let l = l.split('#').next().unwrap_or("").trim();
        (!l.is_empty()).then_some((i + 1, l))
    });
    let (hl, header) = lines.next().ok_or_else(|| AtlasError::parse(1, "empty OFF file"))?;
    let mut head = header.split_whitespace();
    let magic = head.next().unwrap_or("");
    if !magic.ends_with("OFF") {
        return Err(AtlasError::parse(hl, "missing OFF header"));
    }
    // Counts may follow the keyword on the same line.
    let rest: Vec<&str> = head.collect();
    let (cl, counts) = if rest.is_empty() {
        let (l, s) = lines.next().ok_or_else(|| AtlasError::parse(hl, "missing counts"))?;
        (l, s.split_whitespace().collect::<Vec<_>>())
    } else {
        (hl, rest)
    };
    let count = |i: usize| -> Result<u64> {
        counts.get(i).and_then(|t| t.parse::<u64>().ok()).ok_or_else(|| AtlasError::parse(cl, "bad vertex/face counts"))
    };
    let (nv, nf) = (count(0)?, count(1)?);
    // A vertex line needs at least "0 0 0\n", a face "3 0 0 0\n".
    plausible("OFF vertices", nv, 6, bytes.len())?;
    plausible("OFF faces", nf, 8, bytes.len())?;
    let mut m = RawMesh::default();
    for _ in 0..nv {
        let (l, s) = lines.next().ok_or_else(|| AtlasError::parse(0, "OFF ends inside vertex list"))?;
        let mut t = s.split_whitespace();
        m.positions.push([num(t.next(), l)?, num(t.next(), l)?, num(t.next(), l)?]);
    }
    for _ in 0..nf {
        let (l, s) = lines.next().ok_or_else(|| AtlasError::parse(0, "OFF ends inside face list"))?;
        let t: Vec<&str> = s.split_whitespace().collect();
        let n: usize = t.first().and_then(|x| x.parse().ok()).ok_or_else(|| AtlasError::parse(l, "bad face size"))?;
        if n < 3 || t.len() < n + 1 {
            return Err(AtlasError::parse(l, format!("face with {n} vertices / {} fields", t.len())));
        }
        let mut idx = Vec::with_capacity(n);
        for tok in &t[1..=n] {
            let v: i64 = tok.parse().map_err(|_| AtlasError::parse(l, format!("bad index '{tok}'")))?;
            if v < 0 || v as u64 >= nv {
                return Err(AtlasError::IndexOutOfRange { face: m.triangles.len(), index: v, count: nv as usize });
            }
            idx.push(v as u32);
        }
        triangulate(&m.positions, &idx, &mut m.triangles);
    }
    m.uv_triangles = vec![None; m.triangles.len()];
    Ok(m)
}
