// hls/schedule.h's rules against real HLS reports: hls/hls_reports.yaml holds non-pipelined
// loops from public Vivado/Vitis HLS synthesis reports, each with its body's operation chain
// in OperatorLatency's names. Predicting each loop's iteration latency from that chain with
// kZynq7000At100MHz must land exactly on the report's figure plus the measured difference
// recorded beside it (0 where the rules agree). A change to an operator latency or to the
// loop rule therefore fails here until the table's differences are argued again against the
// reports (hls/HLS_REPORTS.md).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <map>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include "hls/schedule.h"

namespace {

using Range = std::array<int, 2>;  // the report's [min, max]

struct ReportedLoop {
  std::string id, parent, repository, commit, report, source, tool, part, loop;
  double clock_ns = 0;
  bool has_trip = false, has_latency = false;
  Range trip{}, iteration{}, latency{}, difference{};
  std::array<std::string, 2> chain;
};

Range range_of(const YAML::Node& n) { return {n[0].as<int>(), n[1].as<int>()}; }

std::vector<ReportedLoop> load_table() {
  const YAML::Node root = YAML::LoadFile(std::string(COSIM_SOURCE_DIR) + "/hls/hls_reports.yaml");
  std::vector<ReportedLoop> loops;
  for (const auto& n : root["loops"]) {
    ReportedLoop l;
    l.id = n["id"].as<std::string>();
    if (n["parent"]) l.parent = n["parent"].as<std::string>();
    for (auto [field, key] : std::vector<std::pair<std::string*, const char*>>{
             {&l.repository, "repository"}, {&l.commit, "commit"}, {&l.report, "report"}, {&l.source, "source"},
             {&l.tool, "tool"}, {&l.part, "part"}, {&l.loop, "loop"}})
      *field = n[key].as<std::string>();
    l.clock_ns = n["clock_ns"].as<double>();
    l.has_trip = !n["trip"].IsNull();
    if (l.has_trip) l.trip = range_of(n["trip"]);
    l.has_latency = !n["reported_latency"].IsNull();
    if (l.has_latency) l.latency = range_of(n["reported_latency"]);
    l.iteration = range_of(n["reported_iteration"]);
    l.difference = range_of(n["difference"]);
    l.chain = {n["chain"][0].as<std::string>(), n["chain"][1].as<std::string>()};
    loops.push_back(l);
  }
  return loops;
}

// Splits s at sep where it is not inside parentheses, trimming the parts.
std::vector<std::string> split_top(const std::string& s, char sep) {
  std::vector<std::string> parts(1);
  int depth = 0;
  for (char c : s) {
    depth += (c == '(') - (c == ')');
    if (c == sep && depth == 0)
      parts.emplace_back();
    else
      parts.back() += c;
  }
  for (auto& p : parts) {
    p.erase(0, p.find_first_not_of(' '));
    p.erase(p.find_last_not_of(' ') + 1);
  }
  return parts;
}

int operator_cycles(const hls::OperatorLatency& L, const std::string& name) {
  const std::map<std::string, int> table{
      {"fadd", L.fadd},     {"fmul", L.fmul},         {"fdiv", L.fdiv},           {"fcmp", L.fcmp},
      {"sitofp", L.sitofp}, {"fptosi", L.fptosi},     {"bram_read", L.bram_read}, {"bram_write", L.bram_write},
      {"bram_write_chained", L.bram_write_chained},
      {"stream_io", L.stream_io}, {"loop", L.loop},   {"loop_exit", L.loop_exit}, {"imul", L.imul},
      {"sdiv48", L.sdiv48},
      {"imul_wide", L.imul_wide}, {"iadd", L.iadd},   {"icmp", L.icmp}};
  const auto it = table.find(name);
  if (it == table.end()) throw std::invalid_argument("unknown chain term '" + name + "'");
  return it->second;
}

// A loop's predicted iteration latency, end 0 (the report's minimum) or 1 (its maximum).
class Predictor {
 public:
  Predictor(const std::vector<ReportedLoop>& loops, const hls::OperatorLatency& L) : loops_(loops), L_(L) {}

  int iteration(const ReportedLoop& l, int end) const { return chain(l.chain[size_t(end)], l, end); }

  int chain(const std::string& s, const ReportedLoop& l, int end) const {
    int cycles = 0;
    for (const auto& t : split_top(s, '+')) cycles += term(t, l, end);
    return cycles;
  }

 private:
  int term(const std::string& t, const ReportedLoop& l, int end) const {
    static const std::regex repeated(R"((\d+)\*(\w+))");
    std::smatch m;
    if (t.rfind("max(", 0) == 0 && t.back() == ')') {
      int longest = 0;
      for (const auto& branch : split_top(t.substr(4, t.size() - 5), ',')) longest = std::max(longest, chain(branch, l, end));
      return longest;
    }
    if (t.rfind("call:", 0) == 0) return std::stoi(t.substr(5));
    if (t == "inner") {
      for (const auto& child : loops_)
        if (child.parent == l.id) return child.trip[size_t(end)] * iteration(child, end) + L_.loop_exit;
      throw std::invalid_argument(l.id + " has 'inner' but no loop names it as parent");
    }
    if (std::regex_match(t, m, repeated)) return std::stoi(m[1]) * operator_cycles(L_, m[2]);
    return operator_cycles(L_, t);
  }

