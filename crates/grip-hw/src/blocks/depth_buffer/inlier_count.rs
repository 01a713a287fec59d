//! The inlier pass's counts, `grip_model::likelihood::score_reference`: per covered centre of
//! the pass, `rendered`; an inlier when the observed depth is valid (not 0) and within
//! `epsilon` mm of the rendered one (`|z - z_obs| < epsilon`); per contour centre, `edges`, and
//! `edge_inliers` when it is also an inlier on an observed edge. The centre and its contour bit
//! are registered a clock (`take` with them) and counted with the observation word of that
//! clock, which comes [`super::OBS_LATENCY`] clocks after its address.

use super::COUNT_BITS;
use grip_model::fixed::DEPTH_BITS;
use rust_hdl::prelude::*;

/// A depth difference, one bit above a depth word.
const DIFF_BITS: usize = DEPTH_BITS + 1;

#[derive(LogicBlock)]
pub struct InlierCount {
    pub clock: Signal<In, Clock>,
    /// Synchronous reset (active high): a centre taken is not counted.
    pub reset: Signal<In, Bit>,
    /// A pass starts: the counts go to 0.
    pub clear: Signal<In, Bit>,
    /// The inlier distance, mm (held).
    pub epsilon: Signal<In, Bits<DEPTH_BITS>>,
    /// A covered centre of the pass, its depth and its contour bit.
    pub take: Signal<In, Bit>,
    pub centre: Signal<In, Bits<DEPTH_BITS>>,
    pub contour: Signal<In, Bit>,
    /// The observation word of the centre taken a clock before: depth (0: no measurement) and
    /// edge bit.
    pub obs_depth: Signal<In, Bits<DEPTH_BITS>>,
    pub obs_edge: Signal<In, Bit>,
    pub rendered: Signal<Out, Bits<COUNT_BITS>>,
    pub inliers: Signal<Out, Bits<COUNT_BITS>>,
    pub edges: Signal<Out, Bits<COUNT_BITS>>,
    pub edge_inliers: Signal<Out, Bits<COUNT_BITS>>,
    k_ok: DFF<Bit>,
    k_centre: DFF<Bits<DEPTH_BITS>>,
    k_contour: DFF<Bit>,
    diff: Signal<Local, Bits<DIFF_BITS>>,
    abs_diff: Signal<Local, Bits<DIFF_BITS>>,
    inlier: Signal<Local, Bit>,
    n_rendered: DFF<Bits<COUNT_BITS>>,
    n_inliers: DFF<Bits<COUNT_BITS>>,
    n_edges: DFF<Bits<COUNT_BITS>>,
    n_edge_inliers: DFF<Bits<COUNT_BITS>>,
    zero: Constant<Bits<DEPTH_BITS>>,
    zero_diff: Constant<Bits<DIFF_BITS>>,
    one_c: Constant<Bits<COUNT_BITS>>,
    zero_c: Constant<Bits<COUNT_BITS>>,
}

impl Default for InlierCount {
    fn default() -> Self {
        Self::new()
    }
}

impl InlierCount {
    pub fn new() -> Self {
        InlierCount {
            clock: Default::default(),
            reset: Default::default(),
            clear: Default::default(),
            epsilon: Default::default(),
            take: Default::default(),
            centre: Default::default(),
            contour: Default::default(),
            obs_depth: Default::default(),
            obs_edge: Default::default(),
            rendered: Default::default(),
            inliers: Default::default(),
            edges: Default::default(),
            edge_inliers: Default::default(),
            k_ok: Default::default(),
            k_centre: Default::default(),
            k_contour: Default::default(),
            diff: Default::default(),
            abs_diff: Default::default(),
            inlier: Default::default(),
            n_rendered: Default::default(),
            n_inliers: Default::default(),
            n_edges: Default::default(),
            n_edge_inliers: Default::default(),
            zero: Constant::new(0u64.to_bits()),
            zero_diff: Constant::new(0u64.to_bits()),
            one_c: Constant::new(1u64.to_bits()),
            zero_c: Constant::new(0u64.to_bits()),
        }
    }
}

