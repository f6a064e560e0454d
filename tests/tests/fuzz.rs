//! Issue 8 item 2: random call sequences (valid and invalid) through the facade, run on a
//! fresh ffvk context (under validation) and a fresh real-GL context (Mesa llvmpipe).
//! Properties: no panic, no validation message (checked after the context is dropped),
//! no backend error, and the same glGetError sequence as real GL.
//!
//! 64 cases by default (a few seconds); the long run:
//!
//! ```text
//! PROPTEST_CASES=5000 cargo test -p ffvk-tests --test fuzz -- --nocapture
//! ```
//!
//! Failures are persisted in `tests/proptest-regressions/fuzz.txt` (checked in) and
//! replayed first on every run.
//!
//! Left out of the generated calls, as deliberate differences (see error_parity.rs):
//! display lists, pixel buffers shorter than the image, texture borders, packed pixel types,
//! negative `first` in glDrawArrays, and the adjacency primitive modes.

use std::sync::atomic::{AtomicUsize, Ordering};

use ffvk::{gl, ContextExt, Gl};
use ffvk_tests::{assert_clean, init_env};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

const W: u32 = 16;
const H: u32 = 16;

#[derive(Clone, Debug)]
enum Op {
    Enable(u32),
    Disable(u32),
    MatrixMode(u32),
    Push,
    Pop,
    LoadIdentity,
    Translate(f32),
    Rotate(f32),
    Begin(u32),
    Vertex(f32, f32),
    End,
    GenTextures(i32),
    Bind(u32, u32),
    Delete(u32),
    TexImage { target: u32, level: i32, internal: i32, w: i32, h: i32, format: u32, ty: u32 },
    TexParameter(u32, u32, i32),
    TexEnv(u32, u32, i32),
    TexGen(u32, u32, i32),
    Clear(u32),
    DrawArrays(u32, i32, i32),
    CopyTexImage { target: u32, level: i32, internal: u32, x: i32, y: i32, w: i32, h: i32 },
    ReadPixels { x: i32, y: i32, w: i32, h: i32, format: u32, ty: u32 },
    GetError,
}

fn pick(v: &'static [u32]) -> impl Strategy<Value = u32> {
    proptest::sample::select(v)
}

const CAPS: &[u32] = &[
    gl::DEPTH_TEST,
    gl::BLEND,
    gl::CULL_FACE,
    gl::LIGHTING,
    gl::LIGHT0,
    gl::TEXTURE_2D,
    gl::TEXTURE_CUBE_MAP,
    gl::TEXTURE_GEN_S,
    gl::ALPHA_TEST,
    gl::SCISSOR_TEST,
    gl::VERTEX_ARRAY,
    0x1234,
    gl::TEXTURE_ENV,
    gl::MODELVIEW,
];
const MODES: &[u32] = &[gl::MODELVIEW, gl::PROJECTION, gl::TEXTURE, gl::TEXTURE_2D, 0x1234];
const PRIMS: &[u32] = &[gl::POINTS, gl::LINES, gl::TRIANGLES, gl::QUADS, gl::POLYGON, gl::TRIANGLE_FAN, 0xE, 0x1234];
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
    gl::REPEAT as i32,
    gl::CLAMP_TO_EDGE as i32,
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

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        3 => pick(CAPS).prop_map(Op::Enable),
        2 => pick(CAPS).prop_map(Op::Disable),
        2 => pick(MODES).prop_map(Op::MatrixMode),
        3 => Just(Op::Push),
        3 => Just(Op::Pop),
        1 => Just(Op::LoadIdentity),
        1 => (-2.0f32..2.0).prop_map(Op::Translate),
        1 => (-90.0f32..90.0).prop_map(Op::Rotate),
        3 => pick(PRIMS).prop_map(Op::Begin),
        3 => (-1.0f32..1.0, -1.0f32..1.0).prop_map(|(x, y)| Op::Vertex(x, y)),
        3 => Just(Op::End),
        1 => (-1i32..3).prop_map(Op::GenTextures),
        3 => (pick(TARGETS), 0u32..4).prop_map(|(t, n)| Op::Bind(t, n)),
        1 => (0u32..4).prop_map(Op::Delete),
        4 => (pick(IMAGE_TARGETS), -1i32..4, pick(INTERNALS), -1i32..6, -1i32..6, pick(FORMATS), pick(TYPES))
            .prop_map(|(target, level, internal, w, h, format, ty)| Op::TexImage { target, level, internal: internal as i32, w, h, format, ty }),
        3 => (pick(TARGETS), pick(TEX_PNAMES), proptest::sample::select(TEX_VALUES)).prop_map(|(t, p, v)| Op::TexParameter(t, p, v)),
        2 => (pick(&[gl::TEXTURE_ENV, gl::TEXTURE_2D]), pick(ENV_PNAMES), proptest::sample::select(ENV_VALUES))
            .prop_map(|(t, p, v)| Op::TexEnv(t, p, v)),
        2 => (pick(&[gl::S, gl::T, gl::R, gl::Q, 0x1234]), pick(&[gl::TEXTURE_GEN_MODE, gl::OBJECT_PLANE, 0x1234]), proptest::sample::select(GEN_VALUES))
            .prop_map(|(c, p, v)| Op::TexGen(c, p, v)),
        2 => pick(&[gl::COLOR_BUFFER_BIT, gl::DEPTH_BUFFER_BIT, gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT, 0x1]).prop_map(Op::Clear),
        2 => (pick(PRIMS), 0i32..4, -1i32..8).prop_map(|(m, f, c)| Op::DrawArrays(m, f, c)),
        2 => (pick(IMAGE_TARGETS), -1i32..3, pick(COPY_INTERNALS), -4i32..20, -4i32..20, -1i32..6, -1i32..6)
            .prop_map(|(target, level, internal, x, y, w, h)| Op::CopyTexImage { target, level, internal, x, y, w, h }),
        2 => (-4i32..20, -4i32..20, -1i32..5, -1i32..5, pick(&[gl::RGBA, gl::RGB, gl::LUMINANCE, 0x1234]), pick(&[gl::UNSIGNED_BYTE, gl::FLOAT, 0x1234]))
            .prop_map(|(x, y, w, h, format, ty)| Op::ReadPixels { x, y, w, h, format, ty }),
        3 => Just(Op::GetError),
    ]
}

