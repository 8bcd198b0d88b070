#!/usr/bin/env python3
"""Refits every declared calibration to its figure, in place, after a change of the models
(a kernel's schedule, a mix table, a reading) moved the figures they were fitted to.

Each platform parameter with `calibrated: FIGURE_ID` (configs/platforms/*.yaml) is solved
so that its paper's experiment (p1: examples/cabanes2019/cabanes2019.yaml, p2:
nus2024.yaml) gives the published value (configs/published/PAPER.yaml). The figures are
affine in their parameters (a time is a fixed part plus a part scaled by the parameter),
so a Newton step lands on the fit: one run at the current values, one with each
parameter alone perturbed by 1 % (a figure may move with another experiment parameter's,
as the ESP32's total does with the desktop's software), and the linear system solved.
Steps repeat until the fit, rounded to the four decimals the platforms give, is the value
already there, or every figure is within 0.005 %. Values are written with four decimals,
the precision the platforms give them.

  scripts/calibrate.py            refit all, print old -> new, rewrite the platform files
  scripts/calibrate.py --check    only say which figures are off their fit (exit 1 if any)
Needs ./build/cosim (scripts/build.sh; $CALIBRATE_COSIM names another, for the tests).

The runs read a copy of configs/ and examples/ in a temporary folder, where the perturbed values go: a
cosim run beside it reads the tracked files, never a value 1 % off, and a killed refit
leaves the tree as it was. Only a refit that settled writes the tracked platform files."""
import json, os, re, shutil, signal, subprocess, sys, tempfile

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
os.chdir(root)
cosim = os.path.abspath(os.environ.get("CALIBRATE_COSIM", "./build/cosim"))
# The copy of configs/ the runs read (main() makes it).
work = None


def copy_of(path):
    return os.path.join(work, path)
experiments = {"p1": "examples/cabanes2019/cabanes2019.yaml", "p2": "examples/nus2024/nus2024.yaml"}
published_files = {"p1": "configs/published/cabanes2019.yaml", "p2": "configs/published/nus2024.yaml"}


def published(paper):
    out = {}
    for line in open(published_files[paper]):
        m = re.match(r"\s+(p[12]\.[a-z0-9_.]+):\s*\{value:\s*([-0-9.e]+)", line)
        if m:
            out[m.group(1)] = float(m.group(2))
    return out


def calibrations():
    """(file, line index of the value, figure id, value) for each calibrated parameter."""
    found = []
    pdir = "configs/platforms"
    for name in sorted(n for n in os.listdir(pdir) if n.endswith(".yaml") and not n.startswith(".")):
        path = os.path.join(pdir, name)
        lines = open(path).read().split("\n")
        for i, line in enumerate(lines):
            m = re.match(r"\s+calibrated:\s*(p[12]\.[a-z0-9_.]+)", line)
            if not m:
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


def run(paper):
    # The full-size RTL check (accelerator.rtl_full_size) verifies the IP's model and moves
    # no figure; the fit runs a copy without it, beside the original so its paths resolve.
    src = experiments[paper]
    text = "".join(l for l in open(src) if not re.match(r"\s+rtl_full_size:", l))
    copy = copy_of(os.path.join(os.path.dirname(src), f".calibrate-{os.path.basename(src)}"))
    with open(copy, "w") as f:
        f.write(text)
    out = os.path.join(work, "run")
    shutil.rmtree(out, ignore_errors=True)
    subprocess.run([cosim, "run", copy, "--out", out], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return json.load(open(os.path.join(out, "summary.json")))["figures"]


def refit():
    check = "--check" in sys.argv[1:]
    cals = calibrations()
    off = []
    for paper in sorted({c[2][:2] for c in cals}):
        mine = [c for c in cals if c[2][:2] == paper]
        target = published(paper)
        values = {c[2]: c[3] for c in mine}
        old = dict(values)
        for _ in range(6):
            figs = run(paper)
            off_fit = {fid: abs(figs[fid[3:]] / target[fid] - 1) for fid in values}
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
                    perturbed = run(paper)
                    set_value(path, idx, values[fid])
                    jac.append([(perturbed[g[3:]] - figs[g[3:]]) / (values[fid] * 0.01) for g in ids])
                    if jac[-1][ids.index(fid)] == 0:
                        sys.exit(f"calibrate: {fid} does not move with its parameter ({path})")
                # jac[j][i]: d figure i / d parameter j; solve sum_j jac[j][i] d_j = target_i - fig_i.
                n = len(ids)
                a = [[jac[j][i] for j in range(n)] + [target[ids[i]] - figs[ids[i][3:]]] for i in range(n)]
                for c in range(n):
                    piv = max(range(c, n), key=lambda r: abs(a[r][c]))
                    a[c], a[piv] = a[piv], a[c]
                    for r in range(n):
                        if r != c and a[c][c] != 0:
                            f = a[r][c] / a[c][c]
                            a[r] = [x - f * y for x, y in zip(a[r], a[c])]
                step = {ids[i]: float(f"{values[ids[i]] + a[i][n] / a[i][i]:.4f}") for i in range(n)}
            print(f"calibrate: {paper}: " + ", ".join(f"{fid} {values[fid]:.4f} -> {step[fid]:.4f} "
                  f"({100 * (figs[fid[3:]] / target[fid] - 1):+.3f} %)" for fid in values), file=sys.stderr)
            # Settled when the fit, at the platforms' precision, is the value already there,
            # or every figure is within 0.005 % of its published value.
            settled = all(step[fid] == values[fid] for fid in values) or all(o < 5e-5 for o in off_fit.values())
            if check or settled:
                for path, idx, fid, _ in mine:
                    set_value(path, idx, values[fid])
                if check and not settled:
                    off += [f"{fid}: {100 * (figs[fid[3:]] / target[fid] - 1):+.3f} %; its parameter would move "
                            f"{values[fid]:.4f} -> {step[fid]:.4f}" for fid in values
                            if step[fid] != values[fid] and abs(figs[fid[3:]] / target[fid] - 1) >= 5e-5]
                break
            values = step
            for path, idx, fid, _ in mine:
                set_value(path, idx, values[fid])
        else:
            sys.exit(f"calibrate: {paper}'s calibrations did not settle")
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
        status = refit()
    sys.exit(status)


main()
