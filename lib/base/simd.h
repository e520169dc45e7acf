/* simd.h: the AVX2 clones of the solver's vector loops, private to the
 * library.  <stdio.h> first: it defines __GLIBC__, which the test needs. */
#ifndef MV_SIMD_H
#define MV_SIMD_H

#include <stdio.h>

/* For functions with vector loops: on x86-64 also an AVX2 version, picked
 * at load time (no FMA, so it gives the same bits as the SSE2 one); needs
 * glibc's ifunc.
 * GCC only: clang 14 names the dispatcher of an external function
 * "name.ifunc", so other files' calls to it do not link. */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__GLIBC__) && \
    !defined(__SANITIZE_ADDRESS__)
#define MV_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define MV_SIMD_CLONES
#endif

#endif
