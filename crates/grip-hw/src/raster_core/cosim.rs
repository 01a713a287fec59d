//! Co-simulation of the whole raster core against the model: `FixedRenderer::render` (every
//! depth word of the frame), `contour_map` (every edge bit) and `score` (the four counts), for a
//! mesh loaded once and a series of samples (poses, frames, observations).

use crate::accelerator::schedule::pass_steps;
use crate::blocks::depth_buffer::cosim::{rect_pixels, rect_words};
use crate::blocks::depth_buffer::{ADDR_BITS as WINDOW_ADDR_BITS, COUNT_BITS, OBS_LATENCY};
use crate::prim::dsp_mul::wrap;
use crate::raster_core::RasterCore;
use crate::sim::cycle;
use crate::verify::bench::{hex_slots, Bench, Probe};
use crate::verify::{Outcome, Sim};
use grip_model::camera::{Camera, Frame};
use grip_model::compare::frame_for_pose;
use grip_model::edges::contour_map;
use grip_model::fixed::{
    ANGLE_BITS, DEPTH_BITS, FOCAL_BITS, FRAME_SIDE_BITS, MESH_COUNT_BITS, MESH_INDEX_BITS,
    ORIGIN_BITS, PRINCIPAL_BITS, TRANSLATION_BITS, VERTEX_BITS,
};
use grip_model::likelihood::{score, Counts, Likelihood, Observation, ScoreParams};
use grip_model::raster::{Cull, DepthFrame, FixedRenderer, RasterConfig, RenderStats};
use grip_model::stimulus::{random_view_pose, SplitMix64};
use grip_model::synthetic::observe;
use grip_model::{Mesh, MeshQ, Pose, PoseQ};
use rust_hdl::prelude::*;
use std::path::Path;

use super::{verilog, MODULE};

/// One sample: the pose, the frame placement and the observation window (depth mm, edge bit).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Sample {
    pub pose: PoseQ,
    pub frame: Frame,
    pub window: Vec<(u16, bool)>,
}

/// A mesh, a camera and settings with the samples rendered against them.
#[derive(Clone, Debug)]
pub struct Run {
    pub mesh: MeshQ,
    pub cam: Camera,
    pub size: u32,
    pub cull: Cull,
    pub params: ScoreParams,
    pub samples: Vec<Sample>,
}

/// What the model computes for one sample.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Expected {
    pub depth: Vec<u16>,
    pub contour: Vec<bool>,
    pub counts: Counts,
    pub stats: RenderStats,
    /// The traversal's clocks over the drawn triangles (`TriangleSetup::walk_clocks`).
    pub walk_clocks: u64,
    /// The covered pixels' box: the core's fragment box and inlier-pass rectangle.
    pub rect: Option<(u32, u32, u32, u32)>,
}

impl Run {
    pub fn expected(&self) -> Vec<Expected> {
        let mut r = FixedRenderer::new(
            self.mesh.clone(),
            self.cam.quantize(),
            RasterConfig { cull: self.cull },
            self.size,
        );
        self.samples
            .iter()
            .map(|s| {
                let f = r.render(&s.pose, &s.frame).clone();
                // the observation as the model sees it: the window inside a frame-sized image
                let obs = Observation {
                    width: self.size,
                    height: self.size,
                    depth: s.window.iter().map(|w| w.0).collect(),
                    edges: s.window.iter().map(|w| w.1).collect(),
                };
                let at_origin = Frame {
                    u0: 0,
                    v0: 0,
                    size: self.size,
                };
                Expected {
                    counts: score(&f, &at_origin, &obs, &self.params),
                    contour: contour_map(&f.depth, self.size, self.params.depth_step_mm),
                    rect: DepthFrame::from_depth(self.size, f.depth.clone()).bounds,
                    depth: f.depth,
                    stats: r.stats,
                    walk_clocks: r.walk_clocks().iter().sum(),
                }
            })
            .collect()
    }

    /// The design's lower bound on a sample's clocks: every vertex once, every clock of the
    /// traversal's walk over the drawn triangles' boxes (or every triangle fetched once, if
    /// more), every step of the inlier pass over the covered pixels' box once.
    pub fn lower_bound(&self, e: &Expected) -> u64 {
        e.stats.vertices + e.stats.triangles.max(e.walk_clocks) + pass_steps(e.rect)
    }
}

