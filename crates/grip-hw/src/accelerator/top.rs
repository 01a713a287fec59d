//! The generative-stage accelerator (`grip_accelerator`): N raster cores, the shared observation
//! window (the depth distributor), one weight unit, the sorter, the threshold-table resampler and
//! the diffuser with its ping-pong sample buffer, run by a controller that is exactly the loop of
//! `grip_model::sampling::FixedEngine::run`.
//!
//! Host side: AXI4-Lite registers ([`super::regmap`], [`HostRegisters`]), an AXI4-Stream load
//! port (mesh, observation window, start poses) and an AXI4-Stream trace port (every scored sample
//! of every iteration), formats in [`super::regmap::STREAMS_DOC`].
//!
//! One iteration:
//! 0. With LAUNCH_ORDER, the sorter sorts the iteration's launch keys (made by the launch-key
//!    unit as the poses were loaded or diffused, `docs/accelerator.md`, "The launch order"): launch
//!    position `idx` holds the sample `slot` read from the sorter's result port. Without it,
//!    `slot = idx`. The results do not depend on the order.
//! 1. Rounds of up to N samples: the sample at launch position `base + c` goes to core c (two
//!    clocks per core: the pose is read from the sample buffer, then the core starts). Cores
//!    render at their own pace and wait at their inlier pass; when every started core waits, all
//!    passes start on the same clock over the same rectangle (the union of the cores' fragment
//!    boxes), so every core reads the same observation pixel each clock and one copy of the window
//!    serves them all (the depth distributor is a broadcast of one block-RAM read port).
//! 2. The round's counts go through the weight unit one sample after the other (24 clocks each:
//!    the unit's 20, the counts registered, its start, the weight taken, the trace recorded);
//!    each weight goes to the sorter's memory (at its sample index), into the sum, into the
//!    best-so-far comparison (strictly greater, or equal to this iteration's best at a higher
//!    index: the model's highest weight with the lowest index), and onto the trace port. Unless
//!    it was the iteration's last round, the next round is launched first and renders meanwhile
//!    (a core holds its counts until its next pass starts, and that pass waits until the weighing
//!    is done), so weighing costs no render time.
//! 3. After the last round: stop when `sum >= tau M` (converged), when the stall watch says the
//!    best weight stalled (`blocks/stall_watch/`, off with PATIENCE = 0) or at the iteration limit;
//!    otherwise sort, load the resampler from the sorted order through the draw-weight unit (each
//!    sample's draw against the best, `grip_model::blocks::draw_weight`), draw M parents straight into the
//!    diffuser (one child per clock into the other bank), anneal the sigmas, swap banks.

use super::box_union::{union_levels, RoundUnion};
use super::count_select::CountSelect;
use super::regmap;
use crate::accelerator::launch_key::LaunchKey;
use crate::axi::{AxiLiteSlave, AxisMaster, AxisSlave, AXIL_DATA_BITS, STREAM_BITS};
use crate::blocks::annealer::Annealer;
use crate::blocks::axi_registers::HostRegisters;
use crate::blocks::best_pose::BestPose;
use crate::blocks::depth_buffer::ADDR_BITS as WINDOW_ADDR_BITS;
use crate::blocks::diffuser::{Diffuser, DOF_INDEX_BITS};
use crate::blocks::draw_weight::DrawWeight;
use crate::blocks::load_decoder::LoadDecoder;
use crate::blocks::resampler::Resampler;
use crate::blocks::reset_hold::ResetHold;
use crate::blocks::sorter::Sorter;
use crate::blocks::stall_watch::StallWatch;
use crate::blocks::weight_unit::WeightUnit;
use crate::construct::{constant, defaults};
use crate::prim::kept_copies::KeptCopies;
use crate::prim::kept_word::KeptWord;
use crate::prim::mul_wide::MulWide;
use crate::prim::sync_ram::SyncRam;
use crate::raster_core::RasterCore;
use grip_model::fixed::{
    DEPTH_BITS, HW_MAX_MESH, MESH_INDEX_BITS, RATIO_BITS, SAMPLE_COUNT_BITS, SAMPLE_INDEX_BITS,
    VERTEX_BITS,
};
use rust_hdl::prelude::*;

/// Largest number of raster cores.
pub const MAX_CORES: usize = 32;
/// Largest frame side: the z-buffer's and the observation window's 16 address bits.
pub const MAX_FRAME_SIDE: usize = 1 << (WINDOW_ADDR_BITS / 2);
/// Largest M (the sampling blocks' capacity).
pub const MAX_SAMPLES: usize = grip_model::fixed::HW_MAX_SAMPLES;
// the register map (grip-host, which cannot see the model) states the same limit
const _: () = assert!(MAX_SAMPLES == regmap::MAX_SAMPLES);
/// Cores served by one register copy of the observation window's read word.
pub const OBS_GROUP: usize = 4;
// the broadcast's index `i / 4` below is written as a literal for the Verilog generator
const _: () = assert!(OBS_GROUP == 4);

/// What is built: the core count and every core's capacities.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct AcceleratorConfig {
    pub cores: usize,
    /// Largest frame side (the z-buffer and observation window are this square).
    pub max_size: usize,
    /// Mesh capacity: vertices (one memory for all cores), triangles (a memory per core).
    pub max_vertices: usize,
    pub max_triangles: usize,
}

impl Default for AcceleratorConfig {
    fn default() -> Self {
        AcceleratorConfig {
            cores: 10,
            max_size: 200,
            max_vertices: 4096,
            max_triangles: 4096,
        }
    }
}

impl AcceleratorConfig {
    pub fn validate(&self) -> Result<(), String> {
        if self.cores == 0 || self.cores > MAX_CORES {
            return Err(format!("cores = {}: expected 1..={MAX_CORES}", self.cores));
        }
        if self.max_size == 0 || self.max_size > MAX_FRAME_SIDE {
            return Err(format!(
                "max_size = {}: expected 1..={MAX_FRAME_SIDE}",
                self.max_size
            ));
        }
        for (name, v) in [
            ("max_vertices", self.max_vertices),
            ("max_triangles", self.max_triangles),
        ] {
            if v == 0 || v > HW_MAX_MESH {
                return Err(format!("{name} = {v}: expected 1..={HW_MAX_MESH}"));
            }
        }
        Ok(())
    }

    /// "1 raster core", "10 raster cores": the count as the generated files name it.
    pub fn cores_phrase(&self) -> String {
        match self.cores {
            1 => "1 raster core".into(),
            n => format!("{n} raster cores"),
        }
    }

    /// The INFO register's value.
    pub fn info(&self) -> u32 {
        regmap::info_word(self.cores as u32, self.max_size as u32)
    }

