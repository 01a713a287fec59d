//! Co-simulation of the sorter against `grip_model::sampling::sort_order`.

use super::{verilog, MODULE};
use crate::blocks::sorter::{sort_cycles, Sorter, CAPACITY};
use crate::sim::cycle;
use crate::verify::bench::{hex_slots, Bench, Probe};
use crate::verify::Outcome;
use grip_model::fixed::{RATIO_BITS, SAMPLE_COUNT_BITS, SAMPLE_INDEX_BITS};
use grip_model::sampling::sort_order;
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;

/// The weights of one iteration (Q1.16; any 17-bit value).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Case {
    pub weights: Vec<u32>,
}

impl Case {
    /// The model's order: (sample index, weight) by rank.
    pub fn expected(&self) -> Vec<(u32, u32)> {
        sort_order(&self.weights)
            .into_iter()
            .map(|i| (i, self.weights[i as usize]))
            .collect()
    }
}

/// Edge cases first (one sample, a full buffer of random weights, all zero, all equal, one
/// dominant weight, only two values, the largest 17-bit words), then random iterations with
/// many ties: weights drawn from a few hundred levels, as inlier ratios of small frames give.
pub fn cases(n: usize, seed: u64) -> Vec<Case> {
    let mut r = SplitMix64::new(seed);
    let mut v = Vec::with_capacity(n);
    for k in 0..n {
        let m = match k {
            0 => 1,
            1 | 6 => CAPACITY,
            _ => 1 + (r.next_u64() % 700) as usize,
        };
        let mut rand = |n: u64| (r.next_u64() % n) as u32;
        let weights = match k {
            2 => vec![0; m],
            3 => vec![32_768; m],
            4 => {
                let mut w = vec![0; m];
                w[m / 2] = 65_536;
                w
            }
            5 => (0..m)
                .map(|_| if rand(2) == 0 { 0 } else { 65_536 })
                .collect(),
            6 => (0..m).map(|_| 0x1FFFF - rand(3)).collect(),
            _ => {
                let levels = 1 + rand(400);
                (0..m)
                    .map(|_| rand(u64::from(levels)) * 65_536 / levels.max(1))
                    .collect()
            }
        };
        v.push(Case { weights });
    }
    v
}

pub fn circuit() -> Sorter {
    let mut uut = Sorter::default();
    uut.connect_all();
    uut
}

fn tick(uut: &mut Sorter) {
    cycle(uut, |u| &mut u.clock);
}

/// Sort `weights` in the rust-hdl circuit: the order read back and the clocks from `start` to
/// `done`.
pub fn simulate(uut: &mut Sorter, weights: &[u32]) -> (Vec<(u32, u32)>, u64) {
    for (i, &w) in weights.iter().enumerate() {
        uut.w_we.next = true;
        uut.w_addr.next = (i as u64).to_bits();
        uut.w_data.next = u64::from(w).to_bits();
        tick(uut);
    }
    uut.w_we.next = false;
    uut.samples.next = (weights.len() as u64).to_bits();
    uut.start.next = true;
    tick(uut);
    uut.start.next = false;
    let mut clocks = 1;
    let limit = 2 * sort_cycles(weights.len());
    while !uut.done.val() && clocks < limit {
        tick(uut);
        clocks += 1;
    }
    let mut out = Vec::with_capacity(weights.len());
    for r in 0..weights.len() {
        uut.rank.next = (r as u64).to_bits();
        tick(uut);
        out.push((
            uut.index.val().to_u64() as u32,
            uut.weight.val().to_u64() as u32,
        ));
    }
    (out, clocks)
}

pub fn run_rust_hdl(cases: &[Case]) -> Outcome {
    let mut uut = circuit();
    let mut cycles = 0;
    for (i, k) in cases.iter().enumerate() {
        let (got, clocks) = simulate(&mut uut, &k.weights);
        cycles += clocks;
        let want = k.expected();
        let m = want.len();
        let bad = (0..m).find(|&r| got[r] != want[r]);
        if bad.is_some() || clocks != sort_cycles(m) {
            let what = match bad {
                Some(r) => format!("rank {r}: {:?}, expected {:?}", got[r], want[r]),
                None => format!("done after {clocks} clocks, expected {}", sort_cycles(m)),
            };
            return Outcome::failed(
                i,
                cases.len(),
                cycles,
                format!("mismatch: case {i} (M = {m}): {what}"),
            );
        }
    }
    Outcome::all(cases.len(), cycles)
}

/// The test bench run: 32-bit words, per case M, the M weights, then the M expected entries
/// `{index, weight}` (the weight in the low [`RATIO_BITS`]).
pub fn bench(cases: &[Case]) -> Bench {
    let mut vectors = String::new();
    let mut words = 0;
    // the first expected rank of the middle case (or of a later one, if it has no samples)
    let mut probe = None;
    for (c, k) in cases.iter().enumerate() {
        if probe.is_none() && c >= cases.len() / 2 && !k.weights.is_empty() {
            probe = Some(Probe {
                entry: words + 1 + k.weights.len(),
                bit: 0,
                case: c,
            });
        }
        vectors += &hex_slots(&[k.weights.len() as u64]);
        for &w in &k.weights {
            vectors += &hex_slots(&[u64::from(w)]);
        }
        for (i, w) in k.expected() {
            vectors += &hex_slots(&[(u64::from(i) << RATIO_BITS) | u64::from(w)]);
        }
        words += 1 + 2 * k.weights.len();
    }
    Bench {
        top: MODULE,
        rtl: verilog(),
        tb_name: "tb_sorter",
        tb_text: include_str!("tb_sorter.v"),
        vectors,
        params: vec![
            ("RATIO_BITS", RATIO_BITS.to_string()),
            ("SAMPLE_INDEX_BITS", SAMPLE_INDEX_BITS.to_string()),
            ("SAMPLE_COUNT_BITS", SAMPLE_COUNT_BITS.to_string()),
        ],
        args: Vec::new(),
        defines: Vec::new(),
        cases: cases.len(),
        probe,
    }
}

crate::cosim_contract!(
    Sorter,
    "sorter",
    aliases: ["sort"],
    clocks: |cases| cases.iter().map(|k| sort_cycles(k.weights.len())).sum(),
);
