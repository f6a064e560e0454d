//! GL_ARB_imaging's colour tables, colour matrix, histogram and minmax (GL 2.1 §3.6.3,
//! §3.6.5, §6.1.7–6.1.10). llvmpipe has no ARB_imaging, so the imaging values are ANALYTIC:
//! each expectation is computed here from the spec's formulas (table 3.16's look-up,
//! the matrix product, the histogram's round(clamp(c) × (width − 1)) bins). Where no
//! imaging state is set the image is compared with llvmpipe.

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const W: u32 = 16;
const H: u32 = 8;

/// 8-bit RGBA bytes of RGBA floats.
fn bytes(px: &[[f32; 4]]) -> Vec<u8> {
    px.iter().flat_map(|c| c.map(|v| (v.clamp(0.0, 1.0) * 255.0 + 0.5) as u8)).collect()
}

/// RGBA FLOAT client bytes.
fn floats(px: &[[f32; 4]]) -> Vec<u8> {
    px.iter().flatten().flat_map(|v| v.to_ne_bytes()).collect()
}

fn to_floats(b: &[u8]) -> Vec<f32> {
    b.chunks_exact(4).map(|c| f32::from_ne_bytes([c[0], c[1], c[2], c[3]])).collect()
}

/// Draws `px` (n×1, RGBA FLOAT) at window (0, 0) and reads n×1 back as RGBA8 with every
/// imaging stage off for the read.
fn draw_and_read(g: &mut dyn Gl, px: &[[f32; 4]], off: &dyn Fn(&mut dyn Gl)) -> Vec<[u8; 4]> {
    g.window_pos2i(0, 0);
    g.draw_pixels(px.len() as i32, 1, gl::RGBA, gl::FLOAT, &floats(px));
    off(g);
    g.read_pixels(0, 0, px.len() as i32, 1, gl::RGBA, gl::UNSIGNED_BYTE)
        .chunks_exact(4)
        .map(|c| [c[0], c[1], c[2], c[3]])
        .collect()
}

fn near(ours: &[[u8; 4]], want: &[[f32; 4]], what: &str) {
    let want: Vec<[u8; 4]> = bytes(want).chunks_exact(4).map(|c| [c[0], c[1], c[2], c[3]]).collect();
    for (i, (o, w)) in ours.iter().zip(&want).enumerate() {
        assert!(o.iter().zip(w).all(|(a, b)| a.abs_diff(*b) <= 1), "{what}: pixel {i}: ffvk {o:?}, spec {w:?}");
    }
    assert_eq!(ours.len(), want.len(), "{what}");
}

/// The table entries used below (width 4, RGBA), distinct in every component.
const TABLE: [[f32; 4]; 4] = [[0.9, 0.1, 0.5, 0.2], [0.7, 0.3, 0.6, 0.4], [0.5, 0.5, 0.7, 0.6], [0.3, 0.7, 0.8, 0.8]];
/// Source pixels: components that index every entry (round(c × 3)).
const SRC: [[f32; 4]; 4] = [[0.0, 0.4, 1.0, 0.7], [0.3, 0.0, 0.6, 1.0], [0.7, 1.0, 0.0, 0.3], [1.0, 0.6, 0.3, 0.0]];

/// GL 2.1 table 3.16, written out from the spec: index = round(clamp(c) × (w − 1)); the
/// table's R stands for L and I (its entries are stored from RGBA: L = R, I = R).
fn spec_lookup(base: GLenum, c: [f32; 4]) -> [f32; 4] {
    let e = |v: f32| TABLE[(v.clamp(0.0, 1.0) * 3.0).round() as usize];
    let [r, g, b, a] = c;
    match base {
        gl::ALPHA => [r, g, b, e(a)[3]],
        gl::LUMINANCE => [e(r)[0], e(g)[0], e(b)[0], a],
        gl::LUMINANCE_ALPHA => [e(r)[0], e(g)[0], e(b)[0], e(a)[3]],
        gl::INTENSITY => [e(r)[0], e(g)[0], e(b)[0], e(a)[0]],
        gl::RGB => [e(r)[0], e(g)[1], e(b)[2], a],
        _ => [e(r)[0], e(g)[1], e(b)[2], e(a)[3]],
    }
}

