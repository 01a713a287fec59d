//! The fixed-point renderer: the bit-exact definition of the raster core's transform, projection,
//! triangle setup, traversal and z-buffer (paper section 4.1, figure 2).
//!
//! Pipeline, per sample:
//! 1. `R` from the pose ([`crate::pose::rotation_q16`]).
//! 2. Per vertex ([`transform_vertex`]): camera point `P = ((R v + 2^15) >> 16) + t` in 1/256 mm;
//!    near/far test; reciprocal `w = floor(2^38 / Z)`; guard-band test; window coordinates with
//!    4 sub-pixel bits `x = (U w + 2^41) >> 42` where `U = fx X + (cx - 256 u0) Z` (Q.8 camera).
//! 3. Per triangle ([`TriangleSetup::new`]): `D = E01(V2)` (paper eq. 9); `D == 0` is degenerate and
//!    skipped; back faces (`D < 0`) are culled, or flipped when culling is off; bounding box of pixel
//!    centres clipped to the frame; a top-left ownership rule for pixels exactly on an edge.
//! 4. Per pixel (`for_each_fragment`): inside iff every biased edge function is >= 0; depth by
//!    perspective-correct interpolation of `w`: `S = E12 w0 + E20 w1 + E01 w2`,
//!    `depth_mm = (D * 2^30 + (S >> 1)) / S`, saturated to [1, 65535].
//! 5. Z-buffer: 16-bit mm, 0 = empty; a fragment is written when the pixel is empty or the fragment
//!    is strictly nearer (ties keep the earlier triangle).

use crate::camera::{CameraQ, Frame};
use crate::fixed::{
    DEPTH_MAX, DEPTH_SHIFT, GUARD_BAND_SUB, RECIP_SHIFT, SUBPIXEL_FRAC, Z_FAR_L, Z_NEAR_L,
};
use crate::mesh::MeshQ;
use crate::pose::PoseQ;

/// Which triangles are drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Cull {
    /// Draw only triangles facing the camera (counter-clockwise seen from outside, the OBJ norm).
    #[default]
    Back,
    /// Draw both faces (for meshes with inconsistent winding); back faces are flipped.
    None,
}

impl Cull {
    pub fn parse(s: &str) -> Result<Cull, crate::InputError> {
        match s {
            "back" => Ok(Cull::Back),
            "none" => Ok(Cull::None),
            _ => Err(crate::InputError::new(format!(
                "--cull '{s}': expected 'back' or 'none'"
            ))),
        }
    }
}

/// A vertex after transform and projection.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct ScreenVertex {
    /// Window x, y in 1/16 pixel (pixel centre (i, j) is at (16 i, 16 j)).
    pub x: i32,
    pub y: i32,
    /// floor(2^38 / Z), Z in 1/256 mm.
    pub w: i64,
    /// Camera-space Z in 1/256 mm (for diagnostics and vectors).
    pub z: i64,
    /// False when the vertex is nearer than the near plane, beyond the far limit or outside the
    /// guard band: every triangle using it is culled.
    pub valid: bool,
}

/// Camera point of a model vertex: `((R v + 2^15) >> 16) + t`, all in 1/256 mm.
#[inline]
pub fn camera_point(r: &[[i64; 3]; 3], t: &[i32; 3], v: &[i32; 3]) -> [i64; 3] {
    let mut p = [0i64; 3];
    for i in 0..3 {
        let acc = r[i][0] * i64::from(v[0]) + r[i][1] * i64::from(v[1]) + r[i][2] * i64::from(v[2]);
        p[i] = ((acc + (1 << 15)) >> 16) + i64::from(t[i]);
    }
    p
}

