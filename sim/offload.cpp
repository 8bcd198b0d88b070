#include "sim/offload.h"

#include "sim/kernels.h"
#include "sim/stream_file.h"

#include <cstring>
#include <filesystem>
#include <set>

#include <fmt/format.h>
#include <systemc>

#include "models/axi_dma.h"
#include "models/axis_fifo.h"
#include "models/axis_fifo_ip.h"
#include "models/function_thread.h"
#include "models/memory.h"
#include "models/pl_domain.h"
#include "models/ps_mmio.h"
#include "models/stream_kernel.h"
#include "models/tlm_memory.h"
#include "models/tlm_mmio_target.h"
#include "models/tlm_register_port.h"
#include "models/xillybus.h"
#include "sw/axi_dma_driver.h"
#include "sw/axis_fifo_driver.h"

namespace sim {
namespace fs = std::filesystem;
using nlohmann::json;

bool is_offload_experiment(const std::string& file, const TreeSource* source) {
  return experiment_kind(file, source) == "offload";
}

OffloadExperiment load_offload_experiment(const std::string& file, const TreeSource* source) {
  OffloadExperiment e;
  e.file = file;
  Section root = Section::load(file, &e.params, source);
  e.name = root.text("experiment");
  root.choice("kind", {"offload"});
  root.text("description", "");
  const fs::path plat = fs::path(file).parent_path() / root.text("platform");
  if (const std::string why = input_file_problem(plat.string()); !why.empty())
    root.fail(YAML::Node(), "platform", fmt::format("no platform file {} ({})", plat.string(), why));
  {
    Section o = root.section("offload");
    e.kernel = o.text("kernel");
    KernelDescriptor d;
    try {
      d = kernel_descriptor(e.kernel);
    } catch (const std::invalid_argument& x) {
      o.refuse(YAML::Node(), "kernel", x.what());
    }
    if (d.inputs() != 1)
      o.refuse(YAML::Node(), "kernel", fmt::format("{} has {} input streams; the offload feeds one", e.kernel, d.inputs()));
    e.integration = o.choice("integration", {"xillybus", "axis_fifo", "axi_dma", "axi_dma_acp"});
    e.integration_at = o.where(o.node()["integration"]);
    e.binding = o.choice("binding", {"direct", "tlm"}, "direct");
    if (e.binding == "tlm" && e.integration == "xillybus")
      o.refuse(YAML::Node(), "binding", "Xillybus is reached through device files here, not a memory-mapped bus: direct only");
    e.words = static_cast<uint64_t>(o.integer("words", 8, 1 << 24));
    e.seed = static_cast<uint64_t>(o.integer("seed", 0, INT64_MAX, 1));
    if (o.has("options")) {
      // The kernel's own options in the range its descriptor declares (a grid of 0 or 129
      // once ran for ever). Another kernel's are let be, for a study sweeping offload.kernel
      // over one base; a key no descriptor declares is refused, with the closest declared.
      Section opts = o.section("options");
      for (const KernelOption& k : d.options)
        if (opts.has(k.name)) e.options[k.name] = opts.integer(k.name, k.min, k.max);
      std::set<std::string> seen;
      for (const auto& entry : models::registered_kernels())
        if (seen.insert(entry.descriptor).second)
          for (const KernelOption& k : load_kernel_descriptor(entry.descriptor).options) opts.has(k.name);
      opts.finish();
    }
    for (const KernelOption& k : d.options) e.options.emplace(k.name, k.def);
    const fs::path here = fs::path(file).parent_path();
    const models::KernelEntry& k = kernel_entry(e.kernel);
    for (auto [key, path] : {std::pair<const char*, std::string*>{"input", &e.input_file}, {"reference", &e.reference_file}})
      if (o.has(key)) {
        *path = (here / o.text(key)).string();
        if (!fs::is_regular_file(*path)) o.fail(YAML::Node(), key, fmt::format("no file {}", *path));
      }
    if (e.input_file.empty() && !k.input)
      o.fail(YAML::Node(), "kernel", fmt::format("{} has no input generator: name a file as offload.input", e.kernel));
    if (e.reference_file.empty() && !k.golden)
      o.fail(YAML::Node(), "kernel", fmt::format("{} has no golden model: name a file as offload.reference", e.kernel));
    e.xillybus_chunk_bytes = static_cast<size_t>(o.integer("xillybus_chunk_bytes", 4, 1 << 24, 4096));
    e.xillybus_tlast_on_close = o.choice("xillybus_tlast", {"never", "on_close"}, "never") == "on_close";
    o.finish();
  }
  Section fifo = root.section("axis_fifo");
  {
    Section a = root.section("acp");
    e.acp_memory_bytes_per_s = a.param("memory_mb_s", 1, 1e6).value * 1e6;
    a.finish();
  }
  e.platform = load_platform(plat.string(), source);
  e.fifo = load_axis_fifo(fifo, e.platform.pl_clock_hz);
  root.finish();
  if (e.integration == "xillybus" && !e.platform.has_xillybus)
    root.fail(YAML::Node(), "offload.integration", fmt::format("{} has no xillybus section", plat.string()));
  if (e.integration != "xillybus" && !e.platform.has_axi_dma)
    root.fail(YAML::Node(), "offload.integration",
              fmt::format("{} has no axi_dma and ps_mmio sections (the PS's register port)", plat.string()));
  return e;
}

namespace {

struct Input {
  models::Bytes bytes;
  models::Bytes expected;  // the golden model's output, or the reference file's
};

models::KernelCall call_of(const OffloadExperiment& e, const models::StreamKernel& k) {
  models::KernelCall c;
  c.variant = e.kernel;
  c.params = kernel_descriptor(e.kernel).variant(e.kernel).params;
  c.in_width_bits = k.input_width_bits(0);
  c.out_width_bits = k.output_width_bits();
  c.options = e.options;
  return c;
}

// The input (from its file, or the kernel's generator: about `words` beats), and what
// the kernel must answer (the reference file, or the golden model).
Input make_input(const OffloadExperiment& e, const models::StreamKernel& k) {
  const models::KernelEntry& entry = kernel_entry(e.kernel);
  const models::KernelCall call = call_of(e, k);
  Input r;
  try {
    r.bytes = e.input_file.empty() ? entry.input(e.words, e.seed, call) : read_stream_file(e.input_file, call.in_width_bits);
  } catch (const models::InputTooLarge& x) {
    throw Infeasible(x.what(), {"offload.words", "offload.options", "offload.kernel"}, x.what());
  }
  r.expected = e.reference_file.empty() ? golden_output(golden_label(e.kernel), entry.golden, r.bytes, call) : read_stream_file(e.reference_file, call.out_width_bits);
  return r;
}

struct Split {
  uint64_t total = 0, setup = 0, cache = 0, cpu_busy = 0;
  models::Bytes output;
  std::string error;
};

}  // namespace

KernelBuild offload_kernel_build(const OffloadExperiment& e) { return resource_build(e.kernel); }

RunResult run_offload_experiment(const OffloadExperiment& e, const std::string& trace_path) {
  const Platform& p = e.platform;
  models::PlDomain pl("pl", p.pl_clock_hz, 1000);
  auto kernel = models::make_kernel(e.kernel);
  const int in_bits = kernel->input_width_bits(0), out_bits = kernel->output_width_bits();
  // Each integration carries the widths its data sheet allows, and its stream is the
  // kernel's: a kernel of another width needs a width converter the block design lacks.
  // The keys each refusal is about, for a sweep to name the axis that caused it.
  auto refuse = [&](const std::string& why, std::vector<std::string> keys) {
    keys.insert(keys.begin(), {"offload.kernel", "offload.integration"});
    throw Infeasible(fmt::format("{}: offload.integration: {}", e.integration_at, why), keys, why);
  };
  if (in_bits != out_bits && e.integration != "axi_dma" && e.integration != "axi_dma_acp")
    refuse(fmt::format("{}'s streams are {} and {} bits; {} carries one width", e.kernel, in_bits, out_bits, e.integration), {});
  if (e.integration == "axis_fifo" && in_bits != 32)
    refuse(fmt::format("{} streams {} bits; the AXI4-Stream FIFO's AXI4-Lite data port is 32 (PG080)", e.kernel, in_bits), {});
  if (e.integration == "xillybus" && in_bits != p.xillybus.stream_width_bits)
    refuse(fmt::format("{} streams {} bits; the platform's xillybus.stream_width_bits is {}", e.kernel, in_bits,
                       p.xillybus.stream_width_bits),
           {"platform.xillybus.stream_width_bits"});
  if ((e.integration == "axi_dma" || e.integration == "axi_dma_acp") &&
      (in_bits != p.axi_dma.stream_width_bits || out_bits != p.axi_dma.stream_width_bits))
    refuse(fmt::format("{} streams {} bits in and {} out; the platform's axi_dma.stream_width_bits is {}", e.kernel, in_bits,
                       out_bits, p.axi_dma.stream_width_bits),
           {"platform.axi_dma.stream_width_bits"});
  const Input input = make_input(e, *kernel);
  const size_t in_bytes = input.bytes.size(), out_bytes = input.expected.size();
  const size_t in_beat = size_t(in_bits) / 8, out_beat = size_t(out_bits) / 8;
  const size_t in_words = (in_bytes + in_beat - 1) / in_beat, out_words = (out_bytes + out_beat - 1) / out_beat;
  // PG080: a received packet holds at most (C_RX_FIFO_DEPTH - 4) words in store-and-forward mode.
  if (e.integration == "axis_fifo" && !e.fifo.rx_cut_through && out_words + 4 > e.fifo.rx_depth_words) {
    const std::string why = fmt::format("the {}-word result does not fit the {}-word receive FIFO (store-and-forward)",
                                        out_words, e.fifo.rx_depth_words);
    throw Infeasible(why, {"offload.words", "axis_fifo.rx_depth_words", "axis_fifo.receive", "offload.kernel",
                           "offload.integration", "offload.options"}, why);
  }
  if (!trace_path.empty()) kernel->trace_to(kernel_trace_file(trace_path, kernel->name()), kTraceCycles);
  models::AxisFifo to_kernel("to_kernel", 1024, in_bits), from_kernel("from_kernel", 1024, out_bits);
  kernel->bind_input(0, &to_kernel);
  kernel->bind_output(&from_kernel);
  pl.add_kernel(kernel.get());
  pl.watch_input(&to_kernel);
  pl.watch_output(&from_kernel);
  const models::CpuCost cost(p.cpu);
  models::CpuClock clock(cost);
  Split s;
  std::unique_ptr<models::Memory> mem;
  std::unique_ptr<models::AxiDma> dma;
  std::unique_ptr<models::AxisFifoIp> fifo;
  std::unique_ptr<models::SimulatedPsMmio> ps;
  std::unique_ptr<models::MemoryTarget> ddr;
  std::unique_ptr<models::MmioTarget> registers;
  std::unique_ptr<models::TlmRegisterPort> register_port;
  std::unique_ptr<models::SimulatedXillybus> bus;
  std::unique_ptr<models::FunctionThread> program;
  auto now = [] { return models::CpuClock::now_ps(); };
  const std::string write_file = fmt::format("/dev/xillybus_write_{}", in_bits),
                    read_file = fmt::format("/dev/xillybus_read_{}", out_bits);

  if (e.integration == "xillybus") {
    bus = std::make_unique<models::SimulatedXillybus>(p.xillybus, cost, pl);
    bus->add_downstream(write_file, &to_kernel, e.xillybus_tlast_on_close);
    bus->add_upstream(read_file, &from_kernel);
    program = std::make_unique<models::FunctionThread>("program", [&] {
      try {
        const uint64_t t0 = now(), busy0 = bus->cpu_busy_ps();
        const int down = bus->open(write_file), up = bus->open(read_file);
        bus->mark("opened");
        s.setup = bus->marks().back().time_ps - t0;
        s.output.resize(out_bytes + out_beat);
        size_t got = 0;
        bus->concurrently({[&] {
                             for (size_t at = 0; at < in_bytes;) {
                               const size_t n = std::min(e.xillybus_chunk_bytes, in_bytes - at);
                               at += bus->write(down, reinterpret_cast<const char*>(input.bytes.data()) + at, n);
                             }
                             bus->close(down);
                           },
                           [&] {
                             // Read until end of file (the kernel's TLAST).
                             while (true) {
                               const size_t room = s.output.size() - got;
                               const size_t n = bus->read(up, reinterpret_cast<char*>(s.output.data()) + got,
                                                          std::min(e.xillybus_chunk_bytes, room));
                               if (n == 0) break;
                               got += n;
                               if (got >= s.output.size()) s.output.resize(s.output.size() * 2);
                             }
                           }});
        bus->mark("done");
        s.output.resize(got);
        s.total = bus->marks().back().time_ps - t0;
        s.cpu_busy = bus->cpu_busy_ps() - busy0;
      } catch (const std::exception& x) {
        s.error = x.what();
      }
      sc_core::sc_stop();
    });
  } else {
    models::PsMmioParams mp = p.ps_mmio;
    models::AxiDmaParams dp = p.axi_dma;
    if (e.integration == "axi_dma_acp") {
      mp.coherent = true;  // the port snoops the caches: no flush, no invalidate
      dp.memory_bytes_per_s = e.acp_memory_bytes_per_s;
    }
    mem = std::make_unique<models::Memory>(0x1000'0000, 2 * (in_bytes + out_bytes) + (1 << 20));
    models::MmioDevice* device;
    if (e.integration == "axis_fifo") {
      fifo = std::make_unique<models::AxisFifoIp>("axis_fifo", e.fifo, to_kernel, from_kernel, pl.fifo_changed, pl.progress);
      device = fifo.get();
    } else if (e.binding == "tlm") {
      dma = std::make_unique<models::AxiDma>("axi_dma", dp, to_kernel, from_kernel, pl.fifo_changed, pl.progress);
      ddr = std::make_unique<models::MemoryTarget>("ddr", *mem);
      dma->memory_socket.bind(ddr->socket);
      device = dma.get();
    } else {
      dma = std::make_unique<models::AxiDma>("axi_dma", dp, *mem, to_kernel, from_kernel, pl.fifo_changed, pl.progress);
      device = dma.get();
    }
    if (e.binding == "tlm") {
      registers = std::make_unique<models::MmioTarget>("registers", *device);
      register_port = std::make_unique<models::TlmRegisterPort>("register_port", device);
      register_port->socket.bind(registers->socket);
      device = register_port.get();
    }
    ps = std::make_unique<models::SimulatedPsMmio>(mp, clock, *device, *mem, mem->base());
    ps->watch_activity([&] { return pl.stepped_cycles(); });
    program = std::make_unique<models::FunctionThread>("program", [&] {
      try {
        const uint64_t t0 = now(), busy0 = clock.busy_ps();
        uint64_t waited = 0;
        if (fifo) {
          sw::StreamFifo f(*ps, *ps, e.fifo.rx_cut_through);
          f.reset();
          clock.sync();
          s.setup = now() - t0;
          const std::vector<uint32_t> words = models::words_of(input.bytes);
          f.send_stream(words.data(), in_words, e.fifo.tx_depth_words);
          s.output = models::bytes_of(f.receive());
        } else {
          sw::DmaChannel send(*ps, *ps, sw::DmaChannel::Direction::mm2s, p.axi_dma.length_bits);
          sw::DmaChannel recv(*ps, *ps, sw::DmaChannel::Direction::s2mm, p.axi_dma.length_bits);
          send.start();
          recv.start();
          const sw::DmaBuffer in = ps->allocate(in_bytes), out = ps->allocate(out_bytes);
          std::memcpy(in.data, input.bytes.data(), in_bytes);
          recv.transfer(out, out_bytes);  // arm S2MM first
          send.transfer(in, in_bytes);
          clock.sync();
          s.setup = now() - t0 - ps->cache_maintenance_ps();
          const uint64_t w0 = now(), c0 = ps->cache_maintenance_ps();
          send.wait();
          const size_t got = recv.wait();
          clock.sync();
          // PYNQ's wait() polls: the CPU is busy but for that, which an interrupt would free.
          waited = now() - w0 - (ps->cache_maintenance_ps() - c0);
          s.output.assign(static_cast<const uint8_t*>(out.data), static_cast<const uint8_t*>(out.data) + got);
        }
        clock.sync();
        s.total = now() - t0;
        s.cache = ps->cache_maintenance_ps();
        // The FIFO's polls are bare reads; the DMA's wait loop also runs its own code.
        s.cpu_busy = fifo ? clock.busy_ps() - busy0 - ps->poll_ps() : s.total - waited;
      } catch (const std::exception& x) {
        s.error = x.what();
      }
      sc_core::sc_stop();
    });
  }
  simulate(100, s.error);
  if (s.total == 0) throw SimulationFault("simulation fault: the offload did not finish (deadlock)");
  if (s.output != input.expected)
    throw SimulationFault(fmt::format("simulation fault: the kernel's {} output bytes differ from the {} expected ({})",
                                      s.output.size(), input.expected.size(),
                                      e.reference_file.empty() ? "the golden model's" : e.reference_file));
  const auto& runs = kernel->runs();
  const uint64_t cycles = runs.empty() ? 0 : runs.front().cycles, stalls = runs.empty() ? 0 : runs.front().stall_cycles;
  const uint64_t compute = (cycles - stalls) * pl.period_ps();
  const uint64_t rest = s.total - std::min(s.total, s.setup + s.cache + compute);
  auto us = [](uint64_t ps) { return double(ps) / 1e6; };
  json summary{{"experiment", e.name},
               {"platform", p.name},
               {"offload", {{"kernel", e.kernel}, {"integration", e.integration}, {"words_in", in_words},
                            {"words_out", out_words}, {"bytes", in_bytes + out_bytes}}},
               {"figures", {{"total_us", us(s.total)}, {"setup_us", us(s.setup)}, {"transfer_us", us(rest)},
                            {"compute_us", us(compute)}, {"cache_us", us(s.cache)}, {"cpu_busy_us", us(s.cpu_busy)}}},
               {"kernels", {{e.kernel, {{"cycles", cycles}, {"stall_cycles", stalls}}}}},
               {"checks", {{"output_matches_golden", true}}}};
  if (in_bits != 32 || out_bits != 32) summary["offload"]["stream_bits"] = {{"in", in_bits}, {"out", out_bits}};
  return {summary, json::object()};
}

}  // namespace sim
