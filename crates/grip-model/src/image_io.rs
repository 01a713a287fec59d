//! PNG images in the project's conventions (16-bit mm depth, 8-bit 0/255 edges, RGB pictures) and
//! all-or-nothing output: every file of a command is encoded in memory first, then written beside
//! its destination and renamed into place.

use crate::error::InputError;
use std::path::{Path, PathBuf};

fn encode(w: u32, h: u32, color: png::ColorType, depth: png::BitDepth, data: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, w, h);
        enc.set_color(color);
        enc.set_depth(depth);
        let mut wr = enc.write_header().expect("in-memory PNG header");
        wr.write_image_data(data).expect("in-memory PNG data");
    }
    out
}

/// 16-bit grayscale PNG bytes of a depth image (mm, 0 = no data).
pub fn encode_depth(w: u32, h: u32, depth: &[u16]) -> Vec<u8> {
    assert_eq!(depth.len(), (w * h) as usize);
    let bytes: Vec<u8> = depth.iter().flat_map(|d| d.to_be_bytes()).collect();
    encode(
        w,
        h,
        png::ColorType::Grayscale,
        png::BitDepth::Sixteen,
        &bytes,
    )
}

/// 8-bit grayscale PNG bytes of an edge map (255 = edge).
pub fn encode_edges(w: u32, h: u32, edges: &[bool]) -> Vec<u8> {
    assert_eq!(edges.len(), (w * h) as usize);
    let bytes: Vec<u8> = edges.iter().map(|&e| if e { 255 } else { 0 }).collect();
    encode(
        w,
        h,
        png::ColorType::Grayscale,
        png::BitDepth::Eight,
        &bytes,
    )
}

/// 8-bit RGB PNG bytes.
pub fn encode_rgb(w: u32, h: u32, rgb: &[[u8; 3]]) -> Vec<u8> {
    assert_eq!(rgb.len(), (w * h) as usize);
    let bytes: Vec<u8> = rgb.iter().flatten().copied().collect();
    encode(w, h, png::ColorType::Rgb, png::BitDepth::Eight, &bytes)
}

/// Read a 16-bit grayscale depth PNG: (width, height, mm).
pub fn read_depth_png(path: &Path) -> Result<(u32, u32, Vec<u16>), InputError> {
    let name = path.display();
    let bad = |why: String| InputError::new(format!("depth image '{name}': {why}"));
    let file = std::fs::File::open(path).map_err(|e| bad(format!("cannot open: {e}")))?;
    let dec = png::Decoder::new(std::io::BufReader::new(file));
    let mut reader = dec
        .read_info()
        .map_err(|e| bad(format!("not a PNG: {e}")))?;
    let info = reader.info();
    if info.color_type != png::ColorType::Grayscale || info.bit_depth != png::BitDepth::Sixteen {
        return Err(bad(format!(
            "expected 16-bit grayscale (mm), found {:?} {:?}",
            info.color_type, info.bit_depth
        )));
    }
    let (w, h) = (info.width, info.height);
    let mut buf = vec![0; reader.output_buffer_size()];
    let frame = reader
        .next_frame(&mut buf)
        .map_err(|e| bad(format!("corrupt PNG data: {e}")))?;
    let data = buf[..frame.buffer_size()]
        .chunks_exact(2)
        .map(|b| u16::from_be_bytes([b[0], b[1]]))
        .collect();
    Ok((w, h, data))
}

/// Write every (path, bytes) pair or none: all temporaries are written first, then renamed.
pub fn write_all_or_nothing(files: &[(PathBuf, Vec<u8>)]) -> Result<(), InputError> {
    let mut temps: Vec<PathBuf> = Vec::new();
    let cleanup = |temps: &[PathBuf]| {
        for t in temps {
            let _ = std::fs::remove_file(t);
        }
    };
    for (path, bytes) in files {
        let tmp = temp_beside(path);
        if let Err(e) = std::fs::write(&tmp, bytes) {
            cleanup(&temps);
            let _ = std::fs::remove_file(&tmp);
            return Err(InputError::new(format!(
                "output '{}': cannot write: {e}",
                path.display()
            )));
        }
        temps.push(tmp);
    }
    for (k, (path, _)) in files.iter().enumerate() {
        if let Err(e) = std::fs::rename(&temps[k], path) {
            cleanup(&temps[k..]);
            return Err(InputError::new(format!(
                "output '{}': cannot write: {e}",
                path.display()
            )));
        }
    }
    Ok(())
}

fn temp_beside(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    path.with_file_name(format!(".{name}.tmp-{}", std::process::id()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn depth_png_round_trip_and_wrong_format() {
        let dir = std::env::temp_dir().join(format!("grip-io-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let d: Vec<u16> = (0..12).map(|k| k * 5000).collect();
        let p = dir.join("d.png");
        write_all_or_nothing(&[(p.clone(), encode_depth(4, 3, &d))]).unwrap();
        assert_eq!(read_depth_png(&p).unwrap(), (4, 3, d));
        let e = dir.join("e.png");
        write_all_or_nothing(&[(e.clone(), encode_edges(2, 1, &[true, false]))]).unwrap();
        let err = read_depth_png(&e).unwrap_err().to_string();
        assert!(err.contains("e.png") && err.contains("16-bit"), "{err}");
        // a failing second file leaves neither
        let bad = dir.join("no-such-dir").join("x.png");
        let ok = dir.join("ok.png");
        assert!(write_all_or_nothing(&[(ok.clone(), vec![1]), (bad, vec![2])]).is_err());
        assert!(!ok.exists());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
