//! Texgen, cube maps, glCopyTexImage2D and environment mapping, each scene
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
        let scene = move |mode: u32| {
            move |g: &mut dyn Gl| {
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
            }
        };
        // Control: another generation mode (OBJECT_LINEAR and EYE_LINEAR agree under this
        // identity modelview, so both are checked against SPHERE_MAP).
        let other = if mode == gl::SPHERE_MAP { gl::OBJECT_LINEAR } else { gl::SPHERE_MAP };
        judge(&format!("texgen_{mode:x}"), 50, 50, Tolerance::DEFAULT, &scene(mode), &scene(other));
    }
}

#[test]
fn eye_plane_uses_the_modelview_of_specification_time() {
    // `pushed`: the planes are specified under the pushed transform; the control specifies
    // them after the pop, as an implementation that applied the draw-time matrix would.
    let scene = |pushed: bool| {
        move |g: &mut dyn Gl| {
            ortho_sphere_view(g);
            checker_texture(g, 64, 4);
            g.push_matrix();
            g.translate_f(2.0, 1.0, 0.0);
            g.rotate_f(30.0, 0.0, 0.0, 1.0);
            g.scale_f(1.5, 0.5, 1.0);
            let planes = |g: &mut dyn Gl| {
                g.tex_gen_i(gl::S, gl::TEXTURE_GEN_MODE, gl::EYE_LINEAR as i32);
                g.tex_gen_i(gl::T, gl::TEXTURE_GEN_MODE, gl::EYE_LINEAR as i32);
                g.tex_gen_fv(gl::S, gl::EYE_PLANE, &[0.1, 0.0, 0.0, 0.5]);
                g.tex_gen_fv(gl::T, gl::EYE_PLANE, &[0.0, 0.1, 0.02, 0.5]);
            };
            if pushed {
                planes(g);
            }
            g.pop_matrix();
            if !pushed {
                planes(g);
            }
            g.rotate_f(-20.0, 0.0, 1.0, 0.0);
            g.enable(gl::TEXTURE_GEN_S);
            g.enable(gl::TEXTURE_GEN_T);
            g.begin(gl::QUADS);
            g.vertex2f(-9.0, -9.0);
            g.vertex2f(9.0, -9.0);
            g.vertex2f(9.0, 9.0);
            g.vertex2f(-9.0, 9.0);
            g.end();
        }
    };
    judge("texgen_eye_plane_time", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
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
                let scene = move |mode: u32, texmat: bool| {
                    move |g: &mut dyn Gl| {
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
                    }
                };
                // Control: without the texture matrix where there is one, else the other mode.
                let control = if texmat {
                    scene(mode, false)
                } else {
                    scene(if mode == gl::REFLECTION_MAP { gl::NORMAL_MAP } else { gl::REFLECTION_MAP }, false)
                };
                judge(
                    &format!("cube_{mode:x}_texmat{texmat}_{filter:x}"),
                    W,
                    H,
                    Tolerance::DEFAULT,
                    &scene(mode, texmat),
                    &control,
                );
            }
        }
    }
}

#[test]
fn explicit_cube_coordinates_hit_each_face_the_right_way_up() {
    // glean texCube part 1: a quad per face with glTexCoord3f at ±0.99 (piglit's corners).
    // `swap`: the control points each quad at the opposite face (+X ↔ −X, …).
    let scene = |swap: bool| {
        move |g: &mut dyn Gl| {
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
                    let [x, y, z] = corner(if swap { f ^ 1 } else { f }, s, t);
                    g.tex_coord3f(x, y, z);
                    g.vertex2f(f as f32 + s, t);
                }
                g.end();
            }
        }
    };
    let (ours, _) = judge("cube_explicit_faces", 192, 32, Tolerance::DEFAULT, &scene(false), &scene(true));
    for (f, c) in FACE_COLORS.iter().enumerate() {
        // Lower-left quadrant holds the white marker (texel rows t < 1/4, s < 1/2).
        assert_color(&format!("face {f} marker"), probe(&ours, f as u32 * 32 + 4, 2), [255, 255, 255, 255], 1);
        assert_color(&format!("face {f} colour"), probe(&ours, f as u32 * 32 + 24, 24), *c, 1);
    }
}

