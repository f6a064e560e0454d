//! Shader and pipeline keys derived from a draw's state. Derivation happens once per
//! distinct `DrawState` (shared by `Arc` between draws), so redundant GL calls cost a
//! pointer comparison.

use ffvk_gl::cmd::{BoundUnit, DrawState, Prim, RasterState};
use ffvk_gl::consts as gl;
use ffvk_gl::pixels::BaseFormat;
use ffvk_gl::texture::TexTarget;
use ffvk_gl::GLenum;
use ffvk_shadergen::{EnvAlpha, EnvColor, LightKey, ShaderKey, Target, TexGen, UnitKey};

use crate::conv;

/// A pipeline: program plus fixed raster state plus topology.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PipelineKey {
    /// Program.
    pub shader: ShaderKey,
    /// Raster state.
    pub raster: RasterState,
    /// Primitive class.
    pub prim: Prim,
    /// The render target has a depth attachment.
    pub depth: bool,
}

/// The texture environment lowered per base format (GL 2.1 tables 3.20–3.22, with Mesa's
/// choices for the undefined DECAL cases: pass the previous colour through).
pub fn lower_env(mode: GLenum, base: BaseFormat) -> (EnvColor, EnvAlpha) {
    use BaseFormat::*;
    use EnvAlpha as A;
    use EnvColor as C;
    match (mode, base) {
        (gl::REPLACE, Alpha) => (C::Prev, A::Tex),
        (gl::REPLACE, Luminance | Rgb) => (C::Tex, A::Prev),
        (gl::REPLACE, _) => (C::Tex, A::Tex),
        (gl::MODULATE, Alpha) => (C::Prev, A::Modulate),
        (gl::MODULATE, Luminance | Rgb) => (C::Modulate, A::Prev),
        (gl::MODULATE, _) => (C::Modulate, A::Modulate),
        (gl::DECAL, Rgb) => (C::Tex, A::Prev),
        (gl::DECAL, Rgba) => (C::Decal, A::Prev),
        (gl::DECAL, _) => (C::Prev, A::Prev),
        (gl::BLEND, Alpha) => (C::Prev, A::Modulate),
        (gl::BLEND, Luminance | Rgb) => (C::Blend, A::Prev),
        (gl::BLEND, Intensity) => (C::Blend, A::Blend),
        (gl::BLEND, _) => (C::Blend, A::Modulate),
        (gl::ADD, Alpha) => (C::Prev, A::Modulate),
        (gl::ADD, Luminance | Rgb) => (C::Add, A::Prev),
        (gl::ADD, Intensity) => (C::Add, A::Add),
        (gl::ADD, _) => (C::Add, A::Modulate),
        _ => (C::Modulate, A::Modulate),
    }
}

fn texgen(mode: Option<GLenum>) -> TexGen {
    match mode {
        Some(gl::OBJECT_LINEAR) => TexGen::ObjectLinear,
        Some(gl::EYE_LINEAR) => TexGen::EyeLinear,
        Some(gl::SPHERE_MAP) => TexGen::SphereMap,
        Some(gl::REFLECTION_MAP) => TexGen::ReflectionMap,
        Some(gl::NORMAL_MAP) => TexGen::NormalMap,
        _ => TexGen::Off,
    }
}

fn unit_key(u: &BoundUnit) -> UnitKey {
    let (env_color, env_alpha) = lower_env(u.env_mode, u.levels.format);
    UnitKey {
        target: match u.target {
            TexTarget::Tex2D => Target::Tex2D,
            TexTarget::Cube => Target::Cube,
        },
        texgen: u.texgen.map(texgen),
        texmat: u.texmat,
        env_color,
        env_alpha,
        gl_clamp: if u.target == TexTarget::Tex2D { conv::gl_clamp_bits(u) } else { 0 },
        expand: conv::expand(u.levels.format),
    }
}

fn alpha_func(f: Option<GLenum>) -> u8 {
    match f {
        None | Some(gl::ALWAYS) => 0,
        Some(gl::NEVER) => 1,
        Some(gl::LESS) => 2,
        Some(gl::EQUAL) => 3,
        Some(gl::LEQUAL) => 4,
        Some(gl::GREATER) => 5,
        Some(gl::NOTEQUAL) => 6,
        Some(_) => 7,
    }
}

fn color_material(cm: Option<(GLenum, GLenum)>) -> (u8, u8) {
    let Some((face, mode)) = cm else { return (0, 0) };
    let m = match mode {
        gl::AMBIENT => 1,
        gl::DIFFUSE => 2,
        gl::SPECULAR => 3,
        gl::EMISSION => 4,
        _ => 5,
    };
    let f = match face {
        gl::FRONT => 1,
        gl::BACK => 2,
        _ => 3,
    };
    (m, f)
}

/// The program key of a draw.
pub fn shader_key(s: &DrawState, prim: Prim) -> ShaderKey {
    let mut k = ShaderKey::default();
    for (i, u) in s.units.iter().enumerate() {
        if let Some(u) = u {
            k.units[i] = unit_key(u);
        }
    }
    let l = &s.lighting;
    let (cm, cmf) = color_material(l.color_material);
    let u = &s.uniforms;
    let bits = |f: &dyn Fn(usize) -> bool| {
        (0..8).fold(0u8, |m, i| if l.mask & (1 << i) != 0 && f(i) { m | 1 << i } else { m })
    };
    let nonzero = |c: [f32; 4]| c[..3].iter().any(|&v| v != 0.0);
    let light_spec = (0..8).any(|i| l.mask & (1 << i) != 0 && nonzero(u.light_specular[i]));
    let mat_spec = nonzero(u.mat_specular[0]) || nonzero(u.mat_specular[1]) || cm == 3;
    k.light = if l.enabled {
        LightKey {
            positional: bits(&|i| u.light_position[i][3] != 0.0),
            spot: bits(&|i| u.light_spot[i][3] > -1.5),
            specular: light_spec && mat_spec,
            enabled: true,
            lights: l.mask,
            two_side: l.two_side,
            local_viewer: l.local_viewer,
            separate_specular: l.separate_specular,
            color_material: cm,
            color_material_faces: cmf,
        }
    } else {
        LightKey::default()
    };
    let needs_normal =
        l.enabled || k.units.iter().any(|u| u.texgen.iter().any(|g| *g as u8 >= TexGen::SphereMap as u8));
    k.normalize = s.normalize && needs_normal;
    k.rescale_normal = s.rescale_normal && !s.normalize && needs_normal;
    k.alpha_func = alpha_func(s.alpha_func);
    k.flat = s.flat;
    k.points = prim == Prim::Points || s.raster.polygon_mode[0] == gl::POINT;
    k.layered = s.layered;
    k.paraboloid = s.paraboloid;
    // The direct look-up needs both maps bound as 2D textures.
    k.dp_direct = s.dp_direct && k.units[0].target == Target::Tex2D && k.units[1].target == Target::Tex2D;
    k
}
