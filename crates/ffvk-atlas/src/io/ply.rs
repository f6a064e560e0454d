//! PLY reader: ASCII and binary (both endiannesses); reads `vertex` x/y/z and
//! the first list property of `face`, skipping every other element.

use super::{plausible, triangulate, RawMesh};
use crate::error::{AtlasError, Result};

#[derive(Clone, Copy, PartialEq)]
enum Fmt {
    Ascii,
    Le,
    Be,
}

#[derive(Clone, Copy)]
enum Ty {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Ty {
    fn parse(s: &str, line: usize) -> Result<Ty> {
        Ok(match s {
            "char" | "int8" => Ty::I8,
            "uchar" | "uint8" => Ty::U8,
            "short" | "int16" => Ty::I16,
            "ushort" | "uint16" => Ty::U16,
            "int" | "int32" => Ty::I32,
            "uint" | "uint32" => Ty::U32,
            "float" | "float32" => Ty::F32,
            "double" | "float64" => Ty::F64,
            _ => return Err(AtlasError::parse(line, format!("unknown PLY type '{s}'"))),
        })
    }
    fn size(self) -> usize {
        match self {
            Ty::I8 | Ty::U8 => 1,
            Ty::I16 | Ty::U16 => 2,
            Ty::I32 | Ty::U32 | Ty::F32 => 4,
            Ty::F64 => 8,
        }
    }
}

struct Prop {
    name: String,
    ty: Ty,
    list: Option<Ty>, // count type when this is a list
}

struct Element {
    name: String,
    count: u64,
    props: Vec<Prop>,
}

/// Sequential reader over the body (tokens for ASCII, bytes for binary).
struct Body<'a> {
    fmt: Fmt,
    bytes: &'a [u8],
    pos: usize,
    tokens: std::str::SplitAsciiWhitespace<'a>,
}

impl Body<'_> {
    fn read(&mut self, ty: Ty) -> Result<f64> {
        if self.fmt == Fmt::Ascii {
            let t = self.tokens.next().ok_or_else(|| AtlasError::parse(0, "PLY body ends early"))?;
            return t.parse::<f64>().map_err(|_| AtlasError::parse(0, format!("bad PLY number '{t}'")));
        }
        let n = ty.size();
        let b = self.bytes.get(self.pos..self.pos + n).ok_or_else(|| AtlasError::parse(0, "PLY body ends early"))?;
        self.pos += n;
        let mut a = [0u8; 8];
        a[..n].copy_from_slice(b);
        if self.fmt == Fmt::Be {
            a[..n].reverse();
        }
        Ok(match ty {
            Ty::I8 => a[0] as i8 as f64,
            Ty::U8 => a[0] as f64,
            Ty::I16 => i16::from_le_bytes([a[0], a[1]]) as f64,
            Ty::U16 => u16::from_le_bytes([a[0], a[1]]) as f64,
            Ty::I32 => i32::from_le_bytes([a[0], a[1], a[2], a[3]]) as f64,
            Ty::U32 => u32::from_le_bytes([a[0], a[1], a[2], a[3]]) as f64,
            Ty::F32 => f32::from_le_bytes([a[0], a[1], a[2], a[3]]) as f64,
            Ty::F64 => f64::from_le_bytes(a),
        })
    }
}

