//! Bounding-box traversal with perspective-correct depth: `grip_model::raster::TriangleSetup::
//! for_each_fragment` (fragments in row-major order, the same depths), one pixel per clock,
//! pixels proven outside skipped.
//!
//! Two stages, so that a triangle's precomputation overlaps the walk of the one before:
//! - Precompute (`start` while `ready`): in [`PRE_CLOCKS`] clocks the edge functions at the box's
//!   first pixel centre and the interpolated reciprocal sum there and its steps
//!   (`S00 = sum E_k w_k`, per pixel `sum 16 dy_k w_k`, per row `-sum 16 dx_k w_k`: 12 products
//!   on their own multipliers, the three wide `E_k w_k` one after another on a shared one), then
//!   the result waits until the walker is free.
//! - Walk: the box row by row, one step per clock, the edge values and S advanced by additions
//!   exactly as the model's increments; an inside pixel (every biased edge value >= 0) goes into
//!   the depth divider with its S. Runs of pixels proven outside are not visited (the schedule of
//!   `grip_model::raster::TriangleSetup::walk_clocks`): the rest of a row when one edge is
//!   negative at this pixel and at the row's last (its value there is kept per row), the next
//!   `WALK_SKIP` pixels when one edge is negative at both ends of them, and the rest of a row
//!   after a visit when one edge is negative at the next pixel and the row's last. The walker
//!   takes the next precomputed triangle in the clock of its current triangle's last step, so
//!   back-to-back triangles leave no gap.
//!
//! [`schedule_clocks`] is the exact number of clocks for a stream of triangles.

use super::depth_divider::{DepthDivider, S_BITS};
use crate::prim::mul_wide::MulWide;
use crate::prim::sext::Sext;
use grip_model::raster::WALK_SKIP;
use rust_hdl::prelude::*;

// the skipping step multiplies by WALK_SKIP as a shift by 2
const _: () = assert!(WALK_SKIP == 4);

/// Clocks from taking a setup (its start clock included) to the clock it is ready for the walker.
pub const PRE_CLOCKS: u64 = 9;

/// Clocks from the first `start` until the unit is idle again, for triangles with these walk
/// clocks (`TriangleSetup::walk_clocks`) started as soon as `ready` allows: the precompute of triangle k ends
/// `PRE_CLOCKS` after its start; the walker takes it then or in its previous triangle's last
/// pixel clock, whichever is later; the next triangle starts the clock after the hand-off.
pub fn schedule_clocks(pixels: &[u64]) -> u64 {
    let (mut accept, mut last) = (0u64, None::<u64>);
    for &p in pixels {
        let ready = accept + PRE_CLOCKS;
        let handoff = last.map_or(ready, |l: u64| l.max(ready));
        last = Some(handoff + p);
        accept = handoff + 1;
    }
    last.map_or(0, |l| l + 1)
}

#[derive(Copy, Clone, Debug, PartialEq, LogicState)]
pub enum PrepState {
    Idle,
    /// The wide products of the triangle's start values and steps.
    Pre,
    /// Precomputed: waiting for the walker.
    Ready,
}

