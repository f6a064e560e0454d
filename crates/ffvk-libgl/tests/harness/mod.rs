//! Builds and runs the C test programs, and compares their images.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Which libGL/libEGL a program runs on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Lib {
    /// ffvk-libgl (the cdylib of this crate), under validation.
    Ffvk,
    /// The system's Mesa, software (llvmpipe).
    Mesa,
}

/// An RGB image read from a program's PPM.
pub struct Image {
    pub w: u32,
    pub h: u32,
    pub rgb: Vec<u8>,
}

/// target/debug (or release): the test executable lives in its deps/ folder.
fn profile_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("test executable path");
    exe.parent().and_then(Path::parent).expect("target profile dir").to_path_buf()
}

/// The directory to put on LD_LIBRARY_PATH: libGL.so.1 and libEGL.so.1 → the cdylib.
/// Made once per test process, and each link replaced by a rename: the tests run in
/// parallel, and a link removed and made again while another test's program starts lets
/// its loader fall back to the system's libEGL/libGL for a moment (a flaky failure: the
/// system's eglMakeCurrent, then ffvk's glGetString without a current context).
pub fn lib_dir() -> PathBuf {
    static DIR: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    DIR.get_or_init(make_lib_dir).clone()
}

fn make_lib_dir() -> PathBuf {
    let profile = profile_dir();
    // `cargo test` builds the cdylib beside the rlib in deps/ (and copies it up to the
    // profile folder only for `cargo build`): take the newer of the two.
    let so = [profile.join("libffvk_libgl.so"), profile.join("deps/libffvk_libgl.so")]
        .into_iter()
        .filter_map(|p| Some((std::fs::metadata(&p).and_then(|m| m.modified()).ok()?, p)))
        .max()
        .map(|(_, p)| p)
        .unwrap_or_else(|| {
            panic!("libffvk_libgl.so missing in {}: cargo builds the cdylib with the tests", profile.display())
        });
    let dir = profile.join("ffvk-libgl");
    std::fs::create_dir_all(&dir).expect("lib dir");
    for name in ["libGL.so.1", "libEGL.so.1"] {
        let link = dir.join(name);
        if std::fs::read_link(&link).is_ok_and(|t| t == so) {
            continue;
        }
        // Another test process may be loading the old link: replace it atomically.
        let tmp = dir.join(format!("{name}.{}", std::process::id()));
        let _ = std::fs::remove_file(&tmp);
        std::os::unix::fs::symlink(&so, &tmp).expect("symlink");
        std::fs::rename(&tmp, &link).expect("rename the symlink into place");
    }
    dir
}

/// Compiles tests/c/`name`.c; `None` (with a loud note) when no C compiler exists
/// locally. Under CI a missing compiler fails.
fn build(name: &str) -> Option<PathBuf> {
    // `prog+FLAG`: prog.c compiled with -DFLAG (a variant of a program).
    match name.split_once('+') {
        Some((src, flag)) => build_from(name, src, &[&format!("-D{flag}"), "-lEGL", "-lGL", "-lm"]),
        None => build_with(name, &["-lEGL", "-lGL", "-lm"]),
    }
}

fn build_with(name: &str, libs: &[&str]) -> Option<PathBuf> {
    build_from(name, name, libs)
}

fn build_from(name: &str, src_name: &str, libs: &[&str]) -> Option<PathBuf> {
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    if Command::new(&cc).arg("--version").output().is_err() {
        assert!(std::env::var_os("CI").is_none(), "CI: no C compiler `{cc}`: the C program tests cannot run");
        eprintln!("\n*** NOTE: no C compiler `{cc}`: ffvk-libgl C program test `{name}` SKIPPED ***\n");
        return None;
    }
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/c");
    let out_dir = profile_dir().join("ffvk-libgl-tests");
    std::fs::create_dir_all(&out_dir).expect("out dir");
    let exe = out_dir.join(name.replace('+', "_"));
    // Tests running at once may build the same program while another runs it: each
    // compiles into a file of its own, renamed into place whole (a running program keeps
    // its own copy), so none ever executes a half-written file.
    static BUILDS: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let n = BUILDS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let tmp = exe.with_extension(format!("{}-{n}.tmp", std::process::id()));
    let status = Command::new(&cc)
        .args(["-O1", "-Wall", "-Werror", "-o"])
        .arg(&tmp)
        .arg(src.join(format!("{src_name}.c")))
        .args(libs)
        .status()
        .expect("run cc");
    assert!(status.success(), "cc failed for {name}.c (needs EGL/GL headers and libraries)");
    std::fs::rename(&tmp, &exe).expect("rename the program into place");
    Some(exe)
}

