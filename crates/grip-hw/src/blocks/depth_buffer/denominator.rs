//! One denominator of the inlier ratios, `grip_model::likelihood::occlusion_denominator`: over
//! the centres counted (`take`), `max(all - occluded, all >> 2)`. Under the paper's rule nothing
//! is occluded and it is `all`.
//!
//! The denominator is a register of its own, formed from the next values of the two counters
//! (all, and not occluded), so that it is ready in the clock they are. `take` is a register's
//! output; `occluded` comes late, through the depth compare: both candidates (the centre
//! occluded or not) are formed from the counters alone, and `occluded` only picks one.

use super::COUNT_BITS;
use grip_model::likelihood::OCCLUSION_FLOOR_SHIFT;
use rust_hdl::prelude::*;

/// The floor `all >> 2`: its width (the shift is written as a literal in `update`: the emitter
/// names constants it cannot see).
const FLOOR_BITS: usize = COUNT_BITS - OCCLUSION_FLOOR_SHIFT as usize;
const _: () = assert!(OCCLUSION_FLOOR_SHIFT == 2);

#[derive(LogicBlock)]
pub struct Denominator {
    pub clock: Signal<In, Clock>,
    /// A pass starts: the counts go to 0.
    pub clear: Signal<In, Bit>,
    /// A centre is counted this clock (early: a register's output).
    pub take: Signal<In, Bit>,
    /// The centre taken is occluded (late: the depth compare).
    pub occluded: Signal<In, Bit>,
    /// The denominator of the centres taken so far.
    pub den: Signal<Out, Bits<COUNT_BITS>>,
    n_all: DFF<Bits<COUNT_BITS>>,
    n_visible: DFF<Bits<COUNT_BITS>>,
    n_den: DFF<Bits<COUNT_BITS>>,
    all_next: Signal<Local, Bits<COUNT_BITS>>,
    quarter: Signal<Local, Bits<FLOOR_BITS>>,
    floor: Signal<Local, Bits<COUNT_BITS>>,
    visible_up: Signal<Local, Bits<COUNT_BITS>>,
    /// The next denominator when the centre is left out (or none is taken), and when it counts.
    den_kept: Signal<Local, Bits<COUNT_BITS>>,
    den_up: Signal<Local, Bits<COUNT_BITS>>,
    one: Constant<Bits<COUNT_BITS>>,
    zero: Constant<Bits<COUNT_BITS>>,
}

impl Default for Denominator {
    fn default() -> Self {
        Self::new()
    }
}

impl Denominator {
    pub fn new() -> Self {
        Denominator {
            clock: Default::default(),
            clear: Default::default(),
            take: Default::default(),
            occluded: Default::default(),
            den: Default::default(),
            n_all: Default::default(),
            n_visible: Default::default(),
            n_den: Default::default(),
            all_next: Default::default(),
            quarter: Default::default(),
            floor: Default::default(),
            visible_up: Default::default(),
            den_kept: Default::default(),
            den_up: Default::default(),
            one: Constant::new(1u64.to_bits()),
            zero: Constant::new(0u64.to_bits()),
        }
    }
}

impl Logic for Denominator {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clock, n_all, n_visible, n_den);
        if self.take.val() {
            self.all_next.next = self.n_all.q.val() + self.one.val();
        } else {
            self.all_next.next = self.n_all.q.val();
        }
        self.quarter.next = self.all_next.val().get_bits::<FLOOR_BITS>(2);
        self.floor.next = bit_cast::<COUNT_BITS, FLOOR_BITS>(self.quarter.val());
        self.visible_up.next = self.n_visible.q.val() + self.one.val();
        if self.n_visible.q.val() < self.floor.val() {
            self.den_kept.next = self.floor.val();
        } else {
            self.den_kept.next = self.n_visible.q.val();
        }
        if self.visible_up.val() < self.floor.val() {
            self.den_up.next = self.floor.val();
        } else {
            self.den_up.next = self.visible_up.val();
        }
        self.n_all.d.next = self.all_next.val();
        if self.take.val() & !self.occluded.val() {
            self.n_visible.d.next = self.visible_up.val();
            self.n_den.d.next = self.den_up.val();
        } else {
            self.n_den.d.next = self.den_kept.val();
        }
        if self.clear.val() {
            self.n_all.d.next = self.zero.val();
            self.n_visible.d.next = self.zero.val();
            self.n_den.d.next = self.zero.val();
        }
        self.den.next = self.n_den.q.val();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::cycle;
    use grip_model::likelihood::occlusion_denominator;
    use grip_model::stimulus::SplitMix64;

    /// Random streams of centres taken or not, occluded or not (mostly occluded in some
    /// stretches, so that the floor decides): after every clock the denominator is the model's
    /// of the centres taken so far; a clear starts from 0.
    #[test]
    fn the_denominator_is_the_models_after_every_clock() {
        let mut rng = SplitMix64::new(7);
        let mut uut = Denominator::new();
        uut.connect_all();
        for stretch in 0..40u64 {
            uut.clear.next = true;
            cycle(&mut uut, |u| &mut u.clock);
            uut.clear.next = false;
            assert_eq!(uut.den.val().to_u64(), 0, "after a clear");
            let (mut all, mut hidden) = (0u32, 0u32);
            // the share of occluded centres: none, some, most, all
            let share = stretch % 4;
            for _ in 0..300 {
                let take = !rng.next_u64().is_multiple_of(3);
                let occluded = rng.next_u64() % 4 < share;
                uut.take.next = take;
                uut.occluded.next = occluded;
                cycle(&mut uut, |u| &mut u.clock);
                all += u32::from(take);
                hidden += u32::from(take && occluded);
                assert_eq!(
                    uut.den.val().to_u64(),
                    u64::from(occlusion_denominator(all, hidden)),
                    "{all} taken, {hidden} occluded"
                );
            }
        }
    }
}
