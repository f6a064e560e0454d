//! Footprint rows stored flat: every row's runs in one vector, with the
//! start of each row.  A footprint was a vector per row — one allocation
//! per row, twice for a half turn, for every chart, rotation and density
//! of every packing attempt (the allocator was 10–25 % of the profiles).

use std::ops::Index;

/// Sorted, disjoint closed column runs per row, stored flat.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Rows {
    runs: Vec<(i64, i64)>,
    /// Row r is `runs[start[r] .. start[r + 1]]`.
    start: Vec<u32>,
}

impl Rows {
    /// Rows from flat runs and row starts (`start[0] == 0`, one more entry
    /// than rows, the last `runs.len()`).
    pub(crate) fn from_parts(runs: Vec<(i64, i64)>, start: Vec<u32>) -> Self {
        debug_assert!(start.first() == Some(&0) && start.last().map(|&s| s as usize) == Some(runs.len()));
        Rows { runs, start }
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.start.len().saturating_sub(1)
    }

    /// Whether there are no rows.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The rows, bottom to top.
    pub fn iter(&self) -> impl DoubleEndedIterator<Item = &[(i64, i64)]> + '_ {
        self.start.windows(2).map(|w| &self.runs[w[0] as usize..w[1] as usize])
    }
}

impl Index<usize> for Rows {
    type Output = [(i64, i64)];

    fn index(&self, r: usize) -> &[(i64, i64)] {
        &self.runs[self.start[r] as usize..self.start[r + 1] as usize]
    }
}

impl From<&[Vec<(i64, i64)>]> for Rows {
    fn from(rows: &[Vec<(i64, i64)>]) -> Self {
        let mut start = Vec::with_capacity(rows.len() + 1);
        start.push(0);
        let mut runs = Vec::with_capacity(rows.iter().map(Vec::len).sum());
        for r in rows {
            runs.extend_from_slice(r);
            start.push(runs.len() as u32);
        }
        Rows { runs, start }
    }
}

/// Read access to footprint rows, flat ([`Rows`]) or one vector per row
/// (the atlas side and the tests build those).
pub trait Footprint {
    /// Number of rows.
    fn rows(&self) -> usize;
    /// Row `r`'s runs.
    fn row(&self, r: usize) -> &[(i64, i64)];
}

impl Footprint for Rows {
    fn rows(&self) -> usize {
        self.len()
    }
    fn row(&self, r: usize) -> &[(i64, i64)] {
        &self[r]
    }
}

impl Footprint for [Vec<(i64, i64)>] {
    fn rows(&self) -> usize {
        self.len()
    }
    fn row(&self, r: usize) -> &[(i64, i64)] {
        &self[r]
    }
}

impl<const N: usize> Footprint for [Vec<(i64, i64)>; N] {
    fn rows(&self) -> usize {
        N
    }
    fn row(&self, r: usize) -> &[(i64, i64)] {
        &self[r]
    }
}

impl Footprint for Vec<Vec<(i64, i64)>> {
    fn rows(&self) -> usize {
        self.len()
    }
    fn row(&self, r: usize) -> &[(i64, i64)] {
        &self[r]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flat_rows_read_back_as_built() {
        let v: Vec<Vec<(i64, i64)>> = vec![vec![(0, 3)], vec![], vec![(1, 2), (5, 9)]];
        let r = Rows::from(&v[..]);
        assert_eq!(r.len(), 3);
        assert_eq!(r.iter().collect::<Vec<_>>(), v.iter().map(Vec::as_slice).collect::<Vec<_>>());
        assert_eq!(&r[2], &[(1, 2), (5, 9)]);
        assert_eq!(r.row(1), &[] as &[(i64, i64)]);
        assert!(Rows::default().is_empty());
    }
}
