//! ffvk under faults. Every failure must surface as a GL error or a clear
//! `Err`, never as a panic, a hang or a validation message, and a context that survived a
//! transient failure must keep rendering correctly.
//!
//! - (a) device-memory allocation failures injected through `Device::faults` during a
//!   texture allocation and during the first draw (ring growth, readback buffer);
//! - (b) a simulated VK_ERROR_DEVICE_LOST;
//! - (c) a missing validation layer and (d) a missing Vulkan driver, each in a child
//!   process (the loader reads its environment once per process, so these cannot share
//!   the test process);
//! - (e) a GLSL compile failure, directly and at draw time.
//!
//! Child processes re-run this test binary on one exact test with `FFVK_FAULTS_CHILD`
//! set; the test body checks the variable first and runs its child half.

use std::process::Command;
use std::sync::atomic::Ordering;
use std::sync::mpsc;
use std::time::Duration;

use ffvk::{gl, Gl, MessageLog};
use ffvk_tests::*;

const W: u32 = 64;
const H: u32 = 64;

/// A context under validation, with its log.
fn context() -> (ffvk::Context, MessageLog) {
    validated_context(W, H)
}

fn faults(ctx: &ffvk::Context) -> &ffvk_vk::Faults {
    &ctx.backend().device().faults
}

/// Specifies a 4×4 single-colour RGBA texture on the bound TEXTURE_2D.
fn solid_texture(g: &mut dyn Gl, rgba: [u8; 4]) {
    solid_texture_sized(g, rgba, 4);
}

/// Specifies a `size`² single-colour texture (a new size makes the backend allocate).
fn solid_texture_sized(g: &mut dyn Gl, rgba: [u8; 4], size: i32) {
    let texels: Vec<u8> = rgba.iter().copied().cycle().take((4 * size * size) as usize).collect();
    g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, size, size, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&texels));
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
}

