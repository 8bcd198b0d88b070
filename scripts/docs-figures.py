#!/usr/bin/env python3
"""The figures README.md and docs/*.md quote, regenerated from results/.

A number the docs state as a simulated result is never typed by hand: it stands between
markers that say where it comes from, and this script writes it there.

  <!-- figures-table results/cabanes2019/figures.json p1.sw.total_ms p1.hw.total_ms -->
  (a table: figure, published, simulated, error, calibrated or predicted)
  <!-- /figures-table -->

  <!-- figure results/nus2024/figures.json p2.kria.hw.total_s simulated -->140.1 s<!-- /figure -->
  <!-- figure results/x/summary.json figures.total_us -->...<!-- /figure -->
  <!-- figure results/sweeps/pl_clock/points.csv figures.hw_total_ms where kernels.clock_period_ns=20 -->...<!-- /figure -->

A figures.json figure takes a field (simulated, published, error_pct); a summary.json (or
any JSON mapping) a dotted path; a points.csv a column and the row's `where K=V,...`.
Options after the source: unit=TEXT (else figures.json's), digits=N (significant, else 4).

  scripts/docs-figures.py            rewrite every marked number in place
  scripts/docs-figures.py --check    exit 1, naming each, if any differs from results/,
                                     or if a figure id is followed by a number typed by hand
"""
import csv
import json
import math
import re
import sys

import yaml
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
TABLE = re.compile(r"<!-- figures-table (?P<args>[^>]*?) -->\n(?P<body>.*?)<!-- /figures-table -->", re.S)
INLINE = re.compile(r"<!-- figure (?P<args>[^>]*?) -->(?P<body>.*?)<!-- /figure -->")
# A figure id (p1.hw.total_ms) followed closely by a number: a copy that would go stale.
HAND_COPIED = re.compile(r"`?\b(p[12](?:\.[A-Za-z0-9_]+)+)`?[^0-9\n<]{0,12}?(-?[0-9][0-9,]*(?:\.[0-9]+)?)\s*(ms|s|%|x|µs|us)\b")


class Stale(Exception):
    pass


def load(source, cache={}):
    if source not in cache:
        path = ROOT / source
        if not path.is_file():
            raise Stale(f"no results file {source}")
        if path.suffix == ".csv":
            with open(path, newline="") as f:
                cache[source] = list(csv.DictReader(f))
        else:
            cache[source] = json.loads(path.read_text())
    return cache[source]


def fmt_number(v, digits):
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        return str(v)
    if v == int(v) and abs(v) < 1e15:
        return f"{int(v):,}"
    decimals = max(0, digits - 1 - int(math.floor(math.log10(abs(v)))))
    text = f"{v:,.{decimals}f}"
    return text.rstrip("0").rstrip(".") if "." in text else text  # 98.0 is 98


def options(words):
    opts = {k: v for k, _, v in (w.partition("=") for w in words if "=" in w and not w.startswith("where"))}
    return opts, [w for w in words if "=" not in w]


def figure_of(figures, fid, source):
    for f in figures:
        if f.get("id") == fid:
            return f
    raise Stale(f"{source} has no figure {fid}")


def value(args):
    """The text of one inline figure."""
    words = args.split()
    source, rest = words[0], words[1:]
    where = None
    if "where" in rest:
        i = rest.index("where")
        where, rest = dict(kv.split("=", 1) for kv in " ".join(rest[i + 1:]).split(",")), rest[:i]
    opts, plain = options(rest)
    digits = int(opts.get("digits", 4))
    data = load(source)
    unit = opts.get("unit", "")
    if isinstance(data, list) and data and isinstance(data[0], dict) and "id" in data[0]:  # figures.json
        fid, field = plain[0], plain[1] if len(plain) > 1 else "simulated"
        f = figure_of(data, fid, source)
        if field not in f or f[field] is None:
            raise Stale(f"{source}: {fid} has no {field}")
        v = f[field]
        if field == "error_pct":
            return f"{v:+.1f} %"
        unit = opts.get("unit", f.get("unit", ""))
        if field == "published" and "digits" not in opts and unit not in ("fraction", "x"):
            text = f"{v:,}"  # as the document gives it, unrounded
            return (text[:-2] if text.endswith(".0") else text) + (f" {unit}" if unit else "")
    elif isinstance(data, list):  # points.csv
        rows = [r for r in data if all(r.get(k) == v for k, v in (where or {}).items())]
        if len(rows) != 1:
            raise Stale(f"{source}: {len(rows)} rows where {where}, expected one")
        text = rows[0].get(plain[0], "")
        if text == "":
            raise Stale(f"{source}: no {plain[0]} in the row where {where}")
        try:
            v = float(text)
        except ValueError:
            return text
    else:  # a JSON mapping: a dotted path
        v, parts, i = data, plain[0].split("."), 0
        while i < len(parts):  # a key may hold dots itself ("kria.hw.total_s"): the longest that matches
            for j in range(len(parts), i, -1):
                if isinstance(v, dict) and ".".join(parts[i:j]) in v:
                    v, i = v[".".join(parts[i:j])], j
                    break
            else:
                raise Stale(f"{source} has no {plain[0]}")
    if unit in ("fraction",):
        return f"{100 * v:.{max(0, digits - 2)}f} %"
    if unit in ("x",):
        return f"{fmt_number(v, digits)}x"
    return fmt_number(v, digits) + (f" {unit}" if unit else "")


