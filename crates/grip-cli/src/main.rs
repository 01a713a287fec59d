//! `grip`: render, compare, estimate, co-simulate and build the GRIP accelerator.

mod cmd_build;
mod cmd_compare;
mod cmd_cosim;
mod cmd_estimate;
mod cmd_eval;
mod cmd_formal;
mod cmd_gallery;
mod cmd_models;
mod cmd_render;
mod cmd_report;
mod cmd_scene;
mod cmd_timing;
mod common;
mod plot;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// The GRIP generative-stage accelerator toolkit.
#[derive(Parser)]
#[command(name = "grip", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Render the depth and edge map the raster core produces for one pose.
    Render(cmd_render::RenderArgs),
    /// Compare the fixed-point engine with the exact float renderer on random poses.
    Compare(cmd_compare::CompareArgs),
    /// Stage 2 on every detection of one object in a BOP scene (BOP results CSV).
    Estimate(cmd_estimate::EstimateArgs),
    /// Write a synthetic BOP scene with noisy depth, ground truth and detections.
    Scene(cmd_scene::SceneArgs),
    /// ADD(-S) accuracy of results against a scene's ground truth, with a plot.
    Eval(cmd_eval::EvalArgs),
    /// Emit the accelerator's Verilog, the Vivado flow for the ZCU102 and resource reports.
    Build(cmd_build::BuildArgs),
    /// A static timing estimate of an emitted design at the accelerator's clock.
    Timing(cmd_timing::TimingArgs),
    /// Check the host interface's AXI protocol properties and the controller formally (Yosys,
    /// yosys-smtbmc, z3).
    Formal(cmd_formal::FormalArgs),
    /// The accelerator's latency per detection from RTL simulation, next to the paper's tables.
    Report(cmd_report::ReportArgs),
    /// Run a block's emitted Verilog (or rust-hdl circuit) against the model, bit for bit.
    Cosim(cmd_cosim::CosimArgs),
    /// Write the 15 YCB object meshes of the paper's figure 4 as OBJ files.
    Models(cmd_models::ModelsArgs),
    /// Render the 15 models with coverage and contour overlaid (the paper's figure 4).
    Gallery(cmd_gallery::GalleryArgs),
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(
                e.kind(),
                ErrorKind::DisplayHelp
                    | ErrorKind::DisplayVersion
                    | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
            ) {
                let _ = e.print();
                return if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
                    ExitCode::from(2)
                } else {
                    ExitCode::SUCCESS
                };
            }
            // one line: clap's first paragraph names the bad argument
            let text = e.render().to_string();
            let para: Vec<&str> = text
                .lines()
                .take_while(|l| !l.trim().is_empty())
                .map(str::trim)
                .collect();
            eprintln!("{} (see 'grip --help')", para.join(" "));
            return ExitCode::from(2);
        }
    };
    let result = match cli.command {
        Command::Render(a) => cmd_render::run(a),
        Command::Compare(a) => cmd_compare::run(a),
        Command::Models(a) => cmd_models::run(a),
        Command::Estimate(a) => cmd_estimate::run(a),
        Command::Scene(a) => cmd_scene::run(a),
        Command::Eval(a) => cmd_eval::run(a),
        Command::Gallery(a) => cmd_gallery::run(a),
        Command::Cosim(a) => cmd_cosim::run(a),
        Command::Build(a) => cmd_build::run(a),
        Command::Timing(a) => cmd_timing::run(a),
        Command::Formal(a) => cmd_formal::run(a),
        Command::Report(a) => cmd_report::run(a),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(1)
        }
    }
}
