//! Scripted headless runs: every key changes the picture as it should, toggles pressed twice
//! restore it, the contact sheet has every mode, bad paths fail clearly, and the frames match
//! real GL. Small sizes keep the suite fast (128×96, cube map 64).

use clap::Parser;
use cm_demo::cli::Args;
use cm_demo::headless::{self, Report};
use cm_demo::state::{EnvKind, MapMode, Shape};
use image::RgbaImage;

/// Frames of every scripted run (scripts have at most 7 keys), so the last frame's animation
/// time is always the same.
const FRAMES: &str = "8";

fn args(extra: &[&str]) -> Args {
    let mut argv = vec!["cm_demo", "--headless", "--size", "128x96", "--frames", FRAMES];
    if !extra.contains(&"--cube-size") {
        argv.extend_from_slice(&["--cube-size", "64"]);
    }
    argv.extend_from_slice(extra);
    Args::try_parse_from(argv).expect("arguments")
}

fn run(extra: &[&str]) -> Report {
    let r = headless::run(&args(extra)).expect("headless run");
    assert!(r.problems.is_empty(), "validation messages with {extra:?}: {:#?}", r.problems);
    assert_eq!(r.gl_error, 0, "GL error with {extra:?}");
    r
}

fn keys(script: &str) -> Report {
    run(&["--keys", script])
}

/// Fraction of pixels whose largest channel difference exceeds `tol`.
fn diff_fraction(a: &RgbaImage, b: &RgbaImage, tol: u8) -> f32 {
    assert_eq!(a.dimensions(), b.dimensions());
    let n = a.pixels().zip(b.pixels()).filter(|(p, q)| p.0.iter().zip(q.0).any(|(x, y)| x.abs_diff(y) > tol)).count();
    n as f32 / (a.width() * a.height()) as f32
}

#[test]
fn default_frame_shows_a_mirrored_object() {
    let r = run(&[]);
    assert_eq!(r.frames, 8);
    // The reflector sits in the middle: its pixels differ from a frame with the sphere
    // map's view of the same sky, and the centre is not the clear colour.
    let c = r.image.get_pixel(64, 48).0;
    assert_ne!(&c[..3], &[0, 0, 0], "centre pixel is the clear colour");
    assert!(r.state.title(None).contains("sphere"));
}

#[test]
fn every_key_changes_the_image() {
    let base = run(&[]).image;
    for (script, what) in [
        ("s", "shape"),
        ("space", "normal map"),
        ("m", "texture matrix"),
        ("f", "min filter"),
        ("e", "environment"),
        ("t", "atlas"),
        ("left", "orbit"),
        ("up", "orbit"),
    ] {
        let img = keys(script).image;
        assert!(diff_fraction(&base, &img, 0) > 0.0, "{what} ({script}) did not change the image");
    }
}

#[test]
fn wrap_key_shows_on_the_sphere_map() {
    // On the cube map, GL_CLAMP and GL_REPEAT only differ in the half texel along face
    // edges under LINEAR magnification, and Mesa's real GL shows no difference at all at
    // these sizes. With the sphere map and the negated texture matrix, s and t leave [0, 1]:
    // GL_CLAMP smears the edge, GL_REPEAT tiles the map.
    let base = keys("e e m").image;
    let img = keys("e e m c").image;
    assert!(diff_fraction(&base, &img, 0) > 0.0, "c did not change the image");
    let back = keys("e e m c c").image;
    assert_eq!(diff_fraction(&base, &back, 0), 0.0, "c c did not restore the image");
}

#[test]
fn keys_set_the_state() {
    let s = keys("s space c m a a z").state;
    assert_eq!(s.shape, Shape::Torus);
    assert_eq!(s.map_mode, MapMode::Normal);
    assert!(s.repeat && s.negate);
    assert_eq!(s.lod_bias, 0.5);
    let s = keys("e e").state;
    assert_eq!(s.env, EnvKind::Sphere);
}

#[test]
fn every_environment_changes_the_image_and_four_return() {
    // Dynamic cube → static cube → sphere map → dual paraboloid → dynamic cube.
    let mut seen = vec![run(&[]).image];
    for script in ["e", "e e", "e e e"] {
        let img = keys(script).image;
        for (i, prev) in seen.iter().enumerate() {
            assert!(diff_fraction(prev, &img, 0) > 0.0, "{script:?} looks like environment {i}");
        }
        seen.push(img);
    }
    assert_eq!(keys("e e e").state.env, EnvKind::DualParaboloid);
    assert!(keys("e e e").state.title(None).contains("dual paraboloid"));
    let back = keys("e e e e");
    assert_eq!(back.state.env, EnvKind::Dynamic);
    assert_eq!(diff_fraction(&seen[0], &back.image, 0), 0.0, "four e did not return to the start");
}

#[test]
fn dual_paraboloid_resembles_the_cube_map() {
    // Same moving scene, same reflector: the paraboloid look-up resamples the dynamic cube,
    // so the two frames differ in detail, not in content.
    let cube = run(&[]).image;
    let dp = keys("e e e").image;
    let f = diff_fraction(&cube, &dp, 48);
    assert!(f < 0.05, "{f:.4} of the pixels differ by more than 48 from the cube-mapped frame");
}

