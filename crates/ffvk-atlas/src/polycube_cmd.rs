//! `ffvk-atlas polycube IN OUT [--cells N] [--tile S] [--gutter G] [--report r.json]
//! [--layout l.png] [--stretch K]`: PolyCube-Maps for a closed mesh through `ffvk-polycube` (fit,
//! Laplacian and stretch-aware relaxation, out-of-band splitting, tile layout, per-level bake of a 3D procedural
//! signal). Writes OUT (OBJ with 3-component `vt`: the 3D texture coordinates), next to it
//! `<OUT stem>.pcindex.json` (the index volume) and `<OUT stem>.atlas.<level>.png` (the
//! baked mip levels).

use clap::Parser;
use ffvk_atlas::{io, mesh::Mesh, AtlasError};
use ffvk_polycube::{
    bake_levels_from_mesh, build, relax, split_out_of_band, stretch, BuildOptions, LayoutOptions, PolycubeError,
    SurfaceValues, TileLayout,
};
use glam::Vec3;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// PolyCube-Maps: polycube, 3D texture coordinates, index volume and baked tile atlas.
#[derive(Parser, Debug)]
#[command(name = "ffvk-atlas polycube")]
struct PolycubeCli {
    /// Input closed mesh (OBJ, STL, PLY, OFF).
    input: PathBuf,
    /// Output OBJ with 3D texture coordinates.
    output: PathBuf,
    /// Cubes along the longest side of the bounding box (3..=12 useful).
    #[arg(long, default_value_t = 8)]
    cells: u32,
    /// Tile size S in texels.
    #[arg(long, default_value_t = 16)]
    tile: u32,
    /// Gutter G around every tile in texels.
    #[arg(long, default_value_t = 2)]
    gutter: u32,
    /// Write the report as JSON to this file (else to stdout).
    #[arg(long)]
    report: Option<PathBuf>,
    /// Write the tile layout (tiles coloured by cell class, gutters darker) as PNG.
    #[arg(long)]
    layout: Option<PathBuf>,
    /// Bake the tiles from this texture (PNG, …; top row first) sampled bilinearly at the
    /// input's own texture coordinates (`vt` on every face, e.g. an `ffvk-atlas` atlas)
    /// instead of the procedural signal.
    #[arg(long)]
    texture: Option<PathBuf>,
    /// Sweeps of stretch-aware relaxation (`ffvk_polycube::stretch`) after the Laplacian
    /// one, and again on the split mesh (not with `--texture`: its tiles are sampled
    /// through the input triangles' coordinates, which the output must keep); 0: none.
    #[arg(long, default_value_t = 10)]
    stretch: usize,
}

/// Why the subcommand failed.
#[derive(Debug, thiserror::Error)]
pub enum CmdError {
    /// Reading or welding the mesh, writing files.
    #[error(transparent)]
    Atlas(#[from] AtlasError),
    /// The polycube construction (open or non-manifold mesh, genus the cubes cannot keep, …).
    #[error("polycube: {0}")]
    Polycube(#[from] PolycubeError),
    /// Command line, image or JSON output.
    #[error("{0}")]
    Other(String),
}

type Result<T> = std::result::Result<T, CmdError>;

fn err(e: impl std::fmt::Display) -> CmdError {
    CmdError::Other(e.to_string())
}

fn write(path: &Path, data: &[u8]) -> Result<()> {
    std::fs::write(path, data).map_err(|source| AtlasError::Io { path: path.to_path_buf(), source }.into())
}

/// The 3D procedural signal baked into the tiles (object space; the same function can be
/// baked into an atlas or a cube map for comparisons): smooth stripes in three directions.
pub fn signal(p: Vec3) -> [f32; 4] {
    let w = |d: Vec3| 0.5 + 0.5 * (d.dot(p) * std::f32::consts::TAU).sin();
    [w(Vec3::new(2.0, 0.5, 0.0)), w(Vec3::new(0.0, 2.0, 0.7)), w(Vec3::new(0.6, 0.0, 2.0)), 1.0]
}

/// The texture coordinates of every corner of the input, or why `--texture` cannot use them.
fn corner_uvs(raw: &io::RawMesh) -> Result<Vec<[[f64; 2]; 3]>> {
    raw.uv_triangles
        .iter()
        .map(|t| {
            t.and_then(|t| {
                Some(
                    [raw.uvs.get(t[0] as usize)?, raw.uvs.get(t[1] as usize)?, raw.uvs.get(t[2] as usize)?]
                        .map(|uv| *uv),
                )
            })
        })
        .collect::<Option<Vec<_>>>()
        .ok_or_else(|| err("--texture needs texture coordinates (vt) on every face of the input"))
}

/// Bilinear sample of a top-row-first image at OBJ texture coordinates (v = 0 at the
/// bottom), texel centres at half-integers, clamped at the edges.
fn bilinear(img: &image::RgbaImage, uv: [f64; 2]) -> [f32; 4] {
    let (w, h) = (i64::from(img.width()), i64::from(img.height()));
    let (x, y) = (uv[0] * w as f64 - 0.5, (1.0 - uv[1]) * h as f64 - 0.5);
    let (x0, y0) = (x.floor(), y.floor());
    let (fx, fy) = ((x - x0) as f32, (y - y0) as f32);
    let at = |i: i64, j: i64| {
        img.get_pixel(i.clamp(0, w - 1) as u32, j.clamp(0, h - 1) as u32).0.map(|c| f32::from(c) / 255.0)
    };
    let (i, j) = (x0 as i64, y0 as i64);
    let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1));
    std::array::from_fn(|k| (a[k] * (1.0 - fx) + b[k] * fx) * (1.0 - fy) + (c[k] * (1.0 - fx) + d[k] * fx) * fy)
}

