//! The frame command list: GL work recorded with its values captured, translated to
//! Vulkan by a backend at flush points (read-back, finish, swap, a needed copy).
//!
//! Draws share an `Arc<DrawState>` while no state changes, so a backend can batch runs of
//! draws with equal state by pointer comparison.

use std::sync::Arc;

use bytemuck::{Pod, Zeroable};

use crate::enums::{ColorMaterialMode, CompareFunc, EnvMode, Face, FrontFace, PolygonMode, TexGenMode};
use crate::pixels::BaseFormat;
use crate::state::UNITS;
use crate::texture::{Completeness, TexParams, TexTarget};

/// The one vertex format every draw uses (interleaved, 192 bytes).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct Vertex {
    /// Object-space position.
    pub position: [f32; 4],
    /// Normal.
    pub normal: [f32; 3],
    /// Primary colour.
    pub color: [f32; 4],
    /// Texture coordinates per unit.
    pub tex: [[f32; 4]; UNITS],
    /// Secondary colour (RGB; GL 1.4 colour sum).
    pub secondary: [f32; 3],
    /// Fog coordinate (GL 1.4, read when FOG_COORDINATE_SOURCE is FOG_COORDINATE).
    pub fog_coord: f32,
    /// glEdgeFlag (1: the edge starting here is a boundary edge); read on the CPU by the
    /// polygon-mode outlines (`edges.rs`), never by a shader.
    pub edge_flag: u32,
}

/// Per-draw uniform values, laid out exactly as `glsl/common.glsl`'s std140 block.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct DrawUniforms {
    /// Projection × modelview.
    pub mvp: [f32; 16],
    /// Modelview.
    pub modelview: [f32; 16],
    /// Inverse transpose of the modelview.
    pub normal_matrix: [f32; 16],
    /// Texture matrices.
    pub texmat: [[f32; 16]; UNITS],
    /// Object planes [unit*4+coord].
    pub obj_plane: [[f32; 4]; UNITS * 4],
    /// Eye planes (pre-transformed).
    pub eye_plane: [[f32; 4]; UNITS * 4],
    /// Light ambient.
    pub light_ambient: [[f32; 4]; 8],
    /// Light diffuse.
    pub light_diffuse: [[f32; 4]; 8],
    /// Light specular.
    pub light_specular: [[f32; 4]; 8],
    /// Light position (eye space).
    pub light_position: [[f32; 4]; 8],
    /// Spot direction (eye) and cos(cutoff) (−2 for 180°).
    pub light_spot: [[f32; 4]; 8],
    /// Attenuation k0, k1, k2 and spot exponent.
    pub light_atten: [[f32; 4]; 8],
    /// Material emission front/back.
    pub mat_emission: [[f32; 4]; 2],
    /// Material ambient.
    pub mat_ambient: [[f32; 4]; 2],
    /// Material diffuse.
    pub mat_diffuse: [[f32; 4]; 2],
    /// Material specular.
    pub mat_specular: [[f32; 4]; 2],
    /// Shininess front (x) and back (y).
    pub mat_shininess: [f32; 4],
    /// Light-model ambient.
    pub scene_ambient: [f32; 4],
    /// Layered cube capture: projection × face view per cube face (instance = layer).
    pub face_vp: [[f32; 16]; 6],
    /// Paraboloid capture: near, far distance.
    pub dp: [f32; 4],
    /// User clip planes in eye space (GL_CLIP_PLANE0..5).
    pub clip_plane: [[f32; 4]; crate::clip::MAX_CLIP_PLANES],
    /// GL_POINT_DISTANCE_ATTENUATION (a, b, c, unused).
    pub point_atten: [f32; 4],
    /// Point size clamp (min, max) and unused.
    pub point_clamp: [f32; 4],
    /// The viewport (x, y, width, height), for snapping aliased points to GL's centres.
    pub viewport: [f32; 4],
    /// Unused (x), rescale-normal factor (y), point size (z).
    pub misc: [f32; 4],
    // From here to the end: the fragment stage's block (`DrawFragment` in common.glsl),
    // pushed on its own: see [`FRAGMENT_UNIFORMS_OFFSET`].
    /// TEXTURE_ENV_COLOR per unit.
    pub env_color: [[f32; 4]; UNITS],
    /// GL_FOG_COLOR (clamped).
    pub fog_color: [f32; 4],
    /// Fog density, start, end and 1 / (end − start).
    pub fog_params: [f32; 4],
    /// Alpha-test reference (x; the rest unused).
    pub alpha_ref: [f32; 4],
    /// Polycube units: `[2 * unit]` = (index origin, tile), `[2 * unit + 1]` = (dims, gutter).
    pub polycube: [[f32; 4]; UNITS * 2],
    /// Polygon stipple rows: row y is word y % 4 of vector y / 4 (bit x: drawn).
    pub stipple: [[u32; 4]; 8],
    /// The key fields the general (uber) shader variant reads at run time; zero here,
    /// filled by the renderer only for draws it draws with that variant
    /// (`ffvk_shadergen::uber_words`).
    pub uber: [[u32; 4]; 5],
}

