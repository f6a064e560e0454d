//! The shader key: only the facts that change generated code. Values (matrices, planes,
//! colours, biases) travel in the per-draw uniform block instead.
//!
//! Every field maps to one `#define` (see [`ShaderKey::defines`]); the GLSL templates in
//! `glsl/` branch on those defines at preprocessing time.

/// Number of texture units ffvk exposes (GL_MAX_TEXTURE_UNITS).
pub const MAX_UNITS: usize = 4;
/// Number of lights (GL_MAX_LIGHTS).
pub const MAX_LIGHTS: usize = 8;

/// Texture target of a unit after precedence and completeness ("really enabled").
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Target {
    /// The unit is disabled: the previous colour passes through.
    #[default]
    None = 0,
    /// GL_TEXTURE_2D.
    Tex2D = 1,
    /// GL_TEXTURE_CUBE_MAP.
    Cube = 2,
}

/// Texture-coordinate generation for one coordinate.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum TexGen {
    /// Coordinate passes through from the current texcoord.
    #[default]
    Off = 0,
    /// GL_OBJECT_LINEAR.
    ObjectLinear = 1,
    /// GL_EYE_LINEAR.
    EyeLinear = 2,
    /// GL_SPHERE_MAP.
    SphereMap = 3,
    /// GL_REFLECTION_MAP.
    ReflectionMap = 4,
    /// GL_NORMAL_MAP.
    NormalMap = 5,
}

/// The texture-environment function after lowering per base format (GL 2.1 tables
/// 3.20–3.22): colour and alpha are chosen separately.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum EnvColor {
    /// Cp.
    #[default]
    Prev = 0,
    /// Cs.
    Tex = 1,
    /// Cp·Cs.
    Modulate = 2,
    /// Cp(1−As)+Cs·As (DECAL of RGBA).
    Decal = 3,
    /// Cp(1−Cs)+Cc·Cs.
    Blend = 4,
    /// min(1, Cp+Cs).
    Add = 5,
}

/// Alpha half of the lowered environment.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum EnvAlpha {
    /// Ap.
    #[default]
    Prev = 0,
    /// As.
    Tex = 1,
    /// Ap·As.
    Modulate = 2,
    /// Ap(1−As)+Ac·As (BLEND of INTENSITY).
    Blend = 3,
    /// min(1, Ap+As) (ADD of INTENSITY).
    Add = 4,
}

/// Per-unit part of the key.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct UnitKey {
    /// Target sampled (None = unit off).
    pub target: Target,
    /// Texgen per coordinate s, t, r, q.
    pub texgen: [TexGen; 4],
    /// The texture matrix is not the identity.
    pub texmat: bool,
    /// Lowered env function.
    pub env_color: EnvColor,
    /// Lowered env alpha.
    pub env_alpha: EnvAlpha,
    /// Legacy GL_CLAMP on s, t, r (bit 0, 1, 2): coordinates saturate in the shader.
    pub gl_clamp: u8,
    /// Base-format expansion of the sampled RGBA (images copied from the framebuffer keep
    /// all four channels): 0 RGBA, 1 RGB, 2 LUMINANCE, 3 LUMINANCE_ALPHA, 4 INTENSITY, 5 ALPHA.
    pub expand: u8,
}

/// Lighting part of the key.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct LightKey {
    /// GL_LIGHTING.
    pub enabled: bool,
    /// Bit i = GL_LIGHTi enabled.
    pub lights: u8,
    /// GL_LIGHT_MODEL_TWO_SIDE.
    pub two_side: bool,
    /// GL_LIGHT_MODEL_LOCAL_VIEWER.
    pub local_viewer: bool,
    /// GL_SEPARATE_SPECULAR_COLOR.
    pub separate_specular: bool,
    /// GL_COLOR_MATERIAL: 0 off, else 1 AMBIENT, 2 DIFFUSE, 3 SPECULAR, 4 EMISSION, 5 AMBIENT_AND_DIFFUSE.
    pub color_material: u8,
    /// Which faces colour material applies to: 1 front, 2 back, 3 both.
    pub color_material_faces: u8,
    /// Bit i = light i is positional (w ≠ 0): distance attenuation is computed.
    pub positional: u8,
    /// Bit i = light i is a spot light (cutoff ≠ 180°).
    pub spot: u8,
    /// Some light and material specular colour is non-zero (else the specular term is skipped).
    pub specular: bool,
}

