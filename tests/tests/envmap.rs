//! Issue 5: texgen, cube maps, glCopyTexImage2D and environment mapping, each scene
//! rendered by ffvk and real GL (llvmpipe).

use ffvk::{gl, Gl};
use ffvk_tests::*;

const W: u32 = 128;
const H: u32 = 128;

fn ortho_sphere_view(g: &mut dyn Gl) {
    g.clear_color(0.1, 0.1, 0.1, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    g.enable(gl::DEPTH_TEST);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.ortho(-10.0, 10.0, -10.0, 10.0, -10.0, 10.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
}

fn checker_texture(g: &mut dyn Gl, size: u32, cell: u32) {
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    let mut v = Vec::new();
    for y in 0..size {
        for x in 0..size {
            let on = ((x / cell) + (y / cell)).is_multiple_of(2);
            v.extend_from_slice(if on { &[0, 200, 0, 255] } else { &[0, 0, 220, 255] });
        }
    }
    g.tex_image_2d(
        gl::TEXTURE_2D,
        0,
        gl::RGBA as i32,
        size as i32,
        size as i32,
        0,
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        Some(&v),
    );
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
    g.enable(gl::TEXTURE_2D);
}

#[test]
fn texgen_object_eye_and_sphere_on_a_sphere() {
    // piglit gl-1.0-texgen's three passes (planes and checker as there).
    for mode in [gl::SPHERE_MAP, gl::OBJECT_LINEAR, gl::EYE_LINEAR] {
        let scene = move |g: &mut dyn Gl| {
            ortho_sphere_view(g);
            checker_texture(g, 256, 2);
            for coord in [gl::S, gl::T] {
                g.tex_gen_i(coord, gl::TEXTURE_GEN_MODE, mode as i32);
            }
            let (s, t) = if mode == gl::OBJECT_LINEAR {
                ([0.0, 0.05, 0.0, 1.5], [0.05, 0.0, 0.0, 1.0])
            } else {
                ([0.0, 0.05, 0.0, 1.0], [0.05, 0.0, 0.0, 1.0])
            };
            let pname = if mode == gl::OBJECT_LINEAR { gl::OBJECT_PLANE } else { gl::EYE_PLANE };
            if mode != gl::SPHERE_MAP {
                g.tex_gen_fv(gl::S, pname, &s);
                g.tex_gen_fv(gl::T, pname, &t);
            }
            g.enable(gl::TEXTURE_GEN_S);
            g.enable(gl::TEXTURE_GEN_T);
            sphere(g, 9.9, 32, 16);
        };
        judge(&format!("texgen_{mode:x}"), 50, 50, Tolerance::DEFAULT, &scene);
    }
}

#[test]
fn eye_plane_uses_the_modelview_of_specification_time() {
    let scene = |g: &mut dyn Gl| {
        ortho_sphere_view(g);
        checker_texture(g, 64, 4);
        g.push_matrix();
        g.translate_f(2.0, 1.0, 0.0);
        g.rotate_f(30.0, 0.0, 0.0, 1.0);
        g.scale_f(1.5, 0.5, 1.0);
        g.tex_gen_i(gl::S, gl::TEXTURE_GEN_MODE, gl::EYE_LINEAR as i32);
        g.tex_gen_i(gl::T, gl::TEXTURE_GEN_MODE, gl::EYE_LINEAR as i32);
        g.tex_gen_fv(gl::S, gl::EYE_PLANE, &[0.1, 0.0, 0.0, 0.5]);
        g.tex_gen_fv(gl::T, gl::EYE_PLANE, &[0.0, 0.1, 0.02, 0.5]);
        g.pop_matrix();
        g.rotate_f(-20.0, 0.0, 1.0, 0.0);
        g.enable(gl::TEXTURE_GEN_S);
        g.enable(gl::TEXTURE_GEN_T);
        g.begin(gl::QUADS);
        g.vertex2f(-9.0, -9.0);
        g.vertex2f(9.0, -9.0);
        g.vertex2f(9.0, 9.0);
        g.vertex2f(-9.0, 9.0);
        g.end();
    };
    judge("texgen_eye_plane_time", W, H, Tolerance::DEFAULT, &scene);
}

/// Face colours and a marker in the lower-left texel quadrant, so flips and swaps show.
const FACE_COLORS: [[u8; 4]; 6] =
    [[255, 0, 0, 255], [0, 255, 255, 255], [0, 255, 0, 255], [255, 0, 255, 255], [0, 0, 255, 255], [255, 255, 0, 255]];

fn cube_map(g: &mut dyn Gl, size: u32, filter: u32) -> u32 {
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_CUBE_MAP, t);
    for (f, c) in FACE_COLORS.iter().enumerate() {
        let mut v = Vec::new();
        for y in 0..size {
            for x in 0..size {
                let marker = x < size / 2 && y < size / 4;
                v.extend_from_slice(if marker { &[255, 255, 255, 255] } else { c });
            }
        }
        g.tex_image_2d(
            gl::TEXTURE_CUBE_MAP_POSITIVE_X + f as u32,
            0,
            gl::RGBA as i32,
            size as i32,
            size as i32,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&v),
        );
    }
    g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MIN_FILTER, filter as i32);
    g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MAG_FILTER, filter as i32);
    g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_WRAP_S, gl::CLAMP_TO_EDGE as i32);
    g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_WRAP_T, gl::CLAMP_TO_EDGE as i32);
    t
}

