//! `ffvk-atlas`: texture atlas generation for arbitrary triangle meshes.
//!
//! Pipeline: [`io`] reads OBJ/STL/PLY/OFF → [`mesh::Mesh`] validates and
//! builds topology → [`charts`] grows charts (or [`cut`] makes one disc per
//! component) → [`param`] flattens each chart with LSCM and refines it with
//! [`arap`], splitting charts that would flip or overlap → [`merge`] joins
//! neighbours when the seam saved is worth the stretch added → [`pack`]
//! places charts first-fit with rotations on usable texel runs
//! ([`freeruns`]) → [`metrics`] scores the result independently.
//!
//! Degenerate triangles (repeated vertex, area ≤ 1e-14·diag², or height
//! ≤ 1e-7·longest edge) are not charted: all three corners get the UV of
//! one of their vertices in an adjacent chart, so they cover no texels and
//! cannot flip or overlap.

pub mod arap;
pub mod bake;
pub mod charts;
pub mod core_rect;
pub mod cut;
pub mod error;
pub mod freeruns;
pub mod glue;
pub mod hull;
pub mod io;
pub mod layout;
pub mod merge;
pub mod mesh;
pub mod metrics;
pub mod pack;
pub mod param;
pub mod raster;
pub mod report;
pub mod rowmax;
pub mod rows;
pub mod shape;
pub mod solver;
pub mod stacks;
pub mod strips;
pub mod topo;
pub mod vec3;

pub use error::{AtlasError, Result};

use charts::ChartOptions;
use mesh::Mesh;
use param::{ChartUv, Method, Mode};

/// Options of [`generate`].
#[derive(Debug, Clone)]
pub struct Options {
    /// Atlas resolution (square).
    pub resolution: u32,
    /// Gutter in texels between charts.
    pub padding: u32,
    /// Cut every component into a single disc instead of charting.
    pub single_chart: bool,
    /// Charting parameters.
    pub charts: ChartOptions,
    /// Largest vertical stretch of the packed layout used to fill the square
    /// (see [`pack::PackOptions::max_aspect`]); 1 keeps texels square.
    pub max_aspect: f64,
}

impl Default for Options {
    fn default() -> Self {
        Options { resolution: 1024, padding: 2, single_chart: false, charts: ChartOptions::default(), max_aspect: 1.1 }
    }
}

/// A finished atlas.
#[derive(Debug, Clone)]
pub struct Atlas {
    /// UV per triangle corner, in \[0,1\]².
    pub corner_uv: Vec<[[f64; 2]; 3]>,
    /// Chart id per triangle (u32::MAX for degenerate triangles).
    pub face_chart: Vec<u32>,
    /// Number of charts.
    pub charts: usize,
    /// Charts flattened by LSCM / planar projection / Tutte.
    pub methods: [usize; 3],
    /// Texels per (stretch-scaled) 3D unit chosen by the packer.
    pub texel_density: f64,
    /// Vertical stretch of the layout chosen by the packer (1 = square
    /// texels).
    pub aspect: f64,
    /// Packing attempts.
    pub pack_attempts: usize,
}

/// Smallest and largest atlas resolution (for generation and for scoring:
/// the utilization raster holds resolution² texels).
pub const RESOLUTIONS: std::ops::RangeInclusive<u32> = 8..=16384;

/// Checks an atlas resolution against [`RESOLUTIONS`].
pub fn check_resolution(resolution: u32) -> Result<()> {
    if !RESOLUTIONS.contains(&resolution) {
        return Err(AtlasError::InvalidOption(format!(
            "resolution {resolution} not in {}..={}",
            RESOLUTIONS.start(),
            RESOLUTIONS.end()
        )));
    }
    Ok(())
}

/// Checks a real-valued option is finite and within `[lo, hi]`.
pub fn check_real(name: &str, v: f64, lo: f64, hi: f64) -> Result<()> {
    if !v.is_finite() || v < lo || v > hi {
        let range = if hi == f64::MAX { format!("a finite number >= {lo}") } else { format!("in [{lo}, {hi}]") };
        return Err(AtlasError::InvalidOption(format!("{name} {v} must be {range}")));
    }
    Ok(())
}

impl Options {
    /// Checks every option before any work starts.
    pub fn validate(&self) -> Result<()> {
        check_resolution(self.resolution)?;
        if self.padding > self.resolution / 4 {
            return Err(AtlasError::InvalidOption(format!("padding {} too large", self.padding)));
        }
        check_real("max aspect", self.max_aspect, 1.0, 4.0)?;
        self.charts.validate()
    }
}

