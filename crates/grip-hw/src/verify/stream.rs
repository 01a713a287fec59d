//! Stepping a circuit in rust-hdl, one clock at a time. [`run_stream`]: a pipeline, one input
//! per clock, each output compared `latency` clocks after its input (the stream cosims: a stage
//! that takes an input every clock and gives its result a fixed number of clocks later).
//! [`run_clocked`]: a circuit with state, every output compared in every clock with the model's
//! (the cosims whose cases are stretches of clocks run one after the other).

use super::Outcome;
use crate::sim::cycle;
use rust_hdl::prelude::*;

/// Clocks of a stream of `n` inputs through a pipeline of `latency`: from the first input to
/// the last output.
pub fn stream_clocks(n: usize, latency: usize) -> u64 {
    (n + latency - 1) as u64
}

/// Runs `cases` through `uut`, one per clock: before clock k, `apply` sets case k's inputs
/// (`None` once every case has gone in: the inputs may hold or go idle); after clock
/// `i + latency - 1`, `check(uut, i)` compares case i's outputs and returns the mismatch it
/// finds. The first mismatch ends the run.
pub fn run_stream<B: Block, C>(
    uut: &mut B,
    clock: impl Fn(&mut B) -> &mut Signal<In, Clock>,
    cases: &[C],
    latency: usize,
    mut apply: impl FnMut(&mut B, Option<&C>),
    mut check: impl FnMut(&B, usize) -> Option<String>,
) -> Outcome {
    assert!(latency >= 1, "a pipeline takes at least one clock");
    let n = cases.len();
    let clocks = stream_clocks(n, latency);
    for k in 0..n + latency - 1 {
        apply(uut, cases.get(k));
        cycle(uut, &clock);
        if k + 1 < latency {
            continue;
        }
        let i = k + 1 - latency;
        if let Some(mismatch) = check(uut, i) {
            return Outcome::failed(i, n, clocks, mismatch);
        }
    }
    Outcome::all(n, clocks)
}

/// Runs `cases` (each a stretch of clocks' inputs) one after the other on `uut`: per clock
/// `apply` sets the inputs, the logic settles, `read` takes the outputs, which must equal the
/// model's `want` (per case, per clock) before the edge; then the clock ticks. The first
/// mismatch ends the run; the clocks are every case's, summed.
pub fn run_clocked<B: Block, I, O: PartialEq + std::fmt::Debug>(
    uut: &mut B,
    clock: impl Fn(&mut B) -> &mut Signal<In, Clock>,
    cases: &[&[I]],
    want: &[Vec<O>],
    mut apply: impl FnMut(&mut B, &I),
    read: impl Fn(&B) -> O,
) -> Outcome {
    let mut clocks = 0;
    for (c, (inputs, want)) in cases.iter().zip(want).enumerate() {
        for (k, (input, want)) in inputs.iter().zip(want).enumerate() {
            apply(uut, input);
            assert!(simulate(uut, 200), "logic did not settle");
            let got = read(uut);
            cycle(uut, &clock);
            clocks += 1;
            if got != *want {
                return Outcome::failed(
                    c,
                    cases.len(),
                    clocks,
                    format!("mismatch: case {c} clock {k}: {got:?}, expected {want:?}"),
                );
            }
        }
    }
    Outcome::all(cases.len(), clocks)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A register is a pipeline of one clock: its output is the input of the clock before.
    fn run_register(values: &[u64], expect: &[u64]) -> Outcome {
        let mut uut = DFF::<Bits<8>>::default();
        uut.connect_all();
        let apply = |u: &mut DFF<Bits<8>>, v: Option<&u64>| {
            if let Some(&v) = v {
                u.d.next = v.to_bits();
            }
        };
        let check = |u: &DFF<Bits<8>>, i: usize| {
            let got = u.q.val().to_u64();
            (got != expect[i]).then(|| format!("case {i}: {got}, expected {}", expect[i]))
        };
        run_stream(&mut uut, |u| &mut u.clock, values, 1, apply, check)
    }

    /// A register's output in each clock is the input of the clock before (0 at first), over
    /// two cases run back to back.
    fn run_register_clocked(cases: &[&[u64]], want: &[Vec<u64>]) -> Outcome {
        let mut uut = DFF::<Bits<8>>::default();
        uut.connect_all();
        let apply = |u: &mut DFF<Bits<8>>, v: &u64| u.d.next = v.to_bits();
        run_clocked(
            &mut uut,
            |u| &mut u.clock,
            cases,
            want,
            apply,
            |u| u.q.val().to_u64(),
        )
    }

    #[test]
    fn every_clock_is_compared_across_cases_and_the_first_mismatch_ends_the_run() {
        let cases: [&[u64]; 2] = [&[7, 8, 9], &[1, 2]];
        let want = vec![vec![0, 7, 8], vec![9, 1]];
        assert_eq!(run_register_clocked(&cases, &want), Outcome::all(2, 5));
        let mut wrong = want.clone();
        wrong[1][0] = 5;
        let out = run_register_clocked(&cases, &wrong);
        assert_eq!((out.passed, out.cases, out.cycles), (1, 2, 4));
        assert_eq!(
            out.mismatch.as_deref(),
            Some("mismatch: case 1 clock 0: 9, expected 5")
        );
    }

    #[test]
    fn each_output_is_compared_with_its_case_and_the_first_mismatch_ends_the_run() {
        let values = [3, 1, 4, 1, 5, 9];
        assert_eq!(run_register(&values, &values), Outcome::all(6, 6));
        let mut wrong = values;
        wrong[3] = 2;
        let out = run_register(&values, &wrong);
        assert_eq!((out.passed, out.cases, out.cycles), (3, 6, 6));
        assert_eq!(out.mismatch.as_deref(), Some("case 3: 1, expected 2"));
        assert_eq!(stream_clocks(10, 9), 18);
    }
}
