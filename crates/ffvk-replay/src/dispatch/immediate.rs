//! glBegin/glEnd and the per-vertex attribute calls in all their type forms
//! (`glColor3ub`, `glVertex2iv`, `glMultiTexCoord2fARB`, ...), plus glRect.
//!
//! The trait has float entry points only; other types are converted the way
//! GL does: colours (and normals) of integer types are normalised, positions
//! and texture coordinates are not.

use ffvk_gl::Gl;

use super::{GlState, Outcome};
use crate::args::{Args, ReplayError, Result};

/// An attribute call's stem (what the call sets).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stem {
    /// glVertex.
    Vertex,
    /// glNormal.
    Normal,
    /// glColor.
    Color,
    /// glSecondaryColor.
    SecondaryColor,
    /// glTexCoord.
    TexCoord,
    /// glMultiTexCoord (the unit first).
    MultiTexCoord,
    /// glFogCoord.
    FogCoord,
}

/// An attribute call's component type (the name's type suffix).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ty {
    /// `b`: GLbyte.
    B,
    /// `s`: GLshort.
    S,
    /// `i`: GLint.
    I,
    /// `f`: GLfloat.
    F,
    /// `d`: GLdouble.
    D,
    /// `ub`: GLubyte.
    Ub,
    /// `us`: GLushort.
    Us,
    /// `ui`: GLuint.
    Ui,
}

/// A parsed attribute call name: `glColor3ubv` → (Color, 3, Ub, vector). The replayer
/// parses it once per function signature ([`form_of`]), so the per-vertex calls of an
/// immediate-mode trace go straight to [`attribute`] without matching names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Form {
    stem: Stem,
    n: usize,
    ty: Ty,
    vector: bool,
}

fn parse_form(name: &str) -> Option<Form> {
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
    let ty = match ty {
        "b" => Ty::B,
        "s" => Ty::S,
        "i" => Ty::I,
        "f" => Ty::F,
        "d" => Ty::D,
        "ub" => Ty::Ub,
        "us" => Ty::Us,
        "ui" => Ty::Ui,
        _ => return None,
    };
    // Only the forms GL has (and the trait takes) are attribute calls.
    let stem = match stem {
        "glVertex" if n >= 2 => Stem::Vertex,
        "glNormal" if n == 3 => Stem::Normal,
        "glColor" if n == 3 || n == 4 => Stem::Color,
        "glSecondaryColor" if n == 3 => Stem::SecondaryColor,
        "glTexCoord" => Stem::TexCoord,
        "glMultiTexCoord" => Stem::MultiTexCoord,
        _ => return None,
    };
    Some(Form { stem, n, ty, vector })
}

/// The attribute form of the suffix-free GL name `name`, if it is an attribute call
/// (glVertex2f, glColor4ubv, glFogCoordd, ...) that [`attribute`] replays.
pub fn form_of(name: &str) -> Option<Form> {
    match name {
        // GL 1.4 fog coordinates (EXT_fog_coord's names too).
        "glFogCoordf" | "glFogCoordd" | "glFogCoordfEXT" | "glFogCoorddEXT" => {
            Some(Form { stem: Stem::FogCoord, n: 1, ty: Ty::D, vector: false })
        }
        "glFogCoordfv" | "glFogCoorddv" | "glFogCoordfvEXT" | "glFogCoorddvEXT" => {
            Some(Form { stem: Stem::FogCoord, n: 1, ty: Ty::D, vector: true })
        }
        // EXT_secondary_color's names are the GL 1.4 ones with a suffix.
        _ => parse_form(name.strip_suffix("EXT").unwrap_or(name)),
    }
}

/// Components of an attribute call starting at argument `first` (the first
/// `f.n` entries are set). A fixed array: this runs for every vertex of an
/// immediate-mode trace, where allocating showed in profiles. Inlined into each
/// arm of [`attribute`]: out of line, the array came back through memory and was
/// read wider than it was written (a store-forwarding stall per call, half the
/// function's samples).
#[inline(always)]
fn components(a: &Args, f: &Form, first: usize) -> Result<[f64; 4]> {
    let mut v = [0.0; 4];
    let found = if f.vector {
        a.doubles_into(first, &mut v[..f.n])?
    } else {
        let args = a.call.args.get(first..first + f.n).unwrap_or_default();
        for (i, x) in v[..f.n].iter_mut().enumerate() {
            // Nearly every traced component is a float: read it without the general
            // conversions (which also handle the rest, and the errors).
            *x = match args.get(i).and_then(|arg| arg.value.as_ref()) {
                Some(ffvk_trace::Value::Float(f)) => f64::from(*f),
                _ => a.d(first + i)?,
            };
        }
        f.n
    };
    if found < f.n {
        return Err(too_few(a, f, found));
    }
    Ok(v)
}

