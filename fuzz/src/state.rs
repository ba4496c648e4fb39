//! Target `fmu_state`: any bytes as a serialized FMU state, through
//! fmi2DeSerializeFMUstate / fmi3DeserializeFMUState, then set-state, every output read and a
//! step. The state is refused with fmi2Error/fmi3Error and a message, or it is a state the FMU
//! lives with: its outputs finite whenever a read says OK, a step that ends with a status the
//! standard allows, in bounded time, and serializing it again gives back the same bytes.
//!
//! Input: one selector byte, then the state. Selector bits 0–1 pick the interface (FMI 2.0 CS,
//! FMI 2.0 ME, FMI 3.0 CS, FMI 3.0 ME) and bits 2–3 the model, bit 6 its high bit (five
//! models). With bit 4 clear the rest is
//! a payload that the harness frames as the FMU would (magic, version, interface, token,
//! length, FNV-1a checksum), so that the fuzzer spends its time in the payload decoder rather
//! than on a checksum it cannot guess (an attacker can compute it: it guards against accidents,
//! not forgery); with bit 4 set the rest goes to the FMU as it is. Bit 5 initializes the
//! target instance before the state is read into it.

use crate::abi::{callbacks2, check, record3, Log};
use rp_fmu::fmu::serial::{self, Interface};
use rp_fmu::variables::{self, ModelKind, Type};
use std::ffi::CString;
use std::ptr::{null, null_mut};

/// The model for selector value `k` (0..=7; past the last model, the last).
pub fn model(k: u8) -> ModelKind {
    ModelKind::ALL[usize::from(k).min(ModelKind::ALL.len() - 1)]
}

/// The model a selector byte names: bits 2–3, and bit 6 as the high bit.
pub fn model_of(sel: u8) -> ModelKind {
    model(((sel >> 2) & 3) | ((sel >> 4) & 4))
}

/// The selector bits of the model at `index` in [`ModelKind::ALL`] (see [`model_of`]).
fn model_bits(index: usize) -> u8 {
    let k = index as u8;
    ((k & 3) << 2) | ((k & 4) << 4)
}

/// The interface for selector value `k` (0..=3).
pub fn interface(k: u8) -> Interface {
    [
        Interface::Fmi2CoSimulation,
        Interface::Fmi2ModelExchange,
        Interface::Fmi3CoSimulation,
        Interface::Fmi3ModelExchange,
    ][usize::from(k & 3)]
}

fn token(i: Interface, kind: ModelKind) -> String {
    match i {
        Interface::Fmi2CoSimulation | Interface::Fmi2ModelExchange => {
            rp_fmu::fmi2::description::guid(kind)
        }
        _ => rp_fmu::fmi3::description::token(kind),
    }
}

/// `payload` framed as a state of `i` and `kind`, checksum and all.
pub fn seal(i: Interface, kind: ModelKind, payload: &[u8]) -> Vec<u8> {
    serial::serialize(i, &token(i, kind), &|e| e.0.extend_from_slice(payload))
}

/// The payload of a framed state (the inverse of [`seal`]).
pub fn payload_of(bytes: &[u8]) -> &[u8] {
    let start = 14 + usize::from(bytes[13]) + 8;
    &bytes[start..bytes.len() - 8]
}

/// The real variables of `kind` (the state's outputs and everything else a read can reach) as
/// the standard declares them: FMI 3.0 has `time` first, FMI 2.0 no independent variable.
fn reals(kind: ModelKind, fmi2: bool) -> Vec<u32> {
    variables::variables(kind)
        .filter(|v| v.ty == Type::Real && (!fmi2 || rp_fmu::fmi2::description::declares(v)))
        .map(|v| v.vr)
        .collect()
}

/// One instance of either standard, freed on drop.
pub struct Instance {
    pub interface: Interface,
    pub kind: ModelKind,
    pub c: *mut std::ffi::c_void,
    pub log: Box<Log>,
}

