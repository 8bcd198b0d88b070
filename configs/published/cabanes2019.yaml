# The figures of Cabanes et al. (2019) this project compares against: its own copy, so
# a clone needs nothing outside itself. Values as published; they are never model input.
# A figure the document computed from others names them in `derived_from`: reports show
# it but count it once, through them.
paper: cabanes2019
document: >-
  Q. Cabanes, B. Senouci, A. Ramdane-Cherif, "A Complete Multi-CPU/FPGA-based Design and
  Prototyping Methodology for Autonomous Vehicles", ICAIIC 2019
figures:
  p1.sw.og_pf_ms: {value: 90230, unit: ms, source: "Table II, SW occupancy grid + point filtering"}
  p1.sw.bs_ms: {value: 13230, unit: ms, source: "Table II, SW box slicing"}
  p1.sw.total_ms: {value: 103460, unit: ms, source: "Table II, SW total", derived_from: [p1.sw.og_pf_ms, p1.sw.bs_ms]}
  p1.hw.og_ms: {value: 98, unit: ms, source: "Table II, HW occupancy grid"}
  p1.hw.pf_ms: {value: 132, unit: ms, source: "Table II, HW point filtering"}
  p1.hw.bs_ms: {value: 114, unit: ms, source: "Table II, HW box slicing"}
  p1.hw.total_ms: {value: 344, unit: ms, source: "Table II, HW total", derived_from: [p1.hw.og_ms, p1.hw.pf_ms, p1.hw.bs_ms]}
  p1.speedup.total: {value: 300, unit: x, source: "Section VI, 103460 / 344", derived_from: [p1.sw.total_ms, p1.hw.total_ms]}
  p1.speedup.og_pf: {value: 392, unit: x, source: "Fig. 4, 90230 / (98 + 132)", derived_from: [p1.sw.og_pf_ms, p1.hw.og_ms, p1.hw.pf_ms]}
  # Table III: the whole PL (Xillybus core + the three IPs). Not a simulated figure: the
  # report sets the kernels' yosys resources beside it (they leave out the Xillybus core).
  p1.res.lut: {value: 14960, unit: LUT, source: "Table III, LUTs of 53,200"}
  p1.res.lutram: {value: 592, unit: LUTRAM, source: "Table III, LUTRAM of 17,400"}
  p1.res.ff: {value: 15270, unit: FF, source: "Table III, FF of 106,400"}
  p1.res.bram: {value: 63, unit: BRAM36, source: "Table III, BRAM (36 Kb) of 140"}
  p1.res.dsp: {value: 28, unit: DSP, source: "Table III, DSP of 220"}