#[cold]
fn too_few(a: &Args, f: &Form, found: usize) -> ReplayError {
    ReplayError::at(a.call, format!("expected {} components, found {found}", f.n))
}

/// GL's integer → [0,1] / [-1,1] conversion (GL 2.1 table 2.9).
fn normalise(ty: Ty, x: f64) -> f64 {
    match ty {
        Ty::Ub => x / 255.0,
        Ty::Us => x / 65535.0,
        Ty::Ui => x / f64::from(u32::MAX),
        Ty::B => (2.0 * x + 1.0) / 255.0,
        Ty::S => (2.0 * x + 1.0) / 65535.0,
        Ty::I => (2.0 * x + 1.0) / f64::from(u32::MAX),
        Ty::F | Ty::D => x,
    }
}

/// Replays an attribute call of form `f` (from [`form_of`]); its outcome is
/// [`Outcome::Done`]. No outcome is returned: the replayer's per-vertex path then reads
/// nothing back through memory but the error's presence.
pub fn attribute(f: Form, a: &Args, g: &mut dyn Gl) -> Result<()> {
    match f.stem {
        Stem::Vertex => {
            let c = components(a, &f, 0)?.map(|x| x as f32);
            match f.n {
                2 => g.vertex2f(c[0], c[1]),
                3 => g.vertex3f(c[0], c[1], c[2]),
                _ => g.vertex4f(c[0], c[1], c[2], c[3]),
            }
        }
        Stem::Normal => {
            let c = components(a, &f, 0)?.map(|x| normalise(f.ty, x) as f32);
            g.normal3f(c[0], c[1], c[2]);
        }
        Stem::Color => {
            let c = components(a, &f, 0)?;
            if f.ty == Ty::Ub && f.n == 4 {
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
        Stem::SecondaryColor => {
            let c = components(a, &f, 0)?.map(|x| normalise(f.ty, x) as f32);
            g.secondary_color3f(c[0], c[1], c[2]);
        }
        Stem::TexCoord => {
            let c = components(a, &f, 0)?.map(|x| x as f32);
            match f.n {
                1 => g.tex_coord1f(c[0]),
                2 => g.tex_coord2f(c[0], c[1]),
                3 => g.tex_coord3f(c[0], c[1], c[2]),
                _ => g.tex_coord4f(c[0], c[1], c[2], c[3]),
            }
        }
        Stem::MultiTexCoord => {
            let unit = a.u(0)?;
            let c = components(a, &f, 1)?.map(|x| x as f32);
            let mut v = [0.0, 0.0, 0.0, 1.0];
            v[..f.n].copy_from_slice(&c[..f.n]);
            g.multi_tex_coord4f(unit, v[0], v[1], v[2], v[3]);
        }
        Stem::FogCoord => g.fog_coord_f(components(a, &f, 0)?[0] as f32),
    }
    Ok(())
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
            st.list_prims.end(st.in_begin);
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
        _ => {
            let Some(f) = form_of(name) else { return Ok(None) };
            return attribute(f, a, g).map(|()| Some(Outcome::Done));
        }
    }
    Ok(Some(Outcome::Done))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn forms() {
        let f = form_of("glColor4ubv").unwrap();
        assert_eq!((f.stem, f.n, f.ty, f.vector), (Stem::Color, 4, Ty::Ub, true));
        let f = form_of("glMultiTexCoord2f").unwrap();
        assert_eq!((f.stem, f.n, f.ty, f.vector), (Stem::MultiTexCoord, 2, Ty::F, false));
        let f = form_of("glSecondaryColor3ubEXT").unwrap();
        assert_eq!((f.stem, f.n, f.ty), (Stem::SecondaryColor, 3, Ty::Ub));
        let f = form_of("glFogCoordfv").unwrap();
        assert_eq!((f.stem, f.vector), (Stem::FogCoord, true));
        assert!(form_of("glTexImage2D").is_none());
        assert!(form_of("glVertexPointer").is_none());
        // Forms GL does not have are no attribute calls.
        assert!(form_of("glVertex1f").is_none() && form_of("glNormal2f").is_none() && form_of("glColor2f").is_none());
        assert!((normalise(Ty::Ub, 255.0) - 1.0).abs() < 1e-9);
        assert!((normalise(Ty::B, -128.0) + 1.0).abs() < 1e-9);
    }
}
