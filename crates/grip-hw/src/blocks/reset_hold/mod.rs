//! The reset hold: the accelerator's reset and abort, turned into the units' resets. `aresetn`
//! (AXI, active low) is registered first (`in_reset`, so that the reset's fanout starts at a
//! flip-flop); `in_reset` or an abort (`abort_req`) loads the hold with [`RESET_HOLD_CLOCKS`], which counts
//! down to 0. While it lasts every unit is reset, through registered copies a clock later: the
//! controller's (`unit_reset`), one kept copy per raster core and one for each of the weight
//! unit, the sorter and the resampler (`sampling_reset`, bits 0, 1, 2), so that no net carries the
//! whole design's reset (`docs/timing.md`, "Nets").
//!
//! The AXI channels may be valid or ready only while neither `aresetn` nor its registered copy
//! is low (`axi_live`): the registered reset still drops a response taken in its last clock.

pub mod cosim;

use crate::construct::defaults;
use crate::prim::kept_copies::KeptCopies;
use rust_hdl::prelude::*;

/// Clocks a reset or an abort holds every unit idle: longer than the deepest pipeline, so that
/// nothing started before it is still under way after it (the accelerator's test beside it).
pub const RESET_HOLD_CLOCKS: u64 = 64;
/// Bits of the hold's count, 0..=[`RESET_HOLD_CLOCKS`].
pub const HOLD_BITS: usize = 7;
const _: () = assert!(RESET_HOLD_CLOCKS < 1 << HOLD_BITS);
/// The sampling units' reset copies: the weight unit, the sorter, the resampler.
pub const SAMPLING_COPIES: usize = 3;

#[derive(LogicBlock)]
pub struct ResetHold {
    pub clock: Signal<In, Clock>,
    /// AXI ARESETn: active low, synchronous to `clock`.
    pub aresetn: Signal<In, Bit>,
    /// CONTROL's abort bit, written.
    pub abort_req: Signal<In, Bit>,
    /// `aresetn` low, a clock earlier.
    pub in_reset: Signal<Out, Bit>,
    /// Neither `aresetn` nor `in_reset` is low.
    pub axi_live: Signal<Out, Bit>,
    /// The hold lasts.
    pub holding: Signal<Out, Bit>,
    /// `holding` a clock earlier: the controller's copy, one per core, the sampling units'.
    pub unit_reset: Signal<Out, Bit>,
    pub core_reset: Vec<Signal<Out, Bit>>,
    pub sampling_reset: Signal<Out, Bits<SAMPLING_COPIES>>,
    in_reset_q: DFF<Bit>,
    /// Clocks left of the hold.
    hold: DFF<Bits<HOLD_BITS>>,
    unit_q: DFF<Bit>,
    core_q: Vec<KeptCopies<1>>,
    sampling_q: KeptCopies<SAMPLING_COPIES>,
    hold_clocks: Constant<Bits<HOLD_BITS>>,
    zero: Constant<Bits<HOLD_BITS>>,
    one: Constant<Bits<HOLD_BITS>>,
}

impl ResetHold {
    /// The hold of an accelerator of `cores` raster cores.
    pub fn new(cores: usize) -> Self {
        ResetHold {
            clock: Default::default(),
            aresetn: Default::default(),
            abort_req: Default::default(),
            in_reset: Default::default(),
            axi_live: Default::default(),
            holding: Default::default(),
            unit_reset: Default::default(),
            core_reset: defaults(cores),
            sampling_reset: Default::default(),
            in_reset_q: Default::default(),
            hold: Default::default(),
            unit_q: Default::default(),
            core_q: defaults(cores),
            sampling_q: Default::default(),
            hold_clocks: Constant::new(RESET_HOLD_CLOCKS.to_bits()),
            zero: Constant::new(0u64.to_bits()),
            one: Constant::new(1u64.to_bits()),
        }
    }
}

impl Logic for ResetHold {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clock, in_reset_q, hold, unit_q);
        self.sampling_q.clock.next = self.clock.val();
        for i in 0..self.core_q.len() {
            self.core_q[i].clock.next = self.clock.val();
        }
        self.in_reset_q.d.next = !self.aresetn.val();
        self.in_reset.next = self.in_reset_q.q.val();
        self.axi_live.next = self.aresetn.val() & !self.in_reset_q.q.val();
        self.holding.next = self.hold.q.val() != self.zero.val();
        if self.in_reset_q.q.val() | self.abort_req.val() {
            self.hold.d.next = self.hold_clocks.val();
        } else if self.holding.val() {
            self.hold.d.next = self.hold.q.val() - self.one.val();
        }
        self.unit_q.d.next = self.holding.val();
        self.unit_reset.next = self.unit_q.q.val();
        self.sampling_q.d.next = self.holding.val();
        self.sampling_reset.next = self.sampling_q.q.val();
        for i in 0..self.core_q.len() {
            self.core_q[i].d.next = self.holding.val();
            self.core_reset[i].next = self.core_q[i].q.val().any();
        }
    }
}

/// The reset hold's Verilog module, and the core count its bench is built for.
pub const MODULE: &str = "grip_reset_hold";
pub const BENCH_CORES: usize = 3;

/// The reset hold's Verilog (for [`BENCH_CORES`] cores), top module [`MODULE`].
pub fn verilog() -> String {
    let mut uut = ResetHold::new(BENCH_CORES);
    uut.connect_all();
    crate::emit::verilog_named(&uut, MODULE)
}
