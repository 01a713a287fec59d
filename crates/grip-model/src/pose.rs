//! 6-DoF poses and the hardware's rotation: `R = Rz(yaw) * Ry(pitch) * Rx(roll)`, a model point `p`
//! maps to `R p + t` (OpenCV camera frame: x right, y down, z forward).
//!
//! The fixed-point rotation uses a quarter-wave sine table (4097 words of Q2.16, indexed by the top
//! 14 bits of the rounded binary angle) and a fixed order of rounded Q.16 products, so the hardware's
//! pose-to-rotation unit reproduces every bit.

use crate::error::InputError;
use crate::fixed::{self, mul_q16, Length, Trig, TRIG_FRAC};
use nalgebra::{Matrix3, Vector3};
use std::sync::OnceLock;

/// Largest accepted translation component, metres (the [`Length`] format reaches 8,388 m; poses
/// further than the 16-bit depth range are pointless, and this keeps camera-space sums in range).
pub const MAX_TRANSLATION_M: f64 = 60.0;

/// A pose in SI units: metres and radians.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    pub t: [f64; 3],
    /// roll, pitch, yaw
    pub rpy: [f64; 3],
}

impl Pose {
    /// Parse `x,y,z,roll,pitch,yaw` (metres, radians).
    pub fn parse(s: &str) -> Result<Pose, InputError> {
        let bad = |why: &str| InputError::new(format!("--pose '{s}': {why}"));
        let parts: Vec<&str> = s.split(',').map(str::trim).collect();
        if parts.len() != 6 {
            return Err(bad(&format!(
                "expected 6 comma-separated numbers x,y,z,roll,pitch,yaw, got {}",
                parts.len()
            )));
        }
        let mut v = [0.0; 6];
        for (k, p) in parts.iter().enumerate() {
            v[k] = p
                .parse::<f64>()
                .map_err(|_| bad(&format!("'{p}' is not a number")))?;
            if !v[k].is_finite() {
                return Err(bad(&format!("'{p}' is not finite")));
            }
        }
        let pose = Pose {
            t: [v[0], v[1], v[2]],
            rpy: [v[3], v[4], v[5]],
        };
        pose.validate().map_err(|e| bad(&e))?;
        Ok(pose)
    }

    /// Range checks shared by every constructor that takes user input.
    pub fn validate(&self) -> Result<(), String> {
        for (name, &x) in ["x", "y", "z"].iter().zip(&self.t) {
            if !x.is_finite() || x.abs() > MAX_TRANSLATION_M {
                return Err(format!(
                    "translation {name} = {x} m is outside +-{MAX_TRANSLATION_M} m"
                ));
            }
        }
        for (name, &a) in ["roll", "pitch", "yaw"].iter().zip(&self.rpy) {
            if !a.is_finite() || a.abs() > 1e6 {
                return Err(format!("angle {name} = {a} rad is not a usable angle"));
            }
        }
        Ok(())
    }

    /// The exact rotation in f64.
    pub fn rotation(&self) -> Matrix3<f64> {
        let [r, p, y] = self.rpy;
        let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, r.cos(), -r.sin(), 0.0, r.sin(), r.cos());
        let ry = Matrix3::new(p.cos(), 0.0, p.sin(), 0.0, 1.0, 0.0, -p.sin(), 0.0, p.cos());
        let rz = Matrix3::new(y.cos(), -y.sin(), 0.0, y.sin(), y.cos(), 0.0, 0.0, 0.0, 1.0);
        rz * ry * rx
    }

    /// The pose of rotation `r` (`R = Rz Ry Rx`, the inverse of [`Pose::rotation`] up to angle
    /// wrapping) and translation `t` in metres.
    pub fn from_rotation(r: &Matrix3<f64>, t: [f64; 3]) -> Pose {
        Pose {
            t,
            rpy: [
                r[(2, 1)].atan2(r[(2, 2)]),
                (-r[(2, 0)]).clamp(-1.0, 1.0).asin(),
                r[(1, 0)].atan2(r[(0, 0)]),
            ],
        }
    }

    pub fn translation(&self) -> Vector3<f64> {
        Vector3::new(self.t[0], self.t[1], self.t[2])
    }

    /// Quantise to the hardware's pose word. Panics never: out-of-range input is rejected by
    /// [`Pose::validate`], and this saturates what slips past it.
    pub fn quantize(&self) -> PoseQ {
        let t = self.t.map(|m| {
            fixed::metres_to_length_bits(m.clamp(-MAX_TRANSLATION_M, MAX_TRANSLATION_M))
                .unwrap_or(0)
        });
        let rpy = self.rpy.map(|a| fixed::radians_to_angle(a).unwrap_or(0));
        PoseQ { t, rpy }
    }
}