/// The command running `exe` on `lib`.
fn command(exe: &Path, lib: Lib) -> Command {
    let mut cmd = Command::new(exe);
    cmd.env_remove("LD_LIBRARY_PATH");
    match lib {
        Lib::Ffvk => cmd.env("LD_LIBRARY_PATH", lib_dir()).env("FFVK_VALIDATION", "1"),
        Lib::Mesa => cmd.env("LIBGL_ALWAYS_SOFTWARE", "1").env("GALLIUM_DRIVER", "llvmpipe"),
    };
    cmd
}

/// Runs the GLX program `name` under a fresh Xvfb (xvfb-run -a) with `args`; None (with
/// a loud note) without Xvfb locally; under CI a missing Xvfb fails.
pub fn run_glx(name: &str, lib: Lib, args: &[&Path]) -> Option<std::process::Output> {
    run_x11(name, &["-lGL", "-lX11", "-lm"], lib, args)
}

/// As [`run_glx`], the program linked with `libs`.
pub fn run_x11(name: &str, libs: &[&str], lib: Lib, args: &[&Path]) -> Option<std::process::Output> {
    run_x11_with(name, libs, lib, args, "", &[])
}

/// As [`run_x11`], the X server started with `server` options added (e.g. `-extension
/// MIT-SHM`) and the program given `env` too.
pub fn run_x11_with(
    name: &str,
    libs: &[&str],
    lib: Lib,
    args: &[&Path],
    server: &str,
    env: &[(&str, &str)],
) -> Option<std::process::Output> {
    let exe = build_with(name, libs)?;
    if Command::new("xvfb-run").arg("--help").output().is_err() {
        assert!(std::env::var_os("CI").is_none(), "CI: xvfb-run (package xvfb) is missing: GLX tests cannot run");
        eprintln!("\n*** NOTE: no xvfb-run: ffvk-libgl GLX test `{name}` SKIPPED ***\n");
        return None;
    }
    // The X server keeps the default environment; only the program gets the library.
    let mut cmd = Command::new("xvfb-run");
    cmd.args(["-a", "-s", &format!("-screen 0 640x480x24 {server}"), "env"]).env_remove("LD_LIBRARY_PATH");
    match lib {
        Lib::Ffvk => cmd.arg(format!("LD_LIBRARY_PATH={}", lib_dir().display())).arg("FFVK_VALIDATION=1"),
        Lib::Mesa => cmd.args(["LIBGL_ALWAYS_SOFTWARE=1", "GALLIUM_DRIVER=llvmpipe"]),
    };
    for (k, v) in env {
        cmd.arg(format!("{k}={v}"));
    }
    let out = cmd.arg(&exe).args(args).output().expect("run xvfb-run");
    eprintln!("--- {name} (GLX): {}\n{}", out.status, String::from_utf8_lossy(&out.stderr));
    Some(out)
}

/// Reads a PPM a program wrote.
pub fn read_image(path: &Path) -> Image {
    read_ppm(path)
}

/// Where a program's output files go.
pub fn out_file(name: &str) -> PathBuf {
    let dir = profile_dir().join("ffvk-libgl-tests");
    std::fs::create_dir_all(&dir).expect("out dir");
    dir.join(name)
}

/// Builds and runs program `name` without arguments; its output (None when skipped).
pub fn run_raw(name: &str, lib: Lib, env: &[(&str, &Path)]) -> Option<std::process::Output> {
    let exe = build(name)?;
    let mut cmd = command(&exe, lib);
    for (k, v) in env {
        cmd.env(k, v);
    }
    let out = cmd.output().expect("run program");
    eprintln!("--- {name}: {}\n{}", out.status, String::from_utf8_lossy(&out.stderr));
    Some(out)
}

