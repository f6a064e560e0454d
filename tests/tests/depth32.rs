//! 32-bit depth against real GL (llvmpipe): DEPTH_COMPONENT32 and DEPTH_COMPONENT32F
//! textures and renderbuffers are kept in 32 bits (D32_SFLOAT; llvmpipe: Z32_UNORM and
//! Z32_FLOAT), report DEPTH_SIZE / DEPTH_BITS 32, read back through glGetTexImage at
//! float precision, take depth copied from the window's 24-bit buffer, render as FBO depth
//! buffers and are sampled with and without ARB_shadow's comparison as llvmpipe samples
//! them.
//!
//! The tolerance of the reads: DEPTH_COMPONENT32F holds the same floats as llvmpipe (FLOAT
//! data reads back bit for bit). DEPTH_COMPONENT32 is 32-bit unorm on llvmpipe and float
//! here: a value v agrees within one unit of f32 at v (2^-24 v, at most 256 of the 32-bit
//! unorm's units near 1, 2^-32 near 0) — the precision llvmpipe itself computes rendered
//! depth at (its rasterizer interpolates z in f32), and 256 times finer than 24 bits near 0.

use ffvk::{gl, Gl};
use ffvk_gl::shadow::{COMPARE_R_TO_TEXTURE, DEPTH_TEXTURE_MODE, TEXTURE_COMPARE_FUNC, TEXTURE_COMPARE_MODE};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const DEPTH24: GLenum = 0x81A6;
const DEPTH32: GLenum = 0x81A7;
const DEPTH32F: GLenum = 0x8CAC;
const STENCIL_INDEX8: GLenum = 0x8D48;
const TEXTURE_DEPTH_SIZE: GLenum = 0x884A;
const S: u32 = 32;

/// DEPTH_SIZE of 32-bit depth textures, DEPTH_BITS of framebuffers whose depth buffer is a
/// 32-bit renderbuffer or texture, and the status of one with a separate stencil
/// renderbuffer (FRAMEBUFFER_UNSUPPORTED on llvmpipe, as GL allows), with the errors.
fn sizes(g: &mut dyn Gl) -> Vec<i32> {
    let mut out = Vec::new();
    let t = g.gen_textures(2);
    for (&tex, f) in t.iter().zip([DEPTH32, DEPTH32F]) {
        g.bind_texture(gl::TEXTURE_2D, tex);
        g.tex_image_2d(gl::TEXTURE_2D, 0, f as i32, 8, 8, 0, gl::DEPTH_COMPONENT, gl::UNSIGNED_INT, None);
        out.push(g.get_tex_level_parameter_i(gl::TEXTURE_2D, 0, TEXTURE_DEPTH_SIZE));
    }
    out.push(g.get_error() as i32);
    let fb = g.gen_framebuffers(1)[0];
    g.bind_framebuffer(gl::FRAMEBUFFER, fb);
    g.draw_buffer(gl::NONE);
    g.read_buffer(gl::NONE);
    out.extend(g.get_integer_v(gl::DEPTH_BITS));
    let rbs = g.gen_renderbuffers(2);
    for f in [DEPTH32, DEPTH32F, DEPTH24] {
        g.bind_renderbuffer(gl::RENDERBUFFER, rbs[0]);
        g.renderbuffer_storage(gl::RENDERBUFFER, f, 8, 8);
        g.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::RENDERBUFFER, rbs[0]);
        out.push(g.check_framebuffer_status(gl::FRAMEBUFFER) as i32);
        out.extend(g.get_integer_v(gl::DEPTH_BITS));
        out.push(g.get_error() as i32);
    }
    for &tex in &t {
        g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::TEXTURE_2D, tex, 0);
        out.push(g.check_framebuffer_status(gl::FRAMEBUFFER) as i32);
        out.extend(g.get_integer_v(gl::DEPTH_BITS));
    }
    g.bind_renderbuffer(gl::RENDERBUFFER, rbs[1]);
    g.renderbuffer_storage(gl::RENDERBUFFER, STENCIL_INDEX8, 8, 8);
    g.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::STENCIL_ATTACHMENT, gl::RENDERBUFFER, rbs[1]);
    out.push(g.check_framebuffer_status(gl::FRAMEBUFFER) as i32);
    out.push(g.get_error() as i32);
    g.bind_framebuffer(gl::FRAMEBUFFER, 0);
    out
}

