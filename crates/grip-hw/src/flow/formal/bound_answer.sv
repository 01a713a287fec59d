// A block's contract for `grip_formal_bound` (flow/formal/bound.rs): one `done` per `start`,
// within L clocks of it, none otherwise; a reset cancels the start.
module grip_formal_answer #(parameter L = 1) (
    input wire clock,
    input wire reset,
    input wire start,
    input wire done
);
    reg on = 1'b0;
    reg [7:0] t = 8'd0;
    always @(posedge clock)
        if (reset) on <= 1'b0;
        else if (start) begin
            on <= 1'b1;
            t <= 8'd1;
        end else if (done) on <= 1'b0;
        else t <= t + 8'd1;
    always @(*) begin
        if (!on) assume(!done);
        if (on && t >= L) assume(done);
    end
endmodule
