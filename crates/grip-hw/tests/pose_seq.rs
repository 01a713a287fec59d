//! The sequential pose-to-rotation unit (the raster core's) against
//! `grip_model::pose::rotation_q16`: all nine entries and the exact latency, in rust-hdl and in the
//! emitted Verilog under Verilator and Icarus; lint and a Yosys estimate.

use grip_hw::cosim::{pose, Sim};
use grip_hw::testkit::{assert_named_and_lint_clean, tier, work_dir};
use std::path::{Path, PathBuf};

fn tmp(name: &str) -> PathBuf {
    work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), name)
}

#[test]
fn rust_hdl_simulation_matches_the_model() {
    let out = pose::run(
        &pose::cases(400, 1),
        Sim::RustHdl,
        &tmp("pose_seq_rust_hdl"),
    )
    .unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn emitted_verilog_matches_the_model_in_verilator() {
    let out = pose::run(
        &pose::cases(tier(20_000, 100_000), 2),
        Sim::Verilator,
        &tmp("pose_seq_verilator"),
    )
    .unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn emitted_verilog_matches_the_model_in_icarus() {
    let out = pose::run(&pose::cases(200, 3), Sim::Icarus, &tmp("pose_seq_icarus")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn emitted_verilog_is_lint_clean_and_named_for_vivado() {
    assert_named_and_lint_clean(&tmp("pose_seq_lint"), pose::TOP, &pose::verilog());
}

/// Full tier (`scripts/test.sh --full`): the Yosys resource estimate.
#[cfg(feature = "full-tier")]
mod full_tier {
    use super::*;
    use grip_hw::testkit::{write_rtl, yosys_stat};

    #[test]
    fn emitted_verilog_synthesises_for_ultrascale_plus() {
        let dir = tmp("pose_seq_yosys");
        let rtl = write_rtl(&dir, pose::TOP, &pose::verilog());
        let stat = yosys_stat(&dir, &rtl, pose::TOP);
        // one multiplier used in turn; one sine/cosine unit's two table copies
        assert_eq!(stat.count("DSP48E2"), 1, "{}", stat.0);
    }
}
