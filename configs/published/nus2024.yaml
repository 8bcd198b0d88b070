# The figures of the NUS document this project compares against: its own copy. Values as
# published; they are never model input. A figure the document computed from others names
# them in `derived_from`: reports show it but count it once, through them.
paper: nus2024
document: >-
  C. W. Lynthia, Z. Jain, "Hardware Acceleration of Autonomous or Distributed Systems for
  Robotics", EE4002D group dissertation, National University of Singapore, 2023/24
figures:
  p2.desktop.sw.total_s: {value: 253.28, unit: s, source: "section 10, Figure 9: 227.9 / 89.98 %", derived_from: [p2.desktop.sw.edt2_s, p2.desktop.sw.edt2_share]}
  p2.desktop.sw.edt2_s: {value: 227.90, unit: s, source: "Figure 9, euclidean_distance_transform2"}
  p2.desktop.sw.edt2_share: {value: 0.8998, unit: fraction, source: "Figure 9, 89.98 % exclusive"}
  p2.desktop.sw.edt_s: {value: 17.42, unit: s, source: "Figure 9, euclidean_distance_transform, 6.88 % exclusive"}
  p2.kria.sw.total_s: {value: 1303.32, unit: s, source: "section 15.3.1, software on the KV260"}
  p2.kria.sw.edt2_s: {value: 1164.72, unit: s, source: "Table 9: 89.98 % of 1303.32 (their estimate)", derived_from: [p2.kria.sw.total_s, p2.desktop.sw.edt2_share]}
  p2.kria.hls.edt_latency_s: {value: 0.0004, unit: s, source: "section 15.3.3, C/RTL co-simulation, 10 x 10 map"}
  p2.kria.dma.ns_per_word: {value: 7.0499, unit: ns, source: "Table 8, PYNQ DMA demo, 3840 x 2160 words in 0.058475 s"}
  p2.kria.dma.overhead_per_scan_s: {value: 0.00113, unit: s, source: "Table 8, 400 x 400 words x 7.0499 ns", derived_from: [p2.kria.dma.ns_per_word]}
  p2.kria.hw.total_s: {value: 140, unit: s, source: "Table 9: 1303.32 - 1164.72 + 1000 x (0.001 + 0.0004)", derived_from: [p2.kria.sw.total_s, p2.kria.sw.edt2_s, p2.kria.hls.edt_latency_s, p2.kria.dma.overhead_per_scan_s]}
  p2.esp32.edge.total_s: {value: 302.89, unit: s, source: "section 18.3: ESP32 + edge laptop over HTTP, 1000 scans"}
