/* The same traversal over a Kampe SVDAG32 array: the baseline of every speed ratio. */
#define DVT_PREFIX dv_trace_svdag32
#define DACVOX_SVDAG32 1
#include "traverse_shared.h"