/// Transform and project one vertex (step 2 of the module doc).
#[inline(always)]
pub fn transform_vertex(
    r: &[[i64; 3]; 3],
    t: &[i32; 3],
    v: &[i32; 3],
    cam: &CameraQ,
    frame: &Frame,
) -> ScreenVertex {
    let [x, y, z] = camera_point(r, t, v);
    if !(Z_NEAR_L..Z_FAR_L).contains(&z) {
        return ScreenVertex {
            z,
            ..Default::default()
        };
    }
    let w = ((1u64 << RECIP_SHIFT) / z as u64) as i64; // z > 0 here
    let ccx = cam.cx - (i64::from(frame.u0) << 8);
    let ccy = cam.cy - (i64::from(frame.v0) << 8);
    let u = cam.fx * x + ccx * z;
    let v = cam.fy * y + ccy * z;
    // |x_sub| < 2^15  <=>  |U| < 2^19 Z  (x_sub = U / (16 Z))
    let lim = z << (15 + SUBPIXEL_FRAC);
    if u < -lim || u >= lim || v < -lim || v >= lim {
        return ScreenVertex {
            z,
            w,
            ..Default::default()
        };
    }
    let sh = RECIP_SHIFT + SUBPIXEL_FRAC;
    let sat = |q: i64| q.clamp(-GUARD_BAND_SUB, GUARD_BAND_SUB - 1) as i32;
    ScreenVertex {
        x: sat((u * w + (1 << (sh - 1))) >> sh),
        y: sat((v * w + (1 << (sh - 1))) >> sh),
        w,
        z,
        valid: true,
    }
}

/// One edge function `E(x, y) = (x - xa) dy - (y - ya) dx` (paper eq. 9), in 1/256 px^2.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EdgeFn {
    pub xa: i64,
    pub ya: i64,
    pub dx: i64,
    pub dy: i64,
    /// 0 when this edge owns pixels lying exactly on it (top-left rule), 1 otherwise: a pixel is
    /// inside when `E - bias >= 0`.
    pub bias: i64,
}

impl EdgeFn {
    fn new(a: &ScreenVertex, b: &ScreenVertex) -> EdgeFn {
        let dx = i64::from(b.x) - i64::from(a.x);
        let dy = i64::from(b.y) - i64::from(a.y);
        // Top-left rule for D > 0 (counter-clockwise on the y-down screen): a left edge runs
        // downwards (dy > 0), a top edge runs leftwards (dy == 0, dx < 0). Reversing an edge flips
        // the answer, so two triangles sharing an edge never both own a pixel on it.
        let owner = dy > 0 || (dy == 0 && dx < 0);
        EdgeFn {
            xa: i64::from(a.x),
            ya: i64::from(a.y),
            dx,
            dy,
            bias: i64::from(!owner),
        }
    }
    /// Value at sub-pixel point (x, y).
    #[inline]
    pub fn at(&self, x: i64, y: i64) -> i64 {
        (x - self.xa) * self.dy - (y - self.ya) * self.dx
    }
}

/// Everything the traversal needs for one triangle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TriangleSetup {
    /// E12, E20, E01: edge k is opposite vertex k, so its value weights vertex k's `w`.
    pub edges: [EdgeFn; 3],
    /// Twice the signed area in 1/256 px^2, > 0.
    pub d: i64,
    /// Reciprocals of the (possibly reordered) vertices 0, 1, 2.
    pub w: [i64; 3],
    /// Inclusive bounding box of covered pixel centres, clipped to the frame.
    pub i_lo: u32,
    pub i_hi: u32,
    pub j_lo: u32,
    pub j_hi: u32,
}

/// Why a triangle produced no fragments before traversal.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Skip {
    /// A vertex failed the near/far or guard-band test.
    Clipped,
    /// Zero area after projection.
    Degenerate,
    /// Facing away from the camera.
    BackFacing,
    /// Bounding box misses the frame or holds no pixel centre.
    Outside,
}

