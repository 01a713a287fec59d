//! The traversal's walker: the box of one precomputed triangle row by row, one step per clock,
//! exactly the walk of `grip_model::raster::TriangleSetup::walk_clocks` (see `traversal.rs`).
//!
//! Built so that no path holds an edge value's adder, the walk's decision and the hundreds of
//! register inputs that decision selects (`docs/timing.md`):
//! - **Stage**: the next triangle moves from its precompute slot into the walker's stage
//!   (`take`) as soon as the stage is free or handed off this clock, and is turned into the
//!   walker's terms there ([`EdgeStart`]: biased edge values at the first pixel, one and three
//!   pixels on, at the row's last pixel, and the steps). The move costs a clock only when the
//!   walker waits for the slot.
//! - **Edges** ([`EdgeWalk`]): every value whose sign a decision reads is a register: the edge
//!   value at this pixel `t`, one pixel on `t1`, three on `t3`, at the row's last pixel `w`, and
//!   the same at the row's first pixel; each step adds its increment to all of them.
//! - **Decisions one clock ahead**: each clock forms the flags of every state the next clock
//!   can be in (a step, a skip, the next row, the staged triangle) from the adders' outputs,
//!   selects the one this clock's decision leads to and registers the next decision, in
//!   [`KeptCopies`] so that each copy drives one group of registers.

use super::DEPTH_SUM_BITS;
use crate::blocks::depth_divider::S_BITS;
use crate::prim::kept_copies::KeptCopies;
use crate::prim::kept_word::KeptWord;
use crate::prim::sext::Sext;
use grip_model::fixed::{AREA_BITS, EDGE_DELTA_BITS, EDGE_VALUE_BITS, FRAME_SIDE_BITS, PIXEL_BITS};
use grip_model::raster::WALK_SKIP;
use rust_hdl::prelude::*;

// a skip multiplies the steps by WALK_SKIP as a shift by 2, and its flags look WALK_SKIP - 1
// pixels on (`t3`)
const _: () = assert!(WALK_SKIP == 4);

/// One edge's start terms of a staged triangle, from its precomputed values: `t = a - bias`,
/// `t1 = t + sx`, `t3 = t + 3 sx`, `w = last_col - bias` (the edge value at the box's first pixel
/// and at its row's last, biased), the per-pixel step `sx = 16 dy` and the per-row step
/// `sy = -16 dx`, registered while `load`.
#[derive(LogicBlock)]
pub struct EdgeStart {
    pub clock: Signal<In, Clock>,
    pub load: Signal<In, Bit>,
    pub a: Signal<In, Bits<EDGE_VALUE_BITS>>,
    /// The edge value at the box's last column (`end` is a Verilog keyword).
    pub last_col: Signal<In, Bits<EDGE_VALUE_BITS>>,
    pub dx: Signal<In, Bits<EDGE_DELTA_BITS>>,
    pub dy: Signal<In, Bits<EDGE_DELTA_BITS>>,
    pub bias: Signal<In, Bit>,
    pub t: Signal<Out, Bits<EDGE_VALUE_BITS>>,
    pub t1: Signal<Out, Bits<EDGE_VALUE_BITS>>,
    pub t3: Signal<Out, Bits<EDGE_VALUE_BITS>>,
    pub w: Signal<Out, Bits<EDGE_VALUE_BITS>>,
    pub sx: Signal<Out, Bits<EDGE_VALUE_BITS>>,
    pub sy: Signal<Out, Bits<EDGE_VALUE_BITS>>,
    r_t: DFF<Bits<EDGE_VALUE_BITS>>,
    r_t1: DFF<Bits<EDGE_VALUE_BITS>>,
    r_t3: DFF<Bits<EDGE_VALUE_BITS>>,
    r_w: DFF<Bits<EDGE_VALUE_BITS>>,
    r_sx: DFF<Bits<EDGE_VALUE_BITS>>,
    r_sy: DFF<Bits<EDGE_VALUE_BITS>>,
    dx36: Sext<EDGE_DELTA_BITS, EDGE_VALUE_BITS>,
    dy36: Sext<EDGE_DELTA_BITS, EDGE_VALUE_BITS>,
    bias36: Signal<Local, Bits<EDGE_VALUE_BITS>>,
    step: Signal<Local, Bits<EDGE_VALUE_BITS>>,
    step3: Signal<Local, Bits<EDGE_VALUE_BITS>>,
    ta: Signal<Local, Bits<EDGE_VALUE_BITS>>,
    zero36: Constant<Bits<EDGE_VALUE_BITS>>,
    one36: Constant<Bits<EDGE_VALUE_BITS>>,
}

impl Default for EdgeStart {
    fn default() -> Self {
        EdgeStart {
            clock: Default::default(),
            load: Default::default(),
            a: Default::default(),
            last_col: Default::default(),
            dx: Default::default(),
            dy: Default::default(),
            bias: Default::default(),
            t: Default::default(),
            t1: Default::default(),
            t3: Default::default(),
            w: Default::default(),
            sx: Default::default(),
            sy: Default::default(),
            r_t: Default::default(),
            r_t1: Default::default(),
            r_t3: Default::default(),
            r_w: Default::default(),
            r_sx: Default::default(),
            r_sy: Default::default(),
            dx36: Default::default(),
            dy36: Default::default(),
            bias36: Default::default(),
            step: Default::default(),
            step3: Default::default(),
            ta: Default::default(),
            zero36: Constant::new(0u64.to_bits()),
            one36: Constant::new(1u64.to_bits()),
        }
    }
}

