//! The draw-weight unit: between the sorter and the resampler, the weight each sample is drawn
//! with, exactly `grip_model::blocks::draw_weight`.
//!
//! The sorter hands its entries over in rank order, so the first push after `clear` is the
//! iteration's best weight; the unit keeps it and turns every weight `w` (the first included) into
//! `2^(-beta (best - w))`, linear between powers of two: `e = ((best - w) beta) >> 8` halvings in
//! Q.8 (`best - w` saturating at 0), `d = ((512 - (e & 255)) << 7) >> (e >> 8)`, and 0 from 17
//! halvings on. `beta` (`sharpness`) 0 passes the weights through (the paper's draw in proportion
//! to the weight). The draws of a load sum to at most M x 2^16, which the resampler's 28-bit CDF
//! holds for M <= 1024.
//!
//! Pipeline, one push per clock, [`LATENCY`] clocks from `push` to `out_valid`: the gap
//! `best - w` into a multiplier (operand and product registers), then the shift into the output
//! register. Index and weight travel beside it.

pub mod cosim;

use crate::prim::mul_wide::MulWide;
use grip_model::fixed::{RATIO_BITS, SAMPLE_INDEX_BITS, SHARPNESS_BITS};
use rust_hdl::prelude::*;

/// Clocks from a push to its draw weight on the outputs.
pub const LATENCY: u32 = 3;
/// The multiplier's operands, signed (both non-negative): the gap `best - w` and beta.
const GAP_SIGNED_BITS: usize = RATIO_BITS + 1;
const SHARPNESS_SIGNED_BITS: usize = SHARPNESS_BITS + 1;
/// `(best - w) beta` (below 2^25): halvings in Q.8.
const PRODUCT_BITS: usize = RATIO_BITS + SHARPNESS_BITS;
/// The fraction of a halving (`e & 255`, Q.8) and `512 - (e & 255)`.
const PART_BITS: usize = 8;
const FRACTION_BITS: usize = PART_BITS + 2;
/// Whole halvings, `e >> 8`.
const HALVING_BITS: usize = PRODUCT_BITS - 16;

#[derive(LogicBlock)]
pub struct DrawWeight {
    pub clock: Signal<In, Clock>,
    /// Resampling sharpness beta, 0..=255, taken with each push; 0 passes the weight through.
    pub sharpness: Signal<In, Bits<SHARPNESS_BITS>>,
    /// Begin a load: the next push is the best sample (rank 0). Has priority over `push`.
    pub clear: Signal<In, Bit>,
    /// One sorted entry: the sample index and its weight (Q1.16, any 17-bit value).
    pub push: Signal<In, Bit>,
    pub push_index: Signal<In, Bits<SAMPLE_INDEX_BITS>>,
    pub push_weight: Signal<In, Bits<RATIO_BITS>>,
    /// The push of [`LATENCY`] clocks earlier, its index and its draw weight (Q1.16).
    pub out_valid: Signal<Out, Bit>,
    pub out_index: Signal<Out, Bits<SAMPLE_INDEX_BITS>>,
    pub out_weight: Signal<Out, Bits<RATIO_BITS>>,
    /// A push is still in the pipeline (the outputs of a load are not all out).
    pub busy: Signal<Out, Bit>,
    // (best - w) x beta, 18 x 9 bits signed (both operands non-negative), product < 2^25
    mul: MulWide<GAP_SIGNED_BITS, SHARPNESS_SIGNED_BITS, PRODUCT_BITS>,
    best: DFF<Bits<RATIO_BITS>>,
    have_best: DFF<Bit>,
    v1: DFF<Bit>,
    v2: DFF<Bit>,
    v3: DFF<Bit>,
    i1: DFF<Bits<SAMPLE_INDEX_BITS>>,
    i2: DFF<Bits<SAMPLE_INDEX_BITS>>,
    i3: DFF<Bits<SAMPLE_INDEX_BITS>>,
    w1: DFF<Bits<RATIO_BITS>>,
    w2: DFF<Bits<RATIO_BITS>>,
    // the push's sharpness was 0: pass its weight through
    pass1: DFF<Bit>,
    pass2: DFF<Bit>,
    draw: DFF<Bits<RATIO_BITS>>,
    gap: Signal<Local, Bits<RATIO_BITS>>,
    halvings: Signal<Local, Bits<HALVING_BITS>>,
    /// e & 255, the fraction of a halving.
    part: Signal<Local, Bits<PART_BITS>>,
    fraction: Signal<Local, Bits<FRACTION_BITS>>,
    mantissa: Signal<Local, Bits<RATIO_BITS>>,
    zero17: Constant<Bits<RATIO_BITS>>,
    zero8: Constant<Bits<SHARPNESS_BITS>>,
    c512: Constant<Bits<FRACTION_BITS>>,
    c17: Constant<Bits<HALVING_BITS>>,
}

