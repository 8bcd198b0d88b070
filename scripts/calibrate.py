#!/usr/bin/env python3
"""Refits every declared calibration to its figure, in place, after a change of the models
(a kernel's schedule, a mix table, a reading) moved the figures they were fitted to.

Each platform parameter with `calibrated: FIGURE_ID` (configs/platforms/*.yaml, and the
folder's own *.yaml) is solved so that the reproduction folder whose published figures
hold FIGURE_ID (its reproduction.yaml: the published file, the runs, and where each run
reports each figure) gives the published value. A folder with your own board's timings in
the same format refits the parameters you declared `calibrated:` to them. The figures are
affine in their parameters (a time is a fixed part plus a part scaled by the parameter),
so a Newton step lands on the fit: one run at the current values, one with each
parameter alone perturbed by 1 % (a figure may move with another experiment parameter's,
as the ESP32's total does with the desktop's software), and the linear system solved.
Steps repeat until the fit, rounded to the four decimals the platforms give, is the value
already there, or every figure is within 0.005 %. Values are written with four decimals,
the precision the platforms give them.

  scripts/calibrate.py [FOLDER...]          refit, print old -> new, rewrite the platform files
  scripts/calibrate.py --check [FOLDER...]  only say which figures are off their fit (exit 1 if any)
FOLDER: a reproduction folder inside this repository (default: every examples/*/ with a
reproduction.yaml).
Needs ./build/cosim (scripts/build.sh; $CALIBRATE_COSIM names another, for the tests).

The runs read a copy of configs/ and examples/ in a temporary folder, where the perturbed values go: a
cosim run beside it reads the tracked files, never a value 1 % off, and a killed refit
leaves the tree as it was. Only a refit that settled writes the tracked platform files."""
import json, os, re, shutil, signal, subprocess, sys, tempfile

import yaml

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
invoked_from = os.getcwd()
os.chdir(root)
cosim = os.path.abspath(os.environ.get("CALIBRATE_COSIM", "./build/cosim"))
# The copy of configs/ the runs read (main() makes it).
work = None


def copy_of(path):
    return os.path.join(work, path)
def refuse(message):
    """Bad input: one line, exit 2, as cosim's own."""
    print(message, file=sys.stderr)
    sys.exit(2)


def folders():
    named = [a for a in sys.argv[1:] if a != "--check"]
    if not named:
        named = sorted(os.path.join("examples", d) for d in os.listdir("examples")
                       if os.path.exists(os.path.join("examples", d, "reproduction.yaml")))
    out = []
    for d in named:
        rel = os.path.relpath(os.path.abspath(os.path.join(invoked_from, d)), root)
        if rel.startswith(".."):
            refuse(f"calibrate: {d}: outside this repository; the refit runs on a copy of the tree, so put the "
                   "folder inside it (examples/NAME)")
        if not os.path.exists(os.path.join(rel, "reproduction.yaml")):
            refuse(f"calibrate: {d}: no reproduction.yaml")
        out.append(rel)
    return out


def reproduction(folder):
    """(published {id: value}, runs {name: config}, sources {id: (run, pointer)})."""
    r = yaml.safe_load(open(os.path.join(folder, "reproduction.yaml")))
    pub_file = os.path.normpath(os.path.join(folder, r["published"]))
    published = {k: float(v["value"]) for k, v in yaml.safe_load(open(pub_file))["figures"].items()}
    runs = {k: os.path.normpath(os.path.join(folder, v)) for k, v in r["runs"].items()}
    sources = {}
    for fid, at in (r.get("figures") or {}).items():
        name, pointer = at.split(":", 1)
        if name in runs:
            sources[fid] = (name, pointer)
    return published, runs, sources


def at_pointer(doc, pointer):
    for part in pointer.split("/")[1:]:
        doc = doc[part.replace("~1", "/").replace("~0", "~")]
    return float(doc)


def calibrations(folder, published):
    """(file, line index of the value, figure id, value) for each parameter calibrated to
    one of the folder's figures."""
    found = []
    files = []
    for pdir in ("configs/platforms", folder):
        files += [os.path.join(pdir, n) for n in sorted(os.listdir(pdir))
                  if n.endswith(".yaml") and not n.startswith(".") and n != "reproduction.yaml"]
    for path in files:
        lines = open(path).read().split("\n")
        for i, line in enumerate(lines):
            m = re.match(r"\s+calibrated:\s*([A-Za-z0-9_.-]+)", line)
            if not m or m.group(1) not in published:
                continue
            # The value is the calibrated key's sibling just above it.
            for j in range(i - 1, max(i - 4, -1), -1):
                v = re.match(r"(\s+value:\s*)([-0-9.e]+)(.*)", lines[j])
                if v:
                    found.append((path, j, m.group(1), float(v.group(2))))
                    break
            else:
                sys.exit(f"calibrate: {path}:{i + 1}: no value: line above calibrated:")
    return found


def set_value(path, index, value, into=None):
    """Writes the value into the copy, or into `into`."""
    path = into or copy_of(path)
    lines = open(path).read().split("\n")
    v = re.match(r"(\s+value:\s*)([-0-9.e]+)(.*)", lines[index])
    lines[index] = f"{v.group(1)}{value:.4f}{v.group(3)}"
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(lines))
    os.replace(path + ".tmp", path)


