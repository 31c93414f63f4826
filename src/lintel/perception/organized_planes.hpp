#pragma once
// Plane extraction on the organised depth image, for frames without labels (the geometric
// path). In the spirit of CAPE (Proenca and Gao 2018): the image is cut into square cells, a
// plane is fitted to each cell from running sums, planar cells grow into regions across
// neighbouring cells with similar planes, and coplanar regions are merged. Far cheaper than
// RANSAC over the whole cloud because every fit is a 3 x 3 eigenproblem on precomputed sums.
#include <vector>

#include "lintel/core/camera.hpp"
#include "lintel/core/frame.hpp"
#include "lintel/perception/plane_segments.hpp"

namespace lintel::perception {

struct OrganizedPlaneOptions {
  int cell_px = 20;                 ///< cell side, pixels
  int sample_stride = 2;            ///< pixels sampled inside a cell
  double min_valid_fraction = 0.5;  ///< of a cell's samples with depth, for it to be fitted
  double max_cell_rms = 0.004;      ///< m at 1 m range, growing with range^2 (depth noise)
  double max_angle_deg = 10.0;      ///< between a cell's plane and its region's
  double max_offset = 0.02;         ///< m at 1 m range, growing with range^2
  int min_region_cells = 6;         ///< smaller regions are not planes
  double min_range = 0.2, max_range = 8.0;
};

/// Planes of one frame in the frame of T_world_cam (points in world coordinates, as
/// extractPlanes gives them); every plane's `points` are the samples of its cells.
std::vector<PlaneSegment> extractOrganizedPlanes(const cv::Mat& depth,
                                                 const CameraIntrinsics& camera,
                                                 const Pose& T_world_cam,
                                                 const OrganizedPlaneOptions& options = {});

}  // namespace lintel::perception
