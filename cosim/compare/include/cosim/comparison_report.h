#pragma once
// What `cosim compare` and `cosim run --baseline` print and write: a summary
// on stdout, <stem>.compare.json and <stem>.compare.junit.xml (one testcase
// per compared quantity; an exceeded one fails). Deterministic (no wall
// clock), written atomically.
#include <filesystem>
#include <string>

#include "cosim/comparison.h"

namespace cosim {

std::string ComparisonText(const RunComparison& c);
std::string ComparisonJson(const RunComparison& c);
std::string ComparisonJUnit(const RunComparison& c);
// Throws InputError if a file cannot be written.
void WriteComparisonReports(const RunComparison& c, const std::filesystem::path& json,
                            const std::filesystem::path& junit);

}  // namespace cosim