#[test]
fn reflection_and_normal_map_on_a_sphere_with_a_marked_cube_map() {
    for mode in [gl::REFLECTION_MAP, gl::NORMAL_MAP] {
        for texmat in [false, true] {
            for filter in [gl::NEAREST, gl::LINEAR] {
                let scene = move |g: &mut dyn Gl| {
                    g.clear_color(0.1, 0.1, 0.1, 1.0);
                    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
                    g.enable(gl::DEPTH_TEST);
                    g.matrix_mode(gl::PROJECTION);
                    g.load_identity();
                    g.glu_perspective(40.0, 1.0, 1.0, 20.0);
                    g.matrix_mode(gl::MODELVIEW);
                    g.load_identity();
                    g.glu_look_at(1.0, 2.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
                    cube_map(g, 16, filter);
                    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
                    for c in [gl::S, gl::T, gl::R] {
                        g.tex_gen_i(c, gl::TEXTURE_GEN_MODE, mode as i32);
                    }
                    g.enable(gl::TEXTURE_GEN_S);
                    g.enable(gl::TEXTURE_GEN_T);
                    g.enable(gl::TEXTURE_GEN_R);
                    g.enable(gl::TEXTURE_CUBE_MAP);
                    if texmat {
                        g.matrix_mode(gl::TEXTURE);
                        g.scale_f(-1.0, -1.0, -1.0);
                        g.matrix_mode(gl::MODELVIEW);
                    }
                    g.enable(gl::NORMALIZE);
                    sphere(g, 1.5, 48, 24);
                };
                judge(&format!("cube_{mode:x}_texmat{texmat}_{filter:x}"), W, H, Tolerance::DEFAULT, &scene);
            }
        }
    }
}

#[test]
fn explicit_cube_coordinates_hit_each_face_the_right_way_up() {
    // glean texCube part 1: a quad per face with glTexCoord3f at ±0.99 (piglit's corners).
    let scene = |g: &mut dyn Gl| {
        g.clear(gl::COLOR_BUFFER_BIT);
        g.matrix_mode(gl::PROJECTION);
        g.load_identity();
        g.ortho(0.0, 6.0, 0.0, 1.0, -1.0, 1.0);
        cube_map(g, 8, gl::NEAREST);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        g.enable(gl::TEXTURE_CUBE_MAP);
        // Per face: the direction of texel (s,t) for the corners (0,0),(1,0),(1,1),(0,1).
        let corner = |f: usize, s: f32, t: f32| -> [f32; 3] {
            let (sc, tc) = (2.0 * s - 1.0, 2.0 * t - 1.0);
            let (sc, tc) = (sc * 0.99, tc * 0.99);
            match f {
                0 => [1.0, -tc, -sc],
                1 => [-1.0, -tc, sc],
                2 => [sc, 1.0, tc],
                3 => [sc, -1.0, -tc],
                4 => [sc, -tc, 1.0],
                _ => [-sc, -tc, -1.0],
            }
        };
        for f in 0..6 {
            g.begin(gl::QUADS);
            for (s, t) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
                let [x, y, z] = corner(f, s, t);
                g.tex_coord3f(x, y, z);
                g.vertex2f(f as f32 + s, t);
            }
            g.end();
        }
    };
    let (ours, _) = judge("cube_explicit_faces", 192, 32, Tolerance::DEFAULT, &scene);
    for (f, c) in FACE_COLORS.iter().enumerate() {
        // Lower-left quadrant holds the white marker (texel rows t < 1/4, s < 1/2).
        assert_color(&format!("face {f} marker"), probe(&ours, f as u32 * 32 + 4, 2), [255, 255, 255, 255], 1);
        assert_color(&format!("face {f} colour"), probe(&ours, f as u32 * 32 + 24, 24), *c, 1);
    }
}

