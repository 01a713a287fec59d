//! The sine/cosine unit against `grip_model::pose::{sin_q16, cos_q16}` for every one of the 65,536
//! angles, in rust-hdl and in the emitted Verilog (Verilator exhaustive, Icarus a stride).

use grip_hw::emit::verilog_named;
use grip_hw::prim::dsp_mul::sext;
use grip_hw::raster_core::sincos::SinCos;
use grip_hw::sim::cycle;
use grip_model::pose::{cos_q16, sin_q16};
use rust_hdl::prelude::*;
use std::path::{Path, PathBuf};
use std::process::Command;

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

fn work_dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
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

fn tb() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../testbench/tb_sincos.v")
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
fn emitted_verilog_matches_for_every_angle_in_verilator_and_a_stride_in_icarus() {
    let all: Vec<u16> = (0..=u16::MAX).collect();
    let dir = work_dir("sincos_verilator");
    let (rtl, vec) = emit(&dir, &all);
    run(Command::new("verilator")
        .current_dir(&dir)
        .args(["--binary", "-O2", "--top-module", "tb_sincos", "-Wno-fatal"])
        .arg(format!("-GN={}", all.len()))
        .arg(format!("-GVECTORS=\"{}\"", vec.display()))
        .arg(tb())
        .arg(&rtl));
    let out = run(&mut Command::new(dir.join("obj_dir/Vtb_sincos")));
    assert!(out.contains("bit-exact: 65536/65536"), "{out}");

    let some: Vec<u16> = (0..=u16::MAX).step_by(37).chain([65_534, 65_535]).collect();
    let dir = work_dir("sincos_icarus");
    let (rtl, vec) = emit(&dir, &some);
    let sim = dir.join("tb.vvp");
    run(Command::new("iverilog")
        .args(["-g2012", "-o"])
        .arg(&sim)
        .arg(format!("-Ptb_sincos.N={}", some.len()))
        .arg(format!("-Ptb_sincos.VECTORS=\"{}\"", vec.display()))
        .arg(tb())
        .arg(&rtl));
    let out = run(Command::new("vvp").arg("-n").arg(&sim));
    assert!(
        out.contains(&format!("bit-exact: {0}/{0}", some.len())),
        "{out}"
    );
}

#[test]
fn emitted_verilog_lints_clean() {
    let dir = work_dir("sincos_lint");
    let (rtl, _) = emit(&dir, &[0]);
    let waivers =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../testbench/lint/grip_sincos.vlt");
    let out = run(Command::new("verilator")
        .args(["--lint-only", "-Wall", "--top-module", "grip_sincos"])
        .arg(&waivers)
        .arg(&rtl));
    assert!(!out.contains("%Warning"), "{out}");
}
