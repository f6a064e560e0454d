//! Drawables and their configs: glXQueryDrawable / glXQueryContext and eglQuerySurface /
//! eglQueryContext answers, share groups whose contexts have different configs, and reads
//! from a read drawable other than the draw drawable. C
//! programs (tests/c) run under Xvfb on ffvk's library (validation on) and on Mesa's
//! llvmpipe; each prints one line per answer (config ids as the config they name, since
//! the numbers differ between implementations) and the lines must be Mesa's; frames meet
//! the project bar; ffvk must report nothing.

// Shared with c_programs.rs; this binary uses part of it.
#[allow(dead_code)]
mod harness;

use std::path::Path;

use harness::{compare, Lib};

const GLX: &[&str] = &["-lGL", "-lX11", "-lm"];
const EGL: &[&str] = &["-lEGL", "-lGL", "-lX11", "-lm"];

/// Runs `name` (`args`) on both libraries; their stdout lines, ffvk's first. None without
/// Xvfb (locally).
fn both(name: &str, libs: &[&str], args: &[&[&Path]; 2]) -> Option<[Vec<String>; 2]> {
    let mut lines = Vec::new();
    for (lib, args) in [Lib::Ffvk, Lib::Mesa].into_iter().zip(args) {
        let tag = if lib == Lib::Ffvk { "ffvk" } else { "mesa" };
        let out = harness::run_x11(name, libs, lib, args)?;
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(out.status.success(), "{name} on {tag} failed:\n{stderr}");
        if lib == Lib::Ffvk {
            let reported: Vec<&str> = stderr.lines().filter(|l| l.starts_with("ffvk-libgl:")).collect();
            assert!(reported.is_empty(), "{name} on ffvk reported problems:\n{}", reported.join("\n"));
        }
        lines.push(String::from_utf8_lossy(&out.stdout).lines().map(str::to_owned).collect());
    }
    lines.try_into().ok()
}

/// glXQueryDrawable's GLX_FBCONFIG_ID names the config a drawable was made with — a
/// glXCreateWindow window, two pbuffers, a glXCreatePixmap pixmap, and a plain X window
/// (the config of the context first made current on it) — with GLX_WIDTH/HEIGHT,
/// GLX_PRESERVED_CONTENTS and GLX_LARGEST_PBUFFER as Mesa answers them (1 and 0 whatever
/// the pbuffer asked: the X server keeps neither); glXQueryContext's FBCONFIG_ID,
/// RENDER_TYPE and SCREEN; GL_STENCIL_BITS follows each drawable's config;
/// glXGetCurrentReadDrawable is the current drawable (`glx_queries.c`).
/// GLX_MAX_SWAP_INTERVAL_EXT is the one known difference: ffvk presents with FIFO and says
/// 1, Mesa's software GLX has no swap control and says 0.
#[test]
fn glx_drawables_and_contexts_answer_their_configs() {
    let Some([ffvk, mesa]) = both("glx_queries", GLX, &[&[], &[]]) else { return };
    let swap = |l: &String| l.contains("MAX_SWAP_INTERVAL_EXT");
    assert!(mesa.iter().any(|l| l.starts_with("plain window: FBCONFIG_ID its own config")), "{mesa:?}");
    assert_eq!(
        ffvk.iter().filter(|l| !swap(l)).collect::<Vec<_>>(),
        mesa.iter().filter(|l| !swap(l)).collect::<Vec<_>>(),
        "glx_queries: ffvk's answers vs Mesa's"
    );
    assert!(ffvk.iter().any(|l| l == "plain window: MAX_SWAP_INTERVAL_EXT 1"), "{ffvk:?}");
}

