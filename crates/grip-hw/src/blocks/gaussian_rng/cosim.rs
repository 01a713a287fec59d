//! Co-simulation of one random stream against `grip_model::rng::Xorshift32`: every bit of the
//! state after every clock, and of every deviate [`LATENCY`] clocks after its step.

use super::{sign_extend_20, verilog, GaussianRng, GAUSS_BITS, LATENCY, MODULE};
use crate::sim::cycle;
use crate::verify::bench::{hex_slots, Bench, Probe};
use crate::verify::Outcome;
use grip_model::rng::Xorshift32;
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;

/// Longest run of steps of a case.
pub const MAX_STEPS: usize = 100;

/// One stream: loaded with `seed`, then `steps` clocks with `step` high and `LATENCY - 1` with
/// it low (the deviates still in the multiplier come out then).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Case {
    pub seed: u32,
    pub steps: usize,
}

impl Case {
    /// Clocks after the load.
    pub fn clocks(&self) -> usize {
        self.steps + LATENCY - 1
    }

    /// The model's state after each clock after the load, and the deviate that must be on
    /// `gauss` then (`None` before the first step's has come out).
    pub fn expected(&self) -> Vec<(u32, Option<i32>)> {
        let mut x = Xorshift32(self.seed);
        let mut states = Vec::with_capacity(self.steps);
        let mut deviates = Vec::with_capacity(self.steps);
        for _ in 0..self.steps {
            deviates.push(x.gaussian_q16());
            states.push(x.0);
        }
        (0..self.clocks())
            .map(|k| {
                let state = states[k.min(self.steps - 1)];
                let g = (k + 1 >= LATENCY).then(|| deviates[k + 1 - LATENCY]);
                (state, g)
            })
            .collect()
    }
}

/// The edge cases first (seeds 1 and all ones; one step, and as many steps as the latency),
/// then random non-zero seeds with 1..=[`MAX_STEPS`] steps.
pub fn cases(n: usize, seed: u64) -> Vec<Case> {
    let mut r = SplitMix64::new(seed);
    let mut v = vec![
        Case { seed: 1, steps: 50 },
        Case {
            seed: u32::MAX,
            steps: 50,
        },
        Case {
            seed: 0x8000_0000,
            steps: 1,
        },
        Case {
            seed: 12_345,
            steps: LATENCY,
        },
    ];
    while v.len() < n {
        let s = r.next_u64() as u32;
        if s != 0 {
            let steps = 1 + (r.next_u64() % MAX_STEPS as u64) as usize;
            v.push(Case { seed: s, steps });
        }
    }
    v.truncate(n);
    v
}

/// Clocks of the cases: per case the load, then its clocks.
fn clocks(cases: &[Case]) -> u64 {
    cases.iter().map(|c| 1 + c.clocks() as u64).sum()
}

/// Step the rust-hdl stream through `cases`, checking the state after every clock and each
/// deviate when it is due.
pub fn run_rust_hdl(cases: &[Case]) -> Outcome {
    let mut uut = GaussianRng::default();
    uut.connect_all();
    let mut spent = 0u64;
    for (i, c) in cases.iter().enumerate() {
        uut.seed.next = c.seed.to_bits();
        uut.load.next = true;
        uut.step.next = false;
        cycle(&mut uut, |u| &mut u.clock);
        uut.load.next = false;
        spent += 1;
        for (k, (state, g)) in c.expected().into_iter().enumerate() {
            uut.step.next = k < c.steps;
            cycle(&mut uut, |u| &mut u.clock);
            spent += 1;
            let got_state = uut.state.val().to_u64() as u32;
            let got_g = sign_extend_20(uut.gauss.val().to_u64());
            if got_state != state || g.is_some_and(|g| g != got_g) {
                return Outcome::failed(
                    i,
                    cases.len(),
                    spent,
                    format!(
                        "mismatch: case {i} {c:?} clock {k}: state {got_state:#x} deviate \
                         {got_g}, expected {state:#x} {g:?}"
                    ),
                );
            }
        }
    }
    Outcome::all(cases.len(), clocks(cases))
}

/// The test bench run: 64-bit words of two 32-bit slots. Per case a header {seed, steps}, then
/// one word per clock after the load: {check << GAUSS_BITS | deviate, state}, the deviate
/// compared where `check` is set.
pub fn bench(cases: &[Case]) -> Bench {
    let mut vectors = String::new();
    let mut probe = None;
    let mut entry = 0;
    for (i, c) in cases.iter().enumerate() {
        vectors += &hex_slots(&[u64::from(c.seed), c.steps as u64]);
        entry += 1;
        for (state, g) in c.expected() {
            let low = g.map_or(0, |g| {
                (1 << GAUSS_BITS) | (g as u32 as u64 & ((1 << GAUSS_BITS) - 1))
            });
            vectors += &hex_slots(&[low, u64::from(state)]);
            entry += 1;
        }
        // the middle case's last expected state, bit 0 (slot 1)
        if i == cases.len() / 2 {
            probe = Some(Probe {
                entry: entry - 1,
                bit: 32,
                case: i,
            });
        }
    }
    Bench {
        top: MODULE,
        rtl: verilog(),
        tb_name: "tb_gaussian_rng",
        tb_text: include_str!("tb_gaussian_rng.v"),
        vectors,
        params: vec![
            ("LATENCY", LATENCY.to_string()),
            ("GAUSS_BITS", GAUSS_BITS.to_string()),
        ],
        args: Vec::new(),
        defines: Vec::new(),
        cases: cases.len(),
        probe,
    }
}

crate::cosim_contract!(GaussianRng, "gaussian_rng", aliases: [], clocks: |cases| clocks(cases));
