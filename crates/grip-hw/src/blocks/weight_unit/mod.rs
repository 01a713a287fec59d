//! The weight unit: eq. 7 from one sample's counts, exactly `grip_model::likelihood::weight_q16`.
//!
//! `I_r = ratio(inliers, rendered)`, `I_e = ratio(edge_inliers, edges)` with
//! `ratio(n, d) = 0` for `d = 0`, `2^16` for `n >= d`, else `floor(2^16 n / d)`; then
//! `w = min((a_box min(c, 2^16) + a_r I_r + a_e I_e + 2^15) >> 16, 2^16)`.
//!
//! The two ratios come from two radix-2 restoring dividers working side by side (16 quotient
//! bits, one per clock: `n < d` keeps every partial remainder below `d`), the three products from
//! three DSP48E2 multipliers (ratio on the 27-bit port, alpha on the 18-bit port). One sample
//! takes [`CYCLES`] clocks from `start` to `done`. A raster core needs tens of thousands of clocks
//! per sample, so one shared unit serves every core; a pipelined divider would buy nothing.
//!
//! Widths: counts 21 bits (a 1024 x 1024 frame has 2^20 pixels), score and alphas 17 bits
//! (Q1.16 up to 1.0 = 0x10000; a score above 1.0 is clamped), weight 17 bits.

pub mod cosim;

use crate::prim::dsp_mul::{DspMul27x18, A_BITS as DSP_A_BITS, B_BITS as DSP_B_BITS};
use grip_model::fixed::{RATIO_BITS, RATIO_FRAC};
use rust_hdl::prelude::*;

/// Width of the four counts: the raster core's counters, whose outputs they are.
pub use crate::blocks::depth_buffer::COUNT_BITS;
/// `done` is high (with the weight) this many clocks after the clock in which `start` was taken.
pub const CYCLES: u32 = 20;
/// A ratio's quotient bits below 1.0, one per division step.
const QUOTIENT_BITS: usize = RATIO_FRAC as usize;
/// The division's and the fill's step counter (0..=15).
const STEP_BITS: usize = 5;
/// A partial remainder doubled, before the trial subtraction.
const TWICE_BITS: usize = COUNT_BITS + 1;
/// The sum of the three Q1.16 x Q1.16 products and the rounding half, Q4.32 (at most
/// 3 * 2^32 + 2^15: two bits to spare).
const SUM_BITS: usize = 36;
/// The sum's integer part and first fraction bits above the shift by 16, compared with 1.0.
const SUM_HIGH_BITS: usize = SUM_BITS - RATIO_FRAC as usize;

/// Controller states.
#[derive(Copy, Clone, Debug, PartialEq, LogicState)]
pub enum WeightState {
    Idle,
    /// One quotient bit of both ratios per clock.
    Divide,
    /// Ratios stable; the DSP operand and product registers fill.
    Multiply,
    /// Products summed, rounded and saturated into the weight register.
    Sum,
}

#[derive(LogicBlock)]
pub struct WeightUnit {
    pub clock: Signal<In, Clock>,
    /// Synchronous reset (active high): back to idle.
    pub reset: Signal<In, Bit>,
    /// Begin a sample (ignored while `busy`); counts and score are taken at this edge.
    pub start: Signal<In, Bit>,
    /// |r|: rendered pixels.
    pub rendered: Signal<In, Bits<COUNT_BITS>>,
    /// Rendered pixels within epsilon of a valid observed depth.
    pub inliers: Signal<In, Bits<COUNT_BITS>>,
    /// Rendered contour pixels.
    pub edges: Signal<In, Bits<COUNT_BITS>>,
    /// Contour pixels that are depth inliers on an observed edge.
    pub edge_inliers: Signal<In, Bits<COUNT_BITS>>,
    /// Detection score c, Q1.16.
    pub score: Signal<In, Bits<RATIO_BITS>>,
    /// Weights of eq. 7, Q1.16 (configuration: held while the unit runs).
    pub alpha_box: Signal<In, Bits<RATIO_BITS>>,
    pub alpha_raw: Signal<In, Bits<RATIO_BITS>>,
    pub alpha_edge: Signal<In, Bits<RATIO_BITS>>,
    /// A sample is in flight.
    pub busy: Signal<Out, Bit>,
    /// High for one clock when `weight` holds the result of the last sample.
    pub done: Signal<Out, Bit>,
    /// The sample's weight, Q1.16 (held until the next result).
    pub weight: Signal<Out, Bits<RATIO_BITS>>,
    state: DFF<WeightState>,
    count: DFF<Bits<STEP_BITS>>,
    // divider lane r: inliers / rendered
    den_r: DFF<Bits<COUNT_BITS>>,
    rem_r: DFF<Bits<COUNT_BITS>>,
    quo_r: DFF<Bits<QUOTIENT_BITS>>,
    zero_r: DFF<Bit>,
    full_r: DFF<Bit>,
    twice_r: Signal<Local, Bits<TWICE_BITS>>,
    diff_r: Signal<Local, Bits<TWICE_BITS>>,
    // divider lane e: edge_inliers / edges
    den_e: DFF<Bits<COUNT_BITS>>,
    rem_e: DFF<Bits<COUNT_BITS>>,
    quo_e: DFF<Bits<QUOTIENT_BITS>>,
    zero_e: DFF<Bit>,
    full_e: DFF<Bit>,
    twice_e: Signal<Local, Bits<TWICE_BITS>>,
    diff_e: Signal<Local, Bits<TWICE_BITS>>,
    score_reg: DFF<Bits<RATIO_BITS>>,
    ratio_r: Signal<Local, Bits<DSP_A_BITS>>,
    ratio_e: Signal<Local, Bits<DSP_A_BITS>>,
    mul_box: DspMul27x18,
    mul_raw: DspMul27x18,
    mul_edge: DspMul27x18,
    acc: Signal<Local, Bits<SUM_BITS>>,
    weight_reg: DFF<Bits<RATIO_BITS>>,
    done_reg: DFF<Bit>,
    one: Constant<Bits<RATIO_BITS>>,
    half: Constant<Bits<SUM_BITS>>,
    last_bit: Constant<Bits<STEP_BITS>>,
    last_fill: Constant<Bits<STEP_BITS>>,
    // exact-width literals (a bare `0` or `1` is emitted as a 32-bit constant)
    zero_count: Constant<Bits<COUNT_BITS>>,
    zero27: Constant<Bits<DSP_A_BITS>>,
    zero16: Constant<Bits<QUOTIENT_BITS>>,
    lsb16: Constant<Bits<QUOTIENT_BITS>>,
    zero5: Constant<Bits<STEP_BITS>>,
    one5: Constant<Bits<STEP_BITS>>,
}

