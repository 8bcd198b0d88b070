# The figures of Cabanes et al. (2019) this project compares against: its own copy, so
# a clone needs nothing outside itself. Values as published; they are never model input.
paper: cabanes2019
document: >-
  Q. Cabanes, B. Senouci, A. Ramdane-Cherif, "A Complete Multi-CPU/FPGA-based Design and
  Prototyping Methodology for Autonomous Vehicles", ICAIIC 2019
figures:
  p1.sw.og_pf_ms: {value: 90230, unit: ms, source: "Table II, SW occupancy grid + point filtering"}
  p1.sw.bs_ms: {value: 13230, unit: ms, source: "Table II, SW box slicing"}
  p1.sw.total_ms: {value: 103460, unit: ms, source: "Table II, SW total"}
  p1.hw.og_ms: {value: 98, unit: ms, source: "Table II, HW occupancy grid"}
  p1.hw.pf_ms: {value: 132, unit: ms, source: "Table II, HW point filtering"}
  p1.hw.bs_ms: {value: 114, unit: ms, source: "Table II, HW box slicing"}
  p1.hw.total_ms: {value: 344, unit: ms, source: "Table II, HW total"}
  p1.speedup.total: {value: 300, unit: x, source: "Section VI, 103460 / 344"}
  p1.speedup.og_pf: {value: 392, unit: x, source: "Fig. 4, 90230 / (98 + 132)"}
