//! The coverage and error-parity report: printed to stderr at the end of a
//! replay and optionally written as JSON (`--report FILE`).

use std::collections::BTreeMap;
use std::io::Write;

use serde_json::json;

/// A glGetError whose traced value ffvk did not reproduce.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Mismatch {
    /// Call number of the glGetError.
    pub call: u32,
    /// Value recorded in the trace.
    pub traced: u32,
    /// Value ffvk returned.
    pub ours: u32,
}

/// A state query whose traced answer ffvk did not reproduce.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct QueryMismatch {
    /// Call number of the first such query.
    pub call_no: u32,
    /// The query's name (`glGetIntegerv`).
    pub call: String,
    /// The pname queried, if the query takes one.
    pub pname: Option<u32>,
    /// The traced answer.
    pub trace: String,
    /// ffvk's answer.
    pub ffvk: String,
}

/// `GL_VIEWPORT (0x0BA2)`, or the hex value of an unnamed token.
fn pname_label(p: u32) -> String {
    match ffvk_gl::enum_name(p) {
        Some(n) => format!("{n} (0x{p:04X})"),
        None => format!("0x{p:04X}"),
    }
}

/// At most this many query mismatches are kept (each distinct (call, pname) once).
pub const MAX_QUERY_MISMATCHES: usize = 64;

/// Everything the replay observed.
#[derive(Debug, Default)]
pub struct Report {
    /// Calls read from the trace (all passes).
    pub calls: u64,
    /// Calls replayed through the `Gl` trait.
    pub replayed: u64,
    /// Calls accepted without effect.
    pub harmless: u64,
    /// Unsupported calls by label, with counts.
    pub unsupported: BTreeMap<String, u64>,
    /// Error-parity mismatches (first pass only).
    pub mismatches: Vec<Mismatch>,
    /// glGetError calls compared.
    pub error_checks: u64,
    /// State queries executed and compared (first pass only).
    pub query_checks: u64,
    /// Queries that answered differently, each distinct (call, pname) once,
    /// at most [`MAX_QUERY_MISMATCHES`].
    pub query_mismatches: Vec<QueryMismatch>,
    /// Query mismatches in all, repeats included.
    pub query_mismatch_count: u64,
    /// Queries ffvk rejected with a GL error, waiting for the trace's next glGetError
    /// to say whether GL rejected them too.
    pub pending_rejected: Vec<QueryMismatch>,
    /// Frames replayed (all passes).
    pub frames: u64,
    /// Snapshot files written.
    pub snapshots: Vec<String>,
    /// Validation-layer problems.
    pub validation: Vec<String>,
    /// Whether the replay ran under the validation layer (`None`: no
    /// context was created).
    pub validated: Option<bool>,
    /// Default framebuffer size used.
    pub size: (u32, u32),
}

impl Report {
    /// Counts an unsupported call.
    pub fn unsupported(&mut self, label: String) {
        *self.unsupported.entry(label).or_insert(0) += 1;
    }

    /// Records a query mismatch (once per (call, pname), capped).
    pub fn query_mismatch(&mut self, m: QueryMismatch) {
        self.query_mismatch_count += 1;
        let seen = self.query_mismatches.iter().any(|q| q.call == m.call && q.pname == m.pname);
        if !seen && self.query_mismatches.len() < MAX_QUERY_MISMATCHES {
            self.query_mismatches.push(m);
        }
    }

    /// A query ffvk answered with a GL error: judged at the trace's next glGetError.
    pub fn query_rejected(&mut self, m: QueryMismatch) {
        if self.pending_rejected.len() < MAX_QUERY_MISMATCHES {
            self.pending_rejected.push(m);
        }
    }

    /// The trace's glGetError returned `traced`: an error means GL rejected the pending
    /// queries too (the error itself is compared as error parity); none means GL
    /// answered them, so ffvk's rejections were mismatches.
    pub fn error_checked(&mut self, traced: u32) {
        let pending = std::mem::take(&mut self.pending_rejected);
        if traced == 0 {
            pending.into_iter().for_each(|m| self.query_mismatch(m));
        }
    }

    /// End of the replay: rejections no glGetError judged are mismatches (the trace
    /// recorded GL's answer).
    pub fn finish(&mut self) {
        self.error_checked(0);
    }

    /// Share of GL calls that were replayed or accepted.
    pub fn supported_share(&self) -> f64 {
        let missing: u64 = self.unsupported.values().sum();
        let total = self.replayed + self.harmless + missing;
        if total == 0 {
            1.0
        } else {
            (self.replayed + self.harmless) as f64 / total as f64
        }
    }

    /// The JSON form.
    pub fn to_json(&self) -> serde_json::Value {
        json!({
            "size": [self.size.0, self.size.1],
            "calls": self.calls,
            "replayed": self.replayed,
            "harmless": self.harmless,
            "frames": self.frames,
            "supported_share": self.supported_share(),
            "unsupported": self.unsupported.iter().map(|(k, v)| json!({"call": k, "count": v})).collect::<Vec<_>>(),
            "error_checks": self.error_checks,
            "error_mismatches": self.mismatches.iter().map(|m| json!({
                "call": m.call,
                "traced": format!("0x{:04x}", m.traced),
                "ffvk": format!("0x{:04x}", m.ours),
            })).collect::<Vec<_>>(),
            "query_checks": self.query_checks,
            "query_mismatch_count": self.query_mismatch_count,
            "query_mismatches": self.query_mismatches.iter().map(|m| json!({
                "call_no": m.call_no,
                "call": m.call,
                "pname": m.pname.map(pname_label),
                "trace": m.trace,
                "ffvk": m.ffvk,
            })).collect::<Vec<_>>(),
            "snapshots": self.snapshots,
            "validation_messages": self.validation,
            "validation": self.validated,
        })
    }

    /// The human summary (stderr).
    pub fn print(&self, out: &mut dyn Write) -> std::io::Result<()> {
        if self.unsupported.is_empty() {
            writeln!(out, "coverage: every call replayed or accepted")?;
        } else {
            writeln!(out, "coverage: {} call name(s) not supported by ffvk:", self.unsupported.len())?;
            for (name, n) in &self.unsupported {
                writeln!(out, "  {n:8}  {name}")?;
            }
        }
        writeln!(
            out,
            "coverage: {} replayed, {} accepted, {:.1}% supported",
            self.replayed,
            self.harmless,
            100.0 * self.supported_share()
        )?;
        for m in &self.mismatches {
            writeln!(out, "error parity: call {} glGetError traced 0x{:04x}, ffvk 0x{:04x}", m.call, m.traced, m.ours)?;
        }
        if self.query_checks > 0 {
            writeln!(
                out,
                "query parity: {} queries compared, {} mismatch(es)",
                self.query_checks, self.query_mismatch_count
            )?;
        }
        for m in &self.query_mismatches {
            let pname = m.pname.map(|p| format!(" {}", pname_label(p))).unwrap_or_default();
            writeln!(out, "query parity: call {} {}{pname} traced {}, ffvk {}", m.call_no, m.call, m.trace, m.ffvk)?;
        }
        for v in &self.validation {
            writeln!(out, "validation: {v}")?;
        }
        Ok(())
    }
}
