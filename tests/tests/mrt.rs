//! Colour attachments 1…7 of a framebuffer object (EXT/ARB_framebuffer_object): attaching
//! textures and renderbuffers there, selecting them with glDrawBuffer / glReadBuffer /
//! glDrawBuffers(1, …), completeness with an empty selected attachment, glClear, draws,
//! glReadPixels, glCopyTexImage2D, glCopyPixels and glBlitFramebuffer of attachment n,
//! ping-pong between two attachments of one framebuffer, glPushAttrib(COLOR_BUFFER_BIT) of
//! the draw buffer, and the attachment-point errors; and RGB attachments (RGB8 and RGB16
//! textures, an RGB8 renderbuffer) whose alpha GL reads as 1: DST_ALPHA blending, ALPHA_BITS,
//! read-backs and sampling the texture afterwards. Every value is compared with real GL
//! (llvmpipe): framebuffer statuses, errors and glGet values exactly, pixels within 2/255.

use ffvk::{gl, Gl};
use ffvk_tests::*;

/// GL_COLOR_ATTACHMENTn.
const fn att(n: u32) -> u32 {
    gl::COLOR_ATTACHMENT0 + n
}

const W: i32 = 8;

/// One line of the transcript: a label and values.
type Line = (String, Vec<i32>);

struct Log(Vec<Line>);

impl Log {
    fn push(&mut self, what: &str, v: Vec<i32>) {
        self.0.push((what.to_string(), v));
    }
    fn error(&mut self, what: &str, g: &mut dyn Gl) {
        let e = g.get_error() as i32;
        self.push(&format!("{what}: error"), vec![e]);
    }
    fn pixel(&mut self, what: &str, g: &mut dyn Gl, x: i32, y: i32) {
        let p = g.read_pixels(x, y, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE);
        self.push(&format!("{what}: pixel"), p.iter().map(|&b| b as i32).collect());
    }
    fn get(&mut self, what: &str, g: &mut dyn Gl, pname: u32) {
        let v = g.get_integer_v(pname);
        self.push(&format!("{what}: get 0x{pname:04x}"), v);
    }
}

