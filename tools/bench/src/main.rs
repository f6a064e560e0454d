//! `ffvk-bench [--reps 5] [--frames 20] [--scenes a,b,c,d,e] [--micro N] [--svg FILE]`
//! `ffvk-bench --stall [--reps 3]`: frame times when new state combinations appear
//! (`ffvk_bench::stall`), ffvk with a cold and a warm disk cache against llvmpipe and zink.
//! (`--chart-from RUN.txt --svg FILE` draws the chart of a saved run's output again).
//!
//! Each (scene, backend) run is a child process (`--child BACKEND --scene X --frames N`),
//! since Mesa's GL driver is chosen by process-global environment variables. Runs are
//! interleaved: for rep { for scene { for backend { child } } }; the table shows the median
//! ms/frame per backend and the median of the per-repetition ratios.

use ffvk_bench::scenes::SceneId;
use ffvk_bench::{measure, median, Backend};
use std::process::{Command, ExitCode};

mod stall_cli;

const WARMUP: u32 = 3;

struct Args {
    reps: u32,
    frames: u32,
    scenes: Vec<SceneId>,
    micro: u32,
    child: Option<Backend>,
    micro_child: Option<Backend>,
    svg: Option<String>,
    chart_from: Option<String>,
    stall: bool,
    stall_child: Option<Backend>,
}

fn parse_args() -> Result<Args, String> {
    let mut a = Args {
        reps: 5,
        frames: 20,
        scenes: SceneId::ALL.to_vec(),
        micro: 1_000_000,
        child: None,
        micro_child: None,
        svg: None,
        chart_from: None,
        stall: false,
        stall_child: None,
    };
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let mut value = || it.next().ok_or_else(|| format!("{flag} needs a value"));
        let num = |v: String| v.parse::<u32>().map_err(|e| format!("{flag}: {e}"));
        match flag.as_str() {
            "--reps" => a.reps = num(value()?)?,
            "--svg" => a.svg = Some(value()?),
            "--chart-from" => a.chart_from = Some(value()?),
            "--frames" => a.frames = num(value()?)?,
            "--micro" => a.micro = num(value()?)?,
            "--scenes" | "--scene" => {
                a.scenes = value()?
                    .split(',')
                    .map(|s| SceneId::parse(s.trim()).ok_or_else(|| format!("unknown scene {s:?}")))
                    .collect::<Result<_, _>>()?
            }
            "--child" | "--driver" => {
                let v = value()?;
                a.child = Some(Backend::parse(&v).ok_or_else(|| format!("unknown backend {v:?}"))?)
            }
            "--stall" => a.stall = true,
            "--stall-child" => {
                let v = value()?;
                a.stall_child = Some(Backend::parse(&v).ok_or_else(|| format!("unknown backend {v:?}"))?)
            }
            "--micro-child" => {
                let v = value()?;
                a.micro_child = Some(Backend::parse(&v).ok_or_else(|| format!("unknown backend {v:?}"))?)
            }
            "-h" | "--help" => {
                println!("ffvk-bench [--reps 5] [--frames 20] [--scenes a,a-native,a-fbo,b,c,d,e] [--micro 1000000] [--svg FILE] [--chart-from RUN.txt]");
                std::process::exit(0);
            }
            _ => return Err(format!("unknown argument {flag:?}")),
        }
    }
    Ok(a)
}

fn run_child(args: &[String]) -> Result<String, String> {
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let out = Command::new(exe).args(args).output().map_err(|e| e.to_string())?;
    let stdout = String::from_utf8_lossy(&out.stdout);
    stdout.lines().find_map(|l| l.strip_prefix("RESULT ").map(str::to_owned)).ok_or_else(|| {
        format!("child {args:?} failed ({}): {}", out.status, String::from_utf8_lossy(&out.stderr).trim())
    })
}

