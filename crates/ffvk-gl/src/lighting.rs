//! glLight, glLightModel, glMaterial, glColorMaterial with GL's validation.
//! Positions and spot directions are taken to eye space at specification time.

use glam::{Vec3, Vec4};

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::enums::{ColorMaterialMode, Face};
use crate::query::Queried;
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

/// glMaterialfv (allowed inside Begin/End, as GL allows: there the change applies to the
/// vertices that follow it, `matdraw.rs`).
pub(crate) fn material<B: Backend>(ctx: &mut GlContext<B>, face: GLenum, pname: GLenum, p: &[f32]) {
    let parsed = parse_material(face, pname, p);
    if let (Some(_), Ok(c)) = (ctx.immediate.mode, &parsed) {
        let im = &mut ctx.immediate;
        if im.materials.is_empty() {
            im.material_start = ctx.lighting.material;
        }
        im.materials.push(crate::matdraw::MaterialChange { at: im.vertices.len() as u32, ..*c });
    }
    if ctx.record(|| crate::lists::ListOp::Material(face, pname, p.to_vec())) {
        return;
    }
    let before = ctx.lighting.material;
    match parsed {
        Ok(c) => c.apply(&mut ctx.lighting.material),
        Err(e) => return ctx.set_error(e),
    }
    // Programs repeat the same glMaterial before every primitive (xscreensaver's
    // superquadrics: 625 a frame, all equal): an unchanged material keeps the draw state,
    // so those primitives still share one state and merge into one draw.
    if !same_bits(&before, &ctx.lighting.material) {
        ctx.dirty();
    }
}

/// Whether two materials are bit for bit equal (the uniforms the draws read would be).
fn same_bits(a: &[crate::state::Material; 2], b: &[crate::state::Material; 2]) -> bool {
    let bits = |m: &crate::state::Material| {
        let v = [m.ambient, m.diffuse, m.specular, m.emission].map(|c| c.to_array().map(f32::to_bits));
        (v, m.shininess.to_bits(), m.color_indexes.map(f32::to_bits))
    };
    a.iter().zip(b).all(|(x, y)| bits(x) == bits(y))
}

/// glMaterial's arguments validated as GL does (the error it records otherwise).
fn parse_material(face: GLenum, pname: GLenum, p: &[f32]) -> Result<crate::matdraw::MaterialChange, GLenum> {
    let faces = match faces(face) {
        Some(fs) => fs.iter().fold(0u8, |m, &f| m | 1 << f),
        None => return Err(gl::INVALID_ENUM),
    };
    let Some(&first) = p.first() else { return Err(gl::INVALID_VALUE) };
    let value = match pname {
        gl::SHININESS if !(0.0..=128.0).contains(&first) => return Err(gl::INVALID_VALUE),
        gl::SHININESS => Vec4::new(first, 0.0, 0.0, 0.0),
        gl::COLOR_INDEXES if p.len() < 3 => return Err(gl::INVALID_VALUE),
        gl::COLOR_INDEXES => Vec4::new(p[0], p[1], p[2], 0.0),
        gl::AMBIENT | gl::DIFFUSE | gl::SPECULAR | gl::EMISSION | gl::AMBIENT_AND_DIFFUSE => {
            vec4(p).ok_or(gl::INVALID_VALUE)?
        }
        _ => return Err(gl::INVALID_ENUM),
    };
    Ok(crate::matdraw::MaterialChange { at: 0, faces, pname, value })
}

