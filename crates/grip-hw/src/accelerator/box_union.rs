//! One node of the round's union tree: the state of two groups of cores in, the state of both
//! together out, a clock later. The accelerator joins its cores in a balanced tree of these
//! (`Accelerator`'s `union`), so that the union of the cores' fragment boxes, "every started
//! core waits at its pass" and "some core is busy" are each one compare-and-select or one gate
//! per clock however many cores there are.
//!
//! A group's state: `busy` (some core of it is busy), `ready` (every core of it is idle or waits
//! at its pass) and the inclusive box of its busy cores' fragments (`i_lo..=i_hi` by
//! `j_lo..=j_hi`; only meaningful when `busy`; `lo > hi` when nothing was drawn). An idle
//! core's box is left out, as if it were empty.

use rust_hdl::prelude::*;

/// Width of a box bound (a pixel coordinate of a frame up to 1,024 wide, and the empty
/// rectangle's 0x7FF).
pub const BOUND_BITS: usize = 11;

#[derive(LogicBlock, Default)]
pub struct BoxUnionNode {
    pub clock: Signal<In, Clock>,
    /// Group a.
    pub a_busy: Signal<In, Bit>,
    pub a_ready: Signal<In, Bit>,
    pub a_i_lo: Signal<In, Bits<BOUND_BITS>>,
    pub a_i_hi: Signal<In, Bits<BOUND_BITS>>,
    pub a_j_lo: Signal<In, Bits<BOUND_BITS>>,
    pub a_j_hi: Signal<In, Bits<BOUND_BITS>>,
    /// Group b.
    pub b_busy: Signal<In, Bit>,
    pub b_ready: Signal<In, Bit>,
    pub b_i_lo: Signal<In, Bits<BOUND_BITS>>,
    pub b_i_hi: Signal<In, Bits<BOUND_BITS>>,
    pub b_j_lo: Signal<In, Bits<BOUND_BITS>>,
    pub b_j_hi: Signal<In, Bits<BOUND_BITS>>,
    /// Both groups, as they were a clock earlier.
    pub busy: Signal<Out, Bit>,
    pub ready: Signal<Out, Bit>,
    pub i_lo: Signal<Out, Bits<BOUND_BITS>>,
    pub i_hi: Signal<Out, Bits<BOUND_BITS>>,
    pub j_lo: Signal<Out, Bits<BOUND_BITS>>,
    pub j_hi: Signal<Out, Bits<BOUND_BITS>>,
    r_busy: DFF<Bit>,
    r_ready: DFF<Bit>,
    r_i_lo: DFF<Bits<BOUND_BITS>>,
    r_i_hi: DFF<Bits<BOUND_BITS>>,
    r_j_lo: DFF<Bits<BOUND_BITS>>,
    r_j_hi: DFF<Bits<BOUND_BITS>>,
}

impl Logic for BoxUnionNode {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clock, r_busy, r_ready, r_i_lo, r_i_hi, r_j_lo, r_j_hi);
        self.r_busy.d.next = self.a_busy.val() | self.b_busy.val();
        self.r_ready.d.next = self.a_ready.val() & self.b_ready.val();
        // a's bound where a is busy and b is not or a's is the wider; else b's
        self.r_i_lo.d.next = self.b_i_lo.val();
        if self.a_busy.val() & (!self.b_busy.val() | (self.a_i_lo.val() < self.b_i_lo.val())) {
            self.r_i_lo.d.next = self.a_i_lo.val();
        }
        self.r_i_hi.d.next = self.b_i_hi.val();
        if self.a_busy.val() & (!self.b_busy.val() | (self.a_i_hi.val() > self.b_i_hi.val())) {
            self.r_i_hi.d.next = self.a_i_hi.val();
        }
        self.r_j_lo.d.next = self.b_j_lo.val();
        if self.a_busy.val() & (!self.b_busy.val() | (self.a_j_lo.val() < self.b_j_lo.val())) {
            self.r_j_lo.d.next = self.a_j_lo.val();
        }
        self.r_j_hi.d.next = self.b_j_hi.val();
        if self.a_busy.val() & (!self.b_busy.val() | (self.a_j_hi.val() > self.b_j_hi.val())) {
            self.r_j_hi.d.next = self.a_j_hi.val();
        }
        self.busy.next = self.r_busy.q.val();
        self.ready.next = self.r_ready.q.val();
        self.i_lo.next = self.r_i_lo.q.val();
        self.i_hi.next = self.r_i_hi.q.val();
        self.j_lo.next = self.r_j_lo.q.val();
        self.j_hi.next = self.r_j_hi.q.val();
    }
}

