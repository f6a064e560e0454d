//! Texture formats above 8 bits per component and 32-bit depth against real GL
//! (llvmpipe): RGBA16, RGB16, RGBA12, RGB12, RGB10_A2, RGB10, the 16- and 12-bit
//! LUMINANCE/LUMINANCE_ALPHA/INTENSITY/ALPHA formats, R16 and RG16 are kept at llvmpipe's
//! precision (16 bits; 10/10/10/2 for RGB10_A2), so glGetTexImage reads back the same
//! values from every client type, glGetTexLevelParameter reports the same sizes (and
//! DEPTH_SIZE 16/24/32 for depth formats), and a scene that magnifies the low bits of a
//! 16-bit gradient (two COMBINE units, ×64) renders as llvmpipe's. 32-bit depth:
//! `depth32.rs`; 16-bit textures as framebuffer-object colour buffers: `fbo16.rs`.

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const RGBA16: GLenum = 0x805B;
const RGB16: GLenum = 0x8054;
const RGB10_A2: GLenum = 0x8059;
const RGB12: GLenum = 0x8053;
const RGBA12: GLenum = 0x805A;
const RGB10: GLenum = 0x8052;
const LUMINANCE16: GLenum = 0x8042;
const LUMINANCE12: GLenum = 0x8041;
const LUMINANCE16_ALPHA16: GLenum = 0x8048;
const LUMINANCE12_ALPHA4: GLenum = 0x8046;
const LUMINANCE12_ALPHA12: GLenum = 0x8047;
const INTENSITY16: GLenum = 0x804D;
const INTENSITY12: GLenum = 0x804C;
const ALPHA16: GLenum = 0x803E;
const ALPHA12: GLenum = 0x803D;
const R16: GLenum = 0x822A;
const RG16: GLenum = 0x822C;
const RG: GLenum = 0x8227;
const DEPTH16: GLenum = 0x81A5;
const DEPTH24: GLenum = 0x81A6;
const DEPTH32: GLenum = 0x81A7;

const WIDE: [GLenum; 17] = [
    RGBA16,
    RGB16,
    RGB10_A2,
    RGB12,
    RGBA12,
    RGB10,
    LUMINANCE16,
    LUMINANCE12,
    LUMINANCE16_ALPHA16,
    LUMINANCE12_ALPHA4,
    LUMINANCE12_ALPHA12,
    INTENSITY16,
    INTENSITY12,
    ALPHA16,
    ALPHA12,
    R16,
    RG16,
];

/// TEXTURE_RED/GREEN/BLUE/ALPHA/LUMINANCE/INTENSITY/DEPTH_SIZE.
/// RED…INTENSITY_SIZE, DEPTH_SIZE and STENCIL_SIZE (EXT_packed_depth_stencil).
const SIZES: [GLenum; 8] = [0x805C, 0x805D, 0x805E, 0x805F, 0x8060, 0x8061, 0x884A, 0x88F1];

/// A 4×4 client image of `ty` (four components a pixel), values spread over the range
/// with low bits set (so 8-bit storage would lose them).
fn client_image(ty: GLenum) -> Vec<u8> {
    let n = 4 * 4 * 4u32;
    let frac = |i: u32| (i * 4099 + 1234) % 65536;
    match ty {
        gl::UNSIGNED_BYTE => (0..n).map(|i| (frac(i) >> 8) as u8).collect(),
        gl::BYTE => (0..n).map(|i| ((frac(i) >> 8) as u8).wrapping_sub(60)).collect(),
        gl::UNSIGNED_SHORT => (0..n).flat_map(|i| (frac(i) as u16).to_ne_bytes()).collect(),
        gl::SHORT => (0..n).flat_map(|i| (frac(i) as u16).wrapping_sub(9000).to_ne_bytes()).collect(),
        gl::UNSIGNED_INT => (0..n).flat_map(|i| (frac(i) * 65537 + i * 977).to_ne_bytes()).collect(),
        gl::INT => (0..n).flat_map(|i| ((frac(i) * 32768) as i32 - 300_000_000).to_ne_bytes()).collect(),
        _ => (0..n).flat_map(|i| (frac(i) as f32 / 65535.0 * 1.1 - 0.05).to_ne_bytes()).collect(),
    }
}

