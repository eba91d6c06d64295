#pragma once

// GLINT_VECTOR_CLONES before a hot loop's function compiles it three times — for AVX-512
// (x86-64-v4), AVX2 (v3) and the baseline's SSE2 — and picks the one the CPU runs once, when
// the program loads (GCC's function multi-versioning). The loops' lanes are written so that the
// compiler vectorizes them; with floating-point contraction off (CMakeLists.txt) every version
// performs the same IEEE operations in the same order, so all give the same bits: an image does
// not depend on the machine's vector width.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define GLINT_VECTOR_CLONES [[gnu::target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")]]
#else
#define GLINT_VECTOR_CLONES
#endif