/// Everything that selects a generated program.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ShaderKey {
    /// Texture units (truncated after the last enabled one by the caller: zeroed).
    pub units: [UnitKey; MAX_UNITS],
    /// Lighting.
    pub light: LightKey,
    /// GL_NORMALIZE.
    pub normalize: bool,
    /// GL_RESCALE_NORMAL (when NORMALIZE is off).
    pub rescale_normal: bool,
    /// Alpha test compare function: 0 off (ALWAYS), 1 NEVER, 2 LESS, 3 EQUAL, 4 LEQUAL,
    /// 5 GREATER, 6 NOTEQUAL, 7 GEQUAL.
    pub alpha_func: u8,
    /// Flat shading (the colour varying is `flat`).
    pub flat: bool,
    /// Points are drawn (the VS writes gl_PointSize).
    pub points: bool,
    /// Layered cube capture: instance i renders face i (gl_Layer).
    pub layered: bool,
    /// Paraboloid capture: 0 off, 1 front map, 2 back map.
    pub paraboloid: u8,
    /// Direct dual-paraboloid look-up on units 0 (front) and 1 (back).
    pub dp_direct: bool,
}

impl ShaderKey {
    /// Whether the vertex shader reads the normal (lighting or normal-based texgen).
    pub fn needs_normal(&self) -> bool {
        let gen_normal = self.units.iter().any(|u| {
            u.target != Target::None
                && u.texgen.iter().any(|g| matches!(g, TexGen::SphereMap | TexGen::ReflectionMap | TexGen::NormalMap))
        });
        self.light.enabled || gen_normal
    }

    /// Whether unit `i` reads its texcoord attribute (enabled and not every coordinate generated).
    pub fn uses_texcoord(&self, i: usize) -> bool {
        let u = &self.units[i];
        u.target != Target::None && u.texgen.contains(&TexGen::Off)
    }

    /// Whether the vertex shader reads attribute `location` (0 position, 1 normal,
    /// 2 colour, 3.. texcoords): pipelines bind exactly these.
    pub fn uses_attribute(&self, location: u32) -> bool {
        match location {
            0 | 2 => true,
            1 => self.needs_normal(),
            l => self.uses_texcoord(l as usize - 3),
        }
    }

    /// The preprocessor definitions for this key.
    pub fn defines(&self) -> Vec<(String, String)> {
        let mut d = Vec::new();
        let mut def = |k: String, v: u32| d.push((k, v.to_string()));
        for (i, u) in self.units.iter().enumerate() {
            def(format!("U{i}_TARGET"), u.target as u32);
            for (c, g) in u.texgen.iter().enumerate() {
                def(format!("U{i}_GEN{c}"), *g as u32);
            }
            def(format!("U{i}_TEXMAT"), u.texmat as u32);
            def(format!("U{i}_ENV_RGB"), u.env_color as u32);
            def(format!("U{i}_ENV_A"), u.env_alpha as u32);
            def(format!("U{i}_CLAMP"), u.gl_clamp as u32);
            def(format!("U{i}_EXPAND"), u.expand as u32);
        }
        for i in 0..MAX_UNITS {
            def(format!("U{i}_USES_TEXCOORD"), self.uses_texcoord(i) as u32);
        }
        def("NEEDS_NORMAL".into(), self.needs_normal() as u32);
        def("TWO_SIDE_COLOR".into(), (self.light.enabled && self.light.two_side) as u32);
        def("SEPARATE_SPECULAR_COLOR".into(), (self.light.enabled && self.light.separate_specular) as u32);
        let l = &self.light;
        def("LIGHTING".into(), l.enabled as u32);
        def("LIGHT_MASK".into(), l.lights as u32);
        def("TWO_SIDE".into(), l.two_side as u32);
        def("LOCAL_VIEWER".into(), l.local_viewer as u32);
        def("SEPARATE_SPECULAR".into(), l.separate_specular as u32);
        def("COLOR_MATERIAL".into(), l.color_material as u32);
        def("COLOR_MATERIAL_FACES".into(), l.color_material_faces as u32);
        def("POSITIONAL_MASK".into(), l.positional as u32);
        def("SPOT_MASK".into(), l.spot as u32);
        def("SPECULAR".into(), l.specular as u32);
        def("NORMALIZE".into(), self.normalize as u32);
        def("RESCALE_NORMAL".into(), self.rescale_normal as u32);
        def("ALPHA_FUNC".into(), self.alpha_func as u32);
        def("FLAT".into(), self.flat as u32);
        def("POINTS".into(), self.points as u32);
        def("LAYERED".into(), self.layered as u32);
        def("PARABOLOID".into(), self.paraboloid as u32);
        def("DP_DIRECT".into(), self.dp_direct as u32);
        d
    }
}
