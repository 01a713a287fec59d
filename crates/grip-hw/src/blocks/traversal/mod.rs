//! Bounding-box traversal with perspective-correct depth: `grip_model::raster::TriangleSetup::
//! for_each_fragment` (fragments in row-major order, the same depths), one pixel per clock,
//! pixels proven outside skipped.
//!
//! Three stages, so that triangles' precomputations overlap the walk of the ones before:
//! - Precompute: three [`PrecomputeSlot`]s, loaded in turn (`start` while `ready`, at least
//!   [`START_GAP`] clocks apart), each computing in [`PRE_CLOCKS`] clocks the edge functions at
//!   its box's first pixel centre and last column and the interpolated reciprocal sum there and
//!   its steps (`S00 = sum E_k w_k`, per pixel `sum 16 dy_k w_k`, per row `-sum 16 dx_k w_k`) on
//!   multipliers the slots share: 12 products on their own multipliers, the three wide
//!   `E_k w_k` one after another on one more. A slot holds its result until the walker's stage
//!   takes it (slots in load order), in the first clock both are ready.
//! - Stage: the walker's next triangle, turned into its start terms ([`Walker`]).
//! - Walk ([`Walker`]): the box row by row, one step per clock, the edge values and S advanced
//!   by additions exactly as the model's increments; an inside pixel (no biased edge value
//!   negative) goes into the depth divider with its S. Runs of pixels proven outside are not
//!   visited (the schedule of `grip_model::raster::TriangleSetup::walk_clocks`): the rest of a
//!   row when one edge is negative at this pixel and at the row's last (its value there is kept
//!   per row), the next `WALK_SKIP` pixels when one edge is negative at both ends of them, and
//!   the rest of a row after a visit when one edge is negative at the next pixel and the row's
//!   last. The walker takes the staged triangle in the clock of its current triangle's last
//!   step, so back-to-back triangles leave no gap.
//!
//! [`schedule_clocks`] is the exact number of clocks for a stream of triangles.

pub mod cosim;
pub mod precompute_slot;
pub mod walker;

use self::precompute_slot::{PrecomputeSlot, OFFSET_BITS};
pub use self::precompute_slot::{PRE_CLOCKS, START_GAP};
use self::walker::Walker;
use crate::blocks::depth_divider::{DepthDivider, TAG_BITS};
use crate::blocks::triangle_setup::bus::SetupIn;
use crate::construct::defaults;
use crate::prim::kept_copies::KeptCopies;
use crate::prim::mul_wide::MulWide;
use crate::prim::sext::Sext;
use grip_model::fixed::{DEPTH_BITS, EDGE_DELTA_BITS, EDGE_VALUE_BITS, PIXEL_BITS, RECIP_BITS};
use rust_hdl::prelude::*;

/// Copies of `take`, one per group of the slots' results the walker's next triangle selects:
/// copy `e` edge e's values, 3 S's per-pixel step, 4 its per-row step, 5 S at the first pixel,
/// 6 D and the box, 7 `done`.
const TAKE_COPIES: usize = 8;

/// Precompute slots: with loads [`START_GAP`] apart and [`PRE_CLOCKS`] each, three keep the
/// walker fed while its walks are short.
pub const SLOTS: usize = 3;
/// The perspective-correct depth's running sums and their steps (`s00`, `ds`, `dsy`, the
/// accumulator): two's complement, wide enough never to wrap over a frame.
pub const DEPTH_SUM_BITS: usize = 64;
/// A slot's number (the loads' `fill` and the walker's `take`).
const SLOT_INDEX_BITS: usize = 2;
/// An edge-value product `(16 i - xa) dy`, two's complement.
const EDGE_PRODUCT_BITS: usize = OFFSET_BITS + EDGE_DELTA_BITS;
/// A reciprocal as a signed multiplier operand.
const RECIP_SIGNED_BITS: usize = RECIP_BITS + 1;
/// A step product of S, `dy w`, two's complement.
const STEP_PRODUCT_BITS: usize = EDGE_DELTA_BITS + RECIP_SIGNED_BITS;
/// A start-value product of S, `E w`, two's complement.
const START_PRODUCT_BITS: usize = EDGE_VALUE_BITS + RECIP_SIGNED_BITS;
const _: () = assert!(SLOTS <= 1 << SLOT_INDEX_BITS);
// the loads' `fill` counter and the walker's select by the two copies of `take` are written out
// for three slots
const _: () = assert!(SLOTS == 3);

