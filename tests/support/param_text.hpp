// A parameter's current value as text, in the syntax set_param() accepts (nullopt for an
// unset optional): lib/params' param_text, the inverse of set_param, which the tests use to
// write configs and command lines from a Params and to compare two of them.
#pragma once

#include "params/param_table.hpp"

namespace vitrail::test {

using vitrail::param_text;

} // namespace vitrail::test
