// Quadrature input (fixture quadrature_input: INT4/INT5 CHANGE interrupts
// decoded with digitalRead(), INPUT_PULLUP, analogWrite() on PE3 of the same
// port): the count error at a slow rate and the rate from which counts are
// lost (edges arriving faster than the ISR pair can read them).
#include <algorithm>
#include <cstdlib>
#include <optional>
#include <string>

#include "report_sections.h"
#include "simavr_probes/quadrature_source.h"
#include "simavr_probes/serial_query.h"
#include "simavr_probes/uart_tx_log.h"

namespace fidelity_report {
namespace {

constexpr std::uint64_t kBootCycles = 50 * 16'000;
constexpr std::uint64_t kAnswerTimeoutCycles = 20 * 16'000;

class Bench {
 public:
  Bench() : mcu_("quadrature_input"), tx_(mcu_.raw()), encoder_(mcu_.raw(), 'E', 4, 5) { mcu_.RunUntil(kBootCycles); }

  std::optional<long> Count() {
    const auto answer = simavr_probes::AskSerial(mcu_.raw(), tx_, '?', kAnswerTimeoutCycles);
    if (!answer) return std::nullopt;
    return std::strtol(answer->c_str(), nullptr, 10);
  }

  // 2/3 of `edges` forward, the rest back, at `rate`: how far the count moved
  // minus how far the shaft did.
  std::optional<long> CountError(long edges, long rate) {
    const auto before = Count();
    if (!before) return std::nullopt;
    const long forward = edges * 2 / 3;
    const std::uint64_t interval = kFcpuHz / std::uint64_t(rate);
    encoder_.Move(forward, edges - forward, interval);
    mcu_.RunUntil(mcu_.cycle() + interval * std::uint64_t(edges + 1) + 16'000);
    const auto after = Count();
    if (!after) return std::nullopt;
    return (*after - *before) - (forward - (edges - forward));
  }
  const Mcu& mcu() const { return mcu_; }

 private:
  Mcu mcu_;
  simavr_probes::UartTxLog tx_;
  simavr_probes::QuadratureSource encoder_;
};

long EdgesFor(long rate) { return std::max(300L, rate / 20); }

}  // namespace

void ReportEncoder(Table& table) {
  Bench bench;
  if (!bench.Count()) {
    table.Add("encoder", "sketch answers '?'", "no");
    return;
  }
  const auto slow = bench.CountError(9801, 1000);
  table.Add("encoder", "count error, 9801 edges at 1000 edges/s", slow ? Format("%+.0f", double(*slow)) : "no answer");
  // Coarse steps up to the first loss, then 1000 edges/s steps below it.
  long last_exact = 0, first_loss = 0;
  for (long rate : {1000L, 2000L, 5000L, 10000L, 15000L, 20000L, 25000L, 30000L, 35000L, 40000L, 45000L, 50000L, 60000L,
                    70000L, 80000L, 100000L}) {
    const auto error = bench.CountError(EdgesFor(rate), rate);
    if (error && *error == 0) {
      last_exact = rate;
    } else {
      first_loss = rate;
      break;
    }
  }
  for (long rate = last_exact + 1000; first_loss != 0 && rate < first_loss; rate += 1000) {
    const auto error = bench.CountError(EdgesFor(rate), rate);
    if (!error || *error != 0) {
      first_loss = rate;
      break;
    }
  }
  table.Add("encoder", "counts lost from (edges/s, 1000 resolution)",
            first_loss == 0 ? std::string("no loss up to 100000")
                            : (first_loss <= 1000 ? std::string("<= 1000") : std::to_string(first_loss)));
  table.Add("encoder", "highest exact rate tried (edges/s)", last_exact == 0 ? "none" : std::to_string(last_exact));
  AddLogSummary(table, bench.mcu());
}

}  // namespace fidelity_report
