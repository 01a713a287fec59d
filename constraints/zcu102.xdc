## ZCU102 constraints of the GRIP accelerator (read by hdl-out/vivado/build.tcl).
##
## Clocking: the accelerator, the AXI DMA and the interconnects run on the clocking wizard's
## clk_out1 (200 MHz, the paper's clock), which the block design makes from the processing
## system's PL clock 0 (100 MHz). Both clocks are constrained by their IP: the PS8 IP creates the
## clock on its PLCLK[0] pin and the clocking wizard's own XDC the generated clock on clk_out1.
## A create_clock here would override the PS's and check timing at a period the clock does not
## have, so this file constrains nothing the design's IP already does; build.tcl checks the
## generated clock's period (5.000 ns) after synthesis.

## The board's 125 MHz system clock (CLK_125_P / CLK_125_N on G21 / F21, LVDS_25) is not used by
## this design: its clock comes from the PS. A design that used it would constrain it so:
##   set_property -dict {PACKAGE_PIN G21 IOSTANDARD LVDS_25} [get_ports clk_125mhz_p]
##   set_property -dict {PACKAGE_PIN F21 IOSTANDARD LVDS_25} [get_ports clk_125mhz_n]
##   create_clock -period 8.000 -name clk_125mhz [get_ports clk_125mhz_p]

## The accelerator has no I/O pins: the host reaches it over AXI only.
set_property BITSTREAM.GENERAL.COMPRESS TRUE [current_design]
