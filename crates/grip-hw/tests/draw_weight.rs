//! The draw-weight unit against `grip_model::blocks::draw_weight`: rust-hdl simulation and the
//! emitted Verilog in Verilator and Icarus on the same clock-by-clock streams (busy and valid every
//! clock, index and draw weight of every push); lint and a Yosys estimate.

use grip_hw::blocks::draw_weight::DrawWeight;

grip_hw::cosim_tests!(
    DrawWeight,
    rust_hdl: 300,
    verilator: (5_000, 25_000),
    icarus: 200,
    corrupted: 12,
    synth: |stat| {
        // the gap times the sharpness is the unit's only multiplier; no memory
        assert_eq!(stat.count("DSP48E2"), 1, "{}", stat.0);
        assert_eq!(stat.count("RAMB"), 0, "{}", stat.0);
    },
);
