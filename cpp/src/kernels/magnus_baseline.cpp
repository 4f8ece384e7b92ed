// The Magnus kernel for the baseline instruction set (flags set in CMakeLists.txt).
#define DIPTE_KERNEL_NAME propagate_baseline
#include "magnus_kernel.inc"
