//! The shader key of a draw, derived beside the state it comes from (the shape of Mesa's
//! `make_state_key` in `ffvertex_prog.c`): only the facts that change generated code.
//! Values (matrices, planes, colours, biases) travel in the per-draw uniform block.
//!
//! The key has a vertex half and a fragment half, compiled and cached separately, so a
//! change that only one stage sees (texgen, lighting, a texture matrix) does not recompile
//! the other. Both halves agree on the varyings between them through the fields they share
//! (`flat`, `two_side_color`, `separate_specular_color`, and a unit being on). Every field
//! is a bool, a bit mask over lights or a closed enum: the GLSL codes the templates
//! branch on are generated from these enums by `ffvk-shadergen`.

use crate::cmd::{BoundUnit, DrawState, Paraboloid, Prim};
pub use crate::combine::CombineKey;
use crate::enums::{
    ColorMaterialMode, CompareFunc, EnvMode, Face, FogDistanceMode, FogMode, PolygonMode, TexGenMode, Wrap,
};
use crate::pixels::BaseFormat;
use crate::texture::TexTarget;

/// Number of texture units ffvk exposes (GL_MAX_TEXTURE_UNITS).
pub const MAX_UNITS: usize = crate::state::UNITS;
/// Number of lights (GL_MAX_LIGHTS).
pub const MAX_LIGHTS: usize = crate::state::LIGHTS;

/// The texture-environment function after lowering per base format (GL 2.1 tables
/// 3.20–3.22): colour and alpha are chosen separately.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum EnvColor {
    /// Cp.
    #[default]
    Prev,
    /// Cs.
    Tex,
    /// Cp·Cs.
    Modulate,
    /// Cp(1−As)+Cs·As (DECAL of RGBA).
    Decal,
    /// Cp(1−Cs)+Cc·Cs.
    Blend,
    /// min(1, Cp+Cs).
    Add,
}

impl EnvColor {
    /// Every variant.
    pub const ALL: [Self; 6] = [Self::Prev, Self::Tex, Self::Modulate, Self::Decal, Self::Blend, Self::Add];
}

/// Alpha half of the lowered environment.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum EnvAlpha {
    /// Ap.
    #[default]
    Prev,
    /// As.
    Tex,
    /// Ap·As.
    Modulate,
    /// Ap(1−As)+Ac·As (BLEND of INTENSITY).
    Blend,
    /// min(1, Ap+As) (ADD of INTENSITY).
    Add,
}

impl EnvAlpha {
    /// Every variant.
    pub const ALL: [Self; 5] = [Self::Prev, Self::Tex, Self::Modulate, Self::Blend, Self::Add];
}

/// Vertex-stage part of one texture unit.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct VertexUnitKey {
    /// The unit samples a texture (its coordinates are a varying).
    pub enabled: bool,
    /// Texgen mode per coordinate s, t, r, q where GL_TEXTURE_GEN_x is on.
    pub texgen: [Option<TexGenMode>; 4],
    /// The texture matrix is not the identity.
    pub texmat: bool,
}

/// Lighting part of the vertex key.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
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
    /// GL_COLOR_MATERIAL's (face, mode) when enabled.
    pub color_material: Option<(Face, ColorMaterialMode)>,
    /// Bit i = light i is positional (w ≠ 0): distance attenuation is computed.
    pub positional: u8,
    /// Bit i = light i is a spot light (cutoff ≠ 180°).
    pub spot: u8,
    /// Some light and material specular colour is non-zero (else the specular term is skipped).
    pub specular: bool,
}

/// Vertex attribute location of the secondary colour (after the eight texcoords).
pub const SECONDARY_LOCATION: u32 = 3 + MAX_UNITS as u32;
/// Vertex attribute location of the fog coordinate.
pub const FOG_COORD_LOCATION: u32 = 4 + MAX_UNITS as u32;

