//! A chart as the packer sees it: rotated and scaled into texel units, with
//! the row runs of its conservative footprint.

use crate::raster::conservative_rows;
use crate::rows::Rows;

/// One chart at one rotation and density.
pub struct Shape {
    /// Footprint width in texels.
    pub w: usize,
    /// Footprint height in texels.
    pub h: i32,
    /// Footprint runs per row (closed column ranges), merged.
    pub rows: Rows,
    /// Vertex positions in texels, footprint frame.
    pub local: Vec<[f64; 2]>,
}

impl Shape {
    /// Rotates `uv` by `angle`, scales by `s` texels per unit (and `k`·`s`
    /// vertically) and rasterizes the footprint; None when the footprint
    /// would be wider or taller than `max` texels (it cannot fit, and a
    /// sliver at a high density must not allocate millions of rows).
    pub fn new(uv: &[[f64; 2]], tris: &[[u32; 3]], angle: f64, s: f64, k: f64, max: usize) -> Option<Shape> {
        let (local, w, h) = place(uv, angle, s, k, max)?;
        let mut rows: Vec<Vec<(i64, i64)>> = vec![Vec::new(); h as usize];
        for t in tris {
            conservative_rows(t.map(|v| local[v as usize]), w, h, |y, a, b| rows[y as usize].push((a, b)));
        }
        rows.iter_mut().for_each(merge);
        Some(Shape { w: w as usize, h: h as i32, rows: Rows::from(&rows[..]), local })
    }

    /// The same footprint as [`Shape::new`], rasterized from the chart's
    /// outline (`outline`: its boundary edges, see [`outline`]) instead of
    /// its triangles.  The texels a closed region touches in a row are those
    /// its boundary touches plus those between boundary crossings of the
    /// row's two grid lines (even-odd rule; the chart's map is injective), so
    /// the cost grows with the perimeter, not with the triangles times the
    /// rows they span (most of a probe's or a fine chart's work).
    pub fn from_outline(
        uv: &[[f64; 2]],
        outline: &[[u32; 2]],
        angle: f64,
        s: f64,
        k: f64,
        max: usize,
    ) -> Option<Shape> {
        let (local, w, h) = place(uv, angle, s, k, max)?;
        // Every run goes into one list (row, first, last), bucketed by row
        // afterwards: each row then gets one allocation of its merged size
        // instead of growing a vector per row (the allocator was a fifth of
        // few-chart meshes' profile).
        let mut runs: Vec<(i64, i64, i64)> = Vec::with_capacity(4 * outline.len());
        let mut cross: Vec<(i64, f64)> = Vec::with_capacity(2 * outline.len());
        for e in outline {
            let (a, b) = (local[e[0] as usize], local[e[1] as usize]);
            segment_rows(a, b, w, h, |y, x0, x1| runs.push((y, x0, x1)));
            // Crossings of the grid lines y = j, half open so that a vertex
            // on a line counts once for the two edges through it.
            let (lo, hi) = if a[1] <= b[1] { (a, b) } else { (b, a) };
            let j0 = (ifloor(lo[1]) + 1).max(0);
            let j1 = ifloor(hi[1]).min(h);
            for j in j0..=j1 {
                let y = j as f64;
                if lo[1] < y && y <= hi[1] {
                    cross.push((j, lo[0] + (hi[0] - lo[0]) * (y - lo[1]) / (hi[1] - lo[1])));
                }
            }
        }
        // By grid line, then x: a counting sort by line and a sort of each
        // line's few crossings (sorting the whole list was a tenth of a
        // few-chart mesh's profile).
        sort_by_line(&mut cross, h as usize + 1);
        let eps = 1e-7;
        for pair in cross.chunk_by(|p, q| p.0 == q.0) {
            for inside in pair.chunks_exact(2) {
                let (j, x0, x1) = (inside[0].0, inside[0].1, inside[1].1);
                let a = ifloor(x0 - eps).max(0);
                let b = ifloor(x1 + eps).min(w - 1);
                // Line j is the top of row j − 1 and the bottom of row j.
                for y in [j - 1, j] {
                    if (0..h).contains(&y) && a <= b {
                        runs.push((y, a, b));
                    }
                }
            }
        }
        Some(Shape { w: w as usize, h: h as i32, rows: bucket_rows(&runs, h as usize), local })
    }

