//! One precompute slot of the traversal: a drawn triangle's setup held from its `load` until the
//! walker takes it, and its start values computed on the traversal's shared multipliers.
//!
//! The slot's schedule (`pre` counts the clocks after `load`), the same for every slot, so that
//! slots started at least [`START_GAP`] clocks apart never want one multiplier in one clock:
//! - pre 0: the products of the box's first column (edge values `(16 i_lo - xa) dy`,
//!   `(16 j_lo - ya) dx`, and `dy w`, `dx w` for S's steps), pre 1: the last column's
//!   (`(16 i_hi - xa) dy`): the slot is `front` and drives those multipliers' operands;
//! - pre 2: edge values at the first pixel and S's steps, formed by the traversal from the
//!   products; pre 3: the edge values at the last column;
//! - pre 3, 4, 5: `E_k w_k` on the one shared wide multiplier (`sw_turn`; the traversal
//!   registers its operands, then the split product takes two clocks), summed by the
//!   traversal's one accumulator at pre 6 (`sum_first`), 7, 8, when the slot takes the sum as
//!   `S00`; then the slot is `done` until `take`.
//!
//! The sums and differences of the shared products are formed once in the traversal, not per
//! slot: a slot only captures them at its clocks.

use super::DEPTH_SUM_BITS;
use crate::blocks::triangle_setup::bus::SetupIn;
use crate::prim::kept_copies::KeptCopies;
use crate::prim::sext::Sext;
use grip_model::fixed::{
    AREA_BITS, EDGE_DELTA_BITS, EDGE_VALUE_BITS, PIXEL_BITS, RECIP_BITS, SUBPIXEL_BITS,
};
use rust_hdl::prelude::*;

/// Clocks from a slot's `load` to its first `done` clock.
pub const PRE_CLOCKS: u64 = 10;

/// Fewest clocks between two loads: the shared wide multiplier serves a slot three clocks.
pub const START_GAP: u64 = 3;

/// A pixel centre's offset from an edge's start vertex, `16 i - xa`, two's complement
/// (`16 i < 2^14`, `|xa| < 2^15`).
pub const OFFSET_BITS: usize = SUBPIXEL_BITS + 2;
/// The schedule's clock counter `pre` (0..=8).
const PRE_BITS: usize = 4;

#[derive(Copy, Clone, Debug, PartialEq, LogicState)]
pub enum SlotState {
    Idle,
    /// The products of the triangle's start values and steps.
    Pre,
    /// Precomputed: waiting for the walker.
    Done,
}

