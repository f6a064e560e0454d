//! Chart packing.  Each chart is tried at four proper rotations
//! (minimum-area-rectangle angle + k·90°, never a reflection) and placed
//! first-fit (lowest top edge, then leftmost) by an exact search on the
//! usable texel runs of each row ([`crate::freeruns`]), so conservative
//! footprints stay `padding` texels apart and fill the holes between
//! earlier charts.  The global texel density is maximised by a secant
//! search on the height used, first at half resolution.

use crate::error::{AtlasError, Result};
use crate::freeruns::FreeRuns;
use crate::hull::min_rect_angle;
use crate::shape::Shape;

/// Packing parameters.
#[derive(Debug, Clone, Copy)]
pub struct PackOptions {
    /// Atlas width = height in texels.
    pub resolution: u32,
    /// Gutter between chart footprints, in texels.
    pub padding: u32,
    /// Largest vertical stretch of the whole layout (≥ 1) used to fill the
    /// square when the last row of charts leaves rows empty; 1 disables.
    /// A stretch k raises the L2 stretch of a conformal chart by the factor
    /// √((k + 1/k) / 2) (1.0023 for k = 1.1).
    pub max_aspect: f64,
}

/// Result of packing: final UVs per chart.
#[derive(Debug, Clone)]
pub struct Packed {
    /// Final UV (in [0,1]²) per chart per chart-vertex.
    pub uv: Vec<Vec<[f64; 2]>>,
    /// Texels per UV unit of the chart input (before per-chart scales).
    pub texel_density: f64,
    /// Vertical stretch applied to the layout.
    pub aspect: f64,
    /// Number of packing attempts made by the density search.
    pub attempts: usize,
}

/// One chart for packing: vertex UVs and triangles (chart-vertex triples).
pub type ChartInput<'a> = (&'a [[f64; 2]], &'a [[u32; 3]]);

/// UVs per chart per chart-vertex.
type Layout = Vec<Vec<[f64; 2]>>;

/// A packing attempt's outcome: height used and UVs.
type Attempt = Option<(i64, Layout)>;

/// Packs charts (vertex UVs at unit density, triangles as chart-vertex
/// triples).  `scale[k]` multiplies chart k before packing.
pub fn pack(charts: &[ChartInput], scale: &[f64], opt: &PackOptions) -> Result<Packed> {
    let n = opt.resolution as i64;
    if !(1..=16384).contains(&n) {
        return Err(AtlasError::InvalidOption(format!("resolution {n} not in 1..=16384")));
    }
    if !(1.0..=4.0).contains(&opt.max_aspect) {
        return Err(AtlasError::InvalidOption(format!("max aspect {} not in [1, 4]", opt.max_aspect)));
    }
    let angles: Vec<f64> = charts.iter().map(|(uv, _)| min_rect_angle(uv)).collect();
    let chart_area = |k: usize| {
        let (uv, t) = charts[k];
        t.iter().map(|t| crate::vec3::area2(uv[t[0] as usize], uv[t[1] as usize], uv[t[2] as usize])).sum::<f64>()
            * scale[k]
            * scale[k]
    };
    let area = (0..charts.len()).map(chart_area).sum::<f64>().max(1e-300);
    // Largest charts first (by area at unit density), ties by index.
    let mut order: Vec<usize> = (0..charts.len()).collect();
    order.sort_by(|&a, &b| chart_area(b).total_cmp(&chart_area(a)).then(a.cmp(&b)));
    let pad = opt.padding as usize;
    let job = Job { charts, order, angles, scale };
    let at = |res: i64, pad: usize, s: f64, k: f64, landscape: bool| job.attempt(res as usize, pad, s, k, landscape);
    // Coarse search at half resolution (a quarter of the rows per attempt)
    // brackets the density; two full-resolution rounds then settle it.
    let mut attempts = 0;
    let guess = (0.65 * n as f64 * n as f64 / area).sqrt();
    let mut s0 = guess;
    // (Few charts: attempts are cheap, a wider full-resolution search is
    // as fast.)
    let few = charts.len() <= 32;
    if n >= 256 && !few {
        let nc = n / 2;
        let coarse =
            search(nc, guess / 2.0, 0.03, 4, 1.01, 1.0, &mut attempts, |s| at(nc, pad.div_ceil(2), s, 1.0, false));
        if let Some(f) = coarse {
            s0 = 2.0 * f.s;
        }
    }
    let kmax = opt.max_aspect;
    let fine = |s0: f64, spread: f64, rounds: usize, attempts: &mut usize| {
        search(n, s0, spread, rounds, 1.004, kmax, attempts, |s| at(n, pad, s, 1.0, false))
    };
    let (spread, rounds) = if few { (0.03, 3) } else { (0.006, 2) };
    let Some(mut best) = fine(s0, spread, rounds, &mut attempts).or_else(|| fine(s0 * 0.7, 0.05, 16, &mut attempts))
    else {
        return Err(AtlasError::PackFailed { charts: charts.len(), resolution: opt.resolution, padding: opt.padding });
    };
    // With few charts the height jumps when a chart drops to a new row, so
    // a slightly lower density that leaves rows empty can win once the
    // layout is stretched to fill them: scan a few lower densities.
    if few {
        // Also try every chart lying flat (long side horizontal): rows of
        // strips and squares that the free choice of rotation can break.
        let s1 = best.s;
        for probes in [[(1.0, true), (0.985, true)], [(0.97, false), (0.94, false)]] {
            let probes = probes.map(|(f, l)| (s1 * f, l));
            if let Some(c) = pair(&mut attempts, probes, |s, l| at(n, pad, s, 1.0, l), n, kmax) {
                if c.score(n, kmax) > best.score(n, kmax) {
                    best = c;
                }
            }
        }
    }
    // Stretch the layout vertically into the empty rows (re-packed, so
    // gutters stay exact) when that fits.
    let mut aspect = 1.0;
    let k = (n as f64 / best.used as f64).min(kmax);
    if k > 1.005 {
        let (s1, l, mut uv) = (best.s, best.landscape, best.uv);
        let probes = [(s1, k), (s1 * 0.995, k)];
        let outcomes = std::thread::scope(|sc| {
            let other = sc.spawn(|| at(n, pad, probes[1].0, probes[1].1, l));
            [at(n, pad, probes[0].0, probes[0].1, l), other.join().unwrap_or(None)]
        });
        attempts += 2;
        let mut s_final = s1;
        for (&(ps, pk), o) in probes.iter().zip(outcomes) {
            if let Some((u, l)) = o {
                if u <= n && ps * ps * pk > s_final * s_final * aspect {
                    (s_final, aspect, uv) = (ps, pk, l);
                }
            }
        }
        return Ok(Packed { uv, texel_density: s_final, aspect, attempts });
    }
    Ok(Packed { uv: best.uv, texel_density: best.s, aspect, attempts })
}