/// Clears to black and draws the bound texture over the left half, a plain blue quad over
/// the right half; returns the frame.
fn textured_frame(g: &mut dyn Gl) -> image::RgbaImage {
    g.clear_color(0.0, 0.0, 0.0, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    ortho_window(g, W, H);
    g.enable(gl::TEXTURE_2D);
    window_quad(g, 0.0, 0.0, 32.0, 64.0);
    g.disable(gl::TEXTURE_2D);
    g.color3f(0.0, 0.0, 1.0);
    window_quad(g, 32.0, 0.0, 64.0, 64.0);
    ffvk::snapshot(g, W, H).expect("snapshot")
}

// ---- (a) allocation failures ---------------------------------------------------------

#[test]
fn failed_texture_allocation_reports_out_of_memory_and_the_context_recovers() {
    let (mut ctx, log) = context();
    let t = ctx.gen_textures(1)[0];
    ctx.bind_texture(gl::TEXTURE_2D, t);
    // The texture's image is allocated at the next flush point: that allocation fails.
    faults(&ctx).fail_allocations.store(1, Ordering::SeqCst);
    solid_texture(&mut ctx, [255, 0, 0, 255]);
    ctx.finish();
    assert_eq!(faults(&ctx).fail_allocations.load(Ordering::SeqCst), 0, "the injected failure was consumed");
    assert_eq!(ctx.get_error(), gl::OUT_OF_MEMORY);
    assert_eq!(ctx.get_error(), gl::NO_ERROR, "the error is reported once");
    let msg = ctx.last_backend_error().unwrap_or_default().to_string();
    assert!(msg.contains("out of memory") && msg.contains("injected"), "backend error names the cause: {msg}");

    // GL leaves the texture's contents undefined after OUT_OF_MEMORY, but drawing with it
    // must still be safe (no panic, no validation message: checked at the end).
    let _ = textured_frame(&mut ctx);
    assert_eq!(ctx.get_error(), gl::NO_ERROR);

    // With the fault cleared, re-specifying the texture makes it work again.
    solid_texture(&mut ctx, [0, 255, 0, 255]);
    let img = textured_frame(&mut ctx);
    assert_eq!(ctx.get_error(), gl::NO_ERROR, "{:?}", ctx.last_backend_error());
    assert_color("texture after recovery", probe(&img, 10, 10), [0, 255, 0, 255], 0);
    assert_color("untextured quad after recovery", probe(&img, 50, 50), [0, 0, 255, 255], 0);
    teardown(ctx, &log);
}

#[test]
fn repeated_allocation_failures_on_uploads_recover_each_time() {
    let (mut ctx, log) = context();
    let t = ctx.gen_textures(1)[0];
    ctx.bind_texture(gl::TEXTURE_2D, t);
    // Each specification changes the size, so each flush allocates a new chain.
    let mut size = 4;
    for n in 1..=3u32 {
        // n failed allocations in a row, one per re-specification.
        faults(&ctx).fail_allocations.store(n, Ordering::SeqCst);
        for _ in 0..n {
            size += 1;
            solid_texture_sized(&mut ctx, [255, 0, 0, 255], size);
            ctx.finish();
        }
        let left = faults(&ctx).fail_allocations.load(Ordering::SeqCst);
        assert_eq!(left, 0, "round {n}: every injected failure hit an allocation");
        assert_eq!(ctx.get_error(), gl::OUT_OF_MEMORY, "round {n}");
        assert_eq!(ctx.get_error(), gl::NO_ERROR, "round {n}");
        let colour = [40 * n as u8, 255, 0, 255];
        size += 1;
        solid_texture_sized(&mut ctx, colour, size);
        let img = textured_frame(&mut ctx);
        assert_eq!(ctx.get_error(), gl::NO_ERROR, "round {n}: {:?}", ctx.last_backend_error());
        assert_color(&format!("round {n}"), probe(&img, 10, 10), colour, 0);
    }
    teardown(ctx, &log);
}

/// Draws `n` ≤ 256 small quads, each with its own modelview (so its own draw state and
/// uniform block) and colour, into one rendering: a 16×16 grid of 4-pixel cells, one quad
/// per cell, so a quad drawn with another's uniforms shows.
fn many_states(g: &mut dyn Gl, n: u32) {
    ortho_window(g, W, H);
    for i in 0..n {
        let (cx, cy) = ((i % 16) as f32 * 4.0, (i / 16) as f32 * 4.0);
        g.push_matrix();
        g.translate_f(cx, cy, 0.0);
        let [r, gr, b, a] = many_states_colour(i);
        g.color4ub(r, gr, b, a);
        window_quad(g, 1.0, 1.0, 3.0, 3.0);
        g.pop_matrix();
    }
}

fn many_states_colour(i: u32) -> [u8; 4] {
    [(i * 37 % 256) as u8, (i * 11 % 256) as u8, 255 - i as u8, 255]
}

/// 12 000 vertices of degenerate triangles outside the viewport: more than the initial
/// vertex ring holds, drawing nothing.
fn big_draw(g: &mut dyn Gl) {
    g.begin(gl::TRIANGLES);
    for _ in 0..12_000 {
        g.vertex2f(-100.0, -100.0);
    }
    g.end();
}

fn assert_many_states(what: &str, img: &image::RgbaImage, n: u32) {
    for i in 0..n {
        let (x, y) = ((i % 16) * 4 + 2, (i / 16) * 4 + 2);
        assert_color(&format!("{what}: quad {i}"), probe(img, x, y), many_states_colour(i), 0);
    }
}

#[test]
fn a_first_frame_that_outgrows_the_rings_renders_correctly() {
    // 256 distinct draw states overflow the initial uniform ring in the middle of one
    // rendering, and 12 000 vertices the vertex ring: both grow during the very first draw.
    let (mut ctx, log) = context();
    ctx.clear_color(0.0, 0.0, 0.0, 1.0);
    ctx.clear(gl::COLOR_BUFFER_BIT);
    many_states(&mut ctx, 256);
    big_draw(&mut ctx);
    let img = ffvk::snapshot(&mut ctx, W, H).expect("snapshot");
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    assert_many_states("first frame", &img, 256);
    teardown(ctx, &log);
}

#[test]
fn failed_allocations_during_the_first_draw_report_out_of_memory_and_recover() {
    // The first draw allocates only when it outgrows a ring (pipelines hold no allocator
    // memory): with `big`, the first failure lands on vertex-ring growth at the start of
    // recording; without, on uniform-ring growth in the middle of planning a rendering,
    // after the textured draw's texture transition was planned. Further failures land on
    // the first readback buffer.
    for big in [false, true] {
        for n in 1..=3u32 {
            let what = format!("{n} failure(s), big {big}");
            let (mut ctx, log) = context();
            let t = ctx.gen_textures(1)[0];
            ctx.bind_texture(gl::TEXTURE_2D, t);
            solid_texture(&mut ctx, [255, 255, 0, 255]);
            ctx.finish();
            faults(&ctx).fail_allocations.store(n, Ordering::SeqCst);
            ctx.clear_color(0.0, 0.0, 0.0, 1.0);
            ctx.clear(gl::COLOR_BUFFER_BIT);
            ortho_window(&mut ctx, W, H);
            ctx.enable(gl::TEXTURE_2D);
            window_quad(&mut ctx, 0.0, 0.0, 64.0, 64.0);
            ctx.disable(gl::TEXTURE_2D);
            if big {
                big_draw(&mut ctx);
            }
            many_states(&mut ctx, 256);
            for _ in 0..n {
                let _ = ffvk::snapshot(&mut ctx, W, H);
            }
            assert_eq!(faults(&ctx).fail_allocations.load(Ordering::SeqCst), 0, "{what}: all consumed");
            assert_eq!(ctx.get_error(), gl::OUT_OF_MEMORY, "{what}");
            assert_eq!(ctx.get_error(), gl::NO_ERROR, "{what}");
            let msg = ctx.last_backend_error().unwrap_or_default().to_string();
            assert!(msg.contains("injected"), "{what}: {msg}");

            // Recovered: the same frame again, then a textured one.
            ctx.clear(gl::COLOR_BUFFER_BIT);
            if big {
                big_draw(&mut ctx);
            }
            many_states(&mut ctx, 256);
            let img = ffvk::snapshot(&mut ctx, W, H).expect("snapshot");
            assert_eq!(ctx.get_error(), gl::NO_ERROR, "{what}: {:?}", ctx.last_backend_error());
            assert_many_states(&what, &img, 256);
            let img = textured_frame(&mut ctx);
            assert_color(&format!("{what}: texture"), probe(&img, 10, 10), [255, 255, 0, 255], 0);
            assert_eq!(ctx.get_error(), gl::NO_ERROR);
            teardown(ctx, &log);
        }
    }
}

// ---- (b) device lost -----------------------------------------------------------------

/// Runs `f` on its own thread and fails the test if it does not finish within `limit`
/// (a hang in teardown must fail, not block the suite). Returns what `f` returned.
fn within<T: Send + 'static>(limit: Duration, f: impl FnOnce() -> T + Send + 'static) -> T {
    let (tx, rx) = mpsc::channel();
    let handle = std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    match rx.recv_timeout(limit) {
        Ok(v) => {
            let _ = handle.join();
            v
        }
        // The sender was dropped without a value: `f` panicked; re-raise its panic.
        Err(mpsc::RecvTimeoutError::Disconnected) => match handle.join() {
            Err(p) => std::panic::resume_unwind(p),
            Ok(()) => unreachable!("sent nothing yet returned"),
        },
        Err(mpsc::RecvTimeoutError::Timeout) => panic!("did not finish within {limit:?} (hang)"),
    }
}

