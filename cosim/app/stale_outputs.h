#pragma once
// An output directory written afresh: before a run, the files an earlier
// `cosim run` of the same scenario left there (its CSV, VCD, serial logs,
// ISR profile, reports, figure, a sweep's per-run files and any .partial)
// are removed, so nothing from a run with other flags or sweep values looks
// like part of this one. Files not named like our outputs are left alone, and
// "<stem>-*" files (a sweep's runs) only for a sweep: another scenario's stem
// may start with this one's.
#include <filesystem>
#include <string>

namespace cosim::app {

// Throws std::runtime_error naming the file that cannot be removed.
void RemoveStaleOutputs(const std::filesystem::path& out_dir, const std::string& stem, bool sweep);

}  // namespace cosim::app
