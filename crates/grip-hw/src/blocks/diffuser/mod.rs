//! Gaussian diffusion into the ping-pong sample buffer, exactly `grip_model::sampling::diffuse_q`
//! with the six per-DoF streams of `grip_model::rng::HwRng` (one deviate per DoF per sample).
//!
//! The sample buffer holds two banks of [`CAPACITY`] poses (one RAM per DoF, bank in the top
//! address bit). Each clock with `parent_valid` steps the six Gaussian streams (whose deviates
//! come [`GAUSS_LATENCY`] clocks later, off their own DSPs), reads the parent's pose from bank
//! `bank` two clocks later, so that pose and deviate meet, and [`LATENCY`] clocks after the parent
//! writes the diffused pose to the next slot of the other bank (slots count from 0 after
//! `start`). Per DoF: `n = (g sigma) >> 16` (a DSP48E2:
//! the 20-bit deviate on the 27-bit port, the 17-bit sigma on the 18-bit port, `n` exact in 20
//! bits since |g| < 3.47 and sigma < 2^17); translations `clamp(t + n, -L, L)` with L = 60 m, angles
//! `a + n mod 2^16`. One sample per clock: M samples take M + [`LATENCY`] clocks.
//!
//! A host port writes poses (`pose_we`, ignored while diffusion writes) and reads them back one
//! clock after `pose_raddr` (while no parent read, two clocks after its `parent_valid`, claims
//! the read port; the accelerator reads only while the diffuser is not `busy`).

pub mod cosim;

use crate::blocks::gaussian_rng::{GaussianRng, GAUSS_BITS, LATENCY as GAUSS_LATENCY};
use crate::prim::dsp_mul::{DspMul27x18, A_BITS as DSP_A_BITS, B_BITS as DSP_B_BITS};
use crate::prim::sync_ram::SyncRam;
use grip_model::fixed::{
    ANGLE_BITS, RNG_STATE_BITS, SAMPLE_COUNT_BITS, SAMPLE_INDEX_BITS, SIGMA_BITS, TRANSLATION_BITS,
};
use grip_model::rng::DOF;
use rust_hdl::prelude::*;

/// Poses per bank.
pub const CAPACITY: usize = grip_model::fixed::HW_MAX_SAMPLES;
/// Clocks from a parent on `parent_valid` to its child's write into the other bank.
pub const LATENCY: usize = 6;
// the parent read and the write stage test bits 1 and 5 of the valid pipeline by literals
const _: () = assert!(LATENCY == 6 && GAUSS_LATENCY == 3);
/// Translation limit, 60 m in 1/256 mm.
pub const T_LIMIT: u64 = 15_360_000;
/// Width of translations in the buffer (two's complement; |t| <= 60 m needs 25 bits).
pub const T_BITS: usize = TRANSLATION_BITS;
/// A DoF's noise `(g sigma) >> 16`, two's complement.
pub const NOISE_BITS: usize = 20;
/// A pose's address in the two banks: the bank, then the sample index.
pub const POSE_ADDR_BITS: usize = SAMPLE_INDEX_BITS + 1;
/// A DoF's number, 0..6 (x, y, z, roll, pitch, yaw).
pub const DOF_INDEX_BITS: usize = 3;
const _: () = assert!(DOF <= 1 << DOF_INDEX_BITS);
/// A translation plus its noise before the clamp, two's complement (|t| < 2^24, |n| <= 2^19).
const NOISY_T_BITS: usize = T_BITS + 1;

/// One DoF's noise: the DSP product `g sigma` and the deviate's sign extension.
#[derive(LogicBlock)]
pub struct NoiseLane {
    pub clock: Signal<In, Clock>,
    /// Gaussian deviate, Q.16 20-bit two's complement.
    pub gauss: Signal<In, Bits<GAUSS_BITS>>,
    /// Sigma of the DoF, unsigned.
    pub sigma: Signal<In, Bits<SIGMA_BITS>>,
    /// `(g sigma) >> 16` of the operands of two clocks earlier, 20-bit two's complement.
    pub noise: Signal<Out, Bits<NOISE_BITS>>,
    mul: DspMul27x18,
    fill: Constant<Bits<DSP_A_BITS>>,
}

