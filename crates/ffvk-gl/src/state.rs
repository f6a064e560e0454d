//! The fixed-function state a GL context keeps, with GL 2.1's initial values.

use glam::{Mat4, Vec4};

use crate::cmd::{RasterState, Vertex};
use crate::enums::{
    BlendFactor, ColorMaterialMode, CompareFunc, EnvMode, Face, FrontFace, MatrixMode, PolygonMode, PrimitiveMode,
    ShadeModel, TexGenMode,
};
use crate::matrix::{Stack, MODELVIEW_DEPTH, PROJECTION_DEPTH, TEXTURE_DEPTH};
use crate::pixels::PixelStore;
use crate::texture::TextureObject;

/// Texture units (GL_MAX_TEXTURE_UNITS).
pub const UNITS: usize = 8;
/// Lights (GL_MAX_LIGHTS).
pub const LIGHTS: usize = 8;
/// User clip planes (GL_MAX_CLIP_PLANES; llvmpipe's value).
pub const CLIP_PLANES: usize = 8;

/// One light source (GL 2.1 table 6.10 defaults).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    /// Ambient.
    pub ambient: Vec4,
    /// Diffuse.
    pub diffuse: Vec4,
    /// Specular.
    pub specular: Vec4,
    /// Position in eye space (transformed at specification time).
    pub position: Vec4,
    /// Spot direction in eye space.
    pub spot_direction: glam::Vec3,
    /// Spot exponent.
    pub spot_exponent: f32,
    /// Spot cutoff in degrees (180 = no spot).
    pub spot_cutoff: f32,
    /// Constant, linear, quadratic attenuation.
    pub attenuation: [f32; 3],
}

impl Light {
    /// Initial state of GL_LIGHTi.
    pub fn initial(i: usize) -> Self {
        let white = if i == 0 { Vec4::ONE } else { Vec4::new(0.0, 0.0, 0.0, 1.0) };
        Self {
            ambient: Vec4::new(0.0, 0.0, 0.0, 1.0),
            diffuse: white,
            specular: white,
            position: Vec4::new(0.0, 0.0, 1.0, 0.0),
            spot_direction: glam::Vec3::new(0.0, 0.0, -1.0),
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            attenuation: [1.0, 0.0, 0.0],
        }
    }
}

/// Material of one face.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// Ambient.
    pub ambient: Vec4,
    /// Diffuse.
    pub diffuse: Vec4,
    /// Specular.
    pub specular: Vec4,
    /// Emission.
    pub emission: Vec4,
    /// Shininess.
    pub shininess: f32,
    /// GL_COLOR_INDEXES (ambient, diffuse, specular indexes; stored for glGetMaterial).
    pub color_indexes: [f32; 3],
}

impl Default for Material {
    fn default() -> Self {
        Self {
            ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
            diffuse: Vec4::new(0.8, 0.8, 0.8, 1.0),
            specular: Vec4::new(0.0, 0.0, 0.0, 1.0),
            emission: Vec4::new(0.0, 0.0, 0.0, 1.0),
            shininess: 0.0,
            color_indexes: [0.0, 1.0, 1.0],
        }
    }
}

/// Lighting state.
#[derive(Clone, Debug, PartialEq)]
pub struct Lighting {
    /// GL_LIGHTING.
    pub enabled: bool,
    /// GL_LIGHTi enables.
    pub light_enabled: [bool; LIGHTS],
    /// Lights.
    pub lights: [Light; LIGHTS],
    /// Front and back material.
    pub material: [Material; 2],
    /// GL_LIGHT_MODEL_AMBIENT.
    pub model_ambient: Vec4,
    /// GL_LIGHT_MODEL_LOCAL_VIEWER.
    pub local_viewer: bool,
    /// GL_LIGHT_MODEL_TWO_SIDE.
    pub two_side: bool,
    /// GL_LIGHT_MODEL_COLOR_CONTROL is SEPARATE_SPECULAR_COLOR.
    pub separate_specular: bool,
    /// GL_COLOR_MATERIAL enabled.
    pub color_material: bool,
    /// glColorMaterial face and mode.
    pub color_material_face: Face,
    /// glColorMaterial mode.
    pub color_material_mode: ColorMaterialMode,
    /// GL_NORMALIZE.
    pub normalize: bool,
    /// GL_RESCALE_NORMAL.
    pub rescale_normal: bool,
}

