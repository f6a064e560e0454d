//! GL_TEXTURE_3D against real GL (llvmpipe): slices chosen by r texture coordinates, every
//! filter and R wrap mode, a mip chain whose depth halves, GENERATE_MIPMAP, glTexSubImage3D
//! with UNPACK_IMAGE_HEIGHT / SKIP_IMAGES, glCopyTexSubImage3D from the framebuffer, texgen
//! on R and the texture matrix on r, a display list, a second unit, the target precedence
//! (3D over 2D, cube over 3D), and state, proxies and errors.

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const W: u32 = 160;
const H: u32 = 144;

/// A `w`×`h`×`d` RGBA image of level `level`: each slice its own hue, texels varying in s
/// and t so that filtering in all three directions shows.
fn volume(w: usize, h: usize, d: usize, level: u8) -> Vec<u8> {
    let mut v = Vec::with_capacity(w * h * d * 4);
    for z in 0..d {
        for y in 0..h {
            for x in 0..w {
                let (x, y, z) = (x as u8, y as u8, z as u8);
                let g = 30u8.wrapping_add(x.wrapping_mul(26)).wrapping_add(level * 20);
                v.extend([40u8.wrapping_add(z.wrapping_mul(60)), g, 200 - y * 22 - level * 30, 255 - (z % 4) * 40]);
            }
        }
    }
    v
}

/// An 8×8×4 RGBA texture with a full chain (8×8×4, 4×4×2, 2×2×1, 1×1×1).
fn texture_3d(g: &mut dyn Gl) -> u32 {
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_3D, t);
    for level in 0..4u8 {
        let (w, d) = (8 >> level, (4 >> level).max(1));
        let data = volume(w, w, d, level);
        let (w, d) = (w as i32, d as i32);
        let l = i32::from(level);
        g.tex_image_3d(gl::TEXTURE_3D, l, gl::RGBA as i32, w, w, d, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&data));
    }
    g.tex_parameter_fv(gl::TEXTURE_3D, gl::TEXTURE_BORDER_COLOR, &[1.0, 0.0, 1.0, 1.0]);
    t
}

/// A quad at (x, y) of size (w, h): s and t over `st`, r from r0 (left) to r1 (right).
fn quad(g: &mut dyn Gl, (x, y, w, h): (f32, f32, f32, f32), st: f32, (r0, r1): (f32, f32)) {
    g.begin(gl::QUADS);
    for (u, v) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        g.tex_coord3f(st * u, st * v, r0 + (r1 - r0) * u);
        g.vertex2f(x + u * w, y + v * h);
    }
    g.end();
}

fn params(g: &mut dyn Gl, min: GLenum, mag: GLenum, wrap_r: GLenum) {
    g.tex_parameter_i(gl::TEXTURE_3D, gl::TEXTURE_MIN_FILTER, min as i32);
    g.tex_parameter_i(gl::TEXTURE_3D, gl::TEXTURE_MAG_FILTER, mag as i32);
    g.tex_parameter_i(gl::TEXTURE_3D, gl::TEXTURE_WRAP_R, wrap_r as i32);
}

