//! Scenes that reproduce what failing piglit tests do (tools/piglit, docs/PIGLIT.md), each
//! rendered by ffvk and real GL (llvmpipe) with a negative control, with state changing
//! between consecutive draws as in the piglit test.

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const W: u32 = 160;
const H: u32 = 200;
/// GL_DEPTH_STENCIL and GL_UNSIGNED_INT_24_8 (EXT_packed_depth_stencil).
const DEPTH_STENCIL: GLenum = 0x84F9;
const UNSIGNED_INT_24_8: GLenum = 0x84FA;

fn quad_z(g: &mut dyn Gl, x: f32, y: f32, z: f32) {
    g.begin(gl::QUADS);
    for (dx, dy) in [(0.0, 0.0), (10.0, 0.0), (10.0, 10.0), (0.0, 10.0)] {
        g.vertex3f(x + dx, y + dy, z);
    }
    g.end();
}

/// piglit's `-fbo` framebuffer: an RGBA colour texture and a depth texture of
/// `internal`/`format`/`ty` on `attachments`. Returns (framebuffer, colour texture).
fn piglit_fbo(g: &mut dyn Gl, internal: GLenum, format: GLenum, ty: GLenum, attachments: &[GLenum]) -> (u32, u32) {
    let tex = g.gen_textures(2);
    g.bind_texture(gl::TEXTURE_2D, tex[0]);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
    g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, W as i32, H as i32, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
    let fb = g.gen_framebuffers(1)[0];
    g.bind_framebuffer(gl::FRAMEBUFFER, fb);
    g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, tex[0], 0);
    g.bind_texture(gl::TEXTURE_2D, tex[1]);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
    g.tex_image_2d(gl::TEXTURE_2D, 0, internal as i32, W as i32, H as i32, 0, format, ty, None);
    for &a in attachments {
        g.framebuffer_texture_2d(gl::FRAMEBUFFER, a, gl::TEXTURE_2D, tex[1], 0);
    }
    g.bind_texture(gl::TEXTURE_2D, 0);
    assert_eq!(g.check_framebuffer_status(gl::FRAMEBUFFER), gl::FRAMEBUFFER_COMPLETE);
    (fb, tex[0])
}

/// Draws the colour texture of the framebuffer object over the window.
fn show(g: &mut dyn Gl, tex: u32) {
    g.bind_framebuffer(gl::FRAMEBUFFER, 0);
    g.disable(gl::DEPTH_TEST);
    g.disable(gl::STENCIL_TEST);
    g.clear_color(0.0, 0.0, 0.0, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.bind_texture(gl::TEXTURE_2D, tex);
    g.enable(gl::TEXTURE_2D);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
    g.begin(gl::QUADS);
    for (s, t) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        g.tex_coord2f(s, t);
        g.vertex2f(s * W as f32, t * H as f32);
    }
    g.end();
    g.disable(gl::TEXTURE_2D);
}

