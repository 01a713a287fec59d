//! Co-simulation of the triangle setup unit against `grip_model::raster::TriangleSetup::new`.

use super::{verilog, MODULE};
use crate::blocks::triangle_setup::{status, TriangleSetupUnit, LATENCY};
use crate::prim::dsp_mul::{sext, wrap};
use crate::sim::cycle;
use crate::verify::bench::{hex_slots, Bench, Probe};
use crate::verify::Outcome;
use grip_model::fixed::{
    AREA_BITS, EDGE_DELTA_BITS, FRAME_SIDE_BITS, PIXEL_BITS, RECIP_BITS, SUBPIXEL_BITS,
};
use grip_model::raster::{Cull, ScreenVertex, Skip, TriangleSetup};
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;

/// A stream of triangles for one frame size and culling mode.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Case {
    pub size: u32,
    pub cull: Cull,
    pub triangles: Vec<[ScreenVertex; 3]>,
}

/// What the unit reports for one triangle: the status and, when drawn, the setup's words
/// `[d, (xa, ya, dx, dy, bias) x 3, wa, wb, wc, i_lo, i_hi, j_lo, j_hi]`.
pub type Setup = (u64, Vec<i64>);

fn words(s: &TriangleSetup) -> Vec<i64> {
    let mut v = vec![s.d];
    for e in &s.edges {
        v.extend([e.xa, e.ya, e.dx, e.dy, e.bias]);
    }
    v.extend(s.w);
    v.extend([s.i_lo, s.i_hi, s.j_lo, s.j_hi].map(i64::from));
    v
}

impl Case {
    pub fn expected(&self) -> Vec<Setup> {
        self.triangles
            .iter()
            .map(
                |[a, b, c]| match TriangleSetup::new(a, b, c, self.cull, self.size) {
                    Ok(s) => (status::DRAW, words(&s)),
                    Err(Skip::Clipped) => (status::CLIPPED, vec![]),
                    Err(Skip::Degenerate) => (status::DEGENERATE, vec![]),
                    Err(Skip::BackFacing) => (status::BACK_FACING, vec![]),
                    Err(Skip::Outside) => (status::OUTSIDE, vec![]),
                },
            )
            .collect()
    }
}

fn sv(x: i64, y: i64, w: i64, valid: bool) -> ScreenVertex {
    ScreenVertex {
        x: x as i32,
        y: y as i32,
        w,
        z: 0,
        valid,
    }
}

