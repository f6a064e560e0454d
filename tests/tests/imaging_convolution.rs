//! ARB_imaging convolution (GL 2.1 §3.6.3): 1D, 2D and separable filters with each border
//! mode, filter formats, filter and post-convolution scale/bias, the reduced image size,
//! glCopyConvolutionFilter, the convolved glCopyPixels/glReadPixels/glTexImage, errors,
//! display lists and glPushAttrib.
//!
//! llvmpipe has no ARB_imaging, so the expectations are ANALYTIC: every expected pixel is
//! computed here from the ARB_imaging formulas (an implementation independent of ffvk's),
//! then quantised to 8 bits; ffvk must match within 1/255 (float rounding order).

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const W: u32 = 16;
const H: u32 = 16;
/// Where the images are drawn (glWindowPos).
const AT: (usize, usize) = (2, 3);

type Px = [f32; 4];
/// A filter internal format, the components it filters, its coefficients from RGBA.
type FormatCase = (GLenum, [bool; 4], fn(Px) -> Px);

/// A w×h image with distinct, non-saturating values in every component.
fn image(w: usize, h: usize) -> Vec<Px> {
    (0..w * h)
        .map(|i| {
            let (x, y) = ((i % w) as f32, (i / w) as f32);
            [0.05 + 0.1 * x, 0.1 + 0.12 * y, 0.08 * (x + y) + 0.02, 0.9 - 0.07 * x]
        })
        .collect()
}

fn float_bytes(px: &[Px]) -> Vec<u8> {
    px.iter().flatten().flat_map(|v| v.to_ne_bytes()).collect()
}

fn unorm(v: f32) -> u8 {
    (v.clamp(0.0, 1.0) * 255.0 + 0.5) as u8
}

/// The reference convolution: `k(n, m)` the coefficients, `mask` the filtered components,
/// the border mode and colour. Returns the new size and pixels.
#[allow(clippy::too_many_arguments)]
fn reference(
    img: &[Px],
    (w, h): (usize, usize),
    (fw, fh): (usize, usize),
    k: &dyn Fn(usize, usize) -> Px,
    mask: [bool; 4],
    mode: GLenum,
    border: Px,
) -> (usize, usize, Vec<Px>) {
    let (nw, nh) = if mode == gl::REDUCE { (w + 1 - fw, h + 1 - fh) } else { (w, h) };
    let (cw, ch) = ((fw / 2) as i64, (fh / 2) as i64);
    let at = |x: i64, y: i64| -> Px {
        if x >= 0 && y >= 0 && (x as usize) < w && (y as usize) < h {
            img[y as usize * w + x as usize]
        } else if mode == gl::REPLICATE_BORDER {
            img[y.clamp(0, h as i64 - 1) as usize * w + x.clamp(0, w as i64 - 1) as usize]
        } else {
            border
        }
    };
    let shift = if mode == gl::REDUCE { (0, 0) } else { (cw, ch) };
    let mut out = Vec::new();
    for y in 0..nh as i64 {
        for x in 0..nw as i64 {
            let mut s = [0.0f32; 4];
            for m in 0..fh {
                for n in 0..fw {
                    let c = at(x + n as i64 - shift.0, y + m as i64 - shift.1);
                    let f = k(n, m);
                    for j in 0..4 {
                        s[j] += c[j] * f[j];
                    }
                }
            }
            let centre = at(x + cw - shift.0, y + ch - shift.1);
            out.push([0, 1, 2, 3].map(|j| if mask[j] { s[j] } else { centre[j] }));
        }
    }
    (nw, nh, out)
}

/// The framebuffer expected after clearing to 0 and drawing `img` (w×h) at [`AT`].
fn framebuffer(w: usize, h: usize, img: &[Px]) -> Vec<u8> {
    let mut fb = vec![0u8; (W * H * 4) as usize];
    for y in 0..h {
        for x in 0..w {
            let (fx, fy) = (x + AT.0, y + AT.1);
            if fx < W as usize && fy < H as usize {
                let at = (fy * W as usize + fx) * 4;
                fb[at..at + 4].copy_from_slice(&img[y * w + x].map(unorm));
            }
        }
    }
    fb
}

fn assert_close(what: &str, ours: &[u8], expected: &[u8]) {
    assert_eq!(ours.len(), expected.len(), "{what}: size");
    let bad: Vec<String> = ours
        .iter()
        .zip(expected)
        .enumerate()
        .filter(|(_, (a, b))| a.abs_diff(**b) > 1)
        .take(8)
        .map(|(i, (a, b))| format!("byte {i} (pixel {}, comp {}): ffvk {a}, GL {b}", i / 4, i % 4))
        .collect();
    assert!(bad.is_empty(), "{what}:\n{}", bad.join("\n"));
}

