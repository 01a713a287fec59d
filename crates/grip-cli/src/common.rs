//! Options shared by several commands and their parsing into model types.

use clap::Args;
use grip_model::{Camera, Cull, InputError, Mesh, MeshCapacity, MeshUnits};
use std::path::{Path, PathBuf};

/// The mesh and how to read it.
#[derive(Args, Clone, Debug)]
pub struct MeshOpts {
    /// Wavefront OBJ mesh (polygons are triangulated).
    #[arg(long, value_name = "OBJ")]
    pub mesh: PathBuf,
    /// Units of the OBJ's numbers: m or mm.
    #[arg(long, value_name = "UNITS", default_value = "m")]
    pub mesh_units: String,
    /// Triangle capacity of the raster core's triangle memory.
    #[arg(long, value_name = "N", default_value_t = grip_model::mesh::DEFAULT_MAX_TRIANGLES)]
    pub max_triangles: usize,
    /// Vertex capacity of the raster core's vertex memory.
    #[arg(long, value_name = "N", default_value_t = grip_model::mesh::DEFAULT_MAX_VERTICES)]
    pub max_vertices: usize,
}

impl MeshOpts {
    pub fn load(&self) -> Result<Mesh, InputError> {
        let units = MeshUnits::parse(&self.mesh_units)?;
        let mesh = Mesh::load_obj(&self.mesh, units)?;
        mesh.quantize(&self.capacity())
            .map_err(|e| InputError::new(format!("mesh '{}': {e}", self.mesh.display())))?;
        Ok(mesh)
    }
    pub fn capacity(&self) -> MeshCapacity {
        MeshCapacity {
            max_triangles: self.max_triangles,
            max_vertices: self.max_vertices,
        }
    }
}

/// Camera and frame options.
#[derive(Args, Clone, Debug)]
pub struct ViewOpts {
    /// Pinhole intrinsics fx,fy,cx,cy of the full image (optionally ,width,height; default 640x480).
    #[arg(long, value_name = "C", default_value = "525,525,319.5,239.5")]
    pub camera: String,
    /// Side of the square frame the raster core renders, pixels.
    #[arg(long, value_name = "N", default_value_t = 200)]
    pub size: u32,
    /// Which faces to draw: back (cull back faces) or none (draw both).
    #[arg(long, value_name = "MODE", default_value = "back")]
    pub cull: String,
}

impl ViewOpts {
    pub fn camera(&self) -> Result<Camera, InputError> {
        Camera::parse(&self.camera)
    }
    pub fn cull(&self) -> Result<Cull, InputError> {
        Cull::parse(&self.cull)
    }
}

/// The two engines of the model.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Engine {
    Fixed,
    Float,
}

impl Engine {
    pub fn parse(s: &str) -> Result<Engine, InputError> {
        match s {
            "fixed" => Ok(Engine::Fixed),
            "float" => Ok(Engine::Float),
            _ => Err(InputError::new(format!(
                "--engine '{s}': expected 'fixed' or 'float'"
            ))),
        }
    }
}

/// Print a line on stdout; a closed pipe (`grip ... | head`) is not an error.
pub fn say(line: &str) {
    use std::io::Write;
    let _ = writeln!(std::io::stdout(), "{line}");
}

/// A progress bar on stderr (hidden when stderr is not a terminal).
pub fn progress(len: u64, what: &str) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(len);
    bar.set_style(
        indicatif::ProgressStyle::with_template(&format!(
            "{{bar:40}} {{pos}}/{{len}} {what} ({{eta}} left)"
        ))
        .expect("valid template"),
    );
    bar
}

/// The folder an output path of option `flag` goes into (`.` for a bare name), which must
/// exist: checked before any long work, so that it never fails at the end.
pub fn existing_parent<'p>(flag: &str, path: &'p Path) -> Result<&'p Path, InputError> {
    let parent = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    if !parent.is_dir() {
        return Err(InputError::new(format!(
            "{flag} '{}': folder '{}' does not exist",
            path.display(),
            parent.display()
        )));
    }
    Ok(parent)
}

/// A spinner with the elapsed time, for a long run whose length is not known.
pub fn spinner(what: &str) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new_spinner();
    bar.set_style(
        indicatif::ProgressStyle::with_template(&format!("{{spinner}} {what} ({{elapsed}})"))
            .expect("valid template"),
    );
    bar.enable_steady_tick(std::time::Duration::from_millis(500));
    bar
}

/// The accelerator a simulating command builds: `--cores` cores for frames up to `--size`, the
/// default mesh capacity.
pub fn simulated_accelerator(
    cores: usize,
    size: u32,
) -> Result<grip_hw::accelerator::top::AcceleratorConfig, InputError> {
    let hw = grip_hw::accelerator::top::AcceleratorConfig {
        cores,
        max_size: size as usize,
        ..Default::default()
    };
    hw.validate()
        .map_err(|e| InputError::new(format!("--cores {cores} / --size {size}: {e}")))?;
    Ok(hw)
}

/// `--samples` as the accelerator's sampling blocks hold it.
pub fn check_accelerator_samples(m: usize) -> Result<(), InputError> {
    use grip_hw::accelerator::top::MAX_SAMPLES;
    if m == 0 || m > MAX_SAMPLES {
        return Err(InputError::new(format!(
            "--samples {m}: the accelerator runs 1..={MAX_SAMPLES}"
        )));
    }
    Ok(())
}
