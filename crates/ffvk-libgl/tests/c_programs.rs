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

/// The C-ABI promises (stubs, NULL checks, get-proc-address, honest strings), checked by
/// the program itself; only on ffvk (they are ffvk's answers, not GL's).
#[test]
fn c_abi_contract() {
    let Some(out) = harness::run_raw("api", Lib::Ffvk) else { return };
    assert!(out.status.success() && String::from_utf8_lossy(&out.stdout).contains("ok"), "api.c failed");
    let stderr = String::from_utf8_lossy(&out.stderr);
    // Exactly the reports the program provokes, each once.
    let reports: Vec<&str> = stderr.lines().filter(|l| l.starts_with("ffvk-libgl:")).collect();
    assert_eq!(reports.iter().filter(|l| l.contains("glFogf is not implemented")).count(), 1, "{stderr}");
    assert!(reports.iter().any(|l| l.contains("glLightfv: NULL pointer")), "{stderr}");
    assert!(reports.iter().any(|l| l.contains("glDrawArrays: an enabled client array is NULL")), "{stderr}");
    assert!(!stderr.contains("validation"), "{stderr}");
}
