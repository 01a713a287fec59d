//! The reset hold against its definition (docs/register-map.md, "Reset and abort"): per clock
//! `aresetn` and `abort_req` in, and every output compared in every clock: `in_reset` is `aresetn`
//! low a clock before; the hold is loaded with [`RESET_HOLD_CLOCKS`] by `in_reset` or `abort_req`
//! and counts down; `holding` while it is not 0; every unit's reset copy is `holding` a clock
//! before. The cases run one after the other on one circuit, the model over them in one pass.

use super::{verilog, ResetHold, BENCH_CORES, MODULE, RESET_HOLD_CLOCKS, SAMPLING_COPIES};
use crate::verify::bench::{hex_slots, Bench, Probe};
use crate::verify::stream::run_clocked;
use crate::verify::Outcome;
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;

/// One clock's inputs: `aresetn`, `abort_req`.
pub type Input = (bool, bool);

/// One case: a stretch of clocks.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Case {
    pub clocks: Vec<Input>,
}

/// One clock's outputs: in_reset, axi_live, holding, and the reset copies (the controller's,
/// the cores', the sampling units'), every copy equal.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Output {
    pub in_reset: bool,
    pub axi_live: bool,
    pub holding: bool,
    pub unit_reset: bool,
}

impl Output {
    /// The outputs as bits: in_reset, axi_live, holding, unit_reset, then the cores' copies and
    /// the sampling units' (bit 4 on).
    pub fn word(&self) -> u64 {
        let copies = BENCH_CORES + SAMPLING_COPIES;
        let all = if self.unit_reset {
            (1u64 << copies) - 1
        } else {
            0
        };
        u64::from(self.in_reset)
            | u64::from(self.axi_live) << 1
            | u64::from(self.holding) << 2
            | u64::from(self.unit_reset) << 3
            | all << 4
    }
}

/// The model's outputs at every clock of `cases`, run one after the other from power-up (every
/// register 0).
pub fn expected(cases: &[Case]) -> Vec<Vec<Output>> {
    let (mut in_reset, mut hold, mut unit) = (false, 0u64, false);
    cases
        .iter()
        .map(|case| {
            case.clocks
                .iter()
                .map(|&(aresetn, abort)| {
                    let holding = hold != 0;
                    let out = Output {
                        in_reset,
                        axi_live: aresetn && !in_reset,
                        holding,
                        unit_reset: unit,
                    };
                    // the edge
                    let load = in_reset || abort;
                    unit = holding;
                    hold = if load {
                        RESET_HOLD_CLOCKS
                    } else {
                        hold.saturating_sub(1)
                    };
                    in_reset = !aresetn;
                    out
                })
                .collect()
        })
        .collect()
}

/// `n` cases from `seed`: a one-clock reset, then the hold to its end; an abort; an abort during
/// the hold (it starts again); a reset held for 10 clocks; then random stretches of 40-200
/// clocks with resets (1-5 clocks low) and aborts at random.
pub fn cases(n: usize, seed: u64) -> Vec<Case> {
    let idle = |k: usize| vec![(true, false); k];
    let hold = RESET_HOLD_CLOCKS as usize;
    let mut rng = SplitMix64::new(seed);
    (0..n)
        .map(|c| {
            let clocks = match c {
                0 => [vec![(false, false)], idle(hold + 4)].concat(),
                1 => [vec![(true, true)], idle(hold + 4)].concat(),
                2 => [
                    vec![(true, true)],
                    idle(20),
                    vec![(true, true)],
                    idle(hold + 4),
                ]
                .concat(),
                3 => [vec![(false, false); 10], idle(hold + 4)].concat(),
                _ => {
                    let len = 40 + (rng.next_u64() % 161) as usize;
                    let mut v = Vec::with_capacity(len);
                    while v.len() < len {
                        match rng.next_u64() % 30 {
                            0 => v.extend(vec![(false, false); 1 + (rng.next_u64() % 5) as usize]),
                            1 => v.push((true, true)),
                            _ => v.push((true, false)),
                        }
                    }
                    v
                }
            };
            Case { clocks }
        })
        .collect()
}

/// The reset hold with its ports connected.
pub fn circuit() -> ResetHold {
    let mut uut = ResetHold::new(BENCH_CORES);
    uut.connect_all();
    uut
}

fn outputs(uut: &ResetHold) -> u64 {
    let mut w = u64::from(uut.in_reset.val())
        | u64::from(uut.axi_live.val()) << 1
        | u64::from(uut.holding.val()) << 2
        | u64::from(uut.unit_reset.val()) << 3;
    for (i, r) in uut.core_reset.iter().enumerate() {
        w |= u64::from(r.val()) << (4 + i);
    }
    w | uut.sampling_reset.val().to_u64() << (4 + BENCH_CORES)
}

/// The cases stepped through the rust-hdl circuit.
pub fn run_rust_hdl(cases: &[Case]) -> Outcome {
    let inputs: Vec<&[Input]> = cases.iter().map(|c| c.clocks.as_slice()).collect();
    let want: Vec<Vec<u64>> = expected(cases)
        .iter()
        .map(|c| c.iter().map(Output::word).collect())
        .collect();
    let apply = |u: &mut ResetHold, &(aresetn, abort): &Input| {
        u.aresetn.next = aresetn;
        u.abort_req.next = abort;
    };
    let mut uut = circuit();
    run_clocked(&mut uut, |u| &mut u.clock, &inputs, &want, apply, outputs)
}

/// The test bench run: 32-bit words, per case its clock count, then per clock the inputs (bit 0
/// `aresetn`, bit 1 `abort`) and the expected outputs ([`Output::word`]).
pub fn bench(cases: &[Case]) -> Bench {
    let want = expected(cases);
    let mut vectors = String::new();
    let mut words = 0;
    let mut probe = None;
    for (c, (case, want)) in cases.iter().zip(&want).enumerate() {
        vectors += &hex_slots(&[case.clocks.len() as u64]);
        words += 1;
        for (&(aresetn, abort), out) in case.clocks.iter().zip(want) {
            if probe.is_none() && c >= cases.len() / 2 {
                // the middle case's first `axi_live`
                probe = Some(Probe {
                    entry: words + 1,
                    bit: 1,
                    case: c,
                });
            }
            vectors += &hex_slots(&[u64::from(aresetn) | u64::from(abort) << 1]);
            vectors += &hex_slots(&[out.word()]);
            words += 2;
        }
    }
    Bench {
        top: MODULE,
        rtl: verilog(),
        tb_name: "tb_reset_hold",
        tb_text: include_str!("tb_reset_hold.v"),
        vectors,
        params: vec![
            ("CORES", BENCH_CORES.to_string()),
            ("SAMPLING_COPIES", SAMPLING_COPIES.to_string()),
        ],
        args: Vec::new(),
        defines: Vec::new(),
        cases: cases.len(),
        probe,
    }
}

crate::cosim_contract!(
    ResetHold,
    "reset_hold",
    aliases: [],
    clocks: |cases| cases.iter().map(|c| c.clocks.len() as u64).sum(),
);
