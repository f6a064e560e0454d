//! The GL core under generated GL call sequences with extreme
//! arguments — sizes, counts, NaN and infinities, out-of-range enums, object names, glGen*
//! counts — run through the GL-named facade on ffvk under the validation layer (with
//! synchronization validation). Every case must end without a panic, without a validation
//! message (the harness's teardown, leaks included), with resident memory under a cap, and
//! with the glGetError sequence (plus framebuffer statuses) of real GL on llvmpipe for the
//! calls real GL defines.
//!
//! Calls whose outcome is implementation-dependent (glGen* of 2^31 - 1 names, glGenLists
//! of 2^30, pack row lengths of 2^31: real GL would try to allocate them) run on ffvk
//! only; the comparison stops at the first of them, the other checks go on to the end.
//!
//! Case count: PROPTEST_CASES (default 16), never fewer than [`MIN_CASES`], so that
//! PROPTEST_CASES=0 does not pass vacuously.
//!
//! ```text
//! PROPTEST_CASES=500 cargo test -p ffvk-tests --test hostile -- --nocapture
//! ```

use std::sync::atomic::{AtomicUsize, Ordering};

use ffvk::{gl, Gl};
use ffvk_ref::{Driver, RefGl};
use ffvk_tests::{init_env, teardown, validated_context};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

const W: u32 = 16;
const H: u32 = 16;
/// The fewest cases a run checks, whatever PROPTEST_CASES says.
const MIN_CASES: u32 = 8;
/// Resident memory a case may add (KiB): far below what any of the extreme arguments
/// would allocate if taken at face value (8 GiB for glGenTextures(2^31 - 1)).
const RSS_GROWTH_CAP_KIB: u64 = 1024 * 1024;

static RAN: AtomicUsize = AtomicUsize::new(0);

/// One generated GL call.
#[derive(Clone, Debug)]
enum Op {
    Viewport(i32, i32, i32, i32),
    Scissor(i32, i32, i32, i32),
    DepthRange(f64, f64),
    ClearDepth(f64),
    ClearColor(f32, f32, f32, f32),
    PointSize(f32),
    LineWidth(f32),
    Clear(u32),
    Enable(u32, bool),
    TexImage(u32, i32, i32, i32, i32, i32, u32, u32),
    TexSubImage(i32, i32, i32, i32, i32, u32, u32),
    TexParameter(u32, u32, f32),
    BindTexture(u32, u32),
    GenTextures(i32),
    DeleteTextures(Vec<u32>),
    ReadPixels(i32, i32, i32, i32, u32, u32),
    DrawPixels(i32, i32, u32, u32),
    CopyTexImage(u32, i32, u32, i32, i32, i32),
    CopyTexSubImage(i32, i32, i32, i32, i32),
    VertexArray(bool),
    DrawArrays(u32, i32, i32),
    DrawElements(u32, i32, u32),
    Immediate(u32, Vec<(f32, f32)>),
    Lists(u8, u32, i32),
    Stack(u8),
    PixelStore(u32, i32),
    GenFramebuffers(i32),
    BindFramebuffer(u32),
    GenRenderbuffers(i32),
    BindRenderbuffer(u32),
    RenderbufferStorage(u32, i32, i32),
    AttachRenderbuffer(u32, u32, u32),
    AttachTexture(u32, u32, u32, i32),
    CheckStatus,
    LevelParameter(u32, i32, u32),
}

impl Op {
    /// Whether real GL defines the outcome the same way ffvk does (else ffvk only).
    fn defined(&self) -> bool {
        match *self {
            Op::GenTextures(n) | Op::GenFramebuffers(n) | Op::GenRenderbuffers(n) => n < 1024,
            // Mesa creates (and deletes) huge list ranges name by name: seconds to minutes.
            Op::Lists(1 | 4, _, range) => range < 1 << 16,
            Op::PixelStore(_, v) => v <= 16,
            // Mesa's read clipping overflows there and crashes (SIGSEGV, measured).
            Op::ReadPixels(x, y, w, h, ..) => x.checked_add(w.min(8)).and(y.checked_add(h.min(8))).is_some(),
            _ => true,
        }
    }
}

