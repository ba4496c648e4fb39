//! A minimal little-endian byte codec for saving a simulation: fixed field order, every f64 by
//! its bits (so a restored run continues bit-identically), every read checked.

use super::params::{
    Arm, Motor, MoveProfile, Params, Screw, Servo, ServoControl, ShaperKind, ShaperTuning, Slider,
    Supply, SupplyMode,
};
use super::solver::Method;

/// Appends values to a byte buffer.
#[derive(Default)]
pub struct Enc(pub Vec<u8>);

impl Enc {
    pub fn f64(&mut self, v: f64) {
        self.0.extend_from_slice(&v.to_bits().to_le_bytes());
    }
    pub fn u64(&mut self, v: u64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    pub fn u8(&mut self, v: u8) {
        self.0.push(v);
    }
    pub fn f64s(&mut self, v: &[f64]) {
        for x in v {
            self.f64(*x);
        }
    }
}

/// Reads values back; every read fails cleanly past the end.
pub struct Dec<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Dec<'a> {
    pub fn new(bytes: &'a [u8]) -> Self {
        Dec { bytes, pos: 0 }
    }
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self.pos.checked_add(n).filter(|e| *e <= self.bytes.len());
        let end =
            end.ok_or_else(|| format!("truncated: needed {n} more bytes at offset {}", self.pos))?;
        let s = &self.bytes[self.pos..end];
        self.pos = end;
        Ok(s)
    }
    pub fn u64(&mut self) -> Result<u64, String> {
        let b = self.take(8)?;
        Ok(u64::from_le_bytes(
            b.try_into().map_err(|_| "internal: 8 bytes")?,
        ))
    }
    pub fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_bits(self.u64()?))
    }
    pub fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    pub fn f64s<const N: usize>(&mut self) -> Result<[f64; N], String> {
        let mut a = [0.0; N];
        for x in a.iter_mut() {
            *x = self.f64()?;
        }
        Ok(a)
    }
    /// Whether every byte was read.
    pub fn finished(&self) -> bool {
        self.pos == self.bytes.len()
    }
}

/// Writes every parameter.
pub fn put_params(e: &mut Enc, p: &Params) {
    e.u8(p.supply.mode as u8);
    e.f64s(&[p.supply.f, p.supply.t_ramp, p.supply.k_u]);
    e.u64(u64::from(p.motor.p));
    let m = &p.motor;
    e.f64s(&[m.r, m.l, m.m, m.psi_f, m.j, m.r_b, m.theta0]);
    e.f64s(&[p.screw.lead, p.screw.j, p.screw.k]);
    e.f64s(&[p.slider.m, p.slider.r_f, p.slider.m_payload]);
    let a = &p.arm;
    e.f64s(&[a.length, a.width, a.thickness, a.rho, a.e, a.zeta]);
    e.u64(a.n_modes as u64);
    e.f64(a.v0);
    let s = &p.servo;
    e.f64s(&[
        s.u_dc,
        s.i_max,
        s.f_current,
        s.f_speed,
        s.f_position,
        s.k_ff,
    ]);
    e.u8(s.control as u8);
    e.u8(s.profile as u8);
    e.f64s(&[s.distance, s.v_max, s.a_max, s.j_max, s.t_start]);
    e.u8(s.shaper as u8);
    e.f64(s.shaper_f);
    e.u8(s.shaper_tuning as u8);
    e.u8(p.method as u8);
}

/// Reads what [`put_params`] wrote and validates it.
pub fn get_params(d: &mut Dec) -> Result<Params, String> {
    let mode = d.u8()?;
    let mode =
        SupplyMode::from_i32(i32::from(mode)).ok_or_else(|| format!("bad supply mode {mode}"))?;
    let [f, t_ramp, k_u] = d.f64s()?;
    let pole_pairs = u32::try_from(d.u64()?).map_err(|_| "bad pole-pair count")?;
    let [r, l, m, psi_f, j, r_b, theta0] = d.f64s()?;
    let [lead, screw_j, k] = d.f64s()?;
    let [slider_m, r_f, m_payload] = d.f64s()?;
    let [length, width, thickness, rho, e, zeta] = d.f64s()?;
    let n_modes = usize::try_from(d.u64()?).map_err(|_| "bad mode count")?;
    let v0 = d.f64()?;
    let [u_dc, i_max, f_current, f_speed, f_position, k_ff] = d.f64s()?;
    let control = d.u8()?;
    let control = ServoControl::from_i32(i32::from(control))
        .ok_or_else(|| format!("bad servo control {control}"))?;
    let profile = d.u8()?;
    let profile = MoveProfile::from_i32(i32::from(profile))
        .ok_or_else(|| format!("bad servo profile {profile}"))?;
    let [distance, v_max, a_max, j_max, t_start] = d.f64s()?;
    let shaper = d.u8()?;
    let shaper =
        ShaperKind::from_i32(i32::from(shaper)).ok_or_else(|| format!("bad shaper {shaper}"))?;
    let shaper_f = d.f64()?;
    let tuning = d.u8()?;
    let shaper_tuning = ShaperTuning::from_i32(i32::from(tuning))
        .ok_or_else(|| format!("bad shaper tuning {tuning}"))?;
    let method = d.u8()?;
    let method =
        Method::from_i32(i32::from(method)).ok_or_else(|| format!("bad solver method {method}"))?;
    let p = Params {
        supply: Supply {
            mode,
            f,
            t_ramp,
            k_u,
        },
        motor: Motor {
            p: pole_pairs,
            r,
            l,
            m,
            psi_f,
            j,
            r_b,
            theta0,
        },
        screw: Screw {
            lead,
            j: screw_j,
            k,
        },
        slider: Slider {
            m: slider_m,
            r_f,
            m_payload,
        },
        arm: Arm {
            length,
            width,
            thickness,
            rho,
            e,
            zeta,
            n_modes,
            v0,
        },
        servo: Servo {
            u_dc,
            i_max,
            f_current,
            f_speed,
            f_position,
            k_ff,
            control,
            profile,
            distance,
            v_max,
            a_max,
            j_max,
            t_start,
            shaper,
            shaper_f,
            shaper_tuning,
        },
        method,
    };
    p.validate().map_err(|e| e.to_string())?;
    Ok(p)
}