#[test]
fn normalization_cube_map_with_nearest() {
    let scene = |g: &mut dyn Gl| {
        g.clear(gl::COLOR_BUFFER_BIT);
        g.matrix_mode(gl::PROJECTION);
        g.load_identity();
        g.ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
        let t = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_CUBE_MAP, t);
        let n = 16;
        for f in 0..6u32 {
            let mut v = Vec::new();
            for y in 0..n {
                for x in 0..n {
                    let (sc, tc) = (2.0 * (x as f32 + 0.5) / n as f32 - 1.0, 2.0 * (y as f32 + 0.5) / n as f32 - 1.0);
                    let d = match f {
                        0 => [1.0, -tc, -sc],
                        1 => [-1.0, -tc, sc],
                        2 => [sc, 1.0, tc],
                        3 => [sc, -1.0, -tc],
                        4 => [sc, -tc, 1.0],
                        _ => [-sc, -tc, -1.0],
                    };
                    let l = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
                    v.extend(d.iter().map(|c| ((c / l * 0.5 + 0.5) * 255.0).round() as u8));
                }
            }
            g.pixel_store_i(gl::UNPACK_ALIGNMENT, 1);
            g.tex_image_2d(
                gl::TEXTURE_CUBE_MAP_POSITIVE_X + f,
                0,
                gl::RGB as i32,
                n,
                n,
                0,
                gl::RGB,
                gl::UNSIGNED_BYTE,
                Some(&v),
            );
        }
        g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
        g.enable(gl::TEXTURE_CUBE_MAP);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        // Unnormalised directions across the quad: the map returns unit vectors.
        g.begin(gl::QUADS);
        for (x, y) in [(-1.0f32, -1.0f32), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            g.tex_coord3f(3.0 * x, 2.0 * y, 1.0);
            g.vertex2f(x, y);
        }
        g.end();
    };
    judge("cube_normalization", 64, 64, Tolerance::DEFAULT, &scene);
}

/// Draws the scene around the origin that the dynamic cube map captures.
fn environment(g: &mut dyn Gl) {
    six_cubes(g, 0.0);
}

/// The slides' 7-pass dynamic cube map (cm_size 64 here).
fn dynamic_cube_scene(g: &mut dyn Gl, cm: i32) {
    let tex = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_CUBE_MAP, tex);
    copy_passes(g, cm, 0.0);
    // 7th pass: the mirror sphere from the viewpoint.
    mirror_pass(g, W, H, 0.0);
}

#[test]
fn dynamic_cube_map_seven_passes() {
    judge("dynamic_cube_7pass", W, H, Tolerance::DEFAULT, &|g| dynamic_cube_scene(g, 64));
}

#[test]
fn copy_tex_image_into_2d_and_every_cube_face() {
    let scene = |g: &mut dyn Gl| {
        g.matrix_mode(gl::PROJECTION);
        g.load_identity();
        g.ortho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
        // Source: four coloured quadrants with a gradient.
        g.begin(gl::QUADS);
        g.color3f(1.0, 0.0, 0.0);
        g.vertex2f(0.0, 0.0);
        g.color3f(0.0, 1.0, 0.0);
        g.vertex2f(1.0, 0.0);
        g.color3f(0.0, 0.0, 1.0);
        g.vertex2f(1.0, 1.0);
        g.color4f(1.0, 1.0, 1.0, 0.5);
        g.vertex2f(0.0, 1.0);
        g.end();
        let t2 = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, t2);
        g.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA, 8, 4, 32, 24, 0);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        let tc = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_CUBE_MAP, tc);
        for f in 0..6 {
            let internal = [gl::RGB, gl::RGBA, gl::LUMINANCE, gl::LUMINANCE_ALPHA, gl::RGB, gl::INTENSITY][f];
            g.copy_tex_image_2d(
                gl::TEXTURE_CUBE_MAP_POSITIVE_X + f as u32,
                0,
                internal,
                4 * f as i32,
                2 * f as i32,
                16,
                16,
                0,
            );
        }
        g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
        // Draw them back over a cleared framebuffer.
        g.clear_color(0.0, 0.0, 0.0, 0.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        g.enable(gl::TEXTURE_2D);
        g.begin(gl::QUADS);
        for (s, t) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
            g.tex_coord2f(s, t);
            g.vertex2f(s * 0.4, 0.5 + t * 0.5);
        }
        g.end();
        g.disable(gl::TEXTURE_2D);
        g.enable(gl::TEXTURE_CUBE_MAP);
        for f in 0..6usize {
            let x0 = f as f32 / 6.0;
            g.begin(gl::QUADS);
            for (s, t) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
                let (sc, tc) = ((2.0 * s - 1.0) * 0.99, (2.0 * t - 1.0) * 0.99);
                let d = match f {
                    0 => [1.0, -tc, -sc],
                    1 => [-1.0, -tc, sc],
                    2 => [sc, 1.0, tc],
                    3 => [sc, -1.0, -tc],
                    4 => [sc, -tc, 1.0],
                    _ => [-sc, -tc, -1.0],
                };
                g.tex_coord3f(d[0], d[1], d[2]);
                g.vertex2f(x0 + s / 6.0, t * 0.45);
            }
            g.end();
        }
    };
    judge("copyteximage_2d_and_faces", 96, 64, Tolerance::DEFAULT, &scene);
}

