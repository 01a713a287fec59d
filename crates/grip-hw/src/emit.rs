//! Verilog with module names a Vivado project can hold next to others: rust-hdl names the top
//! module `top` and inner modules `top$path$...`; these become `<top_name>` and
//! `<top_name>__path__...`.

use rust_hdl::prelude::*;

/// Emit `uut` as Verilog whose top module is `top_name` and whose module names hold no `$`:
/// `module top` becomes `module <top_name>`, and every `top$a$b` (submodule names and their
/// instantiations) becomes `<top_name>__a__b`. No other identifier is touched.
pub fn verilog_named<U: Block>(uut: &U, top_name: &str) -> String {
    let text = generate_verilog(uut);
    let renamed_top = text.replace("module top(", &format!("module {top_name}("));
    let mut out = String::with_capacity(renamed_top.len());
    let mut rest = renamed_top.as_str();
    while let Some(k) = rest.find("top$") {
        let starts_ident = rest[..k]
            .chars()
            .next_back()
            .is_none_or(|c| !(c.is_ascii_alphanumeric() || c == '_' || c == '$'));
        out.push_str(&rest[..k]);
        let tail = &rest[k..];
        let end = tail
            .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_' || c == '$'))
            .unwrap_or(tail.len());
        if starts_ident {
            out.push_str(top_name);
            out.push_str(&tail[3..end].replace('$', "__"));
        } else {
            out.push_str(&tail[..end]);
        }
        rest = &tail[end..];
    }
    out.push_str(rest);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(LogicBlock)]
    struct Two {
        clock: Signal<In, Clock>,
        d: Signal<In, Bit>,
        q: Signal<Out, Bit>,
        top: Constant<Bit>,
        r: DFF<Bit>,
    }

    impl Default for Two {
        fn default() -> Self {
            Two {
                clock: Default::default(),
                d: Default::default(),
                q: Default::default(),
                top: Constant::new(true),
                r: Default::default(),
            }
        }
    }

    impl Logic for Two {
        #[hdl_gen]
        fn update(&mut self) {
            dff_setup!(self, clock, r);
            self.r.d.next = self.d.val() ^ self.top.val();
            self.q.next = self.r.q.val();
        }
    }

    #[test]
    fn renames_modules_only() {
        let mut uut = Two::default();
        uut.connect_all();
        let v = verilog_named(&uut, "grip_two");
        assert!(v.contains("module grip_two("), "{v}");
        assert!(v.contains("module grip_two__r("), "{v}");
        assert!(v.contains("grip_two__r r("), "{v}");
        for l in v.lines().filter(|l| l.trim_start().starts_with("module ")) {
            assert!(!l.contains('$'), "{l}");
        }
        // the constant named `top` keeps its name (signal names may keep `$`: Verilog allows it)
        assert!(v.contains("localparam  top ="), "{v}");
    }
}
