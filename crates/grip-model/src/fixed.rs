//! Every fixed-point format of the model in one place.
//!
//! The hardware and the model share these definitions; `docs/fixed-point.md` is their prose twin.
//! Host-side quantisation of floats (poses, meshes, camera, configuration) rounds to nearest with ties
//! to even (the `fixed` crate's `from_num`); everything after quantisation is integer arithmetic whose
//! rounding is spelled out where it happens.

use fixed::types::{I16F16, I24F8, U16F16};

/// Lengths: millimetres with 8 fraction bits (one unit `L` = 1/256 mm, about 3.9 um).
/// Mesh vertices, translations and camera-space coordinates use it.
pub type Length = I24F8;
/// Fraction bits of [`Length`].
pub const LENGTH_FRAC: u32 = 8;

/// Sines, cosines and rotation-matrix entries: Q2.16, signed 18 bits in hardware (one DSP48E2 B port).
pub type Trig = I16F16;
/// Fraction bits of [`Trig`].
pub const TRIG_FRAC: u32 = 16;

/// Ratios, alphas, detection scores and weights: unsigned Q1.16 (17 bits; 1.0 = 65536).
pub type Ratio = U16F16;
/// Fraction bits of [`Ratio`].
pub const RATIO_FRAC: u32 = 16;
/// 1.0 in [`Ratio`] bits.
pub const RATIO_ONE: u32 = 1 << RATIO_FRAC;

/// Camera intrinsics (fx, fy, cx, cy) in pixels with 8 fraction bits.
pub type Intrinsic = I24F8;
/// Fraction bits of [`Intrinsic`].
pub const INTRINSIC_FRAC: u32 = 8;

/// Angles are 16-bit binary angles: 65536 units per turn, so wrap-around is free.
pub const ANGLE_BITS: usize = 16;

/// Projected vertex coordinates: window pixels with 4 sub-pixel fraction bits, signed 16 bits.
pub const SUBPIXEL_FRAC: u32 = 4;
/// Guard band: projected coordinates must satisfy -2^15 <= x, y < 2^15 (i.e. |x| < 2048 pixels).
pub const GUARD_BAND_SUB: i64 = 1 << 15;

/// Near plane, in [`Length`] units: 2^14 L = 64 mm. A vertex nearer than this culls its triangles.
pub const Z_NEAR_L: i64 = 1 << 14;
/// Far limit, in [`Length`] units: 2^24 L = 65.536 m, the range of a 16-bit millimetre depth.
pub const Z_FAR_L: i64 = 1 << 24;

/// Vertex reciprocal: `w = floor(2^RECIP_SHIFT / Z)` with Z in [`Length`] units (a pipelined
/// restoring divider in hardware). For Z in [2^14, 2^24) it lies in (2^14, 2^24].
pub const RECIP_SHIFT: u32 = 38;

/// Per-pixel depth: `depth_mm = round(2^DEPTH_SHIFT * D / S)` (see `raster`); 2^30 = 2^38 / 2^8.
pub const DEPTH_SHIFT: u32 = RECIP_SHIFT - LENGTH_FRAC;

/// Largest depth word; depths saturate here.
pub const DEPTH_MAX: u16 = u16::MAX;

// Total widths of the formats in hardware: the circuits' ports and registers use these names,
// the benches receive them as Verilog parameters where they read a word of that format.

