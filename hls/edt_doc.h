// The NUS document's EDT kernel as its section 9.6.2 (Function 4) writes it, beside ours
// (hls/edt.h): for a free cell, minDist starts at maxDist (10.0f) and the search runs over
// the whole grid; each occupied cell's integer squared distance is compared with the
// float minDist^2, and minDist becomes its float square root when it is smaller. Ours
// compares integer squared distances inside the bounded window and reads the root from a
// ROM. The distance map is the same (a squared distance of 100 or more never beats
// 10.0f^2); the cycles are not, because a float compare stands behind each occupied search
// cell and a square root behind each improvement.
//
// Same stream format, three loops (input, processing into an output array of floats,
// output) and schedule rules as hls::edt under the default directives (hls/schedule.h,
// hls/SCHEDULE.md); rtl/edt_doc_kernel.sv is its RTL.
#pragma once

#include "hls/kernels.h"

namespace hls {

// At most this many cells a side (the grid array, as hls::kEdtMaxSide).
constexpr int kEdtDocMaxSide = 512;

KernelRun edt_doc(axis& in, axis& out);

}  // namespace hls
