//! The annealer: the six diffusion sigmas of a run, `grip_model::sampling::sigmas_at`. A run
//! starts from `sigma0`; every iteration's anneal step takes each sigma to
//! `max(min((sigma decay) >> 16, 2^17 - 1), sigma_min)` (the clamp at the top only acts on a
//! decay above 1.0, which the host does not write).
//!
//! The products are formed on one registered multiplier per sigma, two clocks after the sigma
//! and the decay: a `step` must come at least [`SETTLE_CLOCKS`] clocks after the last `load`,
//! `step` or change of `decay` (the controller's `Anneal` comes thousands of clocks after them).

pub mod cosim;

use crate::prim::mul_wide::MulWide;
use grip_model::fixed::{RATIO_BITS, SIGMA_BITS};
use grip_model::rng::DOF;
use rust_hdl::prelude::*;

/// Clocks from a sigma or the decay to the product a `step` takes.
pub const SETTLE_CLOCKS: usize = 3;
/// A sigma as a signed multiplier operand: [`SIGMA_BITS`] and a zero sign bit.
pub const OPERAND_BITS: usize = SIGMA_BITS + 1;

fn per_dof<T: Default>() -> Vec<T> {
    (0..DOF).map(|_| T::default()).collect()
}

#[derive(LogicBlock)]
pub struct Annealer {
    pub clock: Signal<In, Clock>,
    /// Take `sigma0` (the start of a run).
    pub load: Signal<In, Bit>,
    /// Anneal every sigma once (an iteration's end).
    pub step: Signal<In, Bit>,
    /// Annealing factor, Q.16 (at most 1.0).
    pub decay: Signal<In, Bits<RATIO_BITS>>,
    /// Start sigmas and floors, by degree of freedom (x, y, z, roll, pitch, yaw): sigmas
    /// zero-extended to the multiplier's signed operand ([`OPERAND_BITS`]).
    pub sigma0: Vec<Signal<In, Bits<OPERAND_BITS>>>,
    pub sigma_min: Vec<Signal<In, Bits<OPERAND_BITS>>>,
    /// The current sigmas.
    pub sigma: Vec<Signal<Out, Bits<SIGMA_BITS>>>,
    /// The sigmas as the multiplier's operands (the top bit stays 0).
    sigma_reg: Vec<DFF<Bits<OPERAND_BITS>>>,
    /// `sigma decay` per degree of freedom, 34 bits of an 18 x 18 product.
    product: Vec<MulWide<OPERAND_BITS, OPERAND_BITS, 34>>,
    annealed: Vec<Signal<Local, Bits<OPERAND_BITS>>>,
    sigma_max: Constant<Bits<OPERAND_BITS>>,
}

impl Default for Annealer {
    fn default() -> Self {
        Annealer {
            clock: Default::default(),
            load: Default::default(),
            step: Default::default(),
            decay: Default::default(),
            sigma0: per_dof(),
            sigma_min: per_dof(),
            sigma: per_dof(),
            sigma_reg: per_dof(),
            product: per_dof(),
            annealed: per_dof(),
            sigma_max: Constant::new(((1u64 << SIGMA_BITS) - 1).to_bits()),
        }
    }
}

impl Logic for Annealer {
    #[hdl_gen]
    fn update(&mut self) {
        for i in 0..6 {
            self.product[i].clock.next = self.clock.val();
            self.sigma_reg[i].clock.next = self.clock.val();
            self.sigma_reg[i].d.next = self.sigma_reg[i].q.val();
            // sigma <- max(min((sigma decay) >> 16, 2^17 - 1), sigma_min)
            self.product[i].a.next = self.sigma_reg[i].q.val();
            self.product[i].b.next = bit_cast::<18, 17>(self.decay.val());
            self.annealed[i].next = self.product[i].p.val().get_bits::<OPERAND_BITS>(16);
            if self.product[i].p.val().get_bits::<OPERAND_BITS>(16) > self.sigma_max.val() {
                self.annealed[i].next = self.sigma_max.val();
            }
            if self.annealed[i].val() < self.sigma_min[i].val() {
                self.annealed[i].next = self.sigma_min[i].val();
            }
            if self.load.val() {
                self.sigma_reg[i].d.next = self.sigma0[i].val();
            }
            if self.step.val() {
                self.sigma_reg[i].d.next = self.annealed[i].val();
            }
            self.sigma[i].next = self.sigma_reg[i].q.val().get_bits::<17>(0);
        }
    }
}

/// The annealer's Verilog module.
pub const MODULE: &str = "grip_annealer";

/// The annealer's Verilog, top module [`MODULE`].
pub fn verilog() -> String {
    let mut uut = Annealer::default();
    uut.connect_all();
    crate::emit::verilog_named(&uut, MODULE)
}
