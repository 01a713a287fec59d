//! Co-simulation of the traversal and depth unit against
//! `grip_model::raster::TriangleSetup::for_each_fragment`.

use super::{verilog, MODULE};
use crate::blocks::depth_divider::LATENCY as DIVIDER_LATENCY;
use crate::blocks::traversal::{schedule_clocks, Traversal};
use crate::prim::dsp_mul::wrap;
use crate::sim::cycle;
use crate::verify::bench::{hex_slots, Bench, Probe};
use crate::verify::Outcome;
use grip_model::fixed::{
    AREA_BITS, DEPTH_BITS, EDGE_DELTA_BITS, PIXEL_BITS, RECIP_BITS, SUBPIXEL_BITS,
};
use grip_model::raster::{Cull, ScreenVertex, TriangleSetup};
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;

/// A stream of drawn triangles (their setups, as the setup unit produces them).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Case {
    pub triangles: Vec<TriangleSetup>,
}

/// One fragment: pixel (i, j) and depth in mm.
pub type Fragment = (u32, u32, u16);

impl Case {
    /// The model's fragments of every triangle, in order.
    pub fn expected(&self) -> Vec<Fragment> {
        let mut out = Vec::new();
        for t in &self.triangles {
            t.for_each_fragment(|i, j, z| out.push((i, j, z)));
        }
        out
    }

    /// Clocks from the first start until the unit is idle, triangles started as soon as it is
    /// ready.
    pub fn clocks(&self) -> u64 {
        let walks: Vec<u64> = self
            .triangles
            .iter()
            .map(TriangleSetup::walk_clocks)
            .collect();
        schedule_clocks(&walks)
    }
}

fn sv(x: i64, y: i64, w: i64) -> ScreenVertex {
    ScreenVertex {
        x: x as i32,
        y: y as i32,
        w,
        z: 0,
        valid: true,
    }
}

/// Drawn triangles: first slivers, a one-pixel triangle, edges through pixel centres (the
/// top-left rule decides), a triangle reaching past every frame edge, near and far depths and a
/// steep depth gradient; then random triangles of every size (up to a 48-pixel box so that the
/// rust-hdl simulation stays quick) with reciprocals over the whole near/far range.
pub fn cases(n: usize, seed: u64) -> Vec<Case> {
    let mut r = SplitMix64::new(seed);
    let setup = |a: ScreenVertex, b: ScreenVertex, c: ScreenVertex, size: u32| {
        TriangleSetup::new(&a, &b, &c, Cull::None, size).ok()
    };
    let near_w = (1i64 << 38) >> 14;
    let far_w = ((1i64 << 38) / ((1 << 24) - 1)) + 1;
    let fixed: Vec<TriangleSetup> = [
        setup(
            sv(0, 0, 1 << 20),
            sv(160, 3, 1 << 20),
            sv(0, 5, 1 << 20),
            32,
        ),
        setup(
            sv(30, 30, 1 << 20),
            sv(34, 30, 1 << 20),
            sv(30, 34, 1 << 20),
            32,
        ),
        setup(
            sv(16, 16, 1 << 20),
            sv(16, 80, 1 << 20),
            sv(80, 16, 1 << 20),
            32,
        ),
        setup(
            sv(80, 80, 1 << 20),
            sv(80, 16, 1 << 20),
            sv(16, 80, 1 << 20),
            32,
        ),
        setup(
            sv(-100, -100, near_w),
            sv(700, -50, far_w),
            sv(-80, 700, near_w),
            32,
        ),
        setup(
            sv(5, 5, near_w),
            sv(400, 20, near_w),
            sv(9, 300, near_w),
            24,
        ),
        setup(sv(5, 5, far_w), sv(400, 20, far_w), sv(9, 300, far_w), 24),
        setup(sv(5, 5, near_w), sv(400, 20, far_w), sv(9, 300, far_w), 24),
    ]
    .into_iter()
    .flatten()
    .collect();
    let mut v = vec![Case { triangles: fixed }];
    while v.len() < n {
        let mut pick = |lo: i64, hi: i64| lo + (r.next_u64() % (hi - lo + 1) as u64) as i64;
        let size = pick(8, 48) as u32;
        let span = i64::from(size) * 16;
        let count = pick(1, 12);
        let mut triangles = Vec::new();
        while (triangles.len() as i64) < count {
            let reach = if pick(0, 3) == 0 { span } else { 80 };
            let a = (pick(-40, span + 40), pick(-40, span + 40));
            let p = |d: i64, c: i64| c + d;
            let b = (p(pick(-reach, reach), a.0), p(pick(-reach, reach), a.1));
            let c = (p(pick(-reach, reach), a.0), p(pick(-reach, reach), a.1));
            let w = [0; 3].map(|_| pick(far_w, near_w));
            if let Some(t) = setup(
                sv(a.0, a.1, w[0]),
                sv(b.0, b.1, w[1]),
                sv(c.0, c.1, w[2]),
                size,
            ) {
                triangles.push(t);
            }
        }
        v.push(Case { triangles });
    }
    v.truncate(n);
    v
}

