//! The high word of an unsigned 32 x 28 product, `(a b) >> 32`, latency 2 clocks: the resampler's
//! draw `(u total) >> 32` (an xorshift32 word times the CDF total, at most 1024 * (2^17 - 1) <
//! 2^28). A leaf with hand-written Verilog: rust-hdl multiplies only 16 x 16 bits.
//!
//! The product is split in four 16 x 14 partial products, one DSP48E2 each, taken straight from
//! the operands (the caller drives them from registers) and registered in the first clock; the
//! second clock sums them in the fabric and registers the high word. No path holds a DSP and a
//! wide adder in series, which one registered 32 x 28 multiply did (`docs/timing.md`).

use rust_hdl::prelude::*;

/// Operand widths (the hand-written Verilog below is for these).
pub const A_BITS: usize = 32;
pub const B_BITS: usize = 28;

#[derive(LogicBlock, Default)]
pub struct MulHi32x28 {
    pub clock: Signal<In, Clock>,
    /// Operands: drive them from registers (they go straight into the DSPs).
    pub a: Signal<In, Bits<A_BITS>>,
    pub b: Signal<In, Bits<B_BITS>>,
    /// `(a b) >> 32` of the operands presented two clocks earlier.
    pub hi: Signal<Out, Bits<B_BITS>>,
    /// The registered product of the simulation (underscored: the derive skips it).
    _product: u64,
}

impl Logic for MulHi32x28 {
    fn update(&mut self) {
        if self.clock.pos_edge() {
            self.hi.next = (self._product >> 32).to_bits();
            self._product = self.a.val().to_u64() * self.b.val().to_u64();
        }
    }

    fn connect(&mut self) {
        self.hi.connect();
    }

    fn hdl(&self) -> Verilog {
        Verilog::Custom(
            "\
// a = a_hi 2^16 + a_lo, b = b_hi 2^14 + b_lo: four 16 x 14 products, one DSP48E2 each
reg [29:0] p_ll;
reg [29:0] p_lh;
reg [29:0] p_hl;
reg [29:0] p_hh;
// the sums at the product's full 60 bits, two halves then the whole
wire [59:0] low_sum = {30'd0, p_ll} + {16'd0, p_lh, 14'd0};
wire [59:0] high_sum = {14'd0, p_hl, 16'd0} + {p_hh, 30'd0};
wire [59:0] product = low_sum + high_sum;

initial begin
   p_ll = 30'd0;
   p_lh = 30'd0;
   p_hl = 30'd0;
   p_hh = 30'd0;
   hi = 28'd0;
end

always @(posedge clock) begin
   p_ll <= a[15:0] * b[13:0];
   p_lh <= a[15:0] * b[27:14];
   p_hl <= a[31:16] * b[13:0];
   p_hh <= a[31:16] * b[27:14];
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
