#include "sim/files.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "sw/pointcloud.h"

namespace sim {
namespace fs = std::filesystem;

void write_file_atomic(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp-" + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + tmp.string());
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n <= 0) {
      ::close(fd);
      throw std::runtime_error("cannot write " + tmp.string());
    }
    done += size_t(n);
  }
  // Data reaches the disk before the name does: after a power loss the final name holds
  // either nothing or the whole text.
  if (::fsync(fd) != 0 || ::close(fd) != 0) throw std::runtime_error("cannot write " + tmp.string());
  fs::rename(tmp, path);
}

std::string read_file(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

namespace {
// The directory a path names, absolute, without a trailing separator or dots: --out's
// staged directory is its sibling, and the rename needs its real name.
fs::path output_path(const std::string& dir) {
  fs::path p = fs::absolute(dir).lexically_normal();
  if (p.filename().empty() && p.has_parent_path()) p = p.parent_path();
  return p;
}
}  // namespace

void check_writable_dir(const std::string& option, const std::string& dir) {
  std::error_code ec;
  const fs::path p = output_path(dir);
  const auto st = fs::status(p, ec);
  if (fs::exists(st)) {
    if (!fs::is_directory(st)) throw sw::InputError(fmt::format("{} {}: exists and is not a directory", option, dir));
    if (::access(p.c_str(), W_OK) != 0) throw sw::InputError(fmt::format("{} {}: not writable", option, dir));
    return;
  }
  // It will be created: its nearest existing ancestor must be a directory we can write.
  fs::path up = p.parent_path();
  while (!fs::exists(up, ec) && up.has_parent_path() && up != up.parent_path()) up = up.parent_path();
  if (!fs::is_directory(up, ec) || ::access(up.c_str(), W_OK) != 0)
    throw sw::InputError(fmt::format("{} {}: cannot create it: {} is not a writable directory", option, dir, up.string()));
}

void make_file_dir(const std::string& option, const std::string& file) {
  const fs::path dir = fs::absolute(file).parent_path();
  check_writable_dir(option, dir.string());
  fs::create_directories(dir);
}


void check_output_dir(const std::string& dir) {
  std::error_code ec;
  const fs::path out = output_path(dir);
  // Replacing the current directory, or one it is in, would leave the shell in a removed one.
  const fs::path cwd = fs::current_path();
  const auto [o, c] = std::mismatch(out.begin(), out.end(), cwd.begin(), cwd.end());
  if (o == out.end())
    throw sw::InputError(fmt::format("--out {}: the current directory or one above it; name a directory below it", dir));
  check_writable_dir("--out", dir);
  if (!fs::exists(out, ec)) return;
  // The staged directory is made beside it and renamed onto it.
  if (::access(out.parent_path().c_str(), W_OK) != 0)
    throw sw::InputError(fmt::format("--out {}: {} is not writable", dir, out.parent_path().string()));
  // The output replaces the directory as a whole: never one that holds someone's files.
  if (fs::is_empty(out, ec) || fs::exists(out / "summary.json") || fs::exists(out / "figures.json"))
    return;
  throw sw::InputError(fmt::format(
      "--out {}: a directory cosim did not write (no summary.json or figures.json in it); it would be replaced, "
      "so name another or empty it", dir));
}

StagedDir::StagedDir(const std::string& dir) : final_(output_path(dir)) {
  check_output_dir(dir);
  tmp_ = final_.string() + ".tmp-" + std::to_string(::getpid());
  try {
    fs::remove_all(tmp_);
    fs::create_directories(tmp_);
  } catch (const fs::filesystem_error& e) {
    throw sw::InputError(fmt::format("--out {}: cannot create it: {}", dir, e.code().message()));
  }
}

StagedDir::~StagedDir() {
  std::error_code ec;
  if (!done_) fs::remove_all(tmp_, ec);
}

void StagedDir::commit() {
  const fs::path old = final_.string() + ".old-" + std::to_string(::getpid());
  if (fs::exists(final_)) fs::rename(final_, old);
  fs::rename(tmp_, final_);
  fs::remove_all(old);
  done_ = true;
}

}  // namespace sim
