//! 16-bit colour textures as framebuffer-object colour buffers against real GL
//! (llvmpipe): RGBA16, RGB16, RGBA12, RGB12, the 16- and 12-bit ALPHA, LUMINANCE and
//! LUMINANCE_ALPHA formats, R16 and RG16 are complete,
//! rendered, blended and cleared at 16 bits (clear colours quantised at 16 bits, colour
//! masks and scissors kept), and read back at 16 bits: glReadPixels as UNSIGNED_SHORT,
//! FLOAT and UNSIGNED_BYTE (LUMINANCE(_ALPHA) and with pixel transfers at five types),
//! glCopyTexImage2D / glCopyTexSubImage2D into 16- and 8-bit textures, glBlitFramebuffer
//! from and into them, glGetTexImage afterwards; glDrawPixels writes its fragments at 16
//! bits.
//! INTENSITY16/12, RGB10_A2 and RGB10 are FRAMEBUFFER_UNSUPPORTED on ffvk (complete on
//! llvmpipe; GL allows the answer).
//!
//! Every read-back is compared bit for bit with llvmpipe's (clears, gradients, blends,
//! masked draws, copies, glDrawPixels of UNSIGNED_SHORT and FLOAT data): lavapipe and
//! llvmpipe round the same; a scene that magnifies the low bits is judged at the project
//! bar besides.

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const RGBA16: GLenum = 0x805B;
const RGB16: GLenum = 0x8054;
const RGBA12: GLenum = 0x805A;
const RGB12: GLenum = 0x8053;
const ALPHA16: GLenum = 0x803E;
const ALPHA12: GLenum = 0x803D;
const R16: GLenum = 0x822A;
const RG16: GLenum = 0x822C;
const RGB10_A2: GLenum = 0x8059;
const RGB10: GLenum = 0x8052;
const LUMINANCE16: GLenum = 0x8042;
const LUMINANCE12: GLenum = 0x8041;
const LUMINANCE16_ALPHA16: GLenum = 0x8048;
const LUMINANCE12_ALPHA12: GLenum = 0x8047;
const INTENSITY16: GLenum = 0x804D;
const INTENSITY12: GLenum = 0x804C;
const RED: GLenum = 0x1903;
const RG: GLenum = 0x8227;

/// The formats rendered at 16 bits.
const RENDERED: [GLenum; 12] = [
    RGBA16,
    RGB16,
    RGBA12,
    RGB12,
    ALPHA16,
    ALPHA12,
    R16,
    RG16,
    LUMINANCE16,
    LUMINANCE12,
    LUMINANCE16_ALPHA16,
    LUMINANCE12_ALPHA12,
];
/// The formats ffvk keeps FRAMEBUFFER_UNSUPPORTED.
const UNSUPPORTED: [GLenum; 4] = [INTENSITY16, INTENSITY12, RGB10_A2, RGB10];

const S: i32 = 16;

fn shorts(b: &[u8]) -> Vec<u16> {
    b.chunks_exact(2).map(|c| u16::from_ne_bytes([c[0], c[1]])).collect()
}

/// A framebuffer object whose colour buffer is a fresh `w`×`h` texture of `internal`
/// (initialised from zero shorts), bound; returns (framebuffer, texture).
fn fbo_with(g: &mut dyn Gl, internal: GLenum, w: i32, h: i32) -> (u32, u32) {
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    let zeros = vec![0u8; (w * h * 8) as usize];
    g.tex_image_2d(gl::TEXTURE_2D, 0, internal as i32, w, h, 0, gl::RGBA, gl::UNSIGNED_SHORT, Some(&zeros));
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
    let fb = g.gen_framebuffers(1)[0];
    g.bind_framebuffer(gl::FRAMEBUFFER, fb);
    g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, t, 0);
    g.viewport(0, 0, w, h);
    (fb, t)
}