/// piglit `depthfunc` (and every depth test run with `-fbo`): a grid of quads at z 0 drawn
/// with ALWAYS, then one row per depth function of quads at z 0.5, 0 and -0.5, the
/// function changing between consecutive draws, then a stencil-masked band: into a
/// framebuffer object whose depth (and stencil) is a DEPTH_STENCIL texture
/// (UNSIGNED_INT_24_8) or a DEPTH_COMPONENT24 texture. ffvk ignored depth textures as
/// attachments, so every quad passed as with ALWAYS. Control: ALWAYS for every row.
#[test]
fn depth_texture_attachments_depthfunc() {
    let funcs = [gl::NEVER, gl::LESS, gl::EQUAL, gl::LEQUAL, gl::GREATER, gl::NOTEQUAL, gl::GEQUAL, gl::ALWAYS];
    for (name, internal, format, ty, atts, stencil) in [
        (
            "depth_stencil_texture",
            DEPTH_STENCIL,
            DEPTH_STENCIL,
            UNSIGNED_INT_24_8,
            &[gl::DEPTH_ATTACHMENT, gl::STENCIL_ATTACHMENT][..],
            true,
        ),
        (
            "depth24_texture",
            gl::DEPTH_COMPONENT24,
            gl::DEPTH_COMPONENT,
            gl::UNSIGNED_INT,
            &[gl::DEPTH_ATTACHMENT][..],
            false,
        ),
    ] {
        let scene = |real: bool| {
            move |g: &mut dyn Gl| {
                let (_fb, tex) = piglit_fbo(g, internal, format, ty, atts);
                ortho_window(g, W, H);
                g.clear_color(0.5, 0.5, 0.5, 0.0);
                g.clear_stencil(0);
                g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
                g.enable(gl::DEPTH_TEST);
                g.depth_func(gl::ALWAYS);
                g.color3f(0.0, 1.0, 0.0);
                for (row, _) in funcs.iter().enumerate() {
                    for col in 0..3 {
                        quad_z(g, 10.0 + 20.0 * col as f32, 10.0 + 20.0 * row as f32, 0.0);
                    }
                }
                g.color3f(0.0, 0.0, 1.0);
                for (row, &f) in funcs.iter().enumerate() {
                    g.depth_func(if real { f } else { gl::ALWAYS });
                    for (col, z) in [0.5, 0.0, -0.5].into_iter().enumerate() {
                        quad_z(g, 10.0 + 20.0 * col as f32, 10.0 + 20.0 * row as f32, z);
                    }
                }
                g.disable(gl::DEPTH_TEST);
                if stencil {
                    // A band written into stencil only, then red where it is set.
                    g.enable(gl::STENCIL_TEST);
                    g.stencil_func(gl::ALWAYS, 1, 0xFF);
                    g.stencil_op(gl::REPLACE, gl::REPLACE, gl::REPLACE);
                    g.color_mask(false, false, false, false);
                    window_quad(g, 80.0, 0.0, 120.0, H as f32);
                    g.color_mask(true, true, true, true);
                    g.stencil_func(gl::EQUAL, 1, 0xFF);
                    g.stencil_op(gl::KEEP, gl::KEEP, gl::KEEP);
                    g.color3f(1.0, 0.0, 0.0);
                    window_quad(g, 70.0, 50.0, 150.0, 100.0);
                    g.disable(gl::STENCIL_TEST);
                }
                show(g, tex);
            }
        };
        judge(name, W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
    }
}

/// glTexImage2D's errors for depth formats, and the framebuffer status with a depth
/// texture on each attachment point, as on real GL.
#[test]
fn depth_texture_errors_and_status() {
    type Prog = fn(&mut dyn Gl) -> Vec<u32>;
    let progs: [(&str, Prog); 3] = [
        ("teximage", |g| {
            let t = g.gen_textures(1)[0];
            g.bind_texture(gl::TEXTURE_2D, t);
            let mut v = Vec::new();
            for (i, f, ty) in [
                (DEPTH_STENCIL, DEPTH_STENCIL, UNSIGNED_INT_24_8),
                (DEPTH_STENCIL, DEPTH_STENCIL, gl::UNSIGNED_BYTE),
                (gl::DEPTH24_STENCIL8, DEPTH_STENCIL, UNSIGNED_INT_24_8),
                (gl::DEPTH_COMPONENT, gl::DEPTH_COMPONENT, UNSIGNED_INT_24_8),
                (gl::DEPTH_COMPONENT, gl::RGBA, gl::UNSIGNED_BYTE),
                (gl::DEPTH_COMPONENT16, gl::DEPTH_COMPONENT, gl::FLOAT),
                (gl::DEPTH_COMPONENT24, gl::DEPTH_COMPONENT, gl::UNSIGNED_INT),
                (gl::DEPTH_COMPONENT32, gl::DEPTH_COMPONENT, gl::UNSIGNED_SHORT),
                (gl::DEPTH_COMPONENT, gl::DEPTH_COMPONENT, gl::BITMAP),
                (gl::RGBA, DEPTH_STENCIL, UNSIGNED_INT_24_8),
            ] {
                g.tex_image_2d(gl::TEXTURE_2D, 0, i as i32, 8, 8, 0, f, ty, None);
                v.push(g.get_error());
            }
            v
        }),
        ("status", |g| {
            let mut v = Vec::new();
            for (internal, format, ty, att) in [
                (DEPTH_STENCIL, DEPTH_STENCIL, UNSIGNED_INT_24_8, gl::DEPTH_ATTACHMENT),
                (DEPTH_STENCIL, DEPTH_STENCIL, UNSIGNED_INT_24_8, gl::STENCIL_ATTACHMENT),
                (gl::DEPTH_COMPONENT24, gl::DEPTH_COMPONENT, gl::UNSIGNED_INT, gl::DEPTH_ATTACHMENT),
                (gl::DEPTH_COMPONENT24, gl::DEPTH_COMPONENT, gl::UNSIGNED_INT, gl::STENCIL_ATTACHMENT),
            ] {
                let t = g.gen_textures(2);
                g.bind_texture(gl::TEXTURE_2D, t[0]);
                g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 8, 8, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
                let fb = g.gen_framebuffers(1)[0];
                g.bind_framebuffer(gl::FRAMEBUFFER, fb);
                g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, t[0], 0);
                g.bind_texture(gl::TEXTURE_2D, t[1]);
                g.tex_image_2d(gl::TEXTURE_2D, 0, internal as i32, 8, 8, 0, format, ty, None);
                g.framebuffer_texture_2d(gl::FRAMEBUFFER, att, gl::TEXTURE_2D, t[1], 0);
                v.push(g.get_error());
                v.push(g.check_framebuffer_status(gl::FRAMEBUFFER));
                // Deleting the depth texture detaches it.
                g.delete_textures(&t[1..]);
                v.push(g.check_framebuffer_status(gl::FRAMEBUFFER));
                g.bind_framebuffer(gl::FRAMEBUFFER, 0);
                v.push(g.get_error());
            }
            v
        }),
        ("depth_stencil_attachment_point", |g| {
            let t = g.gen_textures(2);
            g.bind_texture(gl::TEXTURE_2D, t[0]);
            g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 8, 8, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
            let fb = g.gen_framebuffers(1)[0];
            g.bind_framebuffer(gl::FRAMEBUFFER, fb);
            g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, t[0], 0);
            g.bind_texture(gl::TEXTURE_2D, t[1]);
            g.tex_image_2d(gl::TEXTURE_2D, 0, DEPTH_STENCIL as i32, 8, 8, 0, DEPTH_STENCIL, UNSIGNED_INT_24_8, None);
            g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::DEPTH_STENCIL_ATTACHMENT, gl::TEXTURE_2D, t[1], 0);
            let v = vec![g.get_error(), g.check_framebuffer_status(gl::FRAMEBUFFER)];
            g.bind_framebuffer(gl::FRAMEBUFFER, 0);
            v
        }),
    ];
    for (name, prog) in progs {
        let theirs = {
            let mut r = ref_gl(W, H);
            prog(&mut r)
        };
        let (mut ctx, log) = validated_context(W, H);
        let ours = prog(&mut ctx);
        teardown(ctx, &log);
        assert_eq!(ours, theirs, "{name}: ffvk (left) vs llvmpipe (right)");
    }
}