impl Default for Lighting {
    fn default() -> Self {
        Self {
            enabled: false,
            light_enabled: [false; LIGHTS],
            lights: std::array::from_fn(Light::initial),
            material: [Material::default(); 2],
            model_ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
            local_viewer: false,
            two_side: false,
            separate_specular: false,
            color_material: false,
            color_material_face: Face::FrontAndBack,
            color_material_mode: ColorMaterialMode::AmbientAndDiffuse,
            normalize: false,
            rescale_normal: false,
        }
    }
}

/// Texgen state of one coordinate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexGenCoord {
    /// GL_TEXTURE_GEN_x enabled.
    pub enabled: bool,
    /// GL_TEXTURE_GEN_MODE.
    pub mode: TexGenMode,
    /// GL_OBJECT_PLANE.
    pub object_plane: Vec4,
    /// GL_EYE_PLANE, stored multiplied by the inverse modelview of specification time.
    pub eye_plane: Vec4,
}

/// One texture unit's server state.
#[derive(Clone, Debug, PartialEq)]
pub struct TexUnit {
    /// Name bound to TEXTURE_1D (0 = default object).
    pub bound_1d: u32,
    /// Name bound to TEXTURE_2D (0 = default object).
    pub bound_2d: u32,
    /// Name bound to TEXTURE_CUBE_MAP.
    pub bound_cube: u32,
    /// Name bound to TEXTURE_3D (0 = default object).
    pub bound_3d: u32,
    /// GL_TEXTURE_3D enabled.
    pub enabled_3d: bool,
    /// Name bound to TEXTURE_RECTANGLE (0 = default object).
    pub bound_rect: u32,
    /// The sampler object bound with glBindSampler (0 = none: the texture's own state).
    pub sampler: u32,
    /// GL_TEXTURE_RECTANGLE enabled.
    pub enabled_rect: bool,
    /// GL_TEXTURE_1D enabled.
    pub enabled_1d: bool,
    /// GL_TEXTURE_2D enabled.
    pub enabled_2d: bool,
    /// GL_TEXTURE_CUBE_MAP enabled.
    pub enabled_cube: bool,
    /// GL_TEXTURE_ENV_MODE.
    pub env_mode: EnvMode,
    /// GL_TEXTURE_ENV_COLOR.
    pub env_color: [f32; 4],
    /// GL_TEXTURE_LOD_BIAS of TEXTURE_FILTER_CONTROL.
    pub lod_bias: f32,
    /// GL_COMBINE's functions, sources, operands and scales.
    pub combine: crate::combine::Combine,
    /// s, t, r, q.
    pub texgen: [TexGenCoord; 4],
}

impl Default for TexUnit {
    fn default() -> Self {
        let coord = |i: usize| TexGenCoord {
            enabled: false,
            mode: TexGenMode::EyeLinear,
            object_plane: match i {
                0 => Vec4::X,
                1 => Vec4::Y,
                _ => Vec4::ZERO,
            },
            eye_plane: match i {
                0 => Vec4::X,
                1 => Vec4::Y,
                _ => Vec4::ZERO,
            },
        };
        Self {
            bound_1d: 0,
            bound_2d: 0,
            bound_cube: 0,
            bound_3d: 0,
            enabled_3d: false,
            bound_rect: 0,
            sampler: 0,
            enabled_rect: false,
            enabled_1d: false,
            enabled_2d: false,
            enabled_cube: false,
            env_mode: EnvMode::Modulate,
            env_color: [0.0; 4],
            lod_bias: 0.0,
            combine: crate::combine::Combine::default(),
            texgen: std::array::from_fn(coord),
        }
    }
}

