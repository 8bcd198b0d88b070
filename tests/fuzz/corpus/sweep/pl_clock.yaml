# Does the PL clock matter when Xillybus's per-point calls bound the pipeline? The same
# RTL (the 100 MHz schedule's cycles) clocked at 50, 75 and 100 MHz. Faster clocks are left
# out: the schedule's operator latencies are those Vivado HLS gives at 10 ns, and a faster
# clock would need a deeper schedule, which is not modelled.
sweep: pl_clock
base: ../../examples/cabanes2019/cabanes2019.yaml
zip:
  - platform.pl.clock_mhz: [50, 75, 100]
    kernels.clock_period_ns: [20, 13.333333333, 10]
report:
  latency: figures.hw.total_ms
  plots:
    - {x: platform.pl.clock_mhz, y: figures.hw.total_ms}
