//! Co-simulation of the diffuser against `grip_model::sampling::diffuse_q` with the model's six
//! per-DoF Gaussian streams.

use super::{verilog, MODULE};
use crate::blocks::diffuser::{Diffuser, CAPACITY, LATENCY, T_BITS, T_LIMIT};
use crate::prim::dsp_mul::{sext, wrap};
use crate::sim::cycle;
use crate::verify::bench::{hex_slots, Bench, Probe};
use crate::verify::Outcome;
use grip_model::fixed::{
    ANGLE_BITS, SAMPLE_COUNT_BITS, SAMPLE_INDEX_BITS, SIGMA_BITS, TRANSLATION_BITS,
};
use grip_model::pose::PoseQ;
use grip_model::rng::{Xorshift32, DOF};
use grip_model::sampling::diffuse_q;
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;

/// One diffusion pass: M parent poses in bank `bank`, the streams' seeds, the sigmas and the M
/// parent indices the resampler chose.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Case {
    pub bank: bool,
    pub seeds: [u32; DOF],
    pub sigma: [u32; DOF],
    pub poses: Vec<PoseQ>,
    pub parents: Vec<u32>,
}

impl Case {
    /// The model's children, slot by slot.
    pub fn expected(&self) -> Vec<PoseQ> {
        let mut streams = self.seeds.map(Xorshift32);
        self.parents
            .iter()
            .map(|&p| {
                let mut g = [0; DOF];
                for (d, s) in g.iter_mut().zip(streams.iter_mut()) {
                    *d = s.gaussian_q16();
                }
                diffuse_q(&self.poses[p as usize], &g, &self.sigma)
            })
            .collect()
    }
}

const SIGMA_MAX: u32 = (1 << 17) - 1;
const T_MAX: i64 = (1 << (T_BITS - 1)) - 1;

/// Edge cases first (one sample, a full bank, translations at and beyond +-60 m with the largest
/// sigma so both saturations happen, sigma 0, angles next to the wrap), then random passes.
pub fn cases(n: usize, seed: u64) -> Vec<Case> {
    let mut r = SplitMix64::new(seed);
    let mut v = Vec::with_capacity(n);
    for k in 0..n {
        let m = match k {
            0 => 1,
            1 => CAPACITY,
            _ => 1 + (r.next_u64() % 300) as usize,
        };
        let mut seed32 = || loop {
            let s = r.next_u64() as u32;
            if s != 0 {
                break s;
            }
        };
        let seeds = [0; DOF].map(|_| seed32());
        let sigma = match k {
            2 => [SIGMA_MAX; DOF],
            3 => [0; DOF],
            _ => [0; DOF].map(|_| (r.next_u64() % u64::from(SIGMA_MAX + 1)) as u32),
        };
        let poses = (0..m)
            .map(|i| {
                let mut pick = |lo: i64, hi: i64| lo + (r.next_u64() % (hi - lo + 1) as u64) as i64;
                let edge = k == 2 || i % 17 == 0;
                let t = [0; 3].map(|_| {
                    if edge {
                        // at the limit, beyond it, or just inside
                        let l = T_LIMIT as i64;
                        let choices = [l, -l, T_MAX, -T_MAX - 1, l - 1000, 1 - l];
                        choices[pick(0, 5) as usize] as i32
                    } else {
                        pick(-(T_LIMIT as i64), T_LIMIT as i64) as i32
                    }
                });
                let rpy = [0; 3].map(|_| {
                    if edge {
                        [0u16, 1, 65_535, 32_768][pick(0, 3) as usize]
                    } else {
                        pick(0, 65_535) as u16
                    }
                });
                PoseQ { t, rpy }
            })
            .collect();
        let parents = (0..m)
            .map(|i| match k % 3 {
                // all from one parent, the identity, random
                0 => 0,
                1 => i as u32,
                _ => (r.next_u64() % m as u64) as u32,
            })
            .collect();
        v.push(Case {
            bank: k % 2 == 1,
            seeds,
            sigma,
            poses,
            parents,
        });
    }
    v
}

/// The diffuser with its ports connected, ready to step.
pub fn circuit() -> Diffuser {
    let mut uut = Diffuser::default();
    uut.connect_all();
    uut
}

fn tick(uut: &mut Diffuser) {
    cycle(uut, |u| &mut u.clock);
}

fn t_word(x: i32) -> Bits<T_BITS> {
    wrap(i64::from(x), T_BITS).to_bits()
}

fn read_pose(uut: &Diffuser) -> PoseQ {
    let t = |b: &Signal<Out, Bits<T_BITS>>| sext(b.val().to_u64(), T_BITS) as i32;
    let a = |b: &Signal<Out, Bits<ANGLE_BITS>>| b.val().to_u64() as u16;
    PoseQ {
        t: [t(&uut.r_tx), t(&uut.r_ty), t(&uut.r_tz)],
        rpy: [a(&uut.r_roll), a(&uut.r_pitch), a(&uut.r_yaw)],
    }
}