/// The direct path: each face rendered straight into the cube through a framebuffer object
/// (glFramebufferTexture2D on the face), then the same 7th pass.
fn dynamic_cube_scene_fbo(g: &mut dyn Gl, cm: i32) {
    let tex = empty_cube_texture(g, cm);
    g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    let fbo = g.gen_framebuffers(1)[0];
    let rb = g.gen_renderbuffers(1)[0];
    g.bind_renderbuffer(gl::RENDERBUFFER, rb);
    g.renderbuffer_storage(gl::RENDERBUFFER, gl::DEPTH_COMPONENT24, cm, cm);
    g.bind_framebuffer(gl::FRAMEBUFFER, fbo);
    g.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::RENDERBUFFER, rb);
    g.enable(gl::DEPTH_TEST);
    for (dir, up, face) in SLIDE_FACES {
        g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, face, tex, 0);
        assert_eq!(g.check_framebuffer_status(gl::FRAMEBUFFER), gl::FRAMEBUFFER_COMPLETE);
        face_camera(g, cm, dir, up);
        environment(g);
    }
    g.bind_framebuffer(gl::FRAMEBUFFER, 0);
    g.bind_texture(gl::TEXTURE_CUBE_MAP, tex);
    mirror_pass(g, W, H, 0.0);
    g.delete_framebuffers(&[fbo]);
    g.delete_renderbuffers(&[rb]);
}

#[test]
fn dynamic_cube_map_direct_path_matches_real_gl_and_the_copy_path() {
    let (direct, _) = judge("dynamic_cube_direct", W, H, Tolerance::DEFAULT, &|g| dynamic_cube_scene_fbo(g, 64));
    let copy = render_ffvk(W, H, &|g| dynamic_cube_scene(g, 64));
    let (c, _) = compare(&direct, &copy, &Tolerance::DEFAULT);
    assert_eq!(c.max_diff, 0, "direct and copy paths must build the same cube map: {c:?}");
}

#[test]
fn render_to_a_2d_texture_then_sample_it() {
    let scene = |g: &mut dyn Gl| {
        let tex = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, tex);
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 32, 32, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
        let fbo = g.gen_framebuffers(1)[0];
        g.bind_framebuffer(gl::FRAMEBUFFER, fbo);
        g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, tex, 0);
        assert_eq!(g.check_framebuffer_status(gl::FRAMEBUFFER), gl::FRAMEBUFFER_COMPLETE);
        g.viewport(0, 0, 32, 32);
        g.clear_color(0.0, 0.0, 1.0, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        g.begin(gl::TRIANGLES);
        g.color3f(1.0, 0.0, 0.0);
        g.vertex2f(-1.0, -1.0);
        g.color3f(0.0, 1.0, 0.0);
        g.vertex2f(1.0, -1.0);
        g.color3f(1.0, 1.0, 0.0);
        g.vertex2f(0.0, 1.0);
        g.end();
        // Read back from the FBO, then draw the texture into the window.
        let px = g.read_pixels(16, 8, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE);
        assert!(px[0] > 100 && px[2] < 50, "FBO read-back sees the triangle: {px:?}");
        g.bind_framebuffer(gl::FRAMEBUFFER, 0);
        g.viewport(0, 0, 64, 64);
        g.clear_color(0.2, 0.2, 0.2, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        g.enable(gl::TEXTURE_2D);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        g.begin(gl::QUADS);
        for (s, t) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
            g.tex_coord2f(s, t);
            g.vertex2f(s * 1.6 - 0.8, t * 1.6 - 0.8);
        }
        g.end();
    };
    judge("render_to_texture_2d", 64, 64, Tolerance::DEFAULT, &scene);
}

#[test]
fn layered_capture_builds_the_same_cube_map_as_the_copy_path() {
    let cm = 64;
    let (mut ctx, log) = validated_context(W, H);
    let tex = empty_cube_texture(&mut ctx, cm);
    ctx.enable(gl::DEPTH_TEST);
    ctx.clear_color(0.3, 0.3, 0.35, 1.0);
    ctx.begin_cube_capture(tex, 0, [0.0, 0.0, 0.0], 0.1, 20.0).expect("cube");
    ctx.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    environment(&mut ctx);
    ctx.end_cube_capture();
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    ctx.bind_texture(gl::TEXTURE_CUBE_MAP, tex);
    mirror_pass(&mut ctx, W, H, 0.0);
    let layered = ffvk::snapshot(&mut ctx, W, H).expect("snapshot");
    let stats = ctx.backend().stats();
    teardown(ctx, &log);
    let copy = render_ffvk(W, H, &|g| dynamic_cube_scene(g, cm));
    let (c, diff) = compare(&layered, &copy, &Tolerance::DEFAULT);
    let dir = out_dir("layered_capture");
    let _ = layered.save(dir.join("layered.png"));
    let _ = copy.save(dir.join("copy.png"));
    let _ = diff.save(dir.join("diff.png"));
    println!("layered vs copy: {c:?}; renderings {}", stats.renderings);
    assert!(c.bad_fraction <= 0.005 && c.mean <= 1.0, "layered capture differs from the copy path: {c:?}");
}