/// Byte offset in [`DrawUniforms`] of the fields the fragment stage reads (`env_color` to
/// the end: texture-environment colours, fog, the alpha reference, polycube, stipple, the
/// general variant's words). The renderer binds them as a block of their own, so a draw
/// whose matrices, lights or material changed leaves the fragment stage's constants equal
/// (lavapipe copies a fragment stage's changed constants, and with them its whole ≈ 30 KB
/// rasteriser state, per draw).
pub const FRAGMENT_UNIFORMS_OFFSET: usize = std::mem::offset_of!(DrawUniforms, env_color);

/// Primitive class after GL primitive assembly (quads, strips, fans, loops and polygons
/// are decomposed on the CPU with GL's provoking vertex kept last).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Prim {
    /// Triangle list.
    Triangles,
    /// Line list.
    Lines,
    /// One line strip per draw (stippled strips and loops, whose pattern runs on across
    /// segments); never merged with the next draw.
    LineStrip,
    /// Point list.
    Points,
}

/// Which hemisphere a paraboloid capture renders.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Paraboloid {
    /// The front map (directions z ≤ 0).
    Front,
    /// The back map.
    Back,
}

/// Fixed raster state of a draw (everything a pipeline bakes in).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct RasterState {
    /// GL_DEPTH_TEST.
    pub depth_test: bool,
    /// glDepthFunc.
    pub depth_func: CompareFunc,
    /// glDepthMask.
    pub depth_mask: bool,
    /// Blend factors, equations and constant when GL_BLEND is on.
    pub blend: Option<crate::blend::Blend>,
    /// glCullFace when GL_CULL_FACE is on.
    pub cull: Option<Face>,
    /// glFrontFace.
    pub front_face: FrontFace,
    /// glColorMask.
    pub color_mask: [bool; 4],
    /// glPolygonMode for front and back.
    pub polygon_mode: [PolygonMode; 2],
    /// glPolygonOffset (units, factor as `f32` bits) when enabled for the drawn mode.
    pub depth_bias: Option<[u32; 2]>,
    /// Stencil functions and operations (front, back) when GL_STENCIL_TEST is on and the
    /// target has a stencil buffer; masks and reference are in [`DrawState::stencil_dynamic`].
    pub stencil: Option<StencilOpState>,
    /// glLogicOp when GL_COLOR_LOGIC_OP is on (it replaces blending).
    pub logic_op: Option<crate::enums::LogicOp>,
    /// GL_LINE_STIPPLE (factor and pattern are dynamic: [`DrawState::line_stipple`]).
    pub line_stipple: bool,
    /// GL_LINE_SMOOTH.
    pub line_smooth: bool,
    /// glProvokingVertex(GL_FIRST_VERTEX_CONVENTION): the pipeline takes flat attributes
    /// from each primitive's first vertex (assembly puts GL's provoking vertex there).
    pub provoking_first: bool,
}

