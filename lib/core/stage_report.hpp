// StageReport: the record each pipeline stage fills in (counts, time, notes), logged by the
// pipeline and written to the quality report. Plain data; a stage gets it by reference.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace tetfront {

struct StageReport {
  std::string stage;                                    // "front", "seed", ...
  double seconds = 0.0;                                 // wall time, set by the pipeline
  std::vector<std::pair<std::string, double>> figures;  // name -> value, in the order added
  std::vector<std::string> notes;                       // remarks for the user (adjustments made,
                                                        // aggregated warnings), one line each
  // Called by long stages with the fraction done in [0, 1]; may be empty. Never call it more
  // than a few hundred times per stage.
  std::function<void(double)> progress;

  void add(std::string name, double value) { figures.emplace_back(std::move(name), value); }
  void note(std::string text) { notes.push_back(std::move(text)); }
  void report_progress(double fraction) const {
    if (progress) progress(fraction);
  }
  // The value of a figure by name, or `fallback` when it was never added.
  double figure(const std::string& name, double fallback = 0.0) const {
    for (const auto& [key, value] : figures)
      if (key == name) return value;
    return fallback;
  }
};

}  // namespace tetfront
