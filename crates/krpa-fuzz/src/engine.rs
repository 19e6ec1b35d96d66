//! The campaign runner: proptest's `TestRunner` draws the inputs from a fixed seed, each
//! case runs under `catch_unwind`, a failing case is shrunk by proptest to a small
//! reproducer, and a watchdog thread ends the process when one case runs past its time
//! limit (a hang cannot be interrupted from inside the thread that hangs).

use proptest::strategy::Strategy;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestError, TestRng, TestRunner};
use std::cell::Cell;
use std::fmt::Debug;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex, Once};
use std::time::{Duration, Instant};

/// How long and from which seed a campaign runs.
///
/// ```
/// use krpa_fuzz::CampaignOptions;
/// let o = CampaignOptions::new(7).iterations(100);
/// assert_eq!((o.seed, o.iterations), (7, 100));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct CampaignOptions {
    /// The seed of the input generator; the same seed gives the same inputs.
    pub seed: u64,
    /// Stop after this many generated cases (shrinking runs are extra).
    pub iterations: u64,
    /// Stop after this much wall time, whichever comes first.
    pub seconds: f64,
    /// One case running longer than this is reported as a hang and ends the process.
    pub case_timeout: Duration,
}

impl CampaignOptions {
    /// Seed `seed`, 1000 iterations, at most 60 s, 20 s per case.
    pub fn new(seed: u64) -> Self {
        Self {
            seed,
            iterations: 1000,
            seconds: 60.0,
            case_timeout: Duration::from_secs(20),
        }
    }
    /// The same options with `n` iterations.
    pub fn iterations(mut self, n: u64) -> Self {
        self.iterations = n;
        self
    }
    /// The same options with a wall-time limit of `s` seconds.
    pub fn seconds(mut self, s: f64) -> Self {
        self.seconds = s;
        self
    }
}

/// One failure: a panic, or a broken invariant (an `Ok` result that is not self-consistent,
/// an error whose message is empty), with the input proptest shrank it to.
#[derive(Clone, Debug, PartialEq)]
pub struct Crash {
    /// The target that failed.
    pub target: &'static str,
    /// The panic message or the broken invariant.
    pub message: String,
    /// The shrunk input, as `Debug`.
    pub input: String,
}

/// What a campaign did.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// The target's name.
    pub target: &'static str,
    /// Inputs run, shrinking included.
    pub executions: u64,
    /// Wall time.
    pub elapsed: Duration,
    /// The failures found, one per shrunk reproducer.
    pub crashes: Vec<Crash>,
}

impl std::fmt::Display for Report {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let secs = self.elapsed.as_secs_f64();
        write!(
            f,
            "{}: {} executions in {:.1} s ({:.0}/s), {} crashes",
            self.target,
            self.executions,
            secs,
            self.executions as f64 / secs.max(1e-9),
            self.crashes.len()
        )?;
        for c in &self.crashes {
            write!(f, "\n  crash: {}\n  input: {}", c.message, c.input)?;
        }
        Ok(())
    }
}

thread_local! {
    /// Set while a case runs on this thread: the panic hook stays silent then.
    static IN_CASE: Cell<bool> = const { Cell::new(false) };
}

/// Installs (once) a panic hook that is silent inside fuzz cases and defers to the previous
/// hook everywhere else.
fn install_quiet_hook() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if !IN_CASE.with(Cell::get) {
                previous(info);
            }
        }));
    });
}

/// The text of a panic payload.
fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "a panic with a non-string payload".to_string()
    }
}

/// Runs `check` on `value`, turning a panic into an error.
pub(crate) fn guarded<T>(
    value: &T,
    check: &impl Fn(&T) -> Result<(), String>,
) -> Result<(), String> {
    IN_CASE.with(|c| c.set(true));
    let r = catch_unwind(AssertUnwindSafe(|| check(value)));
    IN_CASE.with(|c| c.set(false));
    match r {
        Ok(r) => r,
        Err(payload) => Err(format!("panic: {}", panic_message(payload.as_ref()))),
    }
}

/// `s` cut to at most 4000 bytes (at a character boundary), for reports.
fn truncated(mut s: String) -> String {
    const MAX: usize = 4000;
    if s.len() > MAX {
        let mut cut = MAX;
        while !s.is_char_boundary(cut) {
            cut -= 1;
        }
        s.truncate(cut);
        s.push_str("...");
    }
    s
}

/// The watchdog's view of the running case.
struct Watch {
    started: AtomicU64,
    running: AtomicBool,
    done: AtomicBool,
    input: Mutex<String>,
}

