//! Co-simulation of the sequential pose-to-rotation unit against `grip_model::pose::rotation_q16`.

use super::bench::{hex_slots, Bench, Probe};
use super::{Outcome, Sim};
use crate::emit::verilog_named;
use crate::prim::dsp_mul::{sext, wrap};
use crate::raster_core::pose_seq::{PoseRotationSeq, CYCLES};
use crate::sim::cycle;
use grip_model::pose::rotation_q16;
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;
use std::path::Path;

/// Top module of the emitted unit.
pub const TOP: &str = "grip_pose_rotation";

/// Roll, pitch, yaw as binary angles.
pub type Case = [u16; 3];

/// Quadrant boundaries and the turn's last angles (the 14-bit rounding wraps them) in every
/// position first, then random angles.
pub fn cases(n: usize, seed: u64) -> Vec<Case> {
    let edges = [
        0u16, 1, 2, 16_383, 16_384, 32_768, 49_152, 65_533, 65_534, 65_535,
    ];
    let mut v: Vec<Case> = edges
        .iter()
        .flat_map(|&a| [[a, 0, 0], [0, a, 0], [0, 0, a], [a, a, a]])
        .collect();
    let mut r = SplitMix64::new(seed);
    while v.len() < n {
        v.push([0; 3].map(|_| r.next_u64() as u16));
    }
    v.truncate(n);
    v
}

pub fn circuit() -> PoseRotationSeq {
    let mut uut = PoseRotationSeq::default();
    uut.connect_all();
    cycle(&mut uut, |u| &mut u.clock);
    uut
}

fn read(uut: &PoseRotationSeq) -> [[i64; 3]; 3] {
    let e = |s: &Signal<Out, Bits<18>>| sext(s.val().to_u64(), 18);
    [
        [e(&uut.r00), e(&uut.r01), e(&uut.r02)],
        [e(&uut.r10), e(&uut.r11), e(&uut.r12)],
        [e(&uut.r20), e(&uut.r21), e(&uut.r22)],
    ]
}

pub fn run_rust_hdl(cases: &[Case]) -> Outcome {
    let mut uut = circuit();
    let mut cycles = 0;
    for (i, k) in cases.iter().enumerate() {
        uut.roll.next = u64::from(k[0]).to_bits();
        uut.pitch.next = u64::from(k[1]).to_bits();
        uut.yaw.next = u64::from(k[2]).to_bits();
        uut.start.next = true;
        cycle(&mut uut, |u| &mut u.clock);
        uut.start.next = false;
        let mut clocks = 1;
        while uut.busy.val() && clocks < 4 * CYCLES {
            cycle(&mut uut, |u| &mut u.clock);
            clocks += 1;
        }
        cycles += clocks;
        let (got, want) = (read(&uut), rotation_q16(*k));
        if got != want || clocks != CYCLES {
            return Outcome::failed(i, cases.len(), cycles, format!(
                    "mismatch: case {i} {k:?}: {got:?} after {clocks} clocks, expected {want:?} after {CYCLES}"
                ));
        }
    }
    Outcome::all(cases.len(), cycles)
}

pub fn verilog() -> String {
    let mut uut = PoseRotationSeq::default();
    uut.connect_all();
    verilog_named(&uut, TOP)
}

/// The test bench run: 384-bit words (12 slots): roll, pitch, yaw, then the nine expected
/// entries (18-bit two's complement), row-major.
pub fn bench(cases: &[Case]) -> Bench {
    let vectors = cases
        .iter()
        .map(|k| {
            let mut s: Vec<u64> = k.iter().map(|&a| u64::from(a)).collect();
            s.extend(rotation_q16(*k).iter().flatten().map(|&e| wrap(e, 18)));
            hex_slots(&s)
        })
        .collect();
    Bench {
        top: TOP,
        rtl: verilog(),
        tb_name: "tb_pose_rotation",
        tb_text: include_str!("../../../../testbench/tb_pose_rotation.v"),
        vectors,
        params: vec![("LATENCY", CYCLES.to_string())],
        args: Vec::new(),
        defines: Vec::new(),
        cases: cases.len(),
        // the middle case's expected r00, slot 3
        probe: Some(Probe {
            entry: cases.len() / 2,
            bit: 96,
            case: cases.len() / 2,
        }),
    }
}

pub fn run(cases: &[Case], sim: Sim, work: &Path) -> Result<Outcome, String> {
    super::run_on(cases, sim, work, run_rust_hdl, bench)
}
