//! Generates two look-up tables for the debug messages (`src/debug.rs`):
//! - which function each source line of this crate lies in, and that function's GL name
//!   (taken from the doc comment of the `Gl` trait method of the same name, "/// glFoo."),
//!   so a recorded GL error names the GL call without every error site passing the name;
//! - GL enum names by value, from `src/consts.rs`, so messages name the offending value.

use std::fmt::Write as _;
use std::path::Path;

fn main() {
    println!("cargo:rerun-if-changed=src");
    let src = Path::new("src");
    let mut files = Vec::new();
    collect(src, &mut files);
    files.sort();

    let api = std::fs::read_to_string(src.join("api.rs")).unwrap_or_default();
    let gl_names = trait_gl_names(&api);

    let mut out = String::from("/// (file under src/, [(first line, function, GL name or \"\")]), by file.\n");
    out.push_str("pub(crate) type Lines = &'static [(u32, &'static str, &'static str)];\n");
    out.push_str("pub(crate) static FUNCTIONS: &[(&str, Lines)] = &[\n");
    for path in &files {
        let Ok(text) = std::fs::read_to_string(path) else { continue };
        let rel = path.strip_prefix(src).unwrap_or(path).to_string_lossy().replace('\\', "/");
        let _ = write!(out, "    ({rel:?}, &[");
        for (line, name) in functions(&text) {
            let gl = gl_names.iter().find(|(f, _)| *f == name).map_or("", |(_, g)| g.as_str());
            let _ = write!(out, "({line}, {name:?}, {gl:?}), ");
        }
        out.push_str("]),\n");
    }
    out.push_str("];\n\n");

    let consts = std::fs::read_to_string(src.join("consts.rs")).unwrap_or_default();
    let mut enums = enum_values(&consts);
    // The first name given to a value wins (consts.rs lists the core names first).
    enums.sort_by_key(|&(v, _)| v);
    enums.dedup_by_key(|e| e.0);
    out.push_str("/// (value, GL name), sorted by value.\n");
    out.push_str("pub(crate) static ENUMS: &[(u32, &str)] = &[\n");
    for (v, name) in enums {
        let _ = writeln!(out, "    ({v:#x}, \"GL_{name}\"),");
    }
    out.push_str("];\n");

    let dest = Path::new(&std::env::var("OUT_DIR").expect("OUT_DIR")).join("debug_tables.rs");
    std::fs::write(dest, out).expect("write debug_tables.rs");
}

fn collect(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    let Ok(rd) = std::fs::read_dir(dir) else { return };
    for e in rd.flatten() {
        let p = e.path();
        if p.is_dir() {
            collect(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// `fn name` declarations: (1-based line, name).
fn functions(text: &str) -> Vec<(usize, String)> {
    let mut v = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let t = line.trim_start();
        if t.starts_with("//") {
            continue;
        }
        if let Some(name) = fn_name(t) {
            v.push((i + 1, name));
        }
    }
    v
}

/// The name declared by a line that starts a function item.
fn fn_name(t: &str) -> Option<String> {
    let mut rest = t;
    for prefix in ["pub(crate) ", "pub(super) ", "pub ", "const ", "unsafe "] {
        rest = rest.strip_prefix(prefix).unwrap_or(rest);
    }
    let rest = rest.strip_prefix("fn ")?;
    let name: String = rest.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
    (!name.is_empty()).then_some(name)
}

/// (trait method, GL name) from the `/// glFoo...` line opening each method's doc comment.
fn trait_gl_names(api: &str) -> Vec<(String, String)> {
    let mut v = Vec::new();
    let mut first_doc: Option<&str> = None;
    for line in api.lines() {
        let t = line.trim_start();
        if let Some(doc) = t.strip_prefix("///") {
            first_doc.get_or_insert(doc.trim());
            continue;
        }
        if t.starts_with("#[") {
            continue;
        }
        if let (Some(doc), Some(name)) = (first_doc, fn_name(t)) {
            let gl: String = doc
                .split(|c: char| !(c.is_alphanumeric() || c == '/'))
                .find(|w| w.starts_with("gl") && w.len() > 2)
                .unwrap_or("")
                .to_string();
            if !gl.is_empty() {
                v.push((name, gl));
            }
        }
        first_doc = None;
    }
    v
}

/// `pub const NAME: T = value;` lines.
fn enum_values(consts: &str) -> Vec<(u64, String)> {
    let mut v = Vec::new();
    for line in consts.lines() {
        let Some(rest) = line.trim().strip_prefix("pub const ") else { continue };
        let Some((name, rest)) = rest.split_once(':') else { continue };
        let Some((_, value)) = rest.split_once('=') else { continue };
        let value = value.trim().trim_end_matches(';').replace('_', "");
        let parsed = match value.strip_prefix("0x") {
            Some(hex) => u64::from_str_radix(hex, 16).ok(),
            None => value.parse().ok(),
        };
        if let Some(x) = parsed.filter(|&x| x <= u32::MAX as u64) {
            v.push((x, name.trim().to_string()));
        }
    }
    v
}
