//! Property-based attack on an FMU through its shared library, for every FMU of the workspace:
//! random sequences of fmi2 calls in random order, with random value references (including
//! unknown ones and ones of the wrong type), random values (including NaN, ±inf, huge and boundary
//! values), zero/negative/huge/non-finite steps, wrong communication points, NULL arrays, foreign
//! and stale FMU-state handles, and serialized FMU states that are truncated, bit-flipped,
//! extended or garbage.
//!
//! After every call the returned status must equal the one predicted by a reference model
//! ([`reference`]) built from the checks' reading of the FMI 2.0 Co-Simulation state table
//! ([`crate::checks::allowed`], independent of the shell's), the variables' declared causality,
//! variability and range (the FMU's [`FmuUnderTest`] descriptor) and its declared capabilities.
//! The reference tracks every parameter and input value, the machine state, times,
//! `fmi2Terminated` and the FMU-state snapshots, so reads are checked value for value. What only
//! the model knows (which settings initialize, which steps it refuses or may discard) comes from
//! the descriptor's [`Fuzzing`] rules.
//!
//! Further properties checked after every call: the process is still alive (a panic unwinding into
//! C would abort it), no call ever returns `fmi2Fatal` or logs a panic, every non-OK status comes
//! with a log message of that status, OK outputs are finite. At the end of every sequence the
//! instance is reset and a well-formed run must equal a fresh instance's run bit for bit. A second
//! property forges serialized states with valid checksums ([`forged`]).
//!
//! `PROPTEST_CASES` overrides the number of sequences of every FMU (default [`Fuzzing::cases`];
//! the forged-state property runs a fifth of that). `FMU_PROPTEST_STATS=1` prints how often each
//! function returned what in which state (a coverage check of the generator).
//!
//! The sequences come from a committed seed ([`COMMITTED_SEED`]), so every CI run checks the same
//! ones and a failure reproduces; `FUZZ_SEED=random` draws a new seed (to explore, as
//! `scripts/fuzz-loop.sh` does), `FUZZ_SEED=<u64>` replays one. A failure names its seed, and a
//! sequence found that way is kept as a regression replayed in every run
//! ([`replay_call_sequence`]).
//!
//! An FMU's test file runs the three tests with
//! [`whole_fmu_fuzzing!`](crate::whole_fmu_fuzzing)`(descriptor)`.

mod forged;
mod host_sequences;
mod lifecycle_calls;
mod null_calls;
mod ops;
pub use ops::{CurrentSel, HandleSel, Op, StepSel, ValKind, ValSel};
mod reference;
mod rules;
mod run;
mod state_calls;
mod subject;
mod variable_calls;

pub use host_sequences::{
    random_call_sequences_keep_their_promises, the_sequence_checks_notice_what_they_claim,
};
pub use rules::{Configuration, Fuzzing, Preset, StepOutcome};

use crate::checks::{set_value, FmuUnderTest, State};
use fmi_host::{ERROR, OK};
use proptest::test_runner::{Config, TestError, TestRunner};
use reference::{allowed, Reference};
use run::Run;
use subject::Subject;

/// The number of sequences: `PROPTEST_CASES` or the FMU's default.
fn cases(fut: &FmuUnderTest) -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(fut.fuzzing.cases)
}

/// The seed of the sequences CI checks (any fixed number: what matters is that it is committed).
pub const COMMITTED_SEED: u64 = 0x7e7e_ed0a_f00d_2026;

/// The seed of this run: [`COMMITTED_SEED`], or `FUZZ_SEED` (`random` or a number).
fn seed() -> u64 {
    match std::env::var("FUZZ_SEED").ok().as_deref().map(str::trim) {
        None | Some("") => COMMITTED_SEED,
        Some("random") => {
            let clock = std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map_or(1, |d| d.as_nanos() as u64);
            clock ^ u64::from(std::process::id()).rotate_left(32)
        }
        Some(s) => s.parse().unwrap_or_else(|_| {
            panic!("FUZZ_SEED = {s:?} is neither `random` nor a number (u64): unset it for the committed seed")
        }),
    }
}

/// Runs `test` on `cases` values of `strategy` and panics with the shrunk failing value.
fn run_property<S: proptest::strategy::Strategy>(cases: u32, strategy: S, test: impl Fn(S::Value))
where
    S::Value: std::fmt::Debug,
{
    let seed = seed();
    let mut runner = TestRunner::new(Config {
        cases,
        failure_persistence: None,
        max_shrink_iters: 2000,
        rng_seed: proptest::test_runner::RngSeed::Fixed(seed),
        ..Config::default()
    });
    let replay = format!("FUZZ_SEED={seed} reproduces it");
    match runner.run(&strategy, |value| {
        test(value);
        Ok(())
    }) {
        Ok(()) => {}
        Err(TestError::Fail(why, value)) => {
            panic!("{why}\n{replay}; minimal failing input: {value:#?}")
        }
        Err(TestError::Abort(why)) => panic!("proptest aborted ({replay}): {why}"),
    }
}

