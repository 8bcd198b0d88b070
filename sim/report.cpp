#include "sim/report.h"
#include "sim/edt_variants.h"
#include "sim/provenance.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <fstream>

#include <fmt/format.h>

#include "sim/desktop_builds.h"
#include "sim/figure9.h"
#include "sim/recognition_report.h"
#include "sim/files.h"
#include "sim/resources.h"
#include "sim/rtl_full_size.h"
#include "sim/selection.h"

namespace sim {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

void write_text(const fs::path& p, const std::string& s) {
  std::ofstream f(p);
  f << s;
  if (!f) throw std::runtime_error("cannot write " + p.string());
}

std::string run_report(const Experiment& e, const json& s) {
  const json& f = s["figures"];
  std::string r = fmt::format("# {} on {}\n\n", e.name, e.platform.name);
  r += fmt::format("Config: `{}`. Workload: {} cloud, {} points, {} kept by segmentation, box slicing "
                   "over {} points ({} point-box assignments).\n\n",
                   fs::path(e.file).filename().string(), s["workload"]["cloud"].get<std::string>(),
                   s["workload"]["points"].get<uint64_t>(), s["workload"]["kept_points"].get<uint64_t>(),
                   s["workload"]["box_slicing_points"].get<uint64_t>(),
                   s["workload"]["box_assignments"].get<uint64_t>());
  r += "| figure | simulated |\n|---|---:|\n";
  for (auto it = f.begin(); it != f.end(); ++it) r += fmt::format("| {} | {:.3f} |\n", it.key(), it.value().get<double>());
  r += "\n## Accelerated stages\n\nWhat each stage's time went on: the kernel computing, the rest of the stage (the "
       "kernel waiting for the program and the bus, or not yet started), and the time its bytes need at the "
       "bus's bandwidth.\n\n"
       "| stage | total ms | kernel computing ms | kernel not computing ms | bus transfer ms |\n|---|---:|---:|---:|---:|\n";
  for (const char* st : {"og", "pf", "bs"}) {
    const json& x = s["stages"][st];
    r += fmt::format("| {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} |\n", st, x["total_ms"].get<double>(),
                     x["kernel_compute_ms"].get<double>(), x["kernel_not_computing_ms"].get<double>(),
                     x["bus_transfer_ms"].get<double>());
  }
  r += fmt::format("\nThe program's CPU time (both cores: packing, system calls, copies): segmentation {:.3f} ms, "
                   "box slicing {:.3f} ms.\n",
                   s["cpu"]["segmentation_ms"].get<double>(), s["cpu"]["box_slicing_ms"].get<double>());
  r += "\n## Kernel cycles (Verilated RTL)\n\n| kernel | cycles | of which stalled |\n|---|---:|---:|\n";
  for (const char* k : {"og", "pf", "bs"})
    r += fmt::format("| {} | {} | {} |\n", k, s["kernels"][k]["cycles"].get<uint64_t>(),
                     s["kernels"][k]["stall_cycles"].get<uint64_t>());
  r += fmt::format("\nOutputs equal the software's: kept points {}, boxes {}.\n",
                   s["checks"]["kept_points_match_software"].get<bool>() ? "yes" : "NO",
                   s["checks"]["boxes_match_software"].get<bool>() ? "yes" : "NO");
  if (s.contains("recognition")) r += recognition_report(s);
  r += "\n## Calibrated parameters\n\n";
  if (s["calibrated_parameters"].empty()) r += "None.\n";
  for (const auto& c : s["calibrated_parameters"])
    r += fmt::format("- `{}` = {} fitted to `{}`. {}\n", c["parameter"].get<std::string>(),
                     c["value"].get<double>(), c["figure"].get<std::string>(), c["note"].get<std::string>());
  return r;
}

}  // namespace

void write_run(const std::string& dir, const Experiment& e, const RunResult& r) {
  StagedDir d(dir);
  write_text(d.path() / "summary.json", r.summary.dump(2) + "\n");
  write_text(d.path() / "host.json", r.host.dump(2) + "\n");
  write_text(d.path() / "report.md", run_report(e, r.summary));
  if (r.summary.contains("recognition")) write_recognition_outputs(d.path(), r.summary);
  d.commit();
}

