#pragma once
// What `ergopark estimate` writes: estimates.md (a Biogeme-like table and the summary statistics),
// estimates.json (the same numbers, for programs) and shares.csv (observed and predicted shares by
// alternative, and by segment: what tools/plot_estimates.py draws).
#include "estimate/estimation.hpp"

#include <string>

namespace ergopark::estimate {

struct ReportSources {
  std::string data, model;  // the files, as given
};

std::string markdown_report(const Results& r, const ReportSources& sources);
std::string json_report(const Results& r, const ReportSources& sources);
std::string shares_csv(const Results& r);

}  // namespace ergopark::estimate
