//! The pose-to-rotation unit against `grip_model::pose::rotation_q16`, all nine entries, one pose
//! per clock: rust-hdl simulation, the emitted Verilog in Verilator and Icarus, lint, Yosys.

use grip_hw::emit::verilog_named;
use grip_hw::prim::dsp_mul::sext;
use grip_hw::raster_core::pose_rot::{PoseRotation, LATENCY};
use grip_hw::sim::cycle;
use grip_model::pose::rotation_q16;
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;
use std::path::{Path, PathBuf};
use std::process::Command;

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

fn work_dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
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

fn tb() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../testbench/tb_pose_rot.v")
}

fn run(cmd: &mut Command) -> String {
    let o = cmd
        .output()
        .unwrap_or_else(|e| panic!("cannot run {cmd:?}: {e}"));
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(o.status.success(), "{cmd:?} failed:\n{text}");
    text
}

#[test]
fn emitted_verilog_matches_in_verilator_and_icarus() {
    let n = 20_000;
    let dir = work_dir("pose_rot_verilator");
    let (rtl, vec) = emit(&dir, n);
    run(Command::new("verilator")
        .current_dir(&dir)
        .args([
            "--binary",
            "-O2",
            "--top-module",
            "tb_pose_rot",
            "-Wno-fatal",
        ])
        .arg(format!("-GN={n}"))
        .arg(format!("-GLATENCY={LATENCY}"))
        .arg(format!("-GVECTORS=\"{}\"", vec.display()))
        .arg(tb())
        .arg(&rtl));
    let out = run(&mut Command::new(dir.join("obj_dir/Vtb_pose_rot")));
    assert!(out.contains(&format!("bit-exact: {n}/{n}")), "{out}");

    let n = 300;
    let dir = work_dir("pose_rot_icarus");
    let (rtl, vec) = emit(&dir, n);
    let sim = dir.join("tb.vvp");
    run(Command::new("iverilog")
        .args(["-g2012", "-o"])
        .arg(&sim)
        .arg(format!("-Ptb_pose_rot.N={n}"))
        .arg(format!("-Ptb_pose_rot.LATENCY={LATENCY}"))
        .arg(format!("-Ptb_pose_rot.VECTORS=\"{}\"", vec.display()))
        .arg(tb())
        .arg(&rtl));
    let out = run(Command::new("vvp").arg("-n").arg(&sim));
    assert!(out.contains(&format!("bit-exact: {n}/{n}")), "{out}");
}

#[test]
fn emitted_verilog_lints_clean() {
    let dir = work_dir("pose_rot_lint");
    let (rtl, _) = emit(&dir, 1);
    let waivers =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../testbench/lint/grip_pose_rot.vlt");
    let out = run(Command::new("verilator")
        .args(["--lint-only", "-Wall", "--top-module", "grip_pose_rot"])
        .arg(&waivers)
        .arg(&rtl));
    assert!(!out.contains("%Warning"), "{out}");
}

#[test]
fn synthesises_to_fourteen_dsp48e2() {
    let dir = work_dir("pose_rot_yosys");
    let (rtl, _) = emit(&dir, 1);
    let stat = dir.join("stat.txt");
    run(Command::new("yosys").arg("-q").arg("-p").arg(format!(
        "read_verilog {}; synth_xilinx -family xcup -flatten -abc9 -top grip_pose_rot; tee -q -o {} stat",
        rtl.display(),
        stat.display()
    )));
    let text = std::fs::read_to_string(&stat).unwrap();
    let count = |prefix: &str| -> u32 {
        text.lines()
            .filter(|l| l.trim_start().starts_with(prefix))
            .filter_map(|l| l.split_whitespace().nth(1)?.parse::<u32>().ok())
            .sum()
    };
    // one DSP per product; the tables in block RAM (the other counts are a report)
    assert_eq!(count("DSP48E2"), 14, "{text}");
    assert!(count("RAMB18") + count("RAMB36") > 0, "{text}");
}
