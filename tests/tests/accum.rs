//! The accumulation buffer (GL 2.1 §4.2.4): every glAccum operation, accumulation clears,
//! scissor and colour mask, the jittered-frame antialiasing and motion-blur scenes, state,
//! display lists and errors.
//!
//! The reference: Mesa's surfaceless EGL has no config with an accumulation buffer (all
//! 40 of llvmpipe's report ACCUM_*_BITS 0, measured), so real GL cannot run glAccum here.
//! The scenes' frames are drawn by llvmpipe and read back, and the accumulation is done on
//! them by [`Model`], Mesa's `main/accum.c` arithmetic on its RGBA_SNORM16 buffer (what
//! llvmpipe runs with a GLX visual that has one), with the scissor box and colour mask
//! read back from llvmpipe. ffvk runs the same scenes with glAccum. Everything that needs
//! no accumulation buffer (values, clamping, attrib groups, lists, errors with a
//! framebuffer object bound) is compared with llvmpipe directly.

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;
use image::RgbaImage;

const W: u32 = 96;
const H: u32 = 72;

/// Where a scene's accumulation calls go.
trait Accum {
    /// glClearAccum(v) then glClear(ACCUM_BUFFER_BIT).
    fn clear(&mut self, g: &mut dyn Gl, v: [f32; 4]);
    /// glAccum(op, value).
    fn op(&mut self, g: &mut dyn Gl, op: GLenum, value: f32);
}

/// ffvk: the real calls.
struct Direct;

impl Accum for Direct {
    fn clear(&mut self, g: &mut dyn Gl, [r, gg, b, a]: [f32; 4]) {
        g.clear_accum(r, gg, b, a);
        g.clear(gl::ACCUM_BUFFER_BIT);
    }
    fn op(&mut self, g: &mut dyn Gl, op: GLenum, value: f32) {
        g.accum(op, value);
    }
}

/// Mesa's accumulation on llvmpipe's frames (upright images, 16-bit units).
struct Model {
    acc: Vec<[i32; 4]>,
    /// The colour buffer after GL_RETURN (the scene ends there).
    returned: Option<RgbaImage>,
}

impl Model {
    fn new() -> Self {
        Self { acc: vec![[0; 4]; (W * H) as usize], returned: None }
    }

    /// The scissored region as upright-image (x, row) ranges.
    fn region(g: &mut dyn Gl) -> (std::ops::Range<u32>, std::ops::Range<u32>) {
        let (mut x0, mut y0, mut x1, mut y1) = (0, 0, W as i32, H as i32);
        if g.is_enabled(gl::SCISSOR_TEST) {
            let b = g.get_integer_v(gl::SCISSOR_BOX);
            (x0, y0, x1, y1) = (b[0].max(0), b[1].max(0), (b[0] + b[2]).min(W as i32), (b[1] + b[3]).min(H as i32));
        }
        let rows = (H as i32 - y1).max(0) as u32..(H as i32 - y0).max(0) as u32;
        (x0.max(0) as u32..x1.max(x0) as u32, rows)
    }

    fn each(&mut self, g: &mut dyn Gl, mut f: impl FnMut(&mut [i32; 4], [u8; 4])) {
        assert!(self.returned.is_none(), "the model's scenes end with GL_RETURN");
        let frame = ffvk::snapshot(g, W, H).expect("llvmpipe readback");
        let (xs, rows) = Self::region(g);
        for row in rows {
            for x in xs.clone() {
                f(&mut self.acc[(row * W + x) as usize], frame.get_pixel(x, row).0);
            }
        }
    }
}

/// Mesa's FLOAT_TO_SHORT.
fn float_to_short(x: f32) -> i32 {
    ((65535.0 * x) as i32 - 1) / 2
}

