//! Stencil (func/op/mask, separate faces, clears, FBO stencil), user clip planes, the logic
//! op and glDrawBuffer/glReadBuffer, each rendered by ffvk and real GL (llvmpipe) with a
//! negative control, and their glGet / glIsEnabled / PushAttrib / display-list state and
//! errors compared with real GL's.

use ffvk::{gl, Gl};
use ffvk_gl::stencil::{DECR_WRAP, INCR_WRAP, STENCIL_BACK_FUNC, STENCIL_BACK_REF, STENCIL_BACK_WRITEMASK};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const W: u32 = 160;
const H: u32 = 120;

fn ortho(g: &mut dyn Gl) {
    g.viewport(0, 0, W as i32, H as i32);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.ortho(0.0, W as f64, 0.0, H as f64, -1.0, 1.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
}

fn quad(g: &mut dyn Gl, x0: f32, y0: f32, x1: f32, y1: f32) {
    g.begin(gl::QUADS);
    for (x, y) in [(x0, y0), (x1, y0), (x1, y1), (x0, y1)] {
        g.vertex2f(x, y);
    }
    g.end();
}

fn clear_all(g: &mut dyn Gl) {
    g.clear_color(0.1, 0.12, 0.2, 1.0);
    g.clear_stencil(0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
}

/// Draws one colour per stencil value 0..=4 and 255 (EQUAL tests over the whole window).
fn show_stencil(g: &mut dyn Gl) {
    g.enable(gl::STENCIL_TEST);
    g.stencil_op(gl::KEEP, gl::KEEP, gl::KEEP);
    g.stencil_mask(0xFF);
    let colours = [
        (0, [0.0, 0.0, 0.0]),
        (1, [1.0, 0.2, 0.2]),
        (2, [0.2, 1.0, 0.2]),
        (3, [0.2, 0.2, 1.0]),
        (4, [1.0, 1.0, 0.2]),
        (0xFE, [0.2, 1.0, 1.0]),
        (0xFF, [1.0, 0.2, 1.0]),
    ];
    for (v, [r, gg, b]) in colours {
        g.stencil_func(gl::EQUAL, v, 0xFF);
        g.color3f(r, gg, b);
        quad(g, 0.0, 0.0, W as f32, H as f32);
    }
    g.disable(gl::STENCIL_TEST);
}

/// The classic stencil-masked draw (planar reflections): a floor shape is drawn into the
/// stencil only, then a scene drawn where stencil == 1 is confined to it. Control: the
/// second draw without the test.
#[test]
fn stencil_masked_draw() {
    let scene = |test: bool| {
        move |g: &mut dyn Gl| {
            clear_all(g);
            ortho(g);
            g.enable(gl::STENCIL_TEST);
            g.stencil_func(gl::ALWAYS, 1, 0xFF);
            g.stencil_op(gl::KEEP, gl::KEEP, gl::REPLACE);
            g.color_mask(false, false, false, false);
            g.begin(gl::TRIANGLES);
            g.vertex2f(20.0, 10.0);
            g.vertex2f(140.0, 30.0);
            g.vertex2f(70.0, 110.0);
            g.end();
            g.color_mask(true, true, true, true);
            if !test {
                g.disable(gl::STENCIL_TEST);
            }
            g.stencil_func(gl::EQUAL, 1, 0xFF);
            g.stencil_op(gl::KEEP, gl::KEEP, gl::KEEP);
            g.color3f(0.9, 0.6, 0.1);
            quad(g, 40.0, 20.0, 130.0, 100.0);
            // The reference value changes between consecutive draws (dynamic state).
            g.stencil_func(gl::NOTEQUAL, 1, 0xFF);
            g.color3f(0.2, 0.5, 0.9);
            quad(g, 0.0, 50.0, 160.0, 70.0);
        }
    };
    judge("stencil_masked_draw", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// Stencil, logic-op and clip-plane calls compiled into a display list act when it is
/// called (the clip plane transformed by the modelview current at call time). Control: the
/// list compiled without them.
#[test]
fn fragment_state_in_display_list() {
    let scene = |listed: bool| {
        move |g: &mut dyn Gl| {
            clear_all(g);
            ortho(g);
            let l = g.gen_lists(1);
            g.new_list(l, gl::COMPILE);
            if listed {
                g.stencil_func(gl::ALWAYS, 2, 0xFF);
                g.stencil_op(gl::KEEP, gl::KEEP, gl::REPLACE);
                g.clip_plane(gl::CLIP_PLANE0, [1.0, 0.0, 0.0, -30.0]);
                g.logic_op(gl::XOR);
            }
            g.end_list();
            g.enable(gl::STENCIL_TEST);
            g.enable(gl::CLIP_PLANE0);
            g.enable(gl::COLOR_LOGIC_OP);
            g.translate_f(10.0, 0.0, 0.0);
            g.call_list(l);
            g.load_identity();
            g.color3f(0.6, 0.3, 0.9);
            quad(g, 0.0, 20.0, 120.0, 100.0);
            g.disable(gl::CLIP_PLANE0);
            g.disable(gl::COLOR_LOGIC_OP);
            g.stencil_func(gl::EQUAL, 2, 0xFF);
            g.stencil_op(gl::KEEP, gl::KEEP, gl::KEEP);
            g.color3f(0.9, 0.9, 0.2);
            quad(g, 60.0, 0.0, 160.0, 60.0);
            g.disable(gl::STENCIL_TEST);
        }
    };
    judge("fragment_state_list", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// INCR, DECR, INVERT, INCR_WRAP, DECR_WRAP, ZERO over overlapping quads, with the depth
/// test deciding between the depth-fail and pass operations. Control: all KEEP.
#[test]
fn stencil_operations() {
    let scene = |ops: bool| {
        move |g: &mut dyn Gl| {
            clear_all(g);
            ortho(g);
            g.enable(gl::STENCIL_TEST);
            g.stencil_func(gl::ALWAYS, 0, 0xFF);
            g.color_mask(false, false, false, false);
            let op = |g: &mut dyn Gl, o: GLenum| {
                if ops {
                    g.stencil_op(gl::KEEP, gl::KEEP, o)
                } else {
                    g.stencil_op(gl::KEEP, gl::KEEP, gl::KEEP)
                }
            };
            op(g, gl::INCR);
            for i in 0..4 {
                quad(g, 10.0 + 10.0 * i as f32, 10.0, 100.0, 110.0);
            }
            op(g, gl::DECR);
            quad(g, 0.0, 60.0, 45.0, 120.0);
            op(g, DECR_WRAP);
            quad(g, 110.0, 10.0, 150.0, 50.0);
            op(g, INCR_WRAP);
            quad(g, 110.0, 60.0, 150.0, 110.0);
            quad(g, 110.0, 60.0, 130.0, 110.0);
            op(g, gl::INVERT);
            quad(g, 60.0, 0.0, 80.0, 30.0);
            op(g, gl::ZERO);
            quad(g, 85.0, 80.0, 95.0, 120.0);
            // Depth-fail operation: behind a depth-written quad, REPLACE with 3.
            g.enable(gl::DEPTH_TEST);
            g.stencil_op(gl::KEEP, if ops { gl::REPLACE } else { gl::KEEP }, gl::KEEP);
            g.stencil_func(gl::ALWAYS, 3, 0xFF);
            g.begin(gl::QUADS);
            for (x, y) in [(20.0, 20.0), (50.0, 20.0), (50.0, 50.0), (20.0, 50.0)] {
                g.vertex3f(x, y, 0.5);
            }
            g.end();
            g.depth_func(gl::GREATER);
            quad(g, 30.0, 30.0, 70.0, 45.0);
            g.disable(gl::DEPTH_TEST);
            g.depth_func(gl::LESS);
            g.color_mask(true, true, true, true);
            show_stencil(g);
        }
    };
    judge("stencil_operations", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// GL 2.0 separate state: front faces INCR under one write mask, back faces REPLACE with
/// another reference. Control: the same for both faces.
#[test]
fn stencil_separate_faces() {
    let scene = |separate: bool| {
        move |g: &mut dyn Gl| {
            clear_all(g);
            ortho(g);
            g.enable(gl::STENCIL_TEST);
            g.color_mask(false, false, false, false);
            g.stencil_func_separate(gl::FRONT, gl::ALWAYS, 0, 0xFF);
            g.stencil_op_separate(gl::FRONT, gl::KEEP, gl::KEEP, gl::INCR);
            if separate {
                g.stencil_func_separate(gl::BACK, gl::ALWAYS, 0xFE, 0xFF);
                g.stencil_op_separate(gl::BACK, gl::KEEP, gl::KEEP, gl::REPLACE);
                g.stencil_mask_separate(gl::BACK, 0xFE);
            } else {
                g.stencil_op_separate(gl::BACK, gl::KEEP, gl::KEEP, gl::INCR);
            }
            // Counter-clockwise (front) and clockwise (back) quads, overlapping.
            quad(g, 10.0, 10.0, 100.0, 100.0);
            g.begin(gl::QUADS);
            for (x, y) in [(60.0, 30.0), (60.0, 110.0), (150.0, 110.0), (150.0, 30.0)] {
                g.vertex2f(x, y);
            }
            g.end();
            g.color_mask(true, true, true, true);
            show_stencil(g);
        }
    };
    judge("stencil_separate_faces", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// glClear(STENCIL_BUFFER_BIT) under a scissor and under a partial stencil write mask.
/// Control: unscissored, unmasked clears.
#[test]
fn stencil_scissored_masked_clear() {
    let scene = |limited: bool| {
        move |g: &mut dyn Gl| {
            clear_all(g);
            ortho(g);
            g.clear_stencil(0xFF);
            if limited {
                g.enable(gl::SCISSOR_TEST);
                g.scissor(20, 20, 100, 60);
            }
            g.clear(gl::STENCIL_BUFFER_BIT);
            g.disable(gl::SCISSOR_TEST);
            g.clear_stencil(0x02);
            if limited {
                g.stencil_mask(0x03);
                g.enable(gl::SCISSOR_TEST);
                g.scissor(60, 0, 80, 100);
            }
            // 0xFF under mask 0x03 becomes 0xFE; 0 becomes 2.
            g.clear(gl::STENCIL_BUFFER_BIT);
            g.disable(gl::SCISSOR_TEST);
            g.stencil_mask(0xFF);
            show_stencil(g);
        }
    };
    judge("stencil_clear", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// Stencil in framebuffer objects: a DEPTH24_STENCIL8 renderbuffer on
/// DEPTH_STENCIL_ATTACHMENT (and a STENCIL_INDEX8 one on STENCIL_ATTACHMENT), a
/// stencil-masked draw into a texture, then the texture drawn to the window. Control: the
/// test off.
#[test]
fn stencil_in_framebuffer_objects() {
    let scene = |test: bool| {
        move |g: &mut dyn Gl| {
            for (fmt, att) in [
                (gl::DEPTH24_STENCIL8, gl::DEPTH_STENCIL_ATTACHMENT),
                (ffvk_gl::stencil::STENCIL_INDEX8, gl::STENCIL_ATTACHMENT),
            ] {
                let tex = g.gen_textures(1)[0];
                g.bind_texture(gl::TEXTURE_2D, tex);
                g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
                g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
                g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 64, 64, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
                let fb = g.gen_framebuffers(1)[0];
                g.bind_framebuffer(gl::FRAMEBUFFER, fb);
                g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, tex, 0);
                let rb = g.gen_renderbuffers(1)[0];
                g.bind_renderbuffer(gl::RENDERBUFFER, rb);
                g.renderbuffer_storage(gl::RENDERBUFFER, fmt, 64, 64);
                g.framebuffer_renderbuffer(gl::FRAMEBUFFER, att, gl::RENDERBUFFER, rb);
                assert_eq!(g.check_framebuffer_status(gl::FRAMEBUFFER), gl::FRAMEBUFFER_COMPLETE);
                g.viewport(0, 0, 64, 64);
                g.matrix_mode(gl::PROJECTION);
                g.load_identity();
                g.ortho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0);
                g.matrix_mode(gl::MODELVIEW);
                g.load_identity();
                g.clear_color(0.0, 0.0, 0.3, 1.0);
                g.clear_stencil(0);
                g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
                g.enable(gl::STENCIL_TEST);
                g.stencil_func(gl::ALWAYS, 1, 0xFF);
                g.stencil_op(gl::REPLACE, gl::REPLACE, gl::REPLACE);
                g.color_mask(false, false, false, false);
                g.begin(gl::TRIANGLES);
                g.vertex2f(4.0, 4.0);
                g.vertex2f(60.0, 10.0);
                g.vertex2f(20.0, 60.0);
                g.end();
                g.color_mask(true, true, true, true);
                if !test {
                    g.disable(gl::STENCIL_TEST);
                }
                g.stencil_func(gl::EQUAL, 1, 0xFF);
                g.color3f(1.0, 0.8, 0.1);
                quad(g, 10.0, 0.0, 64.0, 40.0);
                g.disable(gl::STENCIL_TEST);
                g.bind_framebuffer(gl::FRAMEBUFFER, 0);
                g.viewport(0, 0, W as i32, H as i32);
                if fmt == gl::DEPTH24_STENCIL8 {
                    g.clear_color(0.1, 0.12, 0.2, 1.0);
                    g.clear(gl::COLOR_BUFFER_BIT);
                }
                ortho(g);
                g.enable(gl::TEXTURE_2D);
                g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
                let x0 = if fmt == gl::DEPTH24_STENCIL8 { 8.0 } else { 84.0 };
                g.begin(gl::QUADS);
                for (s, t) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
                    g.tex_coord2f(s, t);
                    g.vertex2f(x0 + 68.0 * s, 20.0 + 68.0 * t);
                }
                g.end();
                g.disable(gl::TEXTURE_2D);
            }
        }
    };
    judge("stencil_fbo", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// Depth-only framebuffer objects (DEPTH_COMPONENT24 / 16 / unsized renderbuffers: ffvk
/// gives them a stencil-less image where the device has one): the depth test after a
/// leading and a mid-frame depth-only clear, polygon offset on coplanar quads (the same
/// depth bits as the combined format), and an enabled stencil test that GL says always
/// passes without a stencil buffer (STENCIL_BITS 0). Control: the depth test off.
#[test]
fn depth_only_framebuffer_objects() {
    let scene = |depth: bool| {
        move |g: &mut dyn Gl| {
            g.clear_color(0.1, 0.12, 0.2, 1.0);
            g.clear(gl::COLOR_BUFFER_BIT);
            for (k, fmt) in [gl::DEPTH_COMPONENT24, gl::DEPTH_COMPONENT16, gl::DEPTH_COMPONENT].into_iter().enumerate()
            {
                let tex = g.gen_textures(1)[0];
                g.bind_texture(gl::TEXTURE_2D, tex);
                g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
                g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
                g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 48, 48, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
                let fb = g.gen_framebuffers(1)[0];
                g.bind_framebuffer(gl::FRAMEBUFFER, fb);
                g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, tex, 0);
                let rb = g.gen_renderbuffers(1)[0];
                g.bind_renderbuffer(gl::RENDERBUFFER, rb);
                g.renderbuffer_storage(gl::RENDERBUFFER, fmt, 48, 48);
                g.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::RENDERBUFFER, rb);
                assert_eq!(g.check_framebuffer_status(gl::FRAMEBUFFER), gl::FRAMEBUFFER_COMPLETE);
                assert_eq!(g.get_integer_v(gl::STENCIL_BITS), [0], "0x{fmt:04X}: no stencil buffer");
                assert!(g.get_integer_v(gl::DEPTH_BITS)[0] >= 16, "0x{fmt:04X}: a depth buffer");
                g.viewport(0, 0, 48, 48);
                g.matrix_mode(gl::PROJECTION);
                g.load_identity();
                g.ortho(0.0, 48.0, 0.0, 48.0, -1.0, 1.0);
                g.matrix_mode(gl::MODELVIEW);
                g.load_identity();
                g.clear_color(0.0, 0.0, 0.3, 1.0);
                g.clear_depth(1.0);
                g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
                if depth {
                    g.enable(gl::DEPTH_TEST);
                }
                let at = |g: &mut dyn Gl, [x0, y0, x1, y1]: [f32; 4], z: f32, c: [f32; 3]| {
                    g.color3f(c[0], c[1], c[2]);
                    g.begin(gl::QUADS);
                    g.vertex3f(x0, y0, z);
                    g.vertex3f(x1, y0, z);
                    g.vertex3f(x1, y1, z);
                    g.vertex3f(x0, y1, z);
                    g.end();
                };
                // Near red on the left, then a far quad that only a depth-only clear lets
                // through; without the mid-frame clear it would stay behind the red.
                at(g, [0.0, 0.0, 24.0, 48.0], 0.5, [1.0, 0.0, 0.0]);
                g.clear(gl::DEPTH_BUFFER_BIT);
                at(g, [0.0, 0.0, 48.0, 30.0], -0.5, [0.0, 0.8, 0.1]);
                at(g, [20.0, 10.0, 44.0, 44.0], 0.0, [0.1, 0.3, 1.0]);
                // Coplanar with the blue quad: passes GL_LESS only through the offset.
                g.enable(gl::POLYGON_OFFSET_FILL);
                g.polygon_offset(0.0, 4.0);
                at(g, [14.0, 16.0, 40.0, 24.0], 0.0, [1.0, 1.0, 0.0]);
                g.polygon_offset(0.0, -4.0);
                at(g, [14.0, 30.0, 40.0, 38.0], 0.0, [1.0, 0.5, 0.0]);
                g.disable(gl::POLYGON_OFFSET_FILL);
                // No stencil buffer: the stencil test passes whatever its function.
                g.enable(gl::STENCIL_TEST);
                g.stencil_func(gl::NEVER, 1, 0xFF);
                g.stencil_op(gl::REPLACE, gl::REPLACE, gl::REPLACE);
                at(g, [4.0, 36.0, 12.0, 44.0], 0.9, [1.0, 1.0, 1.0]);
                g.disable(gl::STENCIL_TEST);
                g.disable(gl::DEPTH_TEST);
                g.bind_framebuffer(gl::FRAMEBUFFER, 0);
                g.viewport(0, 0, W as i32, H as i32);
                ortho(g);
                g.enable(gl::TEXTURE_2D);
                g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
                let x0 = 4.0 + 52.0 * k as f32;
                g.begin(gl::QUADS);
                for (s, t) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
                    g.tex_coord2f(s, t);
                    g.vertex2f(x0 + 48.0 * s, 30.0 + 48.0 * t);
                }
                g.end();
                g.disable(gl::TEXTURE_2D);
            }
        }
    };
    judge("depth_only_fbo", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// Two user clip planes given under a rotated and translated modelview (stored in eye
/// space), a third enabled and then disabled, clipping a perspective quad grid. Control:
/// planes disabled.
#[test]
fn user_clip_planes() {
    let scene = |clip: bool| {
        move |g: &mut dyn Gl| {
            clear_all(g);
            g.viewport(0, 0, W as i32, H as i32);
            g.matrix_mode(gl::PROJECTION);
            g.load_identity();
            g.frustum(-0.8, 0.8, -0.6, 0.6, 1.0, 10.0);
            g.matrix_mode(gl::MODELVIEW);
            g.load_identity();
            g.push_matrix();
            g.translate_f(0.3, 0.0, -3.0);
            g.rotate_f(30.0, 0.0, 0.0, 1.0);
            g.clip_plane(gl::CLIP_PLANE0, [1.0, 0.0, 0.0, 0.0]);
            g.pop_matrix();
            g.clip_plane(gl::CLIP_PLANE3, [0.0, -1.0, 0.2, -0.1]);
            g.clip_plane(gl::CLIP_PLANE0 + 7, [0.0, 1.0, 0.0, 100.0]);
            if clip {
                g.enable(gl::CLIP_PLANE0);
                g.enable(gl::CLIP_PLANE3);
                g.enable(gl::CLIP_PLANE0 + 7);
            }
            g.translate_f(0.0, 0.0, -3.0);
            g.rotate_f(-50.0, 1.0, 0.0, 0.0);
            g.begin(gl::QUADS);
            for i in 0..8 {
                for j in 0..8 {
                    let (x, y) = (-1.6 + 0.4 * i as f32, -1.6 + 0.4 * j as f32);
                    g.color3f(0.3 + 0.08 * i as f32, 0.3 + 0.08 * j as f32, 0.6);
                    for (dx, dy) in [(0.0, 0.0), (0.4, 0.0), (0.4, 0.4), (0.0, 0.4)] {
                        g.vertex3f(x + dx, y + dy, 0.0);
                    }
                }
            }
            g.end();
            g.disable(gl::CLIP_PLANE0 + 7);
            g.color3f(1.0, 1.0, 1.0);
            g.begin(gl::LINES);
            g.vertex3f(-1.5, 0.1, 0.2);
            g.vertex3f(1.5, 0.1, 0.2);
            g.end();
        }
    };
    judge("user_clip_planes", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// A user clip plane clips the raster position: glDrawPixels at a clipped position draws
/// nothing. Control: the plane disabled.
#[test]
fn clip_plane_invalidates_raster_pos() {
    let scene = |clip: bool| {
        move |g: &mut dyn Gl| {
            clear_all(g);
            ortho(g);
            g.clip_plane(gl::CLIP_PLANE0 + 1, [-1.0, 0.0, 0.0, 80.0]);
            if clip {
                g.enable(gl::CLIP_PLANE0 + 1);
            }
            let px: Vec<u8> = (0..20 * 20).flat_map(|i| [200, (i % 20 * 12) as u8, 60, 255]).collect();
            for x in [20.0, 100.0] {
                g.raster_pos3f(x, 30.0, 0.0);
                g.draw_pixels(20, 20, gl::RGBA, gl::UNSIGNED_BYTE, &px);
            }
            g.disable(gl::CLIP_PLANE0 + 1);
        }
    };
    judge("clip_raster_pos", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// Every glLogicOp operation over a striped destination (blending enabled too: the logic
/// op replaces it). Control: logic op off.
#[test]
fn logic_ops() {
    let scene = |logic: bool| {
        move |g: &mut dyn Gl| {
            clear_all(g);
            ortho(g);
            for i in 0..8 {
                g.color4f(0.2 + 0.1 * i as f32, 0.9 - 0.1 * i as f32, 0.55, 0.7);
                quad(g, 0.0, 15.0 * i as f32, W as f32, 15.0 * i as f32 + 8.0);
            }
            g.enable(gl::BLEND);
            g.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
            if logic {
                g.enable(gl::COLOR_LOGIC_OP);
            }
            for (k, op) in [
                gl::CLEAR,
                gl::AND,
                gl::AND_REVERSE,
                gl::COPY,
                gl::AND_INVERTED,
                gl::NOOP,
                gl::XOR,
                gl::OR,
                gl::NOR,
                gl::EQUIV,
                gl::INVERT,
                gl::OR_REVERSE,
                gl::COPY_INVERTED,
                gl::OR_INVERTED,
                gl::NAND,
                gl::SET,
            ]
            .into_iter()
            .enumerate()
            {
                g.logic_op(op);
                g.color4f(0.8, 0.35, 0.1, 0.5);
                quad(g, 10.0 * k as f32, 0.0, 10.0 * k as f32 + 9.0, H as f32);
            }
            g.disable(gl::COLOR_LOGIC_OP);
            g.disable(gl::BLEND);
        }
    };
    judge("logic_ops", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// glDrawBuffer(NONE) on a framebuffer object draws no colour (stencil still written);
/// glReadBuffer(NONE) makes glReadPixels and glCopyTexImage2D INVALID_OPERATION.
/// Control: COLOR_ATTACHMENT0.
#[test]
fn draw_buffer_none() {
    let scene = |none: bool| {
        move |g: &mut dyn Gl| {
            let tex = g.gen_textures(1)[0];
            g.bind_texture(gl::TEXTURE_2D, tex);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
            g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 64, 64, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
            let fb = g.gen_framebuffers(1)[0];
            g.bind_framebuffer(gl::FRAMEBUFFER, fb);
            g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, tex, 0);
            let rb = g.gen_renderbuffers(1)[0];
            g.bind_renderbuffer(gl::RENDERBUFFER, rb);
            g.renderbuffer_storage(gl::RENDERBUFFER, gl::DEPTH24_STENCIL8, 64, 64);
            g.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::DEPTH_STENCIL_ATTACHMENT, gl::RENDERBUFFER, rb);
            g.viewport(0, 0, 64, 64);
            g.clear_color(0.0, 0.3, 0.3, 1.0);
            g.clear_stencil(0);
            g.clear(gl::COLOR_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
            g.matrix_mode(gl::PROJECTION);
            g.load_identity();
            g.ortho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0);
            g.matrix_mode(gl::MODELVIEW);
            g.load_identity();
            g.draw_buffer(if none { gl::NONE } else { gl::COLOR_ATTACHMENT0 });
            g.enable(gl::STENCIL_TEST);
            g.stencil_func(gl::ALWAYS, 1, 0xFF);
            g.stencil_op(gl::KEEP, gl::KEEP, gl::REPLACE);
            g.color3f(1.0, 0.0, 0.0);
            quad(g, 8.0, 8.0, 40.0, 56.0);
            g.clear_color(1.0, 1.0, 1.0, 1.0);
            g.scissor(50, 0, 10, 64);
            g.enable(gl::SCISSOR_TEST);
            g.clear(gl::COLOR_BUFFER_BIT);
            g.disable(gl::SCISSOR_TEST);
            g.draw_buffer(gl::COLOR_ATTACHMENT0);
            g.stencil_func(gl::EQUAL, 1, 0xFF);
            g.color3f(0.9, 0.9, 0.1);
            quad(g, 20.0, 0.0, 64.0, 30.0);
            g.disable(gl::STENCIL_TEST);
            g.read_buffer(gl::NONE);
            assert_eq!(g.get_error(), gl::NO_ERROR);
            let _ = g.read_pixels(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE);
            assert_eq!(g.get_error(), gl::INVALID_OPERATION);
            g.read_buffer(gl::COLOR_ATTACHMENT0);
            g.bind_framebuffer(gl::FRAMEBUFFER, 0);
            g.viewport(0, 0, W as i32, H as i32);
            g.clear_color(0.1, 0.12, 0.2, 1.0);
            g.clear(gl::COLOR_BUFFER_BIT);
            ortho(g);
            g.enable(gl::TEXTURE_2D);
            g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
            g.begin(gl::QUADS);
            for (s, t) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
                g.tex_coord2f(s, t);
                g.vertex2f(30.0 + 100.0 * s, 10.0 + 100.0 * t);
            }
            g.end();
            g.disable(gl::TEXTURE_2D);
        }
    };
    judge("draw_buffer_none", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

type Snap<'a> = dyn FnMut(&mut dyn Gl, &str) + 'a;

fn state_log(g: &mut dyn Gl, f: &dyn Fn(&mut dyn Gl, &mut Snap<'_>)) -> Vec<String> {
    let mut log = Vec::new();
    let mut snap = |g: &mut dyn Gl, what: &str| {
        let e = g.get_error();
        let mut s = format!("{what}: err {e:#x}");
        for p in [
            gl::STENCIL_BITS,
            gl::STENCIL_CLEAR_VALUE,
            gl::STENCIL_FUNC,
            gl::STENCIL_VALUE_MASK,
            gl::STENCIL_REF,
            gl::STENCIL_FAIL,
            gl::STENCIL_PASS_DEPTH_FAIL,
            gl::STENCIL_PASS_DEPTH_PASS,
            gl::STENCIL_WRITEMASK,
            STENCIL_BACK_FUNC,
            STENCIL_BACK_REF,
            STENCIL_BACK_WRITEMASK,
            gl::LOGIC_OP_MODE,
            gl::MAX_CLIP_PLANES,
        ] {
            s += &format!(" {:?}", g.get_integer_v(p));
        }
        for c in [gl::STENCIL_TEST, gl::COLOR_LOGIC_OP, gl::INDEX_LOGIC_OP, gl::CLIP_PLANE0, gl::CLIP_PLANE0 + 7] {
            s += &format!(" {}", g.is_enabled(c) as u8);
        }
        // Planes to 5 decimals: Mesa's float inverse modelview differs from ffvk's in the
        // last bits (1.0 vs 1.0000001).
        let plane = |g: &mut dyn Gl, p| g.get_clip_plane(p).iter().map(|v| format!("{v:.5}")).collect::<Vec<_>>();
        s += &format!(" p0 {:?} p7 {:?}", plane(g, gl::CLIP_PLANE0), plane(g, gl::CLIP_PLANE0 + 7));
        s += &format!(" err {:#x}", g.get_error());
        log.push(s);
    };
    f(g, &mut snap);
    log
}

fn state_script(g: &mut dyn Gl, snap: &mut Snap<'_>) {
    snap(g, "initial");
    g.stencil_func(gl::LEQUAL, 300, 0x3F);
    snap(g, "func (ref clamped)");
    g.stencil_func(gl::LEQUAL, -4, 0x3F);
    snap(g, "negative ref");
    g.stencil_func(gl::KEEP, 1, 1);
    snap(g, "bad func");
    g.stencil_func_separate(gl::BACK, gl::GREATER, 7, 0xF0);
    snap(g, "back func");
    g.stencil_func_separate(gl::LEFT, gl::GREATER, 7, 0xF0);
    snap(g, "bad face");
    g.stencil_op(gl::INCR, INCR_WRAP, gl::INVERT);
    snap(g, "op");
    g.stencil_op(gl::INCR, gl::LESS, gl::INVERT);
    snap(g, "bad op");
    g.stencil_op_separate(gl::FRONT, DECR_WRAP, gl::ZERO, gl::DECR);
    snap(g, "front op");
    g.stencil_mask(0x0F);
    g.stencil_mask_separate(gl::BACK, 0xFFFF_FF00);
    snap(g, "masks");
    g.clear_stencil(0x1234);
    g.enable(gl::STENCIL_TEST);
    snap(g, "clear value, enabled");
    g.push_attrib(gl::STENCIL_BUFFER_BIT);
    g.stencil_func(gl::NEVER, 2, 2);
    g.stencil_op(gl::ZERO, gl::ZERO, gl::ZERO);
    g.stencil_mask(0);
    g.clear_stencil(5);
    g.disable(gl::STENCIL_TEST);
    snap(g, "pushed and changed");
    g.pop_attrib();
    snap(g, "popped");
    g.logic_op(gl::XOR);
    g.enable(gl::COLOR_LOGIC_OP);
    snap(g, "logic op");
    g.logic_op(gl::LESS);
    snap(g, "bad logic op");
    g.enable(gl::INDEX_LOGIC_OP);
    snap(g, "index logic op");
    g.push_attrib(gl::COLOR_BUFFER_BIT);
    g.logic_op(gl::NAND);
    g.disable(gl::COLOR_LOGIC_OP);
    snap(g, "colour pushed and changed");
    g.pop_attrib();
    snap(g, "colour popped");
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.translate_f(1.0, 2.0, 3.0);
    g.rotate_f(90.0, 0.0, 0.0, 1.0);
    g.clip_plane(gl::CLIP_PLANE0, [1.0, 0.0, 0.0, 0.5]);
    g.clip_plane(gl::CLIP_PLANE0 + 7, [0.0, 0.0, 1.0, -2.0]);
    g.enable(gl::CLIP_PLANE0 + 7);
    snap(g, "clip planes");
    g.clip_plane(gl::CLIP_PLANE0 + 8, [1.0, 0.0, 0.0, 0.0]);
    snap(g, "bad plane");
    g.enable(gl::CLIP_PLANE0 + 8);
    snap(g, "bad plane enable");
    g.push_attrib(gl::TRANSFORM_BIT);
    g.load_identity();
    g.clip_plane(gl::CLIP_PLANE0, [0.0, 1.0, 0.0, 0.0]);
    g.disable(gl::CLIP_PLANE0 + 7);
    snap(g, "transform pushed and changed");
    g.pop_attrib();
    snap(g, "transform popped");
    let list = g.gen_lists(1);
    g.new_list(list, gl::COMPILE);
    g.stencil_func(gl::GEQUAL, 9, 0xFF);
    g.stencil_op(gl::REPLACE, gl::REPLACE, gl::REPLACE);
    g.stencil_mask(0xAA);
    g.clear_stencil(3);
    g.logic_op(gl::OR);
    g.clip_plane(gl::CLIP_PLANE0, [0.0, 0.0, -1.0, 1.0]);
    g.end_list();
    snap(g, "compiled (no effect)");
    g.load_identity();
    g.call_list(list);
    snap(g, "called");
    g.begin(gl::TRIANGLES);
    g.stencil_func(gl::ALWAYS, 0, 0);
    g.end();
    snap(g, "inside begin");
    // A framebuffer object without and with stencil.
    let fb = g.gen_framebuffers(1)[0];
    g.bind_framebuffer(gl::FRAMEBUFFER, fb);
    let rb = g.gen_renderbuffers(2);
    g.bind_renderbuffer(gl::RENDERBUFFER, rb[0]);
    g.renderbuffer_storage(gl::RENDERBUFFER, gl::RGBA8, 16, 16);
    g.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::RENDERBUFFER, rb[0]);
    snap(g, "fbo without stencil");
    g.bind_renderbuffer(gl::RENDERBUFFER, rb[1]);
    g.renderbuffer_storage(gl::RENDERBUFFER, gl::DEPTH24_STENCIL8, 16, 16);
    g.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::RENDERBUFFER, rb[1]);
    snap(g, "fbo depth only");
    g.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::STENCIL_ATTACHMENT, gl::RENDERBUFFER, rb[1]);
    snap(g, "fbo depth and stencil");
    let status = g.check_framebuffer_status(gl::FRAMEBUFFER);
    snap(g, &format!("status {status:#x}"));
    for b in [gl::NONE, gl::COLOR_ATTACHMENT0, gl::BACK, gl::FRONT_AND_BACK, gl::COLOR_ATTACHMENT0 + 1, 0x1234] {
        g.draw_buffer(b);
        let d = g.get_integer_v(gl::DRAW_BUFFER);
        snap(g, &format!("draw buffer {b:#x} -> {d:?}"));
        g.read_buffer(b);
        let r = g.get_integer_v(gl::READ_BUFFER);
        snap(g, &format!("read buffer {b:#x} -> {r:?}"));
    }
    g.draw_buffer(gl::COLOR_ATTACHMENT0);
    g.read_buffer(gl::COLOR_ATTACHMENT0);
    g.bind_framebuffer(gl::FRAMEBUFFER, 0);
    g.delete_framebuffers(&[fb]);
    g.delete_renderbuffers(&rb);
    snap(g, "back to the window");
}

#[test]
fn state_queries_and_errors_match_real_gl() {
    let theirs = state_log(&mut ref_gl(W, H), &state_script);
    let (mut ctx, log) = validated_context(W, H);
    let ours = state_log(&mut ctx, &state_script);
    teardown(ctx, &log);
    for (o, t) in ours.iter().zip(&theirs) {
        assert_eq!(o, t, "ffvk vs real GL");
    }
    assert_eq!(ours.len(), theirs.len());
}
