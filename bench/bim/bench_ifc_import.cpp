// IFC import time (issue 16: at most 2 s for a building of about 100 doors). A synthetic
// building of N rooms off a corridor, each with a door and a space, written as IFC4
// STEP text here, and the real models of ../shared/data/ifc when they are on the machine:
//   build/bench/lintel_bench_bim [../shared/data/ifc] --benchmark_repetitions=5
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <benchmark/benchmark.h>

#include "lintel/bim/ifc_import.hpp"

namespace {

// STEP text of a corridor (along x, 2 m wide) with `rooms` 3 x 4 m rooms on its north side.
class SyntheticBuilding {
 public:
  explicit SyntheticBuilding(int rooms) {
    const std::string o = add("IFCCARTESIANPOINT((0.,0.,0.))");
    z_ = add("IFCDIRECTION((0.,0.,1.))");
    world_ = add("IFCAXIS2PLACEMENT3D(" + o + "," + z_ + ",$)");
    ctx_ = add("IFCGEOMETRICREPRESENTATIONCONTEXT($,'Model',3,1.E-05," + world_ + ",$)");
    const std::string unit = add("IFCSIUNIT(*,.LENGTHUNIT.,$,.METRE.)");
    const std::string units = add("IFCUNITASSIGNMENT((" + unit + "))");
    const std::string project = add("IFCPROJECT(" + gid() + ",$,'bench',$,$,$,$,(" + ctx_ + ")," + units + ")");
    place_ = add("IFCLOCALPLACEMENT($," + world_ + ")");
    const std::string building = add("IFCBUILDING(" + gid() + ",$,'b',$,$," + place_ + ",$,$,.ELEMENT.,$,$,$)");
    add("IFCRELAGGREGATES(" + gid() + ",$,$,$," + project + ",(" + building + "))");
    storey_ = add("IFCBUILDINGSTOREY(" + gid() + ",$,'Ground',$,$," + place_ + ",$,$,.ELEMENT.,0.)");
    add("IFCRELAGGREGATES(" + gid() + ",$,$,$," + building + ",(" + storey_ + "))");
    const double length = 3.0 * rooms;
    wall(length / 2, 0.0, length, 0.1);  // corridor's south wall
    const std::string north = wall(length / 2, 2.0, length, 0.1);
    wall(length / 2, 6.0, length, 0.1);
    space(length / 2, 1.0, length, 1.9);
    for (int r = 0; r < rooms; ++r) {
      const double x = 3.0 * r + 1.5;
      const std::string side = wall(3.0 * r, 4.0, 0.1, 4.0);
      const std::string hole = add("IFCOPENINGELEMENT(" + gid() + ",$,'hole',$,$," + place_ + "," + box(x, 2.0, 0.9, 0.3, 2.0) + ",$,.OPENING.)");
      add("IFCRELVOIDSELEMENT(" + gid() + ",$,$,$," + north + "," + hole + ")");
      const std::string door = add("IFCDOOR(" + gid() + ",$,'door',$,$," + place_ + "," + box(x, 2.0, 0.9, 0.05, 2.0) + ",$,2.0,0.9,.DOOR.,$,$)");
      add("IFCRELFILLSELEMENT(" + gid() + ",$,$,$," + hole + "," + door + ")");
      contained_ += (contained_.empty() ? "" : ",") + door + "," + side;
      space(x, 4.0, 2.9, 3.9);
    }
    add("IFCRELAGGREGATES(" + gid() + ",$,$,$," + storey_ + ",(" + spaces_ + "))");
    add("IFCRELCONTAINEDINSPATIALSTRUCTURE(" + gid() + ",$,$,$,(" + contained_ + ")," + storey_ + ")");
  }

  std::string text() const {
    return "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION((''),'2;1');\nFILE_NAME('bench','',(''),(''),'','','');\n"
           "FILE_SCHEMA(('IFC4'));\nENDSEC;\nDATA;\n" + data_.str() + "ENDSEC;\nEND-ISO-10303-21;\n";
  }

 private:
  std::string add(const std::string& entity) {
    data_ << '#' << ++next_ << '=' << entity << ";\n";
    return "#" + std::to_string(next_);
  }
  std::string gid() {
    std::string id = std::to_string(++guid_);
    return "'" + std::string(22 - id.size(), '0') + id + "'";
  }
  static std::string num(double v) {
    std::ostringstream s;
    s.precision(6);
    s << std::fixed << v;
    return s.str();
  }
  std::string box(double cx, double cy, double dx, double dy, double height) {
    const std::string c = add("IFCCARTESIANPOINT((" + num(cx) + "," + num(cy) + "))");
    const std::string at = add("IFCAXIS2PLACEMENT2D(" + c + ",$)");
    const std::string profile = add("IFCRECTANGLEPROFILEDEF(.AREA.,$," + at + "," + num(dx) + "," + num(dy) + ")");
    const std::string solid = add("IFCEXTRUDEDAREASOLID(" + profile + "," + world_ + "," + z_ + "," + num(height) + ")");
    const std::string rep = add("IFCSHAPEREPRESENTATION(" + ctx_ + ",'Body','SweptSolid',(" + solid + "))");
    return add("IFCPRODUCTDEFINITIONSHAPE($,$,(" + rep + "))");
  }
  std::string wall(double cx, double cy, double dx, double dy) {
    const std::string w = add("IFCWALL(" + gid() + ",$,'wall',$,$," + place_ + "," + box(cx, cy, dx, dy, 2.7) + ",$,.STANDARD.)");
    contained_ += (contained_.empty() ? "" : ",") + w;
    return w;
  }
  void space(double cx, double cy, double dx, double dy) {
    const std::string s = add("IFCSPACE(" + gid() + ",$,'room',$,$," + place_ + "," + box(cx, cy, dx, dy, 2.7) + ",'room',.ELEMENT.,.INTERNAL.,$)");
    spaces_ += (spaces_.empty() ? "" : ",") + s;
  }

  std::ostringstream data_;
  int next_ = 0, guid_ = 0;
  std::string z_, world_, ctx_, place_, storey_, contained_, spaces_;
};

void BM_ImportSyntheticBuilding(benchmark::State& state) {
  const std::string text = SyntheticBuilding(static_cast<int>(state.range(0))).text();
  std::size_t doors = 0;
  for (auto _ : state) {
    const auto model = lintel::bim::importIfcText(text, "synthetic.ifc");
    doors = model.openings.size();
  }
  state.counters["doors"] = static_cast<double>(doors);
}
BENCHMARK(BM_ImportSyntheticBuilding)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);

void registerRealModels(const std::filesystem::path& folder) {
  for (const char* name : {"AC20-FZK-Haus.ifc", "duplex.ifc"}) {
    const auto file = folder / name;
    if (!std::filesystem::exists(file)) continue;
    benchmark::RegisterBenchmark(("BM_ImportFile/" + std::string(name)).c_str(),
                                 [file](benchmark::State& state) {
                                   for (auto _ : state) {
                                     benchmark::DoNotOptimize(lintel::bim::importIfc(file));
                                   }
                                 })
        ->Unit(benchmark::kMillisecond);
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (argc > 1) registerRealModels(argv[1]);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