/// Matrix stacks and the current mode.
#[derive(Clone, Debug)]
pub struct Transform {
    /// GL_MATRIX_MODE.
    pub mode: MatrixMode,
    /// Modelview stack.
    pub modelview: Stack,
    /// Projection stack.
    pub projection: Stack,
    /// Texture stacks per unit.
    pub texture: [Stack; UNITS],
    /// glViewport.
    pub viewport: [i32; 4],
    /// glDepthRange.
    pub depth_range: [f32; 2],
}

impl Transform {
    /// Initial state for a framebuffer of `w`×`h`.
    pub fn new(w: i32, h: i32) -> Self {
        Self {
            mode: MatrixMode::Modelview,
            modelview: Stack::new(MODELVIEW_DEPTH),
            projection: Stack::new(PROJECTION_DEPTH),
            texture: std::array::from_fn(|_| Stack::new(TEXTURE_DEPTH)),
            viewport: [0, 0, w, h],
            depth_range: [0.0, 1.0],
        }
    }
}

/// Per-fragment and framebuffer state.
#[derive(Clone, Debug, PartialEq)]
pub struct Raster {
    /// Pipeline-baked state.
    pub fixed: RasterState,
    /// glHint values other than FOG_HINT (which lives with the fog state): no effect on
    /// ffvk's rendering, kept for glGet and GL_HINT_BIT.
    pub hints: crate::raster::Hints,
    /// GL_DEPTH_TEST etc. are folded into `fixed`; GL_BLEND's factors are kept here.
    pub blend_enabled: bool,
    /// glBlendFunc.
    pub blend_func: (BlendFactor, BlendFactor),
    /// GL_CULL_FACE.
    pub cull_enabled: bool,
    /// glCullFace.
    pub cull_face: Face,
    /// GL_ALPHA_TEST.
    pub alpha_test: bool,
    /// glAlphaFunc.
    pub alpha_func: CompareFunc,
    /// Alpha reference (clamped to [0,1]).
    pub alpha_ref: f32,
    /// GL_SCISSOR_TEST.
    pub scissor_test: bool,
    /// glScissor.
    pub scissor: [i32; 4],
    /// glShadeModel.
    pub shade_model: ShadeModel,
    /// glClearColor (clamped).
    pub clear_color: [f32; 4],
    /// glClearDepth (clamped).
    pub clear_depth: f32,
    /// glPointSize.
    pub point_size: f32,
    /// glLineWidth.
    pub line_width: f32,
    /// Line stipple and smoothing.
    pub lines: crate::lines::LineState,
    /// Point parameters, sprites and smoothing.
    pub points: crate::points::PointState,
    /// Polygon stipple.
    pub stipple: crate::stipple::StippleState,
    /// GL_POLYGON_SMOOTH. Polygons are rasterised as llvmpipe (the reference) does with it
    /// on: a fragment's coverage is 1 where its centre is inside the polygon and there is
    /// no fragment elsewhere, the single-sample coverage of the aliased rule (GL 2.1 §3.5.6
    /// leaves the coverage computation to the implementation; docs/PORTING.md).
    pub polygon_smooth: bool,
    /// GL_TEXTURE_CUBE_MAP_SEAMLESS.
    pub cube_seamless: bool,
    /// glFog* and GL_FOG.
    pub fog: crate::fog::Fog,
    /// GL_COLOR_SUM (GL 2.1 §3.9; the attribute stack saves it with the capabilities).
    pub color_sum: bool,
    /// Separate blend factors, equations, constant colour, polygon offset.
    pub blend_ext: crate::blend::BlendExt,
    /// Capabilities ffvk stores but does not act on (see `caps.rs`).
    pub caps: crate::caps::StoredCaps,
    /// Stencil test and clear value.
    pub stencil: crate::stencil::Stencil,
    /// User clip planes (transform group; kept here to travel with the attrib snapshot).
    pub clip: crate::clip::ClipPlanes,
    /// Evaluators (`eval.rs`).
    pub eval: crate::eval::Eval,
    /// Logic op and draw/read buffers.
    pub buffers: crate::drawbuf::Buffers,
    /// Colour-index clear value and write mask (state only in RGBA mode).
    pub index: crate::index::IndexState,
    /// glSampleCoverage (state only: no multisample buffers).
    pub coverage: crate::drawbufs::SampleCoverage,
    /// glClearAccum (ACCUM_BUFFER_BIT).
    pub accum: crate::accum::AccumState,
    /// Pixel transfer, zoom and maps.
    pub pixel: crate::pixelmap::PixelPath,
    /// GL_ARB_imaging's colour tables, colour matrix, histogram and minmax (`imaging/`).
    pub imaging: crate::imaging::Imaging,
}

