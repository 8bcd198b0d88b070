// Point clouds and their readers: KITTI Velodyne .bin (float32 x,y,z,reflectance) and
// plain text/CSV x,y,z. Bad input raises InputError naming the file and the record.
#pragma once
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace sw {

struct Point {
  float x, y, z;
};
using PointCloud = std::vector<Point>;

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An input file opened for reading, or an InputError naming it ("cannot open", or "is a
// directory", which an ifstream would open and read as empty).
std::ifstream open_input(const std::string& path, std::ios::openmode mode = std::ios::in);

PointCloud read_kitti_bin(const std::string& path);
PointCloud read_xyz_text(const std::string& path);
// By extension: .bin is KITTI, anything else text.
PointCloud read_cloud(const std::string& path);

// A deterministic street scene inside a width x height map centred on the sensor:
// noisy ground at the sensor's height below, and pedestrians, cars, poles and walls.
struct SceneParams {
  uint64_t points = 205300;
  uint64_t seed = 1;
  float width = 40, height = 40;
  float ground_z = -1.73f;      // HDL-64E mounted 1.73 m above the road (KITTI)
  float ground_noise = 0.03f;   // m, standard deviation
  int pedestrians = 4, cars = 4, poles = 6, walls = 3;
  // Share of points on objects, rest on the ground: 0.27 makes Table I's segmentation keep
  // 30 % of the points, as it does on KITTI frame hdl64_full_000000.
  float object_fraction = 0.27f;
};
PointCloud synthetic_scene(const SceneParams& p);

}  // namespace sw
