//! `grip_model::fixed::mul_q16` on Q2.16 words: `(a b + 2^15) >> 16`, on one DSP48E2 multiplier.
//! Latency 2 clocks (the DSP's operand and product registers); the rounding add is combinational
//! on the product register.

use crate::prim::dsp_mul::{DspMul27x18, A_BITS as DSP_A_BITS, P_BITS as DSP_P_BITS};
use grip_model::fixed::TRIG_BITS;
use rust_hdl::prelude::*;

#[derive(LogicBlock)]
pub struct MulQ16 {
    pub clock: Signal<In, Clock>,
    /// Q2.16 operands, 18-bit two's complement.
    pub a: Signal<In, Bits<TRIG_BITS>>,
    pub b: Signal<In, Bits<TRIG_BITS>>,
    /// Rounded product of the operands of two clocks earlier, Q2.16 (|a b| <= 2 assumed: the
    /// rotation's operands are sines and cosines).
    pub p: Signal<Out, Bits<TRIG_BITS>>,
    dsp: DspMul27x18,
    a_ext: Signal<Local, Bits<DSP_A_BITS>>,
    rounded: Signal<Local, Bits<DSP_P_BITS>>,
    sign_fill: Constant<Bits<DSP_A_BITS>>,
    half: Constant<Bits<DSP_P_BITS>>,
}

impl Default for MulQ16 {
    fn default() -> Self {
        MulQ16 {
            clock: Default::default(),
            a: Default::default(),
            b: Default::default(),
            p: Default::default(),
            dsp: Default::default(),
            a_ext: Default::default(),
            rounded: Default::default(),
            sign_fill: Constant::new(
                (((1u64 << DSP_A_BITS) - 1) ^ ((1u64 << TRIG_BITS) - 1)).to_bits(),
            ),
            half: Constant::new((1u64 << 15).to_bits()),
        }
    }
}

impl Logic for MulQ16 {
    #[hdl_gen]
    fn update(&mut self) {
        self.dsp.clock.next = self.clock.val();
        // sign-extend a to the DSP's 27-bit port: copy the sign into bits 26..18
        if self.a.val().get_bit(17) {
            self.a_ext.next =
                bit_cast::<DSP_A_BITS, TRIG_BITS>(self.a.val()) | self.sign_fill.val();
        } else {
            self.a_ext.next = bit_cast::<DSP_A_BITS, TRIG_BITS>(self.a.val());
        }
        self.dsp.a.next = self.a_ext.val();
        self.dsp.b.next = self.b.val();
        self.rounded.next = self.dsp.p.val() + self.half.val();
        self.p.next = self.rounded.val().get_bits::<TRIG_BITS>(16);
    }
}