fn scene(enable_3d: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        ortho_window(g, W, H);
        g.clear_color(0.1, 0.15, 0.2, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        let t = texture_3d(g);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        if enable_3d {
            g.enable(gl::TEXTURE_3D);
        }
        // Row 0: magnified, r −1.5…2.5 across each quad, each R wrap with NEAREST and LINEAR.
        let wraps = [gl::REPEAT, gl::CLAMP, gl::CLAMP_TO_EDGE, gl::CLAMP_TO_BORDER, gl::MIRRORED_REPEAT];
        for (i, &wrap) in wraps.iter().enumerate() {
            for (j, f) in [gl::NEAREST, gl::LINEAR].into_iter().enumerate() {
                params(g, f, f, wrap);
                quad(g, ((i * 32) as f32, (j * 16) as f32, 32.0, 16.0), 1.0, (-1.5, 2.5));
            }
        }
        // Row 1: minified in s, t and r: the mip-map filters (levels of halved depth).
        let mins = [
            gl::NEAREST_MIPMAP_NEAREST,
            gl::LINEAR_MIPMAP_NEAREST,
            gl::NEAREST_MIPMAP_LINEAR,
            gl::LINEAR_MIPMAP_LINEAR,
            gl::LINEAR,
        ];
        for (i, &min) in mins.iter().enumerate() {
            params(g, min, gl::LINEAR, gl::REPEAT);
            quad(g, ((i * 32) as f32, 32.0, 32.0, 16.0), 3.0 + 2.0 * i as f32, (0.0, 4.0 + 4.0 * i as f32));
        }
        // Row 2: glTexSubImage3D of a 2×2×2 block read with IMAGE_HEIGHT 3 and SKIP_IMAGES 1
        // (from a 2×3×3 client image), then glCopyTexSubImage3D of framebuffer pixels drawn
        // above into slice 2.
        params(g, gl::NEAREST, gl::NEAREST, gl::REPEAT);
        g.pixel_store_i(gl::UNPACK_IMAGE_HEIGHT, 3);
        g.pixel_store_i(gl::UNPACK_SKIP_IMAGES, 1);
        let block: Vec<u8> = (0..2 * 3 * 3).flat_map(|i| [255, (i * 14) as u8, 40, 255]).collect();
        g.tex_sub_image_3d(gl::TEXTURE_3D, 0, 3, 2, 1, 2, 2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &block);
        g.pixel_store_i(gl::UNPACK_IMAGE_HEIGHT, 0);
        g.pixel_store_i(gl::UNPACK_SKIP_IMAGES, 0);
        g.copy_tex_sub_image_3d(gl::TEXTURE_3D, 0, 1, 1, 2, 20, 4, 6, 5);
        quad(g, (0.0, 48.0, 80.0, 24.0), 1.0, (0.0, 1.0));
        // GENERATE_MIPMAP: a 3D chain built from its base (slices averaged pairwise too).
        let gen = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_3D, gen);
        g.tex_parameter_i(gl::TEXTURE_3D, gl::GENERATE_MIPMAP, 1);
        let data = volume(8, 8, 8, 0);
        g.tex_image_3d(gl::TEXTURE_3D, 0, gl::RGBA as i32, 8, 8, 8, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&data));
        params(g, gl::LINEAR_MIPMAP_NEAREST, gl::LINEAR, gl::REPEAT);
        quad(g, (80.0, 48.0, 40.0, 24.0), 6.0, (0.0, 5.0));
        params(g, gl::NEAREST_MIPMAP_NEAREST, gl::LINEAR, gl::REPEAT);
        quad(g, (120.0, 48.0, 40.0, 24.0), 12.0, (0.0, 10.0));
        // Row 3: texgen on R (OBJECT_LINEAR over x) and the texture matrix on r, compiled
        // into a display list with an image of its own.
        let l = g.gen_lists(1);
        g.new_list(l, gl::COMPILE);
        let t2 = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_3D, t2);
        let data = volume(4, 4, 4, 1);
        g.tex_image_3d(gl::TEXTURE_3D, 0, gl::RGB as i32, 4, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&data));
        params(g, gl::NEAREST, gl::NEAREST, gl::MIRRORED_REPEAT);
        g.tex_gen_i(gl::R, gl::TEXTURE_GEN_MODE, gl::OBJECT_LINEAR as i32);
        g.tex_gen_fv(gl::R, gl::OBJECT_PLANE, &[1.0 / 40.0, 0.0, 0.0, 0.0]);
        g.enable(gl::TEXTURE_GEN_R);
        quad(g, (0.0, 72.0, 80.0, 24.0), 1.0, (9.0, 9.0));
        g.matrix_mode(gl::TEXTURE);
        g.translate_f(0.0, 0.0, 0.3);
        g.scale_f(1.0, 1.0, -0.5);
        quad(g, (80.0, 72.0, 80.0, 24.0), 1.0, (9.0, 9.0));
        g.load_identity();
        g.matrix_mode(gl::MODELVIEW);
        g.disable(gl::TEXTURE_GEN_R);
        g.end_list();
        g.call_list(l);
        // Row 4: precedence. A complete 2D texture beside TEXTURE_3D: 3D is drawn; with the
        // 3D object incomplete the unit falls back to 2D; a complete cube map wins over 3D.
        g.bind_texture(gl::TEXTURE_3D, t);
        params(g, gl::LINEAR, gl::LINEAR, gl::REPEAT);
        let t2d = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, t2d);
        let px = [200, 50, 50, 50, 200, 50, 0, 0, 50, 50, 200, 200, 200, 50, 0, 0];
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGB as i32, 2, 2, 0, gl::RGB, gl::UNSIGNED_BYTE, Some(&px));
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        g.enable(gl::TEXTURE_2D);
        quad(g, (0.0, 96.0, 40.0, 24.0), 1.0, (0.2, 0.9));
        g.tex_parameter_i(gl::TEXTURE_3D, gl::TEXTURE_BASE_LEVEL, 5);
        quad(g, (40.0, 96.0, 40.0, 24.0), 1.0, (0.2, 0.9));
        g.tex_parameter_i(gl::TEXTURE_3D, gl::TEXTURE_BASE_LEVEL, 0);
        let cube = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_CUBE_MAP, cube);
        for f in 0..6u32 {
            let c = [30 + 35 * f as u8, 220 - 30 * f as u8, 90, 255];
            let face = gl::TEXTURE_CUBE_MAP_POSITIVE_X + f;
            g.tex_image_2d(face, 0, gl::RGBA as i32, 1, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&c));
        }
        g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        g.enable(gl::TEXTURE_CUBE_MAP);
        quad(g, (80.0, 96.0, 40.0, 24.0), 1.0, (0.2, 0.9));
        g.disable(gl::TEXTURE_CUBE_MAP);
        g.disable(gl::TEXTURE_2D);
        // An RGB client image as LUMINANCE_ALPHA, 3×3×2 under UNPACK_ROW_LENGTH 4,
        // SKIP_PIXELS 1, SKIP_ROWS 1 and alignment 4 (rows of 12 bytes), IMAGE_HEIGHT 5.
        let la = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_3D, la);
        for (p, v) in [(gl::UNPACK_ROW_LENGTH, 4), (gl::UNPACK_SKIP_PIXELS, 1), (gl::UNPACK_SKIP_ROWS, 1)] {
            g.pixel_store_i(p, v);
        }
        g.pixel_store_i(gl::UNPACK_IMAGE_HEIGHT, 5);
        let rgb: Vec<u8> = (0..12 * 5 * 2).map(|i| (i * 37 % 251) as u8).collect();
        let la_int = gl::LUMINANCE_ALPHA as i32;
        g.tex_image_3d(gl::TEXTURE_3D, 0, la_int, 3, 3, 2, 0, gl::RGB, gl::UNSIGNED_BYTE, Some(&rgb));
        for p in [gl::UNPACK_ROW_LENGTH, gl::UNPACK_SKIP_PIXELS, gl::UNPACK_SKIP_ROWS, gl::UNPACK_IMAGE_HEIGHT] {
            g.pixel_store_i(p, 0);
        }
        params(g, gl::NEAREST, gl::NEAREST, gl::CLAMP_TO_EDGE);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
        g.color3f(0.9, 0.6, 0.3);
        quad(g, (120.0, 96.0, 40.0, 24.0), 1.0, (0.0, 1.0));
        g.color3f(1.0, 1.0, 1.0);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        g.bind_texture(gl::TEXTURE_3D, t);
        // Row 5: two units: unit 0 the 3D texture (REPLACE), unit 1 the 3D texture again
        // through another slice range, MODULATE.
        g.active_texture(gl::TEXTURE1);
        g.bind_texture(gl::TEXTURE_3D, t);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
        if enable_3d {
            g.enable(gl::TEXTURE_3D);
        }
        g.begin(gl::QUADS);
        for (u, v) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
            g.multi_tex_coord4f(gl::TEXTURE0, u, v, u, 1.0);
            g.multi_tex_coord4f(gl::TEXTURE1, v, u, 1.0 - u * 0.5, 1.0);
            g.vertex2f(160.0 * u, 120.0 + 24.0 * v);
        }
        g.end();
        g.disable(gl::TEXTURE_3D);
        g.active_texture(gl::TEXTURE0);
    }
}

