//! JSON report written by `--report`.

use crate::mesh::MeshStats;
use crate::metrics::Metrics;
use serde::Serialize;

/// Everything the CLI reports about one run.
#[derive(Debug, Clone, Serialize)]
pub struct Report {
    /// Input file.
    pub input: String,
    /// "atlas" or "score".
    pub mode: &'static str,
    /// Input mesh statistics (atlas mode).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mesh: Option<MeshStats>,
    /// Atlas resolution.
    pub resolution: u32,
    /// Gutter in texels.
    pub padding: u32,
    /// Highest mip level the gutter protects (p / 2^level ≥ 1); null if p = 0.
    pub padding_protects_mip_levels_up_to: Option<u32>,
    /// Charts by method: [lscm, planar, tutte].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub chart_methods: Option<[usize; 3]>,
    /// Vertical stretch the packer gave the layout (atlas mode; 1 = square
    /// texels).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub aspect: Option<f64>,
    /// Independent metrics of the output UVs.
    pub metrics: Metrics,
    /// Charting + parametrization + packing time (ms), excluding file I/O.
    pub time_ms: f64,
}
