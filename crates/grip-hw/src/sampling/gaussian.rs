//! One random stream of the sampler: xorshift32 and the Irwin-Hall Gaussian of
//! `grip_model::rng` (`Xorshift32::gaussian_q16`), one deviate per clock.
//!
//! On a clock edge with `load` the state takes `seed`; with `step` the state advances two
//! xorshift steps (a = xs(state), b = xs(a)) and the deviate register takes
//! `g = ((a.lo + a.hi + b.lo + b.hi - 131070) * 113512) >> 16`, so the outputs after a step equal
//! the model's state and `gaussian_q16()` result. The multiply by the constant 113,512 is a sum of
//! ten shifted copies, computed unsigned with the bias 2^35 - 131070 * 113512 so that no signed
//! arithmetic reaches the emitted Verilog; the 20-bit two's-complement result is the biased
//! quotient with its top bit inverted.

use rust_hdl::prelude::*;

/// 2^35 - 131070 * 113512: makes the biased product non-negative.
pub const PRODUCT_BIAS: u64 = (1u64 << 35) - 131_070 * 113_512;

#[derive(LogicBlock)]
pub struct GaussianRng {
    /// Clock of the sampler.
    pub clock: Signal<In, Clock>,
    /// Load `seed` into the state (has priority over `step`).
    pub load: Signal<In, Bit>,
    /// Seed word (must not be 0: xorshift32 stays at 0).
    pub seed: Signal<In, Bits<32>>,
    /// Advance two xorshift steps and register one Gaussian deviate.
    pub step: Signal<In, Bit>,
    /// Current xorshift32 state.
    pub state: Signal<Out, Bits<32>>,
    /// Last deviate, Q.16 two's complement (range +-3.46 sigma fits 20 bits).
    pub gauss: Signal<Out, Bits<20>>,
    state_reg: DFF<Bits<32>>,
    gauss_reg: DFF<Bits<20>>,
    a1: Signal<Local, Bits<32>>,
    a2: Signal<Local, Bits<32>>,
    a: Signal<Local, Bits<32>>,
    b1: Signal<Local, Bits<32>>,
    b2: Signal<Local, Bits<32>>,
    b: Signal<Local, Bits<32>>,
    sum: Signal<Local, Bits<36>>,
    t: Signal<Local, Bits<36>>,
    bias: Constant<Bits<36>>,
    sign_bit: Constant<Bits<20>>,
}

impl Default for GaussianRng {
    fn default() -> Self {
        GaussianRng {
            clock: Default::default(),
            load: Default::default(),
            seed: Default::default(),
            step: Default::default(),
            state: Default::default(),
            gauss: Default::default(),
            state_reg: Default::default(),
            gauss_reg: Default::default(),
            a1: Default::default(),
            a2: Default::default(),
            a: Default::default(),
            b1: Default::default(),
            b2: Default::default(),
            b: Default::default(),
            sum: Default::default(),
            t: Default::default(),
            bias: Constant::new(PRODUCT_BIAS.to_bits()),
            sign_bit: Constant::new((1u64 << 19).to_bits()),
        }
    }
}

impl Logic for GaussianRng {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clock, state_reg, gauss_reg);
        // two xorshift32 steps (shifts 13, 17, 5), each partial result its own 32-bit signal
        self.a1.next = self.state_reg.q.val() ^ (self.state_reg.q.val() << 13);
        self.a2.next = self.a1.val() ^ (self.a1.val() >> 17);
        self.a.next = self.a2.val() ^ (self.a2.val() << 5);
        self.b1.next = self.a.val() ^ (self.a.val() << 13);
        self.b2.next = self.b1.val() ^ (self.b1.val() >> 17);
        self.b.next = self.b2.val() ^ (self.b2.val() << 5);
        // four 16-bit uniforms, widened before they are added
        self.sum.next = bit_cast::<36, 16>(self.a.val().get_bits::<16>(0))
            + bit_cast::<36, 16>(self.a.val().get_bits::<16>(16))
            + bit_cast::<36, 16>(self.b.val().get_bits::<16>(0))
            + bit_cast::<36, 16>(self.b.val().get_bits::<16>(16));
        // sum * 113512 + bias; 113512 = 2^16 + 2^15 + 2^13 + 2^12 + 2^11 + 2^9 + 2^8 + 2^6 + 2^5 + 2^3
        self.t.next = (self.sum.val() << 16)
            + (self.sum.val() << 15)
            + (self.sum.val() << 13)
            + (self.sum.val() << 12)
            + (self.sum.val() << 11)
            + (self.sum.val() << 9)
            + (self.sum.val() << 8)
            + (self.sum.val() << 6)
            + (self.sum.val() << 5)
            + (self.sum.val() << 3)
            + self.bias.val();
        self.state.next = self.state_reg.q.val();
        self.gauss.next = self.gauss_reg.q.val();
        if self.load.val() {
            self.state_reg.d.next = self.seed.val();
        } else if self.step.val() {
            self.state_reg.d.next = self.b.val();
            self.gauss_reg.d.next = self.t.val().get_bits::<20>(16) ^ self.sign_bit.val();
        }
    }
}

/// A 20-bit two's-complement word as i32.
pub fn sign_extend_20(x: u64) -> i32 {
    ((x as i32) << 12) >> 12
}