/// Random call sequences: every status as the reference predicts, with the properties of the
/// module documentation.
pub fn random_call_sequences_follow_the_fmi2_state_machine(fut: &FmuUnderTest) {
    let subject = Subject::new(fut);
    run_property(cases(fut), ops::sequence(), |ops| {
        run::check_sequence(&subject, &ops)
    });
    if let Some(stats) = &subject.stats {
        eprintln!("{}: {:#?}", fut.library.display(), stats.lock().unwrap());
    }
}

/// One call sequence checked as [`random_call_sequences_follow_the_fmi2_state_machine`] checks
/// each of its random ones: how a sequence that once failed is kept as a regression that runs in
/// every test run, whatever the random seed of the day.
pub fn replay_call_sequence(fut: &FmuUnderTest, ops: &[Op]) {
    let subject = Subject::new(fut);
    run::check_sequence(&subject, ops);
}

/// Forged serialized states are refused or run without a panic, and leave the instance usable.
pub fn forged_states_with_valid_checksums_are_refused_or_run_without_a_panic(fut: &FmuUnderTest) {
    let subject = Subject::new(fut);
    let victim = forged::Victim::new(&subject);
    run_property(cases(fut) / 5, forged::forgeries(), |forgeries| {
        forged::check_forgery(&subject, &victim, &forgeries)
    });
}

/// The reference model itself is not vacuous: its state table refuses what the standard refuses,
/// a call that is wrong by the standard is predicted as an error, a status other than the
/// predicted one is noticed, the reset check notices a changed value, the ranges refuse what they
/// must, and the model's rules let the start values initialize (as the FMU does).
pub fn the_reference_model_predicts_errors_and_notices_differences(fut: &FmuUnderTest) {
    assert!(!allowed("fmi2DoStep", State::InitializationMode));
    assert!(!allowed("fmi2SetReal", State::Terminated));
    assert!(allowed("fmi2GetReal", State::Error));
    let subject = Subject::new(fut);
    let inst = subject.instance("reference");
    let mut run = Run::new(&subject, &inst);
    run.run(&ops::Op::DoStep(
        ops::CurrentSel::Exact,
        ops::StepSel::Grid(1),
    ));
    assert_eq!(
        run.trace,
        ["DoStep(0e0, 1.5625e-2) -> 3"],
        "predicted: an error"
    );
    let wrong = inst.do_step(0.0, subject::GRID_STEP);
    assert_eq!(wrong, ERROR);
    assert!(
        run.check("DoStep", wrong, OK).is_err(),
        "a status other than the prediction is noticed"
    );
    assert!(
        (fut.fuzzing.initializes)(&Reference::fresh(&subject).configuration(&subject)),
        "the rules let the start values initialize"
    );
    run.run(&ops::Op::Init);
    assert_eq!(run.r.state, State::StepComplete, "{:?}", run.trace);

    let (v, other) = fut
        .variables
        .iter()
        .filter(|v| v.settable_before_init())
        .find_map(|v| v.other_value().map(|o| (v, o)))
        .expect("a settable variable with a second legal value");
    let changed = subject.instance("changed");
    assert_eq!(set_value(&changed, v, other), OK);
    let run_of_changed = subject.well_formed_run(&changed).unwrap();
    assert_ne!(run_of_changed, subject.fresh_run, "{} = {other}", v.name);

    for v in fut.variables.iter().filter(|v| v.settable_before_init()) {
        let (min, max) = v.range();
        assert!(!v.accepts(f64::NAN), "{}", v.name);
        assert!(v.start().map_or(true, |s| v.accepts(s)), "{}", v.name);
        if max.is_finite() {
            assert!(v.accepts(max) && !v.accepts(max + max.abs().max(1.0) * 1e-9));
        }
        if min.is_finite() {
            let exclusive = matches!(
                v.kind,
                crate::checks::Kind::Real {
                    min_exclusive: true,
                    ..
                }
            );
            assert_eq!(v.accepts(min), !exclusive, "{}", v.name);
            assert!(!v.accepts(min - min.abs().max(1.0) * 1e-9), "{}", v.name);
        }
    }
}

/// The three fuzz tests for `$fut()`, an [`FmuUnderTest`] whose `fuzzing` holds the model's rules.
#[macro_export]
macro_rules! whole_fmu_fuzzing {
    ($fut:path) => {
        $crate::whole_fmu_fuzzing!(@each $fut;
            random_call_sequences_follow_the_fmi2_state_machine,
            forged_states_with_valid_checksums_are_refused_or_run_without_a_panic,
            the_reference_model_predicts_errors_and_notices_differences,
        );
    };
    (@each $fut:path; $($test:ident),* $(,)?) => {
        $(
            #[test]
            fn $test() {
                $crate::fuzz::$test(&$fut());
            }
        )*
    };
}

/// The random call sequences of [`host_sequences`] for `$fut()` on the FMI 3.0 front.
#[macro_export]
macro_rules! whole_fmu_fuzzing_fmi3 {
    ($fut:path) => {
        $crate::whole_fmu_fuzzing_fmi3!(@each $fut;
            random_call_sequences_keep_their_promises,
            the_sequence_checks_notice_what_they_claim,
        );
    };
    (@each $fut:path; $($test:ident),* $(,)?) => {
        $(
            #[test]
            fn $test() {
                $crate::fuzz::$test::<$crate::fmi_host::fmi3::Fmu3>(&$fut());
            }
        )*
    };
}
