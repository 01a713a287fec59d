//! The vertex unit: `grip_model::raster::transform_vertex` for one vertex per clock, latency
//! [`LATENCY`] clocks.
//!
//! Stages (clock of a vertex entering at 0):
//! - 0..3: camera point `P = ((R v + 2^15) >> 16) + t` ([`CameraPoint`], nine DSP48E2).
//! - 3: near/far test `2^14 <= Z < 2^24`; the reciprocal `w = floor(2^38 / Z)` starts
//!   ([`Reciprocal`], 13 clocks); `fx X`, `(cx - 256 u0) Z` and their y twins start (wide
//!   multipliers, 2 clocks).
//! - 5: `U = fx X + (cx - 256 u0) Z`, `V` likewise (47-bit: |U| < 2^46).
//! - 6: guard band `-2^19 Z <= U, V < 2^19 Z` (offset-binary comparisons).
//! - 16: `U w` and `V w` start (47 x 26 bits; when the guard passes |U w| < 2^57, so the low 59
//!   product bits are exact).
//! - 18: `x = clamp((U w + 2^41) >> 42, -2^15, 2^15 - 1)`, `y` likewise; a vertex failing the
//!   near/far test gets `w = 0`, one failing either test `x = y = 0` and `visible = 0`, as the
//!   model's `ScreenVertex`.
//! - 19: outputs.
//!
//! Camera and frame inputs are held while a mesh streams through.

pub mod camera_point;
pub mod cosim;
pub mod reciprocal;

use self::camera_point::{CameraPoint, LATENCY as CAMERA_LATENCY, POINT_BITS};
use self::reciprocal::{Reciprocal, LATENCY as RECIP_LATENCY, Z_BITS as RECIP_Z_BITS};
use crate::blocks::pose_unit::bus::RotationIn;
use crate::prim::delay_line::{DelayBit, DelayLine};
use crate::prim::mul_wide::MulWide;
use grip_model::fixed::{
    FOCAL_BITS, ORIGIN_BITS, PRINCIPAL_BITS, RECIP_BITS, SUBPIXEL_BITS, TRANSLATION_BITS,
    VERTEX_BITS,
};
use rust_hdl::prelude::*;

/// Clocks from a vertex on the inputs to its screen vertex on the outputs.
pub const LATENCY: usize = 19;
// the delay lines below are sized for these stage latencies
const _: () = assert!(CAMERA_LATENCY == 3 && RECIP_LATENCY == 13);

/// A focal length as a signed multiplier operand.
const FOCAL_SIGNED_BITS: usize = FOCAL_BITS + 1;
/// `cx - 256 u0`, the principal point in the frame, two's complement.
const CENTRE_BITS: usize = PRINCIPAL_BITS + 1;
/// The reciprocal as a signed multiplier operand.
const RECIP_SIGNED_BITS: usize = RECIP_BITS + 1;
/// `U = fx X + (cx - 256 u0) Z` and `V`, two's complement (|U| < 2^46).
const PROJECTION_BITS: usize = 47;
/// The low bits of `U w` kept: exact when the guard band passes (|U w| < 2^57).
const SCALED_BITS: usize = 59;
/// `Z` below the far plane (`Z < 2^24`), the guard band's scale.
const GUARD_Z_BITS: usize = 24;
/// A window coordinate before the clamp, offset binary.
const UNCLAMPED_BITS: usize = SUBPIXEL_BITS + 1;

