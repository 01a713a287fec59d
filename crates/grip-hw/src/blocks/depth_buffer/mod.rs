//! The depth buffer: the z-buffer's read-modify-write for the fragment stream, and the inlier
//! pass that streams the finished frame past the observation, builds the rendered contour in a
//! 3-row window (the paper's edge map, [`contour::Contour`]) and counts what the weight needs
//! ([`inlier_count::InlierCount`]), clearing the buffer as it reads it. This file holds the
//! z-buffer and the pass's stepping; the window's decision and the counts are sub-circuits of
//! their own, each tested against its model.
//!
//! Fragments (one per clock): a pixel is written when it is empty or the fragment is strictly
//! nearer (`old == 0 || z < old`, the model's `old.wrapping_sub(1) >= z`), ties keep the earlier
//! fragment. Three stages, so that no path runs from the RAM's output through the compare into
//! its write enable: the read is issued, its word is registered, the test decides and writes
//! ([`FRAGMENT_CLOCKS`] clocks from a fragment to its write). The RAM returns the old word when
//! one address is read and written in the same clock, and a fragment's read comes before the
//! writes of the two fragments ahead of it, so their results are forwarded when they hit its pixel.
//!
//! Inlier pass (`pass_start` with a rectangle `[i_lo, i_hi] x [j_lo, j_hi]` that holds every
//! covered pixel, the core's fragment box): `(w + 1)(h + 1)` steps for a `w x h` rectangle (none
//! for an empty one). Pixels outside the rectangle are uncovered, so they add nothing to the
//! counts and their depth is known to be 0: the pass never reads them. Step (ic, jc), ic in
//! i_lo..=i_hi + 1, jc in j_lo..=j_hi + 1, reads z-buffer pixel (ic, jc) when it is inside the
//! rectangle (then clears it) and both line buffers at column ic, and rotates them
//! (`lb0[ic] <- lb1[ic]`, `lb1[ic] <- z(ic, jc)`; a value from outside the rectangle, including
//! what a line buffer holds from an earlier pass, reads as 0), so that one clock later the window holds
//! z(ic, jc - 1) (right neighbour of the centre (ic - 1, jc - 1)) and, through two delay
//! registers, the centre, its left neighbour, the pixel above and the one below. The centre is a
//! contour pixel when it is covered and a 4-neighbour inside the frame is uncovered or more than
//! `depth_step` mm deeper (`grip_model::edges::is_contour`); the observation word of the centre
//! (depth in mm, edge bit) comes [`OBS_LATENCY`] clocks after `obs_addr` (a block-RAM read and
//! the register that copies it out to a group of cores), so the centre and its contour bit wait
//! a clock for it in the count stage. Counts as `grip_model::likelihood::score_reference`, by the
//! paper's rule or the occlusion rule (`occlusion`). Every
//! centre's depth and contour bit also leave on `px_*` (the edge map, for verification and
//! pictures): the rectangle's pixels, row-major.
//!
//! The pass takes its rectangle with `pass_start` and spends two clocks aiming (the first row's
//! address `j_lo size` is a registered product, then `+ i_lo`), so that nothing runs from
//! `pass_start` or the rectangle's inputs through a multiplier; [`pass_clocks`] counts them.

pub mod contour;
pub mod cosim;
pub mod denominator;
pub mod inlier_count;

use crate::prim::sync_ram::SyncRam;
use contour::Contour;
use grip_model::fixed::{DEPTH_BITS, FRAME_SIDE_BITS, PIXEL_BITS};
use inlier_count::InlierCount;
use rust_hdl::prelude::*;

/// Address bits of the z-buffer: frames up to 256 x 256.
pub const ADDR_BITS: usize = 16;
/// Largest frame side of the line buffers: the model's largest frame.
pub const MAX_SIDE: usize = grip_model::camera::MAX_FRAME_SIZE as usize;
/// Width of the counts.
pub const COUNT_BITS: usize = 21;
/// `j_lo size`: the product of two frame coordinates widened to addresses.
const ROW_PRODUCT_BITS: usize = 2 * ADDR_BITS;
/// Clocks from a fragment on `frag_*` to its z-buffer write (read, registered word, test).
pub const FRAGMENT_CLOCKS: u64 = 3;
/// Clocks from `obs_addr` to its word on `obs_depth`/`obs_edge`: the window's block-RAM read,
/// then the register of the broadcast to the cores.
pub const OBS_LATENCY: u64 = 2;

