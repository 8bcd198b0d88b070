// Registers the segmentation application.
#include "apps/segmentation/segmentation_app.h"

namespace sim {
namespace {

const RegisterApplication registered{
    {"segmentation", "LIDAR point-cloud segmentation and box slicing (occupancy grid, point filter, box slicer)",
     [](const std::string& file, const TreeSource* source) -> std::unique_ptr<Application> {
       return std::make_unique<SegmentationApp>(load_experiment(file, source));
     }}};

}  // namespace
}  // namespace sim