/// piglit `gl-1.0-dlist-beginend`: a list holding only vertices (and a colour), called
/// between glBegin and glEnd, supplies the vertices of the caller's primitive; called
/// outside one it draws nothing; a COMPILE_AND_EXECUTE list holding glBegin, that
/// glCallList and glEnd draws when compiled and when called. The colour changes between
/// the draws, and the current colour after the call is the list's. ffvk dropped vertices
/// compiled outside a glBegin. Control: the vertex list called outside glBegin/glEnd.
#[test]
fn display_list_vertices_inside_caller_begin_end() {
    let scene = |inside: bool| {
        move |g: &mut dyn Gl| {
            ortho_window(g, W, H);
            g.clear_color(0.1, 0.12, 0.2, 1.0);
            g.clear(gl::COLOR_BUFFER_BIT);
            let base = g.gen_lists(3);
            let l = [base, base + 1, base + 2];
            g.new_list(l[0], gl::COMPILE);
            g.color3f(0.0, 1.0, 0.0);
            for (x, y) in [(10.0, 10.0), (70.0, 10.0), (70.0, 90.0), (10.0, 90.0)] {
                g.vertex2f(x, y);
            }
            g.end_list();
            g.color3f(1.0, 0.0, 0.0);
            if inside {
                g.begin(gl::QUADS);
            }
            g.call_list(l[0]);
            if inside {
                g.end();
            }
            // The list's colour is current now: this quad is green as well.
            window_quad(g, 90.0, 10.0, 150.0, 40.0);
            // A vertex-only list with a translation between its calls: two quads.
            g.new_list(l[1], gl::COMPILE);
            for (x, y) in [(0.0, 0.0), (20.0, 0.0), (20.0, 20.0), (0.0, 20.0)] {
                g.vertex2f(x, y);
            }
            g.end_list();
            g.color3f(1.0, 1.0, 0.0);
            g.begin(gl::QUADS);
            g.call_list(l[1]);
            g.end();
            g.push_matrix();
            g.translate_f(30.0, 110.0, 0.0);
            g.color3f(0.0, 1.0, 1.0);
            if inside {
                g.begin(gl::QUADS);
            }
            g.call_list(l[1]);
            if inside {
                g.end();
            }
            g.pop_matrix();
            // COMPILE_AND_EXECUTE around the call: drawn now, and again when called.
            g.push_matrix();
            g.translate_f(100.0, 60.0, 0.0);
            g.color3f(1.0, 0.0, 1.0);
            g.new_list(l[2], gl::COMPILE_AND_EXECUTE);
            g.begin(gl::QUADS);
            g.call_list(l[1]);
            g.end();
            g.end_list();
            g.translate_f(0.0, 60.0, 0.0);
            g.call_list(l[2]);
            g.pop_matrix();
            g.delete_lists(l[0], 3);
        }
    };
    judge("dlist_vertices_in_begin_end", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// piglit `copyteximage-border`: glCopyTexImage2D and glTexImage2D with border 1. Mesa
/// keeps no borders: it strips them and stores the inner image, so the texture shows the
/// copied rectangle without its outer ring of texels. ffvk refused border 1
/// (INVALID_VALUE, nothing drawn). The source pattern changes between the copies.
/// Control: border 0 with the same rectangles (the texture then shows the ring).
#[test]
fn texture_border_is_stripped() {
    let scene = |border: i32| {
        move |g: &mut dyn Gl| {
            ortho_window(g, W, H);
            g.clear_color(0.5, 0.5, 0.5, 1.0);
            g.clear(gl::COLOR_BUFFER_BIT);
            // A 10×10 pattern of 1-pixel stripes at (9, 9): every texel differs from its
            // neighbour, so a ring more or less shows.
            for i in 0..10 {
                let c = i as f32 / 9.0;
                g.color3f(c, 1.0 - c, if i % 2 == 0 { 1.0 } else { 0.0 });
                window_quad(g, 9.0 + i as f32, 9.0, 10.0 + i as f32, 19.0);
            }
            let tex = g.gen_textures(2);
            g.bind_texture(gl::TEXTURE_2D, tex[0]);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
            g.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA, 9, 9, 10, 10, border);
            // A client image of 10×10 texels, stripes along y.
            let img: Vec<u8> = (0..10 * 10)
                .flat_map(|i| {
                    let (x, y) = (i % 10, i / 10);
                    [(x * 25) as u8, (y * 25) as u8, ((x + y) % 2 * 255) as u8, 255]
                })
                .collect();
            g.bind_texture(gl::TEXTURE_2D, tex[1]);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
            g.pixel_store_i(gl::UNPACK_ALIGNMENT, 1);
            g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 10, 10, border, gl::RGBA, gl::UNSIGNED_BYTE, Some(&img));
            g.enable(gl::TEXTURE_2D);
            g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
            for (k, &t) in tex.iter().enumerate() {
                g.bind_texture(gl::TEXTURE_2D, t);
                let x = 30.0 + 64.0 * k as f32;
                window_quad(g, x, 40.0, x + 56.0, 96.0);
            }
            g.disable(gl::TEXTURE_2D);
        }
    };
    judge("texture_border_stripped", W, H, Tolerance::DEFAULT, &scene(1), &scene(0));
}