/// Clocks of the inlier pass over the inclusive rectangle `(i_lo, i_hi, j_lo, j_hi)` (`None`:
/// empty), from `pass_start` to `pass_done`: the steps, two clocks aiming, the last window,
/// its count and the done clock (an empty pass: the latch, the count and the done clock).
pub fn pass_clocks(rect: Option<(u32, u32, u32, u32)>) -> u64 {
    match rect {
        Some((i_lo, i_hi, j_lo, j_hi)) => {
            u64::from(i_hi - i_lo + 2) * u64::from(j_hi - j_lo + 2) + PASS_FIXED_CLOCKS
        }
        None => 3,
    }
}

/// The clocks of a non-empty pass besides its steps.
pub const PASS_FIXED_CLOCKS: u64 = 5;

/// The value of an empty rectangle's `lo` bounds (any `lo > hi` is empty).
pub const EMPTY_LO: u64 = 0x7FF;

#[derive(Copy, Clone, Debug, PartialEq, LogicState)]
pub enum PassState {
    Idle,
    /// The rectangle is latched; the first row's product is formed.
    Setup,
    /// The first step's address and the row skip are formed.
    Aim,
    Stream,
    /// The last step's window is formed.
    Drain,
    /// The last centre is counted.
    Tally,
    /// After a reset: every word of the z-buffer is written 0, one per clock, so that a render
    /// cut short leaves nothing behind for the next pass.
    Clear,
}

