//! `cm_demo` binary: parses the command line and runs headless or windowed.
#![forbid(unsafe_code)]

use std::process::ExitCode;

use clap::Parser;
use cm_demo::cli::Args;
use cm_demo::{headless, DemoError};

fn main() -> ExitCode {
    let args = Args::parse();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("cm_demo: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run(args: &Args) -> Result<(), DemoError> {
    if args.headless || args.contact_sheet.is_some() || args.polycube_sheet.is_some() {
        let report = headless::run(args)?;
        println!("{}", report.state.title(Some(report.fps)));
        println!(
            "{} frames at {}x{}, cube map {}: {:.1} fps",
            report.frames,
            args.size.0,
            args.size.1,
            args.cube_size(),
            report.fps
        );
        return check(report.problems, report.gl_error);
    }
    windowed(args)
}

/// Fails the run on validation messages or a pending GL error, after printing them.
fn check(problems: Vec<String>, gl_error: u32) -> Result<(), DemoError> {
    for p in &problems {
        eprintln!("cm_demo: validation: {p}");
    }
    if !problems.is_empty() {
        return Err(DemoError::new(format!("{} validation message(s)", problems.len())));
    }
    if gl_error != ffvk::gl::NO_ERROR {
        return Err(DemoError::new(format!("GL error 0x{gl_error:04X} at the end of the run")));
    }
    Ok(())
}

#[cfg(feature = "window")]
fn windowed(args: &Args) -> Result<(), DemoError> {
    let report = cm_demo::window::run(args)?;
    println!("{}", report.state.title(Some(report.fps)));
    check(report.problems, report.gl_error)
}

#[cfg(not(feature = "window"))]
fn windowed(_args: &Args) -> Result<(), DemoError> {
    Err(DemoError::new("this build has no window support (build with --features window), use --headless"))
}
