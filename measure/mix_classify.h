/* The instruction classifier of the mix measurement: one line of QEMU's disassembly in,
 * the operations it stands for out, by class (models/cpu_cost.h's COSIM_INSN_CLASSES).
 * Shared by measure/mix_plugin.c (C, QEMU's plugin) and tests/mix_classify_test.cpp (C++,
 * which checks it on instruction texts QEMU printed), so it is a header of static
 * functions that compile as either language.
 *
 * What QEMU prints: Debian's qemu-user links Capstone (libcapstone4) and QEMU asks it for
 * AT&T syntax on x86 (`movq %rsp, %rdi`, `imull`, `(%rax)` for memory); a Capstone built
 * without AT&T prints Intel syntax (`mov rdi, rsp`, `qword ptr [rax]`), which is read too.
 * Arm and AArch64 print in their one syntax (UAL for A32/T32).
 *
 * What counts: a class counts operations, not instructions. Each memory access that an
 * instruction makes is a load or a store, and what it computes besides is its own class:
 *   - x86 `addl $1, (%rax)` (read-modify-write) is a load, a store and an int_alu;
 *     `cmpl $0, (%rax)` a load and an int_alu; `movl %eax, (%rdx)` a store and nothing
 *     else; `movss 4(%rcx), %xmm1` a load and nothing else; `divss 8(%rcx), %xmm1` a load
 *     and an fdiv.
 *   - A stack access is a memory access: push a store, pop a load, x86 call a branch and
 *     a store (the return address), x86 ret a branch and a load, leave a load and an
 *     int_alu; Arm `pop {r4, pc}` and `ldm sp!, {.., pc}` a load and a branch; `tbb`/`tbh`
 *     (which read their table) a load and a branch.
 *   - x86 string instructions count their element's accesses (movs: load and store, stos:
 *     store, lods: load, cmps: two loads and an int_alu, scas: a load and an int_alu). With
 *     a rep prefix QEMU runs one element per pass through the instruction, each pass an
 *     execution of its translation block, so a rep counts per element.
 *   - Hints and the instructions whose cost is not a core pipeline's (nop, prefetch, pld,
 *     endbr64, barriers, system calls, cpuid) are `other`, and a nop's or a prefetch's
 *     address operand is no access.
 *   - An Arm/AArch64 vector load or store (vld1, ld1 {v0.16b}) is a load or a store; the
 *     rest of NEON is simd.
 */
#ifndef COSIM_MEASURE_MIX_CLASSIFY_H
#define COSIM_MEASURE_MIX_CLASSIFY_H

#include <ctype.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

/* Must list the classes in the order of COSIM_INSN_CLASSES (models/cpu_cost.h); the test
 * checks it. */
enum { MIX_INT_ALU, MIX_INT_MUL, MIX_INT_DIV, MIX_BRANCH, MIX_LOAD, MIX_STORE, MIX_FADD, MIX_FADD_D,
       MIX_FMUL, MIX_FMUL_D, MIX_FDIV, MIX_FDIV_D, MIX_FSQRT, MIX_FSQRT_D, MIX_FCMP, MIX_FCVT, MIX_FMOV,
       MIX_SIMD, MIX_OTHER, MIX_CLASSES };
static const char* const mix_class_names[MIX_CLASSES] = {
    "int_alu", "int_mul", "int_div", "branch", "load", "store", "fadd", "fadd_d", "fmul", "fmul_d",
    "fdiv", "fdiv_d", "fsqrt", "fsqrt_d", "fcmp", "fcvt", "fmov", "simd", "other"};

enum mix_isa { MIX_ARM, MIX_AARCH64, MIX_X86_64 };

static int mix_starts(const char* s, const char* p) { return strncmp(s, p, strlen(p)) == 0; }
static int mix_ends(const char* s, const char* p) {
  const size_t n = strlen(s), k = strlen(p);
  return n >= k && strcmp(s + n - k, p) == 0;
}
static int mix_in_list(const char* m, const char* const* list) {
  for (; *list; ++list)
    if (!strcmp(m, *list)) return 1;
  return 0;
}

