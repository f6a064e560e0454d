//! glPolygonMode LINE/POINT and per-face modes inside ffvk's layered cube capture, against
//! real GL (llvmpipe) rendering each face on its own (the slides' copy path): quads, quad
//! strips and polygons are outlined without their triangulation's diagonals, and each
//! polygon takes the mode of the side it shows in that face. The six faces are read back
//! with glGetTexImage and compared side by side.

use ffvk::{gl, Gl};
use ffvk_tests::*;
use image::RgbaImage;

/// Face size.
const CM: i32 = 96;

/// Six panels around the origin, one in each face's view, as 3×3 quads (GL_QUADS; half
/// seen from the front, half from the back; inside their face's frustum, so that no
/// outline or point lies on a face's border, where clipping may differ by a pixel column
/// whatever the polygon mode), a quad strip and a polygon in front of +X and −Z (front faces), a back-facing
/// quad before +Z. `modes`: the front and back polygon modes; `diagonals`: the panels as triangle pairs (the
/// negative control: what drawing the triangulation outlines).
fn room(g: &mut dyn Gl, modes: [u32; 2], diagonals: bool) {
    g.polygon_mode(gl::FRONT, modes[0]);
    g.polygon_mode(gl::BACK, modes[1]);
    g.point_size(3.0);
    let colours =
        [[1.0, 0.3, 0.3], [0.3, 1.0, 0.3], [0.3, 0.5, 1.0], [1.0, 1.0, 0.3], [1.0, 0.4, 1.0], [0.3, 1.0, 1.0]];
    // Panel k: axis, sign; corners spanned by the two other axes.
    for (k, c) in colours.iter().enumerate() {
        let (axis, s) = (k / 2, if k % 2 == 0 { 3.0f32 } else { -3.0 });
        let (a, b) = ((axis + 1) % 3, (axis + 2) % 3);
        g.color3f(c[0], c[1], c[2]);
        let at = |u: f32, v: f32| {
            let mut p = [0.0f32; 3];
            p[axis] = s;
            p[a] = u;
            p[b] = v;
            p
        };
        g.begin(if diagonals { gl::TRIANGLES } else { gl::QUADS });
        for i in 0..3 {
            for j in 0..3 {
                let (u0, v0) = (-2.4 + 1.6 * i as f32, -2.4 + 1.6 * j as f32);
                let q = [at(u0, v0), at(u0 + 1.6, v0), at(u0 + 1.6, v0 + 1.6), at(u0, v0 + 1.6)];
                let order: &[usize] = if diagonals { &[0, 1, 2, 0, 2, 3] } else { &[0, 1, 2, 3] };
                for &n in order {
                    g.vertex3f(q[n][0], q[n][1], q[n][2]);
                }
            }
        }
        g.end();
    }
    // A quad strip facing the origin before +X (counter-clockwise seen from the origin).
    g.color3f(1.0, 1.0, 1.0);
    g.begin(gl::QUAD_STRIP);
    for i in 0..4 {
        let z = 1.0 - 0.7 * i as f32;
        g.vertex3f(2.0, -0.8, z);
        g.vertex3f(2.0, 0.8, z);
    }
    g.end();
    // A pentagon facing the origin before −Z.
    g.color3f(1.0, 0.6, 0.1);
    g.begin(gl::POLYGON);
    for i in 0..5 {
        let t = std::f32::consts::TAU * i as f32 / 5.0;
        g.vertex3f(1.2 * t.cos(), 1.2 * t.sin(), -2.0);
    }
    g.end();
    // A quad before +Z wound clockwise seen from the origin (its back shows).
    g.color3f(0.6, 0.9, 1.0);
    g.begin(gl::QUADS);
    for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        g.vertex3f(x, y, 2.0);
    }
    g.end();
    g.polygon_mode(gl::FRONT_AND_BACK, gl::FILL);
}

/// The six faces of `tex` (GL face order) side by side.
fn faces(g: &mut dyn Gl, tex: u32) -> RgbaImage {
    g.bind_texture(gl::TEXTURE_CUBE_MAP, tex);
    let n = CM as u32;
    let mut out = RgbaImage::new(6 * n, n);
    for f in 0..6u32 {
        let px = g.get_tex_image(gl::TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, gl::RGBA, gl::UNSIGNED_BYTE, 0);
        assert_eq!(px.len(), (4 * n * n) as usize, "face {f}: short glGetTexImage");
        for (i, p) in px.chunks_exact(4).enumerate() {
            let (x, y) = (i as u32 % n, i as u32 / n);
            out.put_pixel(f * n + x, y, image::Rgba([p[0], p[1], p[2], p[3]]));
        }
    }
    assert_eq!(g.get_error(), gl::NO_ERROR);
    out
}

/// Real GL: each face rendered on its own and copied into the cube map.
fn copy_path(modes: [u32; 2], diagonals: bool) -> RgbaImage {
    let mut r = ref_gl(CM as u32, CM as u32);
    let g: &mut dyn Gl = &mut r;
    let tex = empty_cube_texture(g, CM);
    g.enable(gl::DEPTH_TEST);
    for (dir, up, face) in SLIDE_FACES {
        face_camera(g, CM, dir, up);
        room(g, modes, diagonals);
        g.copy_tex_image_2d(face, 0, gl::RGB, 0, 0, CM, CM, 0);
    }
    faces(g, tex)
}

/// ffvk: all six faces in one layered capture.
fn layered(modes: [u32; 2]) -> RgbaImage {
    let (mut ctx, log) = validated_context(CM as u32, CM as u32);
    let tex = empty_cube_texture(&mut ctx, CM);
    ctx.enable(gl::DEPTH_TEST);
    ctx.clear_color(0.3, 0.3, 0.35, 1.0);
    ctx.begin_cube_capture(tex, 0, [0.0, 0.0, 0.0], 0.1, 20.0).expect("cube");
    ctx.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    room(&mut ctx, modes, false);
    ctx.end_cube_capture();
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    let img = faces(&mut ctx, tex);
    teardown(ctx, &log);
    img
}

/// The capture of `modes` against real GL's copy path, and the control (the panels'
/// diagonals drawn) told apart from the reference.
fn check(name: &str, modes: [u32; 2]) {
    let tol = Tolerance::DEFAULT;
    let ours = layered(modes);
    let theirs = copy_path(modes, false);
    let control = copy_path(modes, true);
    let dir = out_dir(name);
    let (cc, _) = compare(&control, &theirs, &tol);
    let (c, diff) = compare(&ours, &theirs, &tol);
    let _ = ours.save(dir.join("ffvk.png"));
    let _ = theirs.save(dir.join("llvmpipe.png"));
    let _ = control.save(dir.join("control.png"));
    let _ = diff.save(dir.join("diff.png"));
    println!("{name}: ffvk vs llvmpipe {c:?}; control vs llvmpipe {cc:?}");
    assert!(!within(&cc, &tol), "{name}: the control cannot be told from the reference ({cc:?})");
    assert!(
        within(&c, &tol),
        "{name}: the layered capture differs from real GL's faces ({c:?}); see {}",
        dir.display()
    );
}

#[test]
fn outlined_quads_and_polygons_in_a_cube_capture() {
    check("capture_polymode_line", [gl::LINE, gl::LINE]);
}

#[test]
fn per_face_polygon_modes_in_a_cube_capture() {
    check("capture_polymode_faces", [gl::FILL, gl::LINE]);
    check("capture_polymode_points", [gl::LINE, gl::POINT]);
}
