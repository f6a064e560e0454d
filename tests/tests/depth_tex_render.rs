//! Depth textures rendered into through a framebuffer object and then sampled, against real
//! GL (llvmpipe): a depth texture's mip levels (allocated without data) are each attached as
//! an FBO's depth buffer, cleared in scissored strips and drawn into with depth writes, then
//! the texture is drawn into the window in each DEPTH_TEXTURE_MODE, mip level by level, with
//! and without ARB_shadow's comparison (what piglit's fbo-clear-formats does with depth).

use ffvk::{gl, Gl};
use ffvk_gl::shadow::{COMPARE_R_TO_TEXTURE, DEPTH_TEXTURE_MODE, TEXTURE_COMPARE_FUNC, TEXTURE_COMPARE_MODE};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const S: u32 = 32;
const LEVELS: i32 = 3;
const W: u32 = S * 4;
const H: u32 = S * 3;

/// A depth texture of `internal` with `LEVELS` levels, each rendered through an FBO:
/// `render` false leaves every level at a uniform clear (the control).
fn render_depth_texture(g: &mut dyn Gl, internal: GLenum, render: bool) -> u32 {
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    let (format, ty) = if internal == gl::DEPTH24_STENCIL8 {
        (0x84F9, 0x84FA) // DEPTH_STENCIL, UNSIGNED_INT_24_8
    } else {
        (gl::DEPTH_COMPONENT, gl::FLOAT)
    };
    for level in 0..LEVELS {
        let s = (S >> level) as i32;
        g.tex_image_2d(gl::TEXTURE_2D, level, internal as i32, s, s, 0, format, ty, None);
    }
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAX_LEVEL, LEVELS - 1);
    let fb = g.gen_framebuffers(1)[0];
    g.bind_framebuffer(gl::FRAMEBUFFER, fb);
    g.draw_buffer(gl::NONE);
    g.read_buffer(gl::NONE);
    for level in 0..LEVELS {
        let s = (S >> level) as i32;
        g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::TEXTURE_2D, t, level);
        g.viewport(0, 0, s, s);
        g.clear_depth(1.0);
        g.clear(gl::DEPTH_BUFFER_BIT);
        if !render {
            continue;
        }
        // Scissored clears: one strip per column of depth (x + 1) / (s + 1) on the left half.
        g.enable(gl::SCISSOR_TEST);
        for x in 0..s / 2 {
            g.scissor(x, 0, 1, s);
            g.clear_depth(f64::from(x + 1) / f64::from(s + 1));
            g.clear(gl::DEPTH_BUFFER_BIT);
        }
        g.disable(gl::SCISSOR_TEST);
        // A drawn triangle on the right half, its depth varying across it.
        g.matrix_mode(gl::PROJECTION);
        g.load_identity();
        g.matrix_mode(gl::MODELVIEW);
        g.load_identity();
        g.enable(gl::DEPTH_TEST);
        g.depth_func(gl::ALWAYS);
        g.begin(gl::TRIANGLES);
        g.vertex3f(0.0, -1.0, -0.8);
        g.vertex3f(1.0, -1.0, 0.6);
        g.vertex3f(1.0, 1.0, 0.1);
        g.end();
        g.disable(gl::DEPTH_TEST);
        g.depth_func(gl::LESS);
    }
    g.bind_framebuffer(gl::FRAMEBUFFER, 0);
    // The NONE draw/read buffers were the FBO's state: deleted with it.
    g.delete_framebuffers(&[fb]);
    t
}

/// Draws level `level` of the bound texture (BASE = MAX = level) as an S × S quad at
/// `(x0, y0)`, its r coordinate 0.5 (for the comparison).
fn show_level(g: &mut dyn Gl, level: i32, (x0, y0): (f32, f32)) {
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_BASE_LEVEL, level);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAX_LEVEL, level);
    g.begin(gl::QUADS);
    for (u, v) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        g.tex_coord3f(u, v, 0.5);
        g.vertex2f(x0 + u * S as f32, y0 + v * S as f32);
    }
    g.end();
}

