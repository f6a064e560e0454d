//! The persistent shader and pipeline cache (on by default, like Mesa's shader disk cache).
//!
//! Location: `$FFVK_CACHE_DIR`, else `$FFVK_PIPELINE_CACHE_DIR` (the older name), else
//! `$XDG_CACHE_HOME/ffvk`, else `$HOME/.cache/ffvk`; `FFVK_CACHE=0` turns it off. Inside,
//! one directory per (ffvk version, device's pipelineCacheUUID, driver version, vendor and
//! device id), so another driver or ffvk build never reads these files:
//!
//! - `spv/<hash>.spv`: the SPIR-V of one (stage, shader key), keyed by the text of its
//!   defines plus a hash of the GLSL sources and the generator as embedded in this binary
//!   (`ffvk_shadergen::sources_hash`), so a warm start skips shaderc entirely (on lavapipe
//!   that is most of the time to first frame);
//! - `pipelines.bin`: the VkPipelineCache data, loaded at start and saved at drop.
//!
//! Every file carries a magic, its full key and an FNV-1a checksum of its payload: a
//! truncated or corrupted file, or another key that hashed to the same name, is ignored
//! (the first two with a warning) and rewritten. Files are written to a temporary name and
//! renamed into place, so concurrent processes never read a partial file (the last writer
//! wins). With `FFVK_GLSL_DIR` (sources from disk) SPIR-V is neither read nor written. The `spv` directory is bounded (`FFVK_CACHE_MAX_MB`, default 64): when opening
//! and when saving, the oldest entries are removed until it is within 3/4 of the bound.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use ffvk_vk::Device;

const MAGIC: &[u8; 8] = b"FFVKC001";

/// Counters of one renderer's use of the cache (tests, diagnostics).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DiskCacheStats {
    /// SPIR-V modules read from the cache (shaderc skipped).
    pub spirv_hits: u64,
    /// SPIR-V modules compiled and written to the cache.
    pub spirv_writes: u64,
    /// Files ignored because they were corrupt (bad magic, length or checksum).
    pub corrupt: u64,
}

/// An open cache directory.
pub(crate) struct DiskCache {
    dir: PathBuf,
    max_bytes: u64,
    pub(crate) stats: DiskCacheStats,
}

/// FNV-1a, 64 bits: stable across builds and platforms (std's hashers are not promised to be).
pub(crate) fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| (h ^ b as u64).wrapping_mul(0x0100_0000_01b3))
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

impl DiskCache {
    /// Opens (creates) the cache directory for `device`, or None when turned off or not
    /// creatable (reported once per renderer through the log).
    pub(crate) fn open(device: &Device) -> Option<Self> {
        if std::env::var_os("FFVK_CACHE").is_some_and(|v| v == "0" || v == "off") {
            return None;
        }
        let var = |n: &str| std::env::var_os(n).filter(|v| !v.is_empty()).map(PathBuf::from);
        let root = var("FFVK_CACHE_DIR")
            .or_else(|| var("FFVK_PIPELINE_CACHE_DIR"))
            .or_else(|| var("XDG_CACHE_HOME").map(|d| d.join("ffvk")))
            .or_else(|| var("HOME").map(|d| d.join(".cache").join("ffvk")))?;
        let caps = device.caps();
        let [driver, vendor, id] = caps.driver_version;
        let key = format!(
            "{}-{}-{driver:08x}-{vendor:04x}-{id:04x}",
            env!("CARGO_PKG_VERSION"),
            hex(&caps.pipeline_cache_uuid)
        );
        let dir = root.join(key);
        if let Err(e) = std::fs::create_dir_all(dir.join("spv")) {
            log::warn!("ffvk: shader cache {} disabled: {e}", dir.display());
            return None;
        }
        let max_mb = std::env::var("FFVK_CACHE_MAX_MB").ok().and_then(|v| v.parse::<u64>().ok()).unwrap_or(64);
        let cache = Self { dir, max_bytes: max_mb.max(1) << 20, stats: DiskCacheStats::default() };
        cache.trim();
        Some(cache)
    }

    /// The directory of this device's entries.
    pub(crate) fn dir(&self) -> &Path {
        &self.dir
    }

    fn spirv_path(&self, key: &str) -> PathBuf {
        self.dir.join("spv").join(format!("{:016x}.spv", fnv1a(key.as_bytes())))
    }

