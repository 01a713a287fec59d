// Test bench of the sampler's random stream (grip_gaussian_rng, emitted by grip-hw).
// Reads VECTORS ($readmemh, 64-bit words of two 32-bit slots, slot 0 least significant): per
// case a header {seed, steps}, then steps + LATENCY - 1 words {check << GAUSS_BITS | gauss,
// state} expected after each clock after the seed's load: `step` is high for the first `steps`
// clocks and low for the rest (the deviates still in the multiplier's pipeline come out then);
// gauss is compared where check is set, the state after every clock. Stops at the first
// mismatch with $fatal; prints "cycles: C" (the loads and the clocks after them) and
// "compared: C cases, W words" (counted) and "bit-exact: K/N".
`timescale 1ns/1ps
module tb_gaussian_rng;
    // the deviate's width (passed by the harness)
    parameter GAUSS_BITS = 20;
    parameter LATENCY = 3;
    // entries the vector memory holds (the harness rounds WORDS up to a power of two, so that one
    // build serves many vector files)
    parameter DEPTH = 1;
    // the harness's run-time arguments +CASES, +WORDS and +VECTORS
    `include "grip_bench.vh"

    reg clock = 0;
    reg load = 0;
    reg step = 0;
    reg [31:0] seed = 0;
    wire [31:0] state;
    wire [GAUSS_BITS-1:0] gauss;

    grip_gaussian_rng dut (
        .clock(clock), .load(load), .seed(seed), .step(step), .state(state), .gauss(gauss)
    );

    reg [63:0] mem [0:DEPTH - 1];
    reg [63:0] h, want;
    integer c, s, steps, base;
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
            h = mem[base];
            seed = h[31:0];
            steps = h[63:32];
            load = 1; step = 0;
            tick();
            load = 0;
            for (s = 0; s < steps + LATENCY - 1; s = s + 1) begin
                step = (s < steps);
                tick();
                want = mem[base + 1 + s];
                if (state !== want[63:32] || (want[GAUSS_BITS] && gauss !== want[0 +: GAUSS_BITS])) begin
                    $display("mismatch: case %0d clock %0d: state %h gauss %h, expected %h %h",
                             c, s, state, gauss, want[63:32], want[0 +: GAUSS_BITS]);
                    $display("bit-exact: %0d/%0d", c, CASES);
                    $fatal(1);
                end
            end
            base = base + steps + LATENCY;
        end
        $display("cycles: %0d", cycles);
        $display("compared: %0d cases, %0d words", c, base);
        $display("bit-exact: %0d/%0d", c, CASES);
        $finish;
    end
endmodule
