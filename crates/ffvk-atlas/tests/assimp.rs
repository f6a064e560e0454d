//! Real and deliberately malformed meshes from Debian's `assimp-testmodels`
//! (`apt-get install -y assimp-testmodels`).  When they are absent the tests
//! FAIL if the environment has `CI` set (CI installs them) and are skipped
//! with a loud note on stderr otherwise.

mod common;

use ffvk_atlas::{generate, io, mesh::Mesh, metrics::score, Options};
use std::path::{Path, PathBuf};
use std::process::Command;

const ROOT: &str = "/usr/share/assimp/models";

const REAL: &[&str] = &[
    "OBJ/WusonOBJ.obj",
    "OBJ/box.obj",
    "OBJ/box_UTF16BE.obj",
    "OBJ/box_longline.obj",
    "OBJ/concave_polygon.obj",
    "OBJ/cube_usemtl.obj",
    "OBJ/regr01.obj",
    "OBJ/spider.obj",
    "OFF/Cube.off",
    "PLY/cube_binary.ply",
    "PLY/Wuson.ply",
    "STL/3DSMaxExport.STL",
    "STL/Spider_binary.stl",
    "STL/sphereWithHole.stl",
    "STL/triangle_with_two_solids.stl",
];

const MALFORMED: &[&str] = &[
    "invalid/OutOfMemory.off",
    "invalid/empty.obj",
    "invalid/empty.off",
    "invalid/empty.ply",
    "invalid/malformed.obj",
    "invalid/malformed2.obj",
    "OFF/invalid.off",
    "PLY/issue623.ply",
    "PLY/points.ply",
    "PLY/pond.0.ply",
    "OBJ/point_cloud.obj",
    "OBJ/testline.obj",
    "OBJ/number_formats.obj",
];

/// Whether this is a CI run, where the models must be installed.
fn under_ci() -> bool {
    std::env::var_os("CI").is_some_and(|v| !v.is_empty() && v != "0" && v != "false")
}

fn available() -> bool {
    let ok = Path::new(ROOT).join("OBJ/box.obj").exists();
    if !ok {
        assert!(!under_ci(), "CI is set, so {ROOT} must exist (apt-get install -y assimp-testmodels)");
        // Past the harness's capture, so the skip shows in logs.
        eprintln!("note: SKIPPING assimp tests (not under CI): {ROOT} missing (apt-get install -y assimp-testmodels)");
    }
    ok
}

#[test]
fn real_meshes_get_valid_atlases() {
    if !available() {
        return;
    }
    for rel in REAL {
        let raw = io::read_mesh(&Path::new(ROOT).join(rel)).unwrap_or_else(|e| panic!("{rel}: {e}"));
        let mesh = Mesh::new(&raw).unwrap_or_else(|e| panic!("{rel}: {e}"));
        let atlas = generate(&mesh, &Options { resolution: 256, ..Options::default() })
            .unwrap_or_else(|e| panic!("{rel}: {e}"));
        let m = score(&mesh.positions, &mesh.triangles, &atlas.corner_uv, 256).unwrap();
        common::assert_valid(&m, rel);
        assert!(m.stretch_l2 < 1.05, "{rel}: {m:?}");
    }
}

#[test]
fn malformed_meshes_fail_cleanly() {
    if !available() {
        return;
    }
    for rel in MALFORMED {
        let r = io::read_mesh(&Path::new(ROOT).join(rel)).and_then(|raw| Mesh::new(&raw));
        assert!(r.is_err(), "{rel} should be rejected");
    }
}

#[test]
fn cli_writes_obj_report_layout_and_scores_it() {
    if !available() {
        return;
    }
    let bin = env!("CARGO_BIN_EXE_ffvk-atlas");
    let dir = std::env::temp_dir().join(format!("ffvk-atlas-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("tmp dir");
    let out = dir.join("out.obj");
    let rep = dir.join("r.json");
    let png = dir.join("l.png");
    let input = PathBuf::from(ROOT).join("STL/sphereWithHole.stl");
    let st = Command::new(bin)
        .args([input.as_os_str(), out.as_os_str()])
        .args(["--resolution", "128", "--padding", "2", "--report"])
        .arg(&rep)
        .arg("--layout")
        .arg(&png)
        .status()
        .expect("run cli");
    assert!(st.success());
    let json: serde_json::Value = serde_json::from_slice(&std::fs::read(&rep).expect("report")).expect("json");
    assert_eq!(json["metrics"]["overlaps"], 0);
    assert_eq!(json["padding_protects_mip_levels_up_to"], 1);
    assert!(image::open(&png).is_ok());
    let score_rep = dir.join("s.json");
    let st = Command::new(bin)
        .arg("--score")
        .arg(&out)
        .args(["--resolution", "128", "--report"])
        .arg(&score_rep)
        .status()
        .expect("score");
    assert!(st.success());
    let s: serde_json::Value = serde_json::from_slice(&std::fs::read(&score_rep).expect("score report")).expect("json");
    assert_eq!(s["metrics"], json["metrics"]);
    // Malformed input: non-zero exit, one-line error, no panic.
    let o = Command::new(bin).arg(PathBuf::from(ROOT).join("invalid/malformed.obj")).arg(&out).output().expect("run");
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("error") && !err.contains("panicked"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}