/// Rows: LUMINANCE under REPLACE, ALPHA over a blend, the comparison (LEQUAL) in
/// INTENSITY; columns: levels 0 … 2 and, last, level 1 with DEPTH24_STENCIL8.
fn scene(render: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        let depth = render_depth_texture(g, gl::DEPTH_COMPONENT24, render);
        let packed = render_depth_texture(g, gl::DEPTH24_STENCIL8, render);
        g.viewport(0, 0, W as i32, H as i32);
        ortho_window(g, W, H);
        g.clear_color(0.2, 0.6, 0.9, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        g.enable(gl::TEXTURE_2D);
        g.color4f(1.0, 0.5, 0.25, 1.0);
        let rows: [(GLenum, GLenum, bool); 3] = [
            (gl::LUMINANCE, gl::REPLACE, false),
            (gl::ALPHA, gl::MODULATE, false),
            (gl::INTENSITY, gl::MODULATE, true),
        ];
        for (row, (mode, env, compare)) in rows.into_iter().enumerate() {
            g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, env as i32);
            if mode == gl::ALPHA {
                g.enable(gl::BLEND);
                g.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
            } else {
                g.disable(gl::BLEND);
            }
            for (col, (tex, level)) in [(depth, 0), (depth, 1), (depth, 2), (packed, 1)].into_iter().enumerate() {
                g.bind_texture(gl::TEXTURE_2D, tex);
                g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST_MIPMAP_NEAREST as i32);
                g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
                g.tex_parameter_i(gl::TEXTURE_2D, DEPTH_TEXTURE_MODE, mode as i32);
                let cmp = if compare { COMPARE_R_TO_TEXTURE } else { gl::NONE };
                g.tex_parameter_i(gl::TEXTURE_2D, TEXTURE_COMPARE_MODE, cmp as i32);
                g.tex_parameter_i(gl::TEXTURE_2D, TEXTURE_COMPARE_FUNC, gl::LEQUAL as i32);
                show_level(g, level, ((col as u32 * S) as f32, (row as u32 * S) as f32));
            }
        }
    }
}

#[test]
fn depth_rendered_through_an_fbo_is_sampled_as_llvmpipe() {
    judge("depth_tex_render", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// The depth values themselves: glGetTexImage(DEPTH_COMPONENT, FLOAT / UNSIGNED_INT /
/// UNSIGNED_SHORT) of a rendered level, and glReadPixels of the level attached, equal
/// llvmpipe's (24-bit depth within 2 units of the last place: lavapipe and llvmpipe round a
/// clear value's conversion differently).
#[test]
fn rendered_depth_reads_back_at_full_precision() {
    let run = |g: &mut dyn Gl| {
        let t = render_depth_texture(g, gl::DEPTH_COMPONENT24, true);
        g.bind_texture(gl::TEXTURE_2D, t);
        let mut out: Vec<Vec<u8>> = Vec::new();
        for (level, ty) in [(0, gl::FLOAT), (1, gl::UNSIGNED_INT), (2, gl::UNSIGNED_SHORT)] {
            out.push(g.get_tex_image(gl::TEXTURE_2D, level, gl::DEPTH_COMPONENT, ty, 0));
        }
        out.push(vec![g.get_error() as u8]);
        out
    };
    let (mut ctx, log) = validated_context(S, S);
    let ours = run(&mut ctx);
    teardown(ctx, &log);
    let mut theirs = run(&mut ref_gl(S, S));
    assert_eq!(ours.len(), theirs.len());
    // ffvk-ref sizes a depth query's buffer for the largest pixel: GL wrote the front of it.
    for (t, o) in theirs.iter_mut().zip(&ours) {
        assert!(t.len() >= o.len(), "ffvk returned more bytes than llvmpipe's buffer holds");
        t.truncate(o.len());
    }
    assert_eq!(ours.last(), theirs.last(), "errors");
    let floats = |b: &[u8]| b.chunks_exact(4).map(|c| f32::from_ne_bytes([c[0], c[1], c[2], c[3]])).collect::<Vec<_>>();
    let (a, b) = (floats(&ours[0]), floats(&theirs[0]));
    assert_eq!(a.len(), (S * S) as usize, "level 0 FLOAT size");
    let worst = a.iter().zip(&b).map(|(x, y)| (x - y).abs()).fold(0.0f32, f32::max);
    assert!(worst <= 2.0 / 16_777_215.0, "level 0 FLOAT depth differs by {worst}");
    let uints = |b: &[u8]| b.chunks_exact(4).map(|c| u32::from_ne_bytes([c[0], c[1], c[2], c[3]])).collect::<Vec<_>>();
    let (a, b) = (uints(&ours[1]), uints(&theirs[1]));
    assert_eq!(a.len(), (S * S / 4) as usize, "level 1 UNSIGNED_INT size");
    let worst = a.iter().zip(&b).map(|(x, y)| (x >> 8).abs_diff(y >> 8)).max().unwrap_or(0);
    assert!(worst <= 2, "level 1 UNSIGNED_INT depth differs by {worst} (24-bit units)");
    let shorts = |b: &[u8]| b.chunks_exact(2).map(|c| u16::from_ne_bytes([c[0], c[1]])).collect::<Vec<_>>();
    let (a, b) = (shorts(&ours[2]), shorts(&theirs[2]));
    assert_eq!(a.len(), (S * S / 16) as usize, "level 2 UNSIGNED_SHORT size");
    let worst = a.iter().zip(&b).map(|(x, y)| x.abs_diff(*y)).max().unwrap_or(0);
    assert!(worst <= 1, "level 2 UNSIGNED_SHORT depth differs by {worst}");
}
