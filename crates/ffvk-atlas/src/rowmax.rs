//! Per-row maxima with a "next row at least this large" query: the packer's
//! skip over crowded atlas rows.  A first-fit search needs, for a footprint
//! row of width `need`, the next atlas row whose longest usable run is at
//! least `need`; scanning the rows one by one costs as many steps as there
//! are crowded rows below the free space, for every chart and rotation, so
//! the search grew with the number of placed charts.  A max tree answers it
//! in O(log rows).

/// Max tree over a growable array of row values (leaves past the end hold
/// `fill`, the value of a row nothing has touched).
pub struct RowMax {
    /// Leaves: `size` (a power of two) values from index `size`.
    t: Vec<i64>,
    size: usize,
    len: usize,
    fill: i64,
}

impl RowMax {
    /// No rows yet; untouched rows have value `fill`.
    pub fn new(fill: i64) -> Self {
        RowMax { t: vec![fill; 2], size: 1, len: 0, fill }
    }

    /// Rows set so far (rows from here on hold `fill`).
    pub fn len(&self) -> usize {
        self.len
    }

    /// True before any row is set.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Sets row `i` to `v` (growing the array; new rows hold `fill`).
    pub fn set(&mut self, i: usize, v: i64) {
        self.set_range(i, &[v]);
    }

    /// Sets rows `lo .. lo + vals.len()` to `vals` (growing the array; new
    /// rows hold `fill`).  The leaves are written first and each level's
    /// maxima recomputed once over the range's parents: a placement changes
    /// a block of consecutive rows, and setting them one by one climbed the
    /// whole tree for each (a few percent of the few-chart profiles).
    pub fn set_range(&mut self, lo: usize, vals: &[i64]) {
        if vals.is_empty() {
            return;
        }
        let hi = lo + vals.len() - 1;
        if hi >= self.size {
            let mut size = self.size;
            while size <= hi {
                size *= 2;
            }
            let mut t = vec![self.fill; 2 * size];
            t[size..size + self.size].copy_from_slice(&self.t[self.size..2 * self.size]);
            for k in (1..size).rev() {
                t[k] = t[2 * k].max(t[2 * k + 1]);
            }
            self.t = t;
            self.size = size;
        }
        self.len = self.len.max(hi + 1);
        self.t[lo + self.size..=hi + self.size].copy_from_slice(vals);
        let (mut a, mut b) = (lo + self.size, hi + self.size);
        while a > 1 {
            (a, b) = (a / 2, b / 2);
            for k in a..=b {
                self.t[k] = self.t[2 * k].max(self.t[2 * k + 1]);
            }
        }
    }

    /// The value of row `i`.
    pub fn get(&self, i: usize) -> i64 {
        if i < self.size {
            self.t[i + self.size]
        } else {
            self.fill
        }
    }

    /// The first row ≥ `from` whose value is ≥ `need`; rows past the set
    /// ones count as `fill`, so with `need` ≤ `fill` there always is one.
    /// None when `need` > `fill` and no set row qualifies.
    pub fn next_at_least(&self, from: usize, need: i64) -> Option<usize> {
        if from >= self.size {
            return (need <= self.fill).then_some(from);
        }
        if self.t[from + self.size] >= need {
            return Some(from);
        }
        // Climb while the subtrees to the right of the path cannot hold it,
        // then descend into the first one that can.
        let mut k = from + self.size;
        loop {
            // Move to the next subtree to the right at this level.
            while k & 1 == 1 {
                k /= 2;
                if k == 0 {
                    return (need <= self.fill).then_some(self.size);
                }
            }
            k += 1;
            if self.t[k] >= need {
                break;
            }
        }
        while k < self.size {
            k = if self.t[2 * k] >= need { 2 * k } else { 2 * k + 1 };
        }
        Some(k - self.size)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn next_at_least_matches_a_linear_scan() {
        let mut m = RowMax::new(100);
        let mut plain: Vec<i64> = Vec::new();
        // A deterministic mix of crowded and free rows, grown in steps.
        let mut x = 12345u64;
        for i in 0..300 {
            x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            let v = ((x >> 33) % 101) as i64;
            m.set(i, v);
            plain.push(v);
            if i % 37 == 0 {
                for from in 0..i + 40 {
                    for need in [0, 5, 50, 99, 100, 101] {
                        let want = (from..).take(1000).find(|&r| plain.get(r).copied().unwrap_or(100) >= need);
                        assert_eq!(m.next_at_least(from, need), want, "from {from} need {need}");
                    }
                }
            }
        }
        assert_eq!(m.len(), 300);
        // Ranges (growing past the end too) equal setting row by row.
        let mut by_rows = RowMax::new(100);
        for (i, &v) in plain.iter().enumerate() {
            by_rows.set(i, v);
        }
        for (lo, len) in [(0, 1), (7, 40), (250, 90), (299, 600), (1000, 3)] {
            let vals: Vec<i64> = (0..len).map(|i| ((lo + 7 * i) % 97) as i64).collect();
            m.set_range(lo, &vals);
            for (i, &v) in vals.iter().enumerate() {
                by_rows.set(lo + i, v);
            }
            assert_eq!(m.t[m.size..], by_rows.t[by_rows.size..]);
            assert_eq!(m.len(), by_rows.len());
            for from in (0..m.len() + 5).step_by(3) {
                for need in [0, 50, 96, 100, 101] {
                    assert_eq!(m.next_at_least(from, need), by_rows.next_at_least(from, need), "{from} {need}");
                }
            }
        }
        // Restore the mix for the checks below.
        m = RowMax::new(100);
        for (i, &v) in plain.iter().enumerate() {
            m.set(i, v);
        }
        assert_eq!(m.len(), 300);
        assert_eq!(m.get(5), plain[5]);
        assert_eq!(m.get(10_000), 100);
    }
}