impl TriangleSetup {
    #[inline(always)]
    pub fn new(
        v0: &ScreenVertex,
        v1: &ScreenVertex,
        v2: &ScreenVertex,
        cull: Cull,
        size: u32,
    ) -> Result<TriangleSetup, Skip> {
        if !(v0.valid && v1.valid && v2.valid) {
            return Err(Skip::Clipped);
        }
        let e01 = EdgeFn::new(v0, v1);
        let mut d = e01.at(i64::from(v2.x), i64::from(v2.y));
        let (a, b, c) = if d > 0 {
            (v0, v1, v2)
        } else if d == 0 {
            return Err(Skip::Degenerate);
        } else if cull == Cull::Back {
            return Err(Skip::BackFacing);
        } else {
            d = -d;
            (v0, v2, v1)
        };
        let xmin = i64::from(a.x.min(b.x).min(c.x));
        let xmax = i64::from(a.x.max(b.x).max(c.x));
        let ymin = i64::from(a.y.min(b.y).min(c.y));
        let ymax = i64::from(a.y.max(b.y).max(c.y));
        let s = SUBPIXEL_FRAC;
        let round_up = (1i64 << s) - 1;
        // pixel centres 16 i inside [xmin, xmax]: ceil(xmin / 16) ..= floor(xmax / 16)
        let i_lo = ((xmin + round_up) >> s).max(0);
        let i_hi = (xmax >> s).min(i64::from(size) - 1);
        let j_lo = ((ymin + round_up) >> s).max(0);
        let j_hi = (ymax >> s).min(i64::from(size) - 1);
        if i_lo > i_hi || j_lo > j_hi {
            return Err(Skip::Outside);
        }
        Ok(TriangleSetup {
            edges: [EdgeFn::new(b, c), EdgeFn::new(c, a), EdgeFn::new(a, b)],
            d,
            w: [a.w, b.w, c.w],
            i_lo: i_lo as u32,
            i_hi: i_hi as u32,
            j_lo: j_lo as u32,
            j_hi: j_hi as u32,
        })
    }

    /// Pixels in the bounding box (what the traversal visits).
    pub fn box_pixels(&self) -> u64 {
        u64::from(self.i_hi - self.i_lo + 1) * u64::from(self.j_hi - self.j_lo + 1)
    }

    /// Clocks the raster core's traversal walks this triangle's box (the hardware's timing, not
    /// its result): row by row from the box's first column, each clock does one of
    /// - skip the rest of the row, when one edge function is negative at both this pixel and the
    ///   row's last one (a linear function negative at both ends of a run is negative on all of
    ///   it, so every pixel there is outside);
    /// - skip [`WALK_SKIP`] pixels, when they lie in the row and one edge function is negative at
    ///   the first and the last of them;
    /// - visit this pixel (a fragment if inside), then end the row if it was the last one or every
    ///   later pixel of the row is outside (the same test from the next pixel), else step one.
    ///
    /// The fragments are the same as a visit of every box pixel; only outside pixels are skipped.
    pub fn walk_clocks(&self) -> u64 {
        let step = 1i64 << SUBPIXEL_FRAC;
        let reach = WALK_SKIP - 1;
        let mut clocks = 0u64;
        for j in self.j_lo..=self.j_hi {
            let y = i64::from(j) * step;
            let t = |k: usize, i: u32| {
                let e = &self.edges[k];
                e.at(i64::from(i) * step, y) - e.bias
            };
            // pixels a..=b all outside, by one edge's values at a and b
            let out = |a: u32, b: u32| (0..3).any(|k| t(k, a) < 0 && t(k, b) < 0);
            let mut i = self.i_lo;
            loop {
                clocks += 1;
                if out(i, self.i_hi) {
                    break;
                }
                if i + reach <= self.i_hi && out(i, i + reach) {
                    i += WALK_SKIP;
                    continue;
                }
                if i == self.i_hi || out(i + 1, self.i_hi) {
                    break;
                }
                i += 1;
            }
        }
        clocks
    }

