//! The program key (its two halves are derived in [`ffvk_gl::key`], beside the state) and
//! its GLSL preprocessor definitions: one `#define` per key field, and the named codes the
//! templates in `glsl/` compare those fields with. The codes come from exhaustive matches
//! over the key's enums, so a new variant does not compile until it has a GLSL code, and
//! the GLSL never keeps a copy of the numbers.

use ffvk_gl::cmd::Paraboloid;
use ffvk_gl::enums::{
    ColorMaterialMode, CombineFunc, CombineOperand, CombineSource, CompareFunc, Face, FogDistanceMode, FogMode,
    Swizzle, TexGenMode,
};
pub use ffvk_gl::key::{
    CombineKey, EnvAlpha, EnvColor, FragmentKey, FragmentUnitKey, LightKey, VertexKey, VertexUnitKey, MAX_LIGHTS,
    MAX_UNITS,
};
use ffvk_gl::pixels::BaseFormat;
use ffvk_gl::texture::TexTarget;

/// Everything that selects a generated program: the vertex and the fragment half, each
/// compiled and cached on its own.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct ShaderKey {
    /// Vertex half.
    pub vs: VertexKey,
    /// Fragment half.
    pub fs: FragmentKey,
}

impl ShaderKey {
    /// Whether the vertex shader reads attribute `location` (0 position, 1 normal,
    /// 2 colour, 3.. texcoords): pipelines bind exactly these.
    pub fn uses_attribute(&self, location: u32) -> bool {
        self.vs.uses_attribute(location)
    }

    /// Every definition of both halves (with the shared codes), for diagnostics and for
    /// compiling one template by hand.
    pub fn defines(&self) -> Vec<(String, String)> {
        let mut d = vertex_defines(&self.vs);
        for (k, v) in fragment_defines(&self.fs) {
            if !d.iter().any(|(n, _)| *n == k) {
                d.push((k, v));
            }
        }
        d
    }
}

