// Test bench of the fragment depth divider (grip_depth_divider, emitted by grip-hw).
// VECTORS holds N quadruples of 64-bit words: d (34 bits), s (58 bits), {in_valid, tag[19:0]}
// and the expected {out_valid, out_tag[19:0], depth[15:0]}. One input enters per clock; the
// outputs of input k are checked LATENCY clocks later (valid, tag and depth, every bit).
// Stops at the first mismatch with $fatal; prints "bit-exact: K/N".
`timescale 1ns/1ps
module tb_depth_divider;
    parameter N = 1;
    parameter LATENCY = 9;
    parameter VECTORS = "vectors.hex";

    reg clock = 0;
    reg in_valid = 0;
    reg [33:0] d = 0;
    reg [57:0] s = 0;
    reg [19:0] tag = 0;
    wire out_valid;
    wire [15:0] depth;
    wire [19:0] out_tag;

    grip_depth_divider dut (.clock(clock), .in_valid(in_valid), .d(d), .s(s), .tag(tag),
        .out_valid(out_valid), .depth(depth), .out_tag(out_tag));

    reg [63:0] mem [0:4 * N - 1];
    reg [36:0] want;
    integer k;

    initial begin
        $readmemh(VECTORS, mem);
        for (k = 0; k < N + LATENCY; k = k + 1) begin
            if (k < N) begin
                d = mem[4 * k][33:0];
                s = mem[4 * k + 1][57:0];
                {in_valid, tag} = mem[4 * k + 2][20:0];
            end else begin
                in_valid = 0;
            end
            #1 clock = 1;
            #1 clock = 0;
            // input k is sampled at edge k and leaves the last stage at edge k + LATENCY - 1
            if (k >= LATENCY - 1 && k - (LATENCY - 1) < N) begin
                want = mem[4 * (k - (LATENCY - 1)) + 3][36:0];
                if ({out_valid, out_tag, depth} !== want) begin
                    $display("mismatch: vector %0d: valid %b tag %h depth %h, expected %h",
                        k - (LATENCY - 1), out_valid, out_tag, depth, want);
                    $display("bit-exact: %0d/%0d", k - (LATENCY - 1), N);
                    $fatal(1);
                end
            end
        end
        $display("bit-exact: %0d/%0d", N, N);
        $finish;
    end
endmodule
