#include "lintel/bim/ifc_export.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Geometry>
#include <ifcpp/IFC4/include/IfcAxis2Placement2D.h>
#include <ifcpp/IFC4/include/IfcAxis2Placement3D.h>
#include <ifcpp/IFC4/include/IfcBuilding.h>
#include <ifcpp/IFC4/include/IfcBuildingStorey.h>
#include <ifcpp/IFC4/include/IfcCartesianPoint.h>
#include <ifcpp/IFC4/include/IfcDimensionCount.h>
#include <ifcpp/IFC4/include/IfcDirection.h>
#include <ifcpp/IFC4/include/IfcDoor.h>
#include <ifcpp/IFC4/include/IfcExtrudedAreaSolid.h>
#include <ifcpp/IFC4/include/IfcGeometricRepresentationContext.h>
#include <ifcpp/IFC4/include/IfcGloballyUniqueId.h>
#include <ifcpp/IFC4/include/IfcLabel.h>
#include <ifcpp/IFC4/include/IfcLengthMeasure.h>
#include <ifcpp/IFC4/include/IfcLocalPlacement.h>
#include <ifcpp/IFC4/include/IfcOpeningElement.h>
#include <ifcpp/IFC4/include/IfcPositiveLengthMeasure.h>
#include <ifcpp/IFC4/include/IfcProductDefinitionShape.h>
#include <ifcpp/IFC4/include/IfcProfileTypeEnum.h>
#include <ifcpp/IFC4/include/IfcProject.h>
#include <ifcpp/IFC4/include/IfcReal.h>
#include <ifcpp/IFC4/include/IfcRectangleProfileDef.h>
#include <ifcpp/IFC4/include/IfcRelAggregates.h>
#include <ifcpp/IFC4/include/IfcRelContainedInSpatialStructure.h>
#include <ifcpp/IFC4/include/IfcRelFillsElement.h>
#include <ifcpp/IFC4/include/IfcRelVoidsElement.h>
#include <ifcpp/IFC4/include/IfcSIUnit.h>
#include <ifcpp/IFC4/include/IfcSIUnitName.h>
#include <ifcpp/IFC4/include/IfcShapeRepresentation.h>
#include <ifcpp/IFC4/include/IfcUnitAssignment.h>
#include <ifcpp/IFC4/include/IfcUnitEnum.h>
#include <ifcpp/IFC4/include/IfcWall.h>
#include <ifcpp/IFC4/include/IfcWindow.h>
#include <ifcpp/model/BuildingModel.h>
#include <ifcpp/model/BuildingObject.h>
#include <ifcpp/writer/WriterSTEP.h>

#include "lintel/bim/model_check.hpp"

namespace lintel::bim {
namespace {

constexpr double kOneSidedThickness = 0.1;  // m: a wall seen from one side only
constexpr double kHoleDepthMargin = 0.1;    // m: an opening's box reaches past both faces

std::wstring wide(const std::string& s) { return std::wstring(s.begin(), s.end()); }

// Entities with ids in order, and GlobalIds made from a counter (22 characters of the IFC
// base-64 alphabet), so the same map writes the same file.
class Builder {
 public:
  Builder() : model_(std::make_shared<::BuildingModel>()) {}

