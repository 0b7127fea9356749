// `cosim view OUTDIR [--port [HOST:]PORT]`: the live view's page over a
// finished run: its CSV and serial log, sent to the page once, which plays
// them with a scrub bar, pause and speed. Serves until Ctrl-C.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "command.h"
#include "cosim/input_error.h"
#include "cosim/live/live_page.h"
#include "cosim/live/live_server.h"
#include "stop_signals.h"
#include "cosim/report_text.h"

namespace cosim::app {
namespace {

struct ViewOptions {
  std::string out_dir;
  std::string endpoint = "127.0.0.1:8766";
  bool once = false;  // exit after the first view has had the run (tests)
};

constexpr double kViewFrameRate_hz = 200.0;  // the page interpolates nothing: enough to scrub smoothly

std::filesystem::path OnlyFile(const std::filesystem::path& dir, const std::string& suffix) {
  std::vector<std::filesystem::path> found;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      found.push_back(entry.path());
    }
  }
  std::sort(found.begin(), found.end());
  return found.empty() ? std::filesystem::path() : found.front();
}

// The firmware's lines with their times, as the "serial" list of the page's run message.
std::string SerialLinesJson(const std::filesystem::path& serial_log) {
  std::string json;
  std::string line;
  std::size_t lines = 0;
  if (!serial_log.empty()) {
    std::ifstream log(serial_log);
    while (std::getline(log, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream fields(line);
      unsigned long long cycle = 0;
      double t = 0.0;
      std::string dir;
      if (!(fields >> cycle >> t >> dir)) continue;
      std::string text;
      std::getline(fields, text);
      if (!text.empty() && text[0] == ' ') text.erase(0, 1);
      json += std::string(lines++ ? "," : "") + "{\"t\":" + JsonNumber(t, "%.7g") +
              ",\"text\":" + live::JsonString((dir == ">fw" ? "> " : "") + text + "\n") + "}";
    }
  }
  return json;
}

// The CSV's frames, decimated, and the firmware's lines with their times, as
// the page's "run" message; the track from the cart's travel.
std::string RunMessage(const std::filesystem::path& csv, const std::filesystem::path& serial_log, double& x_lo,
                       double& x_hi, std::size_t& frames) {
  std::ifstream in(csv);
  std::string line;
  if (!std::getline(in, line)) throw InputError(csv.string() + ": empty CSV");
  std::vector<std::string> header;
  {
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) header.push_back(f);
  }
  const char* wanted[] = {
      "time_s", "cart_position_m", "theta_deg", "force_n", "duty", "disturbance_cart_n", "disturbance_pendulum_n",
      "held"};
  const char* names[] = {"t", "x", "theta", "force", "duty", "dist_cart", "dist_pendulum", "held"};
  std::vector<int> column;
  for (const char* w : wanted) {
    const auto it = std::find(header.begin(), header.end(), w);
    if (it == header.end()) throw InputError(csv.string() + ":1: expected a column '" + w + "', got '" + line + "'");
    column.push_back(int(it - header.begin()));
  }
  std::string json = "{\"type\":\"run\",\"frames\":[";
  double last_t = -1e300;
  x_lo = 1e300, x_hi = -1e300;
  frames = 0;
  for (int number = 2; std::getline(in, line); ++number) {
    std::vector<double> values;
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) values.push_back(std::strtod(f.c_str(), nullptr));
    if (values.size() != header.size()) {
      throw InputError(csv.string() + ":" + std::to_string(number) + ": expected " + std::to_string(header.size()) +
                       " fields, got " + std::to_string(values.size()));
    }
    const double t = values[std::size_t(column[0])];
    x_lo = std::min(x_lo, values[std::size_t(column[1])]);
    x_hi = std::max(x_hi, values[std::size_t(column[1])]);
    if (t - last_t < 1.0 / kViewFrameRate_hz - 1e-9) continue;  // 1e-9: the CSV's times are rounded
    last_t = t;
    json += frames++ ? ",{" : "{";
    for (std::size_t i = 0; i < column.size(); ++i) {
      json += std::string(i ? "," : "") + "\"" + names[i] + "\":" + JsonNumber(values[std::size_t(column[i])], "%.7g");
    }
    json += "}";
  }
  json += "],\"serial\":[" + SerialLinesJson(serial_log) + "]}";
  return json;
}

int View(const ViewOptions& options) {
  const std::filesystem::path dir(options.out_dir);
  std::unique_ptr<live::LiveServer> server;
  std::string run, hello;
  try {
    const std::filesystem::path csv = OnlyFile(dir, ".csv");
    if (csv.empty()) throw InputError(options.out_dir + ": no CSV here (a run's --out directory, recording.csv: true)");
    const std::string stem = csv.stem().string();
    std::filesystem::path serial = dir / (stem + ".serial.log");
    if (!std::filesystem::exists(serial)) serial.clear();
    double x_lo = 0, x_hi = 0;
    std::size_t frames = 0;
    run = RunMessage(csv, serial, x_lo, x_hi, frames);
    // No scenario here: the track drawn is the cart's travel with a margin.
    hello = "{\"type\":\"hello\",\"mode\":\"view\",\"scenario\":" + live::JsonString(stem) +
            ",\"track_min_m\":" + JsonNumber(std::min(x_lo, 0.0) - 0.05, "%.7g") +
            ",\"track_max_m\":" + JsonNumber(std::max(x_hi, 0.0) + 0.05, "%.7g") +
            ",\"pole_length_m\":0.3,\"speed\":1,\"buttons\":[]}";
    live::LiveServerOptions server_options;
    server_options.option_name = "cosim view --port";
    try {
      server_options.endpoint = bridge::ParseEndpoint(options.endpoint);
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string("--port ") + e.what());
    }
    try {
      server = std::make_unique<live::LiveServer>(server_options, std::string(live::LivePage()));
    } catch (const std::runtime_error& e) {
      throw InputError(e.what());
    }
    std::fprintf(stderr, "view: %s (%zu frames) at http://%s:%u/\n", csv.string().c_str(), frames,
                 server_options.endpoint.host.c_str(), unsigned(server->port()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cosim: %s\n", MessageOf(e).c_str());
    return ExitCodeOf(e);
  }
  // Every view gets the hello and the whole run when it connects.
  server->SetGreeting({std::move(hello), std::move(run)});
  CatchStopSignals();
  while (StopSignal() == 0) {
    server->RunFor(std::chrono::milliseconds(50));
    const live::LiveServerStats s = server->stats();
    if (options.once && s.clients_accepted > 0 && s.clients_connected == 0) break;
  }
  server->Close(std::chrono::milliseconds(2000));
  return kExitOk;
}

}  // namespace

void AddViewCommand(CLI::App& app, CommandResult& result) {
  auto options = std::make_shared<ViewOptions>();
  CLI::App* view = app.add_subcommand("view", "serve the live view's page over a finished run (scrub bar, speed)");
  view->add_option("outdir", options->out_dir, "a run's output directory (its CSV and serial log)")
      ->required()
      ->check(CLI::ExistingDirectory);
  view->add_option("--port", options->endpoint, "[HOST:]PORT to serve at (default 127.0.0.1:8766)");
  view->add_flag("--once", options->once, "exit when the views that came have all gone (tests)");
  view->callback([options, &result] { result.exit_code = View(*options); });
}

}  // namespace cosim::app
