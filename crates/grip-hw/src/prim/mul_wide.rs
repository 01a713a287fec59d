//! A signed `A x B` multiplier returning the low `P` bits of the product (`A + B <= 127`,
//! `P <= 64`), with registered operands and product: latency 2 clocks. For products wider than
//! one DSP48E2 (27 x 18): synthesis splits it over several DSPs and their cascade. A leaf with
//! hand-written Verilog, since rust-hdl multiplies only 16 x 16 bits; the simulation model uses
//! i128. Operands are two's complement; pass an unsigned value with one extra (zero) top bit.

use super::dsp_mul::sext;
use rust_hdl::prelude::*;

#[derive(LogicBlock)]
pub struct MulWide<const A: usize, const B: usize, const P: usize> {
    pub clock: Signal<In, Clock>,
    pub a: Signal<In, Bits<A>>,
    pub b: Signal<In, Bits<B>>,
    /// Low `P` bits of the product of the operands of two clocks earlier.
    pub p: Signal<Out, Bits<P>>,
    _a_reg: i64,
    _b_reg: i64,
}

impl<const A: usize, const B: usize, const P: usize> Default for MulWide<A, B, P> {
    fn default() -> Self {
        assert!(
            A <= 64 && B <= 64 && P <= 64 && A + B <= 127,
            "MulWide<{A}, {B}, {P}>"
        );
        MulWide {
            clock: Default::default(),
            a: Default::default(),
            b: Default::default(),
            p: Default::default(),
            _a_reg: 0,
            _b_reg: 0,
        }
    }
}

impl<const A: usize, const B: usize, const P: usize> Logic for MulWide<A, B, P> {
    fn update(&mut self) {
        if self.clock.pos_edge() {
            let prod = i128::from(self._a_reg) * i128::from(self._b_reg);
            let mask = if P == 64 { u64::MAX } else { (1u64 << P) - 1 };
            self.p.next = ((prod as u64) & mask).to_bits();
            self._a_reg = sext(self.a.val().to_u64(), A);
            self._b_reg = sext(self.b.val().to_u64(), B);
        }
    }

    fn connect(&mut self) {
        self.p.connect();
    }

    fn hdl(&self) -> Verilog {
        Verilog::Custom(format!(
            "\
reg signed [{a1}:0] a_reg;
reg signed [{b1}:0] b_reg;
// the full product first: a narrower expression context would lose its high bits
wire signed [{ab1}:0] product = a_reg * b_reg;

initial begin
   a_reg = {A}'sd0;
   b_reg = {B}'sd0;
   p = {P}'d0;
end

always @(posedge clock) begin
   a_reg <= a;
   b_reg <= b;
   p <= product[{p1}:0];
end
",
            a1 = A - 1,
            b1 = B - 1,
            ab1 = A + B - 1,
            p1 = P - 1
        ))
    }

    fn timing(&self) -> Vec<TimingInfo> {
        vec![TimingInfo {
            name: "mul_wide".into(),
            clock: "clock".into(),
            inputs: vec!["a".into(), "b".into()],
            outputs: vec!["p".into()],
        }]
    }
}
