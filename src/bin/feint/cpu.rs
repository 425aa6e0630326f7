//! CPU time, which the core never reads (it reads no clock): the whole process's, and the
//! calling thread's, from Linux's `/proc`, so no `unsafe` call is needed. Elsewhere, or
//! where `/proc` is not mounted, there is none to report (`None`).

/// Linux reports these times in clock ticks of `USER_HZ`, 100 per second on every
/// architecture (what `sysconf(_SC_CLK_TCK)` returns).
const TICKS_PER_S: f64 = 100.0;

/// User plus system time in a `stat` file of `/proc`, in ticks.
fn stat_ticks(path: &str) -> Option<u64> {
    let text = std::fs::read_to_string(path).ok()?;
    // The command name, field 2, is in parentheses and may hold spaces and ')': the
    // fields are counted after the last ')', where field 3 is the first.
    let fields: Vec<&str> = text.rsplit_once(')')?.1.split_whitespace().collect();
    let ticks = |n: usize| fields.get(n - 3)?.parse::<u64>().ok();
    // Fields 14 and 15: utime and stime.
    Some(ticks(14)? + ticks(15)?)
}

/// A reading of a CPU clock, in ticks.
#[derive(Clone, Copy)]
pub struct Reading(Option<u64>);

impl Reading {
    /// CPU time of the process so far (every thread, finished ones included).
    pub fn process() -> Reading {
        Reading(stat_ticks("/proc/self/stat"))
    }

    /// CPU time of the calling thread so far.
    pub fn thread() -> Reading {
        Reading(stat_ticks("/proc/thread-self/stat"))
    }

    /// Seconds of CPU time from this reading to `later`, one of the same clock.
    pub fn seconds_to(self, later: Reading) -> Option<f64> {
        Some(later.0?.saturating_sub(self.0?) as f64 / TICKS_PER_S)
    }
}

#[cfg(test)]
mod tests {
    /// Work on this thread shows in its time and the process's. Ticks are coarse, so it
    /// works until the thread has five, however loaded the machine; the kernel rounds
    /// user and system time down to ticks apart, so the two clocks agree to two ticks.
    #[test]
    #[cfg(target_os = "linux")]
    fn work_on_a_thread_counts_for_it_and_the_process() {
        use super::Reading;
        let (p0, t0) = (Reading::process(), Reading::thread());
        let start = std::time::Instant::now();
        let mut x = 1u64;
        let mut thread = 0.0;
        while thread < 0.05 && start.elapsed().as_secs() < 60 {
            for _ in 0..1_000_000 {
                x = std::hint::black_box(x.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1));
            }
            thread = t0.seconds_to(Reading::thread()).expect("thread time");
        }
        let process = p0.seconds_to(Reading::process()).expect("process time");
        assert!(thread >= 0.05, "the thread's time stayed at {thread} s");
        assert!(
            process >= thread - 0.02,
            "process {process} s, thread {thread} s"
        );
    }
}
