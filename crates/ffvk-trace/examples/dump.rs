//! Print a trace the way `apitrace dump --verbose --color=never` does.
//!
//! Usage: `cargo run -p ffvk-trace --example dump -- [--thread-ids] TRACE`

use std::io::{BufWriter, Write};
use std::process::ExitCode;

use ffvk_trace::{DumpOptions, TraceReader};

fn main() -> ExitCode {
    let mut opts = DumpOptions::default();
    let mut path = None;
    for arg in std::env::args().skip(1) {
        match arg.as_str() {
            "--thread-ids" => opts.thread_ids = true,
            "--no-call-nos" => opts.call_nos = false,
            "--no-arg-names" => opts.arg_names = false,
            _ => path = Some(arg),
        }
    }
    let Some(path) = path else {
        eprintln!("usage: dump [--thread-ids] [--no-call-nos] [--no-arg-names] TRACE");
        return ExitCode::from(2);
    };
    let reader = match TraceReader::open(&path) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {path}: {e}");
            return ExitCode::FAILURE;
        }
    };
    let stdout = std::io::stdout();
    let mut out = BufWriter::new(stdout.lock());
    for (name, value) in reader.properties() {
        let _ = writeln!(out, "// {name} = \"{value}\"");
    }
    for call in reader {
        match call {
            Ok(call) => {
                if writeln!(out, "{}", call.dump(&opts)).is_err() {
                    // Broken pipe (e.g. piped into `head`): stop quietly.
                    return ExitCode::SUCCESS;
                }
            }
            Err(e) => {
                let _ = out.flush();
                eprintln!("error: {e}");
                return ExitCode::FAILURE;
            }
        }
    }
    let _ = out.flush();
    ExitCode::SUCCESS
}
