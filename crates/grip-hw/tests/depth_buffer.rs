//! The depth buffer against the model's z-buffer rule, contour map and inlier counts: every
//! depth word and contour bit of the finished frame as the pass streams it, the four counts and
//! the pass length, in rust-hdl and in the emitted Verilog under Verilator and Icarus (cases run
//! back to back, so the pass's clearing is checked too); lint and a Yosys estimate.

use grip_hw::cosim::{zbuffer, Sim};
use grip_hw::testkit::{assert_named_and_lint_clean, tier, work_dir};
use std::path::{Path, PathBuf};

fn tmp(name: &str) -> PathBuf {
    work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), name)
}

#[test]
fn cases_exercise_the_z_test_the_contour_and_the_counts() {
    let cases = zbuffer::cases(12, 1);
    let all: Vec<_> = cases.iter().map(|k| k.expected()).collect();
    assert_eq!(
        all[0].counts.rendered, 0,
        "the first case is an empty frame"
    );
    // pass rectangles: empty, the whole frame, and boxes inside the frame with and without a
    // margin around the covered pixels
    assert!(cases[0].rect.is_none());
    assert_eq!(
        cases[2].rect,
        Some((0, cases[2].size - 1, 0, cases[2].size - 1))
    );
    assert!(cases.iter().any(|k| matches!(k.rect, Some((a, b, c, d))
        if b - a + 1 < k.size && d - c + 1 < k.size)));
    for k in &cases {
        // every covered pixel lies inside the rectangle
        let n = k.size;
        let depth = k.expected().depth;
        for (p, &z) in depth.iter().enumerate() {
            let (i, j) = (p as u32 % n, p as u32 / n);
            if z != 0 {
                let (a, b, c, d) = k.rect.expect("a covered pixel needs a rectangle");
                assert!(a <= i && i <= b && c <= j && j <= d);
            }
        }
    }
    assert!(all
        .iter()
        .any(|e| e.counts.edges > 0 && e.counts.edge_inliers > 0));
    assert!(all
        .iter()
        .any(|e| e.counts.inliers > 0 && e.counts.inliers < e.counts.rendered));
    // some contour pixel is interior to the covered region (a depth step, not the silhouette)
    let step_contour = cases.iter().zip(&all).any(|(k, e)| {
        let n = k.size as usize;
        (0..n * n).any(|p| {
            let (i, j) = (p % n, p / n);
            e.contour[p]
                && i > 0
                && j > 0
                && i + 1 < n
                && j + 1 < n
                && [p - 1, p + 1, p - n, p + n]
                    .iter()
                    .all(|&q| e.depth[q] != 0)
        })
    });
    assert!(step_contour);
}

#[test]
fn rust_hdl_simulation_matches_the_model() {
    let cases = zbuffer::cases(12, 1);
    let out = zbuffer::run(&cases, Sim::RustHdl, &tmp("zbuffer_rust_hdl")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn emitted_verilog_matches_the_model_in_verilator() {
    let cases = zbuffer::cases(tier(150, 750), 2);
    let out = zbuffer::run(&cases, Sim::Verilator, &tmp("zbuffer_verilator")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn emitted_verilog_matches_the_model_in_icarus() {
    let cases = zbuffer::cases(5, 3);
    let out = zbuffer::run(&cases, Sim::Icarus, &tmp("zbuffer_icarus")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn emitted_verilog_is_lint_clean_and_named_for_vivado() {
    assert_named_and_lint_clean(&tmp("zbuffer_lint"), zbuffer::TOP, &zbuffer::verilog());
}

/// Full tier (`scripts/test.sh --full`): the Yosys resource estimate.
#[cfg(feature = "full-tier")]
mod full_tier {
    use super::*;
    use grip_hw::testkit::{write_rtl, yosys_stat};

    #[test]
    fn emitted_verilog_synthesises_for_ultrascale_plus() {
        let dir = tmp("zbuffer_yosys");
        let rtl = write_rtl(&dir, zbuffer::TOP, &zbuffer::verilog());
        let stat = yosys_stat(&dir, &rtl, zbuffer::TOP);
        // the z-buffer is block RAM; one multiplier: the pass rectangle's first address j_lo size
        assert!(stat.count("RAMB") >= 1, "{}", stat.0);
        assert!(stat.count("DSP48E2") <= 1, "{}", stat.0);
    }
}
