// The field splitting shared by the CSV readers (io/points.cpp,
// io/reference_csv.cpp): comma-separated fields, blanks and tabs around
// each trimmed. Views into the line; no quoting (the files are numbers).
#pragma once

#include <cstddef>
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

// Calls record(lineNumber, content, fields) for every line of `text` that
// is neither blank nor a '#' comment: lines end at LF with an optional CR,
// are numbered from 1, `content` is the line trimmed and `fields` its
// comma-separated fields.
template <class Record>
void forEachRecord(std::string_view text, Record&& record) {
  std::size_t lineNumber = 0, start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++lineNumber;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::string_view content = trim(line);
    if (content.empty() || content.front() == '#') continue;
    record(lineNumber, content, splitFields(content));
  }
}

}  // namespace isolux::csv
