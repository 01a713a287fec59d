//! The best pose against the model's rule: rust-hdl simulation and the emitted Verilog in
//! Verilator and Icarus, the best weight and pose after every weighed sample; lint and a Yosys
//! estimate.

use grip_hw::blocks::best_pose::cosim;
use grip_hw::blocks::best_pose::BestPose;

#[test]
fn the_model_keeps_the_first_iteration_s_lowest_index_among_equals() {
    let cases = cosim::cases(3, 1);
    // equal weights everywhere: the first iteration's lowest index, never replaced
    let first = &cases[0].iterations[0];
    let lowest = first.iter().min_by_key(|s| s.slot).unwrap();
    let want = cases[0].expected();
    assert_eq!(want.last(), Some(&(500, lowest.pose)));
    assert_eq!(
        want[first.len()..]
            .iter()
            .filter(|b| **b != want[first.len() - 1])
            .count(),
        0
    );
    // weights that only fall: the very first sample stays the best
    let falling = cases[1].expected();
    let first = cases[1].iterations[0][0];
    assert!(falling.iter().all(|b| *b == (first.weight, first.pose)));
    // the largest weight at the largest index wins over the zeros, and later equal ones do not
    // replace it
    let top = cases[2].iterations[0][4];
    assert_eq!(cases[2].expected().last(), Some(&(top.weight, top.pose)));
}

grip_hw::cosim_tests!(
    BestPose,
    rust_hdl: 40,
    verilator: (400, 4_000),
    icarus: 40,
    corrupted: 8,
    synth: |stat| {
        // compares and registers: no multiplier, no memory
        assert_eq!(stat.count("DSP48E2"), 0, "{}", stat.0);
        assert_eq!(stat.count("RAMB"), 0, "{}", stat.0);
    },
);
