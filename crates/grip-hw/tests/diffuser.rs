//! The diffuser against `grip_model::sampling::diffuse_q` and the model's six Gaussian streams:
//! rust-hdl simulation and the emitted Verilog in Verilator and Icarus, every word of every child
//! pose, the child count and the exact latency; lint and a Yosys estimate.

use grip_hw::blocks::diffuser::cosim;
use grip_hw::blocks::diffuser::Diffuser;

#[test]
fn edge_cases_saturate_and_wrap() {
    // case 2 has the largest sigma and translations at and beyond +-60 m: some children must
    // sit exactly on the limit, or the saturation was never exercised
    let cases = cosim::cases(3, 1);
    let lim = grip_hw::blocks::diffuser::T_LIMIT as i32;
    let kids = cases[2].expected();
    assert!(kids.iter().flat_map(|p| p.t).any(|t| t == lim));
    assert!(kids.iter().flat_map(|p| p.t).any(|t| t == -lim));
}

grip_hw::cosim_tests!(
    Diffuser,
    rust_hdl: 12,
    verilator: (60, 300),
    icarus: 4,
    corrupted: 4,
    synth: |stat| {
        // two DSPs per DoF (its stream's sqrt(3) scale, its sigma); the two banks of six words in
        // block RAM, not in LUTs
        assert_eq!(stat.count("DSP48E2"), 12, "{}", stat.0);
        assert!(stat.count("RAMB") >= 6, "{}", stat.0);
        assert_eq!(stat.count("RAM64"), 0, "{}", stat.0);
    },
);