#[test]
fn thirty_two_bit_depth_sizes_are_llvmpipes() {
    let (mut ctx, log) = validated_context(16, 16);
    let ours = sizes(&mut ctx);
    teardown(ctx, &log);
    let theirs = sizes(&mut ref_gl(16, 16));
    assert_eq!(ours, theirs, "sizes, statuses and errors (ffvk vs llvmpipe)");
    assert_eq!(ours[..2], [32, 32], "DEPTH_SIZE of DEPTH_COMPONENT32 and 32F");
}

/// Unorm 32-bit words spread over the range (with values near 0 and near 1).
fn words() -> Vec<u32> {
    (0..64u32).map(|i| i.wrapping_mul(67_108_864).wrapping_add(i * i * 977 + 5)).chain([1, 200, u32::MAX - 3]).collect()
}

/// Floats in [0, 1], some below 2^-24.
fn floats() -> Vec<f32> {
    (0..67u32).map(|i| if i % 3 == 0 { i as f32 * 1.0e-9 } else { (i as f32 / 66.0).powi(3) }).collect()
}

/// Both 32-bit formats, each uploaded from UNSIGNED_INT and from FLOAT data (67×1), read
/// back as UNSIGNED_INT and FLOAT.
fn uploads(g: &mut dyn Gl) -> Vec<Vec<u8>> {
    let w: Vec<u8> = words().iter().flat_map(|v| v.to_ne_bytes()).collect();
    let f: Vec<u8> = floats().iter().flat_map(|v| v.to_ne_bytes()).collect();
    let mut out = Vec::new();
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    g.pixel_store_i(gl::PACK_ALIGNMENT, 1);
    g.pixel_store_i(gl::UNPACK_ALIGNMENT, 1);
    for internal in [DEPTH32, DEPTH32F] {
        for (ty, data) in [(gl::UNSIGNED_INT, &w), (gl::FLOAT, &f)] {
            g.tex_image_2d(gl::TEXTURE_2D, 0, internal as i32, 67, 1, 0, gl::DEPTH_COMPONENT, ty, Some(data));
            for read in [gl::UNSIGNED_INT, gl::FLOAT] {
                let mut v = g.get_tex_image(gl::TEXTURE_2D, 0, gl::DEPTH_COMPONENT, read, 0);
                v.truncate(67 * 4);
                out.push(v);
            }
        }
    }
    out.push(vec![g.get_error() as u8]);
    out
}

/// Whether two depth values (as fractions of [0, 1]) agree within one unit of f32 at
/// their size, or 2^-32.
fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= (b.abs() * f64::from(f32::EPSILON) / 2.0).max(1.0 / 4_294_967_295.0) * 1.01
}

fn as_fractions(bytes: &[u8], ty: GLenum) -> Vec<f64> {
    bytes
        .chunks_exact(4)
        .map(|c| {
            let b = [c[0], c[1], c[2], c[3]];
            if ty == gl::FLOAT {
                f64::from(f32::from_ne_bytes(b))
            } else {
                f64::from(u32::from_ne_bytes(b)) / 4_294_967_295.0
            }
        })
        .collect()
}

#[test]
fn thirty_two_bit_depth_reads_back_at_float_precision() {
    let (mut ctx, log) = validated_context(16, 16);
    let ours = uploads(&mut ctx);
    teardown(ctx, &log);
    let theirs = uploads(&mut ref_gl(16, 16));
    assert_eq!(ours.last(), theirs.last(), "errors");
    let names = ["32 uint→uint", "32 uint→float", "32 float→uint", "32 float→float"];
    for (k, (o, t)) in ours[..8].iter().zip(&theirs[..8]).enumerate() {
        let what = format!("{}{}", if k >= 4 { "F" } else { "" }, names[k % 4]);
        assert_eq!(o.len(), t.len(), "{what}: size");
        let ty = if k % 2 == 0 { gl::UNSIGNED_INT } else { gl::FLOAT };
        if k == 7 {
            // DEPTH_COMPONENT32F from FLOAT data to FLOAT: llvmpipe's own floats.
            assert_eq!(o, t, "{what}: bit for bit");
        }
        let (a, b) = (as_fractions(o, ty), as_fractions(t, ty));
        for (i, (x, y)) in a.iter().zip(&b).enumerate() {
            assert!(close(*x, *y), "{what}: texel {i}: ffvk {x:e}, llvmpipe {y:e}");
        }
    }
    // Near 0 the 32-bit formats keep what 24 bits cannot: 1e-9 reads back as itself.
    let small = as_fractions(&ours[3], gl::FLOAT)[3];
    assert!((small - 3.0e-9).abs() < 1.0e-15, "DEPTH_COMPONENT32 keeps 3e-9: {small:e}");
}

