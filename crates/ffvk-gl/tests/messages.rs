//! Debug messages: the callback gets every recorded GL error and every
//! accepted-but-not-implemented call as text naming the call, the argument and the sizes;
//! without a callback or logger each kind is printed once to stderr, and FFVK_MESSAGES=0
//! silences that. The GL state machine alone (NullBackend) is enough.

use std::sync::{Arc, Mutex};

use ffvk_gl::consts as gl;
use ffvk_gl::{error_name, DebugMessage, DebugSeverity, DebugType, Gl, GlContext, NullBackend};

type Log = Arc<Mutex<Vec<DebugMessage>>>;

fn context() -> (GlContext<NullBackend>, Log) {
    let mut ctx = GlContext::new(NullBackend);
    let log: Log = Arc::default();
    let sink = log.clone();
    ctx.set_debug_callback(Some(Box::new(move |m: &DebugMessage| sink.lock().unwrap().push(m.clone()))));
    (ctx, log)
}

/// The texts received since the last call (drained).
fn texts(log: &Log) -> Vec<String> {
    log.lock().unwrap().drain(..).map(|m| m.text).collect()
}

#[test]
fn error_names() {
    assert_eq!(error_name(gl::INVALID_ENUM), "GL_INVALID_ENUM");
    assert_eq!(error_name(gl::INVALID_VALUE), "GL_INVALID_VALUE");
    assert_eq!(error_name(gl::INVALID_OPERATION), "GL_INVALID_OPERATION");
    assert_eq!(error_name(gl::INVALID_FRAMEBUFFER_OPERATION), "GL_INVALID_FRAMEBUFFER_OPERATION");
    assert_eq!(error_name(gl::NO_ERROR), "GL_NO_ERROR");
}

#[test]
fn short_pixel_slice_names_call_and_sizes() {
    let (mut ctx, log) = context();
    let t = ctx.gen_textures(1)[0];
    ctx.bind_texture(gl::TEXTURE_2D, t);
    ctx.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGB as i32, 64, 64, 0, gl::RGB, gl::UNSIGNED_BYTE, Some(&[0; 100]));
    assert_eq!(ctx.get_error(), gl::INVALID_OPERATION);
    let m = log.lock().unwrap().pop().expect("a message");
    assert_eq!(m.text, "glTexImage2D: GL_INVALID_OPERATION: pixel slice has 100 bytes, 12288 needed");
    assert_eq!(
        (m.kind, m.severity, m.id, m.call),
        (DebugType::Error, DebugSeverity::High, gl::INVALID_OPERATION, Some("glTexImage2D"))
    );

    ctx.draw_pixels(8, 8, gl::RGBA, gl::UNSIGNED_BYTE, &[0; 10]);
    assert_eq!(texts(&log), ["glDrawPixels: GL_INVALID_OPERATION: pixel slice has 10 bytes, 256 needed"]);
}

#[test]
fn enum_and_value_errors_name_the_argument() {
    let (mut ctx, log) = context();
    ctx.enable(0x1234);
    ctx.get_integer_v(0x4321);
    ctx.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::REPEAT as i32);
    ctx.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 16385, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
    ctx.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 4, 4, 0, gl::RGBA, 0x1111, None);
    ctx.begin(0x000F);
    let got = texts(&log);
    let want = [
        "glEnable/glDisable: GL_INVALID_ENUM: cap 0x1234 is not a capability",
        "glGetIntegerv: GL_INVALID_ENUM: pname 0x4321 is not a state ffvk can query",
        "glTexParameter: GL_INVALID_ENUM: pname GL_TEXTURE_MIN_FILTER (0x2801) with param GL_REPEAT (0x2901)",
        "glTexImage2D: GL_INVALID_VALUE: 16385x1 at level 0 exceeds GL_MAX_TEXTURE_SIZE 16384 (largest at this level: 16384)",
        "glTexImage2D: GL_INVALID_ENUM: type 0x1111 is not a pixel type",
        "glBegin: GL_INVALID_ENUM: mode 0x000F is not a primitive mode",
    ];
    assert_eq!(got, want);
    // Only the first error is kept for glGetError; every one was reported.
    assert_eq!(ctx.get_error(), gl::INVALID_ENUM);
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
}

#[test]
fn calls_inside_begin_end_name_the_call_and_the_mode() {
    let (mut ctx, log) = context();
    ctx.begin(gl::TRIANGLES);
    ctx.viewport(0, 0, 4, 4);
    ctx.bind_texture(gl::TEXTURE_2D, 0);
    ctx.end();
    ctx.end();
    let got = texts(&log);
    let tail = " (only vertex attributes, glMaterial, glCallList and glEvalCoord are)";
    assert_eq!(
        got,
        [
            format!("glViewport: GL_INVALID_OPERATION: not allowed between glBegin(GL_TRIANGLES) and glEnd{tail}"),
            format!("glBindTexture: GL_INVALID_OPERATION: not allowed between glBegin(GL_TRIANGLES) and glEnd{tail}"),
            "glEnd: GL_INVALID_OPERATION: glEnd without glBegin".to_string(),
        ]
    );
}

