//! The typed face of ffvk's GL: Rust enums for GL's targets, modes and filters, and
//! [`TypedGl`], an extension of [`Gl`] whose methods take them.
//!
//! [`Gl`] keeps GL's raw `GLenum` arguments so legacy code ports line by line, and it
//! validates every call at run time (a wrong token records `INVALID_ENUM`, like
//! glGetError reports it). New code can use this module instead: each argument type here
//! admits only tokens the call accepts, so the enum class of GL errors cannot be written.
//! Combinations GL rejects are ruled out by the types too: sphere-map texgen exists only
//! for S and T ([`StCoord`]), reflection/normal maps only for S, T and R ([`StrCoord`]),
//! wrap modes only for S, T and R, lights and texture units only in range.
//!
//! The typed calls are thin: each forwards to the facade method with the matching GL
//! name, so state, display-list recording and the error model are exactly the facade's.
//! What types cannot express is still checked at run time by the facade: call order
//! (`INVALID_OPERATION` between `begin_mode` and `end`), image sizes and data length in
//! [`TypedGl::tex_image`], and a texture name already bound to the other target.
//!
//! ```
//! use ffvk_gl::consts as gl;
//! use ffvk_gl::typed::{Capability, Coord, MinFilter, PrimitiveMode, StCoord, TexGen, TextureTarget, TypedGl};
//! use ffvk_gl::Gl;
//!
//! // Legacy code, as ported onto the GL-named facade.
//! fn legacy(g: &mut dyn Gl) {
//!     g.enable(gl::TEXTURE_2D);
//!     g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR_MIPMAP_LINEAR as i32);
//!     g.tex_gen_i(gl::S, gl::TEXTURE_GEN_MODE, gl::SPHERE_MAP as i32);
//!     g.enable(gl::TEXTURE_GEN_S);
//!     g.begin(gl::TRIANGLES);
//! }
//!
//! // The same calls, typed: a misspelt token or `SPHERE_MAP` on R no longer compiles.
//! fn typed(g: &mut dyn Gl) {
//!     g.enable_cap(Capability::Texture2D);
//!     g.set_min_filter(TextureTarget::Tex2D, MinFilter::LinearMipmapLinear);
//!     g.set_tex_gen(TexGen::sphere_map(StCoord::S));
//!     g.enable_cap(Capability::TextureGen(Coord::S));
//!     g.begin_mode(PrimitiveMode::Triangles);
//! }
//! # let _ = (legacy as fn(&mut dyn Gl), typed as fn(&mut dyn Gl));
//! ```

use crate::consts as gl;
use crate::state::{LIGHTS, UNITS};
use crate::{GLenum, Gl};

/// A GL value that names no variant of the type it was converted to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, thiserror::Error)]
#[error("GL enum 0x{0:04X} is not a valid value of this type")]
pub struct UnknownEnum(pub GLenum);

