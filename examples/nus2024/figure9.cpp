#include "examples/nus2024/figure9.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace sim {
using nlohmann::json;

const std::vector<Figure9Row>& figure9_published() {
  // Figure 9 of the NUS document (section 10), as printed: exclusive s, inclusive s,
  // % exclusive, % inclusive, module. KERNELBASE's rows are unnamed addresses.
  static const std::vector<Figure9Row> rows = {
      {"euclidean_distance_transform2", 227.90, 227.90, 89.98, 89.98, "C_test_pro"},
      {"euclidean_distance_transform", 17.42, 17.42, 6.88, 6.88, "C_test_pro"},
      {"roundf", 2.43, 3.24, 0.96, 1.28, "C_test_pro"},
      {"FastMatch2", 1.22, 4.29, 0.48, 1.69, "C_test_pro"},
      {"[00007FFA2FBB2EF9]", 0.94, 0.94, 0.37, 0.37, "KERNELBASE"},
      {"[00007FFA2FBB2C0D]", 0.81, 0.81, 0.32, 0.32, "KERNELBASE"},
      {"ceilf", 0.81, 0.81, 0.32, 0.32, "C_test_pro"},
      {"LdrInitializeThunk", 0.47, 0.47, 0.19, 0.19, "ntdll"},
      {"[00007FFA2FC28A90]", 0.14, 0.44, 0.06, 0.18, "KERNELBASE"},
      {"mingw_sformat", 0.10, 0.51, 0.04, 0.20, "C_test_pro"},
      {"in_ch", 0.08, 0.17, 0.03, 0.07, "C_test_pro"},
      {"[00007FFA2FBE0E34]", 0.07, 0.08, 0.03, 0.03, "KERNELBASE"},
      {"_strtodg", 0.07, 0.18, 0.03, 0.07, "C_test_pro"},
      {"[00007FFA2FBCE0CA]", 0.06, 0.06, 0.02, 0.02, "KERNELBASE"},
      {"[00007FFA2FBD06EA]", 0.06, 0.08, 0.02, 0.03, "KERNELBASE"},
      {"sincosf", 0.05, 0.05, 0.02, 0.02, "C_test_pro"},
      {"FastMatch", 0.05, 0.21, 0.02, 0.08, "C_test_pro"},
      {"[00007FFA2FBACB80]", 0.04, 0.06, 0.02, 0.02, "KERNELBASE"},
      {"[00007FFA2FBB1755]", 0.04, 0.04, 0.02, 0.02, "KERNELBASE"},
      {"[00007FFA2FBACADC]", 0.03, 0.03, 0.01, 0.01, "KERNELBASE"},
      {"[00007FFA2FBCE11A]", 0.03, 0.06, 0.01, 0.02, "KERNELBASE"},
      {"[00007FFA2FBE0D60]", 0.03, 0.03, 0.01, 0.01, "KERNELBASE"},
      {"rvOK", 0.02, 0.10, 0.01, 0.04, "C_test_pro"},
      {"[00007FFA2FBCE73C]", 0.02, 0.02, 0.01, 0.01, "KERNELBASE"},
      {"resize_wbuf", 0.02, 0.02, 0.01, 0.01, "C_test_pro"},
      {"[00007FFA2FBCE0BC]", 0.02, 0.02, 0.01, 0.01, "KERNELBASE"},
      {"_rshift_D2A", 0.01, 0.01, 0.00, 0.00, "C_test_pro"},
      {"RtlEnterCriticalSection", 0.01, 0.01, 0.00, 0.00, "ntdll"},
      {"_gdtoa", 0.01, 0.02, 0.00, 0.01, "C_test_pro"},
      {"[00007FFA2FBE0DAF]", 0.01, 0.01, 0.00, 0.00, "KERNELBASE"},
      {"_lo0bits_D2A", 0.01, 0.01, 0.00, 0.00, "C_test_pro"},
  };
  return rows;
}

