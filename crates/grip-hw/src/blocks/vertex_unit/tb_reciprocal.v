// Test bench of the vertex reciprocal leaf (grip_reciprocal, emitted by grip-hw).
// VECTORS holds N pairs of 64-bit words: z (25 bits) and the expected w (25 bits). One z enters
// per clock; its w is checked LATENCY clocks later, every bit.
// Stops at the first mismatch with $fatal; prints "bit-exact: K/N".
`timescale 1ns/1ps
module tb_reciprocal;
    parameter N = 1;
    parameter LATENCY = 13;
    parameter VECTORS = "vectors.hex";

    reg clock = 0;
    reg [24:0] z = 0;
    wire [24:0] w;

    grip_reciprocal dut (.clock(clock), .z(z), .w(w));

    reg [63:0] mem [0:2 * N - 1];
    integer k;

    initial begin
        $readmemh(VECTORS, mem);
        for (k = 0; k < N + LATENCY; k = k + 1) begin
            if (k < N) z = mem[2 * k][24:0];
            #1 clock = 1;
            #1 clock = 0;
            // z of vector k is sampled at edge k and its w leaves the last stage at edge
            // k + LATENCY - 1
            if (k >= LATENCY - 1 && k - (LATENCY - 1) < N) begin
                if (w !== mem[2 * (k - (LATENCY - 1)) + 1][24:0]) begin
                    $display("mismatch: vector %0d: w %h, expected %h", k - (LATENCY - 1), w,
                        mem[2 * (k - (LATENCY - 1)) + 1][24:0]);
                    $display("bit-exact: %0d/%0d", k - (LATENCY - 1), N);
                    $fatal(1);
                end
            end
        end
        $display("bit-exact: %0d/%0d", N, N);
        $finish;
    end
endmodule
