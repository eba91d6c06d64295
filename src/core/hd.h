#pragma once

// Marks code that the CUDA backend will compile for both host and device. Such code uses plain
// structs over flat arrays: no virtual calls, no exceptions, no allocation.
#if defined(__CUDACC__)
#define GLINT_HD __host__ __device__
#else
#define GLINT_HD
#endif
