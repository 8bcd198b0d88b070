# The targets the mix tables are measured for (sourced by measure-mixes.sh and
# measure-loop.sh): each table's compiler, flags, QEMU and plugin arch, and what it is.
# name: compiler, flags, QEMU, plugin arch, target description
declare -A cxx=([armhf-a9-gcc12-O2]=arm-linux-gnueabihf-g++ [aarch64-a53-gcc12-O2]=aarch64-linux-gnu-g++
                [x86_64-gcc12-O2]=g++ [x86_64-gcc12-O0]=g++)
declare -A opt=([armhf-a9-gcc12-O2]=-O2 [aarch64-a53-gcc12-O2]=-O2 [x86_64-gcc12-O2]=-O2 [x86_64-gcc12-O0]=-O0)
declare -A emu=([armhf-a9-gcc12-O2]=qemu-arm [aarch64-a53-gcc12-O2]=qemu-aarch64 [x86_64-gcc12-O2]=qemu-x86_64
                [x86_64-gcc12-O0]=qemu-x86_64)
declare -A parch=([armhf-a9-gcc12-O2]=arm [aarch64-a53-gcc12-O2]=aarch64 [x86_64-gcc12-O2]=x86_64 [x86_64-gcc12-O0]=x86_64)
declare -A what=([armhf-a9-gcc12-O2]="arm-linux-gnueabihf, Debian's defaults (ARMv7-A, Thumb-2, VFPv3-D16, hard float), for the ZedBoard's Cortex-A9"
                 [aarch64-a53-gcc12-O2]="aarch64-linux-gnu, Debian's defaults (ARMv8-A), for the KV260's Cortex-A53"
                 [x86_64-gcc12-O2]="x86_64-linux-gnu, Debian's defaults (x86-64 baseline, SSE2), for the desktop"
                 [x86_64-gcc12-O0]="x86_64-linux-gnu, Debian's defaults, unoptimised, for the desktop")
# The project's one float rule: no contraction into fused multiply-adds, so that every
# target rounds as the host build does (the arm tests compare their outputs).
common="-std=c++17 -ffp-contract=off -Wno-psabi -DFMT_HEADER_ONLY -I$root -I$root/$work/inc"
