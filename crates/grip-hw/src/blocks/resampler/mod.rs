//! The threshold-table resampler of paper section 4.2, exactly `grip_model::sampling::Resampler`
//! driven by the model's resampling stream (`HwRng::resample`, one `below(total)` per draw).
//!
//! Loading: after `clear`, the sorter's entries arrive in rank order on `push` (sample index and
//! weight); the unit writes the running sum to the CDF RAM, the index to the order RAM, and
//! every 32nd sum (and the last) to the coarse threshold table, its own small RAM. When every
//! weight was zero the model counts each as 1: the search then reads `k + 1` for `cdf[k]` and
//! `min(32 (t + 1), M)` for `table[t]` instead of the RAMs, so all-zero weights resample
//! uniformly without a second load.
//!
//! Drawing (`start`: M draws): step the xorshift32 stream, `r = (u total) >> 32` (a 32 x 28
//! multiplier, 2 clocks), scan the table from entry 0 for the first threshold above `r` (one
//! entry per clock: the next address is read speculatively), scan the CDF from that step's first
//! sample the same way, read the parent's index from the order RAM. The CDF scan compares each
//! word as it leaves the RAM into a register and decides on the registered compare a clock later
//! (reading two words ahead), so no path runs from the RAM through the compare into the scan's
//! state. A draw that reads `t + 1` table entries and `j + 1` CDF words takes `t + j + 7`
//! clocks: the model's count of table and CDF reads (`Resampler::search`) plus 5 (the stream
//! step, the multiplier's two clocks, the first CDF word's compare and the order read).
//!
//! Each parent appears on `parent` while `parent_valid` is high for one clock, in slot order.

pub mod cosim;

use crate::prim::mul_hi::{self, MulHi32x28};
use crate::prim::sync_ram::SyncRam;
use grip_model::fixed::{
    CDF_BITS, RATIO_BITS, RNG_STATE_BITS, SAMPLE_COUNT_BITS, SAMPLE_INDEX_BITS,
};
use rust_hdl::prelude::*;

/// Largest M.
pub const CAPACITY: usize = grip_model::fixed::HW_MAX_SAMPLES;
/// Samples per step of the coarse threshold table (the model's default `coarse_step`).
pub const STEP: usize = 32;
/// Clocks a draw spends beyond the model's read count.
pub const DRAW_OVERHEAD: u64 = 5;
/// An entry of the coarse threshold table, 0..CAPACITY / STEP.
const TABLE_INDEX_BITS: usize = SAMPLE_INDEX_BITS - STEP.trailing_zeros() as usize;
/// A table entry plus one, 1..=CAPACITY / STEP.
const TABLE_COUNT_BITS: usize = TABLE_INDEX_BITS + 1;
const _: () = assert!(STEP.is_power_of_two() && CAPACITY / STEP == 1 << TABLE_INDEX_BITS);
// the draw multiplies a stream word by the CDF total
const _: () = assert!(mul_hi::A_BITS == RNG_STATE_BITS && mul_hi::B_BITS == CDF_BITS);

#[derive(Copy, Clone, Debug, PartialEq, LogicState)]
pub enum ResampleState {
    Idle,
    /// Step the stream.
    Rand,
    /// The multiplier registers its partial products of the new word.
    Wait1,
    /// The multiplier's product register takes `(u total) >> 32`; table entry 0 is read.
    Wait2,
    /// One coarse threshold per clock.
    Table,
    /// The step's first cumulative weight is compared into `le`; the next one is read.
    CdfFirst,
    /// One cumulative weight per clock inside the step, decided on `le`.
    Cdf,
    /// The parent's index is on `parent`.
    Emit,
}

