// Test bench of the sampler's random stream (grip_gaussian_rng, emitted by grip-hw).
// Reads VECTORS ($readmemh, 64-bit words): per case one seed word, then CLOCKS words
// {state[31:0], 11'b0, check, gauss[19:0]} expected after each clock: `step` is high for the
// first STEPS clocks of a case and low for the rest (the deviates still in the multiplier's
// pipeline come out then); gauss is compared where check is set. Stops at the first mismatch
// with $fatal; prints "bit-exact: K/N" at the end.
`timescale 1ns/1ps
module tb_gaussian_rng;
    parameter CASES = 1;
    parameter STEPS = 1;
    parameter CLOCKS = 1;
    parameter VECTORS = "vectors.hex";

    reg clock = 0;
    reg load = 0;
    reg step = 0;
    reg [31:0] seed = 0;
    wire [31:0] state;
    wire [19:0] gauss;

    grip_gaussian_rng dut (
        .clock(clock), .load(load), .seed(seed), .step(step), .state(state), .gauss(gauss)
    );

    reg [63:0] mem [0:CASES * (CLOCKS + 1) - 1];
    integer c, s, base;
    reg [63:0] want;

    task tick;
        begin
            #1 clock = 1;
            #1 clock = 0;
        end
    endtask

    initial begin
        $readmemh(VECTORS, mem);
        for (c = 0; c < CASES; c = c + 1) begin
            base = c * (CLOCKS + 1);
            seed = mem[base][31:0];
            load = 1; step = 0;
            tick();
            load = 0;
            for (s = 0; s < CLOCKS; s = s + 1) begin
                step = (s < STEPS);
                tick();
                want = mem[base + 1 + s];
                if (state !== want[63:32] || (want[20] && gauss !== want[19:0])) begin
                    $display("mismatch: case %0d clock %0d: state %h gauss %h, expected %h %h",
                             c, s, state, gauss, want[63:32], want[19:0]);
                    $display("bit-exact: %0d/%0d", c, CASES);
                    $fatal(1);
                end
            end
        end
        $display("bit-exact: %0d/%0d", CASES, CASES);
        $finish;
    end
endmodule
