//! Run the paper scenario for the four controllers and print ISE, RMS and peaks.
//! `cargo run --release -p quadcore --features std --example paper [-- h]`
use quadcore::sim::{run_paper, RunOptions};
use quadcore::{ControllerKind, ControllerParams, PlantParams};

fn main() {
    let h: f64 = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(1e-3);
    for code in 1..=4 {
        let c = ControllerParams {
            kind: ControllerKind::from_code(code).unwrap(),
            ..Default::default()
        };
        let r = run_paper(
            c,
            PlantParams::default(),
            RunOptions {
                h,
                ..Default::default()
            },
        );
        let rms = r.rms(10.0, 40.0);
        let peak_tilt = r
            .samples
            .iter()
            .map(|s| (s.plant[3].cos() * s.plant[4].cos()).acos())
            .fold(0.0, f64::max);
        let peak_f = r
            .samples
            .iter()
            .map(|s| s.output.thrust)
            .fold(0.0, f64::max);
        let peak_tau = r
            .samples
            .iter()
            .map(|s| s.output.tau.iter().fold(0.0f64, |a, t| a.max(t.abs())))
            .fold(0.0, f64::max);
        println!(
            "{:?}: ISE {:.4} {:.4} {:.4} | RMS[10,40] {:.4} {:.4} {:.4} | max|e| {:.3} tilt {:.3} f {:.1} tau {:.2}",
            c.kind, r.ise[0], r.ise[1], r.ise[2], rms[0], rms[1], rms[2], r.max_abs_error(), peak_tilt, peak_f, peak_tau
        );
    }
}