#[derive(LogicBlock)]
pub struct Resampler {
    pub clock: Signal<In, Clock>,
    /// Synchronous reset (active high): back to idle (the next load begins with `clear`).
    pub reset: Signal<In, Bit>,
    /// M, 1..=1024 (held while loading and drawing).
    pub samples: Signal<In, Bits<SAMPLE_COUNT_BITS>>,
    /// Begin a new load (the next push is rank 0).
    pub clear: Signal<In, Bit>,
    /// One sorted entry: the sample index and its weight (any 17-bit value).
    pub push: Signal<In, Bit>,
    pub push_index: Signal<In, Bits<SAMPLE_INDEX_BITS>>,
    pub push_weight: Signal<In, Bits<RATIO_BITS>>,
    /// Load the resampling stream's state.
    pub seed_load: Signal<In, Bit>,
    pub seed: Signal<In, Bits<RNG_STATE_BITS>>,
    /// Draw M parents (ignored while busy).
    pub start: Signal<In, Bit>,
    pub busy: Signal<Out, Bit>,
    /// One parent per pulse, slots in order.
    pub parent_valid: Signal<Out, Bit>,
    pub parent: Signal<Out, Bits<SAMPLE_INDEX_BITS>>,
    /// The CDF total of the load (M when every weight was zero).
    pub total: Signal<Out, Bits<CDF_BITS>>,
    /// The stream's state.
    pub state_word: Signal<Out, Bits<RNG_STATE_BITS>>,
    cdf: SyncRam<CDF_BITS, SAMPLE_INDEX_BITS>,
    order: SyncRam<SAMPLE_INDEX_BITS, SAMPLE_INDEX_BITS>,
    thresholds: SyncRam<CDF_BITS, TABLE_INDEX_BITS>,
    mul: MulHi32x28,
    state: DFF<ResampleState>,
    rng: DFF<Bits<RNG_STATE_BITS>>,
    acc: DFF<Bits<CDF_BITS>>,
    nonzero: DFF<Bit>,
    k_load: DFF<Bits<SAMPLE_INDEX_BITS>>,
    t: DFF<Bits<TABLE_INDEX_BITS>>,
    k: DFF<Bits<SAMPLE_INDEX_BITS>>,
    slot: DFF<Bits<SAMPLE_INDEX_BITS>>,
    x1: Signal<Local, Bits<RNG_STATE_BITS>>,
    x2: Signal<Local, Bits<RNG_STATE_BITS>>,
    x3: Signal<Local, Bits<RNG_STATE_BITS>>,
    sum: Signal<Local, Bits<CDF_BITS>>,
    last: Signal<Local, Bits<SAMPLE_COUNT_BITS>>,
    total_local: Signal<Local, Bits<CDF_BITS>>,
    /// The total, registered for the multiplier (steady from the last push on).
    total_q: DFF<Bits<CDF_BITS>>,
    t_next: Signal<Local, Bits<TABLE_INDEX_BITS>>,
    k_next: Signal<Local, Bits<SAMPLE_INDEX_BITS>>,
    t_plus_one: Signal<Local, Bits<TABLE_COUNT_BITS>>,
    k_plus_one: Signal<Local, Bits<SAMPLE_COUNT_BITS>>,
    uniform_threshold: Signal<Local, Bits<SAMPLE_COUNT_BITS>>,
    threshold: Signal<Local, Bits<CDF_BITS>>,
    cumulative: Signal<Local, Bits<CDF_BITS>>,
    /// This step's threshold, this sample's cumulative weight, is at most the draw.
    below_threshold: Signal<Local, Bit>,
    below_cumulative: Signal<Local, Bit>,
    /// The same for sample `k + 1`, whose word is on the CDF port while the scan is at `k`.
    below_next: Signal<Local, Bit>,
    k_next2: Signal<Local, Bits<SAMPLE_INDEX_BITS>>,
    k_plus_two: Signal<Local, Bits<SAMPLE_COUNT_BITS>>,
    cumulative_next: Signal<Local, Bits<CDF_BITS>>,
    /// `cdf[k] <= r` (or its uniform value), registered a clock before the scan decides on it.
    le: DFF<Bit>,
    step_start: Signal<Local, Bits<SAMPLE_INDEX_BITS>>,
    k_is_last: Signal<Local, Bit>,
    t_is_last: Signal<Local, Bit>,
    slot_is_last: Signal<Local, Bit>,
    step_mask: Constant<Bits<SAMPLE_INDEX_BITS>>,
    zero_w: Constant<Bits<RATIO_BITS>>,
    zero28: Constant<Bits<CDF_BITS>>,
    zero10: Constant<Bits<SAMPLE_INDEX_BITS>>,
    zero5: Constant<Bits<TABLE_INDEX_BITS>>,
    one10: Constant<Bits<SAMPLE_INDEX_BITS>>,
    one11: Constant<Bits<SAMPLE_COUNT_BITS>>,
    one5: Constant<Bits<TABLE_INDEX_BITS>>,
    one6: Constant<Bits<TABLE_COUNT_BITS>>,
    last_word: Constant<Bits<SAMPLE_INDEX_BITS>>,
}

