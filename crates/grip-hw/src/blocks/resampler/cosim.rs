//! Co-simulation of the resampler against `grip_model::sampling::Resampler` and the model's
//! resampling stream (`Xorshift32::below`).

use super::{verilog, MODULE};
use crate::blocks::resampler::{Resampler, CAPACITY, DRAW_OVERHEAD, STEP};
use crate::sim::cycle;
use crate::verify::bench::{hex_slots, Bench, Probe};
use crate::verify::Outcome;
use grip_model::fixed::{RATIO_BITS, SAMPLE_COUNT_BITS, SAMPLE_INDEX_BITS};
use grip_model::rng::Xorshift32;
use grip_model::sampling::Resampler as Model;
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;

/// One iteration's resampling: the weights (unsorted, by sample) and the stream's seed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Case {
    pub weights: Vec<u32>,
    pub seed: u32,
}

/// What the model does with a case.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Expected {
    /// Sorted entries (sample index, weight), the order they are pushed in.
    pub pushes: Vec<(u32, u32)>,
    /// Parent of each slot.
    pub parents: Vec<u32>,
    /// Clocks the circuit is busy: the model's reads per draw plus the draw overhead.
    pub cycles: u64,
}

impl Case {
    pub fn expected(&self) -> Expected {
        let rs = Model::new(&self.weights, STEP);
        let mut stream = Xorshift32(self.seed);
        let total = rs.total();
        let mut cycles = 0;
        let parents = (0..self.weights.len())
            .map(|_| {
                let (p, reads) = rs.search(stream.below(total));
                cycles += u64::from(reads) + DRAW_OVERHEAD;
                p
            })
            .collect();
        Expected {
            pushes: rs
                .order
                .iter()
                .map(|&i| (i, self.weights[i as usize]))
                .collect(),
            parents,
            cycles,
        }
    }
}

/// Edge cases first (one sample, a full buffer, all zero, all equal, one dominant weight, M not
/// a multiple of the step, the largest 17-bit weights), then random iterations: peaked weights
/// (as a converging sampler gives) and flat ones.
pub fn cases(n: usize, seed: u64) -> Vec<Case> {
    let mut r = SplitMix64::new(seed);
    let mut v = Vec::with_capacity(n);
    for k in 0..n {
        let m = match k {
            0 => 1,
            1 | 7 => CAPACITY,
            5 => 33,
            _ => 1 + (r.next_u64() % 700) as usize,
        };
        let mut rand = |n: u64| (r.next_u64() % n) as u32;
        let weights = match k {
            2 => vec![0; m],
            3 => vec![40_000; m],
            4 => {
                let mut w = vec![0; m];
                w[m - 1] = 65_536;
                w
            }
            7 => (0..m).map(|_| 0x1FFFF - rand(5)).collect(),
            _ if k % 2 == 0 => (0..m).map(|_| rand(65_537)).collect(),
            _ => (0..m)
                .map(|_| {
                    let x = rand(65_537);
                    ((u64::from(x) * u64::from(x) / 65_536) * u64::from(x) / 65_536) as u32
                })
                .collect(),
        };
        // xorshift32 needs a non-zero state
        let seed = rand(u64::from(u32::MAX)) + 1;
        v.push(Case { weights, seed });
    }
    v
}

pub fn circuit() -> Resampler {
    let mut uut = Resampler::default();
    uut.connect_all();
    uut
}

fn tick(uut: &mut Resampler) {
    cycle(uut, |u| &mut u.clock);
}

/// Load and draw one case in the rust-hdl circuit: the parents and the busy clocks.
pub fn simulate(uut: &mut Resampler, seed: u32, pushes: &[(u32, u32)]) -> (Vec<u32>, u64) {
    uut.samples.next = (pushes.len() as u64).to_bits();
    uut.seed_load.next = true;
    uut.seed.next = u64::from(seed).to_bits();
    uut.clear.next = true;
    tick(uut);
    uut.seed_load.next = false;
    uut.clear.next = false;
    for &(i, w) in pushes {
        uut.push.next = true;
        uut.push_index.next = u64::from(i).to_bits();
        uut.push_weight.next = u64::from(w).to_bits();
        tick(uut);
    }
    uut.push.next = false;
    uut.start.next = true;
    tick(uut);
    uut.start.next = false;
    let mut parents = Vec::with_capacity(pushes.len());
    let mut clocks = 0u64;
    let limit = 80 * pushes.len() as u64 + 100;
    while uut.busy.val() && clocks < limit {
        if uut.parent_valid.val() {
            parents.push(uut.parent.val().to_u64() as u32);
        }
        tick(uut);
        clocks += 1;
    }
    (parents, clocks)
}

pub fn run_rust_hdl(cases: &[Case]) -> Outcome {
    let mut uut = circuit();
    let mut cycles = 0;
    for (i, k) in cases.iter().enumerate() {
        let want = k.expected();
        let (got, clocks) = simulate(&mut uut, k.seed, &want.pushes);
        cycles += clocks;
        let bad = (0..want.parents.len()).find(|&s| got.get(s) != Some(&want.parents[s]));
        if bad.is_some() || got.len() != want.parents.len() || clocks != want.cycles {
            let what = match bad {
                Some(s) => format!(
                    "slot {s}: parent {:?}, expected {}",
                    got.get(s),
                    want.parents[s]
                ),
                None => format!(
                    "{} parents in {clocks} clocks, expected {} in {}",
                    got.len(),
                    want.parents.len(),
                    want.cycles
                ),
            };
            return Outcome::failed(
                i,
                cases.len(),
                cycles,
                format!("mismatch: case {i} (M = {}): {what}", k.weights.len()),
            );
        }
    }
    Outcome::all(cases.len(), cycles)
}

/// The test bench run: 32-bit words, per case M, the seed, the expected busy clocks, the M
/// sorted entries `{index, weight}` (the weight in the low [`RATIO_BITS`]), then the M expected parents.
pub fn bench(cases: &[Case]) -> Bench {
    let mut vectors = String::new();
    let mut words = 0;
    // the middle case's expected busy clocks
    let mut probe = None;
    for (c, k) in cases.iter().enumerate() {
        if c == cases.len() / 2 {
            probe = Some(Probe {
                entry: words + 2,
                bit: 0,
                case: c,
            });
        }
        let want = k.expected();
        vectors += &hex_slots(&[k.weights.len() as u64]);
        vectors += &hex_slots(&[u64::from(k.seed)]);
        vectors += &hex_slots(&[want.cycles]);
        for (i, w) in &want.pushes {
            vectors += &hex_slots(&[(u64::from(*i) << RATIO_BITS) | u64::from(*w)]);
        }
        for p in &want.parents {
            vectors += &hex_slots(&[u64::from(*p)]);
        }
        words += 3 + 2 * k.weights.len();
    }
    Bench {
        top: MODULE,
        rtl: verilog(),
        tb_name: "tb_resampler",
        tb_text: include_str!("tb_resampler.v"),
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
    Resampler,
    "resampler",
    aliases: ["resample"],
    clocks: |cases| cases.iter().map(|k| k.expected().cycles).sum(),
);
