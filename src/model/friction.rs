//! Friction and end stops, the discontinuities of a real axis (physics.md, "Friction and end
//! stops"): the friction law, the stop's force, the discrete mode that freezes their branches
//! between events, the event indicators that say when a branch ends and the rule that picks the
//! next one. Plain functions over plain data; the model ([`super::events`]) applies them to its
//! axes, the simulation ([`super::simulation`]) holds the mode.
//!
//! Every indicator is positive while its axis stays in its mode and crosses zero where the mode
//! ends, so one convention serves model exchange (the importer watches the sign) and
//! co-simulation (the integrator locates the crossing inside its step). A mode just entered has
//! an indicator of at least [`EPS`], never zero (FMI: z != 0 after event mode):
//!
//! - sliding forward (backward): z = v / v_s + EPS (-v / v_s + EPS); it ends where v passes 0;
//! - stuck: z = 1 - |F_a| / F_s, F_a the force the rest of the machine puts on the held axis;
//! - a stop: the contact function g = k d + min(0, c d') is positive exactly where the stop
//!   pushes (d > 0 and k d + c d' > 0); z = -g / G + EPS while free, g / G + EPS in contact,
//!   G = k x 1 mm, so that a switch lands 2 EPS inside the new mode.

use super::codec::{Dec, Enc};
use super::params::{Friction, Stops};
use super::scalar::Scalar;

/// The shift of the sliding and contact indicators [-]: a mode just entered starts at EPS (or
/// 2 EPS), not at zero. For the slider's defaults it is 5e-15 m/s of speed or 1e-9 N of stop
/// force, far below what the integrator resolves.
pub const EPS: f64 = 1e-12;

/// "Within rounding" of the breakaway force [-]: a slider coming to rest with |F_a| within
/// this fraction of F_s is held only if |F_a| is not growing (the sign of the next derivative
/// decides, not a bounce between the modes).
pub const ROUNDING: f64 = 1e-9;

/// The stop's indicator scale: the force of 1 mm of penetration [m].
const PENETRATION_SCALE: f64 = 1e-3;

/// Which branch of the friction law an axis is on.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Slip {
    /// Sliding with v >= 0 (the friction pushes backward).
    #[default]
    Forward,
    /// Sliding with v <= 0.
    Backward,
    /// Held by friction: v = 0 and no acceleration.
    Stuck,
}

impl Slip {
    /// The sliding direction +1 or -1 (0 when stuck).
    pub fn sign(self) -> f64 {
        match self {
            Slip::Forward => 1.0,
            Slip::Backward => -1.0,
            Slip::Stuck => 0.0,
        }
    }

    /// Sliding in the direction of the force `f` (forward for 0).
    pub fn along(f: f64) -> Slip {
        if f < 0.0 {
            Slip::Backward
        } else {
            Slip::Forward
        }
    }

    fn byte(self) -> u8 {
        self as u8
    }

    fn from_byte(b: u8) -> Option<Slip> {
        [Slip::Forward, Slip::Backward, Slip::Stuck]
            .into_iter()
            .find(|s| s.byte() == b)
    }
}

/// Which stop, if any, the slider is in contact with.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Contact {
    #[default]
    Free,
    /// Pressed against the stop at x_max.
    Max,
    /// Pressed against the stop at x_min.
    Min,
}

impl Contact {
    fn byte(self) -> u8 {
        self as u8
    }

    fn from_byte(b: u8) -> Option<Contact> {
        [Contact::Free, Contact::Max, Contact::Min]
            .into_iter()
            .find(|c| c.byte() == b)
    }
}

/// The discrete state of the axes: the branch of each friction law and the stop contact. The
/// right-hand side holds it fixed; only an event changes it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Mode {
    /// The slider's friction.
    pub slider: Slip,
    /// The slider's stops.
    pub contact: Contact,
    /// The frame bearing's friction (RPRobot, RPAxes).
    pub frame: Slip,
}

impl Mode {
    /// Appends the mode to `e` (three bytes).
    pub fn encode(&self, e: &mut Enc) {
        e.u8(self.slider.byte());
        e.u8(self.contact.byte());
        e.u8(self.frame.byte());
    }

    /// Reads what [`Mode::encode`] wrote.
    pub fn decode(d: &mut Dec) -> Result<Mode, String> {
        let bad = |what: &str, b: u8| format!("bad {what} mode {b} in the saved state");
        let b = d.u8()?;
        let slider = Slip::from_byte(b).ok_or_else(|| bad("slider friction", b))?;
        let b = d.u8()?;
        let contact = Contact::from_byte(b).ok_or_else(|| bad("stop contact", b))?;
        let b = d.u8()?;
        let frame = Slip::from_byte(b).ok_or_else(|| bad("frame friction", b))?;
        Ok(Mode {
            slider,
            contact,
            frame,
        })
    }
}

