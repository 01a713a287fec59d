// Test bench of the sine/cosine unit (grip_sincos, emitted by grip-hw). VECTORS holds N angle
// words, then N words {sin, cos} (32-bit slots, TRIG_BITS each) expected. One angle enters per clock;
// its results are checked two clocks later. Stops at the first mismatch with $fatal; prints
// "bit-exact: K/N".
`timescale 1ns/1ps
module tb_sincos;
    parameter N = 1;
    parameter VECTORS = "vectors.hex";
    // the formats' widths (grip_model::fixed, passed by the test): angles, Q2.16 values
    parameter ANGLE_BITS = 16;
    parameter TRIG_BITS = 18;

    reg clock = 0;
    reg [ANGLE_BITS-1:0] angle = 0;
    wire [TRIG_BITS-1:0] sin, cos;

    grip_sincos dut (.clock(clock), .angle(angle), .sin(sin), .cos(cos));

    reg [63:0] mem [0:2 * N - 1];
    integer k;

    initial begin
        $readmemh(VECTORS, mem);
        for (k = 0; k < N + 2; k = k + 1) begin
            if (k < N) angle = mem[k][ANGLE_BITS-1:0];
            #1 clock = 1;
            #1 clock = 0;
            // angle k is sampled at edge k and its results registered at edge k + 1
            if (k >= 1 && k - 1 < N) begin
                if (sin !== mem[N + k - 1][32 +: TRIG_BITS] || cos !== mem[N + k - 1][TRIG_BITS-1:0]) begin
                    $display("mismatch: angle %h: sin %h cos %h, expected %h %h", mem[k - 1][ANGLE_BITS-1:0],
                             sin, cos, mem[N + k - 1][32 +: TRIG_BITS], mem[N + k - 1][TRIG_BITS-1:0]);
                    $display("bit-exact: %0d/%0d", k - 1, N);
                    $fatal(1);
                end
            end
        end
        $display("bit-exact: %0d/%0d", N, N);
        $finish;
    end
endmodule
