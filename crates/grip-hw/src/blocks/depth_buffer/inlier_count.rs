//! The inlier pass's counts, `grip_model::likelihood::score_reference`: per covered centre of
//! the pass, `rendered`; an inlier when the observed depth is valid (not 0) and within
//! `epsilon` mm of the rendered one (`|z - z_obs| < epsilon`); per contour centre, `edges`, and
//! `edge_inliers` when it is also an inlier on an observed edge. The centre and its contour bit
//! are registered a clock (`take` with them) and counted with the observation word of that
//! clock, which comes [`super::OBS_LATENCY`] clocks after its address.
//!
//! Under the occlusion rule (`occlusion` high) a covered centre is *occluded* when the observed
//! depth is valid and at least `3 epsilon` nearer (`z_obs + 3 epsilon <= z`: something in front
//! of the object), and `rendered` and `edges` are the rule's denominators
//! ([`super::denominator::Denominator`]): the covered (contour) centres less the occluded ones,
//! never below a quarter of them. An occluded centre is never an inlier.

use super::denominator::Denominator;
use super::COUNT_BITS;
use grip_model::fixed::DEPTH_BITS;
use grip_model::likelihood::OCCLUSION_MARGIN;
use rust_hdl::prelude::*;

/// A depth difference, one bit above a depth word.
const DIFF_BITS: usize = DEPTH_BITS + 1;
/// The occlusion margin `3 epsilon`, two bits above a depth word.
const MARGIN_BITS: usize = DEPTH_BITS + 2;
const _: () = assert!(
    OCCLUSION_MARGIN == 3,
    "the margin is formed as epsilon + 2 epsilon"
);
// the difference's sign bit is written as a literal (the emitter names constants it cannot see)
const _: () = assert!(DIFF_BITS == 17);

