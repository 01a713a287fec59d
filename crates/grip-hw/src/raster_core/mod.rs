//! The raster core (paper section 4.1, figure 2): one sample's render and score, exactly
//! `grip_model::raster::FixedRenderer::render` followed by `grip_model::likelihood::score`.
//!
//! Per sample (`start` with a pose):
//! 1. The pose unit forms R ([`PoseRotationSeq`]: one sine/cosine unit and one DSP in turn,
//!    23 clocks).
//! 2. Every vertex of the mesh memory streams through the vertex unit, one per clock, into the
//!    screen-vertex memory, which has two read ports (the block RAM's true-dual-port mode; its
//!    write port reads during the triangle pass), so two triangles read their six corners in
//!    three clocks. A core on its own reads its own vertex memory; the
//!    accelerator's cores ([`RasterCore::with_shared_vertices`]) read one memory for all: the
//!    vertex pass starts a fixed 23 clocks after `start` and never stalls, and a round's cores
//!    start two clocks apart, so the first core's read address serves every core and each
//!    passes the words it receives on to the next, two clocks later (`vin_*` / `vout_*`).
//! 3. Triangles stream from the triangle memory, two every three clocks, through the setup
//!    unit; drawn ones queue in a 32-entry FIFO in LUT RAM (credits stop the fetch before it
//!    could overflow; 32 entries cost the same LUT RAM as 8 and let the fetch run far enough
//!    ahead to cover runs of culled triangles) while the traversal walks the queue's head's
//!    box, one pixel per clock (skipping runs proven outside), and sends each covered pixel's
//!    depth to the depth buffer's z-test.
//! 4. When the last fragment has landed, the inlier pass streams the frame past the observation
//!    (the depth distributor's read port), builds the contour and counts, clearing the buffer.
//!    It covers only a rectangle holding every covered pixel (`pass_*`; a core on its own is
//!    given its fragment box `bb_*`, cores sharing one observation stream the union of theirs),
//!    since the pixels outside it are empty and count nothing.

pub mod cosim;

use crate::blocks::depth_buffer::{
    DepthBuffer, ADDR_BITS as WINDOW_ADDR_BITS, COUNT_BITS, FRAGMENT_CLOCKS,
};
use crate::blocks::depth_divider;
use crate::blocks::pose_unit::bus::RotationOut;
use crate::blocks::pose_unit::PoseRotationSeq;
use crate::blocks::traversal::Traversal;
use crate::blocks::triangle_setup::bus::PACKED_BITS;
use crate::blocks::triangle_setup::{status, TriangleSetupUnit};
use crate::blocks::vertex_unit::VertexUnit;
use crate::prim::kept_word::KeptWord;
use crate::prim::shared_port_ram::SharedPortRam;
use crate::prim::sync_ram::SyncRam;
use grip_model::fixed::{
    ANGLE_BITS, AREA_BITS, DEPTH_BITS, EDGE_DELTA_BITS, FOCAL_BITS, FRAME_SIDE_BITS,
    MESH_COUNT_BITS, MESH_INDEX_BITS, ORIGIN_BITS, PIXEL_BITS, PRINCIPAL_BITS, RECIP_BITS,
    SUBPIXEL_BITS, TRANSLATION_BITS, VERTEX_BITS,
};
use rust_hdl::prelude::*;

/// Entries of the setup-to-traversal queue.
pub const FIFO_DEPTH: usize = 32;
/// A queue entry's address, and the count of entries queued or in flight (0..=FIFO_DEPTH).
const FIFO_ADDR_BITS: usize = 5;
const FIFO_COUNT_BITS: usize = FIFO_ADDR_BITS + 1;
/// The fetch's credits: queued plus in flight, summed without overflow.
const CREDIT_BITS: usize = FIFO_COUNT_BITS + 1;
const _: () = assert!(FIFO_DEPTH == 1 << FIFO_ADDR_BITS);
/// Clocks between the last triangle leaving the traversal and the inlier pass: the depth
/// divider, the fragment address register, the z-test's read-modify-write and one more.
pub const DRAIN_CLOCKS: u64 = depth_divider::LATENCY as u64 + FRAGMENT_CLOCKS + 2;
/// Width of the drain counter.
const DRAIN_BITS: usize = 5;
const _: () = assert!(DRAIN_CLOCKS < 1 << DRAIN_BITS);

fn bits_one<const N: usize>() -> Bits<N> {
    Bits::<N>::default().replace_bit(0, true)
}

#[derive(Copy, Clone, Debug, PartialEq, LogicState)]
pub enum CoreState {
    Idle,
    Rotate,
    Vertices,
    Triangles,
    Drain,
    Pass,
}

/// A triangle's memory word: its three corner indices.
const TRIANGLE_WORD_BITS: usize = 3 * MESH_INDEX_BITS;
/// A screen vertex's memory word: x and y (window coordinates, 1/16 px) in bits 0-15 and 16-31,
/// the reciprocal w in bits 32-56, the in-front flag in bit 57.
const SCREEN_VERTEX_BITS: usize = 2 * SUBPIXEL_BITS + RECIP_BITS + 1;
// the word's field offsets are literals in `update` for the Verilog generator
const _: () = assert!(SUBPIXEL_BITS == 16 && SCREEN_VERTEX_BITS == 58);
/// The held configuration word (fields and offsets on `cfg`).
const CONFIG_BITS: usize = 2 * MESH_COUNT_BITS
    + 2 * FOCAL_BITS
    + 2 * PRINCIPAL_BITS
    + 2 * ORIGIN_BITS
    + FRAME_SIDE_BITS
    + 2 * DEPTH_BITS
    + 1;
// the offsets on `cfg` are literals in `update`
const _: () = assert!(CONFIG_BITS == 182);

