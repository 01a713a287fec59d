//! The sine/cosine unit against `grip_model::pose::{sin_q16, cos_q16}`: through the
//! co-simulation contract, every one of the 65,536 angles in rust-hdl and in the emitted
//! Verilog in Verilator, a spread of them in Icarus, both results' every bit and the latency;
//! lint and a Yosys estimate.

use grip_hw::blocks::pose_unit::sincos::{cosim, SinCos};

grip_hw::cosim_tests!(
    SinCos,
    rust_hdl: 65_536,
    verilator: (65_536, 65_536),
    icarus: 1_800,
    corrupted: 20,
    synth: |stat| {
        // one quarter-wave table in block RAM, no multiplier
        assert!(stat.count("RAMB") >= 1, "{}", stat.0);
        assert_eq!(stat.count("DSP48E2"), 0, "{}", stat.0);
    },
);

#[test]
fn sixty_five_thousand_cases_are_every_angle_once() {
    let mut seen = vec![false; 65_536];
    for a in cosim::cases(65_536, 1) {
        assert!(!seen[usize::from(a)], "angle {a} twice");
        seen[usize::from(a)] = true;
    }
}