const TYPES: [GLenum; 7] =
    [gl::UNSIGNED_SHORT, gl::UNSIGNED_BYTE, gl::FLOAT, gl::UNSIGNED_INT, gl::SHORT, gl::BYTE, gl::INT];

/// Every wide format uploaded from every client type (format RGBA, one BGRA and one
/// LUMINANCE_ALPHA upload each), read back as each type, with its sizes and the errors.
fn upload_and_read(g: &mut dyn Gl) -> Vec<Vec<u8>> {
    let mut out = Vec::new();
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    g.pixel_store_i(gl::PACK_ALIGNMENT, 1);
    for (i, &f) in WIDE.iter().enumerate() {
        for (j, &ty) in TYPES.iter().enumerate() {
            let format = if (i + j) % 4 == 3 { gl::BGRA } else { gl::RGBA };
            g.tex_image_2d(gl::TEXTURE_2D, 0, f as i32, 4, 4, 0, format, ty, Some(&client_image(ty)));
            let read = TYPES[(j + i) % TYPES.len()];
            let as_format = if j % 3 == 2 { gl::LUMINANCE_ALPHA } else { gl::RGBA };
            out.push(g.get_tex_image(gl::TEXTURE_2D, 0, as_format, read, 0));
            out.push(g.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_SHORT, 0));
        }
        // A sub-image from bytes keeps the level's precision around it.
        let la: Vec<u8> = (0..8u8).flat_map(|v| [v * 30 + 7, 250 - v * 20]).collect();
        g.tex_sub_image_2d(gl::TEXTURE_2D, 0, 1, 1, 2, 2, gl::LUMINANCE_ALPHA, gl::UNSIGNED_BYTE, &la);
        out.push(g.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_INT, 0));
        out.push(g.get_tex_image(gl::TEXTURE_2D, 0, RG, gl::FLOAT, 0));
        let sizes: Vec<u8> = SIZES.iter().map(|&p| g.get_tex_level_parameter_i(gl::TEXTURE_2D, 0, p) as u8).collect();
        out.push(sizes);
        out.push(vec![g.get_error() as u8]);
    }
    out
}

fn same_as_llvmpipe(what: &str, run: &dyn Fn(&mut dyn Gl) -> Vec<Vec<u8>>) {
    let (mut ctx, log) = validated_context(16, 16);
    let ours = run(&mut ctx);
    teardown(ctx, &log);
    let theirs = run(&mut ref_gl(16, 16));
    assert_eq!(ours.len(), theirs.len(), "{what}: number of results");
    let bad: Vec<String> = ours
        .iter()
        .zip(&theirs)
        .enumerate()
        .filter(|(_, (o, t))| o != t)
        .map(|(i, (o, t))| format!("result {i}:\n  ffvk     {o:?}\n  llvmpipe {t:?}"))
        .collect();
    assert!(bad.is_empty(), "{what}: {} results differ from llvmpipe's:\n{}", bad.len(), bad.join("\n"));
}

#[test]
fn sixteen_bit_formats_read_back_as_llvmpipe() {
    same_as_llvmpipe("wide formats", &upload_and_read);
}