/// Runs charting, parametrization and packing.
pub fn generate(mesh: &Mesh, opt: &Options) -> Result<Atlas> {
    opt.validate()?;
    let trace = std::env::var_os("FFVK_ATLAS_TRACE").is_some();
    let t0 = std::time::Instant::now();
    let (groups, adj) = if opt.single_chart {
        cut::cut_to_discs(mesh)
    } else {
        (charts::build_charts(mesh, &opt.charts), mesh.adj.clone())
    };
    if trace {
        eprintln!("charting {:?}", t0.elapsed());
    }
    let mode = if opt.single_chart { Mode::Single } else { Mode::Charts };
    let mut charts: Vec<ChartUv> = Vec::new();
    for g in groups {
        charts.extend(param::parametrize(mesh, &adj, g, mode));
    }
    if trace {
        eprintln!("param {:?} ({} charts)", t0.elapsed(), charts.len());
    }
    if !opt.single_chart {
        charts = merge::merge_charts(mesh, &adj, charts, mode, &opt.charts);
        if trace {
            eprintln!("merge {:?} ({} charts)", t0.elapsed(), charts.len());
        }
        charts = strips::split_slivers(mesh, &adj, charts, mode);
        let split = strips::split_long(mesh, &adj, charts.clone());
        // Cutting adds seams: with few charts (where a probe is cheap) keep
        // the cut charts only when they pack clearly better.
        charts = if split.len() != charts.len() && split.len() <= PROBE_MAX_CHARTS {
            let (whole, cut) = (probe(&charts, opt), probe(&split, opt));
            if trace {
                eprintln!("split long: cover {whole:.4e} whole, {cut:.4e} cut");
            }
            if cut > SPLIT_MIN_GAIN * whole {
                split
            } else {
                charts
            }
        } else {
            split
        };
        if trace {
            eprintln!("split long {:?} ({} charts)", t0.elapsed(), charts.len());
        }
        if charts.len() <= strips::FEW_CHARTS {
            // A few charts are compared well enough at a quarter of the
            // resolution (the probe packs at half of what it is given).
            let coarse = Options { resolution: (opt.resolution / 2).max(256), ..opt.clone() };
            // Probe cover (s² k) at which the uncut charts fill FEW_DENSE of
            // the square.
            let dense = strips::FEW_DENSE / fill_per_cover(&charts, &coarse);
            let few = strips::split_few(mesh, &adj, charts.clone(), SPLIT_MIN_GAIN, dense, |cs| probe(cs, &coarse));
            // The coarse probe cannot hold a 2-texel gutter exactly: the
            // chosen set must also pack better at half resolution.
            if few.len() != charts.len() && probe(&few, opt) > SPLIT_MIN_GAIN * probe(&charts, opt) {
                charts = few;
            }
            if trace {
                eprintln!("split few {:?} ({} charts)", t0.elapsed(), charts.len());
            }
        }
    }
    // Sander et al.: per-chart scale ∝ (stretch energy / area)^(1/4)
    // minimises the global L2 stretch for a fixed total texture area.
    let scale: Vec<f64> = charts.iter().map(chart_stretch_scale).collect();
    let tris: Vec<&[[u32; 3]]> = charts.iter().map(|c| c.topo.corners.as_slice()).collect();
    let inputs: Vec<pack::ChartInput> = charts.iter().zip(&tris).map(|(c, t)| (c.uv.as_slice(), *t)).collect();
    let packed = pack::pack(
        &inputs,
        &scale,
        &pack::PackOptions { resolution: opt.resolution, padding: opt.padding, max_aspect: opt.max_aspect },
    )?;
    if trace {
        eprintln!("pack {:?} ({} attempts)", t0.elapsed(), packed.attempts);
    }
    let nf = mesh.triangles.len();
    let mut corner_uv = vec![[[0.0; 2]; 3]; nf];
    let mut face_chart = vec![u32::MAX; nf];
    // UV of a welded vertex in the first chart that contains it (for
    // collapsing degenerate triangles onto).
    let mut vertex_uv: Vec<Option<[f64; 2]>> = vec![None; mesh.positions.len()];
    let mut methods = [0usize; 3];
    for (ci, (c, uv)) in charts.iter().zip(&packed.uv).enumerate() {
        methods[match c.method {
            Method::Lscm => 0,
            Method::Planar => 1,
            Method::Tutte => 2,
        }] += 1;
        for (i, &f) in c.topo.faces.iter().enumerate() {
            face_chart[f as usize] = ci as u32;
            for k in 0..3 {
                let p = uv[c.topo.corners[i][k] as usize];
                corner_uv[f as usize][k] = p;
                vertex_uv[mesh.wv(f as usize, k) as usize].get_or_insert(p);
            }
        }
    }
    for f in 0..nf {
        if face_chart[f] == u32::MAX {
            let p = (0..3).find_map(|k| vertex_uv[mesh.wv(f, k) as usize]).unwrap_or([0.0, 0.0]);
            corner_uv[f] = [p; 3];
        }
    }
    Ok(Atlas {
        corner_uv,
        face_chart,
        charts: charts.len(),
        methods,
        texel_density: packed.texel_density,
        aspect: packed.aspect,
        pack_attempts: packed.attempts,
    })
}

