//! Deterministic stimulus for tests, comparisons and benchmarks: a SplitMix64 generator and random
//! views of an object at a given distance. Not the hardware's RNG (that belongs to the sampler).

use crate::camera::Camera;
use crate::pose::Pose;

/// SplitMix64 (Steele, Lea, Flood 2014): tiny, seedable, good enough for test stimulus.
#[derive(Clone, Debug)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    pub fn new(seed: u64) -> Self {
        SplitMix64(seed)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
}

/// A random pose: distance in [z_lo, z_hi] m, centre projected within `spread` pixels of the
/// principal point, orientation uniform over roll/pitch/yaw.
pub fn random_view_pose(
    rng: &mut SplitMix64,
    cam: &Camera,
    z_lo: f64,
    z_hi: f64,
    spread: f64,
) -> Pose {
    let z = rng.range(z_lo, z_hi);
    let du = rng.range(-spread, spread);
    let dv = rng.range(-spread, spread);
    let tau = std::f64::consts::TAU;
    Pose {
        t: [du / cam.fx * z, dv / cam.fy * z, z],
        rpy: [
            rng.range(0.0, tau),
            rng.range(0.0, tau),
            rng.range(0.0, tau),
        ],
    }
}