/// The figures' runs (examples `raster_cycles` and `walk_clocks`): for each of the 15 YCB models,
/// `views` typical views at 0.5-1.0 m on a 200 x 200 frame, after [`run_for_mesh`]'s empty and
/// near-plane samples 1 and 2 (see [`is_typical_view`]).
pub fn ycb_view_runs(views: usize) -> Vec<Run> {
    grip_model::ycb::MODELS
        .iter()
        .enumerate()
        .map(|(k, m)| {
            run_for_mesh(
                &m.mesh(),
                200,
                views + 2,
                500 + k as u64,
                Cull::Back,
                (0.5, 1.0),
            )
            .expect("the YCB models fit the default capacity")
        })
        .collect()
}

/// Whether sample `s` of a [`run_for_mesh`] run is a typical view (not the empty render, 1, or
/// the near-plane view, 2).
pub fn is_typical_view(s: usize) -> bool {
    s != 1 && s != 2
}

/// Samples of `mesh` seen by the default camera: random views at `distance` metres (the frame on
/// the object), each against the observation of a nearby pose (rendered exactly, with its eq. 6
/// edges); sample 1 is an empty render (the object behind the camera) and sample 2 a view so near
/// (10.5 cm) that triangles cross the near plane and the frame border.
pub fn run_for_mesh(
    mesh: &Mesh,
    size: u32,
    samples: usize,
    seed: u64,
    cull: Cull,
    distance: (f64, f64),
) -> Result<Run, String> {
    let cam = Camera::default();
    let cap = grip_model::MeshCapacity::default();
    let mq = mesh.quantize(&cap)?;
    let mut r = SplitMix64::new(seed);
    let mut out = Vec::new();
    for k in 0..samples {
        let pose = match k {
            1 => Pose {
                t: [0.0, 0.0, -0.5],
                rpy: [0.3, 0.2, 0.1],
            },
            2 => Pose {
                t: [0.0, 0.0, 0.105],
                rpy: [0.4, 1.0, 0.2],
            },
            _ => random_view_pose(&mut r, &cam, distance.0, distance.1, 20.0),
        };
        let mut near = pose;
        near.t[0] += 0.004;
        near.rpy[1] += 0.05;
        let frame = if pose.t[2] > 0.0 {
            frame_for_pose(&cam, pose.t, size).map_err(|e| e.to_string())?
        } else {
            Frame::centred_on(cam.cx, cam.cy, size, &cam).map_err(|e| e.to_string())?
        };
        let obs = observe(mesh, &cam, &near, 1500);
        let window = (0..size * size)
            .map(|p| {
                let (i, j) = (p % size, p / size);
                let o = ((frame.v0 + j) * obs.width + frame.u0 + i) as usize;
                (obs.depth[o], obs.edges[o])
            })
            .collect();
        out.push(Sample {
            pose: pose.quantize(),
            frame,
            window,
        });
    }
    Ok(Run {
        mesh: mq,
        cam,
        size,
        cull,
        params: ScoreParams::default(),
        samples: out,
    })
}

/// The depth of [`with_occluder`]'s bar, mm: in front of every view of [`run_for_mesh`] at
/// 0.4 m or more.
pub const OCCLUDER_MM: u16 = 300;

/// `run` scored by the occlusion rule against observations with a bar in front of the object:
/// the middle fifth of every window's rows observed at [`OCCLUDER_MM`], with no edges.
pub fn with_occluder(mut run: Run) -> Run {
    run.params.likelihood = Likelihood::Occlusion;
    let size = run.size as usize;
    for s in &mut run.samples {
        for j in size * 2 / 5..size * 3 / 5 {
            s.window[j * size..(j + 1) * size].fill((OCCLUDER_MM, false));
        }
    }
    run
}

/// A core sized for `run` (frame side; mesh memories of exactly the mesh's size, so a mesh
/// filling the capacity is the normal case here).
pub fn circuit_for(size: u32, vertices: usize, triangles: usize) -> RasterCore {
    let mut uut = RasterCore::new(size as usize, vertices.max(1), triangles.max(1));
    uut.connect_all();
    uut.pass_go.next = true;
    uut
}