/// Levels of the union tree over `cores` cores: its leaves pair the cores (a power of two of
/// them, the missing ones idle), so every core's state reaches the root through this many
/// registers.
pub fn union_levels(cores: usize) -> usize {
    cores.max(2).next_power_of_two().trailing_zeros() as usize
}

/// A group's state in software: (busy, ready, box), the model of one node.
pub type GroupState = (bool, bool, [u64; 4]);

/// What a node registers from groups `a` and `b`.
pub fn join(a: GroupState, b: GroupState) -> GroupState {
    let (ab, ar, abox) = a;
    let (bb, br, bbox) = b;
    let pick = |wider: bool, x: u64, y: u64| if ab && (!bb || wider) { x } else { y };
    (
        ab || bb,
        ar && br,
        [
            pick(abox[0] < bbox[0], abox[0], bbox[0]),
            pick(abox[1] > bbox[1], abox[1], bbox[1]),
            pick(abox[2] < bbox[2], abox[2], bbox[2]),
            pick(abox[3] > bbox[3], abox[3], bbox[3]),
        ],
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::cycle;
    use grip_model::stimulus::SplitMix64;

    #[test]
    fn levels_cover_the_cores() {
        assert_eq!(union_levels(1), 1);
        assert_eq!(union_levels(2), 1);
        assert_eq!(union_levels(3), 2);
        assert_eq!(union_levels(10), 4);
        assert_eq!(union_levels(32), 5);
    }

    #[test]
    fn the_model_joins_as_a_union_of_the_busy_boxes() {
        let idle = (false, true, [5, 0, 5, 0]);
        let a = (true, false, [3, 9, 4, 8]);
        let b = (true, true, [1, 7, 6, 12]);
        assert_eq!(join(a, b), (true, false, [1, 9, 4, 12]));
        assert_eq!(join(a, idle), a);
        assert_eq!(join(idle, b), b);
        assert!(!join(idle, idle).0);
    }

    /// Every output bit of the rust-hdl node against the model, on random groups.
    #[test]
    fn the_node_registers_the_model_join() {
        let mut uut = BoxUnionNode::default();
        uut.connect_all();
        let mut rng = SplitMix64::new(11);
        let group = |rng: &mut SplitMix64| -> GroupState {
            let bits = rng.next_u64();
            let bound = |k: u32| (bits >> (11 * k + 2)) & 0x7FF;
            (
                bits & 1 == 1,
                bits & 2 == 2,
                [bound(0), bound(1), bound(2), bound(3)],
            )
        };
        for _ in 0..2000 {
            let (a, b) = (group(&mut rng), group(&mut rng));
            uut.a_busy.next = a.0;
            uut.a_ready.next = a.1;
            uut.a_i_lo.next = a.2[0].to_bits();
            uut.a_i_hi.next = a.2[1].to_bits();
            uut.a_j_lo.next = a.2[2].to_bits();
            uut.a_j_hi.next = a.2[3].to_bits();
            uut.b_busy.next = b.0;
            uut.b_ready.next = b.1;
            uut.b_i_lo.next = b.2[0].to_bits();
            uut.b_i_hi.next = b.2[1].to_bits();
            uut.b_j_lo.next = b.2[2].to_bits();
            uut.b_j_hi.next = b.2[3].to_bits();
            cycle(&mut uut, |u| &mut u.clock);
            let got = (
                uut.busy.val(),
                uut.ready.val(),
                [
                    uut.i_lo.val().to_u64(),
                    uut.i_hi.val().to_u64(),
                    uut.j_lo.val().to_u64(),
                    uut.j_hi.val().to_u64(),
                ],
            );
            assert_eq!(got, join(a, b), "{a:?} {b:?}");
        }
    }
}
