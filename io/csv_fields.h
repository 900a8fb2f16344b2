// The field splitting shared by the CSV readers (io/points.cpp,
// io/reference_csv.cpp): comma-separated fields, blanks and tabs around
// each trimmed. Views into the line; no quoting (the files are numbers).
#pragma once

#include <string_view>
#include <vector>

namespace isolux::csv {

// `s` without leading and trailing blanks and tabs.
inline std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

// The comma-separated fields of `line`, each trimmed.
inline std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

}  // namespace isolux::csv
