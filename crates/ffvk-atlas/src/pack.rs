//! Chart packing on a texel bitmap: each chart is tried at four proper
//! rotations (minimum-area-rectangle angle + k·90°, never a reflection), its
//! conservative footprint dilated by the padding must not touch any placed
//! footprint, and placement is first-fit (lowest bottom edge, then left).
//! The global texel density is maximised by bisection.

use crate::error::{AtlasError, Result};
use crate::raster::conservative_rows;

/// Packing parameters.
#[derive(Debug, Clone, Copy)]
pub struct PackOptions {
    /// Atlas width = height in texels.
    pub resolution: u32,
    /// Gutter between chart footprints, in texels.
    pub padding: u32,
}

/// Result of packing: per chart rotation angle, scale and texel offset.
#[derive(Debug, Clone)]
pub struct Packed {
    /// Final UV (in [0,1]²) per chart per chart-vertex.
    pub uv: Vec<Vec<[f64; 2]>>,
    /// Texels per UV unit of the chart input (before per-chart scales).
    pub texel_density: f64,
    /// Number of packing attempts made by the bisection.
    pub attempts: usize,
}

struct Shape {
    w: i64,
    h: i64,
    rows: Vec<Vec<(i64, i64)>>, // dilated mask runs per row, row index r - pad
    foot: Vec<Vec<(i64, i64)>>, // footprint runs per row
    area: i64,                  // footprint texel count
    local: Vec<[f64; 2]>,       // vertex positions in texels, footprint frame
}

/// Minimum-area bounding rectangle direction of a point set (convex hull +
/// rotating edges), as an angle in radians.
fn min_rect_angle(pts: &[[f64; 2]]) -> f64 {
    let hull = convex_hull(pts);
    let mut best = (f64::INFINITY, 0.0);
    for i in 0..hull.len() {
        let (a, b) = (hull[i], hull[(i + 1) % hull.len()]);
        let ang = (b[1] - a[1]).atan2(b[0] - a[0]);
        let (c, s) = (ang.cos(), ang.sin());
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in &hull {
            let q = [c * p[0] + s * p[1], -s * p[0] + c * p[1]];
            for d in 0..2 {
                lo[d] = lo[d].min(q[d]);
                hi[d] = hi[d].max(q[d]);
            }
        }
        let area = (hi[0] - lo[0]) * (hi[1] - lo[1]);
        if area < best.0 - 1e-12 * area.abs() {
            best = (area, -ang);
        }
    }
    best.1
}

fn convex_hull(pts: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut p = pts.to_vec();
    p.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    p.dedup();
    if p.len() < 3 {
        return p;
    }
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    let mut h: Vec<[f64; 2]> = Vec::new();
    for pass in 0..2 {
        let start = h.len();
        let it: Box<dyn Iterator<Item = &[f64; 2]>> =
            if pass == 0 { Box::new(p.iter()) } else { Box::new(p.iter().rev()) };
        for &q in it {
            while h.len() >= start + 2 && cross(h[h.len() - 2], h[h.len() - 1], q) <= 0.0 {
                h.pop();
            }
            h.push(q);
        }
        h.pop();
    }
    h
}

fn shape(uv: &[[f64; 2]], tris: &[[u32; 3]], angle: f64, s: f64, pad: i64) -> Shape {
    let (c, si) = (angle.cos(), angle.sin());
    let mut local: Vec<[f64; 2]> =
        uv.iter().map(|p| [s * (c * p[0] - si * p[1]), s * (si * p[0] + c * p[1])]).collect();
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in &local {
        for d in 0..2 {
            lo[d] = lo[d].min(p[d]);
            hi[d] = hi[d].max(p[d]);
        }
    }
    // Shift so the chart starts a hair inside texel 0 (avoids touching a
    // texel boundary that would add a whole column of footprint).
    for p in &mut local {
        p[0] -= lo[0] - 1e-6;
        p[1] -= lo[1] - 1e-6;
    }
    let w = ((hi[0] - lo[0]) + 2e-6).floor() as i64 + 1;
    let h = ((hi[1] - lo[1]) + 2e-6).floor() as i64 + 1;
    let mut row_runs: Vec<Vec<(i64, i64)>> = vec![Vec::new(); h as usize];
    for t in tris {
        conservative_rows(t.map(|v| local[v as usize]), w, h, |y, a, b| row_runs[y as usize].push((a, b)));
    }
    for r in &mut row_runs {
        merge(r, 0);
    }
    let foot = row_runs.clone();
    // Dilated mask (Chebyshev radius pad): per row, union of the runs of
    // rows within pad, each widened by pad.
    let mut rows = Vec::with_capacity((h + 2 * pad) as usize);
    for r in -pad..h + pad {
        let mut runs: Vec<(i64, i64)> = ((r - pad).max(0)..=(r + pad).min(h - 1))
            .flat_map(|y| row_runs[y as usize].iter().map(|&(a, b)| (a - pad, b + pad)))
            .collect();
        merge(&mut runs, 0);
        rows.push(runs);
    }
    let area = foot.iter().flatten().map(|(a, b)| b - a + 1).sum();
    Shape { w, h, rows, foot, area, local }
}

