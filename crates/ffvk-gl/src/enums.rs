//! Closed Rust enums for every GL token family ffvk handles: the one place a raw
//! `GLenum` becomes a typed value. The GL-named facade converts each argument with
//! `TryFrom<GLenum>` (an `Err` is the call's INVALID_ENUM), the state, the command list and
//! the typed API hold these enums, and queries convert back with `From<Self> for GLenum`.
//! Adding a variant makes the compiler point at every match that must handle it (the
//! renderer's GL→Vulkan maps and the shader-key derivation have no catch-all arms).

use crate::consts as gl;
use crate::state::{CLIP_PLANES, LIGHTS, UNITS};
use crate::GLenum;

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

/// Defines an enum of plain variants (one GL value each) and family variants (one per
/// value of an inner typed enum, e.g. `Light(LightId)`), with `ALL` (plain variants, then
/// each family in order), a const `gl()`, `TryFrom<GLenum>` and `From<Self> for GLenum`.
/// Each family names its inner type's conversions: `(to GL: const fn, from GL: fn)`.
macro_rules! gl_family_enum {
    (
        $(#[$meta:meta])*
        $name:ident {
            $($(#[$vmeta:meta])* $variant:ident = $value:path),+ $(,)?
        }
        families {
            $($(#[$fmeta:meta])* $fam:ident($fty:ty) = ($to_gl:path, $from_gl:path)),+ $(,)?
        }
    ) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum $name {
            $($(#[$vmeta])* $variant,)+
            $($(#[$fmeta])* $fam($fty),)+
        }

        impl $name {
            /// How many values there are (plain variants and every member of each family).
            pub const COUNT: usize = [$(Self::$variant),+].len() $(+ <$fty>::ALL.len())+;

            /// Every value: the plain variants in declaration order, then each family.
            pub const ALL: [Self; Self::COUNT] = {
                let plain = [$(Self::$variant),+];
                let mut all = [plain[0]; Self::COUNT];
                let mut i = 0;
                while i < plain.len() {
                    all[i] = plain[i];
                    i += 1;
                }
                $(
                    let members = <$fty>::ALL;
                    let mut j = 0;
                    while j < members.len() {
                        all[i] = Self::$fam(members[j]);
                        i += 1;
                        j += 1;
                    }
                )+
                all
            };

            /// The GL enum value.
            pub const fn gl(self) -> GLenum {
                match self {
                    $(Self::$variant => $value,)+
                    $(Self::$fam(x) => $to_gl(x),)+
                }
            }
        }

        impl TryFrom<GLenum> for $name {
            type Error = UnknownEnum;

            fn try_from(value: GLenum) -> Result<Self, UnknownEnum> {
                #[allow(unreachable_patterns)]
                match value {
                    $($value => return Ok(Self::$variant),)+
                    _ => {}
                }
                $(
                    if let Ok(x) = $from_gl(value) {
                        return Ok(Self::$fam(x));
                    }
                )+
                Err(UnknownEnum(value))
            }
        }

        impl From<$name> for GLenum {
            fn from(value: $name) -> GLenum {
                value.gl()
            }
        }
    };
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
    /// GL_POINT_SPRITE_COORD_ORIGIN (GL 2.0).
    SpriteOrigin {
        /// GL_LOWER_LEFT.
        LowerLeft = crate::points::LOWER_LEFT,
        /// GL_UPPER_LEFT (GL's initial value).
        UpperLeft = crate::points::UPPER_LEFT,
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
        /// GL_COLOR (the colour matrix of GL_ARB_imaging, `imaging/`).
        Color = gl::COLOR,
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
    /// The coordinate's index: 0 s, 1 t, 2 r.
    pub const fn index(self) -> usize {
        match self {
            Self::S => 0,
            Self::T => 1,
            Self::R => 2,
        }
    }

    /// The TEXTURE_WRAP_* parameter of this coordinate.
    pub const fn wrap_pname(self) -> GLenum {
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
    /// One of ffvk's eight texture units, `GL_TEXTURE0 + index` (constructed checked).
    TextureUnit,
    UNITS,
    gl::TEXTURE0,
    "GL_TEXTURE0"
);

/// GL's names for the lights (`LightId::Light1` for GL_LIGHT1).
#[allow(non_upper_case_globals)]
impl LightId {
    /// GL_LIGHT0.
    pub const Light0: Self = Self(0);
    /// GL_LIGHT1.
    pub const Light1: Self = Self(1);
    /// GL_LIGHT2.
    pub const Light2: Self = Self(2);
    /// GL_LIGHT3.
    pub const Light3: Self = Self(3);
    /// GL_LIGHT4.
    pub const Light4: Self = Self(4);
    /// GL_LIGHT5.
    pub const Light5: Self = Self(5);
    /// GL_LIGHT6.
    pub const Light6: Self = Self(6);
    /// GL_LIGHT7.
    pub const Light7: Self = Self(7);
}

// ffvk promises at least eight units (llvmpipe's), so the GL names below all exist.
const _: () = assert!(UNITS >= 8);

/// GL's names for the eight texture units (`TextureUnit::Texture1` for GL_TEXTURE1).
#[allow(non_upper_case_globals)]
impl TextureUnit {
    /// GL_TEXTURE0.
    pub const Texture0: Self = Self(0);
    /// GL_TEXTURE1.
    pub const Texture1: Self = Self(1);
    /// GL_TEXTURE2.
    pub const Texture2: Self = Self(2);
    /// GL_TEXTURE3.
    pub const Texture3: Self = Self(3);
    /// GL_TEXTURE4.
    pub const Texture4: Self = Self(4);
    /// GL_TEXTURE5.
    pub const Texture5: Self = Self(5);
    /// GL_TEXTURE6.
    pub const Texture6: Self = Self(6);
    /// GL_TEXTURE7.
    pub const Texture7: Self = Self(7);
}

indexed_enum!(
    /// One of the user clip planes, `GL_CLIP_PLANE0 + index` (constructed checked).
    ClipPlaneId,
    CLIP_PLANES,
    gl::CLIP_PLANE0,
    "GL_CLIP_PLANE0"
);

gl_enum! {
    /// The nine evaluator maps of a dimension, in GL's order: glMap1's targets are
    /// `GL_MAP1_x` (these values), glMap2's `GL_MAP2_x` ([`MapTarget::gl2`]).
    MapTarget {
        /// GL_MAP1_COLOR_4.
        Color4 = gl::MAP1_COLOR_4,
        /// GL_MAP1_INDEX.
        Index = gl::MAP1_INDEX,
        /// GL_MAP1_NORMAL.
        Normal = gl::MAP1_NORMAL,
        /// GL_MAP1_TEXTURE_COORD_1.
        TextureCoord1 = gl::MAP1_TEXTURE_COORD_1,
        /// GL_MAP1_TEXTURE_COORD_2.
        TextureCoord2 = gl::MAP1_TEXTURE_COORD_2,
        /// GL_MAP1_TEXTURE_COORD_3.
        TextureCoord3 = gl::MAP1_TEXTURE_COORD_3,
        /// GL_MAP1_TEXTURE_COORD_4.
        TextureCoord4 = gl::MAP1_TEXTURE_COORD_4,
        /// GL_MAP1_VERTEX_3.
        Vertex3 = gl::MAP1_VERTEX_3,
        /// GL_MAP1_VERTEX_4.
        Vertex4 = gl::MAP1_VERTEX_4,
    }
}

impl MapTarget {
    /// The map's index (0 = COLOR_4 … 8 = VERTEX_4), the same in both dimensions.
    pub const fn index(self) -> usize {
        (self.gl() - gl::MAP1_COLOR_4) as usize
    }

    /// The GL_MAP2_x value of the same map.
    pub const fn gl2(self) -> GLenum {
        self.gl() - gl::MAP1_COLOR_4 + gl::MAP2_COLOR_4
    }

    /// The map whose GL_MAP2_x value is `value`.
    pub fn try_from_map2(value: GLenum) -> Result<Self, UnknownEnum> {
        let map1 = value.checked_sub(gl::MAP2_COLOR_4).and_then(|i| i.checked_add(gl::MAP1_COLOR_4));
        map1.and_then(|v| Self::try_from(v).ok()).ok_or(UnknownEnum(value))
    }
}

/// GL_TEXTURE_GEN_S … Q of a coordinate.
const fn texture_gen_cap(c: Coord) -> GLenum {
    match c {
        Coord::S => gl::TEXTURE_GEN_S,
        Coord::T => gl::TEXTURE_GEN_T,
        Coord::R => gl::TEXTURE_GEN_R,
        Coord::Q => gl::TEXTURE_GEN_Q,
    }
}

fn texture_gen_from(value: GLenum) -> Result<Coord, UnknownEnum> {
    let coord = value.checked_sub(gl::TEXTURE_GEN_S).and_then(|i| Coord::ALL.get(i as usize));
    coord.copied().ok_or(UnknownEnum(value))
}

/// GL_POINT_SPRITE (GL 2.0; missing from the generated token list).
pub const POINT_SPRITE: GLenum = 0x8861;
/// GL_VERTEX_PROGRAM_POINT_SIZE (GL 2.0).
pub const VERTEX_PROGRAM_POINT_SIZE: GLenum = 0x8642;
/// GL_VERTEX_PROGRAM_TWO_SIDE (GL 2.0).
pub const VERTEX_PROGRAM_TWO_SIDE: GLenum = 0x8643;
/// GL_TEXTURE_RECTANGLE (ARB/NV_texture_rectangle, which Mesa exposes in compatibility
/// contexts).
pub const TEXTURE_RECTANGLE: GLenum = 0x84F5;

gl_family_enum! {
    /// A glEnable/glDisable/glIsEnabled capability: every one that Mesa accepts in a GL 2.1
    /// compatibility context (plus GL_TEXTURE_CUBE_MAP_SEAMLESS and GL_TEXTURE_RECTANGLE,
    /// which it also accepts there). Which of them ffvk implements, stores only, or reports as
    /// not implemented is decided in one place, `caps.rs`.
    ///
    /// Not `#[repr(u32)]`: the family variants ([`Capability::Light`],
    /// [`Capability::ClipPlane`], [`Capability::TextureGen`], [`Capability::Map1`],
    /// [`Capability::Map2`]) stand for several GL values each, so the value comes from
    /// [`Capability::gl`]. Client arrays (GL_VERTEX_ARRAY, ...), which glEnable also takes,
    /// are client state ([`ClientArray`]) and are left out.
    Capability {
        /// GL_ALPHA_TEST.
        AlphaTest = gl::ALPHA_TEST,
        /// GL_BLEND.
        Blend = gl::BLEND,
        /// GL_COLOR_LOGIC_OP.
        ColorLogicOp = gl::COLOR_LOGIC_OP,
        /// GL_INDEX_LOGIC_OP (colour-index mode only: no effect on ffvk's RGBA framebuffers).
        IndexLogicOp = gl::INDEX_LOGIC_OP,
        /// GL_CULL_FACE.
        CullFace = gl::CULL_FACE,
        /// GL_DEPTH_TEST.
        DepthTest = gl::DEPTH_TEST,
        /// GL_DITHER (on by default; dithering is optional in GL and ffvk does not dither).
        Dither = gl::DITHER,
        /// GL_SCISSOR_TEST.
        ScissorTest = gl::SCISSOR_TEST,
        /// GL_STENCIL_TEST.
        StencilTest = gl::STENCIL_TEST,
        /// GL_STENCIL_TEST_TWO_SIDE_EXT (EXT_stencil_two_side).
        StencilTestTwoSide = gl::STENCIL_TEST_TWO_SIDE_EXT,
        /// GL_POLYGON_OFFSET_POINT.
        PolygonOffsetPoint = gl::POLYGON_OFFSET_POINT,
        /// GL_POLYGON_OFFSET_LINE.
        PolygonOffsetLine = gl::POLYGON_OFFSET_LINE,
        /// GL_POLYGON_OFFSET_FILL.
        PolygonOffsetFill = gl::POLYGON_OFFSET_FILL,
        /// GL_POINT_SMOOTH.
        PointSmooth = gl::POINT_SMOOTH,
        /// GL_LINE_SMOOTH.
        LineSmooth = gl::LINE_SMOOTH,
        /// GL_POLYGON_SMOOTH.
        PolygonSmooth = gl::POLYGON_SMOOTH,
        /// GL_LINE_STIPPLE.
        LineStipple = gl::LINE_STIPPLE,
        /// GL_POLYGON_STIPPLE.
        PolygonStipple = gl::POLYGON_STIPPLE,
        /// GL_POINT_SPRITE.
        PointSprite = POINT_SPRITE,
        /// GL_MULTISAMPLE (on by default; no effect without multisample buffers).
        Multisample = gl::MULTISAMPLE,
        /// GL_SAMPLE_ALPHA_TO_COVERAGE.
        SampleAlphaToCoverage = gl::SAMPLE_ALPHA_TO_COVERAGE,
        /// GL_SAMPLE_ALPHA_TO_ONE.
        SampleAlphaToOne = gl::SAMPLE_ALPHA_TO_ONE,
        /// GL_SAMPLE_COVERAGE.
        SampleCoverage = gl::SAMPLE_COVERAGE,
        /// GL_FOG.
        Fog = gl::FOG,
        /// GL_COLOR_SUM.
        ColorSum = gl::COLOR_SUM,
        /// GL_LIGHTING.
        Lighting = gl::LIGHTING,
        /// GL_COLOR_MATERIAL.
        ColorMaterial = gl::COLOR_MATERIAL,
        /// GL_NORMALIZE.
        Normalize = gl::NORMALIZE,
        /// GL_RESCALE_NORMAL.
        RescaleNormal = gl::RESCALE_NORMAL,
        /// GL_AUTO_NORMAL (evaluators).
        AutoNormal = gl::AUTO_NORMAL,
        /// GL_VERTEX_PROGRAM_POINT_SIZE (vertex programs/shaders only).
        VertexProgramPointSize = VERTEX_PROGRAM_POINT_SIZE,
        /// GL_VERTEX_PROGRAM_TWO_SIDE (vertex programs/shaders only).
        VertexProgramTwoSide = VERTEX_PROGRAM_TWO_SIDE,
        /// GL_TEXTURE_1D (on the active unit).
        Texture1D = gl::TEXTURE_1D,
        /// GL_TEXTURE_2D (on the active unit).
        Texture2D = gl::TEXTURE_2D,
        /// GL_TEXTURE_3D (on the active unit).
        Texture3D = gl::TEXTURE_3D,
        /// GL_TEXTURE_CUBE_MAP (on the active unit).
        TextureCubeMap = gl::TEXTURE_CUBE_MAP,
        /// GL_TEXTURE_RECTANGLE (on the active unit).
        TextureRectangle = TEXTURE_RECTANGLE,
        /// GL_TEXTURE_CUBE_MAP_SEAMLESS.
        TextureCubeMapSeamless = gl::TEXTURE_CUBE_MAP_SEAMLESS,
        /// GL_CONVOLUTION_1D (ARB_imaging: 1D texture images).
        Convolution1D = gl::CONVOLUTION_1D,
        /// GL_CONVOLUTION_2D (ARB_imaging: 2D images; before SEPARABLE_2D).
        Convolution2D = gl::CONVOLUTION_2D,
        /// GL_SEPARABLE_2D (ARB_imaging: 2D images while CONVOLUTION_2D is off).
        Separable2D = gl::SEPARABLE_2D,
        // GL_ARB_imaging's pixel-path stages (`imaging/`).
        /// GL_COLOR_TABLE.
        ColorTable = gl::COLOR_TABLE,
        /// GL_POST_CONVOLUTION_COLOR_TABLE.
        PostConvolutionColorTable = gl::POST_CONVOLUTION_COLOR_TABLE,
        /// GL_POST_COLOR_MATRIX_COLOR_TABLE.
        PostColorMatrixColorTable = gl::POST_COLOR_MATRIX_COLOR_TABLE,
        /// GL_HISTOGRAM.
        Histogram = gl::HISTOGRAM,
        /// GL_MINMAX.
        Minmax = gl::MINMAX,
    }
    families {
        /// GL_LIGHTi.
        Light(LightId) = (LightId::gl, LightId::try_from),
        /// GL_CLIP_PLANEi.
        ClipPlane(ClipPlaneId) = (ClipPlaneId::gl, ClipPlaneId::try_from),
        /// GL_TEXTURE_GEN_S/T/R/Q (on the active unit).
        TextureGen(Coord) = (texture_gen_cap, texture_gen_from),
        /// GL_MAP1_x (evaluators).
        Map1(MapTarget) = (MapTarget::gl, MapTarget::try_from),
        /// GL_MAP2_x (evaluators).
        Map2(MapTarget) = (MapTarget::gl2, MapTarget::try_from_map2),
    }
}

impl Capability {
    /// GL_LIGHT`index`; None unless `index < 8`.
    pub const fn light(index: u8) -> Option<Self> {
        match LightId::new(index) {
            Some(l) => Some(Self::Light(l)),
            None => None,
        }
    }
}

/// GL's names for the capabilities of a family (`Capability::Light0`,
/// `Capability::TextureGenS`, `Capability::ClipPlane0`).
#[allow(non_upper_case_globals)]
impl Capability {
    /// GL_LIGHT0.
    pub const Light0: Self = Self::Light(LightId::Light0);
    /// GL_LIGHT1.
    pub const Light1: Self = Self::Light(LightId::Light1);
    /// GL_LIGHT2.
    pub const Light2: Self = Self::Light(LightId::Light2);
    /// GL_LIGHT3.
    pub const Light3: Self = Self::Light(LightId::Light3);
    /// GL_LIGHT4.
    pub const Light4: Self = Self::Light(LightId::Light4);
    /// GL_LIGHT5.
    pub const Light5: Self = Self::Light(LightId::Light5);
    /// GL_LIGHT6.
    pub const Light6: Self = Self::Light(LightId::Light6);
    /// GL_LIGHT7.
    pub const Light7: Self = Self::Light(LightId::Light7);
    /// GL_CLIP_PLANE0.
    pub const ClipPlane0: Self = Self::ClipPlane(ClipPlaneId::ALL[0]);
    /// GL_CLIP_PLANE1.
    pub const ClipPlane1: Self = Self::ClipPlane(ClipPlaneId::ALL[1]);
    /// GL_CLIP_PLANE2.
    pub const ClipPlane2: Self = Self::ClipPlane(ClipPlaneId::ALL[2]);
    /// GL_CLIP_PLANE3.
    pub const ClipPlane3: Self = Self::ClipPlane(ClipPlaneId::ALL[3]);
    /// GL_CLIP_PLANE4.
    pub const ClipPlane4: Self = Self::ClipPlane(ClipPlaneId::ALL[4]);
    /// GL_CLIP_PLANE5.
    pub const ClipPlane5: Self = Self::ClipPlane(ClipPlaneId::ALL[5]);
    /// GL_TEXTURE_GEN_S.
    pub const TextureGenS: Self = Self::TextureGen(Coord::S);
    /// GL_TEXTURE_GEN_T.
    pub const TextureGenT: Self = Self::TextureGen(Coord::T);
    /// GL_TEXTURE_GEN_R.
    pub const TextureGenR: Self = Self::TextureGen(Coord::R);
    /// GL_TEXTURE_GEN_Q.
    pub const TextureGenQ: Self = Self::TextureGen(Coord::Q);
}

// GL requires at least six clip planes, and the GL names above name six.
const _: () = assert!(CLIP_PLANES >= 6);

gl_enum! {
    /// Texture object kinds: glBindTexture's and glTexParameter's targets.
    TextureTarget {
        /// GL_TEXTURE_1D (stored and sampled as a 2D image of height 1).
        Tex1D = gl::TEXTURE_1D,
        /// GL_TEXTURE_2D.
        Tex2D = gl::TEXTURE_2D,
        /// GL_TEXTURE_CUBE_MAP.
        CubeMap = gl::TEXTURE_CUBE_MAP,
        /// GL_TEXTURE_3D (GL 1.2; a Vulkan 3D image).
        Tex3D = gl::TEXTURE_3D,
        /// GL_TEXTURE_RECTANGLE (ARB_texture_rectangle: one level, texel coordinates; stored
        /// as a 2D image and sampled at coordinates divided by its size, `texrect.rs`).
        Rect = TEXTURE_RECTANGLE,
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

/// GL's spellings of the targets (`TextureTarget::Texture2D` for GL_TEXTURE_2D).
#[allow(non_upper_case_globals)]
impl TextureTarget {
    /// GL_TEXTURE_1D: the same value as [`TextureTarget::Tex1D`].
    pub const Texture1D: Self = Self::Tex1D;
    /// GL_TEXTURE_2D: the same value as [`TextureTarget::Tex2D`].
    pub const Texture2D: Self = Self::Tex2D;
    /// GL_TEXTURE_CUBE_MAP: the same value as [`TextureTarget::CubeMap`].
    pub const TextureCubeMap: Self = Self::CubeMap;
    /// GL_TEXTURE_3D: the same value as [`TextureTarget::Tex3D`].
    pub const Texture3D: Self = Self::Tex3D;
    /// GL_TEXTURE_RECTANGLE: the same value as [`TextureTarget::Rect`].
    pub const TextureRectangle: Self = Self::Rect;
}

impl CubeFace {
    /// The face's layer index (0 = +X … 5 = −Z), as GL orders them.
    pub const fn index(self) -> usize {
        (self.gl() - gl::TEXTURE_CUBE_MAP_POSITIVE_X) as usize
    }
}

gl_family_enum! {
    /// An image of a texture object: glTexImage2D's targets (a 2D texture, or one cube face).
    ///
    /// Not `#[repr(u32)]`: [`ImageTarget::CubeFace`] carries the face, whose value
    /// [`ImageTarget::gl`] returns. [`ImageTarget::ALL`] is 2D, the rectangle, then the faces in GL's order.
    ImageTarget {
        /// GL_TEXTURE_2D.
        Tex2D = gl::TEXTURE_2D,
        /// GL_TEXTURE_RECTANGLE (level 0 only).
        Rect = TEXTURE_RECTANGLE,
    }
    families {
        /// GL_TEXTURE_CUBE_MAP_POSITIVE_X … NEGATIVE_Z.
        CubeFace(CubeFace) = (CubeFace::gl, CubeFace::try_from),
    }
}

impl ImageTarget {
    /// The kind of texture object the image belongs to.
    pub const fn texture_target(self) -> TextureTarget {
        match self {
            Self::Tex2D => TextureTarget::Tex2D,
            Self::Rect => TextureTarget::Rect,
            Self::CubeFace(_) => TextureTarget::CubeMap,
        }
    }
}

/// GL's spelling of the 2D target.
#[allow(non_upper_case_globals)]
impl ImageTarget {
    /// GL_TEXTURE_2D: the same value as [`ImageTarget::Tex2D`].
    pub const Texture2D: Self = Self::Tex2D;
    /// GL_TEXTURE_RECTANGLE: the same value as [`ImageTarget::Rect`].
    pub const TextureRectangle: Self = Self::Rect;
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
        /// GL_MIRROR_CLAMP_EXT (EXT_texture_mirror_clamp): mirrored once, then as GL_CLAMP.
        MirrorClamp = gl::MIRROR_CLAMP_EXT,
        /// GL_MIRROR_CLAMP_TO_EDGE_EXT: mirrored once, then as CLAMP_TO_EDGE.
        MirrorClampToEdge = gl::MIRROR_CLAMP_TO_EDGE_EXT,
        /// GL_MIRROR_CLAMP_TO_BORDER_EXT: mirrored once, then as CLAMP_TO_BORDER.
        MirrorClampToBorder = gl::MIRROR_CLAMP_TO_BORDER_EXT,
    }
}

impl Wrap {
    /// One of EXT_texture_mirror_clamp's modes, which mirror the coordinate once.
    pub const fn mirrors_once(self) -> bool {
        matches!(self, Self::MirrorClamp | Self::MirrorClampToEdge | Self::MirrorClampToBorder)
    }
}

gl_enum! {
    /// GL_TEXTURE_ENV_MODE values.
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
        /// GL_COMBINE (ARB_texture_env_combine): the unit's [`crate::combine::Combine`] state.
        Combine = gl::COMBINE,
        /// GL_COMBINE4_NV (NV_texture_env_combine4): the same state with a fourth argument;
        /// ADD and ADD_SIGNED become Arg0·Arg1+Arg2·Arg3 (−½).
        Combine4Nv = gl::COMBINE4_NV,
    }
}

impl EnvMode {
    /// GL_COMBINE or GL_COMBINE4_NV: the unit's combiner state applies.
    pub const fn combines(self) -> bool {
        matches!(self, Self::Combine | Self::Combine4Nv)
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

gl_enum! {
    /// Comparison functions (glDepthFunc, glAlphaFunc).
    CompareFunc {
        /// GL_NEVER.
        Never = gl::NEVER,
        /// GL_LESS (glDepthFunc's default).
        Less = gl::LESS,
        /// GL_EQUAL.
        Equal = gl::EQUAL,
        /// GL_LEQUAL (also spelt [`CompareFunc::Lequal`], GL's name).
        #[doc(alias = "LEQUAL")]
        #[doc(alias = "Lequal")]
        LessEqual = gl::LEQUAL,
        /// GL_GREATER.
        Greater = gl::GREATER,
        /// GL_NOTEQUAL (also spelt [`CompareFunc::Notequal`]).
        #[doc(alias = "NOTEQUAL")]
        #[doc(alias = "Notequal")]
        NotEqual = gl::NOTEQUAL,
        /// GL_GEQUAL (also spelt [`CompareFunc::Gequal`]).
        #[doc(alias = "GEQUAL")]
        #[doc(alias = "Gequal")]
        GreaterEqual = gl::GEQUAL,
        /// GL_ALWAYS.
        Always = gl::ALWAYS,
    }
}

gl_enum! {
    /// glStencilOp's operations.
    StencilOp {
        /// GL_KEEP.
        Keep = gl::KEEP,
        /// GL_ZERO.
        Zero = gl::ZERO,
        /// GL_REPLACE.
        Replace = gl::REPLACE,
        /// GL_INCR (saturating).
        Incr = gl::INCR,
        /// GL_DECR (saturating).
        Decr = gl::DECR,
        /// GL_INVERT.
        Invert = gl::INVERT,
        /// GL_INCR_WRAP.
        IncrWrap = crate::stencil::INCR_WRAP,
        /// GL_DECR_WRAP.
        DecrWrap = crate::stencil::DECR_WRAP,
    }
}

gl_enum! {
    /// glLogicOp's sixteen operations.
    LogicOp {
        /// GL_CLEAR.
        Clear = gl::CLEAR,
        /// GL_AND.
        And = gl::AND,
        /// GL_AND_REVERSE.
        AndReverse = gl::AND_REVERSE,
        /// GL_COPY (the initial value).
        Copy = gl::COPY,
        /// GL_AND_INVERTED.
        AndInverted = gl::AND_INVERTED,
        /// GL_NOOP.
        Noop = gl::NOOP,
        /// GL_XOR.
        Xor = gl::XOR,
        /// GL_OR.
        Or = gl::OR,
        /// GL_NOR.
        Nor = gl::NOR,
        /// GL_EQUIV.
        Equiv = gl::EQUIV,
        /// GL_INVERT.
        Invert = gl::INVERT,
        /// GL_OR_REVERSE.
        OrReverse = gl::OR_REVERSE,
        /// GL_COPY_INVERTED.
        CopyInverted = gl::COPY_INVERTED,
        /// GL_OR_INVERTED.
        OrInverted = gl::OR_INVERTED,
        /// GL_NAND.
        Nand = gl::NAND,
        /// GL_SET.
        Set = gl::SET,
    }
}

gl_enum! {
    /// glDrawBuffer / glReadBuffer choices ffvk's framebuffers can have (the default
    /// framebuffer is double-buffered and mono; a framebuffer object has attachment 0).
    ColorBuffer {
        /// GL_NONE.
        None = gl::NONE,
        /// GL_FRONT_LEFT.
        FrontLeft = gl::FRONT_LEFT,
        /// GL_BACK_LEFT.
        BackLeft = gl::BACK_LEFT,
        /// GL_FRONT.
        Front = gl::FRONT,
        /// GL_BACK.
        Back = gl::BACK,
        /// GL_LEFT.
        Left = gl::LEFT,
        /// GL_FRONT_AND_BACK.
        FrontAndBack = gl::FRONT_AND_BACK,
        /// GL_COLOR_ATTACHMENT0.
        ColorAttachment0 = gl::COLOR_ATTACHMENT0,
    }
}

/// GL's own spellings of the comparisons whose variant names are spelt out: typing
/// `CompareFunc::Lequal` after GL_LEQUAL works (rustc would otherwise suggest `Equal`).
#[allow(non_upper_case_globals)]
impl CompareFunc {
    /// GL_LEQUAL: the same value as [`CompareFunc::LessEqual`].
    pub const Lequal: Self = Self::LessEqual;
    /// GL_GEQUAL: the same value as [`CompareFunc::GreaterEqual`].
    pub const Gequal: Self = Self::GreaterEqual;
    /// GL_NOTEQUAL: the same value as [`CompareFunc::NotEqual`].
    pub const Notequal: Self = Self::NotEqual;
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
        /// GL_CONSTANT_COLOR (GL 1.4, glBlendColor).
        ConstantColor = gl::CONSTANT_COLOR,
        /// GL_ONE_MINUS_CONSTANT_COLOR.
        OneMinusConstantColor = gl::ONE_MINUS_CONSTANT_COLOR,
        /// GL_CONSTANT_ALPHA.
        ConstantAlpha = gl::CONSTANT_ALPHA,
        /// GL_ONE_MINUS_CONSTANT_ALPHA.
        OneMinusConstantAlpha = gl::ONE_MINUS_CONSTANT_ALPHA,
    }
}

impl BlendFactor {
    /// Whether the factor reads the blend constant (glBlendColor).
    pub const fn uses_constant(self) -> bool {
        matches!(
            self,
            Self::ConstantColor | Self::OneMinusConstantColor | Self::ConstantAlpha | Self::OneMinusConstantAlpha
        )
    }
}

gl_enum! {
    /// glBlendEquation modes (GL 1.4 / EXT_blend_minmax, EXT_blend_subtract).
    BlendEquation {
        /// GL_FUNC_ADD.
        Add = gl::FUNC_ADD,
        /// GL_FUNC_SUBTRACT: source minus destination.
        Subtract = gl::FUNC_SUBTRACT,
        /// GL_FUNC_REVERSE_SUBTRACT: destination minus source.
        ReverseSubtract = gl::FUNC_REVERSE_SUBTRACT,
        /// GL_MIN (factors ignored).
        Min = gl::MIN,
        /// GL_MAX (factors ignored).
        Max = gl::MAX,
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
    /// glProvokingVertex values (GL 3.2 / EXT_provoking_vertex).
    ProvokingConvention {
        /// GL_FIRST_VERTEX_CONVENTION.
        First = gl::FIRST_VERTEX_CONVENTION,
        /// GL_LAST_VERTEX_CONVENTION (GL's default).
        Last = gl::LAST_VERTEX_CONVENTION,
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
        /// GL_FLOAT (native-endian `f32` bytes, as [`crate::Gl`] takes all pixel data).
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

gl_enum! {
    /// glPolygonMode's rasterisation modes.
    PolygonMode {
        /// GL_POINT.
        Point = gl::POINT,
        /// GL_LINE.
        Line = gl::LINE,
        /// GL_FILL (GL's default).
        Fill = gl::FILL,
    }
}

gl_enum! {
    /// glColorMaterial's modes: which material colours follow the current colour.
    ColorMaterialMode {
        /// GL_AMBIENT.
        Ambient = gl::AMBIENT,
        /// GL_DIFFUSE.
        Diffuse = gl::DIFFUSE,
        /// GL_SPECULAR.
        Specular = gl::SPECULAR,
        /// GL_EMISSION.
        Emission = gl::EMISSION,
        /// GL_AMBIENT_AND_DIFFUSE (GL's default).
        AmbientAndDiffuse = gl::AMBIENT_AND_DIFFUSE,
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

// The token families of the remaining calls (client arrays, lists, hints, lighting
// parameters, pixel store, framebuffer objects, bit masks), kept apart for size.
mod arrays;
mod calls;
pub use arrays::*;
pub use calls::*;
// GL_COMBINE's functions, sources and operands.
mod texenv;
pub use texenv::*;
// glAccum's operations.
mod accum;
pub use accum::*;
// GL_TEXTURE_SWIZZLE_* values.
mod swizzle;
pub use swizzle::*;
mod pixel;
pub use pixel::*;
mod convolution;
pub use convolution::*;
// GL_ARB_imaging's targets and parameter names.
mod imaging;
pub use imaging::*;
