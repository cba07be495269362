// A parameter's current value as text, in the syntax set_param() accepts (nullopt for an
// unset optional): the inverse of set_param, which the tests use to write configs and
// command lines from a Params and to compare two of them.
#pragma once

#include "params/param_table.hpp"

#include <optional>
#include <string>

namespace vitrail::test {

std::optional<std::string> param_text(const Params& params, const ParamDef& def);

} // namespace vitrail::test