/// The hardware pose word: translation in [`Length`] bits, angles as 16-bit binary angles.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PoseQ {
    pub t: [i32; 3],
    pub rpy: [u16; 3],
}

impl PoseQ {
    /// Back to SI units (exactly the values the fixed-point engine uses).
    pub fn to_pose(&self) -> Pose {
        Pose {
            t: self
                .t
                .map(|b| Length::from_bits(b).to_num::<f64>() / 1000.0),
            rpy: self.rpy.map(fixed::angle_to_radians),
        }
    }

    /// The fixed-point rotation (Q2.16 entries, row-major).
    pub fn rotation(&self) -> [[i64; 3]; 3] {
        rotation_q16(self.rpy)
    }
}

/// Entries of the quarter-wave table: sin(i * pi / 8192) for i in 0..=4096, Q.16, rounded.
pub const SINE_TABLE_LEN: usize = 4097;

/// The quarter-wave sine table (computed once; `sine_table_is_libm_proof` shows no entry sits near a
/// rounding boundary, so any correctly rounded-to-1-ulp `sin` gives the same table).
pub fn sine_table() -> &'static [i32; SINE_TABLE_LEN] {
    static TABLE: OnceLock<[i32; SINE_TABLE_LEN]> = OnceLock::new();
    TABLE.get_or_init(|| {
        let mut t = [0i32; SINE_TABLE_LEN];
        for (i, e) in t.iter_mut().enumerate() {
            let x = (i as f64 * std::f64::consts::PI / 8192.0).sin();
            *e = Trig::from_num(x).to_bits();
        }
        t
    })
}

/// sin of a binary angle, Q.16: the angle is rounded to 14 bits (`(a + 2) >> 2`), the top two bits
/// pick the quadrant, the low 12 index the table (mirrored in quadrants 1 and 3).
#[inline]
pub fn sin_q16(a: u16) -> i64 {
    let k = ((u32::from(a) + 2) >> 2) & 0x3FFF;
    let quadrant = k >> 12;
    let idx = (k & 0xFFF) as usize;
    let t = sine_table();
    let v = match quadrant {
        0 => t[idx],
        1 => t[4096 - idx],
        2 => -t[idx],
        _ => -t[4096 - idx],
    };
    i64::from(v)
}

/// cos of a binary angle, Q.16: `sin(a + quarter turn)`.
#[inline]
pub fn cos_q16(a: u16) -> i64 {
    sin_q16(a.wrapping_add(1 << 14))
}

/// `R = Rz(yaw) Ry(pitch) Rx(roll)` in Q2.16 with the hardware's product order:
/// every product is [`mul_q16`]-rounded, the three-factor terms as `(a*b)*c`.
/// |entry| <= 1 + 3 * 2^-16, so Q2.16 never saturates.
pub fn rotation_q16(rpy: [u16; 3]) -> [[i64; 3]; 3] {
    let (sr, cr) = (sin_q16(rpy[0]), cos_q16(rpy[0]));
    let (sp, cp) = (sin_q16(rpy[1]), cos_q16(rpy[1]));
    let (sy, cy) = (sin_q16(rpy[2]), cos_q16(rpy[2]));
    let cysp = mul_q16(cy, sp);
    let sysp = mul_q16(sy, sp);
    [
        [
            mul_q16(cy, cp),
            mul_q16(cysp, sr) - mul_q16(sy, cr),
            mul_q16(cysp, cr) + mul_q16(sy, sr),
        ],
        [
            mul_q16(sy, cp),
            mul_q16(sysp, sr) + mul_q16(cy, cr),
            mul_q16(sysp, cr) - mul_q16(cy, sr),
        ],
        [-sp, mul_q16(cp, sr), mul_q16(cp, cr)],
    ]
}

