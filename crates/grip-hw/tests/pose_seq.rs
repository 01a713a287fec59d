//! The sequential pose-to-rotation unit (the raster core's) against
//! `grip_model::pose::rotation_q16`: all nine entries and the exact latency, in rust-hdl and in the
//! emitted Verilog under Verilator and Icarus; lint and a Yosys estimate.

use grip_hw::cosim::{pose, Sim};
use grip_hw::testkit::{lint, work_dir, yosys_stat};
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
        &pose::cases(20_000, 2),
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
    let dir = tmp("pose_seq_lint");
    let rtl = dir.join("grip_pose_rotation.v");
    std::fs::write(&rtl, pose::verilog()).unwrap();
    let text = std::fs::read_to_string(&rtl).unwrap();
    for line in text
        .lines()
        .filter(|l| l.trim_start().starts_with("module "))
    {
        assert!(
            !line.contains('$') && line.contains("grip_pose_rotation"),
            "{line}"
        );
    }
    let out = lint(&rtl, "grip_pose_rotation", Some("grip_pose_rotation.vlt"));
    assert!(!out.contains("%Warning"), "{out}");
}

#[test]
fn emitted_verilog_synthesises_for_ultrascale_plus() {
    let dir = tmp("pose_seq_yosys");
    let rtl = dir.join("grip_pose_rotation.v");
    std::fs::write(&rtl, pose::verilog()).unwrap();
    let stat = yosys_stat(&dir, &rtl, "grip_pose_rotation");
    // one multiplier used in turn; one sine/cosine unit's two table copies
    assert_eq!(stat.count("DSP48E2"), 1, "{}", stat.0);
}