/// Which discontinuities a model has, fixed when it is built: an axis's friction or stops
/// count only where the axis moves freely (the ideal supply drives it at a set speed).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Switches {
    pub slider_friction: bool,
    pub stops: bool,
    pub frame_friction: bool,
}

impl Switches {
    /// Whether the model has any state event.
    pub fn any(&self) -> bool {
        self.slider_friction || self.stops || self.frame_friction
    }
}

/// The friction force on an axis sliding on branch `slip` at speed `v` (0 when stuck: the
/// holding force is the model's to compute): -sign [F_c + (F_s - F_c) exp(-(v / v_s)^2)].
/// Smooth in v on each branch, so a step may pass v = 0 and its dense output hold.
#[inline(always)]
pub fn sliding_force<T: Scalar>(f: &Friction, slip: Slip, v: T) -> T {
    let r = v * (1.0 / f.stribeck);
    let magnitude = (-(r * r)).exp() * (f.stiction - f.coulomb) + T::cst(f.coulomb);
    magnitude * -slip.sign()
}

/// The stops' force on the slider at position `x` [m] and speed `v` [m/s] in contact `c` [N]:
/// the contact's spring and damper with the branch frozen (the contact indicator says where
/// the push would turn into a pull).
#[inline(always)]
pub fn stop_force<T: Scalar>(s: &Stops, c: Contact, x: T, v: T) -> T {
    match c {
        Contact::Free => T::cst(0.0),
        Contact::Max => -((x - T::cst(s.x_max)) * s.k + v * s.d),
        Contact::Min => (T::cst(s.x_min) - x) * s.k - v * s.d,
    }
}

/// The contact function of the stop at x_max (`upper`) or x_min: g = k d + min(0, c d') [N],
/// positive exactly where the stop pushes, continuous everywhere.
fn contact_function(s: &Stops, upper: bool, x: f64, v: f64) -> f64 {
    let (d, dd) = if upper {
        (x - s.x_max, v)
    } else {
        (s.x_min - x, -v)
    };
    s.k * d + (s.d * dd).min(0.0)
}

/// The indicator of the stop at x_max (`upper`) or x_min in contact `c` [-].
pub fn stop_indicator(s: &Stops, c: Contact, upper: bool, x: f64, v: f64) -> f64 {
    let g = contact_function(s, upper, x, v) / (s.k * PENETRATION_SCALE);
    let touching = c == if upper { Contact::Max } else { Contact::Min };
    if touching {
        g + EPS
    } else {
        -g + EPS
    }
}

/// The contact the state (`x`, `v`) implies: in contact where a stop pushes.
pub fn implied_contact(s: &Stops, x: f64, v: f64) -> Contact {
    if contact_function(s, true, x, v) > 0.0 {
        Contact::Max
    } else if contact_function(s, false, x, v) > 0.0 {
        Contact::Min
    } else {
        Contact::Free
    }
}

/// One round of the stops' switching: the contact after a crossing of either indicator (the
/// crossed stop flips between free and contact; the indicator then stands at 2 EPS).
pub fn next_contact(s: &Stops, c: Contact, x: f64, v: f64) -> Contact {
    let crossed = |upper| stop_indicator(s, c, upper, x, v) <= 0.0;
    match c {
        Contact::Max if crossed(true) => Contact::Free,
        Contact::Min if crossed(false) => Contact::Free,
        Contact::Free if crossed(true) => Contact::Max,
        Contact::Free if crossed(false) => Contact::Min,
        other => other,
    }
}

/// The friction indicator of an axis on branch `slip` at speed `v` with the held axis's
/// force `f_a` (used only when stuck) [-].
pub fn friction_indicator(f: &Friction, slip: Slip, v: f64, f_a: f64) -> f64 {
    match slip {
        Slip::Stuck => 1.0 - f_a.abs() / f.stiction,
        s => s.sign() * v / f.stribeck + EPS,
    }
}

/// The branch of an axis at rest (v = 0) that the rest of the machine pushes with `f_a`,
/// growing at `df_a` per second: held while |F_a| < F_s, else sliding in the direction of
/// F_a. Within [`ROUNDING`] of F_s the sign of the next derivative decides: a force that keeps
/// growing breaks the axis away now instead of holding it for an instant.
pub fn at_rest(f: &Friction, f_a: f64, df_a: f64) -> Slip {
    let margin = 1.0 - f_a.abs() / f.stiction;
    let growing = f_a * df_a > 0.0;
    if margin > ROUNDING || (margin > 0.0 && !growing) {
        Slip::Stuck
    } else {
        Slip::along(f_a)
    }
}