/// Q.16 rotation entries as floats.
pub fn rotation_q16_to_f64(r: &[[i64; 3]; 3]) -> Matrix3<f64> {
    let s = f64::from(1u32 << TRIG_FRAC);
    Matrix3::from_fn(|i, j| r[i][j] as f64 / s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn from_rotation_inverts_rotation() {
        // roll and yaw over a whole turn, pitch short of the poles (where rpy is not unique)
        for k in 0..200 {
            let f = k as f64;
            let rpy = [
                (f * 0.731).sin() * 3.1,
                (f * 1.377).sin() * 1.5,
                (f * 0.419).cos() * 3.1,
            ];
            let p = Pose {
                t: [0.01 * f, -0.02, 0.7],
                rpy,
            };
            let q = Pose::from_rotation(&p.rotation(), p.t);
            assert_eq!(q.t, p.t);
            for (a, b) in q.rpy.iter().zip(&rpy) {
                assert!((a - b).abs() < 1e-12, "{rpy:?} -> {:?}", q.rpy);
            }
        }
    }

    #[test]
    fn sine_table_is_libm_proof() {
        // Every entry's exact value is at least 1e-6 LSB away from a rounding tie, far more than the
        // 1-ulp spread between libm implementations.
        for i in 0..SINE_TABLE_LEN {
            let x = (i as f64 * std::f64::consts::PI / 8192.0).sin() * 65536.0;
            let frac = x - x.floor();
            assert!((frac - 0.5).abs() > 1e-6, "entry {i} sits on a tie: {x}");
        }
        let t = sine_table();
        assert_eq!(t[0], 0);
        assert_eq!(t[4096], 65536);
        assert_eq!(t[2048], 46341); // sin(pi/4) * 65536 = 46340.95
    }

    #[test]
    fn sine_quadrants() {
        assert_eq!(sin_q16(0), 0);
        assert_eq!(sin_q16(16384), 65536);
        assert_eq!(sin_q16(32768), 0);
        assert_eq!(sin_q16(49152), -65536);
        assert_eq!(cos_q16(0), 65536);
        assert_eq!(cos_q16(32768), -65536);
        // the 14-bit rounding wraps the last angles of the turn to 0
        assert_eq!(sin_q16(65535), 0);
        for a in (0..=65535u16).step_by(97) {
            let x = fixed::angle_to_radians(a);
            let err = (sin_q16(a) as f64 / 65536.0 - x.sin()).abs();
            // table step pi/8192 -> at most half a step of angle plus half an LSB
            assert!(
                err <= std::f64::consts::PI / 16384.0 + 1.0 / 131072.0,
                "a={a} err={err}"
            );
        }
    }

    #[test]
    fn fixed_rotation_tracks_float() {
        let mut worst = 0.0f64;
        for k in 0..2000u32 {
            let rpy = [
                (k.wrapping_mul(40503) & 0xFFFF) as u16,
                (k.wrapping_mul(7919) & 0xFFFF) as u16,
                (k.wrapping_mul(104729) & 0xFFFF) as u16,
            ];
            let q = PoseQ { t: [0; 3], rpy };
            let rf = rotation_q16_to_f64(&q.rotation());
            let exact = q.to_pose().rotation();
            worst = worst.max((rf - exact).amax());
            for row in q.rotation() {
                for e in row {
                    assert!(e.abs() <= 65536 + 3, "entry {e} out of Q2.16 bound");
                }
            }
        }
        // angle rounding to 14 bits (<= 1.9e-4 rad per angle) dominates
        assert!(worst < 6e-4, "worst entry error {worst}");
    }

    #[test]
    fn parse_errors_name_the_input() {
        for bad in [
            "1,2,3",
            "a,0,0,0,0,0",
            "0,0,NaN,0,0,0",
            "0,0,inf,0,0,0",
            "0,0,100,0,0,0",
        ] {
            let e = Pose::parse(bad).unwrap_err().to_string();
            assert!(e.contains(bad), "{e}");
        }
        let p = Pose::parse("0.1, -0.2, 0.7, 0.5, -1, 3").unwrap();
        assert_eq!(p.t, [0.1, -0.2, 0.7]);
    }
}
