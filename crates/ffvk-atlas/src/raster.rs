//! Rasterization helpers: conservative footprints (for packing), texel
//! centre coverage (for the layout image) and gutter dilation.

/// Texels (x, y) whose closed unit square touches triangle `t` (texel
/// units).  Slightly enlarged so floating-point round-off can never hide a
/// touched texel: packing relies on this to keep charts disjoint.
pub fn conservative(t: [[f64; 2]; 3], w: i64, h: i64, mut emit: impl FnMut(i64, i64)) {
    let eps = 1e-7;
    let lo = |d: usize| t.iter().map(|p| p[d]).fold(f64::INFINITY, f64::min) - eps;
    let hi = |d: usize| t.iter().map(|p| p[d]).fold(f64::NEG_INFINITY, f64::max) + eps;
    let (x0, x1) = ((lo(0).floor() as i64).max(0), (hi(0).floor() as i64).min(w - 1));
    let (y0, y1) = ((lo(1).floor() as i64).max(0), (hi(1).floor() as i64).min(h - 1));
    // Edge normals for the separating-axis test against each texel box.
    let mut axes = [[0.0f64; 2]; 3];
    for k in 0..3 {
        let (a, b) = (t[k], t[(k + 1) % 3]);
        axes[k] = [b[1] - a[1], a[0] - b[0]];
    }
    for y in y0..=y1 {
        for x in x0..=x1 {
            let (bx0, by0, bx1, by1) = (x as f64 - eps, y as f64 - eps, x as f64 + 1.0 + eps, y as f64 + 1.0 + eps);
            let separated = axes.iter().any(|ax| {
                let proj = |p: [f64; 2]| ax[0] * p[0] + ax[1] * p[1];
                let (tmin, tmax) =
                    t.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), p| (l.min(proj(*p)), h.max(proj(*p))));
                let corners = [[bx0, by0], [bx1, by0], [bx0, by1], [bx1, by1]];
                let (bmin, bmax) = corners
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), p| (l.min(proj(*p)), h.max(proj(*p))));
                tmax < bmin || bmax < tmin
            });
            if !separated {
                emit(x, y);
            }
        }
    }
}

/// Conservative rasterization by rows: for each texel row y the closed
/// range [a, b] of texels whose square touches the triangle, computed from
/// the triangle clipped to the strip y ≤ v ≤ y+1 (exact, plus a tiny margin
/// against round-off).  Much cheaper than testing texels one by one.
pub fn conservative_rows(t: [[f64; 2]; 3], w: i64, h: i64, mut emit: impl FnMut(i64, i64, i64)) {
    let eps = 1e-7;
    let ymin = t.iter().map(|p| p[1]).fold(f64::INFINITY, f64::min) - eps;
    let ymax = t.iter().map(|p| p[1]).fold(f64::NEG_INFINITY, f64::max) + eps;
    let (y0, y1) = ((ymin.floor() as i64).max(0), (ymax.floor() as i64).min(h - 1));
    for y in y0..=y1 {
        let (s0, s1) = (y as f64 - eps, y as f64 + 1.0 + eps);
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            if a[1] >= s0 && a[1] <= s1 {
                lo = lo.min(a[0]);
                hi = hi.max(a[0]);
            }
            for sy in [s0, s1] {
                if (a[1] - sy) * (b[1] - sy) < 0.0 {
                    let x = a[0] + (b[0] - a[0]) * (sy - a[1]) / (b[1] - a[1]);
                    lo = lo.min(x);
                    hi = hi.max(x);
                }
            }
        }
        if lo > hi {
            continue;
        }
        let a = ((lo - eps).floor() as i64).max(0);
        let b = ((hi + eps).floor() as i64).min(w - 1);
        if a <= b {
            emit(y, a, b);
        }
    }
}

/// Texel centres (x + 0.5, y + 0.5) inside triangle `t` (inclusive edges).
pub fn centres(t: [[f64; 2]; 3], w: i64, h: i64, mut emit: impl FnMut(i64, i64)) {
    let lo = |d: usize| t.iter().map(|p| p[d]).fold(f64::INFINITY, f64::min);
    let hi = |d: usize| t.iter().map(|p| p[d]).fold(f64::NEG_INFINITY, f64::max);
    let x0 = ((lo(0) - 0.5).ceil() as i64).max(0);
    let x1 = ((hi(0) - 0.5).floor() as i64).min(w - 1);
    let y0 = ((lo(1) - 0.5).ceil() as i64).max(0);
    let y1 = ((hi(1) - 0.5).floor() as i64).min(h - 1);
    let e = |a: [f64; 2], b: [f64; 2], p: [f64; 2]| (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
    let area = e(t[0], t[1], t[2]);
    if area == 0.0 {
        return;
    }
    for y in y0..=y1 {
        for x in x0..=x1 {
            let p = [x as f64 + 0.5, y as f64 + 0.5];
            let w0 = e(t[1], t[2], p) * area.signum();
            let w1 = e(t[2], t[0], p) * area.signum();
            let w2 = e(t[0], t[1], p) * area.signum();
            if w0 >= 0.0 && w1 >= 0.0 && w2 >= 0.0 {
                emit(x, y);
            }
        }
    }
}

/// Grows labelled texels (`label != 0`) into unlabelled ones, one texel ring
/// per pass (8-neighbourhood), `passes` times.  This fills the gutter with
/// the colour of the nearest chart so bilinear / mip filtering near chart
/// borders does not pull in background.
pub fn dilate(label: &mut [u32], w: usize, h: usize, passes: u32) {
    for _ in 0..passes {
        let src = label.to_vec();
        for y in 0..h {
            for x in 0..w {
                if src[y * w + x] != 0 {
                    continue;
                }
                'n: for dy in -1i64..=1 {
                    for dx in -1i64..=1 {
                        let (nx, ny) = (x as i64 + dx, y as i64 + dy);
                        if nx >= 0 && ny >= 0 && (nx as usize) < w && (ny as usize) < h {
                            let v = src[ny as usize * w + nx as usize];
                            if v != 0 {
                                label[y * w + x] = v;
                                break 'n;
                            }
                        }
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The fast row rasterizer must cover every texel the exact per-texel
    /// separating-axis test finds (packing disjointness depends on it).
    #[test]
    fn rows_cover_exact_conservative_footprint() {
        let mut seed = 12345u64;
        let mut rnd = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 20.0
        };
        for _ in 0..200 {
            let t = [[rnd(), rnd()], [rnd(), rnd()], [rnd(), rnd()]];
            let mut rows = std::collections::HashSet::new();
            conservative_rows(t, 20, 20, |y, a, b| {
                for x in a..=b {
                    rows.insert((x, y));
                }
            });
            conservative(t, 20, 20, |x, y| assert!(rows.contains(&(x, y)), "{t:?} misses {x},{y}"));
        }
    }

    #[test]
    fn dilation_fills_gutter() {
        let mut l = vec![0u32; 25];
        l[12] = 7;
        dilate(&mut l, 5, 5, 1);
        assert_eq!(l.iter().filter(|&&v| v == 7).count(), 9);
    }
}