#[derive(LogicBlock)]
pub struct VertexUnit {
    pub clock: Signal<In, Clock>,
    /// A vertex this clock.
    pub in_valid: Signal<In, Bit>,
    /// Model vertex, 1/256 mm, 20-bit two's complement.
    pub vx: Signal<In, Bits<VERTEX_BITS>>,
    pub vy: Signal<In, Bits<VERTEX_BITS>>,
    pub vz: Signal<In, Bits<VERTEX_BITS>>,
    /// Rotation entries, row-major, Q2.16 (from the pose unit).
    pub rotation: RotationIn,
    /// Translation, 1/256 mm, 25-bit two's complement.
    pub tx: Signal<In, Bits<TRANSLATION_BITS>>,
    pub ty: Signal<In, Bits<TRANSLATION_BITS>>,
    pub tz: Signal<In, Bits<TRANSLATION_BITS>>,
    /// Focal lengths, Q.8 pixels (16 <= f < 4096).
    pub fx: Signal<In, Bits<FOCAL_BITS>>,
    pub fy: Signal<In, Bits<FOCAL_BITS>>,
    /// Principal point, Q.8 pixels (0 <= c <= 8192).
    pub cx: Signal<In, Bits<PRINCIPAL_BITS>>,
    pub cy: Signal<In, Bits<PRINCIPAL_BITS>>,
    /// The frame's top-left pixel in the full image.
    pub u0: Signal<In, Bits<ORIGIN_BITS>>,
    pub v0: Signal<In, Bits<ORIGIN_BITS>>,
    /// The screen vertex of the vertex of `LATENCY` clocks earlier.
    pub out_valid: Signal<Out, Bit>,
    /// Window coordinates in 1/16 pixel, 16-bit two's complement.
    pub x: Signal<Out, Bits<SUBPIXEL_BITS>>,
    pub y: Signal<Out, Bits<SUBPIXEL_BITS>>,
    /// floor(2^38 / Z) (0 when the near/far test failed).
    pub w: Signal<Out, Bits<RECIP_BITS>>,
    /// Camera Z, 1/256 mm, 26-bit two's complement.
    pub z: Signal<Out, Bits<POINT_BITS>>,
    /// Passed the near/far and guard-band tests.
    pub visible: Signal<Out, Bit>,
    camera: CameraPoint,
    recip: Reciprocal,
    mul_fx: MulWide<FOCAL_SIGNED_BITS, POINT_BITS, PROJECTION_BITS>,
    mul_cxz: MulWide<CENTRE_BITS, POINT_BITS, PROJECTION_BITS>,
    mul_fy: MulWide<FOCAL_SIGNED_BITS, POINT_BITS, PROJECTION_BITS>,
    mul_cyz: MulWide<CENTRE_BITS, POINT_BITS, PROJECTION_BITS>,
    mul_uw: MulWide<PROJECTION_BITS, RECIP_SIGNED_BITS, SCALED_BITS>,
    mul_vw: MulWide<PROJECTION_BITS, RECIP_SIGNED_BITS, SCALED_BITS>,
    ccx: Signal<Local, Bits<CENTRE_BITS>>,
    ccy: Signal<Local, Bits<CENTRE_BITS>>,
    z_biased: Signal<Local, Bits<POINT_BITS>>,
    z_ok: Signal<Local, Bit>,
    u_reg: DFF<Bits<PROJECTION_BITS>>,
    v_reg: DFF<Bits<PROJECTION_BITS>>,
    limit: Signal<Local, Bits<PROJECTION_BITS>>,
    low_bound: Signal<Local, Bits<PROJECTION_BITS>>,
    high_bound: Signal<Local, Bits<PROJECTION_BITS>>,
    u_biased: Signal<Local, Bits<PROJECTION_BITS>>,
    v_biased: Signal<Local, Bits<PROJECTION_BITS>>,
    guard_reg: DFF<Bit>,
    x_round: Signal<Local, Bits<SCALED_BITS>>,
    y_round: Signal<Local, Bits<SCALED_BITS>>,
    x_wide: Signal<Local, Bits<UNCLAMPED_BITS>>,
    y_wide: Signal<Local, Bits<UNCLAMPED_BITS>>,
    x_clamped: Signal<Local, Bits<SUBPIXEL_BITS>>,
    y_clamped: Signal<Local, Bits<SUBPIXEL_BITS>>,
    x_reg: DFF<Bits<SUBPIXEL_BITS>>,
    y_reg: DFF<Bits<SUBPIXEL_BITS>>,
    w_reg: DFF<Bits<RECIP_BITS>>,
    z_reg: DFF<Bits<POINT_BITS>>,
    visible_reg: DFF<Bit>,
    // what travels beside the long units (clock 3 -> 18, 3 -> 6, 7 -> 18, 6 -> 16, 16 -> 18)
    z_ok_line: DelayBit<15>,
    z_line: DelayLine<POINT_BITS, 15>,
    z_guard_line: DelayLine<POINT_BITS, 3>,
    guard_line: DelayBit<11>,
    u_line: DelayLine<PROJECTION_BITS, 10>,
    v_line: DelayLine<PROJECTION_BITS, 10>,
    w_line: DelayLine<RECIP_BITS, 2>,
    valid_line: DelayBit<LATENCY>,
    z_near: Constant<Bits<POINT_BITS>>,
    z_far: Constant<Bits<POINT_BITS>>,
    z_safe: Constant<Bits<RECIP_Z_BITS>>,
    sign26: Constant<Bits<POINT_BITS>>,
    sign47: Constant<Bits<PROJECTION_BITS>>,
    half42: Constant<Bits<SCALED_BITS>>,
    sign17: Constant<Bits<UNCLAMPED_BITS>>,
    x_max_biased: Constant<Bits<UNCLAMPED_BITS>>,
    x_min_biased: Constant<Bits<UNCLAMPED_BITS>>,
    x_max: Constant<Bits<SUBPIXEL_BITS>>,
    x_min: Constant<Bits<SUBPIXEL_BITS>>,
    zero16: Constant<Bits<SUBPIXEL_BITS>>,
    zero25: Constant<Bits<RECIP_BITS>>,
}

