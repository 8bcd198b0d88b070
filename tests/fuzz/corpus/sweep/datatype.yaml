# float32 against Q16.16 fixed point for the occupancy grid and point filtering: what the
# datatype changes in time (the Q16.16 divider is HLS's sequential 52-cycle one against
# the float divider's 15), in resources, and in the result (summary accuracy.*: the cells
# and kept points that differ from the float software). With box slicing on the FPGA as
# well, the Q16.16 kernels do not fit the XC7Z020 by our RTL's LUTs; with box slicing on
# the A9 they do.
sweep: datatype
base: ../../examples/cabanes2019/cabanes2019.yaml
axes:
  kernels.datatype: [float32, fixed16]
  mapping.box_slicing: [hw, sw]
report:
  latency: figures.hw.og_ms
  plots:
    - {x: workload.points, y: figures.hw.pf_ms}