    /// The same chart turned by a half turn.  The texel grid is symmetric
    /// under it, so the conservative footprint of the turned chart is this
    /// footprint turned (texel (x, y) → (w−1−x, h−1−y)), with the same size:
    /// no second rasterization.
    pub fn half_turned(&self) -> Shape {
        let w = self.w as i64;
        let mut runs = Vec::with_capacity(self.rows.iter().map(<[_]>::len).sum());
        let mut start = Vec::with_capacity(self.rows.len() + 1);
        start.push(0);
        for r in self.rows.iter().rev() {
            runs.extend(r.iter().rev().map(|&(a, b)| (w - 1 - b, w - 1 - a)));
            start.push(runs.len() as u32);
        }
        let rows = Rows::from_parts(runs, start);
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

/// Vertex positions rotated by `angle`, scaled (`s`, `k`·`s` vertically)
/// and moved into the footprint frame, with the footprint's width and
/// height; None when wider or taller than `max` texels.
fn place(uv: &[[f64; 2]], angle: f64, s: f64, k: f64, max: usize) -> Option<(Vec<[f64; 2]>, i64, i64)> {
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
    Some((local, wf.floor() as i64 + 1, hf.floor() as i64 + 1))
}

/// Conservative rows of segment a–b: per texel row y, the closed range of
/// texels whose square touches the segment (clipped to the row's strip,
/// with the same margins as [`conservative_rows`]).
fn segment_rows(a: [f64; 2], b: [f64; 2], w: i64, h: i64, mut emit: impl FnMut(i64, i64, i64)) {
    let eps = 1e-7;
    let (lo, hi) = if a[1] <= b[1] { (a, b) } else { (b, a) };
    let y0 = ifloor(lo[1] - eps).max(0);
    let y1 = ifloor(hi[1] + eps).min(h - 1);
    let dy = hi[1] - lo[1];
    let at = |y: f64| if dy > 0.0 { lo[0] + (hi[0] - lo[0]) * ((y - lo[1]) / dy).clamp(0.0, 1.0) } else { lo[0] };
    for y in y0..=y1 {
        let (s0, s1) = (y as f64 - eps, y as f64 + 1.0 + eps);
        let (xa, xb) = if dy > 0.0 { (at(s0.max(lo[1])), at(s1.min(hi[1]))) } else { (a[0], b[0]) };
        let (x0, x1) = (xa.min(xb), xa.max(xb));
        let a = ifloor(x0 - eps).max(0);
        let b = ifloor(x1 + eps).min(w - 1);
        if a <= b {
            emit(y, a, b);
        }
    }
}

/// Boundary edges of a chart with `nv` vertices (chart-vertex pairs of
/// triangle edges whose reverse is in no other triangle), for
/// [`Shape::from_outline`].  None when an edge is used twice in one
/// direction or a vertex index is out of range (not an oriented manifold
/// chart): then the even-odd rule does not hold and the triangles are
/// rasterized instead.
pub fn outline(tris: &[[u32; 3]], nv: usize) -> Option<Vec<[u32; 2]>> {
    // Outgoing edges bucketed by their first vertex (counting sort).
    let mut start = vec![0u32; nv + 1];
    for t in tris {
        for &v in t {
            *start.get_mut(v as usize + 1)? += 1;
        }
    }
    for i in 0..nv {
        start[i + 1] += start[i];
    }
    let mut fill = start.clone();
    let mut to = vec![0u32; 3 * tris.len()];
    for t in tris {
        for k in 0..3 {
            let a = t[k] as usize;
            to[fill[a] as usize] = t[(k + 1) % 3];
            fill[a] += 1;
        }
    }
    let out_of = |v: u32| &to[start[v as usize] as usize..start[v as usize + 1] as usize];
    let mut out = Vec::new();
    for a in 0..nv as u32 {
        let outs = out_of(a);
        for (i, &b) in outs.iter().enumerate() {
            if outs[..i].contains(&b) {
                return None;
            }
            if !out_of(b).contains(&a) {
                out.push([a, b]);
            }
        }
    }
    Some(out)
}

/// Runs (row, first, last) with rows in 0..h, bucketed by row (counting
/// sort), each row sorted and merged, into one flat list.
fn bucket_rows(runs: &[(i64, i64, i64)], h: usize) -> Rows {
    let mut start = vec![0usize; h + 1];
    for r in runs {
        start[r.0 as usize + 1] += 1;
    }
    for i in 0..h {
        start[i + 1] += start[i];
    }
    let mut fill = start.clone();
    let mut flat = vec![(0i64, 0i64); runs.len()];
    for &(y, a, b) in runs {
        flat[fill[y as usize]] = (a, b);
        fill[y as usize] += 1;
    }
    // Merge each row, then move it down over what earlier rows' merging
    // freed (a row never grows, so the write position stays behind).
    let mut out_start = Vec::with_capacity(h + 1);
    out_start.push(0u32);
    let mut end = 0;
    for y in 0..h {
        let n = merge_slice(&mut flat[start[y]..start[y + 1]]);
        flat.copy_within(start[y]..start[y] + n, end);
        end += n;
        out_start.push(end as u32);
    }
    flat.truncate(end);
    Rows::from_parts(flat, out_start)
}

/// ⌊v⌋ as an integer, as `v.floor() as i64` for every v: truncation
/// for v ≥ 0 (the footprint frame's coordinates are positive), which
/// compiles to one conversion instead of a call to libm's floor.
fn ifloor(v: f64) -> i64 {
    if v >= 0.0 {
        v as i64
    } else {
        v.floor() as i64
    }
}

/// Sorts crossings (line in 0..=lines, x) by line, then x.
fn sort_by_line(cross: &mut Vec<(i64, f64)>, lines: usize) {
    let mut start = vec![0usize; lines + 2];
    for c in cross.iter() {
        start[c.0 as usize + 1] += 1;
    }
    for i in 0..=lines {
        start[i + 1] += start[i];
    }
    let mut fill = start.clone();
    let mut sorted = vec![(0i64, 0.0f64); cross.len()];
    for &c in cross.iter() {
        sorted[fill[c.0 as usize]] = c;
        fill[c.0 as usize] += 1;
    }
    for w in start.windows(2) {
        sorted[w[0]..w[1]].sort_unstable_by(|p, q| p.1.total_cmp(&q.1));
    }
    *cross = sorted;
}

/// Sorts and merges overlapping or adjacent runs in place.
fn merge(runs: &mut Vec<(i64, i64)>) {
    let n = merge_slice(runs);
    runs.truncate(n);
}

/// Sorts and merges overlapping or adjacent runs to the front of `runs`;
/// returns how many there are.
fn merge_slice(runs: &mut [(i64, i64)]) -> usize {
    runs.sort_unstable();
    let mut n = 0;
    for i in 0..runs.len() {
        let (a, b) = runs[i];
        if n > 0 && a <= runs[n - 1].1 + 1 {
            runs[n - 1].1 = runs[n - 1].1.max(b);
        } else {
            runs[n] = (a, b);
            n += 1;
        }
    }
    n
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ifloor_is_floor() {
        for v in [-3.5, -1.0, -1e-9, -0.0, 0.0, 1e-9, 0.999_999, 1.0, 2.5, 1e12, f64::NAN, f64::INFINITY] {
            assert_eq!(ifloor(v), v.floor() as i64, "{v}");
        }
    }

    #[test]
    fn crossings_sort_by_line_then_x() {
        let mut c: Vec<(i64, f64)> = vec![(2, 0.5), (0, 3.0), (2, -1.0), (1, 0.0), (0, 1.0), (2, 0.25)];
        let mut want = c.clone();
        want.sort_by(|p, q| p.0.cmp(&q.0).then(p.1.total_cmp(&q.1)));
        sort_by_line(&mut c, 3);
        assert_eq!(c, want);
    }

    /// A jittered grid with a notch and a hole cut out (concave, not a
    /// disc): the outline footprint must equal the triangle footprint at
    /// every rotation, density and stretch (the packer's disjointness and
    /// its quality both rest on it).
    #[test]
    fn outline_footprint_equals_triangle_footprint() {
        let mut seed = 99u64;
        let mut rnd = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let n = 12u32;
        let uv: Vec<[f64; 2]> =
            (0..=n).flat_map(|j| (0..=n).map(move |i| (i, j))).map(|(i, j)| [f64::from(i), f64::from(j)]).collect();
        let uv: Vec<[f64; 2]> = uv.iter().map(|p| [p[0] + 0.3 * rnd(), p[1] + 0.3 * rnd()]).collect();
        let id = |i: u32, j: u32| j * (n + 1) + i;
        let mut tris = Vec::new();
        for j in 0..n {
            for i in 0..n {
                let notch = i >= 4 && j >= 7;
                let hole = (2..4).contains(&i) && (2..5).contains(&j);
                if !notch && !hole {
                    tris.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
                    tris.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
                }
            }
        }
        let o = outline(&tris, uv.len()).expect("oriented chart");
        for step in 0..40 {
            let angle = f64::from(step) * 0.37;
            let s = 0.3 + 0.2 * f64::from(step % 9);
            let k = if step % 3 == 0 { 1.07 } else { 1.0 };
            let a = Shape::new(&uv, &tris, angle, s, k, 1 << 20).unwrap();
            let b = Shape::from_outline(&uv, &o, angle, s, k, 1 << 20).unwrap();
            assert_eq!((a.w, a.h), (b.w, b.h));
            assert_eq!(a.rows, b.rows, "angle {angle} s {s} k {k}");
            // The flat rows turned twice come back unchanged.
            assert_eq!(b.half_turned().half_turned().rows, b.rows);
        }
    }
}
