//! The sampler's random stream: rust-hdl simulation and the emitted Verilog (Verilator and Icarus)
//! against `grip_model::rng::Xorshift32`, every bit of the state and of every deviate.

use grip_hw::blocks::gaussian_rng::{sign_extend_20, GaussianRng, LATENCY};
use grip_hw::emit::verilog_named;
use grip_hw::sim::cycle;
use grip_hw::verify::testkit::{
    assert_bench_catches_a_flipped_bit, icarus_bench, lint, quoted, verilator_bench, work_dir,
};
use grip_model::rng::Xorshift32;
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;
use std::path::{Path, PathBuf};

/// Random non-zero seeds plus the edge cases 1 and all ones.
fn seeds(n: usize) -> Vec<u32> {
    let mut r = SplitMix64::new(2026);
    let mut v = vec![1, u32::MAX];
    while v.len() < n {
        let s = r.next_u64() as u32;
        if s != 0 {
            v.push(s);
        }
    }
    v
}

/// The model's expected outputs after each clock of a case: `steps` clocks with `step` high,
/// then `LATENCY - 1` with it low. The state follows each step at once; the deviate of step k
/// shows `LATENCY - 1` clocks after the clock that took it (`None` before the first).
fn expected(seed: u32, steps: usize) -> Vec<(u32, Option<i32>)> {
    let mut x = Xorshift32(seed);
    let mut states = Vec::new();
    let mut deviates = Vec::new();
    for _ in 0..steps {
        deviates.push(x.gaussian_q16());
        states.push(x.0);
    }
    (0..steps + LATENCY - 1)
        .map(|k| {
            let state = states[k.min(steps - 1)];
            let g = (k + 1 >= LATENCY).then(|| deviates[k + 1 - LATENCY]);
            (state, g)
        })
        .collect()
}

#[test]
fn rust_hdl_simulation_matches_the_model() {
    let mut uut = GaussianRng::default();
    uut.connect_all();
    check_all(&uut).unwrap();
    for seed in seeds(40) {
        uut.seed.next = seed.to_bits();
        uut.load.next = true;
        uut.step.next = false;
        cycle(&mut uut, |u| &mut u.clock);
        assert_eq!(uut.state.val().to_u64() as u32, seed);
        uut.load.next = false;
        let steps = 50;
        for (k, (state, g)) in expected(seed, steps).into_iter().enumerate() {
            uut.step.next = k < steps;
            cycle(&mut uut, |u| &mut u.clock);
            assert_eq!(
                uut.state.val().to_u64() as u32,
                state,
                "seed {seed:#x} clock {k}: state"
            );
            if let Some(g) = g {
                assert_eq!(
                    sign_extend_20(uut.gauss.val().to_u64()),
                    g,
                    "seed {seed:#x} clock {k}: deviate"
                );
            }
        }
    }
}

#[test]
fn holding_step_low_keeps_the_state() {
    let mut uut = GaussianRng::default();
    uut.connect_all();
    uut.seed.next = 12345u32.to_bits();
    uut.load.next = true;
    cycle(&mut uut, |u| &mut u.clock);
    uut.load.next = false;
    uut.step.next = false;
    for _ in 0..5 {
        cycle(&mut uut, |u| &mut u.clock);
        assert_eq!(uut.state.val().to_u64(), 12345);
    }
}

/// Emit the block and the vectors of `cases` seeds x `steps` steps into `dir`.
fn emit_with_vectors(dir: &Path, cases: usize, steps: usize) -> (PathBuf, PathBuf) {
    let mut uut = GaussianRng::default();
    uut.connect_all();
    let v = verilog_named(&uut, "grip_gaussian_rng");
    let rtl = dir.join("grip_gaussian_rng.v");
    std::fs::write(&rtl, &v).unwrap();
    let mut hex = String::new();
    for seed in seeds(cases) {
        hex += &format!("{:016x}\n", u64::from(seed));
        for (state, g) in expected(seed, steps) {
            // bit 20: the deviate is checked at this clock
            let low = g.map_or(0, |g| (1 << 20) | (g as u32 as u64 & 0xF_FFFF));
            hex += &format!("{:016x}\n", (u64::from(state) << 32) | low);
        }
    }
    let vec = dir.join("vectors.hex");
    std::fs::write(&vec, hex).unwrap();
    (rtl, vec)
}

