//! Scripted headless runs: every key changes the picture as it should, toggles pressed twice
//! restore it, the contact sheet has every mode, bad paths fail clearly, and every mode's
//! frame matches real GL (Mesa llvmpipe, asserted) at the project bar. Small sizes keep the
//! suite fast (128×96, cube map 64).
//!
//! Every ffvk run passes `--validation` explicitly: a missing validation layer is then an
//! error of the run (the demo only falls back to no validation without the flag), so these
//! tests never pass unvalidated.

use clap::Parser;
use cm_demo::cli::Args;
use cm_demo::headless::{self, Report};
use cm_demo::state::{EnvKind, MapMode, Shape};
use ffvk_tests::{compare, Tolerance};
use image::RgbaImage;

/// Frames of every scripted run (scripts have at most 7 keys), so the last frame's animation
/// time is always the same.
const FRAMES: &str = "8";

/// Smallest fraction of pixels (changed by more than the bar's 8/255) for "a key changed
/// the image": a few stray pixels are not a visible change.
const MIN_CHANGE: f32 = 0.01;

fn args(extra: &[&str]) -> Args {
    let mut argv = vec!["cm_demo", "--headless", "--validation", "--size", "128x96", "--frames", FRAMES];
    if !extra.contains(&"--cube-size") {
        argv.extend_from_slice(&["--cube-size", "64"]);
    }
    argv.extend_from_slice(extra);
    Args::try_parse_from(argv).expect("arguments")
}

fn run(extra: &[&str]) -> Report {
    let r = headless::run(&args(extra)).unwrap_or_else(|e| panic!("headless run {extra:?}: {e}"));
    assert!(r.problems.is_empty(), "validation messages with {extra:?}: {:#?}", r.problems);
    assert_eq!(r.gl_error, 0, "GL error with {extra:?}");
    if extra.contains(&"--reference") {
        assert!(r.renderer.starts_with("llvmpipe"), "the reference must be llvmpipe, got {}", r.renderer);
    } else {
        assert_eq!(r.renderer, "ffvk (validation true)", "ffvk runs are validated");
    }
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

/// Asserts that `b` differs visibly from `a`: more than [`MIN_CHANGE`] of the pixels by more
/// than 8/255.
fn assert_changed(a: &RgbaImage, b: &RgbaImage, what: &str) {
    assert_changed_by(a, b, 8, what);
}

/// [`assert_changed`] counting pixels that differ by more than `tol`.
fn assert_changed_by(a: &RgbaImage, b: &RgbaImage, tol: u8, what: &str) {
    let f = diff_fraction(a, b, tol);
    assert!(
        f > MIN_CHANGE,
        "{what}: only {:.3} % of the pixels changed by more than {tol} (need > {} %)",
        f * 100.0,
        MIN_CHANGE * 100.0
    );
}

/// Compares an ffvk image with real GL's at the project bar; returns a failure line.
fn judge(what: &str, ours: &RgbaImage, theirs: &RgbaImage) -> Option<String> {
    let tol = Tolerance::DEFAULT;
    let (c, diff) = compare(ours, theirs, &tol);
    let ok = c.bad_fraction <= tol.max_bad_fraction && c.mean <= tol.max_mean;
    println!(
        "cm_demo vs llvmpipe, {what}: max {} , {:.3} % > 8, mean {:.3}{}",
        c.max_diff,
        c.bad_fraction * 100.0,
        c.mean,
        if ok { "" } else { "  FAIL" }
    );
    if ok {
        return None;
    }
    let dir = ffvk_tests::out_dir(&format!("cm_demo/{}", what.replace([' ', '"', ':', '/'], "_")));
    let _ = ours.save(dir.join("ffvk.png"));
    let _ = theirs.save(dir.join("llvmpipe.png"));
    let _ = diff.save(dir.join("diff.png"));
    Some(format!("{what}: {c:?} (images in {})", dir.display()))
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
        ("y", "polycube"),
        ("left", "orbit"),
        ("up", "orbit"),
    ] {
        let img = keys(script).image;
        assert_changed(&base, &img, &format!("{what} ({script})"));
    }
}

