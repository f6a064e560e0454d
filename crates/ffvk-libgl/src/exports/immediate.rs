//! glBegin/glEnd and the per-vertex attribute calls in all their type forms. The tables
//! were written mechanically (every size × type GL 2.1 defines); the helpers convert the
//! components the way GL does: colours and normals of integer types are normalised,
//! positions and texture coordinates are not.

// The tables convert every component type the same way, f64 included.
#![allow(clippy::useless_conversion)]

use ffvk::{gl, Gl};

use super::{exports, forms};
use crate::ffi;
use crate::Ctx;

type Norm = fn(f64) -> f64;
const B: Norm = |x| (2.0 * x + 1.0) / 255.0;
const S: Norm = |x| (2.0 * x + 1.0) / 65535.0;
const I: Norm = |x| (2.0 * x + 1.0) / f64::from(u32::MAX);
const UB: Norm = |x| x / 255.0;
const US: Norm = |x| x / 65535.0;
const UI: Norm = |x| x / f64::from(u32::MAX);
const F: Norm = |x| x;
const D: Norm = |x| x;

fn vertex(c: &mut Ctx, v: &[f64]) {
    match *v {
        [x, y] => c.gl.vertex2f(x as f32, y as f32),
        [x, y, z] => c.gl.vertex3f(x as f32, y as f32, z as f32),
        [x, y, z, w] => c.gl.vertex4f(x as f32, y as f32, z as f32, w as f32),
        _ => {}
    }
}

fn normal(c: &mut Ctx, v: &[f64], n: Norm) {
    if let [x, y, z] = *v {
        c.gl.normal3f(n(x) as f32, n(y) as f32, n(z) as f32)
    }
}

fn colour(c: &mut Ctx, v: &[f64], n: Norm) {
    match *v {
        [r, g, b] => c.gl.color3f(n(r) as f32, n(g) as f32, n(b) as f32),
        [r, g, b, a] => c.gl.color4f(n(r) as f32, n(g) as f32, n(b) as f32, n(a) as f32),
        _ => {}
    }
}

fn tex_coord(c: &mut Ctx, v: &[f64]) {
    match *v {
        [s] => c.gl.tex_coord1f(s as f32),
        [s, t] => c.gl.tex_coord2f(s as f32, t as f32),
        [s, t, r] => c.gl.tex_coord3f(s as f32, t as f32, r as f32),
        [s, t, r, q] => c.gl.tex_coord4f(s as f32, t as f32, r as f32, q as f32),
        _ => {}
    }
}

fn multi_tex_coord(c: &mut Ctx, unit: u32, v: &[f64]) {
    let mut t = [0.0, 0.0, 0.0, 1.0];
    for (d, s) in t.iter_mut().zip(v) {
        *d = *s as f32;
    }
    c.gl.multi_tex_coord4f(unit, t[0], t[1], t[2], t[3]);
}

/// glRect is defined as exactly this polygon (GL 2.1 §2.10).
fn rect(c: &mut Ctx, p: [f64; 2], q: [f64; 2]) {
    c.gl.begin(gl::POLYGON);
    for (x, y) in [(p[0], p[1]), (q[0], p[1]), (q[0], q[1]), (p[0], q[1])] {
        c.gl.vertex2f(x as f32, y as f32);
    }
    c.gl.end();
}