/// The sizes of 8-bit, depth and proxy images next to the wide ones (what llvmpipe says).
#[test]
fn component_sizes_are_llvmpipes() {
    let run = |g: &mut dyn Gl| {
        let mut out = Vec::new();
        let t = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, t);
        for f in [gl::RGBA8, gl::LUMINANCE8, gl::ALPHA, DEPTH16, DEPTH24, DEPTH32] {
            let depth = matches!(f, DEPTH16 | DEPTH24 | DEPTH32);
            let fmt = if depth { gl::DEPTH_COMPONENT } else { gl::RGBA };
            g.tex_image_2d(gl::TEXTURE_2D, 0, f as i32, 4, 4, 0, fmt, gl::UNSIGNED_BYTE, None);
            out.push(SIZES.iter().map(|&p| g.get_tex_level_parameter_i(gl::TEXTURE_2D, 0, p) as u8).collect());
        }
        // DEPTH24_STENCIL8 (EXT_packed_depth_stencil): DEPTH_STENCIL data, UNSIGNED_INT_24_8.
        g.tex_image_2d(gl::TEXTURE_2D, 0, 0x88F0, 4, 4, 0, 0x84F9, 0x84FA, None);
        out.push(SIZES.iter().map(|&p| g.get_tex_level_parameter_i(gl::TEXTURE_2D, 0, p) as u8).collect());
        for f in [RGBA16, LUMINANCE12_ALPHA4, RGB10_A2] {
            g.tex_image_2d(gl::PROXY_TEXTURE_2D, 0, f as i32, 8, 8, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
            out.push(SIZES.iter().map(|&p| g.get_tex_level_parameter_i(gl::PROXY_TEXTURE_2D, 0, p) as u8).collect());
        }
        out.push(vec![g.get_error() as u8]);
        out
    };
    same_as_llvmpipe("sizes", &run);
}

/// DEPTH_COMPONENT24 uploaded as UNSIGNED_INT reads back within one 24-bit unit of
/// llvmpipe (its 32 → 24-bit conversion rounds where ffvk's truncates); DEPTH_COMPONENT32
/// reads back at 32 bits: `depth32.rs`.
#[test]
fn twenty_four_bit_depth_reads_back_within_one_unit() {
    let data: Vec<u8> = (0..16u32).flat_map(|i| (i.wrapping_mul(268_000_000) + 12_345).to_ne_bytes()).collect();
    let run = |g: &mut dyn Gl| {
        let t = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, t);
        g.tex_image_2d(gl::TEXTURE_2D, 0, DEPTH24 as i32, 4, 4, 0, gl::DEPTH_COMPONENT, gl::UNSIGNED_INT, Some(&data));
        let mut v = g.get_tex_image(gl::TEXTURE_2D, 0, gl::DEPTH_COMPONENT, gl::UNSIGNED_INT, 0);
        v.truncate(64);
        (v, g.get_error())
    };
    let (mut ctx, log) = validated_context(16, 16);
    let ours = run(&mut ctx);
    teardown(ctx, &log);
    let theirs = run(&mut ref_gl(16, 16));
    let words = |b: &[u8]| b.chunks_exact(4).map(|c| u32::from_ne_bytes([c[0], c[1], c[2], c[3]])).collect::<Vec<_>>();
    assert_eq!(ours.1, theirs.1, "errors");
    let (o, t) = (words(&ours.0), words(&theirs.0));
    assert_eq!(o.len(), 16, "size");
    let worst = o.iter().zip(&t).map(|(a, b)| (a >> 8).abs_diff(b >> 8)).max().unwrap_or(0);
    assert!(worst <= 1, "depth differs by {worst} (24-bit units): {o:x?} vs {t:x?}");
}

const GW: u32 = 64;
const ROW: u32 = 8;