#[test]
fn normalization_cube_map_with_nearest() {
    // `z`: the directions' z; the control flips it, so each direction's major axis and
    // face change (a sign error in the face selection).
    let scene = |z: f32| {
        move |g: &mut dyn Gl| {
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
                        let (sc, tc) =
                            (2.0 * (x as f32 + 0.5) / n as f32 - 1.0, 2.0 * (y as f32 + 0.5) / n as f32 - 1.0);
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
                g.tex_coord3f(3.0 * x, 2.0 * y, z);
                g.vertex2f(x, y);
            }
            g.end();
        }
    };
    judge("cube_normalization", 64, 64, Tolerance::DEFAULT, &scene(1.0), &scene(-1.0));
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

/// The control of the dynamic cube-map scenes: the copy path with each face copied into
/// its opposite's target (+X ↔ −X, −Z ↔ +Z, +Y ↔ −Y), a face-order mistake. (Capturing
/// the faces upside down changed only 0.63 % of the pixels, too close to the bar.)
fn dynamic_cube_scene_upside_down(g: &mut dyn Gl, cm: i32) {
    let tex = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_CUBE_MAP, tex);
    g.enable(gl::DEPTH_TEST);
    for (i, (dir, up, _)) in SLIDE_FACES.iter().enumerate() {
        face_camera(g, cm, *dir, *up);
        environment(g);
        g.copy_tex_image_2d(SLIDE_FACES[i ^ 1].2, 0, gl::RGB, 0, 0, cm, cm, 0);
    }
    mirror_pass(g, W, H, 0.0);
}

#[test]
fn dynamic_cube_map_seven_passes() {
    judge("dynamic_cube_7pass", W, H, Tolerance::DEFAULT, &|g| dynamic_cube_scene(g, 64), &|g| {
        dynamic_cube_scene_upside_down(g, 64)
    });
}

