//! Inlier ratios (paper eqs. 4-5) and the sample weight (eq. 7).
//!
//! The raster core streams the observation past the rendered frame and counts, over the frame:
//! - `rendered`: covered pixels (|r|),
//! - `inliers`: covered pixels whose observed depth is non-zero and within epsilon:
//!   `|z_r - z_o| < epsilon` (strict, eq. 4),
//! - `edges`: rendered contour pixels ([`crate::edges::is_contour`]),
//! - `edge_inliers`: contour pixels where the observed edge bit is set and the depth is an inlier.
//!
//! With [`Likelihood::Occlusion`] a covered pixel whose observed depth is non-zero and nearer
//! than the rendered one by [`OCCLUSION_MARGIN`] epsilons or more (`z_o + 3 epsilon <= z_r`:
//! something in front of the object) is *occluded*. `rendered` becomes the covered pixels less
//! the occluded ones, but never less than a quarter of the covered pixels
//! ([`OCCLUSION_FLOOR_SHIFT`]); `edges` likewise over the contour pixels. An occluded pixel is
//! never an inlier, so `inliers` and `edge_inliers` are the same under both rules.
//!
//! Ratios are `floor(2^16 num / den)` (Q1.16), 0 when the denominator is 0 (saturated at 1.0, which
//! only inconsistent counts with `num > den` could exceed). The weight is
//! `w = (a_box c + a_r I_r + a_e I_e + 2^15) >> 16` with Q1.16 alphas summing to exactly 1.0, so
//! `w <= 1.0` (the result saturates at 1.0, which only alphas summing to more than 1 could exceed). The planar term I_p of eq. 7 is not implemented: a_p must be 0.

use crate::camera::Frame;
use crate::edges::is_contour;
use crate::error::InputError;
use crate::fixed::{ratio_q16, unit_to_ratio_bits, RATIO_FRAC, RATIO_ONE};
use crate::raster::DepthFrame;

/// Default inlier distance epsilon, mm.
pub const DEFAULT_EPSILON_MM: u16 = 10;

/// The observation of one image: depth in mm (0 = no data) and the observed edge bits.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Observation {
    pub width: u32,
    pub height: u32,
    pub depth: Vec<u16>,
    pub edges: Vec<bool>,
}

impl Observation {
    /// The observation with no depth and no edge outside the window `(u_lo, v_lo, u_hi, v_hi)`
    /// (exclusive upper bounds): a covered pixel outside it is never an inlier.
    pub fn keep_window(&self, (u_lo, v_lo, u_hi, v_hi): (u32, u32, u32, u32)) -> Observation {
        let mut out = self.clone();
        for v in 0..self.height {
            for u in 0..self.width {
                if !(u_lo..u_hi).contains(&u) || !(v_lo..v_hi).contains(&v) {
                    let o = (v * self.width + u) as usize;
                    out.depth[o] = 0;
                    out.edges[o] = false;
                }
            }
        }
        out
    }

    /// An observation from a full depth image (mm, 0 = no data) with its eq. 6 edge map at the
    /// default smoothness threshold.
    pub fn from_depth(cam: &crate::camera::Camera, depth: Vec<u16>) -> Observation {
        let theta = crate::edges::smoothness_q16(crate::edges::DEFAULT_SMOOTHNESS)
            .expect("default is valid");
        let edges = crate::edges::observed_edges(&depth, &cam.quantize(), theta);
        Observation {
            width: cam.width,
            height: cam.height,
            depth,
            edges,
        }
    }
}

/// The four counts the weight needs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Counts {
    pub rendered: u32,
    pub inliers: u32,
    pub edges: u32,
    pub edge_inliers: u32,
}

impl Counts {
    /// I_r and I_e in Q1.16.
    pub fn ratios_q16(&self) -> (u32, u32) {
        (
            ratio_q16(self.inliers, self.rendered),
            ratio_q16(self.edge_inliers, self.edges),
        )
    }
    /// I_r and I_e as floats (the float twin's ratios).
    pub fn ratios_f64(&self) -> (f64, f64) {
        let r = |a: u32, b: u32| {
            if b == 0 {
                0.0
            } else {
                f64::from(a) / f64::from(b)
            }
        };
        (
            r(self.inliers, self.rendered),
            r(self.edge_inliers, self.edges),
        )
    }
}

