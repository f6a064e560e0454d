//! A build on a machine without Debian's shaderc/glslang/SPIRV-Tools archives stops with the
//! one line naming the packages — no panic, no attempt to build shaderc from source.
//!
//! Builds this crate with `SHADERC_LIB_DIR` pointing at an empty directory, into a target
//! directory of its own (so the test's own build is not locked or disturbed).

use std::process::Command;

#[test]
fn missing_archives_name_the_debian_packages() {
    let tmp = std::env::temp_dir().join(format!("ffvk-shaderc-missing-{}", std::process::id()));
    let empty = tmp.join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let out = Command::new(env!("CARGO"))
        .args(["build", "--offline", "--quiet", "-p", "ffvk-shaderc", "--manifest-path"])
        .arg(concat!(env!("CARGO_MANIFEST_DIR"), "/Cargo.toml"))
        .env("SHADERC_LIB_DIR", &empty)
        .env("CARGO_TARGET_DIR", tmp.join("target"))
        .env_remove("RUSTFLAGS")
        .output()
        .expect("cargo runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    let _ = std::fs::remove_dir_all(&tmp);
    assert!(!out.status.success(), "the build must fail without the archives:\n{stderr}");
    assert!(
        stderr.contains("install the Debian packages libshaderc-dev glslang-dev spirv-tools"),
        "the error names every package:\n{stderr}"
    );
    assert!(!stderr.contains("panicked") && !stderr.contains("cmake"), "no panic, no cmake:\n{stderr}");
}
