//! Without the validation layer: a debug build's default context runs unvalidated after
//! one warning; `FFVK_VALIDATION=1` and [`ffvk::Options::validated`] (what tests use)
//! fail with the install hint, in `Display` and in `Debug` form (what `main`'s `?` prints).
//!
//! The layer is hidden in a child process (re-running this binary), as tests/tests/faults.rs
//! does.

use std::process::Command;

use ffvk::{gl, ContextExt, Gl};

const ROLE: &str = "FFVK_FALLBACK_CHILD";
const WARNING: &str = "VK_LAYER_KHRONOS_validation is not installed (Debian package vulkan-validationlayers)";

fn child(role: &str, env: &[(&str, &str)]) -> String {
    let empty = std::env::temp_dir().join(format!("ffvk-no-layers-{}-{role}", std::process::id()));
    std::fs::create_dir_all(&empty).unwrap();
    let mut cmd = Command::new(std::env::current_exe().unwrap());
    cmd.args(["hidden_layer", "--exact", "--nocapture", "--test-threads=1"])
        .env(ROLE, role)
        // VK_LAYER_PATH replaces the explicit-layer search path; the filter hides the rest.
        .env("VK_LAYER_PATH", &empty)
        .env("VK_LOADER_LAYERS_DISABLE", "*")
        .env_remove("VK_ADD_LAYER_PATH")
        .env_remove("VK_INSTANCE_LAYERS")
        .env_remove("FFVK_VALIDATION");
    for (k, v) in env {
        cmd.env(k, v);
    }
    let out = cmd.output().unwrap();
    let _ = std::fs::remove_dir(&empty);
    let text = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "child {role} failed:\n{text}");
    assert!(text.contains(&format!("child {role} ok")), "child {role} did not run:\n{text}");
    text
}

#[test]
fn hidden_layer() {
    match std::env::var(ROLE).as_deref() {
        Ok("default") => {
            // Two contexts, one warning; both draw.
            for _ in 0..2 {
                let mut ctx = ffvk::Context::headless(8, 8).expect("context without the layer");
                assert!(!ctx.backend().device().instance().validation());
                ctx.clear_color(1.0, 0.0, 0.0, 1.0);
                ctx.clear(gl::COLOR_BUFFER_BIT);
                assert_eq!(ffvk::snapshot(&mut ctx, 8, 8).unwrap().get_pixel(0, 0).0, [255, 0, 0, 255]);
            }
            println!("child default ok");
        }
        Ok("required") => {
            for opts in [ffvk::Options::new(8, 8), ffvk::Options::validated(8, 8)] {
                let e = ffvk::create(&opts).err().expect("no context without the layer when it is required");
                assert!(e.to_string().contains("vulkan-validationlayers"), "{e}");
                let debug = format!("{e:?}");
                assert!(debug.contains("NoValidationLayer") && debug.contains("vulkan-validationlayers"), "{debug}");
            }
            println!("child required ok");
        }
        Ok(r) => panic!("unknown role {r}"),
        Err(_) => {
            let text = child("default", &[]);
            let warnings = text.matches(WARNING).count();
            assert_eq!(warnings, usize::from(cfg!(debug_assertions)), "one warning in debug builds:\n{text}");
            child("required", &[("FFVK_VALIDATION", "1")]);
        }
    }
}