/// Which rendered pixels the inlier ratios divide by.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Likelihood {
    /// Eq. 5 as the paper writes it: every rendered pixel (and every contour pixel).
    #[default]
    Paper,
    /// The rendered pixels less the occluded ones: an observed surface in front of the rendered
    /// one is not evidence against the pose.
    Occlusion,
}

impl Likelihood {
    pub fn parse(s: &str) -> Result<Likelihood, InputError> {
        match s {
            "paper" => Ok(Likelihood::Paper),
            "occlusion" => Ok(Likelihood::Occlusion),
            _ => Err(InputError::new(format!(
                "--likelihood '{s}': expected paper or occlusion"
            ))),
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Likelihood::Paper => "paper",
            Likelihood::Occlusion => "occlusion",
        }
    }
}

/// Scoring thresholds and rule.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ScoreParams {
    pub epsilon_mm: u16,
    pub depth_step_mm: u16,
    pub likelihood: Likelihood,
}

impl Default for ScoreParams {
    fn default() -> Self {
        ScoreParams {
            epsilon_mm: DEFAULT_EPSILON_MM,
            depth_step_mm: crate::edges::DEFAULT_DEPTH_STEP_MM,
            likelihood: Likelihood::Paper,
        }
    }
}

/// The occlusion rule's margin, in epsilons: a pixel is occluded when the observation lies this
/// many epsilons or more in front of the rendered surface. Nearer than that, an observation in
/// front counts against the pose as under the paper's rule, so a pose sunk a little behind the
/// observed surface is not free (with one epsilon it would be: every pixel an inlier or left out).
pub const OCCLUSION_MARGIN: u32 = 3;

/// The occlusion rule's floor: a denominator is never below this share of its pixels,
/// `all >> OCCLUSION_FLOOR_SHIFT` (a quarter). Without it a pose hidden all but for a few pixels
/// that happen to match would score 1.0.
pub const OCCLUSION_FLOOR_SHIFT: u32 = 2;

/// A covered pixel of rendered depth `z` is occluded: the rule is the occlusion rule
/// (`occlusion`) and the observation `zo` lies `margin` ([`OCCLUSION_MARGIN`] epsilons) or more
/// in front of it. Branch-free, for the scorer's inner loop.
#[inline]
fn occluded(occlusion: bool, margin: u32, z: u16, zo: u16) -> bool {
    occlusion & (zo != 0) & (u32::from(zo) + margin <= u32::from(z))
}

/// A denominator of the occlusion rule: `all` pixels (rendered or contour), `hidden` of them
/// occluded.
pub fn occlusion_denominator(all: u32, hidden: u32) -> u32 {
    (all - hidden).max(all >> OCCLUSION_FLOOR_SHIFT)
}

