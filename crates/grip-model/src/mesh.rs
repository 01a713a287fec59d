//! Object meshes: Wavefront OBJ loading (tobj, polygons fan-triangulated), validation against the
//! hardware's formats and capacity, and OBJ writing for the model generator.

use crate::error::InputError;
use crate::fixed::metres_to_length_bits;
use std::io::BufRead;
use std::path::Path;

/// Default triangle capacity of the raster core's triangle memory.
pub const DEFAULT_MAX_TRIANGLES: usize = 4096;
/// Default vertex capacity of the raster core's vertex memory.
pub const DEFAULT_MAX_VERTICES: usize = 4096;
/// Largest |coordinate| of a model vertex, metres (the 20-bit signed vertex word at 1/256 mm).
pub const MAX_VERTEX_COORD_M: f64 = 2.0;

/// Units of the numbers in an OBJ file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum MeshUnits {
    #[default]
    Metres,
    Millimetres,
}

impl MeshUnits {
    pub fn parse(s: &str) -> Result<MeshUnits, InputError> {
        match s {
            "m" => Ok(MeshUnits::Metres),
            "mm" => Ok(MeshUnits::Millimetres),
            _ => Err(InputError::new(format!(
                "--mesh-units '{s}': expected 'm' or 'mm'"
            ))),
        }
    }
    fn to_metres(self) -> f64 {
        match self {
            MeshUnits::Metres => 1.0,
            MeshUnits::Millimetres => 1e-3,
        }
    }
}

/// A triangle mesh in metres.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    pub vertices: Vec<[f64; 3]>,
    pub triangles: Vec<[u32; 3]>,
}

/// Capacity of the raster core's mesh memories.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MeshCapacity {
    pub max_triangles: usize,
    pub max_vertices: usize,
}

impl Default for MeshCapacity {
    fn default() -> Self {
        MeshCapacity {
            max_triangles: DEFAULT_MAX_TRIANGLES,
            max_vertices: DEFAULT_MAX_VERTICES,
        }
    }
}

/// A mesh in the hardware's vertex format ([`crate::fixed::Length`] bits) with triangle indices.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MeshQ {
    pub vertices: Vec<[i32; 3]>,
    pub triangles: Vec<[u32; 3]>,
}

impl Mesh {
    /// Load an OBJ file. Every object and group in it becomes part of one mesh.
    pub fn load_obj(path: &Path, units: MeshUnits) -> Result<Mesh, InputError> {
        let name = path.display().to_string();
        let file = std::fs::File::open(path)
            .map_err(|e| InputError::new(format!("mesh '{name}': cannot open: {e}")))?;
        let mut reader = std::io::BufReader::new(file);
        Mesh::load_obj_reader(&mut reader, &name, units)
    }