#[test]
fn copy_tex_image_into_2d_and_every_cube_face() {
    // `dx`: added to every copy's source x; the control reads 8 pixels further right.
    let scene = |dx: i32| {
        move |g: &mut dyn Gl| {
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
            g.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA, 8 + dx, 4, 32, 24, 0);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
            let tc = g.gen_textures(1)[0];
            g.bind_texture(gl::TEXTURE_CUBE_MAP, tc);
            for f in 0..6 {
                let internal = [gl::RGB, gl::RGBA, gl::LUMINANCE, gl::LUMINANCE_ALPHA, gl::RGB, gl::INTENSITY][f];
                g.copy_tex_image_2d(
                    gl::TEXTURE_CUBE_MAP_POSITIVE_X + f as u32,
                    0,
                    internal,
                    4 * f as i32 + dx,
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
        }
    };
    judge("copyteximage_2d_and_faces", 96, 64, Tolerance::DEFAULT, &scene(0), &scene(8));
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
    let (direct, _) =
        judge("dynamic_cube_direct", W, H, Tolerance::DEFAULT, &|g| dynamic_cube_scene_fbo(g, 64), &|g| {
            dynamic_cube_scene_upside_down(g, 64)
        });
    let copy = render_ffvk(W, H, &|g| dynamic_cube_scene(g, 64));
    let (c, _) = compare(&direct, &copy, &Tolerance::DEFAULT);
    assert_eq!(c.max_diff, 0, "direct and copy paths must build the same cube map: {c:?}");
}

#[test]
fn render_to_a_2d_texture_then_sample_it() {
    // `flip`: the control samples the rendered texture upside down (t → 1 − t), the
    // classic render-to-texture orientation bug.
    let scene = |flip: bool| {
        move |g: &mut dyn Gl| {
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
                g.tex_coord2f(s, if flip { 1.0 - t } else { t });
                g.vertex2f(s * 1.6 - 0.8, t * 1.6 - 0.8);
            }
            g.end();
        }
    };
    judge("render_to_texture_2d", 64, 64, Tolerance::DEFAULT, &scene(false), &scene(true));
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
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    let stats = ctx.backend().stats();
    teardown(ctx, &log);
    // The reference: the slides' copy path of the same scene on real GL.
    let reference = render_ref(W, H, &|g| dynamic_cube_scene(g, cm));
    let (c, diff) = compare(&layered, &reference, &Tolerance::DEFAULT);
    let dir = out_dir("layered_capture");
    let _ = layered.save(dir.join("layered.png"));
    let _ = reference.save(dir.join("llvmpipe_copy_path.png"));
    let _ = diff.save(dir.join("diff.png"));
    println!("layered (ffvk) vs copy path (real GL): {c:?}; renderings {}", stats.renderings);
    assert!(within(&c, &Tolerance::DEFAULT), "layered capture differs from real GL's copy path: {c:?}");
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

/// `flip`: the control, which samples the generated sphere map upside down (texture
/// matrix t → 1 − t).
fn sphere_map_scene_with(g: &mut dyn Gl, flip: bool) {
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
    if flip {
        g.matrix_mode(gl::TEXTURE);
        g.translate_f(0.0, 1.0, 0.0);
        g.scale_f(1.0, -1.0, 1.0);
        g.matrix_mode(gl::MODELVIEW);
    }
    sphere(g, 1.5, 64, 32);
}

fn sphere_map_scene(g: &mut dyn Gl) {
    sphere_map_scene_with(g, false);
}

/// The marked cube map on the mirror sphere through `mode` (REFLECTION_MAP: the
/// reference of the sphere-map and dual-paraboloid tests; NORMAL_MAP: its control).
fn cube_reference_scene_with(g: &mut dyn Gl, mode: u32) {
    let _cube = cube_map(g, 32, gl::LINEAR);
    mirror_sphere_view(g);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
    reflection_texgen(g);
    for c in [gl::S, gl::T, gl::R] {
        g.tex_gen_i(c, gl::TEXTURE_GEN_MODE, mode as i32);
    }
    g.enable(gl::TEXTURE_CUBE_MAP);
    sphere(g, 1.5, 64, 32);
}

fn cube_reference_scene(g: &mut dyn Gl) {
    cube_reference_scene_with(g, gl::REFLECTION_MAP);
}

/// `swap`: the control, with the front and back maps exchanged.
fn dual_paraboloid_scene_with(g: &mut dyn Gl, swap: bool) {
    let cube = cube_map(g, 32, gl::LINEAR);
    let front = generate_map(g, cube, 128, &|g, c| ffvk_gl::envmap::draw_paraboloid_from_cube(g, c, true, 64));
    let back = generate_map(g, cube, 128, &|g, c| ffvk_gl::envmap::draw_paraboloid_from_cube(g, c, false, 64));
    let (front, back) = if swap { (back, front) } else { (front, back) };
    mirror_sphere_view(g);
    ffvk_gl::envmap::setup_dual_paraboloid(g, front, back, glam::Mat4::IDENTITY);
    // The look-up's alpha is the front disc mask: keep the framebuffer opaque.
    g.color_mask(true, true, true, false);
    sphere(g, 1.5, 64, 32);
    g.color_mask(true, true, true, true);
    ffvk_gl::envmap::teardown_dual_paraboloid(g);
}

fn dual_paraboloid_scene(g: &mut dyn Gl) {
    dual_paraboloid_scene_with(g, false);
}

/// Pixels the mirror sphere covers: radius 1.5 at distance 6 under a 40° perspective in
/// 128²: silhouette half-angle asin(1.5/6), projected radius (64 / tan 20°)·tan(asin 0.25)
/// = 45.4 px, area π·45.4² ≈ 6476 px.
fn sphere_area() -> f64 {
    let f = (H as f64 / 2.0) / 20f64.to_radians().tan();
    let r = f * (1.5f64 / 6.0).asin().tan();
    std::f64::consts::PI * r * r
}

/// How an environment-mapped sphere image differs from a reference over the sphere.
#[derive(Debug)]
struct EnvError {
    /// Pixels compared (those not black in both images).
    n: f64,
    /// Mean RGB difference (/255).
    mean: f64,
    /// Mean over the rim band, where dual-paraboloid seams sit.
    rim: f64,
    /// Largest RGB difference.
    max: f64,
    /// Fraction of compared pixels off by more than 32/255.
    over: f64,
    /// Fraction of compared pixels off by more than 96/255.
    far: f64,
}

/// Per-pixel error of `img` against `reference` over the sphere; asserts the compared area
/// is the sphere's (so two black images cannot pass).
fn error_vs_cube(what: &str, img: &image::RgbaImage, reference: &image::RgbaImage) -> EnvError {
    let (mut sum, mut n, mut rim_sum, mut rim_n, mut max, mut over, mut far) =
        (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let c = W as f64 / 2.0;
    for (x, y, p) in img.enumerate_pixels() {
        let q = reference.get_pixel(x, y);
        if q.0[..3] == [0, 0, 0] && p.0[..3] == [0, 0, 0] {
            continue; // background
        }
        let d = (0..3).map(|k| p.0[k].abs_diff(q.0[k]) as f64).sum::<f64>() / 3.0;
        sum += d;
        n += 1.0;
        max = max.max(d);
        if d > 32.0 {
            over += 1.0;
        }
        if d > 96.0 {
            far += 1.0;
        }
        let r = ((x as f64 - c).powi(2) + (y as f64 - c).powi(2)).sqrt() / (c * 0.62);
        if (0.55..0.85).contains(&r) {
            rim_sum += d;
            rim_n += 1.0;
        }
    }
    let e = EnvError {
        n,
        mean: sum / n.max(1.0),
        rim: rim_sum / rim_n.max(1.0),
        max,
        over: over / n.max(1.0),
        far: far / n.max(1.0),
    };
    println!("{what}: {e:?} (sphere area {:.0} px)", sphere_area());
    let area = sphere_area();
    assert!(
        (0.95 * area..=1.05 * area).contains(&e.n),
        "{what}: {} pixels compared, the sphere covers {area:.0}: a sphere is missing from an image",
        e.n
    );
    e
}

// Bounds of the resampling tests (see the note above them), each about 1.5× what
// llvmpipe and lavapipe give today (measured: mean / > 32 / > 96 / max):
// sphere map 3.09 / 3.6 % / 0.74 % / 169; two-unit dual paraboloid 2.33 / 2.2 % / 0.70 %
// / 160; direct dual-paraboloid look-up 2.37 / 2.9 % / 0.46 % / 157; paraboloids rendered
// directly vs built from a cube 3.33 / 3.1 % / 0.03 % / 99. A look-up through the wrong
// face, an unflipped map or a missing seam blend moves whole regions by > 96 and fails
// these at once (the controls of the judged scenes differ in 20–28 % of the pixels).
const SPHERE_MEAN: f64 = 4.5;
const SPHERE_OVER: f64 = 0.055;
const SPHERE_FAR: f64 = 0.012;
const DP_MEAN: f64 = 3.5;
const DP_OVER: f64 = 0.045;
const DP_FAR: f64 = 0.011;
const DIRECT_CAPTURE_MEAN: f64 = 5.0;
const DIRECT_CAPTURE_OVER: f64 = 0.045;
const DIRECT_CAPTURE_FAR: f64 = 0.005;
/// Largest RGB-mean difference anywhere: a white marker next to a saturated face colour
/// (two channels 255 apart, one 0) is 170 apart, which a smeared edge can reach but not
/// pass by much.
const MAX_EDGE: f64 = 192.0;

/// The real-GL image of the marked cube map on the mirror sphere, judged once here.
fn cube_reference() -> image::RgbaImage {
    render_ref(W, H, &cube_reference_scene)
}

#[test]
fn cube_map_reference_scene_matches_real_gl() {
    judge("cube_reference", W, H, Tolerance::DEFAULT, &cube_reference_scene, &|g| {
        cube_reference_scene_with(g, gl::NORMAL_MAP)
    });
}

// The map-resampling tests below compare a sphere map or dual-paraboloid maps built from
// the 32² cube map (128² maps, LINEAR both ways) with the cube map sampled directly, on
// real GL. The two parameterisations resample differently: every texel of the map
// blends up to four cube texels, and is blended again on look-up, so the colour edges of
// the marked cube map (saturated colours against white markers, up to 255 apart) are
// smeared over about one map texel = 0.7–2.8 sphere pixels. The error is therefore
// confined to a band along the edges: the bounds are a mean and a fraction of pixels
// off by more than 32/255, each with a measured margin, not the project bar.

#[test]
fn sphere_map_generated_from_a_cube_map() {
    let (ours, _) =
        judge("sphere_map_from_cube", W, H, Tolerance::DEFAULT, &sphere_map_scene, &|g| sphere_map_scene_with(g, true));
    let e = error_vs_cube("sphere map vs cube map (real GL)", &ours, &cube_reference());
    assert!(
        e.mean < SPHERE_MEAN && e.over < SPHERE_OVER && e.far < SPHERE_FAR && e.max <= MAX_EDGE,
        "the sphere map reproduces the cube map: {e:?}"
    );
}

#[test]
fn dual_paraboloid_one_pass_two_units() {
    let (ours, _) = judge("dual_paraboloid", W, H, Tolerance::DEFAULT, &dual_paraboloid_scene, &|g| {
        dual_paraboloid_scene_with(g, true)
    });
    let cube = cube_reference();
    let _ = cube.save(out_dir("dual_paraboloid").join("cube_reference.png"));
    let e = error_vs_cube("dual paraboloid vs cube map (real GL)", &ours, &cube);
    assert!(
        e.mean < DP_MEAN && e.over < DP_OVER && e.far < DP_FAR && e.max <= MAX_EDGE,
        "the dual-paraboloid look-up reproduces the cube map: {e:?}"
    );
}

#[test]
fn sampling_uniformity_table() {
    use ffvk_gl::envmap::{sampling_stats, MapKind};
    println!("| map (n = 128) | texels/sr min | max | max/min | max anisotropy |");
    for (kind, name) in
        [(MapKind::Cube, "cube"), (MapKind::Sphere, "sphere"), (MapKind::DualParaboloid, "dual paraboloid")]
    {
        let s = sampling_stats(kind, 128);
        let ratio = s.max_texels_per_sr / s.min_texels_per_sr;
        println!(
            "| {name} | {:.0} | {:.0} | {ratio:.2} | {:.2} |",
            s.min_texels_per_sr, s.max_texels_per_sr, s.max_anisotropy
        );
        // The analytic answers: a cube face's density varies by (1+1+1)^(3/2) = 5.196 from
        // centre to corner; a paraboloid's by (1+1)^2 = 4 from centre to rim; the sphere
        // map is equal-area (ratio 1) but stretches rim texels thin.
        match kind {
            MapKind::Cube => assert!((ratio - 5.196).abs() < 0.2 && s.max_anisotropy < 1.6, "{s:?}"),
            MapKind::DualParaboloid => assert!((ratio - 4.0).abs() < 0.2 && s.max_anisotropy < 1.2, "{s:?}"),
            MapKind::Sphere => assert!(ratio < 1.5 && s.max_anisotropy > 5.0, "{s:?}"),
        }
    }
}

#[test]
fn the_slides_copies_are_elided_into_render_to_face() {
    let (mut ctx, log) = validated_context(W, H);
    dynamic_cube_scene(&mut ctx, 64);
    let img = ffvk::snapshot(&mut ctx, W, H).expect("snapshot");
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    let stats = ctx.backend().stats();
    teardown(ctx, &log);
    assert_eq!(stats.elided_copies, 6, "all six glCopyTexImage2D calls render straight into the faces: {stats:?}");
    // And the image is still the reference one.
    let reference = render_ref(W, H, &|g| dynamic_cube_scene(g, 64));
    let (c, _) = compare(&img, &reference, &Tolerance::DEFAULT);
    assert!(within(&c, &Tolerance::DEFAULT), "{c:?}");
}

/// The slides' scene drawn into a framebuffer object (RGBA8 colour texture, DEPTH_COMPONENT24
/// renderbuffer; the object stays bound, so the snapshot reads it) — how the benchmark
/// trace's program draws (crates/ffvk-replay/tests/c/common.h).
fn dynamic_cube_scene_in_fbo(g: &mut dyn Gl) {
    let color = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, color);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA8 as i32, W as i32, H as i32, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
    g.bind_texture(gl::TEXTURE_2D, 0);
    let rb = g.gen_renderbuffers(1)[0];
    g.bind_renderbuffer(gl::RENDERBUFFER, rb);
    g.renderbuffer_storage(gl::RENDERBUFFER, gl::DEPTH_COMPONENT24, W as i32, H as i32);
    let fbo = g.gen_framebuffers(1)[0];
    g.bind_framebuffer(gl::FRAMEBUFFER, fbo);
    g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, color, 0);
    g.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::RENDERBUFFER, rb);
    assert_eq!(g.check_framebuffer_status(gl::FRAMEBUFFER), gl::FRAMEBUFFER_COMPLETE);
    dynamic_cube_scene(g, 64);
}

