//! Random call sequences (valid and invalid)
//! through the facade, run on a fresh ffvk context (under validation) and a fresh real-GL
//! context (Mesa llvmpipe, asserted). Properties: no panic, no validation message (checked
//! by `teardown` after the device is destroyed), no backend error, the same glGetError
//! sequence as real GL (plus a few query values: glGenTextures counts, framebuffer
//! status), and the same images at the project bar (`Tolerance::DEFAULT`): the window and,
//! when complete on both sides, the off-screen framebuffer.
//!
//! The alphabet: enables, matrices, glBegin/glEnd pieces and whole primitives with colours,
//! normals and texture coordinates, vertex arrays, textures (image, sub-image, copies,
//! parameters, environment, texgen, two units), pixel store, clears, read-back, lighting
//! and materials, blend / alpha / depth / shade state, viewport and scissor, display lists
//! (compiled from valid calls, called, deleted), and framebuffer objects (bind, texture and
//! renderbuffer attachments, status).
//!
//! Case count: `PROPTEST_CASES` (default 128: 40–50 s on the 2-core machine; never fewer
//! than [`MIN_CASES`], so `PROPTEST_CASES=0` cannot pass vacuously, and the run asserts
//! that they ran). The seed is fixed ([`DEFAULT_SEED`]) and printed first;
//! `FFVK_FUZZ_SEED=<n>` replays a run and `FFVK_FUZZ_SEED=random` explores new cases;
//! `FFVK_FUZZ_VERBOSE=1` prints each case before it runs (a crash ends the process before
//! proptest can report). The long run:
//!
//! ```text
//! FFVK_FUZZ_SEED=random PROPTEST_CASES=5000 cargo test -p ffvk-tests --test fuzz -- --nocapture
//! ```
//!
//! Failures are persisted in `tests/proptest-regressions/fuzz.txt` (checked in) and
//! replayed first on every run; [`regressions`] keeps earlier ones as explicit sequences.
//!
//! Left out, as undefined in GL or as binding conventions: non-convex quads and polygons
//! and non-affine attributes over a clipped quad (GL 2.1 §2.6.1, §3.5.1), copies that read
//! outside the framebuffer, rendering into a texture that is also sampled, the sizes of
//! buffers returned by failing or packed reads, the names glGen* returns, attachments to
//! RefGl's stand-in window, and implementation limits (texture units). Left out as
//! deliberate differences (error_parity.rs): invalid calls inside display lists, pixel
//! buffers shorter than the image, texture borders, packed pixel types, negative `first`,
//! the adjacency modes. Left out as open ffvk bugs, each reproduced by [`known_gaps`]
//! (`-- --ignored`): see there; and re-specifying attached renderbuffer storage
//! (crashes lavapipe).

use std::sync::atomic::{AtomicUsize, Ordering};

use ffvk::{gl, Gl};
use ffvk_tests::{compare, init_env, out_dir, teardown, validated_context, Tolerance};
use proptest::prelude::*;
use proptest::test_runner::{FileFailurePersistence, RngSeed, TestRunner};

const W: u32 = 32;
const H: u32 = 32;
/// Fewest cases a run checks, whatever `PROPTEST_CASES` says.
const MIN_CASES: u32 = 16;
/// Cases of a plain run (CI): about a minute on the 2-core runner.
const DEFAULT_CASES: u32 = 128;
/// The off-screen framebuffer's colour texture and size: never bound by the texture ops
/// (names 0..4), so a draw cannot sample what it renders into.
const FBO_TEX: u32 = 7;
const FBO_SIZE: i32 = 8;

#[derive(Clone, Debug)]
enum Op {
    Enable(u32),
    Disable(u32),
    MatrixMode(u32),
    Push,
    Pop,
    LoadIdentity,
    Translate(f32, f32),
    Rotate(f32),
    Scale(f32),
    Ortho(f64),
    Begin(u32),
    Vertex(f32, f32),
    End,
    /// A whole glBegin/glEnd with per-vertex colour, texcoord and normal.
    Prim(u32, Vec<([f32; 2], [f32; 4], [f32; 2])>),
    Color(f32, f32, f32, f32),
    Normal(f32, f32, f32),
    TexCoord(f32, f32),
    GenTextures(i32),
    Bind(u32, u32),
    Delete(u32),
    ActiveTexture(u32),
    TexImage {
        target: u32,
        level: i32,
        internal: i32,
        w: i32,
        h: i32,
        format: u32,
        ty: u32,
    },
    TexSubImage {
        level: i32,
        x: i32,
        y: i32,
        w: i32,
        h: i32,
        format: u32,
    },
    TexParameter(u32, u32, i32),
    TexEnv(u32, u32, i32),
    TexGen(u32, u32, i32),
    PixelStore(u32, i32),
    Clear(u32),
    ClearColor(f32, f32, f32),
    DrawArrays(u32, i32, i32),
    CopyTexImage {
        target: u32,
        level: i32,
        internal: u32,
        x: i32,
        y: i32,
        w: i32,
        h: i32,
    },
    ReadPixels {
        x: i32,
        y: i32,
        w: i32,
        h: i32,
        format: u32,
        ty: u32,
    },
    Light(u32, u32, f32),
    Material(u32, u32, f32),
    LightModel(u32, i32),
    ColorMaterial(u32, u32),
    BlendFunc(u32, u32),
    AlphaFunc(u32, f32),
    DepthFunc(u32),
    ShadeModel(u32),
    Viewport(i32, i32, i32, i32),
    Scissor(i32, i32, i32, i32),
    /// glNewList(name, mode), the valid body, glEndList.
    List(u32, u32, Vec<Op>),
    CallList(u32),
    DeleteLists(u32, i32),
    BindFramebuffer(u32, u32),
    FramebufferTexture(u32, u32, u32, i32),
    FramebufferRenderbuffer(u32, u32),
    CheckFramebuffer,
    GetError,
}

fn pick(v: &'static [u32]) -> impl Strategy<Value = u32> {
    proptest::sample::select(v)
}

fn pick_i(v: &'static [i32]) -> impl Strategy<Value = i32> {
    proptest::sample::select(v)
}

