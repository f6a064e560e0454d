//! UV quality metrics, deliberately independent of the atlas algorithm: the
//! input is only positions, triangles and per-corner UVs, so the same code
//! scores this crate's output and other tools' (e.g. xatlas) output.
//!
//! Definitions
//! * charts: connected components of triangles sharing an edge (vertices
//!   welded by exact 3D position) whose UVs agree at both endpoints;
//! * seam: an edge shared by faces whose UVs differ there; the seam fraction
//!   is seam length / total length of all (welded) edges;
//! * mirrored chart: total signed UV area negative, i.e. the texture would
//!   appear mirrored on the front side defined by the triangle winding;
//! * flip: a triangle whose UV orientation disagrees with its chart's;
//! * overlap: a pair of UV triangles whose interiors intersect;
//! * utilization: texel centres ((i+½)/N, (j+½)/N) covered by a triangle / N²;
//! * stretch: Sander et al. 2001 L2 (area-weighted RMS of singular values
//!   of the texture→surface Jacobian) and L∞ (largest singular value), both
//!   normalised by sqrt(Σ UV area / Σ 3D area) so 1.0 is optimal;
//! * angle distortion: area-weighted mean |UV angle − 3D angle| in degrees.
//!
//! Triangles with zero 3D area (or slivers, by the same rule as
//! [`DEGENERATE_RATIO`]) carry no stretch/orientation and are skipped.

use serde::Serialize;

/// A triangle whose height is below this fraction of its longest edge (or
/// whose area is below 1e-14 of the squared bounding diagonal) is degenerate.
pub const DEGENERATE_RATIO: f64 = 1e-7;

/// Scores of one UV layout.
#[derive(Debug, Clone, Default, Serialize, PartialEq)]
pub struct Metrics {
    /// Number of triangles scored.
    pub triangles: usize,
    /// Triangles skipped as degenerate in 3D.
    pub degenerate_triangles: usize,
    /// Charts found from UV connectivity.
    pub charts: usize,
    /// Seam length / total edge length.
    pub seam_fraction: f64,
    /// Covered texel centres / N².
    pub utilization: f64,
    /// Atlas resolution used for utilization.
    pub resolution: u32,
    /// Overlapping UV triangle pairs.
    pub overlaps: usize,
    /// Triangles oriented against their chart.
    pub flips: usize,
    /// Non-degenerate 3D triangles with zero UV area.
    pub collapsed_uv_triangles: usize,
    /// Charts with negative total signed UV area.
    pub mirrored_charts: usize,
    /// Triangles with a UV outside \[0,1\]².
    pub out_of_range_triangles: usize,
    /// Normalised L2 stretch (1.0 optimal).
    pub stretch_l2: f64,
    /// Normalised L∞ stretch (1.0 optimal).
    pub stretch_linf: f64,
    /// Area-weighted mean absolute angle error in degrees.
    pub angle_distortion_deg: f64,
}

