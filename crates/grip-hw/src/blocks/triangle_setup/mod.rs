//! Triangle setup: `grip_model::raster::TriangleSetup::new` for one triangle per clock, latency
//! [`LATENCY`] clocks.
//!
//! Stages (clock of a triangle entering at 0):
//! - 0: `x1 - x0`, `y1 - y0`, `x2 - x0`, `y2 - y0` (17-bit), the bounding box (offset-binary
//!   minima and maxima, so no signed comparison reaches the Verilog).
//! - 1..3: `D = (x2 - x0)(y1 - y0) - (y2 - y0)(x1 - x0)` on two DSP48E2 (17 x 17 bits).
//! - 3: orientation: `D > 0` keeps (v0, v1, v2), `D < 0` is culled or flipped to (v0, v2, v1),
//!   `D = 0` is degenerate; pixel-centre box `ceil(min / 16) ..= floor(max / 16)` clipped to the
//!   frame; the three edge functions (start vertex, deltas, top-left bias); the status.
//! - 4: outputs.

pub mod bus;
pub mod cosim;

use crate::prim::delay_line::{DelayBit, DelayLine};
use crate::prim::dsp_mul::{DspMul27x18, A_BITS as DSP_A_BITS, B_BITS as DSP_B_BITS};
use bus::SetupOut;
use grip_model::fixed::{
    AREA_BITS, EDGE_DELTA_BITS, FRAME_SIDE_BITS, PIXEL_BITS, RECIP_BITS, SUBPIXEL_BITS,
};
use rust_hdl::prelude::*;

/// Clocks from three screen vertices to their setup.
pub const LATENCY: usize = 4;

/// Setup outcome, in the order the model tests them.
pub mod status {
    /// Width of a status word.
    pub const BITS: usize = 3;
    pub const DRAW: u64 = 0;
    pub const CLIPPED: u64 = 1;
    pub const DEGENERATE: u64 = 2;
    pub const BACK_FACING: u64 = 3;
    pub const OUTSIDE: u64 = 4;
}

/// `D` before its magnitude is taken, two's complement.
const SIGNED_AREA_BITS: usize = AREA_BITS + 1;
/// A sub-pixel coordinate widened for `min + 15` (the ceiling's bias) without overflow.
const BOX_WIDE_BITS: usize = SUBPIXEL_BITS + 2;
/// A pixel-centre bound: the widened coordinate over 16, two's complement.
const BOX_BOUND_BITS: usize = BOX_WIDE_BITS - 4;

/// Offset-binary minimum and maximum of three 16-bit two's-complement words, and the deltas
/// `x1 - x0`, `x2 - x0` (17-bit two's complement): one axis of the setup's first stage.
#[derive(LogicBlock)]
pub struct AxisStage {
    pub p0: Signal<In, Bits<SUBPIXEL_BITS>>,
    pub p1: Signal<In, Bits<SUBPIXEL_BITS>>,
    pub p2: Signal<In, Bits<SUBPIXEL_BITS>>,
    pub d1: Signal<Out, Bits<EDGE_DELTA_BITS>>,
    pub d2: Signal<Out, Bits<EDGE_DELTA_BITS>>,
    /// Minimum and maximum, still two's complement.
    pub lo: Signal<Out, Bits<SUBPIXEL_BITS>>,
    pub hi: Signal<Out, Bits<SUBPIXEL_BITS>>,
    e0: Signal<Local, Bits<EDGE_DELTA_BITS>>,
    e1: Signal<Local, Bits<EDGE_DELTA_BITS>>,
    e2: Signal<Local, Bits<EDGE_DELTA_BITS>>,
    b0: Signal<Local, Bits<SUBPIXEL_BITS>>,
    b1: Signal<Local, Bits<SUBPIXEL_BITS>>,
    b2: Signal<Local, Bits<SUBPIXEL_BITS>>,
    lo01: Signal<Local, Bits<SUBPIXEL_BITS>>,
    hi01: Signal<Local, Bits<SUBPIXEL_BITS>>,
    fill: Constant<Bits<EDGE_DELTA_BITS>>,
    sign: Constant<Bits<SUBPIXEL_BITS>>,
}

impl Default for AxisStage {
    fn default() -> Self {
        AxisStage {
            p0: Default::default(),
            p1: Default::default(),
            p2: Default::default(),
            d1: Default::default(),
            d2: Default::default(),
            lo: Default::default(),
            hi: Default::default(),
            e0: Default::default(),
            e1: Default::default(),
            e2: Default::default(),
            b0: Default::default(),
            b1: Default::default(),
            b2: Default::default(),
            lo01: Default::default(),
            hi01: Default::default(),
            fill: Constant::new((1u64 << SUBPIXEL_BITS).to_bits()),
            sign: Constant::new((1u64 << (SUBPIXEL_BITS - 1)).to_bits()),
        }
    }
}