/// Vertex array shared by all draws (12 vertices, so first + count always stays inside).
const VERTS: [f32; 24] = [
    -1.0, -1.0, 1.0, -1.0, 0.0, 1.0, -0.5, -0.5, 0.5, -0.5, 0.0, 0.5, -1.0, 1.0, 1.0, 1.0, 0.2, 0.2, 0.8, 0.1, 0.3,
    0.9, -0.4, 0.6,
];

/// Runs `ops` and returns the glGetError sequence: one value per GetError op (and per op
/// when `each` is set), then the drained final error.
fn run(g: &mut dyn Gl, ops: &[Op], each: bool) -> Vec<u32> {
    let mut errs = Vec::new();
    g.vertex_pointer(2, 0, &VERTS);
    g.enable_client_state(gl::VERTEX_ARRAY);
    // Enough bytes for any generated image under any generated format and type.
    let data = vec![128u8; 6 * 6 * 16];
    for op in ops {
        match *op {
            Op::Enable(c) => g.enable(c),
            Op::Disable(c) => g.disable(c),
            Op::MatrixMode(m) => g.matrix_mode(m),
            Op::Push => g.push_matrix(),
            Op::Pop => g.pop_matrix(),
            Op::LoadIdentity => g.load_identity(),
            Op::Translate(x) => g.translate_f(x, 0.0, 0.0),
            Op::Rotate(a) => g.rotate_f(a, 0.0, 0.0, 1.0),
            Op::Begin(m) => g.begin(m),
            Op::Vertex(x, y) => g.vertex2f(x, y),
            Op::End => g.end(),
            Op::GenTextures(n) => {
                g.gen_textures(n);
            }
            Op::Bind(t, n) => g.bind_texture(t, n),
            Op::Delete(n) => g.delete_textures(&[n]),
            Op::TexImage { target, level, internal, w, h, format, ty } => {
                g.tex_image_2d(target, level, internal, w, h, 0, format, ty, Some(&data))
            }
            Op::TexParameter(t, p, v) => g.tex_parameter_i(t, p, v),
            Op::TexEnv(t, p, v) => g.tex_env_i(t, p, v),
            Op::TexGen(c, p, v) => g.tex_gen_i(c, p, v),
            Op::Clear(m) => g.clear(m),
            Op::DrawArrays(m, f, c) => g.draw_arrays(m, f, c),
            Op::CopyTexImage { target, level, internal, x, y, w, h } => {
                g.copy_tex_image_2d(target, level, internal, x, y, w, h, 0)
            }
            Op::ReadPixels { x, y, w, h, format, ty } => {
                g.read_pixels(x, y, w, h, format, ty);
            }
            Op::GetError => errs.push(g.get_error()),
        }
        if each && !matches!(op, Op::GetError) {
            errs.push(g.get_error());
        }
    }
    // Close an open Begin so the final glGetError is meaningful.
    g.end();
    errs.push(g.get_error());
    errs.push(g.get_error());
    errs
}

static CASES: AtomicUsize = AtomicUsize::new(0);

fn check(ops: &[Op], each: bool) -> Result<(), TestCaseError> {
    let n = CASES.fetch_add(1, Ordering::Relaxed) + 1;
    if n.is_multiple_of(100) {
        // Progress for long runs (shrinking steps count too).
        println!("fuzz: {n} cases run");
    }
    let theirs = {
        let mut r = ffvk_ref::RefGl::new(W, H).map_err(|e| TestCaseError::fail(format!("real GL: {e}")))?;
        run(&mut r, ops, each)
    };
    let opts = ffvk::Options { validation: true, ..ffvk::Options::new(W, H) };
    let mut ctx = ffvk::create(&opts).map_err(|e| TestCaseError::fail(format!("ffvk: {e}")))?;
    let log = ctx.messages();
    let ours = run(&mut ctx, ops, each);
    ctx.finish();
    let backend = ctx.last_backend_error().map(str::to_owned);
    drop(ctx);
    prop_assert!(backend.is_none(), "backend error: {:?}", backend);
    let clean = std::panic::catch_unwind(|| assert_clean(&log));
    prop_assert!(clean.is_ok(), "validation messages (see stderr)");
    prop_assert_eq!(ours, theirs, "glGetError sequence differs from real GL");
    Ok(())
}

fn config() -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(64);
    ProptestConfig {
        cases,
        // Relative to the package root (cargo runs tests there): tests/proptest-regressions.
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct("proptest-regressions/fuzz.txt"))),
        ..ProptestConfig::default()
    }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn random_call_sequences_match_real_gl(ops in proptest::collection::vec(op(), 1..40), each in any::<bool>()) {
        init_env();
        check(&ops, each)?;
    }
}