/// Count inliers of a rendered frame against the observation. The frame must lie inside the
/// observation (guaranteed by [`Frame::new`] for the same camera). Same result as
/// [`score_reference`]; interior pixels take a branch-free path.
pub fn score(rendered: &DepthFrame, frame: &Frame, obs: &Observation, p: &ScoreParams) -> Counts {
    let mut c = Counts::default();
    let Some((_, _, j_lo, j_hi)) = rendered.bounds else {
        return c;
    };
    let size = rendered.size;
    let s = size as usize;
    let ow = obs.width as usize;
    let depth = &rendered.depth;
    let step = u32::from(p.depth_step_mm);
    let eps = p.epsilon_mm;
    let occlusion = p.likelihood == Likelihood::Occlusion;
    let margin = OCCLUSION_MARGIN * u32::from(eps);
    // the occluded pixels and contour pixels (none under the paper's rule)
    let mut hidden = (0u32, 0u32);
    let plain = |i: u32, j: u32, o: usize, c: &mut Counts, hidden: &mut (u32, u32)| {
        let z = depth[(j * size + i) as usize];
        if z == 0 {
            return;
        }
        let inlier = obs.depth[o] != 0 && z.abs_diff(obs.depth[o]) < eps;
        let contour = is_contour(depth, size, i, j, p.depth_step_mm);
        let hid = occluded(occlusion, margin, z, obs.depth[o]);
        c.rendered += 1;
        c.inliers += u32::from(inlier);
        c.edges += u32::from(contour);
        c.edge_inliers += u32::from(contour && inlier && obs.edges[o]);
        hidden.0 += u32::from(hid);
        hidden.1 += u32::from(contour && hid);
    };
    for j in j_lo..=j_hi {
        let orow = (frame.v0 + j) as usize * ow + frame.u0 as usize;
        let (lo, hi) = rendered.spans[j as usize];
        if lo > hi {
            continue;
        }
        let (lo, hi) = (u32::from(lo), u32::from(hi));
        // frame-border pixels take the plain rule, the rest a branch-free path over slices
        let (flo, fhi) = (lo.max(1), hi.min(size.saturating_sub(2)));
        if j == 0 || j + 1 >= size || flo > fhi {
            for i in lo..=hi {
                plain(i, j, orow + i as usize, &mut c, &mut hidden);
            }
            continue;
        }
        for i in (lo..flo).chain(fhi + 1..=hi) {
            plain(i, j, orow + i as usize, &mut c, &mut hidden);
        }
        let (a, b) = (flo as usize, fhi as usize);
        let row = j as usize * s;
        let mid = &depth[row + a - 1..=row + b + 1];
        let up = &depth[row - s + a..=row - s + b];
        let down = &depth[row + s + a..=row + s + b];
        let od = &obs.depth[orow + a..=orow + b];
        let oe = &obs.edges[orow + a..=orow + b];
        let (mut n_r, mut n_i, mut n_e, mut n_ei) = (0u32, 0u32, 0u32, 0u32);
        let (mut n_h, mut n_he) = (0u32, 0u32);
        for (k, (((&u, &d), &zo), &e)) in up.iter().zip(down).zip(od).zip(oe).enumerate() {
            let z = mid[k + 1];
            let covered = z != 0;
            let lim = u32::from(z) + step;
            // a neighbour is far when uncovered (0 - 1 wraps to u32::MAX) or deeper than z + step
            let far = |q: u16| u32::from(q).wrapping_sub(1) >= lim;
            let contour = covered & (far(mid[k]) | far(mid[k + 2]) | far(u) | far(d));
            let inlier = covered & (zo != 0) & (z.abs_diff(zo) < eps);
            let hid = covered & occluded(occlusion, margin, z, zo);
            n_r += u32::from(covered);
            n_i += u32::from(inlier);
            n_e += u32::from(contour);
            n_ei += u32::from(contour & inlier & e);
            n_h += u32::from(hid);
            n_he += u32::from(contour & hid);
        }
        c.rendered += n_r;
        c.inliers += n_i;
        c.edges += n_e;
        c.edge_inliers += n_ei;
        hidden.0 += n_h;
        hidden.1 += n_he;
    }
    if occlusion {
        c.rendered = occlusion_denominator(c.rendered, hidden.0);
        c.edges = occlusion_denominator(c.edges, hidden.1);
    }
    c
}

/// The definition of [`score`], pixel by pixel over the whole frame (for tests).
pub fn score_reference(
    rendered: &DepthFrame,
    frame: &Frame,
    obs: &Observation,
    p: &ScoreParams,
) -> Counts {
    let mut c = Counts::default();
    let (mut hidden_pixels, mut hidden_contour) = (0u32, 0u32);
    let size = rendered.size;
    for j in 0..size {
        for i in 0..size {
            let z = rendered.depth[(j * size + i) as usize];
            if z == 0 {
                continue;
            }
            let o = ((frame.v0 + j) * obs.width + frame.u0 + i) as usize;
            let zo = obs.depth[o];
            let inlier = zo != 0 && z.abs_diff(zo) < p.epsilon_mm;
            // in front of the object by three epsilons or more, under the occlusion rule
            let occluded = p.likelihood == Likelihood::Occlusion
                && zo != 0
                && i64::from(z) - i64::from(zo) >= 3 * i64::from(p.epsilon_mm);
            c.inliers += u32::from(inlier);
            c.rendered += 1;
            hidden_pixels += u32::from(occluded);
            if is_contour(&rendered.depth, size, i, j, p.depth_step_mm) {
                c.edges += 1;
                hidden_contour += u32::from(occluded);
                c.edge_inliers += u32::from(inlier && obs.edges[o]);
            }
        }
    }
    if p.likelihood == Likelihood::Occlusion {
        // never below a quarter: `x - h` and `x / 4`, the larger
        let floor = |x: u32, h: u32| if (x - h) * 4 >= x { x - h } else { x / 4 };
        c.rendered = floor(c.rendered, hidden_pixels);
        c.edges = floor(c.edges, hidden_contour);
    }
    c
}