/// A W×W RGBA8 texture (nearest filtering) with `internal` storage and no data.
fn texture(g: &mut dyn Gl, internal: u32) -> u32 {
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
    g.tex_image_2d(gl::TEXTURE_2D, 0, internal as i32, W, W, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
    t
}

fn clear(g: &mut dyn Gl, c: [f32; 4]) {
    g.clear_color(c[0], c[1], c[2], c[3]);
    g.clear(gl::COLOR_BUFFER_BIT);
}

/// A flat quad over the left half of the framebuffer.
fn left_half(g: &mut dyn Gl, c: [f32; 4]) {
    g.color4f(c[0], c[1], c[2], c[3]);
    g.rect_f(0.0, 0.0, (W / 2) as f32, W as f32);
}

/// Attachments 0 and 1 of one framebuffer: draws, clears and reads of each, ping-pong
/// sampling of one while drawing into the other, copies and a blit out of attachment 1.
fn two_attachments(g: &mut dyn Gl, log: &mut Log) {
    ortho_window(g, W as u32, W as u32);
    let t0 = texture(g, gl::RGBA8);
    let t1 = texture(g, gl::RGBA8);
    let fb = g.gen_framebuffers(1)[0];
    g.bind_framebuffer(gl::FRAMEBUFFER, fb);
    g.framebuffer_texture_2d(gl::FRAMEBUFFER, att(0), gl::TEXTURE_2D, t0, 0);
    g.framebuffer_texture_2d(gl::FRAMEBUFFER, att(1), gl::TEXTURE_2D, t1, 0);
    log.error("attach", g);
    let status = g.check_framebuffer_status(gl::FRAMEBUFFER) as i32;
    log.push("status", vec![status]);
    log.get("max attachments", g, 0x8CDF);
    clear(g, [1.0, 0.0, 0.0, 1.0]);
    g.draw_buffer(att(1));
    log.get("draw buffer", g, gl::DRAW_BUFFER);
    log.get("draw buffer 0", g, 0x8825);
    clear(g, [0.0, 1.0, 0.0, 0.5]);
    left_half(g, [0.0, 0.0, 1.0, 1.0]);
    log.error("draw into 1", g);
    for (n, x) in [(0, 1), (0, 6), (1, 1), (1, 6)] {
        g.read_buffer(att(n));
        log.pixel(&format!("attachment {n} x {x}"), g, x, 3);
    }
    log.get("read buffer", g, gl::READ_BUFFER);
    // Ping-pong: draw attachment 1's texture into attachment 0, then read both.
    g.draw_buffer(att(0));
    g.enable(gl::TEXTURE_2D);
    g.bind_texture(gl::TEXTURE_2D, t1);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
    g.color4f(1.0, 1.0, 1.0, 1.0);
    window_quad(g, 0.0, 0.0, W as f32, (W / 2) as f32);
    g.disable(gl::TEXTURE_2D);
    g.read_buffer(att(0));
    log.pixel("ping-pong 0 bottom left", g, 1, 1);
    log.pixel("ping-pong 0 bottom right", g, 6, 1);
    log.pixel("ping-pong 0 top", g, 6, 6);
    // glDrawBuffers(1, …) selects as glDrawBuffer does.
    g.draw_buffers(1, &[att(1)]);
    log.get("draw buffers", g, gl::DRAW_BUFFER);
    g.color4f(1.0, 1.0, 0.0, 1.0);
    g.rect_f(0.0, 6.0, W as f32, W as f32);
    g.read_buffer(att(1));
    log.pixel("draw buffers 1 top", g, 6, 7);
    // glCopyTexImage2D and glCopyPixels read the read buffer.
    let copy = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, copy);
    g.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA8, 0, 0, W, W, 0);
    log.error("copy tex image", g);
    let px = g.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, 0);
    let texels = [0, 6 * 4, 7 * W * 4 + 24].iter().filter_map(|&i| px.get(i as usize..i as usize + 4));
    log.push("copied texels pixel", texels.flatten().map(|&b| i32::from(b)).collect());
    g.draw_buffer(att(0));
    g.raster_pos3f(0.0, 0.0, 0.0);
    g.copy_pixels(4, 0, 4, 4, gl::COLOR);
    g.read_buffer(att(0));
    log.pixel("copy pixels into 0", g, 1, 1);
    // A blit from attachment 1 into the window.
    g.read_buffer(att(1));
    g.bind_framebuffer(gl::DRAW_FRAMEBUFFER, 0);
    g.blit_framebuffer([0, 0, W, W], [0, 0, W, W], gl::COLOR_BUFFER_BIT, gl::NEAREST);
    log.error("blit", g);
    g.bind_framebuffer(gl::FRAMEBUFFER, 0);
    for (x, y) in [(1, 3), (6, 3), (6, 7)] {
        log.pixel(&format!("window after blit {x},{y}"), g, x, y);
    }
    g.delete_framebuffers(&[fb]);
    g.delete_textures(&[t0, t1, copy]);
    log.error("end", g);
}

