//! `cargo xtask <command>`: the project's entry points.
//!
//! - `setup`: installs the Debian packages ffvk needs (apt-get when root on Debian/Ubuntu;
//!   elsewhere prints the exact command).
//! - `demo [ARGS]`: setup, then runs `cm_demo` headless and writes `out/cm_demo.png`.
//! - `test [ARGS]`: setup, then the whole test suite under the validation layer; without
//!   ARGS also `downstream`.
//! - `downstream`: builds `tests/downstream` (a user's crate depending on ffvk by path and
//!   version) outside this repository and its `.cargo/config.toml`, with the environment
//!   cargo gave this process cleaned, and runs it: one frame headless, one in a window
//!   under Xvfb. Prints its build time and its times to first frame.
//! - `lint`: `cargo fmt --check` and `cargo clippy --all-targets -- -D warnings`.
//!
//! Dependency-free on purpose: it must build on a machine that has only Rust.

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

/// Debian packages: Vulkan (lavapipe, loader, validation layer), shaderc/glslang for
/// run-time GLSL, Mesa EGL/GL/GLU for the real-GL reference, Xvfb for window tests,
/// apitrace and a C compiler for trace tests, mesa-utils and xauth for the libGL tests.
const PACKAGES: &[&str] = &[
    "mesa-vulkan-drivers",
    "libvulkan1",
    "libvulkan-dev",
    "vulkan-validationlayers",
    "vulkan-tools",
    "libshaderc-dev",
    "glslang-dev",
    "spirv-tools",
    "libegl1",
    "libegl-mesa0",
    "libegl-dev",
    "libgl-dev",
    "libgl1-mesa-dri",
    "libglu1-mesa",
    "libglu1-mesa-dev",
    "xvfb",
    "apitrace",
    "gcc",
    "libc6-dev",
    "assimp-testmodels",
    // ffvk-libgl's tests: xvfb-run needs xauth (only recommended by xvfb); glxgears runs on
    // ffvk's libGL; the GLX test programs include X11 headers.
    "xauth",
    "mesa-utils",
    "libx11-dev",
];

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").canonicalize().unwrap_or_else(|_| PathBuf::from("."))
}

fn missing_packages() -> Vec<&'static str> {
    PACKAGES
        .iter()
        .copied()
        .filter(|p| {
            let out = Command::new("dpkg-query").args(["-W", "-f=${Status}", p]).output();
            !matches!(out, Ok(o) if String::from_utf8_lossy(&o.stdout).contains("install ok installed"))
        })
        .collect()
}

fn is_root() -> bool {
    Command::new("id").arg("-u").output().map(|o| String::from_utf8_lossy(&o.stdout).trim() == "0").unwrap_or(false)
}

fn setup() -> Result<(), String> {
    if Command::new("dpkg-query").arg("--version").output().is_err() {
        eprintln!("xtask: not a Debian/Ubuntu system; install the equivalents of: {}", PACKAGES.join(" "));
        return Ok(());
    }
    let missing = missing_packages();
    if missing.is_empty() {
        return Ok(());
    }
    let cmd = format!("apt-get update && apt-get install -y {}", missing.join(" "));
    if !is_root() {
        return Err(format!("missing system packages; run as root:\n  {cmd}"));
    }
    eprintln!("xtask: installing {}", missing.join(" "));
    let status = Command::new("sh")
        .arg("-c")
        .arg(format!(
            "apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq {}",
            missing.join(" ")
        ))
        .status()
        .map_err(|e| e.to_string())?;
    if !status.success() {
        return Err(format!("package installation failed; try:\n  {cmd}"));
    }
    Ok(())
}

/// Environment every GPU-touching command gets.
fn vulkan_env(cmd: &mut Command) {
    let root = root();
    let xdg = std::env::temp_dir().join("ffvk-xdg");
    let _ = std::fs::create_dir_all(&xdg);
    cmd.env("VK_LAYER_SETTINGS_PATH", root.join("tools/vk_layer_settings.txt"));
    if std::env::var_os("XDG_RUNTIME_DIR").is_none() {
        cmd.env("XDG_RUNTIME_DIR", xdg);
    }
    cmd.current_dir(root);
}

fn run(mut cmd: Command) -> Result<(), String> {
    eprintln!("xtask: {cmd:?}");
    let s = cmd.status().map_err(|e| e.to_string())?;
    if s.success() {
        Ok(())
    } else {
        Err(format!("command failed: {s}"))
    }
}

