//! The fuzz targets' inputs through the C ABI, without libFuzzer or a sanitizer (issue 25):
//! every committed corpus file of `fmu_state`, `calls_fmi2` and `calls_fmi3` (fuzz/corpus/,
//! seeds and the reproducers of what the fuzzers found) replays through the same harness the
//! fuzz targets run (fuzz/src/), with the same checks: no panic, statuses the standard has, a
//! message for every non-OK status, finite values with OK, a serialized state that reads back,
//! and fmi2Reset/fmi3Reset working at the end. The findings have a test each below.
//! fmu-host/tests/hostile_archives.rs does the same for the two reader targets.

#[path = "../fuzz/src/abi.rs"]
mod abi;
#[path = "../fuzz/src/args.rs"]
mod args;
#[path = "../fuzz/src/calls2.rs"]
mod calls2;
#[path = "../fuzz/src/calls3.rs"]
mod calls3;
#[path = "../fuzz/src/state.rs"]
mod state;

use std::path::{Path, PathBuf};

fn fuzz_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz")
}

/// The files of a committed corpus, in name order.
fn corpus(target: &str) -> Vec<(String, Vec<u8>)> {
    let dir = fuzz_dir().join("corpus").join(target);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    files
        .into_iter()
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read(&p).unwrap())
        })
        .collect()
}

fn replay(target: &str, run: fn(&[u8])) -> usize {
    let files = corpus(target);
    assert!(!files.is_empty(), "fuzz/corpus/{target} is committed");
    for (name, bytes) in &files {
        let r = std::panic::catch_unwind(|| run(bytes));
        assert!(
            r.is_ok(),
            "fuzz/corpus/{target}/{name} fails (see the panic above)"
        );
    }
    files.len()
}

#[test]
fn state_corpus_replays_cleanly() {
    let n = replay("fmu_state", state::run);
    println!("fmu_state: {n} inputs");
}

#[test]
fn fmi2_call_corpus_replays_cleanly() {
    let n = replay("calls_fmi2", calls2::run_bytes);
    println!("calls_fmi2: {n} inputs");
}

#[test]
fn fmi3_call_corpus_replays_cleanly() {
    let n = replay("calls_fmi3", calls3::run_bytes);
    println!("calls_fmi3: {n} inputs");
}

/// The seeds of `fmu_state` are states the FMU itself serialized: each must be accepted,
/// step and serialize back (the harness checks), so a format change that leaves them stale
/// shows here (rewrite them with RP_FUZZ_WRITE_SEEDS=1 and the ignored test below).
#[test]
fn state_seeds_are_current() {
    for (name, bytes) in corpus("fmu_state")
        .into_iter()
        .filter(|(n, _)| n.starts_with("seed-"))
    {
        let (i, kind) = (state::interface(bytes[0] & 3), state::model_of(bytes[0]));
        let inst = state::Instance::new(i, kind);
        let (st, s) = inst.deserialize(&state::seal(i, kind, &bytes[1..]));
        assert_eq!(st, 0, "{name} is refused: rewrite the seeds");
        inst.free_state(s);
    }
}

/// Writes the `fmu_state` seeds (RP_FUZZ_WRITE_SEEDS=1): a state of every interface and
/// model after initialization and three steps, and of RPSystem and RPRobot with friction and
/// stops on after six (see `state::seeds`).
#[test]
#[ignore = "writes fuzz/corpus/fmu_state: run with RP_FUZZ_WRITE_SEEDS=1"]
fn write_state_seeds() {
    if std::env::var("RP_FUZZ_WRITE_SEEDS").as_deref() != Ok("1") {
        return;
    }
    for (name, seed) in state::seeds() {
        std::fs::write(fuzz_dir().join("corpus/fmu_state").join(name), seed).unwrap();
    }
}