impl Default for VertexUnit {
    fn default() -> Self {
        VertexUnit {
            clock: Default::default(),
            in_valid: Default::default(),
            vx: Default::default(),
            vy: Default::default(),
            vz: Default::default(),
            rotation: Default::default(),
            tx: Default::default(),
            ty: Default::default(),
            tz: Default::default(),
            fx: Default::default(),
            fy: Default::default(),
            cx: Default::default(),
            cy: Default::default(),
            u0: Default::default(),
            v0: Default::default(),
            out_valid: Default::default(),
            x: Default::default(),
            y: Default::default(),
            w: Default::default(),
            z: Default::default(),
            visible: Default::default(),
            camera: Default::default(),
            recip: Default::default(),
            mul_fx: Default::default(),
            mul_cxz: Default::default(),
            mul_fy: Default::default(),
            mul_cyz: Default::default(),
            mul_uw: Default::default(),
            mul_vw: Default::default(),
            ccx: Default::default(),
            ccy: Default::default(),
            z_biased: Default::default(),
            z_ok: Default::default(),
            u_reg: Default::default(),
            v_reg: Default::default(),
            limit: Default::default(),
            low_bound: Default::default(),
            high_bound: Default::default(),
            u_biased: Default::default(),
            v_biased: Default::default(),
            guard_reg: Default::default(),
            x_round: Default::default(),
            y_round: Default::default(),
            x_wide: Default::default(),
            y_wide: Default::default(),
            x_clamped: Default::default(),
            y_clamped: Default::default(),
            x_reg: Default::default(),
            y_reg: Default::default(),
            w_reg: Default::default(),
            z_reg: Default::default(),
            visible_reg: Default::default(),
            z_ok_line: Default::default(),
            z_line: Default::default(),
            z_guard_line: Default::default(),
            guard_line: Default::default(),
            u_line: Default::default(),
            v_line: Default::default(),
            w_line: Default::default(),
            valid_line: Default::default(),
            // offset binary: Z ^ 2^25 compared with 2^25 + 2^14 and 2^25 + 2^24
            z_near: Constant::new(((1u64 << 25) + (1 << 14)).to_bits()),
            z_far: Constant::new(((1u64 << 25) + (1 << 24)).to_bits()),
            z_safe: Constant::new((1u64 << 14).to_bits()),
            sign26: Constant::new((1u64 << 25).to_bits()),
            sign47: Constant::new((1u64 << 46).to_bits()),
            half42: Constant::new((1u64 << 41).to_bits()),
            sign17: Constant::new((1u64 << 16).to_bits()),
            x_max_biased: Constant::new(((1u64 << 16) + (1 << 15) - 1).to_bits()),
            x_min_biased: Constant::new(((1u64 << 16) - (1 << 15)).to_bits()),
            x_max: Constant::new(0x7FFFu64.to_bits()),
            x_min: Constant::new(0x8000u64.to_bits()),
            zero16: Constant::new(0u64.to_bits()),
            zero25: Constant::new(0u64.to_bits()),
        }
    }
}

