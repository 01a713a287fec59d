//! The two-read-port RAM leaf (the raster core's screen-vertex memory): random reads on both
//! ports and writes on port A (same-address read-before-write, out-of-range addresses) in
//! rust-hdl against a plain Vec model; Yosys maps it to block RAM in true-dual-port mode, as many
//! tiles as one simple-dual-port copy. Its Verilog runs in every raster-core bench (Verilator at
//! 200 x 200 on the 15 models, Icarus), which compares every pixel with the model.

use grip_hw::emit::verilog_named;
use grip_hw::prim::shared_port_ram::SharedPortRam;
use grip_hw::prim::sync_ram::SyncRam;
use grip_hw::sim::cycle;
use grip_hw::verify::testkit::{lint, work_dir, write_rtl, yosys_stat, FULL_TIER};
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;
use std::path::{Path, PathBuf};

const DEPTH: usize = 3000;

fn tmp(name: &str) -> PathBuf {
    work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), name)
}

#[test]
fn rust_hdl_simulation_matches_a_plain_memory() {
    let mut uut: SharedPortRam<20, 12> = SharedPortRam::new(DEPTH);
    uut.connect_all();
    let mut mem = vec![0u32; DEPTH];
    let mut r = SplitMix64::new(5);
    let addr = |r: &mut SplitMix64| -> u64 {
        match r.next_u64() % 8 {
            0 => DEPTH as u64 + r.next_u64() % (4096 - DEPTH as u64),
            1 | 2 => r.next_u64() % 16,
            _ => r.next_u64() % DEPTH as u64,
        }
    };
    for k in 0..20_000 {
        let a = addr(&mut r);
        let b = if k % 5 == 0 { a } else { addr(&mut r) };
        let we = !r.next_u64().is_multiple_of(3);
        let d = (r.next_u64() & 0xF_FFFF) as u32;
        uut.address_a.next = a.to_bits();
        uut.address_b.next = b.to_bits();
        uut.write_data_a.next = u64::from(d).to_bits();
        uut.write_enable_a.next = we;
        let want_a = mem.get(a as usize).copied().unwrap_or(0);
        let want_b = mem.get(b as usize).copied().unwrap_or(0);
        if we && (a as usize) < DEPTH {
            mem[a as usize] = d;
        }
        cycle(&mut uut, |u| &mut u.clock);
        assert_eq!(
            uut.read_data_a.val().to_u64() as u32,
            want_a,
            "op {k} port A"
        );
        assert_eq!(
            uut.read_data_b.val().to_u64() as u32,
            want_b,
            "op {k} port B"
        );
    }
}

#[test]
fn maps_to_as_many_block_rams_as_one_simple_copy_and_lints_clean() {
    let dir = tmp("shared_port_ram");
    let mut two: SharedPortRam<58, 12> = SharedPortRam::new(2048);
    two.connect_all();
    let rtl = write_rtl(
        &dir,
        "grip_shared_port_ram",
        &verilog_named(&two, "grip_shared_port_ram"),
    );
    let out = lint(
        &rtl,
        "grip_shared_port_ram",
        Some("grip_shared_port_ram.vlt"),
    );
    assert!(!out.contains("%Warning"), "{out}");
    // the Yosys estimates belong to the full tier
    if !FULL_TIER {
        return;
    }
    let stat = yosys_stat(&dir, &rtl, "grip_shared_port_ram");
    let mut one: SyncRam<58, 12> = SyncRam::new(2048);
    one.connect_all();
    let dir1 = tmp("shared_port_ram_simple");
    let rtl1 = write_rtl(
        &dir1,
        "grip_sync_ram",
        &verilog_named(&one, "grip_sync_ram"),
    );
    let stat1 = yosys_stat(&dir1, &rtl1, "grip_sync_ram");
    assert!(stat.count("RAMB") > 0, "{}", stat.0);
    assert_eq!(
        stat.count("RAMB"),
        stat1.count("RAMB"),
        "{}\n{}",
        stat.0,
        stat1.0
    );
    // at most the out-of-range guard (`address < depth`) in logic
    assert!(stat.count("LUT") <= 2, "{}", stat.0);
}