#[test]
fn device_lost_makes_calls_no_ops_and_teardown_does_not_hang() {
    // The context is not Send: it lives and dies on the watched thread.
    let started = std::time::Instant::now();
    let problems = within(Duration::from_secs(60), || {
        let (mut ctx, log) = context();
        let t = ctx.gen_textures(1)[0];
        ctx.bind_texture(gl::TEXTURE_2D, t);
        solid_texture(&mut ctx, [255, 0, 0, 255]);
        let img = textured_frame(&mut ctx);
        assert_color("before the loss", probe(&img, 10, 10), [255, 0, 0, 255], 0);
        // Leave a submitted frame in flight and one recording when the device is lost.
        window_quad(&mut ctx, 0.0, 0.0, 8.0, 8.0);
        ctx.flush();
        window_quad(&mut ctx, 0.0, 0.0, 8.0, 8.0);
        faults(&ctx).device_lost.store(true, Ordering::SeqCst);
        ctx.finish();
        assert_eq!(ctx.get_error(), gl::OUT_OF_MEMORY, "the loss is reported as OUT_OF_MEMORY");
        assert_eq!(ctx.get_error(), gl::NO_ERROR, "once");
        let msg = ctx.last_backend_error().unwrap_or_default().to_lowercase();
        assert!(msg.contains("device lost"), "last_backend_error names the loss: {msg}");

        // Everything afterwards is a no-op: no error, no panic, nothing submitted.
        let submits = ctx.backend().stats().submits;
        solid_texture(&mut ctx, [0, 255, 0, 255]);
        let _ = textured_frame(&mut ctx);
        ctx.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::RGB, 0, 0, 16, 16, 0);
        ctx.generate_mipmap(gl::TEXTURE_2D);
        ctx.delete_textures(&[t]);
        ctx.flush();
        ctx.finish();
        let px = ctx.read_pixels(0, 0, 4, 4, gl::RGBA, gl::UNSIGNED_BYTE);
        assert_eq!(px.len(), 4 * 4 * 4, "read_pixels still returns a buffer of the asked size");
        assert_eq!(ctx.get_error(), gl::NO_ERROR, "calls after the loss are silent no-ops");
        assert_eq!(ctx.backend().stats().submits, submits, "nothing is submitted after the loss");
        // teardown() panics on messages; here they are returned instead, so that a panic on
        // this thread is not confused with a hang. The liveness check is the same: only a
        // destroyed device makes the layer report leaked objects.
        let device = std::sync::Arc::downgrade(ctx.backend().device());
        drop(ctx);
        assert!(device.upgrade().is_none(), "the Vulkan device outlived its context after the loss");
        log.problems()
    });
    // Logged so that drift towards the limit is visible in CI logs.
    println!("device lost: loss, no-op calls and teardown took {:.2} s (limit 60 s)", started.elapsed().as_secs_f64());
    let text: Vec<String> = problems.iter().map(|m| format!("[{}] {}", m.id_name, m.text)).collect();
    assert!(problems.is_empty(), "validation after a device loss:\n{}", text.join("\n"));
}