fn clear(g: &mut dyn Gl) {
    g.clear_color(0.0, 0.0, 0.0, 0.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.window_pos2i(AT.0 as i32, AT.1 as i32);
}

/// The whole framebuffer, read with convolution and the post-convolution transfer off
/// (glReadPixels goes through them too).
fn read_all(g: &mut dyn Gl) -> Vec<u8> {
    g.push_attrib(gl::PIXEL_MODE_BIT);
    for cap in [gl::CONVOLUTION_1D, gl::CONVOLUTION_2D, gl::SEPARABLE_2D] {
        g.disable(cap);
    }
    for j in 0..4 {
        g.pixel_transfer_f(gl::POST_CONVOLUTION_RED_SCALE + j, 1.0);
        g.pixel_transfer_f(gl::POST_CONVOLUTION_RED_BIAS + j, 0.0);
    }
    let px = g.read_pixels(0, 0, W as i32, H as i32, gl::RGBA, gl::UNSIGNED_BYTE);
    g.pop_attrib();
    px
}

/// A 3×3 filter with distinct coefficients in each component.
fn kernel_3x3() -> Vec<Px> {
    (0..9).map(|i| [0.05 * i as f32, 0.1 - 0.01 * i as f32, 0.02 * (i % 3) as f32 + 0.03, 0.11]).collect()
}

#[test]
fn filter_2d_with_each_border_mode() {
    let (mut g, log) = validated_context(W, H);
    let (w, h) = (6, 5);
    let img = image(w, h);
    let f = kernel_3x3();
    g.convolution_filter_2d(gl::CONVOLUTION_2D, gl::RGBA, 3, 3, gl::RGBA, gl::FLOAT, &float_bytes(&f));
    g.enable(gl::CONVOLUTION_2D);
    let border = [0.4, 0.2, 0.9, 0.5];
    g.convolution_parameter_fv(gl::CONVOLUTION_2D, gl::CONVOLUTION_BORDER_COLOR, &border);
    for mode in [gl::REDUCE, gl::CONSTANT_BORDER, gl::REPLICATE_BORDER] {
        g.convolution_parameter_f(gl::CONVOLUTION_2D, gl::CONVOLUTION_BORDER_MODE, mode as f32);
        clear(&mut g);
        g.draw_pixels(w as i32, h as i32, gl::RGBA, gl::FLOAT, &float_bytes(&img));
        let (nw, nh, out) = reference(&img, (w, h), (3, 3), &|n, m| f[m * 3 + n], [true; 4], mode, border);
        assert_close(&format!("mode 0x{mode:04X}"), &read_all(&mut g), &framebuffer(nw, nh, &out));
    }
    assert_eq!(g.get_error(), gl::NO_ERROR);
    teardown(g, &log);
}

#[test]
fn separable_filter_and_precedence() {
    let (mut g, log) = validated_context(W, H);
    let (w, h) = (7, 5);
    let img = image(w, h);
    let row: Vec<Px> = vec![[0.25, 0.5, 0.125, 0.3], [0.5, 0.25, 0.75, 0.4], [0.25, 0.125, 0.0625, 0.2]];
    let col: Vec<Px> = vec![[0.5, 1.0, 0.5, 0.25], [0.5, 0.5, 1.5, 1.0]];
    g.separable_filter_2d(
        gl::SEPARABLE_2D,
        gl::RGBA8,
        3,
        2,
        gl::RGBA,
        gl::FLOAT,
        &float_bytes(&row),
        &float_bytes(&col),
    );
    g.enable(gl::SEPARABLE_2D);
    let k = |n: usize, m: usize| [0, 1, 2, 3].map(|j| row[n][j] * col[m][j]);
    for mode in [gl::REDUCE, gl::CONSTANT_BORDER, gl::REPLICATE_BORDER] {
        g.convolution_parameter_f(gl::SEPARABLE_2D, gl::CONVOLUTION_BORDER_MODE, mode as f32);
        clear(&mut g);
        g.draw_pixels(w as i32, h as i32, gl::RGBA, gl::FLOAT, &float_bytes(&img));
        let (nw, nh, out) = reference(&img, (w, h), (3, 2), &k, [true; 4], mode, [0.0; 4]);
        assert_close(&format!("separable 0x{mode:04X}"), &read_all(&mut g), &framebuffer(nw, nh, &out));
    }
    // CONVOLUTION_2D takes precedence over SEPARABLE_2D (a 1×1 filter of 0.5 here).
    g.convolution_filter_2d(gl::CONVOLUTION_2D, gl::RGBA, 1, 1, gl::RGBA, gl::FLOAT, &float_bytes(&[[0.5; 4]]));
    g.enable(gl::CONVOLUTION_2D);
    clear(&mut g);
    g.draw_pixels(w as i32, h as i32, gl::RGBA, gl::FLOAT, &float_bytes(&img));
    let half: Vec<Px> = img.iter().map(|p| p.map(|v| v * 0.5)).collect();
    assert_close("2D before separable", &read_all(&mut g), &framebuffer(w, h, &half));
    // CONVOLUTION_1D does not apply to glDrawPixels.
    g.disable(gl::CONVOLUTION_2D);
    g.disable(gl::SEPARABLE_2D);
    g.convolution_filter_1d(gl::CONVOLUTION_1D, gl::RGBA, 1, gl::RGBA, gl::FLOAT, &float_bytes(&[[0.0; 4]]));
    g.enable(gl::CONVOLUTION_1D);
    clear(&mut g);
    g.draw_pixels(w as i32, h as i32, gl::RGBA, gl::FLOAT, &float_bytes(&img));
    assert_close("1D leaves DrawPixels", &read_all(&mut g), &framebuffer(w, h, &img));
    assert_eq!(g.get_error(), gl::NO_ERROR);
    teardown(g, &log);
}

/// Which components each filter internal format filters (GL 2.1 table 3.17), with the
/// filter scale and bias applied when the filter is defined and the post-convolution
/// scale and bias after the convolution.
#[test]
fn filter_formats_scales_and_biases() {
    let (mut g, log) = validated_context(W, H);
    let (w, h) = (5, 4);
    let img = image(w, h);
    // A 3×1 filter given as RGBA floats; L and I are taken from R.
    let given: Vec<Px> = vec![[0.2, 0.9, 0.1, 0.3], [0.4, 0.1, 0.5, 0.2], [0.1, 0.3, 0.2, 0.4]];
    let (scale, bias) = ([1.5, 0.5, 2.0, 1.0], [0.05, 0.0, -0.02, 0.1]);
    let (post_scale, post_bias) = ([0.8, 1.2, 1.0, 0.9], [0.02, -0.03, 0.0, 0.05]);
    let cases: [FormatCase; 6] = [
        (gl::ALPHA, [false, false, false, true], |c| [0.0, 0.0, 0.0, c[3]]),
        (gl::LUMINANCE8, [true, true, true, false], |c| [c[0], c[0], c[0], 0.0]),
        (gl::LUMINANCE_ALPHA, [true; 4], |c| [c[0], c[0], c[0], c[3]]),
        (gl::INTENSITY16, [true; 4], |c| [c[0]; 4]),
        (gl::RGB, [true, true, true, false], |c| [c[0], c[1], c[2], 0.0]),
        (gl::RGBA4, [true; 4], |c| c),
    ];
    g.convolution_parameter_fv(gl::CONVOLUTION_2D, gl::CONVOLUTION_FILTER_SCALE, &scale);
    g.convolution_parameter_fv(gl::CONVOLUTION_2D, gl::CONVOLUTION_FILTER_BIAS, &bias);
    g.enable(gl::CONVOLUTION_2D);
    for (internal, mask, coef) in cases {
        g.convolution_filter_2d(gl::CONVOLUTION_2D, internal, 3, 1, gl::RGBA, gl::FLOAT, &float_bytes(&given));
        let k: Vec<Px> = given.iter().map(|c| coef([0, 1, 2, 3].map(|j| c[j] * scale[j] + bias[j]))).collect();
        for j in 0..4 {
            g.pixel_transfer_f(gl::POST_CONVOLUTION_RED_SCALE + j as u32, post_scale[j]);
            g.pixel_transfer_f(gl::POST_CONVOLUTION_RED_BIAS + j as u32, post_bias[j]);
        }
        clear(&mut g);
        g.draw_pixels(w as i32, h as i32, gl::RGBA, gl::FLOAT, &float_bytes(&img));
        let (nw, nh, out) = reference(&img, (w, h), (3, 1), &|n, _| k[n], mask, gl::REDUCE, [0.0; 4]);
        let out: Vec<Px> = out.iter().map(|p| [0, 1, 2, 3].map(|j| p[j] * post_scale[j] + post_bias[j])).collect();
        assert_close(&format!("internal 0x{internal:04X}"), &read_all(&mut g), &framebuffer(nw, nh, &out));
        // The stored filter as glGetConvolutionFilter returns it (table 6.1).
        let back = g.get_convolution_filter(gl::CONVOLUTION_2D, gl::RGBA, gl::FLOAT);
        let back: Vec<f32> = back.chunks_exact(4).map(|b| f32::from_ne_bytes([b[0], b[1], b[2], b[3]])).collect();
        let first = k[0];
        let want = match internal {
            gl::ALPHA => [0.0, 0.0, 0.0, first[3]],
            gl::LUMINANCE8 | gl::INTENSITY16 => [first[0], 0.0, 0.0, 1.0],
            gl::LUMINANCE_ALPHA => [first[0], 0.0, 0.0, first[3]],
            gl::RGB => [first[0], first[1], first[2], 1.0],
            _ => first,
        };
        assert!(back[..4].iter().zip(want).all(|(a, b)| (a - b).abs() < 1e-6), "{internal:04X}: {back:?} vs {want:?}");
        assert_eq!(g.get_convolution_parameter_fv(gl::CONVOLUTION_2D, gl::CONVOLUTION_FORMAT), [internal as f32]);
    }
    assert_eq!(g.get_float_v(gl::POST_CONVOLUTION_GREEN_SCALE), [1.2]);
    assert_eq!(g.get_float_v(gl::POST_CONVOLUTION_ALPHA_BIAS), [0.05]);
    assert_eq!(g.get_error(), gl::NO_ERROR);
    teardown(g, &log);
}

/// REDUCE shrinks the image: glDrawPixels draws the smaller one, glTexImage2D/1D get the
/// reduced size, glReadPixels returns the smaller image; a filter larger than the image
/// leaves nothing (no error).
#[test]
fn reduce_changes_the_image_size() {
    let (mut g, log) = validated_context(W, H);
    let (w, h) = (6, 5);
    let img = image(w, h);
    let ones = float_bytes(&[[1.0 / 9.0; 4]; 9]);
    g.convolution_filter_2d(gl::CONVOLUTION_2D, gl::RGBA, 3, 3, gl::RGBA, gl::FLOAT, &ones);
    g.enable(gl::CONVOLUTION_2D);
    let t = g.gen_textures(2);
    g.bind_texture(gl::TEXTURE_2D, t[0]);
    g.tex_image_2d(
        gl::TEXTURE_2D,
        0,
        gl::RGBA as i32,
        w as i32,
        h as i32,
        0,
        gl::RGBA,
        gl::FLOAT,
        Some(&float_bytes(&img)),
    );
    assert_eq!(g.get_tex_level_parameter_i(gl::TEXTURE_2D, 0, gl::TEXTURE_WIDTH), 4);
    assert_eq!(g.get_tex_level_parameter_i(gl::TEXTURE_2D, 0, gl::TEXTURE_HEIGHT), 3);
    let (_, _, box3) = reference(&img, (w, h), (3, 3), &|_, _| [1.0 / 9.0; 4], [true; 4], gl::REDUCE, [0.0; 4]);
    g.disable(gl::CONVOLUTION_2D);
    let texels = g.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, 0);
    let want: Vec<u8> = box3.iter().flat_map(|p| p.map(unorm)).collect();
    assert_close("glTexImage2D convolved", &texels, &want);
    // glTexImage1D: only CONVOLUTION_1D applies, with height 1.
    g.enable(gl::CONVOLUTION_2D);
    g.convolution_filter_1d(gl::CONVOLUTION_1D, gl::RGBA, 2, gl::RGBA, gl::FLOAT, &float_bytes(&[[0.5; 4], [0.25; 4]]));
    g.enable(gl::CONVOLUTION_1D);
    g.bind_texture(gl::TEXTURE_1D, t[1]);
    g.tex_image_1d(gl::TEXTURE_1D, 0, gl::RGBA as i32, w as i32, 0, gl::RGBA, gl::FLOAT, Some(&float_bytes(&img[..w])));
    assert_eq!(g.get_tex_level_parameter_i(gl::TEXTURE_1D, 0, gl::TEXTURE_WIDTH), 5);
    let (_, _, row) =
        reference(&img[..w], (w, 1), (2, 1), &|n, _| [[0.5; 4], [0.25; 4]][n], [true; 4], gl::REDUCE, [0.0; 4]);
    g.disable(gl::CONVOLUTION_1D);
    let texels = g.get_tex_image(gl::TEXTURE_1D, 0, gl::RGBA, gl::UNSIGNED_BYTE, 0);
    assert_close("glTexImage1D convolved", &texels, &row.iter().flat_map(|p| p.map(unorm)).collect::<Vec<_>>());
    // glDrawPixels draws the 4×3 image; glReadPixels of it convolved returns 2×1.
    g.disable(gl::CONVOLUTION_2D);
    clear(&mut g);
    g.enable(gl::CONVOLUTION_2D);
    g.draw_pixels(w as i32, h as i32, gl::RGBA, gl::FLOAT, &float_bytes(&img));
    g.disable(gl::CONVOLUTION_2D);
    assert_close("smaller image drawn", &read_all(&mut g), &framebuffer(4, 3, &box3));
    g.enable(gl::CONVOLUTION_2D);
    let read = g.read_pixels(AT.0 as i32, AT.1 as i32, 4, 3, gl::RGBA, gl::UNSIGNED_BYTE);
    let drawn: Vec<Px> = box3.iter().map(|p| p.map(|v| f32::from(unorm(v)) / 255.0)).collect();
    let (_, _, twice) = reference(&drawn, (4, 3), (3, 3), &|_, _| [1.0 / 9.0; 4], [true; 4], gl::REDUCE, [0.0; 4]);
    assert_close("glReadPixels convolved", &read, &twice.iter().flat_map(|p| p.map(unorm)).collect::<Vec<_>>());
    // A filter larger than the image: nothing drawn, no error.
    clear(&mut g);
    g.draw_pixels(2, 2, gl::RGBA, gl::FLOAT, &float_bytes(&img[..4]));
    g.disable(gl::CONVOLUTION_2D);
    assert_close("nothing drawn", &read_all(&mut g), &framebuffer(0, 0, &[]));
    assert_eq!(g.get_error(), gl::NO_ERROR);
    teardown(g, &log);
}

