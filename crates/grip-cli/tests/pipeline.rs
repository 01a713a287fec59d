//! `grip scene` -> `grip estimate` -> `grip eval` as a user runs them, and their bad inputs.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn grip(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_grip"))
        .args(args)
        .current_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join("../.."))
        .output()
        .expect("run grip")
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("grip-pipe-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn ok(o: &Output) -> String {
    assert!(
        o.status.success(),
        "failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn one_line_error(o: &Output, needle: &str) {
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success(),
        "succeeded, expected an error naming {needle}"
    );
    assert_eq!(e.trim_end().lines().count(), 1, "not one line: {e}");
    assert!(e.contains(needle), "'{e}' does not name {needle}");
}

/// Scene 7 in `dir`: two images of a tomato soup can and a foam brick.
fn soup_scene(dir: &Path) -> PathBuf {
    let scene = dir.join("000007");
    ok(&grip(&[
        "scene",
        "--out",
        scene.to_str().unwrap(),
        "--models",
        "tomato_soup_can,foam_brick",
        "--images",
        "2",
        "--seed",
        "4",
    ]));
    scene
}

#[test]
fn scene_estimate_eval_round_trip() {
    let d = tmp("round");
    let scene = soup_scene(&d);
    let s = scene.to_str().unwrap();
    for f in [
        "scene_camera.json",
        "scene_gt.json",
        "scene_gt_info.json",
        "detections.json",
        "depth/000001.png",
        "depth/000002.png",
        "preview/000001.png",
    ] {
        assert!(scene.join(f).exists(), "{f} missing");
    }
    let dets = scene.join("detections.json");
    let out = d.join("soup.csv");
    let text = ok(&grip(&[
        "estimate",
        "--scene",
        s,
        "--mesh",
        "models/005_tomato_soup_can.obj",
        "--obj-id",
        "3",
        "--detections",
        dets.to_str().unwrap(),
        "--samples",
        "620",
        "--iterations",
        "30",
        "--out",
        out.to_str().unwrap(),
    ]));
    assert!(text.contains("scene 7 image 1 obj 3"), "{text}");
    let csv = std::fs::read_to_string(&out).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("scene_id,im_id,obj_id,score,R,t,time"));
    let rows: Vec<&str> = lines.collect();
    assert!(rows.len() >= 2, "{csv}");
    for r in &rows {
        let f: Vec<&str> = r.split(',').collect();
        assert_eq!(f.len(), 7);
        assert_eq!(f[4].split(' ').count(), 9);
        assert_eq!(f[5].split(' ').count(), 3);
    }
    // the same seed gives the same poses and scores (time differs)
    let out2 = d.join("soup2.csv");
    ok(&grip(&[
        "estimate",
        "--scene",
        s,
        "--mesh",
        "models/005_tomato_soup_can.obj",
        "--obj-id",
        "3",
        "--detections",
        dets.to_str().unwrap(),
        "--out",
        out2.to_str().unwrap(),
    ]));
    let strip = |t: &str| {
        t.lines()
            .map(|l| l.rsplit_once(',').map(|x| x.0).unwrap_or(l).to_string())
            .collect::<Vec<_>>()
    };
    assert_eq!(strip(&csv), strip(&std::fs::read_to_string(&out2).unwrap()));
    let plot = d.join("acc.png");
    let instances = d.join("instances.csv");
    let report = ok(&grip(&[
        "eval",
        "--scene",
        s,
        "--results",
        out.to_str().unwrap(),
        "--plot",
        plot.to_str().unwrap(),
        "--instances",
        instances.to_str().unwrap(),
    ]));
    assert!(plot.exists());
    // one row per soup-can instance (one per image); the chosen result is under 2 cm and no
    // candidate beats the best one
    let inst = std::fs::read_to_string(&instances).unwrap();
    let mut inst_lines = inst.lines();
    assert_eq!(
        inst_lines.next(),
        Some("results,im_id,obj_id,object,visib_fract,candidates,score,add_or_s_mm,add_s_mm,best_candidate_add_s_mm")
    );
    // the visible share comes from the scene's scene_gt_info.json, in scene_gt.json's order
    let info: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(scene.join("scene_gt_info.json")).unwrap())
            .unwrap();
    let gt: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(scene.join("scene_gt.json")).unwrap())
            .unwrap();
    let inst_rows: Vec<Vec<&str>> = inst_lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(inst_rows.len(), 2, "{inst}");
    for (k, r) in inst_rows.iter().enumerate() {
        assert_eq!(
            r[..4],
            ["soup", &(k + 1).to_string(), "3", "005_tomato_soup_can"],
            "{inst}"
        );
        let im = (k + 1).to_string();
        let slot = gt[&im]
            .as_array()
            .unwrap()
            .iter()
            .position(|g| g["obj_id"] == 3)
            .unwrap();
        let fract = info[&im][slot]["visib_fract"].as_f64().unwrap();
        assert!(fract > 0.0 && fract <= 1.0, "{info}");
        assert_eq!(r[4], format!("{fract:.3}"), "{inst}");
        let n: usize = r[5].parse().unwrap();
        let score: f64 = r[6].parse().unwrap();
        let (e, es, best): (f64, f64, f64) = (
            r[7].parse().unwrap(),
            r[8].parse().unwrap(),
            r[9].parse().unwrap(),
        );
        assert!(n >= 1 && score > 0.0 && score <= 1.0, "{inst}");
        // the can is symmetric: ADD(-S) is ADD-S
        assert_eq!(e, es, "{inst}");
        assert!(es < 20.0 && best <= es, "{inst}");
    }
    // the soup can is found: every instance under 2 cm ADD-S
    let line = report
        .lines()
        .find(|l| l.starts_with("005_tomato_soup_can"))
        .unwrap_or_else(|| panic!("{report}"));
    assert!(line.contains("100.0%"), "{report}");
}

