//! The sequential pose-to-rotation unit (the raster core's) against
//! `grip_model::pose::rotation_q16`: all nine entries and the exact latency, in rust-hdl and in the
//! emitted Verilog under Verilator and Icarus; lint and a Yosys estimate.

use grip_hw::blocks::pose_unit::PoseRotationSeq;

grip_hw::cosim_tests!(
    PoseRotationSeq,
    rust_hdl: 400,
    verilator: (20_000, 100_000),
    icarus: 200,
    corrupted: 12,
    synth: |stat| {
        // one multiplier used in turn; one sine/cosine unit's two table copies
        assert_eq!(stat.count("DSP48E2"), 1, "{}", stat.0);
    },
);
