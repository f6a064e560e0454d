//! glBlitFramebuffer (GL 3.0 §4.3.3, EXT_framebuffer_blit) and the separate
//! READ_FRAMEBUFFER / DRAW_FRAMEBUFFER bindings it needs (GL 3.0 §4.4.1): colour blits
//! NEAREST and LINEAR, scaled, mirrored, clipped to both framebuffers, scissored; depth and
//! stencil blits; the window as source and destination; reads from the read binding while
//! drawing goes to the draw binding; Mesa's errors. Each sequence runs on ffvk (under
//! validation) and on llvmpipe, and the bytes read back and the errors are compared.

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const W: u32 = 48;
const H: u32 = 40;
/// Side of the source texture.
const S: i32 = 16;
/// Side of the destination texture.
const D: i32 = 32;

const READ_FRAMEBUFFER_BINDING: GLenum = 0x8CAA;
const DEPTH_STENCIL_ATTACHMENT: GLenum = 0x821A;

/// What a sequence observed: each read's bytes (or an error's code) in order, with the
/// largest per-byte difference allowed.
type Trace = Vec<(String, Vec<u8>, u8)>;

/// Runs `seq` on ffvk and on llvmpipe and asserts both traces agree.
fn same_on_both(name: &str, seq: &dyn Fn(&mut dyn Gl, &mut Trace)) {
    let mut theirs = Trace::new();
    {
        let mut r = ref_gl(W, H);
        seq(&mut r, &mut theirs);
        theirs.push(("final error".into(), r.get_error().to_le_bytes().to_vec(), 0));
    }
    let mut ours = Trace::new();
    let (mut ctx, log) = validated_context(W, H);
    seq(&mut ctx, &mut ours);
    ours.push(("final error".into(), ctx.get_error().to_le_bytes().to_vec(), 0));
    if let Some(e) = ctx.last_backend_error() {
        panic!("{name}: ffvk backend error: {e}");
    }
    teardown(ctx, &log);
    assert_eq!(ours.len(), theirs.len(), "{name}: different number of observations");
    let mut bad = Vec::new();
    for ((what, a, tol), (_, b, _)) in ours.iter().zip(&theirs) {
        let b = &b[..a.len().min(b.len())];
        let off = a.iter().zip(b).position(|(x, y)| x.abs_diff(*y) > *tol);
        if a.len() != b.len() || off.is_some() {
            let first = off.unwrap_or(0);
            let px = first / 4;
            bad.push(format!(
                "{what}: first difference at byte {first} (pixel {px}): ffvk {:?} llvmpipe {:?}",
                &a[first.min(a.len())..(first + 8).min(a.len())],
                &b[first.min(b.len())..(first + 8).min(b.len())]
            ));
        }
    }
    assert!(bad.is_empty(), "{name}: {} observation(s) differ from llvmpipe:\n{}", bad.len(), bad.join("\n"));
}

fn error(g: &mut dyn Gl, t: &mut Trace, what: &str) {
    t.push((format!("{what} error"), g.get_error().to_le_bytes().to_vec(), 0));
}

/// Reads `rect` of the read framebuffer as RGBA bytes.
fn read_rgba(g: &mut dyn Gl, t: &mut Trace, what: &str, rect: [i32; 4], tol: u8) {
    let px = g.read_pixels(rect[0], rect[1], rect[2], rect[3], gl::RGBA, gl::UNSIGNED_BYTE);
    error(g, t, what);
    t.push((what.to_string(), px, tol));
}

/// The source pattern: every texel different.
fn pattern(side: i32) -> Vec<u8> {
    let mut v = Vec::new();
    for y in 0..side {
        for x in 0..side {
            v.extend_from_slice(&[(x * 15) as u8, (y * 15) as u8, ((x * 7 + y * 11) % 256) as u8, 255]);
        }
    }
    v
}

