//! `ffvk-atlas` command line: build an atlas, or score existing UVs.

use clap::Parser;
use ffvk_atlas::{io, layout, mesh::Mesh, metrics, report::Report, AtlasError, Options, Result};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Texture atlas generator (charts + LSCM + packing) and UV scorer.
#[derive(Parser, Debug)]
#[command(version, about)]
struct Cli {
    /// Input mesh (OBJ, STL, PLY, OFF).
    input: Option<PathBuf>,
    /// Output OBJ with texture coordinates.
    output: Option<PathBuf>,
    /// Atlas resolution in texels (square).
    #[arg(long, default_value_t = 1024)]
    resolution: u32,
    /// Gutter between charts in texels.
    #[arg(long, default_value_t = 2)]
    padding: u32,
    /// Cut each connected component into a single disc (Piponi 2000).
    #[arg(long)]
    single_chart: bool,
    /// Write metrics as JSON to this file.
    #[arg(long)]
    report: Option<PathBuf>,
    /// Write the chart layout (dilated into the gutter) as PNG.
    #[arg(long)]
    layout: Option<PathBuf>,
    /// Largest angle between a face normal and its chart's mean normal
    /// (smaller: less stretch, more seams).
    #[arg(long, default_value_t = 60.0)]
    max_chart_angle: f64,
    /// Largest vertical stretch of the packed layout used to fill the square
    /// when the last row of charts leaves rows empty (1: square texels; 1.1
    /// raises L2 stretch by at most 0.23 %).
    #[arg(long, default_value_t = 1.1)]
    max_aspect: f64,
    /// Score the UVs of an existing OBJ instead of generating an atlas.
    #[arg(long, value_name = "IN_WITH_UV.obj")]
    score: Option<PathBuf>,
}

mod polycube_cmd;

fn main() {
    // `ffvk-atlas polycube …` is its own command line (ffvk-polycube's PolyCube-Maps).
    if std::env::args().nth(1).as_deref() == Some("polycube") {
        if let Err(e) = polycube_cmd::main(std::env::args()) {
            eprintln!("ffvk-atlas polycube: error: {e}");
            std::process::exit(1);
        }
        return;
    }
    let cli = Cli::parse();
    if let Err(e) = run(&cli) {
        eprintln!("ffvk-atlas: error: {e}");
        std::process::exit(1);
    }
}

fn write(path: &Path, data: &[u8]) -> Result<()> {
    std::fs::write(path, data).map_err(|source| AtlasError::Io { path: path.to_path_buf(), source })
}

fn emit(cli: &Cli, report: &Report) -> Result<()> {
    let json = serde_json::to_string_pretty(report).map_err(|e| AtlasError::InvalidOption(e.to_string()))?;
    match &cli.report {
        Some(p) => write(p, json.as_bytes()),
        None => {
            println!("{json}");
            Ok(())
        }
    }
}

fn run(cli: &Cli) -> Result<()> {
    if let Some(path) = &cli.score {
        // The same bound as generation, before anything is read.
        ffvk_atlas::check_resolution(cli.resolution)?;
        let raw = io::read_mesh(path)?;
        let mut uv = Vec::with_capacity(raw.triangles.len());
        for (f, t) in raw.uv_triangles.iter().enumerate() {
            let t = t.ok_or_else(|| AtlasError::BadUv(format!("triangle {f} has no vt")))?;
            uv.push(t.map(|i| raw.uvs[i as usize]));
        }
        if uv.is_empty() {
            return Err(AtlasError::BadUv("no textured triangles".into()));
        }
        let m = metrics::score(&raw.positions, &raw.triangles, &uv, cli.resolution)?;
        return emit(
            cli,
            &Report {
                input: path.display().to_string(),
                mode: "score",
                mesh: None,
                resolution: cli.resolution,
                padding: cli.padding,
                padding_protects_mip_levels_up_to: ffvk_atlas::protected_mip_levels(cli.padding),
                chart_methods: None,
                aspect: None,
                metrics: m,
                time_ms: 0.0,
                cpu_ms: None,
            },
        );
    }
    let (Some(input), Some(output)) = (&cli.input, &cli.output) else {
        return Err(AtlasError::InvalidOption(
            "usage: ffvk-atlas IN OUT.obj [options] | --score IN_WITH_UV.obj".into(),
        ));
    };
    let opt = Options {
        resolution: cli.resolution,
        padding: cli.padding,
        single_chart: cli.single_chart,
        charts: ffvk_atlas::charts::ChartOptions {
            max_angle_deg: cli.max_chart_angle,
            ..ffvk_atlas::charts::ChartOptions::default()
        },
        max_aspect: cli.max_aspect,
    };
    // Every option (NaN included) is checked before the mesh is read.
    opt.validate()?;
    let raw = io::read_mesh(input)?;
    let t0 = Instant::now();
    let c0 = ffvk_atlas::report::process_cpu_ms();
    let mesh = Mesh::new(&raw)?;
    let atlas = ffvk_atlas::generate(&mesh, &opt)?;
    let time_ms = t0.elapsed().as_secs_f64() * 1e3;
    let cpu_ms = ffvk_atlas::report::process_cpu_ms().zip(c0).map(|(b, a)| b - a);
    let obj = io::write_obj(&mesh.positions, &mesh.triangles, &atlas.corner_uv);
    write(output, obj.as_bytes())?;
    if let Some(p) = &cli.layout {
        let img = layout::render(&atlas.corner_uv, &atlas.face_chart, opt.resolution, opt.padding);
        layout::write_png(p, img, opt.resolution)?;
    }
    let m = metrics::score(&mesh.positions, &mesh.triangles, &atlas.corner_uv, opt.resolution)?;
    let report = Report {
        input: input.display().to_string(),
        mode: "atlas",
        mesh: Some(mesh.stats.clone()),
        resolution: opt.resolution,
        padding: opt.padding,
        padding_protects_mip_levels_up_to: ffvk_atlas::protected_mip_levels(opt.padding),
        chart_methods: Some(atlas.methods),
        aspect: Some(atlas.aspect),
        metrics: m,
        time_ms,
        cpu_ms,
    };
    if cli.report.is_some() {
        emit(cli, &report)?;
    }
    eprintln!(
        "{}: {} charts, utilization {:.3}, L2 {:.4}, seams {:.3}, {:.0} ms",
        input.display(),
        report.metrics.charts,
        report.metrics.utilization,
        report.metrics.stretch_l2,
        report.metrics.seam_fraction,
        time_ms
    );
    Ok(())
}
