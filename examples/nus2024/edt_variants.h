// The EDT kernel in both forms, ours (hls/edt.h: integer compares in the bounded window,
// roots from a ROM) and the NUS document's 9.6.2 (hls/edt_doc.h: the float minDist^2
// compare and a square root on each improvement), on two 10 x 10 maps: a crop of a grid
// the SLAM builds (the document's C/RTL co-simulation ran "a subset of the full map") and a
// seeded random bitmap (its C verification's input). Predicted figures, not published.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "examples/nus2024/slam_experiment.h"

namespace sim {

// Adds summary["edt_variants"] and returns the REPRODUCTION.md section for it; published_s
// is the document's 10 x 10 latency (p2.kria.hls.edt_latency_s).
std::string edt_variants_section(const SlamExperiment& e, double published_s, nlohmann::json& summary);

}  // namespace sim
