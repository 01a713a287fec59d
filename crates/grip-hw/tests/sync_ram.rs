//! The exact-depth RAM leaf: random reads and writes (same-address collisions, out-of-range
//! addresses, never-written words) in rust-hdl, Verilator and Icarus against a plain Vec model.

use grip_hw::emit::verilog_named;
use grip_hw::prim::sync_ram::SyncRam;
use grip_hw::sim::cycle;
use grip_hw::verify::testkit::{
    assert_bench_catches_a_flipped_bit, icarus_bench, lint, quoted, run, verilator_bench, work_dir,
    yosys_stat, FULL_TIER,
};
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;
use std::path::{Path, PathBuf};
use std::process::Command;

/// A 200 x 200 frame's worth of words: not a power of two.
const DEPTH: usize = 40_000;

#[derive(Clone, Copy)]
struct Op {
    we: bool,
    wa: u16,
    wd: u16,
    ra: u16,
}

/// Random operations with collisions and out-of-range addresses, and the reads a Vec model gives.
fn ops(n: usize, seed: u64) -> (Vec<Op>, Vec<u16>) {
    let mut r = SplitMix64::new(seed);
    let mut mem = vec![0u16; DEPTH];
    let mut ops = Vec::new();
    let mut reads = Vec::new();
    for k in 0..n {
        let addr = |r: &mut SplitMix64| -> u16 {
            match r.next_u64() % 10 {
                0 => (DEPTH as u64 + r.next_u64() % (65_536 - DEPTH as u64)) as u16, // out of range
                1..=3 => (r.next_u64() % 64) as u16,                                 // a hot corner
                _ => (r.next_u64() % DEPTH as u64) as u16,
            }
        };
        let wa = addr(&mut r);
        let ra = if k % 4 == 0 { wa } else { addr(&mut r) };
        let op = Op {
            we: !r.next_u64().is_multiple_of(3),
            wa,
            wd: r.next_u64() as u16,
            ra,
        };
        // read before write; out of range reads 0 and drops writes
        let read = mem.get(op.ra as usize).copied().unwrap_or(0);
        if op.we && (op.wa as usize) < DEPTH {
            mem[op.wa as usize] = op.wd;
        }
        ops.push(op);
        reads.push(read);
    }
    (ops, reads)
}

#[test]
fn rust_hdl_simulation_matches_a_plain_memory() {
    let mut uut: SyncRam<16, 16> = SyncRam::new(DEPTH);
    uut.connect_all();
    check_all(&uut).unwrap();
    let (ops, reads) = ops(20_000, 1);
    for (k, (op, want)) in ops.iter().zip(reads).enumerate() {
        uut.write_enable.next = op.we;
        uut.write_address.next = op.wa.to_bits();
        uut.write_data.next = op.wd.to_bits();
        uut.read_address.next = op.ra.to_bits();
        cycle(&mut uut, |u| &mut u.clock);
        assert_eq!(uut.read_data.val().to_u64() as u16, want, "op {k}");
    }
}

fn emit(dir: &Path, n: usize) -> (PathBuf, PathBuf) {
    let mut uut: SyncRam<16, 16> = SyncRam::new(DEPTH);
    uut.connect_all();
    let rtl = dir.join("grip_sync_ram.v");
    std::fs::write(&rtl, verilog_named(&uut, "grip_sync_ram")).unwrap();
    let (ops, reads) = ops(n, 2);
    let mut hex = String::new();
    for o in &ops {
        let w = (u64::from(o.we) << 63)
            | (u64::from(o.wa) << 32)
            | (u64::from(o.wd) << 16)
            | u64::from(o.ra);
        hex += &format!("{w:016x}\n");
    }
    for r in reads {
        hex += &format!("{r:016x}\n");
    }
    let vec = dir.join("vectors.hex");
    std::fs::write(&vec, hex).unwrap();
    (rtl, vec)
}

#[test]
fn emitted_verilog_matches_in_verilator_and_icarus() {
    let tmp = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let n = 50_000;
    let dir = work_dir(tmp, "ram_verilator");
    let (rtl, vec) = emit(&dir, n);
    let out = verilator_bench(
        &dir,
        "tb_sync_ram",
        &rtl,
        &[("N_OPS", n.to_string()), ("VECTORS", quoted(&vec))],
    );
    assert!(out.contains(&format!("bit-exact: {n}/{n}")), "{out}");

    let n = 3_000;
    let dir = work_dir(tmp, "ram_icarus");
    let (rtl, vec) = emit(&dir, n);
    let out = icarus_bench(
        &dir,
        "tb_sync_ram",
        &rtl,
        &[("N_OPS", n.to_string()), ("VECTORS", quoted(&vec))],
    );
    assert!(out.contains(&format!("bit-exact: {n}/{n}")), "{out}");
}