impl Raster {
    /// Initial state for a framebuffer of `w`×`h`.
    pub fn new(w: i32, h: i32) -> Self {
        Self {
            hints: crate::raster::Hints::default(),
            fixed: RasterState {
                depth_test: false,
                depth_func: CompareFunc::Less,
                depth_mask: true,
                blend: None,
                cull: None,
                front_face: FrontFace::Ccw,
                color_mask: [true; 4],
                polygon_mode: [PolygonMode::Fill; 2],
                depth_bias: None,
                stencil: None,
                logic_op: None,
                line_stipple: false,
                line_smooth: false,
                provoking_first: false,
            },
            blend_enabled: false,
            blend_func: (BlendFactor::One, BlendFactor::Zero),
            cull_enabled: false,
            cull_face: Face::Back,
            alpha_test: false,
            alpha_func: CompareFunc::Always,
            alpha_ref: 0.0,
            scissor_test: false,
            scissor: [0, 0, w, h],
            shade_model: ShadeModel::Smooth,
            clear_color: [0.0; 4],
            clear_depth: 1.0,
            point_size: 1.0,
            line_width: 1.0,
            lines: crate::lines::LineState::default(),
            points: crate::points::PointState::default(),
            stipple: crate::stipple::StippleState::default(),
            polygon_smooth: false,
            cube_seamless: false,
            fog: crate::fog::Fog::default(),
            color_sum: false,
            blend_ext: crate::blend::BlendExt::default(),
            caps: crate::caps::StoredCaps::default(),
            stencil: crate::stencil::Stencil::default(),
            clip: crate::clip::ClipPlanes::default(),
            eval: crate::eval::Eval::default(),
            buffers: crate::drawbuf::Buffers::default(),
            index: crate::index::IndexState::default(),
            coverage: crate::drawbufs::SampleCoverage::default(),
            accum: crate::accum::AccumState::default(),
            pixel: crate::pixelmap::PixelPath::default(),
            imaging: crate::imaging::Imaging::default(),
        }
    }
}

/// One vertex array: a copy of client memory made at the pointer call (see
/// [`crate::api`]), or an offset into the buffer object bound to GL_ARRAY_BUFFER at the
/// pointer call (its `*_ARRAY_BUFFER_BINDING`), read at draw time.
#[derive(Clone, Debug, PartialEq)]
pub struct ClientArray {
    /// Enabled with glEnableClientState.
    pub enabled: bool,
    /// Components per element (`*_ARRAY_SIZE`).
    pub size: usize,
    /// Component type (`*_ARRAY_TYPE`).
    pub ty: crate::enums::ArrayType,
    /// Stride in bytes as given (`*_ARRAY_STRIDE`; 0 = tightly packed).
    pub stride: usize,
    /// Integer components map to [0, 1] / [-1, 1] (normals and colours, GL 2.1 §2.8).
    pub normalized: bool,
    /// The copied client bytes (when `buffer` is 0).
    pub client: Vec<u8>,
    /// `*_ARRAY_BUFFER_BINDING`: the buffer the pointer is an offset into (0 = client).
    pub buffer: u32,
    /// Byte offset into `buffer`.
    pub offset: usize,
}

