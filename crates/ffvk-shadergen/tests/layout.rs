//! The per-draw uniform block: std140 offsets of the GLSL block in `common.glsl`, computed
//! by rule from its text, equal the Rust struct's (`DrawUniforms`), field by field.

use std::mem::{offset_of, size_of};

use ffvk_gl::cmd::DrawUniforms;

/// (name, offset, size) of every member of the block, by std140 rules for the types the
/// block uses (vec4, uvec4 and mat4, and arrays of them: every element is 16-byte aligned).
fn glsl_block(name: &str) -> Vec<(String, usize, usize)> {
    let text = ffvk_shadergen::source("common.glsl").expect("common.glsl");
    let open = format!("uniform {name} {{");
    let start = text.find(&open).expect("the block") + open.len();
    let body = &text[start..start + text[start..].find('}').expect("block end")];
    let mut offset = 0usize;
    let mut out = Vec::new();
    for line in body.lines() {
        let decl = line.split("//").next().unwrap_or("").trim();
        let Some(decl) = decl.strip_suffix(';') else { continue };
        let (ty, name) = decl.split_once(' ').expect("type and name");
        let (name, count) = match name.split_once('[') {
            Some((n, c)) => (n, c.trim_end_matches(']').parse::<usize>().expect("array length")),
            None => (name, 1),
        };
        let size = match ty {
            "vec4" | "uvec4" => 16,
            "mat4" => 64,
            t => panic!("type {t} has no std140 rule here; add it"),
        };
        // vec4 and mat4 (as four vec4 columns) are 16-byte aligned, and so is every array element.
        offset = offset.next_multiple_of(16);
        out.push((name.to_string(), offset, size * count));
        offset += size * count;
    }
    out
}

macro_rules! rust_fields {
    ($($f:ident),* $(,)?) => {
        vec![$((stringify!($f).to_string(), offset_of!(DrawUniforms, $f), size_of_field(|u: &DrawUniforms| &u.$f))),*]
    };
}

fn size_of_field<T>(_: impl Fn(&DrawUniforms) -> &T) -> usize {
    size_of::<T>()
}

#[test]
fn draw_uniforms_match_the_glsl_block_std140() {
    let rust = rust_fields!(
        mvp,
        modelview,
        normal_matrix,
        texmat,
        obj_plane,
        eye_plane,
        light_ambient,
        light_diffuse,
        light_specular,
        light_position,
        light_spot,
        light_atten,
        mat_emission,
        mat_ambient,
        mat_diffuse,
        mat_specular,
        mat_shininess,
        scene_ambient,
        face_vp,
        dp,
        clip_plane,
        point_atten,
        point_clamp,
        viewport,
        misc,
        env_color,
        fog_color,
        fog_params,
        alpha_ref,
        polycube,
        stipple,
        uber,
    );
    let glsl = glsl_block("Draw");
    assert_eq!(glsl, rust, "GLSL block (left) vs DrawUniforms (right)");
    let end = glsl.last().map(|(_, o, s)| o + s).unwrap_or(0);
    assert_eq!(end, size_of::<DrawUniforms>(), "no member of DrawUniforms is missing from the block");
}

/// The fragment stage's block is `DrawUniforms` from `FRAGMENT_UNIFORMS_OFFSET` to the end:
/// the same members at the same offsets less that one, at the binding the renderer pushes.
#[test]
fn fragment_block_is_the_tail_of_draw_uniforms() {
    use ffvk_gl::cmd::FRAGMENT_UNIFORMS_OFFSET;
    let whole = glsl_block("Draw");
    let at = whole.iter().position(|(n, o, _)| n == "env_color" && *o == FRAGMENT_UNIFORMS_OFFSET).expect("env_color");
    let tail: Vec<_> = whole[at..].iter().map(|(n, o, s)| (n.clone(), o - FRAGMENT_UNIFORMS_OFFSET, *s)).collect();
    assert_eq!(glsl_block("DrawFragment"), tail, "DrawFragment (left) vs the tail of Draw (right)");
    let text = ffvk_shadergen::source("common.glsl").expect("common.glsl");
    let decl = format!("binding = {}) uniform DrawFragment", ffvk_shadergen::FRAGMENT_UNIFORM_BINDING);
    assert!(text.contains(&decl), "common.glsl declares DrawFragment at FRAGMENT_UNIFORM_BINDING");
    assert_eq!(FRAGMENT_UNIFORMS_OFFSET % 16, 0);
}
