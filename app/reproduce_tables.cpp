// The tables of `isolux reproduce` (app/reproduce_tables.h).
#include "app/reproduce_tables.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace isolux {

namespace {

// printf into a std::string (the tables are a few kilobytes).
[[gnu::format(printf, 1, 2)]] std::string format(const char* pattern, ...) {
  char buffer[256];
  va_list args;
  va_start(args, pattern);
  const int n = std::vsnprintf(buffer, sizeof buffer, pattern, args);
  va_end(args);
  return n < 0 ? std::string() : std::string(buffer, std::min<std::size_t>(n, sizeof buffer - 1));
}

struct Moments {
  double mean = 0;
  std::optional<double> sampleStdDev;  // needs two values
};

Moments moments(const std::vector<double>& values) {
  Moments m;
  if (values.empty()) return m;
  for (double x : values)
    m.mean += x;
  m.mean /= static_cast<double>(values.size());
  if (values.size() < 2) return m;
  double squares = 0;
  for (double x : values)
    squares += (x - m.mean) * (x - m.mean);
  m.sampleStdDev = std::sqrt(squares / static_cast<double>(values.size() - 1));
  return m;
}

// Three significant digits ("0.879%", "1.00%", "52.9%"), whole percents
// from 100% up ("3960%", not "3.96e+03%").
std::string percentText(double fraction) {
  const double percent = 100 * fraction;
  return percent >= 100 ? format("%.0f%%", percent) : format("%#.3g%%", percent);
}

std::string optionalText(const std::optional<double>& value) {
  return value ? format("%.2f", *value) : "n/a";
}

constexpr const char* kMetric =
    "A pixel's relative error is |P - E| / max(E, 0.001 E_max), with E the exact irradiance at "
    "the pixel, P the reconstruction and E_max the largest exact pixel value (sampling/"
    "face_error.h); \"Linear\" and \"Struct\" give the percentage of the receiver's pixels whose "
    "relative error exceeds 10%, for uniform bilinear cells and for the structured method at equal "
    "cost.";

using Json = nlohmann::ordered_json;  // keys in the documented order

Json optionalJson(const std::optional<double>& value) {
  return value ? Json(*value) : Json(nullptr);
}

Json methodJson(const MethodResult& m) {
  return {{"percent_over_10", m.error.percentOver10},
          {"max_relative", m.error.maxRelative},
          {"rms_relative", m.error.rmsRelative},
          {"peak_position_error", m.error.peakPositionError},
          {"peak_value_error", m.error.peakValueError},
          {"cells", m.cells},
          {"seconds", m.seconds}};
}

}  // namespace

SuiteSummary summarize(const ReproducedSuite& suite) {
  std::vector<double> linear, structured;
  for (const ReproducedConfiguration& c : suite.configurations) {
    linear.push_back(c.comparison.uniformLinear.error.percentOver10);
    structured.push_back(c.comparison.structured.error.percentOver10);
  }
  const Moments l = moments(linear), s = moments(structured);
  SuiteSummary out;
  out.linearMean = l.mean;
  out.structuredMean = s.mean;
  out.linearStdDev = l.sampleStdDev;
  out.structuredStdDev = s.sampleStdDev;
  if (s.mean > 0) out.linOverStruct = l.mean / s.mean;
  return out;
}

std::string ratioText(const SuiteSummary& summary) {
  if (summary.linOverStruct) return format("%.2f", *summary.linOverStruct);
  return summary.linearMean > 0 ? "inf" : "n/a";
}

