#pragma once
#include "lintel/core/error.hpp"

namespace lintel::topology {

/// Room segmentation (config section `rooms`).
struct RoomOptions {
  double cell = 0.1;
  double min_wall_thickness = 0.1;
  double bridge_gap = 2.5;
  double camera_radius = 0.3;
  double camera_floor_reach = 3.0;
  double close_radius = 0.3;
  double grow_distance = 0.3;
  double min_room_area = 1.5;
  double min_room_width = 0.8;
  double corridor_aspect = 2.5;
  double side_probe = 0.6;
  double polygon_tolerance = 0.1;
  double storey_min_height = 2.0;

  void validate() const {
    if (!(cell > 0) || !(min_wall_thickness > 0) || bridge_gap < 0 || camera_radius < 0 ||
        camera_floor_reach < 0 || close_radius < 0 || grow_distance < 0 || min_room_area < 0 ||
        min_room_width < 0 || !(corridor_aspect >= 1) || !(side_probe > 0) ||
        polygon_tolerance < 0 || !(storey_min_height > 0)) {
      throw ConfigError(
          "rooms: cell, min_wall_thickness, side_probe and storey_min_height must be positive, "
          "corridor_aspect >= 1, the rest >= 0");
    }
  }
  template <typename V>
  void visit(V&& v) {
    v("cell", cell, "m; cell of the free-space grid on the ground");
    v("min_wall_thickness", min_wall_thickness,
      "m; walls are drawn at least this thick as barriers");
    v("bridge_gap", bridge_gap,
      "m; a gap up to this wide between two walls on one line is a barrier too (an opening there "
      "is a passage, whose cut it is anyway, or wall never seen); the widest opening that is a "
      "passage (passages.opening_max_width)");
    v("camera_radius", camera_radius, "m; the disc around each keyframe's camera is free space");
    v("camera_floor_reach", camera_floor_reach,
      "m; a camera with no observed floor under its disc is joined to the nearest observed floor "
      "within this (it saw the floor ahead, not below)");
    v("close_radius", close_radius,
      "m; holes in the observed floor up to this size (under furniture) are closed");
    v("grow_distance", grow_distance,
      "m; rooms grow this far into unobserved cells, never across a barrier");
    v("min_room_area", min_room_area, "m^2; smaller regions are not rooms");
    v("min_room_width", min_room_width,
      "m; regions narrower than this (their minimum-area rectangle's short side) are not rooms: "
      "slivers between a wall and a stray plane, or floor seen past a wall's end");
    v("corridor_aspect", corridor_aspect,
      "a room whose bounding rectangle is this elongated is a corridor");
    v("side_probe", side_probe,
      "m; a passage's rooms are looked up this far either side of its wall");
    v("polygon_tolerance", polygon_tolerance, "m; room outlines are simplified to this tolerance");
    v("storey_min_height", storey_min_height,
      "m; a well-supported ground this far or more above a storey's floor starts a new storey "
      "(each is segmented on its own); nearer ones (a step, a landing) belong to it");
  }
};

}  // namespace lintel::topology
