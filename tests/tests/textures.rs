//! Textures and sampling, each scene rendered by ffvk and real GL (llvmpipe).

use ffvk::{gl, Gl};
use ffvk_tests::*;

const W: u32 = 128;
const H: u32 = 96;

/// RGBA checkerboard of `size`² with cells of `cell` texels in two colours.
fn checker(size: u32, cell: u32, a: [u8; 4], b: [u8; 4]) -> Vec<u8> {
    let mut v = Vec::with_capacity((size * size * 4) as usize);
    for y in 0..size {
        for x in 0..size {
            v.extend_from_slice(if ((x / cell.max(1)) + (y / cell.max(1))).is_multiple_of(2) { &a } else { &b });
        }
    }
    v
}

const LEVEL_COLORS: [[u8; 4]; 7] = [
    [255, 0, 0, 255],
    [0, 255, 0, 255],
    [0, 0, 255, 255],
    [255, 255, 0, 255],
    [0, 255, 255, 255],
    [255, 0, 255, 255],
    [255, 255, 255, 255],
];

/// A 64×64 texture whose 7 levels are distinct checkerboards, uploaded per level.
fn mip_texture(g: &mut dyn Gl) -> u32 {
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    for level in 0..7 {
        let size = 64 >> level;
        let data = checker(size, (size / 4).max(1), LEVEL_COLORS[level as usize], [40, 40, 40, 255]);
        g.tex_image_2d(
            gl::TEXTURE_2D,
            level,
            gl::RGBA as i32,
            size as i32,
            size as i32,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&data),
        );
    }
    t
}

fn perspective(g: &mut dyn Gl) {
    g.viewport(0, 0, W as i32, H as i32);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.glu_perspective(60.0, W as f64 / H as f64, 0.1, 100.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
}

/// A receding ground plane, texture repeated 8×.
fn ground(g: &mut dyn Gl) {
    g.begin(gl::QUADS);
    g.tex_coord2f(0.0, 0.0);
    g.vertex3f(-4.0, -1.0, -1.0);
    g.tex_coord2f(8.0, 0.0);
    g.vertex3f(4.0, -1.0, -1.0);
    g.tex_coord2f(8.0, 8.0);
    g.vertex3f(4.0, -1.0, -40.0);
    g.tex_coord2f(0.0, 8.0);
    g.vertex3f(-4.0, -1.0, -40.0);
    g.end();
}

fn clear(g: &mut dyn Gl) {
    g.clear_color(0.2, 0.1, 0.3, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
}

const MIN_FILTERS: [(u32, &str); 6] = [
    (gl::NEAREST, "nearest"),
    (gl::LINEAR, "linear"),
    (gl::NEAREST_MIPMAP_NEAREST, "nmn"),
    (gl::LINEAR_MIPMAP_NEAREST, "lmn"),
    (gl::NEAREST_MIPMAP_LINEAR, "nml"),
    (gl::LINEAR_MIPMAP_LINEAR, "lml"),
];

/// The filter a control uses instead of `f`: the same mipmap mode with the other filter
/// within a level (NEAREST ↔ LINEAR, …_MIPMAP_NEAREST ↔ …, …_MIPMAP_LINEAR ↔ …).
fn neighbour_filter(f: u32) -> u32 {
    match f {
        gl::NEAREST => gl::LINEAR,
        gl::LINEAR => gl::NEAREST,
        gl::NEAREST_MIPMAP_NEAREST => gl::LINEAR_MIPMAP_NEAREST,
        gl::LINEAR_MIPMAP_NEAREST => gl::NEAREST_MIPMAP_NEAREST,
        gl::NEAREST_MIPMAP_LINEAR => gl::LINEAR_MIPMAP_LINEAR,
        _ => gl::NEAREST_MIPMAP_LINEAR,
    }
}

#[test]
fn mip_filters_on_a_receding_plane() {
    for (filter, name) in MIN_FILTERS {
        for (env_bias, obj_bias) in [(0.0, 0.0), (1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0)] {
            let scene = move |filter: u32, env_bias: f32, obj_bias: f32| {
                move |g: &mut dyn Gl| {
                    clear(g);
                    perspective(g);
                    mip_texture(g);
                    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, filter as i32);
                    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
                    g.tex_parameter_f(gl::TEXTURE_2D, gl::TEXTURE_LOD_BIAS, obj_bias);
                    g.tex_env_f(gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS, env_bias);
                    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
                    g.enable(gl::TEXTURE_2D);
                    ground(g);
                }
            };
            // Control: a mipmapped filter with a bias loses the bias (the bias must move the
            // level boundaries visibly); every other case gets the neighbouring filter.
            let mipmapped = !matches!(filter, gl::NEAREST | gl::LINEAR);
            let biased = env_bias != 0.0 || obj_bias != 0.0;
            let control = if mipmapped && biased {
                scene(filter, 0.0, 0.0)
            } else {
                scene(neighbour_filter(filter), env_bias, obj_bias)
            };
            judge(
                &format!("mip_{name}_env{env_bias}_obj{obj_bias}"),
                W,
                H,
                Tolerance::DEFAULT,
                &scene(filter, env_bias, obj_bias),
                &control,
            );
        }
    }
}

#[test]
fn magnification_of_a_4x4_texture() {
    for mag in [gl::NEAREST, gl::LINEAR] {
        let scene = move |mag: u32| {
            move |g: &mut dyn Gl| {
                clear(g);
                g.matrix_mode(gl::PROJECTION);
                g.load_identity();
                g.ortho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
                let t = g.gen_textures(1)[0];
                g.bind_texture(gl::TEXTURE_2D, t);
                let mut data = Vec::new();
                for i in 0..16u8 {
                    data.extend_from_slice(&[i * 16, 255 - i * 16, (i % 4) * 80, 255]);
                }
                g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&data));
                g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
                g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, mag as i32);
                g.enable(gl::TEXTURE_2D);
                g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
                g.begin(gl::QUADS);
                g.tex_coord2f(0.0, 0.0);
                g.vertex2f(0.0, 0.0);
                g.tex_coord2f(1.0, 0.0);
                g.vertex2f(1.0, 0.0);
                g.tex_coord2f(1.0, 1.0);
                g.vertex2f(1.0, 1.0);
                g.tex_coord2f(0.0, 1.0);
                g.vertex2f(0.0, 1.0);
                g.end();
            }
        };
        // Control: the other magnification filter.
        let other = if mag == gl::NEAREST { gl::LINEAR } else { gl::NEAREST };
        judge(&format!("mag_{mag:x}"), W, H, Tolerance::DEFAULT, &scene(mag), &scene(other));
    }
}