#[test]
fn emitted_verilog_lints_clean_and_maps_to_block_ram() {
    let tmp = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let dir = work_dir(tmp, "ram_lint");
    let (rtl, _) = emit(&dir, 1);
    let out = lint(&rtl, "grip_sync_ram", None);
    assert!(!out.contains("%Warning"), "{out}");
    // the Yosys estimate belongs to the full tier
    if !FULL_TIER {
        return;
    }
    // the 40,000-word memory itself: its zero fill is left out of synthesis, so Yosys maps it
    // in seconds (the fill took it about 20 minutes)
    let stat_dir = work_dir(tmp, "ram_yosys");
    let stat = yosys_stat(&stat_dir, &rtl, "grip_sync_ram");
    // block RAM, not LUTs (the exact count is a report)
    assert!(
        stat.count("RAMB36") + stat.count("RAMB18") > 0,
        "{}",
        stat.0
    );
    let distributed = stat.count("RAM64") + stat.count("RAM128") + stat.count("RAM256");
    assert!(distributed == 0, "distributed RAM used: {}", stat.0);
}

#[test]
fn a_distributed_ram_behaves_alike_and_maps_to_lut_ram() {
    // a contour line buffer: 200 words of 16 bits
    let depth = 200;
    let mut uut: SyncRam<16, 8> = SyncRam::distributed(depth);
    uut.connect_all();
    let mut mem = vec![0u16; depth];
    let mut r = SplitMix64::new(9);
    for _ in 0..5_000 {
        let (ra, wa) = ((r.next_u64() % 256) as usize, (r.next_u64() % 256) as usize);
        let (we, wd) = (r.next_u64() % 2 == 1, r.next_u64() as u16);
        uut.read_address.next = ra.to_bits();
        uut.write_address.next = wa.to_bits();
        uut.write_data.next = wd.to_bits();
        uut.write_enable.next = we;
        let want = mem.get(ra).copied().unwrap_or(0);
        cycle(&mut uut, |u| &mut u.clock);
        assert_eq!(uut.read_data.val().to_u64(), u64::from(want));
        if we && wa < depth {
            mem[wa] = wd;
        }
    }
    let dir = work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), "ram_distributed");
    let rtl = dir.join("grip_sync_ram.v");
    let v = verilog_named(&uut, "grip_sync_ram");
    assert!(v.contains("(* ram_style = \"distributed\" *)"), "{v}");
    std::fs::write(&rtl, v).unwrap();
    let out = lint(&rtl, "grip_sync_ram", None);
    assert!(!out.contains("%Warning"), "{out}");
    // the Yosys estimate belongs to the full tier
    if FULL_TIER {
        let stat = yosys_stat(&dir, &rtl, "grip_sync_ram");
        assert_eq!(stat.count("RAMB"), 0, "{}", stat.0);
        assert!(stat.count("RAM64") > 0, "{}", stat.0);
    }
}

#[test]
fn a_rom_keeps_every_word_through_synthesis() {
    // A ROM's words, zeros among them, must survive where the all-zero fill is left out: Yosys
    // (which defines SYNTHESIS) makes a netlist of it, and Icarus reads every address of that
    // netlist and of the emitted Verilog, plus addresses beyond the depth (0).
    let depth = 300;
    let mut r = SplitMix64::new(5);
    let words: Vec<u64> = (0..depth)
        .map(|_| match r.next_u64() % 3 {
            0 => 0,
            _ => r.next_u64() & 0xFFFF,
        })
        .collect();
    let mut uut: SyncRam<16, 16> = SyncRam::with_contents(&words);
    uut.connect_all();
    let tmp = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let dir = work_dir(tmp, "rom_netlist");
    let rtl = dir.join("grip_sync_ram.v");
    std::fs::write(&rtl, verilog_named(&uut, "grip_sync_ram")).unwrap();
    let net = dir.join("netlist.v");
    run(Command::new("yosys").arg("-q").arg("-p").arg(format!(
        "read_verilog {}; synth -flatten -top grip_sync_ram; write_verilog -noattr {}",
        rtl.display(),
        net.display()
    )));
    // every address in order, then a few beyond the depth; writes stay off
    let reads: Vec<u16> = (0..depth as u16)
        .chain([300, 511, 40_000, 65_535])
        .collect();
    let mut hex = String::new();
    for &a in &reads {
        hex += &format!("{:016x}\n", u64::from(a));
    }
    for &a in &reads {
        hex += &format!("{:016x}\n", words.get(a as usize).copied().unwrap_or(0));
    }
    let vec = dir.join("vectors.hex");
    std::fs::write(&vec, hex).unwrap();
    let n = reads.len();
    for (name, v) in [("emitted", &rtl), ("netlist", &net)] {
        let out = icarus_bench(
            &work_dir(tmp, &format!("rom_icarus_{name}")),
            "tb_sync_ram",
            v,
            &[("N_OPS", n.to_string()), ("VECTORS", quoted(&vec))],
        );
        assert!(
            out.contains(&format!("bit-exact: {n}/{n}")),
            "{name}: {out}"
        );
    }
    assert!(words.iter().filter(|&&w| w == 0).count() > 50);
}

/// The bench can fail: the read of operation 10 of 20, one bit flipped in the vectors, is
/// reported at its case.
#[test]
fn the_bench_reports_a_flipped_expected_bit() {
    let dir = work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), "ram_corrupt");
    let (rtl, vec) = emit(&dir, 20);
    let params = [("N_OPS", "20".to_string()), ("VECTORS", quoted(&vec))];
    // the expected reads follow the 20 operations
    assert_bench_catches_a_flipped_bit(&dir, "tb_sync_ram", &rtl, &params, (20 + 10, 0), 10);
}
