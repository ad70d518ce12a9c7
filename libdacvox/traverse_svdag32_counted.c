/* The SVDAG32 traversal, counting the words it reads. */
#define DVT_PREFIX dv_trace_svdag32_counted
#define DVT_COUNT 1
#define DACVOX_SVDAG32 1
#include "traverse_shared.h"
