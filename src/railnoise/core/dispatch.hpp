// SPDX-License-Identifier: GPL-3.0-or-later
// Runtime dispatch for the time loop's kernels in the portable build (the default): GCC compiles
// each marked function twice, for x86-64-v3 (AVX2, FMA) and for the baseline, and the loader
// picks the one the CPU runs (ifunc). The native build (-DRAILNOISE_NATIVE=ON, -march=native)
// needs no dispatch. Measured difference in docs/performance.md.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(RAILNOISE_NATIVE_BUILD) && \
    !defined(__SANITIZE_ADDRESS__)
#define RAILNOISE_KERNEL __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define RAILNOISE_KERNEL
#endif
// Inlined into a RAILNOISE_KERNEL caller, a helper is compiled for the caller's target.
#define RAILNOISE_KERNEL_HELPER [[gnu::always_inline]] inline