/// Everything that selects a generated vertex shader.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct VertexKey {
    /// Texture units (all default when the unit is off).
    pub units: [VertexUnitKey; MAX_UNITS],
    /// Lighting.
    pub light: LightKey,
    /// GL_NORMALIZE (only when a normal is read).
    pub normalize: bool,
    /// GL_RESCALE_NORMAL (when NORMALIZE is off and a normal is read).
    pub rescale_normal: bool,
    /// Flat shading (the colour varyings are `flat`).
    pub flat: bool,
    /// Points are drawn (the VS writes gl_PointSize).
    pub points: bool,
    /// Aliased (non-sprite) points: the VS rounds the size and snaps the centre as GL.
    pub point_legacy: bool,
    /// GL_POINT_DISTANCE_ATTENUATION is not (1, 0, 0).
    pub point_atten: bool,
    /// Antialiased points (GL_POINT_SMOOTH, no sprite): the VS draws a square around the
    /// circle and passes its centre and radius to the fragment stage (`FragmentKey::point_smooth`).
    pub point_smooth: bool,
    /// Layered cube capture: instance i renders face i (gl_Layer).
    pub layered: bool,
    /// Paraboloid capture of one hemisphere.
    pub paraboloid: Option<Paraboloid>,
    /// GL_FOG: the eye-space fog distance is a varying.
    pub fog: bool,
    /// Enabled user clip planes (bit i = GL_CLIP_PLANEi): the VS writes gl_ClipDistance.
    pub clip_planes: u8,
    /// GL_COLOR_SUM with lighting off: the secondary colour attribute is the specular
    /// varying the fragment stage adds.
    pub color_sum: bool,
    /// Fog from the fog coordinate attribute (FOG_COORDINATE_SOURCE = FOG_COORDINATE).
    pub fog_coord: bool,
    /// GL_FOG_DISTANCE_MODE_NV when the fog distance is computed from the eye position
    /// (fog on, source FRAGMENT_DEPTH); the initial mode otherwise.
    pub fog_distance: FogDistanceMode,
}

/// Fragment-stage part of one texture unit.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct FragmentUnitKey {
    /// Target sampled (None = unit off: the previous colour passes through).
    pub target: Option<TexTarget>,
    /// Lowered env function.
    pub env_color: EnvColor,
    /// Lowered env alpha.
    pub env_alpha: EnvAlpha,
    /// Legacy GL_CLAMP (and MIRROR_CLAMP_EXT) on s, t, r: those coordinates saturate in
    /// the shader.
    pub gl_clamp: [bool; 3],
    /// The MIRROR_CLAMP*_EXT modes on s, t, r: the shader mirrors those coordinates once
    /// (|s|, before any saturation); the sampler then clamps to the edge or the border.
    pub mirror: [bool; 3],
    /// Base format the sampled RGBA is expanded from (images copied from the framebuffer
    /// keep all four channels).
    pub expand: BaseFormat,
    /// GL_COMBINE's functions, arguments and scales (then `env_color`/`env_alpha` are
    /// `Prev` and unused).
    pub combine: Option<CombineKey>,
    /// ffvk's polycube target (a 2D texture with a polycube index): bit `c` set for each
    /// cell class the index uses, whose projection enters the shader, and
    /// `polycube::IMPLICIT_LOD_BIT` for the 2004 level of detail; 0 = plain target.
    pub polycube: u8,
    /// GL_TEXTURE_SWIZZLE_R/G/B/A applied to the expanded texel; None = GL's identity.
    pub swizzle: Option<[crate::enums::Swizzle; 4]>,
    /// ARB_shadow's comparison of a depth texture ([`crate::shadow::key`]): 0 off, else
    /// 1 + the compare function (NEVER … ALWAYS), plus 16 for a bilinear (LINEAR, not
    /// mip-mapped) filter, which compares the four texels before weighting them.
    pub shadow: u8,
}