impl Default for ClientArray {
    fn default() -> Self {
        // GL's initial size and type (table 6.6).
        Self {
            enabled: false,
            size: 4,
            ty: crate::enums::ArrayType::Float,
            stride: 0,
            normalized: false,
            client: Vec::new(),
            buffer: 0,
            offset: 0,
        }
    }
}

impl ClientArray {
    /// Element `i` as up to 4 floats over `default`, or None past the end of its data
    /// (or when its buffer has no store).
    pub(crate) fn get(&self, i: usize, default: [f32; 4], buffers: &crate::buffers::Buffers) -> Option<[f32; 4]> {
        let tb = self.ty.bytes();
        let elem = self.size * tb;
        let stride = if self.stride == 0 { elem } else { self.stride };
        let (src, base) =
            if self.buffer == 0 { (self.client.as_slice(), 0) } else { (buffers.data(self.buffer)?, self.offset) };
        let at = i.checked_mul(stride)?.checked_add(base)?;
        let s = src.get(at..at.checked_add(elem)?)?;
        let mut out = default;
        for (o, b) in out.iter_mut().zip(s.chunks_exact(tb)) {
            *o = self.ty.decode(b, self.normalized);
        }
        Some(out)
    }

    /// Forgets buffer `name` (deleted): GL resets the array's binding to 0.
    pub(crate) fn unbind_buffer(&mut self, name: u32) {
        if self.buffer == name {
            self.buffer = 0;
            self.client.clear();
        }
    }
}

/// Client-side vertex-array state.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ClientState {
    /// GL_VERTEX_ARRAY.
    pub vertex: ClientArray,
    /// GL_NORMAL_ARRAY.
    pub normal: ClientArray,
    /// GL_COLOR_ARRAY.
    pub color: ClientArray,
    /// GL_TEXTURE_COORD_ARRAY per unit.
    pub tex: [ClientArray; UNITS],
    /// glClientActiveTexture index.
    pub active: usize,
    /// GL_INDEX_ARRAY (state only in RGBA mode: see `index.rs`).
    pub index: ClientArray,
    /// GL_SECONDARY_COLOR_ARRAY and GL_FOG_COORDINATE_ARRAY (GL 1.4, `seccolor.rs`).
    pub extra: crate::seccolor::ExtraArrays,
}

impl ClientState {
    /// Calls `f` on every array.
    pub(crate) fn for_each_array(&mut self, mut f: impl FnMut(&mut ClientArray)) {
        let extra = [&mut self.extra.secondary, &mut self.extra.fog, &mut self.extra.edge];
        for a in [&mut self.vertex, &mut self.normal, &mut self.color, &mut self.index]
            .into_iter()
            .chain(self.tex.iter_mut())
            .chain(extra)
        {
            f(a)
        }
    }
}

/// The current vertex attributes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Current {
    /// Colour.
    pub color: [f32; 4],
    /// Normal.
    pub normal: [f32; 3],
    /// Texture coordinates per unit.
    pub tex: [[f32; 4]; UNITS],
    /// glEdgeFlag (state only: see `edges.rs`).
    pub edge_flag: bool,
    /// GL_CURRENT_INDEX (state only in RGBA mode: see `index.rs`).
    pub index: f32,
    /// CURRENT_SECONDARY_COLOR (GL 1.4; alpha is 1, the colour sum reads RGB only).
    pub secondary: [f32; 4],
    /// CURRENT_FOG_COORDINATE (GL 1.4).
    pub fog_coord: f32,
}