std::string table1Markdown(const ReproducedTable& table) {
  std::string out = "# Table 1, reproduced\n\n";
  out += format("Tolerance %g (structured method), error raster %d x %d pixels. ", table.tolerance,
                table.raster, table.raster);
  out += kMetric;
  out += "\n\n";

  // The seed's layout: one row per configuration, two columns per suite,
  // then the suite's average, standard deviation and ratio.
  out += "| Config. |";
  for (const ReproducedSuite& s : table.suites)
    out += format(" Suite %d Linear | Suite %d Struct |", s.suite, s.suite);
  out += "\n|---|";
  for (std::size_t k = 0; k < table.suites.size(); ++k)
    out += "---|---|";
  out += "\n";
  const std::size_t rows = table.suites.empty() ? 0 : table.suites[0].configurations.size();
  for (std::size_t row = 0; row < rows; ++row) {
    out += format("| %d |", table.suites[0].configurations[row].config);
    for (const ReproducedSuite& s : table.suites) {
      const FaceComparison& c = s.configurations[row].comparison;
      out += format(" %.2f | %.2f |", c.uniformLinear.error.percentOver10,
                    c.structured.error.percentOver10);
    }
    out += "\n";
  }
  std::vector<SuiteSummary> summaries;
  for (const ReproducedSuite& s : table.suites)
    summaries.push_back(summarize(s));
  std::string average = "| % Avg.Err. |", deviation = "| Std. Dev. |", ratio = "| Lin/Struct. |";
  for (const SuiteSummary& s : summaries) {
    average += format(" %.2f | %.2f |", s.linearMean, s.structuredMean);
    deviation += format(" %s | %s |", optionalText(s.linearStdDev).c_str(),
                        optionalText(s.structuredStdDev).c_str());
    ratio += format(" %s | |", ratioText(s).c_str());
  }
  for (const std::string* row : {&average, &deviation, &ratio}) {
    out += *row;
    out += '\n';
  }
  out += '\n';

  // Our extra columns: cost, max and RMS relative error of every method,
  // and how far the structured reconstruction's peak is from the exact one.
  out +=
      "Per configuration: the structured method's evaluations (every baseline gets at least as "
      "many, the gradient scheme at most as many), max and RMS relative error of each method, and "
      "the distance from the structured reconstruction's peak pixel to the exact peak pixel.\n\n";
  out +=
      "| Suite | Config. | Evaluations | Struct max | Struct RMS | Linear max | Linear RMS | "
      "Quadratic max | Quadratic RMS | Gradient max | Gradient RMS | Struct peak position (m) |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ReproducedSuite& s : table.suites) {
    for (const ReproducedConfiguration& configuration : s.configurations) {
      const FaceComparison& c = configuration.comparison;
      out += format("| %d | %d | %llu |", s.suite, configuration.config,
                    static_cast<unsigned long long>(c.structured.evaluations));
      for (const MethodResult* m :
           {&c.structured, &c.uniformLinear, &c.uniformQuadratic, &c.gradient}) {
        out += format(" %s | %s |", percentText(m->error.maxRelative).c_str(),
                      percentText(m->error.rmsRelative).c_str());
      }
      out += format(" %.3g |\n", c.structured.error.peakPositionError);
    }
  }
  return out;
}

std::string table1Json(const ReproducedTable& table) {
  Json suites = Json::array();
  for (const ReproducedSuite& s : table.suites) {
    Json configurations = Json::array();
    for (const ReproducedConfiguration& configuration : s.configurations) {
      const FaceComparison& c = configuration.comparison;
      configurations.push_back({{"config", configuration.config},
                                {"scene", configuration.scene},
                                {"pixels", c.structured.error.pixels},
                                {"evaluations",
                                 {{"structured", c.structured.evaluations},
                                  {"uniform_linear", c.uniformLinear.evaluations},
                                  {"uniform_quadratic", c.uniformQuadratic.evaluations},
                                  {"gradient", c.gradient.evaluations}}},
                                {"structured", methodJson(c.structured)},
                                {"uniform_linear", methodJson(c.uniformLinear)},
                                {"uniform_quadratic", methodJson(c.uniformQuadratic)},
                                {"gradient", methodJson(c.gradient)}});
    }
    const SuiteSummary summary = summarize(s);
    Json suite;
    suite["suite"] = s.suite;
    suite["configurations"] = std::move(configurations);
    suite["average"] = {{"uniform_linear", summary.linearMean},
                        {"structured", summary.structuredMean}};
    suite["std_dev"] = {{"uniform_linear", optionalJson(summary.linearStdDev)},
                        {"structured", optionalJson(summary.structuredStdDev)}};
    suite["lin_over_struct"] = optionalJson(summary.linOverStruct);
    suites.push_back(std::move(suite));
  }
  Json out;
  out["tolerance"] = table.tolerance;
  out["raster"] = table.raster;
  out["suites"] = std::move(suites);
  return out.dump(2) + "\n";
}

}  // namespace isolux