/// Variables that `.cargo/config.toml` or the calling cargo set and a user's build would
/// not have.
const NOT_A_USERS_ENV: &[&str] = &[
    "SHADERC_LIB_DIR",
    "VK_LAYER_SETTINGS_PATH",
    "RUSTFLAGS",
    "CARGO_ENCODED_RUSTFLAGS",
    "CARGO_TARGET_DIR",
    "CARGO_BUILD_TARGET_DIR",
    "CARGO_MANIFEST_DIR",
    "CARGO_MANIFEST_PATH",
    "CARGO_PKG_NAME",
    "CARGO_PRIMARY_PACKAGE",
];

fn clean_env(cmd: &mut Command) {
    for v in NOT_A_USERS_ENV {
        cmd.env_remove(v);
    }
}

fn downstream() -> Result<(), String> {
    let root = root();
    // Outside the repository, so no `.cargo/config.toml` of ours applies.
    let dir = std::env::temp_dir().join(format!("ffvk-downstream-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("src")).map_err(|e| e.to_string())?;
    let src = root.join("tests/downstream");
    let manifest = std::fs::read_to_string(src.join("Cargo.toml")).map_err(|e| e.to_string())?;
    let ffvk = root.join("crates/ffvk");
    let manifest = manifest.replace("\"../../crates/ffvk\"", &format!("{:?}", ffvk.display().to_string()));
    std::fs::write(dir.join("Cargo.toml"), manifest).map_err(|e| e.to_string())?;
    std::fs::copy(src.join("src/main.rs"), dir.join("src/main.rs")).map_err(|e| e.to_string())?;
    // The workspace's lock seeds the resolution: the same versions, no new downloads.
    std::fs::copy(root.join("Cargo.lock"), dir.join("Cargo.lock")).map_err(|e| e.to_string())?;
    // A target directory of its own that persists between runs (under ours, ignored by git).
    let target = root.join("target/downstream");
    let mut build = cargo();
    build.args(["build", "--quiet"]).current_dir(&dir);
    clean_env(&mut build);
    build.env("CARGO_TARGET_DIR", &target);
    let started = std::time::Instant::now();
    let built = run(build);
    eprintln!("xtask: downstream crate built in {:.1} s", started.elapsed().as_secs_f32());
    let _ = std::fs::remove_dir_all(&dir);
    built?;
    let exe = target.join("debug/ffvk-downstream");
    let xvfb = Command::new("xvfb-run").arg("--help").output().is_ok();
    let mut cmd = if xvfb {
        let mut c = Command::new("xvfb-run");
        c.args(["-a", "-s", "-screen 0 640x480x24"]).arg(&exe);
        c
    } else if std::env::var_os("CI").is_some() {
        return Err("CI: xvfb-run (package xvfb) is missing: the downstream window frame cannot run".into());
    } else {
        eprintln!("xtask: NOTE: no xvfb-run: downstream window frame skipped");
        let mut c = Command::new(&exe);
        c.env_remove("DISPLAY");
        c
    };
    clean_env(&mut cmd);
    cmd.env_remove("WAYLAND_DISPLAY");
    if std::env::var_os("XDG_RUNTIME_DIR").is_none() {
        let xdg = std::env::temp_dir().join("ffvk-xdg");
        let _ = std::fs::create_dir_all(&xdg);
        cmd.env("XDG_RUNTIME_DIR", xdg);
    }
    run(cmd)
}

fn cargo() -> Command {
    Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (cmd, rest) = args.split_first().map(|(c, r)| (c.as_str(), r.to_vec())).unwrap_or(("help", vec![]));
    let result = match cmd {
        "setup" => setup(),
        "test" => setup().and_then(|_| {
            let mut c = cargo();
            c.args(["test", "--workspace", "--no-fail-fast"]).args(&rest);
            vulkan_env(&mut c);
            let suite = run(c);
            // The downstream crate runs even when the suite failed (it says something else).
            let user = if rest.is_empty() { downstream() } else { Ok(()) };
            suite.and(user)
        }),
        "downstream" => setup().and_then(|_| downstream()),
        "demo" => setup().and_then(|_| {
            let _ = std::fs::create_dir_all(root().join("out"));
            let mut c = cargo();
            c.args(["run", "--release", "-p", "cm_demo", "--", "--headless", "--size", "800x600", "--frames", "3"]);
            if rest.is_empty() {
                c.args(["--screenshot", "out/cm_demo.png"]);
            } else {
                c.args(&rest);
            }
            vulkan_env(&mut c);
            run(c)
        }),
        "lint" => {
            let mut f = cargo();
            f.args(["fmt", "--all", "--", "--check"]);
            let mut c = cargo();
            c.args(["clippy", "--workspace", "--all-targets", "--", "-D", "warnings"]);
            vulkan_env(&mut c);
            run(f).and_then(|_| run(c))
        }
        _ => {
            eprintln!("usage: cargo xtask <setup|demo|test|downstream|lint> [args]");
            return ExitCode::from(2);
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}