const BASES: [GLenum; 6] = [gl::ALPHA, gl::LUMINANCE, gl::LUMINANCE_ALPHA, gl::INTENSITY, gl::RGB, gl::RGBA];

/// Every table target and every base format: glDrawPixels through the table, the look-up
/// of table 3.16 exactly (±1 of 255 for the framebuffer's rounding).
#[test]
fn each_table_and_format_looks_up_per_table_3_16() {
    let (mut g, log) = validated_context(W, H);
    for target in [gl::COLOR_TABLE, gl::POST_CONVOLUTION_COLOR_TABLE, gl::POST_COLOR_MATRIX_COLOR_TABLE] {
        for base in BASES {
            g.color_table(target, base as i32, 4, gl::RGBA, gl::FLOAT, &floats(&TABLE));
            g.enable(target);
            assert_eq!(g.get_error(), gl::NO_ERROR);
            let ours = draw_and_read(&mut g, &SRC, &|g| g.disable(target));
            let want: Vec<[f32; 4]> = SRC.iter().map(|&c| spec_lookup(base, c)).collect();
            near(
                &ours,
                &want,
                &format!("{} {}", ffvk_gl::enum_name(target).unwrap(), ffvk_gl::enum_name(base).unwrap()),
            );
            assert_eq!(g.get_color_table_parameter_iv(target, gl::COLOR_TABLE_FORMAT), vec![base as i32]);
            assert_eq!(g.get_color_table_parameter_iv(target, gl::COLOR_TABLE_WIDTH), vec![4]);
        }
    }
    assert_eq!(g.get_error(), gl::NO_ERROR);
    teardown(g, &log);
}

