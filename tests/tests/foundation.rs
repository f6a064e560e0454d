//! Foundation: the validation messenger catches a deliberate error, synchronization
//! validation reports a deliberate hazard; the first scene
//! (clear, depth test, colour-interpolated triangle and quad under gluPerspective and
//! gluLookAt) matches real GL.

use std::sync::Arc;

use ffvk::{gl, Gl};
use ffvk_tests::*;
use ffvk_vk::{
    vk, Buffer, Device, DeviceChoice, Frames, Image, ImageDesc, Instance, InstanceOptions, Range, Sampler, SamplerDesc,
    SubmitSync, Usage,
};

#[test]
fn messenger_catches_a_deliberate_validation_error() {
    init_env();
    let instance = Instance::new(&InstanceOptions { validation: true, extensions: vec![] }).expect("validation layer");
    let log = instance.messages();
    let device = Device::new(Arc::new(instance), &DeviceChoice::Lavapipe).expect("lavapipe");
    // mipLodBias above maxSamplerLodBias (16 on lavapipe) violates VUID-VkSamplerCreateInfo-mipLodBias-01069.
    let desc = SamplerDesc {
        mag: vk::Filter::LINEAR,
        min: vk::Filter::LINEAR,
        mipmap: vk::SamplerMipmapMode::NEAREST,
        address: [vk::SamplerAddressMode::REPEAT; 3],
        lod_bias: 100.0f32.to_bits(),
        min_lod: 0f32.to_bits(),
        max_lod: 0f32.to_bits(),
        border: None,
        non_seamless: false,
    };
    let s = Sampler::new(&device, &desc);
    drop(s);
    drop(device);
    let msgs = log.take();
    assert!(
        msgs.iter().any(|m| m.id_name.contains("VUID-VkSamplerCreateInfo-mipLodBias-01069")),
        "expected the mipLodBias VUID, got {msgs:?}"
    );
}

/// Proves synchronization validation is on (not only core validation): two copies into one
/// image region with no barrier between them are a write-after-write hazard, which only
/// the synchronization checks report (as SYNC-HAZARD-WRITE-AFTER-WRITE). The copies go
/// through ffvk-vk's public `Recorder`, whose transfer commands leave barriers to the
/// caller; the first write's barrier (UNDEFINED → TRANSFER_DST) is issued, the second
/// deliberately is not.
#[test]
fn synchronization_validation_reports_a_write_after_write_hazard() {
    init_env();
    let instance = Instance::new(&InstanceOptions { validation: true, extensions: vec![] }).expect("validation layer");
    let log = instance.messages();
    let device = Device::new(Arc::new(instance), &DeviceChoice::Lavapipe).expect("lavapipe");
    let desc = ImageDesc {
        format: vk::Format::R8G8B8A8_UNORM,
        width: 16,
        height: 16,
        levels: 1,
        layers: 1,
        cube: false,
        usage: vk::ImageUsageFlags::TRANSFER_DST | vk::ImageUsageFlags::SAMPLED,
    };
    let mut image = Image::new(&device, "hazard target", desc).expect("image");
    let staging =
        Buffer::new(&device, "hazard source", 16 * 16 * 4, vk::BufferUsageFlags::TRANSFER_SRC, true).expect("buffer");
    let mut frames = Frames::new(&device, 1).expect("frames");
    {
        let rec = frames.recorder().expect("recorder");
        let mut barriers = Vec::new();
        image.transition(Range::one(0, 0), Usage::TransferDst, &mut barriers);
        rec.barriers(&barriers);
        rec.copy_buffer_to_image(&staging, 0, &image, 0, 0, (0, 0), (16, 16));
        // No barrier: the second write races the first.
        rec.copy_buffer_to_image(&staging, 0, &image, 0, 0, (0, 0), (16, 16));
    }
    frames.submit(SubmitSync::default()).expect("submit");
    frames.finish().expect("finish");
    drop(frames);
    drop(staging);
    drop(image);
    drop(device);
    let msgs = log.take();
    let all: Vec<String> = msgs.iter().map(|m| format!("[{}] {}", m.id_name, m.text)).collect();
    assert!(
        msgs.iter().any(|m| m.id_name.starts_with("SYNC-HAZARD-WRITE-AFTER-WRITE")),
        "synchronization validation did not report the write-after-write hazard; the log had:\n{}",
        all.join("\n")
    );
    // Only the hazard: no leak or other message rides along.
    let others: Vec<&String> = all.iter().filter(|m| !m.starts_with("[SYNC-HAZARD-WRITE-AFTER-WRITE")).collect();
    assert!(others.iter().all(|m| !m.contains("VUID") && !m.contains("ObjectTracker")), "{others:?}");
}

#[test]
fn messenger_sees_application_messages_and_a_clean_run_is_clean() {
    init_env();
    let instance = Instance::new(&InstanceOptions { validation: true, extensions: vec![] }).expect("validation layer");
    let log = instance.messages();
    instance.debug_message("hello from ffvk");
    assert_eq!(log.problems().len(), 1);
    log.take();
    let device = Device::new(Arc::new(instance), &DeviceChoice::Lavapipe).expect("lavapipe");
    drop(device);
    assert_clean(&log);
}

/// The first scene of the brief, written once.
pub fn first_scene(g: &mut dyn Gl) {
    first_scene_with(g, true);
}

