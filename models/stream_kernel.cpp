#include "models/stream_kernel.h"

#include <map>
#include <stdexcept>

#include <verilated.h>
#include <verilated_fst_c.h>

#include "Vbs_kernel.h"
#include "Vedt_kernel.h"
#include "Vedt_kernel_u8.h"
#include "Vedt_kernel_m.h"
#include "Vedt_kernel_u8_m.h"
#include "Vog_kernel.h"
#include "Vog_kernel_fx.h"
#include "Vog_kernel_pl.h"
#include "Vpf_kernel_pl.h"
#include "Vbs_kernel_pl.h"
#include "Vpf_kernel.h"
#include "Vpf_kernel_fx.h"

namespace models {
namespace {

// Pointers to one AXI4-Stream port's pins on a Verilated top.
struct Pins {
  IData* tdata;
  CData* tvalid;
  CData* tlast;
  CData* tready;
};

template <typename Top>
class VerilatedKernel final : public StreamKernel {
 public:
  VerilatedKernel(std::string name, std::vector<Pins (*)(Top&)> in, Pins (*out)(Top&))
      : name_(std::move(name)), ctx_(std::make_unique<VerilatedContext>()) {
    ctx_->traceEverOn(true);
    top_ = std::make_unique<Top>(ctx_.get(), name_.c_str());
    for (auto f : in) in_.push_back({f(*top_), nullptr});
    out_ = {out(*top_), nullptr};
    reset();
  }
  ~VerilatedKernel() override {
    if (fst_) fst_->close();
    top_->final();
  }
  const std::string& name() const override { return name_; }
  int inputs() const override { return static_cast<int>(in_.size()); }
  void bind_input(int i, AxisFifo* f) override { in_.at(i).fifo = f; }
  void bind_output(AxisFifo* f) override { out_.fifo = f; }

  void reset() override {
    top_->clk_i = 0;
    top_->rst_ni = 0;
    top_->eval();
    top_->clk_i = 1;
    top_->eval();
    top_->rst_ni = 1;
    top_->clk_i = 0;
    top_->eval();
  }

  void cycle(uint64_t cycle, uint64_t now_ps, uint64_t period_ps) override {
    if (cannot_change(now_ps)) {
      ++stalled_;
      if (busy_) ++runs_.back().stall_cycles;
      return;
    }
    top_->clk_i = 0;
    for (auto& p : in_) {
      const Beat* b = p.fifo ? p.fifo->head(now_ps) : nullptr;
      *p.pins.tvalid = b != nullptr;
      *p.pins.tdata = b ? b->data : 0;
      *p.pins.tlast = b ? b->last : 0;
    }
    *out_.pins.tready = out_.fifo && !out_.fifo->full();
    top_->eval();

    bool moved = false, waited = false;
    bool in_hs[2] = {false, false};
    for (size_t i = 0; i < in_.size(); ++i) {
      in_hs[i] = *in_[i].pins.tvalid && *in_[i].pins.tready;
      waited |= !*in_[i].pins.tvalid && *in_[i].pins.tready;
      moved |= in_hs[i];
    }
    const bool out_hs = *out_.pins.tvalid && *out_.pins.tready;
    waited |= *out_.pins.tvalid && !*out_.pins.tready;
    moved |= out_hs;
    const Beat out_beat{*out_.pins.tdata, *out_.pins.tlast != 0 && !drop_tlast_, now_ps + period_ps};
    const bool was_idle = top_->idle_o;

    top_->clk_i = 1;
    top_->eval();
    if (fst_ && cycle < trace_until_) {
      fst_->dump(2 * cycle * period_ps);
      top_->clk_i = 0;
      top_->eval();
      fst_->dump((2 * cycle + 1) * period_ps);
    }

    for (size_t i = 0; i < in_.size(); ++i)
      if (in_hs[i]) in_[i].fifo->pop();
    if (out_hs) out_.fifo->push(out_beat);

    if (!busy_ && was_idle && moved) {
      busy_ = true;
      runs_.push_back({cycle, 0});
    }
    if (busy_ && top_->idle_o) {
      busy_ = false;
      runs_.back().cycles = cycle + 1 - runs_.back().start_cycle;
    }
    stalled_ = (waited && !moved) ? stalled_ + 1 : 0;
    if (busy_ && stalled_) ++runs_.back().stall_cycles;
  }

