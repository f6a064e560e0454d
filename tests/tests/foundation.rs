//! Foundation: the validation messenger catches a deliberate error; the first scene
//! (clear, depth test, colour-interpolated triangle and quad under gluPerspective and
//! gluLookAt) matches real GL.

use std::sync::Arc;

use ffvk::{gl, Gl};
use ffvk_tests::*;
use ffvk_vk::{vk, Device, DeviceChoice, Instance, InstanceOptions, Sampler, SamplerDesc};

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
    g.clear_color(0.1, 0.2, 0.3, 1.0);
    g.clear_depth(1.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    g.enable(gl::DEPTH_TEST);
    g.depth_func(gl::LESS);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.glu_perspective(60.0, 4.0 / 3.0, 0.5, 20.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.glu_look_at(0.5, 1.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    // A quad behind, then a triangle crossing it in depth.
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
    g.begin(gl::TRIANGLES);
    g.color3f(1.0, 0.0, 0.0);
    g.vertex3f(-1.0, -0.8, -2.0);
    g.color3f(0.0, 1.0, 0.0);
    g.vertex3f(1.2, -0.5, 0.5);
    g.color3f(0.0, 0.0, 1.0);
    g.vertex3f(0.0, 1.0, 0.0);
    g.end();
}

#[test]
fn first_scene_matches_real_gl() {
    let (ours, _) = judge("first_scene", 160, 120, Tolerance::DEFAULT, &first_scene);
    // Background untouched in a corner.
    assert_color("clear colour", probe(&ours, 1, 1), [26, 51, 77, 255], 1);
}
