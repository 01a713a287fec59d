//! The host driver's simulation backend: grip-host's [`Bus`] over the emitted RTL, so that the
//! driver that runs on the board runs in `cargo test` and under `grip estimate --engine rtl`.
//! The block-design wrapper (`grip_accelerator_bd`, what `grip build` ships) runs in Verilator
//! or Icarus under `tb_host.v`, which takes one command at a time on its standard input: every
//! register access is an AXI4-Lite transaction on its `s_axil`, every load word a transfer on
//! its `s_axis` (the DMA modelled as a stream source; the trace port's sink always takes).
//! Time is the clocks simulated, at the accelerator's clock.

use super::top::AcceleratorConfig;
use crate::flow::vivado::CLOCK_HZ;
use crate::verify::bench::Bench;
use crate::verify::Sim;
use grip_host::{Bus, BusError, Word};
use std::io::{BufRead, BufReader, BufWriter, Write};
use std::path::Path;
use std::process::{Child, ChildStdin, ChildStdout};

/// Clocks per microsecond of the accelerator's clock.
const CLOCKS_PER_US: u64 = CLOCK_HZ / 1_000_000;

/// The bench of the build `hw` (no vectors: its program comes on standard input).
pub fn bench(hw: &AcceleratorConfig) -> Bench {
    let rtl: String = crate::flow::rtl::files(hw)
        .into_iter()
        .map(|(_, text)| text)
        .collect();
    Bench {
        top: crate::flow::rtl::WRAPPER,
        rtl,
        tb_name: "tb_host",
        tb_text: include_str!("tb_host.v"),
        vectors: String::new(),
        params: crate::axi::bench_params(),
        args: Vec::new(),
        defines: Vec::new(),
        cases: 0,
        probe: None,
    }
}

/// The accelerator `hw` in a simulator, behind the [`Bus`] trait.
pub struct RtlBus {
    child: Child,
    input: BufWriter<ChildStdin>,
    output: BufReader<ChildStdout>,
    /// Rising clock edges so far.
    clocks: u64,
}

impl RtlBus {
    /// Build (Verilator: from the shared cache) and start the bench of `hw` in `work`.
    pub fn start(hw: &AcceleratorConfig, sim: Sim, work: &Path) -> Result<RtlBus, String> {
        let mut child = crate::verify::bench::spawn(&bench(hw), sim, work)?;
        let input = BufWriter::new(child.stdin.take().ok_or("the bench has no stdin")?);
        let output = BufReader::new(child.stdout.take().ok_or("the bench has no stdout")?);
        Ok(RtlBus {
            child,
            input,
            output,
            clocks: 0,
        })
    }

    /// Clocks simulated so far.
    pub fn clocks(&self) -> u64 {
        self.clocks
    }

    /// One command and its answer: (value, resp).
    fn command(&mut self, op: u32, arg: u64, data: &Word) -> Result<(u32, u32), BusError> {
        let lost = |e: std::io::Error| BusError::Backend(format!("the simulation is gone: {e}"));
        let mut line = format!("{op:x} {arg:x} ");
        for l in data.iter().rev() {
            line += &format!("{l:08x}");
        }
        line.push('\n');
        self.input.write_all(line.as_bytes()).map_err(lost)?;
        self.input.flush().map_err(lost)?;
        let mut answer = String::new();
        if self.output.read_line(&mut answer).map_err(lost)? == 0 {
            return Err(BusError::Backend(
                "the simulation ended before it answered".into(),
            ));
        }
        let bad = || BusError::Backend(format!("the bench answered {:?}", answer.trim()));
        if answer.trim() == "hang" {
            return Err(BusError::Backend(format!(
                "an AXI4-Lite handshake of command {op} at {arg:#x} never came"
            )));
        }
        let mut f = answer
            .trim()
            .strip_prefix("= ")
            .ok_or_else(bad)?
            .split_whitespace()
            .map(|x| u64::from_str_radix(x, 16));
        let (Some(Ok(value)), Some(Ok(resp)), Some(Ok(clocks))) = (f.next(), f.next(), f.next())
        else {
            return Err(bad());
        };
        self.clocks = clocks;
        Ok((value as u32, resp as u32))
    }
}

impl Drop for RtlBus {
    fn drop(&mut self) {
        // the end command; a bench that does not stop on it is stopped
        let _ = self.input.write_all(b"0 0 0\n");
        let _ = self.input.flush();
        for _ in 0..200 {
            if let Ok(Some(_)) = self.child.try_wait() {
                return;
            }
            std::thread::sleep(std::time::Duration::from_millis(5));
        }
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

impl Bus for RtlBus {
    fn read(&mut self, offset: u32) -> Result<u32, BusError> {
        let (value, resp) = self.command(2, u64::from(offset), &[0; 8])?;
        if resp != 0 {
            return Err(BusError::Response {
                offset,
                write: false,
                resp,
            });
        }
        Ok(value)
    }

    fn write(&mut self, offset: u32, value: u32) -> Result<(), BusError> {
        let (_, resp) = self.command(1, u64::from(offset), &[value, 0, 0, 0, 0, 0, 0, 0])?;
        if resp != 0 {
            return Err(BusError::Response {
                offset,
                write: true,
                resp,
            });
        }
        Ok(())
    }

    fn send(&mut self, words: &[Word], timeout_us: u64) -> Result<(), BusError> {
        let start = self.clocks;
        let limit = timeout_us.saturating_mul(CLOCKS_PER_US);
        for (k, w) in words.iter().enumerate() {
            let left = limit.saturating_sub(self.clocks - start);
            let (taken, _) = self.command(3, left, w)?;
            if taken == 0 {
                return Err(BusError::Stalled {
                    sent: Some(k),
                    words: words.len(),
                    waited_us: (self.clocks - start) / CLOCKS_PER_US,
                });
            }
        }
        Ok(())
    }

    fn pause(&mut self, us: u64) -> Result<(), BusError> {
        self.command(4, us.saturating_mul(CLOCKS_PER_US), &[0; 8])
            .map(|_| ())
    }

    fn micros(&mut self) -> u64 {
        self.clocks / CLOCKS_PER_US
    }
}
