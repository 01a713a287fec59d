//! Small PNG plots (accuracy against threshold; latency per class), drawn directly into an RGB
//! buffer with a built-in 5 x 7 pixel font, so no font files or system libraries are needed.

use grip_model::image_io::{encode_rgb, write_all_or_nothing};
use grip_model::InputError;
use std::path::Path;

const W: i32 = 720;
const H: i32 = 480;
const LEFT: i32 = 70;
const RIGHT: i32 = 20;
const TOP: i32 = 40;
const BOTTOM: i32 = 60;
const COLOURS: [[u8; 3]; 6] = [
    [31, 119, 180],
    [214, 39, 40],
    [44, 160, 44],
    [255, 127, 14],
    [148, 103, 189],
    [140, 86, 75],
];

struct Canvas {
    w: i32,
    h: i32,
    px: Vec<[u8; 3]>,
}

impl Canvas {
    fn new(w: i32, h: i32) -> Canvas {
        Canvas {
            w,
            h,
            px: vec![[255, 255, 255]; (w * h) as usize],
        }
    }
    fn set(&mut self, x: i32, y: i32, c: [u8; 3]) {
        if (0..self.w).contains(&x) && (0..self.h).contains(&y) {
            self.px[(y * self.w + x) as usize] = c;
        }
    }
    fn rect(&mut self, x0: i32, y0: i32, x1: i32, y1: i32, c: [u8; 3]) {
        for y in y0.min(y1)..y0.max(y1) {
            for x in x0.min(x1)..x0.max(x1) {
                self.set(x, y, c);
            }
        }
    }
    fn png(&self) -> Vec<u8> {
        encode_rgb(self.w as u32, self.h as u32, &self.px)
    }
    fn line(&mut self, x0: i32, y0: i32, x1: i32, y1: i32, c: [u8; 3], thick: i32) {
        let n = (x1 - x0).abs().max((y1 - y0).abs()).max(1);
        for k in 0..=n {
            let x = x0 + (x1 - x0) * k / n;
            let y = y0 + (y1 - y0) * k / n;
            for dx in 0..thick {
                for dy in 0..thick {
                    self.set(x + dx - thick / 2, y + dy - thick / 2, c);
                }
            }
        }
    }
    fn text(&mut self, x: i32, y: i32, s: &str, c: [u8; 3], scale: i32) {
        for (k, ch) in s.chars().enumerate() {
            let g = glyph(ch);
            for (row, bits) in g.iter().enumerate() {
                for col in 0..5 {
                    if bits & (0x10 >> col) != 0 {
                        for sx in 0..scale {
                            for sy in 0..scale {
                                self.set(
                                    x + (k as i32 * 6 + col) * scale + sx,
                                    y + row as i32 * scale + sy,
                                    c,
                                );
                            }
                        }
                    }
                }
            }
        }
    }
}

/// One group of the accuracy plot's visibility panel: a visible-fraction bin, its instance
/// count and each curve's share (0..1) of its instances under 2 cm ADD-S.
pub struct VisibilityGroup {
    pub bin: String,
    pub instances: usize,
    pub shares: Vec<f64>,
}

/// Width of the visibility panel beside the accuracy curves.
const PANEL: i32 = 420;

