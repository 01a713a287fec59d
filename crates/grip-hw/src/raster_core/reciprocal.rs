//! The vertex reciprocal `w = floor(2^38 / Z)` of `grip_model::raster::transform_vertex`, one per
//! clock: a restoring division, two quotient bits per pipeline stage, [`LATENCY`] clocks.
//!
//! For `Z` in the near/far range [2^14, 2^24) the quotient is below 2^25, so the division starts
//! with the remainder of the dividend's top 14 bits (2^13, smaller than Z: those quotient bits are
//! 0) and produces quotient bits 24..0: `r <- 2 r; if r >= Z { r -= Z; bit = 1 }`. The simulation
//! model runs the same steps (also for inputs outside the range, where the quotient is meaningless
//! and the vertex is culled anyway), so the leaf's two descriptions agree on every input.

use rust_hdl::prelude::*;
use std::collections::VecDeque;

/// Quotient bits, and quotient bits per pipeline stage.
pub const QUOTIENT_BITS: usize = 25;
pub const BITS_PER_STAGE: usize = 2;
/// Clocks from `z` to its `w`.
pub const LATENCY: usize = QUOTIENT_BITS.div_ceil(BITS_PER_STAGE);

/// The circuit's division steps on any 25-bit input (exactly `floor(2^38 / z)` for z in
/// [2^14, 2^25)): the remainder doubled, `a - z` formed modulo 2^26, its sign bit choosing the
/// quotient bit and the next remainder, as the Verilog does bit for bit.
pub fn reciprocal_steps(z: u64) -> u64 {
    let mask = (1u64 << QUOTIENT_BITS) - 1;
    let wide = (1u64 << (QUOTIENT_BITS + 1)) - 1;
    let nz = !(z & mask) & wide;
    let mut r: u64 = 1 << 13;
    let mut q = 0u64;
    for _ in 0..QUOTIENT_BITS {
        let a = (r << 1) & wide;
        let diff = (a + nz + 1) & wide;
        let negative = diff >> QUOTIENT_BITS == 1;
        r = if negative { a } else { diff } & mask;
        q = (q << 1) | u64::from(!negative);
    }
    q & mask
}

#[derive(LogicBlock)]
pub struct Reciprocal {
    pub clock: Signal<In, Clock>,
    /// Camera depth Z in 1/256 mm (the circuit's range [2^14, 2^24)).
    pub z: Signal<In, Bits<25>>,
    /// `floor(2^38 / Z)` of the `z` of [`LATENCY`] clocks earlier.
    pub w: Signal<Out, Bits<25>>,
    _pipe: VecDeque<u64>,
}

impl Default for Reciprocal {
    fn default() -> Self {
        Reciprocal {
            clock: Default::default(),
            z: Default::default(),
            w: Default::default(),
            // the Verilog's stage registers start at 0
            _pipe: std::iter::repeat_n(0, LATENCY - 1).collect(),
        }
    }
}

impl Logic for Reciprocal {
    fn update(&mut self) {
        if self.clock.pos_edge() {
            self._pipe
                .push_back(reciprocal_steps(self.z.val().to_u64()));
            let out = self._pipe.pop_front().unwrap_or(0);
            self.w.next = out.to_bits();
        }
    }

    fn connect(&mut self) {
        self.w.connect();
    }

    fn hdl(&self) -> Verilog {
        // stage k (1..=LATENCY) takes stage k-1's remainder, quotient bits and inverted divisor
        // (stage 0 is the port with remainder 2^13) and does up to two steps; the quotient
        // register of stage k holds exactly the bits found so far, and the last stage keeps only
        // the quotient. A step: `a = 2 r`, `dq = {~Z, 1} + {a, 1} = 2 (a - Z + 2^26)`, so dq[26]
        // is the sign of `a - Z` (quotient bit = ~dq[26]) and dq[25:1] its low bits; `r = sign ?
        // a : a - Z`. With ~Z the carry chain's direct input, each step's multiplexer merges into
        // the next step's sum logic (one LUT per bit and step, plus the multiplexer before each
        // stage register).
        let mut decl = String::new();
        let mut comb = String::new();
        let mut seq = String::new();
        let mut init = String::new();
        // `~Z` without its constant top bit (1): a register of a constant would be one flip-flop
        // that synthesis merges across every unit, a net to hundreds of sinks
        decl += "wire [24:0] r0 = 25'd8192;\nwire [24:0] nz0 = ~z;\n";
        let mut done = 0;
        for k in 1..=LATENCY {
            let steps = BITS_PER_STAGE.min(QUOTIENT_BITS - done);
            let mut r_in = format!("r{}", k - 1);
            let nz_in = format!("nz{}", k - 1);
            let mut q_bits = Vec::new();
            for s in 0..steps {
                let (a, dq, r) = (
                    format!("a{k}_{s}"),
                    format!("dq{k}_{s}"),
                    format!("rr{k}_{s}"),
                );
                comb += &format!(
                    "wire [25:0] {a} = {{{r_in}, 1'b0}};\n\
                     wire [26:0] {dq} = {{1'b1, {nz_in}, 1'b1}} + {{{a}, 1'b1}};\n"
                );
                // the very last step needs only its quotient bit
                if k < LATENCY || s + 1 < steps {
                    comb += &format!("wire [24:0] {r} = {dq}[26] ? {a}[24:0] : {dq}[25:1];\n");
                }
                q_bits.push(format!("~{dq}[26]"));
                r_in = r;
            }
            let bits = q_bits.join(", ");
            let q_in = if done == 0 {
                bits
            } else {
                format!("q{}, {bits}", k - 1)
            };
            done += steps;
            decl += &format!("reg [{}:0] q{k};\n", done - 1);
            seq += &format!("   q{k} <= {{{q_in}}};\n");
            init += &format!("   q{k} = {done}'d0;\n");
            if k < LATENCY {
                decl += &format!("reg [24:0] r{k};\nreg [24:0] nz{k};\n");
                seq += &format!("   r{k} <= {r_in};\n   nz{k} <= {nz_in};\n");
                init += &format!("   r{k} = 25'd0;\n   nz{k} = 25'd0;\n");
            }
        }
        let last = LATENCY;
        Verilog::Custom(format!(
            "{decl}\n{comb}\ninitial begin\n{init}end\n\nalways @(posedge clock) begin\n{seq}end\n\nalways @(*) w = q{last};\n"
        ))
    }

    fn timing(&self) -> Vec<TimingInfo> {
        vec![TimingInfo {
            name: "reciprocal".into(),
            clock: "clock".into(),
            inputs: vec!["z".into()],
            outputs: vec!["w".into()],
        }]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_are_the_floor_of_the_quotient_over_the_range() {
        for z in (1u64 << 14..1 << 24)
            .step_by(997)
            .chain([1 << 14, (1 << 24) - 1])
        {
            assert_eq!(reciprocal_steps(z), (1u64 << 38) / z, "z = {z}");
        }
    }
}