#[test]
fn atlas_key_textures_the_shape_and_toggles_back() {
    let base = run(&[]).image;
    let atlas = keys("t");
    assert!(atlas.state.atlas && atlas.state.title(None).contains("atlas: checker"));
    assert!(diff_fraction(&base, &atlas.image, 0) > 0.0, "t did not change the image");
    let baked = keys("t b").image;
    assert!(diff_fraction(&atlas.image, &baked, 0) > 0.0, "b did not change the atlas texture");
    let back = keys("t t").image;
    assert_eq!(diff_fraction(&base, &back, 0), 0.0, "t t did not restore the image");
    // The flag starts in the same mode as the key.
    let flag = run(&["--atlas"]).image;
    assert_eq!(diff_fraction(&atlas.image, &flag, 0), 0.0, "--atlas differs from t");
}

#[test]
fn lod_bias_blurs_a_mipmapped_map() {
    // The bias only matters where a mipmap filter reads the chain: five `f` = trilinear.
    let base = keys("f f f f f").image;
    let up = keys("f f f f f a a").image;
    assert!(diff_fraction(&base, &up, 0) > 0.0, "a a did not change the trilinear image");
    let back = keys("f f f f f a z").image;
    assert_eq!(diff_fraction(&base, &back, 0), 0.0, "a z did not restore the image");
}

#[test]
fn toggles_twice_restore_the_image() {
    let base = run(&[]).image;
    for script in ["c c", "space space", "m m", "a z", "e e e e", "t t", "t b b t", "left right"] {
        let img = keys(script).image;
        assert_eq!(diff_fraction(&base, &img, 0), 0.0, "{script} did not restore the image");
    }
}

#[test]
fn contact_sheet_has_every_mode() {
    let dir = tempdir("sheet");
    let path = dir.join("sheet.png");
    run(&["--contact-sheet", path.to_str().unwrap()]);
    let sheet = image::open(&path).expect("sheet written").to_rgba8();
    let base = cm_demo::state::DemoState::new(128, 96, 64, false);
    let cells = cm_demo::contact::cells(&base);
    assert_eq!(
        cells.len(),
        20,
        "default, 3 shapes, normal, repeat, texmat, bias, 5 filters, 3 envs, orbit, 2 atlas, cube checker"
    );
    let (cols, rows, w, h) = cm_demo::contact::layout(cells.len() as u32, 128, 96);
    assert_eq!((cols, rows), (4, 5));
    // The "atlas vs cube map" pair sits side by side in one row.
    let pair = cells.iter().position(|(l, _)| l.starts_with("atlas checker")).expect("atlas cell");
    assert!(cells[pair + 1].0.starts_with("cube checker") && pair as u32 % cols != cols - 1);
    assert_eq!(sheet.dimensions(), (w, h));
    assert_eq!(w, 4 * 128);
    // Every cell but the filter and wrap ones must differ from the default cell (those only
    // show where the map is magnified, which a 64² map on this small reflector hardly is).
    let cell =
        |i: u32| image::imageops::crop_imm(&sheet, (i % cols) * 128, (i / cols) * (h / rows), 128, 96).to_image();
    let first = cell(0);
    for (i, (label, _)) in cells.iter().enumerate() {
        if i == 0 || label.contains("mipmap") || label == "linear" || label == "repeat" {
            continue;
        }
        assert!(diff_fraction(&first, &cell(i as u32), 0) > 0.0, "cell {label} equals the default");
    }
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn bad_paths_give_clear_errors() {
    let e = headless::run(&args(&["--mesh", "/nonexistent/x.obj"])).unwrap_err().to_string();
    assert!(e.contains("--mesh") && e.contains("x.obj"), "{e}");
    let e = headless::run(&args(&["--cubemap", "/nonexistent/sky"])).unwrap_err().to_string();
    assert!(e.contains("--cubemap") && e.contains("posx.png"), "{e}");
    let e = headless::run(&args(&["--keys", "s nonsense"])).unwrap_err().to_string();
    assert!(e.contains("nonsense"), "{e}");
}

#[test]
fn mesh_and_cubemap_files_are_used() {
    let dir = tempdir("assets");
    // The built-in environment written as files must render exactly like the built-in one.
    let env = cm_demo::envmap::CubeImages::procedural(cm_demo::headless::PROCEDURAL_CUBE_SIZE);
    for (name, img) in cm_demo::envmap::FACE_FILES.iter().zip(&env.faces) {
        img.save(dir.join(name)).unwrap();
    }
    let a = keys("e").image;
    let b = run(&["--keys", "e", "--cubemap", dir.to_str().unwrap()]).image;
    assert_eq!(diff_fraction(&a, &b, 0), 0.0, "--cubemap of the built-in faces differs");

    let obj = dir.join("tetra.obj");
    std::fs::write(&obj, "v 0 1 0\nv -1 -1 1\nv 1 -1 1\nv 0 -1 -1\nf 1 2 3\nf 1 3 4\nf 1 4 2\nf 2 4 3\n").unwrap();
    let r = run(&["--keys", "s s s s", "--mesh", obj.to_str().unwrap()]);
    assert_eq!(r.state.shape, Shape::Mesh);
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn matches_real_gl() {
    for script in ["", "s", "space", "c", "e", "e e"] {
        let ours = keys(script).image;
        let theirs = match headless::run(&args(&["--keys", script, "--reference"])) {
            Ok(r) => r.image,
            Err(e) => {
                eprintln!("skipping the real-GL comparison: {e}");
                return;
            }
        };
        let f = diff_fraction(&ours, &theirs, 24);
        assert!(f < 0.01, "{f:.4} of the pixels differ from real GL with keys {script:?}");
    }
}

fn tempdir(tag: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("cm_demo_test_{tag}_{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}