/// The unit, connected and clocked once so its outputs (`ready`) have settled.
pub fn circuit() -> Traversal {
    let mut uut = Traversal::default();
    uut.connect_all();
    cycle(&mut uut, |u| &mut u.clock);
    uut
}

fn apply(uut: &mut Traversal, t: &TriangleSetup) {
    uut.setup.drive(t);
}

/// Run one case: the fragments and the busy clocks.
pub fn simulate(uut: &mut Traversal, k: &Case) -> (Vec<Fragment>, u64) {
    let mut frags = Vec::new();
    let mut clocks = 0u64;
    let tick = |uut: &mut Traversal, frags: &mut Vec<Fragment>| {
        cycle(uut, |u| &mut u.clock);
        if uut.frag_valid.val() {
            frags.push((
                uut.frag_i.val().to_u64() as u32,
                uut.frag_j.val().to_u64() as u32,
                uut.frag_depth.val().to_u64() as u16,
            ));
        }
    };
    let limit = 2 * k.clocks() + 100;
    for t in &k.triangles {
        while !uut.ready.val() && clocks < limit {
            tick(uut, &mut frags);
            clocks += 1;
        }
        apply(uut, t);
        uut.start.next = true;
        tick(uut, &mut frags);
        uut.start.next = false;
        clocks += 1;
    }
    while !uut.idle.val() && clocks < limit {
        tick(uut, &mut frags);
        clocks += 1;
    }
    for _ in 0..DIVIDER_LATENCY + 1 {
        tick(uut, &mut frags);
    }
    (frags, clocks)
}

pub fn run_rust_hdl(cases: &[Case]) -> Outcome {
    let mut uut = circuit();
    let mut cycles = 0;
    for (i, k) in cases.iter().enumerate() {
        let (got, clocks) = simulate(&mut uut, k);
        cycles += clocks;
        let want = k.expected();
        let bad = (0..want.len()).find(|&f| got.get(f) != Some(&want[f]));
        if bad.is_some() || got.len() != want.len() || clocks != k.clocks() {
            let what = match bad {
                Some(f) => format!("fragment {f}: {:?}, expected {:?}", got.get(f), want[f]),
                None => format!(
                    "{} fragments in {clocks} clocks, expected {} in {}",
                    got.len(),
                    want.len(),
                    k.clocks()
                ),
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

/// The test bench run: 1024-bit words (32 slots). Per case a header {T, F, clocks} (from the
/// first start until idle, each triangle started as soon as the unit is ready), T setup
/// words {d low, d high, (xa, ya, dx, dy, bias) x 3, wa, wb, wc, i_lo, i_hi, j_lo, j_hi, box
/// pixels}, then the F expected fragments {i, j, depth} in order.
pub fn bench(cases: &[Case]) -> Bench {
    let mut vectors = String::new();
    let mut words = 0;
    // the middle case's expected clock count, in its header
    let mut probe = None;
    for (c, k) in cases.iter().enumerate() {
        if c == cases.len() / 2 {
            probe = Some(Probe {
                entry: words,
                bit: 64,
                case: c,
            });
        }
        let frags = k.expected();
        let mut head = vec![k.triangles.len() as u64, frags.len() as u64, k.clocks()];
        head.resize(32, 0);
        vectors += &hex_slots(&head);
        for t in &k.triangles {
            let d = t.d as u64;
            let mut s = vec![d & 0xFFFF_FFFF, d >> 32];
            for e in &t.edges {
                s.extend([
                    wrap(e.xa, 16),
                    wrap(e.ya, 16),
                    wrap(e.dx, 17),
                    wrap(e.dy, 17),
                    e.bias as u64,
                ]);
            }
            s.extend(t.w.map(|w| w as u64));
            s.extend([t.i_lo, t.i_hi, t.j_lo, t.j_hi].map(u64::from));
            s.push(t.walk_clocks());
            s.resize(32, 0);
            vectors += &hex_slots(&s);
        }
        for (i, j, z) in &frags {
            let mut s = vec![u64::from(*i), u64::from(*j), u64::from(*z)];
            s.resize(32, 0);
            vectors += &hex_slots(&s);
        }
        words += 1 + k.triangles.len() + frags.len();
    }
    Bench {
        top: MODULE,
        rtl: verilog(),
        tb_name: "tb_traversal",
        tb_text: include_str!("tb_traversal.v"),
        vectors,
        params: vec![
            ("DRAIN", (DIVIDER_LATENCY + 1).to_string()),
            ("SUBPIXEL_BITS", SUBPIXEL_BITS.to_string()),
            ("EDGE_DELTA_BITS", EDGE_DELTA_BITS.to_string()),
            ("AREA_BITS", AREA_BITS.to_string()),
            ("RECIP_BITS", RECIP_BITS.to_string()),
            ("PIXEL_BITS", PIXEL_BITS.to_string()),
            ("DEPTH_BITS", DEPTH_BITS.to_string()),
        ],
        args: Vec::new(),
        defines: Vec::new(),
        cases: cases.len(),
        probe,
    }
}

crate::cosim_contract!(Traversal, "traversal", aliases: ["traverse"]);