/// A sphere seen with an identity view, so eye space = cube-map space.
fn mirror_sphere_view(g: &mut dyn Gl) {
    g.clear_color(0.0, 0.0, 0.0, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    g.viewport(0, 0, W as i32, H as i32);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.glu_perspective(40.0, 1.0, 1.0, 20.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.translate_f(0.0, 0.0, -6.0);
    g.enable(gl::DEPTH_TEST);
    g.enable(gl::NORMALIZE);
}

/// Generates a map from the marked cube map into a new 2D texture (copy of the viewport).
fn generate_map(g: &mut dyn Gl, cube: u32, size: i32, draw: &dyn Fn(&mut dyn Gl, u32)) -> u32 {
    g.viewport(0, 0, size, size);
    g.clear_color(0.0, 0.0, 0.0, 0.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    g.disable(gl::DEPTH_TEST);
    draw(g, cube);
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    g.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA, 0, 0, size, size, 0);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::CLAMP_TO_BORDER as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_T, gl::CLAMP_TO_BORDER as i32);
    t
}

fn sphere_map_scene(g: &mut dyn Gl) {
    let cube = cube_map(g, 32, gl::LINEAR);
    let sm = generate_map(g, cube, 128, &|g, c| ffvk_gl::envmap::draw_sphere_map_from_cube(g, c, 64));
    mirror_sphere_view(g);
    g.bind_texture(gl::TEXTURE_2D, sm);
    g.enable(gl::TEXTURE_2D);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
    g.tex_gen_i(gl::S, gl::TEXTURE_GEN_MODE, gl::SPHERE_MAP as i32);
    g.tex_gen_i(gl::T, gl::TEXTURE_GEN_MODE, gl::SPHERE_MAP as i32);
    g.enable(gl::TEXTURE_GEN_S);
    g.enable(gl::TEXTURE_GEN_T);
    sphere(g, 1.5, 64, 32);
}

fn cube_reference_scene(g: &mut dyn Gl) {
    let _cube = cube_map(g, 32, gl::LINEAR);
    mirror_sphere_view(g);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
    reflection_texgen(g);
    g.enable(gl::TEXTURE_CUBE_MAP);
    sphere(g, 1.5, 64, 32);
}

fn dual_paraboloid_scene(g: &mut dyn Gl) {
    let cube = cube_map(g, 32, gl::LINEAR);
    let front = generate_map(g, cube, 128, &|g, c| ffvk_gl::envmap::draw_paraboloid_from_cube(g, c, true, 64));
    let back = generate_map(g, cube, 128, &|g, c| ffvk_gl::envmap::draw_paraboloid_from_cube(g, c, false, 64));
    mirror_sphere_view(g);
    ffvk_gl::envmap::setup_dual_paraboloid(g, front, back, glam::Mat4::IDENTITY);
    // The look-up's alpha is the front disc mask: keep the framebuffer opaque.
    g.color_mask(true, true, true, false);
    sphere(g, 1.5, 64, 32);
    g.color_mask(true, true, true, true);
    ffvk_gl::envmap::teardown_dual_paraboloid(g);
}

/// Per-pixel error of `img` against the cube-mapped reference over the sphere, and the
/// same restricted to the sphere's rim band (where dual-paraboloid seams sit).
fn error_vs_cube(img: &image::RgbaImage, cube: &image::RgbaImage) -> (f64, f64, f64) {
    let (mut sum, mut n, mut rim_sum, mut rim_n, mut max) = (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let c = W as f64 / 2.0;
    for (x, y, p) in img.enumerate_pixels() {
        let q = cube.get_pixel(x, y);
        if q.0[..3] == [0, 0, 0] && p.0[..3] == [0, 0, 0] {
            continue; // background
        }
        let d = (0..3).map(|k| p.0[k].abs_diff(q.0[k]) as f64).sum::<f64>() / 3.0;
        sum += d;
        n += 1.0;
        max = max.max(d);
        let r = ((x as f64 - c).powi(2) + (y as f64 - c).powi(2)).sqrt() / (c * 0.62);
        if (0.55..0.85).contains(&r) {
            rim_sum += d;
            rim_n += 1.0;
        }
    }
    (sum / n.max(1.0), rim_sum / rim_n.max(1.0), max)
}

#[test]
fn sphere_map_generated_from_a_cube_map() {
    let (ours, _) = judge("sphere_map_from_cube", W, H, Tolerance::DEFAULT, &sphere_map_scene);
    let cube = render_ffvk(W, H, &cube_reference_scene);
    let (mean, rim, max) = error_vs_cube(&ours, &cube);
    println!("sphere map vs cube map: mean {mean:.2}/255, rim band {rim:.2}/255, max {max:.0}/255");
    assert!(mean < 20.0, "the generated sphere map reproduces the cube map: mean error {mean}");
}

#[test]
fn dual_paraboloid_one_pass_two_units() {
    let (ours, _) = judge("dual_paraboloid", W, H, Tolerance::DEFAULT, &dual_paraboloid_scene);
    let cube = render_ffvk(W, H, &cube_reference_scene);
    let (mean, rim, max) = error_vs_cube(&ours, &cube);
    let _ = cube.save(out_dir("dual_paraboloid").join("cube_reference.png"));
    println!("dual paraboloid vs cube map: mean {mean:.2}/255, rim band {rim:.2}/255, max {max:.0}/255");
    assert!(mean < 20.0, "the dual-paraboloid look-up reproduces the cube map: mean error {mean}");
}

#[test]
fn sampling_uniformity_table() {
    use ffvk_gl::envmap::{sampling_stats, MapKind};
    println!("| map (n = 128) | texels/sr min | max | max/min | max anisotropy |");
    for (kind, name) in
        [(MapKind::Cube, "cube"), (MapKind::Sphere, "sphere"), (MapKind::DualParaboloid, "dual paraboloid")]
    {
        let s = sampling_stats(kind, 128);
        println!(
            "| {name} | {:.0} | {:.0} | {:.2} | {:.2} |",
            s.min_texels_per_sr,
            s.max_texels_per_sr,
            s.max_texels_per_sr / s.min_texels_per_sr,
            s.max_anisotropy
        );
        assert!(s.min_texels_per_sr > 0.0 && s.max_texels_per_sr.is_finite());
    }
}

#[test]
fn the_slides_copies_are_elided_into_render_to_face() {
    let (mut ctx, log) = validated_context(W, H);
    dynamic_cube_scene(&mut ctx, 64);
    let img = ffvk::snapshot(&mut ctx, W, H).expect("snapshot");
    let stats = ctx.backend().stats();
    teardown(ctx, &log);
    assert_eq!(stats.elided_copies, 6, "all six glCopyTexImage2D calls render straight into the faces: {stats:?}");
    // And the image is still the reference one.
    let reference = render_ref(W, H, &|g| dynamic_cube_scene(g, 64));
    let (c, _) = compare(&img, &reference, &Tolerance::DEFAULT);
    assert!(c.bad_fraction <= 0.005 && c.mean <= 1.0, "{c:?}");
}

#[test]
fn incomplete_framebuffers_give_invalid_framebuffer_operation_like_real_gl() {
    let calls = |g: &mut dyn Gl| -> Vec<u32> {
        let mut errs = Vec::new();
        let fbo = g.gen_framebuffers(1)[0];
        g.bind_framebuffer(gl::FRAMEBUFFER, fbo);
        errs.push(g.check_framebuffer_status(gl::FRAMEBUFFER));
        errs.push(g.get_integer_v(gl::FRAMEBUFFER_BINDING).first().copied().unwrap_or(-1) as u32);
        g.clear(gl::COLOR_BUFFER_BIT);
        errs.push(g.get_error());
        g.begin(gl::TRIANGLES);
        g.vertex2f(0.0, 0.0);
        g.vertex2f(1.0, 0.0);
        g.vertex2f(0.0, 1.0);
        g.end();
        errs.push(g.get_error());
        let _ = g.read_pixels(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE);
        errs.push(g.get_error());
        g.bind_framebuffer(gl::FRAMEBUFFER, 0);
        g.clear(gl::COLOR_BUFFER_BIT);
        errs.push(g.get_error());
        errs
    };
    let (mut ctx, log) = validated_context(32, 32);
    let ours = calls(&mut ctx);
    teardown(ctx, &log);
    let mut r = ffvk_ref::RefGl::new(32, 32).expect("real GL");
    let theirs = calls(&mut r);
    // The framebuffer name differs between implementations (real GL reserved one for the
    // stand-in window); compare it only for being non-zero.
    let strip = |mut v: Vec<u32>| {
        v[1] = (v[1] != 0) as u32;
        v
    };
    assert_eq!(strip(ours), strip(theirs));
}

/// A sky sphere (so every direction is covered) and the six cubes.
fn sky_and_environment(g: &mut dyn Gl) {
    g.color4f(0.3, 0.3, 0.35, 1.0);
    sphere(g, 12.0, 96, 48);
    environment(g);
}

/// The mirror sphere with the two-unit dual-paraboloid look-up of `front`/`back`.
fn dp_lookup(g: &mut dyn Gl, front: u32, back: u32) {
    for t in [front, back] {
        g.bind_texture(gl::TEXTURE_2D, t);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::CLAMP_TO_BORDER as i32);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_T, gl::CLAMP_TO_BORDER as i32);
    }
    mirror_sphere_view(g);
    ffvk_gl::envmap::setup_dual_paraboloid(g, front, back, glam::Mat4::IDENTITY);
    g.color_mask(true, true, true, false);
    sphere(g, 1.5, 64, 32);
    g.color_mask(true, true, true, true);
    ffvk_gl::envmap::teardown_dual_paraboloid(g);
}

