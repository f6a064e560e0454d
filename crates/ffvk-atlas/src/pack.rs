//! Chart packing.  Each chart is tried at four proper rotations
//! (minimum-area-rectangle angle + k·90°, never a reflection) and placed
//! first-fit (lowest top edge, then leftmost) by an exact search on the
//! usable texel runs of each row ([`crate::freeruns`]), so conservative
//! footprints stay `padding` texels apart and fill the holes between
//! earlier charts.  The global texel density is maximised by a secant
//! search on the height used, first at half resolution.

use crate::error::{AtlasError, Result};
use crate::freeruns::{FreeRuns, MANY_CHARTS};
use crate::hull::min_rect;
use crate::shape::Shape;
use std::collections::HashMap;
use std::sync::{Arc, Mutex};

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
    /// Final UV (in \[0,1\]²) per chart per chart-vertex.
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
///
/// The density search packs two settings per round in parallel (attempts
/// are independent) and steers by the height used: area scales with
/// density², so the guess moves by sqrt(N / used height).  Two rounds at
/// half resolution bracket the density.  Then, with more than 64 charts,
/// one round at full resolution (two if it leaves over 2 % of the rows
/// empty); otherwise two (three with at most 8 charts, one nearly a
/// rectangle).  The last round also tries the roomiest layout stretched
/// vertically into its empty rows.
pub fn pack(charts: &[ChartInput], scale: &[f64], opt: &PackOptions) -> Result<Packed> {
    // Few charts: first fit's layout depends much on the order (a row of
    // squares, then discs, can leave a whole column empty).  Each order's
    // half-resolution search (a quarter of the cost of a full one) picks
    // the order that covers the most texels; only that one is packed at
    // full resolution.  Small meshes (packing is cheap) pack all three.
    let tris: usize = charts.iter().map(|c| c.1.len()).sum();
    let cover = |p: &Packed| p.texel_density * p.texel_density * p.aspect;
    let outlines = outlines(charts);
    let cache = shape_cache(charts);
    // A few small charts: the minimum rectangle is not always the
    // orientation that fits the square best (a triangle, two triangles);
    // try eight base angles (and, for several charts, the other orders).
    if !charts.is_empty() && charts.len() <= FEW_CHARTS && tris <= TURN_TRIS {
        let mut best: Option<Packed> = None;
        let others = if charts.len() > 1 { &[Order::Rect, Order::Long][..] } else { &[] };
        for &by in (0..TURNS).map(Order::Turned).collect::<Vec<_>>().iter().chain(others) {
            if let Ok(p) = pack_in(charts, &outlines, cache.as_ref(), scale, opt, by, false) {
                if best.as_ref().is_none_or(|b| cover(&p) > cover(b) * (1.0 + 1e-9)) {
                    best = Some(Packed { attempts: p.attempts + best.as_ref().map_or(0, |b| b.attempts), ..p });
                }
            }
        }
        return best.map_or_else(|| pack_in(charts, &outlines, cache.as_ref(), scale, opt, Order::Area, false), Ok);
    }
    if charts.len() <= 1 || charts.len() > FEW_CHARTS {
        return pack_in(charts, &outlines, cache.as_ref(), scale, opt, Order::Area, false);
    }
    let orders = [Order::Area, Order::Rect, Order::Long];
    if tris <= FEW_TRIS || opt.resolution < 256 {
        let mut best: Option<Packed> = None;
        for by in orders {
            if let Ok(p) = pack_in(charts, &outlines, cache.as_ref(), scale, opt, by, false) {
                if best.as_ref().is_none_or(|b| cover(&p) > cover(b) * (1.0 + 1e-9)) {
                    best = Some(Packed { attempts: p.attempts + best.as_ref().map_or(0, |b| b.attempts), ..p });
                }
            }
        }
        return best.map_or_else(|| pack_in(charts, &outlines, cache.as_ref(), scale, opt, Order::Area, false), Ok);
    }
    let mut pick = (Order::Area, f64::NEG_INFINITY);
    for by in orders {
        if let Ok(p) = pack_in(charts, &outlines, cache.as_ref(), scale, opt, by, true) {
            if cover(&p) > pick.1 * (1.0 + 1e-9) {
                pick = (by, cover(&p));
            }
        }
    }
    pack_in(charts, &outlines, cache.as_ref(), scale, opt, pick.0, false)
}