/// The first scene, with or without the depth test.
fn first_scene_with(g: &mut dyn Gl, depth_test: bool) {
    g.clear_color(0.1, 0.2, 0.3, 1.0);
    g.clear_depth(1.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    if depth_test {
        g.enable(gl::DEPTH_TEST);
    }
    g.depth_func(gl::LESS);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.glu_perspective(60.0, 4.0 / 3.0, 0.5, 20.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.glu_look_at(0.5, 1.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    // A triangle crossing a quad in depth, drawn first: only the depth test keeps its
    // near part in front of the quad drawn after it.
    g.begin(gl::TRIANGLES);
    g.color3f(1.0, 0.0, 0.0);
    g.vertex3f(-1.0, -0.8, -2.0);
    g.color3f(0.0, 1.0, 0.0);
    g.vertex3f(1.2, -0.5, 0.5);
    g.color3f(0.0, 0.0, 1.0);
    g.vertex3f(0.0, 1.0, 0.0);
    g.end();
    g.begin(gl::QUADS);
    g.color3f(1.0, 1.0, 0.0);
    g.vertex3f(-1.5, -1.0, -1.0);
    g.color3f(0.0, 1.0, 1.0);
    g.vertex3f(1.5, -1.0, -1.0);
    g.color3f(1.0, 0.0, 1.0);
    g.vertex3f(1.5, 1.2, -1.0);
    g.color3f(1.0, 1.0, 1.0);
    g.vertex3f(-1.5, 1.2, -1.0);
    g.end();
}

#[test]
fn first_scene_matches_real_gl() {
    // Control: the same scene without the depth test, so the triangle is drawn whole
    // over the quad instead of crossing it.
    let no_depth = |g: &mut dyn Gl| first_scene_with(g, false);
    let (ours, _) = judge("first_scene", 160, 120, Tolerance::DEFAULT, &first_scene, &no_depth);
    // Background untouched in a corner.
    assert_color("clear colour", probe(&ours, 1, 1), [26, 51, 77, 255], 1);
}

/// The panic message of `f`, which must panic.
fn panic_text(f: impl FnOnce() + std::panic::UnwindSafe) -> String {
    let e = std::panic::catch_unwind(f).expect_err("judge() accepted a scene it must reject");
    e.downcast_ref::<String>().cloned().or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string())).unwrap_or_default()
}

/// A small scene: a quad in `rgb` over a dark clear.
fn quad_scene(g: &mut dyn Gl, rgb: [f32; 3]) {
    g.clear_color(0.1, 0.1, 0.1, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.color3f(rgb[0], rgb[1], rgb[2]);
    g.begin(gl::QUADS);
    for (x, y) in [(-0.5f32, -0.5f32), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)] {
        g.vertex2f(x, y);
    }
    g.end();
}

/// judge() proves it can fail: a control that does not change the image, a scene that
/// draws nothing, and a scene that raises a GL error are each rejected.
#[test]
fn judge_rejects_weak_controls_empty_scenes_and_gl_errors() {
    let red = |g: &mut dyn Gl| quad_scene(g, [1.0, 0.0, 0.0]);
    let nearly_red = |g: &mut dyn Gl| quad_scene(g, [1.0, 0.01, 0.0]);
    let green = |g: &mut dyn Gl| quad_scene(g, [0.0, 1.0, 0.0]);
    let t = Tolerance::DEFAULT;
    let msg = panic_text(|| {
        judge("harness_weak_control", 32, 32, t, &red, &nearly_red);
    });
    assert!(msg.contains("negative control"), "{msg}");
    let only_clear = |g: &mut dyn Gl| {
        g.clear_color(0.1, 0.1, 0.1, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
    };
    let msg = panic_text(|| {
        judge("harness_clear_only", 32, 32, t, &only_clear, &green);
    });
    assert!(msg.contains("clear-only"), "{msg}");
    let with_error = |g: &mut dyn Gl| {
        quad_scene(g, [1.0, 0.0, 0.0]);
        g.enable(0x1234);
    };
    let msg = panic_text(|| {
        judge("harness_gl_error", 32, 32, t, &with_error, &green);
    });
    assert!(msg.contains("glGetError"), "{msg}");
    // The same error, when the caller states it, is what the scene must raise.
    judge_expecting("harness_expected_error", 32, 32, t, gl::INVALID_ENUM, &with_error, &|g| {
        quad_scene(g, [0.0, 1.0, 0.0]);
        g.enable(0x1234);
    });
    // And a sound scene with a real control passes.
    judge("harness_sound", 32, 32, t, &red, &green);
}

#[test]
fn init_env_pins_the_layer_settings_and_drops_muting_variables() {
    for v in ["VK_LOADER_LAYERS_DISABLE", "VK_KHRONOS_VALIDATION_DISABLES", "VK_KHRONOS_VALIDATION_MESSAGE_ID_FILTER"] {
        assert!(muting_variable(v), "{v}");
    }
    for v in ["VK_LAYER_SETTINGS_PATH", "VK_ICD_FILENAMES", "XDG_RUNTIME_DIR"] {
        assert!(!muting_variable(v), "{v}");
    }
    init_env();
    assert_eq!(std::env::var_os("VK_LAYER_SETTINGS_PATH"), Some(layer_settings_path().into_os_string()));
    assert!(layer_settings_path().is_file());
    let left: Vec<String> =
        std::env::vars_os().filter_map(|(k, _)| k.into_string().ok()).filter(|k| muting_variable(k)).collect();
    assert!(left.is_empty(), "{left:?}");
}