/// Computes all metrics.  `uv[f][k]` is the UV of corner k of triangle f.
/// The resolution must be in [`crate::RESOLUTIONS`] (the utilization raster
/// holds resolution² texels), as for generation.
pub fn score(pos: &[[f64; 3]], tris: &[[u32; 3]], uv: &[[[f64; 2]; 3]], resolution: u32) -> crate::Result<Metrics> {
    crate::check_resolution(resolution)?;
    let nt = tris.len().min(uv.len());
    let mut m = Metrics { triangles: nt, resolution, ..Metrics::default() };
    let weld = weld(pos);
    let sub = |a: [f64; 3], b: [f64; 3]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let cross =
        |a: [f64; 3], b: [f64; 3]| [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for p in pos {
        for d in 0..3 {
            lo[d] = lo[d].min(p[d]);
            hi[d] = hi[d].max(p[d]);
        }
    }
    let diag2 = if pos.is_empty() { 0.0 } else { dot(sub(hi, lo), sub(hi, lo)) };
    let p3 = |f: usize, k: usize| pos[tris[f][k] as usize];
    let a3: Vec<f64> = (0..nt)
        .map(|f| {
            let n = cross(sub(p3(f, 1), p3(f, 0)), sub(p3(f, 2), p3(f, 0)));
            let len = dot(n, n).sqrt();
            let longest = (0..3)
                .map(|k| dot(sub(p3(f, (k + 1) % 3), p3(f, k)), sub(p3(f, (k + 1) % 3), p3(f, k))))
                .fold(0.0, f64::max);
            if len <= DEGENERATE_RATIO * longest || 0.5 * len <= 1e-14 * diag2 || !len.is_finite() {
                0.0
            } else {
                0.5 * len
            }
        })
        .collect();
    let a2: Vec<f64> = (0..nt).map(|f| signed_area(uv[f])).collect();
    m.degenerate_triangles = a3.iter().filter(|&&a| a == 0.0).count();

    // Edges grouped by welded endpoints; sorting keeps this deterministic.
    let mut he: Vec<(u32, u32, usize, usize)> = Vec::with_capacity(3 * nt);
    for (f, t) in tris.iter().enumerate().take(nt) {
        for k in 0..3 {
            let (a, b) = (weld[t[k] as usize], weld[t[(k + 1) % 3] as usize]);
            if a != b {
                he.push((a.min(b), a.max(b), f, k));
            }
        }
    }
    he.sort_unstable();
    let mut uf: Vec<usize> = (0..nt).collect();
    let (mut total_len, mut seam_len) = (0.0, 0.0);
    let uv_at = |f: usize, w: u32| (0..3).find(|&k| weld[tris[f][k] as usize] == w).map(|k| uv[f][k]);
    let mut i = 0;
    while i < he.len() {
        let mut j = i;
        while j < he.len() && (he[j].0, he[j].1) == (he[i].0, he[i].1) {
            j += 1;
        }
        let (f0, k0) = (he[i].2, he[i].3);
        let l = dot(sub(p3(f0, (k0 + 1) % 3), p3(f0, k0)), sub(p3(f0, (k0 + 1) % 3), p3(f0, k0))).sqrt();
        total_len += l;
        let mut seam = false;
        for e in &he[i + 1..j] {
            let same = uv_at(f0, he[i].0) == uv_at(e.2, he[i].0) && uv_at(f0, he[i].1) == uv_at(e.2, he[i].1);
            if same {
                union(&mut uf, f0, e.2);
            } else {
                seam = true;
            }
        }
        if seam {
            seam_len += l;
        }
        i = j;
    }
    m.seam_fraction = if total_len > 0.0 { seam_len / total_len } else { 0.0 };

    // Charts and orientation.
    let roots: Vec<usize> = (0..nt).map(|f| find(&mut uf, f)).collect();
    let mut chart_area = std::collections::BTreeMap::<usize, f64>::new();
    for f in 0..nt {
        let e = chart_area.entry(roots[f]).or_default();
        if a3[f] > 0.0 {
            *e += a2[f];
        }
    }
    m.charts = chart_area.len();
    m.mirrored_charts = chart_area.values().filter(|&&a| a < 0.0).count();
    for f in 0..nt {
        if a3[f] == 0.0 {
            continue;
        }
        let s = chart_area[&roots[f]];
        if a2[f] == 0.0 {
            m.collapsed_uv_triangles += 1;
        } else if (a2[f] > 0.0) != (s >= 0.0) {
            m.flips += 1;
        }
    }
    m.out_of_range_triangles =
        (0..nt).filter(|&f| uv[f].iter().any(|p| !(0.0..=1.0).contains(&p[0]) || !(0.0..=1.0).contains(&p[1]))).count();

    // Stretch (Sander 2001) and angle distortion.
    let (mut sum3, mut sum2, mut l2sum, mut linf, mut ang, mut angw) = (0.0, 0.0, 0.0, 0.0f64, 0.0, 0.0);
    for f in 0..nt {
        let a = a2[f];
        if a3[f] == 0.0 || a == 0.0 || !a.is_finite() {
            continue;
        }
        let [q1, q2, q3] = [p3(f, 0), p3(f, 1), p3(f, 2)];
        let [[s1, t1], [s2, t2], [s3, t3]] = uv[f];
        let comb = |c1: f64, c2: f64, c3: f64| [0, 1, 2].map(|d| (q1[d] * c1 + q2[d] * c2 + q3[d] * c3) / (2.0 * a));
        let ss = comb(t2 - t3, t3 - t1, t1 - t2);
        let st = comb(s3 - s2, s1 - s3, s2 - s1);
        let (ea, eb, ec) = (dot(ss, ss), dot(ss, st), dot(st, st));
        let big = (0.5 * (ea + ec + ((ea - ec).powi(2) + 4.0 * eb * eb).sqrt())).sqrt();
        l2sum += a3[f] * 0.5 * (ea + ec);
        linf = linf.max(big);
        sum3 += a3[f];
        sum2 += a.abs();
        for k in 0..3 {
            let u = |x: [f64; 2], y: [f64; 2]| [y[0] - x[0], y[1] - x[1]];
            let (e1, e2) = (u(uv[f][k], uv[f][(k + 1) % 3]), u(uv[f][k], uv[f][(k + 2) % 3]));
            let auv = (e1[0] * e2[1] - e1[1] * e2[0]).abs().atan2(e1[0] * e2[0] + e1[1] * e2[1]);
            let (g1, g2) = (sub(p3(f, (k + 1) % 3), p3(f, k)), sub(p3(f, (k + 2) % 3), p3(f, k)));
            let c = cross(g1, g2);
            let a3d = dot(c, c).sqrt().atan2(dot(g1, g2));
            ang += a3[f] * (auv - a3d).abs();
        }
        angw += 3.0 * a3[f];
    }
    if sum3 > 0.0 {
        let norm = (sum2 / sum3).sqrt();
        m.stretch_l2 = (l2sum / sum3).sqrt() * norm;
        m.stretch_linf = linf * norm;
        m.angle_distortion_deg = (ang / angw).to_degrees();
    }
    m.utilization = utilization(uv, resolution);
    m.overlaps = overlaps(uv, &a2);
    Ok(m)
}

fn signed_area(t: [[f64; 2]; 3]) -> f64 {
    0.5 * ((t[1][0] - t[0][0]) * (t[2][1] - t[0][1]) - (t[1][1] - t[0][1]) * (t[2][0] - t[0][0]))
}

fn weld(pos: &[[f64; 3]]) -> Vec<u32> {
    let key = |p: &[f64; 3]| p.map(|c| if c == 0.0 { 0 } else { c.to_bits() });
    let mut order: Vec<u32> = (0..pos.len() as u32).collect();
    order.sort_by_key(|&i| (key(&pos[i as usize]), i));
    let mut w = vec![0; pos.len()];
    let mut first = 0;
    for (n, &i) in order.iter().enumerate() {
        if n == 0 || key(&pos[i as usize]) != key(&pos[order[n - 1] as usize]) {
            first = i;
        }
        w[i as usize] = first;
    }
    w
}

fn find(uf: &mut [usize], mut x: usize) -> usize {
    while uf[x] != x {
        uf[x] = uf[uf[x]];
        x = uf[x];
    }
    x
}

fn union(uf: &mut [usize], a: usize, b: usize) {
    let (ra, rb) = (find(uf, a), find(uf, b));
    if ra != rb {
        uf[ra.max(rb)] = ra.min(rb);
    }
}

/// Fraction of texel centres covered by at least one UV triangle.
pub fn utilization(uv: &[[[f64; 2]; 3]], n: u32) -> f64 {
    let n = n as usize;
    if n == 0 {
        return 0.0;
    }
    let mut cov = vec![false; n * n];
    for t in uv {
        let p = t.map(|q| [q[0] * n as f64, q[1] * n as f64]);
        let area = signed_area(p);
        if area == 0.0 || !area.is_finite() {
            continue;
        }
        let lo = |d: usize| p.iter().map(|q| q[d]).fold(f64::INFINITY, f64::min);
        let hi = |d: usize| p.iter().map(|q| q[d]).fold(f64::NEG_INFINITY, f64::max);
        let r = |v: f64| v.clamp(0.0, n as f64);
        let (x0, x1) = ((r(lo(0) - 0.5)).ceil() as usize, (r(hi(0) - 0.5)).floor() as usize);
        let (y0, y1) = ((r(lo(1) - 0.5)).ceil() as usize, (r(hi(1) - 0.5)).floor() as usize);
        for y in y0..=y1.min(n - 1) {
            for x in x0..=x1.min(n - 1) {
                let c = [x as f64 + 0.5, y as f64 + 0.5];
                let inside = (0..3).all(|k| signed_area([p[k], p[(k + 1) % 3], c]) * area.signum() >= 0.0);
                if inside {
                    cov[y * n + x] = true;
                }
            }
        }
    }
    cov.iter().filter(|&&c| c).count() as f64 / (n * n) as f64
}

/// Counts UV triangle pairs with intersecting interiors (separating axis
/// test with a small tolerance so shared edges and vertices do not count),
/// using a uniform grid over the UV bounding box.
pub fn overlaps(uv: &[[[f64; 2]; 3]], areas: &[f64]) -> usize {
    let ids: Vec<usize> = (0..uv.len()).filter(|&f| areas[f] != 0.0 && areas[f].is_finite()).collect();
    if ids.len() < 2 {
        return 0;
    }
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for &f in &ids {
        for p in &uv[f] {
            for d in 0..2 {
                lo[d] = lo[d].min(p[d]);
                hi[d] = hi[d].max(p[d]);
            }
        }
    }
    let g = ((ids.len() as f64).sqrt().ceil() as usize).clamp(1, 2048);
    let ext = [(hi[0] - lo[0]).max(1e-300), (hi[1] - lo[1]).max(1e-300)];
    let cell = |v: f64, d: usize| (((v - lo[d]) / ext[d] * g as f64) as usize).min(g - 1);
    let bb = |f: usize| {
        let t = &uv[f];
        let mn = |d: usize| t.iter().map(|p| p[d]).fold(f64::INFINITY, f64::min);
        let mx = |d: usize| t.iter().map(|p| p[d]).fold(f64::NEG_INFINITY, f64::max);
        (cell(mn(0), 0), cell(mx(0), 0), cell(mn(1), 1), cell(mx(1), 1))
    };
    let mut grid: Vec<Vec<usize>> = vec![Vec::new(); g * g];
    for &f in &ids {
        let (x0, x1, y0, y1) = bb(f);
        for y in y0..=y1 {
            for x in x0..=x1 {
                grid[y * g + x].push(f);
            }
        }
    }
    let scale = ext[0].max(ext[1]);
    let mut count = 0;
    for (ci, list) in grid.iter().enumerate() {
        for (a, &f) in list.iter().enumerate() {
            for &h in &list[a + 1..] {
                // Test each pair only in the first cell both bounding boxes share.
                let (bf, bh) = (bb(f), bb(h));
                let first = bf.2.max(bh.2) * g + bf.0.max(bh.0);
                if first == ci && interiors_intersect(&uv[f], &uv[h], 1e-9 * scale) {
                    count += 1;
                }
            }
        }
    }
    count
}

/// Separating-axis test: interiors intersect if no axis separates the
/// triangles by more than `-tol` (touching is not intersecting).
pub fn interiors_intersect(a: &[[f64; 2]; 3], b: &[[f64; 2]; 3], tol: f64) -> bool {
    for t in [a, b] {
        for k in 0..3 {
            let (p, q) = (t[k], t[(k + 1) % 3]);
            let ax = [q[1] - p[1], p[0] - q[0]];
            let len = (ax[0] * ax[0] + ax[1] * ax[1]).sqrt();
            if len == 0.0 {
                return false;
            }
            let proj = |tri: &[[f64; 2]; 3]| {
                tri.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
                    let d = (ax[0] * v[0] + ax[1] * v[1]) / len;
                    (l.min(d), h.max(d))
                })
            };
            let ((al, ah), (bl, bh)) = (proj(a), proj(b));
            if ah.min(bh) - al.max(bl) <= tol {
                return false;
            }
        }
    }
    true
}
