// The NUS document's Figure 9 (a Very Sleepy profile of its C port over 1000 scans, on
// the desktop, a MinGW build: mingw_sformat, _strtodg) set row by row beside the SLAM's
// own profile on the desktop's cost model, for each reading of when the fine grid is
// built (slam.fine_grid, sw/slam.h). The document names two transforms and two matchers
// without saying which grid each runs on; here euclidean_distance_transform2 and
// FastMatch2 are the fine (pixel / 2) grid's, as LaserSLAM's gridMap2 is, and the
// readings differ in how often that grid is built. The default reading is chosen by the
// profile's other evidence (its ratios, its per-scan EDT2 and the text), not by the
// KV260 total it moves; every report shows both.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/cpu_cost.h"
#include "sw/slam.h"

namespace sim {

// The reading the evidence supports (figure9.cpp's evidence list, README's NUS section).
inline constexpr sw::FineGrid kDefaultFineGrid = sw::FineGrid::every_scan;
inline constexpr const char* kFineGridNames[] = {"key_scans", "every_scan"};
inline std::string fine_grid_name(sw::FineGrid g) { return kFineGridNames[int(g)]; }
inline sw::FineGrid other_reading(sw::FineGrid g) {
  return g == sw::FineGrid::key_scans ? sw::FineGrid::every_scan : sw::FineGrid::key_scans;
}

// What a SLAM run under one reading gives the profile.
struct ReadingRun {
  sw::FineGrid reading = kDefaultFineGrid;
  sw::SlamProfile profile;
  uint64_t scans = 0;
  uint64_t fine_grids = 0, coarse_grids = 0;  // distance transforms run on each
  uint64_t fine_cells = 0;                    // cells of all the fine grids
};

// One row of Figure 9 as published: exclusive and inclusive seconds and shares.
struct Figure9Row {
  std::string function;
  double exclusive_s, inclusive_s, exclusive_pct, inclusive_pct;
  std::string module;
};
// Every row of Figure 9, in its order.
const std::vector<Figure9Row>& figure9_published();

// The profile under `run`'s reading on `desktop`: a row for each of Figure 9's functions
// with a counterpart (published and simulated seconds and shares, with the errors), the
// calls out our measured mixes count inside a caller (roundf, ceilf, sincosf), our
// functions Figure 9 has no row for, Figure 9's functions with no counterpart, and the
// ratios the readings are told apart by. The simulated rows add up to the run's total.
nlohmann::json figure9_profile(const ReadingRun& run, const models::CpuCost& desktop);

// The evidence each reading is weighed by, from both readings' profiles (each a
// figure9_profile): the document's facts, each reading's value, and which reading is
// nearer. None of it is the KV260 total the reading moves.
nlohmann::json figure9_evidence(const nlohmann::json& key_scans, const nlohmann::json& every_scan);

// REPRODUCTION.md's section: both readings' profiles side by side, their figures and
// the evidence for the default. `figure9` is the summary's "figure9" object.
std::string figure9_markdown(const nlohmann::json& figure9);

}  // namespace sim