#[derive(LogicBlock)]
pub struct InlierCount {
    pub clock: Signal<In, Clock>,
    /// Synchronous reset (active high): a centre taken is not counted.
    pub reset: Signal<In, Bit>,
    /// A pass starts: the counts go to 0.
    pub clear: Signal<In, Bit>,
    /// The inlier distance, mm (held).
    pub epsilon: Signal<In, Bits<DEPTH_BITS>>,
    /// The occlusion rule (held): occluded centres leave the denominators.
    pub occlusion: Signal<In, Bit>,
    /// A covered centre of the pass, its depth and its contour bit.
    pub take: Signal<In, Bit>,
    pub centre: Signal<In, Bits<DEPTH_BITS>>,
    pub contour: Signal<In, Bit>,
    /// The observation word of the centre taken a clock before: depth (0: no measurement) and
    /// edge bit.
    pub obs_depth: Signal<In, Bits<DEPTH_BITS>>,
    pub obs_edge: Signal<In, Bit>,
    /// The denominator of `I_r`: the covered centres (under the occlusion rule, the rule's).
    pub rendered: Signal<Out, Bits<COUNT_BITS>>,
    pub inliers: Signal<Out, Bits<COUNT_BITS>>,
    /// The denominator of `I_e`: the contour centres (as `rendered`).
    pub edges: Signal<Out, Bits<COUNT_BITS>>,
    pub edge_inliers: Signal<Out, Bits<COUNT_BITS>>,
    k_ok: DFF<Bit>,
    k_centre: DFF<Bits<DEPTH_BITS>>,
    k_contour: DFF<Bit>,
    diff: Signal<Local, Bits<DIFF_BITS>>,
    abs_diff: Signal<Local, Bits<DIFF_BITS>>,
    inlier: Signal<Local, Bit>,
    /// `3 epsilon`, registered (epsilon is held).
    margin: DFF<Bits<MARGIN_BITS>>,
    occluded: Signal<Local, Bit>,
    n_inliers: DFF<Bits<COUNT_BITS>>,
    n_edge_inliers: DFF<Bits<COUNT_BITS>>,
    den_rendered: Denominator,
    den_edges: Denominator,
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
            occlusion: Default::default(),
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
            margin: Default::default(),
            occluded: Default::default(),
            n_inliers: Default::default(),
            n_edge_inliers: Default::default(),
            den_rendered: Denominator::new(),
            den_edges: Denominator::new(),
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
            margin,
            n_inliers,
            n_edge_inliers
        );
        clock!(self, clock, den_rendered, den_edges);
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
        self.margin.d.next = bit_cast::<MARGIN_BITS, DEPTH_BITS>(self.epsilon.val())
            + (bit_cast::<MARGIN_BITS, DEPTH_BITS>(self.epsilon.val()) << 1);
        // z - z_obs >= 3 epsilon, with z_obs valid: the difference is not negative (its top
        // bit clear), so it fits the margin's width
        self.occluded.next = self.occlusion.val()
            & (self.obs_depth.val() != self.zero.val())
            & !self.diff.val().get_bit(16)
            & (bit_cast::<MARGIN_BITS, DIFF_BITS>(self.diff.val()) >= self.margin.q.val());
        if self.k_ok.q.val() {
            if self.inlier.val() {
                self.n_inliers.d.next = self.n_inliers.q.val() + self.one_c.val();
            }
            if self.k_contour.q.val() & self.inlier.val() & self.obs_edge.val() {
                self.n_edge_inliers.d.next = self.n_edge_inliers.q.val() + self.one_c.val();
            }
        }
        self.den_rendered.clear.next = self.clear.val();
        self.den_rendered.take.next = self.k_ok.q.val();
        self.den_rendered.occluded.next = self.occluded.val();
        self.den_edges.clear.next = self.clear.val();
        self.den_edges.take.next = self.k_ok.q.val() & self.k_contour.q.val();
        self.den_edges.occluded.next = self.occluded.val();
        if self.clear.val() {
            self.n_inliers.d.next = self.zero_c.val();
            self.n_edge_inliers.d.next = self.zero_c.val();
        }
        if self.reset.val() {
            self.k_ok.d.next = false;
        }
        self.rendered.next = self.den_rendered.den.val();
        self.inliers.next = self.n_inliers.q.val();
        self.edges.next = self.den_edges.den.val();
        self.edge_inliers.next = self.n_edge_inliers.q.val();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::cycle;
    use grip_model::likelihood::occlusion_denominator;
    use grip_model::stimulus::SplitMix64;

    /// A centre taken (depth, contour bit) and the observation word it meets.
    struct Centre {
        z: u16,
        contour: bool,
        obs: u16,
        edge: bool,
    }

    /// The model's four counts over the centres, by the rule of `score_reference`.
    fn model_counts(centres: &[Centre], epsilon: u16, occlusion: bool) -> [u64; 4] {
        let (mut all, mut hidden, mut contour, mut contour_hidden) = (0, 0, 0, 0);
        let (mut inliers, mut edge_inliers) = (0u64, 0u64);
        for c in centres {
            let inlier = c.obs != 0 && c.z.abs_diff(c.obs) < epsilon;
            let occluded = occlusion
                && c.obs != 0
                && i64::from(c.z) - i64::from(c.obs) >= 3 * i64::from(epsilon);
            all += 1;
            hidden += u32::from(occluded);
            inliers += u64::from(inlier);
            if c.contour {
                contour += 1;
                contour_hidden += u32::from(occluded);
                edge_inliers += u64::from(inlier && c.edge);
            }
        }
        [
            u64::from(occlusion_denominator(all, hidden)),
            inliers,
            u64::from(occlusion_denominator(contour, contour_hidden)),
            edge_inliers,
        ]
    }

    /// Random centres (covered or not taken, contour or not) against random observations
    /// (holes, edges, depths at and around epsilon and around three epsilons in front), under
    /// both rules: after each stretch the four counts equal the model's over the centres
    /// taken; a clear starts from 0.
    #[test]
    fn the_counts_are_the_models() {
        let mut rng = SplitMix64::new(41);
        let mut uut = InlierCount::new();
        uut.connect_all();
        for stretch in 0..60 {
            let occlusion = stretch % 2 == 1;
            let epsilon = (rng.next_u64() % 30) as u16;
            uut.epsilon.next = u64::from(epsilon).to_bits();
            uut.occlusion.next = occlusion;
            uut.clear.next = true;
            cycle(&mut uut, |u| &mut u.clock);
            uut.clear.next = false;
            let mut taken = Vec::new();
            let mut pending: Option<(bool, u16, bool)> = None;
            for _ in 0..200 {
                let take = !rng.next_u64().is_multiple_of(4);
                let centre = 1 + (rng.next_u64() % 60) as u16 + 1000;
                let contour = rng.next_u64().is_multiple_of(3);
                let obs = match rng.next_u64() % 6 {
                    0 => 0,
                    // around three epsilons in front of the centre (1,001..=1,060)
                    1 => 1000 - 3 * epsilon.min(300) + (rng.next_u64() % 70) as u16,
                    2 => 1 + (rng.next_u64() % 900) as u16,
                    _ => 1000 + (rng.next_u64() % 62) as u16,
                };
                let edge = rng.next_u64().is_multiple_of(2);
                // the centre taken a clock ago meets this clock's observation
                if let Some((true, z, contour)) = pending {
                    taken.push(Centre {
                        z,
                        contour,
                        obs,
                        edge,
                    });
                }
                uut.take.next = take;
                uut.centre.next = u64::from(centre).to_bits();
                uut.contour.next = contour;
                uut.obs_depth.next = u64::from(obs).to_bits();
                uut.obs_edge.next = edge;
                cycle(&mut uut, |u| &mut u.clock);
                pending = Some((take, centre, contour));
            }
            // the last centre's count: one more clock with its observation (a hole)
            uut.take.next = false;
            uut.obs_depth.next = 0u64.to_bits();
            if let Some((true, z, contour)) = pending {
                taken.push(Centre {
                    z,
                    contour,
                    obs: 0,
                    edge: false,
                });
            }
            cycle(&mut uut, |u| &mut u.clock);
            let got = [
                uut.rendered.val().to_u64(),
                uut.inliers.val().to_u64(),
                uut.edges.val().to_u64(),
                uut.edge_inliers.val().to_u64(),
            ];
            let want = model_counts(&taken, epsilon, occlusion);
            assert_eq!(got, want, "epsilon {epsilon}, occlusion {occlusion}");
            if occlusion {
                let paper = model_counts(&taken, epsilon, false);
                assert!(want[0] < paper[0], "the stretch has occluded centres");
            }
        }
    }
}