/* The mnemonic (lower case, up to the first blank) and the operand text after it. */
static const char* mix_split(const char* dis, char* mn, size_t cap) {
  size_t i = 0;
  while (*dis && isspace((unsigned char)*dis)) ++dis;
  while (dis[i] && !isspace((unsigned char)dis[i]) && i + 1 < cap) {
    mn[i] = (char)tolower((unsigned char)dis[i]);
    ++i;
  }
  mn[i] = 0;
  const char* o = dis + i;
  while (*o && !isspace((unsigned char)*o)) ++o; /* a mnemonic longer than cap */
  while (*o && isspace((unsigned char)*o)) ++o;
  return o;
}

/* ---- A32/T32 (Debian's armhf GCC emits Thumb-2) ------------------------------------ */

static const char* const mix_arm_conds[] = {"eq", "ne", "cs", "hs", "cc", "lo", "mi", "pl", "vs",
                                            "vc", "hi", "ls", "ge", "lt", "gt", "le", "al", 0};

/* m is `base` or `base` with a condition code after it (in an IT block: bxeq, poplo). */
static int mix_arm_is(const char* m, const char* base) {
  const size_t k = strlen(base);
  if (strncmp(m, base, k) != 0) return 0;
  return m[k] == 0 || (strlen(m + k) == 2 && mix_in_list(m + k, mix_arm_conds));
}

/* Does the register list or destination name pc? */
static int mix_arm_writes_pc(const char* ops) {
  const char* p = ops;
  while ((p = strstr(p, "pc")) != 0) {
    const int before = p == ops || !isalnum((unsigned char)p[-1]);
    const int after = !isalnum((unsigned char)p[2]);
    if (before && after) return 1;
    p += 2;
  }
  return 0;
}

static void mix_arm(const char* mn, const char* ops, uint32_t* counts) {
  char base[32];
  snprintf(base, sizeof base, "%s", mn);
  char* dot = strchr(base, '.');
  const int f64 = strstr(mn, ".f64") != 0 && !mix_starts(mn, "vcvt");
  const int fp = strstr(mn, ".f32") != 0 || strstr(mn, ".f64") != 0;
  if (dot && (!strcmp(dot, ".w") || !strcmp(dot, ".n"))) *dot = 0;
  if (mix_arm_is(base, "b") || mix_arm_is(base, "bl") || mix_arm_is(base, "blx") || mix_arm_is(base, "bx") ||
      !strcmp(base, "cbz") || !strcmp(base, "cbnz")) {
    counts[MIX_BRANCH]++;
    return;
  }
  if (!strcmp(base, "tbb") || !strcmp(base, "tbh")) { /* a table read and a branch */
    counts[MIX_LOAD]++;
    counts[MIX_BRANCH]++;
    return;
  }
  if (mix_starts(base, "it") || mix_starts(base, "nop") || !strcmp(base, "pld") || !strcmp(base, "pli") ||
      !strcmp(base, "dmb") || !strcmp(base, "dsb") || !strcmp(base, "isb") || !strcmp(base, "svc") ||
      !strcmp(base, "vmsr") || !strcmp(base, "mcr") || !strcmp(base, "mrc")) {
    counts[MIX_OTHER]++;
    return;
  }
  if (base[0] == 'v') {
    int c = MIX_SIMD;
    if (mix_starts(base, "vldr") || mix_starts(base, "vldm") || mix_starts(base, "vpop") || mix_starts(base, "vld"))
      c = MIX_LOAD;
    else if (mix_starts(base, "vstr") || mix_starts(base, "vstm") || mix_starts(base, "vpush") || mix_starts(base, "vst"))
      c = MIX_STORE;
    /* vmrs APSR_nzcv, fpscr moves a compare's flags: counted with the compare it ends. */
    else if (mix_starts(base, "vmrs") || mix_starts(base, "vcmp")) c = MIX_FCMP;
    else if (mix_starts(base, "vcvt")) c = MIX_FCVT;
    else if (mix_starts(base, "vmov") || mix_starts(base, "vneg") || mix_starts(base, "vabs")) c = fp || !dot ? MIX_FMOV : MIX_SIMD;
    else if (!fp) c = MIX_SIMD;
    else if (mix_starts(base, "vadd") || mix_starts(base, "vsub") || mix_starts(base, "vmax") || mix_starts(base, "vmin"))
      c = f64 ? MIX_FADD_D : MIX_FADD;
    else if (mix_starts(base, "vmul") || mix_starts(base, "vnmul") || mix_starts(base, "vmla") || mix_starts(base, "vmls") ||
             mix_starts(base, "vnml") || mix_starts(base, "vfma") || mix_starts(base, "vfms") || mix_starts(base, "vfnm"))
      c = f64 ? MIX_FMUL_D : MIX_FMUL;
    else if (mix_starts(base, "vdiv")) c = f64 ? MIX_FDIV_D : MIX_FDIV;
    else if (mix_starts(base, "vsqrt")) c = f64 ? MIX_FSQRT_D : MIX_FSQRT;
    counts[c]++;
    return;
  }
  if (mix_starts(base, "ldr") || mix_starts(base, "ldm") || mix_starts(base, "pop")) {
    counts[MIX_LOAD]++;
    /* ldr pc, [..] and a register list with pc (pop {r4, pc}): a return or a jump too. */
    if (mix_starts(base, "ldr") ? mix_starts(ops, "pc,") : mix_arm_writes_pc(ops)) counts[MIX_BRANCH]++;
    return;
  }
  if (mix_starts(base, "str") || mix_starts(base, "stm") || mix_starts(base, "push")) {
    counts[MIX_STORE]++;
    return;
  }
  if (mix_starts(base, "sdiv") || mix_starts(base, "udiv")) {
    counts[MIX_INT_DIV]++;
    return;
  }
  if (mix_starts(base, "mul") || mix_starts(base, "mla") || mix_starts(base, "mls") || mix_starts(base, "smul") ||
      mix_starts(base, "umul") || mix_starts(base, "smla") || mix_starts(base, "umla") || mix_starts(base, "smmul") ||
      mix_starts(base, "smmla") || mix_starts(base, "smmls") || mix_starts(base, "umaal")) {
    counts[MIX_INT_MUL]++;
    return;
  }
  /* A data-processing instruction that writes pc (mov pc, lr) is a jump. */
  counts[mix_starts(ops, "pc,") ? MIX_BRANCH : MIX_INT_ALU]++;
}

