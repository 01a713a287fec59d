//! The sine/cosine unit against `grip_model::pose::{sin_q16, cos_q16}` for every one of the 65,536
//! angles, in rust-hdl and in the emitted Verilog (Verilator exhaustive, Icarus a stride).

use grip_hw::blocks::pose_unit::sincos::SinCos;
use grip_hw::emit::verilog_named;
use grip_hw::prim::dsp_mul::sext;
use grip_hw::sim::cycle;
use grip_hw::verify::testkit::{
    assert_bench_catches_a_flipped_bit, icarus_bench, lint, quoted, verilator_bench, work_dir,
};
use grip_model::fixed::{ANGLE_BITS, TRIG_BITS};
use grip_model::pose::{cos_q16, sin_q16};
use rust_hdl::prelude::*;
use std::path::{Path, PathBuf};

#[test]
fn rust_hdl_simulation_matches_the_model_for_every_angle() {
    let mut uut = SinCos::default();
    uut.connect_all();
    check_all(&uut).unwrap();
    for k in 0..=65_536u32 {
        if k < 65_536 {
            uut.angle.next = (k as u64).to_bits();
        }
        cycle(&mut uut, |u| &mut u.clock);
        if k >= 1 {
            let a = (k - 1) as u16;
            assert_eq!(sext(uut.sin.val().to_u64(), 18), sin_q16(a), "sin of {a}");
            assert_eq!(sext(uut.cos.val().to_u64(), 18), cos_q16(a), "cos of {a}");
        }
    }
}

fn emit(dir: &Path, angles: &[u16]) -> (PathBuf, PathBuf) {
    let mut uut = SinCos::default();
    uut.connect_all();
    let rtl = dir.join("grip_sincos.v");
    std::fs::write(&rtl, verilog_named(&uut, "grip_sincos")).unwrap();
    let mut hex: String = angles.iter().map(|a| format!("{a:016x}\n")).collect();
    let m = |v: i64| (v as u64) & 0x3FFFF;
    for &a in angles {
        hex += &format!("{:016x}\n", (m(sin_q16(a)) << 32) | m(cos_q16(a)));
    }
    let vec = dir.join("vectors.hex");
    std::fs::write(&vec, hex).unwrap();
    (rtl, vec)
}

/// The bench's width parameters, from the model's formats.
fn widths() -> [(&'static str, String); 2] {
    [
        ("ANGLE_BITS", ANGLE_BITS.to_string()),
        ("TRIG_BITS", TRIG_BITS.to_string()),
    ]
}

#[test]
fn emitted_verilog_matches_for_every_angle_in_verilator_and_a_stride_in_icarus() {
    let tmp = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let all: Vec<u16> = (0..=u16::MAX).collect();
    let dir = work_dir(tmp, "sincos_verilator");
    let (rtl, vec) = emit(&dir, &all);
    let params = [("N", all.len().to_string()), ("VECTORS", quoted(&vec))]
        .into_iter()
        .chain(widths())
        .collect::<Vec<_>>();
    let out = verilator_bench(&dir, "tb_sincos", &rtl, &params);
    assert!(out.contains("bit-exact: 65536/65536"), "{out}");

    let some: Vec<u16> = (0..=u16::MAX).step_by(37).chain([65_534, 65_535]).collect();
    let dir = work_dir(tmp, "sincos_icarus");
    let (rtl, vec) = emit(&dir, &some);
    let params = [("N", some.len().to_string()), ("VECTORS", quoted(&vec))]
        .into_iter()
        .chain(widths())
        .collect::<Vec<_>>();
    let out = icarus_bench(&dir, "tb_sincos", &rtl, &params);
    assert!(
        out.contains(&format!("bit-exact: {0}/{0}", some.len())),
        "{out}"
    );
}

#[test]
fn emitted_verilog_lints_clean() {
    let dir = work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), "sincos_lint");
    let (rtl, _) = emit(&dir, &[0]);
    let out = lint(&rtl, "grip_sincos", Some("grip_sincos.vlt"));
    assert!(!out.contains("%Warning"), "{out}");
}

/// The bench can fail: the sine and cosine of angle 10 of 20, one bit flipped in the vectors,
/// are reported at their case.
#[test]
fn the_bench_reports_a_flipped_expected_bit() {
    let dir = work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), "sincos_corrupt");
    let angles: Vec<u16> = (0..20).map(|k| k * 3_001).collect();
    let (rtl, vec) = emit(&dir, &angles);
    let params = [("N", "20".to_string()), ("VECTORS", quoted(&vec))]
        .into_iter()
        .chain(widths())
        .collect::<Vec<_>>();
    // the expected words follow the 20 angles
    assert_bench_catches_a_flipped_bit(&dir, "tb_sincos", &rtl, &params, (20 + 10, 0), 10);
}