/// The 32-byte ChaCha seed of chunk `chunk` of a campaign with seed `seed`.
fn seed_bytes(seed: u64, chunk: u64) -> [u8; 32] {
    let mut b = [0u8; 32];
    b[..8].copy_from_slice(&seed.to_le_bytes());
    b[8..16].copy_from_slice(&chunk.to_le_bytes());
    b[16..24].copy_from_slice(b"krpafuzz");
    b
}

/// Runs a campaign of `check` over inputs drawn from `strategy` (see the module docs).
pub(crate) fn campaign<S>(
    target: &'static str,
    strategy: S,
    options: &CampaignOptions,
    check: impl Fn(&S::Value) -> Result<(), String>,
) -> Report
where
    S: Strategy,
    S::Value: Debug,
{
    install_quiet_hook();
    let start = Instant::now();
    let watch = Arc::new(Watch {
        started: AtomicU64::new(0),
        running: AtomicBool::new(false),
        done: AtomicBool::new(false),
        input: Mutex::new(String::new()),
    });
    let dog = {
        let watch = Arc::clone(&watch);
        let limit = options.case_timeout;
        std::thread::spawn(move || {
            while !watch.done.load(Ordering::Acquire) {
                std::thread::sleep(Duration::from_millis(50));
                if !watch.running.load(Ordering::Acquire) {
                    continue;
                }
                let now = start.elapsed().as_nanos() as u64;
                let began = watch.started.load(Ordering::Acquire);
                if now.saturating_sub(began) > limit.as_nanos() as u64 {
                    let input = watch.input.lock().map(|s| s.clone()).unwrap_or_default();
                    eprintln!(
                        "krpa-fuzz: {target}: HANG, one case ran over {:.1} s\n  input: {input}",
                        limit.as_secs_f64()
                    );
                    std::process::exit(70);
                }
            }
        })
    };
    let executions = AtomicU64::new(0);
    let mut crashes = Vec::new();
    let mut generated = 0u64;
    let mut chunk = 0u64;
    let deadline = Duration::from_secs_f64(options.seconds.max(0.0));
    while generated < options.iterations && start.elapsed() < deadline {
        let cases = (options.iterations - generated).min(256) as u32;
        let config = Config {
            cases,
            failure_persistence: None,
            max_shrink_iters: 512,
            max_shrink_time: 20_000,
            ..Config::default()
        };
        let rng = TestRng::from_seed(RngAlgorithm::ChaCha, &seed_bytes(options.seed, chunk));
        let mut runner = TestRunner::new_with_rng(config, rng);
        let result = runner.run(&strategy, |value| {
            executions.fetch_add(1, Ordering::Relaxed);
            if let Ok(mut s) = watch.input.lock() {
                *s = truncated(format!("{value:?}"));
            }
            watch
                .started
                .store(start.elapsed().as_nanos() as u64, Ordering::Release);
            watch.running.store(true, Ordering::Release);
            let r = guarded(&value, &check);
            watch.running.store(false, Ordering::Release);
            r.map_err(TestCaseError::fail)
        });
        if let Err(e) = result {
            let (message, input) = match e {
                TestError::Fail(reason, value) => {
                    (reason.to_string(), truncated(format!("{value:?}")))
                }
                TestError::Abort(reason) => (format!("aborted: {reason}"), String::new()),
            };
            crashes.push(Crash {
                target,
                message,
                input,
            });
        }
        generated += u64::from(cases);
        chunk += 1;
    }
    watch.done.store(true, Ordering::Release);
    let _ = dog.join();
    Report {
        target,
        executions: executions.load(Ordering::Relaxed),
        elapsed: start.elapsed(),
        crashes,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// The harness must see a panic, count it once, and shrink its input.
    #[test]
    fn a_panic_is_caught_and_shrunk() {
        let options = CampaignOptions::new(3).iterations(200);
        let report = campaign("selftest", 0u32..1000, &options, |&x| {
            if x >= 100 {
                panic!("too big: {x}");
            }
            Ok(())
        });
        assert!(report.executions > 0);
        assert!(!report.crashes.is_empty());
        let c = &report.crashes[0];
        assert!(c.message.contains("too big"), "{c:?}");
        // Shrunk to the smallest failing value.
        assert_eq!(c.input, "100");
    }

    /// A broken invariant (an `Err` from the check) is a crash too.
    #[test]
    fn a_broken_invariant_is_a_crash() {
        let options = CampaignOptions::new(4).iterations(50);
        let report = campaign("selftest", any::<bool>(), &options, |&b| {
            if b { Err("invariant".into()) } else { Ok(()) }
        });
        assert!(
            report
                .crashes
                .iter()
                .all(|c| c.message.contains("invariant"))
        );
        assert!(!report.crashes.is_empty());
        assert!(report.to_string().contains("crashes"));
    }
}
