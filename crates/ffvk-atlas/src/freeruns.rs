//! Exact first-fit search on interval lists.  Per atlas row the packer keeps
//! the runs of *usable* texels (free, with no footprint texel within the
//! padding), so a footprint fits exactly where each of its row runs lies
//! inside a usable run of its row.  A search intersects the x offsets every
//! run allows; a placement cuts its padded footprint out of the rows.
//! Crowded rows are skipped through a max tree of each row's longest usable
//! run ([`RowMax`]), so a search does not step through every full row below
//! the free space.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

use crate::core_rect::{core, Core};
use crate::rowmax::RowMax;
use crate::rows::Footprint;
use crate::stacks::{tiles, Stacks, Tile};

/// Usable runs per row (closed column ranges); rows past the end are
/// entirely usable.
pub struct FreeRuns {
    n: i64,
    rows: Vec<Vec<(i64, i64)>>,
    /// Longest usable run per row: a cheap reject before intersecting, and
    /// the skip to the next row that can hold a footprint row.
    longest: RowMax,
    /// Usable texels of stacked rows: the vertical part of the cheap reject
    /// (None: not kept, see [`FreeRuns::with_stacks`]).
    stacks: Option<Stacks>,
    cand: Vec<(i64, i64)>,
    next: Vec<(i64, i64)>,
    /// The longest runs of the rows a placement changed.
    scratch: Vec<i64>,
    /// Per core-block class (width, height): no block of it lies over
    /// usable texels with its bottom below this row (see [`crate::core_rect`]).
    floors: HashMap<(i64, i64), i64>,
    /// Per footprint searched so far ([`footprint_key`]): no origin row
    /// below this one fits it (None: not kept, see
    /// [`FreeRuns::with_footprint_floors`]).
    seen: Option<HashMap<Vec<i64>, i64, BuildHasherDefault<KeyHasher>>>,
    /// The key of the footprint being searched.
    key: Vec<i64>,
    /// A block's rows, reused by the floor searches.
    block: Vec<Vec<(i64, i64)>>,
    /// Work done by the searches so far (see [`FreeRuns::work`]).
    work: Work,
}

/// What the searches of one [`FreeRuns`] examined: the measure of their cost
/// that does not depend on the machine.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Work {
    /// Candidate positions (chart origin rows) examined: every origin row at
    /// which a search stopped, by the cheap filter or by the exact test.
    pub positions: u64,
    /// Footprint rows intersected with atlas rows by the exact test.
    pub rows: u64,
}

impl FreeRuns {
    /// An empty atlas `n` texels wide, searched with the per-row filter only.
    pub fn new(n: usize) -> Self {
        FreeRuns {
            n: n as i64,
            rows: Vec::new(),
            longest: RowMax::new(n as i64),
            stacks: None,
            cand: Vec::new(),
            next: Vec::new(),
            scratch: Vec::new(),
            floors: HashMap::new(),
            seen: None,
            key: Vec::new(),
            block: Vec::new(),
            work: Work::default(),
        }
    }

    /// An empty atlas `n` texels wide that also keeps stacked rows and core
    /// block floors (the same first fits, found examining fewer origins).
    /// Their upkeep costs more than it saves below about a thousand charts
    /// (measured: +28 % instructions on regr01's 356 charts, −42 % on
    /// parts_1000's 2,418), so the packer asks for them from
    /// [`MANY_CHARTS`] up.
    pub fn with_stacks(n: usize) -> Self {
        FreeRuns { stacks: Some(Stacks::new(n as i64)), ..FreeRuns::new(n) }
    }

    /// Also remembers where each footprint's search stopped, so a search of
    /// an identical footprint (another rotation of a symmetric chart, an
    /// identical chart) starts there: usable texels only shrink, so nothing
    /// below fits it.  The same first fits; worth its keys with many charts
    /// (measured, instructions: regr01 −34 %, parts_1000 −16 % / −5 % at
    /// padding 0 / 2), not with a few large ones, whose long keys find no
    /// repeats (hemisphere +26 % with SipHash).
    pub fn with_footprint_floors(self) -> Self {
        FreeRuns { seen: Some(HashMap::default()), ..self }
    }

    /// The work of every search so far.
    pub fn work(&self) -> Work {
        self.work
    }