  // Skipping evaluation is exact when the kernel is idle, or stalled past its longest
  // wait state, and none of its ports can move a beat this cycle: its ready and valid
  // outputs depend on its state alone, so nothing of it can change. Not while tracing, so
  // the waves show every edge.
  bool cannot_change(uint64_t now_ps) const {
    if (fst_ || !((top_->idle_o && stalled_ > 0) || stalled_ > 64)) return false;
    for (const auto& p : in_)
      if (*p.pins.tready && p.fifo && p.fifo->head(now_ps)) return false;
    return !(*out_.pins.tvalid && out_.fifo && !out_.fifo->full());
  }

  bool idle() const override { return top_->idle_o && !busy_; }
  uint64_t stalled_cycles() const override { return stalled_; }
  std::string describe_state() const override {
    std::string s = name_ + (idle() ? " idle" : " busy");
    for (size_t i = 0; i < in_.size(); ++i)
      if (*in_[i].pins.tready) s += ", waiting for input " + std::to_string(i);
    if (*out_.pins.tvalid) s += ", offering output";
    return s;
  }
  const std::vector<KernelRunRecord>& runs() const override { return runs_; }

  void drop_tlast(bool drop) override { drop_tlast_ = drop; }

  void trace_to(const std::string& path, uint64_t max_cycles) override {
    fst_ = std::make_unique<VerilatedFstC>();
    top_->trace(fst_.get(), 99);
    fst_->open(path.c_str());
    if (!fst_->isOpen()) throw std::runtime_error("cannot write the waves " + path);
    trace_until_ = max_cycles;
  }

 private:
  struct Port {
    Pins pins;
    AxisFifo* fifo;
  };
  std::string name_;
  std::unique_ptr<VerilatedContext> ctx_;
  std::unique_ptr<Top> top_;
  std::vector<Port> in_;
  Port out_{};
  bool busy_ = false, drop_tlast_ = false;
  uint64_t stalled_ = 0;
  std::vector<KernelRunRecord> runs_;
  std::unique_ptr<VerilatedFstC> fst_;
  uint64_t trace_until_ = 0;
};

#define COSIM_SLAVE(T, p) [](T& t) { return Pins{&t.p##_tdata_i, &t.p##_tvalid_i, &t.p##_tlast_i, &t.p##_tready_o}; }
#define COSIM_MASTER(T, p) [](T& t) { return Pins{&t.p##_tdata_o, &t.p##_tvalid_o, &t.p##_tlast_o, &t.p##_tready_i}; }

// A kernel with one input stream (s_axis), or with the occupancy grid's and the points'
// (s_grid, s_axis) as point filtering has.
template <class V>
std::unique_ptr<StreamKernel> one_input(const char* name) {
  return std::make_unique<VerilatedKernel<V>>(name, std::vector<Pins (*)(V&)>{COSIM_SLAVE(V, s_axis)},
                                              COSIM_MASTER(V, m_axis));
}
template <class V>
std::unique_ptr<StreamKernel> grid_and_points(const char* name) {
  return std::make_unique<VerilatedKernel<V>>(
      name, std::vector<Pins (*)(V&)>{COSIM_SLAVE(V, s_grid), COSIM_SLAVE(V, s_axis)}, COSIM_MASTER(V, m_axis));
}

}  // namespace

std::unique_ptr<StreamKernel> make_kernel(const std::string& name) {
  // One Verilator build per kernel configuration (CMakeLists.txt).
  static const std::map<std::string, std::unique_ptr<StreamKernel> (*)(const char*)> builds{
      {"og", one_input<Vog_kernel>},           {"pf", grid_and_points<Vpf_kernel>},
      {"bs", one_input<Vbs_kernel>},           {"og_pl", one_input<Vog_kernel_pl>},
      {"og_fx", one_input<Vog_kernel_fx>},     {"pf_fx", grid_and_points<Vpf_kernel_fx>},
      {"pf_pl", grid_and_points<Vpf_kernel_pl>}, {"bs_pl", one_input<Vbs_kernel_pl>},
      {"edt", one_input<Vedt_kernel>},         {"edt_u8", one_input<Vedt_kernel_u8>},
      {"edt_m", one_input<Vedt_kernel_m>},     {"edt_u8_m", one_input<Vedt_kernel_u8_m>}};
  const auto it = builds.find(name);
  if (it == builds.end()) throw std::invalid_argument("no kernel named " + name);
  return it->second(it->first.c_str());
}

}  // namespace models