  template <typename T>
  shared_ptr<T> add() {
    auto e = std::make_shared<T>(++next_id_);
    model_->insertEntity(e);
    return e;
  }
  template <typename T>
  shared_ptr<T> addRooted(const std::string& name) {
    auto e = add<T>();
    static const char* kAlphabet =
        "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz_$";
    std::wstring id(22, L'0');
    for (int i = 21, v = ++next_guid_; i >= 0 && v > 0; --i, v /= 64) id[i] = kAlphabet[v % 64];
    e->m_GlobalId = std::make_shared<IfcGloballyUniqueId>(id);
    e->m_Name = std::make_shared<IfcLabel>(wide(name));
    return e;
  }
  shared_ptr<IfcCartesianPoint> point(double x, double y, double z) {
    auto p = add<IfcCartesianPoint>();
    for (double c : {x, y, z}) p->m_Coordinates.push_back(std::make_shared<IfcLengthMeasure>(c));
    return p;
  }
  shared_ptr<IfcCartesianPoint> point(double x, double y) {
    auto p = add<IfcCartesianPoint>();
    for (double c : {x, y}) p->m_Coordinates.push_back(std::make_shared<IfcLengthMeasure>(c));
    return p;
  }
  shared_ptr<IfcDirection> direction(double x, double y, double z) {
    auto d = add<IfcDirection>();
    for (double c : {x, y, z}) d->m_DirectionRatios.push_back(std::make_shared<IfcReal>(c));
    return d;
  }
  shared_ptr<IfcAxis2Placement3D> frame(const Eigen::Vector3d& at, const Eigen::Vector2d& x_axis) {
    auto a = add<IfcAxis2Placement3D>();
    a->m_Location = point(at.x(), at.y(), at.z());
    a->m_Axis = direction(0, 0, 1);
    a->m_RefDirection = direction(x_axis.x(), x_axis.y(), 0);
    return a;
  }
  shared_ptr<IfcLocalPlacement> placement(const shared_ptr<IfcObjectPlacement>& relative_to,
                                          const Eigen::Vector3d& at, const Eigen::Vector2d& x_axis) {
    auto p = add<IfcLocalPlacement>();
    p->m_PlacementRelTo = relative_to;
    p->m_RelativePlacement = frame(at, x_axis);
    return p;
  }
  // A box in its placement's frame: x from u0 to u0 + length, y centred, z from 0 to height.
  shared_ptr<IfcProductDefinitionShape> box(double u0, double length, double depth, double height) {
    auto position = add<IfcAxis2Placement2D>();
    position->m_Location = point(u0 + length / 2, 0.0);
    auto profile = add<IfcRectangleProfileDef>();
    profile->m_ProfileType = std::make_shared<IfcProfileTypeEnum>(IfcProfileTypeEnum::ENUM_AREA);
    profile->m_Position = position;
    profile->m_XDim = std::make_shared<IfcPositiveLengthMeasure>(length);
    profile->m_YDim = std::make_shared<IfcPositiveLengthMeasure>(depth);
    auto solid = add<IfcExtrudedAreaSolid>();
    solid->m_SweptArea = profile;
    solid->m_Position = frame(Eigen::Vector3d::Zero(), Eigen::Vector2d::UnitX());
    solid->m_ExtrudedDirection = direction(0, 0, 1);
    solid->m_Depth = std::make_shared<IfcPositiveLengthMeasure>(height);
    auto rep = add<IfcShapeRepresentation>();
    rep->m_ContextOfItems = context;
    rep->m_RepresentationIdentifier = std::make_shared<IfcLabel>(L"Body");
    rep->m_RepresentationType = std::make_shared<IfcLabel>(L"SweptSolid");
    rep->m_Items.push_back(solid);
    auto shape = add<IfcProductDefinitionShape>();
    shape->m_Representations.push_back(rep);
    return shape;
  }

  shared_ptr<::BuildingModel> model_;
  shared_ptr<IfcGeometricRepresentationContext> context;