/// A mesh vertex coordinate: [`Length`] bits, signed, 20 bits (+-2 m from the model origin).
pub const VERTEX_BITS: usize = 20;
/// A translation coordinate: [`Length`] bits, signed, 25 bits (+-60 m).
pub const TRANSLATION_BITS: usize = 25;
/// A rotation-matrix entry, sine or cosine: [`Trig`] Q2.16, signed, 18 bits (one DSP48E2 B
/// port).
pub const TRIG_BITS: usize = 2 + TRIG_FRAC as usize;
/// A ratio, alpha, score or weight: [`Ratio`] Q1.16, unsigned, 17 bits.
pub const RATIO_BITS: usize = 1 + RATIO_FRAC as usize;
/// A depth word: unsigned millimetres, 16 bits (0 = no surface).
pub const DEPTH_BITS: usize = 16;
/// A projected window coordinate: pixels with [`SUBPIXEL_FRAC`] fraction bits, signed, 16 bits.
pub const SUBPIXEL_BITS: usize = 16;
/// An edge function's delta `xb - xa` or `yb - ya`: a [`SUBPIXEL_BITS`] difference, 17 bits.
pub const EDGE_DELTA_BITS: usize = SUBPIXEL_BITS + 1;
/// Twice a triangle's area in 1/256 px^2 (`D`, > 0 after setup): the difference of two
/// [`EDGE_DELTA_BITS`] x [`EDGE_DELTA_BITS`] products, unsigned, 34 bits.
pub const AREA_BITS: usize = 2 * EDGE_DELTA_BITS;
/// An edge function's value at a sample point, 1/256 px^2, two's complement: what the
/// traversal steps from pixel to pixel (`E(p) = (px - xa) dy - (py - ya) dx` of window
/// coordinates in 1/16 px).
pub const EDGE_VALUE_BITS: usize = 36;
/// A vertex reciprocal `w = floor(2^RECIP_SHIFT / Z)` in (2^14, 2^24]: unsigned, 25 bits.
pub const RECIP_BITS: usize = 25;
/// A pixel row or column, 0..`camera::MAX_FRAME_SIZE`: 10 bits.
pub const PIXEL_BITS: usize = 10;
/// A frame side, 1..=`camera::MAX_FRAME_SIZE`: 11 bits.
pub const FRAME_SIDE_BITS: usize = PIXEL_BITS + 1;
const _: () = assert!(1 << PIXEL_BITS == crate::camera::MAX_FRAME_SIZE as usize);
/// A diffusion sigma: unsigned, in [`Length`] units (translations) or binary-angle units
/// (rotations), 17 bits.
pub const SIGMA_BITS: usize = 17;

// Limits of the hardware, each defined once.

/// A mesh entry's index (a vertex, or a triangle of the mesh): meshes of up to
/// [`HW_MAX_MESH`] vertices and as many triangles.
pub const MESH_INDEX_BITS: usize = 12;
/// The accelerator's largest mesh capacity, vertices and triangles each.
pub const HW_MAX_MESH: usize = 1 << MESH_INDEX_BITS;
/// A mesh's vertex or triangle count, 0..=[`HW_MAX_MESH`].
pub const MESH_COUNT_BITS: usize = MESH_INDEX_BITS + 1;
/// The camera on chip: a focal length (fx, fy: [`Intrinsic`] pixels, unsigned, below 8,192
/// px), a principal-point coordinate (cx, cy: two's complement) and the frame's first column or
/// row in the full image (u0, v0, below 8,192).
pub const FOCAL_BITS: usize = 21;
pub const PRINCIPAL_BITS: usize = 22;
pub const ORIGIN_BITS: usize = 13;
/// A load-stream header's count and a payload word's entry: up to the 65,536 words of the
/// largest observation window, 17 bits.
pub const LOAD_COUNT_BITS: usize = 17;

/// The accelerator's largest M: every sampling block holds this many samples.
pub const HW_MAX_SAMPLES: usize = 1024;
/// A sample index, 0..[`HW_MAX_SAMPLES`]: 10 bits.
pub const SAMPLE_INDEX_BITS: usize = 10;
/// A sample count, 0..=[`HW_MAX_SAMPLES`]: 11 bits.
pub const SAMPLE_COUNT_BITS: usize = SAMPLE_INDEX_BITS + 1;
const _: () = assert!(1 << SAMPLE_INDEX_BITS == HW_MAX_SAMPLES);
/// A cumulative weight of the resampler: a sum of up to [`HW_MAX_SAMPLES`] weights (each below
/// 2^[`RATIO_BITS`], so below 2^27), 28 bits.
pub const CDF_BITS: usize = 28;
const _: () = assert!(HW_MAX_SAMPLES * (1 << RATIO_BITS) <= 1 << CDF_BITS);
/// An xorshift32 stream's state (the diffusion's and the resampling's random streams).
pub const RNG_STATE_BITS: usize = 32;
/// The resampling sharpness beta (`sampling::MAX_SHARPNESS` = 255).
pub const SHARPNESS_BITS: usize = 8;
/// The stall rule's patience and its count of stale iterations (`sampling::StallRule`): 0..=255.
pub const PATIENCE_BITS: usize = 8;
/// Largest patience.
pub const MAX_PATIENCE: u32 = (1 << PATIENCE_BITS) - 1;