impl Instance {
    /// A new instance of `i` and `kind`, logging on.
    pub fn new(i: Interface, kind: ModelKind) -> Instance {
        use rp_fmu::{fmi2::exports as f2, fmi3::exports as f3};
        let log = Box::<Log>::default();
        let tok = CString::new(token(i, kind)).unwrap();
        // SAFETY: valid strings and callbacks that outlive the instance (the Log is boxed).
        let c = unsafe {
            match i {
                Interface::Fmi2CoSimulation | Interface::Fmi2ModelExchange => {
                    let cb = callbacks2(&log);
                    let ty = if i == Interface::Fmi2CoSimulation {
                        1
                    } else {
                        0
                    };
                    f2::fmi2Instantiate(c"fuzz".as_ptr(), ty, tok.as_ptr(), null(), &cb, 0, 1)
                }
                Interface::Fmi3CoSimulation => f3::fmi3InstantiateCoSimulation(
                    c"fuzz".as_ptr(),
                    tok.as_ptr(),
                    null(),
                    0,
                    1,
                    0,
                    0,
                    null(),
                    0,
                    log.env(),
                    Some(record3),
                    None,
                ),
                Interface::Fmi3ModelExchange => f3::fmi3InstantiateModelExchange(
                    c"fuzz".as_ptr(),
                    tok.as_ptr(),
                    null(),
                    0,
                    1,
                    log.env(),
                    Some(record3),
                ),
            }
        };
        assert!(!c.is_null(), "instantiation failed: {:?}", log.take());
        log.take();
        Instance {
            interface: i,
            kind,
            c,
            log,
        }
    }

    fn fmi2(&self) -> bool {
        matches!(
            self.interface,
            Interface::Fmi2CoSimulation | Interface::Fmi2ModelExchange
        )
    }

    fn me(&self) -> bool {
        matches!(
            self.interface,
            Interface::Fmi2ModelExchange | Interface::Fmi3ModelExchange
        )
    }

    /// Checks the outcome of `function` (see [`check`]).
    pub fn check(&self, function: &str, status: i32) -> i32 {
        check(&self.log, function, status, true, false);
        status
    }