/// glCopyConvolutionFilter2D/1D take the filter from the read buffer; glCopyPixels is
/// convolved as glDrawPixels.
#[test]
fn copy_convolution_filter_and_copy_pixels() {
    let (mut g, log) = validated_context(W, H);
    let (w, h) = (4, 3);
    // Exact 8-bit values, so the filter read back is exactly n/255.
    let src: Vec<Px> =
        (0..w * h).map(|i| [i as f32 * 8.0 / 255.0, 20.0 / 255.0, (100 - i) as f32 / 255.0, 1.0]).collect();
    clear(&mut g);
    g.draw_pixels(w as i32, h as i32, gl::RGBA, gl::FLOAT, &float_bytes(&src));
    g.copy_convolution_filter_2d(gl::CONVOLUTION_2D, gl::RGB, AT.0 as i32, AT.1 as i32, 3, 2);
    g.copy_convolution_filter_1d(gl::CONVOLUTION_1D, gl::LUMINANCE, AT.0 as i32 + 1, AT.1 as i32, 3);
    assert_eq!(g.get_convolution_parameter_fv(gl::CONVOLUTION_2D, gl::CONVOLUTION_WIDTH), [3.0]);
    assert_eq!(g.get_convolution_parameter_fv(gl::CONVOLUTION_2D, gl::CONVOLUTION_HEIGHT), [2.0]);
    assert_eq!(g.get_convolution_parameter_fv(gl::CONVOLUTION_1D, gl::CONVOLUTION_WIDTH), [3.0]);
    let back = g.get_convolution_filter(gl::CONVOLUTION_2D, gl::RGBA, gl::UNSIGNED_BYTE);
    let want: Vec<u8> = (0..2).flat_map(|y| (0..3).map(move |x| y * w + x)).flat_map(|i| src[i].map(unorm)).collect();
    // RGB filter: alpha comes back as 1.
    let want: Vec<u8> = want.chunks(4).flat_map(|c| [c[0], c[1], c[2], 255]).collect();
    assert_eq!(back, want, "glCopyConvolutionFilter2D");
    let back = g.get_convolution_filter(gl::CONVOLUTION_1D, gl::LUMINANCE, gl::UNSIGNED_BYTE);
    assert_eq!(back, (1..4).map(|i| unorm(src[i][0])).collect::<Vec<_>>(), "glCopyConvolutionFilter1D (L = R)");
    // glCopyPixels of the drawn image through a 2×2 REPLICATE_BORDER filter.
    let f: Vec<Px> =
        vec![[0.25, 0.5, 0.25, 1.0], [0.5, 0.25, 0.25, 0.0], [0.125, 0.125, 0.25, 0.0], [0.125, 0.125, 0.25, 0.0]];
    g.convolution_filter_2d(gl::CONVOLUTION_2D, gl::RGBA, 2, 2, gl::RGBA, gl::FLOAT, &float_bytes(&f));
    g.convolution_parameter_f(gl::CONVOLUTION_2D, gl::CONVOLUTION_BORDER_MODE, gl::REPLICATE_BORDER as f32);
    g.enable(gl::CONVOLUTION_2D);
    g.window_pos2i(9, 9);
    g.copy_pixels(AT.0 as i32, AT.1 as i32, w as i32, h as i32, gl::COLOR);
    g.disable(gl::CONVOLUTION_2D);
    let got = g.read_pixels(9, 9, w as i32, h as i32, gl::RGBA, gl::UNSIGNED_BYTE);
    let (_, _, out) = reference(&src, (w, h), (2, 2), &|n, m| f[m * 2 + n], [true; 4], gl::REPLICATE_BORDER, [0.0; 4]);
    assert_close("glCopyPixels convolved", &got, &out.iter().flat_map(|p| p.map(unorm)).collect::<Vec<_>>());
    assert_eq!(g.get_error(), gl::NO_ERROR);
    teardown(g, &log);
}

