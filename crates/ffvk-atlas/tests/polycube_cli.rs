//! `ffvk-atlas polycube`: a torus gets its polycube (genus kept), 3D texture coordinates,
//! index volume, baked mip levels, layout and report; an open mesh is a clear error.
use std::path::Path;
use std::process::Command;

fn torus_obj(path: &Path) {
    let (n, m, big, small) = (24, 12, 1.0f64, 0.4f64);
    let mut s = String::new();
    for i in 0..n {
        let u = std::f64::consts::TAU * i as f64 / n as f64;
        for j in 0..m {
            let v = std::f64::consts::TAU * j as f64 / m as f64;
            let r = big + small * v.cos();
            s.push_str(&format!("v {} {} {}\n", r * u.cos(), r * u.sin(), small * v.sin()));
        }
    }
    for i in 0..n {
        for j in 0..m {
            let id = |a: usize, b: usize| (a % n) * m + b % m + 1;
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            s.push_str(&format!("f {a} {b} {c}\nf {a} {c} {d}\n"));
        }
    }
    std::fs::write(path, s).expect("write torus");
}

#[test]
fn polycube_cli_writes_mesh_index_atlas_and_report() {
    let dir = std::env::temp_dir().join(format!("ffvk-atlas-polycube-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("tmp dir");
    let input = dir.join("torus.obj");
    torus_obj(&input);
    let out = dir.join("torus_pc.obj");
    let status = Command::new(env!("CARGO_BIN_EXE_ffvk-atlas"))
        .arg("polycube")
        .args([&input, &out])
        .args(["--cells", "6", "--tile", "8", "--gutter", "2"])
        .arg("--report")
        .arg(dir.join("r.json"))
        .arg("--layout")
        .arg(dir.join("l.png"))
        .output()
        .expect("run ffvk-atlas");
    assert!(status.status.success(), "{}", String::from_utf8_lossy(&status.stderr));
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("r.json")).expect("report")).expect("json");
    assert_eq!(report["euler"], 0, "a torus stays a torus: {report}");
    assert_eq!(report["seam_edges"], 0);
    assert!(report["texel_use"].as_f64().is_some_and(|u| u > 0.3 && u < 1.0), "{report}");
    // The stretch-aware relaxation (default 10 sweeps) lowers the true map's L2, before
    // and after splitting, without adding flips.
    for s in [&report["stretch"], &report["stretch"]["after_split"]] {
        let f = |k: &str| s[k].as_f64().expect("stretch report");
        assert!(f("l2_after") < f("l2_before") && f("l2_after") >= 1.0, "{report}");
        assert!(f("flips_after") <= f("flips_before"), "{report}");
    }
    let obj = std::fs::read_to_string(&out).expect("obj");
    let vt3 = obj.lines().filter(|l| l.starts_with("vt ") && l.split_whitespace().count() == 4).count();
    let v = obj.lines().filter(|l| l.starts_with("v ")).count();
    assert_eq!(vt3, v, "one 3D texture coordinate per vertex");
    let index: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("torus_pc.pcindex.json")).expect("index"))
            .expect("json");
    let dims: Vec<u64> = index["dims"].as_array().expect("dims").iter().filter_map(|d| d.as_u64()).collect();
    assert_eq!(index["texels"].as_array().map(|t| t.len() as u64), Some(dims.iter().product()));
    let levels = report["mip_levels"].as_u64().expect("levels");
    for l in 0..levels {
        assert!(dir.join(format!("torus_pc.atlas.{l}.png")).exists(), "level {l}");
    }
    assert!(dir.join("l.png").exists());
    // An open mesh: one triangle.
    let open = dir.join("open.obj");
    std::fs::write(&open, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").expect("write");
    let r = Command::new(env!("CARGO_BIN_EXE_ffvk-atlas"))
        .arg("polycube")
        .args([&open, &dir.join("o.obj")])
        .output()
        .expect("run");
    assert!(!r.status.success());
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(err.contains("error: polycube: the mesh is not closed"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// `--texture`: the tiles come from the input's own texture at its `vt` (here the torus
/// parametrized by its two angles, u along the big circle, and a texture whose left half
/// is red and right half blue), not from the procedural signal; an input without `vt` is
/// a clear error.
#[test]
fn polycube_cli_bakes_the_tiles_from_the_input_texture() {
    let dir = std::env::temp_dir().join(format!("ffvk-atlas-polycube-tex-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("tmp dir");
    let input = dir.join("torus.obj");
    torus_obj(&input);
    // Texture coordinates: vertex (i, j) at (i / n, j / m); the seam column i = n reuses
    // vertex i = 0 with u = 1.
    let (n, m) = (24usize, 12usize);
    let mut s = String::new();
    for line in std::fs::read_to_string(&input).expect("read").lines().filter(|l| l.starts_with("v ")) {
        s.push_str(line);
        s.push('\n');
    }
    for i in 0..=n {
        for j in 0..=m {
            s.push_str(&format!("vt {} {}\n", i as f64 / n as f64, j as f64 / m as f64));
        }
    }
    for i in 0..n {
        for j in 0..m {
            let v = |a: usize, b: usize| (a % n) * m + b % m + 1;
            let t = |a: usize, b: usize| a * (m + 1) + b + 1;
            let (a, b, c, d) = ((i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1));
            let f = |p: (usize, usize)| format!("{}/{}", v(p.0, p.1), t(p.0, p.1));
            s.push_str(&format!("f {} {} {}\nf {} {} {}\n", f(a), f(b), f(c), f(a), f(c), f(d)));
        }
    }
    let textured = dir.join("textured.obj");
    std::fs::write(&textured, s).expect("write");
    let tex = dir.join("tex.png");
    image::RgbaImage::from_fn(64, 8, |x, _| {
        if x < 32 {
            image::Rgba([220, 20, 20, 255])
        } else {
            image::Rgba([20, 20, 220, 255])
        }
    })
    .save(&tex)
    .expect("texture");
    let out = dir.join("pc.obj");
    let r = Command::new(env!("CARGO_BIN_EXE_ffvk-atlas"))
        .arg("polycube")
        .args([&textured, &out])
        .args(["--cells", "6", "--tile", "8", "--gutter", "2", "--texture"])
        .arg(&tex)
        .arg("--report")
        .arg(dir.join("r.json"))
        .output()
        .expect("run ffvk-atlas");
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let level0 = image::open(dir.join("pc.atlas.0.png")).expect("level 0").to_rgba8();
    let (mut red, mut blue, mut other) = (0, 0, 0);
    for p in level0.pixels().filter(|p| p[3] > 0) {
        match (p[0], p[2]) {
            (r, b) if r > 200 && b < 40 => red += 1,
            (r, b) if b > 200 && r < 40 => blue += 1,
            _ => other += 1,
        }
    }
    // Both halves of the torus, in about equal parts; mixed texels only along the two
    // lines where the texture switches (and the u seam).
    let all = red + blue + other;
    assert!(red > all / 3 && blue > all / 3, "red {red}, blue {blue}, other {other}");
    assert!(other < all / 5, "red {red}, blue {blue}, other {other}");
    // Without texture coordinates: a clear error.
    let r = Command::new(env!("CARGO_BIN_EXE_ffvk-atlas"))
        .arg("polycube")
        .args([&input, &dir.join("o.obj")])
        .arg("--texture")
        .arg(&tex)
        .output()
        .expect("run");
    assert!(!r.status.success());
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(err.contains("--texture needs texture coordinates"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}
