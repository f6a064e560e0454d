//! A chart as the packer sees it: rotated and scaled into texel units, with
//! the row runs of its conservative footprint.

use crate::raster::conservative_rows;

/// One chart at one rotation and density.
pub struct Shape {
    /// Footprint width in texels.
    pub w: usize,
    /// Footprint height in texels.
    pub h: i32,
    /// Footprint runs per row (closed column ranges), merged.
    pub rows: Vec<Vec<(i64, i64)>>,
    /// Vertex positions in texels, footprint frame.
    pub local: Vec<[f64; 2]>,
}

impl Shape {
    /// Rotates `uv` by `angle`, scales by `s` texels per unit (and `k`·`s`
    /// vertically) and rasterizes the footprint; None when the footprint
    /// would be wider or taller than `max` texels (it cannot fit, and a
    /// sliver at a high density must not allocate millions of rows).
    pub fn new(uv: &[[f64; 2]], tris: &[[u32; 3]], angle: f64, s: f64, k: f64, max: usize) -> Option<Shape> {
        let (c, si) = (angle.cos(), angle.sin());
        let mut local: Vec<[f64; 2]> =
            uv.iter().map(|p| [s * (c * p[0] - si * p[1]), k * s * (si * p[0] + c * p[1])]).collect();
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in &local {
            for d in 0..2 {
                lo[d] = lo[d].min(p[d]);
                hi[d] = hi[d].max(p[d]);
            }
        }
        // Start a hair inside texel 0 so the extreme vertex does not touch a
        // texel boundary and add a whole column or row of footprint.
        for p in &mut local {
            p[0] -= lo[0] - 1e-6;
            p[1] -= lo[1] - 1e-6;
        }
        let (wf, hf) = ((hi[0] - lo[0]) + 2e-6, (hi[1] - lo[1]) + 2e-6);
        if !(wf < max as f64 && hf < max as f64) {
            return None;
        }
        let (w, h) = (wf.floor() as i64 + 1, hf.floor() as i64 + 1);
        let mut rows: Vec<Vec<(i64, i64)>> = vec![Vec::new(); h as usize];
        for t in tris {
            conservative_rows(t.map(|v| local[v as usize]), w, h, |y, a, b| rows[y as usize].push((a, b)));
        }
        for r in &mut rows {
            merge(r);
        }
        Some(Shape { w: w as usize, h: h as i32, rows, local })
    }

    /// The same chart turned by a half turn.  The texel grid is symmetric
    /// under it, so the conservative footprint of the turned chart is this
    /// footprint turned (texel (x, y) → (w−1−x, h−1−y)), with the same size:
    /// no second rasterization.
    pub fn half_turned(&self) -> Shape {
        let w = self.w as i64;
        let rows =
            self.rows.iter().rev().map(|r| r.iter().rev().map(|&(a, b)| (w - 1 - b, w - 1 - a)).collect()).collect();
        let (wf, hf) = (self.w as f64, f64::from(self.h));
        let local = self.local.iter().map(|p| [wf - p[0], hf - p[1]]).collect();
        Shape { w: self.w, h: self.h, rows, local }
    }

    /// Widest run, and the rows in test order with their widest run: the
    /// widest row first, then the others spread out (bottom, top, middle,
    /// quarters, …), because rows far apart reject a wrong position after
    /// fewer tests than neighbouring rows, which see the same obstacles.
    pub fn row_order(&self) -> (i64, Vec<(usize, i64)>) {
        let widest = |r: usize| self.rows[r].iter().map(|(a, b)| b - a + 1).max().unwrap_or(0);
        let h = self.rows.len();
        let first = (0..h).max_by_key(|&r| (widest(r), std::cmp::Reverse(r))).unwrap_or(0);
        let mut order = vec![(first, widest(first))];
        let mut seen = vec![false; h];
        seen[first] = true;
        let mut push = |r: usize, order: &mut Vec<(usize, i64)>| {
            if r < h && !seen[r] {
                seen[r] = true;
                order.push((r, widest(r)));
            }
        };
        push(0, &mut order);
        push(h.saturating_sub(1), &mut order);
        // Midpoints of ever finer subdivisions.
        let mut step = h.next_power_of_two();
        while step > 1 {
            let mut r = step / 2;
            while r < h {
                push(r, &mut order);
                r += step;
            }
            step /= 2;
        }
        (widest(first), order)
    }
}

/// Sorts and merges overlapping or adjacent runs in place.
fn merge(runs: &mut Vec<(i64, i64)>) {
    runs.sort_unstable();
    let mut out: Vec<(i64, i64)> = Vec::with_capacity(runs.len());
    for &(a, b) in runs.iter() {
        match out.last_mut() {
            Some(l) if a <= l.1 + 1 => l.1 = l.1.max(b),
            _ => out.push((a, b)),
        }
    }
    *runs = out;
}
