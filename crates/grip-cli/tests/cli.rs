//! The `grip` binary as users run it: outputs, one-line errors, no partial outputs.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn grip(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_grip"))
        .args(args)
        .current_dir(repo_root())
        .output()
        .expect("run grip")
}

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("grip-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// `grip COMMAND ARGS...` fails with one line on stderr that contains `words`.
fn refuses(command: &str, args: &[&str], words: &str) {
    let mut a = vec![command];
    a.extend(args);
    let o = grip(&a);
    assert!(!o.status.success(), "{a:?}");
    let e = stderr(&o);
    assert!(e.contains(words), "{a:?}: {e}");
    assert_eq!(e.trim().lines().count(), 1, "{a:?}: {e}");
}

#[test]
fn render_writes_depth_and_edges_for_both_engines() {
    let d = tmp("render");
    for engine in ["fixed", "float"] {
        let depth = d.join(format!("{engine}-depth.png"));
        let edges = d.join(format!("{engine}-edges.png"));
        let o = grip(&[
            "render",
            "--mesh",
            "models/006_mustard_bottle.obj",
            "--pose",
            "0.02,-0.01,0.7,-1.6,0.3,0.5",
            "--engine",
            engine,
            "--depth",
            depth.to_str().unwrap(),
            "--edges",
            edges.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        let (w, h, z) = grip_model::image_io::read_depth_png(&depth).unwrap();
        assert_eq!((w, h), (200, 200));
        let covered: Vec<u16> = z.iter().copied().filter(|&v| v != 0).collect();
        assert!(covered.len() > 2000, "{} covered", covered.len());
        assert!(
            covered.iter().all(|&v| (600..800).contains(&v)),
            "depths out of range"
        );
        let dec = png::Decoder::new(std::fs::File::open(&edges).unwrap());
        let mut r = dec.read_info().unwrap();
        assert_eq!(r.info().bit_depth, png::BitDepth::Eight);
        let mut buf = vec![0; r.output_buffer_size()];
        r.next_frame(&mut buf).unwrap();
        let n_edges = buf.iter().filter(|&&b| b == 255).count();
        assert!(n_edges > 100 && buf.iter().all(|&b| b == 0 || b == 255));
        // every edge pixel is covered
        for (k, &b) in buf.iter().enumerate() {
            if b == 255 {
                assert_ne!(z[k], 0);
            }
        }
    }
    // the two engines agree closely
    let (_, _, a) = grip_model::image_io::read_depth_png(&d.join("fixed-depth.png")).unwrap();
    let (_, _, b) = grip_model::image_io::read_depth_png(&d.join("float-depth.png")).unwrap();
    let differ = a
        .iter()
        .zip(&b)
        .filter(|(x, y)| (**x == 0) != (**y == 0))
        .count();
    assert!(differ < 100, "{differ} coverage differences");
}

#[test]
fn bad_inputs_give_one_line_errors_and_no_output() {
    let d = tmp("bad");
    let out = d.join("depth.png");
    let o = out.to_str().unwrap();
    let bad_obj = d.join("bad.obj");
    std::fs::write(&bad_obj, "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    let empty_obj = d.join("empty.obj");
    std::fs::write(&empty_obj, "# nothing\n").unwrap();
    let mesh = "models/061_foam_brick.obj";
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["render", "--mesh", mesh, "--pose", "1,2,3", "--depth", o],
            "--pose",
        ),
        (
            vec![
                "render",
                "--mesh",
                mesh,
                "--pose",
                "0,0,x,0,0,0",
                "--depth",
                o,
            ],
            "--pose",
        ),
        (
            vec![
                "render",
                "--mesh",
                "no/such.obj",
                "--pose",
                "0,0,0.7,0,0,0",
                "--depth",
                o,
            ],
            "no/such.obj",
        ),
        (
            vec![
                "render",
                "--mesh",
                bad_obj.to_str().unwrap(),
                "--pose",
                "0,0,0.7,0,0,0",
                "--depth",
                o,
            ],
            "bad.obj",
        ),
        (
            vec![
                "render",
                "--mesh",
                empty_obj.to_str().unwrap(),
                "--pose",
                "0,0,0.7,0,0,0",
                "--depth",
                o,
            ],
            "empty.obj",
        ),
        (
            vec![
                "render",
                "--mesh",
                mesh,
                "--pose",
                "0,0,0.7,0,0,0",
                "--roi",
                "500,0",
                "--depth",
                o,
            ],
            "--roi",
        ),
        (
            vec![
                "render",
                "--mesh",
                mesh,
                "--pose",
                "0,0,0.7,0,0,0",
                "--camera",
                "0,1,2",
                "--depth",
                o,
            ],
            "--camera",
        ),
        (
            vec![
                "render",
                "--mesh",
                mesh,
                "--pose",
                "0,0,0.7,0,0,0",
                "--engine",
                "gpu",
                "--depth",
                o,
            ],
            "--engine",
        ),
        (
            vec![
                "render",
                "--mesh",
                mesh,
                "--pose",
                "0,0,0.7,0,0,0",
                "--max-triangles",
                "10",
                "--depth",
                o,
            ],
            "capacity",
        ),
        (
            vec![
                "render",
                "--mesh",
                mesh,
                "--pose",
                "0,0,0.7,0,0,0",
                "--size",
                "5000",
                "--depth",
                o,
            ],
            "--size",
        ),
        (
            vec!["render", "--mesh", mesh, "--pose", "0,0,0.7,0,0,0"],
            "--depth",
        ),
        (
            vec![
                "render",
                "--mesh",
                mesh,
                "--pose",
                "0,0,0.7,0,0,0",
                "--depth",
                o,
                "--edges",
                "/no/such/dir/e.png",
            ],
            "e.png",
        ),
    ];
    for (args, needle) in cases {
        let r = grip(&args);
        let e = stderr(&r);
        assert!(!r.status.success(), "{args:?} succeeded");
        assert_eq!(
            e.trim_end().lines().count(),
            1,
            "{args:?}: not one line: {e}"
        );
        assert!(e.contains(needle), "{args:?}: '{e}' does not name {needle}");
        assert!(!out.exists(), "{args:?} left a partial output");
    }
}

#[test]
fn a_pose_that_sees_nothing_writes_an_empty_frame() {
    let d = tmp("empty");
    let out = d.join("depth.png");
    let r = grip(&[
        "render",
        "--mesh",
        "models/025_mug.obj",
        "--pose",
        "0,0,-0.7,0,0,0",
        "--depth",
        out.to_str().unwrap(),
    ]);
    assert!(r.status.success(), "{}", stderr(&r));
    assert!(stderr(&r).contains("sees nothing"));
    let (_, _, z) = grip_model::image_io::read_depth_png(&out).unwrap();
    assert!(z.iter().all(|&v| v == 0));
}

#[test]
fn committed_models_are_the_generator_output() {
    let d = tmp("models");
    let r = grip(&["models", "--out", d.to_str().unwrap()]);
    assert!(r.status.success(), "{}", stderr(&r));
    for m in &grip_model::ycb::MODELS {
        let fresh = std::fs::read(d.join(m.file_name())).unwrap();
        let committed = std::fs::read(repo_root().join("models").join(m.file_name()))
            .unwrap_or_else(|e| {
                panic!("models/{} missing ({e}): run `grip models`", m.file_name())
            });
        assert!(
            fresh == committed,
            "models/{} differs from `grip models` output",
            m.file_name()
        );
    }
}

#[test]
fn compare_passes_on_a_model_and_help_lists_commands() {
    let r = grip(&[
        "compare",
        "--mesh",
        "models/040_large_marker.obj",
        "--poses",
        "20",
    ]);
    assert!(r.status.success(), "{}", stderr(&r));
    assert!(String::from_utf8_lossy(&r.stdout).contains("acceptance"));
    let h = grip(&["--help"]);
    let text = String::from_utf8_lossy(&h.stdout);
    for c in ["render", "compare", "models", "gallery"] {
        assert!(text.contains(c), "help lacks {c}");
    }
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// The blocks' `grip cosim` names, in figure 2's order.
const BLOCKS: [&str; 21] = [
    "pose_unit",
    "sincos",
    "vertex_unit",
    "camera_point",
    "reciprocal",
    "triangle_setup",
    "traversal",
    "depth_divider",
    "depth_buffer",
    "weight_unit",
    "sorter",
    "draw_weight",
    "resampler",
    "diffuser",
    "gaussian_rng",
    "annealer",
    "stall_watch",
    "best_pose",
    "load_decoder",
    "reset_hold",
    "axi_registers",
];

/// The names `grip cosim` took before the blocks took their folders' names: still accepted.
const OLDER_NAMES: [&str; 11] = [
    "pose", "vertex", "setup", "traverse", "zbuffer", "weight", "sort", "draw", "resample",
    "diffuse", "raster",
];

#[test]
fn cosim_runs_every_sampling_block_and_ends_with_the_verdict() {
    // the blocks' names, then two of the older names that scripts may still use
    for block in BLOCKS.into_iter().chain(["weight", "zbuffer"]) {
        let o = grip(&[
            "cosim", block, "--cases", "6", "--seed", "9", "--sim", "rust-hdl",
        ]);
        assert!(o.status.success(), "{block}: {}{}", stdout(&o), stderr(&o));
        assert_eq!(stdout(&o).lines().last(), Some("bit-exact: 6/6"), "{block}");
    }
    // the emitted Verilog in Verilator, a kept work folder holding what was run
    let work = tmp("cosim-work");
    let o = grip(&[
        "cosim",
        "resample",
        "--cases",
        "12",
        "--work",
        work.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}{}", stdout(&o), stderr(&o));
    assert_eq!(stdout(&o).lines().last(), Some("bit-exact: 12/12"));
    assert!(work.join("grip_resampler.v").is_file());
    assert!(work.join("vectors.hex").is_file());
}

/// `grip cosim --list` names every block `grip cosim` accepts; `--corrupt` flips one expected
/// bit, and the bench reports it: a mismatch line, `bit-exact: K/N` with K < N, exit status 1.
#[test]
fn cosim_lists_its_blocks_and_a_corrupted_bench_fails() {
    let o = grip(&["cosim", "--list"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let want: Vec<&str> = BLOCKS
        .into_iter()
        .chain(["raster_core", "accelerator"])
        .chain(OLDER_NAMES)
        .collect();
    assert_eq!(stdout(&o).lines().collect::<Vec<_>>(), want);
    for sim in ["verilator", "icarus"] {
        let o = grip(&["cosim", "weight", "--cases", "8", "--corrupt", "--sim", sim]);
        let out = stdout(&o);
        assert_eq!(o.status.code(), Some(1), "{sim}: {out}{}", stderr(&o));
        // the middle case's expected weight is the flipped one
        assert!(out.contains("mismatch: case 4"), "{sim}: {out}");
        assert_eq!(out.lines().last(), Some("bit-exact: 4/8"), "{sim}: {out}");
    }
    let o = grip(&["cosim", "weight", "--corrupt", "--sim", "rust-hdl"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("--corrupt"), "{}", stderr(&o));
}

#[test]
fn cosim_bad_inputs_give_one_line_errors() {
    for (args, names) in [
        (vec!["cosim", "bogus"], "BLOCK bogus"),
        (vec!["cosim", "weight", "--sim", "xsim"], "--sim xsim"),
        (vec!["cosim", "weight", "--cases", "0"], "--cases 0"),
        (vec!["cosim", "raster"], "BLOCK raster needs --mesh"),
        (
            vec!["cosim", "accelerator"],
            "BLOCK accelerator needs --mesh",
        ),
        (
            vec![
                "cosim",
                "accelerator",
                "--mesh",
                "models/025_mug.obj",
                "--cores",
                "40",
            ],
            "--cores 40",
        ),
        (
            vec![
                "cosim",
                "accelerator",
                "--mesh",
                "models/025_mug.obj",
                "--samples",
                "2000",
            ],
            "--samples 2000",
        ),
        (
            vec![
                "cosim",
                "raster",
                "--mesh",
                "models/011_banana.obj",
                "--size",
                "300",
            ],
            "--size 300",
        ),
        (
            vec!["cosim", "raster", "--mesh", "missing.obj"],
            "missing.obj",
        ),
        (
            vec![
                "cosim",
                "raster",
                "--mesh",
                "models/025_mug.obj",
                "--likelihood",
                "visible",
            ],
            "--likelihood 'visible'",
        ),
        (
            vec!["cosim", "weight", "--likelihood", "occlusion"],
            "--likelihood occlusion: only raster_core and accelerator",
        ),
    ] {
        let o = grip(&args);
        assert!(!o.status.success(), "{args:?}");
        let e = stderr(&o);
        assert_eq!(e.trim().lines().count(), 1, "{args:?}: {e}");
        assert!(e.contains(names), "{args:?}: {e}");
    }
}

#[test]
fn cosim_raster_renders_a_users_mesh_bit_exact() {
    // by the paper's rule, and by the occlusion rule behind a bar
    for likelihood in ["paper", "occlusion"] {
        let o = grip(&[
            "cosim",
            "raster",
            "--mesh",
            "models/025_mug.obj",
            "--size",
            "24",
            "--cases",
            "3",
            "--sim",
            "rust-hdl",
            "--likelihood",
            likelihood,
        ]);
        assert!(o.status.success(), "{}{}", stdout(&o), stderr(&o));
        assert_eq!(stdout(&o).lines().last(), Some("bit-exact: 3/3"));
    }
}

/// The whole accelerator of a user's build configuration on a user's mesh in Verilator, through
/// the block-design wrapper: every trace word (each iteration's samples and weights) and the
/// result registers against the model.
#[test]
fn cosim_accelerator_runs_a_whole_estimate_bit_exact() {
    let d = tmp("cosim-config");
    let cfg = d.join("build.json");
    std::fs::write(
        &cfg,
        r#"{"cores": 2, "max_size": 48, "max_vertices": 4096, "max_triangles": 4096}"#,
    )
    .unwrap();
    let o = grip(&[
        "cosim",
        "accelerator",
        "--mesh",
        "models/025_mug.obj",
        "--config",
        cfg.to_str().unwrap(),
        "--samples",
        "5",
        "--iterations",
        "2",
        "--cases",
        "1",
    ]);
    assert!(o.status.success(), "{}{}", stdout(&o), stderr(&o));
    let last = stdout(&o).lines().last().unwrap_or("").to_string();
    let (k, n) = last
        .strip_prefix("bit-exact: ")
        .and_then(|kn| kn.split_once('/'))
        .expect("a verdict line");
    assert_eq!(k, n);
    // at least the 9 result registers and one iteration of 5 trace words
    assert!(n.parse::<usize>().unwrap() >= 14, "{last}");
}

/// `grip report` on a small accelerator: one row per class whose figures agree with each other
/// (milliseconds are clocks at 200 MHz, a detection is `--detection-iterations` iterations, the
/// total is every simulated iteration's clocks, the packed floor below the rounds', the projected
/// iterations at least their floors), the paper's column filled for table-1 classes.
#[test]
fn report_turns_simulated_clocks_into_milliseconds_per_class() {
    let work = tmp("report");
    let no_build = work.join("no-build");
    let report_with = |models: &str, extra: &[&str]| {
        let mut args = vec![
            "report",
            "--cores",
            "2",
            "--samples",
            "6",
            "--iterations",
            "2",
            "--detection-iterations",
            "10",
            "--models",
            models,
            "--size",
            "48",
            "--work",
            work.to_str().unwrap(),
            "--build",
            no_build.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        grip(&args)
    };
    let report = |models: &str| report_with(models, &[]);
    let o = report("banana,foam_brick");
    let out = stdout(&o);
    assert!(o.status.success(), "{out}{}", stderr(&o));
    // a class's detection does not depend on the other classes listed
    let alone = stdout(&report("foam_brick"));
    let foam = |text: &str| {
        text.lines()
            .find(|l| l.starts_with("| 061_foam_brick |"))
            .map(str::to_string)
    };
    assert!(
        foam(&out).is_some() && foam(&out) == foam(&alone),
        "{out}\n{alone}"
    );
    assert!(out.contains("launched in launch-key order"), "{out}");
    // --sample-order: LAUNCH_ORDER 0, no key sorts, so other clocks for the same detection
    let plain = stdout(&report_with("foam_brick", &["--sample-order"]));
    assert!(plain.contains("launched in sample order"), "{plain}");
    let clocks = |text: &str| -> String {
        let l = foam(text).unwrap_or_else(|| panic!("no foam brick row:\n{text}"));
        l.split('|').nth(3).unwrap().trim().to_string()
    };
    assert_ne!(clocks(&plain), clocks(&out), "{plain}\n{out}");
    assert!(
        out.contains("ms per detection (10 iterations: 2 simulated, 8 projected)"),
        "{out}"
    );
    let mut total = 0.0;
    for (name, paper) in [("011_banana", "66 ms"), ("061_foam_brick", "")] {
        let r = table_row(&out, name);
        let clocks: f64 = r[2].parse().unwrap();
        let ms_it: f64 = r[3].parse().unwrap();
        let ms_det: f64 = r[4].parse().unwrap();
        assert!(clocks > 1000.0, "{name}: {r:?}");
        assert!(
            (ms_it - clocks / 200e3).abs() <= 0.005 + 1e-9,
            "{name}: {r:?}"
        );
        // 2 of the detection's 10 iterations simulated, 8 projected, each at least its floor
        let rounds: f64 = r[5].parse().unwrap();
        assert!(
            ms_det + 0.05 >= (2.0 * clocks + 8.0 * rounds) / 200e3,
            "{name}: {r:?}"
        );
        // the floors (means over the detection's 10 iterations): passes and packed under rounds
        let passes: f64 = r[6].parse().unwrap();
        let packed_ms: f64 = r[7].parse().unwrap();
        assert!(passes > 0.0 && passes < rounds, "{name}: {r:?}");
        assert!(
            packed_ms > 0.0 && packed_ms <= 10.0 * rounds / 200e3 + 0.05,
            "{name}: {r:?}"
        );
        assert_eq!(r[8], paper, "{name}: {r:?}");
        total += 2.0 * clocks;
    }
    let simulated: f64 = out
        .lines()
        .find_map(|l| l.split_once(" clocks simulated in "))
        .map(|(n, _)| n.trim().parse().unwrap())
        .unwrap_or_else(|| panic!("no total line:\n{out}"));
    // each row's clocks per iteration is rounded to a clock
    assert!(
        (simulated - total).abs() <= 2.0,
        "{simulated} vs {total}\n{out}"
    );
    let _ = std::fs::remove_dir_all(&work);
}

/// The cells of the first row of a Markdown table in `out` whose first cell is `name`.
fn table_row(out: &str, name: &str) -> Vec<String> {
    out.lines()
        .find(|l| l.starts_with(&format!("| {name} |")))
        .unwrap_or_else(|| panic!("no row for {name}:\n{out}"))
        .trim_matches('|')
        .split('|')
        .map(|c| c.trim().to_string())
        .collect()
}

/// `grip report --scene` on a small generated scene: the first `--per-class` detections of each
/// class, one table row per class whose median, min and max are those of its CSV rows, and a
/// CSV row per detection that names the scene's detection it simulated.
#[test]
fn report_on_a_scene_gives_each_class_its_detections_and_a_csv() {
    let work = tmp("report-scene");
    let scene = work.join("000001");
    let o = grip(&[
        "scene",
        "--out",
        scene.to_str().unwrap(),
        "--models",
        "banana,foam_brick",
        "--per-image",
        "2",
        "--images",
        "2",
        "--seed",
        "3",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    // the scene's first two detections per class on a small accelerator, the CSV to `csv`
    let report_scene = |csv: &Path, sim: &str, extra: &[&str]| {
        let mut args = vec![
            "report",
            "--scene",
            scene.to_str().unwrap(),
            "--per-class",
            "2",
            "--cores",
            "2",
            "--samples",
            "6",
            "--iterations",
            "2",
            "--detection-iterations",
            "10",
            "--size",
            "48",
            "--csv",
            csv.to_str().unwrap(),
        ];
        let sim = work.join(sim);
        let no_build = work.join("no-build");
        args.extend_from_slice(&[
            "--work",
            sim.to_str().unwrap(),
            "--build",
            no_build.to_str().unwrap(),
        ]);
        args.extend_from_slice(extra);
        grip(&args)
    };
    let csv = work.join("latency.csv");
    let o = report_scene(&csv, "sim", &[]);
    let out = stdout(&o);
    assert!(o.status.success(), "{out}{}", stderr(&o));
    let dets: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(scene.join("detections.json")).unwrap())
            .unwrap();
    let dets = dets.as_array().unwrap();
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    for (name, obj_id) in [("011_banana", 10), ("061_foam_brick", 21)] {
        // the class's first two detections of the file, in order
        let want: Vec<String> = dets
            .iter()
            .enumerate()
            .filter(|(_, d)| d["category_id"] == obj_id)
            .take(2)
            .map(|(k, _)| k.to_string())
            .collect();
        let mine: Vec<&Vec<&str>> = rows.iter().filter(|r| r[col("class")] == name).collect();
        let got: Vec<String> = mine
            .iter()
            .map(|r| r[col("detection")].to_string())
            .collect();
        assert_eq!(got, want, "{name}:\n{text}");
        for r in &mine {
            let d = &dets[r[col("detection")].parse::<usize>().unwrap()];
            assert_eq!(r[col("image")], d["image_id"].to_string(), "{r:?}");
            assert_eq!(r[col("iterations_simulated")], "2", "{r:?}");
            let f = |c: &str| r[col(c)].parse::<f64>().unwrap();
            // 2 simulated, 8 projected at least their floors; the packed floor below the rounds'
            assert!(
                f("ms_per_detection") + 0.005
                    >= f("clocks_simulated") / 200e3 + 0.8 * f("floor_rounds_ms"),
                "{r:?}"
            );
            assert!(
                f("floor_packed_ms") <= f("floor_rounds_ms") + 0.001,
                "{r:?}"
            );
            assert!(f("floor_passes_ms") < f("floor_rounds_ms"), "{r:?}");
        }
        // the table's median, min and max are the CSV's
        let mut ms: Vec<f64> = mine
            .iter()
            .map(|r| r[col("ms_per_detection")].parse().unwrap())
            .collect();
        ms.sort_by(f64::total_cmp);
        let row = table_row(&out, name);
        assert_eq!(row[1], "2", "{row:?}");
        let cell = |k: usize| row[k].parse::<f64>().unwrap();
        let close = |a: f64, b: f64| (a - b).abs() <= 0.05 + 1e-9;
        assert!(close(cell(2), (ms[0] + ms[1]) / 2.0), "{row:?} {ms:?}");
        assert!(
            close(cell(3), ms[0]) && close(cell(4), ms[1]),
            "{row:?} {ms:?}"
        );
    }
    assert_eq!(rows.len(), 4, "{text}");
    assert!(
        rows.iter().all(|r| r[col("resolution_divisor")] == "1"),
        "{text}"
    );
    // --floors simulates nothing and gives the same floors: the model's runs are the same
    let floors_csv = work.join("floors.csv");
    let o = report_scene(&floors_csv, "sim-floors", &["--floors"]);
    let floors_out = stdout(&o);
    assert!(o.status.success(), "{floors_out}{}", stderr(&o));
    assert!(!floors_out.contains("simulating"), "{floors_out}");
    assert!(!work.join("sim-floors").exists());
    let floors_text = std::fs::read_to_string(&floors_csv).unwrap();
    let floor_rows: Vec<Vec<&str>> = floors_text
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(floor_rows.len(), rows.len(), "{floors_text}");
    let floor_cols = [
        "floor_rounds_ms",
        "floor_passes_ms",
        "floor_packed_ms",
        "sampling_phase_ms",
        "floor_two_zbuffers_ms",
        "floor_row_passes_ms",
        "floor_both_levers_ms",
        "floor_packed_both_levers_ms",
    ];
    for (fl, r) in floor_rows.iter().zip(&rows) {
        assert_eq!(fl[..4], r[..4], "{floors_text}");
        for c in [
            "iterations_simulated",
            "clocks_simulated",
            "ms_per_detection",
        ] {
            assert_eq!(fl[col(c)], "", "{c}: {fl:?}");
        }
        for c in floor_cols {
            assert_eq!(fl[col(c)], r[col(c)], "{c}: {fl:?} against {r:?}");
        }
        // each lever never costs more than what it changes, and the packed floors bound them
        let f = |c: &str| fl[col(c)].parse::<f64>().unwrap();
        let at_most = |a: &str, b: &str| assert!(f(a) <= f(b) + 0.0005, "{a} > {b}: {fl:?}");
        at_most("floor_two_zbuffers_ms", "floor_rounds_ms");
        at_most("floor_row_passes_ms", "floor_rounds_ms");
        at_most("floor_both_levers_ms", "floor_two_zbuffers_ms");
        at_most("floor_both_levers_ms", "floor_row_passes_ms");
        at_most("floor_packed_both_levers_ms", "floor_both_levers_ms");
        at_most("floor_packed_both_levers_ms", "floor_packed_ms");
        assert!(f("sampling_phase_ms") > 0.0, "{fl:?}");
    }
    // the levers table: per class the median of today's floor with the sampling phase
    for name in ["011_banana", "061_foam_brick"] {
        let mut today: Vec<f64> = floor_rows
            .iter()
            .filter(|r| r[col("class")] == name)
            .map(|r| {
                r[col("floor_rounds_ms")].parse::<f64>().unwrap()
                    + r[col("sampling_phase_ms")].parse::<f64>().unwrap()
            })
            .collect();
        today.sort_by(f64::total_cmp);
        let row = table_row(&floors_out, name);
        let cell: f64 = row[3].parse().unwrap();
        assert!(
            (cell - (today[0] + today[1]) / 2.0).abs() <= 0.05 + 1e-9,
            "{row:?} {today:?}"
        );
    }
    // a stall rule that no weight can satisfy (a gain of 1.0, patience 1) stops every detection
    // after its first iteration, in the simulation and in the model's run: one iteration each,
    // simulated, nothing projected
    let stall_csv = work.join("stall.csv");
    let o = report_scene(
        &stall_csv,
        "sim-stall",
        &["--patience", "1", "--min-gain", "1"],
    );
    assert!(o.status.success(), "{}{}", stdout(&o), stderr(&o));
    assert!(
        stdout(&o).contains("the stall rule (patience 1"),
        "{}",
        stdout(&o)
    );
    let stall = std::fs::read_to_string(&stall_csv).unwrap();
    let stall_rows: Vec<Vec<&str>> = stall
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(stall_rows.len(), 4, "{stall}");
    for r in &stall_rows {
        assert_eq!(r[col("iterations_simulated")], "1", "{r:?}");
        assert_eq!(r[col("detection_iterations")], "1", "{r:?}");
        let ms: f64 = r[col("ms_per_detection")].parse().unwrap();
        let clocks: f64 = r[col("clocks_simulated")].parse().unwrap();
        assert!((ms - clocks / 200e3).abs() < 0.001, "{r:?}");
    }
    // --frame-scale 1 halves every detection: the same detections, divisor 2, other clocks; and
    // --plot draws figure 5 as a 1200 x 620 PNG
    let half_csv = work.join("half.csv");
    let png = work.join("fig5.png");
    let o = report_scene(
        &half_csv,
        "sim-half",
        &["--frame-scale", "1", "--plot", png.to_str().unwrap()],
    );
    assert!(o.status.success(), "{}{}", stdout(&o), stderr(&o));
    let half = std::fs::read_to_string(&half_csv).unwrap();
    let half_rows: Vec<Vec<&str>> = half
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(half_rows.len(), rows.len(), "{half}");
    for (h, f) in half_rows.iter().zip(&rows) {
        assert_eq!(h[..4], f[..4], "{half}\n{text}");
        assert_eq!(h[col("resolution_divisor")], "2", "{half}");
    }
    let clocks = |rs: &[Vec<&str>]| -> Vec<String> {
        rs.iter()
            .map(|r| r[col("clocks_simulated")].to_string())
            .collect()
    };
    assert_ne!(clocks(&half_rows), clocks(&rows), "{half}\n{text}");
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    let be = |k: usize| u32::from_be_bytes(bytes[k..k + 4].try_into().unwrap());
    assert_eq!((be(16), be(20)), (1200, 620));
    // a bad scene writes no CSV
    let none = work.join("none.csv");
    let o = grip(&[
        "report",
        "--scene",
        work.join("no-scene").to_str().unwrap(),
        "--csv",
        none.to_str().unwrap(),
    ]);
    assert!(
        !o.status.success() && stderr(&o).contains("--scene"),
        "{}",
        stderr(&o)
    );
    assert!(!none.exists());
    let _ = std::fs::remove_dir_all(&work);
}

#[test]
fn report_bad_inputs_give_one_line_errors() {
    for (args, needle) in [
        (vec!["--iterations", "0"], "--iterations"),
        (vec!["--models", "nosuch"], "unknown class 'nosuch'"),
        (vec!["--samples", "0"], "--samples 0"),
        (vec!["--cores", "0"], "--cores 0"),
        (vec!["--per-class", "0"], "--per-class 0"),
        (vec!["--frame-scale", "quarter"], "--frame-scale 'quarter'"),
        (vec!["--scene", "no-such-scene"], "--scene 'no-such-scene'"),
        (vec!["--scene", "x", "--synthetic"], "cannot be used with"),
        (vec!["--floors", "--plot", "f.png"], "cannot be used with"),
        (
            vec!["--activity", "no-such-folder/a.saif"],
            "--activity 'no-such-folder/a.saif': folder 'no-such-folder' does not exist",
        ),
    ] {
        refuses("report", &args, needle);
    }
}

/// `grip timing` on a small design: the spec's one line, the report, and one-line errors for a
/// missing folder, an empty one, a stale files.f, a bad period and a missing module.
#[test]
fn timing_prints_the_verdict_and_refuses_bad_inputs() {
    let dir = tmp("timing");
    let rtl = dir.join("rtl");
    std::fs::create_dir_all(&rtl).unwrap();
    std::fs::write(
        rtl.join("top.v"),
        "module top(input clk, input [15:0] a, b, output reg [15:0] y);\n  reg [15:0] ra, rb;\n  \
         always @(posedge clk) begin ra <= a; rb <= b; y <= ra + rb; end\nendmodule\n",
    )
    .unwrap();
    let report = dir.join("timing.md");
    let r = rtl.to_str().unwrap();
    let o = grip(&[
        "timing",
        "--rtl",
        r,
        "--top",
        "top",
        "--report",
        report.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout);
    let line = out.lines().next().unwrap_or("");
    assert!(
        line.starts_with("timing: worst slack ")
            && line.ends_with("ns at 200 MHz (estimate) -> meets"),
        "{out}"
    );
    let text = std::fs::read_to_string(&report).unwrap();
    assert!(text.contains("The worst path") && text.contains("| slack | end points |"));
    // at 0.5 ns the same adder fails
    let o = grip(&["timing", "--rtl", r, "--top", "top", "--period", "0.5"]);
    assert!(String::from_utf8_lossy(&o.stdout).contains("at 2000 MHz (estimate) -> fails"));
    let empty = dir.join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let stale = dir.join("stale");
    std::fs::create_dir_all(&stale).unwrap();
    std::fs::write(stale.join("files.f"), "gone.v\n").unwrap();
    for (args, words) in [
        (vec!["--rtl", "/nonexistent/rtl"], "/nonexistent/rtl"),
        (vec!["--rtl", empty.to_str().unwrap()], "no Verilog files"),
        (vec!["--rtl", stale.to_str().unwrap()], "gone.v"),
        (vec!["--rtl", r, "--period", "0"], "--period 0"),
        (vec!["--rtl", r, "--top", "nothere"], "nothere"),
    ] {
        refuses("timing", &args, words);
    }
}

/// `grip formal` on an emitted design whose load port ignores `busy`: that property fails with
/// its trace, the others keep their verdicts, the exit status is 1; bad arguments are one line.
#[test]
fn formal_reports_a_broken_port_with_its_trace_and_refuses_bad_inputs() {
    let dir = tmp("formal");
    let config = dir.join("small.json");
    std::fs::write(
        &config,
        r#"{"cores": 1, "max_size": 4, "max_vertices": 8, "max_triangles": 8}"#,
    )
    .unwrap();
    let out = dir.join("build");
    let o = grip(&[
        "build",
        "--config",
        config.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--no-synth",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let rtl = out.join("rtl");
    let top = rtl.join("grip_accelerator.v");
    let text = std::fs::read_to_string(&top).unwrap();
    let sound = "s_axis$tready = ~busy_now & reset_hold$axi_live;";
    assert!(
        text.contains(sound),
        "the emitted load port's ready changed"
    );
    std::fs::write(
        &top,
        text.replace(sound, "s_axis$tready = reset_hold$axi_live;"),
    )
    .unwrap();
    let traces = dir.join("traces");
    let o = grip(&[
        "formal",
        "--rtl",
        rtl.to_str().unwrap(),
        "--depth",
        "8",
        "--traces",
        traces.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let printed = stdout(&o);
    let lines: Vec<&str> = printed.lines().collect();
    assert_eq!(lines.len(), 15, "{printed}");
    let failed: Vec<&&str> = lines.iter().filter(|l| l.contains("FAILED")).collect();
    assert_eq!(failed.len(), 1, "{printed}");
    assert!(
        failed[0].starts_with("axis_load_not_busy: FAILED at clock "),
        "{printed}"
    );
    assert!(traces.join("axis_load_not_busy.vcd").is_file());
    assert!(
        lines.contains(&"axil_b_held: proven (k-induction, k = 4)"),
        "{printed}"
    );
    assert_eq!(
        lines[13], "start_while_busy_ignored: proven (k-induction, k = 4)",
        "{printed}"
    );
    assert_eq!(
        lines[14], "formal: 12 proven, 1 bounded, 1 failed",
        "{printed}"
    );
    for (args, words) in [
        (vec!["--depth", "0"], "--depth 0"),
        (vec!["--depth", "4", "--induction", "6"], "--induction 6"),
        (vec!["--rtl", "/nonexistent/rtl"], "/nonexistent/rtl"),
        (
            vec!["--config", "/nonexistent/c.json"],
            "/nonexistent/c.json",
        ),
    ] {
        refuses("formal", &args, words);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `grip report --activity` on a small accelerator: the latency table as without it, then the
/// first detection's activity through the block-design wrapper as a SAIF that `grip build
/// --activity` takes (the SAIF's counts: `grip-hw`'s tests/saif.rs).
#[cfg(feature = "full-tier")]
#[test]
fn report_writes_the_first_detections_switching_activity() {
    let work = tmp("report-activity");
    let saif = work.join("foam.saif");
    let o = grip(&[
        "report",
        "--cores",
        "2",
        "--samples",
        "6",
        "--iterations",
        "1",
        "--models",
        "foam_brick",
        "--size",
        "48",
        "--build",
        work.join("no-build").to_str().unwrap(),
        "--activity",
        saif.to_str().unwrap(),
    ]);
    let out = stdout(&o);
    assert!(o.status.success(), "{out}{}", stderr(&o));
    assert!(out.contains("| 061_foam_brick |"), "{out}");
    assert!(
        out.contains("Switching activity of 061_foam_brick (")
            && out.contains("  flip-flop outputs: ")
            && out.contains("  other nets: "),
        "{out}"
    );
    let text = std::fs::read_to_string(&saif).unwrap();
    assert!(text.starts_with("(SAIFILE") && text.contains("(INSTANCE grip_accelerator_0\n"));
    let hdl = work.join("hdl-out");
    std::fs::write(work.join("cfg.json"), r#"{"cores": 2, "max_size": 48}"#).unwrap();
    let b = grip(&[
        "build",
        "--out",
        hdl.to_str().unwrap(),
        "--no-synth",
        "--config",
        work.join("cfg.json").to_str().unwrap(),
        "--activity",
        saif.to_str().unwrap(),
    ]);
    assert!(b.status.success(), "{}", stderr(&b));
    assert_eq!(
        std::fs::read_to_string(hdl.join("vivado/grip_activity.saif")).unwrap(),
        text
    );
    let _ = std::fs::remove_dir_all(&work);
}
