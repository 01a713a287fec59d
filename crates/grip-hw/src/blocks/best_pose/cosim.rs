//! The best pose against the model's rule (`grip_model::sampling::FixedEngine::run`: after each
//! iteration the iteration's highest weight, at its lowest sample index, replaces the best when
//! it is strictly higher), applied after every weighed sample to the iterations so far, the last
//! one partly weighed. Per case a run: a `clear`, then per iteration its samples in a launch
//! order, each `weighed`, its pose on the inputs the clock after, and a `next_iteration`. The
//! best weight and all six pose fields are compared after every sample.

use super::{verilog, BestPose, MODULE};
use crate::sim::cycle;
use crate::verify::bench::{hex_slots, Bench, Probe};
use crate::verify::Outcome;
use grip_model::fixed::{ANGLE_BITS, RATIO_BITS, RATIO_ONE, SAMPLE_INDEX_BITS, TRANSLATION_BITS};
use grip_model::rng::DOF;
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;

/// A sample as weighed: its index, weight and pose (the six fields as the load stream holds
/// them: three translations, three angles).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Sample {
    pub slot: u32,
    pub weight: u32,
    pub pose: [u32; DOF],
}

/// One run: its iterations' samples, each in its launch order.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Case {
    pub iterations: Vec<Vec<Sample>>,
}

/// (weight, pose) of the best.
pub type Best = (u32, [u32; DOF]);

impl Case {
    /// The model's best after every sample, in the order they are weighed.
    pub fn expected(&self) -> Vec<Best> {
        let mut before: Option<Best> = None;
        let mut out = Vec::new();
        for it in &self.iterations {
            // the iteration's best so far: highest weight, lowest index
            let mut this: Option<&Sample> = None;
            for s in it {
                if this.is_none_or(|b| {
                    s.weight > b.weight || (s.weight == b.weight && s.slot < b.slot)
                }) {
                    this = Some(s);
                }
                let b = this.expect("a sample");
                let best = match before {
                    Some(p) if b.weight <= p.0 => p,
                    _ => (b.weight, b.pose),
                };
                out.push(best);
            }
            let b = this.expect("an iteration has samples");
            if before.is_none_or(|p| b.weight > p.0) {
                before = Some((b.weight, b.pose));
            }
        }
        out
    }

    fn samples(&self) -> usize {
        self.iterations.iter().map(Vec::len).sum()
    }

    /// Clocks the case takes: the clear, two per sample, one per iteration's end.
    pub fn clocks(&self) -> u64 {
        (1 + 2 * self.samples() + self.iterations.len()) as u64
    }
}

fn mask(bits: usize) -> u32 {
    ((1u64 << bits) - 1) as u32
}

/// A random pose, its fields at their widths.
fn pose(rng: &mut SplitMix64) -> [u32; DOF] {
    std::array::from_fn(|d| {
        let bits = if d < 3 { TRANSLATION_BITS } else { ANGLE_BITS };
        rng.next_u64() as u32 & mask(bits)
    })
}

/// An iteration of `m` samples in a random launch order, weights from `weight`.
fn iteration(
    rng: &mut SplitMix64,
    m: usize,
    mut weight: impl FnMut(&mut SplitMix64) -> u32,
) -> Vec<Sample> {
    let mut order: Vec<u32> = (0..m as u32).collect();
    for i in (1..m).rev() {
        order.swap(i, (rng.next_u64() % (i as u64 + 1)) as usize);
    }
    order
        .into_iter()
        .map(|slot| Sample {
            slot,
            weight: weight(rng),
            pose: pose(rng),
        })
        .collect()
}

/// `n` cases from `seed`: equal weights everywhere (the first iteration's lowest index wins and
/// later equal ones never replace it), weights that only fall, the largest weight and index,
/// then random runs of 1-6 iterations of 1-40 samples, weights from a few values (ties) or the
/// whole range.
pub fn cases(n: usize, seed: u64) -> Vec<Case> {
    let mut rng = SplitMix64::new(seed);
    let mut v = Vec::with_capacity(n);
    for c in 0..n {
        let iterations = match c {
            0 => (0..3).map(|_| iteration(&mut rng, 8, |_| 500)).collect(),
            1 => {
                let mut w = RATIO_ONE;
                (0..3)
                    .map(|_| {
                        iteration(&mut rng, 6, |_| {
                            w -= 7;
                            w
                        })
                    })
                    .collect()
            }
            2 => {
                let mut it = iteration(&mut rng, 4, |_| 0);
                it.push(Sample {
                    slot: mask(SAMPLE_INDEX_BITS),
                    weight: mask(RATIO_BITS),
                    pose: pose(&mut rng),
                });
                vec![it, iteration(&mut rng, 3, |_| mask(RATIO_BITS))]
            }
            _ => {
                let ties = rng.next_u64().is_multiple_of(2);
                let iterations = 1 + (rng.next_u64() % 6) as usize;
                (0..iterations)
                    .map(|_| {
                        let m = 1 + (rng.next_u64() % 40) as usize;
                        iteration(&mut rng, m, |r| {
                            if ties {
                                1_000 * (r.next_u64() % 4) as u32
                            } else {
                                r.next_u64() as u32 & mask(RATIO_BITS)
                            }
                        })
                    })
                    .collect()
            }
        };
        v.push(Case { iterations });
    }
    v
}

