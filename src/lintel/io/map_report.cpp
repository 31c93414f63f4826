#include "lintel/io/map_report.hpp"

#include <nlohmann/json.hpp>

#include "lintel/io/json_io.hpp"

namespace lintel::io {

void writeMapReport(const std::filesystem::path& file, const MapReport& r) {
  nlohmann::json per_keyframe = nlohmann::json::object();
  for (const auto& [stage, ms] : r.per_keyframe)
    per_keyframe[stage] = {{"median_ms", ms.median}, {"p99_ms", ms.p99}};
  nlohmann::json report = {
      {"format", kMapReportFormat},
      {"version", kMapReportVersion},
      {"dataset", r.dataset},
      {"frames", r.frames},
      {"keyframes", r.keyframes},
      {"path", r.path},
      {"counts", r.counts},
      {"passage_evidence", r.passage_evidence},
      {"gravity", {{"up", {r.up.x(), r.up.y(), r.up.z()}}, {"from_ground", r.up_from_ground}}},
      {"skipped_frames",
       {{"no_valid_depth", r.skipped_no_valid_depth}, {"unreadable", r.skipped_unreadable}}},
      {"seconds", r.seconds},
      {"rooms_ms", r.rooms_ms},
      {"scene_graph_ms", r.scene_graph_ms},
      {"export_ms", r.export_ms},
      {"per_keyframe", per_keyframe}};
  if (r.tracking) {
    nlohmann::json tracking(r.tracking->counts);
    tracking["events"] = r.tracking->events;
    tracking["factors"] = r.tracking->factors;
    tracking["ms"] = r.tracking->ms;
    report["tracking"] = tracking;
  }
  writeJson(file, report);
}

}  // namespace lintel::io