fn child(backend: Backend, scenes: &[SceneId], frames: u32) -> Result<(), String> {
    let scene = *scenes.first().ok_or("no scene")?;
    let m = measure(backend, scene, WARMUP, frames)?;
    let stats = m.stats.map(|s| s.to_words()).unwrap_or_default();
    println!("RESULT {} {} {stats}", m.ms_per_frame, m.first_frame_ms);
    Ok(())
}

fn micro_child(backend: Backend, n: u32) -> Result<(), String> {
    let mut g = ffvk_bench::gl_context(backend)?;
    // Best of three runs of n iterations (the first also warms the caches).
    let ns = (0..3).map(|_| ffvk_bench::scenes::redundant_state_ns(&mut *g, n)).fold(f64::INFINITY, f64::min);
    println!("RESULT {ns}");
    Ok(())
}

fn fmt_ms(v: f64) -> String {
    if v.is_finite() {
        format!("{v:8.2}")
    } else {
        format!("{:>8}", "-")
    }
}

fn fmt_ratio(v: f64) -> String {
    if v.is_finite() {
        format!("{v:5.2}x")
    } else {
        format!("{:>6}", "-")
    }
}

fn main() -> ExitCode {
    let args = match parse_args() {
        Ok(a) => a,
        Err(e) => {
            eprintln!("ffvk-bench: {e}");
            return ExitCode::from(2);
        }
    };
    let result = if let Some(run) = &args.chart_from {
        chart_from(run, args.svg.as_deref())
    } else if let Some(b) = args.child {
        child(b, &args.scenes, args.frames)
    } else if let Some(b) = args.micro_child {
        micro_child(b, args.micro)
    } else if let Some(b) = args.stall_child {
        stall_cli::child(b)
    } else if args.stall {
        stall_cli::parent(args.reps)
    } else {
        parent(&args)
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("ffvk-bench: {e}");
            ExitCode::FAILURE
        }
    }
}

/// Draws the chart of a saved run (its stdout).
fn chart_from(run: &str, svg: Option<&str>) -> Result<(), String> {
    let text = std::fs::read_to_string(run).map_err(|e| format!("--chart-from {run}: {e}"))?;
    let rows = ffvk_bench::chart::parse_table(&text);
    if rows.is_empty() {
        return Err(format!("--chart-from {run}: no table lines (scene | ms | ratios | ...) in it"));
    }
    write_svg(svg.ok_or("--chart-from needs --svg FILE")?, &rows, chart_title(text.lines().next().unwrap_or("")))
}

/// The chart's title: the run's header line up to its first `;` (the same from a run and
/// from its saved output).
fn chart_title(header: &str) -> &str {
    header.split(';').next().unwrap_or(header)
}

fn write_svg(path: &str, rows: &[ffvk_bench::chart::Row], title: &str) -> Result<(), String> {
    std::fs::write(path, ffvk_bench::chart::svg(rows, title)).map_err(|e| format!("--svg {path}: {e}"))
}