/// A framebuffer object with a `side`² RGBA texture as colour (texels `data`, or cleared
/// to dark grey), left bound to both targets.
fn color_fbo(g: &mut dyn Gl, side: i32, data: Option<&[u8]>) -> u32 {
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, side, side, 0, gl::RGBA, gl::UNSIGNED_BYTE, data);
    let fb = g.gen_framebuffers(1)[0];
    g.bind_framebuffer(gl::FRAMEBUFFER, fb);
    g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, t, 0);
    if data.is_none() {
        g.clear_color(0.25, 0.25, 0.25, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
    }
    fb
}

/// Source (pattern) and destination (grey) framebuffers; READ = source, DRAW = destination.
fn src_dst(g: &mut dyn Gl) -> (u32, u32) {
    let src = color_fbo(g, S, Some(&pattern(S)));
    let dst = color_fbo(g, D, None);
    g.bind_framebuffer(gl::READ_FRAMEBUFFER, src);
    g.bind_framebuffer(gl::DRAW_FRAMEBUFFER, dst);
    (src, dst)
}

/// Reads the whole destination back through FRAMEBUFFER.
fn read_dst(g: &mut dyn Gl, t: &mut Trace, dst: u32, what: &str, tol: u8) {
    g.bind_framebuffer(gl::FRAMEBUFFER, dst);
    read_rgba(g, t, what, [0, 0, D, D], tol);
}

#[test]
fn color_blits_nearest_scaled_mirrored_and_clipped_match_llvmpipe() {
    // Source extents that are odd (or scale by powers of two) keep every destination
    // pixel centre off a texel edge: where it falls exactly on one, GL leaves the choice to
    // the implementation (llvmpipe's float interpolation picks either side).
    let blits: [(&str, [i32; 4], [i32; 4]); 6] = [
        ("1:1 offset", [0, 0, 16, 16], [5, 3, 21, 19]),
        ("scaled 2x", [0, 0, 16, 16], [0, 0, 32, 32]),
        ("scaled up and down", [2, 1, 15, 16], [1, 2, 19, 12]),
        ("mirrored x and y", [0, 0, 15, 15], [28, 30, 4, 2]),
        ("source reversed", [16, 0, 0, 16], [0, 0, 16, 32]),
        ("clipped to both framebuffers", [-4, 8, 20, 24], [20, -6, 44, 26]),
    ];
    for (name, s, d) in blits {
        same_on_both(name, &|g, t| {
            let (_, dst) = src_dst(g);
            g.blit_framebuffer(s, d, gl::COLOR_BUFFER_BIT, gl::NEAREST);
            error(g, t, "blit");
            read_dst(g, t, dst, name, 0);
        });
    }
}

#[test]
fn color_blits_linear_match_llvmpipe() {
    for (name, s, d) in [
        ("linear magnified", [0, 0, 16, 16], [0, 0, 32, 32]),
        ("linear odd scale", [1, 2, 15, 13], [3, 1, 30, 29]),
        ("linear minified", [0, 0, 16, 16], [2, 2, 9, 11]),
    ] {
        same_on_both(name, &|g, t| {
            let (_, dst) = src_dst(g);
            g.blit_framebuffer(s, d, gl::COLOR_BUFFER_BIT, gl::LINEAR);
            error(g, t, "blit");
            read_dst(g, t, dst, name, 2);
        });
    }
}

#[test]
fn the_scissor_test_limits_the_destination_and_masks_do_not() {
    same_on_both("scissor", &|g, t| {
        let (_, dst) = src_dst(g);
        g.enable(gl::SCISSOR_TEST);
        g.scissor(6, 4, 13, 17);
        // Neither the colour mask nor blending affects a blit.
        g.color_mask(true, false, true, false);
        g.enable(gl::BLEND);
        g.blend_func(gl::ONE, gl::ONE);
        g.blit_framebuffer([0, 0, 16, 16], [0, 0, 32, 32], gl::COLOR_BUFFER_BIT, gl::NEAREST);
        error(g, t, "blit");
        g.disable(gl::SCISSOR_TEST);
        g.color_mask(true, true, true, true);
        read_dst(g, t, dst, "scissored", 0);
    });
}

