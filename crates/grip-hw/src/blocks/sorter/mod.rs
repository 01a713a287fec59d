//! The sorter: the M weights of an iteration in the order of `grip_model::sampling::sort_order`
//! (highest weight first, equal weights by lower sample index first).
//!
//! A least-significant-digit radix sort, which is stable and so keeps index order among ties
//! for free: the key is `0x1FFFF - w` (ascending key = descending weight), in two digits of 9
//! and 8 bits. One counting pass fills both digit histograms at once, one pass turns them into
//! start offsets (exclusive prefix sums), then one scatter pass per digit moves the entries:
//! weight RAM -> buffer A by the low digit, buffer A -> buffer B by the high digit. Every pass
//! takes 2 clocks per entry (a block-RAM read, then the histogram read-modify-write; the next
//! entry's read overlaps the write, and the histogram word is read again no sooner than the
//! clock after its write, so no forwarding is needed). Each pass reads its block RAM (the
//! weights, buffer A) one entry ahead into a register, primed by one clock before the pass, so
//! that no path runs from a block RAM's output through a histogram's address. One sort takes
//! `6 M + 1031` clocks ([`sort_cycles`]): 4,751 for M = 620.
//!
//! Ports: the weight unit writes weight `i` through `w_we`/`w_addr`/`w_data`; `start` sorts the
//! first `samples` weights; afterwards `rank` reads the entry of that rank (sample index and
//! weight) one clock later. Out-of-range M never hangs the sorter: M = 0 finishes at once with
//! nothing sorted, M above 1024 sorts 1024.

pub mod cosim;

use crate::prim::sync_ram::SyncRam;
use grip_model::fixed::{RATIO_BITS, SAMPLE_COUNT_BITS, SAMPLE_INDEX_BITS};
use rust_hdl::prelude::*;

/// Largest M.
pub const CAPACITY: usize = grip_model::fixed::HW_MAX_SAMPLES;
/// The key's low and high digits (the key is a weight's width).
const LOW_DIGIT_BITS: usize = 9;
const HIGH_DIGIT_BITS: usize = RATIO_BITS - LOW_DIGIT_BITS;
/// An entry of the scatter buffers: the sample index above the key.
const ENTRY_BITS: usize = SAMPLE_INDEX_BITS + RATIO_BITS;

/// Clocks from the `start` clock to the clock in which `done` is high, for M samples.
pub fn sort_cycles(m: usize) -> u64 {
    6 * m as u64 + 2 * 512 + 7
}

#[derive(Copy, Clone, Debug, PartialEq, LogicState)]
pub enum SortState {
    Idle,
    /// Zero both histograms.
    Clear,
    /// The first key into `key_ahead`.
    PrimeCount,
    /// Count both digits of every key.
    Count,
    /// Counts to start offsets.
    Prefix,
    /// The first key into `key_ahead`.
    PrimeLo,
    /// Weight RAM -> buffer A, by the low digit.
    ScatterLo,
    /// A clock between the passes: buffer A's last write must land before its first read.
    Turn,
    /// Buffer A's entry 0 into `ahead`.
    PrimeHi,
    /// Buffer A -> buffer B, by the high digit.
    ScatterHi,
    Finish,
}