/// How many texels a layout of `charts` would cover, estimated by the
/// half-resolution search (texel_density² · aspect, comparable between
/// chart sets packed with the same options); used to decide whether cutting
/// charts pays for its seams.
pub fn probe_cover(charts: &[ChartInput], scale: &[f64], opt: &PackOptions) -> f64 {
    let cover = |p: &Packed| p.texel_density * p.texel_density * p.aspect;
    let few = charts.len() > 1 && charts.len() <= FEW_CHARTS;
    let orders: &[Order] = if few { &[Order::Area, Order::Rect, Order::Long] } else { &[Order::Area] };
    let probe_only = opt.resolution >= 256;
    let outlines = outlines(charts);
    let cache = shape_cache(charts);
    orders
        .iter()
        .filter_map(|&by| pack_in(charts, &outlines, cache.as_ref(), scale, opt, by, probe_only).ok())
        .map(|p| if probe_only { cover(&p) } else { cover(&p) / 4.0 })
        .fold(0.0, f64::max)
}

/// Chart count above which an attempt remembers where each footprint's
/// search stopped ([`FreeRuns::with_footprint_floors`]).  Measured
/// (instructions, padding 0 / 2): box_longline's 936 charts −60 % / −50 %,
/// regr01's 375 −34 % / −33 %, spider's 152 ±0.4 %, but 3DSMaxExport's 89
/// +3 % and Wuson's 95 +1 % (few repeats, the keys cost more).
const FLOOR_CHARTS: usize = 128;

/// Charts and triangles up to which [`pack`] tries three packing orders.
const FEW_CHARTS: usize = 8;
const FEW_TRIS: usize = 2000;

/// Packing order: largest first by chart area, by bounding-rectangle area,
/// or by the rectangle's long side.
#[derive(Clone, Copy, PartialEq)]
enum Order {
    Area,
    Rect,
    Long,
    /// By area, every base rotation turned by k / TURNS of a quarter turn.
    Turned(u8),
}

/// Base rotations tried for a single chart of at most TURN_TRIS triangles.
const TURNS: u8 = 8;
const TURN_TRIS: usize = 256;

/// Packs in order `by`.  `probe_only`: stops after the half-resolution
/// search and returns no UVs, only its best cover (texel_density² · aspect,
/// in half-resolution units, with the stretch its empty rows allow).
/// Boundary edges of every chart (None: rasterize its triangles), once per
/// chart set: every attempt of every order rasterizes them.
fn outlines(charts: &[ChartInput]) -> Vec<Outline> {
    charts.iter().map(|c| crate::shape::outline(c.1, c.0.len())).collect()
}

/// A chart's boundary edges, if it has a proper outline.
type Outline = Option<Vec<[u32; 2]>>;