/// Reads the bound framebuffer's colour in several formats and types, then the texture.
fn read_all(g: &mut dyn Gl, t: u32, out: &mut Vec<Vec<u8>>) {
    g.pixel_store_i(gl::PACK_ALIGNMENT, 1);
    for (format, ty) in [
        (gl::RGBA, gl::UNSIGNED_SHORT),
        (gl::RGBA, gl::FLOAT),
        (gl::RGBA, gl::UNSIGNED_BYTE),
        (gl::RGB, gl::UNSIGNED_SHORT),
        (gl::BGRA, gl::UNSIGNED_SHORT),
        (RED, gl::UNSIGNED_SHORT),
        (gl::ALPHA, gl::FLOAT),
        (RG, gl::UNSIGNED_BYTE),
    ] {
        out.push(g.read_pixels(0, 0, S, S, format, ty));
    }
    // A rectangle reaching past the framebuffer, with skips.
    g.pixel_store_i(gl::PACK_SKIP_PIXELS, 1);
    g.pixel_store_i(gl::PACK_ROW_LENGTH, 9);
    let mut v = g.read_pixels(S - 5, 2, 7, 3, gl::RGBA, gl::UNSIGNED_SHORT);
    // The packed bytes (ffvk-ref sizes the client buffer in whole rows of ROW_LENGTH).
    v.truncate(8 + 2 * 9 * 8 + 7 * 8);
    out.push(v);
    g.pixel_store_i(gl::PACK_SKIP_PIXELS, 0);
    g.pixel_store_i(gl::PACK_ROW_LENGTH, 0);
    g.bind_texture(gl::TEXTURE_2D, t);
    out.push(g.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_SHORT, 0));
    out.push(vec![g.get_error() as u8]);
}

fn same_as_llvmpipe(what: &str, run: &dyn Fn(&mut dyn Gl) -> Vec<Vec<u8>>) {
    let (mut ctx, log) = validated_context(S as u32, S as u32);
    let ours = run(&mut ctx);
    teardown(ctx, &log);
    let theirs = run(&mut ref_gl(S as u32, S as u32));
    assert_eq!(ours.len(), theirs.len(), "{what}: number of results");
    let bad: Vec<String> = ours
        .iter()
        .zip(&theirs)
        .enumerate()
        .filter(|(_, (o, t))| o != t)
        .map(|(i, (o, t))| {
            format!("result {i} ({} vs {} bytes):\n  ffvk     {o:?}\n  llvmpipe {t:?}", o.len(), t.len())
        })
        .collect();
    assert!(bad.is_empty(), "{what}: {} results differ from llvmpipe's:\n{}", bad.len(), bad.join("\n"));
}

/// Statuses, GL_RED_BITS…ALPHA_BITS and errors of every rendered format, as llvmpipe's.
#[test]
fn sixteen_bit_colour_attachments_are_complete_as_on_llvmpipe() {
    let run = |g: &mut dyn Gl| {
        let mut out = Vec::new();
        for f in RENDERED {
            let (fb, t) = fbo_with(g, f, 8, 8);
            out.push(vec![g.check_framebuffer_status(gl::FRAMEBUFFER) as i32]);
            let bits = [gl::RED_BITS, gl::GREEN_BITS, gl::BLUE_BITS, gl::ALPHA_BITS];
            out.push(bits.iter().flat_map(|&p| g.get_integer_v(p)).collect());
            out.push(vec![g.get_error() as i32]);
            g.bind_framebuffer(gl::FRAMEBUFFER, 0);
            g.delete_framebuffers(&[fb]);
            g.delete_textures(&[t]);
        }
        out
    };
    let (mut ctx, log) = validated_context(16, 16);
    let ours = run(&mut ctx);
    teardown(ctx, &log);
    assert_eq!(ours, run(&mut ref_gl(16, 16)), "statuses, bits and errors (ffvk vs llvmpipe)");
}