/// Clocks from the first `start` until the unit is idle again, for triangles with these walk
/// clocks (`TriangleSetup::walk_clocks`) started as soon as `ready` allows: triangle n loads
/// `START_GAP` clocks after triangle n-1 or the clock after triangle n-SLOTS left its slot,
/// whichever is later; it is precomputed `PRE_CLOCKS` later; it moves into the walker's stage
/// then or in the clock the walker takes triangle n-1, whichever is later; the walker takes it
/// the clock after it moved or in the clock of triangle n-1's last step, whichever is later.
pub fn schedule_clocks(walks: &[u64]) -> u64 {
    let (mut loads, mut moves) = (Vec::<u64>::new(), Vec::<u64>::new());
    let (mut handoff, mut last) = (None::<u64>, None::<u64>);
    for (n, &p) in walks.iter().enumerate() {
        let mut load = loads.last().map_or(0, |&l| l + START_GAP);
        if n >= SLOTS {
            load = load.max(moves[n - SLOTS] + 1);
        }
        let ready = load + PRE_CLOCKS;
        let moved = handoff.map_or(ready, |h: u64| h.max(ready));
        let taken = last.map_or(moved + 1, |l: u64| l.max(moved + 1));
        last = Some(taken + p);
        handoff = Some(taken);
        loads.push(load);
        moves.push(moved);
    }
    last.map_or(0, |l| l + 1)
}

