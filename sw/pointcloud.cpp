#include "sw/pointcloud.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <fmt/format.h>

namespace sw {
namespace {
void check_finite(const std::string& path, size_t record, const Point& p) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
    throw InputError(fmt::format("{}: point {}: coordinate is NaN or infinite", path, record));
}
}  // namespace

std::ifstream open_input(const std::string& path, std::ios::openmode mode) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(fmt::format("{}: is a directory", path));
  std::ifstream f(path, mode);
  if (!f) throw InputError(fmt::format("{}: cannot open", path));
  return f;
}

PointCloud read_kitti_bin(const std::string& path) {
  std::ifstream f = open_input(path, std::ios::binary | std::ios::ate);
  const auto size = static_cast<size_t>(f.tellg());
  if (size == 0) throw InputError(fmt::format("{}: empty point cloud", path));
  if (size % 16 != 0)
    throw InputError(fmt::format("{}: point {}: truncated ({} bytes is not a whole number of "
                                 "16-byte points)", path, size / 16, size));
  std::vector<float> raw(size / 4);
  f.seekg(0);
  f.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(size));
  PointCloud c(size / 16);
  for (size_t i = 0; i < c.size(); ++i) {
    c[i] = {raw[4 * i], raw[4 * i + 1], raw[4 * i + 2]};
    check_finite(path, i, c[i]);
  }
  return c;
}

PointCloud read_xyz_text(const std::string& path) {
  std::ifstream f = open_input(path);
  PointCloud c;
  std::string line;
  size_t lineno = 0;
  while (std::getline(f, line)) {
    ++lineno;
    for (char& ch : line)
      if (ch == ',' || ch == ';' || ch == '\t') ch = ' ';
    std::istringstream is(line);
    std::string first;
    if (!(is >> first) || first[0] == '#') continue;
    is.clear();
    is.str(line);
    Point p{};
    std::string tok[3];
    if (!(is >> tok[0] >> tok[1] >> tok[2]))
      throw InputError(fmt::format("{}:{}: expected x, y, z", path, lineno));
    float* v[3] = {&p.x, &p.y, &p.z};
    for (int k = 0; k < 3; ++k) {
      char* end = nullptr;
      *v[k] = std::strtof(tok[k].c_str(), &end);
      if (*end != '\0') throw InputError(fmt::format("{}:{}: '{}' is not a number", path, lineno, tok[k]));
    }
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw InputError(fmt::format("{}:{}: coordinate is NaN or infinite", path, lineno));
    c.push_back(p);
  }
  if (c.empty()) throw InputError(fmt::format("{}: empty point cloud", path));
  return c;
}

PointCloud read_cloud(const std::string& path) {
  if (path.size() > 4 && path.compare(path.size() - 4, 4, ".bin") == 0) return read_kitti_bin(path);
  return read_xyz_text(path);
}

PointCloud synthetic_scene(const SceneParams& p) {
  // One Mersenne Twister, fixed draw order: the same seed gives the same cloud anywhere.
  std::mt19937_64 rng(p.seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::normal_distribution<float> noise(0.0f, p.ground_noise);
  auto uni = [&](float lo, float hi) { return lo + (hi - lo) * unit(rng); };

  struct Box { float cx, cy, sx, sy, h; };  // an object as an upright box on the ground
  std::vector<Box> objects;
  const float hw = p.width / 2 - 1.0f, hh = p.height / 2 - 1.0f;
  for (int i = 0; i < p.pedestrians; ++i) objects.push_back({uni(-hw, hw), uni(-hh, hh), 0.5f, 0.5f, 1.75f});
  for (int i = 0; i < p.cars; ++i) objects.push_back({uni(-hw + 2, hw - 2), uni(-hh + 2, hh - 2), 4.2f, 1.8f, 1.5f});
  for (int i = 0; i < p.poles; ++i) objects.push_back({uni(-hw, hw), uni(-hh, hh), 0.2f, 0.2f, 4.0f});
  for (int i = 0; i < p.walls; ++i) {
    const bool along_x = i % 2 == 0;
    const float len = uni(8.0f, 15.0f);
    objects.push_back({uni(-hw + 8, hw - 8), uni(-hh + 8, hh - 8), along_x ? len : 0.3f,
                       along_x ? 0.3f : len, 3.0f});
  }
  // Points land on an object's sides and top in proportion to their areas.
  std::vector<float> area;
  float total = 0;
  for (const auto& o : objects) {
    total += 2 * (o.sx + o.sy) * o.h + o.sx * o.sy;
    area.push_back(total);
  }
  PointCloud c;
  c.reserve(p.points);
  const auto on_objects = static_cast<uint64_t>(std::llround(p.object_fraction * double(p.points)));
  for (uint64_t i = 0; i < p.points; ++i) {
    if (i < on_objects && !objects.empty()) {
      const float pick = uni(0.0f, total);
      size_t k = 0;
      while (k + 1 < area.size() && area[k] < pick) ++k;
      const Box& o = objects[k];
      const float side = unit(rng);
      float x = o.cx + uni(-o.sx / 2, o.sx / 2), y = o.cy + uni(-o.sy / 2, o.sy / 2);
      float z = p.ground_z + uni(0.0f, o.h);
      const float top_share = o.sx * o.sy / (2 * (o.sx + o.sy) * o.h + o.sx * o.sy);
      if (side < top_share) z = p.ground_z + o.h;
      else if (side < top_share + (1 - top_share) / 2) x = o.cx + (unit(rng) < 0.5f ? -o.sx / 2 : o.sx / 2);
      else y = o.cy + (unit(rng) < 0.5f ? -o.sy / 2 : o.sy / 2);
      c.push_back({x, y, z});
    } else {
      c.push_back({uni(-p.width / 2, p.width / 2), uni(-p.height / 2, p.height / 2),
                   p.ground_z + noise(rng)});
    }
  }
  return c;
}

}  // namespace sw