impl Logic for AxisStage {
    #[hdl_gen]
    fn update(&mut self) {
        // sign-extend to 17 bits, subtract there (no carry can be lost)
        if self.p0.val().get_bit(15) {
            self.e0.next =
                bit_cast::<EDGE_DELTA_BITS, SUBPIXEL_BITS>(self.p0.val()) | self.fill.val();
        } else {
            self.e0.next = bit_cast::<EDGE_DELTA_BITS, SUBPIXEL_BITS>(self.p0.val());
        }
        if self.p1.val().get_bit(15) {
            self.e1.next =
                bit_cast::<EDGE_DELTA_BITS, SUBPIXEL_BITS>(self.p1.val()) | self.fill.val();
        } else {
            self.e1.next = bit_cast::<EDGE_DELTA_BITS, SUBPIXEL_BITS>(self.p1.val());
        }
        if self.p2.val().get_bit(15) {
            self.e2.next =
                bit_cast::<EDGE_DELTA_BITS, SUBPIXEL_BITS>(self.p2.val()) | self.fill.val();
        } else {
            self.e2.next = bit_cast::<EDGE_DELTA_BITS, SUBPIXEL_BITS>(self.p2.val());
        }
        self.d1.next = self.e1.val() - self.e0.val();
        self.d2.next = self.e2.val() - self.e0.val();
        // offset binary orders like the signed values
        self.b0.next = self.p0.val() ^ self.sign.val();
        self.b1.next = self.p1.val() ^ self.sign.val();
        self.b2.next = self.p2.val() ^ self.sign.val();
        if self.b1.val() < self.b0.val() {
            self.lo01.next = self.b1.val();
            self.hi01.next = self.b0.val();
        } else {
            self.lo01.next = self.b0.val();
            self.hi01.next = self.b1.val();
        }
        if self.b2.val() < self.lo01.val() {
            self.lo.next = self.b2.val() ^ self.sign.val();
        } else {
            self.lo.next = self.lo01.val() ^ self.sign.val();
        }
        if self.b2.val() > self.hi01.val() {
            self.hi.next = self.b2.val() ^ self.sign.val();
        } else {
            self.hi.next = self.hi01.val() ^ self.sign.val();
        }
    }
}

/// One axis of the pixel-centre box: `lo = max(ceil(min / 16), 0)`, `hi = min(floor(max / 16),
/// size - 1)` as 14-bit two's complement (so `hi` may be negative), and whether it is empty.
#[derive(LogicBlock)]
pub struct BoxAxis {
    /// Minimum and maximum sub-pixel coordinate, 16-bit two's complement.
    pub min: Signal<In, Bits<SUBPIXEL_BITS>>,
    pub max: Signal<In, Bits<SUBPIXEL_BITS>>,
    /// The frame side.
    pub size: Signal<In, Bits<FRAME_SIDE_BITS>>,
    pub lo: Signal<Out, Bits<BOX_BOUND_BITS>>,
    pub hi: Signal<Out, Bits<BOX_BOUND_BITS>>,
    pub empty: Signal<Out, Bit>,
    min_ext: Signal<Local, Bits<BOX_WIDE_BITS>>,
    max_ext: Signal<Local, Bits<BOX_WIDE_BITS>>,
    up: Signal<Local, Bits<BOX_WIDE_BITS>>,
    lo_raw: Signal<Local, Bits<BOX_BOUND_BITS>>,
    hi_raw: Signal<Local, Bits<BOX_BOUND_BITS>>,
    last: Signal<Local, Bits<BOX_BOUND_BITS>>,
    lo_b: Signal<Local, Bits<BOX_BOUND_BITS>>,
    hi_b: Signal<Local, Bits<BOX_BOUND_BITS>>,
    fill: Constant<Bits<BOX_WIDE_BITS>>,
    fifteen: Constant<Bits<BOX_WIDE_BITS>>,
    sign14: Constant<Bits<BOX_BOUND_BITS>>,
    zero14: Constant<Bits<BOX_BOUND_BITS>>,
    one14: Constant<Bits<BOX_BOUND_BITS>>,
}

impl Default for BoxAxis {
    fn default() -> Self {
        BoxAxis {
            min: Default::default(),
            max: Default::default(),
            size: Default::default(),
            lo: Default::default(),
            hi: Default::default(),
            empty: Default::default(),
            min_ext: Default::default(),
            max_ext: Default::default(),
            up: Default::default(),
            lo_raw: Default::default(),
            hi_raw: Default::default(),
            last: Default::default(),
            lo_b: Default::default(),
            hi_b: Default::default(),
            fill: Constant::new(
                (((1u64 << BOX_WIDE_BITS) - 1) ^ ((1u64 << SUBPIXEL_BITS) - 1)).to_bits(),
            ),
            fifteen: Constant::new(15u64.to_bits()),
            sign14: Constant::new((1u64 << (BOX_BOUND_BITS - 1)).to_bits()),
            zero14: Constant::new(0u64.to_bits()),
            one14: Constant::new(1u64.to_bits()),
        }
    }
}