/// A layout that fits: its density, height used and UVs.
struct Found {
    s: f64,
    /// Whether every chart was kept lying flat.
    landscape: bool,
    used: i64,
    uv: Layout,
}

impl Found {
    /// Texel area it would cover once stretched (by at most `kmax`) to
    /// fill the square: s² · k.
    fn score(&self, n: i64, kmax: f64) -> f64 {
        self.s * self.s * (n as f64 / self.used as f64).min(kmax)
    }
}

/// Packs two (density, lying flat) settings in parallel; the
/// better-scoring layout that fits.
fn pair(
    attempts: &mut usize,
    probes: [(f64, bool); 2],
    try_pack: impl Fn(f64, bool) -> Attempt + Sync,
    n: i64,
    kmax: f64,
) -> Option<Found> {
    let outcomes = std::thread::scope(|sc| {
        let other = sc.spawn(|| try_pack(probes[1].0, probes[1].1));
        [try_pack(probes[0].0, probes[0].1), other.join().unwrap_or(None)]
    });
    *attempts += 2;
    if std::env::var_os("FFVK_ATLAS_TRACE").is_some() {
        let used: Vec<Option<i64>> = outcomes.iter().map(|o| o.as_ref().map(|o| o.0)).collect();
        eprintln!("  pack {n}² scan: {probes:?} → height {used:?}");
    }
    probes
        .iter()
        .zip(outcomes)
        .filter_map(|(&(s, landscape), o)| o.filter(|o| o.0 <= n).map(|(used, uv)| Found { s, landscape, used, uv }))
        .max_by(|a, b| a.score(n, kmax).total_cmp(&b.score(n, kmax)))
}

