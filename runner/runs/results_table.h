#pragma once
// The README's results table, made from the shipped baselines (results/*.json: summary.json
// files of runs) so that the two cannot disagree: one row per baseline and detector, with the
// successes, the Wilson 95 % interval and the failure reasons. A document holds it between the
// markers kResultsTableBegin and kResultsTableEnd.

#include <string>

namespace nasgrasp {

inline constexpr const char* kResultsTableBegin = "<!-- results-table: made by `nasgrasp results-table`; do not edit -->";
inline constexpr const char* kResultsTableEnd = "<!-- /results-table -->";

/// The markdown table of every summary in `results_dir` (*.json with per-detector counts), in
/// file-name order. @throws std::runtime_error naming a file that is not such a summary.
std::string ResultsTable(const std::string& results_dir);

/// The text between the markers of `document` (its path names it in errors).
/// @throws std::runtime_error when the markers are missing or out of order.
std::string TableInDocument(const std::string& document, const std::string& path);

/// `document` with the text between its markers replaced by `table`.
/// @throws std::runtime_error as TableInDocument.
std::string WithTable(const std::string& document, const std::string& path, const std::string& table);

}  // namespace nasgrasp