/// The demo starts in the slides' static-environment state (mip-mapped
/// static cube map, trilinear), so each key the slides list changes the default picture.
/// `c` and `z` change the least: `c` switches the clamped faces' seams (visible where the
/// trilinear filter reads coarse levels; measured 0.45 % of the pixels by more than 8, 5.5 %
/// by any amount), `z` sharpens (0.76 %); so the bar here is 0.25 % by more than 8/255,
/// and real GL shows the same changes (`matches_real_gl_for` covers these scripts).
#[test]
fn every_slide_key_changes_the_default_image() {
    let start = run(&[]);
    assert_eq!(start.state.env, EnvKind::Static, "the demo starts on the static cube map");
    assert_eq!(start.state.min_filter(), ffvk::gl::LINEAR_MIPMAP_LINEAR, "mip-mapped");
    for key in ["s", "space", "c", "m", "a", "z"] {
        let img = keys(key).image;
        let f = diff_fraction(&start.image, &img, 8);
        println!("key {key}: {:.3} % of the pixels changed by more than 8", f * 100.0);
        assert!(f > 0.0025, "key {key}: only {:.3} % of the pixels changed by more than 8", f * 100.0);
    }
    // The dynamic cube map is one key away.
    assert_eq!(keys("e").state.env, EnvKind::Dynamic);
}

#[test]
fn wrap_key_shows_on_the_sphere_map() {
    // On the cube map, GL_CLAMP and GL_REPEAT only differ in the half texel along face
    // edges under LINEAR magnification, and Mesa's real GL shows no difference at all at
    // these sizes. With the sphere map and the negated texture matrix, s and t leave [0, 1]:
    // GL_CLAMP smears the edge, GL_REPEAT tiles the map.
    let base = keys("e e m").image;
    let img = keys("e e m c").image;
    assert_changed(&base, &img, "c on the sphere map");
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
    // Static cube → dynamic cube → sphere map → dual paraboloid → static cube.
    let mut seen = vec![run(&[]).image];
    for script in ["e", "e e", "e e e"] {
        let img = keys(script).image;
        for (i, prev) in seen.iter().enumerate() {
            // The sphere map is the static cube resampled on the CPU: same sky, so the two
            // frames differ only in resampling detail along the rim and the reflected checker
            // lines (measured: 0.39 % of pixels by more than 8, 3.7 % by more than 0). That
            // pair counts any difference; every other pair differs by more than 8.
            let tol = if script == "e e" && i == 0 { 0 } else { 8 };
            assert_changed_by(prev, &img, tol, &format!("{script:?} against environment {i}"));
        }
        seen.push(img);
    }
    assert_eq!(keys("e e e").state.env, EnvKind::DualParaboloid);
    assert!(keys("e e e").state.title(None).contains("dual paraboloid"));
    let back = keys("e e e e");
    assert_eq!(back.state.env, EnvKind::Static);
    assert_eq!(diff_fraction(&seen[0], &back.image, 0), 0.0, "four e did not return to the start");
}

#[test]
fn atlas_key_textures_the_shape_and_toggles_back() {
    let base = run(&[]).image;
    let atlas = keys("t");
    assert!(atlas.state.atlas && atlas.state.title(None).contains("atlas: checker"));
    assert_changed(&base, &atlas.image, "t");
    let baked = keys("t b").image;
    assert_changed(&atlas.image, &baked, "b on the atlas texture");
    let back = keys("t t").image;
    assert_eq!(diff_fraction(&base, &back, 0), 0.0, "t t did not restore the image");
    // The flag starts in the same mode as the key.
    let flag = run(&["--atlas"]).image;
    assert_eq!(diff_fraction(&atlas.image, &flag, 0), 0.0, "--atlas differs from t");
}

#[test]
fn polycube_key_textures_the_shape_and_toggles_back() {
    // Validation-clean like every run here (`run` fails on any validation message).
    let base = run(&[]).image;
    let pc = keys("y");
    assert!(pc.state.polycube && pc.state.title(None).contains("polycube"));
    assert_changed(&base, &pc.image, "y");
    // The torus (genus 1) too, and above the atlas mode.
    let torus = keys("s y").image;
    assert_changed(&keys("s").image, &torus, "y on the torus");
    assert_eq!(diff_fraction(&keys("s t y").image, &torus, 0), 0.0, "polycube mode not above the atlas");
    let flag = run(&["--polycube"]).image;
    assert_eq!(diff_fraction(&pc.image, &flag, 0), 0.0, "--polycube differs from y");
}

#[test]
fn lod_bias_blurs_a_mipmapped_map() {
    // The bias only matters where a mipmap filter reads the chain: the default, trilinear.
    let base = run(&[]).image;
    let up = keys("a a").image;
    assert_changed(&base, &up, "a a on the trilinear image");
    let back = keys("a z").image;
    assert_eq!(diff_fraction(&base, &back, 0), 0.0, "a z did not restore the image");
}

