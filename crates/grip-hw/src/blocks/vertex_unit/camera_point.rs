//! Camera point of a model vertex, exactly `grip_model::raster::camera_point`:
//! `P_i = ((sum_j R_ij v_j + 2^15) >> 16) + t_i` in 1/256 mm. Nine DSP48E2 products (vertex word
//! 20-bit on the 27-bit port, rotation entry 18-bit on the 18-bit port), the row sums, the rounding
//! and the translation: one vertex per clock, latency 3 clocks. Outputs are 26-bit two's
//! complement (|R v| < 2^21 and |t| < 2^24 keep |P| < 2^25).

pub mod cosim;

use crate::blocks::pose_unit::bus::RotationIn;
use crate::prim::dsp_mul::{DspMul27x18, A_BITS as DSP_A_BITS, P_BITS as DSP_P_BITS};
use grip_model::fixed::{TRANSLATION_BITS, VERTEX_BITS};
use rust_hdl::prelude::*;

/// Clocks from a vertex to its camera point.
pub const LATENCY: usize = 3;
/// Width of a camera point coordinate: two's complement in 1/256 mm (|P| < 2^25).
pub const POINT_BITS: usize = 26;

#[derive(LogicBlock)]
pub struct CameraPoint {
    pub clock: Signal<In, Clock>,
    /// Model vertex, 1/256 mm, 20-bit two's complement.
    pub vx: Signal<In, Bits<VERTEX_BITS>>,
    pub vy: Signal<In, Bits<VERTEX_BITS>>,
    pub vz: Signal<In, Bits<VERTEX_BITS>>,
    /// Rotation entries, row-major, Q2.16 (held for a whole mesh).
    pub rotation: RotationIn,
    /// Translation, 1/256 mm, 25-bit two's complement.
    pub tx: Signal<In, Bits<TRANSLATION_BITS>>,
    pub ty: Signal<In, Bits<TRANSLATION_BITS>>,
    pub tz: Signal<In, Bits<TRANSLATION_BITS>>,
    /// Camera point of the vertex of `LATENCY` clocks earlier, 26-bit two's complement.
    pub px: Signal<Out, Bits<POINT_BITS>>,
    pub py: Signal<Out, Bits<POINT_BITS>>,
    pub pz: Signal<Out, Bits<POINT_BITS>>,
    m00: DspMul27x18,
    m01: DspMul27x18,
    m02: DspMul27x18,
    m10: DspMul27x18,
    m11: DspMul27x18,
    m12: DspMul27x18,
    m20: DspMul27x18,
    m21: DspMul27x18,
    m22: DspMul27x18,
    vx_ext: Signal<Local, Bits<DSP_A_BITS>>,
    vy_ext: Signal<Local, Bits<DSP_A_BITS>>,
    vz_ext: Signal<Local, Bits<DSP_A_BITS>>,
    tx_d1: DFF<Bits<TRANSLATION_BITS>>,
    tx_d2: DFF<Bits<TRANSLATION_BITS>>,
    ty_d1: DFF<Bits<TRANSLATION_BITS>>,
    ty_d2: DFF<Bits<TRANSLATION_BITS>>,
    tz_d1: DFF<Bits<TRANSLATION_BITS>>,
    tz_d2: DFF<Bits<TRANSLATION_BITS>>,
    accx: Signal<Local, Bits<DSP_P_BITS>>,
    tx_ext: Signal<Local, Bits<POINT_BITS>>,
    outx: DFF<Bits<POINT_BITS>>,
    accy: Signal<Local, Bits<DSP_P_BITS>>,
    ty_ext: Signal<Local, Bits<POINT_BITS>>,
    outy: DFF<Bits<POINT_BITS>>,
    accz: Signal<Local, Bits<DSP_P_BITS>>,
    tz_ext: Signal<Local, Bits<POINT_BITS>>,
    outz: DFF<Bits<POINT_BITS>>,
    fill20: Constant<Bits<DSP_A_BITS>>,
    fill25: Constant<Bits<POINT_BITS>>,
    half: Constant<Bits<DSP_P_BITS>>,
}

impl Default for CameraPoint {
    fn default() -> Self {
        CameraPoint {
            clock: Default::default(),
            vx: Default::default(),
            vy: Default::default(),
            vz: Default::default(),
            rotation: Default::default(),
            tx: Default::default(),
            ty: Default::default(),
            tz: Default::default(),
            px: Default::default(),
            py: Default::default(),
            pz: Default::default(),
            m00: Default::default(),
            m01: Default::default(),
            m02: Default::default(),
            m10: Default::default(),
            m11: Default::default(),
            m12: Default::default(),
            m20: Default::default(),
            m21: Default::default(),
            m22: Default::default(),
            vx_ext: Default::default(),
            vy_ext: Default::default(),
            vz_ext: Default::default(),
            tx_d1: Default::default(),
            tx_d2: Default::default(),
            ty_d1: Default::default(),
            ty_d2: Default::default(),
            tz_d1: Default::default(),
            tz_d2: Default::default(),
            accx: Default::default(),
            tx_ext: Default::default(),
            outx: Default::default(),
            accy: Default::default(),
            ty_ext: Default::default(),
            outy: Default::default(),
            accz: Default::default(),
            tz_ext: Default::default(),
            outz: Default::default(),
            fill20: Constant::new(
                (((1u64 << DSP_A_BITS) - 1) ^ ((1u64 << VERTEX_BITS) - 1)).to_bits(),
            ),
            fill25: Constant::new((1u64 << TRANSLATION_BITS).to_bits()),
            half: Constant::new((1u64 << 15).to_bits()),
        }
    }
}

