// `--backend auto` keeps its promise of a right image even when the GL pass fails after it
// was chosen: this wrapper runs the GL back end and, on its first error, warns and hands the
// map and every later frame to the CPU back end.
#pragma once

#include "backend/backend.hpp"

#include <functional>
#include <memory>
#include <string>

namespace vitrail {

// name() and description() are those of the back end that produced the last pixels (the GL
// one until it fails), so what relight records is what actually ran.
std::unique_ptr<Backend> make_fallback_backend(
    std::unique_ptr<Backend> primary, std::unique_ptr<Backend> fallback,
    std::function<void(const std::string&)> warn);

} // namespace vitrail