/* ---- AArch64 ----------------------------------------------------------------------- */

/* The first operand names the precision of a scalar FP instruction (s: single, d: double);
 * a vector arrangement (v0.4s) makes it SIMD. */
static int mix_a64_fp(const char* ops, int single, int dbl) {
  if (ops[0] == 'd') return dbl;
  if (ops[0] == 's' || ops[0] == 'h') return single;
  return MIX_SIMD;
}

static int mix_aarch64_class(const char* mn, const char* ops) {
  static const char* const branches[] = {"b", "bl", "br", "blr", "ret", "cbz", "cbnz", "tbz", "tbnz", 0};
  static const char* const others[] = {"nop", "hint", "prfm", "prfum", "dmb", "dsb", "isb", "svc", "mrs", "msr", "yield", 0};
  if (mix_in_list(mn, branches) || mix_starts(mn, "b.")) return MIX_BRANCH;
  if (mix_in_list(mn, others) || mn[0] == '.') return MIX_OTHER;
  /* dc zva zeroes a cache line: a store. */
  if (!strcmp(mn, "dc")) return mix_starts(ops, "zva") ? MIX_STORE : MIX_OTHER;
  if (mix_starts(mn, "ld")) return MIX_LOAD;
  if (mix_starts(mn, "st")) return MIX_STORE;
  if (!strcmp(mn, "sdiv") || !strcmp(mn, "udiv")) return MIX_INT_DIV;
  if (!strcmp(mn, "mul") || !strcmp(mn, "madd") || !strcmp(mn, "msub") || !strcmp(mn, "mneg") ||
      mix_starts(mn, "smul") || mix_starts(mn, "umul") || mix_starts(mn, "smadd") || mix_starts(mn, "umadd") ||
      mix_starts(mn, "smsub") || mix_starts(mn, "umsub") || mix_starts(mn, "smneg") || mix_starts(mn, "umneg"))
    return strchr(ops, '.') ? MIX_SIMD : MIX_INT_MUL;
  if (mn[0] == 'f') {
    if (mix_starts(mn, "fcmp") || mix_starts(mn, "fccmp")) return MIX_FCMP;
    if (mix_starts(mn, "fcvt") || mix_starts(mn, "frint")) return MIX_FCVT;
    if (!strcmp(mn, "fmov") || !strcmp(mn, "fneg") || !strcmp(mn, "fabs") || !strcmp(mn, "fcsel"))
      return strchr(ops, '.') ? MIX_SIMD : MIX_FMOV;
    if (!strcmp(mn, "fadd") || !strcmp(mn, "fsub") || mix_starts(mn, "fmax") || mix_starts(mn, "fmin") ||
        !strcmp(mn, "fabd"))
      return mix_a64_fp(ops, MIX_FADD, MIX_FADD_D);
    if (!strcmp(mn, "fmul") || !strcmp(mn, "fnmul") || !strcmp(mn, "fmadd") || !strcmp(mn, "fmsub") ||
        !strcmp(mn, "fnmadd") || !strcmp(mn, "fnmsub"))
      return mix_a64_fp(ops, MIX_FMUL, MIX_FMUL_D);
    if (!strcmp(mn, "fdiv")) return mix_a64_fp(ops, MIX_FDIV, MIX_FDIV_D);
    if (!strcmp(mn, "fsqrt")) return mix_a64_fp(ops, MIX_FSQRT, MIX_FSQRT_D);
    return MIX_SIMD;
  }
  if (!strcmp(mn, "scvtf") || !strcmp(mn, "ucvtf")) return ops[0] == 'v' ? MIX_SIMD : MIX_FCVT;
  if (strchr(ops, '.') && ops[0] == 'v') return MIX_SIMD; /* add v0.4s, ... */
  if (strchr("bhsdq", ops[0]) && isdigit((unsigned char)ops[1])) return MIX_SIMD; /* sshr d3, d0, #4 */
  if (!strcmp(mn, "dup") || !strcmp(mn, "ins") || !strcmp(mn, "umov") || !strcmp(mn, "smov") || !strcmp(mn, "movi") ||
      !strcmp(mn, "mvni"))
    return MIX_SIMD;
  return MIX_INT_ALU;
}

