// Test bench of the annealer (grip_annealer, emitted by grip-hw).
// Reads VECTORS ($readmemh, 32-bit words): per case steps, decay, the six start sigmas and the
// six floors, then the six expected sigmas after the load and after each step. Per case: one
// `load` clock, then per step SETTLE_CLOCKS clocks and one `step` clock; every sigma is compared
// after the load and after each step. Stops at the first mismatch with $fatal; prints
// "cycles: C" (the clocks of every case, summed) and "compared: C cases, W words" (counted) and
// "bit-exact: K/N".
`timescale 1ns/1ps
module tb_annealer;
    parameter SETTLE_CLOCKS = 3;
    // the formats' widths (grip_model::fixed, passed by the harness)
    parameter RATIO_BITS = 17;
    parameter SIGMA_BITS = 17;
    // entries the vector memory holds (the harness rounds WORDS up to a power of two, so that one
    // build serves many vector files)
    parameter DEPTH = 1;
    // the harness's run-time arguments +CASES, +WORDS and +VECTORS
    `include "grip_bench.vh"

    reg clock = 0;
    reg load = 0, step = 0;
    reg [RATIO_BITS-1:0] decay = 0;
    // the start sigmas and floors, zero-extended to the multiplier's signed operands
    reg [SIGMA_BITS:0] sigma0 [0:5];
    reg [SIGMA_BITS:0] sigma_min [0:5];
    wire [SIGMA_BITS-1:0] sigma [0:5];

    grip_annealer dut (
        .clock(clock), .load(load), .step(step), .decay(decay),
        .sigma0$0(sigma0[0]), .sigma0$1(sigma0[1]), .sigma0$2(sigma0[2]),
        .sigma0$3(sigma0[3]), .sigma0$4(sigma0[4]), .sigma0$5(sigma0[5]),
        .sigma_min$0(sigma_min[0]), .sigma_min$1(sigma_min[1]), .sigma_min$2(sigma_min[2]),
        .sigma_min$3(sigma_min[3]), .sigma_min$4(sigma_min[4]), .sigma_min$5(sigma_min[5]),
        .sigma$0(sigma[0]), .sigma$1(sigma[1]), .sigma$2(sigma[2]),
        .sigma$3(sigma[3]), .sigma$4(sigma[4]), .sigma$5(sigma[5])
    );

    reg [31:0] mem [0:DEPTH - 1];
    integer c, s, d, k, steps, base, row;
    integer cycles = 0;

    task tick;
        begin
            #1 clock = 1;
            #1 clock = 0;
            cycles = cycles + 1;
        end
    endtask

    // the six sigmas against the expected row `row` of the case at `base`
    task check;
        begin
            for (d = 0; d < 6; d = d + 1) begin
                if (sigma[d] !== mem[base + 14 + 6 * row + d][SIGMA_BITS-1:0]) begin
                    $display("mismatch: case %0d after step %0d: sigma %0d = %0d, expected %0d",
                             c, row, d, sigma[d], mem[base + 14 + 6 * row + d][SIGMA_BITS-1:0]);
                    $display("bit-exact: %0d/%0d", c, CASES);
                    $fatal(1);
                end
            end
        end
    endtask

    initial begin
        read_bench_args();
        $readmemh(VECTORS, mem, 0, WORDS - 1);
        base = 0;
        for (c = 0; c < CASES; c = c + 1) begin
            steps = mem[base];
            decay = mem[base + 1][RATIO_BITS-1:0];
            for (k = 0; k < 6; k = k + 1) begin
                sigma0[k] = {1'b0, mem[base + 2 + k][SIGMA_BITS-1:0]};
                sigma_min[k] = {1'b0, mem[base + 8 + k][SIGMA_BITS-1:0]};
            end
            load = 1;
            tick();
            load = 0;
            row = 0;
            check();
            for (s = 1; s <= steps; s = s + 1) begin
                for (k = 0; k < SETTLE_CLOCKS; k = k + 1) tick();
                step = 1;
                tick();
                step = 0;
                row = s;
                check();
            end
            base = base + 14 + 6 * (steps + 1);
        end
        $display("cycles: %0d", cycles);
        $display("compared: %0d cases, %0d words", c, base);
        $display("bit-exact: %0d/%0d", c, CASES);
        $finish;
    end
endmodule
