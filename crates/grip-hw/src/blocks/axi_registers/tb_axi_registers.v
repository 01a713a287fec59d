// Test bench of the AXI registers (grip_axi_registers, emitted by grip-hw), through the
// generated wrapper grip_axi_registers_flat, which puts the block's ports on two buses (the
// layouts of blocks/axi_registers/cosim.rs).
// Reads VECTORS ($readmemh, 32-bit words): per case its clock count, then per clock the input
// bus and the expected output bus, least significant word first. Every output is compared in
// every clock, before its rising edge. Stops at the first mismatch with $fatal; prints
// "cycles: C" (the clocks of every case, summed), "compared: C cases, W words" (counted) and
// "bit-exact: K/N".
`timescale 1ns/1ps
module tb_axi_registers;
    // the buses' widths (the harness passes the layouts')
    parameter IN_BITS = 32;
    parameter OUT_BITS = 32;
    // entries the vector memory holds (the harness rounds WORDS up to a power of two, so that one
    // build serves many vector files)
    parameter DEPTH = 1;
    localparam IN_WORDS = (IN_BITS + 31) / 32;
    localparam OUT_WORDS = (OUT_BITS + 31) / 32;
    // the harness's run-time arguments +CASES, +WORDS and +VECTORS
    `include "grip_bench.vh"

    reg clock = 0;
    reg [32 * IN_WORDS - 1:0] in_bus = 0, next_in = 0;
    wire [OUT_BITS-1:0] out_bus;
    reg [32 * OUT_WORDS - 1:0] want;

    grip_axi_registers_flat dut (.clock(clock), .in_bus(in_bus[IN_BITS-1:0]), .out_bus(out_bus));

    reg [31:0] mem [0:DEPTH - 1];
    integer c, k, l, n, at, base;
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
            n = mem[base];
            base = base + 1;
            for (k = 0; k < n; k = k + 1) begin
                at = base + k * (IN_WORDS + OUT_WORDS);
                // the bus is assembled, then assigned whole: Verilator 5.006 does not wake the
                // wrapper's logic on part-select writes made in a loop
                for (l = 0; l < IN_WORDS; l = l + 1) next_in[32 * l +: 32] = mem[at + l];
                in_bus = next_in;
                for (l = 0; l < OUT_WORDS; l = l + 1) want[32 * l +: 32] = mem[at + IN_WORDS + l];
                #0.5;
                if (out_bus !== want[OUT_BITS-1:0]) begin
                    $display("mismatch: case %0d clock %0d: outputs %h, expected %h", c, k,
                             out_bus, want[OUT_BITS-1:0]);
                    $display("bit-exact: %0d/%0d", c, CASES);
                    $fatal(1);
                end
                tick();
            end
            base = base + n * (IN_WORDS + OUT_WORDS);
        end
        $display("cycles: %0d", cycles);
        $display("compared: %0d cases, %0d words", c, base);
        $display("bit-exact: %0d/%0d", c, CASES);
        $finish;
    end
endmodule
