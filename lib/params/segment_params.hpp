// Parameters of `vitrail segment` (and of `render`, which segments first).  Their names,
// ranges, defaults and help are in the table section lib/params/segment_params.cpp.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace vitrail {

struct SegmentParams {};

} // namespace vitrail