void write_offload_run(const std::string& dir, const OffloadExperiment& e, const std::string& trace_path) {
  const RunResult r{in_children({[&] { return run_offload_experiment(e, trace_path).summary; }})[0], json::object()};
  StagedDir d(dir);
  write_text(d.path() / "summary.json", r.summary.dump(2) + "\n");
  const json& f = r.summary["figures"];
  std::string md = fmt::format("# {}: {} through {} on {}\n\n{} words in, {} words out.\n\n| part | us |\n|---|---:|\n",
                               e.name, e.kernel, e.integration, e.platform.name, e.words, r.summary["offload"]["words_out"].get<uint64_t>());
  for (const char* k : {"setup_us", "cache_us", "compute_us", "transfer_us", "total_us", "cpu_busy_us"})
    md += fmt::format("| {} | {:.3f} |\n", k, f[k].get<double>());
  write_text(d.path() / "report.md", md);
  d.commit();
}

std::vector<Published> load_published(const std::string& file) {
  Section root = Section::load(file, nullptr);
  root.text("paper");
  root.text("document");
  std::vector<Published> out;
  YAML::Node figs = YAML::LoadFile(file)["figures"];
  Section fs_ = root.section("figures");
  for (auto it = figs.begin(); it != figs.end(); ++it) {
    const std::string id = it->first.Scalar();
    Section f = fs_.section(id);
    Published p{id, f.text("unit"), f.text("source"), f.number("value", -1e300, 1e300), {}};
    if (f.has("derived_from")) {
      const YAML::Node list = f.node()["derived_from"];
      if (!list.IsSequence() || list.size() == 0) f.fail(list, "derived_from", "expected a list of figure ids");
      for (const auto& n : list) {
        if (!n.IsScalar()) f.fail(n, "derived_from", "expected a figure id");
        p.derived_from.push_back(n.Scalar());
      }
    }
    f.finish();
    out.push_back(std::move(p));
  }
  // Checked once all are read: a derivation may name a figure listed after it.
  std::set<std::string> ids;
  for (const auto& p : out) ids.insert(p.id);
  for (const auto& p : out) {
    Section f = fs_.section(p.id);
    for (size_t i = 0; i < p.derived_from.size(); ++i) {
      const std::string& from = p.derived_from[i];
      if (from == p.id || !ids.count(from))
        f.fail(f.node()["derived_from"][i], "derived_from",
               fmt::format("'{}' is not another figure of this file (did you mean '{}'?)", from, closest(from, ids)));
    }
  }
  fs_.finish();
  root.finish();
  return out;
}

// Each must be one of the paper's published figures: a misspelt id would otherwise leave
// that figure marked predicted.
std::set<std::string> calibrated_figures(const std::vector<const Platform*>& platforms,
                                         const std::vector<Published>& published, const std::string& published_file) {
  std::set<std::string> ids, out;
  for (const auto& p : published) ids.insert(p.id);
  for (const auto* platform : platforms)
    for (const auto& q : platform->params) {
      if (q.calibrated.empty()) continue;
      if (!ids.count(q.calibrated))
        throw ConfigError(fmt::format("{}: {}.calibrated: '{}' is not a figure of {} (did you mean '{}'?)", q.where, q.key,
                                      q.calibrated, published_file, closest(q.calibrated, ids)),
                          platform->file, q.key, "calibrated to an unknown figure");
      out.insert(q.calibrated);
    }
  return out;
}

std::string figures_table(const std::vector<Published>& published, const json& f,
                          const std::set<std::string>& calibrated, json& figures) {
  std::string md =
      "| figure | published | simulated | unit | error | basis | derived from | source |\n|---|---:|---:|---|---:|---|---|---|\n";
  size_t independent = 0, within = 0;
  for (const auto& p : published) {
    const std::string key = p.id.substr(3);  // "p1." / "p2."
    if (!f.contains(key)) continue;
    const double sim = f[key].get<double>();
    const double err = (sim / p.value - 1) * 100;
    const std::string basis = calibrated.count(p.id) ? "calibrated" : "predicted";
    json row = {{"id", p.id}, {"published", p.value}, {"simulated", sim}, {"unit", p.unit},
                {"error_pct", std::round(err * 100) / 100}, {"basis", basis}, {"derived", p.derived()}};
    std::string from;
    if (p.derived()) {
      row["derived_from"] = p.derived_from;
      for (const auto& d : p.derived_from) from += (from.empty() ? "" : ", ") + d;
    } else {
      ++independent;
      within += std::abs(err) <= 15;
    }
    figures.push_back(row);
    md += fmt::format("| {} | {} | {:.4g} | {} | {:+.1f} % | {} | {} | {} |\n", p.id, p.value, sim, p.unit, err, basis,
                      from.empty() ? "" : from, p.source);
  }
  md += fmt::format("\n{} of the {} independent figures are within 15 %. A derived figure (the document computed it "
                    "from the figures it names) is shown but not counted again: its error follows from theirs.\n",
                    within, independent);
  return md;
}