#[test]
fn texture_3d_matches_llvmpipe() {
    // The control: TEXTURE_3D not enabled (how ffvk drew it before: untextured).
    judge("texture_3d", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

#[test]
fn texture_3d_state_and_errors_equal_llvmpipe() {
    let run = |g: &mut dyn Gl| {
        let mut out: Vec<i64> = Vec::new();
        let px = [7u8; 4 * 4 * 4 * 4];
        let e = |g: &mut dyn Gl, out: &mut Vec<i64>| out.push(i64::from(g.get_error()));
        let ints =
            |g: &mut dyn Gl, out: &mut Vec<i64>, p: GLenum| out.extend(g.get_integer_v(p).into_iter().map(i64::from));
        let (rgba, ub) = (gl::RGBA as i32, gl::UNSIGNED_BYTE);
        ints(g, &mut out, gl::MAX_3D_TEXTURE_SIZE);
        let t = g.gen_textures(2);
        g.bind_texture(gl::TEXTURE_3D, t[0]);
        e(g, &mut out);
        g.bind_texture(gl::TEXTURE_2D, t[0]);
        e(g, &mut out);
        // Targets, sizes, levels, borders and formats.
        g.tex_image_3d(gl::TEXTURE_2D, 0, rgba, 4, 4, 4, 0, gl::RGBA, ub, Some(&px));
        e(g, &mut out);
        g.tex_image_2d(gl::TEXTURE_3D, 0, rgba, 4, 4, 0, gl::RGBA, ub, Some(&px));
        e(g, &mut out);
        g.tex_image_3d(gl::TEXTURE_3D, 0, rgba, 4, 4, -1, 0, gl::RGBA, ub, Some(&px));
        e(g, &mut out);
        g.tex_image_3d(gl::TEXTURE_3D, 12, rgba, 1, 1, 1, 0, gl::RGBA, ub, Some(&px));
        e(g, &mut out);
        g.tex_image_3d(gl::TEXTURE_3D, 0, rgba, 4096, 1, 1, 0, gl::RGBA, ub, None);
        e(g, &mut out);
        g.tex_image_3d(gl::TEXTURE_3D, 4, rgba, 1, 1, 256, 0, gl::RGBA, ub, None);
        e(g, &mut out);
        g.tex_image_3d(gl::TEXTURE_3D, 0, rgba, 4, 4, 4, 2, gl::RGBA, ub, Some(&px));
        e(g, &mut out);
        g.tex_image_3d(gl::TEXTURE_3D, 0, 0x1234, 4, 4, 4, 0, gl::RGBA, ub, Some(&px));
        e(g, &mut out);
        g.tex_image_3d(gl::TEXTURE_3D, 0, rgba, 4, 4, 4, 0, gl::RGBA, 0x8B5A, Some(&px));
        e(g, &mut out);
        g.tex_image_3d(gl::TEXTURE_3D, 0, gl::DEPTH_COMPONENT as i32, 4, 4, 4, 0, gl::RGBA, ub, Some(&px));
        e(g, &mut out);
        g.tex_image_3d(gl::TEXTURE_3D, 0, rgba, 4, 4, 4, 0, gl::RGBA, ub, Some(&px));
        e(g, &mut out);
        g.tex_image_3d(gl::TEXTURE_3D, 1, gl::RGB as i32, 2, 2, 2, 0, gl::RGBA, ub, None);
        e(g, &mut out);
        // Sub-images and copies.
        g.tex_sub_image_3d(gl::TEXTURE_3D, 0, 3, 0, 0, 2, 1, 1, gl::RGBA, ub, &px);
        e(g, &mut out);
        g.tex_sub_image_3d(gl::TEXTURE_3D, 0, 0, 0, 3, 1, 1, 2, gl::RGBA, ub, &px);
        e(g, &mut out);
        g.tex_sub_image_3d(gl::TEXTURE_3D, 0, 0, 0, 0, 1, 1, -1, gl::RGBA, ub, &px);
        e(g, &mut out);
        g.tex_sub_image_3d(gl::TEXTURE_3D, 2, 0, 0, 0, 1, 1, 1, gl::RGBA, ub, &px);
        e(g, &mut out);
        g.tex_sub_image_3d(gl::TEXTURE_2D, 0, 0, 0, 0, 1, 1, 1, gl::RGBA, ub, &px);
        e(g, &mut out);
        g.tex_sub_image_3d(gl::TEXTURE_3D, 0, 1, 1, 1, 2, 2, 2, gl::RGBA, ub, &px);
        e(g, &mut out);
        g.copy_tex_sub_image_3d(gl::TEXTURE_2D, 0, 0, 0, 0, 0, 0, 1, 1);
        e(g, &mut out);
        g.copy_tex_sub_image_3d(gl::TEXTURE_3D, 0, 0, 0, 4, 0, 0, 1, 1);
        e(g, &mut out);
        g.copy_tex_sub_image_3d(gl::TEXTURE_3D, 0, 3, 0, 0, 0, 0, 2, 1);
        e(g, &mut out);
        g.copy_tex_sub_image_3d(gl::TEXTURE_3D, 3, 0, 0, 0, 0, 0, 1, 1);
        e(g, &mut out);
        g.copy_tex_sub_image_3d(gl::TEXTURE_3D, 0, 1, 1, 3, 0, 0, 3, 3);
        e(g, &mut out);
        // Level queries (depth included), proxies.
        for pname in [gl::TEXTURE_WIDTH, gl::TEXTURE_HEIGHT, gl::TEXTURE_DEPTH, gl::TEXTURE_INTERNAL_FORMAT] {
            for level in 0..3 {
                out.push(i64::from(g.get_tex_level_parameter_i(gl::TEXTURE_3D, level, pname)));
            }
        }
        e(g, &mut out);
        out.push(i64::from(g.get_tex_level_parameter_i(gl::TEXTURE_3D, 12, gl::TEXTURE_WIDTH)));
        e(g, &mut out);
        out.push(i64::from(g.get_tex_level_parameter_i(gl::PROXY_TEXTURE_3D, 11, gl::TEXTURE_WIDTH)));
        e(g, &mut out);
        for (size, level) in [((64, 32, 16), 0), ((1024, 1024, 1024), 0), ((300, 5, 7), 2), ((4096, 1, 1), 0)] {
            let (w, h, d) = size;
            g.tex_image_3d(gl::PROXY_TEXTURE_3D, level, rgba, w, h, d, 0, gl::RGBA, ub, None);
            e(g, &mut out);
            for pname in [gl::TEXTURE_WIDTH, gl::TEXTURE_HEIGHT, gl::TEXTURE_DEPTH] {
                out.push(i64::from(g.get_tex_level_parameter_i(gl::PROXY_TEXTURE_3D, level, pname)));
            }
        }
        g.tex_image_3d(gl::PROXY_TEXTURE_3D, -1, rgba, 1, 1, 1, 0, gl::RGBA, ub, None);
        e(g, &mut out);
        // Pixel store of images.
        for (p, v) in [(gl::UNPACK_IMAGE_HEIGHT, 5), (gl::UNPACK_SKIP_IMAGES, 2), (gl::PACK_IMAGE_HEIGHT, 3)] {
            g.pixel_store_i(p, v);
            ints(g, &mut out, p);
        }
        g.pixel_store_i(gl::PACK_SKIP_IMAGES, -1);
        e(g, &mut out);
        ints(g, &mut out, gl::PACK_SKIP_IMAGES);
        // Parameters, enable, bindings, attributes.
        g.tex_parameter_i(gl::TEXTURE_3D, gl::TEXTURE_WRAP_R, gl::CLAMP_TO_EDGE as i32);
        e(g, &mut out);
        out.extend(g.get_tex_parameter_iv(gl::TEXTURE_3D, gl::TEXTURE_WRAP_R).into_iter().map(i64::from));
        g.generate_mipmap(gl::TEXTURE_3D);
        e(g, &mut out);
        out.push(i64::from(g.get_tex_level_parameter_i(gl::TEXTURE_3D, 2, gl::TEXTURE_DEPTH)));
        g.enable(gl::TEXTURE_3D);
        out.push(i64::from(g.is_enabled(gl::TEXTURE_3D)));
        g.push_attrib(gl::ENABLE_BIT | gl::TEXTURE_BIT);
        g.disable(gl::TEXTURE_3D);
        g.bind_texture(gl::TEXTURE_3D, t[1]);
        ints(g, &mut out, gl::TEXTURE_BINDING_3D);
        g.pop_attrib();
        out.push(i64::from(g.is_enabled(gl::TEXTURE_3D)));
        ints(g, &mut out, gl::TEXTURE_BINDING_3D);
        g.active_texture(gl::TEXTURE3);
        out.push(i64::from(g.is_enabled(gl::TEXTURE_3D)));
        e(g, &mut out);
        g.delete_textures(&t);
        g.active_texture(gl::TEXTURE0);
        ints(g, &mut out, gl::TEXTURE_BINDING_3D);
        e(g, &mut out);
        out
    };
    let (mut ctx, log) = validated_context(16, 16);
    let ours = run(&mut ctx);
    teardown(ctx, &log);
    let theirs = run(&mut ref_gl(16, 16));
    assert_eq!(ours, theirs, "ffvk vs llvmpipe");
}