/// A family of named GLSL codes: `(name, code)` per value.
type Codes = Vec<(&'static str, u32)>;

fn target_code(t: Option<TexTarget>) -> (&'static str, u32) {
    match t {
        None => ("TARGET_NONE", 0),
        Some(TexTarget::Tex2D) => ("TARGET_2D", 1),
        Some(TexTarget::CubeMap) => ("TARGET_CUBE", 2),
        Some(TexTarget::Tex1D) => ("TARGET_1D", 3),
        Some(TexTarget::Tex3D) => ("TARGET_3D", 4),
        Some(TexTarget::Rect) => ("TARGET_RECT", 5),
    }
}

pub(crate) fn gen_code(g: Option<TexGenMode>) -> (&'static str, u32) {
    match g {
        None => ("GEN_OFF", 0),
        Some(TexGenMode::ObjectLinear) => ("GEN_OBJECT", 1),
        Some(TexGenMode::EyeLinear) => ("GEN_EYE", 2),
        Some(TexGenMode::SphereMap) => ("GEN_SPHERE", 3),
        Some(TexGenMode::ReflectionMap) => ("GEN_REFLECTION", 4),
        Some(TexGenMode::NormalMap) => ("GEN_NORMAL", 5),
    }
}

pub(crate) fn env_rgb_code(e: EnvColor) -> (&'static str, u32) {
    match e {
        EnvColor::Prev => ("ENV_RGB_PREV", 0),
        EnvColor::Tex => ("ENV_RGB_TEX", 1),
        EnvColor::Modulate => ("ENV_RGB_MODULATE", 2),
        EnvColor::Decal => ("ENV_RGB_DECAL", 3),
        EnvColor::Blend => ("ENV_RGB_BLEND", 4),
        EnvColor::Add => ("ENV_RGB_ADD", 5),
    }
}

pub(crate) fn env_a_code(e: EnvAlpha) -> (&'static str, u32) {
    match e {
        EnvAlpha::Prev => ("ENV_A_PREV", 0),
        EnvAlpha::Tex => ("ENV_A_TEX", 1),
        EnvAlpha::Modulate => ("ENV_A_MODULATE", 2),
        EnvAlpha::Blend => ("ENV_A_BLEND", 3),
        EnvAlpha::Add => ("ENV_A_ADD", 4),
    }
}

fn cmb_func_code(f: CombineFunc) -> (&'static str, u32) {
    match f {
        CombineFunc::Replace => ("CMB_REPLACE", 0),
        CombineFunc::Modulate => ("CMB_MODULATE", 1),
        CombineFunc::Add => ("CMB_ADD", 2),
        CombineFunc::AddSigned => ("CMB_ADD_SIGNED", 3),
        CombineFunc::Interpolate => ("CMB_INTERPOLATE", 4),
        CombineFunc::Subtract => ("CMB_SUBTRACT", 5),
        CombineFunc::Dot3Rgb => ("CMB_DOT3_RGB", 6),
        CombineFunc::Dot3Rgba => ("CMB_DOT3_RGBA", 7),
        CombineFunc::Dot3RgbExt => ("CMB_DOT3_RGB_EXT", 8),
        CombineFunc::Dot3RgbaExt => ("CMB_DOT3_RGBA_EXT", 9),
        CombineFunc::ModulateAddAti => ("CMB_MODULATE_ADD_ATI", 10),
        CombineFunc::ModulateSignedAddAti => ("CMB_MODULATE_SIGNED_ADD_ATI", 11),
        CombineFunc::ModulateSubtractAti => ("CMB_MODULATE_SUBTRACT_ATI", 12),
    }
}

/// The crossbar sources are `CMB_SRC_TEXTURE0 + n` (the GLSL indexes the texels with it).
fn cmb_src_code(s: CombineSource) -> (&'static str, u32) {
    match s {
        CombineSource::Texture => ("CMB_SRC_TEXTURE", 0),
        CombineSource::Constant => ("CMB_SRC_CONSTANT", 1),
        CombineSource::PrimaryColor => ("CMB_SRC_PRIMARY_COLOR", 2),
        CombineSource::Previous => ("CMB_SRC_PREVIOUS", 3),
        CombineSource::Zero => ("CMB_SRC_ZERO", 4),
        CombineSource::One => ("CMB_SRC_ONE", 5),
        CombineSource::Texture0 => ("CMB_SRC_TEXTURE0", 8),
        CombineSource::Texture1 => ("CMB_SRC_TEXTURE1", 9),
        CombineSource::Texture2 => ("CMB_SRC_TEXTURE2", 10),
        CombineSource::Texture3 => ("CMB_SRC_TEXTURE3", 11),
        CombineSource::Texture4 => ("CMB_SRC_TEXTURE4", 12),
        CombineSource::Texture5 => ("CMB_SRC_TEXTURE5", 13),
        CombineSource::Texture6 => ("CMB_SRC_TEXTURE6", 14),
        CombineSource::Texture7 => ("CMB_SRC_TEXTURE7", 15),
    }
}

fn cmb_op_code(o: CombineOperand) -> (&'static str, u32) {
    match o {
        CombineOperand::SrcColor => ("CMB_OP_SRC_COLOR", 0),
        CombineOperand::OneMinusSrcColor => ("CMB_OP_ONE_MINUS_SRC_COLOR", 1),
        CombineOperand::SrcAlpha => ("CMB_OP_SRC_ALPHA", 2),
        CombineOperand::OneMinusSrcAlpha => ("CMB_OP_ONE_MINUS_SRC_ALPHA", 3),
    }
}

/// A combiner as `cmb_apply`'s integer arguments (after its four colours): functions, RGB
/// sources and operands, alpha sources and operands (four of each), shifts, and whether
/// ADD / ADD_SIGNED are COMBINE4_NV's sums of products.
fn cmb_args(k: &CombineKey) -> String {
    let mut v = vec![cmb_func_code(k.rgb).1, cmb_func_code(k.alpha).1];
    v.extend(k.src_rgb.iter().map(|&s| cmb_src_code(s).1));
    v.extend(k.op_rgb.iter().map(|&o| cmb_op_code(o).1));
    v.extend(k.src_alpha.iter().map(|&s| cmb_src_code(s).1));
    v.extend(k.op_alpha.iter().map(|&o| cmb_op_code(o).1));
    v.extend([u32::from(k.rgb_shift), u32::from(k.alpha_shift), u32::from(k.four)]);
    v.iter().map(u32::to_string).collect::<Vec<_>>().join(", ")
}

/// GL_TEXTURE_SWIZZLE_R/G/B/A packed 3 bits per component (0-3 = r, g, b, a of the
/// expanded texel, 4 = zero, 5 = one); 0 = GL's identity (`swz()` in texsample_unit.glsl).
pub(crate) fn swizzle_code(s: Option<[Swizzle; 4]>) -> u32 {
    let Some(s) = s else { return 0 };
    let c = |s: Swizzle| match s {
        Swizzle::Red => 0,
        Swizzle::Green => 1,
        Swizzle::Blue => 2,
        Swizzle::Alpha => 3,
        Swizzle::Zero => 4,
        Swizzle::One => 5,
    };
    // Bit 12 marks a swizzle, so that r, g, b, a (all codes 0 in their slots but not
    // their positions) differs from the identity's 0.
    s.iter().enumerate().fold(1 << 12, |m, (i, &v)| m | c(v) << (3 * i))
}

pub(crate) fn expand_code(b: BaseFormat) -> (&'static str, u32) {
    match b {
        BaseFormat::Rgba => ("EXPAND_RGBA", 0),
        BaseFormat::Rgb => ("EXPAND_RGB", 1),
        BaseFormat::Luminance => ("EXPAND_LUMINANCE", 2),
        BaseFormat::LuminanceAlpha => ("EXPAND_LUMINANCE_ALPHA", 3),
        BaseFormat::Intensity => ("EXPAND_INTENSITY", 4),
        BaseFormat::Alpha => ("EXPAND_ALPHA", 5),
        BaseFormat::Red => ("EXPAND_RED", 6),
        BaseFormat::Rg => ("EXPAND_RG", 7),
    }
}

/// ALWAYS is "no test" (0), like a disabled test.
pub(crate) fn alpha_code(f: Option<CompareFunc>) -> (&'static str, u32) {
    match f {
        None | Some(CompareFunc::Always) => ("ALPHA_OFF", 0),
        Some(CompareFunc::Never) => ("ALPHA_NEVER", 1),
        Some(CompareFunc::Less) => ("ALPHA_LESS", 2),
        Some(CompareFunc::Equal) => ("ALPHA_EQUAL", 3),
        Some(CompareFunc::LessEqual) => ("ALPHA_LEQUAL", 4),
        Some(CompareFunc::Greater) => ("ALPHA_GREATER", 5),
        Some(CompareFunc::NotEqual) => ("ALPHA_NOTEQUAL", 6),
        Some(CompareFunc::GreaterEqual) => ("ALPHA_GEQUAL", 7),
    }
}

pub(crate) fn cm_code(m: Option<ColorMaterialMode>) -> (&'static str, u32) {
    match m {
        None => ("CM_OFF", 0),
        Some(ColorMaterialMode::Ambient) => ("CM_AMBIENT", 1),
        Some(ColorMaterialMode::Diffuse) => ("CM_DIFFUSE", 2),
        Some(ColorMaterialMode::Specular) => ("CM_SPECULAR", 3),
        Some(ColorMaterialMode::Emission) => ("CM_EMISSION", 4),
        Some(ColorMaterialMode::AmbientAndDiffuse) => ("CM_AMBIENT_AND_DIFFUSE", 5),
    }
}

/// Colour-material faces as a bit mask over sides (bit 0 front, bit 1 back).
pub(crate) fn cm_faces(f: Option<Face>) -> u32 {
    match f {
        None => 0,
        Some(Face::Front) => 1,
        Some(Face::Back) => 2,
        Some(Face::FrontAndBack) => 3,
    }
}

fn paraboloid_code(p: Option<Paraboloid>) -> (&'static str, u32) {
    match p {
        None => ("PARABOLOID_OFF", 0),
        Some(Paraboloid::Front) => ("PARABOLOID_FRONT", 1),
        Some(Paraboloid::Back) => ("PARABOLOID_BACK", 2),
    }
}

pub(crate) fn fog_dist_code(m: FogDistanceMode) -> (&'static str, u32) {
    match m {
        FogDistanceMode::EyePlaneAbsolute => ("FOG_DIST_PLANE_ABS", 0),
        FogDistanceMode::EyePlane => ("FOG_DIST_PLANE", 1),
        FogDistanceMode::EyeRadial => ("FOG_DIST_RADIAL", 2),
    }
}

pub(crate) fn fog_code(m: Option<FogMode>) -> (&'static str, u32) {
    match m {
        None => ("FOG_OFF", 0),
        Some(FogMode::Linear) => ("FOG_LINEAR", 1),
        Some(FogMode::Exp) => ("FOG_EXP", 2),
        Some(FogMode::Exp2) => ("FOG_EXP2", 3),
    }
}

fn some<T: Copy>(all: &[T]) -> impl Iterator<Item = Option<T>> + '_ {
    std::iter::once(None).chain(all.iter().map(|&v| Some(v)))
}

