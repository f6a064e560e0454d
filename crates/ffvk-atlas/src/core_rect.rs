//! A footprint's core rectangle: an axis-aligned block of texels it covers
//! in every one of its rows, with both sides rounded down to a few size
//! classes.  The packer's free space only shrinks while an attempt places
//! charts, so the lowest row at which a block of one class can lie over
//! usable texels only rises; every footprint containing such a block starts
//! its first-fit search there instead of at row 0 (exact: a footprint cannot
//! fit where a block it contains cannot).  One such floor per class is
//! shared by every chart and rotation of the attempt, which is what keeps a
//! many-chart search from re-examining the crowded rows for every chart.

use crate::rows::Footprint;

/// A block `a` texels wide and `b` rows tall covered by the footprint in
/// rows `r0 .. r0 + b`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Core {
    /// First footprint row of the block.
    pub r0: i64,
    /// Width (a size class, see [`class`]).
    pub a: i64,
    /// Height (a size class).
    pub b: i64,
}

/// Rounds `v` ≥ 1 down to a size class: exact up to 8, then four classes
/// per octave (8, 10, 12, 14, 16, 20, …; each at least 0.8 × `v`), so
/// charts of similar size share one floor.
pub fn class(v: i64) -> i64 {
    if v <= 8 {
        return v;
    }
    let e = 1i64 << (63 - v.leading_zeros());
    v / (e / 4) * (e / 4)
}

/// The largest-area block (rounded to classes) inside footprint `rows`
/// (sorted, disjoint closed runs per row); None for an empty footprint.
/// Block bottoms are tried at up to 8 rows spread over the footprint, so
/// the cost stays ∝ rows × runs for tall charts.
pub fn core<R: Footprint + ?Sized>(rows: &R) -> Option<Core> {
    let h = rows.rows();
    let stride = h.div_ceil(8).max(1);
    let mut best: Option<(i64, Core)> = None;
    let mut cur: Vec<(i64, i64)> = Vec::new();
    let mut next: Vec<(i64, i64)> = Vec::new();
    for r0 in (0..h).step_by(stride) {
        cur.clear();
        cur.extend_from_slice(rows.row(r0));
        for (r1, row) in (r0..h).map(|r| (r, rows.row(r))) {
            if r1 > r0 {
                intersect(&cur, row, &mut next);
                std::mem::swap(&mut cur, &mut next);
            }
            let Some(len) = cur.iter().map(|&(x0, x1)| x1 - x0 + 1).max() else {
                break;
            };
            let (a, b) = (class(len), class((r1 - r0 + 1) as i64));
            if best.is_none_or(|(area, _)| a * b > area) {
                best = Some((a * b, Core { r0: r0 as i64, a, b }));
            }
        }
    }
    best.map(|(_, c)| c)
}

/// `out` = the texels in both run lists.
pub(crate) fn intersect(p: &[(i64, i64)], q: &[(i64, i64)], out: &mut Vec<(i64, i64)>) {
    out.clear();
    let (mut i, mut j) = (0, 0);
    while i < p.len() && j < q.len() {
        let (l, h) = (p[i].0.max(q[j].0), p[i].1.min(q[j].1));
        if l <= h {
            out.push((l, h));
        }
        if p[i].1 < q[j].1 {
            i += 1;
        } else {
            j += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn classes_round_down_by_at_most_a_fifth() {
        let mut last = 0;
        for v in 1..5000 {
            let c = class(v);
            assert!(c <= v && 5 * c >= 4 * v, "class({v}) = {c}");
            assert!(c >= last);
            last = c;
        }
        assert_eq!((class(8), class(9), class(10), class(23), class(40)), (8, 8, 10, 20, 40));
    }

    #[test]
    fn core_lies_inside_the_footprint() {
        // A right triangle, 12 rows: row r covers columns 0 ..= 11 − r.
        let tri: Vec<Vec<(i64, i64)>> = (0..12).map(|r| vec![(0, 11 - r)]).collect();
        let c = core(&tri).unwrap();
        for r in c.r0..c.r0 + c.b {
            let widest = tri[r as usize].iter().map(|&(a, b)| b - a + 1).max().unwrap();
            assert!(widest >= c.a, "{c:?} leaves row {r}");
        }
        assert!(c.a * c.b >= 30, "{c:?}");
        // A rectangle is its own core.
        let rect = vec![vec![(3, 8)]; 5];
        assert_eq!(core(&rect), Some(Core { r0: 0, a: 6, b: 5 }));
        assert_eq!(core(&[]), None);
    }
}
