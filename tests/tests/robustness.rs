//! Robustness of the GL core: legal GL that re-specifies attached storage,
//! program-sized allocations, exponential display lists, values GL clamps, proxy textures.
//! Each program runs on ffvk under validation (with the harness's teardown) and, where
//! real GL defines the outcome, on Mesa llvmpipe: the recorded values (glGetError, status
//! and queried state) must be identical.

use std::time::{Duration, Instant};

use ffvk::{gl, Gl};
use ffvk_ref::{Driver, RefGl};
use ffvk_tests::{init_env, teardown, validated_context};

const W: u32 = 16;
const H: u32 = 16;

/// What a program observed: glGetError values, statuses, queried numbers.
type Seen = Vec<i64>;

fn err(g: &mut dyn Gl, seen: &mut Seen) {
    seen.push(i64::from(g.get_error()));
}

/// Runs `prog` on llvmpipe and on ffvk (under validation); returns both observations.
fn both(prog: &dyn Fn(&mut dyn Gl, &mut Seen)) -> (Seen, Seen) {
    init_env();
    let mut theirs = Seen::new();
    {
        let mut r = RefGl::new_with_driver(W, H, Driver::Llvmpipe).expect("real GL");
        assert!(r.renderer().starts_with("llvmpipe"), "reference must be llvmpipe, got {}", r.renderer());
        prog(&mut r, &mut theirs);
        r.finish();
    }
    let (mut ctx, log) = validated_context(W, H);
    let mut ours = Seen::new();
    prog(&mut ctx, &mut ours);
    ctx.finish();
    assert!(ctx.last_backend_error().is_none(), "backend error: {:?}", ctx.last_backend_error());
    teardown(ctx, &log);
    (ours, theirs)
}

fn same_as_real_gl(name: &str, prog: &dyn Fn(&mut dyn Gl, &mut Seen)) {
    let (ours, theirs) = both(prog);
    assert_eq!(ours, theirs, "{name}: ffvk (left) differs from llvmpipe (right)");
}

/// A bound FBO with a `w`×`h` renderbuffer of `internal` as colour; returns (fbo, rb).
fn rb_fbo(g: &mut dyn Gl, internal: u32) -> (u32, u32) {
    let rb = g.gen_renderbuffers(1)[0];
    g.bind_renderbuffer(gl::RENDERBUFFER, rb);
    g.renderbuffer_storage(gl::RENDERBUFFER, internal, W as i32, H as i32);
    let fb = g.gen_framebuffers(1)[0];
    g.bind_framebuffer(gl::FRAMEBUFFER, fb);
    g.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::RENDERBUFFER, rb);
    (fb, rb)
}

/// Every call that needs a complete framebuffer, each followed by glGetError.
fn use_framebuffer(g: &mut dyn Gl, seen: &mut Seen) {
    seen.push(i64::from(g.check_framebuffer_status(gl::FRAMEBUFFER)));
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    err(g, seen);
    g.color_mask(true, false, true, true);
    g.clear(gl::COLOR_BUFFER_BIT);
    err(g, seen);
    g.color_mask(true, true, true, true);
    g.begin(gl::TRIANGLES);
    g.vertex2f(-1.0, -1.0);
    g.vertex2f(1.0, -1.0);
    g.vertex2f(0.0, 1.0);
    g.end();
    err(g, seen);
    g.vertex_pointer(2, 0, &[-1.0, -1.0, 1.0, -1.0, 0.0, 1.0]);
    g.enable_client_state(gl::VERTEX_ARRAY);
    g.draw_arrays(gl::TRIANGLES, 0, 3);
    err(g, seen);
    g.draw_elements_u16(gl::TRIANGLES, &[0, 1, 2]);
    err(g, seen);
    g.disable_client_state(gl::VERTEX_ARRAY);
    // (What a failing read returns is no GL state: only its error is compared.)
    g.read_pixels(0, 0, 2, 2, gl::RGBA, gl::UNSIGNED_BYTE);
    err(g, seen);
    g.window_pos2i(0, 0);
    g.draw_pixels(1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &[1, 2, 3, 4]);
    err(g, seen);
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    g.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA, 0, 0, 4, 4, 0);
    err(g, seen);
    g.copy_tex_sub_image_2d(gl::TEXTURE_2D, 0, 0, 0, 0, 0, 2, 2);
    err(g, seen);
    g.delete_textures(&[t]);
}

/// Item 1: the attached colour renderbuffer re-specified as depth makes the FBO incomplete
/// (it crashed lavapipe); re-specifying it as colour makes it complete again.
#[test]
fn attached_renderbuffer_respecified_as_depth() {
    same_as_real_gl("colour rb -> depth", &|g, seen| {
        let (_, rb) = rb_fbo(g, gl::RGBA8);
        use_framebuffer(g, seen);
        g.renderbuffer_storage(gl::RENDERBUFFER, gl::DEPTH_COMPONENT24, W as i32, H as i32);
        err(g, seen);
        use_framebuffer(g, seen);
        g.renderbuffer_storage(gl::RENDERBUFFER, gl::RGBA8, W as i32, H as i32);
        use_framebuffer(g, seen);
        g.delete_renderbuffers(&[rb]);
    });
}

