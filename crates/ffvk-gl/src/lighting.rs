//! glLight, glLightModel, glMaterial, glColorMaterial with GL's validation.
//! Positions and spot directions are taken to eye space at specification time.

use glam::{Vec3, Vec4};

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::enums::{ColorMaterialMode, Face};
use crate::GLenum;

fn vec4(p: &[f32]) -> Option<Vec4> {
    (p.len() >= 4).then(|| Vec4::new(p[0], p[1], p[2], p[3]))
}

/// glLightfv.
pub(crate) fn light<B: Backend>(ctx: &mut GlContext<B>, light: GLenum, pname: GLenum, p: &[f32]) {
    if ctx.record(|| crate::lists::ListOp::Light(light, pname, p.to_vec())) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    let i = light.wrapping_sub(gl::LIGHT0) as usize;
    if i >= crate::state::LIGHTS {
        return ctx.set_error(gl::INVALID_ENUM);
    }
    let mv = ctx.modelview();
    let Some(&first) = p.first() else { return ctx.set_error(gl::INVALID_VALUE) };
    let l = &mut ctx.lighting.lights[i];
    match pname {
        gl::AMBIENT | gl::DIFFUSE | gl::SPECULAR | gl::POSITION => {
            let Some(v) = vec4(p) else { return ctx.set_error(gl::INVALID_VALUE) };
            match pname {
                gl::AMBIENT => l.ambient = v,
                gl::DIFFUSE => l.diffuse = v,
                gl::SPECULAR => l.specular = v,
                _ => l.position = mv * v,
            }
        }
        gl::SPOT_DIRECTION => {
            if p.len() < 3 {
                return ctx.set_error(gl::INVALID_VALUE);
            }
            // Directions transform by the upper 3x3 of the modelview.
            l.spot_direction = glam::Mat3::from_mat4(mv) * Vec3::new(p[0], p[1], p[2]);
        }
        gl::SPOT_EXPONENT => {
            if !(0.0..=128.0).contains(&first) {
                return ctx.set_error(gl::INVALID_VALUE);
            }
            l.spot_exponent = first;
        }
        gl::SPOT_CUTOFF => {
            if !((0.0..=90.0).contains(&first) || first == 180.0) {
                return ctx.set_error(gl::INVALID_VALUE);
            }
            l.spot_cutoff = first;
        }
        gl::CONSTANT_ATTENUATION | gl::LINEAR_ATTENUATION | gl::QUADRATIC_ATTENUATION => {
            if first < 0.0 {
                return ctx.set_error(gl::INVALID_VALUE);
            }
            l.attenuation[(pname - gl::CONSTANT_ATTENUATION) as usize] = first;
        }
        _ => return ctx.set_error(gl::INVALID_ENUM),
    }
    ctx.dirty();
}

/// glLightModelfv / glLightModeli.
pub(crate) fn light_model<B: Backend>(ctx: &mut GlContext<B>, pname: GLenum, p: &[f32]) {
    if ctx.record(|| crate::lists::ListOp::LightModel(pname, p.to_vec())) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    let Some(&first) = p.first() else { return ctx.set_error(gl::INVALID_VALUE) };
    let l = &mut ctx.lighting;
    match pname {
        gl::LIGHT_MODEL_AMBIENT => match vec4(p) {
            Some(v) => l.model_ambient = v,
            None => return ctx.set_error(gl::INVALID_VALUE),
        },
        gl::LIGHT_MODEL_LOCAL_VIEWER => l.local_viewer = first != 0.0,
        gl::LIGHT_MODEL_TWO_SIDE => l.two_side = first != 0.0,
        gl::LIGHT_MODEL_COLOR_CONTROL => match first as u32 {
            gl::SINGLE_COLOR => l.separate_specular = false,
            gl::SEPARATE_SPECULAR_COLOR => l.separate_specular = true,
            _ => return ctx.set_error(gl::INVALID_ENUM),
        },
        _ => return ctx.set_error(gl::INVALID_ENUM),
    }
    ctx.dirty();
}

fn faces(face: GLenum) -> Option<&'static [usize]> {
    match face {
        gl::FRONT => Some(&[0]),
        gl::BACK => Some(&[1]),
        gl::FRONT_AND_BACK => Some(&[0, 1]),
        _ => None,
    }
}

/// glMaterialfv (allowed inside Begin/End, as GL allows).
pub(crate) fn material<B: Backend>(ctx: &mut GlContext<B>, face: GLenum, pname: GLenum, p: &[f32]) {
    if ctx.record(|| crate::lists::ListOp::Material(face, pname, p.to_vec())) {
        return;
    }
    let Some(fs) = faces(face) else { return ctx.set_error(gl::INVALID_ENUM) };
    let Some(&first) = p.first() else { return ctx.set_error(gl::INVALID_VALUE) };
    if pname == gl::SHININESS && !(0.0..=128.0).contains(&first) {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    let v = vec4(p);
    if pname != gl::SHININESS && pname != gl::COLOR_INDEXES && v.is_none() {
        if matches!(pname, gl::AMBIENT | gl::DIFFUSE | gl::SPECULAR | gl::EMISSION | gl::AMBIENT_AND_DIFFUSE) {
            return ctx.set_error(gl::INVALID_VALUE);
        }
        return ctx.set_error(gl::INVALID_ENUM);
    }
    let v = v.unwrap_or(Vec4::ZERO);
    for &f in fs {
        let m = &mut ctx.lighting.material[f];
        match pname {
            gl::AMBIENT => m.ambient = v,
            gl::DIFFUSE => m.diffuse = v,
            gl::SPECULAR => m.specular = v,
            gl::EMISSION => m.emission = v,
            gl::AMBIENT_AND_DIFFUSE => {
                m.ambient = v;
                m.diffuse = v
            }
            gl::SHININESS => m.shininess = first,
            gl::COLOR_INDEXES => {}
            _ => return ctx.set_error(gl::INVALID_ENUM),
        }
    }
    // A material change inside Begin/End applies to following vertices; ffvk captures
    // material per draw, so it takes effect from this primitive on.
    ctx.dirty();
}

/// glColorMaterial.
pub(crate) fn color_material<B: Backend>(ctx: &mut GlContext<B>, face: GLenum, mode: GLenum) {
    if ctx.record(|| crate::lists::ListOp::ColorMaterial(face, mode)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    let (Ok(face), Ok(mode)) = (Face::try_from(face), ColorMaterialMode::try_from(mode)) else {
        return ctx.set_error(gl::INVALID_ENUM);
    };
    ctx.lighting.color_material_face = face;
    ctx.lighting.color_material_mode = mode;
    ctx.dirty();
}