    /// The lowest origin row ≥ `y` at which each of the first `FILTER` rows
    /// of `order` lies over an atlas row whose longest usable run is at
    /// least that footprint row's widest run (a necessary condition of a
    /// fit).  Each test that fails jumps to the next atlas row that passes
    /// it (max tree, O(log rows)) instead of stepping one row.
    fn skip(&self, order: &[(usize, i64)], tiles: &[Tile], mut y: i64) -> i64 {
        loop {
            let mut moved = false;
            if let Some(stacks) = &self.stacks {
                for t in tiles {
                    if stacks.longest(t, y as usize) < t.need {
                        y = stacks.next(t, y as usize) as i64;
                        moved = true;
                    }
                }
            }
            for &(r, need) in order.iter().take(FILTER) {
                let ay = y as usize + r;
                if self.longest.get(ay) >= need {
                    continue;
                }
                // need ≤ n: rows past the placed ones always qualify.
                let next = self.longest.next_at_least(ay, need).unwrap_or(ay);
                y = next as i64 - r as i64;
                moved = true;
            }
            if !moved {
                return y;
            }
        }
    }

    /// Lowest, then leftmost, origin where footprint `rows` (w wide;
    /// `order`: row indices in test order with their widest run) fits, with
    /// its top edge below `bound`.
    pub fn find<R: Footprint + ?Sized>(
        &mut self,
        rows: &R,
        order: &[(usize, i64)],
        w: i64,
        bound: i64,
    ) -> Option<(i64, i64)> {
        let h = rows.rows() as i64;
        if w > self.n {
            return None;
        }
        // A footprint searched before (another rotation of a symmetric
        // chart, or an identical chart) fits nowhere below where that
        // search stopped: usable texels only shrink.
        let mut key = std::mem::take(&mut self.key);
        let mut y = 0;
        if let Some(seen) = &self.seen {
            footprint_key(rows, w, &mut key);
            y = seen.get(&key[..]).copied().unwrap_or(0);
        }
        let found = if self.stacks.is_none() {
            self.search(rows, order, &[], w, bound, y)
        } else {
            if let Some(c) = core(rows) {
                // The footprint's origin y puts its block's bottom at y + r0,
                // so it fits below `bound` only if the block does below
                // `bound − h + r0 + b`.
                let Some(floor) = self.block_floor(c, bound - h + c.r0 + c.b) else {
                    self.key = key;
                    return None;
                };
                y = y.max(floor - c.r0);
            }
            let tiles = tiles(rows);
            self.search(rows, order, &tiles, w, bound, y)
        };
        let floor = match found {
            Ok((_, y)) | Err(y) => y,
        };
        if let Some(seen) = &mut self.seen {
            match seen.get_mut(&key[..]) {
                Some(f) => *f = (*f).max(floor),
                None => {
                    seen.insert(key.clone(), floor);
                }
            }
        }
        self.key = key;
        found.ok()
    }

    /// The lowest row ≥ the class's last floor at which block `c` fits with
    /// its top below `bound` (None when it does not); the class's floor
    /// becomes that row, or the first row left unsearched.
    fn block_floor(&mut self, c: Core, bound: i64) -> Option<i64> {
        let from = self.floors.get(&(c.a, c.b)).copied().unwrap_or(0);
        let mut block = std::mem::take(&mut self.block);
        block.clear();
        block.resize(c.b as usize, vec![(0, c.a - 1)]);
        let order = spread(c.b as usize, c.a);
        let tiles = tiles(&block);
        let found = self.search(&block, &order, &tiles, c.a, bound, from);
        self.block = block;
        let floor = match found {
            Ok((_, y)) | Err(y) => y,
        };
        self.floors.insert((c.a, c.b), floor);
        found.ok().map(|(_, y)| y)
    }

    /// First fit of footprint `rows` from origin row `y` on: Ok(origin), or
    /// Err(the first origin row left untested: none below it fits).
    fn search<R: Footprint + ?Sized>(
        &mut self,
        rows: &R,
        order: &[(usize, i64)],
        tiles: &[Tile],
        w: i64,
        bound: i64,
        mut y: i64,
    ) -> Result<(i64, i64), i64> {
        let h = rows.rows() as i64;
        // The atlas rows that rejected recent offsets: they usually reject
        // the next offsets too, through the shape rows now over them.
        let mut blockers: [Option<i64>; 2] = [None; 2];
        loop {
            // Cheap reject on the most demanding rows only (the exact test
            // below covers the rest): the same origins as testing every row,
            // without visiting the rejected ones.
            y = self.skip(order, tiles, y);
            if y + h >= bound {
                return Err(y);
            }
            self.work.positions += 1;
            self.cand.clear();
            self.cand.push((0, self.n - w));
            let hot = blockers.map(|b| b.filter(|&b| b >= y && b < y + h).map(|b| (b - y) as usize));
            let mut alive = hot.iter().flatten().all(|&r| self.narrow(y as usize + r, rows.row(r)));
            if alive {
                for &(r, _) in order {
                    if !hot.contains(&Some(r)) && !self.narrow(y as usize + r, rows.row(r)) {
                        blockers = [Some(y + r as i64), blockers[0]];
                        alive = false;
                        break;
                    }
                }
            }
            if let Some(&(x, _)) = self.cand.first().filter(|_| alive) {
                return Ok((x, y));
            }
            y += 1;
        }
    }

