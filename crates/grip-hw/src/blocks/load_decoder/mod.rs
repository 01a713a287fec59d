//! The load decoder: the words the accelerator's AXI4-Stream load port takes, turned into memory
//! writes (docs/register-map.md, "Data path"). A header word (lane 0 bits 3:0 the kind, lane 1
//! bits 16:0 the count) is followed by `count` payload words, written to entries 0, 1, ... of
//! the kind's memory: the mesh vertices and triangles (entries below `HW_MAX_MESH`), the
//! observation window (below 65,536) and the start poses (below `HW_MAX_SAMPLES`). Payload
//! words of other kinds, and entries past a memory's end, are read and dropped.
//!
//! The word taken is registered first (its lanes, and that it was taken), so that nothing runs
//! from the port's handshake into the memories' write enables: a word taken in one clock is
//! written in the next ([`WRITE_CLOCKS`]), its lanes on `lane`/`lane16` and its entry on
//! `entry` with the write enable of its memory. `reset` drops the header state: the next word
//! taken is a header.

pub mod cosim;

use crate::axi::STREAM_BITS;
use crate::blocks::depth_buffer::ADDR_BITS as WINDOW_ADDR_BITS;
use crate::construct::{constant, defaults};
use grip_host::regmap::load_kind;
use grip_model::fixed::{
    ANGLE_BITS, LOAD_COUNT_BITS, MESH_INDEX_BITS, SAMPLE_INDEX_BITS, TRANSLATION_BITS,
};
use rust_hdl::prelude::*;

/// Clocks from a payload word's take to its write.
pub const WRITE_CLOCKS: u64 = 1;
/// The load kind's bits in lane 0 of a header.
pub const KIND_BITS: usize = 4;
/// The wide lanes 0-2 (a translation, the widest payload field) and the narrow lanes 3-5 (an
/// angle), taken from the word's 32-bit lanes.
pub const WIDE_LANES: usize = 3;
pub const NARROW_LANES: usize = 3;
/// An entry's bits above the mesh memories' and the pose buffer's addresses.
const ABOVE_MESH_BITS: usize = LOAD_COUNT_BITS - MESH_INDEX_BITS;
const ABOVE_POSES_BITS: usize = LOAD_COUNT_BITS - SAMPLE_INDEX_BITS;
/// Bits of a 32-bit lane.
const LANE_STRIDE: usize = 32;
// the range checks' bit offsets below are literals for the Verilog generator
const _: () = assert!(MESH_INDEX_BITS == 12 && SAMPLE_INDEX_BITS == 10);
const _: () = assert!(WINDOW_ADDR_BITS == 16 && LANE_STRIDE == 32);

#[derive(LogicBlock)]
pub struct LoadDecoder {
    pub clock: Signal<In, Clock>,
    /// Synchronous reset (active high): the next word taken is a header.
    pub reset: Signal<In, Bit>,
    /// A word is taken this clock (`tvalid && tready`), and the word.
    pub take: Signal<In, Bit>,
    pub word: Signal<In, Bits<STREAM_BITS>>,
    /// The write of the payload word taken the clock before: one enable per memory (at most one
    /// is high), the entry, and the word's lanes 0-2 and 3-5 (their low bits).
    pub vertex_we: Signal<Out, Bit>,
    pub triangle_we: Signal<Out, Bit>,
    pub window_we: Signal<Out, Bit>,
    pub pose_we: Signal<Out, Bit>,
    pub entry: Signal<Out, Bits<LOAD_COUNT_BITS>>,
    pub lane: Vec<Signal<Out, Bits<TRANSLATION_BITS>>>,
    pub lane16: Vec<Signal<Out, Bits<ANGLE_BITS>>>,
    /// Payload words of a header remain (the words taken are payload).
    active: DFF<Bit>,
    kind: DFF<Bits<KIND_BITS>>,
    left: DFF<Bits<LOAD_COUNT_BITS>>,
    addr: DFF<Bits<LOAD_COUNT_BITS>>,
    /// The word taken, registered: that it was, and its lanes.
    took: DFF<Bit>,
    lane_q: Vec<DFF<Bits<TRANSLATION_BITS>>>,
    lane16_q: Vec<DFF<Bits<ANGLE_BITS>>>,
    payload: Signal<Local, Bit>,
    /// The entry fits the mesh memories, the window, the pose buffer.
    in_mesh: Signal<Local, Bit>,
    in_window: Signal<Local, Bit>,
    in_poses: Signal<Local, Bit>,
    one: Constant<Bits<LOAD_COUNT_BITS>>,
    zero: Constant<Bits<LOAD_COUNT_BITS>>,
    kind_vertices: Constant<Bits<KIND_BITS>>,
    kind_triangles: Constant<Bits<KIND_BITS>>,
    kind_window: Constant<Bits<KIND_BITS>>,
    kind_poses: Constant<Bits<KIND_BITS>>,
}

