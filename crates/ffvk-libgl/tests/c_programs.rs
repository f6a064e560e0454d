//! Unmodified C programs (tests/c/*.c, EGL pbuffer/surfaceless) run twice: against ffvk's
//! library (LD_LIBRARY_PATH → libGL.so.1/libEGL.so.1 symlinks to libffvk_libgl.so, under
//! the validation layer) and against Mesa's llvmpipe. Each program writes its own
//! glReadPixels result; the two must meet the project bar (≥ 99.5 % of pixels within
//! 8/255, mean ≤ 1.0). Any line ffvk-libgl prints (a reported call, a validation message)
//! fails the test.

mod harness;

use harness::{compare, run_program, Lib};

fn judge(name: &str) {
    let Some(ffvk) = run_program(name, Lib::Ffvk) else { return };
    let mesa = run_program(name, Lib::Mesa).expect("Mesa run");
    harness::assert_not_blank(name, &mesa);
    compare(name, &ffvk, &mesa);
}

#[test]
fn cube_textured_lit_mipmapped_client_arrays() {
    judge("cube");
}

#[test]
fn dynamic_cube_map_seven_passes() {
    judge("cubemap");
}

#[test]
fn sphere_mapped_quad_surfaceless_fbo() {
    judge("spheremap");
}
