//! The vertex reciprocal `w = floor(2^38 / Z)` of `grip_model::raster::transform_vertex`, one per
//! clock: a restoring division, two quotient bits per pipeline stage, [`LATENCY`] clocks.
//!
//! For `Z` in the near/far range [2^14, 2^24) the quotient is below 2^25, so the division starts
//! with the remainder of the dividend's top 14 bits (2^13, smaller than Z: those quotient bits are
//! 0) and produces quotient bits 24..0 by non-restoring steps: `a = 2 p`, `p <- a - Z` when
//! p >= 0, else `a + Z`, bit = (p >= 0). A partial remainder p >= 0 is the restoring division's
//! remainder, a p < 0 that remainder less Z, so the bits are the restoring division's; a step is
//! one carry chain with no multiplexer after it. The simulation model runs the same steps,
//! modulo 2^26 as the Verilog (also for inputs outside the range, where the quotient is
//! meaningless and the vertex is culled anyway), so the leaf's two descriptions agree on every
//! input.

pub mod cosim;

use rust_hdl::prelude::*;
use std::collections::VecDeque;

/// Quotient bits, and quotient bits per pipeline stage.
pub const QUOTIENT_BITS: usize = 25;
pub const BITS_PER_STAGE: usize = 2;
/// Width of Z at the leaf: the camera depth in 1/256 mm, any 25-bit word.
pub const Z_BITS: usize = 25;
/// Clocks from `z` to its `w`.
pub const LATENCY: usize = QUOTIENT_BITS.div_ceil(BITS_PER_STAGE);

/// The circuit's division steps on any 25-bit input (exactly `floor(2^38 / z)` for z in
/// [2^14, 2^25)): the partial remainder p doubled, then `a - z` or `a + z` by p's sign, modulo
/// 2^26, the new sign giving the quotient bit, as the Verilog does bit for bit.
pub fn reciprocal_steps(z: u64) -> u64 {
    let mask = (1u64 << QUOTIENT_BITS) - 1;
    let wide = (1u64 << (QUOTIENT_BITS + 1)) - 1;
    let z = z & mask;
    let mut p: u64 = 1 << 13;
    let mut q = 0u64;
    for _ in 0..QUOTIENT_BITS {
        let negative = p >> QUOTIENT_BITS == 1;
        let a = (p << 1) & wide;
        p = if negative { a + z } else { a.wrapping_sub(z) } & wide;
        q = (q << 1) | u64::from(p >> QUOTIENT_BITS == 0);
    }
    q & mask
}

#[derive(LogicBlock)]
pub struct Reciprocal {
    pub clock: Signal<In, Clock>,
    /// Camera depth Z in 1/256 mm (the circuit's range [2^14, 2^24)).
    pub z: Signal<In, Bits<Z_BITS>>,
    /// `floor(2^38 / Z)` of the `z` of [`LATENCY`] clocks earlier.
    pub w: Signal<Out, Bits<QUOTIENT_BITS>>,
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
        // stage k (1..=LATENCY) takes stage k-1's partial remainder, quotient bits and divisor
        // (stage 0 is the port with p = 2^13) and does two steps (the first stage one); the
        // quotient register of stage k holds exactly the bits found so far, and the last stage
        // keeps only the quotient. A step: `a = 2 p` (26 bits, modulo 2^26), `dq = {a, c} - {Z ^ {neg}, 1}`
        // with neg the sign of p and c = ~neg, whose top bits are `a - Z` (p >= 0) or `a + Z`
        // (p < 0); the new sign dq[26] gives the quotient bit ~dq[26]. As a subtraction, Yosys
        // puts `a` on the carry chain's direct inputs and Z, neg and `a` into one LUT per bit.
        let mut decl = String::new();
        let mut comb = String::new();
        let mut seq = String::new();
        let mut init = String::new();
        decl += "wire [24:0] p0 = 25'd8192;\nwire [24:0] z0 = z;\n";
        let mut done = 0;
        for k in 1..=LATENCY {
            // the odd step goes first, where p is the constant 2^13 (the port's z has no
            // register in front of it)
            let steps = if k == 1 {
                QUOTIENT_BITS - (LATENCY - 1) * BITS_PER_STAGE
            } else {
                BITS_PER_STAGE
            };
            let mut p_in = format!("p{}", k - 1);
            let z_in = format!("z{}", k - 1);
            let mut q_bits = Vec::new();
            for s in 0..steps {
                let (a, dq, pn) = (
                    format!("a{k}_{s}"),
                    format!("dq{k}_{s}"),
                    format!("pp{k}_{s}"),
                );
                // the first step's p is 2^13 (>= 0): subtract
                let neg = if k == 1 && s == 0 {
                    "1'b0".to_string()
                } else {
                    format!("{p_in}[25]")
                };
                comb += &format!(
                    "wire [25:0] {a} = {{{p_in}[24:0], 1'b0}};\n\
                     wire [26:0] {dq} = {{{a}, ~{neg}}} - {{{{1'b0, {z_in}}} ^ {{26{{{neg}}}}}, 1'b1}};\n"
                );
                // the very last step needs only its quotient bit
                if k < LATENCY || s + 1 < steps {
                    comb += &format!("wire [25:0] {pn} = {dq}[26:1];\n");
                }
                q_bits.push(format!("~{dq}[26]"));
                p_in = pn;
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
                decl += &format!("reg [25:0] p{k};\nreg [24:0] z{k};\n");
                seq += &format!("   p{k} <= {p_in};\n   z{k} <= {z_in};\n");
                init += &format!("   p{k} = 26'd0;\n   z{k} = 25'd0;\n");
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

/// The reciprocal's Verilog module (a stage of the vertex unit, benched on its own).
pub const MODULE: &str = "grip_reciprocal";

/// The reciprocal's Verilog, top module [`MODULE`].
pub fn verilog() -> String {
    let mut uut = Reciprocal::default();
    uut.connect_all();
    crate::emit::verilog_named(&uut, MODULE)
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