/// Everything that selects a generated fragment shader.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct FragmentKey {
    /// Texture units.
    pub units: [FragmentUnitKey; MAX_UNITS],
    /// Alpha test compare function when the test can fail (ALWAYS is off).
    pub alpha_func: Option<CompareFunc>,
    /// Flat shading (the colour varyings are `flat`).
    pub flat: bool,
    /// Lighting is two-sided: a back colour varying is read.
    pub two_side_color: bool,
    /// A specular colour varying is added to the primary colour (lit with a separate
    /// specular colour, or unlit with GL_COLOR_SUM: the secondary colour).
    pub separate_specular_color: bool,
    /// Direct dual-paraboloid look-up on units 0 (front) and 1 (back).
    pub dp_direct: bool,
    /// GL_FOG_MODE when GL_FOG is on (the fog distance varying is read).
    pub fog: Option<FogMode>,
    /// Point sprites: units whose coordinates GL_COORD_REPLACE replaces by gl_PointCoord.
    pub sprite_units: u8,
    /// GL_POINT_SPRITE_COORD_ORIGIN is GL_LOWER_LEFT.
    pub sprite_lower_left: bool,
    /// GL_POLYGON_STIPPLE on a filled polygon: fragments outside the pattern are discarded.
    pub polygon_stipple: bool,
    /// Antialiased points: fragments outside the point's circle are discarded.
    pub point_smooth: bool,
    /// The output's red is written to green and blue too (`DrawState::replicate_red`).
    pub replicate_red: bool,
}

impl VertexKey {
    /// Whether the vertex shader reads the normal (lighting or normal-based texgen).
    pub fn needs_normal(&self) -> bool {
        let gen_normal = self.units.iter().any(|u| {
            u.enabled
                && u.texgen.iter().flatten().any(|g| match g {
                    TexGenMode::SphereMap | TexGenMode::ReflectionMap | TexGenMode::NormalMap => true,
                    TexGenMode::ObjectLinear | TexGenMode::EyeLinear => false,
                })
        });
        self.light.enabled || gen_normal
    }

    /// Whether unit `i` reads its texcoord attribute (enabled and not every coordinate generated).
    pub fn uses_texcoord(&self, i: usize) -> bool {
        let u = &self.units[i];
        u.enabled && u.texgen.contains(&None)
    }

    /// Whether the vertex shader reads attribute `location` (0 position, 1 normal,
    /// 2 colour, 3.. texcoords, then the secondary colour and the fog coordinate):
    /// pipelines bind exactly these.
    pub fn uses_attribute(&self, location: u32) -> bool {
        match location {
            0 | 2 => true,
            1 => self.needs_normal(),
            SECONDARY_LOCATION => self.color_sum,
            FOG_COORD_LOCATION => self.fog_coord,
            l => self.uses_texcoord(l as usize - 3),
        }
    }

    /// Two-sided colour varyings are written.
    pub fn two_side_color(&self) -> bool {
        self.light.enabled && self.light.two_side
    }

    /// A separate specular varying is written (lit, or the unlit colour sum's).
    pub fn separate_specular_color(&self) -> bool {
        self.light.enabled && self.light.separate_specular || self.color_sum
    }
}

