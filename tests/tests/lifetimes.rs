//! Object lifetimes. GL lets an application delete or drop anything at any
//! time, while Vulkan forbids destroying what pending work uses; ffvk bridges the two by
//! retiring objects through the frame ring. These tests delete textures, framebuffers and
//! renderbuffers that recorded or in-flight work still uses, drop contexts with work in
//! flight and interleave two contexts, all under the validation layer, whose leak report at
//! device destruction `assert_clean` reads — and one test proves a leak would be reported.

use std::sync::Arc;

use ffvk::{gl, Gl, MessageLog};
use ffvk_tests::*;

const W: u32 = 64;
const H: u32 = 64;

fn context() -> (ffvk::Context, MessageLog) {
    validated_context(W, H)
}

/// A new 4×4 single-colour texture, bound to TEXTURE_2D with REPLACE.
fn solid_texture(g: &mut dyn Gl, rgba: [u8; 4]) -> u32 {
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    let texels: Vec<u8> = rgba.iter().copied().cycle().take(4 * 4 * 4).collect();
    g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&texels));
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
    t
}

fn textured_quad(g: &mut dyn Gl, x0: f32, y0: f32, x1: f32, y1: f32) {
    g.enable(gl::TEXTURE_2D);
    window_quad(g, x0, y0, x1, y1);
    g.disable(gl::TEXTURE_2D);
}

