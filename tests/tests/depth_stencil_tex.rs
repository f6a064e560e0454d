//! DEPTH_STENCIL textures (EXT_packed_depth_stencil) hold stencil indices, against real GL
//! (llvmpipe): glTexImage2D / glTexSubImage2D of DEPTH_STENCIL / UNSIGNED_INT_24_8 data
//! upload depth and stencil, glGetTexImage(DEPTH_STENCIL) returns both, glCopyTexImage2D /
//! glCopyTexSubImage2D copy both from the window's and a framebuffer object's
//! depth-stencil buffer, a framebuffer object with the texture on DEPTH_ATTACHMENT and
//! STENCIL_ATTACHMENT (GL 2.1's way) or on DEPTH_STENCIL_ATTACHMENT keeps the stencil it
//! rendered between binds (stencil in one pass, the stencil test in the next), and
//! glReadPixels(DEPTH_STENCIL) reads it there. Sampling such a texture reads its depth.
//!
//! Every value read back is exact: GL stores the 24-bit depth and the 8-bit index as they
//! are (Mesa copies the words), and the images drawn are flat colours under the stencil
//! test. The sampled scene is judged at the project bar.
//!
//! Also here: an occlusion query active during a FRONT_AND_BACK (or LEFT) draw counts
//! each fragment once, though ffvk draws the segment into both buffers.

use ffvk::{gl, Gl};
use ffvk_gl::queries::{QUERY_RESULT, SAMPLES_PASSED};
use ffvk_gl::shadow::DEPTH_TEXTURE_MODE;
use ffvk_gl::GLenum;
use ffvk_tests::*;

const DEPTH_STENCIL: GLenum = 0x84F9;
const UNSIGNED_INT_24_8: GLenum = 0x84FA;
const TEXTURE_STENCIL_SIZE: GLenum = 0x88F1;
const TEXTURE_DEPTH_SIZE: GLenum = 0x884A;
const S: u32 = 32;

/// Packed DEPTH_STENCIL words: depths over the whole 24-bit range, every stencil index.
fn words(n: u32, seed: u32) -> Vec<u8> {
    (0..n)
        .map(|i| {
            let z = (i.wrapping_mul(2_654_435_761).wrapping_add(seed) >> 8) ^ (i * 977);
            let s = (i * 37 + seed) & 0xFF;
            (z & 0x00FF_FFFF) << 8 | s
        })
        .flat_map(u32::to_ne_bytes)
        .collect()
}

fn as_words(b: &[u8]) -> Vec<u32> {
    b.chunks_exact(4).map(|c| u32::from_ne_bytes([c[0], c[1], c[2], c[3]])).collect()
}

/// Uploads (a whole image, then a sub-image), each read back as DEPTH_STENCIL and as
/// DEPTH_COMPONENT, the level's sizes, and the errors.
fn uploads(g: &mut dyn Gl) -> Vec<Vec<u8>> {
    let mut out = Vec::new();
    g.pixel_store_i(gl::PACK_ALIGNMENT, 1);
    g.pixel_store_i(gl::UNPACK_ALIGNMENT, 1);
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    // llvmpipe's harness hands back a larger buffer: the image is its start.
    let get = |g: &mut dyn Gl, format, ty| {
        let mut v = g.get_tex_image(gl::TEXTURE_2D, 0, format, ty, 0);
        v.truncate(67 * 3 * 4);
        v
    };
    let all = words(67 * 3, 11);
    g.tex_image_2d(
        gl::TEXTURE_2D,
        0,
        gl::DEPTH24_STENCIL8 as i32,
        67,
        3,
        0,
        DEPTH_STENCIL,
        UNSIGNED_INT_24_8,
        Some(&all),
    );
    out.push(get(g, DEPTH_STENCIL, UNSIGNED_INT_24_8));
    let sizes = [TEXTURE_STENCIL_SIZE, TEXTURE_DEPTH_SIZE].map(|p| g.get_tex_level_parameter_i(gl::TEXTURE_2D, 0, p));
    out.push(sizes.iter().flat_map(|v| v.to_ne_bytes()).collect());
    let part = words(20 * 2, 200);
    g.tex_sub_image_2d(gl::TEXTURE_2D, 0, 5, 1, 20, 2, DEPTH_STENCIL, UNSIGNED_INT_24_8, &part);
    out.push(get(g, DEPTH_STENCIL, UNSIGNED_INT_24_8));
    // DEPTH_COMPONENT / FLOAT of the same image: the depth alone.
    out.push(get(g, gl::DEPTH_COMPONENT, gl::FLOAT));
    out.push(vec![g.get_error() as u8]);
    out
}

