//! GL 2.1's sRGB internal formats (SRGB8, SRGB8_ALPHA8, SLUMINANCE8, SLUMINANCE8_ALPHA8,
//! their unsized and COMPRESSED_* forms) against real GL (llvmpipe): uploads, sub-images,
//! framebuffer copies, glGetTexImage (bytes as stored: GL 2.1 converts nothing going in or
//! out), glGetTexLevelParameter, proxies, rendering into an attached sRGB texture, and
//! sampling (decoded to linear before filtering: NEAREST, LINEAR and GENERATE_MIPMAP chains,
//! in 1D, 2D, 3D and cube maps; texture environments see linear values).

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const SRGB: GLenum = 0x8C40;
const SRGB8: GLenum = 0x8C41;
const SRGB_ALPHA: GLenum = 0x8C42;
const SRGB8_ALPHA8: GLenum = 0x8C43;
const SLUMINANCE_ALPHA: GLenum = 0x8C44;
const SLUMINANCE8_ALPHA8: GLenum = 0x8C45;
const SLUMINANCE: GLenum = 0x8C46;
const SLUMINANCE8: GLenum = 0x8C47;
const COMPRESSED_SRGB: GLenum = 0x8C48;
const COMPRESSED_SRGB_ALPHA: GLenum = 0x8C49;
const COMPRESSED_SLUMINANCE: GLenum = 0x8C4A;
const COMPRESSED_SLUMINANCE_ALPHA: GLenum = 0x8C4B;
const GENERATE_MIPMAP: GLenum = 0x8191;

const FORMATS: [(&str, GLenum); 12] = [
    ("SRGB", SRGB),
    ("SRGB8", SRGB8),
    ("SRGB_ALPHA", SRGB_ALPHA),
    ("SRGB8_ALPHA8", SRGB8_ALPHA8),
    ("SLUMINANCE_ALPHA", SLUMINANCE_ALPHA),
    ("SLUMINANCE8_ALPHA8", SLUMINANCE8_ALPHA8),
    ("SLUMINANCE", SLUMINANCE),
    ("SLUMINANCE8", SLUMINANCE8),
    ("COMPRESSED_SRGB", COMPRESSED_SRGB),
    ("COMPRESSED_SRGB_ALPHA", COMPRESSED_SRGB_ALPHA),
    ("COMPRESSED_SLUMINANCE", COMPRESSED_SLUMINANCE),
    ("COMPRESSED_SLUMINANCE_ALPHA", COMPRESSED_SLUMINANCE_ALPHA),
];

/// A 4×4 RGBA image of distinct colours with varying alpha.
fn pattern() -> Vec<u8> {
    let mut data = Vec::new();
    for y in 0..4u8 {
        for x in 0..4u8 {
            data.extend_from_slice(&[20 + x * 60, 10 + y * 75, 230 - x * 20 - y * 40, 40 + x * 50 + y * 10]);
        }
    }
    data
}

const LEVEL_PARAMS: [GLenum; 9] = [
    gl::TEXTURE_INTERNAL_FORMAT,
    gl::TEXTURE_RED_SIZE,
    gl::TEXTURE_GREEN_SIZE,
    gl::TEXTURE_BLUE_SIZE,
    gl::TEXTURE_ALPHA_SIZE,
    gl::TEXTURE_LUMINANCE_SIZE,
    gl::TEXTURE_INTENSITY_SIZE,
    gl::TEXTURE_COMPRESSED,
    gl::TEXTURE_WIDTH,
];

fn level_params(g: &mut dyn Gl, target: GLenum) -> Vec<i32> {
    LEVEL_PARAMS.iter().map(|&p| g.get_tex_level_parameter_i(target, 0, p)).collect()
}