impl Logic for BoxAxis {
    #[hdl_gen]
    fn update(&mut self) {
        if self.min.val().get_bit(15) {
            self.min_ext.next =
                bit_cast::<BOX_WIDE_BITS, SUBPIXEL_BITS>(self.min.val()) | self.fill.val();
        } else {
            self.min_ext.next = bit_cast::<BOX_WIDE_BITS, SUBPIXEL_BITS>(self.min.val());
        }
        if self.max.val().get_bit(15) {
            self.max_ext.next =
                bit_cast::<BOX_WIDE_BITS, SUBPIXEL_BITS>(self.max.val()) | self.fill.val();
        } else {
            self.max_ext.next = bit_cast::<BOX_WIDE_BITS, SUBPIXEL_BITS>(self.max.val());
        }
        // arithmetic shifts by 4 of two's-complement words are bit selections
        self.up.next = self.min_ext.val() + self.fifteen.val();
        self.lo_raw.next = self.up.val().get_bits::<BOX_BOUND_BITS>(4);
        self.hi_raw.next = self.max_ext.val().get_bits::<BOX_BOUND_BITS>(4);
        self.last.next =
            bit_cast::<BOX_BOUND_BITS, FRAME_SIDE_BITS>(self.size.val()) - self.one14.val();
        // offset binary for the signed clamps and the emptiness test
        if (self.lo_raw.val() ^ self.sign14.val()) < self.sign14.val() {
            self.lo.next = self.zero14.val();
            self.lo_b.next = self.sign14.val();
        } else {
            self.lo.next = self.lo_raw.val();
            self.lo_b.next = self.lo_raw.val() ^ self.sign14.val();
        }
        if (self.hi_raw.val() ^ self.sign14.val()) > (self.last.val() ^ self.sign14.val()) {
            self.hi.next = self.last.val();
            self.hi_b.next = self.last.val() ^ self.sign14.val();
        } else {
            self.hi.next = self.hi_raw.val();
            self.hi_b.next = self.hi_raw.val() ^ self.sign14.val();
        }
        self.empty.next = self.lo_b.val() > self.hi_b.val();
    }
}

/// One edge function from its start and end vertex: deltas and the top-left bias (0 when the
/// edge owns pixels exactly on it: `dy > 0`, or `dy = 0` and `dx < 0`).
#[derive(LogicBlock)]
pub struct EdgeSetup {
    pub ax: Signal<In, Bits<SUBPIXEL_BITS>>,
    pub ay: Signal<In, Bits<SUBPIXEL_BITS>>,
    pub bx: Signal<In, Bits<SUBPIXEL_BITS>>,
    pub by: Signal<In, Bits<SUBPIXEL_BITS>>,
    pub dx: Signal<Out, Bits<EDGE_DELTA_BITS>>,
    pub dy: Signal<Out, Bits<EDGE_DELTA_BITS>>,
    pub bias: Signal<Out, Bit>,
    ax_e: Signal<Local, Bits<EDGE_DELTA_BITS>>,
    ay_e: Signal<Local, Bits<EDGE_DELTA_BITS>>,
    bx_e: Signal<Local, Bits<EDGE_DELTA_BITS>>,
    by_e: Signal<Local, Bits<EDGE_DELTA_BITS>>,
    dxl: Signal<Local, Bits<EDGE_DELTA_BITS>>,
    dyl: Signal<Local, Bits<EDGE_DELTA_BITS>>,
    fill: Constant<Bits<EDGE_DELTA_BITS>>,
    zero17: Constant<Bits<EDGE_DELTA_BITS>>,
}

impl Default for EdgeSetup {
    fn default() -> Self {
        EdgeSetup {
            ax: Default::default(),
            ay: Default::default(),
            bx: Default::default(),
            by: Default::default(),
            dx: Default::default(),
            dy: Default::default(),
            bias: Default::default(),
            ax_e: Default::default(),
            ay_e: Default::default(),
            bx_e: Default::default(),
            by_e: Default::default(),
            dxl: Default::default(),
            dyl: Default::default(),
            fill: Constant::new((1u64 << SUBPIXEL_BITS).to_bits()),
            zero17: Constant::new(0u64.to_bits()),
        }
    }
}

impl Logic for EdgeSetup {
    #[hdl_gen]
    fn update(&mut self) {
        if self.ax.val().get_bit(15) {
            self.ax_e.next =
                bit_cast::<EDGE_DELTA_BITS, SUBPIXEL_BITS>(self.ax.val()) | self.fill.val();
        } else {
            self.ax_e.next = bit_cast::<EDGE_DELTA_BITS, SUBPIXEL_BITS>(self.ax.val());
        }
        if self.ay.val().get_bit(15) {
            self.ay_e.next =
                bit_cast::<EDGE_DELTA_BITS, SUBPIXEL_BITS>(self.ay.val()) | self.fill.val();
        } else {
            self.ay_e.next = bit_cast::<EDGE_DELTA_BITS, SUBPIXEL_BITS>(self.ay.val());
        }
        if self.bx.val().get_bit(15) {
            self.bx_e.next =
                bit_cast::<EDGE_DELTA_BITS, SUBPIXEL_BITS>(self.bx.val()) | self.fill.val();
        } else {
            self.bx_e.next = bit_cast::<EDGE_DELTA_BITS, SUBPIXEL_BITS>(self.bx.val());
        }
        if self.by.val().get_bit(15) {
            self.by_e.next =
                bit_cast::<EDGE_DELTA_BITS, SUBPIXEL_BITS>(self.by.val()) | self.fill.val();
        } else {
            self.by_e.next = bit_cast::<EDGE_DELTA_BITS, SUBPIXEL_BITS>(self.by.val());
        }
        self.dxl.next = self.bx_e.val() - self.ax_e.val();
        self.dyl.next = self.by_e.val() - self.ay_e.val();
        self.dx.next = self.dxl.val();
        self.dy.next = self.dyl.val();
        // owner: dy > 0 (sign clear, not zero) or dy = 0 and dx < 0
        self.bias.next = !((!self.dyl.val().get_bit(16) & (self.dyl.val() != self.zero17.val()))
            | ((self.dyl.val() == self.zero17.val()) & self.dxl.val().get_bit(16)));
    }
}

