// The co-simulation harness's run-time arguments, read the same way by every bench
// (`include "grip_bench.vh"` inside the bench's module, after its DEPTH parameter; the harness
// writes this file beside the bench, verify/bench.rs):
//   +CASES=N    the cases to check
//   +WORDS=N    the entries of the vector file, at most DEPTH (the vector memory's depth)
//   +VECTORS=P  the vector file, read with $readmemh
// read_bench_args() stops the run with a mismatch line when one is missing or WORDS > DEPTH.
integer CASES, WORDS;
reg [8*4096-1:0] VECTORS;

task read_bench_args;
    begin
        if (!$value$plusargs("CASES=%d", CASES) || !$value$plusargs("WORDS=%d", WORDS)
            || !$value$plusargs("VECTORS=%s", VECTORS) || WORDS > DEPTH) begin
            $display("mismatch: the bench needs +CASES=, +WORDS= (at most DEPTH = %0d) and +VECTORS=",
                     DEPTH);
            $fatal(1);
        end
    end
endtask