fn parent(args: &Args) -> Result<(), String> {
    let backends = Backend::ALL;
    // times[scene][backend][rep]
    let mut times = vec![vec![vec![f64::NAN; args.reps as usize]; backends.len()]; args.scenes.len()];
    let mut firsts = times.clone();
    let mut stats: Vec<String> = vec![String::new(); args.scenes.len()];
    for rep in 0..args.reps as usize {
        for (si, &scene) in args.scenes.iter().enumerate() {
            for (bi, &b) in backends.iter().enumerate() {
                if !b.supports(scene) {
                    continue;
                }
                let a = [
                    "--child".to_owned(),
                    b.name().to_owned(),
                    "--scene".to_owned(),
                    scene.letter().to_string(),
                    "--frames".to_owned(),
                    args.frames.to_string(),
                ];
                match run_child(&a) {
                    Ok(line) => {
                        let mut f = line.split_whitespace().map(|x| x.parse::<f64>().unwrap_or(f64::NAN));
                        let mut words = line.split_whitespace();
                        times[si][bi][rep] = f.next().unwrap_or(f64::NAN);
                        firsts[si][bi][rep] = f.next().unwrap_or(f64::NAN);
                        let rest: Vec<&str> = words.by_ref().skip(2).collect();
                        if !rest.is_empty() {
                            stats[si] = rest.join(" ");
                        }
                        eprintln!(
                            "rep {rep} scene {} {:>8}: {:.2} ms/frame",
                            scene.letter(),
                            b.name(),
                            times[si][bi][rep]
                        );
                    }
                    Err(e) => eprintln!("rep {rep} scene {} {}: {e}", scene.letter(), b.name()),
                }
            }
        }
    }
    let header = format!(
        "ffvk-bench: {}x{} final pass, {} reps x {} frames (+{WARMUP} warm-up), each frame closed by finish(); \
         ms/frame = median over reps; ratios = median of per-rep ratios",
        ffvk_bench::scenes::W,
        ffvk_bench::scenes::H,
        args.reps,
        args.frames
    );
    println!("{header}");
    println!(
        "scene    | {:>8} {:>8} {:>8} {:>8} | ffvk/zink ffvk/llvmpipe ffvk/floor | ffvk first frame ms | what",
        "ffvk", "llvmpipe", "zink", "floor"
    );
    let a_index = args.scenes.iter().position(|&s| s == SceneId::A);
    let mut rows = Vec::new();
    for (si, &scene) in args.scenes.iter().enumerate() {
        // Scene (a)'s variants compare with scene (a)'s runs (same rep) where a backend has
        // no such variant: the floor always, zink and llvmpipe for a-native (their
        // literal path).
        let mut t = times[si].clone();
        let mut borrowed = String::new();
        if scene.is_a() && scene != SceneId::A {
            if let Some(ai) = a_index {
                for (bi, b) in backends.iter().enumerate() {
                    if !b.supports(scene) {
                        t[bi] = times[ai][bi].clone();
                        borrowed += &format!(" [{} = scene a's]", b.name());
                    }
                }
            }
        }
        let med: Vec<f64> = t.iter().map(|r| median(r)).collect();
        let ratio = |other: usize| {
            let r: Vec<f64> = (0..args.reps as usize).map(|k| t[0][k] / t[other][k]).collect();
            median(&r)
        };
        rows.push(ffvk_bench::chart::Row { scene: scene.letter().to_string(), ratios: [ratio(2), ratio(1), ratio(3)] });
        println!(
            "{:<8} | {} {} {} {} | {:>9} {:>13} {:>10} | {:>8.1} | {}{borrowed}",
            scene.letter(),
            fmt_ms(med[0]),
            fmt_ms(med[1]),
            fmt_ms(med[2]),
            fmt_ms(med[3]),
            fmt_ratio(ratio(2)),
            fmt_ratio(ratio(1)),
            fmt_ratio(ratio(3)),
            median(&firsts[si][0]),
            scene.describe()
        );
    }
    if let Some(path) = &args.svg {
        let title =
            format!("ffvk-bench: {} reps x {} frames, ffvk's frame time over the others'", args.reps, args.frames);
        write_svg(path, &rows, &title)?;
    }
    for (si, &scene) in args.scenes.iter().enumerate() {
        if !stats[si].is_empty() {
            println!("ffvk counters per frame, scene {}: {}", scene.letter(), stats[si]);
        }
    }
    if args.micro > 0 {
        let mut line =
            format!("redundant state change (tex_env_i + enable, {} iterations, best of 3) ns/call:", args.micro);
        for b in [Backend::Ffvk, Backend::Llvmpipe, Backend::Zink] {
            let r = run_child(&[
                "--micro-child".to_owned(),
                b.name().to_owned(),
                "--micro".to_owned(),
                args.micro.to_string(),
            ]);
            match r {
                Ok(v) => line += &format!(" {} {:.1}", b.name(), v.trim().parse::<f64>().unwrap_or(f64::NAN)),
                Err(e) => line += &format!(" {} failed ({e})", b.name()),
            }
        }
        println!("{line}");
    }
    Ok(())
}