/// Every error of the convolution calls (GL 2.1 §3.6.3 and the ARB_imaging spec), and that
/// a failing call changes nothing.
#[test]
fn errors() {
    let mut g = ffvk_gl::GlContext::new(ffvk_gl::NullBackend);
    let px = [0u8; 4096];
    let expect = |g: &mut ffvk_gl::GlContext<ffvk_gl::NullBackend>, what: &str, e: GLenum| {
        assert_eq!(g.get_error(), e, "{what}");
    };
    g.convolution_filter_1d(gl::CONVOLUTION_2D, gl::RGBA, 3, gl::RGBA, gl::UNSIGNED_BYTE, &px);
    expect(&mut g, "1D filter, 2D target", gl::INVALID_ENUM);
    g.convolution_filter_2d(gl::SEPARABLE_2D, gl::RGBA, 3, 3, gl::RGBA, gl::UNSIGNED_BYTE, &px);
    expect(&mut g, "2D filter, separable target", gl::INVALID_ENUM);
    g.separable_filter_2d(gl::CONVOLUTION_2D, gl::RGBA, 3, 3, gl::RGBA, gl::UNSIGNED_BYTE, &px, &px);
    expect(&mut g, "separable filter, 2D target", gl::INVALID_ENUM);
    g.convolution_filter_2d(gl::CONVOLUTION_2D, gl::DEPTH_COMPONENT, 3, 3, gl::RGBA, gl::UNSIGNED_BYTE, &px);
    expect(&mut g, "depth internal format", gl::INVALID_ENUM);
    g.convolution_filter_2d(gl::CONVOLUTION_2D, 5, 3, 3, gl::RGBA, gl::UNSIGNED_BYTE, &px);
    expect(&mut g, "internal format 5", gl::INVALID_ENUM);
    g.convolution_filter_2d(gl::CONVOLUTION_2D, gl::RGBA, 10, 3, gl::RGBA, gl::UNSIGNED_BYTE, &px);
    expect(&mut g, "width 10 > MAX_CONVOLUTION_WIDTH", gl::INVALID_VALUE);
    g.convolution_filter_2d(gl::CONVOLUTION_2D, gl::RGBA, 3, -1, gl::RGBA, gl::UNSIGNED_BYTE, &px);
    expect(&mut g, "height -1", gl::INVALID_VALUE);
    g.convolution_filter_1d(gl::CONVOLUTION_1D, gl::RGBA, 10, gl::RGBA, gl::UNSIGNED_BYTE, &px);
    expect(&mut g, "1D width 10", gl::INVALID_VALUE);
    g.convolution_filter_2d(gl::CONVOLUTION_2D, gl::RGBA, 3, 3, gl::COLOR_INDEX, gl::UNSIGNED_BYTE, &px);
    expect(&mut g, "COLOR_INDEX filter", gl::INVALID_ENUM);
    g.convolution_filter_2d(gl::CONVOLUTION_2D, gl::RGBA, 3, 3, gl::DEPTH_COMPONENT, gl::FLOAT, &px);
    expect(&mut g, "DEPTH_COMPONENT filter", gl::INVALID_ENUM);
    g.convolution_filter_2d(gl::CONVOLUTION_2D, gl::RGBA, 3, 3, gl::RGBA, gl::TEXTURE_2D, &px);
    expect(&mut g, "bad type", gl::INVALID_ENUM);
    g.convolution_filter_2d(gl::CONVOLUTION_2D, gl::RGBA, 3, 3, gl::RGBA, gl::UNSIGNED_BYTE_3_3_2, &px);
    expect(&mut g, "packed type of another format", gl::INVALID_OPERATION);
    g.convolution_filter_2d(gl::CONVOLUTION_2D, gl::RGBA, 3, 3, gl::RGBA, gl::UNSIGNED_BYTE, &px[..8]);
    expect(&mut g, "short client image", gl::INVALID_OPERATION);
    assert_eq!(g.get_convolution_parameter_fv(gl::CONVOLUTION_2D, gl::CONVOLUTION_WIDTH), [0.0], "nothing defined");
    g.convolution_parameter_f(gl::CONVOLUTION_2D, gl::CONVOLUTION_BORDER_MODE, gl::REPEAT as f32);
    expect(&mut g, "border mode REPEAT", gl::INVALID_ENUM);
    g.convolution_parameter_f(gl::CONVOLUTION_2D, gl::CONVOLUTION_BORDER_COLOR, 1.0);
    expect(&mut g, "scalar form of a vector parameter", gl::INVALID_ENUM);
    g.convolution_parameter_fv(gl::TEXTURE_2D, gl::CONVOLUTION_FILTER_SCALE, &[1.0; 4]);
    expect(&mut g, "parameter target", gl::INVALID_ENUM);
    g.convolution_parameter_fv(gl::CONVOLUTION_1D, gl::CONVOLUTION_WIDTH, &[1.0; 4]);
    expect(&mut g, "read-only pname", gl::INVALID_ENUM);
    assert!(g.get_convolution_parameter_fv(gl::TEXTURE_1D, gl::CONVOLUTION_WIDTH).is_empty());
    expect(&mut g, "get parameter target", gl::INVALID_ENUM);
    assert!(g.get_convolution_parameter_fv(gl::CONVOLUTION_1D, gl::TEXTURE_WIDTH).is_empty());
    expect(&mut g, "get parameter pname", gl::INVALID_ENUM);
    assert!(g.get_convolution_filter(gl::SEPARABLE_2D, gl::RGBA, gl::FLOAT).is_empty());
    expect(&mut g, "glGetConvolutionFilter of SEPARABLE_2D", gl::INVALID_ENUM);
    assert!(g.get_convolution_filter(gl::CONVOLUTION_2D, gl::DEPTH_COMPONENT, gl::FLOAT).is_empty());
    expect(&mut g, "glGetConvolutionFilter format", gl::INVALID_ENUM);
    assert_eq!(g.get_separable_filter(gl::CONVOLUTION_2D, gl::RGBA, gl::FLOAT), (Vec::new(), Vec::new()));
    expect(&mut g, "glGetSeparableFilter target", gl::INVALID_ENUM);
    g.copy_convolution_filter_2d(gl::CONVOLUTION_1D, gl::RGBA, 0, 0, 2, 2);
    expect(&mut g, "copy 2D, 1D target", gl::INVALID_ENUM);
    g.copy_convolution_filter_1d(gl::CONVOLUTION_1D, gl::RGBA, 0, 0, 12);
    expect(&mut g, "copy 1D width 12", gl::INVALID_VALUE);
    g.pixel_transfer_f(gl::POST_CONVOLUTION_ALPHA_BIAS + 1, 1.0);
    expect(&mut g, "pixel transfer next to POST_CONVOLUTION_ALPHA_BIAS", gl::INVALID_ENUM);
    g.begin(gl::POINTS);
    g.convolution_parameter_f(gl::CONVOLUTION_2D, gl::CONVOLUTION_BORDER_MODE, gl::CONSTANT_BORDER as f32);
    g.end();
    expect(&mut g, "inside glBegin", gl::INVALID_OPERATION);
    assert_eq!(g.get_convolution_parameter_fv(gl::CONVOLUTION_2D, gl::CONVOLUTION_BORDER_MODE), [gl::REDUCE as f32]);
    // Limits, initial values, the caps.
    for t in [gl::CONVOLUTION_1D, gl::CONVOLUTION_2D, gl::SEPARABLE_2D] {
        assert_eq!(g.get_convolution_parameter_fv(t, gl::MAX_CONVOLUTION_WIDTH), [9.0]);
        assert_eq!(g.get_convolution_parameter_fv(t, gl::MAX_CONVOLUTION_HEIGHT), [9.0]);
        assert_eq!(g.get_convolution_parameter_fv(t, gl::CONVOLUTION_FORMAT), [gl::RGBA as f32]);
        assert_eq!(g.get_convolution_parameter_fv(t, gl::CONVOLUTION_FILTER_SCALE), [1.0; 4]);
        assert_eq!(g.get_convolution_parameter_fv(t, gl::CONVOLUTION_BORDER_COLOR), [0.0; 4]);
        assert!(!g.is_enabled(t));
        g.enable(t);
        assert!(g.is_enabled(t));
        assert_eq!(g.get_integer_v(t), [1]);
        g.disable(t);
    }
    assert_eq!(g.get_error(), gl::NO_ERROR);
    assert!(g.get_string(gl::EXTENSIONS).unwrap_or_default().split(' ').any(|e| e == "GL_ARB_imaging"));
}

