//! Depth cube-map faces as framebuffer-object depth attachments, against real GL
//! (llvmpipe): each face of a depth cube map (DEPTH_COMPONENT24 and DEPTH_COMPONENT32) is
//! attached with glFramebufferTexture2D(DEPTH_ATTACHMENT, TEXTURE_CUBE_MAP_POSITIVE_X + i),
//! cleared and drawn into with depth writes, read back with glReadPixels while attached,
//! then the cube map is sampled face by face in each DEPTH_TEXTURE_MODE.

use ffvk::{gl, Gl};
use ffvk_gl::shadow::DEPTH_TEXTURE_MODE;
use ffvk_gl::GLenum;
use ffvk_tests::*;

const DEPTH24: GLenum = 0x81A6;
const DEPTH32: GLenum = 0x81A7;
const S: u32 = 16;
const W: u32 = S * 6;
const H: u32 = S * 6;

/// A depth cube map of `internal`, every face rendered through one framebuffer object:
/// cleared to 1, a scissored strip cleared to a depth of its face, a triangle whose depth
/// varies with the face. `faces` false leaves all six at the first face's rendering (the
/// control: a renderer that drew into one face only).
fn render_cube(g: &mut dyn Gl, internal: GLenum, faces: bool) -> (u32, Vec<Vec<u8>>) {
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_CUBE_MAP, t);
    for i in 0..6 {
        let target = gl::TEXTURE_CUBE_MAP_POSITIVE_X + i;
        g.tex_image_2d(target, 0, internal as i32, S as i32, S as i32, 0, gl::DEPTH_COMPONENT, gl::FLOAT, None);
    }
    g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
    let fb = g.gen_framebuffers(1)[0];
    g.bind_framebuffer(gl::FRAMEBUFFER, fb);
    g.draw_buffer(gl::NONE);
    g.read_buffer(gl::NONE);
    g.viewport(0, 0, S as i32, S as i32);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    let mut reads = Vec::new();
    for i in 0..6u32 {
        let target = gl::TEXTURE_CUBE_MAP_POSITIVE_X + i;
        g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, target, t, 0);
        reads.push(vec![g.check_framebuffer_status(gl::FRAMEBUFFER) as u8]);
        let k = if faces { i } else { 0 };
        g.clear_depth(1.0);
        g.clear(gl::DEPTH_BUFFER_BIT);
        g.enable(gl::SCISSOR_TEST);
        g.scissor(k as i32, 0, 3, S as i32);
        g.clear_depth(0.1 + 0.05 * f64::from(k));
        g.clear(gl::DEPTH_BUFFER_BIT);
        g.disable(gl::SCISSOR_TEST);
        g.enable(gl::DEPTH_TEST);
        g.begin(gl::TRIANGLES);
        let z = -0.6 + 0.25 * k as f32;
        g.vertex3f(-0.5, -1.0, z);
        g.vertex3f(1.0, -0.8 + 0.2 * k as f32, 0.9);
        g.vertex3f(0.2, 1.0, z + 0.3);
        g.end();
        g.disable(gl::DEPTH_TEST);
        let mut v = g.read_pixels(0, 0, S as i32, S as i32, gl::DEPTH_COMPONENT, gl::FLOAT);
        v.truncate((S * S * 4) as usize);
        reads.push(v);
    }
    g.bind_framebuffer(gl::FRAMEBUFFER, 0);
    g.delete_framebuffers(&[fb]);
    (t, reads)
}

/// Direction of point (a, b) ∈ [-1, 1]² on cube face `i` (GL's face orientation).
fn direction(i: u32, a: f32, b: f32) -> [f32; 3] {
    match i {
        0 => [1.0, -b, -a],
        1 => [-1.0, -b, a],
        2 => [a, 1.0, b],
        3 => [a, -1.0, -b],
        4 => [a, -b, 1.0],
        _ => [-a, -b, -1.0],
    }
}

/// Rows: DEPTH_COMPONENT24 in LUMINANCE, INTENSITY (over a blend) and ALPHA; then the
/// same for DEPTH_COMPONENT32; columns: the six faces.
fn scene(faces: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        let cubes = [render_cube(g, DEPTH24, faces).0, render_cube(g, DEPTH32, faces).0];
        g.viewport(0, 0, W as i32, H as i32);
        ortho_window(g, W, H);
        g.clear_color(0.2, 0.6, 0.9, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        g.enable(gl::TEXTURE_CUBE_MAP);
        g.color4f(1.0, 0.5, 0.25, 1.0);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
        g.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
        let modes = [gl::LUMINANCE, gl::INTENSITY, gl::ALPHA];
        for (c, &cube) in cubes.iter().enumerate() {
            g.bind_texture(gl::TEXTURE_CUBE_MAP, cube);
            for (m, &mode) in modes.iter().enumerate() {
                g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, DEPTH_TEXTURE_MODE, mode as i32);
                if mode == gl::ALPHA {
                    g.enable(gl::BLEND);
                } else {
                    g.disable(gl::BLEND);
                }
                let y0 = ((c * 3 + m) as u32 * S) as f32;
                for i in 0..6u32 {
                    let x0 = (i * S) as f32;
                    g.begin(gl::QUADS);
                    for (u, v) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
                        let [x, y, z] = direction(i, 1.9 * u - 0.95, 1.9 * v - 0.95);
                        g.tex_coord3f(x, y, z);
                        g.vertex2f(x0 + u * S as f32, y0 + v * S as f32);
                    }
                    g.end();
                }
            }
        }
    }
}

#[test]
fn depth_cube_faces_render_as_fbo_depth_as_llvmpipe() {
    judge("depth_cube_fbo", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// Each face's status while attached and its depth read back with glReadPixels(FLOAT)
/// equal llvmpipe's (within two 24-bit units: lavapipe and llvmpipe round clear values'
/// conversions differently).
#[test]
fn depth_cube_faces_read_back_as_llvmpipe() {
    let run = |g: &mut dyn Gl| {
        let mut out = render_cube(g, DEPTH24, true).1;
        out.extend(render_cube(g, DEPTH32, true).1);
        out.push(vec![g.get_error() as u8]);
        out
    };
    let (mut ctx, log) = validated_context(S, S);
    let ours = run(&mut ctx);
    teardown(ctx, &log);
    let theirs = run(&mut ref_gl(S, S));
    assert_eq!(ours.len(), theirs.len());
    let floats = |b: &[u8]| b.chunks_exact(4).map(|c| f32::from_ne_bytes([c[0], c[1], c[2], c[3]])).collect::<Vec<_>>();
    for (k, (o, t)) in ours.iter().zip(&theirs).enumerate() {
        if o.len() <= 1 {
            assert_eq!(o, t, "entry {k}: status or error");
            continue;
        }
        let (a, b) = (floats(o), floats(t));
        assert_eq!(a.len(), b.len(), "entry {k}: size");
        let worst = a.iter().zip(&b).map(|(x, y)| (x - y).abs()).fold(0.0f32, f32::max);
        assert!(worst <= 2.0 / 16_777_215.0, "entry {k}: depth differs by {worst}");
    }
}
