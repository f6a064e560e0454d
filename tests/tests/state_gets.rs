//! glGetLight{f,i}v, glGetMaterial{f,i}v and glGetTexGen{f,i}v against real GL (llvmpipe):
//! every light, face, coordinate and pname after a series of state changes (positions, spot
//! directions and eye planes given under a non-identity modelview, so the eye-space values
//! GL stores are what is compared), GL's integer conversions (colours scaled, other values
//! as Mesa converts them), COLOR_MATERIAL tracking, PushAttrib(LIGHTING_BIT/TEXTURE_BIT),
//! display lists, and the errors (bad light, FRONT_AND_BACK, bad pname, inside glBegin).

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

type Step<'a> = &'a dyn Fn(&mut dyn Gl);

const LIGHT_PNAMES: [GLenum; 10] = [
    gl::AMBIENT,
    gl::DIFFUSE,
    gl::SPECULAR,
    gl::POSITION,
    gl::SPOT_DIRECTION,
    gl::SPOT_EXPONENT,
    gl::SPOT_CUTOFF,
    gl::CONSTANT_ATTENUATION,
    gl::LINEAR_ATTENUATION,
    gl::QUADRATIC_ATTENUATION,
];
const MATERIAL_PNAMES: [GLenum; 6] =
    [gl::AMBIENT, gl::DIFFUSE, gl::SPECULAR, gl::EMISSION, gl::SHININESS, gl::COLOR_INDEXES];
const TEXGEN_PNAMES: [GLenum; 3] = [gl::TEXTURE_GEN_MODE, gl::OBJECT_PLANE, gl::EYE_PLANE];

/// After a step: its error, then every value as floats and as integers, then the invalid
/// queries' results and errors.
#[derive(Debug, PartialEq)]
struct Seen {
    error: u32,
    floats: Vec<f32>,
    ints: Vec<i32>,
    bad: Vec<(usize, u32)>,
}

fn observe(g: &mut dyn Gl, steps: &[Step]) -> Vec<Seen> {
    let mut out = Vec::new();
    for step in steps {
        step(g);
        let error = g.get_error();
        let (mut floats, mut ints) = (Vec::new(), Vec::new());
        for l in 0..8 {
            for p in LIGHT_PNAMES {
                floats.extend(g.get_light_fv(gl::LIGHT0 + l, p));
                ints.extend(g.get_light_iv(gl::LIGHT0 + l, p));
            }
        }
        for f in [gl::FRONT, gl::BACK] {
            for p in MATERIAL_PNAMES {
                floats.extend(g.get_material_fv(f, p));
                ints.extend(g.get_material_iv(f, p));
            }
        }
        for unit in [gl::TEXTURE0, gl::TEXTURE2] {
            g.active_texture(unit);
            for c in [gl::S, gl::T, gl::R, gl::Q] {
                for p in TEXGEN_PNAMES {
                    floats.extend(g.get_tex_gen_fv(c, p));
                    ints.extend(g.get_tex_gen_iv(c, p));
                }
            }
        }
        g.active_texture(gl::TEXTURE0);
        assert_eq!(g.get_error(), gl::NO_ERROR, "valid queries record no error");
        let mut bad = Vec::new();
        let mut check = |n: usize, g: &mut dyn Gl| bad.push((n, g.get_error()));
        let n = g.get_light_fv(gl::LIGHT0 + 8, gl::AMBIENT).len();
        check(n, g);
        let n = g.get_light_iv(gl::LIGHT1, gl::EMISSION).len();
        check(n, g);
        let n = g.get_light_fv(gl::LIGHT2, gl::SHININESS).len();
        check(n, g);
        let n = g.get_material_fv(gl::FRONT_AND_BACK, gl::DIFFUSE).len();
        check(n, g);
        let n = g.get_material_iv(gl::FRONT, gl::AMBIENT_AND_DIFFUSE).len();
        check(n, g);
        let n = g.get_material_fv(gl::BACK, gl::POSITION).len();
        check(n, g);
        let n = g.get_tex_gen_fv(gl::TEXTURE_2D, gl::EYE_PLANE).len();
        check(n, g);
        let n = g.get_tex_gen_iv(gl::S, gl::TEXTURE_GEN_S).len();
        check(n, g);
        out.push(Seen { error, floats, ints, bad });
    }
    out
}