#[derive(LogicBlock)]
pub struct Sorter {
    pub clock: Signal<In, Clock>,
    /// Synchronous reset (active high): back to idle (the next start sorts afresh).
    pub reset: Signal<In, Bit>,
    /// M, 1..=1024 (held while sorting).
    pub samples: Signal<In, Bits<SAMPLE_COUNT_BITS>>,
    /// Weight write port: weight of sample `w_addr`, Q1.16 (any 17-bit value sorts).
    pub w_we: Signal<In, Bit>,
    pub w_addr: Signal<In, Bits<SAMPLE_INDEX_BITS>>,
    pub w_data: Signal<In, Bits<RATIO_BITS>>,
    /// Sort the first `samples` weights (ignored while busy).
    pub start: Signal<In, Bit>,
    pub busy: Signal<Out, Bit>,
    /// High for one clock when the order is ready.
    pub done: Signal<Out, Bit>,
    /// Result read port: the entry of rank `rank` one clock later.
    pub rank: Signal<In, Bits<SAMPLE_INDEX_BITS>>,
    pub index: Signal<Out, Bits<SAMPLE_INDEX_BITS>>,
    pub weight: Signal<Out, Bits<RATIO_BITS>>,
    wram: SyncRam<RATIO_BITS, SAMPLE_INDEX_BITS>,
    buf_a: SyncRam<ENTRY_BITS, SAMPLE_INDEX_BITS>,
    buf_b: SyncRam<ENTRY_BITS, SAMPLE_INDEX_BITS>,
    hist_lo: SyncRam<SAMPLE_COUNT_BITS, LOW_DIGIT_BITS>,
    hist_hi: SyncRam<SAMPLE_COUNT_BITS, HIGH_DIGIT_BITS>,
    state: DFF<SortState>,
    /// Second clock of an entry (the histogram read-modify-write).
    phase: DFF<Bit>,
    i: DFF<Bits<SAMPLE_INDEX_BITS>>,
    j: DFF<Bits<SAMPLE_INDEX_BITS>>,
    key_reg: DFF<Bits<RATIO_BITS>>,
    entry_reg: DFF<Bits<ENTRY_BITS>>,
    /// The high-digit pass's next entry of buffer A, read a clock ahead.
    ahead: DFF<Bits<ENTRY_BITS>>,
    /// The count's and the low-digit pass's next key, read a clock ahead.
    key_ahead: DFF<Bits<RATIO_BITS>>,
    acc_lo: DFF<Bits<SAMPLE_COUNT_BITS>>,
    acc_hi: DFF<Bits<SAMPLE_COUNT_BITS>>,
    done_reg: DFF<Bit>,
    /// `samples - 1`, registered (`samples` is held while sorting, and the first test of an
    /// entry comes after the 512 clearing clocks).
    last: DFF<Bits<SAMPLE_COUNT_BITS>>,
    is_last: Signal<Local, Bit>,
    next_i: Signal<Local, Bits<SAMPLE_INDEX_BITS>>,
    key: Signal<Local, Bits<RATIO_BITS>>,
    j_prev: Signal<Local, Bits<SAMPLE_INDEX_BITS>>,
    key_mask: Constant<Bits<RATIO_BITS>>,
    one10: Constant<Bits<SAMPLE_INDEX_BITS>>,
    one11: Constant<Bits<SAMPLE_COUNT_BITS>>,
    zero10: Constant<Bits<SAMPLE_INDEX_BITS>>,
    zero11: Constant<Bits<SAMPLE_COUNT_BITS>>,
    j_clear_end: Constant<Bits<SAMPLE_INDEX_BITS>>,
    j_prefix_end: Constant<Bits<SAMPLE_INDEX_BITS>>,
    hi_buckets: Constant<Bits<SAMPLE_INDEX_BITS>>,
    last_word: Constant<Bits<SAMPLE_INDEX_BITS>>,
}

impl Default for Sorter {
    fn default() -> Self {
        Sorter {
            clock: Default::default(),
            reset: Default::default(),
            samples: Default::default(),
            w_we: Default::default(),
            w_addr: Default::default(),
            w_data: Default::default(),
            start: Default::default(),
            busy: Default::default(),
            done: Default::default(),
            rank: Default::default(),
            index: Default::default(),
            weight: Default::default(),
            wram: SyncRam::new(CAPACITY),
            buf_a: SyncRam::new(CAPACITY),
            buf_b: SyncRam::new(CAPACITY),
            hist_lo: SyncRam::new(512),
            hist_hi: SyncRam::new(256),
            state: Default::default(),
            phase: Default::default(),
            i: Default::default(),
            j: Default::default(),
            key_reg: Default::default(),
            entry_reg: Default::default(),
            ahead: Default::default(),
            key_ahead: Default::default(),
            acc_lo: Default::default(),
            acc_hi: Default::default(),
            done_reg: Default::default(),
            last: Default::default(),
            is_last: Default::default(),
            next_i: Default::default(),
            key: Default::default(),
            j_prev: Default::default(),
            key_mask: Constant::new(0x1FFFFu64.to_bits()),
            one10: Constant::new(1u64.to_bits()),
            one11: Constant::new(1u64.to_bits()),
            zero10: Constant::new(0u64.to_bits()),
            zero11: Constant::new(0u64.to_bits()),
            j_clear_end: Constant::new(511u64.to_bits()),
            j_prefix_end: Constant::new(512u64.to_bits()),
            hi_buckets: Constant::new(256u64.to_bits()),
            last_word: Constant::new((CAPACITY as u64 - 1).to_bits()),
        }
    }
}