/// Renders depth into level 0 of texture `t` through a framebuffer object: scissored
/// strip clears near 0 (where 24 bits band) and a triangle across the depth range.
fn render_into(g: &mut dyn Gl, t: u32) {
    let fb = g.gen_framebuffers(1)[0];
    g.bind_framebuffer(gl::FRAMEBUFFER, fb);
    g.draw_buffer(gl::NONE);
    g.read_buffer(gl::NONE);
    g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::TEXTURE_2D, t, 0);
    g.viewport(0, 0, S as i32, S as i32);
    g.clear_depth(1.0);
    g.clear(gl::DEPTH_BUFFER_BIT);
    g.enable(gl::SCISSOR_TEST);
    for x in 0..S as i32 / 2 {
        g.scissor(x, 0, 1, S as i32);
        g.clear_depth(f64::from(x) * 3.0e-9);
        g.clear(gl::DEPTH_BUFFER_BIT);
    }
    g.disable(gl::SCISSOR_TEST);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.enable(gl::DEPTH_TEST);
    g.depth_func(gl::LESS);
    g.begin(gl::TRIANGLES);
    g.vertex3f(0.0, -1.0, -0.8);
    g.vertex3f(1.0, -1.0, 0.6);
    g.vertex3f(1.0, 1.0, 0.1);
    g.end();
    g.disable(gl::DEPTH_TEST);
    g.bind_framebuffer(gl::FRAMEBUFFER, 0);
    g.delete_framebuffers(&[fb]);
}

/// The window's depth (a drawn slope) copied into a texture of `internal`.
fn copy_window_depth(g: &mut dyn Gl, internal: GLenum) -> u32 {
    g.viewport(0, 0, S as i32, S as i32);
    g.clear_depth(0.25);
    g.clear(gl::DEPTH_BUFFER_BIT | gl::COLOR_BUFFER_BIT);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.enable(gl::DEPTH_TEST);
    g.depth_func(gl::ALWAYS);
    g.begin(gl::QUADS);
    g.vertex3f(-1.0, -1.0, -0.9);
    g.vertex3f(1.0, -1.0, 0.3);
    g.vertex3f(1.0, 0.5, 0.9);
    g.vertex3f(-1.0, 0.5, 0.0);
    g.end();
    g.depth_func(gl::LESS);
    g.disable(gl::DEPTH_TEST);
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    g.copy_tex_image_2d(gl::TEXTURE_2D, 0, internal, 0, 0, S as i32, S as i32, 0);
    t
}

/// A DEPTH_COMPONENT32(F) texture allocated without data and rendered into.
fn rendered(g: &mut dyn Gl, internal: GLenum) -> u32 {
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    g.tex_image_2d(gl::TEXTURE_2D, 0, internal as i32, S as i32, S as i32, 0, gl::DEPTH_COMPONENT, gl::FLOAT, None);
    render_into(g, t);
    t
}

