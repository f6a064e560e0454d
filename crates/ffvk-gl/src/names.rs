//! Maps keyed by GL object names.
//!
//! Every draw looks several names up (the bound framebuffer, its attachments, the textures
//! behind them: `fbo.rs` `target_of` / `status_of`, per glBegin and per glEnd), and with
//! std's SipHash those lookups showed in profiles of immediate-mode traces (10,000
//! glBegin/glEnd per frame). GL names are small integers the program or glGen* picks; a
//! multiplicative hash spreads them well enough, and a program that picks colliding names
//! only slows itself down.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

/// Multiplier of Fibonacci hashing (2^64 / φ, odd).
const K: u64 = 0x9E37_79B9_7F4A_7C15;

/// A fast hasher for integer keys (GL names).
#[derive(Clone, Copy, Debug, Default)]
pub struct NameHasher(u64);

impl NameHasher {
    #[inline]
    fn add(&mut self, x: u64) {
        self.0 = (self.0.rotate_left(5) ^ x).wrapping_mul(K);
    }
}

impl Hasher for NameHasher {
    #[inline]
    fn finish(&self) -> u64 {
        self.0
    }

    #[inline]
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.add(u64::from(b));
        }
    }

    #[inline]
    fn write_u32(&mut self, n: u32) {
        self.add(u64::from(n));
    }

    #[inline]
    fn write_u64(&mut self, n: u64) {
        self.add(n);
    }
}

/// A map keyed by GL object names, hashed with [`NameHasher`].
pub type NameMap<V> = HashMap<u32, V, BuildHasherDefault<NameHasher>>;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_spread_over_buckets() {
        // Consecutive names (what glGen* hands out) land in distinct buckets of a
        // power-of-two table, and the top bits (hashbrown's tags) vary too.
        let hash = |n: u32| {
            let mut h = NameHasher::default();
            h.write_u32(n);
            h.finish()
        };
        let low: std::collections::HashSet<u64> = (0..1024).map(|n| hash(n) & 1023).collect();
        assert_eq!(low.len(), 1024);
        let tags: std::collections::HashSet<u64> = (0..1024).map(|n| hash(n) >> 57).collect();
        assert!(tags.len() > 64, "{} distinct tags", tags.len());
        let mut m = NameMap::default();
        m.insert(7, "seven");
        m.insert(u32::MAX, "max");
        assert_eq!((m.get(&7), m.get(&u32::MAX), m.get(&8)), (Some(&"seven"), Some(&"max"), None));
    }
}