#[test]
fn the_window_is_a_source_and_a_destination() {
    same_on_both("window", &|g, t| {
        // The window: a pattern drawn with glDrawPixels.
        g.bind_framebuffer(gl::FRAMEBUFFER, 0);
        g.clear_color(0.0, 0.0, 0.5, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        g.window_pos2i(4, 6);
        g.draw_pixels(S, S, gl::RGBA, gl::UNSIGNED_BYTE, &pattern(S));
        let dst = color_fbo(g, D, None);
        g.bind_framebuffer(gl::READ_FRAMEBUFFER, 0);
        g.blit_framebuffer([4, 6, 20, 22], [0, 0, 32, 32], gl::COLOR_BUFFER_BIT, gl::NEAREST);
        error(g, t, "window to fbo");
        read_dst(g, t, dst, "fbo from the window", 0);
        // And back, mirrored, into another part of the window.
        g.bind_framebuffer(gl::READ_FRAMEBUFFER, dst);
        g.bind_framebuffer(gl::DRAW_FRAMEBUFFER, 0);
        g.blit_framebuffer([0, 0, 31, 31], [47, 39, 23, 15], gl::COLOR_BUFFER_BIT, gl::NEAREST);
        error(g, t, "fbo to window");
        g.bind_framebuffer(gl::FRAMEBUFFER, 0);
        read_rgba(g, t, "window", [0, 0, W as i32, H as i32], 0);
    });
}

/// A framebuffer with an RGBA renderbuffer and a depth-stencil renderbuffer of `depth`
/// format, `side`², cleared: depth 0.25 and stencil 3 left, 0.75 and 200 right of x = 5.
fn depth_fbo(g: &mut dyn Gl, side: i32, depth: GLenum) -> u32 {
    let fb = g.gen_framebuffers(1)[0];
    g.bind_framebuffer(gl::FRAMEBUFFER, fb);
    let rb = g.gen_renderbuffers(2);
    g.bind_renderbuffer(gl::RENDERBUFFER, rb[0]);
    g.renderbuffer_storage(gl::RENDERBUFFER, gl::RGBA8, side, side);
    g.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::RENDERBUFFER, rb[0]);
    g.bind_renderbuffer(gl::RENDERBUFFER, rb[1]);
    g.renderbuffer_storage(gl::RENDERBUFFER, depth, side, side);
    let at = if depth == gl::DEPTH24_STENCIL8 { DEPTH_STENCIL_ATTACHMENT } else { gl::DEPTH_ATTACHMENT };
    g.framebuffer_renderbuffer(gl::FRAMEBUFFER, at, gl::RENDERBUFFER, rb[1]);
    g.enable(gl::SCISSOR_TEST);
    for (x, w, z, s) in [(0, 5, 0.25, 3), (5, side - 5, 0.75, 200)] {
        g.scissor(x, 0, w, side);
        g.clear_depth(z);
        g.clear_stencil(s);
        g.clear(gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
    }
    g.disable(gl::SCISSOR_TEST);
    fb
}

#[test]
fn depth_and_stencil_blits_match_llvmpipe() {
    same_on_both("depth and stencil", &|g, t| {
        let src = depth_fbo(g, S, gl::DEPTH24_STENCIL8);
        let dst = depth_fbo(g, D, gl::DEPTH24_STENCIL8);
        // Only depth, mirrored and scaled; then only stencil, offset.
        g.bind_framebuffer(gl::READ_FRAMEBUFFER, src);
        g.bind_framebuffer(gl::DRAW_FRAMEBUFFER, dst);
        g.blit_framebuffer([0, 0, 16, 16], [32, 0, 0, 16], gl::DEPTH_BUFFER_BIT, gl::NEAREST);
        error(g, t, "depth blit");
        g.blit_framebuffer([0, 0, 16, 16], [3, 16, 19, 32], gl::STENCIL_BUFFER_BIT, gl::NEAREST);
        error(g, t, "stencil blit");
        g.bind_framebuffer(gl::FRAMEBUFFER, dst);
        let z = g.read_pixels(0, 0, D, D, gl::DEPTH_COMPONENT, gl::UNSIGNED_SHORT);
        error(g, t, "read depth");
        t.push(("depth".into(), z, 1));
        let s = g.read_pixels(0, 0, D, D, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE);
        error(g, t, "read stencil");
        t.push(("stencil".into(), s, 0));
    });
}

#[test]
fn reads_use_the_read_binding_and_draws_the_draw_binding() {
    same_on_both("bindings", &|g, t| {
        let (src, dst) = src_dst(g);
        // Names differ (the reference's window is a framebuffer object): compare which.
        let draw = g.get_integer_v(gl::FRAMEBUFFER_BINDING)[0] as u32;
        let read = g.get_integer_v(READ_FRAMEBUFFER_BINDING)[0] as u32;
        t.push(("bindings".into(), vec![u8::from(draw == dst), u8::from(read == src)], 0));
        // glReadPixels reads the read framebuffer; glClear clears the draw framebuffer.
        read_rgba(g, t, "read binding", [0, 0, S, S], 0);
        g.clear_color(1.0, 0.0, 0.0, 1.0);
        g.enable(gl::SCISSOR_TEST);
        g.scissor(0, 0, 8, 8);
        g.clear(gl::COLOR_BUFFER_BIT);
        g.disable(gl::SCISSOR_TEST);
        read_rgba(g, t, "source after a clear of the draw framebuffer", [0, 0, S, S], 0);
        // glCopyTexSubImage2D reads the read framebuffer into the bound texture.
        let tex = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, tex);
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 8, 8, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
        g.copy_tex_sub_image_2d(gl::TEXTURE_2D, 0, 0, 0, 4, 4, 8, 8);
        error(g, t, "copy");
        // glCopyPixels reads the read framebuffer and draws into the draw framebuffer.
        g.window_pos2i(20, 20);
        g.copy_pixels(2, 2, 8, 8, gl::COLOR);
        error(g, t, "copy pixels");
        // Status per target: an incomplete read framebuffer, the draw one complete.
        let empty = g.gen_framebuffers(1)[0];
        g.bind_framebuffer(gl::READ_FRAMEBUFFER, empty);
        let st = [gl::READ_FRAMEBUFFER, gl::DRAW_FRAMEBUFFER, gl::FRAMEBUFFER].map(|tg| g.check_framebuffer_status(tg));
        t.push(("status".into(), st.iter().flat_map(|s| s.to_le_bytes()).collect(), 0));
        g.read_pixels(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE);
        error(g, t, "read from an incomplete read framebuffer");
        g.blit_framebuffer([0, 0, 1, 1], [0, 0, 1, 1], gl::COLOR_BUFFER_BIT, gl::NEAREST);
        error(g, t, "blit from an incomplete read framebuffer");
        g.clear(gl::COLOR_BUFFER_BIT);
        error(g, t, "clear of the complete draw framebuffer");
        // The copy landed in the texture: draw it into the destination and read it.
        g.bind_framebuffer(gl::READ_FRAMEBUFFER, src);
        let fb = color_fbo(g, 8, None);
        g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, tex, 0);
        read_rgba(g, t, "copied texture", [0, 0, 8, 8], 0);
        let _ = fb;
        read_dst(g, t, dst, "destination", 0);
        // Deleting the read framebuffer reverts only the read binding.
        g.bind_framebuffer(gl::READ_FRAMEBUFFER, src);
        g.bind_framebuffer(gl::DRAW_FRAMEBUFFER, dst);
        g.delete_framebuffers(&[src]);
        let after = g.get_integer_v(gl::FRAMEBUFFER_BINDING)[0] as u32;
        t.push(("draw binding after deleting the read framebuffer".into(), vec![u8::from(after == dst)], 0));
    });
}

