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

use crate::construct::defaults;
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

/// The round's union tree over the cores: each core's state into a leaf (idle leaves past the
/// last core, up to a power of two), two children into each node, the root the state of all of
/// them [`union_levels`] clocks later. A core is `ready` when it is idle or waits at its pass.
#[derive(LogicBlock)]
pub struct RoundUnion {
    pub clock: Signal<In, Clock>,
    /// Per core: busy, waiting at its pass, and its fragment box.
    pub busy: Vec<Signal<In, Bit>>,
    pub waits: Vec<Signal<In, Bit>>,
    pub i_lo: Vec<Signal<In, Bits<BOUND_BITS>>>,
    pub i_hi: Vec<Signal<In, Bits<BOUND_BITS>>>,
    pub j_lo: Vec<Signal<In, Bits<BOUND_BITS>>>,
    pub j_hi: Vec<Signal<In, Bits<BOUND_BITS>>>,
    /// The root: every core together, as they were [`union_levels`] clocks earlier.
    pub root_busy: Signal<Out, Bit>,
    pub root_ready: Signal<Out, Bit>,
    pub root_i_lo: Signal<Out, Bits<BOUND_BITS>>,
    pub root_i_hi: Signal<Out, Bits<BOUND_BITS>>,
    pub root_j_lo: Signal<Out, Bits<BOUND_BITS>>,
    pub root_j_hi: Signal<Out, Bits<BOUND_BITS>>,
    /// The leaves, a power of two of them (`docs/accelerator.md`, "The round's union").
    leaf_busy: Vec<Signal<Local, Bit>>,
    leaf_ready: Vec<Signal<Local, Bit>>,
    leaf_i_lo: Vec<Signal<Local, Bits<BOUND_BITS>>>,
    leaf_i_hi: Vec<Signal<Local, Bits<BOUND_BITS>>>,
    leaf_j_lo: Vec<Signal<Local, Bits<BOUND_BITS>>>,
    leaf_j_hi: Vec<Signal<Local, Bits<BOUND_BITS>>>,
    /// The tree in heap order: entry `h - 1` is node `h`, whose children are nodes `2h` and
    /// `2h + 1` (the leaves, for the last half); entry 0 is the root.
    node: Vec<BoxUnionNode>,
    zero: Constant<Bits<BOUND_BITS>>,
}

impl RoundUnion {
    pub fn new(cores: usize) -> Self {
        let leaves = 1 << union_levels(cores);
        RoundUnion {
            clock: Default::default(),
            busy: defaults(cores),
            waits: defaults(cores),
            i_lo: defaults(cores),
            i_hi: defaults(cores),
            j_lo: defaults(cores),
            j_hi: defaults(cores),
            root_busy: Default::default(),
            root_ready: Default::default(),
            root_i_lo: Default::default(),
            root_i_hi: Default::default(),
            root_j_lo: Default::default(),
            root_j_hi: Default::default(),
            leaf_busy: defaults(leaves),
            leaf_ready: defaults(leaves),
            leaf_i_lo: defaults(leaves),
            leaf_i_hi: defaults(leaves),
            leaf_j_lo: defaults(leaves),
            leaf_j_hi: defaults(leaves),
            node: defaults(leaves - 1),
            zero: Constant::new(0u64.to_bits()),
        }
    }
}