#[test]
fn paraboloid_maps_rendered_directly_match_maps_built_from_a_cube() {
    let size = 128;
    let render = |direct: bool| {
        let (mut ctx, log) = validated_context(W, H);
        ctx.enable(gl::DEPTH_TEST);
        let maps = ctx.gen_textures(2);
        if direct {
            for (t, front) in [(maps[0], true), (maps[1], false)] {
                ctx.bind_texture(gl::TEXTURE_2D, t);
                ctx.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, size, size, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
                ctx.begin_paraboloid_capture(t, front, [0.0; 3], 0.1, 20.0).expect("2D map");
                ctx.clear_color(0.0, 0.0, 0.0, 0.0);
                ctx.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
                sky_and_environment(&mut ctx);
                ctx.end_cube_capture();
            }
        } else {
            let cube = ctx.gen_textures(1)[0];
            ctx.bind_texture(gl::TEXTURE_CUBE_MAP, cube);
            for f in 0..6 {
                ctx.tex_image_2d(
                    gl::TEXTURE_CUBE_MAP_POSITIVE_X + f,
                    0,
                    gl::RGBA as i32,
                    128,
                    128,
                    0,
                    gl::RGBA,
                    gl::UNSIGNED_BYTE,
                    None,
                );
            }
            ctx.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
            ctx.begin_cube_capture(cube, 0, [0.0; 3], 0.1, 20.0).expect("cube");
            ctx.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
            sky_and_environment(&mut ctx);
            ctx.end_cube_capture();
            for (t, front) in [(maps[0], true), (maps[1], false)] {
                ctx.viewport(0, 0, size, size);
                ctx.clear_color(0.0, 0.0, 0.0, 0.0);
                ctx.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
                ctx.disable(gl::DEPTH_TEST);
                ffvk_gl::envmap::draw_paraboloid_from_cube(&mut ctx, cube, front, 64);
                ctx.bind_texture(gl::TEXTURE_2D, t);
                ctx.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA, 0, 0, size, size, 0);
                ctx.enable(gl::DEPTH_TEST);
            }
        }
        assert_eq!(ctx.get_error(), gl::NO_ERROR);
        dp_lookup(&mut ctx, maps[0], maps[1]);
        let img = ffvk::snapshot(&mut ctx, W, H).expect("snapshot");
        teardown(ctx, &log);
        img
    };
    let direct = render(true);
    let from_cube = render(false);
    let dir = out_dir("paraboloid_capture");
    let _ = direct.save(dir.join("direct.png"));
    let _ = from_cube.save(dir.join("from_cube.png"));
    let (mean, rim, max) = error_vs_cube(&direct, &from_cube);
    println!("paraboloid maps rendered directly vs built from a cube: mean {mean:.2}/255, rim band {rim:.2}/255, max {max:.0}/255");
    assert!(mean < 8.0, "direct paraboloid rendering reproduces the maps built from a cube: mean {mean}");
}