 private:
  int next_id_ = 0, next_guid_ = 0;
};

struct WallFrame {
  Eigen::Vector3d origin;  // start of the wall's centre line, at its bottom
  Eigen::Vector2d axis;    // along the wall
  double length = 0, thickness = 0, height = 0;
};

WallFrame wallFrame(const SgWall& w, const Eigen::Matrix3d& level) {
  WallFrame f;
  const Eigen::Vector3d a = level * w.segment[0], b = level * w.segment[1];
  f.axis = (b - a).head<2>().normalized();
  f.length = (b - a).head<2>().norm();
  f.thickness = w.thickness > 0.03 ? w.thickness : kOneSidedThickness;
  f.height = std::max(w.top - w.bottom, 0.1);
  f.origin = Eigen::Vector3d(a.x(), a.y(), w.bottom);
  if (!(w.thickness > 0.03)) {
    // One face seen: its normal points to the camera; the wall lies behind it.
    const Eigen::Vector3d n = level * w.plane.n;
    f.origin.head<2>() -= n.head<2>().normalized() * (f.thickness / 2);
  }
  return f;
}

}  // namespace

std::string exportIfc(const SceneGraph& map, const std::string& name) {
  const Eigen::Matrix3d level = levelling(map.up());
  Builder b;
  auto metre = b.add<IfcSIUnit>();
  metre->m_UnitType = std::make_shared<IfcUnitEnum>(IfcUnitEnum::ENUM_LENGTHUNIT);
  metre->m_Name = std::make_shared<IfcSIUnitName>(IfcSIUnitName::ENUM_METRE);
  auto units = b.add<IfcUnitAssignment>();
  units->m_Units.push_back(metre);
  b.context = b.add<IfcGeometricRepresentationContext>();
  b.context->m_ContextType = std::make_shared<IfcLabel>(L"Model");
  b.context->m_CoordinateSpaceDimension = std::make_shared<IfcDimensionCount>(3);
  b.context->m_Precision = std::make_shared<IfcReal>(1e-5);
  b.context->m_WorldCoordinateSystem = b.frame(Eigen::Vector3d::Zero(), Eigen::Vector2d::UnitX());
  auto project = b.addRooted<IfcProject>(name);
  project->m_RepresentationContexts.push_back(b.context);
  project->m_UnitsInContext = units;
  auto building = b.addRooted<IfcBuilding>("as built");
  auto site_placement = b.placement(nullptr, Eigen::Vector3d::Zero(), Eigen::Vector2d::UnitX());
  building->m_ObjectPlacement = site_placement;
  auto storey = b.addRooted<IfcBuildingStorey>("mapped storey");
  storey->m_ObjectPlacement = b.placement(site_placement, Eigen::Vector3d::Zero(), Eigen::Vector2d::UnitX());
  storey->m_Elevation = std::make_shared<IfcLengthMeasure>(0.0);
  auto aggregates = b.addRooted<IfcRelAggregates>("");
  aggregates->m_RelatingObject = project;
  aggregates->m_RelatedObjects.push_back(building);
  auto storeys = b.addRooted<IfcRelAggregates>("");
  storeys->m_RelatingObject = building;
  storeys->m_RelatedObjects.push_back(storey);
  auto contained = b.addRooted<IfcRelContainedInSpatialStructure>("");
  contained->m_RelatingStructure = storey;

  for (const SgWall& w : map.walls) {
    const WallFrame f = wallFrame(w, level);
    if (f.length < 0.05) continue;
    auto wall = b.addRooted<IfcWall>(w.id);
    wall->m_ObjectPlacement = b.placement(storey->m_ObjectPlacement, f.origin, f.axis);
    wall->m_Representation = b.box(0.0, f.length, f.thickness, f.height);
    contained->m_RelatedElements.push_back(wall);
    // Its passages and windows as holes, filled by a door or a window.
    auto hole = [&](const Eigen::Vector3d& centre, double width, double sill, double height,
                    const std::string& id) {
      const Eigen::Vector3d c = level * centre;
      const double u = (c.head<2>() - f.origin.head<2>()).dot(f.axis);
      auto opening = b.addRooted<IfcOpeningElement>(id + " opening");
      opening->m_ObjectPlacement = b.placement(storey->m_ObjectPlacement,
                                               f.origin + Eigen::Vector3d(0, 0, sill), f.axis);
      opening->m_Representation =
          b.box(u - width / 2, width, f.thickness + 2 * kHoleDepthMargin, height);
      auto voids = b.addRooted<IfcRelVoidsElement>("");
      voids->m_RelatingBuildingElement = wall;
      voids->m_RelatedOpeningElement = opening;
      return std::make_pair(opening, u);
    };
    for (const SgPassage& p : map.passages) {
      if (p.wall != w.id) continue;
      const auto [opening, u] = hole(p.centroid, p.width, 0.0, p.height, p.id);
      const SgDoor* door = p.door ? map.findDoor(*p.door) : nullptr;
      if (!door) continue;
      auto d = b.addRooted<IfcDoor>(door->id);
      d->m_ObjectPlacement = b.placement(storey->m_ObjectPlacement, f.origin, f.axis);
      d->m_Representation = b.box(u - p.width / 2, p.width, 0.04, p.height);
      d->m_OverallWidth = std::make_shared<IfcPositiveLengthMeasure>(door->width);
      d->m_OverallHeight = std::make_shared<IfcPositiveLengthMeasure>(door->height);
      auto fills = b.addRooted<IfcRelFillsElement>("");
      fills->m_RelatingOpeningElement = opening;
      fills->m_RelatedBuildingElement = d;
      contained->m_RelatedElements.push_back(d);
    }
    for (const SgWindow& n : map.windows) {
      if (n.wall != w.id) continue;
      const double sill = std::max((level * n.centroid).z() - n.height / 2 - w.bottom, 0.0);
      const auto [opening, u] = hole(n.centroid, n.width, sill, n.height, n.id);
      auto window = b.addRooted<IfcWindow>(n.id);
      window->m_ObjectPlacement = opening->m_ObjectPlacement;
      window->m_Representation = b.box(u - n.width / 2, n.width, 0.04, n.height);
      window->m_OverallWidth = std::make_shared<IfcPositiveLengthMeasure>(n.width);
      window->m_OverallHeight = std::make_shared<IfcPositiveLengthMeasure>(n.height);
      auto fills = b.addRooted<IfcRelFillsElement>("");
      fills->m_RelatingOpeningElement = opening;
      fills->m_RelatedBuildingElement = window;
      contained->m_RelatedElements.push_back(window);
    }
  }
  b.model_->initFileHeader(wide(name));
  std::stringstream out;
  WriterSTEP writer;
  writer.writeModelToStream(out, b.model_);
  return out.str();
}

}  // namespace lintel::bim