#[test]
fn depth_stencil_uploads_read_back_as_llvmpipe() {
    let (mut ctx, log) = validated_context(16, 16);
    let ours = uploads(&mut ctx);
    teardown(ctx, &log);
    let theirs = uploads(&mut ref_gl(16, 16));
    let names = ["image", "sizes", "after the sub-image", "as DEPTH_COMPONENT FLOAT", "errors"];
    for ((o, t), what) in ours.iter().zip(&theirs).zip(names) {
        assert_eq!(o.len(), t.len(), "{what}: size");
        if let Some(i) = as_words(o).iter().zip(as_words(t)).position(|(a, b)| *a != b) {
            panic!("{what}: word {i}: ffvk {:#010x}, llvmpipe {:#010x}", as_words(o)[i], as_words(t)[i]);
        }
        assert_eq!(o, t, "{what}");
    }
    // The stencil indices came back (the low byte of each word).
    let first = as_words(&ours[0]);
    assert_eq!(first[1] & 0xFF, (37 + 11) & 0xFF, "stencil of texel 1");
    assert_eq!(as_words(&ours[1]), [8, 24], "TEXTURE_STENCIL_SIZE, TEXTURE_DEPTH_SIZE");
}

/// FLOAT_32_UNSIGNED_INT_24_8_REV data (ARB_depth_buffer_float) into DEPTH24_STENCIL8,
/// read back as UNSIGNED_INT_24_8 and as FLOAT_32_UNSIGNED_INT_24_8_REV, and the errors.
fn float_uploads(g: &mut dyn Gl) -> Vec<Vec<u8>> {
    const FLOAT_32_UNSIGNED_INT_24_8_REV: GLenum = 0x8DAD;
    g.pixel_store_i(gl::PACK_ALIGNMENT, 1);
    g.pixel_store_i(gl::UNPACK_ALIGNMENT, 1);
    let n = 37usize;
    let data: Vec<u8> = (0..n as u32)
        .flat_map(|i| {
            let d = (i as f32 / (n - 1) as f32).powi(2);
            let s = (i * 53 + 7) & 0xFF | 0xABCD00;
            d.to_ne_bytes().into_iter().chain(s.to_ne_bytes())
        })
        .collect();
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    let (i, ty) = (gl::DEPTH24_STENCIL8 as i32, FLOAT_32_UNSIGNED_INT_24_8_REV);
    g.tex_image_2d(gl::TEXTURE_2D, 0, i, n as i32, 1, 0, DEPTH_STENCIL, ty, Some(&data));
    let mut out = Vec::new();
    for (ty, size) in [(UNSIGNED_INT_24_8, 4), (FLOAT_32_UNSIGNED_INT_24_8_REV, 8)] {
        let mut v = g.get_tex_image(gl::TEXTURE_2D, 0, DEPTH_STENCIL, ty, 0);
        v.truncate(n * size);
        out.push(v);
    }
    out.push(vec![g.get_error() as u8]);
    out
}

#[test]
fn float_depth_stencil_data_goes_in_and_out_as_llvmpipe() {
    let (mut ctx, log) = validated_context(16, 16);
    let ours = float_uploads(&mut ctx);
    teardown(ctx, &log);
    let theirs = float_uploads(&mut ref_gl(16, 16));
    assert_eq!(ours[2], theirs[2], "errors");
    let (a, b) = (as_words(&ours[0]), as_words(&theirs[0]));
    for (k, (x, y)) in a.iter().zip(&b).enumerate() {
        // The stencil exactly; the depth (rounded from a float into 24 bits) within a unit.
        assert_eq!(x & 0xFF, y & 0xFF, "texel {k}: stencil");
        assert!((i64::from(x >> 8) - i64::from(y >> 8)).abs() <= 1, "texel {k}: depth {x:#x} vs {y:#x}");
    }
    let (a, b) = (as_words(&ours[1]), as_words(&theirs[1]));
    for (k, (x, y)) in a.chunks(2).zip(b.chunks(2)).enumerate() {
        assert_eq!(x[1] & 0xFF, y[1] & 0xFF, "texel {k}: stencil word");
        let (dx, dy) = (f32::from_bits(x[0]), f32::from_bits(y[0]));
        // Rounded into 24 bits and back: llvmpipe's conversions round differently (its
        // 0.0625 comes back as 0.062499944, ffvk's as 0.06250001), within two units.
        assert!((dx - dy).abs() <= 2.0 / 16_777_215.0, "texel {k}: depth {dx} vs {dy}");
    }
}

fn ortho(g: &mut dyn Gl) {
    g.viewport(0, 0, S as i32, S as i32);
    ortho_window(g, S, S);
}