/// `grip estimate` of the soup can in [`soup_scene`] with `extra` options into `out`, and
/// `grip eval` of its results: the estimate's and the eval's output.
fn estimate_soup(scene: &Path, out: &Path, extra: &[&str]) -> (String, String) {
    let s = scene.to_str().unwrap();
    let dets = scene.join("detections.json");
    let mut args = vec![
        "estimate",
        "--scene",
        s,
        "--mesh",
        "models/005_tomato_soup_can.obj",
        "--obj-id",
        "3",
        "--detections",
        dets.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let text = ok(&grip(&args));
    let report = ok(&grip(&[
        "eval",
        "--scene",
        s,
        "--results",
        out.to_str().unwrap(),
    ]));
    (text, report)
}

/// `--frame-scale 1` halves every detection: the estimate says so on each line, and the soup can
/// is still found (every instance under 2 cm ADD-S) from the halved camera, box and depth.
#[test]
fn estimate_at_half_resolution_still_finds_the_soup_can() {
    let d = tmp("half");
    let scene = soup_scene(&d);
    let (text, report) = estimate_soup(&scene, &d.join("half.csv"), &["--frame-scale", "1"]);
    let lines: Vec<&str> = text.lines().filter(|l| l.starts_with("scene 7")).collect();
    assert_eq!(lines.len(), 2, "{text}");
    assert!(
        lines.iter().all(|l| l.contains("at half resolution")),
        "{text}"
    );
    let line = report
        .lines()
        .find(|l| l.starts_with("005_tomato_soup_can"))
        .unwrap_or_else(|| panic!("{report}"));
    assert!(line.ends_with("100.0%    100.0%"), "{report}");
    let _ = std::fs::remove_dir_all(&d);
}

/// The occlusion rule (`--likelihood occlusion`) finds the soup can too, and `grip eval` splits the
/// instances by visible fraction, every instance in one bin.
#[test]
fn estimate_with_the_occlusion_rule_still_finds_the_soup_can() {
    let d = tmp("occlusion");
    let scene = soup_scene(&d);
    let (_, report) = estimate_soup(
        &scene,
        &d.join("occlusion.csv"),
        &["--likelihood", "occlusion"],
    );
    let line = report
        .lines()
        .find(|l| l.starts_with("005_tomato_soup_can"))
        .unwrap_or_else(|| panic!("{report}"));
    assert!(line.ends_with("100.0%    100.0%"), "{report}");
    // the instances by visible fraction: the bins of the instances there are, each with its count
    let binned: Vec<&str> = report
        .lines()
        .filter(|l| l.starts_with("all, visible"))
        .collect();
    assert!(!binned.is_empty(), "{report}");
    let total: usize = binned
        .iter()
        .map(|l| {
            l[24..]
                .split_whitespace()
                .next()
                .unwrap()
                .parse::<usize>()
                .unwrap()
        })
        .sum();
    let all: usize = report
        .lines()
        .find(|l| l.starts_with("all "))
        .map(|l| l[24..].split_whitespace().next().unwrap().parse().unwrap())
        .unwrap_or_else(|| panic!("{report}"));
    assert_eq!(total, all, "{report}");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn estimate_and_eval_bad_inputs() {
    let d = tmp("bad");
    let scene = d.join("000001");
    let s = scene.to_str().unwrap().to_string();
    ok(&grip(&[
        "scene",
        "--out",
        &s,
        "--models",
        "foam_brick",
        "--images",
        "1",
    ]));
    let out = d.join("r.csv");
    let o = out.to_str().unwrap().to_string();
    let dets = scene.join("detections.json").to_str().unwrap().to_string();
    let mesh = "models/061_foam_brick.obj";
    let est = |scene: &str, dets: &str, extra: &[&str]| {
        let mut a = vec![
            "estimate",
            "--scene",
            scene,
            "--mesh",
            mesh,
            "--obj-id",
            "21",
            "--detections",
            dets,
            "--samples",
            "32",
            "--iterations",
            "2",
            "--out",
            &o,
        ];
        a.extend_from_slice(extra);
        grip(&a)
    };
    // a missing scene, a missing file of the scene
    one_line_error(&est(d.join("nope").to_str().unwrap(), &dets, &[]), "nope");
    let broken = d.join("000009");
    std::fs::create_dir_all(&broken).unwrap();
    one_line_error(
        &est(broken.to_str().unwrap(), &dets, &[]),
        "scene_camera.json",
    );
    // a detection outside the image, an image the scene lacks, malformed JSON
    let write = |name: &str, text: &str| {
        let p = d.join(name);
        std::fs::write(&p, text).unwrap();
        p.to_str().unwrap().to_string()
    };
    let outside = write(
        "outside.json",
        r#"[{"scene_id":1,"image_id":1,"category_id":21,"bbox":[900,700,20,20],"score":0.5}]"#,
    );
    one_line_error(&est(&s, &outside, &[]), "outside");
    let no_image = write(
        "noimage.json",
        r#"[{"scene_id":1,"image_id":42,"category_id":21,"bbox":[10,10,20,20],"score":0.5}]"#,
    );
    one_line_error(&est(&s, &no_image, &[]), "image 42");
    let garbage = write("garbage.json", "{ not json");
    one_line_error(&est(&s, &garbage, &[]), "garbage.json");
    one_line_error(&est(&s, &dets, &["--engine", "gpu"]), "--engine");
    // no board here: the driver says which devices it looked for
    let no_board = est(&s, &dets, &["--engine", "board"]);
    one_line_error(&no_board, "--engine board: no UIO device");
    one_line_error(
        &est(&s, &dets, &["--engine", "board", "--uio", "/dev/uio0"]),
        "--uio '/dev/uio0': expected the accelerator's and the DMA's devices",
    );
    one_line_error(&est(&s, &dets, &["--samples", "0"]), "--samples");
    one_line_error(
        &est(&s, &dets, &["--frame-scale", "0"]),
        "--frame-scale '0'",
    );
    one_line_error(
        &est(&s, &dets, &["--frame-scale", "half"]),
        "--frame-scale 'half'",
    );
    one_line_error(&est(&s, &dets, &["--alphas", "0.5,0.5,0.5"]), "--alphas");
    one_line_error(&est(&s, &dets, &["--sharpness", "256"]), "--sharpness 256");
    one_line_error(
        &est(&s, &dets, &["--likelihood", "visible"]),
        "--likelihood 'visible': expected paper, occlusion or auto",
    );
    one_line_error(
        &est(&s, &dets, &["--start-depths", "25,x"]),
        "--start-depths '25,x'",
    );
    one_line_error(
        &est(&s, &dets, &["--start-depths", "25,101"]),
        "--start-depths '25,101'",
    );
    one_line_error(
        &est(&s, &dets, &["--start-depths", "1,2,3,4,5,6,7,8,9"]),
        "--start-depths",
    );
    one_line_error(
        &est(&s, &dets, &["--whole-frame", "--window-margin", "5"]),
        "--whole-frame",
    );
    assert!(!out.exists(), "an error left a results file");
    // a depth PNG of the wrong bit depth
    std::fs::copy(
        scene.join("preview/000001.png"),
        scene.join("depth/000001.png"),
    )
    .unwrap();
    one_line_error(&est(&s, &dets, &[]), "16-bit");
    // zero detections of this object: documented, a header-only results file
    let r = grip(&[
        "estimate",
        "--scene",
        &s,
        "--mesh",
        mesh,
        "--obj-id",
        "99",
        "--detections",
        &dets,
        "--out",
        &o,
    ]);
    assert!(r.status.success());
    assert!(String::from_utf8_lossy(&r.stderr).contains("no detection of obj_id 99"));
    assert_eq!(
        std::fs::read_to_string(&out).unwrap().trim(),
        "scene_id,im_id,obj_id,score,R,t,time"
    );
    // eval: a malformed results file
    let bad_csv = write(
        "bad.csv",
        "scene_id,im_id,obj_id,score,R,t,time\n1,1,21,0.5,1 0 0,0 0 0,0.1\n",
    );
    one_line_error(
        &grip(&["eval", "--scene", &s, "--results", &bad_csv]),
        "bad.csv",
    );
    // eval: visibility records that do not match the ground truth, in a copy of the scene
    let odd = d.join("000002");
    std::fs::create_dir_all(&odd).unwrap();
    for f in ["scene_camera.json", "scene_gt.json"] {
        std::fs::copy(scene.join(f), odd.join(f)).unwrap();
    }
    std::fs::write(odd.join("scene_gt_info.json"), r#"{"1": []}"#).unwrap();
    let good_csv = write(
        "good.csv",
        "scene_id,im_id,obj_id,score,R,t,time\n2,1,21,0.5,1 0 0 0 1 0 0 0 1,0 0 700,0.1\n",
    );
    one_line_error(
        &grip(&[
            "eval",
            "--scene",
            odd.to_str().unwrap(),
            "--results",
            &good_csv,
        ]),
        "scene_gt_info.json",
    );
}

/// The columns of a results CSV but the last (time): the RTL's time is its clock count at
/// 200 MHz, the model's its wall time.
fn without_time(csv: &str) -> Vec<String> {
    csv.lines()
        .map(|l| l.rsplit_once(',').map_or(l, |(a, _)| a).to_string())
        .collect()
}

/// `grip estimate --engine rtl` runs the emitted accelerator in Verilator on every detection and
/// writes the results of `--engine fixed`, bit for bit (scores, rotations, translations).
/// The full tier runs the paper's 620 samples on 10 cores instead of the small configuration.
#[test]
fn estimate_rtl_writes_the_fixed_engines_results() {
    let (samples, iterations, cores) = if grip_hw::verify::testkit::FULL_TIER {
        ("620", "3", "10")
    } else {
        ("12", "3", "3")
    };
    let d = tmp("rtl");
    let scene = d.join("000009");
    let s = scene.to_str().unwrap();
    ok(&grip(&[
        "scene",
        "--out",
        s,
        "--models",
        "tomato_soup_can",
        "--images",
        "1",
        "--seed",
        "9",
        "--preset",
        "occluded",
    ]));
    let dets = scene.join("detections.json");
    let (mut csv, mut said) = (Vec::new(), Vec::new());
    for (likelihood, engine) in [
        ("paper", "fixed"),
        ("paper", "rtl"),
        ("occlusion", "fixed"),
        ("occlusion", "rtl"),
        ("auto", "fixed"),
        ("auto", "rtl"),
    ] {
        let out = d.join(format!("{likelihood}-{engine}.csv"));
        let text = ok(&grip(&[
            "estimate",
            "--scene",
            s,
            "--mesh",
            "models/005_tomato_soup_can.obj",
            "--obj-id",
            "3",
            "--detections",
            dets.to_str().unwrap(),
            "--samples",
            samples,
            "--iterations",
            iterations,
            "--engine",
            engine,
            "--likelihood",
            likelihood,
            "--cores",
            cores,
            "--out",
            out.to_str().unwrap(),
        ]));
        assert!(text.contains("weight"), "{text}");
        csv.push(without_time(&std::fs::read_to_string(&out).unwrap()));
        said.push(text);
    }
    assert!(csv[0].len() >= 2, "no detection: {:?}", csv[0]);
    assert_eq!(csv[0], csv[1], "the paper's rule");
    assert_eq!(csv[2], csv[3], "the occlusion rule");
    // the occluder changes the estimate under the occlusion rule
    assert_ne!(csv[0], csv[2]);
    // auto: each detection's result is that of the rule its line names, on chip as in the model
    assert_eq!(csv[4], csv[5], "auto");
    let rules_said = |text: &str| -> Vec<&'static str> {
        text.lines()
            .filter(|l| l.contains(": weight "))
            .map(|l| {
                if l.contains("(occlusion rule)") {
                    "occlusion"
                } else {
                    assert!(l.contains("(paper rule)"), "{l}");
                    "paper"
                }
            })
            .collect()
    };
    let rules = rules_said(&said[4]);
    assert_eq!(rules, rules_said(&said[5]), "the two engines choose alike");
    assert_eq!(rules.len() + 1, csv[4].len(), "{}", said[4]);
    assert!(
        rules.contains(&"paper") && rules.contains(&"occlusion"),
        "this scene's detections take both rules: {}",
        said[4]
    );
    for (k, rule) in rules.iter().enumerate() {
        let of_rule = if *rule == "paper" { &csv[0] } else { &csv[2] };
        assert_eq!(
            csv[4][k + 1],
            of_rule[k + 1],
            "detection {k}, the {rule} rule"
        );
    }
}
