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

/// One module for every element of a block array: in `verilog` (already renamed by
/// [`verilog_named`]) every module name `<array>__<k>` and `<array>__<k>__...` becomes `<module>`
/// and `<module>__...`, and the copies, now identical, are written once. Fails (naming the module)
/// when two elements' modules differ, which would mean the elements were not built alike.
pub fn share_array_modules(verilog: &str, array: &str, module: &str) -> Result<String, String> {
    let mut renamed = String::with_capacity(verilog.len());
    let mut rest = verilog;
    let tag = format!("{array}__");
    while let Some(k) = rest.find(&tag) {
        renamed.push_str(&rest[..k]);
        let tail = &rest[k + tag.len()..];
        let digits = tail
            .find(|c: char| !c.is_ascii_digit())
            .unwrap_or(tail.len());
        if digits == 0 {
            renamed.push_str(&tag);
        } else {
            renamed.push_str(module);
        }
        rest = &tail[digits..];
    }
    renamed.push_str(rest);
    let mut out = String::with_capacity(renamed.len());
    let mut seen: std::collections::HashMap<String, String> = std::collections::HashMap::new();
    let mut text = renamed.as_str();
    while let Some(start) = text.find("\nmodule ").map(|k| k + 1) {
        let end = text[start..]
            .find("\nendmodule")
            .map(|k| start + k + "\nendmodule".len())
            .ok_or("a module without endmodule")?;
        // the line ends with a comment naming the module
        let end = text[end..].find('\n').map_or(text.len(), |k| end + k);
        out.push_str(&text[..start]);
        let body = &text[start..end];
        let name = body["module ".len()..]
            .split(|c: char| c == '(' || c.is_whitespace())
            .next()
            .unwrap_or("")
            .to_string();
        match seen.get(&name) {
            Some(prev) if prev == body => {}
            Some(_) => return Err(format!("the elements of {array} differ in module {name}")),
            None => {
                seen.insert(name, body.to_string());
                out.push_str(body);
            }
        }
        text = &text[end..];
    }
    out.push_str(text);
    Ok(out)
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
