//! The vertex reciprocal leaf: its steps against `floor(2^38 / Z)` over the near/far range, and
//! the emitted Verilog (Verilator, Icarus) against the steps on every kind of input, in range and
//! outside it (where the vertex is culled but the two descriptions still agree bit for bit).

use grip_hw::blocks::vertex_unit::reciprocal::{reciprocal_steps, Reciprocal, LATENCY};
use grip_hw::emit::verilog_named;
use grip_hw::verify::testkit::{
    assert_bench_catches_a_flipped_bit, icarus_bench, lint, quoted, verilator_bench, work_dir,
};
use grip_model::fixed::{Z_FAR_L, Z_NEAR_L};
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;
use std::path::{Path, PathBuf};

fn inputs(n: usize) -> Vec<u64> {
    let (lo, hi) = (Z_NEAR_L as u64, Z_FAR_L as u64);
    let mut v = vec![
        0,
        1,
        2,
        (1 << 13) - 1,
        1 << 13,
        (1 << 13) + 1,
        lo - 1,
        lo,
        lo + 1,
    ];
    v.extend([hi - 1, hi, hi + 1, (1 << 24) - 1, 1 << 24, (1 << 25) - 1]);
    let mut r = SplitMix64::new(41);
    while v.len() < n {
        v.push(match v.len() % 4 {
            // log-uniform over the range, and uniform over it
            0 => (lo + r.next_u64() % (hi - lo)) >> (r.next_u64() % 10),
            1 | 2 => lo + r.next_u64() % (hi - lo),
            // any 25-bit word
            _ => r.next_u64() & ((1 << 25) - 1),
        });
    }
    v.truncate(n);
    v
}

#[test]
fn the_steps_are_the_exact_reciprocal_over_the_near_far_range() {
    let (lo, hi) = (Z_NEAR_L as u64, Z_FAR_L as u64);
    assert!(
        lo >= 1 << 14 && hi <= 1 << 24,
        "the range the steps are exact on"
    );
    for z in inputs(200_000).into_iter().filter(|z| (lo..hi).contains(z)) {
        assert_eq!(reciprocal_steps(z), (1u64 << 38) / z, "z {z}");
    }
}

fn emit(dir: &Path, n: usize) -> (PathBuf, PathBuf) {
    let mut uut = Reciprocal::default();
    uut.connect_all();
    let rtl = dir.join("grip_reciprocal.v");
    std::fs::write(&rtl, verilog_named(&uut, "grip_reciprocal")).unwrap();
    let hex: String = inputs(n)
        .iter()
        .map(|&z| format!("{z:016x}\n{:016x}\n", reciprocal_steps(z)))
        .collect();
    let vec = dir.join("vectors.hex");
    std::fs::write(&vec, hex).unwrap();
    (rtl, vec)
}

fn params(n: usize, vec: &Path) -> [(&'static str, String); 3] {
    [
        ("N", n.to_string()),
        ("LATENCY", LATENCY.to_string()),
        ("VECTORS", quoted(vec)),
    ]
}

#[test]
fn emitted_verilog_gives_every_reciprocal_in_verilator_and_icarus() {
    let tmp = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let n = 100_000;
    let dir = work_dir(tmp, "reciprocal_verilator");
    let (rtl, vec) = emit(&dir, n);
    let out = verilator_bench(&dir, "tb_reciprocal", &rtl, &params(n, &vec));
    assert!(out.contains(&format!("bit-exact: {n}/{n}")), "{out}");

    let n = 2_000;
    let dir = work_dir(tmp, "reciprocal_icarus");
    let (rtl, vec) = emit(&dir, n);
    let out = icarus_bench(&dir, "tb_reciprocal", &rtl, &params(n, &vec));
    assert!(out.contains(&format!("bit-exact: {n}/{n}")), "{out}");
}

#[test]
fn emitted_verilog_lints_clean() {
    let dir = work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), "reciprocal_lint");
    let (rtl, _) = emit(&dir, 1);
    let out = lint(&rtl, "grip_reciprocal", Some("grip_reciprocal.vlt"));
    assert!(!out.contains("%Warning"), "{out}");
}

/// The bench can fail: the reciprocal of input 10, one bit flipped in the vectors, is reported at its case.
#[test]
fn the_bench_reports_a_flipped_expected_bit() {
    let dir = work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), "reciprocal_corrupt");
    let (rtl, vec) = emit(&dir, 20);
    let params = params(20, &vec);
    assert_bench_catches_a_flipped_bit(&dir, "tb_reciprocal", &rtl, &params, (2 * 10 + 1, 0), 10);
}
