//! Every option is checked before any work (the same
//! resolution bound for `--score` as for generation, finite floats in
//! range), and coordinates too large for the arithmetic are a clear error.

use std::path::PathBuf;
use std::process::{Command, Output};

use ffvk_atlas::{charts::ChartOptions, io, mesh::Mesh, AtlasError, Options};

const BIN: &str = env!("CARGO_BIN_EXE_ffvk-atlas");

fn dir() -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("ffvk-atlas-hostile-{}", std::process::id()));
    std::fs::create_dir_all(&d).expect("tmp dir");
    d
}

/// A textured unit square as OBJ (two triangles).
fn square_obj() -> PathBuf {
    let p = dir().join("square.obj");
    std::fs::write(
        &p,
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n",
    )
    .unwrap();
    p
}

/// Binary STL of `tris` triangles.
fn stl(name: &str, tris: &[[[f32; 3]; 3]]) -> PathBuf {
    let mut b = vec![0u8; 80];
    b.extend_from_slice(&(tris.len() as u32).to_le_bytes());
    for t in tris {
        b.extend_from_slice(&[0u8; 12]);
        for v in t {
            for c in v {
                b.extend_from_slice(&c.to_le_bytes());
            }
        }
        b.extend_from_slice(&[0, 0]);
    }
    let p = dir().join(name);
    std::fs::write(&p, b).unwrap();
    p
}

fn run(args: &[&str]) -> Output {
    Command::new(BIN).args(args).output().expect("run ffvk-atlas")
}

fn fails_with(out: &Output, what: &str) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("ffvk-atlas: error:") && err.contains(what) && !err.contains("panicked"), "{err}");
}

#[test]
fn score_has_the_generation_resolution_bound() {
    let obj = square_obj();
    let obj = obj.to_str().unwrap();
    for res in ["4294967295", "65536", "16385", "7"] {
        let out = run(&["--score", obj, "--resolution", res]);
        fails_with(&out, &format!("resolution {res} not in 8..=16384"));
    }
    let out = run(&["--score", obj, "--resolution", "64"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(matches!(ffvk_atlas::metrics::score(&[], &[], &[], u32::MAX), Err(AtlasError::InvalidOption(_))));
}

#[test]
fn float_options_must_be_finite_and_in_range() {
    let obj = square_obj();
    let (obj, out) = (obj.to_str().unwrap(), dir().join("o.obj"));
    let out = out.to_str().unwrap();
    for (flag, v) in [
        ("--max-chart-angle", "NaN"),
        ("--max-chart-angle", "inf"),
        ("--max-chart-angle", "-1"),
        ("--max-chart-angle", "0"),
        ("--max-chart-angle", "181"),
        ("--max-aspect", "NaN"),
        ("--max-aspect", "0.5"),
    ] {
        fails_with(&run(&[obj, out, &format!("{flag}={v}")]), "invalid option");
    }
    let mut o = Options::default();
    o.charts.max_angle_deg = f64::NAN;
    assert!(o.validate().is_err());
    let bad = ChartOptions { merge_max_l2: f64::INFINITY, ..ChartOptions::default() };
    assert!(bad.validate().is_err());
    assert!(Options::default().validate().is_ok());
}

#[test]
fn huge_coordinates_are_out_of_range() {
    let m = 3e38f32;
    let p = stl("huge.stl", &[[[-m, -m, 0.0], [m, -m, 0.0], [m, m, m]], [[-m, -m, 0.0], [m, m, m], [-m, m, 0.0]]]);
    let out = run(&[p.to_str().unwrap(), dir().join("h.obj").to_str().unwrap()]);
    fails_with(&out, "out of the supported range");
    let Err(e) = io::read_mesh(&p).and_then(|raw| Mesh::new(&raw)) else { panic!("accepted") };
    assert!(matches!(e, AtlasError::CoordinateOutOfRange { .. }), "{e}");
    // Large but within range still makes an atlas.
    let m = 1e20f32;
    let p = stl("big.stl", &[[[-m, -m, 0.0], [m, -m, 0.0], [m, m, m]], [[-m, -m, 0.0], [m, m, m], [-m, m, 0.0]]]);
    let out = run(&[p.to_str().unwrap(), dir().join("b.obj").to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
}