/// Per format of `formats`: level parameters, glGetTexImage as RGBA, LUMINANCE_ALPHA and
/// FLOAT after an upload, a sub-image, a framebuffer copy and a sub-image copy; the proxy's
/// parameters; errors.
fn image_run(g: &mut dyn Gl, formats: &[(&str, GLenum)]) -> Vec<String> {
    let mut out = Vec::new();
    ortho_window(g, 16, 16);
    g.clear_color(0.8, 0.3, 0.55, 0.4);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.raster_pos3f(0.0, 0.0, 0.0);
    g.draw_pixels(4, 4, gl::RGBA, gl::UNSIGNED_BYTE, &pattern());
    for &(name, f) in formats {
        let tex = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, tex);
        g.tex_image_2d(gl::TEXTURE_2D, 0, f as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&pattern()));
        out.push(format!("{name}: params {:?}", level_params(g, gl::TEXTURE_2D)));
        out.push(format!("{name}: rgba {:?}", g.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, 0)));
        let la = g.get_tex_image(gl::TEXTURE_2D, 0, gl::LUMINANCE_ALPHA, gl::UNSIGNED_BYTE, 0);
        out.push(format!("{name}: la {la:?}"));
        let floats = g.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::FLOAT, 0);
        out.push(format!("{name}: float bytes {:?}", &floats[..floats.len().min(32)]));
        // Two rows of two RGB texels, each row padded to UNPACK_ALIGNMENT (4).
        let sub = [200u8, 100, 50, 7, 9, 11, 0, 0, 50, 7, 9, 11, 0, 0, 0, 0];
        g.tex_sub_image_2d(gl::TEXTURE_2D, 0, 1, 1, 2, 2, gl::RGB, gl::UNSIGNED_BYTE, &sub);
        out.push(format!("{name}: sub {:?}", g.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, 0)));
        g.copy_tex_image_2d(gl::TEXTURE_2D, 0, f, 0, 0, 4, 4, 0);
        out.push(format!("{name}: copy params {:?}", level_params(g, gl::TEXTURE_2D)));
        out.push(format!("{name}: copy {:?}", g.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, 0)));
        g.copy_tex_sub_image_2d(gl::TEXTURE_2D, 0, 2, 0, 6, 6, 2, 2);
        out.push(format!("{name}: copy sub {:?}", g.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, 0)));
        g.tex_image_2d(gl::PROXY_TEXTURE_2D, 0, f as i32, 64, 64, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
        out.push(format!("{name}: proxy {:?}", level_params(g, gl::PROXY_TEXTURE_2D)));
        out.push(format!("{name}: error 0x{:04x}", g.get_error()));
        g.delete_textures(&[tex]);
    }
    out
}

fn same_as_llvmpipe(run: impl Fn(&mut dyn Gl) -> Vec<String>) {
    let (mut ctx, log) = validated_context(16, 16);
    let ours = run(&mut ctx);
    teardown(ctx, &log);
    let mut r = ref_gl(16, 16);
    let theirs = run(&mut r);
    let bad: Vec<String> =
        ours.iter().zip(&theirs).filter(|(o, t)| o != t).map(|(o, t)| format!("ffvk {o}\n  llvmpipe {t}")).collect();
    assert!(bad.is_empty(), "{} differ:\n{}", bad.len(), bad.join("\n"));
    assert_eq!(ours.len(), theirs.len());
}

#[test]
fn images_copies_and_queries_match_llvmpipe() {
    // COMPRESSED_SRGB(_ALPHA) are compressed by llvmpipe (S3TC) and not by ffvk: below.
    same_as_llvmpipe(|g| image_run(g, &FORMATS[..8]));
    same_as_llvmpipe(|g| image_run(g, &FORMATS[10..]));
}

/// COMPRESSED_SRGB and COMPRESSED_SRGB_ALPHA are stored uncompressed, as ffvk stores
/// COMPRESSED_RGB(A) (GL allows it; llvmpipe compresses them with S3TC DXT1/DXT3, so its
/// read-backs are lossy): the level reports the requested format, 8 bits a component, not
/// compressed, and reads back exactly what was uploaded (alpha 1 for COMPRESSED_SRGB).
/// GL_EXT_texture_sRGB is listed, as by llvmpipe's GL 2.1 context (whose sRGB formats
/// ffvk now implements; its S3TC forms only come with EXT_texture_compression_s3tc,
/// which neither ffvk nor this list advertises).
#[test]
fn ext_texture_srgb_is_listed_as_by_llvmpipe() {
    let mut ours = ffvk_gl::GlContext::new(ffvk_gl::NullBackend);
    assert!(ref_gl(4, 4).get_string(gl::EXTENSIONS).unwrap_or_default().contains("GL_EXT_texture_sRGB"));
    assert!(ours.get_string(gl::EXTENSIONS).unwrap_or_default().contains("GL_EXT_texture_sRGB"));
}

#[test]
fn generic_compressed_srgb_formats_are_stored_uncompressed() {
    let (mut g, log) = validated_context(16, 16);
    for (f, alpha) in [(COMPRESSED_SRGB, false), (COMPRESSED_SRGB_ALPHA, true)] {
        let tex = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, tex);
        g.tex_image_2d(gl::TEXTURE_2D, 0, f as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&pattern()));
        let a = if alpha { 8 } else { 0 };
        assert_eq!(level_params(&mut g, gl::TEXTURE_2D), [f as i32, 8, 8, 8, a, 0, 0, 0, 4]);
        let want: Vec<u8> =
            pattern().chunks(4).flat_map(|p| [p[0], p[1], p[2], if alpha { p[3] } else { 255 }]).collect();
        assert_eq!(g.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, 0), want);
        assert_eq!(g.get_error(), gl::NO_ERROR);
    }
    teardown(g, &log);
}

