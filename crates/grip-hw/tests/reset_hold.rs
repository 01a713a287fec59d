//! The reset hold against its definition: rust-hdl simulation and the emitted Verilog in
//! Verilator and Icarus, every output of every clock; lint and a Yosys estimate.

use grip_hw::blocks::reset_hold::{cosim, ResetHold, RESET_HOLD_CLOCKS};

#[test]
fn a_reset_holds_every_unit_for_the_hold_and_an_abort_restarts_it() {
    let cases = cosim::cases(3, 1);
    let want = cosim::expected(&cases);
    let held = |c: usize| want[c].iter().filter(|o| o.unit_reset).count() as u64;
    // a one-clock reset: the hold starts after its registered copy, the units a clock later
    assert_eq!(held(0), RESET_HOLD_CLOCKS);
    assert_eq!(want[0].iter().position(|o| o.unit_reset), Some(3));
    assert!(!want[0][0].axi_live && !want[0][1].axi_live && want[0][2].axi_live);
    // an abort: the same hold, one clock sooner; an abort 21 clocks in restarts it
    assert_eq!(want[1].iter().position(|o| o.unit_reset), Some(2));
    assert_eq!(held(1), RESET_HOLD_CLOCKS);
    assert_eq!(held(2), RESET_HOLD_CLOCKS + 21);
}

grip_hw::cosim_tests!(
    ResetHold,
    rust_hdl: 20,
    verilator: (200, 2_000),
    icarus: 20,
    corrupted: 8,
    synth: |stat| {
        // a counter and flip-flops: no multiplier, no memory
        assert_eq!(stat.count("DSP48E2"), 0, "{}", stat.0);
        assert_eq!(stat.count("RAMB"), 0, "{}", stat.0);
    },
);
