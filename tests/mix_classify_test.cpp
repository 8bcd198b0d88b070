// The mix measurement's instruction classifier (measure/mix_classify.h, compiled into
// measure/mix_plugin.c) on instruction texts as QEMU prints them: each line below is one
// that Debian's qemu-user 7.2 printed (-d in_asm, the disassembler the plugin calls)
// while running measure/mix_probe.cpp built as scripts/measure-mixes.sh builds it. The
// x86 lines are in AT&T syntax, which QEMU asks Capstone for; beside each, the same bytes
// in Capstone's Intel syntax (what a Capstone without AT&T prints), which must count alike.
#include <gtest/gtest.h>

#include <string>

#include "measure/mix_classify.h"
#include "models/cpu_cost.h"

namespace {

// The operations of one instruction, by class name in the classes' order, blank-separated.
std::string classes_of(mix_isa isa, const char* text) {
  uint32_t counts[MIX_CLASSES] = {};
  mix_classify(isa, text, counts);
  std::string out;
  for (int k = 0; k < MIX_CLASSES; ++k)
    for (uint32_t i = 0; i < counts[k]; ++i) out += (out.empty() ? "" : " ") + std::string(mix_class_names[k]);
  return out;
}

struct Case {
  const char* text;
  const char* classes;
};
struct X86Case {
  const char* att;
  const char* intel;
  const char* classes;
};

}  // namespace

TEST(MixClassify, ClassesAreTheCostModelsInItsOrder) {
  ASSERT_EQ(size_t(MIX_CLASSES), models::kInsnClasses);
  for (size_t k = 0; k < models::kInsnClasses; ++k) EXPECT_EQ(mix_class_names[k], models::kInsnClassNames[k]);
}

