//! The pose-to-rotation unit against `grip_model::pose::rotation_q16`, all nine entries, one pose
//! per clock: rust-hdl simulation, the emitted Verilog in Verilator and Icarus, lint, Yosys.

use grip_hw::emit::verilog_named;
use grip_hw::prim::dsp_mul::sext;
use grip_hw::raster_core::pose_rot::{PoseRotation, LATENCY};
use grip_hw::sim::cycle;
use grip_hw::testkit::{
    assert_bench_catches_a_flipped_bit, icarus_bench, lint, quoted, verilator_bench, work_dir,
};
use grip_model::pose::rotation_q16;
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;
use std::path::{Path, PathBuf};

/// Random angles plus the quadrant boundaries and the last angles of the turn.
fn poses(n: usize) -> Vec<[u16; 3]> {
    let special = [
        0u16, 1, 2, 16_383, 16_384, 16_385, 32_768, 49_151, 49_152, 65_533, 65_534, 65_535,
    ];
    let mut v: Vec<[u16; 3]> = special
        .iter()
        .map(|&a| [a, special[(a as usize) % 12], 65_535 - a])
        .collect();
    let mut r = SplitMix64::new(77);
    while v.len() < n {
        v.push([
            r.next_u64() as u16,
            r.next_u64() as u16,
            r.next_u64() as u16,
        ]);
    }
    v
}

fn entries(uut: &PoseRotation) -> [i64; 9] {
    [
        &uut.r00, &uut.r01, &uut.r02, &uut.r10, &uut.r11, &uut.r12, &uut.r20, &uut.r21, &uut.r22,
    ]
    .map(|s| sext(s.val().to_u64(), 18))
}

#[test]
fn rust_hdl_simulation_matches_the_model_one_pose_per_clock() {
    let mut uut = PoseRotation::default();
    uut.connect_all();
    check_all(&uut).unwrap();
    let ps = poses(600);
    for k in 0..ps.len() + LATENCY {
        if k < ps.len() {
            uut.roll.next = u64::from(ps[k][0]).to_bits();
            uut.pitch.next = u64::from(ps[k][1]).to_bits();
            uut.yaw.next = u64::from(ps[k][2]).to_bits();
        }
        cycle(&mut uut, |u| &mut u.clock);
        if k + 1 >= LATENCY && k + 1 - LATENCY < ps.len() {
            let p = ps[k + 1 - LATENCY];
            let want: Vec<i64> = rotation_q16(p).iter().flatten().copied().collect();
            assert_eq!(entries(&uut).to_vec(), want, "angles {p:?}");
        }
    }
}

fn emit(dir: &Path, n: usize) -> (PathBuf, PathBuf) {
    let mut uut = PoseRotation::default();
    uut.connect_all();
    let rtl = dir.join("grip_pose_rot.v");
    std::fs::write(&rtl, verilog_named(&uut, "grip_pose_rot")).unwrap();
    let mut hex = String::new();
    for p in poses(n) {
        hex += &format!(
            "{:016x}\n",
            (u64::from(p[0]) << 32) | (u64::from(p[1]) << 16) | u64::from(p[2])
        );
        for e in rotation_q16(p).iter().flatten() {
            hex += &format!("{:016x}\n", (*e as u64) & 0x3FFFF);
        }
    }
    let vec = dir.join("vectors.hex");
    std::fs::write(&vec, hex).unwrap();
    (rtl, vec)
}

/// The bench's parameters for `n` vectors in `vec`.
fn params(n: usize, vec: &Path) -> [(&'static str, String); 3] {
    [
        ("N", n.to_string()),
        ("LATENCY", LATENCY.to_string()),
        ("VECTORS", quoted(vec)),
    ]
}

#[test]
fn emitted_verilog_matches_in_verilator_and_icarus() {
    let tmp = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let n = 20000;
    let dir = work_dir(tmp, "pose_rot_verilator");
    let (rtl, vec) = emit(&dir, n);
    let out = verilator_bench(&dir, "tb_pose_rot", &rtl, &params(n, &vec));
    assert!(out.contains(&format!("bit-exact: {n}/{n}")), "{out}");

    let n = 300;
    let dir = work_dir(tmp, "pose_rot_icarus");
    let (rtl, vec) = emit(&dir, n);
    let out = icarus_bench(&dir, "tb_pose_rot", &rtl, &params(n, &vec));
    assert!(out.contains(&format!("bit-exact: {n}/{n}")), "{out}");
}

#[test]
fn emitted_verilog_lints_clean() {
    let dir = work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), "pose_rot_lint");
    let (rtl, _) = emit(&dir, 1);
    let out = lint(&rtl, "grip_pose_rot", Some("grip_pose_rot.vlt"));
    assert!(!out.contains("%Warning"), "{out}");
}

/// Full tier (`scripts/test.sh --full`): the Yosys resource estimate.
#[cfg(feature = "full-tier")]
mod full_tier {
    use super::*;
    use grip_hw::testkit::yosys_stat;

    #[test]
    fn synthesises_to_fourteen_dsp48e2() {
        let dir = work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), "pose_rot_yosys");
        let (rtl, _) = emit(&dir, 1);
        let stat = yosys_stat(&dir, &rtl, "grip_pose_rot");
        // one DSP per product; the tables in block RAM (the other counts are a report)
        assert_eq!(stat.count("DSP48E2"), 14, "{}", stat.0);
        assert!(
            stat.count("RAMB18") + stat.count("RAMB36") > 0,
            "{}",
            stat.0
        );
    }
}

/// The bench can fail: r00 of pose 10, one bit flipped in the vectors, is reported at its case.
#[test]
fn the_bench_reports_a_flipped_expected_bit() {
    let dir = work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), "pose_rot_corrupt");
    let (rtl, vec) = emit(&dir, 20);
    let params = params(20, &vec);
    assert_bench_catches_a_flipped_bit(&dir, "tb_pose_rot", &rtl, &params, (10 * 10 + 1, 0), 10);
}
