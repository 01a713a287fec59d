//! Bounding-box traversal with perspective-correct depth: `grip_model::raster::TriangleSetup::
//! for_each_fragment` (fragments in row-major order, the same depths), one pixel per clock,
//! pixels proven outside skipped.
//!
//! Two stages, so that triangles' precomputations overlap the walk of the ones before:
//! - Precompute: three [`PrecomputeSlot`]s, loaded in turn (`start` while `ready`, at least
//!   [`START_GAP`] clocks apart), each computing in [`PRE_CLOCKS`] clocks the edge functions at
//!   its box's first pixel centre and last column and the interpolated reciprocal sum there and
//!   its steps (`S00 = sum E_k w_k`, per pixel `sum 16 dy_k w_k`, per row `-sum 16 dx_k w_k`) on
//!   multipliers the slots share: 12 products on their own multipliers, the three wide
//!   `E_k w_k` one after another on one more. A slot holds its result until the walker takes it.
//! - Walk: the box row by row, one step per clock, the edge values and S advanced by additions
//!   exactly as the model's increments; an inside pixel (every biased edge value >= 0) goes into
//!   the depth divider with its S. Runs of pixels proven outside are not visited (the schedule of
//!   `grip_model::raster::TriangleSetup::walk_clocks`): the rest of a row when one edge is
//!   negative at this pixel and at the row's last (its value there is kept per row), the next
//!   `WALK_SKIP` pixels when one edge is negative at both ends of them, and the rest of a row
//!   after a visit when one edge is negative at the next pixel and the row's last. The walker
//!   takes the next slot's triangle (slots in load order) in the clock of its current triangle's
//!   last step, so back-to-back triangles leave no gap.
//!
//! [`schedule_clocks`] is the exact number of clocks for a stream of triangles.

use super::depth_divider::{DepthDivider, S_BITS};
use super::precompute_slot::PrecomputeSlot;
pub use super::precompute_slot::{PRE_CLOCKS, START_GAP};
use crate::prim::mul_wide::MulWide;
use crate::prim::sext::Sext;
use grip_model::raster::WALK_SKIP;
use rust_hdl::prelude::*;

// the skipping step multiplies by WALK_SKIP as a shift by 2
const _: () = assert!(WALK_SKIP == 4);

/// Precompute slots: with loads [`START_GAP`] apart and [`PRE_CLOCKS`] each, three keep the
/// walker fed while its walks are short.
pub const SLOTS: usize = 3;

