//! The rotation bus: the pose unit's R (`grip_model::pose::rotation_q16`, row-major, Q2.16) as
//! the vertex unit and its camera point take it. [`RotationOut`] is the pose unit's side,
//! [`RotationIn`] the taking side; `RotationOut::join` connects one to the other,
//! `RotationIn::link` passes a taking port on to a sub-block.
//!
//! In the Verilog the bus is one port per entry, named by path: `rotation$r00` ...
//! `rotation$r22`.

use crate::prim::dsp_mul::{sext, wrap};
use grip_model::fixed::TRIG_BITS;
use rust_hdl::prelude::*;

/// R, driving side: held until the next result.
#[derive(LogicInterface, Default)]
#[join = "RotationIn"]
pub struct RotationOut {
    pub r00: Signal<Out, Bits<TRIG_BITS>>,
    pub r01: Signal<Out, Bits<TRIG_BITS>>,
    pub r02: Signal<Out, Bits<TRIG_BITS>>,
    pub r10: Signal<Out, Bits<TRIG_BITS>>,
    pub r11: Signal<Out, Bits<TRIG_BITS>>,
    pub r12: Signal<Out, Bits<TRIG_BITS>>,
    pub r20: Signal<Out, Bits<TRIG_BITS>>,
    pub r21: Signal<Out, Bits<TRIG_BITS>>,
    pub r22: Signal<Out, Bits<TRIG_BITS>>,
}

/// R, taking side (see [`RotationOut`]): held for a whole mesh.
#[derive(LogicInterface, Default)]
#[join = "RotationOut"]
pub struct RotationIn {
    pub r00: Signal<In, Bits<TRIG_BITS>>,
    pub r01: Signal<In, Bits<TRIG_BITS>>,
    pub r02: Signal<In, Bits<TRIG_BITS>>,
    pub r10: Signal<In, Bits<TRIG_BITS>>,
    pub r11: Signal<In, Bits<TRIG_BITS>>,
    pub r12: Signal<In, Bits<TRIG_BITS>>,
    pub r20: Signal<In, Bits<TRIG_BITS>>,
    pub r21: Signal<In, Bits<TRIG_BITS>>,
    pub r22: Signal<In, Bits<TRIG_BITS>>,
}

impl RotationOut {
    /// R as the bus holds it (in simulation).
    pub fn read(&self) -> [[i64; 3]; 3] {
        let e = |s: &Signal<Out, Bits<TRIG_BITS>>| sext(s.val().to_u64(), TRIG_BITS);
        [
            [e(&self.r00), e(&self.r01), e(&self.r02)],
            [e(&self.r10), e(&self.r11), e(&self.r12)],
            [e(&self.r20), e(&self.r21), e(&self.r22)],
        ]
    }
}

impl RotationIn {
    /// Drive the bus with the model's R (in simulation).
    pub fn drive(&mut self, r: &[[i64; 3]; 3]) {
        let e = |x: i64| wrap(x, TRIG_BITS).to_bits::<TRIG_BITS>();
        let [[r00, r01, r02], [r10, r11, r12], [r20, r21, r22]] = r.map(|row| row.map(e));
        self.r00.next = r00;
        self.r01.next = r01;
        self.r02.next = r02;
        self.r10.next = r10;
        self.r11.next = r11;
        self.r12.next = r12;
        self.r20.next = r20;
        self.r21.next = r21;
        self.r22.next = r22;
    }
}