#[test]
fn toggles_twice_restore_the_image() {
    let base = run(&[]).image;
    for script in ["c c", "space space", "m m", "a z", "e e e e", "t t", "t b b t", "y y", "left right"] {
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
        21,
        "default, 3 shapes, normal, repeat, texmat, bias, 5 filters, 3 envs, orbit, 2 atlas, cube checker, polycube"
    );
    let (cols, rows, w, h) = cm_demo::contact::layout(cells.len() as u32, 128, 96);
    assert_eq!((cols, rows), (4, 6));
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
        assert_changed(&first, &cell(i as u32), &format!("cell {label} against the default"));
    }
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn envmap_sheet_compares_the_three_maps() {
    let dir = tempdir("envmaps");
    let path = dir.join("envmaps.png");
    run(&["--envmap-sheet", path.to_str().unwrap()]);
    let sheet = image::open(&path).expect("sheet written").to_rgba8();
    let base = cm_demo::state::DemoState::new(128, 96, 64, false);
    let cells = cm_demo::contact::envmap_cells(&base);
    let labels: Vec<&str> = cells.iter().map(|(l, _)| l.as_str()).collect();
    assert_eq!(
        labels,
        [
            "cube map",
            "sphere map",
            "cube map, behind",
            "sphere map, behind",
            "dynamic cube",
            "dual paraboloid",
            "dynamic cube, behind",
            "dual paraboloid, behind"
        ]
    );
    let (cols, rows, w, h) = cm_demo::contact::layout_in(cm_demo::contact::ENVMAP_COLUMNS, 8, 128, 96);
    assert_eq!(sheet.dimensions(), (w, h));
    let cell =
        |i: u32| image::imageops::crop_imm(&sheet, (i % cols) * 128, (i / cols) * (h / rows), 128, 96).to_image();
    // The sphere map is view dependent: from behind it still shows the start view's
    // reflection, unlike the world-fixed cube map.
    assert_changed(&cell(2), &cell(3), "cube map vs sphere map from behind");
    assert_changed(&cell(0), &cell(2), "cube map front vs behind");
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn polycube_sheet_shows_atlas_cube_map_and_polycube_in_a_row() {
    let dir = tempdir("representations");
    let path = dir.join("representations.png");
    run(&["--polycube-sheet", path.to_str().unwrap()]);
    let sheet = image::open(&path).expect("sheet written").to_rgba8();
    let base = cm_demo::state::DemoState::new(128, 96, 64, false);
    let cells = cm_demo::contact::representation_cells(&base);
    let labels: Vec<&str> = cells.iter().map(|(l, _)| l.as_str()).collect();
    assert_eq!(labels, ["atlas: torus", "cube map: torus", "polycube + cubes: torus"]);
    let (cols, rows, w, h) = cm_demo::contact::layout_in(cm_demo::contact::REPRESENTATION_COLUMNS, 3, 128, 96);
    assert_eq!((cols, rows), (3, 1));
    assert_eq!(sheet.dimensions(), (w, h));
    let cell =
        |i: u32| image::imageops::crop_imm(&sheet, (i % cols) * 128, (i / cols) * (h / rows), 128, 96).to_image();
    // Each row: the same shape through three different textures.
    for row in 0..rows {
        let [a, c, p] = [0, 1, 2].map(|k| cell(row * cols + k));
        assert_changed(&a, &c, &format!("row {row}: atlas vs cube map"));
        assert_changed(&a, &p, &format!("row {row}: atlas vs polycube"));
        assert_changed(&c, &p, &format!("row {row}: cube map vs polycube"));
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
    let a = run(&[]).image;
    let b = run(&["--cubemap", dir.to_str().unwrap()]).image;
    assert_eq!(diff_fraction(&a, &b, 0), 0.0, "--cubemap of the built-in faces differs");

    let obj = dir.join("tetra.obj");
    std::fs::write(&obj, "v 0 1 0\nv -1 -1 1\nv 1 -1 1\nv 0 -1 -1\nf 1 2 3\nf 1 3 4\nf 1 4 2\nf 2 4 3\n").unwrap();
    let r = run(&["--keys", "s s s s", "--mesh", obj.to_str().unwrap()]);
    assert_eq!(r.state.shape, Shape::Mesh);
    std::fs::remove_dir_all(dir).ok();
}

/// Scripts whose last frame is compared with real GL: every key's state (shapes, map mode,
/// wrap, texture matrix, bias, each filter, each environment including the dual paraboloid,
/// atlas and bake, orbit), some on the other environments.
const GL_SCRIPTS: &[&str] = &[
    "",
    "s",
    "s s",
    "s s s",
    "space",
    "c",
    "z",
    "m",
    "a a",
    "f",
    "f f",
    "f f f",
    "f f f f",
    "f f f f f a a",
    "e",
    "e e",
    "e e e",
    "e e m c",
    "e e e space",
    "t",
    "t b",
    "left up",
];

fn matches_real_gl_for(scripts: &[&str]) {
    let mut failures = Vec::new();
    for script in scripts {
        let ours = keys(script).image;
        // A reference error (no EGL, no llvmpipe) fails the test: never a silent skip.
        let theirs = run(&["--keys", script, "--reference"]).image;
        failures.extend(judge(&format!("keys {script:?}"), &ours, &theirs));
    }
    assert!(failures.is_empty(), "differs from real GL beyond the project bar:\n{}", failures.join("\n"));
}

#[test]
fn every_key_state_matches_real_gl_shapes_and_maps() {
    matches_real_gl_for(&GL_SCRIPTS[..8]);
}

#[test]
fn every_key_state_matches_real_gl_filters() {
    matches_real_gl_for(&GL_SCRIPTS[8..13]);
}

#[test]
fn every_key_state_matches_real_gl_environments_atlas_orbit() {
    matches_real_gl_for(&GL_SCRIPTS[13..]);
}

#[test]
fn contact_sheet_matches_real_gl_cell_by_cell() {
    // The sheet renders every mode (20 cells, labels included) in one run per side.
    let dir = tempdir("sheet_gl");
    let (a, b) = (dir.join("ffvk.png"), dir.join("gl.png"));
    run(&["--contact-sheet", a.to_str().unwrap()]);
    run(&["--contact-sheet", b.to_str().unwrap(), "--reference"]);
    let ours = image::open(&a).expect("ffvk sheet").to_rgba8();
    let theirs = image::open(&b).expect("real-GL sheet").to_rgba8();
    assert_eq!(ours.dimensions(), theirs.dimensions());
    let base = cm_demo::state::DemoState::new(128, 96, 64, false);
    let cells = cm_demo::contact::cells(&base);
    let (cols, rows, _, h) = cm_demo::contact::layout(cells.len() as u32, 128, 96);
    let ch = h / rows;
    let mut failures = Vec::new();
    for (i, (label, _)) in cells.iter().enumerate() {
        // The polycube texture is an ffvk extension (real GL ignores the index):
        // `polycube_key_textures_the_shape_and_toggles_back` checks that cell's mode.
        if label.starts_with("polycube") {
            continue;
        }
        let (x, y) = ((i as u32 % cols) * 128, (i as u32 / cols) * ch);
        let crop = |img: &RgbaImage| image::imageops::crop_imm(img, x, y, 128, ch).to_image();
        failures.extend(judge(&format!("sheet cell {label}"), &crop(&ours), &crop(&theirs)));
    }
    std::fs::remove_dir_all(dir).ok();
    assert!(failures.is_empty(), "contact-sheet cells differ from real GL:\n{}", failures.join("\n"));
}

#[test]
fn output_into_a_missing_folder_is_an_error() {
    // The folder is not created; the run fails before rendering.
    let e = headless::run(&args(&["--screenshot", "/nonexistent_cm_demo_dir/x.png"])).unwrap_err().to_string();
    assert!(e.contains("--screenshot") && e.contains("does not exist"), "{e}");
    assert!(!std::path::Path::new("/nonexistent_cm_demo_dir").exists(), "the folder was created");
    let e = headless::run(&args(&["--contact-sheet", "/nonexistent_cm_demo_dir/s.png"])).unwrap_err().to_string();
    assert!(e.contains("--contact-sheet") && e.contains("does not exist"), "{e}");
}

#[test]
fn an_endless_mesh_file_is_a_clear_error() {
    // /dev/zero has no size and no end; reading stops at the limit.
    let start = std::time::Instant::now();
    let e = headless::run(&args(&["--mesh", "/dev/zero"])).unwrap_err().to_string();
    assert!(e.contains("--mesh /dev/zero") && e.contains("larger than 256 MiB"), "{e}");
    println!("--mesh /dev/zero rejected in {:.2} s: {e}", start.elapsed().as_secs_f64());
    // A NUL-only file under the limit is no OBJ: an error, not a crash.
    let dir = tempdir("nul_mesh");
    let p = dir.join("nul.obj");
    std::fs::write(&p, vec![0u8; 1 << 16]).unwrap();
    let e = headless::run(&args(&["--mesh", p.to_str().unwrap()])).unwrap_err().to_string();
    assert!(e.contains("--mesh"), "{e}");
    std::fs::remove_dir_all(dir).ok();
}

fn tempdir(tag: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("cm_demo_test_{tag}_{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}
