//! A small PNG line plot (accuracy against threshold), drawn directly into an RGB buffer with a
//! built-in 5 x 7 pixel font, so no font files or system libraries are needed.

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
    px: Vec<[u8; 3]>,
}

impl Canvas {
    fn set(&mut self, x: i32, y: i32, c: [u8; 3]) {
        if (0..W).contains(&x) && (0..H).contains(&y) {
            self.px[(y * W + x) as usize] = c;
        }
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

/// Accuracy (0..1) against threshold (metres) for each named curve.
pub fn accuracy_plot(
    path: &Path,
    title: &str,
    th: &[f64],
    curves: &[(String, Vec<f64>)],
) -> Result<(), InputError> {
    let mut c = Canvas {
        px: vec![[255, 255, 255]; (W * H) as usize],
    };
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
    write_all_or_nothing(&[(path.to_path_buf(), encode_rgb(W as u32, H as u32, &c.px))])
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
        _ => [0x1F, 0x11, 0x11, 0x11, 0x11, 0x11, 0x1F],
    }
}
