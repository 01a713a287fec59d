//! Co-simulation of the depth buffer (z-buffer read-modify-write, contour and inlier pass)
//! against the model's z-buffer rule, `grip_model::edges::contour_map` and
//! `grip_model::likelihood::score_reference`.

use super::{verilog, MODULE};
use crate::blocks::depth_buffer::{
    pass_clocks, DepthBuffer, ADDR_BITS, COUNT_BITS, EMPTY_LO, OBS_LATENCY,
};
use crate::sim::cycle;
use crate::verify::bench::{hex_slots, Bench, Probe};
use crate::verify::Outcome;
use grip_model::camera::Frame;
use grip_model::edges::contour_map;
use grip_model::fixed::{DEPTH_BITS, FRAME_SIDE_BITS};
use grip_model::likelihood::{score_reference, Counts, Likelihood, Observation, ScoreParams};
use grip_model::raster::{Cull, DepthFrame, ScreenVertex, TriangleSetup};
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;

/// Largest frame of the co-simulated buffer (the raster core's is 200).
pub const MAX_SIZE: u32 = 64;

/// One sample's fragments, the observation window and the thresholds.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Case {
    pub size: u32,
    pub params: ScoreParams,
    /// (i, j, depth mm) in arrival order.
    pub fragments: Vec<(u32, u32, u16)>,
    pub obs_depth: Vec<u16>,
    pub obs_edges: Vec<bool>,
    /// The pass's inclusive rectangle (i_lo, i_hi, j_lo, j_hi), holding every covered pixel;
    /// `None` for an empty pass.
    pub rect: Option<(u32, u32, u32, u32)>,
}

/// The rectangle's bounds as the buffer's inputs (an empty one as lo > hi).
pub fn rect_words(rect: Option<(u32, u32, u32, u32)>) -> [u64; 4] {
    match rect {
        Some((a, b, c, d)) => [a, b, c, d].map(u64::from),
        None => [EMPTY_LO, 0, EMPTY_LO, 0],
    }
}

/// The rectangle's pixels, row-major.
pub fn rect_pixels(rect: Option<(u32, u32, u32, u32)>, size: u32) -> Vec<usize> {
    match rect {
        Some((i_lo, i_hi, j_lo, j_hi)) => (j_lo..=j_hi)
            .flat_map(|j| (i_lo..=i_hi).map(move |i| (j * size + i) as usize))
            .collect(),
        None => Vec::new(),
    }
}

/// The model's answer: the finished z-buffer, its contour map and the counts.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Expected {
    pub depth: Vec<u16>,
    pub contour: Vec<bool>,
    pub counts: Counts,
}

/// The finished z-buffer of a fragment stream: a pixel takes a fragment when it is empty or
/// the fragment is strictly nearer (the renderer's select).
fn z_test(size: u32, fragments: &[(u32, u32, u16)]) -> Vec<u16> {
    let n = size as usize;
    let mut depth = vec![0u16; n * n];
    for &(i, j, z) in fragments {
        let cell = &mut depth[j as usize * n + i as usize];
        if cell.wrapping_sub(1) >= z {
            *cell = z;
        }
    }
    depth
}

impl Case {
    pub fn expected(&self) -> Expected {
        let depth = z_test(self.size, &self.fragments);
        let contour = contour_map(&depth, self.size, self.params.depth_step_mm);
        let frame = DepthFrame::from_depth(self.size, depth.clone());
        let obs = Observation {
            width: self.size,
            height: self.size,
            depth: self.obs_depth.clone(),
            edges: self.obs_edges.clone(),
        };
        let window = Frame {
            u0: 0,
            v0: 0,
            size: self.size,
        };
        Expected {
            counts: score_reference(&frame, &window, &obs, &self.params),
            depth,
            contour,
        }
    }
}

