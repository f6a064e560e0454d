//! glBegin/glEnd and the per-vertex attribute calls in all their type forms
//! (`glColor3ub`, `glVertex2iv`, `glMultiTexCoord2fARB`, ...), plus glRect.
//!
//! The trait has float entry points only; other types are converted the way
//! GL does: colours (and normals) of integer types are normalised, positions
//! and texture coordinates are not.

use ffvk_gl::Gl;

use super::{GlState, Outcome};
use crate::args::{Args, ReplayError, Result};

/// A parsed attribute call name: `glColor3ubv` → ("glColor", 3, "ub", true).
struct Form<'n> {
    stem: &'n str,
    n: usize,
    ty: &'n str,
    vector: bool,
}

fn parse_form(name: &str) -> Option<Form<'_>> {
    let stem_end = name.find(|c: char| c.is_ascii_digit())?;
    let (stem, rest) = name.split_at(stem_end);
    let n: usize = rest[..1].parse().ok()?;
    if !(1..=4).contains(&n) {
        return None;
    }
    let rest = &rest[1..];
    let (ty, vector) = match rest.strip_suffix('v') {
        Some(t) => (t, true),
        None => (rest, false),
    };
    matches!(ty, "b" | "s" | "i" | "f" | "d" | "ub" | "us" | "ui").then_some(Form { stem, n, ty, vector })
}

/// Components of an attribute call starting at argument `first` (the first
/// `f.n` entries are set). A fixed array: this runs for every vertex of an
/// immediate-mode trace, where allocating showed in profiles.
fn components(a: &Args, f: &Form, first: usize) -> Result<[f64; 4]> {
    let mut v = [0.0; 4];
    let found = if f.vector {
        a.doubles_into(first, &mut v[..f.n])?
    } else {
        for (i, x) in v[..f.n].iter_mut().enumerate() {
            *x = a.d(first + i)?;
        }
        f.n
    };
    if found < f.n {
        return Err(ReplayError::at(a.call, format!("expected {} components, found {found}", f.n)));
    }
    Ok(v)
}

/// GL's integer → [0,1] / [-1,1] conversion (GL 2.1 table 2.9).
fn normalise(ty: &str, x: f64) -> f64 {
    match ty {
        "ub" => x / 255.0,
        "us" => x / 65535.0,
        "ui" => x / f64::from(u32::MAX),
        "b" => (2.0 * x + 1.0) / 255.0,
        "s" => (2.0 * x + 1.0) / 65535.0,
        "i" => (2.0 * x + 1.0) / f64::from(u32::MAX),
        _ => x,
    }
}

/// Dispatches the area's calls.
pub fn dispatch(name: &str, a: &Args, g: &mut dyn Gl, st: &mut GlState) -> Result<Option<Outcome>> {
    match name {
        "glBegin" => {
            let mode = a.u(0)?;
            // Tracked as the facade does (a nested or invalid Begin changes
            // nothing), so snapshots know not to read between Begin and End.
            if mode <= ffvk_gl::consts::POLYGON {
                st.in_begin = true;
            }
            g.begin(mode)
        }
        "glEnd" => {
            st.in_begin = false;
            g.end()
        }
        _ if name.starts_with("glRect") => {
            let (x1, y1, x2, y2) = if name.ends_with('v') {
                let p = a.doubles(0)?;
                let q = a.doubles(1)?;
                match (p.as_slice(), q.as_slice()) {
                    ([x1, y1, ..], [x2, y2, ..]) => (*x1, *y1, *x2, *y2),
                    _ => return Err(ReplayError::at(a.call, "rectangle corners are not 2 numbers")),
                }
            } else {
                (a.d(0)?, a.d(1)?, a.d(2)?, a.d(3)?)
            };
            g.rect_d(x1, y1, x2, y2);
        }
        // GL 1.4 fog coordinates (EXT_fog_coord's names too).
        "glFogCoordf" | "glFogCoordd" | "glFogCoordfEXT" | "glFogCoorddEXT" => g.fog_coord_f(a.d(0)? as f32),
        "glFogCoordfv" | "glFogCoorddv" | "glFogCoordfvEXT" | "glFogCoorddvEXT" => {
            let f = Form { stem: "glFogCoord", n: 1, ty: "d", vector: true };
            g.fog_coord_f(components(a, &f, 0)?[0] as f32)
        }
        _ => {
            // EXT_secondary_color's names are the GL 1.4 ones with a suffix.
            let Some(f) = parse_form(name.strip_suffix("EXT").unwrap_or(name)) else { return Ok(None) };
            match f.stem {
                "glVertex" if f.n >= 2 => {
                    let c = components(a, &f, 0)?.map(|x| x as f32);
                    match f.n {
                        2 => g.vertex2f(c[0], c[1]),
                        3 => g.vertex3f(c[0], c[1], c[2]),
                        _ => g.vertex4f(c[0], c[1], c[2], c[3]),
                    }
                }
                "glNormal" if f.n == 3 => {
                    let c = components(a, &f, 0)?.map(|x| normalise(f.ty, x) as f32);
                    g.normal3f(c[0], c[1], c[2]);
                }
                "glColor" if f.n == 3 || f.n == 4 => {
                    let c = components(a, &f, 0)?;
                    if f.ty == "ub" && f.n == 4 {
                        // Exact: no round trip through float.
                        g.color4ub(c[0] as u8, c[1] as u8, c[2] as u8, c[3] as u8);
                    } else {
                        let c = c.map(|x| normalise(f.ty, x) as f32);
                        if f.n == 3 {
                            g.color3f(c[0], c[1], c[2]);
                        } else {
                            g.color4f(c[0], c[1], c[2], c[3]);
                        }
                    }
                }
                "glSecondaryColor" if f.n == 3 => {
                    let c = components(a, &f, 0)?.map(|x| normalise(f.ty, x) as f32);
                    g.secondary_color3f(c[0], c[1], c[2]);
                }
                "glTexCoord" => {
                    let c = components(a, &f, 0)?.map(|x| x as f32);
                    match f.n {
                        1 => g.tex_coord1f(c[0]),
                        2 => g.tex_coord2f(c[0], c[1]),
                        3 => g.tex_coord3f(c[0], c[1], c[2]),
                        _ => g.tex_coord4f(c[0], c[1], c[2], c[3]),
                    }
                }
                "glMultiTexCoord" => {
                    let unit = a.u(0)?;
                    let c = components(a, &f, 1)?.map(|x| x as f32);
                    let mut v = [0.0, 0.0, 0.0, 1.0];
                    v[..f.n].copy_from_slice(&c[..f.n]);
                    g.multi_tex_coord4f(unit, v[0], v[1], v[2], v[3]);
                }
                _ => return Ok(None),
            }
        }
    }
    Ok(Some(Outcome::Done))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn forms() {
        let f = parse_form("glColor4ubv").unwrap();
        assert_eq!((f.stem, f.n, f.ty, f.vector), ("glColor", 4, "ub", true));
        let f = parse_form("glMultiTexCoord2f").unwrap();
        assert_eq!((f.stem, f.n, f.ty, f.vector), ("glMultiTexCoord", 2, "f", false));
        assert!(parse_form("glTexImage2D").is_none());
        assert!(parse_form("glVertexPointer").is_none());
        assert!((normalise("ub", 255.0) - 1.0).abs() < 1e-9);
        assert!((normalise("b", -128.0) + 1.0).abs() < 1e-9);
    }
}
