//! Reading back a framebuffer whose colour attachment is a texture of a base format other
//! than RGBA (LUMINANCE, LUMINANCE_ALPHA, INTENSITY, ALPHA, RGB): glReadPixels returns the
//! attachment's components as GL maps them (L → R = L, G = B = 0, A = 1; RGB → A = 1: the
//! table glGetTexImage uses too), after an upload and after a clear through the
//! framebuffer. Compared byte for byte with real GL (llvmpipe), including the
//! framebuffer's completeness (piglit's getteximage-luminance reads an L attachment).

use ffvk::{gl, Gl};
use ffvk_tests::*;

const FORMATS: &[(&str, u32)] = &[
    ("LUMINANCE", gl::LUMINANCE),
    ("LUMINANCE_ALPHA", gl::LUMINANCE_ALPHA),
    ("INTENSITY", gl::INTENSITY),
    ("ALPHA", gl::ALPHA),
    ("RGB", gl::RGB),
];

/// Per format: the completeness, the bytes read after the upload and after a clear.
fn run(g: &mut dyn Gl) -> Vec<String> {
    let mut out = Vec::new();
    for &(name, internal) in FORMATS {
        let tex = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, tex);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        // 2×2 RGBA texels, each channel distinct.
        let px: Vec<u8> = (0..16).map(|i| (i * 16 + 8) as u8).collect();
        g.tex_image_2d(gl::TEXTURE_2D, 0, internal as i32, 2, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&px));
        let fb = g.gen_framebuffers(1)[0];
        g.bind_framebuffer(gl::FRAMEBUFFER, fb);
        g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, tex, 0);
        let status = g.check_framebuffer_status(gl::FRAMEBUFFER);
        out.push(format!("{name}: status 0x{status:04x}"));
        if status == gl::FRAMEBUFFER_COMPLETE {
            out.push(format!("{name}: uploaded {:?}", g.read_pixels(0, 0, 2, 2, gl::RGBA, gl::UNSIGNED_BYTE)));
            g.clear_color(0.25, 0.5, 0.75, 0.625);
            g.clear(gl::COLOR_BUFFER_BIT);
            out.push(format!("{name}: cleared {:?}", g.read_pixels(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE)));
        }
        out.push(format!("{name}: error 0x{:04x}", g.get_error()));
        g.bind_framebuffer(gl::FRAMEBUFFER, 0);
        g.delete_framebuffers(&[fb]);
        g.delete_textures(&[tex]);
    }
    out
}

#[test]
fn reads_of_luminance_intensity_and_alpha_attachments() {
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