/// The alphas of eq. 7 in Q1.16; they sum to exactly 65536.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Alphas {
    pub box_score: u32,
    pub raw: u32,
    pub edge: u32,
}

impl Default for Alphas {
    /// a_box = 0.2, a_r = 0.5, a_e = 0.3, a_p = 0.
    fn default() -> Self {
        Alphas::from_f64(0.2, 0.5, 0.3, 0.0).expect("defaults are valid")
    }
}

impl Alphas {
    /// Quantise float alphas: a_box and a_e round to Q1.16 and a_r takes the remainder, so the sum
    /// is exactly 1.0. They must be in [0, 1] and sum to 1 within 1e-6; a_p must be 0.
    pub fn from_f64(a_box: f64, a_r: f64, a_e: f64, a_p: f64) -> Result<Alphas, InputError> {
        let bad =
            |why: String| InputError::new(format!("--alphas {a_box},{a_r},{a_e},{a_p}: {why}"));
        for a in [a_box, a_r, a_e, a_p] {
            if !a.is_finite() || !(0.0..=1.0).contains(&a) {
                return Err(bad(format!("{a} is not in [0, 1]")));
            }
        }
        if ((a_box + a_r + a_e + a_p) - 1.0).abs() > 1e-6 {
            return Err(bad("the alphas must add up to 1".into()));
        }
        if a_p != 0.0 {
            return Err(bad(
                "the planar term I_p is not implemented in hardware: alpha_p must be 0".into(),
            ));
        }
        let b = unit_to_ratio_bits(a_box).ok_or_else(|| bad("alpha_box".into()))?;
        let e = unit_to_ratio_bits(a_e).ok_or_else(|| bad("alpha_e".into()))?;
        let raw = RATIO_ONE
            .checked_sub(b + e)
            .ok_or_else(|| bad("alpha_box + alpha_e exceed 1".into()))?;
        Ok(Alphas {
            box_score: b,
            raw,
            edge: e,
        })
    }
}

/// Eq. 7 in fixed point: `score_q16` is the detection score c in Q1.16 (<= 65536).
pub fn weight_q16(counts: &Counts, score_q16: u32, a: &Alphas) -> u32 {
    let (ir, ie) = counts.ratios_q16();
    let acc = u64::from(a.box_score) * u64::from(score_q16.min(RATIO_ONE))
        + u64::from(a.raw) * u64::from(ir)
        + u64::from(a.edge) * u64::from(ie);
    // alphas summing to 1.0 keep the result <= 1.0; the saturation defines other alphas
    (((acc + (1 << (RATIO_FRAC - 1))) >> RATIO_FRAC) as u32).min(RATIO_ONE)
}

/// Eq. 7 in f64 (float twin): unquantised alphas and ratios.
pub fn weight_f64(counts: &Counts, score: f64, a_box: f64, a_r: f64, a_e: f64) -> f64 {
    let (ir, ie) = counts.ratios_f64();
    a_box * score + a_r * ir + a_e * ie
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn alphas_quantise_to_an_exact_sum() {
        let a = Alphas::from_f64(1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0, 0.0).unwrap();
        assert_eq!(a.box_score + a.raw + a.edge, 65536);
        assert!(Alphas::from_f64(0.5, 0.5, 0.5, 0.0).is_err());
        assert!(Alphas::from_f64(0.2, 0.3, 0.3, 0.2).is_err());
        assert!(Alphas::from_f64(-0.1, 0.8, 0.3, 0.0).is_err());
    }

    #[test]
    fn weight_bounds_and_zero_pixels() {
        let a = Alphas::default();
        let none = Counts::default();
        assert_eq!(none.ratios_q16(), (0, 0));
        assert_eq!(weight_q16(&none, 0, &a), 0);
        let all = Counts {
            rendered: 7,
            inliers: 7,
            edges: 3,
            edge_inliers: 3,
        };
        assert_eq!(weight_q16(&all, 65536, &a), 65536);
        let half = Counts {
            rendered: 10,
            inliers: 5,
            edges: 4,
            edge_inliers: 1,
        };
        let wq = weight_q16(&half, 32768, &a) as f64 / 65536.0;
        let wf = weight_f64(&half, 0.5, 0.2, 0.5, 0.3);
        assert!((wq - wf).abs() < 3.0 / 65536.0, "{wq} vs {wf}");
    }
}