const CAPS: &[u32] = &[
    gl::DEPTH_TEST,
    gl::BLEND,
    gl::CULL_FACE,
    gl::LIGHTING,
    gl::LIGHT0,
    gl::LIGHT1,
    gl::COLOR_MATERIAL,
    gl::NORMALIZE,
    gl::TEXTURE_2D,
    // Not TEXTURE_CUBE_MAP: with cube-map texturing in the alphabet the reference's crash
    // (see DEFAULT_SEED) came in 3 of 6 runs, without it in 1 of 6; cube-map sampling is
    // judged against llvmpipe by the envmap scenes.
    gl::TEXTURE_GEN_S,
    gl::TEXTURE_GEN_T,
    gl::ALPHA_TEST,
    gl::SCISSOR_TEST,
    gl::VERTEX_ARRAY,
    0x1234,
    gl::TEXTURE_ENV,
    gl::MODELVIEW,
];
/// Capabilities a list body may switch (valid enums only).
const LIST_CAPS: &[u32] = &[
    gl::DEPTH_TEST,
    gl::BLEND,
    gl::CULL_FACE,
    gl::LIGHTING,
    gl::LIGHT0,
    gl::TEXTURE_2D,
    gl::TEXTURE_GEN_S,
    gl::ALPHA_TEST,
];
/// Image sizes: -1 (INVALID_VALUE), 1–5 (non-powers of two included), no 0.
const SIZES: &[i32] = &[-1, 1, 2, 3, 4, 5];
const MODES: &[u32] = &[gl::MODELVIEW, gl::PROJECTION, gl::TEXTURE, gl::TEXTURE_2D, 0x1234];
const PRIMS: &[u32] = &[gl::POINTS, gl::LINES, gl::TRIANGLES, gl::QUADS, gl::POLYGON, gl::TRIANGLE_FAN, 0xE, 0x1234];
/// glBegin modes for loose glVertex calls: no quads or polygons (random vertices are not
/// convex; whole convex ones come from [`prim`]).
const BEGIN_PRIMS: &[u32] = &[gl::POINTS, gl::LINES, gl::LINE_LOOP, gl::TRIANGLES, gl::TRIANGLE_FAN, 0xE, 0x1234];
const GOOD_PRIMS: &[u32] = &[
    gl::POINTS,
    gl::LINES,
    gl::LINE_STRIP,
    gl::TRIANGLES,
    gl::TRIANGLE_STRIP,
    gl::QUADS,
    gl::POLYGON,
    gl::TRIANGLE_FAN,
];
const TARGETS: &[u32] = &[gl::TEXTURE_2D, gl::TEXTURE_CUBE_MAP, gl::TEXTURE_CUBE_MAP_POSITIVE_X, 0x1234];
const IMAGE_TARGETS: &[u32] = &[
    gl::TEXTURE_2D,
    gl::TEXTURE_2D,
    gl::TEXTURE_CUBE_MAP_POSITIVE_X,
    gl::TEXTURE_CUBE_MAP_NEGATIVE_Z,
    gl::TEXTURE_CUBE_MAP,
    0x1234,
];
const INTERNALS: &[u32] =
    &[gl::RGBA, gl::RGB, gl::LUMINANCE, gl::ALPHA, gl::LUMINANCE_ALPHA, 4, 0, 0x1234, gl::DEPTH_COMPONENT];
const COPY_INTERNALS: &[u32] = &[gl::RGBA, gl::RGB, gl::LUMINANCE, gl::ALPHA, 3, 0x1234];
const FORMATS: &[u32] = &[gl::RGBA, gl::RGB, gl::LUMINANCE, gl::ALPHA, gl::BGRA, 0x1234];
const TYPES: &[u32] = &[gl::UNSIGNED_BYTE, gl::FLOAT, gl::UNSIGNED_SHORT, 0x1234];
const TEX_PNAMES: &[u32] = &[
    gl::TEXTURE_MIN_FILTER,
    gl::TEXTURE_MAG_FILTER,
    gl::TEXTURE_WRAP_S,
    gl::TEXTURE_WRAP_T,
    gl::TEXTURE_BASE_LEVEL,
    gl::TEXTURE_MAX_LEVEL,
    gl::TEXTURE_BORDER_COLOR,
    gl::GENERATE_MIPMAP,
    0x1234,
];
const TEX_VALUES: &[i32] = &[
    gl::NEAREST as i32,
    gl::LINEAR as i32,
    gl::LINEAR_MIPMAP_LINEAR as i32,
    gl::NEAREST_MIPMAP_NEAREST as i32,
    gl::REPEAT as i32,
    gl::CLAMP_TO_EDGE as i32,
    gl::CLAMP as i32,
    0,
    1,
    -1,
    3,
    0x1234,
];
const ENV_PNAMES: &[u32] =
    &[gl::TEXTURE_ENV_MODE, gl::TEXTURE_ENV_COLOR, gl::RGB_SCALE, gl::COMBINE_RGB, gl::SOURCE0_RGB, 0x1234];
const ENV_VALUES: &[i32] = &[
    gl::MODULATE as i32,
    gl::REPLACE as i32,
    gl::DECAL as i32,
    gl::ADD as i32,
    gl::BLEND as i32,
    gl::COMBINE as i32,
    gl::TEXTURE as i32,
    gl::LINEAR as i32,
    1,
    2,
    3,
];
const GEN_VALUES: &[i32] = &[
    gl::OBJECT_LINEAR as i32,
    gl::EYE_LINEAR as i32,
    gl::SPHERE_MAP as i32,
    gl::REFLECTION_MAP as i32,
    gl::NORMAL_MAP as i32,
    gl::LINEAR as i32,
];
const STORE_PNAMES: &[u32] = &[
    gl::UNPACK_ALIGNMENT,
    gl::PACK_ALIGNMENT,
    gl::UNPACK_ROW_LENGTH,
    gl::UNPACK_SKIP_PIXELS,
    gl::UNPACK_SKIP_ROWS,
    gl::PACK_ROW_LENGTH,
    0x1234,
];
const LIGHT_PNAMES: &[u32] = &[
    gl::POSITION,
    gl::DIFFUSE,
    gl::AMBIENT,
    gl::SPECULAR,
    gl::SPOT_CUTOFF,
    gl::SPOT_EXPONENT,
    gl::CONSTANT_ATTENUATION,
    gl::LINEAR_ATTENUATION,
    0x1234,
];
const MATERIAL_PNAMES: &[u32] =
    &[gl::AMBIENT_AND_DIFFUSE, gl::DIFFUSE, gl::SPECULAR, gl::EMISSION, gl::SHININESS, 0x1234];
const FACES: &[u32] = &[gl::FRONT, gl::BACK, gl::FRONT_AND_BACK, 0x1234];
const BLEND_FACTORS: &[u32] = &[
    gl::ZERO,
    gl::ONE,
    gl::SRC_ALPHA,
    gl::ONE_MINUS_SRC_ALPHA,
    gl::DST_COLOR,
    gl::ONE_MINUS_DST_ALPHA,
    gl::SRC_ALPHA_SATURATE,
    0x1234,
];
const FUNCS: &[u32] =
    &[gl::NEVER, gl::LESS, gl::EQUAL, gl::LEQUAL, gl::GREATER, gl::NOTEQUAL, gl::GEQUAL, gl::ALWAYS, 0x1234];

