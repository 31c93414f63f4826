#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "lintel/bim/ifc_import.hpp"
#include "lintel/core/error.hpp"
#include "lintel/sim/floorplan.hpp"

namespace lintel::bim {
namespace {

const std::filesystem::path kFixture = std::filesystem::path(LINTEL_TEST_DATA_DIR) / "bim";
// Real buildings (../shared/data/ifc); a fresh machine has none, and those tests skip.
const std::filesystem::path kRealModels =
    std::filesystem::path(LINTEL_SOURCE_DIR) / ".." / "shared" / "data" / "ifc";

std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const BimOpening& openingNamed(const BuildingModel& m, const std::string& name) {
  for (const auto& o : m.openings) {
    if (o.name == name) return o;
  }
  throw std::runtime_error("no opening " + name);
}

Eigen::Vector2d centerOf(const BuildingModel& m, const BimOpening& o) {
  return m.walls[o.wall].start + m.walls[o.wall].direction() * o.offset;
}

TEST(IfcImport, AModelInMillimetresIsReadInMetres) {
  const BuildingModel m = importIfc(kFixture / "two_rooms_mm.ifc");
  EXPECT_EQ(m.schema, "IFC4");
  EXPECT_DOUBLE_EQ(m.length_unit_m, 0.001);
  ASSERT_EQ(m.storeys.size(), 2u);
  EXPECT_EQ(m.storeys[0].name, "Ground");
  EXPECT_NEAR(m.storeys[1].elevation, 3.0, 1e-9);
  ASSERT_EQ(m.walls.size(), 3u);
  for (const auto& w : m.walls) {
    EXPECT_NEAR(w.thickness, 0.1, 1e-6) << w.name;
    EXPECT_NEAR(w.top - w.bottom, 2.7, 1e-6) << w.name;
    EXPECT_EQ(w.storey, 0u);
  }
  EXPECT_NEAR(m.walls[0].length(), 7.0, 1e-6);
  ASSERT_EQ(m.spaces.size(), 2u);
  EXPECT_EQ(m.spaces[0].label(), "Room A");
  EXPECT_NEAR(sim::polygonArea(m.spaces[0].footprint), 3.9 * 2.9, 1e-6);
}

TEST(IfcImport, DoorsDoorwaysAndWindowsKeepTheirHolesAndTheSpacesTheyJoin) {
  const BuildingModel m = importIfc(kFixture / "two_rooms_mm.ifc");
  ASSERT_EQ(m.openings.size(), 4u);
  const BimOpening& door = openingNamed(m, "inner door");
  EXPECT_EQ(door.kind, BimOpeningKind::kDoor);
  EXPECT_EQ(m.walls[door.wall].name, "middle");
  EXPECT_NEAR((centerOf(m, door) - Eigen::Vector2d(4.0, 1.5)).norm(), 0.0, 1e-6);
  EXPECT_NEAR(door.width, 0.9, 1e-6);
  EXPECT_NEAR(door.height, 2.0, 1e-6);
  EXPECT_NEAR(door.bottom, 0.0, 1e-6);
  EXPECT_NEAR(door.leaf_width, 0.9, 1e-9);
  ASSERT_TRUE(door.space_minus && door.space_plus);
  EXPECT_NE(*door.space_minus, *door.space_plus);
  EXPECT_TRUE(door.joinsSpaces());

  const BimOpening& doorway = openingNamed(m, "doorway");  // an opening nothing fills
  EXPECT_EQ(doorway.kind, BimOpeningKind::kDoorway);
  EXPECT_NEAR(doorway.width, 1.0, 1e-6);
  EXPECT_NEAR(doorway.height, 2.1, 1e-6);
  EXPECT_TRUE(doorway.joinsSpaces());  // room A and the outside
  EXPECT_NE(doorway.space_minus.has_value(), doorway.space_plus.has_value());

  const BimOpening& window = openingNamed(m, "window");
  EXPECT_EQ(window.kind, BimOpeningKind::kWindow);
  EXPECT_NEAR(window.bottom, 0.9, 1e-6);
  EXPECT_NEAR(window.height, 1.2, 1e-6);
  EXPECT_FALSE(window.joinsSpaces());
}

TEST(IfcImport, ADoorThatFillsNoOpeningIsHostedByTheWallItStandsIn) {
  const BuildingModel m = importIfc(kFixture / "two_rooms_mm.ifc");
  const BimOpening& door = openingNamed(m, "front door");
  EXPECT_EQ(m.walls[door.wall].name, "south");
  EXPECT_NEAR((centerOf(m, door) - Eigen::Vector2d(5.5, 0.0)).norm(), 0.0, 1e-6);
  EXPECT_NEAR(door.width, 0.8, 1e-6);
  ASSERT_EQ(m.notes.size(), 1u);
  EXPECT_NE(m.notes[0].find("fills no opening"), std::string::npos) << m.notes[0];
}

TEST(IfcImport, AStoreyIsFoundByNameOrTheErrorListsThem) {
  const BuildingModel m = importIfc(kFixture / "two_rooms_mm.ifc");
  EXPECT_EQ(m.storeyIndex("Upper"), 1u);
  try {
    m.storeyIndex("Attic");
    FAIL() << "no error";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("no storey 'Attic' (the model has 'Ground', 'Upper')"),
              std::string::npos)
        << e.what();
  }
}

// The message of what `text` throws, checked to be of type E.
template <typename E>
std::string errorOf(const std::string& text) {
  try {
    importIfcText(text, "model.ifc");
  } catch (const E& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("wrong error type: ") + e.what();
  }
  return "no error";
}

TEST(IfcImport, BadFilesGetOneLineNamingTheFile) {
  const std::string good = readText(kFixture / "two_rooms_mm.ifc");
  EXPECT_EQ(errorOf<ParseError>("solid\nfacet normal 0 0 1\n"),
            "model.ifc: not an IFC STEP file (it does not start with ISO-10303-21;)");
  EXPECT_EQ(errorOf<ParseError>(good.substr(0, good.size() / 2)),
            "model.ifc: truncated (it does not end with END-ISO-10303-21;)");
  std::string unknown_schema = good;
  unknown_schema.replace(unknown_schema.find("'IFC4'"), 6, "'IFC9'");
  EXPECT_EQ(errorOf<ParseError>(unknown_schema),
            "model.ifc: schema 'IFC9' is not one Lintel reads (IFC2X3, IFC4)");
  // A model whose walls are gone: every IFCWALL becomes a plain building element proxy.
  std::string no_walls = good;
  for (std::size_t at; (at = no_walls.find("IFCWALL(")) != std::string::npos;) {
    no_walls.replace(at, 8, "IFCBUILDINGELEMENTPROXY(");
  }
  EXPECT_EQ(errorOf<DataError>(no_walls), "model.ifc: the model has no walls (IfcWall)");
  EXPECT_THROW(importIfc(kFixture / "no_such_model.ifc"), IoError);
}

TEST(IfcImport, TheFzkHausHasItsDoorsAndRooms) {
  const auto file = kRealModels / "AC20-FZK-Haus.ifc";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is not on this machine";
  const BuildingModel m = importIfc(file);
  const std::size_t ground = m.storeyIndex("Erdgeschoss");
  std::size_t doors = 0, passages = 0;
  for (const auto& o : m.openings) {
    if (o.kind != BimOpeningKind::kDoor) continue;
    ++doors;
    passages += o.joinsSpaces();
    EXPECT_EQ(o.storey, ground);
    EXPECT_NEAR(o.width, o.leaf_width, 0.01) << o.name;  // ArchiCAD: the hole is the leaf
  }
  EXPECT_EQ(doors, 5u);
  EXPECT_EQ(passages, 5u);
  EXPECT_EQ(m.spaces.size(), 7u);
}

TEST(IfcImport, TheDuplexHasItsStoreysAndDoors) {
  const auto file = kRealModels / "duplex.ifc";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is not on this machine";
  const BuildingModel m = importIfc(file);
  EXPECT_EQ(m.schema, "IFC2X3");
  EXPECT_EQ(m.storeys.size(), 4u);
  std::size_t doors = 0;
  for (const auto& o : m.openings) doors += o.kind == BimOpeningKind::kDoor;
  EXPECT_EQ(doors, 14u);
  EXPECT_EQ(m.spaces.size(), 21u);
}

}  // namespace
}  // namespace lintel::bim
