#include "sim/mixes.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <vector>

#include <fmt/format.h>

#include "sim/hash.h"

namespace sim {
namespace fs = std::filesystem;

models::MixTable load_mix_table(const std::string& file, const TreeSource* source) {
  models::MixTable t;
  Section root = Section::load(file, nullptr, source);
  t.name = root.text("mixes");
  {
    Section o = root.section("origin");
    const std::string how = o.choice("how", {"measured", "by hand"});
    if (how == "measured") {
      t.origin = fmt::format("measured: {} under {}, {} {}", o.text("target"), o.text("emulator"), o.text("compiler"),
                             o.text("flags"));
      o.text("sources_xxh3");
      o.text("tool");
    } else {
      t.origin = "written by hand: " + o.text("why");
    }
    o.finish();
  }
  std::map<std::string, size_t> index;
  for (size_t l = 0; l < sw::kLoops; ++l) index[std::string(sw::kLoopKeys[l])] = l;
  std::set<std::string> keys;
  for (const auto& [k, v] : index) keys.insert(k);
  Section loops = root.section("loops");
  for (const auto& kv : loops.node()) {
    const std::string key = kv.first.as<std::string>();
    const auto it = index.find(key);
    if (it == index.end()) loops.fail(kv.first, key, fmt::format("not a loop of sw/ (closest: {})", closest(key, keys)));
    Section body = loops.section(key);
    models::ClassCounts& c = t.per_iteration[it->second];
    Section classes = body.section("per_iteration");
    for (size_t k = 0; k < models::kInsnClasses; ++k) {
      const std::string cls(models::kInsnClassNames[k]);
      c[k] = classes.number(cls, 0, 1e9, 0.0);
    }
    classes.finish();
    if (body.has("calls")) {
      Section calls = body.section("calls");
      for (const auto& callee : calls.node()) {
        const std::string name = callee.first.as<std::string>();
        t.calls[it->second][name] = calls.number(name, 0, 1e9);
      }
      calls.finish();
    }
    if (body.has("fit")) {
      Section fit = body.section("fit");
      fit.integer("workloads", 1, 1000);
      fit.number("max_error_pct", 0, 1e6);
      fit.number("uncharged_per_region", -1e12, 1e12, 0.0);
      fit.boolean("folded", false);
      fit.finish();
    }
    body.finish();
    t.present[it->second] = true;
  }
  loops.finish();
  root.finish();
  return t;
}

UserMix load_user_mix(const std::string& file) {
  UserMix m;
  m.file = file;
  Section root = Section::load(file, nullptr);
  m.name = root.text("user_mix");
  m.table = root.text("table");
  {
    Section o = root.section("origin");
    o.choice("how", {"measured"});
    m.origin = fmt::format("measured by scripts/measure-loop.sh: {} {}, under {}", o.text("compiler"), o.text("flags"),
                           o.text("emulator"));
    if (!o.has("sizes") || !o.node()["sizes"].IsSequence())
      o.fail(o.node()["sizes"], "sizes", "expected the list of iteration counts measured");
    m.largest_error_pct = o.number("largest_error_pct", 0, 1e6);
    o.has("clamped_at_zero");
    o.finish();
  }
  for (const char* part : {"per_iteration", "per_call"}) {
    Section classes = root.section(part);
    models::ClassCounts& c = std::string(part) == "per_call" ? m.per_call : m.per_iteration;
    for (size_t k = 0; k < models::kInsnClasses; ++k) c[k] = classes.number(std::string(models::kInsnClassNames[k]), 0, 1e9, 0.0);
    classes.finish();
  }
  root.finish();
  return m;
}

std::string mix_sources_hash(const std::string& source_root) {
  std::vector<fs::path> files;
  for (const char* dir : {"sw", "measure"})
    for (const auto& e : fs::directory_iterator(fs::path(source_root) / dir))
      if (e.is_regular_file() && (dir[0] == 's' || e.path().filename().string().rfind("mix_", 0) == 0))
        files.push_back(fs::relative(e.path(), source_root));
  std::sort(files.begin(), files.end());
  ContentHash h;
  for (const auto& f : files) h.add(f.generic_string()).add_file((fs::path(source_root) / f).string());
  return h.hex();
}

}  // namespace sim