  const std::vector<ReportedLoop>& loops_;
  hls::OperatorLatency L_;
};

}  // namespace

TEST(HlsReports, TableHoldsTwentyNonPipelinedLoopsEachWithItsReportAndSource) {
  const auto loops = load_table();
  EXPECT_GE(loops.size(), 20u);
  const std::regex commit(R"([0-9a-f]{40})"), owner_name(R"([\w.-]+/[\w.-]+)"), lines(R"(.+:\d+-\d+.*)");
  std::map<std::string, int> ids;
  for (const auto& l : loops) {
    EXPECT_EQ(++ids[l.id], 1) << l.id << " is listed twice";
    EXPECT_TRUE(std::regex_match(l.commit, commit)) << l.id;
    EXPECT_TRUE(std::regex_match(l.repository, owner_name)) << l.id;
    EXPECT_TRUE(std::regex_match(l.source, lines)) << l.id << ": source is path:first-last";
    EXPECT_NE(l.report.find(".rpt"), std::string::npos) << l.id;
    EXPECT_FALSE(l.tool.empty() || l.part.empty() || l.loop.empty()) << l.id;
    EXPECT_GT(l.clock_ns, 0) << l.id;
    EXPECT_LE(l.iteration[0], l.iteration[1]) << l.id;
    if (!l.parent.empty()) {
      EXPECT_TRUE(std::any_of(loops.begin(), loops.end(), [&](const ReportedLoop& p) { return p.id == l.parent; }))
          << l.id << ": parent " << l.parent << " is not in the table";
    }
  }
}

// How the reports count a non-pipelined loop: trip x iteration, worst case each iteration,
// with no exit state inside the loop's own latency (that state is charged to the parent).
// This checks the table's transcription of the reports as much as it states the rule.
TEST(HlsReports, ReportedLoopLatencyIsTripTimesIterationLatency) {
  for (const auto& l : load_table()) {
    if (!l.has_trip || !l.has_latency) continue;
    EXPECT_EQ(l.latency[0], l.trip[0] * l.iteration[0]) << l.id;
    EXPECT_EQ(l.latency[1], l.trip[1] * l.iteration[1]) << l.id;
  }
}

TEST(HlsReports, RulesPredictEachLoopWithinItsRecordedDifference) {
  const auto loops = load_table();
  const Predictor predict(loops, hls::kZynq7000At100MHz);
  for (const auto& l : loops)
    for (int end : {0, 1})
      EXPECT_EQ(l.iteration[size_t(end)] - predict.iteration(l, end), l.difference[size_t(end)])
          << l.id << (end == 0 ? " (minimum)" : " (maximum)") << ": reported " << l.iteration[size_t(end)]
          << ", predicted " << predict.iteration(l, end);
}

// The agreements are the table's claim that the rules hold for those bodies: a read with a
// compare and select chained behind it, the sitofp/fcmp/fptosi chain, and so on.
TEST(HlsReports, SomeLoopsAgreeExactlyAndEveryDisagreementIsExplained) {
  const auto loops = load_table();
  const YAML::Node root = YAML::LoadFile(std::string(COSIM_SOURCE_DIR) + "/hls/hls_reports.yaml");
  int agreeing = 0;
  for (size_t i = 0; i < loops.size(); ++i) {
    if (loops[i].difference == Range{0, 0}) ++agreeing;
    EXPECT_FALSE(root["loops"][i]["why"].as<std::string>().empty()) << loops[i].id;
  }
  EXPECT_GE(agreeing, 4);
}

// The corrections show: under the rules before them (every store a state of its own, no
// state for a loop's exit), the inner loops that end in a store chained into its data's
// state are one over their reports, and an outer loop around an inner loop without such a
// store is one under at both ends; the corrected rules agree with each.
TEST(HlsReports, TheRulesBeforeTheCorrectionsMissTheLoopsTheyFit) {
  const auto loops = load_table();
  hls::OperatorLatency before = hls::kZynq7000At100MHz;
  before.bram_write_chained = before.bram_write;
  before.loop_exit = 0;
  const Predictor corrected(loops, hls::kZynq7000At100MHz), uncorrected(loops, before);
  int checked = 0;
  for (const auto& l : loops) {
    int over = 0;
    if (l.id == "bubble_int_inner" || l.id == "bubble_n5_inner" || l.id == "insertion_int_inner" ||
        l.id == "insertion_float_inner")
      over = 1;
    else if (l.id == "bubble_float_outer")
      over = -1;
    else
      continue;
    ++checked;
    for (int end : {0, 1}) {
      EXPECT_EQ(uncorrected.iteration(l, end), l.iteration[size_t(end)] + over) << l.id;
      EXPECT_EQ(corrected.iteration(l, end), l.iteration[size_t(end)]) << l.id;
    }
  }
  EXPECT_EQ(checked, 5);
}

TEST(HlsReports, UnknownChainTermIsAnError) {
  const auto loops = load_table();
  const Predictor predict(loops, hls::kZynq7000At100MHz);
  EXPECT_THROW(predict.chain("bram_read + bram_raed", loops.front(), 0), std::invalid_argument);
  EXPECT_EQ(predict.chain("2*fmul + max(fdiv, sitofp + fcmp)", loops.front(), 0), 2 * 3 + 15);
}