/// Every named code the templates compare key fields with, generated from the enums.
pub fn codes() -> Codes {
    let bases = [
        BaseFormat::Rgba,
        BaseFormat::Rgb,
        BaseFormat::Luminance,
        BaseFormat::LuminanceAlpha,
        BaseFormat::Intensity,
        BaseFormat::Alpha,
        BaseFormat::Red,
        BaseFormat::Rg,
    ];
    let mut c: Codes = some(TexTarget::ALL).map(target_code).collect();
    c.extend(some(TexGenMode::ALL).map(gen_code));
    c.extend(EnvColor::ALL.into_iter().map(env_rgb_code));
    c.extend(EnvAlpha::ALL.into_iter().map(env_a_code));
    c.extend(bases.into_iter().map(expand_code));
    c.extend(some(CompareFunc::ALL).filter(|f| *f != Some(CompareFunc::Always)).map(alpha_code));
    c.extend(some(ColorMaterialMode::ALL).map(cm_code));
    c.extend(some(&[Paraboloid::Front, Paraboloid::Back]).map(paraboloid_code));
    c.extend(some(FogMode::ALL).map(fog_code));
    c.extend(FogDistanceMode::ALL.iter().map(|&m| fog_dist_code(m)));
    c.extend(CombineFunc::ALL.iter().map(|&f| cmb_func_code(f)));
    c.extend(CombineSource::ALL.iter().map(|&s| cmb_src_code(s)));
    c.extend(CombineOperand::ALL.iter().map(|&o| cmb_op_code(o)));
    c
}