#[test]
fn every_wrap_mode_with_a_magenta_border() {
    let wraps = [
        (gl::REPEAT, "repeat"),
        (gl::CLAMP, "clamp"),
        (gl::CLAMP_TO_EDGE, "edge"),
        (gl::CLAMP_TO_BORDER, "border"),
        (gl::MIRRORED_REPEAT, "mirror"),
    ];
    for (wrap, wname) in wraps {
        for filter in [gl::NEAREST, gl::LINEAR] {
            let scene = move |wrap: u32| {
                move |g: &mut dyn Gl| {
                    clear(g);
                    g.matrix_mode(gl::PROJECTION);
                    g.load_identity();
                    g.ortho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
                    let t = g.gen_textures(1)[0];
                    g.bind_texture(gl::TEXTURE_2D, t);
                    let data = checker(8, 2, [255, 255, 0, 255], [0, 128, 255, 255]);
                    g.tex_image_2d(
                        gl::TEXTURE_2D,
                        0,
                        gl::RGBA as i32,
                        8,
                        8,
                        0,
                        gl::RGBA,
                        gl::UNSIGNED_BYTE,
                        Some(&data),
                    );
                    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, filter as i32);
                    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, filter as i32);
                    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, wrap as i32);
                    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_T, wrap as i32);
                    g.tex_parameter_fv(gl::TEXTURE_2D, gl::TEXTURE_BORDER_COLOR, &[1.0, 0.0, 1.0, 1.0]);
                    g.enable(gl::TEXTURE_2D);
                    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
                    g.begin(gl::QUADS);
                    g.tex_coord2f(-1.0, -1.0);
                    g.vertex2f(0.0, 0.0);
                    g.tex_coord2f(2.0, -1.0);
                    g.vertex2f(1.0, 0.0);
                    g.tex_coord2f(2.0, 2.0);
                    g.vertex2f(1.0, 1.0);
                    g.tex_coord2f(-1.0, 2.0);
                    g.vertex2f(0.0, 1.0);
                    g.end();
                }
            };
            // Control: a wrap mode that differs outside [0, 1] (CLAMP and CLAMP_TO_EDGE agree
            // under NEAREST, so both are checked against CLAMP_TO_BORDER).
            let other = match wrap {
                gl::REPEAT => gl::MIRRORED_REPEAT,
                gl::MIRRORED_REPEAT => gl::REPEAT,
                gl::CLAMP_TO_BORDER => gl::CLAMP_TO_EDGE,
                _ => gl::CLAMP_TO_BORDER,
            };
            judge(&format!("wrap_{wname}_{filter:x}"), W, H, Tolerance::DEFAULT, &scene(wrap), &scene(other));
        }
    }
}