    /// The SPIR-V saved under `key`, if a sound entry for exactly that key exists.
    pub(crate) fn spirv(&mut self, key: &str) -> Option<Vec<u32>> {
        if !sources_built_in() {
            return None;
        }
        let bytes = self.read(&self.spirv_path(key), key)?;
        if bytes.len() % 4 != 0 || bytes.is_empty() {
            return None;
        }
        self.stats.spirv_hits += 1;
        Some(bytes.chunks_exact(4).map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect())
    }

    /// Saves `words` under `key`.
    pub(crate) fn put_spirv(&mut self, key: &str, words: &[u32]) {
        if !sources_built_in() {
            return;
        }
        let bytes: Vec<u8> = words.iter().flat_map(|w| w.to_le_bytes()).collect();
        if self.write(&self.spirv_path(key), key, &bytes) {
            self.stats.spirv_writes += 1;
        }
    }

    /// The saved VkPipelineCache data (empty when none or corrupt).
    pub(crate) fn pipeline_data(&mut self) -> Vec<u8> {
        self.read(&self.dir.join("pipelines.bin"), "pipelines").unwrap_or_default()
    }

    /// Saves VkPipelineCache data (not beyond the size bound), then trims the SPIR-V entries.
    pub(crate) fn save_pipeline_data(&mut self, bytes: &[u8]) {
        if (bytes.len() as u64) <= self.max_bytes {
            self.write(&self.dir.join("pipelines.bin"), "pipelines", bytes);
        }
        self.trim();
    }

    /// Reads an entry: None when missing, for another key, or corrupt (counted, reported).
    fn read(&mut self, path: &Path, key: &str) -> Option<Vec<u8>> {
        let data = std::fs::read(path).ok()?;
        match parse(&data, key) {
            Ok(Some(payload)) => Some(payload.to_vec()),
            Ok(None) => None,
            Err(why) => {
                self.stats.corrupt += 1;
                log::warn!("ffvk: cache file {} ignored ({why}); it will be rewritten", path.display());
                None
            }
        }
    }

    /// Writes an entry atomically (temporary file, then rename); false on failure (logged).
    fn write(&self, path: &Path, key: &str, payload: &[u8]) -> bool {
        static SEQ: AtomicU64 = AtomicU64::new(0);
        let mut data = Vec::with_capacity(payload.len() + key.len() + 32);
        data.extend_from_slice(MAGIC);
        data.extend_from_slice(&(key.len() as u32).to_le_bytes());
        data.extend_from_slice(key.as_bytes());
        data.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        data.extend_from_slice(&fnv1a(payload).to_le_bytes());
        data.extend_from_slice(payload);
        let tmp = path.with_extension(format!("tmp.{}.{}", std::process::id(), SEQ.fetch_add(1, Ordering::Relaxed)));
        let r = std::fs::write(&tmp, &data).and_then(|()| std::fs::rename(&tmp, path));
        if let Err(e) = &r {
            let _ = std::fs::remove_file(&tmp);
            log::warn!("ffvk: cannot write cache file {}: {e}", path.display());
        }
        r.is_ok()
    }

    /// Removes the oldest SPIR-V entries (and stale temporary files) while the directory
    /// is over its bound, down to 3/4 of it.
    fn trim(&self) {
        let Ok(entries) = std::fs::read_dir(self.dir.join("spv")) else { return };
        let mut files: Vec<(std::time::SystemTime, u64, PathBuf)> = entries
            .flatten()
            .filter_map(|e| {
                let m = e.metadata().ok()?;
                Some((m.modified().ok()?, m.len(), e.path()))
            })
            .collect();
        let mut total: u64 = files.iter().map(|f| f.1).sum();
        if total <= self.max_bytes {
            return;
        }
        files.sort();
        for (_, len, path) in files {
            if total <= self.max_bytes / 4 * 3 {
                break;
            }
            if std::fs::remove_file(&path).is_ok() {
                total = total.saturating_sub(len);
            }
        }
    }
}

/// Splits an entry into its payload: Ok(None) for another key, Err for a damaged file.
fn parse<'a>(data: &'a [u8], key: &str) -> Result<Option<&'a [u8]>, &'static str> {
    let rest = data.strip_prefix(MAGIC.as_slice()).ok_or("bad magic")?;
    let take = |r: &'a [u8], n: usize| (r.len() >= n).then(|| r.split_at(n)).ok_or("truncated");
    let (len, rest) = take(rest, 4)?;
    let (stored_key, rest) = take(rest, u32::from_le_bytes(len.try_into().unwrap_or([0; 4])) as usize)?;
    let (len, rest) = take(rest, 8)?;
    let (sum, payload) = take(rest, 8)?;
    let len = u64::from_le_bytes(len.try_into().unwrap_or([0; 8]));
    if payload.len() as u64 != len {
        return Err("truncated");
    }
    if u64::from_le_bytes(sum.try_into().unwrap_or([0; 8])) != fnv1a(payload) {
        return Err("checksum mismatch");
    }
    Ok((stored_key == key.as_bytes()).then_some(payload))
}