/// Rebuilds the three findings' reproducers from the current seeds (RP_FUZZ_WRITE_SEEDS=1, after
/// [`write_state_seeds`]) when the FMU-state format changes: each is the FMU's own state with
/// the one defect its finding names, patched at the offsets the format gives (a seed is the
/// selector byte, the layer's state byte, then Core::encode: the parameters, the simulation
/// (its mode and event counts after the integrator's flags), and a 28-byte tail of flags and
/// the experiment).
#[test]
#[ignore = "writes the findings' reproducers: run with RP_FUZZ_WRITE_SEEDS=1"]
fn write_finding_reproducers() {
    if std::env::var("RP_FUZZ_WRITE_SEEDS").as_deref() != Ok("1") {
        return;
    }
    use rp_fmu::model::codec::Enc;
    use rp_fmu::model::system::NX;
    let mut e = Enc::default();
    rp_fmu::model::Params::default().encode(&mut e);
    let params = e.0.len();
    // Selector, layer state, the core's parameters, then the simulation's parameters, shaper
    // modes (4 f64), supply phase offsets (2 f64) and the two sampled drives' discrete states
    // (each its sample index, u64, and 22 f64): the state vector.
    let x_at = 2 + 2 * params + 6 * 8 + 2 * (8 + 22 * 8);
    let inputs_at = x_at + NX * 8 + 8;
    // After the simulation's `continues` flag: its `restarted` flag, the friction and stops'
    // mode, the state-event count and the Zeno count (start and count); then the core's tail.
    let mut m = Enc::default();
    rp_fmu::model::friction::Mode::default().encode(&mut m);
    let continues_from_tail = 1 + 1 + m.0.len() + 3 * 8;
    let seed = |name: &str| std::fs::read(fuzz_dir().join("corpus/fmu_state").join(name)).unwrap();
    let put_f64 =
        |b: &mut Vec<u8>, at: usize, v: f64| b[at..at + 8].copy_from_slice(&v.to_le_bytes());
    // Finding 1: the FMI 3.0 RPDrive seed (its integrator continues after three steps) with the
    // first derivative of input 0 (its value, then its derivatives) set.
    let mut b = seed("seed-Fmi3CoSimulation-RPDrive");
    let tail = b.len() - 28;
    assert_eq!(
        b[tail - continues_from_tail],
        1,
        "the seed's integrator continues"
    );
    put_f64(&mut b, inputs_at + 8, 1.0);
    std::fs::write(
        fuzz_dir().join("corpus/fmu_state/finding-1-continuation-with-input-derivatives"),
        &b,
    )
    .unwrap();
    // Finding 2: the same seed with no stop-time flag and a stop time of 1 s.
    let mut b = seed("seed-Fmi3CoSimulation-RPDrive");
    let tail = b.len() - 28;
    b[tail + 9] = 0;
    put_f64(&mut b, tail + 10, 1.0);
    std::fs::write(
        fuzz_dir().join("corpus/fmu_state/finding-2-stop-time-without-its-flag"),
        &b,
    )
    .unwrap();
    // Finding 3: the FMI 2.0 RPSystem seed with the rotor speed x[3] = 1e9 rad/s and the
    // integrator told to restart from x.
    let mut b = seed("seed-Fmi2CoSimulation-RPSystem");
    let tail = b.len() - 28;
    put_f64(&mut b, x_at + 3 * 8, 1e9);
    b[tail - continues_from_tail] = 0;
    std::fs::write(
        fuzz_dir().join("regressions/fmu_state/finding-3-budget-bound-step"),
        &b,
    )
    .unwrap();
}

// -- Findings ---------------------------------------------------------------------------------

/// Reads a reproducer of `fmu_state` and deserializes it as the target does; returns the
/// status and the messages.
///
/// The reproducers of findings 1 and 2 are written for the current FMU-state format by
/// [`write_finding_reproducers`]: the FMU's own FMI 3.0 RPDrive seed with the one defect each
/// finding names (an input derivative set while the integrator continues; a stop time of 1 s
/// without its flag), the fuzzers' format-5 inputs no longer decoding that far.
fn deserialize_reproducer(name: &str) -> (i32, Vec<abi::Message>) {
    let bytes = std::fs::read(fuzz_dir().join("corpus/fmu_state").join(name)).unwrap();
    let (i, kind) = (state::interface(bytes[0] & 3), state::model_of(bytes[0]));
    let framed = if bytes[0] & 0x10 == 0 {
        state::seal(i, kind, &bytes[1..])
    } else {
        bytes[1..].to_vec()
    };
    let inst = state::Instance::new(i, kind);
    let mut s = std::ptr::null_mut();
    // SAFETY: a live instance, a buffer of its length and a writable state pointer.
    let st = unsafe {
        if matches!(
            i,
            rp_fmu::fmu::serial::Interface::Fmi2CoSimulation
                | rp_fmu::fmu::serial::Interface::Fmi2ModelExchange
        ) {
            rp_fmu::fmi2::exports::fmi2DeSerializeFMUstate(
                inst.c,
                framed.as_ptr().cast(),
                framed.len(),
                &mut s,
            )
        } else {
            rp_fmu::fmi3::exports::fmi3DeserializeFMUState(
                inst.c,
                framed.as_ptr(),
                framed.len(),
                &mut s,
            )
        }
    };
    if st == 0 {
        inst.free_state(s);
    }
    (st, inst.log.take())
}