/// glTexImage2D level, size etc. are kept small; copy sources stay inside the framebuffer
/// (a copy from outside it reads undefined texels).
fn op() -> impl Strategy<Value = Op> {
    let unit = -1.0f32..1.0;
    let colour = 0.0f32..1.0;
    prop_oneof![
        3 => pick(CAPS).prop_map(Op::Enable),
        2 => pick(CAPS).prop_map(Op::Disable),
        2 => pick(MODES).prop_map(Op::MatrixMode),
        2 => Just(Op::Push),
        2 => Just(Op::Pop),
        1 => Just(Op::LoadIdentity),
        1 => (-1.0f32..1.0, -1.0f32..1.0).prop_map(|(x, y)| Op::Translate(x, y)),
        1 => (-90.0f32..90.0).prop_map(Op::Rotate),
        1 => (0.25f32..2.0).prop_map(Op::Scale),
        1 => (0.5f64..3.0).prop_map(Op::Ortho),
        2 => pick(BEGIN_PRIMS).prop_map(Op::Begin),
        3 => (unit.clone(), unit.clone()).prop_map(|(x, y)| Op::Vertex(x, y)),
        2 => Just(Op::End),
        6 => prim(),
        2 => (colour.clone(), colour.clone(), colour.clone(), colour.clone()).prop_map(|(r, g, b, a)| Op::Color(r, g, b, a)),
        1 => (unit.clone(), unit.clone(), 0.2f32..1.0).prop_map(|(x, y, z)| Op::Normal(x, y, z)),
        1 => (-1.0f32..2.0, -1.0f32..2.0).prop_map(|(s, t)| Op::TexCoord(s, t)),
        1 => (-1i32..3).prop_map(Op::GenTextures),
        3 => (pick(TARGETS), 0u32..4).prop_map(|(t, n)| Op::Bind(t, n)),
        1 => (0u32..4).prop_map(Op::Delete),
        // Units past ffvk's limit but inside llvmpipe's differ by design (error_parity.rs): 1000 is past both.
        1 => pick(&[gl::TEXTURE0, gl::TEXTURE1, gl::TEXTURE0 + 1000]).prop_map(Op::ActiveTexture),
        // No 0×0 images: ffvk treats a zero-sized level as undefined for glTexSubImage2D
        // (INVALID_OPERATION), Mesa as defined (open, see `known_gaps`).
        4 => (pick(IMAGE_TARGETS), -1i32..4, pick(INTERNALS), pick_i(SIZES), pick_i(SIZES), pick(FORMATS), pick(TYPES))
            .prop_map(|(target, level, internal, w, h, format, ty)| Op::TexImage { target, level, internal: internal as i32, w, h, format, ty }),
        2 => (-1i32..2, -1i32..4, -1i32..4, -1i32..4, -1i32..4, pick(&[gl::RGBA, gl::RGB, gl::LUMINANCE, 0x1234]))
            .prop_map(|(level, x, y, w, h, format)| Op::TexSubImage { level, x, y, w, h, format }),
        3 => (pick(TARGETS), pick(TEX_PNAMES), pick_i(TEX_VALUES)).prop_map(|(t, p, v)| Op::TexParameter(t, p, v)),
        2 => (pick(&[gl::TEXTURE_ENV, gl::TEXTURE_2D]), pick(ENV_PNAMES), pick_i(ENV_VALUES))
            .prop_map(|(t, p, v)| Op::TexEnv(t, p, v)),
        2 => (pick(&[gl::S, gl::T, gl::R, gl::Q, 0x1234]), pick(&[gl::TEXTURE_GEN_MODE, gl::OBJECT_PLANE, 0x1234]), pick_i(GEN_VALUES))
            .prop_map(|(c, p, v)| Op::TexGen(c, p, v)),
        2 => (pick(STORE_PNAMES), pick_i(&[-1, 0, 1, 2, 3, 4, 8])).prop_map(|(p, v)| Op::PixelStore(p, v)),
        2 => pick(&[gl::COLOR_BUFFER_BIT, gl::DEPTH_BUFFER_BIT, gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT, 0x1]).prop_map(Op::Clear),
        1 => (colour.clone(), colour.clone(), colour.clone()).prop_map(|(r, g, b)| Op::ClearColor(r, g, b)),
        2 => (pick(PRIMS), 0i32..4, -1i32..8).prop_map(|(m, f, c)| Op::DrawArrays(m, f, c)),
        2 => (pick(IMAGE_TARGETS), -1i32..3, pick(COPY_INTERNALS), 0i32..8, 0i32..8, pick_i(SIZES), pick_i(SIZES))
            .prop_map(|(target, level, internal, x, y, w, h)| Op::CopyTexImage { target, level, internal, x, y, w, h }),
        // No invalid format: Mesa's error for it differs (see `known_gaps`).
        2 => (-4i32..40, -4i32..40, -1i32..5, -1i32..5, pick(&[gl::RGBA, gl::RGB, gl::LUMINANCE, gl::ALPHA]), pick(&[gl::UNSIGNED_BYTE, gl::FLOAT, 0x1234]))
            .prop_map(|(x, y, w, h, format, ty)| Op::ReadPixels { x, y, w, h, format, ty }),
        2 => (pick(&[gl::LIGHT0, gl::LIGHT1, 0x1234]), pick(LIGHT_PNAMES), -10.0f32..100.0).prop_map(|(l, p, v)| Op::Light(l, p, v)),
        2 => (pick(FACES), pick(MATERIAL_PNAMES), -10.0f32..140.0).prop_map(|(f, p, v)| Op::Material(f, p, v)),
        1 => (pick(&[gl::LIGHT_MODEL_TWO_SIDE, gl::LIGHT_MODEL_LOCAL_VIEWER, 0x1234]), 0i32..2).prop_map(|(p, v)| Op::LightModel(p, v)),
        1 => (pick(FACES), pick(&[gl::AMBIENT_AND_DIFFUSE, gl::DIFFUSE, gl::EMISSION, 0x1234])).prop_map(|(f, m)| Op::ColorMaterial(f, m)),
        2 => (pick(BLEND_FACTORS), pick(BLEND_FACTORS)).prop_map(|(s, d)| Op::BlendFunc(s, d)),
        1 => (pick(FUNCS), -0.5f32..1.5).prop_map(|(f, r)| Op::AlphaFunc(f, r)),
        1 => pick(FUNCS).prop_map(Op::DepthFunc),
        1 => pick(&[gl::FLAT, gl::SMOOTH, 0x1234]).prop_map(Op::ShadeModel),
        // Zero sizes included (once VUID-VkViewport-width-01770, see `fixed_gaps`); -1 is
        // GL's INVALID_VALUE.
        2 => (-8i32..24, -8i32..24, pick_i(&[-1, 0, 1, 3, 16, 32, 47]), pick_i(&[-1, 0, 2, 5, 16, 32, 40]))
            .prop_map(|(x, y, w, h)| Op::Viewport(x, y, w, h)),
        1 => (-8i32..24, -8i32..24, -1i32..40, -1i32..40).prop_map(|(x, y, w, h)| Op::Scissor(x, y, w, h)),
        2 => (0u32..4, pick(&[gl::COMPILE, gl::COMPILE_AND_EXECUTE, 0x1234]), proptest::collection::vec(list_op(), 0..6))
            .prop_map(|(n, m, body)| Op::List(n, m, body)),
        2 => (0u32..5).prop_map(Op::CallList),
        1 => (0u32..4, -1i32..3).prop_map(|(n, r)| Op::DeleteLists(n, r)),
        2 => (pick(&[gl::FRAMEBUFFER, 0x1234]), 0u32..3).prop_map(|(t, n)| Op::BindFramebuffer(t, n)),
        1 => (pick(&[gl::COLOR_ATTACHMENT0, gl::DEPTH_ATTACHMENT, 0x1234]), pick(&[gl::TEXTURE_2D, gl::TEXTURE_CUBE_MAP_POSITIVE_X, 0x1234]), pick(&[0, FBO_TEX]), -1i32..2)
            .prop_map(|(a, t, n, l)| Op::FramebufferTexture(a, t, n, l)),
        1 => (pick(&[gl::COLOR_ATTACHMENT0, gl::DEPTH_ATTACHMENT, 0x1234]), 0u32..3).prop_map(|(a, r)| Op::FramebufferRenderbuffer(a, r)),
        1 => Just(Op::CheckFramebuffer),
        3 => Just(Op::GetError),
    ]
}