/// Depth and stencil drawn into the current framebuffer: stencil rectangles of four
/// references over a cleared 0x5A, depth a slope of quads (depth test ALWAYS).
fn draw_depth_stencil(g: &mut dyn Gl, shift: i32) {
    ortho(g);
    g.clear_depth(0.25);
    g.clear_stencil(0x5A);
    g.clear(gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
    g.enable(gl::DEPTH_TEST);
    g.depth_func(gl::ALWAYS);
    g.enable(gl::STENCIL_TEST);
    g.stencil_op(gl::KEEP, gl::KEEP, gl::REPLACE);
    g.color_mask(false, false, false, false);
    for (k, r) in [3, 0x81, 0xFF, 0x40].into_iter().enumerate() {
        let k = k as i32;
        g.stencil_func(gl::ALWAYS, r, 0xFF);
        let (x, y) = (2 + 7 * k + shift, 3 + 5 * k);
        g.begin(gl::QUADS);
        for (dx, dy) in [(0, 0), (12, 0), (12, 10), (0, 10)] {
            g.vertex3f((x + dx) as f32, (y + dy) as f32, -0.9 + 0.45 * k as f32 + 0.01 * dx as f32);
        }
        g.end();
    }
    g.color_mask(true, true, true, true);
    g.disable(gl::STENCIL_TEST);
    g.depth_func(gl::LESS);
    g.disable(gl::DEPTH_TEST);
}

/// Level 0 of texture `t` as DEPTH_STENCIL words (llvmpipe's harness hands back a
/// larger buffer: the image is its start).
fn get_ds(g: &mut dyn Gl, t: u32) -> Vec<u8> {
    g.bind_texture(gl::TEXTURE_2D, t);
    let w = g.get_tex_level_parameter_i(gl::TEXTURE_2D, 0, gl::TEXTURE_WIDTH);
    let h = g.get_tex_level_parameter_i(gl::TEXTURE_2D, 0, gl::TEXTURE_HEIGHT);
    let mut v = g.get_tex_image(gl::TEXTURE_2D, 0, DEPTH_STENCIL, UNSIGNED_INT_24_8, 0);
    v.truncate((w * h * 4) as usize);
    v
}

/// A framebuffer object with a DEPTH24_STENCIL8 texture of S×S on both depth and stencil
/// (`both_points`: DEPTH_ATTACHMENT and STENCIL_ATTACHMENT, else DEPTH_STENCIL_ATTACHMENT)
/// and, when `color` is given, that colour texture.
fn ds_fbo(g: &mut dyn Gl, both_points: bool, color: Option<u32>) -> (u32, u32) {
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    let (n, ty) = (S as i32, UNSIGNED_INT_24_8);
    g.tex_image_2d(gl::TEXTURE_2D, 0, gl::DEPTH24_STENCIL8 as i32, n, n, 0, DEPTH_STENCIL, ty, None);
    for f in [gl::TEXTURE_MIN_FILTER, gl::TEXTURE_MAG_FILTER] {
        g.tex_parameter_i(gl::TEXTURE_2D, f, gl::NEAREST as i32);
    }
    let fb = g.gen_framebuffers(1)[0];
    g.bind_framebuffer(gl::FRAMEBUFFER, fb);
    match color {
        Some(c) => g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, c, 0),
        None => {
            g.draw_buffer(gl::NONE);
            g.read_buffer(gl::NONE);
        }
    }
    if both_points {
        g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::TEXTURE_2D, t, 0);
        g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::STENCIL_ATTACHMENT, gl::TEXTURE_2D, t, 0);
    } else {
        g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::DEPTH_STENCIL_ATTACHMENT, gl::TEXTURE_2D, t, 0);
    }
    (fb, t)
}