#[derive(LogicBlock)]
pub struct PrecomputeSlot {
    pub clock: Signal<In, Clock>,
    /// Synchronous reset (active high): the slot empties.
    pub reset: Signal<In, Bit>,
    /// Take the setup on the inputs (when `idle`).
    pub load: Signal<In, Bit>,
    /// The setup of one drawn triangle.
    pub setup: SetupIn,
    /// What the traversal forms once from the shared products, read at this slot's own clocks:
    /// the edge values `(16 i - xa) dy - (16 j - ya) dx` of the products issued two clocks
    /// earlier, S's steps, and the running sum of the wide products.
    pub e0: Signal<In, Bits<EDGE_VALUE_BITS>>,
    pub e1: Signal<In, Bits<EDGE_VALUE_BITS>>,
    pub e2: Signal<In, Bits<EDGE_VALUE_BITS>>,
    pub ds_in: Signal<In, Bits<DEPTH_SUM_BITS>>,
    pub dsy_in: Signal<In, Bits<DEPTH_SUM_BITS>>,
    pub s_sum: Signal<In, Bits<DEPTH_SUM_BITS>>,
    /// The walker takes the precomputed triangle (when `done`).
    pub take: Signal<In, Bit>,
    pub idle: Signal<Out, Bit>,
    pub done: Signal<Out, Bit>,
    /// This clock the slot drives the edge multipliers' operands (`ox`, `oy`, `dx`, `dy`, `w`).
    pub front: Signal<Out, Bit>,
    /// This clock the slot drives the shared wide multiplier's operands (`sw_a`, `sw_b`).
    pub sw_turn: Signal<Out, Bit>,
    /// This clock the first wide product arrives: the running sum restarts.
    pub sum_first: Signal<Out, Bit>,
    pub ox0: Signal<Out, Bits<OFFSET_BITS>>,
    pub oy0: Signal<Out, Bits<OFFSET_BITS>>,
    pub ox1: Signal<Out, Bits<OFFSET_BITS>>,
    pub oy1: Signal<Out, Bits<OFFSET_BITS>>,
    pub ox2: Signal<Out, Bits<OFFSET_BITS>>,
    pub oy2: Signal<Out, Bits<OFFSET_BITS>>,
    pub sw_a: Signal<Out, Bits<EDGE_VALUE_BITS>>,
    pub sw_b: Signal<Out, Bits<RECIP_BITS>>,
    /// The held setup and the precomputed start values (edge values at the box's first pixel and
    /// its last column, S at the first pixel and per pixel and row).
    pub r_d: Signal<Out, Bits<AREA_BITS>>,
    pub r_dx0: Signal<Out, Bits<EDGE_DELTA_BITS>>,
    pub r_dy0: Signal<Out, Bits<EDGE_DELTA_BITS>>,
    pub r_w0: Signal<Out, Bits<RECIP_BITS>>,
    pub r_a0: Signal<Out, Bits<EDGE_VALUE_BITS>>,
    pub r_end0: Signal<Out, Bits<EDGE_VALUE_BITS>>,
    pub r_dx1: Signal<Out, Bits<EDGE_DELTA_BITS>>,
    pub r_dy1: Signal<Out, Bits<EDGE_DELTA_BITS>>,
    pub r_w1: Signal<Out, Bits<RECIP_BITS>>,
    pub r_a1: Signal<Out, Bits<EDGE_VALUE_BITS>>,
    pub r_end1: Signal<Out, Bits<EDGE_VALUE_BITS>>,
    pub r_dx2: Signal<Out, Bits<EDGE_DELTA_BITS>>,
    pub r_dy2: Signal<Out, Bits<EDGE_DELTA_BITS>>,
    pub r_w2: Signal<Out, Bits<RECIP_BITS>>,
    pub r_a2: Signal<Out, Bits<EDGE_VALUE_BITS>>,
    pub r_end2: Signal<Out, Bits<EDGE_VALUE_BITS>>,
    pub r_ilo: Signal<Out, Bits<PIXEL_BITS>>,
    pub r_ihi: Signal<Out, Bits<PIXEL_BITS>>,
    pub r_jlo: Signal<Out, Bits<PIXEL_BITS>>,
    pub r_jhi: Signal<Out, Bits<PIXEL_BITS>>,
    pub r_ds: Signal<Out, Bits<DEPTH_SUM_BITS>>,
    pub r_dsy: Signal<Out, Bits<DEPTH_SUM_BITS>>,
    pub r_s00: Signal<Out, Bits<DEPTH_SUM_BITS>>,
    pub r_bias0: Signal<Out, Bit>,
    pub r_bias1: Signal<Out, Bit>,
    pub r_bias2: Signal<Out, Bit>,
    state: DFF<SlotState>,
    /// `state != Idle`, in four kept copies that enable the latches' four groups, so that the
    /// state's decode for `idle` (the traversal's `ready`) drives a few gates, not 400 enables.
    /// Each copy takes the state's next value as the state does.
    held: KeptCopies<4>,
    next_idle: Signal<Local, Bit>,
    /// `front` next clock (pre 0 follows the load, pre 1 pre 0), so that the select of twelve
    /// multipliers' operands comes from a register.
    front_q: DFF<Bit>,
    /// `sw_turn` next clock (pre 3 to 5 follow pre 2 to 4), for the same reason.
    sw_turn_q: DFF<Bit>,
    pre: DFF<Bits<PRE_BITS>>,
    l_d: DFF<Bits<AREA_BITS>>,
    l_e0_xa: DFF<Bits<SUBPIXEL_BITS>>,
    l_e0_ya: DFF<Bits<SUBPIXEL_BITS>>,
    l_e0_dx: DFF<Bits<EDGE_DELTA_BITS>>,
    l_e0_dy: DFF<Bits<EDGE_DELTA_BITS>>,
    l_e1_xa: DFF<Bits<SUBPIXEL_BITS>>,
    l_e1_ya: DFF<Bits<SUBPIXEL_BITS>>,
    l_e1_dx: DFF<Bits<EDGE_DELTA_BITS>>,
    l_e1_dy: DFF<Bits<EDGE_DELTA_BITS>>,
    l_e2_xa: DFF<Bits<SUBPIXEL_BITS>>,
    l_e2_ya: DFF<Bits<SUBPIXEL_BITS>>,
    l_e2_dx: DFF<Bits<EDGE_DELTA_BITS>>,
    l_e2_dy: DFF<Bits<EDGE_DELTA_BITS>>,
    l_w0: DFF<Bits<RECIP_BITS>>,
    l_w1: DFF<Bits<RECIP_BITS>>,
    l_w2: DFF<Bits<RECIP_BITS>>,
    l_i_lo: DFF<Bits<PIXEL_BITS>>,
    l_i_hi: DFF<Bits<PIXEL_BITS>>,
    l_j_lo: DFF<Bits<PIXEL_BITS>>,
    l_j_hi: DFF<Bits<PIXEL_BITS>>,
    l_e0_bias: DFF<Bit>,
    l_e1_bias: DFF<Bit>,
    l_e2_bias: DFF<Bit>,
    a0: DFF<Bits<EDGE_VALUE_BITS>>,
    a1: DFF<Bits<EDGE_VALUE_BITS>>,
    a2: DFF<Bits<EDGE_VALUE_BITS>>,
    end0: DFF<Bits<EDGE_VALUE_BITS>>,
    end1: DFF<Bits<EDGE_VALUE_BITS>>,
    end2: DFF<Bits<EDGE_VALUE_BITS>>,
    ds: DFF<Bits<DEPTH_SUM_BITS>>,
    dsy: DFF<Bits<DEPTH_SUM_BITS>>,
    s00: DFF<Bits<DEPTH_SUM_BITS>>,
    xa18_0: Sext<SUBPIXEL_BITS, OFFSET_BITS>,
    ya18_0: Sext<SUBPIXEL_BITS, OFFSET_BITS>,
    xa18_1: Sext<SUBPIXEL_BITS, OFFSET_BITS>,
    ya18_1: Sext<SUBPIXEL_BITS, OFFSET_BITS>,
    xa18_2: Sext<SUBPIXEL_BITS, OFFSET_BITS>,
    ya18_2: Sext<SUBPIXEL_BITS, OFFSET_BITS>,
    col: Signal<Local, Bits<PIXEL_BITS>>,
    zero4: Constant<Bits<PRE_BITS>>,
    one4: Constant<Bits<PRE_BITS>>,
    pre_products: Constant<Bits<PRE_BITS>>,
    pre_sw0: Constant<Bits<PRE_BITS>>,
    pre_sw1: Constant<Bits<PRE_BITS>>,
    pre_sw2: Constant<Bits<PRE_BITS>>,
    pre_sum0: Constant<Bits<PRE_BITS>>,
    pre_last: Constant<Bits<PRE_BITS>>,
}