namespace {

// The document's total: 227.9 s over 89.98 % (section 10).
constexpr double kPublishedTotal = 227.90 / 0.8998;
// Section 15.3.2: 227.9 s over 1000 scans; Table 8: EDT2's input, 400 x 400 words a scan.
constexpr double kPublishedEdt2PerScan = 0.2279;
constexpr double kPublishedEdt2Cells = 400.0 * 400.0;

const Figure9Row& published(const std::string& name) {
  for (const auto& r : figure9_published())
    if (r.function == name) return r;
  throw std::logic_error("Figure 9 has no " + name);
}

// Why a row of Figure 9 has no counterpart in our SLAM.
std::string no_counterpart_reason(const Figure9Row& r) {
  if (r.module == "KERNELBASE" || r.module == "ntdll") return "Windows (the profiled process's system libraries)";
  // MinGW's printf/scanf (mingw_sformat, in_ch) and gdtoa's strtod (_strtodg, rvOK,
  // _gdtoa, _rshift_D2A, _lo0bits_D2A): the C port reads its 1000 x 1079 scans as text.
  return "the C runtime's text I/O (the C port parses its scans from text; ours are charged from parsed ranges)";
}

double calls_to(const models::CpuCost& cpu, const sw::LoopCounts& m, const std::string& callee) {
  double n = 0;
  for (size_t l = 0; l < sw::kLoops; ++l)
    for (const auto& [name, per_iteration] : cpu.params().mixes.calls[l])
      if (name.find(callee) != std::string::npos) n += double(m.n[l]) * per_iteration;
  return n;
}

double secs(const models::CpuCost& cpu, const sw::LoopCounts& m) { return cpu.cycles(m) / cpu.params().clock_hz; }

double pct_error(double simulated, double published) { return published > 0 ? (simulated / published - 1) * 100 : 0; }

}  // namespace

