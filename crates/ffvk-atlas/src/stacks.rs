//! Stacked rows: for 2, 4, 8 and 16 consecutive atlas rows, the texels usable
//! in all of them and the longest run of those.  Per-row longest runs alone
//! let a first-fit search stop at every origin where each footprint row has
//! *some* hole wide enough — in a crowded atlas most of them, holes that do
//! not line up vertically, so the exact test ran hundreds of times per
//! chart.  A block of 2^k footprint rows needs a run usable in all 2^k atlas
//! rows under it; checking that (and skipping to the next origin where it
//! holds, through a max tree per level) is exact and rejects most of them.

use crate::core_rect::intersect;
use crate::rowmax::RowMax;
use crate::rows::Footprint;

/// Stacks of 2^1 ..= 2^LEVELS rows.
pub const LEVELS: usize = 4;

/// A block of footprint rows `r .. r + 2^k` (k = `level`) that needs a run of
/// `need` texels usable in every atlas row under it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Tile {
    /// k: the block has 2^k rows.
    pub level: usize,
    /// First footprint row.
    pub r: usize,
    /// Longest run of texels the footprint covers in all the block's rows.
    pub need: i64,
}

/// The stacked rows of an atlas `n` wide (rows past the set ones are free).
pub struct Stacks {
    n: i64,
    /// `runs[k − 1][ay]`: the texels usable in rows ay .. ay + 2^k.
    runs: Vec<Vec<Vec<(i64, i64)>>>,
    /// Longest run of `runs[k − 1][ay]`.
    longest: Vec<RowMax>,
    scratch: Vec<(i64, i64)>,
}

impl Stacks {
    /// An empty atlas `n` texels wide.
    pub fn new(n: i64) -> Self {
        Stacks {
            n,
            runs: vec![Vec::new(); LEVELS],
            longest: (0..LEVELS).map(|_| RowMax::new(n)).collect(),
            scratch: Vec::new(),
        }
    }

    /// The longest run usable in all atlas rows under `t` at origin row `y`.
    pub fn longest(&self, t: &Tile, y: usize) -> i64 {
        self.longest[t.level - 1].get(y + t.r)
    }

    /// The first origin row ≥ `y` at which tile `t` can lie over usable
    /// texels.
    pub fn next(&self, t: &Tile, y: usize) -> usize {
        // need ≤ n: the free rows past the set ones always qualify.
        let ay = y + t.r;
        self.longest[t.level - 1].next_at_least(ay, t.need).unwrap_or(ay) - t.r
    }

    /// Recomputes the stacks over atlas rows `lo .. top` of `rows` (those a
    /// placement changed, only in columns `xa ..= xb`; `rows` is at least
    /// `top` long).
    ///
    /// Usable texels only ever shrink and outside the window nothing
    /// changed, so an entry keeps its runs left and right of the window and
    /// only the runs over it are re-intersected (the two rows' runs there):
    /// the cost grows with the placed chart's width, not with the runs of a
    /// crowded atlas row (recomputing whole rows was a fifth of parts_1000's
    /// profile).  A run reaching past the window keeps its outside part: the
    /// window widens to the runs it touches, which end at texels unusable
    /// before the placement and hence after it.
    pub fn update(&mut self, rows: &[Vec<(i64, i64)>], lo: usize, top: usize, xa: i64, xb: i64) {
        let full = [(0, self.n - 1)];
        // Entries of the level below that changed: [clo, chi).
        let (mut clo, mut chi) = (lo, top);
        for k in 1..=LEVELS {
            let half = 1usize << (k - 1);
            let (below, this) = self.runs.split_at_mut(k - 1);
            let prev: &[Vec<(i64, i64)>] = if k == 1 { rows } else { &below[k - 2] };
            let cur = &mut this[0];
            if cur.len() < top {
                cur.resize(top, full.to_vec());
            }
            // Entry ay stacks entries ay and ay + half of the level below.
            let (start, end) = (clo.saturating_sub(half), chi.min(cur.len()));
            let (mut nlo, mut nhi) = (usize::MAX, 0);
            for (ay, slot) in cur.iter_mut().enumerate().take(end).skip(start) {
                let i0 = slot.partition_point(|r| r.1 < xa);
                let i1 = i0 + slot[i0..].partition_point(|r| r.0 <= xb);
                if i0 == i1 {
                    // Nothing usable over the window: nothing to lose.
                    continue;
                }
                let (wa, wb) = (xa.min(slot[i0].0), xb.max(slot[i1 - 1].1));
                let p = prev.get(ay).map_or(&full[..], |v| v.as_slice());
                let q = prev.get(ay + half).map_or(&full[..], |v| v.as_slice());
                intersect(window(p, wa, wb), window(q, wa, wb), &mut self.scratch);
                clip(&mut self.scratch, wa, wb);
                if self.scratch[..] == slot[i0..i1] {
                    continue;
                }
                slot.splice(i0..i1, self.scratch.iter().copied());
                (nlo, nhi) = (nlo.min(ay), ay + 1);
                let longest = slot.iter().map(|&(a, b)| b - a + 1).max().unwrap_or(0);
                if longest != self.longest[k - 1].get(ay) {
                    self.longest[k - 1].set(ay, longest);
                }
            }
            if nhi == 0 {
                return;
            }
            (clo, chi) = (nlo, nhi);
        }
    }
}