namespace {

// The three kernels' resources from yosys synth_xilinx (results/resources/), as figures
// to set beside Table III; empty if this RTL has not been synthesised.
json kernel_resource_figures() {
  const fs::path src = COSIM_SOURCE_DIR;
  const ResourceCache cache{(src / "rtl").string(), (src / "results/resources").string(), false};
  Resources ours;
  try {
    for (const char* k : {"og_kernel", "pf_kernel", "bs_kernel"}) ours += kernel_resources({k, {}}, "xc7", cache);
  } catch (const std::exception&) {
    return json::object();
  }
  return {{"res.lut", ours.lut}, {"res.ff", ours.ff}, {"res.bram", ours.bram36}, {"res.dsp", ours.dsp}};
}

void reproduce_nus2024(const std::string& dir, const RunOptions& o) {
  const fs::path src = COSIM_SOURCE_DIR;
  const std::string published_file = "configs/published/nus2024.yaml";
  const auto published = load_published((src / published_file).string());
  const SlamExperiment e = load_slam_experiment((src / "configs/experiments/nus2024.yaml").string());
  const std::set<std::string> calibrated =
      calibrated_figures({&e.desktop, &e.kria, &e.esp32}, published, published_file);
  StagedDir d(dir);
  const fs::path run = d.path() / "nus2024";
  fs::create_directories(run);
  RunResult r = run_slam_experiment(e, o, run.string());
  json figures = json::array();
  std::string md = "# Reproduction of the NUS document (Lynthia and Jain, 2023/24): SLAM on the desktop and the KV260\n\n";
  md += "Every simulated value comes from the models: the platforms' cost models charging what the SLAM executed, "
        "the AXI DMA model, and the EDT IP's schedule (verified against its RTL). Config: "
        "`configs/experiments/nus2024.yaml`.\n\n";
  md += figures_table(published, r.summary["figures"], calibrated, figures);
  const json& a = r.summary["accelerator"];
  md += fmt::format("\nBeyond the document's method: the EDT IP on the maps the SLAM really builds takes {:.4f} s a grid "
                    "(against the {:.6f} s of the {}-cell-side map), and the {}-scan total with it is {:.1f} s, not {:.1f} s. "
                    "See `nus2024/report.md`.\n",
                    a["edt_latency_mean_per_grid_s"].get<double>(), a["edt_latency_small_map_s"].get<double>(),
                    e.hls_map_side, r.summary["workload"]["scans"].get<uint64_t>(), a["total_full_size_s"].get<double>(), a["total_document_method_s"].get<double>());
  if (a.contains("rtl_full_size")) md += rtl_full_size_section(a["rtl_full_size"]);
  // Figure 9 row by row under each reading of its two transforms, and the evidence.
  md += figure9_markdown(r.summary["figure9"]);
  auto pub = [&](const std::string& id) {
    for (const auto& p : published)
      if (p.id == id) return p.value;
    throw std::runtime_error(published_file + " has no " + id);
  };
  md += desktop_build_section(e.desktop, r.summary["desktop"], r.summary.value("desktop_builds", json::array()),
                              pub("p2.desktop.sw.total_s"));
  md += edt_variants_section(e, pub("p2.kria.hls.edt_latency_s"), r.summary);
  md += provenance_section({&e.desktop, &e.kria, &e.esp32}, {"edt.", "slam.", "dma.", "fifo.", "edt_offload.", "esp32."},
                           "configs/published/wave1/nus2024.figures.json", figures);
  md += "\nCalibrated parameters (fitted to the figure named, and only to it):\n\n";
  for (const auto& c : r.summary["calibrated_parameters"])
    md += fmt::format("- {}: `{}` = {} fitted to `{}`: {}\n", c["platform"].get<std::string>(), c["parameter"].get<std::string>(),
                      c["value"].get<double>(), c["figure"].get<std::string>(), c["note"].get<std::string>());
  write_text(d.path() / "figures.json", figures.dump(2) + "\n");
  write_text(d.path() / "REPRODUCTION.md", md);
  write_text(run / "summary.json", r.summary.dump(2) + "\n");
  write_text(run / "host.json", r.host.dump(2) + "\n");
  write_text(run / "report.md", slam_report(e, r.summary));
  d.commit();
}

}  // namespace