fn clear(g: &mut dyn Gl) {
    g.clear_color(0.0, 0.0, 0.0, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
}

#[test]
fn deleting_a_texture_the_unflushed_frame_samples_is_safe() {
    let (mut ctx, log) = context();
    clear(&mut ctx);
    ortho_window(&mut ctx, W, H);
    let t = solid_texture(&mut ctx, [255, 0, 0, 255]);
    textured_quad(&mut ctx, 0.0, 0.0, 32.0, 64.0);
    // The draw above is only recorded in the command list: the deletion follows it there.
    ctx.delete_textures(&[t]);
    assert!(!ctx.is_texture(t));
    ctx.color3f(0.0, 1.0, 0.0);
    window_quad(&mut ctx, 32.0, 0.0, 64.0, 64.0);
    ctx.finish();
    assert_eq!(ctx.backend().live_textures(), 0, "the deleted texture's image is gone after finish");
    let img = ffvk::snapshot(&mut ctx, W, H).expect("snapshot");
    assert_color("drawn before the delete", probe(&img, 10, 10), [255, 0, 0, 255], 0);
    assert_color("drawn after", probe(&img, 50, 10), [0, 255, 0, 255], 0);
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    teardown(ctx, &log);
}

#[test]
fn deleting_a_texture_in_flight_frames_sample_is_safe() {
    let (mut ctx, log) = context();
    let (bytes0, _) = ctx.backend().device().memory_stats();
    for frame in 0..6u8 {
        clear(&mut ctx);
        ortho_window(&mut ctx, W, H);
        let colour = [40 * frame, 255 - 40 * frame, 128, 255];
        let t = solid_texture(&mut ctx, colour);
        textured_quad(&mut ctx, 0.0, 0.0, 64.0, 64.0);
        // Submitted, not waited for: the GPU may still be sampling when the name dies.
        ctx.flush();
        ctx.delete_textures(&[t]);
        // Keep rendering into the same frame slot ring while the deletion is pending.
        ctx.color3f(0.0, 0.0, 1.0);
        window_quad(&mut ctx, 48.0, 48.0, 64.0, 64.0);
        ctx.flush();
        if frame % 2 == 1 {
            let img = ffvk::snapshot(&mut ctx, W, H).expect("snapshot");
            assert_color(&format!("frame {frame}"), probe(&img, 10, 10), colour, 0);
            assert_color(&format!("frame {frame} overlay"), probe(&img, 60, 60), [0, 0, 255, 255], 0);
        }
    }
    ctx.finish();
    assert_eq!(ctx.backend().live_textures(), 0);
    let (bytes, _) = ctx.backend().device().memory_stats();
    // Readback buffer and rings may have been created on the way; texture memory must not stay.
    assert!(bytes <= bytes0 + (1 << 20), "device memory after deleting every texture: {bytes0} -> {bytes}");
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    teardown(ctx, &log);
}

#[test]
fn live_textures_counts_back_down_after_finish() {
    let (mut ctx, log) = context();
    clear(&mut ctx);
    ortho_window(&mut ctx, W, H);
    let keep = solid_texture(&mut ctx, [9, 9, 9, 255]);
    let names: Vec<u32> = (0..5).map(|i| solid_texture(&mut ctx, [i * 50, 0, 0, 255])).collect();
    textured_quad(&mut ctx, 0.0, 0.0, 64.0, 64.0);
    ctx.finish();
    assert_eq!(ctx.backend().live_textures(), 6);
    ctx.delete_textures(&names);
    // Texture 0 and unknown names are ignored (GL): the count is unaffected by them.
    ctx.delete_textures(&[0, 12345]);
    ctx.finish();
    assert_eq!(ctx.backend().live_textures(), 1, "only the kept texture remains");
    ctx.delete_textures(&[keep]);
    ctx.finish();
    assert_eq!(ctx.backend().live_textures(), 0);
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    teardown(ctx, &log);
}

#[test]
fn deleting_bound_framebuffers_and_renderbuffers_is_safe() {
    let (mut ctx, log) = context();
    // FBO 1: a texture colour attachment and a depth renderbuffer.
    let color = ctx.gen_textures(1)[0];
    ctx.bind_texture(gl::TEXTURE_2D, color);
    ctx.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 32, 32, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
    ctx.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    ctx.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
    ctx.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
    let rbs = ctx.gen_renderbuffers(2);
    ctx.bind_renderbuffer(gl::RENDERBUFFER, rbs[0]);
    ctx.renderbuffer_storage(gl::RENDERBUFFER, gl::DEPTH_COMPONENT24, 32, 32);
    let fbos = ctx.gen_framebuffers(2);
    ctx.bind_framebuffer(gl::FRAMEBUFFER, fbos[0]);
    ctx.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, color, 0);
    ctx.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::RENDERBUFFER, rbs[0]);
    assert_eq!(ctx.check_framebuffer_status(gl::FRAMEBUFFER), gl::FRAMEBUFFER_COMPLETE);
    ctx.enable(gl::DEPTH_TEST);
    clear(&mut ctx);
    ortho_window(&mut ctx, 32, 32);
    ctx.color3f(1.0, 1.0, 0.0);
    window_quad(&mut ctx, 0.0, 0.0, 32.0, 32.0);
    ctx.flush();
    // Delete the depth renderbuffer while attached to the bound FBO and used by a submitted
    // frame, then keep drawing (now without depth), unflushed.
    ctx.delete_renderbuffers(&[rbs[0]]);
    ctx.color3f(1.0, 0.0, 1.0);
    window_quad(&mut ctx, 0.0, 0.0, 16.0, 32.0);

    // FBO 2: a colour renderbuffer, deleted with an unflushed draw into it, while bound.
    ctx.bind_framebuffer(gl::FRAMEBUFFER, fbos[1]);
    ctx.bind_renderbuffer(gl::RENDERBUFFER, rbs[1]);
    ctx.renderbuffer_storage(gl::RENDERBUFFER, gl::RGBA8, 32, 32);
    ctx.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::RENDERBUFFER, rbs[1]);
    assert_eq!(ctx.check_framebuffer_status(gl::FRAMEBUFFER), gl::FRAMEBUFFER_COMPLETE);
    clear(&mut ctx);
    window_quad(&mut ctx, 0.0, 0.0, 32.0, 32.0);
    ctx.delete_renderbuffers(&[rbs[1]]);
    // Drawing into the now colourless FBO draws nothing, safely, and raises what real GL
    // raises (drawing_into_a_colourless_fbo_raises_what_real_gl_raises runs it on both).
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    window_quad(&mut ctx, 0.0, 0.0, 32.0, 32.0);
    assert_eq!(ctx.get_error(), gl::INVALID_FRAMEBUFFER_OPERATION);
    // Deleting the bound FBO reverts to the default framebuffer (GL).
    ctx.delete_framebuffers(&[fbos[1]]);
    assert!(!ctx.is_framebuffer(fbos[1]));

    // FBO 1 is bound again and deleted with a draw into its texture still unflushed.
    ctx.bind_framebuffer(gl::FRAMEBUFFER, fbos[0]);
    ctx.color3f(0.0, 1.0, 1.0);
    window_quad(&mut ctx, 16.0, 16.0, 32.0, 32.0);
    ctx.delete_framebuffers(&[fbos[0]]);

    // The default framebuffer shows what the texture received.
    ctx.disable(gl::DEPTH_TEST);
    clear(&mut ctx);
    ortho_window(&mut ctx, W, H);
    ctx.bind_texture(gl::TEXTURE_2D, color);
    textured_quad(&mut ctx, 0.0, 0.0, 64.0, 64.0);
    let img = ffvk::snapshot(&mut ctx, W, H).expect("snapshot");
    assert_color("magenta, drawn after the depth buffer died", probe(&img, 8, 8), [255, 0, 255, 255], 0);
    assert_color("yellow, drawn with depth", probe(&img, 48, 8), [255, 255, 0, 255], 0);
    assert_color("cyan, drawn just before the FBO died", probe(&img, 48, 48), [0, 255, 255, 255], 0);
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    ctx.delete_textures(&[color]);
    ctx.finish();
    assert_eq!(ctx.backend().live_textures(), 0, "textures and renderbuffers all freed");
    teardown(ctx, &log);
}

