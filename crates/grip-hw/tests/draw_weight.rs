//! The draw-weight unit against `grip_model::sampling::draw_weight`: rust-hdl simulation and the
//! emitted Verilog in Verilator and Icarus on the same clock-by-clock streams (busy and valid every
//! clock, index and draw weight of every push); lint and a Yosys estimate.

use grip_hw::cosim::{draw, Sim};
use grip_hw::testkit::{assert_named_and_lint_clean, tier, work_dir};
use std::path::Path;

fn tmp(name: &str) -> std::path::PathBuf {
    work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), name)
}

#[test]
fn rust_hdl_simulation_matches_the_model() {
    let cases = draw::cases(300, 1);
    let out = draw::run(&cases, Sim::RustHdl, &tmp("draw_rust_hdl")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn emitted_verilog_matches_the_model_in_verilator() {
    let cases = draw::cases(tier(5_000, 25_000), 2);
    let out = draw::run(&cases, Sim::Verilator, &tmp("draw_verilator")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn emitted_verilog_matches_the_model_in_icarus() {
    let cases = draw::cases(200, 3);
    let out = draw::run(&cases, Sim::Icarus, &tmp("draw_icarus")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn emitted_verilog_is_lint_clean_and_named_for_vivado() {
    assert_named_and_lint_clean(&tmp("draw_lint"), draw::TOP, &draw::verilog());
}

/// Full tier (`scripts/test.sh --full`): the Yosys resource estimate.
#[cfg(feature = "full-tier")]
mod full_tier {
    use super::*;
    use grip_hw::testkit::{write_rtl, yosys_stat};

    #[test]
    fn emitted_verilog_synthesises_for_ultrascale_plus() {
        let dir = tmp("draw_yosys");
        let rtl = write_rtl(&dir, draw::TOP, &draw::verilog());
        let stat = yosys_stat(&dir, &rtl, draw::TOP);
        // the gap times the sharpness is the unit's only multiplier; no memory
        assert_eq!(stat.count("DSP48E2"), 1, "{}", stat.0);
        assert_eq!(stat.count("RAMB"), 0, "{}", stat.0);
    }
}