/// Per format: an attached sRGB texture's completeness, its bytes after a clear and after a
/// drawn quad (GL 2.1: written without encoding), read with glReadPixels and glGetTexImage.
fn attach_run(g: &mut dyn Gl) -> Vec<String> {
    let mut out = Vec::new();
    let formats = [
        ("SRGB8", SRGB8),
        ("SRGB8_ALPHA8", SRGB8_ALPHA8),
        ("SLUMINANCE8", SLUMINANCE8),
        ("SLUMINANCE8_ALPHA8", SLUMINANCE8_ALPHA8),
    ];
    for (name, f) in formats {
        let tex = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, tex);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        g.tex_image_2d(gl::TEXTURE_2D, 0, f as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&pattern()));
        let fb = g.gen_framebuffers(1)[0];
        g.bind_framebuffer(gl::FRAMEBUFFER, fb);
        g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, tex, 0);
        let status = g.check_framebuffer_status(gl::FRAMEBUFFER);
        out.push(format!("{name}: status 0x{status:04x}"));
        if status == gl::FRAMEBUFFER_COMPLETE {
            g.viewport(0, 0, 4, 4);
            ortho_window(g, 4, 4);
            g.clear_color(0.25, 0.5, 0.75, 0.625);
            g.clear(gl::COLOR_BUFFER_BIT);
            out.push(format!("{name}: cleared {:?}", g.read_pixels(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE)));
            g.color4f(0.1, 0.4, 0.9, 0.3);
            window_quad(g, 0.0, 0.0, 2.0, 4.0);
            out.push(format!("{name}: drawn {:?}", g.read_pixels(0, 0, 4, 1, gl::RGBA, gl::UNSIGNED_BYTE)));
            g.bind_framebuffer(gl::FRAMEBUFFER, 0);
            out.push(format!("{name}: tex {:?}", g.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, 0)));
        }
        out.push(format!("{name}: error 0x{:04x}", g.get_error()));
        g.bind_framebuffer(gl::FRAMEBUFFER, 0);
        g.delete_framebuffers(&[fb]);
        g.delete_textures(&[tex]);
    }
    out
}

#[test]
fn rendering_into_an_srgb_attachment_matches_llvmpipe() {
    same_as_llvmpipe(attach_run);
}

const Q: u32 = 32;
const W: u32 = Q * 6;
const H: u32 = Q * 4;

/// An 8×8 image with hard edges (a checker of bright and dark texels with a colour ramp),
/// where linear and sRGB averaging differ most.
fn checker() -> Vec<u8> {
    let mut data = Vec::new();
    for y in 0..8u32 {
        for x in 0..8u32 {
            let on = (x + y) % 2 == 0;
            let v = if on { 250 } else { 12 };
            data.extend_from_slice(&[
                v,
                (v as u32 * (x + 1) / 8) as u8,
                (255 - v as u32 * y / 8) as u8,
                (30 + x * 28) as u8,
            ]);
        }
    }
    data
}

fn draw_quad(g: &mut dyn Gl, col: u32, row: u32, repeat: f32) {
    let (x0, y0) = ((col * Q) as f32, (row * Q) as f32);
    g.begin(gl::QUADS);
    for (u, v) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        g.tex_coord2f(-0.2 + repeat * u, -0.1 + repeat * v);
        g.vertex2f(x0 + u * Q as f32, y0 + v * Q as f32);
    }
    g.end();
}