#[test]
fn the_slides_copies_from_a_framebuffer_object_are_elided_too() {
    let (mut ctx, log) = validated_context(W, H);
    dynamic_cube_scene_in_fbo(&mut ctx);
    let img = ffvk::snapshot(&mut ctx, W, H).expect("snapshot");
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    let stats = ctx.backend().stats();
    teardown(ctx, &log);
    assert_eq!(stats.elided_copies, 6, "the six copies out of the FBO render straight into the faces: {stats:?}");
    let reference = render_ref(W, H, &dynamic_cube_scene_in_fbo);
    let (c, diff) = compare(&img, &reference, &Tolerance::DEFAULT);
    if !within(&c, &Tolerance::DEFAULT) {
        let dir = out_dir("dynamic_cube_fbo_elided");
        let _ = (img.save(dir.join("ffvk.png")), reference.save(dir.join("ref.png")), diff.save(dir.join("diff.png")));
    }
    assert!(within(&c, &Tolerance::DEFAULT), "{c:?}");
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
    let mut r = ref_gl(32, 32);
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

/// Real GL's version of the paraboloid pipeline: the sky and six cubes captured into a
/// 128² cube map by the slides' copy path, the two paraboloid maps drawn from it and
/// copied, then the two-unit look-up on the mirror sphere.
fn paraboloid_maps_from_copied_cube(g: &mut dyn Gl) {
    let size = 128;
    let cube = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_CUBE_MAP, cube);
    g.enable(gl::DEPTH_TEST);
    for (dir, up, face) in SLIDE_FACES {
        face_camera(g, size, dir, up);
        sky_and_environment(g);
        g.copy_tex_image_2d(face, 0, gl::RGBA, 0, 0, size, size, 0);
    }
    g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
    let maps = g.gen_textures(2);
    for (t, front) in [(maps[0], true), (maps[1], false)] {
        g.viewport(0, 0, size, size);
        g.clear_color(0.0, 0.0, 0.0, 0.0);
        g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        g.disable(gl::DEPTH_TEST);
        ffvk_gl::envmap::draw_paraboloid_from_cube(g, cube, front, 64);
        g.bind_texture(gl::TEXTURE_2D, t);
        g.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA, 0, 0, size, size, 0);
        g.enable(gl::DEPTH_TEST);
    }
    dp_lookup(g, maps[0], maps[1]);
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
        assert_eq!(ctx.get_error(), gl::NO_ERROR);
        teardown(ctx, &log);
        img
    };
    let direct = render(true);
    let from_cube = render(false);
    let reference = render_ref(W, H, &paraboloid_maps_from_copied_cube);
    let dir = out_dir("paraboloid_capture");
    let _ = direct.save(dir.join("direct.png"));
    let _ = from_cube.save(dir.join("from_cube.png"));
    let _ = reference.save(dir.join("llvmpipe_from_copied_cube.png"));
    // ffvk's capture-then-resample path is real GL's copy-then-resample path: the bar.
    let (c, _) = compare(&from_cube, &reference, &Tolerance::DEFAULT);
    println!("paraboloid maps from ffvk's cube capture vs real GL's copied cube: {c:?}");
    assert!(within(&c, &Tolerance::DEFAULT), "maps built from a captured cube differ from real GL: {c:?}");
    // Rendering the paraboloids directly skips one resampling (the cube), so it differs
    // from the reference by that resampling along the cube edges and the sky's
    // tessellation: bounded like the map tests above.
    let e = error_vs_cube("paraboloid maps rendered directly vs real GL's from a cube", &direct, &reference);
    assert!(
        e.mean < DIRECT_CAPTURE_MEAN && e.over < DIRECT_CAPTURE_OVER && e.far < DIRECT_CAPTURE_FAR && e.max <= 128.0,
        "direct paraboloid rendering reproduces the maps built from a cube: {e:?}"
    );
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
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    teardown(ctx, &log);
    // The two-unit construction, as judged against real GL in dual_paraboloid_one_pass_two_units.
    let two_unit = render_ref(W, H, &dual_paraboloid_scene);
    let cube_ref = cube_reference();
    let _ = direct.save(out_dir("dual_paraboloid_direct").join("direct.png"));
    let d = error_vs_cube("direct look-up (ffvk) vs the cube map (real GL)", &direct, &cube_ref);
    let t = error_vs_cube("two-unit look-up (real GL) vs the cube map (real GL)", &two_unit, &cube_ref);
    assert!(
        d.mean < DP_MEAN && d.over < DP_OVER && d.far < DP_FAR && d.max <= MAX_EDGE,
        "the direct look-up reproduces the cube map: {d:?}"
    );
    assert!(d.rim <= t.rim + 0.5, "the direct look-up is no worse at the rim: {} vs {}", d.rim, t.rim);
}

