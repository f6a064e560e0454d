//! Exact first-fit search on interval lists.  Per atlas row the packer keeps
//! the runs of *usable* texels (free, with no footprint texel within the
//! padding), so a footprint fits exactly where each of its row runs lies
//! inside a usable run of its row.  A search intersects the x offsets every
//! run allows; a placement cuts its padded footprint out of the rows.

/// Usable runs per row (closed column ranges); rows past the end are
/// entirely usable.
pub struct FreeRuns {
    n: i64,
    rows: Vec<Vec<(i64, i64)>>,
    /// Longest usable run per row: a cheap reject before intersecting.
    longest: Vec<i64>,
    cand: Vec<(i64, i64)>,
    next: Vec<(i64, i64)>,
}

impl FreeRuns {
    /// An empty atlas `n` texels wide.
    pub fn new(n: usize) -> Self {
        FreeRuns { n: n as i64, rows: Vec::new(), longest: Vec::new(), cand: Vec::new(), next: Vec::new() }
    }

    fn longest(&self, y: usize) -> i64 {
        self.longest.get(y).copied().unwrap_or(self.n)
    }

    /// Lowest, then leftmost, origin where footprint `rows` (w wide;
    /// `order`: row indices in test order with their widest run) fits, with
    /// its top edge below `bound`.
    pub fn find(&mut self, rows: &[Vec<(i64, i64)>], order: &[(usize, i64)], w: i64, bound: i64) -> Option<(i64, i64)> {
        let h = rows.len() as i64;
        if w > self.n {
            return None;
        }
        let mut y = 0i64;
        // The atlas rows that rejected recent offsets: they usually reject
        // the next offsets too, through the shape rows now over them.
        let mut blockers: [Option<i64>; 2] = [None; 2];
        while y + h < bound {
            // Cheap reject on the most demanding rows only (the exact test
            // below covers the rest).
            if order.iter().take(4).any(|&(r, need)| self.longest(y as usize + r) < need) {
                y += 1;
                continue;
            }
            self.cand.clear();
            self.cand.push((0, self.n - w));
            let hot = blockers.map(|b| b.filter(|&b| b >= y && b < y + h).map(|b| (b - y) as usize));
            let mut alive = hot.iter().flatten().all(|&r| self.narrow(y as usize + r, &rows[r]));
            if alive {
                for &(r, _) in order {
                    if !hot.contains(&Some(r)) && !self.narrow(y as usize + r, &rows[r]) {
                        blockers = [Some(y + r as i64), blockers[0]];
                        alive = false;
                        break;
                    }
                }
            }
            if alive {
                return self.cand.first().map(|&(x, _)| (x, y));
            }
            y += 1;
        }
        None
    }

    /// Keeps the candidate offsets at which `runs` (one footprint row) lie
    /// inside usable runs of atlas row `ay`; false once none is left.
    fn narrow(&mut self, ay: usize, runs: &[(i64, i64)]) -> bool {
        let full = [(0, self.n - 1)];
        let usable = self.rows.get(ay).map_or(&full[..], |v| v.as_slice());
        for &(c0, c1) in runs {
            // Offsets allowed by usable run (a, b) are [a − c0, b − c1];
            // merge-intersect them with the candidates, starting at the
            // first usable run that can reach the lowest candidate.
            let len = c1 - c0;
            let first = self.cand[0].0 + c1;
            let mut j = if usable.len() <= 16 {
                usable.iter().position(|&(_, b)| b >= first).unwrap_or(usable.len())
            } else {
                usable.partition_point(|&(_, b)| b < first)
            };
            self.next.clear();
            let mut i = 0;
            while i < self.cand.len() && j < usable.len() {
                let (a, b) = usable[j];
                if b - a < len {
                    j += 1;
                    continue;
                }
                let (lo, hi) = (a - c0, b - c1);
                let (cl, ch) = self.cand[i];
                let (l, h) = (cl.max(lo), ch.min(hi));
                if l <= h {
                    self.next.push((l, h));
                }
                if ch < hi {
                    i += 1;
                } else {
                    j += 1;
                }
            }
            std::mem::swap(&mut self.cand, &mut self.next);
            if self.cand.is_empty() {
                return false;
            }
        }
        true
    }

    /// Marks footprint `rows` at (x, y) occupied: its runs widened by `pad`
    /// leave the usable runs of the rows within `pad`.
    pub fn place(&mut self, rows: &[Vec<(i64, i64)>], x: i64, y: i64, pad: i64) {
        let top = (y + rows.len() as i64 + pad) as usize;
        while self.rows.len() < top {
            self.rows.push(vec![(0, self.n - 1)]);
            self.longest.push(self.n);
        }
        for (fy, runs) in rows.iter().enumerate() {
            for &(a, b) in runs {
                let (ca, cb) = (x + a - pad, x + b + pad);
                for ay in (y + fy as i64 - pad).max(0)..=y + fy as i64 + pad {
                    cut(&mut self.rows[ay as usize], ca, cb);
                }
            }
        }
        for ay in (y - pad).max(0) as usize..top {
            self.longest[ay] = self.rows[ay].iter().map(|(a, b)| b - a + 1).max().unwrap_or(0);
        }
    }
}

/// Removes [ca, cb] from a sorted list of disjoint closed runs.
fn cut(runs: &mut Vec<(i64, i64)>, ca: i64, cb: i64) {
    let first = runs.partition_point(|r| r.1 < ca);
    let mut last = first;
    while last < runs.len() && runs[last].0 <= cb {
        last += 1;
    }
    if first == last {
        return;
    }
    let (l, r) = (runs[first], runs[last - 1]);
    let mut keep: [(i64, i64); 2] = [(0, -1); 2];
    let mut k = 0;
    if l.0 < ca {
        keep[k] = (l.0, ca - 1);
        k += 1;
    }
    if r.1 > cb {
        keep[k] = (cb + 1, r.1);
        k += 1;
    }
    runs.splice(first..last, keep[..k].iter().copied());
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cut_splits_and_trims() {
        let mut r = vec![(0, 9), (20, 29)];
        cut(&mut r, 5, 22);
        assert_eq!(r, vec![(0, 4), (23, 29)]);
        cut(&mut r, 1, 2);
        assert_eq!(r, vec![(0, 0), (3, 4), (23, 29)]);
        cut(&mut r, -5, 100);
        assert!(r.is_empty());
    }

    #[test]
    fn padded_footprints_stay_apart() {
        let mut f = FreeRuns::new(16);
        let square = vec![vec![(0, 3)]; 4];
        let order: Vec<(usize, i64)> = (0..4).map(|r| (r, 4)).collect();
        assert_eq!(f.find(&square, &order, 4, i64::MAX), Some((0, 0)));
        f.place(&square, 0, 0, 2);
        // Next to it with a 2-texel gutter, then on the row above the gutter.
        assert_eq!(f.find(&square, &order, 4, i64::MAX), Some((6, 0)));
        f.place(&square, 6, 0, 2);
        f.place(&square, 12, 0, 2);
        assert_eq!(f.find(&square, &order, 4, i64::MAX), Some((0, 6)));
    }
}