/// eglQuerySurface's EGL_CONFIG_ID names each surface's config (a window of the
/// stencil-less config, pbuffers of both), EGL_LARGEST_PBUFFER as given, RENDER_BUFFER,
/// TEXTURE_FORMAT/TARGET and MIPMAP_TEXTURE (pbuffer attributes leave a window's value
/// alone); eglQueryContext's CONFIG_ID and RENDER_BUFFER (EGL_NONE until current); a share
/// group whose contexts have different configs gets each surface's stencil buffer (or none),
/// on pbuffers and a window, and shares texture and list; eglMakeCurrent with read ≠ draw
/// reads the read pbuffer (`egl_queries.c`).
#[test]
fn egl_surfaces_and_contexts_answer_their_configs() {
    let Some([ffvk, mesa]) = both("egl_queries", EGL, &[&[], &[]]) else { return };
    assert!(mesa.iter().any(|l| l.starts_with("B on the nostencil pbuffer: GL_STENCIL_BITS 0")), "{mesa:?}");
    assert_eq!(ffvk, mesa, "egl_queries: ffvk's answers vs Mesa's");
}

/// Contexts of one share group with different configs (A: stencil 8 on window 1, B: no
/// stencil on window 2, then A again): each gets its own drawable's framebuffer
/// (GL_STENCIL_BITS 8 / 0 / 8, and a scene whose stencil veil shows it), and B draws with
/// A's texture and display list. The three frames vs llvmpipe (`glx_share_configs.c`).
#[test]
fn glx_share_group_contexts_keep_their_configs() {
    let names = ["a", "b", "a_again"];
    let files: Vec<Vec<_>> = ["ffvk", "mesa"]
        .iter()
        .map(|tag| names.iter().map(|n| harness::out_file(&format!("share_configs.{n}.{tag}.ppm"))).collect())
        .collect();
    for f in files.iter().flatten() {
        let _ = std::fs::remove_file(f);
    }
    let args: Vec<Vec<&Path>> = files.iter().map(|fs| fs.iter().map(|f| f.as_path()).collect()).collect();
    let Some([ffvk, mesa]) = both("glx_share_configs", GLX, &[&args[0], &args[1]]) else { return };
    assert_eq!(ffvk, mesa, "glx_share_configs: ffvk's answers vs Mesa's");
    assert!(mesa.iter().any(|l| l == "B on window 2: GL_STENCIL_BITS 0"), "{mesa:?}");
    for (i, n) in names.iter().enumerate() {
        let (f, m) = (harness::read_image(&files[0][i]), harness::read_image(&files[1][i]));
        harness::assert_not_blank(n, &m);
        compare(&format!("glx_share_configs {n}: ffvk vs llvmpipe"), &f, &m);
    }
}

/// Different draw and read drawables (GLX 1.3 §3.3.7): scene A in pbuffer P1, scene B in
/// P2 (P1 keeps its pixels), then glXMakeContextCurrent(draw P2, read P1): glReadPixels reads
/// P1, glCopyPixels and glCopyTexImage2D copy from P1 into P2; glXMakeCurrentReadSGI(draw
/// P1, read P2) reads what they drew; P1 current again is unchanged; glAccum is
/// GL_INVALID_OPERATION while read ≠ draw (as Mesa). glXGetCurrentDrawable and
/// glXGetCurrentReadDrawable as Mesa answers them; the three images vs llvmpipe
/// (`glx_read_draw.c`).
#[test]
fn glx_reads_come_from_the_read_drawable() {
    let names = ["read_p1", "p2_after_copies", "p1_again"];
    let files: Vec<Vec<_>> = ["ffvk", "mesa"]
        .iter()
        .map(|tag| names.iter().map(|n| harness::out_file(&format!("read_draw.{n}.{tag}.ppm"))).collect())
        .collect();
    for f in files.iter().flatten() {
        let _ = std::fs::remove_file(f);
    }
    let args: Vec<Vec<&Path>> = files.iter().map(|fs| fs.iter().map(|f| f.as_path()).collect()).collect();
    let Some([ffvk, mesa]) = both("glx_read_draw", GLX, &[&args[0], &args[1]]) else { return };
    assert_eq!(ffvk, mesa, "glx_read_draw: ffvk's answers vs Mesa's");
    assert!(mesa.iter().any(|l| l == "draw P2 read P1: draw P2, read P1"), "{mesa:?}");
    let images: Vec<Vec<_>> = files.iter().map(|fs| fs.iter().map(|f| harness::read_image(f)).collect()).collect();
    for (i, n) in names.iter().enumerate() {
        harness::assert_not_blank(n, &images[1][i]);
        compare(&format!("glx_read_draw {n}: ffvk vs llvmpipe"), &images[0][i], &images[1][i]);
    }
    // The read drawable's pixels are not the draw drawable's.
    assert!(images[1][0].rgb != images[1][1].rgb, "P1 and P2 differ");
}