/// Texture formats with their client data for a 2×2 image.
fn format_image(internal: u32) -> (u32, Vec<u8>) {
    match internal {
        gl::RGB => (gl::RGB, vec![255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255]),
        gl::LUMINANCE => (gl::LUMINANCE, vec![50, 100, 150, 250]),
        gl::LUMINANCE_ALPHA => (gl::LUMINANCE_ALPHA, vec![50, 255, 100, 128, 150, 64, 250, 0]),
        gl::ALPHA => (gl::ALPHA, vec![255, 128, 64, 0]),
        // GL takes I from R: uploaded from ALPHA every texel would be I = 0.
        gl::INTENSITY => (gl::LUMINANCE, vec![50, 100, 150, 250]),
        _ => (gl::RGBA, vec![255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 64, 255, 255, 255, 0]),
    }
}

#[test]
fn every_env_mode_and_base_format() {
    let modes = [gl::MODULATE, gl::REPLACE, gl::DECAL, gl::BLEND, gl::ADD];
    let formats = [gl::RGB, gl::RGBA, gl::LUMINANCE, gl::LUMINANCE_ALPHA, gl::ALPHA, gl::INTENSITY];
    for mode in modes {
        for internal in formats {
            if mode == gl::DECAL && !matches!(internal, gl::RGB | gl::RGBA) {
                continue; // undefined in GL
            }
            let scene = move |mode: u32| {
                move |g: &mut dyn Gl| {
                    g.clear_color(0.3, 0.3, 0.3, 0.5);
                    g.clear(gl::COLOR_BUFFER_BIT);
                    g.matrix_mode(gl::PROJECTION);
                    g.load_identity();
                    g.ortho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
                    let t = g.gen_textures(1)[0];
                    g.bind_texture(gl::TEXTURE_2D, t);
                    let (format, data) = format_image(internal);
                    g.pixel_store_i(gl::UNPACK_ALIGNMENT, 1);
                    g.tex_image_2d(gl::TEXTURE_2D, 0, internal as i32, 2, 2, 0, format, gl::UNSIGNED_BYTE, Some(&data));
                    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
                    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
                    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, mode as i32);
                    g.tex_env_fv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, &[0.2, 0.9, 0.4, 0.7]);
                    g.enable(gl::TEXTURE_2D);
                    // Blend so the result's alpha shows in the image.
                    g.enable(gl::BLEND);
                    g.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
                    g.begin(gl::QUADS);
                    g.color4f(1.0, 0.5, 0.0, 1.0);
                    g.tex_coord2f(0.0, 0.0);
                    g.vertex2f(0.0, 0.0);
                    g.color4f(0.0, 0.5, 1.0, 0.6);
                    g.tex_coord2f(1.0, 0.0);
                    g.vertex2f(1.0, 0.0);
                    g.color4f(0.5, 1.0, 0.5, 0.3);
                    g.tex_coord2f(1.0, 1.0);
                    g.vertex2f(1.0, 1.0);
                    g.color4f(1.0, 1.0, 1.0, 0.9);
                    g.tex_coord2f(0.0, 1.0);
                    g.vertex2f(0.0, 1.0);
                    g.end();
                }
            };
            // Control: another env mode (DECAL on RGB equals REPLACE, so both use MODULATE).
            let other = if matches!(mode, gl::REPLACE | gl::DECAL) { gl::MODULATE } else { gl::REPLACE };
            judge(&format!("env_{mode:x}_{internal:x}"), 64, 64, Tolerance::DEFAULT, &scene(mode), &scene(other));
        }
    }
}

