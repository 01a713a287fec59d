// Test bench of the reset hold (grip_reset_hold, emitted by grip-hw for CORES raster cores).
// Reads VECTORS ($readmemh, 32-bit words): per case its clock count, then per clock the inputs
// (bit 0 aresetn, bit 1 abort) and the expected outputs (bit 0 in_reset, 1 axi_live, 2 holding,
// 3 unit_reset, then the cores' reset copies and the sampling units' SAMPLING_COPIES). Every
// output is compared in every clock, before its rising edge. Stops at the first mismatch with
// $fatal; prints "cycles: C" (the clocks of every case, summed), "compared: C cases, W words"
// (counted) and "bit-exact: K/N".
`timescale 1ns/1ps
module tb_reset_hold;
    parameter CORES = 3;
    parameter SAMPLING_COPIES = 3;
    // entries the vector memory holds (the harness rounds WORDS up to a power of two, so that one
    // build serves many vector files)
    parameter DEPTH = 1;
    localparam OUT_BITS = 4 + CORES + SAMPLING_COPIES;
    // the harness's run-time arguments +CASES, +WORDS and +VECTORS
    `include "grip_bench.vh"

    reg clock = 0;
    reg aresetn = 1, abort = 0;
    wire in_reset, axi_live, holding, unit_reset;
    wire [CORES-1:0] core_reset;
    wire [SAMPLING_COPIES-1:0] sampling_reset;

    // the bench's core count is the one the harness builds the block for (3)
    grip_reset_hold dut (
        .clock(clock), .aresetn(aresetn), .abort_req(abort),
        .in_reset(in_reset), .axi_live(axi_live), .holding(holding), .unit_reset(unit_reset),
        .core_reset$0(core_reset[0]), .core_reset$1(core_reset[1]), .core_reset$2(core_reset[2]),
        .sampling_reset(sampling_reset)
    );

    reg [31:0] mem [0:DEPTH - 1];
    integer c, k, n, base;
    integer cycles = 0;
    wire [OUT_BITS-1:0] outputs = {sampling_reset, core_reset, unit_reset, holding, axi_live,
                                   in_reset};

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
            n = mem[base];
            for (k = 0; k < n; k = k + 1) begin
                aresetn = mem[base + 1 + 2 * k][0];
                abort = mem[base + 1 + 2 * k][1];
                #0.5;
                if (outputs !== mem[base + 2 + 2 * k][OUT_BITS-1:0]) begin
                    $display("mismatch: case %0d clock %0d: outputs %h, expected %h", c, k,
                             outputs, mem[base + 2 + 2 * k][OUT_BITS-1:0]);
                    $display("bit-exact: %0d/%0d", c, CASES);
                    $fatal(1);
                end
                tick();
            end
            base = base + 1 + 2 * n;
        end
        $display("cycles: %0d", cycles);
        $display("compared: %0d cases, %0d words", c, base);
        $display("bit-exact: %0d/%0d", c, CASES);
        $finish;
    end
endmodule
