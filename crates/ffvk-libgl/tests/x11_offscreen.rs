//! GLX pixmaps, GLX pbuffers with shared contexts, and EGL window surfaces on X11: C
//! programs (tests/c) run under Xvfb on ffvk's library (validation on) and on Mesa's
//! llvmpipe; their images must meet the project bar and ffvk must report nothing.

// Shared with c_programs.rs; this binary uses part of it.
#[allow(dead_code)]
mod harness;

use std::path::PathBuf;

use harness::{compare, Image, Lib};

/// Runs `name` on `lib` with one output file per `outputs` tag; the images read back.
fn run(name: &str, libs: &[&str], lib: Lib, outputs: &[&str]) -> Option<Vec<Image>> {
    let tag = if lib == Lib::Ffvk { "ffvk" } else { "mesa" };
    let files: Vec<PathBuf> = outputs.iter().map(|o| harness::out_file(&format!("{name}.{o}.{tag}.ppm"))).collect();
    for f in &files {
        let _ = std::fs::remove_file(f);
    }
    let args: Vec<&std::path::Path> = files.iter().map(PathBuf::as_path).collect();
    let out = harness::run_x11(name, libs, lib, &args)?;
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{name} on {tag} failed:\n{stderr}");
    if lib == Lib::Ffvk {
        assert!(stderr.contains("GL_RENDERER: ffvk"), "did not load ffvk's library:\n{stderr}");
        let reported: Vec<&str> = stderr.lines().filter(|l| l.starts_with("ffvk-libgl:")).collect();
        assert!(reported.is_empty(), "{name} on ffvk reported problems:\n{}", reported.join("\n"));
    }
    Some(files.iter().map(|f| harness::read_image(f)).collect())
}

/// Both libraries; the first output of each compared (ffvk vs llvmpipe).
fn judge(name: &str, libs: &[&str], outputs: &[&str]) -> Option<(Vec<Image>, Vec<Image>)> {
    let ffvk = run(name, libs, Lib::Ffvk, outputs)?;
    let mesa = run(name, libs, Lib::Mesa, outputs).expect("Mesa run");
    harness::assert_not_blank(name, &mesa[0]);
    compare(&format!("{name}: ffvk vs llvmpipe"), &ffvk[0], &mesa[0]);
    Some((ffvk, mesa))
}

const GLX: &[&str] = &["-lGL", "-lX11", "-lm"];

/// glXCreateGLXPixmap on an X pixmap: the rendering reaches the pixmap (read with
/// XGetImage) at glFinish; glXSwapBuffers on it is a no-op.
#[test]
fn glx_pixmap_rendering_reaches_the_x_pixmap() {
    let Some((ffvk, mesa)) = judge("glx_pixmap", GLX, &["pixmap", "read"]) else { return };
    compare("glx_pixmap: ffvk pixmap vs read", &ffvk[0], &ffvk[1]);
    compare("glx_pixmap: llvmpipe pixmap vs read", &mesa[0], &mesa[1]);
}

/// Two contexts of one share group on a GLX pbuffer: the list, texture and buffer object
/// A made are drawn by B; each keeps its own state across the switches (checked by the
/// program); the group outlives its first context.
#[test]
fn glx_shared_contexts_on_a_pbuffer() {
    judge("glx_share", GLX, &["pbuffer"]);
}

/// eglCreateWindowSurface on an X window (EGL_PLATFORM_X11_KHR): eglSwapBuffers presents;
/// the window shows the frame read back before the swap, on both libraries; a context
/// created with the first as its share context sees its texture and keeps its own state.
#[test]
fn egl_window_surface_presents() {
    let Some((ffvk, mesa)) = judge("egl_window", &["-lEGL", "-lGL", "-lX11", "-lm"], &["read", "shown"]) else {
        return;
    };
    compare("egl_window: ffvk shown vs read", &ffvk[1], &ffvk[0]);
    compare("egl_window: llvmpipe shown vs read", &mesa[1], &mesa[0]);
}

/// glXUseXFont: the X server's "fixed" font as glBitmap lists, drawn with glCallLists.
#[test]
fn glx_use_x_font_text() {
    judge("glx_xfont", GLX, &["text"]);
}

/// Front and back of a double-buffered GLX window: each buffer's own pixels, the window
/// at glFlush while the front is drawn, glCopyPixels and glAccum from the front, the
/// FRONT_AND_BACK draws (depth, blending, stencil once per fragment), and what the front,
/// the back and the window hold after a swap — every output against llvmpipe's.
#[test]
fn glx_front_and_back_buffers() {
    let outputs =
        ["back", "front", "flushed", "copied", "both_front", "both_back", "swap_front", "swap_back", "swap_shown"];
    let Some(ffvk) = run("glx_frontback", GLX, Lib::Ffvk, &outputs) else { return };
    let mesa = run("glx_frontback", GLX, Lib::Mesa, &outputs).expect("Mesa run");
    harness::assert_not_blank("glx_frontback front", &mesa[1]);
    for ((o, f), m) in outputs.iter().zip(&ffvk).zip(&mesa) {
        compare(&format!("glx_frontback {o}: ffvk vs llvmpipe"), f, m);
    }
    assert!(ffvk[0].rgb != ffvk[1].rgb, "front and back differ");
}