/// INTENSITY (its texels keep I in alpha, which blending must read as the fragment's) and
/// the 10/10/10/2 formats (ffvk would round at 16 bits where llvmpipe rounds at 10) are
/// FRAMEBUFFER_UNSUPPORTED (a draw records INVALID_FRAMEBUFFER_OPERATION); llvmpipe calls
/// them complete.
#[test]
fn intensity_and_ten_bit_attachments_are_unsupported() {
    let (mut ctx, log) = validated_context(16, 16);
    let mut reference = ref_gl(16, 16);
    for f in UNSUPPORTED {
        let (_, _) = fbo_with(&mut ctx, f, 8, 8);
        assert_eq!(ctx.check_framebuffer_status(gl::FRAMEBUFFER), gl::FRAMEBUFFER_UNSUPPORTED, "{f:#x} on ffvk");
        ctx.clear(gl::COLOR_BUFFER_BIT);
        assert_eq!(ctx.get_error(), gl::INVALID_FRAMEBUFFER_OPERATION, "{f:#x}: clear");
        ctx.bind_framebuffer(gl::FRAMEBUFFER, 0);
        let (_, _) = fbo_with(&mut reference, f, 8, 8);
        assert_eq!(reference.check_framebuffer_status(gl::FRAMEBUFFER), gl::FRAMEBUFFER_COMPLETE, "{f:#x} on llvmpipe");
        reference.bind_framebuffer(gl::FRAMEBUFFER, 0);
    }
    teardown(ctx, &log);
}

/// Clears at 16 bits (a colour whose low bits an 8-bit buffer would lose), a colour-masked
/// clear and a scissored clear, read back in several formats and types, bit for bit.
#[test]
fn clears_read_back_as_llvmpipes() {
    same_as_llvmpipe("clears", &|g| {
        let mut out = Vec::new();
        for f in RENDERED {
            let (_, t) = fbo_with(g, f, S, S);
            g.clear_color(0.123_456, 0.654_321, 0.333_3, 0.777_7);
            g.clear(gl::COLOR_BUFFER_BIT);
            g.color_mask(false, true, false, true);
            g.clear_color(0.9, 0.000_1, 0.9, 0.000_2);
            g.clear(gl::COLOR_BUFFER_BIT);
            g.color_mask(true, true, true, true);
            g.enable(gl::SCISSOR_TEST);
            g.scissor(3, 4, 5, 6);
            g.clear_color(0.500_01, 0.25, 0.999_99, 0.1);
            g.clear(gl::COLOR_BUFFER_BIT);
            g.disable(gl::SCISSOR_TEST);
            read_all(g, t, &mut out);
            // A copy shows every channel the texels keep (LUMINANCE's replicas too).
            let copy = g.gen_textures(1)[0];
            g.bind_texture(gl::TEXTURE_2D, copy);
            g.copy_tex_image_2d(gl::TEXTURE_2D, 0, RGBA16, 0, 0, S, S, 0);
            out.push(g.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_SHORT, 0));
            g.bind_framebuffer(gl::FRAMEBUFFER, 0);
        }
        out
    });
}

