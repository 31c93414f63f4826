#include "lintel/bim/ifc_import.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <unordered_set>

#include <ifcpp/IFC4/include/IfcBuildingStorey.h>
#include <ifcpp/IFC4/include/IfcDoor.h>
#include <ifcpp/IFC4/include/IfcGloballyUniqueId.h>
#include <ifcpp/IFC4/include/IfcLabel.h>
#include <ifcpp/IFC4/include/IfcLengthMeasure.h>
#include <ifcpp/IFC4/include/IfcOpeningElement.h>
#include <ifcpp/IFC4/include/IfcPositiveLengthMeasure.h>
#include <ifcpp/IFC4/include/IfcProductRepresentation.h>
#include <ifcpp/IFC4/include/IfcRelAggregates.h>
#include <ifcpp/IFC4/include/IfcRelContainedInSpatialStructure.h>
#include <ifcpp/IFC4/include/IfcRelFillsElement.h>
#include <ifcpp/IFC4/include/IfcRelVoidsElement.h>
#include <ifcpp/IFC4/include/IfcRepresentation.h>
#include <ifcpp/IFC4/include/IfcSpace.h>
#include <ifcpp/IFC4/include/IfcWall.h>
#include <ifcpp/IFC4/include/IfcWindow.h>
#include <ifcpp/geometry/Carve/GeometryConverter.h>
#include <ifcpp/model/BuildingModel.h>
#include <ifcpp/reader/ReaderSTEP.h>

#include "lintel/bim/plan_geometry.hpp"
#include "lintel/core/error.hpp"

namespace lintel::bim {
namespace {

// An opening counts as a doorway when its bottom is this close to its wall's bottom.
constexpr double kFloorContact = 0.1;
// How far beyond a wall's face the spaces on its two sides are looked for.
constexpr double kSpaceProbe = 0.3;
// A door with no opening is hosted by a wall whose box it lies in, with this slack.
constexpr double kHostSlack = 0.05;

std::string utf8(const std::wstring& text) {
  std::string out;
  for (wchar_t wc : text) {
    const auto c = static_cast<char32_t>(wc);
    if (c < 0x80) {
      out += static_cast<char>(c);
    } else if (c < 0x800) {
      out += static_cast<char>(0xC0 | (c >> 6));
      out += static_cast<char>(0x80 | (c & 0x3F));
    } else if (c < 0x10000) {
      out += static_cast<char>(0xE0 | (c >> 12));
      out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (c & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (c >> 18));
      out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (c & 0x3F));
    }
  }
  return out;
}

std::string labelText(const shared_ptr<IfcLabel>& label) {
  return label ? utf8(label->m_value) : std::string();
}

std::string globalId(const IfcRoot& root) {
  return root.m_GlobalId ? utf8(root.m_GlobalId->m_value) : "#" + std::to_string(root.m_entity_id);
}

// "Name (GlobalId)" for notes.
std::string describe(const IfcRoot& root) {
  const std::string name = labelText(root.m_Name);
  return (name.empty() ? std::string(root.className()) : name) + " (" + globalId(root) + ")";
}

// The schema the STEP header names, after checking that the text is a whole STEP file.
std::string checkStepText(const std::string& text, const std::string& name) {
  const std::size_t first = text.find_first_not_of(" \t\r\n\xEF\xBB\xBF");
  if (first == std::string::npos || text.compare(first, 13, "ISO-10303-21;") != 0) {
    throw ParseError(name + ": not an IFC STEP file (it does not start with ISO-10303-21;)");
  }
  const std::size_t last = text.find_last_not_of(" \t\r\n");
  const std::string end_tag = "END-ISO-10303-21;";
  if (last + 1 < end_tag.size() || text.compare(last + 1 - end_tag.size(), end_tag.size(), end_tag)) {
    throw ParseError(name + ": truncated (it does not end with END-ISO-10303-21;)");
  }
  // FILE_SCHEMA(('IFC4')): the first quoted name after the keyword, in the header.
  const std::size_t data = text.find("DATA;");
  const std::size_t key = text.find("FILE_SCHEMA");
  const std::size_t open = key == std::string::npos ? key : text.find('\'', key);
  const std::size_t close = open == std::string::npos ? open : text.find('\'', open + 1);
  if (close == std::string::npos || (data != std::string::npos && close > data)) {
    throw ParseError(name + ": the STEP header has no FILE_SCHEMA");
  }
  std::string schema = text.substr(open + 1, close - open - 1);
  std::transform(schema.begin(), schema.end(), schema.begin(), ::toupper);
  const bool known = schema == "IFC2X3" || schema.rfind("IFC4", 0) == 0;
  if (!known) {
    throw ParseError(name + ": schema '" + schema + "' is not one Lintel reads (IFC2X3, IFC4)");
  }
  return schema;
}

// IfcPlusPlus reports through a callback; keep its errors for the notes.
void collectMessage(void* target, shared_ptr<StatusCallback::Message> m) {
  if (m && m->m_message_type == StatusCallback::MESSAGE_TYPE_ERROR) {
    static_cast<std::vector<std::string>*>(target)->push_back(utf8(m->m_message_text));
  }
}

// A product's "Body" in world coordinates, without its openings cut (a wall's box is what the
// plan needs, and the boolean cuts are most of the geometry time).
struct Body {
  std::vector<Face3> faces;
  std::vector<Eigen::Vector3d> points;
  double z_min = INFINITY, z_max = -INFINITY;
  bool empty() const { return points.empty(); }
  std::vector<Eigen::Vector2d> plan() const {
    std::vector<Eigen::Vector2d> out;
    for (const auto& p : points) out.push_back(p.head<2>());
    return out;
  }
};

class BodyReader {
 public:
  explicit BodyReader(shared_ptr<::BuildingModel> model) : converter_(model) {}