    /// The CAPACITY register's value.
    pub fn capacity(&self) -> u32 {
        regmap::capacity_word(self.max_vertices as u32, self.max_triangles as u32)
    }
}

#[derive(Copy, Clone, Debug, PartialEq, LogicState)]
pub enum RunState {
    Idle,
    /// Load the seven random streams (one diffusion stream per clock).
    Seed,
    /// Sort the launch keys (the launch order of the iteration).
    Order,
    OrderWait,
    /// The sample launched `idx`-th is looked up in the launch order (before an iteration's
    /// first launch; `Launch` and `Pass` look up the next one themselves).
    Lookup,
    /// Its pose is read from the sample buffer.
    Fetch,
    /// Core `sel` starts with that pose.
    Launch,
    /// Started cores render; the passes start together when all of them wait.
    Render,
    /// Inlier passes.
    Pass,
    /// The weight unit takes the counts of core `sel`.
    WeighStart,
    WeighWait,
    /// The weighed sample's trace word, and its pose if it is the new best.
    Record,
    /// The trace word of sample `idx` waits for `m_axis.tready`.
    Trace,
    /// Convergence and iteration limit.
    Check,
    Sort,
    SortWait,
    /// Sorted entries into the resampler, one per clock.
    Load,
    Draw,
    DrawWait,
    /// Sigmas annealed, banks swapped.
    Anneal,
}

/// A word of the observation window: depth in bits 0-15, the observed edge in bit 16.
const WINDOW_WORD_BITS: usize = DEPTH_BITS + 1;
// EPSILON's rule bit is a literal in `update` (the emitter names constants it cannot see)
const _: () = assert!(regmap::EPSILON_OCCLUSION_BIT == 16 && DEPTH_BITS == 16);
/// An iteration count, 0..=65,535 (the ITERATIONS and MAX_ITERATIONS registers).
const ITERATION_BITS: usize = 16;
/// The sum of an iteration's weights: at most 1,024 of them, each below 2^17 (2.0 in Q1.16).
const SUM_BITS: usize = RATIO_BITS + SAMPLE_INDEX_BITS;
const _: () = assert!(SUM_BITS == 27);

#[derive(LogicBlock)]
pub struct Accelerator {
    pub clock: Signal<In, Clock>,
    /// AXI ARESETn: active low, synchronous to `clock` (the block design's processor-system
    /// reset). While low, and for one clock after, no AXI channel is valid or ready.
    pub aresetn: Signal<In, Bit>,
    /// AXI4-Lite control and status (see the register map).
    pub s_axil: AxiLiteSlave,
    /// AXI4-Stream load port: header words and payloads (ready only while `busy` is low).
    pub s_axis: AxisSlave,
    /// AXI4-Stream trace port: one word per scored sample.
    pub m_axis: AxisMaster,
    /// High from a start until the run's result is in the registers.
    pub busy: Signal<Out, Bit>,
    regs: HostRegisters,
    /// The reset's and the abort's hold, and every unit's reset copy (`blocks/reset_hold/`).
    reset_hold: ResetHold,
    /// A reset's or an abort's clean-up is under way (the hold, the depth buffers' clear, a trace
    /// word still offered): a start waits.
    settling: Signal<Local, Bit>,
    /// The `busy` output: a run, a start under way or the clean-up.
    busy_now: Signal<Local, Bit>,
    any_clearing: Signal<Local, Bit>,
    cores: Vec<RasterCore>,
    /// One-hot core select of the launch and weigh loops.
    sel: Vec<DFF<Bit>>,
    /// Core `i` starts: `Fetch` with core `i` selected, registered (`Launch` follows `Fetch`).
    core_go: Vec<DFF<Bit>>,
    /// A start accepted (registered: the run begins a clock after the CONTROL write), and the
    /// trace bit of that write.
    start_go: DFF<Bit>,
    trace_req: DFF<Bit>,
    start_ok: Signal<Local, Bit>,
    /// The last clock was `Anneal`: the sigmas take their annealed values.
    annealing: DFF<Bit>,
    obs: SyncRam<WINDOW_WORD_BITS, WINDOW_ADDR_BITS>,
    /// The window's read word, one kept register per group of [`OBS_GROUP`] cores (the depth
    /// distributor's fanout; the cores take it `OBS_LATENCY` clocks after the address).
    obs_copy: Vec<KeptWord<WINDOW_WORD_BITS>>,
    /// The mesh's vertices, one memory for all cores (their vertex passes run two clocks apart,
    /// so the words pass from core to core: `RasterCore::with_shared_vertices`).
    vram_x: SyncRam<VERTEX_BITS, MESH_INDEX_BITS>,
    vram_y: SyncRam<VERTEX_BITS, MESH_INDEX_BITS>,
    vram_z: SyncRam<VERTEX_BITS, MESH_INDEX_BITS>,
    weigh: WeightUnit,
    sorter: Sorter,
    draw: DrawWeight,
    resampler: Resampler,
    diffuser: Diffuser,
    /// The launch key of the pose being written (loaded or diffused), into the sorter's memory.
    key_unit: LaunchKey,
    /// The load port's words as memory writes.
    loader: LoadDecoder,
    /// The launch key as a sorter word: `0x1FFFF - key`, so that the sorter's descending
    /// order is the keys' ascending one.
    key_word: Signal<Local, Bits<RATIO_BITS>>,
    /// The sample launched (or weighed) `idx`-th: the launch order's entry `idx`, read a clock
    /// after `idx` is set.
    slot: Signal<Local, Bits<SAMPLE_INDEX_BITS>>,
    /// The launch position whose sample is looked up (the sorter's rank outside `Load`).
    lookup: Signal<Local, Bits<SAMPLE_INDEX_BITS>>,
    /// Last clock's `lookup`: the slot in sample order (LAUNCH_ORDER 0, no key sort).
    plain_slot: DFF<Bits<SAMPLE_INDEX_BITS>>,
    ordered: Signal<Local, Bit>,
    // controller
    state: DFF<RunState>,
    seed_step: DFF<Bits<DOF_INDEX_BITS>>,
    it: DFF<Bits<ITERATION_BITS>>,
    bank: DFF<Bit>,
    idx: DFF<Bits<SAMPLE_COUNT_BITS>>,
    round_start: DFF<Bits<SAMPLE_COUNT_BITS>>,
    round_end: DFF<Bits<SAMPLE_COUNT_BITS>>,
    /// End of the round launched while the one before is weighed (`overlapped`).
    next_end: DFF<Bits<SAMPLE_COUNT_BITS>>,
    /// The launch under way is the next round's: the round before waits to be weighed.
    overlapped: DFF<Bit>,
    rank: DFF<Bits<SAMPLE_COUNT_BITS>>,
    push_valid: DFF<Bit>,
    sum: DFF<Bits<SUM_BITS>>,
    /// The run's best-so-far sample: its weight at `Record`'s weighing, its pose a clock later.
    best: BestPose,
    /// The diffusion sigmas: loaded at the start, annealed after each iteration.
    anneal: Annealer,
    /// The stall rule: cleared at the start, a verdict at each iteration's check.
    stall: StallWatch,
    trace_on: DFF<Bit>,
    t_valid: DFF<Bit>,
    t_last: DFF<Bit>,
    t_data: DFF<Bits<STREAM_BITS>>,
    done_flag: DFF<Bit>,
    converged: DFF<Bit>,
    stalled: DFF<Bit>,
    cycles: DFF<Bits<AXIL_DATA_BITS>>,
    /// M as run, registered: it derives from the SAMPLES register alone, and its clamps and
    /// the sorter's last index behind it made the 21-core build's longest path into the
    /// resampler's address (a start comes clocks after any register write). Held through a
    /// run, with the iteration limit, so that a write during a run cannot move the ends the
    /// controller waits for (the diffuser's children count would never equal a smaller M).
    m_eff: DFF<Bits<SAMPLE_COUNT_BITS>>,
    run_iterations: DFF<Bits<ITERATION_BITS>>,
    idx_next: Signal<Local, Bits<SAMPLE_COUNT_BITS>>,
    last_core: Signal<Local, Bit>,
    /// The round's union tree (`docs/accelerator.md`, "The round's union"): the root is the
    /// whole round's state as it was `union_levels` clocks ago.
    round_union: RoundUnion,
    /// `state == Render`, delayed as the tree delays the cores' state: the root's state was
    /// taken while rendering, after the round's last launch.
    render_seen: Vec<DFF<Bit>>,
    render_then: Signal<Local, Bit>,
    /// Every started core waits at its pass, with the union in the root: the passes start.
    pass_ready: Signal<Local, Bit>,
    /// The passes' start, one kept register per core.
    pass_go: Vec<KeptCopies<1>>,
    /// The weighed core's counts, registered, and the weight unit's start a clock after
    /// `WeighStart`, when they are in.
    counts: CountSelect,
    weigh_go: DFF<Bit>,
    /// `slot` a clock later, for the best-so-far comparison (the weight comes 20 clocks after
    /// the slot is read).
    slot_q: DFF<Bits<SAMPLE_INDEX_BITS>>,
    sum_next: Signal<Local, Bits<SUM_BITS>>,
    /// `tau M` (static operands; latency 2 is long past when read).
    tau_mul: MulWide<18, 12, 28>,
    trace_word: Signal<Local, Bits<STREAM_BITS>>,
    info: Constant<Bits<AXIL_DATA_BITS>>,
    capacity: Constant<Bits<AXIL_DATA_BITS>>,
    one3: Constant<Bits<DOF_INDEX_BITS>>,
    five3: Constant<Bits<DOF_INDEX_BITS>>,
    zero3: Constant<Bits<DOF_INDEX_BITS>>,
    one11: Constant<Bits<SAMPLE_COUNT_BITS>>,
    zero11: Constant<Bits<SAMPLE_COUNT_BITS>>,
    max_m: Constant<Bits<SAMPLE_COUNT_BITS>>,
    one16: Constant<Bits<ITERATION_BITS>>,
    zero16: Constant<Bits<ITERATION_BITS>>,
    all17: Constant<Bits<RATIO_BITS>>,
    zero27: Constant<Bits<SUM_BITS>>,
    one32: Constant<Bits<AXIL_DATA_BITS>>,
    zero32: Constant<Bits<AXIL_DATA_BITS>>,
    all32: Constant<Bits<AXIL_DATA_BITS>>,
}