/// A horizontal gradient over 1/64 of the range (an 8-bit target has 4 steps in it,
/// 16 bits 1024) under a blend whose result rounds differently at 8 and 16 bits, drawn
/// into each rendered format; read back as UNSIGNED_SHORT. Returns the values of each.
fn gradient_values(g: &mut dyn Gl, internal: GLenum) -> Vec<u16> {
    let (_, _) = fbo_with(g, internal, 64, 4);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.ortho(0.0, 64.0, 0.0, 4.0, -1.0, 1.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.clear_color(0.3, 0.2, 0.1, 0.6);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.shade_model(gl::SMOOTH);
    g.begin(gl::QUADS);
    for (x, y) in [(0.0, 0.0), (64.0, 0.0), (64.0, 2.0), (0.0, 2.0)] {
        let c = x / 64.0 / 64.0;
        g.color4f(c, 0.5 + c, 1.0 - c, 0.4 + c);
        g.vertex2f(x, y);
    }
    g.end();
    // The top half blended: 0.37 of a colour an 8-bit target cannot hold.
    g.enable(gl::BLEND);
    g.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
    g.color4f(0.001_3, 0.500_7, 0.250_3, 0.37);
    window_quad(g, 0.0, 2.0, 64.0, 4.0);
    // The destination's alpha (1 where the format has none) scales a colour-masked quad.
    g.blend_func(gl::DST_ALPHA, gl::ONE_MINUS_DST_ALPHA);
    g.color_mask(true, false, true, false);
    g.color4f(0.000_9, 0.7, 0.003_1, 0.1);
    window_quad(g, 40.0, 1.0, 64.0, 3.0);
    g.color_mask(true, true, true, true);
    g.disable(gl::BLEND);
    g.pixel_store_i(gl::PACK_ALIGNMENT, 1);
    let v = shorts(&g.read_pixels(0, 0, 64, 4, gl::RGBA, gl::UNSIGNED_SHORT));
    g.bind_framebuffer(gl::FRAMEBUFFER, 0);
    v
}

/// Rendered gradients, blends (with the source's and the destination's alpha) and a
/// colour-masked draw at 16 bits: llvmpipe's values bit for bit, with many more distinct
/// values than an 8-bit target holds.
#[test]
fn gradients_and_blends_render_at_sixteen_bits() {
    let (mut ctx, log) = validated_context(16, 16);
    let mut reference = ref_gl(16, 16);
    for f in RENDERED {
        let ours = gradient_values(&mut ctx, f);
        let theirs = gradient_values(&mut reference, f);
        assert_eq!(ours.len(), theirs.len(), "{f:#x}: size");
        let worst = ours.iter().zip(&theirs).map(|(a, b)| a.abs_diff(*b)).max().unwrap_or(0);
        let at = ours.iter().zip(&theirs).position(|(a, b)| a.abs_diff(*b) == worst).unwrap_or(0);
        println!("{f:#x}: worst difference {worst} of 65535 at component {at}");
        assert_eq!(worst, 0, "{f:#x}: differs by {worst} of 65535 at component {at}");
        if f == RGBA16 {
            let red: std::collections::BTreeSet<u16> = ours.chunks_exact(4).take(64).map(|p| p[0]).collect();
            assert!(red.len() >= 60, "the gradient has {} distinct 16-bit values (8 bits: 5)", red.len());
        }
    }
    assert_eq!(ctx.get_error(), reference.get_error(), "errors");
    teardown(ctx, &log);
}

/// The scene of `gradients_and_blends_render_at_sixteen_bits` drawn into an RGBA16 (or,
/// the control, RGBA8) framebuffer object, then shown through two COMBINE units that
/// scale the texture by 16 (its low bits show) — judged at the project bar.
fn shown_scene(internal: GLenum) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        let t = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, t);
        g.tex_image_2d(gl::TEXTURE_2D, 0, internal as i32, 64, 4, 0, gl::RGBA, gl::UNSIGNED_SHORT, None);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
        let fb = g.gen_framebuffers(1)[0];
        g.bind_framebuffer(gl::FRAMEBUFFER, fb);
        g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, t, 0);
        g.viewport(0, 0, 64, 4);
        ortho_window(g, 64, 4);
        g.clear_color(0.0, 0.0, 0.0, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        g.begin(gl::QUAD_STRIP);
        for (x, c) in [(0.0, 0.0), (64.0, 1.0 / 16.0)] {
            g.color4f(c, 1.0 / 16.0 - c, c * 0.5, 1.0);
            g.vertex2f(x, 0.0);
            g.vertex2f(x, 4.0);
        }
        g.end();
        g.bind_framebuffer(gl::FRAMEBUFFER, 0);
        ortho_window(g, 64, 32);
        g.clear_color(0.2, 0.1, 0.3, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        for unit in 0..2 {
            g.active_texture(gl::TEXTURE0 + unit);
            g.bind_texture(gl::TEXTURE_2D, t);
            g.enable(gl::TEXTURE_2D);
            g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::COMBINE as i32);
            g.tex_env_i(gl::TEXTURE_ENV, gl::COMBINE_RGB, gl::ADD as i32);
            let src = if unit == 0 { gl::TEXTURE } else { gl::PREVIOUS };
            g.tex_env_i(gl::TEXTURE_ENV, gl::SOURCE0_RGB, src as i32);
            g.tex_env_i(gl::TEXTURE_ENV, gl::SOURCE1_RGB, src as i32);
            g.tex_env_f(gl::TEXTURE_ENV, gl::RGB_SCALE, if unit == 0 { 4.0 } else { 2.0 });
        }
        window_quad(g, 0.0, 0.0, 64.0, 32.0);
    }
}

