//! The stall watch against `grip_model::sampling::StallWatch`: rust-hdl simulation and the
//! emitted Verilog in Verilator and Icarus, every verdict of every check and the exact clocks;
//! lint and a Yosys estimate.

use grip_hw::blocks::stall_watch::{cosim, StallWatch};

#[test]
fn edge_cases_never_stop_saturate_and_stop_on_the_first_stale_check() {
    let cases = cosim::cases(5, 1);
    // the rule off never stops
    assert!(cases[0].expected().iter().all(|&s| !s));
    // patience 255 on 260 equal weights: the first sets the reference, the 255th stale one stops,
    // and the count, saturated, keeps stopping
    let long = cases[1].expected();
    assert_eq!(long.iter().position(|&s| s), Some(255));
    assert!(long[255..].iter().all(|&s| s));
    // a gain of 1.0: no weight is progress, the third check stops
    assert_eq!(cases[2].expected(), [false, false, true, true, true]);
    // patience 1, gain 0: every check without a rise stops
    assert_eq!(
        cases[3].expected(),
        [true, false, true, false, true, true, false]
    );
}

grip_hw::cosim_tests!(
    StallWatch,
    rust_hdl: 200,
    verilator: (2_000, 20_000),
    icarus: 200,
    corrupted: 12,
    synth: |stat| {
        // compares and a counter: no multiplier, no memory
        assert_eq!(stat.count("DSP48E2"), 0, "{}", stat.0);
        assert_eq!(stat.count("RAMB"), 0, "{}", stat.0);
    },
);
