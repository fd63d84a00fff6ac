#pragma once
// UKMS_CPU_DISPATCH before a hot kernel's definition compiles it twice, for x86-64-v3
// (AVX2 and FMA: fused multiply-adds halve the polynomial and matrix arithmetic) and for
// the baseline, and picks one when the library loads (a GNU ifunc, resolved once: no cost
// per call). Everything the kernel inlines is compiled for the chosen target too.
//
// The two versions round differently (an FMA rounds once), so results may differ in the
// last bits between machines; every caller already treats values as approximate.
// Define UKMS_NO_CPU_DISPATCH for one version only (bit-identical everywhere).

#if defined(__x86_64__) && defined(__ELF__) && (defined(__GNUC__) || defined(__clang__)) && \
    !defined(UKMS_NO_CPU_DISPATCH)
#define UKMS_CPU_DISPATCH __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define UKMS_CPU_DISPATCH
#endif