    /// Friction and end stops on, before initialization (the seeds with a discrete state):
    /// physics.md's slider friction (F_c 15 N, F_s 25 N), its stops with the upper one 20 um
    /// ahead, and on the robot the frame bearing's friction.
    pub fn switch_on(&self) {
        use rp_fmu::{fmi2::exports as f2, fmi3::exports as f3};
        let vr = |name: &str| {
            variables::variables(self.kind)
                .find(|v| v.name == name)
                .map(|v| v.vr)
        };
        let mut reals: Vec<(u32, f64)> = [
            ("slider.F_s", 25.0),
            ("slider.F_c", 15.0),
            ("slider.x_max", 2e-5),
            ("rot.frame.T_s", 0.5),
            ("rot.frame.T_c", 0.3),
        ]
        .into_iter()
        .filter_map(|(n, x)| Some((vr(n)?, x)))
        .collect();
        reals.sort_by_key(|(v, _)| *v);
        let (vrs, xs): (Vec<u32>, Vec<f64>) = reals.into_iter().unzip();
        let Some(stops) = vr("slider.stops") else {
            return;
        };
        // SAFETY: a live instance; arrays of the lengths given.
        unsafe {
            if self.fmi2() {
                let st = f2::fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), xs.as_ptr());
                assert_eq!(self.check("fmi2SetReal", st), 0);
                let st = f2::fmi2SetBoolean(self.c, &stops, 1, &1);
                assert_eq!(self.check("fmi2SetBoolean", st), 0);
            } else {
                let st = f3::fmi3SetFloat64(self.c, vrs.as_ptr(), vrs.len(), xs.as_ptr(), xs.len());
                assert_eq!(self.check("fmi3SetFloat64", st), 0);
                let st = f3::fmi3SetBoolean(self.c, &stops, 1, &1, 1);
                assert_eq!(self.check("fmi3SetBoolean", st), 0);
            }
        }
    }

    /// Enter and exit initialization mode with the default experiment.
    pub fn initialize(&self) {
        use rp_fmu::{fmi2::exports as f2, fmi3::exports as f3};
        // SAFETY: a live instance.
        unsafe {
            if self.fmi2() {
                self.check(
                    "fmi2SetupExperiment",
                    f2::fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0),
                );
                self.check(
                    "fmi2EnterInitializationMode",
                    f2::fmi2EnterInitializationMode(self.c),
                );
                self.check(
                    "fmi2ExitInitializationMode",
                    f2::fmi2ExitInitializationMode(self.c),
                );
            } else {
                self.check(
                    "fmi3EnterInitializationMode",
                    f3::fmi3EnterInitializationMode(self.c, 0, 0.0, 0.0, 0, 0.0),
                );
                self.check(
                    "fmi3ExitInitializationMode",
                    f3::fmi3ExitInitializationMode(self.c),
                );
            }
        }
    }

    /// Deserializes `bytes`: the new state, or NULL when refused.
    pub fn deserialize(&self, bytes: &[u8]) -> (i32, *mut std::ffi::c_void) {
        let mut s = null_mut();
        // SAFETY: `bytes` holds bytes.len() bytes; `s` is writable.
        let st = unsafe {
            if self.fmi2() {
                rp_fmu::fmi2::exports::fmi2DeSerializeFMUstate(
                    self.c,
                    bytes.as_ptr().cast(),
                    bytes.len(),
                    &mut s,
                )
            } else {
                rp_fmu::fmi3::exports::fmi3DeserializeFMUState(
                    self.c,
                    bytes.as_ptr(),
                    bytes.len(),
                    &mut s,
                )
            }
        };
        (self.check("DeserializeFMUState", st), s)
    }

    /// Sets state `s`.
    pub fn set_state(&self, s: *mut std::ffi::c_void) -> i32 {
        // SAFETY: a live instance; the state is only an identity to it.
        let st = unsafe {
            if self.fmi2() {
                rp_fmu::fmi2::exports::fmi2SetFMUstate(self.c, s)
            } else {
                rp_fmu::fmi3::exports::fmi3SetFMUState(self.c, s)
            }
        };
        self.check("SetFMUState", st)
    }

    /// Gets a new state.
    pub fn get_state(&self) -> *mut std::ffi::c_void {
        let mut s = null_mut();
        // SAFETY: `s` is writable.
        let st = unsafe {
            if self.fmi2() {
                rp_fmu::fmi2::exports::fmi2GetFMUstate(self.c, &mut s)
            } else {
                rp_fmu::fmi3::exports::fmi3GetFMUState(self.c, &mut s)
            }
        };
        assert_eq!(self.check("GetFMUState", st), 0);
        s
    }

    /// Serializes state `s`.
    pub fn serialize(&self, s: *mut std::ffi::c_void) -> Vec<u8> {
        use rp_fmu::{fmi2::exports as f2, fmi3::exports as f3};
        let mut n = 0usize;
        // SAFETY: `n` is writable and the buffer holds n bytes.
        unsafe {
            let st = if self.fmi2() {
                f2::fmi2SerializedFMUstateSize(self.c, s, &mut n)
            } else {
                f3::fmi3SerializedFMUStateSize(self.c, s, &mut n)
            };
            assert_eq!(self.check("SerializedFMUStateSize", st), 0);
            let mut b = vec![0u8; n];
            let st = if self.fmi2() {
                f2::fmi2SerializeFMUstate(self.c, s, b.as_mut_ptr().cast(), n)
            } else {
                f3::fmi3SerializeFMUState(self.c, s, b.as_mut_ptr(), n)
            };
            assert_eq!(self.check("SerializeFMUState", st), 0);
            b
        }
    }

    /// Frees state `s`.
    pub fn free_state(&self, mut s: *mut std::ffi::c_void) {
        // SAFETY: `s` is writable.
        let st = unsafe {
            if self.fmi2() {
                rp_fmu::fmi2::exports::fmi2FreeFMUstate(self.c, &mut s)
            } else {
                rp_fmu::fmi3::exports::fmi3FreeFMUState(self.c, &mut s)
            }
        };
        assert_eq!(self.check("FreeFMUState", st), 0);
        assert!(s.is_null());
    }

    /// Reads every real variable: OK with finite values, or a Discard/Error with a message.
    /// Returns the time when the read succeeded.
    pub fn read_all(&self) -> Option<f64> {
        let vrs = reals(self.kind, self.fmi2());
        let mut v = vec![0.0; vrs.len()];
        // SAFETY: both arrays hold vrs.len() elements.
        let st = unsafe {
            if self.fmi2() {
                rp_fmu::fmi2::exports::fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr())
            } else {
                // FMI 3.0 reads arrays whole: read the scalars one by one, time first.
                let mut st = 0;
                for (k, vr) in vrs.iter().enumerate() {
                    if rp_fmu::fmi3::arrays::by_vr3(self.kind, *vr).is_some_and(|a| !a.array) {
                        st = rp_fmu::fmi3::exports::fmi3GetFloat64(self.c, vr, 1, &mut v[k], 1);
                        if st != 0 {
                            break;
                        }
                    }
                }
                st
            }
        };
        self.check("GetReal", st);
        if st == 0 {
            if let Some(bad) = v.iter().position(|x| !x.is_finite()) {
                panic!("GetReal returned OK with vr {} = {}", vrs[bad], v[bad]);
            }
            match self.interface {
                // vr 0 is `time`, first in the table.
                Interface::Fmi3CoSimulation | Interface::Fmi3ModelExchange => Some(v[0]),
                Interface::Fmi2CoSimulation => {
                    let mut t = 0.0;
                    // SAFETY: a live instance and an out-pointer.
                    let st = unsafe {
                        rp_fmu::fmi2::exports::fmi2GetRealStatus(
                            self.c,
                            fmi_sys::fmi2::fmi2LastSuccessfulTime,
                            &mut t,
                        )
                    };
                    (self.check("GetRealStatus", st) == 0).then_some(t)
                }
                // A derivative evaluation needs no time.
                Interface::Fmi2ModelExchange => Some(0.0),
            }
        } else {
            None
        }
    }

    /// One step from `t` (co-simulation) or one derivative evaluation (model exchange).
    pub fn advance(&self, t: f64) -> i32 {
        use rp_fmu::{fmi2::exports as f2, fmi3::exports as f3};
        let n = variables::state_indices(self.kind).len();
        let mut x = vec![0.0; n];
        // SAFETY: out-pointers and arrays of the right sizes.
        unsafe {
            match self.interface {
                Interface::Fmi2CoSimulation => {
                    self.check("fmi2DoStep", f2::fmi2DoStep(self.c, t, 1e-3, 1))
                }
                Interface::Fmi3CoSimulation => {
                    let (mut e, mut term, mut early, mut last) = (0, 0, 0, 0.0);
                    let st = f3::fmi3DoStep(
                        self.c, t, 1e-3, 1, &mut e, &mut term, &mut early, &mut last,
                    );
                    self.check("fmi3DoStep", st)
                }
                Interface::Fmi2ModelExchange => {
                    let st = f2::fmi2GetDerivatives(self.c, x.as_mut_ptr(), n);
                    if self.check("fmi2GetDerivatives", st) == 0 {
                        assert!(x.iter().all(|v| v.is_finite()), "derivatives {x:?} with OK");
                    }
                    st
                }
                Interface::Fmi3ModelExchange => {
                    let st = f3::fmi3GetContinuousStateDerivatives(self.c, x.as_mut_ptr(), n);
                    if self.check("fmi3GetContinuousStateDerivatives", st) == 0 {
                        assert!(x.iter().all(|v| v.is_finite()), "derivatives {x:?} with OK");
                    }
                    st
                }
            }
        }
    }

    /// Reset: allowed whatever happened before, and it must work.
    pub fn reset(&self) {
        // SAFETY: a live instance.
        let st = unsafe {
            if self.fmi2() {
                rp_fmu::fmi2::exports::fmi2Reset(self.c)
            } else {
                rp_fmu::fmi3::exports::fmi3Reset(self.c)
            }
        };
        assert_eq!(self.check("Reset", st), 0, "Reset failed");
    }

    /// Whether this is a model-exchange instance.
    pub fn is_me(&self) -> bool {
        self.me()
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: the instance is live and freed once.
        unsafe {
            if self.fmi2() {
                rp_fmu::fmi2::exports::fmi2FreeInstance(self.c)
            } else {
                rp_fmu::fmi3::exports::fmi3FreeInstance(self.c)
            }
        }
    }
}

