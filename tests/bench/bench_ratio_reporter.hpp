// A console reporter that also remembers each benchmark's time per iteration, so that a
// benchmark binary can print ratios between runs measured in the same process (the
// machines are shared and noisy: only same-run comparisons mean anything).
#pragma once

#include <benchmark/benchmark.h>

#include <map>
#include <string>

namespace vitrail::bench {

class RatioReporter : public benchmark::ConsoleReporter {
public:
  void ReportRuns(const std::vector<Run>& runs) override;
  // Seconds per iteration of a benchmark by its full name ("" if it did not run);
  // the median when repetitions were asked for.
  double seconds(const std::string& name) const;
  // Prints "label: a / b = ratio" when both ran.
  void print_ratio(const std::string& label, const std::string& a, const std::string& b) const;

private:
  std::map<std::string, double> seconds_;
};

} // namespace vitrail::bench
