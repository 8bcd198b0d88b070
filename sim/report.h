// What a run and a reproduction write: summary.json, report.md, host.json; figures.json
// and REPRODUCTION.md. Every output directory is written under a temporary name and
// renamed at the end, so a failed run leaves nothing half-written.
#pragma once
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/experiment.h"
#include "sim/nus2024.h"
#include "sim/offload.h"
#include "sim/result_cache.h"

namespace sim {

void write_run(const std::string& dir, const Experiment& e, const RunResult& r);
// Runs the SLAM experiment into dir (summary.json, report.md, host.json, map.png).
void write_slam_run(const std::string& dir, const SlamExperiment& e, const RunOptions& o);

// Runs one offload (in a child process) into dir: summary.json, report.md.
void write_offload_run(const std::string& dir, const OffloadExperiment& e, const std::string& trace_path = "");

// Published figures the project compares against (configs/published/PAPER.yaml).
// A figure the document computed from others (a total from its shares, a speedup from
// totals, an overhead from a per-word cost) names them in `derived_from`: its error
// follows from theirs, so it is shown but counted once, through them.
struct Published {
  std::string id, unit, source;
  double value;
  std::vector<std::string> derived_from;
  bool derived() const { return !derived_from.empty(); }
};
std::vector<Published> load_published(const std::string& file);
// The figures the platforms' parameters were fitted to; a ConfigError at the parameter if
// one names no figure of `published` (read from published_file).
std::set<std::string> calibrated_figures(const std::vector<const Platform*>& platforms,
                                         const std::vector<Published>& published, const std::string& published_file);

// The table of REPRODUCTION.md, with the count of independent figures within 15 %, and
// figures.json's rows appended to `figures`: each published figure the run computed
// (`f`, keyed without the paper's prefix), its error, whether a parameter was fitted to
// it, and whether the document derived it from others.
std::string figures_table(const std::vector<Published>& published, const nlohmann::json& f,
                          const std::set<std::string>& calibrated, nlohmann::json& figures);

// Runs the paper's experiments and writes figures.json + REPRODUCTION.md (+ each run);
// reproduce_options() (sim/result_cache.h) hold -j and --recompute.
void reproduce(const std::string& paper, const std::string& dir, const RunOptions& o);

}  // namespace sim