/// An FBO whose only (colour) renderbuffer is deleted while it is bound: GL detaches the
/// renderbuffer from the bound framebuffer (GL 3.0 §4.4.2, EXT_framebuffer_object), which
/// leaves it incomplete (no attachment), so drawing raises INVALID_FRAMEBUFFER_OPERATION.
/// Returns (status after the delete, the error of a draw).
fn colourless_fbo_draw(g: &mut dyn Gl) -> (u32, u32) {
    let fbo = g.gen_framebuffers(1)[0];
    let rb = g.gen_renderbuffers(1)[0];
    g.bind_framebuffer(gl::FRAMEBUFFER, fbo);
    g.bind_renderbuffer(gl::RENDERBUFFER, rb);
    g.renderbuffer_storage(gl::RENDERBUFFER, gl::RGBA8, 32, 32);
    g.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::RENDERBUFFER, rb);
    assert_eq!(g.check_framebuffer_status(gl::FRAMEBUFFER), gl::FRAMEBUFFER_COMPLETE);
    ortho_window(g, 32, 32);
    g.color3f(1.0, 1.0, 0.0);
    window_quad(g, 0.0, 0.0, 32.0, 32.0);
    g.delete_renderbuffers(&[rb]);
    assert_eq!(g.get_error(), gl::NO_ERROR);
    let status = g.check_framebuffer_status(gl::FRAMEBUFFER);
    window_quad(g, 0.0, 0.0, 32.0, 32.0);
    let e = g.get_error();
    g.bind_framebuffer(gl::FRAMEBUFFER, 0);
    g.delete_framebuffers(&[fbo]);
    (status, e)
}

#[test]
fn drawing_into_a_colourless_fbo_raises_what_real_gl_raises() {
    let mut r = ref_gl(W, H);
    let theirs = colourless_fbo_draw(&mut r);
    drop(r);
    assert_eq!(
        theirs,
        (gl::FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT, gl::INVALID_FRAMEBUFFER_OPERATION),
        "real GL's answer changed"
    );
    let (mut ctx, log) = context();
    let ours = colourless_fbo_draw(&mut ctx);
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    teardown(ctx, &log);
    assert_eq!(ours, theirs, "ffvk (status, draw error) vs real GL");
}

#[test]
fn dropping_a_context_with_work_in_flight_is_clean() {
    for unflushed in [false, true] {
        let (mut ctx, log) = context();
        for i in 0..4 {
            clear(&mut ctx);
            ortho_window(&mut ctx, W, H);
            solid_texture(&mut ctx, [i * 60, 0, 0, 255]);
            textured_quad(&mut ctx, 0.0, 0.0, 64.0, 64.0);
            ctx.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::RGB, 0, 0, 32, 32, 0);
            ctx.flush();
        }
        if unflushed {
            // And a frame still recording, never submitted.
            textured_quad(&mut ctx, 0.0, 0.0, 64.0, 64.0);
            ctx.read_pixels(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE);
            textured_quad(&mut ctx, 0.0, 0.0, 32.0, 64.0);
        }
        assert_eq!(ctx.get_error(), gl::NO_ERROR);
        teardown(ctx, &log);
    }
}