/// A framebuffer with attachment 3 only (a renderbuffer), attachments without images,
/// glPushAttrib of the draw buffer, and the attachment-point errors.
fn sparse_attachments(g: &mut dyn Gl, log: &mut Log) {
    ortho_window(g, W as u32, W as u32);
    let rb = g.gen_renderbuffers(1)[0];
    g.bind_renderbuffer(gl::RENDERBUFFER, rb);
    g.renderbuffer_storage(gl::RENDERBUFFER, gl::RGBA8, W, W);
    let fb = g.gen_framebuffers(1)[0];
    g.bind_framebuffer(gl::FRAMEBUFFER, fb);
    g.framebuffer_renderbuffer(gl::FRAMEBUFFER, att(3), gl::RENDERBUFFER, rb);
    let status = g.check_framebuffer_status(gl::FRAMEBUFFER) as i32;
    log.push("status, draw buffer 0 empty", vec![status]);
    log.error("attach 3", g);
    g.draw_buffer(att(3));
    g.read_buffer(att(3));
    let status = g.check_framebuffer_status(gl::FRAMEBUFFER) as i32;
    log.push("status, buffers on 3", vec![status]);
    clear(g, [0.25, 0.5, 0.75, 1.0]);
    left_half(g, [1.0, 0.0, 1.0, 1.0]);
    log.pixel("attachment 3 left", g, 1, 1);
    log.pixel("attachment 3 right", g, 6, 1);
    // Draws and clears through an empty attachment write nothing.
    g.draw_buffer(att(5));
    clear(g, [1.0, 1.0, 1.0, 1.0]);
    left_half(g, [0.0, 1.0, 0.0, 1.0]);
    log.error("draw into empty 5", g);
    log.pixel("attachment 3 after 5", g, 1, 1);
    // PushAttrib(COLOR_BUFFER_BIT) keeps the draw buffer.
    g.draw_buffer(att(3));
    g.push_attrib(gl::COLOR_BUFFER_BIT);
    g.draw_buffer(att(6));
    g.pop_attrib();
    log.get("popped draw buffer", g, gl::DRAW_BUFFER);
    // Reading an empty attachment.
    g.read_buffer(att(2));
    let _ = g.read_pixels(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE);
    log.error("read empty 2", g);
    // Detaching: the framebuffer has no image left.
    g.framebuffer_renderbuffer(gl::FRAMEBUFFER, att(3), gl::RENDERBUFFER, 0);
    let status = g.check_framebuffer_status(gl::FRAMEBUFFER) as i32;
    log.push("status, detached", vec![status]);
    // Attachment points beyond MAX_COLOR_ATTACHMENTS, and tokens glDrawBuffer refuses.
    for a in [att(7), att(8), att(15), att(16), 0x1234] {
        g.framebuffer_renderbuffer(gl::FRAMEBUFFER, a, gl::RENDERBUFFER, rb);
        log.error(&format!("renderbuffer on 0x{a:04x}"), g);
        let t = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, t);
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA8 as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
        g.framebuffer_texture_2d(gl::FRAMEBUFFER, a, gl::TEXTURE_2D, t, 0);
        log.error(&format!("texture on 0x{a:04x}"), g);
        g.draw_buffer(a);
        log.error(&format!("draw buffer 0x{a:04x}"), g);
        g.read_buffer(a);
        log.error(&format!("read buffer 0x{a:04x}"), g);
        g.delete_textures(&[t]);
    }
    // (The window's own rules are not compared here: llvmpipe's "window" in this harness
    // is a framebuffer object, ffvk-ref `fbo.rs`.)
    g.bind_framebuffer(gl::FRAMEBUFFER, 0);
    g.delete_framebuffers(&[fb]);
    g.delete_renderbuffers(&[rb]);
    log.error("end", g);
}