#[derive(LogicBlock)]
pub struct RasterCore {
    pub clock: Signal<In, Clock>,
    /// Synchronous reset (active high): the sample stops, every unit returns to idle and the z-buffer clears itself (`clearing`) once the reset is released.
    pub reset: Signal<In, Bit>,
    /// Mesh vertex write port: vertex `v_addr`, model coordinates in 1/256 mm (20-bit).
    pub v_we: Signal<In, Bit>,
    pub v_addr: Signal<In, Bits<MESH_INDEX_BITS>>,
    pub v_x: Signal<In, Bits<VERTEX_BITS>>,
    pub v_y: Signal<In, Bits<VERTEX_BITS>>,
    pub v_z: Signal<In, Bits<VERTEX_BITS>>,
    /// Mesh triangle write port: triangle `t_addr`, its three vertex indices.
    pub t_we: Signal<In, Bit>,
    pub t_addr: Signal<In, Bits<MESH_INDEX_BITS>>,
    pub t_a: Signal<In, Bits<MESH_INDEX_BITS>>,
    pub t_b: Signal<In, Bits<MESH_INDEX_BITS>>,
    pub t_c: Signal<In, Bits<MESH_INDEX_BITS>>,
    /// The shared vertex stream of a core built [`RasterCore::with_shared_vertices`] (the
    /// accelerator's cores read one vertex memory): `v_read` is the vertex pass's read address,
    /// `vin_*` the word read at it one clock later (the memory's data for the first core of a
    /// round, the `vout_*` of the core launched two clocks earlier for the others), `vout_*` the
    /// same words two clocks later for the core launched next. A core with its own vertex memory
    /// ignores `vin_*` and holds `vout_*` at 0.
    pub v_read: Signal<Out, Bits<MESH_INDEX_BITS>>,
    pub vin_x: Signal<In, Bits<VERTEX_BITS>>,
    pub vin_y: Signal<In, Bits<VERTEX_BITS>>,
    pub vin_z: Signal<In, Bits<VERTEX_BITS>>,
    pub vout_x: Signal<Out, Bits<VERTEX_BITS>>,
    pub vout_y: Signal<Out, Bits<VERTEX_BITS>>,
    pub vout_z: Signal<Out, Bits<VERTEX_BITS>>,
    /// Vertex and triangle counts of the loaded mesh (held).
    pub vertices: Signal<In, Bits<MESH_COUNT_BITS>>,
    pub triangles: Signal<In, Bits<MESH_COUNT_BITS>>,
    /// Camera (Q.8 pixels), frame placement and side, culling, thresholds (held).
    pub fx: Signal<In, Bits<FOCAL_BITS>>,
    pub fy: Signal<In, Bits<FOCAL_BITS>>,
    pub cx: Signal<In, Bits<PRINCIPAL_BITS>>,
    pub cy: Signal<In, Bits<PRINCIPAL_BITS>>,
    pub u0: Signal<In, Bits<ORIGIN_BITS>>,
    pub v0: Signal<In, Bits<ORIGIN_BITS>>,
    pub size: Signal<In, Bits<FRAME_SIDE_BITS>>,
    pub cull: Signal<In, Bit>,
    pub epsilon: Signal<In, Bits<DEPTH_BITS>>,
    pub depth_step: Signal<In, Bits<DEPTH_BITS>>,
    /// The likelihood: 0 the paper's eq. 5, 1 the occlusion rule (the denominators leave out
    /// the pixels an observed surface lies in front of).
    pub occlusion: Signal<In, Bit>,
    /// Render and score one sample with this pose (taken when not busy).
    pub start: Signal<In, Bit>,
    pub tx: Signal<In, Bits<TRANSLATION_BITS>>,
    pub ty: Signal<In, Bits<TRANSLATION_BITS>>,
    pub tz: Signal<In, Bits<TRANSLATION_BITS>>,
    pub roll: Signal<In, Bits<ANGLE_BITS>>,
    pub pitch: Signal<In, Bits<ANGLE_BITS>>,
    pub yaw: Signal<In, Bits<ANGLE_BITS>>,
    /// Observation read port (the depth distributor): window pixel `obs_addr` (row-major), its depth in mm and edge bit one clock later.
    pub obs_addr: Signal<Out, Bits<WINDOW_ADDR_BITS>>,
    pub obs_depth: Signal<In, Bits<DEPTH_BITS>>,
    pub obs_edge: Signal<In, Bit>,
    /// The inlier pass waits for this (tie high for a core on its own): cores sharing one
    /// observation stream start their passes together, so they read the same pixel each clock.
    pub pass_go: Signal<In, Bit>,
    /// Rendering is finished and the pass waits for `pass_go`.
    pub pass_wait: Signal<Out, Bit>,
    /// The box of this sample's fragments (inclusive; lo > hi when nothing was drawn), final
    /// from `pass_wait` on.
    pub bb_i_lo: Signal<Out, Bits<FRAME_SIDE_BITS>>,
    pub bb_i_hi: Signal<Out, Bits<FRAME_SIDE_BITS>>,
    pub bb_j_lo: Signal<Out, Bits<FRAME_SIDE_BITS>>,
    pub bb_j_hi: Signal<Out, Bits<FRAME_SIDE_BITS>>,
    /// The inlier pass's rectangle, taken with `pass_go`: it must hold `bb_*` (tie it to `bb_*`
    /// for a core on its own).
    pub pass_i_lo: Signal<In, Bits<FRAME_SIDE_BITS>>,
    pub pass_i_hi: Signal<In, Bits<FRAME_SIDE_BITS>>,
    pub pass_j_lo: Signal<In, Bits<FRAME_SIDE_BITS>>,
    pub pass_j_hi: Signal<In, Bits<FRAME_SIDE_BITS>>,
    pub busy: Signal<Out, Bit>,
    /// The z-buffer is being cleared after a reset (a start waits until it is done).
    pub clearing: Signal<Out, Bit>,
    /// High for one clock when the counts of the sample are ready (held until the next).
    pub done: Signal<Out, Bit>,
    pub rendered: Signal<Out, Bits<COUNT_BITS>>,
    pub inliers: Signal<Out, Bits<COUNT_BITS>>,
    pub edges: Signal<Out, Bits<COUNT_BITS>>,
    pub edge_inliers: Signal<Out, Bits<COUNT_BITS>>,
    /// Every frame pixel during the inlier pass, row-major: rendered depth (mm, 0 = empty) and contour bit.
    pub px_valid: Signal<Out, Bit>,
    pub px_depth: Signal<Out, Bits<DEPTH_BITS>>,
    pub px_contour: Signal<Out, Bit>,
    /// The configuration inputs (`vertices` .. `occlusion` but `cull`), registered: bits
    /// vertices 0..13, triangles 13..26, fx 26..47, fy 47..68, cx 68..90, cy 90..112, u0 112..125, v0 125..138, size 138..149, epsilon 149..165, depth_step 165..181, occlusion 181.
    cfg: KeptWord<CONFIG_BITS>,
    /// Its `size`.
    size_q: Signal<Local, Bits<FRAME_SIDE_BITS>>,
    rot: PoseRotationSeq,
    vunit: VertexUnit,
    setup: TriangleSetupUnit,
    walk: Traversal,
    zbuf: DepthBuffer,
    vram_x: SyncRam<VERTEX_BITS, MESH_INDEX_BITS>,
    vram_y: SyncRam<VERTEX_BITS, MESH_INDEX_BITS>,
    vram_z: SyncRam<VERTEX_BITS, MESH_INDEX_BITS>,
    /// Triangles: corner indices a, b, c in bits 0-11, 12-23, 24-35 (one 36-bit word fills
    /// the block RAM's width; three 12-bit memories would take half a tile more each).
    tram: SyncRam<TRIANGLE_WORD_BITS, MESH_INDEX_BITS>,
    t_word: Signal<Local, Bits<TRIANGLE_WORD_BITS>>,
    /// The setup unit's corner b: held (a pair's first triangle) or port B's (its second).
    corner1: Signal<Local, Bits<SCREEN_VERTEX_BITS>>,
    /// Screen vertices, one copy: port A writes during the vertex pass; in the triangle pass
    /// its two ports read two triangles' six corners in three clocks (`f_*`).
    sv0: SharedPortRam<SCREEN_VERTEX_BITS, MESH_INDEX_BITS>,
    /// Port B's and port A's words of the clock before, for the setup unit (which gets a
    /// triangle's three corners together).
    corner_a: DFF<Bits<SCREEN_VERTEX_BITS>>,
    corner_b: DFF<Bits<SCREEN_VERTEX_BITS>>,
    /// A triangle's three corners and its valid bit, registered before the setup unit: no path
    /// then runs from the block RAM's output through the setup's first stage.
    s_corner0: DFF<Bits<SCREEN_VERTEX_BITS>>,
    s_corner1: DFF<Bits<SCREEN_VERTEX_BITS>>,
    s_corner2: DFF<Bits<SCREEN_VERTEX_BITS>>,
    s_valid: DFF<Bit>,
    /// The c index of the word read the clock before (a triangle reads its c a clock after its
    /// first clock, when the memory may already give the next triangle's word).
    c_index: DFF<Bits<MESH_INDEX_BITS>>,
    /// The triangle last issued (its memory word is read again while no other is issued).
    t_cur: DFF<Bits<MESH_INDEX_BITS>>,
    fifo: SyncRam<PACKED_BITS, FIFO_ADDR_BITS>,
    /// Reads the shared vertex stream instead of `vram_*` (then one word each).
    shared_vertices: Constant<Bit>,
    vx_hop1: DFF<Bits<VERTEX_BITS>>,
    vx_hop2: DFF<Bits<VERTEX_BITS>>,
    vy_hop1: DFF<Bits<VERTEX_BITS>>,
    vy_hop2: DFF<Bits<VERTEX_BITS>>,
    vz_hop1: DFF<Bits<VERTEX_BITS>>,
    vz_hop2: DFF<Bits<VERTEX_BITS>>,
    zero20: Constant<Bits<VERTEX_BITS>>,
    state: DFF<CoreState>,
    count: DFF<Bits<DRAIN_BITS>>,
    l_tx: DFF<Bits<TRANSLATION_BITS>>,
    l_ty: DFF<Bits<TRANSLATION_BITS>>,
    l_tz: DFF<Bits<TRANSLATION_BITS>>,
    v_issue: DFF<Bits<MESH_COUNT_BITS>>,
    v_done: DFF<Bits<MESH_COUNT_BITS>>,
    t_issue: DFF<Bits<MESH_COUNT_BITS>>,
    in_flight: DFF<Bits<FIFO_COUNT_BITS>>,
    head: DFF<Bits<FIFO_ADDR_BITS>>,
    tail: DFF<Bits<FIFO_ADDR_BITS>>,
    queued: DFF<Bits<FIFO_COUNT_BITS>>,
    vu_valid: DFF<Bit>,
    /// The triangle fetch's schedule of the screen-vertex ports (two triangles in three clocks,
    /// B/A: a0 b0, a1 c0, b1 c1). This clock: the triangle word read gives a triangle's first
    /// clock (ports B and A read its a and b) ...
    f_first: DFF<Bit>,
    /// ... port A reads the first triangle's c, held in `c_index` ...
    f_c: DFF<Bit>,
    /// ... port B reads the a of the word read (the second triangle of a pair) ...
    f_pair: DFF<Bit>,
    /// ... ports B and A read that second triangle's b and its c (held in `c_index`).
    f_rest: DFF<Bit>,
    /// The corners of a triangle are on the ports' outputs: a and b held, c on port A (after
    /// `f_c`), or a held, b on port B, c on port A (after `f_rest`).
    g_c: DFF<Bit>,
    g_rest: DFF<Bit>,
    pushed_last: DFF<Bit>,
    done_reg: DFF<Bit>,
    fr_valid: DFF<Bit>,
    fr_addr: DFF<Bits<WINDOW_ADDR_BITS>>,
    fr_depth: DFF<Bits<DEPTH_BITS>>,
    box_i_lo: DFF<Bits<FRAME_SIDE_BITS>>,
    box_i_hi: DFF<Bits<FRAME_SIDE_BITS>>,
    box_j_lo: DFF<Bits<FRAME_SIDE_BITS>>,
    box_j_hi: DFF<Bits<FRAME_SIDE_BITS>>,
    frag_i11: Signal<Local, Bits<FRAME_SIDE_BITS>>,
    frag_j11: Signal<Local, Bits<FRAME_SIDE_BITS>>,
    empty_lo: Constant<Bits<FRAME_SIDE_BITS>>,
    zero11: Constant<Bits<FRAME_SIDE_BITS>>,
    sv_word: Signal<Local, Bits<SCREEN_VERTEX_BITS>>,
    ok_bit: Signal<Local, Bits<SCREEN_VERTEX_BITS>>,
    entry: Signal<Local, Bits<PACKED_BITS>>,
    b0: Signal<Local, Bits<PACKED_BITS>>,
    b1: Signal<Local, Bits<PACKED_BITS>>,
    b2: Signal<Local, Bits<PACKED_BITS>>,
    row_base: Signal<Local, Bits<{ 2 * WINDOW_ADDR_BITS }>>,
    issue: Signal<Local, Bit>,
    push: Signal<Local, Bit>,
    pop: Signal<Local, Bit>,
    credits: Signal<Local, Bits<CREDIT_BITS>>,
    zero_drain: Constant<Bits<DRAIN_BITS>>,
    one_drain: Constant<Bits<DRAIN_BITS>>,
    /// Queue pointers and counts.
    one_ptr: Constant<Bits<FIFO_ADDR_BITS>>,
    zero_ptr: Constant<Bits<FIFO_ADDR_BITS>>,
    zero_n: Constant<Bits<FIFO_COUNT_BITS>>,
    one_n: Constant<Bits<FIFO_COUNT_BITS>>,
    zero13: Constant<Bits<MESH_COUNT_BITS>>,
    one13: Constant<Bits<MESH_COUNT_BITS>>,
    drain_end: Constant<Bits<DRAIN_BITS>>,
    fifo_depth: Constant<Bits<CREDIT_BITS>>,
    zero58: Constant<Bits<SCREEN_VERTEX_BITS>>,
    ok58: Constant<Bits<SCREEN_VERTEX_BITS>>,
    zero_packed: Constant<Bits<PACKED_BITS>>,
    draw: Constant<Bits<{ status::BITS }>>,
    bias_bit: Constant<Bits<PACKED_BITS>>,
}