/// Edge cases first (degenerate, back-facing in both culling modes, a box just outside each
/// frame edge, the coordinate extremes +-2^15, a clipped vertex, triangles with horizontal and
/// vertical edges of both directions for the top-left rule), then random streams: small triangles
/// around the frame, huge ones over the whole guard band, collinear and repeated vertices, and an
/// invisible vertex in one of twenty.
pub fn cases(n: usize, seed: u64) -> Vec<Case> {
    let mut r = SplitMix64::new(seed);
    let w = 1 << 20;
    let big = (1 << 15) - 1;
    let mut v = vec![Case {
        size: 200,
        cull: Cull::Back,
        triangles: vec![
            [sv(0, 0, w, true), sv(16, 16, w, true), sv(32, 32, w, true)],
            [sv(0, 0, w, true), sv(0, 320, w, true), sv(320, 0, w, true)],
            [sv(0, 0, w, true), sv(320, 0, w, true), sv(0, 320, w, true)],
            [
                sv(-big - 1, -big - 1, w, true),
                sv(big, -big - 1, w, true),
                sv(-big - 1, big, w, true),
            ],
            [
                sv(-40, 10, w, true),
                sv(-20, 10, w, true),
                sv(-40, 100, w, true),
            ],
            [
                sv(3200, 10, w, true),
                sv(3300, 10, w, true),
                sv(3200, 100, w, true),
            ],
            [
                sv(3184, 10, w, true),
                sv(3300, 10, w, true),
                sv(3184, 100, w, true),
            ],
            [
                sv(10, 10, w, true),
                sv(100, 10, w, false),
                sv(10, 100, w, true),
            ],
            [
                sv(16, 16, w, true),
                sv(16, 64, w, true),
                sv(64, 16, w, true),
            ],
            [
                sv(64, 64, w, true),
                sv(64, 16, w, true),
                sv(16, 64, w, true),
            ],
        ],
    }];
    let mut flipped = v[0].clone();
    flipped.cull = Cull::None;
    v.push(flipped);
    while v.len() < n {
        let mut pick = |lo: i64, hi: i64| lo + (r.next_u64() % (hi - lo + 1) as u64) as i64;
        let size = if pick(0, 3) == 0 {
            pick(1, 1024) as u32
        } else {
            200
        };
        let cull = if pick(0, 1) == 0 {
            Cull::Back
        } else {
            Cull::None
        };
        let count = pick(1, 60) as usize;
        let span = i64::from(size) * 16;
        let triangles = (0..count)
            .map(|_| {
                let kind = pick(0, 9);
                let (lo, hi, reach) = match kind {
                    0 => (-big - 1, big, big),
                    _ => (-200, span + 200, 200),
                };
                let a = (pick(lo, hi), pick(lo, hi));
                let near = |c: i64, d: i64| (c + d).clamp(-big - 1, big);
                let b = (
                    near(a.0, pick(-reach, reach)),
                    near(a.1, pick(-reach, reach)),
                );
                let c = match kind {
                    // collinear with a and b, or a repeated vertex
                    1 => (near(a.0, 2 * (b.0 - a.0)), near(a.1, 2 * (b.1 - a.1))),
                    2 => a,
                    _ => (
                        near(a.0, pick(-reach, reach)),
                        near(a.1, pick(-reach, reach)),
                    ),
                };
                [a, b, c].map(|p| {
                    let ok = pick(0, 19) != 0;
                    sv(p.0, p.1, pick(1 << 14, 1 << 24), ok)
                })
            })
            .collect();
        v.push(Case {
            size,
            cull,
            triangles,
        });
    }
    v.truncate(n);
    v
}

pub fn circuit() -> TriangleSetupUnit {
    let mut uut = TriangleSetupUnit::default();
    uut.connect_all();
    uut
}

fn apply(uut: &mut TriangleSetupUnit, t: &[ScreenVertex; 3]) {
    let c = |x: i32| wrap(i64::from(x), SUBPIXEL_BITS).to_bits::<SUBPIXEL_BITS>();
    let w = |x: i64| (x as u64).to_bits::<RECIP_BITS>();
    uut.x0.next = c(t[0].x);
    uut.y0.next = c(t[0].y);
    uut.w0.next = w(t[0].w);
    uut.ok0.next = t[0].valid;
    uut.x1.next = c(t[1].x);
    uut.y1.next = c(t[1].y);
    uut.w1.next = w(t[1].w);
    uut.ok1.next = t[1].valid;
    uut.x2.next = c(t[2].x);
    uut.y2.next = c(t[2].y);
    uut.w2.next = w(t[2].w);
    uut.ok2.next = t[2].valid;
}

fn read(uut: &TriangleSetupUnit) -> Setup {
    let st = uut.status.val().to_u64();
    if st != status::DRAW {
        return (st, vec![]);
    }
    let s16 = |b: &Signal<Out, Bits<SUBPIXEL_BITS>>| sext(b.val().to_u64(), SUBPIXEL_BITS);
    let s17 = |b: &Signal<Out, Bits<EDGE_DELTA_BITS>>| sext(b.val().to_u64(), EDGE_DELTA_BITS);
    let bit = |b: &Signal<Out, Bit>| i64::from(b.val());
    let s = &uut.setup;
    let mut words = vec![s.d.val().to_u64() as i64];
    for e in [&s.e0, &s.e1, &s.e2] {
        words.extend([s16(&e.xa), s16(&e.ya), s17(&e.dx), s17(&e.dy), bit(&e.bias)]);
    }
    words.extend(
        [
            s.wa.val().to_u64(),
            s.wb.val().to_u64(),
            s.wc.val().to_u64(),
        ]
        .map(|w| w as i64),
    );
    words.extend([&s.i_lo, &s.i_hi, &s.j_lo, &s.j_hi].map(|p| p.val().to_u64() as i64));
    (st, words)
}

