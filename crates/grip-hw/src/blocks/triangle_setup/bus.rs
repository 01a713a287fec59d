//! The setup bus: one triangle's setup (`grip_model::raster::TriangleSetup`) as the triangle
//! setup drives it and the traversal takes it. [`SetupOut`] is the driving side, [`SetupIn`]
//! the taking side; `SetupOut::join(&mut setup.setup, &mut traversal.setup)` connects one to
//! the other, `SetupIn::link` passes a taking port on to a sub-block.
//!
//! In the Verilog the bus is flattened into one port per signal, named by path:
//! `setup$d`, `setup$e0$xa`, ..., `setup$j_hi`.

use crate::prim::dsp_mul::wrap;
use grip_model::fixed::{AREA_BITS, EDGE_DELTA_BITS, PIXEL_BITS, RECIP_BITS, SUBPIXEL_BITS};
use grip_model::raster::{EdgeFn, TriangleSetup};
use rust_hdl::prelude::*;

/// One edge function `E(p) = (px - xa) dy - (py - ya) dx`, driving side.
#[derive(LogicInterface, Default)]
#[join = "EdgeIn"]
pub struct EdgeOut {
    /// The start vertex, window coordinates in 1/16 px.
    pub xa: Signal<Out, Bits<SUBPIXEL_BITS>>,
    pub ya: Signal<Out, Bits<SUBPIXEL_BITS>>,
    /// `xb - xa`, `yb - ya`.
    pub dx: Signal<Out, Bits<EDGE_DELTA_BITS>>,
    pub dy: Signal<Out, Bits<EDGE_DELTA_BITS>>,
    /// The top-left rule: set when `E = 0` does not own the pixel.
    pub bias: Signal<Out, Bit>,
}

/// One edge function, taking side (see [`EdgeOut`]).
#[derive(LogicInterface, Default)]
#[join = "EdgeOut"]
pub struct EdgeIn {
    pub xa: Signal<In, Bits<SUBPIXEL_BITS>>,
    pub ya: Signal<In, Bits<SUBPIXEL_BITS>>,
    pub dx: Signal<In, Bits<EDGE_DELTA_BITS>>,
    pub dy: Signal<In, Bits<EDGE_DELTA_BITS>>,
    pub bias: Signal<In, Bit>,
}

/// One drawn triangle's setup, driving side.
#[derive(LogicInterface, Default)]
#[join = "SetupIn"]
pub struct SetupOut {
    /// Twice the area, > 0 (1/256 px^2).
    pub d: Signal<Out, Bits<AREA_BITS>>,
    /// Edge k, opposite the reordered vertex k.
    pub e0: EdgeOut,
    pub e1: EdgeOut,
    pub e2: EdgeOut,
    /// Reciprocals of the reordered vertices a, b, c.
    pub wa: Signal<Out, Bits<RECIP_BITS>>,
    pub wb: Signal<Out, Bits<RECIP_BITS>>,
    pub wc: Signal<Out, Bits<RECIP_BITS>>,
    /// Inclusive pixel box, clipped to the frame.
    pub i_lo: Signal<Out, Bits<PIXEL_BITS>>,
    pub i_hi: Signal<Out, Bits<PIXEL_BITS>>,
    pub j_lo: Signal<Out, Bits<PIXEL_BITS>>,
    pub j_hi: Signal<Out, Bits<PIXEL_BITS>>,
}

/// One drawn triangle's setup, taking side (see [`SetupOut`]).
#[derive(LogicInterface, Default)]
#[join = "SetupOut"]
pub struct SetupIn {
    pub d: Signal<In, Bits<AREA_BITS>>,
    pub e0: EdgeIn,
    pub e1: EdgeIn,
    pub e2: EdgeIn,
    pub wa: Signal<In, Bits<RECIP_BITS>>,
    pub wb: Signal<In, Bits<RECIP_BITS>>,
    pub wc: Signal<In, Bits<RECIP_BITS>>,
    pub i_lo: Signal<In, Bits<PIXEL_BITS>>,
    pub i_hi: Signal<In, Bits<PIXEL_BITS>>,
    pub j_lo: Signal<In, Bits<PIXEL_BITS>>,
    pub j_hi: Signal<In, Bits<PIXEL_BITS>>,
}

/// Bits of the setup packed into one word (the raster core's setup FIFO).
pub const PACKED_BITS: usize =
    AREA_BITS + 3 * (2 * SUBPIXEL_BITS + 2 * EDGE_DELTA_BITS + 1) + 3 * RECIP_BITS + 4 * PIXEL_BITS;

impl EdgeIn {
    /// Drive the edge with the model's edge function (in simulation).
    pub fn drive(&mut self, e: &EdgeFn) {
        self.xa.next = wrap(e.xa, SUBPIXEL_BITS).to_bits();
        self.ya.next = wrap(e.ya, SUBPIXEL_BITS).to_bits();
        self.dx.next = wrap(e.dx, EDGE_DELTA_BITS).to_bits();
        self.dy.next = wrap(e.dy, EDGE_DELTA_BITS).to_bits();
        self.bias.next = e.bias != 0;
    }
}

impl SetupIn {
    /// Drive the bus with the model's setup of one triangle (in simulation).
    pub fn drive(&mut self, t: &TriangleSetup) {
        self.d.next = (t.d as u64).to_bits();
        self.e0.drive(&t.edges[0]);
        self.e1.drive(&t.edges[1]);
        self.e2.drive(&t.edges[2]);
        self.wa.next = (t.w[0] as u64).to_bits();
        self.wb.next = (t.w[1] as u64).to_bits();
        self.wc.next = (t.w[2] as u64).to_bits();
        self.i_lo.next = u64::from(t.i_lo).to_bits();
        self.i_hi.next = u64::from(t.i_hi).to_bits();
        self.j_lo.next = u64::from(t.j_lo).to_bits();
        self.j_hi.next = u64::from(t.j_hi).to_bits();
    }
}