/// One face's stencil function and operations as a pipeline bakes them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct StencilFace {
    /// Comparison.
    pub func: CompareFunc,
    /// Operation when the stencil test fails.
    pub fail: crate::enums::StencilOp,
    /// Operation when it passes and the depth test fails.
    pub depth_fail: crate::enums::StencilOp,
    /// Operation when both pass.
    pub pass: crate::enums::StencilOp,
}

/// Front and back stencil state.
pub type StencilOpState = [StencilFace; 2];

/// One texture unit as a draw sees it, after target precedence and completeness.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoundUnit {
    /// Backend texture identity.
    pub id: u64,
    /// Target sampled.
    pub target: TexTarget,
    /// Levels sampled and base format.
    pub levels: Completeness,
    /// Texture parameters.
    pub params: TexParams,
    /// GL_TEXTURE_ENV_MODE.
    pub env_mode: EnvMode,
    /// The combiner when `env_mode` is GL_COMBINE.
    pub combine: Option<crate::combine::CombineKey>,
    /// Texgen mode per coordinate where enabled.
    pub texgen: [Option<TexGenMode>; 4],
    /// The unit's texture matrix is not the identity.
    pub texmat: bool,
    /// Unit LOD bias (TEXTURE_FILTER_CONTROL).
    pub unit_lod_bias: f32,
    /// GL_TEXTURE_CUBE_MAP_SEAMLESS.
    pub seamless: bool,
    /// A 2D texture with ffvk's polycube index: sampled through the polycube look-up.
    pub polycube: Option<crate::polycube::PolycubeParams>,
}

/// Lighting shape of a draw.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct LightingShape {
    /// GL_LIGHTING.
    pub enabled: bool,
    /// Enabled lights.
    pub mask: u8,
    /// Two-sided.
    pub two_side: bool,
    /// Local viewer.
    pub local_viewer: bool,
    /// Separate specular colour.
    pub separate_specular: bool,
    /// GL_COLOR_MATERIAL (face, mode) when enabled.
    pub color_material: Option<(Face, ColorMaterialMode)>,
}

/// Everything a draw needs, captured at draw time.
#[derive(Clone, Debug, PartialEq)]
pub struct DrawState {
    /// Uniform values.
    pub uniforms: DrawUniforms,
    /// Units.
    pub units: [Option<BoundUnit>; UNITS],
    /// Lighting.
    pub lighting: LightingShape,
    /// GL_NORMALIZE.
    pub normalize: bool,
    /// GL_RESCALE_NORMAL.
    pub rescale_normal: bool,
    /// Alpha-test function when GL_ALPHA_TEST is on.
    pub alpha_func: Option<CompareFunc>,
    /// SHADE_MODEL FLAT.
    pub flat: bool,
    /// Raster state.
    pub raster: RasterState,
    /// glViewport.
    pub viewport: [i32; 4],
    /// glDepthRange.
    pub depth_range: [f32; 2],
    /// Scissor rectangle when GL_SCISSOR_TEST is on.
    pub scissor: Option<[i32; 4]>,
    /// Drawn into all six faces of a layered cube capture (instanced ×6).
    pub layered: bool,
    /// Of a layered capture, the one face drawn into (its instance only): primitives the
    /// CPU built for that face's projection (`capture::each_face`).
    pub capture_face: Option<u32>,
    /// Paraboloid capture of one hemisphere.
    pub paraboloid: Option<Paraboloid>,
    /// ffvk's direct dual-paraboloid look-up (units 0 and 1 hold the front and back maps).
    pub dp_direct: bool,
    /// GL_FOG_MODE when GL_FOG is on.
    pub fog: Option<crate::enums::FogMode>,
    /// GL_FOG on with FOG_COORDINATE_SOURCE = FOG_COORDINATE: the vertex's fog coordinate
    /// is the fog distance.
    pub fog_coord: bool,
    /// GL_FOG_DISTANCE_MODE_NV (read when the fog distance is FRAGMENT_DEPTH's).
    pub fog_distance: crate::enums::FogDistanceMode,
    /// GL_COLOR_SUM with lighting off: the vertex's secondary colour is added (GL 2.1
    /// §3.9; lit, the sum always applies to the separate specular colour).
    pub color_sum: bool,
    /// Stencil compare mask, write mask and reference (clamped) for front and back:
    /// dynamic state, so changing them creates no pipeline.
    pub stencil_dynamic: [[u32; 3]; 2],
    /// Enabled user clip planes (bit i = GL_CLIP_PLANEi); the planes are in the uniforms.
    pub clip_planes: u8,
    /// Line width rasterised (dynamic state: changing it creates no pipeline).
    pub line_width: f32,
    /// glLineStipple factor and pattern (dynamic state).
    pub line_stipple: (u32, u16),
    /// GL_POINT_SPRITE on: (units with GL_COORD_REPLACE, origin is GL_LOWER_LEFT).
    pub point_sprite: Option<(u8, bool)>,
    /// Point distance attenuation is not GL's initial (1, 0, 0).
    pub point_atten: bool,
    /// GL_POINT_SMOOTH without GL_POINT_SPRITE (a sprite is never smoothed, GL 2.1 §3.4).
    pub point_smooth: bool,
    /// GL_POLYGON_STIPPLE.
    pub polygon_stipple: bool,
    /// The colour buffer keeps its one colour component replicated (a 16-bit LUMINANCE or
    /// LUMINANCE_ALPHA attachment, `fbowide.rs`): red is written to green and blue too.
    pub replicate_red: bool,
}

