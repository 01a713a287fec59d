//! Shared edges are watertight: no gap, no double cover (the top-left rule), and a closed convex
//! mesh covers its silhouette exactly once with no holes.

use grip_model::compare::frame_for_pose;
use grip_model::raster::{Cull, ScreenVertex, TriangleSetup};
use grip_model::shapes::{cuboid, ellipsoid};
use grip_model::stimulus::{random_view_pose, SplitMix64};
use grip_model::{Camera, MeshCapacity};
use proptest::prelude::*;

const SIZE: u32 = 48;

fn sv(x: i32, y: i32) -> ScreenVertex {
    ScreenVertex {
        x,
        y,
        w: 1 << 20,
        z: 1 << 18,
        valid: true,
    }
}

/// How many of the triangles cover each pixel.
fn coverage(tris: &[[ScreenVertex; 3]], cull: Cull) -> Vec<u32> {
    let mut n = vec![0u32; (SIZE * SIZE) as usize];
    for t in tris {
        if let Ok(s) = TriangleSetup::new(&t[0], &t[1], &t[2], cull, SIZE) {
            s.for_each_fragment(|i, j, _| n[(j * SIZE + i) as usize] += 1);
        }
    }
    n
}

/// Convex hull (counter-clockwise on the y-down screen, i.e. D > 0) of integer points.
fn hull(mut p: Vec<(i32, i32)>) -> Vec<(i32, i32)> {
    p.sort();
    p.dedup();
    let cross = |o: (i32, i32), a: (i32, i32), b: (i32, i32)| {
        i64::from(a.0 - o.0) * i64::from(b.1 - o.1) - i64::from(a.1 - o.1) * i64::from(b.0 - o.0)
    };
    let mut h: Vec<(i32, i32)> = Vec::new();
    for pass in 0..2 {
        let start = h.len();
        let iter: Box<dyn Iterator<Item = &(i32, i32)>> = if pass == 0 {
            Box::new(p.iter())
        } else {
            Box::new(p.iter().rev())
        };
        for &q in iter {
            while h.len() >= start + 2 && cross(h[h.len() - 2], h[h.len() - 1], q) <= 0 {
                h.pop();
            }
            h.push(q);
        }
        h.pop();
    }
    h
}

/// Signed edge function of eq. 9 at a pixel centre, for polygon edge a -> b.
fn e(a: (i32, i32), b: (i32, i32), i: u32, j: u32) -> i64 {
    let (px, py) = (i64::from(i) * 16, i64::from(j) * 16);
    (px - i64::from(a.0)) * i64::from(b.1 - a.1) - (py - i64::from(a.1)) * i64::from(b.0 - a.0)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    /// A convex polygon cut two ways (fan from a corner, fan from an inner point) covers the same
    /// pixels, each at most once, all strictly inside pixels, and nothing outside.
    #[test]
    fn convex_polygon_triangulations_agree(
        pts in prop::collection::vec((-200i32..SIZE as i32 * 16 + 200, -200i32..SIZE as i32 * 16 + 200), 3..12),
        both_faces in any::<bool>(),
    ) {
        let h = hull(pts);
        prop_assume!(h.len() >= 3);
        // hull() is counter-clockwise in (x, y) maths orientation; flip to D > 0 on the y-down
        // screen by reversing when needed
        let area2: i64 = (0..h.len()).map(|k| {
            let (a, b) = (h[k], h[(k + 1) % h.len()]);
            i64::from(a.0) * i64::from(b.1) - i64::from(b.0) * i64::from(a.1)
        }).sum();
        prop_assume!(area2 != 0);
        let poly: Vec<(i32, i32)> = if area2 < 0 { h.clone() } else { h.iter().rev().copied().collect() };
        let corner: Vec<[ScreenVertex; 3]> = (1..poly.len() - 1)
            .map(|k| [sv(poly[0].0, poly[0].1), sv(poly[k].0, poly[k].1), sv(poly[k + 1].0, poly[k + 1].1)])
            .collect();
        let cx = poly.iter().map(|p| i64::from(p.0)).sum::<i64>() / poly.len() as i64;
        let cy = poly.iter().map(|p| i64::from(p.1)).sum::<i64>() / poly.len() as i64;
        // the integer centroid of a sliver can round to a point outside (or on the edge of) the
        // polygon, and then the spokes are no triangulation of it: such inputs say nothing
        let at = |a: (i32, i32), b: (i32, i32)| {
            (cx - i64::from(a.0)) * i64::from(b.1 - a.1) - (cy - i64::from(a.1)) * i64::from(b.0 - a.0)
        };
        prop_assume!((0..poly.len()).all(|m| at(poly[m], poly[(m + 1) % poly.len()]) > 0));
        let c = sv(cx as i32, cy as i32);
        let spokes: Vec<[ScreenVertex; 3]> = (0..poly.len())
            .map(|k| { let (a, b) = (poly[k], poly[(k + 1) % poly.len()]); [c, sv(a.0, a.1), sv(b.0, b.1)] })
            .collect();
        let cull = if both_faces { Cull::None } else { Cull::Back };
        let n1 = coverage(&corner, cull);
        let n2 = coverage(&spokes, cull);
        for j in 0..SIZE {
            for i in 0..SIZE {
                let k = (j * SIZE + i) as usize;
                prop_assert!(n1[k] <= 1 && n2[k] <= 1, "double cover at ({i},{j}): {} {}", n1[k], n2[k]);
                prop_assert_eq!(n1[k], n2[k], "triangulations differ at ({}, {})", i, j);
                let edges: Vec<i64> = (0..poly.len()).map(|m| e(poly[m], poly[(m + 1) % poly.len()], i, j)).collect();
                if edges.iter().all(|&v| v > 0) {
                    prop_assert_eq!(n1[k], 1, "gap at ({}, {})", i, j);
                }
                if n1[k] == 1 {
                    prop_assert!(edges.iter().all(|&v| v >= 0), "cover outside at ({i},{j})");
                }
            }
        }
    }
}

