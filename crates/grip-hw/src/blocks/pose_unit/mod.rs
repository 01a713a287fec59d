//! The pose-to-rotation unit for one pose per sample: exactly `grip_model::pose::rotation_q16`
//! (the products in the model's order, each `mul_q16`), on one sine/cosine unit and one DSP48E2
//! used in turn. The raster core needs R once per sample (tens of thousands of clocks), so the
//! fully pipelined `PoseRotation` (six table copies, 14 DSPs) is not worth its resources there.
//!
//! Schedule (clocks after `start`): the sines and cosines of roll, pitch, yaw at 2, 3, 4; the 14
//! products issued one per clock from 5 (level one: `cy sp`, `sy sp` first, so the level-two
//! products `(cy sp) sr`, ... can follow at 8); the sums at [`LAST_STEP`]; R on the outputs and
//! `busy` low [`CYCLES`] clocks after the start clock.

pub mod bus;
pub mod cosim;
pub mod mul_q16;
pub mod sincos;

use self::mul_q16::MulQ16;
use self::sincos::SinCos;
use bus::RotationOut;
use grip_model::fixed::{ANGLE_BITS, TRIG_BITS};
use rust_hdl::prelude::*;

/// The step of the sums.
pub const LAST_STEP: u64 = 21;
/// Clocks from the start clock to the clock R is on the outputs (and `busy` is low).
pub const CYCLES: u64 = LAST_STEP + 2;
/// Width of the schedule's step counter.
const STEP_BITS: usize = 5;
const _: () = assert!(LAST_STEP < 1 << STEP_BITS);

#[derive(LogicBlock)]
pub struct PoseRotationSeq {
    pub clock: Signal<In, Clock>,
    /// Synchronous reset (active high): back to idle.
    pub reset: Signal<In, Bit>,
    /// Compute R for these angles (taken when not busy).
    pub start: Signal<In, Bit>,
    /// Binary angles, 65536 per turn.
    pub roll: Signal<In, Bits<ANGLE_BITS>>,
    pub pitch: Signal<In, Bits<ANGLE_BITS>>,
    pub yaw: Signal<In, Bits<ANGLE_BITS>>,
    /// High from the clock after `start` until R is on the outputs.
    pub busy: Signal<Out, Bit>,
    /// R row-major, Q2.16, held until the next result.
    pub rotation: RotationOut,
    sincos: SinCos,
    mul: MulQ16,
    active: DFF<Bit>,
    step: DFF<Bits<STEP_BITS>>,
    l_roll: DFF<Bits<ANGLE_BITS>>,
    l_pitch: DFF<Bits<ANGLE_BITS>>,
    l_yaw: DFF<Bits<ANGLE_BITS>>,
    sr: DFF<Bits<TRIG_BITS>>,
    cr: DFF<Bits<TRIG_BITS>>,
    sp: DFF<Bits<TRIG_BITS>>,
    cp: DFF<Bits<TRIG_BITS>>,
    sy: DFF<Bits<TRIG_BITS>>,
    cy: DFF<Bits<TRIG_BITS>>,
    cysp: DFF<Bits<TRIG_BITS>>,
    sysp: DFF<Bits<TRIG_BITS>>,
    p00: DFF<Bits<TRIG_BITS>>,
    cyspsr: DFF<Bits<TRIG_BITS>>,
    cyspcr: DFF<Bits<TRIG_BITS>>,
    syspsr: DFF<Bits<TRIG_BITS>>,
    syspcr: DFF<Bits<TRIG_BITS>>,
    sycr: DFF<Bits<TRIG_BITS>>,
    sysr: DFF<Bits<TRIG_BITS>>,
    p10: DFF<Bits<TRIG_BITS>>,
    cycr: DFF<Bits<TRIG_BITS>>,
    cysr: DFF<Bits<TRIG_BITS>>,
    p21: DFF<Bits<TRIG_BITS>>,
    p22: DFF<Bits<TRIG_BITS>>,
    o_r00: DFF<Bits<TRIG_BITS>>,
    o_r01: DFF<Bits<TRIG_BITS>>,
    o_r02: DFF<Bits<TRIG_BITS>>,
    o_r10: DFF<Bits<TRIG_BITS>>,
    o_r11: DFF<Bits<TRIG_BITS>>,
    o_r12: DFF<Bits<TRIG_BITS>>,
    o_r20: DFF<Bits<TRIG_BITS>>,
    o_r21: DFF<Bits<TRIG_BITS>>,
    o_r22: DFF<Bits<TRIG_BITS>>,
    one5: Constant<Bits<STEP_BITS>>,
    zero5: Constant<Bits<STEP_BITS>>,
    last: Constant<Bits<STEP_BITS>>,
    s0: Constant<Bits<STEP_BITS>>,
    s1: Constant<Bits<STEP_BITS>>,
    s2: Constant<Bits<STEP_BITS>>,
    s3: Constant<Bits<STEP_BITS>>,
    s4: Constant<Bits<STEP_BITS>>,
    s5: Constant<Bits<STEP_BITS>>,
    s6: Constant<Bits<STEP_BITS>>,
    s7: Constant<Bits<STEP_BITS>>,
    s8: Constant<Bits<STEP_BITS>>,
    s9: Constant<Bits<STEP_BITS>>,
    s10: Constant<Bits<STEP_BITS>>,
    s11: Constant<Bits<STEP_BITS>>,
    s12: Constant<Bits<STEP_BITS>>,
    s13: Constant<Bits<STEP_BITS>>,
    s14: Constant<Bits<STEP_BITS>>,
    s15: Constant<Bits<STEP_BITS>>,
    s16: Constant<Bits<STEP_BITS>>,
    s17: Constant<Bits<STEP_BITS>>,
    s18: Constant<Bits<STEP_BITS>>,
    s19: Constant<Bits<STEP_BITS>>,
    s20: Constant<Bits<STEP_BITS>>,
    zero18: Constant<Bits<TRIG_BITS>>,
}

