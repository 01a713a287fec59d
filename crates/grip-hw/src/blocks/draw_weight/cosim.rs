//! Co-simulation of the draw-weight unit against `grip_model::blocks::draw_weight`.
//!
//! The cases are loads (a sharpness and the weights in push order); they become one clock-by-clock
//! stream: a `clear`, the pushes with idle clocks between some of them, the next load. Every
//! clock's inputs carry the outputs expected after that clock's edge: `busy` and `out_valid`
//! every clock, index and draw weight whenever `out_valid` is high.

use super::{verilog, MODULE};
use crate::blocks::draw_weight::{DrawWeight, LATENCY};
use crate::sim::cycle;
use crate::verify::bench::{hex_slots, Bench, Probe};
use crate::verify::Outcome;
use grip_model::fixed::{RATIO_BITS, SAMPLE_INDEX_BITS};
use grip_model::sampling::{draw_weight, MAX_SHARPNESS};
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;

/// One load: the sharpness and the weights in push order (the first is taken as the best).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Case {
    pub sharpness: u32,
    pub weights: Vec<u32>,
}

/// The inputs of one clock and the outputs expected after its edge.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Step {
    pub clear: bool,
    pub push: bool,
    pub index: u32,
    pub weight: u32,
    pub sharpness: u32,
    /// Load the step belongs to (for messages).
    pub case: usize,
    pub busy: bool,
    pub valid: bool,
    pub out_index: u32,
    pub out_weight: u32,
}

const W_MAX: u32 = (1 << RATIO_BITS) - 1;

/// Edge cases first (sharpness 0 passes through, 1 and 255, a load of one, weights at 0, 1.0 and
/// the 17-bit maximum, a later weight above the first, gaps reaching 17 halvings and beyond),
/// then random sorted loads of 1..=64 weights with random sharpness.
pub fn cases(n: usize, seed: u64) -> Vec<Case> {
    let c = |sharpness, weights: &[u32]| Case {
        sharpness,
        weights: weights.to_vec(),
    };
    let mut v = vec![
        c(0, &[65_536, 40_000, 7, 0, W_MAX]),
        c(16, &[65_536, 61_440, 57_344, 32_768, 4_096, 0]),
        c(1, &[W_MAX, 0, 65_536, 1]),
        c(MAX_SHARPNESS, &[50_000, 49_999, 49_744, 49_000, 40_000, 0]),
        c(16, &[30_000]),
        c(16, &[20_000, 30_000, 20_000]),
        c(17, &[65_536, 0, 1, 3_855, 3_856, 3_857]),
    ];
    let mut r = SplitMix64::new(seed);
    let mut below = |n: u64| (r.next_u64() % n) as u32;
    while v.len() < n {
        let sharpness = if below(4) == 0 {
            below(u64::from(MAX_SHARPNESS) + 1)
        } else {
            1 + below(48)
        };
        let m = 1 + below(64) as usize;
        let top = below(65_537);
        let mut weights: Vec<u32> = (0..m)
            .map(|_| top.saturating_sub(below(u64::from(top) / 2 + 2)))
            .collect();
        weights.sort_unstable_by(|a, b| b.cmp(a));
        v.push(Case { sharpness, weights });
    }
    v.truncate(n);
    v
}

/// The clock-by-clock stream of `cases` with the model's expected outputs.
pub fn steps(cases: &[Case], seed: u64) -> Vec<Step> {
    let mut r = SplitMix64::new(seed ^ 0x5EED);
    let mut s: Vec<Step> = Vec::new();
    for (k, case) in cases.iter().enumerate() {
        let base = Step {
            sharpness: case.sharpness,
            case: k,
            ..Step::default()
        };
        s.push(Step {
            clear: true,
            ..base
        });
        for (i, &w) in case.weights.iter().enumerate() {
            // now and then an idle clock between pushes
            while r.next_u64().is_multiple_of(4) {
                s.push(base);
            }
            s.push(Step {
                push: true,
                index: i as u32,
                weight: w,
                ..base
            });
        }
    }
    // drain the pipeline, the sharpness held
    let last = s.last().copied().unwrap_or_default();
    for _ in 0..LATENCY + 1 {
        s.push(Step {
            sharpness: last.sharpness,
            case: last.case,
            ..Step::default()
        });
    }
    // expected outputs: a push of clock t is on the outputs after the edge of clock t + LATENCY - 1
    let lat = LATENCY as usize;
    let first: Vec<u32> = cases
        .iter()
        .map(|c| c.weights.first().copied().unwrap_or(0))
        .collect();
    let pushed: Vec<bool> = s.iter().map(|x| x.push && !x.clear).collect();
    for t in 0..s.len() {
        s[t].busy = (t.saturating_sub(lat - 1)..=t).any(|u| pushed[u]);
        if t + 1 >= lat && pushed[t + 1 - lat] {
            let p = s[t + 1 - lat];
            s[t].valid = true;
            s[t].out_index = p.index;
            s[t].out_weight = draw_weight(p.weight, first[p.case], p.sharpness);
        }
    }
    s
}

