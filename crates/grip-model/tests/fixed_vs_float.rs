//! The fixed-point engine against the exact perspective renderer on random poses at 0.5-1 m:
//! mask IoU >= 0.97 and median depth error <= 1 mm, for the 15 models and for meshes that did not
//! come from our generator (OBJ text with quads, groups, negative indices, millimetre units).

use grip_model::compare::{agreement, frame_for_pose};
use grip_model::float_raster::render_float;
use grip_model::likelihood::{score, weight_f64, weight_q16};
use grip_model::stimulus::{random_view_pose, SplitMix64};
use grip_model::synthetic::observe;
use grip_model::ycb::MODELS;
use grip_model::{
    Alphas, Camera, Cull, FixedRenderer, Mesh, MeshCapacity, MeshUnits, Pose, RasterConfig,
    ScoreParams,
};

fn check(mesh: &Mesh, name: &str, poses: usize, seed: u64) {
    let cam = Camera::default();
    let mq = mesh.quantize(&MeshCapacity::default()).unwrap();
    let mut r = FixedRenderer::new(mq, cam.quantize(), RasterConfig::default(), 200);
    let mut rng = SplitMix64::new(seed);
    for _ in 0..poses {
        let pose = random_view_pose(&mut rng, &cam, 0.5, 1.0, 20.0);
        let frame = frame_for_pose(&cam, pose.t, 200).unwrap();
        let fx = r.render(&pose.quantize(), &frame);
        let fl = render_float(mesh, &cam, &frame, &pose, Cull::Back);
        let a = agreement(fx, &fl);
        assert!(a.union > 0, "{name}: empty render");
        assert!(a.iou >= 0.97, "{name}: IoU {} at {pose:?}", a.iou);
        assert!(
            a.median_depth_err_mm <= 1.0,
            "{name}: median depth error {} mm",
            a.median_depth_err_mm
        );
    }
}

#[test]
fn fifteen_models_agree_with_the_exact_renderer() {
    for (k, m) in MODELS.iter().enumerate() {
        check(&m.mesh(), m.name, 25, k as u64);
    }
}

/// An OBJ written by hand the way other tools write them: quads, two groups, negative indices,
/// millimetres, vertex normals and texture coordinates we must ignore.
fn foreign_torus_obj(major: f64, minor: f64, nu: usize, nv: usize) -> String {
    let mut s =
        String::from("# exported by some other tool\nmtllib missing.mtl\no torus\ng ring\n");
    for i in 0..nu {
        for j in 0..nv {
            let (u, v) = (
                std::f64::consts::TAU * i as f64 / nu as f64,
                std::f64::consts::TAU * j as f64 / nv as f64,
            );
            let r = major + minor * v.cos();
            s += &format!(
                "v {:.4} {:.4} {:.4}\nvt 0 0\nvn 0 0 1\n",
                r * u.cos(),
                r * u.sin(),
                minor * v.sin()
            );
        }
    }
    s += "usemtl none\ns 1\n";
    let total = (nu * nv) as i64;
    for i in 0..nu {
        for j in 0..nv {
            let id = |a: usize, b: usize| ((a % nu) * nv + (b % nv)) as i64 - total; // negative
            s += &format!(
                "f {0}/1/1 {1}/1/1 {2}/1/1 {3}/1/1\n",
                id(i, j),
                id(i + 1, j),
                id(i + 1, j + 1),
                id(i, j + 1)
            );
        }
    }
    s
}

#[test]
fn foreign_meshes_agree_with_the_exact_renderer() {
    let text = foreign_torus_obj(45.0, 15.0, 40, 20); // millimetres
    let torus =
        Mesh::load_obj_reader(&mut text.as_bytes(), "torus.obj", MeshUnits::Millimetres).unwrap();
    assert_eq!(torus.triangles.len(), 40 * 20 * 2);
    check(&torus, "torus", 40, 100);
    // a coarse 12-triangle box with big faces: perspective-correct depth matters here
    let cube = "v -0.05 -0.05 -0.05\nv 0.05 -0.05 -0.05\nv 0.05 0.05 -0.05\nv -0.05 0.05 -0.05\n\
                v -0.05 -0.05 0.05\nv 0.05 -0.05 0.05\nv 0.05 0.05 0.05\nv -0.05 0.05 0.05\n\
                f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
    let cube = Mesh::load_obj_reader(&mut cube.as_bytes(), "cube.obj", MeshUnits::Metres).unwrap();
    check(&cube, "cube", 60, 200);
}

#[test]
fn weights_track_the_float_twin() {
    // fixed counts and weight vs the float engine's own counts and weight, on near-truth samples
    let cam = Camera::default();
    let m = grip_model::ycb::find("mustard_bottle").unwrap().mesh();
    let truth = Pose {
        t: [0.0, 0.01, 0.75],
        rpy: [-1.7, 0.3, 0.4],
    };
    let obs = observe(&m, &cam, &truth, 1000);
    let frame = frame_for_pose(&cam, truth.t, 200).unwrap();
    let mut r = FixedRenderer::new(
        m.quantize(&MeshCapacity::default()).unwrap(),
        cam.quantize(),
        RasterConfig::default(),
        200,
    );
    let p = ScoreParams::default();
    let a = Alphas::default();
    let mut rng = SplitMix64::new(3);
    let mut worst = 0.0f64;
    for _ in 0..40 {
        let pose = Pose {
            t: truth.t.map(|x| x + rng.range(-0.01, 0.01)),
            rpy: truth.rpy.map(|x| x + rng.range(-0.1, 0.1)),
        };
        let cf = score(r.render(&pose.quantize(), &frame), &frame, &obs, &p);
        let ff = render_float(&m, &cam, &frame, &pose, Cull::Back);
        let fl = grip_model::DepthFrame::from_depth(200, ff.to_u16());
        let cl = score(&fl, &frame, &obs, &p);
        let wq = f64::from(weight_q16(&cf, 52429, &a)) / 65536.0;
        let wf = weight_f64(&cl, 0.8, 0.2, 0.5, 0.3);
        worst = worst.max((wq - wf).abs());
    }
    assert!(
        worst < 0.02,
        "weight differs from the float twin by {worst}"
    );
}