impl RasterCore {
    /// A core for frames up to `max_size x max_size` (at most 256) and meshes up to
    /// `max_vertices` and `max_triangles` (at most 4096 each); memories have exactly these depths.
    pub fn new(max_size: usize, max_vertices: usize, max_triangles: usize) -> Self {
        Self::build(max_size, max_vertices, max_triangles, false)
    }

    /// The same core reading its vertices from the shared stream `vin_*` (module doc): no vertex
    /// memory of its own, two clocks of registers passing the stream on.
    pub fn with_shared_vertices(
        max_size: usize,
        max_vertices: usize,
        max_triangles: usize,
    ) -> Self {
        Self::build(max_size, max_vertices, max_triangles, true)
    }

    /// The same core with the fetch's credit limit (the drawn triangles queued or in flight) at
    /// `limit` instead of the queue's [`FIFO_DEPTH`]: only for the test that shows the limit is
    /// tight (a higher one overruns the queue). Call before `connect_all`.
    pub fn with_credit_limit(mut self, limit: usize) -> Self {
        self.fifo_depth = Constant::new((limit as u64).to_bits());
        self
    }

    fn build(max_size: usize, max_vertices: usize, max_triangles: usize, shared: bool) -> Self {
        assert!(
            max_vertices <= 4096 && max_triangles <= 4096,
            "mesh capacity"
        );
        let own_vertices = if shared { 1 } else { max_vertices };
        RasterCore {
            clock: Default::default(),
            reset: Default::default(),
            clearing: Default::default(),
            v_we: Default::default(),
            v_addr: Default::default(),
            v_x: Default::default(),
            v_y: Default::default(),
            v_z: Default::default(),
            t_we: Default::default(),
            t_addr: Default::default(),
            t_a: Default::default(),
            t_b: Default::default(),
            t_c: Default::default(),
            v_read: Default::default(),
            vin_x: Default::default(),
            vin_y: Default::default(),
            vin_z: Default::default(),
            vout_x: Default::default(),
            vout_y: Default::default(),
            vout_z: Default::default(),
            vertices: Default::default(),
            triangles: Default::default(),
            fx: Default::default(),
            fy: Default::default(),
            cx: Default::default(),
            cy: Default::default(),
            u0: Default::default(),
            v0: Default::default(),
            size: Default::default(),
            cull: Default::default(),
            epsilon: Default::default(),
            depth_step: Default::default(),
            occlusion: Default::default(),
            start: Default::default(),
            tx: Default::default(),
            ty: Default::default(),
            tz: Default::default(),
            roll: Default::default(),
            pitch: Default::default(),
            yaw: Default::default(),
            obs_addr: Default::default(),
            obs_depth: Default::default(),
            obs_edge: Default::default(),
            pass_go: Default::default(),
            pass_wait: Default::default(),
            bb_i_lo: Default::default(),
            bb_i_hi: Default::default(),
            bb_j_lo: Default::default(),
            bb_j_hi: Default::default(),
            pass_i_lo: Default::default(),
            pass_i_hi: Default::default(),
            pass_j_lo: Default::default(),
            pass_j_hi: Default::default(),
            busy: Default::default(),
            done: Default::default(),
            rendered: Default::default(),
            inliers: Default::default(),
            edges: Default::default(),
            edge_inliers: Default::default(),
            px_valid: Default::default(),
            px_depth: Default::default(),
            px_contour: Default::default(),
            cfg: Default::default(),
            size_q: Default::default(),
            rot: Default::default(),
            vunit: Default::default(),
            setup: Default::default(),
            walk: Default::default(),
            zbuf: DepthBuffer::new(max_size),
            vram_x: SyncRam::new(own_vertices),
            vram_y: SyncRam::new(own_vertices),
            vram_z: SyncRam::new(own_vertices),
            tram: SyncRam::new(max_triangles),
            t_word: Default::default(),
            corner1: Default::default(),
            sv0: SharedPortRam::new(max_vertices),
            corner_a: Default::default(),
            corner_b: Default::default(),
            s_corner0: Default::default(),
            s_corner1: Default::default(),
            s_corner2: Default::default(),
            s_valid: Default::default(),
            c_index: Default::default(),
            t_cur: Default::default(),
            fifo: SyncRam::distributed(FIFO_DEPTH),
            shared_vertices: Constant::new(shared),
            vx_hop1: Default::default(),
            vx_hop2: Default::default(),
            vy_hop1: Default::default(),
            vy_hop2: Default::default(),
            vz_hop1: Default::default(),
            vz_hop2: Default::default(),
            zero20: Constant::new(0u64.to_bits()),
            state: Default::default(),
            count: Default::default(),
            l_tx: Default::default(),
            l_ty: Default::default(),
            l_tz: Default::default(),
            v_issue: Default::default(),
            v_done: Default::default(),
            t_issue: Default::default(),
            in_flight: Default::default(),
            head: Default::default(),
            tail: Default::default(),
            queued: Default::default(),
            vu_valid: Default::default(),
            f_first: Default::default(),
            f_c: Default::default(),
            f_pair: Default::default(),
            f_rest: Default::default(),
            g_c: Default::default(),
            g_rest: Default::default(),
            pushed_last: Default::default(),
            done_reg: Default::default(),
            fr_valid: Default::default(),
            fr_addr: Default::default(),
            fr_depth: Default::default(),
            box_i_lo: Default::default(),
            box_i_hi: Default::default(),
            box_j_lo: Default::default(),
            box_j_hi: Default::default(),
            frag_i11: Default::default(),
            frag_j11: Default::default(),
            empty_lo: Constant::new(crate::blocks::depth_buffer::EMPTY_LO.to_bits()),
            zero11: Constant::new(0u64.to_bits()),
            sv_word: Default::default(),
            ok_bit: Default::default(),
            entry: Default::default(),
            b0: Default::default(),
            b1: Default::default(),
            b2: Default::default(),
            row_base: Default::default(),
            issue: Default::default(),
            push: Default::default(),
            pop: Default::default(),
            credits: Default::default(),
            zero_drain: Constant::new(0u64.to_bits()),
            one_drain: Constant::new(1u64.to_bits()),
            one_ptr: Constant::new(1u64.to_bits()),
            zero_ptr: Constant::new(0u64.to_bits()),
            zero_n: Constant::new(0u64.to_bits()),
            one_n: Constant::new(1u64.to_bits()),
            zero13: Constant::new(0u64.to_bits()),
            one13: Constant::new(1u64.to_bits()),
            drain_end: Constant::new(DRAIN_CLOCKS.to_bits()),
            fifo_depth: Constant::new((FIFO_DEPTH as u64).to_bits()),
            zero58: Constant::new(0u64.to_bits()),
            ok58: Constant::new((1u64 << 57).to_bits()),
            zero_packed: Constant::new(0u64.to_bits()),
            draw: Constant::new(status::DRAW.to_bits()),
            bias_bit: Constant::new(bits_one::<PACKED_BITS>()),
        }
    }
}