impl DrawState {
    /// The instances a draw with this state makes: (first, count) — the six faces of a
    /// layered capture, one of them, or the one instance of any other draw.
    pub fn instances(&self) -> (u32, u32) {
        match (self.layered, self.capture_face) {
            (true, Some(face)) => (face, 1),
            (true, None) => (0, 6),
            (false, _) => (0, 1),
        }
    }
}

/// Where draws, clears, copies and reads go.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum RenderTarget {
    /// The default framebuffer.
    #[default]
    Default,
    /// A framebuffer object's attachments.
    Fbo {
        /// Colour texture: (id, face, level, size).
        color: Option<(u64, u32, u32, (u32, u32))>,
        /// Colour renderbuffer: (id, size).
        color_rb: Option<(u64, (u32, u32))>,
        /// Depth-stencil renderbuffer or depth texture: (id, size).
        depth: Option<(u64, (u32, u32))>,
        /// Level of `depth` (a depth texture's attached level; 0 for a renderbuffer).
        depth_level: u32,
        /// Layer of `depth`: a depth cube map's attached face (0 otherwise).
        depth_layer: u32,
        /// Which of its aspects are attached: depth, stencil.
        aspects: [bool; 2],
    },
    /// Level 0 of a 2D texture as a paraboloid map (ffvk's paraboloid capture).
    Paraboloid {
        /// Texture id.
        id: u64,
        /// Map size.
        size: u32,
    },
    /// All six faces of a cube texture level at once (ffvk's layered capture).
    LayeredCube {
        /// Texture id.
        id: u64,
        /// Level.
        level: u32,
        /// Face size.
        size: u32,
    },
}

/// The default framebuffer's buffers in use (GL 2.1 §4.2.1; ffvk's is double-buffered,
/// mono): draws go to `front` and/or `back` (neither: glDrawBuffer(NONE), no colour is
/// written anyway), reads come from the front buffer when `read_front`, else the back.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DefaultBuffers {
    /// Draws write the front buffer.
    pub front: bool,
    /// Draws write the back buffer.
    pub back: bool,
    /// Reads (glReadPixels, glCopyPixels, glCopyTexImage, glAccum's LOAD/ACCUM) come from
    /// the front buffer.
    pub read_front: bool,
}

impl Default for DefaultBuffers {
    /// GL's initial choice on a double-buffered framebuffer: BACK for both.
    fn default() -> Self {
        Self { front: false, back: true, read_front: false }
    }
}