#[derive(LogicBlock)]
pub struct Traversal {
    pub clock: Signal<In, Clock>,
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
    /// The precompute stage is free: the next triangle may start.
    pub ready: Signal<Out, Bit>,
    /// Nothing in the unit (the divider may still hold fragments for `depth_divider::LATENCY` clocks).
    pub idle: Signal<Out, Bit>,
    /// A covered pixel and its depth in mm, `depth_divider::LATENCY` clocks after its visit.
    pub frag_valid: Signal<Out, Bit>,
    pub frag_i: Signal<Out, Bits<10>>,
    pub frag_j: Signal<Out, Bits<10>>,
    pub frag_depth: Signal<Out, Bits<16>>,
    // the precompute stage: the triangle as taken, its products
    prep: DFF<PrepState>,
    pre: DFF<Bits<3>>,
    l_d: DFF<Bits<34>>,
    l_xa0: DFF<Bits<16>>,
    l_ya0: DFF<Bits<16>>,
    l_dx0: DFF<Bits<17>>,
    l_dy0: DFF<Bits<17>>,
    l_bias0: DFF<Bit>,
    l_w0: DFF<Bits<25>>,
    l_xa1: DFF<Bits<16>>,
    l_ya1: DFF<Bits<16>>,
    l_dx1: DFF<Bits<17>>,
    l_dy1: DFF<Bits<17>>,
    l_bias1: DFF<Bit>,
    l_w1: DFF<Bits<25>>,
    l_xa2: DFF<Bits<16>>,
    l_ya2: DFF<Bits<16>>,
    l_dx2: DFF<Bits<17>>,
    l_dy2: DFF<Bits<17>>,
    l_bias2: DFF<Bit>,
    l_w2: DFF<Bits<25>>,
    l_ilo: DFF<Bits<10>>,
    l_ihi: DFF<Bits<10>>,
    l_jlo: DFF<Bits<10>>,
    l_jhi: DFF<Bits<10>>,
    i: DFF<Bits<10>>,
    j: DFF<Bits<10>>,
    w_ilo: DFF<Bits<10>>,
    w_ihi: DFF<Bits<10>>,
    w_jhi: DFF<Bits<10>>,
    // the walker: its triangle's copies, so the next one can be precomputed meanwhile
    w_active: DFF<Bit>,
    w_d: DFF<Bits<34>>,
    w_dx0: DFF<Bits<17>>,
    w_dy0: DFF<Bits<17>>,
    w_bias0: DFF<Bit>,
    w_dx1: DFF<Bits<17>>,
    w_dy1: DFF<Bits<17>>,
    w_bias1: DFF<Bit>,
    w_dx2: DFF<Bits<17>>,
    w_dy2: DFF<Bits<17>>,
    w_bias2: DFF<Bit>,
    xa18_0: Sext<16, 18>,
    ya18_0: Sext<16, 18>,
    ox0: Signal<Local, Bits<18>>,
    oy0: Signal<Local, Bits<18>>,
    mx0: MulWide<18, 17, 35>,
    my0: MulWide<18, 17, 35>,
    mwdy0: MulWide<17, 26, 43>,
    mwdx0: MulWide<17, 26, 43>,
    mx36_0: Sext<35, 36>,
    my36_0: Sext<35, 36>,
    wdy64_0: Sext<43, 64>,
    wdx64_0: Sext<43, 64>,
    dy36_0: Sext<17, 36>,
    dx36_0: Sext<17, 36>,
    sx0: Signal<Local, Bits<36>>,
    sy0: Signal<Local, Bits<36>>,
    a0: DFF<Bits<36>>,
    b0: DFF<Bits<36>>,
    row0: DFF<Bits<36>>,
    t0: Signal<Local, Bits<36>>,
    bias36_0: Signal<Local, Bits<36>>,
    /// Biased edge value at the box's last column, first row (precompute) and this row (walker).
    p_end0: DFF<Bits<36>>,
    lbias36_0: Signal<Local, Bits<36>>,
    w_end0: DFF<Bits<36>>,
    sx3_0: Signal<Local, Bits<36>>,
    t1_0: Signal<Local, Bits<36>>,
    t3_0: Signal<Local, Bits<36>>,
    xa18_1: Sext<16, 18>,
    ya18_1: Sext<16, 18>,
    ox1: Signal<Local, Bits<18>>,
    oy1: Signal<Local, Bits<18>>,
    mx1: MulWide<18, 17, 35>,
    my1: MulWide<18, 17, 35>,
    mwdy1: MulWide<17, 26, 43>,
    mwdx1: MulWide<17, 26, 43>,
    mx36_1: Sext<35, 36>,
    my36_1: Sext<35, 36>,
    wdy64_1: Sext<43, 64>,
    wdx64_1: Sext<43, 64>,
    dy36_1: Sext<17, 36>,
    dx36_1: Sext<17, 36>,
    sx1: Signal<Local, Bits<36>>,
    sy1: Signal<Local, Bits<36>>,
    a1: DFF<Bits<36>>,
    b1: DFF<Bits<36>>,
    row1: DFF<Bits<36>>,
    t1: Signal<Local, Bits<36>>,
    bias36_1: Signal<Local, Bits<36>>,
    /// Biased edge value at the box's last column, first row (precompute) and this row (walker).
    p_end1: DFF<Bits<36>>,
    lbias36_1: Signal<Local, Bits<36>>,
    w_end1: DFF<Bits<36>>,
    sx3_1: Signal<Local, Bits<36>>,
    t1_1: Signal<Local, Bits<36>>,
    t3_1: Signal<Local, Bits<36>>,
    xa18_2: Sext<16, 18>,
    ya18_2: Sext<16, 18>,
    ox2: Signal<Local, Bits<18>>,
    oy2: Signal<Local, Bits<18>>,
    mx2: MulWide<18, 17, 35>,
    my2: MulWide<18, 17, 35>,
    mwdy2: MulWide<17, 26, 43>,
    mwdx2: MulWide<17, 26, 43>,
    mx36_2: Sext<35, 36>,
    my36_2: Sext<35, 36>,
    wdy64_2: Sext<43, 64>,
    wdx64_2: Sext<43, 64>,
    dy36_2: Sext<17, 36>,
    dx36_2: Sext<17, 36>,
    sx2: Signal<Local, Bits<36>>,
    sy2: Signal<Local, Bits<36>>,
    a2: DFF<Bits<36>>,
    b2: DFF<Bits<36>>,
    row2: DFF<Bits<36>>,
    t2: Signal<Local, Bits<36>>,
    bias36_2: Signal<Local, Bits<36>>,
    /// Biased edge value at the box's last column, first row (precompute) and this row (walker).
    p_end2: DFF<Bits<36>>,
    lbias36_2: Signal<Local, Bits<36>>,
    w_end2: DFF<Bits<36>>,
    sx3_2: Signal<Local, Bits<36>>,
    t1_2: Signal<Local, Bits<36>>,
    t3_2: Signal<Local, Bits<36>>,
    sw: MulWide<36, 26, 62>,
    sw64: Sext<62, 64>,
    sw_a: Signal<Local, Bits<36>>,
    sw_b: Signal<Local, Bits<25>>,
    ds: DFF<Bits<64>>,
    dsy: DFF<Bits<64>>,
    p_s00: DFF<Bits<64>>,
    w_ds: DFF<Bits<64>>,
    w_dsy: DFF<Bits<64>>,
    s: DFF<Bits<64>>,
    s_row: DFF<Bits<64>>,
    in_triangle: Signal<Local, Bit>,
    /// The precompute's column: the box's first, or its last for the row-end edge values.
    ox_col: Signal<Local, Bits<10>>,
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
    zero64: Constant<Bits<64>>,
    zero36: Constant<Bits<36>>,
    one36: Constant<Bits<36>>,
    zero3: Constant<Bits<3>>,
    one3: Constant<Bits<3>>,
    pre_products: Constant<Bits<3>>,
    pre_sw0: Constant<Bits<3>>,
    pre_sw1: Constant<Bits<3>>,
    pre_sum0: Constant<Bits<3>>,
    pre_last: Constant<Bits<3>>,
    one10: Constant<Bits<10>>,
    skip10: Constant<Bits<10>>,
    skip_reach11: Constant<Bits<11>>,
}