/// What a copy and a rendering left in 32-bit textures (glGetTexImage FLOAT), the
/// rendered texture's depth read with glReadPixels (FLOAT, UNSIGNED_INT) while attached,
/// and copied back out of its framebuffer into a 24-bit texture.
fn copies(g: &mut dyn Gl) -> Vec<Vec<u8>> {
    let mut out = Vec::new();
    let read = |g: &mut dyn Gl, t: u32| {
        g.bind_texture(gl::TEXTURE_2D, t);
        let mut v = g.get_tex_image(gl::TEXTURE_2D, 0, gl::DEPTH_COMPONENT, gl::FLOAT, 0);
        v.truncate((S * S * 4) as usize);
        v
    };
    for internal in [DEPTH32, DEPTH32F] {
        let c = copy_window_depth(g, internal);
        out.push(read(g, c));
        let r = rendered(g, internal);
        out.push(read(g, r));
        // Back: the 32-bit texture as the read framebuffer's depth, copied into 24 bits.
        let fb = g.gen_framebuffers(1)[0];
        g.bind_framebuffer(gl::FRAMEBUFFER, fb);
        g.draw_buffer(gl::NONE);
        g.read_buffer(gl::NONE);
        g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::TEXTURE_2D, r, 0);
        for ty in [gl::FLOAT, gl::UNSIGNED_INT] {
            let mut v = g.read_pixels(0, 0, S as i32, S as i32, gl::DEPTH_COMPONENT, ty);
            v.truncate((S * S * 4) as usize);
            out.push(v);
        }
        let back = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, back);
        g.copy_tex_image_2d(gl::TEXTURE_2D, 0, DEPTH24, 0, 0, S as i32, S as i32, 0);
        g.bind_framebuffer(gl::FRAMEBUFFER, 0);
        g.delete_framebuffers(&[fb]);
        out.push(read(g, back));
    }
    out.push(vec![g.get_error() as u8]);
    out
}

#[test]
fn thirty_two_bit_depth_takes_copies_and_renderings_as_llvmpipe() {
    let (mut ctx, log) = validated_context(S, S);
    let ours = copies(&mut ctx);
    teardown(ctx, &log);
    let theirs = copies(&mut ref_gl(S, S));
    assert_eq!(ours.last(), theirs.last(), "errors");
    let names = ["window → 32", "rendered", "read FLOAT", "read UNSIGNED_INT", "→ 24"];
    for (k, (o, t)) in ours[..10].iter().zip(&theirs[..10]).enumerate() {
        let what = format!("{} {}", if k < 5 { "32" } else { "32F" }, names[k % 5]);
        assert_eq!(o.len(), t.len(), "{what}: size");
        let ty = if k % 5 == 3 { gl::UNSIGNED_INT } else { gl::FLOAT };
        let (a, b) = (as_fractions(o, ty), as_fractions(t, ty));
        // Copies from and into 24 bits: within two 24-bit units (lavapipe and llvmpipe
        // round the conversions differently); renderings at float precision but for
        // llvmpipe's and lavapipe's interpolation, within 2^-22 of each other.
        let rendered = matches!(k % 5, 1..=3);
        let tol = if rendered { 1.0 / 4_194_304.0 } else { 2.0 / 16_777_215.0 };
        let worst = a.iter().zip(&b).map(|(x, y)| (x - y).abs()).fold(0.0f64, f64::max);
        assert!(worst <= tol, "{what}: depth differs by {worst:e}");
        if rendered && ty == gl::FLOAT {
            // The strip clears near 0 kept their 32-bit values.
            for (x, &v) in a.iter().enumerate().take(S as usize / 2).skip(1) {
                let want = x as f64 * 3.0e-9;
                assert!((v - want).abs() <= want * 1.0e-6, "{what}: strip {x}: {v:e}, cleared {want:e}");
            }
        }
    }
}

const W: u32 = S * 4;
const H: u32 = S * 3;

