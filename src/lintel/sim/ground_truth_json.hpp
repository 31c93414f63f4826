#pragma once
#include <filesystem>

#include <nlohmann/json_fwd.hpp>

#include "lintel/sim/ground_truth.hpp"

namespace lintel::sim {

inline constexpr const char* kGroundTruthFormat = "lintel-ground-truth";
inline constexpr int kGroundTruthVersion = 1;

nlohmann::json groundTruthToJson(const GroundTruth& gt);
/// Reads ground_truth.json; wrong format, version, types or unknown keys are ConfigErrors
/// naming the file and JSON path.
GroundTruth groundTruthFromJson(const nlohmann::json& j, const std::filesystem::path& file);
GroundTruth readGroundTruth(const std::filesystem::path& file);
void writeGroundTruth(const std::filesystem::path& file, const GroundTruth& gt);

}  // namespace lintel::sim