/// Power the friction takes out of an axis sliding at `v` with friction force `f_fr` [W]
/// (>= 0; 0 when stuck, where v = 0).
pub fn friction_loss(f_fr: f64, v: f64) -> f64 {
    -f_fr * v
}

/// The stop's damping loss c v^2 in contact [W] and its elastic energy k d^2 / 2 [J].
pub fn stop_loss_and_energy(s: &Stops, c: Contact, x: f64, v: f64) -> (f64, f64) {
    let d = match c {
        Contact::Free => return (0.0, 0.0),
        Contact::Max => x - s.x_max,
        Contact::Min => s.x_min - x,
    };
    (s.d * v * v, 0.5 * s.k * d * d)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn friction() -> Friction {
        Friction {
            coulomb: 15.0,
            stiction: 25.0,
            stribeck: 0.005,
        }
    }

    fn stops() -> Stops {
        Stops {
            on: true,
            x_min: -0.1,
            x_max: 0.02,
            k: 1e6,
            d: 200.0,
        }
    }

    #[test]
    fn the_law_falls_from_static_to_coulomb_friction() {
        let f = friction();
        assert_eq!(sliding_force(&f, Slip::Forward, 0.0), -25.0);
        assert_eq!(sliding_force(&f, Slip::Backward, 0.0), 25.0);
        let far = sliding_force(&f, Slip::Forward, 0.1);
        assert!((far + 15.0).abs() < 1e-12, "{far}");
        let at_v_s = sliding_force(&f, Slip::Forward, 0.005);
        assert!((at_v_s + 15.0 + 10.0 * (-1.0f64).exp()).abs() < 1e-12);
        assert_eq!(sliding_force(&f, Slip::Stuck, 0.0), 0.0);
    }

    #[test]
    fn a_stop_pushes_and_never_pulls() {
        let s = stops();
        // Approaching, touching, pressing in and coming back out.
        assert_eq!(implied_contact(&s, 0.0, 0.1), Contact::Free);
        assert_eq!(implied_contact(&s, 0.0201, 0.1), Contact::Max);
        // Inside but moving out fast enough that the damper would pull: free.
        assert_eq!(implied_contact(&s, 0.0201, -1.0), Contact::Free);
        assert_eq!(implied_contact(&s, -0.1001, -0.1), Contact::Min);
        assert!(stop_force(&s, Contact::Max, 0.0201, 0.0) < 0.0);
        assert!(stop_force(&s, Contact::Min, -0.1001, 0.0) > 0.0);
        assert_eq!(stop_force(&s, Contact::Free, 0.5, 0.0), 0.0);
    }

    #[test]
    fn every_switch_lands_inside_the_new_mode() {
        let s = stops();
        // Just past contact: the free indicator has crossed, the contact one is positive.
        let (x, v) = (0.02 + 2e-15, 0.1);
        assert!(stop_indicator(&s, Contact::Free, true, x, v) <= 0.0);
        let c = next_contact(&s, Contact::Free, x, v);
        assert_eq!(c, Contact::Max);
        assert!(stop_indicator(&s, c, true, x, v) >= 2.0 * EPS * 0.99);
        // Breakaway: the new sliding branch starts at EPS.
        let f = friction();
        assert_eq!(friction_indicator(&f, Slip::Forward, 0.0, 0.0), EPS);
        assert_eq!(friction_indicator(&f, Slip::Stuck, 0.0, 12.5), 0.5);
    }

    #[test]
    fn rest_is_decided_by_the_force_and_its_trend() {
        let f = friction();
        assert_eq!(at_rest(&f, 10.0, 1e3), Slip::Stuck);
        assert_eq!(at_rest(&f, -30.0, 0.0), Slip::Backward);
        assert_eq!(at_rest(&f, 30.0, 0.0), Slip::Forward);
        // Within rounding of F_s: a growing force breaks away, a falling one holds.
        let near = 25.0 * (1.0 - 1e-12);
        assert_eq!(at_rest(&f, near, 1.0), Slip::Forward);
        assert_eq!(at_rest(&f, near, -1.0), Slip::Stuck);
        assert_eq!(at_rest(&f, -near, -1.0), Slip::Backward);
    }

    #[test]
    fn the_mode_round_trips() {
        let m = Mode {
            slider: Slip::Stuck,
            contact: Contact::Min,
            frame: Slip::Backward,
        };
        let mut e = Enc::default();
        m.encode(&mut e);
        assert_eq!(Mode::decode(&mut Dec::new(&e.0)), Ok(m));
        assert!(Mode::decode(&mut Dec::new(&[0, 3, 0])).is_err());
    }
}