/// Accuracy (0..1) against threshold (metres) for each named curve; with `groups`, a panel on
/// the right with each curve's share under 2 cm ADD-S per visible-fraction bin.
pub fn accuracy_plot(
    path: &Path,
    title: &str,
    th: &[f64],
    curves: &[(String, Vec<f64>)],
    groups: &[VisibilityGroup],
) -> Result<(), InputError> {
    let mut c = Canvas::new(if groups.is_empty() { W } else { W + PANEL }, H);
    let (pw, ph) = (W - LEFT - RIGHT, H - TOP - BOTTOM);
    let xmax = th.last().copied().unwrap_or(0.1);
    let map = |x: f64, y: f64| {
        (
            LEFT + (x / xmax * f64::from(pw)) as i32,
            TOP + ph - (y * f64::from(ph)) as i32,
        )
    };
    let grey = [225, 225, 225];
    for k in 0..=10 {
        let (x, _) = map(xmax * f64::from(k) / 10.0, 0.0);
        c.line(x, TOP, x, TOP + ph, grey, 1);
        c.text(x - 6, TOP + ph + 8, &format!("{}", k), [0, 0, 0], 2);
        let (_, y) = map(0.0, f64::from(k) / 10.0);
        c.line(LEFT, y, LEFT + pw, y, grey, 1);
        c.text(LEFT - 44, y - 6, &format!("{:>3}", k * 10), [0, 0, 0], 2);
    }
    c.line(LEFT, TOP, LEFT, TOP + ph, [0, 0, 0], 2);
    c.line(LEFT, TOP + ph, LEFT + pw, TOP + ph, [0, 0, 0], 2);
    c.text(
        LEFT + pw / 2 - 150,
        H - 26,
        "average distance threshold (cm)",
        [0, 0, 0],
        2,
    );
    c.text(8, TOP - 30, "accuracy (%)", [0, 0, 0], 2);
    c.text(LEFT + 120, TOP - 30, title, [0, 0, 0], 2);
    for (k, (name, acc)) in curves.iter().enumerate() {
        let col = COLOURS[k % COLOURS.len()];
        for w in th.windows(2).zip(acc.windows(2)) {
            let ((t, a), _) = (w, ());
            let (x0, y0) = map(t[0], a[0]);
            let (x1, y1) = map(t[1], a[1]);
            c.line(x0, y0, x1, y1, col, 3);
        }
        let ly = TOP + ph - 30 - 22 * (curves.len() - 1 - k) as i32;
        c.line(LEFT + pw - 300, ly + 6, LEFT + pw - 270, ly + 6, col, 4);
        c.text(LEFT + pw - 262, ly, name, [0, 0, 0], 2);
    }
    if !groups.is_empty() {
        visibility_panel(&mut c, groups);
    }
    write_all_or_nothing(&[(path.to_path_buf(), c.png())])
}

/// The bars of [`VisibilityGroup`]s, right of the accuracy curves: 0-100 % up, one group per
/// bin, one bar per curve in the curves' colours.
fn visibility_panel(c: &mut Canvas, groups: &[VisibilityGroup]) {
    let (x0, ph) = (W + 50, H - TOP - BOTTOM);
    let pw = PANEL - 70;
    let y = |share: f64| TOP + ph - (share.clamp(0.0, 1.0) * f64::from(ph)) as i32;
    let grey = [225, 225, 225];
    for k in 0..=10 {
        let yk = y(f64::from(k) / 10.0);
        c.line(x0, yk, x0 + pw, yk, grey, 1);
        if k % 2 == 0 {
            c.text(x0 - 44, yk - 6, &format!("{:>3}", k * 10), [0, 0, 0], 2);
        }
    }
    c.line(x0, TOP, x0, TOP + ph, [0, 0, 0], 2);
    c.line(x0, TOP + ph, x0 + pw, TOP + ph, [0, 0, 0], 2);
    c.text(
        x0 - 40,
        TOP - 30,
        "< 2 cm ADD-S (%) by visible",
        [0, 0, 0],
        2,
    );
    let slot = pw / groups.len() as i32;
    for (g, grp) in groups.iter().enumerate() {
        let gx = x0 + g as i32 * slot;
        let bars = grp.shares.len().max(1) as i32;
        let bw = (slot - 16) / bars;
        for (k, &share) in grp.shares.iter().enumerate() {
            let bx = gx + 8 + k as i32 * bw;
            c.rect(
                bx,
                y(share),
                bx + bw - 2,
                TOP + ph,
                COLOURS[k % COLOURS.len()],
            );
        }
        // the bin's bounds and its instance count under the group
        let label = grp.bin.trim_start_matches("visible ").to_string();
        c.text(gx + 4, TOP + ph + 8, &label, [0, 0, 0], 1);
        c.text(
            gx + 4,
            TOP + ph + 20,
            &format!("n={}", grp.instances),
            [0, 0, 0],
            1,
        );
    }
}

/// One class of the latency plot.
pub struct LatencyBar {
    pub class: String,
    /// ms per iteration spent in each of [`PHASES`].
    pub phases_ms: [f64; 4],
    /// ms per detection of this design.
    pub detection_ms: f64,
    /// The paper's table 1, ms per detection: FPGA and Titan all-GPU.
    pub paper_ms: Option<(f64, f64)>,
}

/// The parts of an iteration in the latency plot.
pub const PHASES: [&str; 4] = ["render", "pass", "weighing, fixed", "sampling"];