/// An empty frame and a one-pixel frame first, then random samples (the pass's rectangle the
/// covered pixels' box grown by 0-2 pixels a side inside the frame, the whole frame for case 2,
/// an empty rectangle for an empty frame): triangles rendered by the
/// model (overlapping, so the z-test decides), equal depths (ties keep the earlier fragment),
/// back-to-back fragments on one pixel (the forwarding path), depth steps around the threshold,
/// and an observation near the rendered depth with holes and random edge bits.
pub fn cases(n: usize, seed: u64) -> Vec<Case> {
    let mut r = SplitMix64::new(seed);
    let mut v = Vec::with_capacity(n);
    for k in 0..n {
        let mut pick = |lo: i64, hi: i64| lo + (r.next_u64() % (hi - lo + 1) as u64) as i64;
        let size = match k {
            0 => 8,
            1 => 1,
            _ => pick(2, i64::from(MAX_SIZE)) as u32,
        };
        let params = ScoreParams {
            epsilon_mm: pick(1, 40) as u16,
            depth_step_mm: pick(0, 60) as u16,
            // both rules, the first case of each size by the paper's
            likelihood: if k % 2 == 1 {
                Likelihood::Occlusion
            } else {
                Likelihood::Paper
            },
        };
        let mut fragments = Vec::new();
        if k != 0 {
            let span = i64::from(size) * 16;
            for _ in 0..pick(1, 8) {
                let p = |pick: &mut dyn FnMut(i64, i64) -> i64| {
                    (pick(-30, span + 30), pick(-30, span + 30))
                };
                let (a, b, c) = (p(&mut pick), p(&mut pick), p(&mut pick));
                let w = pick(1 << 15, 1 << 18);
                let sv = |q: (i64, i64), dw: i64| ScreenVertex {
                    x: q.0 as i32,
                    y: q.1 as i32,
                    w: w + dw,
                    z: 0,
                    valid: true,
                };
                let dw = [pick(-2000, 2000), pick(-2000, 2000)];
                if let Ok(t) =
                    TriangleSetup::new(&sv(a, 0), &sv(b, dw[0]), &sv(c, dw[1]), Cull::None, size)
                {
                    t.for_each_fragment(|i, j, z| fragments.push((i, j, z)));
                }
            }
            for _ in 0..pick(0, 20) {
                let (i, j) = (
                    pick(0, i64::from(size) - 1) as u32,
                    pick(0, i64::from(size) - 1) as u32,
                );
                let z = pick(1, 3000) as u16;
                fragments.push((i, j, z));
                // the same pixel on the next clock: nearer, equal or farther
                fragments.push((i, j, (i64::from(z) + pick(-5, 5)).max(1) as u16));
            }
        }
        let cells = (size * size) as usize;
        let mut obs_depth = Vec::with_capacity(cells);
        let mut obs_edges = Vec::with_capacity(cells);
        let margin = 3 * i64::from(params.epsilon_mm);
        for z in z_test(size, &fragments) {
            let o = match pick(0, 11) {
                0 => 0,
                1 => pick(1, 65_535) as u16,
                _ if z == 0 => pick(0, 3000) as u16,
                // around the occlusion margin in front of the surface
                2 | 3 => (i64::from(z) - margin + pick(-3, 3)).clamp(0, 65_535) as u16,
                _ => (i64::from(z) + pick(-45, 45)).clamp(0, 65_535) as u16,
            };
            obs_depth.push(o);
            obs_edges.push(pick(0, 2) == 0);
        }
        let covered = DepthFrame::from_depth(size, z_test(size, &fragments)).bounds;
        let rect = match (k, covered) {
            (2, _) => Some((0, size - 1, 0, size - 1)),
            (_, None) => None,
            (_, Some((i_lo, i_hi, j_lo, j_hi))) => {
                let mut grow = || pick(0, 2) as u32;
                Some((
                    i_lo.saturating_sub(grow()),
                    (i_hi + grow()).min(size - 1),
                    j_lo.saturating_sub(grow()),
                    (j_hi + grow()).min(size - 1),
                ))
            }
        };
        v.push(Case {
            size,
            params,
            fragments,
            obs_depth,
            obs_edges,
            rect,
        });
    }
    v
}

pub fn circuit() -> DepthBuffer {
    let mut uut = DepthBuffer::new(MAX_SIZE as usize);
    uut.connect_all();
    uut
}

/// One case through the rust-hdl circuit: every centre's (depth, contour), the counts and the
/// pass clocks.
pub fn simulate(uut: &mut DepthBuffer, k: &Case) -> (Vec<(u16, bool)>, Counts, u64) {
    uut.size.next = u64::from(k.size).to_bits();
    uut.epsilon.next = u64::from(k.params.epsilon_mm).to_bits();
    uut.depth_step.next = u64::from(k.params.depth_step_mm).to_bits();
    uut.occlusion.next = k.params.likelihood == Likelihood::Occlusion;
    let mut px = Vec::new();
    // a clock, with the observation port's read (the word of the address of a clock before
    // this one) and the pixel stream sampled
    const _: () = assert!(OBS_LATENCY == 2);
    let mut asked = 0usize;
    let mut tick = |uut: &mut DepthBuffer, px: &mut Vec<(u16, bool)>| {
        let a = std::mem::replace(&mut asked, uut.obs_addr.val().to_u64() as usize);
        cycle(uut, |u| &mut u.clock);
        uut.obs_depth.next = u64::from(k.obs_depth.get(a).copied().unwrap_or(0)).to_bits();
        uut.obs_edge.next = k.obs_edges.get(a).copied().unwrap_or(false);
        if uut.px_valid.val() {
            px.push((uut.px_depth.val().to_u64() as u16, uut.px_contour.val()));
        }
    };
    for &(i, j, z) in &k.fragments {
        uut.frag_valid.next = true;
        uut.frag_addr.next = u64::from(j * k.size + i).to_bits();
        uut.frag_depth.next = u64::from(z).to_bits();
        tick(uut, &mut px);
    }
    uut.frag_valid.next = false;
    tick(uut, &mut px);
    tick(uut, &mut px);
    let r = rect_words(k.rect);
    uut.pass_i_lo.next = r[0].to_bits();
    uut.pass_i_hi.next = r[1].to_bits();
    uut.pass_j_lo.next = r[2].to_bits();
    uut.pass_j_hi.next = r[3].to_bits();
    uut.pass_start.next = true;
    tick(uut, &mut px);
    uut.pass_start.next = false;
    let mut clocks = 1;
    let limit = 2 * pass_clocks(Some((0, k.size - 1, 0, k.size - 1)));
    while !uut.pass_done.val() && clocks < limit {
        tick(uut, &mut px);
        clocks += 1;
    }
    let counts = Counts {
        rendered: uut.rendered.val().to_u64() as u32,
        inliers: uut.inliers.val().to_u64() as u32,
        edges: uut.edges.val().to_u64() as u32,
        edge_inliers: uut.edge_inliers.val().to_u64() as u32,
    };
    (px, counts, clocks)
}