impl Logic for RoundUnion {
    #[hdl_gen]
    fn update(&mut self) {
        for h in 0..self.node.len() {
            self.node[h].clock.next = self.clock.val();
        }
        for i in 0..self.busy.len() {
            self.leaf_busy[i].next = self.busy[i].val();
            self.leaf_ready[i].next = !self.busy[i].val() | self.waits[i].val();
            self.leaf_i_lo[i].next = self.i_lo[i].val();
            self.leaf_i_hi[i].next = self.i_hi[i].val();
            self.leaf_j_lo[i].next = self.j_lo[i].val();
            self.leaf_j_hi[i].next = self.j_hi[i].val();
        }
        for i in self.busy.len()..self.leaf_busy.len() {
            self.leaf_busy[i].next = false;
            self.leaf_ready[i].next = true;
            self.leaf_i_lo[i].next = self.zero.val();
            self.leaf_i_hi[i].next = self.zero.val();
            self.leaf_j_lo[i].next = self.zero.val();
            self.leaf_j_hi[i].next = self.zero.val();
        }
        // the last half of the nodes take the leaves: node h the leaves 2h - p and 2h - p + 1
        // (p the leaf count; the one-pass loop names it for the Verilog generator's indices)
        for p in self.leaf_busy.len()..(self.leaf_busy.len() + 1) {
            for h in (self.leaf_busy.len() / 2)..self.leaf_busy.len() {
                self.node[h - 1].a_busy.next = self.leaf_busy[2 * h - p].val();
                self.node[h - 1].a_ready.next = self.leaf_ready[2 * h - p].val();
                self.node[h - 1].a_i_lo.next = self.leaf_i_lo[2 * h - p].val();
                self.node[h - 1].a_i_hi.next = self.leaf_i_hi[2 * h - p].val();
                self.node[h - 1].a_j_lo.next = self.leaf_j_lo[2 * h - p].val();
                self.node[h - 1].a_j_hi.next = self.leaf_j_hi[2 * h - p].val();
                self.node[h - 1].b_busy.next = self.leaf_busy[2 * h - p + 1].val();
                self.node[h - 1].b_ready.next = self.leaf_ready[2 * h - p + 1].val();
                self.node[h - 1].b_i_lo.next = self.leaf_i_lo[2 * h - p + 1].val();
                self.node[h - 1].b_i_hi.next = self.leaf_i_hi[2 * h - p + 1].val();
                self.node[h - 1].b_j_lo.next = self.leaf_j_lo[2 * h - p + 1].val();
                self.node[h - 1].b_j_hi.next = self.leaf_j_hi[2 * h - p + 1].val();
            }
        }
        for h in 1..(self.leaf_busy.len() / 2) {
            self.node[h - 1].a_busy.next = self.node[2 * h - 1].busy.val();
            self.node[h - 1].a_ready.next = self.node[2 * h - 1].ready.val();
            self.node[h - 1].a_i_lo.next = self.node[2 * h - 1].i_lo.val();
            self.node[h - 1].a_i_hi.next = self.node[2 * h - 1].i_hi.val();
            self.node[h - 1].a_j_lo.next = self.node[2 * h - 1].j_lo.val();
            self.node[h - 1].a_j_hi.next = self.node[2 * h - 1].j_hi.val();
            self.node[h - 1].b_busy.next = self.node[2 * h].busy.val();
            self.node[h - 1].b_ready.next = self.node[2 * h].ready.val();
            self.node[h - 1].b_i_lo.next = self.node[2 * h].i_lo.val();
            self.node[h - 1].b_i_hi.next = self.node[2 * h].i_hi.val();
            self.node[h - 1].b_j_lo.next = self.node[2 * h].j_lo.val();
            self.node[h - 1].b_j_hi.next = self.node[2 * h].j_hi.val();
        }
        self.root_busy.next = self.node[0].busy.val();
        self.root_ready.next = self.node[0].ready.val();
        self.root_i_lo.next = self.node[0].i_lo.val();
        self.root_i_hi.next = self.node[0].i_hi.val();
        self.root_j_lo.next = self.node[0].j_lo.val();
        self.root_j_hi.next = self.node[0].j_hi.val();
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

    /// Every output bit of the rust-hdl tree against the model's fold over the cores (in
    /// pairs, idle leaves past the last core), `union_levels` clocks after the cores' states,
    /// for 1, 3 and 5 cores.
    #[test]
    fn the_tree_registers_the_union_of_every_core() {
        let idle: GroupState = (false, true, [0; 4]);
        let mut rng = SplitMix64::new(12);
        for cores in [1, 3, 5] {
            let mut uut = RoundUnion::new(cores);
            uut.connect_all();
            let levels = union_levels(cores);
            let mut history: Vec<GroupState> = Vec::new();
            for _ in 0..300 {
                let states: Vec<(bool, bool, [u64; 4])> = (0..cores)
                    .map(|_| {
                        let bits = rng.next_u64();
                        let bound = |k: u32| (bits >> (11 * k + 2)) & 0x7FF;
                        (bits & 1 == 1, bits & 2 == 2, [0, 1, 2, 3].map(bound))
                    })
                    .collect();
                let mut level: Vec<GroupState> = states
                    .iter()
                    .map(|&(busy, waits, b)| (busy, !busy || waits, b))
                    .chain(std::iter::repeat(idle))
                    .take(1 << levels)
                    .collect();
                while level.len() > 1 {
                    level = level.chunks(2).map(|p| join(p[0], p[1])).collect();
                }
                history.push(level[0]);
                for (i, &(busy, waits, b)) in states.iter().enumerate() {
                    uut.busy[i].next = busy;
                    uut.waits[i].next = waits;
                    uut.i_lo[i].next = b[0].to_bits();
                    uut.i_hi[i].next = b[1].to_bits();
                    uut.j_lo[i].next = b[2].to_bits();
                    uut.j_hi[i].next = b[3].to_bits();
                }
                cycle(&mut uut, |u| &mut u.clock);
                if history.len() >= levels {
                    let want = history[history.len() - levels];
                    let got = (
                        uut.root_busy.val(),
                        uut.root_ready.val(),
                        [
                            uut.root_i_lo.val().to_u64(),
                            uut.root_i_hi.val().to_u64(),
                            uut.root_j_lo.val().to_u64(),
                            uut.root_j_hi.val().to_u64(),
                        ],
                    );
                    assert_eq!(got, want, "{cores} cores");
                }
            }
        }
    }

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
