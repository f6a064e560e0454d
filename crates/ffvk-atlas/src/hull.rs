//! Convex hull, polygon area and minimum-area bounding rectangle of a chart
//! (the packer's base rotation, the merge's packing estimate).

/// Minimum-area bounding rectangle of a point set (convex hull + rotating
/// edges): its direction as an angle in radians, and its area.
pub fn min_rect(pts: &[[f64; 2]]) -> (f64, f64) {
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
    if best.0.is_finite() {
        (best.1, best.0)
    } else {
        (0.0, 0.0)
    }
}

/// Convex hull (counter-clockwise, no repeated points) by the monotone chain.
pub fn convex_hull(pts: &[[f64; 2]]) -> Vec<[f64; 2]> {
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

/// Area of a simple polygon (positive when counter-clockwise).
pub fn polygon_area(h: &[[f64; 2]]) -> f64 {
    (0..h.len()).map(|i| h[i][0] * h[(i + 1) % h.len()][1] - h[(i + 1) % h.len()][0] * h[i][1]).sum::<f64>() * 0.5
}