impl Default for NoiseLane {
    fn default() -> Self {
        NoiseLane {
            clock: Default::default(),
            gauss: Default::default(),
            sigma: Default::default(),
            noise: Default::default(),
            mul: Default::default(),
            fill: Constant::new(
                (((1u64 << DSP_A_BITS) - 1) ^ ((1u64 << GAUSS_BITS) - 1)).to_bits(),
            ),
        }
    }
}

impl Logic for NoiseLane {
    #[hdl_gen]
    fn update(&mut self) {
        self.mul.clock.next = self.clock.val();
        if self.gauss.val().get_bit(19) {
            self.mul.a.next =
                bit_cast::<DSP_A_BITS, GAUSS_BITS>(self.gauss.val()) | self.fill.val();
        } else {
            self.mul.a.next = bit_cast::<DSP_A_BITS, GAUSS_BITS>(self.gauss.val());
        }
        self.mul.b.next = bit_cast::<DSP_B_BITS, SIGMA_BITS>(self.sigma.val());
        // an arithmetic shift by 16 of a two's-complement word is a bit selection
        self.noise.next = self.mul.p.val().get_bits::<NOISE_BITS>(16);
    }
}

/// A translation plus its noise, saturated at +-L: the sum in 26 bits (no overflow: |t| < 2^24,
/// |n| <= 2^19), compared in offset binary so no signed comparison reaches the Verilog.
#[derive(LogicBlock)]
pub struct SaturatingAdd {
    /// Translation, 25-bit two's complement.
    pub t: Signal<In, Bits<T_BITS>>,
    /// Noise, 20-bit two's complement.
    pub noise: Signal<In, Bits<NOISE_BITS>>,
    /// `clamp(t + noise, -L, L)`, 25-bit two's complement.
    pub sum: Signal<Out, Bits<T_BITS>>,
    t_ext: Signal<Local, Bits<NOISY_T_BITS>>,
    n_ext: Signal<Local, Bits<NOISY_T_BITS>>,
    total: Signal<Local, Bits<NOISY_T_BITS>>,
    biased: Signal<Local, Bits<NOISY_T_BITS>>,
    fill_t: Constant<Bits<NOISY_T_BITS>>,
    fill_n: Constant<Bits<NOISY_T_BITS>>,
    sign26: Constant<Bits<NOISY_T_BITS>>,
    low_bound: Constant<Bits<NOISY_T_BITS>>,
    high_bound: Constant<Bits<NOISY_T_BITS>>,
    minus_limit: Constant<Bits<T_BITS>>,
    plus_limit: Constant<Bits<T_BITS>>,
}

impl Default for SaturatingAdd {
    fn default() -> Self {
        let mask25 = (1u64 << T_BITS) - 1;
        SaturatingAdd {
            t: Default::default(),
            noise: Default::default(),
            sum: Default::default(),
            t_ext: Default::default(),
            n_ext: Default::default(),
            total: Default::default(),
            biased: Default::default(),
            fill_t: Constant::new((1u64 << T_BITS).to_bits()),
            fill_n: Constant::new(
                (((1u64 << NOISY_T_BITS) - 1) ^ ((1u64 << NOISE_BITS) - 1)).to_bits(),
            ),
            sign26: Constant::new((1u64 << T_BITS).to_bits()),
            low_bound: Constant::new(((1u64 << T_BITS) - T_LIMIT).to_bits()),
            high_bound: Constant::new(((1u64 << T_BITS) + T_LIMIT).to_bits()),
            minus_limit: Constant::new((((1u64 << T_BITS) - T_LIMIT) & mask25).to_bits()),
            plus_limit: Constant::new(T_LIMIT.to_bits()),
        }
    }
}

