//! design §9 torque chatter (mean over t_k ∈ [3, 40) of Σ|Δτ| between consecutive 1 ms steps) and
//! tracking of a few controller variants on the paper scenario.
//! `cargo run --release -p quadcore --features std --example chatter`
use quadcore::sim::{run_paper, RunOptions};
use quadcore::{ControllerKind, ControllerParams, PlantParams};

fn report(name: &str, c: ControllerParams) {
    let r = run_paper(c, PlantParams::default(), RunOptions::default());
    let rms = r.rms(10.0, 40.0);
    println!(
        "{name:40} chatter {:8.4} | ISE {:.3} {:.4} {:.3} | RMS mm {:.2} {:.2} {:.2}",
        r.chatter(3.0),
        r.ise[0],
        r.ise[1],
        r.ise[2],
        rms[0] * 1e3,
        rms[1] * 1e3,
        rms[2] * 1e3
    );
}

fn main() {
    for kind in [
        ControllerKind::Cgnftsmc,
        ControllerKind::Nftsmc,
        ControllerKind::PdEso,
        ControllerKind::PidPid,
    ] {
        let base = ControllerParams {
            kind,
            ..Default::default()
        };
        report(&format!("{kind:?} default"), base);
        // The cause of the bursts: a fast attitude TD double-differentiates the kinks the
        // position TDs put in phi_d, theta_d.
        let mut c = base;
        for ch in &mut c.channels[3..5] {
            ch.td.h0 = 0.005;
        }
        report(&format!("{kind:?} phi/theta td.h0 5 ms"), c);
        // The paper's position exponents: the sig(e_dot, 1/3) limit cycle (sliding laws only).
        let mut c = base;
        for ch in &mut c.channels[..3] {
            (ch.tsm.p, ch.tsm.q) = (5, 3);
        }
        report(&format!("{kind:?} position p/q 5/3"), c);
    }
}
