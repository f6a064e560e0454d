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