/// COLOR_TABLE_SCALE/BIAS apply when the table is specified, then clamp; glColorSubTable
/// replaces entries; glGetColorTable returns them (missing components as 0: table 6.1);
/// glCopyColorTable reads the framebuffer row; the table applies to glReadPixels and
/// glTexImage2D too.
#[test]
fn table_specification_scale_bias_sub_copy_and_paths() {
    let (mut g, log) = validated_context(W, H);
    g.color_table_parameter_fv(gl::COLOR_TABLE, gl::COLOR_TABLE_SCALE, &[0.5, 1.0, 2.0, 1.0]);
    g.color_table_parameter_fv(gl::COLOR_TABLE, gl::COLOR_TABLE_BIAS, &[0.1, 0.0, 0.0, -0.5]);
    g.color_table(gl::COLOR_TABLE, gl::RGBA as i32, 4, gl::RGBA, gl::FLOAT, &floats(&TABLE));
    let got = to_floats(&g.get_color_table(gl::COLOR_TABLE, gl::RGBA, gl::FLOAT));
    for (i, e) in TABLE.iter().enumerate() {
        let want = [e[0] * 0.5 + 0.1, e[1], (e[2] * 2.0).min(1.0), (e[3] - 0.5).max(0.0)];
        for k in 0..4 {
            assert!((got[i * 4 + k] - want[k]).abs() < 1e-6, "entry {i}: {:?} vs {want:?}", &got[i * 4..i * 4 + 4]);
        }
    }
    assert_eq!(g.get_color_table_parameter_fv(gl::COLOR_TABLE, gl::COLOR_TABLE_SCALE), vec![0.5, 1.0, 2.0, 1.0]);
    // A LUMINANCE table returns (L, 0, 0, 0); sizes name only its components.
    g.color_table(
        gl::POST_COLOR_MATRIX_COLOR_TABLE,
        gl::LUMINANCE8 as i32,
        2,
        gl::LUMINANCE,
        gl::UNSIGNED_BYTE,
        &[51, 204],
    );
    let l = g.get_color_table(gl::POST_COLOR_MATRIX_COLOR_TABLE, gl::RGBA, gl::UNSIGNED_BYTE);
    assert_eq!(l, vec![51, 0, 0, 0, 204, 0, 0, 0]);
    let size = |g: &mut ffvk::Context, p| g.get_color_table_parameter_iv(gl::POST_COLOR_MATRIX_COLOR_TABLE, p)[0];
    assert_eq!((size(&mut g, gl::COLOR_TABLE_LUMINANCE_SIZE), size(&mut g, gl::COLOR_TABLE_RED_SIZE)), (8, 0));
    // glColorSubTable: entries 1..3 replaced (no scale/bias on that table).
    g.color_sub_table(gl::POST_COLOR_MATRIX_COLOR_TABLE, 1, 1, gl::LUMINANCE, gl::UNSIGNED_BYTE, &[102]);
    assert_eq!(g.get_color_table(gl::POST_COLOR_MATRIX_COLOR_TABLE, gl::LUMINANCE, gl::UNSIGNED_BYTE), vec![51, 102]);
    // glCopyColorTable: the framebuffer's first row.
    g.window_pos2i(0, 0);
    g.draw_pixels(4, 1, gl::RGBA, gl::FLOAT, &floats(&SRC));
    g.copy_color_table(gl::POST_CONVOLUTION_COLOR_TABLE, gl::RGB as i32, 0, 0, 4);
    let c = g.get_color_table(gl::POST_CONVOLUTION_COLOR_TABLE, gl::RGBA, gl::UNSIGNED_BYTE);
    let want: Vec<u8> = bytes(&SRC).chunks_exact(4).flat_map(|p| [p[0], p[1], p[2], 0]).collect();
    assert_eq!(c, want);
    g.copy_color_sub_table(gl::POST_CONVOLUTION_COLOR_TABLE, 2, 0, 0, 2);
    let c2 = g.get_color_table(gl::POST_CONVOLUTION_COLOR_TABLE, gl::RGBA, gl::UNSIGNED_BYTE);
    assert_eq!(&c2[8..16], &want[0..8]);
    // glReadPixels through an RGB table of TABLE (no scale/bias on POST_CONVOLUTION).
    g.color_table(gl::POST_CONVOLUTION_COLOR_TABLE, gl::RGB as i32, 4, gl::RGBA, gl::FLOAT, &floats(&TABLE));
    g.enable(gl::POST_CONVOLUTION_COLOR_TABLE);
    let read = g.read_pixels(0, 0, 4, 1, gl::RGBA, gl::FLOAT);
    g.disable(gl::POST_CONVOLUTION_COLOR_TABLE);
    let fb: Vec<[f32; 4]> = bytes(&SRC)
        .chunks_exact(4)
        .map(|p| p.iter().map(|&v| f32::from(v) / 255.0).collect::<Vec<_>>().try_into().unwrap())
        .collect();
    let read = to_floats(&read);
    for (i, c) in fb.iter().enumerate() {
        let want = spec_lookup(gl::RGB, *c);
        for k in 0..4 {
            assert!((read[i * 4 + k] - want[k]).abs() < 1e-5, "read {i}: {:?} vs {want:?}", &read[i * 4..i * 4 + 4]);
        }
    }
    // glTexImage2D through the same table: the texels are the looked-up colours.
    g.enable(gl::POST_CONVOLUTION_COLOR_TABLE);
    g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 4, 1, 0, gl::RGBA, gl::FLOAT, Some(&floats(&SRC)));
    g.disable(gl::POST_CONVOLUTION_COLOR_TABLE);
    let texels = g.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, 0);
    let want: Vec<[f32; 4]> = SRC.iter().map(|&c| spec_lookup(gl::RGB, c)).collect();
    near(&texels.chunks_exact(4).map(|c| [c[0], c[1], c[2], c[3]]).collect::<Vec<_>>(), &want, "teximage");
    assert_eq!(g.get_error(), gl::NO_ERROR);
    teardown(g, &log);
}