/// How many leading ops real GL's error sequence is compared over: up to the first op
/// whose outcome is implementation-dependent ([`Op::defined`]), or the first draw while a
/// display list may be open in COMPILE_AND_EXECUTE mode — Mesa executes such geometry
/// only when the next command flushes it, so a draw's errors (an incomplete framebuffer's)
/// are recorded by a later call; GL and ffvk record them at the draw.
fn comparable(ops: &[Op]) -> usize {
    let mut open = false;
    for (i, op) in ops.iter().enumerate() {
        let draws = matches!(op, Op::Immediate(..) | Op::DrawArrays(..) | Op::DrawElements(..));
        if !op.defined() || (open && draws) {
            return i;
        }
        match *op {
            Op::Lists(0, l, _) if l != 0 => open = true,
            Op::Lists(2, ..) => open = false,
            _ => {}
        }
    }
    ops.len()
}

fn int() -> impl Strategy<Value = i32> {
    prop_oneof![
        Just(0),
        Just(1),
        Just(-1),
        Just(4),
        Just(17),
        Just(i32::MAX),
        Just(i32::MIN),
        Just(1 << 20),
        Just(100_000),
        -40..40i32,
    ]
}

/// Image sizes: small, negative, or beyond both implementations' limits (ffvk 8192,
/// llvmpipe 16384), never between them.
fn size() -> impl Strategy<Value = i32> {
    prop_oneof![Just(0), Just(1), Just(-1), Just(3), Just(8), Just(1 << 20), Just(i32::MAX), Just(i32::MIN)]
}

fn float() -> impl Strategy<Value = f32> {
    prop_oneof![
        Just(f32::NAN),
        Just(f32::INFINITY),
        Just(f32::NEG_INFINITY),
        Just(f32::MAX),
        Just(-f32::MAX),
        Just(0.0),
        Just(-0.0),
        Just(1e-40),
        -4.0..4.0f32,
    ]
}

fn double() -> impl Strategy<Value = f64> {
    float().prop_map(f64::from)
}

/// Enums from a set (valid for some calls, wrong for others) or no enum at all.
fn any_enum(valid: &'static [u32]) -> impl Strategy<Value = u32> {
    prop_oneof![4 => proptest::sample::select(valid), 1 => Just(0x1234u32), 1 => Just(u32::MAX), 1 => Just(0u32)]
}

// glDrawArrays counts stay small: with no vertex array enabled llvmpipe still walks all
// 2^31 - 1 vertices (minutes), where ffvk draws nothing at once.

/// Object names: the ones a small program generates, 0, and extremes.
fn name() -> impl Strategy<Value = u32> {
    prop_oneof![0..6u32, Just(u32::MAX), Just(u32::MAX - 1), Just(1 << 31)]
}

const CAPS: &[u32] = &[
    gl::DEPTH_TEST,
    gl::BLEND,
    gl::CULL_FACE,
    gl::SCISSOR_TEST,
    gl::TEXTURE_2D,
    gl::TEXTURE_CUBE_MAP,
    gl::LIGHTING,
    gl::LIGHT0,
    gl::ALPHA_TEST,
    gl::NORMALIZE,
    gl::COLOR_MATERIAL,
    gl::TEXTURE_GEN_S,
];
const TARGETS: &[u32] = &[
    gl::TEXTURE_2D,
    gl::TEXTURE_CUBE_MAP,
    gl::TEXTURE_CUBE_MAP_POSITIVE_X,
    gl::PROXY_TEXTURE_2D,
    gl::PROXY_TEXTURE_CUBE_MAP,
];
/// Colour formats and types ffvk converts (the index, depth and packed ones are left to
/// the error-parity table: ffvk refuses them deliberately), plus BITMAP.
const FORMATS: &[u32] =
    &[gl::RGBA, gl::RGB, gl::LUMINANCE, gl::ALPHA, gl::LUMINANCE_ALPHA, gl::BGRA, gl::RED, gl::UNSIGNED_BYTE];