/// RGB attachments: DST_ALPHA blending sees 1, ALPHA_BITS is 0, reads give alpha 1, and the
/// texture drawn into samples with alpha 1.
fn rgb_attachments(g: &mut dyn Gl, log: &mut Log) {
    ortho_window(g, W as u32, W as u32);
    for (name, internal, renderbuffer) in
        [("RGB8", gl::RGB8, false), ("RGB", gl::RGB, false), ("RGB16", gl::RGB16, false), ("RGB8 rb", gl::RGB8, true)]
    {
        let fb = g.gen_framebuffers(1)[0];
        g.bind_framebuffer(gl::FRAMEBUFFER, fb);
        let (tex, rb) = if renderbuffer {
            let rb = g.gen_renderbuffers(1)[0];
            g.bind_renderbuffer(gl::RENDERBUFFER, rb);
            g.renderbuffer_storage(gl::RENDERBUFFER, internal, W, W);
            g.framebuffer_renderbuffer(gl::FRAMEBUFFER, att(0), gl::RENDERBUFFER, rb);
            (0, rb)
        } else {
            let t = texture(g, internal);
            g.framebuffer_texture_2d(gl::FRAMEBUFFER, att(0), gl::TEXTURE_2D, t, 0);
            (t, 0)
        };
        let status = g.check_framebuffer_status(gl::FRAMEBUFFER) as i32;
        log.push(&format!("{name}: status"), vec![status]);
        log.get(name, g, gl::ALPHA_BITS);
        log.get(name, g, gl::RED_BITS);
        clear(g, [0.2, 0.4, 0.6, 0.0]);
        g.enable(gl::BLEND);
        // Destination alpha 1: the source is taken whole, the destination not at all.
        g.blend_func(gl::DST_ALPHA, gl::ONE_MINUS_DST_ALPHA);
        left_half(g, [0.8, 0.2, 0.4, 0.3]);
        // SRC_ALPHA_SATURATE: min(As, 1 - Ad) = 0.
        g.blend_func(gl::SRC_ALPHA_SATURATE, gl::ONE);
        g.color4f(0.5, 0.5, 0.5, 0.5);
        g.rect_f((W / 2) as f32, 0.0, W as f32, (W / 2) as f32);
        g.disable(gl::BLEND);
        log.pixel(&format!("{name}: dst alpha"), g, 1, 1);
        log.pixel(&format!("{name}: saturate"), g, 6, 1);
        log.pixel(&format!("{name}: cleared"), g, 6, 6);
        log.error(name, g);
        g.bind_framebuffer(gl::FRAMEBUFFER, 0);
        if tex != 0 {
            // Sampled afterwards, the texture's alpha is 1: blended with SRC_ALPHA over black,
            // the colour comes through whole.
            clear(g, [0.0, 0.0, 0.0, 1.0]);
            g.enable(gl::TEXTURE_2D);
            g.bind_texture(gl::TEXTURE_2D, tex);
            g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
            g.enable(gl::BLEND);
            g.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
            window_quad(g, 0.0, 0.0, W as f32, W as f32);
            g.disable(gl::BLEND);
            g.disable(gl::TEXTURE_2D);
            log.pixel(&format!("{name}: sampled"), g, 1, 1);
            g.delete_textures(&[tex]);
        }
        if rb != 0 {
            g.delete_renderbuffers(&[rb]);
        }
        g.delete_framebuffers(&[fb]);
        log.error(&format!("{name}: end"), g);
    }
}

/// Runs `scene` on ffvk (under validation) and llvmpipe and compares the transcripts:
/// pixels within 2/255, everything else exactly.
fn compare_with_llvmpipe(scene: fn(&mut dyn Gl, &mut Log)) {
    let (mut ctx, log) = validated_context(W as u32, W as u32);
    let mut ours = Log(Vec::new());
    scene(&mut ctx, &mut ours);
    teardown(ctx, &log);
    let mut r = ref_gl(W as u32, W as u32);
    let mut theirs = Log(Vec::new());
    scene(&mut r, &mut theirs);
    assert_eq!(ours.0.len(), theirs.0.len());
    let bad: Vec<String> = ours
        .0
        .iter()
        .zip(&theirs.0)
        .filter(|((what, o), (_, t))| {
            let tol = if what.ends_with("pixel") { 2 } else { 0 };
            o.len() != t.len() || o.iter().zip(t).any(|(a, b)| (a - b).abs() > tol)
        })
        .map(|((what, o), (_, t))| format!("{what}: ffvk {o:?}, llvmpipe {t:?}"))
        .collect();
    assert!(bad.is_empty(), "{} of {} differ:\n{}", bad.len(), ours.0.len(), bad.join("\n"));
}

#[test]
fn attachments_zero_and_one_draw_read_copy_and_blit_as_llvmpipe() {
    compare_with_llvmpipe(two_attachments);
}

#[test]
fn sparse_attachments_empty_buffers_push_attrib_and_errors_as_llvmpipe() {
    compare_with_llvmpipe(sparse_attachments);
}

#[test]
fn rgb_attachments_read_destination_alpha_as_one_as_llvmpipe() {
    compare_with_llvmpipe(rgb_attachments);
}