#[derive(LogicBlock)]
pub struct Traversal {
    pub clock: Signal<In, Clock>,
    /// Synchronous reset (active high): the slots empty and the walk stops.
    pub reset: Signal<In, Bit>,
    /// Take the setup on the inputs (when `ready`).
    pub start: Signal<In, Bit>,
    /// The setup of one drawn triangle.
    pub setup: SetupIn,
    /// The next slot is free and the last load is `START_GAP` clocks back: a triangle may start.
    pub ready: Signal<Out, Bit>,
    /// Nothing in the unit (the divider may still hold fragments for `depth_divider::LATENCY` clocks).
    pub idle: Signal<Out, Bit>,
    /// A covered pixel and its depth in mm, `depth_divider::LATENCY` clocks after its visit.
    pub frag_valid: Signal<Out, Bit>,
    pub frag_i: Signal<Out, Bits<PIXEL_BITS>>,
    pub frag_j: Signal<Out, Bits<PIXEL_BITS>>,
    pub frag_depth: Signal<Out, Bits<DEPTH_BITS>>,
    // the precompute slots, the next to load and the next for the walker, the last loads
    slots: Vec<PrecomputeSlot>,
    fill: DFF<Bits<SLOT_INDEX_BITS>>,
    take: DFF<Bits<SLOT_INDEX_BITS>>,
    loaded1: DFF<Bit>,
    loaded2: DFF<Bit>,
    fill_idle: Signal<Local, Bit>,
    // the shared multipliers and their operands (from the slot whose turn it is)
    f_ox0: Signal<Local, Bits<OFFSET_BITS>>,
    f_oy0: Signal<Local, Bits<OFFSET_BITS>>,
    f_dx0: Signal<Local, Bits<EDGE_DELTA_BITS>>,
    f_dy0: Signal<Local, Bits<EDGE_DELTA_BITS>>,
    f_w0: Signal<Local, Bits<RECIP_BITS>>,
    mx0: MulWide<OFFSET_BITS, EDGE_DELTA_BITS, EDGE_PRODUCT_BITS>,
    my0: MulWide<OFFSET_BITS, EDGE_DELTA_BITS, EDGE_PRODUCT_BITS>,
    mwdy0: MulWide<EDGE_DELTA_BITS, RECIP_SIGNED_BITS, STEP_PRODUCT_BITS>,
    mwdx0: MulWide<EDGE_DELTA_BITS, RECIP_SIGNED_BITS, STEP_PRODUCT_BITS>,
    mx36_0: Sext<EDGE_PRODUCT_BITS, EDGE_VALUE_BITS>,
    my36_0: Sext<EDGE_PRODUCT_BITS, EDGE_VALUE_BITS>,
    wdy64_0: Sext<STEP_PRODUCT_BITS, DEPTH_SUM_BITS>,
    wdx64_0: Sext<STEP_PRODUCT_BITS, DEPTH_SUM_BITS>,
    f_ox1: Signal<Local, Bits<OFFSET_BITS>>,
    f_oy1: Signal<Local, Bits<OFFSET_BITS>>,
    f_dx1: Signal<Local, Bits<EDGE_DELTA_BITS>>,
    f_dy1: Signal<Local, Bits<EDGE_DELTA_BITS>>,
    f_w1: Signal<Local, Bits<RECIP_BITS>>,
    mx1: MulWide<OFFSET_BITS, EDGE_DELTA_BITS, EDGE_PRODUCT_BITS>,
    my1: MulWide<OFFSET_BITS, EDGE_DELTA_BITS, EDGE_PRODUCT_BITS>,
    mwdy1: MulWide<EDGE_DELTA_BITS, RECIP_SIGNED_BITS, STEP_PRODUCT_BITS>,
    mwdx1: MulWide<EDGE_DELTA_BITS, RECIP_SIGNED_BITS, STEP_PRODUCT_BITS>,
    mx36_1: Sext<EDGE_PRODUCT_BITS, EDGE_VALUE_BITS>,
    my36_1: Sext<EDGE_PRODUCT_BITS, EDGE_VALUE_BITS>,
    wdy64_1: Sext<STEP_PRODUCT_BITS, DEPTH_SUM_BITS>,
    wdx64_1: Sext<STEP_PRODUCT_BITS, DEPTH_SUM_BITS>,
    f_ox2: Signal<Local, Bits<OFFSET_BITS>>,
    f_oy2: Signal<Local, Bits<OFFSET_BITS>>,
    f_dx2: Signal<Local, Bits<EDGE_DELTA_BITS>>,
    f_dy2: Signal<Local, Bits<EDGE_DELTA_BITS>>,
    f_w2: Signal<Local, Bits<RECIP_BITS>>,
    mx2: MulWide<OFFSET_BITS, EDGE_DELTA_BITS, EDGE_PRODUCT_BITS>,
    my2: MulWide<OFFSET_BITS, EDGE_DELTA_BITS, EDGE_PRODUCT_BITS>,
    mwdy2: MulWide<EDGE_DELTA_BITS, RECIP_SIGNED_BITS, STEP_PRODUCT_BITS>,
    mwdx2: MulWide<EDGE_DELTA_BITS, RECIP_SIGNED_BITS, STEP_PRODUCT_BITS>,
    mx36_2: Sext<EDGE_PRODUCT_BITS, EDGE_VALUE_BITS>,
    my36_2: Sext<EDGE_PRODUCT_BITS, EDGE_VALUE_BITS>,
    wdy64_2: Sext<STEP_PRODUCT_BITS, DEPTH_SUM_BITS>,
    wdx64_2: Sext<STEP_PRODUCT_BITS, DEPTH_SUM_BITS>,
    sw: MulWide<EDGE_VALUE_BITS, RECIP_SIGNED_BITS, START_PRODUCT_BITS>,
    sw64: Sext<START_PRODUCT_BITS, DEPTH_SUM_BITS>,
    /// Formed once from the shared products for whichever slot reads them this clock: the edge
    /// values, S's steps, the running sum of the wide products.
    e_val0: Signal<Local, Bits<EDGE_VALUE_BITS>>,
    e_val1: Signal<Local, Bits<EDGE_VALUE_BITS>>,
    e_val2: Signal<Local, Bits<EDGE_VALUE_BITS>>,
    ds_sum: Signal<Local, Bits<DEPTH_SUM_BITS>>,
    dsy_sum: Signal<Local, Bits<DEPTH_SUM_BITS>>,
    s_sum: Signal<Local, Bits<DEPTH_SUM_BITS>>,
    acc: DFF<Bits<DEPTH_SUM_BITS>>,
    sw_a: Signal<Local, Bits<EDGE_VALUE_BITS>>,
    sw_b: Signal<Local, Bits<RECIP_BITS>>,
    /// The wide multiplier's operands, registered: its split product takes them straight
    /// into its DSP48E2s.
    sw_a_q: DFF<Bits<EDGE_VALUE_BITS>>,
    sw_b_q: DFF<Bits<RECIP_BITS>>,
    // the walker, and copies of `take` for the select of its next triangle (each copy selects
    // one group of the slots' results)
    walk: Walker,
    take_next: Signal<Local, Bits<SLOT_INDEX_BITS>>,
    take_lo: KeptCopies<TAKE_COPIES>,
    take_hi: KeptCopies<TAKE_COPIES>,
    div: DepthDivider,
    zero17: Constant<Bits<EDGE_DELTA_BITS>>,
    zero18: Constant<Bits<OFFSET_BITS>>,
    zero25: Constant<Bits<RECIP_BITS>>,
    zero36: Constant<Bits<EDGE_VALUE_BITS>>,
    zero64: Constant<Bits<DEPTH_SUM_BITS>>,
    zero2: Constant<Bits<SLOT_INDEX_BITS>>,
    one2: Constant<Bits<SLOT_INDEX_BITS>>,
    two2: Constant<Bits<SLOT_INDEX_BITS>>,
}