impl Logic for SaturatingAdd {
    #[hdl_gen]
    fn update(&mut self) {
        if self.t.val().get_bit(24) {
            self.t_ext.next = bit_cast::<NOISY_T_BITS, T_BITS>(self.t.val()) | self.fill_t.val();
        } else {
            self.t_ext.next = bit_cast::<NOISY_T_BITS, T_BITS>(self.t.val());
        }
        if self.noise.val().get_bit(19) {
            self.n_ext.next =
                bit_cast::<NOISY_T_BITS, NOISE_BITS>(self.noise.val()) | self.fill_n.val();
        } else {
            self.n_ext.next = bit_cast::<NOISY_T_BITS, NOISE_BITS>(self.noise.val());
        }
        self.total.next = self.t_ext.val() + self.n_ext.val();
        self.biased.next = self.total.val() ^ self.sign26.val();
        if self.biased.val() < self.low_bound.val() {
            self.sum.next = self.minus_limit.val();
        } else if self.biased.val() > self.high_bound.val() {
            self.sum.next = self.plus_limit.val();
        } else {
            self.sum.next = self.total.val().get_bits::<T_BITS>(0);
        }
    }
}

#[derive(LogicBlock)]
pub struct Diffuser {
    pub clock: Signal<In, Clock>,
    /// Load `seed` into the Gaussian stream of DoF `seed_dof` (0..5: x, y, z, roll, pitch, yaw).
    pub seed_load: Signal<In, Bit>,
    pub seed_dof: Signal<In, Bits<DOF_INDEX_BITS>>,
    pub seed: Signal<In, Bits<RNG_STATE_BITS>>,
    /// Sigmas per DoF (held during a pass): translations in 1/256 mm, angles in binary units.
    pub sigma_x: Signal<In, Bits<SIGMA_BITS>>,
    pub sigma_y: Signal<In, Bits<SIGMA_BITS>>,
    pub sigma_z: Signal<In, Bits<SIGMA_BITS>>,
    pub sigma_roll: Signal<In, Bits<SIGMA_BITS>>,
    pub sigma_pitch: Signal<In, Bits<SIGMA_BITS>>,
    pub sigma_yaw: Signal<In, Bits<SIGMA_BITS>>,
    /// The bank parents are read from; children go to the other one.
    pub bank: Signal<In, Bit>,
    /// Restart the child slot count at 0.
    pub start: Signal<In, Bit>,
    /// A parent index this clock.
    pub parent_valid: Signal<In, Bit>,
    pub parent: Signal<In, Bits<SAMPLE_INDEX_BITS>>,
    /// Host write port: address `{bank, index}`, the pose's six words.
    pub pose_we: Signal<In, Bit>,
    pub pose_waddr: Signal<In, Bits<POSE_ADDR_BITS>>,
    pub w_tx: Signal<In, Bits<T_BITS>>,
    pub w_ty: Signal<In, Bits<T_BITS>>,
    pub w_tz: Signal<In, Bits<T_BITS>>,
    pub w_roll: Signal<In, Bits<ANGLE_BITS>>,
    pub w_pitch: Signal<In, Bits<ANGLE_BITS>>,
    pub w_yaw: Signal<In, Bits<ANGLE_BITS>>,
    /// Host read port: address `{bank, index}`, pose one clock later.
    pub pose_raddr: Signal<In, Bits<POSE_ADDR_BITS>>,
    pub r_tx: Signal<Out, Bits<T_BITS>>,
    pub r_ty: Signal<Out, Bits<T_BITS>>,
    pub r_tz: Signal<Out, Bits<T_BITS>>,
    pub r_roll: Signal<Out, Bits<ANGLE_BITS>>,
    pub r_pitch: Signal<Out, Bits<ANGLE_BITS>>,
    pub r_yaw: Signal<Out, Bits<ANGLE_BITS>>,
    /// Children still in the pipeline.
    pub busy: Signal<Out, Bit>,
    /// Children written since `start`.
    pub written: Signal<Out, Bits<SAMPLE_COUNT_BITS>>,
    /// A child is written this clock: its slot and translation x, y (for the launch key).
    pub child_we: Signal<Out, Bit>,
    pub child_slot: Signal<Out, Bits<SAMPLE_INDEX_BITS>>,
    pub child_tx: Signal<Out, Bits<T_BITS>>,
    pub child_ty: Signal<Out, Bits<T_BITS>>,
    rng_x: GaussianRng,
    rng_y: GaussianRng,
    rng_z: GaussianRng,
    rng_roll: GaussianRng,
    rng_pitch: GaussianRng,
    rng_yaw: GaussianRng,
    lane_x: NoiseLane,
    lane_y: NoiseLane,
    lane_z: NoiseLane,
    lane_roll: NoiseLane,
    lane_pitch: NoiseLane,
    lane_yaw: NoiseLane,
    sat_x: SaturatingAdd,
    sat_y: SaturatingAdd,
    sat_z: SaturatingAdd,
    ram_tx: SyncRam<T_BITS, POSE_ADDR_BITS>,
    ram_ty: SyncRam<T_BITS, POSE_ADDR_BITS>,
    ram_tz: SyncRam<T_BITS, POSE_ADDR_BITS>,
    ram_roll: SyncRam<ANGLE_BITS, POSE_ADDR_BITS>,
    ram_pitch: SyncRam<ANGLE_BITS, POSE_ADDR_BITS>,
    ram_yaw: SyncRam<ANGLE_BITS, POSE_ADDR_BITS>,
    parent_addr: Signal<Local, Bits<POSE_ADDR_BITS>>,
    /// The parent's address one and two clocks after its `parent_valid` (read then).
    pa1: DFF<Bits<POSE_ADDR_BITS>>,
    pa2: DFF<Bits<POSE_ADDR_BITS>>,
    child_addr: Signal<Local, Bits<POSE_ADDR_BITS>>,
    // the parent pose travels beside the DSPs: stage 4 and 5 copies
    p2_tx: DFF<Bits<T_BITS>>,
    p2_ty: DFF<Bits<T_BITS>>,
    p2_tz: DFF<Bits<T_BITS>>,
    p2_roll: DFF<Bits<ANGLE_BITS>>,
    p2_pitch: DFF<Bits<ANGLE_BITS>>,
    p2_yaw: DFF<Bits<ANGLE_BITS>>,
    p3_tx: DFF<Bits<T_BITS>>,
    p3_ty: DFF<Bits<T_BITS>>,
    p3_tz: DFF<Bits<T_BITS>>,
    p3_roll: DFF<Bits<ANGLE_BITS>>,
    p3_pitch: DFF<Bits<ANGLE_BITS>>,
    p3_yaw: DFF<Bits<ANGLE_BITS>>,
    // the child, written at stage 6
    c_tx: DFF<Bits<T_BITS>>,
    c_ty: DFF<Bits<T_BITS>>,
    c_tz: DFF<Bits<T_BITS>>,
    c_roll: DFF<Bits<ANGLE_BITS>>,
    c_pitch: DFF<Bits<ANGLE_BITS>>,
    c_yaw: DFF<Bits<ANGLE_BITS>>,
    valid: DFF<Bits<LATENCY>>,
    slot: DFF<Bits<SAMPLE_COUNT_BITS>>,
    slot1: DFF<Bits<SAMPLE_INDEX_BITS>>,
    slot2: DFF<Bits<SAMPLE_INDEX_BITS>>,
    slot3: DFF<Bits<SAMPLE_INDEX_BITS>>,
    slot4: DFF<Bits<SAMPLE_INDEX_BITS>>,
    slot5: DFF<Bits<SAMPLE_INDEX_BITS>>,
    slot6: DFF<Bits<SAMPLE_INDEX_BITS>>,
    count: DFF<Bits<SAMPLE_COUNT_BITS>>,
    dof_x: Constant<Bits<DOF_INDEX_BITS>>,
    dof_y: Constant<Bits<DOF_INDEX_BITS>>,
    dof_z: Constant<Bits<DOF_INDEX_BITS>>,
    dof_roll: Constant<Bits<DOF_INDEX_BITS>>,
    dof_pitch: Constant<Bits<DOF_INDEX_BITS>>,
    dof_yaw: Constant<Bits<DOF_INDEX_BITS>>,
    bank_bit: Constant<Bits<POSE_ADDR_BITS>>,
    one11: Constant<Bits<SAMPLE_COUNT_BITS>>,
    zero11: Constant<Bits<SAMPLE_COUNT_BITS>>,
    zero_valid: Constant<Bits<LATENCY>>,
    first_valid: Constant<Bits<LATENCY>>,
}