#[test]
fn mipmapped_cube_map_on_a_sphere() {
    for filter in [gl::NEAREST_MIPMAP_NEAREST, gl::LINEAR_MIPMAP_LINEAR] {
        // Control: LINEAR, level 0 only, so the higher levels must show.
        let scene = move |filter: u32| {
            move |g: &mut dyn Gl| {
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
            }
        };
        judge(&format!("cube_mipmapped_{filter:x}"), 96, 96, Tolerance::DEFAULT, &scene(filter), &scene(gl::LINEAR));
    }
}

#[test]
fn copy_tex_sub_image_updates_a_region() {
    // `swap`: the control exchanges the first copy's texel offsets (x ↔ y).
    let scene = |swap: bool| {
        move |g: &mut dyn Gl| {
            g.matrix_mode(gl::PROJECTION);
            g.load_identity();
            g.ortho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
            let t = g.gen_textures(1)[0];
            g.bind_texture(gl::TEXTURE_2D, t);
            let grey: Vec<u8> = (0..32 * 32).flat_map(|_| [90u8, 90, 90, 255]).collect();
            g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 32, 32, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&grey));
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
            // Draw a gradient, copy a 12x10 region at (5, 3) into texel (8, 16), and a 10x6
            // one at (2, 20) into texel (0, 0). Both sources lie inside the window: GL 2.1
            // §3.8.2 leaves texels copied from outside it undefined.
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
            let (xo, yo) = if swap { (16, 8) } else { (8, 16) };
            g.copy_tex_sub_image_2d(gl::TEXTURE_2D, 0, xo, yo, 5, 3, 12, 10);
            g.copy_tex_sub_image_2d(gl::TEXTURE_2D, 0, 0, 0, 2, 20, 10, 6);
            g.clear(gl::COLOR_BUFFER_BIT);
            g.enable(gl::TEXTURE_2D);
            g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
            g.begin(gl::QUADS);
            for (s, t) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
                g.tex_coord2f(s, t);
                g.vertex2f(s, t);
            }
            g.end();
        }
    };
    judge("copytexsubimage_region", 64, 64, Tolerance::DEFAULT, &scene(false), &scene(true));
}