/// The paper's figure 5 for this design (ms per iteration per class, stacked by phase) beside
/// table 1's per-detection bars (this design, the paper's FPGA and its Titan) for the classes
/// the paper measured.
pub fn latency_plot(path: &Path, title: &str, bars: &[LatencyBar]) -> Result<(), InputError> {
    let (w, h) = (1200, 620);
    let (top, bottom) = (60, 130);
    let ph = h - top - bottom;
    let mut c = Canvas::new(w, h);
    let black = [0, 0, 0];
    let grey = [225, 225, 225];
    c.text(20, 12, title, black, 2);
    // a panel: axes, a "nice" scale and its grid; returns the pixels per ms
    let panel = |c: &mut Canvas, x0: i32, x1: i32, max: f64, label: &str| -> f64 {
        let step = nice_step(max / 5.0);
        let top_ms = (max / step).ceil().max(1.0) * step;
        let scale = f64::from(ph) / top_ms;
        let mut k = 0.0;
        while k <= top_ms + 1e-9 {
            let y = top + ph - (k * scale) as i32;
            c.line(x0, y, x1, y, grey, 1);
            // as many decimals as the step needs (0.05 -> 2)
            let decimals = (-step.log10().floor()).max(0.0) as usize;
            let text = format!("{k:.decimals$}");
            c.text(x0 - 8 - 12 * text.len() as i32, y - 6, &text, black, 2);
            k += step;
        }
        c.line(x0, top, x0, top + ph, black, 2);
        c.line(x0, top + ph, x1, top + ph, black, 2);
        c.text(x0, top - 22, label, black, 2);
        scale
    };
    // left: ms per iteration, stacked by phase
    let (lx0, lx1) = (80, 760);
    let max_it = bars
        .iter()
        .map(|b| b.phases_ms.iter().sum::<f64>())
        .fold(0.0, f64::max);
    let scale = panel(&mut c, lx0, lx1, max_it.max(1e-3), "ms per iteration");
    let slot = (lx1 - lx0) / bars.len().max(1) as i32;
    for (k, b) in bars.iter().enumerate() {
        let x = lx0 + slot * k as i32 + slot / 6;
        let mut y = top + ph;
        for (p, &ms) in b.phases_ms.iter().enumerate() {
            let dy = (ms.max(0.0) * scale).round() as i32;
            c.rect(x, y - dy, x + slot * 2 / 3, y, COLOURS[p]);
            y -= dy;
        }
        class_label(&mut c, &b.class, lx0 + slot * k as i32, slot, top + ph + 8);
    }
    let mut x = lx0;
    for (p, name) in PHASES.iter().enumerate() {
        c.rect(x, h - 22, x + 20, h - 8, COLOURS[p]);
        c.text(x + 26, h - 22, name, black, 2);
        x += 26 + 12 * name.len() as i32 + 30;
    }
    // right: ms per detection against the paper's table 1
    let (rx0, rx1) = (880, 1180);
    let table: Vec<&LatencyBar> = bars.iter().filter(|b| b.paper_ms.is_some()).collect();
    let max_det = table
        .iter()
        .map(|b| {
            let (f, t) = b.paper_ms.unwrap_or_default();
            b.detection_ms.max(f).max(t)
        })
        .fold(0.0, f64::max);
    let scale = panel(&mut c, rx0, rx1, max_det.max(1e-3), "ms per detection");
    let slot = (rx1 - rx0) / table.len().max(1) as i32;
    let series = [[23, 190, 207], [127, 127, 127], [188, 189, 34]];
    for (k, b) in table.iter().enumerate() {
        let (f, t) = b.paper_ms.unwrap_or_default();
        for (s, ms) in [b.detection_ms, f, t].into_iter().enumerate() {
            let x = rx0 + slot * k as i32 + 4 + (slot - 8) / 3 * s as i32;
            let dy = (ms * scale).round() as i32;
            c.rect(
                x,
                top + ph - dy,
                x + (slot - 8) / 3 - 1,
                top + ph,
                series[s],
            );
        }
        class_label(&mut c, &b.class, rx0 + slot * k as i32, slot, top + ph + 8);
    }
    for (s, name) in ["this design", "paper fpga", "paper titan"]
        .iter()
        .enumerate()
    {
        let y = h - 70 + 22 * s as i32;
        c.rect(rx0, y, rx0 + 20, y + 14, series[s]);
        c.text(rx0 + 26, y, name, black, 2);
    }
    write_all_or_nothing(&[(path.to_path_buf(), c.png())])
}

/// A class name without its number, one word per line, centred under its slot: at twice the
/// glyph size where the longest word fits the slot, else at the glyph size.
fn class_label(c: &mut Canvas, class: &str, x0: i32, slot: i32, y0: i32) {
    let name = class.split_once('_').map_or(class, |(_, n)| n);
    let words: Vec<&str> = name.split('_').collect();
    let longest = words.iter().map(|w| w.len() as i32).max().unwrap_or(0);
    let scale = if 12 * longest + 4 <= slot { 2 } else { 1 };
    for (i, w) in words.iter().enumerate() {
        let width = 6 * scale * w.len() as i32;
        c.text(
            x0 + (slot - width) / 2,
            y0 + (9 * scale + 2) * i as i32,
            w,
            [0, 0, 0],
            scale,
        );
    }
}