forms! { procs;
    glVertex2s glVertex2sv: i16 [x, y] => |c, v| vertex(c, &v);
    glVertex2i glVertex2iv: i32 [x, y] => |c, v| vertex(c, &v);
    glVertex2f glVertex2fv: f32 [x, y] => |c, v| vertex(c, &v);
    glVertex2d glVertex2dv: f64 [x, y] => |c, v| vertex(c, &v);
    glVertex3s glVertex3sv: i16 [x, y, z] => |c, v| vertex(c, &v);
    glVertex3i glVertex3iv: i32 [x, y, z] => |c, v| vertex(c, &v);
    glVertex3f glVertex3fv: f32 [x, y, z] => |c, v| vertex(c, &v);
    glVertex3d glVertex3dv: f64 [x, y, z] => |c, v| vertex(c, &v);
    glVertex4s glVertex4sv: i16 [x, y, z, w] => |c, v| vertex(c, &v);
    glVertex4i glVertex4iv: i32 [x, y, z, w] => |c, v| vertex(c, &v);
    glVertex4f glVertex4fv: f32 [x, y, z, w] => |c, v| vertex(c, &v);
    glVertex4d glVertex4dv: f64 [x, y, z, w] => |c, v| vertex(c, &v);
    glNormal3b glNormal3bv: i8 [x, y, z] => |c, v| normal(c, &v, B);
    glNormal3s glNormal3sv: i16 [x, y, z] => |c, v| normal(c, &v, S);
    glNormal3i glNormal3iv: i32 [x, y, z] => |c, v| normal(c, &v, I);
    glNormal3f glNormal3fv: f32 [x, y, z] => |c, v| normal(c, &v, F);
    glNormal3d glNormal3dv: f64 [x, y, z] => |c, v| normal(c, &v, D);
    glColor3b glColor3bv: i8 [r, g, b] => |c, v| colour(c, &v, B);
    glColor3s glColor3sv: i16 [r, g, b] => |c, v| colour(c, &v, S);
    glColor3i glColor3iv: i32 [r, g, b] => |c, v| colour(c, &v, I);
    glColor3f glColor3fv: f32 [r, g, b] => |c, v| colour(c, &v, F);
    glColor3d glColor3dv: f64 [r, g, b] => |c, v| colour(c, &v, D);
    glColor3ub glColor3ubv: u8 [r, g, b] => |c, v| colour(c, &v, UB);
    glColor3us glColor3usv: u16 [r, g, b] => |c, v| colour(c, &v, US);
    glColor3ui glColor3uiv: u32 [r, g, b] => |c, v| colour(c, &v, UI);
    glColor4b glColor4bv: i8 [r, g, b, a] => |c, v| colour(c, &v, B);
    glColor4s glColor4sv: i16 [r, g, b, a] => |c, v| colour(c, &v, S);
    glColor4i glColor4iv: i32 [r, g, b, a] => |c, v| colour(c, &v, I);
    glColor4f glColor4fv: f32 [r, g, b, a] => |c, v| colour(c, &v, F);
    glColor4d glColor4dv: f64 [r, g, b, a] => |c, v| colour(c, &v, D);
    glColor4ub glColor4ubv: u8 [r, g, b, a] => |c, v| c.gl.color4ub(v[0] as u8, v[1] as u8, v[2] as u8, v[3] as u8);
    glColor4us glColor4usv: u16 [r, g, b, a] => |c, v| colour(c, &v, US);
    glColor4ui glColor4uiv: u32 [r, g, b, a] => |c, v| colour(c, &v, UI);
}

fn secondary(c: &mut Ctx, v: &[f64], n: Norm) {
    if let [r, g, b] = *v {
        c.gl.secondary_color3f(n(r) as f32, n(g) as f32, n(b) as f32)
    }
}

forms! { procs_secondary;
    glSecondaryColor3b glSecondaryColor3bv: i8 [r, g, b] => |c, v| secondary(c, &v, B);
    glSecondaryColor3s glSecondaryColor3sv: i16 [r, g, b] => |c, v| secondary(c, &v, S);
    glSecondaryColor3i glSecondaryColor3iv: i32 [r, g, b] => |c, v| secondary(c, &v, I);
    glSecondaryColor3f glSecondaryColor3fv: f32 [r, g, b] => |c, v| secondary(c, &v, F);
    glSecondaryColor3d glSecondaryColor3dv: f64 [r, g, b] => |c, v| secondary(c, &v, D);
    glSecondaryColor3ub glSecondaryColor3ubv: u8 [r, g, b] => |c, v| secondary(c, &v, UB);
    glSecondaryColor3us glSecondaryColor3usv: u16 [r, g, b] => |c, v| secondary(c, &v, US);
    glSecondaryColor3ui glSecondaryColor3uiv: u32 [r, g, b] => |c, v| secondary(c, &v, UI);
    glSecondaryColor3bEXT glSecondaryColor3bvEXT: i8 [r, g, b] => |c, v| secondary(c, &v, B);
    glSecondaryColor3sEXT glSecondaryColor3svEXT: i16 [r, g, b] => |c, v| secondary(c, &v, S);
    glSecondaryColor3iEXT glSecondaryColor3ivEXT: i32 [r, g, b] => |c, v| secondary(c, &v, I);
    glSecondaryColor3fEXT glSecondaryColor3fvEXT: f32 [r, g, b] => |c, v| secondary(c, &v, F);
    glSecondaryColor3dEXT glSecondaryColor3dvEXT: f64 [r, g, b] => |c, v| secondary(c, &v, D);
    glSecondaryColor3ubEXT glSecondaryColor3ubvEXT: u8 [r, g, b] => |c, v| secondary(c, &v, UB);
    glSecondaryColor3usEXT glSecondaryColor3usvEXT: u16 [r, g, b] => |c, v| secondary(c, &v, US);
    glSecondaryColor3uiEXT glSecondaryColor3uivEXT: u32 [r, g, b] => |c, v| secondary(c, &v, UI);
    glFogCoordf glFogCoordfv: f32 [f] => |c, v| c.gl.fog_coord_f(v[0] as f32);
    glFogCoordd glFogCoorddv: f64 [f] => |c, v| c.gl.fog_coord_f(v[0] as f32);
    glFogCoordfEXT glFogCoordfvEXT: f32 [f] => |c, v| c.gl.fog_coord_f(v[0] as f32);
    glFogCoorddEXT glFogCoorddvEXT: f64 [f] => |c, v| c.gl.fog_coord_f(v[0] as f32);
}

