//! Selection and feedback (GL 2.1 §5.2–5.3) against real GL (llvmpipe): hit records of
//! picking, overflow, feedback tokens of every primitive and buffer type (lit colours,
//! texture coordinates, clipping, culling, polygon mode, glPassThrough, pixel tokens),
//! the queries, the errors and display lists.

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const W: u32 = 64;
const H: u32 = 48;

/// Runs `scene` on ffvk (under validation) and on llvmpipe; both results and the error
/// each left.
fn on_both<T>(scene: &dyn Fn(&mut dyn Gl) -> T) -> ((T, GLenum), (T, GLenum)) {
    let (mut ctx, log) = validated_context(W, H);
    let a = scene(&mut ctx);
    let ea = ctx.get_error();
    teardown(ctx, &log);
    let mut r = ref_gl(W, H);
    let b = scene(&mut r);
    let eb = r.get_error();
    ((a, ea), (b, eb))
}

/// One parsed feedback token: its kind and values (vertex values, or the pass-through).
type Token = (u32, Vec<Vec<f32>>);

/// Splits a feedback buffer of `ty` into tokens.
fn parse(buf: &[f32], ty: GLenum) -> Vec<Token> {
    let k = match ty {
        gl::_2D => 2,
        gl::_3D => 3,
        gl::_3D_COLOR => 7,
        gl::_3D_COLOR_TEXTURE => 11,
        _ => 12,
    };
    let mut out = Vec::new();
    let mut i = 0;
    while i < buf.len() {
        let t = buf[i] as u32;
        i += 1;
        let n = match t {
            gl::POINT_TOKEN | gl::BITMAP_TOKEN | gl::DRAW_PIXEL_TOKEN | gl::COPY_PIXEL_TOKEN => 1,
            gl::LINE_TOKEN | gl::LINE_RESET_TOKEN => 2,
            gl::POLYGON_TOKEN => {
                i += 1;
                buf.get(i - 1).map_or(0, |&n| n as usize)
            }
            gl::PASS_THROUGH_TOKEN => {
                out.push((t, vec![vec![buf.get(i).copied().unwrap_or(f32::NAN)]]));
                i += 1;
                continue;
            }
            _ => {
                out.push((t, vec![buf[i..].to_vec()]));
                break;
            }
        };
        let mut vs = Vec::new();
        for _ in 0..n {
            vs.push(buf[i.min(buf.len())..(i + k).min(buf.len())].to_vec());
            i += k;
        }
        out.push((t, vs));
    }
    out
}

/// `scene` drawn in FEEDBACK mode with a buffer of `ty`: glRenderMode's count and the values.
fn feedback(g: &mut dyn Gl, ty: GLenum, size: i32, scene: &dyn Fn(&mut dyn Gl)) -> (i32, Vec<f32>) {
    g.feedback_buffer(size, ty);
    g.render_mode(gl::FEEDBACK);
    scene(g);
    let n = g.render_mode(gl::RENDER);
    (n, g.feedback_buffer_data())
}

fn fmt_tokens(t: &[Token]) -> String {
    t.iter().map(|(k, v)| format!("{k:#x} {v:?}\n")).collect()
}