/// Item 1: a depth renderbuffer re-specified as colour, a zero-sized colour renderbuffer,
/// storage changes of an attached renderbuffer while another FBO is bound.
#[test]
fn attached_storage_changes() {
    same_as_real_gl("depth rb -> colour", &|g, seen| {
        let (_, _) = rb_fbo(g, gl::RGBA8);
        let d = g.gen_renderbuffers(1)[0];
        g.bind_renderbuffer(gl::RENDERBUFFER, d);
        g.renderbuffer_storage(gl::RENDERBUFFER, gl::DEPTH_COMPONENT24, W as i32, H as i32);
        g.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::RENDERBUFFER, d);
        use_framebuffer(g, seen);
        g.renderbuffer_storage(gl::RENDERBUFFER, gl::RGBA8, W as i32, H as i32);
        use_framebuffer(g, seen);
        g.renderbuffer_storage(gl::RENDERBUFFER, gl::DEPTH_COMPONENT16, 0, 0);
        use_framebuffer(g, seen);
    });
    same_as_real_gl("zero-sized colour rb", &|g, seen| {
        let (_, _) = rb_fbo(g, gl::RGBA8);
        g.renderbuffer_storage(gl::RENDERBUFFER, gl::RGBA8, 0, H as i32);
        use_framebuffer(g, seen);
    });
    same_as_real_gl("rb with no storage", &|g, seen| {
        let rb = g.gen_renderbuffers(1)[0];
        g.bind_renderbuffer(gl::RENDERBUFFER, rb);
        let fb = g.gen_framebuffers(1)[0];
        g.bind_framebuffer(gl::FRAMEBUFFER, fb);
        g.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::RENDERBUFFER, rb);
        use_framebuffer(g, seen);
    });
    same_as_real_gl("respecified while unbound", &|g, seen| {
        let (fb, _) = rb_fbo(g, gl::RGBA8);
        g.bind_framebuffer(gl::FRAMEBUFFER, 0);
        g.renderbuffer_storage(gl::RENDERBUFFER, gl::DEPTH_COMPONENT24, W as i32, H as i32);
        use_framebuffer(g, seen);
        g.bind_framebuffer(gl::FRAMEBUFFER, fb);
        use_framebuffer(g, seen);
    });
}

/// Item 1: glTexImage2D on the attached texture level (resize, zero size) and deleting
/// attached objects re-evaluate completeness.
#[test]
fn attached_texture_respecified_and_deleted() {
    same_as_real_gl("texture level", &|g, seen| {
        let t = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, t);
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 8, 8, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
        let fb = g.gen_framebuffers(1)[0];
        g.bind_framebuffer(gl::FRAMEBUFFER, fb);
        g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, t, 0);
        use_framebuffer(g, seen);
        g.bind_texture(gl::TEXTURE_2D, t);
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 4, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
        use_framebuffer(g, seen);
        g.bind_texture(gl::TEXTURE_2D, t);
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 0, 0, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
        use_framebuffer(g, seen);
        g.bind_texture(gl::TEXTURE_2D, t);
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGB as i32, 8, 8, 0, gl::RGB, gl::UNSIGNED_BYTE, None);
        use_framebuffer(g, seen);
        g.delete_textures(&[t]);
        use_framebuffer(g, seen);
    });
    same_as_real_gl("deleted renderbuffers", &|g, seen| {
        let (_, rb) = rb_fbo(g, gl::RGBA8);
        let d = g.gen_renderbuffers(1)[0];
        g.bind_renderbuffer(gl::RENDERBUFFER, d);
        g.renderbuffer_storage(gl::RENDERBUFFER, gl::DEPTH_COMPONENT24, W as i32, H as i32);
        g.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::RENDERBUFFER, d);
        use_framebuffer(g, seen);
        g.delete_renderbuffers(&[d]);
        use_framebuffer(g, seen);
        g.delete_renderbuffers(&[rb]);
        use_framebuffer(g, seen);
    });
}

