//! Co-simulation of the weight unit against `grip_model::likelihood::weight_q16`.

use super::{verilog, MODULE};
use crate::blocks::weight_unit::{WeightUnit, COUNT_BITS, CYCLES};
use crate::sim::cycle;
use crate::verify::bench::{hex_slots, Bench, Probe};
use crate::verify::Outcome;
use grip_model::fixed::RATIO_BITS;
use grip_model::likelihood::{weight_q16, Alphas, Counts};
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;

/// One sample: its counts, the detection score (Q1.16, may exceed 1.0) and the alphas.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Case {
    pub counts: Counts,
    pub score: u32,
    pub alphas: Alphas,
}

impl Case {
    /// The model's weight.
    pub fn expected(&self) -> u32 {
        weight_q16(&self.counts, self.score, &self.alphas)
    }
}

const COUNT_MAX: u32 = (1 << COUNT_BITS) - 1;
const Q17_MAX: u32 = (1 << RATIO_BITS) - 1;

/// The edge cases first (empty frame, every count at its maximum, num > den, a score above 1.0,
/// alphas at the corners and summing to more than 1.0), then random frames of every size with
/// valid alphas, and one case in eight with inconsistent counts or arbitrary alphas.
pub fn cases(n: usize, seed: u64) -> Vec<Case> {
    let c = |rendered, inliers, edges, edge_inliers| Counts {
        rendered,
        inliers,
        edges,
        edge_inliers,
    };
    let a = |box_score, raw, edge| Alphas {
        box_score,
        raw,
        edge,
    };
    let def = Alphas::default();
    let mut v = vec![
        Case {
            counts: c(0, 0, 0, 0),
            score: 0,
            alphas: def,
        },
        Case {
            counts: c(0, 0, 0, 0),
            score: 65_536,
            alphas: def,
        },
        Case {
            counts: c(COUNT_MAX, COUNT_MAX, COUNT_MAX, COUNT_MAX),
            score: 65_536,
            alphas: def,
        },
        Case {
            counts: c(COUNT_MAX, 1, COUNT_MAX, COUNT_MAX - 1),
            score: Q17_MAX,
            alphas: def,
        },
        Case {
            counts: c(3, 7, 2, 9),
            score: 40_000,
            alphas: def,
        },
        Case {
            counts: c(40_000, 39_999, 1, 0),
            score: 1,
            alphas: a(65_536, 0, 0),
        },
        Case {
            counts: c(1, 1, 1, 1),
            score: 65_536,
            alphas: a(0, 65_536, 0),
        },
        Case {
            counts: c(7, 3, 5, 5),
            score: 65_536,
            alphas: a(Q17_MAX, Q17_MAX, Q17_MAX),
        },
        Case {
            counts: c(65_536, 32_768, 3, 1),
            score: 0,
            alphas: a(0, 0, 65_536),
        },
    ];
    let mut r = SplitMix64::new(seed);
    let mut below = |n: u32| (r.next_u64() % u64::from(n)) as u32;
    while v.len() < n {
        let odd = below(8) == 0;
        // frame sides up to 1024, so up to 2^20 rendered pixels
        let side = 1 + below(1024);
        let rendered = below(side * side + 1);
        let edges = below(rendered.min(4 * side) + 1);
        let (inliers, edge_inliers) = if odd {
            (below(COUNT_MAX + 1), below(COUNT_MAX + 1))
        } else {
            (below(rendered + 1), below(edges + 1))
        };
        let score = if odd {
            below(Q17_MAX + 1)
        } else {
            below(65_537)
        };
        let alphas = if odd {
            a(below(Q17_MAX + 1), below(Q17_MAX + 1), below(Q17_MAX + 1))
        } else {
            let ab = below(65_537);
            let ae = below(65_537 - ab);
            a(ab, 65_536 - ab - ae, ae)
        };
        v.push(Case {
            counts: c(rendered, inliers, edges, edge_inliers),
            score,
            alphas,
        });
    }
    v.truncate(n);
    v
}

/// The unit with its ports connected, ready to step.
pub fn circuit() -> WeightUnit {
    let mut uut = WeightUnit::default();
    uut.connect_all();
    uut
}

fn apply(uut: &mut WeightUnit, k: &Case) {
    uut.rendered.next = u64::from(k.counts.rendered).to_bits();
    uut.inliers.next = u64::from(k.counts.inliers).to_bits();
    uut.edges.next = u64::from(k.counts.edges).to_bits();
    uut.edge_inliers.next = u64::from(k.counts.edge_inliers).to_bits();
    uut.score.next = u64::from(k.score).to_bits();
    uut.alpha_box.next = u64::from(k.alphas.box_score).to_bits();
    uut.alpha_raw.next = u64::from(k.alphas.raw).to_bits();
    uut.alpha_edge.next = u64::from(k.alphas.edge).to_bits();
}

/// Step the rust-hdl circuit through `cases`, one `start` each, checking the weight and that
/// `done` comes exactly [`CYCLES`] clocks after `start`.
pub fn run_rust_hdl(cases: &[Case]) -> Outcome {
    let mut uut = circuit();
    let mut cycles = 0u64;
    for (i, k) in cases.iter().enumerate() {
        apply(&mut uut, k);
        uut.start.next = true;
        cycle(&mut uut, |u| &mut u.clock);
        uut.start.next = false;
        let mut lat = 1;
        while !uut.done.val() && lat <= 2 * CYCLES {
            cycle(&mut uut, |u| &mut u.clock);
            lat += 1;
        }
        cycles += u64::from(lat);
        let got = uut.weight.val().to_u64() as u32;
        let want = k.expected();
        if !uut.done.val() || lat != CYCLES || got != want {
            return Outcome::failed(
                i,
                cases.len(),
                cycles,
                format!(
                    "mismatch: case {i} {k:?}: weight {got:#x} after {lat} clocks, \
                     expected {want:#x} after {CYCLES}"
                ),
            );
        }
    }
    Outcome::all(cases.len(), cycles)
}

/// The test bench run: one 288-bit vector per case, nine 32-bit slots: rendered, inliers, edges,
/// edge_inliers, score, alpha_box, alpha_raw, alpha_edge, expected weight.
pub fn bench(cases: &[Case]) -> Bench {
    let vectors = cases
        .iter()
        .map(|k| {
            hex_slots(
                &[
                    k.counts.rendered,
                    k.counts.inliers,
                    k.counts.edges,
                    k.counts.edge_inliers,
                    k.score,
                    k.alphas.box_score,
                    k.alphas.raw,
                    k.alphas.edge,
                    k.expected(),
                ]
                .map(u64::from),
            )
        })
        .collect();
    Bench {
        top: MODULE,
        rtl: verilog(),
        tb_name: "tb_weight_unit",
        tb_text: include_str!("tb_weight_unit.v"),
        vectors,
        params: vec![
            ("LATENCY", CYCLES.to_string()),
            ("RATIO_BITS", RATIO_BITS.to_string()),
        ],
        args: Vec::new(),
        defines: Vec::new(),
        cases: cases.len(),
        // the middle case's expected weight, slot 8
        probe: Some(Probe {
            entry: cases.len() / 2,
            bit: 256,
            case: cases.len() / 2,
        }),
    }
}

crate::cosim_contract!(
    WeightUnit,
    "weight_unit",
    aliases: ["weight"],
    clocks: |cases| cases.len() as u64 * u64::from(super::CYCLES),
);
