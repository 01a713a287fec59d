//! The depth buffer against the model's z-buffer rule, contour map and inlier counts: every
//! depth word and contour bit of the finished frame as the pass streams it, the four counts and
//! the pass length, in rust-hdl and in the emitted Verilog under Verilator and Icarus (cases run
//! back to back, so the pass's clearing is checked too); lint and a Yosys estimate.

use grip_hw::blocks::depth_buffer::cosim;
use grip_hw::blocks::depth_buffer::DepthBuffer;
use grip_model::likelihood::Likelihood;

#[test]
fn cases_exercise_the_z_test_the_contour_and_the_counts() {
    let cases = cosim::cases(12, 1);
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
    // under the occlusion rule some case leaves occluded pixels and contour pixels out
    let by_paper = |k: &cosim::Case| {
        let mut k = k.clone();
        k.params.likelihood = Likelihood::Paper;
        k.expected().counts
    };
    assert!(cases.iter().zip(&all).any(|(k, e)| {
        let paper = by_paper(k);
        k.params.likelihood == Likelihood::Occlusion
            && e.counts.rendered < paper.rendered
            && e.counts.edges < paper.edges
    }));
}

grip_hw::cosim_tests!(
    DepthBuffer,
    rust_hdl: 12,
    verilator: (150, 750),
    icarus: 5,
    corrupted: 4,
    synth: |stat| {
        // the z-buffer is block RAM; one multiplier: the pass rectangle's first address j_lo size
        assert!(stat.count("RAMB") >= 1, "{}", stat.0);
        assert!(stat.count("DSP48E2") <= 1, "{}", stat.0);
    },
);
