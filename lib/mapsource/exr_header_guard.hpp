// A look at an OpenEXR file's header before OpenEXR reads it.  OpenEXR 3.1 believes an
// attribute's size field: a 726-byte file whose first attribute claims 1.6 GB made it
// allocate 1.7 GB and spend 6 s before failing (found by tests/fuzz, kept in
// tests/fuzz/regressions/map_source/).  Walking the attributes with the file's real length
// in hand rejects such files at once.
#pragma once

#include "core/result.hpp"

#include <cstdint>
#include <string>

namespace vitrail {

// `head`: the file's first bytes (up to the whole file), `file_size`: its length.  Returns
// an input error naming `path` when the bytes are an OpenEXR header that claims more than
// the file holds, or a data window of more than `max_pixels`; otherwise (not EXR, or fine,
// or a header longer than `head`, left to OpenEXR) nothing.
Status check_exr_header(const std::string& head, std::uint64_t file_size, const std::string& path,
                        std::int64_t max_pixels);

} // namespace vitrail