TEST(MixClassify, X86InBothSyntaxes) {
  const X86Case cases[] = {
      // Moves: a register move is an int_alu; with memory only the access.
      {"movq     %rbx, %rdi", "mov rdi, rbx", "int_alu"},
      {"movq     (%rdi), %rsi", "mov rsi, qword ptr [rdi]", "load"},
      {"movq     %rsi, (%rdi)", "mov qword ptr [rdi], rsi", "store"},
      {"movslq   (%rdx), %r11", "movsxd r11, dword ptr [rdx]", "load"},
      {"movzbl   (%r8), %r8d", "movzx r8d, byte ptr [r8]", "load"},
      {"movb     $0, (%rdx, %rax)", "mov byte ptr [rdx + rax], 0", "store"},
      {"movabsq  $0x1fffffffffffffff, %rsi", "movabs rsi, 0x1fffffffffffffff", "int_alu"},
      {"leaq     (%rdi, %rcx, 4), %rsi", "lea rsi, [rdi + rcx*4]", "int_alu"},
      // The stack and control transfers.
      {"pushq    %r13", "push r13", "store"},
      {"popq     %rbx", "pop rbx", "load"},
      {"pushq    $0", "push 0", "store"},
      {"retq", "ret", "branch load"},
      {"callq    0x42c3b0", "call 0x42c3b0", "branch store"},
      {"callq    *(%rax)", "call qword ptr [rax]", "branch load store"},
      {"jmpq     *%rax", "jmp rax", "branch"},
      {"jmpq     *(%rax, %rdx, 8)", "jmp qword ptr [rax + rdx*8]", "branch load"},
      {"jne      0x40a4f3", "jne 0x40a4f3", "branch"},
      // Arithmetic with memory: read-modify-write, read only.
      {"addl     $0x30, %eax", "add eax, 0x30", "int_alu"},
      {"addq     $1, 8(%rsp)", "add qword ptr [rsp + 8], 1", "int_alu load store"},
      {"addl     %eax, (%rsi)", "add dword ptr [rsi], eax", "int_alu load store"},
      {"cmpb     $0, (%rdi)", "cmp byte ptr [rdi], 0", "int_alu load"},
      {"cmpb     $0, %fs:0xffffffffffffffe0", "cmp byte ptr fs:[0xffffffffffffffe0], 0", "int_alu load"},
      {"cmpq     (%rax), %rdx", "cmp rdx, qword ptr [rax]", "int_alu load"},
      {"cmoveq   (%rsp), %rax", "cmove rax, qword ptr [rsp]", "int_alu load"},
      {"setne    %dl", "setne dl", "int_alu"},
      {"lock cmpxchgl %edx, 0x1318ef(%rip)", "lock cmpxchg dword ptr [rip + 0x1318ef], edx", "int_alu load store"},
      {"xchgl    %eax, 0x1318b5(%rip)", "xchg dword ptr [rip + 0x1318b5], eax", "int_alu load store"},
      // Multiplies and divides.
      {"imull    $0x5f5e100, %esi, %eax", "imul eax, esi, 0x5f5e100", "int_mul"},
      {"imulq    %rsi, %rax", "imul rax, rsi", "int_mul"},
      {"mulq     %rcx", "mul rcx", "int_mul"},
      {"divq     %rcx", "div rcx", "int_div"},
      {"idivq    %r10", "idiv r10", "int_div"},
      // String instructions: per element.
      {"rep stosq %rax, (%rdi)", "rep stosq qword ptr [rdi], rax", "store"},
      {"rep movsq (%rsi), (%rdi)", "rep movsq qword ptr [rdi], qword ptr [rsi]", "load store"},
      // Scalar FP (SSE and VEX).
      {"movss    (%rdx, %rax, 4), %xmm0", "movss xmm0, dword ptr [rdx + rax*4]", "load"},
      {"movss    %xmm0, (%rcx, %rbp)", "movss dword ptr [rcx + rbp], xmm0", "store"},
      {"movsd    (%r12), %xmm7", "movsd xmm7, qword ptr [r12]", "load"},
      {"movaps   %xmm0, (%rsp)", "movaps xmmword ptr [rsp], xmm0", "store"},
      {"movq     %xmm0, 0x3c(%rsp)", "movq qword ptr [rsp + 0x3c], xmm0", "store"},
      {"movd     %edi, %xmm0", "movd xmm0, edi", "fmov"},
      {"pxor     %xmm0, %xmm0", "pxor xmm0, xmm0", "fmov"},
      {"andpd    0x1b5402(%rip), %xmm1", "andpd xmm1, xmmword ptr [rip + 0x1b5402]", "load fmov"},
      {"addss    %xmm1, %xmm0", "addss xmm0, xmm1", "fadd"},
      {"addsd    8(%rbp), %xmm0", "addsd xmm0, qword ptr [rbp + 8]", "load fadd_d"},
      {"subsd    %xmm2, %xmm4", "subsd xmm4, xmm2", "fadd_d"},
      {"mulss    %xmm0, %xmm3", "mulss xmm3, xmm0", "fmul"},
      {"mulsd    0x1c65a0(%rip), %xmm0", "mulsd xmm0, qword ptr [rip + 0x1c65a0]", "load fmul_d"},
      {"vfmadd132sd %xmm7, %xmm3, %xmm2", "vfmadd132sd xmm2, xmm3, xmm7", "fmul_d"},
      {"divss    8(%r15), %xmm0", "divss xmm0, dword ptr [r15 + 8]", "load fdiv"},
      {"divsd    %xmm2, %xmm0", "divsd xmm0, xmm2", "fdiv_d"},
      {"sqrtss   %xmm0, %xmm0", "sqrtss xmm0, xmm0", "fsqrt"},
      {"sqrtsd   %xmm0, %xmm0", "sqrtsd xmm0, xmm0", "fsqrt_d"},
      {"ucomiss  %xmm0, %xmm0", "ucomiss xmm0, xmm0", "fcmp"},
      {"comisd   (%rsp), %xmm7", "comisd xmm7, xmmword ptr [rsp]", "load fcmp"},
      {"cvtsi2ssl %ebx, %xmm1", "cvtsi2ss xmm1, ebx", "fcvt"},
      {"cvttss2si %xmm0, %esi", "cvttss2si esi, xmm0", "fcvt"},
      // Vector code (libc's string functions).
      {"vmovdqu  %ymm0, (%rdi)", "vmovdqu ymmword ptr [rdi], ymm0", "store"},
      {"vpcmpeqb (%rdi), %ymm0, %ymm1", "vpcmpeqb ymm1, ymm0, ymmword ptr [rdi]", "load simd"},
      {"punpcklqdq %xmm0, %xmm0", "punpcklqdq xmm0, xmm0", "simd"},
      // No access: hints, and what is no pipeline's work.
      {"nopw     %cs:(%rax, %rax)", "nop word ptr cs:[rax + rax]", "other"},
      {"endbr64", "endbr64", "other"},
      {"syscall", "syscall", "other"},
      {"fnstcw   0x26(%rsp)", "fnstcw word ptr [rsp + 0x26]", "store other"},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(classes_of(MIX_X86_64, c.att), c.classes) << c.att;
    EXPECT_EQ(classes_of(MIX_X86_64, c.intel), c.classes) << c.intel;
  }
}