#[derive(LogicBlock)]
pub struct TriangleSetupUnit {
    pub clock: Signal<In, Clock>,
    /// A triangle this clock: its three screen vertices (window coordinates in 1/16 px,
    /// reciprocals, visibility) in mesh order.
    pub in_valid: Signal<In, Bit>,
    pub x0: Signal<In, Bits<SUBPIXEL_BITS>>,
    pub y0: Signal<In, Bits<SUBPIXEL_BITS>>,
    pub w0: Signal<In, Bits<RECIP_BITS>>,
    pub ok0: Signal<In, Bit>,
    pub x1: Signal<In, Bits<SUBPIXEL_BITS>>,
    pub y1: Signal<In, Bits<SUBPIXEL_BITS>>,
    pub w1: Signal<In, Bits<RECIP_BITS>>,
    pub ok1: Signal<In, Bit>,
    pub x2: Signal<In, Bits<SUBPIXEL_BITS>>,
    pub y2: Signal<In, Bits<SUBPIXEL_BITS>>,
    pub w2: Signal<In, Bits<RECIP_BITS>>,
    pub ok2: Signal<In, Bit>,
    /// Cull back faces (else flip them); the frame side (held).
    pub cull: Signal<In, Bit>,
    pub size: Signal<In, Bits<FRAME_SIDE_BITS>>,
    /// The setup of the triangle of `LATENCY` clocks earlier.
    pub out_valid: Signal<Out, Bit>,
    /// [`status`]: draw, or why not.
    pub status: Signal<Out, Bits<{ status::BITS }>>,
    /// The setup itself (valid with `out_valid` and `status` = draw).
    pub setup: SetupOut,
    axis_x: AxisStage,
    axis_y: AxisStage,
    // stage 1 registers
    s1_dx1: DFF<Bits<EDGE_DELTA_BITS>>,
    s1_dy1: DFF<Bits<EDGE_DELTA_BITS>>,
    s1_dx2: DFF<Bits<EDGE_DELTA_BITS>>,
    s1_dy2: DFF<Bits<EDGE_DELTA_BITS>>,
    s1_xmin: DFF<Bits<SUBPIXEL_BITS>>,
    s1_xmax: DFF<Bits<SUBPIXEL_BITS>>,
    s1_ymin: DFF<Bits<SUBPIXEL_BITS>>,
    s1_ymax: DFF<Bits<SUBPIXEL_BITS>>,
    mul_a: DspMul27x18,
    mul_b: DspMul27x18,
    // the vertices and the box travel beside the DSPs to clock 3
    vx_line: DelayLine<{ 3 * SUBPIXEL_BITS }, 3>,
    vy_line: DelayLine<{ 3 * SUBPIXEL_BITS }, 3>,
    w01_line: DelayLine<{ 2 * RECIP_BITS }, 3>,
    w2_line: DelayLine<RECIP_BITS, 3>,
    ok0_line: DelayBit<3>,
    ok1_line: DelayBit<3>,
    ok2_line: DelayBit<3>,
    box_line: DelayLine<{ 4 * SUBPIXEL_BITS }, 2>,
    valid_line: DelayBit<3>,
    d_signed: Signal<Local, Bits<SIGNED_AREA_BITS>>,
    d_abs: Signal<Local, Bits<SIGNED_AREA_BITS>>,
    // the reordered vertices a, b, c
    ax: Signal<Local, Bits<SUBPIXEL_BITS>>,
    ay: Signal<Local, Bits<SUBPIXEL_BITS>>,
    bx: Signal<Local, Bits<SUBPIXEL_BITS>>,
    by: Signal<Local, Bits<SUBPIXEL_BITS>>,
    cx: Signal<Local, Bits<SUBPIXEL_BITS>>,
    cy: Signal<Local, Bits<SUBPIXEL_BITS>>,
    edge0: EdgeSetup,
    edge1: EdgeSetup,
    edge2: EdgeSetup,
    /// The edges of the flipped order (v0, v2, v1), formed beside the kept order's so that
    /// D's sign selects results rather than operands.
    edge0f: EdgeSetup,
    edge1f: EdgeSetup,
    edge2f: EdgeSetup,
    box_i: BoxAxis,
    box_j: BoxAxis,
    status_next: Signal<Local, Bits<{ status::BITS }>>,
    status_front: Signal<Local, Bits<{ status::BITS }>>,
    may_cull: Signal<Local, Bit>,
    r_valid: DFF<Bit>,
    r_status: DFF<Bits<{ status::BITS }>>,
    r_d: DFF<Bits<AREA_BITS>>,
    r_e0_xa: DFF<Bits<SUBPIXEL_BITS>>,
    r_e0_ya: DFF<Bits<SUBPIXEL_BITS>>,
    r_e0_dx: DFF<Bits<EDGE_DELTA_BITS>>,
    r_e0_dy: DFF<Bits<EDGE_DELTA_BITS>>,
    r_e0_bias: DFF<Bit>,
    r_e1_xa: DFF<Bits<SUBPIXEL_BITS>>,
    r_e1_ya: DFF<Bits<SUBPIXEL_BITS>>,
    r_e1_dx: DFF<Bits<EDGE_DELTA_BITS>>,
    r_e1_dy: DFF<Bits<EDGE_DELTA_BITS>>,
    r_e1_bias: DFF<Bit>,
    r_e2_xa: DFF<Bits<SUBPIXEL_BITS>>,
    r_e2_ya: DFF<Bits<SUBPIXEL_BITS>>,
    r_e2_dx: DFF<Bits<EDGE_DELTA_BITS>>,
    r_e2_dy: DFF<Bits<EDGE_DELTA_BITS>>,
    r_e2_bias: DFF<Bit>,
    r_wa: DFF<Bits<RECIP_BITS>>,
    r_wb: DFF<Bits<RECIP_BITS>>,
    r_wc: DFF<Bits<RECIP_BITS>>,
    r_i_lo: DFF<Bits<PIXEL_BITS>>,
    r_i_hi: DFF<Bits<PIXEL_BITS>>,
    r_j_lo: DFF<Bits<PIXEL_BITS>>,
    r_j_hi: DFF<Bits<PIXEL_BITS>>,
    st_draw: Constant<Bits<{ status::BITS }>>,
    st_clipped: Constant<Bits<{ status::BITS }>>,
    st_degenerate: Constant<Bits<{ status::BITS }>>,
    st_back: Constant<Bits<{ status::BITS }>>,
    st_outside: Constant<Bits<{ status::BITS }>>,
    fill_a: Constant<Bits<DSP_A_BITS>>,
    fill_b: Constant<Bits<DSP_B_BITS>>,
    zero35: Constant<Bits<SIGNED_AREA_BITS>>,
}