    /// Keeps the candidate offsets at which `runs` (one footprint row) lie
    /// inside usable runs of atlas row `ay`; false once none is left.
    fn narrow(&mut self, ay: usize, runs: &[(i64, i64)]) -> bool {
        self.work.rows += 1;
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
                let (cl, ch) = self.cand[i];
                // Usable runs that end before the candidate's reach add
                // nothing: gallop past them instead of stepping (a crowded
                // row has dozens of runs and, after the first rows, a few
                // candidates are left).
                if b - c1 < cl {
                    j = gallop(usable, j + 1, |r| r.1 - c1 < cl);
                    continue;
                }
                if b - a < len {
                    j += 1;
                    continue;
                }
                let (lo, hi) = (a - c0, b - c1);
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
    pub fn place<R: Footprint + ?Sized>(&mut self, rows: &R, x: i64, y: i64, pad: i64) {
        let top = (y + rows.rows() as i64 + pad) as usize;
        while self.rows.len() < top {
            self.rows.push(vec![(0, self.n - 1)]);
        }
        for (fy, runs) in (0..rows.rows()).map(|r| (r, rows.row(r))) {
            for &(a, b) in runs {
                let (ca, cb) = (x + a - pad, x + b + pad);
                for ay in (y + fy as i64 - pad).max(0)..=y + fy as i64 + pad {
                    cut_run(&mut self.rows[ay as usize], ca, cb);
                }
            }
        }
        if let Some(stacks) = &mut self.stacks {
            // The columns the padded footprint covers: the only ones changed.
            let row = |r: usize| rows.row(r);
            let xa = (0..rows.rows()).filter_map(|r| row(r).first()).map(|r| r.0).min().unwrap_or(0);
            let xb = (0..rows.rows()).filter_map(|r| row(r).last()).map(|r| r.1).max().unwrap_or(-1);
            stacks.update(&self.rows, (y - pad).max(0) as usize, top, x + xa - pad, x + xb + pad);
        }
        // The changed rows' longest runs, updated in the max tree at once.
        let lo = (y - pad).max(0) as usize;
        let mut longest = std::mem::take(&mut self.scratch);
        longest.clear();
        longest.extend(self.rows[lo..top].iter().map(|r| r.iter().map(|(a, b)| b - a + 1).max().unwrap_or(0)));
        self.longest.set_range(lo, &longest);
        self.scratch = longest;
    }
}

/// The first index ≥ `lo` of sorted `v` where `before` is false (`before`
/// holds on a prefix), by exponential then binary search: O(log distance).
fn gallop(v: &[(i64, i64)], mut lo: usize, before: impl Fn(&(i64, i64)) -> bool) -> usize {
    let (mut hi, mut step) = (lo, 1);
    while hi < v.len() && before(&v[hi]) {
        lo = hi + 1;
        hi += step;
        step *= 2;
    }
    let hi = hi.min(v.len());
    lo + v[lo..hi].partition_point(before)
}

/// A multiply-rotate hash (as FxHash) for the footprint keys: SipHash over
/// keys of thousands of words cost more than the searches they saved.
#[derive(Default)]
struct KeyHasher(u64);

impl KeyHasher {
    fn add(&mut self, w: u64) {
        self.0 = (self.0.rotate_left(5) ^ w).wrapping_mul(0x517c_c1b7_2722_0a95);
    }
}

impl Hasher for KeyHasher {
    fn write(&mut self, bytes: &[u8]) {
        let words = bytes.chunks_exact(8);
        let rest = words.remainder();
        for w in words {
            self.add(u64::from_le_bytes(w.try_into().unwrap_or_default()));
        }
        if !rest.is_empty() {
            let mut b = [0u8; 8];
            b[..rest.len()].copy_from_slice(rest);
            self.add(u64::from_le_bytes(b));
        }
    }

