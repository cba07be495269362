// The instruction sets the per-pixel loops are compiled for.
//
// A native build (-DVITRAIL_NATIVE=ON, -march=native) compiles everything for the CPU it was
// built on, and VT_KERNEL_TARGETS is nothing.  A portable build (-DVITRAIL_NATIVE=OFF: the
// Debian package, and CI, which tests what the package ships) must run on any x86-64 CPU,
// but the x86-64 baseline (SSE2) vectorises nothing of the model: it has no vector rounding
// or blend (SSE4.1), and the paper kernel ran at 0.95 of the scalar model's time against
// 0.09-0.11 with AVX-512 (2026-12-22, docs/performance.md).  So there each loop marked
// VT_KERNEL_TARGETS is compiled four times, for x86-64-v4 (AVX-512), v3 (AVX2, FMA), v2
// (SSE4.2) and the baseline, and the dynamic loader binds the call to the best one the CPU
// has when the program starts (GCC's target_clones: an ifunc and its resolver).  The model's
// functions are forced inline (VT_INLINE), so each copy holds its own instructions for them.
#pragma once

#if defined(VITRAIL_KERNEL_CLONES) && defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define VT_KERNEL_TARGETS \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "arch=x86-64-v2", "default")))
#else
#define VT_KERNEL_TARGETS
#endif
