/* The thesis-DAC traversal, counting the words it reads. */
#define DVT_PREFIX dv_trace_thesis_counted
#define DVT_COUNT 1
#define DACVOX_THESIS 1
#include "traverse_shared.h"