impl Default for TriangleSetupUnit {
    fn default() -> Self {
        TriangleSetupUnit {
            clock: Default::default(),
            in_valid: Default::default(),
            x0: Default::default(),
            y0: Default::default(),
            w0: Default::default(),
            ok0: Default::default(),
            x1: Default::default(),
            y1: Default::default(),
            w1: Default::default(),
            ok1: Default::default(),
            x2: Default::default(),
            y2: Default::default(),
            w2: Default::default(),
            ok2: Default::default(),
            cull: Default::default(),
            size: Default::default(),
            out_valid: Default::default(),
            status: Default::default(),
            setup: Default::default(),
            axis_x: Default::default(),
            axis_y: Default::default(),
            s1_dx1: Default::default(),
            s1_dy1: Default::default(),
            s1_dx2: Default::default(),
            s1_dy2: Default::default(),
            s1_xmin: Default::default(),
            s1_xmax: Default::default(),
            s1_ymin: Default::default(),
            s1_ymax: Default::default(),
            mul_a: Default::default(),
            mul_b: Default::default(),
            vx_line: Default::default(),
            vy_line: Default::default(),
            w01_line: Default::default(),
            w2_line: Default::default(),
            ok0_line: Default::default(),
            ok1_line: Default::default(),
            ok2_line: Default::default(),
            box_line: Default::default(),
            valid_line: Default::default(),
            d_signed: Default::default(),
            d_abs: Default::default(),
            ax: Default::default(),
            ay: Default::default(),
            bx: Default::default(),
            by: Default::default(),
            cx: Default::default(),
            cy: Default::default(),
            edge0: Default::default(),
            edge1: Default::default(),
            edge2: Default::default(),
            edge0f: Default::default(),
            edge1f: Default::default(),
            edge2f: Default::default(),
            box_i: Default::default(),
            box_j: Default::default(),
            status_next: Default::default(),
            status_front: Default::default(),
            may_cull: Default::default(),
            r_valid: Default::default(),
            r_status: Default::default(),
            r_d: Default::default(),
            r_e0_xa: Default::default(),
            r_e0_ya: Default::default(),
            r_e0_dx: Default::default(),
            r_e0_dy: Default::default(),
            r_e0_bias: Default::default(),
            r_e1_xa: Default::default(),
            r_e1_ya: Default::default(),
            r_e1_dx: Default::default(),
            r_e1_dy: Default::default(),
            r_e1_bias: Default::default(),
            r_e2_xa: Default::default(),
            r_e2_ya: Default::default(),
            r_e2_dx: Default::default(),
            r_e2_dy: Default::default(),
            r_e2_bias: Default::default(),
            r_wa: Default::default(),
            r_wb: Default::default(),
            r_wc: Default::default(),
            r_i_lo: Default::default(),
            r_i_hi: Default::default(),
            r_j_lo: Default::default(),
            r_j_hi: Default::default(),
            st_draw: Constant::new(status::DRAW.to_bits()),
            st_clipped: Constant::new(status::CLIPPED.to_bits()),
            st_degenerate: Constant::new(status::DEGENERATE.to_bits()),
            st_back: Constant::new(status::BACK_FACING.to_bits()),
            st_outside: Constant::new(status::OUTSIDE.to_bits()),
            fill_a: Constant::new(
                (((1u64 << DSP_A_BITS) - 1) ^ ((1u64 << EDGE_DELTA_BITS) - 1)).to_bits(),
            ),
            fill_b: Constant::new((1u64 << EDGE_DELTA_BITS).to_bits()),
            zero35: Constant::new(0u64.to_bits()),
        }
    }
}

