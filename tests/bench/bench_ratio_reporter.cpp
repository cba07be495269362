#include "bench_ratio_reporter.hpp"

#include <cstdio>

namespace vitrail::bench {

void RatioReporter::ReportRuns(const std::vector<Run>& runs) {
  ConsoleReporter::ReportRuns(runs);
  for (const Run& r : runs) {
    if (r.error_occurred) continue;
    const bool aggregate = r.run_type == Run::RT_Aggregate;
    if (aggregate && r.aggregate_name != "median") continue;
    const std::string name = r.run_name.function_name + (r.run_name.args.empty() ? "" : "/" + r.run_name.args);
    if (aggregate || !seconds_.count(name))
      seconds_[name] = r.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(r.time_unit);
  }
}

double RatioReporter::seconds(const std::string& name) const {
  const auto it = seconds_.find(name);
  return it == seconds_.end() ? 0.0 : it->second;
}

void RatioReporter::print_ratio(const std::string& label, const std::string& a, const std::string& b) const {
  const double ta = seconds(a), tb = seconds(b);
  if (ta > 0 && tb > 0) std::printf("%s: %.2fx  (%s %.2f ms / %s %.2f ms)\n", label.c_str(), ta / tb, a.c_str(), ta * 1e3, b.c_str(), tb * 1e3);
}

} // namespace vitrail::bench