fn pack_in(
    charts: &[ChartInput],
    outlines: &[Outline],
    cache: Option<&ShapeCache>,
    scale: &[f64],
    opt: &PackOptions,
    by: Order,
    probe_only: bool,
) -> Result<Packed> {
    let n = opt.resolution as i64;
    if !(1..=16384).contains(&n) {
        return Err(AtlasError::InvalidOption(format!("resolution {n} not in 1..=16384")));
    }
    if !(1.0..=4.0).contains(&opt.max_aspect) {
        return Err(AtlasError::InvalidOption(format!("max aspect {} not in [1, 4]", opt.max_aspect)));
    }
    let rects: Vec<(f64, f64)> = charts.iter().map(|(uv, _)| min_rect(uv)).collect();
    let turn =
        if let Order::Turned(k) = by { f64::from(k) * std::f64::consts::FRAC_PI_2 / f64::from(TURNS) } else { 0.0 };
    let angles: Vec<f64> = rects.iter().map(|r| r.0 + turn).collect();
    let chart_area = |k: usize| {
        let (uv, t) = charts[k];
        t.iter().map(|t| crate::vec3::area2(uv[t[0] as usize], uv[t[1] as usize], uv[t[2] as usize])).sum::<f64>()
            * scale[k]
            * scale[k]
    };
    let area = (0..charts.len()).map(chart_area).sum::<f64>().max(1e-300);
    // Largest charts first (by area at unit density), ties by index.
    let key = |k: usize| match by {
        Order::Area | Order::Turned(_) => chart_area(k),
        Order::Rect => rects[k].1 * scale[k] * scale[k],
        Order::Long => crate::strips::extent(charts[k].0).0 * scale[k],
    };
    let mut order: Vec<usize> = (0..charts.len()).collect();
    order.sort_by(|&a, &b| key(b).total_cmp(&key(a)).then(a.cmp(&b)));
    let pad = opt.padding as usize;
    let job = Job { charts, order, angles, scale, outlines, cache };
    let kmax = opt.max_aspect;
    let mut guess = (0.65 * n as f64 * n as f64 / area).sqrt();
    let mut attempts = 0;
    // Stretch the coarse layout would have room for.
    let mut coarse_room = None;
    if n >= 256 {
        let nc = n / 2;
        // Only the heights of the half-resolution layouts are read: no UVs.
        let mut coarse = Search::new(nc, guess / 2.0, |p: Probe| job.attempt(nc as usize, pad.div_ceil(2), p, false));
        coarse.round(coarse.around(0.03));
        coarse.round(coarse.around(0.01));
        // The steered guess (kept inside the bracket once there is one) is
        // closer than the best fit, which may lie far below the limit.
        guess = 2.0 * coarse.guess;
        // Height grows about with density² (fixed width): the room left at
        // the guessed density.
        let g = coarse.guess;
        coarse_room = coarse.roomiest.map(|(p, used)| (room(p, used, nc, kmax) * (p.s / g).powi(2)).clamp(1.0, kmax));
        attempts += coarse.attempts;
        if probe_only {
            // Nothing fit at the guess (a chart wider than the atlas): back
            // off as the full search does, or the probe would read 0.
            while coarse.roomiest.is_none() && coarse.rounds < 12 && coarse.guess > 1e-12 {
                coarse.round(coarse.around(0.05));
            }
            attempts = coarse.attempts;
            let (s, k) = coarse.roomiest.map_or((0.0, 1.0), |(p, used)| (p.s, room(p, used, nc, kmax)));
            return Ok(Packed { uv: Vec::new(), texel_density: s, aspect: k, attempts });
        }
    }
    let mut fine = Search::new(n, guess, |p: Probe| job.attempt(n as usize, pad, p, true));
    // Many charts (> 64): the height grows nearly continuously with the
    // density, so the half-resolution result carries over and one full
    // round (the plain density and the same stretched into the rows the
    // coarse layout left empty) is enough; more rounds if neither fits.
    if let Some(k) = coarse_room.filter(|_| charts.len() > 64) {
        let s1 = guess * 0.996;
        let plain = Probe { s: s1, k: 1.0, flat: false };
        fine.round([plain, if k > 1.005 { Probe { k, ..plain } } else { Probe { s: s1 * 1.004, ..plain } }]);
        // The coarse estimate fell short by more than 2 % of the rows: one
        // more round, denser and stretched into the empty rows.
        if let Some((p, used)) = fine.roomiest {
            let k = room(p, used, n, kmax);
            if k > p.k * 1.02 {
                let denser = Probe { s: p.s * (k / p.k).sqrt() * 0.997, ..p };
                // No smaller stretch after an overflow here: measured on the
                // wide set, +1 to +2.6 points on three meshes, −0.14 on regr01,
                // and an extra full-resolution round (+28 % processor time on
                // regr01).
                fine.round([denser, Probe { k, ..p }]);
            }
        }
        if let Some(best) = fine.best.take() {
            attempts += fine.attempts;
            return Ok(Packed { uv: best.uv, texel_density: best.probe.s, aspect: best.probe.k, attempts });
        }
    }
    fine.round(fine.around(if n >= 256 { 0.006 } else { 0.03 }));
    // With few charts the height jumps whenever a chart drops to a new row:
    // a slightly lower density, or every chart lying flat (rows of strips
    // and squares that a free choice of rotation breaks), can leave whole
    // rows empty for the stretch below to use.  Only worth a round when
    // some chart is nearly a rectangle (≥ 90 % of its bounding box).
    let boxy = (0..charts.len()).any(|k| chart_area(k) >= 0.9 * rects[k].1 * scale[k] * scale[k]);
    if charts.len() <= 8 && boxy {
        let s1 = fine.best.as_ref().map_or(fine.guess, |b| b.probe.s);
        fine.round([Probe { s: s1, k: 1.0, flat: true }, Probe { s: s1 * 0.97, k: 1.0, flat: false }]);
    }
    // Last round: one more density step, and the roomiest layout stretched
    // into its empty rows.
    let step = fine.around(0.002)[1];
    match fine.roomiest.map(|(p, used)| (p, room(p, used, n, kmax))) {
        Some((p, k)) if k > p.k * 1.005 => {
            let heights = fine.round([step, Probe { k, ..p }]);
            retry_stretch(&mut fine, p, k, heights[1]);
        }
        _ => {
            fine.round(fine.around(0.002));
        }
    }
    // Nothing fit (e.g. a chart wider than the atlas at the guess): back off.
    while fine.best.is_none() && fine.rounds < 24 && fine.guess > 1e-12 {
        fine.round(fine.around(0.05));
    }
    attempts += fine.attempts;
    let Some(best) = fine.best else {
        return Err(AtlasError::PackFailed { charts: charts.len(), resolution: opt.resolution, padding: opt.padding });
    };
    Ok(Packed { uv: best.uv, texel_density: best.probe.s, aspect: best.probe.k, attempts })
}