/// Sorts and merges overlapping or adjacent runs in place.
fn merge(runs: &mut Vec<(i64, i64)>, gap: i64) {
    runs.sort_unstable();
    let mut out: Vec<(i64, i64)> = Vec::with_capacity(runs.len());
    for &(a, b) in runs.iter() {
        match out.last_mut() {
            Some(l) if a <= l.1 + 1 + gap => l.1 = l.1.max(b),
            _ => out.push((a, b)),
        }
    }
    *runs = out;
}

struct Atlas {
    n: i64,
    /// Height of the strip (packing measures the height actually used).
    height: i64,
    words: usize,
    bits: Vec<u64>,
    /// Longest run of free texels per row: a cheap necessary condition
    /// that lets the search skip rows that are too full.
    maxfree: Vec<i64>,
}

impl Atlas {
    /// Highest set bit in [a, b] of row y, if any.
    fn last_set(&self, y: i64, a: i64, b: i64) -> Option<i64> {
        let row = &self.bits[y as usize * self.words..(y as usize + 1) * self.words];
        let (wa, wb) = ((a / 64) as usize, (b / 64) as usize);
        for wi in (wa..=wb).rev() {
            let mut m = row[wi];
            if wi == wb {
                let sh = 63 - (b % 64);
                m = (m << sh) >> sh;
            }
            if wi == wa {
                m &= !0u64 << (a % 64);
            }
            if m != 0 {
                return Some(wi as i64 * 64 + 63 - m.leading_zeros() as i64);
            }
        }
        None
    }

    /// Ok if the shape fits at (x, y); Err(next x worth trying) otherwise.
    /// Rows are checked starting with `hot` (the row that collided last
    /// time: collisions are spatially coherent), and on a collision the x
    /// skip slides that run to the first gap where it fits.
    fn fits(&self, s: &Shape, pad: i64, x: i64, y: i64, hot: &mut usize) -> std::result::Result<(), i64> {
        let nrows = s.rows.len();
        for i in 0..nrows {
            let ri = (*hot + i) % nrows;
            let ay = y + ri as i64 - pad;
            if ay < 0 || ay >= self.height {
                continue;
            }
            for &(c0, c1) in &s.rows[ri] {
                let (a, b) = ((x + c0).max(0), (x + c1).min(self.n - 1));
                if a > b {
                    continue;
                }
                if let Some(mut k) = self.last_set(ay, a, b) {
                    *hot = ri;
                    let mut nx = k - c0 + 1;
                    while nx + s.w <= self.n {
                        let (a, b) = ((nx + c0).max(0), (nx + c1).min(self.n - 1));
                        match self.last_set(ay, a, b) {
                            Some(k2) if a <= b => {
                                k = k2;
                                nx = k - c0 + 1;
                            }
                            _ => break,
                        }
                    }
                    return Err(nx);
                }
            }
        }
        Ok(())
    }

    /// First fit minimising (bottom edge, x); stops early past `bound`.
    fn search(&self, s: &Shape, pad: i64, bound: i64) -> Option<(i64, i64)> {
        // Footprint rows ordered by decreasing widest run: the most
        // demanding rows reject a y fastest.
        let need: Vec<(usize, i64)> = {
            let mut v: Vec<(usize, i64)> = s
                .foot
                .iter()
                .enumerate()
                .map(|(r, runs)| (r, runs.iter().map(|(a, b)| b - a + 1).max().unwrap_or(0)))
                .collect();
            v.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
            v
        };
        let mut hot = 0;
        for y in 0..=(self.height - s.h) {
            if y + s.h >= bound {
                return None;
            }
            if need.iter().any(|&(r, l)| self.maxfree[y as usize + r] < l) {
                continue;
            }
            let mut x = 0;
            while x + s.w <= self.n {
                match self.fits(s, pad, x, y, &mut hot) {
                    Ok(()) => return Some((x, y)),
                    Err(nx) => x = nx.max(x + 1),
                }
            }
        }
        None
    }

    fn update_maxfree(&mut self, y: usize) {
        let row = &self.bits[y * self.words..(y + 1) * self.words];
        let (mut best, mut cur) = (0i64, 0i64);
        for (wi, &word) in row.iter().enumerate() {
            let bits = (self.n as usize - wi * 64).min(64);
            if word == 0 {
                cur += bits as i64;
                best = best.max(cur);
                continue;
            }
            for b in 0..bits {
                if word >> b & 1 == 0 {
                    cur += 1;
                    best = best.max(cur);
                } else {
                    cur = 0;
                }
            }
        }
        self.maxfree[y] = best;
    }