/// A well-formed primitive: 1–8 vertices with attributes. Quads and polygons must be
/// convex (GL 2.1 §2.6.1: otherwise the result is undefined; llvmpipe then picks another
/// diagonal), so their vertices lie on an ellipse in angular order, each quad on its own.
fn prim() -> impl Strategy<Value = Op> {
    let v = (
        [-1.2f32..1.2, -1.2f32..1.2],
        [0.0f32..1.0, 0.0f32..1.0, 0.0f32..1.0, 0.0f32..1.0],
        [-0.5f32..1.5, -0.5f32..1.5],
        0.15f32..1.5,
    );
    let ellipse = ([-0.6f32..0.6, -0.6f32..0.6], [0.2f32..0.9, 0.2f32..0.9], 0.0f32..6.3, any::<bool>());
    (pick(GOOD_PRIMS), proptest::collection::vec(v, 1..9), ellipse).prop_map(
        |(m, vs, ([cx, cy], [rx, ry], start, cw))| {
            let convex = matches!(m, gl::QUADS | gl::POLYGON);
            let group = if m == gl::QUADS { 4 } else { vs.len() };
            let mut angle = start;
            let first_colour = vs[0].1;
            let out = vs
                .into_iter()
                .enumerate()
                .map(|(i, (p, c, t, step))| {
                    if !convex {
                        return (p, c, t);
                    }
                    if i % group == 0 {
                        angle = start + i as f32;
                    }
                    // Steps below 2π / 8 each keep a group within one turn.
                    angle += if cw { -step * 0.5 } else { step * 0.5 };
                    let (x, y) = (cx + rx * angle.cos(), cy + ry * angle.sin());
                    // Attributes affine in the position (one colour, texcoords from x and y): a
                    // clipped quad or polygon is re-triangulated by llvmpipe but not by Vulkan, and
                    // GL only promises a convex combination for other attributes (§3.5.1).
                    let _ = (c, t);
                    ([x, y], first_colour, [0.5 + 0.7 * x, 0.5 - 0.6 * y])
                })
                .collect();
            Op::Prim(m, out)
        },
    )
}

/// Valid calls only: errors of calls compiled into a list are raised at a different time on
/// ffvk (error_parity.rs), which is not what this property checks.
fn list_op() -> impl Strategy<Value = Op> {
    prop_oneof![
        2 => pick(LIST_CAPS).prop_map(Op::Enable),
        2 => pick(LIST_CAPS).prop_map(Op::Disable),
        1 => (-1.0f32..1.0, -1.0f32..1.0).prop_map(|(x, y)| Op::Translate(x, y)),
        1 => (-90.0f32..90.0).prop_map(Op::Rotate),
        2 => (0.0f32..1.0, 0.0f32..1.0, 0.0f32..1.0, 0.0f32..1.0).prop_map(|(r, g, b, a)| Op::Color(r, g, b, a)),
        4 => prim(),
        1 => (pick(LIST_BLEND), pick(LIST_BLEND)).prop_map(|(s, d)| Op::BlendFunc(s, d)),
        1 => (pick(&[gl::TEXTURE_2D]), 0u32..4).prop_map(|(t, n)| Op::Bind(t, n)),
        1 => (1u32..5).prop_map(Op::CallList),
    ]
}

const LIST_BLEND: &[u32] = &[gl::ZERO, gl::ONE, gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA];

/// Vertex array shared by all draws: 12 vertices (so first + count always stays inside) on
/// an ellipse in angular order (uneven steps), so every run of them is a convex polygon and
/// every four a convex quad.
fn verts() -> Vec<f32> {
    let steps = [0.3f32, 0.7, 0.4, 0.5, 0.6, 0.35, 0.55, 0.45, 0.65, 0.3, 0.5, 0.4];
    let mut a = 0.2f32;
    steps
        .iter()
        .flat_map(|s| {
            a += s;
            [0.9 * a.cos(), 0.7 * a.sin() + 0.1]
        })
        .collect()
}

/// Enough bytes for any generated image under any generated format, type and unpack state
/// (8 texels of row length, 4 skipped rows and pixels, 16-byte texels, alignment 8), with a
/// pattern so filters and texture functions show.
fn texels() -> Vec<u8> {
    (0..16 * 16 * 16).map(|i| (i * 37 % 251) as u8).collect()
}

/// Per-run context of the ops: client texels, the trace, and the names the set-up got
/// (GL does not promise which names glGen* returns, and RefGl's stand-in window uses some,
/// so ops name framebuffers and renderbuffers by index: 0 = none, i = the i-th generated).
struct Run {
    data: Vec<u8>,
    trace: Vec<u32>,
    fbs: Vec<u32>,
    rbs: Vec<u32>,
    /// Index of the bound framebuffer (0: the window).
    bound: u32,
    /// Per FBO index − 1: (a colour image surely attached, a depth image possibly attached).
    attached: [(bool, bool); 2],
    /// Whether a glBegin is open, as far as the ops tell (`None`: unknown), so that the
    /// model above knows whether a glBindFramebuffer took effect.
    in_begin: Option<bool>,
}

impl Run {
    fn fb(&self, i: u32) -> u32 {
        if i == 0 {
            0
        } else {
            self.fbs[i as usize - 1]
        }
    }
    fn rb(&self, i: u32) -> u32 {
        if i == 0 {
            0
        } else {
            self.rbs[i as usize - 1]
        }
    }
}

/// Fixed set-up on both sides: the vertex array and the off-screen framebuffer's objects.
fn setup(g: &mut dyn Gl) -> Run {
    g.vertex_pointer(2, 0, &verts());
    g.enable_client_state(gl::VERTEX_ARRAY);
    let fbs = g.gen_framebuffers(2);
    let rbs = g.gen_renderbuffers(2);
    assert!(fbs.len() == 2 && rbs.len() == 2, "glGen* returned {fbs:?} {rbs:?}");
    g.bind_texture(gl::TEXTURE_2D, FBO_TEX);
    let px = vec![90u8; (FBO_SIZE * FBO_SIZE * 4) as usize];
    g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, FBO_SIZE, FBO_SIZE, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&px));
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    g.bind_texture(gl::TEXTURE_2D, 0);
    // Storage once, before any attachment: re-specifying attached storage is tested apart.
    for (rb, internal) in [(rbs[0], gl::DEPTH_COMPONENT24), (rbs[1], gl::RGBA8)] {
        g.bind_renderbuffer(gl::RENDERBUFFER, rb);
        g.renderbuffer_storage(gl::RENDERBUFFER, internal, FBO_SIZE, FBO_SIZE);
    }
    g.bind_renderbuffer(gl::RENDERBUFFER, 0);
    // FBO 1 starts complete (colour texture + depth renderbuffer), FBO 2 empty.
    g.bind_framebuffer(gl::FRAMEBUFFER, fbs[0]);
    g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, FBO_TEX, 0);
    g.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::RENDERBUFFER, rbs[0]);
    let complete = g.check_framebuffer_status(gl::FRAMEBUFFER);
    g.bind_framebuffer(gl::FRAMEBUFFER, 0);
    // GL leaves a new window's contents undefined (ffvk's and llvmpipe's memory may hold
    // anything): clear it, so a case that never clears compares defined pixels.
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    let trace = vec![g.get_error(), complete];
    Run { data: texels(), trace, fbs, rbs, bound: 0, attached: [(true, true), (false, false)], in_begin: Some(false) }
}