forms! { procs_tex;
    glTexCoord1s glTexCoord1sv: i16 [s] => |c, v| tex_coord(c, &v);
    glTexCoord1i glTexCoord1iv: i32 [s] => |c, v| tex_coord(c, &v);
    glTexCoord1f glTexCoord1fv: f32 [s] => |c, v| tex_coord(c, &v);
    glTexCoord1d glTexCoord1dv: f64 [s] => |c, v| tex_coord(c, &v);
    glTexCoord2s glTexCoord2sv: i16 [s, t] => |c, v| tex_coord(c, &v);
    glTexCoord2i glTexCoord2iv: i32 [s, t] => |c, v| tex_coord(c, &v);
    glTexCoord2f glTexCoord2fv: f32 [s, t] => |c, v| tex_coord(c, &v);
    glTexCoord2d glTexCoord2dv: f64 [s, t] => |c, v| tex_coord(c, &v);
    glTexCoord3s glTexCoord3sv: i16 [s, t, r] => |c, v| tex_coord(c, &v);
    glTexCoord3i glTexCoord3iv: i32 [s, t, r] => |c, v| tex_coord(c, &v);
    glTexCoord3f glTexCoord3fv: f32 [s, t, r] => |c, v| tex_coord(c, &v);
    glTexCoord3d glTexCoord3dv: f64 [s, t, r] => |c, v| tex_coord(c, &v);
    glTexCoord4s glTexCoord4sv: i16 [s, t, r, q] => |c, v| tex_coord(c, &v);
    glTexCoord4i glTexCoord4iv: i32 [s, t, r, q] => |c, v| tex_coord(c, &v);
    glTexCoord4f glTexCoord4fv: f32 [s, t, r, q] => |c, v| tex_coord(c, &v);
    glTexCoord4d glTexCoord4dv: f64 [s, t, r, q] => |c, v| tex_coord(c, &v);
}