impl Default for DrawWeight {
    fn default() -> Self {
        DrawWeight {
            clock: Default::default(),
            sharpness: Default::default(),
            clear: Default::default(),
            push: Default::default(),
            push_index: Default::default(),
            push_weight: Default::default(),
            out_valid: Default::default(),
            out_index: Default::default(),
            out_weight: Default::default(),
            busy: Default::default(),
            mul: Default::default(),
            best: Default::default(),
            have_best: Default::default(),
            v1: Default::default(),
            v2: Default::default(),
            v3: Default::default(),
            i1: Default::default(),
            i2: Default::default(),
            i3: Default::default(),
            w1: Default::default(),
            w2: Default::default(),
            pass1: Default::default(),
            pass2: Default::default(),
            draw: Default::default(),
            gap: Default::default(),
            halvings: Default::default(),
            part: Default::default(),
            fraction: Default::default(),
            mantissa: Default::default(),
            zero17: Constant::new(0u64.to_bits()),
            zero8: Constant::new(0u64.to_bits()),
            c512: Constant::new(512u64.to_bits()),
            c17: Constant::new(17u64.to_bits()),
        }
    }
}

impl Logic for DrawWeight {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self, clock, best, have_best, v1, v2, v3, i1, i2, i3, w1, w2, pass1, pass2, draw
        );
        clock!(self, clock, mul);
        // stage 0: the gap to the best weight (0 for the best itself, the load's first push)
        self.gap.next = self.zero17.val();
        if self.have_best.q.val() & (self.push_weight.val() <= self.best.q.val()) {
            self.gap.next = self.best.q.val() - self.push_weight.val();
        }
        self.mul.a.next = bit_cast::<GAP_SIGNED_BITS, RATIO_BITS>(self.gap.val());
        self.mul.b.next = bit_cast::<SHARPNESS_SIGNED_BITS, SHARPNESS_BITS>(self.sharpness.val());
        if self.clear.val() {
            self.have_best.d.next = false;
        } else if self.push.val() & !self.have_best.q.val() {
            self.best.d.next = self.push_weight.val();
            self.have_best.d.next = true;
        }
        self.v1.d.next = self.push.val() & !self.clear.val();
        self.i1.d.next = self.push_index.val();
        self.w1.d.next = self.push_weight.val();
        self.pass1.d.next = self.sharpness.val() == self.zero8.val();
        // stage 1: the multiplier's operand registers
        self.v2.d.next = self.v1.q.val();
        self.i2.d.next = self.i1.q.val();
        self.w2.d.next = self.w1.q.val();
        self.pass2.d.next = self.pass1.q.val();
        // stage 2: e = p >> 8 on the product register; 2^(-e / 256) into the output register
        self.halvings.next = self.mul.p.val().get_bits::<HALVING_BITS>(16);
        self.part.next = self.mul.p.val().get_bits::<PART_BITS>(8);
        self.fraction.next =
            self.c512.val() - bit_cast::<FRACTION_BITS, PART_BITS>(self.part.val());
        self.mantissa.next = bit_cast::<RATIO_BITS, FRACTION_BITS>(self.fraction.val()) << 7;
        if self.pass2.q.val() {
            self.draw.d.next = self.w2.q.val();
        } else if self.halvings.val() >= self.c17.val() {
            self.draw.d.next = self.zero17.val();
        } else {
            self.draw.d.next = self.mantissa.val() >> self.halvings.val().get_bits::<5>(0);
        }
        self.v3.d.next = self.v2.q.val();
        self.i3.d.next = self.i2.q.val();
        self.out_valid.next = self.v3.q.val();
        self.out_index.next = self.i3.q.val();
        self.out_weight.next = self.draw.q.val();
        self.busy.next = self.v1.q.val() | self.v2.q.val() | self.v3.q.val();
    }
}

/// The draw-weight unit's Verilog module.
pub const MODULE: &str = "grip_draw_weight";

/// The draw-weight unit's Verilog, top module [`MODULE`].
pub fn verilog() -> String {
    let mut uut = DrawWeight::default();
    uut.connect_all();
    crate::emit::verilog_named(&uut, MODULE)
}