/// The unit with its ports connected.
pub fn circuit() -> DrawWeight {
    let mut uut = DrawWeight::default();
    uut.connect_all();
    uut
}

fn describe(t: usize, want: &Step, busy: bool, valid: bool, index: u32, weight: u32) -> String {
    format!(
        "mismatch: case {} clock {t}: busy {busy} valid {valid} index {index} weight {weight:#x}, \
         expected busy {} valid {} index {} weight {:#x}",
        want.case, want.busy, want.valid, want.out_index, want.out_weight
    )
}

/// Step the rust-hdl circuit through the stream of `cases`.
pub fn run_rust_hdl(cases: &[Case]) -> Outcome {
    let mut uut = circuit();
    let stream = steps(cases, cases.len() as u64);
    for (t, st) in stream.iter().enumerate() {
        uut.clear.next = st.clear;
        uut.push.next = st.push;
        uut.push_index.next = u64::from(st.index).to_bits();
        uut.push_weight.next = u64::from(st.weight).to_bits();
        uut.sharpness.next = u64::from(st.sharpness).to_bits();
        cycle(&mut uut, |u| &mut u.clock);
        let (busy, valid) = (uut.busy.val(), uut.out_valid.val());
        let index = uut.out_index.val().to_u64() as u32;
        let weight = uut.out_weight.val().to_u64() as u32;
        let ok = busy == st.busy
            && valid == st.valid
            && (!valid || (index == st.out_index && weight == st.out_weight));
        if !ok {
            return Outcome::failed(
                st.case,
                cases.len(),
                t as u64,
                describe(t, st, busy, valid, index, weight),
            );
        }
    }
    Outcome::all(cases.len(), stream.len() as u64)
}

/// The test bench run: one 224-bit word per clock, seven 32-bit slots: inputs (bit 0 clear, bit
/// 1 push), index, weight, sharpness, expected outputs (bit 0 busy, bit 1 out_valid), expected
/// index, expected draw weight, and the case number in bits 31..8 of the first slot.
pub fn bench(cases: &[Case]) -> Bench {
    let stream = steps(cases, cases.len() as u64);
    let vectors = stream
        .iter()
        .map(|s| {
            hex_slots(&[
                u64::from(s.clear) | u64::from(s.push) << 1 | (s.case as u64) << 8,
                u64::from(s.index),
                u64::from(s.weight),
                u64::from(s.sharpness),
                u64::from(s.busy) | u64::from(s.valid) << 1,
                u64::from(s.out_index),
                u64::from(s.out_weight),
            ])
        })
        .collect();
    Bench {
        top: MODULE,
        rtl: verilog(),
        tb_name: "tb_draw_weight",
        tb_text: include_str!("tb_draw_weight.v"),
        vectors,
        params: vec![
            ("RATIO_BITS", RATIO_BITS.to_string()),
            ("SAMPLE_INDEX_BITS", SAMPLE_INDEX_BITS.to_string()),
        ],
        args: Vec::new(),
        defines: Vec::new(),
        cases: cases.len(),
        probe: Some(probe(&stream, cases.len() / 2)),
    }
}

/// Load `case`'s first expected draw weight (slot 6), or its first clock's expected busy bit
/// (slot 4) if it pushes nothing.
fn probe(stream: &[Step], case: usize) -> Probe {
    let first = stream.iter().position(|s| s.case == case).unwrap_or(0);
    match stream.iter().position(|s| s.case == case && s.valid) {
        Some(entry) => Probe {
            entry,
            bit: 192,
            case,
        },
        None => Probe {
            entry: first,
            bit: 128,
            case: stream[first].case,
        },
    }
}

crate::cosim_contract!(DrawWeight, "draw_weight", aliases: ["draw"]);