// ---- (c), (d) missing layer and driver, in child processes ------------------------------

const CHILD_VAR: &str = "FFVK_FAULTS_CHILD";
const CHILD_OK: &str = "FFVK-CHILD-OK";

/// Which child role this process plays, if any.
fn child_role() -> Option<String> {
    std::env::var(CHILD_VAR).ok()
}

/// Re-runs this binary on `test` in child mode `role` with `env` changes; asserts the child
/// passed and printed its marker.
fn run_child(test: &str, role: &str, env: &[(&str, Option<&str>)]) {
    let exe = std::env::current_exe().expect("test binary path");
    let mut cmd = Command::new(exe);
    cmd.args([test, "--exact", "--nocapture", "--test-threads=1"]).env(CHILD_VAR, role);
    for (k, v) in env {
        match v {
            Some(v) => cmd.env(k, v),
            None => cmd.env_remove(k),
        };
    }
    let out = cmd.output().expect("spawn the child test process");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success() && stdout.contains(CHILD_OK),
        "child {role} failed ({}):\n--- stdout ---\n{stdout}\n--- stderr ---\n{stderr}",
        out.status
    );
    println!("child {role}: {}", stdout.lines().find(|l| l.contains(CHILD_OK)).unwrap_or_default());
}

#[test]
fn missing_validation_layer_is_a_clear_error() {
    if child_role().as_deref() == Some("no-layer") {
        let r = ffvk_vk::Instance::new(&ffvk_vk::InstanceOptions { validation: true, extensions: vec![] });
        match r {
            Err(e @ ffvk_vk::VkError::NoValidationLayer) => {
                let msg = e.to_string();
                assert!(msg.contains("vulkan-validationlayers"), "names the package: {msg}");
                println!("{CHILD_OK}: {msg}");
            }
            Err(e) => panic!("expected NoValidationLayer, got {e:?}"),
            Ok(_) => panic!("an instance with validation was created although no layer can be found"),
        }
        return;
    }
    let empty = std::env::temp_dir().join(format!("ffvk-no-layers-{}", std::process::id()));
    std::fs::create_dir_all(&empty).expect("temp dir");
    let dir = empty.to_string_lossy().into_owned();
    run_child(
        "missing_validation_layer_is_a_clear_error",
        "no-layer",
        &[
            // VK_LAYER_PATH replaces the explicit-layer search path; the loader's own
            // filter hides any layer found some other way.
            ("VK_LAYER_PATH", Some(&dir)),
            ("VK_ADD_LAYER_PATH", None),
            ("VK_LOADER_LAYERS_DISABLE", Some("*")),
            ("VK_INSTANCE_LAYERS", None),
        ],
    );
    let _ = std::fs::remove_dir(&empty);
}

#[test]
fn missing_vulkan_driver_is_a_clear_error() {
    if child_role().as_deref() == Some("no-driver") {
        for validation in [false, true] {
            let mut opts = ffvk::Options::new(W, H);
            opts.validation = validation;
            match ffvk::create(&opts) {
                Err(e @ ffvk::Error::Vulkan(ffvk_vk::VkError::NoDevice(_) | ffvk_vk::VkError::NoLoader(_))) => {
                    let msg = e.to_string();
                    assert!(msg.contains("mesa-vulkan-drivers"), "names the package: {msg}");
                    println!("{CHILD_OK} (validation {validation}): {msg}");
                }
                Err(e) => panic!("validation {validation}: expected NoDevice or NoLoader, got {e:?}"),
                Ok(_) => panic!("validation {validation}: a context was created without a driver"),
            }
        }
        return;
    }
    run_child(
        "missing_vulkan_driver_is_a_clear_error",
        "no-driver",
        &[
            ("VK_ICD_FILENAMES", Some("/nonexistent.json")),
            ("VK_DRIVER_FILES", Some("/nonexistent.json")),
            ("VK_ADD_DRIVER_FILES", None),
        ],
    );
}