json figure9_profile(const ReadingRun& run, const models::CpuCost& desktop) {
  const sw::SlamProfile& p = run.profile;
  const sw::LoopCounts edt_coarse = p.edt - p.edt_fine, match_coarse = p.scan_match - p.scan_match_fine;
  // Our functions, each once: Figure 9's counterpart (or none) and which of its seconds
  // compare. A matcher's time here includes its calls out (the measured mixes count a
  // callee's instructions in its caller's loop), so it compares with FastMatch's inclusive.
  struct Ours {
    std::string function, counterpart, compared, note;
    sw::LoopCounts counts;
  };
  const std::vector<Ours> ours = {
      {"edt on the fine grids (pixel / 2)", "euclidean_distance_transform2", "exclusive", "", p.edt_fine},
      {"edt on the coarse grids (pixel)", "euclidean_distance_transform", "exclusive", "", edt_coarse},
      {"fast_match on the fine grids", "FastMatch2", "inclusive", "with its lround and sincos calls", p.scan_match_fine},
      {"fast_match on the coarse grids", "FastMatch", "inclusive", "with its lround and sincos calls", match_coarse},
      {"read_scan", "", "", "ReadAScan: not in Figure 9 (under its 0.01 s, or inlined)", p.read_scan},
      {"extract_local_map", "", "", "ExtractLocalMap: not in Figure 9 (under its 0.01 s, or inlined)", p.extract_local_map},
      {"occupancy_grid (without the EDT)", "", "", "OccuGrid: not in Figure 9 (under its 0.01 s, or inlined)", p.occupancy_grid},
      {"add_key_scan", "", "", "AddAKeyScan: not in Figure 9 (under its 0.01 s, or inlined)", p.map_update},
  };
  double total = 0;
  for (const auto& o : ours) total += secs(desktop, o.counts);
  json rows = json::array();
  for (const auto& o : ours) {
    const double s = secs(desktop, o.counts);
    json r{{"ours", o.function}, {"simulated_s", s}, {"simulated_share", total > 0 ? s / total : 0}};
    if (!o.note.empty()) r["note"] = o.note;
    if (!o.counterpart.empty()) {
      const Figure9Row& f = published(o.counterpart);
      const bool incl = o.compared == "inclusive";
      const double pub_s = incl ? f.inclusive_s : f.exclusive_s, pub_share = (incl ? f.inclusive_pct : f.exclusive_pct) / 100;
      r["function"] = f.function;
      r["compared"] = o.compared;
      r["published_s"] = pub_s;
      r["published_share"] = pub_share;
      r["error_s_pct"] = pct_error(s, pub_s);
      r["error_share_pct"] = pct_error(r["simulated_share"].get<double>(), pub_share);
    }
    rows.push_back(r);
  }
  // The calls out Figure 9 shows as their own rows. MinGW's roundf calls ceilf (roundf's
  // inclusive 3.24 s is its 2.43 s and ceilf's 0.81 s), and FastMatch's and FastMatch2's
  // inclusive time less their exclusive (3.07 + 0.16 s) is roundf's: the matchers round
  // each scan point to a cell, as ours do with lround.
  const sw::LoopCounts all_match = p.scan_match;
  sw::LoopCounts everything;
  for (const sw::LoopCounts* m : {&p.read_scan, &p.extract_local_map, &p.occupancy_grid, &p.edt, &p.scan_match, &p.map_update})
    everything += *m;
  json calls = json::array({
      json{{"function", "roundf"}, {"ours", "lround"}, {"published_exclusive_s", published("roundf").exclusive_s},
           {"published_inclusive_s", published("roundf").inclusive_s}, {"calls", calls_to(desktop, everything, "lround")},
           {"calls_in_matchers", calls_to(desktop, all_match, "lround")},
           {"note", "its time is in the rows of its callers (FastMatch2, FastMatch, occupancy_grid)"}},
      json{{"function", "ceilf"}, {"ours", "lround"}, {"published_exclusive_s", published("ceilf").exclusive_s},
           {"published_inclusive_s", published("ceilf").inclusive_s},
           {"note", "MinGW's roundf calls it; glibc's lround is one call, counted as roundf's"}},
      json{{"function", "sincosf"}, {"ours", "sincos"}, {"published_exclusive_s", published("sincosf").exclusive_s},
           {"published_inclusive_s", published("sincosf").inclusive_s}, {"calls", calls_to(desktop, everything, "sincos")},
           {"calls_in_matchers", calls_to(desktop, all_match, "sincos")},
           {"note", "its time is in the rows of its callers (three a hill-climbing iteration, one a key scan)"}},
  });
  json none = json::array();
  double none_s = 0;
  for (const auto& f : figure9_published()) {
    const std::string& n = f.function;
    const bool mapped = n == "euclidean_distance_transform2" || n == "euclidean_distance_transform" || n == "FastMatch2" ||
                        n == "FastMatch" || n == "roundf" || n == "ceilf" || n == "sincosf";
    if (mapped) continue;
    none.push_back({{"function", n}, {"module", f.module}, {"published_exclusive_s", f.exclusive_s}, {"why", no_counterpart_reason(f)}});
    none_s += f.exclusive_s;
  }
  const double edt2 = secs(desktop, p.edt_fine), edt1 = secs(desktop, edt_coarse);
  const double fm2 = secs(desktop, p.scan_match_fine), fm1 = secs(desktop, match_coarse);
  const double scans = double(std::max<uint64_t>(run.scans, 1));
  json ratios = {
      {"edt2_to_edt", {{"published", published("euclidean_distance_transform2").exclusive_s / published("euclidean_distance_transform").exclusive_s},
                       {"simulated", edt1 > 0 ? edt2 / edt1 : 0}}},
      {"fastmatch2_to_fastmatch_inclusive", {{"published", published("FastMatch2").inclusive_s / published("FastMatch").inclusive_s},
                                             {"simulated", fm1 > 0 ? fm2 / fm1 : 0}}},
      // At the document's total: the share of 253.28 s a scan, so that a reading whose
      // seconds are not the calibrated ones compares on the same footing.
      {"edt2_s_per_scan", {{"published", kPublishedEdt2PerScan}, {"simulated", total > 0 ? edt2 / total * kPublishedTotal / scans : 0}}},
      {"edt2_runs_per_scan", {{"published", 1.0}, {"simulated", double(run.fine_grids) / scans}}},
      {"edt2_cells_per_scan", {{"published", kPublishedEdt2Cells}, {"simulated", double(run.fine_cells) / scans}}},
      {"edt2_cells_per_run", {{"published", kPublishedEdt2Cells},
                              {"simulated", run.fine_grids ? double(run.fine_cells) / double(run.fine_grids) : 0}}},
  };
  return {{"reading", fine_grid_name(run.reading)}, {"scans", run.scans}, {"fine_grids", run.fine_grids},
          {"coarse_grids", run.coarse_grids}, {"total_s", total}, {"published_total_s", kPublishedTotal},
          {"rows", rows}, {"calls_out", calls}, {"no_counterpart", none}, {"no_counterpart_published_s", none_s},
          {"ratios", ratios}};
}

