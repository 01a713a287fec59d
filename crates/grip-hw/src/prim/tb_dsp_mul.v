// Test bench of the 27 x 18 DSP multiplier leaf (grip_dsp_mul, emitted by grip-hw).
// VECTORS holds N triples of 64-bit words: a (27-bit two's complement), b (18-bit), p (45-bit)
// expected. One operand pair enters per clock; the product of pair k is checked two clocks later.
// Stops at the first mismatch with $fatal; prints "bit-exact: K/N".
`timescale 1ns/1ps
module tb_dsp_mul;
    parameter N = 1;
    parameter VECTORS = "vectors.hex";

    reg clock = 0;
    reg [26:0] a = 0;
    reg [17:0] b = 0;
    wire [44:0] p;

    grip_dsp_mul dut (.clock(clock), .a(a), .b(b), .p(p));

    reg [63:0] mem [0:3 * N - 1];
    integer k;

    initial begin
        $readmemh(VECTORS, mem);
        for (k = 0; k < N + 2; k = k + 1) begin
            if (k < N) begin
                a = mem[3 * k][26:0];
                b = mem[3 * k + 1][17:0];
            end
            #1 clock = 1;
            #1 clock = 0;
            // pair k is sampled at edge k and its product registered at edge k + 1
            if (k >= 1 && k - 1 < N) begin
                if (p !== mem[3 * (k - 1) + 2][44:0]) begin
                    $display("mismatch: vector %0d: p %h, expected %h", k - 1, p, mem[3 * (k - 1) + 2][44:0]);
                    $display("bit-exact: %0d/%0d", k - 1, N);
                    $fatal(1);
                end
            end
        end
        $display("bit-exact: %0d/%0d", N, N);
        $finish;
    end
endmodule
