#pragma once
// The report's sections, one measurement of one fixture each.
#include <cstdint>

#include "report_table.h"

namespace fidelity_report {

void ReportPwm(Table& table);                                // fixture analog_write
void ReportEncoder(Table& table);                            // fixture quadrature_input
void ReportPulseIn(Table& table);                            // fixture pulse_in
void ReportUart(Table& table);                               // fixture serial_frames
void ReportBusySketch(Table& table, std::uint64_t seconds);  // fixture busy_sketch
void ReportFixtureLogs(Table& table);                        // every fixture, 1 s, no stimulus

}  // namespace fidelity_report