impl Logic for TriangleSetupUnit {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self, clock, s1_dx1, s1_dy1, s1_dx2, s1_dy2, s1_xmin, s1_xmax, s1_ymin, s1_ymax,
            r_valid, r_status, r_d, r_e0_xa, r_e0_ya, r_e0_dx, r_e0_dy, r_e0_bias, r_e1_xa,
            r_e1_ya, r_e1_dx, r_e1_dy, r_e1_bias, r_e2_xa, r_e2_ya, r_e2_dx, r_e2_dy, r_e2_bias,
            r_wa, r_wb, r_wc, r_i_lo, r_i_hi, r_j_lo, r_j_hi
        );
        clock!(
            self, clock, mul_a, mul_b, vx_line, vy_line, w01_line, w2_line, ok0_line, ok1_line,
            ok2_line, box_line, valid_line
        );
        // clock 0: deltas from v0 and the box extremes
        self.axis_x.p0.next = self.x0.val();
        self.axis_x.p1.next = self.x1.val();
        self.axis_x.p2.next = self.x2.val();
        self.axis_y.p0.next = self.y0.val();
        self.axis_y.p1.next = self.y1.val();
        self.axis_y.p2.next = self.y2.val();
        self.s1_dx1.d.next = self.axis_x.d1.val();
        self.s1_dx2.d.next = self.axis_x.d2.val();
        self.s1_dy1.d.next = self.axis_y.d1.val();
        self.s1_dy2.d.next = self.axis_y.d2.val();
        self.s1_xmin.d.next = self.axis_x.lo.val();
        self.s1_xmax.d.next = self.axis_x.hi.val();
        self.s1_ymin.d.next = self.axis_y.lo.val();
        self.s1_ymax.d.next = self.axis_y.hi.val();
        self.vx_line.d.next = bit_cast::<{ 3 * SUBPIXEL_BITS }, SUBPIXEL_BITS>(self.x0.val())
            | (bit_cast::<{ 3 * SUBPIXEL_BITS }, SUBPIXEL_BITS>(self.x1.val()) << 16)
            | (bit_cast::<{ 3 * SUBPIXEL_BITS }, SUBPIXEL_BITS>(self.x2.val()) << 32);
        self.vy_line.d.next = bit_cast::<{ 3 * SUBPIXEL_BITS }, SUBPIXEL_BITS>(self.y0.val())
            | (bit_cast::<{ 3 * SUBPIXEL_BITS }, SUBPIXEL_BITS>(self.y1.val()) << 16)
            | (bit_cast::<{ 3 * SUBPIXEL_BITS }, SUBPIXEL_BITS>(self.y2.val()) << 32);
        self.w01_line.d.next = bit_cast::<{ 2 * RECIP_BITS }, RECIP_BITS>(self.w0.val())
            | (bit_cast::<{ 2 * RECIP_BITS }, RECIP_BITS>(self.w1.val()) << 25);
        self.w2_line.d.next = self.w2.val();
        self.ok0_line.d.next = self.ok0.val();
        self.ok1_line.d.next = self.ok1.val();
        self.ok2_line.d.next = self.ok2.val();
        self.valid_line.d.next = self.in_valid.val();
        // clock 1: D's two products start; the box travels on
        if self.s1_dx2.q.val().get_bit(16) {
            self.mul_a.a.next =
                bit_cast::<DSP_A_BITS, EDGE_DELTA_BITS>(self.s1_dx2.q.val()) | self.fill_a.val();
        } else {
            self.mul_a.a.next = bit_cast::<DSP_A_BITS, EDGE_DELTA_BITS>(self.s1_dx2.q.val());
        }
        if self.s1_dy1.q.val().get_bit(16) {
            self.mul_a.b.next =
                bit_cast::<DSP_B_BITS, EDGE_DELTA_BITS>(self.s1_dy1.q.val()) | self.fill_b.val();
        } else {
            self.mul_a.b.next = bit_cast::<DSP_B_BITS, EDGE_DELTA_BITS>(self.s1_dy1.q.val());
        }
        if self.s1_dy2.q.val().get_bit(16) {
            self.mul_b.a.next =
                bit_cast::<DSP_A_BITS, EDGE_DELTA_BITS>(self.s1_dy2.q.val()) | self.fill_a.val();
        } else {
            self.mul_b.a.next = bit_cast::<DSP_A_BITS, EDGE_DELTA_BITS>(self.s1_dy2.q.val());
        }
        if self.s1_dx1.q.val().get_bit(16) {
            self.mul_b.b.next =
                bit_cast::<DSP_B_BITS, EDGE_DELTA_BITS>(self.s1_dx1.q.val()) | self.fill_b.val();
        } else {
            self.mul_b.b.next = bit_cast::<DSP_B_BITS, EDGE_DELTA_BITS>(self.s1_dx1.q.val());
        }
        self.box_line.d.next =
            bit_cast::<{ 4 * SUBPIXEL_BITS }, SUBPIXEL_BITS>(self.s1_xmin.q.val())
                | (bit_cast::<{ 4 * SUBPIXEL_BITS }, SUBPIXEL_BITS>(self.s1_xmax.q.val()) << 16)
                | (bit_cast::<{ 4 * SUBPIXEL_BITS }, SUBPIXEL_BITS>(self.s1_ymin.q.val()) << 32)
                | (bit_cast::<{ 4 * SUBPIXEL_BITS }, SUBPIXEL_BITS>(self.s1_ymax.q.val()) << 48);
        // clock 3: D, orientation, edges, box, status
        self.d_signed.next = self.mul_a.p.val().get_bits::<SIGNED_AREA_BITS>(0)
            - self.mul_b.p.val().get_bits::<SIGNED_AREA_BITS>(0);
        if self.d_signed.val().get_bit(34) {
            self.d_abs.next = self.zero35.val() - self.d_signed.val();
            // flipped: (v0, v2, v1)
            self.bx.next = self.vx_line.q.val().get_bits::<SUBPIXEL_BITS>(32);
            self.by.next = self.vy_line.q.val().get_bits::<SUBPIXEL_BITS>(32);
            self.cx.next = self.vx_line.q.val().get_bits::<SUBPIXEL_BITS>(16);
            self.cy.next = self.vy_line.q.val().get_bits::<SUBPIXEL_BITS>(16);
            self.r_wb.d.next = self.w2_line.q.val();
            self.r_wc.d.next = self.w01_line.q.val().get_bits::<RECIP_BITS>(25);
        } else {
            self.d_abs.next = self.d_signed.val();
            self.bx.next = self.vx_line.q.val().get_bits::<SUBPIXEL_BITS>(16);
            self.by.next = self.vy_line.q.val().get_bits::<SUBPIXEL_BITS>(16);
            self.cx.next = self.vx_line.q.val().get_bits::<SUBPIXEL_BITS>(32);
            self.cy.next = self.vy_line.q.val().get_bits::<SUBPIXEL_BITS>(32);
            self.r_wb.d.next = self.w01_line.q.val().get_bits::<RECIP_BITS>(25);
            self.r_wc.d.next = self.w2_line.q.val();
        }
        self.ax.next = self.vx_line.q.val().get_bits::<SUBPIXEL_BITS>(0);
        self.ay.next = self.vy_line.q.val().get_bits::<SUBPIXEL_BITS>(0);
        self.r_wa.d.next = self.w01_line.q.val().get_bits::<RECIP_BITS>(0);
        // E12, E20, E01 of the reordered vertices: (b, c), (c, a), (a, b), in both orders
        // (kept: b = v1, c = v2; flipped: b = v2, c = v1)
        self.edge0.ax.next = self.vx_line.q.val().get_bits::<SUBPIXEL_BITS>(16);
        self.edge0.ay.next = self.vy_line.q.val().get_bits::<SUBPIXEL_BITS>(16);
        self.edge0.bx.next = self.vx_line.q.val().get_bits::<SUBPIXEL_BITS>(32);
        self.edge0.by.next = self.vy_line.q.val().get_bits::<SUBPIXEL_BITS>(32);
        self.edge1.ax.next = self.vx_line.q.val().get_bits::<SUBPIXEL_BITS>(32);
        self.edge1.ay.next = self.vy_line.q.val().get_bits::<SUBPIXEL_BITS>(32);
        self.edge1.bx.next = self.ax.val();
        self.edge1.by.next = self.ay.val();
        self.edge2.ax.next = self.ax.val();
        self.edge2.ay.next = self.ay.val();
        self.edge2.bx.next = self.vx_line.q.val().get_bits::<SUBPIXEL_BITS>(16);
        self.edge2.by.next = self.vy_line.q.val().get_bits::<SUBPIXEL_BITS>(16);
        self.edge0f.ax.next = self.vx_line.q.val().get_bits::<SUBPIXEL_BITS>(32);
        self.edge0f.ay.next = self.vy_line.q.val().get_bits::<SUBPIXEL_BITS>(32);
        self.edge0f.bx.next = self.vx_line.q.val().get_bits::<SUBPIXEL_BITS>(16);
        self.edge0f.by.next = self.vy_line.q.val().get_bits::<SUBPIXEL_BITS>(16);
        self.edge1f.ax.next = self.vx_line.q.val().get_bits::<SUBPIXEL_BITS>(16);
        self.edge1f.ay.next = self.vy_line.q.val().get_bits::<SUBPIXEL_BITS>(16);
        self.edge1f.bx.next = self.ax.val();
        self.edge1f.by.next = self.ay.val();
        self.edge2f.ax.next = self.ax.val();
        self.edge2f.ay.next = self.ay.val();
        self.edge2f.bx.next = self.vx_line.q.val().get_bits::<SUBPIXEL_BITS>(32);
        self.edge2f.by.next = self.vy_line.q.val().get_bits::<SUBPIXEL_BITS>(32);
        if self.d_signed.val().get_bit(34) {
            self.r_e0_dx.d.next = self.edge0f.dx.val();
            self.r_e0_dy.d.next = self.edge0f.dy.val();
            self.r_e0_bias.d.next = self.edge0f.bias.val();
            self.r_e1_dx.d.next = self.edge1f.dx.val();
            self.r_e1_dy.d.next = self.edge1f.dy.val();
            self.r_e1_bias.d.next = self.edge1f.bias.val();
            self.r_e2_dx.d.next = self.edge2f.dx.val();
            self.r_e2_dy.d.next = self.edge2f.dy.val();
            self.r_e2_bias.d.next = self.edge2f.bias.val();
        } else {
            self.r_e0_dx.d.next = self.edge0.dx.val();
            self.r_e0_dy.d.next = self.edge0.dy.val();
            self.r_e0_bias.d.next = self.edge0.bias.val();
            self.r_e1_dx.d.next = self.edge1.dx.val();
            self.r_e1_dy.d.next = self.edge1.dy.val();
            self.r_e1_bias.d.next = self.edge1.bias.val();
            self.r_e2_dx.d.next = self.edge2.dx.val();
            self.r_e2_dy.d.next = self.edge2.dy.val();
            self.r_e2_bias.d.next = self.edge2.bias.val();
        }
        self.r_e0_xa.d.next = self.bx.val();
        self.r_e0_ya.d.next = self.by.val();
        self.r_e1_xa.d.next = self.cx.val();
        self.r_e1_ya.d.next = self.cy.val();
        self.r_e2_xa.d.next = self.ax.val();
        self.r_e2_ya.d.next = self.ay.val();
        self.r_d.d.next = self.d_abs.val().get_bits::<AREA_BITS>(0);
        self.box_i.min.next = self.box_line.q.val().get_bits::<SUBPIXEL_BITS>(0);
        self.box_i.max.next = self.box_line.q.val().get_bits::<SUBPIXEL_BITS>(16);
        self.box_i.size.next = self.size.val();
        self.box_j.min.next = self.box_line.q.val().get_bits::<SUBPIXEL_BITS>(32);
        self.box_j.max.next = self.box_line.q.val().get_bits::<SUBPIXEL_BITS>(48);
        self.box_j.size.next = self.size.val();
        self.r_i_lo.d.next = self.box_i.lo.val().get_bits::<PIXEL_BITS>(0);
        self.r_i_hi.d.next = self.box_i.hi.val().get_bits::<PIXEL_BITS>(0);
        self.r_j_lo.d.next = self.box_j.lo.val().get_bits::<PIXEL_BITS>(0);
        self.r_j_hi.d.next = self.box_j.hi.val().get_bits::<PIXEL_BITS>(0);
        // the status without the back-facing test, then that test: D's sign (a large net)
        // decides last
        if !(self.ok0_line.q.val() & self.ok1_line.q.val() & self.ok2_line.q.val()) {
            self.status_front.next = self.st_clipped.val();
        } else if self.d_signed.val() == self.zero35.val() {
            self.status_front.next = self.st_degenerate.val();
        } else if self.box_i.empty.val() | self.box_j.empty.val() {
            self.status_front.next = self.st_outside.val();
        } else {
            self.status_front.next = self.st_draw.val();
        }
        self.may_cull.next = self.cull.val()
            & (self.ok0_line.q.val() & self.ok1_line.q.val() & self.ok2_line.q.val())
            & (self.d_signed.val() != self.zero35.val());
        if self.d_signed.val().get_bit(34) & self.may_cull.val() {
            self.status_next.next = self.st_back.val();
        } else {
            self.status_next.next = self.status_front.val();
        }
        self.r_status.d.next = self.status_next.val();
        self.r_valid.d.next = self.valid_line.q.val();
        // clock 4: outputs
        self.out_valid.next = self.r_valid.q.val();
        self.status.next = self.r_status.q.val();
        self.setup.d.next = self.r_d.q.val();
        self.setup.e0.xa.next = self.r_e0_xa.q.val();
        self.setup.e0.ya.next = self.r_e0_ya.q.val();
        self.setup.e0.dx.next = self.r_e0_dx.q.val();
        self.setup.e0.dy.next = self.r_e0_dy.q.val();
        self.setup.e0.bias.next = self.r_e0_bias.q.val();
        self.setup.e1.xa.next = self.r_e1_xa.q.val();
        self.setup.e1.ya.next = self.r_e1_ya.q.val();
        self.setup.e1.dx.next = self.r_e1_dx.q.val();
        self.setup.e1.dy.next = self.r_e1_dy.q.val();
        self.setup.e1.bias.next = self.r_e1_bias.q.val();
        self.setup.e2.xa.next = self.r_e2_xa.q.val();
        self.setup.e2.ya.next = self.r_e2_ya.q.val();
        self.setup.e2.dx.next = self.r_e2_dx.q.val();
        self.setup.e2.dy.next = self.r_e2_dy.q.val();
        self.setup.e2.bias.next = self.r_e2_bias.q.val();
        self.setup.wa.next = self.r_wa.q.val();
        self.setup.wb.next = self.r_wb.q.val();
        self.setup.wc.next = self.r_wc.q.val();
        self.setup.i_lo.next = self.r_i_lo.q.val();
        self.setup.i_hi.next = self.r_i_hi.q.val();
        self.setup.j_lo.next = self.r_j_lo.q.val();
        self.setup.j_hi.next = self.r_j_hi.q.val();
    }
}

/// The triangle setup's Verilog module.
pub const MODULE: &str = "grip_triangle_setup";

/// The triangle setup's Verilog, top module [`MODULE`].
pub fn verilog() -> String {
    let mut uut = TriangleSetupUnit::default();
    uut.connect_all();
    crate::emit::verilog_named(&uut, MODULE)
}