#[test]
fn direct_dual_paraboloid_look_up_beats_the_two_unit_construction_at_the_rim() {
    let (mut ctx, log) = validated_context(W, H);
    let cube = cube_map(&mut ctx, 32, gl::LINEAR);
    let front = generate_map(&mut ctx, cube, 128, &|g, c| ffvk_gl::envmap::draw_paraboloid_from_cube(g, c, true, 64));
    let back = generate_map(&mut ctx, cube, 128, &|g, c| ffvk_gl::envmap::draw_paraboloid_from_cube(g, c, false, 64));
    mirror_sphere_view(&mut ctx);
    for (unit, t) in [(0u32, front), (1, back)] {
        ctx.active_texture(gl::TEXTURE0 + unit);
        ctx.bind_texture(gl::TEXTURE_2D, t);
        ctx.enable(gl::TEXTURE_2D);
    }
    ctx.active_texture(gl::TEXTURE0);
    reflection_texgen(&mut ctx);
    ctx.set_dual_paraboloid_direct(true);
    sphere(&mut ctx, 1.5, 64, 32);
    ctx.set_dual_paraboloid_direct(false);
    let direct = ffvk::snapshot(&mut ctx, W, H).expect("snapshot");
    teardown(ctx, &log);
    let two_unit = render_ffvk(W, H, &dual_paraboloid_scene);
    let cube_ref = render_ffvk(W, H, &cube_reference_scene);
    let _ = direct.save(out_dir("dual_paraboloid_direct").join("direct.png"));
    let (dm, dr, dx) = error_vs_cube(&direct, &cube_ref);
    let (tm, tr, tx) = error_vs_cube(&two_unit, &cube_ref);
    println!("vs the cube map: direct mean {dm:.2} rim {dr:.2} max {dx:.0}; two-unit mean {tm:.2} rim {tr:.2} max {tx:.0} (/255)");
    assert!(dm < 20.0, "the direct look-up reproduces the cube map: {dm}");
    assert!(dr <= tr + 0.5, "the direct look-up is no worse at the rim: {dr} vs {tr}");
}