/// Whether the GLSL sources are the built-in ones the key's hash describes (`FFVK_GLSL_DIR`
/// reads them from disk for shader development: then no SPIR-V is cached).
fn sources_built_in() -> bool {
    std::env::var_os("FFVK_GLSL_DIR").is_none()
}

/// The cache key of one stage's SPIR-V: the stage, the hash of the GLSL sources and
/// generator compiled into this binary ([`ffvk_shadergen::sources_hash`]) and the defines.
pub(crate) fn spirv_key(stage: ffvk_shadergen::Stage, defines: &[(String, String)]) -> String {
    key_text(ffvk_shadergen::sources_hash(), stage, defines)
}

fn key_text(sources_hash: u64, stage: ffvk_shadergen::Stage, defines: &[(String, String)]) -> String {
    let mut key = format!("{stage:?}\nsources {sources_hash:016x}\n");
    for (k, v) in defines {
        key.push_str(k);
        key.push('=');
        key.push_str(v);
        key.push('\n');
    }
    key
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entries_round_trip_and_damage_is_detected() {
        let dir = std::env::temp_dir().join(format!("ffvk-disk-cache-unit-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("spv")).unwrap();
        let mut c = DiskCache { dir: dir.clone(), max_bytes: 1 << 20, stats: DiskCacheStats::default() };
        assert_eq!(c.spirv("a"), None);
        c.put_spirv("a", &[0x0723_0203, 7, 8]);
        assert_eq!(c.spirv("a"), Some(vec![0x0723_0203, 7, 8]));
        // Another key with the same file name (simulated): a miss, not corruption.
        let path = c.spirv_path("a");
        std::fs::copy(&path, c.spirv_path("b")).unwrap();
        assert_eq!(c.spirv("b"), None);
        assert_eq!(c.stats.corrupt, 0);
        // A flipped payload byte and a truncated file are corrupt.
        let mut data = std::fs::read(&path).unwrap();
        *data.last_mut().unwrap() ^= 1;
        std::fs::write(&path, &data).unwrap();
        assert_eq!(c.spirv("a"), None);
        std::fs::write(&path, &data[..data.len() - 3]).unwrap();
        assert_eq!(c.spirv("a"), None);
        assert_eq!(c.stats.corrupt, 2);
        // Rewritten after the damage.
        c.put_spirv("a", &[1, 2]);
        assert_eq!(c.spirv("a"), Some(vec![1, 2]));
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn the_key_carries_the_embedded_sources_hash() {
        use ffvk_shadergen::Stage;
        let defines = vec![("FOG".to_string(), "1".to_string())];
        let key = spirv_key(Stage::Fragment, &defines);
        assert!(key.contains(&format!("sources {:016x}\n", ffvk_shadergen::sources_hash())), "{key}");
        // Other sources (an edited GLSL file changes the hash), another stage or other
        // defines: another key, so another file name and never the old SPIR-V.
        let other = key_text(ffvk_shadergen::sources_hash() ^ 1, Stage::Fragment, &defines);
        assert_ne!(other, key);
        assert_ne!(fnv1a(other.as_bytes()), fnv1a(key.as_bytes()));
        assert_ne!(spirv_key(Stage::Vertex, &defines), key);
        assert_ne!(spirv_key(Stage::Fragment, &[]), key);
    }

    #[test]
    fn the_spirv_directory_stays_bounded() {
        let dir = std::env::temp_dir().join(format!("ffvk-disk-cache-trim-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("spv")).unwrap();
        let mut c = DiskCache { dir: dir.clone(), max_bytes: 64 << 10, stats: DiskCacheStats::default() };
        let words = vec![0u32; 4096]; // 16 KiB each
        for i in 0..10 {
            c.put_spirv(&format!("k{i}"), &words);
        }
        c.trim();
        let total: u64 =
            std::fs::read_dir(dir.join("spv")).unwrap().flatten().map(|e| e.metadata().unwrap().len()).sum();
        assert!(total <= 48 << 10, "{total} bytes left");
        assert!(total > 0);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