impl Logic for Sorter {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self, clock, state, phase, i, j, key_reg, entry_reg, ahead, key_ahead, acc_lo, acc_hi,
            done_reg, last
        );
        clock!(self, clock, wram, buf_a, buf_b, hist_lo, hist_hi);
        self.last.d.next = self.samples.val() - self.one11.val();
        // the last entry is M - 1, or the last word when M exceeds the capacity
        self.is_last.next = (bit_cast::<SAMPLE_COUNT_BITS, SAMPLE_INDEX_BITS>(self.i.q.val())
            == self.last.q.val())
            | (self.i.q.val() == self.last_word.val());
        self.next_i.next = self.i.q.val() + self.one10.val();
        self.key.next = self.wram.read_data.val() ^ self.key_mask.val();
        self.j_prev.next = self.j.q.val() - self.one10.val();
        // weight writes from outside; results read from buffer B
        self.wram.write_address.next = self.w_addr.val();
        self.wram.write_data.next = self.w_data.val();
        self.wram.write_enable.next = self.w_we.val();
        self.buf_b.read_address.next = self.rank.val();
        self.index.next = self.buf_b.read_data.val().get_bits::<SAMPLE_INDEX_BITS>(17);
        self.weight.next =
            self.buf_b.read_data.val().get_bits::<RATIO_BITS>(0) ^ self.key_mask.val();
        // defaults: no internal writes, reads at the current entry
        self.wram.read_address.next = self.i.q.val();
        self.buf_a.read_address.next = self.i.q.val();
        self.buf_a.write_address.next = self.zero10.val();
        self.buf_a.write_data.next = self.entry_reg.q.val();
        self.buf_a.write_enable.next = false;
        self.buf_b.write_address.next = self.zero10.val();
        self.buf_b.write_data.next = self.entry_reg.q.val();
        self.buf_b.write_enable.next = false;
        self.hist_lo.read_address.next = self.key_ahead.q.val().get_bits::<LOW_DIGIT_BITS>(0);
        self.hist_hi.read_address.next = self.key_ahead.q.val().get_bits::<HIGH_DIGIT_BITS>(9);
        self.hist_lo.write_address.next = self.key_reg.q.val().get_bits::<LOW_DIGIT_BITS>(0);
        self.hist_hi.write_address.next = self.key_reg.q.val().get_bits::<HIGH_DIGIT_BITS>(9);
        self.hist_lo.write_data.next = self.hist_lo.read_data.val() + self.one11.val();
        self.hist_hi.write_data.next = self.hist_hi.read_data.val() + self.one11.val();
        self.hist_lo.write_enable.next = false;
        self.hist_hi.write_enable.next = false;
        self.done_reg.d.next = false;
        self.busy.next = self.state.q.val() != SortState::Idle;
        self.done.next = self.done_reg.q.val();
        match self.state.q.val() {
            SortState::Idle => {
                if self.start.val() {
                    self.j.d.next = self.zero10.val();
                    if self.samples.val() == self.zero11.val() {
                        // nothing to sort
                        self.state.d.next = SortState::Finish;
                    } else {
                        self.state.d.next = SortState::Clear;
                    }
                }
            }
            SortState::Clear => {
                self.hist_lo.write_address.next = self.j.q.val().get_bits::<LOW_DIGIT_BITS>(0);
                self.hist_hi.write_address.next = self.j.q.val().get_bits::<HIGH_DIGIT_BITS>(0);
                self.hist_lo.write_data.next = self.zero11.val();
                self.hist_hi.write_data.next = self.zero11.val();
                self.hist_lo.write_enable.next = true;
                self.hist_hi.write_enable.next = true;
                self.j.d.next = self.j.q.val() + self.one10.val();
                if self.j.q.val() == self.j_clear_end.val() {
                    // entry 0's weight is read now
                    self.wram.read_address.next = self.zero10.val();
                    self.i.d.next = self.zero10.val();
                    self.phase.d.next = false;
                    self.state.d.next = SortState::PrimeCount;
                }
            }
            SortState::PrimeCount => {
                self.key_ahead.d.next = self.key.val();
                self.wram.read_address.next = self.next_i.val();
                self.state.d.next = SortState::Count;
            }
            SortState::Count => {
                // key i is in `key_ahead` (both histogram words of it are read now); key i + 1
                // is read meanwhile, into `key_ahead` at phase 1
                self.wram.read_address.next = self.next_i.val();
                if !self.phase.q.val() {
                    self.key_reg.d.next = self.key_ahead.q.val();
                    self.phase.d.next = true;
                } else {
                    self.key_ahead.d.next = self.key.val();
                    self.hist_lo.write_enable.next = true;
                    self.hist_hi.write_enable.next = true;
                    self.phase.d.next = false;
                    if self.is_last.val() {
                        self.j.d.next = self.zero10.val();
                        self.acc_lo.d.next = self.zero11.val();
                        self.acc_hi.d.next = self.zero11.val();
                        self.state.d.next = SortState::Prefix;
                    } else {
                        self.i.d.next = self.next_i.val();
                    }
                }
            }
            SortState::Prefix => {
                // read bucket j while bucket j - 1 (read the clock before) takes its offset
                self.hist_lo.read_address.next = self.j.q.val().get_bits::<LOW_DIGIT_BITS>(0);
                self.hist_hi.read_address.next = self.j.q.val().get_bits::<HIGH_DIGIT_BITS>(0);
                self.hist_lo.write_address.next = self.j_prev.val().get_bits::<LOW_DIGIT_BITS>(0);
                self.hist_hi.write_address.next = self.j_prev.val().get_bits::<HIGH_DIGIT_BITS>(0);
                self.hist_lo.write_data.next = self.acc_lo.q.val();
                self.hist_hi.write_data.next = self.acc_hi.q.val();
                if self.j.q.val() != self.zero10.val() {
                    self.hist_lo.write_enable.next = true;
                    self.acc_lo.d.next = self.acc_lo.q.val() + self.hist_lo.read_data.val();
                    if self.j_prev.val() < self.hi_buckets.val() {
                        self.hist_hi.write_enable.next = true;
                        self.acc_hi.d.next = self.acc_hi.q.val() + self.hist_hi.read_data.val();
                    }
                }
                self.j.d.next = self.j.q.val() + self.one10.val();
                if self.j.q.val() == self.j_prefix_end.val() {
                    self.wram.read_address.next = self.zero10.val();
                    self.i.d.next = self.zero10.val();
                    self.phase.d.next = false;
                    self.state.d.next = SortState::PrimeLo;
                }
            }
            SortState::PrimeLo => {
                self.key_ahead.d.next = self.key.val();
                self.wram.read_address.next = self.next_i.val();
                self.state.d.next = SortState::ScatterLo;
            }
            SortState::ScatterLo => {
                self.wram.read_address.next = self.next_i.val();
                if !self.phase.q.val() {
                    self.key_reg.d.next = self.key_ahead.q.val();
                    self.phase.d.next = true;
                } else {
                    self.key_ahead.d.next = self.key.val();
                    // the offset of the key's low digit: place the entry, bump the offset
                    self.buf_a.write_address.next = self
                        .hist_lo
                        .read_data
                        .val()
                        .get_bits::<SAMPLE_INDEX_BITS>(0);
                    self.buf_a.write_data.next =
                        (bit_cast::<ENTRY_BITS, SAMPLE_INDEX_BITS>(self.i.q.val()) << 17)
                            | bit_cast::<ENTRY_BITS, RATIO_BITS>(self.key_reg.q.val());
                    self.buf_a.write_enable.next = true;
                    self.hist_lo.write_enable.next = true;
                    self.phase.d.next = false;
                    if self.is_last.val() {
                        self.state.d.next = SortState::Turn;
                    } else {
                        self.i.d.next = self.next_i.val();
                    }
                }
            }
            SortState::Turn => {
                self.buf_a.read_address.next = self.zero10.val();
                self.i.d.next = self.zero10.val();
                self.phase.d.next = false;
                self.state.d.next = SortState::PrimeHi;
            }
            SortState::PrimeHi => {
                self.ahead.d.next = self.buf_a.read_data.val();
                self.buf_a.read_address.next = self.next_i.val();
                self.state.d.next = SortState::ScatterHi;
            }
            SortState::ScatterHi => {
                // entry i is in `ahead`; entry i + 1 is read meanwhile, into `ahead` at phase 1
                self.buf_a.read_address.next = self.next_i.val();
                self.hist_hi.read_address.next = self.ahead.q.val().get_bits::<HIGH_DIGIT_BITS>(9);
                self.hist_hi.write_address.next =
                    self.entry_reg.q.val().get_bits::<HIGH_DIGIT_BITS>(9);
                if !self.phase.q.val() {
                    self.entry_reg.d.next = self.ahead.q.val();
                    self.phase.d.next = true;
                } else {
                    self.ahead.d.next = self.buf_a.read_data.val();
                    self.buf_b.write_address.next = self
                        .hist_hi
                        .read_data
                        .val()
                        .get_bits::<SAMPLE_INDEX_BITS>(0);
                    self.buf_b.write_enable.next = true;
                    self.hist_hi.write_enable.next = true;
                    self.phase.d.next = false;
                    if self.is_last.val() {
                        self.state.d.next = SortState::Finish;
                    } else {
                        self.i.d.next = self.next_i.val();
                    }
                }
            }
            SortState::Finish => {
                self.done_reg.d.next = true;
                self.state.d.next = SortState::Idle;
            }
        }
        if self.reset.val() {
            self.done_reg.d.next = false;
            self.state.d.next = SortState::Idle;
        }
    }
}

/// The sorter's Verilog module.
pub const MODULE: &str = "grip_sorter";

/// The sorter's Verilog, top module [`MODULE`].
pub fn verilog() -> String {
    let mut uut = Sorter::default();
    uut.connect_all();
    crate::emit::verilog_named(&uut, MODULE)
}