#[test]
fn a_sixteen_bit_framebuffer_object_shows_its_low_bits_as_llvmpipe() {
    judge("fbo16_gradient", 64, 32, Tolerance::DEFAULT, &shown_scene(RGBA16), &shown_scene(gl::RGBA8));
}

/// Copies out of a 16-bit framebuffer object: glCopyTexImage2D into RGBA16 and RGBA8
/// textures, glCopyTexSubImage2D into a part of each, read with glGetTexImage.
#[test]
fn copies_from_a_sixteen_bit_framebuffer_are_llvmpipes() {
    same_as_llvmpipe("copies", &|g| {
        let mut out = Vec::new();
        for src in [RGBA16, RGB16, RG16, ALPHA16, LUMINANCE16, LUMINANCE16_ALPHA16] {
            let (_, _) = fbo_with(g, src, S, S);
            g.clear_color(0.123_456, 0.654_321, 0.333_3, 0.777_7);
            g.clear(gl::COLOR_BUFFER_BIT);
            g.enable(gl::SCISSOR_TEST);
            g.scissor(2, 2, 4, 4);
            g.clear_color(0.000_7, 0.999_3, 0.5, 0.002);
            g.clear(gl::COLOR_BUFFER_BIT);
            g.disable(gl::SCISSOR_TEST);
            let dst = g.gen_textures(2);
            for (&t, internal) in dst.iter().zip([RGBA16, gl::RGBA8]) {
                g.bind_texture(gl::TEXTURE_2D, t);
                g.copy_tex_image_2d(gl::TEXTURE_2D, 0, internal, 1, 1, 8, 8, 0);
                out.push(g.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_SHORT, 0));
                g.copy_tex_sub_image_2d(gl::TEXTURE_2D, 0, 4, 4, 0, 0, 4, 4);
                out.push(g.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_SHORT, 0));
            }
            out.push(vec![g.get_error() as u8]);
            g.bind_framebuffer(gl::FRAMEBUFFER, 0);
        }
        out
    });
}

/// glDrawPixels of UNSIGNED_SHORT and FLOAT data into a 16-bit framebuffer object (plain,
/// and blended), and glAccum with it bound (no accumulation buffer: INVALID_OPERATION).
#[test]
fn draw_pixels_and_accum_with_a_sixteen_bit_framebuffer_are_llvmpipes() {
    same_as_llvmpipe("draw pixels", &|g| {
        let mut out = Vec::new();
        let (_, t) = fbo_with(g, RGBA16, S, S);
        ortho_window(g, S as u32, S as u32);
        g.clear_color(0.0, 0.0, 0.0, 0.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        let data: Vec<u8> = (0..8 * 8 * 4u32).flat_map(|i| ((i * 1021 + 77) as u16).to_ne_bytes()).collect();
        g.pixel_store_i(gl::UNPACK_ALIGNMENT, 1);
        g.raster_pos3f(1.0, 1.0, 0.0);
        g.draw_pixels(8, 8, gl::RGBA, gl::UNSIGNED_SHORT, &data);
        let floats: Vec<u8> = (0..4 * 4 * 4u32).flat_map(|i| (i as f32 / 63.0 * 0.01 + 0.3).to_ne_bytes()).collect();
        g.raster_pos3f(10.0, 10.0, 0.0);
        g.draw_pixels(4, 4, gl::RGBA, gl::FLOAT, &floats);
        g.enable(gl::BLEND);
        g.blend_func(gl::ONE, gl::ONE);
        g.raster_pos3f(3.0, 3.0, 0.0);
        g.draw_pixels(4, 4, gl::RGBA, gl::FLOAT, &floats);
        g.disable(gl::BLEND);
        read_all(g, t, &mut out);
        g.accum(gl::LOAD, 1.0);
        out.push(vec![g.get_error() as u8]);
        g.accum(gl::RETURN, 1.0);
        out.push(vec![g.get_error() as u8]);
        g.bind_framebuffer(gl::FRAMEBUFFER, 0);
        out
    });
}

/// One framebuffer object whose colour attachment changes between an 8-bit and a 16-bit
/// texture (ffvk has one colour attachment point): each draws in its own precision, the
/// statuses and values are llvmpipe's.
#[test]
fn attachments_of_both_widths_alternate_as_on_llvmpipe() {
    same_as_llvmpipe("alternating", &|g| {
        let mut out = Vec::new();
        let (fb, wide) = fbo_with(g, RGBA16, S, S);
        let narrow = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, narrow);
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA8 as i32, S, S, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
        g.bind_framebuffer(gl::FRAMEBUFFER, fb);
        ortho_window(g, S as u32, S as u32);
        for (i, t) in [wide, narrow, wide, narrow].into_iter().enumerate() {
            g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, t, 0);
            out.push(vec![g.check_framebuffer_status(gl::FRAMEBUFFER) as u8]);
            if i < 2 {
                g.clear_color(0.123_456, 0.654_321, 0.333_3, 0.777_7);
                g.clear(gl::COLOR_BUFFER_BIT);
            }
            g.enable(gl::BLEND);
            g.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
            g.color4f(0.001_3 * i as f32, 0.500_7, 0.250_3, 0.37);
            window_quad(g, i as f32 * 3.0, 0.0, i as f32 * 3.0 + 5.0, 9.0);
            g.disable(gl::BLEND);
            g.pixel_store_i(gl::PACK_ALIGNMENT, 1);
            out.push(g.read_pixels(0, 0, S, S, gl::RGBA, gl::UNSIGNED_SHORT));
        }
        out.push(vec![g.get_error() as u8]);
        g.bind_framebuffer(gl::FRAMEBUFFER, 0);
        out
    });
}