exports! { procs_other;
    glBegin(mode: u32) => |c| c.gl.begin(mode);
    glEnd() => |c| c.gl.end();
    glMultiTexCoord1s(unit: u32, s: i16) => |c| multi_tex_coord(c, unit, &[f64::from(s)]);
    glMultiTexCoord1sv(unit: u32, p: *const i16) => |c| {
        // SAFETY: reads the form's 1 components.
        let read = unsafe { ffi::read(p, 1) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord1sARB(unit: u32, s: i16) => |c| multi_tex_coord(c, unit, &[f64::from(s)]);
    glMultiTexCoord1svARB(unit: u32, p: *const i16) => |c| {
        // SAFETY: reads the form's 1 components.
        let read = unsafe { ffi::read(p, 1) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord1i(unit: u32, s: i32) => |c| multi_tex_coord(c, unit, &[f64::from(s)]);
    glMultiTexCoord1iv(unit: u32, p: *const i32) => |c| {
        // SAFETY: reads the form's 1 components.
        let read = unsafe { ffi::read(p, 1) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord1iARB(unit: u32, s: i32) => |c| multi_tex_coord(c, unit, &[f64::from(s)]);
    glMultiTexCoord1ivARB(unit: u32, p: *const i32) => |c| {
        // SAFETY: reads the form's 1 components.
        let read = unsafe { ffi::read(p, 1) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord1f(unit: u32, s: f32) => |c| multi_tex_coord(c, unit, &[f64::from(s)]);
    glMultiTexCoord1fv(unit: u32, p: *const f32) => |c| {
        // SAFETY: reads the form's 1 components.
        let read = unsafe { ffi::read(p, 1) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord1fARB(unit: u32, s: f32) => |c| multi_tex_coord(c, unit, &[f64::from(s)]);
    glMultiTexCoord1fvARB(unit: u32, p: *const f32) => |c| {
        // SAFETY: reads the form's 1 components.
        let read = unsafe { ffi::read(p, 1) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord1d(unit: u32, s: f64) => |c| multi_tex_coord(c, unit, &[f64::from(s)]);
    glMultiTexCoord1dv(unit: u32, p: *const f64) => |c| {
        // SAFETY: reads the form's 1 components.
        let read = unsafe { ffi::read(p, 1) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord1dARB(unit: u32, s: f64) => |c| multi_tex_coord(c, unit, &[f64::from(s)]);
    glMultiTexCoord1dvARB(unit: u32, p: *const f64) => |c| {
        // SAFETY: reads the form's 1 components.
        let read = unsafe { ffi::read(p, 1) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord2s(unit: u32, s: i16, t: i16) => |c| multi_tex_coord(c, unit, &[f64::from(s), f64::from(t)]);
    glMultiTexCoord2sv(unit: u32, p: *const i16) => |c| {
        // SAFETY: reads the form's 2 components.
        let read = unsafe { ffi::read(p, 2) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord2sARB(unit: u32, s: i16, t: i16) => |c| multi_tex_coord(c, unit, &[f64::from(s), f64::from(t)]);
    glMultiTexCoord2svARB(unit: u32, p: *const i16) => |c| {
        // SAFETY: reads the form's 2 components.
        let read = unsafe { ffi::read(p, 2) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord2i(unit: u32, s: i32, t: i32) => |c| multi_tex_coord(c, unit, &[f64::from(s), f64::from(t)]);
    glMultiTexCoord2iv(unit: u32, p: *const i32) => |c| {
        // SAFETY: reads the form's 2 components.
        let read = unsafe { ffi::read(p, 2) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord2iARB(unit: u32, s: i32, t: i32) => |c| multi_tex_coord(c, unit, &[f64::from(s), f64::from(t)]);
    glMultiTexCoord2ivARB(unit: u32, p: *const i32) => |c| {
        // SAFETY: reads the form's 2 components.
        let read = unsafe { ffi::read(p, 2) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord2f(unit: u32, s: f32, t: f32) => |c| multi_tex_coord(c, unit, &[f64::from(s), f64::from(t)]);
    glMultiTexCoord2fv(unit: u32, p: *const f32) => |c| {
        // SAFETY: reads the form's 2 components.
        let read = unsafe { ffi::read(p, 2) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord2fARB(unit: u32, s: f32, t: f32) => |c| multi_tex_coord(c, unit, &[f64::from(s), f64::from(t)]);
    glMultiTexCoord2fvARB(unit: u32, p: *const f32) => |c| {
        // SAFETY: reads the form's 2 components.
        let read = unsafe { ffi::read(p, 2) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord2d(unit: u32, s: f64, t: f64) => |c| multi_tex_coord(c, unit, &[f64::from(s), f64::from(t)]);
    glMultiTexCoord2dv(unit: u32, p: *const f64) => |c| {
        // SAFETY: reads the form's 2 components.
        let read = unsafe { ffi::read(p, 2) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord2dARB(unit: u32, s: f64, t: f64) => |c| multi_tex_coord(c, unit, &[f64::from(s), f64::from(t)]);
    glMultiTexCoord2dvARB(unit: u32, p: *const f64) => |c| {
        // SAFETY: reads the form's 2 components.
        let read = unsafe { ffi::read(p, 2) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord3s(unit: u32, s: i16, t: i16, r: i16) => |c| multi_tex_coord(c, unit, &[f64::from(s), f64::from(t), f64::from(r)]);
    glMultiTexCoord3sv(unit: u32, p: *const i16) => |c| {
        // SAFETY: reads the form's 3 components.
        let read = unsafe { ffi::read(p, 3) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord3sARB(unit: u32, s: i16, t: i16, r: i16) => |c| multi_tex_coord(c, unit, &[f64::from(s), f64::from(t), f64::from(r)]);
    glMultiTexCoord3svARB(unit: u32, p: *const i16) => |c| {
        // SAFETY: reads the form's 3 components.
        let read = unsafe { ffi::read(p, 3) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord3i(unit: u32, s: i32, t: i32, r: i32) => |c| multi_tex_coord(c, unit, &[f64::from(s), f64::from(t), f64::from(r)]);
    glMultiTexCoord3iv(unit: u32, p: *const i32) => |c| {
        // SAFETY: reads the form's 3 components.
        let read = unsafe { ffi::read(p, 3) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord3iARB(unit: u32, s: i32, t: i32, r: i32) => |c| multi_tex_coord(c, unit, &[f64::from(s), f64::from(t), f64::from(r)]);
    glMultiTexCoord3ivARB(unit: u32, p: *const i32) => |c| {
        // SAFETY: reads the form's 3 components.
        let read = unsafe { ffi::read(p, 3) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord3f(unit: u32, s: f32, t: f32, r: f32) => |c| multi_tex_coord(c, unit, &[f64::from(s), f64::from(t), f64::from(r)]);
    glMultiTexCoord3fv(unit: u32, p: *const f32) => |c| {
        // SAFETY: reads the form's 3 components.
        let read = unsafe { ffi::read(p, 3) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord3fARB(unit: u32, s: f32, t: f32, r: f32) => |c| multi_tex_coord(c, unit, &[f64::from(s), f64::from(t), f64::from(r)]);
    glMultiTexCoord3fvARB(unit: u32, p: *const f32) => |c| {
        // SAFETY: reads the form's 3 components.
        let read = unsafe { ffi::read(p, 3) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord3d(unit: u32, s: f64, t: f64, r: f64) => |c| multi_tex_coord(c, unit, &[f64::from(s), f64::from(t), f64::from(r)]);
    glMultiTexCoord3dv(unit: u32, p: *const f64) => |c| {
        // SAFETY: reads the form's 3 components.
        let read = unsafe { ffi::read(p, 3) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord3dARB(unit: u32, s: f64, t: f64, r: f64) => |c| multi_tex_coord(c, unit, &[f64::from(s), f64::from(t), f64::from(r)]);
    glMultiTexCoord3dvARB(unit: u32, p: *const f64) => |c| {
        // SAFETY: reads the form's 3 components.
        let read = unsafe { ffi::read(p, 3) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord4s(unit: u32, s: i16, t: i16, r: i16, q: i16) => |c| multi_tex_coord(c, unit, &[f64::from(s), f64::from(t), f64::from(r), f64::from(q)]);
    glMultiTexCoord4sv(unit: u32, p: *const i16) => |c| {
        // SAFETY: reads the form's 4 components.
        let read = unsafe { ffi::read(p, 4) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord4sARB(unit: u32, s: i16, t: i16, r: i16, q: i16) => |c| multi_tex_coord(c, unit, &[f64::from(s), f64::from(t), f64::from(r), f64::from(q)]);
    glMultiTexCoord4svARB(unit: u32, p: *const i16) => |c| {
        // SAFETY: reads the form's 4 components.
        let read = unsafe { ffi::read(p, 4) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord4i(unit: u32, s: i32, t: i32, r: i32, q: i32) => |c| multi_tex_coord(c, unit, &[f64::from(s), f64::from(t), f64::from(r), f64::from(q)]);
    glMultiTexCoord4iv(unit: u32, p: *const i32) => |c| {
        // SAFETY: reads the form's 4 components.
        let read = unsafe { ffi::read(p, 4) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord4iARB(unit: u32, s: i32, t: i32, r: i32, q: i32) => |c| multi_tex_coord(c, unit, &[f64::from(s), f64::from(t), f64::from(r), f64::from(q)]);
    glMultiTexCoord4ivARB(unit: u32, p: *const i32) => |c| {
        // SAFETY: reads the form's 4 components.
        let read = unsafe { ffi::read(p, 4) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord4f(unit: u32, s: f32, t: f32, r: f32, q: f32) => |c| multi_tex_coord(c, unit, &[f64::from(s), f64::from(t), f64::from(r), f64::from(q)]);
    glMultiTexCoord4fv(unit: u32, p: *const f32) => |c| {
        // SAFETY: reads the form's 4 components.
        let read = unsafe { ffi::read(p, 4) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord4fARB(unit: u32, s: f32, t: f32, r: f32, q: f32) => |c| multi_tex_coord(c, unit, &[f64::from(s), f64::from(t), f64::from(r), f64::from(q)]);
    glMultiTexCoord4fvARB(unit: u32, p: *const f32) => |c| {
        // SAFETY: reads the form's 4 components.
        let read = unsafe { ffi::read(p, 4) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord4d(unit: u32, s: f64, t: f64, r: f64, q: f64) => |c| multi_tex_coord(c, unit, &[f64::from(s), f64::from(t), f64::from(r), f64::from(q)]);
    glMultiTexCoord4dv(unit: u32, p: *const f64) => |c| {
        // SAFETY: reads the form's 4 components.
        let read = unsafe { ffi::read(p, 4) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glMultiTexCoord4dARB(unit: u32, s: f64, t: f64, r: f64, q: f64) => |c| multi_tex_coord(c, unit, &[f64::from(s), f64::from(t), f64::from(r), f64::from(q)]);
    glMultiTexCoord4dvARB(unit: u32, p: *const f64) => |c| {
        // SAFETY: reads the form's 4 components.
        let read = unsafe { ffi::read(p, 4) };
        match read {
            Some(v) => multi_tex_coord(c, unit, &v.into_iter().map(f64::from).collect::<Vec<_>>()),
            None => c.record(gl::INVALID_VALUE),
        }
    };
    glRects(x1: i16, y1: i16, x2: i16, y2: i16) => |c| rect(c, [f64::from(x1), f64::from(y1)], [f64::from(x2), f64::from(y2)]);
    glRectsv(p: *const i16, q: *const i16) => |c| {
        // SAFETY: two corners of 2 values.
        let read = unsafe { (ffi::read(p, 2), ffi::read(q, 2)) };
        match read {
            (Some(p), Some(q)) => rect(c, [f64::from(p[0]), f64::from(p[1])], [f64::from(q[0]), f64::from(q[1])]),
            _ => c.record(gl::INVALID_VALUE),
        }
    };
    glRecti(x1: i32, y1: i32, x2: i32, y2: i32) => |c| rect(c, [f64::from(x1), f64::from(y1)], [f64::from(x2), f64::from(y2)]);
    glRectiv(p: *const i32, q: *const i32) => |c| {
        // SAFETY: two corners of 2 values.
        let read = unsafe { (ffi::read(p, 2), ffi::read(q, 2)) };
        match read {
            (Some(p), Some(q)) => rect(c, [f64::from(p[0]), f64::from(p[1])], [f64::from(q[0]), f64::from(q[1])]),
            _ => c.record(gl::INVALID_VALUE),
        }
    };
    glRectf(x1: f32, y1: f32, x2: f32, y2: f32) => |c| rect(c, [f64::from(x1), f64::from(y1)], [f64::from(x2), f64::from(y2)]);
    glRectfv(p: *const f32, q: *const f32) => |c| {
        // SAFETY: two corners of 2 values.
        let read = unsafe { (ffi::read(p, 2), ffi::read(q, 2)) };
        match read {
            (Some(p), Some(q)) => rect(c, [f64::from(p[0]), f64::from(p[1])], [f64::from(q[0]), f64::from(q[1])]),
            _ => c.record(gl::INVALID_VALUE),
        }
    };
    glRectd(x1: f64, y1: f64, x2: f64, y2: f64) => |c| rect(c, [f64::from(x1), f64::from(y1)], [f64::from(x2), f64::from(y2)]);
    glRectdv(p: *const f64, q: *const f64) => |c| {
        // SAFETY: two corners of 2 values.
        let read = unsafe { (ffi::read(p, 2), ffi::read(q, 2)) };
        match read {
            (Some(p), Some(q)) => rect(c, [f64::from(p[0]), f64::from(p[1])], [f64::from(q[0]), f64::from(q[1])]),
            _ => c.record(gl::INVALID_VALUE),
        }
    };
}
