//! The fragment depth of `grip_model::raster::TriangleSetup::depth_from_s`:
//! `clamp((D 2^30 + S / 2) / S, 1, 65535)` in mm, one fragment per clock, [`LATENCY`] clocks.
//!
//! The quotient is below 2^16 unless the depth saturates, so only the numerator's high part
//! `hi = floor(num / 2^16) = D 2^14 + floor(S / 2^17)` meets S at full width (`num >= 2^16 S`
//! iff `hi >= S`), and the 16 bits below it, `num mod 2^16 = floor(S / 2) mod 2^16`, are S's
//! own bits 16..1 shifted in one per step. Stage 0 forms hi and the saturation test; then a
//! non-restoring division finds the 16 quotient bits, two per pipeline stage: from `p = hi`,
//! `a = 2 p + num[b]`, `p <- a - S` when p >= 0, else `a + S`, bit b = (p >= 0). A partial
//! remainder p >= 0 is the restoring division's remainder, a p < 0 that remainder less S, so the
//! bits are the same. Each step is one carry chain whose operand S is inverted by the sign of p
//! in the LUTs in front of the chain, with no multiplexer after it, so two steps fit a clock (a
//! restoring step's `bit ? a - S : a` cost a LUT per bit and its delay). -S <= p < S, so 59-bit
//! partial remainders hold every value. A tag (the pixel) and a valid bit travel along. The
//! simulation model takes the same steps ([`nonrestoring_division`]); [`depth`] is the function
//! they compute, by one wide division, for every 34-bit D and 58-bit S (for S = 0, which never
//! reaches the divider inside a triangle, both give 65535).

pub mod cosim;

use grip_model::fixed::{AREA_BITS, DEPTH_BITS, PIXEL_BITS};
use rust_hdl::prelude::*;
use std::collections::VecDeque;

/// Quotient bits per pipeline stage; clocks from the inputs to the depth.
pub const BITS_PER_STAGE: usize = 2;
// a stage's last quotient bit is taken from the next stage's registered sign (`hdl`), so each
// stage keeps at least one bit of its own
const _: () = assert!(BITS_PER_STAGE >= 2 && 16 % BITS_PER_STAGE == 0);
pub const LATENCY: usize = 1 + 16 / BITS_PER_STAGE;
/// Width of S at the divider (inside a triangle S < 2^57).
pub const S_BITS: usize = 58;
/// Width of the tag carried beside a fragment: its pixel (i, j).
pub const TAG_BITS: usize = 2 * PIXEL_BITS;
/// Width of a partial remainder p (-S <= p < S) and of the steps' sums.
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
/// then 16 non-restoring steps on S's bits 16..1, then the clamp to 1. The simulation computes
/// the depth this way; the tests compare it with [`depth`], the model's formula.
pub fn nonrestoring_division(d: u64, s: u64) -> u64 {
    let d = d & ((1 << 34) - 1);
    let s = s & ((1 << S_BITS) - 1);
    let hi = (d << 14) + (s >> 17);
    if hi >= s {
        return 65_535;
    }
    // the partial remainder p: the remainder when p >= 0, the remainder less S when p < 0
    let (s_wide, mut p, mut q) = (i64::try_from(s).unwrap(), i64::try_from(hi).unwrap(), 0u64);
    for b in (0..16).rev() {
        let a = 2 * p + ((s_wide >> (b + 1)) & 1);
        p = if p >= 0 { a - s_wide } else { a + s_wide };
        q = 2 * q + u64::from(p >= 0);
    }
    q.max(1)
}