/// Finding 1 (`fmu_state`, after 9 executions): a state whose integrator "continues" while
/// input derivatives are set was accepted and serialized back with the flag cleared; the
/// decoder took a state the encoder never writes (the next step restarted anyway, so the
/// flag was only lost, but a decoder that accepts what the encoder cannot produce is one that
/// has stopped checking). Simulation::decode now refuses it.
#[test]
fn finding_1_a_continuation_with_input_derivatives_is_refused() {
    let (st, msgs) = deserialize_reproducer("finding-1-continuation-with-input-derivatives");
    assert_eq!(st, 3, "{msgs:?}");
    assert!(
        msgs.iter().any(|m| m
            .text
            .contains("continues although input derivatives are set")),
        "{msgs:?}"
    );
}

/// Finding 2 (`fmu_state`, after 372 executions of the second run): a state without a stop
/// time but with stop-time bytes other than 0 was accepted and serialized back with 0 there.
/// Core::decode now refuses it, so every state it accepts is one the encoder writes.
#[test]
fn finding_2_a_stop_time_without_its_flag_is_refused() {
    let (st, msgs) = deserialize_reproducer("finding-2-stop-time-without-its-flag");
    assert_eq!(st, 3, "{msgs:?}");
    assert!(
        msgs.iter()
            .any(|m| m.text.contains("without the stop-time flag")),
        "{msgs:?}"
    );
}

/// Finding 3 (`fmu_state`, a timeout of libFuzzer's 30 s under ASan): a state with a finite but
/// absurd component (x[3] = -2.1e42) makes one 1 ms fmi2DoStep take the integrator's whole step
/// budget (10^6 internal steps, the FMU's bound on one call, as for screw.K = 1e12 through
/// fmi2SetReal): about 3 s in the release build, over 45 s under ASan. It ends as designed: a
/// discard that names the budget, the last successful time, and an instance that resets.
/// Kept out of the libFuzzer corpus (fuzz/regressions/, not fuzz/corpus/), so that the fuzz
/// stage does not spend a minute on it; the C-ABI targets run with a 300 s timeout.
/// The reproducer is in the current FMU-state format ([`write_finding_reproducers`]): the FMU's
/// own RPSystem state after three steps (the fmu_state seed) with the rotor speed x[3] set to
/// 1e9 rad/s and the integrator told to restart from x (the format-5 fuzzer input does not
/// decode in later formats).
#[test]
fn finding_3_a_forged_state_is_bounded_by_the_step_budget() {
    use rp_fmu::fmi2::exports::*;
    let bytes = std::fs::read(fuzz_dir().join("regressions/fmu_state/finding-3-budget-bound-step"))
        .unwrap();
    let (i, kind) = (state::interface(bytes[0] & 3), state::model_of(bytes[0]));
    assert_eq!(i, rp_fmu::fmu::serial::Interface::Fmi2CoSimulation);
    let inst = state::Instance::new(i, kind);
    let (st, s) = inst.deserialize(&state::seal(i, kind, &bytes[1..]));
    assert_eq!(st, 0);
    assert_eq!(inst.set_state(s), 0);
    inst.free_state(s);
    let t = inst.read_all().expect("finite outputs");
    // SAFETY: a live instance.
    let st = unsafe { fmi2DoStep(inst.c, t, 1e-3, 1) };
    let msgs = inst.log.take();
    assert_eq!(st, 2, "{msgs:?}");
    assert!(
        msgs.iter().any(|m| m.text.contains("step budget")),
        "{msgs:?}"
    );
    inst.reset();
}
