//! Pose accuracy (PoseCNN / YCB-Video definitions, as the BOP toolkit computes them): ADD for
//! non-symmetric and ADD-S for symmetric objects, the accuracy-threshold curve up to 10 cm and its
//! area.

use kd_tree::KdTree;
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

/// A model's points for the pose metrics: every vertex of the mesh (as the BOP toolkit uses them),
/// with a k-d tree over them in the model frame for ADD-S's nearest-neighbour queries.
pub struct MetricPoints {
    points: Vec<[f64; 3]>,
    tree: KdTree<[f64; 3]>,
}

impl MetricPoints {
    /// The metric points of a mesh's vertices (at least one).
    pub fn new(vertices: &[[f64; 3]]) -> MetricPoints {
        assert!(!vertices.is_empty(), "a mesh has at least one vertex");
        MetricPoints {
            points: vertices.to_vec(),
            tree: KdTree::build_by_ordered_float(vertices.to_vec()),
        }
    }

    pub fn points(&self) -> &[[f64; 3]] {
        &self.points
    }

    /// ADD: the mean distance between corresponding model points, metres.
    pub fn add(&self, est: &Rigid, gt: &Rigid) -> f64 {
        self.points
            .iter()
            .map(|p| (est.apply(p) - gt.apply(p)).norm())
            .sum::<f64>()
            / self.points.len() as f64
    }

    /// ADD-S (Xiang et al., PoseCNN, 2018; the BOP toolkit's `adi` in `pose_error.py`): the mean,
    /// over the points of the model at the ground-truth pose, of the distance to the nearest point
    /// of the model at the estimated pose, metres.
    ///
    /// A rigid motion keeps distances, so the nearest estimated point of a ground-truth point g is
    /// the nearest model point of est^-1(g), mapped by est: one tree in the model frame serves
    /// every pose.
    pub fn add_s(&self, est: &Rigid, gt: &Rigid) -> f64 {
        let rt = est.r.transpose();
        self.points
            .iter()
            .map(|p| {
                let q = rt * (gt.apply(p) - est.t);
                self.tree
                    .nearest(&[q.x, q.y, q.z])
                    .expect("the tree holds every vertex")
                    .squared_distance
                    .sqrt()
            })
            .sum::<f64>()
            / self.points.len() as f64
    }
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

    fn shifted(gt: &Rigid, dx: f64) -> Rigid {
        Rigid {
            t: gt.t + Vector3::new(dx, 0.0, 0.0),
            ..*gt
        }
    }

    #[test]
    fn add_and_add_s() {
        let pts = MetricPoints::new(&[
            [0.1, 0.0, 0.0],
            [-0.1, 0.0, 0.0],
            [0.0, 0.1, 0.0],
            [0.0, -0.1, 0.0],
        ]);
        let gt = Rigid {
            r: Matrix3::identity(),
            t: Vector3::new(0.0, 0.0, 1.0),
        };
        assert!((pts.add(&shifted(&gt, 0.01), &gt) - 0.01).abs() < 1e-12);
        // a 180 degree turn about z maps the point set onto itself: ADD-S 0, ADD 0.2
        let turned = Rigid {
            r: Matrix3::new(-1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0),
            ..gt
        };
        assert!(pts.add_s(&turned, &gt) < 1e-12);
        assert!((pts.add(&turned, &gt) - 0.2).abs() < 1e-12);
    }

    /// Three points on the x axis at 0, 2 and 10 cm, the estimate shifted 10 cm along x. At the
    /// ground truth they sit at 0, 2, 10 cm; at the estimate at 10, 12, 20 cm. Over the ground
    /// truth's points (the field's direction) the nearest estimated points are 10, 8 and 0 cm
    /// away: ADD-S 6 cm. Over the estimate's points the nearest ground-truth points would be 0, 2
    /// and 10 cm away: 4 cm, the direction that must not come back.
    #[test]
    fn add_s_averages_over_the_ground_truth_points() {
        let pts = MetricPoints::new(&[[0.0, 0.0, 0.0], [0.02, 0.0, 0.0], [0.10, 0.0, 0.0]]);
        let gt = Rigid {
            r: Matrix3::identity(),
            t: Vector3::new(0.0, 0.0, 1.0),
        };
        let est = shifted(&gt, 0.10);
        assert!((pts.add_s(&est, &gt) - 0.06).abs() < 1e-12);
        assert!((pts.add_s(&gt, &est) - 0.04).abs() < 1e-12);
        // the same under a rotation of both poses: the tree's model-frame query holds for any R
        let (c, s) = (0.6f64, 0.8f64);
        let r = Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0);
        let gt_r = Rigid { r, ..gt };
        let est_r = Rigid {
            r,
            t: gt.t + r * Vector3::new(0.10, 0.0, 0.0),
        };
        assert!((pts.add_s(&est_r, &gt_r) - 0.06).abs() < 1e-12);
    }

    /// The tree's nearest neighbours against an all-pairs search, on scattered points plus a
    /// grid (hundreds of points sharing each coordinate, as a box mesh's vertices do).
    #[test]
    fn add_s_equals_the_all_pairs_search() {
        let mut r = crate::stimulus::SplitMix64::new(7);
        let mut u = || (r.next_u64() % 2001) as f64 / 10_000.0 - 0.1;
        let mut v: Vec<[f64; 3]> = (0..700).map(|_| [u(), u(), u()]).collect();
        let at = |k: usize| 0.02 * k as f64 - 0.09;
        for k in 0..1000 {
            v.push([at(k % 10), at(k / 10 % 10), at(k / 100)]);
        }
        let pts = MetricPoints::new(&v);
        let gt = Rigid {
            r: Matrix3::identity(),
            t: Vector3::new(0.01, -0.02, 0.8),
        };
        let (c, s) = (0.28f64, 0.96f64);
        let est = Rigid {
            r: Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c),
            t: Vector3::new(0.03, 0.0, 0.75),
        };
        let all_pairs = v
            .iter()
            .map(|p| {
                let g = gt.apply(p);
                v.iter()
                    .map(|q| (est.apply(q) - g).norm())
                    .fold(f64::INFINITY, f64::min)
            })
            .sum::<f64>()
            / v.len() as f64;
        assert!((pts.add_s(&est, &gt) - all_pairs).abs() < 1e-12);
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
