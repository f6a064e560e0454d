//! A private Xvfb X server for tests that open windows.
//!
//! Xvfb chooses the display number itself (`-displayfd`): it skips displays whose server
//! is alive, reclaims stale lock files and sockets, and writes the number it took once it
//! accepts clients. Guessing a number from outside and checking `/tmp/.X11-unix` instead
//! fails on machines where other servers, or servers killed without cleanup, hold the
//! guessed range. The server is stopped with SIGTERM, so it removes its own lock file and
//! socket; SIGKILL (`Child::kill`) would leave both behind for the next run.
//!
//! ```no_run
//! let x = ffvk_xvfb::Xvfb::start(640, 480).expect("Xvfb");
//! std::process::Command::new("xdpyinfo").env("DISPLAY", x.display()).status().unwrap();
//! ```

use std::fs::File;
use std::io::{BufRead, BufReader, Read};
use std::path::PathBuf;
use std::process::{Child, Command, Stdio};
use std::sync::mpsc;
use std::time::Duration;

/// How long Xvfb may take to accept clients: well under a second when idle, seconds on a
/// loaded 2-core machine.
pub const READY_TIMEOUT: Duration = Duration::from_secs(30);

/// How long a stopped server may take to exit after SIGTERM before it is killed.
const STOP_TIMEOUT: Duration = Duration::from_secs(5);

/// Why no server could be started.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The `Xvfb` executable could not be run (not installed: Debian's `xvfb`).
    #[error("cannot run Xvfb (Debian package xvfb): {0}")]
    Spawn(#[source] std::io::Error),
    /// Xvfb exited before it accepted clients; `log` is what it printed.
    #[error("Xvfb exited before it accepted clients ({status}); it printed:\n{log}")]
    Exited {
        /// Its exit status.
        status: std::process::ExitStatus,
        /// The end of its standard error.
        log: String,
    },
    /// Xvfb did not name a display within [`READY_TIMEOUT`]; `log` is what it printed.
    #[error("Xvfb named no display within {READY_TIMEOUT:?}; it printed:\n{log}")]
    Timeout {
        /// The end of its standard error.
        log: String,
    },
    /// Xvfb wrote something other than a display number.
    #[error("Xvfb wrote {0:?} where a display number belongs")]
    BadDisplay(String),
    /// Its log file could not be created.
    #[error("cannot create Xvfb's log file {path}: {source}")]
    Log {
        /// The file.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
}

/// A running Xvfb server, stopped (SIGTERM, then SIGKILL) when dropped.
#[derive(Debug)]
pub struct Xvfb {
    child: Child,
    display: String,
    log: PathBuf,
}

impl Xvfb {
    /// Starts Xvfb with one `width`×`height`×24 screen on a display it picks, and returns
    /// once it accepts clients.
    pub fn start(width: u32, height: u32) -> Result<Xvfb, Error> {
        use std::sync::atomic::{AtomicU32, Ordering};
        static SERIAL: AtomicU32 = AtomicU32::new(0);
        let log = std::env::temp_dir().join(format!(
            "ffvk-xvfb-{}-{}.log",
            std::process::id(),
            SERIAL.fetch_add(1, Ordering::Relaxed)
        ));
        let log_file = File::create(&log).map_err(|source| Error::Log { path: log.clone(), source })?;
        let mut child = Command::new("Xvfb")
            // fd 1 is our pipe: Xvfb writes the display number there once it listens.
            .args(["-displayfd", "1", "-nolisten", "tcp", "-screen", "0"])
            .arg(format!("{width}x{height}x24"))
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            // A file, not a pipe: a chatty server must never block on a full pipe.
            .stderr(Stdio::from(log_file))
            .spawn()
            .map_err(Error::Spawn)?;
        let stdout = child.stdout.take().expect("stdout is piped");
        let (tx, rx) = mpsc::channel();
        // A thread, so the wait has a deadline; it ends when Xvfb writes or exits.
        std::thread::spawn(move || {
            let mut line = String::new();
            let read = BufReader::new(stdout).read_line(&mut line);
            let _ = tx.send(read.map(|_| line));
        });
        let mut server = Xvfb { child, display: String::new(), log };
        match rx.recv_timeout(READY_TIMEOUT) {
            Ok(Ok(line)) if !line.trim().is_empty() => {
                let n: u32 = line.trim().parse().map_err(|_| Error::BadDisplay(line.clone()))?;
                server.display = format!(":{n}");
                Ok(server)
            }
            Err(mpsc::RecvTimeoutError::Timeout) => Err(Error::Timeout { log: server.log_tail() }),
            // End of file or a read error: Xvfb has exited (or is about to).
            _ => {
                let status = server.child.wait().map_err(Error::Spawn)?;
                Err(Error::Exited { status, log: server.log_tail() })
            }
        }
    }

    /// The display, as `DISPLAY` takes it (`:N`).
    pub fn display(&self) -> &str {
        &self.display
    }

    /// The last lines Xvfb printed (its standard error).
    fn log_tail(&self) -> String {
        let mut text = String::new();
        if let Ok(mut f) = File::open(&self.log) {
            let _ = f.read_to_string(&mut text);
        }
        let lines: Vec<&str> = text.lines().collect();
        lines[lines.len().saturating_sub(20)..].join("\n")
    }
}

impl Drop for Xvfb {
    fn drop(&mut self) {
        if let Ok(None) = self.child.try_wait() {
            // SIGTERM lets Xvfb remove /tmp/.X<n>-lock and its socket.
            let _ = Command::new("kill").args(["-TERM", &self.child.id().to_string()]).stderr(Stdio::null()).status();
            let start = std::time::Instant::now();
            while matches!(self.child.try_wait(), Ok(None)) && start.elapsed() < STOP_TIMEOUT {
                std::thread::sleep(Duration::from_millis(10));
            }
            let _ = self.child.kill();
        }
        let _ = self.child.wait();
        let _ = std::fs::remove_file(&self.log);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two servers at once get different displays and listen on their sockets; dropping
    /// them leaves no lock file behind.
    #[test]
    fn two_servers_get_their_own_displays_and_clean_up() {
        let (a, b) = match (Xvfb::start(64, 64), Xvfb::start(64, 64)) {
            (Ok(a), Ok(b)) => (a, b),
            (Err(e), _) | (_, Err(e)) => {
                assert!(std::env::var_os("CI").is_none(), "{e} (CI is set: Xvfb is required)");
                eprintln!("SKIPPED (not under CI): {e}");
                return;
            }
        };
        assert_ne!(a.display(), b.display());
        let number = |x: &Xvfb| x.display()[1..].to_string();
        for x in [&a, &b] {
            let socket = PathBuf::from(format!("/tmp/.X11-unix/X{}", number(x)));
            assert!(socket.exists(), "{} while the server runs", socket.display());
        }
        let locks: Vec<PathBuf> =
            [&a, &b].iter().map(|x| PathBuf::from(format!("/tmp/.X{}-lock", number(x)))).collect();
        let pids = [a.child.id(), b.child.id()];
        drop((a, b));
        // Gone, or taken since by a server of another test run.
        for lock in &locks {
            let holder = std::fs::read_to_string(lock).ok().and_then(|s| s.trim().parse::<u32>().ok());
            assert!(!matches!(holder, Some(pid) if pids.contains(&pid)), "{} left behind", lock.display());
        }
    }
}