impl Default for PrecomputeSlot {
    fn default() -> Self {
        PrecomputeSlot {
            clock: Default::default(),
            reset: Default::default(),
            load: Default::default(),
            setup: Default::default(),
            e0: Default::default(),
            e1: Default::default(),
            e2: Default::default(),
            ds_in: Default::default(),
            dsy_in: Default::default(),
            s_sum: Default::default(),
            take: Default::default(),
            idle: Default::default(),
            done: Default::default(),
            front: Default::default(),
            front_q: Default::default(),
            sw_turn_q: Default::default(),
            sw_turn: Default::default(),
            sum_first: Default::default(),
            ox0: Default::default(),
            oy0: Default::default(),
            ox1: Default::default(),
            oy1: Default::default(),
            ox2: Default::default(),
            oy2: Default::default(),
            sw_a: Default::default(),
            sw_b: Default::default(),
            r_d: Default::default(),
            r_dx0: Default::default(),
            r_dy0: Default::default(),
            r_w0: Default::default(),
            r_a0: Default::default(),
            r_end0: Default::default(),
            r_dx1: Default::default(),
            r_dy1: Default::default(),
            r_w1: Default::default(),
            r_a1: Default::default(),
            r_end1: Default::default(),
            r_dx2: Default::default(),
            r_dy2: Default::default(),
            r_w2: Default::default(),
            r_a2: Default::default(),
            r_end2: Default::default(),
            r_ilo: Default::default(),
            r_ihi: Default::default(),
            r_jlo: Default::default(),
            r_jhi: Default::default(),
            r_ds: Default::default(),
            r_dsy: Default::default(),
            r_s00: Default::default(),
            r_bias0: Default::default(),
            r_bias1: Default::default(),
            r_bias2: Default::default(),
            state: Default::default(),
            held: Default::default(),
            next_idle: Default::default(),
            pre: Default::default(),
            l_d: Default::default(),
            l_e0_xa: Default::default(),
            l_e0_ya: Default::default(),
            l_e0_dx: Default::default(),
            l_e0_dy: Default::default(),
            l_e1_xa: Default::default(),
            l_e1_ya: Default::default(),
            l_e1_dx: Default::default(),
            l_e1_dy: Default::default(),
            l_e2_xa: Default::default(),
            l_e2_ya: Default::default(),
            l_e2_dx: Default::default(),
            l_e2_dy: Default::default(),
            l_w0: Default::default(),
            l_w1: Default::default(),
            l_w2: Default::default(),
            l_i_lo: Default::default(),
            l_i_hi: Default::default(),
            l_j_lo: Default::default(),
            l_j_hi: Default::default(),
            l_e0_bias: Default::default(),
            l_e1_bias: Default::default(),
            l_e2_bias: Default::default(),
            a0: Default::default(),
            a1: Default::default(),
            a2: Default::default(),
            end0: Default::default(),
            end1: Default::default(),
            end2: Default::default(),
            ds: Default::default(),
            dsy: Default::default(),
            s00: Default::default(),
            xa18_0: Default::default(),
            ya18_0: Default::default(),
            xa18_1: Default::default(),
            ya18_1: Default::default(),
            xa18_2: Default::default(),
            ya18_2: Default::default(),
            col: Default::default(),
            zero4: Constant::new(0u64.to_bits()),
            one4: Constant::new(1u64.to_bits()),
            pre_products: Constant::new(2u64.to_bits()),
            pre_sw0: Constant::new(3u64.to_bits()),
            pre_sw1: Constant::new(4u64.to_bits()),
            pre_sw2: Constant::new(5u64.to_bits()),
            pre_sum0: Constant::new(6u64.to_bits()),
            pre_last: Constant::new(8u64.to_bits()),
        }
    }
}