  Body read(const shared_ptr<IfcProduct>& product) {
    Body body;
    if (!product->m_Representation) return body;
    auto shape = std::make_shared<ProductShapeData>(product->m_entity_id);
    shape->m_ifc_object_definition = product;
    auto& representations = converter_.getRepresentationConverter();
    for (const auto& rep : product->m_Representation->m_Representations) {
      if (!rep || !rep->m_RepresentationIdentifier ||
          rep->m_RepresentationIdentifier->m_value != L"Body") {
        continue;
      }
      auto data = std::make_shared<RepresentationData>();
      representations->convertIfcRepresentation(rep, data);
      shape->m_vec_representations.push_back(data);
    }
    if (product->m_ObjectPlacement) {
      std::unordered_set<IfcObjectPlacement*> applied;
      representations->getPlacementConverter()->convertIfcObjectPlacement(
          product->m_ObjectPlacement, shape, applied, false);
    }
    const carve::math::Matrix transform = shape->getTransform();
    for (const auto& data : shape->m_vec_representations) {
      for (const auto& item : data->m_vec_item_data) {
        for (const auto* sets : {&item->m_meshsets, &item->m_meshsets_open}) {
          for (const auto& meshset : *sets) add(transform, *meshset, body);
        }
      }
    }
    return body;
  }

 private:
  static void add(const carve::math::Matrix& transform, const carve::mesh::MeshSet<3>& meshset,
                  Body& body) {
    for (const auto* mesh : meshset.meshes) {
      for (const auto* face : mesh->faces) {
        Face3 polygon;
        const auto* edge = face->edge;
        do {
          const carve::geom::vector<3> p = transform * edge->vert->v;
          polygon.emplace_back(p.x, p.y, p.z);
          edge = edge->next;
        } while (edge != face->edge);
        for (const auto& p : polygon) {
          body.points.push_back(p);
          body.z_min = std::min(body.z_min, p.z());
          body.z_max = std::max(body.z_max, p.z());
        }
        body.faces.push_back(std::move(polygon));
      }
    }
  }

  GeometryConverter converter_;
};

class Importer {
 public:
  Importer(shared_ptr<::BuildingModel> ifc, BuildingModel& out)
      : ifc_(std::move(ifc)), out_(out), bodies_(ifc_) {
    if (ifc_->getUnitConverter()) {
      out_.length_unit_m = ifc_->getUnitConverter()->getLengthInMeterFactor();
    }
  }

