//! The best pose: the run's best-so-far sample, `grip_model::sampling::FixedEngine::run`'s
//! `best`. The run's highest weight wins; within an iteration an equal weight of a lower sample
//! index replaces it too (the model takes the lowest index among an iteration's highest), but an
//! equal weight never replaces a best of an earlier iteration.
//!
//! The controller weighs the samples one at a time: `weighed` brings a weight and its sample
//! index, and the compare decides at once; the sample's pose (six fields, 25 and 16 bits) is
//! copied the clock after, when it is on the sample buffer's read port (the controller's
//! `Record`). The copy's enable is that decision registered, so no state decode reaches the
//! 123 pose registers' enables. `clear` starts a run (no best yet), `next_iteration` ends the
//! current iteration's ties.

pub mod cosim;

use grip_model::fixed::{ANGLE_BITS, RATIO_BITS, SAMPLE_INDEX_BITS, TRANSLATION_BITS};
use rust_hdl::prelude::*;

#[derive(LogicBlock, Default)]
pub struct BestPose {
    pub clock: Signal<In, Clock>,
    /// Synchronous reset (active high): a decided copy is dropped.
    pub reset: Signal<In, Bit>,
    /// A run starts: nothing is the best yet.
    pub clear: Signal<In, Bit>,
    /// An iteration ends: its best is of an earlier iteration from now on.
    pub next_iteration: Signal<In, Bit>,
    /// A sample is weighed: its weight (Q1.16) and index.
    pub weighed: Signal<In, Bit>,
    pub weight: Signal<In, Bits<RATIO_BITS>>,
    pub slot: Signal<In, Bits<SAMPLE_INDEX_BITS>>,
    /// The sample's pose, the clock after its `weighed`: copied when it is the new best.
    pub tx: Signal<In, Bits<TRANSLATION_BITS>>,
    pub ty: Signal<In, Bits<TRANSLATION_BITS>>,
    pub tz: Signal<In, Bits<TRANSLATION_BITS>>,
    pub roll: Signal<In, Bits<ANGLE_BITS>>,
    pub pitch: Signal<In, Bits<ANGLE_BITS>>,
    pub yaw: Signal<In, Bits<ANGLE_BITS>>,
    /// The best weight and pose (the pose from two clocks after its `weighed`).
    pub best_weight: Signal<Out, Bits<RATIO_BITS>>,
    pub best_tx: Signal<Out, Bits<TRANSLATION_BITS>>,
    pub best_ty: Signal<Out, Bits<TRANSLATION_BITS>>,
    pub best_tz: Signal<Out, Bits<TRANSLATION_BITS>>,
    pub best_roll: Signal<Out, Bits<ANGLE_BITS>>,
    pub best_pitch: Signal<Out, Bits<ANGLE_BITS>>,
    pub best_yaw: Signal<Out, Bits<ANGLE_BITS>>,
    /// Some sample was weighed in this run.
    have: DFF<Bit>,
    /// The best is of this iteration (`slot_q` is its index).
    now: DFF<Bit>,
    slot_q: DFF<Bits<SAMPLE_INDEX_BITS>>,
    weight_q: DFF<Bits<RATIO_BITS>>,
    /// The sample weighed a clock ago is the new best: its pose is copied now.
    better: DFF<Bit>,
    tx_q: DFF<Bits<TRANSLATION_BITS>>,
    ty_q: DFF<Bits<TRANSLATION_BITS>>,
    tz_q: DFF<Bits<TRANSLATION_BITS>>,
    roll_q: DFF<Bits<ANGLE_BITS>>,
    pitch_q: DFF<Bits<ANGLE_BITS>>,
    yaw_q: DFF<Bits<ANGLE_BITS>>,
    beats: Signal<Local, Bit>,
}

impl Logic for BestPose {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self, clock, have, now, slot_q, weight_q, better, tx_q, ty_q, tz_q, roll_q, pitch_q,
            yaw_q
        );
        self.beats.next = !self.have.q.val()
            | (self.weight.val() > self.weight_q.q.val())
            | ((self.weight.val() == self.weight_q.q.val())
                & self.now.q.val()
                & (self.slot.val() < self.slot_q.q.val()));
        self.better.d.next = self.weighed.val() & self.beats.val();
        if self.weighed.val() & self.beats.val() {
            self.have.d.next = true;
            self.now.d.next = true;
            self.slot_q.d.next = self.slot.val();
            self.weight_q.d.next = self.weight.val();
        }
        // the wide copies a clock after the weight
        if self.better.q.val() {
            self.tx_q.d.next = self.tx.val();
            self.ty_q.d.next = self.ty.val();
            self.tz_q.d.next = self.tz.val();
            self.roll_q.d.next = self.roll.val();
            self.pitch_q.d.next = self.pitch.val();
            self.yaw_q.d.next = self.yaw.val();
        }
        if self.next_iteration.val() {
            self.now.d.next = false;
        }
        if self.clear.val() {
            self.have.d.next = false;
            self.now.d.next = false;
        }
        if self.reset.val() {
            self.better.d.next = false;
        }
        self.best_weight.next = self.weight_q.q.val();
        self.best_tx.next = self.tx_q.q.val();
        self.best_ty.next = self.ty_q.q.val();
        self.best_tz.next = self.tz_q.q.val();
        self.best_roll.next = self.roll_q.q.val();
        self.best_pitch.next = self.pitch_q.q.val();
        self.best_yaw.next = self.yaw_q.q.val();
    }
}

/// The best pose's Verilog module.
pub const MODULE: &str = "grip_best_pose";

/// The best pose's Verilog, top module [`MODULE`].
pub fn verilog() -> String {
    let mut uut = BestPose::default();
    uut.connect_all();
    crate::emit::verilog_named(&uut, MODULE)
}