// ---- (e) shader compile failures -----------------------------------------------------

#[test]
fn a_glsl_compile_error_names_file_line_and_defines() {
    let compiler = ffvk_shadergen::ShaderCompiler::new().expect("shaderc");
    let mut defines = ffvk_shadergen::ShaderKey::default().defines();
    // A define that breaks an `#if` expression in ff.frag.
    for (k, v) in &mut defines {
        if k == "ALPHA_FUNC" {
            *v = "1 +".into();
        }
    }
    // The unbroken defines compile: the failure below is the bad define's.
    let good = ffvk_shadergen::ShaderKey::default().defines();
    compiler.compile("ff.frag", ffvk_shadergen::Stage::Fragment, &good).expect("default key compiles");
    match compiler.compile("ff.frag", ffvk_shadergen::Stage::Fragment, &defines) {
        Err(e @ ffvk_shadergen::ShaderError::Compile { .. }) => {
            let ffvk_shadergen::ShaderError::Compile { file, line, defines, .. } = &e else { unreachable!() };
            assert_eq!(file, "ff.frag");
            assert!(*line > 0, "a line number: {e}");
            assert!(defines.contains("#define ALPHA_FUNC 1 +"), "the defines are attached: {defines}");
            println!("{e}");
        }
        other => panic!("expected ShaderError::Compile, got {other:?}"),
    }
}

#[test]
fn a_shader_that_fails_at_draw_time_is_out_of_memory_and_other_draws_still_work() {
    if child_role().as_deref() == Some("bad-glsl") {
        let (mut ctx, log) = context();
        let t = ctx.gen_textures(1)[0];
        ctx.bind_texture(gl::TEXTURE_2D, t);
        solid_texture(&mut ctx, [255, 0, 0, 255]);
        ctx.clear_color(0.0, 0.0, 0.0, 1.0);
        ctx.clear(gl::COLOR_BUFFER_BIT);
        ortho_window(&mut ctx, W, H);
        // A textured draw whose program compiles, then one with the alpha test, whose
        // program does not: the failure comes after the first draw's texture was planned.
        ctx.enable(gl::TEXTURE_2D);
        window_quad(&mut ctx, 0.0, 0.0, 32.0, 64.0);
        ctx.enable(gl::ALPHA_TEST);
        ctx.alpha_func(gl::GREATER, 0.5);
        window_quad(&mut ctx, 32.0, 0.0, 64.0, 64.0);
        ctx.finish();
        assert_eq!(ctx.get_error(), gl::OUT_OF_MEMORY);
        let msg = ctx.last_backend_error().unwrap_or_default().to_string();
        assert!(msg.contains("GLSL compile error in ff.frag:"), "{msg}");
        // Programs that compile keep working, with the same texture.
        ctx.disable(gl::ALPHA_TEST);
        let img = textured_frame(&mut ctx);
        assert_eq!(ctx.get_error(), gl::NO_ERROR, "{:?}", ctx.last_backend_error());
        assert_color("texture", probe(&img, 10, 10), [255, 0, 0, 255], 0);
        assert_color("plain", probe(&img, 50, 50), [0, 0, 255, 255], 0);
        teardown(ctx, &log);
        println!("{CHILD_OK}: {msg}");
        return;
    }
    // ff.frag with a syntax error only where the alpha test is compiled in.
    let dir = std::env::temp_dir().join(format!("ffvk-bad-glsl-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let frag = ffvk_shadergen::source("ff.frag").expect("ff.frag");
    let broken = frag.replacen("void main() {", "void main() {\n#if ALPHA_FUNC != 0\n    this is not glsl;\n#endif", 1);
    assert_ne!(broken, frag, "ff.frag has a main to break");
    std::fs::write(dir.join("ff.frag"), broken).expect("write ff.frag");
    run_child(
        "a_shader_that_fails_at_draw_time_is_out_of_memory_and_other_draws_still_work",
        "bad-glsl",
        &[("FFVK_GLSL_DIR", Some(&dir.to_string_lossy()))],
    );
    let _ = std::fs::remove_dir_all(&dir);
}