    /// Load OBJ text from a reader; `name` names the input in errors.
    pub fn load_obj_reader(
        reader: &mut dyn BufRead,
        name: &str,
        units: MeshUnits,
    ) -> Result<Mesh, InputError> {
        let bad = |why: String| InputError::new(format!("mesh '{name}': {why}"));
        let opts = tobj::LoadOptions {
            triangulate: true,
            single_index: false,
            ignore_points: true,
            ignore_lines: true,
        };
        // tobj is not ours: a panic inside it must still become an error naming the file.
        let loaded = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            tobj::load_obj_buf(&mut &mut *reader, &opts, |_| {
                Err(tobj::LoadError::OpenFileFailed)
            })
        }))
        .map_err(|_| bad("the OBJ parser failed on this file".into()))?;
        let (models, _materials) = loaded.map_err(|e| bad(format!("not a valid OBJ file: {e}")))?;
        let scale = units.to_metres();
        let mut mesh = Mesh::default();
        for m in &models {
            let base = mesh.vertices.len() as u64;
            let pos = &m.mesh.positions;
            for (k, p) in pos.chunks_exact(3).enumerate() {
                let v = [p[0] * scale, p[1] * scale, p[2] * scale];
                if v.iter().any(|c| !c.is_finite()) {
                    return Err(bad(format!(
                        "vertex {} of object '{}' is not finite: {:?}",
                        k + 1,
                        m.name,
                        [p[0], p[1], p[2]]
                    )));
                }
                mesh.vertices.push(v);
            }
            let nv = (pos.len() / 3) as u64;
            for t in m.mesh.indices.chunks_exact(3) {
                if t.iter().any(|&i| u64::from(i) >= nv) {
                    return Err(bad(format!(
                        "a face of object '{}' refers to a vertex that does not exist",
                        m.name
                    )));
                }
                let idx = |i: u32| -> Result<u32, InputError> {
                    u32::try_from(base + u64::from(i)).map_err(|_| bad("too many vertices".into()))
                };
                mesh.triangles.push([idx(t[0])?, idx(t[1])?, idx(t[2])?]);
            }
        }
        if mesh.triangles.is_empty() {
            return Err(bad("no triangles (empty mesh or no faces)".into()));
        }
        mesh.validate().map_err(bad)?;
        Ok(mesh)
    }

    /// Checks every consumer relies on: finite coordinates in range, valid indices, at least one face.
    pub fn validate(&self) -> Result<(), String> {
        if self.triangles.is_empty() {
            return Err("no triangles".into());
        }
        for (k, v) in self.vertices.iter().enumerate() {
            if v.iter().any(|c| !c.is_finite()) {
                return Err(format!("vertex {} is not finite: {v:?}", k + 1));
            }
            if v.iter().any(|c| c.abs() > MAX_VERTEX_COORD_M) {
                return Err(format!(
                    "vertex {} = {v:?} m lies more than {MAX_VERTEX_COORD_M} m from the model origin (wrong --mesh-units?)",
                    k + 1
                ));
            }
        }
        let n = self.vertices.len();
        if let Some(t) = self
            .triangles
            .iter()
            .find(|t| t.iter().any(|&i| i as usize >= n))
        {
            return Err(format!(
                "triangle {t:?} refers to a missing vertex ({n} vertices)"
            ));
        }
        Ok(())
    }

    /// Quantise to the hardware's vertex format, checking the capacity of the mesh memories.
    pub fn quantize(&self, cap: &MeshCapacity) -> Result<MeshQ, String> {
        self.validate()?;
        if self.triangles.len() > cap.max_triangles {
            return Err(format!(
                "{} triangles exceed the configured capacity of {} (raise --max-triangles or simplify the mesh)",
                self.triangles.len(),
                cap.max_triangles
            ));
        }
        if self.vertices.len() > cap.max_vertices {
            return Err(format!(
                "{} vertices exceed the configured capacity of {}",
                self.vertices.len(),
                cap.max_vertices
            ));
        }
        let vertices = self
            .vertices
            .iter()
            .map(|v| v.map(|c| metres_to_length_bits(c).expect("validated range")))
            .collect();
        Ok(MeshQ {
            vertices,
            triangles: self.triangles.clone(),
        })
    }

    /// Axis-aligned bounds (min, max) in metres.
    pub fn bounds(&self) -> ([f64; 3], [f64; 3]) {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for v in &self.vertices {
            for k in 0..3 {
                lo[k] = lo[k].min(v[k]);
                hi[k] = hi[k].max(v[k]);
            }
        }
        (lo, hi)
    }

    /// Radius of the bounding sphere about the model origin, metres.
    pub fn radius(&self) -> f64 {
        self.vertices
            .iter()
            .map(|v| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt())
            .fold(0.0, f64::max)
    }

    /// Append another mesh (used by the model generator to build shapes from parts).
    pub fn append(&mut self, other: &Mesh) {
        let base = self.vertices.len() as u32;
        self.vertices.extend_from_slice(&other.vertices);
        self.triangles
            .extend(other.triangles.iter().map(|t| t.map(|i| i + base)));
    }

    /// Wavefront OBJ text, metres, 1-based indices, counter-clockwise faces seen from outside.
    pub fn to_obj_string(&self, header: &str) -> String {
        use std::fmt::Write;
        let mut s = String::new();
        for line in header.lines() {
            let _ = writeln!(s, "# {line}");
        }
        for v in &self.vertices {
            let _ = writeln!(s, "v {:.6} {:.6} {:.6}", v[0], v[1], v[2]);
        }
        for t in &self.triangles {
            let _ = writeln!(s, "f {} {} {}", t[0] + 1, t[1] + 1, t[2] + 1);
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn load(text: &str) -> Result<Mesh, InputError> {
        Mesh::load_obj_reader(&mut text.as_bytes(), "test.obj", MeshUnits::Metres)
    }

    #[test]
    fn loads_quads_groups_and_negative_indices() {
        let m = load(
            "o a\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\no b\nv 0 0 1\nv 1 0 1\nv 0 1 1\nf -3 -2 -1\n",
        )
        .unwrap();
        assert_eq!(m.vertices.len(), 7);
        assert_eq!(m.triangles.len(), 3);
        assert_eq!(m.triangles[2], [4, 5, 6]);
    }

    #[test]
    fn bad_meshes_give_errors_naming_the_file() {
        let cases = [
            "",
            "# nothing\n",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\n",
            "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n",
            "v 0 0 0\nv 1 0 0\nv inf 1 0\nf 1 2 3\n",
            "v 0 0 0\nv 1 0 0\nf 1 2 3\n",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n",
            "v 0 0 0\nv 1 0 0\nv 0 5 0\nf 1 2 3\n",
            "garbage \u{0} \u{7f} here\nf 1 2\n",
        ];
        for c in cases {
            match load(c) {
                Ok(m) => panic!("accepted {c:?}: {m:?}"),
                Err(e) => {
                    assert!(e.to_string().starts_with("mesh 'test.obj': "), "{e}");
                    assert!(!e.to_string().contains('\n'));
                }
            }
        }
    }

    #[test]
    fn millimetre_units_and_capacity() {
        let m = Mesh::load_obj_reader(
            &mut "v 0 0 0\nv 100 0 0\nv 0 100 0\nf 1 2 3\n".as_bytes(),
            "mm.obj",
            MeshUnits::Millimetres,
        )
        .unwrap();
        assert!((m.vertices[1][0] - 0.1).abs() < 1e-12);
        let q = m.quantize(&MeshCapacity::default()).unwrap();
        assert_eq!(q.vertices[1], [100 * 256, 0, 0]);
        let cap = MeshCapacity {
            max_triangles: 0,
            max_vertices: 10,
        };
        assert!(m.quantize(&cap).unwrap_err().contains("capacity"));
    }

    #[test]
    fn obj_round_trip() {
        let m = load("v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nf 1 2 3\n").unwrap();
        let text = m.to_obj_string("round trip");
        assert_eq!(load(&text).unwrap(), m);
    }
}