/// The colour matrix: R and B swapped, then POST_COLOR_MATRIX scale and bias; its stack,
/// glGet(COLOR_MATRIX) and the stack limit.
#[test]
fn color_matrix_swaps_red_and_blue_with_scale_and_bias() {
    let (mut g, log) = validated_context(W, H);
    g.matrix_mode(gl::COLOR);
    assert_eq!(g.get_integer_v(gl::MATRIX_MODE), vec![gl::COLOR as i32]);
    g.push_matrix();
    assert_eq!(g.get_integer_v(gl::COLOR_MATRIX_STACK_DEPTH), vec![2]);
    // Column-major: column 0 (R's contribution) goes to B, column 2 to R.
    let swap = [0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0];
    g.load_matrix_f(&swap);
    assert_eq!(g.get_float_v(gl::COLOR_MATRIX), swap.to_vec());
    g.pixel_transfer_f(gl::POST_COLOR_MATRIX_RED_SCALE, 0.5);
    g.pixel_transfer_f(gl::POST_COLOR_MATRIX_GREEN_BIAS, 0.25);
    assert_eq!(g.get_float_v(gl::POST_COLOR_MATRIX_RED_SCALE), vec![0.5]);
    let ours = draw_and_read(&mut g, &SRC, &|g| {
        g.pop_matrix();
        g.pixel_transfer_f(gl::POST_COLOR_MATRIX_RED_SCALE, 1.0);
        g.pixel_transfer_f(gl::POST_COLOR_MATRIX_GREEN_BIAS, 0.0);
    });
    let want: Vec<[f32; 4]> = SRC.iter().map(|&[r, gg, b, a]| [b * 0.5, gg + 0.25, r, a]).collect();
    near(&ours, &want, "colour matrix");
    assert_eq!(g.get_integer_v(gl::COLOR_MATRIX_STACK_DEPTH), vec![1]);
    assert_eq!(g.get_integer_v(gl::MAX_COLOR_MATRIX_STACK_DEPTH), vec![4]);
    for _ in 0..3 {
        g.push_matrix();
    }
    assert_eq!(g.get_error(), gl::NO_ERROR);
    g.push_matrix();
    assert_eq!(g.get_error(), gl::STACK_OVERFLOW);
    g.matrix_mode(gl::MODELVIEW);
    teardown(g, &log);
}