/// How a texture's image chain is stored, chosen by its first level's internal format
/// ([`crate::texture::TextureObject::chain_storage`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ChainStorage {
    /// RGBA8, the base format expanded (`pixels.rs`).
    #[default]
    Rgba8,
    /// RGBA16 unsigned normalised (`wide.rs`): uploads and read-backs carry 8 bytes a texel.
    Rgba16,
    /// GL 2.1's sRGB formats (`srgb.rs`): RGBA8 bytes as [`Self::Rgba8`] (the base format
    /// expanded, stored encoded and copied, attached and read back as they are), sampled
    /// decoded to linear.
    Srgb8,
    /// A depth texture's chain in the depth-stencil format the pipelines render with:
    /// sampled as its depth (at full precision), attachable as an FBO's depth/stencil
    /// buffer.
    DepthStencil,
    /// A DEPTH_COMPONENT32 / DEPTH_COMPONENT32F chain: 32-bit float depth (D32_SFLOAT)
    /// where the backend has it ([`crate::Backend::depth32`]), else as `DepthStencil`.
    /// Sampled and attached as that one; pipelines rendering into it are keyed by its
    /// format.
    Depth32,
    /// A DEPTH32F_STENCIL8 chain: 32-bit float depth and 8-bit stencil
    /// (D32_SFLOAT_S8_UINT) where the backend has it ([`crate::Backend::depth32_stencil`]),
    /// else as `DepthStencil`.
    Depth32Stencil,
}