/// glBlitFramebuffer between a 16-bit framebuffer object and the window, both ways, the
/// 16-bit one LUMINANCE_ALPHA and RGB16.
#[test]
fn blits_with_a_sixteen_bit_framebuffer_are_llvmpipes() {
    same_as_llvmpipe("blits", &|g| {
        let mut out = Vec::new();
        for f in [RGB16, LUMINANCE16_ALPHA16] {
            g.bind_framebuffer(gl::FRAMEBUFFER, 0);
            g.clear_color(0.2, 0.4, 0.6, 0.8);
            g.clear(gl::COLOR_BUFFER_BIT);
            let (fb, t) = fbo_with(g, f, S, S);
            g.clear_color(0.9, 0.1, 0.5, 0.3);
            g.clear(gl::COLOR_BUFFER_BIT);
            g.bind_framebuffer(gl::READ_FRAMEBUFFER, 0);
            g.blit_framebuffer([0, 0, 8, 8], [4, 4, 12, 12], gl::COLOR_BUFFER_BIT, gl::NEAREST);
            g.bind_framebuffer(gl::READ_FRAMEBUFFER, fb);
            read_all(g, t, &mut out);
            g.bind_framebuffer(gl::READ_FRAMEBUFFER, fb);
            g.bind_framebuffer(gl::DRAW_FRAMEBUFFER, 0);
            g.blit_framebuffer([2, 2, 10, 10], [0, 0, 8, 8], gl::COLOR_BUFFER_BIT, gl::NEAREST);
            g.bind_framebuffer(gl::FRAMEBUFFER, 0);
            out.push(g.read_pixels(0, 0, S, S, gl::RGBA, gl::UNSIGNED_BYTE));
            out.push(vec![g.get_error() as u8]);
        }
        out
    });
}

