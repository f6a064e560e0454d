//! Compressed textures (glCompressedTexImage2D / glCompressedTexSubImage2D) against real GL
//! (llvmpipe): S3TC DXT1 (both modes, with and without the transparent texel), DXT3, DXT5
//! and unsigned RGTC1/2 images of hand-made and pseudo-random blocks, drawn with blending
//! over a background, one updated by a sub-image and one defined through a display list;
//! the level queries, the format list and the errors as llvmpipe answers them.

use ffvk::{gl, Gl};
use ffvk_gl::compressed as c;
use ffvk_gl::GLenum;
use ffvk_tests::*;

const Q: u32 = 40;
const W: u32 = Q * 4;
const H: u32 = Q * 2;

/// Deterministic pseudo-random bytes (both DXT1 modes and both alpha modes occur).
fn bytes(seed: u32, n: usize) -> Vec<u8> {
    let mut s = seed.wrapping_mul(2_654_435_761).wrapping_add(12_345);
    (0..n)
        .map(|_| {
            s = s.wrapping_mul(1_103_515_245).wrapping_add(12_345);
            (s >> 16) as u8
        })
        .collect()
}

/// A DXT1 block in 3-colour mode (c0 = blue <= c1 = red): blue, red, their mean and
/// index 3 (transparent black for RGBA_DXT1) in every row.
const THREE_COLOUR: [u8; 8] = [0x1f, 0x00, 0x00, 0xf8, 0xe4, 0xe4, 0xe4, 0xe4];

fn block_bytes(f: GLenum) -> usize {
    match f {
        c::COMPRESSED_RGB_S3TC_DXT1 | c::COMPRESSED_RGBA_S3TC_DXT1 | c::COMPRESSED_RED_RGTC1 => 8,
        _ => 16,
    }
}

/// An 8×8 image (4 blocks) of `f`: pseudo-random blocks, the first DXT1 one 3-colour.
fn image(f: GLenum, seed: u32) -> Vec<u8> {
    let mut d = bytes(seed, 4 * block_bytes(f));
    if matches!(f, c::COMPRESSED_RGB_S3TC_DXT1 | c::COMPRESSED_RGBA_S3TC_DXT1) {
        d[..8].copy_from_slice(&THREE_COLOUR);
    }
    d
}

fn quad(g: &mut dyn Gl, i: u32) {
    let (x0, y0) = ((i % 4 * Q) as f32, (i / 4 * Q) as f32);
    g.begin(gl::QUADS);
    for (u, v) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        g.tex_coord2f(u, v);
        g.vertex2f(x0 + u * Q as f32, y0 + v * Q as f32);
    }
    g.end();
}

const FORMATS: [GLenum; 6] = [
    c::COMPRESSED_RGB_S3TC_DXT1,
    c::COMPRESSED_RGBA_S3TC_DXT1,
    c::COMPRESSED_RGBA_S3TC_DXT3,
    c::COMPRESSED_RGBA_S3TC_DXT5,
    c::COMPRESSED_RED_RGTC1,
    c::COMPRESSED_RG_RGTC2,
];

/// Quads 0–5: each format; 6: DXT5 with its lower-right block replaced by a sub-image;
/// 7: RGTC2 defined by a display list. `control` draws what a decoder without DXT1's
/// transparent texel and without sub-images would.
fn scene(control: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        ortho_window(g, W, H);
        g.clear_color(0.3, 0.6, 0.2, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        g.enable(gl::BLEND);
        g.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
        g.enable(gl::TEXTURE_2D);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
        g.color4f(1.0, 1.0, 1.0, 1.0);
        let tex = g.gen_textures(8);
        let setup = |g: &mut dyn Gl, t: u32| {
            g.bind_texture(gl::TEXTURE_2D, t);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
        };
        for (i, &f) in FORMATS.iter().enumerate() {
            setup(g, tex[i]);
            let f = if control && f == c::COMPRESSED_RGBA_S3TC_DXT1 { c::COMPRESSED_RGB_S3TC_DXT1 } else { f };
            g.compressed_tex_image_2d(gl::TEXTURE_2D, 0, f, 8, 8, 0, &image(f, i as u32));
            quad(g, i as u32);
        }
        setup(g, tex[6]);
        let dxt5 = c::COMPRESSED_RGBA_S3TC_DXT5;
        g.compressed_tex_image_2d(gl::TEXTURE_2D, 0, dxt5, 8, 8, 0, &image(dxt5, 6));
        if !control {
            g.compressed_tex_sub_image_2d(gl::TEXTURE_2D, 0, 4, 4, 4, 4, dxt5, &bytes(99, 16));
        }
        quad(g, 6);
        setup(g, tex[7]);
        let list = g.gen_lists(1);
        g.new_list(list, gl::COMPILE);
        g.compressed_tex_image_2d(
            gl::TEXTURE_2D,
            0,
            c::COMPRESSED_RG_RGTC2,
            8,
            8,
            0,
            &image(c::COMPRESSED_RG_RGTC2, 7),
        );
        g.end_list();
        g.call_list(list);
        quad(g, 7);
        assert_eq!(g.get_error(), gl::NO_ERROR);
    }
}

