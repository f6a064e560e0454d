//! Shader-key derivation: each GL state change flips exactly the key fields it should (and
//! only in the stage that sees it), over a backend that executes nothing.

use std::sync::Arc;

use ffvk_gl::cmd::{Cmd, CommandList, DrawState, Prim};
use ffvk_gl::consts as gl;
use ffvk_gl::enums::{ColorMaterialMode, CompareFunc, Face, TexGenMode};
use ffvk_gl::key::{fragment_key, lower_env, vertex_key, EnvAlpha, EnvColor, FragmentKey, VertexKey};
use ffvk_gl::pixels::BaseFormat;
use ffvk_gl::texture::TexTarget;
use ffvk_gl::{Backend, BackendError, Gl, GlContext};

#[derive(Default)]
struct LastDraw(Option<Arc<DrawState>>);

impl Backend for LastDraw {
    fn execute(&mut self, list: &mut CommandList) -> Result<(), BackendError> {
        for cmd in &list.cmds {
            if let Cmd::Draw { state, .. } = cmd {
                self.0 = Some(state.clone());
            }
        }
        list.reset();
        Ok(())
    }
    fn read_rgba8(&mut self, list: &mut CommandList, rect: [i32; 4]) -> Result<Vec<u8>, BackendError> {
        self.execute(list)?;
        Ok(vec![0; (rect[2].max(0) * rect[3].max(0) * 4) as usize])
    }
    fn finish(&mut self, list: &mut CommandList) -> Result<(), BackendError> {
        self.execute(list)
    }
    fn framebuffer_size(&self) -> (u32, u32) {
        (16, 16)
    }
}

/// A context with a 1×1 RGBA texture enabled on unit 0.
fn textured() -> GlContext<LastDraw> {
    let mut ctx = GlContext::new(LastDraw::default());
    let name = ctx.gen_textures(1)[0];
    ctx.bind_texture(gl::TEXTURE_2D, name);
    ctx.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 1, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&[255; 4]));
    ctx.enable(gl::TEXTURE_2D);
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    ctx
}

fn keys(ctx: &mut GlContext<LastDraw>) -> (VertexKey, FragmentKey) {
    ctx.begin(gl::TRIANGLES);
    for v in [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)] {
        ctx.vertex2f(v.0, v.1);
    }
    ctx.end();
    ctx.finish();
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    let s = ctx.backend_mut().0.take().expect("the triangle reached the backend");
    (vertex_key(&s, Prim::Triangles), fragment_key(&s))
}