/// Prints llvmpipe's feedback of each primitive mode (run with --ignored --nocapture).
#[test]
#[ignore]
fn probe_llvmpipe() {
    let mut r = ref_gl(W, H);
    let g: &mut dyn Gl = &mut r;
    ortho_window(g, W, H);
    for mode in [gl::TRIANGLE_STRIP, gl::LINES, gl::LINE_STRIP] {
        let (n, b) = feedback(g, gl::_2D, 400, &|g| {
            g.begin(mode);
            for (x, y) in [(1.0, 1.0), (2.0, 30.0), (3.0, 2.0), (4.0, 31.0), (5.0, 3.0), (6.0, 32.0), (7.0, 4.0), (8.0, 33.0)] {
                g.vertex2f(x, y);
            }
            g.end();
        });
        println!("mode {mode:#x} n {n}\n{}", fmt_tokens(&parse(&b, gl::_2D)));
    }
    let (n, b) = feedback(g, gl::_2D, 400, &|g| {
        g.vertex_pointer(2, 0, &[1.0, 1.0, 20.0, 1.0, 20.0, 20.0, 1.0, 20.0]);
        g.enable_client_state(gl::VERTEX_ARRAY);
        g.draw_arrays(gl::QUADS, 0, 4);
        g.draw_elements_u32(gl::QUADS, &[0, 1, 2, 3]);
        g.disable_client_state(gl::VERTEX_ARRAY);
    });
    println!("arrays n {n}\n{}", fmt_tokens(&parse(&b, gl::_2D)));
    for pm in [gl::LINE, gl::POINT] {
        let (n, b) = feedback(g, gl::_2D, 400, &|g| {
            g.polygon_mode(gl::FRONT_AND_BACK, pm);
            g.begin(gl::QUADS);
            for (x, y) in [(1.0, 1.0), (20.0, 1.0), (20.0, 20.0), (1.0, 20.0), (2.0, 2.0), (21.0, 2.0), (21.0, 21.0), (2.0, 21.0)] {
                g.vertex2f(x, y);
            }
            g.end();
            g.begin(gl::TRIANGLE_STRIP);
            for (x, y) in [(1.0, 1.0), (20.0, 1.0), (1.0, 20.0), (20.0, 20.0)] {
                g.vertex2f(x, y);
            }
            g.end();
            g.begin(gl::POLYGON);
            for (x, y) in [(1.0, 1.0), (20.0, 1.0), (25.0, 10.0), (20.0, 20.0), (1.0, 20.0)] {
                g.vertex2f(x, y);
            }
            g.end();
            g.begin(gl::TRIANGLES);
            for (x, y) in [(1.0, 1.0), (20.0, 1.0), (20.0, 20.0)] {
                g.vertex2f(x, y);
            }
            g.end();
            g.polygon_mode(gl::FRONT_AND_BACK, gl::FILL);
        });
        println!("polygon mode {pm:#x} n {n}\n{}", fmt_tokens(&parse(&b, gl::_2D)));
    }
    let (n, b) = feedback(g, gl::_3D_COLOR, 400, &|g| {
        g.begin(gl::TRIANGLES);
        g.color3f(1.0, 0.0, 0.0);
        g.vertex2f(10.0, 10.0);
        g.color3f(0.0, 1.0, 0.0);
        g.vertex2f(100.0, 10.0);
        g.color3f(0.0, 0.0, 1.0);
        g.vertex2f(10.0, 40.0);
        g.end();
        g.shade_model(gl::FLAT);
        g.begin(gl::TRIANGLES);
        g.color3f(1.0, 0.0, 0.0);
        g.vertex2f(10.0, 10.0);
        g.color3f(0.0, 1.0, 0.0);
        g.vertex2f(20.0, 10.0);
        g.color3f(0.0, 0.0, 1.0);
        g.vertex2f(10.0, 20.0);
        g.end();
        g.shade_model(gl::SMOOTH);
    });
    println!("clipped n {n}\n{}", fmt_tokens(&parse(&b, gl::_3D_COLOR)));
    let (n, b) = feedback(g, gl::_4D_COLOR_TEXTURE, 400, &|g| {
        g.begin(gl::POINTS);
        g.tex_coord2f(0.5, 0.25);
        g.vertex2f(3.0, 3.0);
        g.tex_coord2f(0.75, 0.25);
        g.vertex2f(30.0, 3.0);
        g.vertex2f(300.0, 3.0);
        g.end();
        g.begin(gl::LINES);
        g.vertex2f(10.0, 10.0);
        g.vertex2f(100.0, 10.0);
        g.end();
        g.pass_through(17.5);
        g.color3f(0.5, 0.25, 1.0);
        g.raster_pos3f(5.0, 6.0, 0.0);
        g.draw_pixels(1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &[1, 2, 3, 4]);
        g.color3f(1.0, 1.0, 1.0);
        g.enable(gl::CULL_FACE);
        g.begin(gl::TRIANGLES);
        g.vertex2f(10.0, 10.0);
        g.vertex2f(10.0, 20.0);
        g.vertex2f(20.0, 10.0);
        g.end();
        g.disable(gl::CULL_FACE);
        g.enable(gl::LIGHTING);
        g.enable(gl::LIGHT0);
        g.light_model_i(gl::LIGHT_MODEL_TWO_SIDE, 1);
        g.material_fv(gl::BACK, gl::DIFFUSE, &[0.0, 0.0, 1.0, 1.0]);
        g.normal3f(0.0, 0.0, 1.0);
        g.begin(gl::TRIANGLES);
        g.vertex2f(10.0, 10.0);
        g.vertex2f(10.0, 20.0);
        g.vertex2f(20.0, 10.0);
        g.vertex2f(10.0, 10.0);
        g.vertex2f(20.0, 10.0);
        g.vertex2f(10.0, 20.0);
        g.end();
        g.disable(gl::LIGHTING);
    });
    println!("misc n {n}\n{}", fmt_tokens(&parse(&b, gl::_4D_COLOR_TEXTURE)));
    println!("max names {:?}", g.get_integer_v(gl::MAX_NAME_STACK_DEPTH));
    g.render_mode(gl::SELECT);
    println!("select without buffer: {:#x} mode {:?}", g.get_error(), g.get_integer_v(gl::RENDER_MODE));
    g.render_mode(gl::RENDER);
    g.get_error();
    g.select_buffer(64);
    g.render_mode(gl::SELECT);
    g.init_names();
    g.push_name(7);
    g.begin(gl::TRIANGLES);
    g.vertex3f(1.0, 1.0, 0.5);
    g.vertex3f(20.0, 1.0, -0.25);
    g.vertex3f(20.0, 20.0, 0.0);
    g.end();
    g.load_name(8);
    g.begin(gl::POINTS);
    g.vertex3f(5.0, 5.0, -1.0);
    g.vertex3f(5.0, 5.0, 1.0);
    g.end();
    let n = g.render_mode(gl::RENDER);
    println!("select n {n} {:?}", g.selection_buffer_data());
}
