//! Co-simulation of the vertex unit against `grip_model::raster::transform_vertex`.

use super::{verilog, MODULE};
use crate::blocks::vertex_unit::{VertexUnit, LATENCY};
use crate::prim::dsp_mul::{sext, wrap};
use crate::sim::cycle;
use crate::verify::bench::{hex_slots, Bench, Probe};
use crate::verify::Outcome;
use grip_model::camera::{CameraQ, Frame};
use grip_model::fixed::{SUBPIXEL_BITS, TRANSLATION_BITS, TRIG_BITS, VERTEX_BITS};
use grip_model::pose::rotation_q16;
use grip_model::raster::{transform_vertex, ScreenVertex};
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;

/// One mesh pass: a camera, a frame placement, a pose and a batch of vertices.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Case {
    pub cam: CameraQ,
    pub u0: u32,
    pub v0: u32,
    pub rpy: [u16; 3],
    pub t: [i32; 3],
    pub vertices: Vec<[i32; 3]>,
}

impl Case {
    pub fn expected(&self) -> Vec<ScreenVertex> {
        let r = rotation_q16(self.rpy);
        let frame = Frame {
            u0: self.u0,
            v0: self.v0,
            size: 200,
        };
        self.vertices
            .iter()
            .map(|v| transform_vertex(&r, &self.t, v, &self.cam, &frame))
            .collect()
    }
}

const V_MAX: i64 = (1 << 19) - 1;
const T_MAX: i64 = 15_360_000;

fn camera(fx: i64, fy: i64, cx: i64, cy: i64) -> CameraQ {
    CameraQ {
        fx,
        fy,
        cx,
        cy,
        width: 8192,
        height: 8192,
    }
}

/// Edge cases first, with the identity rotation so that the camera point is `v + t` exactly:
/// Z just below, at and above the near plane (2^14) and the far limit (2^24), behind the camera,
/// U at the guard band's edges (`fx X = 2^19 Z` and one less); then random poses and cameras
/// (focal lengths 16..4096 px, any principal point and frame placement) with vertices over the
/// whole 20-bit range, so every test passes and fails often.
pub fn cases(n: usize, seed: u64) -> Vec<Case> {
    let mut r = SplitMix64::new(seed);
    let mut v = Vec::with_capacity(n);
    let near = 1i32 << 14;
    let far = 1i32 << 24;
    let z16 = 1i32 << 16;
    v.push(Case {
        cam: camera(1 << 16, 1 << 16, 0, 0),
        u0: 0,
        v0: 0,
        rpy: [0; 3],
        t: [0, 0, 0],
        vertices: vec![
            [0, 0, near - 1],
            [0, 0, near],
            [0, 0, near + 1],
            [0, 0, -near],
            [0, 0, 0],
        ],
    });
    v.push(Case {
        cam: camera(1 << 16, 1 << 16, 0, 0),
        u0: 0,
        v0: 0,
        rpy: [0; 3],
        // Z = 2^24 (beyond the far limit), 2^24 - 1 (inside), 2^24 - 2^20 + 1
        t: [0, 0, far - (1 << 19) + 1],
        vertices: vec![
            [0, 0, (1 << 19) - 1],
            [0, 0, (1 << 19) - 2],
            [5, -5, -(1 << 19)],
        ],
    });
    v.push(Case {
        cam: camera(1 << 16, 1 << 16, 0, 0),
        u0: 0,
        v0: 0,
        rpy: [0; 3],
        t: [0, 0, z16],
        // fx X = 2^16 X against 2^19 Z = 2^35: X = 2^19 is outside, 2^19 - 1 inside, -2^19 inside
        vertices: vec![
            [(1 << 19) - 1, 0, 0],
            [-(1 << 19), 0, 0],
            [0, (1 << 19) - 1, 0],
            [0, -(1 << 19), 0],
        ],
    });
    v.push(Case {
        cam: camera(1 << 16, 1 << 16, 0, 0),
        u0: 0,
        v0: 0,
        rpy: [0; 3],
        t: [1 << 19, 0, z16],
        vertices: vec![[0, 0, 0], [-1, 0, 0], [0, 0, 0]],
    });
    v.push(Case {
        cam: camera(1 << 16, 1 << 16, 0, 0),
        u0: 0,
        v0: 0,
        rpy: [0; 3],
        // X = -2^19 - 1: one below the band's lower edge
        t: [-1, -1, z16],
        vertices: vec![[-(1 << 19), 0, 0], [0, -(1 << 19), 0], [1, 1, 0]],
    });
    while v.len() < n {
        let mut pick = |lo: i64, hi: i64| lo + (r.next_u64() % (hi - lo + 1) as u64) as i64;
        let fx = pick(16 * 256, 4096 * 256 - 1);
        let fy = if pick(0, 1) == 0 {
            fx
        } else {
            pick(16 * 256, 4096 * 256 - 1)
        };
        let cx = pick(0, 8192 * 256);
        let cy = pick(0, 8192 * 256);
        let u0 = pick(0, 8191) as u32;
        let v0 = pick(0, 8191) as u32;
        let rpy = [0; 3].map(|_| pick(0, 65_535) as u16);
        // mostly in front of the camera at 0.1 .. 20 m, sometimes anywhere
        let t = if pick(0, 3) == 0 {
            [0; 3].map(|_| pick(-T_MAX, T_MAX) as i32)
        } else {
            [
                pick(-200_000, 200_000) as i32,
                pick(-200_000, 200_000) as i32,
                pick(25_600, 5_120_000) as i32,
            ]
        };
        let count = pick(1, 80) as usize;
        let vertices = (0..count)
            .map(|_| [0; 3].map(|_| pick(-V_MAX - 1, V_MAX) as i32))
            .collect();
        v.push(Case {
            cam: camera(fx, fy, cx, cy),
            u0,
            v0,
            rpy,
            t,
            vertices,
        });
    }
    v.truncate(n);
    v
}