/// Defines a field-less `#[repr(u32)]` enum whose discriminants are the GL values, with
/// `ALL`, `gl()`, `TryFrom<GLenum>` and `From<Self> for GLenum`.
macro_rules! gl_enum {
    (
        $(#[$meta:meta])*
        $name:ident {
            $($(#[$vmeta:meta])* $variant:ident = $value:path),+ $(,)?
        }
    ) => {
        $(#[$meta])*
        #[repr(u32)]
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum $name {
            $($(#[$vmeta])* $variant = $value),+
        }

        impl $name {
            /// Every variant, in declaration order.
            pub const ALL: &'static [Self] = &[$(Self::$variant),+];

            /// The GL enum value.
            pub const fn gl(self) -> GLenum {
                self as GLenum
            }
        }

        impl TryFrom<GLenum> for $name {
            type Error = UnknownEnum;

            fn try_from(value: GLenum) -> Result<Self, UnknownEnum> {
                match value {
                    $($value => Ok(Self::$variant),)+
                    _ => Err(UnknownEnum(value)),
                }
            }
        }

        impl From<$name> for GLenum {
            fn from(value: $name) -> GLenum {
                value.gl()
            }
        }
    };
}

/// Every GL enum fits in an `i32` (they are all below 2³¹), and the integer forms of
/// glTexParameter/glTexEnv/glTexGen take their enum argument as `GLint`.
const fn int(e: GLenum) -> i32 {
    e as i32
}

gl_enum! {
    /// glBegin's primitive modes.
    PrimitiveMode {
        /// GL_POINTS.
        Points = gl::POINTS,
        /// GL_LINES.
        Lines = gl::LINES,
        /// GL_LINE_LOOP.
        LineLoop = gl::LINE_LOOP,
        /// GL_LINE_STRIP.
        LineStrip = gl::LINE_STRIP,
        /// GL_TRIANGLES.
        Triangles = gl::TRIANGLES,
        /// GL_TRIANGLE_STRIP.
        TriangleStrip = gl::TRIANGLE_STRIP,
        /// GL_TRIANGLE_FAN.
        TriangleFan = gl::TRIANGLE_FAN,
        /// GL_QUADS.
        Quads = gl::QUADS,
        /// GL_QUAD_STRIP.
        QuadStrip = gl::QUAD_STRIP,
        /// GL_POLYGON.
        Polygon = gl::POLYGON,
    }
}

gl_enum! {
    /// glMatrixMode's stacks.
    MatrixMode {
        /// GL_MODELVIEW.
        Modelview = gl::MODELVIEW,
        /// GL_PROJECTION.
        Projection = gl::PROJECTION,
        /// GL_TEXTURE (the active unit's texture matrix).
        Texture = gl::TEXTURE,
    }
}

gl_enum! {
    /// A texture coordinate, for texgen planes and the TEXTURE_GEN_* capabilities.
    Coord {
        /// GL_S.
        S = gl::S,
        /// GL_T.
        T = gl::T,
        /// GL_R.
        R = gl::R,
        /// GL_Q.
        Q = gl::Q,
    }
}

gl_enum! {
    /// The coordinates sphere-map texgen applies to (GL rejects it for R and Q).
    StCoord {
        /// GL_S.
        S = gl::S,
        /// GL_T.
        T = gl::T,
    }
}

gl_enum! {
    /// The coordinates with a wrap mode, and that reflection/normal-map texgen applies to.
    StrCoord {
        /// GL_S.
        S = gl::S,
        /// GL_T.
        T = gl::T,
        /// GL_R.
        R = gl::R,
    }
}

impl From<StCoord> for StrCoord {
    fn from(c: StCoord) -> Self {
        match c {
            StCoord::S => Self::S,
            StCoord::T => Self::T,
        }
    }
}

impl From<StCoord> for Coord {
    fn from(c: StCoord) -> Self {
        StrCoord::from(c).into()
    }
}

impl From<StrCoord> for Coord {
    fn from(c: StrCoord) -> Self {
        match c {
            StrCoord::S => Self::S,
            StrCoord::T => Self::T,
            StrCoord::R => Self::R,
        }
    }
}

impl TryFrom<Coord> for StrCoord {
    type Error = UnknownEnum;

    fn try_from(c: Coord) -> Result<Self, UnknownEnum> {
        Self::try_from(c.gl())
    }
}

impl TryFrom<Coord> for StCoord {
    type Error = UnknownEnum;

    fn try_from(c: Coord) -> Result<Self, UnknownEnum> {
        Self::try_from(c.gl())
    }
}

impl StrCoord {
    /// The TEXTURE_WRAP_* parameter of this coordinate.
    const fn wrap_pname(self) -> GLenum {
        match self {
            Self::S => gl::TEXTURE_WRAP_S,
            Self::T => gl::TEXTURE_WRAP_T,
            Self::R => gl::TEXTURE_WRAP_R,
        }
    }
}

/// Declares a checked index newtype over `BASE + index` for `index < COUNT` (lights, units).
macro_rules! indexed_enum {
    ($(#[$doc:meta])* $name:ident, $count:expr, $base:expr, $base_name:literal) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub struct $name(u8);

        impl $name {
            #[doc = concat!("Every value, ", $base_name, " first.")]
            pub const ALL: [Self; $count] = {
                let mut all = [Self(0); $count];
                let mut i = 0;
                while i < $count {
                    all[i] = Self(i as u8);
                    i += 1;
                }
                all
            };

            /// The value for `index`; None unless `index` is in range.
            pub const fn new(index: u8) -> Option<Self> {
                if (index as usize) < $count {
                    Some(Self(index))
                } else {
                    None
                }
            }

            /// The index.
            pub const fn index(self) -> u8 {
                self.0
            }

            #[doc = concat!("The GL enum value (", $base_name, " + index).")]
            pub const fn gl(self) -> GLenum {
                $base + self.0 as GLenum
            }
        }

        impl TryFrom<GLenum> for $name {
            type Error = UnknownEnum;

            fn try_from(value: GLenum) -> Result<Self, UnknownEnum> {
                value.checked_sub($base).and_then(|i| u8::try_from(i).ok()).and_then(Self::new).ok_or(UnknownEnum(value))
            }
        }

        impl From<$name> for GLenum {
            fn from(value: $name) -> GLenum {
                value.gl()
            }
        }
    };
}

indexed_enum!(
    /// One of the eight fixed-function lights, `GL_LIGHT0 + index` (constructed checked, so
    /// an out-of-range light cannot exist).
    LightId,
    LIGHTS,
    gl::LIGHT0,
    "GL_LIGHT0"
);

indexed_enum!(
    /// One of ffvk's four texture units, `GL_TEXTURE0 + index` (constructed checked).
    TextureUnit,
    UNITS,
    gl::TEXTURE0,
    "GL_TEXTURE0"
);

/// A glEnable/glDisable capability ffvk implements or accepts as a no-op.
///
/// Not `#[repr(u32)]`: [`Capability::Light`] and [`Capability::TextureGen`] stand for a
/// family of GL values each, so the value comes from [`Capability::gl`]. Client arrays
/// (GL_VERTEX_ARRAY, ...) are client state, not capabilities, and are left out.
///
/// The last five (Dither … Multisample) are accepted for ported code but not tracked:
/// ffvk's glIsEnabled reports a constant for them, or INVALID_ENUM for PolygonSmooth and
/// Multisample.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Capability {
    /// GL_DEPTH_TEST.
    DepthTest,
    /// GL_BLEND.
    Blend,
    /// GL_CULL_FACE.
    CullFace,
    /// GL_ALPHA_TEST.
    AlphaTest,
    /// GL_SCISSOR_TEST.
    ScissorTest,
    /// GL_LIGHTING.
    Lighting,
    /// GL_LIGHTi.
    Light(LightId),
    /// GL_COLOR_MATERIAL.
    ColorMaterial,
    /// GL_NORMALIZE.
    Normalize,
    /// GL_RESCALE_NORMAL.
    RescaleNormal,
    /// GL_TEXTURE_2D (on the active unit).
    Texture2D,
    /// GL_TEXTURE_CUBE_MAP (on the active unit).
    TextureCubeMap,
    /// GL_TEXTURE_GEN_S/T/R/Q (on the active unit).
    TextureGen(Coord),
    /// GL_TEXTURE_CUBE_MAP_SEAMLESS.
    TextureCubeMapSeamless,
    /// GL_DITHER (accepted; ffvk does not dither).
    Dither,
    /// GL_POINT_SMOOTH (accepted; no effect on ffvk's output).
    PointSmooth,
    /// GL_LINE_SMOOTH (accepted; no effect on ffvk's output).
    LineSmooth,
    /// GL_POLYGON_SMOOTH (accepted; no effect on ffvk's output).
    PolygonSmooth,
    /// GL_MULTISAMPLE (accepted; ffvk renders single-sampled).
    Multisample,
}

impl Capability {
    /// Every capability, with each light and each texgen coordinate.
    pub const ALL: [Self; 29] = {
        use Capability::*;
        let l = LightId::ALL;
        [
            DepthTest,
            Blend,
            CullFace,
            AlphaTest,
            ScissorTest,
            Lighting,
            Light(l[0]),
            Light(l[1]),
            Light(l[2]),
            Light(l[3]),
            Light(l[4]),
            Light(l[5]),
            Light(l[6]),
            Light(l[7]),
            ColorMaterial,
            Normalize,
            RescaleNormal,
            Texture2D,
            TextureCubeMap,
            TextureGen(Coord::S),
            TextureGen(Coord::T),
            TextureGen(Coord::R),
            TextureGen(Coord::Q),
            TextureCubeMapSeamless,
            Dither,
            PointSmooth,
            LineSmooth,
            PolygonSmooth,
            Multisample,
        ]
    };

    /// GL_LIGHT`index`; None unless `index < 8`.
    pub const fn light(index: u8) -> Option<Self> {
        match LightId::new(index) {
            Some(l) => Some(Self::Light(l)),
            None => None,
        }
    }

    /// The GL enum value.
    pub const fn gl(self) -> GLenum {
        match self {
            Self::DepthTest => gl::DEPTH_TEST,
            Self::Blend => gl::BLEND,
            Self::CullFace => gl::CULL_FACE,
            Self::AlphaTest => gl::ALPHA_TEST,
            Self::ScissorTest => gl::SCISSOR_TEST,
            Self::Lighting => gl::LIGHTING,
            Self::Light(l) => l.gl(),
            Self::ColorMaterial => gl::COLOR_MATERIAL,
            Self::Normalize => gl::NORMALIZE,
            Self::RescaleNormal => gl::RESCALE_NORMAL,
            Self::Texture2D => gl::TEXTURE_2D,
            Self::TextureCubeMap => gl::TEXTURE_CUBE_MAP,
            Self::TextureGen(c) => match c {
                Coord::S => gl::TEXTURE_GEN_S,
                Coord::T => gl::TEXTURE_GEN_T,
                Coord::R => gl::TEXTURE_GEN_R,
                Coord::Q => gl::TEXTURE_GEN_Q,
            },
            Self::TextureCubeMapSeamless => gl::TEXTURE_CUBE_MAP_SEAMLESS,
            Self::Dither => gl::DITHER,
            Self::PointSmooth => gl::POINT_SMOOTH,
            Self::LineSmooth => gl::LINE_SMOOTH,
            Self::PolygonSmooth => gl::POLYGON_SMOOTH,
            Self::Multisample => gl::MULTISAMPLE,
        }
    }
}

impl TryFrom<GLenum> for Capability {
    type Error = UnknownEnum;

    fn try_from(value: GLenum) -> Result<Self, UnknownEnum> {
        if let Ok(l) = LightId::try_from(value) {
            return Ok(Self::Light(l));
        }
        Ok(match value {
            gl::DEPTH_TEST => Self::DepthTest,
            gl::BLEND => Self::Blend,
            gl::CULL_FACE => Self::CullFace,
            gl::ALPHA_TEST => Self::AlphaTest,
            gl::SCISSOR_TEST => Self::ScissorTest,
            gl::LIGHTING => Self::Lighting,
            gl::COLOR_MATERIAL => Self::ColorMaterial,
            gl::NORMALIZE => Self::Normalize,
            gl::RESCALE_NORMAL => Self::RescaleNormal,
            gl::TEXTURE_2D => Self::Texture2D,
            gl::TEXTURE_CUBE_MAP => Self::TextureCubeMap,
            gl::TEXTURE_GEN_S => Self::TextureGen(Coord::S),
            gl::TEXTURE_GEN_T => Self::TextureGen(Coord::T),
            gl::TEXTURE_GEN_R => Self::TextureGen(Coord::R),
            gl::TEXTURE_GEN_Q => Self::TextureGen(Coord::Q),
            gl::TEXTURE_CUBE_MAP_SEAMLESS => Self::TextureCubeMapSeamless,
            gl::DITHER => Self::Dither,
            gl::POINT_SMOOTH => Self::PointSmooth,
            gl::LINE_SMOOTH => Self::LineSmooth,
            gl::POLYGON_SMOOTH => Self::PolygonSmooth,
            gl::MULTISAMPLE => Self::Multisample,
            _ => return Err(UnknownEnum(value)),
        })
    }
}

impl From<Capability> for GLenum {
    fn from(value: Capability) -> GLenum {
        value.gl()
    }
}

gl_enum! {
    /// Texture object kinds: glBindTexture's and glTexParameter's targets.
    TextureTarget {
        /// GL_TEXTURE_2D.
        Tex2D = gl::TEXTURE_2D,
        /// GL_TEXTURE_CUBE_MAP.
        CubeMap = gl::TEXTURE_CUBE_MAP,
    }
}

gl_enum! {
    /// The six faces of a cube map, in GL's order.
    CubeFace {
        /// GL_TEXTURE_CUBE_MAP_POSITIVE_X.
        PositiveX = gl::TEXTURE_CUBE_MAP_POSITIVE_X,
        /// GL_TEXTURE_CUBE_MAP_NEGATIVE_X.
        NegativeX = gl::TEXTURE_CUBE_MAP_NEGATIVE_X,
        /// GL_TEXTURE_CUBE_MAP_POSITIVE_Y.
        PositiveY = gl::TEXTURE_CUBE_MAP_POSITIVE_Y,
        /// GL_TEXTURE_CUBE_MAP_NEGATIVE_Y.
        NegativeY = gl::TEXTURE_CUBE_MAP_NEGATIVE_Y,
        /// GL_TEXTURE_CUBE_MAP_POSITIVE_Z.
        PositiveZ = gl::TEXTURE_CUBE_MAP_POSITIVE_Z,
        /// GL_TEXTURE_CUBE_MAP_NEGATIVE_Z.
        NegativeZ = gl::TEXTURE_CUBE_MAP_NEGATIVE_Z,
    }
}

impl CubeFace {
    /// The face's layer index (0 = +X … 5 = −Z), as GL orders them.
    pub const fn index(self) -> usize {
        (self.gl() - gl::TEXTURE_CUBE_MAP_POSITIVE_X) as usize
    }
}

/// An image of a texture object: glTexImage2D's targets (a 2D texture, or one cube face).
///
/// Not `#[repr(u32)]`: [`ImageTarget::CubeFace`] carries the face, whose value
/// [`ImageTarget::gl`] returns.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ImageTarget {
    /// GL_TEXTURE_2D.
    Tex2D,
    /// GL_TEXTURE_CUBE_MAP_POSITIVE_X … NEGATIVE_Z.
    CubeFace(CubeFace),
}

impl ImageTarget {
    /// Every image target: 2D, then the cube faces in GL's order.
    pub const ALL: [Self; 7] = [
        Self::Tex2D,
        Self::CubeFace(CubeFace::PositiveX),
        Self::CubeFace(CubeFace::NegativeX),
        Self::CubeFace(CubeFace::PositiveY),
        Self::CubeFace(CubeFace::NegativeY),
        Self::CubeFace(CubeFace::PositiveZ),
        Self::CubeFace(CubeFace::NegativeZ),
    ];

    /// The GL enum value.
    pub const fn gl(self) -> GLenum {
        match self {
            Self::Tex2D => gl::TEXTURE_2D,
            Self::CubeFace(f) => f.gl(),
        }
    }

    /// The kind of texture object the image belongs to.
    pub const fn texture_target(self) -> TextureTarget {
        match self {
            Self::Tex2D => TextureTarget::Tex2D,
            Self::CubeFace(_) => TextureTarget::CubeMap,
        }
    }
}

impl TryFrom<GLenum> for ImageTarget {
    type Error = UnknownEnum;

    fn try_from(value: GLenum) -> Result<Self, UnknownEnum> {
        if value == gl::TEXTURE_2D {
            return Ok(Self::Tex2D);
        }
        CubeFace::try_from(value).map(Self::CubeFace)
    }
}

impl From<ImageTarget> for GLenum {
    fn from(value: ImageTarget) -> GLenum {
        value.gl()
    }
}

impl From<CubeFace> for ImageTarget {
    fn from(face: CubeFace) -> Self {
        Self::CubeFace(face)
    }
}

gl_enum! {
    /// GL_TEXTURE_MIN_FILTER values.
    MinFilter {
        /// GL_NEAREST.
        Nearest = gl::NEAREST,
        /// GL_LINEAR.
        Linear = gl::LINEAR,
        /// GL_NEAREST_MIPMAP_NEAREST.
        NearestMipmapNearest = gl::NEAREST_MIPMAP_NEAREST,
        /// GL_LINEAR_MIPMAP_NEAREST.
        LinearMipmapNearest = gl::LINEAR_MIPMAP_NEAREST,
        /// GL_NEAREST_MIPMAP_LINEAR (GL's default).
        NearestMipmapLinear = gl::NEAREST_MIPMAP_LINEAR,
        /// GL_LINEAR_MIPMAP_LINEAR.
        LinearMipmapLinear = gl::LINEAR_MIPMAP_LINEAR,
    }
}

impl MinFilter {
    /// Whether the filter samples mipmap levels (so the texture needs a complete chain).
    pub const fn uses_mipmaps(self) -> bool {
        !matches!(self, Self::Nearest | Self::Linear)
    }
}

gl_enum! {
    /// GL_TEXTURE_MAG_FILTER values.
    MagFilter {
        /// GL_NEAREST.
        Nearest = gl::NEAREST,
        /// GL_LINEAR (GL's default).
        Linear = gl::LINEAR,
    }
}

gl_enum! {
    /// GL_TEXTURE_WRAP_S/T/R values.
    Wrap {
        /// GL_REPEAT (GL's default).
        Repeat = gl::REPEAT,
        /// GL_CLAMP (legacy: filters blend in the border colour at the edge).
        Clamp = gl::CLAMP,
        /// GL_CLAMP_TO_EDGE.
        ClampToEdge = gl::CLAMP_TO_EDGE,
        /// GL_CLAMP_TO_BORDER.
        ClampToBorder = gl::CLAMP_TO_BORDER,
        /// GL_MIRRORED_REPEAT.
        MirroredRepeat = gl::MIRRORED_REPEAT,
    }
}

gl_enum! {
    /// GL_TEXTURE_ENV_MODE values (GL_COMBINE is left out: ffvk does not implement it).
    EnvMode {
        /// GL_MODULATE (GL's default).
        Modulate = gl::MODULATE,
        /// GL_REPLACE.
        Replace = gl::REPLACE,
        /// GL_DECAL.
        Decal = gl::DECAL,
        /// GL_BLEND (with TEXTURE_ENV_COLOR).
        Blend = gl::BLEND,
        /// GL_ADD.
        Add = gl::ADD,
    }
}

gl_enum! {
    /// GL_TEXTURE_GEN_MODE values. Which coordinates accept which mode is encoded in
    /// [`TexGen`]'s constructors.
    TexGenMode {
        /// GL_OBJECT_LINEAR.
        ObjectLinear = gl::OBJECT_LINEAR,
        /// GL_EYE_LINEAR (GL's default).
        EyeLinear = gl::EYE_LINEAR,
        /// GL_SPHERE_MAP (S and T only).
        SphereMap = gl::SPHERE_MAP,
        /// GL_REFLECTION_MAP (S, T and R only).
        ReflectionMap = gl::REFLECTION_MAP,
        /// GL_NORMAL_MAP (S, T and R only).
        NormalMap = gl::NORMAL_MAP,
    }
}

/// A texgen mode for one coordinate, built only in combinations GL accepts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct TexGen {
    coord: Coord,
    mode: TexGenMode,
}

impl TexGen {
    /// GL_OBJECT_LINEAR for any coordinate.
    pub const fn object_linear(coord: Coord) -> Self {
        Self { coord, mode: TexGenMode::ObjectLinear }
    }

    /// GL_EYE_LINEAR for any coordinate.
    pub const fn eye_linear(coord: Coord) -> Self {
        Self { coord, mode: TexGenMode::EyeLinear }
    }

    /// GL_SPHERE_MAP, which GL defines only for S and T.
    pub const fn sphere_map(coord: StCoord) -> Self {
        Self { coord: st_coord(coord), mode: TexGenMode::SphereMap }
    }

    /// GL_REFLECTION_MAP, which GL defines only for S, T and R.
    pub const fn reflection_map(coord: StrCoord) -> Self {
        Self { coord: str_coord(coord), mode: TexGenMode::ReflectionMap }
    }

    /// GL_NORMAL_MAP, which GL defines only for S, T and R.
    pub const fn normal_map(coord: StrCoord) -> Self {
        Self { coord: str_coord(coord), mode: TexGenMode::NormalMap }
    }

    /// `mode` for `coord` when GL accepts the pair (None where glTexGen would record
    /// INVALID_ENUM), for choosing the mode at run time.
    pub const fn new(coord: Coord, mode: TexGenMode) -> Option<Self> {
        let ok = match mode {
            TexGenMode::ObjectLinear | TexGenMode::EyeLinear => true,
            TexGenMode::SphereMap => matches!(coord, Coord::S | Coord::T),
            TexGenMode::ReflectionMap | TexGenMode::NormalMap => !matches!(coord, Coord::Q),
        };
        if ok {
            Some(Self { coord, mode })
        } else {
            None
        }
    }

    /// The coordinate generated.
    pub const fn coord(self) -> Coord {
        self.coord
    }

    /// The generation mode.
    pub const fn mode(self) -> TexGenMode {
        self.mode
    }
}

/// `From` is not usable in `const fn`, so the narrowing coordinate types widen here.
const fn st_coord(c: StCoord) -> Coord {
    match c {
        StCoord::S => Coord::S,
        StCoord::T => Coord::T,
    }
}

const fn str_coord(c: StrCoord) -> Coord {
    match c {
        StrCoord::S => Coord::S,
        StrCoord::T => Coord::T,
        StrCoord::R => Coord::R,
    }
}

gl_enum! {
    /// Comparison functions (glDepthFunc, glAlphaFunc).
    CompareFunc {
        /// GL_NEVER.
        Never = gl::NEVER,
        /// GL_LESS (glDepthFunc's default).
        Less = gl::LESS,
        /// GL_EQUAL.
        Equal = gl::EQUAL,
        /// GL_LEQUAL.
        LessEqual = gl::LEQUAL,
        /// GL_GREATER.
        Greater = gl::GREATER,
        /// GL_NOTEQUAL.
        NotEqual = gl::NOTEQUAL,
        /// GL_GEQUAL.
        GreaterEqual = gl::GEQUAL,
        /// GL_ALWAYS.
        Always = gl::ALWAYS,
    }
}

gl_enum! {
    /// glBlendFunc factors (valid as source and destination, as in GL 1.4+ and Mesa).
    BlendFactor {
        /// GL_ZERO.
        Zero = gl::ZERO,
        /// GL_ONE.
        One = gl::ONE,
        /// GL_SRC_COLOR.
        SrcColor = gl::SRC_COLOR,
        /// GL_ONE_MINUS_SRC_COLOR.
        OneMinusSrcColor = gl::ONE_MINUS_SRC_COLOR,
        /// GL_DST_COLOR.
        DstColor = gl::DST_COLOR,
        /// GL_ONE_MINUS_DST_COLOR.
        OneMinusDstColor = gl::ONE_MINUS_DST_COLOR,
        /// GL_SRC_ALPHA.
        SrcAlpha = gl::SRC_ALPHA,
        /// GL_ONE_MINUS_SRC_ALPHA.
        OneMinusSrcAlpha = gl::ONE_MINUS_SRC_ALPHA,
        /// GL_DST_ALPHA.
        DstAlpha = gl::DST_ALPHA,
        /// GL_ONE_MINUS_DST_ALPHA.
        OneMinusDstAlpha = gl::ONE_MINUS_DST_ALPHA,
        /// GL_SRC_ALPHA_SATURATE.
        SrcAlphaSaturate = gl::SRC_ALPHA_SATURATE,
    }
}

gl_enum! {
    /// Polygon faces (glCullFace).
    Face {
        /// GL_FRONT.
        Front = gl::FRONT,
        /// GL_BACK (glCullFace's default).
        Back = gl::BACK,
        /// GL_FRONT_AND_BACK.
        FrontAndBack = gl::FRONT_AND_BACK,
    }
}

gl_enum! {
    /// Front-face winding (glFrontFace).
    FrontFace {
        /// GL_CW.
        Cw = gl::CW,
        /// GL_CCW (GL's default).
        Ccw = gl::CCW,
    }
}

gl_enum! {
    /// glShadeModel values.
    ShadeModel {
        /// GL_FLAT (the provoking vertex's colour).
        Flat = gl::FLAT,
        /// GL_SMOOTH (GL's default).
        Smooth = gl::SMOOTH,
    }
}

gl_enum! {
    /// Client pixel formats ffvk converts in texture uploads.
    PixelFormat {
        /// GL_RGB.
        Rgb = gl::RGB,
        /// GL_RGBA.
        Rgba = gl::RGBA,
        /// GL_BGR.
        Bgr = gl::BGR,
        /// GL_BGRA.
        Bgra = gl::BGRA,
        /// GL_LUMINANCE.
        Luminance = gl::LUMINANCE,
        /// GL_LUMINANCE_ALPHA.
        LuminanceAlpha = gl::LUMINANCE_ALPHA,
        /// GL_ALPHA.
        Alpha = gl::ALPHA,
    }
}

impl PixelFormat {
    /// Components per pixel.
    pub const fn components(self) -> usize {
        match self {
            Self::Luminance | Self::Alpha => 1,
            Self::LuminanceAlpha => 2,
            Self::Rgb | Self::Bgr => 3,
            Self::Rgba | Self::Bgra => 4,
        }
    }
}

gl_enum! {
    /// Client pixel component types.
    PixelType {
        /// GL_UNSIGNED_BYTE.
        UnsignedByte = gl::UNSIGNED_BYTE,
        /// GL_FLOAT (native-endian `f32` bytes, as [`Gl`] takes all pixel data).
        Float = gl::FLOAT,
    }
}

impl PixelType {
    /// Bytes per component.
    pub const fn size(self) -> usize {
        match self {
            Self::UnsignedByte => 1,
            Self::Float => 4,
        }
    }
}

gl_enum! {
    /// Texture internal formats.
    InternalFormat {
        /// GL_RGB.
        Rgb = gl::RGB,
        /// GL_RGBA.
        Rgba = gl::RGBA,
        /// GL_RGB8.
        Rgb8 = gl::RGB8,
        /// GL_RGBA8.
        Rgba8 = gl::RGBA8,
        /// GL_LUMINANCE.
        Luminance = gl::LUMINANCE,
        /// GL_LUMINANCE_ALPHA.
        LuminanceAlpha = gl::LUMINANCE_ALPHA,
        /// GL_ALPHA.
        Alpha = gl::ALPHA,
        /// GL_INTENSITY.
        Intensity = gl::INTENSITY,
    }
}

/// A texture object's complete sampler state, applied in one call by
/// [`TypedGl::apply_sampler_params`]. [`SamplerParams::new`] (and `Default`) is GL's
/// initial state, so a builder chain names only what differs from it.
///
/// Every field holds only values GL accepts (levels are unsigned, where a negative level
/// would be INVALID_VALUE), so the fields are public.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SamplerParams {
    /// GL_TEXTURE_MIN_FILTER.
    pub min: MinFilter,
    /// GL_TEXTURE_MAG_FILTER.
    pub mag: MagFilter,
    /// GL_TEXTURE_WRAP_S, _T and _R.
    pub wrap: [Wrap; 3],
    /// GL_TEXTURE_BORDER_COLOR (GL clamps it to [0, 1]).
    pub border: [f32; 4],
    /// GL_TEXTURE_MIN_LOD and GL_TEXTURE_MAX_LOD.
    pub lod_range: (f32, f32),
    /// GL_TEXTURE_BASE_LEVEL.
    pub base_level: u32,
    /// GL_TEXTURE_MAX_LEVEL.
    pub max_level: u32,
    /// GL_TEXTURE_LOD_BIAS (the object's part; the unit's is [`TypedGl::set_unit_lod_bias`]).
    pub lod_bias: f32,
}

impl SamplerParams {
    /// GL's initial sampler state (GL 2.1 table 6.19).
    pub const fn new() -> Self {
        Self {
            min: MinFilter::NearestMipmapLinear,
            mag: MagFilter::Linear,
            wrap: [Wrap::Repeat; 3],
            border: [0.0; 4],
            lod_range: (-1000.0, 1000.0),
            base_level: 0,
            max_level: 1000,
            lod_bias: 0.0,
        }
    }

    /// Sets the minification filter.
    pub const fn min(mut self, min: MinFilter) -> Self {
        self.min = min;
        self
    }

    /// Sets the magnification filter.
    pub const fn mag(mut self, mag: MagFilter) -> Self {
        self.mag = mag;
        self
    }

    /// Sets both filters.
    pub const fn filters(self, min: MinFilter, mag: MagFilter) -> Self {
        self.min(min).mag(mag)
    }

    /// Sets the wrap mode of S, T and R alike.
    pub const fn wrap(mut self, wrap: Wrap) -> Self {
        self.wrap = [wrap; 3];
        self
    }

    /// Sets the wrap mode of one coordinate.
    pub const fn wrap_coord(mut self, coord: StrCoord, wrap: Wrap) -> Self {
        let i = match coord {
            StrCoord::S => 0,
            StrCoord::T => 1,
            StrCoord::R => 2,
        };
        self.wrap[i] = wrap;
        self
    }

    /// Sets the border colour.
    pub const fn border(mut self, rgba: [f32; 4]) -> Self {
        self.border = rgba;
        self
    }

    /// Sets GL_TEXTURE_MIN_LOD and GL_TEXTURE_MAX_LOD.
    pub const fn lod_range(mut self, min: f32, max: f32) -> Self {
        self.lod_range = (min, max);
        self
    }

    /// Sets GL_TEXTURE_BASE_LEVEL and GL_TEXTURE_MAX_LEVEL.
    pub const fn levels(mut self, base: u32, max: u32) -> Self {
        self.base_level = base;
        self.max_level = max;
        self
    }

    /// Sets the object's GL_TEXTURE_LOD_BIAS.
    pub const fn lod_bias(mut self, bias: f32) -> Self {
        self.lod_bias = bias;
        self
    }
}

impl Default for SamplerParams {
    fn default() -> Self {
        Self::new()
    }
}

/// Levels are `u32` here but `GLint` in glTexParameteri; past `i32::MAX` (never a real
/// level) saturating keeps the meaning "no limit" instead of wrapping negative.
fn level_param(level: u32) -> i32 {
    i32::try_from(level).unwrap_or(i32::MAX)
}

/// Image sizes are `u32` here but `GLsizei` in glTexImage2D; saturating keeps an absurd
/// size an INVALID_VALUE from the facade instead of wrapping into a different size.
fn size_param(size: u32) -> i32 {
    i32::try_from(size).unwrap_or(i32::MAX)
}

/// The typed face of [`Gl`]: the same calls with enum arguments, for every `Gl`
/// (including `dyn Gl`) through a blanket implementation.
///
/// Each method forwards to the facade call named in its docs. With these argument types
/// the facade never records INVALID_ENUM; the run-time errors that remain are noted per
/// method (and every call records INVALID_OPERATION between `begin_mode` and `end`).
pub trait TypedGl: Gl {
    /// glBegin.
    fn begin_mode(&mut self, mode: PrimitiveMode) {
        self.begin(mode.gl());
    }

    /// glMatrixMode.
    fn set_matrix_mode(&mut self, mode: MatrixMode) {
        self.matrix_mode(mode.gl());
    }

    /// glEnable.
    fn enable_cap(&mut self, cap: Capability) {
        self.enable(cap.gl());
    }

    /// glDisable.
    fn disable_cap(&mut self, cap: Capability) {
        self.disable(cap.gl());
    }

    /// glIsEnabled.
    fn is_cap_enabled(&mut self, cap: Capability) -> bool {
        self.is_enabled(cap.gl())
    }

    /// glBindTexture. INVALID_OPERATION remains when `name` already names a texture of
    /// the other target.
    fn bind_tex(&mut self, target: TextureTarget, name: u32) {
        self.bind_texture(target.gl(), name);
    }

    /// glTexParameteri(target, GL_TEXTURE_MIN_FILTER, filter) on the bound object.
    fn set_min_filter(&mut self, target: TextureTarget, filter: MinFilter) {
        self.tex_parameter_i(target.gl(), gl::TEXTURE_MIN_FILTER, int(filter.gl()));
    }

    /// glTexParameteri(target, GL_TEXTURE_MAG_FILTER, filter) on the bound object.
    fn set_mag_filter(&mut self, target: TextureTarget, filter: MagFilter) {
        self.tex_parameter_i(target.gl(), gl::TEXTURE_MAG_FILTER, int(filter.gl()));
    }

    /// glTexParameteri(target, GL_TEXTURE_WRAP_S/T/R, wrap): Q has no wrap mode, so the
    /// coordinate is a [`StrCoord`].
    fn set_wrap(&mut self, target: TextureTarget, coord: StrCoord, wrap: Wrap) {
        self.tex_parameter_i(target.gl(), coord.wrap_pname(), int(wrap.gl()));
    }

    /// glTexParameterfv(target, GL_TEXTURE_BORDER_COLOR, rgba) (GL clamps it to [0, 1]).
    fn set_border_color(&mut self, target: TextureTarget, rgba: [f32; 4]) {
        self.tex_parameter_fv(target.gl(), gl::TEXTURE_BORDER_COLOR, &rgba);
    }

    /// Sets every sampler parameter of the object bound to `target` to `params`, one
    /// glTexParameter call each, so afterwards the object's sampler state is exactly
    /// `params` whatever it was before.
    fn apply_sampler_params(&mut self, target: TextureTarget, params: &SamplerParams) {
        let t = target.gl();
        self.set_min_filter(target, params.min);
        self.set_mag_filter(target, params.mag);
        for (coord, wrap) in StrCoord::ALL.iter().zip(params.wrap) {
            self.set_wrap(target, *coord, wrap);
        }
        self.set_border_color(target, params.border);
        self.tex_parameter_f(t, gl::TEXTURE_MIN_LOD, params.lod_range.0);
        self.tex_parameter_f(t, gl::TEXTURE_MAX_LOD, params.lod_range.1);
        self.tex_parameter_i(t, gl::TEXTURE_BASE_LEVEL, level_param(params.base_level));
        self.tex_parameter_i(t, gl::TEXTURE_MAX_LEVEL, level_param(params.max_level));
        self.tex_parameter_f(t, gl::TEXTURE_LOD_BIAS, params.lod_bias);
    }

    /// glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode) on the active unit.
    fn set_env_mode(&mut self, mode: EnvMode) {
        self.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, int(mode.gl()));
    }

    /// glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, rgba) on the active unit (GL
    /// clamps it to [0, 1]).
    fn set_env_color(&mut self, rgba: [f32; 4]) {
        self.tex_env_fv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, &rgba);
    }

    /// glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, bias): the active unit's
    /// LOD bias, added to each bound object's own.
    fn set_unit_lod_bias(&mut self, bias: f32) {
        self.tex_env_f(gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS, bias);
    }

    /// glTexGeni(coord, GL_TEXTURE_GEN_MODE, mode) on the active unit. Generation also
    /// needs [`Capability::TextureGen`] enabled.
    fn set_tex_gen(&mut self, gen: TexGen) {
        self.tex_gen_i(gen.coord().gl(), gl::TEXTURE_GEN_MODE, int(gen.mode().gl()));
    }

    /// glTexGenfv(coord, GL_EYE_PLANE, plane) on the active unit; GL transforms the plane
    /// by the inverse of the modelview current at this call.
    fn set_eye_plane(&mut self, coord: Coord, plane: [f32; 4]) {
        self.tex_gen_fv(coord.gl(), gl::EYE_PLANE, &plane);
    }

    /// glTexGenfv(coord, GL_OBJECT_PLANE, plane) on the active unit.
    fn set_object_plane(&mut self, coord: Coord, plane: [f32; 4]) {
        self.tex_gen_fv(coord.gl(), gl::OBJECT_PLANE, &plane);
    }

    /// glActiveTexture.
    fn active_unit(&mut self, unit: TextureUnit) {
        self.active_texture(unit.gl());
    }

    /// glTexImage2D with no border (`pixels` None = undefined contents). INVALID_VALUE
    /// remains for a level or size past ffvk's limits, or a cube face that is not square;
    /// INVALID_OPERATION for `pixels` shorter than the image under the unpack state.
    #[allow(clippy::too_many_arguments)]
    fn tex_image(
        &mut self,
        target: ImageTarget,
        level: u8,
        internal: InternalFormat,
        width: u32,
        height: u32,
        format: PixelFormat,
        ty: PixelType,
        pixels: Option<&[u8]>,
    ) {
        self.tex_image_2d(
            target.gl(),
            i32::from(level),
            int(internal.gl()),
            size_param(width),
            size_param(height),
            0,
            format.gl(),
            ty.gl(),
            pixels,
        );
    }

    /// glDepthFunc.
    fn depth(&mut self, func: CompareFunc) {
        self.depth_func(func.gl());
    }

    /// glBlendFunc.
    fn blend(&mut self, src: BlendFactor, dst: BlendFactor) {
        self.blend_func(src.gl(), dst.gl());
    }

    /// glCullFace.
    fn cull(&mut self, face: Face) {
        self.cull_face(face.gl());
    }

    /// glFrontFace.
    fn front(&mut self, winding: FrontFace) {
        self.front_face(winding.gl());
    }

    /// glShadeModel.
    fn shade(&mut self, model: ShadeModel) {
        self.shade_model(model.gl());
    }
}

impl<G: Gl + ?Sized> TypedGl for G {}
