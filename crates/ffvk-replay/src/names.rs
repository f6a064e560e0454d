//! Trace object names → ffvk object names.
//!
//! The traced program got its names from the driver it ran on; ffvk hands
//! out its own. Every call that takes a name goes through a [`NameMap`].

use std::collections::HashMap;

/// One namespace (textures, display lists, framebuffers or renderbuffers).
#[derive(Debug, Default)]
pub struct NameMap {
    map: HashMap<u32, u32>,
}

impl NameMap {
    /// Records that trace name `trace` is ffvk name `ours`.
    pub fn insert(&mut self, trace: u32, ours: u32) {
        if trace != 0 {
            self.map.insert(trace, ours);
        }
    }

    /// The ffvk name of `trace`, if one was recorded (0 always maps to 0).
    pub fn get(&self, trace: u32) -> Option<u32> {
        if trace == 0 {
            Some(0)
        } else {
            self.map.get(&trace).copied()
        }
    }

    /// The ffvk name of `trace`, creating one with `gen` when the program
    /// used a name it never generated (legal in compatibility GL: binding an
    /// unused name creates the object).
    pub fn get_or_gen(&mut self, trace: u32, gen: impl FnOnce() -> u32) -> u32 {
        if trace == 0 {
            return 0;
        }
        *self.map.entry(trace).or_insert_with(gen)
    }

    /// The ffvk name of `trace` for a lookup-only use (delete, is-queries):
    /// an unknown name maps to a name ffvk never handed out (so the call
    /// sees "no such object", as GL would).
    pub fn lookup(&self, trace: u32) -> u32 {
        self.get(trace).unwrap_or(u32::MAX - trace.min(1 << 20))
    }

    /// Forgets `trace` (after the program deleted it).
    pub fn remove(&mut self, trace: u32) -> Option<u32> {
        self.map.remove(&trace)
    }
}

/// All namespaces of one context.
#[derive(Debug, Default)]
pub struct Names {
    /// Texture objects.
    pub textures: NameMap,
    /// Display lists.
    pub lists: NameMap,
    /// Framebuffer objects.
    pub framebuffers: NameMap,
    /// Renderbuffer objects.
    pub renderbuffers: NameMap,
    /// Buffer objects.
    pub buffers: NameMap,
    /// Sampler objects.
    pub samplers: NameMap,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_is_identity_and_unknown_names_are_created() {
        let mut m = NameMap::default();
        assert_eq!(m.get(0), Some(0));
        m.insert(5, 1);
        assert_eq!(m.get(5), Some(1));
        assert_eq!(m.get_or_gen(7, || 9), 9);
        assert_eq!(m.get_or_gen(7, || 10), 9);
        assert_eq!(m.remove(5), Some(1));
        assert_eq!(m.get(5), None);
        assert_ne!(m.lookup(5), 1);
    }
}