    fn place(&mut self, s: &Shape, x: i64, y: i64) {
        for (fy, runs) in s.foot.iter().enumerate() {
            let row = (y as usize + fy) * self.words;
            for &(a, b) in runs {
                for ax in (x + a) as usize..=(x + b) as usize {
                    self.bits[row + ax / 64] |= 1u64 << (ax % 64);
                }
            }
            self.update_maxfree(y as usize + fy);
        }
    }
}

/// One chart for packing: vertex UVs and triangles (chart-vertex triples).
pub type ChartInput<'a> = (&'a [[f64; 2]], &'a [[u32; 3]]);

/// Packs charts (vertex UVs at unit density, triangles as chart-vertex
/// triples).  `scale[k]` multiplies chart k before packing.
pub fn pack(charts: &[ChartInput], scale: &[f64], opt: &PackOptions) -> Result<Packed> {
    let n = opt.resolution as i64;
    if !(1..=16384).contains(&n) {
        return Err(AtlasError::InvalidOption(format!("resolution {n} not in 1..=16384")));
    }
    let angles: Vec<f64> = charts.iter().map(|(uv, _)| min_rect_angle(uv)).collect();
    let area: f64 = charts
        .iter()
        .zip(scale)
        .map(|((uv, t), s)| {
            t.iter().map(|t| crate::vec3::area2(uv[t[0] as usize], uv[t[1] as usize], uv[t[2] as usize])).sum::<f64>()
                * s
                * s
        })
        .sum::<f64>()
        .max(1e-300);
    // One attempt packs into a strip N wide and 2N high and reports the
    // height used, which tells how far the density can grow (secant-like
    // update) instead of a blind pass/fail bisection.
    let try_pack = |s: f64| -> Option<(i64, Vec<Vec<[f64; 2]>>)> {
        let pad = opt.padding as i64;
        let mut shapes: Vec<(usize, [Shape; 4])> = charts
            .iter()
            .enumerate()
            .map(|(k, (uv, t))| {
                let rot =
                    |q: usize| shape(uv, t, angles[k] + q as f64 * std::f64::consts::FRAC_PI_2, s * scale[k], pad);
                (k, [rot(0), rot(1), rot(2), rot(3)])
            })
            .collect();
        shapes.sort_by(|a, b| {
            let key = |s: &[Shape; 4]| (s[0].area, s[0].h.max(s[0].w));
            key(&b.1).cmp(&key(&a.1)).then(a.0.cmp(&b.0))
        });
        let words = (n as usize).div_ceil(64);
        let height = 2 * n;
        let mut atlas =
            Atlas { n, height, words, bits: vec![0; words * height as usize], maxfree: vec![n; height as usize] };
        let mut out = vec![Vec::new(); charts.len()];
        let mut used = 0;
        for (k, rots) in &shapes {
            let mut best: Option<(i64, i64, i64, usize)> = None;
            for (q, sh) in rots.iter().enumerate() {
                if sh.w > n || sh.h > height {
                    continue;
                }
                let bound = best.map_or(i64::MAX, |b| b.0 + 1);
                if let Some((x, y)) = atlas.search(sh, pad, bound) {
                    let key = (y + sh.h, x);
                    if best.is_none_or(|b| key < (b.0, b.1)) {
                        best = Some((key.0, x, y, q));
                    }
                }
            }
            let (bottom, x, y, q) = best?;
            used = used.max(bottom);
            let sh = &rots[q];
            atlas.place(sh, x, y);
            out[*k] = sh.local.iter().map(|p| [(p[0] + x as f64) / n as f64, (p[1] + y as f64) / n as f64]).collect();
        }
        Some((used, out))
    };
    // Start from the density that would fill 80% of the square, then move
    // by sqrt(N / used height) (area scales with density²), keeping the
    // densest layout that fits; a few bisection steps polish the result.
    let mut s = (0.8 * n as f64 * n as f64 / area).sqrt();
    let (mut lo, mut hi) = (0.0f64, f64::INFINITY);
    let mut result = None;
    let mut attempts = 0;
    for _ in 0..40 {
        if attempts >= 8 && result.is_some() {
            break;
        }
        attempts += 1;
        let Some((used, uv)) = try_pack(s) else {
            hi = hi.min(s);
            s *= 0.7;
            continue;
        };
        if used <= n {
            lo = s;
            result = Some(uv);
        } else {
            hi = hi.min(s);
        }
        let guess = s * (n as f64 / used as f64).sqrt();
        s = if hi.is_finite() && lo > 0.0 {
            if hi / lo < 1.004 {
                break;
            }
            guess.clamp(lo + 0.25 * (hi - lo), lo + 0.75 * (hi - lo))
        } else if used <= n {
            guess.max(s * 1.001)
        } else {
            guess.min(s * 0.999)
        };
        if s < 1e-12 {
            break;
        }
    }
    let Some(result) = result else {
        return Err(AtlasError::PackFailed { charts: charts.len(), resolution: opt.resolution, padding: opt.padding });
    };
    Ok(Packed { uv: result, texel_density: lo, attempts })
}