/// Clocks from the first `start` until the unit is idle again, for triangles with these walk
/// clocks (`TriangleSetup::walk_clocks`) started as soon as `ready` allows: triangle n loads
/// `START_GAP` clocks after triangle n-1 or the clock after triangle n-SLOTS left its slot,
/// whichever is later; it is precomputed `PRE_CLOCKS` later; the walker takes it then or in the
/// clock of triangle n-1's last step, whichever is later.
pub fn schedule_clocks(walks: &[u64]) -> u64 {
    let (mut loads, mut handoffs) = (Vec::<u64>::new(), Vec::<u64>::new());
    let mut last = None::<u64>;
    for (n, &p) in walks.iter().enumerate() {
        let mut load = loads.last().map_or(0, |&l| l + START_GAP);
        if n >= SLOTS {
            load = load.max(handoffs[n - SLOTS] + 1);
        }
        let ready = load + PRE_CLOCKS;
        let handoff = last.map_or(ready, |l: u64| l.max(ready));
        last = Some(handoff + p);
        loads.push(load);
        handoffs.push(handoff);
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
    /// The setup of one drawn triangle (`TriangleSetupUnit`'s outputs).
    pub d: Signal<In, Bits<34>>,
    pub e0_xa: Signal<In, Bits<16>>,
    pub e0_ya: Signal<In, Bits<16>>,
    pub e0_dx: Signal<In, Bits<17>>,
    pub e0_dy: Signal<In, Bits<17>>,
    pub e0_bias: Signal<In, Bit>,
    pub e1_xa: Signal<In, Bits<16>>,
    pub e1_ya: Signal<In, Bits<16>>,
    pub e1_dx: Signal<In, Bits<17>>,
    pub e1_dy: Signal<In, Bits<17>>,
    pub e1_bias: Signal<In, Bit>,
    pub e2_xa: Signal<In, Bits<16>>,
    pub e2_ya: Signal<In, Bits<16>>,
    pub e2_dx: Signal<In, Bits<17>>,
    pub e2_dy: Signal<In, Bits<17>>,
    pub e2_bias: Signal<In, Bit>,
    pub wa: Signal<In, Bits<25>>,
    pub wb: Signal<In, Bits<25>>,
    pub wc: Signal<In, Bits<25>>,
    pub i_lo: Signal<In, Bits<10>>,
    pub i_hi: Signal<In, Bits<10>>,
    pub j_lo: Signal<In, Bits<10>>,
    pub j_hi: Signal<In, Bits<10>>,
    /// The next slot is free and the last load is `START_GAP` clocks back: a triangle may start.
    pub ready: Signal<Out, Bit>,
    /// Nothing in the unit (the divider may still hold fragments for `depth_divider::LATENCY` clocks).
    pub idle: Signal<Out, Bit>,
    /// A covered pixel and its depth in mm, `depth_divider::LATENCY` clocks after its visit.
    pub frag_valid: Signal<Out, Bit>,
    pub frag_i: Signal<Out, Bits<10>>,
    pub frag_j: Signal<Out, Bits<10>>,
    pub frag_depth: Signal<Out, Bits<16>>,
    // the precompute slots, the next to load and the next for the walker, the last loads
    slot0: PrecomputeSlot,
    slot1: PrecomputeSlot,
    slot2: PrecomputeSlot,
    fill: DFF<Bits<2>>,
    take: DFF<Bits<2>>,
    loaded1: DFF<Bit>,
    loaded2: DFF<Bit>,
    fill_idle: Signal<Local, Bit>,
    // the walker's next triangle: the `take` slot's result
    h_done: Signal<Local, Bit>,
    h_d: Signal<Local, Bits<34>>,
    h_dx0: Signal<Local, Bits<17>>,
    h_dy0: Signal<Local, Bits<17>>,
    h_bias0: Signal<Local, Bit>,
    h_a0: Signal<Local, Bits<36>>,
    h_end0: Signal<Local, Bits<36>>,
    h_dx1: Signal<Local, Bits<17>>,
    h_dy1: Signal<Local, Bits<17>>,
    h_bias1: Signal<Local, Bit>,
    h_a1: Signal<Local, Bits<36>>,
    h_end1: Signal<Local, Bits<36>>,
    h_dx2: Signal<Local, Bits<17>>,
    h_dy2: Signal<Local, Bits<17>>,
    h_bias2: Signal<Local, Bit>,
    h_a2: Signal<Local, Bits<36>>,
    h_end2: Signal<Local, Bits<36>>,
    h_ilo: Signal<Local, Bits<10>>,
    h_ihi: Signal<Local, Bits<10>>,
    h_jlo: Signal<Local, Bits<10>>,
    h_jhi: Signal<Local, Bits<10>>,
    h_ds: Signal<Local, Bits<64>>,
    h_dsy: Signal<Local, Bits<64>>,
    h_s00: Signal<Local, Bits<64>>,
    // the shared multipliers and their operands (from the slot whose turn it is)
    f_ox0: Signal<Local, Bits<18>>,
    f_oy0: Signal<Local, Bits<18>>,
    f_dx0: Signal<Local, Bits<17>>,
    f_dy0: Signal<Local, Bits<17>>,
    f_w0: Signal<Local, Bits<25>>,
    mx0: MulWide<18, 17, 35>,
    my0: MulWide<18, 17, 35>,
    mwdy0: MulWide<17, 26, 43>,
    mwdx0: MulWide<17, 26, 43>,
    mx36_0: Sext<35, 36>,
    my36_0: Sext<35, 36>,
    wdy64_0: Sext<43, 64>,
    wdx64_0: Sext<43, 64>,
    f_ox1: Signal<Local, Bits<18>>,
    f_oy1: Signal<Local, Bits<18>>,
    f_dx1: Signal<Local, Bits<17>>,
    f_dy1: Signal<Local, Bits<17>>,
    f_w1: Signal<Local, Bits<25>>,
    mx1: MulWide<18, 17, 35>,
    my1: MulWide<18, 17, 35>,
    mwdy1: MulWide<17, 26, 43>,
    mwdx1: MulWide<17, 26, 43>,
    mx36_1: Sext<35, 36>,
    my36_1: Sext<35, 36>,
    wdy64_1: Sext<43, 64>,
    wdx64_1: Sext<43, 64>,
    f_ox2: Signal<Local, Bits<18>>,
    f_oy2: Signal<Local, Bits<18>>,
    f_dx2: Signal<Local, Bits<17>>,
    f_dy2: Signal<Local, Bits<17>>,
    f_w2: Signal<Local, Bits<25>>,
    mx2: MulWide<18, 17, 35>,
    my2: MulWide<18, 17, 35>,
    mwdy2: MulWide<17, 26, 43>,
    mwdx2: MulWide<17, 26, 43>,
    mx36_2: Sext<35, 36>,
    my36_2: Sext<35, 36>,
    wdy64_2: Sext<43, 64>,
    wdx64_2: Sext<43, 64>,
    sw: MulWide<36, 26, 62>,
    sw64: Sext<62, 64>,
    /// Formed once from the shared products for whichever slot reads them this clock: the edge
    /// values, S's steps, the running sum of the wide products.
    e_val0: Signal<Local, Bits<36>>,
    e_val1: Signal<Local, Bits<36>>,
    e_val2: Signal<Local, Bits<36>>,
    ds_sum: Signal<Local, Bits<64>>,
    dsy_sum: Signal<Local, Bits<64>>,
    s_sum: Signal<Local, Bits<64>>,
    acc: DFF<Bits<64>>,
    sw_a: Signal<Local, Bits<36>>,
    sw_b: Signal<Local, Bits<25>>,
    // the walker: its triangle's copies, so the next ones can be precomputed meanwhile
    i: DFF<Bits<10>>,
    j: DFF<Bits<10>>,
    w_ilo: DFF<Bits<10>>,
    w_ihi: DFF<Bits<10>>,
    w_jhi: DFF<Bits<10>>,
    w_active: DFF<Bit>,
    w_d: DFF<Bits<34>>,
    w_ds: DFF<Bits<64>>,
    w_dsy: DFF<Bits<64>>,
    s: DFF<Bits<64>>,
    s_row: DFF<Bits<64>>,
    w_dx0: DFF<Bits<17>>,
    w_dy0: DFF<Bits<17>>,
    w_bias0: DFF<Bit>,
    dy36_0: Sext<17, 36>,
    dx36_0: Sext<17, 36>,
    sx0: Signal<Local, Bits<36>>,
    sy0: Signal<Local, Bits<36>>,
    /// Edge value at this pixel and at this row's first pixel.
    b0: DFF<Bits<36>>,
    row0: DFF<Bits<36>>,
    /// Biased edge value at this row's last pixel.
    w_end0: DFF<Bits<36>>,
    t0: Signal<Local, Bits<36>>,
    bias36_0: Signal<Local, Bits<36>>,
    /// The next triangle's bias: its row-end edge values enter the walker biased.
    hbias36_0: Signal<Local, Bits<36>>,
    sx3_0: Signal<Local, Bits<36>>,
    t1_0: Signal<Local, Bits<36>>,
    t3_0: Signal<Local, Bits<36>>,
    w_dx1: DFF<Bits<17>>,
    w_dy1: DFF<Bits<17>>,
    w_bias1: DFF<Bit>,
    dy36_1: Sext<17, 36>,
    dx36_1: Sext<17, 36>,
    sx1: Signal<Local, Bits<36>>,
    sy1: Signal<Local, Bits<36>>,
    /// Edge value at this pixel and at this row's first pixel.
    b1: DFF<Bits<36>>,
    row1: DFF<Bits<36>>,
    /// Biased edge value at this row's last pixel.
    w_end1: DFF<Bits<36>>,
    t1: Signal<Local, Bits<36>>,
    bias36_1: Signal<Local, Bits<36>>,
    /// The next triangle's bias: its row-end edge values enter the walker biased.
    hbias36_1: Signal<Local, Bits<36>>,
    sx3_1: Signal<Local, Bits<36>>,
    t1_1: Signal<Local, Bits<36>>,
    t3_1: Signal<Local, Bits<36>>,
    w_dx2: DFF<Bits<17>>,
    w_dy2: DFF<Bits<17>>,
    w_bias2: DFF<Bit>,
    dy36_2: Sext<17, 36>,
    dx36_2: Sext<17, 36>,
    sx2: Signal<Local, Bits<36>>,
    sy2: Signal<Local, Bits<36>>,
    /// Edge value at this pixel and at this row's first pixel.
    b2: DFF<Bits<36>>,
    row2: DFF<Bits<36>>,
    /// Biased edge value at this row's last pixel.
    w_end2: DFF<Bits<36>>,
    t2: Signal<Local, Bits<36>>,
    bias36_2: Signal<Local, Bits<36>>,
    /// The next triangle's bias: its row-end edge values enter the walker biased.
    hbias36_2: Signal<Local, Bits<36>>,
    sx3_2: Signal<Local, Bits<36>>,
    t1_2: Signal<Local, Bits<36>>,
    t3_2: Signal<Local, Bits<36>>,
    in_triangle: Signal<Local, Bit>,
    /// Every pixel from this one to the row's end is outside (one edge is negative at both).
    rest_out: Signal<Local, Bit>,
    /// The next `WALK_SKIP` pixels lie in the row and are all outside.
    seg_out: Signal<Local, Bit>,
    /// Every pixel after this one to the row's end is outside.
    exit_after: Signal<Local, Bit>,
    /// This clock ends the row: skipped to its end, or its last inside pixel visited.
    row_end: Signal<Local, Bit>,
    i_skip: Signal<Local, Bits<11>>,
    last_pixel: Signal<Local, Bit>,
    handoff: Signal<Local, Bit>,
    div: DepthDivider,
    zero17: Constant<Bits<17>>,
    zero18: Constant<Bits<18>>,
    zero25: Constant<Bits<25>>,
    zero36: Constant<Bits<36>>,
    one36: Constant<Bits<36>>,
    zero64: Constant<Bits<64>>,
    one10: Constant<Bits<10>>,
    skip10: Constant<Bits<10>>,
    skip_reach11: Constant<Bits<11>>,
    zero2: Constant<Bits<2>>,
    one2: Constant<Bits<2>>,
    two2: Constant<Bits<2>>,
}

impl Default for Traversal {
    fn default() -> Self {
        Traversal {
            clock: Default::default(),
            reset: Default::default(),
            start: Default::default(),
            d: Default::default(),
            e0_xa: Default::default(),
            e0_ya: Default::default(),
            e0_dx: Default::default(),
            e0_dy: Default::default(),
            e0_bias: Default::default(),
            e1_xa: Default::default(),
            e1_ya: Default::default(),
            e1_dx: Default::default(),
            e1_dy: Default::default(),
            e1_bias: Default::default(),
            e2_xa: Default::default(),
            e2_ya: Default::default(),
            e2_dx: Default::default(),
            e2_dy: Default::default(),
            e2_bias: Default::default(),
            wa: Default::default(),
            wb: Default::default(),
            wc: Default::default(),
            i_lo: Default::default(),
            i_hi: Default::default(),
            j_lo: Default::default(),
            j_hi: Default::default(),
            ready: Default::default(),
            idle: Default::default(),
            frag_valid: Default::default(),
            frag_i: Default::default(),
            frag_j: Default::default(),
            frag_depth: Default::default(),
            slot0: Default::default(),
            slot1: Default::default(),
            slot2: Default::default(),
            fill: Default::default(),
            take: Default::default(),
            loaded1: Default::default(),
            loaded2: Default::default(),
            fill_idle: Default::default(),
            h_done: Default::default(),
            h_d: Default::default(),
            h_dx0: Default::default(),
            h_dy0: Default::default(),
            h_bias0: Default::default(),
            h_a0: Default::default(),
            h_end0: Default::default(),
            h_dx1: Default::default(),
            h_dy1: Default::default(),
            h_bias1: Default::default(),
            h_a1: Default::default(),
            h_end1: Default::default(),
            h_dx2: Default::default(),
            h_dy2: Default::default(),
            h_bias2: Default::default(),
            h_a2: Default::default(),
            h_end2: Default::default(),
            h_ilo: Default::default(),
            h_ihi: Default::default(),
            h_jlo: Default::default(),
            h_jhi: Default::default(),
            h_ds: Default::default(),
            h_dsy: Default::default(),
            h_s00: Default::default(),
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
            i: Default::default(),
            j: Default::default(),
            w_ilo: Default::default(),
            w_ihi: Default::default(),
            w_jhi: Default::default(),
            w_active: Default::default(),
            w_d: Default::default(),
            w_ds: Default::default(),
            w_dsy: Default::default(),
            s: Default::default(),
            s_row: Default::default(),
            w_dx0: Default::default(),
            w_dy0: Default::default(),
            w_bias0: Default::default(),
            dy36_0: Default::default(),
            dx36_0: Default::default(),
            sx0: Default::default(),
            sy0: Default::default(),
            b0: Default::default(),
            row0: Default::default(),
            w_end0: Default::default(),
            t0: Default::default(),
            bias36_0: Default::default(),
            hbias36_0: Default::default(),
            sx3_0: Default::default(),
            t1_0: Default::default(),
            t3_0: Default::default(),
            w_dx1: Default::default(),
            w_dy1: Default::default(),
            w_bias1: Default::default(),
            dy36_1: Default::default(),
            dx36_1: Default::default(),
            sx1: Default::default(),
            sy1: Default::default(),
            b1: Default::default(),
            row1: Default::default(),
            w_end1: Default::default(),
            t1: Default::default(),
            bias36_1: Default::default(),
            hbias36_1: Default::default(),
            sx3_1: Default::default(),
            t1_1: Default::default(),
            t3_1: Default::default(),
            w_dx2: Default::default(),
            w_dy2: Default::default(),
            w_bias2: Default::default(),
            dy36_2: Default::default(),
            dx36_2: Default::default(),
            sx2: Default::default(),
            sy2: Default::default(),
            b2: Default::default(),
            row2: Default::default(),
            w_end2: Default::default(),
            t2: Default::default(),
            bias36_2: Default::default(),
            hbias36_2: Default::default(),
            sx3_2: Default::default(),
            t1_2: Default::default(),
            t3_2: Default::default(),
            in_triangle: Default::default(),
            rest_out: Default::default(),
            seg_out: Default::default(),
            exit_after: Default::default(),
            row_end: Default::default(),
            i_skip: Default::default(),
            last_pixel: Default::default(),
            handoff: Default::default(),
            div: Default::default(),
            zero17: Constant::new(0u64.to_bits()),
            zero18: Constant::new(0u64.to_bits()),
            zero25: Constant::new(0u64.to_bits()),
            zero36: Constant::new(0u64.to_bits()),
            one36: Constant::new(1u64.to_bits()),
            zero64: Constant::new(0u64.to_bits()),
            one10: Constant::new(1u64.to_bits()),
            skip10: Constant::new(u64::from(WALK_SKIP).to_bits()),
            skip_reach11: Constant::new(u64::from(WALK_SKIP - 1).to_bits()),
            zero2: Constant::new(0u64.to_bits()),
            one2: Constant::new(1u64.to_bits()),
            two2: Constant::new(2u64.to_bits()),
        }
    }
}

impl Logic for Traversal {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self, clock, acc, fill, take, loaded1, loaded2, i, j, w_ilo, w_ihi, w_jhi, w_active,
            w_d, w_ds, w_dsy, s, s_row, w_dx0, w_dy0, w_bias0, b0, row0, w_end0, w_dx1, w_dy1,
            w_bias1, b1, row1, w_end1, w_dx2, w_dy2, w_bias2, b2, row2, w_end2
        );
        clock!(
            self, clock, slot0, slot1, slot2, mx0, my0, mwdy0, mwdx0, mx1, my1, mwdy1, mwdx1, mx2,
            my2, mwdy2, mwdx2, sw, div
        );
        self.e_val0.next = self.mx36_0.y.val() - self.my36_0.y.val();
        self.e_val1.next = self.mx36_1.y.val() - self.my36_1.y.val();
        self.e_val2.next = self.mx36_2.y.val() - self.my36_2.y.val();
        self.ds_sum.next =
            (self.wdy64_0.y.val() + self.wdy64_1.y.val() + self.wdy64_2.y.val()) << 4;
        self.dsy_sum.next = self.zero64.val()
            - ((self.wdx64_0.y.val() + self.wdx64_1.y.val() + self.wdx64_2.y.val()) << 4);
        // the running sum restarts with a slot's first wide product (slots' sums never overlap)
        if self.slot0.sum_first.val() | self.slot1.sum_first.val() | self.slot2.sum_first.val() {
            self.s_sum.next = self.sw64.y.val();
        } else {
            self.s_sum.next = self.acc.q.val() + self.sw64.y.val();
        }
        self.acc.d.next = self.s_sum.val();
        // the slots: every one sees the setup inputs and the shared products; `start` loads one
        self.slot0.d.next = self.d.val();
        self.slot0.e0_xa.next = self.e0_xa.val();
        self.slot0.e0_ya.next = self.e0_ya.val();
        self.slot0.e0_dx.next = self.e0_dx.val();
        self.slot0.e0_dy.next = self.e0_dy.val();
        self.slot0.e1_xa.next = self.e1_xa.val();
        self.slot0.e1_ya.next = self.e1_ya.val();
        self.slot0.e1_dx.next = self.e1_dx.val();
        self.slot0.e1_dy.next = self.e1_dy.val();
        self.slot0.e2_xa.next = self.e2_xa.val();
        self.slot0.e2_ya.next = self.e2_ya.val();
        self.slot0.e2_dx.next = self.e2_dx.val();
        self.slot0.e2_dy.next = self.e2_dy.val();
        self.slot0.w0.next = self.wa.val();
        self.slot0.w1.next = self.wb.val();
        self.slot0.w2.next = self.wc.val();
        self.slot0.i_lo.next = self.i_lo.val();
        self.slot0.i_hi.next = self.i_hi.val();
        self.slot0.j_lo.next = self.j_lo.val();
        self.slot0.j_hi.next = self.j_hi.val();
        self.slot0.e0_bias.next = self.e0_bias.val();
        self.slot0.e1_bias.next = self.e1_bias.val();
        self.slot0.e2_bias.next = self.e2_bias.val();
        self.slot0.e0.next = self.e_val0.val();
        self.slot0.e1.next = self.e_val1.val();
        self.slot0.e2.next = self.e_val2.val();
        self.slot0.ds_in.next = self.ds_sum.val();
        self.slot0.dsy_in.next = self.dsy_sum.val();
        self.slot0.s_sum.next = self.s_sum.val();
        self.slot0.reset.next = self.reset.val();
        self.slot1.reset.next = self.reset.val();
        self.slot2.reset.next = self.reset.val();
        self.slot0.load.next = self.start.val() & (self.fill.q.val() == self.zero2.val());
        self.slot1.d.next = self.d.val();
        self.slot1.e0_xa.next = self.e0_xa.val();
        self.slot1.e0_ya.next = self.e0_ya.val();
        self.slot1.e0_dx.next = self.e0_dx.val();
        self.slot1.e0_dy.next = self.e0_dy.val();
        self.slot1.e1_xa.next = self.e1_xa.val();
        self.slot1.e1_ya.next = self.e1_ya.val();
        self.slot1.e1_dx.next = self.e1_dx.val();
        self.slot1.e1_dy.next = self.e1_dy.val();
        self.slot1.e2_xa.next = self.e2_xa.val();
        self.slot1.e2_ya.next = self.e2_ya.val();
        self.slot1.e2_dx.next = self.e2_dx.val();
        self.slot1.e2_dy.next = self.e2_dy.val();
        self.slot1.w0.next = self.wa.val();
        self.slot1.w1.next = self.wb.val();
        self.slot1.w2.next = self.wc.val();
        self.slot1.i_lo.next = self.i_lo.val();
        self.slot1.i_hi.next = self.i_hi.val();
        self.slot1.j_lo.next = self.j_lo.val();
        self.slot1.j_hi.next = self.j_hi.val();
        self.slot1.e0_bias.next = self.e0_bias.val();
        self.slot1.e1_bias.next = self.e1_bias.val();
        self.slot1.e2_bias.next = self.e2_bias.val();
        self.slot1.e0.next = self.e_val0.val();
        self.slot1.e1.next = self.e_val1.val();
        self.slot1.e2.next = self.e_val2.val();
        self.slot1.ds_in.next = self.ds_sum.val();
        self.slot1.dsy_in.next = self.dsy_sum.val();
        self.slot1.s_sum.next = self.s_sum.val();
        self.slot1.load.next = self.start.val() & (self.fill.q.val() == self.one2.val());
        self.slot2.d.next = self.d.val();
        self.slot2.e0_xa.next = self.e0_xa.val();
        self.slot2.e0_ya.next = self.e0_ya.val();
        self.slot2.e0_dx.next = self.e0_dx.val();
        self.slot2.e0_dy.next = self.e0_dy.val();
        self.slot2.e1_xa.next = self.e1_xa.val();
        self.slot2.e1_ya.next = self.e1_ya.val();
        self.slot2.e1_dx.next = self.e1_dx.val();
        self.slot2.e1_dy.next = self.e1_dy.val();
        self.slot2.e2_xa.next = self.e2_xa.val();
        self.slot2.e2_ya.next = self.e2_ya.val();
        self.slot2.e2_dx.next = self.e2_dx.val();
        self.slot2.e2_dy.next = self.e2_dy.val();
        self.slot2.w0.next = self.wa.val();
        self.slot2.w1.next = self.wb.val();
        self.slot2.w2.next = self.wc.val();
        self.slot2.i_lo.next = self.i_lo.val();
        self.slot2.i_hi.next = self.i_hi.val();
        self.slot2.j_lo.next = self.j_lo.val();
        self.slot2.j_hi.next = self.j_hi.val();
        self.slot2.e0_bias.next = self.e0_bias.val();
        self.slot2.e1_bias.next = self.e1_bias.val();
        self.slot2.e2_bias.next = self.e2_bias.val();
        self.slot2.e0.next = self.e_val0.val();
        self.slot2.e1.next = self.e_val1.val();
        self.slot2.e2.next = self.e_val2.val();
        self.slot2.ds_in.next = self.ds_sum.val();
        self.slot2.dsy_in.next = self.dsy_sum.val();
        self.slot2.s_sum.next = self.s_sum.val();
        self.slot2.load.next = self.start.val() & (self.fill.q.val() == self.two2.val());
        if self.fill.q.val() == self.zero2.val() {
            self.fill_idle.next = self.slot0.idle.val();
        } else if self.fill.q.val() == self.one2.val() {
            self.fill_idle.next = self.slot1.idle.val();
        } else {
            self.fill_idle.next = self.slot2.idle.val();
        }
        self.ready.next = self.fill_idle.val() & !self.loaded1.q.val() & !self.loaded2.q.val();
        self.idle.next = self.slot0.idle.val()
            & self.slot1.idle.val()
            & self.slot2.idle.val()
            & !self.w_active.q.val();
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
        if self.slot0.front.val() {
            self.f_ox0.next = self.slot0.ox0.val();
            self.f_oy0.next = self.slot0.oy0.val();
            self.f_dx0.next = self.slot0.r_dx0.val();
            self.f_dy0.next = self.slot0.r_dy0.val();
            self.f_w0.next = self.slot0.r_w0.val();
            self.f_ox1.next = self.slot0.ox1.val();
            self.f_oy1.next = self.slot0.oy1.val();
            self.f_dx1.next = self.slot0.r_dx1.val();
            self.f_dy1.next = self.slot0.r_dy1.val();
            self.f_w1.next = self.slot0.r_w1.val();
            self.f_ox2.next = self.slot0.ox2.val();
            self.f_oy2.next = self.slot0.oy2.val();
            self.f_dx2.next = self.slot0.r_dx2.val();
            self.f_dy2.next = self.slot0.r_dy2.val();
            self.f_w2.next = self.slot0.r_w2.val();
        } else if self.slot1.front.val() {
            self.f_ox0.next = self.slot1.ox0.val();
            self.f_oy0.next = self.slot1.oy0.val();
            self.f_dx0.next = self.slot1.r_dx0.val();
            self.f_dy0.next = self.slot1.r_dy0.val();
            self.f_w0.next = self.slot1.r_w0.val();
            self.f_ox1.next = self.slot1.ox1.val();
            self.f_oy1.next = self.slot1.oy1.val();
            self.f_dx1.next = self.slot1.r_dx1.val();
            self.f_dy1.next = self.slot1.r_dy1.val();
            self.f_w1.next = self.slot1.r_w1.val();
            self.f_ox2.next = self.slot1.ox2.val();
            self.f_oy2.next = self.slot1.oy2.val();
            self.f_dx2.next = self.slot1.r_dx2.val();
            self.f_dy2.next = self.slot1.r_dy2.val();
            self.f_w2.next = self.slot1.r_w2.val();
        } else if self.slot2.front.val() {
            self.f_ox0.next = self.slot2.ox0.val();
            self.f_oy0.next = self.slot2.oy0.val();
            self.f_dx0.next = self.slot2.r_dx0.val();
            self.f_dy0.next = self.slot2.r_dy0.val();
            self.f_w0.next = self.slot2.r_w0.val();
            self.f_ox1.next = self.slot2.ox1.val();
            self.f_oy1.next = self.slot2.oy1.val();
            self.f_dx1.next = self.slot2.r_dx1.val();
            self.f_dy1.next = self.slot2.r_dy1.val();
            self.f_w1.next = self.slot2.r_w1.val();
            self.f_ox2.next = self.slot2.ox2.val();
            self.f_oy2.next = self.slot2.oy2.val();
            self.f_dx2.next = self.slot2.r_dx2.val();
            self.f_dy2.next = self.slot2.r_dy2.val();
            self.f_w2.next = self.slot2.r_w2.val();
        }
        // the wide multiplier's from the slot at its pre 3, 4 or 5
        self.sw_a.next = self.zero36.val();
        self.sw_b.next = self.zero25.val();
        if self.slot0.sw_turn.val() {
            self.sw_a.next = self.slot0.sw_a.val();
            self.sw_b.next = self.slot0.sw_b.val();
        } else if self.slot1.sw_turn.val() {
            self.sw_a.next = self.slot1.sw_a.val();
            self.sw_b.next = self.slot1.sw_b.val();
        } else if self.slot2.sw_turn.val() {
            self.sw_a.next = self.slot2.sw_a.val();
            self.sw_b.next = self.slot2.sw_b.val();
        }
        // the walker's next triangle
        if self.take.q.val() == self.zero2.val() {
            self.h_done.next = self.slot0.done.val();
            self.h_d.next = self.slot0.r_d.val();
            self.h_dx0.next = self.slot0.r_dx0.val();
            self.h_dy0.next = self.slot0.r_dy0.val();
            self.h_bias0.next = self.slot0.r_bias0.val();
            self.h_a0.next = self.slot0.r_a0.val();
            self.h_end0.next = self.slot0.r_end0.val();
            self.h_dx1.next = self.slot0.r_dx1.val();
            self.h_dy1.next = self.slot0.r_dy1.val();
            self.h_bias1.next = self.slot0.r_bias1.val();
            self.h_a1.next = self.slot0.r_a1.val();
            self.h_end1.next = self.slot0.r_end1.val();
            self.h_dx2.next = self.slot0.r_dx2.val();
            self.h_dy2.next = self.slot0.r_dy2.val();
            self.h_bias2.next = self.slot0.r_bias2.val();
            self.h_a2.next = self.slot0.r_a2.val();
            self.h_end2.next = self.slot0.r_end2.val();
            self.h_ilo.next = self.slot0.r_ilo.val();
            self.h_ihi.next = self.slot0.r_ihi.val();
            self.h_jlo.next = self.slot0.r_jlo.val();
            self.h_jhi.next = self.slot0.r_jhi.val();
            self.h_ds.next = self.slot0.r_ds.val();
            self.h_dsy.next = self.slot0.r_dsy.val();
            self.h_s00.next = self.slot0.r_s00.val();
        } else if self.take.q.val() == self.one2.val() {
            self.h_done.next = self.slot1.done.val();
            self.h_d.next = self.slot1.r_d.val();
            self.h_dx0.next = self.slot1.r_dx0.val();
            self.h_dy0.next = self.slot1.r_dy0.val();
            self.h_bias0.next = self.slot1.r_bias0.val();
            self.h_a0.next = self.slot1.r_a0.val();
            self.h_end0.next = self.slot1.r_end0.val();
            self.h_dx1.next = self.slot1.r_dx1.val();
            self.h_dy1.next = self.slot1.r_dy1.val();
            self.h_bias1.next = self.slot1.r_bias1.val();
            self.h_a1.next = self.slot1.r_a1.val();
            self.h_end1.next = self.slot1.r_end1.val();
            self.h_dx2.next = self.slot1.r_dx2.val();
            self.h_dy2.next = self.slot1.r_dy2.val();
            self.h_bias2.next = self.slot1.r_bias2.val();
            self.h_a2.next = self.slot1.r_a2.val();
            self.h_end2.next = self.slot1.r_end2.val();
            self.h_ilo.next = self.slot1.r_ilo.val();
            self.h_ihi.next = self.slot1.r_ihi.val();
            self.h_jlo.next = self.slot1.r_jlo.val();
            self.h_jhi.next = self.slot1.r_jhi.val();
            self.h_ds.next = self.slot1.r_ds.val();
            self.h_dsy.next = self.slot1.r_dsy.val();
            self.h_s00.next = self.slot1.r_s00.val();
        } else {
            self.h_done.next = self.slot2.done.val();
            self.h_d.next = self.slot2.r_d.val();
            self.h_dx0.next = self.slot2.r_dx0.val();
            self.h_dy0.next = self.slot2.r_dy0.val();
            self.h_bias0.next = self.slot2.r_bias0.val();
            self.h_a0.next = self.slot2.r_a0.val();
            self.h_end0.next = self.slot2.r_end0.val();
            self.h_dx1.next = self.slot2.r_dx1.val();
            self.h_dy1.next = self.slot2.r_dy1.val();
            self.h_bias1.next = self.slot2.r_bias1.val();
            self.h_a1.next = self.slot2.r_a1.val();
            self.h_end1.next = self.slot2.r_end1.val();
            self.h_dx2.next = self.slot2.r_dx2.val();
            self.h_dy2.next = self.slot2.r_dy2.val();
            self.h_bias2.next = self.slot2.r_bias2.val();
            self.h_a2.next = self.slot2.r_a2.val();
            self.h_end2.next = self.slot2.r_end2.val();
            self.h_ilo.next = self.slot2.r_ilo.val();
            self.h_ihi.next = self.slot2.r_ihi.val();
            self.h_jlo.next = self.slot2.r_jlo.val();
            self.h_jhi.next = self.slot2.r_jhi.val();
            self.h_ds.next = self.slot2.r_ds.val();
            self.h_dsy.next = self.slot2.r_dsy.val();
            self.h_s00.next = self.slot2.r_s00.val();
        }
        if self.h_bias0.val() {
            self.hbias36_0.next = self.one36.val();
        } else {
            self.hbias36_0.next = self.zero36.val();
        }
        if self.h_bias1.val() {
            self.hbias36_1.next = self.one36.val();
        } else {
            self.hbias36_1.next = self.zero36.val();
        }
        if self.h_bias2.val() {
            self.hbias36_2.next = self.one36.val();
        } else {
            self.hbias36_2.next = self.zero36.val();
        }
        self.mx0.a.next = self.f_ox0.val();
        self.mx0.b.next = self.f_dy0.val();
        self.my0.a.next = self.f_oy0.val();
        self.my0.b.next = self.f_dx0.val();
        self.mwdy0.a.next = self.f_dy0.val();
        self.mwdy0.b.next = bit_cast::<26, 25>(self.f_w0.val());
        self.mwdx0.a.next = self.f_dx0.val();
        self.mwdx0.b.next = bit_cast::<26, 25>(self.f_w0.val());
        self.mx36_0.a.next = self.mx0.p.val();
        self.my36_0.a.next = self.my0.p.val();
        self.wdy64_0.a.next = self.mwdy0.p.val();
        self.wdx64_0.a.next = self.mwdx0.p.val();
        // the walker's steps, from its own copies
        self.dy36_0.a.next = self.w_dy0.q.val();
        self.dx36_0.a.next = self.w_dx0.q.val();
        self.sx0.next = self.dy36_0.y.val() << 4;
        self.sy0.next = self.zero36.val() - (self.dx36_0.y.val() << 4);
        if self.w_bias0.q.val() {
            self.bias36_0.next = self.one36.val();
        } else {
            self.bias36_0.next = self.zero36.val();
        }
        self.t0.next = self.b0.q.val() - self.bias36_0.val();
        self.sx3_0.next = self.sx0.val() + (self.sx0.val() << 1);
        self.t1_0.next = self.t0.val() + self.sx0.val();
        self.t3_0.next = self.t0.val() + self.sx3_0.val();
        self.mx1.a.next = self.f_ox1.val();
        self.mx1.b.next = self.f_dy1.val();
        self.my1.a.next = self.f_oy1.val();
        self.my1.b.next = self.f_dx1.val();
        self.mwdy1.a.next = self.f_dy1.val();
        self.mwdy1.b.next = bit_cast::<26, 25>(self.f_w1.val());
        self.mwdx1.a.next = self.f_dx1.val();
        self.mwdx1.b.next = bit_cast::<26, 25>(self.f_w1.val());
        self.mx36_1.a.next = self.mx1.p.val();
        self.my36_1.a.next = self.my1.p.val();
        self.wdy64_1.a.next = self.mwdy1.p.val();
        self.wdx64_1.a.next = self.mwdx1.p.val();
        // the walker's steps, from its own copies
        self.dy36_1.a.next = self.w_dy1.q.val();
        self.dx36_1.a.next = self.w_dx1.q.val();
        self.sx1.next = self.dy36_1.y.val() << 4;
        self.sy1.next = self.zero36.val() - (self.dx36_1.y.val() << 4);
        if self.w_bias1.q.val() {
            self.bias36_1.next = self.one36.val();
        } else {
            self.bias36_1.next = self.zero36.val();
        }
        self.t1.next = self.b1.q.val() - self.bias36_1.val();
        self.sx3_1.next = self.sx1.val() + (self.sx1.val() << 1);
        self.t1_1.next = self.t1.val() + self.sx1.val();
        self.t3_1.next = self.t1.val() + self.sx3_1.val();
        self.mx2.a.next = self.f_ox2.val();
        self.mx2.b.next = self.f_dy2.val();
        self.my2.a.next = self.f_oy2.val();
        self.my2.b.next = self.f_dx2.val();
        self.mwdy2.a.next = self.f_dy2.val();
        self.mwdy2.b.next = bit_cast::<26, 25>(self.f_w2.val());
        self.mwdx2.a.next = self.f_dx2.val();
        self.mwdx2.b.next = bit_cast::<26, 25>(self.f_w2.val());
        self.mx36_2.a.next = self.mx2.p.val();
        self.my36_2.a.next = self.my2.p.val();
        self.wdy64_2.a.next = self.mwdy2.p.val();
        self.wdx64_2.a.next = self.mwdx2.p.val();
        // the walker's steps, from its own copies
        self.dy36_2.a.next = self.w_dy2.q.val();
        self.dx36_2.a.next = self.w_dx2.q.val();
        self.sx2.next = self.dy36_2.y.val() << 4;
        self.sy2.next = self.zero36.val() - (self.dx36_2.y.val() << 4);
        if self.w_bias2.q.val() {
            self.bias36_2.next = self.one36.val();
        } else {
            self.bias36_2.next = self.zero36.val();
        }
        self.t2.next = self.b2.q.val() - self.bias36_2.val();
        self.sx3_2.next = self.sx2.val() + (self.sx2.val() << 1);
        self.t1_2.next = self.t2.val() + self.sx2.val();
        self.t3_2.next = self.t2.val() + self.sx3_2.val();
        self.sw.a.next = self.sw_a.val();
        self.sw.b.next = bit_cast::<26, 25>(self.sw_b.val());
        self.sw64.a.next = self.sw.p.val();
        self.in_triangle.next =
            !(self.t0.val().get_bit(35) | self.t1.val().get_bit(35) | self.t2.val().get_bit(35));
        // skipping: an edge function negative at both ends of a run of pixels in a row is
        // negative on all of it (it is linear), so those pixels are outside and need no visit
        self.rest_out.next = (self.t0.val().get_bit(35) & self.w_end0.q.val().get_bit(35))
            | (self.t1.val().get_bit(35) & self.w_end1.q.val().get_bit(35))
            | (self.t2.val().get_bit(35) & self.w_end2.q.val().get_bit(35));
        self.i_skip.next = bit_cast::<11, 10>(self.i.q.val()) + self.skip_reach11.val();
        self.seg_out.next = (self.i_skip.val() <= bit_cast::<11, 10>(self.w_ihi.q.val()))
            & ((self.t0.val().get_bit(35) & self.t3_0.val().get_bit(35))
                | (self.t1.val().get_bit(35) & self.t3_1.val().get_bit(35))
                | (self.t2.val().get_bit(35) & self.t3_2.val().get_bit(35)));
        self.exit_after.next = (self.t1_0.val().get_bit(35) & self.w_end0.q.val().get_bit(35))
            | (self.t1_1.val().get_bit(35) & self.w_end1.q.val().get_bit(35))
            | (self.t1_2.val().get_bit(35) & self.w_end2.q.val().get_bit(35));
        self.row_end.next = self.rest_out.val()
            | (!self.seg_out.val()
                & ((self.i.q.val() == self.w_ihi.q.val()) | self.exit_after.val()));
        self.last_pixel.next =
            self.w_active.q.val() & self.row_end.val() & (self.j.q.val() == self.w_jhi.q.val());
        // the walker is free now or after this clock's step
        self.handoff.next = self.h_done.val() & (!self.w_active.q.val() | self.last_pixel.val());
        self.slot0.take.next = self.handoff.val() & (self.take.q.val() == self.zero2.val());
        self.slot1.take.next = self.handoff.val() & (self.take.q.val() == self.one2.val());
        self.slot2.take.next = self.handoff.val() & (self.take.q.val() == self.two2.val());
        if self.handoff.val() {
            if self.take.q.val() == self.two2.val() {
                self.take.d.next = self.zero2.val();
            } else {
                self.take.d.next = self.take.q.val() + self.one2.val();
            }
        }
        // only inside pixels are valid (a skipping clock's pixel is outside)
        self.div.in_valid.next = self.w_active.q.val()
            & self.in_triangle.val()
            & !self.rest_out.val()
            & !self.seg_out.val();
        self.div.d.next = self.w_d.q.val();
        self.div.s.next = self.s.q.val().get_bits::<S_BITS>(0);
        self.div.tag.next =
            (bit_cast::<20, 10>(self.j.q.val()) << 10) | bit_cast::<20, 10>(self.i.q.val());
        self.frag_valid.next = self.div.out_valid.val();
        self.frag_depth.next = self.div.depth.val();
        self.frag_i.next = self.div.out_tag.val().get_bits::<10>(0);
        self.frag_j.next = self.div.out_tag.val().get_bits::<10>(10);
        // the walker: advance, or finish, or take the next precomputed triangle
        if self.w_active.q.val() {
            if self.row_end.val() {
                // next row: back to the box's first column
                self.i.d.next = self.w_ilo.q.val();
                self.j.d.next = self.j.q.val() + self.one10.val();
                self.s_row.d.next = self.s_row.q.val() + self.w_dsy.q.val();
                self.s.d.next = self.s_row.q.val() + self.w_dsy.q.val();
                self.row0.d.next = self.row0.q.val() + self.sy0.val();
                self.b0.d.next = self.row0.q.val() + self.sy0.val();
                self.w_end0.d.next = self.w_end0.q.val() + self.sy0.val();
                self.row1.d.next = self.row1.q.val() + self.sy1.val();
                self.b1.d.next = self.row1.q.val() + self.sy1.val();
                self.w_end1.d.next = self.w_end1.q.val() + self.sy1.val();
                self.row2.d.next = self.row2.q.val() + self.sy2.val();
                self.b2.d.next = self.row2.q.val() + self.sy2.val();
                self.w_end2.d.next = self.w_end2.q.val() + self.sy2.val();
            } else if self.seg_out.val() {
                self.i.d.next = self.i.q.val() + self.skip10.val();
                self.s.d.next = self.s.q.val() + (self.w_ds.q.val() << 2);
                self.b0.d.next = self.b0.q.val() + (self.sx0.val() << 2);
                self.b1.d.next = self.b1.q.val() + (self.sx1.val() << 2);
                self.b2.d.next = self.b2.q.val() + (self.sx2.val() << 2);
            } else {
                self.i.d.next = self.i.q.val() + self.one10.val();
                self.s.d.next = self.s.q.val() + self.w_ds.q.val();
                self.b0.d.next = self.b0.q.val() + self.sx0.val();
                self.b1.d.next = self.b1.q.val() + self.sx1.val();
                self.b2.d.next = self.b2.q.val() + self.sx2.val();
            }
            if self.last_pixel.val() {
                self.w_active.d.next = false;
            }
        }
        if self.handoff.val() {
            self.w_active.d.next = true;
            self.i.d.next = self.h_ilo.val();
            self.j.d.next = self.h_jlo.val();
            self.w_ilo.d.next = self.h_ilo.val();
            self.w_ihi.d.next = self.h_ihi.val();
            self.w_jhi.d.next = self.h_jhi.val();
            self.w_d.d.next = self.h_d.val();
            self.w_ds.d.next = self.h_ds.val();
            self.w_dsy.d.next = self.h_dsy.val();
            self.s.d.next = self.h_s00.val();
            self.s_row.d.next = self.h_s00.val();
            self.b0.d.next = self.h_a0.val();
            self.row0.d.next = self.h_a0.val();
            self.w_end0.d.next = self.h_end0.val() - self.hbias36_0.val();
            self.w_dx0.d.next = self.h_dx0.val();
            self.w_dy0.d.next = self.h_dy0.val();
            self.w_bias0.d.next = self.h_bias0.val();
            self.b1.d.next = self.h_a1.val();
            self.row1.d.next = self.h_a1.val();
            self.w_end1.d.next = self.h_end1.val() - self.hbias36_1.val();
            self.w_dx1.d.next = self.h_dx1.val();
            self.w_dy1.d.next = self.h_dy1.val();
            self.w_bias1.d.next = self.h_bias1.val();
            self.b2.d.next = self.h_a2.val();
            self.row2.d.next = self.h_a2.val();
            self.w_end2.d.next = self.h_end2.val() - self.hbias36_2.val();
            self.w_dx2.d.next = self.h_dx2.val();
            self.w_dy2.d.next = self.h_dy2.val();
            self.w_bias2.d.next = self.h_bias2.val();
        }
        // a reset empties the slots and stops the walk (the divider's pipeline drains by itself)
        if self.reset.val() {
            self.fill.d.next = self.zero2.val();
            self.take.d.next = self.zero2.val();
            self.loaded1.d.next = false;
            self.loaded2.d.next = false;
            self.w_active.d.next = false;
        }
    }
}
