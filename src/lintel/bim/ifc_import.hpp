#pragma once
// Reads an IFC2X3 or IFC4 STEP file into a BuildingModel with IfcPlusPlus: storeys, walls, doors,
// doorways and windows with their host walls, spaces and the spaces each door joins. The rules
// (which entities count, how the file's own conventions are handled) are in docs/bim.md.
#include <filesystem>
#include <string>

#include "lintel/bim/building_model.hpp"

namespace lintel::bim {

/// Throws IoError when the file cannot be read, ParseError when it is not an IFC STEP file, is
/// truncated or has a schema Lintel does not read, DataError when it has no walls.
BuildingModel importIfc(const std::filesystem::path& file);

/// The same on the file's text; `name` is the file named in messages.
BuildingModel importIfcText(std::string text, const std::string& name);

}  // namespace lintel::bim