type Change = (&'static str, fn(&mut GlContext<LastDraw>), fn(&mut VertexKey, &mut FragmentKey));

/// Each GL change, and the key it must give: the base key with exactly these edits.
const CHANGES: &[Change] = &[
    (
        "texgen S sphere map",
        |g| {
            g.tex_gen_i(gl::S, gl::TEXTURE_GEN_MODE, gl::SPHERE_MAP as i32);
            g.enable(gl::TEXTURE_GEN_S);
        },
        |v, _| v.units[0].texgen[0] = Some(TexGenMode::SphereMap),
    ),
    (
        "texgen T enabled (EYE_LINEAR default)",
        |g| g.enable(gl::TEXTURE_GEN_T),
        |v, _| v.units[0].texgen[1] = Some(TexGenMode::EyeLinear),
    ),
    (
        "texgen mode without the enable",
        |g| g.tex_gen_i(gl::S, gl::TEXTURE_GEN_MODE, gl::OBJECT_LINEAR as i32),
        |_, _| {},
    ),
    (
        "env REPLACE",
        |g| g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32),
        |_, f| (f.units[0].env_color, f.units[0].env_alpha) = (EnvColor::Tex, EnvAlpha::Tex),
    ),
    (
        "env COMBINE (GL's initial combiner: MODULATE of texture and previous)",
        |g| g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::COMBINE as i32),
        |_, f| {
            (f.units[0].env_color, f.units[0].env_alpha) = (EnvColor::Prev, EnvAlpha::Prev);
            f.units[0].combine = Some(ffvk_gl::key::CombineKey::default());
        },
    ),
    (
        "combiner state while the mode is MODULATE (no key change)",
        |g| g.tex_env_i(gl::TEXTURE_ENV, gl::COMBINE_RGB, gl::DOT3_RGB as i32),
        |_, _| {},
    ),
    ("TEXTURE_1D beside a complete TEXTURE_2D (2D wins: no change)", |g| g.enable(gl::TEXTURE_1D), |_, _| {}),
    ("TEXTURE_3D with its default object incomplete (no change)", |g| g.enable(gl::TEXTURE_3D), |_, _| {}),
    (
        "a complete TEXTURE_3D beside TEXTURE_2D (3D wins)",
        |g| {
            g.tex_image_3d(gl::TEXTURE_3D, 0, gl::RGBA as i32, 1, 1, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&[9; 4]));
            g.tex_parameter_i(gl::TEXTURE_3D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
            g.enable(gl::TEXTURE_3D);
        },
        |_, f| f.units[0].target = Some(ffvk_gl::texture::TexTarget::Tex3D),
    ),
    (
        "wrap S CLAMP",
        |g| g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::CLAMP as i32),
        |_, f| f.units[0].gl_clamp[0] = true,
    ),
    (
        "wrap T MIRROR_CLAMP_EXT",
        |g| g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_T, gl::MIRROR_CLAMP_EXT as i32),
        |_, f| (f.units[0].gl_clamp[1], f.units[0].mirror[1]) = (true, true),
    ),
    (
        "wrap S MIRROR_CLAMP_TO_BORDER_EXT",
        |g| g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::MIRROR_CLAMP_TO_BORDER_EXT as i32),
        |_, f| f.units[0].mirror[0] = true,
    ),
    (
        "min filter (sampler state only)",
        |g| g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32),
        |_, _| {},
    ),
    (
        "texture matrix",
        |g| {
            g.matrix_mode(gl::TEXTURE);
            g.translate_f(0.5, 0.0, 0.0);
            g.matrix_mode(gl::MODELVIEW);
        },
        |v, _| v.units[0].texmat = true,
    ),
    (
        "texture off",
        |g| g.disable(gl::TEXTURE_2D),
        |v, f| {
            v.units[0] = Default::default();
            f.units[0] = Default::default();
        },
    ),
    (
        "alpha test GREATER",
        |g| {
            g.enable(gl::ALPHA_TEST);
            g.alpha_func(gl::GREATER, 0.5);
        },
        |_, f| f.alpha_func = Some(CompareFunc::Greater),
    ),
    ("alpha test ALWAYS is no test", |g| g.enable(gl::ALPHA_TEST), |_, _| {}),
    ("flat shading", |g| g.shade_model(gl::FLAT), |v, f| (v.flat, f.flat) = (true, true)),
    ("fog", |g| g.enable(gl::FOG), |v, f| (v.fog, f.fog) = (true, Some(ffvk_gl::enums::FogMode::Exp))),
    (
        "fog LINEAR",
        |g| {
            g.enable(gl::FOG);
            g.fog_i(gl::FOG_MODE, gl::LINEAR as i32);
        },
        |v, f| (v.fog, f.fog) = (true, Some(ffvk_gl::enums::FogMode::Linear)),
    ),
    ("fog values are uniforms", |g| g.fog_f(gl::FOG_DENSITY, 0.5), |_, _| {}),
    ("colour sum", |g| g.enable(gl::COLOR_SUM), |v, f| (v.color_sum, f.separate_specular_color) = (true, true)),
    (
        "colour sum lit: the lighting key only",
        |g| {
            g.enable(gl::COLOR_SUM);
            g.enable(gl::LIGHTING);
        },
        |v, _| v.light.enabled = true,
    ),
    (
        "secondary colour and fog coordinate values are vertex data",
        |g| {
            g.secondary_color3f(1.0, 0.0, 0.0);
            g.fog_coord_f(3.0);
        },
        |_, _| {},
    ),
    (
        "fog from the fog coordinate",
        |g| {
            g.enable(gl::FOG);
            g.fog_i(gl::FOG_COORDINATE_SOURCE, gl::FOG_COORDINATE as i32);
        },
        |v, f| (v.fog, v.fog_coord, f.fog) = (true, true, Some(ffvk_gl::enums::FogMode::Exp)),
    ),
    ("fog coordinate source without fog", |g| g.fog_i(gl::FOG_COORDINATE_SOURCE, gl::FOG_COORDINATE as i32), |_, _| {}),
    (
        "fog distance mode radial (vertex half only)",
        |g| {
            g.enable(gl::FOG);
            g.fog_i(gl::FOG_DISTANCE_MODE_NV, gl::EYE_RADIAL_NV as i32);
        },
        |v, f| {
            (v.fog, f.fog) = (true, Some(ffvk_gl::enums::FogMode::Exp));
            v.fog_distance = ffvk_gl::enums::FogDistanceMode::EyeRadial;
        },
    ),
    ("fog distance mode without fog", |g| g.fog_i(gl::FOG_DISTANCE_MODE_NV, gl::EYE_RADIAL_NV as i32), |_, _| {}),
    (
        "fog distance mode under fog coordinates",
        |g| {
            g.enable(gl::FOG);
            g.fog_i(gl::FOG_COORDINATE_SOURCE, gl::FOG_COORDINATE as i32);
            g.fog_i(gl::FOG_DISTANCE_MODE_NV, gl::EYE_PLANE as i32);
        },
        |v, f| (v.fog, v.fog_coord, f.fog) = (true, true, Some(ffvk_gl::enums::FogMode::Exp)),
    ),
    (
        "clip planes 0 and 5 (vertex half only)",
        |g| {
            g.enable(gl::CLIP_PLANE0);
            g.enable(gl::CLIP_PLANE0 + 5);
        },
        |v, _| v.clip_planes = 0b10_0001,
    ),
    ("clip plane equations are uniforms", |g| g.clip_plane(gl::CLIP_PLANE0, [1.0, 0.0, 0.0, 0.0]), |_, _| {}),
    (
        "stencil is pipeline state",
        |g| {
            g.enable(gl::STENCIL_TEST);
            g.stencil_func(gl::LESS, 1, 1);
        },
        |_, _| {},
    ),
    ("logic op is pipeline state", |g| g.enable(gl::COLOR_LOGIC_OP), |_, _| {}),
    (
        "lighting",
        |g| g.enable(gl::LIGHTING),
        |v, _| {
            v.light.enabled = true;
        },
    ),
    (
        "light 0 with lighting",
        |g| {
            g.enable(gl::LIGHTING);
            g.enable(gl::LIGHT0);
        },
        |v, _| {
            v.light.enabled = true;
            v.light.lights = 1;
        },
    ),
    (
        "two-sided lighting",
        |g| {
            g.enable(gl::LIGHTING);
            g.light_model_i(gl::LIGHT_MODEL_TWO_SIDE, 1);
        },
        |v, f| {
            v.light.enabled = true;
            v.light.two_side = true;
            f.two_side_color = true;
        },
    ),
    ("two-sided model without lighting", |g| g.light_model_i(gl::LIGHT_MODEL_TWO_SIDE, 1), |_, _| {}),
    (
        "colour material",
        |g| {
            g.enable(gl::LIGHTING);
            g.color_material(gl::FRONT, gl::DIFFUSE);
            g.enable(gl::COLOR_MATERIAL);
        },
        |v, _| {
            v.light.enabled = true;
            v.light.color_material = Some((Face::Front, ColorMaterialMode::Diffuse));
        },
    ),
    ("normalize without a normal read", |g| g.enable(gl::NORMALIZE), |_, _| {}),
    (
        "normalize with lighting",
        |g| {
            g.enable(gl::LIGHTING);
            g.enable(gl::NORMALIZE);
        },
        |v, _| {
            v.light.enabled = true;
            v.normalize = true;
        },
    ),
    (
        "polygon mode POINT",
        |g| g.polygon_mode(gl::FRONT_AND_BACK, gl::POINT),
        |v, _| {
            v.points = true;
            v.point_legacy = true;
        },
    ),
    (
        "point sprites and attenuation under polygon mode POINT",
        |g| {
            g.polygon_mode(gl::FRONT_AND_BACK, gl::POINT);
            g.enable(ffvk_gl::points::POINT_SPRITE);
            g.point_parameter_fv(ffvk_gl::points::POINT_DISTANCE_ATTENUATION, &[0.0, 1.0, 0.0]);
        },
        |v, _| {
            v.points = true;
            v.point_atten = true;
        },
    ),
    (
        "attenuation alone does not touch non-point draws",
        |g| g.point_parameter_fv(ffvk_gl::points::POINT_DISTANCE_ATTENUATION, &[0.0, 1.0, 0.0]),
        |_, _| {},
    ),
    ("depth func (pipeline state only)", |g| g.depth_func(gl::LEQUAL), |_, _| {}),
    (
        "blend (pipeline state only)",
        |g| {
            g.enable(gl::BLEND);
            g.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
        },
        |_, _| {},
    ),
];

