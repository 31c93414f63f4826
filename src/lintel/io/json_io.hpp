#pragma once
#include <filesystem>

#include <nlohmann/json_fwd.hpp>

namespace lintel::io {

/// Writes JSON (indented by 2) atomically.
void writeJson(const std::filesystem::path& file, const nlohmann::json& value);

/// Reads a JSON file; throws IoError (missing) or ParseError "file:line: ..." (malformed).
nlohmann::json readJson(const std::filesystem::path& file);

}  // namespace lintel::io