impl Logic for InlierCount {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self,
            clock,
            k_ok,
            k_centre,
            k_contour,
            n_rendered,
            n_inliers,
            n_edges,
            n_edge_inliers
        );
        self.k_ok.d.next = self.take.val();
        self.k_centre.d.next = self.centre.val();
        self.k_contour.d.next = self.contour.val();
        self.diff.next = bit_cast::<DIFF_BITS, DEPTH_BITS>(self.k_centre.q.val())
            - bit_cast::<DIFF_BITS, DEPTH_BITS>(self.obs_depth.val());
        if self.diff.val().get_bit(16) {
            self.abs_diff.next = self.zero_diff.val() - self.diff.val();
        } else {
            self.abs_diff.next = self.diff.val();
        }
        self.inlier.next = (self.obs_depth.val() != self.zero.val())
            & (self.abs_diff.val() < bit_cast::<DIFF_BITS, DEPTH_BITS>(self.epsilon.val()));
        if self.k_ok.q.val() {
            self.n_rendered.d.next = self.n_rendered.q.val() + self.one_c.val();
            if self.inlier.val() {
                self.n_inliers.d.next = self.n_inliers.q.val() + self.one_c.val();
            }
            if self.k_contour.q.val() {
                self.n_edges.d.next = self.n_edges.q.val() + self.one_c.val();
                if self.inlier.val() & self.obs_edge.val() {
                    self.n_edge_inliers.d.next = self.n_edge_inliers.q.val() + self.one_c.val();
                }
            }
        }
        if self.clear.val() {
            self.n_rendered.d.next = self.zero_c.val();
            self.n_inliers.d.next = self.zero_c.val();
            self.n_edges.d.next = self.zero_c.val();
            self.n_edge_inliers.d.next = self.zero_c.val();
        }
        if self.reset.val() {
            self.k_ok.d.next = false;
        }
        self.rendered.next = self.n_rendered.q.val();
        self.inliers.next = self.n_inliers.q.val();
        self.edges.next = self.n_edges.q.val();
        self.edge_inliers.next = self.n_edge_inliers.q.val();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::cycle;
    use grip_model::stimulus::SplitMix64;

    /// Random centres (covered or not taken, contour or not) against random observations
    /// (holes, edges, depths at and around epsilon): after each stretch the four counts equal
    /// the model's rule summed over the centres taken; a clear starts from 0.
    #[test]
    fn the_counts_are_the_models() {
        let mut rng = SplitMix64::new(41);
        let mut uut = InlierCount::new();
        uut.connect_all();
        for _ in 0..30 {
            let epsilon = (rng.next_u64() % 30) as u16;
            uut.epsilon.next = u64::from(epsilon).to_bits();
            uut.clear.next = true;
            cycle(&mut uut, |u| &mut u.clock);
            uut.clear.next = false;
            let mut want = [0u64; 4];
            let mut pending: Option<(bool, u16, bool)> = None;
            for _ in 0..200 {
                let take = !rng.next_u64().is_multiple_of(4);
                let centre = 1 + (rng.next_u64() % 60) as u16 + 1000;
                let contour = rng.next_u64().is_multiple_of(3);
                let obs = match rng.next_u64() % 5 {
                    0 => 0,
                    _ => 1000 + (rng.next_u64() % 62) as u16,
                };
                let edge = rng.next_u64().is_multiple_of(2);
                // the centre taken a clock ago meets this clock's observation
                if let Some((t, z, c)) = pending {
                    if t {
                        let inlier = obs != 0 && z.abs_diff(obs) < epsilon;
                        want[0] += 1;
                        want[1] += u64::from(inlier);
                        if c {
                            want[2] += 1;
                            want[3] += u64::from(inlier && edge);
                        }
                    }
                }
                uut.take.next = take;
                uut.centre.next = u64::from(centre).to_bits();
                uut.contour.next = contour;
                uut.obs_depth.next = u64::from(obs).to_bits();
                uut.obs_edge.next = edge;
                cycle(&mut uut, |u| &mut u.clock);
                pending = Some((take, centre, contour));
            }
            // the last centre's count: one more clock with its observation
            uut.take.next = false;
            uut.obs_depth.next = 0u64.to_bits();
            if let Some((true, _, _)) = pending {
                want[0] += 1;
                if pending.is_some_and(|p| p.2) {
                    want[2] += 1;
                }
            }
            cycle(&mut uut, |u| &mut u.clock);
            let got = [
                uut.rendered.val().to_u64(),
                uut.inliers.val().to_u64(),
                uut.edges.val().to_u64(),
                uut.edge_inliers.val().to_u64(),
            ];
            assert_eq!(got, want, "epsilon {epsilon}");
        }
    }
}
