//! The roll/pitch torque limit cycle of the paper's position exponents: RMS, peak and total
//! variation of the torques over [3, 40] s for a few variants.
//! `cargo run --release -p quadcore --features std --example osc`
use quadcore::sim::{run_paper, RunOptions};
use quadcore::{ControllerParams, PlantParams};

fn report(name: &str, c: ControllerParams) {
    let r = run_paper(c, PlantParams::default(), RunOptions::default());
    let late: Vec<_> = r.samples.iter().filter(|s| s.t >= 3.0).collect();
    let n = late.len() as f64;
    let rms = |i: usize| (late.iter().map(|s| s.output.tau[i].powi(2)).sum::<f64>() / n).sqrt();
    let peak = |i: usize| {
        late.iter()
            .map(|s| s.output.tau[i].abs())
            .fold(0.0, f64::max)
    };
    // total variation per second of tau_x
    let tv: f64 = late
        .windows(2)
        .map(|w| (w[1].output.tau[0] - w[0].output.tau[0]).abs())
        .sum::<f64>()
        / 37.0;
    let rmse = r.rms(10.0, 40.0);
    println!("{name:28} tau rms {:6.2} {:6.2} {:6.2} peak {:6.1} {:6.1} TV/s {:8.1} | ISE {:.3} {:.4} {:.3} | RMS {:.4} {:.4} {:.4}",
        rms(0), rms(1), rms(2), peak(0), peak(1), tv, r.ise[0], r.ise[1], r.ise[2], rmse[0], rmse[1], rmse[2]);
}

fn main() {
    let base = ControllerParams::default();
    report("default (paper 5/3 positions)", base);
    let mut c = base;
    for ch in &mut c.channels[..3] {
        (ch.tsm.p, ch.tsm.q) = (7, 5);
    }
    report("positions p/q = 7/5", c);
    let mut c = base;
    for ch in &mut c.channels[3..5] {
        ch.td.h0 = 0.02;
    }
    report("phi/theta TD h0 = 20 ms", c);
    let c = ControllerParams {
        kind: quadcore::ControllerKind::PdEso,
        ..base
    };
    report("PD+ESO", c);
}
