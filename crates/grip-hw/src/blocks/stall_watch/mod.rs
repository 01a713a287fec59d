//! The stall watch: the controller's stall rule, `grip_model::sampling::StallWatch`. A run's
//! `start` takes the patience and the minimum gain and clears the reference weight and the count
//! of stale iterations; each iteration's `check` takes the best-so-far weight `best`: strictly
//! above `reference + min_gain` it becomes the reference and the count goes to 0, otherwise the
//! count rises (up to [`MAX_PATIENCE`]). `stalls` says, for the `best` on its input, whether the
//! check it is taken by would be the patience-th stale one in a row (never with patience 0).
//!
//! `reference + min_gain` and whether one more stale iteration reaches the patience are
//! registered, so that `stalls` is one compare and an AND: a `check` must come at least
//! [`SETTLE_CLOCKS`] clocks after the `start` or the `check` before it (the controller's come
//! thousands of clocks apart).

pub mod cosim;

use grip_model::fixed::{MAX_PATIENCE, PATIENCE_BITS, RATIO_BITS};
use rust_hdl::prelude::*;

/// Clocks from a `start` or a `check` to the next `check`.
pub const SETTLE_CLOCKS: usize = 2;
/// `reference + min_gain`: up to 2.0 in Q1.16.
const THRESHOLD_BITS: usize = RATIO_BITS + 1;
/// The count plus one, up to 256.
const COUNT_PLUS_BITS: usize = PATIENCE_BITS + 1;

#[derive(LogicBlock)]
pub struct StallWatch {
    pub clock: Signal<In, Clock>,
    /// A run starts: take `patience` and `min_gain`, clear the reference and the count.
    pub start: Signal<In, Bit>,
    /// An iteration ends: take `best`.
    pub check: Signal<In, Bit>,
    /// The run's best-so-far weight, Q1.16.
    pub best: Signal<In, Bits<RATIO_BITS>>,
    /// Stale iterations in a row that stop a run (0: never), taken with `start`.
    pub patience: Signal<In, Bits<PATIENCE_BITS>>,
    /// The rise of the best weight that counts as progress, Q1.16, taken with `start`.
    pub min_gain: Signal<In, Bits<RATIO_BITS>>,
    /// A check of `best` now would stop the run.
    pub stalls: Signal<Out, Bit>,
    run_patience: DFF<Bits<PATIENCE_BITS>>,
    run_gain: DFF<Bits<RATIO_BITS>>,
    reference: DFF<Bits<RATIO_BITS>>,
    stale: DFF<Bits<PATIENCE_BITS>>,
    /// `reference + min_gain`, a clock after either.
    threshold: DFF<Bits<THRESHOLD_BITS>>,
    /// One more stale iteration reaches a non-zero patience, a clock after the count.
    one_more_stops: DFF<Bit>,
    progress: Signal<Local, Bit>,
    stale_plus: Signal<Local, Bits<COUNT_PLUS_BITS>>,
    zero_p: Constant<Bits<PATIENCE_BITS>>,
    one_p: Constant<Bits<PATIENCE_BITS>>,
    max_p: Constant<Bits<PATIENCE_BITS>>,
    zero_w: Constant<Bits<RATIO_BITS>>,
}

impl Default for StallWatch {
    fn default() -> Self {
        StallWatch {
            clock: Default::default(),
            start: Default::default(),
            check: Default::default(),
            best: Default::default(),
            patience: Default::default(),
            min_gain: Default::default(),
            stalls: Default::default(),
            run_patience: Default::default(),
            run_gain: Default::default(),
            reference: Default::default(),
            stale: Default::default(),
            threshold: Default::default(),
            one_more_stops: Default::default(),
            progress: Default::default(),
            stale_plus: Default::default(),
            zero_p: Constant::new(0u64.to_bits()),
            one_p: Constant::new(1u64.to_bits()),
            max_p: Constant::new(u64::from(MAX_PATIENCE).to_bits()),
            zero_w: Constant::new(0u64.to_bits()),
        }
    }
}

impl Logic for StallWatch {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self,
            clock,
            run_patience,
            run_gain,
            reference,
            stale,
            threshold,
            one_more_stops
        );
        self.threshold.d.next = bit_cast::<THRESHOLD_BITS, RATIO_BITS>(self.reference.q.val())
            + bit_cast::<THRESHOLD_BITS, RATIO_BITS>(self.run_gain.q.val());
        self.stale_plus.next = bit_cast::<COUNT_PLUS_BITS, PATIENCE_BITS>(self.stale.q.val())
            + bit_cast::<COUNT_PLUS_BITS, PATIENCE_BITS>(self.one_p.val());
        self.one_more_stops.d.next = (self.run_patience.q.val() != self.zero_p.val())
            & (self.stale_plus.val()
                >= bit_cast::<COUNT_PLUS_BITS, PATIENCE_BITS>(self.run_patience.q.val()));
        self.progress.next =
            bit_cast::<THRESHOLD_BITS, RATIO_BITS>(self.best.val()) > self.threshold.q.val();
        self.stalls.next = !self.progress.val() & self.one_more_stops.q.val();
        if self.check.val() {
            if self.progress.val() {
                self.reference.d.next = self.best.val();
                self.stale.d.next = self.zero_p.val();
            } else if self.stale.q.val() != self.max_p.val() {
                self.stale.d.next = self.stale.q.val() + self.one_p.val();
            }
        }
        if self.start.val() {
            self.run_patience.d.next = self.patience.val();
            self.run_gain.d.next = self.min_gain.val();
            self.reference.d.next = self.zero_w.val();
            self.stale.d.next = self.zero_p.val();
        }
    }
}

/// The stall watch's Verilog module.
pub const MODULE: &str = "grip_stall_watch";

/// The stall watch's Verilog, top module [`MODULE`].
pub fn verilog() -> String {
    let mut uut = StallWatch::default();
    uut.connect_all();
    crate::emit::verilog_named(&uut, MODULE)
}