impl Logic for CameraPoint {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clock, tx_d1, tx_d2, ty_d1, ty_d2, tz_d1, tz_d2, outx, outy, outz);
        // sign-extend the 20-bit vertex words to the DSP's 27-bit port
        if self.vx.val().get_bit(19) {
            self.vx_ext.next =
                bit_cast::<DSP_A_BITS, VERTEX_BITS>(self.vx.val()) | self.fill20.val();
        } else {
            self.vx_ext.next = bit_cast::<DSP_A_BITS, VERTEX_BITS>(self.vx.val());
        }
        if self.vy.val().get_bit(19) {
            self.vy_ext.next =
                bit_cast::<DSP_A_BITS, VERTEX_BITS>(self.vy.val()) | self.fill20.val();
        } else {
            self.vy_ext.next = bit_cast::<DSP_A_BITS, VERTEX_BITS>(self.vy.val());
        }
        if self.vz.val().get_bit(19) {
            self.vz_ext.next =
                bit_cast::<DSP_A_BITS, VERTEX_BITS>(self.vz.val()) | self.fill20.val();
        } else {
            self.vz_ext.next = bit_cast::<DSP_A_BITS, VERTEX_BITS>(self.vz.val());
        }
        self.m00.clock.next = self.clock.val();
        self.m00.a.next = self.vx_ext.val();
        self.m00.b.next = self.rotation.r00.val();
        self.m01.clock.next = self.clock.val();
        self.m01.a.next = self.vy_ext.val();
        self.m01.b.next = self.rotation.r01.val();
        self.m02.clock.next = self.clock.val();
        self.m02.a.next = self.vz_ext.val();
        self.m02.b.next = self.rotation.r02.val();
        self.m10.clock.next = self.clock.val();
        self.m10.a.next = self.vx_ext.val();
        self.m10.b.next = self.rotation.r10.val();
        self.m11.clock.next = self.clock.val();
        self.m11.a.next = self.vy_ext.val();
        self.m11.b.next = self.rotation.r11.val();
        self.m12.clock.next = self.clock.val();
        self.m12.a.next = self.vz_ext.val();
        self.m12.b.next = self.rotation.r12.val();
        self.m20.clock.next = self.clock.val();
        self.m20.a.next = self.vx_ext.val();
        self.m20.b.next = self.rotation.r20.val();
        self.m21.clock.next = self.clock.val();
        self.m21.a.next = self.vy_ext.val();
        self.m21.b.next = self.rotation.r21.val();
        self.m22.clock.next = self.clock.val();
        self.m22.a.next = self.vz_ext.val();
        self.m22.b.next = self.rotation.r22.val();
        // the translation travels with its vertex through the two DSP stages
        self.tx_d1.d.next = self.tx.val();
        self.tx_d2.d.next = self.tx_d1.q.val();
        if self.tx_d2.q.val().get_bit(24) {
            self.tx_ext.next =
                bit_cast::<POINT_BITS, TRANSLATION_BITS>(self.tx_d2.q.val()) | self.fill25.val();
        } else {
            self.tx_ext.next = bit_cast::<POINT_BITS, TRANSLATION_BITS>(self.tx_d2.q.val());
        }
        self.ty_d1.d.next = self.ty.val();
        self.ty_d2.d.next = self.ty_d1.q.val();
        if self.ty_d2.q.val().get_bit(24) {
            self.ty_ext.next =
                bit_cast::<POINT_BITS, TRANSLATION_BITS>(self.ty_d2.q.val()) | self.fill25.val();
        } else {
            self.ty_ext.next = bit_cast::<POINT_BITS, TRANSLATION_BITS>(self.ty_d2.q.val());
        }
        self.tz_d1.d.next = self.tz.val();
        self.tz_d2.d.next = self.tz_d1.q.val();
        if self.tz_d2.q.val().get_bit(24) {
            self.tz_ext.next =
                bit_cast::<POINT_BITS, TRANSLATION_BITS>(self.tz_d2.q.val()) | self.fill25.val();
        } else {
            self.tz_ext.next = bit_cast::<POINT_BITS, TRANSLATION_BITS>(self.tz_d2.q.val());
        }
        // row sums (45-bit two's complement, exact), rounding, shift, translation
        self.accx.next = self.m00.p.val() + self.m01.p.val() + self.m02.p.val() + self.half.val();
        self.outx.d.next = self.accx.val().get_bits::<POINT_BITS>(16) + self.tx_ext.val();
        self.px.next = self.outx.q.val();
        self.accy.next = self.m10.p.val() + self.m11.p.val() + self.m12.p.val() + self.half.val();
        self.outy.d.next = self.accy.val().get_bits::<POINT_BITS>(16) + self.ty_ext.val();
        self.py.next = self.outy.q.val();
        self.accz.next = self.m20.p.val() + self.m21.p.val() + self.m22.p.val() + self.half.val();
        self.outz.d.next = self.accz.val().get_bits::<POINT_BITS>(16) + self.tz_ext.val();
        self.pz.next = self.outz.q.val();
    }
}

/// The camera point's Verilog module (it is a stage of the vertex unit, benched on its own).
pub const MODULE: &str = "grip_camera_point";

/// The camera point's Verilog, top module [`MODULE`].
pub fn verilog() -> String {
    let mut uut = CameraPoint::default();
    uut.connect_all();
    crate::emit::verilog_named(&uut, MODULE)
}