/// A recorded command.
#[derive(Clone, Debug)]
pub enum Cmd {
    /// glClear, with the state that affects it.
    Clear {
        /// Colour value when COLOR_BUFFER_BIT.
        color: Option<[f32; 4]>,
        /// Depth value when DEPTH_BUFFER_BIT (and the depth mask is on).
        depth: Option<f32>,
        /// Stencil value when STENCIL_BUFFER_BIT under a full write mask (partial masks
        /// are drawn, see `stencil.rs`).
        stencil: Option<u32>,
        /// Scissor rectangle when the scissor test is on.
        scissor: Option<[i32; 4]>,
        /// Colour mask.
        color_mask: [bool; 4],
    },
    /// A draw of `count` vertices from the list's vertex array.
    Draw {
        /// Primitive class.
        prim: Prim,
        /// First vertex in [`CommandList::vertices`].
        first: u32,
        /// Vertex count.
        count: u32,
        /// State.
        state: Arc<DrawState>,
    },
    /// (Re)allocates a texture's image chain anchored at level-0 size `size`.
    TexAlloc {
        /// Texture.
        id: u64,
        /// Kind.
        target: TexTarget,
        /// Level-0 size.
        size: (u32, u32),
        /// Level-0 depth (a 3D texture's; 1 otherwise).
        depth: u32,
        /// How the chain is stored (by its first level's internal format).
        storage: ChainStorage,
    },
    /// Uploads RGBA8 storage texels (rows bottom-first) into a region of one level (RGBA16,
    /// four little-endian u16 a texel, for a level of a 16-bit format, `wide.rs`; the
    /// backend converts texels of the other width to its chain's); into a depth-stencil
    /// chain, one little-endian f32 depth value per texel.
    TexUpload {
        /// Texture.
        id: u64,
        /// Face (0 for 2D; the z slice of a 3D texture).
        face: u32,
        /// Level.
        level: u32,
        /// Offset of the region.
        offset: (u32, u32),
        /// Size of the region.
        size: (u32, u32),
        /// Texels.
        data: Vec<u8>,
    },
    /// Uploads stencil indices (one byte a texel, rows bottom-first) into a region of one
    /// level of a depth-stencil chain's stencil aspect: the stencil half of DEPTH_STENCIL
    /// texture data (glTexImage/glTexSubImage/glCopyTexImage; the depth half is a
    /// [`Cmd::TexUpload`]). A chain without a stencil aspect ignores it.
    StencilUpload {
        /// Texture.
        id: u64,
        /// Face (0 for 2D).
        face: u32,
        /// Level.
        level: u32,
        /// Offset of the region.
        offset: (u32, u32),
        /// Size of the region.
        size: (u32, u32),
        /// Stencil indices.
        data: Vec<u8>,
    },
    /// glCopyTex(Sub)Image2D from the framebuffer.
    CopyTex {
        /// Texture.
        id: u64,
        /// Face.
        face: u32,
        /// Level.
        level: u32,
        /// Destination offset.
        offset: (u32, u32),
        /// Source rectangle x, y, w, h (GL window coordinates, already clipped).
        src: [i32; 4],
        /// Base format of the destination (governs which channels survive).
        base: BaseFormat,
    },
    /// Regenerates levels base+1..=last from the base level (GPU blit chain).
    GenerateMipmap {
        /// Texture.
        id: u64,
        /// Base level.
        base: u32,
        /// Last level.
        last: u32,
        /// An sRGB chain whose texels are averaged decoded (linear) and encoded again, as
        /// llvmpipe generates SRGB8/SRGB8_ALPHA8 levels; false averages the stored values
        /// (every other chain, and sRGB luminance ones: Mesa's CPU fallback for formats it
        /// cannot render into averages them as stored).
        decode_srgb: bool,
    },
    /// Depth values (24-bit unsigned normalized; `DepthFloat`: f32 bits, glBlitFramebuffer
    /// from a 32-bit depth buffer) or stencil values, rows bottom-first, for
    /// the whole rectangle at (x, y) of the current target's depth-stencil image:
    /// glDrawPixels/glCopyPixels of stencil indices and of DEPTH_STENCIL, merged with the
    /// write masks, scissor and old values on the CPU first (`dspix.rs`), and blits.
    WriteDepthStencil {
        /// Which buffer.
        aspect: crate::DepthStencilAspect,
        /// Lower-left x.
        x: i32,
        /// Lower-left y.
        y: i32,
        /// Width.
        w: u32,
        /// Height.
        h: u32,
        /// One value per pixel.
        data: Vec<u32>,
    },
    /// glDrawPixels: RGBA8 rows bottom-first written at window position (x, y).
    DrawPixels {
        /// Lower-left x.
        x: i32,
        /// Lower-left y.
        y: i32,
        /// Width.
        w: u32,
        /// Height.
        h: u32,
        /// Pixels.
        data: Vec<u8>,
    },
    /// Following commands render into and read from this target.
    SetTarget(RenderTarget),
    /// Which buffers of the default framebuffer following commands draw into and read
    /// from (glDrawBuffer / glReadBuffer; sent only when it changes, `drawbuf.rs`).
    DefaultBuffers(DefaultBuffers),
    /// (Re)allocates a renderbuffer.
    RenderbufferAlloc {
        /// Backend id.
        id: u64,
        /// Size.
        size: (u32, u32),
        /// Depth and/or stencil, else RGBA8 colour.
        depth: bool,
        /// The internal format has stencil (with `depth`: a combined depth-stencil image;
        /// without, the backend may give a depth-only renderbuffer a stencil-less one).
        stencil: bool,
        /// DEPTH_COMPONENT32(F) or DEPTH32F_STENCIL8: 32-bit float depth where the
        /// backend has it ([`crate::Backend::depth32`], with `stencil`
        /// [`crate::Backend::depth32_stencil`]).
        depth32: bool,
    },
    /// (Re)places the polycube index image of a 2D texture (`Gl::polycube_image`):
    /// `R16G16B16A16_UINT` texels, the volume's Z slices stacked in rows.
    PolycubeIndex {
        /// Texture.
        id: u64,
        /// Image size (dims x, dims y × dims z).
        size: (u32, u32),
        /// Little-endian texels.
        data: Vec<u8>,
    },
    /// An accumulation-buffer operation on the default framebuffer (glAccum, and glClear
    /// with ACCUM_BUFFER_BIT), restricted to the scissor box when the scissor test is on.
    Accum {
        /// What to do, in the accumulation buffer's 16-bit units.
        op: crate::accum::AccumCmd,
        /// Scissor rectangle when the scissor test is on.
        scissor: Option<[i32; 4]>,
        /// Colour mask (GL_RETURN writes only the enabled channels).
        color_mask: [bool; 4],
    },
    /// An occlusion-query event (glBeginQuery, glEndQuery, glDeleteQueries).
    Query(crate::queries::QueryCmd),
    /// The texture's name was deleted: free its resources once unused.
    DeleteTexture {
        /// Texture.
        id: u64,
    },
    /// A draw of `count` vertices from a display list's compiled geometry (uploaded by the
    /// backend once per geometry, not per call; `lists_compiled.rs`).
    DrawList {
        /// Primitive class.
        prim: Prim,
        /// The assembled vertices, owned by the list (the backend frees its copy once the
        /// last reference is gone).
        geometry: Arc<ListGeometry>,
        /// State.
        state: Arc<DrawState>,
    },
}

