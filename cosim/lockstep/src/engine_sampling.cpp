// Samples: the plant's columns (plant_sampler.h), the parts' and the
// firmware's, the encoder counter check.
#include "cosim/engine.h"

#include <algorithm>
#include <cmath>

#include "cosim/csv_recorder.h"

namespace cosim {

void Engine::EmitSaturation(const SaturationSpan& span) {
  if (options_.keep_samples) result_.saturation_spans.push_back(span);
  if (options_.sink != nullptr) options_.sink->OnSaturationSpan(span);
}

void Engine::FillPartColumns(Sample& sample) {
  sample[kColEncoderCountSent] = double(encoder_->count_sent());
  sample[kColEncoderEdgesSent] = double(encoder_->edges_sent());
  sample[kColEchoWidth_us] = ToSeconds(sonar_->last_echo_width(), f_cpu_hz_) * 1e6;
  sample[kColHeld] = stimuli_.holding() ? 1.0 : 0.0;
  sample.firmware_count = int(firmware_vars_.size());
  for (std::size_t i = 0; i < firmware_vars_.size(); ++i) {
    sample.firmware[i] = avr_->Read(firmware_vars_[i]).value_or(0.0);
  }
}

// The firmware's counter against the count sent, once no edge is in flight.
void Engine::CheckEncoderCounter(const Sample& sample, Cycles now) {
  if (!counter_check_) return;
  const bool settled =
      encoder_->edges_sent() == 0 || (now - encoder_->last_edge()).count >= options_.encoder_settle_cycles;
  const auto firmware = std::int64_t(sample.firmware[std::size_t(encoder_counter_index_)]);
  for (const std::int64_t turn : encoder_->turns()) counter_check_->Moved(turn);
  encoder_->ClearTurns();
  counter_check_->Observe(now, firmware, encoder_->count_sent(), settled);
}

void Engine::TakeSample(Cycles now) {
  if (!sampler_->IsNew(now)) return;  // the end wake and a sample timer at one cycle
  Sample sample;
  sampler_->FillPeriod(sample, now);
  FillPartColumns(sample);
  sampler_->Recorded(sample);
  CheckEncoderCounter(sample, now);
  WatchFall(sample, now);

  if (csv_) csv_->Add(sample);
  if (options_.keep_samples) result_.samples.push_back(sample);
  if (options_.sink != nullptr) options_.sink->OnSample(sample);
}

}  // namespace cosim
