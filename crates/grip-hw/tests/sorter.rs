//! The sorter against `grip_model::sampling::sort_order` (weight descending, ties by index):
//! rust-hdl simulation and the emitted Verilog in Verilator and Icarus, every rank's index and
//! weight and the exact cycle count; out-of-range M; lint and a Yosys estimate.

use grip_hw::cosim::{sort, Sim};
use grip_hw::sampling::sorter::sort_cycles;
use grip_hw::sim::cycle;
use grip_hw::testkit::{assert_named_and_lint_clean, tier, work_dir};
use rust_hdl::prelude::*;
use std::path::{Path, PathBuf};

fn tmp(name: &str) -> PathBuf {
    work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), name)
}

#[test]
fn rust_hdl_simulation_matches_the_model() {
    let cases = sort::cases(16, 1);
    let out = sort::run(&cases, Sim::RustHdl, &tmp("sort_rust_hdl")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn ties_keep_index_order() {
    // the model's order on equal weights is by index; the edge cases must contain such ties
    let k = &sort::cases(4, 1)[3];
    let want = k.expected();
    assert!(want.windows(2).all(|p| p[0].0 < p[1].0));
}

#[test]
fn zero_samples_finish_at_once_and_nothing_hangs() {
    let mut uut = sort::circuit();
    uut.samples.next = 0u64.to_bits();
    uut.start.next = true;
    cycle(&mut uut, |u| &mut u.clock);
    uut.start.next = false;
    cycle(&mut uut, |u| &mut u.clock);
    assert!(uut.done.val());
    // M above the capacity sorts the whole buffer and stops
    uut.samples.next = 2047u64.to_bits();
    uut.start.next = true;
    cycle(&mut uut, |u| &mut u.clock);
    uut.start.next = false;
    let mut clocks = 1;
    while !uut.done.val() && clocks < 3 * sort_cycles(1024) {
        cycle(&mut uut, |u| &mut u.clock);
        clocks += 1;
    }
    assert_eq!(clocks, sort_cycles(1024));
}

#[test]
fn emitted_verilog_matches_the_model_in_verilator() {
    let cases = sort::cases(tier(200, 1_000), 2);
    let out = sort::run(&cases, Sim::Verilator, &tmp("sort_verilator")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
    let want: u64 = cases.iter().map(|k| sort_cycles(k.weights.len())).sum();
    assert_eq!(out.cycles, want);
}

#[test]
fn emitted_verilog_matches_the_model_in_icarus() {
    let cases = sort::cases(6, 3);
    let out = sort::run(&cases, Sim::Icarus, &tmp("sort_icarus")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn emitted_verilog_is_lint_clean_and_named_for_vivado() {
    assert_named_and_lint_clean(&tmp("sort_lint"), sort::TOP, &sort::verilog());
}

/// Full tier (`scripts/test.sh --full`): the Yosys resource estimate.
#[cfg(feature = "full-tier")]
mod full_tier {
    use super::*;
    use grip_hw::testkit::{write_rtl, yosys_stat};

    #[test]
    fn emitted_verilog_synthesises_for_ultrascale_plus() {
        let dir = tmp("sort_yosys");
        let rtl = write_rtl(&dir, sort::TOP, &sort::verilog());
        let stat = yosys_stat(&dir, &rtl, sort::TOP);
        // the weight RAM and both 1024-entry buffers are block RAM (the histograms may be LUT RAM);
        // no multiplier
        assert!(stat.count("RAMB") >= 3, "{}", stat.0);
        assert_eq!(stat.count("DSP48E2"), 0, "{}", stat.0);
    }
}