void write_slam_run(const std::string& dir, const SlamExperiment& e, const RunOptions& o) {
  StagedDir d(dir);
  const RunResult r = run_slam_experiment(e, o, d.path().string());
  write_text(d.path() / "summary.json", r.summary.dump(2) + "\n");
  write_text(d.path() / "host.json", r.host.dump(2) + "\n");
  write_text(d.path() / "report.md", slam_report(e, r.summary));
  d.commit();
}

void reproduce(const std::string& paper, const std::string& dir, const RunOptions& o) {
  if (paper == "nus2024") return reproduce_nus2024(dir, o);
  if (paper != "cabanes2019")
    throw ConfigError(fmt::format("--paper {}: no such paper (did you mean '{}'?)", paper,
                                  closest(paper, {"cabanes2019", "nus2024"})));
  const fs::path src = COSIM_SOURCE_DIR;
  const std::string published_file = "configs/published/cabanes2019.yaml";
  const auto published = load_published((src / published_file).string());
  const Experiment e = load_experiment((src / "configs/experiments/cabanes2019.yaml").string());
  const std::set<std::string> calibrated =
      calibrated_figures({&e.platform}, published, published_file);
  RunOptions quiet = o;
  quiet.progress = false;
  const std::vector<RunResult> results = run_isolated({e}, quiet);
  const RunResult& r = results[0];

  json f = r.summary["figures"];
  f.update(kernel_resource_figures());
  json figures = json::array();
  std::string md = "# Reproduction of Cabanes et al. (2019), Tables II and III\n\n";
  md += fmt::format("Every simulated value below comes from the models: the A9 cost model for the "
                    "software, the Verilated kernels inside the SystemC ZedBoard for the hardware. "
                    "Config: `configs/experiments/{}`; platform: `configs/platforms/{}`.\n\n",
                    fs::path(e.file).filename().string(), fs::path(e.platform.file).filename().string());
  md += figures_table(published, f, calibrated, figures);
  md += selection_section(e, published, select_readings(e, published, o));
  md += "\nCalibrated parameters (fitted to the figure named, and only to it):\n\n";
  for (const auto& p : e.platform.params)
    if (!p.calibrated.empty())
      md += fmt::format("- `{}` = {} fitted to `{}`: {}\n", p.key, p.value, p.calibrated, p.note);
  md += provenance_section({&e.platform}, {"seg.", "box.", "xillybus."}, "configs/published/wave1/cabanes2019.figures.json",
                           figures);
  md += "\n## Resources (Table III)\n\nThe `p1.res.*` rows above are our og + pf + bs kernels synthesised with yosys "
        "`synth_xilinx -family xc7` (results/resources/; LUTs include LUTRAM), beside Table III's whole PL. They are "
        "not like for like, in two ways. Table III also holds the Xillybus core, which we do not synthesise (its "
        "netlist is not public). And our RTL keeps the HLS schedule's cycles with simpler operators. Its dividers "
        "are multi-cycle, two quotient bits a cycle, and serve divisions in states that never overlap, as HLS binds "
        "its cores (rtl/fp32_div_iter.sv). Its other float32 operators are combinational (bs shares its adders and "
        "remainder units across states the same way; og and pf have one per use), where HLS shares pipelined "
        "operator cores and registers their stages. Hence more LUTs and far fewer flip-flops. "
        "Nothing was fitted to these rows.\n";
  md += "\nSee `cabanes2019/report.md` for the run itself (stages, kernel cycles, bus traffic).\n";

  StagedDir d(dir);
  write_text(d.path() / "figures.json", figures.dump(2) + "\n");
  write_text(d.path() / "REPRODUCTION.md", md);
  {
    const fs::path run = d.path() / "cabanes2019";
    fs::create_directories(run);
    write_text(run / "summary.json", r.summary.dump(2) + "\n");
    write_text(run / "host.json", r.host.dump(2) + "\n");
    write_text(run / "report.md", run_report(e, r.summary));
  }
  d.commit();
}

}  // namespace sim