impl Default for Traversal {
    fn default() -> Self {
        Traversal {
            clock: Default::default(),
            reset: Default::default(),
            start: Default::default(),
            setup: Default::default(),
            ready: Default::default(),
            idle: Default::default(),
            frag_valid: Default::default(),
            frag_i: Default::default(),
            frag_j: Default::default(),
            frag_depth: Default::default(),
            slots: defaults(SLOTS),
            fill: Default::default(),
            take: Default::default(),
            loaded1: Default::default(),
            loaded2: Default::default(),
            fill_idle: Default::default(),
            f_ox0: Default::default(),
            f_oy0: Default::default(),
            f_dx0: Default::default(),
            f_dy0: Default::default(),
            f_w0: Default::default(),
            mx0: Default::default(),
            my0: Default::default(),
            mwdy0: Default::default(),
            mwdx0: Default::default(),
            mx36_0: Default::default(),
            my36_0: Default::default(),
            wdy64_0: Default::default(),
            wdx64_0: Default::default(),
            f_ox1: Default::default(),
            f_oy1: Default::default(),
            f_dx1: Default::default(),
            f_dy1: Default::default(),
            f_w1: Default::default(),
            mx1: Default::default(),
            my1: Default::default(),
            mwdy1: Default::default(),
            mwdx1: Default::default(),
            mx36_1: Default::default(),
            my36_1: Default::default(),
            wdy64_1: Default::default(),
            wdx64_1: Default::default(),
            f_ox2: Default::default(),
            f_oy2: Default::default(),
            f_dx2: Default::default(),
            f_dy2: Default::default(),
            f_w2: Default::default(),
            mx2: Default::default(),
            my2: Default::default(),
            mwdy2: Default::default(),
            mwdx2: Default::default(),
            mx36_2: Default::default(),
            my36_2: Default::default(),
            wdy64_2: Default::default(),
            wdx64_2: Default::default(),
            sw: Default::default(),
            sw64: Default::default(),
            e_val0: Default::default(),
            e_val1: Default::default(),
            e_val2: Default::default(),
            ds_sum: Default::default(),
            dsy_sum: Default::default(),
            s_sum: Default::default(),
            acc: Default::default(),
            sw_a: Default::default(),
            sw_b: Default::default(),
            sw_a_q: Default::default(),
            sw_b_q: Default::default(),
            walk: Default::default(),
            take_next: Default::default(),
            take_lo: Default::default(),
            take_hi: Default::default(),
            div: Default::default(),
            zero17: Constant::new(0u64.to_bits()),
            zero18: Constant::new(0u64.to_bits()),
            zero25: Constant::new(0u64.to_bits()),
            zero36: Constant::new(0u64.to_bits()),
            zero64: Constant::new(0u64.to_bits()),
            zero2: Constant::new(0u64.to_bits()),
            one2: Constant::new(1u64.to_bits()),
            two2: Constant::new(2u64.to_bits()),
        }
    }
}

