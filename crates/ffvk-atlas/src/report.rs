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
    /// Processor time of all threads over the same span (ms; Linux only,
    /// 10 ms resolution): unlike `time_ms` it does not grow when a shared
    /// machine is busy.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cpu_ms: Option<f64>,
}

/// User + system time this process has used so far (all threads, finished
/// ones included), in ms, from `/proc/self/stat`; None where it is absent.
pub fn process_cpu_ms() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // Fields after the command name (which may hold spaces) start with the
    // state (field 3); utime and stime are fields 14 and 15, in the kernel's
    // fixed 100 Hz clock ticks.
    let rest = &stat[stat.rfind(')')? + 1..];
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks = f.get(11)?.parse::<f64>().ok()? + f.get(12)?.parse::<f64>().ok()?;
    Some(ticks * 10.0)
}
