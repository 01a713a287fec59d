//! Co-simulation of the vertex reciprocal against its division steps ([`reciprocal_steps`],
//! exactly `floor(2^38 / Z)` over the near/far range): one Z per clock, every bit of its `w`
//! [`LATENCY`] clocks later, on inputs in the range and outside it (where the vertex is culled
//! but the two descriptions still agree bit for bit).

use super::{reciprocal_steps, verilog, Reciprocal, LATENCY, MODULE, QUOTIENT_BITS, Z_BITS};
use crate::verify::bench::{hex_slots, Bench, Probe};
use crate::verify::stream::{run_stream, stream_clocks};
use crate::verify::Outcome;
use grip_model::fixed::{Z_FAR_L, Z_NEAR_L};
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;

/// One Z (25 bits, any value).
pub type Case = u64;

/// The edge cases first (0, 1, 2, around 2^13, the near and far limits and the top of the
/// 25-bit range), then Z log-uniform and uniform over the near/far range, and any 25-bit word.
pub fn cases(n: usize, seed: u64) -> Vec<Case> {
    let (lo, hi) = (Z_NEAR_L as u64, Z_FAR_L as u64);
    let mut v = vec![
        0,
        1,
        2,
        (1 << 13) - 1,
        1 << 13,
        (1 << 13) + 1,
        lo - 1,
        lo,
        lo + 1,
        hi - 1,
        hi,
        hi + 1,
        (1 << 24) - 1,
        1 << 24,
        (1 << Z_BITS) - 1,
    ];
    let mut r = SplitMix64::new(seed);
    while v.len() < n {
        v.push(match v.len() % 4 {
            0 => (lo + r.next_u64() % (hi - lo)) >> (r.next_u64() % 10),
            1 | 2 => lo + r.next_u64() % (hi - lo),
            _ => r.next_u64() & ((1 << Z_BITS) - 1),
        });
    }
    v.truncate(n);
    v
}

/// Clocks from the first Z to the last `w`.
fn clocks(n: usize) -> u64 {
    stream_clocks(n, LATENCY)
}

/// Step the rust-hdl leaf through `cases`, one Z per clock, checking each `w` [`LATENCY`]
/// clocks after its Z.
pub fn run_rust_hdl(cases: &[Case]) -> Outcome {
    let mut uut = Reciprocal::default();
    uut.connect_all();
    let apply = |u: &mut Reciprocal, z: Option<&u64>| {
        if let Some(&z) = z {
            u.z.next = z.to_bits();
        }
    };
    let check = |u: &Reciprocal, i: usize| {
        let (got, want) = (u.w.val().to_u64(), reciprocal_steps(cases[i]));
        (got != want).then(|| {
            format!(
                "mismatch: z {i} = {:#x}: w {got:#x}, expected {want:#x}",
                cases[i]
            )
        })
    };
    run_stream(&mut uut, |u| &mut u.clock, cases, LATENCY, apply, check)
}

/// The test bench run: one 64-bit vector per Z, two 32-bit slots: Z and the expected `w`.
pub fn bench(cases: &[Case]) -> Bench {
    let vectors = cases
        .iter()
        .map(|&z| hex_slots(&[z, reciprocal_steps(z)]))
        .collect();
    Bench {
        top: MODULE,
        rtl: verilog(),
        tb_name: "tb_reciprocal",
        tb_text: include_str!("../tb_reciprocal.v"),
        vectors,
        params: vec![
            ("LATENCY", LATENCY.to_string()),
            ("Z_BITS", Z_BITS.to_string()),
            ("QUOTIENT_BITS", QUOTIENT_BITS.to_string()),
        ],
        args: Vec::new(),
        defines: Vec::new(),
        cases: cases.len(),
        // the middle Z's expected w, slot 1
        probe: Some(Probe {
            entry: cases.len() / 2,
            bit: 32,
            case: cases.len() / 2,
        }),
    }
}

crate::cosim_contract!(Reciprocal, "reciprocal", aliases: [], clocks: |cases| clocks(cases.len()));