#[test]
fn emitted_verilog_matches_the_model_in_verilator() {
    let dir = work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), "gaussian_verilator");
    let (cases, steps) = (200, 100);
    let (rtl, vec) = emit_with_vectors(&dir, cases, steps);
    let params = [
        ("CASES", cases.to_string()),
        ("STEPS", steps.to_string()),
        ("CLOCKS", (steps + LATENCY - 1).to_string()),
        ("VECTORS", quoted(&vec)),
    ];
    let out = verilator_bench(&dir, "tb_gaussian_rng", &rtl, &params);
    assert!(
        out.contains(&format!("bit-exact: {cases}/{cases}")),
        "{out}"
    );
}

#[test]
fn emitted_verilog_matches_the_model_in_icarus() {
    let dir = work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), "gaussian_icarus");
    let (cases, steps) = (20, 30);
    let (rtl, vec) = emit_with_vectors(&dir, cases, steps);
    let params = [
        ("CASES", cases.to_string()),
        ("STEPS", steps.to_string()),
        ("CLOCKS", (steps + LATENCY - 1).to_string()),
        ("VECTORS", quoted(&vec)),
    ];
    let out = icarus_bench(&dir, "tb_gaussian_rng", &rtl, &params);
    assert!(
        out.contains(&format!("bit-exact: {cases}/{cases}")),
        "{out}"
    );
}

#[test]
fn emitted_verilog_is_lint_clean_and_named_for_vivado() {
    let dir = work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), "gaussian_lint");
    let (rtl, _) = emit_with_vectors(&dir, 1, 1);
    let text = std::fs::read_to_string(&rtl).unwrap();
    for line in text
        .lines()
        .filter(|l| l.trim_start().starts_with("module "))
    {
        assert!(!line.contains('$'), "module name with $: {line}");
        assert!(line.contains("grip_gaussian_rng"), "{line}");
    }
    // the waivers, each explained, are in testbench/lint/grip_gaussian_rng.vlt
    let out = lint(&rtl, "grip_gaussian_rng", Some("grip_gaussian_rng.vlt"));
    assert!(!out.contains("%Warning"), "{out}");
}

/// Full tier (`scripts/test.sh --full`): the Yosys resource estimate.
#[cfg(feature = "full-tier")]
mod full_tier {
    use super::*;
    use grip_hw::verify::testkit::yosys_stat;

    #[test]
    fn emitted_verilog_synthesises_for_ultrascale_plus() {
        let dir = work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), "gaussian_yosys");
        let (rtl, _) = emit_with_vectors(&dir, 1, 1);
        let stat = yosys_stat(&dir, &rtl, "grip_gaussian_rng");
        // the multiply by sqrt(3) is one DSP, not an adder tree; the estimate itself is a report
        assert_eq!(stat.count("DSP48E2"), 1, "{}", stat.0);
    }
}

/// The bench can fail: the last expected state of case 10 of 20, one bit flipped in the vectors,
/// is reported at its case.
#[test]
fn the_bench_reports_a_flipped_expected_bit() {
    let dir = work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), "gauss_corrupt");
    let (cases, steps) = (20, 10);
    let clocks = steps + LATENCY - 1;
    let (rtl, vec) = emit_with_vectors(&dir, cases, steps);
    let params = [
        ("CASES", cases.to_string()),
        ("STEPS", steps.to_string()),
        ("CLOCKS", clocks.to_string()),
        ("VECTORS", quoted(&vec)),
    ];
    // case c: a seed word, then one word per clock, the state in bits 63..32
    let line = 10 * (clocks + 1) + clocks;
    assert_bench_catches_a_flipped_bit(&dir, "tb_gaussian_rng", &rtl, &params, (line, 32), 10);
}