/// Display lists compile every defining call and parameter (with the client image of
/// compile time); the queries run at once (GL 2.1 §5.4). glPushAttrib(PIXEL_MODE_BIT)
/// saves the parameters, POST_CONVOLUTION values and the enables, ENABLE_BIT the enables.
#[test]
fn display_lists_and_attribute_stack() {
    let mut g = ffvk_gl::GlContext::new(ffvk_gl::NullBackend);
    let mut data: Vec<u8> = float_bytes(&[[0.5; 4], [0.25; 4]]);
    let l = g.gen_lists(1);
    g.new_list(l, gl::COMPILE);
    g.convolution_filter_1d(gl::CONVOLUTION_1D, gl::LUMINANCE, 2, gl::RGBA, gl::FLOAT, &data);
    g.convolution_parameter_f(gl::CONVOLUTION_1D, gl::CONVOLUTION_BORDER_MODE, gl::CONSTANT_BORDER as f32);
    g.convolution_parameter_fv(gl::CONVOLUTION_1D, gl::CONVOLUTION_BORDER_COLOR, &[0.5, 0.5, 0.5, 0.5]);
    g.pixel_transfer_f(gl::POST_CONVOLUTION_RED_SCALE, 2.0);
    g.enable(gl::CONVOLUTION_1D);
    // Queries are not compiled: they answer now, with the state before the list runs.
    assert_eq!(g.get_convolution_parameter_fv(gl::CONVOLUTION_1D, gl::CONVOLUTION_WIDTH), [0.0]);
    g.end_list();
    data.iter_mut().for_each(|b| *b = 0);
    assert!(!g.is_enabled(gl::CONVOLUTION_1D));
    assert_eq!(g.get_float_v(gl::POST_CONVOLUTION_RED_SCALE), [1.0]);
    g.call_list(l);
    assert!(g.is_enabled(gl::CONVOLUTION_1D));
    assert_eq!(g.get_convolution_parameter_fv(gl::CONVOLUTION_1D, gl::CONVOLUTION_WIDTH), [2.0]);
    assert_eq!(g.get_convolution_parameter_fv(gl::CONVOLUTION_1D, gl::CONVOLUTION_FORMAT), [gl::LUMINANCE as f32]);
    assert_eq!(g.get_convolution_parameter_fv(gl::CONVOLUTION_1D, gl::CONVOLUTION_BORDER_COLOR), [0.5; 4]);
    let f = g.get_convolution_filter(gl::CONVOLUTION_1D, gl::LUMINANCE, gl::FLOAT);
    let f: Vec<f32> = f.chunks_exact(4).map(|b| f32::from_ne_bytes([b[0], b[1], b[2], b[3]])).collect();
    assert_eq!(f, [0.5, 0.25], "the client image of compile time");
    assert_eq!(g.get_float_v(gl::POST_CONVOLUTION_RED_SCALE), [2.0]);
    // The attribute stack.
    g.push_attrib(gl::PIXEL_MODE_BIT);
    g.disable(gl::CONVOLUTION_1D);
    g.enable(gl::SEPARABLE_2D);
    g.convolution_parameter_f(gl::CONVOLUTION_1D, gl::CONVOLUTION_BORDER_MODE, gl::REDUCE as f32);
    g.pixel_transfer_f(gl::POST_CONVOLUTION_RED_SCALE, 3.0);
    g.convolution_filter_1d(gl::CONVOLUTION_1D, gl::RGBA, 1, gl::RGBA, gl::FLOAT, &float_bytes(&[[1.0; 4]]));
    g.pop_attrib();
    assert!(g.is_enabled(gl::CONVOLUTION_1D) && !g.is_enabled(gl::SEPARABLE_2D));
    assert_eq!(
        g.get_convolution_parameter_fv(gl::CONVOLUTION_1D, gl::CONVOLUTION_BORDER_MODE),
        [gl::CONSTANT_BORDER as f32]
    );
    assert_eq!(g.get_float_v(gl::POST_CONVOLUTION_RED_SCALE), [2.0]);
    assert_eq!(g.get_convolution_parameter_fv(gl::CONVOLUTION_1D, gl::CONVOLUTION_WIDTH), [1.0], "filters: no group");
    g.push_attrib(gl::ENABLE_BIT);
    g.disable(gl::CONVOLUTION_1D);
    g.enable(gl::CONVOLUTION_2D);
    g.pixel_transfer_f(gl::POST_CONVOLUTION_RED_SCALE, 4.0);
    g.pop_attrib();
    assert!(g.is_enabled(gl::CONVOLUTION_1D) && !g.is_enabled(gl::CONVOLUTION_2D));
    assert_eq!(g.get_float_v(gl::POST_CONVOLUTION_RED_SCALE), [4.0], "ENABLE_BIT keeps the transfer");
    // glGetConvolutionParameteriv's conversions.
    use ffvk_gl::imaging::convolution::{params_from_int, params_to_int};
    let c = params_from_int(gl::CONVOLUTION_BORDER_COLOR, &[i32::MAX, 0]);
    assert!((c[0] - 1.0).abs() < 1e-6 && c[1].abs() < 1e-6);
    assert_eq!(params_to_int(gl::CONVOLUTION_FILTER_SCALE, &[2.75]), [2]);
    assert_eq!(params_to_int(gl::CONVOLUTION_BORDER_COLOR, &[1.0]), [i32::MAX]);
    assert_eq!(g.get_error(), gl::NO_ERROR);
}