/// Rows: LUMINANCE, the comparison `func` in INTENSITY against r = 0.5 and against r
/// rising across the quad; columns: rendered DEPTH_COMPONENT32, 32F, the window copied
/// into 32, and rendered 24. (Below 2^-24 llvmpipe samples neither like GL's arithmetic:
/// its Z32_UNORM fetch keeps the top 24 bits and its comparisons there differ from
/// lavapipe's by single units; the read-back tests above judge those values.)
fn scene(func: GLenum) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        let textures =
            [rendered(g, DEPTH32), rendered(g, DEPTH32F), copy_window_depth(g, DEPTH32), rendered(g, DEPTH24)];
        g.viewport(0, 0, W as i32, H as i32);
        ortho_window(g, W, H);
        g.clear_color(0.2, 0.6, 0.9, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        g.enable(gl::TEXTURE_2D);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        for (row, (mode, r)) in
            [(gl::LUMINANCE, None), (gl::INTENSITY, Some(0.5)), (gl::INTENSITY, Some(-1.0))].into_iter().enumerate()
        {
            for (col, &tex) in textures.iter().enumerate() {
                g.bind_texture(gl::TEXTURE_2D, tex);
                g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
                g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
                g.tex_parameter_i(gl::TEXTURE_2D, DEPTH_TEXTURE_MODE, mode as i32);
                let cmp = if r.is_some() { COMPARE_R_TO_TEXTURE } else { gl::NONE };
                g.tex_parameter_i(gl::TEXTURE_2D, TEXTURE_COMPARE_MODE, cmp as i32);
                g.tex_parameter_i(gl::TEXTURE_2D, TEXTURE_COMPARE_FUNC, func as i32);
                let (x0, y0) = ((col as u32 * S) as f32, (row as u32 * S) as f32);
                g.begin(gl::QUADS);
                for (u, v) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
                    // r < 0 asks for r rising with u (0.1 … 0.9).
                    let r = r.map_or(0.0, |r| if r < 0.0 { 0.1 + 0.8 * u } else { r });
                    g.tex_coord3f(u, v, r);
                    g.vertex2f(x0 + u * S as f32, y0 + v * S as f32);
                }
                g.end();
            }
        }
    }
}

#[test]
fn thirty_two_bit_depth_is_sampled_as_llvmpipe() {
    judge("depth32_sampled", W, H, Tolerance::DEFAULT, &scene(gl::LEQUAL), &scene(gl::GREATER));
}

/// glBlitFramebuffer of depth from a rendered DEPTH_COMPONENT32F texture into another (1:1,
/// then scaled 2× and mirrored in x), each destination read back as FLOAT, after the
/// source itself.
fn blits(g: &mut dyn Gl) -> Vec<Vec<u8>> {
    let mut out = Vec::new();
    let read = |g: &mut dyn Gl, t: u32| {
        g.bind_texture(gl::TEXTURE_2D, t);
        let mut v = g.get_tex_image(gl::TEXTURE_2D, 0, gl::DEPTH_COMPONENT, gl::FLOAT, 0);
        v.truncate((S * S * 4) as usize);
        v
    };
    let src = rendered(g, DEPTH32F);
    out.push(read(g, src));
    let fbs = g.gen_framebuffers(2);
    for (k, (s, d)) in [([0, 0, S, S], [0, 0, S, S]), ([0, 0, S / 2, S], [S, 0, 0, S])].into_iter().enumerate() {
        let dst = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, dst);
        let n = S as i32;
        g.tex_image_2d(gl::TEXTURE_2D, 0, DEPTH32F as i32, n, n, 0, gl::DEPTH_COMPONENT, gl::FLOAT, None);
        for (fb, target, t) in [(fbs[0], gl::READ_FRAMEBUFFER, src), (fbs[1], gl::DRAW_FRAMEBUFFER, dst)] {
            g.bind_framebuffer(target, fb);
            g.draw_buffer(gl::NONE);
            g.read_buffer(gl::NONE);
            g.framebuffer_texture_2d(target, gl::DEPTH_ATTACHMENT, gl::TEXTURE_2D, t, 0);
        }
        g.clear_depth(1.0);
        g.clear(gl::DEPTH_BUFFER_BIT);
        let [s, d] = [s, d].map(|r| r.map(|v| v as i32));
        g.blit_framebuffer(s, d, gl::DEPTH_BUFFER_BIT, gl::NEAREST);
        g.bind_framebuffer(gl::FRAMEBUFFER, 0);
        out.push(read(g, dst));
        out.push(vec![k as u8, g.get_error() as u8]);
    }
    g.delete_framebuffers(&fbs);
    out
}

