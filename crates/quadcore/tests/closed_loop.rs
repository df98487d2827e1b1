//! Closed loop, pure Rust, 1 ms, the paper scenario (design §4).

use quadcore::sim::{run_paper, RunOptions, RunResult};
use quadcore::{ControllerKind, ControllerParams, PlantParams};

const ALL: [ControllerKind; 4] = [
    ControllerKind::Cgnftsmc,
    ControllerKind::Nftsmc,
    ControllerKind::PdEso,
    ControllerKind::PidPid,
];

fn run(kind: ControllerKind, zero_velocity: bool) -> RunResult {
    run_paper(
        ControllerParams {
            kind,
            ..Default::default()
        },
        PlantParams::default(),
        RunOptions {
            zero_velocity,
            ..Default::default()
        },
    )
}

#[test]
fn all_four_controllers_stay_bounded_for_40_s() {
    for kind in ALL {
        let r = run(kind, false);
        assert_eq!(r.samples.len(), 40_000);
        let finite = r
            .samples
            .iter()
            .all(|s| s.plant.iter().all(|v| v.is_finite()) && s.output.thrust.is_finite());
        assert!(finite, "{kind:?} produced a non-finite value");
        // The start is 2 m below the helix; bounded means never further than 3 m from it, and
        // within 1 m over the last 30 s.
        assert!(
            r.max_abs_error() < 3.0,
            "{kind:?}: max |e| {}",
            r.max_abs_error()
        );
        let late = r
            .samples
            .iter()
            .filter(|s| s.t >= 10.0)
            .flat_map(|s| (0..3).map(move |i| (s.reference.pos[i] - s.plant[i]).abs()))
            .fold(0.0, f64::max);
        assert!(late < 1.0, "{kind:?}: late max |e| {late}");
        // tilt stays well below 90°
        let tilt = r
            .samples
            .iter()
            .map(|s| (s.plant[3].cos() * s.plant[4].cos()).acos())
            .fold(0.0, f64::max);
        assert!(tilt < 1.4, "{kind:?}: tilt {tilt}");
    }
}

#[test]
fn cgnftsmc_tracks_within_2_cm_rms_after_the_transient() {
    let r = run(ControllerKind::Cgnftsmc, false);
    let rms = r.rms(10.0, 40.0);
    for (axis, v) in ["x", "y", "z"].iter().zip(rms) {
        assert!(v <= 0.02, "RMS {axis} = {v} m");
    }
}

#[test]
fn cgnftsmc_never_reads_the_velocity_measurements() {
    let a = run(ControllerKind::Cgnftsmc, false);
    let b = run(ControllerKind::Cgnftsmc, true);
    // Bit-identical trajectories.
    for (sa, sb) in a.samples.iter().zip(&b.samples) {
        assert_eq!(sa.plant, sb.plant, "t = {}", sa.t);
    }
    // ...while a law that does read them is changed by the zeroing.
    let c = run(ControllerKind::PidPid, false);
    let d = run(ControllerKind::PidPid, true);
    assert_ne!(c.samples[1000].plant, d.samples[1000].plant);
}

/// The shipped defaults meet design §9's chatter bound (0.02 N·m per step) for all four laws; with
/// the old 5 ms attitude TDs every law had ±25 N·m bursts (≈ 0.1), which this would catch.
#[test]
fn defaults_do_not_chatter() {
    for kind in ALL {
        let c = run(kind, false).chatter(3.0);
        assert!(c <= 0.02, "{kind:?}: chatter {c} N·m per step");
    }
}

/// The defaults' ISE (x, y, z) before the sliding-mode laws' powers moved from `libm::pow` to
/// `quadcore::power` (commit 88fb9d3, printed with `{:?}`): the new kernel may move the last
/// bits (relative 1e-16 per power, ≤ 1.3e-10 in the 40 s ISE), not the results. PD+ESO and
/// PID-PID read no power in their laws (the surface they report only), so theirs are unchanged.
#[test]
fn ise_of_the_defaults_is_that_of_libm_pow_to_1e_9() {
    let before: [(ControllerKind, [f64; 3]); 4] = [
        (
            ControllerKind::Cgnftsmc,
            [1.0832189949743511, 0.030831912767742473, 2.628408173854137],
        ),
        (
            ControllerKind::Nftsmc,
            [1.157878051864593, 0.05204879481715714, 11.041109965617572],
        ),
        (
            ControllerKind::PdEso,
            [0.8147088223457195, 0.04011595022980592, 1.9288711777507477],
        ),
        (
            ControllerKind::PidPid,
            [0.7763093906153886, 0.03903063177396314, 1.795091585059252],
        ),
    ];
    for (kind, ise) in before {
        let r = run(kind, false);
        for (i, (now, then)) in r.ise.iter().zip(ise).enumerate() {
            let rel = (now - then).abs() / then;
            assert!(
                rel <= 1e-9,
                "{kind:?} ISE[{i}] {now} vs {then} (relative {rel:e})"
            );
        }
    }
}
