/* The .dacvox blob traversal, counting the words it reads (dacvox_trace_stats). */
#define DVT_PREFIX dv_trace_blob_counted
#define DVT_COUNT 1
#include "traverse_shared.h"
