//! The fragment depth of `grip_model::raster::TriangleSetup::depth_from_s`:
//! `clamp((D 2^30 + S / 2) / S, 1, 65535)` in mm, one fragment per clock, [`LATENCY`] clocks.
//!
//! Stage 0 forms the 64-bit numerator (no overflow: D < 2^33, S < 2^57 inside a triangle) and
//! tests saturation `num >= 2^16 S`; then a restoring division finds the 16 quotient bits, two per
//! pipeline stage (`r >= S << b` subtracts, from b = 15 down). A tag (the pixel) and a valid bit
//! travel along. The simulation model computes the same function directly (for S = 0, which never
//! reaches the divider inside a triangle, both give 65535).

use rust_hdl::prelude::*;
use std::collections::VecDeque;

/// Quotient bits per pipeline stage; clocks from the inputs to the depth.
pub const BITS_PER_STAGE: usize = 2;
pub const LATENCY: usize = 1 + 16 / BITS_PER_STAGE;
/// Width of S at the divider (inside a triangle S < 2^57).
pub const S_BITS: usize = 58;

/// The divider's function on any inputs (its Verilog computes the same).
pub fn depth(d: u64, s: u64) -> u64 {
    let d = d & ((1 << 34) - 1);
    let s = s & ((1 << S_BITS) - 1);
    let num = (d << 30).wrapping_add(s >> 1);
    if u128::from(num) >= u128::from(s) << 16 {
        return 65_535;
    }
    (num / s).max(1)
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
                depth(self.d.val().to_u64(), self.s.val().to_u64()),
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
        let sb = S_BITS;
        let mut v = String::new();
        // stage 0: numerator and saturation
        v += &format!(
            "wire [63:0] num_in = {{d[33:0], 30'd0}} + {{7'd0, s[{sm}:1]}};\n\
             wire sat_in = {{10'd0, num_in}} >= {{s, 16'd0}};\n\
             reg [63:0] r0;\nreg [{sm}:0] s0;\nreg sat0;\nreg v0;\nreg [19:0] t0;\n",
            sm = sb - 1
        );
        let mut seq = "   r0 <= num_in;\n   s0 <= s;\n   sat0 <= sat_in;\n   v0 <= in_valid;\n   t0 <= tag;\n".to_string();
        let mut init =
            "   r0 = 64'd0;\n   s0 = 0;\n   sat0 = 1'b0;\n   v0 = 1'b0;\n   t0 = 20'd0;\n"
                .to_string();
        let mut bit = 16usize;
        let stages = 16 / BITS_PER_STAGE;
        for k in 1..=stages {
            let mut r_in = format!("r{}", k - 1);
            let mut bits = Vec::new();
            for _ in 0..BITS_PER_STAGE {
                bit -= 1;
                let w = sb + bit; // width of S << bit
                let wide = w.max(64) + 1;
                let (ge, rr, sh) = (
                    format!("ge{k}_{bit}"),
                    format!("rr{k}_{bit}"),
                    format!("sh{k}_{bit}"),
                );
                // compare in a width holding both the remainder and the shifted divisor
                let shifted = if bit == 0 {
                    format!("s{}", k - 1)
                } else {
                    format!("{{s{}, {bit}'d0}}", k - 1)
                };
                // when the shifted divisor is wider than r and ge holds, its high bits are 0
                let low = match w.cmp(&64) {
                    std::cmp::Ordering::Greater => format!("{sh}[63:0]"),
                    std::cmp::Ordering::Equal => sh.clone(),
                    std::cmp::Ordering::Less => format!("{{{}'d0, {sh}}}", 64 - w),
                };
                v += &format!(
                    "wire [{wm}:0] {sh} = {shifted};\n\
                     wire {ge} = {{{pad_r}'d0, {r_in}}} >= {{{pad_s}'d0, {sh}}};\n",
                    wm = w - 1,
                    pad_r = wide - 64,
                    pad_s = wide - w,
                );
                // the very last step needs only its quotient bit
                if bit > 0 {
                    v += &format!("wire [63:0] {rr} = {ge} ? {r_in} - {low} : {r_in};\n");
                }
                bits.push(ge);
                r_in = rr;
            }
            let done = 16 - bit;
            // the last stage keeps only the quotient, saturation, valid bit and tag
            let last = k == stages;
            if !last {
                v += &format!("reg [63:0] r{k};\nreg [{sm}:0] s{k};\n", sm = sb - 1);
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
            if !last {
                seq += &format!("   r{k} <= {r_in};\n   s{k} <= s{p};\n", p = k - 1);
                init += &format!("   r{k} = 64'd0;\n   s{k} = 0;\n");
            }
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
}