/// Open gap: ffvk reports FRAMEBUFFER_UNSUPPORTED for a framebuffer object with a depth
/// attachment and no colour attachment, where real GL (Mesa) reports it complete (a
/// shadow-map set-up). Attachment calls that could leave the bound FBO so are not made
/// (`known_gaps` shows it). The model is conservative: a colour image counts only after a
/// fully valid attach, a depth image after any attach call naming one.
fn makes_depth_only(r: &mut Run, attachment: u32, name_nonzero: bool, valid: bool) -> bool {
    if SKIP_OFF.with(|s| s.get()) {
        return false;
    }
    let Some(slot) = r.attached.get_mut(r.bound as usize - 1) else { return false };
    let mut next = *slot;
    match attachment {
        gl::COLOR_ATTACHMENT0 => next.0 = name_nonzero && valid,
        gl::DEPTH_ATTACHMENT => next.1 = name_nonzero || !valid || next.1,
        _ => {}
    }
    if next.1 && !next.0 {
        return true;
    }
    *slot = next;
    false
}

/// Once an open gap: ffvk recorded no INVALID_FRAMEBUFFER_OPERATION for
/// drawing, clearing, copying or reading while an incomplete framebuffer object is bound.
/// Fixed (`fixed_gaps`), so such calls are made; set to true to leave them out again.
const SKIP_INCOMPLETE_FBO_USE: bool = false;

/// Open difference (Mesa's): after calling a GL_COMPILE list that sets glColor outside and
/// then inside a glBegin/glEnd, llvmpipe's glGetFloatv(CURRENT_COLOR) returns the inside
/// colour (as GL 2.1 §5.4 says and ffvk does; display_lists.rs checks it) but its next draws
/// use the outside one (measured). List bodies therefore repeat the last vertex's
/// attributes after each primitive as plain calls, where both agree (`known_gaps`).
const AVOID_LIST_CURRENT_GAP: bool = true;

/// Attachments left out: textures at the depth attachment (ffvk has no depth textures as
/// attachments yet and says so) and the colour renderbuffer at the depth attachment. (A
/// depth renderbuffer as colour once rendered with validation errors; fixed, made now and
/// checked in `fixed_gaps`.)
fn wrong_format(wrong: bool) -> bool {
    wrong && !SKIP_OFF.with(|s| s.get())
}

/// Whether `op` renders into or reads from the bound framebuffer.
fn uses_framebuffer(op: &Op) -> bool {
    matches!(
        op,
        Op::Begin(_)
            | Op::Prim(..)
            | Op::DrawArrays(..)
            | Op::Clear(_)
            | Op::CopyTexImage { .. }
            | Op::ReadPixels { .. }
            | Op::List(..)
            | Op::CallList(_)
    )
}

/// Offset of every generated vertex (NDC; 0.2 pixel at 32 pixels): shrinking moves
/// coordinates to 0.0, exactly onto pixel edges and corners, where ffvk (Vulkan's
/// rasterization rules) and llvmpipe break ties differently (`known_gaps`); without the
/// offset a shrunk failure can turn into that difference instead of the one it started as.
const OFF: f32 = 0.013;