impl Logic for EdgeStart {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clock, r_t, r_t1, r_t3, r_w, r_sx, r_sy);
        self.dx36.a.next = self.dx.val();
        self.dy36.a.next = self.dy.val();
        if self.bias.val() {
            self.bias36.next = self.one36.val();
        } else {
            self.bias36.next = self.zero36.val();
        }
        self.step.next = self.dy36.y.val() << 4;
        self.step3.next = self.step.val() + (self.step.val() << 1);
        self.ta.next = self.a.val() - self.bias36.val();
        if self.load.val() {
            self.r_t.d.next = self.ta.val();
            self.r_t1.d.next = self.ta.val() + self.step.val();
            self.r_t3.d.next = self.ta.val() + self.step3.val();
            self.r_w.d.next = self.last_col.val() - self.bias36.val();
            self.r_sx.d.next = self.step.val();
            self.r_sy.d.next = self.zero36.val() - (self.dx36.y.val() << 4);
        }
        self.t.next = self.r_t.q.val();
        self.t1.next = self.r_t1.q.val();
        self.t3.next = self.r_t3.q.val();
        self.w.next = self.r_w.q.val();
        self.sx.next = self.r_sx.q.val();
        self.sy.next = self.r_sy.q.val();
    }
}

/// One edge of the walk: its terms at this pixel and at this row's first, stepped as the
/// decisions say (one copy of each decision per group of registers), and the signs of the
/// terms of every state the next clock can be in.
#[derive(LogicBlock, Default)]
pub struct EdgeWalk {
    pub clock: Signal<In, Clock>,
    /// This clock's decision, in copies for the pixel terms (`_t`), the row terms (`_r`) and
    /// the row's last pixel with the steps (`_w`): take the staged triangle's terms (`hand`), go
    /// to the next row, skip four pixels, else step one.
    pub go_hand_t: Signal<In, Bit>,
    pub go_hand_r: Signal<In, Bit>,
    pub go_hand_w: Signal<In, Bit>,
    pub go_row_t: Signal<In, Bit>,
    pub go_row_r: Signal<In, Bit>,
    pub go_row_w: Signal<In, Bit>,
    pub go_skip: Signal<In, Bit>,
    /// The staged triangle's terms ([`EdgeStart`]).
    pub n_t: Signal<In, Bits<EDGE_VALUE_BITS>>,
    pub n_t1: Signal<In, Bits<EDGE_VALUE_BITS>>,
    pub n_t3: Signal<In, Bits<EDGE_VALUE_BITS>>,
    pub n_w: Signal<In, Bits<EDGE_VALUE_BITS>>,
    pub n_sx: Signal<In, Bits<EDGE_VALUE_BITS>>,
    pub n_sy: Signal<In, Bits<EDGE_VALUE_BITS>>,
    /// Negative: the row's last pixel's term now (a step or a skip leaves it as it is), the
    /// terms after a step, after a skip, at the next row's first pixel.
    pub neg_w: Signal<Out, Bit>,
    pub step_neg_t: Signal<Out, Bit>,
    pub step_neg_t1: Signal<Out, Bit>,
    pub step_neg_t3: Signal<Out, Bit>,
    pub skip_neg_t: Signal<Out, Bit>,
    pub skip_neg_t1: Signal<Out, Bit>,
    pub skip_neg_t3: Signal<Out, Bit>,
    pub row_neg_t: Signal<Out, Bit>,
    pub row_neg_t1: Signal<Out, Bit>,
    pub row_neg_t3: Signal<Out, Bit>,
    pub row_neg_w: Signal<Out, Bit>,
    t: DFF<Bits<EDGE_VALUE_BITS>>,
    t1: DFF<Bits<EDGE_VALUE_BITS>>,
    t3: DFF<Bits<EDGE_VALUE_BITS>>,
    r: DFF<Bits<EDGE_VALUE_BITS>>,
    r1: DFF<Bits<EDGE_VALUE_BITS>>,
    r3: DFF<Bits<EDGE_VALUE_BITS>>,
    w: DFF<Bits<EDGE_VALUE_BITS>>,
    /// The steps, kept word by word: bits 20..35 of each are copies of one sign, which
    /// synthesis would merge into one flip-flop driving every adder's top 16 bits.
    sx: KeptWord<36>,
    sy: KeptWord<36>,
    sx4: Signal<Local, Bits<EDGE_VALUE_BITS>>,
    step_t: Signal<Local, Bits<EDGE_VALUE_BITS>>,
    step_t1: Signal<Local, Bits<EDGE_VALUE_BITS>>,
    step_t3: Signal<Local, Bits<EDGE_VALUE_BITS>>,
    skip_t1: Signal<Local, Bits<EDGE_VALUE_BITS>>,
    skip_t3: Signal<Local, Bits<EDGE_VALUE_BITS>>,
    row_t: Signal<Local, Bits<EDGE_VALUE_BITS>>,
    row_t1: Signal<Local, Bits<EDGE_VALUE_BITS>>,
    row_t3: Signal<Local, Bits<EDGE_VALUE_BITS>>,
    row_w: Signal<Local, Bits<EDGE_VALUE_BITS>>,
}

