//! The fragment depth divider leaf: rust-hdl simulation and the emitted Verilog (Verilator,
//! Icarus) against the model's depth, on the saturation boundary, the clamp to 1, the extreme
//! operands and random ones in and out of the range a triangle produces.

use grip_hw::blocks::depth_divider::{depth, DepthDivider, LATENCY, S_BITS};
use grip_hw::emit::verilog_named;
use grip_hw::sim::cycle;
use grip_hw::verify::testkit::{
    assert_bench_catches_a_flipped_bit, icarus_bench, lint, quoted, verilator_bench, work_dir,
    yosys_stat, FULL_TIER,
};
use grip_model::fixed::{DEPTH_MAX, DEPTH_SHIFT};
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;
use std::path::{Path, PathBuf};

const D_MAX: u64 = (1 << 34) - 1;
const S_MAX: u64 = (1 << S_BITS) - 1;

/// One input: d, s, in_valid, tag.
type Input = (u64, u64, bool, u64);

/// The D that puts num = D 2^30 + S/2 nearest below q S (the quotient's boundary at q).
fn d_for_quotient(q: u64, s: u64) -> u64 {
    let target = u128::from(q) * u128::from(s);
    let half = u128::from(s >> 1);
    (target.saturating_sub(half) >> 30).min(u128::from(D_MAX)) as u64
}

fn inputs(n: usize) -> Vec<Input> {
    let mut r = SplitMix64::new(29);
    let mut v: Vec<(u64, u64)> = vec![
        (0, 0),
        (D_MAX, 0),
        (0, 1),
        (1, 1),
        (0, S_MAX),
        (D_MAX, S_MAX),
        (D_MAX, 1),
        (1, S_MAX),
        ((1 << 33) - 1, (1 << 57) - 1),
    ];
    // around the saturation boundary (q = 65535 / 65536), the clamp (q = 0, 1, 2) and in between
    for q in [
        0u64, 1, 2, 3, 255, 256, 32_768, 65_534, 65_535, 65_536, 65_537,
    ] {
        for _ in 0..6 {
            let s = (r.next_u64() >> (r.next_u64() % 60)).clamp(1, S_MAX);
            let d = d_for_quotient(q, s);
            for dd in [d.saturating_sub(1), d, d + 1, d + 2] {
                v.push((dd.min(D_MAX), s));
            }
        }
    }
    while v.len() < n {
        let k = v.len() % 3;
        v.push(match k {
            // the range a triangle produces: D < 2^33, 0 < S < 2^57, log-uniform S
            0 => (
                r.next_u64() % (1 << 33),
                ((r.next_u64() >> 7) >> (r.next_u64() % 50)).max(1),
            ),
            // quotients spread over the 16 bits
            1 => {
                let s = ((r.next_u64() >> 7) >> (r.next_u64() % 40)).max(1);
                (d_for_quotient(r.next_u64() % 70_000, s), s)
            }
            // any operands
            _ => (r.next_u64() & D_MAX, r.next_u64() & S_MAX),
        });
    }
    v.truncate(n);
    v.into_iter()
        .map(|(d, s)| {
            (
                d,
                s,
                !r.next_u64().is_multiple_of(4),
                r.next_u64() & 0xf_ffff,
            )
        })
        .collect()
}

#[test]
fn the_leaf_function_is_the_models_depth_in_range() {
    // TriangleSetup::depth_from_s's formula is the definition; the leaf equals it where
    // triangles live (D < 2^33, 0 < S < 2^57)
    let ins = inputs(20_000);
    let in_range: Vec<_> = ins
        .iter()
        .filter(|i| i.1 > 0 && i.1 < 1 << 57 && i.0 < 1 << 33)
        .collect();
    assert!(in_range.len() > 10_000);
    for &&(d, s, _, _) in &in_range {
        let model = (((d << DEPTH_SHIFT) + (s >> 1)) / s).clamp(1, u64::from(DEPTH_MAX));
        assert_eq!(depth(d, s), model, "d {d} s {s}");
    }
}

/// The `out_tag` with each input's output: the tag of the last valid input up to it (0 before).
fn held_tags(ins: &[Input]) -> Vec<u64> {
    ins.iter()
        .scan(0, |held, &(_, _, valid, tag)| {
            if valid {
                *held = tag;
            }
            Some(*held)
        })
        .collect()
}