/// The texture environment lowered per base format (GL 2.1 tables 3.20–3.22, with Mesa's
/// choices for the undefined DECAL cases: pass the previous colour through).
pub fn lower_env(mode: EnvMode, base: BaseFormat) -> (EnvColor, EnvAlpha) {
    use BaseFormat::*;
    use EnvAlpha as A;
    use EnvColor as C;
    match (mode, base) {
        (EnvMode::Replace, Alpha) => (C::Prev, A::Tex),
        (EnvMode::Replace, Luminance | Rgb | Red | Rg) => (C::Tex, A::Prev),
        (EnvMode::Replace, LuminanceAlpha | Intensity | Rgba) => (C::Tex, A::Tex),
        (EnvMode::Modulate, Alpha) => (C::Prev, A::Modulate),
        (EnvMode::Modulate, Luminance | Rgb | Red | Rg) => (C::Modulate, A::Prev),
        (EnvMode::Modulate, LuminanceAlpha | Intensity | Rgba) => (C::Modulate, A::Modulate),
        (EnvMode::Decal, Rgb | Red | Rg) => (C::Tex, A::Prev),
        (EnvMode::Decal, Rgba) => (C::Decal, A::Prev),
        (EnvMode::Decal, Alpha | Luminance | LuminanceAlpha | Intensity) => (C::Prev, A::Prev),
        (EnvMode::Blend, Alpha) => (C::Prev, A::Modulate),
        (EnvMode::Blend, Luminance | Rgb | Red | Rg) => (C::Blend, A::Prev),
        (EnvMode::Blend, Intensity) => (C::Blend, A::Blend),
        (EnvMode::Blend, LuminanceAlpha | Rgba) => (C::Blend, A::Modulate),
        (EnvMode::Add, Alpha) => (C::Prev, A::Modulate),
        (EnvMode::Add, Luminance | Rgb | Red | Rg) => (C::Add, A::Prev),
        (EnvMode::Add, Intensity) => (C::Add, A::Add),
        (EnvMode::Add, LuminanceAlpha | Rgba) => (C::Add, A::Modulate),
        // The combiner reads the expanded texel whatever its base format.
        (EnvMode::Combine | EnvMode::Combine4Nv, _) => (C::Prev, A::Prev),
    }
}

fn vertex_unit(u: &BoundUnit) -> VertexUnitKey {
    VertexUnitKey { enabled: true, texgen: u.texgen, texmat: u.texmat }
}

fn fragment_unit(u: &BoundUnit) -> FragmentUnitKey {
    let (env_color, env_alpha) = lower_env(u.env_mode, u.levels.format);
    // GL_CLAMP on a cube map is handled by the sampler's per-face clamping.
    let st =
        (u.params.wrap.map(|w| matches!(w, Wrap::Clamp | Wrap::MirrorClamp)), u.params.wrap.map(Wrap::mirrors_once));
    let (gl_clamp, mirror) = match u.target {
        TexTarget::Tex2D | TexTarget::Tex3D => st,
        // A 1D texture reads s only.
        TexTarget::Tex1D => ([st.0[0], false, false], [st.1[0], false, false]),
        // A rectangle reads s and t (its wraps are CLAMP, CLAMP_TO_EDGE, CLAMP_TO_BORDER).
        TexTarget::Rect => ([st.0[0], st.0[1], false], [false; 3]),
        TexTarget::CubeMap => ([false; 3], [false; 3]),
    };
    // A polycube computes its own atlas coordinates: GL_CLAMP's saturation does not apply.
    let polycube = u.polycube.map_or(0, |p| p.classes.max(1));
    let gl_clamp = if polycube != 0 { [false; 3] } else { gl_clamp };
    FragmentUnitKey {
        target: Some(u.target),
        env_color,
        env_alpha,
        gl_clamp,
        mirror,
        expand: u.levels.format,
        combine: u.combine,
        polycube,
        swizzle: crate::texswizzle::key(u.params.swizzle),
        shadow: crate::shadow::key(u),
    }
}