/// Runs one op.
fn apply(g: &mut dyn Gl, op: &Op, r: &mut Run) {
    if SKIP_INCOMPLETE_FBO_USE
        && !SKIP_OFF.with(|s| s.get())
        && r.bound != 0
        && uses_framebuffer(op)
        && g.check_framebuffer_status(gl::FRAMEBUFFER) != gl::FRAMEBUFFER_COMPLETE
    {
        return;
    }
    // Open difference: a glBegin inside an open glBegin (INVALID_OPERATION on both), then
    // vertices and glEnd: ffvk draws the open LINE_LOOP, llvmpipe nothing (`known_gaps`).
    if matches!(op, Op::Prim(..)) && r.in_begin != Some(false) && !SKIP_OFF.with(|s| s.get()) {
        return;
    }
    let before = r.in_begin;
    r.in_begin = match op {
        Op::Begin(m) if before == Some(false) => Some(!matches!(m, 0xE | 0x1234)),
        Op::End | Op::Prim(..) => Some(false),
        // A list body has whole primitives only: from outside a Begin it stays outside.
        Op::List(..) | Op::CallList(_) if before != Some(false) => None,
        _ => before,
    };
    match *op {
        Op::Enable(c) => g.enable(c),
        Op::Disable(c) => g.disable(c),
        Op::MatrixMode(m) => g.matrix_mode(m),
        Op::Push => g.push_matrix(),
        Op::Pop => g.pop_matrix(),
        Op::LoadIdentity => g.load_identity(),
        Op::Translate(x, y) => g.translate_f(x, y, 0.0),
        Op::Rotate(a) => g.rotate_f(a, 0.0, 0.0, 1.0),
        Op::Scale(s) => g.scale_f(s, s, 1.0),
        Op::Ortho(e) => g.ortho(-e, e, -e, e, -e, e),
        Op::Begin(m) => g.begin(m),
        Op::Vertex(x, y) => g.vertex2f(x + OFF, y + OFF),
        Op::End => g.end(),
        Op::Prim(m, ref vs) => {
            g.begin(m);
            // One normal for quads and polygons (see `prim`), a varying one for the rest.
            let convex = matches!(m, gl::QUADS | gl::POLYGON);
            for ([x, y], [r, gr, b, a], [s, t]) in vs.iter().copied() {
                g.color4f(r, gr, b, a);
                g.tex_coord2f(s, t);
                if convex {
                    g.normal3f(0.2, 0.3, 1.0);
                } else {
                    g.normal3f(x, y, 1.0);
                }
                g.vertex2f(x + OFF, y + OFF);
            }
            g.end();
        }
        Op::Color(r, gr, b, a) => g.color4f(r, gr, b, a),
        Op::Normal(x, y, z) => g.normal3f(x, y, z),
        Op::TexCoord(s, t) => g.tex_coord2f(s, t),
        // Only how many names came back: GL does not promise which (and after an error RefGl
        // returns zeros, ffvk nothing).
        Op::GenTextures(n) => r.trace.push(g.gen_textures(n).iter().filter(|&&t| t != 0).count() as u32),
        Op::Bind(t, n) => g.bind_texture(t, n),
        Op::Delete(n) => g.delete_textures(&[n]),
        Op::ActiveTexture(u) => g.active_texture(u),
        Op::TexImage { target, level, internal, w, h, format, ty } => {
            g.tex_image_2d(target, level, internal, w, h, 0, format, ty, Some(&r.data))
        }
        Op::TexSubImage { level, x, y, w, h, format } => {
            g.tex_sub_image_2d(gl::TEXTURE_2D, level, x, y, w, h, format, gl::UNSIGNED_BYTE, &r.data)
        }
        Op::TexParameter(t, p, v) => g.tex_parameter_i(t, p, v),
        Op::TexEnv(t, p, v) => g.tex_env_i(t, p, v),
        Op::TexGen(c, p, v) => g.tex_gen_i(c, p, v),
        Op::PixelStore(p, v) => g.pixel_store_i(p, v),
        Op::Clear(m) => g.clear(m),
        Op::ClearColor(r, gr, b) => g.clear_color(r, gr, b, 1.0),
        Op::DrawArrays(m, f, c) => g.draw_arrays(m, f, c),
        Op::CopyTexImage { target, level, internal, x, y, w, h } => {
            g.copy_tex_image_2d(target, level, internal, x, y, w, h, 0)
        }
        // The returned buffer's size under pack state is the binding's convention (RefGl
        // returns whole PACK_ROW_LENGTH rows, ffvk what GL writes), so only errors count.
        Op::ReadPixels { x, y, w, h, format, ty } => {
            g.read_pixels(x, y, w, h, format, ty);
        }
        Op::Light(l, p, v) => match p {
            gl::POSITION | gl::DIFFUSE | gl::AMBIENT | gl::SPECULAR => g.light_fv(
                l,
                p,
                &[v / 100.0, 0.5, 1.0 - v / 100.0, if p == gl::POSITION { v.signum().max(0.0) } else { 1.0 }],
            ),
            _ => g.light_f(l, p, v),
        },
        Op::Material(f, p, v) => match p {
            gl::SHININESS => g.material_f(f, p, v),
            _ => g.material_fv(f, p, &[v / 140.0, 0.3, 0.8, 1.0]),
        },
        Op::LightModel(p, v) => g.light_model_i(p, v),
        Op::ColorMaterial(f, m) => g.color_material(f, m),
        Op::BlendFunc(s, d) => g.blend_func(s, d),
        Op::AlphaFunc(f, r) => g.alpha_func(f, r),
        Op::DepthFunc(f) => g.depth_func(f),
        Op::ShadeModel(m) => g.shade_model(m),
        Op::Viewport(x, y, w, h) => g.viewport(x, y, w, h),
        Op::Scissor(x, y, w, h) => g.scissor(x, y, w, h),
        Op::List(n, mode, ref body) => {
            g.new_list(n, mode);
            for b in body {
                apply(g, b, r);
                if let (true, Op::Prim(_, vs)) = (AVOID_LIST_CURRENT_GAP && !SKIP_OFF.with(|s| s.get()), b) {
                    // Set what the primitive's last vertex left current, as separate calls.
                    if let Some(&([x, y], [cr, cg, cb, ca], [s, t])) = vs.last() {
                        g.color4f(cr, cg, cb, ca);
                        g.tex_coord2f(s, t);
                        g.normal3f(x, y, 1.0);
                    }
                }
            }
            g.end_list();
        }
        // Open gap: inside an open glBegin, ffvk replays a listed primitive whole; GL runs
        // its glBegin (an error), its vertices join the open primitive, its glEnd ends it.
        Op::CallList(_) if before != Some(false) && !SKIP_OFF.with(|s| s.get()) => {}
        Op::CallList(n) => g.call_list(n),
        Op::DeleteLists(n, r) => g.delete_lists(n, r),
        // Not while the Begin state is unknown (the binding would be unknown too).
        Op::BindFramebuffer(_, _) if r.in_begin.is_none() => {}
        Op::BindFramebuffer(t, n) => {
            g.bind_framebuffer(t, r.fb(n));
            if t == gl::FRAMEBUFFER && r.in_begin == Some(false) {
                r.bound = n;
            }
        }
        // Only with an FBO bound: RefGl's window is itself an FBO, so attaching to
        // "framebuffer 0" there changes its window instead of GL's INVALID_OPERATION.
        Op::FramebufferTexture(a, t, n, l) if r.bound != 0 => {
            let valid = t == gl::TEXTURE_2D && l == 0;
            if !wrong_format(a == gl::DEPTH_ATTACHMENT && n != 0) && !makes_depth_only(r, a, n != 0, valid) {
                g.framebuffer_texture_2d(gl::FRAMEBUFFER, a, t, n, l)
            }
        }
        Op::FramebufferRenderbuffer(a, n) if r.bound != 0 => {
            // Only renderbuffer 2 (RGBA8) is a colour image; renderbuffer 1 is depth.
            let valid = if a == gl::COLOR_ATTACHMENT0 { n == 2 } else { true };
            let wrong = a == gl::DEPTH_ATTACHMENT && n == 2;
            if !wrong_format(wrong) && !makes_depth_only(r, a, n != 0, valid) {
                g.framebuffer_renderbuffer(gl::FRAMEBUFFER, a, gl::RENDERBUFFER, r.rb(n))
            }
        }
        Op::FramebufferTexture(..) | Op::FramebufferRenderbuffer(..) => {}
        Op::CheckFramebuffer => r.trace.push(g.check_framebuffer_status(gl::FRAMEBUFFER)),
        Op::GetError => r.trace.push(g.get_error()),
    }
}

/// What a run observed: the trace and the images.
struct Outcome {
    trace: Vec<u32>,
    window: image::RgbaImage,
    /// The off-screen framebuffer's pixels when it is complete.
    fbo: Option<Vec<u8>>,
}

/// Runs `ops` and returns the trace: one value per GetError op (and per op when `each` is
/// set) and per query, then the drained final errors; and the final images.
fn run(g: &mut dyn Gl, ops: &[Op], each: bool) -> Outcome {
    let mut r = setup(g);
    for op in ops {
        apply(g, op, &mut r);
        if each && !matches!(op, Op::GetError) {
            r.trace.push(g.get_error());
        }
    }
    let mut trace = std::mem::take(&mut r.trace);
    // Drain, then close an open Begin and an open list, each with its error.
    trace.push(g.get_error());
    g.end();
    trace.push(g.get_error());
    g.end_list();
    trace.push(g.get_error());
    // Default pack state, so the read-backs below read what they say.
    g.pixel_store_i(gl::PACK_ALIGNMENT, 4);
    g.pixel_store_i(gl::PACK_ROW_LENGTH, 0);
    g.bind_framebuffer(gl::FRAMEBUFFER, r.fb(1));
    let status = g.check_framebuffer_status(gl::FRAMEBUFFER);
    trace.push(status);
    let fbo = (status == gl::FRAMEBUFFER_COMPLETE)
        .then(|| g.read_pixels(0, 0, FBO_SIZE, FBO_SIZE, gl::RGBA, gl::UNSIGNED_BYTE));
    g.bind_framebuffer(gl::FRAMEBUFFER, 0);
    let window = ffvk::snapshot(g, W, H).expect("snapshot of the window");
    trace.push(g.get_error());
    Outcome { trace, window, fbo }
}

static CASES: AtomicUsize = AtomicUsize::new(0);