/// Rows of 64-texel gradients whose values stay below 1/64, drawn through two COMBINE
/// units that add the texel to itself at scale 4 each (×64): the low 8 bits of the texels
/// show. `formats` are the rows' internal formats (the control: their 8-bit kin).
fn gradient_scene(formats: [GLenum; 8]) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        ortho_window(g, GW, ROW * 9);
        g.clear_color(0.2, 0.1, 0.3, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        let texels: Vec<u16> = (0..GW as u16).flat_map(|i| [i * 16, i * 9 + 3, 1010 - i * 15, i * 16]).collect();
        let shorts: Vec<u8> = texels.iter().flat_map(|v| v.to_ne_bytes()).collect();
        let floats: Vec<u8> = texels.iter().flat_map(|&v| (f32::from(v) / 65535.0).to_ne_bytes()).collect();
        let t = g.gen_textures(9);
        for (i, &f) in formats.iter().enumerate() {
            g.bind_texture(gl::TEXTURE_2D, t[i]);
            let (ty, data) = if i % 2 == 1 { (gl::FLOAT, &floats) } else { (gl::UNSIGNED_SHORT, &shorts) };
            g.tex_image_2d(gl::TEXTURE_2D, 0, f as i32, GW as i32, 1, 0, gl::RGBA, ty, Some(data));
        }
        // A copy of the framebuffer into a 16-bit texture: 8-bit values, widened exactly.
        g.bind_texture(gl::TEXTURE_2D, t[8]);
        g.copy_tex_image_2d(gl::TEXTURE_2D, 0, formats[0], 0, 0, GW as i32, 1, 0);
        for unit in 0..2 {
            g.active_texture(gl::TEXTURE0 + unit);
            g.enable(gl::TEXTURE_2D);
            g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::COMBINE as i32);
            g.tex_env_i(gl::TEXTURE_ENV, gl::COMBINE_RGB, gl::ADD as i32);
            let src = if unit == 0 { gl::TEXTURE } else { gl::PREVIOUS };
            g.tex_env_i(gl::TEXTURE_ENV, gl::SOURCE0_RGB, src as i32);
            g.tex_env_i(gl::TEXTURE_ENV, gl::SOURCE1_RGB, src as i32);
            g.tex_env_f(gl::TEXTURE_ENV, gl::RGB_SCALE, 4.0);
        }
        for (row, &name) in t.iter().enumerate() {
            for unit in 0..2 {
                g.active_texture(gl::TEXTURE0 + unit);
                g.bind_texture(gl::TEXTURE_2D, name);
                g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
                g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
            }
            let y = (row as u32 * ROW) as f32;
            window_quad(g, 0.0, y, GW as f32, y + ROW as f32);
        }
    }
}

#[test]
fn sixteen_bit_gradients_render_as_llvmpipe() {
    let wide = [RGBA16, RGB16, LUMINANCE16, LUMINANCE16_ALPHA16, INTENSITY16, R16, RG16, RGB10_A2];
    let narrow =
        [gl::RGBA8, gl::RGB8, gl::LUMINANCE8, gl::LUMINANCE8_ALPHA8, gl::INTENSITY8, gl::RGB8, gl::RGB8, gl::RGBA8];
    judge("tex_formats16", GW, ROW * 9, Tolerance::DEFAULT, &gradient_scene(wide), &gradient_scene(narrow));
}

/// GENERATE_MIPMAP on a 16-bit chain: the levels are filtered at 16 bits (within 1/4096 of
/// llvmpipe's; both average in floats, rounding differently).
#[test]
fn sixteen_bit_mipmaps_keep_sixteen_bits() {
    let run = |g: &mut dyn Gl| {
        let t = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, t);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::GENERATE_MIPMAP, 1);
        let data: Vec<u8> = (0..8 * 8 * 4u32).flat_map(|i| ((i * 977 + 31) as u16).to_ne_bytes()).collect();
        g.tex_image_2d(gl::TEXTURE_2D, 0, RGBA16 as i32, 8, 8, 0, gl::RGBA, gl::UNSIGNED_SHORT, Some(&data));
        let levels: Vec<Vec<u8>> =
            (1..3).map(|l| g.get_tex_image(gl::TEXTURE_2D, l, gl::RGBA, gl::UNSIGNED_SHORT, 0)).collect();
        (levels, g.get_error())
    };
    let (mut ctx, log) = validated_context(16, 16);
    let (ours, our_error) = run(&mut ctx);
    teardown(ctx, &log);
    let (theirs, their_error) = run(&mut ref_gl(16, 16));
    assert_eq!(our_error, their_error, "errors");
    let shorts = |b: &[u8]| b.chunks_exact(2).map(|c| u16::from_ne_bytes([c[0], c[1]])).collect::<Vec<_>>();
    for (l, (o, t)) in ours.iter().zip(&theirs).enumerate() {
        let (o, t) = (shorts(o), shorts(t));
        assert_eq!(o.len(), t.len(), "level {} size", l + 1);
        let worst = o.iter().zip(&t).map(|(a, b)| a.abs_diff(*b)).max().unwrap_or(0);
        assert!(worst <= 16, "level {}: differs by {worst} of 65535: {o:?} vs {t:?}", l + 1);
    }
}
