// Shared by the parameter table's parts (param_values.cpp, param_report.cpp): a visitor
// helper for ParamDef::at and the text of a range.  Not part of the table's interface.
#pragma once

#include "params/param_table.hpp"

#include <string>

namespace vitrail::param_detail {

template <class... F> struct overloaded : F... { using F::operator()...; };
template <class... F> overloaded(F...) -> overloaded<F...>;

// "[lo, hi]" with the bounds as format_number writes them.
std::string range_text(const ParamDef& def);

} // namespace vitrail::param_detail