#[derive(LogicBlock)]
pub struct DepthBuffer {
    pub clock: Signal<In, Clock>,
    /// Synchronous reset (active high): the fragment pipeline and the pass stop, and the z-buffer
    /// is cleared (`clearing`, one clock per word) once the reset is released.
    pub reset: Signal<In, Bit>,
    /// Frame side (held), 1..=256 for this buffer's 16 address bits.
    pub size: Signal<In, Bits<FRAME_SIDE_BITS>>,
    /// Thresholds (held): inlier distance epsilon and contour depth step, mm.
    pub epsilon: Signal<In, Bits<DEPTH_BITS>>,
    pub depth_step: Signal<In, Bits<DEPTH_BITS>>,
    /// The occlusion rule (held): the counts' denominators leave out the occluded centres.
    pub occlusion: Signal<In, Bit>,
    /// A fragment: z-buffer address `j size + i` and depth in mm (1..=65535).
    pub frag_valid: Signal<In, Bit>,
    pub frag_addr: Signal<In, Bits<ADDR_BITS>>,
    pub frag_depth: Signal<In, Bits<DEPTH_BITS>>,
    /// Start the inlier pass (after the last fragment has left the pipeline).
    pub pass_start: Signal<In, Bit>,
    /// The pass's inclusive rectangle, taken with `pass_start`: it must hold every covered pixel;
    /// `lo > hi` is an empty pass.
    pub pass_i_lo: Signal<In, Bits<FRAME_SIDE_BITS>>,
    pub pass_i_hi: Signal<In, Bits<FRAME_SIDE_BITS>>,
    pub pass_j_lo: Signal<In, Bits<FRAME_SIDE_BITS>>,
    pub pass_j_hi: Signal<In, Bits<FRAME_SIDE_BITS>>,
    /// Observation read port: window pixel `obs_addr` (row-major) [`OBS_LATENCY`] clocks later.
    pub obs_addr: Signal<Out, Bits<ADDR_BITS>>,
    pub obs_depth: Signal<In, Bits<DEPTH_BITS>>,
    pub obs_edge: Signal<In, Bit>,
    /// A centre pixel of the pass (row-major): its rendered depth and contour bit.
    pub px_valid: Signal<Out, Bit>,
    pub px_depth: Signal<Out, Bits<DEPTH_BITS>>,
    pub px_contour: Signal<Out, Bit>,
    /// High for one clock at the end of the pass, with the counts.
    pub pass_done: Signal<Out, Bit>,
    pub busy: Signal<Out, Bit>,
    /// The z-buffer is being cleared after a reset (`busy` too).
    pub clearing: Signal<Out, Bit>,
    pub rendered: Signal<Out, Bits<COUNT_BITS>>,
    pub inliers: Signal<Out, Bits<COUNT_BITS>>,
    pub edges: Signal<Out, Bits<COUNT_BITS>>,
    pub edge_inliers: Signal<Out, Bits<COUNT_BITS>>,
    zbuf: SyncRam<DEPTH_BITS, ADDR_BITS>,
    /// The contour window's two line buffers, in LUT RAM (a frame row each: a block RAM would
    /// hold 200 words of its 2,048).
    lb0: SyncRam<DEPTH_BITS, PIXEL_BITS>,
    lb1: SyncRam<DEPTH_BITS, PIXEL_BITS>,
    // fragment read-modify-write: `f_` the fragment whose word the RAM returns this clock, `g_`
    // the one tested and written, `p1_`, `p2_` the results of the one and two clocks before
    f_valid: DFF<Bit>,
    f_addr: DFF<Bits<ADDR_BITS>>,
    f_depth: DFF<Bits<DEPTH_BITS>>,
    g_valid: DFF<Bit>,
    g_addr: DFF<Bits<ADDR_BITS>>,
    g_depth: DFF<Bits<DEPTH_BITS>>,
    /// The RAM's word for `g_`.
    g_word: DFF<Bits<DEPTH_BITS>>,
    /// `g_`'s pixel is the one of the result one (two) clocks before `g_`'s test.
    g_hit1: DFF<Bit>,
    g_hit2: DFF<Bit>,
    p1_valid: DFF<Bit>,
    p1_addr: DFF<Bits<ADDR_BITS>>,
    p1_new: DFF<Bits<DEPTH_BITS>>,
    p2_valid: DFF<Bit>,
    p2_new: DFF<Bits<DEPTH_BITS>>,
    f_old: Signal<Local, Bits<DEPTH_BITS>>,
    f_take: Signal<Local, Bit>,
    f_new: Signal<Local, Bits<DEPTH_BITS>>,
    // the pass
    state: DFF<PassState>,
    /// `state` is `Stream` or `Clear` (`Clear`): the z-buffer port is the pass's, each the
    /// state's next value registered.
    port_pass: DFF<Bit>,
    port_clear: DFF<Bit>,
    ic: DFF<Bits<FRAME_SIDE_BITS>>,
    jc: DFF<Bits<FRAME_SIDE_BITS>>,
    /// `jc size + ic` of the step.
    read_addr: DFF<Bits<ADDR_BITS>>,
    r_i_lo: DFF<Bits<FRAME_SIDE_BITS>>,
    r_i_hi: DFF<Bits<FRAME_SIDE_BITS>>,
    r_j_lo: DFF<Bits<FRAME_SIDE_BITS>>,
    r_j_hi: DFF<Bits<FRAME_SIDE_BITS>>,
    /// `size - w`: from a row's last step to the next row's first.
    r_skip: DFF<Bits<ADDR_BITS>>,
    /// `j_lo size`, registered (the multiplier's output).
    start_row: DFF<Bits<ADDR_BITS>>,
    row_product: Signal<Local, Bits<ROW_PRODUCT_BITS>>,
    j_end: Signal<Local, Bits<FRAME_SIDE_BITS>>,
    j_lo1: Signal<Local, Bits<FRAME_SIDE_BITS>>,
    empty: Signal<Local, Bit>,
    in_frame: Signal<Local, Bit>,
    lb_ok: Signal<Local, Bit>,
    right_ok: Signal<Local, Bit>,
    above_ok: Signal<Local, Bit>,
    centre_ok: Signal<Local, Bit>,
    /// The next step is the last of its row, `ic = i_hi + 1` (`row_end`), and of the pass
    /// (`last_step`); each formed a clock ahead, as the step's counters and the state's next
    /// value hang on them.
    row_next: Signal<Local, Bit>,
    row_end: DFF<Bit>,
    last_step: DFF<Bit>,
    /// The step is in the row below the rectangle, `jc = j_hi + 1`, registered as `jc` changes:
    /// with `row_end` it makes `in_frame`, which the z-buffer's 40 write enables hang on.
    last_row: DFF<Bit>,
    // one clock after the step: what the step read, and where its centre is
    d_in_frame: DFF<Bit>,
    d_lb_ok: DFF<Bit>,
    d_right_ok: DFF<Bit>,
    d_above_ok: DFF<Bit>,
    d_centre_ok: DFF<Bit>,
    d_ic: DFF<Bits<FRAME_SIDE_BITS>>,
    d_jc: DFF<Bits<FRAME_SIDE_BITS>>,
    d_last: DFF<Bit>,
    z_in: Signal<Local, Bits<DEPTH_BITS>>,
    right: Signal<Local, Bits<DEPTH_BITS>>,
    above_next: Signal<Local, Bits<DEPTH_BITS>>,
    /// The rendered contour's window (the edge map, `contour.rs`) and the counts
    /// (`inlier_count.rs`).
    edge_map: Contour,
    counts: InlierCount,
    done_reg: DFF<Bit>,
    zero16: Constant<Bits<DEPTH_BITS>>,
    one11: Constant<Bits<FRAME_SIDE_BITS>>,
    one_a: Constant<Bits<ADDR_BITS>>,
    zero_a: Constant<Bits<ADDR_BITS>>,
    /// The z-buffer's last address (`max_size^2 - 1`), where the clear ends.
    last_a: Constant<Bits<ADDR_BITS>>,
}

