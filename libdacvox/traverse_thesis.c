/* The same traversal over the thesis DAC (baseline.h's trace buffer): every node header and
 * pointer read through one DAC, as the 2024 thesis read them. */
#define DVT_PREFIX dv_trace_thesis
#define DACVOX_THESIS 1
#include "traverse_shared.h"