#[test]
fn incomplete_texture_disables_the_unit() {
    // `complete`: the control sets MIN_FILTER NEAREST, which makes the one level complete.
    let scene = |complete: bool| {
        move |g: &mut dyn Gl| {
            clear(g);
            perspective(g);
            let t = g.gen_textures(1)[0];
            g.bind_texture(gl::TEXTURE_2D, t);
            let data = checker(8, 2, [255, 0, 0, 255], [0, 0, 255, 255]);
            // Only level 0 with the default NEAREST_MIPMAP_LINEAR filter: incomplete.
            g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 8, 8, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&data));
            if complete {
                g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
            }
            g.enable(gl::TEXTURE_2D);
            g.color3f(0.0, 1.0, 0.0);
            ground(g);
        }
    };
    let (ours, _) = judge("incomplete", W, H, Tolerance::DEFAULT, &scene(false), &scene(true));
    assert_color("untextured green", probe(&ours, W / 2, 10), [0, 255, 0, 255], 1);
}

#[test]
fn base_max_level_and_lod_clamps() {
    let cases: [(i32, i32, f32, f32); 4] =
        [(2, 1000, -1000.0, 1000.0), (0, 2, -1000.0, 1000.0), (0, 1000, 2.0, 1000.0), (0, 1000, -1000.0, 1.5)];
    for (base, max, min_lod, max_lod) in cases {
        let scene = move |base: i32, max: i32, min_lod: f32, max_lod: f32| {
            move |g: &mut dyn Gl| {
                clear(g);
                perspective(g);
                mip_texture(g);
                g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR_MIPMAP_LINEAR as i32);
                g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_BASE_LEVEL, base);
                g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAX_LEVEL, max);
                g.tex_parameter_f(gl::TEXTURE_2D, gl::TEXTURE_MIN_LOD, min_lod);
                g.tex_parameter_f(gl::TEXTURE_2D, gl::TEXTURE_MAX_LOD, max_lod);
                g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
                g.enable(gl::TEXTURE_2D);
                ground(g);
            }
        };
        // Control: the same texture without any clamp (the defaults).
        judge(
            &format!("lodclamp_{base}_{max}_{min_lod}_{max_lod}"),
            W,
            H,
            Tolerance::DEFAULT,
            &scene(base, max, min_lod, max_lod),
            &scene(0, 1000, -1000.0, 1000.0),
        );
    }
}

fn image_100x60() -> Vec<u8> {
    let mut v = Vec::new();
    for y in 0..60u32 {
        for x in 0..100u32 {
            v.extend_from_slice(&[((x * 7 + y * 3) % 256) as u8, ((x * y) % 256) as u8, ((x ^ y) % 256) as u8]);
        }
    }
    v
}

#[test]
fn glu_build_2d_mipmaps_matches_real_glu() {
    // `min`: the minification filter; the control samples level 0 only (NEAREST), so the
    // GLU-built levels must show in the distance.
    let scene = |min: u32| {
        move |g: &mut dyn Gl| {
            clear(g);
            perspective(g);
            let t = g.gen_textures(1)[0];
            g.bind_texture(gl::TEXTURE_2D, t);
            g.pixel_store_i(gl::UNPACK_ALIGNMENT, 1);
            let r = g.glu_build_2d_mipmaps(
                gl::TEXTURE_2D,
                gl::RGB as i32,
                100,
                60,
                gl::RGB,
                gl::UNSIGNED_BYTE,
                &image_100x60(),
            );
            assert_eq!(r, 0);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, min as i32);
            g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
            g.enable(gl::TEXTURE_2D);
            ground(g);
        }
    };
    judge("glu_build_2d_mipmaps", W, H, Tolerance::DEFAULT, &scene(gl::NEAREST_MIPMAP_NEAREST), &scene(gl::NEAREST));
}

#[test]
fn gpu_mipmap_generation_matches_real_gl() {
    for auto in [false, true] {
        // `min`: the control samples level 0 only (LINEAR), so the generated levels must show.
        let scene = move |min: u32| {
            move |g: &mut dyn Gl| {
                clear(g);
                perspective(g);
                let t = g.gen_textures(1)[0];
                g.bind_texture(gl::TEXTURE_2D, t);
                if auto {
                    g.tex_parameter_i(gl::TEXTURE_2D, gl::GENERATE_MIPMAP, 1);
                }
                let data = checker(64, 4, [255, 200, 0, 255], [0, 60, 255, 255]);
                g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 64, 64, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&data));
                if !auto {
                    g.generate_mipmap(gl::TEXTURE_2D);
                }
                g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, min as i32);
                g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
                g.enable(gl::TEXTURE_2D);
                ground(g);
            }
        };
        judge(
            &format!("genmipmap_auto{auto}"),
            W,
            H,
            Tolerance::DEFAULT,
            &scene(gl::LINEAR_MIPMAP_LINEAR),
            &scene(gl::LINEAR),
        );
    }
}

