//! The 27 x 18 DSP multiplier leaf: rust-hdl simulation (partial products summed, see
//! `shift_add_product`) against exact i128 products, and the emitted Verilog (Verilator, Icarus)
//! against exact products, including the extreme operands.

use grip_hw::emit::verilog_named;
use grip_hw::prim::dsp_mul::{sext, wrap, DspMul27x18, A_BITS, B_BITS, P_BITS};
use grip_hw::sim::cycle;
use grip_hw::verify::testkit::{
    assert_bench_catches_a_flipped_bit, icarus_bench, lint, quoted, verilator_bench, work_dir,
    yosys_stat, FULL_TIER,
};
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;
use std::path::{Path, PathBuf};

fn operands(n: usize) -> Vec<(i64, i64)> {
    let (amin, amax) = (-(1i64 << 26), (1i64 << 26) - 1);
    let (bmin, bmax) = (-(1i64 << 17), (1i64 << 17) - 1);
    let mut v = vec![
        (amin, bmin),
        (amin, bmax),
        (amax, bmin),
        (amax, bmax),
        (0, bmin),
        (-1, -1),
        (amin, 0),
        (1, -1),
    ];
    let mut r = SplitMix64::new(5);
    while v.len() < n {
        v.push((sext(r.next_u64(), A_BITS), sext(r.next_u64(), B_BITS)));
    }
    v
}

#[test]
fn rust_hdl_simulation_gives_exact_products_after_two_clocks() {
    let mut uut = DspMul27x18::default();
    uut.connect_all();
    check_all(&uut).unwrap();
    let ops = operands(500);
    for k in 0..ops.len() + 2 {
        if k < ops.len() {
            uut.a.next = wrap(ops[k].0, A_BITS).to_bits();
            uut.b.next = wrap(ops[k].1, B_BITS).to_bits();
        }
        cycle(&mut uut, |u| &mut u.clock);
        if k >= 1 && k - 1 < ops.len() {
            let (a, b) = ops[k - 1];
            // the exact product, 128 bits wide (the leaf sums partial products)
            let exact = i128::from(a) * i128::from(b);
            assert_eq!(
                i128::from(sext(uut.p.val().to_u64(), P_BITS)),
                exact,
                "{a} * {b}"
            );
        }
    }
}

fn emit(dir: &Path, n: usize) -> (PathBuf, PathBuf) {
    let mut uut = DspMul27x18::default();
    uut.connect_all();
    let rtl = dir.join("grip_dsp_mul.v");
    std::fs::write(&rtl, verilog_named(&uut, "grip_dsp_mul")).unwrap();
    let hex: String = operands(n)
        .iter()
        .map(|&(a, b)| {
            format!(
                "{:016x}\n{:016x}\n{:016x}\n",
                wrap(a, A_BITS),
                wrap(b, B_BITS),
                wrap(a * b, P_BITS)
            )
        })
        .collect();
    let vec = dir.join("vectors.hex");
    std::fs::write(&vec, hex).unwrap();
    (rtl, vec)
}

#[test]
fn emitted_verilog_gives_exact_products_in_verilator_and_icarus() {
    let tmp = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let n = 2000;
    let dir = work_dir(tmp, "dsp_mul_verilator");
    let (rtl, vec) = emit(&dir, n);
    let out = verilator_bench(
        &dir,
        "tb_dsp_mul",
        &rtl,
        &[("N", n.to_string()), ("VECTORS", quoted(&vec))],
    );
    assert!(out.contains(&format!("bit-exact: {n}/{n}")), "{out}");

    let n = 200;
    let dir = work_dir(tmp, "dsp_mul_icarus");
    let (rtl, vec) = emit(&dir, n);
    let out = icarus_bench(
        &dir,
        "tb_dsp_mul",
        &rtl,
        &[("N", n.to_string()), ("VECTORS", quoted(&vec))],
    );
    assert!(out.contains(&format!("bit-exact: {n}/{n}")), "{out}");
}

#[test]
fn emitted_verilog_lints_clean_and_maps_to_one_dsp48e2() {
    let dir = work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), "dsp_mul_lint");
    let (rtl, _) = emit(&dir, 1);
    let out = lint(&rtl, "grip_dsp_mul", None);
    assert!(!out.contains("%Warning"), "{out}");
    // the Yosys estimate belongs to the full tier
    if FULL_TIER {
        let stat = yosys_stat(&dir, &rtl, "grip_dsp_mul");
        assert_eq!(stat.count("DSP48E2"), 1, "{}", stat.0);
    }
}

/// The bench can fail: the product of pair 10, one bit flipped in the vectors, is reported at its case.
#[test]
fn the_bench_reports_a_flipped_expected_bit() {
    let dir = work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), "dsp_mul_corrupt");
    let (rtl, vec) = emit(&dir, 20);
    let params = [("N", "20".to_string()), ("VECTORS", quoted(&vec))];
    assert_bench_catches_a_flipped_bit(&dir, "tb_dsp_mul", &rtl, &params, (3 * 10 + 2, 0), 10);
}
