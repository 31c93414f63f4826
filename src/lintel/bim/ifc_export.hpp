#pragma once
// The as-built map as an IFC4 model a BIM tool can open: one storey, the map's walls as
// IfcWall boxes, its passages as IfcOpeningElement holes in them (filled by an IfcDoor where the
// passage has a door), its windows likewise. Written with IfcPlusPlus. docs/bim.md "Export".
#include <string>

#include "lintel/core/scene_graph.hpp"

namespace lintel::bim {

/// The STEP text of the map as IFC4 (metres, the map's frame levelled by its up direction).
/// A wall seen from one side only (no thickness yet) is written 0.1 m thick, behind the face
/// seen. `name` names the project.
std::string exportIfc(const SceneGraph& map, const std::string& name);

}  // namespace lintel::bim