impl Logic for EdgeWalk {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clock, t, t1, t3, r, r1, r3, w);
        clock!(self, clock, sx, sy);
        self.sx.d.next = self.sx.q.val();
        self.sy.d.next = self.sy.q.val();
        self.sx4.next = self.sx.q.val() << 2;
        self.step_t.next = self.t.q.val() + self.sx.q.val();
        self.step_t1.next = self.t1.q.val() + self.sx.q.val();
        self.step_t3.next = self.t3.q.val() + self.sx.q.val();
        self.skip_t1.next = self.t1.q.val() + self.sx4.val();
        self.skip_t3.next = self.t3.q.val() + self.sx4.val();
        self.row_t.next = self.r.q.val() + self.sy.q.val();
        self.row_t1.next = self.r1.q.val() + self.sy.q.val();
        self.row_t3.next = self.r3.q.val() + self.sy.q.val();
        self.row_w.next = self.w.q.val() + self.sy.q.val();
        self.neg_w.next = self.w.q.val().get_bit(35);
        self.step_neg_t.next = self.step_t.val().get_bit(35);
        self.step_neg_t1.next = self.step_t1.val().get_bit(35);
        self.step_neg_t3.next = self.step_t3.val().get_bit(35);
        // four pixels on is three on after a step (`t3 = t + 3 sx` always): one adder less
        self.skip_neg_t.next = self.step_t3.val().get_bit(35);
        self.skip_neg_t1.next = self.skip_t1.val().get_bit(35);
        self.skip_neg_t3.next = self.skip_t3.val().get_bit(35);
        self.row_neg_t.next = self.row_t.val().get_bit(35);
        self.row_neg_t1.next = self.row_t1.val().get_bit(35);
        self.row_neg_t3.next = self.row_t3.val().get_bit(35);
        self.row_neg_w.next = self.row_w.val().get_bit(35);
        // the pixel terms
        if self.go_hand_t.val() {
            self.t.d.next = self.n_t.val();
            self.t1.d.next = self.n_t1.val();
            self.t3.d.next = self.n_t3.val();
        } else if self.go_row_t.val() {
            self.t.d.next = self.row_t.val();
            self.t1.d.next = self.row_t1.val();
            self.t3.d.next = self.row_t3.val();
        } else if self.go_skip.val() {
            self.t.d.next = self.step_t3.val();
            self.t1.d.next = self.skip_t1.val();
            self.t3.d.next = self.skip_t3.val();
        } else {
            // a step, or no triangle (whose terms nothing reads): no enable on these registers
            self.t.d.next = self.step_t.val();
            self.t1.d.next = self.step_t1.val();
            self.t3.d.next = self.step_t3.val();
        }
        // the row's first pixel
        if self.go_hand_r.val() {
            self.r.d.next = self.n_t.val();
            self.r1.d.next = self.n_t1.val();
            self.r3.d.next = self.n_t3.val();
        } else if self.go_row_r.val() {
            self.r.d.next = self.row_t.val();
            self.r1.d.next = self.row_t1.val();
            self.r3.d.next = self.row_t3.val();
        }
        // the row's last pixel and the steps
        if self.go_hand_w.val() {
            self.w.d.next = self.n_w.val();
            self.sx.d.next = self.n_sx.val();
            self.sy.d.next = self.n_sy.val();
        } else if self.go_row_w.val() {
            self.w.d.next = self.row_w.val();
        }
    }
}

/// The walk's flags at one state, from the signs of its edges' terms and where the pixel lies
/// in its box (`traversal.rs` gives the rules): combinational.
#[derive(LogicBlock, Default)]
pub struct WalkFlags {
    /// Per edge: negative at this pixel, one on, three on, at the row's last pixel.
    pub e0_t: Signal<In, Bit>,
    pub e0_t1: Signal<In, Bit>,
    pub e0_t3: Signal<In, Bit>,
    pub e0_w: Signal<In, Bit>,
    pub e1_t: Signal<In, Bit>,
    pub e1_t1: Signal<In, Bit>,
    pub e1_t3: Signal<In, Bit>,
    pub e1_w: Signal<In, Bit>,
    pub e2_t: Signal<In, Bit>,
    pub e2_t1: Signal<In, Bit>,
    pub e2_t3: Signal<In, Bit>,
    pub e2_w: Signal<In, Bit>,
    /// The pixel is its row's last; the three after it lie in the row; its row is the box's last.
    pub i_last: Signal<In, Bit>,
    pub i_fits: Signal<In, Bit>,
    pub j_last: Signal<In, Bit>,
    /// Every edge value is >= 0: the pixel is covered.
    pub covered: Signal<Out, Bit>,
    /// Every pixel from this one to the row's end is outside (one edge negative at both).
    pub rest_out: Signal<Out, Bit>,
    /// The next four pixels lie in the row and are all outside.
    pub seg_out: Signal<Out, Bit>,
    /// This clock ends the row: skipped to its end, or its last inside pixel visited.
    pub row_end: Signal<Out, Bit>,
    /// ... and the row is the box's last: the triangle's last step.
    pub last: Signal<Out, Bit>,
    exit_after: Signal<Local, Bit>,
}

impl Logic for WalkFlags {
    #[hdl_gen]
    fn update(&mut self) {
        self.covered.next = !(self.e0_t.val() | self.e1_t.val() | self.e2_t.val());
        self.rest_out.next = (self.e0_t.val() & self.e0_w.val())
            | (self.e1_t.val() & self.e1_w.val())
            | (self.e2_t.val() & self.e2_w.val());
        self.seg_out.next = self.i_fits.val()
            & ((self.e0_t.val() & self.e0_t3.val())
                | (self.e1_t.val() & self.e1_t3.val())
                | (self.e2_t.val() & self.e2_t3.val()));
        // every pixel after this one to the row's end is outside
        self.exit_after.next = (self.e0_t1.val() & self.e0_w.val())
            | (self.e1_t1.val() & self.e1_w.val())
            | (self.e2_t1.val() & self.e2_w.val());
        self.row_end.next = self.rest_out.val()
            | (!self.seg_out.val() & (self.i_last.val() | self.exit_after.val()));
        self.last.next = self.row_end.val() & self.j_last.val();
    }
}