#[test]
fn thirty_two_bit_depth_blits_at_float_precision() {
    let (mut ctx, log) = validated_context(S, S);
    let ours = blits(&mut ctx);
    teardown(ctx, &log);
    let theirs = blits(&mut ref_gl(S, S));
    assert_eq!([&ours[2], &ours[4]], [&theirs[2], &theirs[4]], "errors");
    // 1:1, the source's own floats bit for bit (the strip clears near 0 included).
    let src = as_fractions(&ours[0], gl::FLOAT);
    let one = as_fractions(&ours[1], gl::FLOAT);
    if let Some(i) = src.iter().zip(&one).position(|(a, b)| a.to_bits() != b.to_bits()) {
        panic!("1:1 blit at texel {i}: {:e}, the source holds {:e}", one[i], src[i]);
    }
    let mirrored = as_fractions(&ours[3], gl::FLOAT);
    for y in 0..S as usize {
        for x in 0..S as usize {
            let want = src[y * S as usize + (S as usize - 1 - x) / 2];
            let got = mirrored[y * S as usize + x];
            assert!(got.to_bits() == want.to_bits(), "scaled, mirrored blit at ({x}, {y}): {got:e}, want {want:e}");
        }
    }
    // Against llvmpipe: within the renderings' tolerance (2^-22, see the copies test).
    for (k, what) in [(1, "1:1"), (3, "scaled, mirrored")] {
        let (a, b) = (as_fractions(&ours[k], gl::FLOAT), as_fractions(&theirs[k], gl::FLOAT));
        let worst = a.iter().zip(&b).map(|(x, y)| (x - y).abs()).fold(0.0f64, f64::max);
        assert!(worst <= 1.0 / 4_194_304.0, "{what}: depth differs from llvmpipe by {worst:e}");
    }
}

/// glCopyPixels(DEPTH) inside a rendered DEPTH_COMPONENT32F texture's framebuffer: the
/// triangle's half (x ≥ S/2) copied over the strip clears (x < S/2), read back as FLOAT.
fn copied_pixels(g: &mut dyn Gl) -> Vec<u8> {
    let t = rendered(g, DEPTH32F);
    let fb = g.gen_framebuffers(1)[0];
    g.bind_framebuffer(gl::FRAMEBUFFER, fb);
    g.draw_buffer(gl::NONE);
    g.read_buffer(gl::NONE);
    g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::TEXTURE_2D, t, 0);
    g.enable(gl::DEPTH_TEST);
    g.depth_func(gl::ALWAYS);
    g.window_pos2i(0, 0);
    g.copy_pixels(S as i32 / 2, 0, S as i32 / 2, S as i32, gl::DEPTH);
    g.depth_func(gl::LESS);
    g.disable(gl::DEPTH_TEST);
    g.bind_framebuffer(gl::FRAMEBUFFER, 0);
    g.bind_texture(gl::TEXTURE_2D, t);
    let mut v = g.get_tex_image(gl::TEXTURE_2D, 0, gl::DEPTH_COMPONENT, gl::FLOAT, 0);
    v.truncate((S * S * 4) as usize);
    v.push(g.get_error() as u8);
    v
}

/// glCopyPixels(DEPTH) of a 32-bit buffer reads its floats and, with every fragment
/// passing (depth test ALWAYS), writes them exactly: llvmpipe's floats bit for bit (the
/// fragments alone, carrying depth through the vertex stage, were 2^-26 off; read
/// through 24 bits, as before, 2^-25).
#[test]
fn thirty_two_bit_depth_copy_pixels_is_llvmpipes() {
    let (mut ctx, log) = validated_context(S, S);
    let ours = copied_pixels(&mut ctx);
    teardown(ctx, &log);
    let theirs = copied_pixels(&mut ref_gl(S, S));
    assert_eq!(ours.last(), theirs.last(), "errors");
    let n = (S * S * 4) as usize;
    let (a, b) = (as_fractions(&ours[..n], gl::FLOAT), as_fractions(&theirs[..n], gl::FLOAT));
    let worst = a.iter().zip(&b).map(|(x, y)| (x - y).abs()).fold(0.0f64, f64::max);
    println!("glCopyPixels(DEPTH) of 32F: worst difference from llvmpipe {worst:e}");
    assert!(worst == 0.0, "depth differs from llvmpipe by {worst:e}");
    assert_eq!(ours, theirs, "the copied floats' bits");
}
