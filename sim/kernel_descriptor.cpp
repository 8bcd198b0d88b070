#include "sim/kernel_descriptor.h"

#include <cctype>
#include <filesystem>
#include <memory>
#include <set>

#include <fmt/format.h>

#include "sim/config.h"

namespace sim {
namespace fs = std::filesystem;

std::string StreamPort::pin(const std::string& signal, const std::string& naming) const {
  // signal: tdata, tvalid, tready, tlast, tkeep, tstrb
  if (naming == "vitis") {
    std::string s = signal;
    for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return name + "_" + s;
  }
  const bool into_kernel = (signal == "tready") != input;
  return name + "_" + signal + (into_kernel ? "_i" : "_o");
}

const KernelVariant& KernelDescriptor::variant(const std::string& n) const {
  for (const auto& v : variants)
    if (v.name == n) return v;
  throw std::invalid_argument(fmt::format("kernel {} has no variant {}", name, n));
}

std::vector<StreamPort> KernelDescriptor::ports_of(const KernelVariant& v) const {
  std::vector<StreamPort> p = ports;
  if (v.width_bits)
    for (auto& port : p) port.width_bits = v.width_bits;
  return p;
}

int KernelDescriptor::inputs() const {
  int n = 0;
  for (const auto& p : ports) n += p.input;
  return n;
}

namespace {

bool identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

// A list of text values at `key` (a scalar counts as a list of one).
std::vector<std::string> texts(Section& s, const std::string& key, bool required) {
  std::vector<std::string> out;
  if (!s.has(key)) {
    if (required) s.text(key);  // fails as "missing"
    return out;
  }
  const YAML::Node n = s.node()[key];
  if (n.IsScalar()) return {n.Scalar()};
  if (!n.IsSequence()) s.fail(n, key, "expected a list");
  for (const auto& e : n) {
    if (!e.IsScalar()) s.fail(e, key, "expected text in the list");
    out.push_back(e.Scalar());
  }
  return out;
}

std::string existing_file(Section& s, const std::string& key, const fs::path& dir, const std::string& rel,
                          const YAML::Node& at) {
  const fs::path p = fs::weakly_canonical(dir / rel);
  if (!fs::is_regular_file(p)) s.fail(at, key, fmt::format("no file {}", p.string()));
  return p.string();
}

int stream_width(Section& s, const std::string& key, std::optional<int64_t> def) {
  const int w = static_cast<int>(s.integer(key, 8, 1024, def));
  if (w % 8) s.fail(s.node()[key], key, fmt::format("{} bits is not a whole number of bytes (AXI4-Stream TDATA)", w));
  return w;
}

}  // namespace

KernelDescriptor load_kernel_descriptor(const std::string& file) {
  KernelDescriptor d;
  d.file = fs::weakly_canonical(file).string();
  const fs::path dir = fs::path(d.file).parent_path();
  d.dir = dir.string();
  Section root = Section::load(file, nullptr);
  d.name = root.text("kernel");
  if (!identifier(d.name)) root.fail(YAML::Node(), "kernel", fmt::format("'{}' is not a C identifier", d.name));
  d.description = root.text("description", "");
  d.top = root.text("top");
  {
    const YAML::Node n = root.node()["sources"];
    for (const std::string& src : texts(root, "sources", true)) {
      const std::string ext = fs::path(src).extension().string();
      if (ext != ".sv" && ext != ".v") root.fail(n, "sources", fmt::format("{}: expected a .sv or .v file", src));
      d.sources.push_back(existing_file(root, "sources", dir, src, n));
    }
  }
  for (const std::string& inc : texts(root, "include_dirs", false)) {
    const fs::path p = fs::weakly_canonical(dir / inc);
    if (!fs::is_directory(p)) root.fail(root.node()["include_dirs"], "include_dirs", fmt::format("no directory {}", p.string()));
    d.include_dirs.push_back(p.string());
  }
  if (d.include_dirs.empty()) {
    std::set<std::string> seen;
    for (const auto& src : d.sources)
      if (seen.insert(fs::path(src).parent_path().string()).second) d.include_dirs.push_back(fs::path(src).parent_path().string());
  }
  d.verilator_args = texts(root, "verilator_args", false);
  d.port_names = root.choice("port_names", {"suffixed", "vitis"}, "suffixed");
  const bool vitis = d.port_names == "vitis";
  d.clock = root.text("clock", vitis ? "ap_clk" : "clk_i");
  {
    Section r = root.has("reset") ? root.section("reset") : Section(std::make_shared<const std::string>(file), YAML::Node(YAML::NodeType::Map), "reset", nullptr);
    d.reset = r.text("name", vitis ? "ap_rst_n" : "rst_ni");
    d.reset_active_low = r.choice("active", {"low", "high"}, "low") == "low";
    r.finish();
  }
  d.completion = root.choice("completion", {"idle", "ap_ctrl_hs", "ap_ctrl_none"}, vitis ? "ap_ctrl_hs" : "idle");
  d.idle_signal = root.text("idle_signal", d.completion == "idle" ? "idle_o" : "ap_idle");
  d.frozen_after_cycles = static_cast<int>(root.integer("frozen_after_cycles", 2, 1 << 20, 64));
  {
    const YAML::Node ports = root.node()["ports"];
    root.has("ports");
    if (!ports.IsSequence() || ports.size() == 0) root.fail(ports, "ports", "expected a list of stream ports");
    auto f = std::make_shared<const std::string>(file);
    int outputs = 0;
    std::set<std::string> names;
    for (size_t i = 0; i < ports.size(); ++i) {
      if (!ports[i].IsMap()) root.fail(ports[i], "ports", "expected a mapping per port");
      Section s(f, ports[i], fmt::format("ports[{}]", i), nullptr);
      StreamPort p;
      p.name = s.text("name");
      if (!identifier(p.name) || !names.insert(p.name).second)
        s.fail(YAML::Node(), "name", fmt::format("'{}' is not a new identifier", p.name));
      p.input = s.choice("role", {"input", "output"}) == "input";
      p.width_bits = stream_width(s, "width", 32);
      p.tlast = s.boolean("tlast", true);
      p.tkeep = s.boolean("tkeep", false);
      p.tstrb = s.boolean("tstrb", false);
      s.finish();
      if (!p.input && ++outputs > 1) s.fail(YAML::Node(), "role", "a kernel has one output stream");
      if (p.input && outputs) s.fail(YAML::Node(), "role", "inputs come before the output");
      d.ports.push_back(p);
    }
    if (!outputs) root.fail(ports, "ports", "no port has role: output");
    if (!d.inputs()) root.fail(ports, "ports", "no port has role: input");
  }
  {
    Section vs = root.section("variants");
    std::set<std::string> all;
    for (auto it = vs.node().begin(); it != vs.node().end(); ++it) all.insert(it->first.Scalar());
    for (auto it = vs.node().begin(); it != vs.node().end(); ++it) {
      KernelVariant v;
      v.name = it->first.Scalar();
      if (!identifier(v.name)) vs.fail(it->first, v.name, "a variant's name must be a C identifier");
      if (it->second.IsDefined() && !it->second.IsNull()) {
        Section s = vs.section(v.name);
        if (s.has("params")) {
          Section ps = s.section("params");
          for (auto p = ps.node().begin(); p != ps.node().end(); ++p)
            v.params[p->first.Scalar()] = static_cast<int>(ps.integer(p->first.Scalar(), INT32_MIN, INT32_MAX));
          ps.finish();
        }
        if (s.has("width")) v.width_bits = stream_width(s, "width", {});
        for (const std::string& fam : texts(s, "resources", false)) {
          if (fam != "xc7" && fam != "xcup") s.fail(s.node()["resources"], "resources", fmt::format("'{}' is not xc7 or xcup", fam));
          v.resources.push_back(fam);
        }
        s.finish();
      } else {
        vs.has(v.name);
      }
      d.variants.push_back(v);
    }
    if (d.variants.empty()) root.fail(vs.node(), "variants", "no variant: name at least the default build");
    vs.finish();
  }
  if (root.has("golden")) {
    Section g = root.section("golden");
    const YAML::Node n = g.node()["sources"];
    for (const std::string& src : texts(g, "sources", true)) d.golden_sources.push_back(existing_file(g, "sources", dir, src, n));
    d.input_generator = g.boolean("input_generator", false);
    g.finish();
  }
  if (root.has("options")) {
    Section os = root.section("options");
    for (auto it = os.node().begin(); it != os.node().end(); ++it) {
      KernelOption o;
      o.name = it->first.Scalar();
      if (!identifier(o.name)) os.fail(it->first, o.name, "an option's name must be an identifier");
      Section s = os.section(o.name);
      s.choice("type", {"integer"});
      o.min = s.integer("min", INT64_MIN, INT64_MAX);
      o.max = s.integer("max", o.min, INT64_MAX);
      o.def = s.integer("default", o.min, o.max);
      o.description = s.text("description", "");
      s.finish();
      d.options.push_back(o);
    }
    os.finish();
  }
  root.finish();
  return d;
}

}  // namespace sim
