//! `--stall`: runs `ffvk_bench::stall` in child processes (one driver per process) and
//! prints per-configuration frame-time statistics.

use std::process::Command;

use ffvk_bench::{gl_context, median, stall, Backend};

const WARMUP: u32 = 10;

/// Line prefixes of the three measures (`stall::run`).
const TAGS: [&str; 3] = ["", "CPU", "PATH"];
/// Their table titles.
const TITLES: [&str; 3] = ["wall", "cpu, all threads", "cpu, drawing path"];

/// One child: prints `FRAMES` lines (warm-up, first pass, second pass) and, on ffvk, the
/// renderer's compile-time breakdown.
pub fn child(backend: Backend) -> Result<(), String> {
    let (times, stats) = if backend == Backend::Ffvk {
        let mut ctx = ffvk_bench::ffvk_context()?;
        let t = stall::run(&mut ctx, WARMUP, |g| g.finish());
        (t, Some(ctx.backend().stats()))
    } else {
        let mut g = gl_context(backend)?;
        (stall::run(&mut *g, WARMUP, |g| g.finish()), None)
    };
    let list = |v: &[f64]| v.iter().map(|x| format!("{x:.3}")).collect::<Vec<_>>().join(",");
    for (tag, t) in TAGS.iter().zip(&times) {
        println!("{tag}WARM {}", list(&t.warm));
        println!("{tag}FIRST {}", list(&t.first));
        println!("{tag}SECOND {}", list(&t.second));
        println!("{tag}THIRD {}", list(&t.third));
    }
    if let Some(s) = stats {
        let ms = |ns: u64| ns as f64 / 1e6;
        println!(
            "BREAKDOWN shaderc_ms={:.1} module_ms={:.1} pipeline_ms={:.1} pipelines={} vs={} fs={} uber_binds={} async={}",
            ms(s.shaderc_ns),
            ms(s.module_ns),
            ms(s.pipeline_ns),
            s.pipelines,
            s.vertex_shaders,
            s.fragment_shaders,
            s.uber_binds,
            s.async_pipelines
        );
    }
    Ok(())
}

struct Config {
    name: &'static str,
    backend: Backend,
    /// Run once untimed first with the same cache directory.
    warm: bool,
    /// `FFVK_UBER` for ffvk (None: the default, synchronous).
    uber: Option<&'static str>,
}

const fn config(name: &'static str, backend: Backend, warm: bool, uber: Option<&'static str>) -> Config {
    Config { name, backend, warm, uber }
}

/// ffvk with every pipeline compiled on first use (`FFVK_UBER=0`, the default), in hybrid
/// mode (`FFVK_UBER=1`), and the references; each with cold and warm caches
/// (ffvk's disk cache and Mesa's shader cache, which holds lavapipe's and llvmpipe's JIT
/// results too).
const CONFIGS: [Config; 8] = [
    config("ffvk sync cold", Backend::Ffvk, false, Some("0")),
    config("ffvk sync warm", Backend::Ffvk, true, Some("0")),
    config("ffvk hybrid cold", Backend::Ffvk, false, Some("1")),
    config("ffvk hybrid warm", Backend::Ffvk, true, Some("1")),
    config("llvmpipe cold", Backend::Llvmpipe, false, None),
    config("llvmpipe warm", Backend::Llvmpipe, true, None),
    config("zink cold", Backend::Zink, false, None),
    config("zink warm", Backend::Zink, true, None),
];

fn run(c: &Config, dir: &std::path::Path) -> Result<String, String> {
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let mut cmd = Command::new(exe);
    cmd.args(["--stall-child", c.backend.name()]);
    match c.uber {
        Some(v) => cmd.env("FFVK_UBER", v),
        None => cmd.env_remove("FFVK_UBER"),
    };
    if c.warm {
        cmd.env("FFVK_CACHE_DIR", dir).env("MESA_SHADER_CACHE_DIR", dir).env_remove("FFVK_CACHE");
        cmd.env_remove("MESA_SHADER_CACHE_DISABLE");
    } else {
        cmd.env("FFVK_CACHE", "0").env("MESA_SHADER_CACHE_DISABLE", "true");
    }
    let out = cmd.output().map_err(|e| e.to_string())?;
    if !out.status.success() {
        return Err(format!("{} failed: {}", c.name, String::from_utf8_lossy(&out.stderr).trim()));
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

fn frames(out: &str, tag: &str) -> Vec<f64> {
    out.lines()
        .find_map(|l| l.strip_prefix(tag))
        .map(|l| l.trim().split(',').filter_map(|x| x.parse().ok()).collect())
        .unwrap_or_default()
}

/// Runs every configuration `reps` times, interleaved, and prints the table.
pub fn parent(reps: u32) -> Result<(), String> {
    let dir = std::env::temp_dir().join(format!("ffvk-stall-cache-{}", std::process::id()));
    // [config] -> per rep (steady median, first-pass max, first-pass median)
    // [measure][config] -> per rep (steady, max, first-pass median)
    let mut rows = vec![vec![Vec::new(); CONFIGS.len()]; 3];
    let mut breakdown = vec![String::new(); CONFIGS.len()];
    for rep in 0..reps {
        for (ci, c) in CONFIGS.iter().enumerate() {
            // `FFVK_STALL_ONLY=ffvk` runs only the configurations whose name starts so.
            if std::env::var("FFVK_STALL_ONLY").is_ok_and(|p| !c.name.starts_with(&p)) {
                continue;
            }
            if c.warm {
                let _ = std::fs::remove_dir_all(&dir);
                run(c, &dir)?;
            }
            let out = run(c, &dir)?;
            let times = |p: &str| stall::StallTimes {
                warm: frames(&out, &format!("{p}WARM ")),
                first: frames(&out, &format!("{p}FIRST ")),
                second: frames(&out, &format!("{p}SECOND ")),
                third: frames(&out, &format!("{p}THIRD ")),
            };
            let mut line = format!("rep {rep} {:<15}", c.name);
            for (m, tag) in TAGS.iter().enumerate() {
                let (steady, max, first_med) = times(tag).summary();
                line += &format!(" | {}: steady {steady:.1} max {max:.1} med {first_med:.1}", TITLES[m]);
                rows[m][ci].push((steady, max, first_med));
            }
            eprintln!("{line}");
            if let Some(b) = out.lines().find_map(|l| l.strip_prefix("BREAKDOWN ")) {
                breakdown[ci] = b.to_string();
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    println!(
        "ffvk-bench --stall: {} new state combinations, one per frame after {WARMUP} warm-up frames, then the same twice \
         more; steady = median of the third pass, max = max of the first two; {reps} reps, medians over reps",
        stall::COMBOS
    );
    for (what, rows) in TITLES.iter().zip(&rows) {
        println!("{what:<17} | steady ms | max ms (passes 1-2) | max/steady | first-pass median ms");
        for (ci, c) in CONFIGS.iter().enumerate() {
            let col = |f: fn(&(f64, f64, f64)) -> f64| median(&rows[ci].iter().map(f).collect::<Vec<_>>());
            let ratio = median(&rows[ci].iter().map(|r| r.1 / r.0).collect::<Vec<_>>());
            println!(
                "{:<17} | {:>9.2} | {:>19.2} | {:>9.1}x | {:>8.2}",
                c.name,
                col(|r| r.0),
                col(|r| r.1),
                ratio,
                col(|r| r.2)
            );
        }
    }
    for (ci, c) in CONFIGS.iter().enumerate() {
        if !breakdown[ci].is_empty() {
            println!("{} (last rep, whole run): {}", c.name, breakdown[ci]);
        }
    }
    Ok(())
}
