// The tables of `isolux reproduce`: the seed's Table 1 (Sec. 6) as Markdown,
// laid out as the paper lays it out, with our extra error columns below it,
// and the same numbers as JSON (docs/cli.md documents both files).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sampling/face_comparison.h"

namespace isolux {

struct ReproducedConfiguration {
  int config = 0;     // 1-based, as in the file name configNN.json
  std::string scene;  // the scene file's path, as read
  FaceComparison comparison;
};

struct ReproducedSuite {
  int suite = 0;  // 1 to 5
  std::vector<ReproducedConfiguration> configurations;
};

struct ReproducedTable {
  double tolerance = 0;  // the structured method's relative tolerance
  int raster = 0;        // error raster, pixels per side
  std::vector<ReproducedSuite> suites;
};

// A suite's summary of the seed's metric (percent of pixels off by more than
// 10%): means, sample standard deviations (none for a single configuration)
// and the ratio of the means (none when Struct's mean is 0).
struct SuiteSummary {
  double linearMean = 0, structuredMean = 0;
  std::optional<double> linearStdDev, structuredStdDev;
  std::optional<double> linOverStruct;
};
SuiteSummary summarize(const ReproducedSuite& suite);

// "n/a" when both means are 0, "inf" when only Struct's is, else the ratio.
std::string ratioText(const SuiteSummary& summary);

std::string table1Markdown(const ReproducedTable& table);
std::string table1Json(const ReproducedTable& table);  // pretty-printed, ends in a newline

}  // namespace isolux