/// The best pose with its ports connected.
pub fn circuit() -> BestPose {
    let mut uut = BestPose::default();
    uut.connect_all();
    uut
}

fn tick(uut: &mut BestPose) {
    cycle(uut, |u| &mut u.clock);
}

fn outputs(uut: &BestPose) -> Best {
    (
        uut.best_weight.val().to_u64() as u32,
        [
            uut.best_tx.val().to_u64() as u32,
            uut.best_ty.val().to_u64() as u32,
            uut.best_tz.val().to_u64() as u32,
            uut.best_roll.val().to_u64() as u32,
            uut.best_pitch.val().to_u64() as u32,
            uut.best_yaw.val().to_u64() as u32,
        ],
    )
}

/// The cases stepped through the rust-hdl circuit.
pub fn run_rust_hdl(cases: &[Case]) -> Outcome {
    let mut uut = circuit();
    let mut clocks = 0;
    for (c, k) in cases.iter().enumerate() {
        let mut want = k.expected().into_iter();
        uut.clear.next = true;
        tick(&mut uut);
        uut.clear.next = false;
        clocks += 1;
        for (i, it) in k.iterations.iter().enumerate() {
            for (j, s) in it.iter().enumerate() {
                uut.weighed.next = true;
                uut.weight.next = u64::from(s.weight).to_bits();
                uut.slot.next = u64::from(s.slot).to_bits();
                tick(&mut uut);
                uut.weighed.next = false;
                uut.tx.next = u64::from(s.pose[0]).to_bits();
                uut.ty.next = u64::from(s.pose[1]).to_bits();
                uut.tz.next = u64::from(s.pose[2]).to_bits();
                uut.roll.next = u64::from(s.pose[3]).to_bits();
                uut.pitch.next = u64::from(s.pose[4]).to_bits();
                uut.yaw.next = u64::from(s.pose[5]).to_bits();
                tick(&mut uut);
                clocks += 2;
                let (got, expect) = (outputs(&uut), want.next().expect("one per sample"));
                if got != expect {
                    return Outcome::failed(
                        c,
                        cases.len(),
                        clocks,
                        format!("mismatch: case {c} iteration {i} sample {j}: {got:?}, expected {expect:?}"),
                    );
                }
            }
            uut.next_iteration.next = true;
            tick(&mut uut);
            uut.next_iteration.next = false;
            clocks += 1;
        }
    }
    Outcome::all(cases.len(), clocks)
}

/// Words per sample in the vectors: index, weight, the pose, the expected weight and pose.
const SAMPLE_WORDS: usize = 2 + 2 * DOF + 1;

/// The test bench run: 32-bit words, per case its iteration count, per iteration its sample
/// count, per sample the index, the weight, the six pose fields, then the expected best weight
/// and pose.
pub fn bench(cases: &[Case]) -> Bench {
    let mut vectors = String::new();
    let mut words = 0;
    let mut probe = None;
    for (c, k) in cases.iter().enumerate() {
        let mut want = k.expected().into_iter();
        vectors += &hex_slots(&[k.iterations.len() as u64]);
        words += 1;
        for it in &k.iterations {
            vectors += &hex_slots(&[it.len() as u64]);
            words += 1;
            for s in it {
                if probe.is_none() && c >= cases.len() / 2 {
                    // the middle case's first expected tx
                    probe = Some(Probe {
                        entry: words + 2 + DOF + 1,
                        bit: 0,
                        case: c,
                    });
                }
                let (w, p) = want.next().expect("one per sample");
                vectors += &hex_slots(&[u64::from(s.slot)]);
                vectors += &hex_slots(&[u64::from(s.weight)]);
                for f in s.pose {
                    vectors += &hex_slots(&[u64::from(f)]);
                }
                vectors += &hex_slots(&[u64::from(w)]);
                for f in p {
                    vectors += &hex_slots(&[u64::from(f)]);
                }
                words += SAMPLE_WORDS;
            }
        }
    }
    Bench {
        top: MODULE,
        rtl: verilog(),
        tb_name: "tb_best_pose",
        tb_text: include_str!("tb_best_pose.v"),
        vectors,
        params: vec![
            ("RATIO_BITS", RATIO_BITS.to_string()),
            ("SAMPLE_INDEX_BITS", SAMPLE_INDEX_BITS.to_string()),
            ("TRANSLATION_BITS", TRANSLATION_BITS.to_string()),
            ("ANGLE_BITS", ANGLE_BITS.to_string()),
        ],
        args: Vec::new(),
        defines: Vec::new(),
        cases: cases.len(),
        probe,
    }
}

crate::cosim_contract!(
    BestPose,
    "best_pose",
    aliases: [],
    clocks: |cases| cases.iter().map(Case::clocks).sum(),
);