pub fn run_rust_hdl(cases: &[Case]) -> Outcome {
    let mut uut = circuit();
    let mut cycles = 0;
    for (i, k) in cases.iter().enumerate() {
        let (px, counts, clocks) = simulate(&mut uut, k);
        cycles += clocks;
        let want = k.expected();
        let pixels = rect_pixels(k.rect, k.size);
        let cells = pixels.len();
        let bad = (0..cells)
            .find(|&n| px.get(n) != Some(&(want.depth[pixels[n]], want.contour[pixels[n]])))
            .map(|n| pixels[n]);
        let pass = pass_clocks(k.rect);
        if bad.is_some() || px.len() != cells || counts != want.counts || clocks != pass {
            let what = match bad {
                Some(p) => format!(
                    "pixel ({}, {}): {:?}, expected ({}, {})",
                    p % k.size as usize,
                    p / k.size as usize,
                    px.get(p),
                    want.depth[p],
                    want.contour[p]
                ),
                None => format!(
                    "{} pixels, counts {counts:?} in {clocks} clocks, expected {cells}, {:?} in {pass}",
                    px.len(),
                    want.counts
                ),
            };
            return Outcome::failed(
                i,
                cases.len(),
                cycles,
                format!("mismatch: case {i} (size {}): {what}", k.size),
            );
        }
    }
    Outcome::all(cases.len(), cycles)
}

/// The test bench run: 32-bit words. Per case a header {size, epsilon | occlusion << 16, depth
/// step, F, rendered,
/// inliers, edges, edge inliers, i_lo, i_hi, j_lo, j_hi, P, pass clocks}, the F fragments
/// {addr | depth << 16}, the size^2 observation words {depth | edge << 16}, then the P expected
/// pixels of the rectangle, row-major {depth | contour << 16}.
pub fn bench(cases: &[Case]) -> Bench {
    let mut vectors = String::new();
    let mut words = 0;
    // the middle case's expected rendered count, in its header
    let mut probe = None;
    for (c, k) in cases.iter().enumerate() {
        if c == cases.len() / 2 {
            probe = Some(Probe {
                entry: words + 4,
                bit: 0,
                case: c,
            });
        }
        let want = k.expected();
        let c = want.counts;
        for h in [
            u64::from(k.size),
            u64::from(k.params.epsilon_mm)
                | (u64::from(k.params.likelihood == Likelihood::Occlusion) << DEPTH_BITS),
            u64::from(k.params.depth_step_mm),
            k.fragments.len() as u64,
            u64::from(c.rendered),
            u64::from(c.inliers),
            u64::from(c.edges),
            u64::from(c.edge_inliers),
        ]
        .into_iter()
        .chain(rect_words(k.rect))
        .chain([
            rect_pixels(k.rect, k.size).len() as u64,
            pass_clocks(k.rect),
        ]) {
            vectors += &hex_slots(&[h]);
        }
        for &(i, j, z) in &k.fragments {
            vectors += &hex_slots(&[u64::from(j * k.size + i) | (u64::from(z) << ADDR_BITS)]);
        }
        for (&z, &e) in k.obs_depth.iter().zip(&k.obs_edges) {
            vectors += &hex_slots(&[u64::from(z) | (u64::from(e) << DEPTH_BITS)]);
        }
        let pixels = rect_pixels(k.rect, k.size);
        for &p in &pixels {
            vectors +=
                &hex_slots(
                    &[u64::from(want.depth[p]) | (u64::from(want.contour[p]) << DEPTH_BITS)],
                );
        }
        words += 14 + k.fragments.len() + want.depth.len() + pixels.len();
    }
    Bench {
        top: MODULE,
        rtl: verilog(),
        tb_name: "tb_depth_buffer",
        tb_text: include_str!("tb_depth_buffer.v"),
        vectors,
        params: vec![
            ("FRAME_SIDE_BITS", FRAME_SIDE_BITS.to_string()),
            ("DEPTH_BITS", DEPTH_BITS.to_string()),
            ("ADDR_BITS", ADDR_BITS.to_string()),
            ("COUNT_BITS", COUNT_BITS.to_string()),
        ],
        args: Vec::new(),
        defines: Vec::new(),
        cases: cases.len(),
        probe,
    }
}

crate::cosim_contract!(DepthBuffer, "depth_buffer", aliases: ["zbuffer"]);