/// The runs of `runs` that overlap columns `a ..= b`.
fn window(runs: &[(i64, i64)], a: i64, b: i64) -> &[(i64, i64)] {
    let i0 = runs.partition_point(|r| r.1 < a);
    let i1 = i0 + runs[i0..].partition_point(|r| r.0 <= b);
    &runs[i0..i1]
}

/// Clips sorted disjoint runs (all overlapping `a ..= b`) to `a ..= b`.
fn clip(runs: &mut [(i64, i64)], a: i64, b: i64) {
    if let Some(r) = runs.first_mut() {
        r.0 = r.0.max(a);
    }
    if let Some(r) = runs.last_mut() {
        r.1 = r.1.min(b);
    }
}

/// The tiles of footprint `rows`: blocks of the largest 2^k ≤ its height
/// (k ≤ [`LEVELS`]) covering it, bottom to top (the last one flush with the
/// top row); none for a one-row footprint.
pub fn tiles<R: Footprint + ?Sized>(rows: &R) -> Vec<Tile> {
    let h = rows.rows();
    let level = (1..=LEVELS).take_while(|&k| 1 << k <= h).last().unwrap_or(0);
    if level == 0 {
        return Vec::new();
    }
    let size = 1usize << level;
    let (mut cur, mut next) = (Vec::new(), Vec::new());
    let mut need = |r: usize| {
        cur.clear();
        cur.extend_from_slice(rows.row(r));
        for row in (r + 1..r + size).map(|r| rows.row(r)) {
            intersect(&cur, row, &mut next);
            std::mem::swap(&mut cur, &mut next);
        }
        cur.iter().map(|&(a, b)| b - a + 1).max().unwrap_or(0)
    };
    let mut starts: Vec<usize> = (0..=h - size).step_by(size).collect();
    if !(h - size).is_multiple_of(size) {
        starts.push(h - size);
    }
    starts.into_iter().map(|r| Tile { level, r, need: need(r) }).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The longest run usable in all of `rows[y .. y + len]` (free past the end).
    fn brute(rows: &[Vec<(i64, i64)>], n: i64, y: usize, len: usize) -> i64 {
        let free = |x: i64, r: usize| rows.get(r).is_none_or(|v| v.iter().any(|&(a, b)| a <= x && x <= b));
        let (mut best, mut run) = (0, 0);
        for x in 0..n {
            run = if (y..y + len).all(|r| free(x, r)) { run + 1 } else { 0 };
            best = best.max(run);
        }
        best
    }

    #[test]
    fn stacks_match_a_brute_force_intersection() {
        let n = 40;
        let mut rows: Vec<Vec<(i64, i64)>> = Vec::new();
        let mut s = Stacks::new(n);
        let mut x = 7u64;
        for step in 0..60 {
            x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            let (ay, a) = ((x >> 40) as usize % 50, (x >> 20) as i64 % n);
            let b = (a + (x >> 10) as i64 % 6).min(n - 1);
            while rows.len() <= ay + 1 {
                rows.push(vec![(0, n - 1)]);
            }
            for row in &mut rows[ay..=ay + 1] {
                crate::freeruns::cut_run(row, a, b);
            }
            s.update(&rows, ay, ay + 2, a, b);
            if step % 10 == 9 {
                for k in 1..=LEVELS {
                    for y in 0..rows.len() + 3 {
                        let t = Tile { level: k, r: 0, need: 1 };
                        assert_eq!(s.longest(&t, y), brute(&rows, n, y, 1 << k), "level {k} row {y}");
                    }
                }
            }
        }
    }

    #[test]
    fn windowed_update_equals_whole_rows() {
        // Cuts of up to 20 texels over up to 3 rows, each spanning several
        // runs: the update that re-intersects only the cut's columns keeps
        // the same stacks as one re-intersecting whole rows.
        let n = 64;
        let mut rows: Vec<Vec<(i64, i64)>> = Vec::new();
        let (mut win, mut whole) = (Stacks::new(n), Stacks::new(n));
        let mut x = 11u64;
        for _ in 0..300 {
            x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            let (ay, a) = ((x >> 40) as usize % 70, (x >> 20) as i64 % n);
            let (b, hgt) = ((a + (x >> 10) as i64 % 20).min(n - 1), 1 + (x >> 5) as usize % 3);
            while rows.len() < ay + hgt {
                rows.push(vec![(0, n - 1)]);
            }
            for row in &mut rows[ay..ay + hgt] {
                crate::freeruns::cut_run(row, a, b);
            }
            win.update(&rows, ay, ay + hgt, a, b);
            whole.update(&rows, ay, ay + hgt, 0, n - 1);
            assert_eq!(win.runs, whole.runs);
        }
        for k in 1..=LEVELS {
            for y in 0..rows.len() + 3 {
                let t = Tile { level: k, r: 0, need: 1 };
                assert_eq!(win.longest(&t, y), brute(&rows, n, y, 1 << k), "level {k} row {y}");
            }
        }
    }

    #[test]
    fn tiles_cover_the_footprint() {
        // 11 rows: tiles of 8 at rows 0 and 3; a triangle's block of 8 rows.
        let tri: Vec<Vec<(i64, i64)>> = (0..11).map(|r| vec![(0, 10 - r)]).collect();
        let t = tiles(&tri);
        assert_eq!(t, vec![Tile { level: 3, r: 0, need: 4 }, Tile { level: 3, r: 3, need: 1 }]);
        assert!(tiles(&[vec![(0, 3)]]).is_empty());
        assert_eq!(tiles(&vec![vec![(2, 5)]; 64]).len(), 64 >> LEVELS);
    }
}