/// Assembled vertices of one draw of a display list, in object space: the backend keeps
/// them resident under [`ListGeometry::id`] while the `Arc` lives.
#[derive(Debug)]
pub struct ListGeometry {
    /// Process-unique id (never reused).
    pub id: u64,
    /// The draw indexed: `indices[i]` is the place in [`ListGeometry::unique`] of the
    /// i-th vertex the primitive assembly emitted. Strips and quads share most vertices
    /// between triangles (a quad strip's assembly emits each about three times), so a
    /// device that shades each index once (lavapipe's vertex cache) does a third of the
    /// vertex work and reads a third of the 192-byte vertices; the assembled list itself
    /// is not kept (it would double the list's memory).
    pub indices: Vec<u32>,
    /// The distinct vertices, in order of first use.
    pub unique: Vec<Vertex>,
}

impl ListGeometry {
    /// Geometry with a fresh id.
    pub fn new(vertices: Vec<Vertex>) -> Self {
        static NEXT: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);
        let (unique, indices) = dedupe(&vertices);
        Self { id: NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed), indices, unique }
    }

    /// Whether the draw has no vertices.
    pub fn is_empty(&self) -> bool {
        self.indices.is_empty()
    }

    /// The vertices as the primitive assembly emitted them (rebuilt from the indexed form).
    pub fn vertices(&self) -> impl Iterator<Item = &Vertex> + '_ {
        self.indices.iter().filter_map(|&i| self.unique.get(i as usize))
    }
}

/// Distinct vertices (equal bytes: the shaders then see the same inputs, so the indexed
/// draw renders the same pixels) and the index of each input vertex among them.
fn dedupe(vertices: &[Vertex]) -> (Vec<Vertex>, Vec<u32>) {
    let mut seen: std::collections::HashMap<&[u8], u32> = std::collections::HashMap::with_capacity(vertices.len());
    let mut unique = Vec::new();
    let indices = vertices
        .iter()
        .map(|v| {
            *seen.entry(bytemuck::bytes_of(v)).or_insert_with(|| {
                unique.push(*v);
                (unique.len() - 1) as u32
            })
        })
        .collect();
    (unique, indices)
}

impl Cmd {
    /// The primitive class and state of a draw ([`Cmd::Draw`] or [`Cmd::DrawList`]).
    pub fn draw_parts(&self) -> Option<(Prim, &Arc<DrawState>)> {
        match self {
            Cmd::Draw { prim, state, .. } | Cmd::DrawList { prim, state, .. } => Some((*prim, state)),
            _ => None,
        }
    }
}

/// The commands and vertices of one frame.
#[derive(Default, Debug)]
pub struct CommandList {
    /// Commands in GL order.
    pub cmds: Vec<Cmd>,
    /// Vertices referenced by draws.
    pub vertices: Vec<Vertex>,
    /// Draw states no command references any more, kept for reuse (no allocation per
    /// state change in the steady state).
    pub state_pool: Vec<Arc<DrawState>>,
}

