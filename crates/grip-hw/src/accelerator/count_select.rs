//! The weighed core's counts: the four counts of the core the one-hot `sel` picks, registered
//! for the weight unit. The select is an AND-OR over `sel`, loaded every clock: as a priority
//! chain of enables it hung a decode of `sel` on the enable of all 84 registers (the weight
//! unit reads them only at its start, a clock after the select is set).

use crate::blocks::weight_unit::COUNT_BITS;
use crate::construct::defaults;
use rust_hdl::prelude::*;

#[derive(LogicBlock)]
pub struct CountSelect {
    pub clock: Signal<In, Clock>,
    /// One-hot core select.
    pub sel: Vec<Signal<In, Bit>>,
    /// Per core: its pass's counts.
    pub rendered: Vec<Signal<In, Bits<COUNT_BITS>>>,
    pub inliers: Vec<Signal<In, Bits<COUNT_BITS>>>,
    pub edges: Vec<Signal<In, Bits<COUNT_BITS>>>,
    pub edge_inliers: Vec<Signal<In, Bits<COUNT_BITS>>>,
    /// The selected core's counts, as they were a clock earlier.
    pub picked_rendered: Signal<Out, Bits<COUNT_BITS>>,
    pub picked_inliers: Signal<Out, Bits<COUNT_BITS>>,
    pub picked_edges: Signal<Out, Bits<COUNT_BITS>>,
    pub picked_edge_inliers: Signal<Out, Bits<COUNT_BITS>>,
    c_rendered: DFF<Bits<COUNT_BITS>>,
    c_inliers: DFF<Bits<COUNT_BITS>>,
    c_edges: DFF<Bits<COUNT_BITS>>,
    c_edge_inliers: DFF<Bits<COUNT_BITS>>,
    /// The AND-OR's running terms: entry `i` ors the counts of the selected core among 0..=i.
    or_rendered: Vec<Signal<Local, Bits<COUNT_BITS>>>,
    or_inliers: Vec<Signal<Local, Bits<COUNT_BITS>>>,
    or_edges: Vec<Signal<Local, Bits<COUNT_BITS>>>,
    or_edge_inliers: Vec<Signal<Local, Bits<COUNT_BITS>>>,
    zero: Constant<Bits<COUNT_BITS>>,
}

impl CountSelect {
    pub fn new(cores: usize) -> Self {
        CountSelect {
            clock: Default::default(),
            sel: defaults(cores),
            rendered: defaults(cores),
            inliers: defaults(cores),
            edges: defaults(cores),
            edge_inliers: defaults(cores),
            picked_rendered: Default::default(),
            picked_inliers: Default::default(),
            picked_edges: Default::default(),
            picked_edge_inliers: Default::default(),
            c_rendered: Default::default(),
            c_inliers: Default::default(),
            c_edges: Default::default(),
            c_edge_inliers: Default::default(),
            or_rendered: defaults(cores),
            or_inliers: defaults(cores),
            or_edges: defaults(cores),
            or_edge_inliers: defaults(cores),
            zero: Constant::new(0u64.to_bits()),
        }
    }
}

impl Logic for CountSelect {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clock, c_rendered, c_inliers, c_edges, c_edge_inliers);
        self.or_rendered[0].next = self.zero.val();
        self.or_inliers[0].next = self.zero.val();
        self.or_edges[0].next = self.zero.val();
        self.or_edge_inliers[0].next = self.zero.val();
        if self.sel[0].val() {
            self.or_rendered[0].next = self.rendered[0].val();
            self.or_inliers[0].next = self.inliers[0].val();
            self.or_edges[0].next = self.edges[0].val();
            self.or_edge_inliers[0].next = self.edge_inliers[0].val();
        }
        for i in 1..self.sel.len() {
            self.or_rendered[i].next = self.or_rendered[i - 1].val();
            self.or_inliers[i].next = self.or_inliers[i - 1].val();
            self.or_edges[i].next = self.or_edges[i - 1].val();
            self.or_edge_inliers[i].next = self.or_edge_inliers[i - 1].val();
            if self.sel[i].val() {
                self.or_rendered[i].next = self.or_rendered[i - 1].val() | self.rendered[i].val();
                self.or_inliers[i].next = self.or_inliers[i - 1].val() | self.inliers[i].val();
                self.or_edges[i].next = self.or_edges[i - 1].val() | self.edges[i].val();
                self.or_edge_inliers[i].next =
                    self.or_edge_inliers[i - 1].val() | self.edge_inliers[i].val();
            }
        }
        for i in 0..self.sel.len() {
            // the last entry's terms (a loop: the kernel knows no `len() - 1` index)
            self.c_rendered.d.next = self.or_rendered[i].val();
            self.c_inliers.d.next = self.or_inliers[i].val();
            self.c_edges.d.next = self.or_edges[i].val();
            self.c_edge_inliers.d.next = self.or_edge_inliers[i].val();
        }
        self.picked_rendered.next = self.c_rendered.q.val();
        self.picked_inliers.next = self.c_inliers.q.val();
        self.picked_edges.next = self.c_edges.q.val();
        self.picked_edge_inliers.next = self.c_edge_inliers.q.val();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::cycle;
    use grip_model::stimulus::SplitMix64;

    /// Every output bit against the counts of the selected core a clock before, for each core
    /// selected in turn on random counts (and no core selected: zeros).
    #[test]
    fn the_selected_core_s_counts_come_a_clock_later() {
        let cores = 5;
        let mut uut = CountSelect::new(cores);
        uut.connect_all();
        let mut rng = SplitMix64::new(21);
        let mask = (1u64 << COUNT_BITS) - 1;
        let mut want = [0u64; 4];
        for step in 0..200 {
            let pick = step % (cores + 1);
            let counts: Vec<[u64; 4]> = (0..cores)
                .map(|_| [0; 4].map(|_: u64| rng.next_u64() & mask))
                .collect();
            for (i, c) in counts.iter().enumerate() {
                uut.sel[i].next = i == pick;
                uut.rendered[i].next = c[0].to_bits();
                uut.inliers[i].next = c[1].to_bits();
                uut.edges[i].next = c[2].to_bits();
                uut.edge_inliers[i].next = c[3].to_bits();
            }
            cycle(&mut uut, |u| &mut u.clock);
            let got = [
                uut.picked_rendered.val().to_u64(),
                uut.picked_inliers.val().to_u64(),
                uut.picked_edges.val().to_u64(),
                uut.picked_edge_inliers.val().to_u64(),
            ];
            want = counts.get(pick).copied().unwrap_or([0; 4]);
            assert_eq!(got, want, "core {pick} of {cores}");
        }
        assert_ne!(want, [0; 4]);
    }
}