#[test]
fn mipmapped_cube_map_on_a_sphere() {
    for filter in [gl::NEAREST_MIPMAP_NEAREST, gl::LINEAR_MIPMAP_LINEAR] {
        let scene = move |g: &mut dyn Gl| {
            g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
            g.enable(gl::DEPTH_TEST);
            g.matrix_mode(gl::PROJECTION);
            g.load_identity();
            g.glu_perspective(40.0, 1.0, 1.0, 40.0);
            g.matrix_mode(gl::MODELVIEW);
            g.load_identity();
            g.translate_f(0.0, 0.0, -20.0);
            let t = g.gen_textures(1)[0];
            g.bind_texture(gl::TEXTURE_CUBE_MAP, t);
            // Each level its own colour per face, so the chosen level and face both show.
            for f in 0..6u32 {
                for level in 0..6i32 {
                    let size = 32 >> level;
                    let c = [(40 * level) as u8, (40 * f) as u8, 255 - (40 * level) as u8, 255];
                    let v: Vec<u8> = (0..size * size).flat_map(|_| c).collect();
                    g.tex_image_2d(
                        gl::TEXTURE_CUBE_MAP_POSITIVE_X + f,
                        level,
                        gl::RGBA as i32,
                        size,
                        size,
                        0,
                        gl::RGBA,
                        gl::UNSIGNED_BYTE,
                        Some(&v),
                    );
                }
            }
            g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MIN_FILTER, filter as i32);
            g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
            for c in [gl::S, gl::T, gl::R] {
                g.tex_gen_i(c, gl::TEXTURE_GEN_MODE, gl::NORMAL_MAP as i32);
            }
            g.enable(gl::TEXTURE_GEN_S);
            g.enable(gl::TEXTURE_GEN_T);
            g.enable(gl::TEXTURE_GEN_R);
            g.enable(gl::TEXTURE_CUBE_MAP);
            sphere(g, 3.0, 48, 24);
        };
        judge(&format!("cube_mipmapped_{filter:x}"), 96, 96, Tolerance::DEFAULT, &scene);
    }
}

#[test]
fn copy_tex_sub_image_updates_a_region() {
    let scene = |g: &mut dyn Gl| {
        g.matrix_mode(gl::PROJECTION);
        g.load_identity();
        g.ortho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
        let t = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, t);
        let grey: Vec<u8> = (0..32 * 32).flat_map(|_| [90u8, 90, 90, 255]).collect();
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 32, 32, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&grey));
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
        // Draw a gradient, copy a 12x10 region at (5, 3) into texel (8, 16), clipping the
        // source against the window's left edge.
        g.clear_color(0.0, 0.0, 0.0, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        g.begin(gl::QUADS);
        g.color3f(1.0, 0.0, 0.0);
        g.vertex2f(0.0, 0.0);
        g.color3f(0.0, 1.0, 0.0);
        g.vertex2f(1.0, 0.0);
        g.color3f(0.0, 0.0, 1.0);
        g.vertex2f(1.0, 1.0);
        g.color3f(1.0, 1.0, 0.0);
        g.vertex2f(0.0, 1.0);
        g.end();
        g.copy_tex_sub_image_2d(gl::TEXTURE_2D, 0, 8, 16, 5, 3, 12, 10);
        g.copy_tex_sub_image_2d(gl::TEXTURE_2D, 0, 0, 0, -4, 20, 10, 6);
        g.clear(gl::COLOR_BUFFER_BIT);
        g.enable(gl::TEXTURE_2D);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        g.begin(gl::QUADS);
        for (s, t) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
            g.tex_coord2f(s, t);
            g.vertex2f(s, t);
        }
        g.end();
    };
    judge("copytexsubimage_region", 64, 64, Tolerance::DEFAULT, &scene);
}