const TYPES: &[u32] = &[gl::UNSIGNED_BYTE, gl::FLOAT, gl::UNSIGNED_SHORT, gl::BYTE, gl::INT, gl::BITMAP, gl::RGBA];
const INTERNALS: &[u32] = &[gl::RGBA, gl::RGB, gl::RGBA8, gl::LUMINANCE8, gl::ALPHA, 4, 3, 5];
const MODES: &[u32] = &[gl::POINTS, gl::LINES, gl::TRIANGLES, gl::QUADS, gl::POLYGON, gl::TRIANGLE_FAN];
const INDEX_TYPES: &[u32] = &[gl::UNSIGNED_BYTE, gl::UNSIGNED_SHORT, gl::UNSIGNED_INT, gl::FLOAT, gl::INT];
const TEX_PNAMES: &[u32] = &[
    gl::TEXTURE_MIN_FILTER,
    gl::TEXTURE_MAG_FILTER,
    gl::TEXTURE_WRAP_S,
    gl::TEXTURE_MIN_LOD,
    gl::TEXTURE_MAX_LOD,
    gl::TEXTURE_LOD_BIAS,
    gl::TEXTURE_BASE_LEVEL,
    gl::TEXTURE_MAX_LEVEL,
];
const STORE_PNAMES: &[u32] = &[
    gl::UNPACK_ALIGNMENT,
    gl::UNPACK_ROW_LENGTH,
    gl::UNPACK_SKIP_ROWS,
    gl::PACK_ALIGNMENT,
    gl::PACK_ROW_LENGTH,
    gl::PACK_SKIP_PIXELS,
];
/// Renderbuffer formats both implementations treat alike.
const RB_FORMATS: &[u32] = &[gl::RGBA8, gl::RGB, gl::DEPTH_COMPONENT24, gl::DEPTH_COMPONENT16];
const LEVEL_PNAMES: &[u32] = &[gl::TEXTURE_WIDTH, gl::TEXTURE_HEIGHT, gl::TEXTURE_INTERNAL_FORMAT];