impl Default for WeightUnit {
    fn default() -> Self {
        WeightUnit {
            clock: Default::default(),
            reset: Default::default(),
            start: Default::default(),
            rendered: Default::default(),
            inliers: Default::default(),
            edges: Default::default(),
            edge_inliers: Default::default(),
            score: Default::default(),
            alpha_box: Default::default(),
            alpha_raw: Default::default(),
            alpha_edge: Default::default(),
            busy: Default::default(),
            done: Default::default(),
            weight: Default::default(),
            state: Default::default(),
            count: Default::default(),
            den_r: Default::default(),
            rem_r: Default::default(),
            quo_r: Default::default(),
            zero_r: Default::default(),
            full_r: Default::default(),
            twice_r: Default::default(),
            diff_r: Default::default(),
            den_e: Default::default(),
            rem_e: Default::default(),
            quo_e: Default::default(),
            zero_e: Default::default(),
            full_e: Default::default(),
            twice_e: Default::default(),
            diff_e: Default::default(),
            score_reg: Default::default(),
            ratio_r: Default::default(),
            ratio_e: Default::default(),
            mul_box: Default::default(),
            mul_raw: Default::default(),
            mul_edge: Default::default(),
            acc: Default::default(),
            weight_reg: Default::default(),
            done_reg: Default::default(),
            one: Constant::new(0x10000u64.to_bits()),
            half: Constant::new((1u64 << 15).to_bits()),
            last_bit: Constant::new(15u64.to_bits()),
            last_fill: Constant::new(1u64.to_bits()),
            zero_count: Constant::new(0u64.to_bits()),
            zero27: Constant::new(0u64.to_bits()),
            zero16: Constant::new(0u64.to_bits()),
            lsb16: Constant::new(1u64.to_bits()),
            zero5: Constant::new(0u64.to_bits()),
            one5: Constant::new(1u64.to_bits()),
        }
    }
}