/// Runs one input (see the module's documentation).
pub fn run(data: &[u8]) {
    let Some((&sel, rest)) = data.split_first() else {
        return;
    };
    let (i, kind) = (interface(sel & 3), model_of(sel));
    let bytes = if sel & 0x10 == 0 {
        seal(i, kind, rest)
    } else {
        rest.to_vec()
    };
    let inst = Instance::new(i, kind);
    if sel & 0x20 != 0 {
        inst.initialize();
    }
    let (st, s) = inst.deserialize(&bytes);
    if st != 0 {
        assert_eq!(st, 3, "a refused state is an error");
        assert!(s.is_null(), "a refused state gives no FMU state");
        inst.reset();
        return;
    }
    // Accepted: it serializes back to the same bytes (nothing lost, nothing made up).
    assert_eq!(
        inst.serialize(s),
        bytes,
        "the state does not serialize back to its bytes"
    );
    assert_eq!(
        inst.set_state(s),
        0,
        "SetFMUState of an accepted state failed"
    );
    inst.free_state(s);
    if let Some(t) = inst.read_all() {
        inst.advance(t);
        inst.read_all();
    }
    inst.reset();
}

/// Real states of every interface and model, at a point where each has run a little, and of
/// RPSystem and RPRobot with friction and stops on (after their first events: the slider
/// broken away and pressed into the stop, the frame held): the seed corpus (a name, the
/// selector byte and payload), made by the FMU itself.
pub fn seeds() -> Vec<(String, Vec<u8>)> {
    let mut out = Vec::new();
    for (ik, i) in (0..4).map(|k| (k, interface(k))) {
        for (mk, kind) in ModelKind::ALL.into_iter().enumerate() {
            for switched in [false, true] {
                if switched && !matches!(kind, ModelKind::RpSystem | ModelKind::RpRobot) {
                    continue;
                }
                let inst = Instance::new(i, kind);
                if switched {
                    inst.switch_on();
                }
                inst.initialize();
                if !inst.is_me() {
                    // Leave FMI 3.0's event mode if the instance were in it; a few steps.
                    let mut t = 0.0;
                    for _ in 0..if switched { 6 } else { 3 } {
                        assert_eq!(inst.advance(t), 0);
                        t += 1e-3;
                    }
                }
                let s = inst.get_state();
                let bytes = inst.serialize(s);
                inst.free_state(s);
                let sel = ik | model_bits(mk);
                let mut seed = vec![sel];
                seed.extend_from_slice(payload_of(&bytes));
                let name = format!(
                    "seed-{i:?}-{}{}",
                    kind.identifier(),
                    if switched { "-switched" } else { "" }
                );
                out.push((name, seed));
            }
        }
    }
    out
}