#[test]
fn rust_hdl_simulation_gives_each_depth_after_the_latency() {
    let mut uut = DepthDivider::default();
    uut.connect_all();
    check_all(&uut).unwrap();
    let ins = inputs(600);
    let tags = held_tags(&ins);
    for k in 0..ins.len() + LATENCY - 1 {
        if let Some(&(d, s, valid, tag)) = ins.get(k) {
            uut.d.next = d.to_bits();
            uut.s.next = s.to_bits();
            uut.in_valid.next = valid;
            uut.tag.next = tag.to_bits();
        } else {
            uut.in_valid.next = false;
        }
        cycle(&mut uut, |u| &mut u.clock);
        if k + 1 >= LATENCY {
            let (d, s, valid, _) = ins[k + 1 - LATENCY];
            assert_eq!(uut.out_valid.val(), valid);
            assert_eq!(uut.out_tag.val().to_u64(), tags[k + 1 - LATENCY]);
            assert_eq!(uut.depth.val().to_u64(), depth(d, s), "d {d} s {s}");
        }
    }
}

fn emit(dir: &Path, n: usize) -> (PathBuf, PathBuf) {
    let mut uut = DepthDivider::default();
    uut.connect_all();
    let rtl = dir.join("grip_depth_divider.v");
    std::fs::write(&rtl, verilog_named(&uut, "grip_depth_divider")).unwrap();
    let ins = inputs(n);
    let hex: String = ins
        .iter()
        .zip(held_tags(&ins))
        .map(|(&(d, s, valid, tag), out_tag)| {
            let vt = (u64::from(valid) << 20) | tag;
            let want = (((u64::from(valid) << 20) | out_tag) << 16) | depth(d, s);
            format!("{d:016x}\n{s:016x}\n{vt:016x}\n{want:016x}\n")
        })
        .collect();
    let vec = dir.join("vectors.hex");
    std::fs::write(&vec, hex).unwrap();
    (rtl, vec)
}

fn bench_params(n: usize, vec: &Path) -> [(&'static str, String); 3] {
    [
        ("N", n.to_string()),
        ("LATENCY", LATENCY.to_string()),
        ("VECTORS", quoted(vec)),
    ]
}

#[test]
fn emitted_verilog_gives_every_depth_in_verilator_and_icarus() {
    let tmp = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let n = 100_000;
    let dir = work_dir(tmp, "depth_divider_verilator");
    let (rtl, vec) = emit(&dir, n);
    let out = verilator_bench(&dir, "tb_depth_divider", &rtl, &bench_params(n, &vec));
    assert!(out.contains(&format!("bit-exact: {n}/{n}")), "{out}");

    let n = 2_000;
    let dir = work_dir(tmp, "depth_divider_icarus");
    let (rtl, vec) = emit(&dir, n);
    let out = icarus_bench(&dir, "tb_depth_divider", &rtl, &bench_params(n, &vec));
    assert!(out.contains(&format!("bit-exact: {n}/{n}")), "{out}");
}

#[test]
fn emitted_verilog_lints_clean_and_maps_to_logic_only() {
    let dir = work_dir(
        Path::new(env!("CARGO_TARGET_TMPDIR")),
        "depth_divider_yosys",
    );
    let (rtl, _) = emit(&dir, 1);
    let out = lint(&rtl, "grip_depth_divider", Some("grip_depth_divider.vlt"));
    assert!(!out.contains("%Warning"), "{out}");
    // the Yosys estimate belongs to the full tier
    if FULL_TIER {
        let stat = yosys_stat(&dir, &rtl, "grip_depth_divider");
        assert_eq!(stat.count("DSP48E2"), 0, "{}", stat.0);
        assert_eq!(stat.count("RAMB"), 0, "{}", stat.0);
    }
}

/// The bench can fail: the depth of input 10, one bit flipped in the vectors, is reported at its case.
#[test]
fn the_bench_reports_a_flipped_expected_bit() {
    let dir = work_dir(
        Path::new(env!("CARGO_TARGET_TMPDIR")),
        "depth_divider_corrupt",
    );
    let (rtl, vec) = emit(&dir, 20);
    let params = bench_params(20, &vec);
    assert_bench_catches_a_flipped_bit(
        &dir,
        "tb_depth_divider",
        &rtl,
        &params,
        (4 * 10 + 3, 0),
        10,
    );
}