#[test]
fn each_state_change_flips_exactly_its_key_fields() {
    let base = keys(&mut textured());
    assert!(base.0.units[0].enabled && base.1.units[0].target == Some(TexTarget::Tex2D));
    for (name, change, edit) in CHANGES {
        let mut ctx = textured();
        change(&mut ctx);
        let got = keys(&mut ctx);
        let mut want = base;
        edit(&mut want.0, &mut want.1);
        assert_eq!(got.0, want.0, "{name}: vertex key");
        assert_eq!(got.1, want.1, "{name}: fragment key");
    }
}

/// The vertex half alone changes for texgen: that is what lets the fragment shader be reused.
#[test]
fn texgen_leaves_the_fragment_key_alone() {
    let mut ctx = textured();
    let before = keys(&mut ctx);
    for (c, mode) in [(gl::S, gl::REFLECTION_MAP), (gl::T, gl::NORMAL_MAP), (gl::R, gl::OBJECT_LINEAR)] {
        ctx.tex_gen_i(c, gl::TEXTURE_GEN_MODE, mode as i32);
    }
    for cap in [gl::TEXTURE_GEN_S, gl::TEXTURE_GEN_T, gl::TEXTURE_GEN_R, gl::TEXTURE_GEN_Q] {
        ctx.enable(cap);
    }
    let after = keys(&mut ctx);
    assert_ne!(after.0, before.0);
    assert_eq!(after.1, before.1);
    assert!(after.0.needs_normal() && !after.0.uses_texcoord(0), "all four generated, normal-based");
}