/// Runs program `name` on `lib`; returns its image (None when skipped).
pub fn run_program(name: &str, lib: Lib) -> Option<Image> {
    let exe = build(name)?;
    let tag = if lib == Lib::Ffvk { "ffvk" } else { "mesa" };
    let ppm = exe.with_file_name(format!("{}.{tag}.ppm", name.replace('+', "_")));
    let _ = std::fs::remove_file(&ppm);
    let out = command(&exe, lib).arg(&ppm).output().expect("run program");
    let stderr = String::from_utf8_lossy(&out.stderr);
    eprintln!("--- {name} on {tag}: {}\n{stderr}", out.status);
    assert!(out.status.success(), "{name} on {tag} failed: {}\n{stderr}", out.status);
    let renderer = stderr.lines().find(|l| l.starts_with("GL_RENDERER")).unwrap_or("");
    match lib {
        Lib::Ffvk => {
            assert!(renderer.contains("ffvk"), "{name}: did not load ffvk's library: {renderer}");
            let reported: Vec<&str> = stderr.lines().filter(|l| l.starts_with("ffvk-libgl:")).collect();
            assert!(reported.is_empty(), "{name} on ffvk reported problems:\n{}", reported.join("\n"));
        }
        Lib::Mesa => assert!(renderer.contains("llvmpipe"), "{name}: Mesa run is not llvmpipe: {renderer}"),
    }
    Some(read_ppm(&ppm))
}

fn read_ppm(path: &Path) -> Image {
    let data = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    // "P6\n<w> <h>\n255\n" then RGB rows, as the programs write it.
    let mut fields = Vec::new();
    let mut at = 0;
    while fields.len() < 4 {
        while data[at].is_ascii_whitespace() {
            at += 1;
        }
        let start = at;
        while !data[at].is_ascii_whitespace() {
            at += 1;
        }
        fields.push(String::from_utf8_lossy(&data[start..at]).into_owned());
    }
    assert_eq!(fields[0], "P6", "{}: not a binary PPM", path.display());
    let (w, h): (u32, u32) = (fields[1].parse().expect("width"), fields[2].parse().expect("height"));
    let rgb = data[at + 1..].to_vec();
    assert_eq!(rgb.len(), (w * h * 3) as usize, "{}: truncated", path.display());
    Image { w, h, rgb }
}

/// A reference that is one flat colour would make any comparison meaningless.
pub fn assert_not_blank(name: &str, img: &Image) {
    let mut colours: Vec<&[u8]> = img.rgb.chunks(3).collect();
    colours.sort();
    colours.dedup();
    assert!(colours.len() > 50, "{name}: the Mesa image has only {} colours", colours.len());
}

/// Applies the project bar; on failure writes ffvk | Mesa | diff×8 as a PNG and panics.
pub fn compare(name: &str, ffvk: &Image, mesa: &Image) {
    assert_eq!((ffvk.w, ffvk.h), (mesa.w, mesa.h), "{name}: image sizes differ");
    let (mut bad, mut sum, mut max) = (0usize, 0u64, 0u8);
    let n = (ffvk.w * ffvk.h) as usize;
    let mut diff = Vec::with_capacity(n * 3);
    for (a, b) in ffvk.rgb.chunks(3).zip(mesa.rgb.chunks(3)) {
        let d: Vec<u8> = a.iter().zip(b).map(|(x, y)| x.abs_diff(*y)).collect();
        let m = *d.iter().max().unwrap_or(&0);
        bad += usize::from(m > 8);
        max = max.max(m);
        sum += d.iter().map(|&x| u64::from(x)).sum::<u64>();
        diff.extend(d.iter().map(|&x| x.saturating_mul(8)));
    }
    let (fraction, mean) = (bad as f64 / n as f64, sum as f64 / (n * 3) as f64);
    eprintln!("{name}: max {max}, {:.3}% pixels > 8, mean {mean:.4}", fraction * 100.0);
    if fraction > 0.005 || mean > 1.0 {
        let (w, h) = (ffvk.w, ffvk.h);
        let mut side = image::RgbImage::new(w * 3, h);
        for (i, src) in [&ffvk.rgb, &mesa.rgb, &diff].iter().enumerate() {
            for y in 0..h {
                for x in 0..w {
                    let at = ((y * w + x) * 3) as usize;
                    side.put_pixel(i as u32 * w + x, y, image::Rgb([src[at], src[at + 1], src[at + 2]]));
                }
            }
        }
        let file: String = name.chars().map(|c| if c.is_ascii_alphanumeric() { c } else { '_' }).collect();
        let path = profile_dir().join("ffvk-libgl-tests").join(format!("{file}.diff.png"));
        side.save(&path).expect("save diff");
        panic!(
            "{name}: outside the bar ({:.3}% > 0.5% or mean {mean:.4} > 1.0); images: {}",
            fraction * 100.0,
            path.display()
        );
    }
}