/// After the layout `p` stretched by `k` into its empty rows came back
/// `height` rows tall: when that overflowed the square (a chart dropped to
/// a new row, as in assimp's empty_mat at padding 2: 1,028 of 1,024 rows),
/// tries smaller stretches, so the rows stay used: k shrunk by the
/// overflow and the midpoint to p's stretch, then (both overflowing) the
/// quarter and the overflow shrink squared.  At most two rounds, and only
/// after an overflow (few charts: the last round of [`pack_in`]).
fn retry_stretch<F: Fn(Probe) -> Attempt + Sync>(fine: &mut Search<F>, p: Probe, k: f64, height: Option<i64>) {
    let n = fine.n as f64;
    let Some(used) = height.filter(|&u| u > fine.n) else { return };
    let shrink = n / used as f64;
    let rounds = [[k * shrink, p.k + 0.5 * (k - p.k)], [k * shrink * shrink, p.k + 0.25 * (k - p.k)]];
    for ks in rounds {
        let ks = ks.map(|x| x.max(p.k));
        if ks.iter().all(|&x| x <= p.k * 1.002) {
            return;
        }
        let heights = fine.round(ks.map(|k| Probe { k, ..p }));
        if heights.iter().any(|h| h.is_some_and(|h| h <= fine.n)) {
            return;
        }
    }
}

/// One packing setting: density, vertical stretch, and whether every chart
/// is kept lying flat (long side horizontal).
#[derive(Debug, Clone, Copy)]
struct Probe {
    s: f64,
    k: f64,
    flat: bool,
}

/// A layout that fits the square.
struct Found {
    probe: Probe,
    uv: Layout,
}

impl Found {
    /// Texels covered, up to the constant chart area: s² · k.
    fn score(&self) -> f64 {
        self.probe.s * self.probe.s * self.probe.k
    }
}

/// Stretch that fills the rows a layout of height `used` leaves empty (at
/// most `kmax`).
fn room(p: Probe, used: i64, n: i64, kmax: f64) -> f64 {
    (p.k * n as f64 / used.max(1) as f64).min(kmax)
}

/// State of the density search.
struct Search<F> {
    n: i64,
    /// Next density to try, and the bracket (fits / does not fit) of plain
    /// probes.
    guess: f64,
    lo: f64,
    hi: f64,
    best: Option<Found>,
    /// Fitting probe and height with the most texels once stretched into
    /// its empty rows (the one to stretch).
    roomiest: Option<(Probe, i64)>,
    rounds: usize,
    attempts: usize,
    try_pack: F,
    t0: std::time::Instant,
}

