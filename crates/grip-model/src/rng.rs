//! The hardware random generator and its Gaussian: every bit the circuit must reproduce.
//!
//! - Uniform: xorshift32 (Marsaglia 2003, shifts 13, 17, 5), one XOR/shift network per stream.
//! - Streams: 6 diffusion streams (one per DoF: x, y, z, roll, pitch, yaw) and 1 resampling stream,
//!   seeded from the run's 64-bit seed through SplitMix64 (a zero state is replaced by 1).
//! - Gaussian: sum of four 16-bit uniforms (two xorshift32 steps: low then high halves),
//!   centred and scaled by sqrt(3) to unit variance in Q.16:
//!   `g = ((u0 + u1 + u2 + u3 - 131070) * 113512) >> 16`. Range +-3.46 sigma; the tails beyond
//!   are cut (Irwin-Hall with n = 4).

use crate::stimulus::SplitMix64;

/// One xorshift32 stream.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Xorshift32(pub u32);

impl Xorshift32 {
    #[inline]
    pub fn next_u32(&mut self) -> u32 {
        let mut x = self.0;
        x ^= x << 13;
        x ^= x >> 17;
        x ^= x << 5;
        self.0 = x;
        x
    }

    /// A standard normal deviate in Q.16 (see the module doc).
    #[inline]
    pub fn gaussian_q16(&mut self) -> i32 {
        let a = self.next_u32();
        let b = self.next_u32();
        let sum = (a & 0xFFFF) + (a >> 16) + (b & 0xFFFF) + (b >> 16);
        (((i64::from(sum) - 131_070) * SQRT3_Q16) >> 16) as i32
    }

    /// A uniform integer in [0, n): `(u * n) >> 32` (n = 0 gives 0).
    #[inline]
    pub fn below(&mut self, n: u32) -> u32 {
        ((u64::from(self.next_u32()) * u64::from(n)) >> 32) as u32
    }
}

/// round(sqrt(3) * 2^16).
pub const SQRT3_Q16: i64 = 113_512;

/// Number of diffusion streams (one per DoF).
pub const DOF: usize = 6;

/// The seven streams of the sampler.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct HwRng {
    pub dof: [Xorshift32; DOF],
    pub resample: Xorshift32,
}

impl HwRng {
    pub fn new(seed: u64) -> HwRng {
        let mut sm = SplitMix64::new(seed);
        let mut stream = || {
            let s = (sm.next_u64() >> 32) as u32;
            Xorshift32(if s == 0 { 1 } else { s })
        };
        let dof = [stream(), stream(), stream(), stream(), stream(), stream()];
        HwRng {
            dof,
            resample: stream(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn xorshift_known_sequence() {
        // Marsaglia's xorshift32 from state 1
        let mut x = Xorshift32(1);
        assert_eq!(x.next_u32(), 270_369);
        assert_eq!(x.next_u32(), 67_634_689);
        assert_eq!(x.next_u32(), 2_647_435_461);
    }

    #[test]
    fn gaussian_moments_and_range() {
        let mut x = Xorshift32(0x1234_5678);
        let n = 200_000;
        let (mut s1, mut s2, mut lo, mut hi) = (0f64, 0f64, i32::MAX, i32::MIN);
        for _ in 0..n {
            let g = x.gaussian_q16();
            let f = f64::from(g) / 65536.0;
            s1 += f;
            s2 += f * f;
            lo = lo.min(g);
            hi = hi.max(g);
        }
        let mean = s1 / n as f64;
        let var = s2 / n as f64 - mean * mean;
        assert!(mean.abs() < 0.01, "mean {mean}");
        assert!((var - 1.0).abs() < 0.02, "variance {var}");
        let bound = (2.0 * 3f64.sqrt() * 65536.0) as i32 + 2;
        assert!(lo >= -bound && hi <= bound);
    }

    #[test]
    fn streams_differ_and_are_reproducible() {
        let a = HwRng::new(7);
        let b = HwRng::new(7);
        assert_eq!(a, b);
        let c = HwRng::new(8);
        assert_ne!(a, c);
        for k in 0..DOF {
            for m in k + 1..DOF {
                assert_ne!(a.dof[k], a.dof[m]);
            }
        }
    }
}
