use rp_fmu::model::*;
fn main() {
    let m = arm::Modal::new(&Params::default().arm);
    for i in 0..3 {
        println!(
            "f{} = {:.4} Hz  G={:.5} phi={:.4}",
            i + 1,
            m.frequency_hz(i),
            m.gamma[i],
            m.phi_tip[i]
        );
    }
    println!(
        "static {:.5e}, mres {:.5}",
        m.static_tip_per_accel(),
        m.residual_mass()
    );
    for mode in [SupplyMode::Direct, SupplyMode::Ideal, SupplyMode::Ramp] {
        for f in [30.0, 40.0, 50.0] {
            let mut p = Params::default();
            p.supply.f = f;
            p.supply.mode = mode;
            let mut s = Simulation::new(Variant::System, p, 0.0, 1e-6).unwrap();
            let (mut wmax, mut imax, mut smax, mut sum, mut n) = (0.0f64, 0.0f64, 0.0f64, 0.0, 0);
            let t0 = std::time::Instant::now();
            for k in 1..=10000 {
                s.advance_to(k as f64 * 1e-4).unwrap();
                let o = s.outputs();
                wmax = wmax.max(o.w_tip.abs());
                imax = imax.max(o.i.iter().fold(0.0f64, |a, b| a.max(b.abs())));
                smax = smax.max(o.speed);
                if s.t > 0.3 {
                    sum += o.speed;
                    n += 1;
                }
            }
            let rpm = sum / n as f64 * 60.0 / (2.0 * std::f64::consts::PI);
            println!("{mode:?} {f} Hz: mean {rpm:.2} rpm, overshoot {:.1}%, imax {imax:.2} A, wmax {:.3} mm, v {:.4} mm/s steps {:?} {:?}", (smax*60.0/(2.0*std::f64::consts::PI)/(15.0*f)-1.0)*100.0, wmax*1e3, s.outputs().v*1e3, s.stats(), t0.elapsed());
        }
    }
}
