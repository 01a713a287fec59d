//! Pose accuracy (PoseCNN / YCB-Video definitions): ADD for non-symmetric and ADD-S for symmetric
//! objects, the accuracy-threshold curve up to 10 cm and its area.

use nalgebra::{Matrix3, Vector3};

/// A rigid transform: rotation and translation in metres.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rigid {
    pub r: Matrix3<f64>,
    pub t: Vector3<f64>,
}

impl Rigid {
    pub fn apply(&self, p: &[f64; 3]) -> Vector3<f64> {
        self.r * Vector3::new(p[0], p[1], p[2]) + self.t
    }
    /// From BOP's row-major R and t in mm.
    pub fn from_bop(r: &[f64; 9], t_mm: &[f64; 3]) -> Rigid {
        Rigid {
            r: Matrix3::from_row_slice(r),
            t: Vector3::new(t_mm[0], t_mm[1], t_mm[2]) / 1000.0,
        }
    }
}

/// Mean distance between corresponding model points (ADD), metres.
pub fn add(points: &[[f64; 3]], est: &Rigid, gt: &Rigid) -> f64 {
    points
        .iter()
        .map(|p| (est.apply(p) - gt.apply(p)).norm())
        .sum::<f64>()
        / points.len() as f64
}

/// Mean distance from each estimated point to the nearest ground-truth point (ADD-S), metres.
pub fn add_s(points: &[[f64; 3]], est: &Rigid, gt: &Rigid) -> f64 {
    let g: Vec<Vector3<f64>> = points.iter().map(|p| gt.apply(p)).collect();
    points
        .iter()
        .map(|p| {
            let e = est.apply(p);
            g.iter()
                .map(|q| (e - q).norm_squared())
                .fold(f64::INFINITY, f64::min)
                .sqrt()
        })
        .sum::<f64>()
        / points.len() as f64
}

/// Up to this many points are used (a deterministic stride subsample of the vertices).
pub const MAX_METRIC_POINTS: usize = 2000;

/// Vertices for the metrics.
pub fn metric_points(vertices: &[[f64; 3]]) -> Vec<[f64; 3]> {
    let stride = vertices.len().div_ceil(MAX_METRIC_POINTS).max(1);
    vertices.iter().step_by(stride).copied().collect()
}

/// Largest threshold of the accuracy curve, metres.
pub const AUC_MAX_M: f64 = 0.10;

/// Share of errors below each threshold in `thresholds`.
pub fn accuracy_curve(errors: &[f64], thresholds: &[f64]) -> Vec<f64> {
    thresholds
        .iter()
        .map(|&th| {
            if errors.is_empty() {
                0.0
            } else {
                errors.iter().filter(|&&e| e < th).count() as f64 / errors.len() as f64
            }
        })
        .collect()
}

/// Area under the accuracy-threshold curve from 0 to 10 cm, normalised to 0..100 (YCB-Video),
/// by the trapezoid rule on 1,000 steps.
pub fn auc(errors: &[f64]) -> f64 {
    let n = 1000;
    let th: Vec<f64> = (0..=n).map(|k| AUC_MAX_M * k as f64 / n as f64).collect();
    let acc = accuracy_curve(errors, &th);
    let area: f64 = acc.windows(2).map(|w| (w[0] + w[1]) / 2.0).sum::<f64>() / n as f64;
    100.0 * area
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn add_and_add_s() {
        let pts = [
            [0.1, 0.0, 0.0],
            [-0.1, 0.0, 0.0],
            [0.0, 0.1, 0.0],
            [0.0, -0.1, 0.0],
        ];
        let gt = Rigid {
            r: Matrix3::identity(),
            t: Vector3::new(0.0, 0.0, 1.0),
        };
        let shifted = Rigid {
            t: Vector3::new(0.01, 0.0, 1.0),
            ..gt
        };
        assert!((add(&pts, &shifted, &gt) - 0.01).abs() < 1e-12);
        // a 180 degree turn about z maps the point set onto itself: ADD-S 0, ADD 0.2
        let turned = Rigid {
            r: Matrix3::new(-1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0),
            ..gt
        };
        assert!(add_s(&pts, &turned, &gt) < 1e-12);
        assert!((add(&pts, &turned, &gt) - 0.2).abs() < 1e-12);
    }

    #[test]
    fn auc_of_known_sets() {
        assert!((auc(&[0.0; 10]) - 100.0).abs() < 0.1);
        assert_eq!(auc(&[1.0; 10]), 0.0);
        // uniform errors on [0, 10 cm]: the curve is the diagonal, area 50
        let e: Vec<f64> = (0..10_000)
            .map(|k| 0.1 * (k as f64 + 0.5) / 10_000.0)
            .collect();
        assert!((auc(&e) - 50.0).abs() < 0.2);
    }
}