#[derive(LogicBlock)]
pub struct Walker {
    pub clock: Signal<In, Clock>,
    /// Synchronous reset (active high): the stage empties and the walk stops.
    pub reset: Signal<In, Bit>,
    /// The slot whose turn it is holds a precomputed triangle; its values (`PrecomputeSlot`).
    pub next_done: Signal<In, Bit>,
    pub next_d: Signal<In, Bits<AREA_BITS>>,
    pub next_ds: Signal<In, Bits<DEPTH_SUM_BITS>>,
    pub next_dsy: Signal<In, Bits<DEPTH_SUM_BITS>>,
    pub next_s00: Signal<In, Bits<DEPTH_SUM_BITS>>,
    pub next_ilo: Signal<In, Bits<PIXEL_BITS>>,
    pub next_ihi: Signal<In, Bits<PIXEL_BITS>>,
    pub next_jlo: Signal<In, Bits<PIXEL_BITS>>,
    pub next_jhi: Signal<In, Bits<PIXEL_BITS>>,
    pub next_a0: Signal<In, Bits<EDGE_VALUE_BITS>>,
    pub next_end0: Signal<In, Bits<EDGE_VALUE_BITS>>,
    pub next_dx0: Signal<In, Bits<EDGE_DELTA_BITS>>,
    pub next_dy0: Signal<In, Bits<EDGE_DELTA_BITS>>,
    pub next_bias0: Signal<In, Bit>,
    pub next_a1: Signal<In, Bits<EDGE_VALUE_BITS>>,
    pub next_end1: Signal<In, Bits<EDGE_VALUE_BITS>>,
    pub next_dx1: Signal<In, Bits<EDGE_DELTA_BITS>>,
    pub next_dy1: Signal<In, Bits<EDGE_DELTA_BITS>>,
    pub next_bias1: Signal<In, Bit>,
    pub next_a2: Signal<In, Bits<EDGE_VALUE_BITS>>,
    pub next_end2: Signal<In, Bits<EDGE_VALUE_BITS>>,
    pub next_dx2: Signal<In, Bits<EDGE_DELTA_BITS>>,
    pub next_dy2: Signal<In, Bits<EDGE_DELTA_BITS>>,
    pub next_bias2: Signal<In, Bit>,
    /// This clock the triangle moves into the stage: the slot is free from the next.
    pub take: Signal<Out, Bit>,
    /// Nothing staged, nothing walked.
    pub idle: Signal<Out, Bit>,
    /// A visited pixel inside the triangle: its D, S and pixel (to the depth divider).
    pub visit: Signal<Out, Bit>,
    pub visit_d: Signal<Out, Bits<AREA_BITS>>,
    pub visit_s: Signal<Out, Bits<S_BITS>>,
    pub visit_i: Signal<Out, Bits<PIXEL_BITS>>,
    pub visit_j: Signal<Out, Bits<PIXEL_BITS>>,
    // the stage
    start0: EdgeStart,
    start1: EdgeStart,
    start2: EdgeStart,
    n_full: DFF<Bit>,
    n_d: DFF<Bits<AREA_BITS>>,
    n_ds: DFF<Bits<DEPTH_SUM_BITS>>,
    n_dsy: DFF<Bits<DEPTH_SUM_BITS>>,
    n_s00: DFF<Bits<DEPTH_SUM_BITS>>,
    n_ilo: DFF<Bits<PIXEL_BITS>>,
    n_ihi: DFF<Bits<PIXEL_BITS>>,
    n_jlo: DFF<Bits<PIXEL_BITS>>,
    n_jhi: DFF<Bits<PIXEL_BITS>>,
    n_ilast: DFF<Bit>,
    n_ifits: DFF<Bit>,
    n_jlast: DFF<Bit>,
    stage_free: Signal<Local, Bit>,
    n_load: Signal<Local, Bit>,
    // the walk
    edge0: EdgeWalk,
    edge1: EdgeWalk,
    edge2: EdgeWalk,
    active: DFF<Bit>,
    i: DFF<Bits<PIXEL_BITS>>,
    j: DFF<Bits<PIXEL_BITS>>,
    ilo: DFF<Bits<PIXEL_BITS>>,
    ihi: DFF<Bits<PIXEL_BITS>>,
    jhi: DFF<Bits<PIXEL_BITS>>,
    /// `j` is the box's last row; from the box's first column, the row's last pixel is the
    /// first, the three after the first lie in the row.
    jlast: DFF<Bit>,
    row_ilast: DFF<Bit>,
    row_ifits: DFF<Bit>,
    w_d: DFF<Bits<AREA_BITS>>,
    ds: DFF<Bits<DEPTH_SUM_BITS>>,
    dsy: DFF<Bits<DEPTH_SUM_BITS>>,
    s: DFF<Bits<DEPTH_SUM_BITS>>,
    s_row: DFF<Bits<DEPTH_SUM_BITS>>,
    /// The flags of this clock's state, formed the clock before.
    f_covered: DFF<Bit>,
    f_rest_out: DFF<Bit>,
    f_seg_out: DFF<Bit>,
    f_last: DFF<Bit>,
    /// This clock's decision, formed the clock before: take the staged triangle, next row,
    /// skip (at most one; none is a step, or no triangle). The copies (rust-hdl emits no named index, hence the numbers):
    /// bits 3e, 3e + 1, 3e + 2 drive edge e's pixel terms, row terms and the rest; `go_hand` bit
    /// 9 `i` and `j`, 10 the bounds and D, 11 `s`, 12 `s_row`, 13 S's steps, 14 the flags'
    /// select, 15 the stage's move, 16 its registers' enable; `go_row` bit 9 `i` and `j`, 10 `s`, 11 `s_row`, 12 the flags'
    /// select; `go_skip` bits 0-2 the edges' pixel terms, 3 `i`, 4 `s`, 5 the flags' select.
    /// Bit 35 is the sign of an edge value.
    go_hand: KeptCopies<17>,
    go_row: KeptCopies<13>,
    go_skip: KeptCopies<6>,
    // the flags of the states of the next clock
    after_step: WalkFlags,
    after_skip: WalkFlags,
    after_row: WalkFlags,
    after_hand: WalkFlags,
    i11: Signal<Local, Bits<FRAME_SIDE_BITS>>,
    ihi11: Signal<Local, Bits<FRAME_SIDE_BITS>>,
    j_next_last: Signal<Local, Bit>,
    nx_covered: Signal<Local, Bit>,
    nx_rest_out: Signal<Local, Bit>,
    nx_seg_out: Signal<Local, Bit>,
    nx_row_end: Signal<Local, Bit>,
    nx_last: Signal<Local, Bit>,
    nx_active: Signal<Local, Bit>,
    nx_full: Signal<Local, Bit>,
    nx_hand: Signal<Local, Bit>,
    one10: Constant<Bits<PIXEL_BITS>>,
    four10: Constant<Bits<PIXEL_BITS>>,
    one11: Constant<Bits<FRAME_SIDE_BITS>>,
    three11: Constant<Bits<FRAME_SIDE_BITS>>,
    four11: Constant<Bits<FRAME_SIDE_BITS>>,
    seven11: Constant<Bits<FRAME_SIDE_BITS>>,
}

