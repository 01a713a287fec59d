//! The diffuser against `grip_model::sampling::diffuse_q` and the model's six Gaussian streams:
//! rust-hdl simulation and the emitted Verilog in Verilator and Icarus, every word of every child
//! pose, the child count and the exact latency; lint and a Yosys estimate.

use grip_hw::cosim::{diffuse, Sim};
use grip_hw::testkit::{assert_named_and_lint_clean, tier, work_dir};
use std::path::{Path, PathBuf};

fn tmp(name: &str) -> PathBuf {
    work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), name)
}

#[test]
fn rust_hdl_simulation_matches_the_model() {
    let cases = diffuse::cases(12, 1);
    let out = diffuse::run(&cases, Sim::RustHdl, &tmp("diffuse_rust_hdl")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn edge_cases_saturate_and_wrap() {
    // case 2 has the largest sigma and translations at and beyond +-60 m: some children must
    // sit exactly on the limit, or the saturation was never exercised
    let cases = diffuse::cases(3, 1);
    let lim = grip_hw::sampling::diffuser::T_LIMIT as i32;
    let kids = cases[2].expected();
    assert!(kids.iter().flat_map(|p| p.t).any(|t| t == lim));
    assert!(kids.iter().flat_map(|p| p.t).any(|t| t == -lim));
}

#[test]
fn emitted_verilog_matches_the_model_in_verilator() {
    let cases = diffuse::cases(tier(60, 300), 2);
    let out = diffuse::run(&cases, Sim::Verilator, &tmp("diffuse_verilator")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
    let slots: usize = cases.iter().map(|k| k.parents.len()).sum();
    let lat = grip_hw::sampling::diffuser::LATENCY;
    assert_eq!(out.cycles as usize, slots + cases.len() * lat);
}

#[test]
fn emitted_verilog_matches_the_model_in_icarus() {
    let cases = diffuse::cases(4, 3);
    let out = diffuse::run(&cases, Sim::Icarus, &tmp("diffuse_icarus")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn emitted_verilog_is_lint_clean_and_named_for_vivado() {
    assert_named_and_lint_clean(&tmp("diffuse_lint"), diffuse::TOP, &diffuse::verilog());
}

/// Full tier (`scripts/test.sh --full`): the Yosys resource estimate.
#[cfg(feature = "full-tier")]
mod full_tier {
    use super::*;
    use grip_hw::testkit::{write_rtl, yosys_stat};

    #[test]
    fn emitted_verilog_synthesises_for_ultrascale_plus() {
        let dir = tmp("diffuse_yosys");
        let rtl = write_rtl(&dir, diffuse::TOP, &diffuse::verilog());
        let stat = yosys_stat(&dir, &rtl, diffuse::TOP);
        // two DSPs per DoF (its stream's sqrt(3) scale, its sigma); the two banks of six words in
        // block RAM, not in LUTs
        assert_eq!(stat.count("DSP48E2"), 12, "{}", stat.0);
        assert!(stat.count("RAMB") >= 6, "{}", stat.0);
        assert_eq!(stat.count("RAM64"), 0, "{}", stat.0);
    }
}
