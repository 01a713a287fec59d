//! The fragment depth of `grip_model::raster::TriangleSetup::depth_from_s`:
//! `clamp((D 2^30 + S / 2) / S, 1, 65535)` in mm, one fragment per clock, [`LATENCY`] clocks.
//!
//! The quotient is below 2^16 unless the depth saturates, so only the numerator's high part
//! `hi = floor(num / 2^16) = D 2^14 + floor(S / 2^17)` meets S at full width (`num >= 2^16 S`
//! iff `hi >= S`), and the 16 bits below it, `num mod 2^16 = floor(S / 2) mod 2^16`, are S's
//! own bits 16..1 shifted in one per step. Stage 0 forms hi and the saturation test; then a
//! restoring division finds the 16 quotient bits, one per pipeline stage (two dependent
//! 59-bit carry chains in one clock do not meet 200 MHz): `a = 2 r + num[b]`,
//! bit b = (a >= S), `r <- bit ? a - S : a`, each step one carry chain `~S + a + 1` whose carry
//! is the bit (`~S` registered as the chain's direct input, so the multiplexer merges into the
//! next step's sum logic instead of needing a comparator, a subtractor and a multiplexer of its
//! own). r < S, so 58-bit remainders and 59-bit step sums hold every value. A tag (the pixel)
//! and a valid bit travel along. The simulation model takes the same steps
//! ([`restoring_division`]); [`depth`] is the function they compute, by one wide division, for
//! every 34-bit D and 58-bit S (for S = 0, which never reaches the divider inside a triangle,
//! both give 65535).

use rust_hdl::prelude::*;
use std::collections::VecDeque;

/// Quotient bits per pipeline stage; clocks from the inputs to the depth.
pub const BITS_PER_STAGE: usize = 1;
pub const LATENCY: usize = 1 + 16 / BITS_PER_STAGE;
/// Width of S at the divider (inside a triangle S < 2^57).
pub const S_BITS: usize = 58;
/// Width of `2 r + 1` (r < S) and of `~S` in the steps.
const P_BITS: usize = S_BITS + 1;

/// The divider's function on any inputs (its Verilog computes the same).
pub fn depth(d: u64, s: u64) -> u64 {
    let d = u128::from(d & ((1 << 34) - 1));
    let s = u128::from(s & ((1 << S_BITS) - 1));
    let num = (d << 30) + (s >> 1);
    if num >= s << 16 {
        return 65_535;
    }
    (num / s).max(1) as u64
}

/// The divider's steps as its Verilog takes them (module doc): `hi` and the saturation test,
/// then 16 restoring steps on S's bits 16..1, then the clamp to 1. The simulation computes the
/// depth this way; the tests compare it with [`depth`], the model's formula.
pub fn restoring_division(d: u64, s: u64) -> u64 {
    let d = d & ((1 << 34) - 1);
    let s = s & ((1 << S_BITS) - 1);
    let hi = (d << 14) + (s >> 17);
    if hi >= s {
        return 65_535;
    }
    let (mut r, mut q) = (hi, 0u64);
    for b in (0..16).rev() {
        let a = 2 * r + (s >> (b + 1) & 1);
        let bit = a >= s;
        r = if bit { a - s } else { a };
        q = 2 * q + u64::from(bit);
    }
    q.max(1)
}

#[derive(LogicBlock)]
pub struct DepthDivider {
    pub clock: Signal<In, Clock>,
    pub in_valid: Signal<In, Bit>,
    /// Twice the triangle's area, 1/256 px^2 (34 bits).
    pub d: Signal<In, Bits<34>>,
    /// The fragment's interpolated reciprocal sum.
    pub s: Signal<In, Bits<S_BITS>>,
    /// Carried along (the pixel).
    pub tag: Signal<In, Bits<20>>,
    pub out_valid: Signal<Out, Bit>,
    /// Depth in mm, 1..=65535.
    pub depth: Signal<Out, Bits<16>>,
    pub out_tag: Signal<Out, Bits<20>>,
    _pipe: VecDeque<(bool, u64, u64)>,
}

impl Default for DepthDivider {
    fn default() -> Self {
        DepthDivider {
            clock: Default::default(),
            in_valid: Default::default(),
            d: Default::default(),
            s: Default::default(),
            tag: Default::default(),
            out_valid: Default::default(),
            depth: Default::default(),
            out_tag: Default::default(),
            _pipe: std::iter::repeat_n((false, 0, 0), LATENCY - 1).collect(),
        }
    }
}

impl Logic for DepthDivider {
    fn update(&mut self) {
        if self.clock.pos_edge() {
            self._pipe.push_back((
                self.in_valid.val(),
                restoring_division(self.d.val().to_u64(), self.s.val().to_u64()),
                self.tag.val().to_u64(),
            ));
            let (v, z, t) = self._pipe.pop_front().unwrap_or_default();
            self.out_valid.next = v;
            self.depth.next = z.to_bits();
            self.out_tag.next = t.to_bits();
        }
    }

    fn connect(&mut self) {
        self.out_valid.connect();
        self.depth.connect();
        self.out_tag.connect();
    }