/// Copies from the window (whole, then a sub-rectangle after more stencil), from a
/// framebuffer object's texture (read back, read with glReadPixels, copied out), and the
/// errors (a copy into DEPTH24_STENCIL8 from a framebuffer without stencil).
fn copies(g: &mut dyn Gl) -> Vec<Vec<u8>> {
    let mut out = Vec::new();
    g.pixel_store_i(gl::PACK_ALIGNMENT, 1);
    draw_depth_stencil(g, 0);
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    g.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::DEPTH24_STENCIL8, 0, 0, S as i32, S as i32, 0);
    out.push(get_ds(g, t));
    draw_depth_stencil(g, 5);
    g.bind_texture(gl::TEXTURE_2D, t);
    g.copy_tex_sub_image_2d(gl::TEXTURE_2D, 0, 4, 6, 9, 2, 20, 17);
    out.push(get_ds(g, t));
    for both in [true, false] {
        let (fb, ft) = ds_fbo(g, both, None);
        out.push(vec![g.check_framebuffer_status(gl::FRAMEBUFFER) as u8]);
        out.push(g.get_integer_v(gl::STENCIL_BITS).iter().map(|&v| v as u8).collect());
        draw_depth_stencil(g, if both { 2 } else { -3 });
        out.push(g.read_pixels(0, 0, S as i32, S as i32, DEPTH_STENCIL, UNSIGNED_INT_24_8));
        let c = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, c);
        g.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::DEPTH24_STENCIL8, 3, 1, 24, 28, 0);
        g.bind_framebuffer(gl::FRAMEBUFFER, 0);
        out.push(get_ds(g, ft));
        out.push(get_ds(g, c));
        g.delete_framebuffers(&[fb]);
    }
    out.push(vec![g.get_error() as u8]);
    // A depth-only framebuffer object: no stencil to copy into DEPTH24_STENCIL8.
    let fb = g.gen_framebuffers(1)[0];
    g.bind_framebuffer(gl::FRAMEBUFFER, fb);
    g.draw_buffer(gl::NONE);
    g.read_buffer(gl::NONE);
    let d = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, d);
    g.tex_image_2d(
        gl::TEXTURE_2D,
        0,
        gl::DEPTH_COMPONENT24 as i32,
        8,
        8,
        0,
        gl::DEPTH_COMPONENT,
        gl::UNSIGNED_INT,
        None,
    );
    g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::TEXTURE_2D, d, 0);
    g.bind_texture(gl::TEXTURE_2D, t);
    g.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::DEPTH24_STENCIL8, 0, 0, 8, 8, 0);
    out.push(vec![g.get_error() as u8]);
    g.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::DEPTH_COMPONENT24, 0, 0, 8, 8, 0);
    out.push(vec![g.get_error() as u8]);
    g.bind_framebuffer(gl::FRAMEBUFFER, 0);
    out
}

#[test]
fn depth_stencil_copies_and_renderings_are_llvmpipes() {
    let (mut ctx, log) = validated_context(S, S);
    let ours = copies(&mut ctx);
    teardown(ctx, &log);
    let theirs = copies(&mut ref_gl(S, S));
    assert_eq!(ours.len(), theirs.len(), "reads");
    for (k, (o, t)) in ours.iter().zip(&theirs).enumerate() {
        assert_eq!(o.len(), t.len(), "read {k}: size");
        if o.len() >= 4 {
            if let Some(i) = as_words(o).iter().zip(as_words(t)).position(|(a, b)| *a != b) {
                let (a, b) = (as_words(o)[i], as_words(t)[i]);
                panic!("read {k}: pixel ({}, {}): ffvk {a:#010x}, llvmpipe {b:#010x}", i % 32, i / 32);
            }
        }
        assert_eq!(o, t, "read {k}");
    }
    // The copies hold the drawn references.
    let first = as_words(&ours[0]);
    assert_eq!(first[4 * S as usize + 3] & 0xFF, 3, "stencil copied from the window");
    assert_eq!(first[31 * S as usize + 31] & 0xFF, 0x5A, "cleared stencil copied from the window");
}