/// Chart count up to which cutting long charts is checked by a packing probe.
const PROBE_MAX_CHARTS: usize = 64;
/// Cut charts are kept when they cover this much more than the whole ones.
const SPLIT_MIN_GAIN: f64 = 1.02;

/// Texels a half-resolution packing probe of `cs` covers (comparable
/// between chart sets of one mesh).
fn probe(cs: &[ChartUv], opt: &Options) -> f64 {
    let popt = pack::PackOptions { resolution: opt.resolution, padding: opt.padding, max_aspect: opt.max_aspect };
    let scale: Vec<f64> = cs.iter().map(chart_stretch_scale).collect();
    let inputs: Vec<pack::ChartInput> = cs.iter().map(|c| (c.uv.as_slice(), c.topo.corners.as_slice())).collect();
    pack::probe_cover(&inputs, &scale, &popt)
}

/// Fraction of the square per unit of [`probe`] cover: the charts' UV
/// area (at their packing scales) over the probe's square.
fn fill_per_cover(cs: &[ChartUv], opt: &Options) -> f64 {
    let area: f64 = cs
        .iter()
        .map(|c| {
            let uv = |v: u32| c.uv[v as usize];
            let a: f64 = c.topo.corners.iter().map(|t| vec3::area2(uv(t[0]), uv(t[1]), uv(t[2]))).sum();
            a * chart_stretch_scale(c).powi(2)
        })
        .sum();
    let half = f64::from(opt.resolution / 2);
    area / (half * half)
}

/// (E / A)^(1/4) where E is the chart's L2 stretch energy and A its area.
fn chart_stretch_scale(c: &ChartUv) -> f64 {
    let (mut e, mut a) = (0.0, 0.0);
    for t in &c.topo.corners {
        let q = t.map(|v| c.topo.pos[v as usize]);
        let p = t.map(|v| c.uv[v as usize]);
        let a2 = vec3::area2(p[0], p[1], p[2]);
        let a3 = 0.5 * vec3::norm(vec3::cross(vec3::sub(q[1], q[0]), vec3::sub(q[2], q[0])));
        if a2 <= 0.0 || a3 <= 0.0 {
            continue;
        }
        let comb =
            |c1: f64, c2: f64, c3: f64| [0, 1, 2].map(|d| (q[0][d] * c1 + q[1][d] * c2 + q[2][d] * c3) / (2.0 * a2));
        let ss = comb(p[1][1] - p[2][1], p[2][1] - p[0][1], p[0][1] - p[1][1]);
        let st = comb(p[2][0] - p[1][0], p[0][0] - p[2][0], p[1][0] - p[0][0]);
        e += a3 * 0.5 * (vec3::dot(ss, ss) + vec3::dot(st, st));
        a += a3;
    }
    if e > 0.0 && a > 0.0 {
        (e / a).powf(0.25)
    } else {
        1.0
    }
}

/// Mip levels whose footprint stays separated: padding p protects level l
/// while p / 2^l ≥ 1, i.e. levels 0..=floor(log2 p).  None for p = 0.
pub fn protected_mip_levels(padding: u32) -> Option<u32> {
    (padding > 0).then(|| 31 - padding.leading_zeros())
}

#[cfg(test)]
mod tests {
    #[test]
    fn mip_protection_rule() {
        assert_eq!(super::protected_mip_levels(0), None);
        assert_eq!(super::protected_mip_levels(1), Some(0));
        assert_eq!(super::protected_mip_levels(2), Some(1));
        assert_eq!(super::protected_mip_levels(7), Some(2));
        assert_eq!(super::protected_mip_levels(8), Some(3));
    }
}
