//! Co-simulation of the sine/cosine unit against `grip_model::pose::{sin_q16, cos_q16}`: one
//! angle per clock, every bit of both results [`LATENCY`] clocks later. 65,536 cases are every
//! angle once.

use super::{verilog, SinCos, LATENCY, MODULE};
use crate::prim::dsp_mul::{sext, wrap};
use crate::verify::bench::{hex_slots, Bench, Probe};
use crate::verify::stream::{run_stream, stream_clocks};
use crate::verify::Outcome;
use grip_model::fixed::{ANGLE_BITS, TRIG_BITS};
use grip_model::pose::{cos_q16, sin_q16};
use rust_hdl::prelude::*;

/// One binary angle.
pub type Case = u16;

/// An odd step, so that `k * STEP` runs through every angle once in 65,536 steps.
const STEP: u32 = 40_503;

/// Angles `seed + k * STEP` (mod 65,536): the first 65,536 are every angle once.
pub fn cases(n: usize, seed: u64) -> Vec<Case> {
    (0..n as u32)
        .map(|k| (seed as u32).wrapping_add(k.wrapping_mul(STEP)) as u16)
        .collect()
}

/// Clocks from the first angle to the last results.
fn clocks(n: usize) -> u64 {
    stream_clocks(n, LATENCY)
}

/// Step the rust-hdl unit through `cases`, one angle per clock, checking both results
/// [`LATENCY`] clocks after each angle.
pub fn run_rust_hdl(cases: &[Case]) -> Outcome {
    let mut uut = SinCos::default();
    uut.connect_all();
    let apply = |u: &mut SinCos, a: Option<&Case>| {
        if let Some(&a) = a {
            u.angle.next = u64::from(a).to_bits();
        }
    };
    let check = |u: &SinCos, i: usize| {
        let a = cases[i];
        let got = (
            sext(u.sin.val().to_u64(), TRIG_BITS),
            sext(u.cos.val().to_u64(), TRIG_BITS),
        );
        let want = (sin_q16(a), cos_q16(a));
        (got != want)
            .then(|| format!("mismatch: angle {i} = {a}: (sin, cos) {got:?}, expected {want:?}"))
    };
    run_stream(&mut uut, |u| &mut u.clock, cases, LATENCY, apply, check)
}

/// The test bench run: one 96-bit vector per angle, three 32-bit slots: the angle and the
/// expected sine and cosine (two's complement, TRIG_BITS).
pub fn bench(cases: &[Case]) -> Bench {
    let vectors = cases
        .iter()
        .map(|&a| {
            hex_slots(&[
                u64::from(a),
                wrap(sin_q16(a), TRIG_BITS),
                wrap(cos_q16(a), TRIG_BITS),
            ])
        })
        .collect();
    Bench {
        top: MODULE,
        rtl: verilog(),
        tb_name: "tb_sincos",
        tb_text: include_str!("../tb_sincos.v"),
        vectors,
        params: vec![
            ("LATENCY", LATENCY.to_string()),
            ("ANGLE_BITS", ANGLE_BITS.to_string()),
            ("TRIG_BITS", TRIG_BITS.to_string()),
        ],
        args: Vec::new(),
        defines: Vec::new(),
        cases: cases.len(),
        // the middle angle's expected cosine, slot 2
        probe: Some(Probe {
            entry: cases.len() / 2,
            bit: 64,
            case: cases.len() / 2,
        }),
    }
}

crate::cosim_contract!(SinCos, "sincos", aliases: [], clocks: |cases| clocks(cases.len()));