/// Levels both implementations agree on (ffvk has 14, llvmpipe 15: level 14 differs).
fn level() -> impl Strategy<Value = i32> {
    prop_oneof![Just(0), Just(1), Just(2), Just(-1), Just(13), Just(20), Just(i32::MAX), Just(i32::MIN)]
}

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        (int(), int(), int(), int()).prop_map(|(x, y, w, h)| Op::Viewport(x, y, w, h)),
        (int(), int(), int(), int()).prop_map(|(x, y, w, h)| Op::Scissor(x, y, w, h)),
        (double(), double()).prop_map(|(n, f)| Op::DepthRange(n, f)),
        double().prop_map(Op::ClearDepth),
        (float(), float(), float(), float()).prop_map(|(r, g, b, a)| Op::ClearColor(r, g, b, a)),
        float().prop_map(Op::PointSize),
        float().prop_map(Op::LineWidth),
        prop_oneof![
            Just(gl::COLOR_BUFFER_BIT),
            Just(gl::DEPTH_BUFFER_BIT | gl::COLOR_BUFFER_BIT),
            Just(1u32),
            any::<u32>()
        ]
        .prop_map(Op::Clear),
        (any_enum(CAPS), any::<bool>()).prop_map(|(c, on)| Op::Enable(c, on)),
        (
            any_enum(TARGETS),
            level(),
            any_enum(INTERNALS),
            size(),
            size(),
            prop_oneof![Just(0), Just(2), Just(-1)],
            any_enum(FORMATS),
            any_enum(TYPES)
        )
            .prop_map(|(t, l, i, w, h, b, f, ty)| Op::TexImage(t, l, i as i32, w, h, b, f, ty)),
        (level(), int(), int(), size(), size(), any_enum(FORMATS), any_enum(TYPES))
            .prop_map(|(l, x, y, w, h, f, t)| Op::TexSubImage(l, x, y, w, h, f, t)),
        (
            any_enum(&[gl::TEXTURE_2D, gl::TEXTURE_CUBE_MAP]),
            any_enum(TEX_PNAMES),
            prop_oneof![
                float(),
                Just(gl::LINEAR as f32),
                Just(gl::NEAREST_MIPMAP_LINEAR as f32),
                Just(gl::CLAMP_TO_EDGE as f32)
            ]
        )
            .prop_map(|(t, p, v)| Op::TexParameter(t, p, v)),
        (any_enum(&[gl::TEXTURE_2D, gl::TEXTURE_CUBE_MAP]), name()).prop_map(|(t, n)| Op::BindTexture(t, n)),
        prop_oneof![-2..4i32, Just(i32::MAX), Just(1 << 30)].prop_map(Op::GenTextures),
        proptest::collection::vec(name(), 0..4).prop_map(Op::DeleteTextures),
        (int(), int(), size(), size(), any_enum(FORMATS), any_enum(TYPES))
            .prop_map(|(x, y, w, h, f, t)| Op::ReadPixels(x, y, w, h, f, t)),
        (size(), size(), any_enum(FORMATS), any_enum(TYPES)).prop_map(|(w, h, f, t)| Op::DrawPixels(w, h, f, t)),
        (any_enum(TARGETS), level(), any_enum(INTERNALS), int(), int(), size())
            .prop_map(|(t, l, i, x, w, h)| Op::CopyTexImage(t, l, i, x, w, h)),
        (level(), int(), int(), size(), size()).prop_map(|(l, x, y, w, h)| Op::CopyTexSubImage(l, x, y, w, h)),
        any::<bool>().prop_map(Op::VertexArray),
        (any_enum(MODES), 0..4i32, prop_oneof![Just(-1), Just(0), Just(3), Just(100), Just(4096)])
            .prop_map(|(m, f, c)| Op::DrawArrays(m, f, c)),
        (any_enum(MODES), prop_oneof![Just(-1), Just(0), Just(3), Just(6)], any_enum(INDEX_TYPES))
            .prop_map(|(m, c, t)| Op::DrawElements(m, c, t)),
        (any_enum(MODES), proptest::collection::vec((float(), float()), 0..5)).prop_map(|(m, v)| Op::Immediate(m, v)),
        (0..6u8, 0..4u32, prop_oneof![Just(-1), Just(0), Just(1), Just(3), Just(1 << 30), Just(i32::MAX)])
            .prop_map(|(k, l, r)| Op::Lists(k, l, r)),
        (0..8u8).prop_map(Op::Stack),
        (any_enum(STORE_PNAMES), prop_oneof![int(), Just(8), Just(2)]).prop_map(|(p, v)| Op::PixelStore(p, v)),
        prop_oneof![-1..3i32, Just(i32::MAX)].prop_map(Op::GenFramebuffers),
        name().prop_map(Op::BindFramebuffer),
        prop_oneof![-1..3i32, Just(i32::MAX)].prop_map(Op::GenRenderbuffers),
        name().prop_map(Op::BindRenderbuffer),
        (any_enum(RB_FORMATS), size(), size()).prop_map(|(f, w, h)| Op::RenderbufferStorage(f, w, h)),
        (1..4u32, any_enum(&[gl::COLOR_ATTACHMENT0, gl::DEPTH_ATTACHMENT]), name())
            .prop_map(|(f, a, r)| Op::AttachRenderbuffer(f, a, r)),
        (1..4u32, any_enum(&[gl::TEXTURE_2D, gl::TEXTURE_CUBE_MAP_NEGATIVE_Z]), name(), level())
            .prop_map(|(f, t, n, l)| Op::AttachTexture(f, t, n, l)),
        Just(Op::CheckStatus),
        (any_enum(TARGETS), level(), any_enum(LEVEL_PNAMES)).prop_map(|(t, l, p)| Op::LevelParameter(t, l, p)),
    ]
}

/// Client bytes for any pixel call here (sizes ≤ 8, store values ≤ 16, 16-byte pixels).
const PIXELS: usize = 64 * 1024;

/// Runs one op; values GL defines (statuses) go to `seen`.
/// Names the program generated: (framebuffers, renderbuffers).
type Names = (Vec<u32>, Vec<u32>);

/// A framebuffer or renderbuffer name: 0, the k-th generated one for 1..6 (1000 + k
/// before any is generated), larger values as they are. The reference keeps objects of its
/// own under small names (its stand-in for the default framebuffer), so literal small
/// names would compare different objects.
fn resolve(generated: &[u32], n: u32) -> u32 {
    match n {
        1..=5 if generated.is_empty() => 1000 + n,
        1..=5 => generated[(n as usize - 1) % generated.len()],
        _ => n,
    }
}