def run(runs, sources, wanted):
    """The wanted figures' values: each run that reports one, run on the copy."""
    figures = {}
    for name in sorted({sources[f][0] for f in wanted}):
        # The full-size RTL check (accelerator.rtl_full_size) verifies the IP's model and
        # moves no figure; the fit runs a copy without it, beside the original so its
        # paths resolve.
        src = runs[name]
        text = "".join(l for l in open(src) if not re.match(r"\s+rtl_full_size:", l))
        copy = copy_of(os.path.join(os.path.dirname(src), f".calibrate-{os.path.basename(src)}"))
        with open(copy, "w") as f:
            f.write(text)
        out = os.path.join(work, "run")
        shutil.rmtree(out, ignore_errors=True)
        subprocess.run([cosim, "run", copy, "--out", out], check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        summary = json.load(open(os.path.join(out, "summary.json")))
        for f in wanted:
            if sources[f][0] == name:
                figures[f] = at_pointer(summary, sources[f][1])
    return figures


def refit():
    check = "--check" in sys.argv[1:]
    off = []
    for folder in folders():
        published, runs, sources = reproduction(folder)
        mine = calibrations(folder, published)
        if not mine:
            print(f"calibrate: {folder}: no parameter is calibrated to its figures; every figure is predicted",
                  file=sys.stderr)
            continue
        for _, _, fid, _ in mine:
            if fid not in sources:
                refuse(f"calibrate: {folder}: {fid} is calibrated but no run reports it (its reproduction.yaml's "
                       "figures)")
        paper = folder
        target = published
        values = {c[2]: c[3] for c in mine}
        old = dict(values)
        for _ in range(6):
            figs = run(runs, sources, list(values))
            off_fit = {fid: abs(figs[fid] / target[fid] - 1) for fid in values}
            if all(o < 5e-5 for o in off_fit.values()):
                step = dict(values)
            else:
                # A Newton step on the affine figures: perturb each parameter alone by 1 %
                # (one run each: a figure may move with another's parameter, as the ESP32's
                # total with the desktop's software), and solve the linear system.
                ids = list(values)
                jac = []
                for path, idx, fid, _ in mine:
                    set_value(path, idx, values[fid] * 1.01)
                    perturbed = run(runs, sources, list(values))
                    set_value(path, idx, values[fid])
                    jac.append([(perturbed[g] - figs[g]) / (values[fid] * 0.01) for g in ids])
                    if jac[-1][ids.index(fid)] == 0:
                        sys.exit(f"calibrate: {fid} does not move with its parameter ({path})")
                # jac[j][i]: d figure i / d parameter j; solve sum_j jac[j][i] d_j = target_i - fig_i.
                n = len(ids)
                a = [[jac[j][i] for j in range(n)] + [target[ids[i]] - figs[ids[i]]] for i in range(n)]
                for c in range(n):
                    piv = max(range(c, n), key=lambda r: abs(a[r][c]))
                    a[c], a[piv] = a[piv], a[c]
                    for r in range(n):
                        if r != c and a[c][c] != 0:
                            f = a[r][c] / a[c][c]
                            a[r] = [x - f * y for x, y in zip(a[r], a[c])]
                step = {ids[i]: float(f"{values[ids[i]] + a[i][n] / a[i][i]:.4f}") for i in range(n)}
            print(f"calibrate: {paper}: " + ", ".join(f"{fid} {values[fid]:.4f} -> {step[fid]:.4f} "
                  f"({100 * (figs[fid] / target[fid] - 1):+.3f} %)" for fid in values), file=sys.stderr)
            # Settled when the fit, at the platforms' precision, is the value already there,
            # or every figure is within 0.005 % of its published value.
            settled = all(step[fid] == values[fid] for fid in values) or all(o < 5e-5 for o in off_fit.values())
            if check or settled:
                for path, idx, fid, _ in mine:
                    set_value(path, idx, values[fid])
                if check and not settled:
                    off += [f"{fid}: {100 * (figs[fid] / target[fid] - 1):+.3f} %; its parameter would move "
                            f"{values[fid]:.4f} -> {step[fid]:.4f}" for fid in values
                            if step[fid] != values[fid] and abs(figs[fid] / target[fid] - 1) >= 5e-5]
                break
            values = step
            for path, idx, fid, _ in mine:
                set_value(path, idx, values[fid])
        else:
            sys.exit(f"calibrate: {paper}'s calibrations did not settle")
        rest = sorted(f for f in sources if f not in values)
        print(f"calibrate: {folder}: fitted to {', '.join(sorted(values))}; predicted: "
              f"{', '.join(rest) if rest else 'nothing else'}", file=sys.stderr)
        if not check:
            for path, idx, fid, _ in mine:
                set_value(path, idx, values[fid], into=path)
                print(f"{path}: {fid}: {old[fid]:.4f} -> {values[fid]:.4f}")
    for o in off:
        print("calibrate:", o)
    return 1 if off else 0


def main():
    global work
    # SIGTERM and SIGHUP unwind as an exit does, so that the copy goes with the process.
    for sig in (signal.SIGTERM, signal.SIGHUP):
        signal.signal(sig, lambda n, _: sys.exit(128 + n))
    with tempfile.TemporaryDirectory(prefix="calibrate-") as d:
        work = d
        shutil.copytree("configs", copy_of("configs"))
        shutil.copytree("examples", copy_of("examples"), ignore=shutil.ignore_patterns("*.cpp", "*.h"))
        for folder in folders():
            if not os.path.exists(copy_of(folder)):
                shutil.copytree(folder, copy_of(folder))
        status = refit()
    sys.exit(status)


main()