/// The accumulation buffer belongs to the drawable (GLX gives each drawable its ancillary
/// buffers): one context loads a red scene on window 1, a blue one on window 2, then adds
/// half a green scene on window 1 and returns — red + green/2 there (GL 2.1 §4.2.4:
/// centre (1, 0.5, 0), outside the rectangle (0.25, 0.125, 0)), blue on window 2
/// (`glx_accum_windows.c`). Mesa (llvmpipe) keeps window 2's buffer apart too (its frame is
/// compared), but its window 1 is not GL's arithmetic (measured: centre green 188 where
/// 0.5 gives 128, 44 outside where 0.125 gives 32, red 64 inside the rectangle at (10, 10)),
/// so window 1 is checked against GL's values.
#[test]
fn glx_each_window_has_its_own_accumulation_buffer() {
    let names = ["win1", "win2"];
    let files: Vec<Vec<_>> = ["ffvk", "mesa"]
        .iter()
        .map(|tag| names.iter().map(|n| harness::out_file(&format!("accum_windows.{n}.{tag}.ppm"))).collect())
        .collect();
    for f in files.iter().flatten() {
        let _ = std::fs::remove_file(f);
    }
    let args: Vec<Vec<&Path>> = files.iter().map(|fs| fs.iter().map(|f| f.as_path()).collect()).collect();
    let Some([ffvk, mesa]) = both("glx_accum_windows", GLX, &[&args[0], &args[1]]) else { return };
    let gl = ["GL_ACCUM_RED_BITS >= 16", "window 1 returns: 16 8 0", "window 2 returns: 0 0 16"];
    assert_eq!(ffvk, gl, "glx_accum_windows: ffvk's answers vs GL's");
    assert!(mesa.iter().any(|l| l == gl[2]), "{mesa:?}");
    // (A flat scene of two colours: the printed centre says it is not blank.)
    let (f, m) = (harness::read_image(&files[0][1]), harness::read_image(&files[1][1]));
    compare("glx_accum_windows win2: ffvk vs llvmpipe", &f, &m);
    // Window 1 against GL's values (window coordinates; the PPM's top row first): inside
    // the rectangle and in the clear around it.
    let win1 = harness::read_image(&files[0][0]);
    for ((x, y), want) in [((32, 24), [255, 128, 0]), ((10, 10), [255, 128, 0]), ((2, 2), [64, 32, 0])] {
        let i = 3 * ((win1.h - 1 - y) * win1.w + x) as usize;
        let got = &win1.rgb[i..i + 3];
        assert!(got.iter().zip(want).all(|(&g, w)| g.abs_diff(w) <= 2), "window 1 at ({x}, {y}): {got:?}, GL {want:?}");
    }
}

/// Plain X windows destroyed with XDestroyWindow (never wrapped in a GLXWindow) while a
/// context moves from each to the next: the framebuffers parked for them are freed when
/// ffvk reads their DestroyNotify (at the next glXMakeCurrent), not when the context goes.
/// 56 windows of 384² (about 1.2 MiB of colour and depth each, ~65 MiB kept before):
/// the resident set grows by less than 24 MiB from the 8th window to the last
/// (`glx_many_windows.c`).
#[test]
fn glx_destroyed_windows_free_their_framebuffers() {
    let count = Path::new("56");
    let Some(out) = harness::run_x11("glx_many_windows", GLX, harness::Lib::Ffvk, &[count]) else { return };
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "glx_many_windows failed:\n{}", String::from_utf8_lossy(&out.stderr));
    println!("{stdout}");
    let growth: i64 = stdout
        .lines()
        .find_map(|l| l.strip_prefix("growth MiB "))
        .and_then(|v| v.trim().parse().ok())
        .expect("growth line");
    assert!(growth < 24, "the resident set grew by {growth} MiB over 48 destroyed windows:\n{stdout}");
}