/// 1, 2 or 5 times a power of ten, at least `x`.
fn nice_step(x: f64) -> f64 {
    let p = 10f64.powf(x.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * p)
        .find(|&s| s >= x)
        .unwrap_or(10.0 * p)
}

/// 5 x 7 glyphs, one byte per row, bit 4 the leftmost column. Upper case draws as lower case;
/// unknown characters draw as a box.
fn glyph(ch: char) -> [u8; 7] {
    match ch.to_ascii_lowercase() {
        ' ' => [0; 7],
        '0' => [0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E],
        '1' => [0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E],
        '2' => [0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F],
        '3' => [0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E],
        '4' => [0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02],
        '5' => [0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E],
        '6' => [0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E],
        '7' => [0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08],
        '8' => [0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E],
        '9' => [0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C],
        'a' => [0x00, 0x00, 0x0E, 0x01, 0x0F, 0x11, 0x0F],
        'b' => [0x10, 0x10, 0x16, 0x19, 0x11, 0x11, 0x1E],
        'c' => [0x00, 0x00, 0x0E, 0x10, 0x10, 0x11, 0x0E],
        'd' => [0x01, 0x01, 0x0D, 0x13, 0x11, 0x11, 0x0F],
        'e' => [0x00, 0x00, 0x0E, 0x11, 0x1F, 0x10, 0x0E],
        'f' => [0x06, 0x09, 0x08, 0x1C, 0x08, 0x08, 0x08],
        'g' => [0x00, 0x0F, 0x11, 0x11, 0x0F, 0x01, 0x0E],
        'h' => [0x10, 0x10, 0x16, 0x19, 0x11, 0x11, 0x11],
        'i' => [0x04, 0x00, 0x0C, 0x04, 0x04, 0x04, 0x0E],
        'j' => [0x02, 0x00, 0x06, 0x02, 0x02, 0x12, 0x0C],
        'k' => [0x10, 0x10, 0x12, 0x14, 0x18, 0x14, 0x12],
        'l' => [0x0C, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E],
        'm' => [0x00, 0x00, 0x1A, 0x15, 0x15, 0x11, 0x11],
        'n' => [0x00, 0x00, 0x16, 0x19, 0x11, 0x11, 0x11],
        'o' => [0x00, 0x00, 0x0E, 0x11, 0x11, 0x11, 0x0E],
        'p' => [0x00, 0x00, 0x1E, 0x11, 0x1E, 0x10, 0x10],
        'q' => [0x00, 0x00, 0x0D, 0x13, 0x0F, 0x01, 0x01],
        'r' => [0x00, 0x00, 0x16, 0x19, 0x10, 0x10, 0x10],
        's' => [0x00, 0x00, 0x0E, 0x10, 0x0E, 0x01, 0x1E],
        't' => [0x08, 0x08, 0x1C, 0x08, 0x08, 0x09, 0x06],
        'u' => [0x00, 0x00, 0x11, 0x11, 0x11, 0x13, 0x0D],
        'v' => [0x00, 0x00, 0x11, 0x11, 0x11, 0x0A, 0x04],
        'w' => [0x00, 0x00, 0x11, 0x11, 0x15, 0x15, 0x0A],
        'x' => [0x00, 0x00, 0x11, 0x0A, 0x04, 0x0A, 0x11],
        'y' => [0x00, 0x00, 0x11, 0x11, 0x0F, 0x01, 0x0E],
        'z' => [0x00, 0x00, 0x1F, 0x02, 0x04, 0x08, 0x1F],
        '.' => [0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C],
        ',' => [0x00, 0x00, 0x00, 0x00, 0x0C, 0x04, 0x08],
        ':' => [0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x0C, 0x00],
        '-' => [0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00],
        '_' => [0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x1F],
        '/' => [0x00, 0x01, 0x02, 0x04, 0x08, 0x10, 0x00],
        '%' => [0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03],
        '(' => [0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02],
        ')' => [0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08],
        '=' => [0x00, 0x00, 0x1F, 0x00, 0x1F, 0x00, 0x00],
        '+' => [0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00],
        '<' => [0x02, 0x04, 0x08, 0x10, 0x08, 0x04, 0x02],
        '>' => [0x08, 0x04, 0x02, 0x01, 0x02, 0x04, 0x08],
        _ => [0x1F, 0x11, 0x11, 0x11, 0x11, 0x11, 0x1F],
    }
}