impl Logic for Traversal {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clock, acc, fill, take, loaded1, loaded2, sw_a_q, sw_b_q);
        clock!(
            self, clock, mx0, my0, mwdy0, mwdx0, mx1, my1, mwdy1, mwdx1, mx2, my2, mwdy2, mwdx2,
            sw, div, walk, take_lo, take_hi
        );
        self.e_val0.next = self.mx36_0.y.val() - self.my36_0.y.val();
        self.e_val1.next = self.mx36_1.y.val() - self.my36_1.y.val();
        self.e_val2.next = self.mx36_2.y.val() - self.my36_2.y.val();
        self.ds_sum.next =
            (self.wdy64_0.y.val() + self.wdy64_1.y.val() + self.wdy64_2.y.val()) << 4;
        self.dsy_sum.next = self.zero64.val()
            - ((self.wdx64_0.y.val() + self.wdx64_1.y.val() + self.wdx64_2.y.val()) << 4);
        // the running sum restarts with a slot's first wide product (slots' sums never overlap)
        if self.slots[0].sum_first.val()
            | self.slots[1].sum_first.val()
            | self.slots[2].sum_first.val()
        {
            self.s_sum.next = self.sw64.y.val();
        } else {
            self.s_sum.next = self.acc.q.val() + self.sw64.y.val();
        }
        self.acc.d.next = self.s_sum.val();
        // the slots: every one sees the setup inputs and the shared products; `start` loads the
        // one `fill` names
        SetupIn::link(&mut self.setup, &mut self.slots[0].setup);
        SetupIn::link(&mut self.setup, &mut self.slots[1].setup);
        SetupIn::link(&mut self.setup, &mut self.slots[2].setup);
        for i in 0..SLOTS {
            self.slots[i].clock.next = self.clock.val();
            self.slots[i].reset.next = self.reset.val();
            self.slots[i].e0.next = self.e_val0.val();
            self.slots[i].e1.next = self.e_val1.val();
            self.slots[i].e2.next = self.e_val2.val();
            self.slots[i].ds_in.next = self.ds_sum.val();
            self.slots[i].dsy_in.next = self.dsy_sum.val();
            self.slots[i].s_sum.next = self.s_sum.val();
        }
        self.slots[0].load.next = self.start.val() & (self.fill.q.val() == self.zero2.val());
        self.slots[1].load.next = self.start.val() & (self.fill.q.val() == self.one2.val());
        self.slots[2].load.next = self.start.val() & (self.fill.q.val() == self.two2.val());
        if self.fill.q.val() == self.zero2.val() {
            self.fill_idle.next = self.slots[0].idle.val();
        } else if self.fill.q.val() == self.one2.val() {
            self.fill_idle.next = self.slots[1].idle.val();
        } else {
            self.fill_idle.next = self.slots[2].idle.val();
        }
        self.ready.next = self.fill_idle.val() & !self.loaded1.q.val() & !self.loaded2.q.val();
        self.idle.next = self.slots[0].idle.val()
            & self.slots[1].idle.val()
            & self.slots[2].idle.val()
            & self.walk.idle.val();
        self.loaded1.d.next = self.start.val();
        self.loaded2.d.next = self.loaded1.q.val();
        if self.start.val() {
            if self.fill.q.val() == self.two2.val() {
                self.fill.d.next = self.zero2.val();
            } else {
                self.fill.d.next = self.fill.q.val() + self.one2.val();
            }
        }

        // the edge multipliers' operands from the slot at its pre 0 or 1 (loads are START_GAP apart)
        self.f_ox0.next = self.zero18.val();
        self.f_oy0.next = self.zero18.val();
        self.f_dx0.next = self.zero17.val();
        self.f_dy0.next = self.zero17.val();
        self.f_w0.next = self.zero25.val();
        self.f_ox1.next = self.zero18.val();
        self.f_oy1.next = self.zero18.val();
        self.f_dx1.next = self.zero17.val();
        self.f_dy1.next = self.zero17.val();
        self.f_w1.next = self.zero25.val();
        self.f_ox2.next = self.zero18.val();
        self.f_oy2.next = self.zero18.val();
        self.f_dx2.next = self.zero17.val();
        self.f_dy2.next = self.zero17.val();
        self.f_w2.next = self.zero25.val();
        // (at most one slot is `front` in a clock)
        for i in 0..SLOTS {
            if self.slots[i].front.val() {
                self.f_ox0.next = self.slots[i].ox0.val();
                self.f_oy0.next = self.slots[i].oy0.val();
                self.f_dx0.next = self.slots[i].r_dx0.val();
                self.f_dy0.next = self.slots[i].r_dy0.val();
                self.f_w0.next = self.slots[i].r_w0.val();
                self.f_ox1.next = self.slots[i].ox1.val();
                self.f_oy1.next = self.slots[i].oy1.val();
                self.f_dx1.next = self.slots[i].r_dx1.val();
                self.f_dy1.next = self.slots[i].r_dy1.val();
                self.f_w1.next = self.slots[i].r_w1.val();
                self.f_ox2.next = self.slots[i].ox2.val();
                self.f_oy2.next = self.slots[i].oy2.val();
                self.f_dx2.next = self.slots[i].r_dx2.val();
                self.f_dy2.next = self.slots[i].r_dy2.val();
                self.f_w2.next = self.slots[i].r_w2.val();
            }
        }
        // the wide multiplier's from the slot at its pre 3, 4 or 5
        self.sw_a.next = self.zero36.val();
        self.sw_b.next = self.zero25.val();
        // (at most one slot has its `sw_turn` in a clock)
        for i in 0..SLOTS {
            if self.slots[i].sw_turn.val() {
                self.sw_a.next = self.slots[i].sw_a.val();
                self.sw_b.next = self.slots[i].sw_b.val();
            }
        }
        // the walker's next triangle: the result of the `take` slot, each group of values
        // selected by its own copy of `take`
        if !self.take_hi.q.val().get_bit(7) & !self.take_lo.q.val().get_bit(7) {
            self.walk.next_done.next = self.slots[0].done.val();
        } else if !self.take_hi.q.val().get_bit(7) {
            self.walk.next_done.next = self.slots[1].done.val();
        } else {
            self.walk.next_done.next = self.slots[2].done.val();
        }
        if !self.take_hi.q.val().get_bit(6) & !self.take_lo.q.val().get_bit(6) {
            self.walk.next_d.next = self.slots[0].r_d.val();
        } else if !self.take_hi.q.val().get_bit(6) {
            self.walk.next_d.next = self.slots[1].r_d.val();
        } else {
            self.walk.next_d.next = self.slots[2].r_d.val();
        }
        if !self.take_hi.q.val().get_bit(3) & !self.take_lo.q.val().get_bit(3) {
            self.walk.next_ds.next = self.slots[0].r_ds.val();
        } else if !self.take_hi.q.val().get_bit(3) {
            self.walk.next_ds.next = self.slots[1].r_ds.val();
        } else {
            self.walk.next_ds.next = self.slots[2].r_ds.val();
        }
        if !self.take_hi.q.val().get_bit(4) & !self.take_lo.q.val().get_bit(4) {
            self.walk.next_dsy.next = self.slots[0].r_dsy.val();
        } else if !self.take_hi.q.val().get_bit(4) {
            self.walk.next_dsy.next = self.slots[1].r_dsy.val();
        } else {
            self.walk.next_dsy.next = self.slots[2].r_dsy.val();
        }
        if !self.take_hi.q.val().get_bit(5) & !self.take_lo.q.val().get_bit(5) {
            self.walk.next_s00.next = self.slots[0].r_s00.val();
        } else if !self.take_hi.q.val().get_bit(5) {
            self.walk.next_s00.next = self.slots[1].r_s00.val();
        } else {
            self.walk.next_s00.next = self.slots[2].r_s00.val();
        }
        if !self.take_hi.q.val().get_bit(6) & !self.take_lo.q.val().get_bit(6) {
            self.walk.next_ilo.next = self.slots[0].r_ilo.val();
        } else if !self.take_hi.q.val().get_bit(6) {
            self.walk.next_ilo.next = self.slots[1].r_ilo.val();
        } else {
            self.walk.next_ilo.next = self.slots[2].r_ilo.val();
        }
        if !self.take_hi.q.val().get_bit(6) & !self.take_lo.q.val().get_bit(6) {
            self.walk.next_ihi.next = self.slots[0].r_ihi.val();
        } else if !self.take_hi.q.val().get_bit(6) {
            self.walk.next_ihi.next = self.slots[1].r_ihi.val();
        } else {
            self.walk.next_ihi.next = self.slots[2].r_ihi.val();
        }
        if !self.take_hi.q.val().get_bit(6) & !self.take_lo.q.val().get_bit(6) {
            self.walk.next_jlo.next = self.slots[0].r_jlo.val();
        } else if !self.take_hi.q.val().get_bit(6) {
            self.walk.next_jlo.next = self.slots[1].r_jlo.val();
        } else {
            self.walk.next_jlo.next = self.slots[2].r_jlo.val();
        }
        if !self.take_hi.q.val().get_bit(6) & !self.take_lo.q.val().get_bit(6) {
            self.walk.next_jhi.next = self.slots[0].r_jhi.val();
        } else if !self.take_hi.q.val().get_bit(6) {
            self.walk.next_jhi.next = self.slots[1].r_jhi.val();
        } else {
            self.walk.next_jhi.next = self.slots[2].r_jhi.val();
        }
        if !self.take_hi.q.val().get_bit(0) & !self.take_lo.q.val().get_bit(0) {
            self.walk.next_a0.next = self.slots[0].r_a0.val();
        } else if !self.take_hi.q.val().get_bit(0) {
            self.walk.next_a0.next = self.slots[1].r_a0.val();
        } else {
            self.walk.next_a0.next = self.slots[2].r_a0.val();
        }
        if !self.take_hi.q.val().get_bit(0) & !self.take_lo.q.val().get_bit(0) {
            self.walk.next_end0.next = self.slots[0].r_end0.val();
        } else if !self.take_hi.q.val().get_bit(0) {
            self.walk.next_end0.next = self.slots[1].r_end0.val();
        } else {
            self.walk.next_end0.next = self.slots[2].r_end0.val();
        }
        if !self.take_hi.q.val().get_bit(0) & !self.take_lo.q.val().get_bit(0) {
            self.walk.next_dx0.next = self.slots[0].r_dx0.val();
        } else if !self.take_hi.q.val().get_bit(0) {
            self.walk.next_dx0.next = self.slots[1].r_dx0.val();
        } else {
            self.walk.next_dx0.next = self.slots[2].r_dx0.val();
        }
        if !self.take_hi.q.val().get_bit(0) & !self.take_lo.q.val().get_bit(0) {
            self.walk.next_dy0.next = self.slots[0].r_dy0.val();
        } else if !self.take_hi.q.val().get_bit(0) {
            self.walk.next_dy0.next = self.slots[1].r_dy0.val();
        } else {
            self.walk.next_dy0.next = self.slots[2].r_dy0.val();
        }
        if !self.take_hi.q.val().get_bit(0) & !self.take_lo.q.val().get_bit(0) {
            self.walk.next_bias0.next = self.slots[0].r_bias0.val();
        } else if !self.take_hi.q.val().get_bit(0) {
            self.walk.next_bias0.next = self.slots[1].r_bias0.val();
        } else {
            self.walk.next_bias0.next = self.slots[2].r_bias0.val();
        }
        if !self.take_hi.q.val().get_bit(1) & !self.take_lo.q.val().get_bit(1) {
            self.walk.next_a1.next = self.slots[0].r_a1.val();
        } else if !self.take_hi.q.val().get_bit(1) {
            self.walk.next_a1.next = self.slots[1].r_a1.val();
        } else {
            self.walk.next_a1.next = self.slots[2].r_a1.val();
        }
        if !self.take_hi.q.val().get_bit(1) & !self.take_lo.q.val().get_bit(1) {
            self.walk.next_end1.next = self.slots[0].r_end1.val();
        } else if !self.take_hi.q.val().get_bit(1) {
            self.walk.next_end1.next = self.slots[1].r_end1.val();
        } else {
            self.walk.next_end1.next = self.slots[2].r_end1.val();
        }
        if !self.take_hi.q.val().get_bit(1) & !self.take_lo.q.val().get_bit(1) {
            self.walk.next_dx1.next = self.slots[0].r_dx1.val();
        } else if !self.take_hi.q.val().get_bit(1) {
            self.walk.next_dx1.next = self.slots[1].r_dx1.val();
        } else {
            self.walk.next_dx1.next = self.slots[2].r_dx1.val();
        }
        if !self.take_hi.q.val().get_bit(1) & !self.take_lo.q.val().get_bit(1) {
            self.walk.next_dy1.next = self.slots[0].r_dy1.val();
        } else if !self.take_hi.q.val().get_bit(1) {
            self.walk.next_dy1.next = self.slots[1].r_dy1.val();
        } else {
            self.walk.next_dy1.next = self.slots[2].r_dy1.val();
        }
        if !self.take_hi.q.val().get_bit(1) & !self.take_lo.q.val().get_bit(1) {
            self.walk.next_bias1.next = self.slots[0].r_bias1.val();
        } else if !self.take_hi.q.val().get_bit(1) {
            self.walk.next_bias1.next = self.slots[1].r_bias1.val();
        } else {
            self.walk.next_bias1.next = self.slots[2].r_bias1.val();
        }
        if !self.take_hi.q.val().get_bit(2) & !self.take_lo.q.val().get_bit(2) {
            self.walk.next_a2.next = self.slots[0].r_a2.val();
        } else if !self.take_hi.q.val().get_bit(2) {
            self.walk.next_a2.next = self.slots[1].r_a2.val();
        } else {
            self.walk.next_a2.next = self.slots[2].r_a2.val();
        }
        if !self.take_hi.q.val().get_bit(2) & !self.take_lo.q.val().get_bit(2) {
            self.walk.next_end2.next = self.slots[0].r_end2.val();
        } else if !self.take_hi.q.val().get_bit(2) {
            self.walk.next_end2.next = self.slots[1].r_end2.val();
        } else {
            self.walk.next_end2.next = self.slots[2].r_end2.val();
        }
        if !self.take_hi.q.val().get_bit(2) & !self.take_lo.q.val().get_bit(2) {
            self.walk.next_dx2.next = self.slots[0].r_dx2.val();
        } else if !self.take_hi.q.val().get_bit(2) {
            self.walk.next_dx2.next = self.slots[1].r_dx2.val();
        } else {
            self.walk.next_dx2.next = self.slots[2].r_dx2.val();
        }
        if !self.take_hi.q.val().get_bit(2) & !self.take_lo.q.val().get_bit(2) {
            self.walk.next_dy2.next = self.slots[0].r_dy2.val();
        } else if !self.take_hi.q.val().get_bit(2) {
            self.walk.next_dy2.next = self.slots[1].r_dy2.val();
        } else {
            self.walk.next_dy2.next = self.slots[2].r_dy2.val();
        }
        if !self.take_hi.q.val().get_bit(2) & !self.take_lo.q.val().get_bit(2) {
            self.walk.next_bias2.next = self.slots[0].r_bias2.val();
        } else if !self.take_hi.q.val().get_bit(2) {
            self.walk.next_bias2.next = self.slots[1].r_bias2.val();
        } else {
            self.walk.next_bias2.next = self.slots[2].r_bias2.val();
        }
        self.mx0.a.next = self.f_ox0.val();
        self.mx0.b.next = self.f_dy0.val();
        self.my0.a.next = self.f_oy0.val();
        self.my0.b.next = self.f_dx0.val();
        self.mwdy0.a.next = self.f_dy0.val();
        self.mwdy0.b.next = bit_cast::<RECIP_SIGNED_BITS, RECIP_BITS>(self.f_w0.val());
        self.mwdx0.a.next = self.f_dx0.val();
        self.mwdx0.b.next = bit_cast::<RECIP_SIGNED_BITS, RECIP_BITS>(self.f_w0.val());
        self.mx36_0.a.next = self.mx0.p.val();
        self.my36_0.a.next = self.my0.p.val();
        self.wdy64_0.a.next = self.mwdy0.p.val();
        self.wdx64_0.a.next = self.mwdx0.p.val();
        self.mx1.a.next = self.f_ox1.val();
        self.mx1.b.next = self.f_dy1.val();
        self.my1.a.next = self.f_oy1.val();
        self.my1.b.next = self.f_dx1.val();
        self.mwdy1.a.next = self.f_dy1.val();
        self.mwdy1.b.next = bit_cast::<RECIP_SIGNED_BITS, RECIP_BITS>(self.f_w1.val());
        self.mwdx1.a.next = self.f_dx1.val();
        self.mwdx1.b.next = bit_cast::<RECIP_SIGNED_BITS, RECIP_BITS>(self.f_w1.val());
        self.mx36_1.a.next = self.mx1.p.val();
        self.my36_1.a.next = self.my1.p.val();
        self.wdy64_1.a.next = self.mwdy1.p.val();
        self.wdx64_1.a.next = self.mwdx1.p.val();
        self.mx2.a.next = self.f_ox2.val();
        self.mx2.b.next = self.f_dy2.val();
        self.my2.a.next = self.f_oy2.val();
        self.my2.b.next = self.f_dx2.val();
        self.mwdy2.a.next = self.f_dy2.val();
        self.mwdy2.b.next = bit_cast::<RECIP_SIGNED_BITS, RECIP_BITS>(self.f_w2.val());
        self.mwdx2.a.next = self.f_dx2.val();
        self.mwdx2.b.next = bit_cast::<RECIP_SIGNED_BITS, RECIP_BITS>(self.f_w2.val());
        self.mx36_2.a.next = self.mx2.p.val();
        self.my36_2.a.next = self.my2.p.val();
        self.wdy64_2.a.next = self.mwdy2.p.val();
        self.wdx64_2.a.next = self.mwdx2.p.val();
        self.sw_a_q.d.next = self.sw_a.val();
        self.sw_b_q.d.next = self.sw_b.val();
        self.sw.a.next = self.sw_a_q.q.val();
        self.sw.b.next = bit_cast::<RECIP_SIGNED_BITS, RECIP_BITS>(self.sw_b_q.q.val());
        self.sw64.a.next = self.sw.p.val();
        // the walker takes the `take` slot's triangle into its stage; the slot is free after
        self.walk.reset.next = self.reset.val();
        self.slots[0].take.next = self.walk.take.val() & (self.take.q.val() == self.zero2.val());
        self.slots[1].take.next = self.walk.take.val() & (self.take.q.val() == self.one2.val());
        self.slots[2].take.next = self.walk.take.val() & (self.take.q.val() == self.two2.val());
        self.take_next.next = self.take.q.val();
        if self.walk.take.val() {
            if self.take.q.val() == self.two2.val() {
                self.take_next.next = self.zero2.val();
            } else {
                self.take_next.next = self.take.q.val() + self.one2.val();
            }
        }
        // a reset empties the slots and stops the walk (the divider's pipeline drains by itself)
        if self.reset.val() {
            self.fill.d.next = self.zero2.val();
            self.take_next.next = self.zero2.val();
            self.loaded1.d.next = false;
            self.loaded2.d.next = false;
        }
        self.take.d.next = self.take_next.val();
        self.take_lo.d.next = self.take_next.val().get_bit(0);
        self.take_hi.d.next = self.take_next.val().get_bit(1);
        self.div.in_valid.next = self.walk.visit.val();
        self.div.d.next = self.walk.visit_d.val();
        self.div.s.next = self.walk.visit_s.val();
        self.div.tag.next = (bit_cast::<TAG_BITS, PIXEL_BITS>(self.walk.visit_j.val()) << 10)
            | bit_cast::<TAG_BITS, PIXEL_BITS>(self.walk.visit_i.val());
        self.frag_valid.next = self.div.out_valid.val();
        self.frag_depth.next = self.div.depth.val();
        self.frag_i.next = self.div.out_tag.val().get_bits::<PIXEL_BITS>(0);
        self.frag_j.next = self.div.out_tag.val().get_bits::<PIXEL_BITS>(10);
    }
}

/// The traversal's Verilog module.
pub const MODULE: &str = "grip_traversal";

/// The traversal's Verilog, top module [`MODULE`].
pub fn verilog() -> String {
    let mut uut = Traversal::default();
    uut.connect_all();
    crate::emit::verilog_named(&uut, MODULE)
}