fn to_png(size: glam::UVec2, img: &[[f32; 4]]) -> image::RgbaImage {
    // Row 0 of the atlas is texture row 0 (GL's bottom): flip for a top-first PNG.
    image::RgbaImage::from_fn(size.x, size.y, |x, y| {
        let t = img[((size.y - 1 - y) * size.x + x) as usize];
        image::Rgba(t.map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8))
    })
}

fn save(path: &Path, img: &image::RgbaImage) -> Result<()> {
    img.save(path).map_err(|e| err(format!("{}: {e}", path.display())))
}

fn sibling(out: &Path, suffix: &str) -> PathBuf {
    let stem = out.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    out.with_file_name(format!("{stem}{suffix}"))
}

/// Runs the subcommand on `args` (the program name first, then "polycube", then its own).
pub fn main(args: impl Iterator<Item = String>) -> Result<()> {
    let cli = PolycubeCli::try_parse_from(args.skip(1)).map_err(|e| err(e.render()))?;
    let raw = io::read_mesh(&cli.input)?;
    let t0 = Instant::now();
    let mesh = Mesh::new(&raw)?;
    let positions: Vec<Vec3> =
        mesh.positions.iter().map(|p| Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32)).collect();
    let triangles: Vec<[u32; 3]> = mesh.triangles.iter().map(|t| t.map(|v| mesh.weld[v as usize])).collect();
    let mut fit = build(&positions, &triangles, &BuildOptions { cells: cli.cells })?;
    let relaxed = relax::relax(&fit.polycube, &positions, &triangles, &mut fit.texcoords, 5, 0.5)?;
    let stretched = stretch::relax_stretch(&fit.polycube, &positions, &triangles, &mut fit.texcoords, cli.stretch)?;
    let (mut fitted, split) = split_out_of_band(&fit, &positions, &triangles, 6)?;
    let after_split = if cli.texture.is_none() {
        let f = &mut fitted;
        stretch::relax_stretch(&fit.polycube, &f.positions, &f.triangles, &mut f.texcoords, cli.stretch)?
    } else {
        stretch::StretchReport::default()
    };
    let layout = TileLayout::new(&fit.polycube, LayoutOptions { tile: cli.tile, gutter: cli.gutter })?;
    let fit_ms = t0.elapsed().as_secs_f64() * 1e3;
    // Texture space → object space (the signal lives on the mesh; polycube points are
    // within the band of it).
    let to_object = |p: Vec3| fit.origin + (p - Vec3::splat(0.5)) * fit.cell_size;
    let t1 = Instant::now();
    let levels = match &cli.texture {
        None => layout.bake_levels(&fit.polycube, |p| signal(to_object(p)), [0.0; 4]),
        Some(path) => {
            let uvs = corner_uvs(&raw)?;
            let tex = image::open(path).map_err(|e| err(format!("{}: {e}", path.display())))?.to_rgba8();
            // The mesh's own texture at each tile texel's mesh point (relaxed coordinates of
            // the input triangles: the UVs are theirs); surface no mesh sample reached keeps
            // the procedural signal.
            let values = SurfaceValues::from_mesh(&fit.polycube, &layout, &fit.texcoords, &triangles, |t, b| {
                let w = [b.x, b.y, b.z].map(f64::from);
                let uv = uvs[t];
                bilinear(&tex, std::array::from_fn(|d| uv[0][d] * w[0] + uv[1][d] * w[1] + uv[2][d] * w[2]))
            });
            bake_levels_from_mesh(&fit.polycube, &layout, &values, |p| signal(to_object(p)), [0.0; 4])
        }
    };
    let bake_ms = t1.elapsed().as_secs_f64() * 1e3;

    let mut obj = String::new();
    for p in &fitted.positions {
        obj.push_str(&format!("v {} {} {}\n", p.x, p.y, p.z));
    }
    for t in &fitted.texcoords {
        obj.push_str(&format!("vt {} {} {}\n", t.x, t.y, t.z));
    }
    for t in &fitted.triangles {
        let [a, b, c] = t.map(|v| v + 1);
        obj.push_str(&format!("f {a}/{a} {b}/{b} {c}/{c}\n"));
    }
    write(&cli.output, obj.as_bytes())?;
    let ix = &layout.index;
    let index = serde_json::json!({
        "origin": ix.origin.to_array(), "dims": ix.dims.to_array(),
        "tile": cli.tile, "gutter": cli.gutter, "atlas": layout.size.to_array(),
        "texels": ix.texels,
    });
    write(&sibling(&cli.output, ".pcindex.json"), index.to_string().as_bytes())?;
    for (l, (size, img)) in levels.iter().enumerate() {
        save(&sibling(&cli.output, &format!(".atlas.{l}.png")), &to_png(*size, img))?;
    }
    if let Some(p) = &cli.layout {
        save(p, &to_png(layout.size, &layout.class_image(&fit.polycube)))?;
    }
    let used = layout.texel_use(&fit.polycube);
    let r = &fit.report;
    let report = serde_json::json!({
        "input": cli.input.display().to_string(), "mode": "polycube",
        "cells": cli.cells, "cubes": r.cubes, "cubes_added": r.added, "cubes_removed": r.removed,
        "euler": r.euler, "vertex_distance_max": r.max_distance, "vertex_distance_mean": r.mean_distance,
        "relax": { "flipped_before": relaxed.flipped_before, "flipped_after": relaxed.flipped_after,
                   "outside_band_before": relaxed.outside_before, "outside_band_after": relaxed.outside_after },
        "stretch": { "sweeps": cli.stretch,
                     "l2_before": stretched.l2_before, "l2_after": stretched.l2_after,
                     "flips_before": stretched.flips_before, "flips_after": stretched.flips_after,
                     "after_split": { "l2_before": after_split.l2_before, "l2_after": after_split.l2_after,
                                      "flips_before": after_split.flips_before, "flips_after": after_split.flips_after } },
        "split": { "rounds": split.rounds, "added_vertices": split.added_vertices,
                   "outside_band_after": split.outside_after },
        "vertices_out": fitted.positions.len(), "triangles_out": fitted.triangles.len(),
        "duplicated_vertices": 0, "seam_edges": 0,
        "atlas": layout.size.to_array(), "tiles": layout.patches.iter().map(|p| p.config.class.patch_tiles()).sum::<u32>(),
        "tile": cli.tile, "gutter": cli.gutter, "mip_levels": levels.len(),
        "gutter_protects_box_filtered_levels_up_to": layout.gutter_protects_up_to_level(),
        "gutters_baked_per_level": true,
        "baked_from": cli.texture.as_ref().map_or("signal".to_string(), |p| p.display().to_string()),
        "texel_use": used,
        "time_ms": { "fit": fit_ms, "bake": bake_ms },
    });
    let json = serde_json::to_string_pretty(&report).map_err(err)?;
    match &cli.report {
        Some(p) => write(p, json.as_bytes())?,
        None => println!("{json}"),
    }
    eprintln!(
        "{}: {} cubes, {} cell patches in a {}x{} atlas, texel use {:.3}, {} of {} triangles out of band, {:.0} ms",
        cli.input.display(),
        r.cubes,
        layout.patches.len(),
        layout.size.x,
        layout.size.y,
        used,
        split.outside_after,
        fitted.triangles.len(),
        fit_ms + bake_ms
    );
    Ok(())
}