#[test]
fn two_and_four_units_combined() {
    for units in [2u32, 4] {
        // `last_on`: the control disables the last unit, which must then show.
        let scene = move |last_on: bool| {
            move |g: &mut dyn Gl| {
                clear(g);
                g.matrix_mode(gl::PROJECTION);
                g.load_identity();
                g.ortho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
                let colors = [[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255], [255, 255, 255, 255]];
                let envs = [gl::REPLACE, gl::MODULATE, gl::ADD, gl::MODULATE];
                for u in 0..units {
                    g.active_texture(gl::TEXTURE0 + u);
                    let t = g.gen_textures(1)[0];
                    g.bind_texture(gl::TEXTURE_2D, t);
                    let data = checker(8, 1 + u, colors[u as usize], [128, 128, 128, 255]);
                    g.tex_image_2d(
                        gl::TEXTURE_2D,
                        0,
                        gl::RGBA as i32,
                        8,
                        8,
                        0,
                        gl::RGBA,
                        gl::UNSIGNED_BYTE,
                        Some(&data),
                    );
                    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
                    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
                    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, envs[u as usize] as i32);
                    if last_on || u + 1 < units {
                        g.enable(gl::TEXTURE_2D);
                    }
                    g.matrix_mode(gl::TEXTURE);
                    g.load_identity();
                    g.rotate_f(15.0 * u as f32, 0.0, 0.0, 1.0);
                    g.matrix_mode(gl::MODELVIEW);
                }
                g.begin(gl::QUADS);
                let corners = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)];
                for (x, y) in corners {
                    for u in 0..units {
                        g.multi_tex_coord4f(gl::TEXTURE0 + u, x * (1.0 + u as f32 * 0.5), y, 0.0, 1.0);
                    }
                    g.vertex2f(x, y);
                }
                g.end();
            }
        };
        judge(&format!("multitex_{units}"), W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
    }
}

/// Deterministic noise texels.
fn noise(size: u32, seed: u32) -> Vec<u8> {
    let mut x = seed.wrapping_mul(2654435761).max(1);
    (0..size * size * 4)
        .map(|i| {
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            if i % 4 == 3 {
                255
            } else {
                (x >> 24) as u8
            }
        })
        .collect()
}

/// The 2×2 box filter with rounding, on RGBA8.
fn box_halve(src: &[u8], size: u32) -> Vec<u8> {
    let h = size / 2;
    let mut out = Vec::with_capacity((h * h * 4) as usize);
    for y in 0..h {
        for x in 0..h {
            for c in 0..4 {
                let at = |xx: u32, yy: u32| src[((yy * size + xx) * 4 + c) as usize] as u32;
                let sum = at(2 * x, 2 * y) + at(2 * x + 1, 2 * y) + at(2 * x, 2 * y + 1) + at(2 * x + 1, 2 * y + 1);
                out.push(((sum + 2) / 4) as u8);
            }
        }
    }
    out
}

/// Reads level `level` of the bound 2D texture back through a framebuffer object (no
/// sampling, no texture-environment path), bottom row first as GL stores it.
fn read_level(g: &mut dyn Gl, tex: u32, level: i32) -> Vec<u8> {
    let size = 64 >> level;
    let fbo = g.gen_framebuffers(1)[0];
    g.bind_framebuffer(gl::FRAMEBUFFER, fbo);
    g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, tex, level);
    assert_eq!(g.check_framebuffer_status(gl::FRAMEBUFFER), gl::FRAMEBUFFER_COMPLETE, "level {level}");
    let px = g.read_pixels(0, 0, size, size, gl::RGBA, gl::UNSIGNED_BYTE);
    g.bind_framebuffer(gl::FRAMEBUFFER, 0);
    g.delete_framebuffers(&[fbo]);
    assert_eq!(px.len(), (size * size * 4) as usize, "level {level} readback");
    px
}

