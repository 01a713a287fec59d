//! The resampler against `grip_model::sampling::Resampler` and the model's resampling stream:
//! rust-hdl simulation and the emitted Verilog in Verilator and Icarus, every parent of every
//! slot and the exact busy clocks (the model's reads per draw plus the overhead); lint and a
//! Yosys estimate.

use grip_hw::cosim::{resample, Sim};
use grip_hw::testkit::{assert_named_and_lint_clean, tier, work_dir};
use std::path::{Path, PathBuf};

fn tmp(name: &str) -> PathBuf {
    work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), name)
}

#[test]
fn rust_hdl_simulation_matches_the_model() {
    let cases = resample::cases(16, 1);
    let out = resample::run(&cases, Sim::RustHdl, &tmp("resample_rust_hdl")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn edge_cases_do_what_the_model_does() {
    let cases = resample::cases(5, 1);
    // all-zero weights resample uniformly: many distinct parents
    let zero = cases[2].expected();
    let mut distinct = zero.parents.clone();
    distinct.sort_unstable();
    distinct.dedup();
    assert!(
        distinct.len() > zero.parents.len() / 2,
        "{}",
        distinct.len()
    );
    // a single dominant weight takes every slot
    let one = cases[4].expected();
    let m = cases[4].weights.len() as u32;
    assert!(one.parents.iter().all(|&p| p == m - 1));
}

#[test]
fn emitted_verilog_matches_the_model_in_verilator() {
    let cases = resample::cases(tier(200, 1_000), 2);
    let out = resample::run(&cases, Sim::Verilator, &tmp("resample_verilator")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
    let want: u64 = cases.iter().map(|k| k.expected().cycles).sum();
    assert_eq!(out.cycles, want);
}

#[test]
fn emitted_verilog_matches_the_model_in_icarus() {
    let cases = resample::cases(8, 3);
    let out = resample::run(&cases, Sim::Icarus, &tmp("resample_icarus")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn emitted_verilog_is_lint_clean_and_named_for_vivado() {
    assert_named_and_lint_clean(&tmp("resample_lint"), resample::TOP, &resample::verilog());
}

/// Full tier (`scripts/test.sh --full`): the Yosys resource estimate.
#[cfg(feature = "full-tier")]
mod full_tier {
    use super::*;
    use grip_hw::testkit::{write_rtl, yosys_stat};

    #[test]
    fn emitted_verilog_synthesises_for_ultrascale_plus() {
        let dir = tmp("resample_yosys");
        let rtl = write_rtl(&dir, resample::TOP, &resample::verilog());
        let stat = yosys_stat(&dir, &rtl, resample::TOP);
        // the CDF and order RAMs are block RAM; the draw's product is on DSPs
        assert!(stat.count("RAMB") >= 2, "{}", stat.0);
        assert!(stat.count("DSP48E2") >= 1, "{}", stat.0);
    }
}