impl Accelerator {
    pub fn new(cfg: &AcceleratorConfig) -> Self {
        cfg.validate().expect("accelerator configuration");
        let levels = union_levels(cfg.cores);
        Accelerator {
            clock: Default::default(),
            aresetn: Default::default(),
            reset_hold: ResetHold::new(cfg.cores),
            settling: Default::default(),
            busy_now: Default::default(),
            any_clearing: Default::default(),
            s_axil: Default::default(),
            s_axis: Default::default(),
            m_axis: Default::default(),
            busy: Default::default(),
            regs: Default::default(),
            cores: (0..cfg.cores)
                .map(|_| {
                    RasterCore::with_shared_vertices(
                        cfg.max_size,
                        cfg.max_vertices,
                        cfg.max_triangles,
                    )
                })
                .collect(),
            sel: defaults(cfg.cores),
            core_go: defaults(cfg.cores),
            start_go: Default::default(),
            trace_req: Default::default(),
            start_ok: Default::default(),
            annealing: Default::default(),
            obs: SyncRam::new(cfg.max_size * cfg.max_size),
            obs_copy: (0..cfg.cores.div_ceil(OBS_GROUP))
                .map(|_| Default::default())
                .collect(),
            vram_x: SyncRam::new(cfg.max_vertices),
            vram_y: SyncRam::new(cfg.max_vertices),
            vram_z: SyncRam::new(cfg.max_vertices),
            weigh: Default::default(),
            sorter: Default::default(),
            draw: Default::default(),
            resampler: Default::default(),
            diffuser: Default::default(),
            key_unit: LaunchKey::new(),
            loader: Default::default(),
            key_word: Default::default(),
            slot: Default::default(),
            lookup: Default::default(),
            plain_slot: Default::default(),
            ordered: Default::default(),
            state: Default::default(),
            seed_step: Default::default(),
            it: Default::default(),
            bank: Default::default(),
            idx: Default::default(),
            round_start: Default::default(),
            round_end: Default::default(),
            next_end: Default::default(),
            overlapped: Default::default(),
            rank: Default::default(),
            push_valid: Default::default(),
            sum: Default::default(),
            best: Default::default(),
            anneal: Default::default(),
            stall: Default::default(),
            trace_on: Default::default(),
            t_valid: Default::default(),
            t_last: Default::default(),
            t_data: Default::default(),
            done_flag: Default::default(),
            converged: Default::default(),
            stalled: Default::default(),
            cycles: Default::default(),
            m_eff: Default::default(),
            run_iterations: Default::default(),
            idx_next: Default::default(),
            last_core: Default::default(),
            round_union: RoundUnion::new(cfg.cores),
            render_seen: defaults(levels),
            render_then: Default::default(),
            pass_ready: Default::default(),
            pass_go: defaults(cfg.cores),
            counts: CountSelect::new(cfg.cores),
            weigh_go: Default::default(),
            slot_q: Default::default(),
            sum_next: Default::default(),
            tau_mul: Default::default(),
            trace_word: Default::default(),
            info: constant(u64::from(cfg.info())),
            capacity: constant(u64::from(cfg.capacity())),
            one3: constant(1),
            five3: constant(5),
            zero3: constant(0),
            one11: constant(1),
            zero11: constant(0),
            max_m: constant(MAX_SAMPLES as u64),
            one16: constant(1),
            zero16: constant(0),
            all17: constant(0x1FFFF),
            zero27: constant(0),
            one32: constant(1),
            zero32: constant(0),
            all32: constant(0xFFFF_FFFF),
        }
    }