/// Fills the bound 16-bit framebuffer object (S×S) with a gradient whose low bits an
/// 8-bit buffer loses, each channel different, and a blended quad over part of it.
fn fine_gradient(g: &mut dyn Gl) {
    ortho_window(g, S as u32, S as u32);
    g.clear_color(0.0, 0.0, 0.0, 0.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.shade_model(gl::SMOOTH);
    g.begin(gl::QUADS);
    for (x, y) in [(0.0, 0.0), (S as f32, 0.0), (S as f32, S as f32), (0.0, S as f32)] {
        let (u, v) = (x / S as f32 / 97.0, y / S as f32 / 61.0);
        g.color4f(0.2 + u, 0.31 + v, 0.4 + u + v, 0.5 - u);
        g.vertex2f(x, y);
    }
    g.end();
}

/// glReadPixels from 16-bit colour buffers of LUMINANCE and LUMINANCE_ALPHA (R + G + B,
/// through floats) and of every format with a pixel transfer (scale and bias, then colour
/// maps) at UNSIGNED_SHORT, FLOAT, UNSIGNED_INT and UNSIGNED_BYTE: llvmpipe's bytes.
#[test]
fn luminance_and_transferred_reads_keep_sixteen_bits() {
    same_as_llvmpipe("luminance and transfer reads", &|g| {
        let mut out = Vec::new();
        g.pixel_store_i(gl::PACK_ALIGNMENT, 1);
        let types = [gl::UNSIGNED_SHORT, gl::FLOAT, gl::UNSIGNED_INT, gl::UNSIGNED_BYTE, gl::INT];
        for f in [RGBA16, RGB16, LUMINANCE16, LUMINANCE16_ALPHA16, ALPHA16, RG16, R16] {
            let (fb, _) = fbo_with(g, f, S, S);
            fine_gradient(g);
            for ty in types {
                for format in [gl::LUMINANCE, gl::LUMINANCE_ALPHA] {
                    out.push(g.read_pixels(0, 0, S, S, format, ty));
                }
            }
            g.pixel_transfer_f(gl::RED_SCALE, 0.75);
            g.pixel_transfer_f(gl::GREEN_BIAS, 0.125);
            g.pixel_transfer_f(gl::ALPHA_SCALE, 1.5);
            for ty in types {
                for format in [gl::RGBA, gl::LUMINANCE_ALPHA, gl::RGB] {
                    out.push(g.read_pixels(0, 0, S, S, format, ty));
                }
            }
            // Maps of 256 entries (index: round(c × 255)) after the scale and bias.
            let ramp: Vec<f32> = (0..256).map(|i| (i as f32 / 255.0).powf(0.8)).collect();
            for map in [gl::PIXEL_MAP_R_TO_R, gl::PIXEL_MAP_G_TO_G, gl::PIXEL_MAP_B_TO_B, gl::PIXEL_MAP_A_TO_A] {
                g.pixel_map_fv(map, ramp.len() as i32, &ramp);
            }
            g.pixel_transfer_f(gl::MAP_COLOR, 1.0);
            for ty in [gl::UNSIGNED_SHORT, gl::FLOAT] {
                out.push(g.read_pixels(0, 0, S, S, gl::RGBA, ty));
            }
            g.pixel_transfer_f(gl::MAP_COLOR, 0.0);
            g.pixel_transfer_f(gl::RED_SCALE, 1.0);
            g.pixel_transfer_f(gl::GREEN_BIAS, 0.0);
            g.pixel_transfer_f(gl::ALPHA_SCALE, 1.0);
            out.push(vec![g.get_error() as u8]);
            g.bind_framebuffer(gl::FRAMEBUFFER, 0);
            g.delete_framebuffers(&[fb]);
        }
        out
    });
}

/// glBlitFramebuffer between two 16-bit framebuffer objects (NEAREST, moved and scaled),
/// from the window into one and from one into the window, scissored: every read-back
/// llvmpipe's at UNSIGNED_SHORT. (A mirrored blit picks the neighbouring source column
/// at a few pixels on llvmpipe: its blit quad's coordinates; left out.)
#[test]
fn blits_keep_sixteen_bits() {
    same_as_llvmpipe("16-bit blits", &|g| {
        let mut out = Vec::new();
        g.pixel_store_i(gl::PACK_ALIGNMENT, 1);
        for (from, to) in [(RGBA16, RGBA16), (RGBA16, RGB16), (LUMINANCE16_ALPHA16, RGBA16), (RGBA16, LUMINANCE16)] {
            let (src, _) = fbo_with(g, from, S, S);
            fine_gradient(g);
            let (dst, t) = fbo_with(g, to, S, S);
            g.clear_color(0.1, 0.2, 0.3, 0.4);
            g.clear(gl::COLOR_BUFFER_BIT);
            g.bind_framebuffer(gl::READ_FRAMEBUFFER, src);
            g.blit_framebuffer([0, 0, 8, 8], [8, 0, 16, 8], gl::COLOR_BUFFER_BIT, gl::NEAREST);
            g.blit_framebuffer([3, 1, 11, 9], [0, 8, 8, 16], gl::COLOR_BUFFER_BIT, gl::NEAREST);
            g.blit_framebuffer([2, 3, 6, 7], [0, 0, 8, 8], gl::COLOR_BUFFER_BIT, gl::NEAREST);
            g.enable(gl::SCISSOR_TEST);
            g.scissor(9, 9, 5, 5);
            g.blit_framebuffer([0, 0, 16, 16], [8, 8, 16, 16], gl::COLOR_BUFFER_BIT, gl::NEAREST);
            g.disable(gl::SCISSOR_TEST);
            g.bind_framebuffer(gl::READ_FRAMEBUFFER, dst);
            out.push(g.read_pixels(0, 0, S, S, gl::RGBA, gl::UNSIGNED_SHORT));
            g.bind_texture(gl::TEXTURE_2D, t);
            out.push(g.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_SHORT, 0));
            // From the window (8 bits) into the 16-bit one, and back out.
            g.bind_framebuffer(gl::FRAMEBUFFER, 0);
            g.clear_color(0.2, 0.4, 0.6, 0.8);
            g.clear(gl::COLOR_BUFFER_BIT);
            g.bind_framebuffer(gl::DRAW_FRAMEBUFFER, dst);
            g.blit_framebuffer([0, 0, 4, 4], [12, 0, 16, 4], gl::COLOR_BUFFER_BIT, gl::NEAREST);
            g.bind_framebuffer(gl::READ_FRAMEBUFFER, dst);
            out.push(g.read_pixels(0, 0, S, S, gl::RGBA, gl::UNSIGNED_SHORT));
            g.bind_framebuffer(gl::READ_FRAMEBUFFER, src);
            g.bind_framebuffer(gl::DRAW_FRAMEBUFFER, 0);
            g.blit_framebuffer([0, 0, 16, 16], [0, 0, 16, 16], gl::COLOR_BUFFER_BIT, gl::NEAREST);
            g.bind_framebuffer(gl::FRAMEBUFFER, 0);
            out.push(g.read_pixels(0, 0, S, S, gl::RGBA, gl::UNSIGNED_BYTE));
            out.push(vec![g.get_error() as u8]);
        }
        out
    });
}