impl Default for LoadDecoder {
    fn default() -> Self {
        LoadDecoder {
            clock: Default::default(),
            reset: Default::default(),
            take: Default::default(),
            word: Default::default(),
            vertex_we: Default::default(),
            triangle_we: Default::default(),
            window_we: Default::default(),
            pose_we: Default::default(),
            entry: Default::default(),
            lane: defaults(WIDE_LANES),
            lane16: defaults(NARROW_LANES),
            active: Default::default(),
            kind: Default::default(),
            left: Default::default(),
            addr: Default::default(),
            took: Default::default(),
            lane_q: defaults(WIDE_LANES),
            lane16_q: defaults(NARROW_LANES),
            payload: Default::default(),
            in_mesh: Default::default(),
            in_window: Default::default(),
            in_poses: Default::default(),
            one: constant(1),
            zero: constant(0),
            kind_vertices: constant(u64::from(load_kind::VERTICES)),
            kind_triangles: constant(u64::from(load_kind::TRIANGLES)),
            kind_window: constant(u64::from(load_kind::OBSERVATION)),
            kind_poses: constant(u64::from(load_kind::POSES)),
        }
    }
}

impl Logic for LoadDecoder {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clock, active, kind, left, addr, took);
        for l in 0..3 {
            self.lane_q[l].clock.next = self.clock.val();
            self.lane16_q[l].clock.next = self.clock.val();
        }
        self.took.d.next = self.take.val();
        // lanes 0-2 and 3-5 of the word, 32 bits apart (LANE_STRIDE)
        self.lane_q[0].d.next = self.word.val().get_bits::<TRANSLATION_BITS>(0);
        self.lane_q[1].d.next = self.word.val().get_bits::<TRANSLATION_BITS>(32);
        self.lane_q[2].d.next = self.word.val().get_bits::<TRANSLATION_BITS>(64);
        self.lane16_q[0].d.next = self.word.val().get_bits::<ANGLE_BITS>(96);
        self.lane16_q[1].d.next = self.word.val().get_bits::<ANGLE_BITS>(128);
        self.lane16_q[2].d.next = self.word.val().get_bits::<ANGLE_BITS>(160);
        self.payload.next = self.took.q.val() & self.active.q.val();
        if self.took.q.val() {
            if self.active.q.val() {
                self.addr.d.next = self.addr.q.val() + self.one.val();
                self.left.d.next = self.left.q.val() - self.one.val();
                self.active.d.next = self.left.q.val() != self.one.val();
            } else {
                self.kind.d.next = self.lane_q[0].q.val().get_bits::<KIND_BITS>(0);
                self.left.d.next = self.lane_q[1].q.val().get_bits::<LOAD_COUNT_BITS>(0);
                self.addr.d.next = self.zero.val();
                self.active.d.next =
                    self.lane_q[1].q.val().get_bits::<LOAD_COUNT_BITS>(0) != self.zero.val();
            }
        }
        if self.reset.val() {
            self.active.d.next = false;
        }
        // the memories' ranges: the entry's bits above each memory's address are zero
        self.in_mesh.next = self.addr.q.val().get_bits::<ABOVE_MESH_BITS>(12)
            == self.zero.val().get_bits::<ABOVE_MESH_BITS>(0);
        self.in_window.next = !self.addr.q.val().get_bit(16);
        self.in_poses.next = self.addr.q.val().get_bits::<ABOVE_POSES_BITS>(10)
            == self.zero.val().get_bits::<ABOVE_POSES_BITS>(0);
        self.vertex_we.next = self.payload.val()
            & (self.kind.q.val() == self.kind_vertices.val())
            & self.in_mesh.val();
        self.triangle_we.next = self.payload.val()
            & (self.kind.q.val() == self.kind_triangles.val())
            & self.in_mesh.val();
        self.window_we.next = self.payload.val()
            & (self.kind.q.val() == self.kind_window.val())
            & self.in_window.val();
        self.pose_we.next =
            self.payload.val() & (self.kind.q.val() == self.kind_poses.val()) & self.in_poses.val();
        self.entry.next = self.addr.q.val();
        for l in 0..3 {
            self.lane[l].next = self.lane_q[l].q.val();
            self.lane16[l].next = self.lane16_q[l].q.val();
        }
    }
}

/// The load decoder's Verilog module.
pub const MODULE: &str = "grip_load_decoder";

/// The load decoder's Verilog, top module [`MODULE`].
pub fn verilog() -> String {
    let mut uut = LoadDecoder::default();
    uut.connect_all();
    crate::emit::verilog_named(&uut, MODULE)
}
