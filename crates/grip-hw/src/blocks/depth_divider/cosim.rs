//! Co-simulation of the depth divider against the model's depth
//! (`grip_model::raster::TriangleSetup::depth_from_s`, [`depth`] on every input): one input per
//! clock, every output [`LATENCY`] clocks later.

use super::{depth, verilog, DepthDivider, LATENCY, MODULE, S_BITS, TAG_BITS};
use crate::verify::bench::{hex_slots, Bench, Probe};
use crate::verify::stream::{run_stream, stream_clocks};
use crate::verify::Outcome;
use grip_model::fixed::{AREA_BITS, DEPTH_BITS};
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;

/// One clock's input: D, S, whether it is valid, and the tag carried along.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Case {
    pub d: u64,
    pub s: u64,
    pub valid: bool,
    pub tag: u64,
}

const D_MAX: u64 = (1 << AREA_BITS) - 1;
const S_MAX: u64 = (1 << S_BITS) - 1;
const TAG_MAX: u64 = (1 << TAG_BITS) - 1;

/// The D that puts `num = D 2^30 + S/2` nearest below `q S` (the quotient's boundary at q).
fn d_for_quotient(q: u64, s: u64) -> u64 {
    let target = u128::from(q) * u128::from(s);
    let half = u128::from(s >> 1);
    (target.saturating_sub(half) >> 30).min(u128::from(D_MAX)) as u64
}

/// The edge cases first (S = 0, the largest operands, D = 0 and 1), then operands around the
/// saturation boundary (q = 65,535 and 65,536), the clamp to 1 (q = 0, 1, 2) and in between,
/// then random ones: in the range a triangle produces (D < 2^33, 0 < S < 2^57, S
/// log-uniform), with quotients spread over the 16 bits, and any. One input in four is not
/// valid (its output is not valid and `out_tag` keeps the last valid tag).
pub fn cases(n: usize, seed: u64) -> Vec<Case> {
    let mut r = SplitMix64::new(seed);
    let mut v: Vec<(u64, u64)> = vec![
        (0, 0),
        (D_MAX, 0),
        (0, 1),
        (1, 1),
        (0, S_MAX),
        (D_MAX, S_MAX),
        (D_MAX, 1),
        (1, S_MAX),
        ((1 << 33) - 1, (1 << 57) - 1),
    ];
    for q in [
        0u64, 1, 2, 3, 255, 256, 32_768, 65_534, 65_535, 65_536, 65_537,
    ] {
        for _ in 0..6 {
            let s = (r.next_u64() >> (r.next_u64() % 60)).clamp(1, S_MAX);
            let d = d_for_quotient(q, s);
            for dd in [d.saturating_sub(1), d, d + 1, d + 2] {
                v.push((dd.min(D_MAX), s));
            }
        }
    }
    while v.len() < n {
        let k = v.len() % 3;
        v.push(match k {
            0 => (
                r.next_u64() % (1 << 33),
                ((r.next_u64() >> 7) >> (r.next_u64() % 50)).max(1),
            ),
            1 => {
                let s = ((r.next_u64() >> 7) >> (r.next_u64() % 40)).max(1);
                (d_for_quotient(r.next_u64() % 70_000, s), s)
            }
            _ => (r.next_u64() & D_MAX, r.next_u64() & S_MAX),
        });
    }
    v.truncate(n);
    v.into_iter()
        .map(|(d, s)| Case {
            d,
            s,
            valid: !r.next_u64().is_multiple_of(4),
            tag: r.next_u64() & TAG_MAX,
        })
        .collect()
}

/// The expected outputs of each input: valid, the tag `out_tag` holds (the last valid input's,
/// 0 before any), and the depth.
pub fn expected(cases: &[Case]) -> Vec<(bool, u64, u64)> {
    let mut held = 0;
    cases
        .iter()
        .map(|k| {
            if k.valid {
                held = k.tag;
            }
            (k.valid, held, depth(k.d, k.s))
        })
        .collect()
}

/// Clocks from the first input to the last output.
fn clocks(n: usize) -> u64 {
    stream_clocks(n, LATENCY)
}

/// Step the rust-hdl divider through `cases`, one per clock, checking every output
/// [`LATENCY`] clocks after its input.
pub fn run_rust_hdl(cases: &[Case]) -> Outcome {
    let mut uut = DepthDivider::default();
    uut.connect_all();
    let want = expected(cases);
    let apply = |u: &mut DepthDivider, c: Option<&Case>| match c {
        Some(c) => {
            u.d.next = c.d.to_bits();
            u.s.next = c.s.to_bits();
            u.in_valid.next = c.valid;
            u.tag.next = c.tag.to_bits();
        }
        None => u.in_valid.next = false,
    };
    let check = |u: &DepthDivider, i: usize| {
        let got = (
            u.out_valid.val(),
            u.out_tag.val().to_u64(),
            u.depth.val().to_u64(),
        );
        (got != want[i]).then(|| {
            format!(
                "mismatch: input {i} {:?}: (valid, tag, depth) {got:?}, expected {:?}",
                cases[i], want[i]
            )
        })
    };
    run_stream(&mut uut, |u| &mut u.clock, cases, LATENCY, apply, check)
}

/// The test bench run: one 256-bit vector per input, eight 32-bit slots: D's low and high
/// words, S's low and high words, {valid, tag}, the expected {valid, tag}, the expected depth,
/// and a spare slot.
pub fn bench(cases: &[Case]) -> Bench {
    let vectors = cases
        .iter()
        .zip(expected(cases))
        .map(|(c, (valid, tag, z))| {
            let flagged = |v: bool, t: u64| (u64::from(v) << TAG_BITS) | t;
            hex_slots(&[
                c.d & 0xFFFF_FFFF,
                c.d >> 32,
                c.s & 0xFFFF_FFFF,
                c.s >> 32,
                flagged(c.valid, c.tag),
                flagged(valid, tag),
                z,
                0,
            ])
        })
        .collect();
    Bench {
        top: MODULE,
        rtl: verilog(),
        tb_name: "tb_depth_divider",
        tb_text: include_str!("tb_depth_divider.v"),
        vectors,
        params: vec![
            ("LATENCY", LATENCY.to_string()),
            ("AREA_BITS", AREA_BITS.to_string()),
            ("S_BITS", S_BITS.to_string()),
            ("TAG_BITS", TAG_BITS.to_string()),
            ("DEPTH_BITS", DEPTH_BITS.to_string()),
        ],
        args: Vec::new(),
        defines: Vec::new(),
        cases: cases.len(),
        // the middle input's expected depth, slot 6
        probe: Some(Probe {
            entry: cases.len() / 2,
            bit: 6 * 32,
            case: cases.len() / 2,
        }),
    }
}

crate::cosim_contract!(
    DepthDivider,
    "depth_divider",
    aliases: [],
    clocks: |cases| clocks(cases.len()),
);