    fn write_usize(&mut self, n: usize) {
        self.add(n as u64);
    }

    fn finish(&self) -> u64 {
        self.0
    }
}

/// A footprint as a key: its width, then per row the run count and runs.
fn footprint_key<R: Footprint + ?Sized>(rows: &R, w: i64, key: &mut Vec<i64>) {
    key.clear();
    key.push(w);
    for r in 0..rows.rows() {
        let runs = rows.row(r);
        key.push(runs.len() as i64);
        key.extend(runs.iter().flat_map(|&(a, b)| [a, b]));
    }
}

/// Chart count from which the packer keeps stacked rows
/// ([`FreeRuns::with_stacks`]).
pub const MANY_CHARTS: usize = 1000;

/// Rows 0 .. h of a block `need` wide in test order: bottom, top, then the
/// midpoints of ever finer halvings (as [`crate::shape::Shape::row_order`]).
fn spread(h: usize, need: i64) -> Vec<(usize, i64)> {
    let mut seen = vec![false; h];
    let mut order = Vec::with_capacity(h);
    let mut push = |r: usize| {
        if r < h && !seen[r] {
            seen[r] = true;
            order.push((r, need));
        }
    };
    push(0);
    push(h.saturating_sub(1));
    let mut step = h.next_power_of_two();
    while step > 1 {
        (step / 2..h).step_by(step).for_each(&mut push);
        step /= 2;
    }
    (0..h).for_each(push);
    order
}

/// Footprint rows (the widest first, then spread over the footprint) whose
/// widest run each search checks against the atlas rows' longest runs before
/// the exact test.
const FILTER: usize = 4;

/// Removes [ca, cb] from a sorted list of disjoint closed runs.
pub(crate) fn cut_run(runs: &mut Vec<(i64, i64)>, ca: i64, cb: i64) {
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
    // In place: overwrite, then drop or open the difference (`splice`'s
    // general machinery was a third of placing a chart).
    let m = last - first;
    runs[first..first + k.min(m)].copy_from_slice(&keep[..k.min(m)]);
    if k < m {
        runs.drain(first + k..last);
    } else if k > m {
        runs.insert(last, keep[1]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gallop_finds_the_first_index_past_the_prefix() {
        let v: Vec<(i64, i64)> = (0..40).map(|i| (3 * i, 3 * i + 1)).collect();
        for lo in 0..=v.len() {
            for t in -2..125 {
                let want = lo + v[lo..].iter().position(|r| r.1 >= t).unwrap_or(v.len() - lo);
                assert_eq!(gallop(&v, lo, |r| r.1 < t), want, "lo {lo} t {t}");
            }
        }
    }

    #[test]
    fn cut_splits_and_trims() {
        let mut r = vec![(0, 9), (20, 29)];
        cut_run(&mut r, 5, 22);
        assert_eq!(r, vec![(0, 4), (23, 29)]);
        cut_run(&mut r, 1, 2);
        assert_eq!(r, vec![(0, 0), (3, 4), (23, 29)]);
        cut_run(&mut r, -5, 100);
        assert!(r.is_empty());
    }

    #[test]
    fn cuts_equal_a_texel_bitmap() {
        // Random cuts (inside, across and past several runs) against a
        // bitmap: every run list stays the bitmap's sorted maximal runs.
        let n = 80i64;
        let mut x = 7u64;
        let mut next = |m: i64| {
            x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (x >> 33) as i64 % m
        };
        for _ in 0..40 {
            let mut runs = vec![(0, n - 1)];
            let mut free = vec![true; n as usize];
            for _ in 0..30 {
                let ca = next(n + 10) - 5;
                let cb = ca + next(12);
                cut_run(&mut runs, ca, cb);
                (ca.max(0)..=cb.min(n - 1)).for_each(|c| free[c as usize] = false);
                let mut want = Vec::new();
                let mut c = 0;
                while c < n {
                    if free[c as usize] {
                        let a = c;
                        while c < n && free[c as usize] {
                            c += 1;
                        }
                        want.push((a, c - 1));
                    } else {
                        c += 1;
                    }
                }
                assert_eq!(runs, want, "cut {ca}..={cb}");
            }
        }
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

    /// Footprint rows of a small chart: a rectangle or a right triangle
    /// (either orientation), 2–21 texels per side.
    fn small_chart(x: &mut u64) -> Vec<Vec<(i64, i64)>> {
        let mut next = || {
            *x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            *x >> 33
        };
        let (w, h, kind) = (2 + next() as i64 % 20, 2 + next() as usize % 20, next() % 3);
        (0..h)
            .map(|r| {
                let cut = (w * r as i64) / h as i64;
                match kind {
                    0 => vec![(0, w - 1)],
                    1 => vec![(0, (w - 1 - cut).max(0))],
                    _ => vec![(cut.min(w - 1), w - 1)],
                }
            })
            .collect()
    }

    fn order_of(rows: &[Vec<(i64, i64)>]) -> Vec<(usize, i64)> {
        let widest = |r: usize| rows[r].iter().map(|(a, b)| b - a + 1).max().unwrap_or(0);
        spread(rows.len(), 0).into_iter().map(|(r, _)| (r, widest(r))).collect()
    }

    /// Lowest, then leftmost fit on a texel bitmap (padding 0), by brute force.
    fn brute_fit(used: &[Vec<bool>], n: i64, rows: &[Vec<(i64, i64)>], w: i64) -> (i64, i64) {
        let free = |x: i64, y: usize| used.get(y).is_none_or(|r| !r[x as usize]);
        for y in 0.. {
            for x in 0..=n - w {
                if rows
                    .iter()
                    .enumerate()
                    .all(|(r, runs)| runs.iter().all(|&(a, b)| (a..=b).all(|c| free(x + c, y + r))))
                {
                    return (x, y as i64);
                }
            }
        }
        unreachable!()
    }

    /// Both searches (with and without stacked rows) against brute force;
    /// the random charts repeat (2–21 texels a side, three kinds), so
    /// searches also start at an identical footprint's last stop.
    #[test]
    fn first_fit_equals_brute_force() {
        first_fit_equals_brute_force_with(FreeRuns::with_stacks);
        first_fit_equals_brute_force_with(FreeRuns::new);
        first_fit_equals_brute_force_with(|n| FreeRuns::with_stacks(n).with_footprint_floors());
        first_fit_equals_brute_force_with(|n| FreeRuns::new(n).with_footprint_floors());
    }

    fn first_fit_equals_brute_force_with(make: fn(usize) -> FreeRuns) {
        let n = 96;
        let mut f = make(n as usize);
        let mut used: Vec<Vec<bool>> = Vec::new();
        let mut x = 99u64;
        for _ in 0..150 {
            let rows = small_chart(&mut x);
            let w = rows.iter().flatten().map(|r| r.1 + 1).max().unwrap();
            let want = brute_fit(&used, n, &rows, w);
            assert_eq!(f.find(&rows, &order_of(&rows), w, i64::MAX), Some(want));
            f.place(&rows, want.0, want.1, 0);
            for (r, runs) in rows.iter().enumerate() {
                let y = want.1 as usize + r;
                while used.len() <= y {
                    used.push(vec![false; n as usize]);
                }
                for &(a, b) in runs {
                    (a..=b).for_each(|c| used[y][(want.0 + c) as usize] = true);
                }
            }
        }
    }

    /// The many-chart case (as parts_1000): 2,000 small charts, most of them
    /// fitted into holes of a crowded atlas.  Work, not time: the number of
    /// candidate origins the searches examined exactly (83,063 today, 42 per
    /// chart), against the 642,076 origin rows below the charts' places that
    /// the search before the stacked-row skip stepped through one by one.
    #[test]
    fn many_small_charts_pack_within_a_work_bound() {
        let n = 512;
        let mut f = FreeRuns::with_stacks(n);
        let mut x = 1u64;
        let mut charts: Vec<Vec<Vec<(i64, i64)>>> = (0..2000).map(|_| small_chart(&mut x)).collect();
        // Largest first, as the packer orders them.
        charts.sort_by_key(|c| std::cmp::Reverse(c.iter().flatten().map(|r| r.1 - r.0 + 1).sum::<i64>()));
        let mut below = 0u64;
        for rows in &charts {
            let w = rows.iter().flatten().map(|r| r.1 + 1).max().unwrap();
            let (px, py) = f.find(rows, &order_of(rows), w, i64::MAX).unwrap();
            f.place(rows, px, py, 1);
            below += py as u64 + 1;
        }
        let work = f.work();
        assert!(work.positions < 120_000 && below > 5 * work.positions, "{work:?} (linear scan: {below} origins)");
    }
}