    pub fn cores(&self) -> usize {
        self.cores.len()
    }
}

impl Logic for Accelerator {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self,
            clock,
            state,
            seed_step,
            it,
            bank,
            idx,
            round_start,
            round_end,
            next_end,
            overlapped,
            rank,
            push_valid,
            sum,
            plain_slot,
            trace_on,
            t_valid,
            t_last,
            t_data,
            done_flag,
            converged,
            stalled,
            cycles,
            m_eff,
            run_iterations,
            start_go,
            trace_req,
            annealing,
            weigh_go,
            slot_q
        );
        clock!(
            self,
            clock,
            regs,
            obs,
            vram_x,
            vram_y,
            vram_z,
            weigh,
            sorter,
            draw,
            resampler,
            diffuser,
            key_unit,
            loader,
            best,
            counts,
            round_union,
            tau_mul,
            anneal,
            stall,
            reset_hold
        );
        for i in 0..self.cores.len() {
            self.cores[i].clock.next = self.clock.val();
            self.core_go[i].clock.next = self.clock.val();
            self.sel[i].clock.next = self.clock.val();
            self.sel[i].d.next = self.sel[i].q.val();
            self.core_go[i].d.next = (self.state.q.val() == RunState::Fetch)
                & self.sel[i].q.val()
                & !self.reset_hold.unit_reset.val();
            self.pass_go[i].clock.next = self.clock.val();
        }
        for g in 0..self.obs_copy.len() {
            self.obs_copy[g].clock.next = self.clock.val();
        }
        for l in 0..self.render_seen.len() {
            self.render_seen[l].clock.next = self.clock.val();
        }
        // reset and abort: the hold starts the clock after the request, every unit's reset the
        // clock after that
        self.reset_hold.aresetn.next = self.aresetn.val();
        self.reset_hold.abort_req.next = self.regs.abort.val();
        self.regs.reset.next = self.reset_hold.in_reset.val();
        self.regs.aresetn.next = self.aresetn.val();
        self.weigh.reset.next = self.reset_hold.sampling_reset.val().get_bit(0);
        self.sorter.reset.next = self.reset_hold.sampling_reset.val().get_bit(1);
        self.resampler.reset.next = self.reset_hold.sampling_reset.val().get_bit(2);
        self.any_clearing.next = false;
        for i in 0..self.cores.len() {
            self.cores[i].reset.next = self.reset_hold.core_reset[i].val();
            if self.cores[i].clearing.val() {
                self.any_clearing.next = true;
            }
        }
        self.settling.next = self.reset_hold.holding.val()
            | self.reset_hold.unit_reset.val()
            | self.any_clearing.val()
            | self.t_valid.q.val();
        // host registers (they keep their channels idle in reset)
        AxiLiteSlave::link(&mut self.s_axil, &mut self.regs.axil);
        self.busy_now.next =
            (self.state.q.val() != RunState::Idle) | self.settling.val() | self.start_go.q.val();
        self.regs.busy.next = self.busy_now.val();
        self.busy.next = self.busy_now.val();
        self.start_ok.next = self.regs.start.val()
            & !self.settling.val()
            & (self.state.q.val() == RunState::Idle)
            & !self.start_go.q.val();
        self.start_go.d.next = self.start_ok.val();
        self.annealing.d.next = self.state.q.val() == RunState::Anneal;
        // the run's results clear at once, so that a host polling DONE never sees the last run's
        // (a start while busy changes nothing, not even the next run's trace request)
        if self.start_ok.val() {
            self.done_flag.d.next = false;
            self.converged.d.next = false;
            self.stalled.d.next = false;
            self.trace_req.d.next = self.regs.trace.val();
        }
        self.regs.done.next = self.done_flag.q.val();
        self.regs.converged.next = self.converged.q.val();
        self.regs.stalled.next = self.stalled.q.val();
        self.regs.info.next = self.info.val();
        self.regs.capacity.next = self.capacity.val();
        self.regs.iterations.next = self.it.q.val();
        self.regs.cycles.next = self.cycles.q.val();
        self.regs.best_tx.next = self.best.best_tx.val();
        self.regs.best_ty.next = self.best.best_ty.val();
        self.regs.best_tz.next = self.best.best_tz.val();
        self.regs.best_roll.next = self.best.best_roll.val();
        self.regs.best_pitch.next = self.best.best_pitch.val();
        self.regs.best_yaw.next = self.best.best_yaw.val();
        self.regs.best_weight.next = self.best.best_weight.val();
        // the annealer: the sigmas load from registered flags, not from a decode of the state: at
        // the start, and the clock after `Anneal` (the diffuser reads them only when drawing)
        self.anneal.sigma0[0].next = bit_cast::<18, 17>(self.regs.sigma0_x.val());
        self.anneal.sigma0[1].next = bit_cast::<18, 17>(self.regs.sigma0_y.val());
        self.anneal.sigma0[2].next = bit_cast::<18, 17>(self.regs.sigma0_z.val());
        self.anneal.sigma0[3].next = bit_cast::<18, 17>(self.regs.sigma0_roll.val());
        self.anneal.sigma0[4].next = bit_cast::<18, 17>(self.regs.sigma0_pitch.val());
        self.anneal.sigma0[5].next = bit_cast::<18, 17>(self.regs.sigma0_yaw.val());
        self.anneal.sigma_min[0].next = bit_cast::<18, 17>(self.regs.sigma_min_x.val());
        self.anneal.sigma_min[1].next = bit_cast::<18, 17>(self.regs.sigma_min_y.val());
        self.anneal.sigma_min[2].next = bit_cast::<18, 17>(self.regs.sigma_min_z.val());
        self.anneal.sigma_min[3].next = bit_cast::<18, 17>(self.regs.sigma_min_roll.val());
        self.anneal.sigma_min[4].next = bit_cast::<18, 17>(self.regs.sigma_min_pitch.val());
        self.anneal.sigma_min[5].next = bit_cast::<18, 17>(self.regs.sigma_min_yaw.val());
        self.anneal.decay.next = self.regs.decay.val();
        self.anneal.load.next = self.start_go.q.val();
        self.anneal.step.next = self.annealing.q.val();
        // the stall watch: cleared with the annealer's load, a check in the iteration's `Check`
        // (thousands of clocks after the start and after the check before)
        self.stall.start.next = self.start_go.q.val();
        self.stall.check.next = self.state.q.val() == RunState::Check;
        self.stall.best.next = self.best.best_weight.val();
        self.stall.patience.next = self.regs.patience.val();
        self.stall.min_gain.next = self.regs.min_gain.val();
        // M and the iteration limit as run, taken while idle: 0 samples count as 1, more than
        // the capacity as the capacity
        self.m_eff.d.next = self.m_eff.q.val();
        self.run_iterations.d.next = self.run_iterations.q.val();
        if self.state.q.val() == RunState::Idle {
            self.run_iterations.d.next = self.regs.max_iterations.val();
            self.m_eff.d.next = self.regs.samples.val();
            if self.regs.samples.val() == self.zero11.val() {
                self.m_eff.d.next = self.one11.val();
            }
            if self.regs.samples.val() > self.max_m.val() {
                self.m_eff.d.next = self.max_m.val();
            }
        }
        // round bookkeeping
        self.idx_next.next = self.idx.q.val() + self.one11.val();
        // the last core's select (the loop's last assignment wins)
        for i in 0..self.cores.len() {
            self.last_core.next = self.sel[i].q.val();
        }
        // the round's union tree: the cores' states in, the root a whole round's state `levels`
        // clocks on
        for i in 0..self.cores.len() {
            self.round_union.busy[i].next = self.cores[i].busy.val();
            self.round_union.waits[i].next = self.cores[i].pass_wait.val();
            self.round_union.i_lo[i].next = self.cores[i].bb_i_lo.val();
            self.round_union.i_hi[i].next = self.cores[i].bb_i_hi.val();
            self.round_union.j_lo[i].next = self.cores[i].bb_j_lo.val();
            self.round_union.j_hi[i].next = self.cores[i].bb_j_hi.val();
        }
        // the root's state was taken while rendering (no launch since, so every core of the
        // round was busy in it) and every busy core waited: they wait still, their boxes final
        self.render_seen[0].d.next = self.state.q.val() == RunState::Render;
        for l in 1..self.render_seen.len() {
            self.render_seen[l].d.next = self.render_seen[l - 1].q.val();
        }
        for l in 0..self.render_seen.len() {
            self.render_then.next = self.render_seen[l].q.val();
        }
        self.pass_ready.next = (self.state.q.val() == RunState::Render)
            & self.render_then.val()
            & self.round_union.root_ready.val();
        // the weighed core's counts (registered; the weight unit starts a clock later)
        self.weigh_go.d.next = self.state.q.val() == RunState::WeighStart;
        for i in 0..self.cores.len() {
            self.counts.sel[i].next = self.sel[i].q.val();
            self.counts.rendered[i].next = self.cores[i].rendered.val();
            self.counts.inliers[i].next = self.cores[i].inliers.val();
            self.counts.edges[i].next = self.cores[i].edges.val();
            self.counts.edge_inliers[i].next = self.cores[i].edge_inliers.val();
        }
        // load stream (blocks/load_decoder/): ready only while not busy: not in a reset's or an
        // abort's hold (the first clock of which the unit reset does not show yet), nor while the
        // depth buffers clear
        self.s_axis.tready.next = !self.busy_now.val() & self.reset_hold.axi_live.val();
        self.loader.take.next = self.s_axis.tvalid.val() & self.s_axis.tready.val();
        self.loader.word.next = self.s_axis.tdata.val();
        self.loader.reset.next = self.reset_hold.unit_reset.val();
        // the shared vertex memory: written by the load stream, read at the first core's vertex
        // pass address, its words passed on from core to core
        self.vram_x.write_enable.next = self.loader.vertex_we.val();
        self.vram_x.write_address.next = self.loader.entry.val().get_bits::<12>(0);
        self.vram_x.write_data.next = self.loader.lane[0].val().get_bits::<20>(0);
        self.vram_x.read_address.next = self.cores[0].v_read.val();
        self.vram_y.write_enable.next = self.loader.vertex_we.val();
        self.vram_y.write_address.next = self.loader.entry.val().get_bits::<12>(0);
        self.vram_y.write_data.next = self.loader.lane[1].val().get_bits::<20>(0);
        self.vram_y.read_address.next = self.cores[0].v_read.val();
        self.vram_z.write_enable.next = self.loader.vertex_we.val();
        self.vram_z.write_address.next = self.loader.entry.val().get_bits::<12>(0);
        self.vram_z.write_data.next = self.loader.lane[2].val().get_bits::<20>(0);
        self.vram_z.read_address.next = self.cores[0].v_read.val();
        self.cores[0].vin_x.next = self.vram_x.read_data.val();
        self.cores[0].vin_y.next = self.vram_y.read_data.val();
        self.cores[0].vin_z.next = self.vram_z.read_data.val();
        for i in 1..self.cores.len() {
            self.cores[i].vin_x.next = self.cores[i - 1].vout_x.val();
            self.cores[i].vin_y.next = self.cores[i - 1].vout_y.val();
            self.cores[i].vin_z.next = self.cores[i - 1].vout_z.val();
        }
        for i in 0..self.cores.len() {
            // the cores' own vertex memories are one unused word each
            self.cores[i].v_we.next = false;
            self.cores[i].v_addr.next = self.loader.entry.val().get_bits::<12>(0);
            self.cores[i].v_x.next = self.loader.lane[0].val().get_bits::<20>(0);
            self.cores[i].v_y.next = self.loader.lane[1].val().get_bits::<20>(0);
            self.cores[i].v_z.next = self.loader.lane[2].val().get_bits::<20>(0);
            self.cores[i].t_we.next = self.loader.triangle_we.val();
            self.cores[i].t_addr.next = self.loader.entry.val().get_bits::<12>(0);
            self.cores[i].t_a.next = self.loader.lane[0].val().get_bits::<12>(0);
            self.cores[i].t_b.next = self.loader.lane[1].val().get_bits::<12>(0);
            self.cores[i].t_c.next = self.loader.lane[2].val().get_bits::<12>(0);
            self.cores[i].vertices.next = self.regs.vertices.val();
            self.cores[i].triangles.next = self.regs.triangles.val();
            self.cores[i].fx.next = self.regs.fx.val();
            self.cores[i].fy.next = self.regs.fy.val();
            self.cores[i].cx.next = self.regs.cx.val();
            self.cores[i].cy.next = self.regs.cy.val();
            self.cores[i].u0.next = self.regs.u0.val();
            self.cores[i].v0.next = self.regs.v0.val();
            self.cores[i].size.next = self.regs.size.val();
            self.cores[i].cull.next = self.regs.cull.val().any();
            self.cores[i].epsilon.next = self.regs.epsilon.val().get_bits::<DEPTH_BITS>(0);
            self.cores[i].depth_step.next = self.regs.depth_step.val();
            // EPSILON bit 16 (`regmap::EPSILON_OCCLUSION_BIT`): the likelihood rule
            self.cores[i].occlusion.next = self.regs.epsilon.val().get_bit(16);
            // the pose is broadcast; only the selected core starts (cores latch it at start)
            self.cores[i].tx.next = self.diffuser.r_tx.val();
            self.cores[i].ty.next = self.diffuser.r_ty.val();
            self.cores[i].tz.next = self.diffuser.r_tz.val();
            self.cores[i].roll.next = self.diffuser.r_roll.val();
            self.cores[i].pitch.next = self.diffuser.r_pitch.val();
            self.cores[i].yaw.next = self.diffuser.r_yaw.val();
            self.cores[i].start.next = self.core_go[i].q.val();
            // the depth distributor: one window read port, every core reads the same pixel,
            // through its group's copy of the word (`i / 4`: OBS_GROUP)
            self.cores[i].obs_depth.next = self.obs_copy[i / 4].q.val().get_bits::<16>(0);
            self.cores[i].obs_edge.next = self.obs_copy[i / 4].q.val().get_bit(16);
            // the passes start together over the round's union (still the root's a clock on)
            self.pass_go[i].d.next = self.pass_ready.val();
            self.cores[i].pass_go.next = self.pass_go[i].q.val().any();
            self.cores[i].pass_i_lo.next = self.round_union.root_i_lo.val();
            self.cores[i].pass_i_hi.next = self.round_union.root_i_hi.val();
            self.cores[i].pass_j_lo.next = self.round_union.root_j_lo.val();
            self.cores[i].pass_j_hi.next = self.round_union.root_j_hi.val();
        }
        for g in 0..self.obs_copy.len() {
            self.obs_copy[g].d.next = self.obs.read_data.val();
        }
        self.obs.write_enable.next = self.loader.window_we.val();
        self.obs.write_address.next = self.loader.entry.val().get_bits::<16>(0);
        self.obs.write_data.next = self.loader.lane[0].val().get_bits::<17>(0);
        self.obs.read_address.next = self.cores[0].obs_addr.val();
        // sample buffer: start poses into bank 0; reads at {bank, idx}
        self.diffuser.pose_we.next = self.loader.pose_we.val();
        // bit 10 (the bank) is 0: the gate above passes entries 0..1023 only
        self.diffuser.pose_waddr.next = self.loader.entry.val().get_bits::<11>(0);
        self.diffuser.w_tx.next = self.loader.lane[0].val();
        self.diffuser.w_ty.next = self.loader.lane[1].val();
        self.diffuser.w_tz.next = self.loader.lane[2].val();
        self.diffuser.w_roll.next = self.loader.lane16[0].val();
        self.diffuser.w_pitch.next = self.loader.lane16[1].val();
        self.diffuser.w_yaw.next = self.loader.lane16[2].val();
        // the launch order (the sorted keys) maps the launch position idx to the sample
        self.ordered.next = self.regs.launch_order.val().any();
        self.slot.next = self.plain_slot.q.val();
        if self.ordered.val() {
            self.slot.next = self.sorter.index.val();
        }
        self.diffuser.pose_raddr.next =
            bit_cast::<11, 10>(self.slot.val()).replace_bit(10, self.bank.q.val());
        // weight unit and sorter memory
        self.weigh.start.next = self.weigh_go.q.val();
        self.weigh.rendered.next = self.counts.picked_rendered.val();
        self.weigh.inliers.next = self.counts.picked_inliers.val();
        self.weigh.edges.next = self.counts.picked_edges.val();
        self.weigh.edge_inliers.next = self.counts.picked_edge_inliers.val();
        self.slot_q.d.next = self.slot.val();
        self.weigh.score.next = self.regs.score.val();
        self.weigh.alpha_box.next = self.regs.alpha_box.val();
        self.weigh.alpha_raw.next = self.regs.alpha_raw.val();
        self.weigh.alpha_edge.next = self.regs.alpha_edge.val();
        self.sorter.samples.next = self.m_eff.q.val();
        // the sorter's memory: the weights as they are weighed, the launch keys of the start poses
        // as they are loaded and of the children as they are written (never at the same time)
        // (a key is written a clock after its pose: a child's after the diffuser's last write
        // still lands before DrawWait ends, a start pose's while the accelerator is idle)
        self.key_unit.we.next = self.diffuser.child_we.val();
        self.key_unit.addr.next = self.diffuser.child_slot.val();
        self.key_unit.tx.next = self.diffuser.child_tx.val();
        self.key_unit.ty.next = self.diffuser.child_ty.val();
        if self.loader.pose_we.val() {
            self.key_unit.we.next = true;
            self.key_unit.addr.next = self.loader.entry.val().get_bits::<10>(0);
            self.key_unit.tx.next = self.loader.lane[0].val();
            self.key_unit.ty.next = self.loader.lane[1].val();
        }
        self.key_word.next = bit_cast::<17, 16>(self.key_unit.key.val()) ^ self.all17.val();
        self.sorter.w_we.next = (self.state.q.val() == RunState::WeighWait) & self.weigh.done.val();
        self.sorter.w_addr.next = self.slot.val();
        self.sorter.w_data.next = self.weigh.weight.val();
        if self.key_unit.key_we.val() {
            self.sorter.w_we.next = true;
            self.sorter.w_addr.next = self.key_unit.key_addr.val();
            self.sorter.w_data.next = self.key_word.val();
        }
        self.sorter.start.next = (self.state.q.val() == RunState::Sort)
            | ((self.state.q.val() == RunState::Order) & self.ordered.val());
        // ranks: the weights' order while the resampler loads, else the launch order: entry idx,
        // or the next one during a launch, so that the next launch's pose is read at its Fetch
        // (launches stay two clocks apart, as the shared vertex words need)
        self.lookup.next = self.idx.q.val().get_bits::<10>(0);
        if self.state.q.val() == RunState::Launch {
            self.lookup.next = self.idx_next.val().get_bits::<10>(0);
        }
        if self.state.q.val() == RunState::Pass {
            // the next round's first launch (when the pass ends and that round follows)
            self.lookup.next = self.round_end.q.val().get_bits::<10>(0);
        }
        self.plain_slot.d.next = self.lookup.val();
        self.sorter.rank.next = self.lookup.val();
        if self.state.q.val() == RunState::Load {
            self.sorter.rank.next = self.rank.q.val().get_bits::<10>(0);
        }
        self.sum_next.next = self.sum.q.val() + bit_cast::<27, 17>(self.weigh.weight.val());
        self.tau_mul.a.next = bit_cast::<18, 17>(self.regs.tau.val());
        self.tau_mul.b.next = bit_cast::<12, 11>(self.m_eff.q.val());
        // resampler and diffuser
        self.resampler.samples.next = self.m_eff.q.val();
        self.resampler.clear.next = self.state.q.val() == RunState::SortWait;
        // sorted entries -> draw weights -> the resampler's CDF
        self.draw.sharpness.next = self.regs.sharpness.val();
        self.draw.clear.next = self.state.q.val() == RunState::SortWait;
        self.draw.push.next = self.push_valid.q.val();
        self.draw.push_index.next = self.sorter.index.val();
        self.draw.push_weight.next = self.sorter.weight.val();
        self.resampler.push.next = self.draw.out_valid.val();
        self.resampler.push_index.next = self.draw.out_index.val();
        self.resampler.push_weight.next = self.draw.out_weight.val();
        self.resampler.seed_load.next =
            (self.state.q.val() == RunState::Seed) & (self.seed_step.q.val() == self.zero3.val());
        self.resampler.seed.next = self.regs.seed_resample.val();
        self.resampler.start.next = self.state.q.val() == RunState::Draw;
        self.diffuser.seed_load.next = self.state.q.val() == RunState::Seed;
        self.diffuser.seed_dof.next = self.seed_step.q.val();
        self.diffuser.seed.next = self.regs.seed_x.val();
        if self.seed_step.q.val() == self.one3.val() {
            self.diffuser.seed.next = self.regs.seed_y.val();
        }
        if self.seed_step.q.val() == self.one3.val() + self.one3.val() {
            self.diffuser.seed.next = self.regs.seed_z.val();
        }
        if self.seed_step.q.val() == self.five3.val() - self.one3.val() - self.one3.val() {
            self.diffuser.seed.next = self.regs.seed_roll.val();
        }
        if self.seed_step.q.val() == self.five3.val() - self.one3.val() {
            self.diffuser.seed.next = self.regs.seed_pitch.val();
        }
        if self.seed_step.q.val() == self.five3.val() {
            self.diffuser.seed.next = self.regs.seed_yaw.val();
        }
        self.diffuser.sigma_x.next = self.anneal.sigma[0].val();
        self.diffuser.sigma_y.next = self.anneal.sigma[1].val();
        self.diffuser.sigma_z.next = self.anneal.sigma[2].val();
        self.diffuser.sigma_roll.next = self.anneal.sigma[3].val();
        self.diffuser.sigma_pitch.next = self.anneal.sigma[4].val();
        self.diffuser.sigma_yaw.next = self.anneal.sigma[5].val();
        self.diffuser.bank.next = self.bank.q.val();
        self.diffuser.start.next = self.state.q.val() == RunState::Draw;
        self.diffuser.parent_valid.next = self.resampler.parent_valid.val();
        self.diffuser.parent.next = self.resampler.parent.val();
        // the best pose: cleared at the start, a weight at each weighing, the pose copied the
        // clock after, in `Record` (the sample's pose is on the buffer's read port), ties ended
        // by `Anneal`
        self.best.reset.next = self.reset_hold.unit_reset.val();
        self.best.clear.next = (self.state.q.val() == RunState::Idle) & self.start_go.q.val();
        self.best.next_iteration.next = self.state.q.val() == RunState::Anneal;
        self.best.weighed.next =
            (self.state.q.val() == RunState::WeighWait) & self.weigh.done.val();
        self.best.weight.next = self.weigh.weight.val();
        self.best.slot.next = self.slot_q.q.val();
        self.best.tx.next = self.diffuser.r_tx.val();
        self.best.ty.next = self.diffuser.r_ty.val();
        self.best.tz.next = self.diffuser.r_tz.val();
        self.best.roll.next = self.diffuser.r_roll.val();
        self.best.pitch.next = self.diffuser.r_pitch.val();
        self.best.yaw.next = self.diffuser.r_yaw.val();
        // trace word of the sample being weighed (its pose is on the buffer's read port)
        self.trace_word.next = bit_cast::<256, 25>(self.diffuser.r_tx.val())
            | (bit_cast::<256, 25>(self.diffuser.r_ty.val()) << 32)
            | (bit_cast::<256, 25>(self.diffuser.r_tz.val()) << 64)
            | (bit_cast::<256, 16>(self.diffuser.r_roll.val()) << 96)
            | (bit_cast::<256, 16>(self.diffuser.r_pitch.val()) << 128)
            | (bit_cast::<256, 16>(self.diffuser.r_yaw.val()) << 160)
            | (bit_cast::<256, 17>(self.weigh.weight.val()) << 192)
            | (bit_cast::<256, 10>(self.slot.val()) << 224)
            | (bit_cast::<256, 16>(self.it.q.val()) << 240);
        self.m_axis.tdata.next = self.t_data.q.val();
        self.m_axis.tvalid.next = self.t_valid.q.val() & self.reset_hold.axi_live.val();
        self.m_axis.tlast.next = self.t_last.q.val();
        // run clock count (saturating)
        if (self.state.q.val() != RunState::Idle) & (self.cycles.q.val() != self.all32.val()) {
            self.cycles.d.next = self.cycles.q.val() + self.one32.val();
        }
        self.push_valid.d.next = false;
        match self.state.q.val() {
            RunState::Idle => {
                // a trace word an abort left offered
                if self.m_axis.tready.val() {
                    self.t_valid.d.next = false;
                }
                if self.start_go.q.val() {
                    self.trace_on.d.next = self.trace_req.q.val();
                    self.cycles.d.next = self.zero32.val();
                    self.seed_step.d.next = self.zero3.val();
                    self.it.d.next = self.zero16.val();
                    self.bank.d.next = false;
                    self.overlapped.d.next = false;
                    self.state.d.next = RunState::Seed;
                }
            }
            RunState::Seed => {
                self.seed_step.d.next = self.seed_step.q.val() + self.one3.val();
                if self.seed_step.q.val() == self.five3.val() {
                    self.idx.d.next = self.zero11.val();
                    self.round_start.d.next = self.zero11.val();
                    self.sum.d.next = self.zero27.val();
                    self.sel[0].d.next = true;
                    self.state.d.next = RunState::Order;
                }
            }
            RunState::Order => {
                // in sample order there is nothing to sort
                if self.ordered.val() {
                    self.state.d.next = RunState::OrderWait;
                } else {
                    self.state.d.next = RunState::Lookup;
                }
            }
            RunState::OrderWait => {
                if self.sorter.done.val() {
                    self.state.d.next = RunState::Lookup;
                }
            }
            RunState::Lookup => {
                self.state.d.next = RunState::Fetch;
            }
            RunState::Fetch => {
                self.state.d.next = RunState::Launch;
            }
            RunState::Launch => {
                self.idx.d.next = self.idx_next.val();
                if self.last_core.val() | (self.idx_next.val() == self.m_eff.q.val()) {
                    if self.overlapped.q.val() {
                        // the next round renders: now weigh the one before
                        self.overlapped.d.next = false;
                        self.next_end.d.next = self.idx_next.val();
                        self.idx.d.next = self.round_start.q.val();
                        for i in 0..self.cores.len() {
                            self.sel[i].d.next = false;
                        }
                        self.sel[0].d.next = true;
                        self.state.d.next = RunState::WeighStart;
                    } else {
                        self.round_end.d.next = self.idx_next.val();
                        self.state.d.next = RunState::Render;
                    }
                } else {
                    self.sel[0].d.next = false;
                    for i in 1..self.cores.len() {
                        self.sel[i].d.next = self.sel[i - 1].q.val();
                    }
                    self.state.d.next = RunState::Fetch;
                }
            }
            RunState::Render => {
                if self.pass_ready.val() {
                    self.state.d.next = RunState::Pass;
                }
            }
            RunState::Pass => {
                // (the root is `levels` clocks late; every core of the round was busy since its
                // launch, so an idle root means every pass is done)
                if !self.round_union.root_busy.val() {
                    for i in 0..self.cores.len() {
                        self.sel[i].d.next = false;
                    }
                    self.sel[0].d.next = true;
                    if self.round_end.q.val() == self.m_eff.q.val() {
                        // the iteration's last round: weigh it
                        self.idx.d.next = self.round_start.q.val();
                        self.state.d.next = RunState::WeighStart;
                    } else {
                        // launch the next round first, so that it renders while this one is
                        // weighed (the cores hold their counts until their next pass)
                        self.idx.d.next = self.round_end.q.val();
                        self.overlapped.d.next = true;
                        self.state.d.next = RunState::Fetch;
                    }
                }
            }
            RunState::WeighStart => {
                self.state.d.next = RunState::WeighWait;
            }
            RunState::WeighWait => {
                if self.weigh.done.val() {
                    self.sum.d.next = self.sum_next.val();
                    self.state.d.next = RunState::Record;
                }
            }
            RunState::Record => {
                // the trace word a clock after the weight: the sample's pose, slot and weight
                // are still there
                self.t_data.d.next = self.trace_word.val();
                self.t_last.d.next = self.idx_next.val() == self.m_eff.q.val();
                self.t_valid.d.next = self.trace_on.q.val();
                self.state.d.next = RunState::Trace;
            }
            RunState::Trace => {
                if !self.t_valid.q.val() | self.m_axis.tready.val() {
                    self.t_valid.d.next = false;
                    self.idx.d.next = self.idx_next.val();
                    self.sel[0].d.next = false;
                    for i in 1..self.cores.len() {
                        self.sel[i].d.next = self.sel[i - 1].q.val();
                    }
                    if self.idx_next.val() == self.round_end.q.val() {
                        for i in 0..self.cores.len() {
                            self.sel[i].d.next = false;
                        }
                        self.sel[0].d.next = true;
                        if self.round_end.q.val() == self.m_eff.q.val() {
                            self.state.d.next = RunState::Check;
                        } else {
                            // the next round was launched before this one was weighed
                            self.round_start.d.next = self.round_end.q.val();
                            self.round_end.d.next = self.next_end.q.val();
                            self.state.d.next = RunState::Render;
                        }
                    } else {
                        self.state.d.next = RunState::WeighStart;
                    }
                }
            }
            RunState::Check => {
                self.it.d.next = self.it.q.val() + self.one16.val();
                if bit_cast::<28, 27>(self.sum.q.val()) >= self.tau_mul.p.val() {
                    self.converged.d.next = true;
                    self.done_flag.d.next = true;
                    self.state.d.next = RunState::Idle;
                } else if self.stall.stalls.val() {
                    self.stalled.d.next = true;
                    self.done_flag.d.next = true;
                    self.state.d.next = RunState::Idle;
                } else if (self.it.q.val() + self.one16.val()) >= self.run_iterations.q.val() {
                    self.done_flag.d.next = true;
                    self.state.d.next = RunState::Idle;
                } else {
                    self.state.d.next = RunState::Sort;
                }
            }
            RunState::Sort => {
                self.state.d.next = RunState::SortWait;
            }
            RunState::SortWait => {
                self.rank.d.next = self.zero11.val();
                if self.sorter.done.val() {
                    self.state.d.next = RunState::Load;
                }
            }
            RunState::Load => {
                if self.rank.q.val() < self.m_eff.q.val() {
                    self.rank.d.next = self.rank.q.val() + self.one11.val();
                    self.push_valid.d.next = true;
                } else if !self.push_valid.q.val() & !self.draw.busy.val() {
                    self.state.d.next = RunState::Draw;
                }
            }
            RunState::Draw => {
                self.state.d.next = RunState::DrawWait;
            }
            RunState::DrawWait => {
                if !self.resampler.busy.val()
                    & !self.diffuser.busy.val()
                    & (self.diffuser.written.val() == self.m_eff.q.val())
                {
                    self.state.d.next = RunState::Anneal;
                }
            }
            RunState::Anneal => {
                self.bank.d.next = !self.bank.q.val();
                self.idx.d.next = self.zero11.val();
                self.round_start.d.next = self.zero11.val();
                self.sum.d.next = self.zero27.val();
                self.state.d.next = RunState::Order;
            }
        }
        // a reset or an abort: every unit idle. An abort leaves a trace word already offered on
        // the port until it is taken (AXI4-Stream); `aresetn` withdraws it.
        if self.reset_hold.unit_reset.val() {
            self.state.d.next = RunState::Idle;
            self.push_valid.d.next = false;
            self.done_flag.d.next = false;
            self.converged.d.next = false;
            for i in 0..self.cores.len() {
                self.sel[i].d.next = false;
            }
        }
        if self.reset_hold.in_reset.val() {
            self.t_valid.d.next = false;
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::blocks::reset_hold::RESET_HOLD_CLOCKS;
    use crate::blocks::{diffuser, draw_weight, gaussian_rng, triangle_setup, vertex_unit};
    use crate::raster_core;

    /// The hold outlasts every pipeline that has no reset of its own, even all of them in one
    /// chain: the vertex unit, the triangle fetch (3 clocks) and setup, the traversal's fragments
    /// to the z-buffer (divider, address register, read-modify-write), the draw-weight unit, the
    /// Gaussian streams and the diffuser. Nothing started before a reset lands after it.
    #[test]
    fn the_reset_hold_outlasts_the_pipelines() {
        let chain = vertex_unit::LATENCY as u64
            + 3
            + triangle_setup::LATENCY as u64
            + raster_core::DRAIN_CLOCKS
            + u64::from(draw_weight::LATENCY)
            + gaussian_rng::LATENCY as u64
            + diffuser::LATENCY as u64;
        assert!(chain < RESET_HOLD_CLOCKS, "{chain} clocks of pipeline");
    }
}
