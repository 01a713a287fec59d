// Test bench of the stall watch (grip_stall_watch, emitted by grip-hw).
// Reads VECTORS ($readmemh, 32-bit words): per case the number of checks, the patience and the
// minimum gain, then per check the best weight and the expected `stalls`. Per case: one `start`
// clock, then per check SETTLE_CLOCKS - 1 idle clocks and the `check` clock, `stalls` compared in
// the check clock before its rising edge. Stops at the first mismatch with $fatal; prints
// "cycles: C" (the clocks of every case, summed), "compared: C cases, W words" (counted) and
// "bit-exact: K/N".
`timescale 1ns/1ps
module tb_stall_watch;
    parameter SETTLE_CLOCKS = 2;
    // the formats' widths (grip_model::fixed, passed by the harness)
    parameter RATIO_BITS = 17;
    parameter PATIENCE_BITS = 8;
    // entries the vector memory holds (the harness rounds WORDS up to a power of two, so that one
    // build serves many vector files)
    parameter DEPTH = 1;
    // the harness's run-time arguments +CASES, +WORDS and +VECTORS
    `include "grip_bench.vh"

    reg clock = 0;
    reg start = 0, check = 0;
    reg [RATIO_BITS-1:0] best = 0;
    reg [PATIENCE_BITS-1:0] patience = 0;
    reg [RATIO_BITS-1:0] min_gain = 0;
    wire stalls;

    grip_stall_watch dut (
        .clock(clock), .start(start), .check(check), .best(best),
        .patience(patience), .min_gain(min_gain), .stalls(stalls)
    );

    reg [31:0] mem [0:DEPTH - 1];
    integer c, i, k, checks, base;
    integer cycles = 0;

    task tick;
        begin
            #1 clock = 1;
            #1 clock = 0;
            cycles = cycles + 1;
        end
    endtask

    initial begin
        read_bench_args();
        $readmemh(VECTORS, mem, 0, WORDS - 1);
        base = 0;
        for (c = 0; c < CASES; c = c + 1) begin
            checks = mem[base];
            patience = mem[base + 1][PATIENCE_BITS-1:0];
            min_gain = mem[base + 2][RATIO_BITS-1:0];
            start = 1;
            tick();
            start = 0;
            for (i = 0; i < checks; i = i + 1) begin
                for (k = 1; k < SETTLE_CLOCKS; k = k + 1) tick();
                best = mem[base + 3 + 2 * i][RATIO_BITS-1:0];
                check = 1;
                #0.5;
                if (stalls !== mem[base + 4 + 2 * i][0]) begin
                    $display("mismatch: case %0d check %0d (best %0d): stalls %0d, expected %0d",
                             c, i, best, stalls, mem[base + 4 + 2 * i][0]);
                    $display("bit-exact: %0d/%0d", c, CASES);
                    $fatal(1);
                end
                tick();
                check = 0;
            end
            base = base + 3 + 2 * checks;
        end
        $display("cycles: %0d", cycles);
        $display("compared: %0d cases, %0d words", c, base);
        $display("bit-exact: %0d/%0d", c, CASES);
        $finish;
    end
endmodule