impl Default for Traversal {
    fn default() -> Self {
        Traversal {
            clock: Default::default(),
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
            prep: Default::default(),
            pre: Default::default(),
            l_d: Default::default(),
            l_xa0: Default::default(),
            l_ya0: Default::default(),
            l_dx0: Default::default(),
            l_dy0: Default::default(),
            l_bias0: Default::default(),
            l_w0: Default::default(),
            l_xa1: Default::default(),
            l_ya1: Default::default(),
            l_dx1: Default::default(),
            l_dy1: Default::default(),
            l_bias1: Default::default(),
            l_w1: Default::default(),
            l_xa2: Default::default(),
            l_ya2: Default::default(),
            l_dx2: Default::default(),
            l_dy2: Default::default(),
            l_bias2: Default::default(),
            l_w2: Default::default(),
            l_ilo: Default::default(),
            l_ihi: Default::default(),
            l_jlo: Default::default(),
            l_jhi: Default::default(),
            i: Default::default(),
            j: Default::default(),
            w_ilo: Default::default(),
            w_ihi: Default::default(),
            w_jhi: Default::default(),
            w_active: Default::default(),
            w_d: Default::default(),
            w_dx0: Default::default(),
            w_dy0: Default::default(),
            w_bias0: Default::default(),
            w_dx1: Default::default(),
            w_dy1: Default::default(),
            w_bias1: Default::default(),
            w_dx2: Default::default(),
            w_dy2: Default::default(),
            w_bias2: Default::default(),
            xa18_0: Default::default(),
            ya18_0: Default::default(),
            ox0: Default::default(),
            oy0: Default::default(),
            mx0: Default::default(),
            my0: Default::default(),
            mwdy0: Default::default(),
            mwdx0: Default::default(),
            mx36_0: Default::default(),
            my36_0: Default::default(),
            wdy64_0: Default::default(),
            wdx64_0: Default::default(),
            dy36_0: Default::default(),
            dx36_0: Default::default(),
            sx0: Default::default(),
            sy0: Default::default(),
            a0: Default::default(),
            b0: Default::default(),
            row0: Default::default(),
            t0: Default::default(),
            bias36_0: Default::default(),
            p_end0: Default::default(),
            lbias36_0: Default::default(),
            w_end0: Default::default(),
            sx3_0: Default::default(),
            t1_0: Default::default(),
            t3_0: Default::default(),
            xa18_1: Default::default(),
            ya18_1: Default::default(),
            ox1: Default::default(),
            oy1: Default::default(),
            mx1: Default::default(),
            my1: Default::default(),
            mwdy1: Default::default(),
            mwdx1: Default::default(),
            mx36_1: Default::default(),
            my36_1: Default::default(),
            wdy64_1: Default::default(),
            wdx64_1: Default::default(),
            dy36_1: Default::default(),
            dx36_1: Default::default(),
            sx1: Default::default(),
            sy1: Default::default(),
            a1: Default::default(),
            b1: Default::default(),
            row1: Default::default(),
            t1: Default::default(),
            bias36_1: Default::default(),
            p_end1: Default::default(),
            lbias36_1: Default::default(),
            w_end1: Default::default(),
            sx3_1: Default::default(),
            t1_1: Default::default(),
            t3_1: Default::default(),
            xa18_2: Default::default(),
            ya18_2: Default::default(),
            ox2: Default::default(),
            oy2: Default::default(),
            mx2: Default::default(),
            my2: Default::default(),
            mwdy2: Default::default(),
            mwdx2: Default::default(),
            mx36_2: Default::default(),
            my36_2: Default::default(),
            wdy64_2: Default::default(),
            wdx64_2: Default::default(),
            dy36_2: Default::default(),
            dx36_2: Default::default(),
            sx2: Default::default(),
            sy2: Default::default(),
            a2: Default::default(),
            b2: Default::default(),
            row2: Default::default(),
            t2: Default::default(),
            bias36_2: Default::default(),
            p_end2: Default::default(),
            lbias36_2: Default::default(),
            w_end2: Default::default(),
            sx3_2: Default::default(),
            t1_2: Default::default(),
            t3_2: Default::default(),
            sw: Default::default(),
            sw64: Default::default(),
            sw_a: Default::default(),
            sw_b: Default::default(),
            ds: Default::default(),
            dsy: Default::default(),
            p_s00: Default::default(),
            w_ds: Default::default(),
            w_dsy: Default::default(),
            s: Default::default(),
            s_row: Default::default(),
            in_triangle: Default::default(),
            ox_col: Default::default(),
            rest_out: Default::default(),
            seg_out: Default::default(),
            exit_after: Default::default(),
            row_end: Default::default(),
            i_skip: Default::default(),
            last_pixel: Default::default(),
            handoff: Default::default(),
            div: Default::default(),
            zero64: Constant::new(0u64.to_bits()),
            zero36: Constant::new(0u64.to_bits()),
            one36: Constant::new(1u64.to_bits()),
            zero3: Constant::new(0u64.to_bits()),
            one3: Constant::new(1u64.to_bits()),
            pre_products: Constant::new(2u64.to_bits()),
            pre_sw0: Constant::new(3u64.to_bits()),
            pre_sw1: Constant::new(4u64.to_bits()),
            pre_sum0: Constant::new(5u64.to_bits()),
            pre_last: Constant::new(7u64.to_bits()),
            one10: Constant::new(1u64.to_bits()),
            skip10: Constant::new(u64::from(WALK_SKIP).to_bits()),
            skip_reach11: Constant::new(u64::from(WALK_SKIP - 1).to_bits()),
        }
    }
}