impl Default for DepthBuffer {
    fn default() -> Self {
        Self::new(256)
    }
}

impl DepthBuffer {
    /// A buffer for frames up to `max_size x max_size` (exact depth: `max_size^2` words).
    pub fn new(max_size: usize) -> Self {
        assert!((1..=256).contains(&max_size), "frame side {max_size}");
        DepthBuffer {
            clock: Default::default(),
            reset: Default::default(),
            clearing: Default::default(),
            size: Default::default(),
            epsilon: Default::default(),
            depth_step: Default::default(),
            occlusion: Default::default(),
            frag_valid: Default::default(),
            frag_addr: Default::default(),
            frag_depth: Default::default(),
            pass_start: Default::default(),
            pass_i_lo: Default::default(),
            pass_i_hi: Default::default(),
            pass_j_lo: Default::default(),
            pass_j_hi: Default::default(),
            obs_addr: Default::default(),
            obs_depth: Default::default(),
            obs_edge: Default::default(),
            px_valid: Default::default(),
            px_depth: Default::default(),
            px_contour: Default::default(),
            pass_done: Default::default(),
            busy: Default::default(),
            rendered: Default::default(),
            inliers: Default::default(),
            edges: Default::default(),
            edge_inliers: Default::default(),
            zbuf: SyncRam::in_range_writes(max_size * max_size),
            lb0: SyncRam::distributed(max_size),
            lb1: SyncRam::distributed(max_size),
            f_valid: Default::default(),
            f_addr: Default::default(),
            f_depth: Default::default(),
            g_valid: Default::default(),
            g_addr: Default::default(),
            g_depth: Default::default(),
            g_word: Default::default(),
            g_hit1: Default::default(),
            g_hit2: Default::default(),
            p1_valid: Default::default(),
            p1_addr: Default::default(),
            p1_new: Default::default(),
            p2_valid: Default::default(),
            p2_new: Default::default(),
            f_old: Default::default(),
            f_take: Default::default(),
            f_new: Default::default(),
            state: Default::default(),
            port_pass: Default::default(),
            port_clear: Default::default(),
            ic: Default::default(),
            jc: Default::default(),
            read_addr: Default::default(),
            r_i_lo: Default::default(),
            r_i_hi: Default::default(),
            r_j_lo: Default::default(),
            r_j_hi: Default::default(),
            r_skip: Default::default(),
            start_row: Default::default(),
            row_product: Default::default(),
            j_end: Default::default(),
            j_lo1: Default::default(),
            empty: Default::default(),
            in_frame: Default::default(),
            lb_ok: Default::default(),
            right_ok: Default::default(),
            above_ok: Default::default(),
            centre_ok: Default::default(),
            row_next: Default::default(),
            row_end: Default::default(),
            last_step: Default::default(),
            last_row: Default::default(),
            d_in_frame: Default::default(),
            d_lb_ok: Default::default(),
            d_right_ok: Default::default(),
            d_above_ok: Default::default(),
            d_centre_ok: Default::default(),
            d_ic: Default::default(),
            d_jc: Default::default(),
            d_last: Default::default(),
            z_in: Default::default(),
            right: Default::default(),
            above_next: Default::default(),
            edge_map: Contour::new(),
            counts: InlierCount::new(),
            done_reg: Default::default(),
            zero16: Constant::new(0u64.to_bits()),
            one11: Constant::new(1u64.to_bits()),
            one_a: Constant::new(1u64.to_bits()),
            zero_a: Constant::new(0u64.to_bits()),
            last_a: Constant::new(((max_size * max_size - 1) as u64).to_bits()),
        }
    }
}