fn code_defines() -> Vec<(String, String)> {
    codes().into_iter().map(|(k, v)| (k.to_string(), v.to_string())).collect()
}

/// The definitions of the vertex template (`ff.vert`) for a key.
pub fn vertex_defines(k: &VertexKey) -> Vec<(String, String)> {
    let mut d = code_defines();
    let mut def = |k: String, v: u32| d.push((k, v.to_string()));
    for (i, u) in k.units.iter().enumerate() {
        def(format!("U{i}_ENABLED"), u.enabled as u32);
        for (c, g) in u.texgen.iter().enumerate() {
            def(format!("U{i}_GEN{c}"), gen_code(*g).1);
        }
        def(format!("U{i}_TEXMAT"), u.texmat as u32);
        def(format!("U{i}_USES_TEXCOORD"), k.uses_texcoord(i) as u32);
    }
    def("NEEDS_NORMAL".into(), k.needs_normal() as u32);
    def("TWO_SIDE_COLOR".into(), k.two_side_color() as u32);
    def("SEPARATE_SPECULAR_COLOR".into(), k.separate_specular_color() as u32);
    let l = &k.light;
    def("LIGHTING".into(), l.enabled as u32);
    // Whether the lighting code is compiled at all (the general variant always has it).
    def("LIGHTING_CODE".into(), l.enabled as u32);
    def("LIGHT_MASK".into(), l.lights as u32);
    def("TWO_SIDE".into(), l.two_side as u32);
    def("LOCAL_VIEWER".into(), l.local_viewer as u32);
    def("SEPARATE_SPECULAR".into(), l.separate_specular as u32);
    def("COLOR_MATERIAL".into(), cm_code(l.color_material.map(|(_, m)| m)).1);
    def("COLOR_MATERIAL_FACES".into(), cm_faces(l.color_material.map(|(f, _)| f)));
    def("POSITIONAL_MASK".into(), l.positional as u32);
    def("SPOT_MASK".into(), l.spot as u32);
    def("SPECULAR".into(), l.specular as u32);
    def("NORMALIZE".into(), k.normalize as u32);
    def("RESCALE_NORMAL".into(), k.rescale_normal as u32);
    def("FLAT".into(), k.flat as u32);
    def("POINTS".into(), k.points as u32);
    def("POINT_LEGACY".into(), k.point_legacy as u32);
    def("POINT_ATTEN".into(), k.point_atten as u32);
    def("POINT_SMOOTH".into(), k.point_smooth as u32);
    def("LAYERED".into(), k.layered as u32);
    def("PARABOLOID".into(), paraboloid_code(k.paraboloid).1);
    def("FOG".into(), k.fog as u32);
    def("CLIP_MASK".into(), k.clip_planes as u32);
    def("COLOR_SUM".into(), k.color_sum as u32);
    def("FOG_COORD".into(), k.fog_coord as u32);
    def("FOG_DISTANCE".into(), fog_dist_code(k.fog_distance).1);
    d
}