/// While COLOR_MATERIAL is enabled the tracked material properties are the current colour
/// (GL 2.1 §2.14.3). ffvk's shaders apply the tracking per vertex; this writes the colour
/// into the state where GL keeps it: when tracking stops (glDisable, a new glColorMaterial)
/// and for glGetMaterial.
pub(crate) fn latch_color_material(l: &mut crate::state::Lighting, color: [f32; 4]) {
    if !l.color_material {
        return;
    }
    let c = Vec4::from_array(color);
    let faces: &[usize] = match l.color_material_face {
        Face::Front => &[0],
        Face::Back => &[1],
        Face::FrontAndBack => &[0, 1],
    };
    for &f in faces {
        let m = &mut l.material[f];
        match l.color_material_mode {
            ColorMaterialMode::Ambient => m.ambient = c,
            ColorMaterialMode::Diffuse => m.diffuse = c,
            ColorMaterialMode::Specular => m.specular = c,
            ColorMaterialMode::Emission => m.emission = c,
            ColorMaterialMode::AmbientAndDiffuse => {
                m.ambient = c;
                m.diffuse = c;
            }
        }
    }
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
    // The properties tracked until now keep the colour they had.
    let color = ctx.current.color;
    latch_color_material(&mut ctx.lighting, color);
    ctx.lighting.color_material_face = face;
    ctx.lighting.color_material_mode = mode;
    ctx.dirty();
}

/// glGetLight{f,i}v: INVALID_ENUM for a light or pname GL does not have. Position and spot
/// direction are returned in eye space, as glLight stored them.
pub(crate) fn get_light<B: Backend>(ctx: &mut GlContext<B>, light: GLenum, pname: GLenum) -> Option<Queried> {
    if ctx.in_begin() {
        return None;
    }
    let i = light.wrapping_sub(gl::LIGHT0) as usize;
    let l = ctx.lighting.lights.get(i);
    let v = l.and_then(|l| {
        Some(match pname {
            gl::AMBIENT => Queried::Color(l.ambient.to_array().to_vec()),
            gl::DIFFUSE => Queried::Color(l.diffuse.to_array().to_vec()),
            gl::SPECULAR => Queried::Color(l.specular.to_array().to_vec()),
            gl::POSITION => Queried::Floats(l.position.to_array().to_vec()),
            gl::SPOT_DIRECTION => Queried::Floats(l.spot_direction.to_array().to_vec()),
            gl::SPOT_EXPONENT => Queried::Floats(vec![l.spot_exponent]),
            gl::SPOT_CUTOFF => Queried::Floats(vec![l.spot_cutoff]),
            gl::CONSTANT_ATTENUATION | gl::LINEAR_ATTENUATION | gl::QUADRATIC_ATTENUATION => {
                Queried::Floats(vec![l.attenuation[(pname - gl::CONSTANT_ATTENUATION) as usize]])
            }
            _ => return None,
        })
    });
    if v.is_none() {
        ctx.set_error_why(
            gl::INVALID_ENUM,
            format_args!("light {} pname {}", crate::debug::enum_label(light), crate::debug::enum_label(pname)),
        );
    }
    v
}

/// glGetMaterial{f,i}v: face FRONT or BACK (FRONT_AND_BACK is INVALID_ENUM, as in GL).
/// While COLOR_MATERIAL is enabled the tracked properties read as the current colour.
pub(crate) fn get_material<B: Backend>(ctx: &mut GlContext<B>, face: GLenum, pname: GLenum) -> Option<Queried> {
    if ctx.in_begin() {
        return None;
    }
    let f = match face {
        gl::FRONT => Some(0),
        gl::BACK => Some(1),
        _ => None,
    };
    let mut m = ctx.lighting.clone();
    latch_color_material(&mut m, ctx.current.color);
    let color = |v: Vec4| Queried::Color(v.to_array().to_vec());
    let v = f.and_then(|f| {
        let m = &m.material[f];
        Some(match pname {
            gl::AMBIENT => color(m.ambient),
            gl::DIFFUSE => color(m.diffuse),
            gl::SPECULAR => color(m.specular),
            gl::EMISSION => color(m.emission),
            gl::SHININESS => Queried::Rounded(vec![m.shininess]),
            gl::COLOR_INDEXES => Queried::Rounded(m.color_indexes.to_vec()),
            _ => return None,
        })
    });
    if v.is_none() {
        ctx.set_error_why(
            gl::INVALID_ENUM,
            format_args!("face {} pname {}", crate::debug::enum_label(face), crate::debug::enum_label(pname)),
        );
    }
    v
}
