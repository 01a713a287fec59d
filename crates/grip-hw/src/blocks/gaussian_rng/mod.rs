//! One random stream of the sampler: xorshift32 and the Irwin-Hall Gaussian of
//! `grip_model::rng` (`Xorshift32::gaussian_q16`), one deviate per clock.
//!
//! On a clock edge with `load` the state takes `seed`; with `step` the state advances two
//! xorshift steps (a = xs(state), b = xs(a)) and the centred sum register takes
//! `s = a.lo + a.hi + b.lo + b.hi - 131070` (19-bit two's complement, |s| <= 131070). A DSP48E2
//! ([`DspMul27x18`], two clocks) multiplies it by the constant 113,512 (sqrt(3) in Q.16), and the
//! deviate `g = (s * 113512) >> 16` is bits 35..16 of its product, so [`LATENCY`] clocks after a
//! step `gauss` equals the model's `gaussian_q16()` result of that step (steps may come every
//! clock; without steps the last deviate stays). The state output follows the model's state at
//! once.

pub mod cosim;

use crate::prim::dsp_mul::{DspMul27x18, A_BITS as DSP_A_BITS, B_BITS as DSP_B_BITS};
use grip_model::fixed::RNG_STATE_BITS;
use grip_model::rng::SQRT3_Q16;
use rust_hdl::prelude::*;

/// Width of a deviate: Q.16 two's complement, +-3.46 sigma.
pub const GAUSS_BITS: usize = 20;

/// Clocks from a `step` to its deviate on `gauss` (the centred sum register, then the DSP's
/// operand and product registers).
pub const LATENCY: usize = 3;
/// A 16-bit uniform: half a stream word.
const UNIFORM_BITS: usize = 16;
/// The centred sum of four uniforms, two's complement (|s| <= 131070).
const SUM_BITS: usize = UNIFORM_BITS + 3;
/// `-131070` in [`SUM_BITS`]-bit two's complement: centres the sum of four 16-bit uniforms.
pub const CENTRE_19: u64 = (1u64 << SUM_BITS) - 131_070;

#[derive(LogicBlock)]
pub struct GaussianRng {
    /// Clock of the sampler.
    pub clock: Signal<In, Clock>,
    /// Load `seed` into the state (has priority over `step`).
    pub load: Signal<In, Bit>,
    /// Seed word (must not be 0: xorshift32 stays at 0).
    pub seed: Signal<In, Bits<RNG_STATE_BITS>>,
    /// Advance two xorshift steps and start one Gaussian deviate.
    pub step: Signal<In, Bit>,
    /// Current xorshift32 state.
    pub state: Signal<Out, Bits<RNG_STATE_BITS>>,
    /// The deviate of the step [`LATENCY`] clocks earlier (or of the last step before), Q.16
    /// two's complement (range +-3.46 sigma fits 20 bits).
    pub gauss: Signal<Out, Bits<GAUSS_BITS>>,
    state_reg: DFF<Bits<RNG_STATE_BITS>>,
    /// The centred sum `s` of the last step.
    centred: DFF<Bits<SUM_BITS>>,
    mul: DspMul27x18,
    a1: Signal<Local, Bits<RNG_STATE_BITS>>,
    a2: Signal<Local, Bits<RNG_STATE_BITS>>,
    a: Signal<Local, Bits<RNG_STATE_BITS>>,
    b1: Signal<Local, Bits<RNG_STATE_BITS>>,
    b2: Signal<Local, Bits<RNG_STATE_BITS>>,
    b: Signal<Local, Bits<RNG_STATE_BITS>>,
    sum: Signal<Local, Bits<SUM_BITS>>,
    centre: Constant<Bits<SUM_BITS>>,
    fill: Constant<Bits<DSP_A_BITS>>,
    scale: Constant<Bits<DSP_B_BITS>>,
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
            centred: Default::default(),
            mul: Default::default(),
            a1: Default::default(),
            a2: Default::default(),
            a: Default::default(),
            b1: Default::default(),
            b2: Default::default(),
            b: Default::default(),
            sum: Default::default(),
            centre: Constant::new(CENTRE_19.to_bits()),
            fill: Constant::new((((1u64 << DSP_A_BITS) - 1) ^ ((1u64 << SUM_BITS) - 1)).to_bits()),
            scale: Constant::new((SQRT3_Q16 as u64).to_bits()),
        }
    }
}

impl Logic for GaussianRng {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clock, state_reg, centred);
        self.mul.clock.next = self.clock.val();
        // two xorshift32 steps (shifts 13, 17, 5), each partial result its own 32-bit signal
        self.a1.next = self.state_reg.q.val() ^ (self.state_reg.q.val() << 13);
        self.a2.next = self.a1.val() ^ (self.a1.val() >> 17);
        self.a.next = self.a2.val() ^ (self.a2.val() << 5);
        self.b1.next = self.a.val() ^ (self.a.val() << 13);
        self.b2.next = self.b1.val() ^ (self.b1.val() >> 17);
        self.b.next = self.b2.val() ^ (self.b2.val() << 5);
        // four 16-bit uniforms, widened before they are added, less 131070 (modulo 2^19: the
        // centred sum lies in -131070..=131070)
        self.sum.next =
            bit_cast::<SUM_BITS, UNIFORM_BITS>(self.a.val().get_bits::<UNIFORM_BITS>(0))
                + bit_cast::<SUM_BITS, UNIFORM_BITS>(self.a.val().get_bits::<UNIFORM_BITS>(16))
                + bit_cast::<SUM_BITS, UNIFORM_BITS>(self.b.val().get_bits::<UNIFORM_BITS>(0))
                + bit_cast::<SUM_BITS, UNIFORM_BITS>(self.b.val().get_bits::<UNIFORM_BITS>(16))
                + self.centre.val();
        if self.load.val() {
            self.state_reg.d.next = self.seed.val();
        } else if self.step.val() {
            self.state_reg.d.next = self.b.val();
            self.centred.d.next = self.sum.val();
        }
        // s * 113512 on the DSP: s sign-extended to the 27-bit port, the constant on the 18-bit
        if self.centred.q.val().get_bit(18) {
            self.mul.a.next =
                bit_cast::<DSP_A_BITS, SUM_BITS>(self.centred.q.val()) | self.fill.val();
        } else {
            self.mul.a.next = bit_cast::<DSP_A_BITS, SUM_BITS>(self.centred.q.val());
        }
        self.mul.b.next = self.scale.val();
        self.state.next = self.state_reg.q.val();
        // an arithmetic shift by 16 of a two's-complement word is a bit selection
        self.gauss.next = self.mul.p.val().get_bits::<GAUSS_BITS>(16);
    }
}

/// A 20-bit two's-complement word as i32.
pub fn sign_extend_20(x: u64) -> i32 {
    ((x as i32) << 12) >> 12
}

/// The random stream's Verilog module.
pub const MODULE: &str = "grip_gaussian_rng";

/// The random stream's Verilog, top module [`MODULE`].
pub fn verilog() -> String {
    let mut uut = GaussianRng::default();
    uut.connect_all();
    crate::emit::verilog_named(&uut, MODULE)
}