impl Logic for PrecomputeSlot {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self, clock, state, front_q, sw_turn_q, pre, l_d, l_e0_xa, l_e0_ya, l_e0_dx, l_e0_dy,
            l_e1_xa, l_e1_ya, l_e1_dx, l_e1_dy, l_e2_xa, l_e2_ya, l_e2_dx, l_e2_dy, l_w0, l_w1,
            l_w2, l_i_lo, l_i_hi, l_j_lo, l_j_hi, l_e0_bias, l_e1_bias, l_e2_bias, a0, a1, a2,
            end0, end1, end2, ds, dsy, s00
        );
        self.held.clock.next = self.clock.val();
        self.next_idle.next = self.reset.val()
            | ((self.state.q.val() == SlotState::Idle) & !self.load.val())
            | ((self.state.q.val() == SlotState::Done) & self.take.val());
        self.held.d.next = !self.next_idle.val();
        // an idle slot's latches follow the inputs (nothing reads them), so that their enable
        // is the state (its kept copies), not the queue's pop behind `load`
        if !self.held.q.val().get_bit(0) {
            self.l_d.d.next = self.setup.d.val();
            self.l_e0_xa.d.next = self.setup.e0.xa.val();
            self.l_e0_ya.d.next = self.setup.e0.ya.val();
            self.l_e0_dx.d.next = self.setup.e0.dx.val();
            self.l_e0_dy.d.next = self.setup.e0.dy.val();
        }
        if !self.held.q.val().get_bit(1) {
            self.l_e1_xa.d.next = self.setup.e1.xa.val();
            self.l_e1_ya.d.next = self.setup.e1.ya.val();
            self.l_e1_dx.d.next = self.setup.e1.dx.val();
            self.l_e1_dy.d.next = self.setup.e1.dy.val();
            self.l_w0.d.next = self.setup.wa.val();
        }
        if !self.held.q.val().get_bit(2) {
            self.l_e2_xa.d.next = self.setup.e2.xa.val();
            self.l_e2_ya.d.next = self.setup.e2.ya.val();
            self.l_e2_dx.d.next = self.setup.e2.dx.val();
            self.l_e2_dy.d.next = self.setup.e2.dy.val();
            self.l_w1.d.next = self.setup.wb.val();
        }
        if !self.held.q.val().get_bit(3) {
            self.l_w2.d.next = self.setup.wc.val();
            self.l_i_lo.d.next = self.setup.i_lo.val();
            self.l_i_hi.d.next = self.setup.i_hi.val();
            self.l_j_lo.d.next = self.setup.j_lo.val();
            self.l_j_hi.d.next = self.setup.j_hi.val();
            self.l_e0_bias.d.next = self.setup.e0.bias.val();
            self.l_e1_bias.d.next = self.setup.e1.bias.val();
            self.l_e2_bias.d.next = self.setup.e2.bias.val();
        }
        self.idle.next = self.state.q.val() == SlotState::Idle;
        self.done.next = self.state.q.val() == SlotState::Done;
        self.front.next = self.front_q.q.val();
        self.front_q.d.next = ((self.state.q.val() == SlotState::Idle) & self.load.val())
            | ((self.state.q.val() == SlotState::Pre) & (self.pre.q.val() == self.zero4.val()));
        self.sw_turn.next = self.sw_turn_q.q.val();
        self.sw_turn_q.d.next = (self.state.q.val() == SlotState::Pre)
            & (self.pre.q.val() >= self.pre_products.val())
            & (self.pre.q.val() < self.pre_sw2.val());
        self.sum_first.next =
            (self.state.q.val() == SlotState::Pre) & (self.pre.q.val() == self.pre_sum0.val());
        // the first column at pre 0, the last at pre 1
        if self.pre.q.val() == self.one4.val() {
            self.col.next = self.l_i_hi.q.val();
        } else {
            self.col.next = self.l_i_lo.q.val();
        }
        self.xa18_0.a.next = self.l_e0_xa.q.val();
        self.ya18_0.a.next = self.l_e0_ya.q.val();
        self.ox0.next =
            (bit_cast::<OFFSET_BITS, PIXEL_BITS>(self.col.val()) << 4) - self.xa18_0.y.val();
        self.oy0.next =
            (bit_cast::<OFFSET_BITS, PIXEL_BITS>(self.l_j_lo.q.val()) << 4) - self.ya18_0.y.val();
        self.xa18_1.a.next = self.l_e1_xa.q.val();
        self.ya18_1.a.next = self.l_e1_ya.q.val();
        self.ox1.next =
            (bit_cast::<OFFSET_BITS, PIXEL_BITS>(self.col.val()) << 4) - self.xa18_1.y.val();
        self.oy1.next =
            (bit_cast::<OFFSET_BITS, PIXEL_BITS>(self.l_j_lo.q.val()) << 4) - self.ya18_1.y.val();
        self.xa18_2.a.next = self.l_e2_xa.q.val();
        self.ya18_2.a.next = self.l_e2_ya.q.val();
        self.ox2.next =
            (bit_cast::<OFFSET_BITS, PIXEL_BITS>(self.col.val()) << 4) - self.xa18_2.y.val();
        self.oy2.next =
            (bit_cast::<OFFSET_BITS, PIXEL_BITS>(self.l_j_lo.q.val()) << 4) - self.ya18_2.y.val();
        // the wide multiplier: a_0 w_0, a_1 w_1, a_2 w_2 at pre 3, 4, 5
        if self.pre.q.val() == self.pre_sw0.val() {
            self.sw_a.next = self.a0.q.val();
            self.sw_b.next = self.l_w0.q.val();
        } else if self.pre.q.val() == self.pre_sw1.val() {
            self.sw_a.next = self.a1.q.val();
            self.sw_b.next = self.l_w1.q.val();
        } else {
            self.sw_a.next = self.a2.q.val();
            self.sw_b.next = self.l_w2.q.val();
        }
        self.r_d.next = self.l_d.q.val();
        self.r_dx0.next = self.l_e0_dx.q.val();
        self.r_dy0.next = self.l_e0_dy.q.val();
        self.r_w0.next = self.l_w0.q.val();
        self.r_bias0.next = self.l_e0_bias.q.val();
        self.r_a0.next = self.a0.q.val();
        self.r_end0.next = self.end0.q.val();
        self.r_dx1.next = self.l_e1_dx.q.val();
        self.r_dy1.next = self.l_e1_dy.q.val();
        self.r_w1.next = self.l_w1.q.val();
        self.r_bias1.next = self.l_e1_bias.q.val();
        self.r_a1.next = self.a1.q.val();
        self.r_end1.next = self.end1.q.val();
        self.r_dx2.next = self.l_e2_dx.q.val();
        self.r_dy2.next = self.l_e2_dy.q.val();
        self.r_w2.next = self.l_w2.q.val();
        self.r_bias2.next = self.l_e2_bias.q.val();
        self.r_a2.next = self.a2.q.val();
        self.r_end2.next = self.end2.q.val();
        self.r_ilo.next = self.l_i_lo.q.val();
        self.r_ihi.next = self.l_i_hi.q.val();
        self.r_jlo.next = self.l_j_lo.q.val();
        self.r_jhi.next = self.l_j_hi.q.val();
        self.r_ds.next = self.ds.q.val();
        self.r_dsy.next = self.dsy.q.val();
        self.r_s00.next = self.s00.q.val();
        match self.state.q.val() {
            SlotState::Idle => {
                if self.load.val() {
                    self.pre.d.next = self.zero4.val();
                    self.state.d.next = SlotState::Pre;
                }
            }
            SlotState::Pre => {
                self.pre.d.next = self.pre.q.val() + self.one4.val();
                if self.pre.q.val() == self.pre_products.val() {
                    // the first column's products: edge values at the first pixel, S's steps
                    self.a0.d.next = self.e0.val();
                    self.a1.d.next = self.e1.val();
                    self.a2.d.next = self.e2.val();
                    self.ds.d.next = self.ds_in.val();
                    self.dsy.d.next = self.dsy_in.val();
                }
                if self.pre.q.val() == self.pre_sw0.val() {
                    // the last column's products: edge values at the row's end
                    self.end0.d.next = self.e0.val();
                    self.end1.d.next = self.e1.val();
                    self.end2.d.next = self.e2.val();
                }
                if self.pre.q.val() == self.pre_last.val() {
                    // the running sum holds all three wide products: S at the first pixel
                    self.s00.d.next = self.s_sum.val();
                    self.state.d.next = SlotState::Done;
                }
            }
            SlotState::Done => {
                if self.take.val() {
                    self.state.d.next = SlotState::Idle;
                }
            }
        }
        if self.reset.val() {
            self.state.d.next = SlotState::Idle;
            self.front_q.d.next = false;
            self.sw_turn_q.d.next = false;
        }
    }
}