/// `round(a * b / 2^16)` for Q.16 products, ties towards +infinity (add half, arithmetic shift).
#[inline]
pub fn mul_q16(a: i64, b: i64) -> i64 {
    (a * b + (1 << 15)) >> 16
}

/// Floor division of a signed dividend by a positive divisor.
#[inline]
pub fn div_floor(n: i64, d: i64) -> i64 {
    debug_assert!(d > 0);
    n.div_euclid(d)
}

/// `round(n / d)` for a positive divisor, ties towards +infinity.
#[inline]
pub fn div_round(n: i64, d: i64) -> i64 {
    debug_assert!(d > 0);
    (2 * n + d).div_euclid(2 * d)
}

/// `min(floor(num * 2^16 / den), 2^16)`, 0 when `den` is 0: the ratio of two counts as
/// [`Ratio`] bits. Counts from one frame always have `num <= den`; the saturation at 1.0 only
/// defines what the weight unit does with inconsistent counts (it never wraps).
#[inline]
pub fn ratio_q16(num: u32, den: u32) -> u32 {
    if den == 0 {
        0
    } else if num >= den {
        RATIO_ONE
    } else {
        ((u64::from(num) << RATIO_FRAC) / u64::from(den)) as u32
    }
}

/// Quantise metres to [`Length`] bits, `None` when out of range or not finite.
pub fn metres_to_length_bits(m: f64) -> Option<i32> {
    if !m.is_finite() {
        return None;
    }
    Length::checked_from_num(m * 1000.0).map(Length::to_bits)
}

/// Quantise radians to a 16-bit binary angle (round to nearest, modulo one turn).
pub fn radians_to_angle(rad: f64) -> Option<u16> {
    if !rad.is_finite() {
        return None;
    }
    let turns = (rad / std::f64::consts::TAU).rem_euclid(1.0);
    Some(((turns * 65536.0).round() as u32 & 0xFFFF) as u16)
}

/// A binary angle back to radians in [0, 2 pi).
pub fn angle_to_radians(a: u16) -> f64 {
    f64::from(a) * std::f64::consts::TAU / 65536.0
}

/// Quantise a float in [0, 1] to [`Ratio`] bits.
pub fn unit_to_ratio_bits(x: f64) -> Option<u32> {
    if !x.is_finite() || !(0.0..=1.0).contains(&x) {
        return None;
    }
    Ratio::checked_from_num(x).map(Ratio::to_bits)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounding_helpers() {
        assert_eq!(mul_q16(1 << 16, 12345), 12345);
        assert_eq!(mul_q16(-(1 << 16), 12345), -12345);
        assert_eq!(mul_q16(1 << 15, 3), 2); // 1.5 rounds up
        assert_eq!(mul_q16(1 << 15, -3), -1); // -1.5 rounds towards +inf
        assert_eq!(div_round(7, 2), 4);
        assert_eq!(div_round(-7, 2), -3);
        assert_eq!(div_floor(-7, 2), -4);
        assert_eq!(ratio_q16(0, 0), 0);
        assert_eq!(ratio_q16(5, 5), RATIO_ONE);
        assert_eq!(ratio_q16(1, 3), 21845);
    }

    #[test]
    fn quantisers() {
        assert_eq!(metres_to_length_bits(0.001), Some(256));
        assert_eq!(metres_to_length_bits(f64::NAN), None);
        assert_eq!(metres_to_length_bits(1e9), None);
        assert_eq!(radians_to_angle(std::f64::consts::PI), Some(32768));
        assert_eq!(radians_to_angle(-std::f64::consts::FRAC_PI_2), Some(49152));
        assert_eq!(radians_to_angle(std::f64::consts::TAU), Some(0));
        assert_eq!(unit_to_ratio_bits(1.0), Some(65536));
        assert_eq!(unit_to_ratio_bits(1.5), None);
    }
}