    /// Depth in mm of the fragment whose interpolated reciprocal sum is `s` (> 0 inside).
    #[inline(always)]
    pub fn depth_from_s(&self, s: i64) -> u16 {
        let num = ((self.d as u64) << DEPTH_SHIFT) + ((s as u64) >> 1);
        let q = num / s as u64;
        q.clamp(1, u64::from(DEPTH_MAX)) as u16
    }

    /// Visit every covered pixel (i, j) in row-major order with its depth in mm.
    pub fn for_each_fragment(&self, f: impl FnMut(u32, u32, u16)) {
        self.for_each_fragment_with(&mut FragmentScratch::default(), f)
    }

    /// [`Self::for_each_fragment`] with a reusable buffer. Inside pixels are first gathered
    /// without data-dependent branches (packed `j << 16 | i`), then emitted in one loop: on small
    /// triangles a mispredicted branch per row end would cost more than the tests themselves.
    #[inline]
    pub fn for_each_fragment_with(
        &self,
        scratch: &mut FragmentScratch,
        mut f: impl FnMut(u32, u32, u16),
    ) {
        let step = 1i64 << SUBPIXEL_FRAC;
        let [e0, e1, e2] = &self.edges;
        let x0 = i64::from(self.i_lo) * step;
        let y0 = i64::from(self.j_lo) * step;
        // per-pixel and per-row increments of the edge functions and of S
        let (sx0, sx1, sx2) = (e0.dy * step, e1.dy * step, e2.dy * step);
        let (sy0, sy1, sy2) = (-e0.dx * step, -e1.dx * step, -e2.dx * step);
        let ds = sx0 * self.w[0] + sx1 * self.w[1] + sx2 * self.w[2];
        let dsy = sy0 * self.w[0] + sy1 * self.w[1] + sy2 * self.w[2];
        let (mut a0, mut a1, mut a2) = (e0.at(x0, y0), e1.at(x0, y0), e2.at(x0, y0));
        let s00 = a0 * self.w[0] + a1 * self.w[1] + a2 * self.w[2];
        let width = (self.i_hi - self.i_lo + 1) as usize;
        let buf = &mut scratch.0;
        buf.resize(FRAGMENT_BATCH, 0);
        let mut n = 0usize;
        let steps = (s00, dsy, ds);
        for dj in 0..=(self.j_hi - self.j_lo) {
            // biased edge values: the sign bit of their OR is the inside test
            let (mut b0, mut b1, mut b2) = (a0 - e0.bias, a1 - e1.bias, a2 - e2.bias);
            let mut di = 0usize;
            while di < width {
                if n + (width - di).min(FRAGMENT_BATCH) > FRAGMENT_BATCH {
                    self.emit(&buf[..n], steps, &mut f);
                    n = 0;
                }
                let end = (di + FRAGMENT_BATCH - n).min(width);
                for k in di..end {
                    buf[n] = (dj << 16) | k as u32;
                    n += usize::from((b0 | b1 | b2) >= 0);
                    b0 += sx0;
                    b1 += sx1;
                    b2 += sx2;
                }
                di = end;
            }
            a0 += sy0;
            a1 += sy1;
            a2 += sy2;
        }
        self.emit(&buf[..n], steps, &mut f);
    }
}

impl TriangleSetup {
    /// Emit gathered fragments; `steps` = (S at the box corner, S per row, S per pixel).
    #[inline(always)]
    fn emit(&self, buf: &[u32], steps: (i64, i64, i64), f: &mut impl FnMut(u32, u32, u16)) {
        let (s00, dsy, ds) = steps;
        for &p in buf {
            let (dj, di) = (p >> 16, p & 0xFFFF);
            let s = s00 + i64::from(dj) * dsy + i64::from(di) * ds;
            f(self.i_lo + di, self.j_lo + dj, self.depth_from_s(s));
        }
    }
}

/// Pixels the raster core's traversal skips in one clock when it proves them all outside
/// ([`TriangleSetup::walk_clocks`]).
pub const WALK_SKIP: u32 = 4;