// the benches answer the observation port with the word of the address of a clock before
const _: () = assert!(OBS_LATENCY == 2);

fn tick(
    uut: &mut RasterCore,
    window: &[(u16, bool)],
    asked: &mut usize,
    px: &mut Vec<(u16, bool)>,
) {
    let a = std::mem::replace(asked, uut.obs_addr.val().to_u64() as usize);
    // a core on its own: the pass rectangle is its fragment box
    uut.pass_i_lo.next = uut.bb_i_lo.val();
    uut.pass_i_hi.next = uut.bb_i_hi.val();
    uut.pass_j_lo.next = uut.bb_j_lo.val();
    uut.pass_j_hi.next = uut.bb_j_hi.val();
    cycle(uut, |u| &mut u.clock);
    let (z, e) = window.get(a).copied().unwrap_or((0, false));
    uut.obs_depth.next = u64::from(z).to_bits();
    uut.obs_edge.next = e;
    if uut.px_valid.val() {
        px.push((uut.px_depth.val().to_u64() as u16, uut.px_contour.val()));
    }
}

/// Load the mesh and settings of `run` into the rust-hdl core.
pub fn load(uut: &mut RasterCore, run: &Run) {
    let mut none = Vec::new();
    for (k, v) in run.mesh.vertices.iter().enumerate() {
        uut.v_we.next = true;
        uut.v_addr.next = (k as u64).to_bits();
        uut.v_x.next = wrap(i64::from(v[0]), 20).to_bits();
        uut.v_y.next = wrap(i64::from(v[1]), 20).to_bits();
        uut.v_z.next = wrap(i64::from(v[2]), 20).to_bits();
        tick(uut, &[], &mut 0, &mut none);
    }
    uut.v_we.next = false;
    for (k, t) in run.mesh.triangles.iter().enumerate() {
        uut.t_we.next = true;
        uut.t_addr.next = (k as u64).to_bits();
        uut.t_a.next = u64::from(t[0]).to_bits();
        uut.t_b.next = u64::from(t[1]).to_bits();
        uut.t_c.next = u64::from(t[2]).to_bits();
        tick(uut, &[], &mut 0, &mut none);
    }
    uut.t_we.next = false;
    let c = run.cam.quantize();
    uut.vertices.next = (run.mesh.vertices.len() as u64).to_bits();
    uut.triangles.next = (run.mesh.triangles.len() as u64).to_bits();
    uut.fx.next = (c.fx as u64).to_bits();
    uut.fy.next = (c.fy as u64).to_bits();
    uut.cx.next = (c.cx as u64).to_bits();
    uut.cy.next = (c.cy as u64).to_bits();
    uut.size.next = u64::from(run.size).to_bits();
    uut.cull.next = run.cull == Cull::Back;
    uut.epsilon.next = u64::from(run.params.epsilon_mm).to_bits();
    uut.depth_step.next = u64::from(run.params.depth_step_mm).to_bits();
    uut.occlusion.next = run.params.likelihood == Likelihood::Occlusion;
}

/// One sample through the rust-hdl core: every pixel of the pass, the counts, the clocks.
pub fn simulate(uut: &mut RasterCore, s: &Sample) -> (Vec<(u16, bool)>, Counts, u64, [u64; 4]) {
    uut.u0.next = u64::from(s.frame.u0).to_bits();
    uut.v0.next = u64::from(s.frame.v0).to_bits();
    uut.tx.next = wrap(i64::from(s.pose.t[0]), 25).to_bits();
    uut.ty.next = wrap(i64::from(s.pose.t[1]), 25).to_bits();
    uut.tz.next = wrap(i64::from(s.pose.t[2]), 25).to_bits();
    uut.roll.next = u64::from(s.pose.rpy[0]).to_bits();
    uut.pitch.next = u64::from(s.pose.rpy[1]).to_bits();
    uut.yaw.next = u64::from(s.pose.rpy[2]).to_bits();
    let mut px = Vec::new();
    let mut asked = 0;
    uut.start.next = true;
    tick(uut, &s.window, &mut asked, &mut px);
    uut.start.next = false;
    let mut clocks = 1u64;
    while !uut.done.val() && clocks < 50_000_000 {
        tick(uut, &s.window, &mut asked, &mut px);
        clocks += 1;
    }
    let counts = Counts {
        rendered: uut.rendered.val().to_u64() as u32,
        inliers: uut.inliers.val().to_u64() as u32,
        edges: uut.edges.val().to_u64() as u32,
        edge_inliers: uut.edge_inliers.val().to_u64() as u32,
    };
    let bb = [
        uut.bb_i_lo.val().to_u64(),
        uut.bb_i_hi.val().to_u64(),
        uut.bb_j_lo.val().to_u64(),
        uut.bb_j_hi.val().to_u64(),
    ];
    (px, counts, clocks, bb)
}