impl Default for PoseRotationSeq {
    fn default() -> Self {
        PoseRotationSeq {
            clock: Default::default(),
            reset: Default::default(),
            start: Default::default(),
            roll: Default::default(),
            pitch: Default::default(),
            yaw: Default::default(),
            busy: Default::default(),
            rotation: Default::default(),
            sincos: Default::default(),
            mul: Default::default(),
            active: Default::default(),
            step: Default::default(),
            l_roll: Default::default(),
            l_pitch: Default::default(),
            l_yaw: Default::default(),
            sr: Default::default(),
            cr: Default::default(),
            sp: Default::default(),
            cp: Default::default(),
            sy: Default::default(),
            cy: Default::default(),
            cysp: Default::default(),
            sysp: Default::default(),
            p00: Default::default(),
            cyspsr: Default::default(),
            cyspcr: Default::default(),
            syspsr: Default::default(),
            syspcr: Default::default(),
            sycr: Default::default(),
            sysr: Default::default(),
            p10: Default::default(),
            cycr: Default::default(),
            cysr: Default::default(),
            p21: Default::default(),
            p22: Default::default(),
            o_r00: Default::default(),
            o_r01: Default::default(),
            o_r02: Default::default(),
            o_r10: Default::default(),
            o_r11: Default::default(),
            o_r12: Default::default(),
            o_r20: Default::default(),
            o_r21: Default::default(),
            o_r22: Default::default(),
            one5: Constant::new(1u64.to_bits()),
            zero5: Constant::new(0u64.to_bits()),
            last: Constant::new(21u64.to_bits()),
            s0: Constant::new(0u64.to_bits()),
            s1: Constant::new(1u64.to_bits()),
            s2: Constant::new(2u64.to_bits()),
            s3: Constant::new(3u64.to_bits()),
            s4: Constant::new(4u64.to_bits()),
            s5: Constant::new(5u64.to_bits()),
            s6: Constant::new(6u64.to_bits()),
            s7: Constant::new(7u64.to_bits()),
            s8: Constant::new(8u64.to_bits()),
            s9: Constant::new(9u64.to_bits()),
            s10: Constant::new(10u64.to_bits()),
            s11: Constant::new(11u64.to_bits()),
            s12: Constant::new(12u64.to_bits()),
            s13: Constant::new(13u64.to_bits()),
            s14: Constant::new(14u64.to_bits()),
            s15: Constant::new(15u64.to_bits()),
            s16: Constant::new(16u64.to_bits()),
            s17: Constant::new(17u64.to_bits()),
            s18: Constant::new(18u64.to_bits()),
            s19: Constant::new(19u64.to_bits()),
            s20: Constant::new(20u64.to_bits()),
            zero18: Constant::new(0u64.to_bits()),
        }
    }
}

