//! The workload as a peer sees it: RPSystem's own right-hand side ([`Model::rhs`]) on the states
//! the direct start moves, with counters, and the two outputs the table compares.
//!
//! The FMU's integrator works on the states in use only (the drive's six and two per retained
//! mode: 12 at the default three modes); a peer gets the same 12, so that error norms, steps,
//! interpolation and Jacobians have the same size as the FMU's. The other states (the servo's
//! integrators, the unused modes, the rotation axis) stay at their initial values, which the
//! right-hand side leaves alone in this mode (checked by [`Problem::check`]).

use rp_fmu::model::scalar::Dual;
use rp_fmu::model::state::{ix, NOMINALS};
use rp_fmu::model::system::Kinematic;
use rp_fmu::model::{Inputs, Model, State, Variant, NX};
use std::cell::Cell;

/// Number of states a peer integrates (6 drive states + 2 x 3 modes).
pub const NA: usize = 12;

/// The model, the map from a peer's states to the model's, and what the peer asked of it.
pub struct Problem {
    pub model: Model,
    /// Public index of each of the peer's states.
    pub active: [usize; NA],
    /// The full state the peer's states are written into (the others at their initial values).
    base: State,
    inputs: Inputs,
    /// Right-hand-side evaluations so far.
    pub rhs: Cell<u64>,
    /// Jacobian-vector products so far (one dual-number evaluation of the rhs each).
    pub jvp: Cell<u64>,
}

impl Problem {
    /// RPSystem with `params` (built as a user builds it, [`rp_fmu::model::build::model`]).
    pub fn new(params: rp_fmu::model::Params) -> Problem {
        let model = rp_fmu::model::build::model(Variant::System, params).expect("defaults");
        let n = model.params().arm.n_modes;
        assert_eq!(6 + 2 * n, NA, "the peers are built for {NA} active states");
        let mut active = [0; NA];
        for (k, a) in active.iter_mut().enumerate() {
            *a = match k {
                0..=5 => ix::I_A + k,
                _ if k < 6 + n => ix::Q + k - 6,
                _ => ix::QD + k - 6 - n,
            };
        }
        let base = model.initial_state();
        Problem {
            model,
            active,
            base,
            inputs: Inputs::default(),
            rhs: Cell::new(0),
            jvp: Cell::new(0),
        }
    }

    /// Panics if the direct start moves other states than the active ones, or the model has a
    /// breakpoint a peer would have to stop at.
    pub fn check(&self) {
        let mut dx = [0.0; NX];
        for t in [0.0, 0.013, 0.5] {
            self.model.rhs(t, &self.base, &self.inputs, &mut dx);
            for (i, d) in dx.iter().enumerate() {
                assert!(
                    *d == 0.0 || self.active.contains(&i),
                    "state {i} moves but is not integrated"
                );
            }
        }
        assert!(
            self.model.next_time_event(0.0).is_none(),
            "the direct start has no breakpoint"
        );
    }

    /// The peer's initial state.
    pub fn y0(&self) -> [f64; NA] {
        self.active.map(|i| self.base[i])
    }

    /// Nominal magnitude of each of the peer's states (the FMU's absolute tolerances are the
    /// relative tolerance times these).
    pub fn nominals(&self) -> [f64; NA] {
        self.active.map(|i| NOMINALS[i])
    }

    /// The full state with the peer's `y` written in.
    fn full(&self, y: &[f64]) -> State {
        let mut x = self.base;
        for (k, &i) in self.active.iter().enumerate() {
            x[i] = y[k];
        }
        x
    }

    /// dy/dt at (`t`, `y`): the model's rhs on the full state, its active part.
    #[inline]
    pub fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64]) {
        self.rhs.set(self.rhs.get() + 1);
        let x = self.full(y);
        let mut dx = [0.0; NX];
        self.model.rhs(t, &x, &self.inputs, &mut dx);
        for (k, &i) in self.active.iter().enumerate() {
            dy[k] = dx[i];
        }
    }

    /// J(t, y) v, the rhs's directional derivative along `v` (the model's rhs in dual numbers,
    /// [`Model::rhs_t`]: exact, one evaluation).
    pub fn jvp(&self, t: f64, y: &[f64], v: &[f64], jv: &mut [f64]) {
        self.jvp.set(self.jvp.get() + 1);
        let mut x = self.base.map(|b| Dual::new(b, 0.0));
        for (k, &i) in self.active.iter().enumerate() {
            x[i] = Dual::new(y[k], v[k]);
        }
        let mut dx = [Dual::default(); NX];
        let inputs = Inputs::<Dual>::default();
        self.model.rhs_t(t, &x, &inputs, &mut dx);
        for (k, &i) in self.active.iter().enumerate() {
            jv[k] = dx[i].d;
        }
    }

    /// (motor.speed, arm.w_tip) at (`t`, `y`): the model's outputs, each computed alone as the
    /// FMU's GetReal computes them ([`Model::kinematic_output`]).
    #[inline]
    pub fn outputs(&self, t: f64, y: &[f64]) -> [f64; 2] {
        let x = self.full(y);
        let out = |k| self.model.kinematic_output(k, t, &x, &self.inputs);
        [out(Kinematic::Speed), out(Kinematic::TipDeflection)]
    }
}