impl<F: Fn(Probe) -> Attempt + Sync> Search<F> {
    fn new(n: i64, guess: f64, try_pack: F) -> Self {
        Search {
            n,
            guess,
            lo: 0.0,
            hi: f64::INFINITY,
            best: None,
            roomiest: None,
            rounds: 0,
            attempts: 0,
            try_pack,
            t0: std::time::Instant::now(),
        }
    }

    /// Whether a fitting density lies below a failing one.  The height is
    /// not monotone in the density (first fit can find a better layout at a
    /// higher density), so the two can also cross; then there is no bracket.
    fn bracketed(&self) -> bool {
        self.lo > 0.0 && self.hi.is_finite() && self.lo < self.hi
    }

    /// Two plain probes at guess · (1 ± spread), kept inside the bracket.
    fn around(&self, spread: f64) -> [Probe; 2] {
        [1.0 - spread, 1.0 + spread].map(|f| {
            let mut s = self.guess * f;
            if self.bracketed() {
                s = s.clamp(self.lo + 0.1 * (self.hi - self.lo), self.hi - 0.1 * (self.hi - self.lo));
            }
            Probe { s, k: 1.0, flat: false }
        })
    }

    /// Packs both probes in parallel and updates the best layout, the
    /// bracket and the guess; returns the heights used (None: a chart did
    /// not fit at all).
    fn round(&mut self, probes: [Probe; 2]) -> [Option<i64>; 2] {
        let f = &self.try_pack;
        let outcomes = std::thread::scope(|sc| {
            let other = sc.spawn(|| f(probes[1]));
            [f(probes[0]), other.join().unwrap_or(None)]
        });
        self.rounds += 1;
        self.attempts += 2;
        if std::env::var_os("FFVK_ATLAS_TRACE").is_some() {
            let used: Vec<Option<i64>> = outcomes.iter().map(|o| o.as_ref().map(|o| o.0)).collect();
            eprintln!("  pack {}²: {probes:?} → height {used:?} ({:?})", self.n, self.t0.elapsed());
        }
        let n = self.n;
        let heights = [0, 1].map(|i| outcomes[i].as_ref().map(|o| o.0));
        // The plain probe whose height is closest to N steers the guess.
        let mut steer: Option<(f64, f64)> = None;
        for (p, outcome) in probes.into_iter().zip(outcomes) {
            let plain = p.k == 1.0 && !p.flat;
            let Some((used, uv)) = outcome else {
                if plain {
                    self.hi = self.hi.min(p.s);
                }
                continue;
            };
            if plain {
                if used <= n {
                    self.lo = self.lo.max(p.s);
                } else {
                    self.hi = self.hi.min(p.s);
                }
                let off = (used as f64 / n as f64).ln().abs();
                if steer.is_none_or(|(o, _)| off < o) {
                    steer = Some((off, p.s * (n as f64 / used as f64).sqrt()));
                }
            }
            if used <= n {
                let found = Found { probe: p, uv };
                let pot = |p: Probe, used: i64| p.s * p.s * (p.k * n as f64 / used.max(1) as f64);
                if self.roomiest.is_none_or(|(q, u)| pot(p, used) > pot(q, u)) {
                    self.roomiest = Some((p, used));
                }
                if self.best.as_ref().is_none_or(|b| found.score() > b.score()) {
                    self.best = Some(found);
                }
            }
        }
        self.guess = steer.map_or(self.guess * 0.7, |(_, g)| g);
        if self.bracketed() {
            self.guess = self.guess.clamp(self.lo, self.hi);
        }
        heights
    }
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
    /// Boundary edges per chart (None: rasterize its triangles).
    outlines: &'a [Outline],
    /// Footprints already rasterized (few charts only), see [`ShapeCache`].
    cache: Option<&'a ShapeCache>,
}

/// Footprints of one chart at one density, stretch, base angle and atlas
/// width: its rotations, filtered and sorted as [`Job::attempt`] tries them,
/// each with its rows in search order ([`Shape::row_order`], computed once
/// with the footprint: cached footprints are searched again by every order).
type Rotations = Arc<Vec<(Shape, Vec<(usize, i64)>)>>;

