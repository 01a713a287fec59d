//! The weight unit against `grip_model::likelihood::weight_q16`: rust-hdl simulation and the
//! emitted Verilog in Verilator and Icarus on the same cases, every bit of every weight and the
//! exact latency; lint and a Yosys estimate.

use grip_hw::cosim::{weight, Sim};
use grip_hw::testkit::{assert_named_and_lint_clean, tier, work_dir};
use std::path::Path;

fn tmp(name: &str) -> std::path::PathBuf {
    work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), name)
}

#[test]
fn rust_hdl_simulation_matches_the_model() {
    let cases = weight::cases(3000, 1);
    let out = weight::run(&cases, Sim::RustHdl, &tmp("weight_rust_hdl")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
    assert_eq!(
        out.cycles,
        3000 * u64::from(grip_hw::sampling::weight_unit::CYCLES)
    );
}

#[test]
fn emitted_verilog_matches_the_model_in_verilator() {
    let cases = weight::cases(tier(20_000, 100_000), 2);
    let out = weight::run(&cases, Sim::Verilator, &tmp("weight_verilator")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
    assert_eq!(
        out.cycles,
        cases.len() as u64 * u64::from(grip_hw::sampling::weight_unit::CYCLES)
    );
}

#[test]
fn emitted_verilog_matches_the_model_in_icarus() {
    let cases = weight::cases(300, 3);
    let out = weight::run(&cases, Sim::Icarus, &tmp("weight_icarus")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn emitted_verilog_is_lint_clean_and_named_for_vivado() {
    assert_named_and_lint_clean(&tmp("weight_lint"), weight::TOP, &weight::verilog());
}

/// Full tier (`scripts/test.sh --full`): the Yosys resource estimate.
#[cfg(feature = "full-tier")]
mod full_tier {
    use super::*;
    use grip_hw::testkit::{write_rtl, yosys_stat};

    #[test]
    fn emitted_verilog_synthesises_for_ultrascale_plus() {
        let dir = tmp("weight_yosys");
        let rtl = write_rtl(&dir, weight::TOP, &weight::verilog());
        let stat = yosys_stat(&dir, &rtl, weight::TOP);
        // the three products are the unit's only multipliers
        assert_eq!(stat.count("DSP48E2"), 3, "{}", stat.0);
        assert_eq!(stat.count("RAMB"), 0, "{}", stat.0);
    }
}
