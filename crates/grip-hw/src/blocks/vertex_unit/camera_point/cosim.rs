//! Co-simulation of the camera point against `grip_model::raster::camera_point`: one vertex per
//! clock, every bit of its camera point [`LATENCY`] clocks later.

use super::{verilog, CameraPoint, LATENCY, MODULE, POINT_BITS};
use crate::prim::dsp_mul::{sext, wrap};
use crate::verify::bench::{hex_slots, Bench, Probe};
use crate::verify::stream::{run_stream, stream_clocks};
use crate::verify::Outcome;
use grip_model::fixed::{TRANSLATION_BITS, TRIG_BITS, VERTEX_BITS};
use grip_model::pose::rotation_q16;
use grip_model::raster::camera_point;
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;

/// One vertex with its pose: the model vertex, R and t.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Case {
    pub v: [i32; 3],
    pub r: [[i64; 3]; 3],
    pub t: [i32; 3],
}

impl Case {
    /// The model's camera point.
    pub fn expected(&self) -> [i64; 3] {
        camera_point(&self.r, &self.t, &self.v)
    }
}

/// Vertices anywhere in the +-2 m vertex range, translations in +-60 m, random rotations; one
/// case in 50 (the first included) at the ranges' ends.
pub fn cases(n: usize, seed: u64) -> Vec<Case> {
    let vmax = 512_000i64; // 2 m in 1/256 mm
    let tmax = 15_360_000i64; // 60 m
    let mut g = SplitMix64::new(seed);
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
    let [vx, vy, vz] = c.v.map(|x| wrap(i64::from(x), VERTEX_BITS).to_bits());
    uut.vx.next = vx;
    uut.vy.next = vy;
    uut.vz.next = vz;
    uut.rotation.drive(&c.r);
    let [tx, ty, tz] = c.t.map(|x| wrap(i64::from(x), TRANSLATION_BITS).to_bits());
    uut.tx.next = tx;
    uut.ty.next = ty;
    uut.tz.next = tz;
}

/// Clocks from the first vertex to the last camera point.
fn clocks(n: usize) -> u64 {
    stream_clocks(n, LATENCY)
}

/// Step the rust-hdl stage through `cases`, one vertex per clock, checking each camera point
/// [`LATENCY`] clocks after its vertex.
pub fn run_rust_hdl(cases: &[Case]) -> Outcome {
    let mut uut = CameraPoint::default();
    uut.connect_all();
    let apply = |u: &mut CameraPoint, c: Option<&Case>| {
        if let Some(c) = c {
            apply(u, c);
        }
    };
    let check = |u: &CameraPoint, i: usize| {
        let want = cases[i].expected();
        let got = [&u.px, &u.py, &u.pz].map(|s| sext(s.val().to_u64(), POINT_BITS));
        (got != want).then(|| {
            format!(
                "mismatch: vertex {i} {:?}: {got:?}, expected {want:?}",
                cases[i]
            )
        })
    };
    run_stream(&mut uut, |u| &mut u.clock, cases, LATENCY, apply, check)
}

/// The test bench run: one 576-bit vector per vertex, eighteen 32-bit slots of two's-complement
/// words: vx, vy, vz, r00..r22, tx, ty, tz and the expected px, py, pz.
pub fn bench(cases: &[Case]) -> Bench {
    let vectors = cases
        .iter()
        .map(|c| {
            let mut slots: Vec<u64> = Vec::with_capacity(18);
            slots.extend(c.v.map(|x| wrap(i64::from(x), VERTEX_BITS)));
            slots.extend(c.r.iter().flatten().map(|&x| wrap(x, TRIG_BITS)));
            slots.extend(c.t.map(|x| wrap(i64::from(x), TRANSLATION_BITS)));
            slots.extend(c.expected().map(|x| wrap(x, POINT_BITS)));
            hex_slots(&slots)
        })
        .collect();
    Bench {
        top: MODULE,
        rtl: verilog(),
        tb_name: "tb_camera_point",
        tb_text: include_str!("../tb_camera_point.v"),
        vectors,
        params: vec![
            ("LATENCY", LATENCY.to_string()),
            ("VERTEX_BITS", VERTEX_BITS.to_string()),
            ("TRIG_BITS", TRIG_BITS.to_string()),
            ("TRANSLATION_BITS", TRANSLATION_BITS.to_string()),
            ("POINT_BITS", POINT_BITS.to_string()),
        ],
        args: Vec::new(),
        defines: Vec::new(),
        cases: cases.len(),
        // the middle vertex's expected px, slot 15
        probe: Some(Probe {
            entry: cases.len() / 2,
            bit: 15 * 32,
            case: cases.len() / 2,
        }),
    }
}

crate::cosim_contract!(
    CameraPoint,
    "camera_point",
    aliases: [],
    clocks: |cases| clocks(cases.len()),
);