/// Rows: NEAREST magnified, LINEAR magnified, LINEAR_MIPMAP_LINEAR minified (GENERATE_MIPMAP),
/// and 1D / 3D / cube images and a border colour; columns: the four sized formats (and their unsized twins),
/// under MODULATE with blending. `formats` replaces the internal formats (the control's
/// linear ones).
fn sample_scene(formats: [GLenum; 6]) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        ortho_window(g, W, H);
        g.clear_color(0.2, 0.3, 0.25, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        g.enable(gl::BLEND);
        g.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
        g.color4f(0.9, 1.0, 0.8, 1.0);
        g.enable(gl::TEXTURE_2D);
        let t = g.gen_textures(6);
        for (col, &f) in formats.iter().enumerate() {
            g.bind_texture(gl::TEXTURE_2D, t[col]);
            g.tex_parameter_i(gl::TEXTURE_2D, GENERATE_MIPMAP, 1);
            g.tex_image_2d(gl::TEXTURE_2D, 0, f as i32, 8, 8, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&checker()));
            for (row, (min, mag, repeat)) in [
                (gl::NEAREST, gl::NEAREST, 1.4),
                (gl::LINEAR, gl::LINEAR, 1.4),
                (gl::LINEAR_MIPMAP_LINEAR, gl::LINEAR, 9.0),
            ]
            .into_iter()
            .enumerate()
            {
                g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, min as i32);
                g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, mag as i32);
                draw_quad(g, col as u32, row as u32, repeat);
            }
        }
        g.disable(gl::TEXTURE_2D);
        // Row 3: a 1D, a 3D and a cube-map image of the first and third formats, LINEAR.
        let more = g.gen_textures(3);
        let ramp: Vec<u8> = checker()[..32].to_vec();
        g.bind_texture(gl::TEXTURE_1D, more[0]);
        g.tex_parameter_i(gl::TEXTURE_1D, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
        g.tex_parameter_i(gl::TEXTURE_1D, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
        g.tex_image_1d(gl::TEXTURE_1D, 0, formats[1] as i32, 8, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&ramp));
        g.enable(gl::TEXTURE_1D);
        draw_quad(g, 0, 3, 1.4);
        g.disable(gl::TEXTURE_1D);
        g.bind_texture(gl::TEXTURE_3D, more[1]);
        g.tex_parameter_i(gl::TEXTURE_3D, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
        g.tex_parameter_i(gl::TEXTURE_3D, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
        g.tex_image_3d(gl::TEXTURE_3D, 0, formats[3] as i32, 4, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&checker()));
        g.enable(gl::TEXTURE_3D);
        g.tex_coord3f(0.0, 0.0, 0.4);
        let (x0, y0) = (Q as f32, (3 * Q) as f32);
        g.begin(gl::QUADS);
        for (u, v) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
            g.tex_coord3f(-0.2 + 1.4 * u, -0.1 + 1.4 * v, 0.4);
            g.vertex2f(x0 + u * Q as f32, y0 + v * Q as f32);
        }
        g.end();
        g.disable(gl::TEXTURE_3D);
        g.bind_texture(gl::TEXTURE_CUBE_MAP, more[2]);
        g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
        g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
        for face in 0..6 {
            g.tex_image_2d(
                gl::TEXTURE_CUBE_MAP_POSITIVE_X + face,
                0,
                formats[(face % 4) as usize] as i32,
                8,
                8,
                0,
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                Some(&checker()),
            );
        }
        g.enable(gl::TEXTURE_CUBE_MAP);
        let (x0, y0) = ((2 * Q) as f32, (3 * Q) as f32);
        g.begin(gl::QUADS);
        for (u, v) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
            g.tex_coord3f(1.0, -0.9 + 1.8 * v, -0.9 + 1.8 * u);
            g.vertex2f(x0 + u * Q as f32, y0 + v * Q as f32);
        }
        g.end();
        g.disable(gl::TEXTURE_CUBE_MAP);
        // Row 3, column 3: CLAMP_TO_BORDER with a border colour (linear: not decoded).
        g.enable(gl::TEXTURE_2D);
        g.bind_texture(gl::TEXTURE_2D, t[1]);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::CLAMP_TO_BORDER as i32);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_T, gl::CLAMP_TO_BORDER as i32);
        g.tex_parameter_fv(gl::TEXTURE_2D, gl::TEXTURE_BORDER_COLOR, &[0.2, 0.5, 0.8, 0.9]);
        let (x0, y0) = ((3 * Q) as f32, (3 * Q) as f32);
        g.begin(gl::QUADS);
        for (u, v) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
            g.tex_coord2f(-0.5 + 2.0 * u, -0.5 + 2.0 * v);
            g.vertex2f(x0 + u * Q as f32, y0 + v * Q as f32);
        }
        g.end();
    }
}

#[test]
fn srgb_textures_sample_as_llvmpipe() {
    let scene = sample_scene([SRGB8, SRGB8_ALPHA8, SLUMINANCE8, SLUMINANCE8_ALPHA8, SRGB_ALPHA, SLUMINANCE_ALPHA]);
    let control =
        sample_scene([gl::RGB8, gl::RGBA8, gl::LUMINANCE8, gl::LUMINANCE8_ALPHA8, gl::RGBA, gl::LUMINANCE_ALPHA]);
    judge("srgb_sampling", W, H, Tolerance::DEFAULT, &scene, &control);
}