fn compare(
    run: &Run,
    k: usize,
    px: &[(u16, bool)],
    counts: &Counts,
    bb: &[u64; 4],
    want: &Expected,
) -> Option<String> {
    let n = run.size as usize;
    if *bb != rect_words(want.rect) {
        return Some(format!(
            "mismatch: sample {k}: fragment box {bb:?}, expected {:?}",
            rect_words(want.rect)
        ));
    }
    // outside the box the model's frame is empty (the box is the covered pixels')
    let pixels = rect_pixels(want.rect, run.size);
    if let Some(q) = (0..pixels.len())
        .find(|&q| px.get(q) != Some(&(want.depth[pixels[q]], want.contour[pixels[q]])))
    {
        let p = pixels[q];
        return Some(format!(
            "mismatch: sample {k} pixel ({}, {}): {:?}, expected ({}, {})",
            p % n,
            p / n,
            px.get(q),
            want.depth[p],
            want.contour[p]
        ));
    }
    if px.len() != pixels.len() || *counts != want.counts {
        return Some(format!(
            "mismatch: sample {k}: {} pixels, counts {counts:?}, expected {}, {:?}",
            px.len(),
            pixels.len(),
            want.counts
        ));
    }
    None
}

/// Every run's samples in the rust-hdl core (one core per run, sized for it).
pub fn run_rust_hdl(runs: &[Run]) -> Outcome {
    run_rust_hdl_on(runs, |run| {
        circuit_for(run.size, run.mesh.vertices.len(), run.mesh.triangles.len())
    })
}

/// [`run_rust_hdl`] on the connected core `core(run)` makes for each run.
pub fn run_rust_hdl_on(runs: &[Run], core: impl Fn(&Run) -> RasterCore) -> Outcome {
    let total: usize = runs.iter().map(|r| r.samples.len()).sum();
    let (mut passed, mut cycles) = (0, 0);
    for run in runs {
        let mut uut = core(run);
        load(&mut uut, run);
        for (k, (s, want)) in run.samples.iter().zip(run.expected()).enumerate() {
            let (px, counts, clocks, bb) = simulate(&mut uut, s);
            cycles += clocks;
            if let Some(m) = compare(run, k, &px, &counts, &bb, &want) {
                return Outcome::failed(passed, total, cycles, m);
            }
            passed += 1;
        }
    }
    Outcome::all(total, cycles)
}