/// Compares two images at the bar; on failure writes them and returns the reason.
fn judge(what: &str, ours: &image::RgbaImage, theirs: &image::RgbaImage) -> Result<(), TestCaseError> {
    let tol = Tolerance::DEFAULT;
    let (c, diff) = compare(ours, theirs, &tol);
    if c.bad_fraction <= tol.max_bad_fraction && c.mean <= tol.max_mean {
        return Ok(());
    }
    let dir = out_dir(&format!("fuzz/{what}"));
    let _ = ours.save(dir.join("ffvk.png"));
    let _ = theirs.save(dir.join("llvmpipe.png"));
    let _ = diff.save(dir.join("diff.png"));
    Err(TestCaseError::fail(format!(
        "{what} differs from real GL beyond {tol:?}: {c:?} (last failing images in {})",
        dir.display()
    )))
}

fn check(ops: &[Op], each: bool) -> Result<(), TestCaseError> {
    init_env();
    let n = CASES.fetch_add(1, Ordering::Relaxed) + 1;
    if n.is_multiple_of(100) {
        // Progress for long runs (shrinking steps count too).
        println!("fuzz: {n} cases run");
    }
    if std::env::var_os("FFVK_FUZZ_VERBOSE").is_some() {
        // Before the run: a crash (a signal, not a proptest failure) leaves its input here.
        eprintln!("fuzz: case {n}: each {each}, {ops:?}");
    }
    let theirs = {
        let mut r = ffvk_ref::RefGl::new_with_driver(W, H, ffvk_ref::Driver::Llvmpipe)
            .unwrap_or_else(|e| panic!("real GL (llvmpipe): {e}"));
        run(&mut r, ops, each)
    };
    let (mut ctx, log) = validated_context(W, H);
    let ours = run(&mut ctx, ops, each);
    ctx.finish();
    let backend = ctx.last_backend_error().map(str::to_owned);
    // Device liveness and the clean log (leaks included); a panic here fails the case.
    teardown(ctx, &log);
    prop_assert!(backend.is_none(), "backend error: {:?}", backend);
    prop_assert_eq!(&ours.trace, &theirs.trace, "glGetError / query sequence differs from real GL");
    judge("window", &ours.window, &theirs.window)?;
    if let (Some(a), Some(b)) = (&ours.fbo, &theirs.fbo) {
        let img = |p: &Vec<u8>| image::RgbaImage::from_raw(FBO_SIZE as u32, FBO_SIZE as u32, p.clone());
        match (img(a), img(b)) {
            (Some(a), Some(b)) => judge("framebuffer object", &a, &b)?,
            _ => prop_assert!(false, "FBO read-back sizes {} and {}", a.len(), b.len()),
        }
    }
    Ok(())
}

/// Cases of this run: `PROPTEST_CASES`, at least [`MIN_CASES`].
fn cases() -> u32 {
    let asked = std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(DEFAULT_CASES);
    if asked < MIN_CASES {
        println!("fuzz: PROPTEST_CASES={asked} raised to the minimum of {MIN_CASES}");
    }
    asked.max(MIN_CASES)
}

/// The default seed: fixed, so every suite run checks the same cases. A random seed per
/// run let the reference crash the suite: Mesa 22.3's llvmpipe dies (SIGSEGV, a stale object
/// read inside swrast_dri.so, in glBegin or glReadPixels) on roughly one generated case in
/// a thousand, about half the times that case runs; this seed's cases ran clean repeatedly.
const DEFAULT_SEED: u64 = 20261220;

/// The run's seed: `FFVK_FUZZ_SEED=<n>`, `FFVK_FUZZ_SEED=random` for a fresh one, else
/// [`DEFAULT_SEED`]; printed so a failure can be replayed.
fn seed() -> u64 {
    let asked = std::env::var("FFVK_FUZZ_SEED").ok();
    let seed = match asked.as_deref() {
        None => DEFAULT_SEED,
        Some(v) => v.parse().ok().unwrap_or_else(|| {
            use std::hash::{BuildHasher, Hasher};
            let mut h = std::collections::hash_map::RandomState::new().build_hasher();
            h.write_u128(
                std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_nanos()),
            );
            h.finish()
        }),
    };
    println!("fuzz: seed {seed} (replay with FFVK_FUZZ_SEED={seed})");
    seed
}

/// The property run, in a child process of this test binary. The reference (Mesa 22.3's
/// llvmpipe) sometimes dies with SIGSEGV inside swrast_dri.so on a case that passes when
/// run again (see [`DEFAULT_SEED`]); such a death, and only that, is retried (at most
/// twice, each retry printed). A mismatch, a panic or any other exit fails at once.
#[test]
fn random_call_sequences_match_real_gl() {
    let exe = std::env::current_exe().expect("test executable");
    for attempt in 1..=3 {
        let out = std::process::Command::new(&exe)
            .args(["random_call_sequences_in_this_process", "--exact", "--ignored", "--nocapture"])
            .output()
            .expect("run the fuzz child");
        let text = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
        println!("{text}");
        use std::os::unix::process::ExitStatusExt;
        match out.status.signal() {
            Some(sig) if sig == 11 && attempt < 3 => {
                println!("fuzz: attempt {attempt}: the process died of SIGSEGV (in the reference, llvmpipe); again");
            }
            _ => {
                assert!(out.status.success(), "fuzz child failed ({}): see above", out.status);
                assert!(text.contains("1 passed"), "fuzz child ran no test: see above");
                return;
            }
        }
    }
}

/// The property run itself; [`random_call_sequences_match_real_gl`] runs it in a child.
#[test]
#[ignore = "run through random_call_sequences_match_real_gl (a child process)"]
fn random_call_sequences_in_this_process() {
    let cases = cases();
    let config = ProptestConfig {
        cases,
        rng_seed: RngSeed::Fixed(seed()),
        // Relative to the package root (cargo runs tests there): tests/proptest-regressions.
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct("proptest-regressions/fuzz.txt"))),
        ..ProptestConfig::default()
    };
    let start = std::time::Instant::now();
    let mut runner = TestRunner::new(config);
    let strategy = (proptest::collection::vec(op(), 1..40), any::<bool>());
    let result = runner.run(&strategy, |(ops, each)| check(&ops, each));
    let run = CASES.load(Ordering::Relaxed);
    println!("fuzz: {run} cases (shrinking included) in {:.1} s", start.elapsed().as_secs_f64());
    if let Err(e) = result {
        panic!("{e}");
    }
    assert!(run >= cases as usize, "only {run} of {cases} cases ran");
}

/// Earlier failures, kept as explicit sequences (the persisted seeds above generate
/// different sequences once the alphabet changes).
#[test]
fn regressions() {
    let cases: Vec<(Vec<Op>, bool)> = vec![
        // TexEnv(TEXTURE_ENV, COMBINE_RGB, 1): INVALID_ENUM on GL (1 is not a combine mode).
        (vec![Op::TexEnv(gl::TEXTURE_ENV, gl::COMBINE_RGB, 1)], false),
        // glBegin(GL_PATCHES) on an incomplete FBO: INVALID_FRAMEBUFFER_OPERATION first (Mesa).
        (vec![Op::BindFramebuffer(gl::FRAMEBUFFER, 2), Op::Begin(0xE)], false),
    ];
    for (ops, each) in cases {
        if let Err(e) = check(&ops, each) {
            panic!("regression {ops:?}: {e}");
        }
    }
}