fn run(g: &mut dyn Gl, op: &Op, seen: &mut Vec<i64>, names: &mut Names) {
    let px = [7u8; PIXELS];
    // Sizes beyond the client buffer are only ever meant to fail (or be refused).
    let small = |v: i32| v.min(8);
    match op.clone() {
        Op::Viewport(x, y, w, h) => g.viewport(x, y, w, h),
        Op::Scissor(x, y, w, h) => g.scissor(x, y, w, h),
        Op::DepthRange(n, f) => g.depth_range(n, f),
        Op::ClearDepth(d) => g.clear_depth(d),
        Op::ClearColor(r, gr, b, a) => g.clear_color(r, gr, b, a),
        Op::PointSize(s) => g.point_size(s),
        Op::LineWidth(w) => g.line_width(w),
        Op::Clear(m) => g.clear(m),
        Op::Enable(c, true) => g.enable(c),
        Op::Enable(c, false) => g.disable(c),
        Op::TexImage(t, l, i, w, h, b, f, ty) => {
            let data = (w <= 8 && h <= 8).then_some(&px[..]);
            g.tex_image_2d(t, l, i, w, h, b, f, ty, data)
        }
        Op::TexSubImage(l, x, y, w, h, f, t) => {
            g.tex_sub_image_2d(gl::TEXTURE_2D, l, x, y, small(w), small(h), f, t, &px)
        }
        Op::TexParameter(t, p, v) => g.tex_parameter_f(t, p, v),
        Op::BindTexture(t, n) => g.bind_texture(t, n),
        Op::GenTextures(n) => seen.push(g.gen_textures(n).len() as i64),
        Op::DeleteTextures(names) => g.delete_textures(&names),
        Op::ReadPixels(x, y, w, h, f, t) => {
            g.read_pixels(x, y, small(w), small(h), f, t);
        }
        Op::DrawPixels(w, h, f, t) => g.draw_pixels(small(w), small(h), f, t, &px),
        Op::CopyTexImage(t, l, i, x, w, h) => g.copy_tex_image_2d(t, l, i, x, x, small(w), small(h), 0),
        Op::CopyTexSubImage(l, x, y, w, h) => {
            g.copy_tex_sub_image_2d(gl::TEXTURE_2D, l, x, y, 0, 0, small(w), small(h))
        }
        Op::VertexArray(on) => {
            g.vertex_pointer(2, 0, &[-1.0, -1.0, 1.0, -1.0, 0.0, 1.0, 0.5, 0.5, -0.5, 0.5, 0.0, 0.0]);
            if on {
                g.enable_client_state(gl::VERTEX_ARRAY)
            } else {
                g.disable_client_state(gl::VERTEX_ARRAY)
            }
        }
        Op::DrawArrays(m, f, c) => g.draw_arrays(m, f, c),
        Op::DrawElements(m, c, t) => {
            let idx: Vec<u8> = [0u32, 1, 2, 3, 4, 5].iter().flat_map(|i| i.to_ne_bytes()).collect();
            g.draw_elements_typed(m, c, t, &idx)
        }
        Op::Immediate(m, v) => {
            g.begin(m);
            for (x, y) in v {
                g.vertex2f(x, y);
            }
            g.end()
        }
        Op::Lists(k, l, r) => match k {
            0 => g.new_list(l, gl::COMPILE_AND_EXECUTE),
            1 => {
                g.gen_lists(r);
            }
            2 => g.end_list(),
            3 => g.call_list(l),
            4 => g.delete_lists(l, r),
            _ => seen.push(i64::from(g.is_list(l))),
        },
        Op::Stack(k) => match k {
            0 => g.push_matrix(),
            1 => g.pop_matrix(),
            2 => g.push_attrib(gl::ALL_ATTRIB_BITS),
            3 => g.pop_attrib(),
            4 => g.matrix_mode(gl::TEXTURE),
            5 => g.matrix_mode(gl::PROJECTION),
            6 => g.load_matrix_f(&[f32::NAN; 16]),
            _ => g.scale_f(f32::INFINITY, 0.0, f32::MAX),
        },
        Op::PixelStore(p, v) => g.pixel_store_i(p, v),
        Op::GenFramebuffers(n) => {
            let v = g.gen_framebuffers(n);
            seen.push(v.len() as i64);
            names.0.extend(v);
        }
        Op::BindFramebuffer(n) => g.bind_framebuffer(gl::FRAMEBUFFER, resolve(&names.0, n)),
        Op::GenRenderbuffers(n) => {
            let v = g.gen_renderbuffers(n);
            seen.push(v.len() as i64);
            names.1.extend(v);
        }
        Op::BindRenderbuffer(n) => g.bind_renderbuffer(gl::RENDERBUFFER, resolve(&names.1, n)),
        Op::RenderbufferStorage(f, w, h) => g.renderbuffer_storage(gl::RENDERBUFFER, f, small(w), small(h)),
        // Attachments go to a bound framebuffer object: the reference stands in for the
        // default framebuffer with an object of its own, so GL's errors for attaching to
        // framebuffer 0 cannot be compared.
        Op::AttachRenderbuffer(f, a, r) => {
            g.bind_framebuffer(gl::FRAMEBUFFER, resolve(&names.0, f));
            g.framebuffer_renderbuffer(gl::FRAMEBUFFER, a, gl::RENDERBUFFER, resolve(&names.1, r))
        }
        Op::AttachTexture(f, t, n, l) => {
            g.bind_framebuffer(gl::FRAMEBUFFER, resolve(&names.0, f));
            g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, t, n, l)
        }
        Op::CheckStatus => seen.push(i64::from(g.check_framebuffer_status(gl::FRAMEBUFFER))),
        Op::LevelParameter(t, l, p) => {
            let v = g.get_tex_level_parameter_i(t, l, p);
            // What a failing query writes is not GL state.
            let e = g.get_error();
            seen.push(if e == gl::NO_ERROR { i64::from(v) } else { -1 });
            seen.push(i64::from(e));
        }
    }
    seen.push(i64::from(g.get_error()));
}