/// The test bench run (32-bit words). Per run a header {V, T, S, fx, fy, cx, cy, size,
/// cull | occlusion << 1, epsilon, depth step}, V vertex triples (20-bit words), T triangles {a | b << 16, c}, then per
/// sample {u0, v0, tx, ty, tz, roll, pitch, yaw, rendered, inliers, edges, edge inliers, lower
/// bound, i_lo, i_hi, j_lo, j_hi, P}, the size^2 observation words {depth | edge << 16} and the
/// P expected pixels {depth | contour << 16} of the covered pixels' box, row-major. All runs share one frame side (the core's).
pub fn bench(runs: &[Run]) -> Bench {
    let size = runs.first().map_or(1, |r| r.size);
    assert!(
        runs.iter().all(|r| r.size == size),
        "one frame side per bench"
    );
    let mut v = String::new();
    let mut words = 0usize;
    let mut w = |v: &mut String, x: u64| {
        *v += &hex_slots(&[x & 0xFFFF_FFFF]);
        words += 1;
    };
    // the middle sample's expected rendered count, in its header
    let middle = runs.iter().map(|r| r.samples.len()).sum::<usize>() / 2;
    let (mut sample, mut probe) = (0, None);
    for run in runs {
        let c = run.cam.quantize();
        for h in [
            run.mesh.vertices.len() as u64,
            run.mesh.triangles.len() as u64,
            run.samples.len() as u64,
            c.fx as u64,
            c.fy as u64,
            c.cx as u64,
            c.cy as u64,
            u64::from(run.size),
            u64::from(run.cull == Cull::Back)
                | (u64::from(run.params.likelihood == Likelihood::Occlusion) << 1),
            u64::from(run.params.epsilon_mm),
            u64::from(run.params.depth_step_mm),
        ] {
            w(&mut v, h);
        }
        for p in &run.mesh.vertices {
            for &x in p {
                w(&mut v, wrap(i64::from(x), 20));
            }
        }
        for t in &run.mesh.triangles {
            w(&mut v, u64::from(t[0]) | (u64::from(t[1]) << 16));
            w(&mut v, u64::from(t[2]));
        }
        for (s, e) in run.samples.iter().zip(run.expected()) {
            if sample == middle {
                probe = Some(Probe {
                    entry: v.lines().count() + 8,
                    bit: 0,
                    case: sample,
                });
            }
            sample += 1;
            for h in [
                u64::from(s.frame.u0),
                u64::from(s.frame.v0),
                wrap(i64::from(s.pose.t[0]), 25),
                wrap(i64::from(s.pose.t[1]), 25),
                wrap(i64::from(s.pose.t[2]), 25),
                u64::from(s.pose.rpy[0]),
                u64::from(s.pose.rpy[1]),
                u64::from(s.pose.rpy[2]),
                u64::from(e.counts.rendered),
                u64::from(e.counts.inliers),
                u64::from(e.counts.edges),
                u64::from(e.counts.edge_inliers),
                run.lower_bound(&e),
            ]
            .into_iter()
            .chain(rect_words(e.rect))
            .chain([rect_pixels(e.rect, run.size).len() as u64])
            {
                w(&mut v, h);
            }
            for &(z, b) in &s.window {
                w(&mut v, u64::from(z) | (u64::from(b) << 16));
            }
            for p in rect_pixels(e.rect, run.size) {
                w(
                    &mut v,
                    u64::from(e.depth[p]) | (u64::from(e.contour[p]) << 16),
                );
            }
        }
    }
    let cases: usize = runs.iter().map(|r| r.samples.len()).sum();
    Bench {
        top: MODULE,
        rtl: verilog(size),
        tb_name: "tb_raster_core",
        tb_text: include_str!("tb_raster_core.v"),
        vectors: v,
        params: vec![
            ("MESH_INDEX_BITS", MESH_INDEX_BITS.to_string()),
            ("MESH_COUNT_BITS", MESH_COUNT_BITS.to_string()),
            ("VERTEX_BITS", VERTEX_BITS.to_string()),
            ("FOCAL_BITS", FOCAL_BITS.to_string()),
            ("PRINCIPAL_BITS", PRINCIPAL_BITS.to_string()),
            ("ORIGIN_BITS", ORIGIN_BITS.to_string()),
            ("FRAME_SIDE_BITS", FRAME_SIDE_BITS.to_string()),
            ("DEPTH_BITS", DEPTH_BITS.to_string()),
            ("TRANSLATION_BITS", TRANSLATION_BITS.to_string()),
            ("ANGLE_BITS", ANGLE_BITS.to_string()),
            ("WINDOW_ADDR_BITS", WINDOW_ADDR_BITS.to_string()),
            ("COUNT_BITS", COUNT_BITS.to_string()),
        ],
        args: vec![("RUNS", runs.len().to_string())],
        defines: Vec::new(),
        cases,
        probe,
    }
}

/// Run `runs` in `sim`; `work` holds the emitted Verilog, the vectors and the build.
pub fn run(runs: &[Run], sim: Sim, work: &Path) -> Result<Outcome, String> {
    match sim {
        Sim::RustHdl => Ok(run_rust_hdl(runs)),
        _ => crate::verify::bench::run(&bench(runs), sim, work),
    }
}