/// One pass through the rust-hdl circuit; returns the children and the clocks from the first
/// parent until the pipeline is empty.
pub fn simulate_pass(uut: &mut Diffuser, k: &Case) -> (Vec<PoseQ>, u64) {
    let bank = u64::from(k.bank) << 10;
    for (d, &s) in k.seeds.iter().enumerate() {
        uut.seed_load.next = true;
        uut.seed_dof.next = (d as u64).to_bits();
        uut.seed.next = u64::from(s).to_bits();
        tick(uut);
    }
    uut.seed_load.next = false;
    uut.sigma_x.next = u64::from(k.sigma[0]).to_bits();
    uut.sigma_y.next = u64::from(k.sigma[1]).to_bits();
    uut.sigma_z.next = u64::from(k.sigma[2]).to_bits();
    uut.sigma_roll.next = u64::from(k.sigma[3]).to_bits();
    uut.sigma_pitch.next = u64::from(k.sigma[4]).to_bits();
    uut.sigma_yaw.next = u64::from(k.sigma[5]).to_bits();
    uut.bank.next = k.bank;
    for (i, p) in k.poses.iter().enumerate() {
        uut.pose_we.next = true;
        uut.pose_waddr.next = (bank | i as u64).to_bits();
        uut.w_tx.next = t_word(p.t[0]);
        uut.w_ty.next = t_word(p.t[1]);
        uut.w_tz.next = t_word(p.t[2]);
        uut.w_roll.next = u64::from(p.rpy[0]).to_bits();
        uut.w_pitch.next = u64::from(p.rpy[1]).to_bits();
        uut.w_yaw.next = u64::from(p.rpy[2]).to_bits();
        tick(uut);
    }
    uut.pose_we.next = false;
    uut.start.next = true;
    tick(uut);
    uut.start.next = false;
    let mut clocks = 0u64;
    for &p in &k.parents {
        uut.parent_valid.next = true;
        uut.parent.next = u64::from(p).to_bits();
        tick(uut);
        clocks += 1;
    }
    uut.parent_valid.next = false;
    while uut.busy.val() && clocks < (k.parents.len() + 4 * LATENCY) as u64 {
        tick(uut);
        clocks += 1;
    }
    let other = (1 - u64::from(k.bank)) << 10;
    let mut out = Vec::with_capacity(k.parents.len());
    for i in 0..k.parents.len() {
        uut.pose_raddr.next = (other | i as u64).to_bits();
        tick(uut);
        out.push(read_pose(uut));
    }
    (out, clocks)
}

pub fn run_rust_hdl(cases: &[Case]) -> Outcome {
    let mut uut = circuit();
    let mut cycles = 0;
    for (i, k) in cases.iter().enumerate() {
        let (got, clocks) = simulate_pass(&mut uut, k);
        cycles += clocks;
        let want = k.expected();
        let written = uut.written.val().to_u64() as usize;
        let bad = (0..want.len()).find(|&s| got[s] != want[s]);
        if bad.is_some() || written != want.len() || clocks != (want.len() + LATENCY) as u64 {
            let what = match bad {
                Some(s) => format!("slot {s}: {:?}, expected {:?}", got[s], want[s]),
                None => format!("{written} children in {clocks} clocks"),
            };
            return Outcome::failed(
                i,
                cases.len(),
                cycles,
                format!("mismatch: case {i} (M = {}): {what}", want.len()),
            );
        }
    }
    Outcome::all(cases.len(), cycles)
}

fn pose_slots(p: &PoseQ) -> String {
    let t = |x: i32| wrap(i64::from(x), T_BITS);
    hex_slots(&[
        t(p.t[0]),
        t(p.t[1]),
        t(p.t[2]),
        u64::from(p.rpy[0]),
        u64::from(p.rpy[1]),
        u64::from(p.rpy[2]),
    ])
}

/// The test bench run: 192-bit words (six 32-bit slots), per case a header {M, bank}, the six
/// seeds, the six sigmas, then M parent poses, M parent indices and M expected children (poses as
/// tx, ty, tz, roll, pitch, yaw).
pub fn bench(cases: &[Case]) -> Bench {
    let mut vectors = String::new();
    let mut words = 0;
    // the first expected child's tx of the middle case (or of a later one with parents)
    let mut probe = None;
    for (c, k) in cases.iter().enumerate() {
        if probe.is_none() && c >= cases.len() / 2 && !k.parents.is_empty() {
            probe = Some(Probe {
                entry: words + 3 + 2 * k.parents.len(),
                bit: 0,
                case: c,
            });
        }
        let m = k.parents.len() as u64;
        vectors += &hex_slots(&[m, u64::from(k.bank), 0, 0, 0, 0]);
        vectors += &hex_slots(&k.seeds.map(u64::from));
        vectors += &hex_slots(&k.sigma.map(u64::from));
        for p in &k.poses {
            vectors += &pose_slots(p);
        }
        for &p in &k.parents {
            vectors += &hex_slots(&[u64::from(p), 0, 0, 0, 0, 0]);
        }
        for c in k.expected() {
            vectors += &pose_slots(&c);
        }
        words += 3 + 3 * k.parents.len();
    }
    Bench {
        top: MODULE,
        rtl: verilog(),
        tb_name: "tb_diffuser",
        tb_text: include_str!("tb_diffuser.v"),
        vectors,
        params: vec![
            ("LATENCY", LATENCY.to_string()),
            ("SIGMA_BITS", SIGMA_BITS.to_string()),
            ("TRANSLATION_BITS", TRANSLATION_BITS.to_string()),
            ("ANGLE_BITS", ANGLE_BITS.to_string()),
            ("SAMPLE_INDEX_BITS", SAMPLE_INDEX_BITS.to_string()),
            ("SAMPLE_COUNT_BITS", SAMPLE_COUNT_BITS.to_string()),
        ],
        args: Vec::new(),
        defines: Vec::new(),
        cases: cases.len(),
        probe,
    }
}

crate::cosim_contract!(
    Diffuser,
    "diffuser",
    aliases: ["diffuse"],
    clocks: |cases| {
        let slots: usize = cases.iter().map(|k| k.parents.len()).sum();
        (slots + cases.len() * LATENCY) as u64
    },
);