impl Default for RasterCore {
    fn default() -> Self {
        Self::new(200, 4096, 4096)
    }
}

impl Logic for RasterCore {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self,
            clock,
            state,
            count,
            l_tx,
            l_ty,
            l_tz,
            v_issue,
            v_done,
            t_issue,
            in_flight,
            head,
            tail,
            queued,
            vu_valid,
            f_first,
            f_c,
            f_pair,
            f_rest,
            g_c,
            g_rest,
            corner_a,
            corner_b,
            s_corner0,
            s_corner1,
            s_corner2,
            s_valid,
            c_index,
            t_cur,
            pushed_last,
            done_reg,
            fr_valid,
            fr_addr,
            fr_depth,
            box_i_lo,
            box_i_hi,
            box_j_lo,
            box_j_hi,
            vx_hop1,
            vx_hop2,
            vy_hop1,
            vy_hop2,
            vz_hop1,
            vz_hop2
        );
        clock!(self, clock, rot, vunit, setup, walk, zbuf, vram_x, vram_y, vram_z, tram, sv0, fifo);
        self.busy.next = self.state.q.val() != CoreState::Idle;
        self.clearing.next = self.zbuf.clearing.val();
        self.rot.reset.next = self.reset.val();
        self.walk.reset.next = self.reset.val();
        self.zbuf.reset.next = self.reset.val();
        self.pass_wait.next =
            (self.state.q.val() == CoreState::Drain) & (self.count.q.val() == self.drain_end.val());
        self.done_reg.d.next = false;
        self.done.next = self.done_reg.q.val();
        // mesh memories: written by the host, read by the passes
        self.vram_x.write_address.next = self.v_addr.val();
        self.vram_x.write_data.next = self.v_x.val();
        self.vram_x.write_enable.next = self.v_we.val();
        self.vram_x.read_address.next = self.v_issue.q.val().get_bits::<MESH_INDEX_BITS>(0);
        self.vram_y.write_address.next = self.v_addr.val();
        self.vram_y.write_data.next = self.v_y.val();
        self.vram_y.write_enable.next = self.v_we.val();
        self.vram_y.read_address.next = self.v_issue.q.val().get_bits::<MESH_INDEX_BITS>(0);
        self.vram_z.write_address.next = self.v_addr.val();
        self.vram_z.write_data.next = self.v_z.val();
        self.vram_z.write_enable.next = self.v_we.val();
        self.vram_z.read_address.next = self.v_issue.q.val().get_bits::<MESH_INDEX_BITS>(0);
        self.t_word.next = bit_cast::<TRIANGLE_WORD_BITS, MESH_INDEX_BITS>(self.t_a.val())
            | (bit_cast::<TRIANGLE_WORD_BITS, MESH_INDEX_BITS>(self.t_b.val()) << 12)
            | (bit_cast::<TRIANGLE_WORD_BITS, MESH_INDEX_BITS>(self.t_c.val()) << 24);
        self.tram.write_address.next = self.t_addr.val();
        self.tram.write_data.next = self.t_word.val();
        self.tram.write_enable.next = self.t_we.val();
        // 1. the pose unit (its inputs held from the start)
        self.rot.start.next = (self.state.q.val() == CoreState::Idle) & self.start.val();
        self.rot.roll.next = self.roll.val();
        self.rot.pitch.next = self.pitch.val();
        self.rot.yaw.next = self.yaw.val();
        // 2. the vertex unit, fed from the vertex memory (or the shared stream) the clock after
        // its read
        self.v_read.next = self.v_issue.q.val().get_bits::<MESH_INDEX_BITS>(0);
        self.vx_hop1.d.next = self.vin_x.val();
        self.vx_hop2.d.next = self.vx_hop1.q.val();
        self.vy_hop1.d.next = self.vin_y.val();
        self.vy_hop2.d.next = self.vy_hop1.q.val();
        self.vz_hop1.d.next = self.vin_z.val();
        self.vz_hop2.d.next = self.vz_hop1.q.val();
        self.vunit.in_valid.next = self.vu_valid.q.val();
        if self.shared_vertices.val() {
            self.vunit.vx.next = self.vin_x.val();
            self.vunit.vy.next = self.vin_y.val();
            self.vunit.vz.next = self.vin_z.val();
            self.vout_x.next = self.vx_hop2.q.val();
            self.vout_y.next = self.vy_hop2.q.val();
            self.vout_z.next = self.vz_hop2.q.val();
        } else {
            self.vunit.vx.next = self.vram_x.read_data.val();
            self.vunit.vy.next = self.vram_y.read_data.val();
            self.vunit.vz.next = self.vram_z.read_data.val();
            self.vout_x.next = self.zero20.val();
            self.vout_y.next = self.zero20.val();
            self.vout_z.next = self.zero20.val();
        }
        RotationOut::join(&mut self.rot.rotation, &mut self.vunit.rotation);
        self.vunit.tx.next = self.l_tx.q.val();
        self.vunit.ty.next = self.l_ty.q.val();
        self.vunit.tz.next = self.l_tz.q.val();
        // the configuration, registered in the core's own kept copy (one flip-flop per bit and
        // core, not one net from the host registers to every core): it takes effect a clock
        // after it is written, long before a start
        self.cfg.clock.next = self.clock.val();
        self.cfg.d.next = bit_cast::<CONFIG_BITS, MESH_COUNT_BITS>(self.vertices.val())
            | (bit_cast::<CONFIG_BITS, MESH_COUNT_BITS>(self.triangles.val()) << 13)
            | (bit_cast::<CONFIG_BITS, FOCAL_BITS>(self.fx.val()) << 26)
            | (bit_cast::<CONFIG_BITS, FOCAL_BITS>(self.fy.val()) << 47)
            | (bit_cast::<CONFIG_BITS, PRINCIPAL_BITS>(self.cx.val()) << 68)
            | (bit_cast::<CONFIG_BITS, PRINCIPAL_BITS>(self.cy.val()) << 90)
            | (bit_cast::<CONFIG_BITS, ORIGIN_BITS>(self.u0.val()) << 112)
            | (bit_cast::<CONFIG_BITS, ORIGIN_BITS>(self.v0.val()) << 125)
            | (bit_cast::<CONFIG_BITS, FRAME_SIDE_BITS>(self.size.val()) << 138)
            | (bit_cast::<CONFIG_BITS, DEPTH_BITS>(self.epsilon.val()) << 149)
            | (bit_cast::<CONFIG_BITS, DEPTH_BITS>(self.depth_step.val()) << 165)
            | (bit_cast::<CONFIG_BITS, 1>(self.occlusion.val().into()) << 181);
        self.size_q.next = self.cfg.q.val().get_bits::<FRAME_SIDE_BITS>(138);
        self.vunit.fx.next = self.cfg.q.val().get_bits::<FOCAL_BITS>(26);
        self.vunit.fy.next = self.cfg.q.val().get_bits::<FOCAL_BITS>(47);
        self.vunit.cx.next = self.cfg.q.val().get_bits::<PRINCIPAL_BITS>(68);
        self.vunit.cy.next = self.cfg.q.val().get_bits::<PRINCIPAL_BITS>(90);
        self.vunit.u0.next = self.cfg.q.val().get_bits::<ORIGIN_BITS>(112);
        self.vunit.v0.next = self.cfg.q.val().get_bits::<ORIGIN_BITS>(125);
        if self.vunit.visible.val() {
            self.ok_bit.next = self.ok58.val();
        } else {
            self.ok_bit.next = self.zero58.val();
        }
        self.sv_word.next = bit_cast::<SCREEN_VERTEX_BITS, SUBPIXEL_BITS>(self.vunit.x.val())
            | (bit_cast::<SCREEN_VERTEX_BITS, SUBPIXEL_BITS>(self.vunit.y.val()) << 16)
            | (bit_cast::<SCREEN_VERTEX_BITS, RECIP_BITS>(self.vunit.w.val()) << 32)
            | self.ok_bit.val();
        // port A writes in the vertex pass; in the triangle pass it reads corner b in a
        // triangle's first clock, else the c held in `c_index` (`f_c`: the first triangle's,
        // `f_rest`: the second's, whose word was read the clock before too)
        if self.state.q.val() == CoreState::Vertices {
            self.sv0.address_a.next = self.v_done.q.val().get_bits::<MESH_INDEX_BITS>(0);
        } else if self.f_first.q.val() {
            self.sv0.address_a.next = self.tram.read_data.val().get_bits::<MESH_INDEX_BITS>(12);
        } else {
            self.sv0.address_a.next = self.c_index.q.val();
        }
        self.sv0.write_data_a.next = self.sv_word.val();
        self.sv0.write_enable_a.next = self.vunit.out_valid.val();
        // 3. triangle fetch, two triangles in three clocks (`f_first`): the indices, then the
        // corners (port B: a0 a1 b1, port A: b0 c0 c1), then the setup unit with each
        // triangle's three corners together (a0 b0 held and c0; a1 held, b1 and c1)
        self.c_index.d.next = self.tram.read_data.val().get_bits::<MESH_INDEX_BITS>(24);
        if self.f_rest.q.val() {
            self.sv0.address_b.next = self.tram.read_data.val().get_bits::<MESH_INDEX_BITS>(12);
        } else {
            self.sv0.address_b.next = self.tram.read_data.val().get_bits::<MESH_INDEX_BITS>(0);
        }
        self.corner_a.d.next = self.sv0.read_data_b.val();
        self.corner_b.d.next = self.sv0.read_data_a.val();
        self.s_valid.d.next = self.g_c.q.val() | self.g_rest.q.val();
        self.setup.in_valid.next = self.s_valid.q.val();
        self.setup.cull.next = self.cull.val();
        self.setup.size.next = self.cfg.q.val().get_bits::<FRAME_SIDE_BITS>(138);
        if self.g_rest.q.val() {
            self.corner1.next = self.sv0.read_data_b.val();
        } else {
            self.corner1.next = self.corner_b.q.val();
        }
        self.s_corner0.d.next = self.corner_a.q.val();
        self.s_corner1.d.next = self.corner1.val();
        self.s_corner2.d.next = self.sv0.read_data_a.val();
        self.setup.x0.next = self.s_corner0.q.val().get_bits::<SUBPIXEL_BITS>(0);
        self.setup.y0.next = self.s_corner0.q.val().get_bits::<SUBPIXEL_BITS>(16);
        self.setup.w0.next = self.s_corner0.q.val().get_bits::<RECIP_BITS>(32);
        self.setup.ok0.next = self.s_corner0.q.val().get_bit(57);
        self.setup.x1.next = self.s_corner1.q.val().get_bits::<SUBPIXEL_BITS>(0);
        self.setup.y1.next = self.s_corner1.q.val().get_bits::<SUBPIXEL_BITS>(16);
        self.setup.w1.next = self.s_corner1.q.val().get_bits::<RECIP_BITS>(32);
        self.setup.ok1.next = self.s_corner1.q.val().get_bit(57);
        self.setup.x2.next = self.s_corner2.q.val().get_bits::<SUBPIXEL_BITS>(0);
        self.setup.y2.next = self.s_corner2.q.val().get_bits::<SUBPIXEL_BITS>(16);
        self.setup.w2.next = self.s_corner2.q.val().get_bits::<RECIP_BITS>(32);
        self.setup.ok2.next = self.s_corner2.q.val().get_bit(57);
        if self.setup.setup.e0.bias.val() {
            self.b0.next = self.bias_bit.val() << 100;
        } else {
            self.b0.next = self.zero_packed.val();
        }
        if self.setup.setup.e1.bias.val() {
            self.b1.next = self.bias_bit.val() << 167;
        } else {
            self.b1.next = self.zero_packed.val();
        }
        if self.setup.setup.e2.bias.val() {
            self.b2.next = self.bias_bit.val() << 234;
        } else {
            self.b2.next = self.zero_packed.val();
        }
        self.entry.next = bit_cast::<PACKED_BITS, 34>(self.setup.setup.d.val())
            | (bit_cast::<PACKED_BITS, 16>(self.setup.setup.e0.xa.val()) << 34)
            | (bit_cast::<PACKED_BITS, 16>(self.setup.setup.e0.ya.val()) << 50)
            | (bit_cast::<PACKED_BITS, 17>(self.setup.setup.e0.dx.val()) << 66)
            | (bit_cast::<PACKED_BITS, 17>(self.setup.setup.e0.dy.val()) << 83)
            | (bit_cast::<PACKED_BITS, 16>(self.setup.setup.e1.xa.val()) << 101)
            | (bit_cast::<PACKED_BITS, 16>(self.setup.setup.e1.ya.val()) << 117)
            | (bit_cast::<PACKED_BITS, 17>(self.setup.setup.e1.dx.val()) << 133)
            | (bit_cast::<PACKED_BITS, 17>(self.setup.setup.e1.dy.val()) << 150)
            | (bit_cast::<PACKED_BITS, 16>(self.setup.setup.e2.xa.val()) << 168)
            | (bit_cast::<PACKED_BITS, 16>(self.setup.setup.e2.ya.val()) << 184)
            | (bit_cast::<PACKED_BITS, 17>(self.setup.setup.e2.dx.val()) << 200)
            | (bit_cast::<PACKED_BITS, 17>(self.setup.setup.e2.dy.val()) << 217)
            | (bit_cast::<PACKED_BITS, 25>(self.setup.setup.wa.val()) << 235)
            | (bit_cast::<PACKED_BITS, 25>(self.setup.setup.wb.val()) << 260)
            | (bit_cast::<PACKED_BITS, 25>(self.setup.setup.wc.val()) << 285)
            | (bit_cast::<PACKED_BITS, 10>(self.setup.setup.i_lo.val()) << 310)
            | (bit_cast::<PACKED_BITS, 10>(self.setup.setup.i_hi.val()) << 320)
            | (bit_cast::<PACKED_BITS, 10>(self.setup.setup.j_lo.val()) << 330)
            | (bit_cast::<PACKED_BITS, 10>(self.setup.setup.j_hi.val()) << 340)
            | self.b0.val()
            | self.b1.val()
            | self.b2.val();
        self.push.next = self.setup.out_valid.val() & (self.setup.status.val() == self.draw.val());
        self.fifo.write_address.next = self.tail.q.val();
        self.fifo.write_data.next = self.entry.val();
        self.fifo.write_enable.next = self.push.val();
        self.fifo.read_address.next = self.head.q.val();
        // the traversal takes the queue's head (its word is valid once it was written before
        // the last clock)
        self.walk.setup.d.next = self.fifo.read_data.val().get_bits::<AREA_BITS>(0);
        self.walk.setup.e0.xa.next = self.fifo.read_data.val().get_bits::<SUBPIXEL_BITS>(34);
        self.walk.setup.e0.ya.next = self.fifo.read_data.val().get_bits::<SUBPIXEL_BITS>(50);
        self.walk.setup.e0.dx.next = self.fifo.read_data.val().get_bits::<EDGE_DELTA_BITS>(66);
        self.walk.setup.e0.dy.next = self.fifo.read_data.val().get_bits::<EDGE_DELTA_BITS>(83);
        self.walk.setup.e0.bias.next = self.fifo.read_data.val().get_bit(100);
        self.walk.setup.e1.xa.next = self.fifo.read_data.val().get_bits::<SUBPIXEL_BITS>(101);
        self.walk.setup.e1.ya.next = self.fifo.read_data.val().get_bits::<SUBPIXEL_BITS>(117);
        self.walk.setup.e1.dx.next = self.fifo.read_data.val().get_bits::<EDGE_DELTA_BITS>(133);
        self.walk.setup.e1.dy.next = self.fifo.read_data.val().get_bits::<EDGE_DELTA_BITS>(150);
        self.walk.setup.e1.bias.next = self.fifo.read_data.val().get_bit(167);
        self.walk.setup.e2.xa.next = self.fifo.read_data.val().get_bits::<SUBPIXEL_BITS>(168);
        self.walk.setup.e2.ya.next = self.fifo.read_data.val().get_bits::<SUBPIXEL_BITS>(184);
        self.walk.setup.e2.dx.next = self.fifo.read_data.val().get_bits::<EDGE_DELTA_BITS>(200);
        self.walk.setup.e2.dy.next = self.fifo.read_data.val().get_bits::<EDGE_DELTA_BITS>(217);
        self.walk.setup.e2.bias.next = self.fifo.read_data.val().get_bit(234);
        self.walk.setup.wa.next = self.fifo.read_data.val().get_bits::<RECIP_BITS>(235);
        self.walk.setup.wb.next = self.fifo.read_data.val().get_bits::<RECIP_BITS>(260);
        self.walk.setup.wc.next = self.fifo.read_data.val().get_bits::<RECIP_BITS>(285);
        self.walk.setup.i_lo.next = self.fifo.read_data.val().get_bits::<PIXEL_BITS>(310);
        self.walk.setup.i_hi.next = self.fifo.read_data.val().get_bits::<PIXEL_BITS>(320);
        self.walk.setup.j_lo.next = self.fifo.read_data.val().get_bits::<PIXEL_BITS>(330);
        self.walk.setup.j_hi.next = self.fifo.read_data.val().get_bits::<PIXEL_BITS>(340);
        self.pop.next = (self.state.q.val() == CoreState::Triangles)
            & self.walk.ready.val()
            & ((self.queued.q.val() > self.one_n.val())
                | ((self.queued.q.val() == self.one_n.val()) & !self.pushed_last.q.val()));
        self.walk.start.next = self.pop.val();
        self.credits.next = bit_cast::<CREDIT_BITS, FIFO_COUNT_BITS>(self.queued.q.val())
            + bit_cast::<CREDIT_BITS, FIFO_COUNT_BITS>(self.in_flight.q.val());
        // not the clock before both ports read a pair's second triangle (`f_rest`); a
        // triangle issued in a first clock pairs with it
        self.issue.next = (self.state.q.val() == CoreState::Triangles)
            & (self.t_issue.q.val() < self.cfg.q.val().get_bits::<MESH_COUNT_BITS>(13))
            & (self.credits.val() < self.fifo_depth.val())
            & !self.f_pair.q.val();
        self.f_first.d.next = self.issue.val() & !self.f_first.q.val();
        self.f_pair.d.next = self.issue.val() & self.f_first.q.val();
        self.f_c.d.next = self.f_first.q.val();
        self.f_rest.d.next = self.f_pair.q.val();
        self.g_c.d.next = self.f_c.q.val();
        self.g_rest.d.next = self.f_rest.q.val();
        // a triangle's word is read at its issue and again while no other is issued
        if self.issue.val() {
            self.tram.read_address.next = self.t_issue.q.val().get_bits::<MESH_INDEX_BITS>(0);
        } else {
            self.tram.read_address.next = self.t_cur.q.val();
        }
        self.pushed_last.d.next = self.push.val();
        if self.issue.val() {
            self.t_issue.d.next = self.t_issue.q.val() + self.one13.val();
            self.t_cur.d.next = self.t_issue.q.val().get_bits::<MESH_INDEX_BITS>(0);
        }
        if self.issue.val() & !self.setup.out_valid.val() {
            self.in_flight.d.next = self.in_flight.q.val() + self.one_n.val();
        }
        if !self.issue.val() & self.setup.out_valid.val() {
            self.in_flight.d.next = self.in_flight.q.val() - self.one_n.val();
        }
        if self.push.val() {
            self.tail.d.next = self.tail.q.val() + self.one_ptr.val();
        }
        if self.pop.val() {
            self.head.d.next = self.head.q.val() + self.one_ptr.val();
        }
        if self.push.val() & !self.pop.val() {
            self.queued.d.next = self.queued.q.val() + self.one_n.val();
        }
        if !self.push.val() & self.pop.val() {
            self.queued.d.next = self.queued.q.val() - self.one_n.val();
        }
        // fragments: pixel address j size + i, one register, then the z-test
        self.row_base.next = bit_cast::<WINDOW_ADDR_BITS, PIXEL_BITS>(self.walk.frag_j.val())
            * bit_cast::<WINDOW_ADDR_BITS, FRAME_SIDE_BITS>(self.size_q.val());
        self.fr_valid.d.next = self.walk.frag_valid.val();
        self.fr_addr.d.next = self.row_base.val().get_bits::<WINDOW_ADDR_BITS>(0)
            + bit_cast::<WINDOW_ADDR_BITS, PIXEL_BITS>(self.walk.frag_i.val());
        self.fr_depth.d.next = self.walk.frag_depth.val();
        // the fragments' box (every covered pixel had a fragment, every fragment's pixel ends covered)
        self.frag_i11.next = bit_cast::<FRAME_SIDE_BITS, PIXEL_BITS>(self.walk.frag_i.val());
        self.frag_j11.next = bit_cast::<FRAME_SIDE_BITS, PIXEL_BITS>(self.walk.frag_j.val());
        if self.walk.frag_valid.val() {
            if self.frag_i11.val() < self.box_i_lo.q.val() {
                self.box_i_lo.d.next = self.frag_i11.val();
            }
            if self.frag_i11.val() > self.box_i_hi.q.val() {
                self.box_i_hi.d.next = self.frag_i11.val();
            }
            if self.frag_j11.val() < self.box_j_lo.q.val() {
                self.box_j_lo.d.next = self.frag_j11.val();
            }
            if self.frag_j11.val() > self.box_j_hi.q.val() {
                self.box_j_hi.d.next = self.frag_j11.val();
            }
        }
        self.bb_i_lo.next = self.box_i_lo.q.val();
        self.bb_i_hi.next = self.box_i_hi.q.val();
        self.bb_j_lo.next = self.box_j_lo.q.val();
        self.bb_j_hi.next = self.box_j_hi.q.val();
        self.zbuf.pass_i_lo.next = self.pass_i_lo.val();
        self.zbuf.pass_i_hi.next = self.pass_i_hi.val();
        self.zbuf.pass_j_lo.next = self.pass_j_lo.val();
        self.zbuf.pass_j_hi.next = self.pass_j_hi.val();
        self.zbuf.frag_valid.next = self.fr_valid.q.val();
        self.zbuf.frag_addr.next = self.fr_addr.q.val();
        self.zbuf.frag_depth.next = self.fr_depth.q.val();
        // 4. the inlier pass
        self.zbuf.size.next = self.cfg.q.val().get_bits::<FRAME_SIDE_BITS>(138);
        self.zbuf.epsilon.next = self.cfg.q.val().get_bits::<DEPTH_BITS>(149);
        self.zbuf.depth_step.next = self.cfg.q.val().get_bits::<DEPTH_BITS>(165);
        self.zbuf.occlusion.next = self.cfg.q.val().get_bit(181);
        self.zbuf.pass_start.next = false;
        self.obs_addr.next = self.zbuf.obs_addr.val();
        self.zbuf.obs_depth.next = self.obs_depth.val();
        self.zbuf.obs_edge.next = self.obs_edge.val();
        self.px_valid.next = self.zbuf.px_valid.val();
        self.px_depth.next = self.zbuf.px_depth.val();
        self.px_contour.next = self.zbuf.px_contour.val();
        self.rendered.next = self.zbuf.rendered.val();
        self.inliers.next = self.zbuf.inliers.val();
        self.edges.next = self.zbuf.edges.val();
        self.edge_inliers.next = self.zbuf.edge_inliers.val();
        self.vu_valid.d.next = false;
        match self.state.q.val() {
            CoreState::Idle => {
                if self.start.val() {
                    self.l_tx.d.next = self.tx.val();
                    self.l_ty.d.next = self.ty.val();
                    self.l_tz.d.next = self.tz.val();
                    self.count.d.next = self.zero_drain.val();
                    self.v_issue.d.next = self.zero13.val();
                    self.v_done.d.next = self.zero13.val();
                    self.t_issue.d.next = self.zero13.val();
                    self.box_i_lo.d.next = self.empty_lo.val();
                    self.box_i_hi.d.next = self.zero11.val();
                    self.box_j_lo.d.next = self.empty_lo.val();
                    self.box_j_hi.d.next = self.zero11.val();
                    self.state.d.next = CoreState::Rotate;
                }
            }
            CoreState::Rotate => {
                // the pose unit works from the start clock on
                if !self.rot.busy.val() {
                    self.state.d.next = CoreState::Vertices;
                }
            }
            CoreState::Vertices => {
                if self.v_issue.q.val() < self.cfg.q.val().get_bits::<MESH_COUNT_BITS>(0) {
                    self.vu_valid.d.next = true;
                    self.v_issue.d.next = self.v_issue.q.val() + self.one13.val();
                }
                if self.vunit.out_valid.val() {
                    self.v_done.d.next = self.v_done.q.val() + self.one13.val();
                }
                if self.v_done.q.val() == self.cfg.q.val().get_bits::<MESH_COUNT_BITS>(0) {
                    self.state.d.next = CoreState::Triangles;
                }
            }
            CoreState::Triangles => {
                if (self.t_issue.q.val() == self.cfg.q.val().get_bits::<MESH_COUNT_BITS>(13))
                    & (self.in_flight.q.val() == self.zero_n.val())
                    & (self.queued.q.val() == self.zero_n.val())
                    & self.walk.idle.val()
                {
                    self.count.d.next = self.zero_drain.val();
                    self.state.d.next = CoreState::Drain;
                }
            }
            CoreState::Drain => {
                if self.count.q.val() == self.drain_end.val() {
                    if self.pass_go.val() {
                        self.zbuf.pass_start.next = true;
                        self.state.d.next = CoreState::Pass;
                    }
                } else {
                    self.count.d.next = self.count.q.val() + self.one_drain.val();
                }
            }
            CoreState::Pass => {
                if self.zbuf.pass_done.val() {
                    self.done_reg.d.next = true;
                    self.state.d.next = CoreState::Idle;
                }
            }
        }
        // a reset stops the sample where it is; the z-buffer clears itself after it
        if self.reset.val() {
            self.vu_valid.d.next = false;
            self.f_first.d.next = false;
            self.f_pair.d.next = false;
            self.f_c.d.next = false;
            self.f_rest.d.next = false;
            self.g_c.d.next = false;
            self.g_rest.d.next = false;
            self.pushed_last.d.next = false;
            self.fr_valid.d.next = false;
            self.done_reg.d.next = false;
            self.in_flight.d.next = self.zero_n.val();
            self.queued.d.next = self.zero_n.val();
            self.head.d.next = self.zero_ptr.val();
            self.tail.d.next = self.zero_ptr.val();
            self.state.d.next = CoreState::Idle;
        }
    }
}

/// The raster core's Verilog module.
pub const MODULE: &str = "grip_raster_core";

/// The raster core's Verilog for frames up to `size` and the default 4096 / 4096 mesh
/// capacity, top module [`MODULE`].
pub fn verilog(size: u32) -> String {
    let mut uut = RasterCore::new(size as usize, 4096, 4096);
    uut.connect_all();
    crate::emit::verilog_named(&uut, MODULE)
}