fn rss_kib() -> u64 {
    let s = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    s.lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .unwrap_or(0)
}

fn check(ops: &[Op]) -> Result<(), TestCaseError> {
    RAN.fetch_add(1, Ordering::Relaxed);
    let defined = comparable(ops);
    let theirs = {
        let mut r = RefGl::new_with_driver(W, H, Driver::Llvmpipe).expect("real GL");
        prop_assert!(r.renderer().starts_with("llvmpipe"), "reference is {}", r.renderer());
        let (mut seen, mut names) = (Vec::new(), Names::default());
        for op in &ops[..defined] {
            run(&mut r, op, &mut seen, &mut names);
            seen.push(-2); // op boundary
        }
        r.finish();
        seen
    };
    let before = rss_kib();
    let (mut ctx, log) = validated_context(W, H);
    let mut ours = Vec::new();
    let (mut prefix, mut names) = (Vec::new(), Names::default());
    for (i, op) in ops.iter().enumerate() {
        run(&mut ctx, op, &mut ours, &mut names);
        ours.push(-2);
        if i + 1 == defined {
            prefix = ours.clone();
        }
    }
    ctx.flush();
    let _ = ffvk::snapshot(&mut ctx, W, H);
    ctx.finish();
    let grown = rss_kib().saturating_sub(before);
    let backend = ctx.last_backend_error().map(str::to_owned);
    let clean = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| teardown(ctx, &log)));
    prop_assert!(clean.is_ok(), "validation messages or a leaked device (see stderr)");
    prop_assert!(backend.is_none(), "backend error: {:?}", backend);
    prop_assert!(grown < RSS_GROWTH_CAP_KIB, "resident memory grew by {} KiB", grown);
    prop_assert_eq!(prefix, theirs, "glGetError sequence (op boundaries: -2) differs from llvmpipe");
    Ok(())
}

