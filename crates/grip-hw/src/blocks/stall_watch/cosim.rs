//! The stall watch against `grip_model::sampling::StallWatch`: per case a `start`, then one
//! `check` per best weight [`SETTLE_CLOCKS`] clocks apart, `stalls` compared at every check
//! (the watch goes on after a stall, so every check of a case is compared).

use super::{verilog, StallWatch, MODULE, SETTLE_CLOCKS};
use crate::sim::cycle;
use crate::verify::bench::{hex_slots, Bench, Probe};
use crate::verify::Outcome;
use grip_model::fixed::{MAX_PATIENCE, PATIENCE_BITS, RATIO_BITS, RATIO_ONE};
use grip_model::sampling::{StallRule, StallWatch as Model};
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;

/// Words of a case's header: checks, patience, minimum gain.
const HEADER_WORDS: usize = 3;

/// One run: the rule, and the best-so-far weight at each check.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Case {
    pub rule: StallRule,
    pub bests: Vec<u32>,
}

impl Case {
    /// The model's verdict at each check.
    pub fn expected(&self) -> Vec<bool> {
        let mut watch = Model::<u32>::default();
        self.bests
            .iter()
            .map(|&b| watch.stalls(b, &self.rule))
            .collect()
    }

    /// Clocks the case takes: the start, then per check the settling clocks before it and itself.
    pub fn clocks(&self) -> u64 {
        1 + (self.bests.len() * SETTLE_CLOCKS) as u64
    }
}

/// A best-so-far sequence of `n` weights: rises of 0 to `step` (none in about half the checks).
fn rising(rng: &mut SplitMix64, n: usize, step: u32) -> Vec<u32> {
    let mut w = (rng.next_u64() % u64::from(RATIO_ONE / 2)) as u32;
    (0..n)
        .map(|_| {
            if rng.next_u64().is_multiple_of(2) {
                w = (w + (rng.next_u64() % u64::from(step + 1)) as u32).min(RATIO_ONE);
            }
            w
        })
        .collect()
}

/// `n` cases from `seed`: the rule off, the largest patience past the count's saturation, a
/// gain of 1.0 (nothing is progress after a first best of 0), a patience of 1 and a gain of 0,
/// the largest weight and gain (the 18-bit threshold), then random rules and rising weights.
pub fn cases(n: usize, seed: u64) -> Vec<Case> {
    let edges = [
        Case {
            rule: StallRule::OFF,
            bests: vec![0, 0, 5, 5, 5],
        },
        Case {
            rule: StallRule {
                patience: MAX_PATIENCE,
                min_gain_q16: 3,
            },
            bests: vec![100; 260],
        },
        Case {
            rule: StallRule {
                patience: 3,
                min_gain_q16: RATIO_ONE,
            },
            bests: vec![0, 1_000, RATIO_ONE, RATIO_ONE, RATIO_ONE],
        },
        Case {
            rule: StallRule {
                patience: 1,
                min_gain_q16: 0,
            },
            bests: vec![0, 1, 1, 2, 2, 2, 3],
        },
        Case {
            rule: StallRule {
                patience: 2,
                min_gain_q16: RATIO_ONE - 1,
            },
            bests: vec![RATIO_ONE - 1, RATIO_ONE, RATIO_ONE, RATIO_ONE],
        },
    ];
    let mut rng = SplitMix64::new(seed);
    let mut v: Vec<Case> = edges.into_iter().take(n).collect();
    while v.len() < n {
        let patience = (rng.next_u64() % 9) as u32;
        let min_gain_q16 = (rng.next_u64() % 2_000) as u32;
        let len = 1 + (rng.next_u64() % 40) as usize;
        let bests = rising(&mut rng, len, 3 * min_gain_q16 + 1);
        v.push(Case {
            rule: StallRule {
                patience,
                min_gain_q16,
            },
            bests,
        });
    }
    v
}

/// The stall watch with its ports connected.
pub fn circuit() -> StallWatch {
    let mut uut = StallWatch::default();
    uut.connect_all();
    uut
}

fn tick(uut: &mut StallWatch) {
    cycle(uut, |u| &mut u.clock);
}

/// The cases stepped through the rust-hdl circuit.
pub fn run_rust_hdl(cases: &[Case]) -> Outcome {
    let mut uut = circuit();
    let mut clocks = 0;
    for (c, k) in cases.iter().enumerate() {
        let want = k.expected();
        uut.patience.next = u64::from(k.rule.patience).to_bits();
        uut.min_gain.next = u64::from(k.rule.min_gain_q16).to_bits();
        uut.start.next = true;
        tick(&mut uut);
        uut.start.next = false;
        clocks += 1;
        for (i, (&best, &stalls)) in k.bests.iter().zip(&want).enumerate() {
            for _ in 1..SETTLE_CLOCKS {
                tick(&mut uut);
            }
            uut.best.next = u64::from(best).to_bits();
            uut.check.next = true;
            assert!(simulate(&mut uut, 200), "logic did not settle");
            let got = uut.stalls.val();
            tick(&mut uut);
            uut.check.next = false;
            clocks += SETTLE_CLOCKS as u64;
            if got != stalls {
                return Outcome::failed(
                    c,
                    cases.len(),
                    clocks,
                    format!(
                        "mismatch: case {c} check {i} (best {best}): stalls {got}, expected {stalls}"
                    ),
                );
            }
        }
    }
    Outcome::all(cases.len(), clocks)
}

/// The test bench run: 32-bit words, per case the header (checks, patience, minimum gain), then
/// per check the best weight and the expected `stalls`.
pub fn bench(cases: &[Case]) -> Bench {
    let mut vectors = String::new();
    let mut words = 0;
    let mut probe = None;
    for (c, k) in cases.iter().enumerate() {
        if probe.is_none() && c >= cases.len() / 2 {
            // the middle case's first verdict
            probe = Some(Probe {
                entry: words + HEADER_WORDS + 1,
                bit: 0,
                case: c,
            });
        }
        for w in [
            k.bests.len() as u64,
            u64::from(k.rule.patience),
            u64::from(k.rule.min_gain_q16),
        ] {
            vectors += &hex_slots(&[w]);
        }
        for (&b, s) in k.bests.iter().zip(k.expected()) {
            vectors += &hex_slots(&[u64::from(b)]);
            vectors += &hex_slots(&[u64::from(s)]);
        }
        words += HEADER_WORDS + 2 * k.bests.len();
    }
    Bench {
        top: MODULE,
        rtl: verilog(),
        tb_name: "tb_stall_watch",
        tb_text: include_str!("tb_stall_watch.v"),
        vectors,
        params: vec![
            ("SETTLE_CLOCKS", SETTLE_CLOCKS.to_string()),
            ("RATIO_BITS", RATIO_BITS.to_string()),
            ("PATIENCE_BITS", PATIENCE_BITS.to_string()),
        ],
        args: Vec::new(),
        defines: Vec::new(),
        cases: cases.len(),
        probe,
    }
}

crate::cosim_contract!(
    StallWatch,
    "stall_watch",
    aliases: [],
    clocks: |cases| cases.iter().map(Case::clocks).sum(),
);