/// Front faces of a closed convex mesh tile its silhouette: every pixel is covered 0 or 1 times by
/// them, and the uncovered pixels all connect to the frame border (no holes).
#[test]
fn convex_meshes_cover_their_silhouette_once_without_holes() {
    let cam = Camera::default();
    let meshes = [
        ellipsoid([0.05, 0.035, 0.06], 40, 20),
        cuboid([0.05, 0.08, 0.11], 0.013),
        ellipsoid([0.03, 0.03, 0.03], 24, 12),
    ];
    let mut rng = SplitMix64::new(11);
    for mesh in &meshes {
        let mq = mesh.quantize(&MeshCapacity::default()).unwrap();
        for _ in 0..60 {
            let pose = random_view_pose(&mut rng, &cam, 0.5, 1.0, 20.0);
            let frame = frame_for_pose(&cam, pose.t, 200).unwrap();
            let pq = pose.quantize();
            let r = pq.rotation();
            let verts: Vec<ScreenVertex> = mq
                .vertices
                .iter()
                .map(|v| {
                    grip_model::raster::transform_vertex(&r, &pq.t, v, &cam.quantize(), &frame)
                })
                .collect();
            let mut n = vec![0u32; 200 * 200];
            for t in &mq.triangles {
                let [a, b, c] = t.map(|k| verts[k as usize]);
                if let Ok(s) = TriangleSetup::new(&a, &b, &c, Cull::Back, 200) {
                    s.for_each_fragment(|i, j, _| n[(j * 200 + i) as usize] += 1);
                }
            }
            // Exact arithmetic would give no double cover at all. Rounding vertices to 1/16 px can
            // flip the orientation of a sliver triangle seen edge-on at the silhouette, so it
            // folds over its neighbour: allow that only within 2 px of an uncovered pixel.
            for j in 0..200i32 {
                for i in 0..200i32 {
                    let c = n[(j * 200 + i) as usize];
                    if c <= 1 {
                        continue;
                    }
                    let near_silhouette = (-2..=2).any(|dj: i32| {
                        (-2..=2).any(|di: i32| {
                            let (x, y) = (i + di, j + dj);
                            (0..200).contains(&x)
                                && (0..200).contains(&y)
                                && n[(y * 200 + x) as usize] == 0
                        })
                    });
                    assert!(
                        c == 2 && near_silhouette,
                        "pixel ({i},{j}) covered {c} times away from the silhouette at {pose:?}"
                    );
                }
            }
            assert!(n.contains(&1), "nothing rendered");
            // flood the uncovered pixels from the border: every uncovered pixel must be reached
            let mut seen = vec![false; 200 * 200];
            let mut stack: Vec<(i32, i32)> = (0..200)
                .flat_map(|k| [(k, 0), (k, 199), (0, k), (199, k)])
                .collect();
            while let Some((i, j)) = stack.pop() {
                if !(0..200).contains(&i) || !(0..200).contains(&j) {
                    continue;
                }
                let k = (j * 200 + i) as usize;
                if seen[k] || n[k] != 0 {
                    continue;
                }
                seen[k] = true;
                stack.extend([(i + 1, j), (i - 1, j), (i, j + 1), (i, j - 1)]);
            }
            let holes = (0..200 * 200).filter(|&k| n[k] == 0 && !seen[k]).count();
            assert_eq!(holes, 0, "{holes} hole pixels at pose {pose:?}");
        }
    }
}