/// Gaps the fuzzer found that are fixed, checked on every run with the generator's
/// avoidance off.
#[test]
fn fixed_gaps() {
    for (what, ops) in [
        ("glCallList(0) records INVALID_VALUE", vec![Op::CallList(0)]),
        (
            "glBegin with an incomplete FBO bound records INVALID_FRAMEBUFFER_OPERATION",
            vec![Op::BindFramebuffer(gl::FRAMEBUFFER, 2), Op::Begin(gl::POINTS), Op::End],
        ),
        (
            "a depth renderbuffer as colour attachment makes the FBO incomplete",
            vec![
                Op::BindFramebuffer(gl::FRAMEBUFFER, 2),
                Op::FramebufferRenderbuffer(gl::COLOR_ATTACHMENT0, 1),
                Op::CheckFramebuffer,
                Op::DrawArrays(gl::TRIANGLE_FAN, 0, 12),
            ],
        ),
        (
            "glFramebufferTexture2D(bad attachment, cube face of a 2D texture): INVALID_OPERATION first",
            vec![
                Op::BindFramebuffer(gl::FRAMEBUFFER, 1),
                Op::FramebufferTexture(0x1234, gl::TEXTURE_CUBE_MAP_POSITIVE_X, FBO_TEX, 0),
                Op::GetError,
            ],
        ),
        (
            "glFramebufferTexture2D(COLOR_ATTACHMENT0, bad target, a 2D texture): INVALID_ENUM",
            vec![
                Op::BindFramebuffer(gl::FRAMEBUFFER, 2),
                Op::FramebufferTexture(gl::COLOR_ATTACHMENT0, 0x1234, FBO_TEX, 0),
                Op::GetError,
            ],
        ),
        (
            "glViewport(0, 0, 0, 0) then a draw: no validation message",
            vec![Op::Viewport(0, 0, 0, 0), Op::DrawArrays(gl::TRIANGLES, 0, 3)],
        ),
    ] {
        if let Err(e) = check_unskipped(&ops) {
            panic!("{what}: {e}");
        }
    }
}

/// Differences the fuzzer found that are still open; the generator avoids them
/// (`SKIP_INCOMPLETE_FBO_USE`, no depth-only FBO, list attributes repeated after
/// primitives). Run with `-- --ignored` to check a fix, then move the entry to
/// [`fixed_gaps`] (re-checked 2026-12-20: glCallList(0), glBegin on an incomplete FBO, a
/// depth renderbuffer as colour, glFramebufferTexture2D's error order and a zero
/// viewport now match llvmpipe and moved there).
#[test]
#[ignore = "open gaps found by the fuzzer: a depth-only FBO is unsupported, draws after a list that set glColor outside and inside glBegin use the outside colour on llvmpipe (a Mesa inconsistency), points on pixel corners land one pixel off, glCallList inside an open glBegin, glReadPixels' error for an invalid format on an FBO, 0x0 levels count as undefined, a nested glBegin draws differently"]
fn known_gaps() {
    let mut failures = Vec::new();
    for (what, ops) in [
        (
            "depth-only FBO: Mesa FRAMEBUFFER_COMPLETE, ffvk FRAMEBUFFER_UNSUPPORTED",
            vec![
                Op::BindFramebuffer(gl::FRAMEBUFFER, 2),
                Op::FramebufferRenderbuffer(gl::DEPTH_ATTACHMENT, 1),
                Op::CheckFramebuffer,
            ],
        ),
        (
            "current colour after calling a list that sets glColor outside, then inside glBegin/glEnd: \
             llvmpipe keeps the outside one, ffvk the inside one",
            vec![
                Op::List(
                    1,
                    gl::COMPILE,
                    vec![
                        Op::Color(0.0, 0.0, 0.0, 0.0),
                        Op::Prim(gl::POINTS, vec![([0.0, 0.0], [0.0, 0.0, 0.0, 0.2], [0.0, 0.0])]),
                    ],
                ),
                Op::CallList(1),
                Op::DrawArrays(gl::TRIANGLE_FAN, 0, 12),
            ],
        ),
        (
            "size-1 points exactly on pixel corners: GL 2.1 §3.4.1 lights pixel floor(x), ffvk the one below-left",
            vec![Op::Prim(
                gl::POINTS,
                (0..8)
                    .map(|k| ([k as f32 / 8.0 - 0.5 - OFF, 0.25 - k as f32 / 16.0 - OFF], [1.0; 4], [0.0; 2]))
                    .collect(),
            )],
        ),
        (
            "glCallList of a listed primitive inside an open glBegin: GL merges it into the open one",
            vec![
                Op::List(
                    3,
                    gl::COMPILE,
                    vec![Op::Prim(
                        gl::LINES,
                        vec![([-0.9, -0.9], [1.0; 4], [0.0; 2]), ([0.9, 0.8], [1.0; 4], [0.0; 2])],
                    )],
                ),
                Op::Begin(gl::POINTS),
                Op::CallList(3),
            ],
        ),
        (
            "glReadPixels with an invalid format from an FBO: Mesa INVALID_OPERATION, ffvk INVALID_ENUM",
            vec![
                Op::BindFramebuffer(gl::FRAMEBUFFER, 1),
                Op::ReadPixels { x: 0, y: 0, w: 1, h: 1, format: 0x1234, ty: gl::UNSIGNED_BYTE },
                Op::GetError,
            ],
        ),
        (
            "glTexSubImage2D(0×0) on a 0×0 level made by glCopyTexImage2D: Mesa no error, ffvk INVALID_OPERATION",
            vec![
                Op::CopyTexImage { target: gl::TEXTURE_2D, level: 1, internal: gl::RGBA, x: 0, y: 0, w: 0, h: 0 },
                Op::TexSubImage { level: 1, x: 0, y: 0, w: 0, h: 0, format: gl::RGBA },
                Op::GetError,
            ],
        ),
        (
            "glBegin inside an open GL_LINE_LOOP, one more vertex, glEnd: ffvk draws the loop, llvmpipe nothing",
            vec![
                Op::Begin(gl::LINE_LOOP),
                Op::Vertex(0.0, 0.0),
                Op::Vertex(0.0, 0.0),
                Op::Vertex(0.0, 0.0),
                Op::Prim(gl::POINTS, vec![([0.0, 0.63], [0.0; 4], [0.0; 2])]),
            ],
        ),
    ] {
        match std::panic::catch_unwind(|| check_unskipped(&ops)) {
            Ok(Ok(())) => {}
            Ok(Err(e)) => failures.push(format!("{what}: {e}")),
            Err(_) => failures.push(format!("{what}: panicked (see above)")),
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// [`check`] with the avoidance of the incomplete- and depth-only-FBO gaps off.
fn check_unskipped(ops: &[Op]) -> Result<(), TestCaseError> {
    SKIP_OFF.with(|s| s.set(true));
    let r = check(ops, true);
    SKIP_OFF.with(|s| s.set(false));
    r
}

thread_local! {
    static SKIP_OFF: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}