impl Logic for PoseRotationSeq {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self, clock, active, step, l_roll, l_pitch, l_yaw, sr, cr, sp, cp, sy, cy, cysp, sysp,
            p00, cyspsr, cyspcr, syspsr, syspcr, sycr, sysr, p10, cycr, cysr, p21, p22, o_r00,
            o_r01, o_r02, o_r10, o_r11, o_r12, o_r20, o_r21, o_r22
        );
        clock!(self, clock, sincos, mul);
        self.busy.next = self.active.q.val();
        if self.active.q.val() {
            self.step.d.next = self.step.q.val() + self.one5.val();
            if self.step.q.val() == self.last.val() {
                self.active.d.next = false;
            }
        } else if self.start.val() {
            self.l_roll.d.next = self.roll.val();
            self.l_pitch.d.next = self.pitch.val();
            self.l_yaw.d.next = self.yaw.val();
            self.step.d.next = self.zero5.val();
            self.active.d.next = true;
        }
        // the angles in turn into the sine/cosine unit (2 clocks)
        if self.step.q.val() == self.s0.val() {
            self.sincos.angle.next = self.l_roll.q.val();
        } else if self.step.q.val() == self.s1.val() {
            self.sincos.angle.next = self.l_pitch.q.val();
        } else {
            self.sincos.angle.next = self.l_yaw.q.val();
        }
        if self.active.q.val() & (self.step.q.val() == self.s2.val()) {
            self.sr.d.next = self.sincos.sin.val();
            self.cr.d.next = self.sincos.cos.val();
        }
        if self.active.q.val() & (self.step.q.val() == self.s3.val()) {
            self.sp.d.next = self.sincos.sin.val();
            self.cp.d.next = self.sincos.cos.val();
        }
        if self.active.q.val() & (self.step.q.val() == self.s4.val()) {
            self.sy.d.next = self.sincos.sin.val();
            self.cy.d.next = self.sincos.cos.val();
        }
        // one product per clock (2 clocks each)
        if self.step.q.val() == self.s5.val() {
            self.mul.a.next = self.cy.q.val();
            self.mul.b.next = self.sp.q.val();
        } else if self.step.q.val() == self.s6.val() {
            self.mul.a.next = self.sy.q.val();
            self.mul.b.next = self.sp.q.val();
        } else if self.step.q.val() == self.s7.val() {
            self.mul.a.next = self.cy.q.val();
            self.mul.b.next = self.cp.q.val();
        } else if self.step.q.val() == self.s8.val() {
            self.mul.a.next = self.cysp.q.val();
            self.mul.b.next = self.sr.q.val();
        } else if self.step.q.val() == self.s9.val() {
            self.mul.a.next = self.cysp.q.val();
            self.mul.b.next = self.cr.q.val();
        } else if self.step.q.val() == self.s10.val() {
            self.mul.a.next = self.sysp.q.val();
            self.mul.b.next = self.sr.q.val();
        } else if self.step.q.val() == self.s11.val() {
            self.mul.a.next = self.sysp.q.val();
            self.mul.b.next = self.cr.q.val();
        } else if self.step.q.val() == self.s12.val() {
            self.mul.a.next = self.sy.q.val();
            self.mul.b.next = self.cr.q.val();
        } else if self.step.q.val() == self.s13.val() {
            self.mul.a.next = self.sy.q.val();
            self.mul.b.next = self.sr.q.val();
        } else if self.step.q.val() == self.s14.val() {
            self.mul.a.next = self.sy.q.val();
            self.mul.b.next = self.cp.q.val();
        } else if self.step.q.val() == self.s15.val() {
            self.mul.a.next = self.cy.q.val();
            self.mul.b.next = self.cr.q.val();
        } else if self.step.q.val() == self.s16.val() {
            self.mul.a.next = self.cy.q.val();
            self.mul.b.next = self.sr.q.val();
        } else if self.step.q.val() == self.s17.val() {
            self.mul.a.next = self.cp.q.val();
            self.mul.b.next = self.sr.q.val();
        } else if self.step.q.val() == self.s18.val() {
            self.mul.a.next = self.cp.q.val();
            self.mul.b.next = self.cr.q.val();
        } else {
            self.mul.a.next = self.zero18.val();
            self.mul.b.next = self.zero18.val();
        }
        if self.active.q.val() & (self.step.q.val() == self.s7.val()) {
            self.cysp.d.next = self.mul.p.val();
        }
        if self.active.q.val() & (self.step.q.val() == self.s8.val()) {
            self.sysp.d.next = self.mul.p.val();
        }
        if self.active.q.val() & (self.step.q.val() == self.s9.val()) {
            self.p00.d.next = self.mul.p.val();
        }
        if self.active.q.val() & (self.step.q.val() == self.s10.val()) {
            self.cyspsr.d.next = self.mul.p.val();
        }
        if self.active.q.val() & (self.step.q.val() == self.s11.val()) {
            self.cyspcr.d.next = self.mul.p.val();
        }
        if self.active.q.val() & (self.step.q.val() == self.s12.val()) {
            self.syspsr.d.next = self.mul.p.val();
        }
        if self.active.q.val() & (self.step.q.val() == self.s13.val()) {
            self.syspcr.d.next = self.mul.p.val();
        }
        if self.active.q.val() & (self.step.q.val() == self.s14.val()) {
            self.sycr.d.next = self.mul.p.val();
        }
        if self.active.q.val() & (self.step.q.val() == self.s15.val()) {
            self.sysr.d.next = self.mul.p.val();
        }
        if self.active.q.val() & (self.step.q.val() == self.s16.val()) {
            self.p10.d.next = self.mul.p.val();
        }
        if self.active.q.val() & (self.step.q.val() == self.s17.val()) {
            self.cycr.d.next = self.mul.p.val();
        }
        if self.active.q.val() & (self.step.q.val() == self.s18.val()) {
            self.cysr.d.next = self.mul.p.val();
        }
        if self.active.q.val() & (self.step.q.val() == self.s19.val()) {
            self.p21.d.next = self.mul.p.val();
        }
        if self.active.q.val() & (self.step.q.val() == self.s20.val()) {
            self.p22.d.next = self.mul.p.val();
        }
        // the sums, as the model orders them
        if self.active.q.val() & (self.step.q.val() == self.last.val()) {
            self.o_r00.d.next = self.p00.q.val();
            self.o_r01.d.next = self.cyspsr.q.val() - self.sycr.q.val();
            self.o_r02.d.next = self.cyspcr.q.val() + self.sysr.q.val();
            self.o_r10.d.next = self.p10.q.val();
            self.o_r11.d.next = self.syspsr.q.val() + self.cycr.q.val();
            self.o_r12.d.next = self.syspcr.q.val() - self.cysr.q.val();
            self.o_r20.d.next = self.zero18.val() - self.sp.q.val();
            self.o_r21.d.next = self.p21.q.val();
            self.o_r22.d.next = self.p22.q.val();
        }
        self.rotation.r00.next = self.o_r00.q.val();
        self.rotation.r01.next = self.o_r01.q.val();
        self.rotation.r02.next = self.o_r02.q.val();
        self.rotation.r10.next = self.o_r10.q.val();
        self.rotation.r11.next = self.o_r11.q.val();
        self.rotation.r12.next = self.o_r12.q.val();
        self.rotation.r20.next = self.o_r20.q.val();
        self.rotation.r21.next = self.o_r21.q.val();
        self.rotation.r22.next = self.o_r22.q.val();
        if self.reset.val() {
            self.active.d.next = false;
        }
    }
}

/// The pose-to-rotation unit's Verilog module.
pub const MODULE: &str = "grip_pose_unit";

/// The pose-to-rotation unit's Verilog, top module [`MODULE`].
pub fn verilog() -> String {
    let mut uut = PoseRotationSeq::default();
    uut.connect_all();
    crate::emit::verilog_named(&uut, MODULE)
}