impl Default for Diffuser {
    fn default() -> Self {
        Diffuser {
            clock: Default::default(),
            seed_load: Default::default(),
            seed_dof: Default::default(),
            seed: Default::default(),
            sigma_x: Default::default(),
            sigma_y: Default::default(),
            sigma_z: Default::default(),
            sigma_roll: Default::default(),
            sigma_pitch: Default::default(),
            sigma_yaw: Default::default(),
            bank: Default::default(),
            start: Default::default(),
            parent_valid: Default::default(),
            parent: Default::default(),
            pose_we: Default::default(),
            pose_waddr: Default::default(),
            w_tx: Default::default(),
            w_ty: Default::default(),
            w_tz: Default::default(),
            w_roll: Default::default(),
            w_pitch: Default::default(),
            w_yaw: Default::default(),
            pose_raddr: Default::default(),
            r_tx: Default::default(),
            r_ty: Default::default(),
            r_tz: Default::default(),
            r_roll: Default::default(),
            r_pitch: Default::default(),
            r_yaw: Default::default(),
            busy: Default::default(),
            written: Default::default(),
            child_we: Default::default(),
            child_slot: Default::default(),
            child_tx: Default::default(),
            child_ty: Default::default(),
            rng_x: Default::default(),
            rng_y: Default::default(),
            rng_z: Default::default(),
            rng_roll: Default::default(),
            rng_pitch: Default::default(),
            rng_yaw: Default::default(),
            lane_x: Default::default(),
            lane_y: Default::default(),
            lane_z: Default::default(),
            lane_roll: Default::default(),
            lane_pitch: Default::default(),
            lane_yaw: Default::default(),
            sat_x: Default::default(),
            sat_y: Default::default(),
            sat_z: Default::default(),
            ram_tx: SyncRam::new(2 * CAPACITY),
            ram_ty: SyncRam::new(2 * CAPACITY),
            ram_tz: SyncRam::new(2 * CAPACITY),
            ram_roll: SyncRam::new(2 * CAPACITY),
            ram_pitch: SyncRam::new(2 * CAPACITY),
            ram_yaw: SyncRam::new(2 * CAPACITY),
            parent_addr: Default::default(),
            pa1: Default::default(),
            pa2: Default::default(),
            child_addr: Default::default(),
            p2_tx: Default::default(),
            p2_ty: Default::default(),
            p2_tz: Default::default(),
            p2_roll: Default::default(),
            p2_pitch: Default::default(),
            p2_yaw: Default::default(),
            p3_tx: Default::default(),
            p3_ty: Default::default(),
            p3_tz: Default::default(),
            p3_roll: Default::default(),
            p3_pitch: Default::default(),
            p3_yaw: Default::default(),
            c_tx: Default::default(),
            c_ty: Default::default(),
            c_tz: Default::default(),
            c_roll: Default::default(),
            c_pitch: Default::default(),
            c_yaw: Default::default(),
            valid: Default::default(),
            slot: Default::default(),
            slot1: Default::default(),
            slot2: Default::default(),
            slot3: Default::default(),
            slot4: Default::default(),
            slot5: Default::default(),
            slot6: Default::default(),
            count: Default::default(),
            dof_x: Constant::new(0u64.to_bits()),
            dof_y: Constant::new(1u64.to_bits()),
            dof_z: Constant::new(2u64.to_bits()),
            dof_roll: Constant::new(3u64.to_bits()),
            dof_pitch: Constant::new(4u64.to_bits()),
            dof_yaw: Constant::new(5u64.to_bits()),
            bank_bit: Constant::new((CAPACITY as u64).to_bits()),
            one11: Constant::new(1u64.to_bits()),
            zero11: Constant::new(0u64.to_bits()),
            zero_valid: Constant::new(0u64.to_bits()),
            first_valid: Constant::new(1u64.to_bits()),
        }
    }
}

