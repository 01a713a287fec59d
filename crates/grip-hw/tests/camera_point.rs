//! The vertex camera-point stage against `grip_model::raster::camera_point`, one vertex per clock:
//! rust-hdl simulation and the emitted Verilog in Verilator and Icarus, and lint.

use grip_hw::blocks::vertex_unit::camera_point::{CameraPoint, LATENCY};
use grip_hw::emit::verilog_named;
use grip_hw::prim::dsp_mul::{sext, wrap};
use grip_hw::sim::cycle;
use grip_hw::verify::testkit::{
    assert_bench_catches_a_flipped_bit, icarus_bench, lint, quoted, verilator_bench, work_dir,
};
use grip_model::fixed::{TRANSLATION_BITS, TRIG_BITS, VERTEX_BITS};
use grip_model::pose::rotation_q16;
use grip_model::raster::camera_point;
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;
use std::path::{Path, PathBuf};

struct Case {
    v: [i32; 3],
    r: [[i64; 3]; 3],
    t: [i32; 3],
}

/// Vertices anywhere in the +-2 m vertex range (and at its ends), translations in +-60 m.
fn cases(n: usize) -> Vec<Case> {
    let vmax = 512_000i64; // 2 m in 1/256 mm
    let tmax = 15_360_000i64; // 60 m
    let mut g = SplitMix64::new(31);
    let mut pick = |m: i64| (g.next_u64() % (2 * m as u64 + 1)) as i64 - m;
    (0..n)
        .map(|k| {
            let ends = k % 50 == 0;
            let v = if ends {
                [vmax, -vmax, vmax].map(|x| x as i32)
            } else {
                [0; 3].map(|_| pick(vmax) as i32)
            };
            let t = if ends {
                [-tmax, tmax, tmax].map(|x| x as i32)
            } else {
                [0; 3].map(|_| pick(tmax) as i32)
            };
            let rpy = [0; 3].map(|_| pick(32_768).rem_euclid(65_536) as u16);
            Case {
                v,
                r: rotation_q16(rpy),
                t,
            }
        })
        .collect()
}

fn apply(uut: &mut CameraPoint, c: &Case) {
    let [vx, vy, vz] = c.v.map(|x| wrap(i64::from(x), 20).to_bits());
    uut.vx.next = vx;
    uut.vy.next = vy;
    uut.vz.next = vz;
    uut.rotation.drive(&c.r);
    let [tx, ty, tz] = c.t.map(|x| wrap(i64::from(x), 25).to_bits());
    uut.tx.next = tx;
    uut.ty.next = ty;
    uut.tz.next = tz;
}

#[test]
fn rust_hdl_simulation_matches_the_model_one_vertex_per_clock() {
    let mut uut = CameraPoint::default();
    uut.connect_all();
    check_all(&uut).unwrap();
    let cs = cases(3_000);
    for k in 0..cs.len() + LATENCY {
        if k < cs.len() {
            apply(&mut uut, &cs[k]);
        }
        cycle(&mut uut, |u| &mut u.clock);
        if k + 1 >= LATENCY && k + 1 - LATENCY < cs.len() {
            let c = &cs[k + 1 - LATENCY];
            let want = camera_point(&c.r, &c.t, &c.v);
            let got = [&uut.px, &uut.py, &uut.pz].map(|s| sext(s.val().to_u64(), 26));
            assert_eq!(got, want, "vertex {:?}", c.v);
        }
    }
}

fn emit(dir: &Path, n: usize) -> (PathBuf, PathBuf) {
    let mut uut = CameraPoint::default();
    uut.connect_all();
    let rtl = dir.join("grip_camera_point.v");
    std::fs::write(&rtl, verilog_named(&uut, "grip_camera_point")).unwrap();
    let mut hex = String::new();
    let mut put = |x: i64, bits: usize| hex += &format!("{:016x}\n", wrap(x, bits));
    for c in cases(n) {
        c.v.iter().for_each(|&x| put(i64::from(x), 20));
        c.r.iter().flatten().for_each(|&x| put(x, 18));
        c.t.iter().for_each(|&x| put(i64::from(x), 25));
        camera_point(&c.r, &c.t, &c.v)
            .iter()
            .for_each(|&x| put(x, 26));
    }
    let vec = dir.join("vectors.hex");
    std::fs::write(&vec, hex).unwrap();
    (rtl, vec)
}

/// The bench's parameters for `n` vectors in `vec`.
fn params(n: usize, vec: &Path) -> [(&'static str, String); 6] {
    [
        ("N", n.to_string()),
        ("LATENCY", LATENCY.to_string()),
        ("VECTORS", quoted(vec)),
        ("VERTEX_BITS", VERTEX_BITS.to_string()),
        ("TRIG_BITS", TRIG_BITS.to_string()),
        ("TRANSLATION_BITS", TRANSLATION_BITS.to_string()),
    ]
}

#[test]
fn emitted_verilog_matches_in_verilator_and_icarus() {
    let tmp = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let n = 50000;
    let dir = work_dir(tmp, "camera_point_verilator");
    let (rtl, vec) = emit(&dir, n);
    let out = verilator_bench(&dir, "tb_camera_point", &rtl, &params(n, &vec));
    assert!(out.contains(&format!("bit-exact: {n}/{n}")), "{out}");

    let n = 500;
    let dir = work_dir(tmp, "camera_point_icarus");
    let (rtl, vec) = emit(&dir, n);
    let out = icarus_bench(&dir, "tb_camera_point", &rtl, &params(n, &vec));
    assert!(out.contains(&format!("bit-exact: {n}/{n}")), "{out}");
}

#[test]
fn emitted_verilog_lints_clean() {
    let dir = work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), "camera_point_lint");
    let (rtl, _) = emit(&dir, 1);
    let out = lint(&rtl, "grip_camera_point", Some("grip_camera_point.vlt"));
    assert!(!out.contains("%Warning"), "{out}");
}

/// The bench can fail: the x of vertex 10, one bit flipped in the vectors, is reported at its case.
#[test]
fn the_bench_reports_a_flipped_expected_bit() {
    let dir = work_dir(
        Path::new(env!("CARGO_TARGET_TMPDIR")),
        "camera_point_corrupt",
    );
    let (rtl, vec) = emit(&dir, 20);
    let params = params(20, &vec);
    assert_bench_catches_a_flipped_bit(
        &dir,
        "tb_camera_point",
        &rtl,
        &params,
        (18 * 10 + 15, 0),
        10,
    );
}