pub fn circuit() -> VertexUnit {
    let mut uut = VertexUnit::default();
    uut.connect_all();
    uut
}

fn apply_config(uut: &mut VertexUnit, k: &Case) {
    uut.rotation.drive(&rotation_q16(k.rpy));
    let [tx, ty, tz] = k.t.map(|x| wrap(i64::from(x), 25).to_bits::<25>());
    uut.tx.next = tx;
    uut.ty.next = ty;
    uut.tz.next = tz;
    uut.fx.next = (k.cam.fx as u64).to_bits();
    uut.fy.next = (k.cam.fy as u64).to_bits();
    uut.cx.next = (k.cam.cx as u64).to_bits();
    uut.cy.next = (k.cam.cy as u64).to_bits();
    uut.u0.next = u64::from(k.u0).to_bits();
    uut.v0.next = u64::from(k.v0).to_bits();
}

fn read(uut: &VertexUnit) -> ScreenVertex {
    ScreenVertex {
        x: sext(uut.x.val().to_u64(), 16) as i32,
        y: sext(uut.y.val().to_u64(), 16) as i32,
        w: uut.w.val().to_u64() as i64,
        z: sext(uut.z.val().to_u64(), 26),
        valid: uut.visible.val(),
    }
}

/// Stream one case's vertices, one per clock; returns the outputs and the clock of each.
pub fn simulate(uut: &mut VertexUnit, k: &Case) -> Vec<(usize, ScreenVertex)> {
    apply_config(uut, k);
    let n = k.vertices.len();
    let mut out = Vec::with_capacity(n);
    for c in 0..n + LATENCY + 2 {
        if let Some(v) = k.vertices.get(c) {
            let [vx, vy, vz] = v.map(|x| wrap(i64::from(x), 20).to_bits::<20>());
            uut.vx.next = vx;
            uut.vy.next = vy;
            uut.vz.next = vz;
            uut.in_valid.next = true;
        } else {
            uut.in_valid.next = false;
        }
        cycle(uut, |u| &mut u.clock);
        // after edge c the outputs show clock c + 1
        if uut.out_valid.val() {
            out.push((c + 1, read(uut)));
        }
    }
    out
}