impl Default for Walker {
    fn default() -> Self {
        Walker {
            clock: Default::default(),
            reset: Default::default(),
            next_done: Default::default(),
            next_d: Default::default(),
            next_ds: Default::default(),
            next_dsy: Default::default(),
            next_s00: Default::default(),
            next_ilo: Default::default(),
            next_ihi: Default::default(),
            next_jlo: Default::default(),
            next_jhi: Default::default(),
            next_a0: Default::default(),
            next_end0: Default::default(),
            next_dx0: Default::default(),
            next_dy0: Default::default(),
            next_bias0: Default::default(),
            next_a1: Default::default(),
            next_end1: Default::default(),
            next_dx1: Default::default(),
            next_dy1: Default::default(),
            next_bias1: Default::default(),
            next_a2: Default::default(),
            next_end2: Default::default(),
            next_dx2: Default::default(),
            next_dy2: Default::default(),
            next_bias2: Default::default(),
            take: Default::default(),
            idle: Default::default(),
            visit: Default::default(),
            visit_d: Default::default(),
            visit_s: Default::default(),
            visit_i: Default::default(),
            visit_j: Default::default(),
            start0: Default::default(),
            start1: Default::default(),
            start2: Default::default(),
            n_full: Default::default(),
            n_d: Default::default(),
            n_ds: Default::default(),
            n_dsy: Default::default(),
            n_s00: Default::default(),
            n_ilo: Default::default(),
            n_ihi: Default::default(),
            n_jlo: Default::default(),
            n_jhi: Default::default(),
            n_ilast: Default::default(),
            n_ifits: Default::default(),
            n_jlast: Default::default(),
            stage_free: Default::default(),
            n_load: Default::default(),
            edge0: Default::default(),
            edge1: Default::default(),
            edge2: Default::default(),
            active: Default::default(),
            i: Default::default(),
            j: Default::default(),
            ilo: Default::default(),
            ihi: Default::default(),
            jhi: Default::default(),
            jlast: Default::default(),
            row_ilast: Default::default(),
            row_ifits: Default::default(),
            w_d: Default::default(),
            ds: Default::default(),
            dsy: Default::default(),
            s: Default::default(),
            s_row: Default::default(),
            f_covered: Default::default(),
            f_rest_out: Default::default(),
            f_seg_out: Default::default(),
            f_last: Default::default(),
            go_hand: Default::default(),
            go_row: Default::default(),
            go_skip: Default::default(),
            after_step: Default::default(),
            after_skip: Default::default(),
            after_row: Default::default(),
            after_hand: Default::default(),
            i11: Default::default(),
            ihi11: Default::default(),
            j_next_last: Default::default(),
            nx_covered: Default::default(),
            nx_rest_out: Default::default(),
            nx_seg_out: Default::default(),
            nx_row_end: Default::default(),
            nx_last: Default::default(),
            nx_active: Default::default(),
            nx_full: Default::default(),
            nx_hand: Default::default(),
            one10: Constant::new(1u64.to_bits()),
            four10: Constant::new(4u64.to_bits()),
            one11: Constant::new(1u64.to_bits()),
            three11: Constant::new(3u64.to_bits()),
            four11: Constant::new(4u64.to_bits()),
            seven11: Constant::new(7u64.to_bits()),
        }
    }
}