  void run() {
    for (const auto& [id, entity] : ifc_->getMapIfcEntities()) {
      if (auto storey = dynamic_pointer_cast<IfcBuildingStorey>(entity)) storeys_.push_back(storey);
      if (auto wall = dynamic_pointer_cast<IfcWall>(entity)) walls_.push_back(wall);
      if (auto opening = dynamic_pointer_cast<IfcOpeningElement>(entity)) openings_.push_back(opening);
      if (auto door = dynamic_pointer_cast<IfcDoor>(entity)) doors_.push_back(door);
      if (auto space = dynamic_pointer_cast<IfcSpace>(entity)) spaces_.push_back(space);
    }
    readStoreys();
    for (const auto& wall : walls_) readWall(wall);
    if (out_.walls.empty()) throw DataError(out_.file + ": the model has no walls (IfcWall)");
    for (const auto& opening : openings_) readOpening(opening);
    for (const auto& door : doors_) {
      if (!filled_doors_.count(door->m_entity_id)) readDoorWithoutOpening(door);
    }
    for (const auto& space : spaces_) readSpace(space);
    for (auto& opening : out_.openings) findSpacesBeside(opening);
  }

 private:
  double length(const shared_ptr<IfcPositiveLengthMeasure>& m) const {
    return m ? m->m_value * out_.length_unit_m : 0.0;
  }

  void readStoreys() {
    std::sort(storeys_.begin(), storeys_.end(), [this](const auto& a, const auto& b) {
      return elevation(*a) < elevation(*b);
    });
    for (const auto& storey : storeys_) {
      storey_index_[storey->m_entity_id] = out_.storeys.size();
      out_.storeys.push_back({globalId(*storey), labelText(storey->m_Name), elevation(*storey)});
    }
    if (out_.storeys.empty()) {
      // A model with no storey: one at z = 0 holds everything.
      out_.notes.push_back("the model has no IfcBuildingStorey; everything is on one storey");
      out_.storeys.push_back({"", "(no storey)", 0.0});
    }
  }

  double elevation(const IfcBuildingStorey& storey) const {
    return storey.m_Elevation ? storey.m_Elevation->m_value * out_.length_unit_m : 0.0;
  }

  // The highest storey whose floor is at or below z (give or take kFloorContact).
  std::size_t storeyAtHeight(double z) const {
    std::size_t best = 0;
    for (std::size_t i = 0; i < out_.storeys.size(); ++i) {
      if (out_.storeys[i].elevation <= z + kFloorContact) best = i;
    }
    return best;
  }

  // The storey that contains an element, or the highest one at or below its bottom.
  std::size_t storeyOf(const IfcProduct& product, double z_bottom) const {
    if (const auto* element = dynamic_cast<const IfcElement*>(&product)) {
      for (const auto& weak : element->m_ContainedInStructure_inverse) {
        const auto rel = weak.lock();
        if (!rel || !rel->m_RelatingStructure) continue;
        const auto it = storey_index_.find(rel->m_RelatingStructure->m_entity_id);
        if (it != storey_index_.end()) return it->second;
      }
    }
    for (const auto& weak : product.m_Decomposes_inverse) {
      const auto rel = weak.lock();
      if (!rel || !rel->m_RelatingObject) continue;
      const auto it = storey_index_.find(rel->m_RelatingObject->m_entity_id);
      if (it != storey_index_.end()) return it->second;
    }
    return storeyAtHeight(z_bottom);
  }