/// Histogram counts and minmax values after glDrawPixels, GetHistogram's reset flag,
/// the sink (nothing drawn) and the parameter queries.
#[test]
fn histogram_counts_minmax_values_and_sinks() {
    let (mut g, log) = validated_context(W, H);
    g.clear_color(0.0, 0.0, 0.0, 0.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.histogram(gl::HISTOGRAM, 8, gl::RGBA as i32, false);
    g.minmax(gl::MINMAX, gl::RGB as i32, false);
    g.enable(gl::HISTOGRAM);
    g.enable(gl::MINMAX);
    g.window_pos2i(0, 0);
    g.draw_pixels(4, 1, gl::RGBA, gl::FLOAT, &floats(&SRC));
    g.disable(gl::HISTOGRAM);
    g.disable(gl::MINMAX);
    // Spec: each component counted at round(clamp(c) × 7).
    let mut want = vec![[0u32; 4]; 8];
    for c in SRC {
        for k in 0..4 {
            want[(c[k] * 7.0).round() as usize][k] += 1;
        }
    }
    let got = to_floats(&g.get_histogram(gl::HISTOGRAM, true, gl::RGBA, gl::FLOAT));
    let got: Vec<[u32; 4]> = got.chunks_exact(4).map(|c| [0, 1, 2, 3].map(|k| c[k] as u32)).collect();
    assert_eq!(got, want);
    // Reset: all zero now; UNSIGNED_INT counts are the counts themselves.
    let zero = g.get_histogram(gl::HISTOGRAM, false, gl::RGBA, gl::UNSIGNED_INT);
    assert!(zero.iter().all(|&b| b == 0) && zero.len() == 8 * 16);
    // Minmax of an RGB minmax: alpha is not tracked (returned as 0).
    let mm = to_floats(&g.get_minmax(gl::MINMAX, false, gl::RGBA, gl::FLOAT));
    let comp = |k: usize, f: fn(f32, f32) -> f32| SRC.iter().map(|c| c[k]).reduce(f).unwrap();
    let want_mm = [
        comp(0, f32::min),
        comp(1, f32::min),
        comp(2, f32::min),
        0.0,
        comp(0, f32::max),
        comp(1, f32::max),
        comp(2, f32::max),
        0.0,
    ];
    assert_eq!(mm, want_mm.to_vec());
    // Parameters.
    assert_eq!(g.get_histogram_parameter_iv(gl::HISTOGRAM, gl::HISTOGRAM_WIDTH), vec![8]);
    assert_eq!(g.get_histogram_parameter_iv(gl::HISTOGRAM, gl::HISTOGRAM_FORMAT), vec![gl::RGBA as i32]);
    assert_eq!(g.get_histogram_parameter_iv(gl::HISTOGRAM, gl::HISTOGRAM_SINK), vec![0]);
    assert_eq!(g.get_minmax_parameter_iv(gl::MINMAX, gl::MINMAX_FORMAT), vec![gl::RGB as i32]);
    // Sink: counted, nothing drawn.
    g.histogram(gl::HISTOGRAM, 2, gl::LUMINANCE as i32, true);
    g.enable(gl::HISTOGRAM);
    g.window_pos2i(8, 0);
    g.draw_pixels(4, 1, gl::RGBA, gl::FLOAT, &floats(&SRC));
    g.disable(gl::HISTOGRAM);
    let fb = g.read_pixels(8, 0, 4, 1, gl::RGBA, gl::UNSIGNED_BYTE);
    assert!(fb.iter().all(|&b| b == 0), "the sink drew: {fb:?}");
    // LUMINANCE histogram: the red component's bins (0.0, 0.3 → 0; 0.7, 1.0 → 1).
    let l = to_floats(&g.get_histogram(gl::HISTOGRAM, false, gl::LUMINANCE, gl::FLOAT));
    assert_eq!(l, vec![2.0, 2.0]);
    // Minmax sink on glReadPixels: the values are taken and nothing is returned.
    g.minmax(gl::MINMAX, gl::LUMINANCE as i32, true);
    g.enable(gl::MINMAX);
    assert!(g.read_pixels(0, 0, 4, 1, gl::RGBA, gl::UNSIGNED_BYTE).is_empty());
    g.disable(gl::MINMAX);
    let mm = to_floats(&g.get_minmax(gl::MINMAX, true, gl::LUMINANCE, gl::FLOAT));
    assert_eq!(mm, vec![0.0, 1.0]);
    assert_eq!(g.get_error(), gl::NO_ERROR);
    teardown(g, &log);
}

/// Errors exactly per the ARB_imaging spec (and Mesa's order), each call having no effect.
#[test]
fn errors_per_spec() {
    let mut g = ffvk_gl::GlContext::new(ffvk_gl::NullBackend);
    let t4 = floats(&TABLE);
    let mut check = |what: &str, e: GLenum, f: &dyn Fn(&mut ffvk_gl::GlContext<ffvk_gl::NullBackend>)| {
        f(&mut g);
        assert_eq!(g.get_error(), e, "{what}");
    };
    check("bad target", gl::INVALID_ENUM, &|g| {
        g.color_table(gl::TEXTURE_2D, gl::RGBA as i32, 4, gl::RGBA, gl::FLOAT, &t4)
    });
    check("internal 4", gl::INVALID_ENUM, &|g| g.color_table(gl::COLOR_TABLE, 4, 4, gl::RGBA, gl::FLOAT, &t4));
    check("internal depth", gl::INVALID_ENUM, &|g| {
        g.color_table(gl::COLOR_TABLE, gl::DEPTH_COMPONENT as i32, 4, gl::RGBA, gl::FLOAT, &t4)
    });
    check("format index", gl::INVALID_ENUM, &|g| {
        g.color_table(gl::COLOR_TABLE, gl::RGBA as i32, 4, gl::COLOR_INDEX, gl::FLOAT, &t4)
    });
    check("bad type", gl::INVALID_ENUM, &|g| {
        g.color_table(gl::COLOR_TABLE, gl::RGBA as i32, 4, gl::RGBA, gl::RGBA, &t4)
    });
    check("packed mismatch", gl::INVALID_OPERATION, &|g| {
        g.color_table(gl::COLOR_TABLE, gl::RGBA as i32, 4, gl::RGBA, gl::UNSIGNED_BYTE_3_3_2, &t4)
    });
    check("width 3", gl::INVALID_VALUE, &|g| {
        g.color_table(gl::COLOR_TABLE, gl::RGBA as i32, 3, gl::RGBA, gl::FLOAT, &t4)
    });
    check("width -1", gl::INVALID_VALUE, &|g| {
        g.color_table(gl::COLOR_TABLE, gl::RGBA as i32, -1, gl::RGBA, gl::FLOAT, &t4)
    });
    check("width 512", gl::TABLE_TOO_LARGE, &|g| {
        g.color_table(gl::COLOR_TABLE, gl::RGBA as i32, 512, gl::RGBA, gl::UNSIGNED_BYTE, &[0; 2048])
    });
    check("short data", gl::INVALID_OPERATION, &|g| {
        g.color_table(gl::COLOR_TABLE, gl::RGBA as i32, 4, gl::RGBA, gl::FLOAT, &t4[..8])
    });
    check("none defined", gl::NO_ERROR, &|g| {
        assert_eq!(g.get_color_table_parameter_iv(gl::COLOR_TABLE, gl::COLOR_TABLE_WIDTH), vec![0])
    });
    // Proxies: no error, the answer in the proxy's state (width 0 when it would not fit).
    check("proxy 512", gl::NO_ERROR, &|g| {
        g.color_table(gl::PROXY_COLOR_TABLE, gl::RGBA as i32, 512, gl::RGBA, gl::FLOAT, &[])
    });
    check("proxy 512 answer", gl::NO_ERROR, &|g| {
        assert_eq!(g.get_color_table_parameter_iv(gl::PROXY_COLOR_TABLE, gl::COLOR_TABLE_WIDTH), vec![0])
    });
    check("proxy 256", gl::NO_ERROR, &|g| {
        g.color_table(gl::PROXY_COLOR_TABLE, gl::LUMINANCE_ALPHA as i32, 256, gl::RGBA, gl::FLOAT, &[])
    });
    check("proxy 256 answer", gl::NO_ERROR, &|g| {
        assert_eq!(g.get_color_table_parameter_iv(gl::PROXY_COLOR_TABLE, gl::COLOR_TABLE_WIDTH), vec![256]);
        assert_eq!(
            g.get_color_table_parameter_iv(gl::PROXY_COLOR_TABLE, gl::COLOR_TABLE_FORMAT),
            vec![gl::LUMINANCE_ALPHA as i32]
        );
        assert_eq!(g.get_color_table_parameter_iv(gl::COLOR_TABLE, gl::COLOR_TABLE_WIDTH), vec![0]);
    });
    check("proxy scale", gl::INVALID_ENUM, &|g| {
        g.get_color_table_parameter_fv(gl::PROXY_COLOR_TABLE, gl::COLOR_TABLE_SCALE);
    });
    check("parameter on proxy", gl::INVALID_ENUM, &|g| {
        g.color_table_parameter_fv(gl::PROXY_COLOR_TABLE, gl::COLOR_TABLE_SCALE, &[1.0; 4])
    });
    check("bad parameter", gl::INVALID_ENUM, &|g| {
        g.color_table_parameter_fv(gl::COLOR_TABLE, gl::COLOR_TABLE_WIDTH, &[1.0; 4])
    });
    check("define", gl::NO_ERROR, &|g| g.color_table(gl::COLOR_TABLE, gl::RGBA as i32, 4, gl::RGBA, gl::FLOAT, &t4));
    check("sub past end", gl::INVALID_VALUE, &|g| g.color_sub_table(gl::COLOR_TABLE, 2, 3, gl::RGBA, gl::FLOAT, &t4));
    check("sub on proxy", gl::INVALID_ENUM, &|g| {
        g.color_sub_table(gl::PROXY_COLOR_TABLE, 0, 1, gl::RGBA, gl::FLOAT, &t4)
    });
    check("get on proxy", gl::INVALID_ENUM, &|g| {
        g.get_color_table(gl::PROXY_COLOR_TABLE, gl::RGBA, gl::FLOAT);
    });
    check("get stencil", gl::INVALID_ENUM, &|g| {
        g.get_color_table(gl::COLOR_TABLE, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE);
    });
    check("copy on proxy", gl::INVALID_ENUM, &|g| g.copy_color_table(gl::PROXY_COLOR_TABLE, gl::RGBA as i32, 0, 0, 4));
    // Histogram and minmax.
    check("histogram intensity", gl::INVALID_ENUM, &|g| g.histogram(gl::HISTOGRAM, 8, gl::INTENSITY as i32, false));
    check("histogram target", gl::INVALID_ENUM, &|g| g.histogram(gl::MINMAX, 8, gl::RGBA as i32, false));
    check("histogram width 3", gl::INVALID_VALUE, &|g| g.histogram(gl::HISTOGRAM, 3, gl::RGBA as i32, false));
    check("histogram width 512", gl::TABLE_TOO_LARGE, &|g| g.histogram(gl::HISTOGRAM, 512, gl::RGBA as i32, false));
    check("proxy histogram", gl::NO_ERROR, &|g| {
        g.histogram(gl::PROXY_HISTOGRAM, 64, gl::LUMINANCE as i32, true);
        assert_eq!(g.get_histogram_parameter_iv(gl::PROXY_HISTOGRAM, gl::HISTOGRAM_WIDTH), vec![64]);
        assert_eq!(g.get_histogram_parameter_iv(gl::PROXY_HISTOGRAM, gl::HISTOGRAM_LUMINANCE_SIZE), vec![32]);
        assert_eq!(g.get_histogram_parameter_iv(gl::HISTOGRAM, gl::HISTOGRAM_WIDTH), vec![0]);
    });
    check("get proxy histogram", gl::INVALID_ENUM, &|g| {
        g.get_histogram(gl::PROXY_HISTOGRAM, false, gl::RGBA, gl::FLOAT);
    });
    check("reset histogram target", gl::INVALID_ENUM, &|g| g.reset_histogram(gl::PROXY_HISTOGRAM));
    check("minmax target", gl::INVALID_ENUM, &|g| g.minmax(gl::HISTOGRAM, gl::RGBA as i32, false));
    check("minmax intensity", gl::INVALID_ENUM, &|g| g.minmax(gl::MINMAX, gl::INTENSITY8 as i32, false));
    check("minmax pname", gl::INVALID_ENUM, &|g| {
        g.get_minmax_parameter_fv(gl::MINMAX, gl::HISTOGRAM_WIDTH);
    });
    check("post matrix transfer", gl::NO_ERROR, &|g| g.pixel_transfer_f(gl::POST_COLOR_MATRIX_ALPHA_BIAS, 0.5));
    check("bad transfer", gl::INVALID_ENUM, &|g| g.pixel_transfer_f(gl::COLOR_TABLE, 0.5));
    // Between glBegin and glEnd every call is INVALID_OPERATION.
    check("in begin", gl::INVALID_OPERATION, &|g| {
        g.begin(gl::POINTS);
        g.histogram(gl::HISTOGRAM, 8, gl::RGBA as i32, false);
        g.end();
    });
    check("caps", gl::NO_ERROR, &|g| {
        for cap in [
            gl::COLOR_TABLE,
            gl::POST_CONVOLUTION_COLOR_TABLE,
            gl::POST_COLOR_MATRIX_COLOR_TABLE,
            gl::HISTOGRAM,
            gl::MINMAX,
        ] {
            assert!(!g.is_enabled(cap));
            g.enable(cap);
            assert!(g.is_enabled(cap));
            g.disable(cap);
        }
    });
    assert!(g.get_string(gl::EXTENSIONS).unwrap_or_default().contains("GL_ARB_imaging"));
}

/// Display lists compile every call but the queries and proxy requests (GL 2.1 §5.4);
/// glPushAttrib(PIXEL_MODE_BIT) saves the enables, scales and biases, not the tables.
#[test]
fn lists_and_push_attrib() {
    let mut g = ffvk_gl::GlContext::new(ffvk_gl::NullBackend);
    let t4 = floats(&TABLE);
    let l = g.gen_lists(1);
    g.new_list(l, gl::COMPILE);
    g.color_table_parameter_fv(gl::COLOR_TABLE, gl::COLOR_TABLE_BIAS, &[0.5; 4]);
    g.color_table(gl::COLOR_TABLE, gl::RGB as i32, 4, gl::RGBA, gl::FLOAT, &t4);
    g.histogram(gl::HISTOGRAM, 16, gl::RGB as i32, true);
    g.minmax(gl::MINMAX, gl::ALPHA as i32, true);
    g.enable(gl::HISTOGRAM);
    // Executed at once while compiling: the proxy request and the queries.
    g.color_table(gl::PROXY_COLOR_TABLE, gl::RGB as i32, 8, gl::RGBA, gl::FLOAT, &[]);
    assert_eq!(g.get_color_table_parameter_iv(gl::PROXY_COLOR_TABLE, gl::COLOR_TABLE_WIDTH), vec![8]);
    g.end_list();
    assert_eq!(g.get_error(), gl::NO_ERROR);
    assert_eq!(g.get_color_table_parameter_iv(gl::COLOR_TABLE, gl::COLOR_TABLE_WIDTH), vec![0]);
    assert_eq!(g.get_histogram_parameter_iv(gl::HISTOGRAM, gl::HISTOGRAM_WIDTH), vec![0]);
    assert!(!g.is_enabled(gl::HISTOGRAM));
    g.call_list(l);
    assert_eq!(g.get_color_table_parameter_iv(gl::COLOR_TABLE, gl::COLOR_TABLE_WIDTH), vec![4]);
    assert_eq!(g.get_color_table_parameter_fv(gl::COLOR_TABLE, gl::COLOR_TABLE_BIAS), vec![0.5; 4]);
    // The bias applied at specification: every entry ≥ 0.5.
    assert!(to_floats(&g.get_color_table(gl::COLOR_TABLE, gl::RGB, gl::FLOAT)).iter().all(|&v| v >= 0.5));
    assert_eq!(g.get_histogram_parameter_iv(gl::HISTOGRAM, gl::HISTOGRAM_SINK), vec![1]);
    assert_eq!(g.get_minmax_parameter_iv(gl::MINMAX, gl::MINMAX_FORMAT), vec![gl::ALPHA as i32]);
    assert!(g.is_enabled(gl::HISTOGRAM));
    // PushAttrib(PIXEL_MODE_BIT): enables, COLOR_TABLE_SCALE/BIAS and POST_COLOR_MATRIX
    // scale/bias come back; the table's contents do not.
    g.push_attrib(gl::PIXEL_MODE_BIT);
    g.disable(gl::HISTOGRAM);
    g.enable(gl::COLOR_TABLE);
    g.color_table_parameter_fv(gl::COLOR_TABLE, gl::COLOR_TABLE_BIAS, &[0.0; 4]);
    g.pixel_transfer_f(gl::POST_COLOR_MATRIX_BLUE_SCALE, 3.0);
    g.color_table(gl::COLOR_TABLE, gl::ALPHA as i32, 2, gl::RGBA, gl::FLOAT, &t4);
    g.pop_attrib();
    assert!(g.is_enabled(gl::HISTOGRAM) && !g.is_enabled(gl::COLOR_TABLE));
    assert_eq!(g.get_color_table_parameter_fv(gl::COLOR_TABLE, gl::COLOR_TABLE_BIAS), vec![0.5; 4]);
    assert_eq!(g.get_float_v(gl::POST_COLOR_MATRIX_BLUE_SCALE), vec![1.0]);
    assert_eq!(g.get_color_table_parameter_iv(gl::COLOR_TABLE, gl::COLOR_TABLE_WIDTH), vec![2]);
    // ENABLE_BIT alone restores the imaging enables too.
    g.push_attrib(gl::ENABLE_BIT);
    g.enable(gl::MINMAX);
    g.pop_attrib();
    assert!(!g.is_enabled(gl::MINMAX));
    assert_eq!(g.get_error(), gl::NO_ERROR);
}

/// With tables defined but no stage enabled (and an identity colour matrix), glDrawPixels
/// draws exactly what llvmpipe draws: the fast path is untouched.
#[test]
fn defined_but_disabled_stages_draw_as_llvmpipe() {
    let scene = |g: &mut dyn Gl| {
        g.clear_color(0.1, 0.2, 0.3, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        // On llvmpipe these are INVALID_OPERATION and change nothing; on ffvk they define
        // state that nothing enables.
        g.color_table(gl::COLOR_TABLE, gl::RGBA as i32, 4, gl::RGBA, gl::FLOAT, &floats(&TABLE));
        g.histogram(gl::HISTOGRAM, 8, gl::RGBA as i32, true);
        let _ = g.get_error();
        let img: Vec<[f32; 4]> =
            (0..W * 4).map(|i| [(i % W) as f32 / W as f32, (i / W) as f32 / 4.0, 0.5, 1.0]).collect();
        g.window_pos2i(0, 2);
        g.draw_pixels(W as i32, 4, gl::RGBA, gl::FLOAT, &floats(&img));
    };
    let theirs = render_ref(W, H, &scene);
    let ours = render_ffvk(W, H, &scene);
    let tol = Tolerance::DEFAULT;
    let (c, _) = compare(&ours, &theirs, &tol);
    assert!(within(&c, &tol), "differs from llvmpipe: {c:?}");
}