/// Fragments gathered before they are emitted (a multiple of the widest frame row).
const FRAGMENT_BATCH: usize = 2048;

/// Reusable gather buffer of the traversal.
#[derive(Clone, Debug, Default)]
pub struct FragmentScratch(Vec<u32>);

/// A rendered frame: `size x size` depth words in mm, row-major, 0 = not covered.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DepthFrame {
    pub size: u32,
    pub depth: Vec<u16>,
    /// Inclusive box (i_lo, i_hi, j_lo, j_hi) holding every covered pixel; `None` for an empty
    /// frame. With `spans`, only a speed-up: every result is defined over the whole frame.
    pub bounds: Option<(u32, u32, u32, u32)>,
    /// Per row, an inclusive column range (lo, hi) holding every covered pixel of the row;
    /// lo > hi for a row without one.
    pub spans: Vec<(u16, u16)>,
}

const EMPTY_SPAN: (u16, u16) = (u16::MAX, 0);

impl DepthFrame {
    pub fn new(size: u32) -> DepthFrame {
        DepthFrame {
            size,
            depth: vec![0; (size as usize) * (size as usize)],
            bounds: None,
            spans: vec![EMPTY_SPAN; size as usize],
        }
    }
    /// A frame from depth words (e.g. the float twin's), with its bounds and spans.
    pub fn from_depth(size: u32, depth: Vec<u16>) -> DepthFrame {
        assert_eq!(depth.len(), (size * size) as usize);
        let mut f = DepthFrame {
            depth,
            ..DepthFrame::new(size)
        };
        let s = size as usize;
        let (mut b, mut any) = ((u32::MAX, 0, u32::MAX, 0), false);
        for j in 0..s {
            let row = &f.depth[j * s..(j + 1) * s];
            if let (Some(lo), Some(hi)) = (
                row.iter().position(|&d| d != 0),
                row.iter().rposition(|&d| d != 0),
            ) {
                f.spans[j] = (lo as u16, hi as u16);
                b = (
                    b.0.min(lo as u32),
                    b.1.max(hi as u32),
                    b.2.min(j as u32),
                    b.3.max(j as u32),
                );
                any = true;
            }
        }
        f.bounds = any.then_some(b);
        f
    }
    pub fn covered(&self, i: u32, j: u32) -> bool {
        self.depth[(j * self.size + i) as usize] != 0
    }
    pub fn covered_count(&self) -> usize {
        self.depth.iter().filter(|&&d| d != 0).count()
    }
    fn clear(&mut self) {
        if let Some((_, _, j_lo, j_hi)) = self.bounds.take() {
            for j in j_lo..=j_hi {
                let (lo, hi) = std::mem::replace(&mut self.spans[j as usize], EMPTY_SPAN);
                if lo <= hi {
                    let row = (j * self.size) as usize;
                    self.depth[row + lo as usize..=row + hi as usize].fill(0);
                }
            }
        }
    }
}

/// Work counters of one render (the hardware's cycle model builds on them).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RenderStats {
    pub vertices: u64,
    pub triangles: u64,
    pub triangles_drawn: u64,
    /// Pixels of the clipped bounding boxes of drawn triangles (what a box traversal visits).
    pub pixels_visited: u64,
    pub fragments: u64,
}

/// Renderer options.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RasterConfig {
    pub cull: Cull,
}

impl Default for RasterConfig {
    fn default() -> Self {
        RasterConfig { cull: Cull::Back }
    }
}

/// The fixed-point engine, holding its buffers so repeated renders allocate nothing.
#[derive(Clone)]
pub struct FixedRenderer {
    mesh: MeshQ,
    cam: CameraQ,
    cfg: RasterConfig,
    verts: Vec<ScreenVertex>,
    frame: DepthFrame,
    scratch: FragmentScratch,
    pub stats: RenderStats,
}

