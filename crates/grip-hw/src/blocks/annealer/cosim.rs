//! The annealer against `grip_model::sampling::sigmas_at`: per case a load, then `steps` anneal
//! steps [`SETTLE_CLOCKS`] apart, every sigma compared after the load and after each step.

use super::{verilog, Annealer, MODULE, SETTLE_CLOCKS};
use crate::sim::cycle;
use crate::verify::bench::{hex_slots, Bench, Probe};
use crate::verify::Outcome;
use grip_model::fixed::{RATIO_BITS, RATIO_ONE, SIGMA_BITS};
use grip_model::rng::DOF;
use grip_model::sampling::{sigmas_at, SamplerConfig};
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;

/// Largest sigma.
const SIGMA_MAX: u32 = (1 << SIGMA_BITS) - 1;
/// Words of a case's header: steps, decay, the six start sigmas, the six floors.
const HEADER_WORDS: usize = 2 + 2 * DOF;

/// One run's sigmas: the start values and floors, the decay (at most 1.0) and the steps.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Case {
    pub sigma0: [u32; DOF],
    pub sigma_min: [u32; DOF],
    pub decay: u32,
    pub steps: u32,
}

impl Case {
    /// The model's sigmas after the load (row 0) and after each step.
    pub fn expected(&self) -> Vec<[u32; DOF]> {
        let cfg = SamplerConfig {
            sigma0: self.sigma0,
            sigma_min: self.sigma_min,
            decay_q16: self.decay,
            ..SamplerConfig::default()
        };
        (0..=self.steps).map(|it| sigmas_at(&cfg, it)).collect()
    }

    /// Clocks the case takes: the load, then per step the settling clocks and the step.
    pub fn clocks(&self) -> u64 {
        1 + u64::from(self.steps) * (SETTLE_CLOCKS as u64 + 1)
    }
}

/// `n` cases from `seed`: a decay of exactly 1.0 (nothing moves), a decay of 0 (straight to the
/// floors), floors above the start (the first step raises to them), the largest sigmas, then
/// random runs with decays in [0.5, 1.0].
pub fn cases(n: usize, seed: u64) -> Vec<Case> {
    let edges = [
        Case {
            sigma0: [1_000, 2_000, 3_000, 400, 500, 600],
            sigma_min: [10; DOF],
            decay: RATIO_ONE,
            steps: 3,
        },
        Case {
            sigma0: [SIGMA_MAX; DOF],
            sigma_min: [7, 0, 1, 2, 3, SIGMA_MAX],
            decay: 0,
            steps: 2,
        },
        Case {
            sigma0: [5, 6, 7, 8, 9, 10],
            sigma_min: [100, 200, 300, 400, 500, 600],
            decay: 60_000,
            steps: 2,
        },
        Case {
            sigma0: [SIGMA_MAX; DOF],
            sigma_min: [0; DOF],
            decay: RATIO_ONE - 1,
            steps: 5,
        },
    ];
    let mut rng = SplitMix64::new(seed);
    let mut v: Vec<Case> = edges.into_iter().take(n).collect();
    while v.len() < n {
        let mut sigma0 = [0; DOF];
        let mut sigma_min = [0; DOF];
        for d in 0..DOF {
            sigma0[d] = (rng.next_u64() % (u64::from(SIGMA_MAX) + 1)) as u32;
            sigma_min[d] = (rng.next_u64() % (u64::from(sigma0[d]) / 4 + 1)) as u32;
        }
        let decay =
            (u64::from(RATIO_ONE) / 2 + rng.next_u64() % (u64::from(RATIO_ONE) / 2 + 1)) as u32;
        let steps = 1 + (rng.next_u64() % 8) as u32;
        v.push(Case {
            sigma0,
            sigma_min,
            decay,
            steps,
        });
    }
    v
}

/// The annealer with its ports connected.
pub fn circuit() -> Annealer {
    let mut uut = Annealer::default();
    uut.connect_all();
    uut
}

fn tick(uut: &mut Annealer) {
    cycle(uut, |u| &mut u.clock);
}

fn read(uut: &Annealer) -> [u32; DOF] {
    let mut s = [0; DOF];
    for (d, v) in s.iter_mut().enumerate() {
        *v = uut.sigma[d].val().to_u64() as u32;
    }
    s
}

/// The cases stepped through the rust-hdl circuit.
pub fn run_rust_hdl(cases: &[Case]) -> Outcome {
    let mut uut = circuit();
    let mut clocks = 0;
    for (c, k) in cases.iter().enumerate() {
        let want = k.expected();
        for d in 0..DOF {
            uut.sigma0[d].next = u64::from(k.sigma0[d]).to_bits();
            uut.sigma_min[d].next = u64::from(k.sigma_min[d]).to_bits();
        }
        uut.decay.next = u64::from(k.decay).to_bits();
        uut.load.next = true;
        tick(&mut uut);
        uut.load.next = false;
        clocks += 1;
        let mut got = vec![read(&uut)];
        for _ in 0..k.steps {
            for _ in 0..SETTLE_CLOCKS {
                tick(&mut uut);
            }
            uut.step.next = true;
            tick(&mut uut);
            uut.step.next = false;
            clocks += SETTLE_CLOCKS as u64 + 1;
            got.push(read(&uut));
        }
        if let Some(s) = (0..got.len()).find(|&s| got[s] != want[s]) {
            return Outcome::failed(
                c,
                cases.len(),
                clocks,
                format!(
                    "mismatch: case {c} after step {s}: sigmas {:?}, expected {:?}",
                    got[s], want[s]
                ),
            );
        }
    }
    Outcome::all(cases.len(), clocks)
}

/// The test bench run: 32-bit words, per case the header (steps, decay, the six start sigmas,
/// the six floors), then the six expected sigmas after the load and after each step.
pub fn bench(cases: &[Case]) -> Bench {
    let mut vectors = String::new();
    let mut words = 0;
    let mut probe = None;
    for (c, k) in cases.iter().enumerate() {
        if probe.is_none() && c >= cases.len() / 2 {
            // the middle case's x sigma after its first step
            probe = Some(Probe {
                entry: words + HEADER_WORDS + DOF,
                bit: 0,
                case: c,
            });
        }
        let header = [u64::from(k.steps), u64::from(k.decay)]
            .into_iter()
            .chain(k.sigma0.iter().map(|&s| u64::from(s)))
            .chain(k.sigma_min.iter().map(|&s| u64::from(s)));
        for w in header {
            vectors += &hex_slots(&[w]);
        }
        for row in k.expected() {
            for s in row {
                vectors += &hex_slots(&[u64::from(s)]);
            }
        }
        words += HEADER_WORDS + (k.steps as usize + 1) * DOF;
    }
    Bench {
        top: MODULE,
        rtl: verilog(),
        tb_name: "tb_annealer",
        tb_text: include_str!("tb_annealer.v"),
        vectors,
        params: vec![
            ("SETTLE_CLOCKS", SETTLE_CLOCKS.to_string()),
            ("RATIO_BITS", RATIO_BITS.to_string()),
            ("SIGMA_BITS", SIGMA_BITS.to_string()),
        ],
        args: Vec::new(),
        defines: Vec::new(),
        cases: cases.len(),
        probe,
    }
}

crate::cosim_contract!(
    Annealer,
    "annealer",
    aliases: [],
    clocks: |cases| cases.iter().map(Case::clocks).sum(),
);