pub(super) fn parse(bytes: &[u8]) -> Result<RawMesh> {
    let end = find(bytes, b"end_header").ok_or_else(|| AtlasError::parse(0, "PLY without end_header"))?;
    let header = String::from_utf8_lossy(&bytes[..end]);
    let mut body_start = end + b"end_header".len();
    // The header ends with "\n" or "\r\n".
    if bytes.get(body_start) == Some(&b'\r') {
        body_start += 1;
    }
    if bytes.get(body_start) == Some(&b'\n') {
        body_start += 1;
    }
    let mut fmt = None;
    let mut elems: Vec<Element> = Vec::new();
    for (ln, raw) in header.lines().enumerate() {
        let line = ln + 1;
        let t: Vec<&str> = raw.split_whitespace().collect();
        match t.as_slice() {
            ["format", f, ..] => {
                fmt = Some(match *f {
                    "ascii" => Fmt::Ascii,
                    "binary_little_endian" => Fmt::Le,
                    "binary_big_endian" => Fmt::Be,
                    _ => return Err(AtlasError::parse(line, format!("unknown PLY format '{f}'"))),
                })
            }
            ["element", name, count] => {
                let count: u64 = count.parse().map_err(|_| AtlasError::parse(line, "bad element count"))?;
                plausible("PLY elements", count, 1, bytes.len())?;
                elems.push(Element { name: name.to_string(), count, props: Vec::new() });
            }
            ["property", "list", cty, ity, name] => {
                let e = elems.last_mut().ok_or_else(|| AtlasError::parse(line, "property before element"))?;
                e.props.push(Prop {
                    name: name.to_string(),
                    ty: Ty::parse(ity, line)?,
                    list: Some(Ty::parse(cty, line)?),
                });
            }
            ["property", ty, name] => {
                let e = elems.last_mut().ok_or_else(|| AtlasError::parse(line, "property before element"))?;
                e.props.push(Prop { name: name.to_string(), ty: Ty::parse(ty, line)?, list: None });
            }
            _ => {}
        }
    }
    let fmt = fmt.ok_or_else(|| AtlasError::parse(0, "PLY without format line"))?;
    let body = &bytes[body_start.min(bytes.len())..];
    let text = if fmt == Fmt::Ascii {
        std::str::from_utf8(body).map_err(|_| AtlasError::parse(0, "PLY ASCII body is not text"))?
    } else {
        ""
    };
    let mut rd = Body { fmt, bytes: body, pos: 0, tokens: text.split_ascii_whitespace() };
    let mut m = RawMesh::default();
    let mut polys: Vec<Vec<i64>> = Vec::new();
    for e in &elems {
        let xyz: Vec<Option<usize>> =
            ["x", "y", "z"].iter().map(|n| e.props.iter().position(|p| p.name == *n)).collect();
        let face_list = e
            .props
            .iter()
            .position(|p| p.list.is_some() && (p.name == "vertex_indices" || p.name == "vertex_index"))
            .or_else(|| e.props.iter().position(|p| p.list.is_some()));
        for _ in 0..e.count {
            let mut p = [0.0f64; 3];
            for (pi, prop) in e.props.iter().enumerate() {
                if let Some(cty) = prop.list {
                    let n = rd.read(cty)?;
                    if !(0.0..=1024.0).contains(&n) {
                        return Err(AtlasError::parse(0, format!("PLY list of length {n}")));
                    }
                    let mut list = Vec::with_capacity(n as usize);
                    for _ in 0..n as usize {
                        list.push(rd.read(prop.ty)? as i64);
                    }
                    if e.name == "face" && Some(pi) == face_list {
                        polys.push(list);
                    }
                } else {
                    let v = rd.read(prop.ty)?;
                    if e.name == "vertex" {
                        for k in 0..3 {
                            if xyz[k] == Some(pi) {
                                p[k] = v;
                            }
                        }
                    }
                }
            }
            if e.name == "vertex" {
                m.positions.push(p);
            }
        }
    }
    let nv = m.positions.len();
    for poly in polys {
        if poly.len() < 3 {
            return Err(AtlasError::parse(0, format!("PLY face with {} vertices", poly.len())));
        }
        let mut idx = Vec::with_capacity(poly.len());
        for v in poly {
            if v < 0 || v as usize >= nv {
                return Err(AtlasError::IndexOutOfRange { face: m.triangles.len(), index: v, count: nv });
            }
            idx.push(v as u32);
        }
        triangulate(&m.positions, &idx, &mut m.triangles);
    }
    m.uv_triangles = vec![None; m.triangles.len()];
    Ok(m)
}

fn find(hay: &[u8], needle: &[u8]) -> Option<usize> {
    hay.windows(needle.len()).position(|w| w == needle)
}
