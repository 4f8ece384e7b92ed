// The Magnus kernel for the avx2 instruction set (flags set in CMakeLists.txt).
#define DIPTE_KERNEL_NAME propagate_avx2
#include "magnus_kernel.inc"