impl Logic for Diffuser {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self, clock, p2_tx, p2_ty, p2_tz, p2_roll, p2_pitch, p2_yaw, p3_tx, p3_ty, p3_tz,
            p3_roll, p3_pitch, p3_yaw, c_tx, c_ty, c_tz, c_roll, c_pitch, c_yaw, valid, slot,
            slot1, slot2, slot3, slot4, slot5, slot6, count, pa1, pa2
        );
        clock!(
            self, clock, rng_x, rng_y, rng_z, rng_roll, rng_pitch, rng_yaw, lane_x, lane_y, lane_z,
            lane_roll, lane_pitch, lane_yaw, ram_tx, ram_ty, ram_tz, ram_roll, ram_pitch, ram_yaw
        );
        // stage 0: the six streams step with every parent
        self.rng_x.seed.next = self.seed.val();
        self.rng_y.seed.next = self.seed.val();
        self.rng_z.seed.next = self.seed.val();
        self.rng_roll.seed.next = self.seed.val();
        self.rng_pitch.seed.next = self.seed.val();
        self.rng_yaw.seed.next = self.seed.val();
        self.rng_x.load.next = self.seed_load.val() & (self.seed_dof.val() == self.dof_x.val());
        self.rng_y.load.next = self.seed_load.val() & (self.seed_dof.val() == self.dof_y.val());
        self.rng_z.load.next = self.seed_load.val() & (self.seed_dof.val() == self.dof_z.val());
        self.rng_roll.load.next =
            self.seed_load.val() & (self.seed_dof.val() == self.dof_roll.val());
        self.rng_pitch.load.next =
            self.seed_load.val() & (self.seed_dof.val() == self.dof_pitch.val());
        self.rng_yaw.load.next = self.seed_load.val() & (self.seed_dof.val() == self.dof_yaw.val());
        self.rng_x.step.next = self.parent_valid.val();
        self.rng_y.step.next = self.parent_valid.val();
        self.rng_z.step.next = self.parent_valid.val();
        self.rng_roll.step.next = self.parent_valid.val();
        self.rng_pitch.step.next = self.parent_valid.val();
        self.rng_yaw.step.next = self.parent_valid.val();
        // stage 0: the parent's address in the current bank (read at stage 2)
        if self.bank.val() {
            self.parent_addr.next =
                bit_cast::<POSE_ADDR_BITS, SAMPLE_INDEX_BITS>(self.parent.val())
                    | self.bank_bit.val();
            self.child_addr.next =
                bit_cast::<POSE_ADDR_BITS, SAMPLE_INDEX_BITS>(self.slot6.q.val());
        } else {
            self.parent_addr.next =
                bit_cast::<POSE_ADDR_BITS, SAMPLE_INDEX_BITS>(self.parent.val());
            self.child_addr.next =
                bit_cast::<POSE_ADDR_BITS, SAMPLE_INDEX_BITS>(self.slot6.q.val())
                    | self.bank_bit.val();
        }
        // stage 2: the parent's read (its deviates leave the streams' DSPs a clock later)
        self.pa1.d.next = self.parent_addr.val();
        self.pa2.d.next = self.pa1.q.val();
        if self.valid.q.val().get_bit(1) {
            self.ram_tx.read_address.next = self.pa2.q.val();
            self.ram_ty.read_address.next = self.pa2.q.val();
            self.ram_tz.read_address.next = self.pa2.q.val();
            self.ram_roll.read_address.next = self.pa2.q.val();
            self.ram_pitch.read_address.next = self.pa2.q.val();
            self.ram_yaw.read_address.next = self.pa2.q.val();
        } else {
            self.ram_tx.read_address.next = self.pose_raddr.val();
            self.ram_ty.read_address.next = self.pose_raddr.val();
            self.ram_tz.read_address.next = self.pose_raddr.val();
            self.ram_roll.read_address.next = self.pose_raddr.val();
            self.ram_pitch.read_address.next = self.pose_raddr.val();
            self.ram_yaw.read_address.next = self.pose_raddr.val();
        }
        self.r_tx.next = self.ram_tx.read_data.val();
        self.r_ty.next = self.ram_ty.read_data.val();
        self.r_tz.next = self.ram_tz.read_data.val();
        self.r_roll.next = self.ram_roll.read_data.val();
        self.r_pitch.next = self.ram_pitch.read_data.val();
        self.r_yaw.next = self.ram_yaw.read_data.val();
        // slots and the valid pipeline
        self.valid.d.next = self.valid.q.val() << 1;
        if self.parent_valid.val() {
            self.valid.d.next = (self.valid.q.val() << 1) | self.first_valid.val();
            self.slot.d.next = self.slot.q.val() + self.one11.val();
        }
        if self.start.val() {
            self.slot.d.next = self.zero11.val();
            self.count.d.next = self.zero11.val();
        }
        self.slot1.d.next = self.slot.q.val().get_bits::<SAMPLE_INDEX_BITS>(0);
        self.slot2.d.next = self.slot1.q.val();
        self.slot3.d.next = self.slot2.q.val();
        self.slot4.d.next = self.slot3.q.val();
        self.slot5.d.next = self.slot4.q.val();
        self.slot6.d.next = self.slot5.q.val();
        // stage 3: the deviates and sigmas enter the DSPs; the parent pose arrives
        self.lane_x.gauss.next = self.rng_x.gauss.val();
        self.lane_y.gauss.next = self.rng_y.gauss.val();
        self.lane_z.gauss.next = self.rng_z.gauss.val();
        self.lane_roll.gauss.next = self.rng_roll.gauss.val();
        self.lane_pitch.gauss.next = self.rng_pitch.gauss.val();
        self.lane_yaw.gauss.next = self.rng_yaw.gauss.val();
        self.lane_x.sigma.next = self.sigma_x.val();
        self.lane_y.sigma.next = self.sigma_y.val();
        self.lane_z.sigma.next = self.sigma_z.val();
        self.lane_roll.sigma.next = self.sigma_roll.val();
        self.lane_pitch.sigma.next = self.sigma_pitch.val();
        self.lane_yaw.sigma.next = self.sigma_yaw.val();
        self.p2_tx.d.next = self.ram_tx.read_data.val();
        self.p2_ty.d.next = self.ram_ty.read_data.val();
        self.p2_tz.d.next = self.ram_tz.read_data.val();
        self.p2_roll.d.next = self.ram_roll.read_data.val();
        self.p2_pitch.d.next = self.ram_pitch.read_data.val();
        self.p2_yaw.d.next = self.ram_yaw.read_data.val();
        // stage 4: the products form
        self.p3_tx.d.next = self.p2_tx.q.val();
        self.p3_ty.d.next = self.p2_ty.q.val();
        self.p3_tz.d.next = self.p2_tz.q.val();
        self.p3_roll.d.next = self.p2_roll.q.val();
        self.p3_pitch.d.next = self.p2_pitch.q.val();
        self.p3_yaw.d.next = self.p2_yaw.q.val();
        // stage 5: saturating translation sums, wrapping angle sums
        self.sat_x.t.next = self.p3_tx.q.val();
        self.sat_x.noise.next = self.lane_x.noise.val();
        self.sat_y.t.next = self.p3_ty.q.val();
        self.sat_y.noise.next = self.lane_y.noise.val();
        self.sat_z.t.next = self.p3_tz.q.val();
        self.sat_z.noise.next = self.lane_z.noise.val();
        self.c_tx.d.next = self.sat_x.sum.val();
        self.c_ty.d.next = self.sat_y.sum.val();
        self.c_tz.d.next = self.sat_z.sum.val();
        self.c_roll.d.next =
            self.p3_roll.q.val() + self.lane_roll.noise.val().get_bits::<ANGLE_BITS>(0);
        self.c_pitch.d.next =
            self.p3_pitch.q.val() + self.lane_pitch.noise.val().get_bits::<ANGLE_BITS>(0);
        self.c_yaw.d.next =
            self.p3_yaw.q.val() + self.lane_yaw.noise.val().get_bits::<ANGLE_BITS>(0);
        // stage 6: the child into the other bank, or else the host's write
        if self.valid.q.val().get_bit(5) {
            // bit LATENCY - 1 (a literal: the emitter would print the constant's name)
            self.count.d.next = self.count.q.val() + self.one11.val();
            self.ram_tx.write_address.next = self.child_addr.val();
            self.ram_ty.write_address.next = self.child_addr.val();
            self.ram_tz.write_address.next = self.child_addr.val();
            self.ram_roll.write_address.next = self.child_addr.val();
            self.ram_pitch.write_address.next = self.child_addr.val();
            self.ram_yaw.write_address.next = self.child_addr.val();
            self.ram_tx.write_data.next = self.c_tx.q.val();
            self.ram_ty.write_data.next = self.c_ty.q.val();
            self.ram_tz.write_data.next = self.c_tz.q.val();
            self.ram_roll.write_data.next = self.c_roll.q.val();
            self.ram_pitch.write_data.next = self.c_pitch.q.val();
            self.ram_yaw.write_data.next = self.c_yaw.q.val();
            self.ram_tx.write_enable.next = true;
            self.ram_ty.write_enable.next = true;
            self.ram_tz.write_enable.next = true;
            self.ram_roll.write_enable.next = true;
            self.ram_pitch.write_enable.next = true;
            self.ram_yaw.write_enable.next = true;
        } else {
            self.ram_tx.write_address.next = self.pose_waddr.val();
            self.ram_ty.write_address.next = self.pose_waddr.val();
            self.ram_tz.write_address.next = self.pose_waddr.val();
            self.ram_roll.write_address.next = self.pose_waddr.val();
            self.ram_pitch.write_address.next = self.pose_waddr.val();
            self.ram_yaw.write_address.next = self.pose_waddr.val();
            self.ram_tx.write_data.next = self.w_tx.val();
            self.ram_ty.write_data.next = self.w_ty.val();
            self.ram_tz.write_data.next = self.w_tz.val();
            self.ram_roll.write_data.next = self.w_roll.val();
            self.ram_pitch.write_data.next = self.w_pitch.val();
            self.ram_yaw.write_data.next = self.w_yaw.val();
            self.ram_tx.write_enable.next = self.pose_we.val();
            self.ram_ty.write_enable.next = self.pose_we.val();
            self.ram_tz.write_enable.next = self.pose_we.val();
            self.ram_roll.write_enable.next = self.pose_we.val();
            self.ram_pitch.write_enable.next = self.pose_we.val();
            self.ram_yaw.write_enable.next = self.pose_we.val();
        }
        self.busy.next = self.valid.q.val() != self.zero_valid.val();
        self.written.next = self.count.q.val();
        self.child_we.next = self.valid.q.val().get_bit(5);
        self.child_slot.next = self.slot6.q.val();
        self.child_tx.next = self.c_tx.q.val();
        self.child_ty.next = self.c_ty.q.val();
    }
}

/// The diffuser's Verilog module.
pub const MODULE: &str = "grip_diffuser";

/// The diffuser's Verilog, top module [`MODULE`].
pub fn verilog() -> String {
    let mut uut = Diffuser::default();
    uut.connect_all();
    crate::emit::verilog_named(&uut, MODULE)
}
