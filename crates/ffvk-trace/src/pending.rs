//! Calls waiting for their leave event.
//!
//! Nearly always the call left is the one just entered (one thread, no
//! nesting), so that one is kept outside the ordered map: a call costs no
//! map insertion and removal (and no moves of the large `Call` through the
//! map's nodes) on the common path.

use std::collections::BTreeMap;

use crate::call::Call;

/// A waiting call (boxed: it moves between the reader's slots by pointer) and the bytes
/// it has taken of its budget.
pub(crate) type Entry = (Box<Call>, u64);

/// Open calls by call number.
#[derive(Default)]
pub(crate) struct Pending {
    /// The most recently inserted call.
    last: Option<(u32, Entry)>,
    /// All others.
    rest: BTreeMap<u32, Entry>,
}

impl Pending {
    pub(crate) fn len(&self) -> usize {
        self.rest.len() + usize::from(self.last.is_some())
    }

    /// Adds call `no` and hands back its slot, so that the caller decodes the call's
    /// details where it waits (no move of the call after decoding).
    pub(crate) fn insert(&mut self, no: u32, entry: Entry) -> &mut Entry {
        if let Some((old, e)) = self.last.take() {
            self.rest.insert(old, e);
        }
        &mut self.last.insert((no, entry)).1
    }

    /// Whether `no` is the call inserted last and still waiting.
    #[inline]
    pub(crate) fn is_last(&self, no: u32) -> bool {
        matches!(&self.last, Some((n, _)) if *n == no)
    }

    /// The waiting call `no`, to decode its leave event in place.
    pub(crate) fn get_mut(&mut self, no: u32) -> Option<&mut Entry> {
        match &mut self.last {
            Some((n, e)) if *n == no => Some(e),
            _ => self.rest.get_mut(&no),
        }
    }

    pub(crate) fn remove(&mut self, no: u32) -> Option<Entry> {
        match &self.last {
            Some((n, _)) if *n == no => self.last.take().map(|(_, e)| e),
            _ => self.rest.remove(&no),
        }
    }

    /// The open call with the lowest number.
    pub(crate) fn pop_first(&mut self) -> Option<(u32, Entry)> {
        let last_first = match (&self.last, self.rest.first_key_value()) {
            (Some((n, _)), Some((m, _))) => n < m,
            (Some(_), None) => true,
            (None, _) => false,
        };
        if last_first {
            self.last.take()
        } else {
            self.rest.pop_first()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::value::FunctionSig;
    use std::sync::Arc;

    fn call(no: u32) -> Entry {
        let sig = Arc::new(FunctionSig { id: 0, name: Arc::from("f"), arg_names: Vec::new() });
        (Box::new(Call::new(no, 0, sig)), u64::from(no))
    }

    #[test]
    fn ordered_like_a_map() {
        let mut p = Pending::default();
        for no in [3, 1, 7, 5] {
            p.insert(no, call(no));
        }
        assert_eq!(p.len(), 4);
        assert_eq!(p.remove(7).map(|e| e.1), Some(7));
        assert!(p.remove(7).is_none());
        assert_eq!(p.get_mut(3).map(|e| e.1), Some(3));
        assert!(p.get_mut(7).is_none());
        p.insert(9, call(9)).1 = 90;
        assert_eq!(p.remove(9).map(|e| e.1), Some(90));
        p.insert(0, call(0));
        let order: Vec<u32> = std::iter::from_fn(|| p.pop_first().map(|(n, _)| n)).collect();
        assert_eq!(order, [0, 1, 3, 5]);
        assert_eq!(p.len(), 0);
    }
}
