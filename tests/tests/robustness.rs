//! Issue 19 (robustness round 2), the GL core: legal GL that re-specifies attached storage,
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

#[allow(dead_code)]
fn elapsed_under(start: Instant, limit: Duration, what: &str) {
    assert!(start.elapsed() < limit, "{what} took {:?} (limit {limit:?})", start.elapsed());
}

#[test]
#[ignore]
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
