//! The vertex unit's camera-point stage against `grip_model::raster::camera_point`, one vertex
//! per clock: rust-hdl simulation and the emitted Verilog in Verilator and Icarus on the same
//! vertices, every bit of every camera point and the latency; lint and a Yosys estimate.

use grip_hw::blocks::vertex_unit::camera_point::CameraPoint;

grip_hw::cosim_tests!(
    CameraPoint,
    rust_hdl: 3_000,
    verilator: (50_000, 200_000),
    icarus: 500,
    corrupted: 20,
    synth: |stat| {
        // one DSP48E2 per entry of R
        assert_eq!(stat.count("DSP48E2"), 9, "{}", stat.0);
        assert_eq!(stat.count("RAMB"), 0, "{}", stat.0);
    },
);