/// How many spare draw states a list keeps.
const STATE_POOL: usize = 1024;

impl CommandList {
    /// Whether nothing is recorded.
    pub fn is_empty(&self) -> bool {
        self.cmds.is_empty()
    }
    /// Keeps `state` for reuse if nothing else references it.
    pub fn recycle(&mut self, state: Arc<DrawState>) {
        if Arc::strong_count(&state) == 1 && self.state_pool.len() < STATE_POOL {
            self.state_pool.push(state);
        }
    }

    /// Rewrites every [`Cmd::DrawList`] into a [`Cmd::Draw`] of its geometry, with the
    /// vertex array rebuilt in command order: for backends that keep no geometry resident,
    /// and for tests comparing the command stream of a list call with the direct calls'.
    pub fn inline_list_draws(&mut self) {
        let mut vertices = Vec::with_capacity(self.vertices.len());
        for c in &mut self.cmds {
            match c {
                Cmd::Draw { first, count, .. } => {
                    let at = vertices.len() as u32;
                    vertices.extend_from_slice(&self.vertices[*first as usize..(*first + *count) as usize]);
                    *first = at;
                }
                Cmd::DrawList { prim, geometry, state } => {
                    let first = vertices.len() as u32;
                    vertices.extend(geometry.vertices().copied());
                    let count = vertices.len() as u32 - first;
                    *c = Cmd::Draw { prim: *prim, first, count, state: state.clone() };
                }
                _ => {}
            }
        }
        self.vertices = vertices;
    }

    /// Clears for reuse, keeping capacity and recycling unreferenced draw states.
    pub fn reset(&mut self) {
        let mut cmds = std::mem::take(&mut self.cmds);
        for c in cmds.drain(..) {
            if let Cmd::Draw { state, .. } | Cmd::DrawList { state, .. } = c {
                self.recycle(state);
            }
        }
        self.cmds = cmds;
        self.vertices.clear();
    }
}

#[cfg(test)]
mod tests {
    use std::mem::{offset_of, size_of};

    use super::{ListGeometry, Vertex};

    /// The indexed form draws the same vertices: indices into the distinct vertices give
    /// back the assembled list, each distinct vertex is stored once.
    #[test]
    fn list_geometry_indices_rebuild_the_vertices() {
        let v =
            |x: f32, c: f32| Vertex { position: [x, 0.0, 0.0, 1.0], color: [c, 0.0, 0.0, 1.0], ..Default::default() };
        // A quad strip's two quads as triangles: four of six vertices repeat.
        let verts = vec![v(0.0, 1.0), v(1.0, 1.0), v(3.0, 1.0), v(2.0, 1.0), v(0.0, 1.0), v(3.0, 1.0), v(0.0, 0.5)];
        let g = ListGeometry::new(verts.clone());
        assert_eq!(g.unique.len(), 5);
        assert_eq!(g.indices.len(), verts.len());
        let rebuilt: Vec<Vertex> = g.vertices().copied().collect();
        assert_eq!(rebuilt, verts);
        assert!(!g.is_empty() && ListGeometry::new(Vec::new()).is_empty());
    }

    /// The renderer binds attributes at these offsets (taken with `offset_of!`); the shader
    /// reads position and colour as vec4, the normal as vec3: tightly packed, no padding.
    #[test]
    fn vertex_layout_is_packed() {
        assert_eq!(offset_of!(Vertex, position), 0);
        assert_eq!(offset_of!(Vertex, normal), 16);
        assert_eq!(offset_of!(Vertex, color), 28);
        assert_eq!(offset_of!(Vertex, tex), 44);
        assert_eq!(offset_of!(Vertex, secondary), 44 + 16 * crate::state::UNITS);
        assert_eq!(offset_of!(Vertex, fog_coord), 56 + 16 * crate::state::UNITS);
        assert_eq!(size_of::<Vertex>(), 64 + 16 * crate::state::UNITS);
    }
}
