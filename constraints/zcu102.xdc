## ZCU102 constraints of the GRIP accelerator (read by hdl-out/vivado/build.tcl).
##
## Clocking: the accelerator, the AXI DMA and the interconnects run on the processing system's
## PL clock 0, configured to 200 MHz in the block design (the paper's clock). The PS8 IP derives
## that clock itself; the constraint below states the 200 MHz target for the accelerator clock
## explicitly so timing is closed at 200 MHz even if the PS configuration is edited.
create_clock -period 5.000 -name grip_clk [get_pins -hierarchical -filter {NAME =~ "*zynq_ultra_ps_e_0/inst/PS8_i/PLCLK[0]"}]

## The board's 125 MHz system clock (CLK_125_P / CLK_125_N on G21 / F21, LVDS_25) is not used by
## this design: its clock comes from the PS. A design that used it would constrain it so:
##   set_property -dict {PACKAGE_PIN G21 IOSTANDARD LVDS_25} [get_ports clk_125mhz_p]
##   set_property -dict {PACKAGE_PIN F21 IOSTANDARD LVDS_25} [get_ports clk_125mhz_n]
##   create_clock -period 8.000 -name clk_125mhz [get_ports clk_125mhz_p]

## The accelerator has no I/O pins: the host reaches it over AXI only.
set_property BITSTREAM.GENERAL.COMPRESS TRUE [current_design]
