//! The weight unit against `grip_model::likelihood::weight_q16`: rust-hdl simulation and the
//! emitted Verilog in Verilator and Icarus on the same cases, every bit of every weight and the
//! exact latency; lint and a Yosys estimate.

use grip_hw::blocks::weight_unit::WeightUnit;

grip_hw::cosim_tests!(
    WeightUnit,
    rust_hdl: 3_000,
    verilator: (20_000, 100_000),
    icarus: 300,
    corrupted: 12,
    synth: |stat| {
        // the three products are the unit's only multipliers
        assert_eq!(stat.count("DSP48E2"), 3, "{}", stat.0);
        assert_eq!(stat.count("RAMB"), 0, "{}", stat.0);
    },
);