fn cases() -> u32 {
    std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(16).max(MIN_CASES)
}

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: cases(),
        // Relative to the package root (cargo runs tests there).
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct("proptest-regressions/hostile.txt"))),
        // Each shrink step creates two contexts: keep a failing run within a minute or two.
        max_shrink_iters: 24,
        ..ProptestConfig::default()
    }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn hostile_call_sequences(ops in proptest::collection::vec(op(), 1..32)) {
        init_env();
        check(&ops)?;
    }
}

/// Fixed extreme sequences (the issue's reproducers), checked the same way on every run.
#[test]
fn hostile_fixed_sequences() {
    init_env();
    let fixed = [
        vec![Op::GenTextures(i32::MAX), Op::GenFramebuffers(i32::MAX), Op::GenRenderbuffers(i32::MAX)],
        vec![Op::Lists(1, 0, i32::MAX), Op::Lists(1, 0, 1 << 30), Op::Lists(4, 0, i32::MAX)],
        vec![
            Op::DepthRange(f64::NAN, f64::INFINITY),
            Op::Viewport(i32::MIN, i32::MIN, i32::MAX, i32::MAX),
            Op::Immediate(gl::TRIANGLES, vec![(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)]),
        ],
        vec![Op::PixelStore(gl::PACK_ROW_LENGTH, i32::MAX), Op::ReadPixels(0, 0, 1, 2, gl::RGBA, gl::UNSIGNED_BYTE)],
        vec![
            Op::GenRenderbuffers(1),
            Op::BindRenderbuffer(1),
            Op::RenderbufferStorage(gl::RGBA8, 8, 8),
            Op::GenFramebuffers(1),
            Op::BindFramebuffer(1),
            Op::AttachRenderbuffer(1, gl::COLOR_ATTACHMENT0, 1),
            Op::RenderbufferStorage(gl::DEPTH_COMPONENT24, 8, 8),
            Op::Clear(gl::COLOR_BUFFER_BIT),
            Op::CheckStatus,
        ],
        // glGen*(0) once name 2^32 - 1 is in use: Mesa walked the whole name space (77 s).
        vec![
            Op::BindRenderbuffer(u32::MAX),
            Op::GenRenderbuffers(0),
            Op::BindFramebuffer(u32::MAX),
            Op::GenFramebuffers(0),
            Op::BindTexture(gl::TEXTURE_CUBE_MAP, u32::MAX),
            Op::GenTextures(0),
            Op::BindTexture(gl::TEXTURE_2D, u32::MAX),
            Op::DeleteTextures(vec![u32::MAX]),
            Op::BindTexture(gl::TEXTURE_2D, u32::MAX),
        ],
        // Mesa's check order on an incomplete framebuffer: glDrawPixels' INVALID_OPERATION
        // before format/type; glCopyTexImage2D's completeness after target and level.
        vec![
            Op::BindFramebuffer(1),
            Op::DrawPixels(8, 8, gl::UNSIGNED_BYTE, gl::FLOAT),
            Op::CopyTexImage(gl::TEXTURE_CUBE_MAP_POSITIVE_X, 1, 5, 1, 8, 8),
            Op::CopyTexImage(gl::TEXTURE_CUBE_MAP_POSITIVE_X, 1, gl::RGBA, 1, 8, 4),
            Op::CopyTexImage(gl::TEXTURE_CUBE_MAP_POSITIVE_X, -1, 5, 1, 8, 8),
        ],
        // glFramebufferTexture2D: an unknown textarget is INVALID_ENUM once the texture exists.
        vec![
            Op::BindTexture(gl::TEXTURE_2D, 5),
            Op::AttachTexture(1, 0x1234, 5, 0),
            Op::AttachTexture(1, 0x1234, 9, 0),
        ],
        // Read rectangles whose corner plus size passes 2^31 (ffvk only: Mesa crashes).
        vec![
            Op::ReadPixels(i32::MAX, 0, 8, 1, gl::RGBA, gl::UNSIGNED_BYTE),
            Op::ReadPixels(0, i32::MAX, 1, 8, gl::RGBA, gl::UNSIGNED_BYTE),
        ],
    ];
    for ops in &fixed {
        check(ops).unwrap_or_else(|e| panic!("{ops:?}: {e}"));
    }
    assert!(RAN.load(Ordering::Relaxed) >= fixed.len());
}