TEST(MixClassify, ArmThumb2) {
  const Case cases[] = {
      {"ldr      r0, [pc, #0x10]", "load"},
      {"ldr.w    sl, [pc, #0x18]", "load"},
      {"ldrd     r4, r1, [sp, #0x3c]", "load"},
      {"ldrbne   r1, [r1]", "load"},
      {"ldrex    r2, [r4]", "load"},
      {"vldr     d7, [pc, #0x1cc]", "load"},
      {"vldmia   r3!, {s14}", "load"},
      {"vld1.8   {d0}, [r1]!", "load"},
      {"pop      {r1}", "load"},
      {"vpop     {d8, d9, d10}", "load"},
      {"str      r1, [r3]", "store"},
      {"strd     r3, r0, [r2, #0x1c]", "store"},
      {"strex    r1, r3, [r4]", "store"},
      {"vstr     d7, [r2, #0x10]", "store"},
      {"vst1.8   {d0}, [ip]!", "store"},
      {"push.w   {r7, fp, lr}", "store"},
      {"vpush    {d8}", "store"},
      // A return by pop, a jump by ldr, a table branch: the access and the branch.
      {"pop.w    {r4, r5, r6, r7, r8, sb, sl, fp, pc}", "branch load"},
      {"ldr      pc, [ip, #0xe8c]!", "branch load"},
      {"tbh      [pc, r6, lsl #1]", "branch load"},
      {"mul      r0, r3, r0", "int_mul"},
      {"mla      r3, ip, r0, r3", "int_mul"},
      {"umull    r3, sb, r3, r6", "int_mul"},
      {"smlal    r3, r2, r4, r5", "int_mul"},
      {"mulle    r7, r4, r4", "int_mul"},
      {"vadd.f32 s15, s15, s14", "fadd"},
      {"vaddlt.f32 s15, s15, s18", "fadd"},
      {"vsub.f64 d8, d8, d10", "fadd_d"},
      {"vmla.f32 s14, s22, s15", "fmul"},
      {"vmul.f64 d7, d7, d9", "fmul_d"},
      {"vnmls.f64 d8, d2, d3", "fmul_d"},
      {"vdiv.f32 s15, s20, s13", "fdiv"},
      {"vsqrt.f64 d0, d6", "fsqrt_d"},
      {"vcmpe.f32 s0, s14", "fcmp"},
      {"vmrs     apsr_nzcv, fpscr", "fcmp"},
      {"vcvt.f64.s32 d1, s15", "fcvt"},
      {"vmov.f32 s0, s0", "fmov"},
      {"vmov     d7, r0, r1", "fmov"},
      {"vpadd.i8 d2, d2, d3", "simd"},
      {"beq      #0xc08a0", "branch"},
      {"bne.w    #0xfa628", "branch"},
      {"cbz      r3, #0xfaf4a", "branch"},
      {"bl       #0xc0714", "branch"},
      {"blx      r3", "branch"},
      {"bx       lr", "branch"},
      {"bxeq     lr", "branch"},
      {"add      pc, pc, r3", "branch"},
      {"adds     r3, r5, #1", "int_alu"},
      {"lsls     r3, r0, #0x13", "int_alu"},
      {"movw     r3, #0xdef3", "int_alu"},
      {"it       ne", "other"},
      {"pld      [r0]", "other"},
  };
  for (const auto& c : cases) EXPECT_EQ(classes_of(MIX_ARM, c.text), c.classes) << c.text;
}