/// Stencil rendered in one pass into framebuffer object `fb`, then, after the window and
/// another framebuffer were bound in between, tested in a second: four colours where the
/// references are, grey elsewhere.
fn stencil_passes(g: &mut dyn Gl, fb: u32, other: u32, shift: i32) {
    g.bind_framebuffer(gl::FRAMEBUFFER, fb);
    draw_depth_stencil(g, shift);
    g.bind_framebuffer(gl::FRAMEBUFFER, other);
    g.clear_color(0.0, 0.0, 1.0, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.bind_framebuffer(gl::FRAMEBUFFER, 0);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.bind_framebuffer(gl::FRAMEBUFFER, fb);
    ortho(g);
    g.clear_color(0.5, 0.5, 0.5, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.enable(gl::STENCIL_TEST);
    g.stencil_op(gl::KEEP, gl::KEEP, gl::KEEP);
    let colours = [(3, [1.0, 0.0, 0.0]), (0x81, [0.0, 1.0, 0.0]), (0xFF, [1.0, 1.0, 0.0]), (0x40, [0.0, 1.0, 1.0])];
    for (r, [cr, cg, cb]) in colours {
        g.stencil_func(gl::EQUAL, r, 0xFF);
        g.color3f(cr, cg, cb);
        g.rect_f(0.0, 0.0, S as f32, S as f32);
    }
    g.disable(gl::STENCIL_TEST);
    g.color3f(1.0, 1.0, 1.0);
}

/// The colour images of the two-pass stencil scene through each attachment method, and
/// STENCIL_BITS / TEXTURE_STENCIL_SIZE with the texture attached.
fn kept(g: &mut dyn Gl) -> Vec<Vec<u8>> {
    let mut out = Vec::new();
    let other = g.gen_framebuffers(1)[0];
    let oc = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, oc);
    g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA8 as i32, 8, 8, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
    g.bind_framebuffer(gl::FRAMEBUFFER, other);
    g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, oc, 0);
    for (both, shift) in [(true, 0), (false, 4)] {
        let c = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, c);
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA8 as i32, S as i32, S as i32, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
        let (fb, t) = ds_fbo(g, both, Some(c));
        out.push(vec![g.check_framebuffer_status(gl::FRAMEBUFFER) as u8]);
        out.push(g.get_integer_v(gl::STENCIL_BITS).iter().map(|&v| v as u8).collect());
        g.bind_texture(gl::TEXTURE_2D, t);
        out.push(vec![g.get_tex_level_parameter_i(gl::TEXTURE_2D, 0, TEXTURE_STENCIL_SIZE) as u8]);
        stencil_passes(g, fb, other, shift);
        out.push(g.read_pixels(0, 0, S as i32, S as i32, gl::RGBA, gl::UNSIGNED_BYTE));
        g.bind_framebuffer(gl::FRAMEBUFFER, 0);
        g.delete_framebuffers(&[fb]);
    }
    out.push(vec![g.get_error() as u8]);
    out
}

#[test]
fn depth_stencil_texture_keeps_its_stencil_between_binds() {
    let (mut ctx, log) = validated_context(S, S);
    let ours = kept(&mut ctx);
    teardown(ctx, &log);
    let theirs = kept(&mut ref_gl(S, S));
    assert_eq!(ours, theirs, "statuses, sizes, images (ffvk vs llvmpipe)");
    assert_eq!(ours[1..3], [vec![8], vec![8]], "STENCIL_BITS, TEXTURE_STENCIL_SIZE");
    // The second pass saw the first's stencil: red where reference 3 was drawn.
    let img = &ours[3];
    let at = |x: usize, y: usize| &img[(y * S as usize + x) * 4..][..4];
    assert_eq!(at(5, 5), [255, 0, 0, 255], "reference 3's rectangle");
    assert_eq!(at(31, 31), [128, 128, 128, 255], "no reference");
}

/// DEPTH24_STENCIL8 textures sampled (DEPTH_TEXTURE_MODE LUMINANCE and INTENSITY,
/// NEAREST: lavapipe filters no depth format linearly, ffvk then samples NEAREST and
/// reports it): one uploaded from DEPTH_STENCIL data, one rendered through a framebuffer
/// object; GL samples the depth.
/// The negative control (`seed` 6, `shift` 4) uploads and renders other values.
fn sampled(seed: u32, shift: i32) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| sampled_scene(g, seed, shift)
}

fn sampled_scene(g: &mut dyn Gl, seed: u32, shift: i32) {
    let up = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, up);
    // Depth rising smoothly across the image (the filters see a gradient), stencil noise.
    let data: Vec<u8> = (0..S * S)
        .map(|i| {
            let (x, y) = (i % S, i / S);
            let z = (x * 400_000 + y * 120_000 + seed * 1_000_000) & 0x00FF_FFFF;
            z << 8 | (i * 37 + seed) & 0xFF
        })
        .flat_map(u32::to_ne_bytes)
        .collect();
    let (n, ty) = (S as i32, UNSIGNED_INT_24_8);
    g.tex_image_2d(gl::TEXTURE_2D, 0, gl::DEPTH24_STENCIL8 as i32, n, n, 0, DEPTH_STENCIL, ty, Some(&data));
    let (fb, rendered) = ds_fbo(g, false, None);
    draw_depth_stencil(g, shift);
    g.bind_framebuffer(gl::FRAMEBUFFER, 0);
    g.delete_framebuffers(&[fb]);
    let (w, h) = (S * 4, S * 2);
    g.viewport(0, 0, w as i32, h as i32);
    ortho_window(g, w, h);
    g.clear_color(0.2, 0.6, 0.9, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.enable(gl::TEXTURE_2D);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
    let columns = [(up, gl::LUMINANCE), (rendered, gl::LUMINANCE), (up, gl::INTENSITY), (rendered, gl::INTENSITY)];
    for (col, (tex, mode)) in columns.into_iter().enumerate() {
        g.bind_texture(gl::TEXTURE_2D, tex);
        for f in [gl::TEXTURE_MIN_FILTER, gl::TEXTURE_MAG_FILTER] {
            g.tex_parameter_i(gl::TEXTURE_2D, f, gl::NEAREST as i32);
        }
        g.tex_parameter_i(gl::TEXTURE_2D, DEPTH_TEXTURE_MODE, mode as i32);
        let x0 = (col as u32 * S) as f32;
        g.begin(gl::QUADS);
        for (u, v) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
            g.tex_coord2f(u, v);
            g.vertex2f(x0 + u * S as f32, v * h as f32);
        }
        g.end();
    }
    g.disable(gl::TEXTURE_2D);
}