/* ---- x86-64 ------------------------------------------------------------------------ */

/* The operands, split at the commas outside parentheses and brackets. */
typedef struct {
  int n;
  char text[4][64];
} mix_x86_operands;

static void mix_x86_split_operands(const char* ops, mix_x86_operands* out) {
  int depth = 0;
  size_t len = 0;
  out->n = 0;
  if (!*ops) return;
  for (const char* p = ops;; ++p) {
    if (*p == '(' || *p == '[') ++depth;
    if (*p == ')' || *p == ']') --depth;
    if (!*p || (*p == ',' && depth == 0)) {
      if (out->n < 4) {
        char* t = out->text[out->n];
        t[len < 63 ? len : 63] = 0;
        while (*t == ' ') memmove(t, t + 1, strlen(t));
        ++out->n;
      }
      len = 0;
      if (!*p) break;
      continue;
    }
    if (out->n < 4 && len < 63) out->text[out->n][len] = *p;
    ++len;
  }
}

/* An operand that names memory. AT&T: a base/index in parentheses, a segment override
 * (%fs:0x28), or a bare address (neither a %register nor a $immediate); Intel: brackets. */
static int mix_x86_is_memory(const char* o, int att) {
  if (*o == '*') ++o; /* an indirect jump's or call's target */
  if (!att) return strchr(o, '[') != 0;
  if (strchr(o, '(') || strchr(o, ':')) return 1;
  return *o && *o != '%' && *o != '$';
}

/* m is `base` or `base` with an AT&T operand-size suffix (addl, imulq, retq). (Which
 * syntax cannot be told from an instruction without operands; no Intel mnemonic of the
 * bases asked for ends so.) */
static int mix_x86_is(const char* m, const char* base, int att) {
  const size_t k = strlen(base);
  (void)att;
  if (strncmp(m, base, k) != 0) return 0;
  return m[k] == 0 || (m[k + 1] == 0 && strchr("bwlq", m[k]));
}