  void readWall(const shared_ptr<IfcWall>& wall) {
    const Body body = bodies_.read(wall);
    const auto box = minimumAreaBox(body.plan());
    if (!box) {
      out_.notes.push_back("wall " + describe(*wall) + " has no body geometry; skipped");
      return;
    }
    if (box->fill < 0.85) {
      out_.notes.push_back("wall " + describe(*wall) + " is not straight in plan (it fills " +
                           std::to_string(int(std::round(100 * box->fill))) +
                           " % of its box); taken as its box");
    }
    BimWall w;
    w.id = globalId(*wall);
    w.name = labelText(wall->m_Name);
    w.start = box->center - box->axis * box->length / 2;
    w.end = box->center + box->axis * box->length / 2;
    w.thickness = box->width;
    w.bottom = body.z_min;
    w.top = body.z_max;
    w.storey = storeyOf(*wall, body.z_min);
    wall_index_[wall->m_entity_id] = out_.walls.size();
    out_.walls.push_back(w);
  }

  // The hole a body makes in a wall: its extent along the wall and in height, clipped to it.
  bool setHole(const Body& body, const BimWall& wall, BimOpening& o) const {
    if (body.empty()) return false;
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& p : body.points) {
      const double u = wall.along(p.head<2>());
      lo = std::min(lo, u), hi = std::max(hi, u);
    }
    lo = std::max(lo, 0.0), hi = std::min(hi, wall.length());
    const double bottom = std::max(body.z_min, wall.bottom);
    const double top = std::min(body.z_max, wall.top);
    if (!(hi > lo) || !(top > bottom)) return false;
    o.offset = (lo + hi) / 2;
    o.width = hi - lo;
    // The storey its bottom is on: a wall may rise through two storeys, and its doors with it.
    o.storey = storeyAtHeight(bottom);
    o.bottom = bottom - out_.storeys[o.storey].elevation;
    o.height = top - bottom;
    return true;
  }

  void readOpening(const shared_ptr<IfcOpeningElement>& opening) {
    const auto voids = opening->m_VoidsElements_inverse.lock();
    const auto host = voids ? voids->m_RelatingBuildingElement : nullptr;
    const auto wall_it = host ? wall_index_.find(host->m_entity_id) : wall_index_.end();
    if (wall_it == wall_index_.end()) return;  // an opening in a slab or roof: not a passage
    const BimWall& wall = out_.walls[wall_it->second];
    shared_ptr<IfcElement> filling;
    for (const auto& weak : opening->m_HasFillings_inverse) {
      if (const auto rel = weak.lock(); rel && rel->m_RelatedBuildingElement) {
        filling = rel->m_RelatedBuildingElement;
      }
    }
    BimOpening o;
    o.wall = wall_it->second;
    o.storey = wall.storey;
    Body hole = bodies_.read(opening);
    if (hole.empty() && filling) hole = bodies_.read(filling);
    if (!setHole(hole, wall, o)) {
      out_.notes.push_back("opening " + describe(*opening) + " does not cut its wall " +
                           wall.name + "; skipped");
      return;
    }
    const auto door = dynamic_pointer_cast<IfcDoor>(filling);
    const auto window = dynamic_pointer_cast<IfcWindow>(filling);
    const IfcRoot& named = filling ? static_cast<const IfcRoot&>(*filling) : *opening;
    o.id = globalId(named);
    o.name = labelText(named.m_Name);
    if (door) {
      filled_doors_.insert(door->m_entity_id);
      o.kind = BimOpeningKind::kDoor;
      o.leaf_width = length(door->m_OverallWidth);
      o.leaf_height = length(door->m_OverallHeight);
    } else if (window) {
      o.kind = BimOpeningKind::kWindow;
    } else {
      const bool at_floor = o.bottom <= kFloorContact ||
                            o.bottom + out_.storeys[o.storey].elevation <= wall.bottom + kFloorContact;
      o.kind = at_floor ? BimOpeningKind::kDoorway : BimOpeningKind::kWindow;
    }
    out_.openings.push_back(o);
  }