#[test]
fn depth_stencil_textures_sample_their_depth() {
    judge("depth_stencil_sampled", S * 4, S * 2, Tolerance::DEFAULT, &sampled(5, 1), &sampled(6, 4));
}

/// Samples passed by three quads (one half behind a nearer one) drawn into the draw
/// buffer `buf`, in one query.
fn query_count(g: &mut dyn Gl, buf: GLenum) -> u32 {
    let (w, h) = (40, 30);
    g.viewport(0, 0, w, h);
    ortho_window(g, w as u32, h as u32);
    g.draw_buffer(buf);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    g.enable(gl::DEPTH_TEST);
    let q = g.gen_queries(1)[0];
    window_quad(g, 0.0, 0.0, 10.0, 10.0);
    g.begin_query(SAMPLES_PASSED, q);
    for (x0, y0, x1, y1) in [(5.0, 5.0, 25.0, 20.0), (20.0, 0.0, 40.0, 30.0), (0.0, 22.0, 8.0, 30.0)] {
        window_quad(g, x0, y0, x1, y1);
    }
    g.end_query(SAMPLES_PASSED);
    g.disable(gl::DEPTH_TEST);
    g.draw_buffer(gl::BACK);
    g.get_query_object_uiv(q, QUERY_RESULT)
}

#[test]
fn occlusion_query_counts_front_and_back_draws_once() {
    // window_quad draws at z = 0: with LESS, the quads overlapping an earlier one at the
    // same depth fail there, so the count is each quad's pixels minus the overlaps.
    let analytic = (20 * 15 - 5 * 5) + (20 * 30 - 5 * 15) + 8 * 8;
    let (mut ctx, log) = validated_context(40, 30);
    let g: &mut dyn Gl = &mut ctx;
    let back = query_count(g, gl::BACK);
    let both = query_count(g, gl::FRONT_AND_BACK);
    let left = query_count(g, gl::LEFT);
    let front = query_count(g, gl::FRONT);
    teardown(ctx, &log);
    let reference = query_count(&mut ref_gl(40, 30), gl::BACK);
    assert_eq!(reference, analytic, "llvmpipe's count");
    assert_eq!([back, both, left, front], [analytic; 4], "BACK, FRONT_AND_BACK, LEFT, FRONT");
}

/// A window without a stencil buffer (a stencil-less GLX/EGL config) has no stencil to
/// copy: glCopyTexImage2D into DEPTH24_STENCIL8 is INVALID_OPERATION (Mesa's
/// copytexture_error_check), into DEPTH_COMPONENT24 it copies.
#[test]
fn copies_into_depth_stencil_need_a_stencil_buffer() {
    init_env();
    let mut opts = ffvk::Options::validated(8, 8);
    opts.stencil = false;
    let mut ctx = ffvk::create(&opts).unwrap_or_else(|e| panic!("ffvk context: {e}"));
    let log = ffvk::ContextExt::messages(&ctx);
    let g: &mut dyn Gl = &mut ctx;
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    g.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::DEPTH24_STENCIL8, 0, 0, 8, 8, 0);
    assert_eq!(g.get_error(), gl::INVALID_OPERATION, "into DEPTH24_STENCIL8");
    g.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::DEPTH_COMPONENT24, 0, 0, 8, 8, 0);
    assert_eq!(g.get_error(), gl::NO_ERROR, "into DEPTH_COMPONENT24");
    teardown(ctx, &log);
}

const DEPTH32F_STENCIL8: GLenum = 0x8CAD;
const FLOAT_32_UNSIGNED_INT_24_8_REV: GLenum = 0x8DAD;

