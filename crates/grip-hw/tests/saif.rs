//! The SAIF writer on a simulator's own VCD: an 8-bit counter run in Icarus for 256 counts, whose
//! bit k must toggle 256 / 2^k times and sit at 1 half the time.

use grip_hw::flow::saif::{Activity, Toggles};
use grip_hw::tools::Tool;
use grip_hw::verify::testkit::work_dir;
use std::path::Path;

const COUNTER: &str = "`timescale 1ns/1ps
module counter(input clock, output reg [7:0] count);
    initial count = 0;
    always @(posedge clock) count <= count + 1;
endmodule
module tb;
    reg clock = 0;
    wire [7:0] count;
    counter dut(.clock(clock), .count(count));
    initial begin
        $dumpfile(\"counter.vcd\");
        $dumpvars(0, tb);
        // 256 rising edges, the first at 5 ns, then 5 ns low after the last
        repeat (512) #5 clock = ~clock;
        #5 $finish;
    end
endmodule
";

#[test]
fn a_counter_simulated_in_icarus_toggles_bit_k_2_to_the_minus_k_as_often_as_bit_0() {
    let dir = work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), "saif_counter");
    std::fs::write(dir.join("counter.v"), COUNTER).unwrap();
    let compile = Tool::Iverilog
        .command()
        .current_dir(&dir)
        .args(["-o", "counter.vvp", "counter.v"])
        .output()
        .unwrap();
    assert!(compile.status.success(), "{compile:?}");
    let run = Tool::Vvp
        .command()
        .current_dir(&dir)
        .arg("counter.vvp")
        .output()
        .unwrap();
    assert!(run.status.success(), "{run:?}");
    // read as a stream, a line at a time
    let vcd = std::fs::File::open(dir.join("counter.vcd")).unwrap();
    let a = Activity::from_reader(std::io::BufReader::new(vcd)).unwrap();
    // 2,565 ns in picoseconds (the VCD's unit is the timescale's precision)
    assert_eq!(a.timescale, "1 ps");
    assert_eq!(a.duration, 2_565_000);
    for k in 0..8 {
        let t = a.toggles("tb.dut.count", Some(k)).unwrap();
        assert_eq!(t.tc, 256 >> k, "bit {k}: {t:?}");
        assert_eq!(t.tx, 0, "bit {k}: {t:?}");
        // 256 counts of 10 ns from the first edge at 5 ns: every bit is 1 for half of them
        assert_eq!(t.t1, 1_280_000, "bit {k}: {t:?}");
        assert_eq!(t.t0 + t.t1, a.duration, "bit {k}: {t:?}");
    }
    assert_eq!(
        a.toggles("tb.clock", None).unwrap(),
        Toggles {
            t0: 1_285_000,
            t1: 1_280_000,
            tx: 0,
            tc: 512
        }
    );
    let saif = a.saif("grip test");
    assert!(
        saif.contains("(count\\[7\\] (T0 1285000) (T1 1280000) (TX 0) (TC 2) (IG 0))"),
        "{saif}"
    );
}