    fn hdl(&self) -> Verilog {
        // Restoring division on the high part of the numerator (module doc). Stage 0 forms
        // `hi = floor(num / 2^16) = D 2^14 + floor(S / 2^17)`, saturation `hi >= S`, and
        // registers `ns = ~S` for the steps (58 bits: the 59-bit `~{0, S}` less its constant top
        // bit, which as a register would be one flip-flop merged across every divider). Step b: `a = 2 r + num[b]` with
        // num[b] = S[b + 1]; `dq = {ns, 1} + {a, 1}` is `2 (a - S + 2^59)`, so its bit 59 is
        // the sign of `a - S` (quotient bit b = ~dq[59]) and dq[58:1] the difference; then
        // `r = bit ? a - S : a`. Putting `ns` first makes it the carry chain's direct input, so
        // each step's multiplexer merges into the next step's sum logic.
        let (sm, pm) = (S_BITS - 1, P_BITS - 1);
        let mut v = format!(
            "wire [{pm}:0] hi_in = {{{zd}'d0, d, 14'd0}} + {{{zs}'d0, s[{sm}:17]}};\n\
             reg [{rm}:0] r0;\nreg [{sm}:0] ns0;\nreg sat0;\nreg v0;\nreg [19:0] t0;\n",
            zd = P_BITS - 34 - 14,
            zs = P_BITS - (S_BITS - 17),
            rm = sm,
        );
        let mut seq = format!(
            "   r0 <= hi_in[{sm}:0];\n   ns0 <= ~s;\n   sat0 <= hi_in >= {{1'b0, s}};\n   \
             v0 <= in_valid;\n   t0 <= tag;\n"
        );
        let mut init =
            "   r0 = 0;\n   ns0 = 0;\n   sat0 = 1'b0;\n   v0 = 1'b0;\n   t0 = 20'd0;\n".to_string();
        let mut bit = 16usize;
        let stages = 16 / BITS_PER_STAGE;
        for k in 1..=stages {
            let mut r_prev = format!("r{}", k - 1);
            let mut bits = Vec::new();
            for _ in 0..BITS_PER_STAGE {
                bit -= 1;
                let (a, dq, r) = (
                    format!("a{k}_{bit}"),
                    format!("dq{k}_{bit}"),
                    format!("r{k}_{bit}"),
                );
                v += &format!(
                    "wire [{pm}:0] {a} = {{{r_prev}, ~ns{q}[{nb}]}};\n\
                     wire [{pw}:0] {dq} = {{1'b1, ns{q}, 1'b1}} + {{{a}, 1'b1}};\n",
                    pw = P_BITS,
                    q = k - 1,
                    nb = bit + 1,
                );
                // the very last step needs only its quotient bit
                if bit > 0 {
                    v += &format!(
                        "wire [{sm}:0] {r} = {dq}[{pw}] ? {a}[{sm}:0] : {dq}[{pm}:1];\n",
                        pw = P_BITS
                    );
                }
                bits.push(format!("~{dq}[{}]", P_BITS));
                r_prev = r;
            }
            let done = 16 - bit;
            // the last stage keeps only the quotient, saturation, valid bit and tag
            let last = k == stages;
            if !last {
                v += &format!("reg [{sm}:0] r{k};\nreg [{sm}:0] ns{k};\n");
                seq += &format!("   r{k} <= {r_prev};\n   ns{k} <= ns{q};\n", q = k - 1);
                init += &format!("   r{k} = 0;\n   ns{k} = 0;\n");
            }
            v += &format!(
                "reg sat{k};\nreg v{k};\nreg [19:0] t{k};\nreg [{qm}:0] q{k};\n",
                qm = done - 1
            );
            let q_in = if k == 1 {
                bits.join(", ")
            } else {
                format!("q{}, {}", k - 1, bits.join(", "))
            };
            seq += &format!(
                "   sat{k} <= sat{p};\n   v{k} <= v{p};\n   t{k} <= t{p};\n   q{k} <= {{{q_in}}};\n",
                p = k - 1
            );
            init +=
                &format!("   sat{k} = 1'b0;\n   v{k} = 1'b0;\n   t{k} = 20'd0;\n   q{k} = 0;\n");
        }
        let l = stages;
        v += &format!(
            "\ninitial begin\n{init}end\n\nalways @(posedge clock) begin\n{seq}end\n\n\
             always @(*) begin\n   out_valid = v{l};\n   out_tag = t{l};\n   \
             depth = sat{l} ? 16'hffff : (q{l} == 16'd0 ? 16'd1 : q{l});\nend\n"
        );
        Verilog::Custom(v)
    }

    fn timing(&self) -> Vec<TimingInfo> {
        vec![TimingInfo {
            name: "depth_divider".into(),
            clock: "clock".into(),
            inputs: vec!["in_valid".into(), "d".into(), "s".into(), "tag".into()],
            outputs: vec!["out_valid".into(), "depth".into(), "out_tag".into()],
        }]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_function_is_the_models_depth() {
        // against TriangleSetup::depth_from_s's formula, in range (S > 0, D < 2^33, S < 2^57)
        let mut x = 12345u64;
        for _ in 0..100_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let d = 1 + (x >> 31) % (1 << 33);
            let s = 1 + (x.rotate_left(17) >> 7) % (1 << 57);
            let num = (d << 30) + (s >> 1);
            assert_eq!(depth(d, s), (num / s).clamp(1, 65_535), "d {d} s {s}");
        }
    }

    #[test]
    fn the_steps_compute_the_function() {
        // on any 34-bit D and 58-bit S, and on quotients next to the saturation boundary
        let mut x = 777u64;
        for k in 0..100_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let s = (x >> (k % 60)) & ((1 << S_BITS) - 1);
            let d = if k % 2 == 0 {
                x.rotate_left(23) & ((1 << 34) - 1)
            } else {
                // num just around 65535.5 S
                ((65_535 * u128::from(s) + u128::from(s) / 2) >> 30) as u64 + k % 3
            };
            assert_eq!(restoring_division(d, s), depth(d, s), "d {d} s {s}");
        }
    }
}