impl Default for Resampler {
    fn default() -> Self {
        Resampler {
            clock: Default::default(),
            reset: Default::default(),
            samples: Default::default(),
            clear: Default::default(),
            push: Default::default(),
            push_index: Default::default(),
            push_weight: Default::default(),
            seed_load: Default::default(),
            seed: Default::default(),
            start: Default::default(),
            busy: Default::default(),
            parent_valid: Default::default(),
            parent: Default::default(),
            total: Default::default(),
            state_word: Default::default(),
            cdf: SyncRam::new(CAPACITY),
            order: SyncRam::new(CAPACITY),
            thresholds: SyncRam::new(CAPACITY / STEP),
            mul: Default::default(),
            state: Default::default(),
            rng: Default::default(),
            acc: Default::default(),
            nonzero: Default::default(),
            k_load: Default::default(),
            t: Default::default(),
            k: Default::default(),
            slot: Default::default(),
            x1: Default::default(),
            x2: Default::default(),
            x3: Default::default(),
            sum: Default::default(),
            last: Default::default(),
            total_local: Default::default(),
            total_q: Default::default(),
            t_next: Default::default(),
            k_next: Default::default(),
            t_plus_one: Default::default(),
            k_plus_one: Default::default(),
            uniform_threshold: Default::default(),
            below_threshold: Default::default(),
            below_cumulative: Default::default(),
            below_next: Default::default(),
            k_next2: Default::default(),
            k_plus_two: Default::default(),
            cumulative_next: Default::default(),
            le: Default::default(),
            threshold: Default::default(),
            cumulative: Default::default(),
            step_start: Default::default(),
            k_is_last: Default::default(),
            t_is_last: Default::default(),
            slot_is_last: Default::default(),
            step_mask: Constant::new((STEP as u64 - 1).to_bits()),
            zero_w: Constant::new(0u64.to_bits()),
            zero28: Constant::new(0u64.to_bits()),
            zero10: Constant::new(0u64.to_bits()),
            zero5: Constant::new(0u64.to_bits()),
            one10: Constant::new(1u64.to_bits()),
            one11: Constant::new(1u64.to_bits()),
            one5: Constant::new(1u64.to_bits()),
            one6: Constant::new(1u64.to_bits()),
            last_word: Constant::new((CAPACITY as u64 - 1).to_bits()),
        }
    }
}