impl Logic for Traversal {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self, clock, prep, pre, l_d, l_xa0, l_ya0, l_dx0, l_dy0, l_bias0, l_w0, l_xa1, l_ya1,
            l_dx1, l_dy1, l_bias1, l_w1, l_xa2, l_ya2, l_dx2, l_dy2, l_bias2, l_w2, l_ilo, l_ihi,
            l_jlo, l_jhi, i, j, w_ilo, w_ihi, w_jhi, w_active, w_d, w_dx0, w_dy0, w_bias0, w_dx1,
            w_dy1, w_bias1, w_dx2, w_dy2, w_bias2, a0, b0, row0, a1, b1, row1, a2, b2, row2, ds,
            dsy, p_s00, w_ds, w_dsy, s, s_row, p_end0, w_end0, p_end1, w_end1, p_end2, w_end2
        );
        clock!(
            self, clock, mx0, my0, mwdy0, mwdx0, mx1, my1, mwdy1, mwdx1, mx2, my2, mwdy2, mwdx2,
            sw, div
        );
        self.ready.next = self.prep.q.val() == PrepState::Idle;
        self.idle.next = (self.prep.q.val() == PrepState::Idle) & !self.w_active.q.val();
        // the multipliers see the last column once, one clock after the first
        if self.pre.q.val() == self.one3.val() {
            self.ox_col.next = self.l_ihi.q.val();
        } else {
            self.ox_col.next = self.l_ilo.q.val();
        }
        // edge 0: offsets of the box's first pixel centre, the products
        self.xa18_0.a.next = self.l_xa0.q.val();
        self.ya18_0.a.next = self.l_ya0.q.val();
        self.ox0.next = (bit_cast::<18, 10>(self.ox_col.val()) << 4) - self.xa18_0.y.val();
        self.oy0.next = (bit_cast::<18, 10>(self.l_jlo.q.val()) << 4) - self.ya18_0.y.val();
        self.mx0.a.next = self.ox0.val();
        self.mx0.b.next = self.l_dy0.q.val();
        self.my0.a.next = self.oy0.val();
        self.my0.b.next = self.l_dx0.q.val();
        self.mwdy0.a.next = self.l_dy0.q.val();
        self.mwdy0.b.next = bit_cast::<26, 25>(self.l_w0.q.val());
        self.mwdx0.a.next = self.l_dx0.q.val();
        self.mwdx0.b.next = bit_cast::<26, 25>(self.l_w0.q.val());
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
        if self.l_bias0.q.val() {
            self.lbias36_0.next = self.one36.val();
        } else {
            self.lbias36_0.next = self.zero36.val();
        }
        self.sx3_0.next = self.sx0.val() + (self.sx0.val() << 1);
        self.t1_0.next = self.t0.val() + self.sx0.val();
        self.t3_0.next = self.t0.val() + self.sx3_0.val();
        // edge 1: offsets of the box's first pixel centre, the products
        self.xa18_1.a.next = self.l_xa1.q.val();
        self.ya18_1.a.next = self.l_ya1.q.val();
        self.ox1.next = (bit_cast::<18, 10>(self.ox_col.val()) << 4) - self.xa18_1.y.val();
        self.oy1.next = (bit_cast::<18, 10>(self.l_jlo.q.val()) << 4) - self.ya18_1.y.val();
        self.mx1.a.next = self.ox1.val();
        self.mx1.b.next = self.l_dy1.q.val();
        self.my1.a.next = self.oy1.val();
        self.my1.b.next = self.l_dx1.q.val();
        self.mwdy1.a.next = self.l_dy1.q.val();
        self.mwdy1.b.next = bit_cast::<26, 25>(self.l_w1.q.val());
        self.mwdx1.a.next = self.l_dx1.q.val();
        self.mwdx1.b.next = bit_cast::<26, 25>(self.l_w1.q.val());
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
        if self.l_bias1.q.val() {
            self.lbias36_1.next = self.one36.val();
        } else {
            self.lbias36_1.next = self.zero36.val();
        }
        self.sx3_1.next = self.sx1.val() + (self.sx1.val() << 1);
        self.t1_1.next = self.t1.val() + self.sx1.val();
        self.t3_1.next = self.t1.val() + self.sx3_1.val();
        // edge 2: offsets of the box's first pixel centre, the products
        self.xa18_2.a.next = self.l_xa2.q.val();
        self.ya18_2.a.next = self.l_ya2.q.val();
        self.ox2.next = (bit_cast::<18, 10>(self.ox_col.val()) << 4) - self.xa18_2.y.val();
        self.oy2.next = (bit_cast::<18, 10>(self.l_jlo.q.val()) << 4) - self.ya18_2.y.val();
        self.mx2.a.next = self.ox2.val();
        self.mx2.b.next = self.l_dy2.q.val();
        self.my2.a.next = self.oy2.val();
        self.my2.b.next = self.l_dx2.q.val();
        self.mwdy2.a.next = self.l_dy2.q.val();
        self.mwdy2.b.next = bit_cast::<26, 25>(self.l_w2.q.val());
        self.mwdx2.a.next = self.l_dx2.q.val();
        self.mwdx2.b.next = bit_cast::<26, 25>(self.l_w2.q.val());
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
        if self.l_bias2.q.val() {
            self.lbias36_2.next = self.one36.val();
        } else {
            self.lbias36_2.next = self.zero36.val();
        }
        self.sx3_2.next = self.sx2.val() + (self.sx2.val() << 1);
        self.t1_2.next = self.t2.val() + self.sx2.val();
        self.t3_2.next = self.t2.val() + self.sx3_2.val();
        // the three a_k w_k share one multiplier: issued at pre 3, 4, 5, summed at 5, 6, 7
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
        // the walker is free now or after this clock's pixel
        self.handoff.next = (self.prep.q.val() == PrepState::Ready)
            & (!self.w_active.q.val() | self.last_pixel.val());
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
        // precompute stage
        match self.prep.q.val() {
            PrepState::Idle => {
                if self.start.val() {
                    self.l_d.d.next = self.d.val();
                    self.l_xa0.d.next = self.e0_xa.val();
                    self.l_ya0.d.next = self.e0_ya.val();
                    self.l_dx0.d.next = self.e0_dx.val();
                    self.l_dy0.d.next = self.e0_dy.val();
                    self.l_bias0.d.next = self.e0_bias.val();
                    self.l_xa1.d.next = self.e1_xa.val();
                    self.l_ya1.d.next = self.e1_ya.val();
                    self.l_dx1.d.next = self.e1_dx.val();
                    self.l_dy1.d.next = self.e1_dy.val();
                    self.l_bias1.d.next = self.e1_bias.val();
                    self.l_xa2.d.next = self.e2_xa.val();
                    self.l_ya2.d.next = self.e2_ya.val();
                    self.l_dx2.d.next = self.e2_dx.val();
                    self.l_dy2.d.next = self.e2_dy.val();
                    self.l_bias2.d.next = self.e2_bias.val();
                    self.l_w0.d.next = self.wa.val();
                    self.l_w1.d.next = self.wb.val();
                    self.l_w2.d.next = self.wc.val();
                    self.l_ilo.d.next = self.i_lo.val();
                    self.l_ihi.d.next = self.i_hi.val();
                    self.l_jlo.d.next = self.j_lo.val();
                    self.l_jhi.d.next = self.j_hi.val();
                    self.pre.d.next = self.zero3.val();
                    self.prep.d.next = PrepState::Pre;
                }
            }
            PrepState::Pre => {
                self.pre.d.next = self.pre.q.val() + self.one3.val();
                if self.pre.q.val() == self.pre_products.val() {
                    // the first products are in: edge values at the first pixel, S's steps
                    self.a0.d.next = self.mx36_0.y.val() - self.my36_0.y.val();
                    self.a1.d.next = self.mx36_1.y.val() - self.my36_1.y.val();
                    self.a2.d.next = self.mx36_2.y.val() - self.my36_2.y.val();
                    self.ds.d.next =
                        (self.wdy64_0.y.val() + self.wdy64_1.y.val() + self.wdy64_2.y.val()) << 4;
                    self.dsy.d.next = self.zero64.val()
                        - ((self.wdx64_0.y.val() + self.wdx64_1.y.val() + self.wdx64_2.y.val())
                            << 4);
                }
                // the last column's products (issued at pre 1): biased edge values at the row end
                if self.pre.q.val() == self.pre_sw0.val() {
                    self.p_end0.d.next =
                        self.mx36_0.y.val() - self.my36_0.y.val() - self.lbias36_0.val();
                    self.p_end1.d.next =
                        self.mx36_1.y.val() - self.my36_1.y.val() - self.lbias36_1.val();
                    self.p_end2.d.next =
                        self.mx36_2.y.val() - self.my36_2.y.val() - self.lbias36_2.val();
                }
                // S at the first pixel, accumulated as the shared products come in
                if self.pre.q.val() == self.pre_sum0.val() {
                    self.p_s00.d.next = self.sw64.y.val();
                } else if self.pre.q.val() > self.pre_sum0.val() {
                    self.p_s00.d.next = self.p_s00.q.val() + self.sw64.y.val();
                }
                if self.pre.q.val() == self.pre_last.val() {
                    self.prep.d.next = PrepState::Ready;
                }
            }
            PrepState::Ready => {
                if self.handoff.val() {
                    self.prep.d.next = PrepState::Idle;
                }
            }
        }
        // the walker: advance, or finish, or take the precomputed triangle
        if self.w_active.q.val() {
            if self.row_end.val() {
                // next row: back to the box's first column
                self.i.d.next = self.w_ilo.q.val();
                self.j.d.next = self.j.q.val() + self.one10.val();
                self.s_row.d.next = self.s_row.q.val() + self.w_dsy.q.val();
                self.s.d.next = self.s_row.q.val() + self.w_dsy.q.val();
                self.row0.d.next = self.row0.q.val() + self.sy0.val();
                self.b0.d.next = self.row0.q.val() + self.sy0.val();
                self.row1.d.next = self.row1.q.val() + self.sy1.val();
                self.b1.d.next = self.row1.q.val() + self.sy1.val();
                self.row2.d.next = self.row2.q.val() + self.sy2.val();
                self.b2.d.next = self.row2.q.val() + self.sy2.val();
                self.w_end0.d.next = self.w_end0.q.val() + self.sy0.val();
                self.w_end1.d.next = self.w_end1.q.val() + self.sy1.val();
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
            self.i.d.next = self.l_ilo.q.val();
            self.j.d.next = self.l_jlo.q.val();
            self.w_ilo.d.next = self.l_ilo.q.val();
            self.w_ihi.d.next = self.l_ihi.q.val();
            self.w_jhi.d.next = self.l_jhi.q.val();
            self.w_d.d.next = self.l_d.q.val();
            self.w_ds.d.next = self.ds.q.val();
            self.w_dsy.d.next = self.dsy.q.val();
            self.s.d.next = self.p_s00.q.val();
            self.s_row.d.next = self.p_s00.q.val();
            self.b0.d.next = self.a0.q.val();
            self.row0.d.next = self.a0.q.val();
            self.w_end0.d.next = self.p_end0.q.val();
            self.w_dx0.d.next = self.l_dx0.q.val();
            self.w_dy0.d.next = self.l_dy0.q.val();
            self.w_bias0.d.next = self.l_bias0.q.val();
            self.b1.d.next = self.a1.q.val();
            self.row1.d.next = self.a1.q.val();
            self.w_end1.d.next = self.p_end1.q.val();
            self.w_dx1.d.next = self.l_dx1.q.val();
            self.w_dy1.d.next = self.l_dy1.q.val();
            self.w_bias1.d.next = self.l_bias1.q.val();
            self.b2.d.next = self.a2.q.val();
            self.row2.d.next = self.a2.q.val();
            self.w_end2.d.next = self.p_end2.q.val();
            self.w_dx2.d.next = self.l_dx2.q.val();
            self.w_dy2.d.next = self.l_dy2.q.val();
            self.w_bias2.d.next = self.l_bias2.q.val();
        }
    }
}