/// (chart, atlas width, rotations, base angle, density, stretch bits).
type ShapeKey = (usize, usize, usize, u64, u64, u64);

/// Footprints shared by the packing orders of one [`pack`] or
/// [`probe_cover`] call with few charts: each order's density search starts
/// with the same two densities, so the first round's footprints are the
/// same for every order (rasterizing them is most of a few-chart probe).
/// Footprints are a pure function of the key, so the layouts are the same
/// as without the cache.  With the footprint rows it holds (at most
/// [`CACHE_ROWS`]).
type ShapeCache = Mutex<(HashMap<ShapeKey, Rotations>, usize)>;

/// Footprint rows a [`ShapeCache`] keeps at most (some 40 MB; `pack` at
/// 1024² kept 0.16 M on a hemisphere, 0.76 M on the ten turned orders of a
/// small mesh).
const CACHE_ROWS: usize = 1 << 20;

/// A cache for a set of charts when it pays: with few charts (with many,
/// one order is packed and no density repeats).
fn shape_cache(charts: &[ChartInput]) -> Option<ShapeCache> {
    (charts.len() <= FEW_CHARTS).then(|| Mutex::new((HashMap::new(), 0)))
}

impl Job<'_> {
    /// Packs every chart at density `s`, stretched by `k` vertically, into a
    /// strip `n` wide with gutter `pad`; returns the height used and the UVs.
    /// Each chart takes the first fit (lowest top edge, then leftmost) over
    /// its four rotations (`flat`: only those lying flat).  Without `uvs`
    /// the layout's UVs are left empty (searches that read only heights).
    fn attempt(&self, n: usize, pad: usize, probe: Probe, uvs: bool) -> Attempt {
        let Probe { s, k, flat: landscape } = probe;
        let charts = self.charts;
        let mut free = if charts.len() >= MANY_CHARTS { FreeRuns::with_stacks(n) } else { FreeRuns::new(n) };
        if charts.len() > FLOOR_CHARTS {
            free = free.with_footprint_floors();
        }
        let mut out = vec![Vec::new(); charts.len()];
        let mut used = 0;
        // With many charts (> 64) the smaller half (packed last, mostly into
        // holes) skips the half turns: measured, they rarely change a small
        // chart's first fit, and they cost a quarter of the search.
        let half = if self.order.len() > 64 { self.order.len().div_ceil(2) } else { usize::MAX };
        for (rank, &c) in self.order.iter().enumerate() {
            let nrot = if rank < half { 4 } else { 2 };
            // (top edge, x, y, shape)
            let mut best: Option<(i64, i64, i64, &Shape)> = None;
            let rotations = self.rotations(c, n, nrot, s, k);
            let mut shapes: Vec<&(Shape, _)> = rotations.iter().collect();
            if landscape {
                let flat = shapes.iter().filter(|(sh, _)| sh.w as i32 >= sh.h).count().max(1);
                shapes.truncate(flat);
            }
            for (sh, rows) in shapes {
                let bound = best.as_ref().map_or(i64::MAX, |b| b.0 + 1);
                if let Some((x, y)) = free.find(&sh.rows, rows, sh.w as i64, bound) {
                    let top = y + sh.h as i64;
                    if best.as_ref().is_none_or(|b| (top, x) < (b.0, b.1)) {
                        best = Some((top, x, y, sh));
                    }
                }
            }
            let (top, x, y, sh) = best?;
            free.place(&sh.rows, x, y, pad as i64);
            used = used.max(top);
            if !uvs {
                continue;
            }
            out[c] = sh.local.iter().map(|v| [(v[0] + x as f64) / n as f64, (v[1] + y as f64) / n as f64]).collect();
        }
        Some((used, out))
    }

    /// Chart `c`'s footprints at density `s` and stretch `k` for an atlas
    /// `n` wide: `nrot` quarter turns (flattest first, wider than the atlas
    /// left out), from the cache when another order rasterized them.
    fn rotations(&self, c: usize, n: usize, nrot: usize, s: f64, k: f64) -> Rotations {
        let (uv, t) = self.charts[c];
        let key = (c, n, nrot, self.angles[c].to_bits(), s.to_bits(), k.to_bits());
        let cached = |cache: &ShapeCache| cache.lock().ok().and_then(|m| m.0.get(&key).cloned());
        if let Some(hit) = self.cache.and_then(cached) {
            return hit;
        }
        // Taller than 4 N cannot fit either: the attempt would overflow.
        // Quarter turns 2 and 3 are turns 0 and 1 turned by a half turn
        // (exact on the texel grid, and half the rasterization).
        let mut shapes: Vec<Shape> = (0..nrot.min(2))
            .filter_map(|q| {
                let angle = self.angles[c] + q as f64 * std::f64::consts::FRAC_PI_2;
                match &self.outlines[c] {
                    Some(o) => Shape::from_outline(uv, o, angle, s * self.scale[c], k, 4 * n),
                    None => Shape::new(uv, t, angle, s * self.scale[c], k, 4 * n),
                }
            })
            .filter(|sh| sh.w <= n)
            .collect();
        if nrot == 4 {
            let turned: Vec<Shape> = shapes.iter().map(Shape::half_turned).collect();
            shapes.extend(turned);
        }
        // Flattest rotations first: they tend to give the lowest top edge,
        // so the bound prunes the searches of the others.
        shapes.sort_by_key(|sh| sh.h);
        let shapes: Rotations = Arc::new(
            shapes
                .into_iter()
                .map(|sh| {
                    let order = sh.row_order().1;
                    (sh, order)
                })
                .collect(),
        );
        if let Some(mut m) = self.cache.and_then(|c| c.lock().ok()) {
            let rows: usize = shapes.iter().map(|(sh, _)| sh.rows.len()).sum();
            if m.1 + rows <= CACHE_ROWS {
                m.1 += rows;
                m.0.insert(key, Arc::clone(&shapes));
            }
        }
        shapes
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A chart as (vertex UVs, triangles).
    type Chart = (Vec<[f64; 2]>, Vec<[u32; 3]>);

    /// A few charts of different shapes: squares, a long strip and
    /// triangles.
    fn charts() -> Vec<Chart> {
        let rect = |w: f64, h: f64| (vec![[0.0, 0.0], [w, 0.0], [w, h], [0.0, h]], vec![[0, 1, 2], [0, 2, 3]]);
        let tri = |a: f64| (vec![[0.0, 0.0], [a, 0.0], [0.3 * a, 0.8 * a]], vec![[0, 1, 2]]);
        vec![rect(1.0, 1.0), rect(3.0, 0.4), rect(0.7, 0.7), tri(1.2), tri(0.5), rect(0.5, 1.1)]
    }

    #[test]
    fn shared_footprints_give_the_same_layouts() {
        // The cache only skips rasterizing a footprint another order made at
        // the same key: every order, probe or full, packs the same UVs with
        // and without it, including after the other orders filled it.
        let cs = charts();
        let inputs: Vec<ChartInput> = cs.iter().map(|(uv, t)| (uv.as_slice(), t.as_slice())).collect();
        let scale = vec![1.0; inputs.len()];
        let out = outlines(&inputs);
        let cache = shape_cache(&inputs).expect("few charts are cached");
        for padding in [0, 2] {
            let opt = PackOptions { resolution: 512, padding, max_aspect: 1.1 };
            for by in [Order::Area, Order::Rect, Order::Long, Order::Turned(3)] {
                for probe_only in [true, false] {
                    let plain = pack_in(&inputs, &out, None, &scale, &opt, by, probe_only).unwrap();
                    let shared = pack_in(&inputs, &out, Some(&cache), &scale, &opt, by, probe_only).unwrap();
                    assert_eq!(plain.uv, shared.uv);
                    assert_eq!(plain.texel_density.to_bits(), shared.texel_density.to_bits());
                    assert_eq!(plain.aspect.to_bits(), shared.aspect.to_bits());
                }
            }
        }
        assert!(cache.lock().unwrap().0.len() > inputs.len(), "the orders shared footprints");
    }
}