#[test]
fn compressed_images_match_llvmpipe() {
    judge("compressed", W, H, Tolerance::DEFAULT, &scene(false), &scene(true));
}

/// Everything a program can ask about compressed images, and every error, in call order.
fn queries_and_errors(g: &mut dyn Gl) -> Vec<i64> {
    let mut out: Vec<i64> = Vec::new();
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    let n = g.get_integer_v(gl::NUM_COMPRESSED_TEXTURE_FORMATS)[0];
    // llvmpipe lists n formats (FXT1 and ETC2 among them, which ffvk does not decode):
    // compare the ones ffvk decodes; ffvk's count is its own list's length.
    let mut listed = g.get_integer_v(gl::COMPRESSED_TEXTURE_FORMATS);
    assert_eq!(listed.len(), n as usize);
    listed.retain(|&f| FORMATS.contains(&(f as GLenum)));
    listed.sort_unstable();
    out.extend(listed.iter().map(|&v| i64::from(v)));
    let err = |g: &mut dyn Gl, out: &mut Vec<i64>| out.push(i64::from(g.get_error()));
    let level = |g: &mut dyn Gl, out: &mut Vec<i64>, l: i32| {
        for p in
            [gl::TEXTURE_COMPRESSED, gl::TEXTURE_INTERNAL_FORMAT, gl::TEXTURE_WIDTH, gl::TEXTURE_COMPRESSED_IMAGE_SIZE]
        {
            out.push(i64::from(g.get_tex_level_parameter_i(gl::TEXTURE_2D, l, p)));
            out.push(i64::from(g.get_error()));
        }
    };
    for &f in &FORMATS {
        g.compressed_tex_image_2d(gl::TEXTURE_2D, 0, f, 8, 8, 0, &image(f, 1));
        err(g, &mut out);
        // A 2×2 level is one block.
        g.compressed_tex_image_2d(gl::TEXTURE_2D, 1, f, 6, 2, 0, &vec![0; 2 * block_bytes(f)]);
        err(g, &mut out);
        level(g, &mut out, 0);
        level(g, &mut out, 1);
    }
    let dxt1 = c::COMPRESSED_RGBA_S3TC_DXT1;
    let blk = [0u8; 8];
    g.compressed_tex_image_2d(gl::TEXTURE_2D, 0, dxt1, 8, 8, 0, &[0; 32]);
    err(g, &mut out);
    // imageSize that does not match the block count.
    g.compressed_tex_image_2d(gl::TEXTURE_2D, 0, dxt1, 8, 8, 0, &[0; 31]);
    err(g, &mut out);
    g.compressed_tex_image_2d(gl::TEXTURE_2D, 0, dxt1, 4, 4, 0, &[0; 16]);
    err(g, &mut out);
    // Unknown or uncompressed formats; a border; a bad target; a bad level.
    for f in [gl::RGBA, gl::COMPRESSED_RGBA, 0x1234] {
        g.compressed_tex_image_2d(gl::TEXTURE_2D, 0, f, 4, 4, 0, &blk);
        err(g, &mut out);
    }
    g.compressed_tex_image_2d(gl::TEXTURE_2D, 0, dxt1, 4, 4, 1, &blk);
    err(g, &mut out);
    g.compressed_tex_image_2d(gl::TEXTURE_3D, 0, dxt1, 4, 4, 0, &blk);
    err(g, &mut out);
    g.compressed_tex_image_2d(gl::TEXTURE_2D, -1, dxt1, 4, 4, 0, &blk);
    err(g, &mut out);
    g.compressed_tex_image_2d(gl::TEXTURE_2D, 0, dxt1, -4, 4, 0, &blk);
    err(g, &mut out);
    // Sub-images: aligned, misaligned offset, partial block inside, at the edge, out of
    // bounds, wrong format, wrong size, no such level.
    g.compressed_tex_image_2d(gl::TEXTURE_2D, 0, dxt1, 8, 6, 0, &[0; 32]);
    err(g, &mut out);
    for (x, y, w, h, f, n) in [
        (4, 0, 4, 4, dxt1, 8),
        (2, 0, 4, 4, dxt1, 8),
        (0, 0, 2, 4, dxt1, 8),
        (4, 4, 4, 2, dxt1, 8),
        (4, 4, 8, 4, dxt1, 16),
        (0, 0, 4, 4, c::COMPRESSED_RGBA_S3TC_DXT5, 16),
        (0, 0, 4, 4, dxt1, 9),
        (0, 0, 4, 4, gl::RGBA, 8),
    ] {
        g.compressed_tex_sub_image_2d(gl::TEXTURE_2D, 0, x, y, w, h, f, &vec![0; n]);
        err(g, &mut out);
    }
    g.compressed_tex_sub_image_2d(gl::TEXTURE_2D, 3, 0, 0, 4, 4, dxt1, &blk);
    err(g, &mut out);
    // Generic compressed internal formats in glTexImage2D are accepted (how they are
    // stored is the GL's choice: `generic_compressed_storage`).
    for f in GENERIC {
        g.tex_image_2d(gl::TEXTURE_2D, 0, f as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&[128; 64]));
        err(g, &mut out);
    }
    // Inside glBegin/glEnd.
    g.begin(gl::POINTS);
    g.compressed_tex_image_2d(gl::TEXTURE_2D, 0, dxt1, 4, 4, 0, &blk);
    g.end();
    err(g, &mut out);
    out
}

