//! The high word of an unsigned 32 x 28 product, `(a b) >> 32`, with registered operands and a
//! registered result: latency 2 clocks. The resampler's draw `(u total) >> 32` (an xorshift32
//! word times the CDF total, at most 1024 * (2^17 - 1) < 2^28). A leaf with hand-written Verilog:
//! rust-hdl multiplies only 16 x 16 bits. Synthesis splits the 60-bit product over DSP48E2s.

use rust_hdl::prelude::*;

#[derive(LogicBlock, Default)]
pub struct MulHi32x28 {
    pub clock: Signal<In, Clock>,
    pub a: Signal<In, Bits<32>>,
    pub b: Signal<In, Bits<28>>,
    /// `(a b) >> 32` of the operands presented two clocks earlier.
    pub hi: Signal<Out, Bits<28>>,
    /// Operand registers of the simulation (underscored: the derive skips them).
    _a_reg: u64,
    _b_reg: u64,
}

impl Logic for MulHi32x28 {
    fn update(&mut self) {
        if self.clock.pos_edge() {
            self.hi.next = ((self._a_reg * self._b_reg) >> 32).to_bits();
            self._a_reg = self.a.val().to_u64();
            self._b_reg = self.b.val().to_u64();
        }
    }

    fn connect(&mut self) {
        self.hi.connect();
    }

    fn hdl(&self) -> Verilog {
        Verilog::Custom(
            "\
reg [31:0] a_reg;
reg [27:0] b_reg;
// the full 60-bit product: a narrower expression context would drop its high bits
wire [59:0] product = a_reg * b_reg;

initial begin
   a_reg = 32'd0;
   b_reg = 28'd0;
   hi = 28'd0;
end

always @(posedge clock) begin
   a_reg <= a;
   b_reg <= b;
   hi <= product[59:32];
end
"
            .into(),
        )
    }

    fn timing(&self) -> Vec<TimingInfo> {
        vec![TimingInfo {
            name: "mul_hi".into(),
            clock: "clock".into(),
            inputs: vec!["a".into(), "b".into()],
            outputs: vec!["hi".into()],
        }]
    }
}