/// Item 1, with the exact reproducer's shape: nothing crashes, under validation, and the
/// clears after the FBO is complete again reach the renderbuffer.
#[test]
fn respecified_renderbuffer_renders_again() {
    let (mut ctx, log) = validated_context(W, H);
    let g: &mut dyn Gl = &mut ctx;
    let (fb, rb) = rb_fbo(g, gl::RGBA8);
    g.renderbuffer_storage(gl::RENDERBUFFER, gl::DEPTH_COMPONENT24, W as i32, H as i32);
    g.clear_color(0.0, 1.0, 0.0, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    assert_eq!(g.get_error(), gl::INVALID_FRAMEBUFFER_OPERATION);
    g.renderbuffer_storage(gl::RENDERBUFFER, gl::RGBA8, W as i32, H as i32);
    g.clear(gl::COLOR_BUFFER_BIT);
    let px = g.read_pixels(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE);
    assert_eq!(g.get_error(), gl::NO_ERROR);
    assert_eq!(px, [0, 255, 0, 255]);
    g.delete_framebuffers(&[fb]);
    g.delete_renderbuffers(&[rb]);
    ctx.finish();
    teardown(ctx, &log);
}

/// Prints what llvmpipe does for the values this file's expectations were taken from
/// (viewport bounds, NaN clamps, proxy results, index types, read formats).
#[test]
#[ignore = "exploration: prints llvmpipe's answers"]
fn probe_llvmpipe() {
    init_env();
    let mut r = RefGl::new_with_driver(W, H, Driver::Llvmpipe).expect("real GL");
    let g: &mut dyn Gl = &mut r;
    g.viewport(i32::MIN, i32::MIN, i32::MAX, i32::MAX);
    println!("vp {:?} {:x}", g.get_float_v(gl::VIEWPORT), g.get_error());
    println!("maxvp {:?} {:x}", g.get_integer_v(gl::MAX_VIEWPORT_DIMS), g.get_error());
    println!("bounds {:?} {:x}", g.get_float_v(0x825D), g.get_error());
    g.viewport(100000, -100000, 5, 5);
    println!("vp2 {:?} {:x}", g.get_float_v(gl::VIEWPORT), g.get_error());
    g.depth_range(f64::NAN, f64::INFINITY);
    println!("dr {:?} {:x}", g.get_float_v(gl::DEPTH_RANGE), g.get_error());
    g.depth_range(-5.0, f64::NEG_INFINITY);
    println!("dr2 {:?} {:x}", g.get_float_v(gl::DEPTH_RANGE), g.get_error());
    g.clear_depth(f64::NAN);
    println!("cd {:?} {:x}", g.get_float_v(gl::DEPTH_CLEAR_VALUE), g.get_error());
    g.clear_color(f32::NAN, f32::INFINITY, -1.0, 0.5);
    println!("cc {:?} {:x}", g.get_float_v(gl::COLOR_CLEAR_VALUE), g.get_error());
    g.point_size(f32::NAN);
    println!("ps {:?} {:x}", g.get_float_v(gl::POINT_SIZE), g.get_error());
    g.line_width(f32::INFINITY);
    println!("lw {:?} {:x}", g.get_float_v(gl::LINE_WIDTH), g.get_error());
    g.line_width(f32::NAN);
    println!("lw {:?} {:x}", g.get_float_v(gl::LINE_WIDTH), g.get_error());
    g.scissor(i32::MIN, i32::MIN, i32::MAX, i32::MAX);
    println!("sc {:?} {:x}", g.get_float_v(gl::SCISSOR_BOX), g.get_error());
    g.alpha_func(gl::LESS, f32::NAN);
    println!("ar {:?} {:x}", g.get_float_v(gl::ALPHA_TEST_REF), g.get_error());
    // proxies
    for (w, h, lvl, b) in [
        (64, 64, 0, 0),
        (1 << 20, 4, 0, 0),
        (-1, 4, 0, 0),
        (4, 4, -1, 0),
        (4, 4, 20, 0),
        (4, 4, 0, 1),
        (4, 4, 0, 2),
        (0, 0, 0, 0),
        (20000, 20000, 0, 0),
        (16384, 16384, 0, 0),
        (8192, 8192, 1, 0),
    ] {
        for t in [gl::PROXY_TEXTURE_2D, gl::PROXY_TEXTURE_CUBE_MAP] {
            g.tex_image_2d(t, lvl, gl::RGBA as i32, w, h, 0.max(b), gl::RGBA, gl::UNSIGNED_BYTE, None);
            let e1 = g.get_error();
            let pw = g.get_tex_level_parameter_i(t, lvl.max(0), gl::TEXTURE_WIDTH);
            let ph = g.get_tex_level_parameter_i(t, lvl.max(0), gl::TEXTURE_HEIGHT);
            let pf = g.get_tex_level_parameter_i(t, lvl.max(0), gl::TEXTURE_INTERNAL_FORMAT);
            println!("proxy {t:x} {w}x{h} l{lvl} b{b}: err {e1:x} -> {pw}x{ph} fmt {pf:x} {:x}", g.get_error());
        }
    }
    g.tex_image_2d(gl::PROXY_TEXTURE_CUBE_MAP, 0, gl::RGBA as i32, 8, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
    println!(
        "cube nonsquare {:x} {}",
        g.get_error(),
        g.get_tex_level_parameter_i(gl::PROXY_TEXTURE_CUBE_MAP, 0, gl::TEXTURE_WIDTH)
    );
    g.tex_image_2d(gl::PROXY_TEXTURE_2D, 0, 0x1234, 8, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
    println!("proxy bad internal {:x}", g.get_error());
    g.tex_image_2d(gl::PROXY_TEXTURE_2D, 0, gl::RGBA as i32, 8, 4, 0, 0x1234, gl::UNSIGNED_BYTE, None);
    println!("proxy bad format {:x}", g.get_error());
    g.tex_image_2d(gl::PROXY_TEXTURE_1D, 0, gl::RGBA as i32, 8, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
    println!("proxy 1d via 2d {:x}", g.get_error());
    println!(
        "level param undefined {} {:x}",
        g.get_tex_level_parameter_i(gl::TEXTURE_2D, 3, gl::TEXTURE_INTERNAL_FORMAT),
        g.get_error()
    );
    println!(
        "level param cube {} {:x}",
        g.get_tex_level_parameter_i(gl::TEXTURE_CUBE_MAP, 0, gl::TEXTURE_WIDTH),
        g.get_error()
    );
    println!("level param bad pname {} {:x}", g.get_tex_level_parameter_i(gl::TEXTURE_2D, 0, 0x1234), g.get_error());
    println!(
        "level param lvl -1 {} {:x}",
        g.get_tex_level_parameter_i(gl::TEXTURE_2D, -1, gl::TEXTURE_WIDTH),
        g.get_error()
    );
    // draw elements types
    g.vertex_pointer(2, 0, &[0.0; 8]);
    g.enable_client_state(gl::VERTEX_ARRAY);
    for (m, c, t) in [
        (gl::TRIANGLES, 3, gl::FLOAT),
        (gl::TRIANGLES, 0, gl::FLOAT),
        (gl::TRIANGLES, -1, gl::FLOAT),
        (0x1234, 3, gl::FLOAT),
        (0x1234, -1, gl::UNSIGNED_BYTE),
        (gl::TRIANGLES, 3, gl::BYTE),
        (gl::TRIANGLES, 3, gl::UNSIGNED_BYTE),
    ] {
        g.draw_elements_typed(m, c, t, &[0; 12]);
        println!("de {m:x} {c} {t:x}: {:x}", g.get_error());
    }
    g.begin(gl::TRIANGLES);
    g.draw_elements_typed(gl::TRIANGLES, 3, gl::FLOAT, &[0; 12]);
    g.end();
    println!("de in begin: {:x}", g.get_error());
    // read pixels
    for (f, t) in [
        (0x1234, gl::UNSIGNED_BYTE),
        (gl::RGBA, 0x1234),
        (gl::DEPTH_COMPONENT, gl::UNSIGNED_BYTE),
        (gl::STENCIL_INDEX, gl::UNSIGNED_BYTE),
        (gl::COLOR_INDEX, gl::UNSIGNED_BYTE),
        (gl::RGBA, gl::BITMAP),
        (gl::RGB, gl::UNSIGNED_SHORT_4_4_4_4),
        (gl::LUMINANCE, gl::FLOAT),
    ] {
        g.read_pixels(0, 0, 1, 1, f, t);
        println!("rp {f:x} {t:x}: {:x}", g.get_error());
    }
    let n = g.gen_lists(1 << 20);
    println!("genlists 2^20 {n} {:x}", g.get_error());
}

fn elapsed_under(start: Instant, limit: Duration, what: &str) {
    assert!(start.elapsed() < limit, "{what} took {:?} (limit {limit:?})", start.elapsed());
}

/// Resident memory of this process in KiB (Linux), to check that no call allocated what
/// its argument asked for.
fn rss_kib() -> u64 {
    let s = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    s.lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .unwrap_or(0)
}

/// Item 2: glGen* with n = 2^31 - 1 records OUT_OF_MEMORY (it aborted on an 8 GB
/// allocation), allocates nothing, and the context goes on; glReadPixels of a client
/// image beyond the bound does the same, and a pack row length of 2^31 - 1 too.
#[test]
fn huge_counts_are_out_of_memory() {
    let (mut ctx, log) = validated_context(W, H);
    let g: &mut dyn Gl = &mut ctx;
    let before = rss_kib();
    let start = Instant::now();
    for n in [i32::MAX, 1 << 30, (1 << 20) + 1] {
        assert!(g.gen_textures(n).is_empty());
        assert_eq!(g.get_error(), gl::OUT_OF_MEMORY, "glGenTextures({n})");
        assert!(g.gen_framebuffers(n).is_empty());
        assert_eq!(g.get_error(), gl::OUT_OF_MEMORY, "glGenFramebuffers({n})");
        assert!(g.gen_renderbuffers(n).is_empty());
        assert_eq!(g.get_error(), gl::OUT_OF_MEMORY, "glGenRenderbuffers({n})");
    }
    assert!(g.read_pixels(0, 0, i32::MAX, i32::MAX, gl::RGBA, gl::FLOAT).is_empty());
    assert_eq!(g.get_error(), gl::OUT_OF_MEMORY, "glReadPixels(2^31-1 squared)");
    assert!(g.read_pixels(0, 0, 100_000, 100_000, gl::RGBA, gl::UNSIGNED_BYTE).is_empty());
    assert_eq!(g.get_error(), gl::OUT_OF_MEMORY, "glReadPixels(100000 squared)");
    g.pixel_store_i(gl::PACK_ROW_LENGTH, i32::MAX);
    g.pixel_store_i(gl::PACK_SKIP_ROWS, i32::MAX);
    assert!(g.read_pixels(0, 0, 1, 2, gl::RGBA, gl::UNSIGNED_BYTE).is_empty());
    assert_eq!(g.get_error(), gl::OUT_OF_MEMORY, "glReadPixels with a 2^31 row length");
    g.pixel_store_i(gl::PACK_ROW_LENGTH, 0);
    g.pixel_store_i(gl::PACK_SKIP_ROWS, 0);
    // Names wrap around past u32::MAX without overflow or reuse.
    g.bind_framebuffer(gl::FRAMEBUFFER, u32::MAX);
    g.bind_renderbuffer(gl::RENDERBUFFER, u32::MAX);
    g.bind_texture(gl::TEXTURE_2D, u32::MAX - 1);
    let (f, r, t) = (g.gen_framebuffers(2), g.gen_renderbuffers(2), g.gen_textures(2));
    assert_eq!(g.get_error(), gl::NO_ERROR);
    assert!(f.iter().chain(&r).chain(&t).all(|&n| n != 0 && n != u32::MAX), "{f:?} {r:?} {t:?}");
    g.bind_framebuffer(gl::FRAMEBUFFER, 0);
    // The context still works.
    g.clear_color(0.0, 0.0, 1.0, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    assert_eq!(g.read_pixels(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE), [0, 0, 255, 255]);
    assert_eq!(g.get_error(), gl::NO_ERROR);
    elapsed_under(start, Duration::from_secs(5), "the huge glGen* calls");
    let grown = rss_kib().saturating_sub(before);
    assert!(grown < 256 * 1024, "resident memory grew by {grown} KiB");
    ctx.finish();
    teardown(ctx, &log);
}

/// Item 2: glGenLists(2^30) reserves the names without creating 2^30 lists (it took 57 s
/// and 3.2 GB); the names are lists for glIsList, compiling one keeps the rest, deleting a
/// huge range is quick, and later glGenLists calls do not hand out reserved names.
#[test]
fn gen_lists_reserves_ranges() {
    let (mut ctx, log) = validated_context(W, H);
    let g: &mut dyn Gl = &mut ctx;
    let before = rss_kib();
    let start = Instant::now();
    let base = g.gen_lists(1 << 30);
    assert_eq!(g.get_error(), gl::NO_ERROR);
    assert_ne!(base, 0);
    let last = base + (1 << 30) - 1;
    assert!(g.is_list(base) && g.is_list(last) && g.is_list(base + 12345));
    assert!(!g.is_list(last + 1));
    g.new_list(base + 7, gl::COMPILE);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.end_list();
    g.call_list(base + 7);
    g.call_list(base + 8);
    assert!(g.is_list(base + 6) && g.is_list(base + 7) && g.is_list(base + 8));
    let next = g.gen_lists(3);
    assert!(next > last, "glGenLists gave {next}, inside the reserved {base}..={last}");
    g.delete_lists(base + 1, i32::MAX);
    assert!(g.is_list(base) && !g.is_list(base + 1) && !g.is_list(base + 7) && !g.is_list(last));
    g.delete_lists(0, i32::MAX);
    assert!(!g.is_list(base));
    // The name space runs out: 0, as GL returns when no block is free.
    let mut got = Vec::new();
    for _ in 0..5 {
        got.push(g.gen_lists(i32::MAX));
    }
    assert!(got.contains(&0), "{got:?}");
    assert_eq!(g.get_error(), gl::NO_ERROR);
    elapsed_under(start, Duration::from_secs(5), "glGenLists / glDeleteLists of 2^30 names");
    let grown = rss_kib().saturating_sub(before);
    assert!(grown < 64 * 1024, "resident memory grew by {grown} KiB");
    ctx.finish();
    teardown(ctx, &log);
}

/// Collects log records (the path ffvk reports what GL has no error for).
struct Capture;

static RECORDS: std::sync::Mutex<Vec<String>> = std::sync::Mutex::new(Vec::new());

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, r: &log::Record) {
        if let Ok(mut v) = RECORDS.lock() {
            v.push(format!("{}", r.args()));
        }
    }
    fn flush(&self) {}
}

/// Item 4: 40 lists that each call the next twice (2^40 commands) end within seconds with
/// one message naming glCallList and the budget; nesting deeper than 64 stays ignored.
#[test]
fn exponential_display_lists_end() {
    let _ = log::set_logger(&Capture);
    log::set_max_level(log::LevelFilter::Warn);
    let (mut ctx, log) = validated_context(W, H);
    let g: &mut dyn Gl = &mut ctx;
    let base = g.gen_lists(41);
    // List base+40 draws; each list below calls the next one twice.
    g.new_list(base + 40, gl::COMPILE);
    g.color3f(0.5, 0.5, 0.5);
    g.end_list();
    for i in (0..40).rev() {
        g.new_list(base + i, gl::COMPILE);
        g.call_list(base + i + 1);
        g.call_list(base + i + 1);
        g.end_list();
    }
    let start = Instant::now();
    g.call_list(base);
    g.call_list(base);
    elapsed_under(start, Duration::from_secs(10), "glCallList of the exponential lists");
    assert_eq!(g.get_error(), gl::NO_ERROR);
    let msgs: Vec<String> = RECORDS.lock().unwrap().iter().filter(|m| m.contains("glCallList")).cloned().collect();
    assert_eq!(msgs.len(), 2, "one message per exhausted glCallList: {msgs:?}");
    let budget = ffvk_gl::MAX_LIST_COMMANDS.to_string();
    assert!(msgs[0].contains(&format!("glCallList({base})")) && msgs[0].contains(&budget), "{}", msgs[0]);
    // A list within the budget runs to its end.
    g.new_list(base + 50, gl::COMPILE);
    g.clear_color(0.0, 1.0, 0.0, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.end_list();
    g.call_list(base + 50);
    assert_eq!(g.read_pixels(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE), [0, 255, 0, 255]);
    ctx.finish();
    teardown(ctx, &log);
}

/// Item 6: values GL clamps are clamped before they reach Vulkan: extreme viewports,
/// depth ranges, clear values, point sizes, LOD parameters and scissors, then draws and
/// clears — no validation message (the VUIDs of the issue), and glGet as on llvmpipe.
#[test]
fn extreme_state_reaches_vulkan_clamped() {
    let bits = |v: Vec<f32>| v.into_iter().map(|f| i64::from(f.to_bits())).collect::<Vec<_>>();
    same_as_real_gl("extreme state", &|g, seen| {
        let tri = |g: &mut dyn Gl| {
            g.begin(gl::TRIANGLES);
            g.vertex2f(-1.0, -1.0);
            g.vertex2f(1.0, -1.0);
            g.vertex2f(0.0, 1.0);
            g.end();
            g.begin(gl::POINTS);
            g.vertex2f(0.0, 0.0);
            g.end();
        };
        let t = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, t);
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
        g.tex_image_2d(gl::TEXTURE_2D, 1, gl::RGBA as i32, 2, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
        g.tex_image_2d(gl::TEXTURE_2D, 2, gl::RGBA as i32, 1, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR_MIPMAP_LINEAR as i32);
        g.enable(gl::TEXTURE_2D);
        for (pname, v) in [
            (gl::TEXTURE_MIN_LOD, f32::INFINITY),
            (gl::TEXTURE_MAX_LOD, f32::NEG_INFINITY),
            (gl::TEXTURE_LOD_BIAS, f32::NAN),
        ] {
            g.tex_parameter_f(gl::TEXTURE_2D, pname, v);
            err(g, seen);
            tri(g);
        }
        g.tex_parameter_fv(gl::TEXTURE_2D, gl::TEXTURE_BORDER_COLOR, &[f32::NAN, f32::INFINITY, -1.0, 0.5]);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::CLAMP_TO_BORDER as i32);
        g.tex_env_f(gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS, f32::INFINITY);
        tri(g);
        err(g, seen);
        for [x, y, w, h] in [
            [i32::MIN, i32::MIN, i32::MAX, i32::MAX],
            [i32::MAX, i32::MAX, i32::MAX, i32::MAX],
            [100_000, -100_000, 5, 5],
            [-5, -5, 0, 0],
        ] {
            g.viewport(x, y, w, h);
            err(g, seen);
            // The size is implementation-dependent (MAX_VIEWPORT_DIMS), the corner not.
            seen.extend(g.get_integer_v(gl::VIEWPORT).into_iter().take(2).map(i64::from));
            tri(g);
        }
        g.viewport(-1, 2, -3, 4);
        err(g, seen);
        g.viewport(0, 0, W as i32, H as i32);
        for (n, f) in [(f64::NAN, f64::INFINITY), (-5.0, f64::NEG_INFINITY), (f64::MAX, f64::MIN_POSITIVE)] {
            g.depth_range(n, f);
            seen.extend(bits(g.get_float_v(gl::DEPTH_RANGE)));
            tri(g);
        }
        g.depth_range(0.0, 1.0);
        for d in [f64::NAN, f64::INFINITY, -1.0] {
            g.clear_depth(d);
            seen.extend(bits(g.get_float_v(gl::DEPTH_CLEAR_VALUE)));
            g.clear(gl::DEPTH_BUFFER_BIT);
            g.enable(gl::SCISSOR_TEST);
            g.scissor(2, 2, 4, 4);
            g.clear(gl::DEPTH_BUFFER_BIT | gl::COLOR_BUFFER_BIT);
            g.disable(gl::SCISSOR_TEST);
        }
        g.clear_color(f32::NAN, f32::INFINITY, -1.0, 0.5);
        seen.extend(bits(g.get_float_v(gl::COLOR_CLEAR_VALUE)));
        g.clear(gl::COLOR_BUFFER_BIT);
        for s in [f32::NAN, f32::INFINITY, 1e30] {
            g.point_size(s);
            seen.extend(bits(g.get_float_v(gl::POINT_SIZE)));
            g.line_width(s);
            seen.extend(bits(g.get_float_v(gl::LINE_WIDTH)));
            tri(g);
        }
        g.point_size(1.0);
        g.alpha_func(gl::LESS, f32::NAN);
        seen.extend(bits(g.get_float_v(gl::ALPHA_TEST_REF)));
        g.enable(gl::SCISSOR_TEST);
        g.scissor(i32::MIN, i32::MIN, i32::MAX, i32::MAX);
        seen.extend(g.get_integer_v(gl::SCISSOR_BOX).into_iter().map(i64::from));
        tri(g);
        g.clear(gl::COLOR_BUFFER_BIT);
        g.scissor(i32::MAX, i32::MAX, i32::MAX, i32::MAX);
        tri(g);
        g.clear(gl::COLOR_BUFFER_BIT);
        err(g, seen);
        g.delete_textures(&[t]);
    });
}

/// Item 9: proxy textures behave as in GL: no error for a valid request, the proxy level
/// reports the size or 0 when too big, errors where real GL has them.
#[test]
fn proxy_textures() {
    same_as_real_gl("proxies", &|g, seen| {
        // Sizes both implementations hold, or neither (llvmpipe: 16384 / 8192 for cubes;
        // ffvk: 8192 for both).
        for (w, h, level, border) in [
            (64, 64, 0, 0),
            (4, 8, 2, 0),
            (1 << 20, 4, 0, 0),
            (20000, 20000, 0, 0),
            (0, 0, 0, 0),
            (-1, 4, 0, 0),
            (4, 4, -1, 0),
            (4, 4, 20, 0),
            (4, 4, 0, 2),
            (8, 4, 0, 0),
        ] {
            for t in [gl::PROXY_TEXTURE_2D, gl::PROXY_TEXTURE_CUBE_MAP] {
                g.tex_image_2d(t, level, gl::RGBA8 as i32, w, h, border, gl::RGBA, gl::UNSIGNED_BYTE, None);
                err(g, seen);
                let l = level.clamp(0, 13);
                for p in [gl::TEXTURE_WIDTH, gl::TEXTURE_HEIGHT, gl::TEXTURE_INTERNAL_FORMAT, gl::TEXTURE_RED_SIZE] {
                    seen.push(i64::from(g.get_tex_level_parameter_i(t, l, p)));
                }
                err(g, seen);
            }
        }
        for (t, internal, format) in [
            (gl::PROXY_TEXTURE_2D, 0x1234, gl::RGBA),
            (gl::PROXY_TEXTURE_2D, gl::RGBA as i32, 0x1234),
            (gl::PROXY_TEXTURE_1D, gl::RGBA as i32, gl::RGBA),
            (gl::PROXY_TEXTURE_2D, gl::LUMINANCE as i32, gl::LUMINANCE),
        ] {
            g.tex_image_2d(t, 0, internal, 4, 4, 0, format, gl::UNSIGNED_BYTE, None);
            err(g, seen);
            seen.push(i64::from(g.get_tex_level_parameter_i(gl::PROXY_TEXTURE_2D, 0, gl::TEXTURE_LUMINANCE_SIZE)));
        }
        // A proxy call while compiling executes at once and is not compiled.
        let list = g.gen_lists(1);
        g.new_list(list, gl::COMPILE);
        g.tex_image_2d(gl::PROXY_TEXTURE_2D, 0, gl::RGBA as i32, 32, 16, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
        g.end_list();
        seen.push(i64::from(g.get_tex_level_parameter_i(gl::PROXY_TEXTURE_2D, 0, gl::TEXTURE_WIDTH)));
        // Level queries of real targets.
        let t = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, t);
        g.tex_image_2d(gl::TEXTURE_2D, 1, gl::RGB as i32, 4, 2, 0, gl::RGB, gl::UNSIGNED_BYTE, None);
        for (target, level, p) in [
            (gl::TEXTURE_2D, 1, gl::TEXTURE_WIDTH),
            (gl::TEXTURE_2D, 1, gl::TEXTURE_HEIGHT),
            (gl::TEXTURE_2D, 1, gl::TEXTURE_INTERNAL_FORMAT),
            (gl::TEXTURE_2D, 1, gl::TEXTURE_ALPHA_SIZE),
            (gl::TEXTURE_2D, 0, gl::TEXTURE_INTERNAL_FORMAT),
            (gl::TEXTURE_2D, 0, gl::TEXTURE_WIDTH),
            (gl::TEXTURE_CUBE_MAP, 0, gl::TEXTURE_WIDTH),
            (gl::TEXTURE_CUBE_MAP_POSITIVE_X, 0, gl::TEXTURE_WIDTH),
            (gl::TEXTURE_2D, 0, 0x1234),
            (gl::TEXTURE_2D, -1, gl::TEXTURE_WIDTH),
            (0x1234, 0, gl::TEXTURE_WIDTH),
        ] {
            let v = g.get_tex_level_parameter_i(target, level, p);
            let e = g.get_error();
            // What a failing query writes is not GL state.
            seen.push(if e == gl::NO_ERROR { i64::from(v) } else { -1 });
            seen.push(i64::from(e));
        }
    });
}

/// Item 9: glDrawElements with an index type GL rejects records INVALID_ENUM (after the
/// count's INVALID_VALUE, before drawing), also with a count of 0.
#[test]
fn draw_elements_index_types() {
    same_as_real_gl("index types", &|g, seen| {
        g.vertex_pointer(2, 0, &[-1.0, -1.0, 1.0, -1.0, 0.0, 1.0, 0.0, 0.0]);
        g.enable_client_state(gl::VERTEX_ARRAY);
        let idx: Vec<u8> = [0u32, 1, 2].iter().flat_map(|i| i.to_ne_bytes()).collect();
        for (mode, count, ty) in [
            (gl::TRIANGLES, 3, gl::FLOAT),
            (gl::TRIANGLES, 0, gl::FLOAT),
            (gl::TRIANGLES, -1, gl::FLOAT),
            (0x1234, 3, gl::FLOAT),
            (0x1234, -1, gl::UNSIGNED_BYTE),
            (gl::TRIANGLES, 3, gl::BYTE),
            (gl::TRIANGLES, 3, gl::SHORT),
            (gl::TRIANGLES, 3, gl::INT),
            (gl::TRIANGLES, 3, gl::DOUBLE),
            (gl::TRIANGLES, 3, 0x1234),
            (gl::TRIANGLES, 3, gl::UNSIGNED_BYTE),
            (gl::TRIANGLES, 3, gl::UNSIGNED_SHORT),
            (gl::TRIANGLES, 3, gl::UNSIGNED_INT),
        ] {
            g.draw_elements_typed(mode, count, ty, &idx);
            err(g, seen);
        }
        g.begin(gl::TRIANGLES);
        g.draw_elements_typed(gl::TRIANGLES, 3, gl::FLOAT, &idx);
        g.end();
        err(g, seen);
    });
}

/// Texture names span all of GL's name space: 2^32 - 1 is a program's name like any other
/// (it once held ffvk's default cube map and glBindTexture of it recorded INVALID_VALUE),
/// and the default objects (name 0) stay what they were. (TEXTURE_BINDING_* of names
/// above 2^24 are not compared: ffvk's glGet keeps values as f32.)
#[test]
fn texture_names_span_the_whole_range() {
    same_as_real_gl("texture names", &|g, seen| {
        let texel = [200u8, 40, 30, 255].repeat(4);
        for name in [u32::MAX, u32::MAX - 1, 1 << 31] {
            g.bind_texture(gl::TEXTURE_CUBE_MAP, name);
            err(g, seen);
            seen.push(i64::from(g.is_texture(name)));
            // A cube map now: binding it as 2D is INVALID_OPERATION.
            g.bind_texture(gl::TEXTURE_2D, name);
            err(g, seen);
            g.delete_textures(&[name]);
            err(g, seen);
            seen.push(i64::from(g.is_texture(name)));
            g.bind_texture(gl::TEXTURE_2D, name);
            g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 2, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&texel));
            err(g, seen);
            seen.push(i64::from(g.get_tex_level_parameter_i(gl::TEXTURE_2D, 0, gl::TEXTURE_WIDTH)));
        }
        // The default cube map (name 0) is still there, distinct from the named ones.
        g.bind_texture(gl::TEXTURE_CUBE_MAP, 0);
        g.tex_image_2d(
            gl::TEXTURE_CUBE_MAP_POSITIVE_X,
            0,
            gl::RGBA as i32,
            2,
            2,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&texel),
        );
        err(g, seen);
        seen.push(i64::from(g.get_tex_level_parameter_i(gl::TEXTURE_CUBE_MAP_POSITIVE_X, 0, gl::TEXTURE_WIDTH)));
        g.bind_texture(gl::TEXTURE_CUBE_MAP, u32::MAX);
        seen.push(i64::from(g.get_tex_level_parameter_i(gl::TEXTURE_CUBE_MAP_POSITIVE_X, 0, gl::TEXTURE_WIDTH)));
        g.delete_textures(&[0, u32::MAX]);
        err(g, seen);
        seen.push(g.gen_textures(3).len() as i64);
        err(g, seen);
    });
}

/// A texture named 2^32 - 1 renders as any other (judged against llvmpipe; the control
/// draws a differently coloured texture under the same name).
#[test]
fn texture_named_max_renders() {
    fn scene(g: &mut dyn Gl, texel: [u8; 4]) {
        ffvk_tests::ortho_window(g, 32, 32);
        g.clear_color(0.0, 0.0, 0.2, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        g.bind_texture(gl::TEXTURE_2D, u32::MAX);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
        g.tex_image_2d(
            gl::TEXTURE_2D,
            0,
            gl::RGBA as i32,
            2,
            2,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&texel.repeat(4)),
        );
        g.enable(gl::TEXTURE_2D);
        ffvk_tests::window_quad(g, 4.0, 4.0, 28.0, 28.0);
    }
    init_env();
    ffvk_tests::judge(
        "texture_named_max",
        32,
        32,
        ffvk_tests::Tolerance::DEFAULT,
        &|g| scene(g, [220, 60, 20, 255]),
        &|g| scene(g, [20, 220, 60, 255]),
    );
}