/// A modelview with an exactly invertible, non-trivial upper 3x3 (scales by powers of two,
/// an axis permutation, integer translation), so eye-space values are exact in both.
fn modelview(g: &mut dyn Gl) {
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.translate_f(3.0, -2.0, 5.0);
    g.scale_f(2.0, 0.5, 4.0);
    g.mult_matrix_f(&[0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
}

#[test]
fn light_material_and_texgen_queries_equal_llvmpipe() {
    let steps: &[Step] = &[
        &|_| {},
        &modelview,
        &|g| g.light_fv(gl::LIGHT0, gl::POSITION, &[1.5, -2.25, 3.0, 1.0]),
        &|g| g.light_fv(gl::LIGHT3, gl::POSITION, &[0.5, 0.75, -1.0, 0.0]),
        &|g| g.light_fv(gl::LIGHT1, gl::SPOT_DIRECTION, &[0.25, -1.0, 2.5]),
        &|g| g.light_fv(gl::LIGHT7, gl::AMBIENT, &[0.3, -0.6, 0.95, 0.7]),
        &|g| g.light_fv(gl::LIGHT2, gl::DIFFUSE, &[0.1, 0.9, 0.45, 0.2]),
        &|g| g.light_fv(gl::LIGHT4, gl::SPECULAR, &[-1.0, 1.0, 0.5, 0.0]),
        &|g| g.light_f(gl::LIGHT5, gl::SPOT_EXPONENT, 17.75),
        &|g| g.light_f(gl::LIGHT5, gl::SPOT_CUTOFF, 33.6),
        &|g| g.light_f(gl::LIGHT6, gl::CONSTANT_ATTENUATION, 2.5),
        &|g| g.light_f(gl::LIGHT6, gl::LINEAR_ATTENUATION, 0.7),
        &|g| g.light_f(gl::LIGHT6, gl::QUADRATIC_ATTENUATION, 3.9),
        &|g| g.material_fv(gl::FRONT, gl::AMBIENT, &[0.15, 0.25, 0.35, 0.45]),
        &|g| g.material_fv(gl::BACK, gl::DIFFUSE, &[0.6, -0.2, 0.99, 0.5]),
        &|g| g.material_fv(gl::FRONT_AND_BACK, gl::SPECULAR, &[0.9, 0.8, 0.7, 0.6]),
        &|g| g.material_fv(gl::FRONT, gl::EMISSION, &[0.05, 0.0, 0.3, 1.0]),
        &|g| g.material_f(gl::BACK, gl::SHININESS, 42.6),
        &|g| g.material_f(gl::FRONT, gl::SHININESS, 7.4),
        &|g| g.material_fv(gl::FRONT_AND_BACK, gl::AMBIENT_AND_DIFFUSE, &[0.2, 0.4, 0.6, 0.8]),
        &|g| g.material_fv(gl::FRONT, gl::COLOR_INDEXES, &[1.4, 2.6, 7.5]),
        &|g| g.tex_gen_i(gl::S, gl::TEXTURE_GEN_MODE, gl::EYE_LINEAR as i32),
        &|g| g.tex_gen_i(gl::R, gl::TEXTURE_GEN_MODE, gl::REFLECTION_MAP as i32),
        &|g| g.tex_gen_i(gl::T, gl::TEXTURE_GEN_MODE, gl::SPHERE_MAP as i32),
        &|g| g.tex_gen_fv(gl::S, gl::EYE_PLANE, &[1.0, -2.5, 0.75, 3.0]),
        &|g| g.tex_gen_fv(gl::Q, gl::OBJECT_PLANE, &[2.7, -0.5, 1.5, -3.25]),
        &|g| {
            g.active_texture(gl::TEXTURE2);
            g.tex_gen_fv(gl::T, gl::EYE_PLANE, &[0.5, 0.25, -4.0, 1.0]);
            g.tex_gen_i(gl::Q, gl::TEXTURE_GEN_MODE, gl::OBJECT_LINEAR as i32);
            g.active_texture(gl::TEXTURE0);
        },
        // Errors leave the state as it was.
        &|g| g.light_f(gl::LIGHT0, gl::SPOT_CUTOFF, 95.0),
        &|g| g.material_f(gl::FRONT, gl::SHININESS, 200.0),
        &|g| g.tex_gen_i(gl::Q, gl::TEXTURE_GEN_MODE, gl::SPHERE_MAP as i32),
        // COLOR_MATERIAL: the tracked properties follow the current colour.
        &|g| g.color4f(0.5, 0.25, 0.75, 1.0),
        &|g| {
            g.color_material(gl::BACK, gl::EMISSION);
            g.enable(gl::COLOR_MATERIAL);
        },
        &|g| g.color4f(0.125, 0.875, 0.375, 0.5),
        &|g| {
            // (A glColor between these two would show Mesa's lazy copy of the current
            // colour into the material: llvmpipe then keeps the older colour in the
            // property that stops being tracked, where GL 2.1 §2.14.3 tracks continuously.)
            g.push_attrib(gl::LIGHTING_BIT);
            g.color_material(gl::FRONT, gl::AMBIENT_AND_DIFFUSE);
            g.color4f(0.75, 0.5, 0.25, 0.0);
        },
        // After the pop, llvmpipe shows the saved material in the tracked property until
        // the next glColor (lazy again); GL tracks the current colour at once.
        &|g| {
            g.pop_attrib();
            g.color4f(0.3, 0.6, 0.9, 1.0);
        },
        &|g| g.disable(gl::COLOR_MATERIAL),
        &|g| g.color4f(1.0, 0.0, 1.0, 0.0),
        // The attribute stack.
        &|g| g.push_attrib(gl::LIGHTING_BIT | gl::TEXTURE_BIT),
        &|g| {
            g.load_identity();
            g.light_fv(gl::LIGHT0, gl::POSITION, &[9.0, 8.0, 7.0, 1.0]);
            g.material_f(gl::FRONT_AND_BACK, gl::SHININESS, 100.0);
            g.tex_gen_fv(gl::S, gl::EYE_PLANE, &[4.0, 3.0, 2.0, 1.0]);
            g.tex_gen_i(gl::S, gl::TEXTURE_GEN_MODE, gl::NORMAL_MAP as i32);
        },
        &|g| g.pop_attrib(),
        // Display lists: compiled, applied at glCallList under the modelview of that time.
        &|g| {
            let l = g.gen_lists(1);
            g.new_list(l, gl::COMPILE);
            g.light_fv(gl::LIGHT2, gl::POSITION, &[1.0, 2.0, 3.0, 1.0]);
            g.tex_gen_fv(gl::T, gl::EYE_PLANE, &[1.0, 0.0, 0.0, 2.0]);
            g.material_fv(gl::BACK, gl::EMISSION, &[0.5, 0.5, 0.5, 1.0]);
            g.end_list();
        },
        &|g| {
            g.translate_f(1.0, 1.0, 1.0);
            g.call_list(1);
        },
        // Queries inside glBegin/glEnd: INVALID_OPERATION, nothing returned.
        &|g| {
            g.begin(gl::TRIANGLES);
            let n = g.get_light_fv(gl::LIGHT0, gl::AMBIENT).len()
                + g.get_material_iv(gl::FRONT, gl::SHININESS).len()
                + g.get_tex_gen_fv(gl::S, gl::EYE_PLANE).len();
            g.end();
            assert_eq!(n, 0, "no values inside glBegin/glEnd");
        },
    ];
    let (mut ctx, log) = validated_context(16, 16);
    let ours = observe(&mut ctx, steps);
    teardown(ctx, &log);
    let mut r = ref_gl(16, 16);
    let theirs = observe(&mut r, steps);
    assert_eq!(ours.len(), theirs.len());
    for (i, (a, b)) in ours.iter().zip(&theirs).enumerate() {
        let fd: Vec<_> = a.floats.iter().zip(&b.floats).enumerate().filter(|(_, (x, y))| x != y).collect();
        let id: Vec<_> = a.ints.iter().zip(&b.ints).enumerate().filter(|(_, (x, y))| x != y).collect();
        assert_eq!(a, b, "step {i}: ffvk vs llvmpipe; floats differ at {fd:?}, ints at {id:?}");
    }
}

/// GL 2.1 §6.1.2: a colour beyond [-1, 1] returned as an integer saturates ("the nearest
/// value representable"). llvmpipe returns i32::MIN for both signs here (Mesa's
/// FLOAT_TO_INT overflows a C cast), so this is checked against the specification alone.
#[test]
fn out_of_range_colours_saturate_as_integers() {
    let (mut ctx, log) = validated_context(16, 16);
    ctx.light_fv(gl::LIGHT1, gl::AMBIENT, &[1.5, -3.0, 1.0, -1.0]);
    ctx.material_fv(gl::FRONT, gl::EMISSION, &[2.0, -2.0, 0.5, 1.0]);
    assert_eq!(ctx.get_light_fv(gl::LIGHT1, gl::AMBIENT), [1.5, -3.0, 1.0, -1.0]);
    assert_eq!(ctx.get_light_iv(gl::LIGHT1, gl::AMBIENT), [i32::MAX, i32::MIN, i32::MAX, -i32::MAX]);
    assert_eq!(ctx.get_material_iv(gl::FRONT, gl::EMISSION), [i32::MAX, i32::MIN, 1073741823, i32::MAX]);
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    teardown(ctx, &log);
}