#[test]
fn incomplete_framebuffer_names_its_status() {
    let (mut ctx, log) = context();
    let fb = ctx.gen_framebuffers(1)[0];
    ctx.bind_framebuffer(gl::FRAMEBUFFER, fb);
    ctx.clear(gl::COLOR_BUFFER_BIT);
    assert_eq!(ctx.get_error(), gl::INVALID_FRAMEBUFFER_OPERATION);
    assert_eq!(
        texts(&log),
        [format!(
            "glClear: GL_INVALID_FRAMEBUFFER_OPERATION: framebuffer {fb} is incomplete: \
             GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT (0x8CD7)"
        )]
    );
}

#[test]
fn accepted_but_not_implemented_is_reported() {
    let (mut ctx, log) = context();
    // Every capability is implemented: enabling the former pending ones reports nothing.
    ctx.enable(gl::POLYGON_SMOOTH);
    ctx.enable(gl::POINT_SMOOTH);
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    assert!(texts(&log).is_empty(), "{:?}", texts(&log));
    // The GLSL token without a value ffvk can give is answered and reported.
    assert_eq!(ctx.get_string(gl::SHADING_LANGUAGE_VERSION).as_deref(), Some(""));
    let got: Vec<_> = log.lock().unwrap().drain(..).collect();
    assert!(got.iter().all(|m| m.kind == DebugType::UndefinedBehavior && m.id == 0), "{got:?}");
    let got: Vec<_> = got.into_iter().map(|m| m.text).collect();
    assert_eq!(got, ["glGetString: GL_SHADING_LANGUAGE_VERSION: ffvk implements no GLSL; answered \"\""]);
    // A draw that reads past the client array is skipped, and says so.
    ctx.enable_client_state(gl::VERTEX_ARRAY);
    ctx.vertex_pointer(2, 0, &[0.0; 6]);
    ctx.draw_elements_u32(gl::TRIANGLES, &[0, 1, 7]);
    assert_eq!(
        texts(&log),
        ["glDrawArrays/glDrawElements: vertex index 7 is past the end of the vertex array; draw skipped"]
    );
}

/// Child half of [`stderr_prints_each_kind_once`]: makes three errors of one kind and one of
/// another, and an unimplemented call twice, with no callback and no logger.
#[test]
fn print_once_child() {
    if std::env::var_os("FFVK_MESSAGES_CHILD").is_none() {
        return;
    }
    let mut ctx = GlContext::new(NullBackend);
    for _ in 0..3 {
        ctx.enable(0x1234);
    }
    ctx.viewport(0, 0, -1, -1);
    for _ in 0..2 {
        let _ = ctx.get_string(gl::SHADING_LANGUAGE_VERSION);
    }
}

fn child_stderr(messages: Option<&str>) -> Vec<String> {
    let exe = std::env::current_exe().expect("test binary");
    let mut cmd = std::process::Command::new(exe);
    cmd.args(["--exact", "print_once_child", "--nocapture", "--test-threads=1"]).env("FFVK_MESSAGES_CHILD", "1");
    match messages {
        Some(v) => cmd.env("FFVK_MESSAGES", v),
        None => cmd.env_remove("FFVK_MESSAGES"),
    };
    let out = cmd.output().expect("run the child");
    assert!(out.status.success(), "child failed: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8_lossy(&out.stderr).lines().filter(|l| l.starts_with("ffvk:")).map(str::to_string).collect()
}

#[test]
fn stderr_prints_each_kind_once() {
    let lines = child_stderr(None);
    assert_eq!(lines.len(), 3, "one line per kind: {lines:#?}");
    assert!(lines[0].starts_with("ffvk: glEnable/glDisable: GL_INVALID_ENUM: cap 0x1234"), "{}", lines[0]);
    assert!(lines[0].contains("FFVK_MESSAGES=0"), "says how to silence it: {}", lines[0]);
    assert!(lines[1].starts_with("ffvk: glViewport: GL_INVALID_VALUE"), "{}", lines[1]);
    assert!(lines[2].contains("GL_SHADING_LANGUAGE_VERSION: ffvk implements no GLSL"), "{}", lines[2]);
    assert!(child_stderr(Some("0")).is_empty(), "FFVK_MESSAGES=0 silences the stderr messages");
}
