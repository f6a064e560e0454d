//! The small state calls against real GL (llvmpipe): colour index in an RGBA context
//! (glIndex*, glClearIndex, glIndexMask, glIndexPointer and GL_INDEX_ARRAY), glRasterPos4 and
//! glWindowPos3, glPrioritizeTextures/glAreTexturesResident, glDrawBuffers,
//! glSampleCoverage, glPushClientAttrib/glPopClientAttrib and the imaging subset. Each
//! step's error and every value it touches (float and integer forms) are compared after
//! each step, with PushAttrib groups, display lists and glBegin/glEnd errors among the
//! steps; images where a call could change pixels (it must not, or it draws as GL does).

use ffvk::{gl, ArrayData, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

type Step<'a> = &'a dyn Fn(&mut dyn Gl);

const W: u32 = 32;
const H: u32 = 32;

/// The values of `pnames` as floats (4 decimals: both compute positions in f32) and as
/// integers, and the error the queries left (none expected).
fn values(g: &mut dyn Gl, pnames: &[GLenum]) -> String {
    let mut s = String::new();
    for &p in pnames {
        let f: Vec<String> = g.get_float_v(p).iter().map(|v| format!("{v:.4}")).collect();
        s.push_str(&format!("{}={:?}/{:?} ", ffvk_gl::enum_name(p).unwrap_or("?"), f, g.get_integer_v(p)));
    }
    s.push_str(&format!("query error {:#x}", g.get_error()));
    s
}

/// Runs `steps` on ffvk (under validation) and on llvmpipe; after each, its error and
/// `observe`'s text must be equal.
fn steps_equal(what: &str, steps: &[Step], observe: &dyn Fn(&mut dyn Gl) -> String) {
    let run = |g: &mut dyn Gl| -> Vec<String> {
        steps
            .iter()
            .enumerate()
            .map(|(i, step)| {
                step(g);
                let e = g.get_error();
                format!("step {i}: error {e:#x} | {}", observe(g))
            })
            .collect()
    };
    let (mut ctx, log) = validated_context(W, H);
    let ours = run(&mut ctx);
    teardown(ctx, &log);
    let theirs = run(&mut ref_gl(W, H));
    for (o, t) in ours.iter().zip(&theirs) {
        assert_eq!(o, t, "{what}: ffvk (left) and llvmpipe (right) differ");
    }
    assert_eq!(ours.len(), theirs.len());
}

/// `scene` through ffvk and llvmpipe within the project tolerance (a scene that must look
/// like its feature-free twin, so no negative control applies; it must draw something).
fn same_as_llvmpipe(name: &str, scene: &dyn Fn(&mut dyn Gl)) -> image::RgbaImage {
    let theirs = render_ref(W, H, scene);
    let ours = render_ffvk(W, H, scene);
    let dir = out_dir(name);
    let _ = (theirs.save(dir.join("llvmpipe.png")), ours.save(dir.join("ffvk.png")));
    let tol = Tolerance::DEFAULT;
    assert!(!within(&compare(&theirs, &clear_only_frame(&theirs), &tol).0, &tol), "{name}: draws nothing");
    let (c, _) = compare(&ours, &theirs, &tol);
    println!("{name}: max {}, {:.4}% pixels off, mean {:.4}", c.max_diff, c.bad_fraction * 100.0, c.mean);
    assert!(within(&c, &tol), "{name}: differs from llvmpipe: {c:?}");
    ours
}

fn compile(g: &mut dyn Gl, body: &dyn Fn(&mut dyn Gl)) -> u32 {
    let l = g.gen_lists(1);
    g.new_list(l, gl::COMPILE);
    body(g);
    g.end_list();
    l
}

const INDEX_PNAMES: &[GLenum] = &[
    gl::CURRENT_INDEX,
    gl::INDEX_CLEAR_VALUE,
    gl::INDEX_WRITEMASK,
    gl::CURRENT_RASTER_INDEX,
    gl::INDEX_ARRAY_TYPE,
    gl::INDEX_ARRAY_STRIDE,
    gl::INDEX_ARRAY_BUFFER_BINDING,
    gl::INDEX_ARRAY,
    gl::INDEX_BITS,
    gl::RGBA_MODE,
    gl::INDEX_MODE,
];

#[test]
fn colour_index_state_equals_llvmpipe() {
    let steps: &[Step] = &[
        &|_| {},
        &|g| g.index_f(2.7),
        &|g| g.index_f(2.5),
        &|g| g.index_f(-2.5),
        &|g| g.index_f(200.0),
        &|g| g.clear_index(7.5),
        &|g| g.clear_index(2.9),
        &|g| g.index_mask(0x1234_5678),
        &|g| g.index_mask(0xFF),
        &|g| g.index_mask(u32::MAX),
        // glIndex is a vertex attribute: allowed between glBegin and glEnd.
        &|g| {
            g.begin(gl::POINTS);
            g.index_f(9.0);
            g.end();
        },
        &|g| {
            g.begin(gl::POINTS);
            g.clear_index(4.0);
            g.end();
        },
        &|g| {
            g.begin(gl::POINTS);
            g.index_mask(4);
            g.end();
        },
        &|g| g.index_pointer(gl::SHORT, 6, ArrayData::Client(&[0; 12])),
        &|g| g.index_pointer(gl::BYTE, 0, ArrayData::Client(&[0; 12])),
        &|g| g.index_pointer(gl::UNSIGNED_SHORT, 0, ArrayData::Client(&[0; 12])),
        &|g| g.index_pointer(gl::UNSIGNED_INT, 0, ArrayData::Client(&[0; 12])),
        &|g| g.index_pointer(gl::UNSIGNED_BYTE, 1, ArrayData::Client(&[0; 12])),
        &|g| g.index_pointer(gl::INT, 0, ArrayData::Client(&[0; 12])),
        &|g| g.index_pointer(gl::DOUBLE, 16, ArrayData::Client(&[0; 32])),
        &|g| {
            g.begin(gl::POINTS);
            g.index_pointer(gl::FLOAT, 0, ArrayData::Client(&[0; 12]));
            g.end();
        },
        &|g| {
            let b = g.gen_buffers(1);
            g.bind_buffer(gl::ARRAY_BUFFER, b[0]);
            g.buffer_data(gl::ARRAY_BUFFER, 64, None, gl::STATIC_DRAW);
            g.index_pointer(gl::FLOAT, 4, ArrayData::Offset(8));
            g.bind_buffer(gl::ARRAY_BUFFER, 0);
        },
        &|g| g.enable_client_state(gl::INDEX_ARRAY),
        // Deleting the buffer resets the array's binding.
        &|g| g.delete_buffers(&[1]),
        // Pointer calls are client state: executed at once while a list is compiled.
        &|g| {
            compile(g, &|g| g.index_pointer(gl::INT, 0, ArrayData::Client(&[0; 8])));
        },
        &|g| g.disable_client_state(gl::INDEX_ARRAY),
        // CURRENT_BIT holds the current index, COLOR_BUFFER_BIT the clear index and mask.
        &|g| {
            g.index_f(3.25);
            g.clear_index(5.0);
            g.index_mask(0x0F0F);
            g.push_attrib(gl::CURRENT_BIT | gl::COLOR_BUFFER_BIT);
            g.index_f(9.0);
            g.clear_index(1.0);
            g.index_mask(3);
            g.raster_pos3f(0.0, 0.0, 0.0);
            g.pop_attrib();
        },
        &|g| {
            g.push_attrib(gl::CURRENT_BIT);
            g.index_f(11.0);
            g.index_mask(0x77);
            g.pop_attrib();
        },
        &|g| {
            g.push_attrib(gl::COLOR_BUFFER_BIT);
            g.index_f(12.0);
            g.clear_index(6.0);
            g.pop_attrib();
        },
        // Compiled: nothing until glCallList.
        &|g| {
            let l = compile(g, &|g| {
                g.index_f(13.0);
                g.index_mask(0x3C);
            });
            g.index_f(1.5);
            g.call_list(l);
        },
    ];
    steps_equal("colour index", steps, &|g| {
        let mut s = values(g, INDEX_PNAMES);
        s.push_str(&format!(
            " enabled {} bool {:?}",
            g.is_enabled(gl::INDEX_ARRAY),
            g.get_boolean_v(gl::INDEX_WRITEMASK)
        ));
        s
    });
}

/// A negative stride is INVALID_VALUE and, as for every failing call, changes nothing.
/// llvmpipe records the error but stores the type and stride anyway (measured: FLOAT, -1
/// read back), so ffvk is held to GL here.
#[test]
fn index_pointer_with_a_negative_stride_changes_nothing() {
    let (mut g, log) = validated_context(W, H);
    g.index_pointer(gl::SHORT, 6, ArrayData::Client(&[0; 12]));
    g.index_pointer(gl::FLOAT, -1, ArrayData::Client(&[0; 12]));
    assert_eq!(g.get_error(), gl::INVALID_VALUE);
    assert_eq!(g.get_integer_v(gl::INDEX_ARRAY_TYPE), [gl::SHORT as i32]);
    assert_eq!(g.get_integer_v(gl::INDEX_ARRAY_STRIDE), [6]);
    teardown(g, &log);
}

/// glClearIndex compiled into a list: GL 2.1 replays the value. llvmpipe's list replay
/// reads the stored float's bits as an integer (12.0 comes back as 1094713344), so ffvk is
/// held to GL here, not to llvmpipe.
#[test]
fn clear_index_in_a_list_replays_the_value() {
    let (mut g, log) = validated_context(W, H);
    let l = compile(&mut g, &|g| g.clear_index(12.0));
    assert_eq!(g.get_float_v(gl::INDEX_CLEAR_VALUE), [0.0], "compiled, not executed");
    g.call_list(l);
    assert_eq!(g.get_float_v(gl::INDEX_CLEAR_VALUE), [12.0]);
    assert_eq!(g.get_error(), gl::NO_ERROR);
    teardown(g, &log);
    let mut r = ref_gl(W, H);
    let l = compile(&mut r, &|g| g.clear_index(12.0));
    r.call_list(l);
    assert_eq!(r.get_float_v(gl::INDEX_CLEAR_VALUE), [12.0f32.to_bits() as f32], "llvmpipe's replay (measured)");
}

/// Colour-index state changes no pixel of an RGBA framebuffer: the clear index, a zero
/// index mask, index values and an enabled index array around clears and draws.
#[test]
fn colour_index_calls_leave_rgba_pixels_alone() {
    let scene = |index: bool| {
        move |g: &mut dyn Gl| {
            ortho_window(g, W, H);
            if index {
                g.clear_index(3.0);
                g.index_mask(0);
                g.index_f(7.0);
                g.index_pointer(gl::FLOAT, 0, ArrayData::Client(&[0; 64]));
                g.enable_client_state(gl::INDEX_ARRAY);
            }
            g.clear_color(0.2, 0.3, 0.4, 1.0);
            g.clear(gl::COLOR_BUFFER_BIT);
            g.vertex_pointer(2, 0, &[4.0, 4.0, 28.0, 4.0, 16.0, 28.0]);
            g.enable_client_state(gl::VERTEX_ARRAY);
            g.color3f(0.9, 0.5, 0.1);
            g.draw_arrays(gl::TRIANGLES, 0, 3);
            g.disable_client_state(gl::VERTEX_ARRAY);
            g.begin(gl::QUADS);
            g.index_f(2.0);
            g.color3f(0.1, 0.8, 0.3);
            window_quad_vertices(g, 2.0, 20.0, 10.0, 30.0);
            g.end();
        }
    };
    let ours = same_as_llvmpipe("state_more_index", &scene(true));
    assert_eq!(ours.as_raw(), render_ffvk(W, H, &scene(false)).as_raw(), "colour-index state changed ffvk's pixels");
}

fn window_quad_vertices(g: &mut dyn Gl, x0: f32, y0: f32, x1: f32, y1: f32) {
    g.vertex2f(x0, y0);
    g.vertex2f(x1, y0);
    g.vertex2f(x1, y1);
    g.vertex2f(x0, y1);
}

const RASTER_PNAMES: &[GLenum] =
    &[gl::CURRENT_RASTER_POSITION, gl::CURRENT_RASTER_POSITION_VALID, gl::CURRENT_RASTER_DISTANCE];

#[test]
fn raster_pos4_and_window_pos3_equal_llvmpipe() {
    let steps: &[Step] = &[
        &|_| {},
        &|g| g.raster_pos4f(0.5, 0.5, 0.5, 2.0),
        &|g| g.raster_pos4f(0.5, -0.25, 0.5, 1.0),
        &|g| g.raster_pos4f(0.5, 0.5, 0.5, -2.0),
        &|g| g.raster_pos4f(3.0, 0.5, 0.0, 2.0),
        &|g| {
            g.matrix_mode(gl::PROJECTION);
            g.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
            g.matrix_mode(gl::MODELVIEW);
            g.translate_f(0.25, -0.5, -3.0);
            g.raster_pos4f(0.5, 0.25, -1.0, 1.5);
        },
        &|g| g.window_pos3f(3.5, 4.25, 0.75),
        &|g| {
            g.depth_range(0.2, 0.6);
            g.window_pos3f(1.0, 2.0, 0.5);
        },
        &|g| g.window_pos3f(1.0, 2.0, 2.0),
        &|g| g.window_pos3f(-7.0, 40.0, -1.0),
        &|g| g.window_pos2i(5, 6),
        &|g| {
            g.begin(gl::POINTS);
            g.raster_pos4f(0.0, 0.0, 0.0, 1.0);
            g.end();
        },
        &|g| {
            g.begin(gl::POINTS);
            g.window_pos3f(1.0, 1.0, 0.0);
            g.end();
        },
        // CURRENT_BIT holds the raster position.
        &|g| {
            g.window_pos3f(9.0, 10.0, 0.25);
            g.push_attrib(gl::CURRENT_BIT);
            g.raster_pos4f(0.1, 0.1, 0.1, 1.0);
            g.pop_attrib();
        },
        &|g| {
            g.push_attrib(gl::ENABLE_BIT);
            g.window_pos3f(11.0, 12.0, 0.5);
            g.pop_attrib();
        },
        &|g| {
            let l = compile(g, &|g| {
                g.raster_pos4f(0.2, 0.3, 0.4, 2.0);
                g.window_pos3f(13.0, 14.0, 0.125);
            });
            g.window_pos2i(1, 1);
            g.call_list(l);
        },
        &|g| {
            let l = compile(g, &|g| g.raster_pos4f(0.2, 0.3, 0.4, 4.0));
            g.call_list(l);
        },
    ];
    steps_equal("raster positions", steps, &|g| values(g, RASTER_PNAMES));
}

/// glDrawPixels at positions set by glRasterPos4 (w ≠ 1) and glWindowPos3.
#[test]
fn pixels_at_raster_pos4_and_window_pos3_match_llvmpipe() {
    let px: Vec<u8> = (0..4 * 4 * 4).map(|i| (i * 13 % 256) as u8).collect();
    let scene = |four: bool| {
        let px = px.clone();
        move |g: &mut dyn Gl| {
            g.clear_color(0.1, 0.1, 0.1, 1.0);
            g.clear(gl::COLOR_BUFFER_BIT);
            if four {
                g.raster_pos4f(-0.5, -0.25, 0.0, 2.0);
            } else {
                // Control: the same coordinates without the division by w.
                g.raster_pos3f(-0.5, -0.25, 0.0);
            }
            g.draw_pixels(4, 4, gl::RGBA, gl::UNSIGNED_BYTE, &px);
            g.window_pos3f(20.0, 22.0, 0.3);
            g.draw_pixels(4, 4, gl::RGBA, gl::UNSIGNED_BYTE, &px);
            // Invalid (negative w): nothing drawn.
            g.raster_pos4f(0.0, 0.0, 0.0, -1.0);
            g.draw_pixels(4, 4, gl::RGBA, gl::UNSIGNED_BYTE, &px);
        }
    };
    judge("state_more_raster_pos", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

#[test]
fn texture_priorities_and_residency_equal_llvmpipe() {
    // Each step binds the textures in turn for the queries, and reports the residency
    // answers of the step's calls.
    fn prio(g: &mut dyn Gl) -> String {
        let mut s = String::new();
        for t in 1..=3 {
            g.bind_texture(gl::TEXTURE_2D, t);
            let f = g.get_tex_parameter_fv(gl::TEXTURE_2D, gl::TEXTURE_PRIORITY);
            let i = g.get_tex_parameter_iv(gl::TEXTURE_2D, gl::TEXTURE_PRIORITY);
            let r = g.get_tex_parameter_iv(gl::TEXTURE_2D, gl::TEXTURE_RESIDENT);
            s.push_str(&format!("{t}: {f:?} {i:?} {r:?}; "));
        }
        g.bind_texture(gl::TEXTURE_2D, 0);
        s.push_str(&format!("query error {:#x}", g.get_error()));
        s
    }
    let steps: &[Step] = &[
        &|g| {
            g.gen_textures(4);
        },
        &|g| g.prioritize_textures(3, &[1, 2, 3], &[0.5, 2.0, -1.0]),
        &|g| {
            g.bind_texture(gl::TEXTURE_2D, 2);
            g.tex_parameter_f(gl::TEXTURE_2D, gl::TEXTURE_PRIORITY, 0.25);
            g.bind_texture(gl::TEXTURE_2D, 0);
        },
        &|g| {
            g.bind_texture(gl::TEXTURE_2D, 3);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_PRIORITY, 0x4000_0000);
            g.bind_texture(gl::TEXTURE_2D, 0);
        },
        &|g| {
            g.bind_texture(gl::TEXTURE_2D, 1);
            g.tex_parameter_f(gl::TEXTURE_2D, gl::TEXTURE_RESIDENT, 0.0);
            g.bind_texture(gl::TEXTURE_2D, 0);
        },
        &|g| g.prioritize_textures(-1, &[1], &[0.5]),
        // Names without an object (and 0) are skipped without an error.
        &|g| g.prioritize_textures(3, &[999, 0, 3], &[0.1, 0.2, 0.3]),
        // Only the first n.
        &|g| g.prioritize_textures(1, &[1, 2], &[0.75, 0.0]),
        &|g| {
            g.begin(gl::POINTS);
            g.prioritize_textures(1, &[1], &[0.0]);
            g.end();
        },
        &|g| {
            let l = compile(g, &|g| g.prioritize_textures(1, &[2], &[0.625]));
            g.prioritize_textures(1, &[2], &[0.0625]);
            g.call_list(l);
        },
        &|g| {
            g.bind_texture(gl::TEXTURE_2D, 2);
            g.push_attrib(gl::TEXTURE_BIT);
            g.pop_attrib();
            g.bind_texture(gl::TEXTURE_2D, 0);
        },
    ];
    steps_equal("priorities", steps, &prio);
    let resident: &[Step] = &[&|g| {
        g.gen_textures(3);
        g.bind_texture(gl::TEXTURE_2D, 1);
        g.bind_texture(gl::TEXTURE_2D, 0);
    }];
    let answers = |g: &mut dyn Gl| {
        let mut s = String::new();
        // Bound, generated-but-unbound, n = 0, unknown, 0, negative n, deleted, in glBegin.
        for (n, names) in
            [(2, &[1u32, 2][..]), (1, &[3][..]), (0, &[][..]), (1, &[999][..]), (1, &[0][..]), (-1, &[1][..])]
        {
            let r = g.are_textures_resident(n, names);
            s.push_str(&format!("{n} {names:?}: {r} {:#x}; ", g.get_error()));
        }
        g.delete_textures(&[2]);
        let r = g.are_textures_resident(1, &[2]);
        s.push_str(&format!("deleted: {r} {:#x}; ", g.get_error()));
        g.begin(gl::POINTS);
        let r = g.are_textures_resident(1, &[1]);
        g.end();
        s.push_str(&format!("in begin: {r} {:#x}; ", g.get_error()));
        let l = compile(g, &|g| {
            g.are_textures_resident(1, &[999]);
        });
        s.push_str(&format!("compiling: {:#x} ", g.get_error()));
        g.call_list(l);
        s.push_str(&format!("called: {:#x}", g.get_error()));
        s
    };
    steps_equal("residency", resident, &answers);
}

const COVERAGE_PNAMES: &[GLenum] =
    &[gl::SAMPLE_COVERAGE_VALUE, gl::SAMPLE_COVERAGE_INVERT, gl::SAMPLE_BUFFERS, gl::SAMPLES, gl::SAMPLE_COVERAGE];

#[test]
fn sample_coverage_equals_llvmpipe() {
    let steps: &[Step] = &[
        &|_| {},
        &|g| g.sample_coverage(1.5, true),
        &|g| g.sample_coverage(-0.5, false),
        &|g| g.sample_coverage(0.375, true),
        &|g| {
            g.push_attrib(gl::MULTISAMPLE_BIT);
            g.sample_coverage(0.9, false);
            g.enable(gl::SAMPLE_COVERAGE);
            g.pop_attrib();
        },
        &|g| {
            g.push_attrib(gl::COLOR_BUFFER_BIT);
            g.sample_coverage(0.125, false);
            g.pop_attrib();
        },
        &|g| {
            let l = compile(g, &|g| g.sample_coverage(0.25, true));
            g.sample_coverage(0.75, false);
            g.call_list(l);
        },
        &|g| {
            g.begin(gl::POINTS);
            g.sample_coverage(0.5, false);
            g.end();
        },
    ];
    steps_equal("sample coverage", steps, &|g| values(g, COVERAGE_PNAMES));
}

/// Without multisample buffers GL applies no coverage (GL 2.1 §3.2.1, §4.1.3).
#[test]
fn sample_coverage_changes_no_pixel_without_multisample_buffers() {
    let scene = |on: bool| {
        move |g: &mut dyn Gl| {
            ortho_window(g, W, H);
            g.clear_color(0.0, 0.0, 0.3, 1.0);
            g.clear(gl::COLOR_BUFFER_BIT);
            if on {
                g.enable(gl::SAMPLE_COVERAGE);
                g.enable(gl::SAMPLE_ALPHA_TO_COVERAGE);
                g.sample_coverage(0.0, false);
            }
            g.color4f(0.8, 0.6, 0.2, 0.1);
            window_quad(g, 4.0, 4.0, 28.0, 24.0);
        }
    };
    let ours = same_as_llvmpipe("state_more_coverage", &scene(true));
    assert_eq!(ours.as_raw(), render_ffvk(W, H, &scene(false)).as_raw(), "coverage changed ffvk's pixels");
}

/// A framebuffer object with a colour texture, bound (the same on both: real GL's default
/// framebuffer is ffvk-ref's own stand-in object).
fn with_fbo(g: &mut dyn Gl) {
    let tex = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, tex);
    g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 8, 8, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
    let fb = g.gen_framebuffers(1)[0];
    g.bind_framebuffer(gl::FRAMEBUFFER, fb);
    g.framebuffer_texture_2d(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, tex, 0);
}

const DRAW_BUFFER0: GLenum = 0x8825;

#[test]
fn draw_buffers_on_a_framebuffer_object_equal_llvmpipe() {
    let one = |b: GLenum| move |g: &mut dyn Gl| g.draw_buffers(1, &[b]);
    let steps: &[Step] = &[
        &with_fbo,
        &one(gl::NONE),
        &one(gl::COLOR_ATTACHMENT0),
        &one(gl::COLOR_ATTACHMENT0 + 3),
        &one(gl::COLOR_ATTACHMENT0 + 8),
        &one(gl::BACK),
        &one(gl::FRONT),
        &one(gl::LEFT),
        &one(gl::FRONT_AND_BACK),
        &one(gl::BACK_LEFT),
        &one(gl::FRONT_LEFT),
        &one(gl::AUX0),
        &one(0x1234),
        &|g| g.draw_buffers(0, &[]),
        &one(gl::COLOR_ATTACHMENT0),
        &|g| g.draw_buffers(-1, &[gl::NONE]),
        &|g| g.draw_buffers(9, &[gl::NONE; 9]),
        &|g| {
            g.begin(gl::POINTS);
            g.draw_buffers(1, &[gl::NONE]);
            g.end();
        },
        &|g| {
            let l = compile(g, &|g| g.draw_buffers(1, &[gl::NONE]));
            g.draw_buffers(1, &[gl::COLOR_ATTACHMENT0]);
            g.call_list(l);
        },
        &|g| {
            g.push_attrib(gl::COLOR_BUFFER_BIT);
            g.draw_buffers(1, &[gl::COLOR_ATTACHMENT0]);
            g.pop_attrib();
        },
        &|g| g.draw_buffer(gl::COLOR_ATTACHMENT0),
    ];
    steps_equal("glDrawBuffers", steps, &|g| values(g, &[gl::DRAW_BUFFER, DRAW_BUFFER0]));
}

/// What ffvk can draw: MAX_DRAW_BUFFERS is 1 (llvmpipe: 8), so two buffers are
/// INVALID_VALUE; on the default framebuffer BACK, BACK_LEFT and FRONT_LEFT are taken as
/// Mesa takes them on its window-system buffers (measured on an llvmpipe pbuffer).
#[test]
fn draw_buffers_limits_and_default_framebuffer() {
    let (mut g, log) = validated_context(W, H);
    assert_eq!(g.get_integer_v(0x8824), [1], "MAX_DRAW_BUFFERS");
    for (bufs, err, now) in [
        (&[gl::BACK_LEFT][..], gl::NO_ERROR, gl::BACK_LEFT),
        (&[gl::BACK][..], gl::NO_ERROR, gl::BACK),
        (&[gl::FRONT_LEFT][..], gl::NO_ERROR, gl::FRONT_LEFT),
        (&[gl::FRONT][..], gl::INVALID_ENUM, gl::FRONT_LEFT),
        (&[gl::FRONT_AND_BACK][..], gl::INVALID_ENUM, gl::FRONT_LEFT),
        (&[gl::AUX0][..], gl::INVALID_OPERATION, gl::FRONT_LEFT),
        (&[gl::COLOR_ATTACHMENT0][..], gl::INVALID_OPERATION, gl::FRONT_LEFT),
        (&[gl::NONE][..], gl::NO_ERROR, gl::NONE),
        (&[gl::BACK_LEFT, gl::NONE][..], gl::INVALID_VALUE, gl::NONE),
        (&[][..], gl::NO_ERROR, gl::NONE),
        (&[gl::BACK][..], gl::NO_ERROR, gl::BACK),
    ] {
        g.draw_buffers(bufs.len() as i32, bufs);
        assert_eq!(g.get_error(), err, "{bufs:x?}");
        assert_eq!(g.get_integer_v(gl::DRAW_BUFFER), [now as i32], "{bufs:x?}");
        assert_eq!(g.get_integer_v(DRAW_BUFFER0), [now as i32], "{bufs:x?}");
    }
    // DRAW_BUFFER1 is past MAX_DRAW_BUFFERS.
    assert!(g.get_integer_v(DRAW_BUFFER0 + 1).is_empty());
    assert_eq!(g.get_error(), gl::INVALID_ENUM);
    teardown(g, &log);
}

/// glDrawBuffers(NONE) draws no colour, glDrawBuffers(CA0) draws again.
#[test]
fn draw_buffers_none_draws_nothing_as_llvmpipe() {
    let scene = |none: bool| {
        move |g: &mut dyn Gl| {
            ortho_window(g, W, H);
            g.clear_color(0.5, 0.1, 0.1, 1.0);
            g.clear(gl::COLOR_BUFFER_BIT);
            g.color3f(0.9, 0.9, 0.1);
            window_quad(g, 0.0, 0.0, 12.0, 12.0);
            if none {
                g.draw_buffers(1, &[gl::NONE]);
            }
            g.color3f(0.1, 0.9, 0.1);
            window_quad(g, 8.0, 8.0, 32.0, 32.0);
        }
    };
    judge("state_more_draw_buffers", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

const CLIENT_PNAMES: &[GLenum] = &[
    gl::CLIENT_ATTRIB_STACK_DEPTH,
    gl::MAX_CLIENT_ATTRIB_STACK_DEPTH,
    gl::UNPACK_ALIGNMENT,
    gl::UNPACK_ROW_LENGTH,
    gl::PACK_ROW_LENGTH,
    gl::PACK_SKIP_ROWS,
    gl::PIXEL_UNPACK_BUFFER_BINDING,
    gl::PIXEL_PACK_BUFFER_BINDING,
    gl::ARRAY_BUFFER_BINDING,
    gl::ELEMENT_ARRAY_BUFFER_BINDING,
    gl::VERTEX_ARRAY,
    gl::VERTEX_ARRAY_SIZE,
    gl::VERTEX_ARRAY_TYPE,
    gl::VERTEX_ARRAY_STRIDE,
    gl::VERTEX_ARRAY_BUFFER_BINDING,
    gl::COLOR_ARRAY,
    gl::INDEX_ARRAY,
    gl::CLIENT_ACTIVE_TEXTURE,
    gl::TEXTURE_COORD_ARRAY_SIZE,
];

#[test]
fn client_attrib_stack_equals_llvmpipe() {
    let steps: &[Step] = &[
        &|_| {},
        &|g| {
            g.pixel_store_i(gl::UNPACK_ALIGNMENT, 2);
            g.pixel_store_i(gl::PACK_ROW_LENGTH, 5);
            g.push_client_attrib(gl::CLIENT_PIXEL_STORE_BIT);
            g.pixel_store_i(gl::UNPACK_ALIGNMENT, 8);
            g.pixel_store_i(gl::PACK_ROW_LENGTH, 0);
            g.pixel_store_i(gl::UNPACK_ROW_LENGTH, 7);
        },
        &|g| g.pop_client_attrib(),
        &|g| g.pop_client_attrib(),
        &|g| {
            for _ in 0..17 {
                g.push_client_attrib(gl::ALL_CLIENT_ATTRIB_BITS);
            }
        },
        &|g| {
            for _ in 0..16 {
                g.pop_client_attrib();
            }
        },
        // Vertex arrays with buffer bindings, the element buffer, the client-active unit.
        &|g| {
            let b = g.gen_buffers(3);
            g.bind_buffer(gl::ARRAY_BUFFER, b[0]);
            g.buffer_data(gl::ARRAY_BUFFER, 64, None, gl::STATIC_DRAW);
            g.vertex_pointer_data(3, gl::FLOAT, 12, ArrayData::Offset(4));
            g.enable_client_state(gl::VERTEX_ARRAY);
            g.enable_client_state(gl::INDEX_ARRAY);
            g.client_active_texture(gl::TEXTURE1);
            g.tex_coord_pointer_data(3, gl::FLOAT, 0, ArrayData::Offset(0));
            g.bind_buffer(gl::ELEMENT_ARRAY_BUFFER, b[1]);
            g.push_client_attrib(gl::CLIENT_VERTEX_ARRAY_BIT);
            g.bind_buffer(gl::ARRAY_BUFFER, 0);
            g.bind_buffer(gl::ELEMENT_ARRAY_BUFFER, 0);
            g.vertex_pointer_data(2, gl::SHORT, 0, ArrayData::Client(&[0; 16]));
            g.disable_client_state(gl::VERTEX_ARRAY);
            g.disable_client_state(gl::INDEX_ARRAY);
            g.enable_client_state(gl::COLOR_ARRAY);
            g.client_active_texture(gl::TEXTURE0);
        },
        &|g| g.pop_client_attrib(),
        &|g| g.client_active_texture(gl::TEXTURE0),
        // Groups restore only their own state.
        &|g| {
            g.push_client_attrib(gl::CLIENT_PIXEL_STORE_BIT);
            g.bind_buffer(gl::ARRAY_BUFFER, 0);
            g.bind_buffer(gl::PIXEL_UNPACK_BUFFER, 3);
            g.pixel_store_i(gl::PACK_SKIP_ROWS, 3);
            g.pop_client_attrib();
        },
        &|g| {
            g.push_client_attrib(gl::CLIENT_VERTEX_ARRAY_BIT);
            g.bind_buffer(gl::PIXEL_PACK_BUFFER, 3);
            g.bind_buffer(gl::ARRAY_BUFFER, 3);
            g.pop_client_attrib();
        },
        // A binding whose buffer was deleted since the push comes back as 0.
        &|g| {
            g.bind_buffer(gl::ARRAY_BUFFER, 1);
            g.push_client_attrib(gl::CLIENT_VERTEX_ARRAY_BIT);
            g.bind_buffer(gl::ARRAY_BUFFER, 2);
            g.delete_buffers(&[1]);
            g.pop_client_attrib();
        },
        &|g| {
            g.begin(gl::POINTS);
            g.push_client_attrib(gl::ALL_CLIENT_ATTRIB_BITS);
            g.end();
        },
        &|g| {
            g.begin(gl::POINTS);
            g.pop_client_attrib();
            g.end();
        },
        // Not compiled: executed while the list is compiled, and the list holds nothing.
        &|g| {
            let l = compile(g, &|g| {
                g.push_client_attrib(gl::CLIENT_PIXEL_STORE_BIT);
                g.pixel_store_i(gl::UNPACK_ALIGNMENT, 1);
            });
            g.call_list(l);
        },
        &|g| g.pop_client_attrib(),
        // Unknown bits are accepted.
        &|g| {
            g.push_client_attrib(0x1234_5678);
            g.pop_client_attrib();
        },
    ];
    steps_equal("client attribute stack", steps, &|g| values(g, CLIENT_PNAMES));
}

/// Client arrays restored by glPopClientAttrib are the ones drawn.
#[test]
fn popped_client_arrays_are_drawn_as_llvmpipe() {
    let scene = |stack: bool| {
        move |g: &mut dyn Gl| {
            ortho_window(g, W, H);
            g.clear_color(0.0, 0.0, 0.0, 1.0);
            g.clear(gl::COLOR_BUFFER_BIT);
            g.vertex_pointer(2, 0, &[2.0, 2.0, 30.0, 2.0, 16.0, 30.0]);
            g.color_pointer(3, 0, &[1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
            g.enable_client_state(gl::VERTEX_ARRAY);
            g.enable_client_state(gl::COLOR_ARRAY);
            if stack {
                g.push_client_attrib(gl::CLIENT_VERTEX_ARRAY_BIT);
            }
            g.vertex_pointer(2, 0, &[0.0, 0.0, 8.0, 0.0, 0.0, 8.0]);
            g.disable_client_state(gl::COLOR_ARRAY);
            g.color3f(1.0, 1.0, 1.0);
            g.draw_arrays(gl::TRIANGLES, 0, 3);
            if stack {
                g.pop_client_attrib();
            }
            // Control: without the stack, the small white triangle again.
            g.draw_arrays(gl::TRIANGLES, 0, 3);
        }
    };
    judge("state_more_client_arrays", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// GL_ARB_imaging: llvmpipe has none of it (its calls are INVALID_OPERATION there); ffvk
/// implements it and lists it. The imaging values are checked analytically in
/// tests/tests/imaging_tables.rs and imaging_convolution.rs.
#[test]
fn imaging_is_listed_by_ffvk_and_not_by_llvmpipe() {
    let mut ours = ffvk_gl::GlContext::new(ffvk_gl::NullBackend);
    assert!(!ref_gl(W, H).get_string(gl::EXTENSIONS).unwrap_or_default().contains("GL_ARB_imaging"));
    assert!(ours.get_string(gl::EXTENSIONS).unwrap_or_default().contains("GL_ARB_imaging"));
}
