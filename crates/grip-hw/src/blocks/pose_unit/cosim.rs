//! Co-simulation of the sequential pose-to-rotation unit against `grip_model::pose::rotation_q16`.

use super::{verilog, MODULE};
use crate::blocks::pose_unit::{PoseRotationSeq, CYCLES};
use crate::prim::dsp_mul::wrap;
use crate::sim::cycle;
use crate::verify::bench::{hex_slots, Bench, Probe};
use crate::verify::Outcome;
use grip_model::fixed::{ANGLE_BITS, TRIG_BITS};
use grip_model::pose::rotation_q16;
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;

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
    uut.rotation.read()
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

/// The test bench run: 384-bit words (12 slots): roll, pitch, yaw, then the nine expected
/// entries ([`TRIG_BITS`]-bit two's complement), row-major.
pub fn bench(cases: &[Case]) -> Bench {
    let vectors = cases
        .iter()
        .map(|k| {
            let mut s: Vec<u64> = k.iter().map(|&a| u64::from(a)).collect();
            s.extend(
                rotation_q16(*k)
                    .iter()
                    .flatten()
                    .map(|&e| wrap(e, TRIG_BITS)),
            );
            hex_slots(&s)
        })
        .collect();
    Bench {
        top: MODULE,
        rtl: verilog(),
        tb_name: "tb_pose_unit",
        tb_text: include_str!("tb_pose_unit.v"),
        vectors,
        params: vec![
            ("LATENCY", CYCLES.to_string()),
            ("ANGLE_BITS", ANGLE_BITS.to_string()),
            ("TRIG_BITS", TRIG_BITS.to_string()),
        ],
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

crate::cosim_contract!(PoseRotationSeq, "pose_unit", aliases: ["pose"]);
