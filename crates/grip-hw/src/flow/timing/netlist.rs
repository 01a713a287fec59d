//! The synthesised netlist as the timing estimate reads it: Yosys's JSON (`write_json` after
//! `synth_xilinx -family xcup -flatten`), one module of primitive cells whose pins connect net
//! bits.

use serde_json::Value;
use std::collections::BTreeMap;

/// A net bit: Yosys numbers every bit of every net; constants are not nets.
pub type Net = usize;

/// Direction of a cell pin or a module port.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dir {
    Input,
    Output,
}

/// One pin of a cell (or one port of the module), bit by bit; `None` is a constant bit.
#[derive(Clone, Debug)]
pub struct Pin {
    pub name: String,
    pub dir: Dir,
    pub bits: Vec<Option<Net>>,
}

/// One primitive instance.
#[derive(Clone, Debug)]
pub struct Cell {
    pub name: String,
    pub kind: String,
    /// Parameters as Yosys writes them (binary strings for numbers).
    pub params: BTreeMap<String, String>,
    pub pins: Vec<Pin>,
}

impl Cell {
    pub fn pin(&self, name: &str) -> Option<&Pin> {
        self.pins.iter().find(|p| p.name == name)
    }

    /// A numeric parameter (Yosys writes them as binary strings), 0 when absent.
    pub fn param(&self, name: &str) -> u64 {
        self.params
            .get(name)
            .and_then(|v| u64::from_str_radix(v.trim_start_matches('0'), 2).ok())
            .unwrap_or(0)
    }
}

/// The flattened top module.
#[derive(Clone, Debug)]
pub struct Netlist {
    pub top: String,
    pub ports: Vec<Pin>,
    pub cells: Vec<Cell>,
    /// A readable name per net bit (the shortest non-hidden net name, with the bit index).
    pub names: BTreeMap<Net, String>,
}

fn bits(v: &Value, what: &str) -> Result<Vec<Option<Net>>, String> {
    v.as_array()
        .ok_or_else(|| format!("{what}: bits are not a list"))?
        .iter()
        .map(|b| match b {
            Value::Number(n) => n
                .as_u64()
                .map(|n| Some(n as Net))
                .ok_or_else(|| format!("{what}: bad bit {n}")),
            Value::String(_) => Ok(None),
            other => Err(format!("{what}: bad bit {other}")),
        })
        .collect()
}

fn dir(v: &Value, what: &str) -> Result<Dir, String> {
    match v.as_str() {
        Some("input") => Ok(Dir::Input),
        Some("output") => Ok(Dir::Output),
        other => Err(format!(
            "{what}: direction {other:?} (inout is not supported)"
        )),
    }
}

impl Netlist {
    /// Reads module `top` of a Yosys JSON netlist.
    pub fn from_json(text: &str, top: &str) -> Result<Netlist, String> {
        let doc: Value =
            serde_json::from_str(text).map_err(|e| format!("not a Yosys JSON netlist: {e}"))?;
        let modules = doc
            .get("modules")
            .and_then(Value::as_object)
            .ok_or("not a Yosys JSON netlist: no \"modules\"")?;
        let m = modules.get(top).ok_or_else(|| {
            let names: Vec<&String> = modules.keys().collect();
            format!("no module {top} in the netlist (it has {names:?})")
        })?;
        let mut ports = Vec::new();
        if let Some(ps) = m.get("ports").and_then(Value::as_object) {
            for (name, p) in ps {
                let what = format!("port {name}");
                ports.push(Pin {
                    name: name.clone(),
                    dir: dir(&p["direction"], &what)?,
                    bits: bits(&p["bits"], &what)?,
                });
            }
        }
        let mut cells = Vec::new();
        if let Some(cs) = m.get("cells").and_then(Value::as_object) {
            for (name, c) in cs {
                let kind = c["type"]
                    .as_str()
                    .ok_or_else(|| format!("cell {name}: no type"))?
                    .to_string();
                let params = c
                    .get("parameters")
                    .and_then(Value::as_object)
                    .map(|ps| {
                        ps.iter()
                            .map(|(k, v)| (k.clone(), v.as_str().unwrap_or("").to_string()))
                            .collect()
                    })
                    .unwrap_or_default();
                let dirs = c.get("port_directions").and_then(Value::as_object);
                let mut pins = Vec::new();
                if let Some(conns) = c.get("connections").and_then(Value::as_object) {
                    for (pin, b) in conns {
                        let what = format!("cell {name} ({kind}) pin {pin}");
                        let d = dirs
                            .and_then(|d| d.get(pin))
                            .ok_or_else(|| format!("{what}: no direction"))?;
                        pins.push(Pin {
                            name: pin.clone(),
                            dir: dir(d, &what)?,
                            bits: bits(b, &what)?,
                        });
                    }
                }
                cells.push(Cell {
                    name: name.clone(),
                    kind,
                    params,
                    pins,
                });
            }
        }
        let mut names: BTreeMap<Net, String> = BTreeMap::new();
        if let Some(ns) = m.get("netnames").and_then(Value::as_object) {
            for (name, n) in ns {
                let hidden = n.get("hide_name").and_then(Value::as_u64) == Some(1);
                let Ok(bs) = bits(&n["bits"], name) else {
                    continue;
                };
                let wide = bs.len() > 1;
                for (k, b) in bs.into_iter().enumerate() {
                    let Some(b) = b else { continue };
                    let label = if wide {
                        format!("{name}[{k}]")
                    } else {
                        name.clone()
                    };
                    let better = match names.get(&b) {
                        None => true,
                        Some(old) => !hidden && (old.starts_with('$') || label.len() < old.len()),
                    };
                    if better && !(hidden && names.contains_key(&b)) {
                        names.insert(b, label);
                    }
                }
            }
        }
        Ok(Netlist {
            top: top.to_string(),
            ports,
            cells,
            names,
        })
    }

    /// The readable name of a net bit.
    pub fn name(&self, n: Net) -> String {
        self.names
            .get(&n)
            .cloned()
            .unwrap_or_else(|| format!("net {n}"))
    }
}