impl Logic for WeightUnit {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self, clock, state, count, den_r, rem_r, quo_r, zero_r, full_r, den_e, rem_e, quo_e,
            zero_e, full_e, score_reg, weight_reg, done_reg
        );
        self.mul_box.clock.next = self.clock.val();
        self.mul_raw.clock.next = self.clock.val();
        self.mul_edge.clock.next = self.clock.val();
        // the partial remainders doubled, one bit wider so no carry is lost
        self.twice_r.next = bit_cast::<TWICE_BITS, COUNT_BITS>(self.rem_r.q.val()) << 1;
        self.twice_e.next = bit_cast::<TWICE_BITS, COUNT_BITS>(self.rem_e.q.val()) << 1;
        self.diff_r.next =
            self.twice_r.val() - bit_cast::<TWICE_BITS, COUNT_BITS>(self.den_r.q.val());
        self.diff_e.next =
            self.twice_e.val() - bit_cast::<TWICE_BITS, COUNT_BITS>(self.den_e.q.val());
        // the ratios: 0 for an empty denominator, 1.0 when num >= den, else the quotient
        if self.zero_r.q.val() {
            self.ratio_r.next = self.zero27.val();
        } else if self.full_r.q.val() {
            self.ratio_r.next = bit_cast::<DSP_A_BITS, RATIO_BITS>(self.one.val());
        } else {
            self.ratio_r.next = bit_cast::<DSP_A_BITS, QUOTIENT_BITS>(self.quo_r.q.val());
        }
        if self.zero_e.q.val() {
            self.ratio_e.next = self.zero27.val();
        } else if self.full_e.q.val() {
            self.ratio_e.next = bit_cast::<DSP_A_BITS, RATIO_BITS>(self.one.val());
        } else {
            self.ratio_e.next = bit_cast::<DSP_A_BITS, QUOTIENT_BITS>(self.quo_e.q.val());
        }
        self.mul_box.a.next = bit_cast::<DSP_A_BITS, RATIO_BITS>(self.score_reg.q.val());
        self.mul_box.b.next = bit_cast::<DSP_B_BITS, RATIO_BITS>(self.alpha_box.val());
        self.mul_raw.a.next = self.ratio_r.val();
        self.mul_raw.b.next = bit_cast::<DSP_B_BITS, RATIO_BITS>(self.alpha_raw.val());
        self.mul_edge.a.next = self.ratio_e.val();
        self.mul_edge.b.next = bit_cast::<DSP_B_BITS, RATIO_BITS>(self.alpha_edge.val());
        // each product < 2^33 (17 x 17 bits), their sum < 2^35: 36 bits hold it exactly
        self.acc.next = self.mul_box.p.val().get_bits::<SUM_BITS>(0)
            + self.mul_raw.p.val().get_bits::<SUM_BITS>(0)
            + self.mul_edge.p.val().get_bits::<SUM_BITS>(0)
            + self.half.val();
        self.done_reg.d.next = false;
        self.busy.next = self.state.q.val() != WeightState::Idle;
        self.done.next = self.done_reg.q.val();
        self.weight.next = self.weight_reg.q.val();
        match self.state.q.val() {
            WeightState::Idle => {
                if self.start.val() {
                    self.den_r.d.next = self.rendered.val();
                    self.rem_r.d.next = self.inliers.val();
                    self.zero_r.d.next = self.rendered.val() == self.zero_count.val();
                    self.full_r.d.next = self.inliers.val() >= self.rendered.val();
                    self.den_e.d.next = self.edges.val();
                    self.rem_e.d.next = self.edge_inliers.val();
                    self.zero_e.d.next = self.edges.val() == self.zero_count.val();
                    self.full_e.d.next = self.edge_inliers.val() >= self.edges.val();
                    if self.score.val() > self.one.val() {
                        self.score_reg.d.next = self.one.val();
                    } else {
                        self.score_reg.d.next = self.score.val();
                    }
                    self.quo_r.d.next = self.zero16.val();
                    self.quo_e.d.next = self.zero16.val();
                    self.count.d.next = self.zero5.val();
                    self.state.d.next = WeightState::Divide;
                }
            }
            WeightState::Divide => {
                // restoring division step; with num < den the remainder stays below den
                if self.twice_r.val() >= bit_cast::<TWICE_BITS, COUNT_BITS>(self.den_r.q.val()) {
                    self.rem_r.d.next = self.diff_r.val().get_bits::<COUNT_BITS>(0);
                    self.quo_r.d.next = (self.quo_r.q.val() << 1) | self.lsb16.val();
                } else {
                    self.rem_r.d.next = self.twice_r.val().get_bits::<COUNT_BITS>(0);
                    self.quo_r.d.next = self.quo_r.q.val() << 1;
                }
                if self.twice_e.val() >= bit_cast::<TWICE_BITS, COUNT_BITS>(self.den_e.q.val()) {
                    self.rem_e.d.next = self.diff_e.val().get_bits::<COUNT_BITS>(0);
                    self.quo_e.d.next = (self.quo_e.q.val() << 1) | self.lsb16.val();
                } else {
                    self.rem_e.d.next = self.twice_e.val().get_bits::<COUNT_BITS>(0);
                    self.quo_e.d.next = self.quo_e.q.val() << 1;
                }
                self.count.d.next = self.count.q.val() + self.one5.val();
                if self.count.q.val() == self.last_bit.val() {
                    self.count.d.next = self.zero5.val();
                    self.state.d.next = WeightState::Multiply;
                }
            }
            WeightState::Multiply => {
                // two clocks for the operand and product registers of the DSPs
                self.count.d.next = self.count.q.val() + self.one5.val();
                if self.count.q.val() == self.last_fill.val() {
                    self.state.d.next = WeightState::Sum;
                }
            }
            WeightState::Sum => {
                if self.acc.val().get_bits::<SUM_HIGH_BITS>(16)
                    > bit_cast::<SUM_HIGH_BITS, RATIO_BITS>(self.one.val())
                {
                    self.weight_reg.d.next = self.one.val();
                } else {
                    self.weight_reg.d.next = self.acc.val().get_bits::<RATIO_BITS>(16);
                }
                self.done_reg.d.next = true;
                self.state.d.next = WeightState::Idle;
            }
        }
        if self.reset.val() {
            self.done_reg.d.next = false;
            self.state.d.next = WeightState::Idle;
        }
    }
}

/// The weight unit's Verilog module.
pub const MODULE: &str = "grip_weight_unit";

/// The weight unit's Verilog, top module [`MODULE`].
pub fn verilog() -> String {
    let mut uut = WeightUnit::default();
    uut.connect_all();
    crate::emit::verilog_named(&uut, MODULE)
}