#[derive(LogicBlock)]
pub struct DepthDivider {
    pub clock: Signal<In, Clock>,
    pub in_valid: Signal<In, Bit>,
    /// Twice the triangle's area, 1/256 px^2 (34 bits).
    pub d: Signal<In, Bits<AREA_BITS>>,
    /// The fragment's interpolated reciprocal sum.
    pub s: Signal<In, Bits<S_BITS>>,
    /// Carried along (the pixel); `out_tag` holds the last valid output's.
    pub tag: Signal<In, Bits<TAG_BITS>>,
    pub out_valid: Signal<Out, Bit>,
    /// Depth in mm, 1..=65535.
    pub depth: Signal<Out, Bits<DEPTH_BITS>>,
    pub out_tag: Signal<Out, Bits<TAG_BITS>>,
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
                nonrestoring_division(self.d.val().to_u64(), self.s.val().to_u64()),
                self.tag.val().to_u64(),
            ));
            let (v, z, t) = self._pipe.pop_front().unwrap_or_default();
            self.out_valid.next = v;
            self.depth.next = z.to_bits();
            if v {
                self.out_tag.next = t.to_bits();
            }
        }
    }

    fn connect(&mut self) {
        self.out_valid.connect();
        self.depth.connect();
        self.out_tag.connect();
    }

    fn hdl(&self) -> Verilog {
        // Non-restoring division on the high part of the numerator (module doc). Stage 0 forms
        // `hi = floor(num / 2^16) = D 2^14 + floor(S / 2^17)`, saturation `hi >= S`, and
        // registers `p0 = hi` (>= 0: its sign is not a register, which would be one flip-flop
        // of a constant merged across every divider) and S. Step b: `a = 2 p + num[b]` with
        // num[b] = S[b + 1]; `p' = a - S` when p >= 0, else `a + S`; quotient bit b = (p' >= 0).
        // -S <= p < S, so p holds in 59 bits and `a` modulo 2^59 gives p' exactly. The add or
        // subtract is one carry chain `{a, c} - {S ^ {neg}, 1}`, whose top bits are
        // `a - (S ^ {neg}) - neg`, i.e. `a - S` or `a + S` (c = ~neg): written as a subtraction,
        // Yosys puts `a` (registers) on the chain's direct inputs and S, neg and `a` into one
        // LUT per bit; the chain's sum is the next register.
        let (sm, pm) = (S_BITS - 1, P_BITS - 1);
        let mut v = format!(
            "wire [{pm}:0] hi_in = {{{zd}'d0, d, 14'd0}} + {{{zs}'d0, s[{sm}:17]}};\n\
             reg [{sm}:0] p0;\nreg [{sm}:0] sv0;\nreg sat0;\nreg v0;\nreg [19:0] t0;\n",
            zd = P_BITS - 34 - 14,
            zs = P_BITS - (S_BITS - 17),
        );
        let mut seq = format!(
            "   p0 <= hi_in[{sm}:0];\n   sv0 <= s;\n   sat0 <= hi_in >= {{1'b0, s}};\n   \
             v0 <= in_valid;\n   t0 <= tag;\n"
        );
        let mut init =
            "   p0 = 0;\n   sv0 = 0;\n   sat0 = 1'b0;\n   v0 = 1'b0;\n   t0 = 20'd0;\n".to_string();
        let mut bit = 16usize;
        let stages = 16 / BITS_PER_STAGE;
        for k in 1..=stages {
            let q = k - 1;
            // the first step's p is hi (>= 0, 58 bits): subtract
            let mut p_prev = format!("p{q}");
            let mut add = if k == 1 {
                "1'b0".to_string()
            } else {
                format!("p{q}[{pm}]")
            };
            // the previous stage's last bit is the sign of its registered p: taken from there,
            // no carry chain ends in the shift registers Yosys makes of the quotient's bits
            let last = k == stages;
            let mut bits = Vec::new();
            if k > 1 {
                bits.push(format!("~p{q}[{pm}]"));
            }
            for step in 0..BITS_PER_STAGE {
                bit -= 1;
                let (a, dq, c, pn) = (
                    format!("a{k}_{bit}"),
                    format!("dq{k}_{bit}"),
                    format!("c{k}_{bit}"),
                    format!("pn{k}_{bit}"),
                );
                v += &format!(
                    "wire [{pm}:0] {a} = {{{p_prev}[{rm}:0], sv{q}[{nb}]}};\n\
                     wire {c} = ~{add};\n\
                     wire [{pw}:0] {dq} = {{{a}, {c}}} - {{{{1'b0, sv{q}}} ^ {{{pw}{{{add}}}}}, 1'b1}};\n",
                    pw = P_BITS,
                    rm = pm - 1,
                    nb = bit + 1,
                );
                // the very last step needs only its quotient bit
                if k < stages || bit > 0 {
                    v += &format!("wire [{pm}:0] {pn} = {dq}[{pw}:1];\n", pw = P_BITS);
                }
                if last || step + 1 < BITS_PER_STAGE {
                    bits.push(format!("~{dq}[{}]", P_BITS));
                }
                add = format!("{pn}[{pm}]");
                p_prev = pn;
            }
            // the quotient bits in q{k}: all of them at the last stage, else all but the last
            // step's
            let done = if last { 16 } else { 16 - bit - 1 };
            // the last stage keeps only the quotient, saturation, valid bit and tag
            if !last {
                v += &format!("reg [{pm}:0] p{k};\nreg [{sm}:0] sv{k};\n");
                seq += &format!("   p{k} <= {p_prev};\n   sv{k} <= sv{q};\n");
                init += &format!("   p{k} = 0;\n   sv{k} = 0;\n");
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
                "   sat{k} <= sat{p};\n   v{k} <= v{p};\n   {hold}t{k} <= t{p};\n   q{k} <= {{{q_in}}};\n",
                // the output tag holds the last valid one: its enable ends the tag's shift
                // chain, so `out_tag` is a flip-flop, not a shift register's slow output
                hold = if last { format!("if (v{}) ", k - 1) } else { String::new() },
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

/// The depth divider's Verilog module.
pub const MODULE: &str = "grip_depth_divider";

/// The depth divider's Verilog, top module [`MODULE`].
pub fn verilog() -> String {
    let mut uut = DepthDivider::default();
    uut.connect_all();
    crate::emit::verilog_named(&uut, MODULE)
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
            assert_eq!(nonrestoring_division(d, s), depth(d, s), "d {d} s {s}");
        }
    }
}