#[test]
fn env_lowering_covers_every_mode_and_base() {
    use ffvk_gl::enums::EnvMode;
    let bases = [
        BaseFormat::Alpha,
        BaseFormat::Luminance,
        BaseFormat::LuminanceAlpha,
        BaseFormat::Intensity,
        BaseFormat::Rgb,
        BaseFormat::Rgba,
    ];
    for m in EnvMode::ALL {
        for b in bases {
            let (c, a) = lower_env(*m, b);
            // Alpha-only textures never change the colour; RGB and LUMINANCE never the alpha.
            if b == BaseFormat::Alpha {
                assert_eq!(c, EnvColor::Prev, "{m:?} {b:?}");
            }
            if matches!(b, BaseFormat::Rgb | BaseFormat::Luminance) {
                assert_eq!(a, EnvAlpha::Prev, "{m:?} {b:?}");
            }
        }
    }
    assert_eq!(lower_env(EnvMode::Decal, BaseFormat::Rgba), (EnvColor::Decal, EnvAlpha::Prev));
    assert_eq!(lower_env(EnvMode::Blend, BaseFormat::Intensity), (EnvColor::Blend, EnvAlpha::Blend));
}

/// COMBINE4_NV changes only ADD and ADD_SIGNED (to sums of two products): they alone read
/// the fourth argument, and every other function keys as under GL_COMBINE.
#[test]
fn combine4_keys_four_arguments_only_for_its_sums_of_products() {
    use ffvk_gl::combine::Combine;
    use ffvk_gl::enums::{CombineFunc, CombineSource};
    let mut c = Combine { rgb: CombineFunc::Add, ..Combine::default() };
    c.src_rgb[3] = CombineSource::Texture0;
    c.src_alpha[3] = CombineSource::PrimaryColor;
    let four = c.key(true);
    assert!(four.four);
    assert_eq!(four.src_rgb[3], CombineSource::Texture0);
    // Alpha is MODULATE: its third and fourth arguments are not read.
    assert_eq!(four.src_alpha[2..], [CombineSource::Zero; 2]);
    let two = c.key(false);
    assert!(!two.four);
    assert_eq!(two.src_rgb[2..], [CombineSource::Zero; 2]);
    c.alpha = CombineFunc::AddSigned;
    assert_eq!(c.key(true).src_alpha[3], CombineSource::PrimaryColor);
    for f in [CombineFunc::Modulate, CombineFunc::Interpolate, CombineFunc::Dot3Rgba, CombineFunc::ModulateAddAti] {
        let c = Combine { rgb: f, alpha: CombineFunc::Replace, ..c };
        assert_eq!(c.key(true), c.key(false), "{f:?}");
    }
}