impl Accum for Model {
    fn clear(&mut self, g: &mut dyn Gl, v: [f32; 4]) {
        let v = v.map(|c| float_to_short(c.clamp(-1.0, 1.0)));
        self.each(g, |a, _| *a = v);
    }
    fn op(&mut self, g: &mut dyn Gl, op: GLenum, value: f32) {
        match op {
            gl::LOAD | gl::ACCUM => {
                let scale = value * 32767.0;
                self.each(g, |a, c| {
                    for i in 0..4 {
                        let v = (f32::from(c[i]) / 255.0 * scale) as i16 as i32;
                        a[i] = if op == gl::LOAD { v } else { a[i] + v };
                    }
                })
            }
            gl::ADD => {
                let incr = (value * 32767.0) as i16 as i32;
                self.each(g, |a, _| a.iter_mut().for_each(|v| *v += incr))
            }
            gl::MULT => self.each(g, |a, _| a.iter_mut().for_each(|v| *v = (*v as f32 * value) as i32)),
            gl::RETURN => {
                let mask = g.get_boolean_v(gl::COLOR_WRITEMASK);
                let mut frame = ffvk::snapshot(g, W, H).expect("llvmpipe readback");
                let (xs, rows) = Self::region(g);
                let scale = value / 32767.0;
                for row in rows {
                    for x in xs.clone() {
                        let a = self.acc[(row * W + x) as usize];
                        let p = frame.get_pixel_mut(x, row);
                        for i in 0..4 {
                            if mask[i] {
                                p.0[i] = ((a[i] as f32 * scale).clamp(0.0, 1.0) * 255.0).round_ties_even() as u8;
                            }
                        }
                    }
                }
                self.returned = Some(frame);
            }
            _ => panic!("model: op 0x{op:X}"),
        }
    }
}

type Scene = fn(&mut dyn Gl, &mut dyn Accum);

/// Runs `scene` on ffvk and on llvmpipe + [`Model`], compares with the project tolerance,
/// and checks that `control` (the last frame without the accumulation: llvmpipe's frame
/// before GL_RETURN) is not within it. Returns the worst channel difference.
fn judge_accum(name: &str, scene: Scene) -> u8 {
    let tol = Tolerance::DEFAULT;
    let dir = out_dir(name);
    let mut r = ref_gl(W, H);
    let mut model = Model::new();
    scene(&mut r, &mut model);
    assert_eq!(r.get_error(), gl::NO_ERROR, "{name}: llvmpipe error");
    let plain = ffvk::snapshot(&mut r, W, H).expect("llvmpipe readback");
    let theirs = model.returned.take().expect("the scene ends with GL_RETURN");
    let _ = theirs.save(dir.join("llvmpipe-accumulated.png"));
    let _ = plain.save(dir.join("control.png"));
    let (cc, _) = compare(&plain, &theirs, &tol);
    assert!(!within(&cc, &tol), "{name}: the accumulation changes nothing the tolerance sees ({cc:?})");
    let ours = render_ffvk(W, H, &|g| scene(g, &mut Direct));
    let _ = ours.save(dir.join("ffvk.png"));
    let (c, diff) = compare(&ours, &theirs, &tol);
    if !within(&c, &tol) {
        let _ = diff.save(dir.join("diff.png"));
    }
    println!(
        "{name}: max channel diff {}, {:.4}% pixels > {}, mean {:.4}; control {:.2}% off",
        c.max_diff,
        c.bad_fraction * 100.0,
        tol.max_channel,
        c.mean,
        cc.bad_fraction * 100.0
    );
    assert!(
        within(&c, &tol),
        "{name} differs from Mesa's accumulation of llvmpipe's frames: {c:?}; see {}",
        dir.display()
    );
    c.max_diff
}

fn quad(g: &mut dyn Gl, x0: f32, y0: f32, x1: f32, y1: f32, c0: [f32; 4], c1: [f32; 4]) {
    g.begin(gl::QUADS);
    for (x, y, c) in [(x0, y0, c0), (x1, y0, c1), (x1, y1, c1), (x0, y1, c0)] {
        g.color4f(c[0], c[1], c[2], c[3]);
        g.vertex2f(x, y);
    }
    g.end();
}