impl Default for Current {
    fn default() -> Self {
        Self {
            color: [1.0; 4],
            normal: [0.0, 0.0, 1.0],
            tex: [[0.0, 0.0, 0.0, 1.0]; UNITS],
            edge_flag: true,
            index: 1.0,
            secondary: [0.0, 0.0, 0.0, 1.0],
            fog_coord: 0.0,
        }
    }
}

/// Texture objects and unit bindings.
#[derive(Clone, Debug, Default)]
pub struct Textures {
    /// Named objects; name 0 holds the default 2D object (GL's name 0 is never a program's).
    pub objects: crate::names::NameMap<TextureObject>,
    /// The default cube-map object (bound as name 0): kept outside `objects` so that every
    /// name a program may use, 2^32 - 1 included, stays free for it.
    pub default_cube: Option<TextureObject>,
    /// The default 1D object (bound as name 0), outside `objects` as the cube map's.
    pub default_1d: Option<TextureObject>,
    /// The default 3D object (bound as name 0), outside `objects` as the cube map's.
    pub default_3d: Option<TextureObject>,
    /// The default rectangle object (bound as name 0), outside `objects` as the cube map's.
    pub default_rect: Option<TextureObject>,
    /// UNPACK/PACK_IMAGE_HEIGHT and _SKIP_IMAGES (3D images).
    pub images: crate::tex3d::ImageStore,
    /// Units.
    pub units: [TexUnit; UNITS],
    /// glActiveTexture index (below `imageunits::COMBINED_UNITS`; from `UNITS` on, an image
    /// unit without fixed-function state).
    pub active: usize,
    /// The image units beyond the fixed-function ones (`imageunits.rs`).
    pub extra: crate::imageunits::ExtraUnits,
    /// Next backend id.
    pub next_id: u64,
    /// Next name glGenTextures hands out.
    pub next_name: u32,
    /// Pixel unpack state.
    pub unpack: PixelStore,
    /// Pixel pack state.
    pub pack: PixelStore,
    /// Proxy texture levels (PROXY_TEXTURE_2D, PROXY_TEXTURE_CUBE_MAP).
    pub proxy: crate::proxy::ProxyLevels,
    /// Sampler objects (`samplers.rs`).
    pub(crate) samplers: crate::samplers::Samplers,
}

/// Immediate-mode state between glBegin and glEnd.
#[derive(Clone, Debug, Default)]
pub struct Immediate {
    /// glBegin mode while inside Begin/End.
    pub mode: Option<PrimitiveMode>,
    /// Vertices of the current primitive.
    pub vertices: Vec<Vertex>,
    /// glMaterial calls of the current primitive, each with the index of the vertex it
    /// precedes (`matdraw.rs`).
    pub(crate) materials: Vec<crate::matdraw::MaterialChange>,
    /// The materials at the primitive's first glMaterial (before it applied).
    pub(crate) material_start: [Material; 2],
}

/// glRasterPos state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RasterPos {
    /// Window position.
    pub window: [f32; 3],
    /// Valid.
    pub valid: bool,
    /// Clip w of the raster position (the fourth value of CURRENT_RASTER_POSITION).
    pub w: f32,
    /// GL_CURRENT_RASTER_COLOR (the current colour at glRasterPos/glWindowPos).
    pub color: [f32; 4],
    /// GL_CURRENT_RASTER_TEXTURE_COORDS per unit (after the texture matrix).
    pub tex: [[f32; 4]; UNITS],
    /// GL_CURRENT_RASTER_DISTANCE (eye distance; fog of pixel fragments).
    pub distance: f32,
}

impl Default for RasterPos {
    fn default() -> Self {
        Self {
            window: [0.0; 3],
            valid: true,
            w: 1.0,
            color: [1.0; 4],
            tex: [[0.0, 0.0, 0.0, 1.0]; UNITS],
            distance: 0.0,
        }
    }
}

/// Identity check used to keep texture matrices out of the key when they do nothing.
pub fn is_identity(m: &Mat4) -> bool {
    *m == Mat4::IDENTITY
}