impl Logic for Resampler {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clock, state, rng, acc, nonzero, k_load, t, k, slot, total_q, le);
        clock!(self, clock, cdf, order, thresholds, mul);
        // xorshift32 (13, 17, 5)
        self.x1.next = self.rng.q.val() ^ (self.rng.q.val() << 13);
        self.x2.next = self.x1.val() ^ (self.x1.val() >> 17);
        self.x3.next = self.x2.val() ^ (self.x2.val() << 5);
        self.last.next = self.samples.val() - self.one11.val();
        // the total: the sum of the weights, or M when all were zero
        if self.nonzero.q.val() {
            self.total_local.next = self.acc.q.val();
        } else {
            self.total_local.next = bit_cast::<CDF_BITS, SAMPLE_COUNT_BITS>(self.samples.val());
        }
        self.total.next = self.total_local.val();
        self.state_word.next = self.rng.q.val();
        // loading: cumulative weights, order, every STEP-th sum and the last into the table
        self.sum.next = self.acc.q.val() + bit_cast::<CDF_BITS, RATIO_BITS>(self.push_weight.val());
        self.cdf.write_address.next = self.k_load.q.val();
        self.cdf.write_data.next = self.sum.val();
        self.cdf.write_enable.next = false;
        self.order.write_address.next = self.k_load.q.val();
        self.order.write_data.next = self.push_index.val();
        self.order.write_enable.next = false;
        self.thresholds.write_address.next = self.k_load.q.val().get_bits::<TABLE_INDEX_BITS>(5);
        self.thresholds.write_data.next = self.sum.val();
        self.thresholds.write_enable.next = false;
        if self.clear.val() {
            self.acc.d.next = self.zero28.val();
            self.nonzero.d.next = false;
            self.k_load.d.next = self.zero10.val();
        } else if self.push.val() {
            self.cdf.write_enable.next = true;
            self.order.write_enable.next = true;
            if ((self.k_load.q.val() & self.step_mask.val()) == self.step_mask.val())
                | (bit_cast::<SAMPLE_COUNT_BITS, SAMPLE_INDEX_BITS>(self.k_load.q.val())
                    == self.last.val())
            {
                self.thresholds.write_enable.next = true;
            }
            self.acc.d.next = self.sum.val();
            self.nonzero.d.next =
                self.nonzero.q.val() | (self.push_weight.val() != self.zero_w.val());
            self.k_load.d.next = self.k_load.q.val() + self.one10.val();
        }
        if self.seed_load.val() {
            self.rng.d.next = self.seed.val();
        }
        // drawing: r = (u total) >> 32, held on mul.hi while the stream does not step
        self.mul.a.next = self.rng.q.val();
        // the total of the clock before: a draw's product is taken two clocks after `start`
        self.total_q.d.next = self.total_local.val();
        self.mul.b.next = self.total_q.q.val();
        self.t_next.next = self.t.q.val() + self.one5.val();
        self.k_next.next = self.k.q.val() + self.one10.val();
        self.step_start.next = bit_cast::<SAMPLE_INDEX_BITS, TABLE_INDEX_BITS>(self.t.q.val()) << 5;
        // the implicit all-zero thresholds: min(32 (t + 1), M) and k + 1
        // k + 1 needs 11 bits at k = 1023
        self.k_plus_one.next =
            bit_cast::<SAMPLE_COUNT_BITS, SAMPLE_INDEX_BITS>(self.k.q.val()) + self.one11.val();
        self.t_plus_one.next =
            bit_cast::<TABLE_COUNT_BITS, TABLE_INDEX_BITS>(self.t.q.val()) + self.one6.val();
        self.uniform_threshold.next =
            bit_cast::<SAMPLE_COUNT_BITS, TABLE_COUNT_BITS>(self.t_plus_one.val()) << 5;
        // the uniform threshold and cumulative weight, compared apart from the RAMs' words so
        // that the RAM reads go through one compare and one select
        if self.uniform_threshold.val() > self.samples.val() {
            self.threshold.next = bit_cast::<CDF_BITS, SAMPLE_COUNT_BITS>(self.samples.val());
        } else {
            self.threshold.next =
                bit_cast::<CDF_BITS, SAMPLE_COUNT_BITS>(self.uniform_threshold.val());
        }
        self.cumulative.next = bit_cast::<CDF_BITS, SAMPLE_COUNT_BITS>(self.k_plus_one.val());
        self.k_plus_two.next = self.k_plus_one.val() + self.one11.val();
        self.cumulative_next.next = bit_cast::<CDF_BITS, SAMPLE_COUNT_BITS>(self.k_plus_two.val());
        self.k_next2.next = self.k_next.val() + self.one10.val();
        if self.nonzero.q.val() {
            self.below_threshold.next = self.thresholds.read_data.val() <= self.mul.hi.val();
            self.below_cumulative.next = self.cdf.read_data.val() <= self.mul.hi.val();
            // the word on the port is sample k + 1's in `Cdf`: the same compare
            self.below_next.next = self.below_cumulative.val();
        } else {
            self.below_threshold.next = self.threshold.val() <= self.mul.hi.val();
            self.below_cumulative.next = self.cumulative.val() <= self.mul.hi.val();
            self.below_next.next = self.cumulative_next.val() <= self.mul.hi.val();
        }
        self.k_is_last.next = (bit_cast::<SAMPLE_COUNT_BITS, SAMPLE_INDEX_BITS>(self.k.q.val())
            == self.last.val())
            | (self.k.q.val() == self.last_word.val());
        self.t_is_last.next = self.t.q.val() == self.last.val().get_bits::<TABLE_INDEX_BITS>(5);
        self.slot_is_last.next =
            (bit_cast::<SAMPLE_COUNT_BITS, SAMPLE_INDEX_BITS>(self.slot.q.val())
                == self.last.val())
                | (self.slot.q.val() == self.last_word.val());
        self.thresholds.read_address.next = self.t_next.val();
        self.cdf.read_address.next = self.k_next.val();
        self.order.read_address.next = self.k.q.val();
        self.parent.next = self.order.read_data.val();
        self.parent_valid.next = self.state.q.val() == ResampleState::Emit;
        self.busy.next = self.state.q.val() != ResampleState::Idle;
        match self.state.q.val() {
            ResampleState::Idle => {
                if self.start.val() {
                    self.slot.d.next = self.zero10.val();
                    self.state.d.next = ResampleState::Rand;
                }
            }
            ResampleState::Rand => {
                self.rng.d.next = self.x3.val();
                self.state.d.next = ResampleState::Wait1;
            }
            ResampleState::Wait1 => {
                self.state.d.next = ResampleState::Wait2;
            }
            ResampleState::Wait2 => {
                self.thresholds.read_address.next = self.zero5.val();
                self.t.d.next = self.zero5.val();
                self.state.d.next = ResampleState::Table;
            }
            ResampleState::Table => {
                // read step t's first CDF word whether or not the draw lies in step t, so that
                // no address waits for the threshold compare (a read the scan does not use is
                // harmless)
                self.cdf.read_address.next = self.step_start.val();
                if self.below_threshold.val() & !self.t_is_last.val() {
                    self.t.d.next = self.t_next.val();
                } else {
                    // the draw lies in step t: scan it from its first sample
                    self.k.d.next = self.step_start.val();
                    self.state.d.next = ResampleState::CdfFirst;
                }
            }
            ResampleState::CdfFirst => {
                // cdf[k] is on the port (read in Table); k + 1 is read now
                self.le.d.next = self.below_cumulative.val();
                self.state.d.next = ResampleState::Cdf;
            }
            ResampleState::Cdf => {
                // the order RAM reads k every clock: the parent is ready whichever way this goes;
                // cdf[k + 1] is on the port, k + 2 is read
                if self.le.q.val() & !self.k_is_last.val() {
                    self.k.d.next = self.k_next.val();
                    self.le.d.next = self.below_next.val();
                    self.cdf.read_address.next = self.k_next2.val();
                } else {
                    self.state.d.next = ResampleState::Emit;
                }
            }
            ResampleState::Emit => {
                self.slot.d.next = self.slot.q.val() + self.one10.val();
                if self.slot_is_last.val() {
                    self.state.d.next = ResampleState::Idle;
                } else {
                    self.state.d.next = ResampleState::Rand;
                }
            }
        }
        if self.reset.val() {
            self.state.d.next = ResampleState::Idle;
        }
    }
}

/// The resampler's Verilog module.
pub const MODULE: &str = "grip_resampler";

/// The resampler's Verilog, top module [`MODULE`].
pub fn verilog() -> String {
    let mut uut = Resampler::default();
    uut.connect_all();
    crate::emit::verilog_named(&uut, MODULE)
}