/// A LINEAR magnifying blit between 16-bit framebuffer objects: close to llvmpipe's (its
/// filter weights are fixed point, ffvk's floats) and finer than an 8-bit blit could be.
#[test]
fn linear_blits_filter_at_sixteen_bits() {
    let run = |g: &mut dyn Gl| {
        let (src, _) = fbo_with(g, RGBA16, S, S);
        fine_gradient(g);
        let (dst, _) = fbo_with(g, RGBA16, S, S);
        g.bind_framebuffer(gl::READ_FRAMEBUFFER, src);
        g.blit_framebuffer([2, 2, 6, 6], [0, 0, 16, 16], gl::COLOR_BUFFER_BIT, gl::LINEAR);
        g.bind_framebuffer(gl::READ_FRAMEBUFFER, dst);
        g.pixel_store_i(gl::PACK_ALIGNMENT, 1);
        let v = shorts(&g.read_pixels(0, 0, S, S, gl::RGBA, gl::UNSIGNED_SHORT));
        g.bind_framebuffer(gl::FRAMEBUFFER, 0);
        (v, g.get_error())
    };
    let (mut ctx, log) = validated_context(S as u32, S as u32);
    let (ours, e) = run(&mut ctx);
    teardown(ctx, &log);
    let (theirs, e_ref) = run(&mut ref_gl(S as u32, S as u32));
    assert_eq!((ours.len(), e), (theirs.len(), e_ref), "sizes and errors");
    let worst = ours.iter().zip(&theirs).map(|(a, b)| a.abs_diff(*b)).max().unwrap_or(0);
    println!("linear blit: worst difference {worst} of 65535");
    assert!(worst <= 64, "the linear blit differs from llvmpipe's by {worst} of 65535");
}