impl Logic for DepthBuffer {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self,
            clock,
            f_valid,
            f_addr,
            f_depth,
            g_valid,
            g_addr,
            g_depth,
            g_word,
            g_hit1,
            g_hit2,
            p1_valid,
            p1_addr,
            p1_new,
            p2_valid,
            p2_new,
            state,
            port_pass,
            port_clear,
            ic,
            jc,
            read_addr,
            r_i_lo,
            r_i_hi,
            r_j_lo,
            r_j_hi,
            r_skip,
            start_row,
            row_end,
            last_step,
            last_row,
            d_in_frame,
            d_lb_ok,
            d_right_ok,
            d_above_ok,
            d_centre_ok,
            d_ic,
            d_jc,
            d_last,
            done_reg
        );
        clock!(self, clock, zbuf, lb0, lb1, edge_map, counts);
        self.busy.next = self.state.q.val() != PassState::Idle;
        self.clearing.next = self.state.q.val() == PassState::Clear;
        // fragments: read now, register the word next clock, decide and write the clock after
        self.f_valid.d.next = self.frag_valid.val();
        self.f_addr.d.next = self.frag_addr.val();
        self.f_depth.d.next = self.frag_depth.val();
        self.g_valid.d.next = self.f_valid.q.val();
        self.g_addr.d.next = self.f_addr.q.val();
        self.g_depth.d.next = self.f_depth.q.val();
        self.g_word.d.next = self.zbuf.read_data.val();
        // at `f_`'s test, the result one clock before is `g_`'s of now, two before `p1_`'s
        self.g_hit1.d.next = self.g_valid.q.val() & (self.g_addr.q.val() == self.f_addr.q.val());
        self.g_hit2.d.next = self.p1_valid.q.val() & (self.p1_addr.q.val() == self.f_addr.q.val());
        if self.g_hit1.q.val() {
            self.f_old.next = self.p1_new.q.val();
        } else if self.g_hit2.q.val() {
            self.f_old.next = self.p2_new.q.val();
        } else {
            self.f_old.next = self.g_word.q.val();
        }
        self.f_take.next =
            (self.f_old.val() == self.zero16.val()) | (self.g_depth.q.val() < self.f_old.val());
        if self.f_take.val() {
            self.f_new.next = self.g_depth.q.val();
        } else {
            self.f_new.next = self.f_old.val();
        }
        self.p1_valid.d.next = self.g_valid.q.val();
        self.p1_addr.d.next = self.g_addr.q.val();
        self.p1_new.d.next = self.f_new.val();
        self.p2_valid.d.next = self.p1_valid.q.val();
        self.p2_new.d.next = self.p1_new.q.val();
        // the pass's step: which reads are inside the rectangle
        self.j_end.next = self.r_j_hi.q.val() + self.one11.val();
        self.j_lo1.next = self.r_j_lo.q.val() + self.one11.val();
        // while streaming, ic <= i_hi + 1 and jc <= j_hi + 1
        self.in_frame.next = !self.row_end.q.val() & !self.last_row.q.val();
        self.lb_ok.next = self.ic.q.val() <= self.r_i_hi.q.val();
        self.right_ok.next = self.lb_ok.val() & (self.jc.q.val() > self.r_j_lo.q.val());
        self.above_ok.next = self.lb_ok.val() & (self.jc.q.val() > self.j_lo1.val());
        self.centre_ok.next =
            (self.ic.q.val() > self.r_i_lo.q.val()) & (self.jc.q.val() > self.r_j_lo.q.val());
        // from `ic = i_hi` the next step is the row's last; after a row's last, the first
        self.row_next.next = (self.state.q.val() == PassState::Stream)
            & !self.row_end.q.val()
            & (self.ic.q.val() == self.r_i_hi.q.val());
        self.row_end.d.next = self.row_next.val();
        self.last_step.d.next = self.row_next.val() & (self.jc.q.val() == self.j_end.val());
        self.row_product.next = bit_cast::<ADDR_BITS, FRAME_SIDE_BITS>(self.r_j_lo.q.val())
            * bit_cast::<ADDR_BITS, FRAME_SIDE_BITS>(self.size.val());
        self.start_row.d.next = self.row_product.val().get_bits::<ADDR_BITS>(0);
        self.empty.next = (self.r_i_lo.q.val() > self.r_i_hi.q.val())
            | (self.r_j_lo.q.val() > self.r_j_hi.q.val());
        // z-buffer port: the pass reads (and clears) while streaming, else the fragments use it;
        // the select is a registered copy of the state (a few dozen block RAMs' address and
        // write-enable decode hang on it)
        if self.port_pass.q.val() {
            self.zbuf.read_address.next = self.read_addr.q.val();
            self.zbuf.write_address.next = self.read_addr.q.val();
            self.zbuf.write_data.next = self.zero16.val();
            self.zbuf.write_enable.next = self.in_frame.val() | self.port_clear.q.val();
        } else {
            self.zbuf.read_address.next = self.frag_addr.val();
            self.zbuf.write_address.next = self.g_addr.q.val();
            self.zbuf.write_data.next = self.g_depth.q.val();
            self.zbuf.write_enable.next = self.g_valid.q.val() & self.f_take.val();
        }
        self.lb0.read_address.next = self.ic.q.val().get_bits::<PIXEL_BITS>(0);
        self.lb1.read_address.next = self.ic.q.val().get_bits::<PIXEL_BITS>(0);
        // the centre (ic - 1, jc - 1) of the step
        self.obs_addr.next = self.read_addr.q.val()
            - bit_cast::<ADDR_BITS, FRAME_SIDE_BITS>(self.size.val())
            - self.one_a.val();
        // one clock after a step: the window
        if self.d_in_frame.q.val() {
            self.z_in.next = self.zbuf.read_data.val();
        } else {
            self.z_in.next = self.zero16.val();
        }
        if self.d_right_ok.q.val() {
            self.right.next = self.lb1.read_data.val();
        } else {
            self.right.next = self.zero16.val();
        }
        if self.d_above_ok.q.val() {
            self.above_next.next = self.lb0.read_data.val();
        } else {
            self.above_next.next = self.zero16.val();
        }
        // rotate the line buffers at the step's column
        self.lb0.write_address.next = self.d_ic.q.val().get_bits::<PIXEL_BITS>(0);
        self.lb1.write_address.next = self.d_ic.q.val().get_bits::<PIXEL_BITS>(0);
        self.lb0.write_data.next = self.right.val();
        self.lb1.write_data.next = self.z_in.val();
        self.lb0.write_enable.next = (self.state.q.val() != PassState::Idle) & self.d_lb_ok.q.val();
        self.lb1.write_enable.next = (self.state.q.val() != PassState::Idle) & self.d_lb_ok.q.val();
        // the window on the centre (ic - 1, jc - 1) of the step a clock ago
        self.edge_map.size.next = self.size.val();
        self.edge_map.depth_step.next = self.depth_step.val();
        self.edge_map.col.next = self.d_ic.q.val();
        self.edge_map.row.next = self.d_jc.q.val();
        self.edge_map.right.next = self.right.val();
        self.edge_map.next_above.next = self.above_next.val();
        self.edge_map.next_below.next = self.z_in.val();
        // the count stage: the covered centres of the pass, their observation words a clock on
        self.counts.reset.next = self.reset.val();
        self.counts.clear.next = (self.state.q.val() == PassState::Idle) & self.pass_start.val();
        self.counts.epsilon.next = self.epsilon.val();
        self.counts.occlusion.next = self.occlusion.val();
        self.counts.take.next = self.d_centre_ok.q.val()
            & (self.state.q.val() != PassState::Idle)
            & self.edge_map.covered.val();
        self.counts.centre.next = self.edge_map.centre_depth.val();
        self.counts.contour.next = self.edge_map.contour.val();
        self.counts.obs_depth.next = self.obs_depth.val();
        self.counts.obs_edge.next = self.obs_edge.val();
        self.px_valid.next = self.d_centre_ok.q.val() & (self.state.q.val() != PassState::Idle);
        self.px_depth.next = self.edge_map.centre_depth.val();
        self.px_contour.next = self.edge_map.contour.val();
        self.d_in_frame.d.next = self.in_frame.val() & (self.state.q.val() == PassState::Stream);
        self.d_lb_ok.d.next = self.lb_ok.val() & (self.state.q.val() == PassState::Stream);
        self.d_right_ok.d.next = self.right_ok.val() & (self.state.q.val() == PassState::Stream);
        self.d_above_ok.d.next = self.above_ok.val() & (self.state.q.val() == PassState::Stream);
        self.d_centre_ok.d.next = self.centre_ok.val() & (self.state.q.val() == PassState::Stream);
        self.d_ic.d.next = self.ic.q.val();
        self.d_jc.d.next = self.jc.q.val();
        self.d_last.d.next = self.last_step.q.val() & (self.state.q.val() == PassState::Stream);
        self.done_reg.d.next = false;
        self.pass_done.next = self.done_reg.q.val();
        self.rendered.next = self.counts.rendered.val();
        self.inliers.next = self.counts.inliers.val();
        self.edges.next = self.counts.edges.val();
        self.edge_inliers.next = self.counts.edge_inliers.val();
        match self.state.q.val() {
            PassState::Idle => {
                if self.pass_start.val() {
                    self.r_i_lo.d.next = self.pass_i_lo.val();
                    self.r_i_hi.d.next = self.pass_i_hi.val();
                    self.r_j_lo.d.next = self.pass_j_lo.val();
                    self.r_j_hi.d.next = self.pass_j_hi.val();
                    self.state.d.next = PassState::Setup;
                }
            }
            PassState::Setup => {
                if self.empty.val() {
                    self.state.d.next = PassState::Tally;
                } else {
                    self.state.d.next = PassState::Aim;
                }
            }
            PassState::Aim => {
                self.ic.d.next = self.r_i_lo.q.val();
                self.jc.d.next = self.r_j_lo.q.val();
                // a non-empty rectangle's first row is in it
                self.last_row.d.next = false;
                self.read_addr.d.next = self.start_row.q.val()
                    + bit_cast::<ADDR_BITS, FRAME_SIDE_BITS>(self.r_i_lo.q.val());
                // size - (i_hi - i_lo + 1)
                self.r_skip.d.next = bit_cast::<ADDR_BITS, FRAME_SIDE_BITS>(self.size.val())
                    + bit_cast::<ADDR_BITS, FRAME_SIDE_BITS>(self.r_i_lo.q.val())
                    - bit_cast::<ADDR_BITS, FRAME_SIDE_BITS>(self.r_i_hi.q.val())
                    - self.one_a.val();
                self.state.d.next = PassState::Stream;
            }
            PassState::Stream => {
                if self.row_end.q.val() {
                    self.ic.d.next = self.r_i_lo.q.val();
                    self.jc.d.next = self.jc.q.val() + self.one11.val();
                    self.last_row.d.next = self.jc.q.val() == self.r_j_hi.q.val();
                    self.read_addr.d.next = self.read_addr.q.val() + self.r_skip.q.val();
                } else {
                    self.ic.d.next = self.ic.q.val() + self.one11.val();
                    self.read_addr.d.next = self.read_addr.q.val() + self.one_a.val();
                }
                if self.last_step.q.val() {
                    self.state.d.next = PassState::Drain;
                }
            }
            PassState::Drain => {
                self.state.d.next = PassState::Tally;
            }
            PassState::Tally => {
                // the last step's centre is counted this clock
                self.done_reg.d.next = true;
                self.state.d.next = PassState::Idle;
            }
            PassState::Clear => {
                self.read_addr.d.next = self.read_addr.q.val() + self.one_a.val();
                if self.read_addr.q.val() == self.last_a.val() {
                    self.state.d.next = PassState::Idle;
                }
            }
        }
        if self.reset.val() {
            self.f_valid.d.next = false;
            self.g_valid.d.next = false;
            self.p1_valid.d.next = false;
            self.p2_valid.d.next = false;
            self.d_in_frame.d.next = false;
            self.d_lb_ok.d.next = false;
            self.d_right_ok.d.next = false;
            self.d_above_ok.d.next = false;
            self.d_centre_ok.d.next = false;
            self.d_last.d.next = false;
            self.done_reg.d.next = false;
            self.read_addr.d.next = self.zero_a.val();
            self.state.d.next = PassState::Clear;
        }
        self.port_pass.d.next =
            (self.state.d.val() == PassState::Stream) | (self.state.d.val() == PassState::Clear);
        self.port_clear.d.next = self.state.d.val() == PassState::Clear;
    }
}

/// The depth buffer's Verilog module.
pub const MODULE: &str = "grip_depth_buffer";

/// The depth buffer's Verilog (at the co-simulation's largest frame side, [`cosim::MAX_SIZE`]), top module [`MODULE`].
pub fn verilog() -> String {
    let mut uut = DepthBuffer::new(cosim::MAX_SIZE as usize);
    uut.connect_all();
    crate::emit::verilog_named(&uut, MODULE)
}
