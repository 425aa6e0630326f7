//! Progress of a long run on stderr: indicatif's bar on a terminal, which draws nothing
//! anywhere else, so into a log or a pipe a plain line instead, every
//! [`LINE_EVERY_S`] seconds or tenth of the work, whichever comes first.

use std::io::IsTerminal;
use std::sync::Mutex;
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressStyle};

/// At most this long between two plain lines while steps finish.
pub const LINE_EVERY_S: u64 = 10;

pub struct Progress {
    bar: ProgressBar,
    /// Plain lines, when stderr is not a terminal.
    plain: Option<Mutex<Plain>>,
    len: u64,
    /// What the steps are, as the lines name them ("settings").
    what: &'static str,
}

struct Plain {
    t0: Instant,
    done: u64,
    /// When and at what count the last line was printed.
    said_at: Instant,
    said_done: u64,
}

impl Progress {
    /// `len` steps of `what`; nothing at all when `quiet`.
    pub fn new(len: u64, what: &'static str, quiet: bool) -> Result<Self, String> {
        let terminal = std::io::stderr().is_terminal();
        let bar = if quiet || !terminal {
            ProgressBar::hidden()
        } else {
            ProgressBar::new(len)
        };
        bar.set_style(
            ProgressStyle::with_template(&format!(
                "{{bar:30}} {{pos}}/{{len}} {what}  {{elapsed}}  ETA {{eta}}  {{msg}}"
            ))
            .map_err(|e| e.to_string())?,
        );
        let now = Instant::now();
        let plain = (!quiet && !terminal).then(|| {
            Mutex::new(Plain {
                t0: now,
                done: 0,
                said_at: now,
                said_done: 0,
            })
        });
        Ok(Progress {
            bar,
            plain,
            len,
            what,
        })
    }

    /// One step done; `msg` says which.
    pub fn inc(&self, msg: String) {
        self.bar.inc(1);
        if let Some(p) = &self.plain {
            let Ok(mut p) = p.lock() else { return };
            p.done += 1;
            let tenth = (self.len / 10).max(1);
            let due = p.done == self.len
                || p.done - p.said_done >= tenth
                || p.said_at.elapsed() >= Duration::from_secs(LINE_EVERY_S);
            if due {
                let s = p.t0.elapsed().as_secs_f64();
                let eta = s / p.done as f64 * (self.len - p.done.min(self.len)) as f64;
                eprintln!(
                    "{}/{} {}, {s:.0} s, ETA {eta:.0} s; {msg}",
                    p.done, self.len, self.what
                );
                p.said_at = Instant::now();
                p.said_done = p.done;
            }
        }
        self.bar.set_message(msg);
    }

    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}