/// A frame with a gradient background and two coloured quads, shifted by `dx`.
fn frame(g: &mut dyn Gl, dx: f32) {
    ortho_window(g, W, H);
    g.clear_color(0.1, 0.2, 0.3, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    quad(g, 0.0, 0.0, W as f32, 20.0, [0.9, 0.1, 0.4, 0.6], [0.2, 0.8, 1.0, 0.3]);
    quad(g, 10.0 + dx, 25.0, 50.0 + dx, 65.0, [1.0, 0.9, 0.1, 1.0], [1.0, 0.9, 0.1, 1.0]);
    quad(g, 45.0 - dx, 30.0, 85.0 - dx, 60.0, [0.1, 0.5, 1.0, 0.8], [0.9, 0.9, 0.9, 0.8]);
}

/// GL_LOAD with a scale, GL_RETURN with its inverse and over 1 (clamped).
#[test]
fn load_and_return() {
    judge_accum("accum_load_return", |g, a| {
        frame(g, 0.0);
        a.op(g, gl::LOAD, 0.5);
        frame(g, 12.0);
        a.op(g, gl::RETURN, 3.0);
    });
}

/// Two frames weighted by GL_ACCUM onto a cleared buffer, then GL_MULT and GL_ADD.
#[test]
fn accum_mult_add() {
    judge_accum("accum_mult_add", |g, a| {
        frame(g, 0.0);
        a.clear(g, [0.1, 0.2, 0.05, 0.4]);
        a.op(g, gl::ACCUM, 0.25);
        frame(g, 20.0);
        a.op(g, gl::ACCUM, 0.5);
        a.op(g, gl::MULT, 0.8);
        a.op(g, gl::ADD, 0.15);
        g.clear_color(0.0, 0.0, 0.0, 0.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        a.op(g, gl::RETURN, 1.25);
    });
}

/// Signed values: a negative clear and GL_ADD below zero, GL_ACCUM with a negative weight;
/// GL_RETURN clamps the negative results to 0.
#[test]
fn signed_values() {
    judge_accum("accum_signed", |g, a| {
        frame(g, 0.0);
        a.clear(g, [-0.5, 0.75, -1.5, 2.0]);
        a.op(g, gl::ACCUM, 1.0);
        frame(g, 15.0);
        a.op(g, gl::ACCUM, -0.5);
        a.op(g, gl::ADD, -0.125);
        a.op(g, gl::RETURN, 1.0);
    });
}

/// Scissored clear, load and return, and a return under a partial colour mask.
#[test]
fn scissor_and_color_mask() {
    judge_accum("accum_scissor_mask", |g, a| {
        frame(g, 0.0);
        a.clear(g, [0.3, 0.3, 0.3, 0.3]);
        g.enable(gl::SCISSOR_TEST);
        g.scissor(8, 6, 50, 40);
        a.clear(g, [0.9, 0.0, 0.6, 1.0]);
        g.scissor(30, 20, 60, 45);
        a.op(g, gl::LOAD, 1.0);
        g.disable(gl::SCISSOR_TEST);
        frame(g, 25.0);
        g.enable(gl::SCISSOR_TEST);
        g.scissor(4, 2, 80, 60);
        g.color_mask(true, false, true, false);
        a.op(g, gl::RETURN, 1.0);
        g.color_mask(true, true, true, true);
        g.disable(gl::SCISSOR_TEST);
    });
}

/// Full-scene antialiasing by jittered frames (the Red Book's accpersp): eight frames of a
/// depth-tested, lit-free 3D scene, each with a sub-pixel jitter of the projection,
/// accumulated with weight 1/8.
#[test]
fn jittered_antialiasing() {
    judge_accum("accum_jitter_aa", |g, a| {
        const JITTER: [(f32, f32); 8] = [
            (-0.334818, 0.435331),
            (0.286438, -0.393495),
            (0.459462, 0.141540),
            (-0.414498, -0.192829),
            (-0.183790, 0.082102),
            (-0.079263, -0.317383),
            (0.102254, 0.299133),
            (0.164216, -0.054399),
        ];
        g.viewport(0, 0, W as i32, H as i32);
        g.enable(gl::DEPTH_TEST);
        a.clear(g, [0.0; 4]);
        for (jx, jy) in JITTER {
            g.clear_color(0.05, 0.05, 0.1, 1.0);
            g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
            g.matrix_mode(gl::PROJECTION);
            g.load_identity();
            // The jitter in pixels moved into the frustum's window (accFrustum).
            let (l, r, b, t, n) = (-1.0f64, 1.0f64, -0.75f64, 0.75f64, 1.5f64);
            let dx = -(f64::from(jx) * (r - l) / f64::from(W));
            let dy = -(f64::from(jy) * (t - b) / f64::from(H));
            g.frustum(l + dx, r + dx, b + dy, t + dy, n, 10.0);
            g.matrix_mode(gl::MODELVIEW);
            g.load_identity();
            g.translate_f(0.0, 0.0, -4.0);
            g.rotate_f(30.0, 0.3, 1.0, 0.2);
            g.begin(gl::TRIANGLES);
            g.color3f(1.0, 0.3, 0.2);
            for (x, y, z) in [(-1.2, -1.0, 0.3), (1.1, -0.8, -0.4), (0.0, 1.2, 0.0)] {
                g.vertex3f(x, y, z);
            }
            g.color3f(0.2, 0.9, 0.4);
            for (x, y, z) in [(-1.0, 0.9, -0.6), (1.3, 0.7, 0.5), (0.2, -1.1, 0.1)] {
                g.vertex3f(x, y, z);
            }
            g.end();
            a.op(g, gl::ACCUM, 0.125);
        }
        g.disable(gl::DEPTH_TEST);
        a.op(g, gl::RETURN, 1.0);
    });
}

/// Motion blur: each new frame mixed in with GL_MULT and GL_ACCUM (a decaying trail).
#[test]
fn motion_blur() {
    judge_accum("accum_motion_blur", |g, a| {
        frame(g, 0.0);
        a.op(g, gl::LOAD, 1.0);
        for i in 1..6 {
            frame(g, 5.0 * i as f32);
            a.op(g, gl::MULT, 0.7);
            a.op(g, gl::ACCUM, 0.3);
        }
        a.op(g, gl::RETURN, 1.0);
    });
}

/// glClearAccum's clamping and conversions, PushAttrib(ACCUM_BUFFER_BIT), display lists:
/// the same values as llvmpipe (the state is the context's, with or without a buffer).
#[test]
fn state_matches_real_gl() {
    let run = |g: &mut dyn Gl| {
        let mut out = Vec::new();
        let mut snap = |g: &mut dyn Gl, what: &str| {
            out.push(format!(
                "{what}: {:?} {:?} {:?} err {:#x}",
                g.get_float_v(gl::ACCUM_CLEAR_VALUE),
                g.get_integer_v(gl::ACCUM_CLEAR_VALUE),
                g.get_boolean_v(gl::ACCUM_CLEAR_VALUE),
                g.get_error()
            ))
        };
        snap(g, "initial");
        g.clear_accum(0.25, -0.5, 1.5, -3.0);
        snap(g, "clamped");
        g.push_attrib(gl::ACCUM_BUFFER_BIT);
        g.clear_accum(0.75, 0.0, -0.125, 1.0);
        snap(g, "changed");
        g.pop_attrib();
        snap(g, "popped");
        g.push_attrib(gl::COLOR_BUFFER_BIT);
        g.clear_accum(0.5, 0.5, 0.5, 0.5);
        g.pop_attrib();
        snap(g, "other group");
        let l = g.gen_lists(1);
        g.new_list(l, gl::COMPILE);
        g.clear_accum(-0.25, 0.125, 0.0, 1.0);
        g.end_list();
        snap(g, "compiled");
        g.call_list(l);
        snap(g, "called");
        out.join("\n")
    };
    let mut r = ref_gl(W, H);
    let theirs = run(&mut r);
    let (mut ctx, log) = validated_context(W, H);
    let ours = run(&mut ctx);
    teardown(ctx, &log);
    assert_eq!(ours, theirs);
}

/// A framebuffer object bound to colour and depth renderbuffers (no accumulation buffer).
fn bind_fbo(g: &mut dyn Gl) {
    let fb = g.gen_framebuffers(1)[0];
    g.bind_framebuffer(gl::FRAMEBUFFER, fb);
    let rb = g.gen_renderbuffers(2);
    g.bind_renderbuffer(gl::RENDERBUFFER, rb[0]);
    g.renderbuffer_storage(gl::RENDERBUFFER, gl::RGBA8, 16, 16);
    g.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::RENDERBUFFER, rb[0]);
}

/// Errors as Mesa's: INVALID_ENUM for an unknown op (checked first), INVALID_OPERATION
/// without an accumulation buffer (a framebuffer object) and inside glBegin/glEnd;
/// ACCUM_*_BITS are 0 on a framebuffer object. Compared with llvmpipe.
#[test]
fn errors_match_real_gl() {
    let run = |g: &mut dyn Gl| {
        let mut out = Vec::new();
        bind_fbo(g);
        let bits = [gl::ACCUM_RED_BITS, gl::ACCUM_GREEN_BITS, gl::ACCUM_BLUE_BITS, gl::ACCUM_ALPHA_BITS];
        out.push(format!("fbo bits {:?}", bits.map(|b| g.get_integer_v(b))));
        for (op, v) in [
            (gl::ACCUM, 0.5),
            (gl::LOAD, 1.0),
            (gl::RETURN, 1.0),
            (gl::MULT, 0.5),
            (gl::ADD, 0.0),
            (0x105, 1.0),
            (gl::ACCUM_BUFFER_BIT, 1.0),
        ] {
            g.accum(op, v);
            out.push(format!("accum {op:#x} on an FBO: {:#x}", g.get_error()));
        }
        g.clear(gl::ACCUM_BUFFER_BIT);
        out.push(format!("clear accum on an FBO: {:#x}", g.get_error()));
        g.begin(gl::TRIANGLES);
        g.accum(gl::LOAD, 1.0);
        g.end();
        out.push(format!("inside Begin: {:#x}", g.get_error()));
        g.begin(gl::TRIANGLES);
        g.clear_accum(1.0, 1.0, 1.0, 1.0);
        g.end();
        out.push(format!("glClearAccum inside Begin: {:#x} {:?}", g.get_error(), g.get_float_v(gl::ACCUM_CLEAR_VALUE)));
        out.join("\n")
    };
    let mut r = ref_gl(W, H);
    let theirs = run(&mut r);
    let (mut ctx, log) = validated_context(W, H);
    let ours = run(&mut ctx);
    teardown(ctx, &log);
    assert_eq!(ours, theirs);
}

/// On ffvk's default framebuffer (which has the buffer, as Mesa's visuals with one):
/// ACCUM_*_BITS 16, every op accepted, an unknown op INVALID_ENUM, compiled glAccum runs at
/// glCallList; glAccum in a list compiles without checks.
#[test]
fn default_framebuffer_has_an_accumulation_buffer() {
    let (mut g, log) = validated_context(W, H);
    for b in [gl::ACCUM_RED_BITS, gl::ACCUM_GREEN_BITS, gl::ACCUM_BLUE_BITS, gl::ACCUM_ALPHA_BITS] {
        assert_eq!(g.get_integer_v(b), vec![16]);
    }
    for op in [gl::ACCUM, gl::LOAD, gl::RETURN, gl::MULT, gl::ADD] {
        g.accum(op, 0.5);
        assert_eq!(g.get_error(), gl::NO_ERROR, "op {op:#x}");
    }
    g.accum(gl::ACCUM_BUFFER_BIT, 1.0);
    assert_eq!(g.get_error(), gl::INVALID_ENUM);
    // A list: LOAD of a red frame, executed after the colour buffer turned blue.
    let l = g.gen_lists(1);
    g.new_list(l, gl::COMPILE);
    g.accum(0x105, 1.0); // compiled, its error raised when the list runs
    g.accum(gl::RETURN, 1.0);
    g.end_list();
    assert_eq!(g.get_error(), gl::NO_ERROR);
    g.clear_color(1.0, 0.0, 0.0, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.accum(gl::LOAD, 1.0);
    g.clear_color(0.0, 0.0, 1.0, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.call_list(l);
    assert_eq!(g.get_error(), gl::INVALID_ENUM);
    let img = ffvk::snapshot(&mut g, W, H).expect("readback");
    assert_color("GL_RETURN from a list", probe(&img, 10, 10), [255, 0, 0, 255], 0);
    // Without a read buffer GL_LOAD reads nothing and changes nothing (Mesa), no error.
    g.read_buffer(gl::NONE);
    g.accum(gl::LOAD, 0.0);
    assert_eq!(g.get_error(), gl::NO_ERROR);
    g.read_buffer(gl::BACK);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.accum(gl::RETURN, 1.0);
    let img = ffvk::snapshot(&mut g, W, H).expect("readback");
    assert_color("GL_LOAD without a read buffer", probe(&img, 10, 10), [255, 0, 0, 255], 0);
    teardown(g, &log);
}

/// ffvk's cube capture renders into a texture in place of the default framebuffer: there is
/// no accumulation buffer there, so glAccum is INVALID_OPERATION (not silently skipped) and
/// the accumulation buffer outside the capture is untouched.
#[test]
fn no_accumulation_inside_a_cube_capture() {
    let (mut ctx, log) = validated_context(W, H);
    let tex = ffvk_scenes::empty_cube_texture(&mut ctx, 16);
    ctx.clear_accum(0.25, 0.25, 0.25, 1.0);
    ctx.clear(gl::ACCUM_BUFFER_BIT);
    ctx.begin_cube_capture(tex, 0, [0.0; 3], 0.1, 20.0).expect("cube");
    ctx.accum(gl::LOAD, 1.0);
    let inside = ctx.get_error();
    ctx.clear(gl::ACCUM_BUFFER_BIT | gl::COLOR_BUFFER_BIT);
    ctx.end_cube_capture();
    assert_eq!(inside, gl::INVALID_OPERATION);
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    ctx.accum(gl::RETURN, 1.0);
    let img = ffvk::snapshot(&mut ctx, W, H).expect("snapshot");
    let px = img.get_pixel(W / 2, H / 2).0;
    assert!(px[..3].iter().all(|&c| (63..=64).contains(&c)), "the clear value survives the capture: {px:?}");
    teardown(ctx, &log);
}