TEST(MixClassify, Aarch64) {
  const Case cases[] = {
      {"ldr      x1, [sp]", "load"},
      {"ldrb     w0, [x24]", "load"},
      {"ldp      x19, x20, [sp, #0x10]", "load"},
      {"ldur     x2, [x0, #-0x28]", "load"},
      {"ldr      q0, [x1, #0x10]!", "load"},
      {"ld1      {v0.16b}, [x1]", "load"},
      {"ldxr     w0, [x1]", "load"},
      {"str      x6, [x1, #0xb08]", "store"},
      {"stp      x29, x30, [sp, #-0xa0]!", "store"},
      {"strb     wzr, [x25, #0xd]", "store"},
      {"str      q0, [x0]", "store"},
      {"stlxr    w17, w16, [x1]", "store"},
      {"dc       zva, x3", "store"},
      {"mul      x24, x5, x22", "int_mul"},
      {"madd     x28, x28, x22, x24", "int_mul"},
      {"smull    x24, w0, w1", "int_mul"},
      {"umulh    x2, x3, x6", "int_mul"},
      {"msub     x20, x20, x0, x21", "int_mul"},
      {"udiv     x5, x5, x26", "int_div"},
      {"fadd     s0, s0, s1", "fadd"},
      {"fadd     d1, d1, d10", "fadd_d"},
      {"fsub     s9, s9, s0", "fadd"},
      {"fmul     s2, s1, s1", "fmul"},
      {"fmul     d1, d1, d9", "fmul_d"},
      {"fmadd    d0, d3, d1, d0", "fmul_d"},
      {"fnmul    s15, s14, s11", "fmul"},
      {"fdiv     s2, s2, s0", "fdiv"},
      {"fsqrt    s1, s0", "fsqrt"},
      {"fcmpe    d1, d2", "fcmp"},
      {"fcmp     s0, #0.0", "fcmp"},
      {"fcvtzs   w0, s0", "fcvt"},
      {"scvtf    s8, w25", "fcvt"},
      {"fmov     x2, d2", "fmov"},
      {"fneg     s12, s15", "fmov"},
      {"fcsel    s3, s13, s14, ne", "fmov"},
      {"fadd     v1.2d, v1.2d, v4.2d", "simd"},
      {"sshr     d3, d0, #4", "simd"},
      {"dup      v0.16b, w1", "simd"},
      {"b        #0x506260", "branch"},
      {"b.eq     #0x5065a4", "branch"},
      {"cbz      x1, #0x5598d4", "branch"},
      {"tbnz     w0, #4, #0x506300", "branch"},
      {"bl       #0x506214", "branch"},
      {"blr      x4", "branch"},
      {"ret", "branch"},
      {"movz     x29, #0", "int_alu"},
      {"adrp     x0, #0x401000", "int_alu"},
      {"csel     w4, wzr, w4, eq", "int_alu"},
      {"add      x2, sp, #8", "int_alu"},
      {"nop", "other"},
      {"mrs      x0, midr_el1", "other"},
  };
  for (const auto& c : cases) EXPECT_EQ(classes_of(MIX_AARCH64, c.text), c.classes) << c.text;
}
