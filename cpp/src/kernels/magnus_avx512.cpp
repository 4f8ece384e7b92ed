// The Magnus kernel for the avx512 instruction set (flags set in CMakeLists.txt).
#define DIPTE_KERNEL_NAME propagate_avx512
#include "magnus_kernel.inc"