pub fn run_rust_hdl(cases: &[Case]) -> Outcome {
    let mut uut = circuit();
    let mut cycles = 0;
    for (i, k) in cases.iter().enumerate() {
        let got = simulate(&mut uut, k);
        let want = k.expected();
        cycles += (k.vertices.len() + LATENCY) as u64;
        let bad = (0..want.len()).find(|&s| got.get(s) != Some(&(s + LATENCY, want[s])));
        if bad.is_some() || got.len() != want.len() {
            let what = match bad {
                Some(s) => format!(
                    "vertex {s} {:?}: {:?}, expected {:?} at clock {}",
                    k.vertices[s],
                    got.get(s),
                    want[s],
                    s + LATENCY
                ),
                None => format!("{} outputs, expected {}", got.len(), want.len()),
            };
            return Outcome::failed(
                i,
                cases.len(),
                cycles,
                format!("mismatch: case {i}: {what}"),
            );
        }
    }
    Outcome::all(cases.len(), cycles)
}

/// The test bench run: 384-bit words (twelve 32-bit slots). Per case a camera word
/// {fx, fy, cx, cy, u0, v0, N}, a pose word {r00..r22, tx, ty, tz} (two's complement in their
/// widths), then per vertex {vx, vy, vz, x, y, w, z, visible} (inputs and expected outputs).
pub fn bench(cases: &[Case]) -> Bench {
    let mut vectors = String::new();
    let mut words = 0;
    // the first expected x of the middle case (or of a later one with vertices)
    let mut probe = None;
    for (case, k) in cases.iter().enumerate() {
        if probe.is_none() && case >= cases.len() / 2 && !k.vertices.is_empty() {
            probe = Some(Probe {
                entry: words + 2,
                bit: 96,
                case,
            });
        }
        let c = &k.cam;
        let mut head = vec![
            c.fx as u64,
            c.fy as u64,
            c.cx as u64,
            c.cy as u64,
            u64::from(k.u0),
            u64::from(k.v0),
            k.vertices.len() as u64,
        ];
        head.resize(12, 0);
        vectors += &hex_slots(&head);
        let mut pose: Vec<u64> = rotation_q16(k.rpy)
            .iter()
            .flatten()
            .map(|&e| wrap(e, 18))
            .collect();
        pose.extend(k.t.map(|x| wrap(i64::from(x), 25)));
        vectors += &hex_slots(&pose);
        for (v, e) in k.vertices.iter().zip(k.expected()) {
            let mut w: Vec<u64> = v.iter().map(|&x| wrap(i64::from(x), 20)).collect();
            w.extend([
                wrap(i64::from(e.x), 16),
                wrap(i64::from(e.y), 16),
                e.w as u64,
                wrap(e.z, 26),
                u64::from(e.valid),
            ]);
            w.resize(12, 0);
            vectors += &hex_slots(&w);
        }
        words += 2 + k.vertices.len();
    }
    Bench {
        top: MODULE,
        rtl: verilog(),
        tb_name: "tb_vertex_unit",
        tb_text: include_str!("tb_vertex_unit.v"),
        vectors,
        params: vec![
            ("LATENCY", LATENCY.to_string()),
            ("VERTEX_BITS", VERTEX_BITS.to_string()),
            ("TRIG_BITS", TRIG_BITS.to_string()),
            ("TRANSLATION_BITS", TRANSLATION_BITS.to_string()),
            ("SUBPIXEL_BITS", SUBPIXEL_BITS.to_string()),
        ],
        args: Vec::new(),
        defines: Vec::new(),
        cases: cases.len(),
        probe,
    }
}

crate::cosim_contract!(VertexUnit, "vertex_unit", aliases: ["vertex"]);
