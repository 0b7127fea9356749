#pragma once
// Something that reads a run's recording as it is made (the verdict), so the
// run need not keep it: memory then does not grow with the run's length.
// Samples arrive in time order, the firmware's serial bytes in cycle order,
// end-stop hits in time order (but not in order with the samples: a hit is
// known once the plant step holding it is final).
#include "cosim/end_stop_hit.h"
#include "cosim/sample.h"
#include "cosim/saturation.h"
#include "cosim/serial_bytes.h"

namespace cosim {

class RecordingSink {
 public:
  virtual ~RecordingSink() = default;
  virtual void OnSample(const Sample& sample) = 0;
  virtual void OnSerialFromFirmware(const SerialByte& byte) = 0;
  virtual void OnEndStopHit(const EndStopHit&) {}
  // When a span ends (saturation.h): in time order, not in order with the samples.
  virtual void OnSaturationSpan(const SaturationSpan&) {}
};

}  // namespace cosim