/// The definitions of the fragment template (`ff.frag`) for a key.
pub fn fragment_defines(k: &FragmentKey) -> Vec<(String, String)> {
    let mut d = code_defines();
    let mut def = |k: String, v: u32| d.push((k, v.to_string()));
    for (i, u) in k.units.iter().enumerate() {
        def(format!("U{i}_TARGET"), target_code(u.target).1);
        def(format!("U{i}_ENV_RGB"), env_rgb_code(u.env_color).1);
        def(format!("U{i}_ENV_A"), env_a_code(u.env_alpha).1);
        // Bits 0-2: saturate s, t, r; bits 4-6: mirror them once first.
        let bits = |b: &[bool; 3]| b.iter().enumerate().fold(0, |m, (c, &on)| if on { m | 1 << c } else { m });
        def(format!("U{i}_CLAMP"), bits(&u.gl_clamp) | bits(&u.mirror) << 4);
        def(format!("U{i}_EXPAND"), expand_code(u.expand).1);
        def(format!("U{i}_SWZ"), swizzle_code(u.swizzle));
        def(format!("U{i}_SHADOW"), u32::from(u.shadow));
        def(format!("U{i}_CMB"), u.combine.is_some() as u32);
        def(format!("U{i}_POLYCUBE"), u32::from(u.polycube));
    }
    def("PC_CLASSES".into(), k.units.iter().fold(0, |m, u| m | u32::from(u.polycube)));

    def("TWO_SIDE_COLOR".into(), k.two_side_color as u32);
    def("SEPARATE_SPECULAR_COLOR".into(), k.separate_specular_color as u32);
    def("ALPHA_FUNC".into(), alpha_code(k.alpha_func).1);
    def("FLAT".into(), k.flat as u32);
    def("DP_DIRECT".into(), k.dp_direct as u32);
    def("FOG_MODE".into(), fog_code(k.fog).1);
    // Whether the fog distance varying is read (the general variant always reads it).
    def("FOG_VARYING".into(), k.fog.is_some() as u32);
    def("SPRITE_UNITS".into(), k.sprite_units as u32);
    def("SPRITE_LOWER_LEFT".into(), k.sprite_lower_left as u32);
    def("POLYGON_STIPPLE".into(), k.polygon_stipple as u32);
    def("POINT_SMOOTH".into(), k.point_smooth as u32);
    def("REPLICATE_RED".into(), k.replicate_red as u32);
    for (i, u) in k.units.iter().enumerate() {
        d.push((format!("U{i}_CMB_KEY"), cmb_args(&u.combine.unwrap_or_default())));
    }
    d
}

#[cfg(test)]
mod tests {
    use super::*;

    fn distinct(family: &str, codes: impl Iterator<Item = (&'static str, u32)>) {
        let c: Vec<_> = codes.collect();
        for (i, a) in c.iter().enumerate() {
            for b in &c[i + 1..] {
                assert!(a.0 != b.0 && a.1 != b.1, "{family}: {a:?} and {b:?} collide");
            }
        }
    }

    #[test]
    fn codes_are_distinct_per_family() {
        distinct("target", some(TexTarget::ALL).map(target_code));
        distinct("texgen", some(TexGenMode::ALL).map(gen_code));
        distinct("env rgb", EnvColor::ALL.into_iter().map(env_rgb_code));
        distinct("env alpha", EnvAlpha::ALL.into_iter().map(env_a_code));
        distinct("alpha", some(CompareFunc::ALL).filter(|f| *f != Some(CompareFunc::Always)).map(alpha_code));
        distinct("colour material", some(ColorMaterialMode::ALL).map(cm_code));
        distinct("fog", some(FogMode::ALL).map(fog_code));
        distinct("fog distance", FogDistanceMode::ALL.iter().map(|&m| fog_dist_code(m)));
        distinct("combine function", CombineFunc::ALL.iter().map(|&f| cmb_func_code(f)));
        distinct("combine source", CombineSource::ALL.iter().map(|&s| cmb_src_code(s)));
        distinct("combine operand", CombineOperand::ALL.iter().map(|&o| cmb_op_code(o)));
        let names: Vec<_> = codes().into_iter().map(|(n, _)| n).collect();
        let mut unique = names.clone();
        unique.sort_unstable();
        unique.dedup();
        assert_eq!(unique.len(), names.len(), "a code name is generated twice");
    }
}