/// DEPTH32F_STENCIL8 (ARB_depth_buffer_float): FLOAT_32_UNSIGNED_INT_24_8_REV data with
/// depths a 24-bit format would lose (down to 2^-40), read back both ways, the sizes; then
/// the texture as a framebuffer object's depth and stencil buffer, rendered (the scene
/// of `draw_depth_stencil`), its status and bits, read with glReadPixels and
/// glGetTexImage. Returns (exact results, rendered depth as floats).
fn depth32f_stencil8(g: &mut dyn Gl) -> (Vec<Vec<u8>>, Vec<f32>) {
    g.pixel_store_i(gl::PACK_ALIGNMENT, 1);
    g.pixel_store_i(gl::UNPACK_ALIGNMENT, 1);
    let n = 41usize;
    let data: Vec<u8> = (0..n as u32)
        .flat_map(|i| {
            let d = if i < 20 { 2f32.powi(-(i as i32 * 2)) * 0.987_654_3 } else { (i as f32 / 40.0).powi(3) };
            let s = (i * 53 + 7) & 0xFF | 0xABCD00;
            d.to_ne_bytes().into_iter().chain(s.to_ne_bytes())
        })
        .collect();
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    let i = DEPTH32F_STENCIL8 as i32;
    g.tex_image_2d(gl::TEXTURE_2D, 0, i, n as i32, 1, 0, DEPTH_STENCIL, FLOAT_32_UNSIGNED_INT_24_8_REV, Some(&data));
    let mut out = Vec::new();
    let mut v = g.get_tex_image(gl::TEXTURE_2D, 0, DEPTH_STENCIL, FLOAT_32_UNSIGNED_INT_24_8_REV, 0);
    v.truncate(n * 8);
    // The second word's unused bits are undefined: the stencil byte and the depth.
    out.push(v.chunks_exact(8).flat_map(|c| [c[0], c[1], c[2], c[3], c[4]]).collect());
    let mut v = g.get_tex_image(gl::TEXTURE_2D, 0, gl::DEPTH_COMPONENT, gl::FLOAT, 0);
    v.truncate(n * 4);
    out.push(v);
    let sizes = [TEXTURE_STENCIL_SIZE, TEXTURE_DEPTH_SIZE].map(|p| g.get_tex_level_parameter_i(gl::TEXTURE_2D, 0, p));
    out.push(sizes.iter().flat_map(|v| v.to_ne_bytes()).collect());
    out.push(vec![g.get_error() as u8]);
    // Rendered into as a framebuffer object's depth and stencil.
    let r = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, r);
    let s = S as i32;
    g.tex_image_2d(gl::TEXTURE_2D, 0, i, s, s, 0, DEPTH_STENCIL, FLOAT_32_UNSIGNED_INT_24_8_REV, None);
    let fb = g.gen_framebuffers(1)[0];
    g.bind_framebuffer(gl::FRAMEBUFFER, fb);
    g.draw_buffer(gl::NONE);
    g.read_buffer(gl::NONE);
    g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::TEXTURE_2D, r, 0);
    g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::STENCIL_ATTACHMENT, gl::TEXTURE_2D, r, 0);
    float_depth_scene(g, out)
}

/// The part both DEPTH32F_STENCIL8 checks share, on the bound framebuffer with the float
/// depth-stencil image attached: status, bits, the scene of `draw_depth_stencil`, a
/// scissored clear to a depth 24 bits cannot hold (one corner), stencil and depth read
/// back, errors after. Returns (exact results, rendered depth as floats).
fn float_depth_scene(g: &mut dyn Gl, mut out: Vec<Vec<u8>>) -> (Vec<Vec<u8>>, Vec<f32>) {
    let s = S as i32;
    out.push(vec![g.check_framebuffer_status(gl::FRAMEBUFFER) as u8]);
    out.push([gl::DEPTH_BITS, gl::STENCIL_BITS].iter().flat_map(|&p| g.get_integer_v(p)).map(|v| v as u8).collect());
    draw_depth_stencil(g, 0);
    // A scissored clear to a depth 24 bits cannot hold, in one corner.
    g.enable(gl::SCISSOR_TEST);
    g.scissor(0, 0, 2, 2);
    g.clear_depth(0.123_456_78);
    g.clear(gl::DEPTH_BUFFER_BIT);
    g.disable(gl::SCISSOR_TEST);
    let mut v = g.read_pixels(0, 0, s, s, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE);
    v.truncate((S * S) as usize);
    out.push(v);
    let mut d = g.read_pixels(0, 0, s, s, gl::DEPTH_COMPONENT, gl::FLOAT);
    d.truncate((S * S * 4) as usize);
    g.bind_framebuffer(gl::FRAMEBUFFER, 0);
    out.push(vec![g.get_error() as u8]);
    (out, d.chunks_exact(4).map(|c| f32::from_ne_bytes([c[0], c[1], c[2], c[3]])).collect())
}

