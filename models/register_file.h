// Memory-mapped registers declared as data, as libsystemctlm-soc's utils/regapi.h does:
// each has an offset, a reset value, the bits software cannot change (read-only) and the
// bits a 1 clears (write-1-to-clear). A model reacts to writes through a callback instead
// of an if-chain per register.
#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <string>

namespace models {

struct RegisterSpec {
  uint32_t offset;
  std::string name;
  uint32_t reset = 0;
  uint32_t read_only = 0;       // bits writes leave alone
  uint32_t write_1_clear = 0;   // bits a written 1 clears (and a written 0 leaves)
};

class RegisterFile {
 public:
  // on_write(offset, old value, new value) runs after a write has been applied.
  using WriteHook = std::function<void(uint32_t, uint32_t, uint32_t)>;

  void define(const RegisterSpec& s) { regs_[s.offset] = {s, s.reset}; }
  void on_write(WriteHook h) { hook_ = std::move(h); }
  void reset() {
    for (auto& [off, r] : regs_) r.value = r.spec.reset;
  }
  bool has(uint32_t offset) const { return regs_.count(offset) != 0; }
  const std::string& name(uint32_t offset) const { return regs_.at(offset).spec.name; }

  // Software's view: reads of undefined offsets return 0, writes to them are ignored (as
  // reserved registers behave).
  uint32_t read(uint32_t offset) const {
    auto it = regs_.find(offset);
    return it == regs_.end() ? 0 : it->second.value;
  }
  void write(uint32_t offset, uint32_t value) {
    auto it = regs_.find(offset);
    if (it == regs_.end()) return;
    Reg& r = it->second;
    const uint32_t old = r.value;
    const uint32_t writable = ~(r.spec.read_only | r.spec.write_1_clear);
    r.value = (old & ~writable) | (value & writable);
    r.value &= ~(value & r.spec.write_1_clear);
    if (hook_) hook_(offset, old, r.value);
  }
  // The hardware's view: sets bits regardless of masks.
  uint32_t& hw(uint32_t offset) { return regs_.at(offset).value; }

 private:
  struct Reg {
    RegisterSpec spec;
    uint32_t value;
  };
  std::map<uint32_t, Reg> regs_;
  WriteHook hook_;
};

}  // namespace models
