#!/usr/bin/env bash
# Synthesises every kernel configuration the shipped experiments, sweeps and study use
# with yosys synth_xilinx, into results/resources/ (commit what it adds). Only what is
# missing for the current RTL (a kernel's file, what it includes and the rtl/ modules it
# instantiates) runs: an unchanged kernel takes no time, a changed float32 kernel a few
# minutes on this 2-core machine.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh >/dev/null
synth() { ./build/cosim synth "$@"; }
{ synth bs_kernel --family xc7; synth bs_kernel --family xc7 --param PIPELINE=1; } &
{
  synth og_kernel --family xc7
  synth pf_kernel --family xc7
  synth og_kernel --family xc7 --param FIXED=1
  synth og_kernel --family xc7 --param PIPELINE=1
  synth pf_kernel --family xc7 --param PIPELINE=1
  synth pf_kernel --family xc7 --param FIXED=1
  synth edt_kernel --family xc7 --param UNROLL=1
  synth edt_kernel --family xcup --param UNROLL=1
  synth edt_kernel --family xcup --param UNROLL=8
  synth edt_kernel --family xcup --param UNROLL=1 --param MERGE=1
  synth edt_kernel --family xcup --param UNROLL=8 --param MERGE=1
} &
wait