#[test]
fn two_contexts_interleaved_in_one_thread_are_independent_and_clean() {
    let (mut a, log_a) = context();
    let (mut b, log_b) = context();
    let mut ta = solid_texture(&mut a, [255, 0, 0, 255]);
    let tb = solid_texture(&mut b, [0, 0, 255, 255]);
    for frame in 0..4 {
        for (g, t) in [(&mut a as &mut dyn Gl, ta), (&mut b as &mut dyn Gl, tb)] {
            clear(g);
            ortho_window(g, W, H);
            g.bind_texture(gl::TEXTURE_2D, t);
            textured_quad(g, 0.0, 0.0, 32.0, 64.0);
        }
        // Interleave flush points: one context's submission between the other's draws.
        a.flush();
        b.color3f(0.0, 1.0, 0.0);
        b.begin(gl::TRIANGLES);
        b.vertex2f(32.0, 0.0);
        b.vertex2f(64.0, 0.0);
        b.vertex2f(64.0, 64.0);
        b.end();
        a.color3f(1.0, 1.0, 1.0);
        window_quad(&mut a, 32.0, 0.0, 64.0, 64.0);
        if frame == 1 {
            // Replace A's texture mid-stream; B's, created at the same time, is unaffected.
            a.delete_textures(&[ta]);
            ta = solid_texture(&mut a, [255, 128, 0, 255]);
            assert!(b.is_texture(tb));
        }
        let ia = ffvk::snapshot(&mut a, W, H).expect("snapshot");
        let ib = ffvk::snapshot(&mut b, W, H).expect("snapshot");
        // Frame 1 drew with the red texture before replacing it; the orange one shows from
        // frame 2 on.
        let want_a = if frame >= 2 { [255, 128, 0, 255] } else { [255, 0, 0, 255] };
        assert_color(&format!("A frame {frame}"), probe(&ia, 10, 10), want_a, 0);
        assert_color(&format!("A frame {frame} right"), probe(&ia, 50, 32), [255, 255, 255, 255], 0);
        assert_color(&format!("B frame {frame}"), probe(&ib, 10, 10), [0, 0, 255, 255], 0);
        assert_color(&format!("B frame {frame} triangle"), probe(&ib, 60, 10), [0, 255, 0, 255], 0);
    }
    assert_eq!(a.get_error(), gl::NO_ERROR);
    assert_eq!(b.get_error(), gl::NO_ERROR);
    // Drop in creation order (not the reverse): neither may depend on the other.
    teardown(a, &log_a);
    b.finish();
    teardown(b, &log_b);
}

#[test]
fn a_leaked_vulkan_object_would_be_reported() {
    // Proves the harness' leak check has teeth: a VkBuffer that is never destroyed must
    // show up in the log when its device is destroyed.
    init_env();
    let instance = ffvk_vk::Instance::new(&ffvk_vk::InstanceOptions { validation: true, extensions: vec![] })
        .expect("instance with validation");
    let log = instance.messages();
    let device = ffvk_vk::Device::new(Arc::new(instance), &ffvk_vk::DeviceChoice::Lavapipe).expect("device");
    let buffer = ffvk_vk::Buffer::new(&device, "leaked", 4096, ffvk_vk::vk::BufferUsageFlags::VERTEX_BUFFER, true)
        .expect("buffer");
    // Leak the buffer without leaking the device: forgetting it also forgets the
    // Arc<Device> it holds, so give that reference back by hand (the forgotten value never
    // touches it again). Otherwise the device — and the leak report — would never come.
    std::mem::forget(buffer);
    let raw = Arc::into_raw(device.clone());
    // SAFETY: `raw` comes from Arc::into_raw; the first decrement balances that clone, the
    // second the reference inside the forgotten buffer. `device` still holds one.
    unsafe {
        Arc::decrement_strong_count(raw);
        Arc::decrement_strong_count(raw);
    }
    assert_eq!(Arc::strong_count(&device), 1);
    drop(device);
    let problems = log.problems();
    let leak = problems.iter().find(|m| {
        m.text.contains("VkBuffer")
            && (m.id_name.contains("vkDestroyDevice") || m.text.contains("ObjectTracker") || m.text.contains("leak"))
    });
    let all: Vec<String> = problems.iter().map(|m| format!("[{}] {}", m.id_name, m.text)).collect();
    assert!(leak.is_some(), "no leak report for the VkBuffer; the log had:\n{}", all.join("\n"));
    println!("leak reported as [{}]", leak.map(|m| m.id_name.as_str()).unwrap_or_default());
    // And assert_clean, the check every scene uses, would have failed on it.
    let caught = std::panic::catch_unwind(|| assert_clean(&log));
    assert!(caught.is_err(), "assert_clean must fail on a leak");
}
