// The segmentation section of the parameter table.
#include "params/param_table.hpp"

namespace vitrail {

void add_segment_params(std::vector<ParamDef>& table) { (void)table; }

} // namespace vitrail