/// The vertex half of a draw's key.
pub fn vertex_key(s: &DrawState, prim: Prim) -> VertexKey {
    let mut k = VertexKey::default();
    for (i, u) in s.units.iter().enumerate() {
        if let Some(u) = u {
            k.units[i] = vertex_unit(u);
        }
    }
    let l = &s.lighting;
    let u = &s.uniforms;
    let bits = |f: &dyn Fn(usize) -> bool| {
        (0..MAX_LIGHTS).fold(0u8, |m, i| if l.mask & (1 << i) != 0 && f(i) { m | 1 << i } else { m })
    };
    let nonzero = |c: [f32; 4]| c[..3].iter().any(|&v| v != 0.0);
    let light_spec = (0..MAX_LIGHTS).any(|i| l.mask & (1 << i) != 0 && nonzero(u.light_specular[i]));
    let cm_spec = matches!(l.color_material, Some((_, ColorMaterialMode::Specular)));
    let mat_spec = nonzero(u.mat_specular[0]) || nonzero(u.mat_specular[1]) || cm_spec;
    if l.enabled {
        k.light = LightKey {
            positional: bits(&|i| u.light_position[i][3] != 0.0),
            spot: bits(&|i| u.light_spot[i][3] > -1.5),
            specular: light_spec && mat_spec,
            enabled: true,
            lights: l.mask,
            two_side: l.two_side,
            local_viewer: l.local_viewer,
            separate_specular: l.separate_specular,
            color_material: l.color_material,
        };
    }
    let needs_normal = k.needs_normal();
    k.normalize = s.normalize && needs_normal;
    k.rescale_normal = s.rescale_normal && !s.normalize && needs_normal;
    k.flat = s.flat;
    // As before the split: the front polygon mode decides even for lines (harmless: the
    // VS then only also writes gl_PointSize).
    k.points = is_points(s, prim);
    k.point_smooth = k.points && s.point_smooth;
    k.point_legacy = k.points && s.point_sprite.is_none() && !s.point_smooth;
    k.point_atten = k.points && s.point_atten;
    k.layered = s.layered;
    k.paraboloid = s.paraboloid;
    k.fog = s.fog.is_some();
    k.clip_planes = s.clip_planes;
    k.color_sum = s.color_sum;
    k.fog_coord = s.fog_coord;
    if k.fog && !k.fog_coord {
        k.fog_distance = s.fog_distance;
    }
    k
}

/// Whether a draw rasterises points (point primitives or polygon mode POINT).
fn is_points(s: &DrawState, prim: Prim) -> bool {
    prim == Prim::Points || (prim == Prim::Triangles && s.raster.polygon_mode[0] == PolygonMode::Point)
}

/// The fragment half of a draw's key for a non-point primitive.
pub fn fragment_key(s: &DrawState) -> FragmentKey {
    fragment_key_for(s, Prim::Triangles)
}

/// The fragment half of a draw's key for primitive class `prim` (point sprites replace
/// coordinates only on points).
pub fn fragment_key_for(s: &DrawState, prim: Prim) -> FragmentKey {
    let mut k = FragmentKey::default();
    for (i, u) in s.units.iter().enumerate() {
        if let Some(u) = u {
            k.units[i] = fragment_unit(u);
        }
    }
    k.alpha_func = s.alpha_func.filter(|&f| f != CompareFunc::Always);
    k.flat = s.flat;
    k.two_side_color = s.lighting.enabled && s.lighting.two_side;
    k.separate_specular_color = s.lighting.enabled && s.lighting.separate_specular || s.color_sum;
    // The direct look-up needs both maps bound as 2D textures.
    let tex2d = |i: usize| k.units[i].target == Some(TexTarget::Tex2D);
    k.dp_direct = s.dp_direct && tex2d(0) && tex2d(1);
    k.fog = s.fog;
    k.point_smooth = s.point_smooth && is_points(s, prim);
    k.replicate_red = s.replicate_red;
    k.polygon_stipple = s.polygon_stipple && prim == Prim::Triangles && s.raster.polygon_mode[0] == PolygonMode::Fill;
    if let Some((mask, lower)) = s.point_sprite.filter(|_| is_points(s, prim)) {
        // Only units that are on read coordinates.
        let on = (0..MAX_UNITS).fold(0u8, |m, i| if k.units[i].target.is_some() { m | 1 << i } else { m });
        k.sprite_units = mask & on;
        k.sprite_lower_left = lower && k.sprite_units != 0;
    }
    k
}
