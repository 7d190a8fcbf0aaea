#include "app/budget_options.h"

#include <cstddef>

namespace sticky::app {

void addBudgetOptions(CLI::App& app, scenario::Budgets& b) {
  app.add_option("--max-particles", b.max_particles, "budget: particles of all cloths and the towel")
      ->check(CLI::Range(4L, 1L << 40))->capture_default_str();
  app.add_option("--max-cloths", b.max_cloths, "budget: cloths in a scene")->check(CLI::Range(1L, 1L << 20))->capture_default_str();
  app.add_option("--max-time-limit", b.max_time_limit_s, "budget: a scenario's time_limit, s")
      ->check(CLI::Range(0.01, 1e7))->capture_default_str();
  app.add_option("--max-steps", b.max_steps, "budget: operator steps")->check(CLI::Range(1L, 1L << 40))->capture_default_str();
  app.add_option("--max-samples", b.max_track_samples, "budget: samples of a raw track")
      ->check(CLI::Range(1L, 1L << 40))->capture_default_str();
  app.add_option_function<double>(
         "--max-file-kb", [&b](double kb) { b.yaml.max_bytes = static_cast<std::size_t>(kb * 1024); },
         "budget: scenario file size, KB (default 1024)")
      ->check(CLI::Range(1.0, 1e9));
}

}  // namespace sticky::app