static void mix_x86(const char* mn_in, const char* ops_in, uint32_t* counts) {
  char mn[32];
  snprintf(mn, sizeof mn, "%s", mn_in);
  const char* ops = ops_in;
  /* Prefixes print as words before the mnemonic: rep stosq, lock cmpxchgl. */
  static const char* const prefixes[] = {"rep", "repe", "repz", "repne", "repnz", "lock", "notrack", "bnd", "data16", 0};
  while (mix_in_list(mn, prefixes) && *ops) ops = mix_split(ops, mn, sizeof mn);

  mix_x86_operands o;
  mix_x86_split_operands(ops, &o);
  /* AT&T names registers with %, immediates with $, indirect targets with *; Intel with
   * none of them (an AT&T instruction whose one operand is a bare address, incl 0x4c6e30,
   * would read as Intel's immediate: GCC's x86-64 code addresses through %rip). */
  const int att = strchr(ops, '%') != 0 || strchr(ops, '$') != 0 || strchr(ops, '(') != 0 || ops[0] == '*';
  /* A jump's or call's operand is memory only when indirect through it (AT&T: *8(%rax);
   * Intel: qword ptr [rax + 8]); jmp 0x401840 names its target. */
  const int transfer = mn[0] == 'j' || mix_starts(mn, "loop") || mix_x86_is(mn, "call", att);
  int mem[4] = {0, 0, 0, 0}, any_mem = 0, vector = 0;
  for (int i = 0; i < o.n; ++i) {
    mem[i] = (!transfer || !att || o.text[i][0] == '*') && mix_x86_is_memory(o.text[i], att);
    any_mem |= mem[i];
    vector |= strstr(o.text[i], "xmm") != 0 || strstr(o.text[i], "ymm") != 0 || strstr(o.text[i], "zmm") != 0;
  }
  const int dest = o.n == 0 ? -1 : att ? o.n - 1 : 0;
  const char* m = mn[0] == 'v' && !mix_starts(mn, "verr") ? mn + 1 : mn; /* VEX forms: vaddsd */

  /* No access, whatever the operands say. */
  if (mix_starts(mn, "nop") || mix_starts(mn, "prefetch") || mix_starts(mn, "endbr") || !strcmp(mn, "pause") ||
      mix_ends(mn, "fence") || !strcmp(mn, "cpuid") || !strcmp(mn, "syscall") || !strcmp(mn, "xgetbv") ||
      !strcmp(mn, "rdtsc") || !strcmp(mn, "vzeroupper") || !strcmp(mn, "ud2") || !strcmp(mn, "hlt")) {
    counts[MIX_OTHER]++;
    return;
  }
  if (mix_x86_is(mn, "lea", att)) {
    counts[MIX_INT_ALU]++;
    return;
  }
  /* String instructions: their element's accesses (see the header's comment). */
  if (!vector && strlen(mn) == 5 && strchr("bwdlq", mn[4]) &&
      (mix_starts(mn, "movs") || mix_starts(mn, "stos") || mix_starts(mn, "lods") || mix_starts(mn, "cmps") ||
       mix_starts(mn, "scas"))) {
    if (mix_starts(mn, "movs")) {
      counts[MIX_LOAD]++;
      counts[MIX_STORE]++;
    } else if (mix_starts(mn, "stos")) {
      counts[MIX_STORE]++;
    } else if (mix_starts(mn, "lods")) {
      counts[MIX_LOAD]++;
    } else {
      counts[MIX_LOAD] += mix_starts(mn, "cmps") ? 2 : 1;
      counts[MIX_INT_ALU]++;
    }
    return;
  }
  /* Stack and control transfers. */
  if (mix_x86_is(mn, "push", att)) {
    counts[MIX_STORE]++;
    if (any_mem) counts[MIX_LOAD]++;
    return;
  }
  if (mix_x86_is(mn, "pop", att)) {
    counts[MIX_LOAD]++;
    if (any_mem) counts[MIX_STORE]++;
    return;
  }
  if (mix_x86_is(mn, "call", att) || mix_x86_is(mn, "ret", att)) {
    counts[MIX_BRANCH]++;
    counts[mn[0] == 'c' ? MIX_STORE : MIX_LOAD]++;
    if (mn[0] == 'c' && any_mem) counts[MIX_LOAD]++; /* callq *8(%rax): the target read */
    return;
  }
  if (mn[0] == 'j' || mix_starts(mn, "loop")) {
    counts[MIX_BRANCH]++;
    if (any_mem) counts[MIX_LOAD]++;
    return;
  }
  if (mix_x86_is(mn, "leave", att)) {
    counts[MIX_LOAD]++;
    counts[MIX_INT_ALU]++;
    return;
  }

  /* Moves: with a memory operand, only the access. */
  const int move = (mix_starts(m, "mov") && !mix_starts(m, "movmsk")) || mix_starts(m, "lddqu") ||
                   mix_starts(m, "broadcast") || mix_starts(m, "pbroadcast");
  /* Memory accesses of the rest: a memory source is read; a memory destination is read
   * (unless the instruction only writes it), written (unless it only reads it). */
  const int reads_dest_only = mix_x86_is(mn, "cmp", att) || mix_x86_is(mn, "test", att) || mix_x86_is(mn, "bt", att) ||
                              mix_starts(m, "ucomis") || mix_starts(m, "comis") || mix_starts(m, "ptest") ||
                              /* one operand: the source of mul, imul, div, idiv */
                              (o.n == 1 && (mix_x86_is(mn, "mul", att) || mix_x86_is(mn, "imul", att) ||
                                            mix_x86_is(mn, "div", att) || mix_x86_is(mn, "idiv", att)));
  const int writes_dest_only = move || mix_starts(mn, "set") || mix_starts(m, "extract") || mix_starts(m, "pextr") ||
                               mix_starts(mn, "fnst") || mix_starts(mn, "fst") || mix_starts(m, "stmxcsr");
  for (int i = 0; i < o.n; ++i) {
    if (!mem[i]) continue;
    if (i != dest) {
      counts[MIX_LOAD]++;
      continue;
    }
    if (!writes_dest_only) counts[MIX_LOAD]++;
    if (!reads_dest_only) counts[MIX_STORE]++;
  }
  if (move && any_mem) return;

  int c = MIX_INT_ALU;
  const size_t n = strlen(m);
  const int ss = n > 2 && !strcmp(m + n - 2, "ss"), sd = n > 2 && !strcmp(m + n - 2, "sd");
  if (mix_x86_is(mn, "imul", att) || mix_x86_is(mn, "mul", att) || !strcmp(mn, "mulx")) c = MIX_INT_MUL;
  else if (mix_x86_is(mn, "idiv", att) || mix_x86_is(mn, "div", att)) c = MIX_INT_DIV;
  else if (mix_starts(mn, "stmxcsr") || mix_starts(mn, "vstmxcsr") || mix_starts(mn, "ldmxcsr") ||
           mix_starts(mn, "vldmxcsr") || mix_starts(mn, "fnst") || mix_starts(mn, "fldcw"))
    c = MIX_OTHER;
  else if (mix_starts(m, "ucomis") || mix_starts(m, "comis") || ((mix_starts(m, "cmp")) && (ss || sd))) c = MIX_FCMP;
  else if (mix_starts(m, "cvt") || mix_starts(m, "round")) c = MIX_FCVT;
  else if ((mix_starts(m, "add") || mix_starts(m, "sub") || mix_starts(m, "max") || mix_starts(m, "min")) && (ss || sd))
    c = sd ? MIX_FADD_D : MIX_FADD;
  else if ((mix_starts(m, "mul") || mix_starts(m, "fmadd") || mix_starts(m, "fmsub") || mix_starts(m, "fnmadd") ||
            mix_starts(m, "fnmsub")) &&
           (ss || sd))
    c = sd ? MIX_FMUL_D : MIX_FMUL;
  else if (mix_starts(m, "div") && (ss || sd)) c = sd ? MIX_FDIV_D : MIX_FDIV;
  else if (mix_starts(m, "sqrt") && (ss || sd)) c = sd ? MIX_FSQRT_D : MIX_FSQRT;
  else if (vector && (move || mix_starts(m, "xorp") || mix_starts(m, "andp") || mix_starts(m, "orp") ||
                      mix_starts(m, "andnp") || mix_starts(m, "unpck") || mix_starts(m, "shufp") ||
                      mix_starts(m, "pxor") || mix_starts(m, "movmsk")))
    c = MIX_FMOV; /* register moves, sign and zeroing idioms of scalar FP code */
  else if (vector || m[0] == 'p') c = MIX_SIMD;
  counts[c]++;
}

/* Adds the operations of one disassembled instruction to counts. */
static void mix_classify(enum mix_isa isa, const char* disas, uint32_t* counts) {
  char mn[32];
  const char* ops = mix_split(disas, mn, sizeof mn);
  if (isa == MIX_ARM) mix_arm(mn, ops, counts);
  else if (isa == MIX_AARCH64) counts[mix_aarch64_class(mn, ops)]++;
  else mix_x86(mn, ops, counts);
}

#endif