/// Texgen is vertex-stage state: turning it on compiles a new vertex shader and pipeline
/// but reuses the fragment shader (the key has a vertex and a fragment half).
#[test]
fn a_texgen_change_reuses_the_fragment_shader() {
    let (mut ctx, log) = validated_context(W, H);
    checker_texture(&mut ctx, 8, 2);
    ctx.enable(gl::TEXTURE_2D);
    ortho_window(&mut ctx, W, H);
    let quad = |g: &mut ffvk::Context| {
        window_quad(g, 0.0, 0.0, W as f32, H as f32);
        g.finish();
    };
    quad(&mut ctx);
    let before = ctx.backend().stats();
    ctx.tex_gen_i(gl::S, gl::TEXTURE_GEN_MODE, gl::OBJECT_LINEAR as i32);
    ctx.enable(gl::TEXTURE_GEN_S);
    quad(&mut ctx);
    let after = ctx.backend().stats();
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    teardown(ctx, &log);
    assert_eq!(after.vertex_shaders, before.vertex_shaders + 1, "texgen compiles a vertex shader");
    assert_eq!(after.fragment_shaders, before.fragment_shaders, "and reuses the fragment shader");
    assert_eq!(after.pipelines, before.pipelines + 1);
}

/// A copy whose source region was not cleared at the start of the rendering before it: a
/// texture upload between the glClear and the draws ends that rendering, so the draws that
/// the copy reads start from the cleared framebuffer (red, depth 0.3), not from a clear
/// inside their own rendering. Rendering them straight into the texture (copy elision)
/// would start from the texture's old contents and the elision's own depth image instead.
/// `first`: the first clear's colour and depth (the control clears black at depth 1.0).
fn copy_of_an_uncleared_segment(g: &mut dyn Gl, first: ([f32; 3], f64)) {
    let (other, tex) = {
        let t = g.gen_textures(2);
        (t[0], t[1])
    };
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.enable(gl::DEPTH_TEST);
    let ([r, gr, b], d) = first;
    g.clear_color(r, gr, b, 1.0);
    g.clear_depth(d);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    // The upload is a transfer: the draws below form a rendering of their own.
    g.bind_texture(gl::TEXTURE_2D, other);
    g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA8 as i32, 1, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&[255; 4]));
    g.viewport(0, 0, 64, 64);
    // Green passes the depth test (window depth 0.1 < 0.3), blue fails it (0.5).
    for (x0, y0, z, c) in [(-1.0f32, -1.0f32, -0.8f32, [0.0, 1.0, 0.0]), (0.0, 0.0, 0.0, [0.0, 0.0, 1.0])] {
        g.color3f(c[0], c[1], c[2]);
        g.begin(gl::QUADS);
        for (x, y) in [(x0, y0), (x0 + 1.0, y0), (x0 + 1.0, y0 + 1.0), (x0, y0 + 1.0)] {
            g.vertex3f(x, y, z);
        }
        g.end();
    }
    g.bind_texture(gl::TEXTURE_2D, tex);
    g.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::RGB, 0, 0, 64, 64, 0);
    // A full clear right after the copy: the pattern the elision looks for.
    g.clear_color(0.0, 0.0, 0.0, 1.0);
    g.clear_depth(1.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    g.viewport(0, 0, W as i32, H as i32);
    g.disable(gl::DEPTH_TEST);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
    g.enable(gl::TEXTURE_2D);
    g.color3f(1.0, 1.0, 1.0);
    g.begin(gl::QUADS);
    for (x, y) in [(-1.0f32, -1.0f32), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        g.tex_coord2f((x + 1.0) / 2.0, (y + 1.0) / 2.0);
        g.vertex3f(x * 0.9, y * 0.9, 0.0);
    }
    g.end();
    g.disable(gl::TEXTURE_2D);
}

#[test]
fn a_copy_of_draws_without_their_own_clear_keeps_the_framebuffer_contents() {
    let (img, _) = judge(
        "copy_uncleared_segment",
        W,
        H,
        Tolerance::DEFAULT,
        &|g| copy_of_an_uncleared_segment(g, ([1.0, 0.0, 0.0], 0.3)),
        &|g| copy_of_an_uncleared_segment(g, ([0.0, 0.0, 0.0], 1.0)),
    );
    // Under validation (sync validation on), the copy is not elided: the draws' rendering
    // did not begin with the clear.
    let (mut ctx, log) = validated_context(W, H);
    copy_of_an_uncleared_segment(&mut ctx, ([1.0, 0.0, 0.0], 0.3));
    let again = ffvk::snapshot(&mut ctx, W, H).expect("snapshot");
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    let stats = ctx.backend().stats();
    teardown(ctx, &log);
    assert_eq!(stats.elided_copies, 0, "{stats:?}");
    assert_eq!(img, again);
}
