//! A signed 27 x 18 multiplier with registered operands and product: the shape of one DSP48E2
//! (AREG = BREG = 1, MREG/PREG = 1), latency 2 clocks. rust-hdl multiplies only 16 x 16 bits, so
//! the block is a leaf: a Rust `update` for simulation and hand-written Verilog for synthesis.
//!
//! Ports carry two's-complement words as `Bits`: `a` 27 bits, `b` 18 bits, `p` 45 bits (the full
//! product: no rounding, no overflow).

use rust_hdl::prelude::*;

/// Operand and product widths.
pub const A_BITS: usize = 27;
pub const B_BITS: usize = 18;
pub const P_BITS: usize = A_BITS + B_BITS;

/// Sign-extend the low `n` bits of `x`.
pub fn sext(x: u64, n: usize) -> i64 {
    ((x << (64 - n)) as i64) >> (64 - n)
}

/// The low `n` bits of a two's-complement value.
pub fn wrap(x: i64, n: usize) -> u64 {
    if n >= 64 {
        x as u64
    } else {
        (x as u64) & ((1u64 << n) - 1)
    }
}

/// The product as a multiplier array forms it: the partial products `a 2^i` of the multiplier's
/// bits added modulo 2^45, the sign bit's one subtracted (two's complement weight -2^17). The
/// simulation computes the product this way, so that the tests' exact products (i128) check it
/// against an independent formulation.
pub fn shift_add_product(a: i64, b: i64) -> u64 {
    let (a, b) = (wrap(a, P_BITS), wrap(b, B_BITS));
    let mut acc = 0u64;
    for i in 0..B_BITS {
        if b >> i & 1 == 1 {
            let partial = a << i;
            acc = if i == B_BITS - 1 {
                acc.wrapping_sub(partial)
            } else {
                acc.wrapping_add(partial)
            };
        }
    }
    acc & ((1 << P_BITS) - 1)
}

#[derive(LogicBlock, Default)]
pub struct DspMul27x18 {
    pub clock: Signal<In, Clock>,
    /// Multiplicand, 27-bit two's complement.
    pub a: Signal<In, Bits<A_BITS>>,
    /// Multiplier, 18-bit two's complement.
    pub b: Signal<In, Bits<B_BITS>>,
    /// Product of the operands presented two clocks earlier, 45-bit two's complement.
    pub p: Signal<Out, Bits<P_BITS>>,
    /// Operand registers of the simulation (underscored: the derive skips them).
    _a_reg: i64,
    _b_reg: i64,
}

impl Logic for DspMul27x18 {
    fn update(&mut self) {
        if self.clock.pos_edge() {
            // every register takes its input at once: the product uses the old operand registers
            self.p.next = shift_add_product(self._a_reg, self._b_reg).to_bits();
            self._a_reg = sext(self.a.val().to_u64(), A_BITS);
            self._b_reg = sext(self.b.val().to_u64(), B_BITS);
        }
    }

    fn connect(&mut self) {
        self.p.connect();
    }

    fn hdl(&self) -> Verilog {
        Verilog::Custom(
            "\
reg signed [26:0] a_reg;
reg signed [17:0] b_reg;

initial begin
   a_reg = 27'sd0;
   b_reg = 18'sd0;
   p = 45'd0;
end

always @(posedge clock) begin
   a_reg <= a;
   b_reg <= b;
   p <= a_reg * b_reg;
end
"
            .into(),
        )
    }

    fn timing(&self) -> Vec<TimingInfo> {
        vec![TimingInfo {
            name: "dsp_mul".into(),
            clock: "clock".into(),
            inputs: vec!["a".into(), "b".into()],
            outputs: vec!["p".into()],
        }]
    }
}