  // A door that fills no opening (some exports leave the relation out): its host is the wall
  // whose box holds its centre.
  void readDoorWithoutOpening(const shared_ptr<IfcDoor>& door) {
    const Body body = bodies_.read(door);
    if (body.empty()) {
      out_.notes.push_back("door " + describe(*door) + " has no body geometry; skipped");
      return;
    }
    Eigen::Vector2d center = Eigen::Vector2d::Zero();
    for (const auto& p : body.points) center += p.head<2>();
    center /= double(body.points.size());
    for (std::size_t i = 0; i < out_.walls.size(); ++i) {
      const BimWall& wall = out_.walls[i];
      const double u = wall.along(center);
      const double across = std::abs((center - wall.start).dot(wall.normal()));
      if (u < 0 || u > wall.length() || across > wall.thickness / 2 + kHostSlack) continue;
      if (body.z_min > wall.top || body.z_max < wall.bottom) continue;
      BimOpening o;
      o.kind = BimOpeningKind::kDoor;
      o.wall = i;
      o.storey = wall.storey;
      o.id = globalId(*door);
      o.name = labelText(door->m_Name);
      o.leaf_width = length(door->m_OverallWidth);
      o.leaf_height = length(door->m_OverallHeight);
      if (!setHole(body, wall, o)) break;
      out_.notes.push_back("door " + describe(*door) + " fills no opening; hosted by wall " +
                           wall.name + " (" + wall.id + ") where it stands");
      out_.openings.push_back(o);
      return;
    }
    out_.notes.push_back("door " + describe(*door) + " stands in no wall; skipped");
  }

  void readSpace(const shared_ptr<IfcSpace>& space) {
    const Body body = bodies_.read(space);
    std::vector<Eigen::Vector2d> outline = bottomOutline(body.faces);
    if (outline.size() < 3) {
      out_.notes.push_back("space " + describe(*space) + " has no closed footprint; skipped");
      return;
    }
    BimSpace s;
    s.id = globalId(*space);
    s.name = labelText(space->m_Name);
    s.long_name = labelText(space->m_LongName);
    s.footprint = std::move(outline);
    s.floor = body.z_min;
    s.storey = storeyOf(*space, body.z_min);
    out_.spaces.push_back(std::move(s));
  }

  void findSpacesBeside(BimOpening& o) const {
    const BimWall& wall = out_.walls[o.wall];
    const Eigen::Vector2d center = wall.start + wall.direction() * o.offset;
    const Eigen::Vector2d reach = wall.normal() * (wall.thickness / 2 + kSpaceProbe);
    o.space_minus = spaceAt(out_, o.storey, center - reach);
    o.space_plus = spaceAt(out_, o.storey, center + reach);
  }

  shared_ptr<::BuildingModel> ifc_;
  BuildingModel& out_;
  BodyReader bodies_;
  std::vector<shared_ptr<IfcBuildingStorey>> storeys_;
  std::vector<shared_ptr<IfcWall>> walls_;
  std::vector<shared_ptr<IfcOpeningElement>> openings_;
  std::vector<shared_ptr<IfcDoor>> doors_;
  std::vector<shared_ptr<IfcSpace>> spaces_;
  std::map<int, std::size_t> storey_index_, wall_index_;
  std::unordered_set<int> filled_doors_;
};

}  // namespace

BuildingModel importIfcText(std::string text, const std::string& name) {
  BuildingModel out;
  out.file = name;
  out.schema = checkStepText(text, name);
  auto ifc = std::make_shared<::BuildingModel>();
  std::vector<std::string> messages;
  ifc->setMessageCallBack(&messages, &collectMessage);
  ReaderSTEP reader;
  reader.setMessageCallBack(&messages, &collectMessage);
  try {
    reader.loadModelFromString(text, ifc);
  } catch (const std::exception& e) {
    throw ParseError(name + ": " + e.what());
  }
  if (ifc->getMapIfcEntities().empty()) {
    throw ParseError(name + ": no IFC entity could be read" +
                     (messages.empty() ? std::string() : " (" + messages.front() + ")"));
  }
  try {
    Importer(ifc, out).run();
  } catch (const lintel::Error&) {
    throw;
  } catch (const std::exception& e) {
    throw DataError(name + ": " + e.what());
  } catch (const carve::exception& e) {
    throw DataError(name + ": " + e.str());
  }
  ifc->unsetMessageCallBack();
  return out;
}

BuildingModel importIfc(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError(file.string() + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return importIfcText(text.str(), file.string());
}

}  // namespace lintel::bim
