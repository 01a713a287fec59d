//! The annealer against `grip_model::sampling::sigmas_at`: rust-hdl simulation and the emitted
//! Verilog in Verilator and Icarus, every sigma after the load and after each step and the exact
//! clocks; lint and a Yosys estimate.

use grip_hw::blocks::annealer::{cosim, Annealer};
use grip_model::fixed::RATIO_ONE;

#[test]
fn edge_cases_hold_fall_to_the_floor_and_rise_to_it() {
    let cases = cosim::cases(3, 1);
    // a decay of 1.0 changes nothing
    let hold = cases[0].expected();
    assert!(hold.iter().all(|row| *row == cases[0].sigma0));
    assert_eq!(cases[0].decay, RATIO_ONE);
    // a decay of 0 takes every sigma to its floor in one step
    assert_eq!(cases[1].expected()[1], cases[1].sigma_min);
    // floors above the start: the first step raises every sigma to its floor
    assert_eq!(cases[2].expected()[1], cases[2].sigma_min);
}

grip_hw::cosim_tests!(
    Annealer,
    rust_hdl: 200,
    verilator: (5_000, 25_000),
    icarus: 100,
    corrupted: 12,
    synth: |stat| {
        // one multiplier per degree of freedom, no memory
        assert_eq!(stat.count("DSP48E2"), 6, "{}", stat.0);
        assert_eq!(stat.count("RAMB"), 0, "{}", stat.0);
    },
);