/// DEPTH32F_STENCIL8 keeps float depth (D32_SFLOAT_S8_UINT; llvmpipe:
/// Z32_FLOAT_S8X24_UINT): uploaded floats (down to 2^-40) come back bit for bit, stencil
/// exactly, DEPTH_SIZE / DEPTH_BITS 32; rendered depth within 2^-22 of llvmpipe's (the
/// renderings' tolerance, `depth32.rs`). A scissored clear to 0.12345678 keeps that float
/// (llvmpipe's clear rounds it one unit of f32 lower, and 3e-9 to 0: measured).
#[test]
fn depth32f_stencil8_keeps_float_depth_as_llvmpipe() {
    let (mut ctx, log) = validated_context(16, 16);
    let (ours, od) = depth32f_stencil8(&mut ctx);
    teardown(ctx, &log);
    let (theirs, td) = depth32f_stencil8(&mut ref_gl(16, 16));
    let names = ["DEPTH_STENCIL floats", "DEPTH_COMPONENT floats", "sizes", "errors", "status", "bits"];
    let names = names.iter().chain(&["stencil rendered", "errors after"]);
    for ((o, t), what) in ours.iter().zip(&theirs).zip(names) {
        assert_eq!(o, t, "{what}: ffvk vs llvmpipe");
    }
    assert_eq!(od.len(), td.len(), "rendered depth: size");
    let worst = od.iter().zip(&td).map(|(a, b)| (a - b).abs()).fold(0.0f32, f32::max);
    println!("DEPTH32F_STENCIL8 rendered depth: worst difference {worst:e}");
    assert_eq!(od[0].to_bits(), 0.123_456_78f32.to_bits(), "the cleared corner keeps the float");
    assert!(worst <= 1.0 / 4_194_304.0, "rendered depth differs from llvmpipe by {worst:e}");
}

/// A DEPTH32F_STENCIL8 renderbuffer on DEPTH_STENCIL_ATTACHMENT: status, bits, the scene
/// of `draw_depth_stencil` and a scissored clear, read back with glReadPixels. Returns
/// (exact results, rendered depth as floats).
fn depth32f_stencil8_renderbuffer(g: &mut dyn Gl) -> (Vec<Vec<u8>>, Vec<f32>) {
    g.pixel_store_i(gl::PACK_ALIGNMENT, 1);
    let s = S as i32;
    let rb = g.gen_renderbuffers(1)[0];
    g.bind_renderbuffer(gl::RENDERBUFFER, rb);
    g.renderbuffer_storage(gl::RENDERBUFFER, DEPTH32F_STENCIL8, s, s);
    let out = vec![vec![g.get_error() as u8]];
    let fb = g.gen_framebuffers(1)[0];
    g.bind_framebuffer(gl::FRAMEBUFFER, fb);
    g.draw_buffer(gl::NONE);
    g.read_buffer(gl::NONE);
    g.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::DEPTH_STENCIL_ATTACHMENT, gl::RENDERBUFFER, rb);
    float_depth_scene(g, out)
}

/// glRenderbufferStorage(DEPTH32F_STENCIL8) is taken as on llvmpipe (ARB_depth_buffer_float)
/// and keeps float depth like the texture form: status, DEPTH_BITS 32 / STENCIL_BITS 8 and
/// stencil exactly as llvmpipe, rendered depth within 2^-22 of llvmpipe's, the cleared
/// corner's float kept (as `depth32f_stencil8_keeps_float_depth_as_llvmpipe`).
#[test]
fn depth32f_stencil8_renderbuffer_keeps_float_depth_as_llvmpipe() {
    let (mut ctx, log) = validated_context(16, 16);
    let (ours, od) = depth32f_stencil8_renderbuffer(&mut ctx);
    teardown(ctx, &log);
    let (theirs, td) = depth32f_stencil8_renderbuffer(&mut ref_gl(16, 16));
    for ((o, t), what) in ours.iter().zip(&theirs).zip(["storage error", "status", "bits", "stencil", "errors after"]) {
        assert_eq!(o, t, "{what}: ffvk vs llvmpipe");
    }
    assert_eq!(ours[2], [32, 8], "DEPTH_BITS, STENCIL_BITS");
    assert_eq!(od.len(), td.len(), "rendered depth: size");
    let worst = od.iter().zip(&td).map(|(a, b)| (a - b).abs()).fold(0.0f32, f32::max);
    println!("DEPTH32F_STENCIL8 renderbuffer depth: worst difference {worst:e}");
    assert_eq!(od[0].to_bits(), 0.123_456_78f32.to_bits(), "the cleared corner keeps the float");
    assert!(worst <= 1.0 / 4_194_304.0, "rendered depth differs from llvmpipe by {worst:e}");
}