#[test]
fn blit_errors_match_llvmpipe() {
    same_on_both("errors", &|g, t| {
        src_dst(g);
        let cases: [(&str, u32, GLenum); 5] = [
            ("a mask bit that is no buffer", gl::COLOR_BUFFER_BIT | 0x1, gl::NEAREST),
            ("depth with LINEAR", gl::DEPTH_BUFFER_BIT, gl::LINEAR),
            ("stencil with LINEAR", gl::STENCIL_BUFFER_BIT, gl::LINEAR),
            ("a filter that is not one", gl::COLOR_BUFFER_BIT, gl::NEAREST_MIPMAP_NEAREST),
            ("no mask", 0, gl::NEAREST),
        ];
        for (what, mask, filter) in cases {
            g.blit_framebuffer([0, 0, 4, 4], [0, 0, 4, 4], mask, filter);
            error(g, t, what);
        }
        // Depth formats differ: 16 against 24 bits.
        let a = depth_fbo(g, 8, gl::DEPTH_COMPONENT16);
        let b = depth_fbo(g, 8, gl::DEPTH24_STENCIL8);
        g.bind_framebuffer(gl::READ_FRAMEBUFFER, a);
        g.bind_framebuffer(gl::DRAW_FRAMEBUFFER, b);
        g.blit_framebuffer([0, 0, 4, 4], [0, 0, 4, 4], gl::DEPTH_BUFFER_BIT, gl::NEAREST);
        error(g, t, "mismatched depth formats");
        // Inside glBegin/glEnd.
        g.begin(gl::POINTS);
        g.blit_framebuffer([0, 0, 4, 4], [0, 0, 4, 4], gl::COLOR_BUFFER_BIT, gl::NEAREST);
        g.end();
        error(g, t, "between glBegin and glEnd");
    });
}

