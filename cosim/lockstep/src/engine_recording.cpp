// The run's files: CSV, VCD (with the pin probe), serial log; the serial
// bytes forwarded to the sink and the log as the run goes.
#include "cosim/engine.h"

#include <algorithm>
#include <filesystem>

#include "cosim/csv_recorder.h"
#include "cosim/pin_probe.h"
#include "cosim/serial_log.h"
#include "cosim/vcd_writer.h"

namespace cosim {

void Engine::ForwardSerial() {
  const auto& out = serial_->from_firmware();
  const std::size_t out_base = serial_->from_firmware_dropped();
  for (; serial_forwarded_ < out_base + out.size(); ++serial_forwarded_) {
    const SerialByte& b = out[serial_forwarded_ - out_base];
    if (options_.sink != nullptr) options_.sink->OnSerialFromFirmware(b);
    if (serial_log_) serial_log_->FromFirmware(b);
  }
  const auto& in = serial_->to_firmware();
  const std::size_t in_base = serial_->to_firmware_dropped();
  for (; serial_in_forwarded_ < in_base + in.size(); ++serial_in_forwarded_) {
    if (serial_log_) serial_log_->ToFirmware(in[serial_in_forwarded_ - in_base]);
  }
  // A byte fed to the firmware is stamped with its timer's cycle, which may
  // trail the CPU a little: lines are placed up to the previous yield.
  if (serial_log_) serial_log_->Flush(serial_flushed_);
  serial_flushed_ = Cycles{avr_->raw()->cycle};
  if (!options_.keep_serial) {
    serial_->DropBefore(serial_waits_ ? std::min(serial_forwarded_, serial_cursor_) : serial_forwarded_,
                        serial_in_forwarded_);
  }
}

void Engine::OpenRecording() {
  if (options_.out_dir.empty()) return;
  std::filesystem::create_directories(options_.out_dir);
  const auto base = options_.out_dir / options_.file_stem;
  if (scenario_.recording.serial_log) {
    serial_log_ = std::make_unique<SerialLogWriter>(std::filesystem::path(base.string() + ".serial.log"), f_cpu_hz_);
  }
  if (scenario_.recording.csv) {
    csv_ = std::make_unique<CsvRecorder>(std::filesystem::path(base.string() + ".csv"), result_.firmware_columns);
  }
  if (options_.vcd || scenario_.recording.vcd) {
    vcd_ = std::make_unique<VcdWriter>(std::filesystem::path(base.string() + ".vcd"), f_cpu_hz_);
    const Wiring& w = scenario_.wiring;
    std::vector<PinProbe::Signal> signals = {
        {"encoder_a", w.encoder_a},   {"encoder_b", w.encoder_b}, {"sonar_trig", w.sonar_trig},
        {"sonar_echo", w.sonar_echo}, {"motor_ena", w.motor_ena}, {"motor_in1", w.motor_in1},
        {"motor_in2", w.motor_in2},
    };
    probe_ = std::make_unique<PinProbe>(*avr_, *vcd_, signals);
    for (EngineHook* hook : hooks_) hook->OnVcdOpen(*this, *vcd_);
    vcd_->Begin(Cycles{avr_->raw()->cycle}, probe_->CurrentValues());
  }
}

void Engine::FinishRecording(RunResult& result) {
  ForwardSerial();
  if (options_.keep_serial) {
    result.serial_from_firmware = serial_->from_firmware();
    result.serial_to_firmware = serial_->to_firmware();
  }
  if (options_.out_dir.empty()) return;
  const auto base = options_.out_dir / options_.file_stem;
  if (csv_) {
    csv_->Commit();
    result.csv_path = csv_->path();
  }
  if (vcd_) {
    probe_.reset();  // no more changes
    vcd_->Commit(result.simulated);
    result.vcd_path = base.string() + ".vcd";
  }
  if (serial_log_) {
    serial_log_->Commit();
    result.serial_log_path = base.string() + ".serial.log";
  }
}

}  // namespace cosim