impl Logic for VertexUnit {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self,
            clock,
            u_reg,
            v_reg,
            guard_reg,
            x_reg,
            y_reg,
            w_reg,
            z_reg,
            visible_reg
        );
        clock!(
            self,
            clock,
            camera,
            recip,
            mul_fx,
            mul_cxz,
            mul_fy,
            mul_cyz,
            mul_uw,
            mul_vw,
            z_ok_line,
            z_line,
            z_guard_line,
            guard_line,
            u_line,
            v_line,
            w_line,
            valid_line
        );
        // clocks 0..3: the camera point
        self.camera.vx.next = self.vx.val();
        self.camera.vy.next = self.vy.val();
        self.camera.vz.next = self.vz.val();
        RotationIn::link(&mut self.rotation, &mut self.camera.rotation);
        self.camera.tx.next = self.tx.val();
        self.camera.ty.next = self.ty.val();
        self.camera.tz.next = self.tz.val();
        self.valid_line.d.next = self.in_valid.val();
        // clock 3: near/far, the reciprocal and the U, V products start
        self.z_biased.next = self.camera.pz.val() ^ self.sign26.val();
        self.z_ok.next =
            (self.z_biased.val() >= self.z_near.val()) & (self.z_biased.val() < self.z_far.val());
        // a culled vertex divides by 2^14 instead (its quotient is never used)
        if self.z_ok.val() {
            self.recip.z.next = self.camera.pz.val().get_bits::<RECIP_Z_BITS>(0);
        } else {
            self.recip.z.next = self.z_safe.val();
        }
        self.ccx.next = bit_cast::<CENTRE_BITS, PRINCIPAL_BITS>(self.cx.val())
            - (bit_cast::<CENTRE_BITS, ORIGIN_BITS>(self.u0.val()) << 8);
        self.ccy.next = bit_cast::<CENTRE_BITS, PRINCIPAL_BITS>(self.cy.val())
            - (bit_cast::<CENTRE_BITS, ORIGIN_BITS>(self.v0.val()) << 8);
        self.mul_fx.a.next = bit_cast::<FOCAL_SIGNED_BITS, FOCAL_BITS>(self.fx.val());
        self.mul_fx.b.next = self.camera.px.val();
        self.mul_cxz.a.next = self.ccx.val();
        self.mul_cxz.b.next = self.camera.pz.val();
        self.mul_fy.a.next = bit_cast::<FOCAL_SIGNED_BITS, FOCAL_BITS>(self.fy.val());
        self.mul_fy.b.next = self.camera.py.val();
        self.mul_cyz.a.next = self.ccy.val();
        self.mul_cyz.b.next = self.camera.pz.val();
        self.z_ok_line.d.next = self.z_ok.val();
        self.z_line.d.next = self.camera.pz.val();
        self.z_guard_line.d.next = self.camera.pz.val();
        // clock 5: U and V
        self.u_reg.d.next = self.mul_fx.p.val() + self.mul_cxz.p.val();
        self.v_reg.d.next = self.mul_fy.p.val() + self.mul_cyz.p.val();
        // clock 6: guard band, in offset binary
        self.limit.next = bit_cast::<PROJECTION_BITS, GUARD_Z_BITS>(
            self.z_guard_line.q.val().get_bits::<GUARD_Z_BITS>(0),
        ) << 19;
        self.low_bound.next = self.sign47.val() - self.limit.val();
        self.high_bound.next = self.sign47.val() + self.limit.val();
        self.u_biased.next = self.u_reg.q.val() ^ self.sign47.val();
        self.v_biased.next = self.v_reg.q.val() ^ self.sign47.val();
        self.guard_reg.d.next = (self.u_biased.val() >= self.low_bound.val())
            & (self.u_biased.val() < self.high_bound.val())
            & (self.v_biased.val() >= self.low_bound.val())
            & (self.v_biased.val() < self.high_bound.val());
        self.guard_line.d.next = self.guard_reg.q.val();
        self.u_line.d.next = self.u_reg.q.val();
        self.v_line.d.next = self.v_reg.q.val();
        // clock 16: U w, V w
        self.mul_uw.a.next = self.u_line.q.val();
        self.mul_uw.b.next = bit_cast::<RECIP_SIGNED_BITS, RECIP_BITS>(self.recip.w.val());
        self.mul_vw.a.next = self.v_line.q.val();
        self.mul_vw.b.next = bit_cast::<RECIP_SIGNED_BITS, RECIP_BITS>(self.recip.w.val());
        self.w_line.d.next = self.recip.w.val();
        // clock 18: round, shift, clamp, mask
        self.x_round.next = self.mul_uw.p.val() + self.half42.val();
        self.y_round.next = self.mul_vw.p.val() + self.half42.val();
        self.x_wide.next = self.x_round.val().get_bits::<UNCLAMPED_BITS>(42) ^ self.sign17.val();
        self.y_wide.next = self.y_round.val().get_bits::<UNCLAMPED_BITS>(42) ^ self.sign17.val();
        if self.x_wide.val() > self.x_max_biased.val() {
            self.x_clamped.next = self.x_max.val();
        } else if self.x_wide.val() < self.x_min_biased.val() {
            self.x_clamped.next = self.x_min.val();
        } else {
            self.x_clamped.next = self.x_wide.val().get_bits::<SUBPIXEL_BITS>(0);
        }
        if self.y_wide.val() > self.x_max_biased.val() {
            self.y_clamped.next = self.x_max.val();
        } else if self.y_wide.val() < self.x_min_biased.val() {
            self.y_clamped.next = self.x_min.val();
        } else {
            self.y_clamped.next = self.y_wide.val().get_bits::<SUBPIXEL_BITS>(0);
        }
        self.z_reg.d.next = self.z_line.q.val();
        if self.z_ok_line.q.val() {
            self.w_reg.d.next = self.w_line.q.val();
        } else {
            self.w_reg.d.next = self.zero25.val();
        }
        if self.z_ok_line.q.val() & self.guard_line.q.val() {
            self.x_reg.d.next = self.x_clamped.val();
            self.y_reg.d.next = self.y_clamped.val();
            self.visible_reg.d.next = true;
        } else {
            self.x_reg.d.next = self.zero16.val();
            self.y_reg.d.next = self.zero16.val();
            self.visible_reg.d.next = false;
        }
        // clock 19
        self.out_valid.next = self.valid_line.q.val();
        self.x.next = self.x_reg.q.val();
        self.y.next = self.y_reg.q.val();
        self.w.next = self.w_reg.q.val();
        self.z.next = self.z_reg.q.val();
        self.visible.next = self.visible_reg.q.val();
    }
}

/// The vertex unit's Verilog module.
pub const MODULE: &str = "grip_vertex_unit";

/// The vertex unit's Verilog, top module [`MODULE`].
pub fn verilog() -> String {
    let mut uut = VertexUnit::default();
    uut.connect_all();
    crate::emit::verilog_named(&uut, MODULE)
}