/// Stream one case's triangles, one per clock; the outputs with the clock of each.
pub fn simulate(uut: &mut TriangleSetupUnit, k: &Case) -> Vec<(usize, Setup)> {
    uut.size.next = u64::from(k.size).to_bits();
    uut.cull.next = k.cull == Cull::Back;
    let n = k.triangles.len();
    let mut out = Vec::with_capacity(n);
    for c in 0..n + LATENCY + 2 {
        match k.triangles.get(c) {
            Some(t) => {
                apply(uut, t);
                uut.in_valid.next = true;
            }
            None => uut.in_valid.next = false,
        }
        cycle(uut, |u| &mut u.clock);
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
        cycles += (want.len() + LATENCY) as u64;
        let bad = (0..want.len()).find(|&s| got.get(s) != Some(&(s + LATENCY, want[s].clone())));
        if bad.is_some() || got.len() != want.len() {
            let what = match bad {
                Some(s) => format!(
                    "triangle {s} {:?}: {:?}, expected {:?}",
                    k.triangles[s],
                    got.get(s),
                    want[s]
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

/// The test bench run: 1024-bit words (32 slots of 32 bits). Per case a header {N, size, cull},
/// then per triangle an input word {x0, y0, w0, ok0, x1, y1, w1, ok1, x2, y2, w2, ok2} and an
/// expected word {status, d low, d high, (xa, ya, dx, dy, bias) x 3, wa, wb, wc, i_lo, i_hi,
/// j_lo, j_hi} (two's complement in each field's width; only the status when not drawn).
pub fn bench(cases: &[Case]) -> Bench {
    let mut vectors = String::new();
    let mut words_count = 0;
    let widths = [16, 16, 17, 17, 1];
    // the first expected status of the middle case (or of a later one with triangles)
    let mut probe = None;
    for (c, k) in cases.iter().enumerate() {
        if probe.is_none() && c >= cases.len() / 2 && !k.triangles.is_empty() {
            probe = Some(Probe {
                entry: words_count + 2,
                bit: 0,
                case: c,
            });
        }
        let mut head = vec![
            k.triangles.len() as u64,
            u64::from(k.size),
            u64::from(k.cull == Cull::Back),
        ];
        head.resize(32, 0);
        vectors += &hex_slots(&head);
        for (t, (st, ws)) in k.triangles.iter().zip(k.expected()) {
            let mut inp = Vec::new();
            for v in t {
                inp.extend([
                    wrap(i64::from(v.x), 16),
                    wrap(i64::from(v.y), 16),
                    v.w as u64,
                    u64::from(v.valid),
                ]);
            }
            inp.resize(32, 0);
            vectors += &hex_slots(&inp);
            let mut out = vec![st];
            if st == status::DRAW {
                let d = ws[0] as u64;
                out.extend([d & 0xFFFF_FFFF, d >> 32]);
                for e in 0..3 {
                    for (f, &bits) in widths.iter().enumerate() {
                        out.push(wrap(ws[1 + 5 * e + f], bits));
                    }
                }
                out.extend(ws[16..].iter().map(|&x| x as u64));
            }
            out.resize(32, 0);
            vectors += &hex_slots(&out);
        }
        words_count += 1 + 2 * k.triangles.len();
    }
    Bench {
        top: MODULE,
        rtl: verilog(),
        tb_name: "tb_triangle_setup",
        tb_text: include_str!("tb_triangle_setup.v"),
        vectors,
        params: vec![
            ("LATENCY", LATENCY.to_string()),
            ("SUBPIXEL_BITS", SUBPIXEL_BITS.to_string()),
            ("EDGE_DELTA_BITS", EDGE_DELTA_BITS.to_string()),
            ("AREA_BITS", AREA_BITS.to_string()),
            ("RECIP_BITS", RECIP_BITS.to_string()),
            ("PIXEL_BITS", PIXEL_BITS.to_string()),
            ("FRAME_SIDE_BITS", FRAME_SIDE_BITS.to_string()),
        ],
        args: Vec::new(),
        defines: Vec::new(),
        cases: cases.len(),
        probe,
    }
}

crate::cosim_contract!(TriangleSetupUnit, "triangle_setup", aliases: ["setup"]);