/// Density search: two densities per round, packed in parallel (attempts
/// are independent), around a secant guess — area scales with density², so
/// the guess moves by sqrt(N / used height).  Keeps the fitting layout with
/// the best [`Found::score`]; stops after `rounds` rounds once one fits, or
/// once fitting and failing densities are within the ratio `tol`.
#[allow(clippy::too_many_arguments)]
fn search(
    n: i64,
    mut guess: f64,
    mut spread: f64,
    rounds: usize,
    tol: f64,
    kmax: f64,
    attempts: &mut usize,
    try_pack: impl Fn(f64) -> Attempt + Sync,
) -> Option<Found> {
    let (mut lo, mut hi) = (0.0f64, f64::INFINITY);
    let mut best: Option<Found> = None;
    let t0 = std::time::Instant::now();
    for round in 0..16 {
        if (round >= rounds && best.is_some()) || guess < 1e-12 {
            break;
        }
        let probes = [guess * (1.0 - spread), guess * (1.0 + spread)].map(|p| {
            if hi.is_finite() && lo > 0.0 {
                p.clamp(lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo))
            } else {
                p
            }
        });
        let outcomes = std::thread::scope(|sc| {
            let other = sc.spawn(|| try_pack(probes[1]));
            [try_pack(probes[0]), other.join().unwrap_or(None)]
        });
        *attempts += 2;
        if std::env::var_os("FFVK_ATLAS_TRACE").is_some() {
            let used: Vec<Option<i64>> = outcomes.iter().map(|o| o.as_ref().map(|o| o.0)).collect();
            eprintln!(
                "  pack {n}²: density {:.5} / {:.5} → height {used:?} ({:?})",
                probes[0],
                probes[1],
                t0.elapsed()
            );
        }
        // The probe whose height is closest to N steers the next guess.
        let mut steer: Option<(f64, f64)> = None;
        for (&p, outcome) in probes.iter().zip(outcomes) {
            let Some((used, uv)) = outcome else {
                hi = hi.min(p);
                continue;
            };
            let off = (used as f64 / n as f64).ln().abs();
            if steer.is_none_or(|(o, _)| off < o) {
                steer = Some((off, p * (n as f64 / used as f64).sqrt()));
            }
            if used <= n {
                lo = lo.max(p);
                let f = Found { s: p, landscape: false, used, uv };
                if best.as_ref().is_none_or(|b| f.score(n, kmax) > b.score(n, kmax)) {
                    best = Some(f);
                }
            } else {
                hi = hi.min(p);
            }
        }
        guess = steer.map_or(guess * 0.7, |(_, g)| g);
        if hi.is_finite() && lo > 0.0 {
            if hi / lo < tol {
                break;
            }
            guess = guess.clamp(lo, hi);
            spread = spread.min(0.25 * (hi / lo - 1.0));
        }
    }
    best
}
/// What every packing attempt shares.
struct Job<'a> {
    charts: &'a [ChartInput<'a>],
    /// Packing order (largest first).
    order: Vec<usize>,
    /// Base rotation per chart.
    angles: Vec<f64>,
    /// Per-chart scale.
    scale: &'a [f64],
}

impl Job<'_> {
    /// Packs every chart at density `s`, stretched by `k` vertically, into a
    /// strip `n` wide with gutter `pad`; returns the height used and the UVs.
    /// Each chart takes the first fit (lowest top edge, then leftmost) over
    /// its four rotations (`landscape`: only those lying flat).
    fn attempt(&self, n: usize, pad: usize, s: f64, k: f64, landscape: bool) -> Attempt {
        let (charts, angles, scale) = (self.charts, &self.angles, self.scale);
        let mut free = FreeRuns::new(n);
        let mut out = vec![Vec::new(); charts.len()];
        let mut used = 0;
        for &c in &self.order {
            let (uv, t) = charts[c];
            // (top edge, x, y, shape)
            let mut best: Option<(i64, i64, i64, Shape)> = None;
            // Flattest rotations first: they tend to give the lowest top
            // edge, so the bound prunes the searches of the others.
            let mut shapes: Vec<Shape> = (0..4)
                .map(|q| Shape::new(uv, t, angles[c] + q as f64 * std::f64::consts::FRAC_PI_2, s * scale[c], k))
                .collect();
            shapes.sort_by_key(|sh| sh.h);
            if landscape {
                let flat = shapes.iter().filter(|sh| sh.w as i32 >= sh.h).count().max(1);
                shapes.truncate(flat);
            }
            for sh in shapes {
                let (_, rows) = sh.row_order();
                let bound = best.as_ref().map_or(i64::MAX, |b| b.0 + 1);
                if let Some((x, y)) = free.find(&sh.rows, &rows, sh.w as i64, bound) {
                    let top = y + sh.h as i64;
                    if best.as_ref().is_none_or(|b| (top, x) < (b.0, b.1)) {
                        best = Some((top, x, y, sh));
                    }
                }
            }
            let (top, x, y, sh) = best?;
            free.place(&sh.rows, x, y, pad as i64);
            used = used.max(top);
            out[c] = sh.local.iter().map(|v| [(v[0] + x as f64) / n as f64, (v[1] + y as f64) / n as f64]).collect();
        }
        Some((used, out))
    }
}
