#!/usr/bin/env python3
"""Draws a kernel's AXI4-Stream handshakes from a `cosim run --trace` FST as a timing
diagram (PNG, through gnuplot): valid, ready and last of its input and output streams and
its idle flag, one row each, over the simulated time.

  scripts/trace-timeline.py FILE.KERNEL.fst OUT.png [--from US] [--to US] [--title TEXT]

The FST is read through GTKWave's fst2vcd (Debian's gtkwave, which scripts/setup.sh
installs). The VCD it prints is parsed here: only scalar value changes of the top scope's
named ports are needed, which is a few lines, where a VCD library would be one more
package for them."""
import argparse, os, re, subprocess, sys, tempfile

SIGNALS = ["s_axis_tvalid_i", "s_axis_tready_o", "s_axis_tlast_i",
           "m_axis_tvalid_o", "m_axis_tready_i", "m_axis_tlast_o", "idle_o"]

ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
ap.add_argument("fst")
ap.add_argument("png")
ap.add_argument("--from", dest="t0", type=float, default=None, help="start, in us")
ap.add_argument("--to", dest="t1", type=float, default=None, help="end, in us")
ap.add_argument("--title", default=None)
a = ap.parse_args()
if not os.path.isfile(a.fst):
    sys.exit(f"trace-timeline: {a.fst}: no such file")
try:
    vcd = subprocess.run(["fst2vcd", a.fst], check=True, capture_output=True, text=True).stdout
except (OSError, subprocess.CalledProcessError) as e:
    sys.exit(f"trace-timeline: fst2vcd could not read {a.fst} ({e})")

scale = {"s": 1e6, "ms": 1e3, "us": 1.0, "ns": 1e-3, "ps": 1e-6, "fs": 1e-9}
m = re.search(r"\$timescale\s+(\d+)\s*([a-z]+)\s+\$end", vcd)
unit_us = int(m.group(1)) * scale[m.group(2)] if m else 1e-6
codes = {}  # VCD identifier -> signal name (the first scope's: the kernel's ports)
for code, name in re.findall(r"\$var\s+\w+\s+1\s+(\S+)\s+(\w+)\s+\$end", vcd):
    if name in SIGNALS and name not in codes.values():
        codes[code] = name
missing = [s for s in SIGNALS if s not in codes.values()]
if missing:
    sys.exit(f"trace-timeline: {a.fst} has no {', '.join(missing)}: not a cosim kernel trace")
changes = {s: [] for s in SIGNALS}
t = 0.0
body = vcd[vcd.index("$enddefinitions"):]
for line in body.splitlines():
    if line.startswith("#"):
        t = int(line[1:]) * unit_us
    elif len(line) >= 2 and line[0] in "01xz" and line[1:] in codes:
        changes[codes[line[1:]]].append((t, 1 if line[0] == "1" else 0))
end = t
t0 = a.t0 if a.t0 is not None else 0.0
t1 = a.t1 if a.t1 is not None else end
if t1 <= t0:
    sys.exit(f"trace-timeline: --to {t1} is not after --from {t0}")

with tempfile.TemporaryDirectory(prefix="timeline-") as d:
    for i, s in enumerate(SIGNALS):
        with open(os.path.join(d, f"{i}.dat"), "w") as f:
            v = 0
            f.write(f"{t0} {v}\n")
            for (when, value) in changes[s]:
                if when < t0:
                    v = value
                    continue
                if when > t1:
                    break
                f.write(f"{when} {value}\n")
                v = value
            f.write(f"{t1} {v}\n")
    rows = len(SIGNALS)
    ytics = ", ".join(f"'{s}' {-(i * 1.5)}" for i, s in enumerate(SIGNALS))
    title = a.title or os.path.basename(a.fst)
    plots = ", ".join(f"'{d}/{i}.dat' using 1:($2 - {i * 1.5}) with steps lw 1.5 lc rgb '{c}' notitle"
                      for i, c in enumerate(["#1f77b4", "#1f77b4", "#9467bd", "#d62728", "#d62728", "#9467bd", "#2ca02c"]))
    out = os.path.abspath(a.png)
    script = (f"set terminal pngcairo noenhanced size 1000,{120 + 45 * rows} font 'sans,10'\n"
              f"set output '{out}.tmp'\nset title '{title}'\nset xlabel 'simulated time (us)'\n"
              f"set xrange [{t0}:{t1}]\nset yrange [{-(rows - 1) * 1.5 - 0.4}:1.4]\nset ytics ({ytics})\n"
              f"set grid xtics\nset lmargin 18\nplot {plots}\n")
    subprocess.run(["gnuplot"], input=script, text=True, check=True)
    os.replace(out + ".tmp", out)
print(f"trace-timeline: {a.png}")