#[test]
fn blits_compile_into_display_lists() {
    same_on_both("display list", &|g, t| {
        let (_, dst) = src_dst(g);
        g.new_list(5, gl::COMPILE);
        g.blit_framebuffer([0, 0, 16, 16], [8, 8, 24, 24], gl::COLOR_BUFFER_BIT, gl::NEAREST);
        g.end_list();
        error(g, t, "compile");
        read_dst(g, t, dst, "after compiling", 0);
        g.bind_framebuffer(gl::DRAW_FRAMEBUFFER, dst);
        g.call_list(5);
        error(g, t, "call");
        read_dst(g, t, dst, "after calling", 0);
    });
}

/// GL_DRAW_BUFFER and GL_READ_BUFFER now.
fn look(g: &mut dyn Gl, t: &mut Trace, what: &str) {
    let v = [gl::DRAW_BUFFER, gl::READ_BUFFER].map(|p| g.get_integer_v(p)[0] as u32);
    error(g, t, what);
    t.push((what.into(), v.iter().flat_map(|v| v.to_le_bytes()).collect(), 0));
}

#[test]
fn draw_and_read_buffers_belong_to_each_framebuffer() {
    same_on_both("per-framebuffer buffers", &|g, t| {
        let (src, dst) = src_dst(g);
        // READ = src, DRAW = dst: glDrawBuffer names dst's buffer, glReadBuffer src's.
        g.draw_buffer(gl::NONE);
        g.read_buffer(gl::NONE);
        look(g, t, "both NONE");
        g.bind_framebuffer(gl::FRAMEBUFFER, src);
        look(g, t, "src: read NONE, draw its own");
        g.bind_framebuffer(gl::FRAMEBUFFER, dst);
        look(g, t, "dst: draw NONE, read its own");
        // A blit into a framebuffer drawing to NONE writes no colour and is no error.
        g.bind_framebuffer(gl::READ_FRAMEBUFFER, src);
        g.read_buffer(gl::COLOR_ATTACHMENT0);
        g.blit_framebuffer([0, 0, 16, 16], [0, 0, 16, 16], gl::COLOR_BUFFER_BIT, gl::NEAREST);
        error(g, t, "blit to NONE");
        g.draw_buffer(gl::COLOR_ATTACHMENT0);
        read_dst(g, t, dst, "destination untouched", 0);
        // glPopAttrib restores the draw buffer of the framebuffer bound then.
        g.push_attrib(gl::COLOR_BUFFER_BIT);
        g.draw_buffer(gl::NONE);
        g.pop_attrib();
        look(g, t, "after glPopAttrib");
    });
}