def published_sources(source):
    """Where each figure stands in its document: configs/published/PAPER.yaml's `source`."""
    paper = (ROOT / source).parent.name
    path = ROOT / "configs/published" / f"{paper}.yaml"
    if not path.is_file():
        return {}
    figures = yaml.safe_load(path.read_text()).get("figures", {})
    return {k: v.get("source", "") for k, v in figures.items()}


def table(args):
    words = args.split()
    source, ids = words[0], words[1:]
    figures = load(source)
    where = published_sources(source)
    rows = ["| figure | in the document | published | simulated | error | |", "|---|---|---:|---:|---:|---|"]
    for fid in ids:
        f = figure_of(figures, fid, source)
        unit = f.get("unit", "")
        def shown(v, digits=4):
            if v is None:
                return "–"
            if unit == "fraction":
                return f"{100 * v:.1f} %"
            return fmt_number(v, digits) + ("x" if unit == "x" else f" {unit}")
        err = f.get("error_pct")
        rows.append(f"| `{fid}` | {where.get(fid, '').replace('|', '/')} | {shown(f.get('published'), 12)} | "
                    f"{shown(f.get('simulated'))} | {'–' if err is None else f'{err:+.1f} %'} | {f.get('basis', '')} |")
    return "\n".join(rows) + "\n"


def regenerate(text):
    problems = []

    def do_table(m):
        try:
            return f"<!-- figures-table {m['args']} -->\n{table(m['args'])}<!-- /figures-table -->"
        except Stale as e:
            problems.append(str(e))
            return m[0]

    def do_inline(m):
        try:
            return f"<!-- figure {m['args']} -->{value(m['args'])}<!-- /figure -->"
        except Stale as e:
            problems.append(str(e))
            return m[0]

    return INLINE.sub(do_inline, TABLE.sub(do_table, text)), problems


def hand_copied(text):
    """Lines where a figure id is followed by a number that no marker produced."""
    out = []
    bare = INLINE.sub("", TABLE.sub("", text))
    in_code = False
    for n, line in enumerate(bare.splitlines(), 1):
        if line.startswith("```"):
            in_code = not in_code
            continue
        if in_code or line.startswith("    "):  # a code block: commands, not figures
            continue
        for m in HAND_COPIED.finditer(line):
            out.append(f"{m[1]} {m[2]} {m[3]}")
    return out


def pages(root=ROOT):
    return [root / "README.md"] + sorted((root / "docs").glob("*.md"))


def main(argv):
    check = "--check" in argv
    files = [Path(a) for a in argv if not a.startswith("--")] or pages()
    failed = False
    for page in files:
        text = page.read_text()
        new, problems = regenerate(text)
        name = page.relative_to(ROOT) if page.is_relative_to(ROOT) else page
        for p in problems:
            print(f"{name}: {p}", file=sys.stderr)
            failed = True
        if check:
            if new != text:
                old_lines, new_lines = text.splitlines(), new.splitlines()
                for i, (a, b) in enumerate(zip(old_lines, new_lines), 1):
                    if a != b:
                        print(f"{name}:{i}: stale figure: '{a.strip()}' should be '{b.strip()}'", file=sys.stderr)
                failed = True
            for h in hand_copied(text):
                print(f"{name}: a figure typed by hand ({h}): put it between <!-- figure ... --> markers", file=sys.stderr)
                failed = True
        elif new != text:
            page.write_text(new)
    if check and failed:
        print("regenerate the figures with scripts/docs-figures.py (from results/)", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
