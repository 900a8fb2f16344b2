// Hot kernels are compiled twice on x86-64: for the baseline ISA and for
// x86-64-v3 (AVX2, FMA), chosen at load time by the CPU (GCC function
// multiversioning). Everything they call is inlined into each clone
// (flatten), so the compensated products use hardware FMA where it exists,
// and no machine without it ever runs an instruction it lacks.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(ISOLUX_NO_CLONES)
#define ISOLUX_HOT __attribute__((flatten, target_clones("default", "arch=x86-64-v3")))
#else
#define ISOLUX_HOT
#endif