impl FixedRenderer {
    pub fn new(mesh: MeshQ, cam: CameraQ, cfg: RasterConfig, size: u32) -> FixedRenderer {
        let n = mesh.vertices.len();
        FixedRenderer {
            mesh,
            cam,
            cfg,
            verts: vec![ScreenVertex::default(); n],
            frame: DepthFrame::new(size),
            scratch: FragmentScratch::default(),
            stats: RenderStats::default(),
        }
    }

    pub fn mesh(&self) -> &MeshQ {
        &self.mesh
    }

    /// The projected vertices of the last render.
    pub fn screen_vertices(&self) -> &[ScreenVertex] {
        &self.verts
    }

    /// The traversal clocks of the last render: [`TriangleSetup::walk_clocks`] over its drawn
    /// triangles (recomputed here, so that renders do not pay for the hardware's timing model).
    pub fn walk_clocks(&self) -> Vec<u64> {
        self.mesh
            .triangles
            .iter()
            .filter_map(|t| {
                let [a, b, c] = t.map(|k| &self.verts[k as usize]);
                TriangleSetup::new(a, b, c, self.cfg.cull, self.frame.size).ok()
            })
            .map(|setup| setup.walk_clocks())
            .collect()
    }

    /// Render one sample into the frame (whose `size` must be the renderer's).
    pub fn render(&mut self, pose: &PoseQ, frame: &Frame) -> &DepthFrame {
        assert_eq!(
            frame.size, self.frame.size,
            "frame size differs from the renderer's"
        );
        self.frame.clear();
        let r = pose.rotation();
        for (sv, v) in self.verts.iter_mut().zip(&self.mesh.vertices) {
            *sv = transform_vertex(&r, &pose.t, v, &self.cam, frame);
        }
        let mut stats = RenderStats {
            vertices: self.verts.len() as u64,
            triangles: self.mesh.triangles.len() as u64,
            ..Default::default()
        };
        let size = frame.size;
        let (mut bi_lo, mut bi_hi, mut bj_lo, mut bj_hi) = (u32::MAX, 0u32, u32::MAX, 0u32);
        let depth = &mut self.frame.depth;
        let spans = &mut self.frame.spans;
        for t in &self.mesh.triangles {
            let [a, b, c] = t.map(|k| &self.verts[k as usize]);
            let Ok(setup) = TriangleSetup::new(a, b, c, self.cfg.cull, size) else {
                continue;
            };
            stats.triangles_drawn += 1;
            stats.pixels_visited += setup.box_pixels();
            let mut frags = 0u64;
            setup.for_each_fragment_with(&mut self.scratch, |i, j, z| {
                frags += 1;
                let cell = &mut depth[(j * size + i) as usize];
                // empty (0) or strictly nearer: written as a select, not a branch
                let old = *cell;
                *cell = if old.wrapping_sub(1) >= z { z } else { old };
                let span = &mut spans[j as usize];
                span.0 = span.0.min(i as u16);
                span.1 = span.1.max(i as u16);
            });
            if frags > 0 {
                // the box of a triangle with fragments bounds them; the union bounds the frame
                bi_lo = bi_lo.min(setup.i_lo);
                bi_hi = bi_hi.max(setup.i_hi);
                bj_lo = bj_lo.min(setup.j_lo);
                bj_hi = bj_hi.max(setup.j_hi);
            }
            stats.fragments += frags;
        }
        self.frame.bounds = (bi_lo <= bi_hi).then_some((bi_lo, bi_hi, bj_lo, bj_hi));
        self.stats = stats;
        &self.frame
    }
}

/// Render one pose with a fresh renderer (convenience for commands and tests).
pub fn render_fixed(
    mesh: &MeshQ,
    cam: &CameraQ,
    frame: &Frame,
    pose: &PoseQ,
    cfg: RasterConfig,
) -> DepthFrame {
    let mut r = FixedRenderer::new(mesh.clone(), *cam, cfg, frame.size);
    r.render(pose, frame).clone()
}