#[test]
fn gpu_mipmap_generation_equals_a_cpu_box_filter() {
    // ffvk's generated levels, read back through an FBO, against the CPU box chain itself
    // (not uploaded and displayed through ffvk, where a shared display bug would cancel).
    let base = noise(64, 7);
    let (mut ctx, log) = validated_context(64, 64);
    let t = ctx.gen_textures(1)[0];
    ctx.bind_texture(gl::TEXTURE_2D, t);
    ctx.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 64, 64, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&base));
    ctx.generate_mipmap(gl::TEXTURE_2D);
    let gpu: Vec<Vec<u8>> = (1..=6).map(|level| read_level(&mut ctx, t, level)).collect();
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    teardown(ctx, &log);
    let mut cpu = base.clone();
    for level in 1..=6 {
        cpu = box_halve(&cpu, 64 >> (level - 1));
        let got = &gpu[level as usize - 1];
        let diffs: Vec<u8> = got.iter().zip(&cpu).map(|(a, b)| a.abs_diff(*b)).collect();
        let max = diffs.iter().copied().max().unwrap_or(0);
        let mean = diffs.iter().map(|&d| d as f64).sum::<f64>() / diffs.len() as f64;
        // Each halving may round differently by one unit (lavapipe's blit filter vs
        // (a+b+c+d+2)/4), and level k is built from level k-1: allow k units at level k,
        // and a mean below k/2 (measured 0.28, 0.55, 0.84, 1.08, 1.38, 2.0 for levels 1–6; a wrong
        // filter, e.g. nearest, is off by tens of units on noise).
        let tol = level as u8;
        println!("level {level}: GPU blit chain vs CPU 2x2 box: max {max}, mean {mean:.4}");
        assert!(
            max <= tol && mean <= 0.5 * level as f64,
            "level {level}: the GPU chain differs from a box filter: max {max} mean {mean}"
        );
        // And not vacuously: the level is not uniform (noise stays noisy down to 2x2).
        if level < 6 {
            assert!(cpu.chunks(4).any(|p| p != &cpu[..4]), "level {level} is uniform");
        }
    }
}

#[test]
fn seamless_cube_map_sampling_matches_real_gl() {
    for seamless in [false, true] {
        let scene = move |seamless: bool| {
            move |g: &mut dyn Gl| {
                g.clear(gl::COLOR_BUFFER_BIT);
                g.matrix_mode(gl::PROJECTION);
                g.load_identity();
                g.ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
                let t = g.gen_textures(1)[0];
                g.bind_texture(gl::TEXTURE_CUBE_MAP, t);
                let colors = [
                    [255u8, 0, 0, 255],
                    [0, 255, 0, 255],
                    [0, 0, 255, 255],
                    [255, 255, 0, 255],
                    [255, 0, 255, 255],
                    [0, 255, 255, 255],
                ];
                for (f, c) in colors.iter().enumerate() {
                    let v: Vec<u8> = (0..4 * 4).flat_map(|_| *c).collect();
                    g.tex_image_2d(
                        gl::TEXTURE_CUBE_MAP_POSITIVE_X + f as u32,
                        0,
                        gl::RGBA as i32,
                        4,
                        4,
                        0,
                        gl::RGBA,
                        gl::UNSIGNED_BYTE,
                        Some(&v),
                    );
                }
                g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
                g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
                g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_WRAP_S, gl::CLAMP_TO_EDGE as i32);
                g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_WRAP_T, gl::CLAMP_TO_EDGE as i32);
                if seamless {
                    g.enable(gl::TEXTURE_CUBE_MAP_SEAMLESS);
                }
                g.enable(gl::TEXTURE_CUBE_MAP);
                g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
                // Directions sweeping across the +X/+Z edge and the +X/+Y edge.
                g.begin(gl::QUADS);
                for (x, y) in [(-1.0f32, -1.0f32), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                    g.tex_coord3f(1.0, y * 1.3, -x * 1.3);
                    g.vertex2f(x, y);
                }
                g.end();
            }
        };
        // Control: the other TEXTURE_CUBE_MAP_SEAMLESS setting.
        judge(&format!("cube_seamless_{seamless}"), 64, 64, Tolerance::DEFAULT, &scene(seamless), &scene(!seamless));
    }
}