json figure9_evidence(const json& key_scans, const json& every_scan) {
  // Each item: what the document says, where, and the ratio of Figure 9 or the value it
  // pins; the reading nearer it (in log ratio) is the one it supports. The text items pin
  // one EDT2 run a scan: "each scan point spending an average of 0.2279 seconds",
  // "the processing time is the same for all iterations" (15.3.2), "especially when said
  // function is used every iteration" (9.6.2), and Table 8's overhead "per scan" for one
  // 400 x 400 input.
  struct Item {
    std::string id, source;
  };
  const std::vector<Item> items = {
      {"edt2_to_edt", "Figure 9: euclidean_distance_transform2 227.90 s to euclidean_distance_transform 17.42 s"},
      {"edt2_runs_per_scan", "15.3.2 (0.2279 s a scan, the same for all iterations), 9.6.2 (used every iteration), "
                             "Table 8 (an overhead per scan for one 400 x 400 input)"},
      {"edt2_cells_per_scan", "Table 8: EDT2's input, 400 x 400 words per scan"},
      {"edt2_cells_per_run", "Table 8: EDT2's input is 400 x 400"},
      {"edt2_s_per_scan", "15.3.2: 227.9 s / 1000 scans = 0.2279 s a scan (ours: EDT2's share of the 253.28 s, a scan)"},
      {"fastmatch2_to_fastmatch_inclusive", "Figure 9: FastMatch2 4.29 s to FastMatch 0.21 s inclusive"},
  };
  json out = json::array();
  for (const auto& it : items) {
    const double pub = key_scans["ratios"][it.id]["published"].get<double>();
    const double k = key_scans["ratios"][it.id]["simulated"].get<double>(), e = every_scan["ratios"][it.id]["simulated"].get<double>();
    const double dk = std::abs(std::log(k / pub)), de = std::abs(std::log(e / pub));
    // Within 1 %, the item does not tell the readings apart.
    const std::string supports = std::abs(dk - de) < 0.01 ? "neither" : dk < de ? "key_scans" : "every_scan";
    out.push_back({{"evidence", it.id}, {"source", it.source}, {"published", pub}, {"key_scans", k}, {"every_scan", e},
                   {"supports", supports}});
  }
  return out;
}

namespace {
std::string pct(double share) { return fmt::format("{:.2f} %", 100 * share); }
std::string signed_pct(double v) { return fmt::format("{:+.1f} %", v); }
}  // namespace