impl Logic for Walker {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self, clock, n_full, n_d, n_ds, n_dsy, n_s00, n_ilo, n_ihi, n_jlo, n_jhi, n_ilast,
            n_ifits, n_jlast, active, i, j, ilo, ihi, jhi, jlast, row_ilast, row_ifits, w_d, ds,
            dsy, s, s_row, f_covered, f_rest_out, f_seg_out, f_last
        );
        clock!(self, clock, start0, start1, start2, edge0, edge1, edge2, go_hand, go_row, go_skip);
        // the stage: the slot's triangle moves in when the stage is free or handed off now. The
        // stage's registers load whenever it is free, done or not (what a free stage holds is
        // never read), so that their enable comes from two registers, not from the slots
        self.stage_free.next = !self.n_full.q.val() | self.go_hand.q.val().get_bit(16);
        // (its own copy of the hand-off: the stage's enable is a large net)
        self.n_load.next = !self.reset.val()
            & self.next_done.val()
            & (!self.n_full.q.val() | self.go_hand.q.val().get_bit(15));
        self.take.next = self.n_load.val();
        self.start0.load.next = self.stage_free.val();
        self.start0.a.next = self.next_a0.val();
        self.start0.last_col.next = self.next_end0.val();
        self.start0.dx.next = self.next_dx0.val();
        self.start0.dy.next = self.next_dy0.val();
        self.start0.bias.next = self.next_bias0.val();
        self.start1.load.next = self.stage_free.val();
        self.start1.a.next = self.next_a1.val();
        self.start1.last_col.next = self.next_end1.val();
        self.start1.dx.next = self.next_dx1.val();
        self.start1.dy.next = self.next_dy1.val();
        self.start1.bias.next = self.next_bias1.val();
        self.start2.load.next = self.stage_free.val();
        self.start2.a.next = self.next_a2.val();
        self.start2.last_col.next = self.next_end2.val();
        self.start2.dx.next = self.next_dx2.val();
        self.start2.dy.next = self.next_dy2.val();
        self.start2.bias.next = self.next_bias2.val();
        if self.stage_free.val() {
            self.n_d.d.next = self.next_d.val();
            self.n_ds.d.next = self.next_ds.val();
            self.n_dsy.d.next = self.next_dsy.val();
            self.n_s00.d.next = self.next_s00.val();
            self.n_ilo.d.next = self.next_ilo.val();
            self.n_ihi.d.next = self.next_ihi.val();
            self.n_jlo.d.next = self.next_jlo.val();
            self.n_jhi.d.next = self.next_jhi.val();
            self.n_ilast.d.next = self.next_ilo.val() == self.next_ihi.val();
            self.n_ifits.d.next = (bit_cast::<FRAME_SIDE_BITS, PIXEL_BITS>(self.next_ilo.val())
                + self.three11.val())
                <= bit_cast::<FRAME_SIDE_BITS, PIXEL_BITS>(self.next_ihi.val());
            self.n_jlast.d.next = self.next_jlo.val() == self.next_jhi.val();
        }
        // the edges, each group of registers on its own copy of the decisions
        self.edge0.go_hand_t.next = self.go_hand.q.val().get_bit(0);
        self.edge0.go_hand_r.next = self.go_hand.q.val().get_bit(1);
        self.edge0.go_hand_w.next = self.go_hand.q.val().get_bit(2);
        self.edge0.go_row_t.next = self.go_row.q.val().get_bit(0);
        self.edge0.go_row_r.next = self.go_row.q.val().get_bit(1);
        self.edge0.go_row_w.next = self.go_row.q.val().get_bit(2);
        self.edge0.go_skip.next = self.go_skip.q.val().get_bit(0);
        self.edge0.n_t.next = self.start0.t.val();
        self.edge0.n_t1.next = self.start0.t1.val();
        self.edge0.n_t3.next = self.start0.t3.val();
        self.edge0.n_w.next = self.start0.w.val();
        self.edge0.n_sx.next = self.start0.sx.val();
        self.edge0.n_sy.next = self.start0.sy.val();
        self.edge1.go_hand_t.next = self.go_hand.q.val().get_bit(3);
        self.edge1.go_hand_r.next = self.go_hand.q.val().get_bit(4);
        self.edge1.go_hand_w.next = self.go_hand.q.val().get_bit(5);
        self.edge1.go_row_t.next = self.go_row.q.val().get_bit(3);
        self.edge1.go_row_r.next = self.go_row.q.val().get_bit(4);
        self.edge1.go_row_w.next = self.go_row.q.val().get_bit(5);
        self.edge1.go_skip.next = self.go_skip.q.val().get_bit(1);
        self.edge1.n_t.next = self.start1.t.val();
        self.edge1.n_t1.next = self.start1.t1.val();
        self.edge1.n_t3.next = self.start1.t3.val();
        self.edge1.n_w.next = self.start1.w.val();
        self.edge1.n_sx.next = self.start1.sx.val();
        self.edge1.n_sy.next = self.start1.sy.val();
        self.edge2.go_hand_t.next = self.go_hand.q.val().get_bit(6);
        self.edge2.go_hand_r.next = self.go_hand.q.val().get_bit(7);
        self.edge2.go_hand_w.next = self.go_hand.q.val().get_bit(8);
        self.edge2.go_row_t.next = self.go_row.q.val().get_bit(6);
        self.edge2.go_row_r.next = self.go_row.q.val().get_bit(7);
        self.edge2.go_row_w.next = self.go_row.q.val().get_bit(8);
        self.edge2.go_skip.next = self.go_skip.q.val().get_bit(2);
        self.edge2.n_t.next = self.start2.t.val();
        self.edge2.n_t1.next = self.start2.t1.val();
        self.edge2.n_t3.next = self.start2.t3.val();
        self.edge2.n_w.next = self.start2.w.val();
        self.edge2.n_sx.next = self.start2.sx.val();
        self.edge2.n_sy.next = self.start2.sy.val();
        // the flags after a step, a skip, at the next row's first pixel and at the staged
        // triangle's first pixel
        self.i11.next = bit_cast::<FRAME_SIDE_BITS, PIXEL_BITS>(self.i.q.val());
        self.ihi11.next = bit_cast::<FRAME_SIDE_BITS, PIXEL_BITS>(self.ihi.q.val());
        self.j_next_last.next = (bit_cast::<FRAME_SIDE_BITS, PIXEL_BITS>(self.j.q.val())
            + self.one11.val())
            == bit_cast::<FRAME_SIDE_BITS, PIXEL_BITS>(self.jhi.q.val());
        self.after_step.e0_t.next = self.edge0.step_neg_t.val();
        self.after_step.e0_t1.next = self.edge0.step_neg_t1.val();
        self.after_step.e0_t3.next = self.edge0.step_neg_t3.val();
        self.after_step.e0_w.next = self.edge0.neg_w.val();
        self.after_skip.e0_t.next = self.edge0.skip_neg_t.val();
        self.after_skip.e0_t1.next = self.edge0.skip_neg_t1.val();
        self.after_skip.e0_t3.next = self.edge0.skip_neg_t3.val();
        self.after_skip.e0_w.next = self.edge0.neg_w.val();
        self.after_row.e0_t.next = self.edge0.row_neg_t.val();
        self.after_row.e0_t1.next = self.edge0.row_neg_t1.val();
        self.after_row.e0_t3.next = self.edge0.row_neg_t3.val();
        self.after_row.e0_w.next = self.edge0.row_neg_w.val();
        self.after_hand.e0_t.next = self.start0.t.val().get_bit(35);
        self.after_hand.e0_t1.next = self.start0.t1.val().get_bit(35);
        self.after_hand.e0_t3.next = self.start0.t3.val().get_bit(35);
        self.after_hand.e0_w.next = self.start0.w.val().get_bit(35);
        self.after_step.e1_t.next = self.edge1.step_neg_t.val();
        self.after_step.e1_t1.next = self.edge1.step_neg_t1.val();
        self.after_step.e1_t3.next = self.edge1.step_neg_t3.val();
        self.after_step.e1_w.next = self.edge1.neg_w.val();
        self.after_skip.e1_t.next = self.edge1.skip_neg_t.val();
        self.after_skip.e1_t1.next = self.edge1.skip_neg_t1.val();
        self.after_skip.e1_t3.next = self.edge1.skip_neg_t3.val();
        self.after_skip.e1_w.next = self.edge1.neg_w.val();
        self.after_row.e1_t.next = self.edge1.row_neg_t.val();
        self.after_row.e1_t1.next = self.edge1.row_neg_t1.val();
        self.after_row.e1_t3.next = self.edge1.row_neg_t3.val();
        self.after_row.e1_w.next = self.edge1.row_neg_w.val();
        self.after_hand.e1_t.next = self.start1.t.val().get_bit(35);
        self.after_hand.e1_t1.next = self.start1.t1.val().get_bit(35);
        self.after_hand.e1_t3.next = self.start1.t3.val().get_bit(35);
        self.after_hand.e1_w.next = self.start1.w.val().get_bit(35);
        self.after_step.e2_t.next = self.edge2.step_neg_t.val();
        self.after_step.e2_t1.next = self.edge2.step_neg_t1.val();
        self.after_step.e2_t3.next = self.edge2.step_neg_t3.val();
        self.after_step.e2_w.next = self.edge2.neg_w.val();
        self.after_skip.e2_t.next = self.edge2.skip_neg_t.val();
        self.after_skip.e2_t1.next = self.edge2.skip_neg_t1.val();
        self.after_skip.e2_t3.next = self.edge2.skip_neg_t3.val();
        self.after_skip.e2_w.next = self.edge2.neg_w.val();
        self.after_row.e2_t.next = self.edge2.row_neg_t.val();
        self.after_row.e2_t1.next = self.edge2.row_neg_t1.val();
        self.after_row.e2_t3.next = self.edge2.row_neg_t3.val();
        self.after_row.e2_w.next = self.edge2.row_neg_w.val();
        self.after_hand.e2_t.next = self.start2.t.val().get_bit(35);
        self.after_hand.e2_t1.next = self.start2.t1.val().get_bit(35);
        self.after_hand.e2_t3.next = self.start2.t3.val().get_bit(35);
        self.after_hand.e2_w.next = self.start2.w.val().get_bit(35);
        self.after_step.i_last.next = (self.i11.val() + self.one11.val()) == self.ihi11.val();
        self.after_step.i_fits.next = (self.i11.val() + self.four11.val()) <= self.ihi11.val();
        self.after_step.j_last.next = self.jlast.q.val();
        self.after_skip.i_last.next = (self.i11.val() + self.four11.val()) == self.ihi11.val();
        self.after_skip.i_fits.next = (self.i11.val() + self.seven11.val()) <= self.ihi11.val();
        self.after_skip.j_last.next = self.jlast.q.val();
        self.after_row.i_last.next = self.row_ilast.q.val();
        self.after_row.i_fits.next = self.row_ifits.q.val();
        self.after_row.j_last.next = self.j_next_last.val();
        self.after_hand.i_last.next = self.n_ilast.q.val();
        self.after_hand.i_fits.next = self.n_ifits.q.val();
        self.after_hand.j_last.next = self.n_jlast.q.val();
        // the next clock's flags: of the state this clock's decision leads to (a walker without
        // a triangle steps too: nothing reads its flags or terms)
        if self.go_hand.q.val().get_bit(14) {
            self.nx_covered.next = self.after_hand.covered.val();
            self.nx_rest_out.next = self.after_hand.rest_out.val();
            self.nx_seg_out.next = self.after_hand.seg_out.val();
            self.nx_row_end.next = self.after_hand.row_end.val();
            self.nx_last.next = self.after_hand.last.val();
        } else if self.go_row.q.val().get_bit(12) {
            self.nx_covered.next = self.after_row.covered.val();
            self.nx_rest_out.next = self.after_row.rest_out.val();
            self.nx_seg_out.next = self.after_row.seg_out.val();
            self.nx_row_end.next = self.after_row.row_end.val();
            self.nx_last.next = self.after_row.last.val();
        } else if self.go_skip.q.val().get_bit(5) {
            self.nx_covered.next = self.after_skip.covered.val();
            self.nx_rest_out.next = self.after_skip.rest_out.val();
            self.nx_seg_out.next = self.after_skip.seg_out.val();
            self.nx_row_end.next = self.after_skip.row_end.val();
            self.nx_last.next = self.after_skip.last.val();
        } else {
            self.nx_covered.next = self.after_step.covered.val();
            self.nx_rest_out.next = self.after_step.rest_out.val();
            self.nx_seg_out.next = self.after_step.seg_out.val();
            self.nx_row_end.next = self.after_step.row_end.val();
            self.nx_last.next = self.after_step.last.val();
        }
        self.f_covered.d.next = self.nx_covered.val();
        self.f_rest_out.d.next = self.nx_rest_out.val();
        self.f_seg_out.d.next = self.nx_seg_out.val();
        self.f_last.d.next = self.nx_last.val();
        // the next clock's decision: walking after this clock unless this is the last step
        // without a hand-off; the stage full unless handed off now
        self.nx_active.next = !self.reset.val()
            & (self.go_hand.q.val().get_bit(15) | (self.active.q.val() & !self.f_last.q.val()));
        self.nx_full.next = !self.reset.val()
            & (self.n_load.val() | (self.n_full.q.val() & !self.go_hand.q.val().get_bit(15)));
        self.nx_hand.next = self.nx_full.val() & (!self.nx_active.val() | self.nx_last.val());
        self.active.d.next = self.nx_active.val();
        self.n_full.d.next = self.nx_full.val();
        self.go_hand.d.next = self.nx_hand.val();
        self.go_row.d.next = !self.nx_hand.val() & self.nx_active.val() & self.nx_row_end.val();
        self.go_skip.d.next = !self.nx_hand.val()
            & self.nx_active.val()
            & !self.nx_row_end.val()
            & self.nx_seg_out.val();
        // the walker's own registers
        if self.go_hand.q.val().get_bit(9) {
            self.i.d.next = self.n_ilo.q.val();
            self.j.d.next = self.n_jlo.q.val();
            self.jlast.d.next = self.n_jlast.q.val();
        } else if self.go_row.q.val().get_bit(9) {
            self.i.d.next = self.ilo.q.val();
            self.j.d.next = self.j.q.val() + self.one10.val();
            self.jlast.d.next = self.j_next_last.val();
        } else if self.go_skip.q.val().get_bit(3) {
            self.i.d.next = self.i.q.val() + self.four10.val();
        } else {
            self.i.d.next = self.i.q.val() + self.one10.val();
        }
        if self.go_hand.q.val().get_bit(10) {
            self.ilo.d.next = self.n_ilo.q.val();
            self.ihi.d.next = self.n_ihi.q.val();
            self.jhi.d.next = self.n_jhi.q.val();
            self.row_ilast.d.next = self.n_ilast.q.val();
            self.row_ifits.d.next = self.n_ifits.q.val();
            self.w_d.d.next = self.n_d.q.val();
        }
        if self.go_hand.q.val().get_bit(11) {
            self.s.d.next = self.n_s00.q.val();
        } else if self.go_row.q.val().get_bit(10) {
            self.s.d.next = self.s_row.q.val() + self.dsy.q.val();
        } else if self.go_skip.q.val().get_bit(4) {
            self.s.d.next = self.s.q.val() + (self.ds.q.val() << 2);
        } else {
            self.s.d.next = self.s.q.val() + self.ds.q.val();
        }
        if self.go_hand.q.val().get_bit(12) {
            self.s_row.d.next = self.n_s00.q.val();
        } else if self.go_row.q.val().get_bit(11) {
            self.s_row.d.next = self.s_row.q.val() + self.dsy.q.val();
        }
        if self.go_hand.q.val().get_bit(13) {
            self.ds.d.next = self.n_ds.q.val();
            self.dsy.d.next = self.n_dsy.q.val();
        }
        // only inside pixels are visited (a skipping clock's pixel is outside)
        self.visit.next = self.active.q.val()
            & self.f_covered.q.val()
            & !self.f_rest_out.q.val()
            & !self.f_seg_out.q.val();
        self.visit_d.next = self.w_d.q.val();
        self.visit_s.next = self.s.q.val().get_bits::<S_BITS>(0);
        self.visit_i.next = self.i.q.val();
        self.visit_j.next = self.j.q.val();
        self.idle.next = !self.active.q.val() & !self.n_full.q.val();
    }
}