const GENERIC: [GLenum; 6] = [
    gl::COMPRESSED_RGB,
    gl::COMPRESSED_RGBA,
    gl::COMPRESSED_LUMINANCE,
    gl::COMPRESSED_LUMINANCE_ALPHA,
    gl::COMPRESSED_INTENSITY,
    gl::COMPRESSED_ALPHA,
];

/// GL lets the implementation store a generic compressed internal format uncompressed;
/// ffvk does (TEXTURE_COMPRESSED false). llvmpipe compresses some of them (lossily, with
/// its own encoder), so this records both answers instead of comparing them.
#[test]
fn generic_compressed_storage() {
    let run = |g: &mut dyn Gl| {
        GENERIC.map(|f| {
            g.tex_image_2d(gl::TEXTURE_2D, 0, f as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&[128; 64]));
            g.get_tex_level_parameter_i(gl::TEXTURE_2D, 0, gl::TEXTURE_COMPRESSED)
        })
    };
    let (mut ctx, log) = validated_context(16, 16);
    let ours = run(&mut ctx);
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    teardown(ctx, &log);
    eprintln!("TEXTURE_COMPRESSED of {GENERIC:x?}: ffvk {ours:?}, llvmpipe {:?}", run(&mut ref_gl(16, 16)));
    assert_eq!(ours, [0; 6]);
}

#[test]
fn compressed_queries_and_errors_equal_llvmpipe() {
    let (mut ctx, log) = validated_context(16, 16);
    let ours = queries_and_errors(&mut ctx);
    teardown(ctx, &log);
    let theirs = queries_and_errors(&mut ref_gl(16, 16));
    assert_eq!(ours, theirs, "ffvk vs llvmpipe");
}

/// glCompressedTexImage1D/3D and their sub-image calls: no format ffvk decodes has a 1D
/// or 3D form in a GL 2.1 context, on llvmpipe neither; the errors must be llvmpipe's.
fn one_and_three_d(g: &mut dyn Gl) -> Vec<GLenum> {
    let mut out = Vec::new();
    let t = g.gen_textures(2);
    g.bind_texture(gl::TEXTURE_1D, t[0]);
    g.bind_texture(gl::TEXTURE_3D, t[1]);
    g.tex_image_1d(gl::TEXTURE_1D, 0, gl::RGBA as i32, 8, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&[0; 32]));
    g.tex_image_3d(gl::TEXTURE_3D, 0, gl::RGBA as i32, 4, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&[0; 256]));
    out.push(g.get_error());
    let blk = [0u8; 16];
    for f in FORMATS.into_iter().chain([gl::RGBA, gl::COMPRESSED_RGBA, 0x1234]) {
        for target in [gl::TEXTURE_1D, gl::TEXTURE_2D, gl::PROXY_TEXTURE_1D] {
            g.compressed_tex_image_1d(target, 0, f, 4, 0, &blk[..block_bytes(f)]);
            out.push(g.get_error());
        }
        g.compressed_tex_sub_image_1d(gl::TEXTURE_1D, 0, 0, 4, f, &blk[..block_bytes(f)]);
        out.push(g.get_error());
        for target in [gl::TEXTURE_3D, gl::TEXTURE_2D, gl::PROXY_TEXTURE_3D] {
            g.compressed_tex_image_3d(target, 0, f, (4, 4, 1), 0, &blk[..block_bytes(f)]);
            out.push(g.get_error());
        }
        g.compressed_tex_sub_image_3d(gl::TEXTURE_3D, 0, (0, 0, 0), (4, 4, 1), f, &blk[..block_bytes(f)]);
        out.push(g.get_error());
    }
    out
}

#[test]
fn compressed_1d_3d_errors_equal_llvmpipe() {
    let (mut ctx, log) = validated_context(16, 16);
    let ours = one_and_three_d(&mut ctx);
    teardown(ctx, &log);
    let theirs = one_and_three_d(&mut ref_gl(16, 16));
    assert_eq!(ours, theirs, "ffvk vs llvmpipe");
}