std::string figure9_markdown(const json& f9) {
  const std::string def = f9["default"].get<std::string>();
  const std::string other = def == "key_scans" ? "every_scan" : "key_scans";
  const json& d = f9["readings"][def];
  const json& o = f9["readings"][other];
  std::string md = fmt::format(
      "\n## Figure 9, row by row, for each reading of its two transforms\n\n"
      "Figure 9 names two distance transforms and two matchers. Ours are LaserSLAM's: a coarse grid at `pixel_m` and "
      "a fine one at half of it, each with its EDT and its FastMatch. euclidean_distance_transform2 and FastMatch2 are "
      "read as the fine grid's (LaserSLAM's gridMap2; Table 8's 400 x 400 is our fine grid's size). The readings "
      "differ in when the fine grid is built (`slam.fine_grid`): `key_scans`, with the coarse one after each key scan, "
      "as LaserSLAM's main.m does; `every_scan`, before every refinement match, as main.m's commented-out "
      "`gridMap = OccuGrid(localMap, pixelSize/2)` would (weihaotobe94/LaserSLAM @ ec0491b0, main.m, step 4). Both build "
      "the same grids from the same local map, so the poses are the same; only the work differs. **Default: `{}`** "
      "(`examples/nus2024/nus2024.yaml`); `{}` beside it. Seconds are on the desktop's cost model. Its `cpi_scale` "
      "and the KV260's are fitted to the document's totals under the default; for `{}` they are fitted again under it, "
      "to the same figures (desktop {:.4f}, KV260 {:.4f}), so that its seconds compare too.\n\n",
      def, other, other, o["cpi_scale_refitted"]["desktop"].get<double>(), o["cpi_scale_refitted"]["kria"].get<double>());
  md += fmt::format("| Figure 9 | ours | compared | published s | share | {0} s | share | error (share) | {1} s | share | error (share) |\n"
                    "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n",
                    def, other);
  for (size_t i = 0; i < d["rows"].size(); ++i) {
    const json& r = d["rows"][i];
    const json& q = o["rows"][i];
    if (r.contains("function"))
      md += fmt::format("| {} | {} | {} | {:.2f} | {} | {:.2f} | {} | {} | {:.2f} | {} | {} |\n", r["function"].get<std::string>(),
                        r["ours"].get<std::string>(), r["compared"].get<std::string>(), r["published_s"].get<double>(),
                        pct(r["published_share"].get<double>()), r["simulated_s"].get<double>(), pct(r["simulated_share"].get<double>()),
                        signed_pct(r["error_share_pct"].get<double>()), q["simulated_s"].get<double>(),
                        pct(q["simulated_share"].get<double>()), signed_pct(q["error_share_pct"].get<double>()));
    else
      md += fmt::format("| (none: {}) | {} | | | | {:.2f} | {} | | {:.2f} | {} | |\n", r["note"].get<std::string>(), r["ours"].get<std::string>(),
                        r["simulated_s"].get<double>(), pct(r["simulated_share"].get<double>()), q["simulated_s"].get<double>(),
                        pct(q["simulated_share"].get<double>()));
  }
  md += fmt::format("| total | | | {:.2f} | | {:.2f} | | | {:.2f} | | |\n\n", d["published_total_s"].get<double>(),
                    d["total_s"].get<double>(), o["total_s"].get<double>());
  md += "Calls out that Figure 9 lists as rows and our measured mixes count inside their callers' loops (so their time is "
        "in those rows, not apart):\n\n";
  for (const auto& c : d["calls_out"]) {
    md += fmt::format("- {} ({} exclusive, {} inclusive in Figure 9): ours is `{}`", c["function"].get<std::string>(),
                      fmt::format("{:.2f} s", c["published_exclusive_s"].get<double>()),
                      fmt::format("{:.2f} s", c["published_inclusive_s"].get<double>()), c["ours"].get<std::string>());
    if (c.contains("calls"))
      md += fmt::format(", {:.4g} calls ({:.4g} from the matchers)", c["calls"].get<double>(), c["calls_in_matchers"].get<double>());
    md += "; " + c["note"].get<std::string>() + ".\n";
  }
  md += fmt::format("\nFigure 9's rows with no counterpart ({:.2f} s in all): ", d["no_counterpart_published_s"].get<double>());
  {
    std::string windows, text;
    for (const auto& n : d["no_counterpart"]) {
      std::string& to = n["module"] == "C_test_pro" ? text : windows;
      to += (to.empty() ? "" : ", ") + n["function"].get<std::string>();
    }
    md += "Windows' KERNELBASE and ntdll (" + windows + "); the C runtime's text I/O (" + text +
          "): the C port parses its scans from text, ours are charged from the parsed ranges.\n";
  }
  md += fmt::format("\nThe evidence for the default, none of it the KV260 total the reading moves (nearer in log ratio; "
                    "within 1 % of each other: neither):\n\n| evidence | document | key_scans | every_scan | supports | source |\n"
                    "|---|---:|---:|---:|---|---|\n");
  int for_default = 0, against = 0;
  for (const auto& ev : f9["evidence"]) {
    md += fmt::format("| {} | {:.4g} | {:.4g} | {:.4g} | {} | {} |\n", ev["evidence"].get<std::string>(), ev["published"].get<double>(),
                      ev["key_scans"].get<double>(), ev["every_scan"].get<double>(), ev["supports"].get<std::string>(),
                      ev["source"].get<std::string>());
    for_default += ev["supports"] == def;
    against += ev["supports"] == other;
  }
  md += fmt::format("\nOf these, {} support `{}` and {} `{}`.", for_default, def, against, other);
  md += fmt::format(" Figure 9's EDT2 share is {} under `{}` and {} under `{}`, against its 89.98 %.\n",
                    pct(d["rows"][0]["simulated_share"].get<double>()), def, pct(o["rows"][0]["simulated_share"].get<double>()), other);
  md += "\nWhat follows from each reading (the document's method subtracts EDT2, the fine grids' transform, from the KV260's "
        "software total; the EDT IP takes the fine grids, the coarse ones staying on the A53):\n\n"
        "| figure | " + def + " | " + other + " |\n|---|---:|---:|\n";
  for (const auto& [key, what] : std::vector<std::pair<std::string, std::string>>{
           {"desktop.sw.edt2_share", "desktop EDT2 share"},
           {"desktop.sw.total_s", "desktop total, s"},
           {"kria.sw.total_s", "KV260 software total, s"},
           {"kria.sw.edt2_s", "KV260 EDT2, s"},
           {"kria.hw.total_s", "KV260 + IP, the document's method, s"},
           {"total_full_size_s", "KV260 + IP, full-size maps (per-grid models), s"},
           {"cosim_all_scans_s", "KV260 + IP, co-simulated, s"}})
    md += fmt::format("| {} | {:.4g} | {:.4g} |\n", what, d["figures"][key].get<double>(), o["figures"][key].get<double>());
  return md;
}

}  // namespace sim
